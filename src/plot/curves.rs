//! Saturation curves F / (mu N) of every model against one creepage, with a
//! legend and the operating point.

use crate::plot::axes::{draw_axes, draw_legend};
use crate::plot::style::{series_colour, Palette};
use crate::plot::ChartFrame;
use crate::sweep::Curves;
use plotters::coord::Shift;
use plotters::prelude::*;

/// How to draw the curves.
pub struct CurveStyle<'a> {
    /// Display factor on x (e.g. 1000 for per mille) and the axis label.
    pub x_factor: f64,
    /// Axis label for x, with its display unit.
    pub x_label: &'a str,
    /// Which series to draw, by key.
    pub visible: &'a dyn Fn(&str) -> bool,
    /// The operating point (x in SI units of the sweep, y = F/(mu N)) of
    /// each visible model, marked on its curve.
    pub operating: &'a [(String, f64, f64)],
    /// Colours.
    pub palette: Palette,
    /// Points (x in SI units of the sweep, F/(mu N)) of the exact theory's
    /// curve, drawn in the foreground colour with markers; may be empty or
    /// partial (it arrives point by point).
    pub exact: &'a [(f64, f64)],
}

/// The points of a curve up to where it first leaves y_min..=y_max (the
/// unbounded linear theory), ending on the band's edge, so that a clipped
/// line is not drawn as a false plateau.
fn clip_to_band(xs: &[f64], ys: &[f64], x_factor: f64, y_min: f64, y_max: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(xs.len());
    for i in 0..xs.len().min(ys.len()) {
        let (x, y) = (xs[i] * x_factor, ys[i]);
        if (y_min..=y_max).contains(&y) {
            out.push((x, y));
            continue;
        }
        if let Some(&(xp, yp)) = out.last() {
            let edge = if y > y_max { y_max } else { y_min };
            let t = (edge - yp) / (y - yp);
            out.push((xp + t * (x - xp), edge));
        }
        break;
    }
    out
}

/// Draws the curves on `area` and returns where the plot area is.
///
/// # Errors
/// The backend's drawing error.
pub fn draw_saturation_curves<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    curves: &Curves,
    style: &CurveStyle,
) -> Result<ChartFrame, DrawingAreaErrorKind<DB::ErrorType>> {
    let pal = &style.palette;
    area.fill(&pal.background)?;
    let x_min = curves.x.first().copied().unwrap_or(0.0) * style.x_factor;
    let mut x_max = curves.x.last().copied().unwrap_or(1.0) * style.x_factor;
    if x_max <= x_min {
        x_max = x_min + 1.0;
    }
    let lowest = curves
        .series
        .iter()
        .filter(|s| s.name != "linear" && (style.visible)(&s.name))
        .flat_map(|s| s.values.iter().copied())
        .fold(0.0_f64, f64::min);
    let y_min = if lowest < -0.02 {
        (lowest * 1.1).max(-1.15)
    } else {
        -0.05
    };
    let y_max = 1.15;
    let mut chart = ChartBuilder::on(area)
        .margin(pal.px(10.0))
        .margin_left(pal.px(58.0))
        .margin_bottom(pal.px(42.0))
        .build_cartesian_2d(x_min..x_max, y_min..y_max)?;
    draw_axes(area, &chart, style.x_label, "F / (mu N)", true, pal)?;
    // The Coulomb limit.
    chart.draw_series(LineSeries::new(
        [(x_min, 1.0), (x_max, 1.0)],
        pal.foreground.mix(0.5).stroke_width(pal.px(1.0)),
    ))?;
    let mut legend = Vec::new();
    for s in &curves.series {
        if !(style.visible)(&s.name) {
            continue;
        }
        let colour = series_colour(&s.name);
        let width = pal.px(if s.name == "fastsim" { 3.0 } else { 2.0 });
        let points = clip_to_band(&curves.x, &s.values, style.x_factor, y_min, y_max);
        chart.draw_series(LineSeries::new(points, colour.stroke_width(width)))?;
        legend.push((s.label.clone(), colour));
    }
    if !style.exact.is_empty() && (style.visible)("exact") {
        let xs: Vec<f64> = style.exact.iter().map(|p| p.0).collect();
        let ys: Vec<f64> = style.exact.iter().map(|p| p.1).collect();
        let points = clip_to_band(&xs, &ys, style.x_factor, y_min, y_max);
        let colour = pal.foreground;
        chart.draw_series(LineSeries::new(
            points.clone(),
            colour.stroke_width(pal.px(2.0)),
        ))?;
        chart.draw_series(
            points
                .into_iter()
                .map(|p| Circle::new(p, pal.px(3.0), colour.filled())),
        )?;
        let label = crate::model::model("exact").map_or("exact", |m| m.label);
        legend.push((label.to_string(), colour));
    }
    for (name, x, y) in style.operating {
        if (style.visible)(name) && y.is_finite() {
            let colour = series_colour(name);
            chart.draw_series(std::iter::once(Circle::new(
                (x * style.x_factor, y.clamp(y_min, y_max)),
                pal.px(5.0),
                colour.filled(),
            )))?;
        }
    }
    draw_legend(area, &chart, &legend, pal)?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    Ok(ChartFrame {
        left: xr.start,
        top: yr.start,
        right: xr.end,
        bottom: yr.end,
        x_min,
        x_max,
        y_min,
        y_max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::parse_case;
    use crate::sweep::{saturation_curves, SweepDirection, SweepSpec};

    #[test]
    fn a_curve_leaving_the_band_ends_on_its_edge() {
        let xs = [0.0, 1.0, 2.0, 3.0];
        let ys = [0.0, 0.8, 1.6, 2.4];
        let p = clip_to_band(&xs, &ys, 1.0, -0.05, 1.2);
        assert_eq!(p.len(), 3);
        assert!((p[2].0 - 1.5).abs() < 1e-12 && p[2].1 == 1.2);
    }

    #[test]
    fn svg_has_a_curve_per_visible_model_and_a_legend() {
        let case = parse_case(
            r#"{"normal_load": 1e5, "material": {"poisson_ratio": 0.25},
                "contact": {"semi_axes": {"a": 0.006, "b": 0.006}}}"#,
        )
        .unwrap();
        let spec = SweepSpec {
            direction: SweepDirection::Longitudinal,
            from: 0.0,
            to: 0.01,
            points: 50,
        };
        let curves = saturation_curves(&case, &spec).unwrap();
        let mut svg = String::new();
        let frame = {
            let root = SVGBackend::with_string(&mut svg, (640, 400)).into_drawing_area();
            let style = CurveStyle {
                x_factor: 1e3,
                x_label: "xi [per mille]",
                visible: &|name: &str| name != "tanh",
                operating: &[("vermeulen_johnson".to_string(), 0.002, 0.6)],
                palette: Palette::LIGHT,
                exact: &[(0.0, 0.0), (0.005, 0.7)],
            };
            let f = draw_saturation_curves(&root, &curves, &style).unwrap();
            root.present().unwrap();
            f
        };
        assert!(svg.contains("Vermeulen"), "legend names the laws");
        let texts: Vec<&str> = svg.lines().map(str::trim).collect();
        assert!(
            texts.contains(&"arctan"),
            "visible series are in the legend"
        );
        assert!(
            !texts.contains(&"tanh"),
            "hidden series are not in the legend"
        );
        assert!(svg.matches("<polyline").count() >= curves.series.len() - 1);
        assert!(frame.left < frame.right && frame.top < frame.bottom);
        assert_eq!((frame.x_min, frame.x_max), (0.0, 10.0));
    }
}
