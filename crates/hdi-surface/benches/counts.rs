//! A fixed workload for instruction counts under callgrind (the figures of
//! `docs/performance.md`, issue 17), one function per figure so that
//! `--toggle-collect` can count it alone:
//!
//! ```text
//! valgrind --tool=callgrind --toggle-collect='*counts::generate_once*' \
//!     target/release/deps/counts-<hash> generate
//! valgrind --tool=callgrind --toggle-collect='*counts::generate_again*' \
//!     target/release/deps/counts-<hash> generate-again
//! valgrind --tool=callgrind --toggle-collect='*counts::sample_walk*' \
//!     target/release/deps/counts-<hash> sample
//! valgrind --tool=callgrind --toggle-collect='*counts::pads_*' \
//!     target/release/deps/counts-<hash> pads
//! valgrind --tool=callgrind target/release/deps/counts-<hash> generate
//! valgrind --tool=callgrind target/release/deps/counts-<hash> generate-2
//! ```
//!
//! The last two count the whole process, the helper threads of a generation on two
//! threads included (`--toggle-collect` follows the calling thread only).
//!
//! Run by `cargo bench` without a mode, it does both once and prints the wall
//! times (a smoke test, not a measurement).

use std::hint::black_box;
use std::time::Instant;

use hdi_surface::{HeightField, MovingAverage, MovingAverageWorkspace, Sample, Surface};

/// Samples the walk takes: divide the instruction count by this.
const SAMPLES: u32 = 1_000_000;

/// One baseline surface, 4096 × 512, λ* = 10, exponential ACF.
#[inline(never)]
fn generate_once(generator: &MovingAverage, seed: u64) -> Surface {
    generator.generate(seed).unwrap()
}

/// The same surface on `threads` threads, from a fresh workspace.
#[inline(never)]
fn generate_on(generator: &MovingAverage, seed: u64, threads: usize) -> Surface {
    let threads = std::num::NonZeroUsize::new(threads).unwrap();
    let mut workspace = MovingAverageWorkspace::new().with_threads(threads);
    generator.generate_with(seed, &mut workspace).unwrap()
}

/// Another baseline surface from a workspace that made one already.
#[inline(never)]
fn generate_again(
    generator: &MovingAverage,
    seed: u64,
    workspace: &mut MovingAverageWorkspace,
) -> Surface {
    generator.generate_with(seed, workspace).unwrap()
}

/// `SAMPLES` samples walking along X by 0.4 Δx as a pad does, in the first
/// period (`wrapped` false) or through negative X and many periods.
#[inline(never)]
fn sample_walk(surface: &Surface, wrapped: bool) -> f64 {
    let step = 0.8e-6;
    let in_period = (surface.period_x() / step) as u32;
    let mut acc = 0.0;
    for k in 0..SAMPLES {
        let x = if wrapped {
            f64::from(k) * step * 37.0 - 1e-2
        } else {
            f64::from(k % in_period) * step
        };
        let s = surface.sample(black_box(x), black_box(3.1e-4 + 1e-7 * f64::from(k % 7)));
        acc += s.height + s.slope_x + s.slope_y;
    }
    acc
}

/// The baseline slider's three pads at disk X = x (model.md §10): pads 2
/// and 3 share their X.
fn pads(x: f64) -> [(f64, f64); 3] {
    [
        (x - 0.5e-3, 0.0),
        (x + 0.25e-3, 0.4e-3),
        (x + 0.25e-3, -0.4e-3),
    ]
}

/// `SAMPLES / 3` steps of the three pads, one `sample` each.
#[inline(never)]
fn pads_sample(surface: &Surface) -> f64 {
    let mut acc = 0.0;
    for k in 0..SAMPLES / 3 {
        for (x, y) in pads(black_box(f64::from(k % 8000) * 0.8e-6)) {
            let s = surface.sample(x, y);
            acc += s.height + s.slope_x + s.slope_y;
        }
    }
    acc
}

/// The same steps, one `sample_many` each.
#[inline(never)]
fn pads_sample_many(surface: &Surface) -> f64 {
    let mut acc = 0.0;
    let mut out = [Sample::default(); 3];
    for k in 0..SAMPLES / 3 {
        surface.sample_many(&pads(black_box(f64::from(k % 8000) * 0.8e-6)), &mut out);
        for s in &out {
            acc += s.height + s.slope_x + s.slope_y;
        }
    }
    acc
}

/// One sample, not inlined: its code alone, for reading the assembly.
#[inline(never)]
fn sample_one(surface: &Surface, x: f64, y: f64) -> Sample {
    surface.sample(x, y)
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_default();
    let generator = MovingAverage::default();
    match mode.as_str() {
        "generate-again" => {
            let mut workspace = MovingAverageWorkspace::new();
            black_box(generator.generate_with(6, &mut workspace).unwrap());
            black_box(generate_again(&generator, 7, &mut workspace));
        }
        "pads" => {
            let surface = generator.generate(7).unwrap();
            black_box(pads_sample(&surface));
            black_box(pads_sample_many(&surface));
        }
        "one" => {
            let surface = generator.generate(7).unwrap();
            black_box(sample_one(&surface, black_box(1e-4), black_box(3e-4)));
        }
        "time" => {
            // Best of 30 walks, ns a sample (wall clock: noisy on a shared machine).
            let surface = generator.generate(7).unwrap();
            for wrapped in [false, true] {
                let best = (0..30)
                    .map(|_| {
                        let t = Instant::now();
                        black_box(sample_walk(&surface, wrapped));
                        t.elapsed().as_secs_f64()
                    })
                    .fold(f64::INFINITY, f64::min);
                println!(
                    "wrapped {wrapped}: {:.2} ns a sample",
                    best * 1e9 / f64::from(SAMPLES)
                );
            }
        }
        "generate" => {
            black_box(generate_once(&generator, 7));
        }
        "generate-2" => {
            black_box(generate_on(&generator, 7, 2));
        }
        "sample" | "sample-wrapped" => {
            let surface = generator.generate(7).unwrap();
            black_box(sample_walk(&surface, mode == "sample-wrapped"));
        }
        _ => {
            let t = Instant::now();
            let surface = generate_once(&generator, 7);
            let generated = t.elapsed();
            let t = Instant::now();
            black_box(sample_walk(&surface, false));
            let sampled = t.elapsed();
            println!(
                "counts (smoke): generate {:.1} ms, {} samples {:.1} ms",
                generated.as_secs_f64() * 1e3,
                SAMPLES,
                sampled.as_secs_f64() * 1e3
            );
        }
    }
}
