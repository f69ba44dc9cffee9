//! One interpolated sample with gradient (the slider's hot path, 12 calls a
//! step): target under 30 ns (issue 3).
//!
//! Points walk along X as a pad does (0.4 Δx a call). "first period" keeps
//! them in [0, Lx), as on a disk sized for the run (model.md §4: at least
//! V·T + a long); "wrapped" sends them through negative X and many periods,
//! the slow path of the modulo.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_surface::{HeightField, Interpolation, MovingAverage, Surface};

fn walk(c: &mut Criterion, id: &str, surface: &Surface, wrapped: bool) {
    let step = 0.8e-6;
    let cells_in_period = (surface.period_x() / step) as u32;
    let mut k = 0u32;
    c.bench_function(id, |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let x = if wrapped {
                f64::from(k) * step - 1e-4
            } else {
                f64::from(k % cells_in_period) * step
            };
            black_box(surface.sample(black_box(x), black_box(3.1e-4)))
        });
    });
}

fn sample(c: &mut Criterion) {
    let surface = MovingAverage::default().generate(7).unwrap();
    let size = format!("{}x{}", surface.nx(), surface.ny());
    walk(
        c,
        &format!("Surface::sample {size} first period"),
        &surface,
        false,
    );
    walk(
        c,
        &format!("Surface::sample {size} wrapped"),
        &surface,
        true,
    );
    let bilinear = surface.with_interpolation(Interpolation::Bilinear);
    walk(
        c,
        &format!("Surface::sample bilinear {size} first period"),
        &bilinear,
        false,
    );
}

criterion_group!(benches, sample);
criterion_main!(benches);
