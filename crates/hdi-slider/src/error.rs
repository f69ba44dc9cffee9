//! The one error type of the crate.

use hdi_forces::ForcesError;
use hdi_hertz::HertzError;
use hdi_ode::OdeError;
use hdi_surface::SurfaceError;

use crate::summary::PadId;

/// What can stop a run before it starts or while it runs.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SliderError {
    /// A parameter is out of its valid range.
    #[error("{field} = {value} is invalid: expected {valid}")]
    InvalidParameter {
        /// Dotted name of the field, as in a config file (`slider.mass`).
        field: &'static str,
        /// The value given.
        value: f64,
        /// The valid range.
        valid: &'static str,
    },
    /// A field that the chosen options need is missing.
    #[error("{field} is missing: {reason}")]
    MissingField {
        /// Dotted name of the field.
        field: &'static str,
        /// Why it is needed.
        reason: &'static str,
    },
    /// The pad layout cannot work.
    #[error("bad pad geometry: {reason}")]
    Geometry {
        /// What is wrong.
        reason: &'static str,
    },
    /// The disk grid a run needs is too large to build.
    #[error(
        "the disk grid would be {nx} x {ny} nodes, more than the {max} allowed: shorten \
         solver.duration, lower disk.velocity, or give surface.nx and surface.ny"
    )]
    GridTooLarge {
        /// Columns along X.
        nx: usize,
        /// Rows along Y.
        ny: usize,
        /// The largest node count allowed.
        max: usize,
    },
    /// The disk surface could not be built or read.
    #[error("disk surface: {0}")]
    Surface(#[from] SurfaceError),
    /// The contact parameters were refused by the Hertz laws.
    #[error("hertz contact: {0}")]
    Hertz(#[from] HertzError),
    /// The meniscus or contact laws refused their parameters.
    #[error("pad forces: {0}")]
    Forces(#[from] ForcesError),
    /// The pads' switching functions changed sign too often: the run chatters.
    #[error("chattering at t = {t:e} s on {pad} ({function}): {count} events within {window:e} s")]
    Chattering {
        /// Time of the last event \[s\].
        t: f64,
        /// The pad whose switching function crossed last.
        pad: PadId,
        /// Which switching function: `lubricant surface`, `disk surface`, `rupture`.
        function: &'static str,
        /// Events counted in the window.
        count: usize,
        /// The window \[s\].
        window: f64,
    },
    /// The state became non-finite (NaN or infinite).
    #[error("the state became non-finite at t = {t:e} s (last regimes of pads 1-3: {regimes})")]
    NonFinite {
        /// Time of the failed step \[s\].
        t: f64,
        /// The pads' regimes then.
        regimes: String,
    },
    /// Any other failure of the integrator.
    #[error("integrator: {0}")]
    Ode(#[source] OdeError),
}

impl SliderError {
    /// An [`SliderError::InvalidParameter`].
    pub(crate) fn invalid(field: &'static str, value: f64, valid: &'static str) -> Self {
        SliderError::InvalidParameter {
            field,
            value,
            valid,
        }
    }
}
