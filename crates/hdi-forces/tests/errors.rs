//! Bad parameters get a typed ForcesError that names the field and value.

use std::f64::consts::PI;

use hdi_forces::{
    ContactLaw, ForcesError, Meniscus, PadLaw, RuptureCriterion, Tilt, contact_damping_checked,
};
use hdi_hertz::{Hertz, HertzError};

fn field(e: ForcesError) -> &'static str {
    match e {
        ForcesError::OutOfRange { field, .. } => field,
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn bad_meniscus_parameters() {
    let bad = [f64::NAN, f64::INFINITY, -1.0];
    for v in bad {
        assert_eq!(
            field(Meniscus::new(v, 25e-3, 0.0, 2e-9).unwrap_err()),
            "radius"
        );
        assert_eq!(
            field(Meniscus::new(5e-3, v, 0.0, 2e-9).unwrap_err()),
            "surface_energy"
        );
        assert_eq!(
            field(Meniscus::new(5e-3, 25e-3, 0.0, v).unwrap_err()),
            "film_thickness"
        );
    }
    assert_eq!(
        field(Meniscus::new(0.0, 25e-3, 0.0, 2e-9).unwrap_err()),
        "radius"
    );
    assert_eq!(
        field(Meniscus::new(5e-3, 25e-3, 0.0, 0.0).unwrap_err()),
        "film_thickness"
    );
    assert!(Meniscus::new(5e-3, 0.0, 0.0, 2e-9).is_ok()); // γ = 0: no meniscus, valid
    for t in [-1e-3, PI, 4.0, f64::NAN] {
        assert_eq!(
            field(Meniscus::new(5e-3, 25e-3, t, 2e-9).unwrap_err()),
            "contact_angle"
        );
    }
    assert!(Meniscus::new(5e-3, 25e-3, 3.0, 2e-9).is_ok());
    let m = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap();
    for p in [0.0, -1e-3, 2.0, f64::NAN] {
        assert_eq!(field(m.with_filling_angle(p).unwrap_err()), "filling_angle");
    }
    let err = Meniscus::new(5e-3, -0.5, 0.0, 2e-9).unwrap_err();
    assert_eq!(
        err.to_string(),
        "surface_energy = -0.5 is out of range: it must be finite and >= 0"
    );
}

fn pad(contact: ContactLaw, mu: f64, seek: f64, tilt: Tilt) -> Result<PadLaw, ForcesError> {
    let m = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap();
    PadLaw::new(m, contact, mu, [10.0, seek], tilt, RuptureCriterion::Neck)
}

#[test]
fn bad_pad_parameters() {
    let ok = ContactLaw::Linear {
        stiffness: 4e5,
        damping: 0.1,
    };
    for mu in [-0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(
            field(pad(ok, mu, 0.0, Tilt::Vertical).unwrap_err()),
            "friction"
        );
    }
    for u in [f64::NAN, f64::INFINITY] {
        for t in [Tilt::Vertical, Tilt::ConvectedFoot] {
            assert_eq!(field(pad(ok, 0.3, u, t).unwrap_err()), "disk_velocity");
        }
    }
    for (k, c, name) in [
        (0.0, 0.1, "stiffness"),
        (-1.0, 0.1, "stiffness"),
        (4e5, -0.1, "damping"),
        (4e5, f64::NAN, "damping"),
    ] {
        let lin = ContactLaw::Linear {
            stiffness: k,
            damping: c,
        };
        assert_eq!(field(pad(lin, 0.3, 0.0, Tilt::Vertical).unwrap_err()), name);
        let hc = ContactLaw::HuntCrossley {
            stiffness: k,
            damping: c,
        };
        assert_eq!(field(pad(hc, 0.3, 0.0, Tilt::Vertical).unwrap_err()), name);
    }
    let bad_hertz = ContactLaw::HertzHuntCrossley {
        hertz: Hertz {
            reduced_modulus: -1.0,
            radius: 5e-3,
        },
        damping: 0.0,
    };
    assert!(matches!(
        pad(bad_hertz, 0.3, 0.0, Tilt::Vertical),
        Err(ForcesError::Hertz(HertzError::NotPositive {
            field: "reduced_modulus",
            ..
        }))
    ));
    // A bad meniscus built from its public fields is caught too.
    let mut m = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap();
    m.contact_angle = -1.0;
    assert!(
        PadLaw::new(
            m,
            ok,
            0.3,
            [10.0, 0.0],
            Tilt::Vertical,
            RuptureCriterion::Neck
        )
        .is_err()
    );
}

#[test]
fn neck_that_never_closes_is_rejected() {
    // θ_c = π/2: 1 − sin θ_c = 0, so r_n = x > 0 for every d.
    let m = Meniscus::new(5e-3, 25e-3, std::f64::consts::FRAC_PI_2, 2e-9).unwrap();
    assert!(m.rupture_distance(RuptureCriterion::Neck).is_infinite());
    let ok = ContactLaw::Linear {
        stiffness: 4e5,
        damping: 0.1,
    };
    let err = PadLaw::new(
        m,
        ok,
        0.3,
        [10.0, 0.0],
        Tilt::Vertical,
        RuptureCriterion::Neck,
    )
    .unwrap_err();
    assert_eq!(field(err), "rupture_distance");
    assert!(
        PadLaw::new(
            m,
            ok,
            0.3,
            [10.0, 0.0],
            Tilt::Vertical,
            RuptureCriterion::Lian
        )
        .is_ok()
    );
}

#[test]
fn bad_damping_ratio_and_others() {
    for z in [-0.1, f64::NAN] {
        assert_eq!(
            field(contact_damping_checked(z, 4e5, 1.6e-6).unwrap_err()),
            "damping_ratio"
        );
    }
    assert_eq!(
        field(contact_damping_checked(0.1, 0.0, 1.6e-6).unwrap_err()),
        "stiffness"
    );
    assert_eq!(
        field(contact_damping_checked(0.1, 4e5, -1.0).unwrap_err()),
        "mass"
    );
    assert_eq!(
        field(ContactLaw::hunt_crossley_matching(4e5, 0.1, 0.0).unwrap_err()),
        "static_indentation"
    );
}
