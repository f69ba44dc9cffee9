//! Invariants over random systems: no accepted step jumps a sign change of
//! its switching function, and no non-finite state is returned without an error.

use hdi_ode::{
    AdaptiveOptions, GillForm, Locator, StepControl, StepOutcome, Stepper, StepperOptions, System,
    gill_step,
};
use nalgebra::{SMatrix, SVector};
use proptest::prelude::*;

/// y' = A y + b + c y₀² (c may blow it up), with g = w·y + d.
#[derive(Debug, Clone)]
struct Random {
    a: SMatrix<f64, 2, 2>,
    b: SVector<f64, 2>,
    c: f64,
    w: SVector<f64, 2>,
    d: f64,
}

impl System<2> for Random {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        self.a * y + self.b + SVector::<f64, 2>::new(self.c * y[0] * y[0], 0.0)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[0] = self.w.dot(y) + self.d;
    }
}

impl Random {
    fn g(&self, y: &SVector<f64, 2>) -> f64 {
        self.w.dot(y) + self.d
    }
}

fn coef() -> impl Strategy<Value = f64> {
    -2.0f64..2.0
}

fn system(blow_up: bool) -> impl Strategy<Value = Random> {
    let c = if blow_up { 0.5f64..5.0 } else { 0.0f64..1e-300 };
    (
        [coef(), coef(), coef(), coef()],
        [coef(), coef()],
        c,
        [coef(), coef()],
        coef(),
    )
        .prop_map(|(a, b, c, w, d)| Random {
            a: SMatrix::<f64, 2, 2>::new(a[0], a[1], a[2], a[3]),
            b: SVector::<f64, 2>::new(b[0], b[1]),
            c,
            w: SVector::<f64, 2>::new(w[0], w[1]),
            d,
        })
}

fn options(locator: bool, adaptive: bool, scan: usize) -> StepperOptions<2> {
    StepperOptions {
        locator: if locator {
            Locator::Illinois
        } else {
            Locator::Bisection
        },
        scan_substeps: scan,
        control: if adaptive {
            StepControl::Adaptive(AdaptiveOptions::new(1e-6, SVector::repeat(1e-6)))
        } else {
            StepControl::Fixed
        },
        form: GillForm::Butcher,
        ..StepperOptions::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn no_step_jumps_a_sign_change(
        mut sys in system(false),
        y0 in [coef(), coef()],
        h in 1e-3f64..0.3,
        illinois in any::<bool>(),
        adaptive in any::<bool>(),
        scan in 0usize..4,
    ) {
        let y0 = SVector::<f64, 2>::new(y0[0], y0[1]);
        let mut s = Stepper::new(&mut sys, 0.0, y0, options(illinois, adaptive, scan)).unwrap();
        for _ in 0..60 {
            let (t0, ya) = (s.t(), *s.y());
            let side0 = sys.g(&ya) > 0.0;
            match s.step(&mut sys, h) {
                Ok(StepOutcome::Advanced { t }) => {
                    // The end's side, recomputed here, is the start's.
                    prop_assert_eq!(sys.g(s.y()) > 0.0, side0);
                    if !adaptive {
                        // Fixed: exactly the step asked, and exactly Gill's step.
                        prop_assert_eq!(s.y(), &gill_step(&mut sys, t0, &ya, h));
                        prop_assert!((t - t0 - h).abs() <= 4.0 * f64::EPSILON * t.abs().max(h));
                    }
                }
                Ok(StepOutcome::Event { index, t }) => {
                    // An event changes the side, inside the step asked.
                    prop_assert_eq!(index, 0);
                    prop_assert_ne!(sys.g(s.y()) > 0.0, side0);
                    prop_assert!(t > t0 && t - t0 <= h * (1.0 + 1e-12));
                }
                Ok(StepOutcome::StopReached { .. }) => prop_assert!(false, "no stop time was set"),
                // Linear systems with |A| ≤ 2 over ≤ 18 s stay far from overflow;
                // only the chatter guard could end the run (a start on g = 0).
                Err(e) => prop_assert!(false, "{e:?}"),
            }
            prop_assert!(s.y().iter().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn never_a_non_finite_state_without_an_error(
        mut sys in system(true),
        y0 in [coef(), coef()],
        h in 1e-2f64..1.0,
        adaptive in any::<bool>(),
    ) {
        let y0 = SVector::<f64, 2>::new(y0[0], y0[1]);
        let mut s = Stepper::new(&mut sys, 0.0, y0, options(true, adaptive, 0)).unwrap();
        for _ in 0..300 {
            match s.step(&mut sys, h) {
                Ok(_) => {
                    prop_assert!(s.t().is_finite());
                    prop_assert!(s.y().iter().all(|v| v.is_finite()));
                    prop_assert!(s.events().iter().all(|v| v.is_finite()));
                }
                Err(_) => break,
            }
        }
    }
}
