//! The periodic height grid and its C¹ interpolant.

use std::fmt;

use crate::error::{count, positive};
use crate::interpolation::catmull_rom;
use crate::{HeightField, Interpolation, Provenance, Sample, SurfaceError};

/// Ghost rows stored with the heights: one before row 0, two after row
/// ny − 1, the reach of the 4 × 4 Catmull-Rom stencil of cell \[j, j + 1\].
const GHOST_ROWS: usize = 3;

/// A periodic height field on a regular grid.
///
/// Node (i, j) — column i along X, row j along Y — sits at X = i Δx,
/// Y = j Δy and holds `heights()[j * nx + i]` (row-major, rows along Y). The
/// field repeats with periods Lx = nx Δx and Ly = ny Δy (model.md §4).
///
/// The heights are stored with three wrapped ghost rows around them (row
/// ny − 1 before row 0, rows 0 and 1 after row ny − 1: 3 nx values, not a
/// copy of the grid), so that [`sample`](HeightField::sample) reads the four
/// rows of its 4 × 4 stencil without any wrap; away from the three columns
/// next to the X seam the stencil's columns are contiguous too, and the hot
/// path does two floors, a compare and sixteen loads from one slice.
#[derive(Clone, PartialEq)]
pub struct Surface {
    nx: usize,
    ny: usize,
    dx: f64,
    dy: f64,
    /// (ny + 3) rows of nx nodes: row ny − 1 of the period, rows 0 … ny − 1,
    /// rows 0 and 1; node (i, j) at `(j + 1) * nx + i`.
    nodes: Vec<f64>,
    inv_dx: f64,
    inv_dy: f64,
    nx_f: f64,
    ny_f: f64,
    inv_nx: f64,
    inv_ny: f64,
    /// Cells i with a contiguous stencil, 1 ≤ i ≤ nx − 3, are those with
    /// i − 1 < `inner` = nx − 3 (0 for nx < 4: every cell wraps).
    inner: usize,
    interpolation: Interpolation,
    provenance: Provenance,
}

impl fmt::Debug for Surface {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Surface")
            .field("nx", &self.nx)
            .field("ny", &self.ny)
            .field("dx", &self.dx)
            .field("dy", &self.dy)
            .field("interpolation", &self.interpolation)
            .field("provenance", &self.provenance)
            .finish_non_exhaustive()
    }
}

/// Length of the node storage of an nx × ny grid, (ny + 3) nx, or the error
/// of a grid whose node count does not fit in usize.
pub(crate) fn storage_len(nx: usize, ny: usize) -> Result<usize, SurfaceError> {
    ny.checked_add(GHOST_ROWS)
        .and_then(|rows| rows.checked_mul(nx))
        .ok_or(SurfaceError::InvalidCount {
            field: "nx * ny",
            value: usize::MAX,
            expected: "a grid whose node count fits in usize".to_owned(),
        })
}

/// The heights of an nx × ny grid inside its node storage (see
/// [`storage_len`]): rows 0 … ny − 1 of the period.
pub(crate) fn heights_in(nodes: &mut [f64], nx: usize, ny: usize) -> &mut [f64] {
    &mut nodes[nx..(ny + 1) * nx]
}

impl Surface {
    /// A grid from user heights s \[m\], row-major (`heights[j * nx + i]` at
    /// X = i Δx, Y = j Δy), with spacings Δx, Δy \[m\].
    ///
    /// # Errors
    /// [`SurfaceError::InvalidCount`] if `nx` or `ny` is 0,
    /// [`SurfaceError::InvalidParameter`] if a spacing is not finite and > 0,
    /// [`SurfaceError::ShapeMismatch`] if `heights.len() != nx * ny`,
    /// [`SurfaceError::NonFiniteHeight`] for the first NaN or infinite height.
    pub fn from_heights(
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        heights: Vec<f64>,
    ) -> Result<Surface, SurfaceError> {
        Self::with_provenance(nx, ny, dx, dy, heights, Provenance::User)
    }

    /// A flat grid, s = 0 at every node (see also the grid-free [`Flat`](crate::Flat)).
    ///
    /// # Errors
    /// As [`from_heights`](Self::from_heights) for the shape and spacings.
    pub fn flat(nx: usize, ny: usize, dx: f64, dy: f64) -> Result<Surface, SurfaceError> {
        count("nx", nx)?;
        count("ny", ny)?;
        Self::with_provenance(nx, ny, dx, dy, vec![0.0; nx * ny], Provenance::Flat)
    }

    /// Validates and builds from nx · ny heights, adding the ghost rows in
    /// the same allocation.
    pub(crate) fn with_provenance(
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        heights: Vec<f64>,
        provenance: Provenance,
    ) -> Result<Surface, SurfaceError> {
        count("nx", nx)?;
        count("ny", ny)?;
        positive("dx", dx)?;
        positive("dy", dy)?;
        let len = storage_len(nx, ny)?;
        let expected = len - GHOST_ROWS * nx;
        if heights.len() != expected {
            return Err(SurfaceError::ShapeMismatch {
                nx,
                ny,
                expected,
                found: heights.len(),
            });
        }
        let mut nodes = heights;
        nodes.reserve_exact(GHOST_ROWS * nx);
        // Make room for the ghost row before row 0; the others follow.
        nodes.splice(0..0, std::iter::repeat_n(0.0, nx));
        Self::from_nodes(nx, ny, dx, dy, nodes, provenance)
    }

    /// Validates and builds from the node storage: (ny + 3) nx values of
    /// which rows 1 ..= ny hold the heights (see [`storage_len`]); the ghost
    /// rows are filled here, whatever they held. A generator writes its
    /// heights there directly, so a surface costs no copy.
    pub(crate) fn from_nodes(
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        mut nodes: Vec<f64>,
        provenance: Provenance,
    ) -> Result<Surface, SurfaceError> {
        count("nx", nx)?;
        count("ny", ny)?;
        positive("dx", dx)?;
        positive("dy", dy)?;
        let len = storage_len(nx, ny)?;
        nodes.resize(len, 0.0);
        if let Some(k) = first_non_finite(heights_in(&mut nodes, nx, ny)) {
            return Err(SurfaceError::NonFiniteHeight {
                i: k % nx,
                j: k / nx,
                value: nodes[nx + k],
            });
        }
        // Ghost rows: row ny − 1 before row 0; rows 0 and 1 (1 mod ny) after.
        let row = |j: usize| (j + 1) * nx;
        nodes.copy_within(row(ny - 1)..row(ny - 1) + nx, 0);
        nodes.copy_within(row(0)..row(0) + nx, row(ny));
        nodes.copy_within(row(1 % ny)..row(1 % ny) + nx, row(ny + 1));
        let nx_f = nx as f64;
        let ny_f = ny as f64;
        Ok(Surface {
            nx,
            ny,
            dx,
            dy,
            nodes,
            inv_dx: 1.0 / dx,
            inv_dy: 1.0 / dy,
            nx_f,
            ny_f,
            inv_nx: 1.0 / nx_f,
            inv_ny: 1.0 / ny_f,
            inner: nx.saturating_sub(3),
            interpolation: Interpolation::default(),
            provenance,
        })
    }

    /// Nodes along X, n_x.
    #[must_use]
    pub fn nx(&self) -> usize {
        self.nx
    }

    /// Nodes along Y, n_y.
    #[must_use]
    pub fn ny(&self) -> usize {
        self.ny
    }

    /// Grid spacing along X, Δx \[m\].
    #[must_use]
    pub fn dx(&self) -> f64 {
        self.dx
    }

    /// Grid spacing along Y, Δy \[m\].
    #[must_use]
    pub fn dy(&self) -> f64 {
        self.dy
    }

    /// Period along X, Lx = n_x Δx \[m\].
    #[must_use]
    pub fn period_x(&self) -> f64 {
        self.nx_f * self.dx
    }

    /// Period along Y, Ly = n_y Δy \[m\].
    #[must_use]
    pub fn period_y(&self) -> f64 {
        self.ny_f * self.dy
    }

    /// Node heights s \[m\], row-major: `heights()[j * nx + i]` sits at
    /// X = i Δx, Y = j Δy.
    #[must_use]
    pub fn heights(&self) -> &[f64] {
        &self.nodes[self.nx..(self.ny + 1) * self.nx]
    }

    /// Height s \[m\] of node (i, j), indices taken modulo (n_x, n_y).
    #[must_use]
    pub fn node(&self, i: isize, j: isize) -> f64 {
        let i = i.rem_euclid(self.nx as isize) as usize;
        let j = j.rem_euclid(self.ny as isize) as usize;
        self.nodes[(j + 1) * self.nx + i]
    }

    /// Where the surface came from: its kind, parameters and seed.
    #[must_use]
    pub fn provenance(&self) -> &Provenance {
        &self.provenance
    }

    /// The interpolation used between nodes.
    #[must_use]
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// The same surface, interpolated with `interpolation` (Catmull-Rom by default).
    #[must_use]
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Surface {
        self.interpolation = interpolation;
        self
    }

    /// Cell coordinate of x along one axis: index i ∈ [0, n) of the cell
    /// \[i, i + 1\] and fraction t ∈ \[0, 1\] within it.
    ///
    /// `u` = x/Δx inside the first period [0, n) is used as it is (the
    /// common case, one predictable branch); otherwise [`locate_wrapped`]
    /// brings it there. The index comes from the bits of the floor's float
    /// sum ([`floor_index`]): no saturating float → integer cast, no
    /// division. The index is in [0, n) for every input; NaN gives a NaN
    /// fraction.
    #[inline(always)]
    fn locate(u: f64, n: usize, n_f: f64, inv_n: f64) -> (usize, f64) {
        if (0.0..n_f).contains(&u) {
            let (f, i) = floor_index(u);
            (i, u - f)
        } else {
            locate_wrapped(u, n, n_f, inv_n)
        }
    }

    /// The Catmull-Rom sample at (x, y) \[m\].
    #[inline(always)]
    fn sample_catmull_rom(&self, x: f64, y: f64) -> Sample {
        let (i, tx) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
        self.catmull_rom_at(i, || catmull_rom(tx), y)
    }

    /// The Catmull-Rom sample in cell column `i` at y \[m\], `x_weights`
    /// giving the X weights and their derivatives (called once, after the
    /// stencil is read: the order the compiler schedules best).
    #[inline(always)]
    fn catmull_rom_at(&self, i: usize, x_weights: impl FnOnce() -> Weights, y: f64) -> Sample {
        let (j, ty) = Self::locate(y * self.inv_dy, self.ny, self.ny_f, self.inv_ny);
        if i.wrapping_sub(1) < self.inner {
            // Rows j − 1 ..= j + 2 are storage rows j ..= j + 3, and columns
            // i − 1 ..= i + 2 are consecutive: four runs of four nodes.
            let nx = self.nx;
            let block = &self.nodes[j * nx + i - 1..];
            let (r0, rest) = block.split_at(nx);
            let (r1, rest) = rest.split_at(nx);
            let (r2, r3) = rest.split_at(nx);
            let stencil = [row4(r0), row4(r1), row4(r2), row4(r3)];
            combine(&stencil, &x_weights(), ty, self.inv_dx, self.inv_dy)
        } else {
            self.catmull_rom_at_seam(i, &x_weights(), j, ty)
        }
    }

    /// [`catmull_rom_at`](Self::catmull_rom_at) in the cells whose stencil
    /// columns wrap around the X seam (i = 0, nx − 2, nx − 1, or any cell of
    /// a grid under four columns): three cells of a row, rarely sampled,
    /// kept out of line.
    #[cold]
    #[inline(never)]
    fn catmull_rom_at_seam(&self, i: usize, wx: &Weights, j: usize, ty: f64) -> Sample {
        let nx = self.nx;
        let before = if i == 0 { nx - 1 } else { i - 1 };
        let after = if i + 1 == nx { 0 } else { i + 1 };
        let after2 = if after + 1 == nx { 0 } else { after + 1 };
        let mut stencil = [[0.0; 4]; 4];
        for (k, out) in stencil.iter_mut().enumerate() {
            let row = &self.nodes[(j + k) * nx..(j + k + 1) * nx];
            *out = [row[before], row[i], row[after], row[after2]];
        }
        combine(&stencil, wx, ty, self.inv_dx, self.inv_dy)
    }

    /// The bilinear sample at (x, y) \[m\]: for comparisons only, kept out
    /// of line so that the Catmull-Rom path inlines into callers whole.
    #[inline(never)]
    fn sample_bilinear(&self, x: f64, y: f64) -> Sample {
        let (i, tx) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
        let (j, ty) = Self::locate(y * self.inv_dy, self.ny, self.ny_f, self.inv_ny);
        let i1 = if i + 1 == self.nx { 0 } else { i + 1 };
        // Rows j and j + 1 are storage rows j + 1 and j + 2 (a ghost row for
        // j = ny − 1).
        let r0 = (j + 1) * self.nx;
        let r1 = r0 + self.nx;
        let h = &self.nodes;
        let (h00, h10, h01, h11) = (h[r0 + i], h[r0 + i1], h[r1 + i], h[r1 + i1]);
        let bottom = h00 + tx * (h10 - h00);
        let top = h01 + tx * (h11 - h01);
        Sample {
            height: bottom + ty * (top - bottom),
            slope_x: ((1.0 - ty) * (h10 - h00) + ty * (h11 - h01)) * self.inv_dx,
            slope_y: (top - bottom) * self.inv_dy,
        }
    }
}

/// Catmull-Rom weights of a cell's four nodes along one axis and their
/// derivatives d/dt, as [`catmull_rom`] gives them.
type Weights = ([f64; 4], [f64; 4]);

/// The Catmull-Rom sample of a 4 × 4 `stencil` (rows j − 1 ..= j + 2 by
/// columns i − 1 ..= i + 2) with the X weights `wx` and the fraction `ty`
/// of the cell along Y, with the inverse spacings \[1/m\].
///
/// Along X within each of the four rows first (the value and d/dt_x), then
/// along Y, each sum of four in two independent pairs ([`dot4`]).
#[inline(always)]
fn combine(stencil: &[[f64; 4]; 4], wx: &Weights, ty: f64, inv_dx: f64, inv_dy: f64) -> Sample {
    let [r0, r1, r2, r3] = stencil;
    let (wx, dwx) = (&wx.0, &wx.1);
    let v = [dot4(wx, r0), dot4(wx, r1), dot4(wx, r2), dot4(wx, r3)];
    let a = [dot4(dwx, r0), dot4(dwx, r1), dot4(dwx, r2), dot4(dwx, r3)];
    let (wy, dwy) = catmull_rom(ty);
    Sample {
        height: dot4(&wy, &v),
        slope_x: dot4(&wy, &a) * inv_dx,
        slope_y: dot4(&dwy, &v) * inv_dy,
    }
}

/// Index of the first NaN or infinite value of `v`, if any.
///
/// The common answer is none, after one pass: h − h is 0 for a finite h and
/// NaN otherwise, summed in eight independent lanes (which the compiler
/// vectorizes, unlike a search that stops at the first hit).
#[allow(
    clippy::eq_op,
    reason = "h − h is the test: 0 for finite h, NaN for NaN and ±∞"
)]
fn first_non_finite(v: &[f64]) -> Option<usize> {
    let mut lanes = [0.0f64; 8];
    let mut chunks = v.chunks_exact(8);
    for c in &mut chunks {
        for (l, h) in lanes.iter_mut().zip(c) {
            *l += h - h;
        }
    }
    let tail_finite = chunks.remainder().iter().all(|h| h.is_finite());
    if tail_finite && lanes.iter().all(|l| *l == 0.0) {
        None
    } else {
        v.iter().position(|h| !h.is_finite())
    }
}

/// The wrapped case of [`Surface::locate`], u outside [0, n): u is brought
/// into \[0, n\] as `rem_euclid` would, with a multiply by the precomputed
/// 1/n instead of a division; rounding may leave it a hair below 0 (then n
/// is added) or at n (then the index wraps to 0 with t = 0: the end of the
/// last cell is the start of the first). The clamp keeps absurdly far
/// coordinates (|x| ≥ 2^51 Δx, where no digit of the fraction is left)
/// finite; NaN stays NaN, with index 0.
#[inline(always)]
fn locate_wrapped(u: f64, n: usize, n_f: f64, inv_n: f64) -> (usize, f64) {
    let mut r = u - floor_fast(u * inv_n) * n_f;
    if r < 0.0 {
        r += n_f;
    }
    let r = r.clamp(0.0, n_f);
    let (f, i) = floor_index(r);
    // i = n at r = n wraps to 0, and so does NaN's index (as a saturating
    // cast would give).
    (if i < n { i } else { 0 }, r - f)
}

/// 1.5 · 2^52: added to |v| < 2^51, it leaves round(v) in the low bits of the
/// sum's mantissa, and subtracted again, round(v) as a float.
const MAGIC: f64 = 6_755_399_441_055_744.0;

/// ⌊v⌋ for |v| < 2^51 without a libm call: adding and subtracting 1.5·2^52
/// rounds to the nearest integer (round-to-nearest-even arithmetic), and one
/// compare steps down where that rounded up. Beyond 2^51 it returns a nearby
/// integer-valued float, which [`locate_wrapped`] tolerates.
#[inline(always)]
fn floor_fast(v: f64) -> f64 {
    let r = (v + MAGIC) - MAGIC;
    // r − 0 is r, even −0: a select of the step, not a branch on it (which
    // way rounding went is a coin toss for points spread over a cell).
    r - if r > v { 1.0 } else { 0.0 }
}

/// ⌊v⌋ as a float and as an index, for 0 ≤ v < 2^51 (or NaN: then a NaN
/// float and some index): the float as [`floor_fast`], the index read from
/// the bits of v + 1.5·2^52, whose mantissa's low bits hold round(v) — no
/// float → integer conversion at all.
#[inline(always)]
fn floor_index(v: f64) -> (f64, usize) {
    let sum = v + MAGIC;
    let r = sum - MAGIC;
    // v ≥ 0 (or NaN, whose bits are larger still): no underflow.
    let k = sum.to_bits().wrapping_sub(MAGIC.to_bits()) as usize;
    // r = round(v) > v ≥ 0 means r ≥ 1 and k ≥ 1; as in `floor_fast`, the
    // step is selected, not branched on.
    let up = r > v;
    (
        r - if up { 1.0 } else { 0.0 },
        k.wrapping_sub(usize::from(up)),
    )
}

/// The first four nodes of `row`.
#[inline(always)]
fn row4(row: &[f64]) -> [f64; 4] {
    let four: &[f64; 4] = row[..4].try_into().unwrap_or(&[0.0; 4]);
    *four
}

/// Σ w_k v_k over four terms, in two independent pairs.
#[inline(always)]
fn dot4(w: &[f64; 4], v: &[f64; 4]) -> f64 {
    (w[0] * v[0] + w[1] * v[1]) + (w[2] * v[2] + w[3] * v[3])
}

impl HeightField for Surface {
    /// Height and slopes at (x, y) \[m\] from the surface's interpolant,
    /// periodic in both directions; the slopes are the exact derivatives of
    /// the same interpolant.
    ///
    /// Always inlined: it is the slider's hot path, and a call costs a
    /// tenth of the sample (the result comes back through memory).
    #[inline(always)]
    fn sample(&self, x: f64, y: f64) -> Sample {
        match self.interpolation {
            Interpolation::CatmullRom => self.sample_catmull_rom(x, y),
            Interpolation::Bilinear => self.sample_bilinear(x, y),
        }
    }

    /// As [`sample`](HeightField::sample) at each point, bit for bit; a
    /// point whose x is that of the point before it (the same bits) reuses
    /// its cell column and X weights.
    #[inline]
    fn sample_many(&self, points: &[(f64, f64)], out: &mut [Sample]) {
        assert_eq!(
            points.len(),
            out.len(),
            "sample_many: as many outputs as points"
        );
        if self.interpolation != Interpolation::CatmullRom {
            for (o, &(x, y)) in out.iter_mut().zip(points) {
                *o = self.sample(x, y);
            }
            return;
        }
        // The X half of the previous point: the bits of its x, its cell
        // column and its weights; the bits start as the complement of the
        // first point's, so that the first point computes its own.
        let Some(&(first, _)) = points.first() else {
            return;
        };
        let mut bits = !first.to_bits();
        let mut i = 0;
        let mut wx = ([0.0; 4], [0.0; 4]);
        for (o, &(x, y)) in out.iter_mut().zip(points) {
            if x.to_bits() != bits {
                bits = x.to_bits();
                let (cell, t) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
                i = cell;
                wx = catmull_rom(t);
            }
            *o = self.catmull_rom_at(i, || wx, y);
        }
    }

    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        Some((self.dx, self.dy))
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
    fn locate_wraps_negative_and_far_coordinates() {
        let n = 8;
        let (nf, inv) = (8.0, 0.125);
        assert_eq!(Surface::locate(0.0, n, nf, inv), (0, 0.0));
        assert_eq!(Surface::locate(8.0, n, nf, inv), (0, 0.0));
        assert_eq!(Surface::locate(-0.25, n, nf, inv), (7, 0.75));
        assert_eq!(Surface::locate(-8.25, n, nf, inv), (7, 0.75));
        assert_eq!(Surface::locate(17.5, n, nf, inv), (1, 0.5));
        assert_eq!(Surface::locate(-17.5, n, nf, inv), (6, 0.5));
        // A hair below zero lands at the very end of the last cell (u + n
        // rounds to n), which is the start of the first.
        assert_eq!(Surface::locate(-1e-300, n, nf, inv), (0, 0.0));
        // Far but finite coordinates give an index in range and a finite
        // fraction in [0, 1]; non-finite ones an index in range.
        for u in [1e300, -1e300, 3e17, -3e17, f64::MAX] {
            let (i, t) = Surface::locate(u, n, nf, inv);
            assert!(i < n && (0.0..=1.0).contains(&t), "{u}: {i} {t}");
        }
        for u in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (i, _) = Surface::locate(u, n, nf, inv);
            assert!(i < n);
        }
    }

    #[test]
    fn floor_fast_is_floor() {
        for v in [
            0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.5, -2.5, 1e-300, -1e-300, 123456.999, -7.0000001,
        ] {
            assert_eq!(floor_fast(v), v.floor(), "{v}");
        }
        for k in -1000..1000 {
            let v = f64::from(k) * 0.37;
            assert_eq!(floor_fast(v), v.floor(), "{v}");
        }
        let big = 2f64.powi(51) - 0.5;
        assert_eq!(floor_fast(big), big.floor());
        assert_eq!(floor_fast(-big), (-big).floor());
    }

    #[test]
    fn first_non_finite_finds_the_first_bad_height() {
        for n in [0usize, 1, 7, 8, 9, 64, 67] {
            let v: Vec<f64> = (0..n).map(|k| k as f64 - 3.5).collect();
            assert_eq!(first_non_finite(&v), None);
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for at in 0..n {
                    let mut w = v.clone();
                    w[at] = bad;
                    if at + 2 < n {
                        w[at + 2] = f64::NAN;
                    }
                    assert_eq!(first_non_finite(&w), Some(at), "{n} {at} {bad}");
                }
            }
        }
    }

    /// The sampler as it was before issue 17, verbatim but for names: a copy
    /// of the grid padded with wrapped ghost nodes (one before, two after each
    /// axis), the cell found with a saturating float → integer cast. The new
    /// sampler must give its results bit for bit.
    mod reference {
        use super::{dot4, floor_fast};
        use crate::interpolation::catmull_rom;
        use crate::{Sample, Surface};

        pub(super) struct Padded {
            nx: usize,
            ny: usize,
            padded: Vec<f64>,
            stride: usize,
            inv_dx: f64,
            inv_dy: f64,
            nx_f: f64,
            ny_f: f64,
            inv_nx: f64,
            inv_ny: f64,
        }

        impl Padded {
            pub(super) fn new(s: &Surface) -> Padded {
                let (nx, ny) = (s.nx(), s.ny());
                let stride = nx + 3;
                let mut padded = Vec::with_capacity(stride * (ny + 3));
                for jp in 0..ny + 3 {
                    let j = (jp + ny * 2 - 1) % ny;
                    let row = &s.heights()[j * nx..(j + 1) * nx];
                    padded.extend((0..stride).map(|ip| row[(ip + nx * 2 - 1) % nx]));
                }
                let (nx_f, ny_f) = (nx as f64, ny as f64);
                Padded {
                    nx,
                    ny,
                    padded,
                    stride,
                    inv_dx: 1.0 / s.dx(),
                    inv_dy: 1.0 / s.dy(),
                    nx_f,
                    ny_f,
                    inv_nx: 1.0 / nx_f,
                    inv_ny: 1.0 / ny_f,
                }
            }

            fn locate(u: f64, n: usize, n_f: f64, inv_n: f64) -> (usize, f64) {
                let r = if (0.0..n_f).contains(&u) {
                    u
                } else {
                    let mut r = u - floor_fast(u * inv_n) * n_f;
                    if r < 0.0 {
                        r += n_f;
                    }
                    r.clamp(0.0, n_f)
                };
                let f = floor_fast(r);
                let t = r - f;
                let i = f as usize;
                let i = if i >= n { i.wrapping_sub(n) } else { i };
                (i.min(n - 1), t)
            }

            fn row4(block: &[f64], start: usize) -> [f64; 4] {
                match block.get(start..start + 4) {
                    Some(&[a, b, c, d]) => [a, b, c, d],
                    _ => [0.0; 4],
                }
            }

            pub(super) fn catmull_rom(&self, x: f64, y: f64) -> Sample {
                let (i, tx) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
                let (j, ty) = Self::locate(y * self.inv_dy, self.ny, self.ny_f, self.inv_ny);
                let (wx, dwx) = catmull_rom(tx);
                let (wy, dwy) = catmull_rom(ty);
                let base = j * self.stride + i;
                let block = &self.padded[base..base + 3 * self.stride + 4];
                let r = [0, 1, 2, 3].map(|k| Self::row4(block, k * self.stride));
                let v = r.map(|r| dot4(&wx, &r));
                let a = r.map(|r| dot4(&dwx, &r));
                Sample {
                    height: dot4(&wy, &v),
                    slope_x: dot4(&wy, &a) * self.inv_dx,
                    slope_y: dot4(&dwy, &v) * self.inv_dy,
                }
            }

            pub(super) fn bilinear(&self, x: f64, y: f64) -> Sample {
                let (i, tx) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
                let (j, ty) = Self::locate(y * self.inv_dy, self.ny, self.ny_f, self.inv_ny);
                let start = (j + 1) * self.stride + i + 1;
                let h00 = self.padded[start];
                let h10 = self.padded[start + 1];
                let h01 = self.padded[start + self.stride];
                let h11 = self.padded[start + self.stride + 1];
                let bottom = h00 + tx * (h10 - h00);
                let top = h01 + tx * (h11 - h01);
                Sample {
                    height: bottom + ty * (top - bottom),
                    slope_x: ((1.0 - ty) * (h10 - h00) + ty * (h11 - h01)) * self.inv_dx,
                    slope_y: (top - bottom) * self.inv_dy,
                }
            }
        }
    }

    /// Bit patterns of a sample, NaNs all alike.
    fn bits(s: Sample) -> [u64; 3] {
        [s.height, s.slope_x, s.slope_y].map(|v| if v.is_nan() { u64::MAX } else { v.to_bits() })
    }

    /// Coordinates that probe every branch: random ones within a period,
    /// negative ones, ones many periods away and absurdly far, exact cell
    /// edges and their neighbouring floats either side, period ends, zeros
    /// of both signs and non-finite values.
    fn probes(n: usize, d: f64, rng: &mut impl FnMut() -> f64) -> Vec<f64> {
        let period = n as f64 * d;
        let mut v = Vec::new();
        for _ in 0..300 {
            v.push(rng() * period);
            v.push(-rng() * period);
            v.push((rng() - 0.5) * 2e3 * period);
            v.push((rng() - 0.5) * 1e15 * d);
        }
        for k in -3..=(n as i64 + 3) {
            let edge = k as f64 * d;
            v.extend([edge, edge.next_up(), edge.next_down()]);
            let edge = k as f64 * d + 7.0 * period;
            v.extend([edge, edge.next_up(), edge.next_down()]);
        }
        v.extend([
            0.0,
            -0.0,
            period,
            -period,
            period.next_down(),
            (-period).next_up(),
            -1e-300,
            1e-300,
            f64::MIN_POSITIVE,
            1e300,
            -1e300,
            f64::MAX,
            f64::MIN,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]);
        v
    }

    #[test]
    fn sampler_is_bit_identical_to_the_padded_copy_sampler() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        // SplitMix64 → uniform in [0, 1).
        let mut rng = move || {
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            (z ^ (z >> 31)) as f64 / 2f64.powi(64)
        };
        for (nx, ny, dx, dy) in [
            (64, 48, 2e-6, 2e-6),
            (37, 29, 2.5e-6, 1.7e-6),
            (4, 4, 1.0, 1.0),
            (3, 5, 0.1, 0.3),
            (2, 1, 1e-3, 2e-3),
            (1, 1, 1.0, 1.0),
            (1, 7, 1.0, 0.5),
            (4800, 6, 2e-6, 2e-6),
        ] {
            let heights: Vec<f64> = (0..nx * ny).map(|_| rng() - 0.5).collect();
            assert!(heights.iter().all(|h| h.is_finite()));
            let s = Surface::from_heights(nx, ny, dx, dy, heights).unwrap();
            let old = reference::Padded::new(&s);
            let bilinear = s.clone().with_interpolation(Interpolation::Bilinear);
            let xs = probes(nx, dx, &mut rng);
            let ys = probes(ny, dy, &mut rng);
            for k in 0..xs.len().max(ys.len()) {
                let x = xs[k % xs.len()];
                // Each x against every 7th y probe, and y probe k too (so
                // every y probe is met).
                let own = ys[k % ys.len()];
                for &y in ys.iter().skip(k % 7).step_by(7).chain([&own]) {
                    let (c, o) = (s.sample(x, y), old.catmull_rom(x, y));
                    assert_eq!(bits(c), bits(o), "{nx}x{ny} ({x:e}, {y:e})");
                    let (b, o) = (bilinear.sample(x, y), old.bilinear(x, y));
                    assert_eq!(bits(b), bits(o), "bilinear {nx}x{ny} ({x:e}, {y:e})");
                }
                // Three pads, two of them at the same x, as the slider
                // samples them.
                let next = xs[(k + 1) % xs.len()];
                let points = [
                    (x, own),
                    (x, ys[(k + 3) % ys.len()]),
                    (next, ys[(k + 5) % ys.len()]),
                ];
                for field in [&s, &bilinear] {
                    let mut out = [Sample::default(); 3];
                    field.sample_many(&points, &mut out);
                    for (p, got) in points.iter().zip(out) {
                        assert_eq!(bits(got), bits(field.sample(p.0, p.1)), "{nx}x{ny} {p:?}");
                    }
                }
            }
        }
    }
}
