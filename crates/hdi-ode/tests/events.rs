//! Event specs: the direction of a crossing, and terminal against passing events,
//! against closed-form crossing times.

mod common;

use hdi_ode::{Direction, EventSpec, StepOutcome, Stepper, StepperOptions, System};
use nalgebra::SVector;
use std::f64::consts::PI;

/// x'' = −x with x = sin t, v = cos t, from t = 0.5 s (away from every crossing).
/// Switching functions g0 = x (crossings at kπ: falling at odd k, rising at even k) and
/// g1 = v (at π/2 + kπ: falling at even k, rising at odd k), each with its own spec.
struct Sine {
    specs: [EventSpec; 2],
}
impl System<2> for Sine {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(y[1], -y[0])
    }
    fn event_count(&self) -> usize {
        2
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[0] = y[0];
        g[1] = y[1];
    }
    fn event_spec(&self, index: usize) -> EventSpec {
        self.specs[index]
    }
}

const H: f64 = 0.01;
const T0: f64 = 0.5;
const T_END: f64 = 10.0; // crossings of x at π, 2π, 3π; of v at π/2, 3π/2, 5π/2

/// Steps of H from T0 to T_END when the step lands on each of `landings`: every piece
/// between landings takes ⌈length/H⌉ steps (none of the pieces here is near a whole
/// number of steps, so the 1e-8 s of a landing's offset cannot change the count).
fn grid_steps(landings: &[f64]) -> u64 {
    let mut edges = vec![T0];
    edges.extend_from_slice(landings);
    edges.push(T_END);
    edges
        .windows(2)
        .map(|w| ((w[1] - w[0]) / H).ceil() as u64)
        .sum()
}

/// Events as (function index, time \[s\]).
type Events = Vec<(usize, f64)>;

/// Runs the sine to T_END; returns the terminal events, the passing ones, and the
/// stepper.
fn run(specs: [EventSpec; 2]) -> (Events, Events, Stepper<2>) {
    let mut sys = Sine { specs };
    let y0 = SVector::<f64, 2>::new(T0.sin(), T0.cos());
    let mut s = Stepper::new(&mut sys, T0, y0, StepperOptions::default()).unwrap();
    s.set_stop_time(T_END).unwrap();
    let (mut terminal, mut passing) = (Vec::new(), Vec::new());
    loop {
        let outcome = s.step(&mut sys, H).unwrap();
        passing.extend(s.passed().iter().map(|c| (c.index, c.t)));
        match outcome {
            StepOutcome::Event { index, t } => terminal.push((index, t)),
            StepOutcome::StopReached { .. } => break,
            StepOutcome::Advanced { .. } => {}
        }
    }
    (terminal, passing, s)
}

/// Landing within event_time_tol·h = 1e-8 s past the numerical crossing, which Gill's
/// phase error (ωh)⁴/120 ≈ 1e-10 a unit of time keeps within ~1e-9 s of the exact one
/// over 10 s: 2e-8 s bounds both.
const TOL: f64 = 2e-8;

fn assert_times(found: &[(usize, f64)], expect: &[(usize, f64)]) {
    assert_eq!(found.len(), expect.len(), "{found:?} vs {expect:?}");
    for (&(i, t), &(j, te)) in found.iter().zip(expect) {
        assert_eq!(i, j, "{found:?} vs {expect:?}");
        assert!((t - te).abs() < TOL, "function {i}: {t} vs {te}");
    }
}

#[test]
fn each_direction_finds_its_own_crossings() {
    let x = |d| {
        [
            EventSpec::terminal(d),
            EventSpec::passing(Direction::Rising),
        ]
    };
    let none_of_v = |found: Vec<(usize, f64)>| found.iter().all(|&(i, _)| i == 1);
    let (t, p, _) = run(x(Direction::Either));
    assert_times(&t, &[(0, PI), (0, 2.0 * PI), (0, 3.0 * PI)]);
    assert!(none_of_v(p));
    let (t, _, _) = run(x(Direction::Falling));
    assert_times(&t, &[(0, PI), (0, 3.0 * PI)]);
    let (t, _, _) = run(x(Direction::Rising));
    assert_times(&t, &[(0, 2.0 * PI)]);
}

#[test]
fn a_crossing_in_an_ignored_direction_is_not_located() {
    // Only x's rising crossing at 2π stops a step, and only v's rising one at 3π/2 is
    // reported: the others cost neither a landing nor a refinement.
    let specs = [
        EventSpec::terminal(Direction::Rising),
        EventSpec::passing(Direction::Rising),
    ];
    let (t, p, s) = run(specs);
    assert_times(&t, &[(0, 2.0 * PI)]);
    assert_times(&p, &[(1, 1.5 * PI)]);
    let st = s.stats();
    // the grid, split at the one landing only
    assert_eq!(st.steps, grid_steps(&[2.0 * PI]));
    assert_eq!((st.events, st.passed), (1, 1));
    // Illinois takes a handful of re-integrations an event; two events, at most 12.
    assert!(st.refinements <= 12, "{st:?}");
    // The ignored crossings left the functions on their new sides all the same: at
    // 10 s, x = sin 10 < 0 and v = cos 10 < 0.
    assert!(s.events()[0] < 0.0 && s.events()[1] < 0.0);
}

#[test]
fn passing_crossings_are_reported_without_stopping_the_step() {
    let specs = [
        EventSpec::terminal(Direction::Either),
        EventSpec::passing(Direction::Either),
    ];
    let (t, p, s) = run(specs);
    assert_times(&t, &[(0, PI), (0, 2.0 * PI), (0, 3.0 * PI)]);
    assert_times(&p, &[(1, 0.5 * PI), (1, 1.5 * PI), (1, 2.5 * PI)]);
    // The passing crossings split no step: the grid, split at the three landings.
    assert_eq!(s.stats().steps, grid_steps(&[PI, 2.0 * PI, 3.0 * PI]));
    assert_eq!((s.stats().events, s.stats().passed), (3, 3));
}

/// A clock, y' = 1 from 0 (so the solution is exact), with switching functions
/// g_k = y − c_k and the given specs.
struct Clock {
    c: [f64; 3],
    specs: [EventSpec; 3],
}
impl System<1> for Clock {
    fn rhs(&mut self, _t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(1.0)
    }
    fn event_count(&self) -> usize {
        3
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 1>, g: &mut [f64]) {
        for (g, c) in g.iter_mut().zip(self.c) {
            *g = y[0] - c;
        }
    }
    fn event_spec(&self, index: usize) -> EventSpec {
        self.specs[index]
    }
}

#[test]
fn passing_crossings_before_a_terminal_one_in_the_same_step_are_all_reported() {
    // One step of 1 s holds passing crossings at 0.6 and 0.2 (functions 0 and 2) and a
    // terminal one at 0.7 (function 1): it lands past 0.7 and reports both passing ones,
    // in time order, with their states.
    let mut sys = Clock {
        c: [0.6, 0.7, 0.2],
        specs: [
            EventSpec::passing(Direction::Rising),
            EventSpec::terminal(Direction::Rising),
            EventSpec::passing(Direction::Either),
        ],
    };
    let mut s = Stepper::new(&mut sys, 0.0, SVector::zeros(), StepperOptions::default()).unwrap();
    let tol = 1e-6; // event_time_tol × the step of 1 s
    match s.step(&mut sys, 1.0).unwrap() {
        StepOutcome::Event { index: 1, t } => assert!((0.0..=tol).contains(&(t - 0.7))),
        other => panic!("{other:?}"),
    }
    let passed = s.passed();
    assert_eq!(passed.iter().map(|c| c.index).collect::<Vec<_>>(), [2, 0]);
    for (c, at) in passed.iter().zip([0.2, 0.6]) {
        // just past the crossing, and the state is the clock's own: y = t (to the
        // round-off of Gill's weights)
        assert!((0.0..=tol).contains(&(c.t - at)), "{c:?}");
        approx::assert_abs_diff_eq!(c.y[0], c.t, epsilon = 1e-15);
    }
    // the next step has its own (none: function 2 already crossed)
    s.step(&mut sys, 0.1).unwrap();
    assert!(s.passed().is_empty());
    // a step past the terminal crossing's function has none either
    assert_eq!(s.stats().passed, 2);
}
