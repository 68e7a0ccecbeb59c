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
    /// Draw each model's difference from the exact theory instead of the
    /// curves themselves (when the exact curve has two points or more).
    pub difference: bool,
}

/// A curve given at `xs` minus the exact theory's points `exact`, at the
/// exact points within the curve's range (the curve interpolated linearly
/// in x): (x, value - exact), x in the sweep's SI unit.
pub fn difference_from_exact(xs: &[f64], values: &[f64], exact: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = xs.len().min(values.len());
    if n < 2 {
        return Vec::new();
    }
    exact
        .iter()
        .filter_map(|&(x, e)| {
            let k = xs[..n].partition_point(|&t| t < x);
            let v = if k < n && xs[k] == x {
                values[k]
            } else if k == 0 || k == n {
                return None;
            } else {
                let w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
                values[k - 1] + w * (values[k] - values[k - 1])
            };
            let d = v - e;
            d.is_finite().then_some((x, d))
        })
        .collect()
}

/// One drawn series: its key, its label and its points (x in the sweep's
/// SI unit).
pub type DrawnSeries = (String, String, Vec<(f64, f64)>);

/// The points drawn for each visible series: the curve itself, or in
/// difference mode its difference from the exact theory.
pub fn drawn_points(curves: &Curves, style: &CurveStyle) -> Vec<DrawnSeries> {
    let difference = style.difference && style.exact.len() >= 2;
    curves
        .series
        .iter()
        .filter(|s| (style.visible)(&s.name))
        .map(|s| {
            let points = if difference {
                difference_from_exact(&curves.x, &s.values, style.exact)
            } else {
                curves
                    .x
                    .iter()
                    .copied()
                    .zip(s.values.iter().copied())
                    .collect()
            };
            (s.name.clone(), s.label.clone(), points)
        })
        .collect()
}

/// For each drawn series, the first series drawn after it (so on top of
/// it) that hides it: at every x where either is inside the band
/// y_min..=y_max, both are, and they differ by at most `tolerance` in y.
/// Series on different x points (difference mode, where each keeps its
/// own finite points) are compared only when their x points agree.
pub fn covered_by(drawn: &[DrawnSeries], tolerance: f64, band: (f64, f64)) -> Vec<Option<usize>> {
    let inside = |y: f64| (band.0..=band.1).contains(&y);
    let hides = |lower: &[(f64, f64)], upper: &[(f64, f64)]| {
        lower.len() >= 2
            && lower.len() == upper.len()
            && lower.iter().zip(upper).all(|(&(xl, yl), &(xu, yu))| {
                xl == xu
                    && match (inside(yl), inside(yu)) {
                        (true, true) => (yl - yu).abs() <= tolerance,
                        (false, false) => true,
                        _ => false,
                    }
            })
            && lower.iter().any(|p| inside(p.1))
    };
    (0..drawn.len())
        .map(|i| (i + 1..drawn.len()).find(|&j| hides(&drawn[i].2, &drawn[j].2)))
        .collect()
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
    let difference = style.difference && style.exact.len() >= 2;
    let drawn = drawn_points(curves, style);
    let (y_min, y_max, y_label) = if difference {
        // Linear theory, unbounded, is clipped rather than scaled to.
        let largest = drawn
            .iter()
            .filter(|(name, _, _)| name != "linear")
            .flat_map(|(_, _, p)| p.iter().map(|q| q.1.abs()))
            .fold(0.0_f64, f64::max);
        let h = (largest * 1.15).clamp(0.02, 2.3);
        (-h, h, "F / (mu N) - exact theory")
    } else {
        let lowest = drawn
            .iter()
            .filter(|(name, _, _)| name != "linear")
            .flat_map(|(_, _, p)| p.iter().map(|q| q.1))
            .fold(0.0_f64, f64::min);
        let y_min = if lowest < -0.02 {
            (lowest * 1.1).max(-1.15)
        } else {
            -0.05
        };
        (y_min, 1.15, "F / (mu N)")
    };
    let mut chart = ChartBuilder::on(area)
        .margin(pal.px(10.0))
        .margin_left(pal.px(58.0))
        .margin_bottom(pal.px(42.0))
        .build_cartesian_2d(x_min..x_max, y_min..y_max)?;
    draw_axes(area, &chart, style.x_label, y_label, true, pal)?;
    // The Coulomb limit, or in difference mode the exact theory itself.
    let line = if difference { 0.0 } else { 1.0 };
    chart.draw_series(LineSeries::new(
        [(x_min, line), (x_max, line)],
        pal.foreground.mix(0.5).stroke_width(pal.px(1.0)),
    ))?;
    // A curve that another one drawn later covers is named in the legend
    // as under it: otherwise the legend lists a colour the chart does not
    // show (Shen-Hedrick-Elkins is Vermeulen-Johnson without lateral
    // creepage and spin, for one).
    let (_, yr) = chart.plotting_area().get_pixel_range();
    let per_pixel = (y_max - y_min) / f64::from((yr.end - yr.start).max(1));
    // One CSS pixel.
    let tolerance = per_pixel * f64::from(pal.px(2.0)) / 2.0;
    let under = covered_by(&drawn, tolerance, (y_min, y_max));
    let mut legend = Vec::new();
    for (i, (name, label, points)) in drawn.iter().enumerate() {
        let colour = series_colour(name);
        let width = pal.px(if name == "fastsim" { 3.0 } else { 2.0 });
        let (xs, ys): (Vec<f64>, Vec<f64>) = points.iter().copied().unzip();
        let line = clip_to_band(&xs, &ys, style.x_factor, y_min, y_max);
        if difference {
            chart.draw_series(
                line.iter()
                    .map(|&p| Circle::new(p, pal.px(2.5), colour.filled())),
            )?;
        }
        chart.draw_series(LineSeries::new(line, colour.stroke_width(width)))?;
        let label = match under[i] {
            Some(j) => format!("{label}, under {}", drawn[j].1),
            None => label.clone(),
        };
        legend.push((label, colour));
    }
    if !difference && !style.exact.is_empty() && (style.visible)("exact") {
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
        if !difference && (style.visible)(name) && y.is_finite() {
            let colour = series_colour(name);
            chart.draw_series(std::iter::once(Circle::new(
                (x * style.x_factor, y.clamp(y_min, y_max)),
                pal.px(5.0),
                colour.filled(),
            )))?;
        }
    }
    // On a narrow chart (a phone) the legend would cover the curves: the
    // page's toggles above name them in the same colours.
    if !pal.is_narrow(area.dim_in_pixel().0) {
        draw_legend(area, &chart, &legend, pal)?;
    }
    Ok(ChartFrame::of_plot(
        chart.plotting_area(),
        (x_min, x_max),
        (y_min, y_max),
    ))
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
                difference: false,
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

    #[test]
    fn a_curve_is_under_a_later_one_only_where_that_one_hides_it() {
        let line = |name: &str, ys: &[f64]| -> DrawnSeries {
            let points = ys.iter().enumerate().map(|(i, &y)| (i as f64, y)).collect();
            (name.to_string(), name.to_uppercase(), points)
        };
        let drawn = [
            line("a", &[0.0, 0.5, 0.9]),
            line("b", &[0.0, 0.5005, 0.9]),
            line("c", &[0.0, 0.52, 0.9]),
            line("d", &[0.0, 0.52, 0.9]),
            line("e", &[0.0, 0.9, 1.8]),
            line("f", &[0.0, 0.9, 1.1]),
        ];
        let under = covered_by(&drawn, 0.001, (-0.05, 1.2));
        // a under b (0.0005 apart), not under c (0.02 apart); b is drawn
        // last of the pair, so it is not under a; c under d (the same);
        // e leaves the band where f does not.
        assert_eq!(under, vec![Some(1), None, Some(3), None, None, None]);
        let on_other_points = [line("a", &[0.0, 0.5]), line("b", &[0.0, 0.5, 0.9])];
        assert_eq!(
            covered_by(&on_other_points, 0.001, (-0.05, 1.2)),
            vec![None, None]
        );
    }

    #[test]
    fn the_legend_names_a_hidden_curve_as_under_the_one_that_covers_it() {
        let legend_of = |creepage: &str, direction: SweepDirection, to: f64| {
            let case = parse_case(&format!(
                r#"{{"normal_load": 1e5, "friction": 0.3, "material": {{"poisson_ratio": 0.25}},
                    "contact": {{"semi_axes": {{"a": 0.006, "b": 0.004}}}}, "creepage": {creepage}}}"#
            ))
            .unwrap();
            let spec = SweepSpec {
                direction,
                from: 0.0,
                to,
                points: 100,
            };
            let curves = saturation_curves(&case, &spec).unwrap();
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, (900, 480)).into_drawing_area();
                let style = CurveStyle {
                    x_factor: 1e3,
                    x_label: "xi [per mille]",
                    visible: &|_: &str| true,
                    operating: &[],
                    palette: Palette::LIGHT,
                    exact: &[],
                    difference: false,
                };
                draw_saturation_curves(&root, &curves, &style).unwrap();
                root.present().unwrap();
            }
            svg
        };
        // Without lateral creepage and spin, Shen-Hedrick-Elkins is
        // Vermeulen-Johnson; with spin it saturates the spin's force too
        // (a combined sweep scales the case's creepages by x).
        let pure = legend_of(
            r#"{"longitudinal": 0.001}"#,
            SweepDirection::Longitudinal,
            0.01,
        );
        assert!(
            pure.contains("Vermeulen-Johnson, under Shen-Hedrick-Elkins"),
            "{pure}"
        );
        assert!(!pure.contains("Kalker linear theory, under"));
        let with_spin = legend_of(
            r#"{"longitudinal": 0.001, "spin": 2.0}"#,
            SweepDirection::Combined,
            10.0,
        );
        assert!(with_spin.contains("Vermeulen-Johnson"));
        assert!(
            !with_spin.contains("Vermeulen-Johnson, under"),
            "{with_spin}"
        );
    }

    #[test]
    fn differences_from_the_exact_theory_interpolate_the_curve() {
        let xs = [0.0, 1.0, 2.0];
        let v = [0.0, 0.5, 0.7];
        let d = difference_from_exact(&xs, &v, &[(0.0, 0.0), (1.5, 0.5), (2.0, 0.8), (3.0, 1.0)]);
        assert_eq!(d.len(), 3, "the point beyond the curve is left out");
        assert_eq!(d[0], (0.0, 0.0));
        assert!((d[1].1 - 0.1).abs() < 1e-12 && (d[2].1 + 0.1).abs() < 1e-12);
        assert!(difference_from_exact(&xs[..1], &v[..1], &[(0.0, 0.0)]).is_empty());
    }

    #[test]
    fn difference_mode_draws_each_curve_minus_the_exact_theory() {
        let case = parse_case(
            r#"{"normal_load": 1e5, "friction": 0.3,
                "material": {"shear_modulus": 8.2e10, "poisson_ratio": 0.25},
                "contact": {"semi_axes": {"a": 0.006, "b": 0.006}},
                "creepage": {"longitudinal": 0.002}}"#,
        )
        .unwrap();
        let spec = SweepSpec {
            direction: SweepDirection::Longitudinal,
            from: 0.0,
            to: 0.01,
            points: 11,
        };
        let curves = saturation_curves(&case, &spec).unwrap();
        let exact = [(0.0, 0.0), (0.005, 0.7), (0.01, 0.9)];
        let style = CurveStyle {
            x_factor: 1e3,
            x_label: "xi [per mille]",
            visible: &|name: &str| name == "fastsim",
            operating: &[],
            palette: Palette::LIGHT,
            exact: &exact,
            difference: true,
        };
        let drawn = drawn_points(&curves, &style);
        assert_eq!(drawn.len(), 1);
        let fastsim = &curves
            .series
            .iter()
            .find(|s| s.name == "fastsim")
            .unwrap()
            .values;
        assert_eq!(drawn[0].2[1], (0.005, fastsim[5] - 0.7));
        let mut svg = String::new();
        let frame = {
            let root = SVGBackend::with_string(&mut svg, (640, 400)).into_drawing_area();
            draw_saturation_curves(&root, &curves, &style).unwrap()
        };
        assert!(svg.contains("exact theory"), "the axis says what is drawn");
        assert!(frame.y_min < 0.0 && frame.y_max == -frame.y_min);
    }
}
