//! The Runge–Kutta–Gill step, in Butcher form and in Gill's register form
//! (model.md §8, paper §V; Gill 1951).
//!
//! Both are pure, allocation-free functions of the system, the start point and
//! the step. The `_with_derivative` variants take f(t, y) from the caller, so a
//! step that is tried several times from the same start (error control, event
//! refinement) evaluates it once.

use crate::System;
use nalgebra::SVector;
use std::f64::consts::{FRAC_1_SQRT_2, SQRT_2};

/// Nodes c_i of Gill's tableau (model.md §8).
pub const GILL_C: [f64; 4] = [0.0, 0.5, 0.5, 1.0];

/// Coefficients a_ij of Gill's tableau, row i (strictly lower triangle; model.md §8).
pub const GILL_A: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0, 0.0],
    [(SQRT_2 - 1.0) / 2.0, 1.0 - SQRT_2 / 2.0, 0.0, 0.0],
    [0.0, -SQRT_2 / 2.0, 1.0 + SQRT_2 / 2.0, 0.0],
];

/// Weights b_i of Gill's tableau: (1, 2 − √2, 2 + √2, 1)/6 (model.md §8).
pub const GILL_B: [f64; 4] = [
    1.0 / 6.0,
    (2.0 - SQRT_2) / 6.0,
    (2.0 + SQRT_2) / 6.0,
    1.0 / 6.0,
];

/// Register-form constants A_j = (1/2, 1 − √½, 1 + √½, 1/6) (model.md §8).
pub const GILL_REG_A: [f64; 4] = [0.5, 1.0 - FRAC_1_SQRT_2, 1.0 + FRAC_1_SQRT_2, 1.0 / 6.0];
/// Register-form constants B_j = (2, 1, 1, 2) (model.md §8).
pub const GILL_REG_B: [f64; 4] = [2.0, 1.0, 1.0, 2.0];
/// Register-form constants C_j = (1/2, 1 − √½, 1 + √½, 1/2) (model.md §8).
pub const GILL_REG_C: [f64; 4] = [0.5, 1.0 - FRAC_1_SQRT_2, 1.0 + FRAC_1_SQRT_2, 0.5];

/// One Gill step in Butcher form from (t, y) over h \[s\]; returns y(t + h).
///
/// Four right-hand-side evaluations.
///
/// # Examples
/// ```
/// use hdi_ode::{gill_step, System};
/// use nalgebra::SVector;
/// struct Decay;
/// impl System<1> for Decay {
///     fn rhs(&mut self, _t: f64, y: &SVector<f64, 1>) -> SVector<f64, 1> { -y }
/// }
/// let y = gill_step(&mut Decay, 0.0, &SVector::<f64, 1>::new(1.0), 0.1);
/// // local error of a 4th-order step: about h^5/120 = 8e-8
/// assert!((y[0] - (-0.1f64).exp()).abs() < 1e-7);
/// ```
#[inline]
#[must_use]
pub fn gill_step<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let f0 = sys.rhs(t, y);
    gill_step_with_derivative(sys, t, y, &f0, h)
}

/// One Gill step in Butcher form with f0 = f(t, y) supplied; three
/// right-hand-side evaluations.
#[inline]
#[must_use]
pub fn gill_step_with_derivative<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let k1 = f0 * h;
    let k2 = sys.rhs(t + GILL_C[1] * h, &(y + k1 * GILL_A[1][0])) * h;
    let k3 = sys.rhs(
        t + GILL_C[2] * h,
        &(y + k1 * GILL_A[2][0] + k2 * GILL_A[2][1]),
    ) * h;
    // a41 = 0: k1 does not enter the fourth stage.
    let k4 = sys.rhs(t + h, &(y + k2 * GILL_A[3][1] + k3 * GILL_A[3][2])) * h;
    y + k1 * GILL_B[0] + k2 * GILL_B[1] + k3 * GILL_B[2] + k4 * GILL_B[3]
}

/// One Gill step in Gill's register form from (t, y) over h \[s\], in place.
///
/// `q` carries the round-off from step to step; start it at zero and keep it
/// with `y`. Four right-hand-side evaluations. Agrees with [`gill_step`] to
/// round-off.
#[inline]
pub fn gill_step_register<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    y: &mut SVector<f64, N>,
    q: &mut SVector<f64, N>,
    h: f64,
) {
    let f0 = sys.rhs(t, y);
    gill_step_register_with_derivative(sys, t, y, q, &f0, h);
}

/// One Gill step in register form with f0 = f(t, y) supplied; three
/// right-hand-side evaluations.
#[inline]
pub fn gill_step_register_with_derivative<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    y: &mut SVector<f64, N>,
    q: &mut SVector<f64, N>,
    f0: &SVector<f64, N>,
    h: f64,
) {
    register_stage(y, q, &(f0 * h), 0);
    let k = sys.rhs(t + 0.5 * h, y) * h;
    register_stage(y, q, &k, 1);
    let k = sys.rhs(t + 0.5 * h, y) * h;
    register_stage(y, q, &k, 2);
    let k = sys.rhs(t + h, y) * h;
    register_stage(y, q, &k, 3);
}

/// Stage j of the register form: r = A_j (k − B_j q), y += r, q += 3r − C_j k
/// (model.md §8), with Gill's round-off compensation: the r that enters q is
/// the increment y actually took, (y + r) − y, so that q carries the rounding
/// of `y += r` into the next stage (Gill 1951, §3). In exact arithmetic this is
/// model.md's formula; in floating point it is what makes the register form
/// worth having: over 1e7 steps of an oscillator its error is 2.2e-15
/// against the Butcher form's 4.0e-13; model.md's literal formula gives
/// 6.9e-11 (tests/oscillator.rs, `round_off_growth_over_1e7_steps`).
#[inline(always)]
fn register_stage<const N: usize>(
    y: &mut SVector<f64, N>,
    q: &mut SVector<f64, N>,
    k: &SVector<f64, N>,
    j: usize,
) {
    for i in 0..N {
        let r = GILL_REG_A[j] * (k[i] - GILL_REG_B[j] * q[i]);
        let y_new = y[i] + r;
        let applied = y_new - y[i];
        y[i] = y_new;
        q[i] += 3.0 * applied - GILL_REG_C[j] * k[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    // The conditions are sums of a few products of O(1) constants: they hold
    // to a few ulps, so 4 ulp of the right side bounds them.
    const EPS: f64 = 4.0 * f64::EPSILON;

    fn a(i: usize, j: usize) -> f64 {
        GILL_A[i][j]
    }

    #[test]
    fn rows_sum_to_nodes() {
        for (row, c) in GILL_A.iter().zip(GILL_C) {
            assert_relative_eq!(row.iter().sum::<f64>(), c, epsilon = EPS);
        }
    }

    #[test]
    fn the_eight_fourth_order_conditions_hold() {
        let b = GILL_B;
        let c = GILL_C;
        let r = 0..4;
        let sum = |f: &dyn Fn(usize) -> f64| r.clone().map(f).sum::<f64>();
        // Σ b_i = 1
        assert_relative_eq!(sum(&|i| b[i]), 1.0, max_relative = EPS);
        // Σ b_i c_i = 1/2
        assert_relative_eq!(sum(&|i| b[i] * c[i]), 0.5, max_relative = EPS);
        // Σ b_i c_i² = 1/3
        assert_relative_eq!(sum(&|i| b[i] * c[i] * c[i]), 1.0 / 3.0, max_relative = EPS);
        // Σ b_i a_ij c_j = 1/6
        let bac = sum(&|i| sum(&|j| b[i] * a(i, j) * c[j]));
        assert_relative_eq!(bac, 1.0 / 6.0, max_relative = EPS);
        // Σ b_i c_i³ = 1/4
        assert_relative_eq!(sum(&|i| b[i] * c[i].powi(3)), 0.25, max_relative = EPS);
        // Σ b_i c_i a_ij c_j = 1/8
        let bcac = sum(&|i| sum(&|j| b[i] * c[i] * a(i, j) * c[j]));
        assert_relative_eq!(bcac, 0.125, max_relative = EPS);
        // Σ b_i a_ij c_j² = 1/12
        let bacc = sum(&|i| sum(&|j| b[i] * a(i, j) * c[j] * c[j]));
        assert_relative_eq!(bacc, 1.0 / 12.0, max_relative = EPS);
        // Σ b_i a_ij a_jk c_k = 1/24
        let baac = sum(&|i| sum(&|j| sum(&|k| b[i] * a(i, j) * a(j, k) * c[k])));
        assert_relative_eq!(baac, 1.0 / 24.0, max_relative = EPS);
    }

    #[test]
    fn register_constants_match_the_tableau() {
        // Gill's register form is the same method: its A_j are the stage
        // increments a_{j+1,j} (and b_4 for the last), model.md §8.
        assert_relative_eq!(GILL_REG_A[0], GILL_A[1][0], epsilon = EPS);
        assert_relative_eq!(GILL_REG_A[1], GILL_A[2][1], epsilon = EPS);
        assert_relative_eq!(GILL_REG_A[2], GILL_A[3][2], epsilon = EPS);
        assert_relative_eq!(GILL_REG_A[3], GILL_B[3], epsilon = EPS);
    }

    struct Poly;
    impl System<1> for Poly {
        // y' = 4 t³: a quartic, which a 4th-order method integrates exactly.
        fn rhs(&mut self, t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
            SVector::<f64, 1>::new(4.0 * t * t * t)
        }
    }

    #[test]
    fn quartic_quadrature_is_exact_in_both_forms() {
        let (t, h): (f64, f64) = (0.3, 0.7);
        let exact = (t + h).powi(4) - t.powi(4);
        let y = gill_step(&mut Poly, t, &SVector::zeros(), h);
        // exact up to the round-off of a handful of O(1) operations
        assert_relative_eq!(y[0], exact, max_relative = 8.0 * f64::EPSILON);
        let (mut yr, mut q) = (SVector::zeros(), SVector::zeros());
        gill_step_register(&mut Poly, t, &mut yr, &mut q, h);
        assert_relative_eq!(yr[0], exact, max_relative = 8.0 * f64::EPSILON);
    }
}
