//! The stop time: the stepper ends exactly on it, bit for bit, and composes with events.
#![allow(
    clippy::float_cmp,
    reason = "landing on the stop time bit for bit is the point of these tests"
)]

mod common;

use common::Oscillator;
use hdi_ode::{
    AdaptiveOptions, OdeError, StepControl, StepOutcome, Stepper, StepperOptions, System,
};
use nalgebra::SVector;

/// Steps of `h` until the stop time; returns the outcomes.
fn to_stop<S: System<2>>(sys: &mut S, s: &mut Stepper<2>, h: f64) -> Vec<StepOutcome> {
    let mut out = Vec::new();
    loop {
        let o = s.step(sys, h).unwrap();
        out.push(o);
        if let StepOutcome::StopReached { .. } = o {
            return out;
        }
        assert!(out.len() < 100_000, "no stop");
    }
}

#[test]
fn ten_steps_of_a_tenth_end_on_one_bit_for_bit() {
    // 0.1 is not a binary fraction: the sum of ten of them is 0.9999999999999999, and
    // a caller that steps by h would need an eleventh sliver step. The stop time ends
    // the tenth step on 1.0 exactly.
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    s.set_stop_time(1.0).unwrap();
    assert_eq!(s.stop_time(), Some(1.0));
    let out = to_stop(&mut sys, &mut s, 0.1);
    assert_eq!(out.len(), 10);
    assert_eq!(*out.last().unwrap(), StepOutcome::StopReached { t: 1.0 });
    assert_eq!(s.t().to_bits(), 1.0f64.to_bits());
    assert_eq!(s.stop_time(), None, "cleared once reached");
    assert_eq!(s.stats().steps, 10);
    // The steps are the caller's: the naive sum of ten tenths falls short of 1.
    let naive = (0..10).fold(0.0, |t: f64, _| t + 0.1);
    assert!(naive < 1.0);
}

#[test]
fn no_sliver_step_is_left_before_the_stop_time() {
    // A stop time 1e-15 past ten steps: the tenth step goes to it instead of leaving a
    // step of 1e-15 s (1e-14 of h, lost in the round-off of t ≈ 1).
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let t_stop = 1.0 + 1e-15;
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    s.set_stop_time(t_stop).unwrap();
    let out = to_stop(&mut sys, &mut s, 0.1);
    assert_eq!(out.len(), 10);
    assert_eq!(s.t(), t_stop);
}

#[test]
fn adaptive_steps_end_on_the_stop_time_too() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let opts = StepperOptions {
        control: StepControl::Adaptive(AdaptiveOptions::new(1e-10, SVector::repeat(1e-10))),
        ..StepperOptions::default()
    };
    let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
    s.set_stop_time(std::f64::consts::PI).unwrap();
    let out = to_stop(&mut sys, &mut s, 1.0);
    assert_eq!(s.t(), std::f64::consts::PI);
    // every step but the last is an ordinary one
    assert!(
        out[..out.len() - 1]
            .iter()
            .all(|o| matches!(o, StepOutcome::Advanced { .. }))
    );
    // At t = π the exact state is (−1, 0); the controller holds the local error to
    // ~1e-10 over ~100 steps, and the oscillator neither grows nor damps errors.
    let err = (s.y() - sys.exact(s.t())).amax();
    assert!(err < 1e-8, "error {err:e}");
}

/// A clock, y' = 1 from y = 0 (so y = t exactly at binary fractions), with the one
/// switching function g = c − y: it crosses from > 0 to ≤ 0 at t = c.
struct Clock {
    c: f64,
}
impl System<2> for Clock {
    fn rhs(&mut self, _t: f64, _y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(1.0, 0.0)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[0] = self.c - y[0];
    }
}

#[test]
fn an_event_on_the_stop_time_comes_first_then_the_stop_without_work() {
    // g reaches 0 (the ≤ 0 side) exactly at the end of the second quarter step: the
    // bracket closes on the end, which is the stop time. (Gill's weights do not sum to
    // 1 exactly in floating point, so c is the numerical y at 0.5 s, not 0.5.)
    let mut probe = Clock { c: 10.0 };
    let mut p = Stepper::new(&mut probe, 0.0, SVector::zeros(), StepperOptions::default()).unwrap();
    p.step(&mut probe, 0.25).unwrap();
    p.step(&mut probe, 0.25).unwrap();
    let mut sys = Clock { c: p.y()[0] };
    let mut s = Stepper::new(&mut sys, 0.0, SVector::zeros(), StepperOptions::default()).unwrap();
    s.set_stop_time(0.5).unwrap();
    assert_eq!(
        s.step(&mut sys, 0.25).unwrap(),
        StepOutcome::Advanced { t: 0.25 }
    );
    assert_eq!(
        s.step(&mut sys, 0.25).unwrap(),
        StepOutcome::Event { index: 0, t: 0.5 }
    );
    assert_eq!(s.stop_time(), Some(0.5), "still set after the event");
    let work = *s.stats();
    assert_eq!(
        s.step(&mut sys, 0.25).unwrap(),
        StepOutcome::StopReached { t: 0.5 }
    );
    assert_eq!(*s.stats(), work, "the stop costs nothing");
    assert_eq!(s.stop_time(), None);
}

#[test]
fn an_event_inside_the_shortened_step_is_landed_on_and_the_stop_follows() {
    let mut sys = Clock { c: 0.3 };
    let mut s = Stepper::new(&mut sys, 0.0, SVector::zeros(), StepperOptions::default()).unwrap();
    s.set_stop_time(0.45).unwrap();
    // One step of 1 s is shortened to 0.45 s, and the crossing at 0.3 s inside it ends
    // it: the landing is at most event_time_tol·0.45 s past the crossing.
    match s.step(&mut sys, 1.0).unwrap() {
        StepOutcome::Event { index: 0, t } => {
            assert!((0.0..=1e-6 * 0.45).contains(&(t - 0.3)), "t = {t}")
        }
        other => panic!("{other:?}"),
    }
    // the rest of the way, to the stop time exactly
    assert_eq!(
        s.step(&mut sys, 1.0).unwrap(),
        StepOutcome::StopReached { t: 0.45 }
    );
    // without a stop time, steps are the caller's again
    assert_eq!(
        s.step(&mut sys, 1.0).unwrap(),
        StepOutcome::Advanced { t: 1.45 }
    );
}

#[test]
fn bad_stop_times_are_refused_and_one_can_be_cleared() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 1.0, y0, StepperOptions::default()).unwrap();
    for t in [1.0, 0.5, f64::NAN, f64::INFINITY] {
        match s.set_stop_time(t) {
            Err(OdeError::InvalidOption { name, .. }) => assert_eq!(name, "t_stop"),
            other => panic!("{t}: {other:?}"),
        }
    }
    s.set_stop_time(2.0).unwrap();
    s.clear_stop_time();
    assert_eq!(
        s.step(&mut sys, 2.0).unwrap(),
        StepOutcome::Advanced { t: 3.0 }
    );
}
