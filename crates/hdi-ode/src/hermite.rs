//! Cubic Hermite dense output: the vector interpolant of one accepted step, and the
//! scalar cubic with its stationary points and the bounds of its Hermite basis.

use nalgebra::SVector;

use crate::OdeError;

/// A scalar cubic Hermite on the unit interval s ∈ \[0, 1\]: values p0, p1 at the ends
/// and scaled slopes m0 = h ṗ(t0), m1 = h ṗ(t1) (slopes per unit s, for a step of
/// length h \[s\] mapped onto s = (t − t0)/h).
///
/// p(s) = (2s³ − 3s² + 1) p0 + (s³ − 2s² + s) m0 + (−2s³ + 3s²) p1 + (s³ − s²) m1.
///
/// The units of p are the caller's (a gap in m, a state component); m0, m1 carry the
/// same units (slope times the step).
///
/// # Examples
/// ```
/// use hdi_ode::CubicHermite;
/// // p(s) = s³ − s: p(0) = p(1) = 0, p'(0) = −1, p'(1) = 2; its minimum is at 1/√3.
/// let p = CubicHermite { p0: 0.0, m0: -1.0, p1: 0.0, m1: 2.0 };
/// let s: Vec<f64> = p.stationary_points().into_iter().flatten().collect();
/// assert_eq!(s.len(), 1);
/// assert!((s[0] - 1.0 / 3f64.sqrt()).abs() < 1e-15);
/// assert!((p.value(0.5) + 0.375).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CubicHermite {
    /// Value at s = 0 \[unit of p\].
    pub p0: f64,
    /// Scaled slope at s = 0, h ṗ(t0) \[unit of p\].
    pub m0: f64,
    /// Value at s = 1 \[unit of p\].
    pub p1: f64,
    /// Scaled slope at s = 1, h ṗ(t1) \[unit of p\].
    pub m1: f64,
}

impl CubicHermite {
    /// The cubic of a step of length h \[s\] with values p0, p1 and time derivatives
    /// d0, d1 \[unit of p per s\] at its ends: m0 = h d0, m1 = h d1.
    #[inline]
    #[must_use]
    pub fn from_ends(h: f64, p0: f64, d0: f64, p1: f64, d1: f64) -> Self {
        CubicHermite {
            p0,
            m0: h * d0,
            p1,
            m1: h * d1,
        }
    }

    /// p(s) at the fraction s ∈ \[0, 1\] of the step (it extrapolates outside).
    #[inline]
    #[must_use]
    pub fn value(&self, s: f64) -> f64 {
        let s2 = s * s;
        let s3 = s2 * s;
        (2.0 * s3 - 3.0 * s2 + 1.0) * self.p0
            + (s3 - 2.0 * s2 + s) * self.m0
            + (-2.0 * s3 + 3.0 * s2) * self.p1
            + (s3 - s2) * self.m1
    }

    /// dp/ds at s \[unit of p\]; divide by h for the time derivative.
    #[inline]
    #[must_use]
    pub fn derivative(&self, s: f64) -> f64 {
        let [_, a1, a2, a3] = self.coefficients();
        a1 + s * (2.0 * a2 + 3.0 * s * a3)
    }

    /// Monomial coefficients (a0, a1, a2, a3): p(s) = a0 + a1 s + a2 s² + a3 s³.
    #[inline]
    #[must_use]
    pub fn coefficients(&self) -> [f64; 4] {
        let (p0, m0, p1, m1) = (self.p0, self.m0, self.p1, self.m1);
        [
            p0,
            m0,
            -3.0 * p0 - 2.0 * m0 + 3.0 * p1 - m1,
            2.0 * p0 + m0 - 2.0 * p1 + m1,
        ]
    }

    /// The interior stationary points s ∈ (0, 1) of p, where dp/ds = 0 (none, one or
    /// two; the ends are not included). With the ends they are every candidate for
    /// the extrema of p over the step.
    #[inline]
    #[must_use]
    pub fn stationary_points(&self) -> [Option<f64>; 2] {
        let [_, a1, a2, a3] = self.coefficients();
        unit_roots(3.0 * a3, 2.0 * a2, a1)
    }

    /// The interior stationary points s ∈ (0, 1) of the combination q(s) = α p(s) +
    /// β dp/ds (β in units of α per unit s): a linear law of a value and its rate,
    /// such as a spring-damper force −k g − c ġ along a gap g, which is α = −k,
    /// β = −c/h.
    #[inline]
    #[must_use]
    pub fn combination_stationary_points(&self, alpha: f64, beta: f64) -> [Option<f64>; 2] {
        let [_, a1, a2, a3] = self.coefficients();
        // q'(s) = α (a1 + 2 a2 s + 3 a3 s²) + β (2 a2 + 6 a3 s).
        unit_roots(
            3.0 * alpha * a3,
            2.0 * alpha * a2 + 6.0 * beta * a3,
            alpha * a1 + 2.0 * beta * a2,
        )
    }

    /// An upper bound of p over \[0, 1\] from the Hermite basis:
    /// max(p0, p1) + 4/27 (|m0| + |m1|). The value basis functions are ≥ 0 and sum to
    /// 1, and each slope basis function is at most 4/27 in magnitude (s(1 − s)² at
    /// s = 1/3). It costs no root: compare it with a running maximum to skip the
    /// search of [`stationary_points`](Self::stationary_points) when it cannot win.
    #[inline]
    #[must_use]
    pub fn upper_bound(&self) -> f64 {
        self.p0.max(self.p1) + 4.0 / 27.0 * (self.m0.abs() + self.m1.abs())
    }

    /// A lower bound of p over \[0, 1\]: min(p0, p1) − 4/27 (|m0| + |m1|)
    /// (as [`upper_bound`](Self::upper_bound)).
    #[inline]
    #[must_use]
    pub fn lower_bound(&self) -> f64 {
        self.p0.min(self.p1) - 4.0 / 27.0 * (self.m0.abs() + self.m1.abs())
    }

    /// A bound of |dp/ds| over \[0, 1\]: 1.5 |p1 − p0| + |m0| + |m1| (the value basis
    /// has slope 6s(1 − s) ≤ 1.5 in magnitude, each slope basis function a slope of at
    /// most 1). Divide by h for a bound of the time derivative.
    #[inline]
    #[must_use]
    pub fn slope_bound(&self) -> f64 {
        1.5 * (self.p1 - self.p0).abs() + (self.m0.abs() + self.m1.abs())
    }
}

/// Roots in (0, 1) of a s² + b s + c, by the numerically stable formula; a linear
/// equation when |a| is below 1e-12 of the largest coefficient.
#[inline]
fn unit_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    let inside = |s: f64| (s.is_finite() && s > 0.0 && s < 1.0).then_some(s);
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return [None, None];
    }
    if a.abs() <= 1e-12 * scale {
        return if b == 0.0 {
            [None, None]
        } else {
            [inside(-c / b), None]
        };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return [None, None];
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let r2 = if q == 0.0 { None } else { inside(c / q) };
    [inside(q / a), r2]
}

/// The dense output of one accepted step: its ends (t0, y0, f0) and (t1, y1, f1),
/// with f = y' the stepper's own derivatives, and the cubic Hermite between them.
///
/// Third-order accurate (error O(h⁴)) for a smooth solution, and C¹ from step to step
/// (each end's value and slope are the step's own), so it samples a fourth-order run at
/// any time without shortening steps. f1 is the derivative at the step's end, which the
/// next step reuses as its first stage: asking for it costs nothing when the caller goes
/// on. Get one from [`Stepper::dense_output`](crate::Stepper::dense_output).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseStep<const N: usize> {
    /// Start of the step t0 \[s\].
    pub t0: f64,
    /// End of the step t1 \[s\].
    pub t1: f64,
    /// State at t0.
    pub y0: SVector<f64, N>,
    /// State at t1.
    pub y1: SVector<f64, N>,
    /// Derivative y'(t0) \[unit of y per s\].
    pub f0: SVector<f64, N>,
    /// Derivative y'(t1) \[unit of y per s\], under the discrete state of the step.
    pub f1: SVector<f64, N>,
}

impl<const N: usize> DenseStep<N> {
    /// Step length h = t1 − t0 \[s\].
    #[inline]
    #[must_use]
    pub fn h(&self) -> f64 {
        self.t1 - self.t0
    }

    /// The scalar cubic of component `i` on s ∈ \[0, 1\].
    ///
    /// # Panics
    /// If `i >= N`.
    #[inline]
    #[must_use]
    pub fn component(&self, i: usize) -> CubicHermite {
        let h = self.h();
        CubicHermite::from_ends(h, self.y0[i], self.f0[i], self.y1[i], self.f1[i])
    }

    /// The interpolated state at t \[s\], t0 ≤ t ≤ t1; y0 and y1 exactly at the ends.
    ///
    /// # Errors
    /// [`OdeError::OutsideStep`] for a t outside \[t0, t1\] (or NaN): the cubic
    /// would extrapolate.
    #[inline]
    pub fn interpolate(&self, t: f64) -> Result<SVector<f64, N>, OdeError> {
        if !(t >= self.t0 && t <= self.t1) {
            return Err(OdeError::OutsideStep {
                t,
                t0: self.t0,
                t1: self.t1,
            });
        }
        let h = self.h();
        if h == 0.0 {
            return Ok(self.y0);
        }
        let s = (t - self.t0) / h;
        Ok(SVector::from_fn(|r, _| {
            CubicHermite {
                p0: self.y0[r],
                m0: h * self.f0[r],
                p1: self.y1[r],
                m1: h * self.f1[r],
            }
            .value(s)
        }))
    }
}

/// The cubic Hermite interpolant through (t0, y0, f0) and (t1, y1, f1), at t.
///
/// `f0`, `f1` are the derivatives y'(t0), y'(t1). The same cubic as
/// [`DenseStep::interpolate`], for points that are not a stepper's step; outside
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
    SVector::from_fn(|r, _| CubicHermite::from_ends(h, y0[r], f0[r], y1[r], f1[r]).value(s))
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests: the ends and small-integer coefficients are exact"
)]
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
        let d = DenseStep {
            t0: 0.5,
            t1: 1.5,
            y0,
            y1,
            f0: f,
            f1: f,
        };
        assert_eq!(d.interpolate(0.5), Ok(y0));
        assert_eq!(d.interpolate(1.5), Ok(y1));
    }

    #[test]
    fn times_outside_the_step_are_refused() {
        let z = SVector::<f64, 1>::zeros();
        let d = DenseStep {
            t0: 1.0,
            t1: 2.0,
            y0: z,
            y1: z,
            f0: z,
            f1: z,
        };
        for t in [0.999_999, 2.000_001, f64::NAN] {
            assert!(
                matches!(d.interpolate(t), Err(OdeError::OutsideStep { .. })),
                "{t}"
            );
        }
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

    /// p(s) = s³ − s: p0 = 0, p1 = 0, m0 = p'(0) = −1, m1 = p'(1) = 2.
    const CUBIC: CubicHermite = CubicHermite {
        p0: 0.0,
        m0: -1.0,
        p1: 0.0,
        m1: 2.0,
    };

    #[test]
    fn a_cubic_is_reproduced_with_its_stationary_point() {
        for s in [0.1, 0.5, 0.9] {
            // a handful of roundings of O(1) numbers
            approx::assert_relative_eq!(CUBIC.value(s), s * s * s - s, max_relative = 1e-14);
            approx::assert_relative_eq!(
                CUBIC.derivative(s),
                3.0 * s * s - 1.0,
                max_relative = 1e-14
            );
        }
        assert_eq!(CUBIC.coefficients(), [0.0, -1.0, 0.0, 1.0]);
        let found: Vec<f64> = CUBIC.stationary_points().into_iter().flatten().collect();
        assert_eq!(found.len(), 1);
        approx::assert_relative_eq!(found[0], 1.0 / 3f64.sqrt(), max_relative = 1e-14);
    }

    #[test]
    fn stationary_points_of_a_combination_are_the_closed_form() {
        // q = α (s³ − s) + β (3s² − 1): q' = 3α s² + 6β s − α = 0 at
        // s = (−β ± √(β² + α²/3)) / α.
        for (alpha, beta) in [(1.0, 0.3), (-2.0, 0.5), (1.0, -0.2), (4.0, 0.0)] {
            let root = (-beta + (beta * beta + alpha * alpha / 3.0f64).sqrt()) / alpha;
            let other = (-beta - (beta * beta + alpha * alpha / 3.0f64).sqrt()) / alpha;
            let mut expect: Vec<f64> = [root, other]
                .into_iter()
                .filter(|s| *s > 0.0 && *s < 1.0)
                .collect();
            let mut found: Vec<f64> = CUBIC
                .combination_stationary_points(alpha, beta)
                .into_iter()
                .flatten()
                .collect();
            expect.sort_by(f64::total_cmp);
            found.sort_by(f64::total_cmp);
            assert_eq!(found.len(), expect.len(), "α = {alpha}, β = {beta}");
            for (f, e) in found.iter().zip(&expect) {
                // the stable quadratic formula on O(1) coefficients: a few ulps
                approx::assert_relative_eq!(*f, *e, max_relative = 1e-14);
            }
        }
        // β = 0 is p's own stationary point
        assert_eq!(
            CUBIC.combination_stationary_points(1.0, 0.0),
            CUBIC.stationary_points()
        );
    }

    #[test]
    fn a_straight_line_has_no_interior_stationary_point() {
        // p = 2 s + 1: a3 = a2 = 0, so p' = 2 never vanishes.
        let line = CubicHermite {
            p0: 1.0,
            m0: 2.0,
            p1: 3.0,
            m1: 2.0,
        };
        assert_eq!(line.stationary_points(), [None, None]);
        let flat = CubicHermite::default();
        assert_eq!(flat.stationary_points(), [None, None]);
    }
}
