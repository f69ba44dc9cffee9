//! One interpolated sample with gradient (the slider's hot path, 12 calls a
//! step): target under 12 ns (issue 17).
//!
//! Points walk along X as a pad does (0.4 Δx a call). "first period" keeps
//! them in [0, Lx), as on a disk sized for the run (model.md §4: at least
//! V·T + a long); "wrapped" sends them through negative X and many periods,
//! the slow path of the modulo.
//!
//! Two harnesses. The plain ids hand the whole `Sample` to `black_box` by
//! value, as criterion's `iter` does with a return value: the copy reloads
//! 16 bytes that were stored as 8 + 16, a store-forwarding stall that costs
//! some 5 ns of each figure and that no caller pays (the slider reads the
//! three fields in registers). The ids ending in "fields" pass each field to
//! `black_box` instead, which costs three stores and no reload.
//!
//! "three pads" samples the baseline slider's three pads at once, pads 2 and
//! 3 at the same X: three `sample` calls against one `sample_many`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_surface::{HeightField, Interpolation, MovingAverage, Sample, Surface};

/// Step of the walk along X \[m\].
const STEP: f64 = 0.8e-6;

/// Steps of the walk in a period of `surface`.
fn steps_in_period(surface: &Surface) -> u32 {
    (surface.period_x() / STEP) as u32
}

/// The X of the k-th point of a walk \[m\].
#[inline(always)]
fn walk_x(k: u32, steps_in_period: u32, wrapped: bool) -> f64 {
    if wrapped {
        f64::from(k) * STEP - 1e-4
    } else {
        f64::from(k % steps_in_period) * STEP
    }
}

fn walk(c: &mut Criterion, id: &str, surface: &Surface, wrapped: bool) {
    let steps = steps_in_period(surface);
    let mut k = 0u32;
    c.bench_function(id, |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let x = walk_x(k, steps, wrapped);
            black_box(surface.sample(black_box(x), black_box(3.1e-4)))
        });
    });
}

fn walk_fields(c: &mut Criterion, id: &str, surface: &Surface, wrapped: bool) {
    let steps = steps_in_period(surface);
    let mut k = 0u32;
    c.bench_function(id, |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let x = walk_x(k, steps, wrapped);
            let s = surface.sample(black_box(x), black_box(3.1e-4));
            black_box(s.height);
            black_box(s.slope_x);
            black_box(s.slope_y);
        });
    });
}

/// The baseline slider's pads (model.md §10) at disk X = x + pad offset.
fn pads(x: f64) -> [(f64, f64); 3] {
    [
        (x - 0.5e-3, 0.0),
        (x + 0.25e-3, 0.4e-3),
        (x + 0.25e-3, -0.4e-3),
    ]
}

fn three_pads(c: &mut Criterion, size: &str, surface: &Surface) {
    let steps = steps_in_period(surface);
    let mut k = 0u32;
    c.bench_function(&format!("three pads {size}, 3 x sample"), |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let points = pads(walk_x(k, steps, false));
            for &(x, y) in &points {
                let s = surface.sample(black_box(x), black_box(y));
                black_box(s.height);
                black_box(s.slope_x);
                black_box(s.slope_y);
            }
        });
    });
    let mut k = 0u32;
    c.bench_function(&format!("three pads {size}, sample_many"), |b| {
        let mut out = [Sample::default(); 3];
        b.iter(|| {
            k = k.wrapping_add(1);
            let points = black_box(pads(walk_x(k, steps, false)));
            surface.sample_many(&points, &mut out);
            black_box(&out);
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
    walk_fields(
        c,
        &format!("Surface::sample {size} first period fields"),
        &surface,
        false,
    );
    walk_fields(
        c,
        &format!("Surface::sample {size} wrapped fields"),
        &surface,
        true,
    );
    three_pads(c, &size, &surface);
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
