//! The paper's fixed steps converge: on a sinusoidal disk, z1max settles as the three
//! steps shrink together, and the paper's own steps are within a stated tolerance of a
//! run with steps ten times finer (issue 6).

use hdi_slider::{Params, Policy, Simulation, SurfaceKind};

/// z1max \[m\] with the paper's three steps (1e-9, 1e-10, 2e-12 s) scaled by `scale`.
fn z1max(scale: f64) -> f64 {
    let mut p = Params::paper_baseline();
    // 1.2 nm waves of 100 µm at 10 m/s (100 kHz, between the pitch and bounce modes):
    // pad 1 leaves the disk into the film (14 % of the time, z1max ≈ 1.66 nm) and
    // comes back, without jumping, a regular motion; 50 µs with statistics over the
    // last 25 µs.
    p.surface.kind = SurfaceKind::Sinusoidal;
    p.surface.amplitude = 1.2e-9;
    p.surface.wavelength = 100e-6;
    p.solver.duration = 50e-6;
    p.solver.settle_time = 25e-6;
    p.solver.policy = Policy::Paper;
    p.solver.step_flying *= scale;
    p.solver.step_contact *= scale;
    p.solver.step_jumping *= scale;
    Simulation::new(p).unwrap().run().unwrap().summary.z1max
}

#[test]
fn fixed_steps_converge_and_the_papers_are_fine_enough() {
    let fine = z1max(0.1);
    let errors: Vec<f64> = [10.0, 3.0, 1.0]
        .iter()
        .map(|&s| (z1max(s) - fine).abs())
        .collect();
    // Converging: each refinement brings z1max closer to the finest run.
    assert!(
        errors[0] > errors[1] && errors[1] >= errors[2],
        "errors {errors:?} m"
    );
    // The paper's steps against steps ten times finer: within 1e-16 m (1e-7 nm).
    // At 1e-10 s in contact the fourth-order local error is (ωh)⁵/120 ≈ 5e-23 of the
    // motion for the bounce mode (ωh ≈ 9e-5): nothing. What is left is the event
    // landing, up to 1e-6 of a step past each crossing: 1e-16 s at gap rates of order
    // 1e-3 m/s moves the path by ~1e-19 m per landing, ~1e-18 m over the run (measured:
    // 3.4e-18 m; 7.3e-18 m at 3× the paper's steps, 1.7e-16 m at 10×). 1e-16 m leaves
    // room for that accumulation and is still a hundred-thousandth of the 0.0135 nm
    // that the paper prints.
    assert!(
        errors[2] < 1e-16,
        "paper steps against 10x finer: {:e} m",
        errors[2]
    );
}
