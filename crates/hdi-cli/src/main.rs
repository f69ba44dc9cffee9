//! # hdi: the command line of the hdi workspace
//!
//! The edge of the workspace for a user who does not write Rust: parameters in from a
//! TOML config file and `--set KEY=VALUE` overrides, one simulation run, one disk
//! surface or one study out as files other tools read (JSON, CSV, `.npy`) and SVG
//! plots. Everything it computes comes from the facade crate `hdi-sim` (library `hdi`);
//! this binary holds the arguments, the output files, the plots and the progress bars.
//!
//! - Config files, `--set` values and every output file are SI (m, s, kg, N, Pa, J/m²,
//!   rad); CSV column names carry their unit (`gap1_m`, `fz1_N`, `pc1_Pa`). Plots
//!   alone use µs and nm. Pads are numbered 1 to 3 (pad 1 is the trailing pad).
//! - Exit codes: 0 success; 2 bad input (unknown key, wrong type, value out of range,
//!   a run past its budgets of steps, samples or memory, unreadable config or height
//!   file, unwritable output directory, bad arguments); 1 a failure of the run on
//!   valid input or of writing its results. Errors are one line on stderr.
//! - A command's output files appear together or not at all ([`hdi::study::OutputSet`]).

use std::process::ExitCode;

use clap::Parser;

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
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return arguments(&e),
    };
    match cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", error::one_line(&e.to_string()));
            ExitCode::from(e.exit_code())
        }
    }
}

/// Help and version as clap prints them; any other argument error on one line, with
/// exit code 2.
fn arguments(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2))
        }
        _ => {
            let text = e.render().to_string();
            let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
            let mut first = lines.next().unwrap_or("bad arguments").to_owned();
            // "the following required arguments were not provided:" names them below.
            if first.ends_with(':')
                && let Some(next) = lines.next()
            {
                first = format!("{first} {next}");
            }
            let first = first.strip_prefix("error: ").unwrap_or(&first);
            eprintln!(
                "error: {}; see --help",
                error::one_line(first.trim_end_matches('.'))
            );
            ExitCode::from(2)
        }
    }
}
