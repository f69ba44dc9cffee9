//! The one error type of the binary, and the exit code of each kind.

use std::path::PathBuf;

use hdi::config::ConfigError;
use hdi::slider::SliderError;
use hdi::study::StudyError;

/// What can stop a command. [`CliError::exit_code`] says how the process ends.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// A config file, a `--set` or a value is bad (unknown key, wrong type, value out of
    /// range, unreadable file), or the parameters cannot make a run.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The output directory cannot be created or written.
    #[error("cannot write to output directory {}: {source}", path.display())]
    OutDir {
        /// The directory.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// An output file cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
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

    /// The process exit code: 2 for bad input (config, keys, values, files, the output
    /// directory), 1 for a failure of the run itself or of writing its results.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Config(_) | CliError::OutDir { .. } => 2,
            CliError::Study(e) => match e {
                // Bad input: the design, the shard, or a folder whose files are not
                // this study's (another study, a corrupt runs.csv, missing runs).
                StudyError::Config { .. }
                | StudyError::ConfigParse { .. }
                | StudyError::Shard { .. }
                | StudyError::Conflict { .. }
                | StudyError::Mismatch { .. }
                | StudyError::Locked { .. }
                | StudyError::CsvParse { .. }
                | StudyError::Manifest { .. }
                | StudyError::Incomplete { .. }
                | StudyError::TooLarge { .. }
                | StudyError::Threads { .. } => 2,
                _ => 1,
            },
            CliError::Write { .. } | CliError::Plot { .. } | CliError::Run(_) => 1,
        }
    }
}
