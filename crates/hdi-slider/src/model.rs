//! The equations of motion of the tripad (model.md §1–3) as an [`hdi_ode::System`].

use std::sync::Arc;

use nalgebra::SVector;

use hdi_forces::{ContactLaw, Meniscus, PadForce, PadLaw, PadState, Regime};
use hdi_ode::System;
use hdi_surface::{HeightField, Sample};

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

/// Times whose disk samples [`Tripad::kinematics`] keeps: enough for every distinct
/// time of one step-doubling trial (t + h/4, t + h/2, t + 3h/4, t + h, and the second
/// half step's own end t + h/2 + h/2, which may round apart from t + h), so that the
/// trial, the event functions at its end and the next step's first stage sample the
/// disk once per time.
const DISK_TIMES: usize = 6;

/// The disk under the three pads at the last [`DISK_TIMES`] times
/// [`Tripad::kinematics`] sampled, keyed by the bits of t, replaced in turn.
///
/// Where a pad is over the disk depends on t alone (the disk moves at (V, U) under a
/// body that pitches and rolls about its own centre, model.md §2), so the samples at a
/// time serve every state at that time: a Gill step's second and third stages (both at
/// t + h/2), the stepper's event functions at a step's end (the fourth stage's time),
/// the next step's first stage, and the half steps of a step-doubling trial. Each entry
/// keeps what the kinematics read, as plain numbers (no `Sample` is stored and read
/// back: a 24-byte struct written in one width and read in another stalls the store
/// buffer).
#[derive(Debug, Clone)]
struct DiskCache {
    /// The bits of each entry's t \[s\].
    times: [u64; DISK_TIMES],
    /// The disk height z_d under each pad \[m\].
    height: [[f64; 3]; DISK_TIMES],
    /// The rate of the disk under each pad, V ∂s/∂X + U ∂s/∂Y \[m/s\].
    rate: [[f64; 3]; DISK_TIMES],
    /// The entry the next miss replaces.
    next: usize,
    /// The entry the last call used.
    last: usize,
}

/// The tripad over its disk, with the discrete state (bridges, regimes) of each pad.
///
/// The regime of each pad is held fixed between events: within one integrator step
/// every pad keeps its regime (model.md §8), and the right-hand side evaluates that
/// regime's law even at a Runge–Kutta stage whose gap strays across a boundary, so it
/// stays smooth over the step.
///
/// The right-hand side and the event functions sample the disk under the three pads
/// through [`Tripad::kinematics`], which keeps the samples of the last few times it
/// evaluated (the disk under the pads depends on t alone): a Gill step's two middle
/// stages share one set of three samples, the stepper's events at a step's end and the
/// next step's first stage share the last stage's, and a step-doubling trial samples
/// each of its distinct times once (4 or 5 sets instead of 11). The disk does not
/// depend on the regimes or bridges, so a regime switch leaves the cache valid. The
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
    /// The disk under the pads at the last few times sampled (see [`DiskCache`]).
    disk_cache: DiskCache,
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
            disk_cache: DiskCache {
                times: [0; DISK_TIMES],
                height: [[0.0; 3]; DISK_TIMES],
                rate: [[0.0; 3]; DISK_TIMES],
                next: 0,
                last: 0,
            },
        };
        // Fill every entry with a real evaluation at t = 0 (whose bits are the 0 keys),
        // so that a key and its values always agree.
        let (height, rate) = sys.disk_at(0.0);
        sys.disk_cache.height = [height; DISK_TIMES];
        sys.disk_cache.rate = [rate; DISK_TIMES];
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
        self.over(i, s.height, self.disk_rate(&s), y)
    }

    /// The rate of the disk's surface under a pad, V ∂s/∂X + U ∂s/∂Y \[m/s\], at sample `s`.
    #[inline]
    fn disk_rate(&self, s: &Sample) -> f64 {
        self.velocity * s.slope_x + self.seek * s.slope_y
    }

    /// The disk's height \[m\] and rate \[m/s\] under the three pads at time t \[s\].
    #[inline]
    fn disk_at(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let at = |i: usize| {
            let (x, yy) = self.pads[i];
            self.disk.sample(x + self.velocity * t, yy + self.seek * t)
        };
        let s = [at(0), at(1), at(2)];
        (
            [s[0].height, s[1].height, s[2].height],
            [
                self.disk_rate(&s[0]),
                self.disk_rate(&s[1]),
                self.disk_rate(&s[2]),
            ],
        )
    }

    /// Pad `i`'s kinematics in state y over the disk at height `disk` \[m\] rising at
    /// `rate` \[m/s\] under it.
    #[inline]
    fn over(&self, i: usize, disk: f64, rate: f64, y: &State) -> PadKinematics {
        let (x, yy) = self.pads[i];
        let zp = y[0] + x * y[1] + yy * y[2];
        let zpd = y[3] + x * y[4] + yy * y[5];
        PadKinematics {
            gap: zp - disk,
            gap_rate: zpd - rate,
            disk,
        }
    }

    /// Height, rate and disk under the three pads at time t \[s\] and state y, the values
    /// of [`Tripad::pad`] for pads 0, 1, 2, bit for bit.
    ///
    /// The disk's height and rate under the pads at the last few times are kept, keyed
    /// by the bit pattern of t (the disk under the pads depends on t alone): asked at a
    /// time it has sampled (the second and third stages of a Gill step share t + h/2,
    /// the events at a step's end share the last stage's t, the half steps of a
    /// doubling trial share the full step's times), it computes the gaps from the kept
    /// values, those it would compute again.
    #[inline]
    #[must_use]
    pub fn kinematics(&mut self, t: f64, y: &State) -> [PadKinematics; 3] {
        let key = t.to_bits();
        let c = &self.disk_cache;
        // The entry last used first: the second of a Gill step's middle stages, the
        // events at a step's end and the next step's first stage each ask again for
        // the time asked just before.
        let hit = if c.times[c.last] == key {
            Some(c.last)
        } else {
            c.times.iter().position(|&k| k == key)
        };
        let (height, rate) = match hit {
            Some(e) => {
                let kept = (c.height[e], c.rate[e]);
                self.disk_cache.last = e;
                kept
            }
            None => {
                let (height, rate) = self.disk_at(t);
                let c = &mut self.disk_cache;
                let e = c.next;
                c.times[e] = key;
                c.height[e] = height;
                c.rate[e] = rate;
                c.next = if e + 1 == DISK_TIMES { 0 } else { e + 1 };
                c.last = e;
                (height, rate)
            }
        };
        [
            self.over(0, height[0], rate[0], y),
            self.over(1, height[1], rate[1], y),
            self.over(2, height[2], rate[2], y),
        ]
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

    /// The cached kinematics are [`Tripad::pad`]'s, bit for bit, whether the time is new,
    /// held, or evicted and sampled again, for any state at that time.
    #[test]
    fn kinematics_from_the_disk_cache_are_the_pads_bit_for_bit() {
        let mut p = Params::paper_baseline();
        p.disk.seek_speed = 3.0; // the disk moves along Y too
        let disk = Disk::Sinusoid(hdi_surface::Sinusoid {
            amplitude: 2e-9,
            wavelength: 37e-6,
            phase: 0.3,
            amplitude_y: 1e-9,
            wavelength_y: 53e-6,
            phase_y: 0.0,
        });
        let mut sys = Tripad::new(&p, disk).unwrap();
        let bits =
            |k: &[PadKinematics; 3]| k.map(|k| [k.gap, k.gap_rate, k.disk].map(f64::to_bits));
        // Times revisited after 1 … 2·DISK_TIMES others (held, then evicted), and
        // a different state at each visit.
        let times: Vec<f64> = (0..40u32).map(|k| f64::from(k % 13) * 1.7e-9).collect();
        for (n, &t) in times.iter().enumerate() {
            let c = f64::from(u32::try_from(n).unwrap());
            let y = State::new(1e-9 * c, 1e-6, -2e-6 * c, 0.1, -3.0 * c, 2.0);
            let expect = [sys.pad(0, t, &y), sys.pad(1, t, &y), sys.pad(2, t, &y)];
            assert_eq!(bits(&sys.kinematics(t, &y)), bits(&expect), "t = {t:e}");
        }
    }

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
