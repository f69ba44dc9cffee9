//! The equations of motion of the tripad (model.md §1–3) as an [`hdi_ode::System`].

use std::sync::Arc;

use nalgebra::SVector;

use hdi_forces::{ContactLaw, Meniscus, PadForce, PadLaw, PadState, Regime};
use hdi_ode::System;
use hdi_surface::HeightField;

use crate::disk::Disk;
use crate::error::SliderError;
use crate::params::{ContactModel, Params};
use crate::statics::{PadContact, pad_contacts};

/// The state y = (z, θ, φ, ż, θ̇, φ̇) \[m, rad, rad, m/s, rad/s, rad/s\].
pub type State = SVector<f64, 6>;

/// Number of switching functions per pad: lubricant surface, disk surface, rupture.
pub const EVENTS_PER_PAD: usize = 3;

/// Names of the switching functions of a pad, in the order of
/// [`hdi_forces::PadLaw::switching`].
pub const EVENT_NAMES: [&str; EVENTS_PER_PAD] = ["lubricant surface", "disk surface", "rupture"];

/// One pad's height, rate and local disk at a time and state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PadKinematics {
    /// Gap g = z_p − z_d \[m\] (negative = indentation).
    pub gap: f64,
    /// Gap rate ġ \[m/s\].
    pub gap_rate: f64,
    /// Disk height under the pad z_d \[m\].
    pub disk: f64,
}

/// The bit patterns of (t, y), the key of the kinematics cache.
type Key = [u64; 7];

#[inline]
fn key(t: f64, y: &State) -> Key {
    [
        t.to_bits(),
        y[0].to_bits(),
        y[1].to_bits(),
        y[2].to_bits(),
        y[3].to_bits(),
        y[4].to_bits(),
        y[5].to_bits(),
    ]
}

/// The tripad over its disk, with the discrete state (bridges, regimes) of each pad.
///
/// The regime of each pad is held fixed between events: within one integrator step
/// every pad keeps its regime (model.md §8), and the right-hand side evaluates that
/// regime's law even at a Runge–Kutta stage whose gap strays across a boundary, so it
/// stays smooth over the step.
///
/// The right-hand side and the event functions sample the disk under the three pads
/// through [`Tripad::kinematics`], which keeps the last point it evaluated: the stepper
/// evaluates the events at a step's end and the next step's first stage at the same
/// (t, y), and the pair then costs one set of three samples, not two. The kinematics do
/// not depend on the regimes or bridges, so a regime switch leaves the cache valid. The
/// cache is a plain field, written through the `&mut self` of [`hdi_ode::System`], so a
/// `Tripad` is `Send` and `Sync`.
#[derive(Debug, Clone)]
pub struct Tripad {
    /// The disk, shared with the simulation (and any other run over it).
    disk: Arc<Disk>,
    pads: [(f64, f64); 3],
    depth: f64,
    mass: f64,
    inertia_pitch: f64,
    inertia_roll: f64,
    load: f64,
    susp: [(f64, f64); 3],
    velocity: f64,
    seek: f64,
    film: f64,
    laws: [PadLaw; 3],
    contacts: [PadContact; 3],
    /// Bridge state and regime of each pad; the regime is fixed between events.
    pub states: [PadState; 3],
    /// Key (the bits of t and y) of the last point [`Tripad::kinematics`] evaluated...
    last_key: Key,
    /// ... and the three pads' kinematics there (always the pair of a real evaluation).
    last_pads: [PadKinematics; 3],
}

impl Tripad {
    /// The model of the run's parameters over `disk` (a [`Disk`] or an `Arc<Disk>`
    /// shared with other runs), every pad flying and without a bridge until
    /// [`Tripad::settle_regimes`] is called at the start.
    ///
    /// # Errors
    /// [`SliderError`] for parameters that the statics or the force laws refuse.
    pub fn new(params: &Params, disk: impl Into<Arc<Disk>>) -> Result<Self, SliderError> {
        let disk = disk.into();
        params.validate()?;
        let contacts = pad_contacts(params)?;
        let l = &params.lubricant;
        let c = &params.contact;
        let mut meniscus =
            Meniscus::new(c.pad_radius, l.surface_energy, l.contact_angle, l.thickness)?;
        if let Some(phi0) = l.filling_angle {
            meniscus = meniscus.with_filling_angle(phi0)?;
        }
        let velocity = [params.disk.velocity, params.disk.seek_speed];
        let law = |pc: &PadContact| -> Result<PadLaw, SliderError> {
            let contact = match c.law {
                ContactModel::Linear => ContactLaw::Linear {
                    stiffness: pc.stiffness,
                    damping: pc.damping,
                },
                ContactModel::HuntCrossley => {
                    ContactLaw::hunt_crossley_matching(pc.stiffness, pc.damping, pc.indentation)?
                }
            };
            Ok(PadLaw::new(
                meniscus, contact, c.friction, velocity, l.tilt, l.rupture,
            )?)
        };
        let laws = [law(&contacts[0])?, law(&contacts[1])?, law(&contacts[2])?];
        let s = &params.slider;
        let u = &params.suspension;
        let mut sys = Tripad {
            disk,
            pads: [
                (s.pads[0].x, s.pads[0].y),
                (s.pads[1].x, s.pads[1].y),
                (s.pads[2].x, s.pads[2].y),
            ],
            depth: s.pad_depth,
            mass: s.mass,
            inertia_pitch: s.pitch_inertia(),
            inertia_roll: s.roll_inertia(),
            load: u.load,
            susp: [
                (u.stiffness, u.damping),
                (u.pitch_stiffness, u.pitch_damping),
                (u.roll_stiffness, u.roll_damping),
            ],
            velocity: params.disk.velocity,
            seek: params.disk.seek_speed,
            film: l.thickness,
            laws,
            contacts,
            states: [PadState {
                bridge: false,
                left_film_at: 0.0,
                regime: Regime::Flying,
            }; 3],
            last_key: key(0.0, &State::zeros()),
            last_pads: [PadKinematics::default(); 3],
        };
        // Fill the cache with a real evaluation, so that key and values always agree.
        let (t, y) = (0.0, State::zeros());
        sys.last_pads = [sys.pad(0, t, &y), sys.pad(1, t, &y), sys.pad(2, t, &y)];
        Ok(sys)
    }

    /// The disk under the slider.
    #[must_use]
    pub fn disk(&self) -> &Disk {
        &self.disk
    }

    /// The regime of each pad.
    #[must_use]
    pub fn regimes(&self) -> [Regime; 3] {
        [
            self.states[0].regime,
            self.states[1].regime,
            self.states[2].regime,
        ]
    }

    /// The static contact of each pad (its k_d, c_d, a_H).
    #[must_use]
    pub fn contacts(&self) -> &[PadContact; 3] {
        &self.contacts
    }

    /// The force laws of each pad.
    #[must_use]
    pub fn laws(&self) -> &[PadLaw; 3] {
        &self.laws
    }

    /// Lubricant film thickness h \[m\].
    #[must_use]
    pub fn film(&self) -> f64 {
        self.film
    }

    /// Pad positions (x_i, y_i) in the body frame \[m\].
    #[must_use]
    pub fn pads(&self) -> &[(f64, f64); 3] {
        &self.pads
    }

    /// Disk velocity V and seek speed U \[m/s\].
    #[must_use]
    pub fn speeds(&self) -> (f64, f64) {
        (self.velocity, self.seek)
    }

    /// Height, rate and disk under pad `i` (0-based) at time t \[s\] and state y.
    #[inline]
    #[must_use]
    pub fn pad(&self, i: usize, t: f64, y: &State) -> PadKinematics {
        let (x, yy) = self.pads[i];
        let s = self.disk.sample(x + self.velocity * t, yy + self.seek * t);
        let zp = y[0] + x * y[1] + yy * y[2];
        let zpd = y[3] + x * y[4] + yy * y[5];
        PadKinematics {
            gap: zp - s.height,
            gap_rate: zpd - (self.velocity * s.slope_x + self.seek * s.slope_y),
            disk: s.height,
        }
    }

    /// Height, rate and disk under the three pads at time t \[s\] and state y, the values
    /// of [`Tripad::pad`] for pads 0, 1, 2.
    ///
    /// The last point evaluated is cached, keyed by the bit patterns of t and y: asked
    /// again at the same point (the events at a step's end, then the next step's first
    /// stage), it returns the stored values, bit for bit what it would compute.
    #[inline]
    #[must_use]
    pub fn kinematics(&mut self, t: f64, y: &State) -> [PadKinematics; 3] {
        let k = key(t, y);
        let last = &self.last_key;
        // Element by element (an array `==` of 56 bytes becomes a memcmp call); t first,
        // as it differs at most stages.
        if (0..7).all(|r| last[r] == k[r]) {
            return self.last_pads;
        }
        let pads = [self.pad(0, t, y), self.pad(1, t, y), self.pad(2, t, y)];
        self.last_key = k;
        self.last_pads = pads;
        pads
    }

    /// Force on pad `i` in its current regime.
    #[inline]
    #[must_use]
    pub fn pad_force(&self, i: usize, k: &PadKinematics, t: f64) -> PadForce {
        self.laws[i].force_in(self.states[i].regime, k.gap, k.gap_rate, &self.states[i], t)
    }

    /// Starts every pad at (t, y) as model.md §9 says: a bridge iff g ≤ h, the regime
    /// from the gap.
    pub fn start(&mut self, t: f64, y: &State) {
        let k = self.kinematics(t, y);
        for i in 0..3 {
            self.states[i] = self.laws[i].initial_state(k[i].gap);
        }
    }

    /// Applies the discrete transitions of every pad at a landed event (t, y): bridges
    /// form or rupture, regimes follow the gaps. Returns, per pad, the regime before
    /// and after.
    pub fn settle_regimes(&mut self, t: f64, y: &State) -> [(Regime, Regime); 3] {
        let mut out = [(Regime::Flying, Regime::Flying); 3];
        let k = self.kinematics(t, y);
        for (i, o) in out.iter_mut().enumerate() {
            let before = self.states[i].regime;
            self.laws[i].update(k[i].gap, &mut self.states[i], t);
            *o = (before, self.states[i].regime);
        }
        out
    }
}

impl System<6> for Tripad {
    #[inline]
    fn rhs(&mut self, t: f64, y: &State) -> State {
        let [(ks, cs), (kt, ct), (kp, cp)] = self.susp;
        let mut fz = -self.load - cs * y[3] - ks * y[0];
        let mut mt = -ct * y[4] - kt * y[1];
        let mut mp = -cp * y[5] - kp * y[2];
        let k = self.kinematics(t, y);
        for i in 0..3 {
            let f = self.pad_force(i, &k[i], t);
            let (x, yy) = self.pads[i];
            // Virtual work, model.md §3: ∂p/∂θ = (e, 0, x_i), ∂p/∂φ = (0, e, y_i).
            fz += f.z;
            mt += x * f.z + self.depth * f.x;
            mp += yy * f.z + self.depth * f.y;
        }
        State::new(
            y[3],
            y[4],
            y[5],
            fz / self.mass,
            mt / self.inertia_pitch,
            mp / self.inertia_roll,
        )
    }

    fn event_count(&self) -> usize {
        3 * EVENTS_PER_PAD
    }

    #[inline]
    fn events(&mut self, t: f64, y: &State, g: &mut [f64]) {
        let k = self.kinematics(t, y);
        for i in 0..3 {
            let s = self.laws[i].switching(k[i].gap, &self.states[i]);
            g[EVENTS_PER_PAD * i..EVENTS_PER_PAD * (i + 1)].copy_from_slice(&s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    /// The generalised forces are the virtual-work derivatives of model.md §3: perturb
    /// each coordinate, move every pad bottom by ∂p/∂q, and the work of the pad forces
    /// equals Q_q times the perturbation.
    #[test]
    fn generalised_forces_are_virtual_work() {
        let mut p = Params::paper_baseline();
        p.suspension.stiffness = 0.0;
        p.suspension.pitch_stiffness = 0.0;
        p.suspension.roll_stiffness = 0.0;
        p.suspension.damping = 0.0;
        p.suspension.pitch_damping = 0.0;
        p.suspension.roll_damping = 0.0;
        p.suspension.load = 1e-30; // load enters Q_z alone; keep its statics valid
        p.disk.seek_speed = 3.0; // κ ≠ 0 so that F_y is not zero
        let mut sys = Tripad::new(&p, Disk::Flat).unwrap();
        // All pads indented to different depths, in contact.
        let y = State::new(-3e-9, 2e-6, -1.5e-6, 0.0, 0.0, 0.0);
        sys.start(0.0, &y);
        assert!(sys.regimes().iter().all(|r| *r == Regime::Contacting));
        let e = p.slider.pad_depth;
        let forces: Vec<PadForce> = (0..3)
            .map(|i| sys.pad_force(i, &sys.pad(i, 0.0, &y), 0.0))
            .collect();
        // Position of pad i's bottom for (z, θ, φ), linear kinematics: p = (x + e θ, y + e φ, z + xθ + yφ) − (0,0,e).
        let pads = sys.pads;
        let pos = |i: usize, q: [f64; 3]| {
            let (x, yy) = pads[i];
            [x + e * q[1], yy + e * q[2], q[0] + x * q[1] + yy * q[2]]
        };
        let q0 = [y[0], y[1], y[2]];
        let f = sys.rhs(0.0, &y);
        let qgen = [
            f[3] * p.slider.mass,
            f[4] * p.slider.pitch_inertia(),
            f[5] * p.slider.roll_inertia(),
        ];
        for (k, h) in [(0usize, 1e-12), (1, 1e-9), (2, 1e-9)] {
            let mut qp = q0;
            qp[k] += h;
            let mut qm = q0;
            qm[k] -= h;
            let mut work = 0.0;
            for (i, fi) in forces.iter().enumerate() {
                let (a, b) = (pos(i, qp), pos(i, qm));
                work += fi.x * (a[0] - b[0]) + fi.y * (a[1] - b[1]) + fi.z * (a[2] - b[2]);
            }
            let mut expect = work / (2.0 * h);
            if k == 0 {
                expect -= p.suspension.load;
            }
            // Kinematics are linear, so the central difference is exact but for
            // round-off of the O(1e-9) perturbations: 1e-7 relative.
            approx::assert_relative_eq!(qgen[k], expect, max_relative = 1e-7);
        }
    }
}
