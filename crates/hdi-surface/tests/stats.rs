//! Statistics against closed forms: a sampled sinusoid has mean 0, rms A/√2,
//! skewness 0, kurtosis 3/2, ACF cos(2π ℓ/Λ), and all its power at 2π/Λ.

use std::f64::consts::TAU;

use hdi_surface::stats::{self, Autocorrelation};
use hdi_surface::{MovingAverage, Sinusoid, Surface};

fn wave() -> (Surface, f64) {
    // 8 wavelengths of 16 cells along X, Δx = 1 µm; a 3-wave Y part would mix
    // moments, so the Y direction is flat.
    let lambda = 16e-6;
    let s = Surface::sinusoidal(128, 32, 1e-6, 2e-6, &Sinusoid::along_x(2e-9, lambda)).unwrap();
    (s, lambda)
}

#[test]
fn moments_of_a_sinusoid() {
    let (s, _) = wave();
    let m = stats::moments(&s);
    // Sums over whole periods of sin^k at equispaced points are exact up to
    // rounding (N = 4096 terms): 1e-12 relative.
    assert!(m.mean.abs() < 1e-12 * 2e-9);
    assert!((m.rms - 2e-9 / 2f64.sqrt()).abs() < 1e-12 * 2e-9);
    assert!(m.skewness.abs() < 1e-12);
    assert!((m.kurtosis - 1.5).abs() < 1e-12);
}

#[test]
fn acf_of_a_sinusoid_is_a_cosine() {
    let (s, lambda) = wave();
    let acf = Autocorrelation::of(&s);
    for p in -20..20 {
        for q in [0, 5, -7] {
            let want = (TAU * f64::from(p) * 1e-6 / lambda).cos();
            // Two FFTs of 4096 points: rounding ≈ 1e-15 · log N.
            assert!((acf.at(p as isize, q) - want).abs() < 1e-12, "ρ({p}, {q})");
        }
    }
    // The 10 % crossing of cos(2π ℓ/Λ) is at ℓ = Λ acos(0.1)/2π; between
    // nodes the log-linear interpolation is off by at most the curvature over
    // one cell: a tenth of a cell here.
    let want = lambda * 0.1f64.acos() / TAU;
    let got = acf.correlation_length_x().unwrap();
    assert!((got - want).abs() < 0.1e-6, "λx {got:e}, want {want:e}");
    // Along Y the surface is constant: ρ = 1 everywhere, no crossing.
    assert_eq!(acf.correlation_length_y(), None);
    assert!((acf.at_lag(0.5e-6, 0.0) - 0.5 * (1.0 + (TAU / 16.0).cos())).abs() < 1e-12);
}

#[test]
fn psd_of_a_sinusoid_sits_at_its_wavenumber_and_sums_to_the_variance() {
    let (s, lambda) = wave();
    let bins = stats::radial_psd(&s);
    let total: f64 =
        bins.iter().map(|b| b.psd * b.count as f64).sum::<f64>() / (s.period_x() * s.period_y());
    let rms = stats::rms(&s);
    // Parseval: exact up to FFT rounding.
    assert!(
        (total / (rms * rms) - 1.0).abs() < 1e-10,
        "Σ C / (Lx Ly) = {total:e}, Rq² = {:e}",
        rms * rms
    );
    let peak = bins.iter().max_by(|a, b| a.psd.total_cmp(&b.psd)).unwrap();
    let dq = TAU / s.period_x().min(s.period_y());
    // The peak's annulus holds q = 2π/Λ (bins are Δq wide).
    assert!(
        (peak.q - TAU / lambda).abs() <= dq / 2.0,
        "peak at {:e}, want {:e}",
        peak.q,
        TAU / lambda
    );
    // The power not in the peak's annulus is rounding.
    let rest: f64 = bins
        .iter()
        .filter(|b| (b.q - peak.q).abs() > dq / 2.0)
        .map(|b| b.psd * b.count as f64)
        .sum();
    assert!(rest < 1e-20 * total * s.period_x() * s.period_y() + 1e-60);
}

#[test]
fn psd_of_a_random_surface_follows_its_filter() {
    // Parseval for a random surface, and a PSD that falls with q (the
    // exponential ACF's spectrum is monotone decreasing).
    let s = MovingAverage {
        nx: 256,
        ny: 256,
        ..MovingAverage::default()
    }
    .generate(8)
    .unwrap();
    let bins = stats::radial_psd(&s);
    let total: f64 =
        bins.iter().map(|b| b.psd * b.count as f64).sum::<f64>() / (s.period_x() * s.period_y());
    assert!((total / 1e-18 - 1.0).abs() < 1e-10);
    // Averages of ≥ 6 modes at low q fluctuate by ≲ 1/√6; compare decades apart.
    let low = bins[2].psd;
    let high = bins.iter().find(|b| b.q > 20.0 * bins[2].q).unwrap().psd;
    assert!(
        low > 10.0 * high,
        "C({:e}) = {low:e}, C(high) = {high:e}",
        bins[2].q
    );
}
