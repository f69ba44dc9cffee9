//! # hdi-py: the Python package `hdi`
//!
//! The native module `hdi._native` behind the Python package `hdi` (its Python side is
//! in `python/hdi/`): parameters by the command line's dotted SI keys ([`params`]), one
//! run with the GIL released and its trajectory handed to NumPy without a copy
//! ([`run`]), the disk of a parameter set as an array ([`surface`]), and studies
//! ([`study`]). It is built by maturin (`pip install ./crates/hdi-py`) and tested by
//! pytest (`crates/hdi-py/tests`), outside the main workspace.
//!
//! Everything it computes is the hdi crates' own, with the command line's parameter
//! reading and error messages: a run from Python gives the bits of the same run of
//! `hdi simulate`.

mod errors;
pub mod params;
pub mod run;
pub mod study;
pub mod surface;

use pyo3::prelude::*;

/// The native module `hdi._native`.
#[pymodule(name = "_native")]
fn native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<params::PyParams>()?;
    m.add_class::<study::StudyRun>()?;
    m.add_function(wrap_pyfunction!(baseline, m)?)?;
    m.add_function(wrap_pyfunction!(calibrated, m)?)?;
    m.add_function(wrap_pyfunction!(fitted, m)?)?;
    m.add_function(wrap_pyfunction!(no_tip, m)?)?;
    m.add_function(wrap_pyfunction!(params::set_args, m)?)?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(run::rust_wall_time, m)?)?;
    m.add_function(wrap_pyfunction!(surface::surface, m)?)?;
    m.add_function(wrap_pyfunction!(study::study, m)?)?;
    m.add_function(wrap_pyfunction!(study::read_runs, m)?)?;
    Ok(())
}

/// The paper's baseline parameters (model.md §10).
#[pyfunction]
fn baseline() -> params::PyParams {
    params::PyParams {
        inner: hdi::baseline(),
    }
}

/// The calibration found by search (`hdi calibrate --config studies/calibrate.toml`;
/// docs/reproduction.md), `hdi simulate --preset fitted`.
#[pyfunction]
fn fitted() -> params::PyParams {
    params::PyParams {
        inner: hdi::slider::Params::paper_fitted(),
    }
}

/// The best of the calibration search that cannot tip (`hdi calibrate --config
/// studies/calibrate-no-tip.toml`; docs/reproduction.md), `hdi simulate --preset
/// no-tip`.
#[pyfunction]
fn no_tip() -> params::PyParams {
    params::PyParams {
        inner: hdi::slider::Params::paper_no_tip(),
    }
}

/// The calibration of docs/reproduction.md: a 0.1 mg slider, contact damping ratio
/// 0.05, friction 0.1 (`hdi simulate --preset calibrated`).
#[pyfunction]
fn calibrated() -> params::PyParams {
    params::PyParams {
        inner: hdi::slider::Params::paper_calibrated(),
    }
}
