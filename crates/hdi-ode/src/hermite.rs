//! Cubic Hermite dense output between two accepted points.

use nalgebra::SVector;

/// The cubic Hermite interpolant through (t0, y0, f0) and (t1, y1, f1), at t.
///
/// `f0`, `f1` are the derivatives y'(t0), y'(t1) (from
/// [`Stepper::derivative_or_eval`](crate::Stepper::derivative_or_eval)).
/// Third-order accurate (error O(h⁴)) for a smooth solution, so it samples a
/// 4th-order run at fixed output times without shortening steps. Outside
/// \[t0, t1\] it extrapolates. If `t1 == t0` it returns `y0`.
///
/// # Examples
/// ```
/// use hdi_ode::hermite;
/// use nalgebra::SVector;
/// // y = t³ is a cubic: the interpolant reproduces it.
/// let v = |x: f64| SVector::<f64, 1>::new(x);
/// let y = hermite(0.0, &v(0.0), &v(0.0), 2.0, &v(8.0), &v(12.0), 1.5);
/// assert!((y[0] - 3.375).abs() < 1e-14);
/// ```
#[inline]
#[must_use]
pub fn hermite<const N: usize>(
    t0: f64,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    t1: f64,
    y1: &SVector<f64, N>,
    f1: &SVector<f64, N>,
    t: f64,
) -> SVector<f64, N> {
    let h = t1 - t0;
    if h == 0.0 {
        return *y0;
    }
    let s = (t - t0) / h;
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    y0 * h00 + f0 * (h10 * h) + y1 * h01 + f1 * (h11 * h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_are_reproduced() {
        let y0 = SVector::<f64, 2>::new(1.0, -2.0);
        let y1 = SVector::<f64, 2>::new(3.0, 5.0);
        let f = SVector::<f64, 2>::new(0.3, 0.7);
        // At s = 0 and s = 1 the basis is exactly (1, 0, 0, 0) and (0, 0, 1, 0).
        assert_eq!(hermite(0.5, &y0, &f, 1.5, &y1, &f, 0.5), y0);
        assert_eq!(hermite(0.5, &y0, &f, 1.5, &y1, &f, 1.5), y1);
    }

    #[test]
    fn error_of_sine_falls_as_h_to_the_fourth() {
        // Midpoint error of the cubic Hermite interpolant of sin: h⁴/384·|sin⁗|
        // at the (fixed) midpoint at leading order, so halving h divides it by
        // 16; the relative correction is O(h²) ≈ 1 % at h = 0.2, inside 10 %.
        let err = |h: f64| {
            let v = |x: f64| SVector::<f64, 1>::new(x);
            let (t0, t1) = (0.5 - 0.5 * h, 0.5 + 0.5 * h);
            let tm = 0.5 * (t0 + t1);
            let y = hermite(
                t0,
                &v(t0.sin()),
                &v(t0.cos()),
                t1,
                &v(t1.sin()),
                &v(t1.cos()),
                tm,
            );
            (y[0] - tm.sin()).abs()
        };
        let r = err(0.2) / err(0.1);
        assert!((r - 16.0).abs() < 1.6, "ratio {r}");
    }
}
