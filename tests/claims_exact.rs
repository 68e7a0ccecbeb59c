//! The accuracy figures that README.md ("Physics and sources", exact
//! steady rolling) and the `exact` module docs state, each checked at the
//! stated tolerance. Computed through the JSON case
//! (`railcontact::case::parse_case(..)?.evaluate()`), the stable entry
//! point.

use railcontact::case::parse_case;
use serde_json::{json, Value};

const G: f64 = 8.2e10;

/// The `exact` section of the report for one case (the case's fields
/// spelled out: a struct for them would be one more type to adapt).
#[allow(clippy::too_many_arguments)]
fn exact(
    a: f64,
    b: f64,
    nu: f64,
    load: f64,
    mu: f64,
    creepage: [f64; 3],
    n: usize,
    tolerance: f64,
    scheme: &str,
) -> Value {
    let case = json!({
        "material": { "shear_modulus": G, "poisson_ratio": nu },
        "normal_load": load,
        "friction": mu,
        "contact": { "semi_axes": { "a": a, "b": b } },
        "creepage": { "longitudinal": creepage[0], "lateral": creepage[1], "spin": creepage[2] },
        "exact": { "n": n, "max_iterations": 5000, "tolerance": tolerance, "scheme": scheme },
    });
    let report = parse_case(&case.to_string()).unwrap().evaluate().unwrap();
    let v = serde_json::to_value(report).unwrap();
    let e = v["exact"].clone();
    assert_eq!(e["converged"], json!(true), "{e}");
    e
}

/// Kalker's linear coefficients from the exact solver: creepages 1e-7
/// (dimensionless spin c phi = 1e-7), no element slipping (asserted),
/// tolerance 1e-12 mu p0. Returns c11, c22, c23 from Fy(phi), c23 from
/// Mz(eta), c33.
fn coefficients(b_over_a: f64, nu: f64, n: usize, scheme: &str) -> [f64; 5] {
    let (a, b) = (0.006 / b_over_a.sqrt(), 0.006 * b_over_a.sqrt());
    let c = (a * b).sqrt();
    let e = 1e-7;
    let solve = |cr: [f64; 3]| {
        let r = exact(a, b, nu, 1e5, 0.3, cr, n, 1e-12, scheme);
        assert_eq!(
            r["slip_fraction"].as_f64().unwrap(),
            0.0,
            "linear theory: no slip"
        );
        r
    };
    let f = |r: &Value, k: &str| r[k].as_f64().unwrap();
    let gc2 = G * c * c;
    let rx = solve([e, 0.0, 0.0]);
    let ry = solve([0.0, e, 0.0]);
    let rs = solve([0.0, 0.0, e / c]);
    [
        -f(&rx, "fx") / (gc2 * e),
        -f(&ry, "fy") / (gc2 * e),
        -f(&rs, "fy") / (gc2 * e),
        f(&ry, "mz") / (gc2 * c * e),
        -f(&rs, "mz") / (gc2 * c * e),
    ]
}

/// Kalker 1990, Table E3 at nu = 1/4 for the row b/a (the library's
/// constants, checked against CONTACT's copy in tests/kalker_table_e3.rs;
/// c33 at nu = 1/4 has no second source).
fn table(b_over_a: f64) -> [f64; 5] {
    let k = railcontact::kalker::kalker_coefficients(b_over_a, 0.25).unwrap();
    [k.c11, k.c22, k.c23, k.c23, k.c33]
}

/// README: "c11, c22, c23, c33 within 1.6 % of Table E3 at n = 60 (b/a
/// 0.2, 0.3, 0.5, 1, 2, 5)", second-order scheme (the default); the
/// `exact` module docs give the signed errors. Measured worst: c33 at
/// b/a = 1, -1.51 %.
#[test]
fn second_order_coefficients_n60_within_1_6_percent_of_table_e3() {
    let mut worst: f64 = 0.0;
    for ba in [0.2, 0.3, 0.5, 1.0, 2.0, 5.0] {
        let m = coefficients(ba, 0.25, 60, "second_order");
        let t = table(ba);
        let err: Vec<f64> = (0..5).map(|i| 100.0 * (m[i] / t[i] - 1.0)).collect();
        println!("b/a {ba}: {m:.4?} vs {t:?}: {err:+.2?} %");
        for (i, e) in err.iter().enumerate() {
            assert!(e.abs() < 1.6, "b/a {ba} coefficient #{i}: {e:+.3} %");
            worst = worst.max(e.abs());
        }
    }
    println!("worst |error| {worst:.3} %");
}

/// README: "first order: c33 +1.6 % at b/a 1, +6.1 % at 0.5, +29 % at
/// 0.2" (n = 60, against Table E3): each figure to the half unit of its
/// last digit.
#[test]
fn first_order_c33_excess_n60_is_as_stated() {
    for (ba, claim, half_unit) in [(1.0, 1.6, 0.05), (0.5, 6.1, 0.05), (0.2, 29.0, 0.5)] {
        let (a, b) = (0.006 / f64::sqrt(ba), 0.006 * f64::sqrt(ba));
        let c = (a * b).sqrt();
        let e = 1e-7;
        let r = exact(
            a,
            b,
            0.25,
            1e5,
            0.3,
            [0.0, 0.0, e / c],
            60,
            1e-12,
            "first_order",
        );
        assert_eq!(r["slip_fraction"].as_f64().unwrap(), 0.0);
        let c33 = -r["mz"].as_f64().unwrap() / (G * c.powi(4) * e / c);
        let excess = 100.0 * (c33 / table(ba)[4] - 1.0);
        println!("first order b/a {ba}: c33 {c33:.4}, {excess:+.2} % (claim +{claim} %)");
        assert!(
            (excess - claim).abs() <= half_unit,
            "b/a {ba}: {excess:+.3} %"
        );
    }
}

/// README and `exact` docs: CONTACT's two published Hertzian results
/// (user guide: the `tractcurv` case FX = -247.0 N, the FASTSIM example
/// Fy/(mu Fn) = -0.61) reproduced on n = 40 to 0.11 % by the first-order
/// scheme (CONTACT's discretisation), and to 1.9 % / 0.22 % by the
/// second-order scheme. Measured: -246.73 N (0.109 %), -0.6097 (0.04 %);
/// second order -242.53 N (1.81 %), -0.6087 (0.22 %).
#[test]
fn contact_user_guide_results_to_the_stated_percent() {
    for (scheme, tol_fx, tol_fy) in [("first_order", 0.11, 0.11), ("second_order", 1.9, 0.22)] {
        let r = exact(
            6.3037e-3,
            12.607e-3,
            0.28,
            106_700.0,
            0.33,
            [1e-5, 0.0, 0.0],
            40,
            1e-9,
            scheme,
        );
        let fx = r["fx"].as_f64().unwrap();
        let dx = 100.0 * (fx / -247.0 - 1.0).abs();
        let r = exact(
            8e-3,
            4e-3,
            0.28,
            82_000.0,
            0.3,
            [0.0, -6.25e-4, 0.625],
            40,
            1e-9,
            scheme,
        );
        let fy = r["fy"].as_f64().unwrap() / (0.3 * 82_000.0);
        let dy = 100.0 * (fy / -0.61 - 1.0).abs();
        println!("{scheme}: FX {fx:.2} N ({dx:.3} %), Fy/(mu Fn) {fy:.5} ({dy:.3} %)");
        assert!(dx < tol_fx, "{scheme}: FX {fx} ({dx} %)");
        assert!(dy < tol_fy, "{scheme}: Fy/(mu Fn) {fy} ({dy} %)");
    }
}
