//! The FASTSIM slip map: every element of the contact drawn to scale,
//! coloured adhesion or slip and shaded by the traction |p| / (mu p0),
//! with the rolling direction, the leading edge (x = +a) and the slip
//! fraction marked.

use super::style::Palette;
use super::ChartFrame;
use crate::map::ElementMap;
use crate::model::model;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use plotters_backend::{BackendCoord, DrawingErrorKind};

/// A backend that can paint a map's elements as one image.
///
/// A 40 x 40 map is 1 600 rectangles; a canvas takes each as a call with
/// its own fill style, which costs milliseconds a frame in the browser,
/// while one image of the same pixels costs a fraction of that. A backend
/// without a raster path (SVG, where every element stays a rectangle)
/// keeps the default.
pub trait CellRaster: DrawingBackend {
    /// Paints `rgba` (`size.0` by `size.1` pixels, rows from the top,
    /// alpha 0 where nothing is drawn) with its top-left corner at `pos`.
    /// Returns false when the backend has no raster path; the caller then
    /// draws rectangles.
    ///
    /// # Errors
    /// The backend's drawing error.
    fn paint_rgba(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        rgba: &[u8],
    ) -> Result<bool, DrawingErrorKind<Self::ErrorType>> {
        let _ = (pos, size, rgba);
        Ok(false)
    }
}

impl CellRaster for SVGBackend<'_> {}

/// The elements of a map as filled pixel rectangles: each as its top-left
/// and bottom-right corners (the ones a plotters `Rectangle` passes to
/// the backend) and its colour.
pub(crate) struct Cells {
    pub(crate) origin: BackendCoord,
    pub(crate) rects: Vec<(BackendCoord, BackendCoord, RGBColor)>,
}

/// The pixel rectangle of an element centred at (x, y) of size dx by dy
/// (all in m) on a chart in mm, as its top-left and bottom-right corners,
/// with its colour: one entry of [`Cells::rects`].
pub(crate) fn cell_rect<DB: DrawingBackend>(
    chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    (x, y, dx, dy): (f64, f64, f64, f64),
    colour: RGBColor,
) -> (BackendCoord, BackendCoord, RGBColor) {
    let (x, y) = (x * 1e3, y * 1e3);
    let (hx, hy) = (0.5 * dx * 1e3, 0.5 * dy * 1e3);
    let (p, q) = (
        chart.backend_coord(&(x - hx, y - hy)),
        chart.backend_coord(&(x + hx, y + hy)),
    );
    (
        (p.0.min(q.0), p.1.min(q.1)),
        (p.0.max(q.0), p.1.max(q.1)),
        colour,
    )
}

impl<'a> PointCollection<'a, BackendCoord> for &'a Cells {
    type Point = &'a BackendCoord;
    type IntoIter = std::iter::Once<&'a BackendCoord>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.origin)
    }
}

impl<DB: CellRaster> Drawable<DB> for Cells {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        _pos: I,
        backend: &mut DB,
        _parent_dim: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let mut lo = (i32::MAX, i32::MAX);
        let mut hi = (i32::MIN, i32::MIN);
        for &(p, q, _) in &self.rects {
            lo = (lo.0.min(p.0), lo.1.min(p.1));
            hi = (hi.0.max(q.0), hi.1.max(q.1));
        }
        let (w, h) = (hi.0.saturating_sub(lo.0), hi.1.saturating_sub(lo.1));
        if w > 0 && h > 0 && (w as i64) * (h as i64) <= 1 << 24 {
            let (w, h) = (w as usize, h as usize);
            let mut rgba = vec![0u8; 4 * w * h];
            // Each rectangle covers x0 <= x < x1, y0 <= y < y1, as a
            // canvas's fillRect of integer corners does.
            for &(p, q, c) in &self.rects {
                let (x0, x1) = ((p.0 - lo.0) as usize, (q.0 - lo.0) as usize);
                let colour = [c.0, c.1, c.2, 255];
                for row in (p.1 - lo.1) as usize..(q.1 - lo.1) as usize {
                    let line = &mut rgba[4 * (row * w + x0)..4 * (row * w + x1)];
                    for pixel in line.chunks_exact_mut(4) {
                        pixel.copy_from_slice(&colour);
                    }
                }
            }
            if backend.paint_rgba(lo, (w as u32, h as u32), &rgba)? {
                return Ok(());
            }
        }
        for &(p, q, c) in &self.rects {
            backend.draw_rect(p, q, &c.filled(), true)?;
        }
        Ok(())
    }
}

/// Colour of slipping elements (at full traction).
pub const SLIP_COLOUR: RGBColor = RGBColor(230, 110, 40);

/// `from` blended towards `to` by `t` in 0..=1.
fn blend(from: RGBColor, to: RGBColor, t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * t).round() as u8;
    RGBColor(mix(from.0, to.0), mix(from.1, to.1), mix(from.2, to.2))
}

/// Fill colour of an element: adhesion (`palette.accent`) or slip
/// ([`SLIP_COLOUR`]), from pale (no traction) to full (|p| = mu p0).
fn element_colour(palette: &Palette, slipping: bool, traction_ratio: f64) -> RGBColor {
    let base = if slipping {
        SLIP_COLOUR
    } else {
        palette.accent
    };
    blend(palette.background, base, 0.15 + 0.85 * traction_ratio)
}

/// Draws an element map (FASTSIM's, the exact theory's) on `area` (axes
/// in mm, equal scales), with a legend; the caption names the model from
/// the registry. Each element is a rectangle dx by dy at
/// its centre; the shade is |p| / (mu p0), p0 the peak pressure of the
/// bound. One rectangle per element: keep grids modest (say up to
/// 200 x 200) for SVG output.
///
/// An empty map (no solve yet) draws the background and a note.
///
/// ```
/// use plotters::prelude::*;
/// use railcontact::contact::Contact;
/// use railcontact::creepage::Creepage;
/// use railcontact::fastsim::{FastsimOptions, FastsimSolver};
/// use railcontact::hertz::ContactEllipse;
/// use railcontact::map::GridMethod;
/// use railcontact::material::Material;
/// use railcontact::plot::{slipmap::draw_slip_map, style::Palette};
///
/// let m = Material::from_shear(8.2e10, 0.25).unwrap();
/// let contact = Contact::new(m, ContactEllipse::new(0.006, 0.006).unwrap(), 1e5, 0.3).unwrap();
/// let mut solver = FastsimSolver::new();
/// let options = FastsimOptions { nx: 20, ny: 20, ..FastsimOptions::default() };
/// solver.solve(&contact, &Creepage::new(1e-3, 0.0, 0.0).unwrap(), &options).unwrap();
/// let mut svg = String::new();
/// {
///     let root = SVGBackend::with_string(&mut svg, (400, 320)).into_drawing_area();
///     draw_slip_map(&root, solver.map(), &Palette::LIGHT).unwrap();
///     root.present().unwrap();
/// }
/// assert!(svg.contains("slip fraction"));
/// ```
///
/// # Errors
/// The backend's drawing error.
pub fn draw_slip_map<DB: CellRaster>(
    area: &DrawingArea<DB, Shift>,
    map: &ElementMap,
    palette: &Palette,
) -> Result<ChartFrame, DrawingAreaErrorKind<DB::ErrorType>> {
    draw_slip_map_with(area, map, palette, &[])
}

/// The colour a method's slip boundary is drawn in over another's map:
/// its curve colour (the foreground for the exact theory).
fn boundary_colour(palette: &Palette, key: &str) -> RGBColor {
    match model(key).and_then(|m| m.colour) {
        Some(c) => RGBColor(c.0, c.1, c.2),
        None => palette.foreground,
    }
}

/// As [`draw_slip_map`], with the slip boundaries of other methods' maps
/// (`overlays`, same contact) drawn over it as short strokes across each
/// row, in their curve colours, and named in a second legend line.
///
/// # Errors
/// The backend's drawing error.
pub fn draw_slip_map_with<DB: CellRaster>(
    area: &DrawingArea<DB, Shift>,
    map: &ElementMap,
    palette: &Palette,
    overlays: &[&ElementMap],
) -> Result<ChartFrame, DrawingAreaErrorKind<DB::ErrorType>> {
    let model_label = |key: &str| match key {
        "exact" => "Exact theory",
        key => model(key).map_or("FASTSIM", |m| m.label),
    };
    let model = model_label(&map.model);
    area.fill(&palette.background)?;
    let font = |size: f64| palette.font(size);
    let px = |v: f64| palette.px(v);
    if map.x.is_empty() || !(map.a > 0.0 && map.b > 0.0) {
        area.draw(&Text::new("no FASTSIM result", (10, 10), font(14.0)))?;
        return Ok(ChartFrame::default());
    }
    let (a, b) = (map.a * 1e3, map.b * 1e3);
    let (w, h) = area.dim_in_pixel();
    // A narrow chart (a phone) stacks the legend in rows and shortens the
    // caption (the panel's title names the method).
    let narrow = palette.is_narrow(w);
    let rows = 1
        + narrow as usize
        + if narrow {
            overlays.len()
        } else {
            overlays.len().min(1)
        };
    let legend_h = px(14.0 + 20.0 * rows as f64);
    let (chart_area, legend_area) = area.split_vertically(h.saturating_sub(legend_h));
    // Equal scales on both axes: fit the larger half-extent with a margin.
    let aspect = w.max(1) as f64 / h.saturating_sub(legend_h).max(1) as f64;
    // Room above the arrow (at 1.25 b) for its label, and below the
    // leading edge (to -1.12 b) for its own.
    let plot_px = h.saturating_sub(legend_h + px(62.0)) as f64;
    let half_y = crate::plot::axes::half_height_with_room(
        b.max(a / aspect) * 1.45,
        b * 1.25,
        px(17.0) as f64,
        plot_px,
    );
    let half_x = half_y * aspect;
    let caption = if narrow {
        format!("slip fraction {:.1} %", 100.0 * map.slip_fraction)
    } else {
        format!(
            "{model} slip map: slip fraction {:.1} %",
            100.0 * map.slip_fraction
        )
    };
    crate::plot::axes::anchored_text(
        &chart_area,
        &caption,
        ((w / 2) as i32, px(4.0) as i32),
        (HPos::Center, VPos::Top),
        &font(14.0),
    )?;
    let mut chart = ChartBuilder::on(&chart_area)
        .margin(px(6.0))
        .margin_top(px(26.0))
        .margin_left(px(44.0))
        .margin_bottom(px(36.0))
        .build_cartesian_2d(-half_x..half_x, -half_y..half_y)?;
    crate::plot::axes::draw_axes(
        &chart_area,
        &chart,
        "x [mm] (rolling)",
        "y [mm]",
        false,
        palette,
    )?;

    let bound = map.friction * map.peak_pressure;
    let rects = (0..map.x.len())
        .map(|k| {
            let ratio = if bound > 0.0 {
                map.px[k].hypot(map.py[k]) / bound
            } else {
                0.0
            };
            cell_rect(
                &chart,
                (map.x[k], map.y[k], map.dx[k], map.dy[k]),
                element_colour(palette, map.slip[k] != 0, ratio),
            )
        })
        .collect();
    // Drawn on the whole area (whose pixels are the backend's, shifted by
    // its base): the corners are already backend pixels.
    area.draw(&Cells {
        origin: (0, 0),
        rects,
    })?;

    let outline = super::ellipse::ellipse_outline(a, b);
    chart.draw_series(LineSeries::new(
        outline,
        palette.foreground.stroke_width(px(1.0)),
    ))?;
    // Leading edge x = +a (material flows in -x: slip starts at -a).
    chart.draw_series(LineSeries::new(
        vec![(a, -b * 1.12), (a, b * 1.12)],
        palette.foreground.stroke_width(px(2.0)),
    ))?;
    // Rolling direction arrow, and the labels set in pixels beside it and
    // below the leading edge.
    crate::plot::axes::draw_rolling_marks(
        &chart_area,
        &mut chart,
        (-a * 0.5, a * 0.5, b * 1.25),
        (a * 0.1, -b * 1.12),
        11.0,
        palette,
    )?;

    for o in overlays {
        let colour = boundary_colour(palette, &o.model);
        chart.draw_series(o.slip_boundary().into_iter().map(|(x, y, dy)| {
            let (x, y, h) = (x * 1e3, y * 1e3, 0.5 * dy * 1e3);
            PathElement::new(vec![(x, y - h), (x, y + h)], colour.stroke_width(px(2.0)))
        }))?;
    }

    let frame = ChartFrame::of_plot(chart.plotting_area(), (-half_x, half_x), (-half_y, half_y));

    // Legend: the two colours at full traction, and the shade scale.
    let q = |v: f64| px(v) as i32;
    let y0 = q(8.0);
    let swatch =
        |x: i32, c: RGBColor| Rectangle::new([(x, y0), (x + q(14.0), y0 + q(14.0))], c.filled());
    legend_area.draw(&swatch(q(10.0), element_colour(palette, false, 1.0)))?;
    legend_area.draw(&Text::new("adhesion", (q(28.0), y0 + q(1.0)), font(12.0)))?;
    legend_area.draw(&swatch(q(100.0), SLIP_COLOUR))?;
    legend_area.draw(&Text::new("slip", (q(118.0), y0 + q(1.0)), font(12.0)))?;
    let (shade_x, shade_y) = if narrow {
        (10.0, y0 + q(20.0))
    } else {
        (160.0, y0)
    };
    for i in 0..5 {
        let t = i as f64 / 4.0;
        let x = q(shade_x + 12.0 * i as f64);
        legend_area.draw(&Rectangle::new(
            [(x, shade_y), (x + q(12.0), shade_y + q(14.0))],
            element_colour(palette, true, t).filled(),
        ))?;
    }
    legend_area.draw(&Text::new(
        "shade |p| / (mu p0): 0 .. 1",
        (q(shade_x + 66.0), shade_y + q(1.0)),
        font(12.0),
    ))?;
    let mut y1 = shade_y + q(20.0);
    let mut x = q(10.0);
    for o in overlays {
        let colour = boundary_colour(palette, &o.model);
        legend_area.draw(&PathElement::new(
            vec![(x + q(5.0), y1), (x + q(5.0), y1 + q(14.0))],
            colour.stroke_width(px(2.0)),
        ))?;
        let text = format!("{} slip boundary", model_label(&o.model));
        legend_area.draw(&Text::new(
            text.clone(),
            (x + q(14.0), y1 + q(1.0)),
            font(12.0),
        ))?;
        if narrow {
            y1 += q(20.0);
        } else {
            x += q(24.0 + 6.6 * text.len() as f64);
        }
    }
    Ok(frame)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::Contact;
    use crate::creepage::Creepage;
    use crate::fastsim::{FastsimOptions, FastsimSolver};
    use crate::hertz::ContactEllipse;
    use crate::map::GridMethod;
    use crate::material::Material;

    fn solved(nx: usize, ny: usize) -> FastsimSolver {
        let m = Material::from_shear(8.2e10, 0.25).unwrap();
        let e = ContactEllipse::new(0.006, 0.0042).unwrap();
        let c = Contact::new(m, e, 1e5, 0.3).unwrap();
        let mut s = FastsimSolver::new();
        let o = FastsimOptions {
            nx,
            ny,
            ..FastsimOptions::default()
        };
        s.solve(&c, &Creepage::new(2e-3, 0.0, 0.0).unwrap(), &o)
            .unwrap();
        s
    }

    #[test]
    fn svg_shows_elements_legend_edge_and_slip_fraction() {
        let s = solved(20, 10);
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (480, 360)).into_drawing_area();
            draw_slip_map(&root, s.map(), &Palette::LIGHT).unwrap();
            root.present().unwrap();
        }
        assert!(
            svg.matches("<rect").count() >= 200,
            "one rectangle per element"
        );
        let pct = format!("{:.1} %", 100.0 * s.map().slip_fraction);
        assert!(svg.contains(&pct), "caption has the slip fraction {pct}");
        for label in [
            "slip fraction",
            "leading edge",
            "adhesion",
            "slip",
            "rolling",
            "mu p0",
        ] {
            assert!(svg.contains(label), "missing {label}");
        }
        // Both colours occur: fully saturated slip elements are drawn at
        // the slip colour blended by their traction, adhesion in blue.
        let slipping = s.map().slip.iter().filter(|&&f| f == 1).count();
        assert!(slipping > 0 && slipping < 200);
    }

    #[test]
    fn empty_map_draws_a_note_without_error() {
        let s = FastsimSolver::new();
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (200, 100)).into_drawing_area();
            draw_slip_map(&root, s.map(), &Palette::DARK).unwrap();
            root.present().unwrap();
        }
        assert!(svg.contains("no FASTSIM result"));
    }

    #[test]
    fn colours_blend_from_background_to_full() {
        let p = Palette::LIGHT;
        assert_eq!(element_colour(&p, true, 1.0), SLIP_COLOUR);
        assert_eq!(element_colour(&p, false, 1.0), p.accent);
        let pale = element_colour(&p, true, 0.0);
        assert!(pale.0 > SLIP_COLOUR.0 || pale.1 > SLIP_COLOUR.1);
    }
}
