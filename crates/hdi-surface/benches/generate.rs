//! Generating a random moving-average surface of the paper's baseline size
//! (4096 × 512, λ* = 10, σ = 1 nm): target under 0.5 s (issue 3).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_surface::MovingAverage;

fn generate(c: &mut Criterion) {
    let mut group = c.benchmark_group("generate");
    group.sample_size(10);
    let generator = MovingAverage::default();
    group.bench_function(
        format!("MovingAverage::generate {}x{}", generator.nx, generator.ny),
        |b| {
            b.iter(|| black_box(generator.generate(black_box(7)).unwrap()));
        },
    );
    group.finish();
}

criterion_group!(benches, generate);
criterion_main!(benches);
