//! Statistics of a surface's node heights: moments, the autocorrelation at
//! every lag (by FFT), the correlation length and the radially averaged PSD.
//!
//! Every statistic is of the periodic grid as it is: averages run over the
//! nx · ny nodes with equal weight, lags wrap around the periods.

use std::f64::consts::TAU;

use crate::Surface;
use crate::fft2::Fft2;

/// The first four moments of the heights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Mean height s̄ \[m\].
    pub mean: f64,
    /// Rms about the mean, Rq = √(⟨(s − s̄)²⟩) \[m\].
    pub rms: f64,
    /// Skewness ⟨(s − s̄)³⟩ / Rq³ \[-\]; 0 for a Gaussian surface, NaN if Rq = 0.
    pub skewness: f64,
    /// Kurtosis ⟨(s − s̄)⁴⟩ / Rq⁴ \[-\] (not the excess); 3 for a Gaussian
    /// surface, NaN if Rq = 0.
    pub kurtosis: f64,
}

/// Mean, rms, skewness and kurtosis of the node heights, in two passes.
#[must_use]
pub fn moments(surface: &Surface) -> Moments {
    let h = surface.heights();
    let n = h.len() as f64;
    let mean = h.iter().sum::<f64>() / n;
    let (mut m2, mut m3, mut m4) = (0.0, 0.0, 0.0);
    for &v in h {
        let d = v - mean;
        let d2 = d * d;
        m2 += d2;
        m3 += d2 * d;
        m4 += d2 * d2;
    }
    let (m2, m3, m4) = (m2 / n, m3 / n, m4 / n);
    let (skewness, kurtosis) = if m2 > 0.0 {
        (m3 / m2.powf(1.5), m4 / (m2 * m2))
    } else {
        (f64::NAN, f64::NAN)
    };
    Moments {
        mean,
        rms: m2.sqrt(),
        skewness,
        kurtosis,
    }
}

/// Mean height s̄ \[m\].
#[must_use]
pub fn mean(surface: &Surface) -> f64 {
    moments(surface).mean
}

/// Rms about the mean Rq \[m\].
#[must_use]
pub fn rms(surface: &Surface) -> f64 {
    moments(surface).rms
}

/// Skewness \[-\] (0 for Gaussian; NaN for a constant surface).
#[must_use]
pub fn skewness(surface: &Surface) -> f64 {
    moments(surface).skewness
}

/// Kurtosis \[-\] (3 for Gaussian; NaN for a constant surface).
#[must_use]
pub fn kurtosis(surface: &Surface) -> f64 {
    moments(surface).kurtosis
}

/// The circular autocovariance of a surface at every node lag, by FFT:
/// c(p, q) = ⟨(s(i, j) − s̄)(s(i + p, j + q) − s̄)⟩ over all nodes, indices
/// wrapping around the periods.
#[derive(Debug, Clone, PartialEq)]
pub struct Autocorrelation {
    nx: usize,
    ny: usize,
    dx: f64,
    dy: f64,
    /// c(p, q) at `q * nx + p` \[m²\].
    covariance: Vec<f64>,
}

impl Autocorrelation {
    /// The autocovariance of `surface`, by two FFTs (Wiener–Khinchin).
    #[must_use]
    pub fn of(surface: &Surface) -> Autocorrelation {
        let (nx, ny) = (surface.nx(), surface.ny());
        let n = (nx * ny) as f64;
        let mean = mean(surface);
        let mut field: Vec<f64> = surface.heights().iter().map(|h| h - mean).collect();
        let mut fft = Fft2::new(nx, ny);
        fft.filter(
            &mut field,
            |_| {},
            |_, column| {
                for x in column {
                    *x = (x.norm_sqr() / (n * n)).into();
                }
            },
        );
        Autocorrelation {
            nx,
            ny,
            dx: surface.dx(),
            dy: surface.dy(),
            covariance: field,
        }
    }

    /// Autocovariance c(p, q) \[m²\] at node lag (p, q) (p along X), taken
    /// modulo the grid.
    #[must_use]
    pub fn covariance(&self, p: isize, q: isize) -> f64 {
        let p = p.rem_euclid(self.nx as isize) as usize;
        let q = q.rem_euclid(self.ny as isize) as usize;
        self.covariance[q * self.nx + p]
    }

    /// Variance c(0, 0) = Rq² \[m²\].
    #[must_use]
    pub fn variance(&self) -> f64 {
        self.covariance[0]
    }

    /// Normalised autocorrelation ρ(p, q) = c(p, q)/c(0, 0) \[-\] at node lag
    /// (p, q); 0 at every lag but (0, 0) for a constant surface.
    #[must_use]
    pub fn at(&self, p: isize, q: isize) -> f64 {
        let v = self.variance();
        let c = self.covariance(p, q);
        if v > 0.0 {
            c / v
        } else if p.rem_euclid(self.nx as isize) == 0 && q.rem_euclid(self.ny as isize) == 0 {
            1.0
        } else {
            0.0
        }
    }

    /// ρ at the lag vector (ℓx, ℓy) \[m\], bilinear between node lags.
    #[must_use]
    pub fn at_lag(&self, lx: f64, ly: f64) -> f64 {
        let (u, v) = (lx / self.dx, ly / self.dy);
        let (p, q) = (u.floor(), v.floor());
        let (tx, ty) = (u - p, v - q);
        let (p, q) = (p as isize, q as isize);
        let bottom = self.at(p, q) * (1.0 - tx) + self.at(p + 1, q) * tx;
        let top = self.at(p, q + 1) * (1.0 - tx) + self.at(p + 1, q + 1) * tx;
        bottom * (1.0 - ty) + top * ty
    }

    /// Correlation length along X \[m\]: the first lag where ρ(p, 0) falls to
    /// 0.1, interpolated between nodes linearly in ln ρ (exact for an
    /// exponential ACF). `None` if ρ stays above 0.1 over half the period.
    #[must_use]
    pub fn correlation_length_x(&self) -> Option<f64> {
        ten_percent(|p| self.at(p, 0), self.nx / 2).map(|l| l * self.dx)
    }

    /// Correlation length along Y \[m\], as [`correlation_length_x`](Self::correlation_length_x).
    #[must_use]
    pub fn correlation_length_y(&self) -> Option<f64> {
        ten_percent(|q| self.at(0, q), self.ny / 2).map(|l| l * self.dy)
    }
}

/// The autocorrelation of `surface` at every lag (see [`Autocorrelation`]).
#[must_use]
pub fn autocorrelation(surface: &Surface) -> Autocorrelation {
    Autocorrelation::of(surface)
}

/// Correlation lengths λx, λy \[m\] (10 % decay along each axis).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorrelationLength {
    /// Along X \[m\]; `None` if the ACF stays above 0.1 over half the period.
    pub x: Option<f64>,
    /// Along Y \[m\]; `None` likewise.
    pub y: Option<f64>,
}

/// Correlation lengths of `surface` along X and Y (10 % decay).
#[must_use]
pub fn correlation_length(surface: &Surface) -> CorrelationLength {
    let acf = Autocorrelation::of(surface);
    CorrelationLength {
        x: acf.correlation_length_x(),
        y: acf.correlation_length_y(),
    }
}

/// Lag in cells where `rho` first reaches 0.1, searching lags 1..=limit.
fn ten_percent(rho: impl Fn(isize) -> f64, limit: usize) -> Option<f64> {
    let level = 0.1;
    let mut previous = rho(0);
    for k in 1..=limit as isize {
        let r = rho(k);
        if r <= level {
            let t = if r > 0.0 && previous > 0.0 {
                (previous.ln() - level.ln()) / (previous.ln() - r.ln())
            } else {
                (previous - level) / (previous - r)
            };
            return Some((k - 1) as f64 + t);
        }
        previous = r;
    }
    None
}

/// One annulus of the radially averaged power spectral density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PsdBin {
    /// Mean wavenumber |q| of the bin's modes \[rad/m\].
    pub q: f64,
    /// Mean PSD C(q) of the bin's modes \[m⁴\].
    pub psd: f64,
    /// Number of modes averaged.
    pub count: usize,
}

/// The radially averaged PSD of the heights.
///
/// C(q) = Δx Δy |Σ (s − s̄) e^{−i q·r}|² / (nx ny) \[m⁴\] at the grid's wave
/// vectors q = 2π (kx/Lx, ky/Ly), normalised so that
/// Rq² = Σ_q C(q) / (Lx Ly). Modes are binned by |q| in annuli of width
/// Δq = 2π / min(Lx, Ly) centred on multiples of Δq; q = 0 is left out (it
/// holds the mean). Empty annuli are left out.
#[must_use]
pub fn radial_psd(surface: &Surface) -> Vec<PsdBin> {
    let (nx, ny) = (surface.nx(), surface.ny());
    let (lx, ly) = (surface.period_x(), surface.period_y());
    let mean = mean(surface);
    let mut field: Vec<f64> = surface.heights().iter().map(|h| h - mean).collect();
    let mut fft = Fft2::new(nx, ny);
    let scale = surface.dx() * surface.dy() / (nx * ny) as f64;
    let dq = TAU / lx.min(ly);
    let q_max = (TAU * (nx / 2) as f64 / lx).hypot(TAU * (ny / 2) as f64 / ly);
    let bins = (q_max / dq).round() as usize + 2;
    let mut sum_q = vec![0.0; bins];
    let mut sum_c = vec![0.0; bins];
    let mut counts = vec![0usize; bins];
    fft.visit_spectrum(&mut field, |kx, column| {
        // Columns 0 < kx < nx/2 stand for the mirrored mode (−kx, −ky) too.
        let weight = if kx == 0 || 2 * kx == nx { 1 } else { 2 };
        let qx = TAU * kx as f64 / lx;
        for (ky, x) in column.iter().enumerate() {
            if kx == 0 && ky == 0 {
                continue;
            }
            let signed = if 2 * ky <= ny {
                ky as f64
            } else {
                ky as f64 - ny as f64
            };
            let q = qx.hypot(TAU * signed / ly);
            let b = ((q / dq).round() as usize).min(bins - 1);
            let c = x.norm_sqr() * scale;
            sum_q[b] += weight as f64 * q;
            sum_c[b] += weight as f64 * c;
            counts[b] += weight;
        }
    });
    (0..bins)
        .filter(|&b| counts[b] > 0)
        .map(|b| PsdBin {
            q: sum_q[b] / counts[b] as f64,
            psd: sum_c[b] / counts[b] as f64,
            count: counts[b],
        })
        .collect()
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn ten_percent_interpolates_in_log() {
        // ρ = exp(−k/2) reaches 0.1 at k = 2 ln 10 exactly.
        let l = ten_percent(|k| (-(k as f64) / 2.0).exp(), 50).unwrap();
        assert!((l - 2.0 * std::f64::consts::LN_10).abs() < 1e-12);
        assert_eq!(ten_percent(|_| 0.5, 50), None);
    }
}
