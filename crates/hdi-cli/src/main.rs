//! # hdi: the command line of the hdi workspace
//!
//! The edge of the workspace for a user who does not write Rust: parameters in from a
//! TOML config file and `--set KEY=VALUE` overrides, one simulation run, one disk
//! surface or one study out as files other tools read (JSON, CSV, `.npy`) and SVG
//! plots. Everything it computes comes from the facade crate `hdi`; this binary holds
//! the arguments, the output files, the plots and the progress bars.
//!
//! - Config files, `--set` values and every output file are SI (m, s, kg, N, Pa, J/m²,
//!   rad); CSV column names carry their unit (`gap1_m`, `fz1_N`, `pc1_Pa`). Plots
//!   alone use µs and nm. Pads are numbered 1 to 3 (pad 1 is the trailing pad).
//! - Exit codes: 0 success; 2 bad input (unknown key, wrong type, value out of range,
//!   unreadable config or height file, unwritable output directory); 1 a failure of
//!   the run or of writing its results. Errors are one line on stderr.

use std::process::ExitCode;

use clap::Parser;

mod atomic;
mod calibrate;
mod cli;
mod error;
mod plot;
mod progress;
mod simulate;
mod study;
mod surface;
mod trajectory;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
