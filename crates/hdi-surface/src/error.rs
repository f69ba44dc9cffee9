//! The crate's one error type.

use std::path::PathBuf;

/// Everything that can go wrong when building, reading or writing a surface.
///
/// Each variant names the offending field, the value it had and what would
/// have been valid.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SurfaceError {
    /// A real parameter is out of its valid range (or not finite).
    #[error("{field} = {value:e} is invalid: expected {expected}")]
    InvalidParameter {
        /// Name of the parameter, as spelled in the API (e.g. `"rms"`).
        field: &'static str,
        /// The value given.
        value: f64,
        /// The valid range, in words (e.g. `"a finite number > 0"`).
        expected: &'static str,
    },
    /// A count (grid size, kernel size) is out of its valid range.
    #[error("{field} = {value} is invalid: expected {expected}")]
    InvalidCount {
        /// Name of the parameter (e.g. `"nx"`).
        field: &'static str,
        /// The value given.
        value: usize,
        /// The valid range, in words.
        expected: String,
    },
    /// The grid is too short along one axis for the correlation length
    /// (model.md §4 asks for at least 8 λ each way).
    #[error(
        "grid too small along {axis}: {cells} cells = {length:e} m, need at least 8 λ = {required:e} m \
         (at least {required_cells} cells)"
    )]
    GridTooSmall {
        /// `"x"` or `"y"`.
        axis: &'static str,
        /// Number of cells along that axis.
        cells: usize,
        /// Length of the period along that axis L \[m\].
        length: f64,
        /// The shortest valid length, 8 λ \[m\].
        required: f64,
        /// The smallest valid number of cells along that axis.
        required_cells: usize,
    },
    /// The number of heights does not match the shape.
    #[error("{found} heights given for a grid of nx × ny = {nx} × {ny}: expected {expected}")]
    ShapeMismatch {
        /// Nodes along X.
        nx: usize,
        /// Nodes along Y.
        ny: usize,
        /// nx · ny.
        expected: usize,
        /// The number of heights given.
        found: usize,
    },
    /// A height is NaN or infinite.
    #[error("height at node (i, j) = ({i}, {j}) is {value}: expected a finite number")]
    NonFiniteHeight {
        /// Column along X.
        i: usize,
        /// Row along Y.
        j: usize,
        /// The value found.
        value: f64,
    },
    /// A sinusoid sampled on a periodic grid whose period is not a whole
    /// number of wavelengths would have a seam (a jump in height or slope).
    #[error(
        "period along {axis} L = {period:e} m holds {ratio} wavelengths of {wavelength:e} m: \
         expected a whole number (within 1e-9)"
    )]
    IncommensurateWavelength {
        /// `"x"` or `"y"`.
        axis: &'static str,
        /// Grid period along that axis L \[m\].
        period: f64,
        /// Wavelength Λ \[m\].
        wavelength: f64,
        /// L / Λ.
        ratio: f64,
    },
    /// Newton's method for Patir's one-sided filter did not converge.
    #[error(
        "patir filter: newton's method stopped after {iterations} iterations with relative residual \
         {residual:e}: expected below {tolerance:e}; try a smaller kernel or the fft filter"
    )]
    FilterNotConverged {
        /// Iterations done.
        iterations: usize,
        /// max |Σ a a − R| / R(0) reached.
        residual: f64,
        /// The residual asked for.
        tolerance: f64,
    },
    /// Reading or writing a file failed.
    #[error("cannot access {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        #[source]
        source: std::io::Error,
    },
    /// A `.npy` file is not the kind this crate reads.
    #[error("{path} is not a readable npy height grid: {reason}")]
    Npy {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<(), SurfaceError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SurfaceError::InvalidParameter {
            field,
            value,
            expected: "a finite number > 0",
        })
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<(), SurfaceError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SurfaceError::InvalidParameter {
            field,
            value,
            expected: "a finite number",
        })
    }
}

/// Checks that a grid count is at least 1.
pub(crate) fn count(field: &'static str, value: usize) -> Result<(), SurfaceError> {
    if value >= 1 {
        Ok(())
    } else {
        Err(SurfaceError::InvalidCount {
            field,
            value,
            expected: "at least 1".to_owned(),
        })
    }
}
