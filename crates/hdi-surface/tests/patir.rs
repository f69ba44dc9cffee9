//! Patir's one-sided filter: it matches the target at the quarter-plane lags
//! and misses it at (1, −1), where model.md §4 quotes 0.32 against 0.44 for
//! λ* = 4 — the anisotropy that makes it the alternative, not the default.

use hdi_surface::stats::{self, Autocorrelation};
use hdi_surface::{PatirFilter, SurfaceError};

fn lambda_star_4() -> PatirFilter {
    PatirFilter {
        kernel: 12,
        nx: 512,
        ny: 512,
        ..PatirFilter::default()
    }
}

#[test]
fn the_kernel_matches_the_target_on_the_quarter_plane() {
    let f = lambda_star_4();
    let k = f.kernel().unwrap();
    assert!(k.residual() < 1e-12, "residual {}", k.residual());
    for q in 0..12 {
        for p in 0..12 {
            let r = (f64::from(p) * f.dx).hypot(f64::from(q) * f.dy);
            let target = f.acf.correlation(r, f.lambda());
            // Newton stopped below 1e-12; the re-summation adds rounding of
            // 144 products, ≈ 1e-14.
            let got = k.correlation(p as isize, q as isize);
            assert!(
                (got - target).abs() < 1e-11,
                "R({p}, {q}) = {got}, target {target}"
            );
            // And the mirror image (−p, −q), by symmetry of any autocorrelation.
            assert!((k.correlation(-(p as isize), -(q as isize)) - target).abs() < 1e-11);
        }
    }
}

#[test]
fn the_kernel_is_anisotropic_at_lag_one_minus_one() {
    let f = lambda_star_4();
    let k = f.kernel().unwrap();
    let target = f
        .acf
        .correlation(f.dx * std::f64::consts::SQRT_2, f.lambda());
    // Target exp(−2.3 √2 / 4) = 0.443 (model.md §4: "0.44").
    assert!((target - 0.443).abs() < 5e-4);
    let anti = k.correlation(1, -1);
    // model.md §4 quotes 0.32 to two digits: half a unit of the last digit.
    assert!((anti - 0.32).abs() < 5e-3, "R(1, −1) = {anti}");
    assert!((k.correlation(1, 1) - target).abs() < 1e-11);
}

#[test]
fn a_generated_surface_shows_the_anisotropy() {
    let f = lambda_star_4();
    let k = f.kernel().unwrap();
    let s = f.generate(3).unwrap();
    assert!((stats::rms(&s) / f.rms - 1.0).abs() < 1e-10);
    let acf = Autocorrelation::of(&s);
    // Bartlett's variance of a sample ACF is at most 8 Σ_k R_k² / N
    // (Cauchy–Schwarz on each of its four terms); Σ over the kernel's lags,
    // where the filter's ACF is non-zero. 4.5 standard errors.
    let n = 12isize;
    let sum_sq: f64 = (1 - n..n)
        .flat_map(|p| (1 - n..n).map(move |q| (p, q)))
        .map(|(p, q)| k.correlation(p, q).powi(2))
        .sum();
    let tolerance = 4.5 * (8.0 * sum_sq / (f.nx * f.ny) as f64).sqrt();
    for (p, q) in [(1, 1), (1, -1), (-1, 1), (2, -1), (3, 0), (0, 3)] {
        let measured = acf.at(p, q);
        let expected = k.correlation(p, q);
        assert!(
            (measured - expected).abs() < tolerance,
            "ρ̂({p}, {q}) = {measured}, filter's {expected} ± {tolerance}"
        );
    }
    // The two diagonals differ by far more than the sampling error.
    assert!(acf.at(1, 1) - acf.at(1, -1) > 2.0 * tolerance);
}

#[test]
fn kernels_beyond_the_limits_are_refused() {
    for kernel in [0, 33] {
        let f = PatirFilter {
            kernel,
            ..lambda_star_4()
        };
        match f.kernel() {
            Err(SurfaceError::InvalidCount {
                field: "kernel",
                value,
                ..
            }) => assert_eq!(value, kernel),
            other => panic!("kernel {kernel}: {other:?}"),
        }
    }
    // A kernel wider than half the grid would wrap onto itself.
    let f = PatirFilter {
        kernel: 20,
        nx: 32,
        ny: 64,
        ..lambda_star_4()
    };
    assert!(matches!(
        f.kernel(),
        Err(SurfaceError::InvalidCount {
            field: "kernel",
            ..
        })
    ));
}
