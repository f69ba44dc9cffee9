//! Measurements behind `docs/performance.md` (issue 9): profiles, the tolerance
//! sweep and its plot, the cell-landing sweep, and how run time grows with the
//! duration and the surface size.
//!
//! Every test here is `#[ignore]`d: they are measurements, not checks (speed is
//! never asserted), and some take minutes. Run one with its output:
//!
//! ```text
//! cargo test --release -p hdi-suite --test performance_sweep -- --ignored --nocapture --test-threads=1 tolerance_sweep
//! ```
//!
//! `tolerance_sweep` writes `docs/performance.svg`. For instruction counts, run the
//! test binary under callgrind, e.g.
//! `valgrind --tool=callgrind target/release/deps/performance_sweep-* --ignored --exact profile_adaptive`.

use std::time::Instant;

use hdi_slider::{Params, Policy, Run, Simulation};

/// The λ* = 10 case of Fig. 7 as `tests/policy.rs` runs it: 0.2 ms, statistics over
/// the last 0.1 ms.
fn fig7_short(policy: Policy) -> Params {
    let mut p = Params::paper_baseline();
    p.surface.lambda_star = 10.0;
    p.solver.duration = 0.2e-3;
    p.solver.settle_time = 0.1e-3;
    p.solver.policy = policy;
    p
}

fn report(name: &str, r: &Run, seconds: f64) {
    let w = &r.summary.work;
    println!(
        "{name}: z1max = {:.6e} m (bits {:#018x}), steps {}, rejected {}, rhs {}, events {}, refinements {}, run {:.3} s",
        r.summary.z1max,
        r.summary.z1max.to_bits(),
        w.steps,
        w.rejected,
        w.rhs_calls,
        w.events,
        w.refinements,
        seconds
    );
}

fn timed_run(name: &str, p: Params) -> Run {
    let sim = Simulation::new(p).unwrap();
    let t = Instant::now();
    let r = sim.run().unwrap();
    report(name, &r, t.elapsed().as_secs_f64());
    r
}

/// One adaptive run of the λ* = 10 case over 0.2 ms: the profile's subject.
#[test]
#[ignore = "measurement: run by hand (see the file's docs)"]
fn profile_adaptive() {
    timed_run("adaptive 0.2 ms", fig7_short(Policy::Adaptive));
}

/// The paper policy over the first 20 µs of the same case (its full 0.2 ms run takes
/// seconds natively and far longer under callgrind).
#[test]
#[ignore = "measurement: run by hand (see the file's docs)"]
fn profile_paper() {
    let mut p = fig7_short(Policy::Paper);
    p.solver.duration = 20e-6;
    p.solver.settle_time = 0.0;
    timed_run("paper 20 µs", p);
}

/// The adaptive tolerances scaled together from the defaults (rtol 1e-11 with
/// 1e-18 m and 1e-12 m/s): rtol and both absolute tolerances by the same factor.
fn with_rtol(mut p: Params, rtol: f64) -> Params {
    let d = Params::paper_baseline().solver;
    let f = rtol / d.rtol;
    p.solver.policy = Policy::Adaptive;
    p.solver.rtol = rtol;
    p.solver.atol_position = d.atol_position * f;
    p.solver.atol_velocity = d.atol_velocity * f;
    p
}

/// The paper's three fixed steps (1e-9, 1e-10, 2e-12 s) scaled by `factor`.
fn with_step_factor(mut p: Params, factor: f64) -> Params {
    let d = Params::paper_baseline().solver;
    p.solver.policy = Policy::Paper;
    p.solver.step_flying = d.step_flying * factor;
    p.solver.step_contact = d.step_contact * factor;
    p.solver.step_jumping = d.step_jumping * factor;
    p
}

/// Pad 1's regimes, in order.
fn pad1_sequence(r: &Run) -> Vec<hdi_slider::Regime> {
    r.regime_changes
        .iter()
        .filter(|t| t.pad.number() == 1)
        .map(|t| t.to)
        .collect()
}

/// One point of a sweep: its label, work, z1max and the state at the end.
struct Point {
    label: String,
    rhs: u64,
    steps: u64,
    rejected: u64,
    z1max: f64,
    gap_end: f64,
    seconds: f64,
    sequence: Vec<hdi_slider::Regime>,
}

fn point(label: String, p: Params) -> Point {
    let sim = Simulation::new(p).unwrap();
    let t = Instant::now();
    let r = sim.run().unwrap();
    let seconds = t.elapsed().as_secs_f64();
    Point {
        label,
        rhs: r.summary.work.rhs_calls,
        steps: r.summary.work.steps,
        rejected: r.summary.work.rejected,
        z1max: r.summary.z1max,
        gap_end: *r.trajectory.gap[0].last().unwrap(),
        seconds,
        sequence: pad1_sequence(&r),
    }
}

fn table(points: &[Point], reference: &Point) {
    println!(
        "| run | rhs calls | steps (rejected) | z1max [nm] | z1max error [nm] | pad-1 gap at T, error [nm] | pad-1 regimes as ref. | wall [s] |"
    );
    println!("|---|---:|---:|---:|---:|---:|:---:|---:|");
    for q in points {
        println!(
            "| {} | {} | {} ({}) | {:.6} | {:.2e} | {:.2e} | {} | {:.2} |",
            q.label,
            q.rhs,
            q.steps,
            q.rejected,
            q.z1max * 1e9,
            (q.z1max - reference.z1max).abs() * 1e9,
            (q.gap_end - reference.gap_end).abs() * 1e9,
            if q.sequence == reference.sequence {
                "yes"
            } else {
                "no"
            },
            q.seconds
        );
    }
}

/// The rtols of the sweeps, 1e-6 … 1e-12.
const RTOLS: [f64; 7] = [1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12];
/// The reference's rtol: ten times tighter than the tightest of the sweep.
const RTOL_REF: f64 = 1e-13;

/// z1max error against work for both policies on the λ* = 10 case over 0.2 ms, the
/// table of `docs/performance.md` and the plot `docs/performance.svg`.
///
/// The reference is the adaptive policy at rtol = 1e-13 (and atol alike): its error
/// estimate is controlled, ten times below the sweep's tightest; the paper policy
/// at a third of its steps is printed beside it as an independent check.
#[test]
#[ignore = "measurement: some two minutes; writes docs/performance.svg"]
fn tolerance_sweep() {
    let base = fig7_short(Policy::Adaptive);
    let reference = point(
        "reference: adaptive rtol 1e-13".into(),
        with_rtol(base.clone(), RTOL_REF),
    );
    let adaptive: Vec<Point> = RTOLS
        .iter()
        .map(|&r| point(format!("adaptive rtol {r:.0e}"), with_rtol(base.clone(), r)))
        .collect();
    let paper: Vec<Point> = [10.0, 3.0, 1.0, 0.3]
        .iter()
        .map(|&f| {
            point(
                format!("paper steps x{f}"),
                with_step_factor(base.clone(), f),
            )
        })
        .collect();
    let mut all: Vec<Point> = Vec::new();
    all.extend(paper);
    all.extend(adaptive);
    all.push(reference);
    let reference = all.last().unwrap();
    table(&all, reference);
    plot(&all, reference);
}

/// Log-log z1max error [nm] against rhs calls, one line per policy.
fn plot(points: &[Point], reference: &Point) {
    use plotters::prelude::*;
    const FONT: &str = "sans-serif";
    // Errors below this [nm] are drawn on the floor: a z1max agreeing to the last
    // bits has no logarithm.
    const FLOOR: f64 = 1e-9;
    let series = |prefix: &str| -> Vec<(f64, f64)> {
        points
            .iter()
            .filter(|q| q.label.starts_with(prefix))
            .map(|q| {
                (
                    q.rhs as f64,
                    ((q.z1max - reference.z1max).abs() * 1e9).max(FLOOR),
                )
            })
            .collect()
    };
    let (paper, adaptive) = (series("paper"), series("adaptive"));
    let xs = paper.iter().chain(&adaptive).map(|p| p.0);
    let ys = paper.iter().chain(&adaptive).map(|p| p.1);
    let (x0, x1) = xs.fold((f64::INFINITY, 0.0_f64), |(a, b), x| (a.min(x), b.max(x)));
    let (y0, y1) = ys.fold((f64::INFINITY, 0.0_f64), |(a, b), y| (a.min(y), b.max(y)));
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/performance.svg");
    let root = SVGBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).unwrap();
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "z1max error against work, λ* = 10, 0.2 ms (reference: adaptive, rtol 1e-13)",
            (FONT, 20),
        )
        .margin(14)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (x0 / 2.0..x1 * 2.0).log_scale(),
            (y0 / 3.0..y1 * 3.0).log_scale(),
        )
        .unwrap();
    chart
        .configure_mesh()
        .x_desc("right-hand-side evaluations")
        .y_desc("|z1max − z1max,ref| [nm]")
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .unwrap();
    for (name, data, color) in [
        (
            "paper: fixed steps ×10, ×3, ×1, ×0.3",
            &paper,
            RGBColor(200, 60, 40),
        ),
        (
            "adaptive: rtol 1e-6 … 1e-12",
            &adaptive,
            RGBColor(40, 90, 200),
        ),
    ] {
        chart
            .draw_series(LineSeries::new(data.iter().copied(), color.stroke_width(2)))
            .unwrap()
            .label(name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2)));
        chart
            .draw_series(data.iter().map(|&p| Circle::new(p, 4, color.filled())))
            .unwrap();
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .unwrap();
    root.present().unwrap();
    println!("wrote {path}");
}

/// Landing steps on the grid's cell edges or not, over the same rtols, on the λ* = 10
/// case (0.2 ms): work against the error of z1max and of pad 1's gap at the end.
///
/// The reference is the adaptive policy at rtol = 1e-13 with landing (printed with
/// the landing-free run at the same rtol, whose agreement bounds the reference's
/// own error).
#[test]
#[ignore = "measurement: about a minute"]
fn cell_landing_sweep() {
    let base = fig7_short(Policy::Adaptive);
    let mut all = Vec::new();
    for land in [true, false] {
        for &r in RTOLS.iter().chain(&[RTOL_REF]) {
            let mut p = with_rtol(base.clone(), r);
            p.solver.land_on_cells = land;
            all.push(point(format!("land {land}, rtol {r:.0e}"), p));
        }
    }
    let reference = &all[RTOLS.len()];
    table(&all, reference);
}

/// The full Fig. 7 run (λ* = 10, 0.8 ms) under each policy: wall time, work.
#[test]
#[ignore = "measurement: the paper policy's run takes up to a minute"]
fn fig7_runs() {
    for policy in [Policy::Adaptive, Policy::Paper] {
        let mut p = Params::paper_baseline();
        p.surface.lambda_star = 10.0;
        p.solver.policy = policy;
        let t = Instant::now();
        let sim = Simulation::new(p).unwrap();
        let gen_s = t.elapsed().as_secs_f64();
        println!("surface generation {gen_s:.3} s");
        let t = Instant::now();
        let r = sim.run().unwrap();
        report(&format!("{policy:?} 0.8 ms"), &r, t.elapsed().as_secs_f64());
    }
}

/// Run time against the simulated duration (0.2 … 1.6 ms, the grid sized from it)
/// and against the surface size: grids forced larger through `surface.nx/ny` (a new
/// surface each), and the baseline grid tiled 2 × 2 and 4 × 4 (the same interpolant,
/// so the same run bit for bit over a larger array).
#[test]
#[ignore = "measurement: about a minute"]
fn scaling() {
    println!(
        "| duration [ms] | grid | generation [s] | run [s] | rhs calls | steps | run per rhs [ns] |"
    );
    println!("|---:|---|---:|---:|---:|---:|---:|");
    let line = |label: &str, p: Params| {
        let t = Instant::now();
        let sim = Simulation::new(p.clone()).unwrap();
        let gen_s = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let r = sim.run().unwrap();
        let run_s = t.elapsed().as_secs_f64();
        let w = &r.summary.work;
        println!(
            "| {:.1} | {label} {:?} | {gen_s:.3} | {run_s:.3} | {} | {} | {:.0} |",
            p.solver.duration * 1e3,
            r.summary.grid.unwrap(),
            w.rhs_calls,
            w.steps,
            run_s * 1e9 / w.rhs_calls as f64
        );
        sim
    };
    let adaptive = |duration: f64| {
        let mut p = Params::paper_baseline();
        p.surface.lambda_star = 10.0;
        p.solver.policy = Policy::Adaptive;
        p.solver.duration = duration;
        p.solver.settle_time = 0.3e-3f64.min(0.5 * duration);
        p
    };
    for d in [0.2e-3, 0.4e-3, 0.8e-3, 1.6e-3] {
        line("auto", adaptive(d));
    }
    for (nx, ny) in [(9600, 500), (9600, 1000), (19200, 2000)] {
        let mut p = adaptive(0.8e-3);
        p.surface.nx = Some(nx);
        p.surface.ny = Some(ny);
        line("forced", p);
    }
    let sim = Simulation::new(adaptive(0.8e-3)).unwrap();
    let hdi_slider::Disk::Grid(s) = sim.disk() else {
        unreachable!("a random disk is a grid")
    };
    for tiles in [1usize, 2, 4] {
        let (nx, ny) = (s.nx(), s.ny());
        let h = s.heights();
        let mut tiled = Vec::with_capacity(nx * ny * tiles * tiles);
        for j in 0..ny * tiles {
            for _ in 0..tiles {
                tiled.extend_from_slice(&h[(j % ny) * nx..(j % ny + 1) * nx]);
            }
        }
        let grid =
            hdi_surface::Surface::from_heights(nx * tiles, ny * tiles, s.dx(), s.dy(), tiled)
                .unwrap();
        let sim =
            Simulation::with_disk(sim.params().clone(), hdi_slider::Disk::Grid(grid)).unwrap();
        let t = Instant::now();
        let r = sim.run().unwrap();
        let run_s = t.elapsed().as_secs_f64();
        println!(
            "| 0.8 | tiled {tiles}x{tiles} ({}, {}) | – | {run_s:.3} | {} | {} | {:.0} | z1max bits {:#018x}",
            nx * tiles,
            ny * tiles,
            r.summary.work.rhs_calls,
            r.summary.work.steps,
            run_s * 1e9 / r.summary.work.rhs_calls as f64,
            r.summary.z1max.to_bits()
        );
    }
}

/// One baseline run of the adaptive policy (λ* = 10, 0.8 ms), for the peak memory
/// under `/usr/bin/time -v`.
#[test]
#[ignore = "measurement: run under /usr/bin/time -v"]
fn one_run() {
    let mut p = Params::paper_baseline();
    p.solver.policy = Policy::Adaptive;
    timed_run("adaptive 0.8 ms", p);
}
