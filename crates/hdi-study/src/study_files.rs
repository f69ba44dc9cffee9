//! The files a complete study folder gets besides `study.json` and `runs.csv`: the
//! regression (Table I), its analysis and the plots, written as one set. `hdi study`,
//! `hdi study merge` and the Python package's `hdi.study` all write them here.

use std::path::{Path, PathBuf};

use hdi_slider::Params;

use crate::{
    Analysis, BOOTSTRAP_RESAMPLES, Design, Factor, Filter, OneFactorPlot, OutputSet, Response,
    RunRecord, StudyError, TableOne, partial_residuals, plot_coefficients, plot_one_factor,
    plot_partial_residuals, samples,
};

/// The regression's files, in the order they are written: `regression.json`,
/// `regression.md` and `coefficients.svg` whenever a regression can be fitted, and
/// `analysis.json`, `analysis.md` and `residuals.svg` when the study is large enough
/// too ([`ANALYSIS_MIN_RUNS`]).
pub const REGRESSION_FILES: [&str; 6] = [
    "regression.json",
    "regression.md",
    "coefficients.svg",
    "analysis.json",
    "analysis.md",
    "residuals.svg",
];

/// The fewest runs for which the analysis (`analysis.*`, `residuals.svg`) is written:
/// its second-order surface has 45 terms in the logarithms of the eight factors.
pub const ANALYSIS_MIN_RUNS: usize = 64;

/// What [`write_study_files`] wrote, and what it could not and why.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct StudyFiles {
    /// The files now in the folder, in the order written.
    pub written: Vec<PathBuf>,
    /// One line for each output that could not be made (no regression for a design
    /// that varies too little, a plot with nothing to draw), for the caller to show.
    pub notes: Vec<String>,
}

/// Writes the regression, the analysis and the plots of a study's `records` into
/// `out`, as a set ([`OutputSet`]): each is drawn in full before any is moved into
/// place, and the regression files of an earlier set that this one cannot replace (no
/// regression can be fitted now) are removed, so that the folder never holds outputs
/// of other rows.
///
/// - `regression.json`, `regression.md`, `coefficients.svg` (the paper's Table I and
///   Fig. 12), with bootstrap intervals seeded by the design's seed;
/// - `analysis.json`, `analysis.md`, `residuals.svg` for a design that varies two
///   factors or more over [`ANALYSIS_MIN_RUNS`] runs or more;
/// - for a one-factor design ([`Design::Grid`]), `<stem>.svg` (z1max) and
///   `<stem>_pressure.svg` (Figs. 8–11).
///
/// `design_runs` is the design's size: more than the records for a partial merge,
/// which the titles then say. `base` is the study's parameters (the analysis reads the
/// slider's frequencies from it).
///
/// # Errors
/// [`StudyError::Output`] when the folder or a file cannot be written,
/// [`StudyError::Plot`] when a plot cannot be drawn for another reason than having
/// nothing to draw.
pub fn write_study_files(
    records: &[RunRecord],
    design_runs: usize,
    design: Option<&Design>,
    base: &Params,
    stem: &str,
    out: &Path,
) -> Result<StudyFiles, StudyError> {
    let mut set = OutputSet::new(out)?;
    let mut names: Vec<String> = Vec::new();
    let mut stale: Vec<String> = Vec::new();
    let mut notes = Vec::new();
    // A one-factor design holds six factors constant: the regression drops them and
    // says so; a design with fewer usable runs than unknowns has no regression.
    let seed = design.map_or(0, Design::seed);
    match TableOne::fit(records, &Filter::default())
        .and_then(|t| t.with_bootstrap(records, BOOTSTRAP_RESAMPLES, seed))
    {
        Ok(mut table) => {
            table.design_runs = design_runs;
            set.write("regression.json", |w| {
                w.write_all(table.to_json().as_bytes())
            })?;
            set.write("regression.md", |w| {
                w.write_all(table.to_markdown().as_bytes())
            })?;
            set.write_path("coefficients.svg", |p| plot_coefficients(p, &table))?;
            names.extend(REGRESSION_FILES[..3].iter().map(|s| (*s).to_owned()));
            let varied = design.map_or(Factor::ALL.len(), |d| d.varied().len());
            if varied >= 2 && records.len() >= ANALYSIS_MIN_RUNS {
                let analysis = Analysis::of(records, base, &Filter::default());
                set.write("analysis.json", |w| {
                    w.write_all(analysis.to_json().as_bytes())
                })?;
                set.write("analysis.md", |w| {
                    w.write_all(analysis.to_markdown().as_bytes())
                })?;
                let z = samples(records, Response::Z1max.name(), &Filter::default());
                let fit = &table.z1max;
                let title = format!(
                    "Partial residuals of the power-law fit of z1max ({} runs): where a band bends, the power law does",
                    fit.n
                );
                set.write_path("residuals.svg", |p| {
                    plot_partial_residuals(p, &title, &partial_residuals(fit, &z))
                })?;
                names.extend(REGRESSION_FILES[3..].iter().map(|s| (*s).to_owned()));
            }
        }
        Err(e) => notes.push(format!("no regression: {e}")),
    }
    if let Some(Design::Grid { factor, by, .. }) = design {
        for (response, suffix) in [
            (Response::Z1max, ""),
            (Response::ContactPressure, "_pressure"),
        ] {
            let name = format!("{stem}{suffix}.svg");
            let what = match response {
                Response::Z1max => "maximum bouncing height of pad 1",
                Response::ContactPressure => "maximum contact pressure of pad 1",
            };
            let lines = by.map_or_else(String::new, |b| format!(", one line per {}", b.symbol()));
            let partial = if records.len() < design_runs {
                format!(" ({} of {} runs)", records.len(), design_runs)
            } else {
                String::new()
            };
            let title = format!(
                "{stem}: {what} against {} ({}){lines}{partial}",
                factor.description().to_lowercase(),
                factor.symbol()
            );
            let spec = OneFactorPlot {
                x: *factor,
                by: *by,
                response,
                title,
            };
            let mut skipped = None;
            set.write_path(&name, |p| match plot_one_factor(p, records, &spec) {
                // Every run failed: nothing to draw; an empty file stands in, removed below.
                Err(StudyError::Plot { message, .. }) => {
                    skipped = Some(message);
                    std::fs::write(p, b"").map_err(|e| StudyError::io(p, e))
                }
                other => other,
            })?;
            match skipped {
                None => names.push(name),
                Some(message) => {
                    notes.push(format!("no {name}: {message}"));
                    stale.push(name);
                }
            }
        }
    }
    // Everything is drawn: now move the set into place, and drop what it replaces
    // without a new version (and the stand-ins of figures that could not be drawn).
    set.commit()?;
    for name in REGRESSION_FILES
        .iter()
        .map(|s| (*s).to_owned())
        .chain(stale)
    {
        if !names.contains(&name) {
            let _ = std::fs::remove_file(out.join(&name));
        }
    }
    Ok(StudyFiles {
        written: names.iter().map(|n| out.join(n)).collect(),
        notes,
    })
}
