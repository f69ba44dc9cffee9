//! Running the built `hdi` binary, for the end-to-end tests.

use std::process::{Command, Output};

/// Runs `hdi` with `args` and waits for it.
pub fn hdi(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hdi"))
        .args(args)
        .output()
        .expect("the hdi binary runs")
}

/// What a run printed on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
