//! The height-field abstraction: anything that gives a height and its slopes
//! at a point of the disk.

use std::sync::Arc;

/// Point sample of a height field: the height and its two slopes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Height s above the mean plane \[m\].
    pub height: f64,
    /// Slope along the disk's X axis, ∂s/∂X \[-\].
    pub slope_x: f64,
    /// Slope along the disk's Y axis, ∂s/∂Y \[-\].
    pub slope_y: f64,
}

/// Anything the disk can be: grids ([`Surface`](crate::Surface)) and analytic
/// fields ([`Sinusoid`](crate::Sinusoid), [`Flat`]).
///
/// Implementations are cheap and allocation-free: the slider calls
/// [`sample`](HeightField::sample) for every pad at every stage of every step.
pub trait HeightField: Send + Sync {
    /// Height and slopes at disk coordinates (x, y) \[m\]; periodic where the
    /// field is (coordinates are taken modulo the periods, negative ones too).
    fn sample(&self, x: f64, y: f64) -> Sample;

    /// Height s at disk coordinates (x, y) \[m\]; the same value as
    /// `self.sample(x, y).height`.
    fn height(&self, x: f64, y: f64) -> f64 {
        self.sample(x, y).height
    }

    /// Samples at several points at once: `out[k]` becomes the sample at
    /// disk coordinates `points[k]` = (x, y) \[m\], bit for bit what
    /// [`sample`](HeightField::sample) gives there. A field may share work
    /// between the points: a [`Surface`](crate::Surface) shares the X half of
    /// consecutive points with the same x (the slider's pads 2 and 3 sit at
    /// the same X). The default samples each point in turn.
    ///
    /// # Panics
    /// If `points` and `out` differ in length.
    fn sample_many(&self, points: &[(f64, f64)], out: &mut [Sample]) {
        assert_eq!(
            points.len(),
            out.len(),
            "sample_many: as many outputs as points"
        );
        for (o, &(x, y)) in out.iter_mut().zip(points) {
            *o = self.sample(x, y);
        }
    }

    /// Grid spacing (Δx, Δy) \[m\] where the interpolant has breakpoints (cell
    /// edges at X = i Δx, Y = j Δy), `None` for a smooth analytic field.
    ///
    /// An integrator can keep its steps from straddling many breakpoints, or
    /// place them on cell edges; the interpolant is C¹ there but not C².
    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        None
    }
}

impl<T: HeightField + ?Sized> HeightField for &T {
    #[inline]
    fn sample(&self, x: f64, y: f64) -> Sample {
        (**self).sample(x, y)
    }
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        (**self).height(x, y)
    }
    #[inline]
    fn sample_many(&self, points: &[(f64, f64)], out: &mut [Sample]) {
        (**self).sample_many(points, out);
    }
    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        (**self).breakpoint_spacing()
    }
}

impl<T: HeightField + ?Sized> HeightField for Box<T> {
    #[inline]
    fn sample(&self, x: f64, y: f64) -> Sample {
        (**self).sample(x, y)
    }
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        (**self).height(x, y)
    }
    #[inline]
    fn sample_many(&self, points: &[(f64, f64)], out: &mut [Sample]) {
        (**self).sample_many(points, out);
    }
    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        (**self).breakpoint_spacing()
    }
}

impl<T: HeightField + ?Sized> HeightField for Arc<T> {
    #[inline]
    fn sample(&self, x: f64, y: f64) -> Sample {
        (**self).sample(x, y)
    }
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        (**self).height(x, y)
    }
    #[inline]
    fn sample_many(&self, points: &[(f64, f64)], out: &mut [Sample]) {
        (**self).sample_many(points, out);
    }
    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        (**self).breakpoint_spacing()
    }
}

/// The perfectly flat disk, s = 0 everywhere: the analytic counterpart of
/// [`Surface::flat`](crate::Surface::flat), with no grid at all.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Flat;

impl HeightField for Flat {
    #[inline]
    fn sample(&self, _x: f64, _y: f64) -> Sample {
        Sample::default()
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    /// A field whose samples tell the points apart, with the default
    /// `sample_many`.
    struct Plane;

    impl HeightField for Plane {
        fn sample(&self, x: f64, y: f64) -> Sample {
            Sample {
                height: 2.0 * x + 3.0 * y,
                slope_x: 2.0,
                slope_y: 3.0,
            }
        }
    }

    #[test]
    fn sample_many_defaults_to_sample_and_forwards_through_pointers() {
        let points = [(0.5, -1.0), (0.5, 2.0), (1e9, 0.25)];
        let want = points.map(|(x, y)| Plane.sample(x, y));
        let mut out = [Sample::default(); 3];
        Plane.sample_many(&points, &mut out);
        assert_eq!(out, want);
        let boxed: Box<dyn HeightField> = Box::new(Plane);
        let shared: Arc<dyn HeightField> = Arc::new(Plane);
        for field in [&boxed as &dyn HeightField, &shared, &&Plane] {
            let mut out = [Sample::default(); 3];
            field.sample_many(&points, &mut out);
            assert_eq!(out, want);
        }
        let mut none: [Sample; 0] = [];
        Plane.sample_many(&[], &mut none);
    }

    #[test]
    #[should_panic(expected = "as many outputs as points")]
    fn sample_many_wants_one_output_a_point() {
        Plane.sample_many(&[(0.0, 0.0)], &mut [Sample::default(); 2]);
    }

    #[test]
    fn flat_is_zero_everywhere_and_through_every_pointer() {
        let boxed: Box<dyn HeightField> = Box::new(Flat);
        let shared: Arc<dyn HeightField> = Arc::new(Flat);
        for (x, y) in [(0.0, 0.0), (-3.5, 1e9), (1e-12, -7.0)] {
            assert_eq!(Flat.sample(x, y), Sample::default());
            assert_eq!(boxed.sample(x, y), Sample::default());
            assert_eq!(shared.height(x, y), 0.0);
            assert_eq!(Flat.breakpoint_spacing(), None);
        }
    }
}
