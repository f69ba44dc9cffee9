//! Benches of the study's own work: the regression fit and the Latin hypercube.

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_study::{Factor, Response, fit_power_law, latin_hypercube};
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let ranges: Vec<(Factor, (f64, f64))> = Factor::ALL.iter().map(|&f| (f, f.range())).collect();
    c.bench_function("latin_hypercube 200", |b| {
        b.iter(|| latin_hypercube(black_box(7), 200, &ranges, 11).unwrap());
    });
    let baseline = hdi_study::Baseline::model();
    let samples: Vec<([f64; 8], f64)> = latin_hypercube(7, 200, &ranges, 11)
        .unwrap()
        .iter()
        .map(|r| {
            let x = r.all_values(&baseline);
            (x, x[0] * x[1].sqrt() / x[2])
        })
        .collect();
    c.bench_function("fit_power_law 200", |b| {
        b.iter(|| fit_power_law(black_box(&samples), Response::Z1max.name()).unwrap());
    });
}

criterion_group!(group, benches);
criterion_main!(group);
