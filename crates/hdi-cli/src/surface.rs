//! `hdi surface`: the disk of a configuration, its statistics and its picture.

use std::path::Path;

use hdi::slider::{
    DiskStats, MemoryBudget, Params, SurfaceKind, disk_grid, disk_stats, report_lags,
    surface_memory, target_acf,
};
use hdi::study::OutputSet;

use crate::error::CliError;
use crate::plot::{SurfacePlot, surface_svg};

/// What to change when a surface does not fit in memory.
const MEMORY_HINT: &str = "give a smaller surface.nx and surface.ny, shorten \
    solver.duration or lower disk.velocity (which size the grid), or raise --max-memory";

/// Builds the disk of `params` and writes `surface.npy`, `surface_stats.json` and
/// `surface.svg` into `out` (created with its parents if missing), as a set: they
/// appear together, or not at all. Before any work, the grid's memory is checked
/// against `memory` and the output directory for writing. Returns the statistics
/// written.
///
/// # Errors
/// [`CliError::Config`] for a grid past the memory budget or a height file that cannot
/// be read, [`CliError::OutDir`] if `out` cannot be written, [`CliError::Run`] if
/// generation fails, [`CliError::Write`] or [`CliError::Plot`] if an output cannot be
/// written.
pub fn surface(params: &Params, out: &Path, memory: &MemoryBudget) -> Result<DiskStats, CliError> {
    surface_memory(params)
        .and_then(|m| m.check(memory.bytes, memory.source, MEMORY_HINT))
        .map_err(CliError::model)?;
    let mut set = OutputSet::new(out)?;
    let (grid, note) = disk_grid(params).map_err(CliError::model)?;
    let stats = disk_stats(params, &grid, note);

    // The library writes the file itself, into the set's staging folder.
    set.write_path("surface.npy", |p| {
        grid.write_npy(p).map_err(|e| CliError::Write {
            path: out.join("surface.npy"),
            source: std::io::Error::other(e.to_string()),
        })
    })?;

    let f = &params.surface;
    let title = match f.kind {
        SurfaceKind::Random => format!(
            "random disk: σ = {:.3} nm (measured {:.3} nm), λ* = {}, λ = {:.1} µm, {:?} ACF, seed {}; grid {} x {}",
            f.rms * 1e9,
            stats.measured.rms * 1e9,
            f.lambda_star,
            f.lambda_star * f.dx * 1e6,
            f.acf,
            f.seed,
            grid.nx(),
            grid.ny()
        )
        .replace("Exponential", "exponential"),
        SurfaceKind::Sinusoidal => format!(
            "sinusoidal disk: A = {:.3} nm, Λ = {:.1} µm (sampled on a {} x {} grid)",
            f.amplitude * 1e9,
            f.wavelength * 1e6,
            grid.nx(),
            grid.ny()
        ),
        k => format!(
            "{} disk: grid {} x {}, rms {:.3} nm",
            k.name(),
            grid.nx(),
            grid.ny(),
            stats.measured.rms * 1e9
        ),
    };
    let lambda_cells = match f.kind {
        SurfaceKind::Random => f.lambda_star,
        SurfaceKind::Sinusoidal => f.wavelength / f.dx,
        _ => 20.0,
    };
    let target = |l: f64, along_x: bool| target_acf(params, l, along_x);
    let marked = report_lags(params, &grid);
    let plot = SurfacePlot {
        surface: &grid,
        title,
        target: &target,
        max_lag: (3.0 * lambda_cells).ceil() as usize,
        marked: &marked,
        ten_percent: f.kind == SurfaceKind::Random,
    };
    // About ten correlation lengths of a random surface, three waves of a sinusoid.
    let window = match f.kind {
        SurfaceKind::Sinusoidal => (3.0 * lambda_cells).ceil() as usize,
        _ => (10.0 * lambda_cells).ceil() as usize,
    };
    let svg = surface_svg(&plot, window.max(64)).map_err(|message| CliError::Plot {
        path: out.join("surface.svg"),
        message,
    })?;
    set.write("surface.svg", |w| w.write_all(svg.as_bytes()))?;
    set.write("surface_stats.json", |w| {
        serde_json::to_writer_pretty(&mut *w, &stats)?;
        w.write_all(b"\n")
    })?;
    set.commit()?;
    Ok(stats)
}
