//! Two-dimensional FFT of a real field on the periodic grid, planned once per
//! shape, with `rustfft`'s scalar planner along both axes.
//!
//! The scalar planner is chosen on purpose: rustfft's default planner picks
//! AVX, SSE or scalar kernels by the CPU it runs on, and they round
//! differently in the last bits; the scalar kernels give the same surface, bit
//! for bit, on every x86-64 machine, whatever its vector units.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};

/// A planned 2-D transform of an `ny` × `nx` row-major real grid.
///
/// The half spectrum has `nh = nx/2 + 1` columns kx ∈ \[0, nx/2\] and all rows
/// ky ∈ [0, ny), stored column-major ("kx-major"): bin (kx, ky) at
/// `kx * ny + ky`. The other half follows from Hermitian symmetry,
/// X(−kx, −ky) = conj X(kx, ky).
pub(crate) struct Fft2 {
    nx: usize,
    ny: usize,
    nh: usize,
    forward_x: Arc<dyn Fft<f64>>,
    inverse_x: Arc<dyn Fft<f64>>,
    forward_y: Arc<dyn Fft<f64>>,
    inverse_y: Arc<dyn Fft<f64>>,
    row: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Fft2 {
    /// Plans the transforms of an `ny` × `nx` grid (both ≥ 1).
    pub(crate) fn new(nx: usize, ny: usize) -> Fft2 {
        let mut planner = FftPlannerScalar::<f64>::new();
        let forward_x = planner.plan_fft_forward(nx);
        let inverse_x = planner.plan_fft_inverse(nx);
        let forward_y = planner.plan_fft_forward(ny);
        let inverse_y = planner.plan_fft_inverse(ny);
        let scratch_len = [&forward_x, &inverse_x, &forward_y, &inverse_y]
            .iter()
            .map(|f| f.get_inplace_scratch_len())
            .max()
            .unwrap_or(0);
        Fft2 {
            nx,
            ny,
            nh: nx / 2 + 1,
            forward_x,
            inverse_x,
            forward_y,
            inverse_y,
            row: vec![Complex::default(); nx],
            scratch: vec![Complex::default(); scratch_len],
        }
    }

    /// Columns of the half spectrum, nx/2 + 1.
    pub(crate) fn half_columns(&self) -> usize {
        self.nh
    }

    /// A zeroed half spectrum of the right length.
    pub(crate) fn spectrum_vec(&self) -> Vec<Complex<f64>> {
        vec![Complex::default(); self.nh * self.ny]
    }

    /// Unnormalised forward transform X(k) = Σ_n x_n e^{−2πi k·n/N} of the
    /// row-major grid `field` into the kx-major half spectrum `spectrum`.
    pub(crate) fn forward(&mut self, field: &mut [f64], spectrum: &mut [Complex<f64>]) {
        debug_assert_eq!(field.len(), self.nx * self.ny);
        debug_assert_eq!(spectrum.len(), self.nh * self.ny);
        for (j, row) in field.chunks_exact(self.nx).enumerate() {
            for (c, &x) in self.row.iter_mut().zip(row) {
                *c = Complex::new(x, 0.0);
            }
            self.forward_x
                .process_with_scratch(&mut self.row, &mut self.scratch);
            for (kx, value) in self.row[..self.nh].iter().enumerate() {
                spectrum[kx * self.ny + j] = *value;
            }
        }
        self.forward_y
            .process_with_scratch(spectrum, &mut self.scratch);
    }

    /// Unnormalised inverse transform Σ_k X(k) e^{+2πi k·n/N} of a
    /// kx-major half spectrum (overwritten) into the row-major grid `field`:
    /// `inverse(forward(x)) = nx · ny · x`.
    ///
    /// The spectrum must be Hermitian (that of a real field): each row's
    /// other half is its conjugate mirror, and the imaginary parts that
    /// rounding leaves in the result are dropped.
    pub(crate) fn inverse(&mut self, spectrum: &mut [Complex<f64>], field: &mut [f64]) {
        debug_assert_eq!(field.len(), self.nx * self.ny);
        debug_assert_eq!(spectrum.len(), self.nh * self.ny);
        self.inverse_y
            .process_with_scratch(spectrum, &mut self.scratch);
        let nyquist = self.nx.is_multiple_of(2);
        for (j, row) in field.chunks_exact_mut(self.nx).enumerate() {
            for kx in 0..self.nh {
                self.row[kx] = spectrum[kx * self.ny + j];
            }
            // After the transform along Y, row j of the half spectrum is the
            // 1-D spectrum of the real row j: X(nx − kx) = conj X(kx).
            self.row[0].im = 0.0;
            if nyquist {
                self.row[self.nh - 1].im = 0.0;
            }
            for kx in self.nh..self.nx {
                self.row[kx] = self.row[self.nx - kx].conj();
            }
            self.inverse_x
                .process_with_scratch(&mut self.row, &mut self.scratch);
            for (x, c) in row.iter_mut().zip(&self.row) {
                *x = c.re;
            }
        }
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    /// Direct O(N²) DFT of one bin, for comparison.
    fn dft_bin(field: &[f64], nx: usize, ny: usize, kx: usize, ky: usize) -> Complex<f64> {
        let mut sum = Complex::default();
        for j in 0..ny {
            for i in 0..nx {
                let phase = -std::f64::consts::TAU
                    * ((kx * i) as f64 / nx as f64 + (ky * j) as f64 / ny as f64);
                sum += Complex::from_polar(field[j * nx + i], phase);
            }
        }
        sum
    }

    #[test]
    fn forward_matches_direct_dft_and_inverse_round_trips() {
        for (nx, ny) in [(8, 6), (7, 5), (1, 4), (6, 1)] {
            let field: Vec<f64> = (0..nx * ny).map(|k| ((k * 37 % 11) as f64) - 5.0).collect();
            let mut fft = Fft2::new(nx, ny);
            let mut work = field.clone();
            let mut spec = fft.spectrum_vec();
            fft.forward(&mut work, &mut spec);
            for kx in 0..fft.half_columns() {
                for ky in 0..ny {
                    let want = dft_bin(&field, nx, ny, kx, ky);
                    // Sums of ≤ 56 terms of size ≤ 6: rounding ≈ 1e-13.
                    assert!(
                        (spec[kx * ny + ky] - want).norm() < 1e-11,
                        "{nx}x{ny} bin ({kx},{ky})"
                    );
                }
            }
            let mut back = vec![0.0; nx * ny];
            fft.inverse(&mut spec, &mut back);
            let n = (nx * ny) as f64;
            for (b, f) in back.iter().zip(&field) {
                assert!((b / n - f).abs() < 1e-12);
            }
        }
    }
}
