//! # hdi-slider: the tripad contact slider over a disk
//!
//! The model of Matsuoka, Fukui & Kato's §II: a three-degree-of-freedom slider
//! (bounce z, pitch θ, roll φ) on three spherical pads, pressed onto a moving disk by
//! its suspension, each pad flying, diving into the lubricant, contacting the disk or
//! jumping with its meniscus bridge stretched (model.md §1–3, §9). It joins the disk
//! of [`hdi_surface`], the pad laws of [`hdi_forces`], the Hertz stiffness of
//! [`hdi_hertz`] and the Runge–Kutta–Gill stepper of [`hdi_ode`] into one run.
//!
//! It is not a general multibody code: the kinematics are linear in the angles (they
//! stay near 1e-6 rad), as the paper's equations (2)–(3) are.
//!
//! ## Quick start
//!
//! ```
//! use hdi_slider::{Params, SurfaceKind, simulate};
//!
//! let mut p = Params::paper_baseline();
//! p.surface.kind = SurfaceKind::Sinusoidal; // 1 nm, 100 µm waves
//! p.solver.duration = 20e-6;                // a short run for the doctest
//! p.solver.settle_time = 10e-6;
//! let run = simulate(&p)?;
//! println!("z1max = {:.3} nm", run.summary.z1max * 1e9);
//! assert!(run.summary.z1max.is_finite());
//! # Ok::<(), hdi_slider::SliderError>(())
//! ```
//!
//! ## Main items
//! - [`Params`] and its groups, [`Params::paper_baseline`], [`Params::validate`].
//! - [`Simulation`] (validated parameters and their disk), [`simulate`], [`Run`],
//!   [`Summary`], [`Trajectory`], and the [`Observer`] hook.
//! - Any disk: [`Disk`] is a grid, an analytic field, or any
//!   [`HeightField`](hdi_surface::HeightField) of the caller's ([`Disk::Custom`]), run
//!   by [`Simulation::with_disk`]; a simulation shares its disk (an `Arc`), and it and
//!   its [`Run`] are `Send + Sync`.
//! - The statics: [`pad_contacts`], [`rigid_contact_forces`], [`equilibrium`]; the
//!   linearised modes: [`Linearised`].
//! - The equations of motion as an [`hdi_ode::System`]: [`Tripad`].
//!
//! ## Conventions
//! - SI units on plain `f64` everywhere: m, s, kg, N, Pa, J/m², rad.
//! - Body frame at the CG: `x` toward the leading edge, `y` across, `z` up. The disk
//!   moves from the leading edge to the trailing edge: the disk point under body
//!   coordinate x at time t is X = x + V t (Y = y + U t).
//! - θ > 0 lifts the leading edge, φ > 0 lifts the +y side. Pad i's height is
//!   z_p = z + x_i θ + y_i φ, its gap g_i = z_p − s(x_i + V t, y_i + U t).
//! - Pad 1 is the trailing pad (the head); pads 2 and 3 lead.
//! - Equations of motion (model.md §3, the paper's eqs. (1)–(3) with the signs fixed by
//!   virtual work): m z̈ + c_s ż + k_s z = −F + Σ F_zi,
//!   I_θ θ̈ + c_θ θ̇ + k_θ θ = Σ (x_i F_zi + e F_xi),
//!   I_φ φ̈ + c_φ φ̇ + k_φ φ = Σ (y_i F_zi + e F_yi).
//! - The paper's inertias m a³/3 and m c³/3 have the wrong units; the defaults are
//!   m a²/3 and m c²/3.
//!
//! ## References
//! - H. Matsuoka, S. Fukui, T. Kato, "Influence of the meniscus force for contact
//!   recording head dynamics over a randomly undulating disk surface", IEEE Trans.
//!   Magn.: §II (eqs. 1–4), §IV (eq. 10), §V (the integration and initial state).
//! - The project's `model.md`, which settles what the paper leaves open.

mod budget;
#[cfg(feature = "config")]
pub mod config;
mod disk;
mod disk_stats;
mod error;
mod limits;
mod modal;
mod model;
mod params;
mod policy;
mod report;
mod run;
mod sampler;
mod statics;
mod summary;
mod window;

pub use budget::{
    BYTES_PER_SAMPLE, FALLBACK_MEMORY, GRID_BYTES_PER_NODE, MemoryBudget, MemoryEstimate,
    MemoryPart, RANDOM_BYTES_PER_NODE, available_memory, run_memory, surface_memory,
};
pub use disk::{
    Disk, MAX_GRID_NODES, build_disk, build_disk_with, disk_grid, grid_size, smooth_size,
};
pub use disk_stats::{
    AcfRow, DiskStats, Grid, Measured, Target, disk_stats, report_lags, target_acf,
};
pub use error::{MAX_ECHO, MAX_MESSAGE, SliderError, cut, format_bytes, format_float, one_line};
pub use limits::{
    MAX_FILLING_ANGLE, MAX_FRICTION, MAX_GRID_SLOPE, MAX_HEIGHT, MAX_HERTZ_RATIO, MAX_SLOPE,
    MAX_SPEED, STEPS_PER_PERIOD, check_grid,
};
pub use modal::{Linearised, Mode, ModeKind};
pub use model::{EVENT_NAMES, EVENTS_PER_PAD, PadKinematics, State, Tripad};
pub use params::{
    Acf, ContactModel, ContactParams, DEFAULT_MAX_SAMPLES, DEFAULT_MAX_STEPS, DiskParams,
    Interpolation, Locator, LubricantParams, Pad, Params, Policy, RuptureCriterion, SliderParams,
    SolverParams, Start, SurfaceKind, SurfaceParams, SuspensionParams, Tilt,
};
pub use report::{Column, PAD_COLUMNS, PadReport, RegimeFractions, RunReport, STATE_COLUMNS};
pub use run::{Observer, Run, Simulation, initial_state, simulate};
pub use statics::{
    Equilibrium, PadContact, equilibrium, hertz, load_shares, meniscus_force, pad_contacts,
    rigid_contact_forces,
};
pub use summary::{
    EventCounts, PadId, PadSummary, REGIMES, RegimeChange, Summary, Trajectory, Work, regime_index,
    regime_name,
};

/// The work arrays of random-surface generation, from [`hdi_surface`]: kept by a thread
/// across runs ([`Simulation::new_with`], [`build_disk_with`]).
pub use hdi_surface::MovingAverageWorkspace;

/// The regimes of a pad and the transitions between them, from [`hdi_forces`].
pub use hdi_forces::{Regime, Transition};

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
