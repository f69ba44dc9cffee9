//! The interpolant: through the nodes, C¹ across cell edges, slopes equal to
//! its derivatives, and third-order convergence on a sinusoid.

use hdi_surface::{HeightField, Interpolation, MovingAverage, Sinusoid, Surface};

fn random(nx: usize, ny: usize, dx: f64, dy: f64) -> Surface {
    MovingAverage {
        rms: 1.0,
        lambda_star: 2.0,
        nx,
        ny,
        dx,
        dy,
        ..MovingAverage::default()
    }
    .generate(11)
    .unwrap()
}

#[test]
fn nodes_are_returned_exactly_on_a_binary_spacing() {
    // Δx = 2^-19 m ≈ 1.9 µm: i Δx / Δx is exact, so t = 0 exactly and the
    // Catmull-Rom weights are exactly (0, 1, 0, 0).
    let d = 2f64.powi(-19);
    let s = random(32, 16, d, d);
    for interp in [Interpolation::CatmullRom, Interpolation::Bilinear] {
        let s = s.clone().with_interpolation(interp);
        for j in 0..16 {
            for i in 0..32 {
                let want = s.heights()[j * 32 + i];
                assert_eq!(
                    s.height(i as f64 * d, j as f64 * d).to_bits(),
                    want.to_bits()
                );
                // And one period away, either side (still exact in binary).
                let (lx, ly) = (s.period_x(), s.period_y());
                assert_eq!(
                    s.height(i as f64 * d - lx, j as f64 * d + 3.0 * ly)
                        .to_bits(),
                    want.to_bits()
                );
            }
        }
    }
}

#[test]
fn nodes_are_returned_to_rounding_on_a_decimal_spacing() {
    let d = 2e-6;
    let s = random(32, 16, d, d);
    let scale = s.heights().iter().fold(0.0f64, |m, h| m.max(h.abs()));
    for j in 0..16 {
        for i in 0..32 {
            let got = s.height(i as f64 * d, j as f64 * d);
            // x/Δx misses i by ≲ 32 ε; the height moves by that times a slope
            // of order (max |h|) per cell.
            assert!((got - s.heights()[j * 32 + i]).abs() < 1e-13 * scale);
        }
    }
}

/// Largest jump of (height, ∂s/∂X, ∂s/∂Y) across the X and Y cell edges.
fn edge_jumps(s: &Surface) -> [f64; 3] {
    let (dx, dy) = (s.dx(), s.dy());
    let mut worst = [0.0f64; 3];
    let delta = 1e-9;
    for j in 0..s.ny() {
        for i in 0..s.nx() {
            let (x, y) = (i as f64 * dx, (j as f64 + 0.37) * dy);
            let (a, b) = (s.sample(x - delta * dx, y), s.sample(x + delta * dx, y));
            let (x, y) = ((i as f64 + 0.61) * dx, j as f64 * dy);
            let (c, e) = (s.sample(x, y - delta * dy), s.sample(x, y + delta * dy));
            for (l, r) in [(a, b), (c, e)] {
                worst[0] = worst[0].max((l.height - r.height).abs());
                worst[1] = worst[1].max((l.slope_x - r.slope_x).abs() * dx);
                worst[2] = worst[2].max((l.slope_y - r.slope_y).abs() * dy);
            }
        }
    }
    worst
}

#[test]
fn catmull_rom_is_c1_and_bilinear_is_not() {
    let s = random(32, 32, 2e-6, 3e-6);
    let scale = s.heights().iter().fold(0.0f64, |m, h| m.max(h.abs()));
    // Across an edge sampled 1e-9 cells either side, a C¹ interpolant's
    // slope (in units of height per cell) moves by at most 2e-9 · max |s''|,
    // and |s''| ≤ 12 max|h| per cell² (sum of |w''| of the Catmull-Rom kernel).
    let bound = 2e-9 * 12.0 * scale * 2.0;
    let cr = edge_jumps(&s);
    assert!(
        cr.iter().all(|&j| j < bound),
        "Catmull-Rom jumps {cr:?} (bound {bound:e})"
    );
    // The same check fails for bilinear: its slopes jump by O(max |h|).
    let bl = edge_jumps(&s.with_interpolation(Interpolation::Bilinear));
    assert!(bl[0] < bound, "bilinear is still continuous");
    assert!(
        bl[1] > 1e3 * bound && bl[2] > 1e3 * bound,
        "bilinear jumps {bl:?}"
    );
}

#[test]
fn slopes_are_derivatives_of_the_heights() {
    let s = random(64, 32, 2e-6, 2e-6);
    let scale = s.heights().iter().fold(0.0f64, |m, h| m.max(h.abs()));
    for k in 0..200 {
        // Points inside cells (fraction 0.05..0.95) so the central difference
        // does not straddle an edge, where s'' jumps.
        let fx = 0.05 + 0.9 * ((k * 37 % 101) as f64 / 101.0);
        let fy = 0.05 + 0.9 * ((k * 53 % 97) as f64 / 97.0);
        let x = ((k % 64) as f64 + fx) * s.dx();
        let y = ((k % 32) as f64 + fy) * s.dy();
        let h = 1e-3 * s.dx();
        let c = s.sample(x, y);
        let fdx = (s.height(x + h, y) - s.height(x - h, y)) / (2.0 * h);
        let fdy = (s.height(x, y + h) - s.height(x, y - h)) / (2.0 * h);
        // Central difference of a cubic in t: error (h/Δx)²/6 · |s'''| with
        // |s'''| ≤ 18 max|h| per cell³, plus rounding ε max|h| Δx/h.
        let tol = ((1e-3f64).powi(2) / 6.0 * 18.0 * scale + 1e-12 * scale) / s.dx();
        assert!(
            (c.slope_x - fdx).abs() < tol,
            "∂s/∂X {} vs {fdx}",
            c.slope_x
        );
        assert!(
            (c.slope_y - fdy).abs() < tol,
            "∂s/∂Y {} vs {fdy}",
            c.slope_y
        );
    }
}

/// Max errors of height and slope against the analytic sinusoid.
fn sinusoid_errors(points_per_wave: usize, interp: Interpolation) -> (f64, f64) {
    let wave = Sinusoid::along_x(1.0, 1.0).with_y_wave(0.5, 1.0);
    let d = 1.0 / points_per_wave as f64;
    let s = Surface::sinusoidal(points_per_wave, points_per_wave, d, d, &wave)
        .unwrap()
        .with_interpolation(interp);
    let (mut eh, mut es) = (0.0f64, 0.0f64);
    for k in 0..997 {
        let (x, y) = (k as f64 * 0.618_034, k as f64 * 0.414_214);
        let (a, b) = (s.sample(x, y), wave.sample(x, y));
        eh = eh.max((a.height - b.height).abs());
        es = es.max(
            (a.slope_x - b.slope_x)
                .abs()
                .max((a.slope_y - b.slope_y).abs()),
        );
    }
    (eh, es)
}

#[test]
fn convergence_on_a_sinusoid_has_the_expected_order() {
    // Keys (1981): the a = −1/2 kernel is third-order for heights, hence
    // second-order for slopes; bilinear is second and first. The observed
    // order log2(e(h)/e(h/2)) over 16 → 32 → 64 points a wave must be within
    // 0.25 of it (the asymptotic regime starts at a few points per wave).
    for (interp, height_order, slope_order) in [
        (Interpolation::CatmullRom, 3.0, 2.0),
        (Interpolation::Bilinear, 2.0, 1.0),
    ] {
        let errors: Vec<(f64, f64)> = [16, 32, 64]
            .iter()
            .map(|&n| sinusoid_errors(n, interp))
            .collect();
        for w in errors.windows(2) {
            let oh = (w[0].0 / w[1].0).log2();
            let os = (w[0].1 / w[1].1).log2();
            assert!(
                (oh - height_order).abs() < 0.25,
                "{interp:?}: height order {oh}"
            );
            assert!(
                (os - slope_order).abs() < 0.25,
                "{interp:?}: slope order {os}"
            );
        }
    }
}
