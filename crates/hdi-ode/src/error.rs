//! The crate's one error type.

use thiserror::Error;

/// What can go wrong when building a [`Stepper`](crate::Stepper) or taking a step.
///
/// Every variant names the offending quantity, its value and, for bad input,
/// the valid range.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum OdeError {
    /// The step `h` given to [`Stepper::step`](crate::Stepper::step) is not finite and positive.
    #[error("step h = {h} s is out of range: it must be finite and > 0")]
    InvalidStep {
        /// The rejected step h \[s\].
        h: f64,
    },
    /// A tolerance (event time tolerance, `rtol`, an `atol` component) is out of range.
    #[error("tolerance {name} = {value} is out of range: {range}")]
    InvalidTolerance {
        /// Name of the option field, e.g. `"event_time_tol"`.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The valid range, in words.
        range: &'static str,
    },
    /// Another option (controller factor, minimum step, chatter window, start time) is out of range.
    #[error("option {name} = {value} is out of range: {range}")]
    InvalidOption {
        /// Name of the option field, e.g. `"safety"`.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The valid range, in words.
        range: &'static str,
    },
    /// More terminal events than the chatter guard allows fell inside its window
    /// ([`ChatterGuard`](crate::ChatterGuard)).
    #[error(
        "chattering: {count} events within {window} s, the last one of event function {index} at t = {t} s"
    )]
    Chattering {
        /// Time of the event that tripped the guard, t \[s\].
        t: f64,
        /// Index of the event function that crossed last.
        index: usize,
        /// Number of events inside the window (the guard's `max_events + 1`).
        count: usize,
        /// The guard's time window \[s\]: its `window`, or `steps · τ` for the
        /// relative guard.
        window: f64,
    },
    /// The state, its derivative or an event value became NaN or infinite.
    #[error("non-finite state, derivative or event value in the step from t = {t} s")]
    NonFinite {
        /// Start time of the step (or the initial time) where it happened, t \[s\].
        t: f64,
    },
    /// The step would not advance time, or the error controller wants a step below `h_min`.
    #[error("step h = {h} s at t = {t} s is too small: below h_min or lost in the round-off of t")]
    StepTooSmall {
        /// Time where the step was tried, t \[s\].
        t: f64,
        /// The step that was too small, h \[s\].
        h: f64,
    },
    /// A dense-output time outside the step it interpolates.
    #[error("t = {t} s is outside the step [{t0}, {t1}] s that the dense output interpolates")]
    OutsideStep {
        /// The time asked for, t \[s\].
        t: f64,
        /// Start of the step t0 \[s\].
        t0: f64,
        /// End of the step t1 \[s\].
        t1: f64,
    },
    /// No dense output: no step since the stepper was built or its state was set, or
    /// the system's discrete state was refreshed before the step's end derivative was
    /// taken (it would be the new state's, not the step's).
    #[error(
        "no dense output at t = {t} s: no step taken, or the system changed before it was asked for"
    )]
    NoDenseOutput {
        /// Current time of the stepper, t \[s\].
        t: f64,
    },
    /// The system reports a different number of event functions than at construction.
    #[error("the system has {found} event functions, the stepper was built for {expected}")]
    EventCountChanged {
        /// Event count when the stepper was built.
        expected: usize,
        /// Event count now.
        found: usize,
    },
}
