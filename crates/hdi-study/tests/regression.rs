//! The log-log regression against synthetic power laws with known exponents.

use std::sync::Arc;

use hdi_study::{
    Baseline, Factor, Filter, Fingerprint, Outputs, Response, RunRecord, StudyError, fit_power_law,
    grid, latin_hypercube, regress,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// The paper's Table I exponents for z1max, as the truth.
fn truth() -> [f64; 8] {
    Factor::ALL.map(|f| f.paper_coefficient(Response::Z1max))
}

/// `n` samples of `y = 1e-9 Π (x_i/x_i0)^{a_i} · exp(ε)`, ε ~ N(0, s²),
/// over a Latin hypercube of model.md §10's ranges.
fn samples(n: usize, s: f64, seed: u64) -> Vec<([f64; 8], f64)> {
    let ranges: Vec<_> = Factor::ALL.iter().map(|&f| (f, f.range())).collect();
    let b = Baseline::model();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let noise = Normal::new(0.0, s).unwrap();
    latin_hypercube(seed, n, &ranges, seed)
        .unwrap()
        .iter()
        .map(|r| {
            let x = r.all_values(&b);
            let ln_y = (1e-9_f64).ln()
                + Factor::ALL
                    .iter()
                    .map(|&f| truth()[f.index()] * (x[f.index()] / f.baseline()).ln())
                    .sum::<f64>()
                + if s > 0.0 { noise.sample(&mut rng) } else { 0.0 };
            (x, ln_y.exp())
        })
        .collect()
}

#[test]
fn noiseless_power_law_is_recovered_to_round_off() {
    let fit = fit_power_law(&samples(40, 0.0, 1), "z1max").unwrap();
    assert_eq!((fit.n, fit.dof, fit.coefficients.len()), (40, 31, 8));
    for c in &fit.coefficients {
        // ln x up to |21| and ln y up to ~|60|: round-off of a well-conditioned
        // 40×8 least-squares problem is ~1e-13 on exponents of order 1.
        assert!((c.value - truth()[c.factor.index()]).abs() < 1e-11, "{c:?}");
        assert!(c.std_error < 1e-11, "{c:?}");
    }
    // R = √(1 − RSS/TSS) with RSS at round-off: 1 to double precision.
    assert!((fit.r - 1.0).abs() < 1e-12, "{}", fit.r);
    // a_0 = ln(1e-9) − Σ a_i ln x_i0.
    let a0 = (1e-9_f64).ln()
        - Factor::ALL
            .iter()
            .map(|&f| truth()[f.index()] * f.baseline().ln())
            .sum::<f64>();
    assert!(
        (fit.intercept - a0).abs() < 1e-9,
        "{} vs {a0}",
        fit.intercept
    );
    // Normalised by the largest magnitude, the rms's 3.37.
    let rms = fit.coefficient(Factor::Rms).unwrap();
    assert!((rms.normalized - 1.0).abs() < 1e-12);
    let load = fit.coefficient(Factor::Load).unwrap();
    assert!((load.normalized - (-0.21 / 3.37)).abs() < 1e-11);
}

#[test]
fn noisy_power_law_is_recovered_within_three_standard_errors() {
    let s = 0.3; // lognormal noise, a factor e^0.3 ≈ 1.35 per run
    let fit = fit_power_law(&samples(300, s, 2), "z1max").unwrap();
    for c in &fit.coefficients {
        let t = truth()[c.factor.index()];
        assert!((c.value - t).abs() < 3.0 * c.std_error, "{c:?} vs {t}");
    }
    // σ̂²·dof/s² ~ χ²(dof): σ̂/s has a relative sd of 1/√(2·291) ≈ 4 %, so
    // 15 % is 3.6 sd.
    assert!(
        (fit.residual_std / s - 1.0).abs() < 0.15,
        "{}",
        fit.residual_std
    );
    assert!(fit.r > 0.9 && fit.r < 1.0, "{}", fit.r);
}

#[test]
fn standard_errors_match_the_scatter_of_repeated_fits() {
    // The same design, M independent noise draws: the sample sd of each
    // exponent must match the mean reported standard error. With M = 100 the
    // sample sd has a relative sd of 1/√(2M) ≈ 7 %: 25 % is 3.5 sd.
    let (m, n, s) = (100, 60, 0.2);
    let design = samples(n, 0.0, 3);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let noise = Normal::new(0.0, s).unwrap();
    let mut values = vec![Vec::new(); 8];
    let mut ses = [0.0; 8];
    for _ in 0..m {
        let noisy: Vec<_> = design
            .iter()
            .map(|&(x, y)| (x, y * f64::exp(noise.sample(&mut rng))))
            .collect();
        let fit = fit_power_law(&noisy, "z1max").unwrap();
        for c in &fit.coefficients {
            values[c.factor.index()].push(c.value);
            ses[c.factor.index()] += c.std_error / m as f64;
        }
    }
    for f in Factor::ALL {
        let v = &values[f.index()];
        let mean = v.iter().sum::<f64>() / m as f64;
        let sd = (v.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / (m - 1) as f64).sqrt();
        let se = ses[f.index()];
        assert!((sd / se - 1.0).abs() < 0.25, "{f}: sd {sd}, se {se}");
        // And the estimator is unbiased: the mean within 4 sd/√M of the truth.
        assert!(
            (mean - truth()[f.index()]).abs() < 4.0 * sd / (m as f64).sqrt(),
            "{f}: {mean}"
        );
    }
}

#[test]
fn constant_factors_are_dropped_with_a_note() {
    // Only σ and V vary: six factors at the baseline.
    let b = Baseline::model().values();
    let samples: Vec<_> = [(0.5, 5.0), (1.0, 10.0), (2.0, 10.0), (1.0, 31.0)]
        .into_iter()
        .map(|(s, v): (f64, f64)| {
            let mut x = b;
            x[0] = s * 1e-9;
            x[1] = v;
            (x, 1e-9 * s.powi(3) * v.sqrt())
        })
        .collect();
    let fit = fit_power_law(&samples, "z1max").unwrap();
    let kept: Vec<Factor> = fit.coefficients.iter().map(|c| c.factor).collect();
    assert_eq!(kept, [Factor::Rms, Factor::Velocity]);
    assert_eq!(fit.dropped.len(), 6);
    assert_eq!(fit.dropped[0].factor, Factor::LambdaStar);
    assert!(fit.dropped[0].note.contains("constant"));
    assert!(
        fit.coefficients
            .iter()
            .all(|c| c.value.is_finite() && c.std_error.is_finite())
    );
}

#[test]
fn collinear_factors_are_a_typed_error() {
    // m ∝ σ²: the two exponents cannot be told apart.
    let mut s = samples(30, 0.1, 5);
    for (x, _) in &mut s {
        x[Factor::Mass.index()] = 1.6e-6 * (x[0] / 1e-9).powi(2);
    }
    let e = fit_power_law(&s, "z1max").unwrap_err();
    assert!(
        matches!(
            e,
            StudyError::RankDeficient {
                rank: 7,
                columns: 8,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn too_few_runs_is_a_typed_error() {
    let e = fit_power_law(&samples(9, 0.1, 6), "z1max").unwrap_err();
    assert!(
        matches!(
            e,
            StudyError::TooFewRuns {
                usable: 9,
                needed: 10,
                ..
            }
        ),
        "{e}"
    );
}

/// A record with outputs z1max = `z` and max_contact_pressure = `p`.
fn record(i: usize, x: [f64; 8], z: f64, p: f64) -> RunRecord {
    let names: Arc<[String]> =
        Arc::from(vec!["z1max".to_owned(), "max_contact_pressure".to_owned()]);
    RunRecord {
        index: i,
        seed: i as u64,
        fingerprint: Fingerprint(i as u64),
        values: x,
        result: Ok(Outputs::new(names, vec![z, p]).unwrap()),
        wall_time: 0.0,
    }
}

#[test]
fn the_filter_keeps_0_to_10_nm_and_counts_the_rest() {
    let base = samples(20, 0.1, 7);
    let mut records: Vec<RunRecord> = base
        .iter()
        .enumerate()
        .map(|(i, &(x, y))| record(i, x, y.min(9e-9), 4e7))
        .collect();
    let set = |r: &mut RunRecord, z: f64, p: f64| *r = record(r.index, r.values, z, p);
    set(&mut records[0], -1.35e-11, 4e7); // complete contact
    set(&mut records[1], 10e-9, 4e7); // the bound itself: out
    set(&mut records[2], 22.7e-9, 4e7);
    set(&mut records[3], 5e-9, 0.0); // no contact pressure: no logarithm
    records[4].result = Err("chattering".into());
    let pressure = Response::ContactPressure.name();
    let fit = regress(&records, pressure, &Filter::default()).unwrap_err();
    // The pressure is constant over the kept runs: no correlation to speak of.
    assert!(matches!(fit, StudyError::Config { .. }), "{fit}");
    let z = regress(&records, "z1max", &Filter::default());
    // 20 − 1 failed − 3 outside: 16 runs (run 3's zero pressure does not
    // matter to the z1max fit), 8 varying factors, 7 dof.
    let z = z.unwrap();
    assert_eq!((z.n, z.dof), (16, 7));
    assert_eq!(
        (
            z.excluded.failed,
            z.excluded.outside_filter,
            z.excluded.non_positive_response
        ),
        (1, 3, 0)
    );
    let p = {
        let mut r = records.clone();
        for (k, rec) in r.iter_mut().enumerate() {
            if let Some(z) = rec.output("z1max")
                && rec.output(pressure).is_some_and(|p| p > 0.0)
            {
                *rec = record(k, rec.values, z, 4e7 * (1.0 + k as f64));
            }
        }
        regress(&r, pressure, &Filter::default()).unwrap()
    };
    // The same 16, less run 3 whose pressure has no logarithm.
    assert_eq!((p.n, p.excluded.non_positive_response), (15, 1));
    // A response the runs do not record has no usable run.
    let e = regress(&records, "jumping_fraction", &Filter::default()).unwrap_err();
    assert!(matches!(e, StudyError::TooFewRuns { usable: 0, .. }), "{e}");
}

#[test]
fn a_design_that_varies_nothing_is_a_typed_error_not_a_panic() {
    // A grid of one level, three replicates: three runs, no factor varies.
    let runs = grid(1, Factor::LambdaStar, &[10.0], None, 3).unwrap();
    let b = Baseline::model();
    let records: Vec<RunRecord> = runs
        .iter()
        .map(|r| {
            record(
                r.index,
                r.all_values(&b),
                (1.0 + r.index as f64) * 1e-9,
                4e7,
            )
        })
        .collect();
    let e = regress(&records, "z1max", &Filter::default()).unwrap_err();
    assert!(
        matches!(e, StudyError::NothingVaries { usable: 3, .. }),
        "{e}"
    );
    // Every run failed: nothing to fit, said so.
    let failed: Vec<RunRecord> = records
        .into_iter()
        .map(|mut r| {
            r.result = Err("chattering".into());
            r
        })
        .collect();
    let e = regress(&failed, "z1max", &Filter::default()).unwrap_err();
    assert!(matches!(e, StudyError::TooFewRuns { usable: 0, .. }), "{e}");
    assert!(e.to_string().contains("0 runs to fit"), "{e}");
}
