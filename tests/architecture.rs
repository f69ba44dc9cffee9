//! ARCHITECTURE.md tells the truth about the crates: its list of arrows is exactly the
//! normal dependencies between workspace crates that `cargo metadata` reports, the
//! binary depends on the facade alone, and no library carries a file format, a plot or
//! a progress bar by default (issue 12).

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

/// The workspace's packages and, for each, its dependencies: (name, kind, optional).
fn metadata() -> BTreeMap<String, Vec<(String, Option<String>, bool)>> {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version=1", "--no-deps", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut packages = BTreeMap::new();
    for p in m["packages"].as_array().unwrap() {
        let deps = p["dependencies"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| {
                (
                    d["name"].as_str().unwrap().to_owned(),
                    d["kind"].as_str().map(str::to_owned),
                    d["optional"].as_bool().unwrap(),
                )
            })
            .collect();
        packages.insert(p["name"].as_str().unwrap().to_owned(), deps);
    }
    packages
}

/// The crates named in backticks in `text`, in order.
fn crates_in(text: &str) -> Vec<String> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .filter(|w| w.starts_with("hdi"))
        .map(str::to_owned)
        .collect()
}

/// The arrows of ARCHITECTURE.md's list: `- \`a\` → \`b\`, \`c\`` lines.
fn documented_arrows() -> (BTreeSet<(String, String)>, BTreeSet<String>) {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/ARCHITECTURE.md")).unwrap();
    let mut arrows = BTreeSet::new();
    let mut leaves = BTreeSet::new();
    for line in text.lines().filter(|l| l.starts_with("- `hdi")) {
        let Some((from, to)) = line.split_once('→') else {
            continue;
        };
        if to.contains("nothing of the workspace") {
            leaves.extend(crates_in(from));
            continue;
        }
        let from = crates_in(from);
        assert_eq!(from.len(), 1, "one crate before the arrow: {line}");
        let from = &from[0];
        for t in crates_in(to) {
            arrows.insert((from.clone(), t));
        }
    }
    (arrows, leaves)
}

#[test]
fn the_documented_arrows_are_the_dependencies() {
    let packages = metadata();
    let workspace: BTreeSet<&String> = packages.keys().collect();
    let mut actual = BTreeSet::new();
    for (name, deps) in &packages {
        for (dep, kind, _) in deps {
            if kind.is_none() && workspace.contains(dep) && dep != name {
                actual.insert((name.clone(), dep.clone()));
            }
        }
    }
    let (documented, leaves) = documented_arrows();
    assert_eq!(
        documented, actual,
        "ARCHITECTURE.md's arrows against cargo metadata"
    );
    // The leaves have no workspace dependency at all.
    assert_eq!(
        leaves,
        ["hdi-surface", "hdi-hertz", "hdi-ode"]
            .map(str::to_owned)
            .into()
    );
    for leaf in &leaves {
        assert!(actual.iter().all(|(from, _)| from != leaf), "{leaf}");
    }
    // The binary goes through the facade alone.
    let cli: Vec<&String> = actual
        .iter()
        .filter(|(from, _)| from == "hdi-cli")
        .map(|(_, to)| to)
        .collect();
    assert_eq!(cli, ["hdi-sim"]);
}

#[test]
fn libraries_carry_no_format_plot_or_progress_bar_by_default() {
    // serde and serde_json are not here: a study's identity is its runs' parameters
    // serialised, so hdi-study needs them by default (ARCHITECTURE.md says why).
    let heavy = ["indicatif", "plotters", "toml", "clap", "documented"];
    for (name, deps) in metadata() {
        if name == "hdi-cli" || name == "hdi-suite" {
            continue;
        }
        for (dep, kind, optional) in deps {
            if kind.is_none() && heavy.contains(&dep.as_str()) {
                assert!(optional, "{name} depends on {dep} by default");
            }
        }
    }
}
