//! Studies end to end with a cheap synthetic simulation: designs, seeds, resuming,
//! shards, failures, the identity that keeps runs of other parameters out, the lock,
//! and the output files.

use std::path::Path;

use hdi_study::{
    Baseline, Design, Factor, Filter, Fingerprint, MemorySink, OneFactorPlot, RUNS_CSV, Response,
    RunRecord, RunSpec, STUDY_JSON, Shard, Study, StudyDir, StudyError, TableOne, merge,
    plot_coefficients, plot_one_factor, read_runs, run_seed,
};
use serde_json::json;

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

/// The responses of the synthetic simulation.
const RESPONSES: [&str; 3] = ["z1max", "max_contact_pressure", "steps"];

/// A stand-in for the simulation: z1max = 3 nm (σ/1 nm)^1.5 (λ*/10)^−1 (V/10)^0.5,
/// times a factor in [0.9, 1.1) from the run's seed (the surface's "luck").
fn synthetic(b: &Baseline) -> impl Fn(&RunSpec) -> Result<Vec<f64>, String> + Sync + '_ {
    move |run| {
        let x = run.all_values(b);
        let luck = 0.9 + 0.2 * (run.seed >> 11) as f64 / (1u64 << 53) as f64;
        let z =
            3e-9 * (x[0] / 1e-9).powf(1.5) * (x[2] / 10.0).powi(-1) * (x[1] / 10.0).sqrt() * luck;
        let p = 4e7 * (x[Factor::SurfaceEnergy.index()] / 25e-3).powf(0.17) * luck.sqrt();
        Ok(vec![z, p, run.index as f64])
    }
}

/// A study of `runs` whose runs share the "parameters" `friction` (standing in for a
/// slider study's full parameter set: the identity is what matters here).
fn study(runs: &[RunSpec], friction: f64) -> Study<'_> {
    let base = json!({"contact": {"friction": friction}, "solver": {"duration": 2e-4}});
    let b = Baseline::model();
    Study::new(runs, b, &RESPONSES).identity(base.clone(), move |spec| {
        let text = serde_json::to_string(&(&base, spec)).unwrap();
        Fingerprint::of(text.as_bytes())
    })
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

fn run_in(dir: &Path, s: Study<'_>) -> Result<hdi_study::StudySummary, StudyError> {
    let b = Baseline::model();
    let mut sink = StudyDir::open(dir)?;
    s.run(&mut sink, synthetic(&b))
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
fn a_config_is_in_display_units_and_the_design_in_si() {
    let d = Design::from_toml_str(GRID).unwrap();
    let Design::Grid {
        levels, by_levels, ..
    } = &d
    else {
        panic!("a grid")
    };
    assert_eq!(levels, &[4.0, 10.0, 20.0, 80.0]);
    // 0.5 nm as written in the config, 0.5e-9 m in the design.
    assert_eq!(by_levels[0].to_bits(), 0.5e-9f64.to_bits());
    // The same design written in SI from code gives the same runs.
    let si = Design::Grid {
        seed: 11,
        factor: Factor::LambdaStar,
        levels: vec![4.0, 10.0, 20.0, 80.0],
        by: Some(Factor::Rms),
        by_levels: vec![0.5e-9, 1e-9, 2e-9],
        replicates: 2,
        fixed: Default::default(),
        shared_surface: false,
    };
    assert_eq!(si.runs().unwrap(), d.runs().unwrap());
}

#[test]
fn a_replicated_hypercube_repeats_each_point_on_its_own_seeds() {
    let once = design(LHS);
    let four = design(&format!("{LHS}replicates = 4\n"));
    assert_eq!(four.len(), 4 * once.len());
    for (k, r) in four.iter().enumerate() {
        assert_eq!((r.index, r.seed), (k, run_seed(7, k)));
        assert_eq!(r.values, once[k / 4].values);
    }
    // With a shared surface, replicate k of every point is on disk k.
    let shared = design(&format!("{LHS}replicates = 4\nshared_surface = true\n"));
    assert!(shared.iter().all(|r| r.seed == run_seed(7, r.index % 4)));
}

#[test]
fn a_shared_surface_gives_replicate_k_of_every_point_one_seed() {
    let shared = design(&GRID.replace("replicates = 2", "replicates = 2\nshared_surface = true"));
    let own = design(GRID);
    assert_eq!(shared.len(), own.len());
    for (s, o) in shared.iter().zip(&own) {
        assert_eq!(s.values, o.values);
        assert_eq!(s.seed, run_seed(11, s.index % 2));
    }
    let seeds: std::collections::BTreeSet<u64> = shared.iter().map(|r| r.seed).collect();
    assert_eq!(seeds.len(), 2);
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let runs = design(GRID);
    let (one, two) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let s1 = run_in(one.path(), study(&runs, 0.3).threads(1).unwrap()).unwrap();
    let s2 = run_in(two.path(), study(&runs, 0.3).threads(2).unwrap()).unwrap();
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
    // The "kill": the first 10 runs got done, then run 10 was half-written when the
    // process died (a manifest of the whole design was written first).
    let mut sink = MemorySink::default();
    let first = study(&runs, 0.3).run(&mut sink, synthetic(&b)).unwrap();
    let mut text = String::new();
    {
        let mut partial = StudyDir::open(dir.path()).unwrap();
        let flaky = |r: &RunSpec| {
            if r.index < 10 {
                synthetic(&b)(r)
            } else {
                Err("killed".into())
            }
        };
        study(&runs, 0.3).run(&mut partial, flaky).unwrap();
    }
    // Keep the 10 good rows, then a torn one.
    for (i, line) in std::fs::read_to_string(dir.path().join(RUNS_CSV))
        .unwrap()
        .lines()
        .enumerate()
    {
        if i <= 10 {
            text.push_str(line);
            text.push('\n');
        }
    }
    text.push_str(&format!("10,{},abc", runs[10].seed));
    std::fs::write(dir.path().join(RUNS_CSV), text).unwrap();

    let calls = std::sync::atomic::AtomicUsize::new(0);
    let f = synthetic(&b);
    let mut resumed = StudyDir::open(dir.path()).unwrap();
    let second = study(&runs, 0.3)
        .threads(2)
        .unwrap()
        .run(&mut resumed, |r| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            f(r)
        })
        .unwrap();
    drop(resumed);
    assert_eq!(
        (second.skipped, second.ran, second.ok),
        (10, runs.len() - 10, runs.len())
    );
    assert_eq!(calls.into_inner(), runs.len() - 10);
    assert_eq!(
        indexes_in_file(dir.path()),
        (0..runs.len()).collect::<Vec<_>>()
    );
    // A third call has nothing to do; the records are those of one go.
    let third = run_in(dir.path(), study(&runs, 0.3)).unwrap();
    assert_eq!((third.ran, third.failed), (0, 0));
    let mut in_memory = first.records.clone();
    in_memory.sort_by_key(|r| r.index);
    same(&third.records, &in_memory);
}

#[test]
fn a_resume_with_other_parameters_is_refused_and_appends_nothing() {
    let runs = design(GRID);
    let dir = tempfile::tempdir().unwrap();
    // The design at friction 0.3, stopped after a fifth of its runs (one shard of five
    // stands in for the kill); now the same command with friction 0.1.
    run_in(
        dir.path(),
        study(&runs, 0.3).shard(Shard::new(0, 5).unwrap()),
    )
    .unwrap();
    let before = std::fs::read(dir.path().join(RUNS_CSV)).unwrap();
    let e = run_in(dir.path(), study(&runs, 0.1)).unwrap_err();
    let text = e.to_string();
    assert!(matches!(e, StudyError::Mismatch { .. }), "{e}");
    assert!(
        text.contains("contact.friction = 0.3 there, 0.1 here"),
        "{text}"
    );
    assert!(!text.contains('\n'));
    assert_eq!(std::fs::read(dir.path().join(RUNS_CSV)).unwrap(), before);
    // Another design (other levels) in the same folder names the runs that differ.
    let other = design(&GRID.replace("levels = [4, 10, 20, 80]", "levels = [4, 20, 20, 80]"));
    let e = run_in(dir.path(), study(&other, 0.3)).unwrap_err();
    assert!(
        e.to_string().contains("lambda_star = 2e1 there") || e.to_string().contains("run 2"),
        "{e}"
    );
    // Rows without a manifest are still checked by their fingerprints.
    std::fs::remove_file(dir.path().join(STUDY_JSON)).unwrap();
    let e = run_in(dir.path(), study(&runs, 0.1)).unwrap_err();
    assert!(matches!(e, StudyError::Conflict { .. }), "{e}");
}

#[test]
fn a_second_study_in_the_same_folder_is_refused_with_the_holder_s_pid() {
    let dir = tempfile::tempdir().unwrap();
    let held = StudyDir::open(dir.path()).unwrap();
    let e = StudyDir::open(dir.path()).unwrap_err();
    assert!(matches!(e, StudyError::Locked { .. }), "{e}");
    assert!(
        e.to_string()
            .contains(&format!("pid {}", std::process::id())),
        "{e}"
    );
    drop(held);
    StudyDir::open(dir.path()).unwrap();
}

#[test]
fn shards_merged_equal_the_unsharded_study() {
    let runs = design(LHS);
    let root = tempfile::tempdir().unwrap();
    let whole = run_in(&root.path().join("whole"), study(&runs, 0.3)).unwrap();
    let mut dirs = Vec::new();
    for k in 0..3 {
        let d = root.path().join(format!("shard{k}"));
        let s = run_in(&d, study(&runs, 0.3).shard(Shard::new(k, 3).unwrap())).unwrap();
        assert!(s.records.iter().all(|r| r.index % 3 == k));
        assert_eq!(s.shard_runs, (0..runs.len()).filter(|i| i % 3 == k).count());
        dirs.push(d);
    }
    // A shard given twice is harmless: identical rows are kept once.
    dirs.push(dirs[0].clone());
    let out = root.path().join("merged");
    let expected = study(&runs, 0.3).manifest();
    let merged = merge(&dirs, &out, Some(&expected), false).unwrap();
    same(&merged.records, &whole.records);
    assert!(merged.missing.is_empty());
    same(&read_runs(&out.join(RUNS_CSV)).unwrap().1, &whole.records);
}

#[test]
fn a_merge_missing_a_shard_is_refused_and_lists_the_runs() {
    let runs = design(LHS);
    let root = tempfile::tempdir().unwrap();
    let dirs: Vec<_> = (0..3)
        .map(|k| {
            let d = root.path().join(format!("shard{k}"));
            run_in(&d, study(&runs, 0.3).shard(Shard::new(k, 3).unwrap())).unwrap();
            d
        })
        .collect();
    let out = root.path().join("merged");
    let e = merge(&dirs[..2], &out, None, false).unwrap_err();
    assert!(
        matches!(
            e,
            StudyError::Incomplete {
                found: 27,
                expected: 40,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("missing: 2, 5, 8"), "{e}");
    assert!(!out.join(RUNS_CSV).exists());
    // With --partial it joins what there is, and says how much.
    let m = merge(&dirs[..2], &out, None, true).unwrap();
    assert_eq!((m.records.len(), m.design_runs()), (27, 40));
    let mut table = TableOne::fit(&m.records, &Filter::default()).unwrap();
    table.design_runs = m.design_runs();
    assert!(table.to_markdown().contains("Partial: 27 of 40 runs"));
    // The third shard completes it.
    let m = merge(&dirs[2..], &out, None, false).unwrap();
    assert_eq!(m.records.len(), 40);
}

#[test]
fn a_foreign_shard_is_refused() {
    let runs = design(LHS);
    let root = tempfile::tempdir().unwrap();
    let ours = root.path().join("ours");
    run_in(&ours, study(&runs, 0.3)).unwrap();
    // Other parameters.
    let theirs = root.path().join("theirs");
    run_in(&theirs, study(&runs, 0.1)).unwrap();
    let out = root.path().join("merged");
    let e = merge(&[ours.clone(), theirs.clone()], &out, None, false).unwrap_err();
    assert!(
        matches!(e, StudyError::Mismatch { .. }) && e.to_string().contains("contact.friction"),
        "{e}"
    );
    // Another design: λ* = 20 rows where the config's design has λ* = 10.
    let grid_a = design(GRID);
    let grid_b = design(&GRID.replace("[4, 10, 20, 80]", "[4, 20, 20, 80]"));
    let a = root.path().join("a");
    run_in(&a, study(&grid_b, 0.3)).unwrap();
    let expected = study(&grid_a, 0.3).manifest();
    let e = merge(&[a], &out, Some(&expected), false).unwrap_err();
    assert!(matches!(e, StudyError::Mismatch { .. }), "{e}");
    assert!(!out.join(RUNS_CSV).exists());
}

#[test]
fn a_merge_into_a_complete_study_leaves_it_whole() {
    let runs = design(LHS);
    let root = tempfile::tempdir().unwrap();
    let whole = root.path().join("whole");
    let all = run_in(&whole, study(&runs, 0.3)).unwrap();
    let shard = root.path().join("shard0");
    run_in(&shard, study(&runs, 0.3).shard(Shard::new(0, 3).unwrap())).unwrap();
    // Merging one shard into the complete study: nothing is dropped.
    let m = merge(&[shard], &whole, None, false).unwrap();
    assert_eq!(m.records.len(), 40);
    same(&read_runs(&whole.join(RUNS_CSV)).unwrap().1, &all.records);
}

#[test]
fn failed_runs_are_recorded_kept_and_retried_on_request() {
    let b = Baseline::model();
    let runs = design(GRID);
    let dir = tempfile::tempdir().unwrap();
    let f = synthetic(&b);
    let flaky = |r: &RunSpec| match r.index {
        3 => Err("chattering: step below 1e-15 s at t = 2.1e-4 s".to_string()),
        5 => panic!("pad 2 fell through the disk"),
        7 => Ok(vec![1.0]), // the wrong number of outputs
        _ => f(r),
    };
    let mut sink = StudyDir::open(dir.path()).unwrap();
    let s = study(&runs, 0.3).run(&mut sink, flaky).unwrap();
    drop(sink);
    assert_eq!((s.ok, s.failed), (runs.len() - 3, 3));
    let (_, rec) = read_runs(&dir.path().join(RUNS_CSV)).unwrap();
    assert_eq!(
        rec[3].result,
        Err("chattering: step below 1e-15 s at t = 2.1e-4 s".to_string())
    );
    assert_eq!(
        rec[5].result,
        Err("panicked: pad 2 fell through the disk".to_string())
    );
    assert!(
        rec[7]
            .result
            .as_ref()
            .unwrap_err()
            .contains("1 outputs for 3")
    );
    // The failed runs keep their inputs in the file.
    assert_eq!(
        rec[5].values.map(f64::to_bits),
        runs[5].all_values(&b).map(f64::to_bits)
    );
    // A rerun keeps them as they are...
    let again = run_in(dir.path(), study(&runs, 0.3)).unwrap();
    assert_eq!((again.ran, again.failed), (0, 3));
    // ...unless asked to retry them.
    let retry = run_in(dir.path(), study(&runs, 0.3).retry_failed(true)).unwrap();
    assert_eq!((retry.ran, retry.ok, retry.failed), (3, runs.len(), 0));
    assert_eq!(
        indexes_in_file(dir.path()),
        (0..runs.len()).collect::<Vec<_>>()
    );
}

#[test]
fn too_many_threads_are_refused() {
    let runs = design(LHS);
    let e = study(&runs, 0.3).threads(100_000).unwrap_err();
    assert!(e.to_string().contains("threads"), "{e}");
    assert!(study(&runs, 0.3).threads(0).is_err());
    assert!(study(&runs, 0.3).threads(hdi_study::max_threads()).is_ok());
}

#[test]
fn outputs_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let lhs = run_in(&dir.path().join("lhs"), study(&design(LHS), 0.3)).unwrap();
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
    assert_eq!(back, table);
    let md = dir.path().join("regression.md");
    table.write_markdown(&md).unwrap();
    let md = std::fs::read_to_string(md).unwrap();
    assert!(
        md.contains("| 1 | RMS value (σ) | 1.5") && md.contains("| 0.94 | 0.97 |"),
        "{md}"
    );
    assert!(!md.contains("Partial"));
    let svg = dir.path().join("coefficients.svg");
    plot_coefficients(&svg, &table).unwrap();
    let grid = run_in(&dir.path().join("grid"), study(&design(GRID), 0.3)).unwrap();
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
    let names: std::sync::Arc<[String]> = RESPONSES.map(str::to_owned).into();
    let mut mixed = grid.records.clone();
    for r in mixed.iter_mut().filter(|r| r.value(Factor::Rms) < 0.6e-9) {
        if let Ok(o) = &r.result {
            let mut v = o.values().to_vec();
            v[0] = -0.0135e-9 * (1.0 + r.index as f64 / 10.0);
            r.result = Ok(hdi_study::Outputs::new(names.clone(), v).unwrap());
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
