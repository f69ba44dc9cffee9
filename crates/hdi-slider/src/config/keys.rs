//! The keys of a config file and their comments, read from the field docs of the
//! parameter groups: the docs a Rust user reads are the comments a config user reads.

use std::sync::LazyLock;

use documented::DocumentedFields;

use crate::params::{
    ContactParams, DiskParams, LubricantParams, SliderParams, SolverParams, SurfaceParams,
    SuspensionParams,
};

/// The sections of a config file (the groups of [`Params`](crate::Params)), in the
/// order of its fields and of `hdi params`.
pub const SECTIONS: [&str; 7] = [
    "slider",
    "suspension",
    "lubricant",
    "contact",
    "disk",
    "surface",
    "solver",
];

/// One key of a config file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Key {
    /// The section (`slider`, `suspension`, …).
    pub section: &'static str,
    /// The key inside its section (`mass`): the field's name.
    pub name: &'static str,
    /// Its comment: the field's doc on one line, as plain text (unit brackets unescaped,
    /// `None` read as "unset").
    pub doc: String,
    /// True for a key that may be left out (an `Option` field): when absent, the value in
    /// force is derived, as the comment says.
    pub optional: bool,
}

impl Key {
    /// The dotted key, `section.name`.
    #[must_use]
    pub fn dotted(&self) -> String {
        format!("{}.{}", self.section, self.name)
    }
}

/// A field doc as a config comment: one line, plain text.
fn plain(doc: &str) -> String {
    doc.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace("\\[", "[")
        .replace("\\]", "]")
        .replace("Unset (`None`)", "Unset")
}

/// The fields of each section: (section, names, docs).
fn sections() -> [(
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
); 7] {
    [
        (
            "slider",
            SliderParams::FIELD_NAMES,
            SliderParams::FIELD_DOCS,
        ),
        (
            "suspension",
            SuspensionParams::FIELD_NAMES,
            SuspensionParams::FIELD_DOCS,
        ),
        (
            "lubricant",
            LubricantParams::FIELD_NAMES,
            LubricantParams::FIELD_DOCS,
        ),
        (
            "contact",
            ContactParams::FIELD_NAMES,
            ContactParams::FIELD_DOCS,
        ),
        ("disk", DiskParams::FIELD_NAMES, DiskParams::FIELD_DOCS),
        (
            "surface",
            SurfaceParams::FIELD_NAMES,
            SurfaceParams::FIELD_DOCS,
        ),
        (
            "solver",
            SolverParams::FIELD_NAMES,
            SolverParams::FIELD_DOCS,
        ),
    ]
}

static KEYS: LazyLock<Vec<Key>> = LazyLock::new(|| {
    // A key is optional when the baseline leaves it out of its TOML: an `Option` field
    // that is `None` there (every `Option` field of the baseline is).
    let baseline = super::load::baseline_table();
    let mut keys = Vec::new();
    for (section, names, docs) in sections() {
        let present = baseline.get(section).and_then(toml::Value::as_table);
        for (&name, &doc) in names.iter().zip(docs) {
            keys.push(Key {
                section,
                name,
                doc: plain(doc),
                optional: present.is_none_or(|t| !t.contains_key(name)),
            });
        }
    }
    keys
});

/// Every key, section by section, in the order of the fields of
/// [`Params`](crate::Params).
#[must_use]
pub fn keys() -> &'static [Key] {
    &KEYS
}

/// The key `section.name` of [`keys`], if it exists.
///
/// ```
/// use hdi_slider::config;
/// assert!(config::find("slider", "inertia_pitch").is_some_and(|k| k.optional));
/// assert!(config::find("slider", "mas").is_none());
/// ```
#[must_use]
pub fn find(section: &str, name: &str) -> Option<&'static Key> {
    keys()
        .iter()
        .find(|k| k.section == section && k.name == name)
}

/// The keys of `section`, comma-separated (for error messages).
pub(crate) fn names_in(section: &str) -> String {
    keys()
        .iter()
        .filter(|k| k.section == section)
        .map(|k| k.name)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;

    /// SI value of `number unit` as the docs write a baseline.
    fn si(number: f64, unit: &str) -> Option<f64> {
        let scale = match unit {
            "" | "-" | "m" | "s" | "kg" | "N" | "rad" | "m/s" | "N/m" | "N s/m" | "N m/rad"
            | "N m s/rad" | "Pa" | "J/m²" => 1.0,
            "mg" => 1e-6,
            "mm" | "mN" | "ms" | "mJ/m²" => 1e-3,
            "µm" => 1e-6,
            "nm" | "ns" => 1e-9,
            "GPa" => 1e9,
            _ => return None,
        };
        Some(number * scale)
    }

    /// The "Baseline …" figure of a doc: a number and its unit, or a word after
    /// "Baseline:".
    enum Stated {
        Number(f64, String),
        Word(String),
    }

    fn stated(doc: &str) -> Option<Stated> {
        let rest = &doc[doc.find("Baseline")? + "Baseline".len()..];
        if let Some(word) = rest.strip_prefix(": ") {
            let w: String = word
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            return Some(Stated::Word(w));
        }
        let mut words = rest.split_whitespace();
        let number: f64 = words.next()?.trim_end_matches([';', ',']).parse().ok()?;
        // The unit, if the next word is one (not a parenthesis or the next clause).
        let unit = words
            .next()
            .map(|w| w.trim_end_matches([';', ',', '.']))
            .filter(|w| si(1.0, w).is_some() && !w.is_empty())
            .unwrap_or("");
        // Two-word units.
        let unit = match (unit, rest.split_whitespace().nth(2)) {
            ("N", Some(w)) if w.starts_with("s/m") => "N s/m",
            ("N", Some(w)) if w.starts_with("m/rad") => "N m/rad",
            ("N", Some("m")) => "N m s/rad",
            (u, _) => u,
        };
        Some(Stated::Number(number, unit.to_owned()))
    }

    /// Every key's doc states its baseline value, and states it right: the figure after
    /// "Baseline", in its unit, is the value `hdi params` prints for the baseline (to
    /// the digits written: 1e-12 relative). This is what keeps the one text of the docs
    /// from drifting from the code's values.
    #[test]
    fn every_stated_baseline_is_the_baseline() {
        let table = super::super::load::baseline_table();
        let mut checked = 0;
        for k in keys() {
            let value = table.get(k.section).and_then(|s| s.get(k.name));
            if k.dotted() == "slider.pads" {
                continue; // three points, checked below
            }
            let Some(stated) = stated(&k.doc) else {
                // Only the optional keys (derived when unset) may state no baseline.
                assert!(k.optional, "{} states no baseline: {}", k.dotted(), k.doc);
                continue;
            };
            match (stated, value) {
                (Stated::Number(n, unit), Some(v)) => {
                    let want = si(n, &unit).unwrap();
                    let got = v
                        .as_float()
                        .or_else(|| v.as_integer().map(|i| i as f64))
                        .unwrap_or_else(|| panic!("{} is not a number", k.dotted()));
                    assert!(
                        (got - want).abs() <= 1e-12 * want.abs(),
                        "{}: doc says {n} {unit} = {want:e}, baseline is {got:e}",
                        k.dotted()
                    );
                }
                (Stated::Word(w), Some(v)) => {
                    let got = match v {
                        toml::Value::String(s) => s.clone(),
                        other => other.to_string(),
                    };
                    assert_eq!(w, got, "{}", k.dotted());
                }
                (_, None) => panic!("{} states a baseline but has none", k.dotted()),
            }
            checked += 1;
        }
        // Every key but the seven optional ones and the pads.
        assert_eq!(checked, keys().len() - 8);
        // The pads: (−0.50, 0), (+0.25, ±0.40) mm.
        let pads_doc = &keys().iter().find(|k| k.name == "pads").unwrap().doc;
        assert!(
            pads_doc.contains("Baseline (−0.50, 0), (+0.25, ±0.40) mm"),
            "{pads_doc}"
        );
        let pads = Params::paper_baseline().slider.pads;
        let mm = [(-0.50, 0.0), (0.25, 0.40), (0.25, -0.40)];
        for (p, (x, y)) in pads.iter().zip(mm) {
            assert!((p.x - x * 1e-3).abs() < 1e-18 && (p.y - y * 1e-3).abs() < 1e-18);
        }
    }
}
