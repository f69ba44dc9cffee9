//! One pad: its force law in every regime and its bridge state machine.

use crate::contact::ContactLaw;
use crate::error::{ForcesError, check};
use crate::meniscus::{Meniscus, RuptureCriterion};
use crate::regime::{Regime, Transition, regime};
use crate::tilt::Tilt;

/// The discrete state of one pad: its bridge and the regime at the last event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadState {
    /// Whether the pad's meniscus bridge is intact.
    pub bridge: bool,
    /// Time t₀ \[s\] at which the pad last left the film with its bridge (for
    /// [`Tilt::ConvectedFoot`]); set by [`PadLaw::update`].
    pub left_film_at: f64,
    /// Regime at the last [`PadLaw::update`] (or at the start): the memory that tells
    /// "just left the film" from "still jumping". Always consistent with `bridge`
    /// (`bridge == regime.has_bridge()`) when kept by [`PadLaw::update`].
    pub regime: Regime,
}

impl Default for PadState {
    /// Flying, no bridge, t₀ = 0.
    fn default() -> PadState {
        PadState {
            bridge: false,
            left_film_at: 0.0,
            regime: Regime::Flying,
        }
    }
}

/// The force on one pad \[N\], in the slider's body frame (model.md §1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PadForce {
    /// F_x \[N\], along the slider (toward the leading edge).
    pub x: f64,
    /// F_y \[N\], across the slider.
    pub y: f64,
    /// F_z \[N\], up (away from the disk).
    pub z: f64,
    /// Clamped normal contact force F_c ≥ 0 \[N\] (zero out of contact): the numerator of
    /// the contact pressure p_c = F_c/(π a_H²) (paper eq. 12).
    pub contact: f64,
}

/// Every parameter of one pad's forces, validated, with the rupture distance and the
/// other constants of the laws computed once.
///
/// Forces in each regime (model.md §6, paper eqs. 5–9), with `F_m` the full meniscus
/// force, `κ = atan2(U, V)` the direction of the disk's motion under the pad, `μ` the
/// friction coefficient:
///
/// ```text
/// flying      F = 0
/// diving      F = (0, 0, −F_m)
/// contacting  F_c = max(0, law(δ, δ̇)), δ = −g
///             F = (−μ F_c cos κ, −μ F_c sin κ, F_c − F_m)
/// jumping     d = g − h,  G = G(d)
///             F = (−F_m G sin ξ cos κ, −F_m G sin ξ sin κ, −F_m G cos ξ)
/// ```
///
/// The paper prints `cos κ` in the jumping `F_z`; it is `cos ξ` here, as its other two
/// components and continuity with diving at `d = 0` demand (model.md §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadLaw {
    meniscus: Meniscus,
    contact: ContactLaw,
    friction: f64,
    kappa: f64,
    speed: f64,
    tilt: Tilt,
    criterion: RuptureCriterion,
    // Derived once.
    full_force: f64,
    rupture_distance: f64,
    cos_kappa: f64,
    sin_kappa: f64,
}

impl PadLaw {
    /// A validated pad law: the bridge, the contact law, the friction coefficient
    /// μ \[-\], the disk's velocity under the pad `[V, U]` \[m/s\] (V along the slider,
    /// U across it, as in model.md §1), the bridge tilt and the rupture criterion.
    /// Friction and a tilted bridge pull along the disk's motion, at the angle
    /// κ = atan2(U, V); a convected bridge foot travels at √(V² + U²). Computes the
    /// rupture distance d_r once.
    ///
    /// # Errors
    /// The meniscus's or contact law's validation error; [`ForcesError::OutOfRange`]
    /// naming `friction` (finite, ≥ 0), `disk_velocity` (both components finite), or
    /// `rupture_distance` when the neck criterion finds no finite root.
    pub fn new(
        meniscus: Meniscus,
        contact: ContactLaw,
        friction: f64,
        disk_velocity: [f64; 2],
        tilt: Tilt,
        rupture: RuptureCriterion,
    ) -> Result<PadLaw, ForcesError> {
        meniscus.validate()?;
        contact.validate()?;
        check::non_negative("friction", friction)?;
        let [v, u] = disk_velocity;
        check::finite("disk_velocity", v)?;
        check::finite("disk_velocity", u)?;
        let kappa = u.atan2(v);
        let rupture_distance = meniscus.rupture_distance(rupture);
        if !rupture_distance.is_finite() {
            return Err(ForcesError::OutOfRange {
                field: "rupture_distance",
                value: rupture_distance,
                range: "finite (the neck never closes at this contact angle: use the Lian criterion)",
            });
        }
        Ok(PadLaw {
            meniscus,
            contact,
            friction,
            kappa,
            speed: v.hypot(u),
            tilt,
            criterion: rupture,
            full_force: meniscus.full_force(),
            rupture_distance,
            cos_kappa: kappa.cos(),
            sin_kappa: kappa.sin(),
        })
    }

    /// The bridge.
    #[must_use]
    pub fn meniscus(&self) -> &Meniscus {
        &self.meniscus
    }

    /// The contact law.
    #[must_use]
    pub fn contact_law(&self) -> &ContactLaw {
        &self.contact
    }

    /// Friction coefficient μ \[-\].
    #[must_use]
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// Direction κ = atan2(U, V) \[rad\] of the disk's motion under the pad.
    #[must_use]
    pub fn kappa(&self) -> f64 {
        self.kappa
    }

    /// Speed √(V² + U²) \[m/s\] of the disk under the pad.
    #[must_use]
    pub fn disk_speed(&self) -> f64 {
        self.speed
    }

    /// The bridge tilt.
    #[must_use]
    pub fn tilt(&self) -> Tilt {
        self.tilt
    }

    /// The rupture criterion.
    #[must_use]
    pub fn rupture_criterion(&self) -> RuptureCriterion {
        self.criterion
    }

    /// Full meniscus force F_m = 2πRγ(1 + cos θ_c) \[N\].
    #[must_use]
    pub fn full_force(&self) -> f64 {
        self.full_force
    }

    /// Lubricant film thickness h \[m\].
    #[must_use]
    pub fn film_thickness(&self) -> f64 {
        self.meniscus.film_thickness
    }

    /// Rupture distance d_r \[m\] (computed once by [`PadLaw::new`]).
    #[must_use]
    pub fn rupture_distance(&self) -> f64 {
        self.rupture_distance
    }

    /// A pad's state at the start of a run with gap g \[m\]: a bridge iff `g ≤ h`
    /// (model.md §9), regime from the gap, t₀ = 0.
    #[must_use]
    pub fn initial_state(&self, gap: f64) -> PadState {
        let bridge = gap <= self.meniscus.film_thickness;
        PadState {
            bridge,
            left_film_at: 0.0,
            regime: regime(gap, self.meniscus.film_thickness, bridge),
        }
    }

    /// The regime at gap g \[m\] with the state's bridge flag ([`regime`]).
    #[inline]
    #[must_use]
    pub fn regime(&self, gap: f64, state: &PadState) -> Regime {
        regime(gap, self.meniscus.film_thickness, state.bridge)
    }

    /// Force on the pad for gap g \[m\], its rate ġ \[m/s\], the state, and time t \[s\] (for
    /// the tilt), in the regime that the gap and the bridge flag give ([`PadLaw::regime`]).
    ///
    /// Pure; never panics; finite for finite arguments (a NaN gap counts as flying).
    ///
    /// Within one integrator step no switching function changes sign and the bridge
    /// flag is fixed, so the regime that the gap gives is the regime of the step's
    /// start, at every stage: this is the same as [`PadLaw::force_in`] with that
    /// regime. The exception is the end of a *landed* step, which sits (within the
    /// time tolerance) just past the crossing: there this function already applies the
    /// new regime's law. An integrator that wants the old law up to the landing point
    /// calls [`PadLaw::force_in`] with the regime fixed at the step's start.
    #[inline]
    #[must_use]
    pub fn force(&self, gap: f64, gap_rate: f64, state: &PadState, t: f64) -> PadForce {
        self.force_in(self.regime(gap, state), gap, gap_rate, state, t)
    }

    /// Force on the pad with the law of `regime`, whatever side of its boundaries the
    /// gap g \[m\] is on; ġ \[m/s\], t \[s\] as in [`PadLaw::force`].
    ///
    /// Each law is extended smoothly past its own boundaries: diving is constant,
    /// contacting keeps `F_c = max(0, law(−g, −ġ))`, jumping takes `G(d ≤ 0) = 1` and
    /// ξ from `d ≥ 0`. Pure; never panics; finite for finite arguments.
    #[inline]
    #[must_use]
    pub fn force_in(
        &self,
        regime: Regime,
        gap: f64,
        gap_rate: f64,
        state: &PadState,
        t: f64,
    ) -> PadForce {
        let f_m = self.full_force;
        match regime {
            // paper eq. (5)
            Regime::Flying => PadForce::default(),
            // paper eq. (6)
            Regime::Diving => PadForce {
                x: 0.0,
                y: 0.0,
                z: -f_m,
                contact: 0.0,
            },
            // paper eqs. (7)–(8); clamped, so friction vanishes with F_c (model.md §9)
            Regime::Contacting => {
                let fc = self.contact.force(-gap, -gap_rate);
                let ft = self.friction * fc;
                PadForce {
                    x: -ft * self.cos_kappa,
                    y: -ft * self.sin_kappa,
                    z: fc - f_m,
                    contact: fc,
                }
            }
            // paper eq. (9) with cos ξ in F_z (model.md §6)
            Regime::Jumping => {
                let d = gap - self.meniscus.film_thickness;
                let f = f_m * self.meniscus.decay(d);
                let travel = self.speed * (t - state.left_film_at);
                let (sin_xi, cos_xi) = self.tilt.sin_cos(d, travel);
                let fh = f * sin_xi;
                PadForce {
                    x: -fh * self.cos_kappa,
                    y: -fh * self.sin_kappa,
                    z: -f * cos_xi,
                    contact: 0.0,
                }
            }
        }
    }

    /// The three switching functions at gap g \[m\] (model.md §8):
    /// `[g − h, g, g − h − d_r]`, each with sides `> 0` and `≤ 0`.
    ///
    /// The rupture function is live only while the bridge is intact; without a bridge
    /// it is the constant 1 (m), which cannot cross. (It therefore changes value when
    /// [`PadLaw::update`] forms a bridge: an integrator re-reads the functions after
    /// every update, and compares signs only within a step.)
    #[inline]
    #[must_use]
    pub fn switching(&self, gap: f64, state: &PadState) -> [f64; 3] {
        let h = self.meniscus.film_thickness;
        let rupture = if state.bridge {
            gap - h - self.rupture_distance
        } else {
            1.0
        };
        [gap - h, gap, rupture]
    }

    /// Applies the discrete transitions at a landed event at gap g \[m\], time t \[s\], and
    /// says what happened: the transitions of [`Transition::path`] from the regime
    /// before to the regime after (empty when nothing changed).
    ///
    /// A bridge forms when `g ≤ h` and ruptures when `g − h − d_r > 0`; the regime is
    /// then recomputed, and on entering jumping t₀ is set to `t`. Call it at a point on
    /// the far side of a crossing (where the switching function has changed sign); at
    /// a point where nothing changed it returns nothing and leaves the state as it was,
    /// so calling it for every pad at every event is safe.
    pub fn update(&self, gap: f64, state: &mut PadState, t: f64) -> &'static [Transition] {
        let h = self.meniscus.film_thickness;
        if !state.bridge && gap <= h {
            state.bridge = true;
        } else if state.bridge && gap - h - self.rupture_distance > 0.0 {
            state.bridge = false;
        }
        let new = regime(gap, h, state.bridge);
        let old = state.regime;
        if new == Regime::Jumping && old != Regime::Jumping {
            state.left_film_at = t;
        }
        state.regime = new;
        Transition::path(old, new)
    }

    /// Gap g \[m\] at which the pad, at rest on a flat disk, pushes up with force
    /// W_pad \[N\] (its share of the load): `F_c − F_m = W_pad`, so `δ` is the contact
    /// law's static indentation at `W_pad + F_m` and `g = −δ`. With the Hertz secant
    /// stiffness at that load this is the Hertz indentation (model.md §7).
    #[must_use]
    pub fn static_gap(&self, pad_load: f64) -> f64 {
        -self.contact.static_indentation(pad_load + self.full_force)
    }
}
