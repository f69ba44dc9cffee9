//! What a run reports: its summary, its trajectory, its regime changes.

use std::fmt;

use hdi_forces::{Regime, Transition};
use hdi_ode::Stats;

use crate::disk::{Disk, grid_size};
use crate::params::{Params, SurfaceKind};

/// A pad of the tripod, named by its number 1 to 3, as the paper numbers them: pad 1 is
/// the trailing pad (the head), pads 2 and 3 the leading pads.
///
/// This is the one numbering of pads in everything a user reads: errors, regime
/// changes, the columns of `trajectory.csv` (`gap1_m`) and `summary.json` (`"pad": 1`).
/// Arrays of the three pads' values are indexed from 0 in the same order
/// (`summary.pads[0]` is pad 1): [`PadId::index`] goes from one to the other.
///
/// ```
/// use hdi_slider::PadId;
/// let head = PadId::new(1).unwrap();
/// assert_eq!((head.number(), head.index()), (1, 0));
/// assert_eq!(head.to_string(), "pad 1");
/// assert_eq!(PadId::from_index(2), PadId::new(3));
/// assert!(PadId::new(0).is_none() && PadId::new(4).is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(into = "usize"))]
pub struct PadId(u8);

impl PadId {
    /// The three pads in order: pad 1, 2, 3.
    pub const ALL: [PadId; 3] = [PadId(1), PadId(2), PadId(3)];

    /// Pad `number` (1 to 3), `None` outside that range.
    #[must_use]
    pub fn new(number: usize) -> Option<PadId> {
        (1..=3).contains(&number).then_some(PadId(number as u8))
    }

    /// The pad at `index` (0 to 2) of an array of the three pads.
    #[must_use]
    pub fn from_index(index: usize) -> Option<PadId> {
        PadId::new(index.wrapping_add(1))
    }

    /// The pad's number, 1 to 3.
    #[must_use]
    pub fn number(self) -> usize {
        usize::from(self.0)
    }

    /// The pad's index in arrays of the three pads, 0 to 2.
    #[must_use]
    pub fn index(self) -> usize {
        self.number() - 1
    }
}

impl From<PadId> for usize {
    /// The pad's number, 1 to 3.
    fn from(pad: PadId) -> usize {
        pad.number()
    }
}

impl fmt::Display for PadId {
    /// `pad 1`, `pad 2`, `pad 3`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "pad {}", self.0)
    }
}

/// Index of a regime in per-regime arrays: flying, diving, contacting, jumping.
#[must_use]
pub fn regime_index(r: Regime) -> usize {
    match r {
        Regime::Flying => 0,
        Regime::Diving => 1,
        Regime::Contacting => 2,
        Regime::Jumping => 3,
    }
}

/// The regimes in the order of [`regime_index`].
pub const REGIMES: [Regime; 4] = [
    Regime::Flying,
    Regime::Diving,
    Regime::Contacting,
    Regime::Jumping,
];

/// A short lowercase name of a regime (`flying`, `diving`, `contacting`, `jumping`).
#[must_use]
pub fn regime_name(r: Regime) -> &'static str {
    ["flying", "diving", "contacting", "jumping"][regime_index(r)]
}

/// How often each [`Transition`] happened to one pad (model.md §5), counted by the one
/// rule of [`Transition::path`]: a change that skips a regime counts every transition
/// it implies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EventCounts {
    /// Flying → diving: the pad touched the lubricant and a bridge formed.
    pub bridge_formed: u64,
    /// Diving → contacting: the pad touched the disk.
    pub touched_disk: u64,
    /// Contacting → diving: the pad left the disk.
    pub left_disk: u64,
    /// Diving → jumping: the pad left the lubricant with its bridge.
    pub left_film: u64,
    /// Jumping → diving: the pad came back into the lubricant, bridge intact.
    pub reentered_film: u64,
    /// Jumping → flying: the bridge ruptured.
    pub bridge_ruptured: u64,
}

impl EventCounts {
    /// Counts one transition.
    pub fn count(&mut self, t: Transition) {
        let slot = match t {
            Transition::BridgeFormed => &mut self.bridge_formed,
            Transition::TouchedDisk => &mut self.touched_disk,
            Transition::LeftDisk => &mut self.left_disk,
            Transition::LeftFilm => &mut self.left_film,
            Transition::ReenteredFilm => &mut self.reentered_film,
            Transition::BridgeRuptured => &mut self.bridge_ruptured,
        };
        *slot += 1;
    }

    /// Counts the change `from → to`: each transition of [`Transition::path`].
    pub fn record(&mut self, from: Regime, to: Regime) {
        for &t in Transition::path(from, to) {
            self.count(t);
        }
    }

    /// All transitions counted.
    #[must_use]
    pub fn total(&self) -> u64 {
        self.bridge_formed
            + self.touched_disk
            + self.left_disk
            + self.left_film
            + self.reentered_film
            + self.bridge_ruptured
    }
}

/// Statistics of one pad over the statistics window.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PadSummary {
    /// Maximum gap max g_i \[m\] (negative: the pad never left the disk).
    pub max_gap: f64,
    /// Time of the maximum gap \[s\].
    pub max_gap_time: f64,
    /// Minimum gap min g_i \[m\] (the deepest indentation, negated).
    pub min_gap: f64,
    /// Maximum contact pressure p_c = F_c/(π a_H²) \[Pa\].
    pub max_contact_pressure: f64,
    /// Fraction of the window's time in each regime: flying, diving, contacting,
    /// jumping \[-\] (they sum to 1).
    pub regime_fractions: [f64; 4],
    /// Regime changes in the window.
    pub events: EventCounts,
}

/// The work an integration spent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Work {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected tries of the adaptive policy.
    pub rejected: u64,
    /// Right-hand-side evaluations (trial steps, refinements and the derivatives of the
    /// dense output included).
    pub rhs_calls: u64,
    /// Evaluations of the switching functions.
    pub event_calls: u64,
    /// Events landed on.
    pub events: u64,
    /// Re-integrated partial steps spent locating events.
    pub refinements: u64,
}

/// The summary of one run (model.md §9).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Summary {
    /// Maximum bouncing height of pad 1, z1max = max_t g_1(t) over the window \[m\]
    /// (negative: pad 1 never left the disk).
    pub z1max: f64,
    /// Time at which pad 1 reached z1max \[s\].
    pub z1max_time: f64,
    /// Maximum contact pressure of pad 1 over the window \[Pa\].
    pub max_contact_pressure: f64,
    /// Start of the statistics window \[s\].
    pub window_start: f64,
    /// End of the statistics window (the run's end) \[s\].
    pub window_end: f64,
    /// Per pad, pad 1 first.
    pub pads: [PadSummary; 3],
    /// The work spent over the whole run.
    pub work: Work,
    /// Seed of the disk surface (random surfaces).
    pub seed: u64,
    /// Grid size (n_x, n_y) of the disk, when it is a grid.
    pub grid: Option<(usize, usize)>,
    /// The parameters the run ran with.
    pub params: Params,
}

impl Work {
    /// The stepper's counts, as a run reports them.
    pub(crate) fn of(st: &Stats) -> Work {
        Work {
            steps: st.steps,
            rejected: st.rejected,
            rhs_calls: st.rhs_calls,
            event_calls: st.event_calls,
            events: st.events,
            refinements: st.refinements,
        }
    }
}

impl Summary {
    /// The summary of a run of `params` over `disk`: the window's pads (pad 1's maxima
    /// are z1max and the maximum contact pressure), the window \[start, end\] \[s\], and
    /// the stepper's work.
    pub(crate) fn build(
        pads: [PadSummary; 3],
        (window_start, window_end): (f64, f64),
        work: &Stats,
        params: &Params,
        disk: &Disk,
    ) -> Summary {
        Summary {
            z1max: pads[0].max_gap,
            z1max_time: pads[0].max_gap_time,
            max_contact_pressure: pads[0].max_contact_pressure,
            window_start,
            window_end,
            pads,
            work: Work::of(work),
            seed: params.surface.seed,
            grid: match disk {
                Disk::Grid(s) => Some((s.nx(), s.ny())),
                Disk::Custom(_) => None,
                _ if params.surface.kind == SurfaceKind::Random => Some(grid_size(params)),
                _ => None,
            },
            params: params.clone(),
        }
    }
}

/// One change of one pad's regime, at an event of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegimeChange {
    /// Time of the change \[s\].
    pub t: f64,
    /// The pad.
    pub pad: PadId,
    /// Regime before.
    pub from: Regime,
    /// Regime after.
    pub to: Regime,
}

impl RegimeChange {
    /// The transitions the change is made of ([`Transition::path`]): one, or more when
    /// the landing carried the pad across several boundaries at once.
    #[must_use]
    pub fn transitions(&self) -> &'static [Transition] {
        Transition::path(self.from, self.to)
    }
}

/// The trajectory sampled at the output interval; column-wise.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    /// Times \[s\].
    pub t: Vec<f64>,
    /// Bounce z \[m\].
    pub z: Vec<f64>,
    /// Pitch θ \[rad\].
    pub pitch: Vec<f64>,
    /// Roll φ \[rad\].
    pub roll: Vec<f64>,
    /// Per pad: gap g_i \[m\].
    pub gap: [Vec<f64>; 3],
    /// Per pad: disk height under the pad z_di \[m\].
    pub disk: [Vec<f64>; 3],
    /// Per pad: regime.
    pub regime: [Vec<Regime>; 3],
    /// Per pad: vertical force F_zi \[N\].
    pub force_z: [Vec<f64>; 3],
    /// Per pad: contact pressure p_c \[Pa\].
    pub pressure: [Vec<f64>; 3],
}

impl Trajectory {
    /// Number of samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when there is no sample.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "the summary passes the window's numbers through"
)]
mod tests {
    use super::*;

    #[test]
    fn the_summary_is_pad_one_s_window_and_the_stepper_s_work() {
        let pad = |g: f64| PadSummary {
            max_gap: g,
            max_gap_time: 2.0 * g,
            max_contact_pressure: 3.0 * g,
            ..PadSummary::default()
        };
        let pads = [pad(1.0), pad(4.0), pad(5.0)];
        let stats = Stats {
            steps: 7,
            rejected: 1,
            rhs_calls: 40,
            event_calls: 9,
            events: 2,
            passed: 0,
            refinements: 11,
            scan_steps: 0,
        };
        let p = Params::paper_baseline();
        let s = Summary::build(pads, (0.3, 0.8), &stats, &p, &Disk::Flat);
        assert_eq!(
            (s.z1max, s.z1max_time, s.max_contact_pressure),
            (1.0, 2.0, 3.0)
        );
        assert_eq!((s.window_start, s.window_end), (0.3, 0.8));
        assert_eq!(s.pads, pads);
        let w = s.work;
        assert_eq!(
            (
                w.steps,
                w.rejected,
                w.rhs_calls,
                w.event_calls,
                w.events,
                w.refinements
            ),
            (7, 1, 40, 9, 2, 11)
        );
        assert_eq!(s.seed, p.surface.seed);
        // a flat disk under random-surface parameters still reports the grid the
        // parameters would build (the record); a caller's field, none
        assert_eq!(s.grid, Some(grid_size(&p)));
        let custom = Disk::custom(hdi_surface::Flat);
        assert_eq!(
            Summary::build(pads, (0.3, 0.8), &stats, &p, &custom).grid,
            None
        );
    }
}
