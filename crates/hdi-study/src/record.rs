//! One row of `runs.csv`: a run's inputs and its outcome or error; reading,
//! writing and merging the file.

use crate::atomic::write_atomic;
use crate::{Factor, StudyError};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The file name of a study's results in its output directory.
pub const RUNS_CSV: &str = "runs.csv";

/// What one simulation reports to the study.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Outcome {
    /// Maximum bouncing height of pad 1, z1max = max_t g_1(t) \[m\]; negative
    /// when the pad never left the disk (model.md §9).
    pub z1max: f64,
    /// Maximum contact pressure of pad 1 \[Pa\].
    pub max_contact_pressure: f64,
    /// Fraction of the statistics window pad 1 spends in Hertzian contact \[-\].
    pub contact_fraction: f64,
    /// Accepted integration steps.
    pub steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_calls: u64,
}

/// One row of `runs.csv`.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RunRecord {
    /// The run's index in its design.
    pub index: usize,
    /// The run's surface seed.
    pub seed: u64,
    /// The eight factor values of the run, SI, in the order of [`Factor::ALL`]
    /// (the baseline filled in for factors the run does not set).
    pub values: [f64; 8],
    /// The outcome, or the error message of a failed run.
    pub result: Result<Outcome, String>,
    /// Wall-clock time the run took \[s\] (measured by the study, failed runs too).
    pub wall_time: f64,
}

impl RunRecord {
    /// The value of `factor` in this run, SI.
    #[must_use]
    pub fn value(&self, factor: Factor) -> f64 {
        self.values[factor.index()]
    }

    /// The outcome of a run that finished.
    #[must_use]
    pub fn outcome(&self) -> Option<&Outcome> {
        self.result.as_ref().ok()
    }

    /// Whether the inputs and the result agree with `other`'s (the wall time
    /// may differ: it is the only field that a rerun of a run changes).
    #[must_use]
    pub fn same_run(&self, other: &RunRecord) -> bool {
        self.index == other.index
            && self.seed == other.seed
            && bits(&self.values) == bits(&other.values)
            && match (&self.result, &other.result) {
                (Ok(a), Ok(b)) => {
                    a.z1max.to_bits() == b.z1max.to_bits()
                        && a.max_contact_pressure.to_bits() == b.max_contact_pressure.to_bits()
                        && a.contact_fraction.to_bits() == b.contact_fraction.to_bits()
                        && a.steps == b.steps
                        && a.rhs_calls == b.rhs_calls
                }
                (Err(a), Err(b)) => a == b,
                _ => false,
            }
    }
}

fn bits(v: &[f64; 8]) -> [u64; 8] {
    v.map(f64::to_bits)
}

/// The columns of `runs.csv`, in order.
#[must_use]
pub fn header() -> Vec<&'static str> {
    let mut h = vec!["index", "seed"];
    h.extend(Factor::ALL.map(Factor::name));
    h.extend([
        "status",
        "error",
        "z1max",
        "max_contact_pressure",
        "contact_fraction",
        "steps",
        "rhs_calls",
        "wall_time",
    ]);
    h
}

/// Formats an `f64` so that it parses back to the same bits: plain decimals in
/// [1e-3, 1e7), exponent notation elsewhere (both shortest round-trip).
pub(crate) fn fmt_f64(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-3..1e7).contains(&a) || !a.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The fields of a record as CSV cells, in the order of [`header`].
pub(crate) fn to_cells(r: &RunRecord) -> Vec<String> {
    let mut c = vec![r.index.to_string(), r.seed.to_string()];
    c.extend(r.values.iter().map(|&v| fmt_f64(v)));
    match &r.result {
        Ok(o) => c.extend([
            "ok".to_string(),
            String::new(),
            fmt_f64(o.z1max),
            fmt_f64(o.max_contact_pressure),
            fmt_f64(o.contact_fraction),
            o.steps.to_string(),
            o.rhs_calls.to_string(),
        ]),
        Err(e) => {
            c.extend(["failed".to_string(), e.clone()]);
            c.extend(std::iter::repeat_n(String::new(), 5));
        }
    }
    c.push(fmt_f64(r.wall_time));
    c
}

fn from_cells(rec: &csv::StringRecord) -> Result<RunRecord, String> {
    let h = header();
    if rec.len() != h.len() {
        return Err(format!("{} fields, expected {}", rec.len(), h.len()));
    }
    let cell = |i: usize| rec.get(i).unwrap_or("");
    fn num<T: std::str::FromStr>(name: &str, s: &str) -> Result<T, String> {
        s.parse()
            .map_err(|_| format!("column `{name}`: cannot parse `{s}`"))
    }
    let f = |i: usize| num::<f64>(h[i], cell(i));
    let u = |i: usize| num::<u64>(h[i], cell(i));
    let mut values = [0.0; 8];
    for (k, v) in values.iter_mut().enumerate() {
        *v = f(2 + k)?;
    }
    let result = match cell(10) {
        "ok" => Ok(Outcome {
            z1max: f(12)?,
            max_contact_pressure: f(13)?,
            contact_fraction: f(14)?,
            steps: u(15)?,
            rhs_calls: u(16)?,
        }),
        "failed" => Err(cell(11).to_string()),
        s => {
            return Err(format!(
                "column `status`: `{s}` is neither `ok` nor `failed`"
            ));
        }
    };
    Ok(RunRecord {
        index: num("index", cell(0))?,
        seed: u(1)?,
        values,
        result,
        wall_time: f(17)?,
    })
}

/// The text of a `runs.csv` with records, header first.
pub(crate) fn to_csv_bytes(records: &[RunRecord], path: &Path) -> Result<Vec<u8>, StudyError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let csv_err = |e: csv::Error| StudyError::io(path, std::io::Error::other(e));
    w.write_record(header()).map_err(csv_err)?;
    for r in records {
        w.write_record(to_cells(r)).map_err(csv_err)?;
    }
    w.into_inner()
        .map_err(|e| StudyError::io(path, std::io::Error::other(e.to_string())))
}

/// What [`read_runs_tolerant`] found.
pub(crate) struct ReadRuns {
    pub records: Vec<RunRecord>,
    /// Bytes of complete lines; anything after is a truncated last line.
    pub complete_len: usize,
    /// Whether the file ended in a truncated line (dropped).
    pub truncated: bool,
}

/// Reads a `runs.csv`, dropping a last line without its newline (a run killed
/// while writing it). A missing or empty file has no records.
pub(crate) fn read_runs_tolerant(path: &Path) -> Result<ReadRuns, StudyError> {
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => return Err(StudyError::io(path, e)),
    };
    let complete_len = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let truncated = complete_len < bytes.len();
    let records = parse_runs(&bytes[..complete_len], path)?;
    Ok(ReadRuns {
        records,
        complete_len,
        truncated,
    })
}

fn parse_runs(bytes: &[u8], path: &Path) -> Result<Vec<RunRecord>, StudyError> {
    if bytes.is_empty() {
        return Ok(Vec::new());
    }
    let mut rd = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(bytes);
    let mut records = Vec::new();
    for (i, row) in rd.records().enumerate() {
        let row = row.map_err(|e| StudyError::CsvParse {
            path: path.to_path_buf(),
            line: e.position().map_or(i as u64 + 1, csv::Position::line),
            message: e.to_string(),
        })?;
        let line = row.position().map_or(i as u64 + 1, csv::Position::line);
        if i == 0 {
            if row.iter().ne(header()) {
                return Err(StudyError::CsvParse {
                    path: path.to_path_buf(),
                    line,
                    message: format!("header is not `{}`", header().join(",")),
                });
            }
            continue;
        }
        records.push(from_cells(&row).map_err(|message| StudyError::CsvParse {
            path: path.to_path_buf(),
            line,
            message,
        })?);
    }
    Ok(records)
}

/// Reads a `runs.csv` (a truncated last line is dropped), sorted by index.
///
/// # Errors
///
/// [`StudyError::Io`] if the file cannot be read, [`StudyError::CsvParse`] with
/// the line for a bad header or row.
pub fn read_runs(path: &Path) -> Result<Vec<RunRecord>, StudyError> {
    let mut r = read_runs_tolerant(path)?.records;
    r.sort_by_key(|r| r.index);
    Ok(r)
}

/// Writes records to a `runs.csv` at `path`, sorted by index, atomically
/// (a temporary file in the same directory, then a rename).
///
/// # Errors
///
/// [`StudyError::Io`] with the path.
pub fn write_runs(path: &Path, records: &[RunRecord]) -> Result<(), StudyError> {
    let mut sorted = records.to_vec();
    sorted.sort_by_key(|r| r.index);
    write_atomic(path, &to_csv_bytes(&sorted, path)?)
}

/// Puts records of several files together, one per index: identical
/// duplicates (up to the wall time) are kept once, differing ones rejected.
pub(crate) fn dedup(
    sources: impl IntoIterator<Item = (PathBuf, RunRecord)>,
) -> Result<Vec<RunRecord>, StudyError> {
    let mut by_index: BTreeMap<usize, RunRecord> = BTreeMap::new();
    for (path, r) in sources {
        match by_index.get(&r.index) {
            Some(old) if !old.same_run(&r) => {
                return Err(StudyError::Conflict {
                    path,
                    index: r.index,
                    message: "a different row for the same index was read before".into(),
                });
            }
            Some(_) => {}
            None => {
                by_index.insert(r.index, r);
            }
        }
    }
    Ok(by_index.into_values().collect())
}

/// Joins the `runs.csv` of shard directories into `out_dir/runs.csv`, sorted
/// by index, and returns the joined records. A shard's truncated last line is
/// dropped (that run is simply missing, as if not yet run).
///
/// # Errors
///
/// [`StudyError::Conflict`] when two shards hold different rows for one index
/// (inputs or results; the wall time may differ), [`StudyError::Io`] and
/// [`StudyError::CsvParse`] for files that cannot be read.
pub fn merge(shard_dirs: &[PathBuf], out_dir: &Path) -> Result<Vec<RunRecord>, StudyError> {
    let mut all = Vec::new();
    for dir in shard_dirs {
        let path = dir.join(RUNS_CSV);
        if !path.exists() {
            return Err(StudyError::io(
                &path,
                std::io::Error::new(std::io::ErrorKind::NotFound, "no runs.csv in shard"),
            ));
        }
        all.extend(
            read_runs_tolerant(&path)?
                .records
                .into_iter()
                .map(|r| (path.clone(), r)),
        );
    }
    let merged = dedup(all)?;
    std::fs::create_dir_all(out_dir).map_err(|e| StudyError::io(out_dir, e))?;
    write_runs(&out_dir.join(RUNS_CSV), &merged)?;
    Ok(merged)
}

/// Removes the failed runs from `out_dir/runs.csv`, so that the next
/// [`run_study`](crate::run_study) on the directory runs them again; returns
/// how many were removed.
///
/// # Errors
///
/// As [`read_runs`] and [`write_runs`].
pub fn forget_failed(out_dir: &Path) -> Result<usize, StudyError> {
    let path = out_dir.join(RUNS_CSV);
    let records = read_runs(&path)?;
    let n = records.len();
    let kept: Vec<RunRecord> = records.into_iter().filter(|r| r.result.is_ok()).collect();
    write_runs(&path, &kept)?;
    Ok(n - kept.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(index: usize, result: Result<Outcome, String>) -> RunRecord {
        RunRecord {
            index,
            seed: u64::MAX - index as u64,
            values: crate::Baseline::model().values(),
            result,
            wall_time: 0.125,
        }
    }

    #[test]
    fn rows_round_trip_bit_for_bit() {
        let ok = Outcome {
            z1max: -1.35e-11,
            max_contact_pressure: 3.9e7,
            contact_fraction: 1.0 / 3.0,
            steps: 12,
            rhs_calls: 48,
        };
        let rows = [
            record(0, Ok(ok)),
            record(1, Err("chattering at t = 1e-4 s, \"pad 1\"\nnext".into())),
        ];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RUNS_CSV);
        write_runs(&path, &rows).unwrap();
        let back = read_runs(&path).unwrap();
        assert_eq!(back.len(), 2);
        for (a, b) in rows.iter().zip(&back) {
            assert!(a.same_run(b), "{a:?} != {b:?}");
        }
    }

    #[test]
    fn a_bad_row_is_reported_with_its_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RUNS_CSV);
        write_runs(
            &path,
            &[record(0, Err("x".into())), record(1, Err("y".into()))],
        )
        .unwrap();
        let text = std::fs::read_to_string(&path)
            .unwrap()
            .replace("failed,y", "maybe,y");
        std::fs::write(&path, text).unwrap();
        let e = read_runs(&path).unwrap_err();
        assert!(matches!(e, StudyError::CsvParse { line: 3, .. }), "{e}");
    }

    #[test]
    fn floats_format_to_round_trip() {
        for x in [
            1e-9,
            0.25e-9,
            1.6e-6,
            10.0,
            31.0,
            1.0 / 3.0,
            -1.35e-11,
            4.2e7,
            0.0,
        ] {
            assert_eq!(
                fmt_f64(x).parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{x}"
            );
        }
    }
}
