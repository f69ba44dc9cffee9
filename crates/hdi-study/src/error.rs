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
    #[error("bad design config, line {line}: {message}")]
    ConfigParse {
        /// 1-based line of the config where the parser stopped.
        line: usize,
        /// The parser's message, on one line (it names the key).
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
    #[error("too few runs for {response}: {usable} runs to fit, {needed} needed")]
    TooFewRuns {
        /// The response being fitted.
        response: String,
        /// The runs that passed the filter.
        usable: usize,
        /// The least number of runs that gives one residual degree of freedom.
        needed: usize,
    },
    /// No factor varies over the usable runs: there is no exponent to fit (a design of
    /// one level, or runs that all failed but one point).
    #[error(
        "no factor varies over the {usable} usable runs of {response}: a fit needs a design that varies at least one factor"
    )]
    NothingVaries {
        /// The response being fitted.
        response: String,
        /// The runs that passed the filter.
        usable: usize,
    },
    /// A study folder (or sink) holds another study than the one asked for: other
    /// parameters, another design, other responses. Nothing was run or written.
    #[error("{path} holds another study: {differences}")]
    Mismatch {
        /// The folder or file.
        path: PathBuf,
        /// What differs, with the two values of each key, on one line.
        differences: String,
    },
    /// Another process holds the study folder's lock.
    #[error(
        "{path} is in use by another study or merge (pid {holder}); wait for it, or use another folder"
    )]
    Locked {
        /// The folder.
        path: PathBuf,
        /// The pid written in the lock file by its holder.
        holder: String,
    },
    /// A `study.json` that does not parse.
    #[error("{path}: not a study manifest: {message}")]
    Manifest {
        /// The file.
        path: PathBuf,
        /// The parser's message, on one line.
        message: String,
    },
    /// A merge of shards that do not hold every run of the design.
    #[error(
        "the shards hold {found} of the design's {expected} runs; missing: {missing} (run them, or merge with --partial)"
    )]
    Incomplete {
        /// Runs found.
        found: usize,
        /// Runs in the design.
        expected: usize,
        /// The missing indices, as ranges (`3, 7-9`).
        missing: String,
    },
    /// A thread count out of range.
    #[error(
        "{requested} threads is out of range: 1 to {max} ({} per core of this machine's {})",
        crate::MAX_THREADS_PER_CORE,
        max / crate::MAX_THREADS_PER_CORE
    )]
    Threads {
        /// The count asked for.
        requested: usize,
        /// The most allowed, [`max_threads`](crate::max_threads).
        max: usize,
    },
    /// A design larger than a study can hold.
    #[error("the design has {runs} runs, more than the {max} a study allows: {hint}")]
    TooLarge {
        /// Runs the design asks for (saturated at `usize::MAX`).
        runs: usize,
        /// The most a study allows.
        max: usize,
        /// What to change.
        hint: &'static str,
    },
    /// Drawing a plot failed.
    #[error("plot {path}: {message}")]
    Plot {
        /// The SVG file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// An output set ([`OutputSet`](crate::OutputSet)) could not be staged or moved in.
    #[error(transparent)]
    Output(#[from] crate::OutputError),
}

impl StudyError {
    /// Whether this is bad input rather than a failure of the work: the design, the
    /// shard, the threads, or a folder whose files are not this study's (another
    /// study, a corrupt `runs.csv`, missing runs, a lock), or an output directory that
    /// cannot be written. The command line exits with 2 for these, 1 for the rest, and
    /// the Python package raises `ConfigError` for these.
    #[must_use]
    pub fn is_input(&self) -> bool {
        matches!(
            self,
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
                | StudyError::Threads { .. }
                | StudyError::Output(crate::OutputError::OutDir { .. })
        )
    }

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
