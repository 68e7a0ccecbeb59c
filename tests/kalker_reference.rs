//! Reference tests for Kalker's creepage coefficients (src/kalker.rs).
//!
//! References used:
//! - Kalker 1990, Table E3 as printed ([`TABLE_A_OVER_B`], [`TABLE_B_OVER_A`];
//!   c11, c22, c23 checked against CONTACT's `m_hertz.f90`, see the module
//!   docs): reproduced exactly.
//! - Kalker's slender-ellipse asymptotes, re-typed here independently of
//!   the library from CONTACT's `linrol` (c11, c22, c23) and from the strip
//!   theory limit (c33, a/b -> 0).
//! - Seed 003's closed forms, evaluated with scipy's adaptive quadrature
//!   (`scipy.integrate.quad`, epsrel 1e-14) of B, C, D and with the seed's
//!   unsimplified c33 formula; values pasted below, made by
//!   tests/data/kalker_reference.py.
//! - The library's Table method re-implemented in Python with
//!   `scipy.interpolate.CubicSpline(bc_type="natural")` (checks the
//!   implementation, not the physics); values pasted below, made by
//!   tests/data/kalker_reference.py (which checks them on every run).

use railcontact::kalker::{
    kalker_asymptote, kalker_coefficients, kalker_coefficients_with, KalkerCoefficients,
    KalkerMethod, TABLE_A_OVER_B, TABLE_B_OVER_A, TABLE_NU,
};
use std::f64::consts::PI;

fn arr(k: &KalkerCoefficients) -> [f64; 4] {
    [k.c11, k.c22, k.c23, k.c33]
}

fn table(b_over_a: f64, nu: f64) -> [f64; 4] {
    arr(&kalker_coefficients(b_over_a, nu).unwrap())
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// All 19 rows as (b/a, row), b/a increasing.
fn rows() -> Vec<(f64, &'static railcontact::kalker::TableRow)> {
    let mut v: Vec<_> = TABLE_B_OVER_A.iter().rev().map(|r| (r.g, r)).collect();
    v.extend(TABLE_A_OVER_B.iter().rev().skip(1).map(|r| (1.0 / r.g, r)));
    v
}

#[test]
fn every_printed_value_is_reproduced_exactly() {
    let mut n = 0;
    for block in [&TABLE_A_OVER_B, &TABLE_B_OVER_A] {
        for r in block.iter() {
            let b_over_a = if std::ptr::eq(block, &TABLE_A_OVER_B) {
                1.0 / r.g
            } else {
                r.g
            };
            for (j, &nu) in TABLE_NU.iter().enumerate() {
                let k = kalker_coefficients(b_over_a, nu).unwrap();
                assert_eq!(k.c11, r.c11[j], "c11 b/a={b_over_a} nu={nu}");
                assert_eq!(k.c22, r.c22[j], "c22 b/a={b_over_a} nu={nu}");
                assert_eq!(k.c23, r.c23[j], "c23 b/a={b_over_a} nu={nu}");
                assert_eq!(k.c33, r.c33[j], "c33 b/a={b_over_a} nu={nu}");
                n += 4;
            }
        }
    }
    assert_eq!(n, 240);
}

#[test]
fn table_method_matches_scipy_reimplementation() {
    // (b/a, nu, [c11, c22, c23, c33]) from the Python re-implementation
    // (natural CubicSpline of ln c in ln(b/a); quadratic in c (1 - nu);
    // asymptote x (1 + alpha u + beta u^2) outside 0.1..10).
    let refs: [(f64, f64, [f64; 4]); 10] = [
        (
            0.35,
            0.28,
            [
                6.004861829718e+00,
                5.977263826406e+00,
                3.754840067845e+00,
                6.875901620065e-01,
            ],
        ),
        (
            2.7,
            0.1,
            [
                3.013957244219e+00,
                2.786531409657e+00,
                7.250555883152e-01,
                2.257593893898e+00,
            ],
        ),
        (
            0.15,
            0.45,
            [
                1.000333903629e+01,
                1.142491904948e+01,
                1.059480168462e+01,
                3.471910759710e-01,
            ],
        ),
        (
            7.3,
            0.33,
            [
                3.698420492639e+00,
                2.567951034234e+00,
                5.843193600907e-01,
                6.682703268199e+00,
            ],
        ),
        (
            1.0,
            0.28,
            [
                4.223200000000e+00,
                3.704266666667e+00,
                1.487733333333e+00,
                1.187133333333e+00,
            ],
        ),
        (
            0.05,
            0.28,
            [
                1.865300057540e+01,
                2.151890259326e+01,
                3.441200187312e+01,
                4.717511393217e-01,
            ],
        ),
        (
            0.01,
            0.0,
            [
                5.961331844902e+01,
                5.961331844902e+01,
                2.091456206791e+02,
                7.840435656694e-01,
            ],
        ),
        (
            0.02,
            0.5,
            [
                3.855328226352e+01,
                5.635138314589e+01,
                1.394047281748e+02,
                1.447053202349e-01,
            ],
        ),
        (
            30.0,
            0.4,
            [
                4.093989422658e+00,
                2.468669062026e+00,
                4.734893981878e-01,
                3.049833984307e+01,
            ],
        ),
        (
            100.0,
            0.28,
            [
                3.423827124139e+00,
                2.466024893524e+00,
                2.428807318384e-01,
                8.549968357948e+01,
            ],
        ),
    ];
    for (b_over_a, nu, want) in refs {
        let got = table(b_over_a, nu);
        for k in 0..4 {
            // Printed to 13 digits; the numerical slope of the asymptote
            // (step 1e-5 vs scipy's 1e-6) limits agreement to ~1e-9.
            assert!(
                rel(got[k], want[k]) < 1e-8,
                "b/a={b_over_a} nu={nu} k={k}: {} vs {}",
                got[k],
                want[k]
            );
        }
    }
}

/// One-sided slopes d ln c / d ln(b/a) at b/a = x, second order in h.
fn one_sided_slopes(x: f64, nu: f64, h: f64) -> ([f64; 4], [f64; 4]) {
    let f = |s: f64| table(x * s.exp(), nu).map(f64::ln);
    let (f0, fp1, fp2, fm1, fm2) = (f(0.0), f(h), f(2.0 * h), f(-h), f(-2.0 * h));
    let right = std::array::from_fn(|k| (-3.0 * f0[k] + 4.0 * fp1[k] - fp2[k]) / (2.0 * h));
    let left = std::array::from_fn(|k| (3.0 * f0[k] - 4.0 * fm1[k] + fm2[k]) / (2.0 * h));
    (left, right)
}

#[test]
fn no_kink_across_the_circle_where_the_blocks_meet() {
    // The spline is C2 across b/a = 1, so left and right slopes agree to
    // the O(h^2) truncation error of the one-sided formulas.
    for &nu in &[0.0, 0.1, 0.25, 0.28, 0.4, 0.5] {
        let (l, r) = one_sided_slopes(1.0, nu, 1e-4);
        for k in 0..4 {
            assert!(
                (l[k] - r[k]).abs() < 1e-6,
                "nu={nu} k={k}: {} vs {}",
                l[k],
                r[k]
            );
        }
    }
}

#[test]
fn value_and_slope_continuous_at_the_table_edges() {
    for &edge in &[0.1, 10.0] {
        for &nu in &[0.0, 0.1, 0.25, 0.28, 0.4, 0.5] {
            let at = table(edge, nu);
            let below = table(edge * (1.0 - 1e-12), nu);
            let above = table(edge * (1.0 + 1e-12), nu);
            for k in 0..4 {
                assert!(rel(below[k], at[k]) < 1e-9 && rel(above[k], at[k]) < 1e-9);
            }
            // Slopes: the second derivative jumps at the edge, so the
            // one-sided formulas differ by O(h^2) only.
            let (l, r) = one_sided_slopes(edge, nu, 1e-4);
            for k in 0..4 {
                assert!(
                    (l[k] - r[k]).abs() < 1e-5,
                    "edge={edge} nu={nu} k={k}: {} vs {}",
                    l[k],
                    r[k]
                );
            }
        }
    }
}

#[test]
fn slender_limits_are_approached() {
    // Kalker's asymptotes, typed here from CONTACT's linrol (c11, c22,
    // c23) and the strip-theory limit (c33, a/b -> 0).
    let long_rolling = |g: f64, nu: f64| {
        let l = (16.0 / (g * g)).ln();
        let d22 = (1.0 - nu) * l + 2.0 * nu;
        [
            2.0 * PI / ((l - 2.0 * nu) * g) * (1.0 + (3.0 - 4f64.ln()) / (l - 2.0 * nu)),
            2.0 * PI / (d22 * g) * (1.0 + (1.0 - nu) * (3.0 - 4f64.ln()) / d22),
            2.0 * PI / 3.0 / g.powf(1.5) / ((1.0 - nu) * l - 2.0 + 4.0 * nu),
        ]
    };
    let long_lateral = |g: f64, nu: f64| {
        [
            PI * PI / 4.0 / (1.0 - nu),
            PI * PI / 4.0,
            PI * g.sqrt() / 3.0 / (1.0 - nu) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
            PI * PI / (16.0 * (1.0 - nu) * g),
        ]
    };
    for &nu in &[0.0, 0.25, 0.28, 0.5] {
        let t = table(0.01, nu);
        let a = long_rolling(0.01, nu);
        let lib = arr(&kalker_asymptote(0.01, nu).unwrap());
        for k in 0..3 {
            assert!(rel(lib[k], a[k]) < 1e-13);
            // Measured: the correction 1 + alpha u + beta u^2 at u = 0.1
            // is within 0.5% of 1 for c11..c23.
            assert!(rel(t[k], a[k]) < 0.005, "b/a=0.01 nu={nu} k={k}");
        }
        // c33 (b/a -> 0): its correction is larger (up to 3% at u = 0.1).
        assert!(rel(t[3], lib[3]) < 0.035, "c33 b/a=0.01 nu={nu}");
        let t = table(100.0, nu);
        let a = long_lateral(0.01, nu);
        let lib = arr(&kalker_asymptote(100.0, nu).unwrap());
        for k in 0..4 {
            assert!(rel(lib[k], a[k]) < 1e-13);
            assert!(rel(t[k], a[k]) < 0.006, "b/a=100 nu={nu} k={k}");
        }
    }
}

#[test]
fn beyond_the_table_the_asymptote_is_corrected_by_at_most_9_percent() {
    // Documented on kalker_coefficients: 0.91 <= table / asymptote <= 1.08
    // for g = min(b/a, a/b) < 0.1, and at g = 0.1 the asymptote is within
    // 4.6% (c11, c22) and 7.2% (c23, c33) of the table.
    for i in 0..=200 {
        let g = 0.01 * 10f64.powf(i as f64 / 200.0);
        for x in [g, 1.0 / g] {
            for j in 0..=20 {
                let nu = 0.025 * j as f64;
                let t = table(x, nu);
                let a = arr(&kalker_asymptote(x, nu).unwrap());
                for k in 0..4 {
                    let r = t[k] / a[k];
                    assert!((0.91..=1.08).contains(&r), "b/a={x} nu={nu} k={k}: {r}");
                    if i == 200 {
                        let bound = if k < 2 { 0.046 } else { 0.072 };
                        assert!((r - 1.0).abs() <= bound, "b/a={x} nu={nu} k={k}: {r}");
                    }
                }
            }
        }
    }
}

fn sweep() -> impl Iterator<Item = (f64, f64)> {
    (0..=400).flat_map(|i| {
        let b_over_a = 0.01 * 10f64.powf(4.0 * i as f64 / 400.0);
        (0..=20).map(move |j| (b_over_a.min(100.0), 0.025 * j as f64))
    })
}

#[test]
fn dense_sweep_is_finite_and_positive_for_every_method() {
    for (b_over_a, nu) in sweep() {
        for method in [KalkerMethod::Table, KalkerMethod::ClosedForm] {
            let k = arr(&kalker_coefficients_with(b_over_a, nu, method).unwrap());
            assert!(
                k.iter().all(|c| c.is_finite() && *c > 0.0),
                "{method:?} b/a={b_over_a} nu={nu}: {k:?}"
            );
        }
        if (1.0 / 25.0..=25.0).contains(&b_over_a) {
            let k = kalker_coefficients_with(b_over_a, nu, KalkerMethod::HandbookFit).unwrap();
            assert!(arr(&k).iter().all(|c| c.is_finite() && *c > 0.0));
        }
    }
}

/// Largest relative amount by which `c` moves against the expected trend
/// (`falling` or rising with b/a) over the b/a grid `xs`, at `nu`.
fn trend_violation(k: usize, nu: f64, falling: bool, xs: &[f64]) -> f64 {
    let mut extreme = f64::NAN;
    let mut worst = 0.0f64;
    for &x in xs {
        let c = table(x, nu)[k];
        let f = if falling { c } else { -c };
        if extreme.is_nan() || f < extreme {
            extreme = f;
        }
        worst = worst.max((f - extreme) / c);
    }
    worst
}

#[test]
fn trends_of_the_table_hold_inside_it() {
    // The table: c22 and c23 fall and c33 rises with b/a in every column;
    // c11 falls for nu = 0 and 1/4, while for nu = 1/2 it has a minimum
    // (4.80 at a/b = 0.3, then 4.81, 4.85 towards a/b = 0.1).
    let xs: Vec<f64> = (0..=400)
        .map(|i| 0.1 * 100f64.powf(i as f64 / 400.0))
        .collect();
    for j in 0..=20 {
        let nu = 0.025 * j as f64;
        for (k, falling) in [(1, true), (2, true), (3, false)] {
            assert_eq!(trend_violation(k, nu, falling, &xs), 0.0, "k={k} nu={nu}");
        }
        if nu <= 0.25 {
            assert_eq!(trend_violation(0, nu, true, &xs), 0.0, "c11 nu={nu}");
        }
    }
    let c11_half: Vec<f64> = [2.0, 3.0, 4.0, 6.0, 10.0]
        .iter()
        .map(|&x| table(x, 0.5)[0])
        .collect();
    assert!(c11_half[2] < c11_half[0] && c11_half[2] < c11_half[4]);
}

#[test]
fn trends_beyond_the_table_hold_to_the_documented_extent() {
    // Documented on kalker_coefficients: c23 keeps falling; c22 and c11
    // (nu <= 1/4) move against the trend by < 0.01% / 0.07% where they
    // settle onto their constant a/b -> 0 limits; c33 below b/a = 0.06
    // dips by up to 4.1% (nu near 1/4), where the table's c33 and the
    // unverified b/a -> 0 limit disagree.
    let xs: Vec<f64> = (0..=2000)
        .map(|i| 0.01 * 1e4f64.powf(i as f64 / 2000.0))
        .collect();
    let mut worst = [0.0f64; 4];
    for j in 0..=20 {
        let nu = 0.025 * j as f64;
        for (k, falling) in [(1, true), (2, true), (3, false)] {
            worst[k] = worst[k].max(trend_violation(k, nu, falling, &xs));
        }
        if nu <= 0.25 {
            worst[0] = worst[0].max(trend_violation(0, nu, true, &xs));
        }
    }
    println!("trend violations over 0.01..100: {worst:?}");
    assert!(worst[0] < 7e-4 && worst[1] < 1e-4 && worst[2] == 0.0 && worst[3] < 0.0415);
}

#[test]
fn handbook_fit_error_is_within_its_documented_figures() {
    // Documented (KalkerMethod::HandbookFit): vs the Table at nu = 0.28,
    // max |rel. error| 1.6/3.6/4.4% on 0.1..10, 7.7/10.3/20.9% on 1/25..25
    // (bounds: the stated figure plus half a unit of its last digit).
    let ranges: [(f64, f64, [f64; 3]); 2] = [
        (0.1, 10.0, [0.0165, 0.0365, 0.0445]),
        (0.04, 25.0, [0.0775, 0.1035, 0.2095]),
    ];
    for (lo, hi, bound) in ranges {
        let mut worst = [0.0f64; 3];
        for i in 0..=800 {
            let x = lo * (hi / lo).powf(i as f64 / 800.0);
            let x = x.clamp(lo, hi);
            let f = arr(&kalker_coefficients_with(x, 0.28, KalkerMethod::HandbookFit).unwrap());
            let t = table(x, 0.28);
            for k in 0..3 {
                worst[k] = worst[k].max(rel(f[k], t[k]));
            }
            assert_eq!(f[3], t[3], "c33 of the fit is the table's");
        }
        println!("Handbook fit vs table, nu = 0.28, b/a in [{lo}, {hi}]: {worst:?}");
        for k in 0..3 {
            assert!(worst[k] <= bound[k], "k={k}: {}", worst[k]);
        }
    }
}

#[test]
fn handbook_fit_is_closest_to_the_table_near_nu_028() {
    let rms = |nu: f64| {
        let mut s = 0.0;
        for i in 0..=200 {
            let x = 0.1 * 100f64.powf(i as f64 / 200.0);
            let f = kalker_coefficients_with(x.min(10.0), nu, KalkerMethod::HandbookFit).unwrap();
            let t = table(x.min(10.0), nu);
            s += (f.c11 / t[0] - 1.0).powi(2);
        }
        s
    };
    let best = (0..=30)
        .map(|i| 0.20 + 0.005 * i as f64)
        .min_by(|&a, &b| rms(a).total_cmp(&rms(b)))
        .unwrap();
    assert!((best - 0.28).abs() <= 0.01, "best nu for c11 = {best}");
}

#[test]
fn handbook_fit_refuses_b_over_a_outside_1_25_to_25() {
    for x in [0.03, 0.0399, 25.01, 50.0] {
        let e = kalker_coefficients_with(x, 0.28, KalkerMethod::HandbookFit).unwrap_err();
        assert_eq!(e.field(), "contact.shape.b_over_a");
        assert!(e.to_string().contains("Handbook"), "{e}");
    }
    assert!(kalker_coefficients_with(0.04, 0.28, KalkerMethod::HandbookFit).is_ok());
    assert!(kalker_coefficients_with(25.0, 0.28, KalkerMethod::HandbookFit).is_ok());
}

#[test]
fn closed_form_matches_quadrature_of_seed_003() {
    // scipy quad of B, C, D (e = a/b) and seed 003's c33 with its L(e)
    // (for nu = 0, where that formula is 0/0, its limit pi^2/(16 e)).
    let refs: [(f64, f64, [f64; 4]); 8] = [
        (
            0.1,
            0.0,
            [
                1.160667961243e+01,
                1.160667961243e+01,
                1.223451454904e+01,
                6.168502750681e-02,
            ],
        ),
        (
            0.5,
            0.25,
            [
                5.888482548867e+00,
                5.516197609937e+00,
                2.600360490901e+00,
                4.112335167121e-01,
            ],
        ),
        (
            1.0,
            0.28,
            [
                5.063291139241e+00,
                4.301075268817e+00,
                1.433691756272e+00,
                8.567364931501e-01,
            ],
        ),
        (
            1.0,
            0.5,
            [
                6.400000000000e+00,
                4.571428571429e+00,
                1.523809523810e+00,
                1.233700550136e+00,
            ],
        ),
        (
            3.0,
            0.3,
            [
                4.617450957212e+00,
                3.443508714185e+00,
                6.627035610305e-01,
                2.643644036006e+00,
            ],
        ),
        (
            10.0,
            0.5,
            [
                6.243986842466e+00,
                3.204886742243e+00,
                3.378247249455e-01,
                1.233700550136e+01,
            ],
        ),
        (
            100.0,
            0.25,
            [
                4.189173588334e+00,
                3.142612148107e+00,
                1.047537382702e-01,
                8.224670334241e+01,
            ],
        ),
        (
            0.01,
            0.5,
            [
                6.993554390307e+01,
                1.048737430416e+02,
                3.495791434721e+02,
                1.233700550136e-02,
            ],
        ),
    ];
    for (b_over_a, nu, want) in refs {
        let got = arr(&kalker_coefficients_with(b_over_a, nu, KalkerMethod::ClosedForm).unwrap());
        for k in 0..4 {
            assert!(rel(got[k], want[k]) < 1e-10, "b/a={b_over_a} nu={nu} k={k}");
        }
    }
}

#[test]
fn closed_form_error_is_within_its_documented_figures() {
    // Documented (KalkerMethod::ClosedForm): max |rel. error| over the 19
    // rows, per nu = 0, 1/4, 1/2 and coefficient (bounds: the stated
    // figure plus half a unit of its last digit).
    let bound: [[f64; 4]; 3] = [
        [0.2665, 0.2665, 0.0035, 0.9225],
        [0.2725, 0.2665, 0.2895, 0.8445],
        [0.2895, 0.2675, 0.5385, 0.4595],
    ];
    for (j, &nu) in TABLE_NU.iter().enumerate() {
        let mut worst = [0.0f64; 4];
        for (b_over_a, r) in rows() {
            let got =
                arr(&kalker_coefficients_with(b_over_a, nu, KalkerMethod::ClosedForm).unwrap());
            let want = [r.c11[j], r.c22[j], r.c23[j], r.c33[j]];
            for k in 0..4 {
                worst[k] = worst[k].max(rel(got[k], want[k]));
            }
        }
        println!("closed form vs table, nu = {nu}: {worst:?}");
        for k in 0..4 {
            assert!(worst[k] <= bound[j][k], "nu={nu} k={k}: {}", worst[k]);
        }
    }
}

#[test]
fn bad_input_is_an_error_naming_the_field() {
    for method in [
        KalkerMethod::Table,
        KalkerMethod::HandbookFit,
        KalkerMethod::ClosedForm,
    ] {
        for x in [f64::NAN, 0.0, -1.0, 1000.0, f64::INFINITY, 0.0099, 100.01] {
            let e = kalker_coefficients_with(x, 0.28, method).unwrap_err();
            assert_eq!(e.field(), "contact.shape.b_over_a", "{method:?} {x}");
            assert!(e.to_string().contains("b/a"), "{e}");
        }
        for nu in [-0.1, 0.6, f64::NAN, 0.5000001] {
            let e = kalker_coefficients_with(1.0, nu, method).unwrap_err();
            assert_eq!(e.field(), "material.poisson_ratio", "{method:?} {nu}");
        }
    }
    assert_eq!(
        kalker_asymptote(f64::NAN, 0.2).unwrap_err().field(),
        "contact.shape.b_over_a"
    );
}

#[test]
fn range_ends_are_accepted() {
    for x in [0.01, 100.0] {
        for nu in [0.0, 0.5] {
            assert!(kalker_coefficients(x, nu).is_ok());
        }
    }
}

#[test]
fn method_names_in_json_are_snake_case() {
    let names = [
        (KalkerMethod::Table, "\"table\""),
        (KalkerMethod::HandbookFit, "\"handbook_fit\""),
        (KalkerMethod::ClosedForm, "\"closed_form\""),
    ];
    for (m, s) in names {
        assert_eq!(serde_json::to_string(&m).unwrap(), s);
        assert_eq!(serde_json::from_str::<KalkerMethod>(s).unwrap(), m);
    }
    assert_eq!(KalkerMethod::default(), KalkerMethod::Table);
}

#[test]
fn the_older_contact_typo_for_c23_is_not_copied() {
    // CONTACT's usetab_table.f90 has 1.15 here, its m_hertz.f90 1.25; the
    // neighbouring rows (1.14 at a/b = 0.7, 1.36 at 0.9) confirm 1.25.
    assert_eq!(kalker_coefficients(1.0 / 0.8, 0.25).unwrap().c23, 1.25);
    // The Handbook OCR's 2.65 and 4.05 are not copied either (CONTACT:
    // 2.66, 4.06; c11 = c22 at nu = 0).
    assert_eq!(kalker_coefficients(5.0, 0.5).unwrap().c22, 2.66);
    assert_eq!(kalker_coefficients(0.6, 0.0).unwrap().c11, 4.06);
}

#[test]
fn handbook_fit_does_not_depend_on_nu_except_c33() {
    let a = kalker_coefficients_with(0.7, 0.0, KalkerMethod::HandbookFit).unwrap();
    let b = kalker_coefficients_with(0.7, 0.5, KalkerMethod::HandbookFit).unwrap();
    assert_eq!((a.c11, a.c22, a.c23), (b.c11, b.c22, b.c23));
    assert_eq!(a.c33, table(0.7, 0.0)[3]);
    assert_eq!(b.c33, table(0.7, 0.5)[3]);
}
