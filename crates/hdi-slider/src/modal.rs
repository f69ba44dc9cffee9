//! The linearised model with every pad in contact: stiffness, damping, and the
//! eigenfrequencies of bounce, pitch and roll (model.md §10).

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::error::SliderError;
use crate::params::Params;
use crate::statics::{friction_arms, pad_contacts};

/// Which rigid-body motion a mode is mostly made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ModeKind {
    /// Mostly z.
    Bounce,
    /// Mostly θ.
    Pitch,
    /// Mostly φ.
    Roll,
}

/// One mode of the linearised slider on its contacts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// What the mode mostly moves.
    pub kind: ModeKind,
    /// Undamped natural frequency \[Hz\].
    pub frequency: f64,
    /// Damped frequency \[Hz\] (from the eigenvalues of the full first-order system).
    pub damped_frequency: f64,
    /// Damping ratio of the mode \[-\].
    pub damping_ratio: f64,
    /// Mode shape (z \[m\], θ \[rad\], φ \[rad\]), normalised so that its largest pad
    /// displacement is 1 m.
    pub shape: Vector3<f64>,
}

/// The linearised equations M q̈ + C q̇ + K q = 0, q = (z, θ, φ), with every pad
/// contacting and its contact law linear; friction makes K and C non-symmetric.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearised {
    /// Mass matrix diag(m, I_θ, I_φ) \[kg, kg m², kg m²\].
    pub mass: Matrix3<f64>,
    /// Stiffness matrix \[SI, mixed\].
    pub stiffness: Matrix3<f64>,
    /// Damping matrix \[SI, mixed\].
    pub damping: Matrix3<f64>,
}

impl Linearised {
    /// The linearisation of the run's parameters.
    ///
    /// # Errors
    /// [`SliderError`] from the statics.
    pub fn new(params: &Params) -> Result<Self, SliderError> {
        let pads = pad_contacts(params)?;
        let s = &params.slider;
        let u = &params.suspension;
        let (ex, ey) = friction_arms(params);
        let mut k = Matrix3::from_diagonal(&Vector3::new(
            u.stiffness,
            u.pitch_stiffness,
            u.roll_stiffness,
        ));
        let mut c =
            Matrix3::from_diagonal(&Vector3::new(u.damping, u.pitch_damping, u.roll_damping));
        for (pad, pc) in s.pads.iter().zip(&pads) {
            // Pad i pushes F_c = −k g − c ġ, g = aᵀq, along b = (1, x − eμcosκ, y − eμsinκ).
            let a = Vector3::new(1.0, pad.x, pad.y);
            let b = Vector3::new(1.0, pad.x - ex, pad.y - ey);
            k += pc.stiffness * b * a.transpose();
            c += pc.damping * b * a.transpose();
        }
        let m = Matrix3::from_diagonal(&Vector3::new(s.mass, s.pitch_inertia(), s.roll_inertia()));
        Ok(Linearised {
            mass: m,
            stiffness: k,
            damping: c,
        })
    }

    /// The three modes, sorted by frequency.
    #[must_use]
    pub fn modes(&self, params: &Params) -> Vec<Mode> {
        let minv = Matrix3::from_diagonal(&Vector3::new(
            1.0 / self.mass[(0, 0)],
            1.0 / self.mass[(1, 1)],
            1.0 / self.mass[(2, 2)],
        ));
        let a = minv * self.stiffness;
        let d = minv * self.damping;
        // Full first-order system for the damped frequencies.
        let mut big = Matrix6::zeros();
        big.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&Matrix3::identity());
        big.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-a));
        big.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-d));
        let mut damped: Vec<(f64, f64)> = big
            .complex_eigenvalues()
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| (l.im, l.norm()))
            .collect();
        damped.sort_by(|x, y| x.0.total_cmp(&y.0));

        let half_length = 0.5 * params.slider.length;
        let half_width = 0.5 * params.slider.width;
        let mut omegas: Vec<f64> = a
            .complex_eigenvalues()
            .iter()
            .map(|l| l.re.max(0.0).sqrt())
            .collect();
        omegas.sort_by(f64::total_cmp);
        let mut modes: Vec<Mode> = omegas
            .iter()
            .enumerate()
            .map(|(n, &w)| {
                let shape = null_vector(a - Matrix3::identity() * (w * w));
                // Compare the motions by the pad displacement they cause.
                let weights = [
                    shape[0].abs(),
                    shape[1].abs() * half_length,
                    shape[2].abs() * half_width,
                ];
                let top = (0..3)
                    .max_by(|&i, &j| weights[i].total_cmp(&weights[j]))
                    .unwrap_or(0);
                let kind = [ModeKind::Bounce, ModeKind::Pitch, ModeKind::Roll][top];
                let scale = weights[top].max(f64::MIN_POSITIVE);
                let (wd, wn) = damped.get(n).copied().unwrap_or((w, w));
                Mode {
                    kind,
                    frequency: w / (2.0 * std::f64::consts::PI),
                    damped_frequency: wd / (2.0 * std::f64::consts::PI),
                    damping_ratio: if wn > 0.0 {
                        (1.0 - (wd / wn).powi(2)).max(0.0).sqrt()
                    } else {
                        0.0
                    },
                    shape: shape / scale,
                }
            })
            .collect();
        modes.sort_by(|x, y| x.frequency.total_cmp(&y.frequency));
        modes
    }
}

/// A unit vector in the (numerical) null space of a 3×3 matrix: its right singular
/// vector of the smallest singular value.
fn null_vector(m: Matrix3<f64>) -> Vector3<f64> {
    let svd = m.svd(false, true);
    let v_t = svd.v_t.unwrap_or_else(Matrix3::identity);
    let i = (0..3)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .unwrap_or(2);
    v_t.row(i).transpose()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn baseline_frequencies() {
        // model.md §10: bounce ≈ 141, pitch ≈ 69, roll ≈ 80 kHz undamped; damped 140.0,
        // 68.9, 79.5 kHz. Printed to three figures: 0.5 % tolerance.
        let p = Params::paper_baseline();
        let modes = Linearised::new(&p).unwrap().modes(&p);
        let find = |k| modes.iter().find(|m| m.kind == k).unwrap();
        assert_relative_eq!(find(ModeKind::Bounce).frequency, 141e3, max_relative = 5e-3);
        assert_relative_eq!(find(ModeKind::Pitch).frequency, 69e3, max_relative = 5e-3);
        assert_relative_eq!(find(ModeKind::Roll).frequency, 80e3, max_relative = 5e-3);
        assert_relative_eq!(
            find(ModeKind::Bounce).damped_frequency,
            140.0e3,
            max_relative = 5e-3
        );
        assert_relative_eq!(
            find(ModeKind::Pitch).damped_frequency,
            68.9e3,
            max_relative = 5e-3
        );
        assert_relative_eq!(
            find(ModeKind::Roll).damped_frequency,
            79.5e3,
            max_relative = 5e-3
        );
    }

    #[test]
    fn frictionless_frequencies_are_closed_form() {
        // Without friction the modes decouple: ω² = 3k/m, k Σx²/I_θ, k Σy²/I_φ (plus the
        // suspension's own springs).
        let mut p = Params::paper_baseline();
        p.contact.friction = 0.0;
        let k = crate::statics::pad_contacts(&p).unwrap()[0].stiffness;
        let s = &p.slider;
        let sx2: f64 = s.pads.iter().map(|q| q.x * q.x).sum();
        let sy2: f64 = s.pads.iter().map(|q| q.y * q.y).sum();
        let two_pi = 2.0 * std::f64::consts::PI;
        let fb = ((3.0 * k + p.suspension.stiffness) / s.mass).sqrt() / two_pi;
        let fp = ((k * sx2 + p.suspension.pitch_stiffness) / s.pitch_inertia()).sqrt() / two_pi;
        let fr = ((k * sy2 + p.suspension.roll_stiffness) / s.roll_inertia()).sqrt() / two_pi;
        let modes = Linearised::new(&p).unwrap().modes(&p);
        let find = |kind| modes.iter().find(|m| m.kind == kind).unwrap().frequency;
        // Eigenvalues of a 3×3 by a Schur decomposition: round-off only.
        assert_relative_eq!(find(ModeKind::Bounce), fb, max_relative = 1e-10);
        assert_relative_eq!(find(ModeKind::Pitch), fp, max_relative = 1e-10);
        assert_relative_eq!(find(ModeKind::Roll), fr, max_relative = 1e-10);
    }
}
