//! The periodic height grid and its C¹ interpolant.

use std::fmt;

use crate::error::{count, positive};
use crate::interpolation::catmull_rom;
use crate::{HeightField, Interpolation, Provenance, Sample, SurfaceError};

/// Ghost nodes on each side of the padded copy: one before, two after, the
/// reach of the 4 × 4 Catmull-Rom stencil of cell \[i, i + 1\].
const PAD_BEFORE: usize = 1;
const PAD_AFTER: usize = 2;

/// A periodic height field on a regular grid.
///
/// Node (i, j) — column i along X, row j along Y — sits at X = i Δx,
/// Y = j Δy and holds `heights()[j * nx + i]` (row-major, rows along Y). The
/// field repeats with periods Lx = nx Δx and Ly = ny Δy (model.md §4).
///
/// Besides the heights, a surface keeps a copy padded with wrapped ghost
/// nodes so that [`sample`](HeightField::sample) reads its 4 × 4 stencil
/// without any modulo: the hot path does two floors, a few compares and
/// sixteen loads.
#[derive(Clone, PartialEq)]
pub struct Surface {
    nx: usize,
    ny: usize,
    dx: f64,
    dy: f64,
    heights: Vec<f64>,
    /// (ny + 3) rows of (nx + 3) nodes: node (i, j) of the period, for
    /// i ∈ \[−1, nx + 1\], j ∈ \[−1, ny + 1\], at `(j + 1) * stride + i + 1`.
    padded: Vec<f64>,
    stride: usize,
    inv_dx: f64,
    inv_dy: f64,
    nx_f: f64,
    ny_f: f64,
    inv_nx: f64,
    inv_ny: f64,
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

    /// Validates and builds; every constructor ends here.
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
        let expected = nx.checked_mul(ny).ok_or(SurfaceError::InvalidCount {
            field: "nx * ny",
            value: usize::MAX,
            expected: "a grid whose node count fits in usize".to_owned(),
        })?;
        if heights.len() != expected {
            return Err(SurfaceError::ShapeMismatch {
                nx,
                ny,
                expected,
                found: heights.len(),
            });
        }
        if let Some(k) = heights.iter().position(|h| !h.is_finite()) {
            return Err(SurfaceError::NonFiniteHeight {
                i: k % nx,
                j: k / nx,
                value: heights[k],
            });
        }
        let stride = nx + PAD_BEFORE + PAD_AFTER;
        let rows = ny + PAD_BEFORE + PAD_AFTER;
        let mut padded = Vec::with_capacity(stride * rows);
        for jp in 0..rows {
            // Row jp of the padded copy is row jp − 1 of the period, wrapped.
            let j = (jp + ny * (PAD_BEFORE + 1) - PAD_BEFORE) % ny;
            let row = &heights[j * nx..(j + 1) * nx];
            padded
                .extend((0..stride).map(|ip| row[(ip + nx * (PAD_BEFORE + 1) - PAD_BEFORE) % nx]));
        }
        let nx_f = nx as f64;
        let ny_f = ny as f64;
        Ok(Surface {
            nx,
            ny,
            dx,
            dy,
            heights,
            padded,
            stride,
            inv_dx: 1.0 / dx,
            inv_dy: 1.0 / dy,
            nx_f,
            ny_f,
            inv_nx: 1.0 / nx_f,
            inv_ny: 1.0 / ny_f,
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
        &self.heights
    }

    /// Height s \[m\] of node (i, j), indices taken modulo (n_x, n_y).
    #[must_use]
    pub fn node(&self, i: isize, j: isize) -> f64 {
        let i = i.rem_euclid(self.nx as isize) as usize;
        let j = j.rem_euclid(self.ny as isize) as usize;
        self.heights[j * self.nx + i]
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
    /// common case, one predictable branch). Otherwise it is brought into
    /// \[0, n\] as `rem_euclid` would, with a multiply by the precomputed 1/n
    /// instead of a division; rounding may leave it a hair below 0 (then n is
    /// added) or at n (then the index wraps to 0 with t = 0: the end of the
    /// last cell is the start of the first). The clamp keeps absurdly far
    /// coordinates (|x| ≥ 2^51 Δx, where no digit of the fraction is left)
    /// finite; NaN stays NaN. Floors use [`floor_fast`], not `f64::floor`,
    /// which is a libm call on baseline x86-64. The index is in [0, n) for
    /// every input.
    #[inline(always)]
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
        // `as` saturates (NaN → 0); f ∈ [0, n] here.
        let i = f as usize;
        let i = if i >= n { i.wrapping_sub(n) } else { i };
        (i.min(n - 1), t)
    }

    #[inline(always)]
    fn sample_catmull_rom(&self, x: f64, y: f64) -> Sample {
        let (i, tx) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
        let (j, ty) = Self::locate(y * self.inv_dy, self.ny, self.ny_f, self.inv_ny);
        let (wx, dwx) = catmull_rom(tx);
        let (wy, dwy) = catmull_rom(ty);
        // Stencil columns i − 1 ..= i + 2 are padded columns i ..= i + 3, rows
        // likewise.
        let base = j * self.stride + i;
        let block = &self.padded[base..base + 3 * self.stride + 4];
        let (r0, r1, r2, r3) = (
            row4(block, 0),
            row4(block, self.stride),
            row4(block, 2 * self.stride),
            row4(block, 3 * self.stride),
        );
        // Along X within each of the four rows: the value and d/dt_x.
        let v = [
            dot4(&wx, &r0),
            dot4(&wx, &r1),
            dot4(&wx, &r2),
            dot4(&wx, &r3),
        ];
        let a = [
            dot4(&dwx, &r0),
            dot4(&dwx, &r1),
            dot4(&dwx, &r2),
            dot4(&dwx, &r3),
        ];
        Sample {
            height: dot4(&wy, &v),
            slope_x: dot4(&wy, &a) * self.inv_dx,
            slope_y: dot4(&dwy, &v) * self.inv_dy,
        }
    }

    #[inline(always)]
    fn sample_bilinear(&self, x: f64, y: f64) -> Sample {
        let (i, tx) = Self::locate(x * self.inv_dx, self.nx, self.nx_f, self.inv_nx);
        let (j, ty) = Self::locate(y * self.inv_dy, self.ny, self.ny_f, self.inv_ny);
        let start = (j + PAD_BEFORE) * self.stride + i + PAD_BEFORE;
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

/// ⌊v⌋ for |v| < 2^51 without a libm call: adding and subtracting 1.5·2^52
/// rounds to the nearest integer (round-to-nearest-even arithmetic), and one
/// compare steps down where that rounded up. Beyond 2^51 it returns a nearby
/// integer-valued float, which [`Surface::locate`] tolerates.
#[inline(always)]
fn floor_fast(v: f64) -> f64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0; // 1.5 · 2^52
    let r = (v + MAGIC) - MAGIC;
    if r > v { r - 1.0 } else { r }
}

/// Four consecutive nodes of `block` from `start` (in range by construction).
#[inline(always)]
fn row4(block: &[f64], start: usize) -> [f64; 4] {
    match block.get(start..start + 4) {
        Some(&[a, b, c, d]) => [a, b, c, d],
        _ => [0.0; 4],
    }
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
    #[inline]
    fn sample(&self, x: f64, y: f64) -> Sample {
        match self.interpolation {
            Interpolation::CatmullRom => self.sample_catmull_rom(x, y),
            Interpolation::Bilinear => self.sample_bilinear(x, y),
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
    fn padded_copy_wraps_the_period() {
        let h: Vec<f64> = (0..12).map(f64::from).collect();
        let s = Surface::from_heights(4, 3, 1.0, 1.0, h).unwrap();
        for jp in 0..s.ny + 3 {
            for ip in 0..s.nx + 3 {
                let want = s.node(ip as isize - 1, jp as isize - 1);
                assert_eq!(s.padded[jp * s.stride + ip], want);
            }
        }
    }
}
