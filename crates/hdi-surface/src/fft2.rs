//! Two-dimensional FFT of a real field on the periodic grid, in place, planned
//! once per shape, with `rustfft`'s scalar planner along both axes.
//!
//! The scalar planner is chosen on purpose: rustfft's default planner picks
//! AVX, SSE or scalar kernels by the CPU it runs on, and they round
//! differently in the last bits; the scalar kernels give the same surface, bit
//! for bit, on every x86-64 machine, whatever its vector units. Nothing here
//! depends on the thread count either: there is one thread.
//!
//! # How a real field is transformed
//!
//! - **Rows, two at a time.** Two real rows a, b of length nx go into one
//!   complex FFT as z = a + i b; their spectra are separated exactly as
//!   A_k = (Z_k + conj Z_{nx−k})/2 and B_k = (Z_k − conj Z_{nx−k})/(2i).
//!   Half the row transforms of a complex field, and no copy of the grid.
//! - **Packed half spectrum, in place.** A real row's spectrum is Hermitian,
//!   so its bins 0 ..= nx/2 hold it all, and they fit in the row's own nx
//!   reals: the real DC bin first, for even nx the real Nyquist bin second,
//!   then the complex bins k = 1 ..= (nx − 1)/2 as (re, im) pairs (see
//!   [`Fft2::offset`]).
//! - **Columns in blocks.** Along Y each half-spectrum column kx ∈ \[0, nx/2\]
//!   is a complex sequence over the ny rows. A block of columns is gathered
//!   from the rows into a contiguous buffer, transformed, handed to the
//!   caller's operation (a filter, say), transformed back and scattered
//!   into the rows: the spectrum of the whole grid is never stored, so a
//!   filter costs no transpose and no second grid. The DC and Nyquist
//!   columns are real sequences; they are transformed as complex ones and
//!   the imaginary parts that rounding leaves after the inverse are dropped.
//! - **Rows back, two at a time**, by the conjugate of the first step: the
//!   Hermitian half spectra A, B of two rows are extended to all bins and
//!   z = IFFT(A + i B) gives a = Re z, b = Im z.
//!
//! Transforms are unnormalised, X(k) = Σ_n x_n e^{−2πi k·n/N}, and the
//! inverse is Σ_k X(k) e^{+2πi k·n/N}: forward then inverse multiplies a
//! field by nx · ny.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};

/// Half-spectrum columns gathered into one block of the column pass: 16
/// complex values are 256 bytes of each row, whole cache lines but for the
/// two ends, and the block (16 ny values) stays in L2.
const BLOCK: usize = 16;

/// A planned in-place 2-D transform of an `ny` × `nx` row-major real grid.
pub(crate) struct Fft2 {
    nx: usize,
    ny: usize,
    forward_x: Arc<dyn Fft<f64>>,
    inverse_x: Arc<dyn Fft<f64>>,
    forward_y: Arc<dyn Fft<f64>>,
    inverse_y: Arc<dyn Fft<f64>>,
    /// One complex row (two real rows packed), nx, and its transform: the
    /// transforms run out of place (in place, rustfft would copy the
    /// buffer to scratch and back).
    row: Vec<Complex<f64>>,
    row_out: Vec<Complex<f64>>,
    /// A block of columns, `BLOCK * ny`, column c at `c * ny`, and its
    /// transform.
    columns: Vec<Complex<f64>>,
    columns_out: Vec<Complex<f64>>,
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
            .map(|f| f.get_outofplace_scratch_len())
            .max()
            .unwrap_or(0);
        Fft2 {
            nx,
            ny,
            forward_x,
            inverse_x,
            forward_y,
            inverse_y,
            row: vec![Complex::default(); nx],
            row_out: vec![Complex::default(); nx],
            columns: vec![Complex::default(); BLOCK * ny],
            columns_out: vec![Complex::default(); BLOCK * ny],
            scratch: vec![Complex::default(); scratch_len],
        }
    }

    /// The grid's shape (nx, ny).
    pub(crate) fn shape(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// Complex bins of a packed row, k = 1 ..= (nx − 1)/2 (the DC bin and,
    /// for even nx, the Nyquist bin are real and stored apart).
    fn complex_bins(&self) -> usize {
        (self.nx - 1) / 2
    }

    /// Index in a packed row of the real part of complex bin k ≥ 1 (its
    /// imaginary part follows): after the DC bin, and after the Nyquist bin
    /// too for even nx.
    fn offset(&self, k: usize) -> usize {
        let first = self.nx - 2 * self.complex_bins();
        first + 2 * (k - 1)
    }

    /// Replaces each row of `field` by its packed half spectrum, two rows a
    /// transform. `fill` is called on every row, in order, just before its
    /// transform: it may write the row's values (a generator filling the
    /// grid as it goes) or leave the row as it is.
    pub(crate) fn rows_forward(&mut self, field: &mut [f64], mut fill: impl FnMut(&mut [f64])) {
        let nx = self.nx;
        debug_assert_eq!(field.len(), nx * self.ny);
        let mut pairs = field.chunks_exact_mut(2 * nx);
        for pair in &mut pairs {
            let (a, b) = pair.split_at_mut(nx);
            fill(a);
            fill(b);
            for ((z, &x), &y) in self.row.iter_mut().zip(a.iter()).zip(b.iter()) {
                *z = Complex::new(x, y);
            }
            self.forward_x.process_outofplace_with_scratch(
                &mut self.row,
                &mut self.row_out,
                &mut self.scratch,
            );
            pack_pair(&self.row_out, a, Some(b), self.nx - 2 * self.complex_bins());
        }
        let last = pairs.into_remainder();
        if !last.is_empty() {
            fill(last);
            for (z, &x) in self.row.iter_mut().zip(last.iter()) {
                *z = Complex::new(x, 0.0);
            }
            self.forward_x.process_outofplace_with_scratch(
                &mut self.row,
                &mut self.row_out,
                &mut self.scratch,
            );
            pack_pair(&self.row_out, last, None, self.nx - 2 * self.complex_bins());
        }
    }

    /// The inverse of [`rows_forward`](Self::rows_forward): each packed half
    /// spectrum row of `field` becomes the real row it is the spectrum of
    /// (times nx), two rows a transform.
    pub(crate) fn rows_inverse(&mut self, field: &mut [f64]) {
        let nx = self.nx;
        debug_assert_eq!(field.len(), nx * self.ny);
        let first = self.nx - 2 * self.complex_bins();
        let mut pairs = field.chunks_exact_mut(2 * nx);
        for pair in &mut pairs {
            let (a, b) = pair.split_at_mut(nx);
            unpack_pair(&mut self.row, a, Some(b), first);
            self.inverse_x.process_outofplace_with_scratch(
                &mut self.row,
                &mut self.row_out,
                &mut self.scratch,
            );
            for ((z, x), y) in self.row_out.iter().zip(a.iter_mut()).zip(b.iter_mut()) {
                *x = z.re;
                *y = z.im;
            }
        }
        let last = pairs.into_remainder();
        if !last.is_empty() {
            unpack_pair(&mut self.row, last, None, first);
            self.inverse_x.process_outofplace_with_scratch(
                &mut self.row,
                &mut self.row_out,
                &mut self.scratch,
            );
            for (z, x) in self.row_out.iter().zip(last.iter_mut()) {
                *x = z.re;
            }
        }
    }

    /// Transforms every half-spectrum column of the packed rows along Y,
    /// calls `op(kx, column)` on each in the order kx = 0, 1, …, nx/2 (the
    /// column's bins ky ∈ [0, ny), unnormalised), and, if `write_back`,
    /// transforms the column back and stores it (times ny) in the rows.
    fn columns(
        &mut self,
        field: &mut [f64],
        write_back: bool,
        mut op: impl FnMut(usize, &mut [Complex<f64>]),
    ) {
        let (nx, ny) = (self.nx, self.ny);
        let bins = self.complex_bins();
        // The DC column, then the complex ones in blocks, then the Nyquist
        // column (even nx): kx in increasing order.
        self.real_column(field, 0, 0, write_back, &mut op);
        let mut k0 = 1;
        while k0 <= bins {
            let width = BLOCK.min(bins + 1 - k0);
            let start = self.offset(k0);
            let block = &mut self.columns[..width * ny];
            let spectrum = &mut self.columns_out[..width * ny];
            for (j, row) in field.chunks_exact(nx).enumerate() {
                let src = &row[start..start + 2 * width];
                for (c, pair) in src.chunks_exact(2).enumerate() {
                    block[c * ny + j] = Complex::new(pair[0], pair[1]);
                }
            }
            self.forward_y
                .process_outofplace_with_scratch(block, spectrum, &mut self.scratch);
            for (c, column) in spectrum.chunks_exact_mut(ny).enumerate() {
                op(k0 + c, column);
            }
            if write_back {
                self.inverse_y
                    .process_outofplace_with_scratch(spectrum, block, &mut self.scratch);
                for (j, row) in field.chunks_exact_mut(nx).enumerate() {
                    let dst = &mut row[start..start + 2 * width];
                    for (c, pair) in dst.chunks_exact_mut(2).enumerate() {
                        let z = block[c * ny + j];
                        pair[0] = z.re;
                        pair[1] = z.im;
                    }
                }
            }
            k0 += width;
        }
        if nx.is_multiple_of(2) && nx > 1 {
            self.real_column(field, 1, nx / 2, write_back, &mut op);
        }
    }

    /// The column pass of the real column stored at index `at` of each
    /// packed row, bin `kx` (0 or nx/2).
    fn real_column(
        &mut self,
        field: &mut [f64],
        at: usize,
        kx: usize,
        write_back: bool,
        op: &mut impl FnMut(usize, &mut [Complex<f64>]),
    ) {
        let (nx, ny) = (self.nx, self.ny);
        let column = &mut self.columns[..ny];
        let spectrum = &mut self.columns_out[..ny];
        for (z, row) in column.iter_mut().zip(field.chunks_exact(nx)) {
            *z = Complex::new(row[at], 0.0);
        }
        self.forward_y
            .process_outofplace_with_scratch(column, spectrum, &mut self.scratch);
        op(kx, spectrum);
        if write_back {
            self.inverse_y
                .process_outofplace_with_scratch(spectrum, column, &mut self.scratch);
            // The column is real after the inverse, up to rounding.
            for (z, row) in column.iter().zip(field.chunks_exact_mut(nx)) {
                row[at] = z.re;
            }
        }
    }

    /// Filters a real field in its own storage: forward transform (rows
    /// made by `fill`, as in [`rows_forward`](Self::rows_forward)), then
    /// `op(kx, column)` on each half-spectrum column kx ∈ \[0, nx/2\] (bins
    /// ky ∈ [0, ny)), then the inverse transform: the field becomes
    /// nx · ny times the real field of the modified spectrum.
    ///
    /// The spectrum must stay that of a real field (`op` keeps columns 0
    /// and nx/2 Hermitian along Y): the imaginary parts that rounding leaves
    /// there are dropped.
    pub(crate) fn filter(
        &mut self,
        field: &mut [f64],
        fill: impl FnMut(&mut [f64]),
        op: impl FnMut(usize, &mut [Complex<f64>]),
    ) {
        self.rows_forward(field, fill);
        self.columns(field, true, op);
        self.rows_inverse(field);
    }

    /// Calls `visit(kx, column)` on the spectrum of `field`, column by
    /// column, kx = 0 ..= nx/2 in order (bins ky ∈ [0, ny), unnormalised);
    /// the field is left holding its row spectra.
    pub(crate) fn visit_spectrum(
        &mut self,
        field: &mut [f64],
        mut visit: impl FnMut(usize, &[Complex<f64>]),
    ) {
        self.rows_forward(field, |_| {});
        self.columns(field, false, |kx, column| visit(kx, column));
    }

    /// Forward transforms along X of the complex rows of `input` (each nx
    /// long) into `output`; `input` is left garbage.
    pub(crate) fn forward_x(&mut self, input: &mut [Complex<f64>], output: &mut [Complex<f64>]) {
        self.forward_x
            .process_outofplace_with_scratch(input, output, &mut self.scratch);
    }

    /// Forward transforms along Y of the complex columns of `input` (each
    /// ny long, contiguous) into `output`; `input` is left garbage.
    pub(crate) fn forward_y(&mut self, input: &mut [Complex<f64>], output: &mut [Complex<f64>]) {
        self.forward_y
            .process_outofplace_with_scratch(input, output, &mut self.scratch);
    }
}

/// Separates the transform `z` of a + i b into the packed half spectra of
/// rows a and b (`b` absent: z is the transform of a alone). `first` is the
/// index of the first complex bin in a packed row (1 for odd nx, 2 for even).
fn pack_pair(z: &[Complex<f64>], a: &mut [f64], b: Option<&mut [f64]>, first: usize) {
    let n = z.len();
    let bins = (n - first) / 2;
    match b {
        Some(b) => {
            // A_k = (Z_k + conj Z_{n−k})/2, B_k = (Z_k − conj Z_{n−k})/(2i).
            a[0] = z[0].re;
            b[0] = z[0].im;
            if first == 2 {
                a[1] = z[n / 2].re;
                b[1] = z[n / 2].im;
            }
            for k in 1..=bins {
                let (p, m) = (z[k], z[n - k]);
                let at = first + 2 * (k - 1);
                a[at] = 0.5 * (p.re + m.re);
                a[at + 1] = 0.5 * (p.im - m.im);
                b[at] = 0.5 * (p.im + m.im);
                b[at + 1] = 0.5 * (m.re - p.re);
            }
        }
        None => {
            a[0] = z[0].re;
            if first == 2 {
                a[1] = z[n / 2].re;
            }
            for k in 1..=bins {
                let at = first + 2 * (k - 1);
                a[at] = z[k].re;
                a[at + 1] = z[k].im;
            }
        }
    }
}

/// Builds Z = A + i B over all bins from the packed half spectra of rows a
/// and b (`b` absent: B = 0), extending each by X_{n−k} = conj X_k.
fn unpack_pair(z: &mut [Complex<f64>], a: &[f64], b: Option<&[f64]>, first: usize) {
    let n = z.len();
    let bins = (n - first) / 2;
    match b {
        Some(b) => {
            z[0] = Complex::new(a[0], b[0]);
            if first == 2 {
                z[n / 2] = Complex::new(a[1], b[1]);
            }
            for k in 1..=bins {
                let at = first + 2 * (k - 1);
                let (ar, ai, br, bi) = (a[at], a[at + 1], b[at], b[at + 1]);
                // A + iB at k; conj A + i conj B at n − k.
                z[k] = Complex::new(ar - bi, ai + br);
                z[n - k] = Complex::new(ar + bi, br - ai);
            }
        }
        None => {
            z[0] = Complex::new(a[0], 0.0);
            if first == 2 {
                z[n / 2] = Complex::new(a[1], 0.0);
            }
            for k in 1..=bins {
                let at = first + 2 * (k - 1);
                z[k] = Complex::new(a[at], a[at + 1]);
                z[n - k] = Complex::new(a[at], -a[at + 1]);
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

    const SHAPES: [(usize, usize); 10] = [
        (8, 6),
        (7, 5),
        (1, 4),
        (6, 1),
        (1, 1),
        (2, 3),
        (3, 2),
        (40, 7),
        (37, 36),
        (5, 9),
    ];

    fn field(nx: usize, ny: usize) -> Vec<f64> {
        (0..nx * ny).map(|k| ((k * 37 % 11) as f64) - 5.0).collect()
    }

    #[test]
    fn spectrum_matches_direct_dft() {
        for (nx, ny) in SHAPES {
            let f = field(nx, ny);
            let mut fft = Fft2::new(nx, ny);
            let mut work = f.clone();
            let mut seen = Vec::new();
            fft.visit_spectrum(&mut work, |kx, column| {
                seen.push(kx);
                for (ky, x) in column.iter().enumerate() {
                    let want = dft_bin(&f, nx, ny, kx, ky);
                    // Sums of ≤ 1332 terms of size ≤ 6: rounding ≲ 1e-12.
                    assert!((x - want).norm() < 1e-10, "{nx}x{ny} bin ({kx},{ky})");
                }
            });
            assert_eq!(seen, (0..=nx / 2).collect::<Vec<_>>(), "{nx}x{ny}");
        }
    }

    #[test]
    fn rows_round_trip_and_identity_filter_round_trips() {
        for (nx, ny) in SHAPES {
            let f = field(nx, ny);
            let mut fft = Fft2::new(nx, ny);
            let mut work = f.clone();
            fft.rows_forward(&mut work, |_| {});
            fft.rows_inverse(&mut work);
            for (b, x) in work.iter().zip(&f) {
                assert!((b / nx as f64 - x).abs() < 1e-12, "{nx}x{ny}");
            }
            let mut work = f.clone();
            fft.filter(&mut work, |_| {}, |_, _| {});
            let n = (nx * ny) as f64;
            for (b, x) in work.iter().zip(&f) {
                assert!((b / n - x).abs() < 1e-12, "{nx}x{ny}");
            }
        }
    }

    #[test]
    fn fill_writes_each_row_in_order() {
        let (nx, ny) = (6, 5);
        let mut fft = Fft2::new(nx, ny);
        let mut work = vec![0.0; nx * ny];
        let mut next = 0.0;
        fft.filter(
            &mut work,
            |row| {
                for x in row {
                    *x = next;
                    next += 1.0;
                }
            },
            |_, _| {},
        );
        let n = (nx * ny) as f64;
        for (k, v) in work.iter().enumerate() {
            assert!((v / n - k as f64).abs() < 1e-12);
        }
    }

    #[test]
    fn a_shift_filter_shifts_the_field() {
        // Multiplying bin (kx, ky) by e^{−2πi (kx/nx + 2 ky/ny)} shifts the
        // field by one node along X and two along Y; it keeps the spectrum
        // Hermitian for every column, the DC and Nyquist ones included.
        for (nx, ny) in SHAPES {
            let f = field(nx, ny);
            let mut fft = Fft2::new(nx, ny);
            let mut work = f.clone();
            fft.filter(
                &mut work,
                |_| {},
                |kx, column| {
                    for (ky, x) in column.iter_mut().enumerate() {
                        let phase = -std::f64::consts::TAU
                            * (kx as f64 / nx as f64 + (2 * ky) as f64 / ny as f64);
                        *x *= Complex::from_polar(1.0, phase);
                    }
                },
            );
            let n = (nx * ny) as f64;
            for j in 0..ny {
                for i in 0..nx {
                    let want = f[((j + 2 * ny - 2) % ny) * nx + (i + nx - 1) % nx];
                    assert!(
                        (work[j * nx + i] / n - want).abs() < 1e-11,
                        "{nx}x{ny} ({i},{j})"
                    );
                }
            }
        }
    }
}
