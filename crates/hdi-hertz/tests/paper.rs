//! The paper's check number (§IV) and the factor of 4 of its printed formulas.

use std::f64::consts::PI;

use hdi_hertz::{Hertz, Material, PrintedHertz, reduced_modulus};

const LOAD: f64 = 1e-3; // F [N], paper §IV
const GAMMA: f64 = 25e-3; // γ [J/m²], paper §IV
const RADIUS: f64 = 5e-3; // R [m], model.md §10

/// F_m = 2πRγ(1 + cos θ_c) with θ_c = 0 (paper eq. 6).
fn meniscus(radius: f64) -> f64 {
    4.0 * PI * radius * GAMMA
}

#[test]
fn paper_check_number() {
    let pad = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, RADIUS).unwrap();
    let w = LOAD / 3.0 + meniscus(RADIUS);
    let c = pad.at_load(w).unwrap();
    // model.md §7 prints four significant digits; each check is to half a unit of
    // the last one.
    assert!((w - 1.904e-3).abs() < 0.0005e-3, "W = {w}");
    assert!(
        (c.secant_stiffness - 4.168e5).abs() < 0.0005e5,
        "k_d = {}",
        c.secant_stiffness
    );
    assert!(
        (c.contact_radius - 4.779e-6).abs() < 0.0005e-6,
        "a_H = {}",
        c.contact_radius
    );
    assert!(
        (c.indentation - 4.569e-9).abs() < 0.0005e-9,
        "δ = {}",
        c.indentation
    );
    // And the paper's own three digits, 4.17e5.
    assert!((c.secant_stiffness - 4.17e5).abs() < 0.005e5);
}

#[test]
fn printed_formulas_give_four_times_the_stiffness() {
    let pad = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, RADIUS).unwrap();
    let printed = PrintedHertz::from_materials(&Material::ALTIC, &Material::GLASS, RADIUS).unwrap();
    let e_star = reduced_modulus(&Material::ALTIC, &Material::GLASS).unwrap();
    // The printed eq. (11) doubles the modulus; a couple of ulps of rounding.
    assert!((printed.equivalent_modulus - 2.0 * e_star).abs() <= 4.0 * f64::EPSILON * e_star);
    for w in [1e-6, 1.904e-3, 1.0] {
        let ratio = printed.secant_stiffness(w) / pad.secant_stiffness(w);
        // Exactly 4 in exact arithmetic; cube roots, 2^{1/6} and a division each
        // round once: 1e-14 relative is tens of ulps.
        assert!((ratio - 4.0).abs() < 4e-14, "ratio = {ratio} at W = {w}");
        let a_ratio = pad.contact_radius(w) / printed.contact_radius(w);
        assert!((a_ratio - 2f64.sqrt()).abs() < 1e-14, "a ratio = {a_ratio}");
    }
    // At the paper's inputs the printed formulas miss the printed 4.17e5 by 4×.
    let k = printed.secant_stiffness(LOAD / 3.0 + meniscus(RADIUS));
    assert!((k - 1.667e6).abs() < 0.0005e6, "printed k_d = {k}");
}

/// The radius \[m\] at which the printed formulas give the paper's 4.17e5 N/m, for a
/// pad load `w(R)`; bisection (k grows with R).
fn radius_matching_printed_value(w: impl Fn(f64) -> f64) -> f64 {
    let k = |r: f64| {
        PrintedHertz::from_materials(&Material::ALTIC, &Material::GLASS, r)
            .unwrap()
            .secant_stiffness(w(r))
    };
    let (mut lo, mut hi) = (1e-6, 1e-2);
    assert!(k(lo) < 4.17e5 && k(hi) > 4.17e5);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if k(mid) < 4.17e5 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

#[test]
fn printed_formulas_match_only_with_odd_radii() {
    // model.md §7 quotes these radii to two digits: half a unit of the second.
    let r = radius_matching_printed_value(|r| LOAD / 3.0 + meniscus(r));
    assert!((r - 0.34e-3).abs() < 0.005e-3, "R = {r} for W = F/3 + F_m");
    let r = radius_matching_printed_value(|r| LOAD + meniscus(r));
    assert!((r - 0.14e-3).abs() < 0.005e-3, "R = {r} for W = F + F_m");
}
