//! A study config file read whole (feature `config`): its `[design]` (display units)
//! and its model tables (SI, over a preset and with `--set` overrides), every run of
//! the design checked before any runs. The `hdi` binary and the Python package read
//! study configs through this one function, so that both refuse the same input with the
//! same words.

use std::path::Path;

use hdi_slider::Params;
use hdi_slider::config::{self, ConfigError, Origin};

use crate::{Design, RunSpec, Shard, StudyError, factor_key, run_params, share_surface};

/// The name of the design's table in a study config.
pub const DESIGN_TABLE: &str = "design";

/// A study config: its design, its runs, and the model parameters its other tables
/// give.
#[derive(Debug, Clone)]
pub struct StudyConfig {
    /// The design of runs (SI).
    pub design: Design,
    /// Its runs.
    pub runs: Vec<RunSpec>,
    /// The model parameters every run starts from.
    pub params: Params,
}

/// Why a study config cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum StudyConfigError {
    /// The file, a model table, a `--set` or a level of the design: bad input, with
    /// the key, where it was given, and the valid range.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The design itself cannot give its runs (too many runs, a bad factor).
    #[error(transparent)]
    Study(#[from] StudyError),
}

/// Reads the study config at `path`: its model tables over `Params::paper_baseline()`
/// with `preset_sets` and then `user_sets` laid over them (each `KEY=VALUE`, SI), leaving
/// out the top-level tables `skip` besides `[design]` (a search config's `[search]`).
///
/// A factor that the design varies may not be set by a model table or a user's set:
/// the design would silently win. A preset may hold it (the design's values replace
/// the preset's as they replace the baseline's: `--preset calibrated` over Table I's
/// design is a study of the preset's other parameters). With `shared_surface`, the
/// runs' disk is sized for the largest run. Every run's parameters are then
/// validated, so that a level the model cannot run is bad input before any work, not
/// a thousand failed runs.
///
/// # Errors
/// [`StudyConfigError::Config`] for the file, its model tables, a set, a factor set
/// twice and a run the model cannot run; [`StudyConfigError::Study`] for a design that
/// cannot give its runs.
pub fn load_study_config(
    path: &Path,
    preset_sets: &[String],
    user_sets: &[String],
    skip: &[&str],
) -> Result<StudyConfig, StudyConfigError> {
    let sets: Vec<String> = preset_sets.iter().chain(user_sets).cloned().collect();
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::ReadConfig {
        path: path.to_owned(),
        source,
    })?;
    // The model tables first: a file that is not TOML is reported as such.
    let skipped: Vec<&str> = std::iter::once(DESIGN_TABLE)
        .chain(skip.iter().copied())
        .collect();
    let mut params = config::load_except(Some(path), &sets, &skipped)?;
    let design = Design::from_toml_str(&text).map_err(|e| match e {
        StudyError::ConfigParse { line, message } => {
            StudyConfigError::Config(ConfigError::BadValue {
                key: DESIGN_TABLE.to_owned(),
                origin: Some(Origin::File {
                    path: path.to_owned(),
                    line,
                }),
                message,
            })
        }
        other => StudyConfigError::Study(other),
    })?;
    let table: toml::Table = toml::from_str(&text).unwrap_or_default();
    for f in design.sets() {
        let key = factor_key(f);
        let (section, name) = key.split_once('.').unwrap_or((key, ""));
        let in_file = table
            .get(section)
            .and_then(toml::Value::as_table)
            .is_some_and(|t| t.contains_key(name));
        let in_set = user_sets
            .iter()
            .rev()
            .find(|s| s.split_once('=').is_some_and(|(k, _)| k.trim() == key));
        let origin = match (in_set, in_file) {
            (Some(s), _) => Some(Origin::Set(s.clone())),
            (None, true) => Some(Origin::File {
                path: path.to_owned(),
                line: line_of_key(&text, section, name),
            }),
            (None, false) => None,
        };
        if let Some(origin) = origin {
            return Err(ConfigError::BadValue {
                key: key.to_owned(),
                origin: Some(origin),
                message: format!(
                    "the design sets {f} in every run, so {key} here would be ignored: leave \
                     it out of the config's tables and --set (design.fixed fixes a factor)"
                ),
            }
            .into());
        }
    }
    let runs = design.runs()?;
    if design.shared_surface() {
        share_surface(&mut params, &runs);
    }
    for spec in &runs {
        if let Err(e) = run_params(&params, spec).validate() {
            return Err(ConfigError::BadValue {
                key: DESIGN_TABLE.to_owned(),
                origin: Some(Origin::File {
                    path: path.to_owned(),
                    line: line_of_key(&text, DESIGN_TABLE, "kind").max(1),
                }),
                message: format!("run {} of the design: {e}", spec.index),
            }
            .into());
        }
    }
    Ok(StudyConfig {
        design,
        runs,
        params,
    })
}

/// How a caller names a study's shard and thread arguments in its messages: the
/// command line's flags ([`ArgNames::CLI`]) or a function's keyword arguments.
#[derive(Debug, Clone, Copy)]
pub struct ArgNames {
    /// The shard argument when it reads the Slurm array (`--shard slurm`).
    pub shard_slurm: &'static str,
    /// How to give a shard by hand (`--shard K/N`).
    pub shard_by_hand: &'static str,
    /// What the message of an array that is not a whole range adds after
    /// `shard_by_hand` (where the caller's deployment passes it), or nothing.
    pub shard_note: &'static str,
    /// The thread-count argument (`--threads`).
    pub threads: &'static str,
    /// How to give a thread count by hand (`--threads N`).
    pub threads_by_hand: &'static str,
}

impl ArgNames {
    /// The `hdi study` command line's flags.
    pub const CLI: ArgNames = ArgNames {
        shard_slurm: "--shard slurm",
        shard_by_hand: "--shard K/N",
        shard_note: " (deploy/slurm/ passes it)",
        threads: "--threads",
        threads_by_hand: "--threads N",
    };
}

/// The shard of a study argument: `K/N`, or `slurm` for a job array's environment: task
/// (ID − MIN)/STEP of COUNT, refused unless the array is whole (COUNT tasks from MIN to
/// MAX by STEP), so that a resubmission of some tasks (`--array=3,7`) cannot take
/// another shard than its own.
///
/// # Errors
/// [`StudyConfigError::Study`] for a `K/N` that is not a shard;
/// [`StudyConfigError::Config`] for a Slurm environment that names no shard.
pub fn shard_arg(arg: &str, names: &ArgNames) -> Result<Shard, StudyConfigError> {
    if arg != "slurm" {
        return Ok(arg.parse()?);
    }
    let bad = |message: String| ConfigError::BadValue {
        key: names.shard_slurm.into(),
        origin: None,
        message,
    };
    let by_hand = names.shard_by_hand;
    let var = |name: &str, default: Option<usize>| -> Result<usize, ConfigError> {
        match std::env::var(name) {
            Ok(v) => v.trim().parse().map_err(|_| {
                bad(format!(
                    "{name} is `{v}`, not a number: run inside a Slurm job array (sbatch \
                     --array), or give {by_hand}"
                ))
            }),
            Err(_) => default.ok_or_else(|| {
                bad(format!(
                    "{name} is not set: run inside a Slurm job array (sbatch --array), or \
                     give {by_hand}"
                ))
            }),
        }
    };
    let id = var("SLURM_ARRAY_TASK_ID", None)?;
    let min = var("SLURM_ARRAY_TASK_MIN", None)?;
    let max = var("SLURM_ARRAY_TASK_MAX", None)?;
    let count = var("SLURM_ARRAY_TASK_COUNT", None)?;
    let step = var("SLURM_ARRAY_TASK_STEP", Some(1))?.max(1);
    let whole = max >= min && (max - min) % step == 0 && (max - min) / step + 1 == count;
    if !whole || id < min || (id - min) % step != 0 {
        return Err(bad(format!(
            "the array (tasks {min} to {max} by {step}, {count} of them, this one {id}) is \
             not a whole range, so its task numbers do not name shards: give {by_hand}{}",
            names.shard_note
        ))
        .into());
    }
    Ok(Shard::new((id - min) / step, count)?)
}

/// The thread count of a study: `flag`, else `SLURM_CPUS_PER_TASK` when set, else
/// `None` (the library's default, one per core); refused above
/// [`crate::max_threads`], naming where the count came from.
///
/// # Errors
/// [`StudyConfigError::Config`] for a count out of range or a `SLURM_CPUS_PER_TASK`
/// that is not a number.
pub fn threads_arg(
    flag: Option<usize>,
    names: &ArgNames,
) -> Result<Option<usize>, StudyConfigError> {
    let (n, from) = match (flag, std::env::var("SLURM_CPUS_PER_TASK")) {
        (Some(n), _) => (n, names.threads.to_owned()),
        (None, Ok(v)) if !v.trim().is_empty() => {
            let n = v.trim().parse().map_err(|_| ConfigError::BadValue {
                key: "SLURM_CPUS_PER_TASK".into(),
                origin: None,
                message: format!(
                    "`{v}` is not a thread count; give {}",
                    names.threads_by_hand
                ),
            })?;
            (n, format!("SLURM_CPUS_PER_TASK={v}"))
        }
        _ => return Ok(None),
    };
    let max = crate::max_threads();
    if n == 0 || n > max {
        return Err(ConfigError::BadValue {
            key: from,
            origin: None,
            message: format!(
                "{n} threads is out of range: 1 to {max} ({} per core of this machine's {})",
                crate::MAX_THREADS_PER_CORE,
                max / crate::MAX_THREADS_PER_CORE
            ),
        }
        .into());
    }
    Ok(Some(n))
}

/// 1-based line of `name` inside `[section]` of a TOML text (1 if not found).
fn line_of_key(text: &str, section: &str, name: &str) -> usize {
    let mut in_section = false;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.starts_with('[') {
            in_section = l.trim_matches(['[', ']', ' ']) == section;
        } else if in_section && l.split('=').next().is_some_and(|k| k.trim() == name) {
            return i + 1;
        }
    }
    1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, text: &str) -> std::path::PathBuf {
        let path = dir.join("s.toml");
        std::fs::write(&path, text).unwrap();
        path
    }

    const GRID: &str = "[design]\nkind = \"grid\"\nseed = 1\nfactor = \"mass\"\nlevels = [1, 2]\n";

    #[test]
    fn a_factor_the_design_varies_is_refused_from_the_file_and_a_set_but_not_a_preset() {
        let dir = tempfile::tempdir().unwrap();
        let path = write(dir.path(), &format!("{GRID}\n[slider]\nmass = 1e-6\n"));
        let e = load_study_config(&path, &[], &[], &[]).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("s.toml:8") && text.contains("slider.mass"),
            "{text}"
        );

        let path = write(dir.path(), GRID);
        let set = vec!["slider.mass=1e-6".to_owned()];
        let e = load_study_config(&path, &[], &set, &[]).unwrap_err();
        assert!(e.to_string().contains("--set slider.mass=1e-6"), "{e}");
        // The same key from a preset is replaced by the design's levels.
        let c = load_study_config(&path, &set, &[], &[]).unwrap();
        assert_eq!(c.runs.len(), 2);
        assert_eq!(c.params.slider.mass.to_bits(), 1e-6f64.to_bits());
    }

    #[test]
    fn a_level_the_model_cannot_run_is_refused_before_any_run() {
        let dir = tempfile::tempdir().unwrap();
        // An rms of 1 m: every run's parameters are validated up front.
        let path = write(
            dir.path(),
            "[design]\nkind = \"grid\"\nseed = 1\nfactor = \"rms\"\nlevels = [1, 1e9]\n",
        );
        let e = load_study_config(&path, &[], &[], &[]).unwrap_err();
        assert!(matches!(e, StudyConfigError::Config(_)), "{e:?}");
        assert!(e.to_string().contains("run 1 of the design"), "{e}");
    }

    #[test]
    fn line_of_key_finds_a_key_in_its_section_only() {
        let text = "[a]\nx = 1\n[b]\n x = 2\n";
        assert_eq!(line_of_key(text, "b", "x"), 4);
        assert_eq!(line_of_key(text, "a", "x"), 2);
        assert_eq!(line_of_key(text, "c", "x"), 1);
    }
}
