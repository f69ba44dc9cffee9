//! The memory estimates of `budget.rs` against what building a disk really takes
//! (issue 16): the peak resident memory of this process (`VmHWM`, Linux) while a random
//! disk is generated and measured, against `surface_memory` and `run_memory`. One test
//! in its own binary, so that no other test allocates meanwhile.

use hdi_slider::{
    Params, RANDOM_BYTES_PER_NODE, disk_grid, disk_stats, run_memory, surface_memory,
};

/// A field of `/proc/self/status` in bytes.
#[cfg(target_os = "linux")]
fn status(field: &str) -> u64 {
    let text = std::fs::read_to_string("/proc/self/status").unwrap();
    let line = text.lines().find(|l| l.starts_with(field)).unwrap();
    let kib: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    kib * 1024
}

#[test]
#[cfg(target_os = "linux")]
fn the_estimates_cover_the_peak_of_building_a_disk_and_are_not_far_above_it() {
    // A 2000 x 1200 random grid (2.4 M nodes, 48 MB at 20 B a node): large enough that
    // the test binary's own few MB do not count, small enough for a test.
    let mut p = Params::paper_baseline();
    p.surface.nx = Some(2000);
    p.surface.ny = Some(1200);
    p.solver.duration = 1e-5;
    p.solver.settle_time = 0.0;
    let nodes = 2000 * 1200;
    let estimate = surface_memory(&p).unwrap().total();
    assert_eq!(estimate, nodes * RANDOM_BYTES_PER_NODE);
    let run = run_memory(&p).unwrap();
    assert_eq!(run.parts[0].bytes, estimate);

    let before = status("VmHWM:");
    let (grid, note) = disk_grid(&p).unwrap();
    let stats = disk_stats(&p, &grid, note);
    let peak = status("VmHWM:") - before;
    assert_eq!(stats.grid.nx, 2000);
    // The estimate covers the generation and the statistics (each its work arrays and
    // the grid), and is within 1.5 times the measured peak: an honest upper estimate,
    // not a guess off by orders. (Pages of a freed array that the allocator keeps count
    // once, as the next array reuses them.)
    assert!(
        estimate >= peak,
        "estimated {estimate} B, measured peak {peak} B"
    );
    assert!(
        estimate * 2 <= peak * 3,
        "estimated {estimate} B, measured peak only {peak} B"
    );
}
