//! One Fig. 7 run (λ* = 10, the baseline) under each step policy, the surface built beforehand: the adaptive policy over the baseline 0.8 ms, the paper's fixed steps over a 20 µs window (its full run takes tens of seconds: `docs/performance.md` extrapolates from the window and times one full run).
//!
//! Run: `cargo bench -p hdi-suite --bench fig7_run -- --warm-up-time 1 --measurement-time 10`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_slider::{Params, Policy, Simulation};

fn fig7(policy: Policy, duration: f64) -> Simulation {
    let mut p = Params::paper_baseline();
    p.surface.lambda_star = 10.0;
    p.solver.policy = policy;
    p.solver.duration = duration;
    p.solver.settle_time = p.solver.settle_time.min(0.5 * duration);
    // The surface of the baseline 0.8 ms run in both, so that the window walks the
    // same disk as the start of the full run.
    p.surface.nx = Some(4800);
    p.surface.ny = Some(500);
    Simulation::new(p).unwrap()
}

fn runs(c: &mut Criterion) {
    let mut g = c.benchmark_group("fig7");
    // Each run takes 0.05–0.5 s: ten samples.
    g.sample_size(10);
    let adaptive = fig7(Policy::Adaptive, 0.8e-3);
    g.bench_function("run adaptive 0.8ms", |b| {
        b.iter(|| black_box(&adaptive).run().unwrap())
    });
    let paper = fig7(Policy::Paper, 20e-6);
    g.bench_function("run paper 20us", |b| {
        b.iter(|| black_box(&paper).run().unwrap())
    });
    // The adaptive policy over the same 20 µs window, for the ratio on equal time.
    let adaptive_window = fig7(Policy::Adaptive, 20e-6);
    g.bench_function("run adaptive 20us", |b| {
        b.iter(|| black_box(&adaptive_window).run().unwrap())
    });
    g.finish();
}

criterion_group!(benches, runs);
criterion_main!(benches);
