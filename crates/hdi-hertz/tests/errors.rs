//! Bad input gets a typed error that names the field and value.

use hdi_hertz::{Hertz, HertzError, Material, PrintedHertz, reduced_modulus};

#[test]
fn bad_modulus() {
    for e in [0.0, -1e9, f64::NAN, f64::INFINITY] {
        let err = Material::new(e, 0.3).unwrap_err();
        assert!(
            matches!(
                err,
                HertzError::NotPositive {
                    field: "youngs_modulus",
                    ..
                }
            ),
            "{err}"
        );
    }
    let err = Material::new(-5.0, 0.3).unwrap_err();
    assert_eq!(
        err.to_string(),
        "youngs_modulus = -5 is out of range: it must be finite and > 0"
    );
}

#[test]
fn bad_poisson_ratio() {
    for nu in [-1.0, -2.0, 0.51, f64::NAN] {
        let err = Material::new(1e9, nu).unwrap_err();
        assert!(
            matches!(
                err,
                HertzError::PoissonRatio {
                    field: "poisson_ratio",
                    ..
                }
            ),
            "{err}"
        );
    }
    let err = Material::new(1e9, 0.7).unwrap_err();
    assert_eq!(
        err.to_string(),
        "poisson_ratio = 0.7 is out of range: it must lie in (-1, 0.5]"
    );
}

#[test]
fn bad_material_through_its_public_fields() {
    let bad = Material {
        youngs_modulus: 1e9,
        poisson_ratio: 0.9,
    };
    assert!(reduced_modulus(&bad, &Material::GLASS).is_err());
    assert!(reduced_modulus(&Material::GLASS, &bad).is_err());
    assert!(Hertz::from_materials(&bad, &Material::GLASS, 1e-3).is_err());
    assert!(PrintedHertz::from_materials(&bad, &Material::GLASS, 1e-3).is_err());
}

#[test]
fn bad_radius_and_modulus_of_a_contact() {
    for r in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            Hertz::new(65e9, r),
            Err(HertzError::NotPositive {
                field: "radius",
                ..
            })
        ));
        assert!(matches!(
            Hertz::from_materials(&Material::ALTIC, &Material::GLASS, r),
            Err(HertzError::NotPositive {
                field: "radius",
                ..
            })
        ));
    }
    assert!(matches!(
        Hertz::new(-65e9, 1e-3),
        Err(HertzError::NotPositive {
            field: "reduced_modulus",
            ..
        })
    ));
}

#[test]
fn bad_load_and_indentation() {
    let h = Hertz::new(65e9, 5e-3).unwrap();
    for w in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            h.at_load(w),
            Err(HertzError::NotPositive { field: "load", .. })
        ));
        assert!(matches!(
            h.at_indentation(w),
            Err(HertzError::NotPositive {
                field: "indentation",
                ..
            })
        ));
    }
}
