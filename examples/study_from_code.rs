//! A parameter study driven from code: a grid of λ* over two rms values, each point
//! on three seeds, run in parallel into memory (no files), with a response of our own
//! beside the paper's two: the fraction of the statistics window that pad 1 spends
//! jumping (its meniscus bridge stretched above the film). Then each point's
//! distribution over its seeds, and the power-law fit of z1max per run and on the
//! points' medians.
//!
//!     cargo run --release --example study_from_code

use hdi::prelude::*;
use hdi::study::{
    Filter, MemorySink, RunResponse, fit_points, grid, paper_responses, points, regress,
    simulate_run, slider_study,
};

fn main() -> Result<(), hdi::Error> {
    // Short adaptive runs: 0.1 ms, statistics over the last 0.05 ms.
    let mut params = hdi::baseline();
    params.solver.policy = Policy::Adaptive;
    params.solver.duration = 1e-4;
    params.solver.settle_time = 5e-5;

    // 3 λ* × 2 σ × 3 seeds = 18 runs, in SI.
    let runs = grid(
        42,
        Factor::LambdaStar,
        &[4.0, 10.0, 40.0],
        Some((Factor::Rms, &[1e-9, 1.5e-9])),
        3,
    )?;

    // The paper's responses and one of ours.
    let mut responses = paper_responses();
    responses.push(RunResponse::new("jumping_fraction", |run| {
        run.summary.pads[0].regime_fractions[regime_index(Regime::Jumping)]
    }));

    let mut sink = MemorySink::default();
    let summary = slider_study(&params, &runs, &responses)?
        .threads(2)?
        .run(&mut sink, |spec| simulate_run(&params, spec, &responses))?;
    println!(
        "{} runs: {} ok, {} failed",
        summary.design_runs, summary.ok, summary.failed
    );

    // Each design point's three seeds: z1max as the random variable it is, and how
    // much of the window pad 1 spends jumping.
    let h = |v: &[f64; 8]| v[Factor::Thickness.index()];
    let z_points = points(&sink.records, "z1max", h);
    let j_points = points(&sink.records, "jumping_fraction", |_| 0.0);
    println!("\n  λ*  σ [nm]  z1max median [nm] (10 %–90 %)  P(z1max > h)  jumping, median");
    for (z, j) in z_points.iter().zip(&j_points) {
        println!(
            "{:4.0} {:6.2} {:12.3} ({:6.3}–{:6.3}) {:12.2} {:16.4}",
            z.values[Factor::LambdaStar.index()],
            z.values[Factor::Rms.index()] * 1e9,
            z.median * 1e9,
            z.q10 * 1e9,
            z.q90 * 1e9,
            z.above,
            j.median
        );
    }

    // Any recorded response can be fitted: z1max per run, as Table I does, and on the
    // medians of each point's seeds.
    let a =
        |f: &hdi::study::Regression, factor| f.coefficient(factor).map_or(f64::NAN, |c| c.value);
    let per_run = regress(&sink.records, "z1max", &Filter::default())?;
    println!(
        "\nz1max ~ σ^{:.2} λ*^{:.2}, per run: {} runs, R = {:.3}",
        a(&per_run, Factor::Rms),
        a(&per_run, Factor::LambdaStar),
        per_run.n,
        per_run.r
    );
    let per_point = fit_points(
        &z_points,
        "z1max",
        hdi::study::PointStatistic::Median,
        &Filter::default(),
    )?;
    println!(
        "z1max ~ σ^{:.2} λ*^{:.2}, per point median: {} points, R = {:.3}",
        a(&per_point, Factor::Rms),
        a(&per_point, Factor::LambdaStar),
        per_point.n,
        per_point.r
    );
    Ok(())
}
