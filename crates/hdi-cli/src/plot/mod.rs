//! The SVG plots: plotters' SVG backend, text as SVG `<text>` in a generic
//! `sans-serif` family. plotters is built without its `ttf` feature, so it measures
//! text by its own estimate and needs no font file or system font; the viewer's
//! renderer picks the font.

mod decimate;
mod surface;
mod trajectory;

pub use decimate::{min_max, regime_bands};
pub use surface::{SurfacePlot, surface_svg};
pub use trajectory::trajectory_svg;

use hdi::slider::Regime;
use plotters::style::RGBColor;

/// Width of the plot area in pixels (the decimation's column count follows from it).
pub const WIDTH: u32 = 1200;

/// Width of the legend column right of each chart [px].
pub const LEGEND: u32 = 290;

/// The font family of every text.
pub const FONT: &str = "sans-serif";

/// The colour of a regime's band: flying and jumping (off the disk) warm, diving and
/// contacting cool.
#[must_use]
pub fn regime_color(r: Regime) -> RGBColor {
    match r {
        Regime::Flying => RGBColor(244, 165, 130),
        Regime::Jumping => RGBColor(253, 219, 120),
        Regime::Diving => RGBColor(171, 217, 233),
        Regime::Contacting => RGBColor(225, 225, 225),
    }
}

/// An error of plotters as text.
pub(crate) fn text<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}

/// How a legend entry is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Mark {
    /// A filled swatch.
    Fill(RGBColor),
    /// A line of this colour and width, dashed or not.
    Line(RGBColor, u32, bool),
    /// A filled dot.
    Dot(RGBColor),
    /// Nothing: a second line of the entry above.
    Blank,
}

/// Draws a legend in its own drawing area (beside a chart, so that it never covers
/// data): one entry a row, from the top.
pub(crate) fn legend<DB: plotters::prelude::DrawingBackend>(
    area: &plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
    top: i32,
    entries: &[(Mark, String)],
) -> Result<(), String> {
    use plotters::prelude::*;
    let row = 22;
    for (k, (mark, label)) in entries.iter().enumerate() {
        let y = top + row * k as i32;
        match *mark {
            Mark::Fill(c) => area
                .draw(&Rectangle::new([(8, y - 7), (32, y + 7)], c.filled()))
                .map_err(text)?,
            Mark::Line(c, w, false) => area
                .draw(&PathElement::new(vec![(8, y), (32, y)], c.stroke_width(w)))
                .map_err(text)?,
            Mark::Line(c, w, true) => {
                for x in [8, 18, 28] {
                    area.draw(&PathElement::new(
                        vec![(x, y), (x + 5, y)],
                        c.stroke_width(w),
                    ))
                    .map_err(text)?;
                }
            }
            Mark::Dot(c) => area
                .draw(&Circle::new((20, y), 4, c.filled()))
                .map_err(text)?,
            Mark::Blank => {}
        }
        area.draw(&Text::new(
            label.as_str(),
            (40, y - 7),
            (FONT, 14).into_font().color(&BLACK),
        ))
        .map_err(text)?;
    }
    Ok(())
}

/// Largest magnitude of an axis end: past it plotters' tick search overflows.
const MAX_AXIS: f64 = 1e100;

/// A range plotters can tick: finite, ordered, within ±[`MAX_AXIS`], and wider than
/// a millionth of its magnitude (plotters' tick search loops forever on a range that
/// is not finite, or one narrower than the rounding of its ends).
pub(crate) fn axis(lo: f64, hi: f64) -> std::ops::Range<f64> {
    let (lo, hi) = match (lo.is_finite(), hi.is_finite()) {
        (true, true) => (lo.min(hi), lo.max(hi)),
        (true, false) => (lo, lo),
        (false, true) => (hi, hi),
        (false, false) => (-1.0, 1.0),
    };
    let (lo, hi) = (lo.clamp(-MAX_AXIS, MAX_AXIS), hi.clamp(-MAX_AXIS, MAX_AXIS));
    let half = 0.5 * (lo.abs().max(hi.abs()) * 1e-6).max(1e-9);
    if hi - lo < 2.0 * half {
        let mid = 0.5 * (lo + hi);
        (mid - half)..(mid + half)
    } else {
        lo..hi
    }
}

/// A tick label without a useless trailing `.0`: `100`, `2.5`, `-0.25`.
pub(crate) fn tick(v: &f64) -> String {
    let r = (v * 1e6).round() / 1e6;
    let s = format!("{r}");
    if r == 0.0 { "0".to_owned() } else { s }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_are_finite_ordered_and_wide_enough() {
        assert_eq!(axis(0.0, 1.0), 0.0..1.0);
        assert_eq!(axis(2.0, 1.0), 1.0..2.0);
        for (lo, hi) in [
            (f64::INFINITY, f64::INFINITY),
            (f64::NAN, 1.0),
            (-1e300, 1e300),
            (1e9, 1e9 + 1e-9),
            (0.0, 0.0),
        ] {
            let r = axis(lo, hi);
            assert!(
                r.start.is_finite() && r.end.is_finite() && r.start < r.end,
                "{r:?}"
            );
            assert!(r.end - r.start >= 1e-6 * r.start.abs().max(r.end.abs()).min(1e100) * 0.99);
        }
    }
}
