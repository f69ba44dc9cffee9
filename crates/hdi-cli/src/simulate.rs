//! `hdi simulate`: one run, its summary, its trajectory and its plot.

use std::path::{Path, PathBuf};
use std::time::Instant;

use hdi::slider::{MemoryBudget, Params, Run, RunReport, Simulation, run_memory};
use hdi::study::OutputSet;

use crate::error::CliError;
use crate::plot::trajectory_svg;
use crate::progress::Progress;
use crate::trajectory::write_csv;

/// What to change when a run does not fit in memory.
const MEMORY_HINT: &str = "shorten solver.duration or lower disk.velocity (the disk grid), \
    give a smaller surface.nx and surface.ny, raise solver.output_interval (the trajectory), \
    or raise --max-memory";

/// Runs `params` and writes `summary.json`, `trajectory.csv` and `trajectory.svg` into
/// `out` (created with its parents if missing), as a set: they appear together after
/// the run, or not at all. Before any work, the run's memory is checked against
/// `memory` and the output directory for writing. The progress bar shows unless
/// `quiet`. Returns the run, its summary and the files written.
///
/// # Errors
/// [`CliError::Config`] for a run past its memory budget or its step budget, or a
/// height file that cannot be read; [`CliError::OutDir`] before the run if `out`
/// cannot be written; [`CliError::Run`] if the run fails; [`CliError::Write`] or
/// [`CliError::Plot`] if an output cannot be written.
pub fn simulate(
    params: &Params,
    out: &Path,
    quiet: bool,
    memory: &MemoryBudget,
) -> Result<(Run, RunReport, Vec<PathBuf>), CliError> {
    run_memory(params)
        .and_then(|m| m.check(memory.bytes, memory.source, MEMORY_HINT))
        .map_err(CliError::model)?;
    let mut set = OutputSet::new(out)?;
    let start = Instant::now();
    let sim = Simulation::new(params.clone()).map_err(CliError::model)?;
    let mut progress = Progress::new(params.solver.duration, quiet);
    let run = sim.run_with(&mut progress);
    progress.finish();
    let run = run.map_err(CliError::model)?;
    let wall = start.elapsed().as_secs_f64();

    let summary = RunReport::new(&run, wall);
    set.write("trajectory.csv", |w| write_csv(&run.trajectory, w))?;
    let svg = trajectory_svg(params, &run).map_err(|message| CliError::Plot {
        path: out.join("trajectory.svg"),
        message,
    })?;
    set.write("trajectory.svg", |w| w.write_all(svg.as_bytes()))?;
    // Last: a summary.json newer than the run's other files means the set is whole.
    set.write("summary.json", |w| {
        serde_json::to_writer_pretty(&mut *w, &summary)?;
        w.write_all(b"\n")
    })?;
    let written = set.commit()?;
    Ok((run, summary, written))
}
