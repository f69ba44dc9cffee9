//! Two-dimensional real FFT on the periodic grid, planned once per shape:
//! `realfft` along X (rows), `rustfft` along Y (columns).

use std::sync::Arc;

use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::{Fft, FftPlanner};

/// A planned 2-D real transform of an `ny` × `nx` row-major grid.
///
/// The half spectrum has `nh = nx/2 + 1` columns kx ∈ [0, nx/2] and all rows
/// ky ∈ [0, ny), stored column-major ("kx-major"): bin (kx, ky) at
/// `kx * ny + ky`. The other half follows from Hermitian symmetry,
/// X(−kx, −ky) = conj X(kx, ky).
pub(crate) struct Fft2 {
    nx: usize,
    ny: usize,
    nh: usize,
    r2c: Arc<dyn RealToComplex<f64>>,
    c2r: Arc<dyn ComplexToReal<f64>>,
    forward_y: Arc<dyn Fft<f64>>,
    inverse_y: Arc<dyn Fft<f64>>,
    row: Vec<Complex<f64>>,
    real_scratch: Vec<Complex<f64>>,
    complex_scratch: Vec<Complex<f64>>,
}

impl Fft2 {
    /// Plans the transforms of an `ny` × `nx` grid (both ≥ 1).
    pub(crate) fn new(nx: usize, ny: usize) -> Fft2 {
        let mut real = RealFftPlanner::<f64>::new();
        let r2c = real.plan_fft_forward(nx);
        let c2r = real.plan_fft_inverse(nx);
        let mut complex = FftPlanner::<f64>::new();
        let forward_y = complex.plan_fft_forward(ny);
        let inverse_y = complex.plan_fft_inverse(ny);
        let real_len = r2c.get_scratch_len().max(c2r.get_scratch_len());
        let complex_len = forward_y
            .get_inplace_scratch_len()
            .max(inverse_y.get_inplace_scratch_len());
        let nh = nx / 2 + 1;
        Fft2 {
            nx,
            ny,
            nh,
            r2c,
            c2r,
            forward_y,
            inverse_y,
            row: vec![Complex::default(); nh],
            real_scratch: vec![Complex::default(); real_len],
            complex_scratch: vec![Complex::default(); complex_len],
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
    /// row-major grid `field` (overwritten: used as scratch) into the
    /// kx-major half spectrum `spectrum`.
    pub(crate) fn forward(&mut self, field: &mut [f64], spectrum: &mut [Complex<f64>]) {
        debug_assert_eq!(field.len(), self.nx * self.ny);
        debug_assert_eq!(spectrum.len(), self.nh * self.ny);
        for (j, row) in field.chunks_exact_mut(self.nx).enumerate() {
            // Lengths are right by construction: realfft only fails on lengths.
            let _ = self
                .r2c
                .process_with_scratch(row, &mut self.row, &mut self.real_scratch);
            for (kx, value) in self.row.iter().enumerate() {
                spectrum[kx * self.ny + j] = *value;
            }
        }
        self.forward_y
            .process_with_scratch(spectrum, &mut self.complex_scratch);
    }

    /// Unnormalised inverse transform Σ_k X(k) e^{+2πi k·n/N} of a
    /// kx-major half spectrum (overwritten) into the row-major grid `field`:
    /// `inverse(forward(x)) = nx · ny · x`.
    ///
    /// The spectrum must be Hermitian (that of a real field); the imaginary
    /// parts of the kx = 0 and Nyquist columns that rounding leaves are dropped.
    pub(crate) fn inverse(&mut self, spectrum: &mut [Complex<f64>], field: &mut [f64]) {
        debug_assert_eq!(field.len(), self.nx * self.ny);
        debug_assert_eq!(spectrum.len(), self.nh * self.ny);
        self.inverse_y
            .process_with_scratch(spectrum, &mut self.complex_scratch);
        let nyquist = self.nx.is_multiple_of(2);
        for (j, row) in field.chunks_exact_mut(self.nx).enumerate() {
            for (kx, value) in self.row.iter_mut().enumerate() {
                *value = spectrum[kx * self.ny + j];
            }
            self.row[0].im = 0.0;
            if nyquist {
                self.row[self.nh - 1].im = 0.0;
            }
            let _ = self
                .c2r
                .process_with_scratch(&mut self.row, row, &mut self.real_scratch);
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
