//! The hot loop: one Gill step of a 6-state linear system, and a 1e6-step fixed-step run, each beside a hand-written loop over plain `[f64; 6]` arrays doing the same arithmetic.

use criterion::{Criterion, criterion_group, criterion_main};
use hdi_ode::{
    GILL_A, GILL_B, GillForm, Stepper, StepperOptions, System, gill_step, gill_step_register,
};
use nalgebra::SVector;
use std::hint::black_box;

type A6 = [[f64; 6]; 6];

/// Three masses on springs in a chain, lightly damped: y = (x1, x2, x3, v1, v2, v3).
fn chain() -> A6 {
    let (k, c) = (1.0, 0.01);
    let mut a = [[0.0; 6]; 6];
    for i in 0..3 {
        a[i][i + 3] = 1.0;
        a[i + 3][i] = -2.0 * k;
        a[i + 3][i + 3] = -c;
        if i > 0 {
            a[i + 3][i - 1] = k;
        }
        if i < 2 {
            a[i + 3][i + 1] = k;
        }
    }
    a
}

struct Linear(A6);

impl System<6> for Linear {
    #[inline]
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 6>) -> SVector<f64, 6> {
        let mut d = SVector::<f64, 6>::zeros();
        for i in 0..6 {
            let mut s = 0.0;
            for j in 0..6 {
                s += self.0[i][j] * y[j];
            }
            d[i] = s;
        }
        d
    }
}

#[inline]
fn rhs_plain(a: &A6, y: &[f64; 6]) -> [f64; 6] {
    let mut d = [0.0; 6];
    for i in 0..6 {
        let mut s = 0.0;
        for j in 0..6 {
            s += a[i][j] * y[j];
        }
        d[i] = s;
    }
    d
}

/// Gill's step by hand, the same operations as `gill_step` (k-form, model.md §8).
#[inline]
fn step_plain(a: &A6, y: &[f64; 6], h: f64) -> [f64; 6] {
    let f1 = rhs_plain(a, y);
    let k1: [f64; 6] = std::array::from_fn(|i| f1[i] * h);
    let y2: [f64; 6] = std::array::from_fn(|i| y[i] + k1[i] * GILL_A[1][0]);
    let f2 = rhs_plain(a, &y2);
    let k2: [f64; 6] = std::array::from_fn(|i| f2[i] * h);
    let y3: [f64; 6] = std::array::from_fn(|i| y[i] + k1[i] * GILL_A[2][0] + k2[i] * GILL_A[2][1]);
    let f3 = rhs_plain(a, &y3);
    let k3: [f64; 6] = std::array::from_fn(|i| f3[i] * h);
    let y4: [f64; 6] = std::array::from_fn(|i| y[i] + k2[i] * GILL_A[3][1] + k3[i] * GILL_A[3][2]);
    let f4 = rhs_plain(a, &y4);
    let k4: [f64; 6] = std::array::from_fn(|i| f4[i] * h);
    std::array::from_fn(|i| {
        y[i] + k1[i] * GILL_B[0] + k2[i] * GILL_B[1] + k3[i] * GILL_B[2] + k4[i] * GILL_B[3]
    })
}

const Y0: [f64; 6] = [1.0, 0.0, -0.5, 0.0, 0.3, 0.0];
const H: f64 = 1e-3;
const RUN: usize = 1_000_000;

fn bench_step(c: &mut Criterion) {
    let mut sys = Linear(chain());
    let y0 = SVector::<f64, 6>::from_column_slice(&Y0);
    c.bench_function("gill_step 6", |b| {
        b.iter(|| gill_step(black_box(&mut sys), 0.0, black_box(&y0), black_box(H)))
    });
    c.bench_function("gill_step_register 6", |b| {
        b.iter(|| {
            let (mut y, mut q) = (*black_box(&y0), SVector::<f64, 6>::zeros());
            gill_step_register(black_box(&mut sys), 0.0, &mut y, &mut q, black_box(H));
            (y, q)
        })
    });
    let a = chain();
    c.bench_function("hand_written_step 6", |b| {
        b.iter(|| step_plain(black_box(&a), black_box(&Y0), black_box(H)))
    });
}

fn bench_run(c: &mut Criterion) {
    let mut g = c.benchmark_group("run");
    g.sample_size(10);
    let mut sys = Linear(chain());
    let y0 = SVector::<f64, 6>::from_column_slice(&Y0);
    for (name, form) in [
        ("stepper_butcher 1e6", GillForm::Butcher),
        ("stepper_register 1e6", GillForm::Register),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let opts = StepperOptions {
                    form,
                    ..StepperOptions::default()
                };
                let mut s = Stepper::new(&mut sys, 0.0, y0, opts).unwrap();
                for _ in 0..RUN {
                    s.step(black_box(&mut sys), black_box(H)).unwrap();
                }
                *s.y()
            })
        });
    }
    g.bench_function("gill_step_loop 1e6", |b| {
        b.iter(|| {
            let mut y = y0;
            for _ in 0..RUN {
                y = gill_step(black_box(&mut sys), 0.0, &y, black_box(H));
            }
            y
        })
    });
    let a = chain();
    g.bench_function("hand_written_loop 1e6", |b| {
        b.iter(|| {
            let mut y = Y0;
            for _ in 0..RUN {
                y = step_plain(black_box(&a), &y, black_box(H));
            }
            y
        })
    });
    g.finish();
}

criterion_group!(benches, bench_step, bench_run);
criterion_main!(benches);
