//! Any surface: a run over a height field of the caller's (`Disk::Custom`), shared
//! between threads, with its breakpoints honoured by the adaptive policy (issue 13).
#![allow(
    clippy::float_cmp,
    reason = "the custom path must give the built-in path's numbers bit for bit"
)]

use std::f64::consts::PI;
use std::ops::ControlFlow;
use std::sync::Arc;

use hdi_slider::{
    Disk, Observer, Params, Policy, Regime, Run, Simulation, State, SurfaceKind, Tripad,
};
use hdi_surface::{HeightField, Sample};

#[test]
fn a_simulation_its_run_and_its_model_are_send_and_sync() {
    fn send_sync<T: Send + Sync>() {}
    send_sync::<Simulation>();
    send_sync::<Run>();
    send_sync::<Tripad>();
    send_sync::<Disk>();
}

/// A sinusoid written by a user, s = A sin(2π X/Λ): the same arithmetic as the built-in
/// `hdi_surface::Sinusoid` (2π = τ exactly in floating point), written apart.
struct UserSine {
    amplitude: f64,
    wavelength: f64,
}

impl HeightField for UserSine {
    fn sample(&self, x: f64, _y: f64) -> Sample {
        let k = 2.0 * PI / self.wavelength;
        let (s, c) = (k * x).sin_cos();
        Sample {
            height: self.amplitude * s,
            slope_x: self.amplitude * k * c,
            slope_y: 0.0,
        }
    }
}

/// The regular sinusoidal case of `tests/convergence.rs`: 1.2 nm waves of 100 µm, 50 µs
/// with statistics over the last 25 µs.
fn sine_case(policy: Policy) -> Params {
    let mut p = Params::paper_baseline();
    p.surface.kind = SurfaceKind::Sinusoidal;
    p.surface.amplitude = 1.2e-9;
    p.surface.wavelength = 100e-6;
    p.solver.policy = policy;
    p.solver.duration = 50e-6;
    p.solver.settle_time = 25e-6;
    p
}

#[test]
fn a_user_sinusoid_through_the_custom_path_gives_the_built_in_sinusoid_s_run() {
    for policy in [Policy::Adaptive, Policy::Paper] {
        let p = sine_case(policy);
        let built_in = Simulation::new(p.clone()).unwrap().run().unwrap();
        let user = Disk::custom(UserSine {
            amplitude: p.surface.amplitude,
            wavelength: p.surface.wavelength,
        });
        let custom = Simulation::with_disk(p, user).unwrap().run().unwrap();
        // "To round-off": the user's field does the built-in one's arithmetic, and the
        // custom path adds a dispatch but no arithmetic, so here round-off is none.
        let (a, b) = (&built_in.summary, &custom.summary);
        assert_eq!(a.z1max.to_bits(), b.z1max.to_bits(), "{policy:?}");
        assert_eq!(
            a.max_contact_pressure.to_bits(),
            b.max_contact_pressure.to_bits()
        );
        assert_eq!(a.work, b.work);
        assert_eq!(built_in.trajectory, custom.trajectory);
        // pad 1 leaves the disk into the film here (tests/convergence.rs): the case is
        // not a trivial one
        assert!(a.z1max > 1e-9, "{:e}", a.z1max);
    }
}

/// A patterned disk: a bump in every cell of width Δ along X, s = A·16u²(1 − u)² with
/// u = frac(X/Δ). The bumps meet at the cell edges with zero height and slope and the
/// same curvature, and the third derivative jumps there (from +192 A/Δ³ to −192 A/Δ³):
/// a piecewise field, its breakpoints at the edges.
struct Bumps {
    amplitude: f64,
    cell: f64,
}

impl HeightField for Bumps {
    fn sample(&self, x: f64, _y: f64) -> Sample {
        let u = (x / self.cell).rem_euclid(1.0);
        let w = u * (1.0 - u);
        Sample {
            height: self.amplitude * 16.0 * w * w,
            slope_x: self.amplitude * 32.0 * w * (1.0 - 2.0 * u) / self.cell,
            slope_y: 0.0,
        }
    }
    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        Some((self.cell, self.cell))
    }
}

/// Records the end of every accepted step.
#[derive(Default)]
struct StepEnds(Vec<f64>);

impl Observer for StepEnds {
    fn on_step(
        &mut self,
        _t0: f64,
        t1: f64,
        _y: &State,
        _regimes: &[Regime; 3],
    ) -> ControlFlow<()> {
        self.0.push(t1);
        ControlFlow::Continue(())
    }
}

/// The fraction of the cell edges crossed by the pads in the run that are step ends.
fn edges_landed(land_on_cells: bool) -> f64 {
    let cell = 3e-6;
    let disk = Arc::new(Disk::custom(Bumps {
        amplitude: 0.5e-9,
        cell,
    }));
    assert_eq!(disk.breakpoint_spacing(), Some((cell, cell)));
    let mut p = Params::paper_baseline();
    p.solver.policy = Policy::Adaptive;
    p.solver.land_on_cells = land_on_cells;
    p.solver.duration = 50e-6;
    p.solver.settle_time = 25e-6;
    let sim = Simulation::with_disk(p.clone(), Arc::clone(&disk)).unwrap();
    let mut ends = StepEnds::default();
    sim.run_with(&mut ends).unwrap();
    // Pad i at body x_i meets the edge X = kΔ at t = (kΔ − x_i)/V (U = 0: no edge
    // across). Δ = 3 µm puts pad 1 (x = −0.5 mm) and the leading pads (x = 0.25 mm) on
    // different edges.
    let v = p.disk.velocity;
    let mut edges = Vec::new();
    for pad in &p.slider.pads {
        let first = (pad.x / cell).floor() as i64 + 1;
        for k in first.. {
            let t = (k as f64 * cell - pad.x) / v;
            if t >= p.solver.duration {
                break;
            }
            edges.push(t);
        }
    }
    // A landing is t0 + (edge − position)/V from positions of order 1 mm, good to some
    // 1e-19 m, i.e. 1e-20 s: 1e-16 s is far above that and a billionth of a cell's
    // crossing time (0.3 µs).
    let hit = edges
        .iter()
        .filter(|&&t| ends.0.iter().any(|&e| (e - t).abs() <= 1e-16))
        .count();
    hit as f64 / edges.len() as f64
}

#[test]
fn a_user_field_reports_its_breakpoints_and_the_adaptive_policy_lands_on_them() {
    // Every edge of the 50 µs (about 330 a pad) is a step's end ...
    assert_eq!(edges_landed(true), 1.0);
    // ... and without the landing almost none is: the test can tell.
    let without = edges_landed(false);
    assert!(without < 0.05, "{without}");
}

#[test]
fn threads_share_one_simulation_and_its_disk() {
    let sim = Simulation::new(sine_case(Policy::Adaptive)).unwrap();
    let alone = sim.run().unwrap();
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| sim.run().unwrap());
        let b = s.spawn(|| sim.run().unwrap());
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(a.summary, alone.summary);
    assert_eq!(b.trajectory, alone.trajectory);
    // A second simulation over the same disk: no copy of it.
    let twin = Simulation::with_disk(sim.params().clone(), Arc::clone(sim.shared_disk())).unwrap();
    assert!(Arc::ptr_eq(twin.shared_disk(), sim.shared_disk()));
    assert_eq!(twin.run().unwrap().summary, alone.summary);
}

/// Stops the run at the end of its `n`-th accepted step, remembering that step's end.
struct StopAfter {
    n: usize,
    ends: Vec<f64>,
}

impl Observer for StopAfter {
    fn on_step(
        &mut self,
        _t0: f64,
        t1: f64,
        _y: &State,
        _regimes: &[Regime; 3],
    ) -> ControlFlow<()> {
        self.ends.push(t1);
        if self.ends.len() == self.n {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

#[test]
fn an_observer_stops_a_run_at_the_end_of_the_step_it_breaks_on() {
    let mut p = Params::paper_baseline();
    p.surface.kind = SurfaceKind::Sinusoidal;
    p.solver.duration = 50e-6;
    p.solver.settle_time = 25e-6;
    let sim = Simulation::new(p).unwrap();
    let mut stop = StopAfter {
        n: 500,
        ends: Vec::new(),
    };
    match sim.run_with(&mut stop) {
        Err(hdi_slider::SliderError::Stopped { t }) => {
            // No step after the one that broke, and the error says where the run stood.
            assert_eq!(stop.ends.len(), 500);
            assert_eq!(t, stop.ends[499]);
            assert!(t < 50e-6, "stopped before the end: t = {t}");
        }
        other => panic!("expected SliderError::Stopped, got {other:?}"),
    }
    // The same simulation runs to its end under an observer that never breaks.
    let whole = sim.run_with(&mut ()).unwrap();
    assert!(whole.summary.work.steps > 500);
}
