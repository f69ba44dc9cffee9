//! Dense output of the last accepted step: exact on cubics, fourth order on the
//! oscillator, free when the caller goes on, and refused where it would be wrong.
#![allow(
    clippy::float_cmp,
    reason = "a step's ends are the stepper's own times and states, bit for bit"
)]

mod common;

use common::{Bounce, Oscillator};
use hdi_ode::{CubicHermite, OdeError, StepOutcome, Stepper, StepperOptions, System};
use nalgebra::SVector;
use proptest::prelude::*;

/// y' = 3t²: y = t³, a cubic in t that Gill's method integrates exactly (a quadrature
/// of degree 2) and the cubic Hermite reproduces exactly.
struct Cube;
impl System<1> for Cube {
    fn rhs(&mut self, t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(3.0 * t * t)
    }
}

#[test]
fn a_cubic_solution_is_interpolated_exactly() {
    let mut sys = Cube;
    let mut s = Stepper::new(&mut sys, 0.0, SVector::zeros(), StepperOptions::default()).unwrap();
    for _ in 0..8 {
        s.step(&mut sys, 0.25).unwrap();
        let d = s.dense_output(&mut sys).unwrap();
        for k in 0..=10 {
            let t = d.t0 + (d.t1 - d.t0) * f64::from(k) / 10.0;
            let y = d.interpolate(t).unwrap()[0];
            // t ≤ 2, y ≤ 8: the Hermite basis sums a few O(8) terms, a few ulps of 8
            approx::assert_abs_diff_eq!(y, t * t * t, epsilon = 1e-14);
        }
        // the ends are the step's own points, bit for bit
        assert_eq!(d.interpolate(d.t1).unwrap(), *s.y());
    }
}

/// Largest error of the dense output at the midpoints of the steps over 10 s.
fn midpoint_error(h: f64) -> f64 {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    let n = (10.0 / h).round() as usize;
    let mut worst: f64 = 0.0;
    for _ in 0..n {
        s.step(&mut sys, h).unwrap();
        let d = s.dense_output(&mut sys).unwrap();
        let tm = 0.5 * (d.t0 + d.t1);
        worst = worst.max((d.interpolate(tm).unwrap() - sys.exact(tm)).amax());
    }
    worst
}

#[test]
fn dense_output_is_fourth_order_on_the_oscillator() {
    // The midpoint error is the interpolant's own, h⁴/384·|y⁗| at leading order, plus
    // the method's global error, also O(h⁴): halving h divides the sum by 16, ±1.5 for
    // the next order at h = 0.1 (as the oscillator's own convergence test).
    let errs: Vec<f64> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| midpoint_error(h))
        .collect();
    for w in errs.windows(2) {
        let ratio = w[0] / w[1];
        assert!((ratio - 16.0).abs() < 1.5, "ratio {ratio}, errors {errs:?}");
    }
}

#[test]
fn dense_output_costs_nothing_when_the_caller_goes_on() {
    // f1 of a step is the next step's first stage: n steps with their dense output
    // cost the 4n right-hand sides of n plain steps, plus the last step's f1.
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    for _ in 0..100 {
        s.step(&mut sys, 0.01).unwrap();
        s.interpolate(&mut sys, s.t() - 0.005).unwrap();
    }
    assert_eq!(s.stats().rhs_calls, 4 * 100 + 1);
}

#[test]
fn dense_output_is_refused_where_it_would_be_wrong() {
    let mut sys = Bounce::baseline();
    let y0 = sys.y0();
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    // no step yet
    assert_eq!(
        s.dense_output(&mut sys),
        Err(OdeError::NoDenseOutput { t: 0.0 })
    );
    let h = 1e-3;
    // to the first contact
    let t_event = loop {
        if let StepOutcome::Event { t, .. } = s.step(&mut sys, h).unwrap() {
            break t;
        }
    };
    // taken before the switch, it is the flight's step ...
    let before = s.dense_output(&mut sys).unwrap();
    assert_eq!(before.t1, t_event);
    sys.contact = true;
    s.refresh_events(&mut sys);
    // ... and stays that step's after it
    assert_eq!(s.dense_output(&mut sys), Ok(before));
    // outside the step
    assert!(matches!(
        before.interpolate(t_event + 1e-9),
        Err(OdeError::OutsideStep { .. })
    ));
    // Not taken before the switch: the end derivative would be the contact's, not the
    // flight's, so there is none.
    let mut sys = Bounce::baseline();
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    while !matches!(s.step(&mut sys, h).unwrap(), StepOutcome::Event { .. }) {}
    sys.contact = true;
    s.refresh_events(&mut sys);
    assert!(matches!(
        s.dense_output(&mut sys),
        Err(OdeError::NoDenseOutput { .. })
    ));
    // The next step has its own.
    s.step(&mut sys, h).unwrap();
    let d = s.dense_output(&mut sys).unwrap();
    assert_eq!(d.t0, t_event);
}

#[test]
fn set_state_keeps_a_taken_dense_output_and_drops_the_register() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let opts = StepperOptions {
        form: hdi_ode::GillForm::Register,
        ..StepperOptions::default()
    };
    let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
    s.step(&mut sys, 0.1).unwrap();
    let d = s.dense_output(&mut sys).unwrap();
    assert!(s.register().amax() > 0.0);
    let jump = SVector::<f64, 2>::new(0.5, 0.0);
    s.set_state(&mut sys, jump).unwrap();
    assert_eq!((s.t(), *s.y()), (d.t1, jump));
    assert_eq!(s.register(), &SVector::<f64, 2>::zeros());
    assert_eq!(s.dense_output(&mut sys), Ok(d));
    // a non-finite state is refused and the old one kept
    let bad = SVector::<f64, 2>::new(f64::NAN, 0.0);
    assert!(matches!(
        s.set_state(&mut sys, bad),
        Err(OdeError::NonFinite { .. })
    ));
    assert_eq!(*s.y(), jump);
}

fn finite() -> impl Strategy<Value = f64> {
    -10.0f64..10.0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The bounds of the Hermite basis hold over the whole step, and the extrema are at
    /// the ends or the stationary points (so a search over those finds them).
    #[test]
    fn basis_bounds_hold_and_extrema_are_at_stationary_points(
        p0 in finite(), m0 in finite(), p1 in finite(), m1 in finite(),
    ) {
        let c = CubicHermite { p0, m0, p1, m1 };
        let candidates: Vec<f64> = [0.0, 1.0]
            .into_iter()
            .chain(c.stationary_points().into_iter().flatten())
            .map(|s| c.value(s))
            .collect();
        let max = candidates.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let min = candidates.iter().copied().fold(f64::INFINITY, f64::min);
        // Values of O(10) summed from four O(10) terms: a few ulps of 40 is 1e-13.
        let slack = 1e-13;
        for k in 0..=1000 {
            let s = f64::from(k) / 1000.0;
            let v = c.value(s);
            prop_assert!(v <= max + slack && v >= min - slack, "s = {s}: {v} outside [{min}, {max}]");
            prop_assert!(v <= c.upper_bound() + slack && v >= c.lower_bound() - slack);
            prop_assert!(c.derivative(s).abs() <= c.slope_bound() + slack);
        }
    }
}
