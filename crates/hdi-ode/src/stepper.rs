//! The stepper: owns time, state and event values; one step at a time.

use crate::gill::{gill_step_register_with_derivative, gill_step_with_derivative};
use crate::{
    AdaptiveOptions, ChatterGuard, Crossing, DenseStep, ErrorNorm, EventSpec, GillForm, Locator,
    OdeError, Stats, StepControl, StepperOptions, System,
};
use nalgebra::SVector;

/// What one call of [`Stepper::step`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The step was taken in full; no event function changed side.
    Advanced {
        /// The new time t \[s\].
        t: f64,
    },
    /// The step ended exactly on the stop time set by
    /// [`Stepper::set_stop_time`] (`t` is that time, bit for bit), which is then
    /// cleared.
    StopReached {
        /// The new time t \[s\], the stop time.
        t: f64,
    },
    /// The step stopped just past the earliest crossing of an event function.
    Event {
        /// Index of the event function that crossed (the earliest by the final
        /// bracket's secant estimate when several crossed inside it; all of
        /// them are in [`Stepper::crossed`]).
        index: usize,
        /// The landing time t \[s\], at most `event_time_tol · h` past the crossing.
        t: f64,
    },
}

/// Where the last accepted step's end (y1, f1) is, for its dense output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum End {
    /// No step since the stepper was built or its state was set, or the system changed
    /// before f1 was taken.
    Lost,
    /// At the current point, under the step's discrete state: the derivative there
    /// (`f`, evaluated if not yet) is f1.
    Current,
    /// In `saved_end`: taken, then the system changed.
    Saved,
}

/// How a trial step is propagated from its start: one Gill step, or (under
/// step-doubling control) two half steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Propagation {
    Single,
    Doubled,
}

/// The end of an accepted trial step: its length, its end time and whether that is
/// the stop time.
#[derive(Debug, Clone, Copy)]
struct Ends {
    /// Length of the accepted trial step τ \[s\].
    tau: f64,
    /// Its end time t1 \[s\]: t + τ, or the stop time exactly.
    t1: f64,
    /// Whether t1 is the stop time.
    stop: bool,
}

/// The start point of a trial step, fixed while the step is tried and refined.
struct Start<const N: usize> {
    t: f64,
    y: SVector<f64, N>,
    q: SVector<f64, N>,
    f: SVector<f64, N>,
}

/// A Runge–Kutta–Gill stepper with event location.
///
/// It owns t, y (and Gill's register q), the event values at the current point, the
/// last step's ends for its dense output, an optional stop time and the work counters;
/// [`step`](Self::step) takes one step and says whether it advanced, stopped on an
/// event or reached the stop time, so that the caller can switch its system's discrete
/// state and go on (after [`refresh_events`](Self::refresh_events)), or apply a jump
/// ([`set_state`](Self::set_state)).
///
/// No heap is touched after [`new`](Self::new): the event buffers, the list of passing
/// crossings and the chatter guard's ring are allocated there, once.
#[derive(Debug, Clone)]
pub struct Stepper<const N: usize> {
    t: f64,
    /// Start time of the last accepted step t0 \[s\].
    t_prev: f64,
    y: SVector<f64, N>,
    /// The derivative f(t, y), valid when `f_valid`.
    f: SVector<f64, N>,
    /// State and derivative at the last step's start (its dense output's t0 end).
    y_prev: SVector<f64, N>,
    f_prev: SVector<f64, N>,
    q: SVector<f64, N>,
    f_valid: bool,
    /// Where the last step's end (y1, f1) is, for its dense output.
    end: End,
    /// The last step's end (y1, f1), kept when the system changed after f1 was taken.
    saved_end: (SVector<f64, N>, SVector<f64, N>),
    /// Event values at the current point.
    g: Vec<f64>,
    /// Scratch: event values at the bracket's ends and at a trial point.
    g_lo: Vec<f64>,
    g_hi: Vec<f64>,
    g_mid: Vec<f64>,
    /// Scratch: event values where the step lands, while passing crossings are located.
    g_land: Vec<f64>,
    /// Which terminal functions crossed in the last step (all false after an advance).
    crossed: Vec<bool>,
    /// Whether any of `crossed` may be true.
    any_crossed: bool,
    /// The specs of the event functions, read from the system at construction and at
    /// every refresh.
    specs: Vec<EventSpec>,
    /// Every spec is the default (either direction, terminal): the plain side test.
    plain: bool,
    /// Some function is terminal; some function is passing.
    has_terminal: bool,
    has_passing: bool,
    /// Passing crossings located in the last step, in time order.
    passed: Vec<Crossing<N>>,
    /// Ring of the last event times, for the chatter guard.
    chatter: Vec<f64>,
    chatter_next: usize,
    /// Step proposed by the error controller h_next \[s\] (adaptive only).
    h_next: f64,
    /// The stop time t_stop \[s\], if set.
    t_stop: Option<f64>,
    options: StepperOptions<N>,
    stats: Stats,
}

#[inline]
fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Side of a switching function (model.md §9): `true` for g > 0, `false` for g ≤ 0.
#[inline]
fn side(g: f64) -> bool {
    g > 0.0
}

#[inline]
fn any_crossed(start: &[f64], end: &[f64]) -> bool {
    start.iter().zip(end).any(|(&a, &b)| side(a) != side(b))
}

impl<const N: usize> Stepper<N> {
    /// A stepper at (t0, y0), with the event functions evaluated there.
    ///
    /// # Errors
    /// An invalid option ([`StepperOptions::validate`]); [`OdeError::InvalidOption`]
    /// for a non-finite `t0`; [`OdeError::NonFinite`] for a non-finite `y0`
    /// or event value at the start.
    pub fn new<S: System<N>>(
        sys: &mut S,
        t0: f64,
        y0: SVector<f64, N>,
        options: StepperOptions<N>,
    ) -> Result<Self, OdeError> {
        options.validate()?;
        if !t0.is_finite() {
            return Err(OdeError::InvalidOption {
                name: "t0",
                value: t0,
                range: "finite",
            });
        }
        if !all_finite(y0.as_slice()) {
            return Err(OdeError::NonFinite { t: t0 });
        }
        let m = sys.event_count();
        let h_next = match &options.control {
            StepControl::Fixed => f64::INFINITY,
            StepControl::Adaptive(a) => a.h_init,
        };
        let mut s = Self {
            t: t0,
            t_prev: t0,
            y: y0,
            f: SVector::zeros(),
            y_prev: y0,
            f_prev: SVector::zeros(),
            q: SVector::zeros(),
            f_valid: false,
            end: End::Lost,
            saved_end: (SVector::zeros(), SVector::zeros()),
            g: vec![0.0; m],
            g_lo: vec![0.0; m],
            g_hi: vec![0.0; m],
            g_mid: vec![0.0; m],
            g_land: vec![0.0; m],
            crossed: vec![false; m],
            any_crossed: false,
            specs: vec![EventSpec::default(); m],
            plain: true,
            has_terminal: m > 0,
            has_passing: false,
            passed: Vec::with_capacity(m),
            chatter: Vec::with_capacity(options.chatter.capacity()),
            chatter_next: 0,
            h_next,
            t_stop: None,
            options,
            stats: Stats::default(),
        };
        if m > 0 {
            s.read_specs(sys);
            sys.events(t0, &y0, &mut s.g);
            s.stats.event_calls += 1;
            if !all_finite(&s.g) {
                return Err(OdeError::NonFinite { t: t0 });
            }
        }
        Ok(s)
    }

    /// Current time t \[s\].
    #[inline]
    #[must_use]
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state y.
    #[inline]
    #[must_use]
    pub fn y(&self) -> &SVector<f64, N> {
        &self.y
    }

    /// Gill's round-off register q (zero under [`GillForm::Butcher`]).
    #[inline]
    #[must_use]
    pub fn register(&self) -> &SVector<f64, N> {
        &self.q
    }

    /// Event function values at the current point.
    #[inline]
    #[must_use]
    pub fn events(&self) -> &[f64] {
        &self.g
    }

    /// The passing (non-terminal) crossings located in the last step, in time order
    /// (empty after a step without one). The step went on through them.
    #[inline]
    #[must_use]
    pub fn passed(&self) -> &[Crossing<N>] {
        &self.passed
    }

    /// The specs of the event functions, as last read from the system.
    #[inline]
    #[must_use]
    pub fn event_specs(&self) -> &[EventSpec] {
        &self.specs
    }

    /// Indices of the terminal event functions that changed side (in their direction)
    /// at the last step's landing (empty after a step that did not end on an event).
    pub fn crossed(&self) -> impl Iterator<Item = usize> + '_ {
        self.crossed
            .iter()
            .enumerate()
            .filter_map(|(i, &c)| c.then_some(i))
    }

    /// Work counters.
    #[inline]
    #[must_use]
    pub fn stats(&self) -> &Stats {
        &self.stats
    }

    /// The options the stepper was built with.
    #[inline]
    #[must_use]
    pub fn options(&self) -> &StepperOptions<N> {
        &self.options
    }

    /// The error controller's proposal for the next step h_next \[s\]
    /// (adaptive control only; +∞ before the first step when `h_init` is +∞).
    #[must_use]
    pub fn h_next(&self) -> Option<f64> {
        match self.options.control {
            StepControl::Fixed => None,
            StepControl::Adaptive(_) => Some(self.h_next),
        }
    }

    /// The derivative f(t, y) at the current point, if the stepper has it
    /// cached (it has after [`derivative_or_eval`](Self::derivative_or_eval)
    /// until the next step or refresh).
    #[inline]
    #[must_use]
    pub fn derivative(&self) -> Option<&SVector<f64, N>> {
        self.f_valid.then_some(&self.f)
    }

    /// The derivative f(t, y) at the current point, evaluated (and counted)
    /// if not cached. The next step reuses it, so asking for it (for cubic
    /// Hermite output) costs nothing extra.
    #[inline]
    pub fn derivative_or_eval<S: System<N>>(&mut self, sys: &mut S) -> &SVector<f64, N> {
        if !self.f_valid {
            self.f = sys.rhs(self.t, &self.y);
            self.stats.rhs_calls += 1;
            self.f_valid = true;
        }
        &self.f
    }

    /// The dense output of the last accepted step, t0 = its start, t1 = the current
    /// time, with the stepper's own derivatives at both ends.
    ///
    /// f1, the derivative at the step's end, is evaluated here if it is not yet (one
    /// right-hand side, counted), and the next step reuses it as its first stage: a
    /// caller that goes on pays nothing for it. At an event, ask before switching the
    /// system's discrete state: f1 must be the step's own. It stays available after a
    /// [`refresh_events`](Self::refresh_events) or [`set_state`](Self::set_state) if it
    /// was taken before; otherwise the stepper cannot know it any more.
    ///
    /// # Errors
    /// [`OdeError::NoDenseOutput`] before the first step, after
    /// [`set_state`](Self::set_state), or after a refresh that came before f1 was
    /// taken.
    #[inline]
    pub fn dense_output<S: System<N>>(&mut self, sys: &mut S) -> Result<DenseStep<N>, OdeError> {
        let (y1, f1) = match self.end {
            End::Current => (self.y, *self.derivative_or_eval(sys)),
            End::Saved => self.saved_end,
            End::Lost => return Err(OdeError::NoDenseOutput { t: self.t }),
        };
        Ok(DenseStep {
            t0: self.t_prev,
            t1: self.t,
            y0: self.y_prev,
            y1,
            f0: self.f_prev,
            f1,
        })
    }

    /// The state at t \[s\] inside the last accepted step, by its dense output
    /// ([`dense_output`](Self::dense_output), [`DenseStep::interpolate`]).
    ///
    /// # Errors
    /// As [`dense_output`](Self::dense_output), and [`OdeError::OutsideStep`] for a t
    /// outside the step.
    pub fn interpolate<S: System<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
    ) -> Result<SVector<f64, N>, OdeError> {
        self.dense_output(sys)?.interpolate(t)
    }

    /// Keeps the last step's end for its dense output before the system or the state
    /// changes (then the derivative at the current point is no longer the step's).
    fn keep_end(&mut self) {
        self.end = match self.end {
            End::Current if self.f_valid => {
                self.saved_end = (self.y, self.f);
                End::Saved
            }
            End::Current => End::Lost,
            other => other,
        };
    }

    /// Re-evaluates the event functions at the current point, and drops the
    /// cached derivative. Call it after changing the system's discrete state
    /// (a regime switch at an event) or anything else the system depends on.
    ///
    /// If the system's event count changed, nothing is evaluated and the next
    /// [`step`](Self::step) returns [`OdeError::EventCountChanged`].
    pub fn refresh_events<S: System<N>>(&mut self, sys: &mut S) {
        self.keep_end();
        self.f_valid = false;
        if sys.event_count() == self.g.len() && !self.g.is_empty() {
            self.read_specs(sys);
            sys.events(self.t, &self.y, &mut self.g);
            self.stats.event_calls += 1;
        }
    }

    /// Reads the event specs from the system (the count is checked by the caller).
    fn read_specs<S: System<N>>(&mut self, sys: &S) {
        for (j, spec) in self.specs.iter_mut().enumerate() {
            *spec = sys.event_spec(j);
        }
        let default = EventSpec::default();
        self.plain = self.specs.iter().all(|s| *s == default);
        self.has_terminal = self.specs.iter().any(|s| s.terminal);
        self.has_passing = self.specs.iter().any(|s| !s.terminal);
    }

    /// Replaces the state at the current time by `y` (a jump: an impact's restitution,
    /// a reset), re-evaluates the event functions there, drops the cached derivative
    /// and clears Gill's register (its carry belongs to the old state). The last
    /// step's dense output stays as it was if its end derivative was taken before
    /// (see [`dense_output`](Self::dense_output)).
    ///
    /// # Errors
    /// [`OdeError::NonFinite`] for a non-finite `y` or event value (the stepper then
    /// keeps the old state).
    pub fn set_state<S: System<N>>(
        &mut self,
        sys: &mut S,
        y: SVector<f64, N>,
    ) -> Result<(), OdeError> {
        if !all_finite(y.as_slice()) {
            return Err(OdeError::NonFinite { t: self.t });
        }
        self.keep_end();
        let old = self.y;
        self.y = y;
        self.q = SVector::zeros();
        self.f_valid = false;
        if !self.g.is_empty() && sys.event_count() == self.g.len() {
            self.read_specs(sys);
            sys.events(self.t, &y, &mut self.g);
            self.stats.event_calls += 1;
            if !all_finite(&self.g) {
                self.y = old;
                sys.events(self.t, &old, &mut self.g);
                self.stats.event_calls += 1;
                return Err(OdeError::NonFinite { t: self.t });
            }
        }
        Ok(())
    }

    /// Sets a stop time t_stop \[s\]: the step that would pass it is shortened to end on
    /// it exactly, bit for bit (no round-off drift of t), and returns
    /// [`StepOutcome::StopReached`]; the stop time is then cleared. A step that would
    /// end within 100 ε (|t| + h) short of it goes to it instead, so that no sliver of a
    /// step is left (it lengthens that step by a relative 1e-13 at most).
    ///
    /// It composes with events: an event inside the shortened step is landed on as
    /// usual ([`StepOutcome::Event`]) and the stop time stays set; an event whose
    /// landing is the stop time itself returns [`StepOutcome::Event`] at t = t_stop,
    /// and the next [`step`](Self::step) returns [`StepOutcome::StopReached`] at once,
    /// without work.
    ///
    /// # Errors
    /// [`OdeError::InvalidOption`] (`t_stop`) for a stop time that is not finite or not
    /// later than the current time.
    pub fn set_stop_time(&mut self, t_stop: f64) -> Result<(), OdeError> {
        if !(t_stop.is_finite() && t_stop > self.t) {
            return Err(OdeError::InvalidOption {
                name: "t_stop",
                value: t_stop,
                range: "finite and later than the stepper's time",
            });
        }
        self.t_stop = Some(t_stop);
        Ok(())
    }

    /// The stop time t_stop \[s\], if one is set.
    #[inline]
    #[must_use]
    pub fn stop_time(&self) -> Option<f64> {
        self.t_stop
    }

    /// Clears the stop time.
    pub fn clear_stop_time(&mut self) {
        self.t_stop = None;
    }

    /// Takes one step.
    ///
    /// Fixed control tries exactly `h` (or the step to the stop time, if shorter).
    /// Adaptive control takes `h` as an upper bound (the caller uses it to land on
    /// breakpoints), uses the controller's proposal when that is smaller, and retries
    /// rejected tries. Either way, if a terminal event function changes side (in its
    /// direction) over the accepted trial step, the step is refined onto the earliest
    /// crossing and the stepper stops just past it (bracket width ≤ event_time_tol·h,
    /// the crossed function already on its new side), returning
    /// [`StepOutcome::Event`]. Passing functions that change side before the step's
    /// end (or its landing) are located the same way and reported in
    /// [`passed`](Self::passed); a step that ends on the stop time returns
    /// [`StepOutcome::StopReached`].
    ///
    /// # Errors
    /// [`OdeError::InvalidStep`] for a non-finite or non-positive `h`;
    /// [`OdeError::NonFinite`] when the state, derivative or an event value
    /// is not finite (fixed control; adaptive control first retries smaller);
    /// [`OdeError::StepTooSmall`] when the step is lost in the round-off of
    /// t or the controller goes below `h_min`; [`OdeError::Chattering`] when
    /// the event is one too many for the guard (the stepper then stands on
    /// that event); [`OdeError::EventCountChanged`]. On any other error the
    /// stepper has not moved.
    pub fn step<S: System<N>>(&mut self, sys: &mut S, h: f64) -> Result<StepOutcome, OdeError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(OdeError::InvalidStep { h });
        }
        let (h, stop) = match self.t_stop {
            None => (h, None),
            Some(ts) => {
                if self.t >= ts {
                    // An event landed on the stop time: nothing is left to integrate.
                    self.t_stop = None;
                    return Ok(StepOutcome::StopReached { t: self.t });
                }
                let left = ts - self.t;
                if h >= left - 100.0 * f64::EPSILON * (self.t.abs() + h) {
                    (left, Some(ts))
                } else {
                    (h, None)
                }
            }
        };
        let m = sys.event_count();
        if m == 0 && self.g.is_empty() && matches!(self.options.control, StepControl::Fixed) {
            return self.fixed_step_without_events(sys, h, stop);
        }
        if m != self.g.len() {
            return Err(OdeError::EventCountChanged {
                expected: self.g.len(),
                found: m,
            });
        }
        if !all_finite(&self.g) {
            return Err(OdeError::NonFinite { t: self.t });
        }
        self.derivative_or_eval(sys);
        if !all_finite(self.f.as_slice()) {
            return Err(OdeError::NonFinite { t: self.t });
        }
        let start = Start {
            t: self.t,
            y: self.y,
            q: self.q,
            f: self.f,
        };
        let form = self.options.form;
        let (tau, y1, q1, prop) = match self.options.control {
            StepControl::Fixed => {
                if start.t + h <= start.t {
                    return Err(OdeError::StepTooSmall { t: start.t, h });
                }
                let (y1, q1) = single(sys, form, &start, h, &mut self.stats);
                if !all_finite(y1.as_slice()) {
                    return Err(OdeError::NonFinite { t: start.t });
                }
                (h, y1, q1, Propagation::Single)
            }
            StepControl::Adaptive(a) => {
                let (tau, y1, q1) = self.adaptive_trial(sys, &a, &start, h)?;
                (tau, y1, q1, Propagation::Doubled)
            }
        };
        // The step ends on the stop time if it was shortened to it and taken in full.
        #[allow(
            clippy::float_cmp,
            reason = "the controller's τ is h itself or shorter"
        )]
        let full = tau == h;
        let end = Ends {
            tau,
            t1: match stop {
                Some(ts) if full => ts,
                _ => start.t + tau,
            },
            stop: stop.is_some() && full,
        };
        if m == 0 {
            self.commit(end.t1, y1, q1);
            return Ok(self.advanced(end.stop));
        }
        self.find_event(sys, &start, prop, end, y1, q1)
    }

    /// The outcome of a step taken in full: to the stop time, or not.
    #[inline]
    fn advanced(&mut self, stop: bool) -> StepOutcome {
        if stop {
            self.t_stop = None;
            StepOutcome::StopReached { t: self.t }
        } else {
            StepOutcome::Advanced { t: self.t }
        }
    }

    /// The hot path of a fixed step with no event functions: no copies of
    /// the start point, no event bookkeeping. The derivative at the start is not
    /// checked apart: a non-finite f makes y1 non-finite (h is finite and > 0),
    /// which is checked.
    #[inline]
    fn fixed_step_without_events<S: System<N>>(
        &mut self,
        sys: &mut S,
        h: f64,
        stop: Option<f64>,
    ) -> Result<StepOutcome, OdeError> {
        let t1 = self.t + h;
        if t1 <= self.t {
            return Err(OdeError::StepTooSmall { t: self.t, h });
        }
        let t1 = stop.unwrap_or(t1);
        self.derivative_or_eval(sys);
        self.stats.rhs_calls += 3;
        let (y0, f0) = (&self.y, &self.f);
        let (y1, q1) = match self.options.form {
            GillForm::Butcher => (gill_step_with_derivative(sys, self.t, y0, f0, h), self.q),
            GillForm::Register => {
                let (mut y, mut q) = (*y0, self.q);
                gill_step_register_with_derivative(sys, self.t, &mut y, &mut q, f0, h);
                (y, q)
            }
        };
        if !all_finite(y1.as_slice()) {
            return Err(OdeError::NonFinite { t: self.t });
        }
        self.commit(t1, y1, q1);
        Ok(self.advanced(stop.is_some()))
    }

    /// Checks the trial step for crossings (with the optional scan), locates the
    /// earliest terminal one and every passing one before it, and commits. Inlined
    /// into `step`, its one caller: a call here costs some 45 instructions a step
    /// (callgrind).
    #[inline(always)]
    fn find_event<S: System<N>>(
        &mut self,
        sys: &mut S,
        start: &Start<N>,
        prop: Propagation,
        end: Ends,
        y1: SVector<f64, N>,
        q1: SVector<f64, N>,
    ) -> Result<StepOutcome, OdeError> {
        let tau = end.tau;
        self.passed.clear();
        self.eval_events(sys, start.t, end.t1, &y1, Buf::Hi)?;
        let (mut lo, mut hi, mut y_hi, mut q_hi) = (0.0, tau, y1, q1);
        let m_scan = self.options.scan_substeps;
        let scanning = m_scan > 1 && self.has_terminal;
        if scanning {
            self.g_lo.copy_from_slice(&self.g);
            for k in 1..m_scan {
                let tk = tau * (k as f64) / (m_scan as f64);
                let (yk, qk) = propagate(sys, self.options.form, prop, start, tk, &mut self.stats);
                self.stats.scan_steps += 1;
                if !all_finite(yk.as_slice()) {
                    return Err(OdeError::NonFinite { t: start.t });
                }
                self.eval_events(sys, start.t, start.t + tk, &yk, Buf::Mid)?;
                if self.any_fires(Watch::Terminal, &self.g, &self.g_mid) {
                    std::mem::swap(&mut self.g_hi, &mut self.g_mid);
                    (hi, y_hi, q_hi) = (tk, yk, qk);
                    break;
                }
                std::mem::swap(&mut self.g_lo, &mut self.g_mid);
                lo = tk;
            }
        }
        let terminal = self.any_fires(Watch::Terminal, &self.g, &self.g_hi);
        let passing = self.has_passing && self.any_passing(&self.g, &self.g_hi);
        if !terminal && !passing {
            std::mem::swap(&mut self.g, &mut self.g_hi);
            self.clear_crossed();
            self.commit(end.t1, y1, q1);
            return Ok(self.advanced(end.stop));
        }
        let tol = self.options.event_time_tol * tau;
        let mut index = 0;
        if terminal {
            if !scanning {
                self.g_lo.copy_from_slice(&self.g);
            }
            (hi, y_hi, q_hi) =
                self.locate(sys, start, prop, Watch::Terminal, tol, lo, hi, y_hi, q_hi)?;
            // The event: which terminal functions crossed, and the earliest of them.
            let mut s_min = f64::INFINITY;
            self.any_crossed = true;
            for j in 0..self.g.len() {
                let c = self.fires(Watch::Terminal, j, self.g[j], self.g_hi[j]);
                self.crossed[j] = c;
                if c {
                    let s = secant_fraction(self.g_lo[j], self.g_hi[j]);
                    if s < s_min {
                        s_min = s;
                        index = j;
                    }
                }
            }
        } else {
            // No terminal crossing: the step goes to its end (the scan, which looks for
            // terminal crossings only, found none either, so `g_hi` holds the end's).
            (hi, y_hi, q_hi) = (tau, y1, q1);
            self.clear_crossed();
        }
        // A landing at the step's end is the end's time (the stop time, if it is one).
        #[allow(
            clippy::float_cmp,
            reason = "the bracket's hi is τ itself until it moves"
        )]
        let at_end = hi == tau;
        let t_land = if at_end { end.t1 } else { start.t + hi };
        if self.has_passing {
            self.locate_passing(sys, start, prop, tol, (hi, t_land), y_hi, q_hi)?;
        }
        std::mem::swap(&mut self.g, &mut self.g_hi);
        self.commit(t_land, y_hi, q_hi);
        if !terminal {
            return Ok(self.advanced(end.stop));
        }
        self.stats.events += 1;
        self.guard_chatter(index, tau)?;
        Ok(StepOutcome::Event { index, t: self.t })
    }

    /// Locates every passing crossing between the step's start and its landing at
    /// `hi` (time `t_land`, state `y_land`), each in its own bracket from the start;
    /// leaves the event values at the landing in `g_hi`.
    #[allow(clippy::too_many_arguments)]
    fn locate_passing<S: System<N>>(
        &mut self,
        sys: &mut S,
        start: &Start<N>,
        prop: Propagation,
        tol: f64,
        (hi, t_land): (f64, f64),
        y_land: SVector<f64, N>,
        q_land: SVector<f64, N>,
    ) -> Result<(), OdeError> {
        self.g_land.copy_from_slice(&self.g_hi);
        for j in 0..self.g.len() {
            let spec = self.specs[j];
            if spec.terminal || !spec.direction.fires(self.g[j], self.g_land[j]) {
                continue;
            }
            self.g_lo.copy_from_slice(&self.g);
            self.g_hi.copy_from_slice(&self.g_land);
            let (tj, yj, _) = self.locate(
                sys,
                start,
                prop,
                Watch::One(j),
                tol,
                0.0,
                hi,
                y_land,
                q_land,
            )?;
            #[allow(clippy::float_cmp, reason = "hi is the landing itself until it moves")]
            let t = if tj == hi { t_land } else { start.t + tj };
            self.passed.push(Crossing { index: j, t, y: yj });
            self.stats.passed += 1;
        }
        self.passed.sort_by(|a, b| a.t.total_cmp(&b.t));
        self.g_hi.copy_from_slice(&self.g_land);
        Ok(())
    }

    /// Clears the terminal crossings of the last step, if there were any (a `memset`
    /// call a step otherwise).
    #[inline(always)]
    fn clear_crossed(&mut self) {
        if self.any_crossed {
            self.crossed.fill(false);
            self.any_crossed = false;
        }
    }

    /// Whether function `j` going from `a` to `b` is a crossing that `w` watches.
    #[inline(always)]
    fn fires(&self, w: Watch, j: usize, a: f64, b: f64) -> bool {
        if self.plain && matches!(w, Watch::Terminal) {
            return side(a) != side(b);
        }
        let spec = self.specs[j];
        let watched = match w {
            Watch::Terminal => spec.terminal,
            Watch::One(k) => j == k,
        };
        watched && spec.direction.fires(a, b)
    }

    /// Whether any function that `w` watches crosses from `a` to `b` (inlined: in the
    /// plain case it is the side test of every step's end).
    #[inline(always)]
    fn any_fires(&self, w: Watch, a: &[f64], b: &[f64]) -> bool {
        if self.plain && matches!(w, Watch::Terminal) {
            return any_crossed(a, b);
        }
        (0..a.len()).any(|j| self.fires(w, j, a[j], b[j]))
    }

    /// Whether any passing function crosses from `a` to `b`.
    fn any_passing(&self, a: &[f64], b: &[f64]) -> bool {
        self.specs
            .iter()
            .zip(a.iter().zip(b))
            .any(|(spec, (&x, &y))| !spec.terminal && spec.direction.fires(x, y))
    }

    /// Shrinks the bracket \[lo, hi\] (no crossing that `watch` watches at lo, one at
    /// hi) to width ≤ tol; returns hi and the state there. Event values at the ends
    /// stay in `g_lo`, `g_hi`.
    #[allow(clippy::too_many_arguments)]
    fn locate<S: System<N>>(
        &mut self,
        sys: &mut S,
        start: &Start<N>,
        prop: Propagation,
        watch: Watch,
        tol: f64,
        mut lo: f64,
        mut hi: f64,
        mut y_hi: SVector<f64, N>,
        mut q_hi: SVector<f64, N>,
    ) -> Result<(f64, SVector<f64, N>, SVector<f64, N>), OdeError> {
        // Illinois weights of the end values, and which end moved last
        // (+1 hi, −1 lo); `poor` counts steps that did not halve the bracket.
        let (mut w_lo, mut w_hi) = (1.0, 1.0);
        let mut last_move = 0i8;
        let mut poor = 0u32;
        // Bisection from a bracket of width h needs ⌈log₂(1/tol)⌉ ≤ 53 halvings
        // at any tol ≥ ε; the cap only guards against a broken invariant.
        let mut left = 200u32;
        while hi - lo > tol && left > 0 {
            left -= 1;
            let width = hi - lo;
            let mid = match self.options.locator {
                Locator::Bisection => lo + 0.5 * width,
                Locator::Illinois if poor >= 2 => {
                    poor = 0;
                    lo + 0.5 * width
                }
                Locator::Illinois => {
                    let mut s_min: f64 = 1.0;
                    for j in 0..self.g.len() {
                        if self.fires(watch, j, self.g[j], self.g_hi[j]) {
                            s_min = s_min
                                .min(secant_fraction(w_lo * self.g_lo[j], w_hi * self.g_hi[j]));
                        }
                    }
                    let mid = lo + width * s_min;
                    // Keep tol/2 inside the bracket, so that a secant that
                    // converges from one side closes it from the other.
                    let half = 0.5 * tol;
                    if mid.is_finite() {
                        mid.clamp(lo + half, hi - half)
                    } else {
                        lo + 0.5 * width
                    }
                }
            };
            let (ym, qm) = propagate(sys, self.options.form, prop, start, mid, &mut self.stats);
            self.stats.refinements += 1;
            if !all_finite(ym.as_slice()) {
                return Err(OdeError::NonFinite { t: start.t });
            }
            self.eval_events(sys, start.t, start.t + mid, &ym, Buf::Mid)?;
            if self.any_fires(watch, &self.g, &self.g_mid) {
                hi = mid;
                std::mem::swap(&mut self.g_hi, &mut self.g_mid);
                (y_hi, q_hi) = (ym, qm);
                if last_move == 1 {
                    w_lo *= 0.5;
                }
                w_hi = 1.0;
                last_move = 1;
            } else {
                lo = mid;
                std::mem::swap(&mut self.g_lo, &mut self.g_mid);
                if last_move == -1 {
                    w_hi *= 0.5;
                }
                w_lo = 1.0;
                last_move = -1;
            }
            if hi - lo > 0.5 * width {
                poor += 1;
            } else {
                poor = 0;
            }
        }
        Ok((hi, y_hi, q_hi))
    }

    /// Error-controlled trial: returns the accepted step and the two-half-step state.
    fn adaptive_trial<S: System<N>>(
        &mut self,
        sys: &mut S,
        a: &AdaptiveOptions<N>,
        start: &Start<N>,
        h_max: f64,
    ) -> Result<(f64, SVector<f64, N>, SVector<f64, N>), OdeError> {
        let form = self.options.form;
        let mut limited = h_max < self.h_next;
        let mut tau = h_max.min(self.h_next);
        let mut rejected = false;
        // Local error of a 4th-order step is O(h⁵): the controller's exponent is 1/5.
        const EXPONENT: f64 = -0.2;
        loop {
            if start.t + tau <= start.t {
                return Err(OdeError::StepTooSmall { t: start.t, h: tau });
            }
            let (y_one, _) = single(sys, form, start, tau, &mut self.stats);
            let (y_two, q_two) = doubled(sys, form, start, tau, &mut self.stats);
            let err = error_norm(a, &start.y, &y_one, &y_two);
            if err <= 1.0 && all_finite(y_two.as_slice()) {
                let mut factor = if err == 0.0 {
                    a.max_factor
                } else {
                    (a.safety * err.powf(EXPONENT)).clamp(a.min_factor, a.max_factor)
                };
                if rejected {
                    // No growth right after a rejection (Hairer, Nørsett & Wanner, I, §II.4).
                    factor = factor.min(1.0);
                }
                let next = tau * factor;
                // A step the caller shortened says little about the step the
                // solution allows: keep the larger proposal when it was easy.
                self.h_next = if limited && factor >= 1.0 {
                    next.max(self.h_next)
                } else {
                    next
                };
                return Ok((tau, y_two, q_two));
            }
            self.stats.rejected += 1;
            rejected = true;
            limited = false;
            let factor = if err.is_finite() {
                (a.safety * err.powf(EXPONENT)).clamp(a.min_factor, 1.0)
            } else {
                a.min_factor
            };
            tau *= factor;
            if tau < a.h_min {
                return Err(OdeError::StepTooSmall { t: start.t, h: tau });
            }
        }
    }

    #[inline(always)]
    fn eval_events<S: System<N>>(
        &mut self,
        sys: &mut S,
        t_start: f64,
        t: f64,
        y: &SVector<f64, N>,
        buf: Buf,
    ) -> Result<(), OdeError> {
        let g = match buf {
            Buf::Hi => &mut self.g_hi,
            Buf::Mid => &mut self.g_mid,
        };
        sys.events(t, y, g);
        self.stats.event_calls += 1;
        if all_finite(g) {
            Ok(())
        } else {
            Err(OdeError::NonFinite { t: t_start })
        }
    }

    /// Accepts the step to (t, y): the start becomes the dense output's t0 end (f at
    /// the start is the step's first stage, always evaluated).
    #[inline]
    fn commit(&mut self, t: f64, y: SVector<f64, N>, q: SVector<f64, N>) {
        self.y_prev = self.y;
        self.f_prev = self.f;
        self.y = y;
        self.t_prev = self.t;
        self.t = t;
        self.q = q;
        self.f_valid = false;
        self.end = End::Current;
        self.stats.steps += 1;
    }

    /// Counts a terminal event at the current time against the guard; `tau` is the
    /// trial step that landed it \[s\].
    fn guard_chatter(&mut self, index: usize, tau: f64) -> Result<(), OdeError> {
        let (cap, window) = match self.options.chatter {
            ChatterGuard::Off => return Ok(()),
            ChatterGuard::Window { max_events, window } => (max_events, window),
            ChatterGuard::Relative { max_events, steps } => (max_events, steps * tau),
        };
        let t = self.t;
        if self.chatter.len() < cap {
            self.chatter.push(t);
            return Ok(());
        }
        // Full ring: chatter_next is the oldest of the last `cap` events.
        let oldest = self.chatter[self.chatter_next];
        self.chatter[self.chatter_next] = t;
        self.chatter_next = (self.chatter_next + 1) % cap;
        if t - oldest <= window {
            return Err(OdeError::Chattering {
                t,
                index,
                count: cap + 1,
                window,
            });
        }
        Ok(())
    }
}

/// Which functions a bracket search looks at: the terminal ones (the step lands on
/// the earliest), or one passing function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Watch {
    Terminal,
    One(usize),
}

#[derive(Clone, Copy)]
enum Buf {
    Hi,
    Mid,
}

/// Where the secant through (0, a) and (1, b) meets zero, for a, b on
/// different sides; in \[0, 1\].
#[inline]
fn secant_fraction(a: f64, b: f64) -> f64 {
    let s = a / (a - b);
    if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.5
    }
}

/// One Gill step from `start` over h (three rhs calls: f at the start is known).
#[inline]
fn single<S: System<N>, const N: usize>(
    sys: &mut S,
    form: GillForm,
    start: &Start<N>,
    h: f64,
    stats: &mut Stats,
) -> (SVector<f64, N>, SVector<f64, N>) {
    stats.rhs_calls += 3;
    match form {
        GillForm::Butcher => (
            gill_step_with_derivative(sys, start.t, &start.y, &start.f, h),
            start.q,
        ),
        GillForm::Register => {
            let (mut y, mut q) = (start.y, start.q);
            gill_step_register_with_derivative(sys, start.t, &mut y, &mut q, &start.f, h);
            (y, q)
        }
    }
}

/// Two Gill steps of h/2 from `start` (seven rhs calls).
#[inline]
fn doubled<S: System<N>, const N: usize>(
    sys: &mut S,
    form: GillForm,
    start: &Start<N>,
    h: f64,
    stats: &mut Stats,
) -> (SVector<f64, N>, SVector<f64, N>) {
    let half = 0.5 * h;
    let (y, q) = single(sys, form, start, half, stats);
    let t = start.t + half;
    let f = sys.rhs(t, &y);
    stats.rhs_calls += 1;
    single(sys, form, &Start { t, y, q, f }, half, stats)
}

#[inline]
fn propagate<S: System<N>, const N: usize>(
    sys: &mut S,
    form: GillForm,
    prop: Propagation,
    start: &Start<N>,
    h: f64,
    stats: &mut Stats,
) -> (SVector<f64, N>, SVector<f64, N>) {
    match prop {
        Propagation::Single => single(sys, form, start, h, stats),
        Propagation::Doubled => doubled(sys, form, start, h, stats),
    }
}

/// Weighted norm of the step-doubling estimate e = (y_two − y_one)/15.
fn error_norm<const N: usize>(
    a: &AdaptiveOptions<N>,
    y0: &SVector<f64, N>,
    y_one: &SVector<f64, N>,
    y_two: &SVector<f64, N>,
) -> f64 {
    // Richardson: y_two − y_one = (2⁴ − 1)·(error of y_two) + O(h⁶) for order 4.
    const RICHARDSON: f64 = 1.0 / 15.0;
    let mut acc: f64 = 0.0;
    for i in 0..N {
        let e = (y_two[i] - y_one[i]) * RICHARDSON;
        let sc = a.atol[i] + a.rtol * y0[i].abs().max(y_two[i].abs());
        let r = e / sc;
        match a.norm {
            ErrorNorm::Rms => acc += r * r,
            ErrorNorm::Max => {
                acc = if r.abs() > acc || r.is_nan() {
                    r.abs()
                } else {
                    acc
                }
            }
        }
    }
    match a.norm {
        ErrorNorm::Rms => (acc / N as f64).sqrt(),
        ErrorNorm::Max => acc,
    }
}
