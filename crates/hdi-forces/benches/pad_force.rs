//! Cost of one pad's force evaluation in each regime, and of the bridge's laws.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_forces::{ContactLaw, Meniscus, PadLaw, RuptureCriterion, Tilt, contact_damping};

fn pad_force(c: &mut Criterion) {
    let meniscus = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap();
    let k = 4.168e5; // k_d [N/m], the paper's
    let contact = ContactLaw::Linear {
        stiffness: k,
        damping: contact_damping(0.1, k, 1.6e-6),
    };
    let pad = PadLaw::new(
        meniscus,
        contact,
        0.3,
        [10.0, 0.0],
        Tilt::Vertical,
        RuptureCriterion::Neck,
    )
    .unwrap();
    let tilted = PadLaw::new(
        meniscus,
        contact,
        0.3,
        [10.0, 0.0],
        Tilt::ConvectedFoot,
        RuptureCriterion::Neck,
    )
    .unwrap();
    let bridged = pad.initial_state(0.0);
    let dry = pad.initial_state(10e-9);
    for (name, law, gap, state) in [
        ("force flying", &pad, 10e-9, &dry),
        ("force diving", &pad, 1e-9, &bridged),
        ("force contacting", &pad, -4e-9, &bridged),
        ("force jumping", &pad, 50e-9, &bridged),
        ("force jumping-tilted", &tilted, 50e-9, &bridged),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| black_box(law).force(black_box(gap), black_box(-1e-3), state, 1e-8))
        });
    }
    c.bench_function("switching 3", |b| {
        b.iter(|| black_box(&pad).switching(black_box(50e-9), &bridged))
    });
    c.bench_function("decay 1", |b| {
        b.iter(|| black_box(&meniscus).decay(black_box(50e-9)))
    });
    c.bench_function("rupture_distance neck", |b| {
        b.iter(|| black_box(&meniscus).rupture_distance(RuptureCriterion::Neck))
    });
}

criterion_group!(benches, pad_force);
criterion_main!(benches);
