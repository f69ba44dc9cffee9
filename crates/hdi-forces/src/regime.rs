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
    /// The transition from regime `from` to regime `to`, `None` when they are equal.
    ///
    /// Pairs that skip a regime (which a continuous gap path cannot do, but a coarse
    /// landing could) are named by the change of the bridge or film state they imply:
    /// flying → contacting is [`BridgeFormed`](Transition::BridgeFormed), contacting →
    /// jumping [`LeftFilm`](Transition::LeftFilm), jumping → contacting
    /// [`ReenteredFilm`](Transition::ReenteredFilm), and diving or contacting → flying
    /// [`BridgeRuptured`](Transition::BridgeRuptured). Flying → jumping cannot happen
    /// (no bridge forms above the film) and gives `None`.
    #[must_use]
    pub fn between(from: Regime, to: Regime) -> Option<Transition> {
        use Regime::{Contacting as C, Diving as D, Flying as F, Jumping as J};
        match (from, to) {
            (F, D) | (F, C) => Some(Transition::BridgeFormed),
            (J, F) | (D, F) | (C, F) => Some(Transition::BridgeRuptured),
            (D, C) => Some(Transition::TouchedDisk),
            (C, D) => Some(Transition::LeftDisk),
            (D, J) | (C, J) => Some(Transition::LeftFilm),
            (J, D) | (J, C) => Some(Transition::ReenteredFilm),
            (F, J) | (F, F) | (D, D) | (C, C) | (J, J) => None,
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

    #[test]
    fn every_pair_is_named_once() {
        use Regime::*;
        let all = [Flying, Diving, Contacting, Jumping];
        for a in all {
            for b in all {
                let t = Transition::between(a, b);
                assert_eq!(
                    t.is_none(),
                    a == b || (a == Flying && b == Jumping),
                    "{a:?} → {b:?}"
                );
            }
        }
    }
}
