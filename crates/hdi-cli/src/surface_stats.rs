//! The disk of a configuration as a grid, and `surface_stats.json`: its measured
//! statistics against the targets of its kind.

use hdi_slider::{AcfShape, Disk, Params, SurfaceKind, build_disk, grid_size};
use hdi_surface::{Acf, HeightField, Surface, stats};
use serde::Serialize;

use crate::error::CliError;

/// The disk of `params` on a grid, and a note when it had to be sampled from an
/// analytic field (sinusoidal and flat kinds) rather than taken as it is.
///
/// # Errors
/// [`CliError::Invalid`] for a height file that cannot be read or a grid too large to
/// build, [`CliError::Run`] for a surface that cannot be generated.
pub fn disk_grid(params: &Params) -> Result<(Surface, Option<String>), CliError> {
    let disk = build_disk(params).map_err(|e| crate::simulate::setup_error(params, e))?;
    let f = &params.surface;
    let (mut nx, mut ny) = grid_size(params);
    match disk {
        Disk::Grid(s) => Ok((s, None)),
        Disk::Sinusoid(_) | Disk::Flat => {
            // A whole number of waves in the period when Λ is a whole number of cells,
            // so that the grid's periodic statistics are those of the sinusoid.
            let whole = |n: usize, wavelength: f64, d: f64| {
                let cells = wavelength / d;
                let c = cells.round();
                if c >= 1.0 && (cells - c).abs() < 1e-9 * cells {
                    let c = c as usize;
                    n.div_ceil(c) * c
                } else {
                    n
                }
            };
            if f.kind == SurfaceKind::Sinusoidal {
                nx = whole(nx, f.wavelength, f.dx);
                if f.amplitude_y > 0.0 {
                    ny = whole(ny, f.wavelength_y, f.dy);
                }
            }
            let mut heights = Vec::with_capacity(nx * ny);
            for j in 0..ny {
                for i in 0..nx {
                    heights.push(disk.sample(i as f64 * f.dx, j as f64 * f.dy).height);
                }
            }
            let s = Surface::from_heights(nx, ny, f.dx, f.dy, heights)
                .map_err(|e| CliError::Run(e.into()))?;
            let note = format!(
                "the {} surface is analytic in a run; here it is sampled at the nodes of a {nx} x {ny} grid of {:e} x {:e} m",
                kind_name(f.kind),
                f.dx,
                f.dy
            );
            Ok((s, Some(note)))
        }
    }
}

/// The config name of a surface kind.
#[must_use]
pub fn kind_name(kind: SurfaceKind) -> &'static str {
    match kind {
        SurfaceKind::Random => "random",
        SurfaceKind::Sinusoidal => "sinusoidal",
        SurfaceKind::Flat => "flat",
        SurfaceKind::File => "file",
    }
}

/// The grid written to `surface.npy`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Grid {
    /// Columns along X.
    pub nx: usize,
    /// Rows along Y.
    pub ny: usize,
    /// Spacing Δx [m].
    pub dx: f64,
    /// Spacing Δy [m].
    pub dy: f64,
}

/// What the surface's kind promises (`None`: the kind sets no target, e.g. a file).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Target {
    /// rms [m].
    pub rms: Option<f64>,
    /// Skewness [-].
    pub skewness: Option<f64>,
    /// Kurtosis [-] (3 for Gaussian, 1.5 for a single sinusoid).
    pub kurtosis: Option<f64>,
    /// Correlation length λ = λ* Δx [m] (random kinds): the target ACF is
    /// exp(-2.3) = 0.1003 there.
    pub correlation_length: Option<f64>,
    /// Lag where the target ACF is exactly 0.1 [m], to compare with the measured
    /// correlation lengths (found the same way): λ ln 10 / 2.3 (exponential).
    pub ten_percent_lag: Option<f64>,
}

/// What the grid has.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Measured {
    /// Mean height [m].
    pub mean: f64,
    /// rms about the mean [m].
    pub rms: f64,
    /// Skewness [-] (null for a flat grid).
    pub skewness: f64,
    /// Kurtosis [-] (null for a flat grid).
    pub kurtosis: f64,
    /// Correlation length along X [m] (null when the ACF stays above 0.1).
    pub correlation_length_x: Option<f64>,
    /// Correlation length along Y [m].
    pub correlation_length_y: Option<f64>,
}

/// The normalised ACF at one lag along X and along Y.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AcfRow {
    /// Lag in cells [-].
    pub lag_cells: usize,
    /// Lag along X, lag_cells · Δx [m].
    pub lag_x: f64,
    /// Lag along Y, lag_cells · Δy [m].
    pub lag_y: f64,
    /// Target ρ at lag_x along X [-].
    pub target_x: Option<f64>,
    /// Measured ρ(lag_cells, 0) [-].
    pub measured_x: f64,
    /// Target ρ at lag_y along Y [-].
    pub target_y: Option<f64>,
    /// Measured ρ(0, lag_cells) [-].
    pub measured_y: f64,
}

/// The contents of `surface_stats.json`. Units: SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurfaceStats {
    /// Version of hdi that wrote the file.
    pub version: &'static str,
    /// Surface kind (`random`, `sinusoidal`, `flat`, `file`).
    pub kind: &'static str,
    /// Seed of a random surface.
    pub seed: Option<u64>,
    /// How the grid was made, when it is not the run's own grid.
    pub note: Option<String>,
    /// The grid of `surface.npy`.
    pub grid: Grid,
    /// The targets of the kind.
    pub target: Target,
    /// The grid's statistics.
    pub measured: Measured,
    /// The ACF at a few lags.
    pub acf: Vec<AcfRow>,
}

/// The target correlation ρ at lag `l` [m] along X (`along_x`) or Y, if the kind has
/// one.
#[must_use]
pub fn target_acf(params: &Params, l: f64, along_x: bool) -> Option<f64> {
    let f = &params.surface;
    match f.kind {
        SurfaceKind::Random => Some(acf_of(f.acf).correlation(l, f.lambda_star * f.dx)),
        SurfaceKind::Sinusoidal => {
            // s = A sin(2πX/Λ) + B sin(2πY/Λy): ρ along X = (A² cos(2πℓ/Λ) + B²)/(A² + B²).
            let (a2, b2) = (f.amplitude * f.amplitude, f.amplitude_y * f.amplitude_y);
            if a2 + b2 == 0.0 {
                return None;
            }
            let tau = std::f64::consts::TAU;
            Some(if along_x {
                (a2 * (tau * l / f.wavelength).cos() + b2) / (a2 + b2)
            } else {
                (a2 + b2 * (tau * l / f.wavelength_y).cos()) / (a2 + b2)
            })
        }
        SurfaceKind::Flat | SurfaceKind::File => None,
    }
}

/// The surface crate's ACF shape of a config's.
fn acf_of(shape: AcfShape) -> Acf {
    match shape {
        AcfShape::Exponential => Acf::Exponential,
        AcfShape::Gaussian => Acf::Gaussian,
    }
}

/// The targets of the kind of `params`.
#[must_use]
pub fn target(params: &Params) -> Target {
    let f = &params.surface;
    match f.kind {
        SurfaceKind::Random => {
            let lambda = f.lambda_star * f.dx;
            Target {
                rms: Some(f.rms),
                skewness: Some(0.0),
                kurtosis: Some(3.0),
                correlation_length: Some(lambda),
                ten_percent_lag: Some(acf_of(f.acf).ten_percent_lag(lambda)),
            }
        }
        SurfaceKind::Sinusoidal => {
            let (a2, b2) = (f.amplitude * f.amplitude, f.amplitude_y * f.amplitude_y);
            let v = 0.5 * (a2 + b2);
            // Kurtosis of A sin u + B sin w, u and w independent and uniform:
            // E[s⁴] = 3/8 (A⁴ + B⁴) + 6 A²B² E[sin²u] E[sin²w] = 3/8 (A⁴ + B⁴) + 3/2 A²B².
            let m4 = 0.375 * (a2 * a2 + b2 * b2) + 1.5 * a2 * b2;
            Target {
                rms: Some(v.sqrt()),
                skewness: (v > 0.0).then_some(0.0),
                kurtosis: (v > 0.0).then(|| m4 / (v * v)),
                correlation_length: None,
                ten_percent_lag: None,
            }
        }
        SurfaceKind::Flat => Target {
            rms: Some(0.0),
            skewness: None,
            kurtosis: None,
            correlation_length: None,
            ten_percent_lag: None,
        },
        SurfaceKind::File => Target {
            rms: None,
            skewness: None,
            kurtosis: None,
            correlation_length: None,
            ten_percent_lag: None,
        },
    }
}

/// The lags (in cells) reported in the JSON and drawn as points.
#[must_use]
pub fn report_lags(params: &Params, surface: &Surface) -> Vec<usize> {
    let f = &params.surface;
    let limit = surface.nx().min(surface.ny()) / 2;
    let mut lags: Vec<usize> = match f.kind {
        SurfaceKind::Random => {
            let l = f.lambda_star;
            [0.0, 1.0, 2.0, 0.5 * l, l, 2.0 * l, 3.0 * l]
                .iter()
                .map(|x| x.round() as usize)
                .collect()
        }
        SurfaceKind::Sinusoidal => {
            let c = f.wavelength / f.dx;
            [0.0, 1.0, 0.125 * c, 0.25 * c, 0.5 * c, c]
                .iter()
                .map(|x| x.round() as usize)
                .collect()
        }
        _ => vec![0, 1, 2, 5, 10, 20, 50],
    };
    lags.retain(|&k| k <= limit);
    lags.sort_unstable();
    lags.dedup();
    lags
}

/// The statistics of `surface`, the grid of `params`, with an optional `note`.
#[must_use]
pub fn surface_stats(params: &Params, surface: &Surface, note: Option<String>) -> SurfaceStats {
    let m = stats::moments(surface);
    let acf = stats::autocorrelation(surface);
    let (dx, dy) = (surface.dx(), surface.dy());
    let rows = report_lags(params, surface)
        .into_iter()
        .map(|k| AcfRow {
            lag_cells: k,
            lag_x: k as f64 * dx,
            lag_y: k as f64 * dy,
            target_x: target_acf(params, k as f64 * dx, true),
            measured_x: acf.at(k as isize, 0),
            target_y: target_acf(params, k as f64 * dy, false),
            measured_y: acf.at(0, k as isize),
        })
        .collect();
    SurfaceStats {
        version: env!("CARGO_PKG_VERSION"),
        kind: kind_name(params.surface.kind),
        seed: (params.surface.kind == SurfaceKind::Random).then_some(params.surface.seed),
        note,
        grid: Grid {
            nx: surface.nx(),
            ny: surface.ny(),
            dx,
            dy,
        },
        target: target(params),
        measured: Measured {
            mean: m.mean,
            rms: m.rms,
            skewness: m.skewness,
            kurtosis: m.kurtosis,
            correlation_length_x: acf.correlation_length_x(),
            correlation_length_y: acf.correlation_length_y(),
        },
        acf: rows,
    }
}
