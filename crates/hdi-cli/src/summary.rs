//! `summary.json`: what one run found, what it cost, and everything needed to redo it.

use hdi_slider::{EventCounts, Params, REGIMES, Run, Work, regime_name};
use serde::Serialize;

/// The regime fractions of one pad, by name [-]; they sum to 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PadFile {
    /// Pad number, 1 to 3 (1 is the trailing pad, the head).
    pub pad: usize,
    /// Maximum gap max g_i [m] (negative: the pad never left the disk).
    pub max_gap: f64,
    /// Time of the maximum gap [s].
    pub max_gap_time: f64,
    /// Minimum gap min g_i [m] (the deepest indentation, negated).
    pub min_gap: f64,
    /// Maximum contact pressure p_c = F_c/(π a_H²) [Pa].
    pub max_contact_pressure: f64,
    /// Fraction of the window in each regime [-].
    pub regime_fractions: RegimeFractions,
    /// Regime changes in the window, by kind.
    pub events: EventCounts,
    /// All regime changes in the window.
    pub events_total: u64,
}

/// The contents of `summary.json`. Units: SI (m, Pa, s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SummaryFile {
    /// Version of hdi that wrote the file.
    pub version: &'static str,
    /// Maximum bouncing height of pad 1 over the window, max g_1 [m] (negative: pad 1
    /// never left the disk).
    pub z1max: f64,
    /// Time at which pad 1 reached z1max [s].
    pub z1max_time: f64,
    /// Maximum contact pressure of pad 1 over the window [Pa].
    pub max_contact_pressure: f64,
    /// Start of the statistics window [s] (= solver.settle_time).
    pub window_start: f64,
    /// End of the statistics window [s] (= solver.duration).
    pub window_end: f64,
    /// Per pad, pad 1 first.
    pub pads: Vec<PadFile>,
    /// Accepted steps over the whole run.
    pub steps: u64,
    /// Right-hand-side evaluations over the whole run.
    pub rhs_calls: u64,
    /// All the work counters of the integrator.
    pub work: Work,
    /// Regime changes of all pads over the whole run (window or not).
    pub transitions: usize,
    /// Samples in trajectory.csv.
    pub samples: usize,
    /// Wall-clock time of the run [s] (building the disk included).
    pub wall_time: f64,
    /// Seed of the disk surface.
    pub seed: u64,
    /// Grid size [n_x, n_y] of the disk, when it is a grid.
    pub grid: Option<[usize; 2]>,
    /// Every parameter of the run, as in a config file.
    pub params: Params,
}

impl SummaryFile {
    /// The summary of `run` of `params`, which took `wall_time` seconds.
    #[must_use]
    pub fn new(params: &Params, run: &Run, wall_time: f64) -> SummaryFile {
        let s = &run.summary;
        let pads = s
            .pads
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let f = p.regime_fractions;
                PadFile {
                    pad: i + 1,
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
        SummaryFile {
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
            transitions: run.transitions.len(),
            samples: run.trajectory.len(),
            wall_time,
            seed: s.seed,
            grid: s.grid.map(|(nx, ny)| [nx, ny]),
            params: params.clone(),
        }
    }
}
