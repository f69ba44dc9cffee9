//! Reference problems with exact solutions, shared by the tests.
#![allow(dead_code)]

use hdi_ode::System;
use nalgebra::SVector;

/// Harmonic oscillator x'' = −ω² x, y = (x, v).
pub struct Oscillator {
    /// Angular frequency ω \[rad/s\].
    pub omega: f64,
}

impl System<2> for Oscillator {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(y[1], -self.omega * self.omega * y[0])
    }
}

impl Oscillator {
    /// Exact solution from (1, 0) at t = 0.
    pub fn exact(&self, t: f64) -> SVector<f64, 2> {
        let w = self.omega;
        SVector::<f64, 2>::new((w * t).cos(), -w * (w * t).sin())
    }
}

/// A mass dropped from rest at height H onto a linear spring at x = 0:
/// x'' = −g in flight (x > 0), x'' = −g − ω² x in contact (x ≤ 0). One event
/// function, g_0 = x. No damping, so the motion is exactly periodic.
pub struct Bounce {
    /// Gravity g \[m/s²\].
    pub gravity: f64,
    /// Spring angular frequency ω = √(k/m) \[rad/s\].
    pub omega: f64,
    /// Drop height H \[m\].
    pub height: f64,
    /// Discrete state: in contact with the spring.
    pub contact: bool,
}

impl System<2> for Bounce {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        let spring = if self.contact {
            -self.omega * self.omega * y[0]
        } else {
            0.0
        };
        SVector::<f64, 2>::new(y[1], -self.gravity + spring)
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[0] = y[0];
    }
}

impl Bounce {
    /// The test's baseline: g = 9.81 m/s², 50 Hz spring, dropped from 5 cm.
    pub fn baseline() -> Self {
        Self {
            gravity: 9.81,
            omega: 2.0 * std::f64::consts::PI * 50.0,
            height: 0.05,
            contact: false,
        }
    }
    /// Start state (H, 0).
    pub fn y0(&self) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(self.height, 0.0)
    }
    /// Fall time to the spring t_c = √(2H/g) \[s\].
    pub fn t_fall(&self) -> f64 {
        (2.0 * self.height / self.gravity).sqrt()
    }
    /// Impact speed √(2gH) \[m/s\].
    pub fn v_impact(&self) -> f64 {
        (2.0 * self.gravity * self.height).sqrt()
    }
    /// Contact duration: x(s) = −g/ω²(1 − cos ωs) − (v/ω) sin ωs = 0 at
    /// tan(ωs/2) = −vω/g, so τ = 2(π − atan(vω/g))/ω \[s\].
    pub fn t_contact(&self) -> f64 {
        2.0 * (std::f64::consts::PI - (self.v_impact() * self.omega / self.gravity).atan())
            / self.omega
    }
    /// Period of the motion T = 2 t_c + τ \[s\].
    pub fn period(&self) -> f64 {
        2.0 * self.t_fall() + self.t_contact()
    }
    /// Exact event times up to t_end: contacts t_c + kT, separations t_c + τ + kT.
    pub fn event_times(&self, t_end: f64) -> Vec<f64> {
        let mut v = Vec::new();
        let mut k = 0.0;
        loop {
            let base = self.t_fall() + k * self.period();
            for t in [base, base + self.t_contact()] {
                if t > t_end {
                    return v;
                }
                v.push(t);
            }
            k += 1.0;
        }
    }
    /// Exact state at t.
    pub fn exact(&self, t: f64) -> SVector<f64, 2> {
        let (g, w) = (self.gravity, self.omega);
        let (tc, tau, v) = (self.t_fall(), self.t_contact(), self.v_impact());
        let s = t.rem_euclid(self.period());
        let (x, xd) = if s < tc {
            (self.height - 0.5 * g * s * s, -g * s)
        } else if s < tc + tau {
            let u = s - tc;
            (
                -g / (w * w) * (1.0 - (w * u).cos()) - v / w * (w * u).sin(),
                -g / w * (w * u).sin() - v * (w * u).cos(),
            )
        } else {
            let u = s - tc - tau;
            (v * u - 0.5 * g * u * u, v - g * u)
        };
        SVector::<f64, 2>::new(x, xd)
    }
}

/// A bilinear oscillator: x'' = −ω₁² x for x > 0, −ω₂² x for x ≤ 0 (one event
/// function, g_0 = x). From the apex (A, 0) its half-arcs are exact sines:
/// crossings every π/ω₁ and π/ω₂ alternately after the first at π/(2ω₁).
pub struct Bilinear {
    /// Angular frequency on the x > 0 side ω₁ \[rad/s\].
    pub omega_up: f64,
    /// Angular frequency on the x ≤ 0 side ω₂ \[rad/s\].
    pub omega_down: f64,
    /// Discrete state: on the x ≤ 0 side.
    pub down: bool,
}

impl System<2> for Bilinear {
    fn rhs(&mut self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        let w = if self.down {
            self.omega_down
        } else {
            self.omega_up
        };
        SVector::<f64, 2>::new(y[1], -w * w * y[0])
    }
    fn event_count(&self) -> usize {
        1
    }
    fn events(&mut self, _t: f64, y: &SVector<f64, 2>, g: &mut [f64]) {
        g[0] = y[0];
    }
}

impl Bilinear {
    /// Exact state at t from (1, 0) at t = 0.
    pub fn exact(&self, t: f64) -> SVector<f64, 2> {
        use std::f64::consts::PI;
        let (w1, w2) = (self.omega_up, self.omega_down);
        let period = PI / w1 + PI / w2;
        // s = 0 at an upward zero crossing with speed ω₁ (A = 1); the apex is at s = π/(2ω₁)
        let s = (t + PI / (2.0 * w1)).rem_euclid(period);
        if s < PI / w1 {
            SVector::<f64, 2>::new((w1 * s).sin(), w1 * (w1 * s).cos())
        } else {
            let u = s - PI / w1;
            // same speed ω₁ at the crossing, amplitude ω₁/ω₂ below
            SVector::<f64, 2>::new(-(w1 / w2) * (w2 * u).sin(), -w1 * (w2 * u).cos())
        }
    }
}
