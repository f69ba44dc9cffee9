//! The executor of a study: its runs, a thread pool, a shard, an observer, a sink.

use std::collections::HashSet;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use rayon::prelude::*;

use crate::manifest::Manifest;
use crate::record::Outputs;
use crate::sink::Sink;
use crate::{Baseline, Design, Fingerprint, RunRecord, RunSpec, Shard, StudyError};

/// Sees a study's runs as they finish, from the threads that ran them: a progress bar,
/// a log, a live plot. Every method has an empty default; `()` is the observer that
/// sees nothing.
pub trait StudyObserver: Sync {
    /// Before the first run: `total` runs in the shard, `done` of them already in the
    /// sink (they will not run again).
    fn on_start(&self, total: usize, done: usize) {
        let _ = (total, done);
    }
    /// A run finished (or failed: [`RunRecord::result`] says) and is in the sink.
    fn on_run(&self, record: &RunRecord) {
        let _ = record;
    }
    /// After the last run of this call.
    fn on_finish(&self) {}
}

impl StudyObserver for () {}

/// What a call of [`Study::run`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct StudySummary {
    /// Runs in the design.
    pub design_runs: usize,
    /// Runs in this shard.
    pub shard_runs: usize,
    /// Runs of the shard the sink held already, and skipped.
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

/// Most worker threads a study may ask for, per core of the machine: past the cores a
/// CPU-bound run only waits for a turn, and every thread holds a run's memory (its
/// disk grid), so a larger pool only costs memory.
pub const MAX_THREADS_PER_CORE: usize = 4;

/// The largest thread count [`Study::threads`] accepts on this machine:
/// [`MAX_THREADS_PER_CORE`] × its cores.
#[must_use]
pub fn max_threads() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    MAX_THREADS_PER_CORE * cores
}

/// A study, configured step by step in the manner of argmin's executor, then run
/// into a [`Sink`] with a function that turns a [`RunSpec`] into its outputs.
///
/// ```
/// use hdi_study::{Baseline, Factor, MemorySink, Shard, Study, grid};
///
/// // A stand-in for the simulation: z = 5 nm (σ/1 nm)².
/// let runs = grid(1, Factor::Rms, &[0.5e-9, 1e-9, 2e-9], None, 2)?;
/// let baseline = Baseline::model();
/// let mut sink = MemorySink::default();
/// let summary = Study::new(&runs, baseline, &["z"])
///     .threads(2)?
///     .run(&mut sink, |run| {
///         let sigma = run.value(Factor::Rms, &baseline);
///         Ok(vec![5e-9 * (sigma / 1e-9).powi(2)])
///     })?;
/// assert_eq!((summary.ok, summary.failed), (6, 0));
/// assert_eq!(sink.records[5].output("z"), Some(2e-8));
/// # Ok::<(), hdi_study::StudyError>(())
/// ```
pub struct Study<'a> {
    runs: &'a [RunSpec],
    baseline: Baseline,
    responses: Vec<String>,
    base: serde_json::Value,
    fingerprints: Vec<Fingerprint>,
    design: Option<Design>,
    threads: Option<usize>,
    shard: Shard,
    retry_failed: bool,
    observer: &'a dyn StudyObserver,
}

impl std::fmt::Debug for Study<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Study")
            .field("runs", &self.runs.len())
            .field("responses", &self.responses)
            .field("threads", &self.threads)
            .field("shard", &self.shard)
            .field("retry_failed", &self.retry_failed)
            .finish_non_exhaustive()
    }
}

/// The default fingerprint of a run: its spec and the study's base, as JSON.
fn default_fingerprint(base: &serde_json::Value, run: &RunSpec) -> Fingerprint {
    let text = serde_json::to_string(&(base, run)).unwrap_or_default();
    Fingerprint::of(text.as_bytes())
}

impl<'a> Study<'a> {
    /// A study of `runs`, the factors they do not set at `baseline`, recording the
    /// outputs named `responses` (the columns of `runs.csv`, in order). One thread per
    /// core, every run (shard 0/1), no observer; each run's fingerprint is that of its
    /// spec until [`Study::identity`] says what the runs share.
    #[must_use]
    pub fn new(runs: &'a [RunSpec], baseline: Baseline, responses: &[&str]) -> Study<'a> {
        let base = serde_json::Value::Null;
        Study {
            runs,
            baseline,
            responses: responses.iter().map(|s| (*s).to_owned()).collect(),
            fingerprints: runs.iter().map(|r| default_fingerprint(&base, r)).collect(),
            base,
            design: None,
            threads: None,
            shard: Shard::ALL,
            retry_failed: false,
            observer: &(),
        }
    }

    /// What every run shares (`base`, e.g. the model parameters as JSON) and each
    /// run's fingerprint, from `fingerprint` (for a slider study, the run's full
    /// parameters: [`slider_study`](crate::slider_study) sets both).
    #[must_use]
    pub fn identity(
        mut self,
        base: serde_json::Value,
        fingerprint: impl Fn(&RunSpec) -> Fingerprint,
    ) -> Study<'a> {
        self.fingerprints = self.runs.iter().map(fingerprint).collect();
        self.base = base;
        self
    }

    /// The design the runs come from, kept in the manifest for the record.
    #[must_use]
    pub fn design(mut self, design: Design) -> Study<'a> {
        self.design = Some(design);
        self
    }

    /// `n` worker threads.
    ///
    /// # Errors
    /// [`StudyError::Threads`] unless 1 ≤ n ≤ [`max_threads`].
    pub fn threads(mut self, n: usize) -> Result<Study<'a>, StudyError> {
        let max = max_threads();
        if n == 0 || n > max {
            return Err(StudyError::Threads { requested: n, max });
        }
        self.threads = Some(n);
        Ok(self)
    }

    /// Only the runs of `shard`.
    #[must_use]
    pub fn shard(mut self, shard: Shard) -> Study<'a> {
        self.shard = shard;
        self
    }

    /// Runs again the runs that failed before (by default a failed run is kept, with
    /// its error, and not run again).
    #[must_use]
    pub fn retry_failed(mut self, retry: bool) -> Study<'a> {
        self.retry_failed = retry;
        self
    }

    /// Shows every run to `observer` as it finishes.
    #[must_use]
    pub fn observer(mut self, observer: &'a dyn StudyObserver) -> Study<'a> {
        self.observer = observer;
        self
    }

    /// The study's manifest: what it is, as a sink records it.
    #[must_use]
    pub fn manifest(&self) -> Manifest {
        let by_index: std::collections::HashMap<usize, Fingerprint> = self
            .runs
            .iter()
            .zip(&self.fingerprints)
            .map(|(r, f)| (r.index, *f))
            .collect();
        Manifest::new(
            self.base.clone(),
            self.responses.clone(),
            self.design.clone(),
            self.runs,
            &self.baseline,
            |r| by_index.get(&r.index).copied().unwrap_or_default(),
        )
    }

    /// Runs the shard's runs that `sink` does not hold yet, in parallel, and gives each
    /// to the sink the moment it finishes.
    ///
    /// `f` turns a run into its outputs, one per response in order; an `Err`, a panic
    /// or the wrong number of outputs is recorded as a failed run with its message.
    ///
    /// # Errors
    /// The sink's errors ([`StudyError::Mismatch`] for a sink that holds another study,
    /// I/O), [`StudyError::Config`] for a thread pool that cannot be built.
    pub fn run<S, F>(&self, sink: &mut S, f: F) -> Result<StudySummary, StudyError>
    where
        S: Sink,
        F: Fn(&RunSpec) -> Result<Vec<f64>, String> + Sync,
    {
        let manifest = self.manifest();
        let done = sink.begin(&manifest, self.retry_failed)?;
        let done_idx: HashSet<usize> = done.iter().map(|r| r.index).collect();
        let shard_runs: Vec<(&RunSpec, Fingerprint)> = self
            .runs
            .iter()
            .zip(self.fingerprints.iter().copied())
            .filter(|(r, _)| self.shard.contains(r.index))
            .collect();
        let pending: Vec<&(&RunSpec, Fingerprint)> = shard_runs
            .iter()
            .filter(|(r, _)| !done_idx.contains(&r.index))
            .collect();
        self.observer
            .on_start(shard_runs.len(), shard_runs.len() - pending.len());

        let names: Arc<[String]> = Arc::from(self.responses.clone());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(self.threads.unwrap_or(0))
            .build()
            .map_err(|e| {
                StudyError::config("threads", format!("{:?}", self.threads), e.to_string())
            })?;
        let sink = Mutex::new(sink);
        let new_records = Mutex::new(Vec::with_capacity(pending.len()));
        pool.install(|| {
            pending
                .par_iter()
                .try_for_each(|(spec, fingerprint)| -> Result<(), StudyError> {
                    let start = Instant::now();
                    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(spec)))
                        .unwrap_or_else(|payload| {
                            Err(format!("panicked: {}", panic_message(&*payload)))
                        })
                        .and_then(|values| Outputs::new(names.clone(), values));
                    let record = RunRecord {
                        index: spec.index,
                        seed: spec.seed,
                        fingerprint: *fingerprint,
                        values: spec.all_values(&self.baseline),
                        result,
                        wall_time: start.elapsed().as_secs_f64(),
                    };
                    sink.lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner)
                        .push(&record)?;
                    self.observer.on_run(&record);
                    new_records
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner)
                        .push(record);
                    Ok(())
                })
        })?;
        self.observer.on_finish();

        let ran = pending.len();
        let new_records = new_records
            .into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let mut records: Vec<RunRecord> = done
            .into_iter()
            .chain(new_records)
            .filter(|r| self.shard.contains(r.index))
            .collect();
        records.sort_by_key(|r| r.index);
        sink.into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .finish(&records)?;
        let failed = records.iter().filter(|r| r.result.is_err()).count();
        Ok(StudySummary {
            design_runs: self.runs.len(),
            shard_runs: shard_runs.len(),
            skipped: shard_runs.len() - ran,
            ran,
            ok: records.len() - failed,
            failed,
            records,
        })
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}
