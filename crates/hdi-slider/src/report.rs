//! What a run reports to a reader outside Rust: the contents of `summary.json`
//! ([`RunReport`]) and the named columns of `trajectory.csv` ([`Trajectory::columns`]).

use crate::params::Params;
use crate::run::Run;
use crate::summary::{EventCounts, PadId, REGIMES, Trajectory, Work, regime_name};

/// The regime fractions of one pad, by name \[-\]; they sum to 1.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RegimeFractions {
    /// Flying: above the lubricant, no bridge.
    pub flying: f64,
    /// Diving: in the lubricant, off the disk.
    pub diving: f64,
    /// Contacting: on the disk (Hertzian contact).
    pub contacting: f64,
    /// Jumping: above the lubricant with its bridge stretched.
    pub jumping: f64,
}

/// One pad's statistics over the statistics window.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PadReport {
    /// The pad (its number, 1 to 3, in JSON).
    pub pad: PadId,
    /// Maximum gap max g_i \[m\] (negative: the pad never left the disk).
    pub max_gap: f64,
    /// Time of the maximum gap \[s\].
    pub max_gap_time: f64,
    /// Minimum gap min g_i \[m\] (the deepest indentation, negated).
    pub min_gap: f64,
    /// Maximum contact pressure p_c = F_c/(π a_H²) \[Pa\].
    pub max_contact_pressure: f64,
    /// Fraction of the window in each regime \[-\].
    pub regime_fractions: RegimeFractions,
    /// Regime changes in the window, by kind.
    pub events: EventCounts,
    /// All regime changes in the window.
    pub events_total: u64,
}

/// What one run found, what it cost, and everything needed to redo it: the contents of
/// `summary.json`. Units: SI (m, Pa, s).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RunReport {
    /// Version of hdi that wrote the file.
    pub version: &'static str,
    /// Maximum bouncing height of pad 1 over the window, max g_1 \[m\] (negative: pad 1
    /// never left the disk).
    pub z1max: f64,
    /// Time at which pad 1 reached z1max \[s\].
    pub z1max_time: f64,
    /// Maximum contact pressure of pad 1 over the window \[Pa\].
    pub max_contact_pressure: f64,
    /// Start of the statistics window \[s\] (= solver.settle_time).
    pub window_start: f64,
    /// End of the statistics window \[s\] (= solver.duration).
    pub window_end: f64,
    /// Per pad, pad 1 first.
    pub pads: Vec<PadReport>,
    /// Accepted steps over the whole run.
    pub steps: u64,
    /// Right-hand-side evaluations over the whole run.
    pub rhs_calls: u64,
    /// All the work counters of the integrator.
    pub work: Work,
    /// Regime changes of all pads over the whole run (window or not).
    pub regime_changes: usize,
    /// Samples in trajectory.csv.
    pub samples: usize,
    /// Wall-clock time of the run \[s\] (building the disk included).
    pub wall_time: f64,
    /// Seed of the disk surface.
    pub seed: u64,
    /// Grid size \[n_x, n_y\] of the disk, when it is a grid.
    pub grid: Option<[usize; 2]>,
    /// Every parameter of the run, as in a config file.
    pub params: Params,
}

impl RunReport {
    /// The report of `run`, which took `wall_time` \[s\] (building its disk included).
    #[must_use]
    pub fn new(run: &Run, wall_time: f64) -> RunReport {
        let s = &run.summary;
        let pads = s
            .pads
            .iter()
            .zip(PadId::ALL)
            .map(|(p, pad)| {
                let f = p.regime_fractions;
                PadReport {
                    pad,
                    max_gap: p.max_gap,
                    max_gap_time: p.max_gap_time,
                    min_gap: p.min_gap,
                    max_contact_pressure: p.max_contact_pressure,
                    regime_fractions: RegimeFractions {
                        flying: f[0],
                        diving: f[1],
                        contacting: f[2],
                        jumping: f[3],
                    },
                    events: p.events,
                    events_total: p.events.total(),
                }
            })
            .collect();
        // The field names above follow REGIMES' order; keep them in step.
        debug_assert_eq!(
            REGIMES.map(regime_name),
            ["flying", "diving", "contacting", "jumping"]
        );
        RunReport {
            version: env!("CARGO_PKG_VERSION"),
            z1max: s.z1max,
            z1max_time: s.z1max_time,
            max_contact_pressure: s.max_contact_pressure,
            window_start: s.window_start,
            window_end: s.window_end,
            pads,
            steps: s.work.steps,
            rhs_calls: s.work.rhs_calls,
            work: s.work,
            regime_changes: run.regime_changes.len(),
            samples: run.trajectory.len(),
            wall_time,
            seed: s.seed,
            grid: s.grid.map(|(nx, ny)| [nx, ny]),
            params: s.params.clone(),
        }
    }
}

impl Trajectory {
    /// The names of the columns of [`Trajectory::columns`], as in `trajectory.csv`: the
    /// slider's state, then for pads 1, 2, 3 their gap, the disk under them, their
    /// regime (its [`regime_index`](crate::regime_index)), the vertical pad force and
    /// the contact pressure; each name ends in its SI unit.
    #[must_use]
    pub fn column_names() -> Vec<String> {
        let mut names: Vec<String> = STATE_COLUMNS.iter().map(|s| (*s).to_owned()).collect();
        for pad in PadId::ALL {
            for c in PAD_COLUMNS {
                names.push(c.replace("{}", &pad.number().to_string()));
            }
        }
        names
    }

    /// The columns in the order of [`Trajectory::column_names`], each a slice of the
    /// trajectory's own vectors but for the regimes, given as their index 0–3 (flying,
    /// diving, contacting, jumping) in a new vector.
    #[must_use]
    pub fn columns(&self) -> Vec<Column<'_>> {
        let mut cols = vec![
            Column::Values(&self.t),
            Column::Values(&self.z),
            Column::Values(&self.pitch),
            Column::Values(&self.roll),
        ];
        for i in 0..3 {
            cols.push(Column::Values(&self.gap[i]));
            cols.push(Column::Values(&self.disk[i]));
            cols.push(Column::Regimes(&self.regime[i]));
            cols.push(Column::Values(&self.force_z[i]));
            cols.push(Column::Values(&self.pressure[i]));
        }
        cols
    }
}

/// The columns of the slider's state in `trajectory.csv`, before the per-pad columns.
pub const STATE_COLUMNS: [&str; 4] = ["t_s", "z_m", "pitch_rad", "roll_rad"];

/// The per-pad columns of `trajectory.csv`, `{}` standing for the pad number 1 to 3:
/// gap g_i \[m\], disk height under the pad z_di \[m\], regime, vertical pad force
/// F_zi \[N\], contact pressure p_c \[Pa\].
pub const PAD_COLUMNS: [&str; 5] = ["gap{}_m", "disk{}_m", "regime{}", "fz{}_N", "pc{}_Pa"];

/// One column of a [`Trajectory`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Column<'a> {
    /// Values in the column's SI unit.
    Values(&'a [f64]),
    /// Regimes (written by name in `trajectory.csv`: `flying`, `diving`, …).
    Regimes(&'a [crate::Regime]),
}
