//! The errors of reading a config: what is wrong, and where the user gave it.

use std::fmt;
use std::path::PathBuf;

use crate::SliderError;
use crate::error::cut;

/// Where a key's value came from: a line of a config file or a `--set` argument.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Origin {
    /// Line `line` (1-based) of the config file `path`.
    File {
        /// The config file.
        path: PathBuf,
        /// 1-based line of the key.
        line: usize,
    },
    /// A `--set KEY=VALUE` argument, as given.
    Set(String),
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::File { path, line } => write!(f, "{}:{line}", cut(&path.display().to_string())),
            Origin::Set(arg) => write!(f, "--set {}", cut(arg)),
        }
    }
}

/// `"ORIGIN: "`, or nothing for a value the user did not give.
fn at(origin: &Option<Origin>) -> String {
    match origin {
        Some(o) => format!("{o}: "),
        None => String::new(),
    }
}

/// For a bad value the user did not give: where to change it.
fn baseline_hint(origin: &Option<Origin>, e: &SliderError) -> &'static str {
    match (origin, e) {
        (None, SliderError::InvalidParameter { .. } | SliderError::InvalidCount { .. }) => {
            " (a baseline value that no longer fits: set it too, in the config or with --set)"
        }
        _ => "",
    }
}

/// What is wrong with a config file or a `KEY=VALUE` override, on one line that names
/// the key, where it was given and what is valid.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// The config file cannot be read.
    #[error("cannot read config file {}: {source}", cut(&path.display().to_string()))]
    ReadConfig {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The config file is not valid TOML.
    #[error("{}:{line}: not valid TOML: {message}", cut(&path.display().to_string()))]
    Syntax {
        /// The file.
        path: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// The parser's message, on one line.
        message: String,
    },
    /// An override is not one `KEY=VALUE` on one line.
    #[error("--set {}: {reason}", cut(.arg))]
    SetSyntax {
        /// The argument as given.
        arg: String,
        /// What is wrong with it and what is expected.
        reason: &'static str,
    },
    /// A key that no parameter has.
    #[error("{}unknown key {}: expected {valid}", at(.origin), cut(.key))]
    UnknownKey {
        /// The dotted key as given.
        key: String,
        /// Where it was given.
        origin: Option<Origin>,
        /// The keys that exist there.
        valid: String,
    },
    /// A value of the wrong type for its key.
    #[error("{}{}: {message}", at(.origin), cut(.key))]
    BadValue {
        /// The dotted key.
        key: String,
        /// Where it was given.
        origin: Option<Origin>,
        /// What is wrong and what is expected.
        message: String,
    },
    /// A value out of its valid range, or parameters that do not fit together.
    #[error("{}{source}{}", at(.origin), baseline_hint(.origin, .source))]
    Invalid {
        /// Where the bad key was given (`None`: a value of the parameter set below).
        origin: Option<Origin>,
        /// The model's error, naming the field, its value and the valid range.
        #[source]
        source: SliderError,
    },
}
