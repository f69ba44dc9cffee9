//! A run that cannot go on ends in a typed error that says when and at which pad;
//! bad parameters are refused before any work (issue 6).

use hdi_slider::{Params, Policy, Simulation, SliderError, SurfaceKind};

#[test]
fn chattering_names_the_time_the_pad_and_the_function() {
    // A sinusoid on which the pads change regime every few µs, and a guard that allows
    // only 3 events per millisecond: the fourth event trips it.
    let mut p = Params::paper_baseline();
    p.surface.kind = SurfaceKind::Sinusoidal;
    p.surface.amplitude = 3e-9;
    p.surface.wavelength = 60e-6;
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 100e-6;
    p.solver.settle_time = 0.0;
    p.solver.chatter_max_events = 3;
    p.solver.chatter_window = 1e-3;
    let e = Simulation::new(p).unwrap().run().unwrap_err();
    let SliderError::Chattering {
        t,
        pad,
        function,
        count,
        window,
    } = e
    else {
        panic!("expected chattering, got {e}");
    };
    assert!(t > 0.0 && t < 100e-6, "t = {t}");
    assert!((1..=3).contains(&pad.number()));
    assert!(["lubricant surface", "disk surface", "rupture"].contains(&function));
    assert_eq!(count, 4);
    assert!((window - 1e-3).abs() < 1e-18);
    let text = SliderError::Chattering {
        t,
        pad,
        function,
        count,
        window,
    }
    .to_string();
    assert!(
        text.contains(&format!("on pad {}", pad.number())) && text.contains(function),
        "{text}"
    );
}

#[test]
fn bad_parameters_are_refused_before_the_disk_is_built() {
    let mut p = Params::paper_baseline();
    p.contact.damping_ratio = -0.1;
    let e = Simulation::new(p).unwrap_err();
    assert!(
        matches!(
            e,
            SliderError::InvalidParameter {
                field: "contact.damping_ratio",
                ..
            }
        ),
        "{e}"
    );
    let mut p = Params::paper_baseline();
    p.lubricant.contact_angle = std::f64::consts::PI;
    let e = Simulation::new(p).unwrap_err().to_string();
    assert!(
        e.contains("lubricant.contact_angle") && e.contains("[0, π)"),
        "{e}"
    );
}
