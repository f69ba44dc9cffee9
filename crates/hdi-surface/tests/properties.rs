//! Invariants, by proptest: σ scales heights, periods repeat, seeds differ
//! and repeat, nothing valid gives NaN, and the default interpolant is C¹.

use hdi_surface::{Acf, HeightField, MovingAverage, Sinusoid, Surface};
use proptest::prelude::*;

fn generator(rms: f64, lambda_star: f64, nx: usize, ny: usize, acf: Acf) -> MovingAverage {
    MovingAverage {
        rms,
        lambda_star,
        acf,
        nx,
        ny,
        dx: 2e-6,
        dy: 2.5e-6,
    }
}

fn acf() -> impl Strategy<Value = Acf> {
    prop_oneof![Just(Acf::Exponential), Just(Acf::Gaussian)]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn rescaling_sigma_scales_every_height(seed: u64, a in 1e-10..1e-8f64, b in 1e-10..1e-8f64, shape in acf()) {
        let sa = generator(a, 3.0, 32, 40, shape).generate(seed).unwrap();
        let sb = generator(b, 3.0, 32, 40, shape).generate(seed).unwrap();
        for (ha, hb) in sa.heights().iter().zip(sb.heights()) {
            // Same noise, same filter: only the final scale σ/rms differs;
            // two roundings of relative ε each, plus one in b/a.
            prop_assert!((ha * (b / a) - hb).abs() <= 4.0 * f64::EPSILON * hb.abs().max(1e-30));
        }
    }

    #[test]
    fn a_period_shift_returns_the_same_sample(seed: u64, x in -1e-3..1e-3f64, y in -1e-3..1e-3f64, kx in -5i32..5, ky in -5i32..5) {
        let s = generator(1e-9, 3.0, 32, 24, Acf::Exponential).generate(seed).unwrap();
        let a = s.sample(x, y);
        let b = s.sample(x + f64::from(kx) * s.period_x(), y + f64::from(ky) * s.period_y());
        // x + k L is rounded to ε |x + k L| ≈ 1e-19 m, i.e. 1e-13 cells; the
        // height moves by that times a slope ≲ 10 σ per cell, the slopes by
        // that times a curvature ≲ 100 σ per cell².
        let cells = 4.0 * f64::EPSILON * (x.abs() + 6.0 * s.period_x()) / s.dx();
        prop_assert!((a.height - b.height).abs() <= 10.0 * 1e-9 * cells + 1e-24);
        prop_assert!((a.slope_x - b.slope_x).abs() * s.dx() <= 100.0 * 1e-9 * cells + 1e-24);
        prop_assert!((a.slope_y - b.slope_y).abs() * s.dy() <= 100.0 * 1e-9 * cells + 1e-24);
    }

    #[test]
    fn different_seeds_differ_and_equal_seeds_repeat(seed: u64, other: u64) {
        prop_assume!(seed != other);
        let g = generator(1e-9, 2.0, 16, 16, Acf::Exponential);
        let a = g.generate(seed).unwrap();
        let again = g.generate(seed).unwrap();
        let different = g.generate(other).unwrap();
        // Independent streams: heights differ by O(σ), not by rounding.
        prop_assert!(a.heights().iter().zip(again.heights()).all(|(x, y)| x.to_bits() == y.to_bits()));
        prop_assert!(a.heights().iter().zip(different.heights()).any(|(x, y)| (x - y).abs() > 1e-3 * 1e-9));
    }

    #[test]
    fn no_nan_for_any_valid_input(
        seed: u64,
        rms in 1e-12..1e-6f64,
        lambda_star in 0.1..4.0f64,
        nx in 32usize..48,
        ny in 32usize..48,
        shape in acf(),
        points in proptest::collection::vec((-1e3..1e3f64, -1e3..1e3f64), 16),
    ) {
        let s = generator(rms, lambda_star, nx, ny, shape).generate(seed).unwrap();
        prop_assert!(s.heights().iter().all(|h| h.is_finite()));
        for (x, y) in points {
            let p = s.sample(x, y);
            prop_assert!(p.height.is_finite() && p.slope_x.is_finite() && p.slope_y.is_finite());
        }
    }

    #[test]
    fn the_default_interpolant_is_c1_at_any_edge(seed: u64, i in 0usize..24, f in 0.0..1.0f64) {
        let s = generator(1.0, 2.0, 24, 24, Acf::Exponential).generate(seed).unwrap();
        let scale = s.heights().iter().fold(0.0f64, |m, h| m.max(h.abs()));
        let (x, y) = (i as f64 * s.dx(), (i as f64 + f) * s.dy());
        let delta = 1e-9;
        let (l, r) = (s.sample(x - delta * s.dx(), y), s.sample(x + delta * s.dx(), y));
        // As in tests/interpolation.rs: 2δ · 12 max|h| per cell², doubled.
        let bound = 48.0 * delta * scale;
        prop_assert!((l.slope_x - r.slope_x).abs() * s.dx() < bound);
        prop_assert!((l.slope_y - r.slope_y).abs() * s.dy() < bound);
        let (x, y) = ((i as f64 + f) * s.dx(), i as f64 * s.dy());
        let (l, r) = (s.sample(x, y - delta * s.dy()), s.sample(x, y + delta * s.dy()));
        prop_assert!((l.slope_x - r.slope_x).abs() * s.dx() < bound);
        prop_assert!((l.slope_y - r.slope_y).abs() * s.dy() < bound);
    }

    #[test]
    fn a_sinusoidal_grid_interpolates_its_sinusoid(waves in 1usize..4, per in 24usize..40, x in -1.0..1.0f64, y in -1.0..1.0f64) {
        let n = waves * per;
        let wave = Sinusoid::along_x(1.0, 1.0 / waves as f64);
        let s = Surface::sinusoidal(n, 4, 1.0 / n as f64, 0.25, &wave).unwrap();
        // Catmull-Rom error ≲ (2π/per)³ / 8 of the amplitude for ≥ 24 points a wave.
        let k = std::f64::consts::TAU / per as f64;
        prop_assert!((s.height(x, y) - wave.height(x, y)).abs() < k.powi(3) / 8.0);
    }
}
