//! `analysis.md` and `analysis.json` of a study: where the power law of Table I holds
//! and where it breaks (the fits on per-point statistics of a replicated design, a
//! second-order response surface, the runs by regime), beside the per-run fit.

use std::fmt::Write as _;

use hdi_slider::Params;

use crate::analysis::{PointStatistic, Surface, fit_points, points, quantile, samples, surface};
use crate::slider::{passing_ratio, record_params};
use crate::{Factor, Filter, Response, RunRecord, fit_power_law};

/// Fits on per-point statistics of a replicated design (several seeds per point).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PerPoint {
    /// Design points (runs with equal factor values).
    pub points: usize,
    /// Mean number of finished runs per point.
    pub runs_per_point: f64,
    /// R of the fit of the per-point median of z1max, of the pressure.
    pub median_r: [Option<f64>; 2],
    /// R of the fit of the per-point mean of ln y (the geometric mean).
    pub mean_ln_r: [Option<f64>; 2],
    /// The median over points of the spread max − min of ln z1max between a point's
    /// seeds \\[-\\]: how far apart the seeds of one design point land.
    pub spread_ln_z1max: f64,
    /// The mean over points of the fraction of a point's runs with z1max above the
    /// film thickness h: the probability that pad 1 leaves the film.
    pub leave_film: f64,
    /// Per point: median, 10 % and 90 % quantiles of z1max \\[m\\] and the probability
    /// of leaving the film, in design order (at most the first 12 points).
    pub z1max: Vec<crate::Point>,
}

/// The runs whose disk passes at a given rate against the slider's lowest mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RegimeFit {
    /// The class, in words (`(V/λ)/f_low < 1: the pads follow the disk`).
    pub name: String,
    /// Its bounds on (V/λ)/f_low \\[-\\], lower inclusive.
    pub ratio: [f64; 2],
    /// Finished runs in the class.
    pub runs: usize,
    /// Of those, the fraction where pad 1 left the film (z1max > h).
    pub left_film: f64,
    /// R of the power-law fit of z1max within the class (over its runs that pass the
    /// filter), when it has runs enough.
    pub r_z1max: Option<f64>,
    /// Its exponents, in the order of [`Factor::ALL`] (fitted factors only).
    pub exponents: Vec<(Factor, f64)>,
}

/// Where the power law of a study holds and where it breaks.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Analysis {
    /// Runs that finished.
    pub runs: usize,
    /// The runs fitted (as Table I's).
    pub filter: Filter,
    /// R of the per-run power-law fits of z1max and the pressure.
    pub per_run_r: [Option<f64>; 2],
    /// Fits on per-point statistics, for a replicated design.
    pub per_point: Option<PerPoint>,
    /// The second-order surface of z1max and of the pressure.
    pub surfaces: [Option<Surface>; 2],
    /// The runs by the rate the disk passes against the slider's lowest mode.
    pub regimes: Vec<RegimeFit>,
}

/// The classes of [`RegimeFit`]: bounds on (V/λ)/f_low and their names.
const CLASSES: [(f64, f64, &str); 3] = [
    (0.0, 1.0, "the pads follow the disk"),
    (1.0, 5.0, "near the slider's contact modes"),
    (5.0, f64::INFINITY, "the slider filters the disk"),
];

impl Analysis {
    /// The analysis of `records`, the runs of a study over `base` (for each run's
    /// contact modes), fitted over the runs that pass `filter`.
    #[must_use]
    pub fn of(records: &[RunRecord], base: &Params, filter: &Filter) -> Analysis {
        let names = [Response::Z1max.name(), Response::ContactPressure.name()];
        let fits = names.map(|n| fit_power_law(&samples(records, n, filter), n).ok());
        let per_run_r = [fits[0].as_ref().map(|f| f.r), fits[1].as_ref().map(|f| f.r)];
        let h = |v: &[f64; 8]| v[Factor::Thickness.index()];
        let z_points = points(records, names[0], h);
        let replicated = z_points.iter().filter(|p| p.runs >= 2).count();
        let per_point = (replicated * 2 >= z_points.len() && replicated >= 4).then(|| {
            let r_of = |name: &str, stat: PointStatistic| {
                let pts = points(records, name, h);
                fit_points(&pts, name, stat, filter).ok().map(|f| f.r)
            };
            let mut spreads: Vec<f64> = records_by_point_spread(records);
            spreads.sort_by(f64::total_cmp);
            PerPoint {
                points: z_points.len(),
                runs_per_point: z_points.iter().map(|p| p.runs).sum::<usize>() as f64
                    / z_points.len() as f64,
                median_r: names.map(|n| r_of(n, PointStatistic::Median)),
                mean_ln_r: names.map(|n| r_of(n, PointStatistic::MeanLn)),
                spread_ln_z1max: quantile(&spreads, 0.5),
                leave_film: z_points.iter().map(|p| p.above).sum::<f64>() / z_points.len() as f64,
                z1max: z_points.iter().take(12).cloned().collect(),
            }
        });
        let surfaces = names.map(|n| surface(&samples(records, n, filter), n).ok());
        let ratios: Vec<Option<f64>> = records
            .iter()
            .map(|r| passing_ratio(&record_params(base, &r.values, r.seed)))
            .collect();
        let regimes = CLASSES
            .iter()
            .map(|&(lo, hi, what)| {
                let inside: Vec<RunRecord> = records
                    .iter()
                    .zip(&ratios)
                    .filter(|(r, q)| r.outputs().is_some() && q.is_some_and(|q| lo <= q && q < hi))
                    .map(|(r, _)| r.clone())
                    .collect();
                let left = inside
                    .iter()
                    .filter(|r| r.output("z1max").is_some_and(|z| z > h(&r.values)))
                    .count();
                let fit = fit_power_law(&samples(&inside, names[0], filter), names[0]).ok();
                RegimeFit {
                    name: format!("{lo} ≤ (V/λ)/f_low < {hi}: {what}"),
                    ratio: [lo, hi],
                    runs: inside.len(),
                    left_film: if inside.is_empty() {
                        0.0
                    } else {
                        left as f64 / inside.len() as f64
                    },
                    r_z1max: fit.as_ref().map(|f| f.r),
                    exponents: fit.map_or_else(Vec::new, |f| {
                        f.coefficients.iter().map(|c| (c.factor, c.value)).collect()
                    }),
                }
            })
            .collect();
        Analysis {
            runs: records.iter().filter(|r| r.outputs().is_some()).count(),
            filter: *filter,
            per_run_r,
            per_point,
            surfaces,
            regimes,
        }
    }

    /// The text of `analysis.json` (with a final newline).
    #[must_use]
    pub fn to_json(&self) -> String {
        // Numbers, strings and lists: serialisation cannot fail.
        let mut text = serde_json::to_string_pretty(self).unwrap_or_default();
        text.push('\n');
        text
    }

    /// The text of `analysis.md`.
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let r = |v: Option<f64>| v.map_or_else(|| "–".to_owned(), |x| format!("{x:.3}"));
        let mut s = String::new();
        let _ = writeln!(s, "# Where the power law holds\n");
        let _ = writeln!(
            s,
            "{} finished runs; fits over the runs with {} nm < z1max < {} nm, as Table I's.\n",
            self.runs,
            self.filter.z1max_min * 1e9,
            self.filter.z1max_max * 1e9
        );
        s.push_str("| fit | R, z1max | R, contact pressure |\n|---|---:|---:|\n");
        let _ = writeln!(
            s,
            "| per run (Table I) | {} | {} |",
            r(self.per_run_r[0]),
            r(self.per_run_r[1])
        );
        if let Some(p) = &self.per_point {
            let _ = writeln!(
                s,
                "| per design point, median over its seeds | {} | {} |",
                r(p.median_r[0]),
                r(p.median_r[1])
            );
            let _ = writeln!(
                s,
                "| per design point, mean of ln y over its seeds | {} | {} |",
                r(p.mean_ln_r[0]),
                r(p.mean_ln_r[1])
            );
        }
        let _ = writeln!(
            s,
            "| per run, second-order surface in the logs | {} | {} |",
            r(self.surfaces[0].as_ref().map(|f| f.r_full)),
            r(self.surfaces[1].as_ref().map(|f| f.r_full))
        );
        if let Some(p) = &self.per_point {
            let _ = writeln!(
                s,
                "\n{} design points, {:.1} runs each. Between the seeds of one point, ln z1max \
                 spreads by {:.2} (median of max − min), a factor {:.1}; pad 1 leaves the film \
                 (z1max > h) in {:.0} % of the runs.\n",
                p.points,
                p.runs_per_point,
                p.spread_ln_z1max,
                p.spread_ln_z1max.exp(),
                100.0 * p.leave_film
            );
            s.push_str(
                "| point | runs | z1max median [nm] | 10 % | 90 % | P(z1max > h) |\n\
                 |---:|---:|---:|---:|---:|---:|\n",
            );
            for (k, q) in p.z1max.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "| {k} | {} | {:.3} | {:.3} | {:.3} | {:.2} |",
                    q.runs,
                    q.median * 1e9,
                    q.q10 * 1e9,
                    q.q90 * 1e9,
                    q.above
                );
            }
        }
        for (k, name) in ["z1max", "contact pressure"].iter().enumerate() {
            if let Some(f) = &self.surfaces[k] {
                let _ = writeln!(
                    s,
                    "\nSecond-order surface of {name} ({} runs): R {:.3} against {:.3} for the \
                     power law. The terms that add most, each alone: {}.",
                    f.n,
                    f.r_full,
                    f.r_linear,
                    f.gains
                        .iter()
                        .take(5)
                        .map(|(t, g)| format!("{} (+{:.3} in R²)", t.label(), g))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
        }
        s.push_str(
            "\n## The runs by regime\n\n(V/λ)/f_low compares the rate at which disk features one \
             correlation length apart pass under a pad with the slider's lowest mode on its \
             contacts.\n\n| class | runs | pad 1 left the film | R of the z1max fit within |\n\
             |---|---:|---:|---:|\n",
        );
        for g in &self.regimes {
            let _ = writeln!(
                s,
                "| {} | {} | {:.0} % | {} |",
                g.name,
                g.runs,
                100.0 * g.left_film,
                r(g.r_z1max)
            );
        }
        s
    }
}

/// Per design point with two or more finished runs, the spread max − min of ln z1max
/// over its runs with a positive z1max.
fn records_by_point_spread(records: &[RunRecord]) -> Vec<f64> {
    let mut groups: std::collections::BTreeMap<[u64; 8], Vec<f64>> = Default::default();
    for r in records {
        if let Some(z) = r.output("z1max")
            && z > 0.0
            && z.is_finite()
        {
            groups
                .entry(r.values.map(f64::to_bits))
                .or_default()
                .push(z.ln());
        }
    }
    groups
        .into_values()
        .filter(|v| v.len() >= 2)
        .map(|v| {
            let (lo, hi) = v
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                });
            hi - lo
        })
        .collect()
}
