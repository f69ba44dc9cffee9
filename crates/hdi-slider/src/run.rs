//! One simulation run: initial state, the stepping loop with its regime switches, the
//! statistics of model.md §9 and the sampled trajectory.

use hdi_forces::Regime;
use hdi_ode::{
    AdaptiveOptions, ChatterGuard, CubicHermite, GillForm, OdeError, StepControl, StepOutcome,
    Stepper, StepperOptions,
};
use std::sync::Arc;

use hdi_surface::HeightField;

use crate::disk::{Disk, build_disk, grid_size};
use crate::error::SliderError;
use crate::model::{EVENT_NAMES, EVENTS_PER_PAD, PadKinematics, State, Tripad};
use crate::params::{ContactModel, Params, Policy, Start, SurfaceKind};
use crate::statics::{equilibrium, solve3};
use crate::summary::{
    EventCounts, PadId, PadSummary, RegimeChange, Summary, Trajectory, Work, regime_index,
};
use nalgebra::{Matrix3, Vector3};

/// Sees every accepted step and every regime change of a run, without the run storing
/// them. Every method has an empty default.
pub trait Observer {
    /// An accepted step from `t0` to `t1` \[s\], ending in state `y`, taken with the pads
    /// in `regimes` (the regimes before any switch at `t1`).
    fn on_step(&mut self, t0: f64, t1: f64, y: &State, regimes: &[Regime; 3]) {
        let _ = (t0, t1, y, regimes);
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
    /// The state and pad quantities at the output interval.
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
}

impl Simulation {
    /// Validates the parameters and builds their disk (generating a random surface).
    ///
    /// # Errors
    /// [`SliderError`] naming a bad parameter, or a surface that cannot be built.
    pub fn new(params: Params) -> Result<Self, SliderError> {
        params.validate()?;
        let disk = Arc::new(build_disk(&params)?);
        Ok(Simulation { params, disk })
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
        })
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
        Runner::new(&self.params, Arc::clone(&self.disk))?.run(None, observer)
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
        Runner::new(&self.params, Arc::clone(&self.disk))?.run(Some(y0), observer)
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

/// The state of one run in progress.
struct Runner<'a> {
    params: &'a Params,
    sys: Tripad,
}

/// Accumulators of the statistics window.
struct Window {
    start: f64,
    end: f64,
    pads: [PadSummary; 3],
    time: [[f64; 4]; 3],
}

impl Window {
    fn new(start: f64, end: f64) -> Self {
        let pad = PadSummary {
            max_gap: f64::NEG_INFINITY,
            min_gap: f64::INFINITY,
            max_gap_time: start,
            max_contact_pressure: 0.0,
            regime_fractions: [0.0; 4],
            events: EventCounts::default(),
        };
        Window {
            start,
            end,
            pads: [pad; 3],
            time: [[0.0; 4]; 3],
        }
    }

    fn gap(&mut self, pad: usize, g: f64, t: f64) {
        let p = &mut self.pads[pad];
        if g > p.max_gap {
            p.max_gap = g;
            p.max_gap_time = t;
        }
        p.min_gap = p.min_gap.min(g);
    }

    fn pressure(&mut self, pad: usize, p: f64) {
        let best = &mut self.pads[pad].max_contact_pressure;
        *best = best.max(p);
    }
}

impl<'a> Runner<'a> {
    fn new(params: &'a Params, disk: Arc<Disk>) -> Result<Self, SliderError> {
        let sys = Tripad::new(params, disk)?;
        Ok(Runner { params, sys })
    }

    fn options(&self) -> StepperOptions<6> {
        let v = &self.params.solver;
        let control = match v.policy {
            Policy::Paper => StepControl::Fixed,
            Policy::Adaptive => {
                let hl = 0.5 * self.params.slider.length;
                let hw = 0.5 * self.params.slider.width;
                let (p, r) = (v.atol_position, v.atol_velocity);
                StepControl::Adaptive(AdaptiveOptions {
                    rtol: v.rtol,
                    atol: State::new(p, p / hl, p / hw, r, r / hl, r / hw),
                    h_init: v.step_contact,
                    ..AdaptiveOptions::default()
                })
            }
        };
        StepperOptions {
            locator: v.locator,
            event_time_tol: v.event_tolerance,
            // model.md §8's guard, in absolute time: the slider's time scale is known.
            chatter: ChatterGuard::Window {
                max_events: v.chatter_max_events,
                window: v.chatter_window,
            },
            control,
            form: GillForm::Butcher,
            ..StepperOptions::default()
        }
    }

    /// The paper's step for the current regimes: the finest regime present sets it.
    fn paper_step(&self) -> f64 {
        let v = &self.params.solver;
        if self.sys.regimes().contains(&Regime::Jumping) {
            v.step_jumping
        } else if self.sys.regimes().contains(&Regime::Contacting) {
            v.step_contact
        } else {
            v.step_flying
        }
    }

    /// Time \[s\] of the next cell edge that any pad crosses after `t`, if the disk is a
    /// grid: there the interpolant's second derivative jumps.
    fn next_cell_edge(&self, t: f64) -> f64 {
        let Some((dx, dy)) = self.sys.disk().breakpoint_spacing() else {
            return f64::INFINITY;
        };
        let (v, u) = self.sys.speeds();
        let mut next = f64::INFINITY;
        for &(x, y) in self.sys.pads() {
            for (pos, speed, d) in [(x, v, dx), (y, u, dy)] {
                if speed == 0.0 {
                    continue;
                }
                let now = pos + speed * t;
                // Skip an edge we stand on (to a millionth of a cell's crossing time).
                let eps = 1e-6 * d;
                let edge = if speed > 0.0 {
                    ((now + eps) / d).floor() * d + d
                } else {
                    ((now - eps) / d).ceil() * d - d
                };
                next = next.min(t + (edge - now) / speed);
            }
        }
        next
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

    /// Contact pressure of pad `i` \[Pa\] at kinematics `k` in regime `r`.
    fn pressure(&self, i: usize, k: &PadKinematics, t: f64) -> f64 {
        let f = self.sys.pad_force(i, k, t);
        let a = self.sys.contacts()[i].contact_radius;
        f.contact / (std::f64::consts::PI * a * a)
    }

    /// Maximum gap and peak contact pressure of pad `i` over one accepted step from
    /// (t0, k0) to (t1, k1) taken in `regime`, counting only what lies in the window.
    ///
    /// Between the step's ends the pad's gap is the cubic Hermite of its values and
    /// rates; its interior maximum is where that cubic is stationary, and the contact
    /// pressure's interior peak where the linear contact force along it is.
    fn step_statistics(
        &self,
        win: &mut Window,
        i: usize,
        regime: Regime,
        (t0, k0): (f64, &PadKinematics),
        (t1, k1): (f64, &PadKinematics),
    ) {
        let settle = win.start;
        let hs = t1 - t0;
        let gap = CubicHermite::from_ends(hs, k0.gap, k0.gap_rate, k1.gap, k1.gap_rate);
        win.gap(i, k1.gap, t1);
        // The Hermite basis bounds the cubic (CubicHermite::upper_bound): where the bound
        // cannot beat the window's maximum, the interior search is skipped: the same
        // result, cheaper.
        let straddles = t0 < settle;
        if straddles || gap.upper_bound() > win.pads[i].max_gap {
            let [c0, c1] = gap.stationary_points();
            let c2 = straddles.then(|| (settle - t0) / hs);
            for s in [c0, c1, c2].into_iter().flatten() {
                if t0 + s * hs >= settle {
                    win.gap(i, gap.value(s), t0 + s * hs);
                }
            }
        }
        // The step's start was the previous step's end, or an event landing whose new
        // regime's pressure the loop counted there: only the end is new.
        let mut pmax = self.pressure(i, k1, t1);
        if regime == Regime::Contacting {
            let c = self.sys.contacts()[i];
            let area = std::f64::consts::PI * c.contact_radius * c.contact_radius;
            let deepest = -gap.lower_bound();
            let fastest = gap.slope_bound() / hs;
            let bound = (c.stiffness * deepest + c.damping * fastest) / area;
            // The bound is the linear law's; other laws always search.
            let linear = self.params.contact.law == ContactModel::Linear;
            if !linear || bound > win.pads[i].max_contact_pressure.max(pmax) {
                let [a0, a1, a2, a3] = gap.coefficients();
                // The linear contact force −k g − c ġ along the cubic: α = −k, β = −c/h.
                for s in gap
                    .combination_stationary_points(-c.stiffness, -(c.damping / hs))
                    .into_iter()
                    .flatten()
                {
                    if t0 + s * hs >= settle {
                        let k = PadKinematics {
                            gap: a0 + s * (a1 + s * (a2 + s * a3)),
                            gap_rate: (a1 + s * (2.0 * a2 + 3.0 * s * a3)) / hs,
                            disk: 0.0,
                        };
                        pmax = pmax.max(self.pressure(i, &k, t0 + s * hs));
                    }
                }
            }
        }
        win.pressure(i, pmax);
    }

    fn sample(&self, traj: &mut Trajectory, t: f64, y: &State) {
        traj.t.push(t);
        traj.z.push(y[0]);
        traj.pitch.push(y[1]);
        traj.roll.push(y[2]);
        for i in 0..3 {
            let k = self.sys.pad(i, t, y);
            let f = self.sys.pad_force(i, &k, t);
            let a = self.sys.contacts()[i].contact_radius;
            traj.gap[i].push(k.gap);
            traj.disk[i].push(k.disk);
            traj.regime[i].push(self.sys.states[i].regime);
            traj.force_z[i].push(f.z);
            traj.pressure[i].push(f.contact / (std::f64::consts::PI * a * a));
        }
    }

    fn run<O: Observer + ?Sized>(
        mut self,
        y0: Option<State>,
        observer: &mut O,
    ) -> Result<Run, SliderError> {
        let v = &self.params.solver;
        let (t_end, settle, dt_out) = (v.duration, v.settle_time, v.output_interval);
        let y0 = match y0 {
            Some(y) => y,
            None => initial_state(self.params, &self.sys)?,
        };
        self.sys.start(0.0, &y0);
        let options = self.options();
        let mut stepper =
            Stepper::new(&mut self.sys, 0.0, y0, options).map_err(|e| self.map_ode(e))?;

        let mut win = Window::new(settle, t_end);
        let mut traj = Trajectory::default();
        let n_out = (t_end / dt_out).floor() as usize + 1;
        for c in [&mut traj.t, &mut traj.z, &mut traj.pitch, &mut traj.roll] {
            c.reserve(n_out);
        }
        for i in 0..3 {
            for c in [
                &mut traj.gap[i],
                &mut traj.disk[i],
                &mut traj.force_z[i],
                &mut traj.pressure[i],
            ] {
                c.reserve(n_out);
            }
            traj.regime[i].reserve(n_out);
        }
        let mut regime_changes = Vec::new();
        self.sample(&mut traj, 0.0, &y0);
        let mut next_out = 1usize;

        let mut t0 = 0.0;
        let mut kin_prev = self.sys.kinematics(0.0, &y0);
        if settle == 0.0 {
            for (i, k) in kin_prev.iter().enumerate() {
                win.gap(i, k.gap, 0.0);
            }
        }
        let adaptive = matches!(v.policy, Policy::Adaptive);
        loop {
            let remaining = t_end - t0;
            if remaining <= 1e-12 * t_end {
                break;
            }
            let mut h = if adaptive {
                v.max_step
            } else {
                self.paper_step()
            };
            if adaptive && v.land_on_cells {
                h = h.min(self.next_cell_edge(t0) - t0);
            }
            h = h.min(remaining);
            let during = self.sys.regimes();
            let outcome = stepper
                .step(&mut self.sys, h)
                .map_err(|e| self.map_ode(e))?;
            let t1 = stepper.t();
            let y1 = *stepper.y();
            // The stepper has just evaluated the events at (t1, y1): the pads are cached.
            let kin = self.sys.kinematics(t1, &y1);

            // Statistics over the part of [t0, t1] inside the window.
            // A step ending exactly at the window's start counts its end (t1 = settle),
            // so every point of the window is some step's end or an event landing.
            let lo = t0.max(settle);
            if t1 >= settle {
                for (i, r) in during.iter().enumerate() {
                    win.time[i][regime_index(*r)] += t1 - lo;
                }
                for i in 0..3 {
                    self.step_statistics(&mut win, i, during[i], (t0, &kin_prev[i]), (t1, &kin[i]));
                }
            }

            // Output samples in (t0, t1], from the stepper's dense output of the step
            // (the derivatives at both ends are its own; the next step reuses f1).
            let mut t_out = next_out as f64 * dt_out;
            if t_out <= t1 * (1.0 + 1e-14) && next_out < n_out {
                let dense = stepper
                    .dense_output(&mut self.sys)
                    .map_err(|e| self.map_ode(e))?;
                while t_out <= t1 * (1.0 + 1e-14) && next_out < n_out {
                    let y = dense
                        .interpolate(t_out.min(t1))
                        .map_err(|e| self.map_ode(e))?;
                    self.sample(&mut traj, t_out, &y);
                    next_out += 1;
                    t_out = next_out as f64 * dt_out;
                }
            }
            observer.on_step(t0, t1, &y1, &during);

            if let StepOutcome::Event { .. } = outcome {
                let changes = self.sys.settle_regimes(t1, &y1);
                for (pad, (from, to)) in changes.into_iter().enumerate() {
                    if from != to {
                        let change = RegimeChange {
                            t: t1,
                            pad: PadId::ALL[pad],
                            from,
                            to,
                        };
                        if t1 >= settle {
                            win.pads[pad].events.record(from, to);
                        }
                        observer.on_regime_change(&change);
                        regime_changes.push(change);
                    }
                }
                stepper.refresh_events(&mut self.sys);
                if t1 >= settle {
                    // The new regime's pressure at the landing (a damper's jump on touching).
                    for (i, k) in kin.iter().enumerate() {
                        win.pressure(i, self.pressure(i, k, t1));
                    }
                }
            }
            t0 = t1;
            kin_prev = kin;
        }

        let span = (win.end - win.start).max(f64::MIN_POSITIVE);
        for (pad, time) in win.pads.iter_mut().zip(&win.time) {
            for (f, t) in pad.regime_fractions.iter_mut().zip(time) {
                *f = t / span;
            }
        }
        let st = stepper.stats();
        let summary = Summary {
            z1max: win.pads[0].max_gap,
            z1max_time: win.pads[0].max_gap_time,
            max_contact_pressure: win.pads[0].max_contact_pressure,
            window_start: win.start,
            window_end: win.end,
            pads: win.pads,
            work: Work {
                steps: st.steps,
                rejected: st.rejected,
                rhs_calls: st.rhs_calls,
                event_calls: st.event_calls,
                events: st.events,
                refinements: st.refinements,
            },
            seed: self.params.surface.seed,
            grid: match self.sys.disk() {
                Disk::Grid(s) => Some((s.nx(), s.ny())),
                Disk::Custom(_) => None,
                _ if self.params.surface.kind == SurfaceKind::Random => {
                    Some(grid_size(self.params))
                }
                _ => None,
            },
            params: self.params.clone(),
        };
        Ok(Run {
            summary,
            trajectory: traj,
            regime_changes,
        })
    }
}
