//! Studies end to end with a cheap synthetic simulation: designs, seeds,
//! resuming, shards, failures, and the output files.

use hdi_study::{
    Baseline, Design, Factor, Filter, OneFactorPlot, Outcome, RUNS_CSV, Response, RunRecord,
    RunSpec, Shard, StudyError, TableOne, forget_failed, merge, plot_coefficients, plot_one_factor,
    read_runs, run_seed, run_study,
};
use std::path::Path;

const GRID: &str = r#"
[design]
kind = "grid"
seed = 11
factor = "lambda_star"
levels = [4, 10, 20, 80]
by = "rms"
by_levels = [0.5, 1, 2]
replicates = 2
"#;

const LHS: &str = r#"
[design]
kind = "lhs"
seed = 7
runs = 40
"#;

/// A stand-in for the simulation: z1max = 3 nm (σ/1 nm)^1.5 (λ*/10)^−1 (V/10)^0.5,
/// times a factor in [0.9, 1.1) from the run's seed (the surface's "luck").
fn synthetic(b: &Baseline) -> impl Fn(&RunSpec) -> Result<Outcome, String> + Sync + '_ {
    move |run| {
        let x = run.all_values(b);
        let luck = 0.9 + 0.2 * (run.seed >> 11) as f64 / (1u64 << 53) as f64;
        let z =
            3e-9 * (x[0] / 1e-9).powf(1.5) * (x[2] / 10.0).powi(-1) * (x[1] / 10.0).sqrt() * luck;
        Ok(Outcome {
            z1max: z,
            max_contact_pressure: 4e7
                * (x[Factor::SurfaceEnergy.index()] / 25e-3).powf(0.17)
                * luck.sqrt(),
            contact_fraction: 0.5,
            steps: run.index as u64,
            rhs_calls: 4 * run.index as u64,
        })
    }
}

fn design(toml: &str) -> Vec<RunSpec> {
    Design::from_toml_str(toml).unwrap().runs().unwrap()
}

/// The indexes in a runs.csv, in file order.
fn indexes_in_file(dir: &Path) -> Vec<usize> {
    let text = std::fs::read_to_string(dir.join(RUNS_CSV)).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect()
}

fn same(a: &[RunRecord], b: &[RunRecord]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!(x.same_run(y), "{x:?}\n{y:?}");
    }
}

#[test]
fn designs_are_reproducible_and_seeded_per_run() {
    for cfg in [GRID, LHS] {
        let (a, b) = (design(cfg), design(cfg));
        assert_eq!(a, b);
        let seed = Design::from_toml_str(cfg).unwrap().seed();
        assert!(
            a.iter()
                .enumerate()
                .all(|(i, r)| r.index == i && r.seed == run_seed(seed, i))
        );
    }
    assert_eq!(design(GRID).len(), 4 * 3 * 2);
    // Another sampling seed moves the points, not the surface seeds.
    let other = design(&format!("{LHS}sample_seed = 8\n"));
    let lhs = design(LHS);
    assert_ne!(other[0].values, lhs[0].values);
    assert_eq!(other[0].seed, lhs[0].seed);
    // The LHS stays in model.md §10's ranges.
    for r in &lhs {
        for &(f, v) in &r.values {
            let (lo, hi) = f.range();
            assert!((lo..=hi).contains(&v), "{f} = {v}");
        }
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let b = Baseline::model();
    let runs = design(GRID);
    let one = tempfile::tempdir().unwrap();
    let two = tempfile::tempdir().unwrap();
    let s1 = run_study(
        &runs,
        one.path(),
        Shard::ALL,
        Some(1),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    let s2 = run_study(
        &runs,
        two.path(),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    same(&s1.records, &s2.records);
    // And the finished file is sorted by index.
    assert_eq!(
        indexes_in_file(two.path()),
        (0..runs.len()).collect::<Vec<_>>()
    );
}

#[test]
fn a_killed_study_resumes_and_ends_with_every_run_once() {
    let b = Baseline::model();
    let runs = design(GRID);
    let dir = tempfile::tempdir().unwrap();
    // The "kill": only the first 10 runs got done...
    let first = run_study(
        &runs[..10],
        dir.path(),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    assert_eq!(first.ran, 10);
    // ...and run 10 was half-written when the process died.
    let mut text = std::fs::read_to_string(dir.path().join(RUNS_CSV)).unwrap();
    text.push_str(&format!("10,{},0.0000000005,1", runs[10].seed));
    std::fs::write(dir.path().join(RUNS_CSV), text).unwrap();

    let calls = std::sync::atomic::AtomicUsize::new(0);
    let f = synthetic(&b);
    let second = run_study(&runs, dir.path(), Shard::ALL, Some(2), &(), &b, |r| {
        calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        f(r)
    })
    .unwrap();
    assert_eq!(
        (second.skipped, second.ran, second.ok),
        (10, runs.len() - 10, runs.len())
    );
    assert_eq!(calls.into_inner(), runs.len() - 10);
    assert_eq!(
        indexes_in_file(dir.path()),
        (0..runs.len()).collect::<Vec<_>>()
    );

    // A third call has nothing to do.
    let third = run_study(&runs, dir.path(), Shard::ALL, None, &(), &b, |_| {
        Err("must not run".into())
    })
    .unwrap();
    assert_eq!((third.ran, third.failed), (0, 0));

    // The same study in one go gives the same records.
    let fresh = tempfile::tempdir().unwrap();
    let whole = run_study(
        &runs,
        fresh.path(),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    same(&whole.records, &third.records);
}

#[test]
fn shards_merged_equal_the_unsharded_study() {
    let b = Baseline::model();
    let runs = design(LHS);
    let whole_dir = tempfile::tempdir().unwrap();
    let whole = run_study(
        &runs,
        whole_dir.path(),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    let root = tempfile::tempdir().unwrap();
    let mut dirs = Vec::new();
    for k in 0..3 {
        let d = root.path().join(format!("shard{k}"));
        let s = run_study(
            &runs,
            &d,
            Shard::new(k, 3).unwrap(),
            Some(1),
            &(),
            &b,
            synthetic(&b),
        )
        .unwrap();
        assert!(s.records.iter().all(|r| r.index % 3 == k));
        assert_eq!(s.shard_runs, (0..runs.len()).filter(|i| i % 3 == k).count());
        dirs.push(d);
    }
    // A shard given twice is harmless: identical rows are kept once.
    dirs.push(dirs[0].clone());
    let out = root.path().join("merged");
    let merged = merge(&dirs, &out).unwrap();
    same(&merged, &whole.records);
    same(&read_runs(&out.join(RUNS_CSV)).unwrap(), &whole.records);

    // A shard that disagrees about a run is rejected, naming the run.
    let other = root.path().join("other");
    let mut changed = read_runs(&dirs[1].join(RUNS_CSV)).unwrap();
    if let Ok(o) = &mut changed[0].result {
        o.z1max *= 2.0;
    }
    std::fs::create_dir_all(&other).unwrap();
    hdi_study::write_runs(&other.join(RUNS_CSV), &changed).unwrap();
    let e = merge(&[dirs[1].clone(), other], &out).unwrap_err();
    assert!(matches!(e, StudyError::Conflict { index: 1, .. }), "{e}");
}

#[test]
fn failed_runs_are_recorded_skipped_and_can_be_retried() {
    let b = Baseline::model();
    let runs = design(GRID);
    let dir = tempfile::tempdir().unwrap();
    let f = synthetic(&b);
    let flaky = |r: &RunSpec| match r.index {
        3 => Err("chattering: step below 1e-15 s at t = 2.1e-4 s".to_string()),
        5 => panic!("pad 2 fell through the disk"),
        _ => f(r),
    };
    let s = run_study(&runs, dir.path(), Shard::ALL, Some(2), &(), &b, flaky).unwrap();
    assert_eq!((s.ok, s.failed), (runs.len() - 2, 2));
    let rec = read_runs(&dir.path().join(RUNS_CSV)).unwrap();
    assert_eq!(
        rec[3].result,
        Err("chattering: step below 1e-15 s at t = 2.1e-4 s".to_string())
    );
    assert_eq!(
        rec[5].result,
        Err("panicked: pad 2 fell through the disk".to_string())
    );
    // The failed runs keep their inputs in the file.
    assert_eq!(
        rec[5].values.map(f64::to_bits),
        runs[5].all_values(&b).map(f64::to_bits)
    );

    // A rerun keeps them as they are...
    let again = run_study(
        &runs,
        dir.path(),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    assert_eq!((again.ran, again.failed), (0, 2));
    // ...unless they are forgotten first.
    assert_eq!(forget_failed(dir.path()).unwrap(), 2);
    let retry = run_study(
        &runs,
        dir.path(),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    assert_eq!((retry.ran, retry.ok, retry.failed), (2, runs.len(), 0));
}

#[test]
fn another_designs_directory_is_refused() {
    let b = Baseline::model();
    let dir = tempfile::tempdir().unwrap();
    run_study(
        &design(GRID),
        dir.path(),
        Shard::ALL,
        Some(1),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    let other = design(&GRID.replace("seed = 11", "seed = 12"));
    let e = run_study(
        &other,
        dir.path(),
        Shard::ALL,
        Some(1),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap_err();
    assert!(
        matches!(e, StudyError::Conflict { index: 0, ref message, .. } if message.contains("seed")),
        "{e}"
    );
    // A different baseline is another design too.
    let heavy = Baseline::from_fn(|f| {
        if f == Factor::Mass {
            3e-6
        } else {
            f.baseline()
        }
    })
    .unwrap();
    let e = run_study(
        &design(GRID),
        dir.path(),
        Shard::ALL,
        Some(1),
        &(),
        &heavy,
        synthetic(&heavy),
    )
    .unwrap_err();
    assert!(
        matches!(e, StudyError::Conflict { ref message, .. } if message.contains("mass")),
        "{e}"
    );
}

#[test]
fn outputs_are_written() {
    let b = Baseline::model();
    let dir = tempfile::tempdir().unwrap();
    let lhs = run_study(
        &design(LHS),
        &dir.path().join("lhs"),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    let table = TableOne::fit(&lhs.records, &Filter::default()).unwrap();
    // The synthetic law's exponents, within the "luck" factor's scatter.
    let rms = table.z1max.coefficient(Factor::Rms).unwrap();
    assert!(
        (rms.value - 1.5).abs() < 3.0 * rms.std_error + 0.05,
        "{rms:?}"
    );
    let json = dir.path().join("regression.json");
    table.write_json(&json).unwrap();
    let back: TableOne = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(back.z1max.n, table.z1max.n);
    let md = dir.path().join("regression.md");
    table.write_markdown(&md).unwrap();
    let md = std::fs::read_to_string(md).unwrap();
    assert!(
        md.contains("| 1 | RMS value (σ) | 1.5") && md.contains("| 0.94 | 0.97 |"),
        "{md}"
    );
    let svg = dir.path().join("coefficients.svg");
    plot_coefficients(&svg, &table).unwrap();
    let grid = run_study(
        &design(GRID),
        &dir.path().join("grid"),
        Shard::ALL,
        Some(2),
        &(),
        &b,
        synthetic(&b),
    )
    .unwrap();
    let fig = dir.path().join("fig8.svg");
    let spec = OneFactorPlot {
        x: Factor::LambdaStar,
        by: Some(Factor::Rms),
        response: Response::Z1max,
        title: "Max bouncing height against λ* for several σ (paper Fig. 8)".into(),
    };
    plot_one_factor(&fig, &grid.records, &spec).unwrap();
    // Complete contact (z1max ≤ 0) and a failed run: a linear y axis, and the
    // caption counts the failure.
    let mut mixed = grid.records.clone();
    for r in mixed.iter_mut().filter(|r| r.value(Factor::Rms) < 0.6e-9) {
        if let Ok(o) = &mut r.result {
            o.z1max = -0.0135e-9 * (1.0 + r.index as f64 / 10.0);
        }
    }
    mixed[0].result = Err("chattering".into());
    let fig9 = dir.path().join("fig9.svg");
    plot_one_factor(&fig9, &mixed, &OneFactorPlot { by: None, ..spec }).unwrap();
    let text = std::fs::read_to_string(&fig9).unwrap();
    assert!(text.contains("linear scale") && text.contains("1 failed run left out"));
    for path in [svg, fig, fig9] {
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.starts_with("<svg") && text.contains("<text"),
            "{}",
            path.display()
        );
    }
    // Leave copies for a person to look at when asked to.
    if let Ok(out) = std::env::var("HDI_STUDY_PLOTS") {
        for name in ["coefficients.svg", "fig8.svg", "fig9.svg", "regression.md"] {
            std::fs::copy(dir.path().join(name), Path::new(&out).join(name)).unwrap();
        }
    }
}
