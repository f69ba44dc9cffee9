//! hdi-ode alone, on a problem that is not a slider: a ball dropped from 2 m bounces on
//! a floor with restitution e = 0.9 for 10 s. Its impact and apex times are checked
//! against the closed form to 1e-10 s, then the run's work is printed; past its Zeno
//! time the default chatter guard ends a longer run with a typed error.
//!
//! Run: `cargo run --release --example bouncing_ball`.

use hdi_ode::{
    Direction, EventSpec, OdeError, SVector, StepOutcome, Stepper, StepperOptions, System,
};

/// Gravity g \[m/s²\].
const GRAVITY: f64 = 9.81;
/// Drop height H \[m\]: its Zeno time (below) is past the 10 s of the run.
const HEIGHT: f64 = 2.0;
/// Coefficient of restitution e \[-\].
const E: f64 = 0.9;
/// Step h \[s\]: the flights are parabolas, which Gill's method integrates exactly, so
/// the step only sets how finely the floor is looked for.
const H: f64 = 1e-2;

/// The switching functions: the floor (the height) and the apex (the velocity).
const FLOOR: usize = 0;
const APEX: usize = 1;

/// A ball over a floor: y = (height x \[m\], velocity v \[m/s\]).
struct Ball;

impl System<2> for Ball {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(y[1], -GRAVITY)
    }
    fn event_count(&self) -> usize {
        2
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[FLOOR] = y[0];
        g[APEX] = y[1];
    }
    fn event_spec(&self, index: usize) -> EventSpec {
        match index {
            // An impact is the way down, and the step stops on it for the jump.
            FLOOR => EventSpec::terminal(Direction::Falling),
            // The apex, where v falls through 0, is only recorded: the step goes on.
            _ => EventSpec::passing(Direction::Falling),
        }
    }
}

/// The fall time t0 = √(2H/g) \[s\].
fn t0() -> f64 {
    (2.0 * HEIGHT / GRAVITY).sqrt()
}

/// Exact impact times up to t_end \[s\]: t_1 = t0, and each flight after the n-th
/// impact lasts 2 eⁿ t0 (the speed leaves the floor at eⁿ √(2gH)).
fn impacts(t_end: f64) -> Vec<f64> {
    let mut t = vec![t0()];
    let mut flight = 2.0 * E * t0();
    while t[t.len() - 1] + flight <= t_end {
        t.push(t[t.len() - 1] + flight);
        flight *= E;
    }
    t
}

/// The stepper of the ball from rest at H, with `tol` as the event time tolerance.
fn dropped(ball: &mut Ball, tol: f64) -> Result<Stepper<2>, OdeError> {
    let opts = StepperOptions {
        // Each impact's jump is applied at the landing, at most tol·h past the crossing,
        // and the next impact inherits the offset: 1e-12 of the step (1e-14 s) keeps the
        // sum over 16 impacts far below the 1e-10 s asked.
        event_time_tol: tol,
        ..StepperOptions::default()
    };
    Stepper::new(ball, 0.0, SVector::<f64, 2>::new(HEIGHT, 0.0), opts)
}

/// The impact: the velocity reversed and scaled by e; the landing, a hair below the
/// floor (or on it), reflected the same way and kept above it, so that the ball leaves
/// from the floor's `> 0` side. (From `g = 0`, the `≤ 0` side, the way up would be a
/// rising crossing, which is no impact; once the flights are shorter than a step, the
/// way up and the way down would fall in one step, and an even number of crossings
/// inside a step leaves no trace.)
fn bounce(s: &mut Stepper<2>, ball: &mut Ball) -> Result<(), OdeError> {
    let y = *s.y();
    let x = (-E * y[0]).max(f64::MIN_POSITIVE);
    s.set_state(ball, SVector::<f64, 2>::new(x, -E * y[1]))
}

fn main() -> Result<(), OdeError> {
    let t_end = 10.0;
    let mut ball = Ball;
    let mut s = dropped(&mut ball, 1e-12)?;
    s.set_stop_time(t_end)?;
    let (mut landed, mut apexes) = (Vec::new(), Vec::new());
    loop {
        let outcome = s.step(&mut ball, H)?;
        apexes.extend(s.passed().iter().map(|c| (c.t, c.y[0])));
        match outcome {
            StepOutcome::Event { index: FLOOR, t } => {
                landed.push(t);
                bounce(&mut s, &mut ball)?;
            }
            StepOutcome::StopReached { t } => {
                assert_eq!(t.to_bits(), t_end.to_bits(), "ends on the stop time");
                break;
            }
            _ => {}
        }
    }

    let exact = impacts(t_end);
    assert_eq!(landed.len(), exact.len());
    // apex n, after impact n, is at t_n + eⁿ t0 and at the height e²ⁿ H
    let apex_times: Vec<f64> = (0..exact.len())
        .map(|n| exact[n] + E.powi(n as i32 + 1) * t0())
        .filter(|&t| t < t_end)
        .collect();
    assert_eq!(apexes.len(), apex_times.len());
    println!(
        "{} impacts in {t_end} s (H = {HEIGHT} m, e = {E}), found − exact:",
        exact.len()
    );
    println!("   n  impact t [s]       impact Δt [s]  apex Δt [s]   apex Δx [m]");
    let mut worst: f64 = 0.0;
    for (n, (&t, &te)) in landed.iter().zip(&exact).enumerate() {
        worst = worst.max((t - te).abs());
        let mut line = format!("  {:2}  {te:.15}  {:+.2e}", n + 1, t - te);
        if let (Some(&(ta, x)), Some(&tae)) = (apexes.get(n), apex_times.get(n)) {
            let en = E.powi(n as i32 + 1);
            let (dt, dx) = (ta - tae, x - en * en * HEIGHT);
            worst = worst.max(dt.abs());
            line += &format!("      {dt:+.2e}     {dx:+.2e}");
        }
        println!("{line}");
    }
    // The errors grow with t: the round-off of t itself over a thousand steps, and each
    // landing's offset of at most 1e-14 s.
    println!("largest error of an impact or apex time: {worst:.2e} s (asked: below 1e-10 s)");
    assert!(worst < 1e-10, "{worst:e}");

    let st = s.stats();
    println!(
        "work: {} steps, {} right-hand sides, {} event calls, {} impacts, {} apexes, {} refinements",
        st.steps, st.rhs_calls, st.event_calls, st.events, st.passed, st.refinements
    );

    // The impacts come ever faster and end at the Zeno time t0 (1 + 2e/(1 − e)) = 19 t0:
    // infinitely many events before it. A run to 20 s ends there with a typed error, from
    // the default guard (more than 200 events within one step), not in a hang.
    let t_zeno = t0() * (1.0 + 2.0 * E / (1.0 - E));
    let mut ball = Ball;
    let mut s = dropped(&mut ball, 1e-12)?;
    s.set_stop_time(20.0)?;
    let err = loop {
        match s.step(&mut ball, H) {
            Ok(StepOutcome::Event { index: FLOOR, .. }) => bounce(&mut s, &mut ball)?,
            Ok(StepOutcome::StopReached { .. }) => panic!("no chattering before 20 s"),
            Ok(_) => {}
            Err(e) => break e,
        }
    };
    println!("past the Zeno time {t_zeno:.6} s: {err}");
    let OdeError::Chattering { t, index, .. } = err else {
        panic!("{err:?}")
    };
    assert_eq!(index, FLOOR);
    assert!((t - t_zeno).abs() < H, "t = {t}");
    Ok(())
}
