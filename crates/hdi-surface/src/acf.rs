//! Target autocorrelation functions of random surfaces.

/// Decay constant of the autocorrelation: C(λ) = σ² exp(−2.3) ≈ 0.1 σ², so λ
/// is the lag of 10 % correlation (Patir 1978; model.md §4).
pub const DECAY: f64 = 2.3;

/// Shape of the autocorrelation C(r) of a homogeneous isotropic random
/// surface, r = |lag|.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Acf {
    /// C(r) = σ² exp(−2.3 r/λ) (model.md §4). The default.
    #[default]
    Exponential,
    /// C(r) = σ² exp(−2.3 (r/λ)²).
    Gaussian,
}

impl Acf {
    /// Normalised autocorrelation ρ(r) = C(r)/σ² \[-\] at lag distance r \[m\]
    /// for correlation length λ \[m\].
    #[inline]
    #[must_use]
    pub fn correlation(self, r: f64, lambda: f64) -> f64 {
        let q = r.abs() / lambda;
        match self {
            Acf::Exponential => (-DECAY * q).exp(),
            Acf::Gaussian => (-DECAY * q * q).exp(),
        }
    }

    /// Lag distance \[m\] where ρ falls to exactly 0.1, for correlation length λ
    /// \[m\]: λ ln 10 / 2.3 (exponential) or λ √(ln 10 / 2.3) (Gaussian), a
    /// hair (0.1 % / 0.05 %) beyond λ because exp(−2.3) = 0.1003.
    #[must_use]
    pub fn ten_percent_lag(self, lambda: f64) -> f64 {
        let ratio = std::f64::consts::LN_10 / DECAY;
        match self {
            Acf::Exponential => lambda * ratio,
            Acf::Gaussian => lambda * ratio.sqrt(),
        }
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn ten_percent_lag_is_where_rho_is_a_tenth() {
        for acf in [Acf::Exponential, Acf::Gaussian] {
            let lambda = 2e-5;
            let r = acf.ten_percent_lag(lambda);
            // Closed form: a few ulps of exp near 0.1.
            assert!((acf.correlation(r, lambda) - 0.1).abs() < 1e-15);
            assert!((acf.correlation(0.0, lambda) - 1.0).abs() < 1e-15);
            assert!((acf.correlation(lambda, lambda) - (-2.3f64).exp()).abs() < 1e-15);
        }
    }
}
