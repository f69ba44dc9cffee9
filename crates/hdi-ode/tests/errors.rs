//! Typed errors: bad options, blow-ups, chattering, too-small steps.

mod common;

use common::Oscillator;
use hdi_ode::{
    AdaptiveOptions, ChatterGuard, OdeError, StepControl, StepOutcome, Stepper, StepperOptions,
    System,
};
use nalgebra::SVector;

#[test]
fn bad_steps_are_typed_errors() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(s.step(&mut sys, h), Err(OdeError::InvalidStep { .. })),
            "h = {h}"
        );
    }
    // nothing moved
    assert_eq!(s.stats().steps, 0);
    // a step lost in the round-off of t
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 1.0, y0, StepperOptions::default()).unwrap();
    assert!(matches!(
        s.step(&mut sys, 1e-20),
        Err(OdeError::StepTooSmall { .. })
    ));
}

#[test]
fn bad_options_are_typed_errors_naming_the_field() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let tol = |v: f64| StepperOptions::<2> {
        event_time_tol: v,
        ..StepperOptions::default()
    };
    // the event tolerance is relative to the step, so it must be below 1
    for v in [0.0, -1e-6, 1.0, 2.0, f64::NAN] {
        match Stepper::new(&mut sys, 0.0, y0, tol(v)) {
            Err(OdeError::InvalidTolerance { name, .. }) => assert_eq!(name, "event_time_tol"),
            other => panic!("{v}: {other:?}"),
        }
    }
    let ad = |f: &dyn Fn(&mut AdaptiveOptions<2>)| {
        let mut a = AdaptiveOptions::default();
        f(&mut a);
        Stepper::new(
            &mut Oscillator { omega: 1.0 },
            0.0,
            y0,
            StepperOptions {
                control: StepControl::Adaptive(a),
                ..StepperOptions::default()
            },
        )
        .err()
    };
    let name_of = |e: Option<OdeError>| match e {
        Some(OdeError::InvalidTolerance { name, .. } | OdeError::InvalidOption { name, .. }) => {
            name
        }
        other => panic!("{other:?}"),
    };
    assert_eq!(name_of(ad(&|a| a.rtol = -1.0)), "rtol");
    assert_eq!(name_of(ad(&|a| a.atol[1] = f64::NAN)), "atol");
    assert_eq!(
        name_of(ad(&|a| (a.rtol, a.atol) = (0.0, SVector::zeros()))),
        "atol"
    );
    assert_eq!(name_of(ad(&|a| a.safety = 0.0)), "safety");
    assert_eq!(name_of(ad(&|a| a.min_factor = 1.0)), "min_factor");
    assert_eq!(name_of(ad(&|a| a.max_factor = 1.0)), "max_factor");
    assert_eq!(name_of(ad(&|a| a.h_min = -1.0)), "h_min");
    assert_eq!(name_of(ad(&|a| a.h_init = 0.0)), "h_init");
    assert!(ad(&|_| ()).is_none());
    let guard = |chatter| StepperOptions::<2> {
        chatter,
        ..StepperOptions::default()
    };
    for (chatter, name) in [
        (
            ChatterGuard::Window {
                max_events: 200,
                window: f64::NAN,
            },
            "chatter.window",
        ),
        (
            ChatterGuard::Window {
                max_events: 0,
                window: 1e-9,
            },
            "chatter.max_events",
        ),
        (
            ChatterGuard::Relative {
                max_events: 200,
                steps: 0.0,
            },
            "chatter.steps",
        ),
        (
            ChatterGuard::Relative {
                max_events: 0,
                steps: 1.0,
            },
            "chatter.max_events",
        ),
    ] {
        assert_eq!(
            name_of(Stepper::new(&mut sys, 0.0, y0, guard(chatter)).err()),
            name
        );
    }
    assert!(matches!(
        Stepper::new(
            &mut sys,
            0.0,
            SVector::<f64, 2>::new(f64::NAN, 0.0),
            StepperOptions::default()
        ),
        Err(OdeError::NonFinite { .. })
    ));
}

/// y' = y², y(0) = 1: y = 1/(1 − t) blows up at t = 1.
struct BlowUp;
impl System<1> for BlowUp {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(y[0] * y[0])
    }
}

#[test]
fn a_blow_up_ends_in_an_error_not_a_non_finite_state() {
    let y0 = SVector::<f64, 1>::new(1.0);
    let mut s = Stepper::new(&mut BlowUp, 0.0, y0, StepperOptions::default()).unwrap();
    let err = loop {
        match s.step(&mut BlowUp, 0.3) {
            Ok(_) => assert!(s.y()[0].is_finite()),
            Err(e) => break e,
        }
    };
    assert!(matches!(err, OdeError::NonFinite { .. }), "{err:?}");
    // adaptive: the controller shrinks the step toward the pole until h_min
    let opts = StepperOptions {
        control: StepControl::Adaptive(AdaptiveOptions {
            h_min: 1e-9,
            ..AdaptiveOptions::new(1e-8, SVector::repeat(1e-8))
        }),
        ..StepperOptions::default()
    };
    let mut s = Stepper::new(&mut BlowUp, 0.0, y0, opts).unwrap();
    let err = loop {
        if let Err(e) = s.step(&mut BlowUp, 0.1) {
            break e;
        }
        // finite while Ok (the numerical pole lags the exact one at t = 1, so
        // t itself may pass 1), and a bounded number of steps to the error
        assert!(s.y()[0].is_finite() && s.stats().steps < 100_000);
    };
    assert!(matches!(err, OdeError::StepTooSmall { .. }), "{err:?}");
}

/// A clock y' = 1 with g = sin(π y / p): a crossing every p seconds.
struct Chatter {
    p: f64,
}
impl System<1> for Chatter {
    fn rhs(&mut self, _t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(1.0)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 1>, g: &mut [f64]) {
        g[0] = (std::f64::consts::PI * y[0] / self.p).sin();
    }
}

/// The slider's guard, in absolute time: 200 events within 1 ns (model.md §8).
fn window_guard() -> StepperOptions<1> {
    StepperOptions {
        chatter: ChatterGuard::Window {
            max_events: 200,
            window: 1e-9,
        },
        ..StepperOptions::default()
    }
}

#[test]
fn chattering_is_an_error_naming_time_and_event() {
    // one crossing every 1 ps: 201 events within 1 ns after ~0.2 ns
    let mut sys = Chatter { p: 1e-12 };
    let y0 = SVector::<f64, 1>::new(0.5e-12);
    let mut s = Stepper::new(&mut sys, 0.0, y0, window_guard()).unwrap();
    let mut events = 0;
    let err = loop {
        match s.step(&mut sys, 0.7e-12) {
            Ok(StepOutcome::Event { .. }) => events += 1,
            Ok(StepOutcome::Advanced { .. } | StepOutcome::StopReached { .. }) => {}
            Err(e) => break e,
        }
        assert!(events <= 200, "no error after {events} events");
    };
    match err {
        OdeError::Chattering {
            t,
            index,
            count,
            window,
        } => {
            assert_eq!((index, count), (0, 201));
            assert_eq!(window.to_bits(), 1e-9f64.to_bits());
            // the 201st crossing is at (200 + 1/2) ps from y0 = 0.5 ps, i.e. t ≈ 200.5 ps
            assert!((t - 200.5e-12).abs() < 1e-15, "t = {t:e}");
        }
        other => panic!("{other:?}"),
    }
    // ... and sparse events never trip it
    let mut sys = Chatter { p: 1e-8 };
    let mut s = Stepper::new(&mut sys, 0.0, y0, window_guard()).unwrap();
    for _ in 0..4000 {
        s.step(&mut sys, 0.7e-9).unwrap();
    }
    assert!(s.stats().events > 200);
}

/// y' = 1 with g = (y − 1)² − 0.01: two crossings, at 0.9 and 1.1.
struct Dip;
impl System<1> for Dip {
    fn rhs(&mut self, _t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(1.0)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 1>, g: &mut [f64]) {
        g[0] = (y[0] - 1.0).powi(2) - 0.01;
    }
}

#[test]
fn the_sign_scan_catches_two_crossings_in_one_step() {
    let y0 = SVector::<f64, 1>::new(0.5);
    // without the scan both ends are > 0: the dip is missed (documented)
    let mut s = Stepper::new(&mut Dip, 0.5, y0, StepperOptions::default()).unwrap();
    assert!(matches!(
        s.step(&mut Dip, 1.0),
        Ok(StepOutcome::Advanced { .. })
    ));
    // with 4 sub-samples, the one at 1.0 is inside the dip
    let opts = StepperOptions {
        scan_substeps: 4,
        ..StepperOptions::default()
    };
    let mut s = Stepper::new(&mut Dip, 0.5, y0, opts).unwrap();
    match s.step(&mut Dip, 1.0).unwrap() {
        StepOutcome::Event { index: 0, t } => {
            // landed within 1e-6 of the step (1 s) past the first crossing
            assert!((0.0..=1e-6).contains(&(t - 0.9)), "t = {t}");
        }
        other => panic!("{other:?}"),
    }
    // samples at 0.75 and 1.0 (the second found it), each one re-integration
    assert_eq!(s.stats().scan_steps, 2);
}

/// A system whose event count changes under the stepper.
struct Shifty(usize);
impl System<1> for Shifty {
    fn rhs(&mut self, _t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(1.0)
    }
    fn event_count(&self) -> usize {
        self.0
    }
    fn events(&mut self, _t: f64, _y: &SVector<f64, 1>, g: &mut [f64]) {
        g.fill(1.0);
    }
}

#[test]
fn a_changed_event_count_is_an_error() {
    let mut sys = Shifty(1);
    let mut s = Stepper::new(&mut sys, 0.0, SVector::zeros(), StepperOptions::default()).unwrap();
    s.step(&mut sys, 0.1).unwrap();
    sys.0 = 2;
    s.refresh_events(&mut sys);
    assert_eq!(
        s.step(&mut sys, 0.1),
        Err(OdeError::EventCountChanged {
            expected: 1,
            found: 2
        })
    );
}
