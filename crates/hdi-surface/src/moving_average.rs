//! Random Gaussian surfaces by the FFT moving-average filter (Patir 1978 as
//! the paper's ref. \[20\], built exact at every lag after Hu & Tonder 1992).

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

use crate::error::{count, positive};
use crate::fft2::Fft2;
use crate::{Acf, Provenance, Surface, SurfaceError};

/// Smallest period in correlation lengths along each axis (model.md §4).
pub const MIN_PERIODS_IN_LAMBDA: f64 = 8.0;

/// A homogeneous Gaussian random surface of rms σ and autocorrelation
/// C(r) = σ² ρ(r/λ), λ = λ* Δx, as a moving average of independent N(0, 1)
/// numbers computed by FFT.
///
/// The filter is exact at every lag of the periodic grid: C is sampled on the
/// full symmetric lag grid (lags taken to the nearest image), its DFT S is
/// clipped at zero and square-rooted, and the surface is the inverse DFT of
/// DFT(η)·√S (model.md §4; Hu & Tonder, Int. J. Mach. Tools Manufact. 32
/// (1992) 83–90). The mean is then removed and the heights rescaled so that
/// their rms is exactly σ.
///
/// The defaults are the paper's baseline on a 4096 × 512 grid: σ = 1 nm,
/// λ* = 10, exponential ACF, Δx = Δy = 2 µm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingAverage {
    /// Rms of the heights σ \[m\]; finite, > 0. Default 1e-9.
    pub rms: f64,
    /// Correlation length in grid spacings λ* = λ/Δx \[-\]; finite, > 0. Default 10.
    pub lambda_star: f64,
    /// Shape of the autocorrelation. Default exponential.
    pub acf: Acf,
    /// Nodes along X; nx Δx ≥ 8 λ. Default 4096.
    pub nx: usize,
    /// Nodes along Y; ny Δy ≥ 8 λ. Default 512.
    pub ny: usize,
    /// Grid spacing along X Δx \[m\]; finite, > 0. Default 2e-6.
    pub dx: f64,
    /// Grid spacing along Y Δy \[m\]; finite, > 0. Default 2e-6.
    pub dy: f64,
}

impl Default for MovingAverage {
    fn default() -> Self {
        MovingAverage {
            rms: 1e-9,         // model.md §10
            lambda_star: 10.0, // model.md §10
            acf: Acf::Exponential,
            nx: 4096,
            ny: 512,
            dx: 2e-6, // model.md §10
            dy: 2e-6, // model.md §10
        }
    }
}

impl MovingAverage {
    /// Correlation length λ = λ* Δx \[m\].
    #[must_use]
    pub fn lambda(&self) -> f64 {
        self.lambda_star * self.dx
    }

    /// Checks every field's range and the grid's size (≥ 8 λ each way).
    ///
    /// # Errors
    /// [`SurfaceError::InvalidParameter`], [`SurfaceError::InvalidCount`] or
    /// [`SurfaceError::GridTooSmall`], naming the first bad field.
    pub fn validate(&self) -> Result<(), SurfaceError> {
        validate_random(
            self.rms,
            self.lambda_star,
            self.nx,
            self.ny,
            self.dx,
            self.dy,
        )
    }

    /// The normalised target correlation ρ at node lag (di, dj), taken to the
    /// nearest periodic image.
    fn target(&self, di: usize, dj: usize) -> f64 {
        let di = di.min(self.nx - di) as f64;
        let dj = dj.min(self.ny - dj) as f64;
        let r = (di * self.dx).hypot(dj * self.dy);
        self.acf.correlation(r, self.lambda())
    }

    /// Generates the surface of stream `seed` (ChaCha8, N(0, 1) by
    /// `rand_distr::StandardNormal`, drawn row by row): the same seed gives
    /// the same heights bit for bit on any machine.
    ///
    /// # Errors
    /// As [`validate`](Self::validate).
    pub fn generate(&self, seed: u64) -> Result<Surface, SurfaceError> {
        self.validate()?;
        let (nx, ny) = (self.nx, self.ny);
        let mut fft = Fft2::new(nx, ny);

        // Filter amplitude √S from the DFT of the symmetric lag grid. S is real
        // (C is even), up to rounding; negatives come only from truncation.
        let mut lags: Vec<f64> = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| (i, j)))
            .map(|(i, j)| self.target(i, j))
            .collect();
        let mut filter = fft.spectrum_vec();
        fft.forward(&mut lags, &mut filter);
        let amplitude: Vec<f64> = filter.iter().map(|s| s.re.max(0.0).sqrt()).collect();

        let mut heights = white_noise(nx * ny, seed);
        let mut spectrum = filter; // reuse the allocation
        fft.forward(&mut heights, &mut spectrum);
        for (x, a) in spectrum.iter_mut().zip(&amplitude) {
            *x *= *a;
        }
        fft.inverse(&mut spectrum, &mut heights);
        normalise(&mut heights, self.rms);
        Surface::with_provenance(
            nx,
            ny,
            self.dx,
            self.dy,
            heights,
            Provenance::MovingAverage {
                params: *self,
                seed,
            },
        )
    }
}

/// The shared checks of the random generators.
pub(crate) fn validate_random(
    rms: f64,
    lambda_star: f64,
    nx: usize,
    ny: usize,
    dx: f64,
    dy: f64,
) -> Result<(), SurfaceError> {
    positive("rms", rms)?;
    positive("lambda_star", lambda_star)?;
    count("nx", nx)?;
    count("ny", ny)?;
    positive("dx", dx)?;
    positive("dy", dy)?;
    let required = MIN_PERIODS_IN_LAMBDA * lambda_star * dx;
    for (axis, cells, d) in [("x", nx, dx), ("y", ny, dy)] {
        let length = cells as f64 * d;
        if length < required {
            return Err(SurfaceError::GridTooSmall {
                axis,
                cells,
                length,
                required,
                required_cells: (required / d).ceil() as usize,
            });
        }
    }
    Ok(())
}

/// `n` independent N(0, 1) numbers of the ChaCha8 stream `seed`.
pub(crate) fn white_noise(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(|_| StandardNormal.sample(&mut rng)).collect()
}

/// Removes the mean and rescales the heights to rms exactly `rms`.
pub(crate) fn normalise(heights: &mut [f64], rms: f64) {
    let n = heights.len() as f64;
    let mean = heights.iter().sum::<f64>() / n;
    let mut sum_sq = 0.0;
    for h in heights.iter_mut() {
        *h -= mean;
        sum_sq += *h * *h;
    }
    let measured = (sum_sq / n).sqrt();
    // A field of white noise filtered by a non-zero filter is non-zero with
    // probability one; a zero field (1 × 1 grid) stays zero rather than NaN.
    if measured > 0.0 {
        let scale = rms / measured;
        heights.iter_mut().for_each(|h| *h *= scale);
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn target_uses_the_nearest_image() {
        let m = MovingAverage {
            nx: 64,
            ny: 32,
            lambda_star: 4.0,
            ..MovingAverage::default()
        };
        assert!((m.target(0, 0) - 1.0).abs() < 1e-15);
        // Lag 63 along X is lag −1, lag 31 along Y is −1.
        assert_eq!(m.target(63, 0), m.target(1, 0));
        assert_eq!(m.target(0, 31), m.target(0, 1));
        assert_eq!(m.target(1, 0), m.target(0, 1));
        assert!((m.target(4, 0) - (-2.3f64).exp()).abs() < 1e-15);
    }

    /// Golden values of the noise stream, bit for bit: ChaCha8 seeded by
    /// `seed_from_u64(2024)`, N(0, 1) by `rand_distr::StandardNormal`. If a
    /// dependency update (rand_chacha, rand_core, rand_distr) changes them,
    /// every seeded surface changes: that must be noticed, said in the
    /// changelog, and these values updated on purpose, never silently.
    #[test]
    fn white_noise_stream_is_pinned() {
        let got = white_noise(4, 2024);
        let bits: Vec<u64> = got.iter().map(|v| v.to_bits()).collect();
        // -0.6944943615633552, 1.3842309356194527, 0.4394312270914235, 1.5123619710948333
        assert_eq!(
            bits,
            [
                0xbfe6394c3d4578ea,
                0x3ff625cf56698d70,
                0x3fdc1fa4274cb95b,
                0x3ff832a277591000
            ]
        );
    }

    #[test]
    fn normalise_gives_zero_mean_and_exact_rms() {
        let mut h: Vec<f64> = (0..1000).map(|k| f64::from(k).sin() + 3.0).collect();
        normalise(&mut h, 2e-9);
        let mean = h.iter().sum::<f64>() / 1000.0;
        let rms = (h.iter().map(|x| x * x).sum::<f64>() / 1000.0).sqrt();
        // Sums of 1000 terms: relative rounding ≈ 1000 ε ≈ 2e-13.
        assert!(mean.abs() < 1e-21);
        assert!((rms / 2e-9 - 1.0).abs() < 1e-13);
    }
}
