//! `hdi.study`: a study config run into a study folder as `hdi study` runs it (the same
//! design, parameters and identity, so that the command line and Python resume each
//! other's folders), and `runs.csv` read back as columns.
//!
//! The config is read by `hdi::study::load_study_config`, the shard and thread
//! arguments by `shard_arg` and `threads_arg`, and the outputs written once every run
//! is there by `write_study_files`, as the binary does each.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;

use hdi::config::{self, ConfigError};
use hdi::slider::Params;
use hdi::study::{
    ArgNames, Factor, Manifest, RunRecord, RunResponse, RunSpec, Shard, Sink, StudyConfig,
    StudyConfigError, StudyDir, StudyError, paper_responses, slider_study, study_simulation,
};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::{Kind, config_err, err, study_err};
use crate::run::{SIGNAL_PERIOD, Stopped, Watch, on_main_thread, run_watched};

/// An error of the study's input or run, before it becomes a Python exception.
enum Failure {
    Config(ConfigError),
    Study(StudyError),
}

impl Failure {
    fn into_py(self, sets: &[String]) -> PyErr {
        match self {
            Failure::Config(e) => config_err(&e, sets),
            Failure::Study(e) => study_err(&e),
        }
    }
}

/// Reads a study config as `hdi study --config` does, through the same
/// `hdi::study::load_study_config`: the preset's sets, then the user's.
fn load(path: &Path, preset_sets: &[String], user_sets: &[String]) -> Result<StudyConfig, Failure> {
    hdi::study::load_study_config(path, preset_sets, user_sets, &[]).map_err(Failure::from)
}

impl From<StudyConfigError> for Failure {
    fn from(e: StudyConfigError) -> Self {
        match e {
            StudyConfigError::Config(e) => Failure::Config(e),
            StudyConfigError::Study(e) => Failure::Study(e),
        }
    }
}

/// The names of `hdi.study`'s arguments in its messages.
const NAMES: ArgNames = ArgNames {
    shard_slurm: "shard slurm",
    shard_by_hand: "shard=\"K/N\"",
    shard_note: "",
    threads: "threads",
    threads_by_hand: "threads=N",
};

/// A study folder that takes no failed run once the study is being stopped: the runs
/// cut short by the stop are not recorded (they run again on resume), and the refusal
/// ends the executor's loop.
struct Stoppable<'a, S> {
    inner: S,
    stop: &'a AtomicBool,
}

impl<S: Sink> Sink for Stoppable<'_, S> {
    fn begin(
        &mut self,
        manifest: &Manifest,
        retry_failed: bool,
    ) -> Result<Vec<RunRecord>, StudyError> {
        self.inner.begin(manifest, retry_failed)
    }

    fn push(&mut self, record: &RunRecord) -> Result<(), StudyError> {
        if self.stop.load(Ordering::Relaxed) && record.result.is_err() {
            return Err(StudyError::Io {
                path: PathBuf::from("(study)"),
                source: std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted"),
            });
        }
        self.inner.push(record)
    }

    fn finish(&mut self, records: &[RunRecord]) -> Result<(), StudyError> {
        self.inner.finish(records)
    }
}

/// One run of a study, as `hdi::study::simulate_run` (the same simulation, from
/// `study_simulation`), stopped when `stop` is set.
fn simulate_run(
    params: &Params,
    spec: &RunSpec,
    responses: &[RunResponse],
    stop: &AtomicBool,
) -> Result<Vec<f64>, String> {
    if stop.load(Ordering::Relaxed) {
        return Err("interrupted".to_owned());
    }
    let sim = study_simulation(params, spec).map_err(|e| e.to_string())?;
    let mut watch = Watch::new(stop, false);
    match run_watched(&sim, &mut watch) {
        Ok(Ok(run)) => Ok(responses.iter().map(|r| (r.of)(&run)).collect()),
        Ok(Err(e)) => Err(e.to_string()),
        Err(Stopped) => Err("interrupted".to_owned()),
    }
}

/// What a call of `hdi.study` did.
#[pyclass(module = "hdi", name = "StudyRun", frozen, get_all)]
pub struct StudyRun {
    /// Runs in the design.
    pub design_runs: usize,
    /// Runs in this shard.
    pub shard_runs: usize,
    /// Runs of the shard that the folder held already, and skipped.
    pub skipped: usize,
    /// Runs executed by this call.
    pub ran: usize,
    /// Runs of the shard that finished, this call or before.
    pub ok: usize,
    /// Runs of the shard that failed, this call or before.
    pub failed: usize,
    /// The files written besides `study.json` and `runs.csv`.
    pub written: Vec<PathBuf>,
    /// What could not be made (no regression for a one-factor design, …), one line each.
    pub notes: Vec<String>,
}

#[pymethods]
impl StudyRun {
    fn __repr__(&self) -> String {
        format!(
            "hdi.StudyRun(design_runs={}, shard_runs={}, skipped={}, ran={}, ok={}, failed={})",
            self.design_runs, self.shard_runs, self.skipped, self.ran, self.ok, self.failed
        )
    }
}

/// Runs the study of `config` into `out` as `hdi study --config CONFIG --out OUT`
/// does, with `preset` and `sets` (`KEY=VALUE`, over the config's model tables).
#[pyfunction]
#[pyo3(signature = (config, out, preset="baseline", sets=Vec::new(), shard=None, threads=None, retry_failed=false))]
#[allow(clippy::too_many_arguments)]
pub fn study(
    py: Python<'_>,
    config: PathBuf,
    out: PathBuf,
    preset: &str,
    sets: Vec<String>,
    shard: Option<String>,
    threads: Option<usize>,
    retry_failed: bool,
) -> PyResult<StudyRun> {
    let Some(preset_params) = Params::preset(preset) else {
        return Err(err(
            Kind::Config,
            format!(
                "preset: `{preset}` is not a preset: expected one of {}",
                Params::PRESETS.join(", ")
            ),
        ));
    };
    let preset_sets = config::sets_between(&Params::paper_baseline(), &preset_params);
    let fail = |f: Failure| f.into_py(&sets);
    let shard = hdi::study::shard_arg(shard.as_deref().unwrap_or("0/1"), &NAMES)
        .map_err(|e| fail(e.into()))?;
    let threads = hdi::study::threads_arg(threads, &NAMES).map_err(|e| fail(e.into()))?;
    let cfg = load(&config, &preset_sets, &sets).map_err(fail)?;
    let stem = config
        .file_stem()
        .map_or_else(|| "study".to_owned(), |s| s.to_string_lossy().into_owned());
    let signals = on_main_thread(py)?;
    py.detach(|| execute(&cfg, &stem, &out, shard, threads, retry_failed, signals))
        .map_err(|f| match f {
            Interrupt::Signal(e) => e,
            Interrupt::Failed(f) => f.into_py(&sets),
        })
}

/// Why [`execute`] did not finish.
enum Interrupt {
    /// A signal handler raised (`KeyboardInterrupt`), or the study's thread could not
    /// be started: the exception to raise.
    Signal(PyErr),
    /// The study failed.
    Failed(Failure),
}

/// Runs the study on a thread of its own while this one looks at Python's signals
/// (with `signals`); then writes the regression and plots when every run is there.
fn execute(
    cfg: &StudyConfig,
    stem: &str,
    out: &Path,
    shard: Shard,
    threads: Option<usize>,
    retry_failed: bool,
    signals: bool,
) -> Result<StudyRun, Interrupt> {
    let failed = |e: StudyError| Interrupt::Failed(Failure::Study(e));
    let responses = paper_responses();
    let mut s = slider_study(&cfg.params, &cfg.runs, &responses)
        .map_err(failed)?
        .design(cfg.design.clone())
        .shard(shard)
        .retry_failed(retry_failed);
    if let Some(n) = threads {
        s = s.threads(n).map_err(failed)?;
    }
    let stop = AtomicBool::new(false);
    let mut sink = Stoppable {
        inner: StudyDir::open(out).map_err(failed)?,
        stop: &stop,
    };
    let (done_tx, done_rx) = mpsc::channel::<()>();
    let mut signal_error = None;
    let result = std::thread::scope(|scope| {
        // A system at its thread limit refuses the worker: an exception, not a panic.
        let worker = std::thread::Builder::new()
            .spawn_scoped(scope, || {
                let r = s.run(&mut sink, |spec| {
                    simulate_run(&cfg.params, spec, &responses, &stop)
                });
                let _ = done_tx.send(());
                r
            })
            .map_err(|e| {
                Interrupt::Signal(err(
                    Kind::Study,
                    format!("cannot start the study's thread: {e}"),
                ))
            })?;
        loop {
            match done_rx.recv_timeout(SIGNAL_PERIOD) {
                Ok(()) | Err(mpsc::RecvTimeoutError::Disconnected) => break,
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if signals
                        && signal_error.is_none()
                        && let Err(e) = Python::attach(|py| py.check_signals())
                    {
                        signal_error = Some(e);
                        stop.store(true, Ordering::Relaxed);
                    }
                }
            }
        }
        Ok(worker
            .join()
            .unwrap_or_else(|payload| std::panic::resume_unwind(payload)))
    })?;
    if let Some(e) = signal_error {
        return Err(Interrupt::Signal(e));
    }
    let summary = result.map_err(failed)?;
    let (_, all) = hdi::study::read_runs(&out.join(hdi::study::RUNS_CSV)).map_err(failed)?;
    let files = if all.len() == cfg.runs.len() {
        hdi::study::write_study_files(
            &all,
            cfg.runs.len(),
            Some(&cfg.design),
            &cfg.params,
            stem,
            out,
        )
        .map_err(failed)?
    } else {
        hdi::study::StudyFiles::default()
    };
    let (written, notes) = (files.written, files.notes);
    drop(sink);
    Ok(StudyRun {
        design_runs: summary.design_runs,
        shard_runs: summary.shard_runs,
        skipped: summary.skipped,
        ran: summary.ran,
        ok: summary.ok,
        failed: summary.failed,
        written,
        notes,
    })
}

/// The columns of a `runs.csv` (sorted by index): `index` (int64), `seed` (uint64),
/// `fingerprint`, `status`, `error` (lists of str), the eight factors, the responses
/// (NaN for a failed run) and `wall_time` (float64, SI), under the names of its header.
#[pyfunction]
pub fn read_runs<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let (responses, records) = hdi::study::read_runs(&path).map_err(|e| study_err(&e))?;
    let dict = PyDict::new(py);
    let floats = |f: &dyn Fn(&RunRecord) -> f64| -> Vec<f64> { records.iter().map(f).collect() };
    dict.set_item(
        "index",
        PyArray1::from_vec(py, records.iter().map(|r| r.index as i64).collect()),
    )?;
    dict.set_item(
        "seed",
        PyArray1::from_vec(py, records.iter().map(|r| r.seed).collect()),
    )?;
    dict.set_item(
        "fingerprint",
        PyList::new(py, records.iter().map(|r| r.fingerprint.to_string()))?,
    )?;
    for f in Factor::ALL {
        dict.set_item(
            f.name(),
            PyArray1::from_vec(py, floats(&|r: &RunRecord| r.value(f))),
        )?;
    }
    dict.set_item(
        "status",
        PyList::new(
            py,
            records
                .iter()
                .map(|r| if r.result.is_ok() { "ok" } else { "failed" }),
        )?,
    )?;
    dict.set_item(
        "error",
        PyList::new(
            py,
            records
                .iter()
                .map(|r| r.result.as_ref().err().cloned().unwrap_or_default()),
        )?,
    )?;
    for name in &responses {
        dict.set_item(
            name,
            PyArray1::from_vec(
                py,
                floats(&|r: &RunRecord| r.output(name).unwrap_or(f64::NAN)),
            ),
        )?;
    }
    dict.set_item(
        "wall_time",
        PyArray1::from_vec(py, floats(&|r: &RunRecord| r.wall_time)),
    )?;
    Ok(dict)
}
