//! Patir's one-sided (quarter-plane) moving-average filter, solved by
//! Newton's method (N. Patir, Wear 47 (1978) 263–277): the documented
//! alternative to [`MovingAverage`](crate::MovingAverage), for small kernels.
//!
//! The filter h(i, j) = Σ_{k,l ∈ [0, n)} a(k, l) η(i + k, j + l) has the
//! autocorrelation R(p, q) = Σ a(k, l) a(k + p, l + q). Patir solves the n²
//! equations R(p, q) = ρ(p, q) for 0 ≤ p, q < n: the lags with both
//! components ≥ 0 (and their mirrors (−p, −q)). Lags (p, −q) are not
//! constrained and come out wrong, which makes the surface anisotropic: with
//! λ* = 4, R(1, −1) ≈ 0.32 where the target is 0.44 (model.md §4). Use the
//! FFT filter unless Patir's own construction is the point.

use nalgebra::{DMatrix, DVector};

use crate::fft2::Fft2;
use crate::moving_average::{node_count, noise, normalise, validate_random};
use crate::surface::{heights_in, storage_len};
use crate::{Acf, Provenance, Surface, SurfaceError};

/// Largest kernel side accepted: n² = 1024 unknowns, a dense Newton system of
/// 1024 × 1024 (model.md §4: "small kernels").
pub const MAX_KERNEL: usize = 32;

/// Relative residual max |R − ρ| at which Newton's method stops.
const TOLERANCE: f64 = 1e-12;

/// Newton iterations allowed (convergence is quadratic once it starts).
const MAX_ITERATIONS: usize = 60;

/// Patir's one-sided filter: a random surface of rms σ whose autocorrelation
/// matches C(r) = σ² ρ(r/λ) at the quarter-plane lags of an n × n kernel.
///
/// The defaults are λ* = 4 with a 12 × 12 kernel (ρ < 1 % beyond 8 cells),
/// σ = 1 nm, Δx = Δy = 2 µm, on a 64 × 64 grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatirFilter {
    /// Rms of the heights σ \[m\]; finite, > 0. Default 1e-9.
    pub rms: f64,
    /// Correlation length in grid spacings λ* = λ/Δx \[-\]; finite, > 0. Default 4.
    pub lambda_star: f64,
    /// Shape of the autocorrelation. Default exponential.
    pub acf: Acf,
    /// Kernel side n (n × n coefficients), 1 ≤ n ≤ 32 and n ≤ nx/2, ny/2.
    /// About 3 λ* captures the exponential ACF to 1 %. Default 12.
    pub kernel: usize,
    /// Nodes along X; nx Δx ≥ 8 λ. Default 64.
    pub nx: usize,
    /// Nodes along Y; ny Δy ≥ 8 λ. Default 64.
    pub ny: usize,
    /// Grid spacing along X Δx \[m\]; finite, > 0. Default 2e-6.
    pub dx: f64,
    /// Grid spacing along Y Δy \[m\]; finite, > 0. Default 2e-6.
    pub dy: f64,
}

impl Default for PatirFilter {
    fn default() -> Self {
        PatirFilter {
            rms: 1e-9,
            lambda_star: 4.0,
            acf: Acf::Exponential,
            kernel: 12,
            nx: 64,
            ny: 64,
            dx: 2e-6,
            dy: 2e-6,
        }
    }
}

/// The coefficients a(k, l) of a solved one-sided filter, for unit variance.
#[derive(Debug, Clone, PartialEq)]
pub struct PatirKernel {
    n: usize,
    coefficients: Vec<f64>,
    iterations: usize,
    residual: f64,
}

impl PatirKernel {
    /// Kernel side n.
    #[must_use]
    pub fn side(&self) -> usize {
        self.n
    }

    /// Coefficients, row-major: a(k, l) at `l * n + k` (k along X, l along Y).
    #[must_use]
    pub fn coefficients(&self) -> &[f64] {
        &self.coefficients
    }

    /// Newton iterations taken.
    #[must_use]
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Final max |R(p, q) − ρ(p, q)| over the quarter-plane lags \[-\].
    #[must_use]
    pub fn residual(&self) -> f64 {
        self.residual
    }

    fn a(&self, k: isize, l: isize) -> f64 {
        let n = self.n as isize;
        if (0..n).contains(&k) && (0..n).contains(&l) {
            self.coefficients[(l * n + k) as usize]
        } else {
            0.0
        }
    }

    /// The filter's own normalised autocorrelation R(p, q) = Σ a(k, l)
    /// a(k + p, l + q) at any integer lag, on the infinite plane; equal to
    /// the target at 0 ≤ p, q < n, not elsewhere.
    #[must_use]
    pub fn correlation(&self, p: isize, q: isize) -> f64 {
        let n = self.n as isize;
        let mut sum = 0.0;
        for l in 0..n {
            for k in 0..n {
                sum += self.a(k, l) * self.a(k + p, l + q);
            }
        }
        sum
    }
}

impl PatirFilter {
    /// Correlation length λ = λ* Δx \[m\].
    #[must_use]
    pub fn lambda(&self) -> f64 {
        self.lambda_star * self.dx
    }

    /// Checks every field's range, the grid's size (≥ 8 λ each way) and the
    /// kernel's (1 ≤ n ≤ 32, n ≤ nx/2 and ny/2 so that it does not wrap onto
    /// itself).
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
        )?;
        let limit = MAX_KERNEL.min(self.nx / 2).min(self.ny / 2);
        if self.kernel == 0 || self.kernel > limit {
            return Err(SurfaceError::InvalidCount {
                field: "kernel",
                value: self.kernel,
                expected: format!("1 ..= {limit} (at most {MAX_KERNEL}, nx/2 and ny/2)"),
            });
        }
        Ok(())
    }

    /// Solves Patir's n² equations Σ a(k, l) a(k + p, l + q) = ρ(p, q),
    /// 0 ≤ p, q < n, by damped Newton from a(k, l) ∝ ρ(k, l).
    ///
    /// # Errors
    /// As [`validate`](Self::validate), and [`SurfaceError::FilterNotConverged`]
    /// if Newton's method stalls.
    pub fn kernel(&self) -> Result<PatirKernel, SurfaceError> {
        self.validate()?;
        let n = self.kernel;
        let m = n * n;
        let lambda = self.lambda();
        let target: Vec<f64> = (0..m)
            .map(|idx| {
                let (p, q) = ((idx % n) as f64, (idx / n) as f64);
                self.acf
                    .correlation((p * self.dx).hypot(q * self.dy), lambda)
            })
            .collect();
        // Initial guess: the target itself, scaled to unit variance.
        let norm = target.iter().map(|r| r * r).sum::<f64>().sqrt();
        let mut a: Vec<f64> = target.iter().map(|r| r / norm).collect();
        let mut f = residual(&a, &target, n);
        let mut size = max_abs(&f);
        let mut iterations = 0;
        while size > TOLERANCE {
            if iterations == MAX_ITERATIONS {
                return Err(SurfaceError::FilterNotConverged {
                    iterations,
                    residual: size,
                    tolerance: TOLERANCE,
                });
            }
            iterations += 1;
            let step = jacobian(&a, n)
                .lu()
                .solve(&DVector::from_iterator(m, f.iter().map(|v| -v)))
                .ok_or(SurfaceError::FilterNotConverged {
                    iterations,
                    residual: size,
                    tolerance: TOLERANCE,
                })?;
            // Backtrack until the residual falls (full steps near the root).
            let mut t = 1.0;
            loop {
                let trial: Vec<f64> = a.iter().zip(step.iter()).map(|(a, s)| a + t * s).collect();
                let f_trial = residual(&trial, &target, n);
                let size_trial = max_abs(&f_trial);
                if size_trial < size || t < 1e-4 {
                    a = trial;
                    f = f_trial;
                    size = size_trial;
                    break;
                }
                t *= 0.5;
            }
        }
        Ok(PatirKernel {
            n,
            coefficients: a,
            iterations,
            residual: size,
        })
    }

    /// Generates the surface of stream `seed` (the same ChaCha8 N(0, 1)
    /// stream as [`MovingAverage::generate`](crate::MovingAverage::generate)),
    /// filtered periodically by the one-sided kernel, mean removed, rescaled
    /// to rms exactly σ.
    ///
    /// # Errors
    /// As [`kernel`](Self::kernel).
    pub fn generate(&self, seed: u64) -> Result<Surface, SurfaceError> {
        let kernel = self.kernel()?;
        let (nx, ny, n) = (self.nx, self.ny, kernel.n);
        let nodes = node_count(nx, ny)?;
        let mut fft = Fft2::new(nx, ny);
        let mut grid = vec![0.0; nodes];
        for l in 0..n {
            grid[l * nx..l * nx + n].copy_from_slice(&kernel.coefficients[l * n..(l + 1) * n]);
        }
        // The kernel's transfer function â, kx-major: bin (kx, ky) at kx * ny + ky.
        let mut transfer = Vec::with_capacity((nx / 2 + 1) * ny);
        fft.visit_spectrum(&mut grid, |_, column| transfer.extend_from_slice(column));
        drop(grid);
        let mut storage = vec![0.0; storage_len(nx, ny)?];
        let heights = heights_in(&mut storage, nx, ny);
        // h(i, j) = Σ a(k, l) η(i + k, j + l) is a correlation: ĥ = conj(â)·η̂.
        fft.filter(heights, noise(seed), |kx, column| {
            for (x, a) in column.iter_mut().zip(&transfer[kx * ny..(kx + 1) * ny]) {
                *x *= a.conj();
            }
        });
        normalise(heights, self.rms);
        Surface::from_nodes(
            nx,
            ny,
            self.dx,
            self.dy,
            storage,
            Provenance::Patir {
                params: *self,
                seed,
            },
        )
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// F(p, q) = Σ a(k, l) a(k + p, l + q) − ρ(p, q), index q n + p.
fn residual(a: &[f64], target: &[f64], n: usize) -> Vec<f64> {
    let mut f = vec![0.0; n * n];
    for q in 0..n {
        for p in 0..n {
            let mut sum = 0.0;
            for l in 0..n - q {
                let row = &a[l * n..(l + 1) * n];
                let shifted = &a[(l + q) * n + p..(l + q + 1) * n];
                sum += row.iter().zip(shifted).map(|(x, y)| x * y).sum::<f64>();
            }
            f[q * n + p] = sum - target[q * n + p];
        }
    }
    f
}

/// ∂F(p, q)/∂a(r, s) = a(r + p, s + q) + a(r − p, s − q) (zero off the kernel).
fn jacobian(a: &[f64], n: usize) -> DMatrix<f64> {
    let m = n * n;
    let at = |k: usize, l: usize| if k < n && l < n { a[l * n + k] } else { 0.0 };
    DMatrix::from_fn(m, m, |row, col| {
        let (p, q) = (row % n, row / n);
        let (r, s) = (col % n, col / n);
        let mut v = at(r + p, s + q);
        if r >= p && s >= q {
            v += at(r - p, s - q);
        }
        v
    })
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn jacobian_matches_finite_differences() {
        let n = 3;
        let a: Vec<f64> = (0..9).map(|k| 0.1 * f64::from(k) - 0.3).collect();
        let target = vec![0.0; 9];
        let j = jacobian(&a, n);
        let h = 1e-6;
        for col in 0..9 {
            let mut ap = a.clone();
            let mut am = a.clone();
            ap[col] += h;
            am[col] -= h;
            let fp = residual(&ap, &target, n);
            let fm = residual(&am, &target, n);
            for row in 0..9 {
                // F is quadratic: the central difference is exact up to
                // rounding, ε/h ≈ 1e-10.
                assert!(((fp[row] - fm[row]) / (2.0 * h) - j[(row, col)]).abs() < 1e-8);
            }
        }
    }
}
