//! The one error type of the crate, and the two helpers that keep its messages on one
//! readable line: numbers in their shortest exact form, long values cut.

use hdi_forces::ForcesError;
use hdi_hertz::HertzError;
use hdi_ode::OdeError;
use hdi_surface::SurfaceError;

use crate::summary::PadId;

/// What can stop a run before it starts or while it runs.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SliderError {
    /// A parameter is out of its valid range.
    #[error("{field} = {} is invalid: expected {valid}", format_float(*.value))]
    InvalidParameter {
        /// Dotted name of the field, as in a config file (`slider.mass`).
        field: &'static str,
        /// The value given.
        value: f64,
        /// The valid range (with the figures it works out to, when it depends on other
        /// parameters).
        valid: String,
    },
    /// A count (grid nodes, events, a budget) is out of its valid range.
    #[error("{field} = {value} is invalid: expected {valid}")]
    InvalidCount {
        /// Dotted name of the field.
        field: &'static str,
        /// The value given.
        value: u64,
        /// The valid range.
        valid: &'static str,
    },
    /// Parameters that are each in range but together ask for a run the model cannot
    /// make, or for more work than the run's budget: the message says which keys to
    /// change.
    #[error("{reason}")]
    Conflict {
        /// The dotted keys involved, the one most likely to change first.
        fields: Vec<&'static str>,
        /// What is wrong, with the figures, and what to change.
        reason: String,
    },
    /// A field that the chosen options need is missing.
    #[error("{field} is missing: {reason}")]
    MissingField {
        /// Dotted name of the field.
        field: &'static str,
        /// Why it is needed.
        reason: &'static str,
    },
    /// The pad layout cannot work.
    #[error("bad pad geometry: {reason}")]
    Geometry {
        /// What is wrong.
        reason: &'static str,
    },
    /// The disk grid a run needs is too large to build.
    #[error(
        "the disk grid would be {nx} x {ny} nodes, more than the {max} allowed: shorten \
         solver.duration, lower disk.velocity or surface.lambda_star, or give surface.nx \
         and surface.ny"
    )]
    GridTooLarge {
        /// Columns along X.
        nx: usize,
        /// Rows along Y.
        ny: usize,
        /// The largest node count allowed.
        max: usize,
    },
    /// A height grid read from a file that the model cannot run over (slopes or
    /// curvatures out of range).
    #[error("{}: {reason}", cut(&.path.display().to_string()))]
    BadGrid {
        /// The file.
        path: std::path::PathBuf,
        /// What is wrong, with the figures, and the valid range.
        reason: String,
    },
    /// The run took more steps than its budget, `solver.max_steps`.
    #[error(
        "the run took solver.max_steps = {max_steps} steps by t = {} s of solver.duration = {} s: \
         raise solver.max_steps, or loosen solver.rtol and raise solver.max_step (adaptive policy)",
        format_float(*.t),
        format_float(*.duration)
    )]
    StepBudget {
        /// Time reached \[s\].
        t: f64,
        /// The run's duration \[s\].
        duration: f64,
        /// The budget of steps.
        max_steps: u64,
    },
    /// The run's observer stopped it ([`crate::Observer::on_step`] returned `Break`).
    #[error("the run was stopped by its observer at t = {} s", format_float(*.t))]
    Stopped {
        /// Time reached, the end of the last step taken \[s\].
        t: f64,
    },
    /// Memory for a run's arrays could not be reserved.
    #[error("cannot reserve {} for {what}: {reason}", format_bytes(*.bytes))]
    OutOfMemory {
        /// What was to be stored.
        what: &'static str,
        /// How many bytes.
        bytes: u64,
        /// The allocator's answer.
        reason: String,
    },
    /// The disk surface could not be built or read.
    #[error("disk surface: {0}")]
    Surface(#[from] SurfaceError),
    /// The contact parameters were refused by the Hertz laws.
    #[error("hertz contact: {0}")]
    Hertz(#[from] HertzError),
    /// The meniscus or contact laws refused their parameters.
    #[error("pad forces: {0}")]
    Forces(#[from] ForcesError),
    /// The pads' switching functions changed sign too often: the run chatters.
    #[error("chattering at t = {t:e} s on {pad} ({function}): {count} events within {window:e} s")]
    Chattering {
        /// Time of the last event \[s\].
        t: f64,
        /// The pad whose switching function crossed last.
        pad: PadId,
        /// Which switching function: `lubricant surface`, `disk surface`, `rupture`.
        function: &'static str,
        /// Events counted in the window.
        count: usize,
        /// The window \[s\].
        window: f64,
    },
    /// The state became non-finite (NaN or infinite).
    #[error("the state became non-finite at t = {t:e} s (last regimes of pads 1-3: {regimes})")]
    NonFinite {
        /// Time of the failed step \[s\].
        t: f64,
        /// The pads' regimes then.
        regimes: String,
    },
    /// Any other failure of the integrator.
    #[error("integrator: {0}")]
    Ode(#[source] OdeError),
}

impl SliderError {
    /// An [`SliderError::InvalidParameter`].
    pub(crate) fn invalid(field: &'static str, value: f64, valid: impl Into<String>) -> Self {
        SliderError::InvalidParameter {
            field,
            value,
            valid: valid.into(),
        }
    }

    /// A [`SliderError::Conflict`].
    pub(crate) fn conflict(fields: &[&'static str], reason: impl Into<String>) -> Self {
        SliderError::Conflict {
            fields: fields.to_vec(),
            reason: reason.into(),
        }
    }

    /// True for an error of the input (parameters, files, budgets) rather than of a run
    /// on valid input: what a command line reports with its bad-input exit code.
    #[must_use]
    pub fn is_input(&self) -> bool {
        matches!(
            self,
            SliderError::InvalidParameter { .. }
                | SliderError::InvalidCount { .. }
                | SliderError::Conflict { .. }
                | SliderError::MissingField { .. }
                | SliderError::Geometry { .. }
                | SliderError::GridTooLarge { .. }
                | SliderError::BadGrid { .. }
                | SliderError::StepBudget { .. }
                | SliderError::Surface(
                    SurfaceError::Io { .. }
                        | SurfaceError::Npy { .. }
                        | SurfaceError::NonFiniteHeight { .. }
                )
        )
    }
}

/// A float in its shortest exact form: the fewest digits that read back to the same
/// `f64`, as plain decimals between 1e-3 and 1e6 and in exponent notation outside
/// (`-1e-300`, not three hundred digits), always with a `.` or an exponent so that it
/// reads back as a float (`10.0`, `0.0`, `nan`, `inf`, as TOML writes them).
#[must_use]
pub fn format_float(x: f64) -> String {
    if x == 0.0 {
        return if x.is_sign_negative() { "-0.0" } else { "0.0" }.to_owned();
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

/// A byte count as people read it: `512 B`, `3.20 MB`, `9.66 GB` (powers of 1000, three
/// significant figures).
#[must_use]
pub fn format_bytes(bytes: u64) -> String {
    const UNITS: [&str; 7] = ["B", "kB", "MB", "GB", "TB", "PB", "EB"];
    let mut v = bytes as f64;
    let mut unit = 0;
    while v >= 1000.0 && unit + 1 < UNITS.len() {
        v /= 1000.0;
        unit += 1;
    }
    if unit == 0 {
        format!("{bytes} B")
    } else if v >= 100.0 {
        format!("{v:.0} {}", UNITS[unit])
    } else if v >= 10.0 {
        format!("{v:.1} {}", UNITS[unit])
    } else {
        format!("{v:.2} {}", UNITS[unit])
    }
}

/// The longest value a message echoes whole \[characters\].
pub const MAX_ECHO: usize = 80;

/// A value (a path, an argument, a key) as a message echoes it: on one line, with its
/// control characters escaped (a line break as `\n`), and, past [`MAX_ECHO`]
/// characters, its start and end around `…` and its full length.
#[must_use]
pub fn cut(value: &str) -> String {
    let escaped = escape_controls(value);
    let n = escaped.chars().count();
    if n <= MAX_ECHO {
        return escaped;
    }
    let head: String = escaped.chars().take(MAX_ECHO / 2).collect();
    let tail: String = escaped.chars().skip(n - MAX_ECHO / 4).collect();
    format!("{head}…{tail} ({} characters)", value.chars().count())
}

/// The longest message [`one_line`] leaves whole \[characters\].
pub const MAX_MESSAGE: usize = 2000;

/// A message on one line, as the `hdi` binary prints it and the Python package raises
/// it: line breaks and other control characters escaped, every word longer than a
/// value may be echoed cut ([`cut`]), and the whole cut in its middle past
/// [`MAX_MESSAGE`] characters. The last guard of the one-line rule, whatever a
/// library's message holds.
#[must_use]
pub fn one_line(message: &str) -> String {
    let words: Vec<String> = message
        .split(' ')
        .map(|w| {
            if w.chars().count() > MAX_ECHO || w.contains(char::is_control) {
                cut(w)
            } else {
                w.to_owned()
            }
        })
        .collect();
    let line = words.join(" ");
    let n = line.chars().count();
    if n <= MAX_MESSAGE {
        return line;
    }
    let head: String = line.chars().take(MAX_MESSAGE / 2).collect();
    let tail: String = line.chars().skip(n - MAX_MESSAGE / 2).collect();
    format!("{head} … ({n} characters) … {tail}")
}

/// `s` with its control characters escaped (a line break as `\n`), on one line.
pub(crate) fn escape_controls(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_one_short_line() {
        let long = "a".repeat(50_000_000);
        let m = one_line(&format!("cannot read {long}: no such file\nsecond line"));
        assert!(!m.contains('\n') && m.chars().count() < 300, "{}", m.len());
        assert!(m.starts_with("cannot read aaaa") && m.contains("(50000001 characters)"));
        assert!(m.ends_with("file\\nsecond line"), "{m}");
        assert_eq!(one_line("short and sweet"), "short and sweet");
    }

    #[test]
    fn numbers_are_short_and_exact() {
        assert_eq!(format_float(-1e-300), "-1e-300");
        assert_eq!(format_float(1e300), "1e300");
        assert_eq!(format_float(0.3), "0.3");
        assert_eq!(format_float(10.0), "10.0");
        assert_eq!(format_float(0.0), "0.0");
        assert_eq!(format_float(f64::NAN), "nan");
        assert_eq!(format_float(f64::NEG_INFINITY), "-inf");
        for x in [1.6e-6, 0.1 + 0.2, -0.5e-3, 999_999.5, 1e6, 5e-324, f64::MAX] {
            let back: f64 = format_float(x).parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x}");
        }
        let e = SliderError::invalid("surface.rms", -1e-300, "> 0").to_string();
        assert_eq!(e, "surface.rms = -1e-300 is invalid: expected > 0");
    }

    #[test]
    fn long_values_are_cut_and_control_characters_escaped() {
        assert_eq!(cut("a\nb"), "a\\nb");
        assert_eq!(cut("short"), "short");
        let long = "x".repeat(100_000);
        let c = cut(&long);
        assert!(c.chars().count() < 2 * MAX_ECHO, "{c}");
        assert!(c.ends_with("(100000 characters)"), "{c}");
    }

    #[test]
    fn bytes_read_as_people_read_them() {
        assert_eq!(format_bytes(512), "512 B");
        assert_eq!(format_bytes(3_200_000), "3.20 MB");
        assert_eq!(format_bytes(9_663_676_416), "9.66 GB");
        assert_eq!(format_bytes(123_456_789_012), "123 GB");
        assert_eq!(format_bytes(u64::MAX), "18.4 EB");
    }
}
