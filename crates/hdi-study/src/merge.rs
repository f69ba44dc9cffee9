//! Joining the folders of a study's shards into one, complete or saying so.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::manifest::{Manifest, STUDY_JSON, read_manifest, write_manifest};
use crate::record::{RUNS_CSV, dedup, read_runs_tolerant, to_csv_bytes};
use crate::sink::FolderLock;
use crate::{RunRecord, StudyError};

/// What [`merge`] joined.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The study's manifest (every shard's, and the config's when one was given).
    pub manifest: Manifest,
    /// Every record joined, sorted by index.
    pub records: Vec<RunRecord>,
    /// The indices of the design's runs that no shard holds (empty for a whole
    /// merge; only a `partial` merge returns some).
    pub missing: Vec<usize>,
}

impl Merged {
    /// Runs in the design.
    #[must_use]
    pub fn design_runs(&self) -> usize {
        self.manifest.runs.len()
    }
}

/// `3, 7-9, 12`: indices as ranges, at most a dozen of them.
#[must_use]
pub fn index_ranges(indices: &[usize]) -> String {
    let mut ranges: Vec<(usize, usize)> = Vec::new();
    for &i in indices {
        match ranges.last_mut() {
            Some((_, hi)) if *hi + 1 == i => *hi = i,
            _ => ranges.push((i, i)),
        }
    }
    let shown: Vec<String> = ranges
        .iter()
        .take(12)
        .map(|&(a, b)| {
            if a == b {
                a.to_string()
            } else {
                format!("{a}-{b}")
            }
        })
        .collect();
    let mut s = shown.join(", ");
    if ranges.len() > 12 {
        s.push_str(&format!(" and {} more ranges", ranges.len() - 12));
    }
    s
}

/// Joins the study folders `shards` into `out`: `out/runs.csv` and `out/study.json`.
///
/// - Every shard must be a study folder (its `study.json` and `runs.csv`), and all must
///   be the same study: the same parameters, design and responses as each other and as
///   `expected` when given (the study a config describes). Otherwise
///   [`StudyError::Mismatch`] names the shard and what differs, and nothing is written.
/// - Every row must be a run of that design with its fingerprint; a run in two shards
///   must have the same row in both.
/// - What `out` holds already is joined too, never dropped: a merge never shrinks a
///   `runs.csv` (and refuses an `out` that holds another study).
/// - Every run of the design must be there, or the merge fails with
///   [`StudyError::Incomplete`] listing the missing indices; with `partial`, it joins
///   what there is and returns the missing indices.
///
/// `out` is locked for the merge ([`FolderLock`]).
///
/// # Errors
/// As above, and [`StudyError::Io`], [`StudyError::CsvParse`], [`StudyError::Manifest`]
/// for files that cannot be read or written, [`StudyError::Locked`].
pub fn merge(
    shards: &[PathBuf],
    out: &Path,
    expected: Option<&Manifest>,
    partial: bool,
) -> Result<Merged, StudyError> {
    let _lock = FolderLock::acquire(out)?;
    let mut manifest: Option<(PathBuf, Manifest)> =
        expected.map(|m| (PathBuf::from("the config"), m.clone()));
    let mut sources = Vec::new();
    let out_manifest = out.join(STUDY_JSON);
    let mut folders: Vec<(PathBuf, bool)> = shards.iter().map(|s| (s.clone(), true)).collect();
    if out_manifest.exists() || out.join(RUNS_CSV).exists() {
        folders.push((out.to_path_buf(), false));
    }
    for (dir, required) in folders {
        let mpath = dir.join(STUDY_JSON);
        let rpath = dir.join(RUNS_CSV);
        if required && (!mpath.exists() || !rpath.exists()) {
            return Err(StudyError::io(
                &dir,
                std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    "not a study folder: it needs study.json and runs.csv (made by `hdi study`)",
                ),
            ));
        }
        if mpath.exists() {
            let m = read_manifest(&mpath)?;
            match &manifest {
                Some((from, held)) => {
                    if let Some(d) = m.differences(held) {
                        return Err(StudyError::Mismatch {
                            path: dir.clone(),
                            differences: format!("against {}: {d}", from.display()),
                        });
                    }
                }
                None => manifest = Some((dir.clone(), m)),
            }
        }
        let read = read_runs_tolerant(&rpath)?;
        sources.extend(read.records.into_iter().map(|r| (rpath.clone(), r)));
    }
    let Some((_, manifest)) = manifest else {
        return Err(StudyError::io(
            out,
            std::io::Error::new(std::io::ErrorKind::NotFound, "no shard to merge"),
        ));
    };
    for (path, r) in &sources {
        let run = manifest.run(r.index);
        if run.is_none_or(|m| m.fingerprint != r.fingerprint || m.seed != r.seed) {
            return Err(StudyError::Conflict {
                path: path.clone(),
                index: r.index,
                message: "the row is not a run of this study's design (another design or other parameters)".into(),
            });
        }
    }
    let records = dedup(sources)?;
    let held: BTreeSet<usize> = records.iter().map(|r| r.index).collect();
    let missing: Vec<usize> = manifest
        .runs
        .iter()
        .map(|r| r.index)
        .filter(|i| !held.contains(i))
        .collect();
    if !missing.is_empty() && !partial {
        return Err(StudyError::Incomplete {
            found: records.len(),
            expected: manifest.runs.len(),
            missing: index_ranges(&missing),
        });
    }
    let rpath = out.join(RUNS_CSV);
    crate::atomic::write_atomic(
        &rpath,
        &to_csv_bytes(&records, &manifest.responses, &rpath)?,
    )?;
    write_manifest(&out_manifest, &manifest)?;
    Ok(Merged {
        manifest,
        records,
        missing,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_read_as_a_person_writes_them() {
        assert_eq!(index_ranges(&[3, 7, 8, 9, 12]), "3, 7-9, 12");
        assert_eq!(index_ranges(&[]), "");
        let many: Vec<usize> = (0..40).step_by(2).collect();
        assert!(index_ranges(&many).ends_with("and 8 more ranges"));
    }
}
