//! The incline ξ of a stretched bridge (model.md §6).

/// How the bridge of a jumping pad leans, angle ξ from the vertical.
///
/// The paper does not say how ξ is found; model.md §6 makes the bridge vertical by
/// default.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Tilt {
    /// ξ = 0: the bridge pulls straight down, no tangential force.
    #[default]
    Vertical,
    /// The foot of the bridge is carried along by the disk from where the pad left
    /// the film: `tan ξ = v (t − t₀)/d`, `t₀` the time the pad left the film.
    ///
    /// Continuous with diving when the pad leaves the film (`t = t₀`, `ξ = 0`), but
    /// not when it comes back (`d → 0` at `t > t₀` gives ξ → π/2, so `F_z → 0` just
    /// above the film against `−F_m` in it): a documented jump of this option.
    ConvectedFoot {
        /// Speed of the disk under the pad, v = √(V² + U²) \[m/s\]; finite and ≥ 0.
        speed: f64,
    },
}

impl Tilt {
    /// (sin ξ, cos ξ) at separation d \[m\] from the film and time since the pad left
    /// it, `elapsed = t − t₀` \[s\] (negative counts as 0).
    ///
    /// Vertical gives (0, 1). The convected foot gives `(a, d)/√(a² + d²)` with
    /// `a = v·elapsed`, and (0, 1) when both vanish.
    #[inline]
    #[must_use]
    pub fn sin_cos(&self, d: f64, elapsed: f64) -> (f64, f64) {
        match *self {
            Tilt::Vertical => (0.0, 1.0),
            Tilt::ConvectedFoot { speed } => {
                let a = speed * elapsed.max(0.0);
                let d = d.max(0.0);
                let r = (a * a + d * d).sqrt();
                if r > 0.0 && r.is_finite() {
                    (a / r, d / r)
                } else {
                    (0.0, 1.0)
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convected_foot_angle() {
        let t = Tilt::ConvectedFoot { speed: 10.0 };
        // 10 m/s × 1e-8 s = 1e-7 m against d = 1e-7 m: ξ = 45°.
        let (s, c) = t.sin_cos(1e-7, 1e-8);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        // One square root and a division: a few ulps.
        assert!((s - h).abs() < 1e-15 && (c - h).abs() < 1e-15);
        assert_eq!(t.sin_cos(0.0, 0.0), (0.0, 1.0));
        assert_eq!(t.sin_cos(1e-9, -1.0), (0.0, 1.0));
        assert_eq!(Tilt::Vertical.sin_cos(1e-9, 1.0), (0.0, 1.0));
    }
}
