//! The crate's one error type.

use thiserror::Error;

/// A parameter of a Hertz contact that is out of its valid range.
///
/// Every variant names the offending field and its value; the message states the
/// valid range.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum HertzError {
    /// A quantity that must be finite and strictly positive is not
    /// (Young's modulus, reduced modulus, radius, load).
    #[error("{field} = {value} is out of range: it must be finite and > 0")]
    NotPositive {
        /// Name of the field or argument, e.g. `"youngs_modulus"`.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A Poisson ratio outside the thermodynamically admissible range.
    #[error("{field} = {value} is out of range: it must lie in (-1, 0.5]")]
    PoissonRatio {
        /// Name of the field, `"poisson_ratio"`.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
}

/// `Ok(value)` when `value` is finite and `> 0`, else [`HertzError::NotPositive`].
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, HertzError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(HertzError::NotPositive { field, value })
    }
}
