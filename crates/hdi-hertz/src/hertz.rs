//! Sphere on flat: the Hertz laws and one evaluated contact.

use std::f64::consts::PI;

use crate::error::{HertzError, positive};
use crate::material::{Material, reduced_modulus};

/// A sphere of radius R pressed on a flat, the two bodies' elasticity lumped into E*
/// (Johnson, *Contact Mechanics*, §4.2; model.md §7).
///
/// The raw laws ([`Hertz::contact_radius`], [`Hertz::load`], …) are for hot loops:
/// they take no `Result`, never panic and never return NaN on a validated `Hertz`.
/// A negative or NaN load (or indentation) is treated as zero (a contact cannot
/// pull); an infinite one gives an infinite result.
/// [`Hertz::at_load`] validates its load and evaluates everything at once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hertz {
    /// Reduced modulus E* \[Pa\]; finite and > 0.
    pub reduced_modulus: f64,
    /// Radius of curvature of the sphere R \[m\]; finite and > 0.
    pub radius: f64,
}

/// Everything about one Hertz contact at a given normal load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzContact {
    /// Normal load W \[N\].
    pub load: f64,
    /// Radius of the contact circle a_H = (3WR/(4E*))^{1/3} \[m\].
    pub contact_radius: f64,
    /// Indentation (approach of distant points) δ = a_H²/R \[m\].
    pub indentation: f64,
    /// Secant stiffness k_d = W/δ = (4E*/3)^{2/3} (RW)^{1/3} \[N/m\] (paper eq. 10).
    pub secant_stiffness: f64,
    /// Tangent stiffness dW/dδ = 2E* a_H = (3/2) k_d \[N/m\].
    pub tangent_stiffness: f64,
    /// Mean pressure p_m = W/(π a_H²) \[Pa\] (paper eq. 12 at the static load).
    pub mean_pressure: f64,
    /// Peak (central) pressure p_0 = 3W/(2π a_H²) = (3/2) p_m \[Pa\].
    pub peak_pressure: f64,
}

impl Hertz {
    /// A validated sphere-on-flat contact of reduced modulus E* \[Pa\] and radius R \[m\].
    ///
    /// # Errors
    /// [`HertzError::NotPositive`] naming `"reduced_modulus"` or `"radius"` unless the
    /// value is finite and > 0.
    pub fn new(reduced_modulus: f64, radius: f64) -> Result<Hertz, HertzError> {
        let h = Hertz {
            reduced_modulus,
            radius,
        };
        h.validate()?;
        Ok(h)
    }

    /// A sphere of material `a` on a flat of material `b` (or the reverse: E* is
    /// symmetric), radius R \[m\].
    ///
    /// # Errors
    /// As [`reduced_modulus`] and [`Hertz::new`].
    ///
    /// # Examples
    /// ```
    /// use hdi_hertz::{Hertz, Material};
    /// let pad = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, 5e-3)?;
    /// assert!((pad.reduced_modulus / 1e9 - 65.40).abs() < 0.005);
    /// # Ok::<(), hdi_hertz::HertzError>(())
    /// ```
    pub fn from_materials(a: &Material, b: &Material, radius: f64) -> Result<Hertz, HertzError> {
        Hertz::new(reduced_modulus(a, b)?, radius)
    }

    /// Checks the ranges of [`Hertz::new`] (for a `Hertz` built from its public fields).
    ///
    /// # Errors
    /// As [`Hertz::new`].
    pub fn validate(&self) -> Result<(), HertzError> {
        positive("reduced_modulus", self.reduced_modulus)?;
        positive("radius", self.radius)?;
        Ok(())
    }

    /// Every quantity of the contact at normal load W \[N\].
    ///
    /// # Errors
    /// [`HertzError::NotPositive`] naming `"load"` unless `w` is finite and > 0.
    ///
    /// # Examples
    /// ```
    /// use hdi_hertz::Hertz;
    /// let c = Hertz::new(65.4e9, 5e-3)?.at_load(1.904e-3)?;
    /// assert!((c.tangent_stiffness / c.secant_stiffness - 1.5).abs() < 1e-12);
    /// # Ok::<(), hdi_hertz::HertzError>(())
    /// ```
    pub fn at_load(&self, w: f64) -> Result<HertzContact, HertzError> {
        let w = positive("load", w)?;
        Ok(HertzContact {
            load: w,
            contact_radius: self.contact_radius(w),
            indentation: self.indentation(w),
            secant_stiffness: self.secant_stiffness(w),
            tangent_stiffness: self.tangent_stiffness(w),
            mean_pressure: self.mean_pressure(w),
            peak_pressure: self.peak_pressure(w),
        })
    }

    /// Every quantity of the contact at indentation δ \[m\] (the load is W(δ), [`Hertz::load`]).
    ///
    /// # Errors
    /// [`HertzError::NotPositive`] naming `"indentation"` unless `delta` is finite and > 0.
    pub fn at_indentation(&self, delta: f64) -> Result<HertzContact, HertzError> {
        let delta = positive("indentation", delta)?;
        self.at_load(self.load(delta))
    }

    /// Contact radius a_H = (3WR/(4E*))^{1/3} \[m\] at load W \[N\] (Johnson eq. 4.22).
    #[inline]
    #[must_use]
    pub fn contact_radius(&self, w: f64) -> f64 {
        (0.75 * w.max(0.0) * self.radius / self.reduced_modulus).cbrt()
    }

    /// Load W = 4E* a³/(3R) \[N\] that gives contact radius a \[m\]; inverse of
    /// [`Hertz::contact_radius`].
    #[inline]
    #[must_use]
    pub fn load_for_contact_radius(&self, a: f64) -> f64 {
        let a = a.max(0.0);
        4.0 * self.reduced_modulus * a * a * a / (3.0 * self.radius)
    }

    /// Indentation δ = a_H²/R = (9W²/(16 R E*²))^{1/3} \[m\] at load W \[N\] (Johnson eq. 4.23).
    #[inline]
    #[must_use]
    pub fn indentation(&self, w: f64) -> f64 {
        let a = self.contact_radius(w);
        a * a / self.radius
    }

    /// Load W(δ) = (4/3) E* √R δ^{3/2} \[N\] at indentation δ \[m\]: the nonlinear Hertz law,
    /// inverse of [`Hertz::indentation`].
    #[inline]
    #[must_use]
    pub fn load(&self, delta: f64) -> f64 {
        let delta = delta.max(0.0);
        4.0 / 3.0 * self.reduced_modulus * (self.radius * delta).sqrt() * delta
    }

    /// Tangent stiffness dW/dδ = 2E* √(Rδ) \[N/m\] of the nonlinear law at indentation δ \[m\].
    #[inline]
    #[must_use]
    pub fn tangent_stiffness_at_indentation(&self, delta: f64) -> f64 {
        2.0 * self.reduced_modulus * (self.radius * delta.max(0.0)).sqrt()
    }

    /// Secant stiffness k_d = W/δ = (4E*/3)^{2/3} (RW)^{1/3} \[N/m\] at load W \[N\]
    /// (paper eq. 10). Zero at W = 0.
    #[inline]
    #[must_use]
    pub fn secant_stiffness(&self, w: f64) -> f64 {
        let c = (4.0 / 3.0 * self.reduced_modulus).cbrt();
        c * c * (self.radius * w.max(0.0)).cbrt()
    }

    /// Load W \[N\] at which the secant stiffness is k \[N/m\]; inverse of
    /// [`Hertz::secant_stiffness`].
    #[inline]
    #[must_use]
    pub fn load_for_secant_stiffness(&self, k: f64) -> f64 {
        let c = (4.0 / 3.0 * self.reduced_modulus).cbrt();
        let s = k.max(0.0) / (c * c);
        s * s * s / self.radius
    }

    /// Tangent stiffness dW/dδ = 2E* a_H = (3/2) k_d \[N/m\] at load W \[N\].
    #[inline]
    #[must_use]
    pub fn tangent_stiffness(&self, w: f64) -> f64 {
        2.0 * self.reduced_modulus * self.contact_radius(w)
    }

    /// Load W \[N\] at which the tangent stiffness is k \[N/m\]; inverse of
    /// [`Hertz::tangent_stiffness`].
    #[inline]
    #[must_use]
    pub fn load_for_tangent_stiffness(&self, k: f64) -> f64 {
        self.load_for_contact_radius(k / (2.0 * self.reduced_modulus))
    }

    /// Mean pressure p_m = W/(π a_H²) = (1/π) (4E*/(3R))^{2/3} W^{1/3} \[Pa\] at load W \[N\]
    /// (paper eq. 12). Zero at W = 0.
    #[inline]
    #[must_use]
    pub fn mean_pressure(&self, w: f64) -> f64 {
        w.max(0.0).cbrt() * self.pressure_factor()
    }

    /// Load W \[N\] at which the mean pressure is p \[Pa\]; inverse of [`Hertz::mean_pressure`].
    #[inline]
    #[must_use]
    pub fn load_for_mean_pressure(&self, p: f64) -> f64 {
        let s = p.max(0.0) / self.pressure_factor();
        s * s * s
    }

    /// Peak (central) pressure p_0 = 3W/(2π a_H²) = (3/2) p_m \[Pa\] at load W \[N\]
    /// (Johnson eq. 4.24).
    #[inline]
    #[must_use]
    pub fn peak_pressure(&self, w: f64) -> f64 {
        1.5 * self.mean_pressure(w)
    }

    /// Load W \[N\] at which the peak pressure is p_0 \[Pa\]; inverse of [`Hertz::peak_pressure`].
    #[inline]
    #[must_use]
    pub fn load_for_peak_pressure(&self, p0: f64) -> f64 {
        self.load_for_mean_pressure(p0 / 1.5)
    }

    /// (1/π) (4E*/(3R))^{2/3} \[Pa/N^{1/3}\]: p_m = this × W^{1/3}.
    #[inline]
    fn pressure_factor(&self) -> f64 {
        let c = (4.0 * self.reduced_modulus / (3.0 * self.radius)).cbrt();
        c * c / PI
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pad() -> Hertz {
        Hertz::new(65.4e9, 5e-3).unwrap()
    }

    #[test]
    fn closed_forms_agree_with_their_definitions() {
        let h = pad();
        let w = 1.9e-3;
        let c = h.at_load(w).unwrap();
        // Each pair below is the same number computed by two routes (cube roots,
        // squares, one division): 1e-14 relative is a few tens of ulps.
        let tol = 1e-14;
        assert!((c.secant_stiffness - w / c.indentation).abs() <= tol * c.secant_stiffness);
        let pm = w / (PI * c.contact_radius * c.contact_radius);
        assert!((c.mean_pressure - pm).abs() <= tol * pm);
        let d = (9.0 * w * w / (16.0 * h.radius * h.reduced_modulus.powi(2))).cbrt();
        assert!((c.indentation - d).abs() <= tol * d);
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "the laws return exactly 0.0 there")]
    fn zero_negative_and_nan_loads_give_zero() {
        let h = pad();
        for w in [0.0, -1.0, f64::NAN] {
            assert_eq!(h.contact_radius(w), 0.0);
            assert_eq!(h.indentation(w), 0.0);
            assert_eq!(h.secant_stiffness(w), 0.0);
            assert_eq!(h.tangent_stiffness(w), 0.0);
            assert_eq!(h.mean_pressure(w), 0.0);
            assert_eq!(h.peak_pressure(w), 0.0);
            assert_eq!(h.load(w), 0.0);
        }
    }

    #[test]
    fn at_load_rejects_bad_loads() {
        let h = pad();
        for w in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                h.at_load(w),
                Err(HertzError::NotPositive { field: "load", .. })
            ));
        }
    }
}
