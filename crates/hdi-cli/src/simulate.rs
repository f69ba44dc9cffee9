//! `hdi simulate`: one run, its summary, its trajectory and its plot.

use std::path::{Path, PathBuf};
use std::time::Instant;

use hdi::slider::{Params, Run, RunReport, Simulation, SliderError, SurfaceKind};

use crate::atomic::{prepare_dir, write_atomic};
use crate::error::CliError;
use crate::plot::trajectory_svg;
use crate::progress::Progress;
use crate::trajectory::write_csv;

/// Runs `params` and writes `summary.json`, `trajectory.csv` and `trajectory.svg` into `out` (created if missing). The
/// progress bar shows unless `quiet`. Returns the run and its summary.
///
/// # Errors
/// [`CliError::OutDir`] before the run if `out` cannot be written; [`CliError::Config`]
/// for a height file that cannot be read; [`CliError::Run`] if the run fails;
/// [`CliError::Write`] or [`CliError::Plot`] if an output cannot be written.
pub fn simulate(params: &Params, out: &Path, quiet: bool) -> Result<(Run, RunReport), CliError> {
    prepare_dir(out)?;
    let start = Instant::now();
    let sim = Simulation::new(params.clone()).map_err(|e| setup_error(params, e))?;
    let mut progress = Progress::new(params.solver.duration, quiet);
    let run = sim.run_with(&mut progress);
    progress.finish();
    let run = run.map_err(CliError::Run)?;
    let wall = start.elapsed().as_secs_f64();

    let summary = RunReport::new(&run, wall);
    let path = |name: &str| -> PathBuf { out.join(name) };
    write_atomic(&path("summary.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &summary)?;
        w.write_all(b"\n")
    })?;
    write_atomic(&path("trajectory.csv"), |w| write_csv(&run.trajectory, w))?;
    let svg_path = path("trajectory.svg");
    let svg = trajectory_svg(params, &run).map_err(|message| CliError::Plot {
        path: svg_path.clone(),
        message,
    })?;
    write_atomic(&svg_path, |w| w.write_all(svg.as_bytes()))?;
    Ok((run, summary))
}

/// An error of building the run: bad input (exit 2) for parameters the model refuses,
/// a height file that cannot be read or a grid too large to build; a failure of the
/// run (exit 1) otherwise.
pub(crate) fn setup_error(params: &Params, e: SliderError) -> CliError {
    match (&e, params.surface.kind) {
        (
            SliderError::InvalidParameter { .. }
            | SliderError::MissingField { .. }
            | SliderError::Geometry { .. }
            | SliderError::GridTooLarge { .. },
            _,
        )
        | (SliderError::Surface(_), SurfaceKind::File) => CliError::invalid(e),
        _ => CliError::Run(e),
    }
}
