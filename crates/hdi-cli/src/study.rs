//! `hdi study`: a design of runs from a study config, run in parallel and resumably
//! into a study folder (`study.json`, `runs.csv`), then the paper's regression
//! (`regression.json`, `regression.md`, `coefficients.svg`) and, for a one-factor
//! design, its figure; `hdi study merge` joins the shards of a study spread over
//! machines, complete or saying so.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use hdi::config::ConfigError;
use hdi::slider::Params;
use hdi::study::{
    ArgNames, Design, Manifest, RunRecord, Shard, StudyConfigError, StudyDir, StudyError,
    StudySummary, paper_responses, simulate_run, slider_study,
};

use crate::cli::Preset;
use crate::error::CliError;

/// Arguments of `hdi study`.
#[derive(Debug, Clone, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct StudyArgs {
    /// `merge`, or nothing to run a study.
    #[command(subcommand)]
    pub action: Option<StudyAction>,
    /// The study config: a [design] table and model tables.
    #[arg(short, long, value_name = "FILE", required = true)]
    pub config: Option<PathBuf>,
    /// The model parameter set every run starts from; the config's tables and --set
    /// come on top.
    #[arg(long, value_enum, default_value_t = Preset::Baseline)]
    pub preset: Preset,
    /// Set one model parameter by its dotted key, in SI units, for every run (not a
    /// factor the design varies).
    #[arg(short, long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output directory: study.json, runs.csv, regression.*, plots. A rerun resumes it;
    /// a folder that holds a study of other parameters is refused.
    #[arg(short, long, value_name = "DIR", required = true)]
    pub out: Option<PathBuf>,
    /// Run only the runs with index % N == K (K from 0); `slurm` reads K and N from a
    /// Slurm job array's environment (SLURM_ARRAY_TASK_ID minus SLURM_ARRAY_TASK_MIN, of
    /// SLURM_ARRAY_TASK_COUNT), so an array numbered from 0 or from 1 works alike.
    #[arg(long, value_name = "K/N|slurm", default_value = "0/1")]
    pub shard: String,
    /// Worker threads (default: SLURM_CPUS_PER_TASK when set, else one per core; at
    /// most 4 per core). Results do not depend on it.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run again the runs that failed before (they are kept, with their error, by
    /// default).
    #[arg(long)]
    pub retry_failed: bool,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The subcommands of `hdi study`.
#[derive(Debug, Clone, Subcommand)]
pub enum StudyAction {
    /// Join the study folders of shards into one study and fit its regression.
    Merge(MergeArgs),
}

/// Arguments of `hdi study merge`.
#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// The study config: the shards must be of its design and parameters (with the
    /// same --preset and --set as the study), and it names the one-factor plots.
    #[arg(short, long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// The model parameter set of the study (with --config).
    #[arg(long, value_enum, default_value_t = Preset::Baseline)]
    pub preset: Preset,
    /// A model parameter of the study (with --config), as given to `hdi study`.
    #[arg(short, long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output directory of the joined study (what it holds already is kept).
    #[arg(short, long, value_name = "DIR")]
    pub out: PathBuf,
    /// Join what the shards hold even if runs are missing; the outputs say how many.
    #[arg(long)]
    pub partial: bool,
    /// The shards' study folders.
    #[arg(value_name = "SHARD_DIR", required = true, num_args = 1..)]
    pub shards: Vec<PathBuf>,
}

/// A study config (read by `hdi_study::load_study_config`).
pub use hdi::study::StudyConfig;

/// The manifest of a study config's study: what its folder must hold.
fn manifest_of(cfg: &StudyConfig) -> Result<Manifest, CliError> {
    let responses = paper_responses();
    Ok(slider_study(&cfg.params, &cfg.runs, &responses)
        .map_err(CliError::Study)?
        .design(cfg.design.clone())
        .manifest())
}

/// Reads a study config: `[design]` (display units) and model tables (SI) over the
/// `preset`, with the `--set` overrides applied to the model. A factor that the design
/// varies may not be set by a model table or `--set` (the design would silently win);
/// a preset may hold it (the design's values replace the preset's, as they replace the
/// baseline's: `--preset calibrated` over Table I's design is a study of the preset's
/// other parameters).
///
/// # Errors
/// [`CliError::Config`] for the model tables and for a factor set twice;
/// [`CliError::Study`] for the design.
pub fn load(path: &Path, preset: Preset, sets: &[String]) -> Result<StudyConfig, CliError> {
    load_skipping(path, preset, sets, &[])
}

/// As [`load`], leaving out the top-level tables `skip` besides `[design]` (a search
/// config's `[search]`).
///
/// # Errors
/// As [`load`].
pub fn load_skipping(
    path: &Path,
    preset: Preset,
    user_sets: &[String],
    skip: &[&str],
) -> Result<StudyConfig, CliError> {
    hdi::study::load_study_config(path, &preset.sets(), user_sets, skip).map_err(from_config)
}

/// A study config's or argument's error as the command line reports it.
fn from_config(e: StudyConfigError) -> CliError {
    match e {
        StudyConfigError::Config(e) => CliError::Config(e),
        StudyConfigError::Study(e) => CliError::Study(e),
    }
}

/// The file stem of a study config (`fig8` for `studies/fig8.toml`), naming its plots.
fn stem(path: Option<&Path>) -> String {
    path.and_then(|p| p.file_stem())
        .map_or_else(|| "study".to_owned(), |s| s.to_string_lossy().into_owned())
}

/// What `hdi study` did.
pub struct StudyReport {
    /// The execution's counts and records.
    pub summary: StudySummary,
    /// The files written besides `study.json` and `runs.csv`.
    pub written: Vec<PathBuf>,
}

/// Runs `hdi study` or `hdi study merge`, and says what it did on stderr.
///
/// # Errors
/// The command's [`CliError`].
pub fn run(a: StudyArgs) -> Result<(), CliError> {
    match a.action {
        Some(StudyAction::Merge(m)) => {
            let cfg = match &m.config {
                Some(c) => Some(load(c, m.preset, &m.set)?),
                None => None,
            };
            let (merged, written) = merge(&m, cfg.as_ref())?;
            eprintln!(
                "{} of {} runs joined into {}",
                merged.0,
                merged.1,
                m.out.display()
            );
            for w in written {
                eprintln!("wrote {}", w.display());
            }
            Ok(())
        }
        None => {
            let (Some(config), Some(out)) = (a.config.as_deref(), a.out.as_deref()) else {
                // clap requires both without a subcommand; say so rather than panic.
                return Err(CliError::Config(ConfigError::BadValue {
                    key: "--config".into(),
                    origin: None,
                    message: "hdi study needs --config FILE and --out DIR".into(),
                }));
            };
            let shard = hdi::study::shard_arg(&a.shard, &ArgNames::CLI).map_err(from_config)?;
            let threads =
                hdi::study::threads_arg(a.threads, &ArgNames::CLI).map_err(from_config)?;
            let cfg = load(config, a.preset, &a.set)?;
            let r = study(
                &cfg,
                &stem(Some(config)),
                out,
                shard,
                threads,
                a.retry_failed,
                a.quiet,
            )?;
            let s = &r.summary;
            eprintln!(
                "{} runs in the design, {} in this shard: {} already done, {} ran ({} ok, {} failed); {}",
                s.design_runs,
                s.shard_runs,
                s.skipped,
                s.ran,
                s.ok,
                s.failed,
                out.join(hdi::study::RUNS_CSV).display()
            );
            for w in r.written {
                eprintln!("wrote {}", w.display());
            }
            Ok(())
        }
    }
}

/// Runs the study of `config` (its `shard`) into `out`, then writes its regression and
/// plots when every run of the design is there.
///
/// # Errors
/// [`CliError::Study`] for a folder that holds another study or is locked, a bad
/// thread count, or outputs that cannot be written.
pub fn study(
    config: &StudyConfig,
    stem: &str,
    out: &Path,
    shard: Shard,
    threads: Option<usize>,
    retry_failed: bool,
    quiet: bool,
) -> Result<StudyReport, CliError> {
    let responses = paper_responses();
    let mut s = slider_study(&config.params, &config.runs, &responses)
        .map_err(CliError::Study)?
        .design(config.design.clone())
        .shard(shard)
        .retry_failed(retry_failed);
    if let Some(n) = threads {
        s = s.threads(n).map_err(CliError::Study)?;
    }
    let mut sink = StudyDir::open(out).map_err(CliError::Study)?;
    let progress = crate::progress::StudyProgress::new(quiet);
    let summary = s
        .observer(&progress)
        .run(&mut sink, |spec| {
            simulate_run(&config.params, spec, &responses)
        })
        .map_err(CliError::Study)?;
    // The regression describes the whole design: only once every run is in the folder
    // (this shard's or merged ones).
    let (_, all) =
        hdi::study::read_runs(&out.join(hdi::study::RUNS_CSV)).map_err(CliError::Study)?;
    let written = if all.len() == config.runs.len() {
        outputs(
            &all,
            config.runs.len(),
            Some(&config.design),
            &config.params,
            stem,
            out,
        )?
    } else {
        Vec::new()
    };
    drop(sink);
    Ok(StudyReport { summary, written })
}

/// Joins the shards of `m` into `m.out` (checked against `config`'s design and
/// parameters when given), then writes the regression and, given the config, its
/// one-factor plots. Returns (runs joined, runs in the design) and the files written.
///
/// # Errors
/// [`CliError::Study`] for shards of another study, missing runs (without
/// `--partial`), files that cannot be read or written.
fn merge(
    m: &MergeArgs,
    config: Option<&StudyConfig>,
) -> Result<((usize, usize), Vec<PathBuf>), CliError> {
    let expected = config.map(manifest_of).transpose()?;
    let merged = hdi::study::merge(&m.shards, &m.out, expected.as_ref(), m.partial)
        .map_err(CliError::Study)?;
    let design = config
        .map(|c| c.design.clone())
        .or_else(|| merged.manifest.design.clone());
    let base: Params = match config {
        Some(c) => c.params.clone(),
        None => serde_json::from_value(merged.manifest.base.clone()).map_err(|e| {
            CliError::Study(StudyError::Manifest {
                path: m.out.join(hdi::study::STUDY_JSON),
                message: format!("its base is not a slider study's parameters: {e}"),
            })
        })?,
    };
    let written = outputs(
        &merged.records,
        merged.design_runs(),
        design.as_ref(),
        &base,
        &stem(m.config.as_deref()),
        &m.out,
    )?;
    Ok(((merged.records.len(), merged.design_runs()), written))
}

/// Writes the regression, its analysis and the plots of a complete study as a set
/// ([`hdi::study::write_study_files`]), and prints a note for each that could not be
/// made.
fn outputs(
    records: &[RunRecord],
    design_runs: usize,
    design: Option<&Design>,
    base: &Params,
    stem: &str,
    out: &Path,
) -> Result<Vec<PathBuf>, CliError> {
    let files = hdi::study::write_study_files(records, design_runs, design, base, stem, out)
        .map_err(CliError::from_study)?;
    for note in &files.notes {
        eprintln!("note: {note}");
    }
    Ok(files.written)
}
