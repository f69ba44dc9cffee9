//! A worked example in the manner of Johnson, *Contact Mechanics* (1985), §4.2:
//! a steel ball on a steel flat, every number in closed form.

use std::f64::consts::PI;

use hdi_hertz::{Hertz, Material, reduced_modulus};

/// Steel on steel, E = 210 GPa, ν = 0.3: E* = E / (2(1 − ν²)) = 210/1.82 GPa
/// (Johnson eq. 4.3 with equal materials).
#[test]
fn steel_on_steel_reduced_modulus() {
    let steel = Material::new(210e9, 0.3).unwrap();
    let e = reduced_modulus(&steel, &steel).unwrap();
    let exact = 210e9 / 1.82;
    // A handful of roundings: 4 ulps.
    assert!((e - exact).abs() <= 4.0 * f64::EPSILON * exact, "E* = {e}");
}

/// Choose E* = 75 GPa, R = 10 mm and P = 10 N so that a³ = 3PR/(4E*) = 1e-12 m³
/// exactly: a = 100 µm, δ = a²/R = 1 µm, p_0 = 3P/(2πa²) = 1.5e9/π Pa,
/// p_m = 1e9/π Pa, k = P/δ = 1e7 N/m, dP/dδ = 2E*a = 1.5e7 N/m. Johnson's
/// alternative forms (eqs. 4.23, 4.24) — δ = (9P²/(16RE*²))^{1/3} and
/// p_0 = (6PE*²/(π³R²))^{1/3} — must give the same numbers.
#[test]
fn round_number_ball() {
    let (e, r, p) = (75e9, 10e-3, 10.0);
    let ball = Hertz::new(e, r).unwrap();
    let c = ball.at_load(p).unwrap();
    // Every check below is a cube root and a few products away from an exact
    // decimal: 1e-14 relative is tens of ulps.
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-14 * y.abs();
    assert!(close(c.contact_radius, 100e-6), "a = {}", c.contact_radius);
    assert!(close(c.indentation, 1e-6), "δ = {}", c.indentation);
    assert!(
        close(c.peak_pressure, 1.5e9 / PI),
        "p_0 = {}",
        c.peak_pressure
    );
    assert!(
        close(c.mean_pressure, 1e9 / PI),
        "p_m = {}",
        c.mean_pressure
    );
    assert!(close(c.secant_stiffness, 1e7), "k = {}", c.secant_stiffness);
    assert!(
        close(c.tangent_stiffness, 1.5e7),
        "dP/dδ = {}",
        c.tangent_stiffness
    );
    let delta_alt = (9.0 * p * p / (16.0 * r * e * e)).cbrt();
    assert!(close(c.indentation, delta_alt));
    let p0_alt = (6.0 * p * e * e / (PI.powi(3) * r * r)).cbrt();
    assert!(close(c.peak_pressure, p0_alt));
    assert!(close(ball.load(1e-6), p));
}
