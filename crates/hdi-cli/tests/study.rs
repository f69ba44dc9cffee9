//! End-to-end tests of `hdi study`: a handful of short runs, resumed, sharded and
//! merged, with the regression and plots written (issue 8).

use std::path::Path;

mod common;
use common::{hdi, stderr};

/// A one-factor design of twelve short runs (λ* × σ × two seeds, 0.2 ms each, adaptive
/// steps); σ of 1 and 1.5 nm so that most runs bounce (0 < z1max < 10 nm) and the
/// regression has runs to fit.
const CONFIG: &str = r#"
[design]
kind = "grid"
seed = 3
factor = "lambda_star"
levels = [4, 10, 80]
by = "rms"
by_levels = [1, 1.5]
replicates = 2

[solver]
policy = "adaptive"
duration = 2e-4
settle_time = 1e-4
"#;

fn write_config(dir: &Path) -> String {
    let path = dir.join("mini.toml");
    std::fs::write(&path, CONFIG).unwrap();
    path.to_str().unwrap().to_owned()
}

/// The rows of a runs.csv without its last column (wall time, which varies).
fn rows(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    text.lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(head, _)| head).to_owned())
        .collect()
}

#[test]
fn a_small_study_runs_resumes_and_writes_its_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_config(dir.path());
    let out = dir.path().join("out");
    let out_s = out.to_str().unwrap();
    let o = hdi(&["study", "--quiet", "--config", &config, "--out", out_s]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "runs.csv",
        "regression.json",
        "regression.md",
        "coefficients.svg",
        "mini.svg",
        "mini_pressure.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let first = rows(&out);
    // Header and twelve runs, every one ok.
    assert_eq!(first.len(), 13, "{first:?}");
    assert!(first[1..].iter().all(|r| r.contains(",ok,")), "{first:?}");

    // Kill half the study: drop six finished rows; the rerun redoes exactly those.
    let text = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let kept: Vec<&str> = text.lines().take(7).collect();
    std::fs::write(out.join("runs.csv"), kept.join("\n") + "\n").unwrap();
    let o = hdi(&["study", "--quiet", "--config", &config, "--out", out_s]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("6 already done, 6 ran"),
        "{}",
        stderr(&o)
    );
    // Same seeds, same numbers: the resumed study equals the first.
    assert_eq!(rows(&out), first);

    // Two shards merged equal the whole study.
    let (a, b, m) = (
        dir.path().join("a"),
        dir.path().join("b"),
        dir.path().join("m"),
    );
    for (shard, d) in [("0/2", &a), ("1/2", &b)] {
        let o = hdi(&[
            "study",
            "--quiet",
            "--config",
            &config,
            "--out",
            d.to_str().unwrap(),
            "--shard",
            shard,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stderr(&o).contains("6 in this shard"), "{}", stderr(&o));
    }
    let o = hdi(&[
        "study",
        "merge",
        "--config",
        &config,
        "--out",
        m.to_str().unwrap(),
        a.to_str().unwrap(),
        b.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&m), first);
    assert!(m.join("regression.json").is_file());
}

#[test]
fn bad_study_input_exits_2_naming_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_config(dir.path());
    let out = dir.path().join("out");
    let out_s = out.to_str().unwrap();

    let o = hdi(&[
        "study", "--config", &config, "--out", out_s, "--shard", "2/2",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("2/2"), "{}", stderr(&o));

    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        CONFIG.replace("levels = [4, 10, 80]", "levels = [4, -10, 80]"),
    )
    .unwrap();
    let o = hdi(&["study", "--config", bad.to_str().unwrap(), "--out", out_s]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("levels"), "{}", stderr(&o));

    let o = hdi(&[
        "study",
        "--config",
        &config,
        "--out",
        out_s,
        "--set",
        "solver.duraton=1",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("solver.duraton"), "{}", stderr(&o));

    let o = hdi(&[
        "study",
        "--config",
        "/nonexistent/study.toml",
        "--out",
        out_s,
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!out.join("runs.csv").exists());
}
