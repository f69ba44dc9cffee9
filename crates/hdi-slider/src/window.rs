//! The statistics window of a run (model.md §9): each pad's maximum and minimum gap,
//! peak contact pressure, time in each regime and regime changes, taken over every
//! accepted step and every event landing after the settling time.

use hdi_forces::Regime;
use hdi_ode::CubicHermite;

use crate::model::{PadKinematics, Tripad};
use crate::params::ContactModel;
use crate::summary::{EventCounts, PadSummary, RegimeChange, regime_index};

/// Accumulators of the statistics window \[start, end\] \[s\].
#[derive(Debug, Clone)]
pub(crate) struct Window {
    pub(crate) start: f64,
    pub(crate) end: f64,
    pub(crate) pads: [PadSummary; 3],
    /// Time in each regime, per pad \[s\].
    pub(crate) time: [[f64; 4]; 3],
    /// The contact law is the linear one, whose peak pressure inside a step the Hermite
    /// basis bounds.
    linear: bool,
}

impl Window {
    /// An empty window from `start` to `end` \[s\].
    pub(crate) fn new(start: f64, end: f64, law: ContactModel) -> Self {
        let pad = PadSummary {
            max_gap: f64::NEG_INFINITY,
            min_gap: f64::INFINITY,
            max_gap_time: start,
            max_contact_pressure: 0.0,
            regime_fractions: [0.0; 4],
            events: EventCounts::default(),
        };
        Window {
            start,
            end,
            pads: [pad; 3],
            time: [[0.0; 4]; 3],
            linear: law == ContactModel::Linear,
        }
    }

    /// The run's start at t = 0 with the pads at `kin`: counted when the window opens
    /// there (every other point of the window is some step's end or an event landing).
    pub(crate) fn open(&mut self, kin: &[PadKinematics; 3]) {
        if self.start == 0.0 {
            for (i, k) in kin.iter().enumerate() {
                self.gap(i, k.gap, 0.0);
            }
        }
    }

    fn gap(&mut self, pad: usize, g: f64, t: f64) {
        let p = &mut self.pads[pad];
        if g > p.max_gap {
            p.max_gap = g;
            p.max_gap_time = t;
        }
        p.min_gap = p.min_gap.min(g);
    }

    fn pressure(&mut self, pad: usize, p: f64) {
        let best = &mut self.pads[pad].max_contact_pressure;
        *best = best.max(p);
    }

    /// One accepted step from (t0, kin0) to (t1, kin1) \[s\], taken with the pads in
    /// `during`: the part of it inside the window counts. A step ending exactly at the
    /// window's start counts its end.
    pub(crate) fn step(
        &mut self,
        sys: &Tripad,
        during: &[Regime; 3],
        (t0, kin0): (f64, &[PadKinematics; 3]),
        (t1, kin1): (f64, &[PadKinematics; 3]),
    ) {
        if t1 < self.start {
            return;
        }
        let lo = t0.max(self.start);
        for (i, r) in during.iter().enumerate() {
            self.time[i][regime_index(*r)] += t1 - lo;
        }
        for i in 0..3 {
            self.pad_step(sys, i, during[i], (t0, &kin0[i]), (t1, &kin1[i]));
        }
    }

    /// A regime change at an event landing.
    pub(crate) fn change(&mut self, change: &RegimeChange) {
        if change.t >= self.start {
            self.pads[change.pad.index()]
                .events
                .record(change.from, change.to);
        }
    }

    /// An event landing at t1 \[s\], after the regimes switched: the new regimes'
    /// pressures there (a damper's jump on touching).
    pub(crate) fn landing(&mut self, sys: &Tripad, t1: f64, kin: &[PadKinematics; 3]) {
        if t1 >= self.start {
            for (i, k) in kin.iter().enumerate() {
                self.pressure(i, pressure(sys, i, k, t1));
            }
        }
    }

    /// The pads' summaries, with the regime fractions of the window's span.
    pub(crate) fn finish(mut self) -> [PadSummary; 3] {
        let span = (self.end - self.start).max(f64::MIN_POSITIVE);
        for (pad, time) in self.pads.iter_mut().zip(&self.time) {
            for (f, t) in pad.regime_fractions.iter_mut().zip(time) {
                *f = t / span;
            }
        }
        self.pads
    }

    /// Maximum gap and peak contact pressure of pad `i` over one accepted step from
    /// (t0, k0) to (t1, k1) taken in `regime`, counting only what lies in the window.
    ///
    /// Between the step's ends the pad's gap is the cubic Hermite of its values and
    /// rates; its interior maximum is where that cubic is stationary, and the contact
    /// pressure's interior peak where the linear contact force along it is.
    fn pad_step(
        &mut self,
        sys: &Tripad,
        i: usize,
        regime: Regime,
        (t0, k0): (f64, &PadKinematics),
        (t1, k1): (f64, &PadKinematics),
    ) {
        let settle = self.start;
        let hs = t1 - t0;
        let gap = CubicHermite::from_ends(hs, k0.gap, k0.gap_rate, k1.gap, k1.gap_rate);
        self.gap(i, k1.gap, t1);
        // The Hermite basis bounds the cubic (CubicHermite::upper_bound): where the bound
        // cannot beat the window's maximum, the interior search is skipped: the same
        // result, cheaper.
        let straddles = t0 < settle;
        if straddles || gap.upper_bound() > self.pads[i].max_gap {
            let [c0, c1] = gap.stationary_points();
            let c2 = straddles.then(|| (settle - t0) / hs);
            for s in [c0, c1, c2].into_iter().flatten() {
                if t0 + s * hs >= settle {
                    self.gap(i, gap.value(s), t0 + s * hs);
                }
            }
        }
        // The step's start was the previous step's end, or an event landing whose new
        // regime's pressure the loop counted there: only the end is new.
        let mut pmax = pressure(sys, i, k1, t1);
        if regime == Regime::Contacting {
            let c = sys.contacts()[i];
            let area = std::f64::consts::PI * c.contact_radius * c.contact_radius;
            let deepest = -gap.lower_bound();
            let fastest = gap.slope_bound() / hs;
            let bound = (c.stiffness * deepest + c.damping * fastest) / area;
            // The bound is the linear law's; other laws always search.
            if !self.linear || bound > self.pads[i].max_contact_pressure.max(pmax) {
                let [a0, a1, a2, a3] = gap.coefficients();
                // The linear contact force −k g − c ġ along the cubic: α = −k, β = −c/h.
                for s in gap
                    .combination_stationary_points(-c.stiffness, -(c.damping / hs))
                    .into_iter()
                    .flatten()
                {
                    if t0 + s * hs >= settle {
                        let k = PadKinematics {
                            gap: a0 + s * (a1 + s * (a2 + s * a3)),
                            gap_rate: (a1 + s * (2.0 * a2 + 3.0 * s * a3)) / hs,
                            disk: 0.0,
                        };
                        pmax = pmax.max(pressure(sys, i, &k, t0 + s * hs));
                    }
                }
            }
        }
        self.pressure(i, pmax);
    }
}

/// Contact pressure p_c = F_c/(π a_H²) of pad `i` \[Pa\] at kinematics `k` and time t
/// \[s\], in the pad's current regime.
pub(crate) fn pressure(sys: &Tripad, i: usize, k: &PadKinematics, t: f64) -> f64 {
    let f = sys.pad_force(i, k, t);
    let a = sys.contacts()[i].contact_radius;
    f.contact / (std::f64::consts::PI * a * a)
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "times and gaps at the ends of steps are passed through exactly"
)]
mod tests {
    use super::*;
    use crate::disk::Disk;
    use crate::params::Params;
    use crate::summary::PadId;
    use hdi_forces::{PadState, Regime::Contacting, Regime::Flying};

    /// The baseline slider over a flat disk, every pad in `regime`.
    fn model(regime: Regime) -> Tripad {
        let mut sys = Tripad::new(&Params::paper_baseline(), Disk::Flat).unwrap();
        sys.states = [PadState {
            bridge: regime != Flying,
            left_film_at: 0.0,
            regime,
        }; 3];
        sys
    }

    fn kin(gap: f64, gap_rate: f64) -> [PadKinematics; 3] {
        [PadKinematics {
            gap,
            gap_rate,
            disk: 0.0,
        }; 3]
    }

    #[test]
    fn the_maximum_inside_a_step_is_the_cubic_s() {
        // g(0) = g(h) = 0, ġ(0) = r, ġ(h) = −r: the cubic Hermite is h r s(1 − s), its
        // maximum h r/4 at the middle of the step.
        let sys = model(Flying);
        let mut w = Window::new(0.0, 1.0, ContactModel::Linear);
        let (h, r) = (1e-7, 1e-2);
        w.step(
            &sys,
            &[Flying; 3],
            (0.5, &kin(0.0, r)),
            (0.5 + h, &kin(0.0, -r)),
        );
        let p = w.finish()[0];
        // a handful of roundings of 1e-9: 1e-12 relative
        approx::assert_relative_eq!(p.max_gap, h * r / 4.0, max_relative = 1e-12);
        approx::assert_relative_eq!(p.max_gap_time, 0.5 + h / 2.0, max_relative = 1e-12);
        assert_eq!(p.min_gap, 0.0);
    }

    #[test]
    fn a_step_across_the_window_s_start_counts_from_the_start() {
        // A falling gap g = 1 − t over [0, 1] across a window from 0.25: the window's
        // maximum is g(0.25) = 0.75 at 0.25, its minimum the end's, and only 0.75 of
        // the step's time counts.
        let sys = model(Flying);
        let mut w = Window::new(0.25, 1.0, ContactModel::Linear);
        w.step(
            &sys,
            &[Flying; 3],
            (0.0, &kin(1.0, -1.0)),
            (1.0, &kin(0.0, -1.0)),
        );
        assert_eq!(w.time[0][regime_index(Flying)], 0.75);
        let p = w.finish()[1];
        approx::assert_relative_eq!(p.max_gap, 0.75, max_relative = 1e-15);
        assert_eq!((p.max_gap_time, p.min_gap), (0.25, 0.0));
        // the window's span is 0.75: all of it flying
        assert_eq!(p.regime_fractions, [1.0, 0.0, 0.0, 0.0]);
        // a step before the window counts nothing
        let mut w = Window::new(0.25, 1.0, ContactModel::Linear);
        w.step(
            &sys,
            &[Flying; 3],
            (0.0, &kin(1.0, 0.0)),
            (0.2, &kin(1.0, 0.0)),
        );
        assert_eq!(w.finish()[0].max_gap, f64::NEG_INFINITY);
    }

    #[test]
    fn the_peak_pressure_inside_a_contact_step_is_the_closed_form() {
        // Indentation δ(s) = δ0 + A s(1 − s) over a step of h (g = −δ), the linear law
        // F = k δ + c δ̇ = k (δ0 + A s(1 − s)) + (c/h) A (1 − 2s): its peak is at
        // s* = 1/2 − c/(k h), F* = k δ0 + k A s*(1 − s*) + (c/h) A (1 − 2s*).
        let sys = model(Contacting);
        let c = sys.contacts()[0];
        let (k, damping) = (c.stiffness, c.damping);
        let (d0, a) = (2e-9, 1e-9);
        // A step long enough that s* is inside it: c/(k h) < 1/2.
        let h = 4.0 * damping / k;
        let s_star = 0.5 - damping / (k * h);
        let f_star =
            k * (d0 + a * s_star * (1.0 - s_star)) + damping / h * a * (1.0 - 2.0 * s_star);
        let area = std::f64::consts::PI * c.contact_radius * c.contact_radius;
        // ends: g = −δ0, ġ = ∓A/h
        let mut w = Window::new(0.0, 1.0, ContactModel::Linear);
        w.step(
            &sys,
            &[Contacting; 3],
            (0.0, &kin(-d0, -a / h)),
            (h, &kin(-d0, a / h)),
        );
        let p = w.finish()[0];
        // the stable quadratic formula and a few roundings of O(1e-9): 1e-12 relative
        approx::assert_relative_eq!(p.max_contact_pressure, f_star / area, max_relative = 1e-12);
        // and more than either end's (the peak is inside)
        let f_end = k * d0 - damping * a / h;
        assert!(p.max_contact_pressure > 1.01 * f_end.max(k * d0 + damping * a / h) / area);
    }

    #[test]
    fn regime_changes_and_landings_count_inside_the_window_only() {
        let sys = model(Contacting);
        let mut w = Window::new(0.5, 1.0, ContactModel::Linear);
        let change = |t| RegimeChange {
            t,
            pad: PadId::ALL[1],
            from: Regime::Diving,
            to: Contacting,
        };
        w.change(&change(0.4));
        w.change(&change(0.6));
        // the landing's pressure: 2 nm indentation, closing
        w.landing(&sys, 0.4, &kin(-2e-9, 0.0));
        assert_eq!(w.pads[0].max_contact_pressure, 0.0);
        w.landing(&sys, 0.6, &kin(-2e-9, 0.0));
        let c = sys.contacts()[0];
        let expect =
            c.stiffness * 2e-9 / (std::f64::consts::PI * c.contact_radius * c.contact_radius);
        approx::assert_relative_eq!(w.pads[0].max_contact_pressure, expect, max_relative = 1e-15);
        let pads = w.finish();
        assert_eq!(pads[1].events.touched_disk, 1);
        assert_eq!(pads[0].events.total(), 0);
    }

    #[test]
    fn the_time_in_each_regime_adds_up_to_the_window() {
        let sys = model(Flying);
        let mut w = Window::new(0.0, 1.0, ContactModel::Linear);
        let k = kin(1e-9, 0.0);
        w.open(&k);
        w.step(&sys, &[Flying, Contacting, Flying], (0.0, &k), (0.25, &k));
        w.step(
            &sys,
            &[Contacting, Contacting, Flying],
            (0.25, &k),
            (1.0, &k),
        );
        let pads = w.finish();
        assert_eq!(pads[0].regime_fractions, [0.25, 0.0, 0.75, 0.0]);
        assert_eq!(pads[1].regime_fractions, [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(pads[2].regime_fractions, [1.0, 0.0, 0.0, 0.0]);
        // the start counts when the window opens at 0
        assert_eq!((pads[0].max_gap, pads[0].max_gap_time), (1e-9, 0.0));
    }
}
