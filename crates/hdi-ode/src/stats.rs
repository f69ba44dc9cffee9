//! Work counters of a stepper.

/// Work done by a [`Stepper`](crate::Stepper) since it was built.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps, event landings included.
    pub steps: u64,
    /// Trial steps rejected by the error controller (adaptive control only).
    pub rejected: u64,
    /// Right-hand-side evaluations f(t, y).
    pub rhs_calls: u64,
    /// Evaluations of the event functions (one call fills all of them).
    pub event_calls: u64,
    /// Terminal events located (steps that ended on a crossing).
    pub events: u64,
    /// Passing (non-terminal) crossings located inside steps that went on.
    pub passed: u64,
    /// Re-integrated trial steps spent locating events (root finder or bisection).
    pub refinements: u64,
    /// Re-integrated sub-steps spent by the sub-sampled sign scan.
    pub scan_steps: u64,
}
