//! Statics of the tripod: the pads' share of the load, the Hertz contact at each pad,
//! and the equilibrium on a flat disk with friction (model.md §7, §10).

use nalgebra::{Matrix3, Vector3};

use hdi_forces::contact_damping;
use hdi_hertz::{Hertz, Material};

use crate::error::SliderError;
use crate::params::Params;

/// The static contact of one pad, the basis of its contact law (model.md §7).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PadContact {
    /// Pad's share F_i of the suspension load from the frictionless tripod statics \[N\].
    pub load_share: f64,
    /// Static normal force on the pad W_i = F_i + F_m \[N\].
    pub static_force: f64,
    /// Hertz contact radius a_H at W_i \[m\].
    pub contact_radius: f64,
    /// Hertz indentation δ at W_i \[m\].
    pub indentation: f64,
    /// Contact stiffness k_d = W_i/δ (secant, held constant through the run) \[N/m\].
    pub stiffness: f64,
    /// Contact damping c_d = 2ζ√(k_d m_c/3) \[N s/m\].
    pub damping: f64,
}

/// The pads' shares F_i of the load F \[N\] from the statics of a rigid tripod without
/// friction: Σ F_i = F and Σ x_i F_i = Σ y_i F_i = 0 (the load acts at the CG).
///
/// # Errors
/// [`SliderError::Geometry`] if the pads are collinear.
pub fn load_shares(params: &Params) -> Result<[f64; 3], SliderError> {
    let p = &params.slider.pads;
    let a = Matrix3::new(
        1.0, 1.0, 1.0, p[0].x, p[1].x, p[2].x, p[0].y, p[1].y, p[2].y,
    );
    let b = Vector3::new(params.suspension.load, 0.0, 0.0);
    solve3(a, b).map(|f| [f[0], f[1], f[2]])
}

/// The full meniscus force F_m = 2πRγ(1 + cos θ_c) \[N\] of the run's parameters.
#[must_use]
pub fn meniscus_force(params: &Params) -> f64 {
    2.0 * std::f64::consts::PI
        * params.contact.pad_radius
        * params.lubricant.surface_energy
        * (1.0 + params.lubricant.contact_angle.cos())
}

/// The Hertz law of the pad–disk pair.
///
/// # Errors
/// [`SliderError::Hertz`] for bad moduli, Poisson ratios or radius.
pub fn hertz(params: &Params) -> Result<Hertz, SliderError> {
    let c = &params.contact;
    let slider = Material::new(c.slider_modulus, c.slider_poisson)?;
    let disk = Material::new(c.disk_modulus, c.disk_poisson)?;
    Ok(Hertz::from_materials(&slider, &disk, c.pad_radius)?)
}

/// Each pad's static contact: W_i = F_i + F_m, and the Hertz quantities at W_i
/// (model.md §7). The stiffness is the secant k_d = W/δ of the paper's eq. (10); the
/// damping follows from the damping ratio, c_d = 2ζ√(k_d m_c/3), with m_c the slider's
/// mass unless `contact.damping_mass` gives another.
///
/// # Errors
/// [`SliderError`] from the statics or the Hertz laws.
pub fn pad_contacts(params: &Params) -> Result<[PadContact; 3], SliderError> {
    let shares = load_shares(params)?;
    let fm = meniscus_force(params);
    let law = hertz(params)?;
    let mut out = [PadContact {
        load_share: 0.0,
        static_force: 0.0,
        contact_radius: 0.0,
        indentation: 0.0,
        stiffness: 0.0,
        damping: 0.0,
    }; 3];
    for (o, &share) in out.iter_mut().zip(&shares) {
        let w = share + fm;
        let c = law.at_load(w)?;
        *o = PadContact {
            load_share: share,
            static_force: w,
            contact_radius: c.contact_radius,
            indentation: c.indentation,
            stiffness: c.secant_stiffness,
            damping: contact_damping(
                params.contact.damping_ratio,
                c.secant_stiffness,
                params.contact.damping_mass.unwrap_or(params.slider.mass),
            ),
        };
    }
    Ok(out)
}

/// The pads' normal contact forces F_ci \[N\] on a flat disk at rest from the statics of a
/// rigid tripod with friction (model.md §10): Σ (F_ci − F_m) = F, and the moments about
/// the CG of the normal forces and of the friction forces F_x = −μ F_c cos κ,
/// F_y = −μ F_c sin κ at depth e vanish. The springs of the suspension are left out
/// (they carry k_s z ≈ 1e-4 F at baseline); [`equilibrium`] keeps them.
///
/// # Errors
/// [`SliderError::Geometry`] if the system is singular.
pub fn rigid_contact_forces(params: &Params) -> Result<[f64; 3], SliderError> {
    let p = &params.slider.pads;
    let fm = meniscus_force(params);
    let (ex, ey) = friction_arms(params);
    let a = Matrix3::new(
        1.0,
        1.0,
        1.0,
        p[0].x - ex,
        p[1].x - ex,
        p[2].x - ex,
        p[0].y - ey,
        p[1].y - ey,
        p[2].y - ey,
    );
    let sx: f64 = p.iter().map(|q| q.x).sum();
    let sy: f64 = p.iter().map(|q| q.y).sum();
    let b = Vector3::new(params.suspension.load + 3.0 * fm, fm * sx, fm * sy);
    solve3(a, b).map(|f| [f[0], f[1], f[2]])
}

/// Lever arms (e μ cos κ, e μ sin κ) \[m\] that turn a pad's normal contact force into
/// the pitch and roll moments of its friction.
pub(crate) fn friction_arms(params: &Params) -> (f64, f64) {
    let kappa = params.disk.seek_speed.atan2(params.disk.velocity);
    let em = params.slider.pad_depth * params.contact.friction;
    (em * kappa.cos(), em * kappa.sin())
}

/// The equilibrium of the slider on a flat disk with every pad in contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// Bounce z \[m\].
    pub z: f64,
    /// Pitch θ \[rad\].
    pub pitch: f64,
    /// Roll φ \[rad\].
    pub roll: f64,
    /// Normal contact force of each pad F_ci \[N\].
    pub contact_forces: [f64; 3],
    /// Indentation of each pad δ_i = −g_i \[m\].
    pub indentations: [f64; 3],
}

/// The exact equilibrium on a flat disk of the linear contact laws (k_d of
/// [`pad_contacts`]) with friction and the suspension's springs: the rest point of the
/// equations of motion of model.md §3 with every pad contacting.
///
/// # Errors
/// [`SliderError`] from the statics, or a singular system.
pub fn equilibrium(params: &Params) -> Result<Equilibrium, SliderError> {
    let pads = pad_contacts(params)?;
    let p = &params.slider.pads;
    let u = &params.suspension;
    let fm = meniscus_force(params);
    let (ex, ey) = friction_arms(params);
    // F_ci = −k_i (z + x_i θ + y_i φ) = −k_i aᵢᵀq; the generalised force of pad i is
    // bᵢ F_ci − (F_m, x_i F_m, y_i F_m), with bᵢ = (1, x_i − e μ cos κ, y_i − e μ sin κ).
    let mut k = Matrix3::from_diagonal(&Vector3::new(
        u.stiffness,
        u.pitch_stiffness,
        u.roll_stiffness,
    ));
    let mut rhs = Vector3::new(-u.load, 0.0, 0.0);
    for (pad, c) in p.iter().zip(&pads) {
        let a = Vector3::new(1.0, pad.x, pad.y);
        let b = Vector3::new(1.0, pad.x - ex, pad.y - ey);
        k += c.stiffness * b * a.transpose();
        rhs -= fm * a;
    }
    let q = solve3(k, rhs)?;
    let mut forces = [0.0; 3];
    let mut ind = [0.0; 3];
    for i in 0..3 {
        let g = q[0] + p[i].x * q[1] + p[i].y * q[2];
        ind[i] = -g;
        forces[i] = -pads[i].stiffness * g;
    }
    Ok(Equilibrium {
        z: q[0],
        pitch: q[1],
        roll: q[2],
        contact_forces: forces,
        indentations: ind,
    })
}

/// Solves a 3×3 system by LU, or says it is singular.
pub(crate) fn solve3(a: Matrix3<f64>, b: Vector3<f64>) -> Result<Vector3<f64>, SliderError> {
    a.lu()
        .solve(&b)
        .filter(|x| x.iter().all(|v| v.is_finite()))
        .ok_or(SliderError::Geometry {
            reason: "the statics of the pads are singular",
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn baseline_shares_are_a_third() {
        // The pads' centroid is under the load point (model.md §10), so F_i = F/3.
        let s = load_shares(&Params::paper_baseline()).unwrap();
        for f in s {
            assert_relative_eq!(f, 1.0e-3 / 3.0, max_relative = 1e-12);
        }
    }

    #[test]
    fn baseline_contact_is_the_papers() {
        // model.md §7: W = 1.904 mN, a_H = 4.779 µm, δ = 4.569 nm, k_d = 4.168e5 N/m;
        // the tolerances are the rounding of the printed figures.
        let c = pad_contacts(&Params::paper_baseline()).unwrap();
        for p in c {
            assert_relative_eq!(p.static_force, 1.904e-3, max_relative = 5e-4);
            assert_relative_eq!(p.contact_radius, 4.779e-6, max_relative = 2e-4);
            assert_relative_eq!(p.indentation, 4.569e-9, max_relative = 2e-4);
            assert_relative_eq!(p.stiffness, 4.168e5, max_relative = 2e-4);
        }
    }

    #[test]
    fn friction_moves_load_to_the_leading_pads() {
        // model.md §10: 1.557 mN on pad 1, 2.078 mN on pads 2 and 3 (printed to 4 figures).
        let f = rigid_contact_forces(&Params::paper_baseline()).unwrap();
        assert_relative_eq!(f[0], 1.557e-3, max_relative = 5e-4);
        assert_relative_eq!(f[1], 2.078e-3, max_relative = 5e-4);
        assert_relative_eq!(f[2], 2.078e-3, max_relative = 5e-4);
    }

    #[test]
    fn equilibrium_agrees_with_rigid_statics() {
        // The suspension springs carry k_s z ≈ 20 N/m × 4.4 nm ≈ 9e-8 N, about 1e-4 of F,
        // and k_θ θ ≈ 1e-10 N m against moments of 2.5e-7 N m: agreement to 1e-3.
        let p = Params::paper_baseline();
        let rigid = rigid_contact_forces(&p).unwrap();
        let eq = equilibrium(&p).unwrap();
        for i in 0..3 {
            assert_relative_eq!(eq.contact_forces[i], rigid[i], max_relative = 1e-3);
        }
        // Pitch from the indentations with the common k_d = 4.168e5 N/m:
        // θ = (δ₁ − δ₂)/(x₂ − x₁) = (1.557 − 2.078) mN / k_d / 0.75 mm ≈ −1.67e-6 rad.
        assert_relative_eq!(eq.pitch, -1.667e-6, max_relative = 3e-3);
        assert!(eq.roll.abs() < 1e-18, "roll {}", eq.roll);
    }

    #[test]
    fn the_damping_mass_holds_c_d_while_the_mass_varies() {
        // c_d = 2ζ√(k_d m/3) = 2 × 0.1 × √(4.168e5 × 1.6e-6 / 3) ≈ 0.0943 N s/m.
        let mut p = Params::paper_baseline();
        let c0 = pad_contacts(&p).unwrap()[0].damping;
        assert_relative_eq!(
            c0,
            0.2 * (4.168e5_f64 * 1.6e-6 / 3.0).sqrt(),
            max_relative = 2e-4
        );
        p.slider.mass = 6.4e-6;
        // Four times the mass, twice the damping.
        assert_relative_eq!(
            pad_contacts(&p).unwrap()[0].damping,
            2.0 * c0,
            max_relative = 1e-12
        );
        p.contact.damping_mass = Some(1.6e-6);
        assert_relative_eq!(
            pad_contacts(&p).unwrap()[0].damping,
            c0,
            max_relative = 1e-12
        );
    }

    #[test]
    fn without_friction_each_pad_carries_its_static_force() {
        let mut p = Params::paper_baseline();
        p.contact.friction = 0.0;
        let eq = equilibrium(&p).unwrap();
        // k_s z / F ≈ 1e-4 again: the suspension spring takes that much of the load.
        for f in eq.contact_forces {
            assert_relative_eq!(f, 1.904e-3, max_relative = 1e-3);
        }
        assert!(eq.pitch.abs() < 1e-15 && eq.roll.abs() < 1e-15);
    }
}
