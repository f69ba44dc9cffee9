//! The paper's three cases of Fig. 7 (λ* = 80, 10, 4, the rest at the baseline), each
//! over five surface seeds (issue 6; model.md §12).
//!
//! A maximum over 5 mm of track scatters several-fold from seed to seed, so the test
//! compares medians and bounds, not single runs. The runs use the adaptive policy,
//! which `tests/policy.rs` holds to the paper's fixed steps; the figures are in
//! `docs/reproduction.md`.

use hdi_slider::{Params, Policy, Simulation};

/// z1max \[m\] of the baseline with the given λ* and seed, over the full 0.8 ms run.
fn z1max(lambda_star: f64, seed: u64) -> f64 {
    let mut p = Params::paper_baseline();
    p.surface.lambda_star = lambda_star;
    p.surface.seed = seed;
    p.solver.policy = Policy::Adaptive;
    Simulation::new(p).unwrap().run().unwrap().summary.z1max
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

const SEEDS: [u64; 5] = [1, 2, 3, 4, 5];

#[test]
fn long_correlation_keeps_pad_one_in_the_film_and_short_makes_it_bounce() {
    let h = Params::paper_baseline().lubricant.thickness;
    let long: Vec<f64> = SEEDS.iter().map(|&s| z1max(80.0, s)).collect();
    let mid: Vec<f64> = SEEDS.iter().map(|&s| z1max(10.0, s)).collect();
    // λ* = 80: the paper's pad 1 never leaves the disk (−0.0135 nm); ours may lift
    // into the lubricant film but never out of it, on every seed.
    for (s, z) in SEEDS.iter().zip(&long) {
        assert!(*z <= h, "λ* = 80, seed {s}: z1max = {z:e} m > h");
    }
    // λ* = 10: it bounces higher (the paper: 4.60 nm), in the median over seeds.
    assert!(
        median(mid.clone()) > median(long.clone()),
        "λ* = 10 {mid:?} against λ* = 80 {long:?}"
    );
    // And it leaves the film on at least one seed (a bounce, not a dip).
    assert!(
        mid.iter().any(|&z| z > h),
        "λ* = 10 never left the film: {mid:?}"
    );
}

#[test]
fn every_case_is_finite_and_physical() {
    // λ* = 4 (the paper: 22.7 nm). Whatever its size, a run must end with a finite
    // maximum above the deepest static indentation (−4.6 nm at baseline) and below
    // the bridge's rupture distance plus the film (the pad would fly free past it).
    for &s in &SEEDS {
        let z = z1max(4.0, s);
        assert!(z.is_finite() && z > -5e-9 && z < 433e-9, "seed {s}: {z:e}");
    }
}
