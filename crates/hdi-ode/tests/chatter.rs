//! The default chatter guard counts in steps: it stops a Zeno ball at its Zeno time, and
//! it treats a system the same whatever its time unit.

use hdi_ode::{
    ChatterGuard, Direction, EventSpec, OdeError, StepOutcome, Stepper, StepperOptions, System,
};
use nalgebra::SVector;

/// A ball in free fall, y = (x, v), with the floor x = 0 as a falling terminal event.
struct Ball {
    gravity: f64,
}
impl System<2> for Ball {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(y[1], -self.gravity)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[0] = y[0];
    }
    fn event_spec(&self, _index: usize) -> EventSpec {
        EventSpec::terminal(Direction::Falling)
    }
}

/// Drops the ball from H with restitution e (each landing reverses and scales the
/// velocity, and the landing's ε-deep position, so the ball restarts above the floor),
/// in time units of `unit` seconds (gravity g/unit², step h·unit); returns the error
/// that ends the run, or the time after `max_steps` steps.
fn zeno(unit: f64, chatter: ChatterGuard, max_steps: usize) -> Result<f64, OdeError> {
    let (gravity, height, e, h) = (9.81, 1.0, 0.5, 1e-3);
    let mut sys = Ball {
        gravity: gravity / (unit * unit),
    };
    let y0 = SVector::<f64, 2>::new(height, 0.0);
    let opts = StepperOptions {
        chatter,
        ..StepperOptions::default()
    };
    let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
    for _ in 0..max_steps {
        if let StepOutcome::Event { .. } = s.step(&mut sys, h * unit)? {
            // Kept above the floor even from a landing exactly on it (g = 0 is the
            // ≤ 0 side), so that the next impact is a falling crossing from > 0.
            let y = *s.y();
            let x = (-e * y[0]).max(f64::MIN_POSITIVE);
            s.set_state(&mut sys, SVector::<f64, 2>::new(x, -e * y[1]))?;
        }
    }
    Ok(s.t())
}

#[test]
fn a_zeno_ball_is_stopped_at_its_zeno_time() {
    // The bounces come ever faster and end at t_Z = t0 (1 + 2e/(1 − e)),
    // t0 = √(2H/g): infinitely many events before t_Z. With H = 1 m, e = 1/2:
    // t_Z = 3 t0 = 1.3546 s.
    let t_zeno = 3.0 * (2.0 / 9.81f64).sqrt();
    let h: f64 = 1e-3;
    match zeno(1.0, ChatterGuard::default(), 1_000_000) {
        Err(OdeError::Chattering {
            t,
            index,
            count,
            window,
        }) => {
            assert_eq!((index, count), (0, 201));
            // one trial step: the caller's h
            assert_eq!(window.to_bits(), h.to_bits());
            // 201 bounces within one step of 1 ms: the tail of the bounces after the
            // one that lasts h(1 − e)/2 (a geometric series) fits in h, so the guard
            // trips no earlier than t_Z − h; once the bounces are shorter than the
            // event bracket (1e-6 h), they come every ~1e-9 s, so it trips at most some
            // 201 × 1e-9 s after t_Z.
            assert!(
                t > t_zeno - h && t < t_zeno + 1e-6,
                "t = {t}, t_Z = {t_zeno}"
            );
        }
        other => panic!("{other:?}"),
    }
    // Without a guard the run never ends: past the Zeno time each step lands on a
    // bounce one event bracket (~1e-9 s) later, so 20 000 steps of 1 ms (20 s asked)
    // advance time by less than 0.1 ms (measured: 37 µs).
    let t = zeno(1.0, ChatterGuard::Off, 20_000).unwrap();
    assert!(t > t_zeno && t < t_zeno + 1e-4, "t = {t}");
}

/// A clock y' = 1/unit (time measured in `unit` seconds) with g = sin(π y): a crossing
/// every `unit` seconds.
struct Clock {
    unit: f64,
}
impl System<1> for Clock {
    fn rhs(&mut self, _t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(1.0 / self.unit)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 1>, g: &mut [f64]) {
        g[0] = (std::f64::consts::PI * y[0]).sin();
    }
}

/// Steps of `events_per_step` clock units each, until the guard trips or 2000 steps;
/// returns the events counted, and the error's time in units.
fn run(unit: f64, events_per_step: f64, chatter: ChatterGuard) -> (u64, Option<f64>) {
    let mut sys = Clock { unit };
    let y0 = SVector::<f64, 1>::new(0.5);
    let opts = StepperOptions {
        chatter,
        ..StepperOptions::default()
    };
    let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
    for _ in 0..2000 {
        if let Err(e) = s.step(&mut sys, events_per_step * unit) {
            let OdeError::Chattering { t, .. } = e else {
                panic!("{e:?}")
            };
            return (s.stats().events, Some(t / unit));
        }
    }
    (s.stats().events, None)
}

#[test]
fn the_default_guard_does_not_depend_on_the_time_unit() {
    let relative = ChatterGuard::default();
    let window = ChatterGuard::Window {
        max_events: 200,
        window: 1e-9,
    };
    // Events sparser than steps never trip the relative guard, at any unit ...
    for unit in [1e-12, 1.0, 1e6] {
        assert_eq!(run(unit, 0.7, relative).1, None, "unit {unit}");
    }
    // ... while the absolute window sees the same system as chattering in picoseconds
    // and as quiet in seconds.
    assert!(run(1e-12, 0.7, window).1.is_some());
    assert_eq!(run(1.0, 0.7, window).1, None);
    // The Zeno ball in units of 2⁻³⁰ s (about a nanosecond) is the ball in seconds,
    // scaled by a power of two, so bit for bit in its own unit: the relative guard stops
    // both at the same event, at the same scaled time.
    let unit = (-30f64).exp2();
    let t_of = |r: Result<f64, OdeError>| match r {
        Err(OdeError::Chattering { t, .. }) => t,
        other => panic!("{other:?}"),
    };
    let t_s = t_of(zeno(1.0, relative, 1_000_000));
    let t_ns = t_of(zeno(unit, relative, 1_000_000));
    assert_eq!((t_ns / unit).to_bits(), t_s.to_bits());
}
