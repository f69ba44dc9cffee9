//! The one error type of the binary, the exit code of each kind, and the one line a
//! message is printed on.

use std::path::PathBuf;

use hdi::config::ConfigError;
use hdi::slider::{SliderError, cut};
use hdi::study::{OutputError, StudyError};

/// What can stop a command. [`CliError::exit_code`] says how the process ends.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// A config file, a `--set` or a value is bad (unknown key, wrong type, value out of
    /// range, unreadable file), or the parameters cannot make a run.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The output directory cannot be created or written.
    #[error("cannot write to output directory {}: {source}", cut(&path.display().to_string()))]
    OutDir {
        /// The directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// An output file cannot be written.
    #[error("cannot write {}: {source}", cut(&path.display().to_string()))]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A plot cannot be drawn.
    #[error("cannot draw {}: {message}", cut(&path.display().to_string()))]
    Plot {
        /// The file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// The run failed on valid input (chattering, a non-finite state).
    #[error("the run failed: {0}")]
    Run(#[source] SliderError),
    /// A study's design, shard or records are bad, or its outputs cannot be written.
    #[error("study: {0}")]
    Study(#[source] StudyError),
}

impl CliError {
    /// A setup error of a run's parameters that the model refuses (bad input, exit 2).
    pub fn invalid(source: SliderError) -> CliError {
        CliError::Config(ConfigError::Invalid {
            origin: None,
            source,
        })
    }

    /// An error of the model: bad input (exit 2) when it is one
    /// ([`SliderError::is_input`]: a parameter, a height file, a budget), a failure of
    /// the run on valid input (exit 1) otherwise.
    pub fn model(source: SliderError) -> CliError {
        if source.is_input() {
            CliError::invalid(source)
        } else {
            CliError::Run(source)
        }
    }

    /// A study's error, with the output set's errors as the binary's own (the same
    /// messages and exit codes as a run's outputs).
    pub fn from_study(e: StudyError) -> CliError {
        match e {
            StudyError::Output(o) => o.into(),
            e => CliError::Study(e),
        }
    }

    /// The process exit code: 2 for bad input (config, keys, values, files, budgets,
    /// the output directory), 1 for a failure of the run itself or of writing its
    /// results.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Config(_) | CliError::OutDir { .. } => 2,
            // Bad input: the design, the shard, or a folder whose files are not this
            // study's (another study, a corrupt runs.csv, missing runs).
            CliError::Study(e) if e.is_input() => 2,
            CliError::Study(_) => 1,
            CliError::Write { .. } | CliError::Plot { .. } | CliError::Run(_) => 1,
        }
    }
}

impl From<OutputError> for CliError {
    fn from(e: OutputError) -> CliError {
        match e {
            OutputError::OutDir { path, source } => CliError::OutDir { path, source },
            OutputError::Write { path, source } => CliError::Write { path, source },
        }
    }
}

pub use hdi::slider::one_line;
