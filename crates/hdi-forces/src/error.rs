//! The crate's one error type.

use hdi_hertz::HertzError;
use thiserror::Error;

/// A force-law parameter out of its valid range.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum ForcesError {
    /// A parameter is NaN, infinite or outside its valid range.
    #[error("{field} = {value} is out of range: it must be {range}")]
    OutOfRange {
        /// Name of the field or argument, e.g. `"surface_energy"`.
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// The valid range in words, e.g. `"finite and >= 0"`.
        range: &'static str,
    },
    /// A Hertz parameter is invalid (for the nonlinear Hertz contact law).
    #[error(transparent)]
    Hertz(#[from] HertzError),
}

/// Valid-range checks shared by the constructors.
pub(crate) mod check {
    use super::ForcesError;

    /// `value` finite and > 0.
    pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, ForcesError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(ForcesError::OutOfRange {
                field,
                value,
                range: "finite and > 0",
            })
        }
    }

    /// `value` finite and >= 0.
    pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64, ForcesError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(ForcesError::OutOfRange {
                field,
                value,
                range: "finite and >= 0",
            })
        }
    }

    /// `value` finite.
    pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, ForcesError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(ForcesError::OutOfRange {
                field,
                value,
                range: "finite",
            })
        }
    }
}
