//! The model's physical limits: the ranges that tie parameters together, checked by
//! [`Params::validate`] after each field's own range, so that every parameter set it
//! accepts is one the model can run.
//!
//! - The step policy resolves the slider's fastest motion: in contact, on stretched
//!   bridges and on the suspension alone, the period 2π/ω of bounce, pitch and roll
//!   (ω² = k/m, each degree of freedom on its own springs) and the damping time 2π m/c
//!   span at least [`STEPS_PER_PERIOD`] steps of the regime's step.
//! - The pad touches the disk at the point under its bottom (model.md §4, §7): the
//!   disk's curvature on the scale of its features (σ/λ² for a random disk, whose grid
//!   is rougher between nodes for an exponential ACF) stays below the pad's 1/R and
//!   its slopes below [`MAX_SLOPE`]; a file's grid keeps within ±[`MAX_HEIGHT`] and
//!   slopes of [`MAX_GRID_SLOPE`] between nodes; the
//!   Hertz contact stays small (a_H ≤ [`MAX_HERTZ_RATIO`] R) and the bridge's filling
//!   angle small (φ₀ ≤ [`MAX_FILLING_ANGLE`]); a stretched bridge breaks within R.
//! - The pads lie on the slider, whose inertias are finite.
//! - A random disk's grid holds 8 λ each way and at most [`MAX_GRID_NODES`] nodes.

use std::f64::consts::PI;

use hdi_forces::Meniscus;
use hdi_surface::Surface;

use crate::disk::MAX_GRID_NODES;
use crate::error::{SliderError, format_float as num};
use crate::params::{PAD_KEYS, Params, SurfaceKind};
use crate::statics::{meniscus_force, pad_contacts};

/// Fewest steps a period of the slider's fastest motion may span.
pub const STEPS_PER_PERIOD: f64 = 20.0;

/// Largest disk slope \[-\]: past 1 % the gap measured vertically and the vertical
/// contact force are no longer the normal ones to 5e-5.
pub const MAX_SLOPE: f64 = 0.01;

/// Largest Hertz contact radius over pad radius, a_H/R \[-\], where the Hertz law of a
/// small contact holds.
pub const MAX_HERTZ_RATIO: f64 = 0.1;

/// Largest filling angle φ₀ of a bridge \[rad\]: the bridge law of model.md §6 is one
/// of small angles.
pub const MAX_FILLING_ANGLE: f64 = 0.1;

/// Largest friction coefficient μ \[-\].
pub const MAX_FRICTION: f64 = 1.0;

/// Largest disk velocity and seek speed \[m/s\].
pub const MAX_SPEED: f64 = 100.0;

/// Fewest nodes of a grid along each axis: the 4 × 4 stencil of the bicubic
/// interpolant.
pub const MIN_GRID_NODES: usize = 4;

/// Largest `solver.chatter_max_events`: the guard keeps the time of each of the last
/// ones (8 bytes each).
pub const MAX_CHATTER_EVENTS: usize = 1_000_000;

/// Largest height of a grid read from a file \[m\]: the gap is a difference of two
/// heights, whose round-off at 1 mm is 2e-19 m.
pub const MAX_HEIGHT: f64 = 1e-3;

/// Largest slope between neighbouring nodes of a grid read from a file \[-\]: a 45°
/// flank. The gap is measured vertically; a steeper disk is a wall, not a surface a
/// pad slides on.
pub const MAX_GRID_SLOPE: f64 = 1.0;

/// Checks the limits of the module docs, in that order.
///
/// # Errors
/// [`SliderError::Conflict`] naming the keys involved.
pub(crate) fn check(p: &Params) -> Result<(), SliderError> {
    slider(p)?;
    filling(p)?;
    let contacts = hertz(p)?;
    resolution(p, &contacts)?;
    rupture(p)?;
    surface(p)
}

/// The pads on the slider; finite inertias.
fn slider(p: &Params) -> Result<(), SliderError> {
    let s = &p.slider;
    for (k, pad) in s.pads.iter().enumerate() {
        let (fx, fy) = PAD_KEYS[k];
        for (key, v, half, side, size) in [
            (fx, pad.x, 0.5 * s.length, "slider.length", s.length),
            (fy, pad.y, 0.5 * s.width, "slider.width", s.width),
        ] {
            if v.abs() > half {
                return Err(SliderError::conflict(
                    &[key, side],
                    format!(
                        "{key} = {} m is off the slider: a pad lies within half of {side} = {} m \
                         of the CG; move the pad or enlarge {side}",
                        num(v),
                        num(size)
                    ),
                ));
            }
        }
    }
    for (key, value, form) in [
        ("slider.inertia_pitch", s.pitch_inertia(), "m a²/3"),
        ("slider.inertia_roll", s.roll_inertia(), "m c²/3"),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(SliderError::conflict(
                &[key, "slider.mass", "slider.length", "slider.width"],
                format!(
                    "{key} = {form} = {} kg m² is not a finite value > 0: change slider.mass, \
                     slider.length or slider.width, or give {key}",
                    num(value)
                ),
            ));
        }
    }
    Ok(())
}

/// The filling angle of the bridge.
fn filling(p: &Params) -> Result<(), SliderError> {
    let l = &p.lubricant;
    let r = p.contact.pad_radius;
    let phi0 = l
        .filling_angle
        .unwrap_or_else(|| Meniscus::default_filling_angle(l.thickness, r));
    if l.filling_angle.is_none() && (phi0 > MAX_FILLING_ANGLE || phi0.is_nan()) {
        return Err(SliderError::conflict(
            &["lubricant.thickness", "contact.pad_radius"],
            format!(
                "lubricant.thickness = {} m is too thick for contact.pad_radius = {} m: the \
                 bridge's filling angle √(2h/R) = {} rad passes the 0.1 rad of the bridge \
                 law; need h ≤ R/200 = {} m",
                num(l.thickness),
                num(r),
                num(phi0),
                num(r / 200.0)
            ),
        ));
    }
    Ok(())
}

/// A stretched bridge breaks within the pad radius of the film.
fn rupture(p: &Params) -> Result<(), SliderError> {
    let l = &p.lubricant;
    let r = p.contact.pad_radius;
    let phi0 = l
        .filling_angle
        .unwrap_or_else(|| Meniscus::default_filling_angle(l.thickness, r));
    let meniscus = Meniscus::new(r, l.surface_energy, l.contact_angle, l.thickness)
        .and_then(|m| m.with_filling_angle(phi0))?;
    let d_r = meniscus.rupture_distance(l.rupture);
    if !(d_r.is_finite() && d_r <= r) {
        return Err(SliderError::conflict(
            &[
                "lubricant.contact_angle",
                "lubricant.rupture",
                "lubricant.filling_angle",
                "lubricant.thickness",
                "contact.pad_radius",
            ],
            format!(
                "a stretched bridge would break {} m off the film at lubricant.contact_angle \
                 = {} rad (rupture \"{}\"), past contact.pad_radius = {} m, beyond the bridge \
                 law of a meniscus under the pad: choose another contact angle or \
                 lubricant.rupture = \"lian\"",
                num(d_r),
                num(l.contact_angle),
                match l.rupture {
                    hdi_forces::RuptureCriterion::Neck => "neck",
                    hdi_forces::RuptureCriterion::Lian => "lian",
                },
                num(r)
            ),
        ));
    }
    Ok(())
}

/// The keys that set the pads' contact stiffness.
const CONTACT_KEYS: [&str; 5] = [
    "suspension.load",
    "lubricant.surface_energy",
    "contact.pad_radius",
    "contact.slider_modulus",
    "contact.disk_modulus",
];

/// The pads' static contacts, each a small Hertz contact under a positive load.
fn hertz(p: &Params) -> Result<[crate::statics::PadContact; 3], SliderError> {
    let keys = [CONTACT_KEYS.as_slice(), &["slider.pads"]].concat();
    let contacts = pad_contacts(p).map_err(|e| match e {
        SliderError::Hertz(h) => SliderError::conflict(
            &keys,
            format!(
                "the pads' static contact cannot be solved ({h}): each pad's share of \
                 suspension.load plus the meniscus force must be positive, with the CG inside \
                 the pads' triangle"
            ),
        ),
        other => other,
    })?;
    let r = p.contact.pad_radius;
    for (k, c) in contacts.iter().enumerate() {
        if !(c.contact_radius <= MAX_HERTZ_RATIO * r
            && c.stiffness.is_finite()
            && c.damping.is_finite())
        {
            return Err(SliderError::conflict(
                &CONTACT_KEYS,
                format!(
                    "pad {}'s Hertz contact is not small: radius a_H = {} m under its static \
                     load {} N, past contact.pad_radius/10 = {} m, where the Hertz law holds: \
                     lower suspension.load or lubricant.surface_energy, or raise the moduli \
                     (contact.slider_modulus, contact.disk_modulus)",
                    k + 1,
                    num(c.contact_radius),
                    num(c.static_force),
                    num(MAX_HERTZ_RATIO * r)
                ),
            ));
        }
    }
    Ok(contacts)
}

/// A regime of the paper's step policy, for [`resolution`].
struct Regime {
    /// How the message names it.
    name: &'static str,
    /// The key of its step.
    step_key: &'static str,
    /// Its step \[s\].
    step: f64,
    /// The stiffness of bounce, pitch and roll \[N/m, N m/rad, N m/rad\].
    stiffness: [f64; 3],
    /// The damping of bounce, pitch and roll \[N s/m, N m s/rad, N m s/rad\].
    damping: [f64; 3],
    /// What sets the stiffness, for the message.
    stiffness_keys: &'static [&'static str],
    /// What to change for the stiffness, for the message.
    stiffness_hint: &'static str,
    /// What sets the damping.
    damping_keys: &'static [&'static str],
    /// What to change for the damping.
    damping_hint: &'static str,
}

/// The step policy resolves the slider's fastest motion in each regime.
fn resolution(p: &Params, contacts: &[crate::statics::PadContact; 3]) -> Result<(), SliderError> {
    let s = &p.slider;
    let u = &p.suspension;
    let v = &p.solver;
    let spread = |each: [f64; 3], own: [f64; 3]| {
        let mut out = own;
        for (i, q) in s.pads.iter().enumerate() {
            out[0] += each[i];
            out[1] += each[i] * q.x * q.x;
            out[2] += each[i] * q.y * q.y;
        }
        out
    };
    let k_susp = [u.stiffness, u.pitch_stiffness, u.roll_stiffness];
    let c_susp = [u.damping, u.pitch_damping, u.roll_damping];
    let k_pads = contacts.map(|c| c.stiffness);
    let c_pads = contacts.map(|c| c.damping);
    // A stretched bridge's stiffness: |dF/dd| at d = 0, F_m |G'(0)| = 2F_m/(R φ₀²).
    let l = &p.lubricant;
    let r = p.contact.pad_radius;
    let phi0 = l
        .filling_angle
        .unwrap_or_else(|| Meniscus::default_filling_angle(l.thickness, r));
    let k_bridge = 2.0 * meniscus_force(p) / (r * phi0 * phi0);
    let regimes = [
        Regime {
            name: "in contact",
            step_key: "solver.step_contact",
            step: v.step_contact,
            stiffness: spread(k_pads, k_susp),
            damping: spread(c_pads, c_susp),
            stiffness_keys: &CONTACT_KEYS,
            stiffness_hint: "soften the contact (its stiffness grows with suspension.load, \
                             lubricant.surface_energy, contact.pad_radius and the moduli)",
            damping_keys: &["contact.damping_ratio", "contact.damping_mass"],
            damping_hint: "lower contact.damping_ratio (or contact.damping_mass)",
        },
        Regime {
            name: "on stretched bridges",
            step_key: "solver.step_jumping",
            step: v.step_jumping,
            stiffness: spread([k_bridge; 3], k_susp),
            damping: c_susp,
            stiffness_keys: &[
                "lubricant.thickness",
                "lubricant.filling_angle",
                "lubricant.surface_energy",
                "contact.pad_radius",
            ],
            stiffness_hint: "soften the bridges (a bridge's stiffness 2F_m/(R φ₀²) falls as \
                             lubricant.thickness or lubricant.filling_angle grows and \
                             lubricant.surface_energy falls)",
            damping_keys: &[
                "suspension.damping",
                "suspension.pitch_damping",
                "suspension.roll_damping",
            ],
            damping_hint: "lower the suspension's damping (suspension.damping, pitch_damping, roll_damping)",
        },
        Regime {
            name: "on the suspension alone",
            step_key: "solver.step_flying",
            step: v.step_flying,
            stiffness: k_susp,
            damping: c_susp,
            stiffness_keys: &[
                "suspension.stiffness",
                "suspension.pitch_stiffness",
                "suspension.roll_stiffness",
            ],
            stiffness_hint: "lower the suspension's stiffness (suspension.stiffness, pitch_stiffness, roll_stiffness)",
            damping_keys: &[
                "suspension.damping",
                "suspension.pitch_damping",
                "suspension.roll_damping",
            ],
            damping_hint: "lower the suspension's damping (suspension.damping, pitch_damping, roll_damping)",
        },
    ];
    let inertia = [s.mass, s.pitch_inertia(), s.roll_inertia()];
    let dof = ["bounce", "pitch", "roll"];
    let mass_keys: [&[&'static str]; 3] = [
        &["slider.mass"],
        &["slider.inertia_pitch", "slider.mass", "slider.length"],
        &["slider.inertia_roll", "slider.mass", "slider.width"],
    ];
    // Per degree of freedom: the units of k, c and the inertia, the inertia's symbol,
    // and what sets it.
    let units = [
        ("N/m", "N s/m", "kg", "m", "raise slider.mass"),
        (
            "N m/rad",
            "N m s/rad",
            "kg m²",
            "I_θ",
            "raise slider.inertia_pitch (or slider.mass or slider.length: I_θ = m a²/3)",
        ),
        (
            "N m/rad",
            "N m s/rad",
            "kg m²",
            "I_φ",
            "raise slider.inertia_roll (or slider.mass or slider.width: I_φ = m c²/3)",
        ),
    ];
    for reg in &regimes {
        for j in 0..3 {
            let (ku, cu, mu, sym, raise) = units[j];
            let omega = (reg.stiffness[j].abs() / inertia[j]).sqrt();
            let gamma = reg.damping[j] / inertia[j];
            for (rate, stiff) in [(omega, true), (gamma, false)] {
                let steps = 2.0 * PI / (rate * reg.step);
                if steps >= STEPS_PER_PERIOD {
                    continue;
                }
                let (what, keys, hint) = if stiff {
                    (
                        format!(
                            "ω = √(k/{sym}) = {} rad/s (k = {} {ku}, {sym} = {} {mu}), a period \
                             2π/ω of {} s,",
                            num(rate),
                            num(reg.stiffness[j]),
                            num(inertia[j]),
                            num(2.0 * PI / rate)
                        ),
                        reg.stiffness_keys,
                        reg.stiffness_hint,
                    )
                } else {
                    (
                        format!(
                            "a damping rate c/{sym} = {} 1/s (c = {} {cu}, {sym} = {} {mu}), a \
                             time 2π {sym}/c of {} s,",
                            num(rate),
                            num(reg.damping[j]),
                            num(inertia[j]),
                            num(2.0 * PI / rate)
                        ),
                        reg.damping_keys,
                        reg.damping_hint,
                    )
                };
                let mut fields: Vec<&'static str> = vec![reg.step_key];
                fields.extend_from_slice(mass_keys[j]);
                fields.extend_from_slice(keys);
                return Err(SliderError::Conflict {
                    fields,
                    reason: format!(
                        "{} the slider's {} is too fast for the step: {what} spans {} steps of \
                         {} = {} s, fewer than {STEPS_PER_PERIOD}: lower {}, {raise}, or {hint}",
                        reg.name,
                        dof[j],
                        num(steps),
                        reg.step_key,
                        num(reg.step),
                        reg.step_key,
                    ),
                });
            }
        }
    }
    Ok(())
}

/// The disk surface: its amplitude against the pad, a random grid's size.
fn surface(p: &Params) -> Result<(), SliderError> {
    let f = &p.surface;
    let r = p.contact.pad_radius;
    match f.kind {
        SurfaceKind::Random => {
            let lambda = f.lambda_star * f.dx;
            let curvature = lambda * lambda / r;
            let slope = MAX_SLOPE * lambda;
            if !(f.rms <= curvature && f.rms <= slope) {
                return Err(SliderError::conflict(
                    &[
                        "surface.rms",
                        "surface.lambda_star",
                        "surface.dx",
                        "contact.pad_radius",
                    ],
                    format!(
                        "surface.rms = {} m is too rough for the model: expected at most \
                         λ²/R = {} m and λ/100 = {} m (λ = surface.lambda_star × surface.dx = {} m, \
                         R = contact.pad_radius = {} m), where the disk's curvature on the scale \
                         of λ stays below the pad's and its slopes below 1 %",
                        num(f.rms),
                        num(curvature),
                        num(slope),
                        num(lambda),
                        num(r)
                    ),
                ));
            }
            random_grid(p)
        }
        SurfaceKind::Sinusoidal => {
            for (a_key, amplitude, w_key, wavelength) in [
                (
                    "surface.amplitude",
                    f.amplitude,
                    "surface.wavelength",
                    f.wavelength,
                ),
                (
                    "surface.amplitude_y",
                    f.amplitude_y,
                    "surface.wavelength_y",
                    f.wavelength_y,
                ),
            ] {
                let curvature = wavelength * wavelength / (4.0 * PI * PI * r);
                let slope = MAX_SLOPE * wavelength / (2.0 * PI);
                if !(amplitude <= curvature && amplitude <= slope) {
                    return Err(SliderError::conflict(
                        &[a_key, w_key, "contact.pad_radius"],
                        format!(
                            "{a_key} = {} m is too large for {w_key} = {} m: expected at most \
                             Λ²/(4π² R) = {} m and Λ/(200π) = {} m, where the sinusoid's \
                             curvature stays below the pad's and its slopes below 1 %",
                            num(amplitude),
                            num(wavelength),
                            num(curvature),
                            num(slope)
                        ),
                    ));
                }
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

/// A random grid holds 8λ each way and at most [`MAX_GRID_NODES`] nodes (before its
/// sides are rounded up to FFT sizes).
fn random_grid(p: &Params) -> Result<(), SliderError> {
    let f = &p.surface;
    // MovingAverage's own rule, in its own arithmetic: n Δ ≥ 8 λ* Δx.
    let required = hdi_surface::MIN_PERIODS_IN_LAMBDA * f.lambda_star * f.dx;
    for (key, n, d) in [("surface.nx", f.nx, f.dx), ("surface.ny", f.ny, f.dy)] {
        if let Some(n) = n
            && (n as f64) * d < required
        {
            return Err(SliderError::conflict(
                &[key, "surface.lambda_star"],
                format!(
                    "{key} = {n} is too few nodes for surface.lambda_star = {}: a random disk \
                     spans at least 8 λ = {} m, {} nodes",
                    num(f.lambda_star),
                    num(required),
                    num((required / d).ceil())
                ),
            ));
        }
    }
    let (nx, ny) = raw_grid_size(p);
    if nx * ny > MAX_GRID_NODES as f64 {
        return Err(grid_too_large(nx, ny));
    }
    Ok(())
}

/// The keys that size a run's disk grid.
pub(crate) const GRID_KEYS: [&str; 8] = [
    "solver.duration",
    "disk.velocity",
    "disk.seek_speed",
    "surface.lambda_star",
    "surface.dx",
    "surface.dy",
    "surface.nx",
    "surface.ny",
];

/// A disk grid of (n_x, n_y) nodes past [`MAX_GRID_NODES`], sizes as floats (which a
/// long run may take past `usize`).
pub(crate) fn grid_too_large(nx: f64, ny: f64) -> SliderError {
    let int = |n: f64| {
        if n < 1e15 { format!("{n:.0}") } else { num(n) }
    };
    SliderError::conflict(
        &GRID_KEYS,
        format!(
            "the disk grid would be {} x {} nodes, more than the {MAX_GRID_NODES} allowed: \
             shorten solver.duration, lower disk.velocity or surface.lambda_star, or give \
             surface.nx and surface.ny",
            int(nx),
            int(ny)
        ),
    )
}

/// The grid of [`crate::grid_size`] before its rounding to FFT sizes, as floats (no
/// overflow, however long the run).
pub(crate) fn raw_grid_size(p: &Params) -> (f64, f64) {
    let f = &p.surface;
    let t = p.solver.duration;
    let lambda = f.lambda_star * f.dx;
    let cells = |len: f64, d: f64| (len / d - 1e-9).ceil().max(1.0);
    let long = p.disk.velocity * t + p.slider.length;
    let wide = p.slider.width + p.disk.seek_speed.abs() * t;
    let nx = f.nx.map_or_else(
        || cells(long, f.dx).max(cells(8.0 * lambda, f.dx)),
        |n| n as f64,
    );
    let ny = f.ny.map_or_else(
        || cells(wide, f.dy).max(cells(8.0 * lambda, f.dy)),
        |n| n as f64,
    );
    (nx, ny)
}

/// Checks a height grid read from `path` against the model's limits: at least 4 × 4
/// nodes, heights within ±[`MAX_HEIGHT`], slopes between neighbouring nodes (periodic,
/// along X and Y) at most [`MAX_GRID_SLOPE`].
///
/// # Errors
/// [`SliderError::BadGrid`] naming the first node out of range.
pub fn check_grid(path: &std::path::Path, s: &Surface) -> Result<(), SliderError> {
    let bad = |reason: String| SliderError::BadGrid {
        path: path.to_owned(),
        reason,
    };
    let (nx, ny) = (s.nx(), s.ny());
    if nx < MIN_GRID_NODES || ny < MIN_GRID_NODES {
        return Err(bad(format!(
            "a grid of shape ({ny}, {nx}): expected at least 4 nodes along each axis (the 4 x 4 \
             stencil of the bicubic interpolant)"
        )));
    }
    let h = s.heights();
    if let Some(k) = h.iter().position(|v| v.abs() > MAX_HEIGHT || v.is_nan()) {
        return Err(bad(format!(
            "height {} m at node (i, j) = ({}, {}): expected within ±1 mm, where the gap's \
             round-off stays below 1e-18 m",
            num(h[k]),
            k % nx,
            k / nx
        )));
    }
    let node = |i: usize, j: usize| h[(j % ny) * nx + i % nx];
    for j in 0..ny {
        for i in 0..nx {
            for (axis, d, next) in [("X", s.dx(), node(i + 1, j)), ("Y", s.dy(), node(i, j + 1))] {
                let slope = (next - node(i, j)) / d;
                if slope.abs() > MAX_GRID_SLOPE || slope.is_nan() {
                    return Err(bad(format!(
                        "slope {} along {axis} after node (i, j) = ({i}, {j}) at spacing {} m: \
                         expected at most 1 (45°; raise surface.dx and surface.dy, or smooth \
                         the grid)",
                        num(slope),
                        num(d)
                    )));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_baseline_and_the_calibration_are_within_the_limits() {
        check(&Params::paper_baseline()).unwrap();
        check(&Params::paper_calibrated()).unwrap();
    }

    #[test]
    fn the_lightest_slider_is_the_one_whose_fastest_motion_spans_20_steps() {
        // At baseline the binding limits are closed forms. The gimbal's damping in
        // flight: c/I with I = m a²/3 (pitch), m c²/3 (roll), and c_s/m (bounce), 20 steps
        // of 1e-9 s in 2π I/c at m = (c/g) · 20 h/2π, g = 1, a²/3, c²/3; roll binds, at
        // 9.5e-13 kg. The bounce in contact, ω² = (k_s + Σ k_d)/m, 20 steps of 1e-10 s a
        // period at m = (k_s + Σ k_d)(20 h/2π)² = 1.27e-13 kg, binds once the flying step
        // is finer. (The contact damping needs m ≥ 5e-15 kg, the bridges 1e-16 kg; pitch
        // and roll in contact are slower than bounce at the baseline's pads.)
        let p = Params::paper_baseline();
        let k: f64 = pad_contacts(&p)
            .unwrap()
            .iter()
            .map(|c| c.stiffness)
            .sum::<f64>()
            + p.suspension.stiffness;
        let per = |h: f64| STEPS_PER_PERIOD * h / (2.0 * PI);
        let contact = k * per(p.solver.step_contact).powi(2);
        let (s, u) = (&p.slider, &p.suspension);
        let flight = [
            u.damping,
            u.pitch_damping * 3.0 / (s.length * s.length),
            u.roll_damping * 3.0 / (s.width * s.width),
        ]
        .map(|c| c * per(p.solver.step_flying));
        assert!(flight[2] > flight[0] && flight[2] > flight[1]);
        let flight = flight[2];
        assert!((1.2e-13..1.3e-13).contains(&contact), "{contact}");
        assert!((9.5e-13..9.6e-13).contains(&flight), "{flight}");
        let with = |m: f64, steps: [f64; 2]| {
            let mut q = p.clone();
            q.slider.mass = m;
            q.solver.step_contact = steps[0];
            q.solver.step_flying = steps[1];
            check(&q)
        };
        let baseline_steps = [p.solver.step_contact, p.solver.step_flying];
        with(flight * (1.0 + 1e-9), baseline_steps).unwrap();
        let e = with(flight * (1.0 - 1e-9), baseline_steps)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("on the suspension alone the slider's roll is too fast")
                && e.contains("damping rate")
                && e.contains("slider.inertia_roll (or slider.mass"),
            "{e}"
        );
        // With a flying step 10 times finer the contact bounce binds, at its own closed
        // form.
        let fine = [p.solver.step_contact, p.solver.step_flying / 10.0];
        with(contact * (1.0 + 1e-9), fine).unwrap();
        let e = with(contact * (1.0 - 1e-9), fine).unwrap_err().to_string();
        assert!(
            e.starts_with("in contact the slider's bounce is too fast")
                && e.contains("ω = √(k/m)")
                && e.contains("solver.step_contact"),
            "{e}"
        );
    }

    #[test]
    fn a_random_disk_is_refused_just_past_lambda_squared_over_r() {
        // λ = λ* Δx = 20 µm, R = 5 mm: λ²/R = 80 nm binds before λ/100 = 200 nm.
        let mut p = Params::paper_baseline();
        let lambda = p.surface.lambda_star * p.surface.dx;
        let bound = lambda * lambda / p.contact.pad_radius;
        assert!(bound < MAX_SLOPE * lambda);
        p.surface.rms = bound;
        check(&p).unwrap();
        p.surface.rms = bound.next_up();
        let e = check(&p).unwrap_err();
        let SliderError::Conflict { fields, reason } = &e else {
            panic!("{e}")
        };
        assert_eq!(fields[0], "surface.rms");
        assert!(reason.contains("λ²/R = 7.999999999999998e-8 m"), "{reason}");
        // With λ* = 1000 (λ = 2 mm) the slope bound binds: λ/100 = 20 µm.
        p.surface.lambda_star = 1000.0;
        p.solver.duration = 1e-5;
        p.surface.rms = MAX_SLOPE * (p.surface.lambda_star * p.surface.dx);
        check(&p).unwrap();
        p.surface.rms = p.surface.rms.next_up();
        assert!(check(&p).unwrap_err().to_string().contains("λ/100"));
    }

    #[test]
    fn a_pad_may_sit_on_the_slider_s_edge_and_not_past_it() {
        let mut p = Params::paper_baseline();
        p.slider.pads[0].x = -0.5 * p.slider.length;
        check(&p).unwrap();
        p.slider.pads[0].x = (-0.5 * p.slider.length).next_down();
        let e = check(&p).unwrap_err().to_string();
        assert!(
            e.starts_with("slider.pads[0].x = ") && e.contains("slider.length"),
            "{e}"
        );
    }

    #[test]
    fn the_film_may_be_r_over_200_thick_and_not_more() {
        // φ₀ = √(2h/R) ≤ 0.1 rad: h ≤ R/200 = 25 µm (to the rounding of the square root).
        let mut p = Params::paper_baseline();
        p.lubricant.thickness = 0.99 * p.contact.pad_radius / 200.0;
        filling(&p).unwrap();
        p.lubricant.thickness = 1.01 * p.contact.pad_radius / 200.0;
        let e = filling(&p).unwrap_err().to_string();
        assert!(e.contains("R/200 = 2.5e-5 m"), "{e}");
    }
}
