//! What a switching function's crossings do: which direction counts, and whether the
//! step stops on it.

use nalgebra::SVector;

/// Which changes of side of a switching function are events (the sides are g > 0 and
/// g ≤ 0, model.md §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Direction {
    /// Either change of side (the default, and the slider's).
    #[default]
    Either,
    /// From g ≤ 0 to g > 0 only.
    Rising,
    /// From g > 0 to g ≤ 0 only.
    Falling,
}

impl Direction {
    /// Whether going from the value `from` to the value `to` is an event in this
    /// direction.
    #[inline]
    #[must_use]
    pub fn fires(self, from: f64, to: f64) -> bool {
        let (a, b) = (from > 0.0, to > 0.0);
        match self {
            Direction::Either => a != b,
            Direction::Rising => !a && b,
            Direction::Falling => a && !b,
        }
    }
}

/// How the stepper treats the crossings of one switching function
/// ([`System::event_spec`](crate::System::event_spec)).
///
/// - A crossing in an ignored direction is not located: it costs nothing, and the
///   stepper only notes the function's new side.
/// - A **terminal** crossing ends the step on it: the stepper lands just past it and
///   returns [`StepOutcome::Event`](crate::StepOutcome::Event), so that the caller can
///   act (switch a regime, apply a jump with
///   [`Stepper::set_state`](crate::Stepper::set_state), or stop). The stepper returns
///   to its caller after every step anyway, so "terminal" stops the step, not the
///   integration: the caller decides whether to go on.
/// - A **passing** (non-terminal) crossing is located just as exactly, by the same
///   re-integration from the step's start, and reported in
///   [`Stepper::passed`](crate::Stepper::passed) with its time and state, but the step
///   goes on through it: nothing in the system changes there, and the caller is not
///   asked to act (a sensor crossing, an apex, a maximum to record).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct EventSpec {
    /// Which changes of side count; default [`Direction::Either`].
    pub direction: Direction,
    /// Whether a crossing ends the step on it; default `true`.
    pub terminal: bool,
}

impl Default for EventSpec {
    /// Either direction, terminal: every change of side stops the step (the stepper's
    /// behaviour before event specs existed, and the slider's).
    fn default() -> Self {
        EventSpec {
            direction: Direction::Either,
            terminal: true,
        }
    }
}

impl EventSpec {
    /// A terminal event in the given direction.
    #[must_use]
    pub const fn terminal(direction: Direction) -> Self {
        EventSpec {
            direction,
            terminal: true,
        }
    }

    /// A passing (non-terminal) event in the given direction.
    #[must_use]
    pub const fn passing(direction: Direction) -> Self {
        EventSpec {
            direction,
            terminal: false,
        }
    }
}

/// A located crossing of a passing (non-terminal) switching function, which the step
/// went through ([`Stepper::passed`](crate::Stepper::passed)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing<const N: usize> {
    /// Index of the switching function.
    pub index: usize,
    /// Time t \[s\] just past the crossing (within `event_time_tol · h`), where the
    /// function is on its new side.
    pub t: f64,
    /// The state at `t`, from a re-integration of the step's start (not interpolated).
    pub y: SVector<f64, N>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_follow_the_sides_of_model_md() {
        // g = 0 is on the ≤ 0 side: reaching it from above is falling, leaving it upward
        // is rising.
        let cases = [
            (-1.0, 1.0),
            (0.0, 1.0),
            (1.0, 0.0),
            (1.0, -1.0),
            (1.0, 2.0),
            (0.0, -1.0),
        ];
        let either = [true, true, true, true, false, false];
        let rising = [true, true, false, false, false, false];
        let falling = [false, false, true, true, false, false];
        for (k, &(a, b)) in cases.iter().enumerate() {
            assert_eq!(Direction::Either.fires(a, b), either[k], "{a} → {b}");
            assert_eq!(Direction::Rising.fires(a, b), rising[k], "{a} → {b}");
            assert_eq!(Direction::Falling.fires(a, b), falling[k], "{a} → {b}");
        }
        assert_eq!(EventSpec::default(), EventSpec::terminal(Direction::Either));
    }
}
