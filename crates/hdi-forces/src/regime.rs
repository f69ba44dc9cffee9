//! The four pad regimes and the transitions between them (model.md §5).

/// Configuration of a pad, the lubricant film and the disk (paper Fig. 6, model.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Regime {
    /// `g > h`, no bridge: no force (paper eq. 5).
    Flying,
    /// `0 < g ≤ h`: the pad is in the film; the full meniscus force pulls it down (eq. 6).
    Diving,
    /// `g ≤ 0`: the pad indents the disk; contact, friction and meniscus forces (eqs. 7–8).
    Contacting,
    /// `g > h` with the bridge intact (`d = g − h ≤ d_r`): a stretched bridge (eq. 9).
    Jumping,
}

impl Regime {
    /// Whether a meniscus bridge exists in this regime (every regime but flying).
    #[inline]
    #[must_use]
    pub fn has_bridge(self) -> bool {
        !matches!(self, Regime::Flying)
    }
}

/// The regime of a pad at gap g \[m\] over a film of thickness h \[m\], given whether its
/// bridge is intact.
///
/// The sides follow model.md §9 (a switching function's sides are `> 0` and `≤ 0`):
/// `g ≤ 0` is contacting (so `g = 0` is contacting), `0 < g ≤ h` diving (so `g = h` is
/// diving), and `g > h` is jumping if the bridge is intact, flying if not. A NaN gap
/// is flying (or jumping, with a bridge): no panic.
///
/// At `g ≤ h` the bridge flag does not matter: a bridge forms the instant the pad
/// touches the film, so a pad there is diving or contacting whatever the flag says;
/// [`PadLaw::update`](crate::PadLaw::update) sets the flag.
///
/// # Examples
/// ```
/// use hdi_forces::{Regime, regime};
/// let h = 2e-9;
/// assert_eq!(regime(0.0, h, true), Regime::Contacting);
/// assert_eq!(regime(h, h, false), Regime::Diving);
/// assert_eq!(regime(3e-9, h, false), Regime::Flying); // on the way down
/// assert_eq!(regime(3e-9, h, true), Regime::Jumping); // on the way up
/// ```
#[inline]
#[must_use]
pub fn regime(gap: f64, film_thickness: f64, bridge: bool) -> Regime {
    if gap <= 0.0 {
        Regime::Contacting
    } else if gap <= film_thickness {
        Regime::Diving
    } else if bridge {
        Regime::Jumping
    } else {
        Regime::Flying
    }
}

/// A discrete change of a pad's regime, as reported by [`PadLaw::update`](crate::PadLaw::update).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Transition {
    /// Flying → diving: the pad touched the film and a bridge formed (snap-in, `−F_m`).
    BridgeFormed,
    /// Jumping → flying: the bridge stretched past `d_r` and broke.
    BridgeRuptured,
    /// Diving → contacting: the pad touched the disk.
    TouchedDisk,
    /// Contacting → diving: the pad left the disk.
    LeftDisk,
    /// Diving → jumping: the pad left the film with its bridge (sets `t₀` of the tilt).
    LeftFilm,
    /// Jumping → diving: the pad came back into the film with its bridge intact.
    ReenteredFilm,
}

impl Transition {
    /// The transitions a change of regime from `from` to `to` is made of, in the order
    /// a continuous gap path meets them: one for a change between neighbouring regimes,
    /// none when the regimes are equal.
    ///
    /// This is the one counting rule of the workspace: a change that skips a regime
    /// (which a continuous gap cannot make, but a landing that carries a pad across two
    /// boundaries closer than the event tolerance can) counts as every transition it
    /// implies. Flying → contacting is [`BridgeFormed`](Transition::BridgeFormed) then
    /// [`TouchedDisk`](Transition::TouchedDisk); contacting → jumping is
    /// [`LeftDisk`](Transition::LeftDisk) then [`LeftFilm`](Transition::LeftFilm);
    /// jumping → contacting is [`ReenteredFilm`](Transition::ReenteredFilm) then
    /// [`TouchedDisk`](Transition::TouchedDisk); diving → flying is
    /// [`LeftFilm`](Transition::LeftFilm) then [`BridgeRuptured`](Transition::BridgeRuptured),
    /// and contacting → flying starts with [`LeftDisk`](Transition::LeftDisk). Flying →
    /// jumping cannot happen (no bridge forms above the film) and is empty.
    ///
    /// # Examples
    /// ```
    /// use hdi_forces::{Regime, Transition};
    /// assert_eq!(Transition::path(Regime::Diving, Regime::Contacting), [Transition::TouchedDisk]);
    /// assert_eq!(
    ///     Transition::path(Regime::Flying, Regime::Contacting),
    ///     [Transition::BridgeFormed, Transition::TouchedDisk]
    /// );
    /// assert!(Transition::path(Regime::Jumping, Regime::Jumping).is_empty());
    /// ```
    #[must_use]
    pub fn path(from: Regime, to: Regime) -> &'static [Transition] {
        use Regime::{Contacting as C, Diving as D, Flying as F, Jumping as J};
        use Transition::{
            BridgeFormed, BridgeRuptured, LeftDisk, LeftFilm, ReenteredFilm, TouchedDisk,
        };
        match (from, to) {
            (F, D) => &[BridgeFormed],
            (F, C) => &[BridgeFormed, TouchedDisk],
            (D, C) => &[TouchedDisk],
            (C, D) => &[LeftDisk],
            (D, J) => &[LeftFilm],
            (C, J) => &[LeftDisk, LeftFilm],
            (J, D) => &[ReenteredFilm],
            (J, C) => &[ReenteredFilm, TouchedDisk],
            (J, F) => &[BridgeRuptured],
            (D, F) => &[LeftFilm, BridgeRuptured],
            (C, F) => &[LeftDisk, LeftFilm, BridgeRuptured],
            (F, J) | (F, F) | (D, D) | (C, C) | (J, J) => &[],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_sides_follow_model_9() {
        let h = 2e-9;
        assert_eq!(regime(0.0, h, false), Regime::Contacting);
        assert_eq!(regime(-0.0, h, false), Regime::Contacting);
        assert_eq!(regime(f64::MIN_POSITIVE, h, false), Regime::Diving);
        assert_eq!(regime(h, h, true), Regime::Diving);
        assert_eq!(regime(h.next_up(), h, true), Regime::Jumping);
        assert_eq!(regime(h.next_up(), h, false), Regime::Flying);
        assert_eq!(regime(f64::NAN, h, false), Regime::Flying);
    }

    /// The regimes along the gap axis, top down, as `regime` gives them on the way
    /// down (no bridge above the film) and up (bridge intact).
    fn side(r: Regime) -> (i32, bool) {
        match r {
            Regime::Flying => (3, false),
            Regime::Jumping => (3, true),
            Regime::Diving => (2, true),
            Regime::Contacting => (1, true),
        }
    }

    #[test]
    fn every_path_walks_the_boundaries_it_crosses() {
        use Regime::*;
        let all = [Flying, Diving, Contacting, Jumping];
        for a in all {
            for b in all {
                let path = Transition::path(a, b);
                // Replaying the path from `a` ends in `b`, one boundary a transition.
                let mut r = a;
                for t in path {
                    r = match (r, t) {
                        (Flying, Transition::BridgeFormed) => Diving,
                        (Diving, Transition::TouchedDisk) => Contacting,
                        (Contacting, Transition::LeftDisk) => Diving,
                        (Diving, Transition::LeftFilm) => Jumping,
                        (Jumping, Transition::ReenteredFilm) => Diving,
                        (Jumping, Transition::BridgeRuptured) => Flying,
                        other => panic!("{a:?} → {b:?}: {other:?} is not a step"),
                    };
                }
                if a == Flying && b == Jumping {
                    assert!(path.is_empty());
                    continue;
                }
                assert_eq!(r, b, "{a:?} → {b:?}");
                // Each transition crosses one boundary (or breaks the bridge in place):
                // as many as the levels between the two regimes, plus the rupture.
                let ((la, _), (lb, bridge_b)) = (side(a), side(b));
                let rupture = usize::from(a != Flying && !bridge_b);
                let levels = (la - lb).unsigned_abs() as usize;
                assert_eq!(path.len(), levels + rupture, "{a:?} → {b:?}");
            }
        }
    }
}
