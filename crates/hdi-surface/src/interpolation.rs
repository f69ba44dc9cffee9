//! Interpolation between grid nodes: Keys' cubic convolution with a = −1/2
//! (Catmull-Rom), C¹, the default; bilinear, C⁰, for comparison only.

/// How a [`Surface`](crate::Surface) is interpolated between its nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Interpolation {
    /// Bicubic Catmull-Rom: Keys' cubic convolution with a = −1/2, separable,
    /// periodic, through the nodes, C¹ (model.md §4). The default.
    #[default]
    CatmullRom,
    /// Bilinear: through the nodes but only C⁰; its slopes jump at cell edges.
    /// For comparison only, never for the slider (model.md §4).
    Bilinear,
}

/// Catmull-Rom weights of the four nodes −1, 0, 1, 2 at fraction t ∈ \[0, 1\]
/// of cell \[0, 1\], and their derivatives d/dt.
///
/// Keys (1981), a = −1/2: w(s) = 3/2|s|³ − 5/2|s|² + 1 on |s| ≤ 1,
/// −1/2|s|³ + 5/2|s|² − 4|s| + 2 on 1 < |s| ≤ 2, taken at s = t + 1, t, 1 − t, 2 − t.
#[inline(always)]
pub(crate) fn catmull_rom(t: f64) -> ([f64; 4], [f64; 4]) {
    let t2 = t * t;
    let t3 = t2 * t;
    let w = [
        0.5 * (-t3 + 2.0 * t2 - t),
        0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
        0.5 * (-3.0 * t3 + 4.0 * t2 + t),
        0.5 * (t3 - t2),
    ];
    let d = [
        0.5 * (-3.0 * t2 + 4.0 * t - 1.0),
        0.5 * (9.0 * t2 - 10.0 * t),
        0.5 * (-9.0 * t2 + 8.0 * t + 1.0),
        0.5 * (3.0 * t2 - 2.0 * t),
    ];
    (w, d)
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn weights_interpolate_nodes_and_reproduce_linears() {
        // At t = 0 the cubic passes through node 0, at t = 1 through node 1.
        assert_eq!(catmull_rom(0.0).0, [0.0, 1.0, 0.0, 0.0]);
        assert_eq!(catmull_rom(1.0).0, [0.0, 0.0, 1.0, 0.0]);
        for k in 0..=20 {
            let t = f64::from(k) / 20.0;
            let (w, d) = catmull_rom(t);
            // Partition of unity and exact for linears (Keys' kernel reproduces
            // polynomials up to degree 2); tolerance: a few ulps of sums of
            // terms of order 1.
            let sum: f64 = w.iter().sum();
            let first: f64 = w
                .iter()
                .zip([-1.0, 0.0, 1.0, 2.0])
                .map(|(w, x)| w * x)
                .sum();
            let second: f64 = w.iter().zip([1.0, 0.0, 1.0, 4.0]).map(|(w, x)| w * x).sum();
            assert!((sum - 1.0).abs() < 1e-15);
            assert!((first - t).abs() < 1e-15);
            assert!((second - t * t).abs() < 1e-15);
            // The derivative weights are the derivatives of the weights:
            // they sum to 0 and differentiate x to 1 and x² to 2t.
            let dsum: f64 = d.iter().sum();
            let dfirst: f64 = d
                .iter()
                .zip([-1.0, 0.0, 1.0, 2.0])
                .map(|(w, x)| w * x)
                .sum();
            let dsecond: f64 = d.iter().zip([1.0, 0.0, 1.0, 4.0]).map(|(w, x)| w * x).sum();
            assert!(dsum.abs() < 1e-15);
            assert!((dfirst - 1.0).abs() < 1e-15);
            assert!((dsecond - 2.0 * t).abs() < 1e-14);
        }
    }

    #[test]
    fn derivative_weights_match_finite_differences_of_weights() {
        let h = 1e-6;
        for k in 1..20 {
            let t = f64::from(k) / 20.0;
            let (wp, _) = catmull_rom(t + h);
            let (wm, _) = catmull_rom(t - h);
            let (_, d) = catmull_rom(t);
            for n in 0..4 {
                // Central difference of a cubic: error h²/6·|w'''| ≤ h²·(9/2)/6,
                // plus rounding 2ε/h ≈ 2e-10.
                assert!(((wp[n] - wm[n]) / (2.0 * h) - d[n]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn slopes_match_at_cell_edges() {
        // C¹: the slope at the end of one cell (t = 1, nodes −1..2) equals the
        // slope at the start of the next (t = 0, nodes 0..3). With nodes f_k,
        // both are (f_2 − f_0)/2.
        let f = [0.3, -1.2, 2.5, 0.7, -0.4];
        let (_, d1) = catmull_rom(1.0);
        let (_, d0) = catmull_rom(0.0);
        let end: f64 = (0..4).map(|k| d1[k] * f[k]).sum();
        let start: f64 = (0..4).map(|k| d0[k] * f[k + 1]).sum();
        assert!((end - start).abs() < 1e-15);
        assert!((end - 0.5 * (f[3] - f[1])).abs() < 1e-15);
    }
}
