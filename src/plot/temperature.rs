//! The flash-temperature map: the surface temperature rise over the
//! contact patch, each element of the traction map coloured by its rise,
//! with the colour bar in kelvin and the hottest point marked.

use super::axes::{anchored_text, draw_axes, draw_colour_bar, nice_ticks, tick_label};
use super::depth::sequential_colour;
use super::slipmap::{cell_rect, CellRaster, Cells};
use super::style::Palette;
use super::ChartFrame;
use crate::temperature::TemperatureField;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

/// Draws `field` on `area` (axes in mm, equal scales): every element's
/// rise at its centre, the ellipse's outline, the largest rise marked, the
/// colour bar on the right, `caption` above. Returns where the plot
/// landed (data in mm).
///
/// # Errors
/// The backend's drawing error.
pub fn draw_temperature_map<DB: CellRaster>(
    area: &DrawingArea<DB, Shift>,
    field: &TemperatureField,
    palette: &Palette,
    caption: &str,
) -> Result<ChartFrame, DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&palette.background)?;
    let px = |v: f64| palette.px(v);
    let font = |size: f64| palette.font(size);
    if field.x.is_empty() || !(field.a > 0.0 && field.b > 0.0) {
        area.draw(&Text::new("no temperature result", (10, 10), font(14.0)))?;
        return Ok(ChartFrame::default());
    }
    let (a, b) = (field.a * 1e3, field.b * 1e3);
    let (w, _) = area.dim_in_pixel();
    let bar_w = px(78.0);
    let (plot_area, bar_area) = area.split_horizontally(w.saturating_sub(bar_w));
    let (pw, ph) = plot_area.dim_in_pixel();
    let aspect = pw.max(1) as f64 / ph.max(1) as f64;
    let half_y = b.max(a / aspect) * 1.3;
    let half_x = half_y * aspect;
    anchored_text(
        &plot_area,
        caption,
        ((pw / 2) as i32, px(4.0) as i32),
        (HPos::Center, VPos::Top),
        &font(14.0),
    )?;
    let (m_top, m_bottom) = (px(28.0), px(36.0));
    let mut chart = ChartBuilder::on(&plot_area)
        .margin(px(6.0))
        .margin_top(m_top)
        .margin_left(px(44.0))
        .margin_bottom(m_bottom)
        .build_cartesian_2d(-half_x..half_x, -half_y..half_y)?;
    draw_axes(
        &plot_area,
        &chart,
        "x [mm] (rolling)",
        "y [mm]",
        false,
        palette,
    )?;
    let hot = if field.max_rise > 0.0 {
        field.max_rise
    } else {
        1.0
    };
    let rects = (0..field.x.len())
        .map(|k| {
            cell_rect(
                &chart,
                (field.x[k], field.y[k], field.dx[k], field.dy[k]),
                sequential_colour(field.rise[k] / hot),
            )
        })
        .collect();
    area.draw(&Cells {
        origin: (0, 0),
        rects,
    })?;
    let outline = super::ellipse::ellipse_outline(a, b);
    chart.draw_series(LineSeries::new(
        outline,
        palette.foreground.stroke_width(px(1.0)),
    ))?;
    if field.max_rise > 0.0 {
        let (x, y) = (field.max_rise_x * 1e3, field.max_rise_y * 1e3);
        let d = 0.04 * a;
        for (p, q) in [
            ((x - d, y - d), (x + d, y + d)),
            ((x - d, y + d), (x + d, y - d)),
        ] {
            chart.draw_series(std::iter::once(PathElement::new(
                vec![p, q],
                palette.foreground.stroke_width(px(2.0)),
            )))?;
        }
    }
    // The colour bar, 0 to the largest rise.
    let (_, bh) = bar_area.dim_in_pixel();
    let (ticks, step) = nice_ticks(0.0, hot, 6);
    draw_colour_bar(
        &bar_area,
        palette,
        (m_top as i32, bh.saturating_sub(m_bottom) as i32),
        sequential_colour,
        (0.0, hot),
        &ticks,
        |t| tick_label(t, step),
        "K",
    )?;
    Ok(ChartFrame::of_plot(
        chart.plotting_area(),
        (-half_x, half_x),
        (-half_y, half_y),
    ))
}
