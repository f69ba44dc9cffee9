//! The sampler against a textbook evaluation of the same interpolant, from
//! the public API only: Keys' kernel w(s) taken from its defining piecewise
//! cubic, the cell from `f64::floor` of `rem_euclid`, the nodes from
//! `Surface::node` with its own modulo. Nothing is shared with the sampler's
//! code but the definition. (Bit-identity with the sampler as it was before
//! issue 17 is tested in `src/surface.rs`.)
//!
//! The two evaluations round differently, so the check allows:
//! - 32 ε Σ_ab |s_ab| (|w_a| + |w_b|) for the height (with the derivative
//!   weights, over Δx or Δy, for the slopes). The weights are cubics whose
//!   terms reach 10 (2.5 s² at s = 2) while they stay ≤ 1, so each
//!   evaluation misses each weight by ≲ 8 ε absolute (four roundings of
//!   terms ≤ 10, halved on average; and s = t + 1, 2 − t itself rounds by
//!   ε through |w'| ≤ 1.5); a tap's product w_a w_b then misses by
//!   ≤ 8 ε (|w_a| + |w_b|) on each side, 16 ε between them, and the sums
//!   of 16 (here) and of four by four (there) at most double that
//!   (observed in the first period: ≤ 3.5 ε of that scale);
//! - plus, outside the first period, what the coordinate itself is worth:
//!   u = x/Δx is known only to ε |u| cells, and the two reductions of u into
//!   [0, n) (`rem_euclid` here, a multiply by 1/n there) may round it apart
//!   or fall on either side of a cell edge for points that close to one; the
//!   interpolant is C¹ there, so the height moves by ≤ ε |u| · max|∂s/∂u|
//!   ≤ 3 ε |u| · max|s| and the slopes by ≤ ε |u| · max|∂²s/∂u²|
//!   ≤ 12 ε |u| · max|s| / Δ (the kernel's |w'| sum to ≤ 3, its |w''| to
//!   ≤ 12), each doubled for the other axis' weights.

use hdi_surface::{HeightField, Sample, Surface};

/// Keys' cubic convolution kernel, a = −1/2 (Keys 1981, eq. 15).
fn keys(s: f64) -> f64 {
    let s = s.abs();
    if s <= 1.0 {
        1.5 * s * s * s - 2.5 * s * s + 1.0
    } else if s < 2.0 {
        -0.5 * s * s * s + 2.5 * s * s - 4.0 * s + 2.0
    } else {
        0.0
    }
}

/// dw/ds of [`keys`].
fn keys_derivative(s: f64) -> f64 {
    let sign = s.signum();
    let s = s.abs();
    sign * if s <= 1.0 {
        4.5 * s * s - 5.0 * s
    } else if s < 2.0 {
        -1.5 * s * s + 5.0 * s - 4.0
    } else {
        0.0
    }
}

/// Cell index and fraction of u in a ring of n cells.
fn cell(u: f64, n: usize) -> (isize, f64) {
    let r = u.rem_euclid(n as f64);
    let f = r.floor();
    (f as isize, r - f)
}

/// The textbook sample, and the scales Σ|s_ab| (|w_a| + |w_b|) of its
/// height and slopes (see the file's doc).
fn textbook(s: &Surface, x: f64, y: f64) -> (Sample, [f64; 3]) {
    // u = x · (1/Δx), rounded as the sampler rounds it: in the first period
    // the two then agree on the point, and only the interpolation's own
    // rounding is compared.
    let (i, tx) = cell(x * (1.0 / s.dx()), s.nx());
    let (j, ty) = cell(y * (1.0 / s.dy()), s.ny());
    let (mut h, mut hx, mut hy) = (0.0, 0.0, 0.0);
    let mut scale = [0.0; 3];
    for b in -1..=2isize {
        // Node j + b is at distance ty − b from the point along Y.
        let (wy, dwy) = (keys(ty - b as f64), keys_derivative(ty - b as f64));
        for a in -1..=2isize {
            let (wx, dwx) = (keys(tx - a as f64), keys_derivative(tx - a as f64));
            let node = s.node(i + a, j + b);
            h += wx * wy * node;
            hx += dwx * wy * node;
            hy += wx * dwy * node;
            scale[0] += node.abs() * (wx.abs() + wy.abs());
            scale[1] += node.abs() * (dwx.abs() + wy.abs());
            scale[2] += node.abs() * (wx.abs() + dwy.abs());
        }
    }
    let sample = Sample {
        height: h,
        slope_x: hx / s.dx(),
        slope_y: hy / s.dy(),
    };
    (sample, [scale[0], scale[1] / s.dx(), scale[2] / s.dy()])
}

#[test]
fn sampler_matches_the_textbook_interpolant() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = move || {
        // xorshift64*: uniform in [0, 1).
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / 2f64.powi(53)
    };
    let mut worst = [0.0f64; 3];
    for (nx, ny, dx, dy) in [
        (64, 48, 2e-6, 2e-6),
        (37, 29, 2.5e-6, 1.7e-6),
        (4, 5, 1.0, 0.5),
        (3, 2, 0.1, 0.3),
        (1, 1, 1.0, 1.0),
    ] {
        let heights: Vec<f64> = (0..nx * ny).map(|_| 2.0 * uniform() - 1.0).collect();
        let max = heights.iter().fold(0.0f64, |m, h| m.max(h.abs()));
        let s = Surface::from_heights(nx, ny, dx, dy, heights).unwrap();
        let (lx, ly) = (s.period_x(), s.period_y());
        let mut points = Vec::new();
        for _ in 0..4000 {
            points.push((uniform() * lx, uniform() * ly));
            points.push((-uniform() * lx, -uniform() * ly));
            points.push(((uniform() - 0.5) * 2e3 * lx, (uniform() - 0.5) * 2e3 * ly));
        }
        for i in -2..=(nx as i32 + 2) {
            for j in [-1, 0, 1, ny as i32 - 1, ny as i32] {
                let (x, y) = (f64::from(i) * dx, f64::from(j) * dy);
                for (px, py) in [
                    (x, y),
                    (x.next_up(), y.next_down()),
                    (x.next_down(), y + 0.3 * dy),
                ] {
                    points.push((px, py));
                }
            }
        }
        for (x, y) in points {
            let got = s.sample(x, y);
            let (want, scale) = textbook(&s, x, y);
            let eps = f64::EPSILON;
            let (ux, uy) = ((x / dx).abs() + nx as f64, (y / dy).abs() + ny as f64);
            let far = !((0.0..lx).contains(&x) && (0.0..ly).contains(&y));
            let coordinate = if far {
                [
                    6.0 * eps * (ux + uy) * max,
                    24.0 * eps * (ux + uy) * max / dx,
                    24.0 * eps * (ux + uy) * max / dy,
                ]
            } else {
                [0.0; 3]
            };
            let diffs = [
                (got.height - want.height).abs(),
                (got.slope_x - want.slope_x).abs(),
                (got.slope_y - want.slope_y).abs(),
            ];
            for k in 0..3 {
                let tolerance = 32.0 * eps * scale[k] + coordinate[k];
                assert!(
                    diffs[k] <= tolerance,
                    "{nx}x{ny} ({x:e}, {y:e}) component {k}: {:e} vs {:e}, tolerance {tolerance:e}",
                    [got.height, got.slope_x, got.slope_y][k],
                    [want.height, want.slope_x, want.slope_y][k],
                );
                // Within the first periods, where the coordinate costs nothing,
                // record how close the two come in units of their scale.
                if !far && scale[k] > 0.0 {
                    worst[k] = worst[k].max(diffs[k] / (eps * scale[k]));
                }
            }
        }
    }
    // For the record (`--nocapture`): in the first period, the worst
    // difference in ε of the scale, for the height and both slopes.
    eprintln!("worst in ε of scale: {worst:?}");
    assert!(worst.iter().all(|&w| w <= 32.0));
}
