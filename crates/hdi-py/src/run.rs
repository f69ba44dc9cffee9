//! `hdi.simulate`: one run with the GIL released, its summary as the JSON of
//! `summary.json`, its trajectory as NumPy arrays that take over the run's own vectors
//! (no copy, no Python object per sample), and Ctrl-C.
//!
//! ## Stopping a run
//!
//! A run checks every [`CHECK_EVERY`] accepted steps whether it should stop: a flag
//! (set by a study that was interrupted), and, on Python's main thread (the one thread
//! where Python runs its signal handlers), every [`SIGNAL_PERIOD`] of wall time,
//! Python's pending signals (`Python::attach(|py| py.check_signals())`, which raises
//! `KeyboardInterrupt` after a Ctrl-C). [`Watch`] does this as the run's [`Observer`]:
//! to stop, its `on_step` returns [`ControlFlow::Break`], and the run loop of
//! hdi-slider ends at that step with [`SliderError::Stopped`], dropping the run's
//! state as at any early return. [`run_watched`] turns that error into [`Stopped`],
//! and the caller raises the watch's exception (the `KeyboardInterrupt`), or, for a
//! stop it did not cause, records the run as interrupted.

use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use hdi::slider::{
    Disk, Observer, Params, Regime, Run, RunReport, Simulation, SliderError, State, Trajectory,
    available_memory, regime_index, run_memory,
};
use hdi::surface::Surface;
use numpy::{Element, PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{Kind, err, slider_err};
use crate::params::PyParams;

/// Accepted steps between two looks at the stop flag and the clock.
pub const CHECK_EVERY: u32 = 256;

/// Wall time between two looks at Python's signals.
pub const SIGNAL_PERIOD: Duration = Duration::from_millis(50);

/// A run that its [`Watch`] stopped.
pub struct Stopped;

/// Watches a run for a reason to stop it: a flag, and Python's signals.
pub struct Watch<'a> {
    stop: &'a AtomicBool,
    signals: bool,
    steps: u32,
    last: Instant,
    /// The exception of the signal handler that stopped the run (`KeyboardInterrupt`).
    pub error: Option<PyErr>,
}

impl<'a> Watch<'a> {
    /// Stops when `stop` is set, and, with `signals`, when a Python signal handler
    /// raises (then `stop` is set too).
    pub fn new(stop: &'a AtomicBool, signals: bool) -> Self {
        Watch {
            stop,
            signals,
            steps: 0,
            last: Instant::now(),
            error: None,
        }
    }
}

impl Observer for Watch<'_> {
    #[inline]
    fn on_step(
        &mut self,
        _t0: f64,
        _t1: f64,
        _y: &State,
        _regimes: &[Regime; 3],
    ) -> ControlFlow<()> {
        self.steps = self.steps.wrapping_add(1);
        if !self.steps.is_multiple_of(CHECK_EVERY) {
            return ControlFlow::Continue(());
        }
        if self.stop.load(Ordering::Relaxed) {
            return ControlFlow::Break(());
        }
        if self.signals && self.last.elapsed() >= SIGNAL_PERIOD {
            self.last = Instant::now();
            if let Err(e) = Python::attach(|py| py.check_signals()) {
                self.error = Some(e);
                self.stop.store(true, Ordering::Relaxed);
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    }
}

/// Runs `sim` under `watch`: `Err(Stopped)` if the watch stopped it.
pub fn run_watched(
    sim: &Simulation,
    watch: &mut Watch<'_>,
) -> Result<Result<Run, SliderError>, Stopped> {
    match sim.run_with(watch) {
        Err(SliderError::Stopped { .. }) => Err(Stopped),
        result => Ok(result),
    }
}

/// Whether the calling thread is Python's main thread, where signal handlers run.
pub fn on_main_thread(py: Python<'_>) -> PyResult<bool> {
    let threading = py.import("threading")?;
    let main = threading.call_method0("main_thread")?;
    let current = threading.call_method0("current_thread")?;
    Ok(main.is(&current))
}

/// A user's height grid: heights \[m\] row-major, shape (n_y, n_x), spacings \[m\].
struct Heights {
    values: Vec<f64>,
    nx: usize,
    ny: usize,
    dx: f64,
    dy: f64,
}

/// What a finished run hands to Python: the report's JSON and the run.
struct Finished {
    report: String,
    run: Run,
}

/// What to change when a run does not fit in memory (the command line's hint, less its
/// `--max-memory`).
const MEMORY_HINT: &str = "shorten solver.duration or lower disk.velocity (the disk grid), \
    give a smaller surface.nx and surface.ny, or raise solver.output_interval (the trajectory)";

/// Builds the simulation (the disk of `params`, or `heights`) and runs it, after
/// checking its memory against the machine's available memory, as `hdi simulate` does.
fn run_native(params: Params, heights: Option<Heights>, signals: bool) -> Result<Finished, PyErr> {
    run_memory(&params)
        .and_then(|m| {
            let budget = available_memory();
            m.check(budget.bytes, budget.source, MEMORY_HINT)
        })
        .map_err(|e| slider_err(&e))?;
    let start = Instant::now();
    let sim = match heights {
        None => Simulation::new(params),
        Some(h) => {
            let surface = Surface::from_heights(h.nx, h.ny, h.dx, h.dy, h.values)
                .map_err(|e| err(Kind::Config, format!("surface: {e}")))?
                .with_interpolation(params.surface.interpolation);
            Simulation::with_disk(params, Disk::Grid(surface))
        }
    }
    .map_err(|e| slider_err(&e))?;
    let stop = AtomicBool::new(false);
    let mut watch = Watch::new(&stop, signals);
    let run = match run_watched(&sim, &mut watch) {
        Ok(result) => result.map_err(|e| slider_err(&e))?,
        Err(Stopped) => {
            return Err(watch
                .error
                .unwrap_or_else(|| err(Kind::Run, "the run was stopped")));
        }
    };
    let report = RunReport::new(&run, start.elapsed().as_secs_f64());
    let report = serde_json::to_string(&report).map_err(|e| err(Kind::Run, e.to_string()))?;
    Ok(Finished { report, run })
}

/// The trajectory's columns in the order of `Trajectory::column_names()`, each a NumPy
/// array that owns the run's own vector (the regimes as their index 0–3, in float64).
fn columns<'py>(py: Python<'py>, traj: Trajectory) -> PyResult<Bound<'py, PyDict>> {
    let names = Trajectory::column_names();
    // Where each column of `columns()` lives, to check the order taken below.
    let expected: Vec<Option<*const f64>> = traj
        .columns()
        .iter()
        .map(|c| match c {
            hdi::slider::Column::Values(v) => Some(v.as_ptr()),
            hdi::slider::Column::Regimes(_) => None,
        })
        .collect();
    let Trajectory {
        t,
        z,
        pitch,
        roll,
        gap,
        disk,
        regime,
        force_z,
        pressure,
    } = traj;
    let mut ordered: Vec<Vec<f64>> = vec![t, z, pitch, roll];
    for (((g, d), r), (f, p)) in gap
        .into_iter()
        .zip(disk)
        .zip(regime)
        .zip(force_z.into_iter().zip(pressure))
    {
        let r: Vec<f64> = r.iter().map(|&x| regime_index(x) as f64).collect();
        ordered.extend([g, d, r, f, p]);
    }
    let same_order = ordered.len() == expected.len()
        && ordered
            .iter()
            .zip(&expected)
            .all(|(v, e)| e.is_none_or(|p| p == v.as_ptr()));
    if !same_order || names.len() != ordered.len() {
        return Err(err(
            Kind::Run,
            "internal: the columns of hdi_slider::Trajectory changed; update hdi-py's run.rs",
        ));
    }
    let dict = PyDict::new(py);
    for (name, v) in names.into_iter().zip(ordered) {
        dict.set_item(name, PyArray1::from_vec(py, v))?;
    }
    Ok(dict)
}

/// The regime changes as arrays: time \[s\], pad (1–3), regimes before and after (their
/// index 0–3).
fn changes<'py>(py: Python<'py>, run: &Run) -> PyResult<Bound<'py, PyDict>> {
    let c = &run.regime_changes;
    let dict = PyDict::new(py);
    dict.set_item(
        "t_s",
        PyArray1::from_vec(py, c.iter().map(|c| c.t).collect()),
    )?;
    dict.set_item(
        "pad",
        PyArray1::from_vec(py, c.iter().map(|c| c.pad.number() as i64).collect()),
    )?;
    dict.set_item(
        "from",
        PyArray1::from_vec(py, c.iter().map(|c| regime_index(c.from) as i64).collect()),
    )?;
    dict.set_item(
        "to",
        PyArray1::from_vec(py, c.iter().map(|c| regime_index(c.to) as i64).collect()),
    )?;
    Ok(dict)
}

/// The heights of a 2-D NumPy array of `T` as one row-major `Vec<f64>` and its shape
/// (n_y, n_x), or `None` if `a` is no such array. The one copy there is: one pass
/// over the array, over its memory when it is C-contiguous, else in its logical order
/// (any strides), each element widened to f64 (exact from float32).
fn heights_of<T: Element + Copy>(
    a: &Bound<'_, PyAny>,
    widen: impl Fn(T) -> f64,
) -> Option<PyResult<(Vec<f64>, usize, usize)>> {
    let array = a.cast::<PyArray2<T>>().ok()?;
    Some((|| {
        let ro = array.try_readonly()?;
        let view = ro.as_array();
        let (ny, nx) = view.dim();
        let values = match view.as_slice() {
            Some(s) => s.iter().map(|&x| widen(x)).collect(),
            None => view.iter().map(|&x| widen(x)).collect(),
        };
        Ok((values, nx, ny))
    })())
}

/// Runs one simulation of `params` (over `heights` \[m\], a 2-D float64 or float32
/// array of shape (n_y, n_x), spacings `dx`, `dy` \[m\], when given): returns the text
/// of `summary.json`, the columns of `trajectory.csv` and the regime changes.
#[pyfunction]
#[pyo3(signature = (params, heights=None, dx=None, dy=None))]
pub fn simulate<'py>(
    py: Python<'py>,
    params: PyRef<'py, PyParams>,
    heights: Option<Bound<'py, PyAny>>,
    dx: Option<f64>,
    dy: Option<f64>,
) -> PyResult<(String, Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let mut p = params.inner.clone();
    drop(params);
    let heights = match heights {
        None => None,
        Some(a) => {
            let (values, nx, ny) = heights_of::<f64>(&a, |x| x)
                .or_else(|| heights_of::<f32>(&a, f64::from))
                .unwrap_or_else(|| {
                    Err(err(
                        Kind::Config,
                        "surface: expected a 2-D float64 or float32 NumPy array of heights",
                    ))
                })?;
            let h = Heights {
                values,
                nx,
                ny,
                dx: dx.unwrap_or(p.surface.dx),
                dy: dy.unwrap_or(p.surface.dy),
            };
            // The record of the run: the grid it ran over.
            p.surface.dx = h.dx;
            p.surface.dy = h.dy;
            p.surface.nx = Some(nx);
            p.surface.ny = Some(ny);
            Some(h)
        }
    };
    let signals = on_main_thread(py)?;
    let finished = py.detach(move || run_native(p, heights, signals))?;
    let changes = changes(py, &finished.run)?;
    let columns = columns(py, finished.run.trajectory)?;
    Ok((finished.report, columns, changes))
}

/// The wall time \[s\] of `hdi.simulate`'s work done in Rust alone (building the
/// disk, the run, the report and its JSON), for measuring what calling from Python
/// adds.
#[pyfunction]
pub fn rust_wall_time(py: Python<'_>, params: PyRef<'_, PyParams>) -> PyResult<f64> {
    let p = params.inner.clone();
    drop(params);
    py.detach(move || {
        let start = Instant::now();
        let f = run_native(p, None, false)?;
        let wall = start.elapsed().as_secs_f64();
        drop(f);
        Ok(wall)
    })
}
