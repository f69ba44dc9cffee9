//! What the power law of Table I leaves out: the uncertainty of its coefficients
//! (bootstrap), the scatter of a response between the seeds of one design point
//! (quantiles, the probability of leaving the film), fits on per-point statistics, the
//! partial residuals that show where the power law bends, and a response surface with
//! quadratic and interaction terms in the logarithms that measures how much it bends.

use std::collections::BTreeMap;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::regression::{Filter, Regression, fit_power_law, ols};
use crate::{Factor, RunRecord, StudyError};

/// The samples `(x, y)` of `response` over the runs that pass `filter`: the eight
/// factor values and a finite, positive response (the runs the fit takes).
#[must_use]
pub fn samples(records: &[RunRecord], response: &str, filter: &Filter) -> Vec<([f64; 8], f64)> {
    let bounded = *filter != Filter::NONE;
    records
        .iter()
        .filter_map(|r| {
            let o = r.outputs()?;
            if bounded {
                let z = o.get("z1max").unwrap_or(f64::NAN);
                if !(z > filter.z1max_min && z < filter.z1max_max) {
                    return None;
                }
            }
            let y = o.get(response)?;
            (y.is_finite() && y > 0.0).then_some((r.values, y))
        })
        .collect()
}

/// A percentile interval \[lo, hi\] of a statistic.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// The bootstrap of a power-law fit: percentile intervals of every exponent and of R,
/// from refits on the samples drawn with replacement (Efron & Tibshirani, *An
/// Introduction to the Bootstrap*, 1993, ch. 13).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bootstrap {
    /// Resamples drawn.
    pub resamples: usize,
    /// Resamples whose refit failed (a degenerate draw) and were left out.
    pub failed: usize,
    /// Coverage of the intervals, e.g. 0.95.
    pub level: f64,
    /// Seed of the resampling (ChaCha8).
    pub seed: u64,
    /// The interval of each fitted exponent, in the order of the fit's coefficients.
    pub coefficients: Vec<(Factor, Interval)>,
    /// The interval of R.
    pub r: Interval,
}

/// The `q`-quantile of sorted values (linear between order statistics, Hyndman & Fan
/// type 7, as NumPy's default).
#[must_use]
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * q.clamp(0.0, 1.0);
    let (i, f) = (h.floor() as usize, h - h.floor());
    let j = (i + 1).min(sorted.len() - 1);
    sorted[i] + f * (sorted[j] - sorted[i])
}

/// Bootstraps the power-law fit of `samples` for `response`: `resamples` refits on
/// draws of as many samples with replacement, from a `ChaCha8Rng` seeded with `seed`;
/// intervals at coverage `level` (e.g. 0.95: the 2.5 % and 97.5 % percentiles).
///
/// # Errors
/// As [`fit_power_law`] for the fit on all the samples; a refit that fails on a draw
/// is counted in [`Bootstrap::failed`].
pub fn bootstrap(
    samples: &[([f64; 8], f64)],
    response: &str,
    resamples: usize,
    level: f64,
    seed: u64,
) -> Result<Bootstrap, StudyError> {
    let full = fit_power_law(samples, response)?;
    let n = samples.len();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut coefs: Vec<Vec<f64>> = vec![Vec::with_capacity(resamples); full.coefficients.len()];
    let mut rs = Vec::with_capacity(resamples);
    let mut failed = 0;
    let mut draw = Vec::with_capacity(n);
    for _ in 0..resamples {
        draw.clear();
        draw.extend((0..n).map(|_| samples[rng.random_range(0..n)]));
        match fit_power_law(&draw, response) {
            Ok(fit) if fit.coefficients.len() == full.coefficients.len() => {
                for (slot, c) in coefs.iter_mut().zip(&fit.coefficients) {
                    slot.push(c.value);
                }
                rs.push(fit.r);
            }
            _ => failed += 1,
        }
    }
    let tail = 0.5 * (1.0 - level);
    let interval = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        Interval {
            lo: quantile(v, tail),
            hi: quantile(v, 1.0 - tail),
        }
    };
    Ok(Bootstrap {
        resamples,
        failed,
        level,
        seed,
        coefficients: full
            .coefficients
            .iter()
            .zip(coefs.iter_mut())
            .map(|(c, v)| (c.factor, interval(v)))
            .collect(),
        r: interval(&mut rs),
    })
}

/// The runs of one design point (equal factor values): a response's distribution over
/// the point's seeds.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Point {
    /// The eight factor values, SI.
    pub values: [f64; 8],
    /// Runs of the point that finished.
    pub runs: usize,
    /// Median of the response over the point's runs.
    pub median: f64,
    /// Its 10 % quantile.
    pub q10: f64,
    /// Its 90 % quantile.
    pub q90: f64,
    /// The mean of ln y over the runs with a positive response (the geometric
    /// mean's logarithm); NaN when none has one.
    pub mean_ln: f64,
    /// Fraction of the point's runs with a response above `threshold` (for z1max
    /// over the film thickness h: the probability that pad 1 leaves the film).
    pub above: f64,
}

/// Groups the finished runs by design point (factor values equal bit for bit) and
/// summarises `response` over each point's seeds; `threshold(values)` gives the level
/// whose exceedance [`Point::above`] counts (e.g. the run's film thickness h).
#[must_use]
pub fn points(
    records: &[RunRecord],
    response: &str,
    threshold: impl Fn(&[f64; 8]) -> f64,
) -> Vec<Point> {
    let mut groups: BTreeMap<[u64; 8], Vec<f64>> = BTreeMap::new();
    for r in records {
        if let Some(y) = r.output(response)
            && y.is_finite()
        {
            groups
                .entry(r.values.map(f64::to_bits))
                .or_default()
                .push(y);
        }
    }
    groups
        .into_iter()
        .map(|(bits, mut ys)| {
            let values = bits.map(f64::from_bits);
            ys.sort_by(f64::total_cmp);
            let positive: Vec<f64> = ys.iter().copied().filter(|&y| y > 0.0).collect();
            let level = threshold(&values);
            Point {
                values,
                runs: ys.len(),
                median: quantile(&ys, 0.5),
                q10: quantile(&ys, 0.1),
                q90: quantile(&ys, 0.9),
                mean_ln: if positive.is_empty() {
                    f64::NAN
                } else {
                    positive.iter().map(|y| y.ln()).sum::<f64>() / positive.len() as f64
                },
                above: ys.iter().filter(|&&y| y > level).count() as f64 / ys.len() as f64,
            }
        })
        .collect()
}

/// Which per-point statistic a fit on replicated points uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatistic {
    /// The median over the point's seeds.
    Median,
    /// exp of the mean of ln y (the geometric mean).
    MeanLn,
}

/// The power-law fit of one statistic per design point, over the points whose
/// statistic is positive and (for z1max) between `filter`'s bounds.
///
/// # Errors
/// As [`fit_power_law`].
pub fn fit_points(
    points: &[Point],
    response: &str,
    statistic: PointStatistic,
    filter: &Filter,
) -> Result<Regression, StudyError> {
    let on_z1max = response == "z1max" && *filter != Filter::NONE;
    let samples: Vec<([f64; 8], f64)> = points
        .iter()
        .filter_map(|p| {
            let y = match statistic {
                PointStatistic::Median => p.median,
                PointStatistic::MeanLn => p.mean_ln.exp(),
            };
            let kept = y.is_finite()
                && y > 0.0
                && (!on_z1max || (y > filter.z1max_min && y < filter.z1max_max));
            kept.then_some((p.values, y))
        })
        .collect();
    fit_power_law(&samples, response)
}

/// The partial residuals of a power-law fit against one factor: for each sample,
/// ln x_j and e + a_j ln x_j (e the fit's residual), whose scatter about a line of
/// slope a_j shows whether the factor's effect is a power law (a straight band) or
/// bends (Larsen & McCleary, Technometrics 14, 1972).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PartialResiduals {
    /// The factor.
    pub factor: Factor,
    /// Its exponent a_j in the fit.
    pub exponent: f64,
    /// (ln x_j, e + a_j ln x_j) per sample.
    pub points: Vec<(f64, f64)>,
}

/// The partial residuals of every fitted factor of `fit` over `samples` (the same
/// samples the fit was made on).
#[must_use]
pub fn partial_residuals(fit: &Regression, samples: &[([f64; 8], f64)]) -> Vec<PartialResiduals> {
    let predicted = |x: &[f64; 8]| {
        fit.intercept
            + fit
                .coefficients
                .iter()
                .map(|c| c.value * x[c.factor.index()].ln())
                .sum::<f64>()
    };
    fit.coefficients
        .iter()
        .map(|c| PartialResiduals {
            factor: c.factor,
            exponent: c.value,
            points: samples
                .iter()
                .map(|(x, y)| {
                    let lx = x[c.factor.index()].ln();
                    (lx, y.ln() - predicted(x) + c.value * lx)
                })
                .collect(),
        })
        .collect()
}

/// One term of a response surface in the logarithms u_i = ln x_i.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Term {
    /// u_i.
    Linear(Factor),
    /// u_i².
    Square(Factor),
    /// u_i u_j.
    Interaction(Factor, Factor),
}

impl Term {
    fn value(self, x: &[f64; 8]) -> f64 {
        let u = |f: Factor| x[f.index()].ln();
        match self {
            Term::Linear(f) => u(f),
            Term::Square(f) => u(f) * u(f),
            Term::Interaction(f, g) => u(f) * u(g),
        }
    }

    /// `ln σ`, `(ln σ)²`, `ln σ·ln V`.
    #[must_use]
    pub fn label(self) -> String {
        match self {
            Term::Linear(f) => format!("ln {}", f.symbol()),
            Term::Square(f) => format!("(ln {})²", f.symbol()),
            Term::Interaction(f, g) => format!("ln {}·ln {}", f.symbol(), g.symbol()),
        }
    }
}

/// How much of the misfit of the power law a second-order surface in the logarithms
/// takes up, and which of its terms do.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Surface {
    /// Samples fitted.
    pub n: usize,
    /// R of the power law (the linear terms alone).
    pub r_linear: f64,
    /// R of the full surface (linear, squares and interactions of the varying factors).
    pub r_full: f64,
    /// Each second-order term, with the R² it adds to the power law alone, sorted by
    /// that gain, largest first.
    pub gains: Vec<(Term, f64)>,
}

/// Fits the power law and the full second-order surface in the logarithms to
/// `samples`, and the gain in R² of each second-order term added alone to the power
/// law.
///
/// # Errors
/// [`StudyError::TooFewRuns`] when the samples cannot carry the full surface (it needs
/// more samples than terms + 1), [`StudyError::RankDeficient`] for a surface the design
/// cannot resolve (two levels per factor cannot fit a square), and the errors of
/// [`fit_power_law`].
pub fn surface(samples: &[([f64; 8], f64)], response: &str) -> Result<Surface, StudyError> {
    let linear_fit = fit_power_law(samples, response)?;
    let varying: Vec<Factor> = linear_fit.coefficients.iter().map(|c| c.factor).collect();
    let linear: Vec<Term> = varying.iter().map(|&f| Term::Linear(f)).collect();
    let mut second = Vec::new();
    for (i, &f) in varying.iter().enumerate() {
        second.push(Term::Square(f));
        for &g in &varying[i + 1..] {
            second.push(Term::Interaction(f, g));
        }
    }
    let ln_y: Vec<f64> = samples.iter().map(|(_, y)| y.ln()).collect();
    let column = |t: Term| -> Vec<f64> { samples.iter().map(|(x, _)| t.value(x)).collect() };
    let fit_terms = |terms: &[Term]| -> Result<f64, StudyError> {
        let p = terms.len();
        if samples.len() < p + 2 {
            return Err(StudyError::TooFewRuns {
                response: response.to_owned(),
                usable: samples.len(),
                needed: p + 2,
            });
        }
        let cols: Vec<Vec<f64>> = terms.iter().map(|&t| column(t)).collect();
        let fit = ols(&cols, &ln_y).map_err(|rank| StudyError::RankDeficient {
            response: response.to_owned(),
            rank,
            columns: p,
            factors: terms
                .iter()
                .map(|t| t.label())
                .collect::<Vec<_>>()
                .join(", "),
        })?;
        Ok(fit.r())
    };
    let all: Vec<Term> = linear.iter().chain(&second).copied().collect();
    let r_full = fit_terms(&all)?;
    let r2_linear = linear_fit.r * linear_fit.r;
    let mut gains = Vec::with_capacity(second.len());
    for &t in &second {
        let mut terms = linear.clone();
        terms.push(t);
        let r = fit_terms(&terms)?;
        gains.push((t, r * r - r2_linear));
    }
    gains.sort_by(|a, b| b.1.total_cmp(&a.1));
    Ok(Surface {
        n: samples.len(),
        r_linear: linear_fit.r,
        r_full,
        gains,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Baseline, latin_hypercube};

    /// Samples of y = exp(a ln σ + b (ln λ*)² + c ln σ ln V), exact.
    fn curved(n: usize, a: f64, b: f64, c: f64) -> Vec<([f64; 8], f64)> {
        let ranges: Vec<_> = [Factor::Rms, Factor::LambdaStar, Factor::Velocity]
            .iter()
            .map(|&f| (f, f.range()))
            .collect();
        let base = Baseline::model();
        latin_hypercube(1, n, &ranges, 2)
            .unwrap()
            .iter()
            .map(|r| {
                let x = r.all_values(&base);
                let (s, l, v) = ((x[0] / 1e-9).ln(), (x[2] / 10.0).ln(), (x[1] / 10.0).ln());
                (x, (a * s + b * l * l + c * s * v).exp() * 1e-9)
            })
            .collect()
    }

    #[test]
    fn the_surface_finds_the_terms_that_bend_the_power_law() {
        let s = curved(200, 2.0, -0.8, 0.6);
        let fit = surface(&s, "z1max").unwrap();
        // The law is exactly second order in the logs: the full surface fits it to
        // round-off, the power law does not.
        assert!(fit.r_full > 1.0 - 1e-12, "{}", fit.r_full);
        assert!(fit.r_linear < 0.999, "{}", fit.r_linear);
        let top: Vec<Term> = fit.gains.iter().take(2).map(|g| g.0).collect();
        assert!(top.contains(&Term::Square(Factor::LambdaStar)), "{top:?}");
        assert!(
            top.contains(&Term::Interaction(Factor::Rms, Factor::Velocity)),
            "{top:?}"
        );
    }

    #[test]
    fn a_pure_power_law_gains_nothing_and_its_partial_residuals_are_lines() {
        let s = curved(60, 2.0, 0.0, 0.0);
        let fit = fit_power_law(&s, "z1max").unwrap();
        for pr in partial_residuals(&fit, &s) {
            // e = 0 to round-off: the partial residual is a_j ln x_j plus a constant.
            let offset = pr.points[0].1 - pr.exponent * pr.points[0].0;
            for &(lx, v) in &pr.points {
                assert!((v - pr.exponent * lx - offset).abs() < 1e-9, "{pr:?}");
            }
        }
        let surf = surface(&s, "z1max").unwrap();
        assert!(surf.gains.iter().all(|g| g.1.abs() < 1e-9));
    }

    #[test]
    fn bootstrap_intervals_cover_the_truth_and_shrink_with_n() {
        // y = σ² × lognormal noise of 0.3: the exponent's interval holds 2 and narrows
        // roughly as 1/√n.
        let noisy = |n: usize, seed: u64| -> Vec<([f64; 8], f64)> {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            curved(n, 2.0, 0.0, 0.0)
                .into_iter()
                .map(|(x, y)| {
                    let e: f64 = rand_distr::Distribution::sample(
                        &rand_distr::Normal::new(0.0, 0.3).unwrap(),
                        &mut rng,
                    );
                    (x, y * e.exp())
                })
                .collect()
        };
        let small = bootstrap(&noisy(40, 1), "z1max", 400, 0.95, 9).unwrap();
        let large = bootstrap(&noisy(640, 1), "z1max", 400, 0.95, 9).unwrap();
        let width = |b: &Bootstrap| b.coefficients[0].1.hi - b.coefficients[0].1.lo;
        let c = large.coefficients[0].1;
        assert!(c.lo < 2.0 && 2.0 < c.hi, "{c:?}");
        // √(640/40) = 4; sampling noise of the interval ends: a factor 2.5 to 6.5.
        let ratio = width(&small) / width(&large);
        assert!((2.5..6.5).contains(&ratio), "{ratio}");
        assert_eq!(small.failed, 0);
        // Seeded: the same intervals again.
        assert_eq!(
            bootstrap(&noisy(40, 1), "z1max", 400, 0.95, 9).unwrap(),
            small
        );
    }

    #[test]
    fn quantiles_are_numpy_s_default() {
        let v = [1.0, 2.0, 3.0, 4.0];
        // Type 7: h = (n − 1) q, between order statistics; a few ulps of round-off.
        for (q, want) in [(0.5, 2.5), (0.1, 1.3), (0.0, 1.0), (1.0, 4.0)] {
            assert!((quantile(&v, q) - want).abs() < 1e-15, "{q}");
        }
        assert!((quantile(&[7.0], 0.9) - 7.0).abs() < 1e-15);
    }
}
