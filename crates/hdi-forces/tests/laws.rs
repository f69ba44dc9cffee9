//! The force laws of model.md §6 in each regime: components, directions, clamping.

// Some boundaries are exact (a zero force, a snap-in of exactly −F_m): compared with ==.
#![allow(clippy::float_cmp)]

mod common;

use common::close;
use hdi_forces::{ContactLaw, Meniscus, PadLaw, Regime, RuptureCriterion, Tilt, contact_damping};
use proptest::prelude::*;

proptest! {
    /// Jumping: F = −F_m G (sin ξ cos κ, sin ξ sin κ, cos ξ) — cos ξ in F_z, not the
    /// paper's cos κ.
    #[test]
    fn jumping_uses_cos_xi(
        law in common::pad(), u in 0.0..1.0f64, elapsed in 0.0..1e-6f64,
    ) {
        let h = law.film_thickness();
        let d = u * law.rupture_distance();
        let mut state = law.initial_state(0.0);
        law.update(h + d.max(1e-3 * h), &mut state, 0.0);
        let f = law.force(h + d, 0.0, &state, elapsed);
        let g = law.full_force() * law.meniscus().decay(d);
        let (sx, cx) = law.tilt().sin_cos(d, law.disk_speed() * elapsed);
        let k = law.kappa();
        // One or two products per component: 4 ulps of F_m G.
        let tol = 4.0 * f64::EPSILON * g;
        prop_assert!(close(f.z, -g * cx, 1.0, tol));
        prop_assert!(close(f.x, -g * sx * k.cos(), 1.0, tol));
        prop_assert!(close(f.y, -g * sx * k.sin(), 1.0, tol));
        prop_assert_eq!(f.contact, 0.0);
    }

    /// Contacting: F_c = max(0, k δ + c δ̇), friction −μ F_c (cos κ, sin κ), and no
    /// friction when the contact force is clamped to zero.
    #[test]
    fn contacting_law_and_friction(
        law in common::pad(), delta in 0.0..1e-8f64, rate in -1.0..1.0f64,
    ) {
        let state = law.initial_state(0.0);
        let ContactLaw::Linear { stiffness: k, damping: c } = *law.contact_law() else {
            unreachable!()
        };
        let f = law.force(-delta, rate, &state, 0.0);
        let fc = (k * delta - c * rate).max(0.0);
        let (mu, kappa, f_m) = (law.friction(), law.kappa(), law.full_force());
        let tol = 4.0 * f64::EPSILON * (fc + f_m);
        prop_assert!(close(f.contact, fc, 1.0, tol));
        prop_assert!(close(f.z, fc - f_m, 1.0, tol));
        prop_assert!(close(f.x, -mu * fc * kappa.cos(), 1.0, tol));
        prop_assert!(close(f.y, -mu * fc * kappa.sin(), 1.0, tol));
        if fc == 0.0 {
            prop_assert_eq!((f.x, f.y, f.contact), (0.0, 0.0, 0.0));
        }
    }

    /// Flying and diving are constant; every law is finite for finite arguments.
    #[test]
    fn flying_diving_and_finiteness(law in common::pad(), g in -1e-6..1e-6f64, rate in -10.0..10.0f64, t in 0.0..1e-3f64) {
        let dry = law.initial_state(1.0);
        let wet = law.initial_state(0.0);
        let h = law.film_thickness();
        for state in [dry, wet] {
            for r in [Regime::Flying, Regime::Diving, Regime::Contacting, Regime::Jumping] {
                let f = law.force_in(r, g, rate, &state, t);
                prop_assert!(f.x.is_finite() && f.y.is_finite() && f.z.is_finite() && f.contact >= 0.0);
            }
            let f = law.force(g, rate, &state, t);
            prop_assert!(f.x.is_finite() && f.y.is_finite() && f.z.is_finite());
        }
        let flying = law.force(h + g.abs() + 1e-12, rate, &dry, t);
        prop_assert_eq!(flying, hdi_forces::PadForce::default());
        let diving = law.force_in(Regime::Diving, g, rate, &wet, t);
        prop_assert_eq!((diving.x, diving.y, diving.z), (0.0, 0.0, -law.full_force()));
    }
}

#[test]
fn nan_gap_is_harmless() {
    let law = PadLaw::new(
        Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap(),
        ContactLaw::Linear {
            stiffness: 4.168e5,
            damping: contact_damping(0.1, 4.168e5, 1.6e-6),
        },
        0.3,
        [10.0, 0.0],
        Tilt::ConvectedFoot,
        RuptureCriterion::Neck,
    )
    .unwrap();
    let state = law.initial_state(0.0);
    for r in [
        Regime::Flying,
        Regime::Diving,
        Regime::Contacting,
        Regime::Jumping,
    ] {
        let f = law.force_in(r, f64::NAN, f64::NAN, &state, f64::NAN);
        assert!(
            !f.x.is_nan() && !f.y.is_nan() && !f.z.is_nan() && !f.contact.is_nan(),
            "{r:?}: {f:?}"
        );
    }
}
