//! Parameter studies of the tripad slider: designs of runs, resumable parallel
//! sweeps that cannot mix runs of other parameters, and the log-log regression of the
//! paper's Table I (model.md §10–11, paper §VI–VII).
//!
//! A [`Study`] calls a function `f(&RunSpec) -> Result<Vec<f64>, String>` for each run
//! (one value per named response), so any model can stand behind it; [`simulate_run`]
//! with [`paper_responses`] (or responses of your own, [`RunResponse`]) is the one for
//! the slider of `hdi-slider`, and [`slider_study`] gives such a study its identity.
//!
//! - [`Factor`]: the paper's eight factors x1…x8 with names, units, the
//!   baseline and ranges of model.md §10 and the paper's Table I coefficients;
//!   [`Baseline`] the values a run does not set; [`Response`] the paper's y1, y2.
//! - Designs, each a seeded, reproducible `Vec<RunSpec>`, in SI: [`grid`],
//!   [`factorial`], [`latin_hypercube`], or a [`Design`] (from a TOML study config in
//!   display units, feature `config`). Run `i`'s surface seed is
//!   [`run_seed`]`(seed, i)` (SplitMix64).
//! - [`Study`]: the executor, in the manner of argmin's: threads, a [`Shard`], a
//!   [`StudyObserver`] (a progress bar), a [`Sink`] for finished runs ([`StudyDir`]: a
//!   folder with `study.json` and `runs.csv`, appended run by run and locked;
//!   [`MemorySink`]: a vector), resume of a killed study, retry of failed runs.
//! - A study's identity, [`Manifest`]: the parameters its runs share, every run of its
//!   design with the [`Fingerprint`] of its full parameters, its responses. Resume and
//!   [`merge`] compare them, and refuse (naming the keys that differ and their two
//!   values) to join runs made with other parameters; a merge is complete or says so.
//! - [`regress`] / [`fit_power_law`] / [`TableOne`]: least squares on
//!   `ln y = a_0 + Σ a_i ln x_i` for any recorded response, standard errors, R,
//!   normalised coefficients; `regression.json`, `regression.md`.
//! - [`plot_coefficients`] (Fig. 12) and [`plot_one_factor`] (Figs. 8–11), SVG
//!   (feature `plot`).
//!
//! # Quick Start
//!
//! A small study of a known power law `z1max = 5 nm · (σ/1 nm)² (λ*/10)^−1`
//! standing in for the simulation, kept in memory:
//!
//! ```
//! use hdi_study::{Baseline, Factor, Filter, MemorySink, Study, TableOne, grid};
//!
//! let runs = grid(7, Factor::LambdaStar, &[4.0, 10.0, 40.0], Some((Factor::Rms, &[0.5e-9, 1e-9])), 1)?;
//! assert_eq!(runs.len(), 6);
//! let baseline = Baseline::model();
//! let mut sink = MemorySink::default();
//! let summary = Study::new(&runs, baseline, &["z1max", "max_contact_pressure"])
//!     .threads(2)?
//!     .run(&mut sink, |run| {
//!         let sigma = run.value(Factor::Rms, &baseline);
//!         let lambda = run.value(Factor::LambdaStar, &baseline);
//!         Ok(vec![
//!             5e-9 * (sigma / 1e-9).powi(2) * (lambda / 10.0).powi(-1),
//!             4e7 * (sigma / 1e-9).powf(0.1),
//!         ])
//!     })?;
//! assert_eq!((summary.ok, summary.failed), (6, 0));
//! // Runs with z1max ≥ 10 nm are left out (paper §VII): here λ* = 4 at σ = 1 nm.
//! let table = TableOne::fit(&summary.records, &Filter::default())?;
//! let a = table.z1max.coefficient(Factor::Rms).unwrap();
//! assert!((a.value - 2.0).abs() < 1e-9); // exact data: round-off only
//! assert_eq!(table.z1max.excluded.outside_filter, 1);
//! assert_eq!(table.z1max.dropped.len(), 6); // the six factors held at the baseline
//! # Ok::<(), hdi_study::StudyError>(())
//! ```
//!
//! # Conventions
//!
//! - Factor values are SI on plain `f64` everywhere in the API and in
//!   `runs.csv`: σ, h \[m\], V \[m/s\], λ*, ζ \[-\], m \[kg\], F \[N\], γ \[J/m²\];
//!   responses z1max \[m\], contact pressure \[Pa\].
//! - Design configs (TOML) and plots use the display units of model.md §10:
//!   nm, m/s, -, -, mg, mN, mJ/m², nm ([`Factor::display_unit`]).
//! - Regression logarithms are natural; exponents do not depend on the base,
//!   the intercept `a_0` does (and on the SI units).
//! - `runs.csv` columns: `index, seed, fingerprint`, the eight factor names,
//!   `status` (`ok` or `failed`), `error`, the responses (for `hdi study`: `z1max,
//!   max_contact_pressure, contact_fraction, steps, rhs_calls`), `wall_time`
//!   ([`header`]).
//!
//! # References
//!
//! - H. Matsuoka, S. Fukui, T. Kato, "Influence of the meniscus force for contact
//!   recording head dynamics over a randomly undulating disk surface", IEEE Trans.
//!   Magn.: §VI (Figs. 8–11), §VII (eq. 13, Table I, Fig. 12).
//! - The project's specification, `model.md` §10 (baseline and ranges) and §11
//!   (the regression).
//! - G. L. Steele, D. Lea, C. H. Flood, "Fast splittable pseudorandom number
//!   generators", OOPSLA 2014 (SplitMix64).
//! - M. D. McKay, R. J. Beckman, W. J. Conover, "A comparison of three methods for
//!   selecting values of input variables", Technometrics 21 (1979) (Latin
//!   hypercube).

mod analysis;
mod atomic;
mod calibrate;
#[cfg(feature = "config")]
mod config_file;
mod design;
mod error;
mod execute;
mod factor;
mod files;
mod manifest;
mod merge;
#[cfg(feature = "plot")]
mod plot;
mod record;
mod regression;
mod report;
mod response;
mod seed;
mod shard;
mod sink;
mod slider;
#[cfg(feature = "plot")]
mod study_files;
mod table;

pub use analysis::{
    Bootstrap, Interval, PartialResiduals, Point, PointStatistic, Surface, Term, bootstrap,
    fit_points, partial_residuals, points, quantile, samples, surface,
};
pub use calibrate::{Candidate, Dim, Score, Search, best_of};
#[cfg(feature = "config")]
pub use config_file::{
    ArgNames, DESIGN_TABLE, StudyConfig, StudyConfigError, load_study_config, shard_arg,
    threads_arg,
};
pub use design::{Design, MAX_RUNS, RunSpec, factorial, grid, latin_hypercube};
pub use error::StudyError;
pub use execute::{MAX_THREADS_PER_CORE, Study, StudyObserver, StudySummary, max_threads};
pub use factor::{Baseline, Factor};
pub use files::{OutputError, OutputSet};
pub use manifest::{
    Manifest, ManifestRun, STUDY_JSON, json_differences, read_manifest, write_manifest,
};
pub use merge::{Merged, index_ranges, merge};
#[cfg(feature = "plot")]
pub use plot::{OneFactorPlot, plot_coefficients, plot_one_factor, plot_partial_residuals};
pub use record::{Fingerprint, Outputs, RUNS_CSV, RunRecord, header, read_runs, write_runs};
pub use regression::{
    Coefficient, Dropped, Exclusions, Filter, Regression, fit_power_law, regress,
};
pub use report::{Analysis, PerPoint, RegimeFit};
pub use response::Response;
pub use seed::{run_seed, splitmix64};
pub use shard::Shard;
pub use sink::{FolderLock, LOCK_FILE, MemorySink, Sink, StudyDir};
pub use slider::{
    RunResponse, baseline_of, factor_key, factor_value, fingerprint, paper_responses,
    passing_ratio, record_params, run_params, set_factor, share_surface, simulate_run,
    slider_study, study_simulation,
};
#[cfg(feature = "plot")]
pub use study_files::{ANALYSIS_MIN_RUNS, REGRESSION_FILES, StudyFiles, write_study_files};
pub use table::{BOOTSTRAP_RESAMPLES, TableBootstrap, TableOne};

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
