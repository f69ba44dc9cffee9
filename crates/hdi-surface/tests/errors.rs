//! Bad input gets a typed error naming the field, the value and the range.

use hdi_surface::{MovingAverage, Sinusoid, Surface, SurfaceError};

fn base() -> MovingAverage {
    MovingAverage {
        nx: 128,
        ny: 128,
        ..MovingAverage::default()
    }
}

#[test]
fn non_positive_or_non_finite_parameters_are_named() {
    let cases: [(&str, MovingAverage); 7] = [
        ("rms", MovingAverage { rms: 0.0, ..base() }),
        (
            "rms",
            MovingAverage {
                rms: f64::NAN,
                ..base()
            },
        ),
        (
            "lambda_star",
            MovingAverage {
                lambda_star: -1.0,
                ..base()
            },
        ),
        (
            "lambda_star",
            MovingAverage {
                lambda_star: f64::INFINITY,
                ..base()
            },
        ),
        ("dx", MovingAverage { dx: 0.0, ..base() }),
        (
            "dy",
            MovingAverage {
                dy: -2e-6,
                ..base()
            },
        ),
        (
            "rms",
            MovingAverage {
                rms: -1e-9,
                ..base()
            },
        ),
    ];
    for (name, g) in cases {
        match g.generate(1) {
            Err(e @ SurfaceError::InvalidParameter { field, .. }) => {
                assert_eq!(field, name);
                let text = e.to_string();
                assert!(text.starts_with(name) && text.contains("> 0"), "{text}");
            }
            other => panic!("{name}: {other:?}"),
        }
    }
}

#[test]
fn a_grid_smaller_than_eight_lambda_is_refused() {
    // λ* = 10 needs 80 cells each way.
    let g = MovingAverage { nx: 79, ..base() };
    match g.generate(1) {
        Err(
            e @ SurfaceError::GridTooSmall {
                axis: "x",
                cells: 79,
                required_cells: 80,
                ..
            },
        ) => {
            assert!(e.to_string().contains("8 λ"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    let g = MovingAverage { ny: 40, ..base() };
    assert!(matches!(
        g.generate(1),
        Err(SurfaceError::GridTooSmall {
            axis: "y",
            cells: 40,
            ..
        })
    ));
    assert!(
        MovingAverage {
            nx: 80,
            ny: 80,
            ..base()
        }
        .generate(1)
        .is_ok()
    );
    let g = MovingAverage { nx: 0, ..base() };
    assert!(matches!(
        g.generate(1),
        Err(SurfaceError::InvalidCount {
            field: "nx",
            value: 0,
            ..
        })
    ));
}

#[test]
fn mismatched_shapes_and_nan_heights_are_refused() {
    match Surface::from_heights(4, 3, 1e-6, 1e-6, vec![0.0; 11]) {
        Err(
            e @ SurfaceError::ShapeMismatch {
                nx: 4,
                ny: 3,
                expected: 12,
                found: 11,
            },
        ) => {
            assert!(e.to_string().contains("expected 12"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    let mut h = vec![0.0; 12];
    h[7] = f64::NAN;
    match Surface::from_heights(4, 3, 1e-6, 1e-6, h) {
        Err(SurfaceError::NonFiniteHeight { i: 3, j: 1, value }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Surface::from_heights(4, 3, 0.0, 1e-6, vec![0.0; 12]),
        Err(SurfaceError::InvalidParameter { field: "dx", .. })
    ));
    assert!(matches!(
        Surface::flat(4, 0, 1e-6, 1e-6),
        Err(SurfaceError::InvalidCount { field: "ny", .. })
    ));
    assert!(matches!(
        Surface::sinusoidal(4, 4, 1e-6, 1e-6, &Sinusoid::along_x(f64::NAN, 4e-6)),
        Err(SurfaceError::InvalidParameter {
            field: "amplitude",
            ..
        })
    ));
}
