//! The error-controlled policy against the paper's fixed steps (issue 9): the same
//! z1max, the same regime sequence of pad 1, and far less work, on the three Fig. 7
//! cases and one sinusoidal case.
//!
//! Runs of 0.2 ms with statistics over the last 0.1 ms keep the paper-policy
//! references to a few seconds each; both policies start from the same state, so the
//! comparison does not need the settling of model.md §9.

use hdi_slider::{Params, Policy, Regime, Run, Simulation, SurfaceKind};

fn run(mut p: Params, policy: Policy) -> Run {
    p.solver.duration = 0.2e-3;
    p.solver.settle_time = 0.1e-3;
    p.solver.policy = policy;
    Simulation::new(p).unwrap().run().unwrap()
}

/// Pad 1's regimes, in order, over the whole run.
fn pad1_sequence(r: &Run) -> Vec<Regime> {
    r.regime_changes
        .iter()
        .filter(|t| t.pad.number() == 1)
        .map(|t| t.to)
        .collect()
}

fn compare(name: &str, p: Params) {
    let paper = run(p.clone(), Policy::Paper);
    let adaptive = run(p, Policy::Adaptive);
    let (zp, za) = (paper.summary.z1max, adaptive.summary.z1max);
    // Issue 9: within 1 % or 0.01 nm, whichever is larger.
    let tol = (0.01 * zp.abs()).max(0.01e-9);
    assert!(
        (za - zp).abs() <= tol,
        "{name}: z1max paper {zp:e}, adaptive {za:e}"
    );
    assert_eq!(
        pad1_sequence(&paper),
        pad1_sequence(&adaptive),
        "{name}: pad 1's regimes"
    );
    let (wp, wa) = (
        paper.summary.work.rhs_calls,
        adaptive.summary.work.rhs_calls,
    );
    assert!(
        wp >= 50 * wa,
        "{name}: {wp} right-hand sides (paper) against {wa} (adaptive)"
    );
}

fn random(lambda_star: f64) -> Params {
    let mut p = Params::paper_baseline();
    p.surface.lambda_star = lambda_star;
    p
}

#[test]
fn fig7_long_correlation() {
    compare("λ* = 80", random(80.0));
}

#[test]
fn fig7_baseline_correlation() {
    compare("λ* = 10", random(10.0));
}

#[test]
fn fig7_short_correlation() {
    compare("λ* = 4", random(4.0));
}

#[test]
fn sinusoidal_disk() {
    // 3 nm waves of 60 µm: pad 1 leaves the film and jumps on every wave, and the
    // motion is chaotic (the paper's §VI-B): a loose tolerance lets the trajectories
    // part after some 60 µs; the default rtol = 1e-11 follows the paper's steps.
    let mut p = Params::paper_baseline();
    p.surface.kind = SurfaceKind::Sinusoidal;
    p.surface.amplitude = 3e-9;
    p.surface.wavelength = 60e-6;
    compare("sinusoid", p);
}
