//! Generating a random moving-average surface of the paper's baseline size
//! (4096 × 512, λ* = 10, σ = 1 nm): target under 100 ms (issue 17).
//!
//! "workspace reused" is what a study thread pays for each further surface
//! of one size and correlation length: the FFT plans, the filter √S and the
//! work arrays come from the previous call (`MovingAverage::generate_with`).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_surface::{MovingAverage, MovingAverageWorkspace};

fn generate(c: &mut Criterion) {
    let mut group = c.benchmark_group("generate");
    group.sample_size(10);
    let generator = MovingAverage::default();
    let size = format!("{}x{}", generator.nx, generator.ny);
    group.bench_function(format!("MovingAverage::generate {size}"), |b| {
        b.iter(|| black_box(generator.generate(black_box(7)).unwrap()));
    });
    let mut workspace = MovingAverageWorkspace::new();
    let mut seed = 0;
    group.bench_function(
        format!("MovingAverage::generate_with {size} workspace reused"),
        |b| {
            b.iter(|| {
                seed += 1;
                black_box(
                    generator
                        .generate_with(black_box(seed), &mut workspace)
                        .unwrap(),
                )
            });
        },
    );
    group.finish();
}

criterion_group!(benches, generate);
criterion_main!(benches);
