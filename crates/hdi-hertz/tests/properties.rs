//! Invariants of the Hertz laws over random valid materials, radii and loads:
//! inverses, finite-difference stiffness, scaling laws, finiteness.

use hdi_hertz::{Hertz, Material, reduced_modulus};
use proptest::prelude::*;

/// Random valid pair of materials and radius, over ranges wide enough to cover
/// polymers to diamond and micro- to centimetre spheres.
fn contact() -> impl Strategy<Value = Hertz> {
    (
        1e8f64..1e12,
        -0.99f64..=0.5,
        1e8f64..1e12,
        -0.99f64..=0.5,
        1e-6f64..1e-1,
    )
        .prop_map(|(ea, na, eb, nb, r)| {
            let a = Material::new(ea, na).unwrap();
            let b = Material::new(eb, nb).unwrap();
            Hertz::new(reduced_modulus(&a, &b).unwrap(), r).unwrap()
        })
}

/// Loads from 1 nN to 10 N, log-uniform.
fn load() -> impl Strategy<Value = f64> {
    (-9.0f64..1.0).prop_map(|e| 10f64.powf(e))
}

/// |x − y| ≤ tol·|y|.
fn rel(x: f64, y: f64, tol: f64) -> bool {
    (x - y).abs() <= tol * y.abs()
}

proptest! {
    #[test]
    fn every_inverse_returns_its_input(h in contact(), w in load()) {
        // A cube root and a cube, each rounded: 1e-13 relative is a few hundred ulps.
        let tol = 1e-13;
        prop_assert!(rel(h.load_for_contact_radius(h.contact_radius(w)), w, tol));
        prop_assert!(rel(h.load(h.indentation(w)), w, tol));
        prop_assert!(rel(h.load_for_secant_stiffness(h.secant_stiffness(w)), w, tol));
        prop_assert!(rel(h.load_for_tangent_stiffness(h.tangent_stiffness(w)), w, tol));
        prop_assert!(rel(h.load_for_mean_pressure(h.mean_pressure(w)), w, tol));
        prop_assert!(rel(h.load_for_peak_pressure(h.peak_pressure(w)), w, tol));
        let d = h.indentation(w);
        prop_assert!(rel(h.indentation(h.load(d)), d, tol));
    }

    #[test]
    fn stiffness_agrees_with_finite_differences(h in contact(), w in load()) {
        let d = h.indentation(w);
        // Central difference of W(δ) with step 1e-4 δ: truncation error
        // (ε²/24)·|W'''/W'| ≈ 1e-9 relative for W ∝ δ^{3/2}, round-off
        // 1e-16/1e-4 ≈ 1e-12; 1e-7 leaves a margin of 100.
        let e = 1e-4 * d;
        let fd = (h.load(d + e) - h.load(d - e)) / (2.0 * e);
        prop_assert!(rel(fd, h.tangent_stiffness(w), 1e-7), "fd {} vs {}", fd, h.tangent_stiffness(w));
        prop_assert!(rel(h.tangent_stiffness_at_indentation(d), h.tangent_stiffness(w), 1e-13));
        // Secant: the slope of the chord from the origin.
        prop_assert!(rel((h.load(d) - h.load(0.0)) / d, h.secant_stiffness(w), 1e-13));
        // tangent = 3/2 × secant, exactly in exact arithmetic.
        prop_assert!(rel(h.tangent_stiffness(w), 1.5 * h.secant_stiffness(w), 1e-14));
    }

    #[test]
    fn scaling_laws(h in contact(), w in load(), s in 0.1f64..10.0) {
        // a ∝ W^{1/3}, δ ∝ W^{2/3}, k ∝ W^{1/3}, p ∝ W^{1/3}: powers of s by powf,
        // so the tolerance is a few hundred ulps as above.
        let tol = 1e-13;
        prop_assert!(rel(h.contact_radius(s * w), s.cbrt() * h.contact_radius(w), tol));
        prop_assert!(rel(h.indentation(s * w), s.powf(2.0 / 3.0) * h.indentation(w), tol));
        prop_assert!(rel(h.secant_stiffness(s * w), s.cbrt() * h.secant_stiffness(w), tol));
        prop_assert!(rel(h.mean_pressure(s * w), s.cbrt() * h.mean_pressure(w), tol));
        // δ = a²/R and W = (4/3)E*√R δ^{3/2} tie R in: a ∝ R^{1/3} at fixed W.
        let big = Hertz::new(h.reduced_modulus, s * h.radius).unwrap();
        prop_assert!(rel(big.contact_radius(w), s.cbrt() * h.contact_radius(w), tol));
        prop_assert!(rel(big.indentation(w), s.powf(-1.0 / 3.0) * h.indentation(w), tol));
    }

    #[test]
    fn everything_is_finite_and_positive(h in contact(), w in load()) {
        let c = h.at_load(w).unwrap();
        for v in [c.contact_radius, c.indentation, c.secant_stiffness, c.tangent_stiffness,
                  c.mean_pressure, c.peak_pressure] {
            prop_assert!(v.is_finite() && v > 0.0, "{:?}", c);
        }
        // Peak is 3/2 of mean (Johnson eq. 4.24).
        prop_assert!(rel(c.peak_pressure, 1.5 * c.mean_pressure, 1e-15));
    }

    #[test]
    fn raw_laws_never_nan(h in contact(), x in prop::num::f64::ANY) {
        for v in [h.contact_radius(x), h.indentation(x), h.secant_stiffness(x),
                  h.tangent_stiffness(x), h.load(x), h.mean_pressure(x), h.peak_pressure(x),
                  h.tangent_stiffness_at_indentation(x), h.load_for_contact_radius(x),
                  h.load_for_secant_stiffness(x), h.load_for_tangent_stiffness(x),
                  h.load_for_mean_pressure(x), h.load_for_peak_pressure(x)] {
            prop_assert!(!v.is_nan() && v >= 0.0, "x = {}, v = {}", x, v);
        }
    }
}
