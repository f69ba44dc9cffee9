//! Running a study: in parallel, resumable, each run appended to `runs.csv`
//! as it finishes.

use crate::atomic::write_atomic;
use crate::record::{RUNS_CSV, dedup, read_runs_tolerant, to_cells, write_runs};
use crate::{Baseline, Factor, Outcome, RunRecord, RunSpec, Shard, StudyError};
use rayon::prelude::*;
use std::collections::HashMap;
use std::fs::OpenOptions;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// Sees a study's runs as they finish, from the threads that ran them: a progress bar,
/// a log, a live plot. Every method has an empty default; `()` is the observer that
/// sees nothing.
pub trait StudyObserver: Sync {
    /// Before the first run: `total` runs in the shard, `done` of them already in
    /// `runs.csv` (they will not run again).
    fn on_start(&self, total: usize, done: usize) {
        let _ = (total, done);
    }
    /// A run finished (or failed: [`RunRecord::result`] says) and is in `runs.csv`.
    fn on_run(&self, record: &RunRecord) {
        let _ = record;
    }
    /// After the last run of this call.
    fn on_finish(&self) {}
}

impl StudyObserver for () {}

/// What a call of [`run_study`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct StudySummary {
    /// The `runs.csv` written.
    pub runs_csv: PathBuf,
    /// Runs in the design.
    pub design_runs: usize,
    /// Runs in this shard.
    pub shard_runs: usize,
    /// Runs of the shard found in `runs.csv` already, and skipped.
    pub skipped: usize,
    /// Runs executed by this call.
    pub ran: usize,
    /// Runs of the shard that finished, this call or before.
    pub ok: usize,
    /// Runs of the shard that failed, this call or before.
    pub failed: usize,
    /// Every record of the shard, sorted by index.
    pub records: Vec<RunRecord>,
}

/// Runs the shard's runs that `out_dir/runs.csv` does not hold yet, in
/// parallel, and appends each to `runs.csv` the moment it finishes.
///
/// - `f` turns a run into a simulation; an `Err` or a panic is recorded as a
///   failed run with its message (rerun with [`forget_failed`](crate::forget_failed)
///   first to retry them).
/// - `baseline` fills in the factors a run does not set, for the CSV.
/// - `threads`: the size of the thread pool (`None`: one per core).
/// - `observer`: sees every run as it finishes ([`StudyObserver`]; `&()` for none).
///
/// Resuming: rows already in `runs.csv` are checked against `runs` (same seed
/// and factor values) and skipped; a truncated last line (a kill while
/// writing) is dropped and that run done again. When every run is done the
/// file is rewritten sorted by index (atomically).
///
/// # Errors
///
/// [`StudyError::Conflict`] when `runs.csv` holds a row that is not this
/// design's (a different seed or value, or an index outside the design),
/// [`StudyError::Io`] and [`StudyError::CsvParse`] for the files,
/// [`StudyError::Config`] for a thread pool that cannot be built.
pub fn run_study(
    runs: &[RunSpec],
    out_dir: &Path,
    shard: Shard,
    threads: Option<usize>,
    observer: &dyn StudyObserver,
    baseline: &Baseline,
    f: impl Fn(&RunSpec) -> Result<Outcome, String> + Sync,
) -> Result<StudySummary, StudyError> {
    std::fs::create_dir_all(out_dir).map_err(|e| StudyError::io(out_dir, e))?;
    let path = out_dir.join(RUNS_CSV);
    let existing = read_runs_tolerant(&path)?;
    let by_index: HashMap<usize, &RunSpec> = runs.iter().map(|r| (r.index, r)).collect();
    for r in &existing.records {
        check_against_design(&path, r, by_index.get(&r.index).copied(), baseline)?;
    }
    let done = dedup(existing.records.iter().map(|r| (path.clone(), r.clone())))?;
    if existing.truncated || existing.complete_len == 0 {
        // Drop the torn line (or start the file) before appending to it.
        write_runs(&path, &done)?;
    }
    let done_idx: std::collections::HashSet<usize> = done.iter().map(|r| r.index).collect();
    let shard_runs: Vec<&RunSpec> = runs.iter().filter(|r| shard.contains(r.index)).collect();
    let pending: Vec<&RunSpec> = shard_runs
        .iter()
        .copied()
        .filter(|r| !done_idx.contains(&r.index))
        .collect();

    let file = OpenOptions::new()
        .append(true)
        .open(&path)
        .map_err(|e| StudyError::io(&path, e))?;
    let writer = Mutex::new(csv::Writer::from_writer(file));
    observer.on_start(shard_runs.len(), shard_runs.len() - pending.len());
    let new_records = Mutex::new(Vec::with_capacity(pending.len()));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| StudyError::config("threads", format!("{threads:?}"), e.to_string()))?;
    let io_err = |e: csv::Error| StudyError::io(&path, std::io::Error::other(e));

    pool.install(|| {
        pending
            .par_iter()
            .try_for_each(|spec| -> Result<(), StudyError> {
                let start = Instant::now();
                let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(spec)))
                    .unwrap_or_else(|payload| {
                        Err(format!("panicked: {}", panic_message(&*payload)))
                    });
                let record = RunRecord {
                    index: spec.index,
                    seed: spec.seed,
                    values: spec.all_values(baseline),
                    result,
                    wall_time: start.elapsed().as_secs_f64(),
                };
                {
                    let mut w = writer
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner);
                    w.write_record(to_cells(&record)).map_err(io_err)?;
                    w.flush().map_err(|e| StudyError::io(&path, e))?;
                }
                observer.on_run(&record);
                new_records
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner)
                    .push(record);
                Ok(())
            })
    })?;
    observer.on_finish();
    drop(writer);

    let ran = pending.len();
    let new_records = new_records
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let mut all: Vec<RunRecord> = done.into_iter().chain(new_records).collect();
    all.sort_by_key(|r| r.index);
    if ran > 0 {
        write_atomic(&path, &crate::record::to_csv_bytes(&all, &path)?)?;
    }
    let records: Vec<RunRecord> = all
        .into_iter()
        .filter(|r| shard.contains(r.index))
        .collect();
    let failed = records.iter().filter(|r| r.result.is_err()).count();
    Ok(StudySummary {
        runs_csv: path,
        design_runs: runs.len(),
        shard_runs: shard_runs.len(),
        skipped: shard_runs.len() - ran,
        ran,
        ok: records.len() - failed,
        failed,
        records,
    })
}

fn check_against_design(
    path: &Path,
    r: &RunRecord,
    spec: Option<&RunSpec>,
    baseline: &Baseline,
) -> Result<(), StudyError> {
    let conflict = |message: String| StudyError::Conflict {
        path: path.to_path_buf(),
        index: r.index,
        message,
    };
    let Some(spec) = spec else {
        return Err(conflict("the design has no run with this index".into()));
    };
    if spec.seed != r.seed {
        return Err(conflict(format!(
            "seed {} in the file, {} in the design",
            r.seed, spec.seed
        )));
    }
    for f in Factor::ALL {
        let (file, design) = (r.value(f), spec.value(f, baseline));
        if file.to_bits() != design.to_bits() {
            return Err(conflict(format!(
                "{f} = {file:e} in the file, {design:e} in the design"
            )));
        }
    }
    Ok(())
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}
