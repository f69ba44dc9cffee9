//! A parameter set from a config file and `KEY=VALUE` overrides.
//!
//! The base set (the baseline, for [`load`]) is serialised to a TOML table; the config
//! file's keys are laid over it, then each override in order; the result is
//! deserialised into [`Params`] and validated. Every key is checked against
//! [`keys`](super::keys) first, so that an unknown key is named with the line it is on.

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::cut;
use crate::{Params, SliderError, SurfaceKind};

use super::error::{ConfigError, Origin};
use super::keys::{self, SECTIONS};

/// One step into a TOML document: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Step {
    Key(String),
    Index(usize),
}

/// One value given by the user: its path, the value, where it came from.
#[derive(Debug, Clone)]
struct Given {
    path: Vec<Step>,
    dotted: String,
    value: toml::Value,
    origin: Origin,
}

/// The parameters of a run: the baseline, overlaid with the config file at `config`
/// (if any), then with each `KEY=VALUE` of `sets` in order, validated.
///
/// # Errors
/// [`ConfigError::ReadConfig`], [`ConfigError::Syntax`], [`ConfigError::SetSyntax`],
/// [`ConfigError::UnknownKey`], [`ConfigError::BadValue`] or [`ConfigError::Invalid`],
/// each naming the key and where it was given.
pub fn load(config: Option<&Path>, sets: &[String]) -> Result<Params, ConfigError> {
    load_over(&Params::paper_baseline(), config, sets, &[])
}

/// As [`load`], leaving out the config file's top-level tables named in `skip` (a
/// study config's `[design]`, which is not a model parameter).
///
/// # Errors
/// As [`load`].
pub fn load_except(
    config: Option<&Path>,
    sets: &[String],
    skip: &[&str],
) -> Result<Params, ConfigError> {
    load_over(&Params::paper_baseline(), config, sets, skip)
}

/// As [`load_except`], over `base` instead of the baseline: the keys that the config
/// and `sets` leave out keep `base`'s values.
///
/// # Errors
/// As [`load`].
pub fn load_over(
    base: &Params,
    config: Option<&Path>,
    sets: &[String],
    skip: &[&str],
) -> Result<Params, ConfigError> {
    let base = table_of(base);
    let mut given = Vec::new();
    if let Some(path) = config {
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::ReadConfig {
            path: path.to_owned(),
            source,
        })?;
        given.extend(file_values(path, &text, skip)?);
    }
    for arg in sets {
        given.push(set_value(arg)?);
    }
    let params = merge(&base, &given)?;
    params.validate().map_err(|e| invalid(e, &given))?;
    if params.surface.kind == SurfaceKind::File {
        // A height file that cannot be read is bad input: say so before any run.
        if let Some(p) = &params.surface.path
            && let Err(source) = std::fs::metadata(p)
        {
            return Err(ConfigError::BadValue {
                key: "surface.path".to_owned(),
                origin: origin_of("surface.path", &given),
                message: format!("cannot read {}: {source}", cut(&p.display().to_string())),
            });
        }
    }
    Ok(params)
}

/// `KEY=VALUE` overrides that turn `base` into `params`: one for each key whose value
/// differs, in the order of the TOML tables. A preset (such as
/// [`Params::paper_calibrated`]) is applied over the baseline this way, so its values
/// cannot drift from the library's.
#[must_use]
pub fn sets_between(base: &Params, params: &Params) -> Vec<String> {
    let base = table_of(base);
    let other = table_of(params);
    let mut out = Vec::new();
    for (section, value) in &other {
        let (Some(inner), Some(base_inner)) = (
            value.as_table(),
            base.get(section).and_then(toml::Value::as_table),
        ) else {
            continue;
        };
        for (key, v) in inner {
            if base_inner.get(key) != Some(v) {
                out.push(format!("{section}.{key}={v}"));
            }
        }
    }
    out
}

/// A parameter set as a TOML table. The seed is a TOML integer up to 2^63 − 1 and,
/// past TOML's integers, a string of its digits (which the seed's deserializer reads).
pub(crate) fn table_of(params: &Params) -> toml::Table {
    // Every other field is a number, a string, a bool, an array or a table of them, and
    // the `Option`s that are `None` are left out: the serialisation cannot fail.
    let mut p = params.clone();
    p.surface.seed = 0;
    let mut table = toml::Table::try_from(&p).unwrap_or_default();
    if let Some(surface) = table.get_mut("surface").and_then(toml::Value::as_table_mut) {
        let seed = params.surface.seed;
        let value = i64::try_from(seed).map_or_else(
            |_| toml::Value::String(seed.to_string()),
            toml::Value::Integer,
        );
        surface.insert("seed".to_owned(), value);
    }
    table
}

/// The baseline as a TOML table.
pub(crate) fn baseline_table() -> toml::Table {
    table_of(&Params::paper_baseline())
}

/// Lays `given` over `base` and deserialises; a failure is pinned on the first value
/// that fails alone over `base`.
fn merge(base: &toml::Table, given: &[Given]) -> Result<Params, ConfigError> {
    let mut table = base.clone();
    for g in given {
        put(&mut table, g)?;
    }
    match toml::Value::Table(table).try_into::<Params>() {
        Ok(p) => Ok(p),
        Err(all) => {
            for g in given {
                let mut alone = base.clone();
                put(&mut alone, g)?;
                if let Err(e) = toml::Value::Table(alone).try_into::<Params>() {
                    return Err(ConfigError::BadValue {
                        key: g.dotted.clone(),
                        origin: Some(g.origin.clone()),
                        message: enum_message(base, g).unwrap_or_else(|| message(e.message())),
                    });
                }
            }
            Err(ConfigError::BadValue {
                key: "(config)".to_owned(),
                origin: None,
                message: message(all.message()),
            })
        }
    }
}

/// Puts one value at its path into `table`, creating the key if it is absent (an
/// optional key the baseline leaves out); below a key (`slider.pads[0].x`) only what
/// the baseline has may be set.
fn put(table: &mut toml::Table, g: &Given) -> Result<(), ConfigError> {
    let mut root = toml::Value::Table(std::mem::take(table));
    let result = put_at(&mut root, &g.path, 0, g.value.clone());
    if let toml::Value::Table(t) = root {
        *table = t;
    }
    result.map_err(|valid| ConfigError::UnknownKey {
        key: g.dotted.clone(),
        origin: Some(g.origin.clone()),
        valid,
    })
}

/// [`put`] one level down: `path[0]` into `here`, at depth `depth` (0: the section).
/// The error is what would have been valid.
fn put_at(
    here: &mut toml::Value,
    path: &[Step],
    depth: usize,
    new: toml::Value,
) -> Result<(), String> {
    let Some((step, rest)) = path.split_first() else {
        *here = new;
        return Ok(());
    };
    match (&mut *here, step) {
        (toml::Value::Table(t), Step::Key(k)) => {
            if rest.is_empty() && (depth < 2 || t.contains_key(k)) {
                t.insert(k.clone(), new);
                return Ok(());
            }
            if let Some(v) = t.get_mut(k) {
                return put_at(v, rest, depth + 1, new);
            }
        }
        (toml::Value::Array(a), Step::Index(i)) => {
            if let Some(v) = a.get_mut(*i) {
                return put_at(v, rest, depth + 1, new);
            }
        }
        _ => {}
    }
    Err(expected(here, step))
}

/// What is valid in `here` where `step` is not: the keys of a table, the indices of an
/// array.
fn expected(here: &toml::Value, step: &Step) -> String {
    match (here, step) {
        (toml::Value::Table(t), Step::Key(_)) => {
            let names = t.keys().cloned().collect::<Vec<_>>().join(", ");
            format!("one of {names}")
        }
        (toml::Value::Array(a), Step::Index(_)) => {
            format!("an index 0 to {}", a.len().saturating_sub(1))
        }
        (toml::Value::Array(a), Step::Key(_)) => {
            format!("an index [0] to [{}]", a.len().saturating_sub(1))
        }
        (toml::Value::Table(_), Step::Index(_)) => "a key, not an index".to_owned(),
        _ => "no key below a single value".to_owned(),
    }
}

/// The value at the dotted `key` of `params` (`surface.rms`, `slider.pads[0].x`), as a
/// config holds it: SI numbers, the enums by name, `slider.pads` an array of tables;
/// `None` for an optional key left unset. A `surface.seed` past TOML's integers
/// (2^63 − 1) is the string of its digits, as in a config. The key is read by the
/// parser of `--set`, so that what can be set can be read back under the same name.
///
/// ```
/// use hdi_slider::{Params, config};
/// let p = Params::paper_baseline();
/// assert_eq!(config::get(&p, "surface.rms")?, Some(toml::Value::Float(1e-9)));
/// assert!(config::get(&p, "slider.pads[0].x")?.is_some());
/// let e = config::get(&p, "slider.pads[7].x").unwrap_err().to_string();
/// assert_eq!(e, "unknown key slider.pads[7].x: expected an index 0 to 2");
/// # Ok::<(), config::ConfigError>(())
/// ```
///
/// # Errors
/// [`ConfigError::UnknownKey`] with what is valid there, as `--set` would name it.
pub fn get(params: &Params, key: &str) -> Result<Option<toml::Value>, ConfigError> {
    let key = key.trim();
    let path = known_path(key, None)?;
    let root = toml::Value::Table(table_of(params));
    let mut here = &root;
    for (depth, step) in path.iter().enumerate() {
        let next = match (here, step) {
            (toml::Value::Table(t), Step::Key(k)) => t.get(k),
            (toml::Value::Array(a), Step::Index(i)) => a.get(*i),
            _ => None,
        };
        match next {
            Some(v) => here = v,
            // An optional key left unset: known, and nothing deeper asked.
            None if depth == 1 && path.len() == 2 => return Ok(None),
            None => {
                return Err(ConfigError::UnknownKey {
                    key: key.to_owned(),
                    origin: None,
                    valid: expected(here, step),
                });
            }
        }
    }
    Ok(Some(here.clone()))
}

/// The path of the dotted `key` given at `origin`, checked to start with a section
/// and a key of [`keys::keys`].
fn known_path(key: &str, origin: Option<&Origin>) -> Result<Vec<Step>, ConfigError> {
    let unknown = |valid: String| ConfigError::UnknownKey {
        key: key.to_owned(),
        origin: origin.cloned(),
        valid,
    };
    let path = parse_path(key).ok_or_else(|| {
        unknown("a dotted key such as surface.rms or slider.pads[0].x".to_owned())
    })?;
    if path.len() < 2 {
        return Err(unknown(format!(
            "section.key, a section one of {}",
            SECTIONS.join(", ")
        )));
    }
    check_known(&path, key, origin)?;
    Ok(path)
}

/// `params` with the optional `key` left unset (`slider.inertia_pitch`,
/// `contact.damping_mass`, …): its value is then derived, as the key's comment says.
/// The key is read by the parser of `--set`; the result is validated as
/// [`load_over`]'s is.
///
/// ```
/// use hdi_slider::{Params, config};
/// let fitted = Params::paper_fitted();
/// assert!(fitted.contact.damping_mass.is_some());
/// let derived = config::unset(&fitted, "contact.damping_mass")?;
/// assert_eq!(derived.contact.damping_mass, None);
/// let e = config::unset(&fitted, "slider.mass").unwrap_err().to_string();
/// assert!(e.starts_with("slider.mass: only an optional key can be unset"), "{e}");
/// # Ok::<(), config::ConfigError>(())
/// ```
///
/// # Errors
/// [`ConfigError::UnknownKey`] as [`get`] gives it, [`ConfigError::BadValue`] for a key
/// that is not optional (a value inside one, such as `slider.pads[0].x`, included), and
/// [`ConfigError::Invalid`] for a set that the model then refuses.
pub fn unset(params: &Params, key: &str) -> Result<Params, ConfigError> {
    let key = key.trim();
    let path = known_path(key, None)?;
    let bad = |message: String| ConfigError::BadValue {
        key: key.to_owned(),
        origin: None,
        message,
    };
    let (Some(Step::Key(section)), Some(Step::Key(name)), 2) =
        (path.first(), path.get(1), path.len())
    else {
        return Err(bad(
            "only an optional key can be unset, not a value inside one".to_owned(),
        ));
    };
    if !keys::find(section, name).is_some_and(|k| k.optional) {
        return Err(bad(format!(
            "only an optional key can be unset (its value is then derived), and {key} is \
             not one: give it a value"
        )));
    }
    let mut table = table_of(params);
    if let Some(t) = table.get_mut(section).and_then(toml::Value::as_table_mut) {
        t.remove(name);
    }
    let unset = toml::Value::Table(table)
        .try_into::<Params>()
        .map_err(|e| bad(message(e.message())))?;
    unset.validate().map_err(|e| invalid(e, &[]))?;
    Ok(unset)
}

/// Checks that `path` starts with a section and a key of [`keys::keys`].
fn check_known(path: &[Step], dotted: &str, origin: Option<&Origin>) -> Result<(), ConfigError> {
    let unknown = |valid: String| ConfigError::UnknownKey {
        key: dotted.to_owned(),
        origin: origin.cloned(),
        valid,
    };
    let section = match path.first() {
        Some(Step::Key(s)) if SECTIONS.contains(&s.as_str()) => s,
        _ => {
            return Err(unknown(format!(
                "a key in one of the sections {} (e.g. surface.rms)",
                SECTIONS.join(", ")
            )));
        }
    };
    match path.get(1) {
        Some(Step::Key(name)) if keys::find(section, name).is_some() => Ok(()),
        _ => Err(unknown(format!(
            "a key of [{section}]: {}",
            keys::names_in(section)
        ))),
    }
}

/// Parses a dotted key with optional indices: `slider.pads[0].x`.
fn parse_path(key: &str) -> Option<Vec<Step>> {
    let mut path = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() {
            return None;
        }
        path.push(Step::Key(name.to_owned()));
        while !rest.is_empty() {
            let close = rest.find(']')?;
            let index = rest.get(1..close)?.trim().parse().ok()?;
            path.push(Step::Index(index));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return None;
            }
        }
    }
    Some(path)
}

/// One `--set KEY=VALUE`: the value is read as a TOML value (`1e-9`, `true`,
/// `"random"`), or taken as a bare string when it is not one (`random`, `adaptive`).
/// An argument with a line break (or another control character) is refused: TOML
/// would read what follows the break as more keys, or drop it.
fn set_value(arg: &str) -> Result<Given, ConfigError> {
    if arg.chars().any(char::is_control) {
        return Err(ConfigError::SetSyntax {
            arg: arg.to_owned(),
            reason: "a line break or another control character in it: give each KEY=VALUE \
                     its own --set, on one line",
        });
    }
    let bad = || ConfigError::SetSyntax {
        arg: arg.to_owned(),
        reason: "expected KEY=VALUE, e.g. --set surface.rms=1.5e-9",
    };
    let (key, raw) = arg.split_once('=').ok_or_else(bad)?;
    let key = key.trim();
    let raw = raw.trim();
    if key.is_empty() || raw.is_empty() {
        return Err(bad());
    }
    let origin = Origin::Set(arg.to_owned());
    let path = known_path(key, Some(&origin))?;
    // One value and nothing else: `v = 1, w = 2` is not a TOML table of one key.
    let value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .filter(|t| t.len() == 1)
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_owned()));
    Ok(Given {
        path,
        dotted: key.to_owned(),
        value,
        origin,
    })
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// The values of a config file: one per key of a section (an array such as
/// `slider.pads` is one value), with their lines.
fn file_values(path: &Path, text: &str, skip: &[&str]) -> Result<Vec<Given>, ConfigError> {
    let syntax = |e: toml::de::Error| ConfigError::Syntax {
        path: path.to_owned(),
        line: e.span().map_or(1, |s| line_of(text, s.start)),
        message: syntax_message(e.message()),
    };
    let table: toml::Table = toml::from_str(text).map_err(syntax)?;
    let lines = key_lines(text).map_err(syntax)?;
    let origin = |dotted: &str| Origin::File {
        path: path.to_owned(),
        line: lines.get(dotted).copied().unwrap_or(1),
    };
    let mut out = Vec::new();
    for (section, v) in table.iter().filter(|(k, _)| !skip.contains(&k.as_str())) {
        let Some(inner) = v.as_table() else {
            let path_ = vec![Step::Key(section.clone())];
            check_known(&path_, section, Some(&origin(section)))?;
            return Err(ConfigError::BadValue {
                key: section.clone(),
                origin: Some(origin(section)),
                message: format!("expected a table [{section}] of keys"),
            });
        };
        for (name, value) in inner {
            let dotted = format!("{section}.{name}");
            let steps = vec![Step::Key(section.clone()), Step::Key(name.clone())];
            check_known(&steps, &dotted, Some(&origin(&dotted)))?;
            out.push(Given {
                path: steps,
                origin: origin(&dotted),
                dotted,
                value: value.clone(),
            });
        }
    }
    // In file order, so that the first bad key reported is the first in the file.
    out.sort_by_key(|g| match &g.origin {
        Origin::File { line, .. } => *line,
        Origin::Set(_) => usize::MAX,
    });
    Ok(out)
}

/// The line of every `section` and `section.key` of a TOML document.
fn key_lines(text: &str) -> Result<BTreeMap<String, usize>, toml::de::Error> {
    let doc = toml::de::DeTable::parse(text)?;
    let mut lines = BTreeMap::new();
    for (section, value) in doc.get_ref() {
        let s: &str = section.get_ref();
        lines.insert(s.to_owned(), line_of(text, section.span().start));
        if let Some(inner) = value.get_ref().as_table() {
            for (name, _) in inner {
                let n: &str = name.get_ref();
                lines.insert(format!("{s}.{n}"), line_of(text, name.span().start));
            }
        }
    }
    Ok(lines)
}

/// Where the user gave `field` (the last such value wins, as in the merge), matching
/// `slider.pads[0].x` to `slider.pads` too.
fn origin_of(field: &str, given: &[Given]) -> Option<Origin> {
    given
        .iter()
        .rev()
        .find(|g| {
            field == g.dotted
                || field.starts_with(&g.dotted) && field[g.dotted.len()..].starts_with(['.', '['])
                || g.dotted.starts_with(field) && g.dotted[field.len()..].starts_with(['.', '['])
        })
        .map(|g| g.origin.clone())
}

/// A validation error, with where its field was given: for an error of several keys,
/// where the last of them was given (a `--set` after the config, a later line).
fn invalid(e: SliderError, given: &[Given]) -> ConfigError {
    let latest = |fields: &[&str]| {
        given
            .iter()
            .rev()
            .find(|g| {
                fields
                    .iter()
                    .any(|f| origin_of(f, std::slice::from_ref(g)).is_some())
            })
            .map(|g| g.origin.clone())
    };
    let origin = match &e {
        SliderError::InvalidParameter { field, .. }
        | SliderError::InvalidCount { field, .. }
        | SliderError::MissingField { field, .. } => origin_of(field, given),
        SliderError::Geometry { .. } => origin_of("slider.pads", given),
        SliderError::Conflict { fields, .. } => latest(fields),
        SliderError::GridTooLarge { .. } => latest(&crate::limits::GRID_KEYS),
        _ => None,
    };
    ConfigError::Invalid { origin, source: e }
}

/// For a value that is not a string given to a key whose value is a word (an enum
/// such as `solver.policy`), the message of that value as a word: serde's list of the
/// words it takes, rather than "invalid type: unit variant".
fn enum_message(base: &toml::Table, g: &Given) -> Option<String> {
    let mut at = base.get(match g.path.first()? {
        Step::Key(k) => k.as_str(),
        Step::Index(_) => return None,
    })?;
    for step in &g.path[1..] {
        at = match step {
            Step::Key(k) => at.get(k.as_str())?,
            Step::Index(i) => at.get(*i)?,
        };
    }
    if !at.is_str() || g.value.is_str() {
        return None;
    }
    let mut alone = base.clone();
    let word = Given {
        value: toml::Value::String(super::print::format_value(&g.value)),
        ..g.clone()
    };
    put(&mut alone, &word).ok()?;
    let e = toml::Value::Table(alone).try_into::<Params>().err()?;
    Some(message(e.message()))
}

/// A message on one line.
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A parser's message on one line, a long value in it cut (the message's end, which
/// says what was expected, kept).
fn message(s: &str) -> String {
    const MAX: usize = 240;
    let line = shortest_floats(&one_line(s));
    let n = line.chars().count();
    if n <= MAX {
        return crate::error::escape_controls(&line);
    }
    let head: String = line.chars().take(MAX / 2).collect();
    let tail: String = line.chars().skip(n - MAX / 2).collect();
    crate::error::escape_controls(&format!("{head} … ({n} characters) … {tail}"))
}

/// serde's "floating point `1000…0.0`" (every digit of the float) in its shortest
/// exact form, `1e300`.
fn shortest_floats(s: &str) -> String {
    const MARK: &str = "floating point `";
    let mut out = String::new();
    let mut rest = s;
    while let Some(at) = rest.find(MARK) {
        let start = at + MARK.len();
        out.push_str(&rest[..start]);
        rest = &rest[start..];
        if let Some(end) = rest.find('`')
            && let Ok(x) = rest[..end].parse::<f64>()
        {
            out.push_str(&crate::error::format_float(x));
            rest = &rest[end..];
        }
    }
    out.push_str(rest);
    out
}

/// A TOML syntax error on one line, with how to write a seed past TOML's integers.
fn syntax_message(s: &str) -> String {
    let m = message(s);
    if m.contains("integer") || m.contains("number") || m.contains("too large") {
        format!(
            "{m} (TOML integers stop at 2^63 - 1: write a larger surface.seed as a string, \
             seed = \"18446744073709551615\")"
        )
    } else {
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sets(args: &[&str]) -> Vec<String> {
        args.iter().map(|s| (*s).to_owned()).collect()
    }

    #[test]
    fn the_calibrated_preset_as_sets_gives_the_calibrated_params() {
        let sets = sets_between(&Params::paper_baseline(), &Params::paper_calibrated());
        assert_eq!(sets.len(), 3, "{sets:?}");
        assert_eq!(load(None, &sets).unwrap(), Params::paper_calibrated());
        assert!(sets_between(&Params::paper_baseline(), &Params::paper_baseline()).is_empty());
    }

    #[test]
    fn no_input_is_the_baseline() {
        assert_eq!(load(None, &[]).unwrap(), Params::paper_baseline());
    }

    #[test]
    fn sets_take_toml_values_and_bare_words() {
        let p = load(
            None,
            &sets(&[
                "surface.rms=1.5e-9",
                "solver.policy=adaptive",
                "surface.kind=\"sinusoidal\"",
                "solver.land_on_cells=false",
                "surface.seed=7",
                "suspension.stiffness=25",
                "slider.pads[1].y=0.45e-3",
                "slider.inertia_pitch=1e-12",
            ]),
        )
        .unwrap();
        assert_eq!(p.surface.rms.to_bits(), 1.5e-9f64.to_bits());
        assert_eq!(p.solver.policy, crate::Policy::Adaptive);
        assert_eq!(p.surface.kind, SurfaceKind::Sinusoidal);
        assert!(!p.solver.land_on_cells);
        assert_eq!(p.surface.seed, 7);
        // An integer is taken for a float key.
        assert_eq!(p.suspension.stiffness.to_bits(), 25f64.to_bits());
        assert_eq!(p.slider.pads[1].y.to_bits(), 0.45e-3f64.to_bits());
        assert_eq!(p.slider.inertia_pitch, Some(1e-12));
    }

    #[test]
    fn later_sets_win() {
        let p = load(None, &sets(&["disk.velocity=5", "disk.velocity=20"])).unwrap();
        assert_eq!(p.disk.velocity.to_bits(), 20f64.to_bits());
    }

    #[test]
    fn paths_parse() {
        assert_eq!(
            parse_path("slider.pads[2].x"),
            Some(vec![
                Step::Key("slider".into()),
                Step::Key("pads".into()),
                Step::Index(2),
                Step::Key("x".into()),
            ])
        );
        assert_eq!(parse_path("a..b"), None);
        assert_eq!(parse_path("a[x]"), None);
        assert_eq!(parse_path("a[1]b"), None);
    }

    #[test]
    fn bad_keys_and_values_are_named() {
        let e = load(None, &sets(&["slider.mas=1"])).unwrap_err();
        assert!(matches!(e, ConfigError::UnknownKey { .. }));
        assert!(
            e.to_string().contains("slider.mas") && e.to_string().contains("mass"),
            "{e}"
        );

        let e = load(None, &sets(&["slider.pads[5].x=0"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("slider.pads[5].x") && e.contains("0 to 2"),
            "{e}"
        );

        let e = load(None, &sets(&["slider.pads[0].z=0"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("slider.pads[0].z") && e.contains("x, y"), "{e}");

        let e = load(None, &sets(&["solver.policy=fast"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("solver.policy") && e.contains("adaptive"), "{e}");

        let e = load(None, &sets(&["slider.mass=heavy"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("slider.mass"), "{e}");

        let e = load(None, &sets(&["slider.mass=-1"])).unwrap_err();
        assert!(matches!(e, ConfigError::Invalid { .. }));
        let e = e.to_string();
        assert!(
            e.contains("slider.mass") && e.contains("> 0") && e.contains("--set"),
            "{e}"
        );

        let e = load(None, &sets(&["nonsense"])).unwrap_err();
        assert!(matches!(e, ConfigError::SetSyntax { .. }));
    }

    #[test]
    fn file_keys_carry_their_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.toml");
        std::fs::write(
            &path,
            "[slider]\nmass = 2e-6\n\n[solver]\nduration = 1e-4\nsettle = 0\n",
        )
        .unwrap();
        let e = load(Some(&path), &[]).unwrap_err().to_string();
        assert!(
            e.contains("run.toml:6") && e.contains("solver.settle") && e.contains("settle_time"),
            "{e}"
        );

        std::fs::write(&path, "[slider]\nmass = 2e-6\n[surface]\nrms = -1e-9\n").unwrap();
        let e = load(Some(&path), &[]).unwrap_err().to_string();
        assert!(e.contains("run.toml:4") && e.contains("surface.rms"), "{e}");

        std::fs::write(&path, "slider.mass = \"x\"\n").unwrap();
        let e = load(Some(&path), &[]).unwrap_err().to_string();
        assert!(e.contains("run.toml:1") && e.contains("slider.mass"), "{e}");

        std::fs::write(
            &path,
            "[slider]\nmass = 2e-6\n[solver]\nduration = 1e-4\nsettle_time = 1e-5\n",
        )
        .unwrap();
        let p = load(Some(&path), &sets(&["slider.mass=3e-6"])).unwrap();
        assert_eq!(p.slider.mass.to_bits(), 3e-6f64.to_bits());
        assert_eq!(p.solver.duration.to_bits(), 1e-4f64.to_bits());

        std::fs::write(&path, "[slider\nmass = 1\n").unwrap();
        let e = load(Some(&path), &[]).unwrap_err();
        assert!(matches!(e, ConfigError::Syntax { line: 1, .. }), "{e}");
        assert!(!e.to_string().contains('\n'));
    }
}
