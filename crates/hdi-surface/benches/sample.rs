//! One interpolated sample with gradient (the slider's hot path, 12 calls a
//! step): target under 30 ns (issue 3).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_surface::{HeightField, Interpolation, MovingAverage};

fn sample(c: &mut Criterion) {
    let surface = MovingAverage::default().generate(7).unwrap();
    let size = format!("{}x{}", surface.nx(), surface.ny());
    // Points that walk along X as a pad does (V Δt ≈ 0.4 Δx per step) and
    // wrap around the period, so the stencil is not always in L1 cache.
    let step = 0.8e-6;
    let mut k = 0u32;
    c.bench_function(&format!("Surface::sample {size}"), |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let x = f64::from(k) * step - 1e-4;
            black_box(surface.sample(black_box(x), black_box(3.1e-4)))
        });
    });
    let bilinear = surface.clone().with_interpolation(Interpolation::Bilinear);
    c.bench_function(&format!("Surface::sample bilinear {size}"), |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let x = f64::from(k) * step - 1e-4;
            black_box(bilinear.sample(black_box(x), black_box(3.1e-4)))
        });
    });
}

criterion_group!(benches, sample);
criterion_main!(benches);
