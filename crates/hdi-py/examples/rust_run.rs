//! The Rust side of the measurements of `examples/python/overhead.py`: the adaptive
//! baseline run through the facade (`hdi::run`: validate, build the disk, integrate),
//! timed in-process, `N` times (first argument, default 1), on `T` threads at once
//! (second argument, default 1; each thread runs its own run, seeds 1 to T). Each line
//! is the wall time \[s\] until every thread's run finished, and thread 1's z1max \[m\].
//!
//! `cargo run --release --manifest-path crates/hdi-py/Cargo.toml --example rust_run -- 5 2`

use std::time::Instant;

use hdi::prelude::Policy;

fn main() -> Result<(), hdi::Error> {
    let arg = |i: usize, default: usize| -> usize {
        std::env::args()
            .nth(i)
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let (n, threads) = (arg(1, 1), arg(2, 1).max(1));
    let params: Vec<_> = (1..=threads as u64)
        .map(|seed| {
            let mut p = hdi::baseline();
            p.solver.policy = Policy::Adaptive;
            p.surface.seed = seed;
            p
        })
        .collect();
    for _ in 0..n {
        let start = Instant::now();
        // One run on this thread, as from Python; more on threads of their own.
        let runs = if threads == 1 {
            vec![hdi::run(&params[0])?]
        } else {
            std::thread::scope(|s| {
                let handles: Vec<_> = params
                    .iter()
                    .map(|p| s.spawn(move || hdi::run(p)))
                    .collect();
                handles
                    .into_iter()
                    .map(|h| h.join().expect("a run panicked"))
                    .collect::<Result<Vec<_>, _>>()
            })?
        };
        let wall = start.elapsed().as_secs_f64();
        println!("{wall} {:e}", runs[0].summary.z1max);
    }
    Ok(())
}
