//! The disk under the slider: the surface of the run's parameters, and its size
//! (model.md §4, §9).

use std::fmt;
use std::sync::Arc;

use hdi_surface::{HeightField, MovingAverage, MovingAverageWorkspace, Sample, Sinusoid, Surface};

use crate::error::SliderError;
use crate::params::{Params, SurfaceKind};

/// The disk surface a run samples: a height grid, an analytic field, or any height
/// field of the caller's.
///
/// A run shares its disk (`Arc<Disk>` in [`Simulation`](crate::Simulation) and
/// [`Tripad`](crate::Tripad)), so one disk serves many runs and threads without a copy.
#[derive(Clone)]
#[non_exhaustive]
pub enum Disk {
    /// A periodic height grid (random, user-supplied or read from a file).
    Grid(Surface),
    /// An analytic sinusoid, exact in height and slope.
    Sinusoid(Sinusoid),
    /// A flat disk, s = 0.
    Flat,
    /// A height field of the caller's: a measured disk with its own interpolation, a
    /// textured or patterned disk, a disk with a defect. It must be C¹ (model.md §4: a
    /// jump in the slope is a jump in the contact damping that no event marks); if it is
    /// piecewise, its [`HeightField::breakpoint_spacing`] says where its pieces meet, and
    /// the adaptive policy lands its steps there (`solver.land_on_cells`). The run's
    /// `surface` parameters are then only kept as the record.
    Custom(Arc<dyn HeightField + Send + Sync>),
}

impl Disk {
    /// A disk of the caller's height field ([`Disk::Custom`]; `HeightField` asks for
    /// `Send + Sync`, so the disk can be shared between threads).
    #[must_use]
    pub fn custom(field: impl HeightField + 'static) -> Disk {
        Disk::Custom(Arc::new(field))
    }
}

impl fmt::Debug for Disk {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Disk::Grid(s) => f.debug_tuple("Grid").field(s).finish(),
            Disk::Sinusoid(s) => f.debug_tuple("Sinusoid").field(s).finish(),
            Disk::Flat => f.write_str("Flat"),
            Disk::Custom(c) => f
                .debug_struct("Custom")
                .field("breakpoint_spacing", &c.breakpoint_spacing())
                .finish_non_exhaustive(),
        }
    }
}

impl Disk {
    /// The analytic and the caller's fields, out of line: with their arms in
    /// `Disk::sample`'s own body (the caller's a dynamic call), LLVM compiles the grid's
    /// path 26 instructions a sample longer (callgrind; a grid sample is some 380), and
    /// the grid is the hot path of every random-disk run. Their own sampling (a sin_cos,
    /// or the caller's code) dwarfs the one call more.
    #[inline(never)]
    fn sample_analytic(&self, x: f64, y: f64) -> Sample {
        match self {
            Disk::Grid(s) => s.sample(x, y),
            Disk::Sinusoid(s) => s.sample(x, y),
            Disk::Flat => Sample::default(),
            Disk::Custom(c) => c.sample(x, y),
        }
    }
}

impl HeightField for Disk {
    #[inline]
    fn sample(&self, x: f64, y: f64) -> Sample {
        if let Disk::Grid(s) = self {
            s.sample(x, y)
        } else {
            self.sample_analytic(x, y)
        }
    }

    fn height(&self, x: f64, y: f64) -> f64 {
        match self {
            Disk::Custom(c) => c.height(x, y),
            _ => self.sample(x, y).height,
        }
    }

    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        match self {
            Disk::Grid(s) => s.breakpoint_spacing(),
            Disk::Sinusoid(_) | Disk::Flat => None,
            Disk::Custom(c) => c.breakpoint_spacing(),
        }
    }
}

/// The smallest n ≥ `min` whose only prime factors are 2, 3 and 5 (fast FFT sizes).
#[must_use]
pub fn smooth_size(min: usize) -> usize {
    let mut n = min.max(1);
    loop {
        let mut m = n;
        for p in [2, 3, 5] {
            while m.is_multiple_of(p) {
                m /= p;
            }
        }
        if m == 1 {
            return n;
        }
        n += 1;
    }
}

/// Grid size (n_x, n_y) of the run's disk (model.md §4, §9): at least V·T + a long and
/// c + |U|·T wide, so the pads never come back to disk they have crossed, and at least
/// 8λ each way; rounded up to a fast FFT size. A size given in the parameters wins.
#[must_use]
pub fn grid_size(params: &Params) -> (usize, usize) {
    let f = &params.surface;
    let t = params.solver.duration;
    let lambda = f.lambda_star * f.dx;
    // A hair of slack so that 1 mm / 2 µm is 500 cells, not 501 by round-off.
    let cells = |len: f64, d: f64| (len / d - 1e-9).ceil().max(1.0) as usize;
    let long = params.disk.velocity * t + params.slider.length;
    let wide = params.slider.width + params.disk.seek_speed.abs() * t;
    let nx =
        f.nx.unwrap_or_else(|| smooth_size(cells(long, f.dx).max(cells(8.0 * lambda, f.dx))));
    let ny =
        f.ny.unwrap_or_else(|| smooth_size(cells(wide, f.dy).max(cells(8.0 * lambda, f.dy))));
    (nx, ny)
}

/// The largest random grid [`build_disk`] generates: 2^28 nodes, about 2 GiB for the
/// heights and the sampler's padded copy, and more for the FFT's work arrays.
pub const MAX_GRID_NODES: usize = 1 << 28;

/// Builds the disk of the run's parameters: generates a random surface, reads a file,
/// or sets up an analytic one. A random surface is generated on as many threads as the
/// machine has cores (`std::thread::available_parallelism`), with the same bits as on
/// one ([`MovingAverageWorkspace::with_threads`]).
///
/// # Errors
/// [`SliderError::Surface`] when generation or reading fails.
pub fn build_disk(params: &Params) -> Result<Disk, SliderError> {
    build_disk_with(params, &mut generation_workspace())
}

/// A fresh generation workspace on every core of the machine (one if their number
/// cannot be read).
pub(crate) fn generation_workspace() -> MovingAverageWorkspace {
    let cores = std::thread::available_parallelism().unwrap_or(std::num::NonZeroUsize::MIN);
    MovingAverageWorkspace::new().with_threads(cores)
}

/// Builds the disk of the run's parameters as [`build_disk`] does, bit for bit, with a
/// random surface generated in `workspace` ([`MovingAverage::generate_with`]): a thread
/// that builds many disks (a study's worker) keeps one workspace and reuses its FFT
/// plans and work arrays when the grid's shape repeats, and its filter when only the
/// rms and the seed change. The other kinds do not use it.
///
/// # Errors
/// As [`build_disk`].
pub fn build_disk_with(
    params: &Params,
    workspace: &mut MovingAverageWorkspace,
) -> Result<Disk, SliderError> {
    let f = &params.surface;
    match f.kind {
        SurfaceKind::Flat => Ok(Disk::Flat),
        SurfaceKind::Sinusoidal => Ok(Disk::Sinusoid(Sinusoid {
            amplitude: f.amplitude,
            wavelength: f.wavelength,
            phase: 0.0,
            amplitude_y: f.amplitude_y,
            wavelength_y: f.wavelength_y,
            phase_y: 0.0,
        })),
        SurfaceKind::Random => {
            let (nx, ny) = grid_size(params);
            if nx.saturating_mul(ny) > MAX_GRID_NODES {
                return Err(SliderError::GridTooLarge {
                    nx,
                    ny,
                    max: MAX_GRID_NODES,
                });
            }
            let generator = MovingAverage {
                rms: f.rms,
                lambda_star: f.lambda_star,
                acf: f.acf,
                nx,
                ny,
                dx: f.dx,
                dy: f.dy,
            };
            Ok(Disk::Grid(
                generator
                    .generate_with(f.seed, workspace)?
                    .with_interpolation(f.interpolation),
            ))
        }
        SurfaceKind::File => {
            let path = f.path.as_ref().ok_or(SliderError::MissingField {
                field: "surface.path",
                reason: "surface.kind = \"file\" needs the path of a .npy height grid",
            })?;
            let grid = Surface::read_npy(path, f.dx, f.dy)?;
            crate::limits::check_grid(path, &grid)?;
            Ok(Disk::Grid(grid.with_interpolation(f.interpolation)))
        }
    }
}

/// The disk of `params` as a grid: the run's own grid for the random and file kinds;
/// for the analytic kinds (sinusoidal, flat), their heights sampled at the nodes of a
/// grid of the run's size ([`grid_size`]), with a note that says so. A sinusoid whose
/// wavelength is a whole number of cells gets a whole number of waves in the period
/// (n rounded up), so that the grid's periodic statistics are the sinusoid's.
///
/// This is the grid that `hdi surface` writes: a run over an analytic kind samples the
/// field itself, never this grid.
///
/// # Errors
/// As [`build_disk`].
pub fn disk_grid(params: &Params) -> Result<(Surface, Option<String>), SliderError> {
    let disk = build_disk(params)?;
    let f = &params.surface;
    let (mut nx, mut ny) = grid_size(params);
    if let Disk::Grid(s) = disk {
        return Ok((s, None));
    }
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
    let grid = Surface::from_field(&disk, nx, ny, f.dx, f.dy)?;
    let note = format!(
        "the {} surface is analytic in a run; here it is sampled at the nodes of a {nx} x {ny} grid of {:e} x {:e} m",
        f.kind.name(),
        f.dx,
        f.dy
    );
    Ok((grid, Some(note)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_too_long_for_memory_is_refused() {
        // 1 s at 10 m/s is 10 m of track: 5e6 cells by 500, far past 2^28 nodes.
        let mut p = Params::paper_baseline();
        p.solver.duration = 1.0;
        let e = build_disk(&p).unwrap_err();
        assert!(matches!(e, SliderError::GridTooLarge { .. }), "{e}");
        assert!(e.to_string().contains("solver.duration"), "{e}");
    }

    #[test]
    fn smooth_sizes() {
        assert_eq!(smooth_size(4625), 4800);
        assert_eq!(smooth_size(500), 500);
        assert_eq!(smooth_size(7), 8);
        assert_eq!(smooth_size(1), 1);
    }

    #[test]
    fn baseline_grid_covers_the_track() {
        // 10 m/s × 0.8 ms + 1.25 mm = 9.25 mm = 4625 cells of 2 µm → 4800; 1 mm wide =
        // 500 cells, more than 8λ = 80 cells.
        assert_eq!(grid_size(&Params::paper_baseline()), (4800, 500));
        let mut p = Params::paper_baseline();
        p.surface.lambda_star = 80.0;
        // 8λ = 640 cells across.
        assert_eq!(grid_size(&p).1, 640);
    }
}
