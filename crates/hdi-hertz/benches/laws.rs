//! Cost of one evaluation of each Hertz law at the paper's baseline pad.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_hertz::{Hertz, Material};

fn laws(c: &mut Criterion) {
    let pad = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, 5e-3).unwrap();
    let w = 1.904e-3; // W [N], the paper's static pad load
    let delta = pad.indentation(w);
    c.bench_function("contact_radius 1", |b| {
        b.iter(|| black_box(&pad).contact_radius(black_box(w)))
    });
    c.bench_function("indentation 1", |b| {
        b.iter(|| black_box(&pad).indentation(black_box(w)))
    });
    c.bench_function("secant_stiffness 1", |b| {
        b.iter(|| black_box(&pad).secant_stiffness(black_box(w)))
    });
    c.bench_function("tangent_stiffness 1", |b| {
        b.iter(|| black_box(&pad).tangent_stiffness(black_box(w)))
    });
    c.bench_function("load 1", |b| {
        b.iter(|| black_box(&pad).load(black_box(delta)))
    });
    c.bench_function("mean_pressure 1", |b| {
        b.iter(|| black_box(&pad).mean_pressure(black_box(w)))
    });
    c.bench_function("at_load 1", |b| {
        b.iter(|| black_box(&pad).at_load(black_box(w)))
    });
}

criterion_group!(benches, laws);
criterion_main!(benches);
