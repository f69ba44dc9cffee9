//! The facade is enough: a program that depends on `hdi` alone runs a simulation and a
//! study, gets every crate's errors as one `hdi::Error`, and can move the main types
//! across threads as the docs say (issue 12).

use hdi::prelude::*;
use hdi::study::{
    MemorySink, RunResponse, StudySummary, grid, paper_responses, run_params, simulate_run,
    slider_study,
};

/// A short adaptive run: 40 µs, statistics over the last 20 µs.
fn short() -> Params {
    let mut p = hdi::baseline();
    p.solver.policy = Policy::Adaptive;
    p.solver.duration = 40e-6;
    p.solver.settle_time = 20e-6;
    p
}

#[test]
fn the_main_types_are_send_and_sync_as_documented() {
    fn send_sync<T: Send + Sync>() {}
    send_sync::<Params>();
    send_sync::<Simulation>();
    send_sync::<Run>();
    send_sync::<Summary>();
    send_sync::<Trajectory>();
    send_sync::<hdi::slider::RunReport>();
    send_sync::<hdi::slider::Disk>();
    send_sync::<hdi::surface::Surface>();
    send_sync::<hdi::surface::MovingAverage>();
    send_sync::<hdi::forces::PadLaw>();
    send_sync::<hdi::ode::Stepper<6>>();
    send_sync::<Design>();
    send_sync::<RunSpec>();
    send_sync::<TableOne>();
    send_sync::<StudySummary>();
    // Errors can cross threads and be boxed as `dyn Error + Send + Sync`.
    send_sync::<hdi::Error>();
    // The equations of motion keep their cache of the last pad kinematics in plain
    // fields (hdi_ode::System takes `&mut self`), so they are shared like the rest.
    send_sync::<hdi::slider::Tripad>();
}

#[test]
fn run_is_the_slider_s_simulation() {
    let p = short();
    let a = hdi::run(&p).unwrap();
    let b = hdi::slider::simulate(&p).unwrap();
    assert_eq!(a.summary.z1max.to_bits(), b.summary.z1max.to_bits());
    assert_eq!(a.summary, b.summary);
    assert_eq!(a.trajectory, b.trajectory);
}

#[test]
fn every_crate_s_error_is_an_hdi_error_with_the_same_words() {
    fn check(e: impl Into<hdi::Error> + std::fmt::Display) {
        let text = e.to_string();
        let wrapped: hdi::Error = e.into();
        // Transparent: the same one line.
        assert_eq!(wrapped.to_string(), text);
    }
    let mut p = short();
    p.slider.mass = -1.0;
    check(hdi::run(&p).map(|_| ()).unwrap_err());
    check(hdi::surface::Surface::flat(0, 4, 1e-6, 1e-6).unwrap_err());
    check(hdi::hertz::Material::new(-1.0, 0.3).unwrap_err());
    check(hdi::forces::Meniscus::new(-1.0, 0.025, 0.0, 2e-9).unwrap_err());
    check(
        hdi::ode::AdaptiveOptions::<1>::new(f64::NAN, nalgebra::SVector::repeat(1.0))
            .validate()
            .unwrap_err(),
    );
    check("7/3".parse::<Shard>().unwrap_err());
    check(hdi::config::load(None, &["slider.mas=1".to_owned()]).unwrap_err());
    // `?` converts.
    fn through_question_mark() -> Result<(), hdi::Error> {
        hdi::surface::Surface::flat(4, 0, 1e-6, 1e-6)?;
        Ok(())
    }
    assert!(matches!(
        through_question_mark(),
        Err(hdi::Error::Surface(_))
    ));
    // A wrapped error keeps its cause: the slider's invalid parameter behind the
    // config's error.
    let e: hdi::Error = hdi::config::load(None, &["slider.mass=-1".to_owned()])
        .unwrap_err()
        .into();
    let source = std::error::Error::source(&e).expect("the config error's cause");
    assert!(source.to_string().contains("slider.mass"), "{source}");
}

#[test]
fn a_study_runs_through_the_facade_and_its_runs_are_the_slider_s() {
    let params = short();
    let runs = grid(5, Factor::Rms, &[0.5e-9, 1.5e-9], None, 1).unwrap();
    let mut responses = paper_responses();
    // A response of our own: the fraction of the window pad 1 spends jumping.
    responses.push(RunResponse::new("jumping_fraction", |r| {
        r.summary.pads[0].regime_fractions[regime_index(Regime::Jumping)]
    }));
    let mut sink = MemorySink::default();
    let s = slider_study(&params, &runs, &responses)
        .unwrap()
        .threads(2)
        .unwrap()
        .run(&mut sink, |spec| simulate_run(&params, spec, &responses))
        .unwrap();
    assert_eq!((s.ok, s.failed), (2, 0));
    for (spec, record) in runs.iter().zip(&sink.records) {
        let direct = hdi::run(&run_params(&params, spec)).unwrap();
        assert_eq!(
            record.output("z1max").unwrap().to_bits(),
            direct.summary.z1max.to_bits()
        );
        assert_eq!(
            record.output("jumping_fraction").unwrap().to_bits(),
            direct.summary.pads[0].regime_fractions[3].to_bits()
        );
        assert_eq!(record.seed, spec.seed);
        assert_eq!(
            record.fingerprint,
            hdi::study::fingerprint(&run_params(&params, spec))
        );
    }
}
