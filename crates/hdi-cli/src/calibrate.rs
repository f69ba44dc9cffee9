//! `hdi calibrate`: the search for the parameters the paper does not print (issue
//! 18), each candidate scored by its Table I. A search config is a study config (a
//! `[design]`, model tables) with a `[search]` table:
//!
//! ```toml
//! [search]
//! stages = 3            # Latin hypercubes, each zoomed on the best so far
//! candidates = 16       # per stage
//! shrink = 0.4          # half-width of stage s: 0.5 · shrink^s (unit box)
//! seed = 5
//! ranges = { "contact.friction" = [0.05, 0.5], "design.mass" = [0.05e-6, 1e-6] }
//! log = ["design.mass"] # searched in the logarithm
//! ```
//!
//! A range's key is a model key (`contact.friction`, SI), several joined by `+` that
//! take one value (`slider.pads[1].x+slider.pads[2].x`), or `design.<factor>`: the
//! geometric centre of the design's range of that factor (SI), its width in the
//! logarithm kept. Every candidate is a study folder `candidates/<name>/` of the same
//! design and seeds (common random numbers: candidates differ by their parameters
//! only), so a killed search resumes and a candidate's study can be spread over a
//! cluster like any other; `search.csv` and `search.json` record every candidate, and
//! `best.toml` is the best one as a study config.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use hdi::config::{self, ConfigError, format_float};
use hdi::slider::Params;
use hdi::study::{
    Candidate, Design, Dim, Factor, Filter, OutputSet, Score, Search, StudyDir, StudyError,
    TableOne, best_of, paper_responses, simulate_run, slider_study,
};

use crate::cli::Preset;
use crate::error::CliError;

/// Arguments of `hdi calibrate`.
#[derive(Debug, Clone, Args)]
pub struct CalibrateArgs {
    /// The search config: [search], [design] and model tables.
    #[arg(short, long, value_name = "FILE")]
    pub config: PathBuf,
    /// The model parameter set the search starts from.
    #[arg(long, value_enum, default_value_t = Preset::Baseline)]
    pub preset: Preset,
    /// Set one model parameter (not a searched one) for every candidate.
    #[arg(short, long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output directory: candidates/, search.csv, search.json, best.toml. A rerun
    /// resumes it.
    #[arg(short, long, value_name = "DIR")]
    pub out: PathBuf,
    /// Worker threads of each candidate's study (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The `[search]` table.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SearchTable {
    stages: usize,
    candidates: usize,
    shrink: f64,
    seed: u64,
    ranges: std::collections::BTreeMap<String, [f64; 2]>,
    #[serde(default)]
    log: Vec<String>,
}

#[derive(Debug, serde::Deserialize)]
struct SearchFile {
    search: SearchTable,
}

/// One finished candidate, as `search.json` records it.
#[derive(Debug, serde::Serialize)]
struct Record {
    name: String,
    candidate: Candidate,
    score: Option<Score>,
    wall_time: f64,
}

/// The factor of a `design.<factor>` key.
fn design_factor(key: &str) -> Option<Factor> {
    key.strip_prefix("design.")
        .and_then(|name| name.parse::<Factor>().ok())
}

/// The design with the range of `factor` centred (geometrically) on `centre` \[SI\],
/// its width in the logarithm kept.
fn recentred(design: &Design, factor: Factor, centre: f64) -> Result<Design, CliError> {
    let Design::Lhs {
        seed,
        runs,
        replicates,
        factors,
        ranges,
        sample_seed,
        fixed,
        shared_surface,
    } = design
    else {
        return Err(CliError::Config(ConfigError::BadValue {
            key: format!("search.ranges.design.{factor}"),
            origin: None,
            message: "a design range can be searched only in an lhs design".into(),
        }));
    };
    let (lo, hi) = ranges
        .get(&factor)
        .map_or_else(|| factor.range(), |r| (r[0], r[1]));
    let half = (hi / lo).sqrt();
    let mut ranges = ranges.clone();
    ranges.insert(factor, [centre / half, centre * half]);
    Ok(Design::Lhs {
        seed: *seed,
        runs: *runs,
        replicates: *replicates,
        factors: factors.clone(),
        ranges,
        sample_seed: *sample_seed,
        fixed: fixed.clone(),
        shared_surface: *shared_surface,
    })
}

/// The parameters and design of a candidate.
fn candidate_inputs(
    base: &Params,
    design: &Design,
    dims: &[Dim],
    c: &Candidate,
) -> Result<(Params, Design, Vec<String>), CliError> {
    let mut sets = Vec::new();
    let mut design = design.clone();
    for (d, &v) in dims.iter().zip(&c.values) {
        match design_factor(&d.key) {
            Some(f) => design = recentred(&design, f, v)?,
            // `a+b`: keys that take the same value (the leading pads' x).
            None => sets.extend(
                d.key
                    .split('+')
                    .map(|k| format!("{}={}", k.trim(), format_float(v))),
            ),
        }
    }
    let params = config::load_over(base, None, &sets, &[])?;
    Ok((params, design, sets))
}

/// Runs `hdi calibrate`.
///
/// # Errors
/// [`CliError::Config`] for a bad config, [`CliError::Study`] for the studies.
pub fn run(a: &CalibrateArgs) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&a.config).map_err(|source| {
        CliError::Config(ConfigError::ReadConfig {
            path: a.config.clone(),
            source,
        })
    })?;
    let file: SearchFile = toml::from_str::<toml::Table>(&text)
        .ok()
        .and_then(|t| {
            let search = t.get("search")?.clone();
            let mut only = toml::Table::new();
            only.insert("search".into(), search);
            Some(only)
        })
        .ok_or_else(|| {
            CliError::Config(ConfigError::BadValue {
                key: "search".into(),
                origin: None,
                message: format!("{} has no [search] table", a.config.display()),
            })
        })
        .and_then(|t| {
            toml::Value::Table(t)
                .try_into()
                .map_err(|e: toml::de::Error| {
                    CliError::Config(ConfigError::BadValue {
                        key: "search".into(),
                        origin: None,
                        message: e.message().split_whitespace().collect::<Vec<_>>().join(" "),
                    })
                })
        })?;
    let s = file.search;
    for k in &s.log {
        if !s.ranges.contains_key(k) {
            return Err(CliError::Config(ConfigError::BadValue {
                key: "search.log".into(),
                origin: None,
                message: format!("`{k}` is not a key of search.ranges"),
            }));
        }
    }
    let search = Search {
        dims: s
            .ranges
            .iter()
            .map(|(key, r)| Dim {
                key: key.clone(),
                lo: r[0],
                hi: r[1],
                log: s.log.contains(key),
            })
            .collect(),
        stages: s.stages,
        per_stage: s.candidates,
        shrink: s.shrink,
        seed: s.seed,
    };
    search.validate().map_err(CliError::Study)?;
    // The study config without its [search] table: a design and model tables.
    let study_cfg = crate::study::load_skipping(&a.config, a.preset, &a.set, &["search"])?;
    let out = &a.out;
    std::fs::create_dir_all(out.join("candidates")).map_err(|source| CliError::OutDir {
        path: out.clone(),
        source,
    })?;
    let responses = paper_responses();
    let mut records: Vec<Record> = Vec::new();
    // The wall times of an earlier call on this folder: a candidate whose study is
    // already complete keeps the time it took then, not the instant of its resumption.
    let earlier = earlier_wall_times(out);
    let started = Instant::now();
    let record = search
        .run(|c| {
            let t0 = Instant::now();
            let (params, design, _) =
                candidate_inputs(&study_cfg.params, &study_cfg.design, &search.dims, c).map_err(
                    |e| StudyError::Config {
                        key: "search".into(),
                        value: c.name(),
                        valid: e.to_string(),
                    },
                )?;
            let runs = design.runs()?;
            let mut params = params;
            if design.shared_surface() {
                hdi::study::share_surface(&mut params, &runs);
            }
            let mut study = slider_study(&params, &runs, &responses)?.design(design);
            if let Some(n) = a.threads {
                study = study.threads(n)?;
            }
            let mut dir = StudyDir::open(&out.join("candidates").join(c.name()))?;
            let progress = crate::progress::StudyProgress::new(a.quiet);
            let summary = study
                .observer(&progress)
                .run(&mut dir, |spec| simulate_run(&params, spec, &responses))?;
            let score = TableOne::fit(&summary.records, &Filter::default())
                .ok()
                .map(|t| Score::of(&t));
            if !a.quiet {
                eprintln!(
                    "{}: {}",
                    c.name(),
                    score.map_or_else(
                        || "no Table I (too few runs to fit)".to_owned(),
                        |s| format!(
                            "{} of 16 signs, R {:.3} and {:.3}, distance {:.3}",
                            s.signs, s.r[0], s.r[1], s.distance
                        )
                    )
                );
            }
            let mut wall_time = t0.elapsed().as_secs_f64();
            if let Some(before) = earlier.get(&c.name()) {
                // The earlier call's time, plus whatever ran now (a resumed candidate).
                wall_time = if summary.ran == 0 {
                    *before
                } else {
                    before + wall_time
                };
            }
            records.push(Record {
                name: c.name(),
                candidate: c.clone(),
                score,
                wall_time,
            });
            write_record(out, &search, &records).map_err(|e| StudyError::Io {
                path: out.clone(),
                source: std::io::Error::other(e.to_string()),
            })?;
            Ok(score)
        })
        .map_err(CliError::Study)?;
    let Some((best, score)) = best_of(&record) else {
        eprintln!("no candidate gave a Table I");
        return Ok(());
    };
    let (params, design, sets) =
        candidate_inputs(&study_cfg.params, &study_cfg.design, &search.dims, best)?;
    write_best(out, &a.config, &params, &design, &sets)?;
    eprintln!(
        "best {}: {} of 16 signs, R {:.3} and {:.3}, distance {:.3}; {} candidates in {:.0} s; wrote {}",
        best.name(),
        score.signs,
        score.r[0],
        score.r[1],
        score.distance,
        record.len(),
        started.elapsed().as_secs_f64(),
        out.join("best.toml").display()
    );
    Ok(())
}

/// The wall time \[s\] of each candidate in an earlier `search.json` of `out`, by name
/// (empty when there is none, or it cannot be read: the times are then this call's).
fn earlier_wall_times(out: &Path) -> std::collections::HashMap<String, f64> {
    let Ok(text) = std::fs::read_to_string(out.join("search.json")) else {
        return std::collections::HashMap::new();
    };
    let Ok((_, records)) =
        serde_json::from_str::<(serde_json::Value, Vec<serde_json::Value>)>(&text)
    else {
        return std::collections::HashMap::new();
    };
    records
        .iter()
        .filter_map(|r| {
            Some((
                r.get("name")?.as_str()?.to_owned(),
                r.get("wall_time")?.as_f64()?,
            ))
        })
        .collect()
}

/// `search.csv` and `search.json`: every candidate so far.
fn write_record(out: &Path, search: &Search, records: &[Record]) -> Result<(), CliError> {
    let mut csv = String::from("name,stage,index");
    for d in &search.dims {
        let _ = write!(csv, ",{}", d.key);
    }
    csv.push_str(",signs,r_z1max,r_pressure,distance,wall_time\n");
    for r in records {
        let _ = write!(
            csv,
            "{},{},{}",
            r.name, r.candidate.stage, r.candidate.index
        );
        for v in &r.candidate.values {
            let _ = write!(csv, ",{v:e}");
        }
        match &r.score {
            Some(s) => {
                let _ = write!(csv, ",{},{},{},{}", s.signs, s.r[0], s.r[1], s.distance);
            }
            None => csv.push_str(",,,,"),
        }
        let _ = writeln!(csv, ",{:.3}", r.wall_time);
    }
    let json = serde_json::to_string_pretty(&(search, records)).unwrap_or_default();
    let mut set = OutputSet::new(out)?;
    set.write("search.csv", |w| w.write_all(csv.as_bytes()))?;
    set.write("search.json", |w| w.write_all(json.as_bytes()))?;
    set.commit()?;
    Ok(())
}

/// `best.toml`: the best candidate as a study config that runs alone (`hdi study
/// --config best.toml`, no `--preset`, no other file): the config's `[design]` (its
/// searched ranges re-centred) and every model key in which the candidate differs from
/// the baseline (the search config's own model tables and preset among them).
fn write_best(
    out: &Path,
    config: &Path,
    best: &Params,
    design: &Design,
    sets: &[String],
) -> Result<(), CliError> {
    let mut s = format!(
        "# The best candidate of `hdi calibrate --config {}`: its [design] and every\n\
         # parameter in which it differs from the baseline, so that this file alone\n\
         # reproduces the candidate's study.\n\
         # Searched: {}\n\n",
        config.display(),
        sets.join(" ")
    );
    s.push_str(&design.to_toml());
    let mut section = String::new();
    for set in config::sets_between(&Params::paper_baseline(), best) {
        let Some((key, value)) = set.split_once('=') else {
            continue;
        };
        let Some((sec, name)) = key.split_once('.') else {
            continue;
        };
        if sec != section {
            let _ = write!(s, "\n[{sec}]\n");
            section = sec.to_owned();
        }
        let shown = toml::from_str::<toml::Table>(&format!("v = {value}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .map_or_else(|| value.to_owned(), |v| config::format_value(&v));
        let _ = writeln!(s, "{name} = {shown}");
    }
    let mut set = OutputSet::new(out)?;
    set.write("best.toml", |w| w.write_all(s.as_bytes()))?;
    set.commit()?;
    Ok(())
}
