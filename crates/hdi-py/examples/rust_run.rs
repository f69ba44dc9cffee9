//! The Rust side of the overhead measurement of `examples/python/overhead.py`: the
//! adaptive baseline run through the facade (`hdi::run`: validate, build the disk,
//! integrate), timed in-process, `N` times (first argument, default 1). Each line is
//! the wall time \[s\] and z1max \[m\].
//!
//! `cargo run --release --manifest-path crates/hdi-py/Cargo.toml --example rust_run -- 5`

use std::time::Instant;

use hdi::prelude::Policy;

fn main() -> Result<(), hdi::Error> {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let mut params = hdi::baseline();
    params.solver.policy = Policy::Adaptive;
    for _ in 0..n {
        let start = Instant::now();
        let run = hdi::run(&params)?;
        let wall = start.elapsed().as_secs_f64();
        println!("{wall} {:e}", run.summary.z1max);
    }
    Ok(())
}
