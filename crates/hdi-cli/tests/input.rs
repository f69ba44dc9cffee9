//! The cases of issue 16, each a regression test: input that hung, aborted, was
//! ignored or refused wrongly, messages that broke the one-line rule, and outputs that
//! were not a set. (The study's cases are the study's tests.)

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

mod common;
use common::{hdi, stderr};

use hdi::slider::Params;

/// A short run: 20 µs simulated with the adaptive policy.
const SHORT: [&str; 6] = [
    "--set",
    "solver.duration=2e-5",
    "--set",
    "solver.settle_time=1e-5",
    "--set",
    "solver.policy=adaptive",
];

/// Runs `hdi` with `args`, expects exit code 2 within `seconds`, one line on stderr
/// naming every `needle`, and returns that line.
fn refused_within(seconds: u64, args: &[&str], needles: &[&str]) -> String {
    let start = Instant::now();
    let o = hdi(args);
    let took = start.elapsed();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
    assert!(
        took < Duration::from_secs(seconds),
        "{args:?} took {took:?}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(e.starts_with("error: "), "{e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {e:?} does not name {n:?}");
    }
    e
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

fn simulate(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["simulate", "--quiet", "--out", out.to_str().unwrap()];
    args.extend(SHORT);
    args.extend(extra);
    hdi(&args)
}

fn seed_of(out: &Path) -> u64 {
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    s["seed"].as_u64().unwrap()
}

#[test]
fn inputs_that_hung_are_refused_at_once_naming_the_key() {
    // The surface plot looped in its axis ticks after writing the .npy.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    refused_within(
        5,
        &["surface", "--out", o, "--set", "surface.rms=1e300"],
        &["surface.rms = 1e300", "λ²/R", "λ/100"],
    );
    // The contact period 2π√(m/3k) = 5.6e-18 s is far below the 1e-10 s contact step.
    refused_within(
        5,
        &["simulate", "--out", o, "--set", "slider.mass=1e-30"],
        &[
            "--set slider.mass=1e-30",
            "bounce",
            "solver.step_contact",
            "raise slider.mass",
        ],
    );
    // 0.8 ms in steps of at most 1e-18 s: 8e14 steps, past the budget of 1e9.
    refused_within(
        5,
        &[
            "simulate",
            "--out",
            o,
            "--set",
            "solver.policy=adaptive",
            "--set",
            "solver.max_step=1e-18",
        ],
        &["solver.max_step", "8e14", "solver.max_steps = 1000000000"],
    );
    assert!(!out.exists());
}

#[test]
fn sizes_that_aborted_are_refused_with_their_estimate() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    // 0.8 ms every 1e-13 s: 8e9 samples, past the budget of 1e6 (was an abort).
    refused_within(
        5,
        &[
            "simulate",
            "--out",
            o,
            "--set",
            "solver.output_interval=1e-13",
        ],
        &[
            "solver.output_interval",
            "8.000000001e9 samples",
            "solver.max_samples",
        ],
    );
    // 16384 x 16384 is under the node cap, but needs 20 B a node to generate: 5.37 GB.
    for command in ["surface", "simulate"] {
        refused_within(
            5,
            &[
                command,
                "--out",
                o,
                "--max-memory",
                "3G",
                "--set",
                "surface.nx=16384",
                "--set",
                "surface.ny=16384",
            ],
            &["5.37 GB", "16384 x 16384", "3.22 GB", "--max-memory"],
        );
    }
    assert!(!out.exists());
}

#[test]
fn the_default_memory_budget_is_the_available_memory() {
    // A grid estimated at 1e20 bytes is past any machine's memory, with no flag.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    refused_within(
        5,
        &[
            "surface",
            "--out",
            out.to_str().unwrap(),
            "--set",
            "surface.kind=sinusoidal",
            "--set",
            "surface.wavelength=1e300",
        ],
        &["of memory", "sampled disk grid"],
    );
    let budget = hdi::slider::available_memory();
    assert!(budget.bytes > 0, "{budget:?}");
}

#[test]
fn a_line_break_in_a_set_is_refused_not_half_read() {
    // TOML read `2e-9\nsurface.seed=5` as rms = 2e-9 and dropped the seed.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let e = refused_within(
        5,
        &[
            "simulate",
            "--out",
            out.to_str().unwrap(),
            "--set",
            "surface.rms=2e-9\nsurface.seed=5",
        ],
        &["surface.rms=2e-9\\nsurface.seed=5", "line break"],
    );
    assert!(!e.contains('\r'));
    assert!(!out.exists());
}

#[test]
fn seeds_take_the_whole_u64_range_and_read_back() {
    for seed in [u64::MAX, 1 << 63, (1 << 63) - 1, 0] {
        let o = hdi(&["params", "--set", &format!("surface.seed={seed}")]);
        assert!(o.status.success(), "{seed}: {}", stderr(&o));
        let text = String::from_utf8(o.stdout).unwrap();
        let line = text.lines().find(|l| l.starts_with("seed = ")).unwrap();
        // Past TOML's integers, a string of the digits.
        if seed > i64::MAX as u64 {
            assert_eq!(line, format!("seed = \"{seed}\""));
        } else {
            assert_eq!(line, format!("seed = {seed}"));
        }
        let back: Params = toml::from_str(&text).unwrap();
        assert_eq!(back.surface.seed, seed);
        // And as a config file.
        let dir = tempfile::tempdir().unwrap();
        let cfg = dir.path().join("run.toml");
        std::fs::write(&cfg, &text).unwrap();
        let o = hdi(&["params", "--config", cfg.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(String::from_utf8(o.stdout).unwrap(), text);
    }
    // A bare integer past 2^63 − 1 is not TOML; the message says how to write it.
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("run.toml");
    std::fs::write(&cfg, "[surface]\nseed = 18446744073709551615\n").unwrap();
    refused_within(
        5,
        &["params", "--config", cfg.to_str().unwrap()],
        &["run.toml:2", "seed = \"18446744073709551615\""],
    );
    // 2^64 is past the range, as a string too.
    refused_within(
        5,
        &["params", "--set", "surface.seed=18446744073709551616"],
        &["surface.seed", "2^64 - 1"],
    );
}

#[test]
fn messages_cut_long_values_and_print_numbers_short() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    // -1e-300 was printed with all its 300 digits.
    let e = refused_within(
        5,
        &["simulate", "--out", o, "--set", "surface.rms=-1e-300"],
        &[],
    );
    assert!(
        e.contains("surface.rms = -1e-300 is invalid: expected a finite value > 0"),
        "{e}"
    );
    // A 50 MB path in a config was echoed whole, twice.
    let cfg = dir.path().join("run.toml");
    let path = "p".repeat(50_000_000);
    std::fs::write(
        &cfg,
        format!("[surface]\nkind = \"file\"\npath = \"{path}\"\n"),
    )
    .unwrap();
    let e = refused_within(
        10,
        &["simulate", "--out", o, "--config", cfg.to_str().unwrap()],
        &["run.toml:3", "surface.path", "(50000000 characters)"],
    );
    assert!(e.len() < 400, "{} bytes", e.len());
    // A 100 KB value was echoed whole, twice.
    let value = "9".repeat(100_000);
    let e = refused_within(
        5,
        &[
            "simulate",
            "--out",
            o,
            "--set",
            &format!("slider.mass=\"{value}\""),
        ],
        &["slider.mass", "expected f64"],
    );
    assert!(e.len() < 700, "{} bytes", e.len());
    assert!(!out.exists());
}

#[test]
fn grids_under_4_nodes_are_refused_alike_from_a_file_and_from_a_key() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    refused_within(
        5,
        &["simulate", "--out", o, "--set", "surface.nx=3"],
        &["surface.nx = 3 is invalid", "at least 4 nodes"],
    );
    for n in [1, 2, 3] {
        let header = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({n}, {n}), }}");
        let padded = format!("{header:<117}\n");
        let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
        bytes.extend_from_slice(&(padded.len() as u16).to_le_bytes());
        bytes.extend_from_slice(padded.as_bytes());
        bytes.extend(std::iter::repeat_n(0u8, 8 * n * n));
        let npy = dir.path().join("small.npy");
        std::fs::write(&npy, bytes).unwrap();
        for command in ["simulate", "surface"] {
            refused_within(
                5,
                &[
                    command,
                    "--out",
                    o,
                    "--set",
                    "surface.kind=file",
                    "--set",
                    &format!("surface.path={}", npy.display()),
                ],
                &[&format!("shape ({n}, {n})"), "at least 4 nodes"],
            );
        }
    }
    // Refused after the .npy was found bad: no output folder was made.
    assert!(!out.exists());
}

#[test]
fn errors_found_late_leave_no_folder_behind() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("new/out");
    let o = out.to_str().unwrap();
    // A grid past the node cap, a .npy that is not one: the folder and its parent
    // were left empty.
    refused_within(
        5,
        &["simulate", "--out", o, "--set", "solver.duration=1"],
        &["solver.duration", "disk grid"],
    );
    let bad = dir.path().join("bad.npy");
    std::fs::write(&bad, b"not numpy").unwrap();
    for command in ["simulate", "surface"] {
        refused_within(
            5,
            &[
                command,
                "--out",
                o,
                "--set",
                "surface.kind=file",
                "--set",
                &format!("surface.path={}", bad.display()),
            ],
            &["bad.npy", "no npy magic"],
        );
    }
    assert_eq!(names(dir.path()), ["bad.npy"]);
}

/// `hdi` with `args` under `sh`, its file size limited to `blocks` (`ulimit -f`), and
/// SIGXFSZ ignored if `survive` (so that a write past the limit fails with EFBIG, as on
/// a full disk) or not (so that the process is killed during the write).
#[cfg(unix)]
fn limited(blocks: u32, survive: bool, args: &[&str]) -> Output {
    let trap = if survive { "trap '' XFSZ; " } else { "" };
    Command::new("sh")
        .arg("-c")
        .arg(format!("{trap}ulimit -f {blocks} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_hdi"))
        .args(args)
        .output()
        .expect("sh runs")
}

#[test]
#[cfg(unix)]
fn a_run_killed_or_out_of_space_while_writing_leaves_the_previous_set_whole() {
    use std::os::unix::process::ExitStatusExt as _;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    // The previous run, seed 1.
    assert!(simulate(&out, &[]).status.success());
    let before: Vec<Vec<u8>> = ["summary.json", "trajectory.csv", "trajectory.svg"]
        .iter()
        .map(|f| std::fs::read(out.join(f)).unwrap())
        .collect();
    let mut args = vec!["simulate", "--quiet", "--out", o, "--set", "surface.seed=7"];
    args.extend(SHORT);

    // Out of space: trajectory.csv (about 700 kB) passes the 100-block limit, the
    // write fails, the run ends with exit 1, and nothing of it is left.
    let r = limited(100, true, &args);
    assert_eq!(r.status.code(), Some(1), "{}", stderr(&r));
    let e = stderr(&r);
    assert!(
        e.contains("trajectory.csv") && e.lines().count() == 1,
        "{e}"
    );
    assert_eq!(
        names(&out),
        ["summary.json", "trajectory.csv", "trajectory.svg"]
    );
    assert_eq!(seed_of(&out), 1);

    // Killed during the same write: the previous set is still whole, the staging
    // folder of the killed run is all that is new...
    let r = limited(100, false, &args);
    assert_eq!(r.status.signal(), Some(25), "SIGXFSZ: {r:?}");
    let left = names(&out);
    assert_eq!(left.len(), 4, "{left:?}");
    assert!(
        left[0].starts_with(".hdi-") && left[0].ends_with(".stage"),
        "{left:?}"
    );
    for (f, old) in ["summary.json", "trajectory.csv", "trajectory.svg"]
        .iter()
        .zip(&before)
    {
        assert_eq!(&std::fs::read(out.join(f)).unwrap(), old, "{f} changed");
    }
    assert_eq!(seed_of(&out), 1);
    // ... a temporary that the next run removes, with the .part files of earlier
    // versions.
    std::fs::write(out.join(".hdi-Xy12Ab.part"), "half a file").unwrap();
    let r = simulate(&out, &["--set", "surface.seed=7"]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(
        names(&out),
        ["summary.json", "trajectory.csv", "trajectory.svg"]
    );
    assert_eq!(seed_of(&out), 7);
}

#[test]
#[cfg(unix)]
fn a_new_output_folder_appears_only_whole() {
    use std::os::unix::process::ExitStatusExt as _;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a/out");
    let o = out.to_str().unwrap();
    let mut args = vec!["simulate", "--quiet", "--out", o];
    args.extend(SHORT);
    // Killed while writing: no `a/`, only the staging folder beside it.
    let r = limited(100, false, &args);
    assert_eq!(r.status.signal(), Some(25), "SIGXFSZ: {r:?}");
    let left = names(dir.path());
    assert!(
        left.len() == 1 && left[0].starts_with(".hdi-") && left[0].ends_with(".stage"),
        "{left:?}"
    );
    // The next run cleans it, and its folder appears with its three files.
    let r = simulate(&out, &[]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(names(dir.path()), ["a"]);
    assert_eq!(
        names(&out),
        ["summary.json", "trajectory.csv", "trajectory.svg"]
    );
}

#[test]
fn a_budget_refuses_a_run_until_it_is_raised_and_stops_one_that_passes_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    // 20 µs every 10 ns is 2001 samples: past a budget of 2000, within one of 2001.
    let e = refused_within(
        5,
        &[
            "simulate",
            "--out",
            out.to_str().unwrap(),
            "--set",
            "solver.duration=2e-5",
            "--set",
            "solver.settle_time=1e-5",
            "--set",
            "solver.max_samples=2000",
        ],
        &["--set solver.max_samples=2000", "2001.0 samples", "raise"],
    );
    assert!(e.contains("solver.output_interval"), "{e}");
    assert!(!out.exists());
    let o = simulate(&out, &["--set", "solver.max_samples=2001"]);
    assert!(o.status.success(), "{}", stderr(&o));

    // The adaptive policy takes at least 20 µs / 0.1 µs = 200 steps, which a budget of
    // 300 lets start; this run takes more than 600, so the loop stops it at 300: bad
    // input (the budget), and no output.
    let stopped = dir.path().join("stopped");
    let o = simulate(&stopped, &["--set", "solver.max_steps=300"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("the run took solver.max_steps = 300 steps by t = ") && e.lines().count() == 1,
        "{e}"
    );
    assert!(!stopped.exists());
}

#[test]
fn every_run_of_every_committed_study_is_within_the_model_s_limits() {
    // The ranges of issue 16 refuse what the model cannot run; the paper's studies
    // (studies/*.toml, model.md §10's ranges) must all stay valid.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let design = hdi::study::Design::from_toml_str(&text).unwrap();
        // A search config's [search] table is not a model section.
        let params = hdi::config::load_except(Some(&path), &[], &["design", "search"]).unwrap();
        for spec in design.runs().unwrap() {
            let p = hdi::study::run_params(&params, &spec);
            if let Err(e) = p.validate() {
                panic!("{}: run {}: {e}", path.display(), spec.index);
            }
            checked += 1;
        }
    }
    assert!(checked > 1000, "{checked} runs");
}

#[test]
fn every_committed_study_loads_through_the_binary_under_every_preset() {
    // The loader of `hdi study` refuses a model key that the design overrides; the
    // committed configs (and the report's commands, which add --preset) must pass it.
    // One run of each (shard 1 of as many shards as runs), 20 µs long.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies");
    let tmp = tempfile::tempdir().unwrap();
    let mut loaded = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        if path.extension().is_none_or(|e| e != "toml") || text.contains("\n[search]") {
            continue;
        }
        let n = hdi::study::Design::from_toml_str(&text)
            .unwrap()
            .runs()
            .unwrap()
            .len();
        for preset in hdi::slider::Params::PRESETS {
            let out = tmp.path().join(format!("{loaded}"));
            let shard = format!("1/{n}");
            let o = hdi(&[
                "study",
                "--quiet",
                "--config",
                path.to_str().unwrap(),
                "--preset",
                preset,
                "--set",
                "solver.duration=2e-5",
                "--set",
                "solver.settle_time=1e-5",
                "--shard",
                &shard,
                "--out",
                out.to_str().unwrap(),
            ]);
            assert!(
                o.status.success(),
                "{} --preset {preset}: {}",
                path.display(),
                stderr(&o)
            );
            loaded += 1;
        }
    }
    assert!(loaded >= 30, "{loaded} studies loaded");
}
