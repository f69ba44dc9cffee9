//! The slider at rest and in free vibration on a flat disk, against the statics and the
//! linearised model (issue 6; model.md §3, §7, §10).

use approx::assert_relative_eq;
use hdi_slider::{
    Disk, Linearised, ModeKind, Params, Policy, Regime, Simulation, Start, State, SurfaceKind,
    equilibrium, rigid_contact_forces,
};

/// A flat-disk run of the baseline from the plane start, long enough for the slowest
/// contact mode (pitch, about 69 kHz at ζ = 0.1, decay time about 47 µs) to die out.
fn settled(mut p: Params) -> hdi_slider::Run {
    p.surface.kind = SurfaceKind::Flat;
    p.solver.start = Start::Plane;
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 1.0e-3;
    p.solver.settle_time = 0.9e-3;
    Simulation::new(p).unwrap().run().unwrap()
}

/// Starts the slider 1 nm above its equilibrium on a flat disk and returns the final
/// state's pad forces.
fn settle_from_offset(p: &Params) -> (State, [f64; 3]) {
    let mut p = p.clone();
    p.surface.kind = SurfaceKind::Flat;
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 1.5e-3;
    p.solver.settle_time = 1.4e-3;
    let eq = equilibrium(&p).unwrap();
    // Near rest: 1 nm higher, slightly pitched and rolled, moving.
    let y0 = State::new(eq.z + 1e-9, eq.pitch + 5e-7, 3e-7, 1e-4, 0.0, 0.0);
    let sim = Simulation::with_disk(p, Disk::Flat).unwrap();
    let run = sim.run_from(y0, &mut ()).unwrap();
    let n = run.trajectory.len() - 1;
    let tr = &run.trajectory;
    let y = State::new(tr.z[n], tr.pitch[n], tr.roll[n], 0.0, 0.0, 0.0);
    let f = [tr.force_z[0][n], tr.force_z[1][n], tr.force_z[2][n]];
    (y, f)
}

#[test]
fn frictionless_slider_settles_to_the_hertz_indentation() {
    // μ = 0: each pad carries F/3 + F_m = 1.904 mN, indented 4.569 nm (model.md §7),
    // level. The suspension spring takes k_s z ≈ 9e-8 N of the load (1e-4 of F), so
    // compare with 1e-3 against the rigid figures, and to 1e-9 against the exact
    // equilibrium of the same springs (the residual motion after 1.4 ms, e^-30 of 1 nm).
    let mut p = Params::paper_baseline();
    p.contact.friction = 0.0;
    let (y, fz) = settle_from_offset(&p);
    let fm = hdi_slider::meniscus_force(&p);
    let eq = equilibrium(&p).unwrap();
    for (i, f) in fz.iter().enumerate() {
        let fc = f + fm;
        assert_relative_eq!(fc, 1.904e-3, max_relative = 1e-3);
        assert_relative_eq!(fc, eq.contact_forces[i], max_relative = 1e-6);
        let gap = y[0] + p.slider.pads[i].x * y[1] + p.slider.pads[i].y * y[2];
        assert_relative_eq!(-gap, 4.569e-9, max_relative = 1e-3);
    }
    // Level: |θ|, |φ| below 1e-12 rad (a millionth of the friction pitch below).
    assert!(
        y[1].abs() < 1e-12 && y[2].abs() < 1e-12,
        "pitch {} roll {}",
        y[1],
        y[2]
    );
}

#[test]
fn friction_pitches_the_slider_as_the_statics_say() {
    // μ = 0.3: the friction moments e F_x move load to the leading pads; the rigid
    // tripod's statics give 1.557 mN on pad 1 and 2.078 mN on pads 2, 3, and the
    // common k_d turns that into θ ≈ −1.67e-6 rad (model.md §10).
    let p = Params::paper_baseline();
    let (y, fz) = settle_from_offset(&p);
    let fm = hdi_slider::meniscus_force(&p);
    let rigid = rigid_contact_forces(&p).unwrap();
    let eq = equilibrium(&p).unwrap();
    for i in 0..3 {
        // Against the rigid statics: the suspension springs (1e-4 of F) are the gap.
        assert_relative_eq!(fz[i] + fm, rigid[i], max_relative = 1e-3);
        // Against the exact equilibrium of the same model: what is left of the start.
        assert_relative_eq!(fz[i] + fm, eq.contact_forces[i], max_relative = 1e-6);
    }
    assert_relative_eq!(fz[0] + fm, 1.557e-3, max_relative = 1e-3);
    assert_relative_eq!(fz[1] + fm, 2.078e-3, max_relative = 1e-3);
    assert_relative_eq!(y[1], -1.667e-6, max_relative = 3e-3);
    assert_relative_eq!(y[1], eq.pitch, max_relative = 1e-6);
}

#[test]
fn plane_start_on_a_flat_disk_stays_in_contact() {
    let run = settled(Params::paper_baseline());
    let s = &run.summary;
    for pad in &s.pads {
        assert_relative_eq!(pad.regime_fractions[2], 1.0, max_relative = 1e-12);
    }
    assert!(run.regime_changes.is_empty(), "{:?}", run.regime_changes);
    assert!(s.z1max < 0.0);
}

/// Zero crossings of `x − mean` by linear interpolation, as times.
fn crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut out = Vec::new();
    for k in 1..x.len() {
        let (a, b) = (x[k - 1] - mean, x[k] - mean);
        if a < 0.0 && b >= 0.0 {
            out.push(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
        }
    }
    out
}

#[test]
fn free_vibration_matches_the_linearised_modes() {
    // Undamped contacts (ζ = 0) and suspension; each mode excited alone by its shape,
    // 0.3 nm of pad motion (well inside the 4 nm indentations, so every pad stays in
    // contact and the model is linear). Its frequency from upward zero crossings over
    // 150 µs (10–20 periods), sampled every 1 ns. The issue asks for 1 %; the model is
    // exactly linear here, so what is left is the integration error (rtol 1e-6) and
    // the linear interpolation of the crossings (a sinusoid has no curvature at its
    // zero): 1e-5 holds with room (measured: 3e-8).
    let mut p = Params::paper_baseline();
    p.contact.damping_ratio = 0.0;
    p.suspension.damping = 0.0;
    p.suspension.pitch_damping = 0.0;
    p.suspension.roll_damping = 0.0;
    p.surface.kind = SurfaceKind::Flat;
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 150e-6;
    p.solver.settle_time = 0.0;
    p.solver.output_interval = 1e-9;
    let eq = equilibrium(&p).unwrap();
    let modes = Linearised::new(&p).unwrap().modes(&p);
    let sim = Simulation::with_disk(p.clone(), Disk::Flat).unwrap();
    for mode in &modes {
        let a = 0.3e-9;
        let y0 = State::new(
            eq.z + a * mode.shape[0],
            eq.pitch + a * mode.shape[1],
            eq.roll + a * mode.shape[2],
            0.0,
            0.0,
            0.0,
        );
        let run = sim.run_from(y0, &mut ()).unwrap();
        assert!(
            run.regime_changes.is_empty(),
            "{:?}: a pad left the disk",
            mode.kind
        );
        let tr = &run.trajectory;
        let x = match mode.kind {
            ModeKind::Bounce => &tr.z,
            ModeKind::Pitch => &tr.pitch,
            ModeKind::Roll => &tr.roll,
        };
        let c = crossings(&tr.t, x);
        let f = (c.len() - 1) as f64 / (c[c.len() - 1] - c[0]);
        assert_relative_eq!(f, mode.frequency, max_relative = 1e-5);
        assert!(
            tr.regime
                .iter()
                .all(|r| r.iter().all(|&g| g == Regime::Contacting))
        );
    }
    let find = |k| modes.iter().find(|m| m.kind == k).unwrap().frequency;
    // model.md §10's figures: about 141, 69 and 80 kHz.
    assert_relative_eq!(find(ModeKind::Bounce), 141e3, max_relative = 0.005);
    assert_relative_eq!(find(ModeKind::Pitch), 69e3, max_relative = 0.005);
    assert_relative_eq!(find(ModeKind::Roll), 80e3, max_relative = 0.005);
}

#[test]
fn roll_stays_zero_over_a_disk_symmetric_in_y() {
    // U = 0 and s(X, Y) = s(X, −Y): pads 2 and 3 (y = ±0.4 mm) see the same disk, so
    // their forces are equal bit for bit and the roll moment is exactly zero.
    let mut p = Params::paper_baseline();
    p.surface.kind = SurfaceKind::Sinusoidal;
    p.surface.amplitude = 3e-9;
    p.surface.wavelength = 60e-6;
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 100e-6;
    p.solver.settle_time = 0.0;
    let run = Simulation::new(p).unwrap().run().unwrap();
    assert!(!run.regime_changes.is_empty(), "the case should bounce");
    assert!(run.trajectory.roll.iter().all(|&r| r == 0.0));

    // A random grid mirrored in Y: rows j and n_y − j equal.
    let mut p = Params::paper_baseline();
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 100e-6;
    p.solver.settle_time = 0.0;
    p.surface.nx = Some(600);
    p.surface.ny = Some(600);
    let Disk::Grid(g) = hdi_slider::build_disk(&p).unwrap() else {
        unreachable!()
    };
    let (nx, ny) = (g.nx(), g.ny());
    let mut h = g.heights().to_vec();
    for j in 1..=ny / 2 {
        for i in 0..nx {
            h[(ny - j) * nx + i] = h[j * nx + i];
        }
    }
    let mirrored = hdi_surface::Surface::from_heights(nx, ny, g.dx(), g.dy(), h).unwrap();
    let run = Simulation::with_disk(p, Disk::Grid(mirrored))
        .unwrap()
        .run()
        .unwrap();
    let max_roll = run
        .trajectory
        .roll
        .iter()
        .fold(0.0f64, |m, r| m.max(r.abs()));
    let max_pitch = run
        .trajectory
        .pitch
        .iter()
        .fold(0.0f64, |m, r| m.max(r.abs()));
    assert!(max_pitch > 1e-7, "the disk should move the slider");
    // Round-off only: the two pads' stencils hold the same numbers in mirrored order.
    assert!(
        max_roll <= 1e-12 * max_pitch,
        "roll {max_roll} pitch {max_pitch}"
    );
}
