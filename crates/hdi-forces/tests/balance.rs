//! Static balance on a flat disk at rest: the pad that carries its share F/3 of the
//! load sits at the Hertz indentation of hdi-hertz (model.md §7; issue 5).

use std::f64::consts::PI;

use hdi_forces::{ContactLaw, Meniscus, PadLaw, RuptureCriterion, Tilt, contact_damping};
use hdi_hertz::{Hertz, Material};

const LOAD: f64 = 1e-3; // F [N], paper §IV

fn baseline(contact: ContactLaw) -> PadLaw {
    let meniscus = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap();
    PadLaw::new(
        meniscus,
        contact,
        0.3,
        [10.0, 0.0],
        Tilt::Vertical,
        RuptureCriterion::Neck,
    )
    .unwrap()
}

/// Gap at which the pad's F_z equals `w` at rest, by bisection on the force itself.
fn balance(law: &PadLaw, w: f64) -> f64 {
    let state = law.initial_state(0.0);
    let (mut lo, mut hi) = (-1e-6, 0.0); // F_z(lo) > w > F_z(hi) = −F_m
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return mid;
        }
        if law.force(mid, 0.0, &state, 0.0).z > w {
            lo = mid
        } else {
            hi = mid
        }
    }
}

#[test]
fn linear_law_at_hertz_secant_gives_hertz_indentation() {
    let hertz = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, 5e-3).unwrap();
    let f_m = 4.0 * PI * 5e-3 * 25e-3; // F_m = 2πRγ(1 + cos 0)
    let w = LOAD / 3.0 + f_m;
    let k = hertz.secant_stiffness(w);
    let law = baseline(ContactLaw::Linear {
        stiffness: k,
        damping: contact_damping(0.1, k, 1.6e-6),
    });
    let g = balance(&law, LOAD / 3.0);
    let delta = hertz.indentation(w);
    // Bisection to the last bit of g and a linear law: 1e-12 relative is generous
    // against ~1e-15 of rounding, and far tighter than any physics here.
    assert!(
        (-g - delta).abs() <= 1e-12 * delta,
        "δ = {}, Hertz {}",
        -g,
        delta
    );
    assert!((-g - 4.569e-9).abs() < 0.0005e-9, "δ = {}", -g); // model.md §7, 4 digits
    assert!((law.static_gap(LOAD / 3.0) - g).abs() <= 1e-12 * delta);
    // Three pads carry the whole load.
    let state = law.initial_state(0.0);
    let total = 3.0 * law.force(g, 0.0, &state, 0.0).z;
    assert!((total - LOAD).abs() <= 1e-12 * LOAD);
}

#[test]
fn nonlinear_hertz_law_gives_the_same_indentation() {
    let hertz = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, 5e-3).unwrap();
    let law = baseline(ContactLaw::HertzHuntCrossley {
        hertz,
        damping: 0.0,
    });
    let w = LOAD / 3.0 + law.full_force();
    let g = balance(&law, LOAD / 3.0);
    let delta = hertz.indentation(w);
    // As above: bisection to the last bit against a W(δ) with a few roundings.
    assert!(
        (-g - delta).abs() <= 1e-12 * delta,
        "δ = {}, Hertz {}",
        -g,
        delta
    );
    assert!((law.static_gap(LOAD / 3.0) + delta).abs() <= 1e-12 * delta);
}
