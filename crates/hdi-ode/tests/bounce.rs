//! Events located exactly: a mass dropped onto a linear spring, with exactly
//! known contact and separation times.

mod common;

use common::{Bilinear, Bounce};
use hdi_ode::{
    AdaptiveOptions, GillForm, Locator, Stats, StepControl, StepOutcome, Stepper, StepperOptions,
};
use nalgebra::SVector;

/// Runs the bounce to `t_end` with step bound `h`, switching the contact
/// state at each event; returns the event times, the final state and the work.
fn run(opts: StepperOptions<2>, h: f64, t_end: f64) -> (Vec<f64>, f64, SVector<f64, 2>, Stats) {
    let mut sys = Bounce::baseline();
    let y0 = sys.y0();
    let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
    s.set_stop_time(t_end).unwrap();
    let mut events = Vec::new();
    loop {
        match s.step(&mut sys, h).unwrap() {
            StepOutcome::Advanced { .. } => {}
            StepOutcome::StopReached { t } => {
                assert_eq!(t.to_bits(), t_end.to_bits());
                break;
            }
            StepOutcome::Event { index, t } => {
                assert_eq!(index, 0);
                // The stepper stops on the function's new side: switch to it.
                sys.contact = s.events()[0] <= 0.0;
                s.refresh_events(&mut sys);
                events.push(t);
            }
        }
    }
    (events, s.t(), *s.y(), *s.stats())
}

fn fixed(locator: Locator, form: GillForm) -> StepperOptions<2> {
    StepperOptions {
        locator,
        form,
        ..StepperOptions::default()
    }
}

const T_END: f64 = 1.0; // ≈ 4.7 periods: 10 events

#[test]
fn contact_and_separation_times_are_located_within_1e_6_of_the_step() {
    let sys = Bounce::baseline();
    let exact = sys.event_times(T_END);
    assert_eq!(exact.len(), 10);
    for locator in [Locator::Bisection, Locator::Illinois] {
        for form in [GillForm::Butcher, GillForm::Register] {
            let h = 5e-5;
            let (events, ..) = run(fixed(locator, form), h, T_END);
            assert_eq!(events.len(), exact.len(), "{locator:?} {form:?}");
            for (k, (&t, &te)) in events.iter().zip(&exact).enumerate() {
                let d = t - te;
                println!("{locator:?} {form:?} event {k}: t - exact = {d:e}");
                // The stepper lands at most 1e-6·h past the numerical crossing;
                // the numerical crossing is off the exact one by the
                // integration error, ~ 1e-12 s here (phase error of Gill on
                // ωh = 0.016: (ωh)⁵/120 a step, over 5 contacts of 200 steps,
                // over ω), well inside the 1e-6 h = 5e-11 s asked.
                assert!(d.abs() <= 1e-6 * h, "{locator:?} {form:?} event {k}: {d:e}");
            }
            // The first contact follows a free fall, a quadratic that Gill's
            // method integrates exactly: the landing is past the exact contact,
            // by at most the bracket width (1e-15 s of slack for the round-off
            // of t).
            let d0 = events[0] - exact[0];
            assert!(d0 >= -1e-15 && d0 <= 1e-6 * h, "first contact {d0:e}");
        }
    }
}

#[test]
fn fourth_order_is_kept_across_many_events() {
    // The bilinear oscillator (ω₁ = 1, ω₂ = 3 rad/s) over 40 s: 19 events;
    // every half-arc is a sine, so the error is the accumulated phase error
    // of Gill's method, O(h⁴), as long as each event is located exactly.
    let mut sys = Bilinear {
        omega_up: 1.0,
        omega_down: 3.0,
        down: false,
    };
    let t_end = 40.0;
    for form in [GillForm::Butcher, GillForm::Register] {
        let errs: Vec<f64> = [0.02, 0.01, 0.005, 0.0025]
            .iter()
            .map(|&h| {
                sys.down = false;
                let y0 = sys.exact(0.0);
                let mut s =
                    Stepper::new(&mut sys, 0.0, y0, fixed(Locator::Illinois, form)).unwrap();
                let mut events = 0;
                while s.t() < t_end {
                    let hs = f64::min(h, t_end - s.t());
                    if let StepOutcome::Event { .. } = s.step(&mut sys, hs).unwrap() {
                        sys.down = s.events()[0] <= 0.0;
                        s.refresh_events(&mut sys);
                        events += 1;
                    }
                }
                assert_eq!(events, 19);
                (s.y() - sys.exact(s.t())).amax()
            })
            .collect();
        println!("{form:?}: {errs:?}");
        for pair in errs.windows(2) {
            let ratio = pair[0] / pair[1];
            // 16 = 2⁴ for a 4th-order method; ±1.5 as for the smooth oscillator
            assert!(
                (ratio - 16.0).abs() < 1.5,
                "{form:?}: ratio {ratio}, {errs:?}"
            );
        }
    }
}

#[test]
fn both_locators_find_the_same_times_and_illinois_does_it_in_fewer_steps() {
    let h = 1e-4;
    let (eb, _, _, sb) = run(fixed(Locator::Bisection, GillForm::Butcher), h, T_END);
    let (ei, _, _, si) = run(fixed(Locator::Illinois, GillForm::Butcher), h, T_END);
    assert_eq!(eb.len(), ei.len());
    for (a, b) in eb.iter().zip(&ei) {
        // both land inside a bracket of width 1e-6 h past the same crossing
        assert!((a - b).abs() <= 1e-6 * h, "{a} vs {b}");
    }
    println!("bisection {sb:?}\nillinois {si:?}");
    // Bisection halves a bracket of width h until it is ≤ 1e-6 h:
    // ⌈log₂ 1e6⌉ = 20 re-integrations an event, exactly.
    assert_eq!(sb.refinements, 20 * sb.events);
    // Illinois: measured 4–5 an event here; 6 a event bounds it.
    assert!(si.refinements <= 6 * si.events, "{si:?}");
    // Each refinement is one re-integration from the step start: 3 rhs calls
    // (f at the start is known), and one event call.
    let plain = |s: &Stats| s.rhs_calls - 3 * s.refinements;
    assert_eq!(plain(&sb), plain(&si));
    assert_eq!(sb.steps, si.steps);
}

#[test]
fn adaptive_control_locates_events_to_the_same_tolerance() {
    let sys = Bounce::baseline();
    let exact = sys.event_times(T_END);
    let a = AdaptiveOptions::new(1e-12, SVector::<f64, 2>::repeat(1e-14));
    let opts = StepperOptions {
        control: StepControl::Adaptive(a),
        ..StepperOptions::default()
    };
    let h = 1e-3;
    let (events, t, y, st) = run(opts, h, T_END);
    assert_eq!(events.len(), exact.len());
    for (k, (&t, &te)) in events.iter().zip(&exact).enumerate() {
        let d = t - te;
        println!("adaptive event {k}: t - exact = {d:e}");
        // ≤ 1e-6 of the step bound, plus the integration error of the
        // crossing, which the tolerances (1e-12 relative) keep far below it
        assert!(d.abs() <= 1e-6 * h, "event {k}: {d:e}");
    }
    println!("adaptive: {st:?}, error {:e}", (y - sys.exact(t)).amax());
}
