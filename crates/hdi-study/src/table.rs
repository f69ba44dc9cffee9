//! Table I: both regressions, and their `regression.json` and `regression.md`.

use crate::analysis::{Bootstrap, bootstrap, samples};
use crate::atomic::write_atomic;
use crate::{Factor, Filter, Regression, Response, RunRecord, StudyError, regress};
use std::fmt::Write as _;
use std::path::Path;

/// The paper's Table I, ours: the fits of both responses over the same runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TableOne {
    /// The runs fitted.
    pub filter: Filter,
    /// Runs offered to the fit (all records, failed ones included).
    pub runs: usize,
    /// Runs in the design; more than `runs` for a partial merge, whose outputs say so
    /// ("8 of 12 runs"). [`TableOne::fit`] sets it to `runs`.
    pub design_runs: usize,
    /// y1: the maximum bouncing height of pad 1.
    pub z1max: Regression,
    /// y2: the maximum contact pressure of pad 1.
    pub contact_pressure: Regression,
    /// Bootstrap intervals of both fits, when asked for ([`TableOne::with_bootstrap`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bootstrap: Option<TableBootstrap>,
}

/// The bootstrap of both responses of Table I, resampling the same runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TableBootstrap {
    /// Intervals of the z1max fit.
    pub z1max: Bootstrap,
    /// Intervals of the contact-pressure fit.
    pub contact_pressure: Bootstrap,
}

/// Resamples of the bootstrap that `hdi study` reports: 1000 (the percentile
/// intervals' ends then move by some 0.1 of a standard error between seeds; Efron &
/// Tibshirani 1993, §13.3 ask for 1000 or more for 95 % intervals).
pub const BOOTSTRAP_RESAMPLES: usize = 1000;

impl TableOne {
    /// Fits both responses over `records` (model.md §11).
    ///
    /// # Errors
    ///
    /// As [`regress`].
    pub fn fit(records: &[RunRecord], filter: &Filter) -> Result<TableOne, StudyError> {
        Ok(TableOne {
            filter: *filter,
            runs: records.len(),
            design_runs: records.len(),
            z1max: regress(records, Response::Z1max.name(), filter)?,
            contact_pressure: regress(records, Response::ContactPressure.name(), filter)?,
            bootstrap: None,
        })
    }

    /// The same table with 95 % bootstrap intervals of every coefficient and of R for
    /// both responses: `resamples` refits on the fitted runs drawn with replacement
    /// (the same draws for both responses), seeded with `seed`.
    ///
    /// # Errors
    /// As [`bootstrap`].
    pub fn with_bootstrap(
        mut self,
        records: &[RunRecord],
        resamples: usize,
        seed: u64,
    ) -> Result<TableOne, StudyError> {
        let run = |r: Response| {
            bootstrap(
                &samples(records, r.name(), &self.filter),
                r.name(),
                resamples,
                0.95,
                seed,
            )
        };
        self.bootstrap = Some(TableBootstrap {
            z1max: run(Response::Z1max)?,
            contact_pressure: run(Response::ContactPressure)?,
        });
        Ok(self)
    }

    /// The fit of `response`.
    #[must_use]
    pub fn get(&self, response: Response) -> &Regression {
        match response {
            Response::Z1max => &self.z1max,
            Response::ContactPressure => &self.contact_pressure,
        }
    }

    /// The text of `regression.json` (pretty-printed serde JSON, with a final newline).
    #[must_use]
    pub fn to_json(&self) -> String {
        // A TableOne is numbers, strings and lists of them: serialisation cannot fail.
        let mut text = serde_json::to_string_pretty(self).unwrap_or_default();
        text.push('\n');
        text
    }

    /// Writes `regression.json` ([`TableOne::to_json`]), atomically.
    ///
    /// # Errors
    ///
    /// [`StudyError::Io`] with the path.
    pub fn write_json(&self, path: &Path) -> Result<(), StudyError> {
        write_atomic(path, self.to_json().as_bytes())
    }

    /// Writes `regression.md` ([`TableOne::to_markdown`]), atomically.
    ///
    /// # Errors
    ///
    /// [`StudyError::Io`] with the path.
    pub fn write_markdown(&self, path: &Path) -> Result<(), StudyError> {
        write_atomic(path, self.to_markdown().as_bytes())
    }

    /// The paper's Table I layout: one row per factor, ours ± s.e. beside the
    /// paper's for both responses, a sign-agreement column each; then R beside
    /// the paper's 0.94 and 0.97, and the runs fitted.
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let hi = self.filter.z1max_max * 1e9;
        let lo = self.filter.z1max_min * 1e9;
        let _ = writeln!(s, "# Multiple regression coefficients (paper Table I)\n");
        if self.runs < self.design_runs {
            let _ = writeln!(
                s,
                "**Partial: {} of {} runs** of the design (a merge of incomplete shards); \
                 the fit below is of those runs only.\n",
                self.runs, self.design_runs
            );
        }
        let _ = writeln!(
            s,
            "Fit of `log y_k = a_0k + Σ a_ik log x_i` over the runs with {lo} nm < z1max < {hi} nm \
             (x_i in SI; ours ± one standard error). \"sign\" is ✓ when our sign is the paper's; \
             (n.s.) marks an exponent within two standard errors of zero.\n"
        );
        if let Some(bt) = &self.bootstrap {
            let _ = writeln!(
                s,
                "Brackets: the 95 % bootstrap interval ({} resamples of the fitted runs, seed {}).\n",
                bt.z1max.resamples, bt.z1max.seed
            );
        }
        s.push_str(
            "| i | factor | k = 1: z1max, ours | paper | sign \
             | k = 2: contact pressure, ours | paper | sign |\n",
        );
        s.push_str("|---|---|---:|---:|:-:|---:|---:|:-:|\n");
        for f in Factor::ALL {
            let _ = write!(
                s,
                "| {} | {} ({}) ",
                f.index() + 1,
                f.description(),
                f.symbol()
            );
            for r in Response::ALL {
                let paper = f.paper_coefficient(r);
                let paper_s = paper_fmt(r, paper);
                match self.get(r).coefficient(f) {
                    Some(c) => {
                        let mut sign = String::from(if c.value.signum() == paper.signum() {
                            "✓"
                        } else {
                            "✗"
                        });
                        if c.value.abs() < 2.0 * c.std_error {
                            sign.push_str(" (n.s.)");
                        }
                        let (v, e) = (sig3(c.value), sig3(c.std_error));
                        let ci = self
                            .bootstrap
                            .as_ref()
                            .map(|b| match r {
                                Response::Z1max => &b.z1max,
                                Response::ContactPressure => &b.contact_pressure,
                            })
                            .and_then(|b| b.coefficients.iter().find(|(g, _)| *g == f))
                            .map_or_else(String::new, |(_, i)| {
                                format!(" [{}, {}]", sig3(i.lo), sig3(i.hi))
                            });
                        let _ = write!(s, "| {v} ± {e}{ci} | {paper_s} | {sign} ");
                    }
                    None => {
                        let _ = write!(s, "| (constant, not fitted) | {paper_s} | – ");
                    }
                }
            }
            s.push_str("|\n");
        }
        let (a, b) = (&self.z1max, &self.contact_pressure);
        s.push_str("\n| | z1max | contact pressure |\n|---|---:|---:|\n");
        let _ = writeln!(
            s,
            "| multiple correlation R, ours | {:.3} | {:.3} |",
            a.r, b.r
        );
        if let Some(bt) = &self.bootstrap {
            let _ = writeln!(
                s,
                "| R, 95 % bootstrap interval | [{:.3}, {:.3}] | [{:.3}, {:.3}] |",
                bt.z1max.r.lo, bt.z1max.r.hi, bt.contact_pressure.r.lo, bt.contact_pressure.r.hi
            );
        }
        let _ = writeln!(
            s,
            "| multiple correlation R, paper | {:.2} | {:.2} |",
            Response::Z1max.paper_correlation(),
            Response::ContactPressure.paper_correlation()
        );
        let _ = writeln!(
            s,
            "| runs fitted n (dof) | {} ({}) | {} ({}) |",
            a.n, a.dof, b.n, b.dof
        );
        let _ = writeln!(
            s,
            "| intercept a_0 (ln, SI) | {} ± {} | {} ± {} |",
            sig3(a.intercept),
            sig3(a.intercept_std_error),
            sig3(b.intercept),
            sig3(b.intercept_std_error)
        );
        let agree = |g: &Regression| {
            let n = g
                .coefficients
                .iter()
                .filter(|c| c.paper.is_some_and(|p| c.value.signum() == p.signum()))
                .count();
            format!("{n} of {}", g.coefficients.len())
        };
        let _ = writeln!(
            s,
            "| signs agreeing with the paper | {} | {} |",
            agree(a),
            agree(b)
        );
        s.push('\n');
        for g in [a, b] {
            let ex = g.excluded;
            let _ = writeln!(
                s,
                "- {}: of {} runs, {} failed, {} outside the z1max filter, {} without a positive response.",
                Response::from_name(&g.response)
                    .map_or(g.response.clone(), |r| r.description().to_owned()),
                self.runs,
                ex.failed,
                ex.outside_filter,
                ex.non_positive_response
            );
        }
        for d in &a.dropped {
            let _ = writeln!(
                s,
                "- {} ({}) = {:e} {}: {}",
                d.factor.description(),
                d.factor.symbol(),
                d.value,
                d.factor.unit(),
                d.note
            );
        }
        s
    }
}

/// A paper value as Table I prints it: two decimals for z1max, three for the
/// pressure.
fn paper_fmt(r: Response, v: f64) -> String {
    match r {
        Response::Z1max => format!("{v:.2}"),
        Response::ContactPressure => format!("{v:.3}"),
    }
}

/// Three significant figures, without an exponent for ordinary sizes.
fn sig3(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() {
        return format!("{x}");
    }
    if !(1e-3..1e4).contains(&a) {
        return format!("{x:.2e}");
    }
    let digits = (2 - a.log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::sig3;

    #[test]
    fn three_significant_figures() {
        assert_eq!(sig3(3.3712), "3.37");
        assert_eq!(sig3(-0.04912), "-0.0491");
        assert_eq!(sig3(123.4), "123");
        assert_eq!(sig3(-21.234), "-21.2");
        assert_eq!(sig3(1.5e-5), "1.50e-5");
    }
}
