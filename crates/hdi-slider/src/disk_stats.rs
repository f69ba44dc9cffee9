//! The statistics of a run's disk against the targets of its kind: what
//! `surface_stats.json` holds (`hdi surface`), and what a notebook reads.

use hdi_surface::{Sinusoid, Surface, stats};

use crate::params::{Params, SurfaceKind};

/// The shape and spacing of a disk grid.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Grid {
    /// Columns along X.
    pub nx: usize,
    /// Rows along Y.
    pub ny: usize,
    /// Spacing Δx \[m\].
    pub dx: f64,
    /// Spacing Δy \[m\].
    pub dy: f64,
}

/// What the surface's kind promises (`None`: the kind sets no target, e.g. a file).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Target {
    /// rms \[m\].
    pub rms: Option<f64>,
    /// Skewness \[-\].
    pub skewness: Option<f64>,
    /// Kurtosis \[-\] (3 for Gaussian, 1.5 for a single sinusoid).
    pub kurtosis: Option<f64>,
    /// Correlation length λ = λ* Δx \[m\] (random kinds): the target ACF is
    /// exp(-2.3) = 0.1003 there.
    pub correlation_length: Option<f64>,
    /// Lag where the target ACF is exactly 0.1 \[m\], to compare with the measured
    /// correlation lengths (found the same way): λ ln 10 / 2.3 (exponential).
    pub ten_percent_lag: Option<f64>,
}

/// What the grid has.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Measured {
    /// Mean height \[m\].
    pub mean: f64,
    /// rms about the mean \[m\].
    pub rms: f64,
    /// Skewness \[-\] (null for a flat grid).
    pub skewness: f64,
    /// Kurtosis \[-\] (null for a flat grid).
    pub kurtosis: f64,
    /// Correlation length along X \[m\] (null when the ACF stays above 0.1).
    pub correlation_length_x: Option<f64>,
    /// Correlation length along Y \[m\].
    pub correlation_length_y: Option<f64>,
}

/// The normalised ACF at one lag along X and along Y.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct AcfRow {
    /// Lag in cells \[-\].
    pub lag_cells: usize,
    /// Lag along X, lag_cells · Δx \[m\].
    pub lag_x: f64,
    /// Lag along Y, lag_cells · Δy \[m\].
    pub lag_y: f64,
    /// Target ρ at lag_x along X \[-\].
    pub target_x: Option<f64>,
    /// Measured ρ(lag_cells, 0) \[-\].
    pub measured_x: f64,
    /// Target ρ at lag_y along Y \[-\].
    pub target_y: Option<f64>,
    /// Measured ρ(0, lag_cells) \[-\].
    pub measured_y: f64,
}

/// The statistics of a disk grid against its kind's targets (`surface_stats.json`).
/// Units: SI.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DiskStats {
    /// Version of hdi that wrote the file.
    pub version: &'static str,
    /// Surface kind (`random`, `sinusoidal`, `flat`, `file`).
    pub kind: &'static str,
    /// Seed of a random surface.
    pub seed: Option<u64>,
    /// How the grid was made, when it is not the run's own grid.
    pub note: Option<String>,
    /// The grid measured (`surface.npy`).
    pub grid: Grid,
    /// The targets of the kind.
    pub target: Target,
    /// The grid's statistics.
    pub measured: Measured,
    /// The ACF at a few lags.
    pub acf: Vec<AcfRow>,
}

/// The sinusoid of the parameters (kind `sinusoidal`).
fn sinusoid(params: &Params) -> Sinusoid {
    let f = &params.surface;
    Sinusoid::along_x(f.amplitude, f.wavelength).with_y_wave(f.amplitude_y, f.wavelength_y)
}

/// The target correlation ρ \[-\] at lag `l` \[m\] along X (`along_x`) or Y, if the
/// kind has one.
#[must_use]
pub fn target_acf(params: &Params, l: f64, along_x: bool) -> Option<f64> {
    let f = &params.surface;
    match f.kind {
        SurfaceKind::Random => Some(f.acf.correlation(l, f.lambda_star * f.dx)),
        SurfaceKind::Sinusoidal => {
            let (lx, ly) = if along_x { (l, 0.0) } else { (0.0, l) };
            sinusoid(params).correlation(lx, ly)
        }
        _ => None,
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
                ten_percent_lag: Some(f.acf.ten_percent_lag(lambda)),
            }
        }
        SurfaceKind::Sinusoidal => {
            let s = sinusoid(params);
            Target {
                rms: Some(s.rms()),
                skewness: (s.variance() > 0.0).then_some(0.0),
                kurtosis: s.kurtosis(),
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
        _ => Target {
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

/// The statistics of `surface`, the disk grid of `params` ([`disk_grid`](crate::disk_grid)),
/// with an optional `note` on how the grid was made.
#[must_use]
pub fn disk_stats(params: &Params, surface: &Surface, note: Option<String>) -> DiskStats {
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
    DiskStats {
        version: env!("CARGO_PKG_VERSION"),
        kind: params.surface.kind.name(),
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
