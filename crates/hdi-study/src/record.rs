//! One finished run of a study: its inputs, its fingerprint, its named outputs or its
//! error; and the `runs.csv` file that holds them, one row a run.

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;
use std::sync::Arc;

use crate::atomic::write_atomic;
use crate::{Factor, StudyError};

/// The file name of a study's results in its output directory.
pub const RUNS_CSV: &str = "runs.csv";

/// A 64-bit fingerprint of everything that determines one run: for a slider study, the
/// run's full parameters ([`crate::fingerprint`]). Two runs with the same fingerprint
/// ran the same computation; resume and merge compare them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Fingerprint(pub u64);

impl Fingerprint {
    /// FNV-1a (64 bit) of `bytes`: a hash that is the same on every machine, every
    /// Rust version and every run (unlike `std`'s `DefaultHasher`), which a study's
    /// files need. Not a cryptographic hash: it tells runs apart, it does not
    /// authenticate them.
    #[must_use]
    pub fn of(bytes: &[u8]) -> Fingerprint {
        const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let mut h = OFFSET;
        for &b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(PRIME);
        }
        Fingerprint(h)
    }
}

impl fmt::Display for Fingerprint {
    /// Sixteen hex digits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:016x}", self.0)
    }
}

impl std::str::FromStr for Fingerprint {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.len() != 16 {
            return Err(format!("`{s}` is not 16 hex digits"));
        }
        u64::from_str_radix(s, 16)
            .map(Fingerprint)
            .map_err(|_| format!("`{s}` is not 16 hex digits"))
    }
}

impl serde::Serialize for Fingerprint {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for Fingerprint {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

/// The named scalar outputs of one run, in the study's order of responses.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    names: Arc<[String]>,
    values: Vec<f64>,
}

impl Outputs {
    /// The outputs `values` under `names`, one for one.
    ///
    /// # Errors
    /// A message when the counts differ (the runner returned the wrong number of
    /// values).
    pub fn new(names: Arc<[String]>, values: Vec<f64>) -> Result<Outputs, String> {
        if names.len() != values.len() {
            return Err(format!(
                "{} outputs for {} responses ({})",
                values.len(),
                names.len(),
                names.join(", ")
            ));
        }
        Ok(Outputs { names, values })
    }

    /// The value of the output `name`, if the study records it.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<f64> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.values[i])
    }

    /// The responses' names, in order.
    #[must_use]
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The values, in the order of [`Outputs::names`].
    #[must_use]
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// (name, value) pairs in order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> {
        self.names
            .iter()
            .map(String::as_str)
            .zip(self.values.iter().copied())
    }
}

impl serde::Serialize for Outputs {
    /// A map from name to value.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_map(self.iter())
    }
}

/// One row of `runs.csv`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RunRecord {
    /// The run's index in its design.
    pub index: usize,
    /// The run's surface seed.
    pub seed: u64,
    /// The fingerprint of everything the run ran with.
    pub fingerprint: Fingerprint,
    /// The eight factor values of the run, SI, in the order of [`Factor::ALL`]
    /// (the baseline filled in for factors the run does not set).
    pub values: [f64; 8],
    /// The outputs, or the error message of a failed run.
    pub result: Result<Outputs, String>,
    /// Wall-clock time the run took \[s\] (measured by the study, failed runs too).
    pub wall_time: f64,
}

impl RunRecord {
    /// The value of `factor` in this run, SI.
    #[must_use]
    pub fn value(&self, factor: Factor) -> f64 {
        self.values[factor.index()]
    }

    /// The outputs of a run that finished.
    #[must_use]
    pub fn outputs(&self) -> Option<&Outputs> {
        self.result.as_ref().ok()
    }

    /// The output `name` of a run that finished and records it.
    #[must_use]
    pub fn output(&self, name: &str) -> Option<f64> {
        self.outputs().and_then(|o| o.get(name))
    }

    /// Whether the inputs and the result agree with `other`'s, bit for bit (the wall
    /// time may differ: it is the only field that a rerun of a run changes).
    #[must_use]
    pub fn same_run(&self, other: &RunRecord) -> bool {
        self.index == other.index
            && self.seed == other.seed
            && self.fingerprint == other.fingerprint
            && self.values.map(f64::to_bits) == other.values.map(f64::to_bits)
            && match (&self.result, &other.result) {
                (Ok(a), Ok(b)) => {
                    a.names == b.names
                        && a.values
                            .iter()
                            .map(|v| v.to_bits())
                            .eq(b.values.iter().map(|v| v.to_bits()))
                }
                (Err(a), Err(b)) => a == b,
                _ => false,
            }
    }
}

/// The columns of a `runs.csv` that records `responses`, in order: `index, seed,
/// fingerprint`, the eight factors, `status` (`ok` or `failed`), `error`, the
/// responses, `wall_time`.
#[must_use]
pub fn header(responses: &[String]) -> Vec<String> {
    let mut h: Vec<String> = ["index", "seed", "fingerprint"].map(str::to_owned).into();
    h.extend(Factor::ALL.map(|f| f.name().to_owned()));
    h.push("status".into());
    h.push("error".into());
    h.extend(responses.iter().cloned());
    h.push("wall_time".into());
    h
}

/// Columns before the responses: index, seed, fingerprint, 8 factors, status, error.
const FIXED: usize = 13;

/// Formats an `f64` so that it parses back to the same bits: plain decimals in
/// \[1e-3, 1e7), exponent notation elsewhere (both shortest round-trip).
pub(crate) fn fmt_f64(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-3..1e7).contains(&a) || !a.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The fields of a record as CSV cells, in the order of [`header`] for `responses`.
pub(crate) fn to_cells(r: &RunRecord, responses: &[String]) -> Vec<String> {
    let mut c = vec![
        r.index.to_string(),
        r.seed.to_string(),
        r.fingerprint.to_string(),
    ];
    c.extend(r.values.iter().map(|&v| fmt_f64(v)));
    match &r.result {
        Ok(o) => {
            c.extend(["ok".to_string(), String::new()]);
            c.extend(
                responses
                    .iter()
                    .map(|n| o.get(n).map_or_else(String::new, fmt_f64)),
            );
        }
        Err(e) => {
            c.extend(["failed".to_string(), e.clone()]);
            c.extend(std::iter::repeat_n(String::new(), responses.len()));
        }
    }
    c.push(fmt_f64(r.wall_time));
    c
}

/// One row back into a record, the responses named by `names`.
fn from_cells(rec: &csv::StringRecord, names: &Arc<[String]>) -> Result<RunRecord, String> {
    let expected = FIXED + names.len() + 1;
    if rec.len() != expected {
        return Err(format!("{} fields, expected {expected}", rec.len()));
    }
    let cell = |i: usize| rec.get(i).unwrap_or("");
    let column = |i: usize| -> String {
        match i {
            0 => "index".into(),
            1 => "seed".into(),
            2 => "fingerprint".into(),
            3..=10 => Factor::ALL[i - 3].name().into(),
            _ if i >= FIXED && i < FIXED + names.len() => names[i - FIXED].clone(),
            _ => "wall_time".into(),
        }
    };
    let num = |i: usize| -> Result<f64, String> {
        cell(i)
            .parse()
            .map_err(|_| format!("column `{}`: cannot parse `{}`", column(i), cell(i)))
    };
    let mut values = [0.0; 8];
    for (k, v) in values.iter_mut().enumerate() {
        *v = num(3 + k)?;
    }
    let result = match cell(11) {
        "ok" => {
            let outs = (FIXED..FIXED + names.len())
                .map(num)
                .collect::<Result<Vec<f64>, String>>()?;
            Ok(Outputs::new(names.clone(), outs)?)
        }
        "failed" => Err(cell(12).to_string()),
        s => {
            return Err(format!(
                "column `status`: `{s}` is neither `ok` nor `failed`"
            ));
        }
    };
    Ok(RunRecord {
        index: cell(0)
            .parse()
            .map_err(|_| format!("column `index`: cannot parse `{}`", cell(0)))?,
        seed: cell(1)
            .parse()
            .map_err(|_| format!("column `seed`: cannot parse `{}`", cell(1)))?,
        fingerprint: cell(2)
            .parse()
            .map_err(|e| format!("column `fingerprint`: {e}"))?,
        values,
        result,
        wall_time: num(expected - 1)?,
    })
}

/// The text of a `runs.csv` with `records` recording `responses`, header first.
pub(crate) fn to_csv_bytes(
    records: &[RunRecord],
    responses: &[String],
    path: &Path,
) -> Result<Vec<u8>, StudyError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let csv_err = |e: csv::Error| StudyError::io(path, std::io::Error::other(e));
    w.write_record(header(responses)).map_err(csv_err)?;
    for r in records {
        w.write_record(to_cells(r, responses)).map_err(csv_err)?;
    }
    w.into_inner()
        .map_err(|e| StudyError::io(path, std::io::Error::other(e.to_string())))
}

/// What [`read_runs_tolerant`] found.
pub(crate) struct ReadRuns {
    /// The responses the file records (from its header; empty for a missing file).
    pub responses: Vec<String>,
    pub records: Vec<RunRecord>,
    /// Whether the file ended in a truncated line (dropped), or was empty.
    pub needs_rewrite: bool,
}

/// Reads a `runs.csv`, dropping a last line without its newline (a run killed while
/// writing it). A missing or empty file has no records.
pub(crate) fn read_runs_tolerant(path: &Path) -> Result<ReadRuns, StudyError> {
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => return Err(StudyError::io(path, e)),
    };
    let complete_len = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let needs_rewrite = complete_len < bytes.len() || complete_len == 0;
    let (responses, records) = parse_runs(&bytes[..complete_len], path)?;
    Ok(ReadRuns {
        responses,
        records,
        needs_rewrite,
    })
}

fn parse_runs(bytes: &[u8], path: &Path) -> Result<(Vec<String>, Vec<RunRecord>), StudyError> {
    if bytes.is_empty() {
        return Ok((Vec::new(), Vec::new()));
    }
    let mut rd = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(bytes);
    let mut records = Vec::new();
    let mut names: Arc<[String]> = Arc::from(Vec::new());
    for (i, row) in rd.records().enumerate() {
        let row = row.map_err(|e| StudyError::CsvParse {
            path: path.to_path_buf(),
            line: e.position().map_or(i as u64 + 1, csv::Position::line),
            message: one_line(&e.to_string()),
        })?;
        let line = row.position().map_or(i as u64 + 1, csv::Position::line);
        if i == 0 {
            let cells: Vec<&str> = row.iter().collect();
            let responses = (cells.len() > FIXED + 1)
                .then(|| {
                    cells[FIXED..cells.len() - 1]
                        .iter()
                        .map(|s| (*s).to_owned())
                })
                .into_iter()
                .flatten()
                .collect::<Vec<String>>();
            if cells != header(&responses) {
                return Err(StudyError::CsvParse {
                    path: path.to_path_buf(),
                    line,
                    message: format!(
                        "header is not `{}` with the responses before `wall_time`",
                        header(&["…".to_owned()]).join(",")
                    ),
                });
            }
            names = Arc::from(responses);
            continue;
        }
        records.push(
            from_cells(&row, &names).map_err(|message| StudyError::CsvParse {
                path: path.to_path_buf(),
                line,
                message,
            })?,
        );
    }
    Ok((names.to_vec(), records))
}

/// A message on one line.
pub(crate) fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Reads a `runs.csv` (a truncated last line is dropped), sorted by index; returns
/// the responses it records and the records.
///
/// # Errors
///
/// [`StudyError::Io`] if the file cannot be read, [`StudyError::CsvParse`] with
/// the line for a bad header or row.
pub fn read_runs(path: &Path) -> Result<(Vec<String>, Vec<RunRecord>), StudyError> {
    let read = read_runs_tolerant(path)?;
    let mut r = read.records;
    r.sort_by_key(|r| r.index);
    Ok((read.responses, r))
}

/// Writes records of `responses` to a `runs.csv` at `path`, sorted by index,
/// atomically (a temporary file in the same directory, then a rename).
///
/// # Errors
///
/// [`StudyError::Io`] with the path.
pub fn write_runs(
    path: &Path,
    responses: &[String],
    records: &[RunRecord],
) -> Result<(), StudyError> {
    let mut sorted = records.to_vec();
    sorted.sort_by_key(|r| r.index);
    write_atomic(path, &to_csv_bytes(&sorted, responses, path)?)
}

/// Puts records of several sources together, one per index: identical duplicates (up
/// to the wall time) are kept once, differing ones rejected.
pub(crate) fn dedup(
    sources: impl IntoIterator<Item = (std::path::PathBuf, RunRecord)>,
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

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Arc<[String]> {
        Arc::from(vec!["z1max".to_owned(), "steps".to_owned()])
    }

    fn record(index: usize, result: Result<Outputs, String>) -> RunRecord {
        RunRecord {
            index,
            seed: u64::MAX - index as u64,
            fingerprint: Fingerprint::of(&index.to_le_bytes()),
            values: crate::Baseline::model().values(),
            result,
            wall_time: 0.125,
        }
    }

    #[test]
    fn rows_round_trip_bit_for_bit() {
        let ok = Outputs::new(names(), vec![-1.35e-11, 12.0]).unwrap();
        let rows = [
            record(0, Ok(ok)),
            record(1, Err("chattering at t = 1e-4 s, \"pad 1\"\nnext".into())),
        ];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RUNS_CSV);
        write_runs(&path, &names(), &rows).unwrap();
        let (responses, back) = read_runs(&path).unwrap();
        assert_eq!(responses, names().to_vec());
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
            &names(),
            &[record(0, Err("x".into())), record(1, Err("y".into()))],
        )
        .unwrap();
        let text = std::fs::read_to_string(&path)
            .unwrap()
            .replace("failed,y", "maybe,y");
        std::fs::write(&path, text).unwrap();
        let e = read_runs(&path).unwrap_err();
        assert!(matches!(e, StudyError::CsvParse { line: 3, .. }), "{e}");
        assert!(!e.to_string().contains('\n'));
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

    #[test]
    fn fingerprints_are_fnv1a_and_read_back() {
        // FNV-1a reference values (Fowler, Noll, Vo): "" and "a".
        assert_eq!(Fingerprint::of(b"").0, 0xcbf2_9ce4_8422_2325);
        assert_eq!(Fingerprint::of(b"a").0, 0xaf63_dc4c_8601_ec8c);
        let f = Fingerprint::of(b"hdi");
        assert_eq!(f.to_string().parse::<Fingerprint>().unwrap(), f);
        assert!("12".parse::<Fingerprint>().is_err());
    }

    #[test]
    fn outputs_name_their_values() {
        let o = Outputs::new(names(), vec![1e-9, 7.0]).unwrap();
        assert_eq!(o.get("steps"), Some(7.0));
        assert_eq!(o.get("nothing"), None);
        assert!(Outputs::new(names(), vec![1.0]).is_err());
    }
}
