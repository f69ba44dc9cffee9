//! `surface.svg`: a height map of a window of the disk, and its autocorrelation
//! along X and Y against the target.

use hdi::surface::Surface;
use hdi::surface::stats::Autocorrelation;
use plotters::prelude::*;

use super::{FONT, Mark, axis, legend, text, tick};

/// What the surface plot shows.
#[derive(Clone)]
pub struct SurfacePlot<'a> {
    /// The grid.
    pub surface: &'a Surface,
    /// The title line (kind, σ, λ*, seed).
    pub title: String,
    /// Target ρ at lag ℓ [m] along X (`true`) or Y, if the kind has one.
    pub target: &'a dyn Fn(f64, bool) -> Option<f64>,
    /// Largest lag drawn [cells].
    pub max_lag: usize,
    /// Lags marked with points [cells].
    pub marked: &'a [usize],
    /// Whether to mark ρ = 0.1, the level that defines the correlation length (random
    /// kinds).
    pub ten_percent: bool,
}

/// Side of the height map window [nodes]: about ten correlation lengths, at most 400.
const MAX_WINDOW: usize = 400;

/// Most cells of the drawn map along a side: a wider window is drawn in block means
/// of b × b nodes, so that the SVG stays well under 2 MB (at most 100² rectangles).
const MAX_CELLS: usize = 100;

/// Colour levels of the height map.
const LEVELS: usize = 48;

/// Viridis (matplotlib's perceptually uniform map) at nine even stops.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 45, 123),
    (59, 82, 139),
    (44, 114, 142),
    (33, 145, 140),
    (40, 174, 128),
    (94, 201, 98),
    (173, 220, 48),
    (253, 231, 37),
];

/// Viridis at u ∈ [0, 1], linear between the stops.
#[must_use]
fn viridis(u: f64) -> RGBColor {
    let u = u.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let k = (u.floor() as usize).min(VIRIDIS.len() - 2);
    let f = u - k as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The SVG text of the surface plot.
///
/// # Errors
/// The backend's message, if drawing fails.
pub fn surface_svg(plot: &SurfacePlot<'_>, window: usize) -> Result<String, String> {
    let s = plot.surface;
    let w_x = window.min(s.nx()).clamp(1, MAX_WINDOW);
    let w_y = window.min(s.ny()).clamp(1, MAX_WINDOW);
    let b = w_x.max(w_y).div_ceil(MAX_CELLS);
    let (c_x, c_y) = ((w_x / b).max(1), (w_y / b).max(1));
    let (w_x, w_y) = ((c_x * b).min(s.nx()), (c_y * b).min(s.ny()));
    let (dx_um, dy_um) = (s.dx() * 1e6, s.dy() * 1e6);
    // Cell (ci, cj) holds the mean of nodes [ci b, (ci + 1) b) × [cj b, (cj + 1) b).
    let block = |ci: usize, cj: usize| {
        let mut sum = 0.0;
        for j in cj * b..(cj + 1) * b {
            for i in ci * b..(ci + 1) * b {
                sum += s.node(i as isize, j as isize);
            }
        }
        sum / (b * b) as f64 * 1e9
    };
    let nm: Vec<f64> = (0..c_y)
        .flat_map(|cj| (0..c_x).map(move |ci| (ci, cj)))
        .map(|(ci, cj)| block(ci, cj))
        .collect();
    let (cdx, cdy) = (b as f64 * dx_um, b as f64 * dy_um);
    let (mut lo, mut hi) = nm
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if lo >= hi || !lo.is_finite() || !hi.is_finite() {
        lo -= 0.5;
        hi += 0.5;
    }
    let range = axis(lo, hi);
    let (lo, hi) = (range.start, range.end);
    let level = |v: f64| {
        (((v - lo) / (hi - lo)) * LEVELS as f64)
            .floor()
            .clamp(0.0, (LEVELS - 1) as f64) as usize
    };
    let color = |l: usize| viridis((l as f64 + 0.5) / LEVELS as f64);

    let acf = Autocorrelation::of(s);
    let max_lag = plot.max_lag.min(s.nx() / 2).min(s.ny() / 2).max(1);

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(text)?;
        let (title, rest) = root.split_vertically(40);
        title.titled(&plot.title, (FONT, 20)).map_err(text)?;
        let (map_area, rest) = rest.split_horizontally(560);
        let (bar_area, acf_area) = rest.split_horizontally(110);
        let (acf_area, acf_legend) = acf_area.split_vertically(440);

        // Height map; Y up, as the disk's frame.
        let (lx, ly) = (w_x as f64 * dx_um, w_y as f64 * dy_um);
        let mut chart = ChartBuilder::on(&map_area)
            .caption(
                if b == 1 {
                    format!("height map of the first {w_x} x {w_y} nodes ({lx:.0} x {ly:.0} µm)")
                } else {
                    format!("height map, first {w_x} x {w_y} nodes ({lx:.0} x {ly:.0} µm), means of {b} x {b}")
                },
                (FONT, 16),
            )
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(axis(0.0, lx), axis(0.0, ly))
            .map_err(text)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("X [µm] (disk motion)")
            .y_desc("Y [µm]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(text)?;
        // One rectangle per run of equal level along a row, and rows of the same
        // levels merged (a wave along X alone is one rectangle per run): node (i, j)
        // covers [i Δx, (i + 1) Δx) × [j Δy, (j + 1) Δy).
        let levels: Vec<Vec<usize>> = (0..c_y)
            .map(|j| {
                nm[j * c_x..(j + 1) * c_x]
                    .iter()
                    .map(|&v| level(v))
                    .collect()
            })
            .collect();
        let mut cells = Vec::new();
        let mut j = 0;
        while j < c_y {
            let mut j_end = j + 1;
            while j_end < c_y && levels[j_end] == levels[j] {
                j_end += 1;
            }
            let row = &levels[j];
            let mut start = 0;
            while start < c_x {
                let l = row[start];
                let mut end = start + 1;
                while end < c_x && row[end] == l {
                    end += 1;
                }
                cells.push(Rectangle::new(
                    [
                        (start as f64 * cdx, j as f64 * cdy),
                        (end as f64 * cdx, j_end as f64 * cdy),
                    ],
                    color(l).filled(),
                ));
                start = end;
            }
            j = j_end;
        }
        chart.draw_series(cells).map_err(text)?;

        // Colour bar.
        let mut bar = ChartBuilder::on(&bar_area)
            .caption("s [nm]", (FONT, 15))
            .margin_top(10)
            .margin_bottom(50)
            .margin_left(6)
            .margin_right(6)
            .right_y_label_area_size(56)
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(text)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&tick)
            .label_style((FONT, 13))
            .draw()
            .map_err(text)?;
        let step = (hi - lo) / LEVELS as f64;
        bar.draw_series((0..LEVELS).map(|l| {
            let y0 = lo + l as f64 * step;
            Rectangle::new([(0.0, y0), (1.0, y0 + step)], color(l).filled())
        }))
        .map_err(text)?;

        // ACF.
        let lag_um = |k: usize, d: f64| k as f64 * d;
        let l_max = max_lag as f64 * dx_um.max(dy_um);
        // Down to the lowest value drawn, and at least to -0.2 so that 0 shows.
        let rho_lo = (0..=max_lag)
            .flat_map(|k| [acf.at(k as isize, 0), acf.at(0, k as isize)])
            .chain(
                (0..=100).filter_map(|k| (plot.target)(l_max * 1e-6 * f64::from(k) / 100.0, true)),
            )
            .fold(-0.2f64, f64::min)
            - 0.05;
        let mut chart = ChartBuilder::on(&acf_area)
            .caption("normalised autocorrelation ρ against lag", (FONT, 16))
            .margin(10)
            .margin_right(20)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(axis(0.0, l_max), axis(rho_lo, 1.05))
            .map_err(text)?;
        chart
            .configure_mesh()
            .x_desc("lag ℓ [µm]")
            .y_desc("ρ [-]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .light_line_style(WHITE.mix(0.0))
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(text)?;
        let grey = RGBColor(150, 150, 150);
        if plot.ten_percent {
            chart
                .draw_series(LineSeries::new(vec![(0.0, 0.1), (l_max, 0.1)], grey))
                .map_err(text)?;
        }
        let blue = RGBColor(31, 119, 180);
        let orange = RGBColor(255, 127, 14);
        let measured = |along_x: bool| -> Vec<(f64, f64)> {
            // The lags within l_max, up to half the period along that axis (beyond it
            // the periodic ACF repeats itself).
            let half = if along_x { s.nx() } else { s.ny() } / 2;
            let n = ((l_max / if along_x { dx_um } else { dy_um }).floor())
                .clamp(0.0, half.max(1) as f64) as usize;
            (0..=n)
                .map(|k| {
                    if along_x {
                        (lag_um(k, dx_um), acf.at(k as isize, 0))
                    } else {
                        (lag_um(k, dy_um), acf.at(0, k as isize))
                    }
                })
                .collect()
        };
        chart
            .draw_series(LineSeries::new(measured(true), blue.stroke_width(2)))
            .map_err(text)?
            .label("measured along X, ρ(ℓ, 0)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], blue.stroke_width(2))
            });
        chart
            .draw_series(LineSeries::new(measured(false), orange.stroke_width(2)))
            .map_err(text)?
            .label("measured along Y, ρ(0, ℓ)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], orange.stroke_width(2))
            });
        let same = (0..=20).all(|k| {
            let l = l_max * 1e-6 * f64::from(k) / 20.0;
            match ((plot.target)(l, true), (plot.target)(l, false)) {
                (Some(a), Some(b)) => (a - b).abs() < 1e-12,
                (None, None) => true,
                _ => false,
            }
        });
        let fine = 400;
        let target_x: Vec<(f64, f64)> = (0..=fine)
            .filter_map(|k| {
                let l = l_max * k as f64 / fine as f64;
                (plot.target)(l * 1e-6, true).map(|r| (l, r))
            })
            .collect();
        if !target_x.is_empty() {
            chart
                .draw_series(DashedLineSeries::new(
                    target_x.clone(),
                    7,
                    4,
                    BLACK.stroke_width(2),
                ))
                .map_err(text)?
                .label(if same {
                    "target (X and Y)"
                } else {
                    "target along X"
                })
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 8, y)], BLACK.stroke_width(2)));
        }
        let target_y: Vec<(f64, f64)> = (0..=fine)
            .filter_map(|k| {
                let l = l_max * k as f64 / fine as f64;
                (plot.target)(l * 1e-6, false).map(|r| (l, r))
            })
            .collect();
        if !target_y.is_empty() && !same {
            chart
                .draw_series(DashedLineSeries::new(
                    target_y.clone(),
                    2,
                    3,
                    BLACK.stroke_width(2),
                ))
                .map_err(text)?
                .label("target along Y")
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
                });
        }
        chart
            .draw_series(
                plot.marked.iter().filter(|&&k| k <= max_lag).map(|&k| {
                    Circle::new((lag_um(k, dx_um), acf.at(k as isize, 0)), 4, blue.filled())
                }),
            )
            .map_err(text)?;
        chart
            .draw_series(plot.marked.iter().filter(|&&k| k <= max_lag).map(|&k| {
                Circle::new(
                    (lag_um(k, dy_um), acf.at(0, k as isize)),
                    4,
                    orange.filled(),
                )
            }))
            .map_err(text)?;
        let mut entries = vec![
            (
                Mark::Line(blue, 2, false),
                "measured along X, ρ(ℓ, 0) (dots: the lags in the JSON)".to_owned(),
            ),
            (
                Mark::Line(orange, 2, false),
                "measured along Y, ρ(0, ℓ)".to_owned(),
            ),
        ];
        match (target_x.is_empty(), target_y.is_empty() || same) {
            (true, _) => entries.push((Mark::Blank, "(no target ACF for this kind)".to_owned())),
            (false, true) => entries.push((
                Mark::Line(BLACK, 2, true),
                "target, along X and Y".to_owned(),
            )),
            (false, false) => {
                entries.push((Mark::Line(BLACK, 2, true), "target along X".to_owned()));
                entries.push((Mark::Line(BLACK, 1, true), "target along Y".to_owned()));
            }
        }
        if plot.ten_percent {
            entries.push((
                Mark::Line(grey, 1, false),
                "ρ = 0.1: its lag is the correlation length".to_owned(),
            ));
        }
        legend(&acf_legend, 14, &entries)?;
        root.present().map_err(text)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_ends_at_its_stops() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(0.5), RGBColor(33, 145, 140));
    }
}
