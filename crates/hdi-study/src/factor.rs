//! The eight factors of the parameter study (model.md §10–11, paper §VII) and
//! the baseline they vary from.

use crate::{Response, StudyError};
use std::fmt;
use std::str::FromStr;

/// One of the paper's eight factors `x_1 … x_8` (paper §VII, model.md §11).
///
/// Values are SI on plain `f64`; [`Factor::from_display`] and
/// [`Factor::to_display`] convert from and to the
/// units of the paper's figures and of design configs (nm, mg, mN, mJ/m²).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum Factor {
    /// x1: rms of the undulation σ \[m\].
    Rms,
    /// x2: disk velocity V \[m/s\].
    Velocity,
    /// x3: non-dimensional correlation length λ* = λ/Δx \[-\].
    LambdaStar,
    /// x4: contact damping ratio ζ \[-\].
    DampingRatio,
    /// x5: slider mass m \[kg\].
    Mass,
    /// x6: suspension load F \[N\].
    Load,
    /// x7: surface energy of the lubricant γ \[J/m²\].
    SurfaceEnergy,
    /// x8: lubricant thickness h \[m\].
    Thickness,
}

impl Factor {
    /// The eight factors in the paper's order `x_1 … x_8`.
    pub const ALL: [Factor; 8] = [
        Factor::Rms,
        Factor::Velocity,
        Factor::LambdaStar,
        Factor::DampingRatio,
        Factor::Mass,
        Factor::Load,
        Factor::SurfaceEnergy,
        Factor::Thickness,
    ];

    /// Position in [`Factor::ALL`]: `i - 1` for the paper's `x_i`.
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The stable name used in configs, CSV headers and JSON (`rms`, `velocity`,
    /// `lambda_star`, `damping_ratio`, `mass`, `load`, `surface_energy`,
    /// `thickness`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Factor::Rms => "rms",
            Factor::Velocity => "velocity",
            Factor::LambdaStar => "lambda_star",
            Factor::DampingRatio => "damping_ratio",
            Factor::Mass => "mass",
            Factor::Load => "load",
            Factor::SurfaceEnergy => "surface_energy",
            Factor::Thickness => "thickness",
        }
    }

    /// The paper's symbol: σ, V, λ*, ζ, m, F, γ, h.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Factor::Rms => "σ",
            Factor::Velocity => "V",
            Factor::LambdaStar => "λ*",
            Factor::DampingRatio => "ζ",
            Factor::Mass => "m",
            Factor::Load => "F",
            Factor::SurfaceEnergy => "γ",
            Factor::Thickness => "h",
        }
    }

    /// The paper's words for it (Table I).
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Factor::Rms => "RMS value",
            Factor::Velocity => "Disk velocity",
            Factor::LambdaStar => "Nondimensional correlation length",
            Factor::DampingRatio => "Contact damping ratio",
            Factor::Mass => "Mass of slider",
            Factor::Load => "Load",
            Factor::SurfaceEnergy => "Surface energy of lubricant",
            Factor::Thickness => "Thickness of lubricant",
        }
    }

    /// The SI unit of its values: `m`, `m/s`, `-`, `-`, `kg`, `N`, `J/m²`, `m`.
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            Factor::Rms | Factor::Thickness => "m",
            Factor::Velocity => "m/s",
            Factor::LambdaStar | Factor::DampingRatio => "-",
            Factor::Mass => "kg",
            Factor::Load => "N",
            Factor::SurfaceEnergy => "J/m²",
        }
    }

    /// The unit of design configs and plots: `nm`, `m/s`, `-`, `-`, `mg`, `mN`,
    /// `mJ/m²`, `nm` (the units of model.md §10's table).
    #[must_use]
    pub fn display_unit(self) -> &'static str {
        match self {
            Factor::Rms | Factor::Thickness => "nm",
            Factor::Velocity => "m/s",
            Factor::LambdaStar | Factor::DampingRatio => "-",
            Factor::Mass => "mg",
            Factor::Load => "mN",
            Factor::SurfaceEnergy => "mJ/m²",
        }
    }

    /// A value in display units, converted to SI (divided by an exact power of
    /// ten, so that `0.4` mg gives the same `f64` as the literal `0.4e-6`
    /// wherever a correctly rounded quotient allows).
    #[must_use]
    pub fn from_display(self, value: f64) -> f64 {
        value / self.display_per_si()
    }

    /// An SI value in display units.
    #[must_use]
    pub fn to_display(self, value: f64) -> f64 {
        value * self.display_per_si()
    }

    /// Display units in one SI unit (exact: 1e9, 1, 1e6 or 1e3).
    fn display_per_si(self) -> f64 {
        match self {
            Factor::Rms | Factor::Thickness => 1e9,
            Factor::Velocity | Factor::LambdaStar | Factor::DampingRatio => 1.0,
            Factor::Mass => 1e6,
            Factor::Load | Factor::SurfaceEnergy => 1e3,
        }
    }

    /// The model's baseline value, SI (model.md §10): σ 1 nm, V 10 m/s, λ* 10,
    /// ζ 0.1, m 1.6 mg, F 1 mN, γ 25 mJ/m², h 2 nm.
    #[must_use]
    pub fn baseline(self) -> f64 {
        match self {
            Factor::Rms => 1e-9,
            Factor::Velocity => 10.0,
            Factor::LambdaStar => 10.0,
            Factor::DampingRatio => 0.1,
            Factor::Mass => 1.6e-6,
            Factor::Load => 1e-3,
            Factor::SurfaceEnergy => 25e-3,
            Factor::Thickness => 2e-9,
        }
    }

    /// The range of the parameter study `(low, high)`, SI (model.md §10):
    /// σ 0.25–2 nm, V 5–31 m/s, λ* 4–80, ζ 0.01–0.5, m 0.5–3 mg, F 0.5–2 mN,
    /// γ 10–50 mJ/m², h 1–4 nm.
    #[must_use]
    pub fn range(self) -> (f64, f64) {
        match self {
            Factor::Rms => (0.25e-9, 2e-9),
            Factor::Velocity => (5.0, 31.0),
            Factor::LambdaStar => (4.0, 80.0),
            Factor::DampingRatio => (0.01, 0.5),
            Factor::Mass => (0.5e-6, 3e-6),
            Factor::Load => (0.5e-3, 2e-3),
            Factor::SurfaceEnergy => (10e-3, 50e-3),
            Factor::Thickness => (1e-9, 4e-9),
        }
    }

    /// The paper's regression coefficient `a_ik` for this factor (paper Table I;
    /// the paper's fit is over its runs with z1max < 10 nm).
    #[must_use]
    pub fn paper_coefficient(self, response: Response) -> f64 {
        // paper Table I: (k = 1 from the maximum bouncing height, k = 2 from the
        // maximum contact pressure).
        let (z1max, pressure) = match self {
            Factor::Rms => (3.37, 0.067),
            Factor::Velocity => (2.41, 0.046),
            Factor::LambdaStar => (-2.03, -0.049),
            Factor::DampingRatio => (-1.20, -0.031),
            Factor::Mass => (1.47, 0.035),
            Factor::Load => (-0.21, 0.058),
            Factor::SurfaceEnergy => (-2.73, 0.168),
            Factor::Thickness => (-0.25, 0.005),
        };
        match response {
            Response::Z1max => z1max,
            Response::ContactPressure => pressure,
        }
    }

    /// `"σ [nm]"` and the like: the symbol with the display unit, for axes.
    #[must_use]
    pub fn axis_label(self) -> String {
        match self.display_unit() {
            "-" => self.symbol().to_string(),
            u => format!("{} [{u}]", self.symbol()),
        }
    }
}

impl fmt::Display for Factor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Factor {
    type Err = StudyError;

    /// Parses a stable name ([`Factor::name`]).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Factor::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| {
                StudyError::config(
                    "factor",
                    s,
                    "one of rms, velocity, lambda_star, damping_ratio, mass, load, surface_energy, thickness",
                )
            })
    }
}

/// The values of the eight factors that a run does not set (SI, one a
/// factor), supplied by whoever turns a run into a simulation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Baseline {
    values: [f64; 8],
}

impl Default for Baseline {
    /// [`Baseline::model`].
    fn default() -> Self {
        Baseline::model()
    }
}

impl Baseline {
    /// The baseline of model.md §10 ([`Factor::baseline`] for each factor).
    #[must_use]
    pub fn model() -> Self {
        Baseline {
            values: Factor::ALL.map(Factor::baseline),
        }
    }

    /// A baseline from eight SI values in the order of [`Factor::ALL`].
    ///
    /// # Errors
    ///
    /// [`StudyError::Config`] if a value is not finite and positive (every
    /// factor is positive, and the regression takes its logarithm).
    pub fn new(values: [f64; 8]) -> Result<Self, StudyError> {
        for f in Factor::ALL {
            check_positive(&format!("baseline.{f}"), values[f.index()])?;
        }
        Ok(Baseline { values })
    }

    /// A baseline from a function of the factor, e.g. the slider's parameters.
    ///
    /// # Errors
    ///
    /// As [`Baseline::new`].
    pub fn from_fn(f: impl Fn(Factor) -> f64) -> Result<Self, StudyError> {
        Baseline::new(Factor::ALL.map(f))
    }

    /// The baseline value of `factor`, SI.
    #[must_use]
    pub fn get(&self, factor: Factor) -> f64 {
        self.values[factor.index()]
    }

    /// The eight values in the order of [`Factor::ALL`], SI.
    #[must_use]
    pub fn values(&self) -> [f64; 8] {
        self.values
    }
}

/// Checks that a factor value is finite and positive.
pub(crate) fn check_positive(key: &str, value: f64) -> Result<(), StudyError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(StudyError::config(
            key,
            crate::record::fmt_f64(value),
            "finite and > 0",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_order_is_the_papers() {
        for (i, f) in Factor::ALL.into_iter().enumerate() {
            assert_eq!(f.index(), i);
            assert_eq!(f.name().parse::<Factor>().unwrap(), f);
            assert_eq!(
                serde_json::to_string(&f).unwrap(),
                format!("\"{}\"", f.name())
            );
        }
        assert!("sigma".parse::<Factor>().is_err());
    }

    #[test]
    fn baselines_lie_in_the_study_ranges() {
        for f in Factor::ALL {
            let (lo, hi) = f.range();
            assert!(lo < f.baseline() && f.baseline() < hi, "{f}");
        }
    }

    #[test]
    fn table_one_largest_coefficients_are_the_papers() {
        // model.md §12: the largest for z1max is the rms, for the pressure the
        // surface energy.
        let largest = |r| {
            Factor::ALL
                .into_iter()
                .max_by(|a, b| {
                    a.paper_coefficient(r)
                        .abs()
                        .total_cmp(&b.paper_coefficient(r).abs())
                })
                .unwrap()
        };
        assert_eq!(largest(Response::Z1max), Factor::Rms);
        assert_eq!(largest(Response::ContactPressure), Factor::SurfaceEnergy);
    }

    #[test]
    fn baseline_rejects_non_positive_values() {
        let mut v = Baseline::model().values();
        v[Factor::Mass.index()] = 0.0;
        assert!(matches!(
            Baseline::new(v),
            Err(StudyError::Config { key, .. }) if key == "baseline.mass"
        ));
    }
}
