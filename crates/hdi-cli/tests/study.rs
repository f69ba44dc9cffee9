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

    // An unknown key of [design] on line 6: one line, naming the line and the key.
    let typo = dir.path().join("typo.toml");
    std::fs::write(&typo, "[design]\nkind = \"grid\"\nseed = 3\nfactor = \"lambda_star\"\nlevels = [4, 10]\nlevl = 2\n").unwrap();
    let o = hdi(&["study", "--config", typo.to_str().unwrap(), "--out", out_s]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("typo.toml:6") && e.contains("levl") && e.lines().count() == 1,
        "{e}"
    );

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

/// Runs `hdi study` on `config` into `out` with extra arguments.
fn study(config: &str, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["study", "--quiet", "--config", config, "--out"];
    args.push(out.to_str().unwrap());
    args.extend_from_slice(extra);
    hdi(&args)
}

#[test]
fn a_resume_with_other_parameters_is_refused_and_appends_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_config(dir.path());
    let out = dir.path().join("out");
    // A third of the study, standing in for one that was killed.
    let o = study(&config, &out, &["--shard", "0/3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = std::fs::read(out.join("runs.csv")).unwrap();
    let o = study(&config, &out, &["--set", "contact.friction=0.1"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("contact.friction = 0.3 there, 0.1 here") && e.lines().count() == 1,
        "{e}"
    );
    assert_eq!(std::fs::read(out.join("runs.csv")).unwrap(), before);
    // The same with the config's duration changed.
    let other = dir.path().join("longer.toml");
    std::fs::write(&other, CONFIG.replace("duration = 2e-4", "duration = 3e-4")).unwrap();
    let o = study(other.to_str().unwrap(), &out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("solver.duration"), "{}", stderr(&o));
    assert_eq!(std::fs::read(out.join("runs.csv")).unwrap(), before);
}

#[test]
fn merges_are_complete_or_say_so_and_never_shrink_a_study() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_config(dir.path());
    let shards: Vec<_> = (0..3).map(|k| dir.path().join(format!("s{k}"))).collect();
    for (k, d) in shards.iter().enumerate() {
        let o = study(
            &config,
            d,
            &["--shard", &format!("{k}/3"), "--threads", "1"],
        );
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let m = dir.path().join("m");
    let merge = |extra: &[&str], parts: &[&std::path::PathBuf]| {
        let mut args = vec!["study", "merge", "--config", &config, "--out"];
        args.push(m.to_str().unwrap());
        args.extend_from_slice(extra);
        args.extend(parts.iter().map(|p| p.to_str().unwrap()));
        hdi(&args)
    };
    // Two of three shards: refused, listing the missing runs; nothing written.
    let o = merge(&[], &[&shards[0], &shards[1]]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("missing: 2, 5, 8, 11"),
        "{}",
        stderr(&o)
    );
    assert!(!m.join("runs.csv").exists());
    // With --partial: joined, and the outputs say how much.
    let o = merge(&["--partial"], &[&shards[0], &shards[1]]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("8 of 12 runs"), "{}", stderr(&o));
    let md = std::fs::read_to_string(m.join("regression.md")).unwrap();
    assert!(md.contains("Partial: 8 of 12 runs"), "{md}");
    // The third shard completes it; merging one shard into the whole study keeps it.
    let o = merge(&[], &[&shards[2]]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&m).len(), 13);
    let o = merge(&[], &[&shards[0]]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&m).len(), 13);
    let md = std::fs::read_to_string(m.join("regression.md")).unwrap();
    assert!(!md.contains("Partial"), "{md}");
    // A shard of another study (other levels) is refused.
    let other_cfg = dir.path().join("other.toml");
    std::fs::write(
        &other_cfg,
        CONFIG.replace("levels = [4, 10, 80]", "levels = [4, 20, 80]"),
    )
    .unwrap();
    let foreign = dir.path().join("foreign");
    let o = study(other_cfg.to_str().unwrap(), &foreign, &["--shard", "0/3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = merge(&[], &[&foreign]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("holds another study"), "{}", stderr(&o));
    assert_eq!(rows(&m).len(), 13);
}

#[test]
fn threads_shards_and_design_factors_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let config = write_config(dir.path());
    let out = dir.path().join("out");
    let o = study(&config, &out, &["--threads", "100000"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("threads"), "{}", stderr(&o));
    // A factor the design varies may not be set on top of it.
    let o = study(&config, &out, &["--set", "surface.rms=2e-9"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("the design sets rms"), "{}", stderr(&o));
    let tabled = dir.path().join("tabled.toml");
    std::fs::write(&tabled, format!("{CONFIG}\n[surface]\nlambda_star = 80\n")).unwrap();
    let o = study(tabled.to_str().unwrap(), &out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("tabled.toml:"), "{}", stderr(&o));
    // Threads from the allocation when the flag is not given.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_hdi"))
        .args(["study", "--quiet", "--config", &config, "--out"])
        .arg(&out)
        .env("SLURM_CPUS_PER_TASK", "many")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("SLURM_CPUS_PER_TASK"), "{}", stderr(&o));
    // --shard slurm: an array numbered from 1 gives shards 0..N.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_hdi"))
        .args([
            "study", "--quiet", "--config", &config, "--shard", "slurm", "--out",
        ])
        .arg(&out)
        .env("SLURM_ARRAY_TASK_ID", "3")
        .env("SLURM_ARRAY_TASK_MIN", "1")
        .env("SLURM_ARRAY_TASK_MAX", "3")
        .env("SLURM_ARRAY_TASK_COUNT", "3")
        .env("SLURM_CPUS_PER_TASK", "1")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("4 in this shard"), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let indices: Vec<usize> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(indices, [2, 5, 8, 11]);
    // A resubmission of some tasks (--array=3,7) has no whole range: refused, not run
    // as another shard.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_hdi"))
        .args([
            "study", "--quiet", "--config", &config, "--shard", "slurm", "--out",
        ])
        .arg(dir.path().join("partial"))
        .env("SLURM_ARRAY_TASK_ID", "3")
        .env("SLURM_ARRAY_TASK_MIN", "3")
        .env("SLURM_ARRAY_TASK_MAX", "7")
        .env("SLURM_ARRAY_TASK_COUNT", "2")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("not a whole range"), "{}", stderr(&o));
    // Too many threads from the allocation is named as such.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_hdi"))
        .args(["study", "--quiet", "--config", &config, "--out"])
        .arg(&out)
        .env("SLURM_CPUS_PER_TASK", "100000")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("SLURM_CPUS_PER_TASK=100000"),
        "{}",
        stderr(&o)
    );
}
