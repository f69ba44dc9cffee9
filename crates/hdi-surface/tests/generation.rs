//! Determinism of the moving-average generator: a reused workspace, whatever
//! it held before, and threads give the same heights, bit for bit, as a
//! fresh `generate` on one thread.

use std::thread;

use hdi_surface::{Acf, MovingAverage, MovingAverageWorkspace, Surface};

fn bits(s: &Surface) -> Vec<u64> {
    s.heights().iter().map(|h| h.to_bits()).collect()
}

fn generator(nx: usize, ny: usize, lambda_star: f64, acf: Acf) -> MovingAverage {
    MovingAverage {
        nx,
        ny,
        lambda_star,
        acf,
        ..MovingAverage::default()
    }
}

#[test]
fn a_reused_workspace_gives_the_fresh_surface() {
    // Same shape and filter (plans and √S reused), only σ changed (√S
    // reused), a new λ* (√S rebuilt), a new shape (all rebuilt), another
    // ACF, odd sizes, and back to the first.
    let base = generator(64, 48, 4.0, Acf::Exponential);
    let sequence = [
        (base, 1),
        (base, 2),
        (MovingAverage { rms: 3e-9, ..base }, 2),
        (
            MovingAverage {
                lambda_star: 3.0,
                ..base
            },
            2,
        ),
        (generator(40, 64, 4.0, Acf::Exponential), 5),
        (generator(40, 64, 4.0, Acf::Gaussian), 5),
        (generator(37, 33, 2.0, Acf::Gaussian), 6),
        (
            MovingAverage {
                dy: 2.5e-6,
                ..generator(37, 33, 2.0, Acf::Gaussian)
            },
            6,
        ),
        (base, 1),
    ];
    let mut workspace = MovingAverageWorkspace::new();
    for (g, seed) in sequence {
        let reused = g.generate_with(seed, &mut workspace).unwrap();
        let fresh = g.generate(seed).unwrap();
        assert_eq!(bits(&reused), bits(&fresh), "{g:?} seed {seed}");
        assert_eq!(reused.provenance(), fresh.provenance());
    }
    // A refused generator leaves the workspace usable.
    let bad = MovingAverage { rms: -1.0, ..base };
    assert!(bad.generate_with(1, &mut workspace).is_err());
    let again = base.generate_with(1, &mut workspace).unwrap();
    assert_eq!(bits(&again), bits(&base.generate(1).unwrap()));
}

#[test]
fn threads_give_the_same_surface() {
    let g = generator(96, 64, 4.0, Acf::Exponential);
    let want = bits(&g.generate(2024).unwrap());
    let handles: Vec<_> = (0..4)
        .map(|_| {
            thread::spawn(move || {
                let mut workspace = MovingAverageWorkspace::new();
                let mut got = Vec::new();
                for _ in 0..3 {
                    got.push(bits(&g.generate_with(2024, &mut workspace).unwrap()));
                }
                got
            })
        })
        .collect();
    for handle in handles {
        for got in handle.join().unwrap() {
            assert_eq!(got, want);
        }
    }
}

#[test]
fn every_shape_generates_and_normalises() {
    // Odd, even, prime and tiny sizes, down to a single node or row: every
    // branch of the packed transforms (with and without a Nyquist bin, a
    // lone last row).
    for (nx, ny) in [
        (1, 1),
        (1, 9),
        (9, 1),
        (2, 3),
        (3, 2),
        (5, 7),
        (8, 8),
        (31, 17),
        (16, 33),
    ] {
        let g = generator(nx, ny, 0.1, Acf::Exponential);
        let s = g.generate(3).unwrap();
        assert_eq!(s.heights().len(), nx * ny);
        let n = (nx * ny) as f64;
        let mean = s.heights().iter().sum::<f64>() / n;
        let rms = (s.heights().iter().map(|h| (h - mean).powi(2)).sum::<f64>() / n).sqrt();
        if nx * ny == 1 {
            // One node: the mean removed leaves zero, which stays zero.
            assert_eq!(s.heights(), &[0.0]);
        } else {
            // Sums of ≤ 528 terms: relative rounding ≲ 1e-13.
            assert!(mean.abs() < 1e-21, "{nx}x{ny}: mean {mean:e}");
            assert!((rms / g.rms - 1.0).abs() < 1e-12, "{nx}x{ny}: rms {rms:e}");
        }
    }
}
