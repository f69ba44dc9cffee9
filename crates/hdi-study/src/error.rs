//! The crate's one error type.

use std::path::PathBuf;

/// Everything that can go wrong in a study: its design, its files, its fit.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A design (or its config) has a value out of its valid range.
    #[error("bad design: `{key}` = {value}, valid: {valid}")]
    Config {
        /// The config key, e.g. `design.runs` or `design.levels`.
        key: String,
        /// The offending value, as written.
        value: String,
        /// The valid range or set, in words.
        valid: String,
    },
    /// A design config that does not parse (unknown key, wrong type, bad TOML).
    #[error("bad design config: {message}")]
    ConfigParse {
        /// The parser's message (it names the key and the line).
        message: String,
    },
    /// Reading, writing or renaming a file failed.
    #[error("i/o error on {path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A line of a `runs.csv` that does not parse.
    #[error("{path}, line {line}: {message}")]
    CsvParse {
        /// The file.
        path: PathBuf,
        /// The line number, 1-based (line 1 is the header).
        line: u64,
        /// What is wrong with it.
        message: String,
    },
    /// A `runs.csv` whose rows do not belong to this design (another design's
    /// output directory, or two shards that disagree about a run).
    #[error("{path}: run {index} conflicts: {message}")]
    Conflict {
        /// The file holding the conflicting row.
        path: PathBuf,
        /// The run index.
        index: usize,
        /// What differs.
        message: String,
    },
    /// A shard `K/N` with `N = 0` or `K >= N`, or a string that is not `K/N`.
    #[error("invalid shard `{shard}`: need K/N with N >= 1 and 0 <= K < N")]
    Shard {
        /// The shard as given.
        shard: String,
    },
    /// The regression's design matrix has a lower rank than its columns (two
    /// factors vary together, so their exponents cannot be told apart).
    #[error(
        "rank-deficient regression for {response}: rank {rank} of {columns} columns (factors {factors})"
    )]
    RankDeficient {
        /// The response being fitted.
        response: String,
        /// The numerical rank of the centred, scaled design matrix.
        rank: usize,
        /// Its number of columns (the varying factors).
        columns: usize,
        /// The varying factors, comma-separated.
        factors: String,
    },
    /// Too few usable runs for the fit: at least one more than the number of
    /// coefficients is needed for a residual variance.
    #[error("too few runs for {response}: {usable} usable, need at least {needed}")]
    TooFewRuns {
        /// The response being fitted.
        response: String,
        /// The runs that passed the filter.
        usable: usize,
        /// The least number of runs that gives one residual degree of freedom.
        needed: usize,
    },
    /// Drawing a plot failed.
    #[error("plot {path}: {message}")]
    Plot {
        /// The SVG file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
}

impl StudyError {
    /// An [`StudyError::Io`] for `path`.
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        StudyError::Io {
            path: path.into(),
            source,
        }
    }

    /// A [`StudyError::Config`].
    pub(crate) fn config(
        key: impl Into<String>,
        value: impl ToString,
        valid: impl Into<String>,
    ) -> Self {
        StudyError::Config {
            key: key.into(),
            value: value.to_string(),
            valid: valid.into(),
        }
    }
}
