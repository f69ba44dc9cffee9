//! Runge–Kutta–Gill integration of fixed-size ODE systems with switching
//! functions, and exact location of their sign changes (paper §V, model.md §8).
//!
//! This crate knows nothing of sliders: any system `y' = f(t, y)` with a state
//! of fixed size N (an `nalgebra::SVector<f64, N>`) and optional switching
//! functions can use it. It holds
//!
//! - the Gill step, Butcher form ([`gill_step`]) and Gill's round-off register
//!   form ([`gill_step_register`]), pure and allocation-free, with the tableau
//!   as named constants ([`GILL_A`], [`GILL_B`], [`GILL_C`]);
//! - a [`Stepper`] that owns time, state and event values and takes one step at
//!   a time, returning [`StepOutcome::Advanced`] or [`StepOutcome::Event`], so
//!   the caller can switch its regime and go on;
//! - event location by [`Locator::Bisection`] or [`Locator::Illinois`], both
//!   re-integrating from the step's start (no interpolation error enters),
//!   an optional sub-sampled sign scan, and a chatter guard;
//! - fixed steps chosen by the caller, or step-doubling error control
//!   ([`StepControl::Adaptive`]);
//! - dense output of the last accepted step ([`Stepper::dense_output`],
//!   [`Stepper::interpolate`]): the cubic Hermite on the stepper's own derivatives,
//!   and the scalar [`CubicHermite`] with its stationary points and the bounds of its
//!   basis, for the extrema of a quantity between steps.
//!
//! It is not a general ODE suite: no stiff methods, no recording (the caller's loop
//! records).
//!
//! # Quick start
//!
//! A ball dropped from 1 m onto a floor (g = x, the height): the stepper stops
//! just past the contact time √(2/9.81) s.
//!
//! ```
//! use hdi_ode::{Stepper, StepperOptions, StepOutcome, System};
//! use nalgebra::SVector;
//!
//! struct Fall;
//! impl System<2> for Fall {
//!     fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
//!         SVector::<f64, 2>::new(y[1], -9.81)
//!     }
//!     fn event_count(&self) -> usize { 1 }
//!     fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) { g[0] = y[0]; }
//! }
//!
//! let h = 1e-2;
//! let mut s = Stepper::new(&mut Fall, 0.0, SVector::<f64, 2>::new(1.0, 0.0), StepperOptions::default())?;
//! let t_event = loop {
//!     if let StepOutcome::Event { index: 0, t } = s.step(&mut Fall, h)? { break t; }
//! };
//! let exact = (2.0 / 9.81f64).sqrt();
//! // lands past the crossing by at most event_time_tol·h = 1e-8 s (the fall
//! // is a quadratic, which Gill's method integrates exactly)
//! assert!(t_event >= exact - 1e-15 && t_event - exact <= 1e-8);
//! assert!(s.events()[0] <= 0.0);
//! # Ok::<(), hdi_ode::OdeError>(())
//! ```
//!
//! # Conventions
//!
//! - Time t and steps h in seconds; the state in whatever units the system
//!   uses (per-component absolute tolerances say them).
//! - A switching function's sides are `g > 0` and `g ≤ 0` (model.md §9); a
//!   crossing is a change of side, and the stepper lands on the `≤ 0`-or-`> 0`
//!   side the function moved to, at most `event_time_tol · h` past the
//!   crossing of the numerical solution.
//! - Counting: one step from a point whose derivative is cached costs 3
//!   right-hand-side calls (4 without); a fixed-step run of n steps without
//!   events costs exactly 4n. A step-doubling trial costs 10 more.
//!
//! # What the event location can miss
//!
//! A function is only looked at at the ends of each trial step (and at the
//! scan samples, when `scan_substeps > 1`). An even number of crossings of one
//! function between two looked-at points (an excursion to the other side and
//! back inside a step, or a grazing touch of `g = 0`) leaves no trace and is
//! missed. Inside the final bracket, several crossings of different
//! functions are reported together ([`Stepper::crossed`]).
//!
//! # References
//!
//! - Matsuoka, Fukui & Kato, IEEE Trans. Magn., §V (Runge–Kutta–Gill, step
//!   refinement at regime changes); model.md §8–§9 of this project.
//! - S. Gill (1951), "A process for the step-by-step integration of
//!   differential equations in an automatic digital computing machine",
//!   Proc. Camb. Phil. Soc. 47, 96–108.
//! - Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4 (step-size control).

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
