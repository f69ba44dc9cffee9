//! What a run reports: its summary, its trajectory, its regime changes.

use hdi_forces::Regime;

use crate::params::Params;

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

/// How often each kind of regime change happened to one pad (model.md §5).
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
    /// Counts the change `from → to`.
    pub fn record(&mut self, from: Regime, to: Regime) {
        use Regime::{Contacting, Diving, Flying, Jumping};
        match (from, to) {
            (Flying, Diving) => self.bridge_formed += 1,
            (Diving, Contacting) => self.touched_disk += 1,
            (Contacting, Diving) => self.left_disk += 1,
            (Diving, Jumping) => self.left_film += 1,
            (Jumping, Diving) => self.reentered_film += 1,
            (Jumping, Flying) => self.bridge_ruptured += 1,
            // A landing may carry a pad across two boundaries at once when they are
            // closer than the event tolerance; count both halves.
            (Flying, Contacting) => {
                self.bridge_formed += 1;
                self.touched_disk += 1;
            }
            (Contacting, Jumping) => {
                self.left_disk += 1;
                self.left_film += 1;
            }
            (Jumping, Contacting) => {
                self.reentered_film += 1;
                self.touched_disk += 1;
            }
            _ => {}
        }
    }

    /// All regime changes counted.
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

/// One regime change of one pad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// Time of the change \[s\].
    pub t: f64,
    /// Pad, 0-based (0 is the trailing pad 1).
    pub pad: usize,
    /// Regime before.
    pub from: Regime,
    /// Regime after.
    pub to: Regime,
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
