//! The sinusoidal undulation (the paper's ref. \[12\]), analytic and on a grid.

use std::f64::consts::TAU;

use crate::error::{finite, positive};
use crate::{HeightField, Provenance, Sample, Surface, SurfaceError};

/// Analytic sinusoid s = A sin(2π X/Λx + φx) + B sin(2π Y/Λy + φy), with
/// exact derivatives. B = 0 (the default of [`along_x`](Self::along_x)) gives
/// the one-dimensional wave of the paper's ref. \[12\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sinusoid {
    /// Amplitude of the X wave A \[m\]; finite.
    pub amplitude: f64,
    /// Wavelength of the X wave Λx \[m\]; finite, > 0.
    pub wavelength: f64,
    /// Phase of the X wave φx \[rad\]; finite.
    pub phase: f64,
    /// Amplitude of the Y wave B \[m\]; finite, 0 for none.
    pub amplitude_y: f64,
    /// Wavelength of the Y wave Λy \[m\]; finite, > 0 when B ≠ 0 (ignored when B = 0).
    pub wavelength_y: f64,
    /// Phase of the Y wave φy \[rad\]; finite.
    pub phase_y: f64,
}

impl Sinusoid {
    /// s = A sin(2π X/Λ): amplitude A \[m\], wavelength Λ \[m\], no Y wave.
    #[must_use]
    pub fn along_x(amplitude: f64, wavelength: f64) -> Sinusoid {
        Sinusoid {
            amplitude,
            wavelength,
            phase: 0.0,
            amplitude_y: 0.0,
            wavelength_y: wavelength,
            phase_y: 0.0,
        }
    }

    /// The same sinusoid with a Y wave of amplitude B \[m\] and wavelength Λy \[m\].
    #[must_use]
    pub fn with_y_wave(mut self, amplitude_y: f64, wavelength_y: f64) -> Sinusoid {
        self.amplitude_y = amplitude_y;
        self.wavelength_y = wavelength_y;
        self
    }

    /// Checks every field's range.
    ///
    /// # Errors
    /// [`SurfaceError::InvalidParameter`] naming the first bad field.
    pub fn validate(&self) -> Result<(), SurfaceError> {
        finite("amplitude", self.amplitude)?;
        positive("wavelength", self.wavelength)?;
        finite("phase", self.phase)?;
        finite("amplitude_y", self.amplitude_y)?;
        if self.has_y_wave() {
            positive("wavelength_y", self.wavelength_y)?;
        }
        finite("phase_y", self.phase_y)
    }

    fn has_y_wave(&self) -> bool {
        self.amplitude_y != 0.0
    }

    /// Variance of the heights over whole periods, (A² + B²)/2 \[m²\].
    #[must_use]
    pub fn variance(&self) -> f64 {
        0.5 * (self.amplitude * self.amplitude + self.amplitude_y * self.amplitude_y)
    }

    /// rms of the heights over whole periods, √((A² + B²)/2) \[m\].
    #[must_use]
    pub fn rms(&self) -> f64 {
        self.variance().sqrt()
    }

    /// Kurtosis E\[s⁴\]/E\[s²\]² \[-\] over whole periods: 1.5 for a single wave; `None` for a
    /// flat field. With the X and Y phases independent and uniform,
    /// E\[s⁴\] = 3/8 (A⁴ + B⁴) + 6 A²B² E\[sin²u\] E\[sin²w\] = 3/8 (A⁴ + B⁴) + 3/2 A²B².
    #[must_use]
    pub fn kurtosis(&self) -> Option<f64> {
        let (a2, b2) = (
            self.amplitude * self.amplitude,
            self.amplitude_y * self.amplitude_y,
        );
        let v = self.variance();
        let m4 = 0.375 * (a2 * a2 + b2 * b2) + 1.5 * a2 * b2;
        (v > 0.0).then(|| m4 / (v * v))
    }

    /// Normalised autocorrelation ρ \[-\] at lag (ℓx, ℓy) \[m\], over whole periods:
    /// (A² cos(2πℓx/Λx) + B² cos(2πℓy/Λy)) / (A² + B²); `None` for a flat field.
    #[must_use]
    pub fn correlation(&self, lag_x: f64, lag_y: f64) -> Option<f64> {
        let (a2, b2) = (
            self.amplitude * self.amplitude,
            self.amplitude_y * self.amplitude_y,
        );
        if a2 + b2 == 0.0 {
            return None;
        }
        let cx = (TAU * lag_x / self.wavelength).cos();
        let cy = if self.has_y_wave() {
            (TAU * lag_y / self.wavelength_y).cos()
        } else {
            1.0
        };
        Some((a2 * cx + b2 * cy) / (a2 + b2))
    }
}

impl HeightField for Sinusoid {
    #[inline]
    fn sample(&self, x: f64, y: f64) -> Sample {
        let kx = TAU / self.wavelength;
        let (sx, cx) = (kx * x + self.phase).sin_cos();
        let mut sample = Sample {
            height: self.amplitude * sx,
            slope_x: self.amplitude * kx * cx,
            slope_y: 0.0,
        };
        if self.has_y_wave() {
            let ky = TAU / self.wavelength_y;
            let (sy, cy) = (ky * y + self.phase_y).sin_cos();
            sample.height += self.amplitude_y * sy;
            sample.slope_y = self.amplitude_y * ky * cy;
        }
        sample
    }
}

/// Checks that the period L holds a whole number of wavelengths Λ.
fn commensurate(axis: &'static str, period: f64, wavelength: f64) -> Result<(), SurfaceError> {
    let ratio = period / wavelength;
    // 1e-9: far above the rounding of n Δx / Λ (≈ 1e-16 ratio), far below any
    // seam that would matter (a slope jump of 2π·1e-9 A/Λ).
    if (ratio - ratio.round()).abs() <= 1e-9 * ratio.max(1.0) && ratio.round() >= 1.0 {
        Ok(())
    } else {
        Err(SurfaceError::IncommensurateWavelength {
            axis,
            period,
            wavelength,
            ratio,
        })
    }
}

impl Surface {
    /// A grid of `nx` × `ny` nodes of spacing Δx, Δy \[m\] holding the
    /// sinusoid's heights at the nodes.
    ///
    /// # Errors
    /// [`SurfaceError::InvalidParameter`] for a bad sinusoid or spacing,
    /// [`SurfaceError::InvalidCount`] for an empty grid, and
    /// [`SurfaceError::IncommensurateWavelength`] if a period is not a whole
    /// number of wavelengths (the periodic grid would have a seam).
    pub fn sinusoidal(
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        sinusoid: &Sinusoid,
    ) -> Result<Surface, SurfaceError> {
        sinusoid.validate()?;
        crate::error::count("nx", nx)?;
        crate::error::count("ny", ny)?;
        positive("dx", dx)?;
        positive("dy", dy)?;
        commensurate("x", nx as f64 * dx, sinusoid.wavelength)?;
        if sinusoid.has_y_wave() {
            commensurate("y", ny as f64 * dy, sinusoid.wavelength_y)?;
        }
        let mut heights = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                heights.push(sinusoid.height(i as f64 * dx, j as f64 * dy));
            }
        }
        Surface::with_provenance(nx, ny, dx, dy, heights, Provenance::Sinusoidal(*sinusoid))
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "exact equalities are the point of these tests"
)]
mod tests {
    use super::*;

    #[test]
    fn analytic_slopes_match_finite_differences() {
        let s = Sinusoid::along_x(1e-9, 40e-6).with_y_wave(0.5e-9, 64e-6);
        let h = 1e-9;
        for &(x, y) in &[(0.0, 0.0), (3.3e-6, -7.1e-6), (1.234e-3, 5.0e-5)] {
            let c = s.sample(x, y);
            let fx = (s.height(x + h, y) - s.height(x - h, y)) / (2.0 * h);
            let fy = (s.height(x, y + h) - s.height(x, y - h)) / (2.0 * h);
            // Slopes are ≈ 2πA/Λ ≈ 1.6e-4; central differences err by
            // (kh)²/6 ≈ 4e-9 relative and by rounding ε·A/h ≈ 2e-16.
            assert!((c.slope_x - fx).abs() < 1e-10);
            assert!((c.slope_y - fy).abs() < 1e-10);
        }
    }

    #[test]
    fn moments_and_correlation_are_those_of_whole_periods() {
        // 4 and 2 waves in the grid's periods: the grid's own moments and ACF are the
        // closed forms', to the round-off of sums over 4096 nodes (1e-12 relative).
        let s = Sinusoid::along_x(1e-9, 32e-6).with_y_wave(0.6e-9, 64e-6);
        let g = Surface::sinusoidal(64, 64, 2e-6, 2e-6, &s).unwrap();
        let m = crate::stats::moments(&g);
        assert!(
            (m.rms - s.rms()).abs() < 1e-12 * s.rms(),
            "{} {}",
            m.rms,
            s.rms()
        );
        let k = s.kurtosis().unwrap();
        assert!((m.kurtosis - k).abs() < 1e-12 * k, "{} {k}", m.kurtosis);
        let acf = crate::stats::autocorrelation(&g);
        for lag in [1, 3, 8, 16] {
            let l = lag as f64 * 2e-6;
            let (x, y) = (
                s.correlation(l, 0.0).unwrap(),
                s.correlation(0.0, l).unwrap(),
            );
            assert!((acf.at(lag, 0) - x).abs() < 1e-12, "x lag {lag}");
            assert!((acf.at(0, lag) - y).abs() < 1e-12, "y lag {lag}");
        }
        // One wave: kurtosis 1.5; flat: none.
        assert!((Sinusoid::along_x(2e-9, 1e-5).kurtosis().unwrap() - 1.5).abs() < 1e-15);
        assert_eq!(Sinusoid::along_x(0.0, 1e-5).kurtosis(), None);
        assert_eq!(Sinusoid::along_x(0.0, 1e-5).correlation(1e-6, 0.0), None);
    }

    #[test]
    fn a_seam_is_refused() {
        let s = Sinusoid::along_x(1e-9, 30e-6);
        let err = Surface::sinusoidal(64, 4, 2e-6, 2e-6, &s).unwrap_err();
        assert!(matches!(
            err,
            SurfaceError::IncommensurateWavelength { axis: "x", .. }
        ));
        assert!(Surface::sinusoidal(60, 4, 2e-6, 2e-6, &s).is_ok());
    }

    #[test]
    fn bad_fields_are_named() {
        let mut s = Sinusoid::along_x(1e-9, 0.0);
        assert!(matches!(
            s.validate(),
            Err(SurfaceError::InvalidParameter {
                field: "wavelength",
                ..
            })
        ));
        s.wavelength = 1e-5;
        s.amplitude_y = 1e-9;
        s.wavelength_y = -1.0;
        assert!(matches!(
            s.validate(),
            Err(SurfaceError::InvalidParameter {
                field: "wavelength_y",
                ..
            })
        ));
    }
}
