//! A study's identity: what every run shares, the runs of its design and their
//! fingerprints, and the responses it records. A study folder keeps it in
//! `study.json`; resume and merge compare it, so that runs made with other parameters
//! are never joined.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::{Baseline, Design, Fingerprint, RunSpec, StudyError};

/// The file name of a study's manifest in its output directory.
pub const STUDY_JSON: &str = "study.json";

/// One run of a study's design, as its manifest records it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ManifestRun {
    /// Position in the design, from 0.
    pub index: usize,
    /// The run's surface seed.
    pub seed: u64,
    /// The fingerprint of everything the run runs with.
    pub fingerprint: Fingerprint,
    /// The eight factor values, SI, in the order of [`Factor::ALL`](crate::Factor::ALL).
    pub values: [f64; 8],
}

/// What a study is: the inputs its runs share, every run of its design, the responses
/// it records. Two studies with equal manifests make the same rows.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Manifest {
    /// Version of hdi-study that wrote it: compared too, so that rows of another
    /// build's solver are not joined (a build that changes numbers changes it).
    pub version: String,
    /// The inputs every run shares, as JSON: for a slider study, every key of the
    /// parameters the factors are set on (SI).
    pub base: serde_json::Value,
    /// The responses recorded, in the order of the columns of `runs.csv`.
    pub responses: Vec<String>,
    /// The design the runs come from, in SI, when there is one (for the record and
    /// the figures).
    pub design: Option<Design>,
    /// Every run of the design (not only a shard's).
    pub runs: Vec<ManifestRun>,
}

impl Manifest {
    /// The manifest of `runs` sharing `base`, recording `responses`, with one
    /// fingerprint per run from `fingerprint`.
    pub fn new(
        base: serde_json::Value,
        responses: Vec<String>,
        design: Option<Design>,
        runs: &[RunSpec],
        baseline: &Baseline,
        fingerprint: impl Fn(&RunSpec) -> Fingerprint,
    ) -> Manifest {
        Manifest {
            version: env!("CARGO_PKG_VERSION").to_owned(),
            base,
            responses,
            design,
            runs: runs
                .iter()
                .map(|r| ManifestRun {
                    index: r.index,
                    seed: r.seed,
                    fingerprint: fingerprint(r),
                    values: r.all_values(baseline),
                })
                .collect(),
        }
    }

    /// The run with `index`, if the design has it.
    #[must_use]
    pub fn run(&self, index: usize) -> Option<&ManifestRun> {
        self.runs
            .get(index)
            .filter(|r| r.index == index)
            .or_else(|| self.runs.iter().find(|r| r.index == index))
    }

    /// What differs between `self` (what a folder holds) and `other` (what is asked
    /// for), in words on one line: the keys of `base` with their two values, the
    /// responses, the runs; `None` when the two describe the same study.
    #[must_use]
    pub fn differences(&self, other: &Manifest) -> Option<String> {
        let mut parts = Vec::new();
        if self.version != other.version {
            parts.push(format!(
                "hdi {} there, {} here (rows of another build are not joined)",
                self.version, other.version
            ));
        }
        let diffs = json_differences(&self.base, &other.base);
        if !diffs.is_empty() {
            parts.push(listed(
                diffs
                    .iter()
                    .map(|(k, a, b)| format!("{k} = {a} there, {b} here")),
                diffs.len(),
            ));
        }
        if self.responses != other.responses {
            parts.push(format!(
                "responses [{}] there, [{}] here",
                self.responses.join(", "),
                other.responses.join(", ")
            ));
        }
        if self.runs.len() != other.runs.len() {
            parts.push(format!(
                "{} runs in the design there, {} here",
                self.runs.len(),
                other.runs.len()
            ));
        } else {
            let differing: Vec<String> = self
                .runs
                .iter()
                .zip(&other.runs)
                .filter(|(a, b)| a != b)
                .map(|(a, b)| run_difference(a, b))
                .collect();
            if !differing.is_empty() {
                let n = differing.len();
                parts.push(listed(differing.into_iter(), n));
            }
        }
        (!parts.is_empty()).then(|| parts.join("; "))
    }
}

/// At most four items of a list, and how many more.
fn listed(items: impl Iterator<Item = String>, n: usize) -> String {
    let mut s = items.take(4).collect::<Vec<_>>().join(", ");
    if n > 4 {
        let _ = write!(s, " and {} more", n - 4);
    }
    s
}

/// How one run of a design differs from another's.
fn run_difference(a: &ManifestRun, b: &ManifestRun) -> String {
    let mut what = Vec::new();
    if a.index != b.index {
        what.push(format!("index {} there, {} here", a.index, b.index));
    }
    if a.seed != b.seed {
        what.push(format!("seed {} there, {} here", a.seed, b.seed));
    }
    for f in crate::Factor::ALL {
        let (x, y) = (a.values[f.index()], b.values[f.index()]);
        if x.to_bits() != y.to_bits() {
            what.push(format!("{f} = {x:e} there, {y:e} here"));
        }
    }
    if what.is_empty() {
        what.push(format!(
            "fingerprint {} there, {} here",
            a.fingerprint, b.fingerprint
        ));
    }
    format!("run {}: {}", a.index, what.join(", "))
}

/// The dotted keys whose values differ between two JSON documents, with both values
/// (a key missing on one side shows as `unset`).
#[must_use]
pub fn json_differences(
    a: &serde_json::Value,
    b: &serde_json::Value,
) -> Vec<(String, String, String)> {
    let (mut fa, mut fb) = (BTreeMap::new(), BTreeMap::new());
    flatten("", a, &mut fa);
    flatten("", b, &mut fb);
    let keys: std::collections::BTreeSet<&String> = fa.keys().chain(fb.keys()).collect();
    let unset = "unset".to_owned();
    keys.into_iter()
        .filter(|k| fa.get(*k) != fb.get(*k))
        .map(|k| {
            (
                k.clone(),
                fa.get(k).unwrap_or(&unset).clone(),
                fb.get(k).unwrap_or(&unset).clone(),
            )
        })
        .collect()
}

/// Leaves of a JSON document under dotted keys (`slider.pads[0].x`).
fn flatten(prefix: &str, v: &serde_json::Value, out: &mut BTreeMap<String, String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, v) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out);
            }
        }
        serde_json::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                flatten(&format!("{prefix}[{i}]"), v, out);
            }
        }
        serde_json::Value::Null => {
            out.insert(prefix.to_owned(), "unset".to_owned());
        }
        other => {
            let mut s = other.to_string();
            if s.len() > 40 {
                s.truncate(37);
                s.push('…');
            }
            out.insert(prefix.to_owned(), s);
        }
    }
}

/// Reads a manifest.
///
/// # Errors
/// [`StudyError::Io`] for a file that cannot be read, [`StudyError::CsvParse`]-like
/// [`StudyError::Manifest`] for one that does not parse.
pub fn read_manifest(path: &std::path::Path) -> Result<Manifest, StudyError> {
    let text = std::fs::read_to_string(path).map_err(|e| StudyError::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| StudyError::Manifest {
        path: path.to_owned(),
        message: crate::record::one_line(&e.to_string()),
    })
}

/// Writes a manifest atomically.
///
/// # Errors
/// [`StudyError::Io`] with the path.
pub fn write_manifest(path: &std::path::Path, manifest: &Manifest) -> Result<(), StudyError> {
    let mut text = serde_json::to_string_pretty(manifest)
        .map_err(|e| StudyError::io(path, std::io::Error::other(e)))?;
    text.push('\n');
    crate::atomic::write_atomic(path, text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn differences_name_the_keys_and_both_values() {
        let a = json!({"contact": {"friction": 0.3, "law": "linear"}, "slider": {"pads": [{"x": 1.0}]}});
        let b = json!({"contact": {"friction": 0.1, "law": "linear"}, "slider": {"pads": [{"x": 2.0}]}});
        let d = json_differences(&a, &b);
        assert_eq!(
            d,
            [
                ("contact.friction".into(), "0.3".into(), "0.1".into()),
                ("slider.pads[0].x".into(), "1.0".into(), "2.0".into()),
            ]
        );
        let c = json!({"contact": {"friction": 0.3, "law": "linear", "damping_mass": 1e-7}, "slider": {"pads": [{"x": 1.0}]}});
        assert_eq!(
            json_differences(&a, &c),
            [("contact.damping_mass".into(), "unset".into(), "1e-7".into())]
        );
        assert!(json_differences(&a, &a).is_empty());
    }
}
