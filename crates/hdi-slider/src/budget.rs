//! What a run costs, estimated before it starts: its steps and trajectory samples
//! against the budgets `solver.max_steps` and `solver.max_samples` (checked by
//! [`Params::validate`]), and the memory of its arrays against a memory budget (the
//! machine's available memory by default), which a caller checks with
//! [`MemoryEstimate::check`].
//!
//! - Steps: the paper policy takes at most T over its smallest step
//!   (`solver.step_jumping` at baseline: the whole run on stretched bridges), the
//!   adaptive policy at least T over `solver.max_step` and, landing on cells, one step
//!   per cell edge a pad crosses, T V/Δx + T |U|/Δy. Either figure past
//!   `solver.max_steps` refuses the run; the run loop also stops at the budget.
//! - Samples: T/`solver.output_interval` + 1, both ends included.
//! - Memory: the disk grid with the work arrays of building it, and the trajectory,
//!   by the bytes per node and per sample below. The run's list of regime changes
//!   (some bytes per event, a few events per µs) is not counted.

use hdi_surface::Surface;

use crate::disk::{MAX_GRID_NODES, grid_size};
use crate::error::{SliderError, format_bytes, format_float as num};
use crate::params::{Params, Policy, SurfaceKind};

/// Peak bytes per node of generating a random disk: the heights, which the sampler
/// reads as they are (8), and the generator's work arrays, the filter's half spectrum
/// and its amplitude (12). Measured: 16.6 for a 2000 × 1200 grid with its statistics
/// (`tests/memory.rs`).
pub const RANDOM_BYTES_PER_NODE: u64 = 20;

/// Peak bytes per node of a grid read from a `.npy` file (the file's bytes, the
/// heights, and a transposed copy for Fortran order) or sampled from an analytic field
/// and measured by `hdi surface` (the grid's 8, and the autocorrelation's field and
/// spectrum, 16).
pub const GRID_BYTES_PER_NODE: u64 = 24;

/// Bytes per trajectory sample: 16 columns of f64 and 3 regimes (131), and the four
/// columns the trajectory plot converts to µs and nm (32), rounded up.
pub const BYTES_PER_SAMPLE: u64 = 168;

/// Checks the run's steps and samples against `solver.max_steps` and
/// `solver.max_samples`.
///
/// # Errors
/// [`SliderError::Conflict`] with the estimate and the keys to change.
pub(crate) fn check_work(p: &Params) -> Result<(), SliderError> {
    let v = &p.solver;
    let samples = samples(p);
    if samples > v.max_samples as f64 {
        return Err(SliderError::conflict(
            &[
                "solver.output_interval",
                "solver.duration",
                "solver.max_samples",
            ],
            format!(
                "the run would record {} samples (solver.duration / solver.output_interval + 1 \
                 = {} s / {} s + 1), more than solver.max_samples = {}: raise \
                 solver.output_interval, shorten solver.duration, or raise solver.max_samples",
                num(samples),
                num(v.duration),
                num(v.output_interval),
                v.max_samples
            ),
        ));
    }
    let (steps, key, how) = steps(p);
    if steps > v.max_steps as f64 {
        return Err(SliderError::conflict(
            &[key, "solver.duration", "solver.max_steps"],
            format!(
                "the run would take {how} steps, more than solver.max_steps = {}: raise {key}, \
                 shorten solver.duration, or raise solver.max_steps",
                v.max_steps
            ),
        ));
    }
    Ok(())
}

/// Trajectory samples of the run, T/`output_interval` + 1.
#[must_use]
pub fn samples(p: &Params) -> f64 {
    (p.solver.duration / p.solver.output_interval).floor() + 1.0
}

/// The steps the run's budget is checked against, the key that sets them, and how
/// they are counted (for the message).
fn steps(p: &Params) -> (f64, &'static str, String) {
    let v = &p.solver;
    match v.policy {
        Policy::Paper => {
            let (key, h) = [
                ("solver.step_flying", v.step_flying),
                ("solver.step_contact", v.step_contact),
                ("solver.step_jumping", v.step_jumping),
            ]
            .into_iter()
            .fold(("solver.step_flying", f64::INFINITY), |a, b| {
                if b.1 < a.1 { b } else { a }
            });
            (
                v.duration / h,
                key,
                format!(
                    "up to {} (solver.duration / {key} = {} s / {} s: the whole run in its \
                     finest regime)",
                    num(v.duration / h),
                    num(v.duration),
                    num(h)
                ),
            )
        }
        Policy::Adaptive => {
            let largest = v.duration / v.max_step;
            let grid = matches!(p.surface.kind, SurfaceKind::Random | SurfaceKind::File);
            let cells = if v.land_on_cells && grid {
                v.duration
                    * (p.disk.velocity / p.surface.dx + p.disk.seek_speed.abs() / p.surface.dy)
            } else {
                0.0
            };
            if cells > largest {
                (
                    cells,
                    "surface.dx",
                    format!(
                        "at least {} (a step per cell edge that a pad crosses, solver.duration × \
                         (disk.velocity / surface.dx + |disk.seek_speed| / surface.dy); or set \
                         solver.land_on_cells = false)",
                        num(cells)
                    ),
                )
            } else {
                (
                    largest,
                    "solver.max_step",
                    format!(
                        "at least {} (solver.duration / solver.max_step = {} s / {} s)",
                        num(largest),
                        num(v.duration),
                        num(v.max_step)
                    ),
                )
            }
        }
    }
}

/// One part of a [`MemoryEstimate`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MemoryPart {
    /// What it holds, e.g. `disk grid 4800 x 500`.
    pub what: String,
    /// Its bytes \[B\].
    pub bytes: u64,
}

/// The memory a command's arrays will take, part by part, estimated from the
/// parameters before any is allocated.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct MemoryEstimate {
    /// The parts.
    pub parts: Vec<MemoryPart>,
}

impl MemoryEstimate {
    /// The sum of the parts \[B\] (saturating: an estimate past 2^64 bytes is 2^64 − 1).
    #[must_use]
    pub fn total(&self) -> u64 {
        self.parts
            .iter()
            .fold(0u64, |a, p| a.saturating_add(p.bytes))
    }

    /// The parts on one line: `disk grid 4800 x 500: 96.0 MB; trajectory of 80001
    /// samples: 13.4 MB`.
    #[must_use]
    pub fn describe(&self) -> String {
        self.parts
            .iter()
            .map(|p| format!("{}: {}", p.what, format_bytes(p.bytes)))
            .collect::<Vec<_>>()
            .join("; ")
    }

    /// Checks the estimate against `budget` (bytes; where it comes from in `source`,
    /// e.g. "the available memory (MemAvailable)"), naming `hint` as what to change.
    ///
    /// # Errors
    /// [`SliderError::Conflict`] with the estimate, part by part, and the budget.
    pub fn check(&self, budget: u64, source: &str, hint: &str) -> Result<(), SliderError> {
        let total = self.total();
        if total <= budget {
            return Ok(());
        }
        Err(SliderError::conflict(
            &["surface.nx", "surface.ny", "solver.duration"],
            format!(
                "this needs about {} of memory ({}), more than {} ({source}): {hint}",
                format_bytes(total),
                self.describe(),
                format_bytes(budget)
            ),
        ))
    }
}

/// Bytes of `nodes` at `per_node` bytes each, saturating.
fn grid_bytes(nodes: f64, per_node: u64) -> u64 {
    let b = nodes * per_node as f64;
    if b >= u64::MAX as f64 {
        u64::MAX
    } else {
        b as u64
    }
}

/// The disk part of a run's or a surface's estimate: `None` for an analytic disk in a
/// run, which has no grid.
fn disk_part(p: &Params, sampled: bool) -> Result<Option<MemoryPart>, SliderError> {
    let f = &p.surface;
    let (nx, ny, per_node, what) = match f.kind {
        SurfaceKind::Random => {
            let (nx, ny) = sized(p)?;
            (nx, ny, RANDOM_BYTES_PER_NODE, "random disk grid")
        }
        SurfaceKind::File => {
            let Some(path) = &f.path else {
                return Ok(None);
            };
            let (nx, ny) = Surface::npy_shape(path)?;
            (
                nx as f64,
                ny as f64,
                GRID_BYTES_PER_NODE,
                "disk grid from the file",
            )
        }
        SurfaceKind::Sinusoidal | SurfaceKind::Flat if sampled => {
            let (nx, ny) = sampled_size(p)?;
            (nx, ny, GRID_BYTES_PER_NODE, "sampled disk grid")
        }
        _ => return Ok(None),
    };
    Ok(Some(MemoryPart {
        what: format!(
            "{what} {} x {} with its work arrays",
            num_int(nx),
            num_int(ny)
        ),
        bytes: grid_bytes(nx * ny, per_node),
    }))
}

/// A node count as an integer, or in exponent form past 1e15.
fn num_int(n: f64) -> String {
    if n < 1e15 { format!("{n:.0}") } else { num(n) }
}

/// The run's grid (n_x, n_y) of [`grid_size`], refused past [`MAX_GRID_NODES`] before
/// its sides are rounded up (which would take long on sizes past any memory).
fn sized(p: &Params) -> Result<(f64, f64), SliderError> {
    let (nx, ny) = crate::limits::raw_grid_size(p);
    if nx * ny > MAX_GRID_NODES as f64 {
        return Err(crate::limits::grid_too_large(nx, ny));
    }
    let (nx, ny) = grid_size(p);
    Ok((nx as f64, ny as f64))
}

/// The grid [`crate::disk_grid`] samples an analytic disk on: the run's size, a
/// sinusoid's sides rounded up to whole waves when a wavelength is a whole number of
/// cells.
fn sampled_size(p: &Params) -> Result<(f64, f64), SliderError> {
    let f = &p.surface;
    let (mut nx, mut ny) = sized(p)?;
    let whole = |n: f64, wavelength: f64, d: f64| {
        let cells = wavelength / d;
        let c = cells.round();
        if c >= 1.0 && (cells - c).abs() < 1e-9 * cells {
            (n / c).ceil() * c
        } else {
            n
        }
    };
    if f.kind == SurfaceKind::Sinusoidal {
        nx = whole(nx, f.wavelength, f.dx);
        if f.amplitude_y > 0.0 {
            ny = whole(ny, f.wavelength_y, f.dy);
        }
    }
    Ok((nx, ny))
}

/// The memory of one run of `params` (`hdi simulate`): its disk grid and the work of
/// building it, and its trajectory.
///
/// # Errors
/// [`SliderError::Conflict`] for a grid past the node cap, or the error of reading a
/// `.npy` file's header.
pub fn run_memory(p: &Params) -> Result<MemoryEstimate, SliderError> {
    let mut parts: Vec<MemoryPart> = disk_part(p, false)?.into_iter().collect();
    let samples = samples(p);
    parts.push(MemoryPart {
        what: format!("trajectory of {} samples", num_int(samples)),
        bytes: grid_bytes(samples, BYTES_PER_SAMPLE),
    });
    Ok(MemoryEstimate { parts })
}

/// The memory of the disk grid of `params` as [`crate::disk_grid`] builds it and its
/// statistics measure it (`hdi surface`).
///
/// # Errors
/// As [`run_memory`].
pub fn surface_memory(p: &Params) -> Result<MemoryEstimate, SliderError> {
    Ok(MemoryEstimate {
        parts: disk_part(p, true)?.into_iter().collect(),
    })
}

/// A memory budget and where it comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MemoryBudget {
    /// Bytes \[B\].
    pub bytes: u64,
    /// Where the figure comes from, for messages.
    pub source: &'static str,
}

/// The budget when the machine's available memory cannot be read: 4 GiB.
pub const FALLBACK_MEMORY: u64 = 4 << 30;

/// The machine's available memory: `MemAvailable` of `/proc/meminfo` (Linux), less
/// if a cgroup's memory limit leaves less (`memory.max` − `memory.current` of cgroup
/// v2, or `memory.limit_in_bytes` − `memory.usage_in_bytes` of v1); when neither can
/// be read (another OS), [`FALLBACK_MEMORY`].
#[must_use]
pub fn available_memory() -> MemoryBudget {
    let read = |path: &str| std::fs::read_to_string(path).ok();
    let meminfo = read("/proc/meminfo").and_then(|t| mem_available(&t));
    let cgroup = [
        ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"),
        (
            "/sys/fs/cgroup/memory/memory.limit_in_bytes",
            "/sys/fs/cgroup/memory/memory.usage_in_bytes",
        ),
    ]
    .iter()
    .find_map(|(max, current)| {
        let max: u64 = read(max)?.trim().parse().ok()?;
        let current: u64 = read(current)?.trim().parse().ok()?;
        Some(max.saturating_sub(current))
    });
    match (meminfo, cgroup) {
        (Some(m), Some(c)) if c < m => MemoryBudget {
            bytes: c,
            source: "the memory left under this cgroup's limit",
        },
        (Some(m), _) => MemoryBudget {
            bytes: m,
            source: "the available memory (MemAvailable)",
        },
        (None, Some(c)) => MemoryBudget {
            bytes: c,
            source: "the memory left under this cgroup's limit",
        },
        (None, None) => MemoryBudget {
            bytes: FALLBACK_MEMORY,
            source: "the default memory budget (the available memory could not be read)",
        },
    }
}

/// `MemAvailable` of a `/proc/meminfo` text \[B\].
fn mem_available(meminfo: &str) -> Option<u64> {
    let line = meminfo.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let mut words = line.split_whitespace().skip(1);
    let value: u64 = words.next()?.parse().ok()?;
    match words.next() {
        Some("kB") => value.checked_mul(1024),
        None => Some(value),
        Some(_) => None,
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "the counts are whole numbers, exact in f64: equality is the point"
)]
mod tests {
    use super::*;

    #[test]
    fn meminfo_is_read_in_kib() {
        let text = "MemTotal:       24683588 kB\nMemFree:  1 kB\nMemAvailable:   23440464 kB\n";
        assert_eq!(mem_available(text), Some(23_440_464 * 1024));
        assert_eq!(mem_available("MemTotal: 1 kB\n"), None);
        assert_eq!(mem_available("MemAvailable: x kB\n"), None);
    }

    #[test]
    fn the_baseline_fits_its_budgets() {
        let p = Params::paper_baseline();
        check_work(&p).unwrap();
        // 0.8 ms / 2e-12 s: the paper policy's worst case.
        assert_eq!(steps(&p).0, 4e8);
        assert_eq!(samples(&p), 80001.0);
        let m = run_memory(&p).unwrap();
        // 4800 x 500 nodes at RANDOM_BYTES_PER_NODE, 80001 samples at 168 B.
        assert_eq!(m.total(), 4800 * 500 * RANDOM_BYTES_PER_NODE + 80001 * 168);
        assert!(
            m.describe().contains("random disk grid 4800 x 500"),
            "{}",
            m.describe()
        );
    }

    #[test]
    fn the_sampled_size_is_the_one_disk_grid_builds() {
        let mut p = Params::paper_baseline();
        p.surface.kind = SurfaceKind::Sinusoidal;
        p.solver.duration = 2e-5;
        for (wavelength, amplitude_y) in [(100e-6, 0.0), (60e-6, 1e-9), (33.3e-6, 0.0)] {
            p.surface.wavelength = wavelength;
            p.surface.wavelength_y = wavelength;
            p.surface.amplitude_y = amplitude_y;
            let (grid, _) = crate::disk_grid(&p).unwrap();
            let (nx, ny) = sampled_size(&p).unwrap();
            assert_eq!(
                (grid.nx() as f64, grid.ny() as f64),
                (nx, ny),
                "Λ = {wavelength}"
            );
        }
    }
}
