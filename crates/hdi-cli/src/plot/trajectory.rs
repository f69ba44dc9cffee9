//! `trajectory.svg`: pad 1 over its disk, and its bouncing height g_1 against time
//! with its regimes, as the paper's Fig. 7.

use hdi::slider::{Params, REGIMES, Run, regime_name};
use plotters::prelude::*;

use super::{
    FONT, LEGEND, Mark, WIDTH, axis, legend, min_max, regime_bands, regime_color, text, tick,
};

/// The SVG text of the trajectory plot of `run` (a run of `params`).
///
/// Top panel: the disk surface s under pad 1 (grey, the disk solid below it) and the
/// height of pad 1's bottom z_p1 = s + g_1 (blue). Bottom panel: g_1 itself (the
/// paper's Fig. 7) over bands coloured by pad 1's regime, with the lubricant surface
/// g = h, the start of the statistics window and z1max marked. Times in µs, heights in
/// nm; long series are decimated to the min and max of each pixel column.
///
/// # Errors
/// The backend's message, if drawing fails.
pub fn trajectory_svg(params: &Params, run: &Run) -> Result<String, String> {
    let traj = &run.trajectory;
    let us: Vec<f64> = traj.t.iter().map(|t| t * 1e6).collect();
    let nm = |v: &[f64]| v.iter().map(|x| x * 1e9).collect::<Vec<f64>>();
    let gap = nm(&traj.gap[0]);
    let disk = nm(&traj.disk[0]);
    let pad: Vec<f64> = gap.iter().zip(&disk).map(|(g, s)| g + s).collect();
    let (t0, t1) = (0.0, params.solver.duration * 1e6);
    let columns = (WIDTH - LEGEND) as usize - 100;
    let h_nm = params.lubricant.thickness * 1e9;
    let z1max = run.summary.z1max * 1e9;
    let settle = params.solver.settle_time * 1e6;

    let range = |vs: &[&[f64]], extra: &[f64]| {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in vs.iter().flat_map(|v| v.iter()).chain(extra) {
            if v.is_finite() {
                lo = lo.min(*v);
                hi = hi.max(*v);
            }
        }
        let (lo, hi) = if !lo.is_finite() || !hi.is_finite() {
            (-1.0, 1.0)
        } else if lo >= hi {
            (lo - 1.0, hi + 1.0)
        } else {
            let pad = 0.08 * (hi - lo);
            (lo - pad, hi + pad)
        };
        let r = axis(lo, hi);
        (r.start, r.end)
    };

    // The z1max marker, at the time the run found it (inside a step, between samples).
    let peak = run
        .summary
        .z1max
        .is_finite()
        .then_some((run.summary.z1max_time * 1e6, z1max));

    let grey = RGBColor(190, 190, 190);
    let film = RGBColor(30, 120, 200);
    let window = RGBColor(90, 90, 90);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(text)?;
        let (title, rest) = root.split_vertically(44);
        let (top, rest) = rest.split_vertically(360);
        let (bottom, foot) = rest.split_vertically(420);
        let (top, top_legend) = top.split_horizontally(WIDTH - LEGEND);
        let (bottom, bottom_legend) = bottom.split_horizontally(WIDTH - LEGEND);
        let pressure = run.summary.max_contact_pressure;
        let pressure = if pressure >= 1e9 {
            format!("{:.3} GPa", pressure * 1e-9)
        } else {
            format!("{:.1} MPa", pressure * 1e-6)
        };
        title
            .titled(
                &format!("Pad 1 (the trailing pad) over the disk: z1max = {z1max:.3} nm, max contact pressure = {pressure}"),
                (FONT, 22),
            )
            .map_err(text)?;

        // Top: the disk under pad 1 and pad 1's bottom.
        let (lo, hi) = range(&[&disk, &pad], &[]);
        let mut chart = ChartBuilder::on(&top)
            .caption("(a) pad 1 above the disk surface under it", (FONT, 17))
            .margin_left(10)
            .margin_right(20)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(axis(t0, t1), lo..hi)
            .map_err(text)?;
        chart
            .configure_mesh()
            .x_desc("time t [µs]")
            .y_desc("height [nm]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 16))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(text)?;
        let mut ground = min_max(&us, &disk, t0, t1, columns);
        ground.push((t1, lo));
        ground.push((t0, lo));
        chart
            .draw_series(std::iter::once(Polygon::new(ground, grey.filled())))
            .map_err(text)?;
        chart
            .draw_series(LineSeries::new(
                min_max(&us, &pad, t0, t1, columns),
                BLUE.stroke_width(1),
            ))
            .map_err(text)?;
        legend(
            &top_legend,
            70,
            &[
                (Mark::Fill(grey), "disk surface s under pad 1".to_owned()),
                (Mark::Blank, "(the disk solid below it)".to_owned()),
                (
                    Mark::Line(BLUE, 2, false),
                    "bottom of pad 1, z_p1 = s + g1".to_owned(),
                ),
                (Mark::Blank, "(below s: Hertzian indentation)".to_owned()),
            ],
        )?;

        // Bottom: g1 with its regimes.
        let (lo, hi) = range(&[&gap], &[0.0, h_nm]);
        let mut chart = ChartBuilder::on(&bottom)
            .caption(
                "(b) bouncing height of pad 1, g1 = z_p1 - s (the paper's Fig. 7)",
                (FONT, 17),
            )
            .margin_left(10)
            .margin_right(20)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(axis(t0, t1), lo..hi)
            .map_err(text)?;
        let bands = regime_bands(&us, &traj.regime[0], t0, t1, columns);
        chart
            .draw_series(
                bands
                    .iter()
                    .map(|&(a, b, r)| Rectangle::new([(a, lo), (b, hi)], regime_color(r).filled())),
            )
            .map_err(text)?;
        chart
            .configure_mesh()
            .x_desc("time t [µs]")
            .y_desc("gap g1 [nm]")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 16))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(text)?;
        let dashed = |y: f64, color: RGBColor| {
            DashedLineSeries::new(vec![(t0, y), (t1, y)], 8, 5, color.stroke_width(1))
        };
        chart.draw_series(dashed(0.0, BLACK)).map_err(text)?;
        chart.draw_series(dashed(h_nm, film)).map_err(text)?;
        if settle > t0 {
            chart
                .draw_series(LineSeries::new(
                    vec![(settle, lo), (settle, hi)],
                    window.stroke_width(2),
                ))
                .map_err(text)?;
        }
        chart
            .draw_series(LineSeries::new(
                min_max(&us, &gap, t0, t1, columns),
                BLACK.stroke_width(1),
            ))
            .map_err(text)?;
        if z1max.is_finite() {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(settle, z1max), (t1, z1max)],
                    3,
                    3,
                    RED.stroke_width(1),
                ))
                .map_err(text)?;
        }
        if let Some(p) = peak {
            chart
                .draw_series(std::iter::once(Circle::new(p, 5, RED.filled())))
                .map_err(text)?;
        }
        let mut entries: Vec<(Mark, String)> = REGIMES
            .iter()
            .map(|&r| {
                (
                    Mark::Fill(regime_color(r)),
                    format!("pad 1 {}", regime_name(r)),
                )
            })
            .collect();
        entries.extend([
            (Mark::Line(BLACK, 2, false), "g1".to_owned()),
            (
                Mark::Line(BLACK, 1, true),
                "g = 0: the disk surface".to_owned(),
            ),
            (
                Mark::Line(film, 1, true),
                format!("g = h = {h_nm} nm: the lubricant"),
            ),
            (
                Mark::Line(window, 2, false),
                format!("statistics from t = {} µs", tick(&settle)),
            ),
            (Mark::Dot(RED), "z1max, the largest g1 after it".to_owned()),
            (Mark::Line(RED, 1, true), format!("z1max = {z1max:.3} nm")),
        ]);
        legend(&bottom_legend, 60, &entries)?;

        let notes = [
            "Regimes: flying = above the lubricant, no bridge; diving = in the lubricant, off the disk; contacting = on the disk;"
                .to_owned(),
            "jumping = above the lubricant, meniscus bridge stretched. A band shows, per pixel column, the regime farthest off the disk."
                .to_owned(),
            format!(
                "Curves are the min and max of the {} samples (every {} ns) in each pixel column, so no peak is lost.",
                traj.len(),
                params.solver.output_interval * 1e9
            ),
        ];
        for (k, line) in notes.iter().enumerate() {
            foot.draw(&Text::new(
                line.as_str(),
                (20, 8 + 22 * k as i32),
                (FONT, 14).into_font(),
            ))
            .map_err(text)?;
        }
        root.present().map_err(text)?;
    }
    Ok(svg)
}
