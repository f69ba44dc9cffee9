//! `Simulation::new_with` and `build_disk_with` give `build_disk`'s disk, bit for bit,
//! whatever the workspace held before.

use hdi_slider::{Disk, MovingAverageWorkspace, Params, Simulation, build_disk};

fn heights(d: &Disk) -> Vec<u64> {
    match d {
        Disk::Grid(s) => s.heights().iter().map(|h| h.to_bits()).collect(),
        other => panic!("a random disk is a grid, not {other:?}"),
    }
}

#[test]
fn a_reused_workspace_builds_the_fresh_disk() {
    let shape = |nx, ny, rms, lambda_star, seed| {
        let mut p = Params::paper_baseline();
        p.surface.nx = Some(nx);
        p.surface.ny = Some(ny);
        p.surface.rms = rms;
        p.surface.lambda_star = lambda_star;
        p.surface.seed = seed;
        p
    };
    // The same shape and filter (rms and seed alone change: plans and filter reused),
    // another filter, another shape, and back.
    let cases = [
        shape(240, 90, 1e-9, 10.0, 1),
        shape(240, 90, 2e-9, 10.0, 2),
        shape(240, 90, 1e-9, 4.0, 3),
        shape(250, 96, 1e-9, 10.0, 1),
        shape(240, 90, 1e-9, 10.0, 1),
    ];
    let mut w = MovingAverageWorkspace::new();
    for p in cases {
        let fresh = heights(&build_disk(&p).unwrap());
        let sim = Simulation::new_with(p.clone(), &mut w).unwrap();
        assert_eq!(heights(sim.disk()), fresh, "{:?}", p.surface);
        assert_eq!(
            heights(&hdi_slider::build_disk_with(&p, &mut w).unwrap()),
            fresh
        );
    }
}
