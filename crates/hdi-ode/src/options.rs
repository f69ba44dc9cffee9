//! Options of a stepper: event locator, Gill form, step control, chatter guard.

use crate::OdeError;
use nalgebra::SVector;

/// How a crossing inside a trial step is located.
///
/// Both re-integrate from the step's start with a shorter step for every trial
/// point (no interpolation error enters), and both keep a bracket
/// `[lo, hi]` with no crossing at `lo` and one at `hi`, until
/// `hi − lo ≤ event_time_tol · h`; the stepper then lands on `hi`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Locator {
    /// Halve the bracket: exactly ⌈log₂(1/event_time_tol)⌉ re-integrations an
    /// event (20 at the default 1e-6). The paper's "the step is made smaller".
    Bisection,
    /// Illinois (modified regula falsi) on the switching functions, with the
    /// trial point kept tol/2 inside the bracket so that it closes from both
    /// sides; falls back to a bisection when a step does not halve the bracket.
    #[default]
    Illinois,
}

/// Which form of Gill's method the stepper uses (model.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GillForm {
    /// The Butcher-tableau form ([`gill_step`](crate::gill_step)).
    #[default]
    Butcher,
    /// Gill's register form, carrying round-off in `q`
    /// ([`gill_step_register`](crate::gill_step_register)).
    Register,
}

/// Norm of the weighted local error estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ErrorNorm {
    /// √(Σ (e_i / sc_i)² / N) (Hairer, Nørsett & Wanner, I, §II.4).
    #[default]
    Rms,
    /// max_i |e_i| / sc_i: every component within its own tolerance.
    Max,
}

/// Step-doubling error control (issue 9).
///
/// Each trial step of h is also taken as two steps of h/2; the local error of
/// the two-half-step result is estimated as e = (y_two − y_one)/15
/// (Richardson, order 4). The step is accepted when ‖e / sc‖ ≤ 1 with
/// sc_i = atol_i + rtol · max(|y_i(t)|, |y_i(t + h)|), and the next step is
/// h · clamp(safety · ‖e/sc‖^(−1/5), min_factor, max_factor).
///
/// The two-half-step result is the one kept, not the extrapolated
/// y_two + e: the estimate measures the error of what is kept, the method
/// stays Gill's (its register form and stability region apply unchanged), and
/// event refinement re-integrates with the same two half steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveOptions<const N: usize> {
    /// Relative tolerance rtol \[-\]; default 1e-6; ≥ 0 and finite.
    pub rtol: f64,
    /// Absolute tolerance of each component, atol_i \[unit of y_i\]; default 1e-9;
    /// each ≥ 0 and finite, and > 0 where rtol = 0.
    pub atol: SVector<f64, N>,
    /// Safety factor on the proposed step \[-\]; default 0.9; in (0, 1].
    pub safety: f64,
    /// Smallest step factor \[-\]; default 0.2; in (0, 1).
    pub min_factor: f64,
    /// Largest step factor \[-\]; default 5; > 1 and finite.
    pub max_factor: f64,
    /// Smallest step the controller may ask for, h_min \[s\]; default 0; ≥ 0 and
    /// finite. Steps the caller shortens (to land on a breakpoint) are exempt.
    pub h_min: f64,
    /// First trial step h_init \[s\]; default +∞ (the caller's bound on the first
    /// step); > h_min.
    pub h_init: f64,
    /// Norm of the weighted error; default [`ErrorNorm::Rms`].
    pub norm: ErrorNorm,
}

impl<const N: usize> Default for AdaptiveOptions<N> {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: SVector::repeat(1e-9),
            safety: 0.9,
            min_factor: 0.2,
            max_factor: 5.0,
            h_min: 0.0,
            h_init: f64::INFINITY,
            norm: ErrorNorm::Rms,
        }
    }
}

impl<const N: usize> AdaptiveOptions<N> {
    /// Defaults with the given tolerances.
    #[must_use]
    pub fn new(rtol: f64, atol: SVector<f64, N>) -> Self {
        Self {
            rtol,
            atol,
            ..Self::default()
        }
    }

    /// Checks every field against its documented range.
    ///
    /// # Errors
    /// [`OdeError::InvalidTolerance`] for `rtol`/`atol`,
    /// [`OdeError::InvalidOption`] for the controller fields.
    pub fn validate(&self) -> Result<(), OdeError> {
        if !(self.rtol.is_finite() && self.rtol >= 0.0) {
            return Err(OdeError::InvalidTolerance {
                name: "rtol",
                value: self.rtol,
                range: "finite and >= 0",
            });
        }
        for &a in self.atol.iter() {
            if !(a.is_finite() && a >= 0.0) {
                return Err(OdeError::InvalidTolerance {
                    name: "atol",
                    value: a,
                    range: "each component finite and >= 0",
                });
            }
            if a == 0.0 && self.rtol == 0.0 {
                return Err(OdeError::InvalidTolerance {
                    name: "atol",
                    value: a,
                    range: "> 0 where rtol = 0",
                });
            }
        }
        let option = |name, value, range| Err(OdeError::InvalidOption { name, value, range });
        if !(self.safety > 0.0 && self.safety <= 1.0) {
            return option("safety", self.safety, "(0, 1]");
        }
        if !(self.min_factor > 0.0 && self.min_factor < 1.0) {
            return option("min_factor", self.min_factor, "(0, 1)");
        }
        if !(self.max_factor > 1.0 && self.max_factor.is_finite()) {
            return option("max_factor", self.max_factor, "finite and > 1");
        }
        if !(self.h_min >= 0.0 && self.h_min.is_finite()) {
            return option("h_min", self.h_min, "finite and >= 0 s");
        }
        if self.h_init.is_nan() || self.h_init <= self.h_min {
            return option("h_init", self.h_init, "> h_min (may be +inf)");
        }
        Ok(())
    }
}

/// How the stepper chooses the step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum StepControl<const N: usize> {
    /// Every step is exactly the `h` the caller gives (the paper's policy,
    /// with `h` chosen by the caller from the regime).
    #[default]
    Fixed,
    /// Step doubling with error control; the caller's `h` is an upper bound.
    Adaptive(AdaptiveOptions<N>),
}

/// The chatter guard: an error, never a hang, when terminal events come too densely
/// for the run to make progress (a Zeno system such as a ball bouncing with
/// restitution, or a regime that switches back and forth).
///
/// The default counts in steps, not seconds: more than 200 terminal events while time
/// advanced by less than one trial step is chattering at any time scale, the
/// nanosecond bounces of a slider's pads as much as a ball's bounces over seconds. A
/// guard in absolute time ([`ChatterGuard::Window`]) suits a model whose time scale is
/// known (the slider sets model.md §8's 200 events within 1 ns). Passing events are not
/// counted: they do not stop steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ChatterGuard {
    /// No guard.
    Off,
    /// More than `max_events` terminal events within `window` seconds is an error.
    Window {
        /// Events allowed inside the window \[-\]; ≥ 1.
        max_events: usize,
        /// The window \[s\]; finite and ≥ 0.
        window: f64,
    },
    /// More than `max_events` terminal events within `steps` trial steps is an error:
    /// the window is `steps · τ`, τ the trial step of the step that lands the event
    /// (the caller's h under fixed control, the controller's try under adaptive
    /// control, before the event cuts it).
    Relative {
        /// Events allowed inside the window \[-\]; ≥ 1.
        max_events: usize,
        /// Length of the window in trial steps \[-\]; finite and > 0.
        steps: f64,
    },
}

impl Default for ChatterGuard {
    /// [`ChatterGuard::Relative`]: more than 200 events within one trial step.
    fn default() -> Self {
        ChatterGuard::Relative {
            max_events: 200,
            steps: 1.0,
        }
    }
}

impl ChatterGuard {
    /// Checks the fields against their documented ranges.
    ///
    /// # Errors
    /// [`OdeError::InvalidOption`] naming `chatter.max_events`, `chatter.window` or
    /// `chatter.steps`.
    pub fn validate(&self) -> Result<(), OdeError> {
        let option = |name, value, range| Err(OdeError::InvalidOption { name, value, range });
        match *self {
            ChatterGuard::Off => Ok(()),
            ChatterGuard::Window { max_events, window } => {
                if max_events == 0 {
                    return option(
                        "chatter.max_events",
                        0.0,
                        ">= 1 (ChatterGuard::Off for none)",
                    );
                }
                if !(window >= 0.0 && window.is_finite()) {
                    return option("chatter.window", window, "finite and >= 0 s");
                }
                Ok(())
            }
            ChatterGuard::Relative { max_events, steps } => {
                if max_events == 0 {
                    return option(
                        "chatter.max_events",
                        0.0,
                        ">= 1 (ChatterGuard::Off for none)",
                    );
                }
                if !(steps > 0.0 && steps.is_finite()) {
                    return option("chatter.steps", steps, "finite and > 0");
                }
                Ok(())
            }
        }
    }

    /// The number of events the guard keeps (0 when off).
    pub(crate) fn capacity(&self) -> usize {
        match *self {
            ChatterGuard::Off => 0,
            ChatterGuard::Window { max_events, .. } | ChatterGuard::Relative { max_events, .. } => {
                max_events
            }
        }
    }
}

/// Options of a [`Stepper`](crate::Stepper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepperOptions<const N: usize> {
    /// Event locator; default [`Locator::Illinois`].
    pub locator: Locator,
    /// Width of the final event bracket relative to the trial step \[-\];
    /// default 1e-6 (model.md §8); in (0, 1): the bracket must end below h.
    pub event_time_tol: f64,
    /// Sub-sampled sign scan: the trial step's event functions are also
    /// sampled at h·k/m, k = 1..m−1 (m = `scan_substeps`), each by
    /// re-integrating from the step start, so that two crossings of one
    /// function inside a step are caught when a sample falls between them.
    /// 0 or 1 = off (default 0).
    pub scan_substeps: usize,
    /// Chatter guard; default [`ChatterGuard::Relative`], more than 200 terminal
    /// events within one trial step.
    pub chatter: ChatterGuard,
    /// Fixed or adaptive steps; default [`StepControl::Fixed`].
    pub control: StepControl<N>,
    /// Gill form; default [`GillForm::Butcher`].
    pub form: GillForm,
}

impl<const N: usize> Default for StepperOptions<N> {
    fn default() -> Self {
        Self {
            locator: Locator::Illinois,
            event_time_tol: 1e-6,
            scan_substeps: 0,
            chatter: ChatterGuard::default(),
            control: StepControl::Fixed,
            form: GillForm::Butcher,
        }
    }
}

impl<const N: usize> StepperOptions<N> {
    /// Checks every field against its documented range.
    ///
    /// # Errors
    /// [`OdeError::InvalidTolerance`] for `event_time_tol` and the adaptive
    /// tolerances, [`OdeError::InvalidOption`] for the others.
    pub fn validate(&self) -> Result<(), OdeError> {
        if !(self.event_time_tol > 0.0 && self.event_time_tol < 1.0) {
            return Err(OdeError::InvalidTolerance {
                name: "event_time_tol",
                value: self.event_time_tol,
                range: "(0, 1): relative to the step, below the step",
            });
        }
        self.chatter.validate()?;
        if let StepControl::Adaptive(a) = &self.control {
            a.validate()?;
        }
        Ok(())
    }
}
