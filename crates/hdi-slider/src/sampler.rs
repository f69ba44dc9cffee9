//! The output sampling of a run: the trajectory at a fixed interval, from the stepper's
//! dense output of each accepted step (model.md §9).

use hdi_ode::{DenseStep, OdeError};

use crate::SliderError;
use crate::model::{State, Tripad};
use crate::summary::Trajectory;

/// Samples at t = k Δt, k = 0 … n − 1, with n = ⌊T/Δt⌋ + 1 for a run of T \[s\].
#[derive(Debug, Clone)]
pub(crate) struct Sampler {
    /// Output interval Δt \[s\].
    dt: f64,
    /// Number of samples n.
    n: usize,
    /// Index of the next sample.
    next: usize,
    traj: Trajectory,
}

impl Sampler {
    /// A sampler for a run of `t_end` \[s\] at the interval `dt` \[s\], its columns
    /// reserved (no allocation in the run's loop), or [`SliderError::OutOfMemory`] when
    /// the system cannot give them (never an allocation abort).
    pub(crate) fn new(t_end: f64, dt: f64) -> Result<Self, SliderError> {
        let n = (t_end / dt).floor() as usize + 1;
        let no_memory = |e: std::collections::TryReserveError| SliderError::OutOfMemory {
            what: "the trajectory",
            bytes: (n as u64).saturating_mul(crate::budget::BYTES_PER_SAMPLE),
            reason: e.to_string(),
        };
        let mut traj = Trajectory::default();
        for c in [&mut traj.t, &mut traj.z, &mut traj.pitch, &mut traj.roll] {
            c.try_reserve_exact(n).map_err(no_memory)?;
        }
        for i in 0..3 {
            for c in [
                &mut traj.gap[i],
                &mut traj.disk[i],
                &mut traj.force_z[i],
                &mut traj.pressure[i],
            ] {
                c.try_reserve_exact(n).map_err(no_memory)?;
            }
            traj.regime[i].try_reserve_exact(n).map_err(no_memory)?;
        }
        Ok(Sampler {
            dt,
            n,
            next: 0,
            traj,
        })
    }

    /// Time of the next sample \[s\].
    fn next_time(&self) -> f64 {
        self.next as f64 * self.dt
    }

    /// Whether a step ending at t1 \[s\] holds a sample (to a relative 1e-14 of t1, so
    /// that a sample on a step's end is taken in that step, not lost to round-off).
    pub(crate) fn due(&self, t1: f64) -> bool {
        self.next < self.n && self.next_time() <= t1 * (1.0 + 1e-14)
    }

    /// The next sample, at the state `y` of the model at its time: the state, and each
    /// pad's gap, disk, regime, vertical force and contact pressure.
    pub(crate) fn sample(&mut self, sys: &Tripad, y: &State) {
        let t = self.next_time();
        let traj = &mut self.traj;
        traj.t.push(t);
        traj.z.push(y[0]);
        traj.pitch.push(y[1]);
        traj.roll.push(y[2]);
        for i in 0..3 {
            let k = sys.pad(i, t, y);
            let f = sys.pad_force(i, &k, t);
            let a = sys.contacts()[i].contact_radius;
            traj.gap[i].push(k.gap);
            traj.disk[i].push(k.disk);
            traj.regime[i].push(sys.states[i].regime);
            traj.force_z[i].push(f.z);
            traj.pressure[i].push(f.contact / (std::f64::consts::PI * a * a));
        }
        self.next += 1;
    }

    /// Every sample due in the step of `dense`, interpolated on it (a sample a hair past
    /// the step's end, within the 1e-14 of [`due`](Self::due), takes the end's state).
    ///
    /// # Errors
    /// [`OdeError::OutsideStep`] if a sample falls before the step (it cannot: the
    /// steps follow each other and the samples are taken in order).
    pub(crate) fn take(&mut self, sys: &Tripad, dense: &DenseStep<6>) -> Result<(), OdeError> {
        while self.due(dense.t1) {
            let y = dense.interpolate(self.next_time().min(dense.t1))?;
            self.sample(sys, &y);
        }
        Ok(())
    }

    /// The trajectory.
    pub(crate) fn finish(self) -> Trajectory {
        self.traj
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "sample times are k·Δt exactly, and a linear state is interpolated exactly"
)]
mod tests {
    use super::*;
    use crate::disk::Disk;
    use crate::params::Params;

    /// A dense step of a state moving at constant velocity: the cubic Hermite of a
    /// straight line is the line.
    fn line(t0: f64, t1: f64) -> DenseStep<6> {
        let v = State::new(1e-3, 2e-3, -1e-3, 0.0, 0.0, 0.0);
        let at = |t: f64| State::new(1e-3 * t, 2e-3 * t, -1e-3 * t, 0.0, 0.0, 0.0);
        DenseStep {
            t0,
            t1,
            y0: at(t0),
            y1: at(t1),
            f0: v,
            f1: v,
        }
    }

    #[test]
    fn samples_are_taken_at_every_interval_inside_each_step() {
        let sys = Tripad::new(&Params::paper_baseline(), Disk::Flat).unwrap();
        // a run of 1 s at 0.25 s: samples at 0, 0.25, 0.5, 0.75, 1
        let mut s = Sampler::new(1.0, 0.25).unwrap();
        s.sample(&sys, &State::zeros());
        assert!(!s.due(0.2));
        for (t0, t1) in [(0.0, 0.3), (0.3, 0.4), (0.4, 0.9), (0.9, 1.0)] {
            s.take(&sys, &line(t0, t1)).unwrap();
        }
        assert!(!s.due(2.0), "no sample past the run's n");
        let traj = s.finish();
        assert_eq!(traj.t, [0.0, 0.25, 0.5, 0.75, 1.0]);
        for (k, &t) in traj.t.iter().enumerate() {
            // the line's own values, to the rounding of the Hermite basis' sums
            approx::assert_relative_eq!(traj.z[k], 1e-3 * t, max_relative = 1e-14);
            approx::assert_relative_eq!(traj.pitch[k], 2e-3 * t, max_relative = 1e-14);
            // over a flat disk, pad 1's gap is z + x₁θ (x₁ = −0.5 mm) + 0·φ
            let gap = traj.z[k] - 0.5e-3 * traj.pitch[k];
            approx::assert_relative_eq!(traj.gap[0][k], gap, max_relative = 1e-12);
            assert_eq!(traj.disk[0][k], 0.0);
        }
    }

    #[test]
    fn a_sample_a_hair_past_a_step_s_end_is_taken_at_the_end() {
        let sys = Tripad::new(&Params::paper_baseline(), Disk::Flat).unwrap();
        let mut s = Sampler::new(1.0, 0.5).unwrap();
        s.sample(&sys, &State::zeros());
        // the step ends 1e-16 s short of the sample at 0.5 (a relative 2e-16 < 1e-14)
        let t1 = 0.5 - 1e-16;
        assert!(s.due(t1));
        s.take(&sys, &line(0.0, t1)).unwrap();
        let traj = s.finish();
        assert_eq!(traj.t, [0.0, 0.5]);
        assert_eq!(traj.z[1], 1e-3 * t1);
    }
}
