//! `hdi study`: a design of runs from a study config, run in parallel and resumably
//! into `runs.csv`, then the paper's regression (`regression.json`, `regression.md`,
//! `coefficients.svg`) and, for a one-factor design, its figure; `hdi study merge`
//! joins the shards of a study spread over machines.

use std::path::{Path, PathBuf};

use hdi::slider::Params;
use hdi::study::{
    Design, Filter, OneFactorPlot, Response, RunRecord, Shard, StudySummary, TableOne, baseline_of,
    plot_coefficients, plot_one_factor, run_study, simulate_run,
};

use hdi::config;

use crate::error::CliError;

/// The top-level table of a study config that holds the design; every other table
/// is a model parameter section, as in `hdi params`.
const DESIGN_TABLE: &str = "design";

/// A study config: its design and the model parameters its other tables give.
pub struct StudyConfig {
    /// The design of runs.
    pub design: Design,
    /// The model parameters every run starts from.
    pub params: Params,
}

/// Reads a study config: `[design]` (display units) and model tables (SI), with the
/// `--set` overrides applied to the model.
///
/// # Errors
/// [`CliError::Config`]: the config errors of [`config::load`] for the model
/// tables; [`CliError::Study`] for the design.
pub fn load(path: &Path, sets: &[String]) -> Result<StudyConfig, CliError> {
    let text = std::fs::read_to_string(path).map_err(|source| {
        CliError::Config(config::ConfigError::ReadConfig {
            path: path.to_owned(),
            source,
        })
    })?;
    let design = Design::from_toml_str(&text).map_err(CliError::Study)?;
    let params = config::load_except(Some(path), sets, &[DESIGN_TABLE])?;
    Ok(StudyConfig { design, params })
}

/// What `hdi study` did.
pub struct StudyReport {
    /// The execution's counts and records.
    pub summary: StudySummary,
    /// The files written besides `runs.csv`.
    pub written: Vec<PathBuf>,
}

/// Runs the study of `config` (its `shard`) into `out`, then writes its regression and
/// plots when every run of the design is there.
///
/// # Errors
/// [`CliError::OutDir`] for an unwritable directory; [`CliError::Study`] for a design
/// that cannot be run or outputs that cannot be written.
pub fn study(
    config: &StudyConfig,
    stem: &str,
    out: &Path,
    shard: Shard,
    threads: Option<usize>,
    quiet: bool,
) -> Result<StudyReport, CliError> {
    std::fs::create_dir_all(out).map_err(|source| CliError::OutDir {
        path: out.to_owned(),
        source,
    })?;
    let runs = config.design.runs().map_err(CliError::Study)?;
    let baseline = baseline_of(&config.params).map_err(CliError::Study)?;
    let params = &config.params;
    let progress = crate::progress::StudyProgress::new(quiet);
    let summary = run_study(&runs, out, shard, threads, &progress, &baseline, |r| {
        simulate_run(params, r)
    })
    .map_err(CliError::Study)?;
    let complete = summary.records.len() == runs.len();
    let written = if complete {
        outputs(&summary.records, Some(&config.design), stem, out)?
    } else {
        Vec::new()
    };
    Ok(StudyReport { summary, written })
}

/// Joins the shards' `runs.csv` into `out`, then writes the regression and, given the
/// study's config, its one-factor plots.
///
/// # Errors
/// [`CliError::OutDir`], or [`CliError::Study`] for shards that disagree or files
/// that cannot be read or written.
pub fn merge(
    shards: &[PathBuf],
    out: &Path,
    design: Option<&Design>,
    stem: &str,
) -> Result<(Vec<RunRecord>, Vec<PathBuf>), CliError> {
    std::fs::create_dir_all(out).map_err(|source| CliError::OutDir {
        path: out.to_owned(),
        source,
    })?;
    let records = hdi::study::merge(shards, out).map_err(CliError::Study)?;
    let written = outputs(&records, design, stem, out)?;
    Ok((records, written))
}

/// `regression.json`, `regression.md`, `coefficients.svg`, and for a one-factor design
/// `<stem>.svg` (z1max) and `<stem>_pressure.svg`.
fn outputs(
    records: &[RunRecord],
    design: Option<&Design>,
    stem: &str,
    out: &Path,
) -> Result<Vec<PathBuf>, CliError> {
    let mut written = Vec::new();
    // A one-factor design holds six factors constant: the regression drops them and
    // says so; a design with fewer usable runs than unknowns has no regression.
    match TableOne::fit(records, &Filter::default()) {
        Ok(table) => {
            for (name, result) in [
                (
                    "regression.json",
                    table.write_json(&out.join("regression.json")),
                ),
                (
                    "regression.md",
                    table.write_markdown(&out.join("regression.md")),
                ),
                (
                    "coefficients.svg",
                    plot_coefficients(&out.join("coefficients.svg"), &table),
                ),
            ] {
                result.map_err(CliError::Study)?;
                written.push(out.join(name));
            }
        }
        Err(e) => eprintln!("note: no regression: {e}"),
    }
    if let Some(Design::Grid { factor, by, .. }) = design {
        for (response, suffix) in [
            (Response::Z1max, ""),
            (Response::ContactPressure, "_pressure"),
        ] {
            let path = out.join(format!("{stem}{suffix}.svg"));
            let what = match response {
                Response::Z1max => "maximum bouncing height of pad 1",
                Response::ContactPressure => "maximum contact pressure of pad 1",
            };
            let lines = by.map_or_else(String::new, |b| format!(", one line per {}", b.symbol()));
            let title = format!(
                "{stem}: {what} against {} ({}){lines}",
                factor.description().to_lowercase(),
                factor.symbol()
            );
            plot_one_factor(
                &path,
                records,
                &OneFactorPlot {
                    x: *factor,
                    by: *by,
                    response,
                    title,
                },
            )
            .map_err(CliError::Study)?;
            written.push(path);
        }
    }
    Ok(written)
}
