//! The log-log multiple regression of model.md §11 (paper §VII, eq. 13).

use crate::{Factor, Response, RunRecord, StudyError};
use nalgebra::{DMatrix, DVector};

/// Which runs enter the fit (model.md §11): those whose output `z1max` lies between
/// two bounds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Filter {
    /// Lower bound on z1max, exclusive \[m\]; default 0 (the logarithm needs a
    /// positive height: a pad that never left the disk has z1max ≤ 0).
    pub z1max_min: f64,
    /// Upper bound on z1max, exclusive \[m\]; default 10 nm (paper §VII).
    pub z1max_max: f64,
}

impl Filter {
    /// Every run that finished, whatever its z1max (the runs need not record one).
    pub const NONE: Filter = Filter {
        z1max_min: f64::NEG_INFINITY,
        z1max_max: f64::INFINITY,
    };
}

impl Default for Filter {
    fn default() -> Self {
        Filter {
            z1max_min: 0.0,
            z1max_max: 10e-9, // paper Table I: z1max < 10 nm
        }
    }
}

/// How many runs the filter left out, and why.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Exclusions {
    /// Runs that failed.
    pub failed: usize,
    /// Runs with z1max outside the filter's bounds (or not finite, or not recorded
    /// while the filter has bounds).
    pub outside_filter: usize,
    /// Runs whose response is not finite and positive (no logarithm).
    pub non_positive_response: usize,
}

/// One fitted exponent `a_i` of `log y = a_0 + Σ a_i log x_i`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Coefficient {
    /// The factor `x_i`.
    pub factor: Factor,
    /// The exponent `a_i` \[-\].
    pub value: f64,
    /// Its standard error, from σ̂² (XᵀX)⁻¹ \[-\].
    pub std_error: f64,
    /// `a_i / max_j |a_j|` over the fitted factors (paper Fig. 12 shows its
    /// magnitude) \[-\].
    pub normalized: f64,
    /// The paper's value (Table I) \[-\], for its two responses.
    pub paper: Option<f64>,
}

/// A factor left out of the fit because it did not vary over the runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dropped {
    /// The factor.
    pub factor: Factor,
    /// Its value in every run, SI.
    pub value: f64,
    /// Why, in words.
    pub note: String,
}

/// The least-squares fit of `ln y = a_0 + Σ a_i ln x_i` (paper eq. 13) for one
/// response, with `x_i` in SI.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Regression {
    /// The response `y`: the name of a recorded output.
    pub response: String,
    /// Runs in the fit.
    pub n: usize,
    /// Residual degrees of freedom, `n − p − 1` for `p` fitted factors.
    pub dof: usize,
    /// The intercept `a_0` (natural logarithms, SI units of x and y) \[-\].
    pub intercept: f64,
    /// Its standard error \[-\].
    pub intercept_std_error: f64,
    /// The exponents of the factors that varied, in the order of [`Factor::ALL`].
    pub coefficients: Vec<Coefficient>,
    /// The factors that did not vary, left out.
    pub dropped: Vec<Dropped>,
    /// Multiple correlation coefficient R = √(1 − RSS/TSS) \[-\] (paper: 0.94,
    /// 0.97).
    pub r: f64,
    /// Residual standard deviation σ̂ = √(RSS/dof), in ln y \[-\].
    pub residual_std: f64,
    /// Runs left out by the filter.
    pub excluded: Exclusions,
}

impl Regression {
    /// The exponent of `factor`, if it was fitted.
    #[must_use]
    pub fn coefficient(&self, factor: Factor) -> Option<&Coefficient> {
        self.coefficients.iter().find(|c| c.factor == factor)
    }
}

/// Fits the recorded output `response` over the runs that pass `filter` (model.md
/// §11: status ok, `z1max_min < z1max < z1max_max`, and a positive response).
///
/// # Errors
///
/// As [`fit_power_law`].
pub fn regress(
    records: &[RunRecord],
    response: &str,
    filter: &Filter,
) -> Result<Regression, StudyError> {
    let mut excluded = Exclusions::default();
    let mut samples = Vec::new();
    let bounded = *filter != Filter::NONE;
    for r in records {
        let Some(o) = r.outputs() else {
            excluded.failed += 1;
            continue;
        };
        if bounded {
            let z = o.get("z1max").unwrap_or(f64::NAN);
            if !(z > filter.z1max_min && z < filter.z1max_max) {
                excluded.outside_filter += 1;
                continue;
            }
        }
        let y = o.get(response).unwrap_or(f64::NAN);
        if !(y.is_finite() && y > 0.0) {
            excluded.non_positive_response += 1;
            continue;
        }
        samples.push((r.values, y));
    }
    let mut fit = fit_power_law(&samples, response)?;
    fit.excluded = excluded;
    Ok(fit)
}

/// Least squares on `ln y = a_0 + Σ a_i ln x_i` over samples `(x, y)` (x the
/// eight factor values, SI, in the order of [`Factor::ALL`]; every value
/// finite and positive), by the SVD of the centred, column-scaled design
/// matrix. Factors constant over the samples are dropped with a note.
///
/// Standard errors: `Cov(a) = σ̂² (XᵀX)⁻¹` with `σ̂² = RSS/(n − p − 1)`.
///
/// # Errors
///
/// [`StudyError::TooFewRuns`] for fewer than `p + 2` samples,
/// [`StudyError::NothingVaries`] when no factor varies over them,
/// [`StudyError::RankDeficient`] when the varying factors are collinear in
/// log space, [`StudyError::Config`] for a sample value that is not finite and
/// positive or a response constant over the samples (R is then undefined).
pub fn fit_power_law(
    samples: &[([f64; 8], f64)],
    response: &str,
) -> Result<Regression, StudyError> {
    for (x, y) in samples {
        for f in Factor::ALL {
            crate::factor::check_positive(&format!("sample.{f}"), x[f.index()])?;
        }
        crate::factor::check_positive(&format!("sample.{response}"), *y)?;
    }
    let n = samples.len();
    let ln_y: Vec<f64> = samples.iter().map(|(_, y)| y.ln()).collect();
    // Columns: the factors whose logarithm varies.
    let mut varying = Vec::new();
    let mut dropped = Vec::new();
    for f in Factor::ALL {
        let col: Vec<f64> = samples.iter().map(|(x, _)| x[f.index()].ln()).collect();
        if n > 0 && is_constant(&col) {
            dropped.push(Dropped {
                factor: f,
                value: samples[0].0[f.index()],
                note: "constant over the runs: no exponent can be fitted".into(),
            });
        } else if n > 0 {
            varying.push((f, col));
        }
    }
    let p = varying.len();
    if n >= 2 && p == 0 {
        return Err(StudyError::NothingVaries {
            response: response.to_string(),
            usable: n,
        });
    }
    if n < p + 2 || n < 2 {
        return Err(StudyError::TooFewRuns {
            response: response.to_string(),
            usable: n,
            needed: p.max(1) + 2,
        });
    }
    if is_constant(&ln_y) {
        return Err(StudyError::config(
            format!("sample.{response}"),
            samples[0].1,
            "a response that varies over the runs",
        ));
    }
    let columns: Vec<Vec<f64>> = varying.iter().map(|(_, c)| c.clone()).collect();
    let fit = ols(&columns, &ln_y).map_err(|rank| StudyError::RankDeficient {
        response: response.to_string(),
        rank,
        columns: p,
        factors: varying
            .iter()
            .map(|(f, _)| f.name())
            .collect::<Vec<_>>()
            .join(", "),
    })?;
    let (a, dof, rss, tss, sigma2) = (&fit.coef, fit.dof, fit.rss, fit.tss, fit.sigma2);
    let cov_a = |j: usize, k: usize| fit.cov[(j, k)];
    let intercept = fit.intercept;
    let var0 = fit.intercept_var;
    let a_max = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let coefficients = varying
        .iter()
        .enumerate()
        .map(|(j, (f, _))| Coefficient {
            factor: *f,
            value: a[j],
            std_error: cov_a(j, j).max(0.0).sqrt(),
            normalized: if a_max > 0.0 { a[j] / a_max } else { 0.0 },
            paper: Response::from_name(response).map(|r| f.paper_coefficient(r)),
        })
        .collect();
    Ok(Regression {
        response: response.to_owned(),
        n,
        dof,
        intercept,
        intercept_std_error: var0.max(0.0).sqrt(),
        coefficients,
        dropped,
        r: (1.0 - rss / tss).clamp(0.0, 1.0).sqrt(),
        residual_std: sigma2.sqrt(),
        excluded: Exclusions::default(),
    })
}

/// An ordinary least-squares fit of `y = c + Σ b_j x_j` with an intercept.
pub(crate) struct Ols {
    /// The slopes b_j, one per column.
    pub coef: Vec<f64>,
    /// Their covariance σ̂² (XᵀX)⁻¹ (centred X).
    pub cov: DMatrix<f64>,
    /// The intercept c.
    pub intercept: f64,
    /// Its variance σ̂²/n + x̄ᵀ Cov(b) x̄.
    pub intercept_var: f64,
    /// Residual sum of squares.
    pub rss: f64,
    /// Total sum of squares about the mean of y.
    pub tss: f64,
    /// Residual degrees of freedom, n − p − 1.
    pub dof: usize,
    /// σ̂² = RSS/dof.
    pub sigma2: f64,
}

impl Ols {
    /// Multiple correlation coefficient R = √(1 − RSS/TSS).
    pub fn r(&self) -> f64 {
        (1.0 - self.rss / self.tss).clamp(0.0, 1.0).sqrt()
    }
}

/// Least squares of `y` on `columns` (each as long as `y`, at least one, and
/// `y.len() ≥ columns.len() + 2`), by the SVD of the centred, column-scaled design
/// matrix: the intercept separates, and the rank test compares like with like. `Err`
/// gives the numerical rank when it is below the number of columns.
pub(crate) fn ols(columns: &[Vec<f64>], y: &[f64]) -> Result<Ols, usize> {
    let n = y.len();
    let p = columns.len();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let y_mean = mean(y);
    let yc = DVector::from_iterator(n, y.iter().map(|v| v - y_mean));
    let tss = yc.norm_squared();
    let mut x_mean = Vec::with_capacity(p);
    let mut scale = Vec::with_capacity(p);
    let mut xs = DMatrix::<f64>::zeros(n, p);
    for (j, col) in columns.iter().enumerate() {
        let m = mean(col);
        let s = col.iter().map(|v| (v - m) * (v - m)).sum::<f64>().sqrt();
        for (i, v) in col.iter().enumerate() {
            xs[(i, j)] = if s > 0.0 { (v - m) / s } else { 0.0 };
        }
        x_mean.push(m);
        scale.push(if s > 0.0 { s } else { 1.0 });
    }
    let svd = xs.clone().svd(true, true);
    let (Some(u), Some(v_t)) = (&svd.u, &svd.v_t) else {
        return Err(0);
    };
    let sv = &svd.singular_values;
    let s_max = sv.max();
    // Rank tolerance: columns of unit norm have singular values ≤ √p; a
    // relative 1e-9 is far above round-off (≈1e-15·√n) and far below any
    // collinearity a design leaves by chance.
    let rank = sv.iter().filter(|&&s| s > 1e-9 * s_max).count();
    if rank < p || p == 0 {
        return Err(rank);
    }
    // b = V Σ⁻¹ Uᵀ y_c; Cov(b) = σ̂² V Σ⁻² Vᵀ.
    let uty = u.transpose() * &yc;
    let mut b = DVector::zeros(p);
    let mut w = DMatrix::zeros(p, p); // V Σ⁻¹
    for k in 0..p {
        for j in 0..p {
            w[(j, k)] = v_t[(k, j)] / sv[k];
        }
    }
    for j in 0..p {
        b[j] = (0..p).map(|k| w[(j, k)] * uty[k]).sum();
    }
    let resid = &yc - &xs * &b;
    let rss = resid.norm_squared();
    let dof = n.saturating_sub(p + 1).max(1);
    let sigma2 = rss / dof as f64;
    let cov_b = &w * w.transpose() * sigma2;
    let coef: Vec<f64> = (0..p).map(|j| b[j] / scale[j]).collect();
    let cov = DMatrix::from_fn(p, p, |j, k| cov_b[(j, k)] / (scale[j] * scale[k]));
    let intercept = y_mean - (0..p).map(|j| coef[j] * x_mean[j]).sum::<f64>();
    // Var(c) = σ̂²/n + x̄ᵀ Cov(b) x̄ (the centred intercept ȳ is uncorrelated with the
    // slopes).
    let mut intercept_var = sigma2 / n as f64;
    for j in 0..p {
        for k in 0..p {
            intercept_var += x_mean[j] * cov[(j, k)] * x_mean[k];
        }
    }
    Ok(Ols {
        coef,
        cov,
        intercept,
        intercept_var,
        rss,
        tss,
        dof,
        sigma2,
    })
}

/// Whether logarithms are constant: their spread at round-off of their size
/// (values that differ in the last bits only are one value in a config).
fn is_constant(ln: &[f64]) -> bool {
    let (lo, hi) = ln
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    hi - lo <= 1e-12 * lo.abs().max(hi.abs()).max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_line_through_three_points() {
        // ln y = 1 + 2 ln σ + ε with residuals (+e, −2e, +e) at ln σ = −1, 0, 1:
        // the least-squares slope is exactly 2 (the residuals are orthogonal to
        // the centred x), RSS = 6e², σ̂² = 6e²/1, Var(a) = σ̂²/Σ(x−x̄)² = 3e².
        let e = 0.01;
        let samples: Vec<([f64; 8], f64)> = [(-1.0, e), (0.0, -2.0 * e), (1.0, e)]
            .into_iter()
            .map(|(lx, r): (f64, f64)| {
                let mut x = crate::Baseline::model().values();
                x[0] = lx.exp();
                (x, (1.0 + 2.0 * lx + r).exp())
            })
            .collect();
        let fit = fit_power_law(&samples, "z1max").unwrap();
        assert_eq!((fit.n, fit.dof, fit.dropped.len()), (3, 1, 7));
        let c = fit.coefficients[0];
        // Round-off of a 3×1 fit: a few ulps of values near 1.
        assert!((c.value - 2.0).abs() < 1e-13, "{}", c.value);
        assert!(
            (c.std_error - 3f64.sqrt() * e).abs() < 1e-13,
            "{}",
            c.std_error
        );
        assert!((fit.intercept - 1.0).abs() < 1e-13);
        // Var(a_0) = σ̂²/n at x̄ = 0: 6e²/3 = 2e².
        assert!((fit.intercept_std_error - 2f64.sqrt() * e).abs() < 1e-13);
        assert_eq!(c.normalized.to_bits(), 1f64.to_bits()); // a/|a|
    }
}
