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
