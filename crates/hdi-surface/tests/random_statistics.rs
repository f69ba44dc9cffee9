//! The moving-average generator against its targets (issue 3): rms, the ACF
//! at 0.5 λ, λ and 2 λ along X, Y and both diagonals, skewness, kurtosis and
//! the correlation length, for σ = 1 nm and λ* = 4, 10 and 80.
//!
//! How the tolerances are derived. Each check averages M independent
//! surfaces of N nodes. For a Gaussian field with normalised ACF ρ, summed
//! over every lag vector k of the periodic grid (ρ_k from the target, taken
//! to the nearest image):
//!
//! - the sample ACF ρ̂(τ) has Bartlett's variance
//!   (1/N) Σ_k \[ρ_k² + ρ_{k+τ} ρ_{k−τ} − 4 ρ_τ ρ_k ρ_{k−τ} + 2 ρ_τ² ρ_k²\],
//!   and, because the sample mean is removed, a bias −b (1 − ρ_τ) with
//!   b = Σ_k ρ_k / N = Var(mean)/σ²;
//! - skewness has variance 6 Σ_k ρ_k³ / N and kurtosis 24 Σ_k ρ_k⁴ / N
//!   (Isserlis' theorem; the terms linear and quadratic in ρ are taken out by
//!   removing the mean and dividing by the sample variance). Both reduce to
//!   the textbook 6/N and 24/N for white noise;
//! - the 10 % crossing λ̂ moves by δρ / |ρ'(λ)|, so its standard error is
//!   SE(ρ̂(λ)) / |ρ'(λ)| and its bias b (1 − 0.1) / |ρ'(λ)|.
//!
//! The mean over M surfaces has standard error SE/√M. Every check allows
//! Z = 4.5 standard errors (two-sided p ≈ 7e-6 each; with ≈ 60 checks the
//! chance that a correct generator fails somewhere is below 1e-3). The seeds
//! are fixed, so the test is deterministic; a generator that misses the
//! target by more than a few standard errors fails it.

use hdi_surface::stats::{self, Autocorrelation};
use hdi_surface::{Acf, MovingAverage, Surface};

/// Standard errors allowed on every check (see the file's doc).
const Z: f64 = 4.5;

/// Target ρ on the periodic lag grid, nearest image, row-major `q * nx + p`.
fn target_grid(g: &MovingAverage) -> Vec<f64> {
    let mut rho = Vec::with_capacity(g.nx * g.ny);
    for q in 0..g.ny {
        for p in 0..g.nx {
            let (p, q) = (p.min(g.nx - p) as f64, q.min(g.ny - q) as f64);
            rho.push(g.acf.correlation((p * g.dx).hypot(q * g.dy), g.lambda()));
        }
    }
    rho
}

struct Theory<'a> {
    g: &'a MovingAverage,
    rho: Vec<f64>,
    n: f64,
}

impl Theory<'_> {
    fn at(&self, p: isize, q: isize) -> f64 {
        let p = p.rem_euclid(self.g.nx as isize) as usize;
        let q = q.rem_euclid(self.g.ny as isize) as usize;
        self.rho[q * self.g.nx + p]
    }

    /// b = Σ ρ_k / N: the variance of the sample mean over σ².
    fn mean_bias(&self) -> f64 {
        self.rho.iter().sum::<f64>() / self.n
    }

    /// Expected sample ACF at lag (p, q), mean removed.
    fn expected_acf(&self, p: isize, q: isize) -> f64 {
        let r = self.at(p, q);
        r - self.mean_bias() * (1.0 - r)
    }

    /// Bartlett's standard error of ρ̂ at lag τ = (p, q), one surface.
    fn acf_se(&self, p: isize, q: isize) -> f64 {
        let rt = self.at(p, q);
        let mut sum = 0.0;
        for kq in 0..self.g.ny as isize {
            for kp in 0..self.g.nx as isize {
                let rk = self.at(kp, kq);
                let minus = self.at(kp - p, kq - q);
                let plus = self.at(kp + p, kq + q);
                sum += rk * rk + plus * minus - 4.0 * rt * rk * minus + 2.0 * rt * rt * rk * rk;
            }
        }
        (sum.max(0.0) / self.n).sqrt()
    }

    fn power_sum(&self, k: i32) -> f64 {
        self.rho.iter().map(|r| r.powi(k)).sum()
    }
}

/// Lag vectors (p, q) of about `cells` cells along X, Y and both diagonals.
fn lags(cells: f64) -> [(isize, isize); 4] {
    let l = cells.round() as isize;
    let d = (cells / std::f64::consts::SQRT_2).round() as isize;
    [(l, 0), (0, l), (d, d), (d, -d)]
}

fn check(g: &MovingAverage, seeds: &[u64]) {
    check_against(g, g, seeds);
}

/// Generates with `actual` and checks against the targets of `g`.
fn check_against(g: &MovingAverage, actual: &MovingAverage, seeds: &[u64]) {
    let theory = Theory {
        g,
        rho: target_grid(g),
        n: (g.nx * g.ny) as f64,
    };
    let m = seeds.len() as f64;
    let surfaces: Vec<Surface> = seeds.iter().map(|&s| actual.generate(s).unwrap()).collect();
    let acfs: Vec<Autocorrelation> = surfaces.iter().map(Autocorrelation::of).collect();
    let label = format!(
        "λ* = {}, {:?}, {} × {}, M = {}",
        g.lambda_star,
        g.acf,
        g.nx,
        g.ny,
        seeds.len()
    );

    for s in &surfaces {
        let mo = stats::moments(s);
        // Rescaled to σ exactly: rounding of sums of N squares, N ε ≈ 1e-10
        // relative at most for N = 1e6 (pairwise error is far smaller).
        assert!(
            (mo.rms / g.rms - 1.0).abs() < 1e-10,
            "{label}: rms {}",
            mo.rms
        );
        // The mean is removed: what is left is rounding, ≲ N ε σ.
        assert!(mo.mean.abs() < 1e-9 * g.rms, "{label}: mean {}", mo.mean);
    }

    // ACF at 0.5 λ, λ and 2 λ in four directions.
    for cells in [0.5, 1.0, 2.0].map(|f| f * g.lambda_star) {
        for (p, q) in lags(cells) {
            let measured = acfs.iter().map(|a| a.at(p, q)).sum::<f64>() / m;
            let expected = theory.expected_acf(p, q);
            let tolerance = Z * theory.acf_se(p, q) / m.sqrt();
            assert!(
                (measured - expected).abs() <= tolerance,
                "{label}: ρ̂({p}, {q}) = {measured:.4}, expected {expected:.4} ± {tolerance:.4}"
            );
        }
    }

    // Skewness and kurtosis.
    let skew = surfaces.iter().map(stats::skewness).sum::<f64>() / m;
    let kurt = surfaces.iter().map(stats::kurtosis).sum::<f64>() / m;
    let skew_tol = Z * (6.0 * theory.power_sum(3) / theory.n).sqrt() / m.sqrt();
    let kurt_tol = Z * (24.0 * theory.power_sum(4) / theory.n).sqrt() / m.sqrt();
    assert!(
        skew.abs() <= skew_tol,
        "{label}: skewness {skew:.4} ± {skew_tol:.4}"
    );
    assert!(
        (kurt - 3.0).abs() <= kurt_tol,
        "{label}: kurtosis {kurt:.4} ± {kurt_tol:.4}"
    );

    // Correlation length along X and Y.
    let lambda = g.lambda();
    let slope = match g.acf {
        // |dρ/dr| where ρ = 0.1: 2.3 · 0.1 / λ (exponential), 2 · 2.3 · r · 0.1 / λ² (Gaussian).
        Acf::Exponential => 0.23 / lambda,
        _ => 2.0 * 0.23 * g.acf.ten_percent_lag(lambda) / (lambda * lambda),
    };
    let l = g.lambda_star.round() as isize;
    let expected = g.acf.ten_percent_lag(lambda) - theory.mean_bias() * 0.9 / slope;
    for (axis, se_lag) in [("x", (l, 0)), ("y", (0, l))] {
        let measured = acfs
            .iter()
            .map(|a| {
                if axis == "x" {
                    a.correlation_length_x()
                } else {
                    a.correlation_length_y()
                }
                .expect("the ACF falls to 10 % within half a period")
            })
            .sum::<f64>()
            / m;
        let tolerance = Z * theory.acf_se(se_lag.0, se_lag.1) / slope / m.sqrt();
        assert!(
            (measured - expected).abs() <= tolerance,
            "{label}: λ_{axis} = {measured:e}, expected {expected:e} ± {tolerance:e}"
        );
    }
}

fn generator(lambda_star: f64, n: usize) -> MovingAverage {
    MovingAverage {
        rms: 1e-9,
        lambda_star,
        acf: Acf::Exponential,
        nx: n,
        ny: n,
        dx: 2e-6,
        dy: 2e-6,
    }
}

#[test]
fn exponential_lambda_star_4() {
    check(&generator(4.0, 128), &[1, 2, 3, 4]);
}

#[test]
fn exponential_lambda_star_10() {
    check(&generator(10.0, 256), &[5, 6, 7, 8]);
}

#[test]
fn exponential_lambda_star_80() {
    // 8 λ = 640 cells: 1024 is the smallest power of two that holds it.
    check(&generator(80.0, 1024), &[9, 10, 11, 12]);
}

#[test]
fn gaussian_lambda_star_10_on_a_rectangular_grid() {
    let g = MovingAverage {
        acf: Acf::Gaussian,
        nx: 512,
        ny: 128,
        ..generator(10.0, 0)
    };
    check(&g, &[13, 14]);
}

/// A statistic that cannot fail would be no test: surfaces with λ* = 15
/// checked against λ* = 10 must fail (ρ(λ) is then 0.22, not 0.10, some
/// six standard errors away).
#[test]
#[should_panic(expected = "ρ̂")]
fn a_wrong_correlation_length_is_caught() {
    check_against(&generator(10.0, 256), &generator(15.0, 256), &[5, 6, 7, 8]);
}
