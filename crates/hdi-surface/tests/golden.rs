//! Golden values: the first heights of one seeded surface.
//!
//! If a dependency update (rand_chacha, rand_core, rand_distr, rustfft,
//! realfft) changes these, every seeded surface of every study changes. That
//! must be noticed: say so in the changelog and update the values on
//! purpose, never by loosening the test. The noise stream itself is pinned
//! bit for bit in `src/moving_average.rs`.

use hdi_surface::MovingAverage;

#[test]
fn first_heights_of_seed_2024_are_pinned() {
    let g = MovingAverage {
        nx: 64,
        ny: 64,
        lambda_star: 4.0,
        ..MovingAverage::default()
    };
    let s = g.generate(2024).unwrap();
    let golden = [
        -4.334438159670562e-10,
        1.2846539126800147e-9,
        9.484559874879236e-10,
        1.7203557336792088e-9,
        9.781152555671568e-10,
        2.977625111220552e-11,
    ];
    for (k, (got, want)) in s.heights().iter().zip(golden).enumerate() {
        // A change of stream moves a height by O(σ) = 1e-9. rustfft picks its
        // kernels (AVX, SSE, scalar) by CPU at run time, which can move the
        // last bits: 1e-12 σ is far above that rounding (≈ 1e-15 σ) and far
        // below any real change.
        assert!(
            (got - want).abs() < 1e-12 * g.rms,
            "height {k}: {got:e}, golden {want:e}"
        );
    }
}
