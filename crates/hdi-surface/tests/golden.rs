//! Golden values: the first heights of one seeded surface.
//!
//! If a dependency update (rand_chacha, rand_core, rand_distr, rustfft) changes these, every seeded surface of every study changes. That
//! must be noticed: say so in the changelog and update the values on
//! purpose, never by loosening the test. The noise stream itself is pinned
//! bit for bit in `src/moving_average.rs`.
//!
//! Re-pinned on purpose in issue 17: the transforms became real-to-complex
//! (two real rows in one complex FFT, the filter from one quadrant of lags)
//! and the normalisation's sums run in eight lanes, which rounds every height
//! differently in its last bits. The six values below moved by 4 to 35 ulps
//! (≤ 2e-15 σ); the previous ones were −4.3344381596705617e-10,
//! 1.2846539126800147e-9, 9.48455987487924e-10, 1.720355733679209e-9,
//! 9.781152555671572e-10, 2.97762511122051e-11.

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
    let golden: [f64; 6] = [
        -4.334438159670555e-10,
        1.2846539126800136e-9,
        9.484559874879228e-10,
        1.7203557336792078e-9,
        9.781152555671564e-10,
        2.9776251112205325e-11,
    ];
    for (k, (got, want)) in s.heights().iter().zip(golden).enumerate() {
        // Bit for bit: the noise stream is exact, and the FFT uses rustfft's
        // scalar kernels, which round the same on every CPU (src/fft2.rs).
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "height {k}: {got:e}, golden {want:e}"
        );
    }
}
