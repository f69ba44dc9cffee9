//! Designs of runs: one-factor grids, full factorials, Latin hypercubes.

use crate::factor::check_positive;
use crate::{Baseline, Factor, StudyError, run_seed};
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// One run of a study: its index, its surface seed, and the factors it sets
/// away from the baseline.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunSpec {
    /// Position in the design, from 0; the key of `runs.csv`.
    pub index: usize,
    /// Seed of the run's random surface ([`run_seed`] of the study seed and
    /// the index).
    pub seed: u64,
    /// The factors this run sets, SI; the others take the baseline.
    pub values: Vec<(Factor, f64)>,
}

impl RunSpec {
    /// The value of `factor` in this run, SI: the run's own or the baseline's.
    #[must_use]
    pub fn value(&self, factor: Factor, baseline: &Baseline) -> f64 {
        self.values
            .iter()
            .rev()
            .find(|(f, _)| *f == factor)
            .map_or_else(|| baseline.get(factor), |&(_, v)| v)
    }

    /// All eight values in the order of [`Factor::ALL`], SI.
    #[must_use]
    pub fn all_values(&self, baseline: &Baseline) -> [f64; 8] {
        Factor::ALL.map(|f| self.value(f, baseline))
    }
}

/// A design of runs. Every value is SI, as everywhere in the API (its serde form, kept
/// in a study's manifest, is SI too). A study config writes the values in the factors'
/// display units ([`Factor::display_unit`]: nm, m/s, -, -, mg, mN, mJ/m², nm), which
/// [`Design::from_toml_str`] converts; [`Design::from_display`] converts a design
/// written in them from code.
///
/// In TOML (as the `[design]` table of a study config, see
/// [`Design::from_toml_str`]):
///
/// ```toml
/// [design]
/// kind = "grid"               # Fig. 8: z1max against λ* for several σ
/// seed = 1
/// factor = "lambda_star"
/// levels = [4, 5, 10, 20, 40, 80]
/// by = "rms"                  # optional second factor, crossed
/// by_levels = [0.25, 0.5, 1, 1.5, 2]
/// replicates = 3              # optional, default 1: seeds per point
/// fixed = { surface_energy = 10 }   # optional, every run
/// shared_surface = false      # optional: true = one disk (per replicate) for every run
/// ```
///
/// ```toml
/// [design]
/// kind = "factorial"
/// seed = 2
/// levels = { rms = [0.5, 1, 2], velocity = [5, 10, 31] }
/// ```
///
/// ```toml
/// [design]
/// kind = "lhs"                # Table I: a Latin hypercube in log space
/// seed = 7
/// runs = 200                           # design points
/// replicates = 4                       # optional, default 1: seeds per point
/// factors = ["rms", "velocity"]        # optional, default all eight
/// ranges = { mass = [0.3, 3] }         # optional, default model.md §10
/// sample_seed = 11                     # optional, default `seed`
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Design {
    /// A factor over its levels, optionally crossed with a second factor's
    /// levels, the others at the baseline (paper Figs. 8–11).
    Grid {
        /// Study seed: the runs' surface seeds derive from it.
        seed: u64,
        /// The factor on the x axis.
        factor: Factor,
        /// Its levels, SI.
        levels: Vec<f64>,
        /// The second factor (one line each of its levels).
        #[serde(default)]
        by: Option<Factor>,
        /// The second factor's levels, SI.
        #[serde(default)]
        by_levels: Vec<f64>,
        /// Runs (seeds) per point, ≥ 1; default 1.
        #[serde(default = "one")]
        replicates: usize,
        /// Factors set away from the baseline in every run, SI.
        #[serde(default)]
        fixed: BTreeMap<Factor, f64>,
        /// One disk for every run (one per replicate): the same noise field (one seed)
        /// on one grid sized for the largest run, each run filtering it with its own λ*
        /// and σ (common random numbers: runs then differ by their factors only).
        /// Default false: each run its own seed.
        #[serde(default)]
        shared_surface: bool,
    },
    /// Every combination of the given factors' levels.
    Factorial {
        /// Study seed.
        seed: u64,
        /// Levels of each factor, SI.
        levels: BTreeMap<Factor, Vec<f64>>,
        /// Runs (seeds) per point, ≥ 1; default 1.
        #[serde(default = "one")]
        replicates: usize,
        /// Factors set away from the baseline in every run, SI.
        #[serde(default)]
        fixed: BTreeMap<Factor, f64>,
        /// One disk for every run (one per replicate): the same noise field (one seed)
        /// on one grid sized for the largest run, each run filtering it with its own λ*
        /// and σ (common random numbers: runs then differ by their factors only).
        /// Default false: each run its own seed.
        #[serde(default)]
        shared_surface: bool,
    },
    /// A Latin hypercube in the logarithms of the factors' ranges.
    Lhs {
        /// Study seed.
        seed: u64,
        /// Number of design points, ≥ 2 (runs: points × replicates).
        runs: usize,
        /// Runs (seeds) per point, ≥ 1; default 1.
        #[serde(default = "one")]
        replicates: usize,
        /// The factors sampled; default all eight.
        #[serde(default = "all_factors")]
        factors: Vec<Factor>,
        /// Ranges that replace model.md §10's, SI `[low, high]`.
        #[serde(default)]
        ranges: BTreeMap<Factor, [f64; 2]>,
        /// Seed of the sampling; default the study seed.
        #[serde(default)]
        sample_seed: Option<u64>,
        /// Factors set away from the baseline in every run, SI.
        #[serde(default)]
        fixed: BTreeMap<Factor, f64>,
        /// One disk for every run (one per replicate): the same noise field (one seed)
        /// on one grid sized for the largest run, each run filtering it with its own λ*
        /// and σ (common random numbers: runs then differ by their factors only).
        /// Default false: each run its own seed.
        #[serde(default)]
        shared_surface: bool,
    },
}

fn one() -> usize {
    1
}

fn all_factors() -> Vec<Factor> {
    Factor::ALL.to_vec()
}

/// The `[design]` table of a study config, the rest ignored.
#[cfg(feature = "config")]
#[derive(serde::Deserialize)]
struct DesignTable {
    design: Design,
}

/// 1-based line of `key = …` in the `[design]` table of a TOML text.
#[cfg(feature = "config")]
fn design_key_line(text: &str, key: &str) -> Option<usize> {
    let mut inside = false;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.starts_with('[') {
            inside = l.trim_matches(['[', ']', ' ']) == "design";
        } else if inside && l.split('=').next().is_some_and(|k| k.trim() == key) {
            return Some(i + 1);
        }
    }
    None
}

/// 1-based line of byte `offset` in `text`.
#[cfg(feature = "config")]
fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

impl Design {
    /// Reads the `[design]` table of a TOML study config; other tables (the
    /// slider's parameters, the run's length) are left to their readers.
    ///
    /// # Errors
    ///
    /// [`StudyError::ConfigParse`] for TOML that does not parse or a `[design]`
    /// with an unknown key, kind or factor; the message names key and line.
    #[cfg(feature = "config")]
    pub fn from_toml_str(s: &str) -> Result<Design, StudyError> {
        let design = toml::from_str::<DesignTable>(s)
            .map(|t| t.design)
            .map_err(|e| {
                let message = crate::record::one_line(e.message());
                // The design is a tagged enum, which serde reads from a buffer: the span
                // is the table's. An unknown key is found by its name instead.
                let named = message
                    .strip_prefix("unknown field `")
                    .and_then(|m| m.split('`').next())
                    .and_then(|key| design_key_line(s, key));
                StudyError::ConfigParse {
                    line: named.unwrap_or_else(|| e.span().map_or(1, |sp| line_of(s, sp.start))),
                    message,
                }
            })?;
        // Check the values as written, so that an error shows the config's number.
        design.check_values()?;
        Ok(design.from_display())
    }

    /// Checks that every level, range and fixed value is finite and positive, naming
    /// the key and the value as given.
    #[cfg(feature = "config")]
    fn check_values(&self) -> Result<(), StudyError> {
        let all = |key: &str, v: &[f64]| v.iter().try_for_each(|&x| check_positive(key, x));
        let fixed = |m: &BTreeMap<Factor, f64>| {
            m.iter()
                .try_for_each(|(f, &v)| check_positive(&format!("design.fixed.{f}"), v))
        };
        match self {
            Design::Grid {
                levels,
                by_levels,
                fixed: fx,
                ..
            } => {
                all("design.levels", levels)?;
                all("design.by_levels", by_levels)?;
                fixed(fx)
            }
            Design::Factorial {
                levels, fixed: fx, ..
            } => {
                for (f, l) in levels {
                    all(&format!("design.levels.{f}"), l)?;
                }
                fixed(fx)
            }
            Design::Lhs {
                ranges, fixed: fx, ..
            } => {
                for (f, r) in ranges {
                    all(&format!("design.ranges.{f}"), r)?;
                }
                fixed(fx)
            }
        }
    }

    /// The same design with every value read as display units and converted to SI
    /// ([`Factor::from_display`]): the form of a study config, from code.
    #[must_use]
    pub fn from_display(self) -> Design {
        self.map_values(Factor::from_display)
    }

    /// The same design with every value converted from SI to display units
    /// ([`Factor::to_display`]): the inverse of [`from_display`](Self::from_display), up
    /// to the rounding of the two conversions.
    #[must_use]
    pub fn to_display(self) -> Design {
        self.map_values(Factor::to_display)
    }

    /// The design as the `[design]` table of a study config, in display units, which
    /// [`from_toml_str`](Self::from_toml_str) reads back to this design (up to the
    /// rounding of [`to_display`](Self::to_display) and back). `hdi calibrate` writes
    /// its best candidate's design so.
    ///
    /// ```
    /// use std::collections::BTreeMap;
    /// use hdi_study::{Design, Factor};
    /// let design = Design::Lhs {
    ///     seed: 7,
    ///     runs: 256,
    ///     replicates: 1,
    ///     factors: Factor::ALL.to_vec(),
    ///     // λ* and V have the same number in SI and display units: exact both ways.
    ///     ranges: BTreeMap::from([(Factor::LambdaStar, [4.0, 80.0]), (Factor::Velocity, [5.0, 31.0])]),
    ///     sample_seed: Some(11),
    ///     fixed: BTreeMap::from([(Factor::DampingRatio, 0.1)]),
    ///     shared_surface: false,
    /// };
    /// assert_eq!(Design::from_toml_str(&design.to_toml())?, design);
    /// # Ok::<(), hdi_study::StudyError>(())
    /// ```
    #[cfg(feature = "config")]
    #[must_use]
    pub fn to_toml(&self) -> String {
        #[derive(serde::Serialize)]
        struct Table {
            design: Design,
        }
        let table = Table {
            design: self.clone().to_display(),
        };
        // A design is numbers, names and tables of them: it always serialises.
        toml::to_string(&table).unwrap_or_default()
    }

    /// The same design with `convert(factor, value)` applied to every value.
    fn map_values(self, convert: impl Fn(Factor, f64) -> f64) -> Design {
        let conv =
            |f: Factor, v: Vec<f64>| -> Vec<f64> { v.into_iter().map(|x| convert(f, x)).collect() };
        let fixed_of = |m: BTreeMap<Factor, f64>| -> BTreeMap<Factor, f64> {
            m.into_iter().map(|(f, v)| (f, convert(f, v))).collect()
        };
        match self {
            Design::Grid {
                seed,
                factor,
                levels,
                by,
                by_levels,
                replicates,
                fixed,
                shared_surface,
            } => Design::Grid {
                seed,
                factor,
                levels: conv(factor, levels),
                by,
                by_levels: match by {
                    Some(b) => conv(b, by_levels),
                    None => by_levels,
                },
                replicates,
                fixed: fixed_of(fixed),
                shared_surface,
            },
            Design::Factorial {
                seed,
                levels,
                replicates,
                fixed,
                shared_surface,
            } => Design::Factorial {
                seed,
                levels: levels.into_iter().map(|(f, l)| (f, conv(f, l))).collect(),
                replicates,
                fixed: fixed_of(fixed),
                shared_surface,
            },
            Design::Lhs {
                seed,
                runs,
                replicates,
                factors,
                ranges,
                sample_seed,
                fixed,
                shared_surface,
            } => Design::Lhs {
                seed,
                runs,
                replicates,
                factors,
                ranges: ranges
                    .into_iter()
                    .map(|(f, [lo, hi])| (f, [convert(f, lo), convert(f, hi)]))
                    .collect(),
                sample_seed,
                fixed: fixed_of(fixed),
                shared_surface,
            },
        }
    }

    /// Whether the runs share their disk ([`Design::Grid`]'s `shared_surface`): then
    /// replicate k of every point has the seed [`run_seed`]`(seed, k)` (every run
    /// `run_seed(seed, 0)` without replicates), and the study sizes one grid for the
    /// largest run ([`share_surface`](crate::share_surface)).
    #[must_use]
    pub fn shared_surface(&self) -> bool {
        match self {
            Design::Grid { shared_surface, .. }
            | Design::Factorial { shared_surface, .. }
            | Design::Lhs { shared_surface, .. } => *shared_surface,
        }
    }

    /// The study seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        match self {
            Design::Grid { seed, .. }
            | Design::Factorial { seed, .. }
            | Design::Lhs { seed, .. } => *seed,
        }
    }

    /// The runs of the design, reproducible from its seeds.
    ///
    /// # Errors
    ///
    /// [`StudyError::Config`] naming the key when a level or range is not
    /// finite and positive, a list is empty, `replicates = 0`, `runs < 2`, a
    /// range is not `low < high`, or a factor appears twice.
    pub fn runs(&self) -> Result<Vec<RunSpec>, StudyError> {
        let fixed = |m: &BTreeMap<Factor, f64>| -> Result<Vec<(Factor, f64)>, StudyError> {
            m.iter()
                .map(|(&f, &v)| {
                    check_positive(&format!("design.fixed.{f}"), v)?;
                    Ok((f, v))
                })
                .collect()
        };
        let si = |_: Factor, key: &str, v: &[f64]| -> Result<Vec<f64>, StudyError> {
            v.iter()
                .map(|&x| {
                    check_positive(key, x)?;
                    Ok(x)
                })
                .collect()
        };
        let mut runs = match self {
            Design::Grid {
                seed,
                factor,
                levels,
                by,
                by_levels,
                replicates,
                fixed: _,
                shared_surface: _,
            } => {
                let levels = si(*factor, "design.levels", levels)?;
                let by = match by {
                    Some(b) => Some((*b, si(*b, "design.by_levels", by_levels)?)),
                    None if !by_levels.is_empty() => {
                        return Err(StudyError::config(
                            "design.by_levels",
                            format!("{by_levels:?}"),
                            "empty unless `by` names a factor",
                        ));
                    }
                    None => None,
                };
                grid(
                    *seed,
                    *factor,
                    &levels,
                    by.as_ref().map(|(f, l)| (*f, l.as_slice())),
                    *replicates,
                )?
            }
            Design::Factorial {
                seed,
                levels,
                replicates,
                fixed: _,
                shared_surface: _,
            } => {
                let levels = levels
                    .iter()
                    .map(|(&f, l)| Ok((f, si(f, &format!("design.levels.{f}"), l)?)))
                    .collect::<Result<Vec<_>, StudyError>>()?;
                factorial(*seed, &levels, *replicates)?
            }
            Design::Lhs {
                seed,
                runs,
                replicates,
                factors,
                ranges,
                sample_seed,
                fixed: _,
                shared_surface: _,
            } => {
                check_replicates(*replicates)?;
                check_size(runs.saturating_mul(*replicates), "fewer runs or replicates")?;
                for f in ranges.keys() {
                    if !factors.contains(f) {
                        return Err(StudyError::config(
                            format!("design.ranges.{f}"),
                            f,
                            "a factor listed in design.factors",
                        ));
                    }
                }
                let sampled = factors
                    .iter()
                    .map(|&f| {
                        let (lo, hi) = match ranges.get(&f) {
                            Some(&[lo, hi]) => {
                                let key = format!("design.ranges.{f}");
                                check_positive(&key, lo)?;
                                check_positive(&key, hi)?;
                                (lo, hi)
                            }
                            None => f.range(),
                        };
                        Ok((f, (lo, hi)))
                    })
                    .collect::<Result<Vec<_>, StudyError>>()?;
                let points = latin_hypercube(*seed, *runs, &sampled, sample_seed.unwrap_or(*seed))?;
                if *replicates == 1 {
                    points
                } else {
                    // Each point's replicates next to each other, seeded by their index.
                    let mut runs = Vec::with_capacity(points.len() * replicates);
                    for p in points {
                        for _ in 0..*replicates {
                            let index = runs.len();
                            runs.push(RunSpec {
                                index,
                                seed: run_seed(*seed, index),
                                values: p.values.clone(),
                            });
                        }
                    }
                    runs
                }
            }
        };
        let fixed = fixed(match self {
            Design::Grid { fixed, .. }
            | Design::Factorial { fixed, .. }
            | Design::Lhs { fixed, .. } => fixed,
        })?;
        if let Some(run) = runs.first() {
            for (f, _) in &fixed {
                if run.values.iter().any(|(g, _)| g == f) {
                    return Err(StudyError::config(
                        format!("design.fixed.{f}"),
                        f,
                        "a factor the design does not vary",
                    ));
                }
            }
        }
        let shared = self.shared_surface();
        let replicates = match self {
            Design::Grid { replicates, .. }
            | Design::Factorial { replicates, .. }
            | Design::Lhs { replicates, .. } => *replicates,
        };
        for run in &mut runs {
            run.values.extend_from_slice(&fixed);
            if shared {
                // Replicate k of every point shares disk k (replicates are innermost).
                run.seed = run_seed(self.seed(), run.index % replicates);
            }
        }
        Ok(runs)
    }

    /// The factors the design sets in its runs: those it varies, then those it fixes.
    #[must_use]
    pub fn sets(&self) -> Vec<Factor> {
        let fixed = match self {
            Design::Grid { fixed, .. }
            | Design::Factorial { fixed, .. }
            | Design::Lhs { fixed, .. } => fixed,
        };
        let mut all = self.varied();
        all.extend(fixed.keys().copied());
        all
    }

    /// The factors the design varies (x axis first for a grid, then `by`).
    #[must_use]
    pub fn varied(&self) -> Vec<Factor> {
        match self {
            Design::Grid { factor, by, .. } => std::iter::once(*factor).chain(*by).collect(),
            Design::Factorial { levels, .. } => levels.keys().copied().collect(),
            Design::Lhs { factors, .. } => factors.clone(),
        }
    }
}

/// The most runs a design may have: ten million. A study holds every run's spec and
/// record in memory (some 200 bytes each, 2 GB at this size) and each run is a
/// simulation of a tenth of a second or more: a larger design is a mistake, not a
/// study.
pub const MAX_RUNS: usize = 10_000_000;

/// [`StudyError::TooLarge`] past [`MAX_RUNS`], before anything is allocated.
fn check_size(runs: usize, hint: &'static str) -> Result<(), StudyError> {
    if runs > MAX_RUNS {
        Err(StudyError::TooLarge {
            runs,
            max: MAX_RUNS,
            hint,
        })
    } else {
        Ok(())
    }
}

fn check_replicates(replicates: usize) -> Result<(), StudyError> {
    if replicates == 0 {
        Err(StudyError::config("design.replicates", 0, ">= 1"))
    } else {
        Ok(())
    }
}

fn check_levels(key: &str, levels: &[f64]) -> Result<(), StudyError> {
    if levels.is_empty() {
        return Err(StudyError::config(key, "[]", "at least one level"));
    }
    for &v in levels {
        check_positive(key, v)?;
    }
    Ok(())
}

/// A one-factor grid (paper Figs. 8–11): `factor` over `levels`, optionally
/// crossed with `by = (second factor, its levels)`, each point replicated over
/// `replicates` seeds. Values SI.
///
/// Order: the second factor's levels outermost, then `factor`'s levels, then
/// the replicates; run `i`'s seed is [`run_seed`]`(seed, i)`.
///
/// # Errors
///
/// [`StudyError::Config`] for an empty or non-positive level list, the same
/// factor twice, or `replicates = 0`.
pub fn grid(
    seed: u64,
    factor: Factor,
    levels: &[f64],
    by: Option<(Factor, &[f64])>,
    replicates: usize,
) -> Result<Vec<RunSpec>, StudyError> {
    check_levels("design.levels", levels)?;
    check_replicates(replicates)?;
    match by {
        Some((b, by_levels)) => {
            if b == factor {
                return Err(StudyError::config(
                    "design.by",
                    b,
                    format!("a factor other than `{factor}`"),
                ));
            }
            check_levels("design.by_levels", by_levels)?;
            factorial(
                seed,
                &[(b, by_levels.to_vec()), (factor, levels.to_vec())],
                replicates,
            )
        }
        None => factorial(seed, &[(factor, levels.to_vec())], replicates),
    }
}

/// A full factorial: every combination of the factors' levels, each replicated
/// over `replicates` seeds. Values SI.
///
/// Order: the first factor outermost (slowest), the last innermost, then the
/// replicates; run `i`'s seed is [`run_seed`]`(seed, i)`.
///
/// # Errors
///
/// [`StudyError::Config`] for no factors, a factor twice, an empty or
/// non-positive level list, or `replicates = 0`.
pub fn factorial(
    seed: u64,
    levels: &[(Factor, Vec<f64>)],
    replicates: usize,
) -> Result<Vec<RunSpec>, StudyError> {
    check_replicates(replicates)?;
    if levels.is_empty() {
        return Err(StudyError::config(
            "design.levels",
            "{}",
            "at least one factor",
        ));
    }
    for (i, (f, l)) in levels.iter().enumerate() {
        check_levels(&format!("design.levels.{f}"), l)?;
        if levels[..i].iter().any(|(g, _)| g == f) {
            return Err(StudyError::config("design.levels", f, "each factor once"));
        }
    }
    let total = levels
        .iter()
        .try_fold(replicates, |n, (_, l)| n.checked_mul(l.len()))
        .unwrap_or(usize::MAX);
    check_size(total, "fewer levels or replicates")?;
    let points = total / replicates;
    let mut runs = Vec::with_capacity(total);
    for p in 0..points {
        // Mixed-radix digits of p, the last factor fastest.
        let mut rest = p;
        let mut values = vec![(Factor::Rms, 0.0); levels.len()];
        for (slot, (f, l)) in values.iter_mut().zip(levels).rev() {
            *slot = (*f, l[rest % l.len()]);
            rest /= l.len();
        }
        for _ in 0..replicates {
            let index = runs.len();
            runs.push(RunSpec {
                index,
                seed: run_seed(seed, index),
                values: values.clone(),
            });
        }
    }
    Ok(runs)
}

/// A Latin hypercube of `runs` points in the logarithms of the factors'
/// ranges: each factor's range `[lo, hi]` is cut into `runs` strata equal in
/// `log x`, each stratum holds one run, at a uniform point within it, and the
/// strata are paired across factors by independent random permutations.
/// Values SI.
///
/// The sampling draws from a `ChaCha8Rng` seeded with `sample_seed`, factor by
/// factor in the given order (a permutation, then `runs` uniforms); run `i`'s
/// surface seed is [`run_seed`]`(seed, i)`.
///
/// # Errors
///
/// [`StudyError::Config`] for `runs < 2`, no factors, a factor twice, or a
/// range that is not finite with `0 < lo < hi`.
pub fn latin_hypercube(
    seed: u64,
    runs: usize,
    factors: &[(Factor, (f64, f64))],
    sample_seed: u64,
) -> Result<Vec<RunSpec>, StudyError> {
    if runs < 2 {
        return Err(StudyError::config("design.runs", runs, ">= 2"));
    }
    check_size(runs, "lower design.runs")?;
    if factors.is_empty() {
        return Err(StudyError::config(
            "design.factors",
            "[]",
            "at least one factor",
        ));
    }
    for (i, &(f, (lo, hi))) in factors.iter().enumerate() {
        let key = format!("design.ranges.{f}");
        check_positive(&key, lo)?;
        check_positive(&key, hi)?;
        if lo >= hi {
            return Err(StudyError::config(
                key,
                format!("[{lo}, {hi}]"),
                "low < high",
            ));
        }
        if factors[..i].iter().any(|(g, _)| *g == f) {
            return Err(StudyError::config("design.factors", f, "each factor once"));
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(sample_seed);
    let mut columns = Vec::with_capacity(factors.len());
    for &(_, (lo, hi)) in factors {
        let mut strata: Vec<usize> = (0..runs).collect();
        strata.shuffle(&mut rng);
        let (a, b) = (lo.ln(), hi.ln());
        let column: Vec<f64> = strata
            .into_iter()
            .map(|s| {
                let u = (s as f64 + rng.random::<f64>()) / runs as f64;
                // Clamp: exp(ln x) may round a hair outside [lo, hi].
                (a + u * (b - a)).exp().clamp(lo, hi)
            })
            .collect();
        columns.push(column);
    }
    Ok((0..runs)
        .map(|index| RunSpec {
            index,
            seed: run_seed(seed, index),
            values: factors
                .iter()
                .zip(&columns)
                .map(|(&(f, _), c)| (f, c[index]))
                .collect(),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_crosses_and_replicates_in_documented_order() {
        let runs = grid(
            3,
            Factor::LambdaStar,
            &[4.0, 10.0],
            Some((Factor::Rms, &[1e-9, 2e-9])),
            2,
        )
        .unwrap();
        assert_eq!(runs.len(), 8);
        let lam: Vec<f64> = runs.iter().map(|r| r.values[1].1).collect();
        assert_eq!(lam, [4.0, 4.0, 10.0, 10.0, 4.0, 4.0, 10.0, 10.0]);
        assert_eq!(runs[5].values[0], (Factor::Rms, 2e-9));
        for (i, r) in runs.iter().enumerate() {
            assert_eq!(r.index, i);
            assert_eq!(r.seed, run_seed(3, i));
        }
    }

    #[test]
    fn lhs_has_one_run_per_log_stratum() {
        let n = 50;
        let (lo, hi) = Factor::LambdaStar.range();
        let runs = latin_hypercube(
            1,
            n,
            &[
                (Factor::LambdaStar, (lo, hi)),
                (Factor::Rms, Factor::Rms.range()),
            ],
            9,
        )
        .unwrap();
        let mut hit = vec![0; n];
        for r in &runs {
            let u = (r.values[0].1.ln() - lo.ln()) / (hi.ln() - lo.ln());
            hit[((u * n as f64) as usize).min(n - 1)] += 1;
        }
        assert!(hit.iter().all(|&h| h == 1), "{hit:?}");
    }

    #[test]
    fn config_errors_name_the_key() {
        let bad = "[design]\nkind = \"lhs\"\nseed = 1\nruns = 1\n";
        let e = Design::from_toml_str(bad).unwrap().runs().unwrap_err();
        assert!(
            matches!(e, StudyError::Config { ref key, .. } if key == "design.runs"),
            "{e}"
        );
        let bad = "[design]\nkind = \"grid\"\nseed = 1\nfactor = \"rms\"\nlevels = [1, -2]\n";
        let e = Design::from_toml_str(bad).unwrap_err();
        assert_eq!(
            e.to_string(),
            "bad design: `design.levels` = -2, valid: finite and > 0"
        );
        let bad = "[design]\nkind = \"grid\"\nseed = 1\nfactor = \"sigma\"\nlevels = [1]\n";
        let e = Design::from_toml_str(bad).unwrap_err();
        assert!(e.to_string().contains("sigma"), "{e}");
        let bad =
            "[design]\nkind = \"grid\"\nseed = 1\nfactor = \"rms\"\nlevels = [1]\nlevel = 2\n";
        let e = Design::from_toml_str(bad).unwrap_err();
        assert!(e.to_string().contains("level"), "{e}");
    }

    #[test]
    fn config_converts_display_units_to_si() {
        let cfg = r#"
            [slider]
            ignored = true
            [design]
            kind = "grid"
            seed = 5
            factor = "rms"
            levels = [0.5, 2]
            fixed = { mass = 0.4, surface_energy = 10 }
        "#;
        let runs = Design::from_toml_str(cfg).unwrap().runs().unwrap();
        let b = Baseline::model();
        // Display values / an exact power of ten: one rounding after the
        // literal's own, so within 2 ulps (4.5e-16 relative) of the SI literal.
        let close = |f: Factor, want: f64| {
            approx::assert_relative_eq!(runs[1].value(f, &b), want, max_relative = 4.5e-16);
        };
        close(Factor::Rms, 2e-9);
        close(Factor::Mass, 0.4e-6);
        close(Factor::SurfaceEnergy, 10e-3);
        // Not set: the baseline itself, bit for bit.
        assert_eq!(
            runs[1].value(Factor::Load, &b).to_bits(),
            1e-3_f64.to_bits()
        );
    }
}
