//! Normal contact laws of a pad on the disk (paper eq. 7) and the contact damping.

use hdi_hertz::Hertz;

use crate::error::{ForcesError, check};

/// The normal contact force F_c(δ, δ̇) of a pad indenting the disk by δ = −g ≥ 0.
///
/// Every law is clamped to `F_c ≥ 0` by [`ContactLaw::force`]: a contact cannot pull.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum ContactLaw {
    /// The paper's spring–damper, `F_c = k_d δ + c_d δ̇` (eq. 7). The damper term jumps
    /// in at touch-down by `c_d δ̇`.
    Linear {
        /// Contact stiffness k_d \[N/m\]; finite and > 0 (the Hertz secant at the static load).
        stiffness: f64,
        /// Contact damping c_d \[N s/m\]; finite and ≥ 0 (see [`contact_damping`]).
        damping: f64,
    },
    /// Hunt & Crossley (1975) with a linear spring, `F_c = k δ (1 + α δ̇)`: the damping
    /// vanishes with δ, so the force is continuous at touch-down.
    HuntCrossley {
        /// Contact stiffness k \[N/m\]; finite and > 0.
        stiffness: f64,
        /// Hunt–Crossley damping factor α \[s/m\]; finite and ≥ 0. `α = c_d/(k δ_s)` matches
        /// the linear law's damping at the static indentation δ_s
        /// ([`ContactLaw::hunt_crossley_matching`]).
        damping: f64,
    },
    /// Hunt–Crossley on the nonlinear Hertz law, `F_c = (4/3) E* √R δ^{3/2} (1 + α δ̇)`
    /// (model.md §7's option).
    HertzHuntCrossley {
        /// The Hertz sphere-on-flat contact of the pad.
        hertz: Hertz,
        /// Hunt–Crossley damping factor α \[s/m\]; finite and ≥ 0.
        damping: f64,
    },
}

impl ContactLaw {
    /// A linear-spring Hunt–Crossley law whose damping equals the linear law's c_d at
    /// the static indentation δ_s \[m\]: `α = c_d/(k δ_s)`, with stiffness k \[N/m\] and
    /// damping c_d \[N s/m\].
    ///
    /// # Errors
    /// [`ForcesError::OutOfRange`] unless k, δ_s > 0 and c_d ≥ 0, all finite.
    pub fn hunt_crossley_matching(
        stiffness: f64,
        damping: f64,
        static_indentation: f64,
    ) -> Result<ContactLaw, ForcesError> {
        check::positive("stiffness", stiffness)?;
        check::non_negative("damping", damping)?;
        check::positive("static_indentation", static_indentation)?;
        let law = ContactLaw::HuntCrossley {
            stiffness,
            damping: damping / (stiffness * static_indentation),
        };
        law.validate()?;
        Ok(law)
    }

    /// Checks the law's parameters.
    ///
    /// # Errors
    /// [`ForcesError::OutOfRange`] naming `stiffness` (finite, > 0) or `damping`
    /// (finite, ≥ 0); [`ForcesError::Hertz`] for an invalid Hertz contact.
    pub fn validate(&self) -> Result<(), ForcesError> {
        match *self {
            ContactLaw::Linear { stiffness, damping }
            | ContactLaw::HuntCrossley { stiffness, damping } => {
                check::positive("stiffness", stiffness)?;
                check::non_negative("damping", damping)?;
            }
            ContactLaw::HertzHuntCrossley { hertz, damping } => {
                hertz.validate()?;
                check::non_negative("damping", damping)?;
            }
        }
        Ok(())
    }

    /// Normal contact force F_c \[N\] at indentation δ \[m\] and its rate δ̇ \[m/s\], clamped
    /// to `F_c ≥ 0` (NaN gives 0).
    ///
    /// Outside contact (`δ < 0`) the laws are extended as written (then clamped), so an
    /// integrator that keeps the contacting law to the end of a landed step sees a
    /// smooth force.
    #[inline]
    #[must_use]
    pub fn force(&self, delta: f64, delta_rate: f64) -> f64 {
        let f = match *self {
            ContactLaw::Linear { stiffness, damping } => stiffness * delta + damping * delta_rate,
            ContactLaw::HuntCrossley { stiffness, damping } => {
                stiffness * delta * (1.0 + damping * delta_rate)
            }
            ContactLaw::HertzHuntCrossley { hertz, damping } => {
                hertz.load(delta) * (1.0 + damping * delta_rate)
            }
        };
        f.max(0.0)
    }

    /// Indentation δ \[m\] at which the law carries a static load W \[N\] (δ̇ = 0); 0 for W ≤ 0.
    #[inline]
    #[must_use]
    pub fn static_indentation(&self, w: f64) -> f64 {
        let w = w.max(0.0);
        match *self {
            ContactLaw::Linear { stiffness, .. } | ContactLaw::HuntCrossley { stiffness, .. } => {
                w / stiffness
            }
            ContactLaw::HertzHuntCrossley { hertz, .. } => hertz.indentation(w),
        }
    }
}

/// Contact damping c_d = 2ζ√(k_d m/3) \[N s/m\] from the damping ratio ζ \[-\], the contact
/// stiffness k_d \[N/m\] and the slider mass m \[kg\] (model.md §7: each pad carries a third
/// of the mass in the bounce mode).
///
/// A pure law: no validation (see [`contact_damping_checked`]); negative arguments give
/// a meaningless (possibly NaN) value.
#[inline]
#[must_use]
pub fn contact_damping(damping_ratio: f64, stiffness: f64, mass: f64) -> f64 {
    2.0 * damping_ratio * (stiffness * mass / 3.0).sqrt()
}

/// [`contact_damping`] with its arguments checked.
///
/// # Errors
/// [`ForcesError::OutOfRange`] naming `damping_ratio` (finite, ≥ 0), `stiffness` or
/// `mass` (finite, > 0).
pub fn contact_damping_checked(
    damping_ratio: f64,
    stiffness: f64,
    mass: f64,
) -> Result<f64, ForcesError> {
    check::non_negative("damping_ratio", damping_ratio)?;
    check::positive("stiffness", stiffness)?;
    check::positive("mass", mass)?;
    Ok(contact_damping(damping_ratio, stiffness, mass))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn baseline_damping() {
        // k_d = 4.168e5 N/m, m = 1.6 mg, ζ = 0.1 (model.md §10):
        // c_d = 0.2 √(4.168e5 × 1.6e-6 / 3) = 0.2 √0.22229 = 0.094296 N s/m.
        let c = contact_damping_checked(0.1, 4.168e5, 1.6e-6).unwrap();
        let exact = 0.2 * (4.168e5_f64 * 1.6e-6 / 3.0).sqrt();
        assert!((c - exact).abs() <= 1e-15 * exact);
        assert!((c - 0.094296).abs() < 5e-7, "c_d = {c}");
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "the clamp returns exactly 0.0")]
    fn clamped_and_nan_safe() {
        let law = ContactLaw::Linear {
            stiffness: 1e5,
            damping: 0.1,
        };
        assert_eq!(law.force(1e-9, -1.0), 0.0); // 1e-4 − 0.1 < 0
        assert_eq!(law.force(f64::NAN, 0.0), 0.0);
        let hc = ContactLaw::HuntCrossley {
            stiffness: 1e5,
            damping: 10.0,
        };
        assert_eq!(hc.force(1e-9, -0.2), 0.0); // 1 + α δ̇ < 0
        assert_eq!(hc.force(0.0, 5.0), 0.0);
    }
}
