//! The continuity table of model.md §6, one property test per boundary, over
//! random valid pads. Each test's name says the boundary it crosses.

// Some boundaries are exact (a zero force, a snap-in of exactly −F_m): compared with ==.
#![allow(clippy::float_cmp)]

mod common;

use common::close;
use hdi_forces::{ContactLaw, PadForce, PadLaw, Regime, Transition};
use proptest::prelude::*;

/// Largest component difference, |F_a − F_b|_∞ \[N\].
fn diff(a: PadForce, b: PadForce) -> f64 {
    (a.x - b.x)
        .abs()
        .max((a.y - b.y).abs())
        .max((a.z - b.z).abs())
}

/// A pad state with its bridge, having left the film at time `t0`.
fn bridged(law: &PadLaw, t0: f64) -> hdi_forces::PadState {
    let mut s = law.initial_state(0.0);
    s.left_film_at = t0;
    s
}

proptest! {
    /// diving ↔ jumping at g = h, bridge intact, either way: continuous in all three
    /// components (G(0) = 1, ξ(0) = 0).
    #[test]
    fn diving_jumping_at_g_eq_h_is_continuous(
        law in common::pad(), rate in -1.0..1.0f64, t0 in 0.0..1e-3f64,
    ) {
        let h = law.film_thickness();
        let f_m = law.full_force();
        // Leaving the film (t = t₀): the jumping law at d = 0 is the diving law.
        let state = bridged(&law, t0);
        let diving = law.force(h, rate, &state, t0);
        prop_assert_eq!(law.regime(h, &state), Regime::Diving);
        let jumping = law.force_in(Regime::Jumping, h, rate, &state, t0);
        // G(0) = 1 to two roundings; F_m G then to a few ulps of F_m.
        prop_assert!(diff(diving, jumping) <= 4.0 * f64::EPSILON * f_m);
        // Just above the film: |dG/dd| ≤ 1/s, so a step ε moves F by at most
        // F_m ε/s (plus rounding); the vertical tilt gives no tangential part.
        let eps = 1e-9 * h;
        let above = law.force(h + eps, rate, &state, t0);
        prop_assert_eq!(law.regime(h + eps, &state), Regime::Jumping);
        let s = law.meniscus().decay_length();
        prop_assert!(diff(diving, above) <= f_m * (eps / s) * (1.0 + 1e-6) + 4.0 * f64::EPSILON * f_m);
        // Coming back: the same g = h from above in the vertical default, any time.
        if law.tilt() == hdi_forces::Tilt::Vertical {
            let later = law.force_in(Regime::Jumping, h, rate, &state, t0 + 1e-6);
            prop_assert!(diff(diving, later) <= 4.0 * f64::EPSILON * f_m);
        }
    }

    /// diving ↔ contacting at g = 0, either way, linear law: the spring part is
    /// continuous; the damper term jumps by exactly c_d δ̇ in F_z (μ c_d δ̇ along
    /// −(cos κ, sin κ)) when δ̇ > 0, and not at all when δ̇ ≤ 0 (clamped).
    #[test]
    fn diving_contacting_at_g_eq_0_jumps_by_the_damper(law in common::pad(), rate in -1.0..1.0f64) {
        let state = bridged(&law, 0.0);
        let f_m = law.full_force();
        let ContactLaw::Linear { damping: c, .. } = *law.contact_law() else { unreachable!() };
        prop_assert_eq!(law.regime(0.0, &state), Regime::Contacting);
        prop_assert_eq!(law.regime(f64::MIN_POSITIVE, &state), Regime::Diving);
        let diving = law.force_in(Regime::Diving, 0.0, rate, &state, 0.0);
        let contacting = law.force(0.0, rate, &state, 0.0);
        let jump = (c * -rate).max(0.0); // c_d δ̇ with δ̇ = −ġ, clamped at 0
        let (mu, k) = (law.friction(), law.kappa());
        // Each difference is one product and a subtraction from −F_m: a few ulps of
        // the larger of F_m and the jump.
        let tol = 4.0 * f64::EPSILON * (f_m + jump);
        prop_assert!(close(contacting.z - diving.z, jump, 1.0, tol));
        prop_assert!(close(contacting.x - diving.x, -mu * jump * k.cos(), 1.0, tol));
        prop_assert!(close(contacting.y - diving.y, -mu * jump * k.sin(), 1.0, tol));
        prop_assert!(close(contacting.contact, jump, 1.0, tol));
        // Spring part alone (ġ = 0): continuous to rounding.
        let spring = law.force(0.0, 0.0, &state, 0.0);
        prop_assert!(diff(spring, diving) <= 4.0 * f64::EPSILON * f_m);
        // δ̇ ≤ 0 (rising pad): continuous.
        let rising = law.force(0.0, rate.abs(), &state, 0.0);
        prop_assert!(diff(rising, diving) <= 4.0 * f64::EPSILON * f_m);
    }

    /// diving ↔ contacting at g = 0 with Hunt–Crossley (damping vanishes with δ):
    /// exactly continuous at any rate.
    #[test]
    fn diving_contacting_at_g_eq_0_is_continuous_with_hunt_crossley(
        law in common::pad_with((common::log_uniform(4.0, 7.0), 0.0..1e4f64)
            .prop_map(|(k, a)| ContactLaw::HuntCrossley { stiffness: k, damping: a })),
        rate in -1.0..1.0f64,
    ) {
        let state = bridged(&law, 0.0);
        let diving = law.force_in(Regime::Diving, 0.0, rate, &state, 0.0);
        let contacting = law.force(0.0, rate, &state, 0.0);
        prop_assert_eq!(diff(diving, contacting), 0.0);
        prop_assert_eq!(contacting.contact, 0.0);
    }

    /// flying → diving at g = h, downward, the bridge forms: a snap-in of exactly
    /// −F_m in F_z, nothing in F_x, F_y.
    #[test]
    fn flying_diving_at_g_eq_h_snaps_in_by_minus_f_m(law in common::pad(), rate in -1.0..0.0f64) {
        let h = law.film_thickness();
        let mut state = law.initial_state(2.0 * h);
        prop_assert_eq!(state.regime, Regime::Flying);
        let before = law.force(h.next_up(), rate, &state, 0.0);
        prop_assert_eq!(before, PadForce::default());
        prop_assert_eq!(law.update(h, &mut state, 1e-6), [Transition::BridgeFormed]);
        let after = law.force(h, rate, &state, 1e-6);
        prop_assert_eq!(after.z - before.z, -law.full_force());
        prop_assert_eq!((after.x, after.y), (0.0, 0.0));
    }

    /// jumping → flying at d = d_r, upward, the bridge ruptures: F jumps by exactly
    /// F_m G(d_r) (times cos ξ, sin ξ in the components).
    #[test]
    fn jumping_flying_at_d_eq_d_r_jumps_by_f_m_g(law in common::pad(), t in 0.0..1e-4f64) {
        let h = law.film_thickness();
        let dr = law.rupture_distance();
        let g = h + dr;
        let mut state = law.initial_state(0.0);
        // From the disk straight out of the film: both boundaries crossed, both counted.
        prop_assert_eq!(
            law.update(h + 1e-3 * dr, &mut state, 0.0),
            [Transition::LeftDisk, Transition::LeftFilm]
        );
        prop_assert_eq!(law.regime(g, &state), Regime::Jumping); // d = d_r is still jumping
        let before = law.force(g, 0.1, &state, t);
        let g_dr = law.meniscus().decay(g - h); // G at d = g − h, which rounds d_r
        let f = law.full_force() * g_dr;
        let mag = (before.x.powi(2) + before.y.powi(2) + before.z.powi(2)).sqrt();
        // |F| = F_m G for any tilt and κ: a few roundings of f.
        prop_assert!(close(mag, f, 8.0 * f64::EPSILON, f));
        let beyond = g.next_up().max(g * (1.0 + 1e-15));
        prop_assert_eq!(law.update(beyond, &mut state, t), [Transition::BridgeRuptured]);
        let after = law.force(beyond, 0.1, &state, t);
        prop_assert_eq!(after, PadForce::default());
    }
}

#[test]
fn baseline_rupture_jump_is_about_1e_5_f_m() {
    // model.md §6: the rupture jump is F_m G(d_r), about 1e-5 F_m at baseline.
    let law = PadLaw::new(
        hdi_forces::Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap(),
        ContactLaw::Linear {
            stiffness: 4.168e5,
            damping: 0.0943,
        },
        0.3,
        [10.0, 0.0],
        hdi_forces::Tilt::Vertical,
        hdi_forces::RuptureCriterion::Neck,
    )
    .unwrap();
    let state = law.initial_state(0.0);
    let g = law.film_thickness() + law.rupture_distance();
    let jump = -law.force(g, 0.0, &state, 0.0).z / law.full_force();
    // issue 5 quotes G(d_r) ≈ 1.08e-5: half a unit of the last digit.
    assert!((jump - 1.08e-5).abs() < 0.005e-5, "jump/F_m = {jump}");
}
