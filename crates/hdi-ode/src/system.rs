//! The system trait: a right-hand side and optional switching functions.

use nalgebra::SVector;

/// A fixed-size ODE system `y' = f(t, y)` with optional switching (event) functions.
///
/// The system may carry a discrete state (a regime) in interior mutability
/// (`Cell`): the stepper guarantees that within one step the discrete state is
/// not changed, so `f` is smooth over the step and Gill's method keeps its
/// order. The caller switches the discrete state at an event and then calls
/// [`Stepper::refresh_events`](crate::Stepper::refresh_events).
///
/// Sign convention (model.md §9): a switching function's two sides are
/// `g > 0` and `g ≤ 0`; a crossing is a change of side.
pub trait System<const N: usize> {
    /// The derivative f(t, y) under the current discrete state.
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;

    /// Number of switching functions; constant over the life of a stepper.
    fn event_count(&self) -> usize {
        0
    }

    /// Switching functions at (t, y) under the system's current discrete state;
    /// `g.len() == event_count()`.
    fn events(&self, _t: f64, _y: &SVector<f64, N>, _g: &mut [f64]) {}
}
