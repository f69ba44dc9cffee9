//! The Hertz formulas exactly as the paper's text prints them, kept to show why
//! they are not used.
//!
//! Paper §IV prints `2/E = (1 − ν_s²)/E_s + (1 − ν_d²)/E_d` (eq. 11),
//! `a_H = (3WR/4E)^{1/3} / 2^{1/6}` and `δ = a_H²/2R`. Against the textbook laws
//! ([`Hertz`](crate::Hertz)) these give `E = 2E*`, `a_H` smaller by √2 and `δ`
//! smaller by 4, so the stiffness `k_d = W/δ` comes out exactly **4×** the Hertz
//! value for the same inputs. With the paper's own inputs (R = 5 mm,
//! W = F/3 + F_m = 1.904 mN) they give 1.667e6 N/m, not the printed 4.17e5 N/m;
//! they reach 4.17e5 only with radii near 0.34 mm (W = F/3 + F_m) or 0.14 mm
//! (W = F + F_m), which the paper does not use. The textbook laws reproduce the
//! printed number with the paper's inputs, so model.md §7 takes the printed
//! formulas as garbled.

use crate::error::{HertzError, positive};
use crate::material::Material;

/// The paper's printed (garbled) sphere-on-flat formulas; see the [module docs](self).
///
/// Not for simulation: for comparison with [`Hertz`](crate::Hertz) only.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedHertz {
    /// Equivalent modulus E \[Pa\] of the paper's eq. (11), 2/E = Σ(1 − ν²)/E, i.e. E = 2E*.
    pub equivalent_modulus: f64,
    /// Radius of curvature of the pad R \[m\].
    pub radius: f64,
}

impl PrintedHertz {
    /// The printed formulas for a sphere of material `a` on a flat of material `b`,
    /// radius R \[m\].
    ///
    /// # Errors
    /// Either material's [`Material::validate`] error, or [`HertzError::NotPositive`]
    /// naming `"radius"` or `"equivalent_modulus"`.
    pub fn from_materials(
        a: &Material,
        b: &Material,
        radius: f64,
    ) -> Result<PrintedHertz, HertzError> {
        a.validate()?;
        b.validate()?;
        // paper eq. (11): 2/E = Σ (1 − ν²)/E
        let e = positive(
            "equivalent_modulus",
            2.0 / (a.compliance() + b.compliance()),
        )?;
        Ok(PrintedHertz {
            equivalent_modulus: e,
            radius: positive("radius", radius)?,
        })
    }

    /// Printed contact radius a_H = (3WR/(4E))^{1/3} / 2^{1/6} \[m\] at load W \[N\] (paper §IV).
    #[inline]
    #[must_use]
    pub fn contact_radius(&self, w: f64) -> f64 {
        (0.75 * w.max(0.0) * self.radius / self.equivalent_modulus).cbrt() / 2f64.powf(1.0 / 6.0)
    }

    /// Printed indentation δ = a_H²/(2R) \[m\] at load W \[N\] (paper §IV).
    #[inline]
    #[must_use]
    pub fn indentation(&self, w: f64) -> f64 {
        let a = self.contact_radius(w);
        a * a / (2.0 * self.radius)
    }

    /// Printed stiffness k_d = W/δ \[N/m\] at load W \[N\] (paper eq. 10 with the printed δ);
    /// zero at W = 0.
    #[inline]
    #[must_use]
    pub fn secant_stiffness(&self, w: f64) -> f64 {
        let d = self.indentation(w);
        if d > 0.0 { w / d } else { 0.0 }
    }
}
