//! # hdi-surface: the disk's undulation
//!
//! Periodic height fields for rough-surface work: random Gaussian surfaces by
//! a moving-average filter, sinusoids, flat disks and user grids; a fast C¹
//! interpolant that gives the height and both slopes at any point; and the
//! statistics that check a surface (moments, autocorrelation, correlation
//! length, PSD). It stands alone: it knows nothing of sliders.
//!
//! It is not a general topography toolkit: no detrending, no non-periodic
//! grids, no contact mechanics.
//!
//! ## Quick start
//!
//! ```
//! use hdi_surface::{stats, HeightField, MovingAverage};
//!
//! // σ = 1 nm, λ = 10 Δx, exponential ACF, on a 256 × 128 grid of 2 µm.
//! let generator = MovingAverage { nx: 256, ny: 128, ..MovingAverage::default() };
//! let disk = generator.generate(42)?;
//! assert!((stats::rms(&disk) - 1e-9).abs() < 1e-21);
//!
//! // Height and slopes under a pad at X = 0.1 mm, Y = −3 µm (periodic).
//! let s = disk.sample(1e-4, -3e-6);
//! assert!(s.height.is_finite() && s.slope_x.is_finite() && s.slope_y.is_finite());
//! # Ok::<(), hdi_surface::SurfaceError>(())
//! ```
//!
//! ## Main items
//!
//! - [`HeightField`]: the trait the slider samples ([`Sample`]: height and
//!   slopes; [`HeightField::sample_many`] for several points at once).
//! - [`Surface`]: the periodic grid, with [`Interpolation`] (Catmull-Rom by
//!   default), [`Provenance`] and `.npy` input/output.
//! - Generators: [`MovingAverage`] (FFT filter, exact at every lag; a
//!   [`MovingAverageWorkspace`] keeps its plans and filter for the next surface),
//!   [`PatirFilter`] (Patir's one-sided filter, anisotropic, for comparison),
//!   [`Surface::sinusoidal`], [`Surface::flat`], [`Surface::from_heights`];
//!   analytic fields [`Sinusoid`] and [`Flat`].
//! - [`stats`]: moments, [`stats::Autocorrelation`], correlation length, radial PSD.
//!
//! ## Conventions
//!
//! - SI units: heights, spacings and coordinates in m, slopes dimensionless,
//!   wavenumbers in rad/m, PSD in m⁴.
//! - Node (i, j) — column i along X, row j along Y — sits at X = i Δx,
//!   Y = j Δy; heights are stored row-major, `heights[j * nx + i]`, so a
//!   `.npy` file has shape (ny, nx) (model.md §4).
//! - Grids are periodic with periods Lx = nx Δx, Ly = ny Δy; any coordinate,
//!   negative or far beyond a period, is taken modulo the periods.
//! - Catmull-Rom is Keys' cubic convolution with a = −1/2, separable in X and
//!   Y; the slopes returned are the exact derivatives of the same
//!   interpolant, continuous across cell edges.
//! - Correlation length λ: the lag where the target ACF falls to
//!   exp(−2.3) ≈ 10 %; λ* = λ/Δx.
//! - Randomness: `rand_chacha::ChaCha8Rng::seed_from_u64(seed)`, N(0, 1) by
//!   `rand_distr::StandardNormal`, drawn row by row; no entropy, no threads,
//!   and FFTs by rustfft's scalar kernels only, so a seed gives the same
//!   surface bit for bit everywhere.
//!
//! ## References
//!
//! - T. Matsuoka, S. Fukui, T. Kato, IEEE Trans. Magn., §VI (the disk of the
//!   paper this workspace reproduces), and the workspace's model.md §4.
//! - N. Patir, "A numerical procedure for random generation of rough
//!   surfaces", Wear 47 (1978) 263–277 (the paper's ref. \[20\]).
//! - Y. Z. Hu, K. Tonder, "Simulation of 3-D random rough surface by 2-D
//!   digital filter and Fourier analysis", Int. J. Mach. Tools Manufact. 32
//!   (1992) 83–90.
//! - R. Keys, "Cubic convolution interpolation for digital image
//!   processing", IEEE Trans. ASSP 29 (1981) 1153–1160.

mod acf;
mod error;
mod fft2;
mod field;
mod interpolation;
mod moving_average;
mod npy;
mod patir;
mod provenance;
mod sampled;
mod sinusoid;
pub mod stats;
mod surface;

pub use acf::{Acf, DECAY};
pub use error::SurfaceError;
pub use field::{Flat, HeightField, Sample};
pub use interpolation::Interpolation;
pub use moving_average::{MIN_PERIODS_IN_LAMBDA, MovingAverage, MovingAverageWorkspace};
pub use patir::{MAX_KERNEL, PatirFilter, PatirKernel};
pub use provenance::Provenance;
pub use sinusoid::Sinusoid;
pub use surface::Surface;

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
