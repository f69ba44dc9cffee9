//! The system trait: a right-hand side and optional switching functions.

use nalgebra::SVector;

use crate::EventSpec;

/// A fixed-size ODE system `y' = f(t, y)` with optional switching (event) functions.
///
/// [`rhs`](System::rhs) and [`events`](System::events) take `&mut self`, so a system
/// may keep what it likes between calls without interior mutability: a cache of the
/// last point it evaluated (the slider keeps its pads' kinematics), counters, a
/// discrete state (a regime) that the caller switches at events. A system held this
/// way needs no `Cell`, so it stays `Sync` when its fields are. The stepper borrows
/// the system only for the length of a call, so the caller is free to change it
/// between steps.
///
/// Within one step the stepper never changes the system's discrete state, so `f` is
/// smooth over the step and Gill's method keeps its order. The caller switches the
/// discrete state at an event and then calls
/// [`Stepper::refresh_events`](crate::Stepper::refresh_events).
///
/// Sign convention (model.md §9): a switching function's two sides are
/// `g > 0` and `g ≤ 0`; a crossing is a change of side.
pub trait System<const N: usize> {
    /// The derivative f(t, y) under the current discrete state.
    fn rhs(&mut self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;

    /// Number of switching functions; constant over the life of a stepper.
    fn event_count(&self) -> usize {
        0
    }

    /// Switching functions at (t, y) under the system's current discrete state;
    /// `g.len() == event_count()`.
    fn events(&mut self, _t: f64, _y: &SVector<f64, N>, _g: &mut [f64]) {}

    /// How the crossings of switching function `index` are treated: their direction,
    /// and whether they end the step ([`EventSpec`]). The default, either direction and
    /// terminal, stops the step on every change of side. The stepper reads the specs
    /// when it is built and at every [`refresh_events`](crate::Stepper::refresh_events)
    /// or [`set_state`](crate::Stepper::set_state), so they may follow the discrete
    /// state.
    fn event_spec(&self, _index: usize) -> EventSpec {
        EventSpec::default()
    }
}
