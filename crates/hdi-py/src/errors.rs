//! The exceptions of the package and the map from the Rust errors to them.
//!
//! The classes live in `hdi/_errors.py` (a `KeyError` whose `str()` is its message, not
//! its repr, and that is a `ValueError` too, is a Python class statement, not a PyO3
//! macro); they are looked up once and kept.
//!
//! | Rust | Python |
//! |---|---|
//! | `ConfigError::UnknownKey` | `hdi.UnknownKeyError` (a `KeyError` and a `hdi.ConfigError`) |
//! | any other `ConfigError`, a parameter the model refuses | `hdi.ConfigError` (a `ValueError`) |
//! | a run that fails (chattering, a non-finite state) | `hdi.RunError` (a `RuntimeError`) |
//! | a study's bad input (design, shard, a folder of another study) | `hdi.ConfigError` |
//! | a study's other failures (I/O, plots) | `hdi.StudyError` (a `RuntimeError`) |

use hdi::config::ConfigError;
use hdi::slider::{SliderError, one_line};
use hdi::study::StudyError;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;

/// The exception classes of `hdi._errors`.
#[derive(Clone, Copy)]
pub enum Kind {
    /// `hdi.ConfigError(ValueError)`.
    Config,
    /// `hdi.UnknownKeyError(ConfigError, KeyError)`.
    UnknownKey,
    /// `hdi.RunError(RuntimeError)`.
    Run,
    /// `hdi.StudyError(RuntimeError)`.
    Study,
}

static CLASSES: PyOnceLock<[Py<PyType>; 4]> = PyOnceLock::new();

/// A new exception of `kind` with `message`.
pub fn err(kind: Kind, message: impl Into<String>) -> PyErr {
    let message = one_line(&message.into());
    Python::attach(|py| {
        let classes = CLASSES.get_or_try_init(py, || -> PyResult<[Py<PyType>; 4]> {
            let m = py.import("hdi._errors")?;
            let class = |name: &str| -> PyResult<Py<PyType>> {
                Ok(m.getattr(name)?.cast_into::<PyType>()?.unbind())
            };
            Ok([
                class("ConfigError")?,
                class("UnknownKeyError")?,
                class("RunError")?,
                class("StudyError")?,
            ])
        });
        match classes {
            Ok(c) => PyErr::from_type(c[kind as usize].bind(py).clone(), message),
            Err(e) => PyRuntimeError::new_err(format!("{message} (and hdi._errors: {e})")),
        }
    })
}

/// The message of a config error, without the `--set KEY=VALUE: ` that the command
/// line puts before a value given by `--set` (here: given by `p[key] = value` or
/// `p.set(...)`, whose arguments are `sets`). A file's `path:line: ` stays.
pub fn config_message(e: &ConfigError, sets: &[String]) -> String {
    let text = e.to_string();
    for arg in sets {
        if let Some(rest) = text.strip_prefix(&format!("--set {arg}: ")) {
            return rest.to_owned();
        }
    }
    text
}

/// A config error as the Python exception of its kind.
pub fn config_err(e: &ConfigError, sets: &[String]) -> PyErr {
    let kind = match e {
        ConfigError::UnknownKey { .. } => Kind::UnknownKey,
        _ => Kind::Config,
    };
    err(kind, config_message(e, sets))
}

/// An error of building or running a simulation: the command line's bad input (exit 2,
/// [`SliderError::is_input`]: a parameter the model refuses, a height file or grid
/// that cannot be used, a budget) is a `ConfigError`, a failure of the run on valid
/// input (exit 1) a `RunError`.
pub fn slider_err(e: &SliderError) -> PyErr {
    err(
        if e.is_input() {
            Kind::Config
        } else {
            Kind::Run
        },
        e.to_string(),
    )
}

/// A study's error: the command line's bad input (exit 2) is a `ConfigError`, the rest
/// a `StudyError`.
pub fn study_err(e: &StudyError) -> PyErr {
    err(
        if e.is_input() {
            Kind::Config
        } else {
            Kind::Study
        },
        e.to_string(),
    )
}
