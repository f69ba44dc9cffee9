//! A parameter set as the commented TOML config that `hdi params` prints.

use std::fmt::Write as _;

use crate::{Params, grid_size};

use super::keys::{Key, SECTIONS, keys};
use super::load::table_of;

/// A float as TOML: plain decimals between 1e-3 and 1e6, exponent notation outside,
/// always the shortest digits that read back to the same `f64`
/// ([`crate::format_float`], which the error messages use too).
#[must_use]
pub fn format_float(x: f64) -> String {
    crate::error::format_float(x)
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
#[must_use]
pub fn params_toml(params: &Params) -> String {
    let table = table_of(params);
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
        for k in keys().iter().filter(|k| k.section == section) {
            for line in wrap(&k.doc, 88) {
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
            format_float(hdi_forces::Meniscus::default_filling_angle(
                params.lubricant.thickness,
                params.contact.pad_radius,
            ))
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
        // The keys are the field names of the groups; the config's are serde's.
        let table = toml::Table::try_from(full()).unwrap();
        let mut fields = BTreeSet::new();
        for (section, v) in &table {
            for name in v.as_table().unwrap().keys() {
                fields.insert(format!("{section}.{name}"));
            }
        }
        let documented: BTreeSet<String> = keys().iter().map(Key::dotted).collect();
        assert_eq!(fields, documented);
        let sections: BTreeSet<&str> = table.keys().map(String::as_str).collect();
        assert_eq!(sections, SECTIONS.into_iter().collect());
        // Every comment is a doc, in plain text.
        for k in keys() {
            assert!(
                k.doc.len() > 20 && !k.doc.contains('\\'),
                "{}: {}",
                k.dotted(),
                k.doc
            );
        }
        // The optional keys are exactly the `Option` fields.
        let optional: BTreeSet<String> = keys()
            .iter()
            .filter(|k| k.optional)
            .map(Key::dotted)
            .collect();
        let expected = [
            "slider.inertia_pitch",
            "slider.inertia_roll",
            "lubricant.filling_angle",
            "contact.damping_mass",
            "surface.path",
            "surface.nx",
            "surface.ny",
        ];
        assert_eq!(optional, expected.iter().map(|s| (*s).to_owned()).collect());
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
