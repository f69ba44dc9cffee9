//! Runge–Kutta–Gill integration of fixed-size ODE systems with switching functions,
//! and exact location of their sign changes (paper §V, model.md §8).
//!
//! This crate knows nothing of sliders: any system `y' = f(t, y)` with a state of fixed
//! size N (an `nalgebra::SVector<f64, N>`) and optional switching functions can use it,
//! on any time scale. It holds
//!
//! - the Gill step, Butcher form ([`gill_step`]) and Gill's round-off register form
//!   ([`gill_step_register`]), pure and allocation-free, with the tableau as named
//!   constants ([`GILL_A`], [`GILL_B`], [`GILL_C`]);
//! - a [`Stepper`] that owns time, state and event values and takes one step at a
//!   time, returning [`StepOutcome::Advanced`], [`StepOutcome::Event`] or
//!   [`StepOutcome::StopReached`], so that the caller can switch its system's regime
//!   (or apply a jump with [`Stepper::set_state`]) and go on;
//! - event location by [`Locator::Bisection`] or [`Locator::Illinois`], both
//!   re-integrating from the step's start (no interpolation error enters), with a
//!   direction and a terminal flag per function ([`EventSpec`]), an optional
//!   sub-sampled sign scan, and a chatter guard ([`ChatterGuard`]);
//! - a stop time ([`Stepper::set_stop_time`]);
//! - fixed steps chosen by the caller, or step-doubling error control
//!   ([`StepControl::Adaptive`]);
//! - dense output of the last accepted step ([`Stepper::dense_output`],
//!   [`Stepper::interpolate`]), and the scalar [`CubicHermite`] with its stationary
//!   points and the bounds of its basis, for the extrema of a quantity between steps;
//! - exact work counts ([`Stats`]).
//!
//! It is not a general ODE suite: no stiff methods, no backward integration, no
//! sensitivities, no recording (the caller's loop records).
//!
//! # Quick start
//!
//! A ball dropped from 1 m onto a floor and bouncing back with restitution e = 0.9:
//! the floor g = x is an event on the way down only, and each impact reverses and
//! scales the velocity. Its impacts are at t₁ = √(2H/g) and t₂ = t₁ + 2e t₁.
//!
//! ```
//! use hdi_ode::{Direction, EventSpec, StepOutcome, Stepper, StepperOptions, System};
//! use nalgebra::SVector;
//!
//! /// y = (height x \[m\], velocity v \[m/s\]); the floor is g = x.
//! struct Ball;
//! impl System<2> for Ball {
//!     fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
//!         SVector::<f64, 2>::new(y[1], -9.81)
//!     }
//!     fn event_count(&self) -> usize { 1 }
//!     fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) { g[0] = y[0]; }
//!     // An impact is the way down; the way up from a landing is not an event.
//!     fn event_spec(&self, _index: usize) -> EventSpec { EventSpec::terminal(Direction::Falling) }
//! }
//!
//! let (mut ball, e) = (Ball, 0.9);
//! let y0 = SVector::<f64, 2>::new(1.0, 0.0);
//! let mut s = Stepper::new(&mut ball, 0.0, y0, StepperOptions::default())?;
//! s.set_stop_time(1.5)?;
//! let mut impacts = Vec::new();
//! loop {
//!     match s.step(&mut ball, 1e-2)? {
//!         StepOutcome::Event { t, .. } => {
//!             impacts.push(t);
//!             let y = *s.y();
//!             s.set_state(&mut ball, SVector::<f64, 2>::new(-e * y[0], -e * y[1]))?;
//!         }
//!         StepOutcome::StopReached { t } => break assert_eq!(t, 1.5),
//!         StepOutcome::Advanced { .. } => {}
//!     }
//! }
//! let t1 = (2.0 / 9.81f64).sqrt();
//! assert_eq!(impacts.len(), 2);
//! // The flights are parabolas, which Gill's method integrates exactly: each landing is
//! // within event_time_tol·h = 1e-8 s past its crossing, and the jump applied there
//! // moves the next impact by a few 1e-8 s more.
//! assert!((impacts[0] - t1).abs() < 1e-8);
//! assert!((impacts[1] - (t1 + 2.0 * e * t1)).abs() < 1e-7);
//! # Ok::<(), hdi_ode::OdeError>(())
//! ```
//!
//! The workspace's `examples/bouncing_ball.rs` runs the same ball for 10 s against the
//! closed form to 1e-10 s.
//!
//! # Conventions
//!
//! - Time t and steps h in seconds; the state in whatever units the system uses
//!   (per-component absolute tolerances say them).
//! - A switching function's sides are `g > 0` and `g ≤ 0` (model.md §9); a crossing is
//!   a change of side, rising from `≤ 0` to `> 0`, falling the other way. The stepper
//!   lands on the side the function moved to, at most `event_time_tol · h` past the
//!   crossing of the numerical solution.
//! - Counting: one step from a point whose derivative is cached costs 3
//!   right-hand-side calls (4 without); a fixed-step run of n steps without events
//!   costs exactly 4n. A step-doubling trial costs 10 more. Each re-integration of an
//!   event search costs 3 (7 under step doubling) and one call of the event functions.
//!
//! # Stop time
//!
//! [`Stepper::set_stop_time`] shortens the step that would pass the stop time so that
//! it ends on it, and t is then the stop time bit for bit: a caller who clips the last
//! step by hand (`h.min(t_end − t)`) lands on `t + (t_end − t)`, which can differ from
//! `t_end` in its last bit, and ten steps of 0.1 s sum to 0.9999999999999999 s. A step
//! that would end within round-off short of it goes to it instead, so that no sliver
//! step is left. An event inside the shortened step is reported first; an event landing
//! on the stop time itself is reported, and the next step returns
//! [`StepOutcome::StopReached`] without work.
//!
//! # Dense output
//!
//! The stepper keeps the last accepted step's ends, (t0, y0, f0) and (t1, y1, f1), with
//! f the stepper's own derivatives, and interpolates between them by the cubic Hermite
//! ([`DenseStep`]): third order, C¹ from step to step, and free for a caller that goes
//! on, because f1 is the next step's first stage. It covers the last step only (times
//! outside it are an error, not an extrapolation): output at fixed times is taken step
//! by step, as the slider samples its trajectory. [`CubicHermite`] is the same cubic
//! for one scalar (a gap, a force): its interior stationary points, the stationary
//! points of a linear combination α p + β p′ (a spring-damper force along a gap), and
//! bounds from the Hermite basis that say when a search cannot beat a running maximum.
//!
//! # Events: direction, terminal, passing
//!
//! Each function has an [`EventSpec`] ([`System::event_spec`]; default: either
//! direction, terminal). A crossing in an ignored direction is not located (a ball
//! leaving the floor is not an impact). A terminal crossing ends the step on it; as
//! the stepper returns to its caller after every step, "terminal" stops the step, not
//! the integration, and the caller acts (a regime switch and
//! [`Stepper::refresh_events`], a jump with [`Stepper::set_state`]) and goes on. A
//! passing crossing is located just as exactly and reported in [`Stepper::passed`]
//! (time and state), while the step goes on through it: nothing changes there, and the
//! caller is not asked to act.
//!
//! # Chatter guard
//!
//! A Zeno system (a ball bouncing with restitution) or a regime that switches back and
//! forth would land on events forever while time stands still. The guard turns that
//! into [`OdeError::Chattering`], naming the time and the function. Its default counts
//! in steps, more than 200 terminal events within one trial step, so that it means the
//! same for nanosecond bounces and for bounces over seconds; a model with a known time
//! scale sets an absolute window instead (the slider: 200 events within 1 ns,
//! model.md §8).
//!
//! # What the event location can miss
//!
//! A function is only looked at at the ends of each trial step (and, for terminal
//! functions, at the scan samples, when `scan_substeps > 1`). An even number of
//! crossings of one function between two looked-at points (an excursion to the other
//! side and back inside a step, or a grazing touch of `g = 0`) leaves no trace and is
//! missed. Inside the final bracket, several crossings of different functions are
//! reported together ([`Stepper::crossed`]).
//!
//! # Compared with SciPy's `solve_ivp` and diffsol
//!
//! SciPy's `solve_ivp` (`scipy/integrate/_ivp/ivp.py`) and diffsol's solvers
//! (`OdeSolverMethod::step`, `set_stop_time`, and its `RootFinder`) handle events as
//! follows; each point says what hdi-ode does and what the others do that it does not.
//!
//! - **Where the root is sought.** SciPy solves `event(t, sol(t)) = 0` by Brent's method
//!   on the step's dense output, to 4 ε; diffsol runs a modified secant (an Illinois
//!   variant, after SUNDIALS' CVODE, as its source says) on its interpolant, to 100 ε (|t| + |Δt|). Both find
//!   the root of the interpolant, whose error is the dense output's. hdi-ode
//!   re-integrates from the step's start for every trial point (Illinois or bisection),
//!   so the event time is the numerical solution's own, within `event_time_tol · h`,
//!   and the landing is a true integration point on the function's new side. It costs
//!   a partial step (3 right-hand sides) per trial point where the others evaluate an
//!   interpolant, and its tolerance is relative to the step, not to round-off.
//! - **Where the state is left.** At a terminal event SciPy ends the integration and
//!   returns the interpolated state at the root; diffsol's `step` returns
//!   `RootFound(t, index)` with the state still at the end of the step, and the caller
//!   asks `interpolate(t)` or moves back with `state_mut_back`. hdi-ode's state is at
//!   the landing, where the caller switches the system and calls `step` again: there is
//!   nothing to restart (SciPy) or to move back (diffsol).
//! - **Direction.** SciPy's `event.direction` (+1 rising, −1 falling, 0 either) and
//!   hdi-ode's [`Direction`] do the same; diffsol's root functions have no direction.
//! - **Terminal.** SciPy's `event.terminal` ends the call to `solve_ivp`, and an integer
//!   ends it after that many occurrences (hdi-ode has no count: the caller counts).
//!   diffsol reports every root from `step`; its `solve` stops at the first one, or,
//!   with a `reset` function, applies it and goes on. hdi-ode's terminal events end the
//!   step, and the caller's loop is the reset.
//! - **Non-terminal events.** SciPy locates them on the interpolant and records
//!   `t_events` and `y_events` without changing the steps; hdi-ode's passing events are
//!   the same, located by re-integration. diffsol has no non-terminal roots.
//! - **Several crossings in one step.** SciPy locates every active event of the step
//!   and sorts them; diffsol reports the one with the largest crossing fraction (the
//!   earliest by the secant) and restarts its search from the step's end, so the
//!   others of that step are not reported. hdi-ode lands on the earliest terminal one,
//!   reports the terminal functions that crossed inside the final bracket
//!   ([`Stepper::crossed`]), and locates every passing one before the landing.
//! - **A zero at a step's end.** SciPy counts `g = 0` on both sides (`g ≤ 0` and
//!   `g ≥ 0`), so a zero at an end can be an event of two steps; diffsol counts an exact
//!   zero at the end as a root. hdi-ode's sides are `> 0` and `≤ 0`, so a zero is on one
//!   side only and is counted once.
//! - **Stop time.** diffsol's `set_stop_time` shortens the step to end within round-off
//!   of the stop time and returns `TstopReached`, checking roots first; SciPy ends at
//!   `t_span`'s end. hdi-ode's [`Stepper::set_stop_time`] is diffsol's, with t landing
//!   on the stop time bit for bit and an event at the stop time reported before it.
//! - **Dense output.** SciPy keeps every step's interpolant when asked
//!   (`dense_output=True`, of the method's own order: quartic for RK45, degree 7 for
//!   DOP853); diffsol interpolates between the current time and its last step, the
//!   state and its derivative. hdi-ode keeps the last step only, a cubic Hermite (third
//!   order) on its own derivatives, and the scalar cubic's stationary points and bounds
//!   for maxima between steps, which neither offers.
//! - **Chatter.** Neither SciPy nor diffsol guards against chattering (SciPy's
//!   `terminal` count bounds the events of one kind, not their density). hdi-ode's
//!   [`ChatterGuard`] ends a Zeno run with a typed error.
//! - **Work counts.** hdi-ode counts steps, rejections, right-hand sides, event calls,
//!   events, passing events, refinements and scan steps exactly ([`Stats`]); SciPy
//!   reports `nfev`, `njev`, `nlu`; diffsol its solver statistics.
//!
//! # References
//!
//! - Matsuoka, Fukui & Kato, IEEE Trans. Magn., §V (Runge–Kutta–Gill, step refinement
//!   at regime changes); model.md §8–§9 of this project.
//! - S. Gill (1951), "A process for the step-by-step integration of differential
//!   equations in an automatic digital computing machine", Proc. Camb. Phil. Soc. 47,
//!   96–108.
//! - Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4 (step-size control).
//! - SciPy, `scipy.integrate.solve_ivp` (events, dense output), and diffsol
//!   (github.com/martinjrobins/diffsol: `OdeSolverStopReason`, `set_stop_time`,
//!   `RootFinder`), as read for the comparison above.

mod error;
mod event;
mod gill;
mod hermite;
mod options;
mod stats;
mod stepper;
mod system;

pub use error::OdeError;
pub use event::{Crossing, Direction, EventSpec};
pub use gill::{
    GILL_A, GILL_B, GILL_C, GILL_REG_A, GILL_REG_B, GILL_REG_C, gill_step, gill_step_register,
    gill_step_register_with_derivative, gill_step_with_derivative,
};
pub use hermite::{CubicHermite, DenseStep, hermite};
pub use options::{
    AdaptiveOptions, ChatterGuard, ErrorNorm, GillForm, Locator, StepControl, StepperOptions,
};
pub use stats::Stats;
pub use stepper::{StepOutcome, Stepper};
pub use system::System;

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

/// The fixed-size vector of states and derivatives, `nalgebra::SVector<f64, N>`,
/// re-exported so that a program needs no `nalgebra` of its own at the same version.
pub use nalgebra::SVector;
