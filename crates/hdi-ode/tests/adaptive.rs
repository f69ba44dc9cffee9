//! Step-doubling error control: error against tolerance, and work against fixed steps.

mod common;

use common::{Bounce, Oscillator};
use hdi_ode::{AdaptiveOptions, StepControl, StepOutcome, Stepper, StepperOptions, System};
use nalgebra::SVector;

fn adaptive(tol: f64) -> StepperOptions<2> {
    StepperOptions {
        control: StepControl::Adaptive(AdaptiveOptions::new(tol, SVector::repeat(tol))),
        ..StepperOptions::default()
    }
}

/// Runs `sys` to `t_end` with the step bound `h`, switching `on_event` at events.
fn run<S: System<2>>(
    sys: &mut S,
    y0: SVector<f64, 2>,
    opts: StepperOptions<2>,
    h: f64,
    t_end: f64,
    on_event: impl Fn(&mut S, &Stepper<2>),
) -> Stepper<2> {
    let mut s = Stepper::new(sys, 0.0, y0, opts).unwrap();
    while s.t() < t_end {
        if let StepOutcome::Event { .. } = s.step(sys, h.min(t_end - s.t())).unwrap() {
            on_event(sys, &s);
            s.refresh_events(sys);
        }
    }
    s
}

#[test]
fn global_error_follows_the_tolerance_on_the_oscillator() {
    let mut sys = Oscillator { omega: 1.0 };
    let t_end = 20.0;
    let mut last: Option<(f64, f64)> = None;
    for (i, tol) in [1e-5, 1e-7, 1e-9, 1e-11].into_iter().enumerate() {
        let y0 = sys.exact(0.0);
        let s = run(&mut sys, y0, adaptive(tol), 1.0, t_end, |_, _| {});
        let err = (s.y() - sys.exact(s.t())).amax();
        let st = s.stats();
        println!(
            "tol {tol:e}: error {err:e}, steps {}, rejected {}, rhs {}",
            st.steps, st.rejected, st.rhs_calls
        );
        // Each accepted step's local error is ≲ sc = atol + rtol·|y| ≤ 2 tol
        // (|y| ≤ 1), and the oscillator's flow neither grows nor shrinks
        // errors, so they add at most linearly: err ≤ 2 N tol. Not far below
        // either: the estimate drives the steps to the tolerance.
        let n = st.steps as f64;
        assert!(
            err <= 2.0 * n * tol && err > 1e-2 * tol,
            "tol {tol:e}: error {err:e}"
        );
        if i == 2 {
            // The figure for the note: fixed steps at equal error. On this
            // uniform problem step doubling cannot win (11 rhs calls a step).
            let mut n_fixed = 64;
            let work_f = loop {
                let y0 = sys.exact(0.0);
                let mut f = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
                for _ in 0..n_fixed {
                    f.step(&mut sys, t_end / n_fixed as f64).unwrap();
                }
                if (f.y() - sys.exact(f.t())).amax() <= err {
                    break f.stats().rhs_calls;
                }
                n_fixed = n_fixed * 5 / 4;
            };
            println!(
                "oscillator at tol 1e-9: fixed/adaptive work = {:.2}",
                work_f as f64 / st.rhs_calls as f64
            );
        }
        if let Some((t0, e0)) = last {
            // Error-per-step control of a 4th-order method: global error ∝ tol^(4/5)
            // (steps ∝ tol^(−1/5)); the measured slope must be near 0.8.
            let slope = (e0 / err).log10() / (t0 / tol).log10();
            assert!((0.65..=0.95).contains(&slope), "slope {slope}");
        }
        last = Some((tol, err));
    }
}

/// The stepper lands on the spring's new side: switch the contact state to it.
fn flip(sys: &mut Bounce, s: &Stepper<2>) {
    sys.contact = s.events()[0] <= 0.0;
}

#[test]
fn adaptive_work_is_far_below_fixed_steps_at_equal_error_on_the_bounce() {
    // The bounce is the paper's situation: long smooth flights (which any step
    // integrates exactly) and short stiff contacts that set a fixed step.
    let t_end = 1.0;
    let mut sys = Bounce::baseline();
    let y0 = sys.y0();
    let a = run(&mut sys, y0, adaptive(1e-10), 1e-2, t_end, flip);
    let err_a = (a.y() - sys.exact(a.t())).amax();
    let work_a = a.stats().rhs_calls;
    let mut h = 1e-4;
    let (err_f, work_f) = loop {
        let mut sys = Bounce::baseline();
        let y0 = sys.y0();
        let f = run(&mut sys, y0, StepperOptions::default(), h, t_end, flip);
        let err = (f.y() - sys.exact(f.t())).amax();
        if err <= err_a {
            break (err, f.stats().rhs_calls);
        }
        h *= 0.5;
    };
    println!(
        "adaptive: error {err_a:e}, rhs {work_a}; fixed h = {h:e}: error {err_f:e}, rhs {work_f}; ratio {:.1}",
        work_f as f64 / work_a as f64
    );
    // Measured ≈ 9×; asked "far lower": at least 5×.
    assert!(work_f >= 5 * work_a, "fixed {work_f} vs adaptive {work_a}");
}

#[test]
fn step_bound_is_respected_and_rejections_are_counted() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, adaptive(1e-8)).unwrap();
    let mut t_prev = 0.0;
    for _ in 0..200 {
        s.step(&mut sys, 0.05).unwrap();
        // an upper bound: never longer than asked (1 ulp of t for the sum)
        assert!(s.t() - t_prev <= 0.05 * (1.0 + 1e-12));
        t_prev = s.t();
    }
    let st = s.stats();
    // 1 rhs at each new point, 10 for each trial (3 + 3 + 4: f at the start is shared)
    assert_eq!(st.rhs_calls, st.steps + 10 * (st.steps + st.rejected));
}

#[test]
fn tight_tolerance_first_step_is_cut_until_accepted() {
    let mut sys = Oscillator { omega: 1.0 };
    // h_init = ∞: the first trial is the caller's bound, 1 s, far too long at 1e-10
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, adaptive(1e-10)).unwrap();
    s.step(&mut sys, 1.0).unwrap();
    assert!(s.stats().rejected >= 1);
    assert!(s.t() < 1.0);
    let next = s.h_next().unwrap();
    assert!(next.is_finite() && next > 0.0);
}
