//! Axes, ticks, grid and legends drawn from plotters primitives only
//! (lines and single-line, anchored text).
//!
//! plotters measures text through the DOM in the browser (a `<span>` with
//! a `style` attribute), which a page under `style-src 'self'` refuses and
//! which forces a layout per label. Nothing here measures text: labels are
//! anchored (centre, right, ...) and the canvas or SVG aligns them.

use super::slipmap::{CellRaster, Cells};
use super::style::Palette;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Ticks at 1, 2 or 5 times a power of ten, at most about `max_ticks` of
/// them, covering lo..=hi.
pub fn nice_ticks(lo: f64, hi: f64, max_ticks: usize) -> (Vec<f64>, f64) {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        return (vec![lo], 1.0);
    }
    let raw = span / max_ticks.max(2) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let ticks = (first..=last).map(|k| k as f64 * step).collect();
    (ticks, step)
}

/// A tick label with as many decimals as the step needs.
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil().max(0.0) as usize
    };
    let s = format!("{:.*}", decimals, v);
    if s.starts_with('-') && s.trim_start_matches(['-', '0', '.']).is_empty() {
        s[1..].to_string()
    } else {
        s
    }
}

/// A vertical colour bar in `area` from pixel row `top` to `bottom` (16
/// px wide at x = 10 px): `colour(t)` at the fraction t of the way from
/// the value `lo` (bottom) to `hi` (top), a tick and its label at each
/// value of `ticks` (`label` writes it), `unit` above the bar. The bar's
/// pixel rows are painted as one image where the backend can (one
/// rectangle a row otherwise, as in SVG): a row at a time, a canvas took
/// a fill style per row, hundreds of calls a paint.
#[allow(clippy::too_many_arguments)]
pub fn draw_colour_bar<DB: CellRaster>(
    area: &DrawingArea<DB, Shift>,
    palette: &Palette,
    (top, bottom): (i32, i32),
    colour: impl Fn(f64) -> RGBColor,
    (lo, hi): (f64, f64),
    ticks: &[f64],
    label: impl Fn(f64) -> String,
    unit: &str,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let px = |v: f64| palette.px(v);
    let (left, right) = (px(10.0) as i32, px(26.0) as i32);
    let steps = (bottom - top).max(1);
    // Cells are in the backend's pixels: the area's offset added.
    let (x0, y0) = area.get_base_pixel();
    let rects = (0..steps)
        .map(|k| {
            let t = 1.0 - (k as f64 + 0.5) / steps as f64;
            (
                (x0 + left, y0 + top + k),
                (x0 + right, y0 + top + k + 1),
                colour(t),
            )
        })
        .collect();
    area.draw(&Cells {
        origin: (x0 + left, y0 + top),
        rects,
    })?;
    area.draw(&Rectangle::new(
        [(left, top), (right, bottom)],
        palette.foreground.stroke_width(px(1.0)),
    ))?;
    for &t in ticks {
        let y = bottom - ((t - lo) / (hi - lo) * (bottom - top) as f64) as i32;
        area.draw(&PathElement::new(
            vec![(right, y), (right + px(4.0) as i32, y)],
            palette.foreground.stroke_width(px(1.0)),
        ))?;
        anchored_text(
            area,
            &label(t),
            (right + px(6.0) as i32, y),
            (HPos::Left, VPos::Center),
            &palette.font(11.0),
        )?;
    }
    anchored_text(
        area,
        unit,
        (left, top - px(6.0) as i32),
        (HPos::Left, VPos::Bottom),
        &palette.font(11.0),
    )
}

/// Text anchored at `pos` (backend pixels relative to `area`).
pub fn anchored_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    pos: (i32, i32),
    anchor: (HPos, VPos),
    style: &TextStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = style.pos(Pos::new(anchor.0, anchor.1));
    area.draw(&Text::new(text.to_string(), pos, style))
}

/// The half-height of a contact chart's y range (mm) that leaves `room`
/// pixels between a mark at `reach` mm from the centre and the plot's
/// edge, on a plot `plot_px` pixels tall: labels set in pixels beside the
/// marks then clear the axes at any scale (in data units they would run
/// into them on a small chart). At least `fit`, the range that fits the
/// ellipse.
pub fn half_height_with_room(fit: f64, reach: f64, room: f64, plot_px: f64) -> f64 {
    // (half - reach) * plot_px / (2 half) >= room.
    let share = 1.0 - 2.0 * room / plot_px.max(1.0);
    if share > 0.2 {
        fit.max(reach / share)
    } else {
        fit
    }
}

/// The rolling direction of a contact chart: an arrow at height `y` (mm)
/// from x = `x0` to `x1` with "rolling" set above its tail, and the label
/// "leading edge x = +a" set with its top `below_y` mm down and its left
/// at `edge_x` mm, both in pixels from the marks they name (see
/// [`half_height_with_room`] for the room they need).
///
/// # Errors
/// The backend's drawing error.
#[allow(clippy::too_many_arguments)]
pub fn draw_rolling_marks<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &mut ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    (x0, x1, y): (f64, f64, f64),
    (edge_x, below_y): (f64, f64),
    font_css: f64,
    pal: &Palette,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (bx, by) = area.get_base_pixel();
    let at = |p: (f64, f64)| {
        let q = chart.backend_coord(&p);
        (q.0 - bx, q.1 - by)
    };
    let gap = pal.px(3.0) as i32;
    let head = 0.2 * (x1 - x0) / 1.2;
    let tail = at((x0, y));
    let head_px = (at((x1, y)).0, tail.1);
    let tip = (at((x1 + head, y)).0, tail.1);
    let half = pal.px(4.0) as i32;
    let edge = at((edge_x, below_y));
    chart.draw_series(LineSeries::new(
        vec![(x0, y), (x1, y)],
        pal.foreground.stroke_width(pal.px(2.0)),
    ))?;
    area.draw(&Polygon::new(
        vec![
            (head_px.0, head_px.1 - half),
            tip,
            (head_px.0, head_px.1 + half),
        ],
        pal.foreground.filled(),
    ))?;
    let font = pal.font(font_css);
    anchored_text(
        area,
        "rolling",
        (tail.0, tail.1 - gap),
        (HPos::Left, VPos::Bottom),
        &font,
    )?;
    anchored_text(
        area,
        "leading edge x = +a",
        (edge.0, edge.1 + gap),
        (HPos::Left, VPos::Top),
        &font,
    )
}

/// Draws the frame, ticks, grid (optional), tick labels and axis titles of
/// `chart` on `area` (the drawing area the chart was built on, or one that
/// contains it).
pub fn draw_axes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    x_title: &str,
    y_title: &str,
    grid: bool,
    pal: &Palette,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (x0, y0) = area.get_base_pixel();
    let to_area = |p: (i32, i32)| (p.0 - x0, p.1 - y0);
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let (left, right, top, bottom) = (xr.start - x0, xr.end - x0, yr.start - y0, yr.end - y0);
    let xs = chart.x_range();
    let ys = chart.y_range();
    let fg = pal.foreground;
    let tick = pal.px(5.0) as i32;
    let font = pal.font(12.0);
    // A reversed axis (depth growing downwards) ticks as its sorted range.
    let (xt, xstep) = nice_ticks(xs.start.min(xs.end), xs.start.max(xs.end), 8);
    let (yt, ystep) = nice_ticks(ys.start.min(ys.end), ys.start.max(ys.end), 6);
    for &x in &xt {
        let (px, _) = to_area(chart.backend_coord(&(x, ys.start)));
        if grid {
            area.draw(&PathElement::new(
                vec![(px, top), (px, bottom)],
                fg.mix(0.12).stroke_width(pal.px(1.0)),
            ))?;
        }
        area.draw(&PathElement::new(
            vec![(px, bottom), (px, bottom + tick)],
            fg.stroke_width(pal.px(1.0)),
        ))?;
        anchored_text(
            area,
            &tick_label(x, xstep),
            (px, bottom + tick + pal.px(2.0) as i32),
            (HPos::Center, VPos::Top),
            &font,
        )?;
    }
    for &y in &yt {
        let (_, py) = to_area(chart.backend_coord(&(xs.start, y)));
        if grid {
            area.draw(&PathElement::new(
                vec![(left, py), (right, py)],
                fg.mix(0.12).stroke_width(pal.px(1.0)),
            ))?;
        }
        area.draw(&PathElement::new(
            vec![(left - tick, py), (left, py)],
            fg.stroke_width(pal.px(1.0)),
        ))?;
        anchored_text(
            area,
            &tick_label(y, ystep),
            (left - tick - pal.px(3.0) as i32, py),
            (HPos::Right, VPos::Center),
            &font,
        )?;
    }
    area.draw(&PathElement::new(
        vec![(left, top), (left, bottom), (right, bottom)],
        fg.stroke_width(pal.px(1.0)),
    ))?;
    anchored_text(
        area,
        x_title,
        ((left + right) / 2, bottom + tick + pal.px(18.0) as i32),
        (HPos::Center, VPos::Top),
        &font,
    )?;
    // The y title, rotated, left of the tick labels.
    let rotated = pal
        .font(12.0)
        .transform(FontTransform::Rotate270)
        .pos(Pos::new(HPos::Center, VPos::Top));
    area.draw(&Text::new(
        y_title.to_string(),
        (pal.px(2.0) as i32, (top + bottom) / 2),
        rotated,
    ))?;
    Ok(())
}

/// A legend box at the lower right of the plot area: one line per entry
/// with its colour. The box width is estimated from the longest label (0.55
/// em a character), so nothing is measured.
pub fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    entries: &[(String, RGBColor)],
    pal: &Palette,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if entries.is_empty() {
        return Ok(());
    }
    let (x0, y0) = area.get_base_pixel();
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let size = 12.0;
    let row = pal.px(size * 1.35) as i32;
    let chars = entries
        .iter()
        .map(|e| e.0.chars().count())
        .max()
        .unwrap_or(0);
    let swatch = pal.px(18.0) as i32;
    let pad = pal.px(6.0) as i32;
    let width = swatch + 3 * pad + pal.px(size * 0.55 * chars as f64) as i32;
    let height = row * entries.len() as i32 + 2 * pad;
    let right = xr.end - x0 - pad;
    let bottom = yr.end - y0 - pad;
    let (left, top) = (right - width, bottom - height);
    area.draw(&Rectangle::new(
        [(left, top), (right, bottom)],
        pal.background.mix(0.88).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(left, top), (right, bottom)],
        pal.foreground.mix(0.4).stroke_width(pal.px(1.0)),
    ))?;
    let font = pal.font(size);
    for (i, (label, colour)) in entries.iter().enumerate() {
        let y = top + pad + row * i as i32 + row / 2;
        area.draw(&PathElement::new(
            vec![(left + pad, y), (left + pad + swatch, y)],
            colour.stroke_width(pal.px(3.0)),
        ))?;
        anchored_text(
            area,
            label,
            (left + 2 * pad + swatch, y),
            (HPos::Left, VPos::Center),
            &font,
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        let (t, step) = nice_ticks(0.0, 10.0, 8);
        assert_eq!(step, 2.0);
        assert_eq!(t, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let (t, step) = nice_ticks(-0.05, 1.15, 6);
        assert_eq!(step, 0.2);
        assert_eq!(tick_label(t[0], step), "0.0");
        assert_eq!(tick_label(-1e-17, 0.2), "0.0");
        let (t, _) = nice_ticks(1.0, 1.0, 5);
        assert_eq!(t, vec![1.0]);
    }
}
