//! The glue between a study and the slider model: a [`RunSpec`]'s factors set on
//! [`hdi_slider::Params`], its seed on the surface, the run's responses, and the
//! study's identity (the full parameters of every run).

use hdi_slider::{
    MovingAverageWorkspace, Params, Regime, Run, Simulation, SliderError, regime_index,
};

use crate::design::RunSpec;
use crate::error::StudyError;
use crate::execute::Study;
use crate::factor::{Baseline, Factor};
use crate::record::Fingerprint;

/// The value \[SI\] of `factor` in `params`: σ = `surface.rms` \[m\], V = `disk.velocity`
/// \[m/s\], λ* = `surface.lambda_star` \[-\], ζ = `contact.damping_ratio` \[-\],
/// m = `slider.mass` \[kg\], F = `suspension.load` \[N\], γ = `lubricant.surface_energy`
/// \[J/m²\], h = `lubricant.thickness` \[m\].
#[must_use]
pub fn factor_value(params: &Params, factor: Factor) -> f64 {
    match factor {
        Factor::Rms => params.surface.rms,
        Factor::Velocity => params.disk.velocity,
        Factor::LambdaStar => params.surface.lambda_star,
        Factor::DampingRatio => params.contact.damping_ratio,
        Factor::Mass => params.slider.mass,
        Factor::Load => params.suspension.load,
        Factor::SurfaceEnergy => params.lubricant.surface_energy,
        Factor::Thickness => params.lubricant.thickness,
    }
}

/// The dotted config key of the parameter that `factor` sets (`surface.rms`, …): what
/// a study refuses to take from a config table or `--set` when its design varies it.
#[must_use]
pub fn factor_key(factor: Factor) -> &'static str {
    match factor {
        Factor::Rms => "surface.rms",
        Factor::Velocity => "disk.velocity",
        Factor::LambdaStar => "surface.lambda_star",
        Factor::DampingRatio => "contact.damping_ratio",
        Factor::Mass => "slider.mass",
        Factor::Load => "suspension.load",
        Factor::SurfaceEnergy => "lubricant.surface_energy",
        Factor::Thickness => "lubricant.thickness",
    }
}

/// Sets `factor` to `value` \[SI\] in `params` (the fields of [`factor_value`]).
pub fn set_factor(params: &mut Params, factor: Factor, value: f64) {
    let slot = match factor {
        Factor::Rms => &mut params.surface.rms,
        Factor::Velocity => &mut params.disk.velocity,
        Factor::LambdaStar => &mut params.surface.lambda_star,
        Factor::DampingRatio => &mut params.contact.damping_ratio,
        Factor::Mass => &mut params.slider.mass,
        Factor::Load => &mut params.suspension.load,
        Factor::SurfaceEnergy => &mut params.lubricant.surface_energy,
        Factor::Thickness => &mut params.lubricant.thickness,
    };
    *slot = value;
}

/// The study's baseline: the eight factors' values in `params`.
///
/// # Errors
/// [`StudyError::Config`] if a factor's value is not finite and positive.
pub fn baseline_of(params: &Params) -> Result<Baseline, StudyError> {
    Baseline::from_fn(|f| factor_value(params, f))
}

/// The parameters of one run: `params` with the run's factors set and its surface
/// seed.
#[must_use]
pub fn run_params(params: &Params, spec: &RunSpec) -> Params {
    let mut p = params.clone();
    for &(f, v) in &spec.values {
        set_factor(&mut p, f, v);
    }
    p.surface.seed = spec.seed;
    p
}

/// The fingerprint of a run's full parameters: FNV-1a of their JSON (every field, in
/// the order of the structs, floats in shortest round-trip form), so two runs share a
/// fingerprint exactly when they run with the same parameters, on any machine.
#[must_use]
pub fn fingerprint(params: &Params) -> Fingerprint {
    Fingerprint::of(params_json(params).as_bytes())
}

/// Every parameter as compact JSON (the canonical text of [`fingerprint`]).
fn params_json(params: &Params) -> String {
    // Params is numbers, strings, bools and arrays of them: this cannot fail.
    serde_json::to_string(params).unwrap_or_default()
}

/// A named scalar of a finished run: one column of `runs.csv`, one response a study can
/// fit. [`simulate_run`] evaluates it on a run without its trajectory: it reads the
/// summary (or the regime changes).
pub struct RunResponse {
    /// The name (a column of `runs.csv`: letters, digits and `_`).
    pub name: String,
    /// Its value for a finished run, in SI.
    pub of: Box<dyn Fn(&Run) -> f64 + Send + Sync>,
}

impl RunResponse {
    /// The response `name` computed by `of`.
    pub fn new(name: &str, of: impl Fn(&Run) -> f64 + Send + Sync + 'static) -> RunResponse {
        RunResponse {
            name: name.to_owned(),
            of: Box::new(of),
        }
    }
}

impl std::fmt::Debug for RunResponse {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RunResponse")
            .field("name", &self.name)
            .finish_non_exhaustive()
    }
}

/// The responses of the paper's study, the columns of `runs.csv` that `hdi study`
/// writes: `z1max` \[m\] and `max_contact_pressure` \[Pa\] of pad 1 (the two of Table
/// I), the fraction of the window pad 1 spends in contact `contact_fraction` \[-\], and
/// the work, `steps` and `rhs_calls`.
#[must_use]
pub fn paper_responses() -> Vec<RunResponse> {
    vec![
        RunResponse::new("z1max", |r| r.summary.z1max),
        RunResponse::new("max_contact_pressure", |r| r.summary.max_contact_pressure),
        RunResponse::new("contact_fraction", |r| {
            r.summary.pads[0].regime_fractions[regime_index(Regime::Contacting)]
        }),
        RunResponse::new("steps", |r| r.summary.work.steps as f64),
        RunResponse::new("rhs_calls", |r| r.summary.work.rhs_calls as f64),
    ]
}

/// The simulation of one run of a study: the run's parameters
/// ([`run_params`]), its disk generated afresh on the calling thread alone, and no
/// trajectory kept ([`Simulation::keep_trajectory`]: a study records scalars, and the
/// trajectory of a baseline run is 10 MB). A caller that runs it its own way (with an
/// observer that can stop it, as the Python package does) gets the same runs as
/// [`simulate_run`].
///
/// One thread for the disk: the study's threads are its parallelism
/// ([`Simulation::new`] would generate on every core from each of them, the same bits
/// on more threads than cores). A generation workspace kept by each worker thread
/// ([`Simulation::new_with`]) was tried on Table I and left out: its runs differ in
/// grid shape and filter (V and λ* vary), so it saved no time (161 s of CPU either
/// way), and what it kept between runs raised the study's peak memory from 197 to
/// 300 MB (`docs/performance.md`).
///
/// # Errors
/// The slider's error for parameters it refuses or a disk it cannot build.
pub fn study_simulation(params: &Params, spec: &RunSpec) -> Result<Simulation, SliderError> {
    let sim = Simulation::new_with(run_params(params, spec), &mut MovingAverageWorkspace::new())?;
    Ok(sim.keep_trajectory(false))
}

/// Runs one simulation of a study ([`study_simulation`]) and evaluates `responses` on
/// the run, whose [`Run::trajectory`](hdi_slider::Run::trajectory) is therefore empty.
/// The summary, the regime changes and the work are those of a run that keeps it, bit
/// for bit.
///
/// # Errors
/// The slider's error, as text (a study records it with the run).
pub fn simulate_run(
    params: &Params,
    spec: &RunSpec,
    responses: &[RunResponse],
) -> Result<Vec<f64>, String> {
    let sim = study_simulation(params, spec).map_err(|e| e.to_string())?;
    let run = sim.run().map_err(|e| e.to_string())?;
    Ok(responses.iter().map(|r| (r.of)(&run)).collect())
}

/// A study of the slider: `runs` over `params`, recording `responses`. Its identity is
/// every key of `params` (the manifest's base) and each run's full parameters (its
/// fingerprint), so a resume or a merge with any other parameter is refused. Run it
/// with [`simulate_run`]:
///
/// ```no_run
/// use hdi_slider::Params;
/// use hdi_study::{Factor, StudyDir, grid, paper_responses, simulate_run, slider_study};
/// let params = Params::paper_baseline();
/// let runs = grid(1, Factor::LambdaStar, &[4.0, 10.0, 80.0], None, 3)?;
/// let responses = paper_responses();
/// let mut dir = StudyDir::open("out/fig8".as_ref())?;
/// let summary = slider_study(&params, &runs, &responses)?
///     .run(&mut dir, |spec| simulate_run(&params, spec, &responses))?;
/// # Ok::<(), hdi_study::StudyError>(())
/// ```
///
/// # Errors
/// [`StudyError::Config`] for a factor of `params` that is not finite and positive.
pub fn slider_study<'a>(
    params: &Params,
    runs: &'a [RunSpec],
    responses: &[RunResponse],
) -> Result<Study<'a>, StudyError> {
    let baseline = baseline_of(params)?;
    let names: Vec<&str> = responses.iter().map(|r| r.name.as_str()).collect();
    let base = serde_json::to_value(params).unwrap_or_default();
    Ok(Study::new(runs, baseline, &names)
        .identity(base, |spec| fingerprint(&run_params(params, spec))))
}

/// Makes `params` size one disk grid for every run of `runs`: `surface.nx` and
/// `surface.ny` set to the largest of the runs' own grids ([`hdi_slider::grid_size`]),
/// unless given already. With a design's `shared_surface`, whose runs share their
/// seeds, every run then filters the same noise field (one noise field and one grid
/// for the whole design).
pub fn share_surface(params: &mut Params, runs: &[RunSpec]) {
    let (mut nx, mut ny) = (0, 0);
    for spec in runs {
        let (x, y) = hdi_slider::grid_size(&run_params(params, spec));
        nx = nx.max(x);
        ny = ny.max(y);
    }
    params.surface.nx.get_or_insert(nx);
    params.surface.ny.get_or_insert(ny);
}

/// The parameters of a recorded run: `params` with the run's eight factor values
/// (SI, in the order of [`Factor::ALL`]) and its seed.
#[must_use]
pub fn record_params(params: &Params, values: &[f64; 8], seed: u64) -> Params {
    let mut p = params.clone();
    for f in Factor::ALL {
        set_factor(&mut p, f, values[f.index()]);
    }
    p.surface.seed = seed;
    p
}

/// How fast the disk's features pass under a pad against how fast the slider can
/// follow them: (V/λ) / f_low, with V/λ the rate at which features one correlation
/// length λ = λ* Δx apart pass \[Hz\] and f_low the lowest mode of the slider on its
/// contacts \[Hz\] ([`hdi_slider::Linearised`]). Well below 1 the pads follow the disk
/// and are launched off its crests; well above, the slider filters the undulation
/// (`docs/reproduction.md`). `None` when the statics refuse the parameters.
#[must_use]
pub fn passing_ratio(params: &Params) -> Option<f64> {
    let modes = hdi_slider::Linearised::new(params).ok()?.modes(params);
    let f_low = modes
        .iter()
        .map(|m| m.frequency)
        .fold(f64::INFINITY, f64::min);
    let lambda = params.surface.lambda_star * params.surface.dx;
    (f_low.is_finite() && f_low > 0.0).then(|| params.disk.velocity / lambda / f_low)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn baseline_factors_match_the_study_table() {
        // model.md §10: the slider's baseline is the study's.
        let b = baseline_of(&Params::paper_baseline()).unwrap();
        for f in Factor::ALL {
            assert_eq!(b.get(f).to_bits(), f.baseline().to_bits(), "{f:?}");
        }
    }

    #[test]
    fn set_then_read_every_factor() {
        let mut p = Params::paper_baseline();
        for (k, f) in Factor::ALL.into_iter().enumerate() {
            let v = 1.0 + k as f64;
            set_factor(&mut p, f, v);
            assert_eq!(factor_value(&p, f).to_bits(), v.to_bits());
        }
    }

    #[test]
    fn every_factor_key_is_its_field() {
        // The key's value in the params JSON is the factor's value.
        let p = Params::paper_baseline();
        let json = serde_json::to_value(&p).unwrap();
        for f in Factor::ALL {
            let (section, name) = factor_key(f).split_once('.').unwrap();
            assert_eq!(
                json[section][name].as_f64(),
                Some(factor_value(&p, f)),
                "{f}"
            );
        }
    }

    #[test]
    fn the_baseline_filters_the_disk_and_the_calibration_follows_it() {
        // docs/reproduction.md: V/λ = 500 kHz at the baseline against a 69 kHz pitch
        // mode (ratio ≈ 7); the 0.1 mg calibration's modes are 4× faster.
        let r = passing_ratio(&Params::paper_baseline()).unwrap();
        assert!((r - 500e3 / 68.937e3).abs() < 1e-3 * r, "{r}");
        let c = passing_ratio(&Params::paper_calibrated()).unwrap();
        assert!(c < r / 3.0, "{c}");
        let p = Params::paper_baseline();
        let back = record_params(&p, &Factor::ALL.map(|f| factor_value(&p, f)), 1);
        assert_eq!(back, p);
    }

    #[test]
    fn a_shared_surface_is_one_grid_sized_for_the_largest_run() {
        let runs = crate::grid(
            3,
            Factor::Velocity,
            &[5.0, 31.0],
            Some((Factor::LambdaStar, &[4.0, 80.0])),
            1,
        )
        .unwrap();
        let base = Params::paper_baseline();
        let own: Vec<(usize, usize)> = runs
            .iter()
            .map(|r| hdi_slider::grid_size(&run_params(&base, r)))
            .collect();
        let mut p = base.clone();
        share_surface(&mut p, &runs);
        // The longest track (31 m/s) and the widest 8λ (λ* = 80: 640 cells).
        assert_eq!(p.surface.nx, own.iter().map(|g| g.0).max());
        assert_eq!(p.surface.ny, Some(640));
        // Every run now has that grid.
        for r in &runs {
            let g = hdi_slider::grid_size(&run_params(&p, r));
            assert_eq!((Some(g.0), Some(g.1)), (p.surface.nx, p.surface.ny));
        }
    }

    #[test]
    fn a_study_run_is_a_fresh_run_bit_for_bit() {
        // simulate_run keeps no trajectory; its responses are those of a simulation
        // that keeps one, to the bit, over grids of two shapes (λ* = 80 widens the grid
        // to 640 cells) and two rms.
        let mut base = Params::paper_baseline();
        base.solver.policy = hdi_slider::Policy::Adaptive;
        base.solver.duration = 2e-5;
        base.solver.settle_time = 1e-5;
        let runs = crate::grid(
            5,
            Factor::LambdaStar,
            &[10.0, 80.0],
            Some((Factor::Rms, &[1e-9, 2e-9])),
            1,
        )
        .unwrap();
        let responses = paper_responses();
        for spec in runs.iter().chain(&runs) {
            let got = simulate_run(&base, spec, &responses).unwrap();
            let run = Simulation::new(run_params(&base, spec))
                .unwrap()
                .run()
                .unwrap();
            assert!(!run.trajectory.t.is_empty());
            let want: Vec<f64> = responses.iter().map(|r| (r.of)(&run)).collect();
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got), bits(&want), "{spec:?}");
        }
    }

    #[test]
    fn the_fingerprint_is_of_every_parameter() {
        let p = Params::paper_baseline();
        let mut q = p.clone();
        assert_eq!(fingerprint(&p), fingerprint(&q));
        q.contact.friction = 0.1;
        assert_ne!(fingerprint(&p), fingerprint(&q));
        let mut r = p.clone();
        r.solver.duration = 1e-4;
        assert_ne!(fingerprint(&p), fingerprint(&r));
    }
}
