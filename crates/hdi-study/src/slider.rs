//! The glue between a study and the slider model: a [`RunSpec`]'s factors set on
//! [`hdi_slider::Params`], its seed on the surface, and the run's summary as an
//! [`Outcome`].

use hdi_slider::{Params, Regime, Simulation, regime_index};

use crate::design::RunSpec;
use crate::error::StudyError;
use crate::factor::{Baseline, Factor};
use crate::record::Outcome;

/// The value \[SI\] of `factor` in `params`: σ = `surface.rms` \[m\], V = `disk.velocity`
/// \[m/s\], λ* = `surface.lambda_star` \[-\], ζ = `contact.damping_ratio` \[-\],
/// m = `slider.mass` \[kg\], F = `suspension.load` \[N\], γ = `lubricant.surface_energy`
/// \[J/m²\], h = `lubricant.thickness` \[m\].
#[must_use]
pub fn factor_value(params: &Params, factor: Factor) -> f64 {
    match factor {
        Factor::Rms => params.surface.rms,
        Factor::Velocity => params.disk.velocity,
        Factor::LambdaStar => params.surface.lambda_star,
        Factor::DampingRatio => params.contact.damping_ratio,
        Factor::Mass => params.slider.mass,
        Factor::Load => params.suspension.load,
        Factor::SurfaceEnergy => params.lubricant.surface_energy,
        Factor::Thickness => params.lubricant.thickness,
    }
}

/// Sets `factor` to `value` \[SI\] in `params` (the fields of [`factor_value`]).
pub fn set_factor(params: &mut Params, factor: Factor, value: f64) {
    let slot = match factor {
        Factor::Rms => &mut params.surface.rms,
        Factor::Velocity => &mut params.disk.velocity,
        Factor::LambdaStar => &mut params.surface.lambda_star,
        Factor::DampingRatio => &mut params.contact.damping_ratio,
        Factor::Mass => &mut params.slider.mass,
        Factor::Load => &mut params.suspension.load,
        Factor::SurfaceEnergy => &mut params.lubricant.surface_energy,
        Factor::Thickness => &mut params.lubricant.thickness,
    };
    *slot = value;
}

/// The study's baseline: the eight factors' values in `params`.
///
/// # Errors
/// [`StudyError::Config`] if a factor's value is not finite and positive.
pub fn baseline_of(params: &Params) -> Result<Baseline, StudyError> {
    Baseline::from_fn(|f| factor_value(params, f))
}

/// The parameters of one run: `params` with the run's factors set and its surface
/// seed.
#[must_use]
pub fn run_params(params: &Params, spec: &RunSpec) -> Params {
    let mut p = params.clone();
    for &(f, v) in &spec.values {
        set_factor(&mut p, f, v);
    }
    p.surface.seed = spec.seed;
    p
}

/// Runs one simulation of a study: builds the run's disk, integrates, and reports
/// z1max, the peak contact pressure and the contact fraction of pad 1.
///
/// # Errors
/// The slider's error, as text (a study records it with the run).
pub fn simulate_run(params: &Params, spec: &RunSpec) -> Result<Outcome, String> {
    let p = run_params(params, spec);
    let run = Simulation::new(p)
        .and_then(|s| s.run())
        .map_err(|e| e.to_string())?;
    let s = &run.summary;
    Ok(Outcome {
        z1max: s.z1max,
        max_contact_pressure: s.max_contact_pressure,
        contact_fraction: s.pads[0].regime_fractions[regime_index(Regime::Contacting)],
        steps: s.work.steps,
        rhs_calls: s.work.rhs_calls,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn baseline_factors_match_the_study_table() {
        // model.md §10: the slider's baseline is the study's.
        let b = baseline_of(&Params::paper_baseline()).unwrap();
        for f in Factor::ALL {
            assert_eq!(b.get(f).to_bits(), f.baseline().to_bits(), "{f:?}");
        }
    }

    #[test]
    fn set_then_read_every_factor() {
        let mut p = Params::paper_baseline();
        for (k, f) in Factor::ALL.into_iter().enumerate() {
            let v = 1.0 + k as f64;
            set_factor(&mut p, f, v);
            assert_eq!(factor_value(&p, f).to_bits(), v.to_bits());
        }
    }
}
