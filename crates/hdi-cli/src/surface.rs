//! `hdi surface`: the disk of a configuration, its statistics and its picture.

use std::path::Path;

use hdi::slider::{DiskStats, Params, SurfaceKind, disk_grid, disk_stats, report_lags, target_acf};

use crate::atomic::{prepare_dir, temp_in, write_atomic};
use crate::error::CliError;
use crate::plot::{SurfacePlot, surface_svg};
use crate::simulate::setup_error;

/// Builds the disk of `params` and writes `surface.npy`, `surface_stats.json` and `surface.svg` into `out` (created if
/// missing). Returns the statistics written.
///
/// # Errors
/// [`CliError::OutDir`] if `out` cannot be written, [`CliError::Config`] for a height
/// file that cannot be read, [`CliError::Run`] if generation fails, [`CliError::Write`]
/// or [`CliError::Plot`] if an output cannot be written.
pub fn surface(params: &Params, out: &Path) -> Result<DiskStats, CliError> {
    prepare_dir(out)?;
    let (grid, note) = disk_grid(params).map_err(|e| setup_error(params, e))?;
    let stats = disk_stats(params, &grid, note);

    let npy = out.join("surface.npy");
    // The library writes the file itself; write it next to the target and rename, so
    // that a failure leaves no half-written surface.npy.
    let tmp = temp_in(out).map_err(|source| CliError::Write {
        path: npy.clone(),
        source,
    })?;
    grid.write_npy(tmp.path()).map_err(|e| CliError::Write {
        path: npy.clone(),
        source: std::io::Error::other(e.to_string()),
    })?;
    tmp.persist(&npy).map_err(|e| CliError::Write {
        path: npy.clone(),
        source: e.error,
    })?;

    write_atomic(&out.join("surface_stats.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &stats)?;
        w.write_all(b"\n")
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
    let svg_path = out.join("surface.svg");
    let svg = surface_svg(&plot, window.max(64)).map_err(|message| CliError::Plot {
        path: svg_path.clone(),
        message,
    })?;
    write_atomic(&svg_path, |w| w.write_all(svg.as_bytes()))?;
    Ok(stats)
}
