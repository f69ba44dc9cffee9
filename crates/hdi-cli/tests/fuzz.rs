//! The command line against hostile input (issue 16): for every key of `hdi params`
//! each of NaN, inf, −inf, 0, −1, 1e−300, 1e300, an empty value, a value of the wrong
//! type and a value with a line break; malformed configs, `.npy` files and study
//! designs. Every case runs the binary once, in its own folder, cases in parallel,
//! each with a time bound; each must exit 0 or 2 (never panic, abort, hang or exit 1),
//! print one line on error, and leave no partial output: after an error no output
//! folder and no temporary, after a success exactly the command's files.
//!
//! Run by `.ci/run` (its "fuzz" step, under a minute on 2 cores):
//! `cargo test --release -p hdi-cli --test fuzz -- --ignored --nocapture`. It prints
//! the table of outcomes. A case marked [`Case::known`] is one whose fix is elsewhere
//! (the study's, issue 16's lead): it is reported, not failed, and reported again
//! when it starts to pass, so that its mark can go.
//!
//! To add a case, push a [`Case`] in one of the `*_cases` functions. With
//! `HDI_FUZZ_VERBOSE=1` set, every case's outcome and message is printed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use hdi::config::keys;
use hdi::slider::Params;

/// Most wall time one case may take before it counts as a hang.
const TIME_BOUND: Duration = Duration::from_secs(20);

/// The arguments that make every `simulate` case short: 2 µs of adaptive steps on a
/// small disk, and a memory budget, so that a case accepted runs in milliseconds.
const SHORT: [&str; 10] = [
    "--set",
    "solver.duration=2e-6",
    "--set",
    "solver.settle_time=1e-6",
    "--set",
    "solver.policy=adaptive",
    "--set",
    "surface.nx=96",
    "--set",
    "surface.ny=96",
];

/// The memory budget of every case.
const MEMORY: [&str; 2] = ["--max-memory", "1G"];

/// The files a successful `simulate` writes.
const SIMULATE_FILES: &[&str] = &["summary.json", "trajectory.csv", "trajectory.svg"];

/// The files a successful `surface` writes.
const SURFACE_FILES: &[&str] = &["surface.npy", "surface.svg", "surface_stats.json"];

/// What a successful command leaves in its output folder.
#[derive(Clone, Copy)]
enum Outputs {
    /// No output folder (`hdi params`).
    None,
    /// Exactly these files.
    Exactly(&'static [&'static str]),
    /// At least these, with other files allowed (a study's, which depend on its design).
    AtLeast(&'static [&'static str]),
}

/// One run of the binary.
struct Case {
    /// A short name for the table.
    name: String,
    /// The arguments; the output folder is `out` in the case's folder.
    args: Vec<String>,
    /// Files to make in the case's folder first: (name, bytes).
    files: Vec<(String, Vec<u8>)>,
    /// What a success writes into `out`.
    outputs: Outputs,
    /// Files in `out` before the run (an earlier run's), which an error must leave as
    /// they were: (name, bytes).
    before: Vec<(String, Vec<u8>)>,
    /// Words the command's stderr must hold one of (what a refusal or a warning names).
    says: Vec<&'static str>,
    /// A failure known on this branch whose fix lies elsewhere (the study's).
    known: Option<&'static str>,
}

impl Case {
    fn new(name: impl Into<String>, args: &[&str], outputs: Outputs) -> Case {
        Case {
            name: name.into(),
            args: args.iter().map(|s| (*s).to_owned()).collect(),
            files: Vec::new(),
            outputs,
            before: Vec::new(),
            says: Vec::new(),
            known: None,
        }
    }

    fn file(mut self, name: &str, bytes: impl Into<Vec<u8>>) -> Case {
        self.files.push((name.to_owned(), bytes.into()));
        self
    }

    fn before(mut self, name: &str, bytes: impl Into<Vec<u8>>) -> Case {
        self.before.push((name.to_owned(), bytes.into()));
        self
    }

    fn says(mut self, any_of: &[&'static str]) -> Case {
        self.says.extend_from_slice(any_of);
        self
    }

    #[allow(
        dead_code,
        reason = "marks a case whose fix lies elsewhere; none is marked now"
    )]
    fn known(mut self, why: &'static str) -> Case {
        self.known = Some(why);
        self
    }
}

/// How a case ended.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
enum Outcome {
    /// Exit 0, its files and nothing else.
    Success,
    /// Exit 2 with one line on stderr, nothing left behind.
    CleanError,
    /// Exit 101.
    Panic,
    /// Killed at the time bound.
    Hang,
    /// Ended by a signal (SIGABRT of an allocation failure, SIGSEGV of a stack
    /// overflow).
    Abort,
    /// Exit 1 or another code: a failure of the run on input that should be refused
    /// or run.
    OtherExit,
    /// An error of more than one line, or not starting `error: `.
    Unclean,
    /// Files left that should not be.
    Partial,
    /// A message without what it must name (a key silently dropped, a wrong line).
    Unsaid,
}

impl Outcome {
    fn is_good(&self) -> bool {
        matches!(self, Outcome::Success | Outcome::CleanError)
    }
}

/// Runs one case in `dir`: its outcome and what it said.
fn run(case: &Case, dir: &Path) -> (Outcome, String) {
    std::fs::create_dir_all(dir).unwrap();
    for (name, bytes) in &case.files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    if !case.before.is_empty() {
        std::fs::create_dir_all(dir.join("out")).unwrap();
        for (name, bytes) in &case.before {
            std::fs::write(dir.join("out").join(name), bytes).unwrap();
        }
    }
    let log = dir.with_extension("stderr");
    let mut child = Command::new(env!("CARGO_BIN_EXE_hdi"))
        .args(&case.args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .expect("the hdi binary runs");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if start.elapsed() > TIME_BOUND {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let stderr = String::from_utf8_lossy(&std::fs::read(&log).unwrap()).into_owned();
    let said = stderr.chars().take(300).collect::<String>();
    let Some(status) = status else {
        return (Outcome::Hang, said);
    };
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt as _;
        if let Some(signal) = status.signal() {
            return (Outcome::Abort, format!("signal {signal}: {said}"));
        }
    }
    let left = leftovers(dir, case, status.code() == Some(0));
    let outcome = match status.code() {
        Some(0) if left.is_empty() => Outcome::Success,
        Some(2) if !left.is_empty() => Outcome::Partial,
        Some(0) => Outcome::Partial,
        Some(2) if stderr.lines().count() == 1 && stderr.starts_with("error: ") => {
            Outcome::CleanError
        }
        Some(2) => Outcome::Unclean,
        Some(101) => Outcome::Panic,
        _ => Outcome::OtherExit,
    };
    let outcome = if outcome.is_good()
        && !case.says.is_empty()
        && !case.says.iter().any(|w| stderr.contains(w))
    {
        Outcome::Unsaid
    } else {
        outcome
    };
    let said = if left.is_empty() {
        said
    } else {
        format!("left {left:?}; {said}")
    };
    (outcome, said)
}

/// What is in `dir` that should not be: temporaries anywhere, an output folder after
/// an error, or other files than the command's after a success.
fn leftovers(dir: &Path, case: &Case, success: bool) -> Vec<String> {
    let outputs = case.outputs;
    let mut bad = Vec::new();
    let temporary = |name: &str| name.starts_with(".hdi-") || name.ends_with(".tmp");
    let names = |d: &Path| -> Vec<String> {
        std::fs::read_dir(d)
            .map(|r| {
                r.flatten()
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default()
    };
    for name in names(dir) {
        if temporary(&name) {
            bad.push(name);
        }
    }
    let out = dir.join("out");
    if !case.before.is_empty() && !success {
        // An error leaves the earlier run's files as they were, and nothing else.
        let mut have = names(&out);
        have.sort();
        let mut want: Vec<String> = case.before.iter().map(|b| b.0.clone()).collect();
        want.sort();
        if have != want
            || case
                .before
                .iter()
                .any(|(n, b)| std::fs::read(out.join(n)).ok().as_ref() != Some(b))
        {
            bad.push(format!("out/ changed: {have:?}"));
        }
        return bad;
    }
    match (out.exists(), success, outputs) {
        (false, _, Outputs::None) | (false, false, _) => {}
        (true, false, _) | (true, _, Outputs::None) => bad.push("out/".to_owned()),
        (false, true, _) => bad.push("(no out/)".to_owned()),
        (true, true, Outputs::Exactly(want) | Outputs::AtLeast(want)) => {
            let mut have = names(&out);
            have.sort();
            let exact = matches!(outputs, Outputs::Exactly(_));
            for name in &have {
                if temporary(name) || (exact && !want.contains(&name.as_str())) {
                    bad.push(format!("out/{name}"));
                }
            }
            for w in want {
                if !have.iter().any(|h| h == w) {
                    bad.push(format!("(no out/{w})"));
                }
            }
        }
    }
    bad
}

/// The kind of value a key takes, from the baseline with every optional key set.
fn key_types() -> BTreeMap<String, &'static str> {
    let mut p = Params::paper_baseline();
    p.slider.inertia_pitch = Some(1e-12);
    p.slider.inertia_roll = Some(1e-12);
    p.lubricant.filling_angle = Some(1e-3);
    p.contact.damping_mass = Some(1e-6);
    p.surface.path = Some("disk.npy".into());
    p.surface.nx = Some(64);
    p.surface.ny = Some(64);
    let json = serde_json::to_value(&p).unwrap();
    let mut types = BTreeMap::new();
    for (section, table) in json.as_object().unwrap() {
        for (name, v) in table.as_object().unwrap() {
            let t = match v {
                serde_json::Value::Number(n) if n.is_f64() => "float",
                serde_json::Value::Number(_) => "integer",
                serde_json::Value::Bool(_) => "bool",
                serde_json::Value::String(_) => "string",
                _ => "array",
            };
            types.insert(format!("{section}.{name}"), t);
        }
    }
    for k in 0..3 {
        for c in ["x", "y"] {
            types.insert(format!("slider.pads[{k}].{c}"), "float");
        }
    }
    types
}

/// A value of the wrong type for a key of type `t`.
fn wrong_type(t: &str) -> &'static str {
    match t {
        "float" | "integer" => "\"text\"",
        "bool" => "\"yes\"",
        "string" => "[1.5]",
        _ => "1.5",
    }
}

/// Every key's ten hostile values, for `simulate` (and `surface` for the surface's
/// keys).
fn key_cases() -> Vec<Case> {
    let types = key_types();
    let mut out = Vec::new();
    for (key, t) in &types {
        assert!(
            key.contains('[') || keys().iter().any(|k| &k.dotted() == key),
            "{key} is not a key of hdi params"
        );
        let values = [
            "nan".to_owned(),
            "inf".to_owned(),
            "-inf".to_owned(),
            "0".to_owned(),
            "-1".to_owned(),
            "1e-300".to_owned(),
            "1e300".to_owned(),
            String::new(),
            wrong_type(t).to_owned(),
            "1\nsurface.seed=5".to_owned(),
        ];
        for v in &values {
            let set = format!("{key}={v}");
            let label = format!("--set {}", set.escape_default());
            let mut args = vec!["simulate", "--quiet", "--out", "out"];
            args.extend(MEMORY);
            args.extend(SHORT);
            args.extend(["--set", set.as_str()]);
            out.push(Case::new(
                format!("simulate {label}"),
                &args,
                Outputs::Exactly(SIMULATE_FILES),
            ));
            if key.starts_with("surface.") {
                let mut args = vec!["surface", "--out", "out"];
                args.extend(MEMORY);
                args.extend(SHORT);
                args.extend(["--set", set.as_str()]);
                out.push(Case::new(
                    format!("surface {label}"),
                    &args,
                    Outputs::Exactly(SURFACE_FILES),
                ));
            }
        }
    }
    // The sinusoid's keys again on a sinusoidal disk, which uses them.
    for key in [
        "surface.amplitude",
        "surface.wavelength",
        "surface.amplitude_y",
        "surface.wavelength_y",
    ] {
        for v in [
            "nan", "inf", "-inf", "0", "-1", "1e-300", "1e300", "", "\"text\"",
        ] {
            let set = format!("{key}={v}");
            for (command, files) in [("simulate", SIMULATE_FILES), ("surface", SURFACE_FILES)] {
                let mut args = vec![command, "--out", "out"];
                args.extend(MEMORY);
                args.extend(SHORT);
                args.extend(["--set", "surface.kind=sinusoidal", "--set", set.as_str()]);
                out.push(Case::new(
                    format!("{command} (sinusoidal) --set {}", set.escape_default()),
                    &args,
                    Outputs::Exactly(files),
                ));
            }
        }
    }
    // The solver's keys again under the paper policy, whose steps they set.
    for (key, t) in types.iter().filter(|(k, _)| k.starts_with("solver.")) {
        for v in [
            "nan",
            "inf",
            "-inf",
            "0",
            "-1",
            "1e-300",
            "1e300",
            "",
            wrong_type(t),
        ] {
            let set = format!("{key}={v}");
            let mut args = vec!["simulate", "--quiet", "--out", "out"];
            args.extend(MEMORY);
            args.extend(SHORT);
            args.extend(["--set", "solver.policy=paper", "--set", set.as_str()]);
            out.push(Case::new(
                format!("simulate (paper policy) --set {}", set.escape_default()),
                &args,
                Outputs::Exactly(SIMULATE_FILES),
            ));
        }
    }
    // Every key once through `hdi params` too.
    for key in types.keys() {
        out.push(Case::new(
            format!("params --set {key}=1e300"),
            &["params", "--set", &format!("{key}=1e300")],
            Outputs::None,
        ));
    }
    out
}

/// A `simulate` of `config.toml` holding `text`, short by `--set` (which comes after
/// the config: a case's own keys must be others than [`SHORT`]'s).
fn with_config(name: &str, text: impl Into<Vec<u8>>) -> Case {
    let mut args = vec![
        "simulate",
        "--quiet",
        "--out",
        "out",
        "--config",
        "config.toml",
    ];
    args.extend(MEMORY);
    args.extend(SHORT);
    Case::new(
        format!("config: {name}"),
        &args,
        Outputs::Exactly(SIMULATE_FILES),
    )
    .file("config.toml", text)
}

/// A `simulate` of `config.toml` holding `text` alone (it sets the run's length).
fn config_alone(name: &str, text: impl Into<Vec<u8>>) -> Case {
    let mut args = vec![
        "simulate",
        "--quiet",
        "--out",
        "out",
        "--config",
        "config.toml",
    ];
    args.extend(MEMORY);
    Case::new(
        format!("config: {name}"),
        &args,
        Outputs::Exactly(SIMULATE_FILES),
    )
    .file("config.toml", text)
}

/// The run of [`SHORT`], as a config's `[solver]` table.
const SHORT_SOLVER: &str = "[solver]\npolicy = \"adaptive\"\nduration = 2e-6\nsettle_time = 1e-6\n";

/// Malformed (and a few valid) config files.
fn config_cases() -> Vec<Case> {
    let deep = format!("a = {}{}\n", "[".repeat(100_000), "]".repeat(100_000));
    let deep_tables = format!("[{}a]\nb = 1\n", "a.".repeat(50_000));
    let big_path = format!(
        "[surface]\nkind = \"file\"\npath = \"{}\"\n",
        "p".repeat(5_000_000)
    );
    let big_value = format!("[slider]\nmass = \"{}\"\n", "9".repeat(100_000));
    let mut cases = vec![
        with_config("empty", ""),
        with_config("truncated table", "[slider\nmass = 1e-6\n"),
        with_config("binary", vec![0xff, 0xfe, 0x00, 0x81, b'\n', 0x80]),
        with_config("nul byte", "[slider]\nmass = 1.6e-6\0\n"),
        with_config("bom", "\u{feff}[slider]\nmass = 1.6e-6\n"),
        with_config("crlf", "[slider]\r\nmass = 1.6e-6\r\n"),
        with_config("section as a value", "slider = 5\n"),
        with_config("unknown section", "[sliderx]\nmass = 1e-6\n"),
        with_config("unknown key", "[slider]\nmasss = 1e-6\n"),
        with_config("duplicate key", "[slider]\nmass = 1e-6\nmass = 2e-6\n"),
        with_config("deeply nested array", deep),
        with_config("deeply dotted table", deep_tables),
        with_config("5 MB path", big_path),
        with_config("100 KB value", big_value),
        with_config("datetime", "[contact]\nfriction = 1979-05-27T07:32:00Z\n"),
        with_config(
            "pads of two",
            "[slider]\npads = [{ x = 0.0, y = 0.0 }, { x = 1e-4, y = 0.0 }]\n",
        ),
        with_config("pads not tables", "[slider]\npads = [1, 2, 3]\n"),
        with_config("array for a float", "[contact]\nfriction = [1, 2, 3]\n"),
        with_config("table for a float", "[contact]\nfriction = { a = 1 }\n"),
        with_config("file kind without path", "[surface]\nkind = \"file\"\n"),
        with_config(
            "file is /dev/zero",
            "[surface]\nkind = \"file\"\npath = \"/dev/zero\"\n",
        ),
        with_config(
            "file is a folder",
            "[surface]\nkind = \"file\"\npath = \".\"\n",
        ),
        with_config(
            "seed 2^64 - 1 bare",
            "[surface]\nseed = 18446744073709551615\n",
        ),
        with_config(
            "seed 2^64 - 1 string",
            "[surface]\nseed = \"18446744073709551615\"\n",
        ),
        with_config(
            "seed 2^64 string",
            "[surface]\nseed = \"18446744073709551616\"\n",
        ),
        with_config("seed hex", "[surface]\nseed = 0x7fffffffffffffff\n"),
        with_config("quoted key with newline", "[slider]\n\"ma\\nss\" = 1\n"),
        config_alone(
            "duration 1e-300",
            "[solver]\npolicy = \"adaptive\"\nduration = 1e-300\nsettle_time = 0.0\n",
        ),
        config_alone(
            "output interval 1e-13",
            format!("{SHORT_SOLVER}output_interval = 1e-16\n"),
        ),
        with_config("max_steps 0", "[solver]\nmax_steps = 0\n"),
        config_alone("max_steps 1", format!("{SHORT_SOLVER}max_steps = 1\n")),
        with_config(
            "chatter events 2^62",
            "[solver]\nchatter_max_events = 4611686018427387904\n",
        ),
        config_alone(
            "grid 16384 squared",
            format!("{SHORT_SOLVER}[surface]\nnx = 16384\nny = 16384\n"),
        ),
        config_alone(
            "grid 2^40 nodes",
            format!("{SHORT_SOLVER}[surface]\nnx = 1099511627776\nny = 4\n"),
        ),
        config_alone(
            "duration 1 s",
            "[solver]\npolicy = \"adaptive\"\nduration = 1.0\n",
        ),
        config_alone(
            "paper policy, 1 s",
            "[solver]\nduration = 1.0\n[surface]\nnx = 96\nny = 96\n",
        ),
    ];
    // The config is a folder, or missing.
    let mut args = vec!["simulate", "--quiet", "--out", "out", "--config", "."];
    args.extend(MEMORY);
    cases.push(Case::new(
        "config: a folder",
        &args,
        Outputs::Exactly(SIMULATE_FILES),
    ));
    args[5] = "missing.toml";
    cases.push(Case::new(
        "config: missing",
        &args,
        Outputs::Exactly(SIMULATE_FILES),
    ));
    cases
}

/// Bad arguments: output folders that cannot be made, memory budgets.
fn argument_cases() -> Vec<Case> {
    let simulate = |name: &str, extra: &[&str]| {
        let mut args = vec!["simulate", "--quiet"];
        args.extend(SHORT);
        args.extend(extra);
        Case::new(
            format!("arguments: {name}"),
            &args,
            Outputs::Exactly(SIMULATE_FILES),
        )
    };
    let long_name = "n".repeat(100_000);
    vec![
        simulate("out is a file", &["--out", "a-file"]).file("a-file", "x"),
        simulate("out below a file", &["--out", "a-file/out"]).file("a-file", "x"),
        simulate("out under /proc", &["--out", "/proc/hdi-fuzz/out"]),
        simulate("out of 100000 characters", &["--out", &long_name]),
        simulate("no out", &[]),
        simulate("max memory 1 byte", &["--out", "out", "--max-memory", "1"]),
        simulate(
            "max memory banana",
            &["--out", "out", "--max-memory", "banana"],
        ),
        simulate("max memory -1", &["--out", "out", "--max-memory", "-1"]),
        simulate(
            "max memory 1e30T",
            &["--out", "out", "--max-memory", "1e30T"],
        ),
        simulate("unknown flag", &["--out", "out", "--fast"]),
        simulate("set without =", &["--out", "out", "--set", "surface.rms"]),
        simulate(
            "set of 100000 characters",
            &["--out", "out", "--set", &format!("surface.rms={long_name}")],
        ),
        simulate(
            "key of 100000 characters",
            &["--out", "out", "--set", &format!("{long_name}=1")],
        ),
        simulate("preset unknown", &["--out", "out", "--preset", "fast"]),
        simulate(
            "preset calibrated (valid)",
            &["--out", "out", "--preset", "calibrated"],
        ),
    ]
}

/// The bytes of a version-1.0 `.npy` file with `header` and `data`.
fn npy(header: &str, data: &[u8]) -> Vec<u8> {
    let padded = format!("{header:<117}\n");
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&u16::try_from(padded.len()).unwrap().to_le_bytes());
    bytes.extend_from_slice(padded.as_bytes());
    bytes.extend_from_slice(data);
    bytes
}

/// A `<f8` C-order header of shape (ny, nx).
fn f8(ny: &str, nx: &str) -> String {
    format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({ny}, {nx}), }}")
}

/// A 96 × 96 grid of `height(i, j)`.
fn grid(height: impl Fn(usize, usize) -> f64) -> Vec<u8> {
    let mut data = Vec::new();
    for j in 0..96 {
        for i in 0..96 {
            data.extend_from_slice(&height(i, j).to_le_bytes());
        }
    }
    npy(&f8("96", "96"), &data)
}

/// `simulate` and `surface` over a file surface holding `bytes`.
fn with_npy(name: &str, bytes: Vec<u8>) -> Vec<Case> {
    let mut out = Vec::new();
    for (command, files) in [("simulate", SIMULATE_FILES), ("surface", SURFACE_FILES)] {
        let mut args = vec![command, "--out", "out"];
        if command == "simulate" {
            args.push("--quiet");
        }
        args.extend(MEMORY);
        args.extend(SHORT);
        args.extend([
            "--set",
            "surface.kind=file",
            "--set",
            "surface.path=disk.npy",
        ]);
        out.push(
            Case::new(
                format!("{command} npy: {name}"),
                &args,
                Outputs::Exactly(files),
            )
            .file("disk.npy", bytes.clone()),
        );
    }
    out
}

/// Malformed (and a few valid) `.npy` height files.
fn npy_cases() -> Vec<Case> {
    let zeros = |n: usize| vec![0u8; 8 * n];
    let mut version9 = npy(&f8("4", "4"), &zeros(16));
    version9[6] = 9;
    let mut long_header = npy(&f8("4", "4"), &zeros(16));
    long_header[8] = 0xff;
    long_header[9] = 0xff;
    let mut not_text = npy(&f8("4", "4"), &zeros(16));
    not_text[20] = 0xff;
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("empty", Vec::new()),
        ("not numpy", b"not numpy".to_vec()),
        ("magic only", b"\x93NUMPY".to_vec()),
        ("version 9", version9),
        ("header past the end", long_header),
        ("header not text", not_text),
        (
            "dtype <f4",
            npy(
                "{'descr': '<f4', 'fortran_order': False, 'shape': (4, 4), }",
                &[0; 64],
            ),
        ),
        (
            "no fortran_order",
            npy("{'descr': '<f8', 'shape': (4, 4), }", &zeros(16)),
        ),
        ("shape (0, 0)", npy(&f8("0", "0"), &[])),
        ("shape (1, 1)", npy(&f8("1", "1"), &zeros(1))),
        ("shape (2, 2)", npy(&f8("2", "2"), &zeros(4))),
        ("shape (3, 3)", npy(&f8("3", "3"), &zeros(9))),
        ("shape (-1, 5)", npy(&f8("-1", "5"), &zeros(5))),
        (
            "shape 3-D",
            npy(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (4, 4, 4), }",
                &zeros(64),
            ),
        ),
        (
            "shape past usize",
            npy(&f8("99999999999999999999", "1"), &zeros(1)),
        ),
        (
            "shape (100000, 100000), 64 bytes",
            npy(&f8("100000", "100000"), &zeros(8)),
        ),
        ("truncated data", npy(&f8("96", "96"), &zeros(100))),
        ("too much data", npy(&f8("4", "4"), &zeros(17))),
        ("NaN heights", grid(|_, _| f64::NAN)),
        (
            "inf heights",
            grid(|i, _| if i == 3 { f64::INFINITY } else { 0.0 }),
        ),
        ("1e300 heights", grid(|_, _| 1e300)),
        ("a 1 mm step", grid(|i, _| if i < 48 { 0.0 } else { 1e-3 })),
        (
            "a 1 nm checkerboard (valid)",
            grid(|i, j| if (i + j) % 2 == 0 { 1e-9 } else { -1e-9 }),
        ),
        (
            "a 10 µm checkerboard",
            grid(|i, j| if (i + j) % 2 == 0 { 1e-5 } else { -1e-5 }),
        ),
        ("flat 96 x 96 (valid)", grid(|_, _| 0.0)),
        (
            "gentle wave (valid)",
            grid(|i, _| 1e-9 * (i as f64 * std::f64::consts::TAU / 96.0).sin()),
        ),
        ("shape (4, 4), flat (valid)", npy(&f8("4", "4"), &zeros(16))),
    ];
    cases
        .into_iter()
        .flat_map(|(name, bytes)| with_npy(name, bytes))
        .collect()
}

/// The design of a tiny study: two short runs.
const STUDY: &str = r#"
[design]
kind = "grid"
seed = 1
factor = "rms"
levels = [1, 1.5]
replicates = 1

[solver]
policy = "adaptive"
duration = 2e-6
settle_time = 1e-6

[surface]
nx = 96
ny = 96
"#;

/// A `study` of `study.toml` holding `text`.
fn with_design(name: &str, text: impl Into<Vec<u8>>, extra: &[&str]) -> Case {
    let mut args = vec!["study", "--quiet", "--config", "study.toml", "--out", "out"];
    if !extra.contains(&"--threads") {
        args.extend(["--threads", "1"]);
    }
    args.extend(extra);
    Case::new(
        format!("study: {name}"),
        &args,
        Outputs::AtLeast(&["runs.csv"]),
    )
    .file("study.toml", text)
}

/// Malformed (and a valid) study designs.
fn study_cases() -> Vec<Case> {
    let design = |from: &str, to: &str| STUDY.replace(from, to);
    vec![
        with_design("valid", STUDY, &[]),
        with_design("no design", STUDY.replace("[design]", "[designx]"), &[]),
        with_design("design as a value", "design = 5\n", &[]),
        with_design(
            "unknown kind",
            design("kind = \"grid\"", "kind = \"spiral\""),
            &[],
        ),
        with_design(
            "unknown factor",
            design("factor = \"rms\"", "factor = \"colour\""),
            &[],
        ),
        with_design(
            "empty levels",
            design("levels = [1, 1.5]", "levels = []"),
            &[],
        ),
        with_design(
            "NaN level",
            design("levels = [1, 1.5]", "levels = [nan]"),
            &[],
        ),
        with_design(
            "negative level",
            design("levels = [1, 1.5]", "levels = [-1]"),
            &[],
        ),
        with_design(
            "1e300 level",
            design("levels = [1, 1.5]", "levels = [1e300]"),
            &[],
        ),
        with_design(
            "zero replicates",
            design("replicates = 1", "replicates = 0"),
            &[],
        ),
        with_design(
            "unknown key on line 6",
            "[design]\nkind = \"grid\"\nseed = 1\nfactor = \"rms\"\nlevels = [1]\ncolour = 3\n",
            &[],
        )
        .says(&["study.toml:6", "line 6"]),
        with_design(
            "100000000000 replicates",
            design("replicates = 1", "replicates = 100000000000"),
            &[],
        ),
        with_design(
            "LHS of 1000000000000 runs",
            "[design]\nkind = \"lhs\"\nseed = 1\nruns = 1000000000000\n",
            &[],
        ),
        with_design(
            "a factor the design sets, by --set",
            STUDY,
            &["--set", "surface.rms=1.2e-9"],
        )
        .says(&["surface.rms"]),
        with_design(
            "a factor the design sets, by a table",
            STUDY.replace("[surface]", "[surface]\nrms = 1.2e-9"),
            &[],
        )
        .says(&["surface.rms"]),
        with_design(
            "one run, no regression",
            design("levels = [1, 1.5]", "levels = [1]"),
            &[],
        ),
        with_design(
            "one level, three replicates",
            design(
                "levels = [1, 1.5]\nreplicates = 1",
                "levels = [1]\nreplicates = 3",
            ),
            &[],
        ),
        with_design(
            "bad model key",
            STUDY.replace("[surface]", "[surface]\nrmss = 1"),
            &[],
        ),
        with_design("bad --set", STUDY, &["--set", "surface.rms=1e300"]),
        with_design(
            "newline --set",
            STUDY,
            &["--set", "surface.rms=1e-9\nsurface.seed=2"],
        ),
        with_design("shard 2/2", STUDY, &["--shard", "2/2"]),
        with_design("threads 0", STUDY, &["--threads", "0"]),
        with_design("threads 100000", STUDY, &["--threads", "100000"]),
        with_design("shard slurm outside an array", STUDY, &["--shard", "slurm"]),
        with_design(
            "replicated lhs of too many runs",
            "[design]\nkind = \"lhs\"\nseed = 1\nruns = 1000000\nreplicates = 1000\n",
            &[],
        ),
        with_design(
            "shared surface",
            design("replicates = 1", "replicates = 1\nshared_surface = true"),
            &[],
        ),
        with_design("binary", vec![0xff, 0x00, 0xfe], &[]),
        with_design("corrupt runs.csv", STUDY, &[])
            .before("runs.csv", "index,seed\nnot,a,record\n\u{0}\n"),
    ]
}

#[test]
#[ignore = "run by .ci/run's fuzz step (cargo test --release --workspace --test fuzz -- --ignored)"]
fn hostile_input_exits_0_or_2_in_time_with_one_line_and_no_partial_output() {
    let mut cases = key_cases();
    cases.extend(config_cases());
    cases.extend(npy_cases());
    cases.extend(study_cases());
    cases.extend(argument_cases());
    let root = tempfile::tempdir().unwrap();
    let next = Mutex::new(0usize);
    let results: Mutex<Vec<(usize, Outcome, String)>> = Mutex::new(Vec::new());
    let start = Instant::now();
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| {
                loop {
                    let k = {
                        let mut n = next.lock().unwrap();
                        let k = *n;
                        *n += 1;
                        k
                    };
                    let Some(case) = cases.get(k) else { break };
                    let dir: PathBuf = root.path().join(format!("case{k}"));
                    let (outcome, said) = run(case, &dir);
                    results.lock().unwrap().push((k, outcome, said));
                    let _ = std::fs::remove_dir_all(&dir);
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|r| r.0);

    let mut table: BTreeMap<&str, [usize; 2]> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut known = Vec::new();
    let mut fixed = Vec::new();
    for (k, outcome, said) in &results {
        let case = &cases[*k];
        let group = case.name.split([' ', ':']).next().unwrap_or("?");
        let counts = table.entry(group).or_default();
        counts[0] += 1;
        if outcome.is_good() {
            counts[1] += 1;
        }
        match (outcome.is_good(), case.known) {
            (false, None) => failures.push(format!("{outcome:?}: {}: {said}", case.name)),
            (false, Some(why)) => {
                known.push(format!("{outcome:?}: {}: {why}; said {said}", case.name))
            }
            (true, Some(why)) => fixed.push(format!("{}: {why}", case.name)),
            (true, None) => {}
        }
    }
    println!(
        "\nfuzz: {} cases in {:.1} s on {workers} threads",
        results.len(),
        start.elapsed().as_secs_f64()
    );
    println!(
        "| cases | tried | successes | clean errors | panics | hangs | aborts | other exits | \
         unclean messages | unsaid | partial outputs |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let known_count = cases.iter().filter(|c| c.known.is_some()).count();
    for (label, marked) in [
        ("unmarked".to_owned(), false),
        (format!("marked (the lead's, {known_count})"), true),
    ] {
        let rows: Vec<&(usize, Outcome, String)> = results
            .iter()
            .filter(|r| cases[r.0].known.is_some() == marked)
            .collect();
        let count = |o: Outcome| rows.iter().filter(|r| r.1 == o).count();
        println!(
            "| {label} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            rows.len(),
            count(Outcome::Success),
            count(Outcome::CleanError),
            count(Outcome::Panic),
            count(Outcome::Hang),
            count(Outcome::Abort),
            count(Outcome::OtherExit),
            count(Outcome::Unclean),
            count(Outcome::Unsaid),
            count(Outcome::Partial)
        );
    }
    for (group, [n, good]) in &table {
        println!("  {group}: {good} of {n} good");
    }
    if std::env::var_os("HDI_FUZZ_VERBOSE").is_some() {
        for (k, outcome, said) in &results {
            println!(
                "{outcome:?}: {}: {}",
                cases[*k].name,
                said.replace('\n', " | ")
            );
        }
    }
    for k in &known {
        println!("known (not failed): {k}");
    }
    for f in &fixed {
        println!("now passes, remove its mark: {f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        results.len(),
        failures.join("\n")
    );
}
