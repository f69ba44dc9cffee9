//! Any height field sampled at the nodes of a grid.

use crate::{HeightField, Provenance, Surface, SurfaceError};

impl Surface {
    /// The grid of `field`'s heights at the nodes X = i Δx, Y = j Δy, i < nx, j < ny
    /// (Δx, Δy \[m\]): an analytic field (a [`Sinusoid`](crate::Sinusoid), a user's own
    /// [`HeightField`]) made a grid, to write as `.npy` or to measure with
    /// [`stats`](crate::stats). The grid is periodic with periods nx Δx, ny Δy; a field
    /// that is not leaves a seam at the period's edge (for a sinusoid,
    /// [`Surface::sinusoidal`] refuses one).
    ///
    /// # Errors
    /// As [`Surface::from_heights`]: a zero count, a bad spacing, a non-finite height.
    ///
    /// # Examples
    /// ```
    /// use hdi_surface::{HeightField, Sinusoid, Surface};
    /// let wave = Sinusoid::along_x(1e-9, 40e-6);
    /// let grid = Surface::from_field(&wave, 40, 4, 2e-6, 2e-6)?;
    /// assert_eq!(grid.node(5, 0), wave.height(10e-6, 0.0));
    /// # Ok::<(), hdi_surface::SurfaceError>(())
    /// ```
    pub fn from_field<F: HeightField + ?Sized>(
        field: &F,
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
    ) -> Result<Surface, SurfaceError> {
        let n = nx.checked_mul(ny).ok_or(SurfaceError::InvalidCount {
            field: "nx * ny",
            value: usize::MAX,
            expected: "a grid whose node count fits in usize".to_owned(),
        })?;
        let mut heights = Vec::with_capacity(n);
        for j in 0..ny {
            for i in 0..nx {
                heights.push(field.height(i as f64 * dx, j as f64 * dy));
            }
        }
        Surface::with_provenance(nx, ny, dx, dy, heights, Provenance::User)
    }
}
