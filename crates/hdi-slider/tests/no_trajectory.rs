//! A run that keeps no trajectory (`Simulation::keep_trajectory(false)`, as a study
//! runs) is the same run: summary, regime changes and work counters bit for bit.

use hdi_slider::{Params, Policy, Simulation};

fn compare(policy: Policy) {
    // The baseline random disk over 0.1 ms (its steps cross contact, flight and the
    // events between them), statistics over the last half.
    let mut p = Params::paper_baseline();
    p.solver.policy = policy;
    p.solver.duration = 0.1e-3;
    p.solver.settle_time = 0.05e-3;
    let with = Simulation::new(p).unwrap();
    let without = with.clone().keep_trajectory(false);
    let (a, b) = (with.run().unwrap(), without.run().unwrap());
    // `Summary` holds no time of the wall clock: == is every field, and f64 == is
    // exact (the maxima are finite; a NaN would fail the comparison, not pass it).
    assert_eq!(a.summary, b.summary);
    assert_eq!(a.summary.z1max.to_bits(), b.summary.z1max.to_bits());
    assert_eq!(a.regime_changes, b.regime_changes);
    assert!(!a.regime_changes.is_empty(), "the case switches regimes");
    assert_eq!(a.trajectory.t.len(), 10_001);
    assert!(b.trajectory.t.is_empty());
    assert!(b.trajectory.gap.iter().all(Vec::is_empty));
}

#[test]
fn without_its_trajectory_an_adaptive_run_is_the_same_run() {
    compare(Policy::Adaptive);
}

#[test]
fn without_its_trajectory_a_paper_policy_run_is_the_same_run() {
    compare(Policy::Paper);
}
