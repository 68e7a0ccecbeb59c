//! Reference tests of the surface stresses under full sliding
//! (src/surface.rs).

// The reference values are pasted as mpmath printed them (17-20 digits).
#![allow(clippy::excessive_precision)]

use railcontact::hertz::ContactEllipse;
use railcontact::surface::{
    exceeds_stress_criterion, max_normal_stress, surface_stress_profile_full_sliding,
    surface_stresses_full_sliding, surface_stresses_plane_strain_full_sliding, NormalComponent,
    STRESS_CRITERION,
};
use std::f64::consts::PI;

const N: f64 = 1e5;

/// (b/a, x/a, sigma_x^n, sigma_y^n, sigma_x^t, sigma_y^t): surface stresses
/// / p0 on the rolling axis from the pressure (n) and from the traction
/// q = mu p along +x per unit mu (t), nu = 0.3.
///
/// Produced independently with Python mpmath (20 digits) by
/// tests/data/surface_reference.py: direct 2D integration of the
/// Boussinesq and Cerruti point-load surface kernels over the ellipse
/// (principal value with a circular exclusion for points inside the
/// contact); that script reproduces Johnson's circular closed form (eq.
/// 3.42) and the Hamilton-Goodman traction gradient to 1e-21 first. It
/// shares nothing with the potential-theory reduction in src/surface.rs.
const REFERENCE: [(f64, f64, f64, f64, f64, f64); 19] = [
    (
        0.25,
        -3.0,
        0.0039539343693589279,
        -0.0039539343693589279,
        0.02573231680429199,
        2.713936556844722e-5,
    ),
    (
        0.25,
        -1.5,
        0.020167378818794512,
        -0.020167378818794512,
        0.13203253860456433,
        0.00079743650626254063,
    ),
    (
        0.25,
        -1.1,
        0.060170860710495224,
        -0.060170860710495224,
        0.40373561809816803,
        0.010083173649651948,
    ),
    (
        0.25,
        -0.9,
        -0.25144649652188108,
        -0.44597733444462669,
        0.95761905098122676,
        0.1212166473876275,
    ),
    (
        0.25,
        -0.5,
        -0.57998581742608022,
        -0.80565482862902161,
        0.53201058387845931,
        0.067342581882015278,
    ),
    (
        0.25,
        0.3,
        -0.64569338596977224,
        -0.8806093362973408,
        -0.31920635032707559,
        -0.040405549129209167,
    ),
    (
        0.25,
        0.8,
        -0.37864217232781315,
        -0.58135782767218685,
        -0.85121693420553489,
        -0.10774813101122444,
    ),
    (
        0.25,
        2.0,
        0.0097457221204513889,
        -0.0097457221204513889,
        -0.063549222174781993,
        -0.00017202257278501747,
    ),
    (
        4.0,
        -2.0,
        0.046400059494448102,
        -0.046400059494448102,
        0.45807839616681099,
        0.084159944716649809,
    ),
    (
        4.0,
        -1.05,
        0.068897915493875067,
        -0.068897915493875067,
        1.4069991437301885,
        0.37417263771806777,
    ),
    (
        4.0,
        -0.7,
        -0.63833256954593066,
        -0.50429597902092534,
        1.3646988872927281,
        0.37711845853928556,
    ),
    (
        4.0,
        0.2,
        -0.90011740974324639,
        -0.66755602563798759,
        -0.38991396779792232,
        -0.10774813101122444,
    ),
    (
        4.0,
        0.95,
        -0.24065344364193895,
        -0.25894639622993291,
        -1.852091347040131,
        -0.51180362230331611,
    ),
    (
        4.0,
        1.3,
        0.062021231055277607,
        -0.062021231055277607,
        -0.87696410173080493,
        -0.21031034324449822,
    ),
    (
        0.05,
        -1.2,
        0.0087509167095385355,
        -0.0087509167095385355,
        0.056922649647977116,
        3.567529825435661e-5,
    ),
    (
        0.05,
        -0.6,
        -0.49133738402808151,
        -0.78866261597191849,
        0.24641790005671347,
        0.017827084938893745,
    ),
    (
        0.05,
        0.99,
        -0.057919971075575714,
        -0.16778780459907844,
        -0.40658953509357722,
        -0.029414690149174679,
    ),
    (
        20.0,
        -0.5,
        -0.84709397054095525,
        -0.53854667551414659,
        0.99818503619939142,
        0.29711808231489575,
    ),
    (
        20.0,
        1.5,
        0.017797920206485315,
        -0.017797920206485315,
        -0.75881292845298547,
        -0.22126498143647555,
    ),
];

fn ellipse(b_over_a: f64) -> ContactEllipse {
    let a = if b_over_a > 1.0 {
        0.01 / b_over_a
    } else {
        0.01
    };
    ContactEllipse::new(a, a * b_over_a).unwrap()
}

#[test]
fn elliptical_model_matches_direct_integration_inside_and_outside() {
    // Claim: every component within 1e-12 p0 of the mpmath reference
    // (measured worst printed below, about 1e-15).
    let nu = 0.3;
    let mut worst = 0.0f64;
    for &(q, xr, sxn, syn, sxt, syt) in &REFERENCE {
        let e = ellipse(q);
        let p0 = e.max_pressure(N);
        let x = xr * e.a;
        let n = surface_stresses_full_sliding(&e, N, 0.0, nu, x).unwrap();
        let t = surface_stresses_full_sliding(&e, N, 1.0, nu, x).unwrap();
        let errs = [
            n.sigma_x / p0 - sxn,
            n.sigma_y / p0 - syn,
            (t.sigma_x - n.sigma_x) / p0 - sxt,
            (t.sigma_y - n.sigma_y) / p0 - syt,
        ];
        for err in errs {
            worst = worst.max(err.abs());
            assert!(err.abs() < 1e-12, "b/a = {q}, x/a = {xr}: {errs:?}");
        }
    }
    println!("worst |error| / p0 against mpmath: {worst:e}");
}

/// Johnson 1985 eqs 3.42-3.43 (circle, frictionless), sigma_r and
/// sigma_theta on the x axis, / p0, for r/a = xi.
fn johnson_circle(xi: f64, nu: f64) -> (f64, f64) {
    let xi = xi.abs();
    if xi >= 1.0 {
        let s = (1.0 - 2.0 * nu) / (3.0 * xi * xi);
        return (s, -s);
    }
    let q = (1.0 - xi * xi).sqrt();
    let t = if xi == 0.0 {
        0.5 * (1.0 - 2.0 * nu) // limit of (1 - q^3)/(3 xi^2) -> 1/2
    } else {
        (1.0 - 2.0 * nu) / 3.0 * (1.0 - q * q * q) / (xi * xi)
    };
    (t - q, -t - 2.0 * nu * q)
}

#[test]
fn frictionless_circle_matches_johnson_3_42_and_3_43() {
    // Claim: 1e-12 p0 at 41 points inside and outside, nu = 0, 0.28, 0.5.
    let e = ellipse(1.0);
    let p0 = e.max_pressure(N);
    for nu in [0.0, 0.28, 0.5] {
        for i in -20..=20 {
            let xi = 0.1 * f64::from(i);
            let s = surface_stresses_full_sliding(&e, N, 0.0, nu, xi * e.a).unwrap();
            let (sr, st) = johnson_circle(xi, nu);
            assert!((s.sigma_x / p0 - sr).abs() < 1e-12, "nu {nu} xi {xi}");
            assert!((s.sigma_y / p0 - st).abs() < 1e-12, "nu {nu} xi {xi}");
            let p = if xi.abs() < 1.0 {
                (1.0 - xi * xi).sqrt()
            } else {
                0.0
            };
            assert!((s.sigma_z / p0 + p).abs() < 1e-15 && s.tau_xz == 0.0);
        }
        // Centre: sigma_x = sigma_y = -(1 + 2 nu)/2 p0, sigma_z = -p0.
        let c = surface_stresses_full_sliding(&e, N, 0.0, nu, 0.0).unwrap();
        assert!((c.sigma_x / p0 + (1.0 + 2.0 * nu) / 2.0).abs() < 1e-14);
        assert!((c.sigma_y / p0 + (1.0 + 2.0 * nu) / 2.0).abs() < 1e-14);
        assert!((c.sigma_z / p0 + 1.0).abs() < 1e-15);
    }
}

#[test]
fn sliding_circle_matches_hamilton_goodman() {
    // Inside a circle the traction adds sigma_x = -pi (4 + nu)/8 mu p0 x/a
    // and sigma_y = -3 pi nu / 8 mu p0 x/a (Hamilton & Goodman 1966; the
    // former gives the trailing-edge tension
    // p0 ((1 - 2 nu)/3 + pi (4 + nu) mu / 8), Johnson 1985 sec. 7.1).
    let e = ellipse(1.0);
    let p0 = e.max_pressure(N);
    let mu = 0.4;
    for nu in [0.0, 0.3, 0.5] {
        for i in -10..=10 {
            let xi = 0.1 * f64::from(i);
            let f = surface_stresses_full_sliding(&e, N, mu, nu, xi * e.a).unwrap();
            let n = surface_stresses_full_sliding(&e, N, 0.0, nu, xi * e.a).unwrap();
            let sx = (f.sigma_x - n.sigma_x) / (mu * p0);
            let sy = (f.sigma_y - n.sigma_y) / (mu * p0);
            assert!(
                (sx + PI * (4.0 + nu) / 8.0 * xi).abs() < 1e-12,
                "nu {nu} xi {xi}"
            );
            assert!(
                (sy + 3.0 * PI * nu / 8.0 * xi).abs() < 1e-12,
                "nu {nu} xi {xi}"
            );
            assert!((f.tau_xz - mu * (-f.sigma_z)).abs() < 1e-9);
        }
        let t = surface_stresses_full_sliding(&e, N, mu, nu, -e.a).unwrap();
        let hg = (1.0 - 2.0 * nu) / 3.0 + PI * (4.0 + nu) * mu / 8.0;
        assert!((t.sigma_x / p0 - hg).abs() < 1e-12);
    }
}

#[test]
fn frictionless_ellipse_matches_johnson_centre_and_axis_ends() {
    // Johnson 1985 sec. 3.7 (after Thomas & Hoersch 1930), a_M > b_m,
    // e^2 = 1 - b_m^2/a_M^2:
    // centre: sigma_x = -p0 (2 nu + (1 - 2 nu) b/(a + b)), sigma_y likewise
    // with a/(a + b); end of the major axis: sigma_normal = -sigma_tangential
    // = (1 - 2 nu) p0 b_m/(a_M e^2) (artanh(e)/e - 1); end of the minor
    // axis: (1 - 2 nu) p0 b_m/(a_M e^2) (1 - b_m/(a_M e) atan(a_M e/b_m)).
    let nu = 0.28;
    for q in [0.01, 0.05, 0.2, 0.5, 0.9, 1.1, 2.0, 5.0, 20.0, 100.0] {
        let e = ellipse(q);
        let (a, b) = (e.a, e.b);
        let p0 = e.max_pressure(N);
        let c = surface_stresses_full_sliding(&e, N, 0.0, nu, 0.0).unwrap();
        assert!((c.sigma_x / p0 + 2.0 * nu + (1.0 - 2.0 * nu) * b / (a + b)).abs() < 1e-13);
        assert!((c.sigma_y / p0 + 2.0 * nu + (1.0 - 2.0 * nu) * a / (a + b)).abs() < 1e-13);
        let (am, bm) = (a.max(b), a.min(b));
        let ecc = (1.0 - (bm / am).powi(2)).sqrt();
        let edge = if a > b {
            (1.0 - 2.0 * nu) * bm / (am * ecc * ecc) * (ecc.atanh() / ecc - 1.0)
        } else {
            (1.0 - 2.0 * nu) * bm / (am * ecc * ecc)
                * (1.0 - bm / (am * ecc) * (am * ecc / bm).atan())
        };
        for x in [-a, a] {
            let s = surface_stresses_full_sliding(&e, N, 0.0, nu, x).unwrap();
            assert!(
                (s.sigma_x / p0 - edge).abs() < 1e-12,
                "b/a {q}: {} vs {edge}",
                s.sigma_x / p0
            );
            assert!((s.sigma_y / p0 + edge).abs() < 1e-12, "b/a {q}");
        }
    }
}

#[test]
fn tensile_peak_sits_at_the_trailing_edge_under_friction() {
    // Convention: friction > 0 pulls the rail towards +x (braking wheel);
    // the largest sigma_x on the axis is then tensile and at x = -a.
    for q in [0.1, 1.0, 4.0] {
        let e = ellipse(q);
        let prof = surface_stress_profile_full_sliding(&e, N, 0.3, 0.28, 201).unwrap();
        let (i, s) = prof
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.sigma_x.total_cmp(&y.1.sigma_x))
            .unwrap();
        assert_eq!(i, 0, "b/a {q}");
        assert_eq!(s.x, -e.a);
        assert!(s.sigma_x > 0.0);
        // Beyond the trailing edge the tension decays.
        let out = surface_stresses_full_sliding(&e, N, 0.3, 0.28, -1.5 * e.a).unwrap();
        assert!(out.sigma_x > 0.0 && out.sigma_x < s.sigma_x);
        // Reversed traction: the peak moves to the leading edge, mirrored.
        let r = surface_stresses_full_sliding(&e, N, -0.3, 0.28, e.a).unwrap();
        assert!((r.sigma_x - s.sigma_x).abs() < 1e-12 * e.max_pressure(N));
    }
}

#[test]
fn surface_equilibrium_and_shear_traction() {
    // On the loaded surface sigma_z = -p and tau_xz = mu p; the sum
    // sigma_x + sigma_y from the pressure is -(1 + 2 nu) p everywhere
    // (lap chi = p), and the traction part of sigma_x is odd in x.
    let e = ellipse(0.3);
    let p0 = e.max_pressure(N);
    let (mu, nu) = (0.25, 0.28);
    for i in -12..=12 {
        let x = e.a * f64::from(i) / 10.0;
        let s = surface_stresses_full_sliding(&e, N, 0.0, nu, x).unwrap();
        let p = -s.sigma_z;
        assert!((s.sigma_x + s.sigma_y + (1.0 + 2.0 * nu) * p).abs() < 1e-13 * p0);
        let f = surface_stresses_full_sliding(&e, N, mu, nu, x).unwrap();
        assert!((f.tau_xz - mu * p).abs() < 1e-15 * p0);
        let g = surface_stresses_full_sliding(&e, N, mu, nu, -x).unwrap();
        let odd = (f.sigma_x - s.sigma_x) + (g.sigma_x - s.sigma_x);
        assert!(odd.abs() < 1e-13 * p0);
    }
}

#[test]
fn no_nan_at_the_edges_outside_and_far_away() {
    for q in [0.01, 0.3, 1.0, 7.0, 100.0] {
        let e = ellipse(q);
        for xr in [
            -1e6,
            -10.0,
            -1.0 - 1e-15,
            -1.0,
            -1.0 + 1e-15,
            0.0,
            1e-300,
            1.0,
            1.0 + 1e-12,
            1e6,
        ] {
            for model in [
                surface_stresses_full_sliding,
                surface_stresses_plane_strain_full_sliding,
            ] {
                let s = model(&e, N, 0.3, 0.28, xr * e.a).unwrap();
                for v in [s.sigma_x, s.sigma_y, s.sigma_z, s.tau_xz] {
                    assert!(v.is_finite(), "b/a {q} x/a {xr}: {s:?}");
                }
                if xr.abs() > 1.0 {
                    assert_eq!((s.sigma_z, s.tau_xz), (0.0, 0.0));
                }
            }
        }
        // Continuity across the edge.
        let p0 = e.max_pressure(N);
        let i = surface_stresses_full_sliding(&e, N, 0.3, 0.28, -e.a * (1.0 - 1e-10)).unwrap();
        let o = surface_stresses_full_sliding(&e, N, 0.3, 0.28, -e.a * (1.0 + 1e-10)).unwrap();
        assert!((i.sigma_x - o.sigma_x).abs() < 1e-4 * p0, "b/a {q}");
    }
}

#[test]
fn plane_strain_model_is_seed_001_eqs_1_to_5() {
    // Seed 001 eqs 1-5 with Johnson 1985 sec. 7.1's signs.
    let e = ellipse(0.6);
    let p0 = e.max_pressure(N);
    let (mu, nu) = (0.3, 0.28);
    let c = surface_stresses_plane_strain_full_sliding(&e, N, 0.0, nu, 0.0).unwrap();
    assert_eq!((c.sigma_x, c.sigma_z), (-p0, -p0));
    assert!((c.sigma_y + 2.0 * nu * p0).abs() < 1e-9);
    let t = surface_stresses_plane_strain_full_sliding(&e, N, mu, nu, -e.a).unwrap();
    assert!((t.sigma_x - 2.0 * mu * p0).abs() < 1e-9 * p0); // tensile trailing edge
    let o = surface_stresses_plane_strain_full_sliding(&e, N, mu, nu, -2.0 * e.a).unwrap();
    let expect = -2.0 * mu * p0 * (-2.0 + 3f64.sqrt()); // eq. 4 at x = -2a
    assert!((o.sigma_x - expect).abs() < 1e-12 * p0);
    assert!((o.sigma_y - nu * o.sigma_x).abs() < 1e-12 * p0);
    let m = surface_stresses_plane_strain_full_sliding(&e, N, mu, nu, 0.5 * e.a).unwrap();
    let root = 0.75f64.sqrt();
    assert!((m.sigma_x - (-p0 * root - mu * p0)).abs() < 1e-9 * p0);
    assert!((m.tau_xz - mu * p0 * root).abs() < 1e-9 * p0);
    assert!((m.sigma_y - nu * (m.sigma_x + m.sigma_z)).abs() < 1e-6);
}

#[test]
fn max_normal_stress_and_the_1600_mpa_criterion() {
    let nu = 0.28;
    let e = ellipse(0.8);
    let p0 = e.max_pressure(N);
    // Frictionless: sigma_z = -p0 at the centre.
    let m = max_normal_stress(&e, N, 0.0, nu).unwrap();
    assert_eq!(m.component, NormalComponent::SigmaZ);
    assert!((m.value + p0).abs() < 1e-12 * p0 && m.x.abs() < 1e-6 * e.a);
    // Heavy friction: the trailing-edge tension in sigma_x wins (about
    // 1.75 p0 at mu = 1), ahead of the compressive peak.
    let m = max_normal_stress(&e, N, 1.0, nu).unwrap();
    assert_eq!(m.component, NormalComponent::SigmaX);
    assert!(m.value > p0 && m.x == -e.a);
    let edge = surface_stresses_full_sliding(&e, N, 1.0, nu, -e.a).unwrap();
    assert_eq!(m.value, edge.sigma_x);
    // Moderate friction: the compressive sigma_x ahead of the centre.
    let m = max_normal_stress(&e, N, 0.6, nu).unwrap();
    assert_eq!(m.component, NormalComponent::SigmaX);
    assert!(m.value < -p0 && m.x > 0.0 && m.x < e.a);
    let prof = surface_stress_profile_full_sliding(&e, N, 0.6, nu, 4001).unwrap();
    let dense = prof.iter().map(|s| s.sigma_x.abs()).fold(0.0, f64::max);
    assert!(m.magnitude >= dense * (1.0 - 1e-12));
    // Criterion: 1600 MPa, strictly above fails.
    assert_eq!(STRESS_CRITERION, 1.6e9);
    assert!(!exceeds_stress_criterion(1.6e9) && exceeds_stress_criterion(1.600001e9));
    let small = ContactEllipse::new(0.002, 0.002).unwrap();
    assert!(max_normal_stress(&small, N, 0.0, nu)
        .unwrap()
        .exceeds_criterion());
}

#[test]
fn bad_inputs_are_named() {
    let e = ellipse(1.0);
    let f = |n: f64, mu: f64, nu: f64, x: f64| {
        surface_stresses_full_sliding(&e, n, mu, nu, x)
            .unwrap_err()
            .field()
            .to_string()
    };
    assert_eq!(f(0.0, 0.3, 0.3, 0.0), "normal_load");
    assert_eq!(f(N, f64::NAN, 0.3, 0.0), "friction");
    assert_eq!(f(N, 2.5, 0.3, 0.0), "friction");
    assert_eq!(f(N, 0.3, 0.6, 0.0), "material.poisson_ratio");
    assert_eq!(f(N, 0.3, 0.3, f64::INFINITY), "x");
    assert_eq!(f(N, 0.3, 0.3, f64::NAN), "x");
    let bad = ContactEllipse { a: 0.0, b: 0.01 };
    assert_eq!(
        surface_stresses_full_sliding(&bad, N, 0.3, 0.3, 0.0)
            .unwrap_err()
            .field(),
        "contact.semi_axes.a"
    );
    let p = surface_stress_profile_full_sliding(&e, N, 0.3, 0.3, 1).unwrap_err();
    assert_eq!(p.field(), "n");
    assert_eq!(
        max_normal_stress(&e, -1.0, 0.3, 0.3).unwrap_err().field(),
        "normal_load"
    );
}
