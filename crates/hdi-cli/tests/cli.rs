//! End-to-end tests of the `hdi` binary: what a user runs, what lands in the output
//! directory, how bad input is reported.

use std::path::Path;
use std::process::Output;

mod common;
use common::{hdi, stderr};

use hdi::slider::Params;

/// A short run: 20 µs simulated with the adaptive policy (a few hundred steps).
const SHORT: [&str; 6] = [
    "--set",
    "solver.duration=2e-5",
    "--set",
    "solver.settle_time=1e-5",
    "--set",
    "solver.policy=adaptive",
];

fn simulate(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["simulate", "--quiet", "--out", out.to_str().unwrap()];
    args.extend(SHORT);
    args.extend(extra);
    hdi(&args)
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn params_output_reads_back_as_the_baseline() {
    let o = hdi(&["params"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let back: Params = toml::from_str(&text).unwrap();
    assert_eq!(back, Params::paper_baseline());
    // And as a config file, through the same loader as simulate.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.toml");
    std::fs::write(&path, &text).unwrap();
    assert_eq!(
        hdi::config::load(Some(&path), &[]).unwrap(),
        Params::paper_baseline()
    );
}

#[test]
fn params_prints_the_overridden_values() {
    let o = hdi(&["params", "--set", "surface.lambda_star=4"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let back: Params = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
    assert_eq!(back.surface.lambda_star.to_bits(), 4f64.to_bits());
}

#[test]
fn simulate_writes_the_three_files_with_their_keys_and_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("new/out"); // created with its parent
    let o = simulate(&out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Quiet, and stderr is not a terminal here: nothing on stderr.
    assert_eq!(stderr(&o), "");
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names, ["summary.json", "trajectory.csv", "trajectory.svg"]);

    let s = json(&out.join("summary.json"));
    for key in [
        "version",
        "z1max",
        "max_contact_pressure",
        "window_start",
        "window_end",
        "pads",
        "steps",
        "rhs_calls",
        "work",
        "wall_time",
        "seed",
        "params",
    ] {
        assert!(s.get(key).is_some(), "summary.json has no {key}");
    }
    assert_eq!(s["version"], env!("CARGO_PKG_VERSION"));
    assert!(s["z1max"].is_f64() && s["max_contact_pressure"].is_f64());
    assert!(s["steps"].as_u64().unwrap() > 0 && s["rhs_calls"].as_u64().unwrap() > 0);
    let pads = s["pads"].as_array().unwrap();
    assert_eq!(pads.len(), 3);
    for (k, p) in pads.iter().enumerate() {
        assert_eq!(p["pad"], k + 1);
        let f = &p["regime_fractions"];
        let sum: f64 = ["flying", "diving", "contacting", "jumping"]
            .iter()
            .map(|r| f[*r].as_f64().unwrap())
            .sum();
        // The fractions are sums of step lengths over the window: they add up to 1 to
        // rounding (a few hundred steps, each rounding by an ulp of 1e-5 s).
        assert!(
            (sum - 1.0).abs() < 1e-9,
            "pad {} fractions sum to {sum}",
            k + 1
        );
        for e in [
            "bridge_formed",
            "touched_disk",
            "left_disk",
            "left_film",
            "reentered_film",
            "bridge_ruptured",
        ] {
            assert!(
                p["events"][e].is_u64(),
                "pad {} has no event count {e}",
                k + 1
            );
        }
    }
    // The full parameters read back as the run's.
    let params: Params = serde_json::from_value(s["params"].clone()).unwrap();
    assert_eq!(params.solver.policy, hdi::slider::Policy::Adaptive);
    assert_eq!(params.solver.duration.to_bits(), 2e-5f64.to_bits());

    let mut csv = csv::Reader::from_path(out.join("trajectory.csv")).unwrap();
    let header: Vec<String> = csv.headers().unwrap().iter().map(str::to_owned).collect();
    let mut expected: Vec<String> = ["t_s", "z_m", "pitch_rad", "roll_rad"]
        .map(str::to_owned)
        .to_vec();
    for i in 1..=3 {
        for c in ["gap", "disk", "regime", "fz", "pc"] {
            let unit = match c {
                "gap" | "disk" => "_m",
                "fz" => "_N",
                "pc" => "_Pa",
                _ => "",
            };
            expected.push(format!("{c}{i}{unit}"));
        }
    }
    assert_eq!(header, expected);
    let rows: Vec<csv::StringRecord> = csv.records().map(Result::unwrap).collect();
    // One row per output sample: 20 µs every 10 ns, both ends included.
    assert_eq!(rows.len(), 2001);
    assert_eq!(s["samples"], 2001);
    let t_last: f64 = rows[2000][0].parse().unwrap();
    approx::assert_relative_eq!(t_last, 2e-5, max_relative = 1e-12);
    assert!(["flying", "diving", "contacting", "jumping"].contains(&&rows[5][6]));

    let svg = std::fs::read_to_string(out.join("trajectory.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("<text") && svg.contains("time t [µs]") && svg.contains("gap g1 [nm]"));
    assert!(svg.len() < 2_000_000);
}

#[test]
fn set_changes_what_the_summary_says() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    assert!(simulate(&a, &[]).status.success());
    let o = simulate(
        &b,
        &["--set", "suspension.load=2e-3", "--set", "surface.seed=7"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let (sa, sb) = (json(&a.join("summary.json")), json(&b.join("summary.json")));
    assert_eq!(sa["params"]["suspension"]["load"], 1e-3);
    assert_eq!(sb["params"]["suspension"]["load"], 2e-3);
    assert_eq!(
        (sa["seed"].as_u64(), sb["seed"].as_u64()),
        (Some(1), Some(7))
    );
    // Twice the load on another disk: another maximum pressure.
    assert_ne!(sa["max_contact_pressure"], sb["max_contact_pressure"]);
}

/// Runs `args`, expects exit code 2 and a one-line message containing every `needle`,
/// and nothing written to `out`, not even an empty folder.
fn refused(args: &[&str], needles: &[&str], out: &Path) {
    let o = hdi(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {e:?} does not name {n:?}");
    }
    assert!(!out.exists(), "{args:?} left {}", out.display());
}

#[test]
fn bad_input_exits_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    // An unknown key, with the keys of its section.
    refused(
        &["simulate", "--out", o, "--set", "slider.mas=1e-6"],
        &["slider.mas", "mass"],
        &out,
    );
    // A value out of range, with the valid range.
    refused(
        &["simulate", "--out", o, "--set", "slider.mass=-1"],
        &["slider.mass", "> 0"],
        &out,
    );
    // A value of the wrong type or an unknown choice.
    refused(
        &["simulate", "--out", o, "--set", "surface.rms=big"],
        &["surface.rms", "f64"],
        &out,
    );
    refused(
        &["simulate", "--out", o, "--set", "solver.policy=fast"],
        &["solver.policy", "paper", "adaptive"],
        &out,
    );
    // A config that cannot be read.
    let missing = dir.path().join("missing.toml");
    refused(
        &[
            "simulate",
            "--out",
            o,
            "--config",
            missing.to_str().unwrap(),
        ],
        &["missing.toml", "cannot read"],
        &out,
    );
    // Keys of a config file are named with their line.
    let cfg = dir.path().join("run.toml");
    std::fs::write(
        &cfg,
        "[surface]\nrms = 1e-9\n\n[solver]\npolicy = \"adaptive\"\nduraton = 1e-4\n",
    )
    .unwrap();
    refused(
        &["simulate", "--out", o, "--config", cfg.to_str().unwrap()],
        &["run.toml:6", "solver.duraton", "duration"],
        &out,
    );
    std::fs::write(&cfg, "[surface]\nrms = 1e-9\nlambda_star = 0\n").unwrap();
    refused(
        &["surface", "--out", o, "--config", cfg.to_str().unwrap()],
        &["run.toml:3", "surface.lambda_star", ">= 1"],
        &out,
    );
    // A height file that does not exist.
    refused(
        &[
            "surface",
            "--out",
            o,
            "--set",
            "surface.kind=file",
            "--set",
            "surface.path=nowhere.npy",
        ],
        &["surface.path", "nowhere.npy"],
        &out,
    );
}

#[test]
fn an_unwritable_output_directory_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "not a directory").unwrap();
    let o = hdi(&[
        "simulate",
        "--quiet",
        "--out",
        file.join("out").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("output directory"), "{}", stderr(&o));
}

#[test]
fn surface_writes_the_grid_its_statistics_and_its_picture() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("disk");
    let o = hdi(&[
        "surface",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "surface.nx=128",
        "--set",
        "surface.ny=96",
        "--set",
        "surface.seed=3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let grid = hdi::surface::Surface::read_npy(&out.join("surface.npy"), 2e-6, 2e-6).unwrap();
    assert_eq!((grid.nx(), grid.ny()), (128, 96));
    let s = json(&out.join("surface_stats.json"));
    assert_eq!(s["kind"], "random");
    assert_eq!(s["grid"]["nx"], 128);
    assert_eq!(s["target"]["rms"], 1e-9);
    // λ = λ* Δx; serde_json's default float parser may be one ulp off the written value.
    approx::assert_relative_eq!(
        s["target"]["correlation_length"].as_f64().unwrap(),
        10.0 * 2e-6,
        max_relative = 4.0 * f64::EPSILON
    );
    // The generator rescales to exactly σ (hdi-surface's contract): to rounding.
    approx::assert_relative_eq!(
        s["measured"]["rms"].as_f64().unwrap(),
        1e-9,
        max_relative = 1e-12
    );
    for key in [
        "skewness",
        "kurtosis",
        "correlation_length_x",
        "correlation_length_y",
    ] {
        assert!(s["measured"][key].is_f64(), "no measured {key}");
    }
    let acf = s["acf"].as_array().unwrap();
    assert_eq!(acf[0]["lag_cells"], 0);
    assert_eq!(acf[0]["measured_x"], 1.0);
    assert!(
        acf.iter()
            .any(|r| r["lag_cells"] == 10 && r["target_x"].is_f64())
    );
    let svg = std::fs::read_to_string(out.join("surface.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("lag ℓ [µm]"));
    assert!(svg.len() < 2_000_000);

    // The grid written is the run's disk: a file surface of it reads the same heights.
    let o = hdi(&[
        "surface",
        "--out",
        dir.path().join("again").to_str().unwrap(),
        "--set",
        "surface.kind=file",
        "--set",
        &format!("surface.path={}", out.join("surface.npy").display()),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let again =
        hdi::surface::Surface::read_npy(&dir.path().join("again/surface.npy"), 2e-6, 2e-6).unwrap();
    assert_eq!(again.heights(), grid.heights());
}

#[test]
fn help_has_an_example() {
    let o = hdi(&["simulate", "--help"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("hdi simulate --out out/") && text.contains("--set"),
        "{text}"
    );
}

#[test]
fn the_calibrated_preset_prints_the_calibrated_parameters() {
    let o = hdi(&["params", "--preset", "calibrated"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let back: Params = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
    assert_eq!(back, Params::paper_calibrated());
    // --set comes on top of the preset (bit-exact: the values read back exactly).
    let o = hdi(&[
        "params",
        "--preset",
        "calibrated",
        "--set",
        "contact.friction=0.2",
    ]);
    let back: Params = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
    let mut want = Params::paper_calibrated();
    want.contact.friction = 0.2;
    assert_eq!(back, want);
}

/// `hdi params --preset NAME` prints `preset`, and the Table I config `study` is the
/// preset written out (and the adaptive policy), so that it runs without `--preset`;
/// but for the mass and the damping ratio, which its design varies, over ranges centred
/// on the preset's values (geometric centres, to `centre_tolerance`).
fn preset_and_its_study_config_agree(
    name: &str,
    preset: &Params,
    study: &str,
    centre_tolerance: f64,
) {
    let o = hdi(&["params", "--preset", name]);
    assert!(o.status.success(), "{}", stderr(&o));
    let back: Params = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
    assert_eq!(&back, preset, "{name}");
    let config = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../studies")
        .join(study);
    let loaded = hdi::config::load_except(Some(&config), &[], &["design"]).unwrap();
    let mut want = preset.clone();
    want.slider.mass = loaded.slider.mass;
    want.contact.damping_ratio = loaded.contact.damping_ratio;
    want.solver.policy = hdi::slider::Policy::Adaptive;
    assert_eq!(loaded, want, "{study}");
    let text = std::fs::read_to_string(&config).unwrap();
    let hdi::study::Design::Lhs { ranges, .. } = hdi::study::Design::from_toml_str(&text).unwrap()
    else {
        panic!("{study} is a Latin hypercube");
    };
    for (factor, value) in [
        (hdi::study::Factor::Mass, preset.slider.mass),
        (
            hdi::study::Factor::DampingRatio,
            preset.contact.damping_ratio,
        ),
    ] {
        let [lo, hi] = ranges[&factor];
        let centre = (lo * hi).sqrt();
        assert!(
            (centre / value - 1.0).abs() < centre_tolerance,
            "{study}, {factor}: {centre} vs {value}"
        );
    }
}

#[test]
fn the_fitted_preset_prints_the_fitted_parameters_and_its_study_config_holds_them() {
    // The bounds of table1-fitted.toml are written to three digits: centres to 1e-3.
    let fitted = Params::paper_fitted();
    preset_and_its_study_config_agree("fitted", &fitted, "table1-fitted.toml", 1e-3);
}

#[test]
fn the_no_tip_preset_is_the_no_tip_search_s_best_and_its_study_config_holds_it() {
    // table1-no-tip.toml is the search's best.toml, its bounds the candidate's value
    // times and over √50 to 17 digits: the centre is the value to a few ulps.
    let no_tip = Params::paper_no_tip();
    preset_and_its_study_config_agree("no-tip", &no_tip, "table1-no-tip.toml", 1e-14);
}

#[test]
fn every_preset_of_the_library_is_a_preset_of_the_command_line() {
    for name in Params::PRESETS {
        let o = hdi(&["params", "--preset", name]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let back: Params = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
        assert_eq!(Some(back), Params::preset(name), "{name}");
    }
}

#[test]
fn a_run_whose_disk_cannot_fit_in_memory_exits_2_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("big");
    // 1 s at 10 m/s is 10 m of track: a 5e6 × 500 grid, past the 2^28-node limit.
    let o = hdi(&[
        "simulate",
        "--quiet",
        "--set",
        "solver.duration=1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("solver.duration"), "{}", stderr(&o));
    assert!(!out.join("summary.json").exists());
}
