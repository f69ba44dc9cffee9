//! A run over a surface of the user's: the baseline's random disk with a defect, a
//! Gaussian bump 8 nm high on the trailing pad's track, written as a `HeightField` and
//! run through `Disk::custom`. The same disk without the defect runs beside it.
//!
//! Run: `cargo run --release --example custom_surface`.

use std::sync::Arc;

use hdi_slider::{Disk, PadId, Params, Policy, Run, Simulation, SliderError, build_disk};
use hdi_surface::{HeightField, Sample, Surface};

/// A disk with a defect: a base surface (here the baseline's random one; a measured disk
/// read from a file would do) plus a bump s_b = A exp(−r²/w²) at (X0, Y0). The bump is
/// smooth, so the field's breakpoints are the base grid's cell edges, which it reports
/// for the adaptive policy to land on.
struct WithDefect {
    base: Arc<Surface>,
    /// Height of the bump A \[m\].
    height: f64,
    /// Its centre (X0, Y0) on the disk \[m\].
    centre: (f64, f64),
    /// Its width w \[m\].
    width: f64,
}

impl HeightField for WithDefect {
    fn sample(&self, x: f64, y: f64) -> Sample {
        let s = self.base.sample(x, y);
        let (dx, dy) = (x - self.centre.0, y - self.centre.1);
        let w2 = self.width * self.width;
        let b = self.height * (-(dx * dx + dy * dy) / w2).exp();
        Sample {
            height: s.height + b,
            slope_x: s.slope_x - 2.0 * dx / w2 * b,
            slope_y: s.slope_y - 2.0 * dy / w2 * b,
        }
    }

    fn breakpoint_spacing(&self) -> Option<(f64, f64)> {
        self.base.breakpoint_spacing()
    }
}

fn report(name: &str, run: &Run) {
    let s = &run.summary;
    let pad1 = run
        .regime_changes
        .iter()
        .filter(|c| c.pad == PadId::ALL[0])
        .count();
    println!(
        "{name:<22} z1max {:+8.4} nm at {:7.2} µs, max contact pressure {:6.2} MPa, \
         {} regime changes of pad 1; {} steps, {} right-hand sides",
        s.z1max * 1e9,
        s.z1max_time * 1e6,
        s.max_contact_pressure * 1e-6,
        pad1,
        s.work.steps,
        s.work.rhs_calls,
    );
}

fn main() -> Result<(), SliderError> {
    // The baseline (λ* = 10, σ = 1 nm), 0.5 ms with statistics over the last 0.3 ms,
    // error-controlled steps.
    let mut p = Params::paper_baseline();
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 0.5e-3;
    p.solver.settle_time = 0.2e-3;
    let Disk::Grid(base) = build_disk(&p)? else {
        unreachable!("the baseline's disk is a random grid")
    };
    let base = Arc::new(base);

    // Pad 1 (the head, at body x = −0.5 mm, y = 0) is over disk X = −0.5 mm + V t: it
    // meets a bump at X0 = 2.5 mm at t = 0.3 ms, inside the window. The leading pads
    // run 0.4 mm to either side of it, clear of a bump 15 µm wide.
    let (v, x1) = (p.disk.velocity, p.slider.pads[0].x);
    let defect = WithDefect {
        base: Arc::clone(&base),
        height: 8e-9,
        centre: (2.5e-3, 0.0),
        width: 15e-6,
    };
    let t_hit = (defect.centre.0 - x1) / v;

    let plain = Simulation::with_disk(p.clone(), Disk::custom(Arc::clone(&base)))?.run()?;
    let bumped = Simulation::with_disk(p, Disk::custom(defect))?.run()?;
    println!("pad 1 reaches the defect at {:.2} µs", t_hit * 1e6);
    report("random disk", &plain);
    report("random disk + defect", &bumped);

    // The defect throws pad 1 out of the film, far higher than the plain disk ever
    // does, and its maximum comes in the 50 µs after the crossing.
    let (a, b) = (&plain.summary, &bumped.summary);
    assert!(b.z1max > 2.0 * a.z1max, "{:e} vs {:e}", b.z1max, a.z1max);
    assert!(
        b.z1max_time > t_hit && b.z1max_time < t_hit + 50e-6,
        "z1max at {} s",
        b.z1max_time
    );
    Ok(())
}
