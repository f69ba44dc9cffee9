//! The bridge state machine over random gap paths: only legal regime sequences,
//! and hysteresis (model.md §5).

// t₀ is a copy of the event time and the dry rupture function a constant: compared with ==.
#![allow(clippy::float_cmp)]

mod common;

use hdi_forces::{PadLaw, PadState, Regime, Transition};
use proptest::prelude::*;

/// Regime pairs that a continuous gap path can produce between two events.
fn legal(a: Regime, b: Regime) -> bool {
    use Regime::*;
    a == b
        || matches!(
            (a, b),
            (Flying, Diving)
                | (Diving, Contacting)
                | (Contacting, Diving)
                | (Diving, Jumping)
                | (Jumping, Diving)
                | (Jumping, Flying)
        )
}

/// A gap path through random waypoints in \[−3h, h + 1.5 d_r\], walked in steps of
/// at most 0.9 h, so that no step jumps over the film (a continuous path sampled
/// finely enough).
fn path(law: &PadLaw, waypoints: &[f64]) -> Vec<f64> {
    let h = law.film_thickness();
    let top = h + 1.5 * law.rupture_distance();
    let mut out = Vec::new();
    let mut g = 2.0 * h; // start flying, just above the film
    for &w in waypoints {
        let target = -3.0 * h + w * (top + 3.0 * h);
        let n = ((target - g).abs() / (0.9 * h)).ceil().max(1.0) as usize;
        for i in 1..=n {
            out.push(g + (target - g) * i as f64 / n as f64);
        }
        g = target;
    }
    out
}

proptest! {
    #[test]
    fn regime_sequences_are_legal_and_hysteretic(
        law in common::pad(),
        waypoints in prop::collection::vec(0.0..1.0f64, 1..8),
    ) {
        let h = law.film_thickness();
        let dr = law.rupture_distance();
        let mut state = law.initial_state(2.0 * h);
        // Oracle of the hysteresis, kept independently: a bridge exists iff the path
        // has been at g ≤ h since it last was at g − h − d_r > 0.
        let mut wetted = false;
        for (i, &g) in path(&law, &waypoints).iter().enumerate() {
            let t = i as f64 * 1e-9;
            let before = state;
            let event = law.update(g, &mut state, t);
            if g <= h { wetted = true; }
            if g - h - dr > 0.0 { wetted = false; }
            prop_assert!(legal(before.regime, state.regime),
                "{:?} → {:?} at g = {}", before.regime, state.regime, g);
            prop_assert_eq!(event, Transition::path(before.regime, state.regime));
            prop_assert_eq!(state.bridge, state.regime.has_bridge());
            prop_assert_eq!(state.bridge, wetted, "at g = {}", g);
            // The regime that force() uses is the state's, after an update.
            prop_assert_eq!(law.regime(g, &state), state.regime);
            if g > h {
                let expected = if wetted { Regime::Jumping } else { Regime::Flying };
                prop_assert_eq!(state.regime, expected);
            }
            if state.regime == Regime::Jumping && before.regime != Regime::Jumping {
                prop_assert_eq!(state.left_film_at, t);
            }
            if state.regime == Regime::Jumping && before.regime == Regime::Jumping {
                prop_assert_eq!(state.left_film_at, before.left_film_at);
            }
            // Updating again at the same point changes nothing.
            let again = state;
            prop_assert!(law.update(g, &mut state, t + 1.0).is_empty());
            prop_assert_eq!(state, again);
        }
    }

    /// The switching functions change sign exactly at the regime boundaries.
    #[test]
    fn switching_functions_mark_the_boundaries(law in common::pad(), u in -2.0..2.0f64) {
        let h = law.film_thickness();
        let dr = law.rupture_distance();
        let g = u * (h + dr);
        let bridged = law.initial_state(0.0);
        let dry = PadState::default();
        let [film, disk, rupture] = law.switching(g, &bridged);
        prop_assert_eq!(film <= 0.0, g <= h);
        prop_assert_eq!(disk <= 0.0, law.regime(g, &bridged) == Regime::Contacting);
        prop_assert_eq!(rupture > 0.0, g - h - dr > 0.0);
        // Without a bridge the rupture function is a positive constant.
        let [_, _, r1] = law.switching(g, &dry);
        let [_, _, r2] = law.switching(-g, &dry);
        prop_assert!(r1 > 0.0 && r1 == r2);
    }
}

#[test]
fn same_gap_is_flying_down_and_jumping_up() {
    let law = PadLaw::new(
        hdi_forces::Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap(),
        hdi_forces::ContactLaw::Linear {
            stiffness: 4.168e5,
            damping: 0.0943,
        },
        0.3,
        [10.0, 0.0],
        hdi_forces::Tilt::Vertical,
        hdi_forces::RuptureCriterion::Neck,
    )
    .unwrap();
    let g = 10e-9; // 8 nm above the 2 nm film
    let mut state = law.initial_state(20e-9);
    assert_eq!(state.regime, Regime::Flying);
    assert!(law.update(g, &mut state, 0.0).is_empty());
    assert_eq!(state.regime, Regime::Flying); // on the way down
    assert_eq!(
        law.update(2e-9, &mut state, 1e-9),
        [Transition::BridgeFormed]
    );
    assert_eq!(
        law.update(-1e-9, &mut state, 2e-9),
        [Transition::TouchedDisk]
    );
    assert_eq!(law.update(1e-9, &mut state, 3e-9), [Transition::LeftDisk]);
    assert_eq!(law.update(g, &mut state, 4e-9), [Transition::LeftFilm]);
    assert_eq!(state.regime, Regime::Jumping); // on the way up
    assert_eq!(state.left_film_at, 4e-9);
    let f = law.force(g, 0.0, &state, 5e-9);
    assert!(f.z < 0.0 && f.z > -law.full_force());
    assert_eq!(
        law.update(440e-9, &mut state, 6e-9),
        [Transition::BridgeRuptured]
    );
    assert!(law.update(g, &mut state, 7e-9).is_empty());
    assert_eq!(state.regime, Regime::Flying); // down again: flying
}
