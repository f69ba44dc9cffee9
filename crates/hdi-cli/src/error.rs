//! The one error type of the crate, and the exit code of each kind.

use std::fmt;
use std::path::PathBuf;

use hdi_slider::SliderError;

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
            Origin::File { path, line } => write!(f, "{}:{line}", path.display()),
            Origin::Set(arg) => write!(f, "--set {arg}"),
        }
    }
}

/// `" (at ORIGIN)"`, or nothing for a value of the baseline.
fn at(origin: &Option<Origin>) -> String {
    match origin {
        Some(o) => format!("{o}: "),
        None => String::new(),
    }
}

/// For a bad value the user did not give: where to change it.
fn baseline_hint(origin: &Option<Origin>, e: &SliderError) -> &'static str {
    match (origin, e) {
        (None, SliderError::InvalidParameter { .. }) => {
            " (a baseline value that no longer fits: set it too, in the config or with --set)"
        }
        _ => "",
    }
}

/// What can stop a command. [`CliError::exit_code`] says how the process ends.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// The config file cannot be read.
    #[error("cannot read config file {}: {source}", path.display())]
    ReadConfig {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The config file is not valid TOML.
    #[error("{}:{line}: not valid TOML: {message}", path.display())]
    Syntax {
        /// The file.
        path: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// The parser's message, on one line.
        message: String,
    },
    /// A `--set` argument is not `KEY=VALUE`.
    #[error("--set {arg}: expected KEY=VALUE, e.g. --set surface.rms=1.5e-9")]
    SetSyntax {
        /// The argument as given.
        arg: String,
    },
    /// A key that no parameter has.
    #[error("{}unknown key {key}: expected {valid}", at(.origin))]
    UnknownKey {
        /// The dotted key as given.
        key: String,
        /// Where it was given.
        origin: Option<Origin>,
        /// The keys that exist there.
        valid: String,
    },
    /// A value of the wrong type for its key.
    #[error("{}{key}: {message}", at(.origin))]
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
        /// Where the bad key was given (`None`: a baseline value).
        origin: Option<Origin>,
        /// The library's error, naming the field, its value and the valid range.
        source: SliderError,
    },
    /// The output directory cannot be created or written.
    #[error("cannot write to output directory {}: {source}", path.display())]
    OutDir {
        /// The directory.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// An output file cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A plot cannot be drawn.
    #[error("cannot draw {}: {message}", path.display())]
    Plot {
        /// The file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// The run failed (chattering, a non-finite state, a surface that cannot be built).
    #[error("the run failed: {0}")]
    Run(SliderError),
    /// A study's design, shard or records are bad, or its outputs cannot be written.
    #[error("study: {0}")]
    Study(hdi_study::StudyError),
}

impl CliError {
    /// The process exit code: 2 for bad input (config, keys, values, files, the output
    /// directory), 1 for a failure of the run itself or of writing its results.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::ReadConfig { .. }
            | CliError::Syntax { .. }
            | CliError::SetSyntax { .. }
            | CliError::UnknownKey { .. }
            | CliError::BadValue { .. }
            | CliError::Invalid { .. }
            | CliError::OutDir { .. } => 2,
            CliError::Study(e) => match e {
                hdi_study::StudyError::Config { .. }
                | hdi_study::StudyError::ConfigParse { .. }
                | hdi_study::StudyError::Shard { .. }
                | hdi_study::StudyError::Conflict { .. } => 2,
                _ => 1,
            },
            CliError::Write { .. } | CliError::Plot { .. } | CliError::Run(_) => 1,
        }
    }
}
