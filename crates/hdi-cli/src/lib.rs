//! # hdi-cli: the `hdi` command
//!
//! The edge of the workspace for a user who does not write Rust: parameters in from a
//! TOML config file and `--set KEY=VALUE` overrides, one simulation run (or one disk
//! surface) out as files other tools read — JSON, CSV, `.npy` — and SVG plots.
//! The binary is `hdi` (`src/main.rs`); this library holds its parts so that they can
//! be tested and reused (a `study` subcommand is one more variant of [`Command`]).
//!
//! It is not a library of the model: that is `hdi-slider`; nothing here computes
//! physics.
//!
//! ## Quick start
//!
//! ```
//! use hdi_cli::{load, params_toml};
//!
//! // The baseline with two keys changed, as `hdi simulate --set ...` would take it.
//! let sets = ["surface.rms=1.5e-9".to_owned(), "solver.policy=adaptive".to_owned()];
//! let p = load(None, &sets)?;
//! assert_eq!(p.surface.rms, 1.5e-9);
//!
//! // The commented TOML that `hdi params` prints reads back the same.
//! let text = params_toml(&p);
//! assert!(text.contains("rms = 1.5e-9"));
//! # Ok::<(), hdi_cli::CliError>(())
//! ```
//!
//! ## Main items
//! - [`Cli`], [`Command`], [`run`]: the command line and its dispatch.
//! - [`load`]: baseline ← config file ← `--set`, validated, errors naming key and line.
//! - [`KEYS`], [`params_toml`]: the one table of keys with their comments.
//! - [`simulate()`], [`surface()`]: the work of the two subcommands.
//! - [`write_atomic`]: every output file appears whole or not at all.
//!
//! ## Conventions
//! - Config files, `--set` values and every output file are SI (m, s, kg, N, Pa,
//!   J/m², rad); CSV column names carry their unit (`gap1_m`, `fz1_N`, `pc1_Pa`).
//!   Plots alone use µs and nm.
//! - Pad 1 is the trailing pad (the head); pads 2 and 3 lead (as in `hdi-slider`).
//! - Exit codes: 0 success; 2 bad input (unknown key, wrong type, value out of range,
//!   unreadable config or height file, unwritable output directory); 1 a failure of
//!   the run or of writing its results. Errors are one line on stderr.
//!
//! ## References
//! - H. Matsuoka, S. Fukui, T. Kato, IEEE Trans. Magn.: Fig. 7 (the bouncing height
//!   of pad 1 against time, which `trajectory.svg` draws).
//! - The project's `model.md` §9 (the outputs of a run) and §10 (the baseline).

// The command's help texts come from these doc comments (clap), where an escaped bracket
// would print as typed.
#![allow(rustdoc::broken_intra_doc_links)]

mod atomic;
mod cli;
mod config;
mod error;
mod keys;
pub mod plot;
mod progress;
mod simulate;
mod study;
mod summary;
mod surface;
mod surface_stats;
mod trajectory;

pub use atomic::{prepare_dir, temp_in, write_atomic};
pub use cli::{Cli, Command, ParamArgs, ParamsArgs, SimulateArgs, SurfaceArgs, run};
pub use config::load;
pub use error::{CliError, Origin};
pub use keys::{KEYS, Key, SECTIONS, format_float, params_toml};
pub use progress::Progress;
pub use simulate::{SIMULATE_FILES, simulate};
pub use summary::{PadFile, RegimeFractions, SummaryFile};
pub use surface::{SURFACE_FILES, surface};
pub use surface_stats::{
    AcfRow, Grid, Measured, SurfaceStats, Target, disk_grid, surface_stats, target_acf,
};
pub use trajectory::{PAD_COLUMNS, STATE_COLUMNS, header, write_csv};
