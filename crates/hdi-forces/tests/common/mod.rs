//! Strategies shared by the property tests: random valid pads.

#![allow(dead_code)]

use std::f64::consts::PI;

use hdi_forces::{ContactLaw, Meniscus, PadLaw, RuptureCriterion, Tilt, contact_damping};
use proptest::prelude::*;

/// `10^u`, u uniform in `[lo, hi)`: log-uniform over decades.
pub fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(|u| 10f64.powf(u))
}

/// A random valid bridge: R 0.1–10 mm, γ 1–100 mJ/m², θ_c 0–1.2 rad, h 0.3–10 nm.
pub fn meniscus() -> impl Strategy<Value = Meniscus> {
    (
        log_uniform(-4.0, -2.0),
        log_uniform(-3.0, -1.0),
        0.0..1.2f64,
        log_uniform(-9.5, -8.0),
    )
        .prop_map(|(r, g, t, h)| Meniscus::new(r, g, t, h).unwrap())
}

/// A random linear contact law: k 1e4–1e7 N/m, ζ 0.01–0.5, m 0.5–3 mg.
pub fn linear_law() -> impl Strategy<Value = ContactLaw> {
    (log_uniform(4.0, 7.0), 0.01..0.5f64, 0.5e-6..3e-6f64).prop_map(|(k, z, m)| {
        ContactLaw::Linear {
            stiffness: k,
            damping: contact_damping(z, k, m),
        }
    })
}

/// A random valid pad with the given contact law strategy: μ 0–1, the disk moving at
/// 0–40 m/s in a direction κ in \[−π, π\].
pub fn pad_with(law: impl Strategy<Value = ContactLaw>) -> impl Strategy<Value = PadLaw> {
    (
        meniscus(),
        law,
        0.0..1.0f64,
        -PI..PI,
        0.0..40.0f64,
        prop_oneof![Just(Tilt::Vertical), Just(Tilt::ConvectedFoot)],
        prop_oneof![Just(RuptureCriterion::Neck), Just(RuptureCriterion::Lian)],
    )
        .prop_map(|(m, c, mu, kappa, speed, tilt, rc)| {
            let velocity = [speed * kappa.cos(), speed * kappa.sin()];
            PadLaw::new(m, c, mu, velocity, tilt, rc).unwrap()
        })
}

/// A random valid pad with the paper's linear contact law.
pub fn pad() -> impl Strategy<Value = PadLaw> {
    pad_with(linear_law())
}

/// |x − y| ≤ tol · scale.
pub fn close(x: f64, y: f64, tol: f64, scale: f64) -> bool {
    (x - y).abs() <= tol * scale
}
