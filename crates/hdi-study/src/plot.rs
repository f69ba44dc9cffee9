//! SVG plots: the paper's Fig. 12 (normalised coefficients) and its one-factor
//! figures (Figs. 8–11).
//!
//! `plotters` with only its SVG backend: text goes into the SVG as `<text>`
//! elements in the `sans-serif` family, and its layout uses plotters' built-in
//! width estimate (no font files are read), so drawing works offline with no
//! system fonts. The viewer's fonts render the text.

use crate::atomic::write_atomic;
use crate::{Factor, Response, RunRecord, StudyError, TableOne};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;

const WIDTH: u32 = 900;
const HEIGHT: u32 = 560;
const FONT: &str = "sans-serif";

/// A one-factor figure: a response against a factor on log axes, one line per
/// level of a second factor, the median over replicates with a min–max band
/// (paper Figs. 8–11).
#[derive(Debug, Clone, PartialEq)]
pub struct OneFactorPlot {
    /// The factor on the x axis.
    pub x: Factor,
    /// The factor whose levels give the lines (none: one line).
    pub by: Option<Factor>,
    /// The response on the y axis.
    pub response: Response,
    /// The caption.
    pub title: String,
}

/// Writes `coefficients.svg`: |a_i| / max|a_j| for both responses, ours beside
/// the paper's (paper Fig. 12), atomically.
///
/// # Errors
///
/// [`StudyError::Plot`] when drawing fails, [`StudyError::Io`] on writing.
pub fn plot_coefficients(path: &Path, table: &TableOne) -> Result<(), StudyError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        draw_coefficients(&root, table).map_err(|message| StudyError::Plot {
            path: path.to_path_buf(),
            message,
        })?;
    }
    write_atomic(path, svg.as_bytes())
}

/// Bar colours: z1max bright, contact pressure dark, as the paper's Fig. 12;
/// the paper's own values paler.
fn bar_style(response: Response, paper: bool) -> RGBColor {
    match (response, paper) {
        (Response::Z1max, false) => RGBColor(66, 133, 244),
        (Response::Z1max, true) => RGBColor(178, 206, 250),
        (Response::ContactPressure, false) => RGBColor(150, 30, 30),
        (Response::ContactPressure, true) => RGBColor(224, 160, 150),
    }
}

fn draw_coefficients(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    table: &TableOne,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(root)
        .caption(
            "Normalised regression coefficients |a_i| / max |a_j| (paper Fig. 12)",
            (FONT, 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(-0.5..7.5_f64, 0.0..1.32_f64)
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .light_line_style(TRANSPARENT)
        .x_labels(8)
        .x_label_formatter(&|x| {
            // Eight key points on [−0.5, 7.5): the groups' centres 0..7.
            let i = x.round();
            if (x - i).abs() < 1e-9 && (0.0..8.0).contains(&i) {
                let f = Factor::ALL[i as usize];
                format!("x{} {}", f.index() + 1, f.symbol())
            } else {
                String::new()
            }
        })
        .x_desc("factor")
        .y_desc("normalised |a_i|")
        .y_label_formatter(&|y| {
            if *y <= 1.0 + 1e-9 {
                format!("{y:.1}")
            } else {
                String::new()
            }
        })
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(e)?;
    let bar_w = 0.2;
    for (slot, (response, paper)) in [
        (Response::Z1max, false),
        (Response::Z1max, true),
        (Response::ContactPressure, false),
        (Response::ContactPressure, true),
    ]
    .into_iter()
    .enumerate()
    {
        let fit = table.get(response);
        let paper_max = Factor::ALL
            .iter()
            .map(|f| f.paper_coefficient(response).abs())
            .fold(0.0, f64::max);
        let bars: Vec<(usize, f64)> = Factor::ALL
            .iter()
            .filter_map(|&f| {
                let v = if paper {
                    Some(f.paper_coefficient(response).abs() / paper_max)
                } else {
                    fit.coefficient(f).map(|c| c.normalized.abs())
                };
                v.map(|v| (f.index(), v))
            })
            .collect();
        let color = bar_style(response, paper);
        if !paper {
            // A factor we did not fit (constant over the runs) has no bar: say
            // so, lest it read as zero.
            let missing = Factor::ALL
                .iter()
                .filter(|f| fit.coefficient(**f).is_none());
            chart
                .draw_series(missing.map(|f| {
                    let x0 = f.index() as f64 - 0.4 + slot as f64 * bar_w;
                    Text::new("n/a", (x0, 0.03), (FONT, 11).into_font().color(&color))
                }))
                .map_err(e)?;
        }
        let label = format!(
            "{}, {}",
            response.description(),
            if paper { "paper" } else { "ours" }
        );
        chart
            .draw_series(bars.into_iter().map(move |(i, v)| {
                let x0 = i as f64 - 0.4 + slot as f64 * bar_w;
                Rectangle::new([(x0, 0.0), (x0 + bar_w * 0.92, v)], color.filled())
            }))
            .map_err(e)?
            .label(label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], color.filled()));
        if !paper && let Some(bt) = &table.bootstrap {
            // The bootstrap interval of |a_i| over max |a_j| of the fit: a whisker.
            let b = match response {
                Response::Z1max => &bt.z1max,
                Response::ContactPressure => &bt.contact_pressure,
            };
            let a_max = fit
                .coefficients
                .iter()
                .fold(0.0_f64, |m, c| m.max(c.value.abs()));
            let whiskers = b.coefficients.iter().filter(|_| a_max > 0.0).map(|(f, i)| {
                let (lo, hi) = (i.lo / a_max, i.hi / a_max);
                let (a, z) = if lo <= 0.0 && hi >= 0.0 {
                    (0.0, lo.abs().max(hi.abs()))
                } else {
                    (lo.abs().min(hi.abs()), lo.abs().max(hi.abs()))
                };
                let x = f.index() as f64 - 0.4 + slot as f64 * bar_w + bar_w * 0.46;
                PathElement::new(vec![(x, a), (x, z.min(1.3))], BLACK.stroke_width(2))
            });
            let series = chart.draw_series(whiskers).map_err(e)?;
            if slot == 0 {
                series
                    .label("95 % bootstrap interval, ours")
                    .legend(|(x, y)| {
                        PathElement::new([(x + 7, y - 7), (x + 7, y + 7)], BLACK.stroke_width(2))
                    });
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

/// Median, min and max of the response at each x, per line.
type Lines = BTreeMap<u64, (f64, Vec<(f64, f64, f64, f64)>)>;

/// Groups the finished runs into lines (by the `by` factor's value) of points
/// (x, median, min, max), in display units.
fn lines(records: &[RunRecord], plot: &OneFactorPlot) -> Lines {
    let mut groups: BTreeMap<u64, BTreeMap<u64, Vec<f64>>> = BTreeMap::new();
    for r in records {
        let Some(raw) = r.output(plot.response.name()) else {
            continue;
        };
        let y = match plot.response {
            Response::Z1max => raw * 1e9,
            Response::ContactPressure => raw * 1e-6,
        };
        if !y.is_finite() {
            continue;
        }
        let line = plot.by.map_or(0.0, |b| b.to_display(r.value(b)));
        let x = plot.x.to_display(r.value(plot.x));
        // Keys: the bits of positive floats sort as the floats do.
        groups
            .entry(line.to_bits())
            .or_default()
            .entry(x.to_bits())
            .or_default()
            .push(y);
    }
    groups
        .into_iter()
        .map(|(line, pts)| {
            let pts = pts
                .into_iter()
                .map(|(x, mut ys)| {
                    ys.sort_by(f64::total_cmp);
                    let m = ys.len();
                    let median = if m % 2 == 1 {
                        ys[m / 2]
                    } else {
                        0.5 * (ys[m / 2 - 1] + ys[m / 2])
                    };
                    (f64::from_bits(x), median, ys[0], ys[m - 1])
                })
                .collect();
            (line, (f64::from_bits(line), pts))
        })
        .collect()
}

/// Writes a one-factor figure (`fig8.svg` and the like), atomically: the
/// response against `plot.x` on a log x axis, one line per level of `plot.by`
/// (median over the replicates, a band from their min to max). The y axis is
/// logarithmic when every plotted value is positive, linear otherwise (a pad
/// in complete contact has z1max ≤ 0), and says which. Failed runs are left
/// out, and their count is written in the caption.
///
/// # Errors
///
/// [`StudyError::Plot`] when no finished run has a value or drawing fails,
/// [`StudyError::Io`] on writing.
pub fn plot_one_factor(
    path: &Path,
    records: &[RunRecord],
    plot: &OneFactorPlot,
) -> Result<(), StudyError> {
    let perr = |message: String| StudyError::Plot {
        path: path.to_path_buf(),
        message,
    };
    let lines = lines(records, plot);
    let all = || lines.values().flat_map(|(_, p)| p.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, _, lo, hi) in all() {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(lo);
        y1 = y1.max(hi);
    }
    if !x0.is_finite() {
        return Err(perr("no finished run to plot".into()));
    }
    let failed = records.iter().filter(|r| r.result.is_err()).count();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        // Pad the x range by 10 % in log: points off the frame's edge.
        let (xa, xb) = if x1 > x0 {
            (x0 / (x1 / x0).powf(0.05), x1 * (x1 / x0).powf(0.05))
        } else {
            (x0 / 1.5, x0 * 1.5)
        };
        let mut levels: Vec<f64> = all().map(|p| p.0).collect();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        let ctx = Ctx {
            levels,
            plot,
            lines: &lines,
            failed,
            xs: (xa, xb),
        };
        if y0 > 0.0 {
            let (ya, yb) = if y1 > y0 {
                (y0 / (y1 / y0).powf(0.05), y1 * (y1 / y0).powf(0.08))
            } else {
                (y0 / 2.0, y0 * 2.0)
            };
            draw_one_factor(&root, (ya..yb).log_scale(), true, &ctx)
        } else {
            let pad = 0.05 * (y1 - y0).max(1e-3);
            draw_one_factor(&root, (y0 - pad)..(y1 + 1.6 * pad), false, &ctx)
        }
        .map_err(perr)?;
    }
    write_atomic(path, svg.as_bytes())
}

struct Ctx<'a> {
    plot: &'a OneFactorPlot,
    lines: &'a Lines,
    failed: usize,
    xs: (f64, f64),
    /// The x values of the runs: the axis' tick marks.
    levels: Vec<f64>,
}

/// A colour-blind-safe palette (Okabe & Ito 2008).
const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(240, 228, 66),
];

fn draw_one_factor<Y>(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    y_range: Y,
    log_y: bool,
    ctx: &Ctx<'_>,
) -> Result<(), String>
where
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    let plot = ctx.plot;
    root.fill(&WHITE).map_err(e)?;
    let caption = if ctx.failed > 0 {
        let s = if ctx.failed == 1 { "" } else { "s" };
        format!("{} ({} failed run{s} left out)", plot.title, ctx.failed)
    } else {
        plot.title.clone()
    };
    let y_unit = match plot.response {
        Response::Z1max => "z1max [nm]",
        Response::ContactPressure => "max contact pressure [MPa]",
    };
    let y_desc = if log_y {
        format!("{y_unit}, log scale")
    } else {
        format!("{y_unit}, linear scale")
    };
    let mut chart = ChartBuilder::on(root)
        .caption(caption, (FONT, 20))
        .margin(14)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (ctx.xs.0..ctx.xs.1)
                .log_scale()
                .with_key_points(ctx.levels.clone()),
            y_range,
        )
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(format!("{}, log scale", plot.x.axis_label()))
        .light_line_style(RGBColor(235, 235, 235))
        .y_desc(y_desc)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 16))
        .x_label_formatter(&|x| trim(*x))
        .y_label_formatter(&|y| trim(*y))
        .draw()
        .map_err(e)?;
    for (k, (level, pts)) in ctx.lines.values().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        if pts.iter().any(|p| p.3 > p.2) {
            let band: Vec<(f64, f64)> = pts
                .iter()
                .map(|p| (p.0, p.2))
                .chain(pts.iter().rev().map(|p| (p.0, p.3)))
                .collect();
            chart
                .draw_series(std::iter::once(Polygon::new(
                    band,
                    color.mix(0.18).filled(),
                )))
                .map_err(e)?;
        }
        let label = match plot.by {
            Some(b) => match b.display_unit() {
                "-" => format!("{} = {}", b.symbol(), trim(*level)),
                u => format!("{} = {} {u}", b.symbol(), trim(*level)),
            },
            None => "median over seeds".to_string(),
        };
        chart
            .draw_series(LineSeries::new(
                pts.iter().map(|p| (p.0, p.1)),
                color.stroke_width(2),
            ))
            .map_err(e)?
            .label(label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2)));
        chart
            .draw_series(
                pts.iter()
                    .map(|p| Circle::new((p.0, p.1), 3, color.filled())),
            )
            .map_err(e)?;
    }
    let banded = ctx.lines.values().any(|(_, p)| p.iter().any(|q| q.3 > q.2));
    if banded {
        let grey = RGBColor(120, 120, 120);
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(e)?
            .label("band: min–max over seeds")
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 18, y + 5)], grey.mix(0.3).filled())
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

/// A short tick label: up to 3 significant figures, no trailing zeros.
fn trim(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{x:.1e}");
    }
    let digits = (2 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Writes `residuals.svg`: for each fitted factor of a power-law fit, its partial
/// residuals (e + a_j ln x_j against ln x_j, one dot a run), the fitted line of slope
/// a_j, and the median of each tenth of the x range, in eight panels (two rows of four).
/// A band that bends away from its line is where the factor's effect is no power law.
///
/// # Errors
///
/// [`StudyError::Plot`] when drawing fails, [`StudyError::Io`] on writing.
pub fn plot_partial_residuals(
    path: &Path,
    title: &str,
    residuals: &[crate::PartialResiduals],
) -> Result<(), StudyError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 640)).into_drawing_area();
        draw_partial_residuals(&root, title, residuals).map_err(|message| StudyError::Plot {
            path: path.to_path_buf(),
            message,
        })?;
    }
    write_atomic(path, svg.as_bytes())
}

fn draw_partial_residuals(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    residuals: &[crate::PartialResiduals],
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let root = root.titled(title, (FONT, 20)).map_err(e)?;
    let panels = root.split_evenly((2, 4));
    for (panel, pr) in panels.iter().zip(residuals) {
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in &pr.points {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !(x0.is_finite() && y0.is_finite()) || x1 <= x0 {
            continue;
        }
        let pad = 0.05 * (y1 - y0).max(1e-9);
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!(
                    "{} ({}): a = {:.2}",
                    pr.factor.symbol(),
                    pr.factor.name(),
                    pr.exponent
                ),
                (FONT, 15),
            )
            .margin(6)
            .x_label_area_size(32)
            .y_label_area_size(42)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(format!("ln {} (SI)", pr.factor.symbol()))
            .y_desc("partial residual")
            .light_line_style(RGBColor(238, 238, 238))
            .label_style((FONT, 11))
            .axis_desc_style((FONT, 12))
            .x_labels(4)
            .y_labels(5)
            .draw()
            .map_err(e)?;
        chart
            .draw_series(
                pr.points
                    .iter()
                    .map(|&(x, y)| Circle::new((x, y), 1, PALETTE[0].mix(0.45).filled())),
            )
            .map_err(e)?;
        // The fitted line through the points' centroid.
        let n = pr.points.len() as f64;
        let (mx, my) = pr
            .points
            .iter()
            .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x / n, b + y / n));
        let line = |x: f64| my + pr.exponent * (x - mx);
        chart
            .draw_series(LineSeries::new(
                [(x0, line(x0)), (x1, line(x1))],
                BLACK.stroke_width(1),
            ))
            .map_err(e)?;
        // Medians of tenths of the x range: the shape of the band.
        let mut bins: Vec<Vec<f64>> = vec![Vec::new(); 10];
        for &(x, y) in &pr.points {
            let k = (((x - x0) / (x1 - x0)) * 10.0).floor().clamp(0.0, 9.0) as usize;
            bins[k].push(y);
        }
        let medians: Vec<(f64, f64)> = bins
            .iter_mut()
            .enumerate()
            .filter(|(_, b)| b.len() >= 3)
            .map(|(k, b)| {
                b.sort_by(f64::total_cmp);
                (
                    x0 + (k as f64 + 0.5) * (x1 - x0) / 10.0,
                    crate::quantile(b, 0.5),
                )
            })
            .collect();
        chart
            .draw_series(LineSeries::new(medians, PALETTE[1].stroke_width(2)))
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
