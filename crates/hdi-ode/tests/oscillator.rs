//! Convergence order and round-off of both Gill forms on a harmonic oscillator.

mod common;

use common::Oscillator;
use hdi_ode::{GillForm, Stepper, StepperOptions, gill_step, gill_step_register};
use nalgebra::SVector;

/// Max-norm error at T = 10 s of a fixed-step run with n steps.
fn error_at_10(form: GillForm, n: usize) -> f64 {
    let mut sys = Oscillator { omega: 1.0 };
    let opts = StepperOptions {
        form,
        ..StepperOptions::default()
    };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
    let h = 10.0 / n as f64;
    for _ in 0..n {
        s.step(&mut sys, h).unwrap();
    }
    (s.y() - sys.exact(s.t())).amax()
}

#[test]
fn error_falls_by_16_per_halving_in_both_forms() {
    for form in [GillForm::Butcher, GillForm::Register] {
        // h = 0.1 … 0.0125: errors from ~1e-6 down to ~1e-10, far above the
        // round-off (~1e-15), so the ratio is the truncation error's alone.
        let errs: Vec<f64> = [100, 200, 400, 800]
            .iter()
            .map(|&n| error_at_10(form, n))
            .collect();
        for w in errs.windows(2) {
            let ratio = w[0] / w[1];
            // 2⁴ = 16 for a 4th-order method; ±1.5 covers the O(h⁵) term at h = 0.1.
            assert!(
                (ratio - 16.0).abs() < 1.5,
                "{form:?}: ratio {ratio}, errors {errs:?}"
            );
        }
    }
}

#[test]
fn stepper_counts_exactly_four_rhs_calls_per_step() {
    let mut sys = Oscillator { omega: 1.0 };
    let y0 = sys.exact(0.0);
    let mut s = Stepper::new(&mut sys, 0.0, y0, StepperOptions::default()).unwrap();
    for _ in 0..1000 {
        s.step(&mut sys, 0.01).unwrap();
    }
    let st = s.stats();
    assert_eq!((st.steps, st.rhs_calls, st.event_calls), (1000, 4000, 0));
    assert_eq!((st.rejected, st.events, st.refinements), (0, 0, 0));
}

#[test]
fn both_forms_agree_to_round_off() {
    let mut sys = Oscillator { omega: 1.0 };
    let h = 0.01;
    let mut yb = sys.exact(0.0);
    let (mut yr, mut q) = (yb, SVector::<f64, 2>::zeros());
    let n = 1000;
    for i in 0..n {
        let t = i as f64 * h;
        yb = gill_step(&mut sys, t, &yb, h);
        gill_step_register(&mut sys, t, &mut yr, &mut q, h);
    }
    // Each step rounds a few times at |y| ≤ 1, so the forms can drift apart by
    // at most ~10 ε a step: n · 10 ε = 2.2e-12 bounds the difference.
    let bound = n as f64 * 10.0 * f64::EPSILON;
    let d = (yb - yr).amax();
    assert!(d < bound, "difference {d:e} above {bound:e}");
    // … and they do differ: the register form is not the Butcher form.
    assert!(d > 0.0);
}

/// Round-off growth over 1e7 steps, in each form: the figure for the note.
/// h = 2⁻¹⁷ s (exact in binary, so t = n h is exact) and ω = 1: the truncation
/// error, ~ T h⁴/120 ≈ 2e-22, is far below the round-off.
/// Run: `cargo test -p hdi-ode --release --test oscillator -- --ignored --nocapture`
#[test]
#[ignore = "1e7 steps of each form: a measurement, run by hand"]
fn round_off_growth_over_1e7_steps() {
    let mut sys = Oscillator { omega: 1.0 };
    let h = (2.0f64).powi(-17);
    let mut yb = sys.exact(0.0);
    let (mut yr, mut q) = (yb, SVector::<f64, 2>::zeros());
    let n: u64 = 10_000_000;
    let mut i: u64 = 0;
    for decade in [100_000u64, 1_000_000, 10_000_000] {
        while i < decade {
            let t = i as f64 * h;
            yb = gill_step(&mut sys, t, &yb, h);
            gill_step_register(&mut sys, t, &mut yr, &mut q, h);
            i += 1;
        }
        let ex = sys.exact(i as f64 * h);
        let (eb, er) = ((yb - ex).amax(), (yr - ex).amax());
        println!(
            "steps {i:>9}: butcher {eb:.3e}  register {er:.3e}  ratio {:.3}",
            eb / er
        );
    }
    let ex = sys.exact(n as f64 * h);
    let (eb, er) = ((yb - ex).amax(), (yr - ex).amax());
    // Measured (x86-64): butcher 4.0e-13, register 2.2e-15. The Butcher form
    // grows about linearly in n (4.6e-14 at 1e6 steps), the register form's
    // compensation keeps it at a few ulp; a tenfold margin on that ratio is a
    // claim that survives a different compiler's rounding order.
    assert!(eb < 2e-12, "butcher {eb:e}");
    assert!(er < eb / 10.0, "butcher {eb:e}, register {er:e}");
}
