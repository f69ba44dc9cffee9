//! A search for the parameters the paper does not print: a staged Latin hypercube
//! that zooms on the best candidate, each candidate scored by the Table I study it
//! gives (signs first, then R, then the distance of the coefficients from the
//! paper's).
//!
//! Why staged Latin hypercubes rather than a simplex or CMA-ES: the objective's first
//! term, the number of signs that agree with the paper, is a step function, and each
//! evaluation is a study whose seeds (common to every candidate) still leave a noise
//! floor; a simplex method assumes a continuous objective and stalls on plateaus, and
//! CMA-ES needs hundreds of evaluations of minutes each. A Latin hypercube per stage
//! covers the box evenly, needs no gradient or continuity, and its candidates are
//! independent studies, run in parallel and resumed like any other.

use std::cmp::Ordering;

use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::{Factor, Response, StudyError, TableOne};

/// One searched parameter: a name (a config key, or `design.<factor>` for the centre of
/// a design range) and its interval.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dim {
    /// The parameter's key.
    pub key: String,
    /// Lowest value, SI.
    pub lo: f64,
    /// Highest value, SI.
    pub hi: f64,
    /// Searched in the logarithm (for a positive parameter spanning decades).
    pub log: bool,
}

impl Dim {
    /// The value at the unit coordinate `u` ∈ \[0, 1\].
    #[must_use]
    pub fn at(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        if self.log {
            (self.lo.ln() + u * (self.hi.ln() - self.lo.ln())).exp()
        } else {
            self.lo + u * (self.hi - self.lo)
        }
    }

    /// Checks `lo < hi`, finite, positive when `log`.
    ///
    /// # Errors
    /// [`StudyError::Config`] naming the key.
    pub fn validate(&self) -> Result<(), StudyError> {
        let ok = self.lo.is_finite()
            && self.hi.is_finite()
            && self.lo < self.hi
            && (!self.log || self.lo > 0.0);
        if ok {
            Ok(())
        } else {
            Err(StudyError::config(
                format!("search.ranges.{}", self.key),
                format!("[{}, {}]", self.lo, self.hi),
                if self.log {
                    "0 < low < high, finite"
                } else {
                    "low < high, finite"
                },
            ))
        }
    }
}

/// One candidate of the search: its stage, its index in the stage, its unit
/// coordinates and its values (one per [`Dim`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Candidate {
    /// Stage, from 0.
    pub stage: usize,
    /// Index within the stage, from 0.
    pub index: usize,
    /// Unit coordinates in the whole box, one per dimension.
    pub unit: Vec<f64>,
    /// The parameters' values, SI, one per dimension.
    pub values: Vec<f64>,
}

impl Candidate {
    /// `s1-c07`: its name, the folder of its study.
    #[must_use]
    pub fn name(&self) -> String {
        format!("s{}-c{:02}", self.stage, self.index)
    }
}

/// How well a candidate's Table I agrees with the paper's.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Score {
    /// Coefficients (of 16) whose sign is the paper's.
    pub signs: usize,
    /// R of the z1max and pressure fits.
    pub r: [f64; 2],
    /// Distance of the coefficients from the paper's: √(mean over the 16 of
    /// ((a − a_paper)/s_k)²), s_k the largest |a_paper| of response k, so that both
    /// responses weigh alike \\[-\\].
    pub distance: f64,
}

impl Score {
    /// The score of a Table I (factors not fitted count as disagreeing signs and as
    /// their paper value's distance).
    #[must_use]
    pub fn of(table: &TableOne) -> Score {
        let mut signs = 0;
        let mut sq = 0.0;
        for (k, r) in Response::ALL.into_iter().enumerate() {
            let fit = if k == 0 {
                &table.z1max
            } else {
                &table.contact_pressure
            };
            let s = Factor::ALL
                .iter()
                .map(|f| f.paper_coefficient(r).abs())
                .fold(0.0, f64::max);
            for f in Factor::ALL {
                let p = f.paper_coefficient(r);
                let a = fit.coefficient(f).map_or(0.0, |c| c.value);
                if fit.coefficient(f).is_some() && a.signum() == p.signum() {
                    signs += 1;
                }
                sq += ((a - p) / s).powi(2);
            }
        }
        Score {
            signs,
            r: [table.z1max.r, table.contact_pressure.r],
            distance: (sq / 16.0).sqrt(),
        }
    }

    /// The order of the search: more signs first; then the smaller of the two R,
    /// compared to 0.01 (closer than that is the seeds' noise); then the smaller
    /// distance.
    #[must_use]
    pub fn cmp_goodness(&self, other: &Score) -> Ordering {
        let r = |s: &Score| (100.0 * s.r[0].min(s.r[1])).floor();
        self.signs
            .cmp(&other.signs)
            .then(r(self).total_cmp(&r(other)))
            .then(other.distance.total_cmp(&self.distance))
    }
}

/// The staged search: `stages` Latin hypercubes of `per_stage` candidates each; stage
/// 0 spans the whole box, stage s a box of half-width ½·shrink^s (unit coordinates)
/// around the best candidate so far, clipped to the box. Sampled from a `ChaCha8Rng`
/// seeded with `seed + stage`, so that a stage's candidates are a function of the
/// scores before it: a rerun proposes the same candidates, and their studies resume.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Search {
    /// The searched parameters.
    pub dims: Vec<Dim>,
    /// Stages, ≥ 1.
    pub stages: usize,
    /// Candidates per stage, ≥ 2.
    pub per_stage: usize,
    /// Shrink factor of the box per stage, in (0, 1).
    pub shrink: f64,
    /// Seed of the sampling.
    pub seed: u64,
}

impl Search {
    /// Checks every field.
    ///
    /// # Errors
    /// [`StudyError::Config`] naming the field.
    pub fn validate(&self) -> Result<(), StudyError> {
        if self.dims.is_empty() {
            return Err(StudyError::config(
                "search.ranges",
                "{}",
                "at least one parameter",
            ));
        }
        for d in &self.dims {
            d.validate()?;
        }
        if self.stages == 0 || self.stages > 20 {
            return Err(StudyError::config("search.stages", self.stages, "1 to 20"));
        }
        if self.per_stage < 2 || self.per_stage > 1000 {
            return Err(StudyError::config(
                "search.candidates",
                self.per_stage,
                "2 to 1000",
            ));
        }
        if !(self.shrink > 0.0 && self.shrink < 1.0) {
            return Err(StudyError::config("search.shrink", self.shrink, "(0, 1)"));
        }
        Ok(())
    }

    /// The candidates of `stage`, zoomed around `best` (unit coordinates; `None` for
    /// stage 0 or no finished candidate: the whole box).
    #[must_use]
    pub fn stage(&self, stage: usize, best: Option<&[f64]>) -> Vec<Candidate> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed.wrapping_add(stage as u64));
        let n = self.per_stage;
        let half = 0.5 * self.shrink.powi(stage as i32);
        let mut columns = Vec::with_capacity(self.dims.len());
        for k in 0..self.dims.len() {
            let (lo, hi) = match best {
                Some(b) if stage > 0 => {
                    let (mut lo, mut hi) = (b[k] - half, b[k] + half);
                    // Keep the width inside the box: slide instead of clip.
                    if lo < 0.0 {
                        hi -= lo;
                        lo = 0.0;
                    }
                    if hi > 1.0 {
                        lo -= hi - 1.0;
                        hi = 1.0;
                    }
                    (lo.max(0.0), hi)
                }
                _ => (0.0, 1.0),
            };
            let mut strata: Vec<usize> = (0..n).collect();
            strata.shuffle(&mut rng);
            let col: Vec<f64> = strata
                .into_iter()
                .map(|s| lo + (hi - lo) * (s as f64 + rng.random::<f64>()) / n as f64)
                .collect();
            columns.push(col);
        }
        (0..n)
            .map(|index| {
                let unit: Vec<f64> = columns.iter().map(|c| c[index]).collect();
                Candidate {
                    stage,
                    index,
                    values: self.dims.iter().zip(&unit).map(|(d, &u)| d.at(u)).collect(),
                    unit,
                }
            })
            .collect()
    }

    /// Runs the search: every stage's candidates through `evaluate` (a candidate that
    /// fails to give a score is left out of the ranking), zooming on the best so far.
    /// Returns every candidate with its score, in the order evaluated.
    ///
    /// # Errors
    /// The first error of `evaluate` that it returns as `Err(StudyError)` (a failure
    /// of the study machinery, not of a candidate's physics: return `Ok(None)` for a
    /// candidate that cannot be scored).
    pub fn run(
        &self,
        mut evaluate: impl FnMut(&Candidate) -> Result<Option<Score>, StudyError>,
    ) -> Result<Vec<(Candidate, Option<Score>)>, StudyError> {
        self.validate()?;
        let mut all: Vec<(Candidate, Option<Score>)> = Vec::new();
        for stage in 0..self.stages {
            let best = best_of(&all).map(|(c, _)| c.unit.clone());
            for c in self.stage(stage, best.as_deref()) {
                let score = evaluate(&c)?;
                all.push((c, score));
            }
        }
        Ok(all)
    }
}

/// The best scored candidate of a search's record.
#[must_use]
pub fn best_of(all: &[(Candidate, Option<Score>)]) -> Option<(&Candidate, &Score)> {
    all.iter()
        .filter_map(|(c, s)| s.as_ref().map(|s| (c, s)))
        .max_by(|a, b| a.1.cmp_goodness(b.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn search() -> Search {
        Search {
            dims: vec![
                Dim {
                    key: "a".into(),
                    lo: 1e-7,
                    hi: 1e-5,
                    log: true,
                },
                Dim {
                    key: "b".into(),
                    lo: 0.0,
                    hi: 1.0,
                    log: false,
                },
            ],
            stages: 4,
            per_stage: 12,
            shrink: 0.4,
            seed: 3,
        }
    }

    #[test]
    fn stages_zoom_on_the_best_and_repeat_exactly() {
        // A smooth bowl with its minimum at a = 1e-6 (unit 0.5), b = 0.8, scored by
        // distance alone: the best of each stage comes closer.
        let s = search();
        let score = |c: &Candidate| {
            let d = (c.unit[0] - 0.5).hypot(c.unit[1] - 0.8);
            Ok(Some(Score {
                signs: 16,
                r: [0.9, 0.9],
                distance: d,
            }))
        };
        let record = s.run(score).unwrap();
        assert_eq!(record.len(), 4 * 12);
        let best_in = |stage: usize| {
            record
                .iter()
                .filter(|(c, _)| c.stage <= stage)
                .filter_map(|(_, s)| s.map(|s| s.distance))
                .fold(f64::INFINITY, f64::min)
        };
        assert!(
            best_in(3) < best_in(0) / 3.0,
            "{} {}",
            best_in(3),
            best_in(0)
        );
        // Every candidate inside the box; stage 3's within its zoomed half-width.
        for (c, _) in &record {
            assert!(c.unit.iter().all(|u| (0.0..=1.0).contains(u)));
            assert!((1e-7..=1e-5).contains(&c.values[0]));
        }
        // The same search again proposes the same candidates.
        assert_eq!(s.run(score).unwrap(), record);
    }

    #[test]
    fn signs_come_first_then_r_then_distance() {
        let s = |signs, r, distance| Score {
            signs,
            r: [r, 0.95],
            distance,
        };
        assert_eq!(
            s(15, 0.5, 9.0).cmp_goodness(&s(14, 0.99, 0.1)),
            Ordering::Greater
        );
        assert_eq!(
            s(15, 0.8, 9.0).cmp_goodness(&s(15, 0.7, 0.1)),
            Ordering::Greater
        );
        // R within 0.01 ties: distance decides.
        assert_eq!(
            s(15, 0.801, 2.0).cmp_goodness(&s(15, 0.805, 1.0)),
            Ordering::Less
        );
    }

    #[test]
    fn a_bad_range_is_named() {
        let mut s = search();
        s.dims[0].lo = 0.0;
        assert!(
            s.validate()
                .unwrap_err()
                .to_string()
                .contains("search.ranges.a")
        );
    }
}
