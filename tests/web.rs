//! The wasm API and the canvas drawing, in headless Chromium
//! (`cargo test --target wasm32-unknown-unknown --test web`, `make
//! wasm-test`): the documentation-page functions of `web::api` (JSON text
//! in, the CLI's text out), the page's `Calculator` and the exact theory's
//! `ExactWorker` (both JSON text in and out) and the structured errors.
//! The browser timings live in tests/web_timing.rs, run by `make bench`
//! only.
#![cfg(target_arch = "wasm32")]

use railcontact::web::api::{
    element_map_csv, element_map_json, element_map_svg, evaluate, normalise_case, sweep_csv,
};
use railcontact::web::{Calculator, ExactWorker};
use serde_json::Value;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// A case on Kalker's b/a = 1, nu = 1/4 table point, as JSON text.
fn case_text(a: f64, xi: f64) -> String {
    format!(
        r#"{{"material": {{"shear_modulus": 8.2e10, "poisson_ratio": 0.25}},
            "normal_load": 1e5, "friction": 0.3,
            "contact": {{"semi_axes": {{"a": {a}, "b": 0.006}}}},
            "creepage": {{"longitudinal": {xi}, "lateral": 0.0, "spin": 0.0}}}}"#
    )
}

fn sweep_text(direction: &str, to: f64) -> String {
    format!(r#"{{"direction": "{direction}", "from": 0, "to": {to}, "points": 100}}"#)
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap()
}

fn get(obj: &JsValue, path: &[&str]) -> JsValue {
    path.iter().fold(obj.clone(), |o, k| {
        js_sys::Reflect::get(&o, &JsValue::from_str(k)).unwrap()
    })
}

/// Equal JSON values, every number compared as f64 (one double may be
/// printed 82000000000 or 82000000000.0).
fn same(a: &Value, b: &Value, at: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            assert_eq!(x.as_f64(), y.as_f64(), "{at}");
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}: length");
            for (i, (x, y)) in x.iter().zip(y).enumerate() {
                same(x, y, &format!("{at}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            let kx: Vec<&String> = x.keys().collect();
            let ky: Vec<&String> = y.keys().collect();
            assert_eq!(kx, ky, "{at}: keys");
            for (k, v) in x {
                same(v, &y[k], &format!("{at}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

/// The structured error's parts: (field, value, allowed, message); checks
/// that it is a JS `Error`.
fn error_parts(e: &JsValue) -> (String, Option<f64>, Option<String>, String) {
    assert!(
        e.is_instance_of::<js_sys::Error>(),
        "thrown value is an Error"
    );
    (
        get(e, &["field"]).as_string().expect("field is a string"),
        get(e, &["value"]).as_f64(),
        get(e, &["allowed"]).as_string(),
        get(e, &["message"])
            .as_string()
            .expect("message is a string"),
    )
}

fn canvas(w: u32, h: u32) -> web_sys::HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let c: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    c.set_width(w);
    c.set_height(h);
    c
}

fn distinct_colours(c: &web_sys::HtmlCanvasElement) -> usize {
    let ctx: web_sys::CanvasRenderingContext2d =
        c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    let data = ctx
        .get_image_data(0.0, 0.0, c.width() as f64, c.height() as f64)
        .unwrap()
        .data();
    let mut seen = std::collections::BTreeSet::new();
    for px in data.chunks(4).step_by(7) {
        seen.insert((px[0], px[1], px[2], px[3]));
    }
    seen.len()
}

// ---- the documentation-page API: strings in, strings out ----

#[wasm_bindgen_test]
fn evaluate_returns_the_clis_report_with_the_linear_force() {
    let text = case_text(0.006, 1e-3);
    let out = evaluate(&text).unwrap();
    // The very text `railcontact eval` prints for the case.
    assert_eq!(out, railcontact::case::evaluate_json(&text).unwrap());
    let report = json(&out);
    let fx = report["linear"]["fx"].as_f64().unwrap();
    // Fx = -G c^2 c11 xi with c11 = 4.12 (Kalker, b/a = 1, nu = 1/4).
    let expected = -8.2e10 * 3.6e-5 * 4.12 * 1e-3;
    assert!((fx - expected).abs() < 1e-6 * expected.abs(), "fx = {fx}");
    assert_eq!(report["kalker"]["c11"].as_f64(), Some(4.12));
}

#[wasm_bindgen_test]
fn bad_input_throws_a_structured_error_naming_the_field() {
    let e = evaluate(&case_text(-0.006, 1e-3)).unwrap_err();
    let (field, value, allowed, message) = error_parts(&e);
    assert_eq!(field, "contact.semi_axes.a");
    assert_eq!(value, Some(-0.006));
    let allowed = allowed.expect("a range error says the allowed range");
    assert!(message.starts_with("contact.semi_axes.a = -0.006 is out of range: allowed "));
    assert!(message.ends_with(&allowed), "{message}");
    // The message is the CLI's line (after its "error: ").
    let cli = railcontact::case::evaluate_json(&case_text(-0.006, 1e-3)).unwrap_err();
    assert_eq!(message, cli.to_string());
    // Not about a range: value and allowed are null, the field still named.
    let e =
        evaluate(r#"{"normal_load": 1e5, "contact": {"semi_axes": {"a": 0.006}}}"#).unwrap_err();
    let (field, value, allowed, message) = error_parts(&e);
    assert!(field.starts_with("contact"), "{field}: {message}");
    assert_eq!((value, allowed), (None, None));
    let (field, ..) = error_parts(&evaluate("{not json").unwrap_err());
    assert_eq!(field, "case");
    // A non-finite value crosses as null; the message keeps it.
    let e = evaluate(&case_text(0.006, 1e-3).replace("1e5", "1e400")).unwrap_err();
    let (field, value, _, message) = error_parts(&e);
    assert_eq!(field, "normal_load");
    assert_eq!(value, None, "{message}");
}

#[wasm_bindgen_test]
fn sweeps_and_maps_are_the_clis_text() {
    let text = case_text(0.006, 2e-3);
    let s = sweep_text("lateral", 0.01);
    let csv = sweep_csv(&text, &s).unwrap();
    let lines: Vec<&str> = csv.trim_end().lines().collect();
    assert_eq!(lines.len(), 101, "header and 100 points");
    assert!(
        lines[0].starts_with("eta_permille,linear_f_over_mu_n,"),
        "{}",
        lines[0]
    );
    assert!(lines[0].ends_with(",fastsim_f_over_mu_n"), "{}", lines[0]);
    // Every point has a value of every model (the sweep's x and one
    // column per series).
    let columns = lines[0].split(',').count();
    assert!(columns > 3, "{}", lines[0]);
    assert!(lines.iter().all(|l| l.split(',').count() == columns));
    // The page's curves are the same: the calculator's CSV of the sweep.
    let mut calc = Calculator::new();
    calc.update(&text, &s).unwrap();
    assert_eq!(calc.curves_csv(vec![]).unwrap(), csv);
    let (field, ..) = error_parts(&sweep_csv(&text, &sweep_text("sideways", 0.01)).unwrap_err());
    assert!(field.starts_with("sweep"), "{field}");
    let (field, ..) = error_parts(
        &sweep_csv(
            &text,
            r#"{"direction": "lateral", "from": 0, "to": 0.01, "points": 1}"#,
        )
        .unwrap_err(),
    );
    assert!(field.starts_with("sweep"), "{field}");

    let map = json(&element_map_json(&text, "fastsim").unwrap());
    let (nx, ny) = (map["nx"].as_u64().unwrap(), map["ny"].as_u64().unwrap());
    assert_eq!((nx, ny), (50, 50), "the default FASTSIM grid");
    assert_eq!(map["x"].as_array().unwrap().len(), 2500);
    let csv = element_map_csv(&text, "fastsim").unwrap();
    assert_eq!(csv.trim_end().lines().count(), 2501);
    assert!(csv.starts_with("x_m,y_m,"));
    assert!(element_map_svg(&text, "fastsim")
        .unwrap()
        .starts_with("<svg"));
    let exact = text.replacen('{', r#"{"exact": {"n": 8},"#, 1);
    let map = json(&element_map_json(&exact, "exact").unwrap());
    // The elements of the 8 x 8 grid inside the ellipse, one CSV line each.
    let inside = map["x"].as_array().unwrap().len();
    assert!(inside > 32 && inside <= 64, "{inside} elements");
    let csv = element_map_csv(&exact, "exact").unwrap();
    assert_eq!(csv.trim_end().lines().count(), inside + 1);
    let (field, ..) = error_parts(&element_map_csv(&text, "bogus").unwrap_err());
    assert_eq!(field, "model");
}

#[wasm_bindgen_test]
fn normalise_case_evaluates_to_the_same_report_and_the_inputs_name_their_limits() {
    let text = r#"{"normal_load": 1e5, "contact": {"radii": {"wheel_rolling": 0.46, "rail_transverse": 0.3}},
                   "creepage": {"lateral": 0.001}}"#;
    let normal = normalise_case(text).unwrap();
    let n = json(&normal);
    assert!(
        n["material"]["poisson_ratio"].is_number(),
        "defaults filled in"
    );
    assert!(n["fastsim"]["nx"].is_number());
    assert_eq!(evaluate(&normal).unwrap(), evaluate(text).unwrap());
    let bad = text.replace("1e5", "-1");
    let (field, value, ..) = error_parts(&normalise_case(&bad).unwrap_err());
    assert_eq!((field.as_str(), value), ("normal_load", Some(-1.0)));
    // The page's inputs name their case fields and the core's allowed
    // range of each.
    let inputs = json(&Calculator::new().inputs());
    let inputs = inputs.as_array().unwrap();
    for f in [
        "normal_load",
        "friction",
        "material.poisson_ratio",
        "fastsim.nx",
        "exact.n",
    ] {
        let input = inputs
            .iter()
            .find(|i| i["field"] == f)
            .unwrap_or_else(|| panic!("an input for {f}"));
        let limit = railcontact::limits::limit(f).unwrap();
        assert_eq!(
            input["case_allowed"].as_str(),
            Some(limit.allowed().as_str()),
            "{f}"
        );
        // The page's own range: the case's, but for a grid it caps.
        let allowed = input["allowed"].as_str().unwrap();
        if f == "fastsim.nx" {
            assert!(allowed.starts_with("1 <= nx <= 100, a whole number on this page"));
        } else {
            assert_eq!(allowed, limit.allowed(), "{f}");
        }
    }
}

// ---- the page's calculator ----

#[wasm_bindgen_test]
fn calculator_lists_its_inputs_models_and_presets() {
    let calc = Calculator::new();
    let inputs = json(&calc.inputs());
    let keys: Vec<&str> = inputs
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["key"].as_str().unwrap())
        .collect();
    for k in [
        "ba", "csum", "rw", "rwt", "rrt", "rrl", "sa", "sb", "load", "mu", "speed", "E", "G", "nu",
        "xi", "eta", "phi", "grid", "exactn",
    ] {
        assert!(keys.contains(&k), "input {k}");
    }
    assert!(inputs
        .as_array()
        .unwrap()
        .iter()
        .all(|i| i["field"].is_string() && i["allowed"].is_string()));
    let models = json(&calc.models());
    assert!(models
        .as_array()
        .unwrap()
        .iter()
        .any(|m| m["key"] == "fastsim"));
    let presets = json(&calc.presets());
    let n = presets.as_array().unwrap().len();
    assert!(n >= 4, "{n} presets");
    for i in 0..n {
        let text = calc.preset_case(i).unwrap();
        assert!(evaluate(&text).is_ok(), "preset {i} evaluates");
    }
    assert!(calc.preset_case(n).is_err());
    let axes = json(&calc.sweep_axes());
    assert!(axes
        .as_array()
        .unwrap()
        .iter()
        .any(|a| a["direction"] == "longitudinal"));
    // The sweep specs are the core's (SI), the exact theory's with its
    // own number of points.
    let spec = json(&calc.sweep_spec("longitudinal", "10").unwrap());
    assert_eq!(spec["direction"], "longitudinal");
    assert_eq!(spec["to"].as_f64(), Some(0.01), "10 ‰ in SI: {spec}");
    assert_eq!(spec["points"].as_u64(), Some(100));
    let (field, ..) = error_parts(&calc.sweep_spec("longitudinal", "abc").unwrap_err());
    assert_eq!(field, "sweep.to");
    let exact = json(&calc.exact_sweep_spec("longitudinal", "10").unwrap());
    assert_eq!(exact["to"], spec["to"]);
    assert_eq!(
        exact["points"].as_u64(),
        Some(calc.exact_curve_points() as u64)
    );
}

#[wasm_bindgen_test]
fn set_input_reads_display_units_and_names_the_field_on_bad_text() {
    let calc = Calculator::new();
    let c = calc.preset_case(0).unwrap();
    let set = calc.set_input(&c, "normal_load", "120.5").unwrap();
    assert_eq!(json(&set)["normal_load"].as_f64(), Some(120_500.0));
    assert_eq!(
        calc.display_text(&set, "normal_load").unwrap().as_deref(),
        Some("120.5")
    );
    let e = calc.set_input(&c, "normal_load", "-1").unwrap_err();
    let (field, value, allowed, message) = error_parts(&e);
    assert_eq!(field, "normal_load");
    assert_eq!(value, Some(-1000.0));
    assert_eq!(allowed.as_deref(), Some("1e-3 N <= N <= 1e7 N"));
    assert_eq!(
        message,
        "normal_load = -1000 is out of range: allowed 1e-3 N <= N <= 1e7 N"
    );
    let (field, ..) = error_parts(
        &calc
            .set_input(&c, "material.poisson_ratio", "abc")
            .unwrap_err(),
    );
    assert_eq!(field, "material.poisson_ratio");
    // The case passed in is not changed by a failed edit.
    assert_eq!(json(&c)["normal_load"].as_f64(), Some(100_000.0));
    // Text that is not a case is refused, naming the case.
    let (field, ..) = error_parts(&calc.set_input("{not json", "normal_load", "1").unwrap_err());
    assert_eq!(field, "case");
}

#[wasm_bindgen_test]
fn calculator_updates_draws_and_reads_out_under_the_pointer() {
    let mut calc = Calculator::new();
    let report = calc
        .update(&case_text(0.006, 2e-3), &sweep_text("longitudinal", 0.01))
        .unwrap();
    // The report is the CLI's text for the same case.
    assert_eq!(report, evaluate(&case_text(0.006, 2e-3)).unwrap());
    let r = json(&report);
    let slip = r["fastsim"]["slip_fraction"].as_f64().unwrap();
    assert!(
        slip > 0.0 && slip < 1.0,
        "partial slip at xi = 2e-3: {slip}"
    );

    let view = json(&calc.view().unwrap());
    let forces = view["forces"].as_array().unwrap();
    let fastsim = forces.iter().find(|row| row["key"] == "fastsim").unwrap();
    let shown: f64 = fastsim["cells"][0].as_str().unwrap().parse().unwrap();
    let fx_kn = r["fastsim"]["fx"].as_f64().unwrap() / 1e3;
    assert!(
        (shown - fx_kn).abs() <= 1e-3 * fx_kn.abs(),
        "{shown} vs {fx_kn} kN"
    );
    assert!(view["cells"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c[0] == "out-a"));

    let e = canvas(300, 200);
    calc.draw_ellipse(e.clone(), false, 1.0).unwrap();
    assert!(distinct_colours(&e) > 2, "the ellipse canvas is not blank");
    let c = canvas(640, 360);
    calc.draw_curves(c.clone(), vec![], false, 1.0).unwrap();
    assert!(
        distinct_colours(&c) > 8,
        "the curves canvas shows the models' colours"
    );
    // 480 x 360 CSS pixels at devicePixelRatio 2 (a narrower chart
    // stacks its legend and moves the plot up).
    let m = canvas(960, 720);
    calc.draw_map(m.clone(), true, 2.0).unwrap();
    assert!(distinct_colours(&m) > 5, "the map is not blank");

    // Hover: the curves at the middle of the plot, the map's centre
    // element, nothing far outside.
    let hover = calc
        .curves_hover(320.0, 180.0, vec!["tanh".into()])
        .unwrap()
        .expect("the middle of the plot");
    let hover = json(&hover);
    let text = hover["text"].as_str().unwrap();
    assert!(text.contains("ξ"), "{text}");
    assert!(
        !text.contains("tanh"),
        "hidden curves are not read out: {text}"
    );
    assert!(hover["dots"].as_array().is_some_and(|d| !d.is_empty()));
    assert_eq!(calc.curves_hover(1.0, 1.0, vec![]).unwrap(), None);
    let centre = calc.map_hover("fastsim", 480.0, 360.0).unwrap().unwrap();
    assert!(centre.starts_with("element at"), "{centre}");
    assert_eq!(calc.map_hover("fastsim", 1.0, 1.0).unwrap(), None);

    let csv = calc.curves_csv(vec!["tanh".into()]).unwrap();
    assert!(!csv.lines().next().unwrap().contains("tanh"));
    assert_eq!(
        calc.map_csv("fastsim").unwrap().trim_end().lines().count(),
        2501
    );
    assert!(calc.curves_svg(vec![]).unwrap().starts_with("<svg"));
}

/// A chart is drawn again only when its picture changes: paint over it,
/// ask for the same picture, and the paint stays; a new case, another
/// palette or another size draw it again.
#[wasm_bindgen_test]
fn calculator_draws_a_chart_again_only_when_its_picture_changes() {
    let mut calc = Calculator::new();
    let sweep = sweep_text("longitudinal", 0.01);
    calc.update(&case_text(0.006, 1e-3), &sweep).unwrap();
    let e = canvas(300, 200);
    let m = canvas(640, 360);
    calc.draw_ellipse(e.clone(), false, 1.0).unwrap();
    calc.draw_map(m.clone(), false, 1.0).unwrap();
    let blot = |c: &web_sys::HtmlCanvasElement| {
        let ctx: web_sys::CanvasRenderingContext2d =
            c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
        ctx.set_fill_style_str("#00ff00");
        ctx.fill_rect(0.0, 0.0, 8.0, 8.0);
    };
    let blotted = |c: &web_sys::HtmlCanvasElement| {
        let ctx: web_sys::CanvasRenderingContext2d =
            c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
        let d = ctx.get_image_data(2.0, 2.0, 1.0, 1.0).unwrap().data();
        (d[0], d[1], d[2]) == (0, 255, 0)
    };
    blot(&e);
    blot(&m);
    // Another creepage: the same ellipse, another map.
    calc.update(&case_text(0.006, 2e-3), &sweep).unwrap();
    calc.draw_ellipse(e.clone(), false, 1.0).unwrap();
    calc.draw_map(m.clone(), false, 1.0).unwrap();
    assert!(blotted(&e), "the same ellipse is not drawn again");
    assert!(!blotted(&m), "the new map is drawn");
    calc.draw_ellipse(e.clone(), true, 1.0).unwrap();
    assert!(!blotted(&e), "another palette draws it again");
    blot(&e);
    e.set_width(301);
    calc.draw_ellipse(e.clone(), true, 1.0).unwrap();
    assert!(!blotted(&e), "another size draws it again");
    // Another semi-axis: another ellipse.
    blot(&e);
    calc.update(&case_text(0.007, 2e-3), &sweep).unwrap();
    calc.draw_ellipse(e.clone(), true, 1.0).unwrap();
    assert!(!blotted(&e), "another ellipse is drawn");
}

#[wasm_bindgen_test]
fn calculator_keeps_the_last_good_result_after_bad_input() {
    let mut calc = Calculator::new();
    calc.update(&case_text(0.006, 1e-3), &sweep_text("lateral", 0.01))
        .unwrap();
    let before = calc.curves_csv(vec![]).unwrap();
    let view = calc.view().unwrap();
    let e = calc
        .update(&case_text(0.006, 5.0), &sweep_text("lateral", 0.01))
        .unwrap_err();
    assert_eq!(error_parts(&e).0, "creepage.longitudinal");
    let e = calc
        .update(&case_text(0.006, 1e-3), &sweep_text("lateral", 7.0))
        .unwrap_err();
    assert!(error_parts(&e).0.starts_with("sweep"));
    let e = calc
        .update(&case_text(0.006, 1e-3), "{not json")
        .unwrap_err();
    assert!(error_parts(&e).0.starts_with("sweep"));
    assert_eq!(calc.curves_csv(vec![]).unwrap(), before);
    assert_eq!(calc.view().unwrap(), view);
    let c = canvas(640, 360);
    calc.draw_curves(c.clone(), vec![], false, 1.0).unwrap();
    assert!(distinct_colours(&c) > 8, "the last good curves still draw");
}

#[wasm_bindgen_test]
fn import_and_export_keep_the_report_to_the_last_digit() {
    let calc = Calculator::new();
    let text = r#"{"normal_load": 9.7e4, "friction": 0.37,
        "contact": {"radii": {"wheel_rolling": 0.4603, "wheel_transverse": null, "rail_transverse": 0.3}},
        "creepage": {"longitudinal": 1.5e-3, "lateral": 1e-4, "spin": 0.07},
        "fastsim": {"nx": 31, "ny": 17, "bound": "parabolic"},
        "laws": {"polach2005": {"k_a": 0.3, "k_s": 0.1, "a_ratio": 0.4, "b": 0.2}}}"#;
    let imported = calc.import_case(text).unwrap();
    assert!(
        json(&imported)["material"]["poisson_ratio"].is_number(),
        "normalised: {imported}"
    );
    let kept = json(&calc.kept_sections(&imported).unwrap());
    assert_eq!(
        kept.as_array().unwrap().len(),
        2,
        "Polach set and grid: {kept}"
    );
    assert_eq!(evaluate(&imported).unwrap(), evaluate(text).unwrap());
    let exported = calc.export_case(&imported).unwrap();
    assert_eq!(evaluate(&exported).unwrap(), evaluate(text).unwrap());
    let e = calc
        .import_case(r#"{"normal_load": 1e5, "friction": 3, "contact": {"semi_axes": {"a": 0.006, "b": 0.006}}}"#)
        .unwrap_err();
    let (field, _, allowed, _) = error_parts(&e);
    assert_eq!(field, "friction");
    assert_eq!(allowed.as_deref(), Some("1e-4 <= mu <= 2"));
}

// ---- the exact theory's worker ----

#[wasm_bindgen_test]
fn exact_worker_hands_its_map_to_the_calculator() {
    let text = r#"{"material": {"shear_modulus": 8.2e10, "poisson_ratio": 0.25},
        "normal_load": 1e5, "friction": 0.3,
        "contact": {"semi_axes": {"a": 0.006, "b": 0.006}},
        "creepage": {"longitudinal": 2e-3}, "exact": {"n": 16}}"#;
    let sweep = sweep_text("longitudinal", 0.01);
    let mut worker = ExactWorker::new();
    assert!(worker.solve_map().is_err(), "no job yet");
    assert!(worker.points().is_err(), "no job yet");
    worker.start(text, &sweep).unwrap();
    let out = worker.solve_map().unwrap();
    assert!(
        out.len() > 10 + 9,
        "totals, header and elements: {}",
        out.len()
    );
    let points = worker.points().unwrap();
    assert_eq!(points, 100);
    let first = json(&worker.curve_point(0).unwrap());
    assert_eq!(first["value"].as_f64(), Some(0.0));
    let end = json(&worker.curve_point(points - 1).unwrap());
    assert!(end["value"].as_f64().unwrap() > 0.9, "{end}");
    assert_eq!(end["x"].as_f64(), Some(0.01));
    assert!(end["converged"].is_boolean());
    let e = worker
        .start(text, &sweep_text("longitudinal", 7.0))
        .unwrap_err();
    assert!(error_parts(&e).0.starts_with("sweep"));

    let mut calc = Calculator::new();
    calc.update(text, &sweep).unwrap();
    assert!(calc.exact_report().is_err(), "no solution yet");
    calc.set_exact_solution(&out).unwrap();
    let result = json(&calc.exact_report().unwrap());
    assert_eq!(result["converged"].as_bool(), Some(true));
    let fx = result["fx"].as_f64().unwrap();
    assert!(fx < 0.0 && fx > -0.3e5, "braking, within mu N: {fx}");
    // The worker's numbers make the report's exact section, to the digit.
    let report = json(&evaluate(text).unwrap());
    same(&result, &report["exact"], "exact");
    assert_eq!(
        calc.map_csv("exact").unwrap(),
        element_map_csv(text, "exact").unwrap(),
        "the map handed over is the JS API's map"
    );
    calc.push_exact_point(0.005, 0.8);
    let c = canvas(480, 360);
    calc.draw_exact_map(c.clone(), false, 1.0).unwrap();
    assert!(distinct_colours(&c) > 5);
    let centre = calc.map_hover("exact", 240.0, 180.0).unwrap().unwrap();
    assert!(centre.starts_with("element at"), "{centre}");
    let view = json(&calc.view().unwrap());
    assert!(view["forces"]
        .as_array()
        .unwrap()
        .iter()
        .any(|row| row["key"] == "exact"));
    assert!(calc.exact_status(12.0).contains("iterations"));
    assert!(
        calc.set_exact_solution(&[]).is_err(),
        "a malformed solution is refused"
    );
    assert!(calc.set_exact_solution(&out[..out.len() - 1]).is_err());
    calc.clear_exact();
    assert!(calc.map_csv("exact").is_err(), "cleared");
}

/// The wheel and rail panel in the browser: a contact from the profiles
/// evaluates as the JS API does (the geometry looked up in the table, to
/// the bit), both canvases are drawn, the table fills, the read-outs
/// answer, and a change of the track makes a new table.
#[wasm_bindgen_test]
fn calculator_draws_the_wheel_and_rail_panel_from_its_table() {
    let mut calc = Calculator::new();
    let sweep = sweep_text("longitudinal", 0.01);
    let mut case = calc
        .set_contact_mode(&calc.preset_case(0).unwrap(), "profiles")
        .unwrap();
    case = calc
        .set_input(&case, "contact.profiles.lateral_shift", "3.1")
        .unwrap();
    let report = calc.update(&case, &sweep).unwrap();
    assert_eq!(report, evaluate(&case).unwrap());
    let z = canvas(960, 480);
    calc.draw_wheel_rail(z.clone(), false, 1.0).unwrap();
    assert!(
        distinct_colours(&z) > 4,
        "the wheels on their rails are drawn"
    );
    let (g, o) = (canvas(960, 600), canvas(960, 600));
    calc.draw_geometry(g.clone(), o.clone(), false, 1.0)
        .unwrap();
    assert!(distinct_colours(&o) > 1, "the cursors are drawn");
    while !calc.fill_geometry() {}
    assert!(calc
        .geometry_status()
        .starts_with("Contact geometry and conicity: all"));
    calc.draw_geometry(g.clone(), o, false, 1.0).unwrap();
    assert!(distinct_colours(&g) > 6, "the charts are drawn");
    let text = calc.wheel_rail_hover("geometry", 240.0, 150.0).unwrap();
    assert!(text.starts_with("y = "), "{text}");
    let text = calc.wheel_rail_hover("profiles", 240.0, 240.0).unwrap();
    assert!(text.starts_with("left rail"), "{text}");
    assert_eq!(calc.wheel_rail_hover("profiles", 0.5, 0.5), None);
    let alts = json(&calc.wheel_rail_alts());
    assert_eq!(alts.as_array().unwrap().len(), 2);
    let csv = calc.wheel_rail_csv("conicity").unwrap();
    assert!(csv.starts_with("amplitude_mm,tan_gamma_e,tan_gamma_e_annex_c\n0.5,"));
    // Every slider position now evaluates from the table, as the JS API.
    for y in ["-6.5", "0", "6.5"] {
        let c = calc
            .set_input(&case, "contact.profiles.lateral_shift", y)
            .unwrap();
        assert_eq!(
            calc.update(&c, &sweep).unwrap(),
            evaluate(&c).unwrap(),
            "{y}"
        );
    }
    // Another gauge: another table, still the JS API's numbers.
    let c = calc.set_input(&case, "track.gauge", "1440").unwrap();
    assert_eq!(calc.update(&c, &sweep).unwrap(), evaluate(&c).unwrap());
    assert!(calc.geometry_status().starts_with("Computing"));
}

mod lane_pairs {
    include!("common/lane_pairs.rs");
}

/// The page's module marches FASTSIM's strips two per SIMD instruction:
/// the same bits as the strip-by-strip march (tests/common/lane_pairs.rs).
#[wasm_bindgen_test]
fn fastsim_lane_pairs_give_the_strip_march_to_the_bit() {
    lane_pairs::lane_pairs_give_the_strip_march_to_the_bit();
}
