//! Each layer of one simulation step, bottom up: surface generation, one surface sample with its gradient, one pad force, one slider right-hand side, one Gill step of the slider, one slider step through the `Stepper` (figures in `docs/performance.md`).
//!
//! Run: `cargo bench -p hdi-suite --bench layers -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_forces::Regime;
use hdi_ode::{AdaptiveOptions, StepControl, StepOutcome, Stepper, StepperOptions, System};
use hdi_slider::{Disk, Params, State, Tripad, build_disk, initial_state};
use hdi_surface::{Acf, HeightField, MovingAverage, MovingAverageWorkspace};

/// Grid spacing of the paper Δx = Δy \[m\] (paper §VI).
const DX: f64 = 2e-6;
/// Disk velocity V \[m/s\] of the baseline (model.md §10): the sample walk's speed.
const V: f64 = 10.0;

/// The baseline random disk (λ* = 10, 4800 × 500 for 0.8 ms) and its parameters; the
/// disk is shared by the benches' sliders.
fn baseline() -> (Params, Arc<Disk>) {
    let p = Params::paper_baseline();
    let disk = Arc::new(build_disk(&p).unwrap());
    (p, disk)
}

fn generation(c: &mut Criterion) {
    let mut g = c.benchmark_group("surface");
    // One generation takes some 0.1 s: ten samples are enough for its mean.
    g.sample_size(10);
    let ma = MovingAverage {
        rms: 1e-9,
        lambda_star: 10.0,
        acf: Acf::Exponential,
        nx: 4096,
        ny: 512,
        dx: DX,
        dy: DX,
    };
    g.bench_function("generate 4096x512", |b| {
        b.iter(|| black_box(&ma).generate(black_box(1)).unwrap())
    });
    // The same surface, bit for bit, with the transforms shared by two threads (a fresh
    // workspace each time, as `Simulation::new` has: plans and filter included).
    let two = std::num::NonZeroUsize::new(2).unwrap();
    g.bench_function("generate 4096x512 2 threads", |b| {
        b.iter(|| {
            let mut workspace = MovingAverageWorkspace::new().with_threads(two);
            black_box(&ma)
                .generate_with(black_box(1), &mut workspace)
                .unwrap()
        })
    });
    g.finish();
}

fn sample(c: &mut Criterion) {
    let (_, disk) = baseline();
    let disk: &Disk = &disk;
    // Walk along X as a pad does at V over steps of 0.1 ns (the paper's contact step),
    // so that each call sees a new point, as in a run.
    let mut x = 0.0;
    c.bench_function("sample 4800x500", |b| {
        b.iter(|| {
            x += V * 1e-10;
            disk.sample(black_box(x), black_box(0.4e-3))
        })
    });
}

fn force(c: &mut Criterion) {
    let (p, disk) = baseline();
    let sys = Tripad::new(&p, disk).unwrap();
    let law = sys.laws()[0];
    let state = hdi_forces::PadState {
        bridge: true,
        left_film_at: 0.0,
        regime: Regime::Contacting,
    };
    // Pad 1 indented 4 nm, closing at 1 mm/s: the contact law with friction.
    c.bench_function("force_in contacting", |b| {
        b.iter(|| {
            law.force_in(
                Regime::Contacting,
                black_box(-4e-9),
                black_box(-1e-3),
                &state,
                0.0,
            )
        })
    });
    // 50 nm above the film with the bridge intact: the meniscus decay G(d).
    c.bench_function("force_in jumping", |b| {
        b.iter(|| {
            law.force_in(
                Regime::Jumping,
                black_box(52e-9),
                black_box(1e-3),
                &state,
                0.0,
            )
        })
    });
}

/// The slider at the paper's start over the baseline disk, its regimes set.
fn started(p: &Params, disk: &Arc<Disk>) -> (Tripad, State) {
    let mut sys = Tripad::new(p, Arc::clone(disk)).unwrap();
    let y0 = initial_state(p, &sys).unwrap();
    sys.start(0.0, &y0);
    (sys, y0)
}

fn rhs_and_gill(c: &mut Criterion) {
    let (p, disk) = baseline();
    let (mut sys, y0) = started(&p, &disk);
    // A new time at every call (0.1 ns apart), so the pad kinematics are sampled anew:
    // the cost of a Runge–Kutta stage.
    let mut t = 0.0;
    c.bench_function("rhs tripad", |b| {
        b.iter(|| {
            t += 1e-10;
            sys.rhs(black_box(t), black_box(&y0))
        })
    });
    // The same point every call: the kinematics come from the cache, as at the first
    // stage of a step after the events at the previous step's end.
    c.bench_function("rhs tripad cached", |b| {
        b.iter(|| sys.rhs(black_box(1e-6), black_box(&y0)))
    });
    // A Gill step of the paper's contact step h = 1e-10 s from the start: four
    // right-hand sides (the first stage misses the cache, which holds the last stage).
    c.bench_function("gill_step tripad", |b| {
        b.iter(|| hdi_ode::gill_step(&mut sys, black_box(0.0), black_box(&y0), 1e-10))
    });
}

/// A stepper that walks along a trajectory of the baseline, switching regimes at
/// events as the run does, and starts over past 0.8 ms or on an error.
struct Walk {
    sys: Tripad,
    y0: State,
    options: StepperOptions<6>,
    stepper: Stepper<6>,
    h: f64,
}

impl Walk {
    fn new(p: &Params, disk: &Arc<Disk>, options: StepperOptions<6>, h: f64) -> Walk {
        let (mut sys, y0) = started(p, disk);
        let stepper = Stepper::new(&mut sys, 0.0, y0, options).unwrap();
        Walk {
            sys,
            y0,
            options,
            stepper,
            h,
        }
    }

    fn restart(&mut self) {
        self.sys.start(0.0, &self.y0);
        self.stepper = Stepper::new(&mut self.sys, 0.0, self.y0, self.options).unwrap();
    }

    fn step(&mut self) {
        match self.stepper.step(&mut self.sys, self.h) {
            Ok(StepOutcome::Event { t, .. }) => {
                let y = *self.stepper.y();
                self.sys.settle_regimes(t, &y);
                self.stepper.refresh_events(&mut self.sys);
            }
            Ok(StepOutcome::Advanced { .. } | StepOutcome::StopReached { .. }) => {}
            Err(_) => self.restart(),
        }
        if self.stepper.t() > 0.8e-3 {
            self.restart();
        }
    }
}

fn slider_step(c: &mut Criterion) {
    let (p, disk) = baseline();
    // The paper's contact step, fixed (paper §V).
    let mut paper = Walk::new(&p, &disk, StepperOptions::default(), 1e-10);
    c.bench_function("step paper 1e-10s", |b| b.iter(|| paper.step()));
    // The run's adaptive options (run.rs): rtol 1e-11, atol 1e-18 m and 1e-12 m/s with
    // the angles scaled by the half length and width, steps up to 1e-7 s (the cell
    // landing of the run is not applied here).
    let v = &p.solver;
    let (hl, hw) = (0.5 * p.slider.length, 0.5 * p.slider.width);
    let (a, r) = (v.atol_position, v.atol_velocity);
    let options = StepperOptions {
        control: StepControl::Adaptive(AdaptiveOptions {
            rtol: v.rtol,
            atol: State::new(a, a / hl, a / hw, r, r / hl, r / hw),
            h_init: v.step_contact,
            ..AdaptiveOptions::default()
        }),
        ..StepperOptions::default()
    };
    let mut adaptive = Walk::new(&p, &disk, options, v.max_step);
    c.bench_function("step adaptive", |b| b.iter(|| adaptive.step()));
}

criterion_group!(
    benches,
    generation,
    sample,
    force,
    rhs_and_gill,
    slider_step
);
criterion_main!(benches);
