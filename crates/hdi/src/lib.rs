//! # hdi: tripad contact recording heads over random disks
//!
//! The one crate to depend on. It re-exports the workspace's crates under short names
//! and offers the few calls a user wants first: take the paper's baseline, change a
//! field, run, read the summary.
//!
//! | module | crate | for |
//! |---|---|---|
//! | [`surface`] | `hdi-surface` | disk height fields, random surfaces, C¹ sampling, statistics |
//! | [`hertz`] | `hdi-hertz` | sphere-on-flat Hertz contact |
//! | [`forces`] | `hdi-forces` | pad regimes, the meniscus bridge, force laws |
//! | [`ode`] | `hdi-ode` | Runge–Kutta–Gill with event location |
//! | [`slider`] | `hdi-slider` | the tripad model and one run |
//! | [`study`] | `hdi-study` | designs of runs, parallel resumable sweeps, Table I's regression |
//! | [`config`] | `hdi-slider` (feature `config`) | config files: dotted keys, TOML, `hdi params` |
//!
//! ## Quick start
//!
//! ```
//! use hdi::prelude::*;
//!
//! // The paper's baseline (model.md §10), on a random disk with λ* = 10 ...
//! let mut params = hdi::baseline();
//! params.surface.rms = 1.5e-9;               // σ = 1.5 nm [m]
//! params.solver.policy = Policy::Adaptive;    // error-controlled steps
//! params.solver.duration = 50e-6;             // a short run for the doctest [s]
//! params.solver.settle_time = 25e-6;          // statistics after 25 µs [s]
//!
//! let run = hdi::run(&params)?;
//! let s = &run.summary;
//! println!(
//!     "z1max = {:.3} nm, max contact pressure = {:.1} MPa, pad 1 in contact {:.0} % of the time",
//!     s.z1max * 1e9,
//!     s.max_contact_pressure * 1e-6,
//!     100.0 * s.pads[0].regime_fractions[regime_index(Regime::Contacting)],
//! );
//! # assert!(s.z1max.is_finite());
//! # Ok::<(), hdi::Error>(())
//! ```
//!
//! ## Features
//! - `config`: config files ([`config`]: TOML over the baseline, errors that name the
//!   key and its line) and study configs (`Design::from_toml_str`).
//! - `plot`: the SVG plots of a study (`hdi::study::plot_coefficients`, …).
//!
//! None is on by default: the default build carries no config format and no plotting.
//! The parameters, summaries, designs and records are always serde types: a study's
//! identity is its runs' parameters serialised.
//!
//! ## Conventions
//! SI units on plain `f64` everywhere (m, s, kg, N, Pa, J/m², rad); conversions to nm,
//! mN or mJ/m² happen only in the command line and the plots. Frames, signs and the
//! equations of motion are those of [`slider`] (model.md §1–3). Pads are named by their
//! number 1 to 3 (pad 1 is the trailing pad, the head: [`slider::PadId`]) in every
//! error and output; arrays of the three pads are indexed 0 to 2 in that order.
//! Randomness is seeded: `params.surface.seed` gives the same disk, bit for bit, on
//! every machine and thread count.
//!
//! ## Threads
//! The parameter sets, a [`Simulation`] (parameters and disk), a finished [`Run`] with its
//! [`Summary`] and [`Trajectory`], the surfaces, force laws and steppers, the slider's
//! equations of motion [`slider::Tripad`], the designs, records and regressions of a
//! study, and [`Error`] are all `Send + Sync`: build once, share across threads, run on
//! many. `tests/facade.rs` asserts all of these.
//!
//! ## References
//! H. Matsuoka, S. Fukui, T. Kato, "Influence of the meniscus force for contact
//! recording head dynamics over a randomly undulating disk surface", IEEE Trans. Magn.

pub use hdi_forces as forces;
pub use hdi_hertz as hertz;
pub use hdi_ode as ode;
pub use hdi_slider as slider;
pub use hdi_study as study;
pub use hdi_surface as surface;

/// Config files of a run (feature `config`): [`hdi_slider::config`].
#[cfg(feature = "config")]
pub use hdi_slider::config;

pub use hdi_slider::{Params, Run, Simulation, Summary, Trajectory};

/// The names most programs need: parameters and their enums, running, results.
pub mod prelude {
    pub use hdi_slider::{
        Acf, ContactModel, Interpolation, Locator, Observer, PadId, Params, Policy, Regime,
        RegimeChange, Run, RuptureCriterion, Simulation, Start, Summary, SurfaceKind, Tilt,
        Trajectory, Transition, regime_index, regime_name,
    };
    pub use hdi_study::{Design, Factor, Response, RunSpec, Shard, TableOne};
}

/// Any error of the hdi crates.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// From the slider model or a run.
    #[error(transparent)]
    Slider(#[from] hdi_slider::SliderError),
    /// From the disk surface.
    #[error(transparent)]
    Surface(#[from] hdi_surface::SurfaceError),
    /// From the Hertz laws.
    #[error(transparent)]
    Hertz(#[from] hdi_hertz::HertzError),
    /// From the pad force laws.
    #[error(transparent)]
    Forces(#[from] hdi_forces::ForcesError),
    /// From the integrator.
    #[error(transparent)]
    Ode(#[from] hdi_ode::OdeError),
    /// From a study: its design, its files, its regression.
    #[error(transparent)]
    Study(#[from] hdi_study::StudyError),
    /// From a config file or a `KEY=VALUE` override (feature `config`).
    #[cfg(feature = "config")]
    #[error(transparent)]
    Config(#[from] hdi_slider::config::ConfigError),
}

/// The paper's baseline parameters (model.md §10): [`Params::paper_baseline`].
#[must_use]
pub fn baseline() -> Params {
    Params::paper_baseline()
}

/// Validates `params`, builds their disk and runs one simulation.
///
/// # Errors
/// [`Error::Slider`] naming a bad parameter, or saying why the run stopped.
pub fn run(params: &Params) -> Result<Run, Error> {
    Ok(hdi_slider::simulate(params)?)
}

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
