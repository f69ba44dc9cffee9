//! The meniscus bridge between a spherical pad and the lubricant film (model.md §6).

use std::f64::consts::{FRAC_PI_2, PI};

use crate::error::{ForcesError, check};

/// When a stretched bridge breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum RuptureCriterion {
    /// The neck (narrowest horizontal section) of the toroidal meniscus vanishes,
    /// `r_n(d_r) = 0` (the paper's §III criterion; model.md §6). Baseline 431 nm.
    #[default]
    Neck,
    /// Lian, Thornton & Adams (1993): `S_c = (1 + θ_c/2) V_b^{1/3}`. Baseline 398 nm.
    Lian,
}

/// A liquid bridge of conserved volume between a sphere and a flat film.
///
/// Geometry (model.md §6): the pad bottom is at `d` above the film surface; the bridge
/// holds the volume `V_b = π R³ φ₀⁴ / 4` at every `d`, and pulls with the Laplace
/// pressure `γ(1 + cos θ_c)/H` over the wetted disc of radius `x`. Write
/// `s = R φ₀²/2` (so `s² = V_b/(πR)`; `s = h` for the default `φ₀`). Then
///
/// ```text
/// x² = 2R(√(d² + s²) − d),   H = d + x²/(2R) = √(d² + s²),
/// F  = F_m G(d),   G(d) = 1 − d/√(d² + s²) = 1 − 2d/√(4d² + R²φ₀⁴)   (paper eq. 9)
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Meniscus {
    /// Pad radius of curvature R \[m\]; finite and > 0.
    pub radius: f64,
    /// Surface energy of the lubricant γ \[J/m²\]; finite and ≥ 0.
    pub surface_energy: f64,
    /// Contact angle θ_c \[rad\]; in [0, π).
    pub contact_angle: f64,
    /// Lubricant film thickness h \[m\]; finite and > 0.
    pub film_thickness: f64,
    /// Filling angle of the bridge at `d = 0`, φ₀ \[rad\]; in (0, π/2]. Default √(2h/R).
    pub filling_angle: f64,
}

impl Meniscus {
    /// A validated bridge of pad radius R \[m\], surface energy γ \[J/m²\], contact angle
    /// θ_c \[rad\] and film thickness h \[m\], with the default filling angle
    /// `φ₀ = √(2h/R)` (the liquid of the pad cap immersed in the film, `V_b = π R h²`).
    ///
    /// # Errors
    /// [`ForcesError::OutOfRange`] naming the field: `radius` and `film_thickness` must
    /// be finite and > 0, `surface_energy` finite and ≥ 0, `contact_angle` in [0, π),
    /// and the resulting `filling_angle` in (0, π/2] (h not too large against R).
    ///
    /// # Examples
    /// ```
    /// use hdi_forces::Meniscus;
    /// let m = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9)?;
    /// assert!((m.full_force() - 1.5708e-3).abs() < 5e-8); // F_m [N]
    /// assert!((m.filling_angle - 8.944e-4).abs() < 5e-8); // φ₀ [rad]
    /// # Ok::<(), hdi_forces::ForcesError>(())
    /// ```
    pub fn new(
        radius: f64,
        surface_energy: f64,
        contact_angle: f64,
        film_thickness: f64,
    ) -> Result<Meniscus, ForcesError> {
        check::positive("radius", radius)?;
        check::positive("film_thickness", film_thickness)?;
        let m = Meniscus {
            radius,
            surface_energy,
            contact_angle,
            film_thickness,
            filling_angle: Meniscus::default_filling_angle(film_thickness, radius),
        };
        m.validate()?;
        Ok(m)
    }

    /// The default filling angle φ₀ = √(2h/R) \[rad\] of a bridge over a film of
    /// thickness h \[m\] under a pad of radius R \[m\] (model.md §6: the bridge holds
    /// the liquid of the pad cap immersed in the film, V_b = π R h²).
    #[inline]
    #[must_use]
    pub fn default_filling_angle(film_thickness: f64, radius: f64) -> f64 {
        (2.0 * film_thickness / radius).sqrt()
    }

    /// The same bridge with filling angle φ₀ \[rad\] instead of the default.
    ///
    /// # Errors
    /// [`ForcesError::OutOfRange`] unless φ₀ is in (0, π/2].
    pub fn with_filling_angle(self, filling_angle: f64) -> Result<Meniscus, ForcesError> {
        let m = Meniscus {
            filling_angle,
            ..self
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks the ranges of [`Meniscus::new`] (for a bridge built from its public fields).
    ///
    /// # Errors
    /// As [`Meniscus::new`].
    pub fn validate(&self) -> Result<(), ForcesError> {
        check::positive("radius", self.radius)?;
        check::non_negative("surface_energy", self.surface_energy)?;
        check::positive("film_thickness", self.film_thickness)?;
        let t = self.contact_angle;
        if !(t.is_finite() && (0.0..PI).contains(&t)) {
            return Err(ForcesError::OutOfRange {
                field: "contact_angle",
                value: t,
                range: "in [0, π)",
            });
        }
        let p = self.filling_angle;
        if !(p.is_finite() && p > 0.0 && p <= FRAC_PI_2) {
            return Err(ForcesError::OutOfRange {
                field: "filling_angle",
                value: p,
                range: "in (0, π/2]",
            });
        }
        Ok(())
    }

    /// Force of a full bridge, F_m = 2πRγ(1 + cos θ_c) \[N\] (paper eq. 6).
    #[inline]
    #[must_use]
    pub fn full_force(&self) -> f64 {
        2.0 * PI * self.radius * self.surface_energy * (1.0 + self.contact_angle.cos())
    }

    /// Volume of the bridge V_b = π R³ φ₀⁴ / 4 \[m³\] (model.md §6; π R h² by default).
    #[inline]
    #[must_use]
    pub fn volume(&self) -> f64 {
        let r = self.radius;
        let p2 = self.filling_angle * self.filling_angle;
        PI * r * r * r * p2 * p2 / 4.0
    }

    /// The length s = R φ₀²/2 = √(V_b/(πR)) \[m\] of the decay law (h by default).
    #[inline]
    #[must_use]
    pub fn decay_length(&self) -> f64 {
        0.5 * self.radius * self.filling_angle * self.filling_angle
    }

    /// Decay factor G(d) = 1 − 2d/√(4d² + R²φ₀⁴) \[-\] of the bridge force at separation
    /// d \[m\] from the film (paper eq. 9): `F = F_m G(d)`.
    ///
    /// Computed as `s²/(q(q + d))`, `q = √(d² + s²)`, which is the same number without
    /// the cancellation of `1 − d/q` at large `d`. `G(0) = 1`, `G` decreases to 0.
    /// `d ≤ 0` (or NaN) gives 1, the full bridge of diving.
    #[inline]
    #[must_use]
    pub fn decay(&self, d: f64) -> f64 {
        let d = d.max(0.0);
        let s = self.decay_length();
        let q = (d * d + s * s).sqrt();
        s * s / (q * (q + d))
    }

    /// Radius x \[m\] of the bridge's contact line on the film at separation d \[m\]:
    /// `x² = 2R(√(d² + s²) − d)` (volume conservation, model.md §6). `d ≤ 0` counts as 0.
    #[inline]
    #[must_use]
    pub fn contact_line_radius(&self, d: f64) -> f64 {
        let d = d.max(0.0);
        let s = self.decay_length();
        let q = (d * d + s * s).sqrt();
        // √(d² + s²) − d = s²/(q + d), free of cancellation.
        (2.0 * self.radius * s * s / (q + d)).sqrt()
    }

    /// Height H \[m\] of the bridge at its contact line, `H = d + x²/(2R) = √(d² + s²)`,
    /// at separation d \[m\] (model.md §6). `d ≤ 0` counts as 0.
    #[inline]
    #[must_use]
    pub fn contact_line_gap(&self, d: f64) -> f64 {
        let d = d.max(0.0);
        let s = self.decay_length();
        (d * d + s * s).sqrt()
    }

    /// Neck radius r_n \[m\] of the toroidal meniscus at separation d \[m\]:
    /// `r_n = x − r₁(1 − sin θ_c)`, meridian radius `r₁ = H/(1 + cos θ_c)` (model.md §6).
    /// Decreases with `d`; negative past the rupture distance.
    #[inline]
    #[must_use]
    pub fn neck_radius(&self, d: f64) -> f64 {
        let t = self.contact_angle;
        let r1 = self.contact_line_gap(d) / (1.0 + t.cos());
        self.contact_line_radius(d) - r1 * (1.0 - t.sin())
    }

    /// Rupture distance d_r \[m\]: the separation from the film at which the bridge breaks.
    ///
    /// [`RuptureCriterion::Neck`]: the root of `r_n(d) = 0`, bracketed and bisected to
    /// 1e-12 relative (r_n decreases strictly; near the asymptote `(4 s² R)^{1/3}` for
    /// θ_c = 0). Zero if the neck is already closed at `d = 0`; infinite if it never
    /// closes (θ_c near π/2, where `1 − sin θ_c` underflows the neck term), which
    /// [`PadLaw::new`](crate::PadLaw::new) rejects.
    /// [`RuptureCriterion::Lian`]: `(1 + θ_c/2) V_b^{1/3}`.
    ///
    /// Costs about a hundred evaluations of `r_n`: compute it once ([`PadLaw`](crate::PadLaw)
    /// does).
    #[must_use]
    pub fn rupture_distance(&self, criterion: RuptureCriterion) -> f64 {
        match criterion {
            // Lian, Thornton & Adams 1993 (model.md §6): S_c = (1 + θ_c/2) V^{1/3}
            RuptureCriterion::Lian => (1.0 + 0.5 * self.contact_angle) * self.volume().cbrt(),
            RuptureCriterion::Neck => self.neck_root(),
        }
    }

    /// Root of the neck radius, by bracketing then bisection.
    fn neck_root(&self) -> f64 {
        if self.neck_radius(0.0) <= 0.0 {
            return 0.0;
        }
        // Bracket: start at the θ_c = 0 asymptote (4 s² R)^{1/3} and double; r_n falls
        // like −d (1 − sin θ_c)/(1 + cos θ_c) + O(d^{-1/2}), so this ends.
        let s = self.decay_length();
        let mut lo = 0.0;
        let mut hi = (4.0 * s * s * self.radius).cbrt();
        while self.neck_radius(hi) > 0.0 && hi.is_finite() {
            lo = hi;
            hi *= 2.0;
        }
        // At θ_c = π/2 the neck term vanishes and r_n = x > 0 for every d: no root.
        if !(self.neck_radius(hi) <= 0.0 && hi.is_finite()) {
            return f64::INFINITY;
        }
        // Bisection to 1e-12 relative: the width halves each time, so at most ~45 steps
        // from a bracket within a factor two of the root; 200 is a hard stop.
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if hi - lo <= 1e-13 * hi || mid <= lo || mid >= hi {
                break;
            }
            if self.neck_radius(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn baseline() -> Meniscus {
        Meniscus::new(5e-3, 25e-3, 0.0, 2e-9).unwrap()
    }

    #[test]
    fn default_volume_is_pi_r_h_squared() {
        let m = baseline();
        let v = PI * 5e-3 * 4e-18;
        // φ₀ = √(2h/R) squared twice: a few ulps.
        assert!((m.volume() - v).abs() <= 1e-15 * v);
        assert!((m.decay_length() - 2e-9).abs() <= 1e-15 * 2e-9);
    }

    #[test]
    fn stable_decay_equals_the_printed_form() {
        let m = baseline();
        let (r, p) = (m.radius, m.filling_angle);
        for d in [0.0, 1e-10, 2e-9, 1e-8, 1e-7, 4.3e-7] {
            let printed = 1.0 - 2.0 * d / (4.0 * d * d + r * r * p.powi(4)).sqrt(); // eq. (9)
            // The printed form loses digits to cancellation when G is small: its own
            // error is ε/G ≈ 2e-11 at G = 1e-5; 1e-10 covers it.
            assert!((m.decay(d) - printed).abs() <= 1e-10 * printed, "d = {d}");
        }
    }

    #[test]
    fn neck_closes_at_the_root_to_1e_12() {
        let m = baseline();
        let dr = m.rupture_distance(RuptureCriterion::Neck);
        assert!(m.neck_radius(dr * (1.0 - 1e-12)) > 0.0);
        assert!(m.neck_radius(dr * (1.0 + 1e-12)) < 0.0);
    }
}
