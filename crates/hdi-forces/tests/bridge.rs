//! The bridge of model.md §6: the baseline numbers, G(d) against the
//! volume-conserving Laplace-pressure force, and the rupture distance.

mod common;

use std::f64::consts::PI;

use hdi_forces::{Meniscus, RuptureCriterion};
use proptest::prelude::*;

fn baseline() -> Meniscus {
    Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap()
}

/// Laplace-pressure force \[N\] of a bridge of volume V_b at separation d, derived
/// from scratch: the liquid between the paraboloid pad `z = d + r²/(2R)` and the
/// film fills a disc of radius x with `V(x) = π x² d + π x⁴/(4R)`; solve V(x) = V_b
/// by bisection, then `F = π x² γ(1 + cos θ_c)/H` with `H = d + x²/(2R)`.
fn laplace_force(m: &Meniscus, d: f64) -> f64 {
    let r = m.radius;
    let vb = m.volume();
    let volume = |x: f64| PI * x * x * d + PI * x.powi(4) / (4.0 * r);
    let (mut lo, mut hi) = (0.0, (4.0 * r * vb / PI).powf(0.25));
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if volume(mid) < vb { lo = mid } else { hi = mid }
    }
    let x = 0.5 * (lo + hi);
    let h = d + x * x / (2.0 * r);
    PI * x * x * m.surface_energy * (1.0 + m.contact_angle.cos()) / h
}

#[test]
fn baseline_bridge_numbers() {
    let m = baseline();
    // Each figure as quoted by issue 5, to half a unit of its last digit.
    assert!(
        (m.full_force() - 1.5708e-3).abs() < 0.00005e-3,
        "F_m = {}",
        m.full_force()
    );
    assert!(
        (m.filling_angle - 8.944e-4).abs() < 0.0005e-4,
        "φ₀ = {}",
        m.filling_angle
    );
    let neck = m.rupture_distance(RuptureCriterion::Neck);
    let lian = m.rupture_distance(RuptureCriterion::Lian);
    assert!((neck - 431e-9).abs() < 0.5e-9, "d_r (neck) = {neck}");
    assert!((lian - 398e-9).abs() < 0.5e-9, "d_r (Lian) = {lian}");
    let g = m.decay(neck);
    assert!((g - 1.08e-5).abs() < 0.005e-5, "G(d_r) = {g}");
    // The neck root lies just below the asymptote (4h²R)^{1/3} = 430.887 nm
    // (model.md §6): within 1e-4 relative here, since h/d_r ≈ 5e-3.
    let asymptote = (4.0 * 4e-18 * 5e-3_f64).cbrt();
    assert!(neck < asymptote && (asymptote - neck) < 1e-4 * asymptote);
}

#[test]
fn decay_is_one_at_and_below_the_film() {
    let m = baseline();
    // G(0) = s²/(s·s): one rounding in the product and one in √(s²).
    assert!((m.decay(0.0) - 1.0).abs() <= 2.0 * f64::EPSILON);
    assert!((m.decay(-1e-9) - 1.0).abs() <= 2.0 * f64::EPSILON);
}

#[test]
fn lian_criterion_closed_form() {
    // θ_c = 0.5 rad: S_c = 1.25 V^{1/3}, V = π R h² (default φ₀).
    let m = Meniscus::new(1e-3, 20e-3, 0.5, 3e-9).unwrap();
    let v = PI * 1e-3 * 9e-18;
    let s = 1.25 * v.cbrt();
    // A cube root and a few products: 1e-14 is tens of ulps.
    assert!((m.rupture_distance(RuptureCriterion::Lian) - s).abs() <= 1e-14 * s);
}

proptest! {
    #[test]
    fn decay_equals_the_laplace_pressure_force(m in common::meniscus(), u in 0.0..=1.0f64) {
        let d = u * m.rupture_distance(RuptureCriterion::Neck);
        let f = laplace_force(&m, d);
        let g = m.full_force() * m.decay(d);
        // The issue asks for 1e-10; the bisected route carries ~1e-15 of its own.
        prop_assert!((f - g).abs() <= 1e-10 * g, "d = {}, Laplace {}, eq. 9 {}", d, f, g);
    }

    #[test]
    fn decay_decreases_from_one(m in common::meniscus(), a in 0.0..1.0f64, b in 0.0..1.0f64) {
        let dr = m.rupture_distance(RuptureCriterion::Neck);
        let (d1, d2) = (a.min(b) * dr, a.max(b) * dr);
        prop_assert!(m.decay(d1) >= m.decay(d2));
        if d2 > d1 * (1.0 + 1e-9) {
            prop_assert!(m.decay(d1) > m.decay(d2));
        }
        prop_assert!(m.decay(d1) <= 1.0 && m.decay(d2) > 0.0);
    }

    #[test]
    fn neck_root_to_1e_12_relative(m in common::meniscus()) {
        let dr = m.rupture_distance(RuptureCriterion::Neck);
        prop_assert!(dr.is_finite() && dr > 0.0);
        prop_assert!(m.neck_radius(dr * (1.0 - 1e-12)) > 0.0);
        prop_assert!(m.neck_radius(dr * (1.0 + 1e-12)) < 0.0);
        // The bridge pulls less and less on the way: still positive at rupture.
        prop_assert!(m.decay(dr) > 0.0);
    }

    #[test]
    fn volume_is_conserved_along_the_stretch(m in common::meniscus(), u in 0.0..=1.0f64) {
        let d = u * m.rupture_distance(RuptureCriterion::Neck);
        let x = m.contact_line_radius(d);
        let v = PI * x * x * d + PI * x.powi(4) / (4.0 * m.radius);
        // Closed forms of x and V with a handful of roundings: 1e-13.
        prop_assert!((v - m.volume()).abs() <= 1e-13 * m.volume());
        let h = m.contact_line_gap(d);
        prop_assert!((h - (d + x * x / (2.0 * m.radius))).abs() <= 1e-13 * h);
    }
}
