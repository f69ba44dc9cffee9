//! The incline ξ of a stretched bridge (model.md §6).

/// How the bridge of a jumping pad leans, angle ξ from the vertical.
///
/// The paper does not say how ξ is found; model.md §6 makes the bridge vertical by
/// default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Tilt {
    /// ξ = 0: the bridge pulls straight down, no tangential force.
    #[default]
    Vertical,
    /// The foot of the bridge is carried along by the disk from where the pad left
    /// the film: `tan ξ = v (t − t₀)/d`, `t₀` the time the pad left the film and
    /// `v = √(V² + U²)` the disk's speed under the pad (the [`PadLaw`](crate::PadLaw)'s).
    ///
    /// Continuous with diving when the pad leaves the film (`t = t₀`, `ξ = 0`), but
    /// not when it comes back (`d → 0` at `t > t₀` gives ξ → π/2, so `F_z → 0` just
    /// above the film against `−F_m` in it): a documented jump of this option.
    ConvectedFoot,
}

impl Tilt {
    /// (sin ξ, cos ξ) at separation d \[m\] from the film, for a bridge foot carried
    /// `travel = v (t − t₀)` \[m\] along the disk since the pad left it (negative
    /// counts as 0).
    ///
    /// Vertical gives (0, 1). The convected foot gives `(a, d)/√(a² + d²)` with
    /// `a = travel`, and (0, 1) when both vanish.
    #[inline]
    #[must_use]
    pub fn sin_cos(&self, d: f64, travel: f64) -> (f64, f64) {
        match *self {
            Tilt::Vertical => (0.0, 1.0),
            Tilt::ConvectedFoot => {
                let a = travel.max(0.0);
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
        let t = Tilt::ConvectedFoot;
        // 10 m/s × 1e-8 s = 1e-7 m of travel against d = 1e-7 m: ξ = 45°.
        let (s, c) = t.sin_cos(1e-7, 10.0 * 1e-8);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        // One square root and a division: a few ulps.
        assert!((s - h).abs() < 1e-15 && (c - h).abs() < 1e-15);
        assert_eq!(t.sin_cos(0.0, 0.0), (0.0, 1.0));
        assert_eq!(t.sin_cos(1e-9, -1.0), (0.0, 1.0));
        assert_eq!(Tilt::Vertical.sin_cos(1e-9, 1.0), (0.0, 1.0));
    }
}
