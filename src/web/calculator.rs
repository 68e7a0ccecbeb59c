//! The page's calculator. The page keeps its case as the CLI's JSON text
//! (SI, normalised by the core) and never looks inside it; every input
//! edit goes through [`Calculator::set_input`] (the one parser of number
//! boxes, sliders and URL keys); each valid change calls
//! [`Calculator::update`] once, then the drawing methods paint what it
//! computed and [`Calculator::view`] gives every number already
//! formatted. The page computes nothing.
//!
//! Everything crosses as JSON text (the page `JSON.parse`s the lists and
//! the view): one serialiser for the CLI, the JS API and the page keeps
//! the module small.

use super::backend::PageBackend;
use super::{canvas_area, js_error, json, other_error, palette, svg_area};
use crate::case::schema::{SubsurfaceOptions, SubsurfaceTraction};
use crate::case::{parse_case, report_json, Case, ExactReport, Problem, Report};
use crate::error::InputError;
use crate::exact::{ExactOptions, ExactResult};
use crate::fastrip::FastripSolver;
use crate::fastsim::FastsimSolver;
use crate::map::{CheckedOptions, ElementMap, GridMethod};
use crate::model::MODELS;
use crate::page;
use crate::plot::curves::{draw_saturation_curves, drawn_points, CurveStyle};
use crate::plot::depth::draw_depth_slice;
use crate::plot::ellipse::draw_contact_ellipse;
use crate::plot::shakedown::{draw_shakedown_map, MapCurve, MapPoint};
use crate::plot::slipmap::draw_slip_map_with;
use crate::plot::style::{series_colour, Palette};
use crate::plot::temperature::draw_temperature_map;
use crate::plot::ChartFrame;
use crate::subsurface::{DepthSlice, Measure, SlicePlane};
use crate::sweep::{curve_value, curves_cached, CurveCache, Curves, SweepDirection, SweepSpec};
use crate::temperature::TemperatureField;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// What the last successful `update` computed.
struct State {
    problem: Problem,
    /// The case's `exact` options (validated), for the worker's result.
    exact: ExactOptions,
    report: Report,
    curves: Curves,
    /// Display factor (SI per display unit) and label of the sweep axis.
    factor: f64,
    label: &'static str,
    unit: &'static str,
    /// (model, x [SI of the sweep], F/(mu N)) of the case itself.
    operating: Vec<(String, f64, f64)>,
    /// The case's subsurface options (or their defaults), for the depth
    /// slice's caption.
    subsurface: SubsurfaceOptions,
    /// The flash temperature of FASTSIM's map (None at speed 0), and the
    /// message when there is none.
    temperature: Result<TemperatureField, String>,
}

/// A model as the page lists it.
#[derive(Serialize)]
struct ModelEntry {
    key: &'static str,
    label: &'static str,
    source: &'static str,
    /// `#rrggbb`, or `currentColor` for the foreground colour.
    colour: String,
}

/// The read-out of the curves under the pointer.
#[derive(Serialize)]
struct CurvesHover {
    /// The crosshair, in backing pixels.
    px: f64,
    py: f64,
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
    /// One dot per visible curve: its pixel row and colour.
    dots: Vec<Dot>,
    /// The read-out text.
    text: String,
}

#[derive(Serialize)]
struct Dot {
    y: f64,
    colour: String,
}

/// The page's calculator: the FASTSIM workspaces, the last result and the
/// exact theory's map and curve handed over from the worker.
#[wasm_bindgen]
pub struct Calculator {
    map_solver: FastsimSolver,
    /// FaStrip's workspace: its map is the case's when the case has a
    /// `fastrip` section.
    fastrip_solver: FastripSolver,
    curve_solver: FastsimSolver,
    /// The last curves, for the models whose inputs did not change.
    curve_cache: CurveCache,
    state: Option<State>,
    exact_map: Option<ElementMap>,
    exact_result: Option<ExactReport>,
    exact_curve: Vec<(f64, f64)>,
    curves_frame: Option<ChartFrame>,
    map_frame: Option<ChartFrame>,
    fastrip_frame: Option<ChartFrame>,
    exact_frame: Option<ChartFrame>,
    /// The curves drawn as differences from the exact theory.
    difference: bool,
    /// The depth slice the worker last handed over, and whether it is on
    /// the fine grid.
    depth: Option<(DepthSlice, bool)>,
    depth_frame: Option<ChartFrame>,
    shakedown_frame: Option<ChartFrame>,
    temperature_frame: Option<ChartFrame>,
    /// What each chart shows now ([`Drawn`]).
    drawn: Drawn,
    /// The wheel and rail panel (`super::wheel_rail`): the geometry table
    /// of the case's profiles, where the last update's case sits in it,
    /// and the drawn panes' and charts' plot areas.
    pub(super) wheel_rail: super::wheel_rail::WheelRailState,
}

/// A fingerprint of everything each chart's picture depends on (its data,
/// the palette, the backing size) as last drawn, so that an update that
/// leaves a chart as it was (the ellipse when a creepage moves, the maps
/// when the sweep range does) does not draw it again. A drawing call
/// whose fingerprint equals the chart's returns at once.
#[derive(Default)]
struct Drawn {
    ellipse: Option<u64>,
    curves: Option<u64>,
    fastsim: Option<u64>,
    fastrip: Option<u64>,
    exact: Option<u64>,
    depth: Option<u64>,
    shakedown: Option<u64>,
    temperature: Option<u64>,
    /// Bumped by each depth slice handed over.
    depth_version: u64,
}

/// Feeds numbers into a fingerprint (SipHash over their bits).
struct Print(std::collections::hash_map::DefaultHasher);

impl Print {
    fn new(canvas: &HtmlCanvasElement, dark: bool, dpr: f64) -> Print {
        let mut p = Print(Default::default());
        p.n(canvas.width() as u64).n(canvas.height() as u64);
        p.n(dark as u64).f(dpr);
        p
    }
    fn n(&mut self, v: u64) -> &mut Print {
        std::hash::Hasher::write_u64(&mut self.0, v);
        self
    }
    fn f(&mut self, v: f64) -> &mut Print {
        self.n(v.to_bits())
    }
    fn all(&mut self, v: &[f64]) -> &mut Print {
        self.n(v.len() as u64);
        for &x in v {
            self.f(x);
        }
        self
    }
    fn text(&mut self, t: &str) -> &mut Print {
        std::hash::Hasher::write(&mut self.0, t.as_bytes());
        self.n(t.len() as u64)
    }
    fn map(&mut self, m: &ElementMap) -> &mut Print {
        self.text(&m.model).n(m.nx as u64).n(m.ny as u64);
        self.f(m.a)
            .f(m.b)
            .f(m.friction)
            .f(m.peak_pressure)
            .f(m.slip_fraction);
        for v in [
            &m.x,
            &m.y,
            &m.dx,
            &m.dy,
            &m.pressure,
            &m.px,
            &m.py,
            &m.sx,
            &m.sy,
        ] {
            self.all(v);
        }
        std::hash::Hasher::write(&mut self.0, &m.slip);
        self
    }
    fn done(&self) -> u64 {
        std::hash::Hasher::finish(&self.0)
    }
}

/// True when `print` differs from what `slot` holds (the chart must be
/// drawn).
fn changed(slot: Option<u64>, print: u64) -> bool {
    slot != Some(print)
}

impl Default for Calculator {
    fn default() -> Self {
        Self::new()
    }
}

fn case_of(case: &str) -> Result<Case, JsValue> {
    parse_case(case).map_err(err)
}

/// The value at x of a curve given at increasing points, linear between
/// them and held at its ends; None for an empty curve.
fn interpolate(points: &[(f64, f64)], x: f64) -> Option<f64> {
    let (first, last) = (points.first()?, points.last()?);
    if x <= first.0 {
        return Some(first.1);
    }
    if x >= last.0 {
        return Some(last.1);
    }
    let k = points.partition_point(|p| p.0 < x);
    let (p, q) = (points[k - 1], points[k]);
    Some(if q.0 > p.0 {
        p.1 + (x - p.0) / (q.0 - p.0) * (q.1 - p.1)
    } else {
        q.1
    })
}

/// The page's flash temperature: FASTSIM's map at the case's
/// `temperature` options (or their defaults) and its speed; the reason
/// when there is none (speed 0).
fn page_temperature(problem: &Problem, map: &ElementMap) -> Result<TemperatureField, String> {
    let options = problem.temperature().copied().unwrap_or_default();
    let speed = options.speed.unwrap_or(problem.speed());
    if speed.is_nan() || speed <= 0.0 {
        return Err(
            "Flash temperature: give a rolling speed V > 0 (the heat is carried by the rolling)."
                .into(),
        );
    }
    Ok(TemperatureField::from_map(map, speed, &options.steel()))
}

fn err(e: InputError) -> JsValue {
    js_error(&e)
}

fn colour_of(key: &str) -> String {
    match MODELS.iter().find(|m| m.key == key).and_then(|m| m.colour) {
        Some(c) => c.hex(),
        None => "currentColor".into(),
    }
}

#[wasm_bindgen]
impl Calculator {
    /// An empty calculator.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Calculator {
        Calculator {
            map_solver: FastsimSolver::new(),
            fastrip_solver: FastripSolver::new(),
            curve_solver: FastsimSolver::new(),
            curve_cache: CurveCache::default(),
            state: None,
            exact_map: None,
            exact_result: None,
            exact_curve: Vec::new(),
            curves_frame: None,
            map_frame: None,
            fastrip_frame: None,
            exact_frame: None,
            difference: false,
            depth: None,
            depth_frame: None,
            shakedown_frame: None,
            temperature_frame: None,
            drawn: Drawn::default(),
            wheel_rail: Default::default(),
        }
    }

    // ---- what the page is made of ----

    /// The inputs: `[{key, field, group, when, label, unit, slider_min,
    /// slider_max, slider_step, log, allowed, nullable, integer}]`.
    pub fn inputs(&self) -> String {
        json(&page::inputs())
    }

    /// The models in display order: `[{key, label, source, colour}]`.
    pub fn models(&self) -> String {
        let list: Vec<ModelEntry> = MODELS
            .iter()
            .map(|m| ModelEntry {
                key: m.key,
                label: m.label,
                source: m.source,
                colour: colour_of(m.key),
            })
            .collect();
        json(&list)
    }

    /// The presets: `[{name, note, sweep}]`.
    pub fn presets(&self) -> String {
        let list: Vec<&page::Preset> = page::PRESETS.iter().map(|(p, _)| p).collect();
        json(&list)
    }

    /// Preset `i`'s case (normalised JSON text).
    #[wasm_bindgen(js_name = presetCase)]
    pub fn preset_case(&self, i: usize) -> Result<String, JsValue> {
        let c = page::preset_case(i).ok_or_else(|| other_error("no such preset"))?;
        Ok(page::case_text(&c))
    }

    /// The sweep axes: `[{direction, unit, label, default_max, max}]`.
    #[wasm_bindgen(js_name = sweepAxes)]
    pub fn sweep_axes(&self) -> String {
        let list: Vec<&page::SweepAxis> = page::SWEEP_AXES.iter().map(|(a, _)| a).collect();
        json(&list)
    }

    /// Points of the exact theory's curve.
    #[wasm_bindgen(js_name = exactCurvePoints)]
    pub fn exact_curve_points(&self) -> usize {
        page::EXACT_CURVE_POINTS
    }

    // ---- reading and writing the case ----

    /// The text of `field`'s input for `case` (display units), or
    /// undefined when the case does not give that field.
    #[wasm_bindgen(js_name = displayText)]
    pub fn display_text(&self, case: &str, field: &str) -> Result<Option<String>, JsValue> {
        Ok(page::display_text(&case_of(case)?, field))
    }

    /// What the form shows for `case`, in one call: `{mode, modulus,
    /// choices: [[field, value]], texts: [[key, text]]}` (null where the
    /// case does not give it).
    #[wasm_bindgen(js_name = formState)]
    pub fn form_state(&self, case: &str) -> Result<String, JsValue> {
        Ok(json(&page::form_state(&case_of(case)?)))
    }

    /// `case` with `field` set from the input text (display units).
    ///
    /// Throws a `RailcontactError` naming the field on text that is not a
    /// number or out of range; the case passed in is not changed.
    #[wasm_bindgen(js_name = setInput)]
    pub fn set_input(&self, case: &str, field: &str, text: &str) -> Result<String, JsValue> {
        let mut c = case_of(case)?;
        page::set_input(&mut c, field, text).map_err(err)?;
        Ok(page::case_text(&c))
    }

    /// The input text of a slider position (display units; log10 for a
    /// log slider).
    #[wasm_bindgen(js_name = sliderText)]
    pub fn slider_text(&self, field: &str, position: f64) -> Option<String> {
        page::slider_text(field, position)
    }

    /// The slider position of an input text (undefined when not a number).
    #[wasm_bindgen(js_name = sliderPosition)]
    pub fn slider_position(&self, field: &str, text: &str) -> Option<f64> {
        page::slider_position(field, text)
    }

    /// `case` with a choice set (`kalker.method`, `fastsim.bound`,
    /// `fastsim.flexibility`, `exact.scheme`).
    #[wasm_bindgen(js_name = setChoice)]
    pub fn set_choice(&self, case: &str, field: &str, value: &str) -> Result<String, JsValue> {
        let mut c = case_of(case)?;
        page::set_choice(&mut c, field, value).map_err(err)?;
        Ok(page::case_text(&c))
    }

    /// A choice's value in `case`.
    pub fn choice(&self, case: &str, field: &str) -> Result<Option<String>, JsValue> {
        Ok(page::choice(&case_of(case)?, field))
    }

    /// The value of a choice whose section the case does not give
    /// (`subsurface.plane`, `subsurface.traction`), or undefined.
    #[wasm_bindgen(js_name = choiceDefault)]
    pub fn choice_default(&self, field: &str) -> Option<String> {
        page::choice_default(field)
    }

    /// How the case gives its contact.
    #[wasm_bindgen(js_name = contactMode)]
    pub fn contact_mode(&self, case: &str) -> Result<String, JsValue> {
        Ok(page::contact_mode(&case_of(case)?).into())
    }

    /// `case` with the contact given another way (keeping the ellipse
    /// where it can).
    #[wasm_bindgen(js_name = setContactMode)]
    pub fn set_contact_mode(&self, case: &str, mode: &str) -> Result<String, JsValue> {
        let mut c = case_of(case)?;
        page::set_contact_mode(&mut c, mode).map_err(err)?;
        Ok(page::case_text(&c))
    }

    /// `youngs` or `shear`.
    #[wasm_bindgen(js_name = modulusKind)]
    pub fn modulus_kind(&self, case: &str) -> Result<String, JsValue> {
        Ok(page::modulus_kind(&case_of(case)?).into())
    }

    /// `case` with the modulus given as `youngs` or `shear`.
    #[wasm_bindgen(js_name = setModulusKind)]
    pub fn set_modulus_kind(&self, case: &str, kind: &str) -> Result<String, JsValue> {
        let mut c = case_of(case)?;
        page::set_modulus_kind(&mut c, kind).map_err(err)?;
        Ok(page::case_text(&c))
    }

    /// `case` with the exact theory switched on (its section with the
    /// defaults) or off.
    #[wasm_bindgen(js_name = setExact)]
    pub fn set_exact(&self, case: &str, on: bool) -> Result<String, JsValue> {
        let mut c = case_of(case)?;
        page::set_exact(&mut c, on);
        Ok(page::case_text(&c))
    }

    /// `case` with FaStrip switched on (its section with the defaults) or
    /// off.
    #[wasm_bindgen(js_name = setFastrip)]
    pub fn set_fastrip(&self, case: &str, on: bool) -> Result<String, JsValue> {
        let mut c = case_of(case)?;
        page::set_fastrip(&mut c, on);
        Ok(page::case_text(&c))
    }

    /// Reads a case file (JSON text) exactly as `railcontact eval` does
    /// and returns it normalised (every default filled in); see
    /// `keptSections` for what it holds that the page has no input for.
    ///
    /// Throws a `RailcontactError` for a file the CLI rejects.
    #[wasm_bindgen(js_name = importCase)]
    pub fn import_case(&self, text: &str) -> Result<String, JsValue> {
        Ok(page::case_text(&page::read_case(text).map_err(err)?))
    }

    /// The case as the JSON text the page exports (normalised; `railcontact
    /// eval` gives the same report for it).
    ///
    /// Throws a `RailcontactError` for a case the CLI would reject.
    #[wasm_bindgen(js_name = exportCase)]
    pub fn export_case(&self, case: &str) -> Result<String, JsValue> {
        Ok(page::case_text(&page::read_case(case).map_err(err)?))
    }

    /// What `case` holds that the page has no input for (kept and used):
    /// a JSON array of lines.
    #[wasm_bindgen(js_name = keptSections)]
    pub fn kept_sections(&self, case: &str) -> Result<String, JsValue> {
        Ok(json(&page::kept_sections(&case_of(case)?)))
    }

    /// The sweep of the curves panel (`direction`, the upper end as typed
    /// in display units), as the core's sweep spec in SI (JSON text).
    #[wasm_bindgen(js_name = sweepSpec)]
    pub fn sweep_spec(&self, direction: &str, max: &str) -> Result<String, JsValue> {
        Ok(json(
            &page::sweep_spec(direction, max, page::CURVE_POINTS).map_err(err)?,
        ))
    }

    /// As `sweepSpec`, with the exact theory's number of points.
    #[wasm_bindgen(js_name = exactSweepSpec)]
    pub fn exact_sweep_spec(&self, direction: &str, max: &str) -> Result<String, JsValue> {
        Ok(json(
            &page::sweep_spec(direction, max, page::EXACT_CURVE_POINTS).map_err(err)?,
        ))
    }

    // ---- computing ----

    /// Validates `case` once and computes the report, the saturation
    /// curves of `sweep` and the FASTSIM map; returns the report. On error
    /// nothing is kept: the last good result stays drawable.
    pub fn update(&mut self, case: &str, sweep: &str) -> Result<String, JsValue> {
        let spec: SweepSpec = serde_json::from_str(sweep).map_err(|e| {
            err(InputError::Invalid {
                field: "sweep".into(),
                message: e.to_string().into(),
            })
        })?;
        let mut parsed = case_of(case)?;
        // The grids the main thread solves stay within the page's caps.
        page::check_page_grids(&parsed).map_err(err)?;
        // The exact theory is the worker's job: its section is validated
        // here but not solved (that would block the page for seconds).
        let exact = match parsed.exact.take() {
            Some(o) => o.validated().map_err(err)?,
            None => ExactOptions::default(),
        };
        // A contact from the profiles looks its geometry up in the table
        // kept for the case's profile pair (the same numbers, bit for bit).
        let at = self.wheel_rail.prepare(&parsed).map_err(err)?;
        // The subsurface field takes seconds; the page does not show it
        // (its section is validated here and kept in the case).
        let problem = parsed.resolve_with(self.wheel_rail.cache()).map_err(err)?;
        let subsurface = problem.subsurface().copied().unwrap_or_default();
        let problem = problem.without_subsurface();
        self.wheel_rail.at = at;
        let curves = curves_cached(
            &problem,
            &spec,
            &mut self.curve_solver,
            &mut self.curve_cache,
        )
        .map_err(err)?;
        let report = problem
            .evaluate_in(&mut self.map_solver, &mut self.fastrip_solver)
            .map_err(err)?;
        let direction = page::key_of(&spec.direction);
        let (axis, factor) = page::sweep_axis(&direction).ok_or_else(|| other_error("axis"))?;
        let x = match spec.direction {
            SweepDirection::Longitudinal => problem.creepage().longitudinal,
            SweepDirection::Lateral => problem.creepage().lateral,
            SweepDirection::Spin => problem.creepage().spin,
            SweepDirection::Combined => 1.0,
        };
        let mu_n = report.coulomb_limit;
        let at = |fx: f64, fy: f64| curve_value(spec.direction, fx, fy, x, mu_n);
        let mut operating = vec![
            (
                "linear".to_string(),
                x,
                at(report.linear.fx, report.linear.fy),
            ),
            (
                "fastsim".to_string(),
                x,
                at(report.fastsim.fx, report.fastsim.fy),
            ),
        ];
        for (name, l) in &report.laws {
            operating.push((name.clone(), x, at(l.fx, l.fy)));
        }
        if let Some(f) = &report.fastrip {
            operating.push(("fastrip".to_string(), x, at(f.fx, f.fy)));
        }
        let temperature = page_temperature(&problem, self.map_solver.map());
        let js = report_json(&report);
        self.state = Some(State {
            problem,
            exact,
            report,
            curves,
            factor,
            label: axis.label,
            unit: axis.unit,
            operating,
            subsurface,
            temperature,
        });
        Ok(js)
    }

    fn state(&self) -> Result<&State, JsValue> {
        self.state
            .as_ref()
            .ok_or_else(|| other_error("no case evaluated yet"))
    }

    /// Every number of the last update, formatted: `{cells: [[id, text]],
    /// kalker: [row], forces: [row], equations: [[equation, source]]}`,
    /// with the exact theory's row once its result arrived.
    pub fn view(&self) -> Result<String, JsValue> {
        let s = self.state()?;
        let mut v = page::view(&s.report, self.exact_result.as_ref());
        // The curves in words: what is swept, and each visible model's
        // value at the operating point.
        let at: Vec<String> = s
            .operating
            .iter()
            .filter(|(_, _, y)| y.is_finite())
            .filter_map(|(key, _, y)| {
                let m = crate::model::model(key)?;
                Some(format!("{} {}", m.label, page::fmt(*y, 3)))
            })
            .collect();
        let x = s.operating.first().map_or(0.0, |p| p.1 / s.factor);
        v.alts.push((
            "curves-canvas",
            format!(
                "Saturation curves F/(mu N) against {}; at the operating point {} {}: {}",
                s.label,
                page::fmt(x, 3),
                s.unit,
                at.join(", ")
            ),
        ));
        Ok(json(&v))
    }

    // ---- drawing ----

    /// Draws the contact ellipse to scale; `dpr` is the backing-store
    /// pixels per CSS pixel.
    #[wasm_bindgen(js_name = drawEllipse)]
    pub fn draw_ellipse(
        &mut self,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        let s = self.state()?;
        let e = s.problem.contact().ellipse();
        let print = Print::new(&canvas, dark, dpr).f(e.a).f(e.b).done();
        if !changed(self.drawn.ellipse, print) {
            return Ok(());
        }
        let root = canvas_area(canvas)?;
        draw_contact_ellipse(&root, e, &palette(dark, dpr)).map_err(other_error)?;
        root.present().map_err(other_error)?;
        self.drawn.ellipse = Some(print);
        Ok(())
    }

    fn draw_curves_on(
        &self,
        root: &DrawingArea<PageBackend<'_>, Shift>,
        hidden: &[String],
        pal: Palette,
    ) -> Result<ChartFrame, JsValue> {
        let s = self.state()?;
        let visible = |name: &str| !hidden.iter().any(|h| h == name);
        let style = CurveStyle {
            x_factor: 1.0 / s.factor,
            x_label: s.label,
            visible: &visible,
            operating: &s.operating,
            palette: pal,
            exact: &self.exact_curve,
            difference: self.difference,
        };
        let frame = draw_saturation_curves(root, &s.curves, &style).map_err(other_error)?;
        root.present().map_err(other_error)?;
        Ok(frame)
    }

    /// Draws the saturation curves (models named in `hidden` left out).
    /// Returns true when the legend is in the chart, false when the chart
    /// is too narrow for it (the page's toggles then are the legend).
    #[wasm_bindgen(js_name = drawCurves)]
    pub fn draw_curves(
        &mut self,
        canvas: HtmlCanvasElement,
        hidden: Vec<String>,
        dark: bool,
        dpr: f64,
    ) -> Result<bool, JsValue> {
        let legend_inside = !palette(dark, dpr).is_narrow(canvas.width());
        let print = self.curves_print(&canvas, &hidden, dark, dpr)?;
        if !changed(self.drawn.curves, print) && self.curves_frame.is_some() {
            return Ok(legend_inside);
        }
        let root = canvas_area(canvas)?;
        let frame = self.draw_curves_on(&root, &hidden, palette(dark, dpr))?;
        self.curves_frame = Some(frame);
        self.drawn.curves = Some(print);
        Ok(legend_inside)
    }

    /// The fingerprint of the curves as `drawCurves` would draw them.
    fn curves_print(
        &self,
        canvas: &HtmlCanvasElement,
        hidden: &[String],
        dark: bool,
        dpr: f64,
    ) -> Result<u64, JsValue> {
        let s = self.state()?;
        let mut p = Print::new(canvas, dark, dpr);
        p.text(s.label).f(s.factor).all(&s.curves.x);
        for series in &s.curves.series {
            p.text(&series.name).all(&series.values);
        }
        for (key, x, y) in &s.operating {
            p.text(key).f(*x).f(*y);
        }
        for h in hidden {
            p.text(h);
        }
        p.n(self.difference as u64).n(self.exact_curve.len() as u64);
        for &(x, y) in &self.exact_curve {
            p.f(x).f(y);
        }
        Ok(p.done())
    }

    /// The curves as SVG text (light colours), as drawn by `drawCurves`.
    #[wasm_bindgen(js_name = curvesSvg)]
    pub fn curves_svg(&self, hidden: Vec<String>) -> Result<String, JsValue> {
        let mut svg = String::new();
        {
            let root = svg_area(&mut svg, (960, 540));
            self.draw_curves_on(&root, &hidden, Palette::LIGHT)?;
        }
        Ok(svg)
    }

    /// Draws the curves as each model's difference from the exact theory
    /// (`on`, once its curve has two points) or as themselves.
    #[wasm_bindgen(js_name = setCurvesDifference)]
    pub fn set_curves_difference(&mut self, on: bool) {
        self.difference = on;
    }

    /// The visible curves as CSV (one column per model shown).
    #[wasm_bindgen(js_name = curvesCsv)]
    pub fn curves_csv(&self, hidden: Vec<String>) -> Result<String, JsValue> {
        let s = self.state()?;
        let mut c = s.curves.clone();
        c.series.retain(|x| !hidden.iter().any(|h| h == &x.name));
        // The exact theory's curve, when drawn, at its own points; a value
        // below the solver's tolerance (forces to about tol mu N) is 0.
        let tol = s.exact.tolerance;
        let exact: Vec<(f64, f64)> = self
            .exact_curve
            .iter()
            .map(|&(x, v)| (x, if v.abs() < tol { 0.0 } else { v }))
            .collect();
        let exact: &[(f64, f64)] = &exact;
        let shown = !exact.is_empty() && !hidden.iter().any(|h| h == "exact");
        let extra = [("exact", exact)];
        Ok(c.to_csv_with(if shown { &extra } else { &[] }))
    }

    /// The crosshair and read-out at the backing pixel (px, py) of the
    /// curves canvas, or null outside the plot area.
    #[wasm_bindgen(js_name = curvesHover)]
    pub fn curves_hover(
        &self,
        px: f64,
        py: f64,
        hidden: Vec<String>,
    ) -> Result<Option<String>, JsValue> {
        let s = self.state()?;
        let Some(f) = self.curves_frame else {
            return Ok(None);
        };
        let Some((x, y)) = f.data_at(px, py) else {
            return Ok(None);
        };
        let t = x * s.factor;
        let visible = |name: &str| !hidden.iter().any(|h| h == name);
        let style = CurveStyle {
            x_factor: 1.0 / s.factor,
            x_label: s.label,
            visible: &visible,
            operating: &s.operating,
            palette: Palette::LIGHT,
            exact: &self.exact_curve,
            difference: self.difference,
        };
        let mut dots = Vec::new();
        let mut parts = Vec::new();
        for (name, label, points) in drawn_points(&s.curves, &style) {
            let Some(v) = interpolate(&points, t) else {
                continue;
            };
            let row = f.y_pixel(v);
            if row >= f.top as f64 && row <= f.bottom as f64 {
                let c = series_colour(&name);
                dots.push(Dot {
                    y: row,
                    colour: format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2),
                });
            }
            parts.push(format!("{label} {}", page::fmt(v, 3)));
        }
        let name = s.label.split(" [").next().unwrap_or(s.label);
        let text = format!(
            "{name} = {} {}, pointer {} = {} · {}",
            page::fmt(x, 3),
            s.unit,
            if style.difference && self.exact_curve.len() >= 2 {
                "F/μN − exact"
            } else {
                "F/μN"
            },
            page::fmt(y, 3),
            parts.join(" · ")
        );
        Ok(Some(json(&CurvesHover {
            px,
            py,
            left: f.left as f64,
            right: f.right as f64,
            top: f.top as f64,
            bottom: f.bottom as f64,
            dots,
            text,
        })))
    }

    /// Draws the map of `model` with the other methods' slip boundaries
    /// over it, and keeps its frame for the read-out.
    fn draw_model_map(
        &mut self,
        model: &str,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        let print = {
            let mut p = Print::new(&canvas, dark, dpr);
            p.map(self.map_of(model)?);
            for m in self.overlays(model) {
                p.map(m);
            }
            p.done()
        };
        let (drawn, frame) = match model {
            "exact" => (self.drawn.exact, self.exact_frame),
            "fastrip" => (self.drawn.fastrip, self.fastrip_frame),
            _ => (self.drawn.fastsim, self.map_frame),
        };
        if !changed(drawn, print) && frame.is_some() {
            return Ok(());
        }
        let root = canvas_area(canvas)?;
        let frame = {
            let m = self.map_of(model)?;
            let others = self.overlays(model);
            draw_slip_map_with(&root, m, &palette(dark, dpr), &others).map_err(other_error)?
        };
        root.present().map_err(other_error)?;
        let (slot, drawn) = match model {
            "exact" => (&mut self.exact_frame, &mut self.drawn.exact),
            "fastrip" => (&mut self.fastrip_frame, &mut self.drawn.fastrip),
            _ => (&mut self.map_frame, &mut self.drawn.fastsim),
        };
        *slot = Some(frame);
        *drawn = Some(print);
        Ok(())
    }

    /// The maps drawn over `model`'s for comparison: every other method's
    /// the case has (FASTSIM always, FaStrip and the exact theory when on).
    fn overlays(&self, model: &str) -> Vec<&ElementMap> {
        ["fastsim", "fastrip", "exact"]
            .into_iter()
            .filter(|&k| k != model)
            .filter_map(|k| self.map_of(k).ok())
            .collect()
    }

    /// Draws the FASTSIM map (with FaStrip's and the exact theory's slip
    /// boundaries when they are on).
    #[wasm_bindgen(js_name = drawMap)]
    pub fn draw_map(
        &mut self,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        self.draw_model_map("fastsim", canvas, dark, dpr)
    }

    /// Draws FaStrip's map (the case must have a `fastrip` section).
    #[wasm_bindgen(js_name = drawFastripMap)]
    pub fn draw_fastrip_map(
        &mut self,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        self.draw_model_map("fastrip", canvas, dark, dpr)
    }

    fn map_of(&self, model: &str) -> Result<&ElementMap, JsValue> {
        match model {
            "exact" => self
                .exact_map
                .as_ref()
                .ok_or_else(|| other_error("no exact map yet")),
            "fastrip" => {
                if self.state()?.problem.fastrip().is_none() {
                    return Err(other_error("FaStrip is off for this case"));
                }
                Ok(self.fastrip_solver.map())
            }
            _ => {
                self.state()?;
                Ok(self.map_solver.map())
            }
        }
    }

    /// The map of `model` (`fastsim`, `fastrip` or `exact`) as SVG text,
    /// as drawn on the page.
    #[wasm_bindgen(js_name = mapSvg)]
    pub fn map_svg(&self, model: &str) -> Result<String, JsValue> {
        let m = self.map_of(model)?;
        let others = self.overlays(model);
        let mut svg = String::new();
        {
            let root = svg_area(&mut svg, (960, 640));
            draw_slip_map_with(&root, m, &Palette::LIGHT, &others).map_err(other_error)?;
            root.present().map_err(other_error)?;
        }
        Ok(svg)
    }

    /// The map of `model` as CSV (one line per element).
    #[wasm_bindgen(js_name = mapCsv)]
    pub fn map_csv(&self, model: &str) -> Result<String, JsValue> {
        Ok(self.map_of(model)?.to_csv())
    }

    /// The read-out at the backing pixel (px, py) of the map of `model`:
    /// the element's text, the point's outside the contact, or null
    /// outside the plot area.
    #[wasm_bindgen(js_name = mapHover)]
    pub fn map_hover(&self, model: &str, px: f64, py: f64) -> Result<Option<String>, JsValue> {
        let frame = match model {
            "exact" => self.exact_frame,
            "fastrip" => self.fastrip_frame,
            _ => self.map_frame,
        };
        let (Some(f), Ok(m)) = (frame, self.map_of(model)) else {
            return Ok(None);
        };
        let Some((x_mm, y_mm)) = f.data_at(px, py) else {
            return Ok(None);
        };
        let (x, y) = (x_mm * 1e-3, y_mm * 1e-3);
        Ok(Some(match m.element_at(x, y).and_then(|k| m.element(k)) {
            Some(e) => page::element_text(&e),
            None => page::outside_text(x, y),
        }))
    }

    // ---- the shakedown map ----

    /// Every model's operating point (f = |F|/N, p0/k), FASTSIM's first
    /// (the report's `shakedown` section); empty without a shear yield
    /// strength.
    fn shakedown_points(&self) -> Vec<(String, f64, f64)> {
        let Some(s) = self.state.as_ref() else {
            return Vec::new();
        };
        let Some(sd) = &s.report.shakedown else {
            return Vec::new();
        };
        let n = s.problem.contact().normal_load();
        let f = |fx: f64, fy: f64| fx.hypot(fy) / n;
        let r = &s.report;
        let mut out = vec![(
            "fastsim".to_string(),
            sd.traction_coefficient,
            sd.load_factor,
        )];
        out.push(("linear".into(), f(r.linear.fx, r.linear.fy), sd.load_factor));
        for (name, l) in &r.laws {
            out.push((name.clone(), f(l.fx, l.fy), sd.load_factor));
        }
        if let Some(x) = &r.fastrip {
            out.push(("fastrip".into(), f(x.fx, x.fy), sd.load_factor));
        }
        if let Some(x) = &self.exact_result {
            out.push(("exact".into(), f(x.fx, x.fy), sd.load_factor));
        }
        out
    }

    fn draw_shakedown_on<DB: crate::plot::slipmap::CellRaster>(
        &self,
        root: &DrawingArea<DB, Shift>,
        pal: &Palette,
    ) -> Result<ChartFrame, JsValue> {
        let kind = self.shakedown_kind();
        let curves = crate::plot::shakedown::limit_curves(kind);
        let drawn: Vec<MapCurve> = curves
            .iter()
            .map(|c| MapCurve {
                label: c.label,
                points: &c.points,
                colour: RGBColor(c.colour.0, c.colour.1, c.colour.2),
                dashed: c.dashed,
            })
            .collect();
        let points = self.shakedown_points();
        let labels: Vec<String> = points
            .iter()
            .map(|(k, _, _)| crate::model::model(k).map_or(k.clone(), |m| m.label.to_string()))
            .collect();
        let marks: Vec<MapPoint> = points
            .iter()
            .zip(&labels)
            .enumerate()
            .map(|(i, ((key, f, l), label))| MapPoint {
                label,
                f: *f,
                load_factor: *l,
                colour: series_colour(key),
                named: i == 0,
            })
            .collect();
        let map = match kind {
            crate::shakedown::ContactKind::Line => "line contact",
            crate::shakedown::ContactKind::Point => "point contact",
        };
        let caption = if points.is_empty() {
            format!("Shakedown map, {map}: give the shear yield strength k to place the contact")
        } else {
            format!("Shakedown map, {map}: the contact's load factor and each model's traction")
        };
        draw_shakedown_map(root, &drawn, &marks, pal, &caption).map_err(other_error)
    }

    /// The map the contact is placed on (by its b/a), line or point.
    fn shakedown_kind(&self) -> crate::shakedown::ContactKind {
        let ba = self
            .state
            .as_ref()
            .map_or(1.0, |s| s.problem.contact().ellipse().b_over_a());
        crate::shakedown::contact_kind_for(ba)
    }

    /// Draws the shakedown map with the case's operating points.
    #[wasm_bindgen(js_name = drawShakedown)]
    pub fn draw_shakedown(
        &mut self,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        let mut print = Print::new(&canvas, dark, dpr);
        print.n(self.shakedown_kind() as u64);
        for (key, f, l) in self.shakedown_points() {
            print.text(&key).f(f).f(l);
        }
        let print = print.done();
        if !changed(self.drawn.shakedown, print) && self.shakedown_frame.is_some() {
            return Ok(());
        }
        let root = canvas_area(canvas)?;
        let frame = self.draw_shakedown_on(&root, &palette(dark, dpr))?;
        root.present().map_err(other_error)?;
        self.shakedown_frame = Some(frame);
        self.drawn.shakedown = Some(print);
        Ok(())
    }

    /// The shakedown map as SVG text.
    #[wasm_bindgen(js_name = shakedownSvg)]
    pub fn shakedown_svg(&self) -> Result<String, JsValue> {
        let mut svg = String::new();
        {
            let root = svg_area(&mut svg, (960, 520));
            self.draw_shakedown_on(&root, &Palette::LIGHT)?;
            root.present().map_err(other_error)?;
        }
        Ok(svg)
    }

    /// The read-out of the shakedown map at the backing pixel (px, py):
    /// the point's f and p0/k and where the map puts it; null outside.
    #[wasm_bindgen(js_name = shakedownHover)]
    pub fn shakedown_hover(&self, px: f64, py: f64) -> Option<String> {
        let (f, l) = self.shakedown_frame?.data_at(px, py)?;
        Some(page::shakedown_point_text(self.shakedown_kind(), f, l))
    }

    // ---- the flash temperature ----

    fn temperature_field(&self) -> Result<&TemperatureField, JsValue> {
        self.state()?.temperature.as_ref().map_err(other_error)
    }

    /// Draws the flash-temperature map of FASTSIM's traction.
    #[wasm_bindgen(js_name = drawTemperature)]
    pub fn draw_temperature(
        &mut self,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        let empty = TemperatureField::default();
        let field = self.temperature_field().unwrap_or(&empty);
        let print = Print::new(&canvas, dark, dpr)
            .all(&field.x)
            .all(&field.y)
            .all(&field.rise)
            .f(field.a)
            .f(field.b)
            .done();
        if !changed(self.drawn.temperature, print) && self.temperature_frame.is_some() {
            return Ok(());
        }
        let root = canvas_area(canvas)?;
        let pal = palette(dark, dpr);
        let frame = draw_temperature_map(
            &root,
            field,
            &pal,
            "Surface temperature rise (FASTSIM's slip)",
        )
        .map_err(other_error)?;
        root.present().map_err(other_error)?;
        self.temperature_frame = Some(frame);
        self.drawn.temperature = Some(print);
        Ok(())
    }

    /// The flash-temperature map as SVG text.
    #[wasm_bindgen(js_name = temperatureSvg)]
    pub fn temperature_svg(&self) -> Result<String, JsValue> {
        let field = self.temperature_field()?;
        let mut svg = String::new();
        {
            let root = svg_area(&mut svg, (960, 600));
            draw_temperature_map(
                &root,
                field,
                &Palette::LIGHT,
                "Surface temperature rise (FASTSIM's slip)",
            )
            .map_err(other_error)?;
            root.present().map_err(other_error)?;
        }
        Ok(svg)
    }

    /// The flash-temperature field as CSV (the columns of `railcontact
    /// temperature`).
    #[wasm_bindgen(js_name = temperatureCsv)]
    pub fn temperature_csv(&self) -> Result<String, JsValue> {
        Ok(self.temperature_field()?.to_csv())
    }

    /// The flash temperature and the wear number in words:
    /// `{cells: [[id, text]], alt}`.
    #[wasm_bindgen(js_name = temperatureView)]
    pub fn temperature_view(&self) -> Result<String, JsValue> {
        let s = self.state()?;
        let f = &s.report.fastsim;
        let forces = crate::linear::CreepForces {
            fx: f.fx,
            fy: f.fy,
            mz: f.mz,
        };
        let wear = crate::wear::wear_report(s.problem.contact(), &forces, s.problem.creepage());
        Ok(json(&page::temperature_text(s.temperature.as_ref(), &wear)))
    }

    /// The read-out of the temperature map at the backing pixel (px, py):
    /// the rise there (ahead of, in or behind the contact on a row of
    /// elements), or null.
    #[wasm_bindgen(js_name = temperatureHover)]
    pub fn temperature_hover(&self, px: f64, py: f64) -> Option<String> {
        let (x_mm, y_mm) = self.temperature_frame?.data_at(px, py)?;
        let field = self.temperature_field().ok()?;
        let (x, y) = (x_mm * 1e-3, y_mm * 1e-3);
        let rise = field.rise_at(x, y);
        Some(page::temperature_point_text(x, y, rise))
    }

    // ---- the depth slice, handed over from its worker ----

    /// The stress measures of the depth slice: `[[key, label], ...]`.
    #[wasm_bindgen(js_name = depthMeasures)]
    pub fn depth_measures(&self) -> String {
        let list: Vec<(&str, &str)> = Measure::ALL.iter().map(|m| (m.key(), m.label())).collect();
        json(&list)
    }

    /// Takes the numbers a `DepthWorker.slice` returned (`fine`: on the
    /// fine grid).
    #[wasm_bindgen(js_name = setDepthSlice)]
    pub fn set_depth_slice(&mut self, packed: &[f64], fine: bool) -> Result<(), JsValue> {
        let slice =
            DepthSlice::from_packed(packed).ok_or_else(|| other_error("depth slice: malformed"))?;
        self.depth = Some((slice, fine));
        self.drawn.depth_version += 1;
        Ok(())
    }

    fn depth_slice(&self) -> Result<&(DepthSlice, bool), JsValue> {
        self.depth
            .as_ref()
            .ok_or_else(|| other_error("no depth slice yet"))
    }

    fn measure(key: &str) -> Result<Measure, JsValue> {
        Measure::from_key(key).ok_or_else(|| {
            err(InputError::Invalid {
                field: "measure".into(),
                message: format!(
                    "\"{}\" is not one of {}",
                    key.chars().take(24).collect::<String>(),
                    Measure::ALL.map(|m| m.key()).join(", ")
                )
                .into(),
            })
        })
    }

    fn depth_caption(&self, measure: Measure, narrow: bool) -> String {
        let options = self
            .state
            .as_ref()
            .map(|s| s.subsurface)
            .unwrap_or_default();
        let traction = match options.traction {
            SubsurfaceTraction::Normal => "Hertz pressure alone",
            SubsurfaceTraction::Fastsim => "Hertz pressure and FASTSIM's traction",
            SubsurfaceTraction::Exact => "Hertz pressure and the exact theory's traction",
        };
        let plane = match self.depth.as_ref().map(|d| d.0.plane) {
            Some(SlicePlane::Yz) => "y-z plane",
            _ => "x-z plane",
        };
        if narrow {
            format!("{}, {plane}", measure.label())
        } else {
            format!("{}, {plane}, {traction}", measure.label())
        }
    }

    /// Draws the depth slice's `measure` (a key of `depthMeasures`).
    #[wasm_bindgen(js_name = drawDepth)]
    pub fn draw_depth(
        &mut self,
        canvas: HtmlCanvasElement,
        measure: &str,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        let m = Self::measure(measure)?;
        let pal = palette(dark, dpr);
        let narrow = pal.is_narrow(canvas.width());
        let caption = self.depth_caption(m, narrow);
        let print = Print::new(&canvas, dark, dpr)
            .text(&caption)
            .text(m.key())
            .n(self.drawn.depth_version)
            .done();
        if !changed(self.drawn.depth, print) && self.depth_frame.is_some() {
            return Ok(());
        }
        let root = canvas_area(canvas)?;
        let frame = match &self.depth {
            Some((slice, _)) => draw_depth_slice(&root, slice, m, &pal, &caption),
            None => draw_depth_slice(&root, &DepthSlice::empty(), m, &pal, &caption),
        }
        .map_err(other_error)?;
        root.present().map_err(other_error)?;
        self.depth_frame = Some(frame);
        self.drawn.depth = Some(print);
        Ok(())
    }

    /// The depth slice's `measure` as SVG text, as drawn on the page.
    #[wasm_bindgen(js_name = depthSvg)]
    pub fn depth_svg(&self, measure: &str) -> Result<String, JsValue> {
        let m = Self::measure(measure)?;
        let (slice, _) = self.depth_slice()?;
        let mut svg = String::new();
        {
            let root = svg_area(&mut svg, (960, 600));
            draw_depth_slice(
                &root,
                slice,
                m,
                &Palette::LIGHT,
                &self.depth_caption(m, false),
            )
            .map_err(other_error)?;
            root.present().map_err(other_error)?;
        }
        Ok(svg)
    }

    /// The depth slice as CSV (the header of `railcontact subsurface`).
    #[wasm_bindgen(js_name = depthCsv)]
    pub fn depth_csv(&self) -> Result<String, JsValue> {
        Ok(self.depth_slice()?.0.to_csv())
    }

    /// The depth slice in words for `measure`: `{summary, alt}`, the
    /// largest value and where it is, and the grid.
    #[wasm_bindgen(js_name = depthView)]
    pub fn depth_view(&self, measure: &str) -> Result<String, JsValue> {
        let m = Self::measure(measure)?;
        let a = self.state.as_ref().map(|s| s.problem.contact().a());
        let Some((slice, fine)) = &self.depth else {
            return Ok(json(&page::DepthText {
                summary: "Subsurface stresses: computing…".into(),
                alt: "Depth slice: not computed yet".into(),
            }));
        };
        Ok(json(&page::depth_text(slice, m, *fine, a)))
    }

    /// The read-out at the backing pixel (px, py) of the depth slice, or
    /// null outside it.
    #[wasm_bindgen(js_name = depthHover)]
    pub fn depth_hover(&self, measure: &str, px: f64, py: f64) -> Result<Option<String>, JsValue> {
        let m = Self::measure(measure)?;
        let (Some(f), Some((slice, _))) = (self.depth_frame, &self.depth) else {
            return Ok(None);
        };
        let Some((h_mm, z_mm)) = f.data_at(px, py) else {
            return Ok(None);
        };
        Ok(slice
            .nearest(h_mm * 1e-3, z_mm * 1e-3)
            .map(|k| page::depth_point_text(slice, k, m)))
    }

    // ---- the exact theory, handed over from the worker ----

    /// Forgets the exact theory's map, result and curve (a new case is on
    /// its way).
    #[wasm_bindgen(js_name = clearExact)]
    pub fn clear_exact(&mut self) {
        self.exact_map = None;
        self.exact_result = None;
        self.exact_curve.clear();
        self.exact_frame = None;
        // The page clears the exact canvas while it has no map.
        self.drawn.exact = None;
    }

    /// Takes the numbers a worker's `ExactWorker.solveMap` returned (the
    /// totals and the map); the report's `exact` section is made from them
    /// with the current case's `exact` options.
    #[wasm_bindgen(js_name = setExactSolution)]
    pub fn set_exact_solution(&mut self, solution: &[f64]) -> Result<(), JsValue> {
        let bad = || other_error("exact solution: malformed");
        let n = ExactResult::PACKED_LEN;
        let (head, rest) = solution.split_at(n.min(solution.len()));
        let result = ExactResult::from_packed(head).ok_or_else(bad)?;
        let map = ElementMap::from_packed(rest).ok_or_else(bad)?;
        let s = self.state()?;
        let contact = s.problem.contact();
        self.exact_result = Some(ExactReport::new(&result, s.exact, contact.mu_n()));
        self.exact_map = Some(map);
        Ok(())
    }

    /// The report's `exact` section as JSON text, once the worker's
    /// solution arrived (an error before).
    #[wasm_bindgen(js_name = exactReport)]
    pub fn exact_report(&self) -> Result<String, JsValue> {
        self.exact_result
            .as_ref()
            .map(json)
            .ok_or_else(|| other_error("no exact solution yet"))
    }

    /// Adds one point (x in the sweep's SI unit, F/(mu N)) of the exact
    /// theory's curve.
    #[wasm_bindgen(js_name = pushExactPoint)]
    pub fn push_exact_point(&mut self, x: f64, value: f64) {
        if x.is_finite() && value.is_finite() {
            self.exact_curve.push((x, value));
        }
    }

    /// Draws the exact theory's map.
    #[wasm_bindgen(js_name = drawExactMap)]
    pub fn draw_exact_map(
        &mut self,
        canvas: HtmlCanvasElement,
        dark: bool,
        dpr: f64,
    ) -> Result<(), JsValue> {
        self.draw_model_map("exact", canvas, dark, dpr)
    }

    /// The status line of the exact theory's map: iterations, residual,
    /// convergence and the time in ms.
    #[wasm_bindgen(js_name = exactStatus)]
    pub fn exact_status(&self, ms: f64) -> String {
        match &self.exact_result {
            Some(r) => format!(
                "Exact theory: map in {} ms ({} iterations, residual {:.1e}{}); curve…",
                page::fmt(ms.round(), 6),
                r.iterations,
                r.residual,
                if r.converged { "" } else { ", not converged" }
            ),
            None => "Exact theory: solving the contact patch…".into(),
        }
    }
}
