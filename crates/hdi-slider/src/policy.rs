//! The step policy of a run: the stepper's options, and the bound of each step (the
//! paper's fixed step of the finest regime present, or the adaptive policy's cap and
//! its landing on cell edges).

use hdi_forces::Regime;
use hdi_ode::{AdaptiveOptions, ChatterGuard, GillForm, StepControl, StepperOptions};
use hdi_surface::HeightField;

use crate::model::{State, Tripad};
use crate::params::{Params, Policy, SolverParams};

/// The stepper's options for a run of `params`: fixed steps (the paper) or step
/// doubling with the run's tolerances, the event tolerance and locator, and model.md
/// §8's chatter guard in absolute time (the slider's time scale is known).
pub(crate) fn stepper_options(params: &Params) -> StepperOptions<6> {
    let v = &params.solver;
    let control = match v.policy {
        Policy::Paper => StepControl::Fixed,
        Policy::Adaptive => {
            // Angles are scaled by the half length and width: an error of atol in θ
            // moves a pad by atol·a/2, the position tolerance.
            let hl = 0.5 * params.slider.length;
            let hw = 0.5 * params.slider.width;
            let (p, r) = (v.atol_position, v.atol_velocity);
            StepControl::Adaptive(AdaptiveOptions {
                rtol: v.rtol,
                atol: State::new(p, p / hl, p / hw, r, r / hl, r / hw),
                h_init: v.step_contact,
                ..AdaptiveOptions::default()
            })
        }
    };
    StepperOptions {
        locator: v.locator,
        event_time_tol: v.event_tolerance,
        chatter: ChatterGuard::Window {
            max_events: v.chatter_max_events,
            window: v.chatter_window,
        },
        control,
        form: GillForm::Butcher,
        ..StepperOptions::default()
    }
}

/// How long the next step may be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum StepPolicy {
    /// The paper's fixed steps \[s\]: the finest regime present sets the step
    /// (model.md §8).
    Paper {
        flying: f64,
        contact: f64,
        jumping: f64,
    },
    /// Error-controlled steps up to `max_step` \[s\], landing on the disk's cell edges
    /// under the pads when `land_on_cells`.
    Adaptive { max_step: f64, land_on_cells: bool },
}

impl StepPolicy {
    pub(crate) fn new(v: &SolverParams) -> Self {
        match v.policy {
            Policy::Paper => StepPolicy::Paper {
                flying: v.step_flying,
                contact: v.step_contact,
                jumping: v.step_jumping,
            },
            Policy::Adaptive => StepPolicy::Adaptive {
                max_step: v.max_step,
                land_on_cells: v.land_on_cells,
            },
        }
    }

    /// The bound of the step from `t0` \[s\] of a run that ends at `t_end` \[s\], or
    /// `None` when the run is over (less than 1e-12 of it left).
    pub(crate) fn bound(&self, sys: &Tripad, t0: f64, t_end: f64) -> Option<f64> {
        let remaining = t_end - t0;
        if remaining <= 1e-12 * t_end {
            return None;
        }
        let h = match *self {
            StepPolicy::Paper {
                flying,
                contact,
                jumping,
            } => paper_step(&sys.regimes(), flying, contact, jumping),
            StepPolicy::Adaptive {
                max_step,
                land_on_cells,
            } => {
                let mut h = max_step;
                if land_on_cells {
                    let edge = next_cell_edge(
                        sys.disk().breakpoint_spacing(),
                        sys.pads(),
                        sys.speeds(),
                        t0,
                    );
                    h = h.min(edge - t0);
                }
                h
            }
        };
        Some(h.min(remaining))
    }
}

/// The paper's step for the pads' regimes: the finest regime present sets it
/// (model.md §8).
fn paper_step(regimes: &[Regime; 3], flying: f64, contact: f64, jumping: f64) -> f64 {
    if regimes.contains(&Regime::Jumping) {
        jumping
    } else if regimes.contains(&Regime::Contacting) {
        contact
    } else {
        flying
    }
}

/// Time \[s\] of the next cell edge that any pad crosses after `t` \[s\], for a disk with
/// breakpoints every (Δx, Δy) \[m\] (edges at X = iΔx, Y = jΔy, where the
/// interpolant's second derivative jumps); +∞ for a smooth disk. Pads at body
/// (x, y) \[m\], disk speeds (V, U) \[m/s\]: pad x meets X = x + V t.
fn next_cell_edge(
    spacing: Option<(f64, f64)>,
    pads: &[(f64, f64); 3],
    (v, u): (f64, f64),
    t: f64,
) -> f64 {
    let Some((dx, dy)) = spacing else {
        return f64::INFINITY;
    };
    let mut next = f64::INFINITY;
    for &(x, y) in pads {
        for (pos, speed, d) in [(x, v, dx), (y, u, dy)] {
            if speed == 0.0 {
                continue;
            }
            let now = pos + speed * t;
            // Skip an edge we stand on (to a millionth of a cell's crossing time).
            let eps = 1e-6 * d;
            let edge = if speed > 0.0 {
                ((now + eps) / d).floor() * d + d
            } else {
                ((now - eps) / d).ceil() * d - d
            };
            next = next.min(t + (edge - now) / speed);
        }
    }
    next
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "the steps are the parameters' own values, passed through"
)]
mod tests {
    use super::*;
    use crate::disk::Disk;
    use hdi_forces::Regime::{Contacting, Diving, Flying, Jumping};

    #[test]
    fn the_finest_regime_present_sets_the_paper_s_step() {
        let step = |r: [Regime; 3]| paper_step(&r, 1e-9, 1e-10, 2e-12);
        assert_eq!(step([Flying, Diving, Flying]), 1e-9);
        assert_eq!(step([Flying, Contacting, Diving]), 1e-10);
        assert_eq!(step([Contacting, Contacting, Jumping]), 2e-12);
        assert_eq!(step([Jumping, Flying, Flying]), 2e-12);
    }

    const PADS: [(f64, f64); 3] = [(-0.5e-3, 0.0), (0.25e-3, 0.4e-3), (0.25e-3, -0.4e-3)];

    #[test]
    fn the_next_cell_edge_is_the_first_any_pad_meets() {
        let d = 3e-6;
        // V = 10 m/s, U = 0: pad 1 at X = −500 µm is 2/3 of a cell (2 µm) short of the
        // edge at −498 µm; the leading pads at 250 µm are 2 µm short of 252 µm. Both
        // meet theirs at 2 µm / 10 m/s = 0.2 µs; the Y edges are never met.
        let t = next_cell_edge(Some((d, d)), &PADS, (10.0, 0.0), 0.0);
        approx::assert_relative_eq!(t, 0.2e-6, max_relative = 1e-9);
        // Standing on an edge, the next one is a cell further: from 0.2 µs, 0.3 µs on.
        let t2 = next_cell_edge(Some((d, d)), &PADS, (10.0, 0.0), t);
        approx::assert_relative_eq!(t2 - t, 0.3e-6, max_relative = 1e-9);
        // Backwards (V < 0): pad 1 is 1 µm past the edge at −501 µm.
        let back = next_cell_edge(Some((d, d)), &PADS, (-10.0, 0.0), 0.0);
        approx::assert_relative_eq!(back, 0.1e-6, max_relative = 1e-9);
        // A seek speed adds the Y edges: at U = 100 m/s pad 3 (Y = −400 µm) meets the
        // edge at −399 µm after 1 µm, 10 ns, before any X edge (pad 2 at 400 µm is 2 µm
        // from 402 µm, pad 1 stands on Y = 0 and goes to 3 µm).
        let seek = next_cell_edge(Some((d, d)), &PADS, (10.0, 100.0), 0.0);
        approx::assert_relative_eq!(seek, 1e-6 / 100.0, max_relative = 1e-9);
        // No breakpoints, no edge.
        assert_eq!(next_cell_edge(None, &PADS, (10.0, 0.0), 0.0), f64::INFINITY);
    }

    #[test]
    fn the_bound_is_the_cap_the_edge_or_the_end_and_none_past_the_end() {
        let mut p = Params::paper_baseline();
        p.solver.policy = Policy::Adaptive;
        let grid = Disk::Grid(hdi_surface::Surface::flat(8, 8, 3e-6, 3e-6).unwrap());
        let sys = Tripad::new(&p, grid).unwrap();
        let policy = StepPolicy::new(&p.solver);
        // the first edge is 0.2 µs away: the cap of 0.1 µs wins
        assert_eq!(policy.bound(&sys, 0.0, 1e-3), Some(p.solver.max_step));
        // 0.15 µs on, the edge is 0.05 µs away
        let b = policy.bound(&sys, 0.15e-6, 1e-3).unwrap();
        approx::assert_relative_eq!(b, 0.05e-6, max_relative = 1e-6);
        // near the end, the end
        let b = policy.bound(&sys, 1e-3 - 1e-9, 1e-3).unwrap();
        approx::assert_relative_eq!(b, 1e-9, max_relative = 1e-6);
        // at the end (within 1e-12 of the run), none
        assert_eq!(policy.bound(&sys, 1e-3 - 1e-16, 1e-3), None);
        // without landing, the cap
        p.solver.land_on_cells = false;
        let b = StepPolicy::new(&p.solver).bound(&sys, 0.15e-6, 1e-3);
        assert_eq!(b, Some(p.solver.max_step));
        // the paper's policy: every pad flies at the start of a model
        p.solver.policy = Policy::Paper;
        let b = StepPolicy::new(&p.solver).bound(&sys, 0.0, 1e-3);
        assert_eq!(b, Some(p.solver.step_flying));
    }
}
