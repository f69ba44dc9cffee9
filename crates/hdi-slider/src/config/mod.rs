//! Config files of a run (feature `config`): the dotted keys of [`Params`](crate::Params), TOML laid
//! over a parameter set with errors that name the key and the line, and the commented
//! TOML that lists every key.
//!
//! - [`keys`]: every key, its comment (the field's doc: one text for the API docs and
//!   the config), and whether it may be left unset; [`find`] one of them.
//! - [`load`], [`load_over`]: a parameter set from a config file and `KEY=VALUE`
//!   overrides, validated; [`sets_between`] the overrides that turn one set into another;
//!   [`get`] the value at one dotted key, read by the same parser, and [`unset`] an
//!   optional key left unset.
//! - [`params_toml`]: a parameter set as a commented config file that reads back to it.
//! - [`ConfigError`], [`Origin`]: what is wrong and where it was given, on one line.
//!
//! Keys are `section.name` (`surface.rms`), with indices into arrays
//! (`slider.pads[0].x`); values are SI, as TOML values (`1.5e-9`, `true`, `"random"`)
//! or bare words for the enums (`adaptive`).
//!
//! ```
//! use hdi_slider::config::{load, params_toml};
//! let p = load(None, &["surface.rms=1.5e-9".into(), "solver.policy=adaptive".into()])?;
//! assert_eq!(p.surface.rms, 1.5e-9);
//! assert!(params_toml(&p).contains("rms = 1.5e-9"));
//! let e = load(None, &["slider.mas=1".into()]).unwrap_err().to_string();
//! assert!(e.starts_with("--set slider.mas=1: unknown key slider.mas: expected a key of [slider]"));
//! # Ok::<(), hdi_slider::config::ConfigError>(())
//! ```

mod error;
mod keys;
mod load;
mod print;

pub use error::{ConfigError, Origin};
pub use keys::{Key, SECTIONS, find, keys};
pub use load::{get, load, load_except, load_over, sets_between, unset};
pub use print::{format_float, format_value, params_toml};
