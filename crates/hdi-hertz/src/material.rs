//! Elastic materials and the reduced modulus of a pair.

use crate::error::{HertzError, positive};

/// An isotropic, linear elastic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E \[Pa\]; finite and > 0.
    pub youngs_modulus: f64,
    /// Poisson's ratio ν \[-\]; in (-1, 0.5].
    pub poisson_ratio: f64,
}

impl Material {
    /// AlTiC (Al₂O₃–TiC), the slider: E = 385 GPa, ν = 0.3 (paper §IV, after its ref. 8).
    pub const ALTIC: Material = Material {
        youngs_modulus: 385e9,
        poisson_ratio: 0.3,
    };

    /// Glass, the disk substrate: E = 70.4 GPa, ν = 0.3 (paper §IV, after its ref. 8).
    pub const GLASS: Material = Material {
        youngs_modulus: 70.4e9,
        poisson_ratio: 0.3,
    };

    /// A validated material of Young's modulus `e` \[Pa\] and Poisson's ratio `nu` \[-\].
    ///
    /// # Errors
    /// [`HertzError::NotPositive`] unless `e` is finite and > 0;
    /// [`HertzError::PoissonRatio`] unless `nu` lies in (-1, 0.5].
    ///
    /// # Examples
    /// ```
    /// use hdi_hertz::Material;
    /// let steel = Material::new(210e9, 0.3)?;
    /// assert!(Material::new(-1.0, 0.3).is_err());
    /// assert!(Material::new(210e9, 0.6).is_err());
    /// # Ok::<(), hdi_hertz::HertzError>(())
    /// ```
    pub fn new(e: f64, nu: f64) -> Result<Material, HertzError> {
        let m = Material {
            youngs_modulus: e,
            poisson_ratio: nu,
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks the ranges of [`Material::new`] (for a material built from its public fields).
    ///
    /// # Errors
    /// As [`Material::new`].
    pub fn validate(&self) -> Result<(), HertzError> {
        positive("youngs_modulus", self.youngs_modulus)?;
        let nu = self.poisson_ratio;
        // A stable isotropic solid has -1 < ν ≤ 1/2 (positive bulk and shear moduli).
        if nu.is_finite() && nu > -1.0 && nu <= 0.5 {
            Ok(())
        } else {
            Err(HertzError::PoissonRatio {
                field: "poisson_ratio",
                value: nu,
            })
        }
    }

    /// Plane-strain compliance (1 − ν²)/E \[1/Pa\], this material's share of 1/E*.
    #[inline]
    #[must_use]
    pub fn compliance(&self) -> f64 {
        (1.0 - self.poisson_ratio * self.poisson_ratio) / self.youngs_modulus
    }
}

/// Reduced (contact) modulus E* \[Pa\] of two bodies: 1/E* = (1 − ν_a²)/E_a + (1 − ν_b²)/E_b
/// (Johnson, *Contact Mechanics*, eq. 4.3; model.md §7).
///
/// AlTiC on glass gives E* = 65.40 GPa.
///
/// # Errors
/// Either material's [`Material::validate`] error, or [`HertzError::NotPositive`] with
/// field `"reduced_modulus"` if the result is not finite (an extreme pair whose
/// compliances underflow to zero).
///
/// # Examples
/// ```
/// use hdi_hertz::{Material, reduced_modulus};
/// let e_star = reduced_modulus(&Material::ALTIC, &Material::GLASS)?;
/// assert!((e_star - 65.40e9).abs() < 0.01e9);
/// # Ok::<(), hdi_hertz::HertzError>(())
/// ```
pub fn reduced_modulus(a: &Material, b: &Material) -> Result<f64, HertzError> {
    a.validate()?;
    b.validate()?;
    positive("reduced_modulus", 1.0 / (a.compliance() + b.compliance()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn altic_on_glass_is_65_40_gpa() {
        let e = reduced_modulus(&Material::ALTIC, &Material::GLASS).unwrap();
        // model.md §7 prints 65.40 GPa, four digits: half a unit of the last digit.
        assert!((e / 1e9 - 65.40).abs() < 0.005, "E* = {e}");
    }

    #[test]
    fn equal_materials_halve_the_plane_strain_modulus() {
        let m = Material::new(200e9, 0.25).unwrap();
        let e = reduced_modulus(&m, &m).unwrap();
        let exact = 200e9 / (2.0 * (1.0 - 0.0625));
        // Two divisions and an addition: a few ulps.
        assert!((e - exact).abs() <= 4.0 * f64::EPSILON * exact);
    }

    #[test]
    fn bounds_of_poisson_ratio() {
        assert!(Material::new(1e9, 0.5).is_ok());
        assert!(Material::new(1e9, -0.999).is_ok());
        assert!(Material::new(1e9, -1.0).is_err());
        assert!(Material::new(1e9, 0.500_000_1).is_err());
        assert!(Material::new(1e9, f64::NAN).is_err());
    }
}
