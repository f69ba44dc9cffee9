//! End-to-end test of `hdi calibrate` (issue 18): a small search over two parameters,
//! its record, its best candidate as a study config that reproduces the candidate on
//! its own, and a rerun that resumes without running anything again.

use std::path::Path;

mod common;
use common::{hdi, stderr};

/// Two stages of two candidates, each a Latin hypercube of 32 runs of 0.2 ms (adaptive
/// steps). σ is held to 0.8–1.4 nm so that about a third of the runs bounce within the
/// fit's 0 < z1max < 10 nm (ten to twelve of 32, more than the regression's nine
/// unknowns), and every candidate gets a Table I.
const SEARCH: &str = r#"
[search]
stages = 2
candidates = 2
shrink = 0.4
seed = 5
log = ["design.mass"]

[search.ranges]
"design.mass" = [0.1e-6, 1e-6]
"contact.friction" = [0.05, 0.3]

[design]
kind = "lhs"
seed = 2026
runs = 32
ranges = { rms = [0.8, 1.4] }

[solver]
policy = "adaptive"
duration = 2e-4
settle_time = 1e-4
"#;

/// The lines of a CSV file without their last column (a wall time, which varies).
fn rows(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(head, _)| head).to_owned())
        .collect()
}

#[test]
fn a_small_search_records_its_candidates_and_its_best_reproduces_alone() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("search.toml");
    std::fs::write(&config, SEARCH).unwrap();
    let out = dir.path().join("out");
    let args = [
        "calibrate",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    let o = hdi(&args);
    assert!(o.status.success(), "{}", stderr(&o));

    // search.csv: a header and the four candidates, each with a score in range.
    let search = rows(&out.join("search.csv"));
    assert_eq!(search.len(), 5, "{search:?}");
    assert_eq!(
        search[0],
        "name,stage,index,contact.friction,design.mass,signs,r_z1max,r_pressure,distance"
    );
    let mut scored = Vec::new();
    for row in &search[1..] {
        let f: Vec<&str> = row.split(',').collect();
        let friction: f64 = f[3].parse().unwrap();
        let mass: f64 = f[4].parse().unwrap();
        assert!((0.05..=0.3).contains(&friction), "{row}");
        assert!((0.1e-6..=1e-6).contains(&mass), "{row}");
        let signs: u32 = f[5].parse().unwrap();
        let r: f64 = f[6].parse().unwrap();
        assert!(signs <= 16 && (0.0..=1.0).contains(&r), "{row}");
        scored.push((f[0].to_owned(), signs, friction));
    }
    // The best has the most signs that agree with the paper's (the first criterion).
    let line = stderr(&o);
    let best = line
        .lines()
        .find_map(|l| l.strip_prefix("best "))
        .and_then(|l| l.split(':').next())
        .unwrap_or_else(|| panic!("no best line in {line}"))
        .to_owned();
    let top = scored.iter().map(|s| s.1).max().unwrap();
    let (_, best_signs, best_friction) = scored.iter().find(|s| s.0 == best).unwrap();
    assert_eq!(*best_signs, top, "{scored:?}");

    // best.toml is a study config that runs alone and gives the best candidate's runs,
    // bit for bit (the same design, seeds and parameters).
    let text = std::fs::read_to_string(out.join("best.toml")).unwrap();
    assert!(
        text.contains(&format!("friction = {best_friction}")),
        "{text}"
    );
    let again = dir.path().join("again");
    let o = hdi(&[
        "study",
        "--quiet",
        "--config",
        out.join("best.toml").to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let candidate = out.join("candidates").join(&best).join("runs.csv");
    assert_eq!(rows(&again.join("runs.csv")), rows(&candidate));

    // A rerun resumes: every candidate's study is complete, so nothing runs again and
    // the record is the same.
    let before: Vec<Vec<u8>> = scored
        .iter()
        .map(|s| std::fs::read(out.join("candidates").join(&s.0).join("runs.csv")).unwrap())
        .collect();
    let o = hdi(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows(&out.join("search.csv")), search);
    for (s, bytes) in scored.iter().zip(&before) {
        let now = std::fs::read(out.join("candidates").join(&s.0).join("runs.csv")).unwrap();
        assert_eq!(&now, bytes, "{} ran again", s.0);
    }
}
