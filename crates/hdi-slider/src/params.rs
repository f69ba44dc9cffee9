//! Every parameter of one simulation run, grouped as the paper's §II–V group them.
//!
//! Each group is a plain struct with public fields and a `Default` that is its part of
//! the baseline of model.md §10 ([`Params::paper_baseline`]), so struct-update syntax
//! changes a few fields and keeps the rest:
//!
//! ```
//! use hdi_slider::{Params, SliderParams};
//! let p = Params {
//!     slider: SliderParams { mass: 0.5e-6, ..SliderParams::default() },
//!     ..Params::default()
//! };
//! assert_eq!(p.slider.length, Params::paper_baseline().slider.length);
//! ```
//!
//! [`Params::validate`] checks every field once, naming the first bad one. Fields are
//! SI; each field's doc says its symbol, unit, baseline value (with its source) and
//! valid range. These docs are also the comments that `hdi params` prints above each
//! key of a config file (the `config` feature reads them at run time), so they are
//! written for both readers: one text, which cannot drift from the code's values (a
//! test reads each "Baseline" figure back against [`Params::paper_baseline`]).

use std::path::PathBuf;

pub use hdi_forces::{RuptureCriterion, Tilt};
pub use hdi_ode::Locator;
pub use hdi_surface::{Acf, Interpolation};

use crate::error::SliderError;

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<(), SliderError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SliderError::invalid(field, value, "a finite value > 0"))
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<(), SliderError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(SliderError::invalid(field, value, "a finite value >= 0"))
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<(), SliderError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SliderError::invalid(field, value, "a finite value"))
    }
}

/// One pad's position in the slider's body frame (model.md §2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Pad {
    /// Pad position x_i along the slider, toward the leading edge, from the CG \[m\].
    pub x: f64,
    /// Pad position y_i across the slider, from the CG \[m\].
    pub y: f64,
}

/// The slider body: mass, size, inertias, pads (paper §II, model.md §2–3).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct SliderParams {
    /// Slider mass m \[kg\]. Baseline 1.6 mg (AlTiC 1.25 × 1.0 × 0.3 mm, chosen); study
    /// range 0.5–3 mg; valid: > 0, and heavy enough that the step policy resolves the
    /// slider's fastest motion on its pads: the period 2π/ω of each of bounce, pitch
    /// and roll (ω² = k/m from the pads' contact stiffness, and likewise the damping
    /// rate c/m) spans at least 20 steps of `solver.step_contact` in contact, of
    /// `solver.step_jumping` on stretched bridges and of `solver.step_flying` on the
    /// suspension alone (at baseline, m ≥ 9.5e-13 kg, which the gimbal's roll damping
    /// sets under `solver.step_flying`).
    pub mass: f64,
    /// Slider length a \[m\]. Baseline 1.25 mm (chosen); valid: > 0 and long enough to
    /// hold the pads, a ≥ 2 max |x_i|.
    pub length: f64,
    /// Slider width c \[m\]. Baseline 1.0 mm (chosen); valid: > 0 and wide enough to
    /// hold the pads, c ≥ 2 max |y_i|.
    pub width: f64,
    /// Pitch moment of inertia I_θ \[kg m²\]. Unset (`None`) = m a²/3, the paper's form
    /// with its units fixed (model.md §3); valid: > 0, finite, and the pitch mode
    /// resolved as for `slider.mass`.
    pub inertia_pitch: Option<f64>,
    /// Roll moment of inertia I_φ \[kg m²\]. Unset (`None`) = m c²/3 (model.md §3);
    /// valid: > 0, finite, and the roll mode resolved as for `slider.mass`.
    pub inertia_roll: Option<f64>,
    /// Depth e of the pad bottoms below the CG \[m\]: the lever arm of friction.
    /// Baseline 0.152 mm (chosen); valid: 0 to the slider's length (a slider is thinner
    /// than it is long).
    pub pad_depth: f64,
    /// The three pads (x_i toward the leading edge, y_i across, from the CG) \[m\]: pad 1
    /// is the trailing pad (the head), pads 2 and 3 lead. Baseline (−0.50, 0),
    /// (+0.25, ±0.40) mm (chosen; centroid under the load). Valid: finite, on the
    /// slider (|x_i| ≤ a/2, |y_i| ≤ c/2), not collinear. One coordinate of a config:
    /// `slider.pads[0].x` (pad 1 is element 0).
    pub pads: [Pad; 3],
}

impl Default for SliderParams {
    /// The baseline slider (model.md §10).
    fn default() -> Self {
        SliderParams {
            mass: 1.6e-6,
            length: 1.25e-3,
            width: 1.0e-3,
            inertia_pitch: None,
            inertia_roll: None,
            pad_depth: 0.152e-3,
            pads: [
                Pad {
                    x: -0.50e-3,
                    y: 0.0,
                },
                Pad {
                    x: 0.25e-3,
                    y: 0.40e-3,
                },
                Pad {
                    x: 0.25e-3,
                    y: -0.40e-3,
                },
            ],
        }
    }
}

impl SliderParams {
    /// Pitch inertia I_θ \[kg m²\] in force: the explicit value, or m a²/3.
    #[must_use]
    pub fn pitch_inertia(&self) -> f64 {
        self.inertia_pitch
            .unwrap_or(self.mass * self.length * self.length / 3.0)
    }

    /// Roll inertia I_φ \[kg m²\] in force: the explicit value, or m c²/3.
    #[must_use]
    pub fn roll_inertia(&self) -> f64 {
        self.inertia_roll
            .unwrap_or(self.mass * self.width * self.width / 3.0)
    }
}

/// The suspension: preload and the gimbal's springs and dampers (paper eqs. 1–3).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct SuspensionParams {
    /// Suspension load F \[N\], a constant preload toward the disk. Baseline 1 mN
    /// (paper); study range 0.5–2 mN; valid: > 0, with the pads' Hertz contacts small
    /// (a_H ≤ R/10, where the Hertz law holds) and resolved by `solver.step_contact`
    /// (see `slider.mass`).
    pub load: f64,
    /// Vertical stiffness k_s \[N/m\]. Baseline 20 N/m (chosen); valid: >= 0, with the
    /// suspended slider's bounce resolved by `solver.step_flying` (see `slider.mass`).
    pub stiffness: f64,
    /// Vertical damping c_s \[N s/m\]. Baseline 1e-4 N s/m (chosen); valid: >= 0, its
    /// rate c_s/m resolved as `suspension.stiffness`.
    pub damping: f64,
    /// Pitch stiffness k_θ \[N m/rad\]. Baseline 5e-5 N m/rad (chosen); valid: >= 0,
    /// resolved as `suspension.stiffness`.
    pub pitch_stiffness: f64,
    /// Pitch damping c_θ \[N m s/rad\]. Baseline 1e-10 N m s/rad (chosen); valid: >= 0,
    /// resolved as `suspension.stiffness`.
    pub pitch_damping: f64,
    /// Roll stiffness k_φ \[N m/rad\]. Baseline 5e-5 N m/rad (chosen); valid: >= 0,
    /// resolved as `suspension.stiffness`.
    pub roll_stiffness: f64,
    /// Roll damping c_φ \[N m s/rad\]. Baseline 1e-10 N m s/rad (chosen); valid: >= 0,
    /// resolved as `suspension.stiffness`.
    pub roll_damping: f64,
}

impl Default for SuspensionParams {
    /// The baseline suspension (model.md §10).
    fn default() -> Self {
        SuspensionParams {
            load: 1.0e-3,
            stiffness: 20.0,
            damping: 1.0e-4,
            pitch_stiffness: 5.0e-5,
            pitch_damping: 1.0e-10,
            roll_stiffness: 5.0e-5,
            roll_damping: 1.0e-10,
        }
    }
}

/// The lubricant film and its meniscus (paper §III, model.md §5–6).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct LubricantParams {
    /// Surface energy γ \[J/m²\]. Baseline 25 mJ/m² (paper); study range 10–50 mJ/m²;
    /// valid: >= 0 (the meniscus force 2πRγ(1 + cos θ_c) adds to each pad's static
    /// load: see `suspension.load`).
    pub surface_energy: f64,
    /// Film thickness h \[m\]. Baseline 2 nm (chosen); study range 1–4 nm; valid: > 0
    /// and a thin film under the pad, h ≤ R/200 (so that φ₀ = √(2h/R) ≤ 0.1 rad, the
    /// small filling angles of the bridge law, model.md §6), with a stretched bridge's
    /// stiffness 2F_m/(R φ₀²) resolved by `solver.step_jumping` (see `slider.mass`).
    pub thickness: f64,
    /// Contact angle θ_c \[rad\]. Baseline 0 rad (derived); valid: \[0, π), where the
    /// rupture criterion gives a bridge that breaks within R of the film (the neck
    /// never closes at θ_c = π/2: use `lubricant.rupture = "lian"` there).
    pub contact_angle: f64,
    /// Filling angle φ₀ of the bridge at d = 0 \[rad\]. Unset (`None`) = √(2h/R)
    /// (model.md §6); valid: (0, 0.1\], the small angles of the bridge law, with the
    /// bridge's stiffness resolved as for `lubricant.thickness`.
    pub filling_angle: Option<f64>,
    /// Rupture criterion of a stretched bridge: "neck" (the toroidal meniscus's neck
    /// radius vanishes, the paper's) or "lian" (Lian et al. 1993,
    /// S_c = (1 + θ_c/2) V^{1/3}). Baseline: neck.
    pub rupture: RuptureCriterion,
    /// Bridge tilt ξ: "vertical" (ξ = 0; the paper gives no value) or "convected_foot"
    /// (the bridge's foot is carried along by the disk, tan ξ = √(V² + U²)(t − t₀)/d).
    /// Baseline: vertical.
    pub tilt: Tilt,
}

impl Default for LubricantParams {
    /// The baseline lubricant (model.md §10).
    fn default() -> Self {
        LubricantParams {
            surface_energy: 25.0e-3,
            thickness: 2.0e-9,
            contact_angle: 0.0,
            filling_angle: None,
            rupture: RuptureCriterion::Neck,
            tilt: Tilt::Vertical,
        }
    }
}

/// The law of the contact force between a pad and the disk (model.md §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum ContactModel {
    /// The paper's eq. (7): F_c = k_d δ + c_d δ̇, k_d held at its static value (default).
    #[default]
    Linear,
    /// Hunt–Crossley: damping that vanishes with the indentation.
    HuntCrossley,
}

/// The pad–disk contact: pad radius, materials, damping, friction (paper §III–IV).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct ContactParams {
    /// Pad radius of curvature R \[m\]. Baseline 5 mm (derived from the paper's k_d);
    /// valid: > 0, with R ≥ 200 h (see `lubricant.thickness`), the Hertz contact small
    /// (see `suspension.load`) and the disk's curvature below the pad's (see
    /// `surface.rms`).
    pub pad_radius: f64,
    /// Young's modulus of the slider E_s \[Pa\]. Baseline 385 GPa (AlTiC, paper);
    /// valid: > 0, with the Hertz contact small and resolved (see `suspension.load`).
    pub slider_modulus: f64,
    /// Poisson's ratio of the slider ν_s \[-\]. Baseline 0.3 (paper); valid: (−1, 0.5\].
    pub slider_poisson: f64,
    /// Young's modulus of the disk E_d \[Pa\]. Baseline 70.4 GPa (glass, paper);
    /// valid: > 0, as `contact.slider_modulus`.
    pub disk_modulus: f64,
    /// Poisson's ratio of the disk ν_d \[-\]. Baseline 0.3 (paper); valid: (−1, 0.5\].
    pub disk_poisson: f64,
    /// Contact damping ratio ζ \[-\]; c_d = 2ζ√(k_d m_c/3) (model.md §7). Baseline 0.1
    /// (chosen); study range 0.01–0.5; valid: >= 0, with the damping rate c_d/m in
    /// contact resolved by `solver.step_contact` (see `slider.mass`).
    pub damping_ratio: f64,
    /// Mass m_c \[kg\] that the damping ratio refers to in c_d = 2ζ√(k_d m_c/3). Unset
    /// (`None`) = the slider's mass (model.md §7), so that c_d grows as √m; set it to
    /// hold c_d fixed while the mass varies (`docs/reproduction.md`); valid: > 0, with
    /// the damping resolved as for `contact.damping_ratio`.
    pub damping_mass: Option<f64>,
    /// Friction coefficient μ \[-\]. Baseline 0.3 (chosen); valid: 0 to 1 (lubricated
    /// head–disk contacts measure 0.1–0.6; past 1 Coulomb friction is not a model of a
    /// sliding contact).
    pub friction: f64,
    /// Contact force law: "linear" (the paper's eq. (7), F_c = k_d δ + c_d dδ/dt, k_d
    /// held at its static value) or "hunt_crossley" (damping that vanishes with the
    /// indentation). Baseline: linear.
    pub law: ContactModel,
}

impl Default for ContactParams {
    /// The baseline contact (model.md §10).
    fn default() -> Self {
        ContactParams {
            pad_radius: 5.0e-3,
            slider_modulus: 385.0e9,
            slider_poisson: 0.3,
            disk_modulus: 70.4e9,
            disk_poisson: 0.3,
            damping_ratio: 0.1,
            damping_mass: None,
            friction: 0.3,
            law: ContactModel::Linear,
        }
    }
}

/// The disk's motion under the slider (model.md §1).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct DiskParams {
    /// Disk velocity V \[m/s\] along −x under the slider. Baseline 10 m/s (chosen);
    /// study range 5–31 m/s; valid: > 0 and at most 100 m/s (the rim of a 3.5-inch
    /// platter at 15,000 rpm moves at about 75 m/s).
    pub velocity: f64,
    /// Seek speed U \[m/s\] across the slider. Baseline 0 m/s (chosen); valid: −100 to
    /// 100 m/s, as `disk.velocity`.
    pub seek_speed: f64,
}

impl Default for DiskParams {
    /// The baseline disk motion (model.md §10).
    fn default() -> Self {
        DiskParams {
            velocity: 10.0,
            seek_speed: 0.0,
        }
    }
}

/// The kind of disk surface (model.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum SurfaceKind {
    /// Gaussian random undulation by the moving-average method (default).
    #[default]
    Random,
    /// Analytic sinusoid s = A sin(2π X/Λ) (+ an optional Y wave).
    Sinusoidal,
    /// A flat disk.
    Flat,
    /// A height grid read from a NumPy `.npy` file of shape (n_y, n_x).
    File,
}

impl SurfaceKind {
    /// The config name of the kind: `random`, `sinusoidal`, `flat`, `file`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            SurfaceKind::Random => "random",
            SurfaceKind::Sinusoidal => "sinusoidal",
            SurfaceKind::Flat => "flat",
            SurfaceKind::File => "file",
        }
    }
}

/// The disk surface under the pads (paper §VI, model.md §4). One flat struct for every
/// kind, so that a config file or `--set surface.rms=…` reaches every field; fields
/// that a kind does not use are ignored by it, but must still be in their own range.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct SurfaceParams {
    /// Kind of surface: "random" (Gaussian, moving average), "sinusoidal"
    /// (s = A sin(2π X/Λ), + an optional Y wave), "flat", or "file" (a `.npy` height
    /// grid at `surface.path`). Baseline: random.
    pub kind: SurfaceKind,
    /// rms σ of a random surface \[m\]. Baseline 1 nm (paper's range 0.25–2 nm);
    /// valid: > 0, at most λ²/R and λ/100 (λ = λ* Δx): a disk whose curvature on the
    /// scale of its correlation length, σ/λ², passes the pad's 1/R, or whose slopes
    /// σ/λ pass 1 %, touches the pad away from the point under its bottom, where the
    /// model puts the contact (baseline: 80 nm).
    pub rms: f64,
    /// Nondimensional correlation length λ* = λ/Δx \[-\] of a random surface. Baseline
    /// 10 (paper; examples 4, 10, 80); valid: >= 1 (a correlation length shorter than a
    /// cell is not resolved by the grid), with a grid of at least 8λ each way.
    pub lambda_star: f64,
    /// Autocorrelation shape of a random surface: "exponential",
    /// C(r) = σ² exp(−2.3 r/λ), or "gaussian", C(r) = σ² exp(−2.3 (r/λ)²). Baseline:
    /// exponential.
    pub acf: Acf,
    /// Seed of a random surface (ChaCha8) \[-\]. Baseline 1; valid: an integer 0 to
    /// 2^64 − 1. TOML integers stop at 2^63 − 1: write a larger seed as a string of its
    /// digits, `seed = "18446744073709551615"`, as `hdi params` prints it.
    #[cfg_attr(feature = "serde", serde(deserialize_with = "seed::deserialize"))]
    pub seed: u64,
    /// Amplitude A of a sinusoidal surface \[m\]. Baseline 1 nm; valid: >= 0, at most
    /// Λ²/(4π² R) and Λ/(200π), as `surface.rms` (curvature and 1 % slope).
    pub amplitude: f64,
    /// Wavelength Λ of a sinusoidal surface along X \[m\]. Baseline 100 µm; valid: > 0.
    pub wavelength: f64,
    /// Amplitude of an optional sinusoid along Y \[m\]. Baseline 0 m; valid: >= 0,
    /// bounded as `surface.amplitude`.
    pub amplitude_y: f64,
    /// Wavelength of the optional sinusoid along Y \[m\]. Baseline 100 µm; valid: > 0.
    pub wavelength_y: f64,
    /// Path of a `.npy` height grid, shape (n_y, n_x), heights in m, as `hdi surface`
    /// writes it (kind "file"; spacing from `surface.dx`, `surface.dy`). Unset
    /// (`None`): none. Valid: a grid of at least 4 × 4 nodes, heights within ±1 mm
    /// (where the gap's round-off stays below 1e-18 m) and slopes between nodes of at
    /// most 1 (a 45° flank: the gap is measured vertically, and a steeper disk is a
    /// wall, not a surface a pad slides on).
    pub path: Option<PathBuf>,
    /// Grid spacing Δx \[m\]. Baseline 2 µm (paper); valid: > 0.
    pub dx: f64,
    /// Grid spacing Δy \[m\]. Baseline 2 µm (paper); valid: > 0.
    pub dy: f64,
    /// Grid columns n_x along X \[-\]. Unset (`None`) = sized from the run (model.md
    /// §9); valid: >= 4 (the 4 × 4 stencil of the bicubic interpolant), and a random
    /// surface's at least 8λ long; at most 2^28 nodes in all.
    pub nx: Option<usize>,
    /// Grid rows n_y along Y \[-\]. Unset (`None`) = sized from the run (model.md §9);
    /// valid: as `surface.nx`.
    pub ny: Option<usize>,
    /// Interpolation between grid nodes: "catmull_rom" (bicubic, C¹) or "bilinear"
    /// (C⁰, for comparison only). Baseline: catmull_rom.
    pub interpolation: Interpolation,
}

impl Default for SurfaceParams {
    /// The baseline disk surface (model.md §10).
    fn default() -> Self {
        SurfaceParams {
            kind: SurfaceKind::Random,
            rms: 1.0e-9,
            lambda_star: 10.0,
            acf: Acf::Exponential,
            seed: 1,
            amplitude: 1.0e-9,
            wavelength: 100.0e-6,
            amplitude_y: 0.0,
            wavelength_y: 100.0e-6,
            path: None,
            dx: 2.0e-6,
            dy: 2.0e-6,
            nx: None,
            ny: None,
            interpolation: Interpolation::CatmullRom,
        }
    }
}

/// How the integrator chooses its step (paper §V; model.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Policy {
    /// The paper's fixed steps by regime: the reference (default).
    #[default]
    Paper,
    /// Error-controlled steps by step doubling, within the tolerances of [`SolverParams`].
    Adaptive,
}

/// Where the run starts (model.md §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Start {
    /// The paper's: level slider at rest, the pad over the highest disk point exactly on
    /// the disk (default).
    #[default]
    Paper,
    /// Every pad on the local disk at its static indentation, at rest.
    Plane,
}

/// Integration and output (paper §V, model.md §8–9).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "config", derive(documented::DocumentedFields))]
pub struct SolverParams {
    /// Simulated duration T \[s\]. Baseline 0.8 ms; valid: > 0, within the budgets
    /// `solver.max_steps` and `solver.max_samples`.
    pub duration: f64,
    /// Settling time \[s\]: statistics are taken over (settle_time, duration\].
    /// Baseline 0.3 ms (model.md §9); valid: \[0, duration).
    pub settle_time: f64,
    /// Output interval of the trajectory \[s\]. Baseline 10 ns; valid: > 0, with
    /// T/interval + 1 samples within `solver.max_samples`.
    pub output_interval: f64,
    /// Step policy: "paper" (the paper's fixed steps by regime, the reference) or
    /// "adaptive" (error-controlled steps by step doubling, within `rtol` and the
    /// `atol_*` below). Baseline: paper.
    pub policy: Policy,
    /// Paper policy: step while every pad flies or dives \[s\]. Baseline 1e-9 s (paper
    /// §V); valid: > 0, resolving the suspended slider (see `slider.mass`).
    pub step_flying: f64,
    /// Paper policy: step while any pad is in contact \[s\]; the adaptive policy's first
    /// step. Baseline 1e-10 s (paper §V); valid: > 0, resolving the contact (see
    /// `slider.mass`).
    pub step_contact: f64,
    /// Paper policy: step while any pad is jumping \[s\]. Baseline 2e-12 s (paper §V);
    /// valid: > 0, resolving a stretched bridge (see `lubricant.thickness`); the paper
    /// policy's T over its smallest step is held to `solver.max_steps`.
    pub step_jumping: f64,
    /// Adaptive policy: relative tolerance of the local error \[-\]. Baseline 1e-11
    /// (tight enough to follow the paper's fixed steps through chaotic bouncing:
    /// `docs/performance.md`); valid: \[1e-14, 1) (tighter, the round-off of a step,
    /// some 100 ε, passes the tolerance and the step collapses).
    pub rtol: f64,
    /// Adaptive policy: absolute tolerance of z \[m\] (and of the pad heights that θ
    /// and φ move, scaled by the slider's half length and width). Baseline 1e-18 m (a
    /// billionth of a nm, to go with `rtol` on nm-scale heights); valid: 1e-24 m (the
    /// round-off of nm-scale heights) to 1e-9 m (looser, the gaps of nm are not
    /// followed).
    pub atol_position: f64,
    /// Adaptive policy: absolute tolerance of dz/dt \[m/s\] (scaled like
    /// `atol_position` for the rates of θ and φ). Baseline 1e-12 m/s; valid: 1e-20 m/s
    /// (round-off) to 1e-3 m/s (the rates the disk drives, V σ/λ ≈ 5e-4 m/s at
    /// baseline).
    pub atol_velocity: f64,
    /// Adaptive policy: largest step \[s\]. Baseline 1e-7 s; valid: > 0, with T over it
    /// (and, landing on cells, T V/Δx) within `solver.max_steps`.
    pub max_step: f64,
    /// Adaptive policy: land steps on the grid's cell edges under each pad, where the
    /// interpolant's second derivative jumps (`docs/performance.md`). Baseline: true.
    pub land_on_cells: bool,
    /// Event time tolerance, relative to the current step \[-\]. Baseline 1e-6
    /// (model.md §8); valid: \[1e-12, 0.5) (tighter than the round-off of a step's time
    /// fraction, the locator cannot reach it).
    pub event_tolerance: f64,
    /// Event locator: "illinois" (regula falsi on re-integrated steps) or "bisection"
    /// (halving the step, the paper's). Baseline: illinois.
    pub locator: Locator,
    /// Chattering guard: most events allowed inside `chatter_window` \[-\]. Baseline
    /// 200; valid: 1 to 1000000 (the guard keeps the time of each of the last ones).
    pub chatter_max_events: usize,
    /// Chattering guard window \[s\]. Baseline 1 ns (model.md §8); valid: > 0.
    pub chatter_window: f64,
    /// Initial condition: "paper" (level slider at rest, the pad over the highest disk
    /// point exactly on the disk) or "plane" (every pad on the local disk at its static
    /// indentation, at rest). Baseline: paper.
    pub start: Start,
    /// Budget of integration steps \[-\]: a run whose duration over its smallest step
    /// (the paper policy's finest, the adaptive policy's largest, or its cell crossings)
    /// passes it is refused before it starts, and a run that reaches it stops. Baseline
    /// 1000000000 (about 20 min of the paper policy; the baseline's worst case,
    /// 0.8 ms / 2e-12 s, is 4e8); valid: >= 1. Raise it to run longer.
    #[cfg_attr(feature = "serde", serde(default = "default_max_steps"))]
    pub max_steps: u64,
    /// Budget of trajectory samples \[-\]: T/`output_interval` + 1 must not pass it.
    /// Baseline 1000000 (12 times the baseline's 80001; about 170 MB in memory and
    /// 350 MB of trajectory.csv); valid: >= 1. Raise it for a finer or longer record.
    #[cfg_attr(feature = "serde", serde(default = "default_max_samples"))]
    pub max_samples: u64,
}

/// [`SolverParams::max_steps`] of the baseline.
pub const DEFAULT_MAX_STEPS: u64 = 1_000_000_000;

/// [`SolverParams::max_samples`] of the baseline.
pub const DEFAULT_MAX_SAMPLES: u64 = 1_000_000;

#[cfg(feature = "serde")]
fn default_max_steps() -> u64 {
    DEFAULT_MAX_STEPS
}

#[cfg(feature = "serde")]
fn default_max_samples() -> u64 {
    DEFAULT_MAX_SAMPLES
}

impl Default for SolverParams {
    /// The baseline integration and output (model.md §8–10).
    fn default() -> Self {
        SolverParams {
            duration: 0.8e-3,
            settle_time: 0.3e-3,
            output_interval: 10.0e-9,
            policy: Policy::Paper,
            step_flying: 1.0e-9,
            step_contact: 1.0e-10,
            step_jumping: 2.0e-12,
            rtol: 1.0e-11,
            atol_position: 1.0e-18,
            atol_velocity: 1.0e-12,
            max_step: 1.0e-7,
            land_on_cells: true,
            event_tolerance: 1.0e-6,
            locator: Locator::Illinois,
            chatter_max_events: 200,
            chatter_window: 1.0e-9,
            start: Start::Paper,
            max_steps: DEFAULT_MAX_STEPS,
            max_samples: DEFAULT_MAX_SAMPLES,
        }
    }
}

/// Everything one run needs (model.md §10). `Default` is the baseline.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Params {
    /// The slider body.
    pub slider: SliderParams,
    /// The suspension.
    pub suspension: SuspensionParams,
    /// The lubricant and its meniscus.
    pub lubricant: LubricantParams,
    /// The pad–disk contact.
    pub contact: ContactParams,
    /// The disk's motion.
    pub disk: DiskParams,
    /// The disk surface.
    pub surface: SurfaceParams,
    /// Integration and output.
    pub solver: SolverParams,
}

impl Params {
    /// The baseline of model.md §10: the paper's values where it prints them, the rest
    /// chosen for a c. 2000 pico-size tripad slider. The same as `Params::default()`,
    /// group by group.
    #[must_use]
    pub fn paper_baseline() -> Self {
        Params::default()
    }

    /// A named calibration beside the baseline (issue 8; `docs/reproduction.md` gives
    /// the evidence): a 0.1 mg slider (inertias m a²/3, m c²/3 follow), a contact
    /// damping ratio of 0.05 and a friction coefficient of 0.1; every other value is
    /// the baseline's, and the baseline is not changed by it.
    ///
    /// - With the baseline's 1.6 mg the pads' contact modes (69–141 kHz) sit far below
    ///   the rate at which disk features pass under a pad (V/λ = 500 kHz at λ* = 10
    ///   and 10 m/s): the slider filters the undulation, and z1max falls with V and m,
    ///   against the paper. The 0.1 mg slider has its contact modes at 280–560 kHz,
    ///   where a pad follows the disk and is launched off its crests, and z1max grows
    ///   with σ and V and falls with λ*, as the paper's.
    /// - With μ = 0.3 the friction moment about the leading pads, e μ (F + 2F_m),
    ///   exceeds the load's restoring moment F x₂ once γ > 35.7 mJ/m² (F = 1 mN): a
    ///   lifted trailing pad is then pitched further up until the gimbal holds it,
    ///   microns off the disk, and z1max grows with γ. With μ = 0.1 that threshold is
    ///   123 mJ/m², past the study's range, and z1max falls with γ, as the paper's.
    #[must_use]
    pub fn paper_calibrated() -> Self {
        let mut p = Self::paper_baseline();
        p.slider.mass = 0.1e-6;
        p.contact.damping_ratio = 0.05;
        p.contact.friction = 0.1;
        p
    }

    /// The parameter set found by the calibration search of issue 18 (`hdi calibrate
    /// --config studies/calibrate.toml`; the ranges are model.md §8's, the record and
    /// its Table I in `docs/reproduction.md`), rounded to three digits: the best of 48
    /// candidates, 16 of 16 signs as the paper's on the search's 256-run design. Every
    /// value not listed is the baseline's.
    ///
    /// - A 0.0841 mg slider (the centre of its Table I mass range) 1.10 mm long (the
    ///   pitch inertia m a²/3 follows), the trailing pad at x = −0.375 mm and the
    ///   leading pads at x = +0.337 mm, 0.212 mm below the centre of mass.
    /// - Contact damping ratio 0.0184 referred to a fixed 0.386 mg (c_d does not grow
    ///   with each run's mass: the reading of the paper's mass trend in
    ///   `docs/reproduction.md`), friction coefficient 0.366.
    /// - Suspension 35.2 N/m and 1.68e-5 N m/rad.
    #[must_use]
    pub fn paper_fitted() -> Self {
        let mut p = Self::paper_baseline();
        p.slider.mass = 8.41e-8;
        p.slider.length = 1.10e-3;
        p.slider.pad_depth = 2.12e-4;
        p.slider.pads[0].x = -3.75e-4;
        p.slider.pads[1].x = 3.37e-4;
        p.slider.pads[2].x = 3.37e-4;
        p.contact.damping_ratio = 0.0184;
        p.contact.damping_mass = Some(3.86e-7);
        p.contact.friction = 0.366;
        p.suspension.stiffness = 35.2;
        p.suspension.pitch_stiffness = 1.68e-5;
        p
    }

    /// The best candidate of the calibration search that cannot tip (`hdi calibrate
    /// --config studies/calibrate-no-tip.toml`, candidate s1-c11; its record and its
    /// Table I in `docs/reproduction.md`), as found, not rounded, so that
    /// `studies/table1-no-tip.toml` is this set over the Table I design: 16 of 16 signs
    /// over its 1024 runs and no run tipping. Every value not listed is the baseline's.
    ///
    /// - A 0.152 mg slider 1.11 mm long, the trailing pad at x = −0.295 mm and the
    ///   leading pads at x = +0.437 mm, 0.0884 mm below the centre of mass.
    /// - Contact damping ratio 0.0184 referred to a fixed 0.188 mg, friction coefficient
    ///   0.068: the friction moment about the leading pads, μ e (F + 2F_m), stays below
    ///   the load's restoring moment F x₂ for every γ of the study (μ e / x₂ = 0.014).
    /// - Suspension 12.5 N/m and 3.12e-5 N m/rad.
    #[must_use]
    pub fn paper_no_tip() -> Self {
        let mut p = Self::paper_baseline();
        p.slider.mass = 1.524864155179626e-7;
        p.slider.length = 1.1088668772279192e-3;
        p.slider.pad_depth = 8.843904477702406e-5;
        p.slider.pads[0].x = -2.945015484212926e-4;
        p.slider.pads[1].x = 4.3710825565861707e-4;
        p.slider.pads[2].x = 4.3710825565861707e-4;
        p.contact.damping_ratio = 1.840608987621756e-2;
        p.contact.damping_mass = Some(1.8797104498673715e-7);
        p.contact.friction = 6.802538128647738e-2;
        p.suspension.stiffness = 12.537757867223396;
        p.suspension.pitch_stiffness = 3.1231094476639477e-5;
        p
    }

    /// The names of the named parameter sets, as the command line's `--preset` and the
    /// Python package take them: the baseline and the three calibrations.
    pub const PRESETS: [&'static str; 4] = ["baseline", "calibrated", "fitted", "no-tip"];

    /// The named parameter set `name` (one of [`PRESETS`](Self::PRESETS)), if it is one.
    ///
    /// ```
    /// use hdi_slider::Params;
    /// assert_eq!(Params::preset("fitted"), Some(Params::paper_fitted()));
    /// assert!(Params::PRESETS.iter().all(|n| Params::preset(n).is_some()));
    /// assert_eq!(Params::preset("tuned"), None);
    /// ```
    #[must_use]
    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "baseline" => Some(Self::paper_baseline()),
            "calibrated" => Some(Self::paper_calibrated()),
            "fitted" => Some(Self::paper_fitted()),
            "no-tip" => Some(Self::paper_no_tip()),
            _ => None,
        }
    }

    /// Checks every field once, then the ranges that tie fields together (the model's
    /// physical limits, `crate::limits`) and the run's budgets of steps and samples;
    /// the error names the first bad field, its value and the valid range.
    ///
    /// # Errors
    /// [`SliderError::InvalidParameter`] for a value out of range,
    /// [`SliderError::Geometry`] for collinear pads, [`SliderError::MissingField`] for a
    /// file surface without a path, and [`SliderError::Conflict`] for values that do not
    /// go together (a random disk past the node cap among them) or a run past its
    /// budget.
    pub fn validate(&self) -> Result<(), SliderError> {
        self.validate_fields()?;
        crate::limits::check(self)?;
        crate::budget::check_work(self)
    }

    /// The checks of one field at a time (and the pads' layout).
    fn validate_fields(&self) -> Result<(), SliderError> {
        let s = &self.slider;
        positive("slider.mass", s.mass)?;
        positive("slider.length", s.length)?;
        positive("slider.width", s.width)?;
        if let Some(i) = s.inertia_pitch {
            positive("slider.inertia_pitch", i)?;
        }
        if let Some(i) = s.inertia_roll {
            positive("slider.inertia_roll", i)?;
        }
        if !(s.pad_depth.is_finite() && s.pad_depth >= 0.0 && s.pad_depth <= s.length) {
            return Err(SliderError::invalid(
                "slider.pad_depth",
                s.pad_depth,
                format!(
                    "0 to slider.length = {} m",
                    crate::error::format_float(s.length)
                ),
            ));
        }
        for (k, p) in s.pads.iter().enumerate() {
            let (fx, fy) = PAD_KEYS[k];
            finite(fx, p.x)?;
            finite(fy, p.y)?;
        }
        let [p1, p2, p3] = s.pads;
        let area2 = (p2.x - p1.x) * (p3.y - p1.y) - (p3.x - p1.x) * (p2.y - p1.y);
        // Against the pads' own spread (the squared sides of their triangle), so that
        // the test does not depend on the slider's size.
        let side2 = |a: Pad, b: Pad| (a.x - b.x).powi(2) + (a.y - b.y).powi(2);
        let scale = side2(p1, p2) + side2(p2, p3) + side2(p3, p1);
        if area2.abs() <= 1e-9 * scale || area2.is_nan() {
            return Err(SliderError::Geometry {
                reason: "the three pads are collinear: the tripod cannot carry a moment",
            });
        }

        let u = &self.suspension;
        positive("suspension.load", u.load)?;
        non_negative("suspension.stiffness", u.stiffness)?;
        non_negative("suspension.damping", u.damping)?;
        non_negative("suspension.pitch_stiffness", u.pitch_stiffness)?;
        non_negative("suspension.pitch_damping", u.pitch_damping)?;
        non_negative("suspension.roll_stiffness", u.roll_stiffness)?;
        non_negative("suspension.roll_damping", u.roll_damping)?;

        let l = &self.lubricant;
        non_negative("lubricant.surface_energy", l.surface_energy)?;
        positive("lubricant.thickness", l.thickness)?;
        if !(l.contact_angle.is_finite()
            && l.contact_angle >= 0.0
            && l.contact_angle < std::f64::consts::PI)
        {
            return Err(SliderError::invalid(
                "lubricant.contact_angle",
                l.contact_angle,
                "[0, π) rad",
            ));
        }
        if let Some(f) = l.filling_angle
            && !(f.is_finite() && f > 0.0 && f <= crate::limits::MAX_FILLING_ANGLE)
        {
            return Err(SliderError::invalid(
                "lubricant.filling_angle",
                f,
                "(0, 0.1] rad, the small angles of the bridge law",
            ));
        }

        let c = &self.contact;
        positive("contact.pad_radius", c.pad_radius)?;
        positive("contact.slider_modulus", c.slider_modulus)?;
        positive("contact.disk_modulus", c.disk_modulus)?;
        for (field, nu) in [
            ("contact.slider_poisson", c.slider_poisson),
            ("contact.disk_poisson", c.disk_poisson),
        ] {
            if !(nu.is_finite() && nu > -1.0 && nu <= 0.5) {
                return Err(SliderError::invalid(field, nu, "(-1, 0.5]"));
            }
        }
        non_negative("contact.damping_ratio", c.damping_ratio)?;
        if let Some(m) = c.damping_mass {
            positive("contact.damping_mass", m)?;
        }
        within(
            "contact.friction",
            c.friction,
            0.0,
            crate::limits::MAX_FRICTION,
        )?;

        let max_speed = crate::limits::MAX_SPEED;
        if !(self.disk.velocity > 0.0 && self.disk.velocity <= max_speed) {
            return Err(SliderError::invalid(
                "disk.velocity",
                self.disk.velocity,
                "> 0 and at most 100 m/s",
            ));
        }
        within(
            "disk.seek_speed",
            self.disk.seek_speed,
            -max_speed,
            max_speed,
        )?;

        let f = &self.surface;
        positive("surface.dx", f.dx)?;
        positive("surface.dy", f.dy)?;
        // Each field's own range whatever the kind (a value out of range is refused,
        // not kept unused); the limits that tie them to the pad, for the kind in use
        // (`crate::limits`).
        positive("surface.rms", f.rms)?;
        if !(f.lambda_star.is_finite() && f.lambda_star >= 1.0) {
            return Err(SliderError::invalid(
                "surface.lambda_star",
                f.lambda_star,
                "a finite value >= 1 (a correlation length of at least one cell)",
            ));
        }
        non_negative("surface.amplitude", f.amplitude)?;
        positive("surface.wavelength", f.wavelength)?;
        non_negative("surface.amplitude_y", f.amplitude_y)?;
        positive("surface.wavelength_y", f.wavelength_y)?;
        if f.kind == SurfaceKind::File && f.path.is_none() {
            return Err(SliderError::MissingField {
                field: "surface.path",
                reason: "surface.kind = \"file\" needs the path of a .npy height grid",
            });
        }
        for (field, n) in [("surface.nx", f.nx), ("surface.ny", f.ny)] {
            if let Some(n) = n
                && n < crate::limits::MIN_GRID_NODES
            {
                return Err(SliderError::InvalidCount {
                    field,
                    value: n as u64,
                    valid: "at least 4 nodes (the 4 x 4 stencil of the bicubic interpolant)",
                });
            }
        }

        let v = &self.solver;
        positive("solver.duration", v.duration)?;
        if !(v.settle_time.is_finite() && v.settle_time >= 0.0 && v.settle_time < v.duration) {
            return Err(SliderError::invalid(
                "solver.settle_time",
                v.settle_time,
                "[0, solver.duration)",
            ));
        }
        positive("solver.output_interval", v.output_interval)?;
        positive("solver.step_flying", v.step_flying)?;
        positive("solver.step_contact", v.step_contact)?;
        positive("solver.step_jumping", v.step_jumping)?;
        if !(v.rtol.is_finite() && v.rtol >= 1e-14 && v.rtol < 1.0) {
            return Err(SliderError::invalid("solver.rtol", v.rtol, "[1e-14, 1)"));
        }
        within("solver.atol_position", v.atol_position, 1e-24, 1e-9)?;
        within("solver.atol_velocity", v.atol_velocity, 1e-20, 1e-3)?;
        positive("solver.max_step", v.max_step)?;
        if !(v.event_tolerance.is_finite() && v.event_tolerance >= 1e-12 && v.event_tolerance < 0.5)
        {
            return Err(SliderError::invalid(
                "solver.event_tolerance",
                v.event_tolerance,
                "[1e-12, 0.5)",
            ));
        }
        if !(1..=crate::limits::MAX_CHATTER_EVENTS).contains(&v.chatter_max_events) {
            return Err(SliderError::InvalidCount {
                field: "solver.chatter_max_events",
                value: v.chatter_max_events as u64,
                valid: "1 to 1000000",
            });
        }
        positive("solver.chatter_window", v.chatter_window)?;
        for (field, n) in [
            ("solver.max_steps", v.max_steps),
            ("solver.max_samples", v.max_samples),
        ] {
            if n == 0 {
                return Err(SliderError::InvalidCount {
                    field,
                    value: 0,
                    valid: "at least 1",
                });
            }
        }
        Ok(())
    }
}

/// The dotted keys of the pads' coordinates, pad 1 first.
pub(crate) const PAD_KEYS: [(&str, &str); 3] = [
    ("slider.pads[0].x", "slider.pads[0].y"),
    ("slider.pads[1].x", "slider.pads[1].y"),
    ("slider.pads[2].x", "slider.pads[2].y"),
];

/// Checks that `value` is finite and in \[lo, hi\].
fn within(field: &'static str, value: f64, lo: f64, hi: f64) -> Result<(), SliderError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(SliderError::invalid(
            field,
            value,
            format!(
                "{} to {}",
                crate::error::format_float(lo),
                crate::error::format_float(hi)
            ),
        ))
    }
}

/// A seed as a config gives it: an integer, or for seeds past TOML's integers
/// (2^63 and up) a string of its decimal digits.
#[cfg(feature = "serde")]
pub(crate) mod seed {
    use serde::de::{self, Deserializer, Visitor};

    struct Seed;

    impl Visitor<'_> for Seed {
        type Value = u64;

        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str(
                "an integer 0 to 2^64 - 1 (from 2^63 on, a string of its digits, \"18446744073709551615\")",
            )
        }

        fn visit_u64<E: de::Error>(self, v: u64) -> Result<u64, E> {
            Ok(v)
        }

        fn visit_i64<E: de::Error>(self, v: i64) -> Result<u64, E> {
            u64::try_from(v).map_err(|_| E::invalid_value(de::Unexpected::Signed(v), &self))
        }

        fn visit_str<E: de::Error>(self, v: &str) -> Result<u64, E> {
            let digits = v.trim();
            if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
                digits
                    .parse()
                    .map_err(|_| E::invalid_value(de::Unexpected::Str(v), &self))
            } else {
                Err(E::invalid_value(de::Unexpected::Str(v), &self))
            }
        }
    }

    /// Deserializes a seed from an integer or a string of decimal digits.
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
        d.deserialize_any(Seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn baseline_and_calibration_are_valid() {
        Params::paper_baseline().validate().unwrap();
        let c = Params::paper_calibrated();
        c.validate().unwrap();
        // Only the three named values differ from the baseline.
        let mut b = Params::paper_baseline();
        b.slider.mass = c.slider.mass;
        b.contact.damping_ratio = c.contact.damping_ratio;
        b.contact.friction = c.contact.friction;
        assert_eq!(b, c);
    }

    #[test]
    fn inertias_follow_the_fixed_units() {
        // model.md §10: I_θ = m a²/3 = 8.33e-13, I_φ = m c²/3 = 5.33e-13 kg m².
        let s = Params::paper_baseline().slider;
        approx::assert_relative_eq!(s.pitch_inertia(), 8.333_333e-13, max_relative = 1e-6);
        approx::assert_relative_eq!(s.roll_inertia(), 5.333_333e-13, max_relative = 1e-6);
    }

    #[test]
    fn bad_fields_are_named() {
        let mut p = Params::paper_baseline();
        p.slider.mass = -1.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("slider.mass") && e.contains("-1"), "{e}");

        let mut p = Params::paper_baseline();
        p.lubricant.thickness = f64::NAN;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("lubricant.thickness"), "{e}");

        let mut p = Params::paper_baseline();
        p.solver.settle_time = p.solver.duration;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("solver.settle_time"), "{e}");

        let mut p = Params::paper_baseline();
        p.slider.pads[1] = Pad { x: 0.25e-3, y: 0.0 };
        p.slider.pads[2] = Pad { x: 1.0e-3, y: 0.0 };
        assert!(matches!(p.validate(), Err(SliderError::Geometry { .. })));

        let mut p = Params::paper_baseline();
        p.surface.kind = SurfaceKind::File;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("surface.path"), "{e}");
    }
}
