//! Parameter studies of the tripad slider: designs of runs, resumable parallel
//! sweeps, and the log-log regression of the paper's Table I (model.md §10–11,
//! paper §VI–VII).
//!
//! A study calls a function `f(&RunSpec) -> Result<Outcome, String>` for each
//! run, so any model can stand behind it; [`simulate_run`] is the one for the
//! slider of `hdi-slider` (a [`RunSpec`]'s factors set on its `Params` by
//! [`set_factor`], its seed on the surface).
//!
//! - [`Factor`]: the paper's eight factors x1…x8 with names, units, the
//!   baseline and ranges of model.md §10 and the paper's Table I coefficients;
//!   [`Baseline`] the values a run does not set; [`Response`] y1, y2.
//! - Designs, each a seeded, reproducible `Vec<RunSpec>`: [`grid`],
//!   [`factorial`], [`latin_hypercube`], or a [`Design`] read from TOML.
//!   Run `i`'s surface seed is [`run_seed`]`(seed, i)` (SplitMix64).
//! - [`run_study`]: runs a [`Shard`] of a design in parallel (`rayon`),
//!   appends each run to `runs.csv` as it finishes, resumes a killed study;
//!   [`merge`] joins shards. Failed runs are recorded with their error.
//! - [`regress`] / [`fit_power_law`] / [`TableOne`]: least squares on
//!   `ln y = a_0 + Σ a_i ln x_i`, standard errors, R, normalised coefficients;
//!   `regression.json`, `regression.md`.
//! - [`plot_coefficients`] (Fig. 12) and [`plot_one_factor`] (Figs. 8–11), SVG.
//!
//! # Quick Start
//!
//! A small study of a known power law `z1max = 5 nm · (σ/1 nm)² (λ*/10)^−1`
//! standing in for the simulation:
//!
//! ```
//! use hdi_study::{Baseline, Factor, Filter, Outcome, Response, Shard, TableOne, grid, run_study};
//!
//! let runs = grid(7, Factor::LambdaStar, &[4.0, 10.0, 40.0], Some((Factor::Rms, &[0.5e-9, 1e-9])), 1)?;
//! assert_eq!(runs.len(), 6);
//! let baseline = Baseline::model();
//! let dir = tempfile::tempdir().unwrap();
//! let summary = run_study(&runs, dir.path(), Shard::ALL, Some(2), &(), &baseline, |run| {
//!     let sigma = run.value(Factor::Rms, &baseline);
//!     let lambda = run.value(Factor::LambdaStar, &baseline);
//!     Ok(Outcome {
//!         z1max: 5e-9 * (sigma / 1e-9).powi(2) * (lambda / 10.0).powi(-1),
//!         max_contact_pressure: 4e7 * (sigma / 1e-9).powf(0.1),
//!         contact_fraction: 0.5,
//!         steps: 1,
//!         rhs_calls: 4,
//!     })
//! })?;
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
//! - `runs.csv` columns: `index, seed`, the eight factor names, `status`
//!   (`ok` or `failed`), `error`, `z1max, max_contact_pressure,
//!   contact_fraction, steps, rhs_calls, wall_time` ([`header`]).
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

mod atomic;
mod design;
mod error;
mod execute;
mod factor;
#[cfg(feature = "plot")]
mod plot;
mod record;
mod regression;
mod response;
mod seed;
mod shard;
mod slider;
mod table;

pub use design::{Design, RunSpec, factorial, grid, latin_hypercube};
pub use error::StudyError;
pub use execute::{StudyObserver, StudySummary, run_study};
pub use factor::{Baseline, Factor};
#[cfg(feature = "plot")]
pub use plot::{OneFactorPlot, plot_coefficients, plot_one_factor};
pub use record::{
    Outcome, RUNS_CSV, RunRecord, forget_failed, header, merge, read_runs, write_runs,
};
pub use regression::{
    Coefficient, Dropped, Exclusions, Filter, Regression, fit_power_law, regress,
};
pub use response::Response;
pub use seed::{run_seed, splitmix64};
pub use shard::Shard;
pub use slider::{baseline_of, factor_value, run_params, set_factor, simulate_run};
pub use table::TableOne;

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
