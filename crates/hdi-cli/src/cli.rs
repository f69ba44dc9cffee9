//! The command line: its arguments (clap derive) and the one place that dispatches a
//! subcommand to its work. A new subcommand is a variant of [`Command`] and an arm of
//! [`run`].

use std::io::Write as _;
use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use hdi::config::{self, params_toml};
use hdi::slider::{MemoryBudget, Params, available_memory};

use crate::error::CliError;

const ABOUT: &str = "Simulate a tripad contact recording head over a randomly undulating disk";

const LONG_ABOUT: &str = "\
Simulate a tripad contact recording head (a hard-disk slider running in contact on three
spherical pads) over a randomly undulating disk, with the lubricant's meniscus force
(Matsuoka, Fukui & Kato, IEEE Trans. Magn.).

Every command starts from the baseline parameters. `hdi params` prints them all, commented,
as a TOML config file; edit a copy and pass it with --config, or change single keys with
--set KEY=VALUE (SI units: m, s, kg, N, Pa, J/m², rad).";

const EXAMPLES: &str = "\
Examples:
  hdi params > run.toml                       # the baseline, every key commented
  hdi simulate --out out/                     # the baseline run (0.8 ms simulated)
  hdi simulate --config run.toml --set surface.rms=1.5e-9 --out out-rms15/
  hdi simulate --set surface.lambda_star=4 --set solver.policy=adaptive --out out-l4/
  hdi surface --set surface.lambda_star=80 --out disk80/
  hdi simulate --preset calibrated --set solver.policy=adaptive --out cal/
  hdi study --config studies/fig8.toml --out out/fig8/";

/// The `hdi` command.
#[derive(Debug, Parser)]
#[command(name = "hdi", version, about = ABOUT, long_about = LONG_ABOUT, after_help = EXAMPLES)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print every parameter of the baseline (or of a config) as commented TOML.
    #[command(
        long_about = "Print every parameter as a TOML config file, each key commented with its \
symbol, unit, valid range and source. With --config or --set, print those parameters instead \
of the baseline. The output reads back as a config: `hdi params > run.toml`.",
        after_help = "Example:\n  hdi params > run.toml\n  hdi params --set surface.lambda_star=4"
    )]
    Params(ParamsArgs),
    /// Run one simulation and write summary.json, trajectory.csv and trajectory.svg.
    #[command(
        long_about = "Run one simulation of the slider over its disk and write into --out:
  summary.json    z1max [m] (max bouncing height of pad 1 after the settling time),
                  max_contact_pressure [Pa], per-pad regime fractions and event counts,
                  steps, rhs_calls, wall_time [s], seed, version and every parameter;
  trajectory.csv  one row per output sample (solver.output_interval), SI units in the
                  column names: t_s, z_m, pitch_rad, roll_rad, then per pad i = 1..3
                  gap{i}_m, disk{i}_m, regime{i}, fz{i}_N, pc{i}_Pa;
  trajectory.svg  pad 1's bouncing height g1 against time (the paper's Fig. 7) with
                  the disk under it and its regimes, in µs and nm.
The baseline run simulates 0.8 ms with the paper's fixed steps (1e-9 s flying, down to
2e-12 s while a bridge is stretched); --set solver.policy=adaptive is much faster.",
        after_help = "Examples:\n  hdi simulate --out out/\n  hdi simulate --set surface.lambda_star=4 --set solver.policy=adaptive --out out-l4/\n  hdi simulate --config run.toml --set solver.duration=2e-4 --set solver.settle_time=1e-4 --out short/"
    )]
    Simulate(SimulateArgs),
    /// Generate the disk of a configuration and write surface.npy, surface_stats.json, surface.svg.
    #[command(
        long_about = "Build the disk surface of a configuration (the grid a run would use) and \
write into --out: surface.npy (heights [m], float64, shape (n_y, n_x), row j at Y = j dy; \
readable by numpy.load and by surface.kind = \"file\"), surface_stats.json (target and \
measured rms, skewness, kurtosis, correlation length, ACF at a few lags) and surface.svg \
(a height map of a window and the ACF against its target). Sinusoidal and flat disks are \
analytic in a run; here they are sampled at the grid's nodes.",
        after_help = "Examples:\n  hdi surface --out disk/\n  hdi surface --set surface.lambda_star=4 --set surface.seed=7 --out disk4/"
    )]
    Surface(SurfaceArgs),
    /// Run a study (a design of runs) and fit the paper's regression; `study merge` joins shards.
    #[command(
        long_about = "Run every run of a study config's design, in parallel over the cores, appending each finished run to --out/runs.csv at once: a study that is killed keeps every run it finished, and the same command resumes it. Then, when all runs are there, write regression.json and regression.md (the paper's Table I: log-log least squares of z1max and the peak contact pressure over the runs with 0 < z1max < 10 nm, beside the paper's values), coefficients.svg (its Fig. 12) and, for a one-factor design, <config stem>.svg and <config stem>_pressure.svg (its Figs. 8-11).

A study config is a TOML file with a [design] table in the paper's display units (nm, m/s, mg, mN, mJ/m²) and, optionally, model tables in SI, as `hdi params` prints them; the studies/ folder holds one for each of the paper's figures. The folder's study.json records the study (every parameter, every run's fingerprint): a rerun with other parameters is refused, naming the keys that differ. --shard K/N runs only the runs with index % N == K (K from 0), for a cluster's job array (--shard slurm reads it from the array's environment; docs/cluster.md); `hdi study merge` joins them, refusing shards of another study and, without --partial, an incomplete set.",
        after_help = "Examples:\n  hdi study --config studies/fig8.toml --out out/fig8/\n  hdi study --config studies/table1.toml --out shard0/ --shard 0/4\n  hdi study merge --config studies/table1.toml --out out/table1/ shard0/ shard1/ shard2/ shard3/"
    )]
    Study(crate::study::StudyArgs),
    /// Search the parameters the paper does not print for the Table I closest to the
    /// paper's (signs, then R, then the coefficients' distance).
    #[command(
        long_about = "Search the parameters the paper does not print for the Table I closest to the paper's: a staged Latin hypercube over the [search] table's ranges, each stage zoomed on the best candidate so far, each candidate scored by the Table I study of the config's [design] (the same design and seeds for every candidate, so that they differ by their parameters only): the signs that agree with the paper first, then R, then the distance of the coefficients from the paper's. Every candidate is a study folder under --out/candidates/, so a killed search resumes; search.csv and search.json record the candidates, best.toml is the best as a study config. studies/calibrate.toml is the project's search.",
        after_help = "Example:\n  hdi calibrate --config studies/calibrate.toml --out out/calibrate"
    )]
    Calibrate(crate::calibrate::CalibrateArgs),
}

/// A named parameter set to start from, before the config file and `--set`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Preset {
    /// The paper's baseline (model.md §10): `Params::paper_baseline()`.
    #[default]
    Baseline,
    /// The calibration of docs/reproduction.md: a 0.1 mg slider, contact damping ratio
    /// 0.05, friction 0.1 (`Params::paper_calibrated()`).
    Calibrated,
    /// The calibration found by `hdi calibrate --config studies/calibrate.toml`
    /// (docs/reproduction.md): a 0.084 mg slider 1.10 mm long, its pads moved, damping
    /// ratio 0.0184 of a fixed 0.386 mg, friction 0.366, a softer suspension
    /// (`Params::paper_fitted()`).
    Fitted,
    /// The best of the calibration search that cannot tip (`hdi calibrate --config
    /// studies/calibrate-no-tip.toml`, docs/reproduction.md): a 0.152 mg slider 1.11 mm
    /// long, its pads moved, damping ratio 0.0184 of a fixed 0.188 mg, friction 0.068,
    /// a softer suspension (`Params::paper_no_tip()`).
    NoTip,
}

impl Preset {
    /// The parameter set of this preset.
    #[must_use]
    pub fn params(self) -> Params {
        match self {
            Preset::Baseline => Params::paper_baseline(),
            Preset::Calibrated => Params::paper_calibrated(),
            Preset::Fitted => Params::paper_fitted(),
            Preset::NoTip => Params::paper_no_tip(),
        }
    }

    /// The `--set` arguments that make this preset from the baseline.
    #[must_use]
    pub fn sets(self) -> Vec<String> {
        config::sets_between(&Params::paper_baseline(), &self.params())
    }
}

/// The `--set` arguments of a preset followed by the user's.
pub(crate) fn with_preset(preset: Preset, sets: &[String]) -> Vec<String> {
    let mut all = preset.sets();
    all.extend_from_slice(sets);
    all
}

/// Where the parameters come from: a preset, a config file and `--set` overrides.
#[derive(Debug, Clone, Args)]
pub struct ParamArgs {
    /// The parameter set to start from; the config file and --set come on top.
    #[arg(long, value_enum, default_value_t = Preset::Baseline)]
    pub preset: Preset,
    /// A TOML config file (SI units); keys it leaves out keep their baseline values.
    #[arg(short, long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Set one parameter by its dotted key, in SI units, after the config file; repeat
    /// for more. E.g. --set surface.rms=1.5e-9, --set solver.policy=adaptive,
    /// --set slider.pads[0].x=-5e-4. `hdi params` lists every key.
    #[arg(short, long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl ParamArgs {
    /// The parameters these arguments give.
    ///
    /// # Errors
    /// As [`config::load`].
    pub fn load(&self) -> Result<Params, CliError> {
        Ok(config::load(
            self.config.as_deref(),
            &with_preset(self.preset, &self.set),
        )?)
    }
}

/// Arguments of `hdi params`.
#[derive(Debug, Clone, Args)]
pub struct ParamsArgs {
    /// The parameters.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// The memory budget of a command (flatten it into a command's arguments).
#[derive(Debug, Clone, Args)]
pub struct MemoryArgs {
    /// Most memory the command may plan for, e.g. 4G, 512M or 1e9 (bytes; K, M, G, T
    /// are powers of 1024). Default: the machine's available memory (MemAvailable, or
    /// what a cgroup limit leaves; 4G when neither can be read). What would need more
    /// (the disk grid with its work arrays, the trajectory) is refused before it starts.
    #[arg(long, value_name = "BYTES", value_parser = parse_bytes)]
    pub max_memory: Option<u64>,
}

impl MemoryArgs {
    /// The budget: `--max-memory`, or the machine's available memory.
    #[must_use]
    pub fn budget(&self) -> MemoryBudget {
        match self.max_memory {
            Some(bytes) => MemoryBudget {
                bytes,
                source: "the budget --max-memory",
            },
            None => available_memory(),
        }
    }
}

/// A byte count: a number (`1e9`, `1500000`) with an optional unit K, M, G or T
/// (powers of 1024; `KB`, `KiB` and lower case alike) or B.
///
/// # Errors
/// What is wrong, for clap's message.
pub fn parse_bytes(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let split = t
        .find(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E')
        .unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let scale: f64 = match unit.to_ascii_lowercase().as_str() {
        "" | "b" => 1.0,
        "k" | "kb" | "kib" => 1024.0,
        "m" | "mb" | "mib" => 1024.0 * 1024.0,
        "g" | "gb" | "gib" => 1024.0 * 1024.0 * 1024.0,
        "t" | "tb" | "tib" => 1024.0 * 1024.0 * 1024.0 * 1024.0,
        _ => return Err("expected a size such as 4G, 512M or 1e9 (bytes)".to_owned()),
    };
    match number.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 && v * scale < u64::MAX as f64 => Ok((v * scale) as u64),
        _ => Err("expected a size such as 4G, 512M or 1e9 (bytes)".to_owned()),
    }
}

/// Arguments of `hdi simulate`.
#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    /// The parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// The memory budget.
    #[command(flatten)]
    pub memory: MemoryArgs,
    /// Output directory (created with its parents if missing). The three files appear
    /// together when the run is done, or not at all; others in it are left alone.
    #[arg(short, long, value_name = "DIR")]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Arguments of `hdi surface`.
#[derive(Debug, Clone, Args)]
pub struct SurfaceArgs {
    /// The parameters.
    #[command(flatten)]
    pub params: ParamArgs,
    /// The memory budget.
    #[command(flatten)]
    pub memory: MemoryArgs,
    /// Output directory (created with its parents if missing). The three files appear
    /// together, or not at all; others in it are left alone.
    #[arg(short, long, value_name = "DIR")]
    pub out: PathBuf,
}

/// Runs a parsed command line.
///
/// # Errors
/// The [`CliError`] of the command; its [`CliError::exit_code`] is the process's.
pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Params(a) => {
            let p = a.params.load()?;
            let mut stdout = std::io::stdout().lock();
            // A closed pipe (`hdi params | head`) is not an error of ours.
            let _ = stdout.write_all(params_toml(&p).as_bytes());
            Ok(())
        }
        Command::Simulate(a) => {
            let p = a.params.load()?;
            let (_, s, _) = crate::simulate::simulate(&p, &a.out, a.quiet, &a.memory.budget())?;
            if !a.quiet {
                eprintln!(
                    "z1max = {:.4} nm, max contact pressure = {:.1} MPa, {} steps, {:.1} s; wrote {}",
                    s.z1max * 1e9,
                    s.max_contact_pressure * 1e-6,
                    s.steps,
                    s.wall_time,
                    a.out.display()
                );
            }
            Ok(())
        }
        Command::Surface(a) => {
            let p = a.params.load()?;
            let s = crate::surface::surface(&p, &a.out, &a.memory.budget())?;
            if let Some(note) = &s.note {
                eprintln!("note: {note}");
            }
            eprintln!(
                "{} x {} grid, rms {:.4} nm; wrote {}",
                s.grid.nx,
                s.grid.ny,
                s.measured.rms * 1e9,
                a.out.display()
            );
            Ok(())
        }
        Command::Study(a) => crate::study::run(a),
        Command::Calibrate(a) => crate::calibrate::run(&a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_read_in_bytes_and_powers_of_1024() {
        assert_eq!(parse_bytes("1e9"), Ok(1_000_000_000));
        assert_eq!(parse_bytes("512M"), Ok(512 << 20));
        assert_eq!(parse_bytes("4GiB"), Ok(4 << 30));
        assert_eq!(parse_bytes("1.5k"), Ok(1536));
        assert_eq!(parse_bytes(" 7 "), Ok(7));
        for bad in ["", "-1", "nan", "inf", "4X", "G", "1e30T"] {
            assert!(parse_bytes(bad).is_err(), "{bad}");
        }
    }
}
