//! Every key of a config file, with its comment (symbol, unit, valid range, source, in
//! the words of the field docs of `hdi_slider::params`), and the commented TOML of a
//! parameter set that `hdi params` prints.
//!
//! [`KEYS`] is the one table of keys: config loading checks keys against it, and a
//! test checks that it names every field of [`Params`] and nothing else.

use std::fmt::Write as _;

use hdi_slider::{Params, grid_size};

/// One key of a config file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// The section (`slider`, `suspension`, …).
    pub section: &'static str,
    /// The key inside its section (`mass`).
    pub name: &'static str,
    /// The comment printed above it.
    pub doc: &'static str,
    /// True for a key that may be left out (an `Option` of the library): when absent,
    /// the value in force is derived, as the comment says.
    pub optional: bool,
}

impl Key {
    /// The dotted key, `section.name`.
    #[must_use]
    pub fn dotted(&self) -> String {
        format!("{}.{}", self.section, self.name)
    }
}

/// The sections of a config file, in the order `hdi params` prints them.
pub const SECTIONS: [&str; 7] = [
    "slider",
    "suspension",
    "lubricant",
    "contact",
    "disk",
    "surface",
    "solver",
];

const fn key(section: &'static str, name: &'static str, doc: &'static str) -> Key {
    Key {
        section,
        name,
        doc,
        optional: false,
    }
}

const fn opt(section: &'static str, name: &'static str, doc: &'static str) -> Key {
    Key {
        section,
        name,
        doc,
        optional: true,
    }
}

/// Every key, section by section, in the order of the fields of [`Params`].
pub const KEYS: &[Key] = &[
    // [slider]
    key(
        "slider",
        "mass",
        "Slider mass m [kg]. Baseline 1.6 mg (AlTiC 1.25 x 1.0 x 0.3 mm, chosen); study range 0.5-3 mg; valid: > 0.",
    ),
    key(
        "slider",
        "length",
        "Slider length a [m]. Baseline 1.25 mm (chosen); valid: > 0.",
    ),
    key(
        "slider",
        "width",
        "Slider width c [m]. Baseline 1.0 mm (chosen); valid: > 0.",
    ),
    opt(
        "slider",
        "inertia_pitch",
        "Pitch moment of inertia I_θ [kg m²]. Unset = m a²/3 (the paper's form, with its units fixed: model.md §3); valid: > 0.",
    ),
    opt(
        "slider",
        "inertia_roll",
        "Roll moment of inertia I_φ [kg m²]. Unset = m c²/3 (model.md §3); valid: > 0.",
    ),
    key(
        "slider",
        "pad_depth",
        "Depth e of the pad bottoms below the CG [m]: the lever arm of friction. Baseline 0.152 mm (chosen); valid: >= 0.",
    ),
    key(
        "slider",
        "pads",
        "The three pads (x_i toward the leading edge, y_i across, from the CG) [m]: pad 1 is the trailing pad (the head), pads 2 and 3 lead. Baseline (-0.50, 0), (+0.25, ±0.40) mm (chosen; centroid under the load). Valid: finite, not collinear. One element: --set slider.pads[0].x=-5e-4.",
    ),
    // [suspension]
    key(
        "suspension",
        "load",
        "Suspension load F [N], a constant preload toward the disk. Baseline 1 mN (paper); study range 0.5-2 mN; valid: > 0.",
    ),
    key(
        "suspension",
        "stiffness",
        "Vertical stiffness k_s [N/m]. Baseline 20 N/m (chosen); valid: >= 0.",
    ),
    key(
        "suspension",
        "damping",
        "Vertical damping c_s [N s/m]. Baseline 1e-4 N s/m (chosen); valid: >= 0.",
    ),
    key(
        "suspension",
        "pitch_stiffness",
        "Pitch stiffness k_θ [N m/rad]. Baseline 5e-5 N m/rad (chosen); valid: >= 0.",
    ),
    key(
        "suspension",
        "pitch_damping",
        "Pitch damping c_θ [N m s/rad]. Baseline 1e-10 N m s/rad (chosen); valid: >= 0.",
    ),
    key(
        "suspension",
        "roll_stiffness",
        "Roll stiffness k_φ [N m/rad]. Baseline 5e-5 N m/rad (chosen); valid: >= 0.",
    ),
    key(
        "suspension",
        "roll_damping",
        "Roll damping c_φ [N m s/rad]. Baseline 1e-10 N m s/rad (chosen); valid: >= 0.",
    ),
    // [lubricant]
    key(
        "lubricant",
        "surface_energy",
        "Surface energy γ [J/m²]. Baseline 25 mJ/m² (paper); study range 10-50 mJ/m²; valid: >= 0.",
    ),
    key(
        "lubricant",
        "thickness",
        "Film thickness h [m]. Baseline 2 nm (chosen); study range 1-4 nm; valid: > 0.",
    ),
    key(
        "lubricant",
        "contact_angle",
        "Contact angle θ_c [rad]. Baseline 0 (derived); valid: [0, π).",
    ),
    opt(
        "lubricant",
        "filling_angle",
        "Filling angle φ₀ of the bridge at d = 0 [rad]. Unset = √(2h/R) (model.md §6); valid: > 0.",
    ),
    key(
        "lubricant",
        "rupture",
        "Rupture criterion of a stretched bridge: \"neck\" (the neck radius vanishes, the paper's) or \"lian\" (Lian et al. 1993). Baseline: neck.",
    ),
    key(
        "lubricant",
        "tilt",
        "Bridge tilt ξ: \"vertical\" (ξ = 0, the paper gives no value) or \"convected_foot\" (the foot is carried along by the disk). Baseline: vertical.",
    ),
    // [contact]
    key(
        "contact",
        "pad_radius",
        "Pad radius of curvature R [m]. Baseline 5 mm (derived from the paper's k_d); valid: > 0.",
    ),
    key(
        "contact",
        "slider_modulus",
        "Young's modulus of the slider E_s [Pa]. Baseline 385 GPa (AlTiC, paper); valid: > 0.",
    ),
    key(
        "contact",
        "slider_poisson",
        "Poisson's ratio of the slider ν_s [-]. Baseline 0.3 (paper); valid: (-1, 0.5].",
    ),
    key(
        "contact",
        "disk_modulus",
        "Young's modulus of the disk E_d [Pa]. Baseline 70.4 GPa (glass, paper); valid: > 0.",
    ),
    key(
        "contact",
        "disk_poisson",
        "Poisson's ratio of the disk ν_d [-]. Baseline 0.3 (paper); valid: (-1, 0.5].",
    ),
    key(
        "contact",
        "damping_ratio",
        "Contact damping ratio ζ [-]; c_d = 2ζ√(k_d m_c/3) (model.md §7). Baseline 0.1 (chosen); study range 0.01-0.5; valid: >= 0.",
    ),
    opt(
        "contact",
        "damping_mass",
        "Mass m_c [kg] that the damping ratio refers to. Unset = the slider's mass (model.md §7: c_d grows as √m); set it to hold c_d fixed while the mass varies (docs/reproduction.md); valid: > 0.",
    ),
    key(
        "contact",
        "friction",
        "Friction coefficient μ [-]. Baseline 0.3 (chosen); valid: >= 0.",
    ),
    key(
        "contact",
        "law",
        "Contact force law: \"linear\" (the paper's eq. (7), F_c = k_d δ + c_d dδ/dt) or \"hunt_crossley\" (damping that vanishes with the indentation). Baseline: linear.",
    ),
    // [disk]
    key(
        "disk",
        "velocity",
        "Disk velocity V [m/s] along -x under the slider. Baseline 10 m/s (chosen); study range 5-31 m/s; valid: > 0.",
    ),
    key(
        "disk",
        "seek_speed",
        "Seek speed U [m/s] across the slider. Baseline 0 (chosen); valid: finite.",
    ),
    // [surface]
    key(
        "surface",
        "kind",
        "Kind of surface: \"random\" (Gaussian, moving average), \"sinusoidal\" (s = A sin(2π X/Λ), + an optional Y wave), \"flat\", or \"file\" (a .npy height grid at surface.path). Baseline: random.",
    ),
    key(
        "surface",
        "rms",
        "rms σ of a random surface [m]. Baseline 1 nm (paper's range 0.25-2 nm); valid: > 0.",
    ),
    key(
        "surface",
        "lambda_star",
        "Nondimensional correlation length λ* = λ/Δx [-] of a random surface. Baseline 10 (paper; examples 4, 10, 80); valid: > 0.",
    ),
    key(
        "surface",
        "acf",
        "Autocorrelation shape of a random surface: \"exponential\", C(r) = σ² exp(-2.3 r/λ), or \"gaussian\", C(r) = σ² exp(-2.3 (r/λ)²). Baseline: exponential.",
    ),
    key(
        "surface",
        "seed",
        "Seed of a random surface (ChaCha8) [-]. Baseline 1; valid: an integer 0 to 2^64 - 1.",
    ),
    key(
        "surface",
        "amplitude",
        "Amplitude A of a sinusoidal surface [m]. Baseline 1 nm; valid: >= 0.",
    ),
    key(
        "surface",
        "wavelength",
        "Wavelength Λ of a sinusoidal surface along X [m]. Baseline 100 µm; valid: > 0.",
    ),
    key(
        "surface",
        "amplitude_y",
        "Amplitude of an optional sinusoid along Y [m]. Baseline 0; valid: >= 0.",
    ),
    key(
        "surface",
        "wavelength_y",
        "Wavelength of the optional sinusoid along Y [m]. Baseline 100 µm; valid: > 0.",
    ),
    opt(
        "surface",
        "path",
        "Path of a .npy height grid, shape (n_y, n_x), heights in m, as `hdi surface` writes it (kind \"file\"; spacing from surface.dx, surface.dy). Unset: none.",
    ),
    key(
        "surface",
        "dx",
        "Grid spacing Δx [m]. Baseline 2 µm (paper); valid: > 0.",
    ),
    key(
        "surface",
        "dy",
        "Grid spacing Δy [m]. Baseline 2 µm (paper); valid: > 0.",
    ),
    opt(
        "surface",
        "nx",
        "Grid columns n_x along X [-]. Unset = sized from the run (model.md §9), the value shown; valid: >= 4.",
    ),
    opt(
        "surface",
        "ny",
        "Grid rows n_y along Y [-]. Unset = sized from the run (model.md §9), the value shown; valid: >= 4.",
    ),
    key(
        "surface",
        "interpolation",
        "Interpolation between grid nodes: \"catmull_rom\" (bicubic, C¹) or \"bilinear\" (C⁰, for comparison only). Baseline: catmull_rom.",
    ),
    // [solver]
    key(
        "solver",
        "duration",
        "Simulated duration T [s]. Baseline 0.8 ms; valid: > 0.",
    ),
    key(
        "solver",
        "settle_time",
        "Settling time [s]: statistics are taken over (settle_time, duration]. Baseline 0.3 ms (model.md §9); valid: [0, duration).",
    ),
    key(
        "solver",
        "output_interval",
        "Output interval of the trajectory [s]. Baseline 10 ns; valid: > 0.",
    ),
    key(
        "solver",
        "policy",
        "Step policy: \"paper\" (the paper's fixed steps by regime, the reference) or \"adaptive\" (error-controlled steps by step doubling, within rtol and the atol_* below). Baseline: paper.",
    ),
    key(
        "solver",
        "step_flying",
        "Paper policy: step while every pad flies or dives [s]. Baseline 1e-9 s (paper §V); valid: > 0.",
    ),
    key(
        "solver",
        "step_contact",
        "Paper policy: step while any pad is in contact [s]. Baseline 1e-10 s (paper §V); valid: > 0.",
    ),
    key(
        "solver",
        "step_jumping",
        "Paper policy: step while any pad is jumping [s]. Baseline 2e-12 s (paper §V); valid: > 0.",
    ),
    key(
        "solver",
        "rtol",
        "Adaptive policy: relative tolerance of the local error [-]. Baseline 1e-6; valid: (0, 1).",
    ),
    key(
        "solver",
        "atol_position",
        "Adaptive policy: absolute tolerance of z [m] (and of the pad heights that θ and φ move). Baseline 1e-13 m (a thousandth of a nm); valid: > 0.",
    ),
    key(
        "solver",
        "atol_velocity",
        "Adaptive policy: absolute tolerance of dz/dt [m/s] (scaled likewise for the rates of θ and φ). Baseline 1e-7 m/s; valid: > 0.",
    ),
    key(
        "solver",
        "max_step",
        "Adaptive policy: largest step [s]. Baseline 1e-7 s; valid: > 0.",
    ),
    key(
        "solver",
        "land_on_cells",
        "Adaptive policy: land steps on the grid's cell edges under each pad, where the interpolant's second derivative jumps (issue 9). Baseline: true.",
    ),
    key(
        "solver",
        "event_tolerance",
        "Event time tolerance, relative to the current step [-]. Baseline 1e-6 (model.md §8); valid: (0, 0.5).",
    ),
    key(
        "solver",
        "locator",
        "Event locator: \"illinois\" (regula falsi on re-integrated steps) or \"bisection\" (halving the step, the paper's). Baseline: illinois.",
    ),
    key(
        "solver",
        "chatter_max_events",
        "Chattering guard: most events allowed inside chatter_window [-]. Baseline 200; valid: >= 1.",
    ),
    key(
        "solver",
        "chatter_window",
        "Chattering guard window [s]. Baseline 1 ns (model.md §8); valid: > 0.",
    ),
    key(
        "solver",
        "start",
        "Initial condition: \"paper\" (level slider at rest, the pad over the highest disk point exactly on the disk) or \"plane\" (every pad on the local disk at its static indentation, at rest). Baseline: paper.",
    ),
];

/// The key `section.name`, if it exists.
#[must_use]
pub fn find(section: &str, name: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.section == section && k.name == name)
}

/// The keys of `section`, comma-separated (for error messages).
#[must_use]
pub fn names_in(section: &str) -> String {
    KEYS.iter()
        .filter(|k| k.section == section)
        .map(|k| k.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A float as TOML: plain decimals between 1e-3 and 1e6, exponent notation outside,
/// always the shortest digits that read back to the same `f64`.
#[must_use]
pub fn format_float(x: f64) -> String {
    if x == 0.0 {
        return "0.0".to_owned();
    }
    if !x.is_finite() {
        return if x.is_nan() {
            "nan".to_owned()
        } else if x > 0.0 {
            "inf".to_owned()
        } else {
            "-inf".to_owned()
        };
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let s = format!("{x}");
        if s.contains('.') { s } else { format!("{s}.0") }
    } else {
        format!("{x:e}")
    }
}

/// A TOML value in the style of [`format_float`], inline.
#[must_use]
pub fn format_value(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(x) => format_float(*x),
        toml::Value::Array(items) => {
            let inner: Vec<String> = items.iter().map(format_value).collect();
            format!("[{}]", inner.join(", "))
        }
        toml::Value::Table(t) => {
            let inner: Vec<String> = t
                .iter()
                .map(|(k, v)| format!("{k} = {}", format_value(v)))
                .collect();
            format!("{{ {} }}", inner.join(", "))
        }
        // Strings (quoted and escaped), integers, booleans, datetimes: TOML's own.
        other => other.to_string(),
    }
}

/// `params` as a commented TOML config: every key with its comment above it, optional
/// keys that are unset commented out with the value in force. It parses back into
/// `params`.
///
/// # Panics
/// Never for a `Params` (its serialisation to TOML cannot fail: every field is a
/// number, a string, a bool or a table of them).
#[must_use]
pub fn params_toml(params: &Params) -> String {
    let table = toml::Table::try_from(params).expect("Params serialises to a TOML table");
    let mut out = String::new();
    out.push_str(
        "# hdi configuration: every parameter of one run, in SI units (m, s, kg, N, Pa, J/m², rad).\n\
         # Print it with `hdi params > run.toml`, edit it, run it with `hdi simulate --config run.toml`.\n\
         # A config may give only some keys: the others keep these baseline values (model.md §10).\n\
         # \"paper\" marks a value the paper prints, \"derived\" one that follows from them, \"chosen\"\n\
         # one the project chose where the paper is silent.\n",
    );
    for section in SECTIONS {
        let values = table.get(section).and_then(toml::Value::as_table);
        let _ = write!(out, "\n[{section}]\n");
        for k in KEYS.iter().filter(|k| k.section == section) {
            for line in wrap(k.doc, 88) {
                let _ = writeln!(out, "# {line}");
            }
            match values.and_then(|t| t.get(k.name)) {
                Some(v) if k.name == "pads" => {
                    // One pad a line, in the order pad 1, 2, 3.
                    out.push_str("pads = [\n");
                    if let Some(items) = v.as_array() {
                        for item in items {
                            let _ = writeln!(out, "    {},", format_value(item));
                        }
                    }
                    out.push_str("]\n");
                }
                Some(v) => {
                    let _ = writeln!(out, "{} = {}", k.name, format_value(v));
                }
                None => {
                    let _ = writeln!(out, "# {} = {}", k.name, derived_value(params, k));
                }
            }
        }
    }
    out
}

/// The value in force of an optional key left unset, as a TOML value to uncomment.
fn derived_value(params: &Params, key: &Key) -> String {
    match (key.section, key.name) {
        ("slider", "inertia_pitch") => format_float(params.slider.pitch_inertia()),
        ("slider", "inertia_roll") => format_float(params.slider.roll_inertia()),
        ("contact", "damping_mass") => format_float(params.slider.mass),
        ("lubricant", "filling_angle") => {
            // model.md §6: φ₀ = √(2h/R).
            format_float((2.0 * params.lubricant.thickness / params.contact.pad_radius).sqrt())
        }
        ("surface", "nx") => grid_size(params).0.to_string(),
        ("surface", "ny") => grid_size(params).1.to_string(),
        ("surface", "path") => "\"disk.npy\"".to_owned(),
        _ => String::new(),
    }
}

/// Greedy word wrap at `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    /// The baseline with every optional field set, so that its TOML has every key.
    fn full() -> Params {
        let mut p = Params::paper_baseline();
        p.slider.inertia_pitch = Some(1e-12);
        p.slider.inertia_roll = Some(1e-12);
        p.lubricant.filling_angle = Some(1e-3);
        p.contact.damping_mass = Some(1e-6);
        p.surface.path = Some("disk.npy".into());
        p.surface.nx = Some(64);
        p.surface.ny = Some(64);
        p
    }

    #[test]
    fn every_field_has_a_comment_and_every_comment_a_field() {
        let table = toml::Table::try_from(full()).unwrap();
        let mut fields = BTreeSet::new();
        for (section, v) in &table {
            for name in v.as_table().unwrap().keys() {
                fields.insert(format!("{section}.{name}"));
            }
        }
        let documented: BTreeSet<String> = KEYS.iter().map(Key::dotted).collect();
        assert_eq!(fields, documented);
        let sections: BTreeSet<&str> = table.keys().map(String::as_str).collect();
        assert_eq!(sections, SECTIONS.into_iter().collect());
        // An optional key is exactly one the baseline leaves out.
        let baseline = toml::Table::try_from(Params::paper_baseline()).unwrap();
        for k in KEYS {
            let present = baseline[k.section].as_table().unwrap().contains_key(k.name);
            assert_eq!(present, !k.optional, "{}", k.dotted());
        }
    }

    #[test]
    fn printed_toml_reads_back_the_same() {
        for p in [Params::paper_baseline(), full()] {
            let text = params_toml(&p);
            let back: Params = toml::from_str(&text).unwrap();
            assert_eq!(back, p);
        }
    }

    #[test]
    fn floats_read_back_exactly() {
        for x in [
            1.6e-6,
            0.3,
            385e9,
            1e-3,
            999_999.5,
            1e6,
            -0.5e-3,
            2e-12,
            10.0,
            0.1 + 0.2,
        ] {
            let s = format_float(x);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(format_float(10.0), "10.0");
        assert_eq!(format_float(1.6e-6), "1.6e-6");
    }

    #[test]
    fn wrap_keeps_every_word_within_the_width() {
        let lines = wrap("a bb ccc dddd eeeee", 8);
        assert_eq!(lines, ["a bb ccc", "dddd", "eeeee"]);
    }
}
