//! Reference tests of the Hertz normal problem (src/hertz.rs).

// The reference values are pasted as mpmath printed them (17-20 digits).
#![allow(clippy::excessive_precision)]

use railcontact::hertz::{
    hertz_ellipse_from_curvatures, hertz_ellipse_from_radii, hertz_ellipse_from_shape,
    ContactEllipse, ContactRadii,
};
use railcontact::material::Material;
use std::f64::consts::PI;

/// E = 2.1e11 Pa, nu = 0.28, as in tests/data/hertz_reference.py.
fn steel() -> Material {
    Material::from_youngs(2.1e11, 0.28).unwrap()
}

/// (A [1/m], B [1/m], a [m], b [m], p0 [Pa], approach [m]) for N = 1e5 N,
/// E = 2.1e11 Pa, nu = 0.28, A = 5 sqrt(r), B = 5/sqrt(r) and swapped, for
/// r = A/B in {1e-3, 2e-3, 1e-2, 0.1, 0.3, 0.5, 0.9, 0.99, 1}.
///
/// Produced independently with Python mpmath at 30 digits by
/// tests/data/hertz_reference.py: Johnson 1985 sec. 4.2's equations
/// B/A = ((a/b)^2 E(e) - K(e)) / (K(e) - E(e)),
/// A = p0/E* b/(e^2 a^2) (K - E), delta = p0/E* b K, solved for m = e^2
/// with mpmath.findroot on a bracket, using mpmath.ellipk / ellipe (it
/// shares no code with the Rust solver, which works with D = (K - E)/m in
/// the variable ln(b/a)). Values printed to 20 digits.
const REFERENCE: [(f64, f64, f64, f64, f64, f64); 17] = [
    (
        0.1581138830084189666,
        158.1138830084189666,
        0.02302357674476401753,
        0.00033921817084290598562,
        6113493933.4853502539,
        0.00010200781254573537541,
    ),
    (
        158.1138830084189666,
        0.1581138830084189666,
        0.00033921817084290598562,
        0.02302357674476401753,
        6113493933.4853502539,
        0.00010200781254573537541,
    ),
    (
        0.22360679774997896964,
        111.80339887498948482,
        0.01991555447391776073,
        0.00043364289666421789448,
        5528620087.5385996833,
        0.0001097132099413777015,
    ),
    (
        111.80339887498948482,
        0.22360679774997896964,
        0.00043364289666421789448,
        0.01991555447391776073,
        5528620087.5385996833,
        0.0001097132099413777015,
    ),
    (
        0.5,
        50.0,
        0.014028262393853003304,
        0.00077133023277361362704,
        4412626325.1590924734,
        0.00012814358929492504647,
    ),
    (
        50.0,
        0.5,
        0.00077133023277361362704,
        0.014028262393853003304,
        4412626325.1590924734,
        0.00012814358929492504647,
    ),
    (
        1.581138830084189666,
        15.81138830084189666,
        0.0080260690823945872533,
        0.0017837899949991581625,
        3334991790.3238113081,
        0.00015216382417987453107,
    ),
    (
        15.81138830084189666,
        1.581138830084189666,
        0.0017837899949991581625,
        0.0080260690823945872533,
        3334991790.3238113081,
        0.00015216382417987453107,
    ),
    (
        2.7386127875258305673,
        9.1287092917527685576,
        0.0059008233030679117401,
        0.0026578748678172110544,
        3044347652.4615025754,
        0.00015984564876185504769,
    ),
    (
        9.1287092917527685576,
        2.7386127875258305673,
        0.0026578748678172110544,
        0.0059008233030679117401,
        3044347652.4615025754,
        0.00015984564876185504769,
    ),
    (
        3.535533905932737622,
        7.071067811865475244,
        0.0050512911419188516739,
        0.0031853224807558650027,
        2967464819.6819619857,
        0.00016195609359161360218,
    ),
    (
        7.071067811865475244,
        3.535533905932737622,
        0.0031853224807558650027,
        0.0050512911419188516739,
        2967464819.6819619857,
        0.00016195609359161360218,
    ),
    (
        4.743416490252568998,
        5.2704627669472988867,
        0.0041814115898365524898,
        0.0038977994677390496242,
        2929536920.563515862,
        0.00016300815746161416662,
    ),
    (
        5.2704627669472988867,
        4.743416490252568998,
        0.0038977994677390496242,
        0.0041814115898365524898,
        2929536920.563515862,
        0.00016300815746161416662,
    ),
    (
        4.9749371855330997737,
        5.0251890762960603774,
        0.0040512819460581877264,
        0.0040242281968780175417,
        2928642213.2273318052,
        0.0001630330591272783646,
    ),
    (
        5.0251890762960603774,
        4.9749371855330997737,
        0.0040242281968780175417,
        0.0040512819460581877264,
        2928642213.2273318052,
        0.0001630330591272783646,
    ),
    (
        5.0,
        5.0,
        0.0040377380777759380881,
        0.0040377380777759380881,
        2928633996.0409231948,
        0.00016303328784721727457,
    ),
];

fn rel(x: f64, r: f64) -> f64 {
    ((x - r) / r).abs()
}

#[test]
fn semi_axes_and_pressure_match_mpmath_over_the_whole_ratio_range() {
    // Claim (README, src/hertz.rs): a, b, p0 within 1e-15 relative of the
    // 30-digit mpmath solution (tests/data/hertz_reference.py); the
    // approach too. Measured worst 5.0e-16 (printed with --nocapture).
    let m = steel();
    let mut worst = 0.0f64;
    for &(ca, cb, a, b, p0, delta) in &REFERENCE {
        let s = hertz_ellipse_from_curvatures(ca, cb, 1e5, &m).unwrap();
        let errs = [
            rel(s.ellipse.a, a),
            rel(s.ellipse.b, b),
            rel(s.max_pressure, p0),
            rel(s.approach, delta),
        ];
        for e in errs {
            assert!(e < 1e-15, "A = {ca}, B = {cb}: errors {errs:?}");
            worst = worst.max(e);
        }
        assert!((s.mean_pressure - 2.0 / 3.0 * s.max_pressure).abs() < 1e-12 * p0);
        assert_eq!((s.curvature_a, s.curvature_b), (ca, cb));
    }
    println!("worst relative error against mpmath: {worst:e}");
}

#[test]
fn ratio_range_ends_in_both_orientations_are_accepted() {
    let m = steel();
    for (ca, cb) in [(1e-3, 1.0), (1.0, 1e-3), (10.0, 1e4), (1e4, 10.0)] {
        let s = hertz_ellipse_from_curvatures(ca, cb, 1e5, &m).unwrap();
        assert!(s.ellipse.a.is_finite() && s.ellipse.b.is_finite());
        assert_eq!(s.ellipse.a > s.ellipse.b, ca < cb);
    }
}

#[test]
fn circle_matches_the_closed_form() {
    // Johnson 1985 eq. 4.22-4.23: a = (3 N R / (4 E*))^(1/3), R = 1/(2A),
    // p0 = 3N/(2 pi a^2), delta = a^2 / R.
    let m = steel();
    let estar = m.contact_modulus();
    for &(curv, n) in &[(1e-3, 1e7), (0.5, 1e3), (5.0, 1e5), (1e4, 1.0)] {
        let s = hertz_ellipse_from_curvatures(curv, curv, n, &m).unwrap();
        let r = 1.0 / (2.0 * curv);
        let a = (3.0 * n * r / (4.0 * estar)).cbrt();
        assert!(rel(s.ellipse.a, a) < 1e-14 && s.ellipse.a == s.ellipse.b);
        assert!(rel(s.max_pressure, 3.0 * n / (2.0 * PI * a * a)) < 1e-14);
        assert!(rel(s.approach, a * a / r) < 1e-14);
    }
}

#[test]
fn near_circle_is_continuous() {
    // A/B = 1 +- 1e-9 must give a, b within ~1e-9 of the circle.
    let m = steel();
    let c = hertz_ellipse_from_curvatures(5.0, 5.0, 1e5, &m).unwrap();
    for f in [1.0 + 1e-9, 1.0 - 1e-9, 1.0 + 1e-15] {
        let s = hertz_ellipse_from_curvatures(5.0 * f, 5.0, 1e5, &m).unwrap();
        assert!(rel(s.ellipse.a, c.ellipse.a) < 2e-9 && rel(s.ellipse.b, c.ellipse.b) < 2e-9);
    }
}

#[test]
fn swapping_curvatures_swaps_the_semi_axes() {
    let m = steel();
    for r in [1e-3, 3e-3, 0.02, 0.25, 0.7, 0.999] {
        let s = hertz_ellipse_from_curvatures(r * 4.0, 4.0, 5e4, &m).unwrap();
        let t = hertz_ellipse_from_curvatures(4.0, r * 4.0, 5e4, &m).unwrap();
        assert_eq!(s.ellipse.a, t.ellipse.b);
        assert_eq!(s.ellipse.b, t.ellipse.a);
        assert_eq!(s.approach, t.approach);
    }
}

#[test]
fn semi_axes_scale_with_the_cube_root_of_the_load() {
    // Handbook (seed 000) eq. 4.20: a = a1 N^(1/3), b = b1 N^(1/3); seed 001
    // eq. 26. p0 then scales as N^(1/3) and delta as N^(2/3).
    let m = steel();
    let s1 = hertz_ellipse_from_curvatures(1.2, 3.3, 1.0, &m).unwrap();
    for n in [1e-3, 7.0, 1e4, 8.5e4, 1e7] {
        let s = hertz_ellipse_from_curvatures(1.2, 3.3, n, &m).unwrap();
        let k = f64::cbrt(n);
        assert!(rel(s.ellipse.a, s1.ellipse.a * k) < 1e-14);
        assert!(rel(s.ellipse.b, s1.ellipse.b * k) < 1e-14);
        assert!(rel(s.max_pressure, s1.max_pressure * k) < 1e-14);
        assert!(rel(s.approach, s1.approach * k * k) < 1e-14);
        let e = s1.ellipse.scaled_to_load(1.0, n).unwrap();
        assert!(rel(e.a, s.ellipse.a) < 1e-14 && rel(e.b, s.ellipse.b) < 1e-14);
    }
}

#[test]
fn shape_inverse_round_trips_with_the_forward_solve() {
    // Claim: 1e-9 relative (brief); measured ~1e-15.
    let m = steel();
    let mut q = 0.01f64;
    while q <= 100.0 {
        let s = hertz_ellipse_from_shape(q, 6.0, 1e5, &m).unwrap();
        assert!(rel(s.ellipse.b_over_a(), q) < 1e-14, "b/a = {q}");
        assert!(rel(s.curvature_a + s.curvature_b, 6.0) < 1e-14);
        let ratio = s.curvature_a / s.curvature_b;
        if (1e-3..=1e3).contains(&ratio) {
            let f = hertz_ellipse_from_curvatures(s.curvature_a, s.curvature_b, 1e5, &m).unwrap();
            assert!(rel(f.ellipse.a, s.ellipse.a) < 1e-9, "b/a = {q}");
            assert!(rel(f.ellipse.b, s.ellipse.b) < 1e-9, "b/a = {q}");
            assert!(rel(f.approach, s.approach) < 1e-9, "b/a = {q}");
        }
        q *= 1.1;
    }
    // And the reverse: forward solution -> shape -> same ellipse.
    for &(ca, cb, ..) in &REFERENCE {
        let f = hertz_ellipse_from_curvatures(ca, cb, 1e5, &m).unwrap();
        let q = f.ellipse.b_over_a();
        if (0.01..=100.0).contains(&q) {
            let s = hertz_ellipse_from_shape(q, ca + cb, 1e5, &m).unwrap();
            assert!(rel(s.curvature_a, ca) < 1e-9 && rel(s.curvature_b, cb) < 1e-9);
            assert!(rel(s.ellipse.a, f.ellipse.a) < 1e-9);
        }
    }
}

#[test]
fn shape_inverse_range_ends_and_bad_values() {
    let m = steel();
    for q in [0.01, 1.0, 100.0] {
        let s = hertz_ellipse_from_shape(q, 2e-3, 1e3, &m).unwrap();
        assert!(s.max_pressure.is_finite() && s.ellipse.a <= 1.0);
        let s = hertz_ellipse_from_shape(q, 2e4, 1.0, &m).unwrap();
        assert!(s.ellipse.a >= 1e-6 && s.ellipse.b >= 1e-6);
        // A flat, heavily loaded contact would exceed 1 m: an error, not a
        // silently huge ellipse.
        if q != 1.0 {
            let e = hertz_ellipse_from_shape(q, 2e-3, 1e7, &m).unwrap_err();
            assert_eq!(e.field(), "normal_load");
        }
    }
    for q in [0.0, 0.0099, 100.1, f64::NAN, f64::INFINITY] {
        assert_eq!(
            hertz_ellipse_from_shape(q, 6.0, 1e5, &m)
                .unwrap_err()
                .field(),
            "contact.shape.b_over_a"
        );
    }
    for s in [0.0, -1.0, 1e-3, 3e4, f64::NAN] {
        assert_eq!(
            hertz_ellipse_from_shape(1.0, s, 1e5, &m)
                .unwrap_err()
                .field(),
            "contact.shape.curvature_sum"
        );
    }
}

#[test]
fn railway_wheel_on_rail_is_in_the_published_stress_range() {
    // Seed 001 (Xia, Cole, Wolfs) Table 1: loaded wagon on tangent track,
    // maximal normal stress 1000..1135 MPa (dynamic, ASLW3/AS60 profiles,
    // wheel radius 0.425 m). A plausibility range only: the profile radii
    // are not given in the paper; here a 0.425 m wheel with a conical tread
    // on a 0.3 m rail crown at a static loaded wheel load of about 100 kN
    // (66.1 Mg car body + bogies, 8 wheels).
    let m = Material::STEEL;
    let r = ContactRadii {
        wheel_rolling: Some(0.425),
        rail_transverse: Some(0.3),
        ..Default::default()
    };
    let wheel_load = (66.1e3 + 2.0 * 0.465e3 + 4.0 * 0.447e3 + 4.0 * 1.12e3) * 9.81 / 8.0;
    let s = hertz_ellipse_from_radii(&r, wheel_load, &m).unwrap();
    println!(
        "p0 = {} MPa, a = {} mm, b = {} mm",
        s.max_pressure / 1e6,
        s.ellipse.a * 1e3,
        s.ellipse.b * 1e3
    );
    assert!(s.max_pressure > 0.9e9 && s.max_pressure < 1.4e9);
    // The contact is long in the rolling direction (A = 1.18 < B = 1.67).
    assert!(s.ellipse.a > s.ellipse.b);
}

#[test]
fn radii_give_the_documented_curvatures_and_name_bad_fields() {
    let m = steel();
    let r = ContactRadii {
        wheel_rolling: Some(0.46),
        wheel_transverse: Some(-0.5),
        rail_transverse: Some(0.3),
        rail_longitudinal: None,
    };
    let s = hertz_ellipse_from_radii(&r, 1e5, &m).unwrap();
    assert!(rel(s.curvature_a, 0.5 / 0.46) < 1e-15);
    assert!(rel(s.curvature_b, 0.5 * (1.0 / 0.3 - 1.0 / 0.5)) < 1e-15);
    let f = hertz_ellipse_from_curvatures(s.curvature_a, s.curvature_b, 1e5, &m).unwrap();
    assert_eq!(f.ellipse, s.ellipse);

    // A concave wheel profile sharper than the rail crown: B < 0.
    let bad = ContactRadii {
        wheel_transverse: Some(-0.2),
        ..r
    };
    assert_eq!(
        hertz_ellipse_from_radii(&bad, 1e5, &m).unwrap_err().field(),
        "contact.radii.wheel_transverse"
    );
    // Both rolling-plane radii flat: A = 0.
    let flat = ContactRadii {
        wheel_rolling: None,
        ..r
    };
    assert_eq!(
        hertz_ellipse_from_radii(&flat, 1e5, &m)
            .unwrap_err()
            .field(),
        "contact.radii.wheel_rolling"
    );
    // Out-of-range radii.
    for (v, field) in [
        (1e-4, "contact.radii.rail_transverse"),
        (2e4, "contact.radii.rail_transverse"),
        (f64::NAN, "contact.radii.rail_transverse"),
    ] {
        let bad = ContactRadii {
            rail_transverse: Some(v),
            ..r
        };
        assert_eq!(
            hertz_ellipse_from_radii(&bad, 1e5, &m).unwrap_err().field(),
            field
        );
    }
    let bad = ContactRadii {
        rail_longitudinal: Some(0.0),
        ..r
    };
    assert_eq!(
        hertz_ellipse_from_radii(&bad, 1e5, &m).unwrap_err().field(),
        "contact.radii.rail_longitudinal"
    );
}

#[test]
fn bad_curvatures_and_loads_are_named() {
    let m = steel();
    let f = |a: f64, b: f64, n: f64| {
        hertz_ellipse_from_curvatures(a, b, n, &m)
            .unwrap_err()
            .field()
            .to_string()
    };
    assert_eq!(f(0.0, 1.0, 1e5), "contact.curvatures.a");
    assert_eq!(f(f64::NAN, 1.0, 1e5), "contact.curvatures.a");
    assert_eq!(f(1.0, 2e4, 1e5), "contact.curvatures.b");
    assert_eq!(f(1.0, -1.0, 1e5), "contact.curvatures.b");
    assert_eq!(f(1e-3, 1.1, 1e5), "contact.curvatures.a"); // A/B < 1e-3
    assert_eq!(f(1.1, 1e-3, 1e5), "contact.curvatures.b"); // A/B > 1e3
    assert_eq!(f(1.0, 1.0, 0.0), "normal_load");
    assert_eq!(f(1.0, 1.0, f64::INFINITY), "normal_load");
    assert_eq!(f(1.0, 1.0, 2e7), "normal_load");
    // A tiny load on sharp curvatures gives semi-axes below 1e-6 m.
    assert_eq!(f(1e4, 1e4, 1e-6), "normal_load");
    let e = ContactEllipse { a: 0.01, b: 0.01 };
    assert_eq!(
        e.scaled_to_load(0.0, 1.0).unwrap_err().field(),
        "normal_load"
    );
}

#[test]
fn hertz_coefficients_match_the_classical_table() {
    // Hertz's coefficients m, n with a = m (3 N / (4 E* (A + B)))^(1/3),
    // b = n (...)^(1/3) and cos(theta) = (B - A)/(A + B), as tabulated in
    // Timoshenko & Goodier, Theory of Elasticity (1951), sec. 140 (values as
    // commonly reproduced; 3-4 digits). The table is known to carry errors of
    // a few 1e-3 (D.H. Cooper, "Tables of Hertzian contact-stress
    // coefficients", 1968), hence the tolerance 3.5e-3 absolute; the mpmath
    // solution above is the precise reference.
    const TABLE: [(f64, f64, f64); 12] = [
        (30.0, 2.731, 0.493),
        (35.0, 2.397, 0.530),
        (40.0, 2.136, 0.567),
        (45.0, 1.926, 0.604),
        (50.0, 1.754, 0.641),
        (55.0, 1.611, 0.678),
        (60.0, 1.486, 0.717),
        (65.0, 1.378, 0.759),
        (70.0, 1.284, 0.802),
        (75.0, 1.202, 0.846),
        (80.0, 1.128, 0.893),
        (85.0, 1.061, 0.944),
    ];
    let m = steel();
    let (sum, n) = (4.0, 1e5);
    let scale = (3.0 * n / (4.0 * m.contact_modulus() * sum)).cbrt();
    for (theta, tm, tn) in TABLE {
        let c = theta.to_radians().cos();
        let (ca, cb) = (0.5 * sum * (1.0 - c), 0.5 * sum * (1.0 + c));
        let s = hertz_ellipse_from_curvatures(ca, cb, n, &m).unwrap();
        let (mm, nn) = (s.ellipse.a / scale, s.ellipse.b / scale);
        assert!((mm - tm).abs() < 3.5e-3, "theta {theta}: m = {mm} vs {tm}");
        assert!((nn - tn).abs() < 3.5e-3, "theta {theta}: n = {nn} vs {tn}");
    }
}
