//! One simulation run: the simulation and its initial state, and the run loop, which
//! calls the step policy (`policy.rs`), the stepper, the statistics window
//! (`window.rs`), the output sampler (`sampler.rs`) and the observer, switches the
//! pads' regimes at events, and builds the summary (`summary.rs`).

use std::ops::ControlFlow;
use std::sync::Arc;

use hdi_forces::Regime;
use hdi_ode::{OdeError, StepOutcome, Stepper};
use hdi_surface::{HeightField, MovingAverageWorkspace};
use nalgebra::{Matrix3, Vector3};

use crate::disk::{Disk, build_disk_with, generation_workspace};
use crate::error::SliderError;
use crate::model::{EVENT_NAMES, EVENTS_PER_PAD, State, Tripad};
use crate::params::{Params, Start};
use crate::policy::{StepPolicy, stepper_options};
use crate::sampler::Sampler;
use crate::statics::{equilibrium, solve3};
use crate::summary::{PadId, RegimeChange, Summary, Trajectory};
use crate::window::Window;

/// Sees every accepted step and every regime change of a run, without the run storing
/// them, and may stop the run. Every method has a default that watches nothing and
/// goes on.
///
/// A run stops at the end of the step for which [`Observer::on_step`] returns
/// [`ControlFlow::Break`], with [`SliderError::Stopped`]: that is how a caller cancels
/// a run from its progress display, a deadline or a signal (the Python package checks
/// Ctrl-C there), without a thread of its own or an unwind.
pub trait Observer {
    /// An accepted step from `t0` to `t1` \[s\], ending in state `y`, taken with the pads
    /// in `regimes` (the regimes before any switch at `t1`). `Break` stops the run.
    fn on_step(&mut self, t0: f64, t1: f64, y: &State, regimes: &[Regime; 3]) -> ControlFlow<()> {
        let _ = (t0, t1, y, regimes);
        ControlFlow::Continue(())
    }
    /// A regime change of one pad.
    fn on_regime_change(&mut self, change: &RegimeChange) {
        let _ = change;
    }
}

/// The observer that sees nothing.
impl Observer for () {}

/// The result of one run.
#[derive(Debug, Clone)]
pub struct Run {
    /// Maxima, regime fractions, event counts, work.
    pub summary: Summary,
    /// The state and pad quantities at the output interval; empty when the simulation
    /// keeps no trajectory ([`Simulation::keep_trajectory`]).
    pub trajectory: Trajectory,
    /// Every regime change of every pad, over the whole run.
    pub regime_changes: Vec<RegimeChange>,
}

/// A configured simulation: validated parameters and the disk built from them (or given).
/// Reuse it to run several times over the same disk; it is `Send + Sync`, and its runs
/// share the disk (an `Arc`), so threads can run it at once.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    disk: Arc<Disk>,
    /// Whether a run keeps its trajectory ([`Simulation::keep_trajectory`]).
    keep_trajectory: bool,
}

impl Simulation {
    /// Validates the parameters and builds their disk (generating a random surface, on
    /// as many threads as the machine has cores: [`build_disk`](crate::build_disk)).
    ///
    /// # Errors
    /// [`SliderError`] naming a bad parameter, or a surface that cannot be built.
    pub fn new(params: Params) -> Result<Self, SliderError> {
        Simulation::new_with(params, &mut generation_workspace())
    }

    /// Validates the parameters and builds their disk as [`Simulation::new`] does, bit
    /// for bit, generating a random surface in `workspace` ([`build_disk_with`]), on its
    /// threads: a thread that runs many simulations keeps one workspace for all of them,
    /// and a program that runs simulations in parallel gives each a workspace of one
    /// thread ([`MovingAverageWorkspace::new`]), as `hdi-study` does.
    ///
    /// # Errors
    /// As [`Simulation::new`].
    pub fn new_with(
        params: Params,
        workspace: &mut MovingAverageWorkspace,
    ) -> Result<Self, SliderError> {
        params.validate()?;
        let disk = Arc::new(build_disk_with(&params, workspace)?);
        Ok(Simulation {
            params,
            disk,
            keep_trajectory: true,
        })
    }

    /// A simulation over a disk of the caller's: any [`Disk`], such as
    /// [`Disk::Custom`] over a height field of the caller's, or an `Arc<Disk>` shared
    /// with other simulations (the surface parameters are then only kept as the
    /// record).
    ///
    /// # Errors
    /// [`SliderError`] naming a bad parameter.
    pub fn with_disk(params: Params, disk: impl Into<Arc<Disk>>) -> Result<Self, SliderError> {
        params.validate()?;
        Ok(Simulation {
            params,
            disk: disk.into(),
            keep_trajectory: true,
        })
    }

    /// Whether its runs keep their trajectory (by default they do). Without it a run
    /// reserves and fills no trajectory (16 numbers and 3 regimes a sample: 10 MB for
    /// the baseline's 80 001 samples) and skips the samples' disk lookups and forces;
    /// [`Run::trajectory`] is then empty, and everything else of the run (summary,
    /// regime changes, work counters) is the same, bit for bit. A study, which reads
    /// only the summary, runs without it.
    #[must_use]
    pub fn keep_trajectory(mut self, keep: bool) -> Self {
        self.keep_trajectory = keep;
        self
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The disk.
    #[must_use]
    pub fn disk(&self) -> &Disk {
        &self.disk
    }

    /// The disk, shared: clone it to build another simulation over the same disk.
    #[must_use]
    pub fn shared_disk(&self) -> &Arc<Disk> {
        &self.disk
    }

    /// Runs the simulation.
    ///
    /// # Errors
    /// [`SliderError::Chattering`] or [`SliderError::NonFinite`] when the run cannot go on.
    pub fn run(&self) -> Result<Run, SliderError> {
        self.run_with(&mut ())
    }

    /// Runs the simulation, showing every step and regime change to `observer`.
    ///
    /// # Errors
    /// As [`Simulation::run`].
    pub fn run_with<O: Observer + ?Sized>(&self, observer: &mut O) -> Result<Run, SliderError> {
        Runner::new(self, Arc::clone(&self.disk))?.run(None, observer)
    }

    /// Runs the simulation from the state `y0` at t = 0 instead of the start of
    /// `solver.start` (bridges and regimes follow from the gaps as at any start).
    ///
    /// # Errors
    /// As [`Simulation::run`], and [`SliderError::NonFinite`] for a non-finite `y0`.
    pub fn run_from<O: Observer + ?Sized>(
        &self,
        y0: State,
        observer: &mut O,
    ) -> Result<Run, SliderError> {
        if y0.iter().any(|v| !v.is_finite()) {
            return Err(SliderError::NonFinite {
                t: 0.0,
                regimes: "initial state".to_owned(),
            });
        }
        Runner::new(self, Arc::clone(&self.disk))?.run(Some(y0), observer)
    }
}

/// Runs one simulation of `params` (building its disk).
///
/// # Errors
/// As [`Simulation::new`] and [`Simulation::run`].
pub fn simulate(params: &Params) -> Result<Run, SliderError> {
    Simulation::new(params.clone())?.run()
}

/// The initial state of model.md §9.
///
/// # Errors
/// [`SliderError`] from the statics (plane start).
pub fn initial_state(params: &Params, sys: &Tripad) -> Result<State, SliderError> {
    let disk = sys.disk();
    let pads = sys.pads();
    let s: Vec<f64> = pads.iter().map(|&(x, y)| disk.height(x, y)).collect();
    match params.solver.start {
        Start::Paper => {
            // Level and at rest; the pad over the highest disk point sits on the disk.
            let z0 = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            Ok(State::new(z0, 0.0, 0.0, 0.0, 0.0, 0.0))
        }
        Start::Plane => {
            // Each pad on its local disk at its static indentation: z + xθ + yφ = s − δ.
            let eq = equilibrium(params)?;
            let a = Matrix3::new(
                1.0, pads[0].0, pads[0].1, 1.0, pads[1].0, pads[1].1, 1.0, pads[2].0, pads[2].1,
            );
            let b = Vector3::new(
                s[0] - eq.indentations[0],
                s[1] - eq.indentations[1],
                s[2] - eq.indentations[2],
            );
            let q = solve3(a, b)?;
            Ok(State::new(q[0], q[1], q[2], 0.0, 0.0, 0.0))
        }
    }
}

/// One run in progress: its parameters and its model.
struct Runner<'a> {
    params: &'a Params,
    keep_trajectory: bool,
    sys: Tripad,
}

impl<'a> Runner<'a> {
    fn new(sim: &'a Simulation, disk: Arc<Disk>) -> Result<Self, SliderError> {
        let sys = Tripad::new(&sim.params, disk)?;
        Ok(Runner {
            params: &sim.params,
            keep_trajectory: sim.keep_trajectory,
            sys,
        })
    }

    fn map_ode(&self, e: OdeError) -> SliderError {
        match e {
            OdeError::Chattering {
                t,
                index,
                count,
                window,
            } => SliderError::Chattering {
                t,
                pad: PadId::from_index(index / EVENTS_PER_PAD).unwrap_or(PadId::ALL[0]),
                function: EVENT_NAMES[index % EVENTS_PER_PAD],
                count,
                window,
            },
            OdeError::NonFinite { t } => SliderError::NonFinite {
                t,
                regimes: format!("{:?}", self.sys.regimes()),
            },
            other => SliderError::Ode(other),
        }
    }

    /// The run loop: the policy bounds each step, the stepper takes it, the window
    /// counts it, the sampler samples it, the observer sees it, and at an event the
    /// pads switch their regimes.
    fn run<O: Observer + ?Sized>(
        mut self,
        y0: Option<State>,
        observer: &mut O,
    ) -> Result<Run, SliderError> {
        let v = &self.params.solver;
        let y0 = match y0 {
            Some(y) => y,
            None => initial_state(self.params, &self.sys)?,
        };
        self.sys.start(0.0, &y0);
        let options = stepper_options(self.params);
        let mut stepper =
            Stepper::new(&mut self.sys, 0.0, y0, options).map_err(|e| self.map_ode(e))?;
        let policy = StepPolicy::new(v);
        let mut window = Window::new(v.settle_time, v.duration, self.params.contact.law);
        let mut sampler = Sampler::new(v.duration, v.output_interval, self.keep_trajectory)?;
        let mut regime_changes = Vec::new();
        sampler.sample(&self.sys, &y0);
        let (mut t0, mut kin0) = (0.0, self.sys.kinematics(0.0, &y0));
        window.open(&kin0);
        while let Some(h) = policy.bound(&self.sys, t0, v.duration) {
            if stepper.stats().steps >= v.max_steps {
                return Err(SliderError::StepBudget {
                    t: t0,
                    duration: v.duration,
                    max_steps: v.max_steps,
                });
            }
            let during = self.sys.regimes();
            let outcome = stepper
                .step(&mut self.sys, h)
                .map_err(|e| self.map_ode(e))?;
            let (t1, y1) = (stepper.t(), *stepper.y());
            // The stepper has just evaluated the events at (t1, y1): the pads are cached.
            let kin1 = self.sys.kinematics(t1, &y1);
            window.step(&self.sys, &during, (t0, &kin0), (t1, &kin1));
            if sampler.due(t1) {
                // Before any switch: the dense output's end derivative is the step's.
                let dense = stepper
                    .dense_output(&mut self.sys)
                    .map_err(|e| self.map_ode(e))?;
                sampler
                    .take(&self.sys, &dense)
                    .map_err(|e| self.map_ode(e))?;
            }
            if observer.on_step(t0, t1, &y1, &during).is_break() {
                return Err(SliderError::Stopped { t: t1 });
            }
            if let StepOutcome::Event { .. } = outcome {
                let switched = self.sys.settle_regimes(t1, &y1);
                for (pad, (from, to)) in switched.into_iter().enumerate() {
                    if from != to {
                        let change = RegimeChange {
                            t: t1,
                            pad: PadId::ALL[pad],
                            from,
                            to,
                        };
                        window.change(&change);
                        observer.on_regime_change(&change);
                        regime_changes.push(change);
                    }
                }
                stepper.refresh_events(&mut self.sys);
                window.landing(&self.sys, t1, &kin1);
            }
            (t0, kin0) = (t1, kin1);
        }
        let span = (window.start, window.end);
        let pads = window.finish();
        let summary = Summary::build(pads, span, stepper.stats(), self.params, self.sys.disk());
        Ok(Run {
            summary,
            trajectory: sampler.finish(),
            regime_changes,
        })
    }
}
