//! FASTSIM against independent references: Kalker's linear theory, the
//! continuum solutions of Kalker's simplified theory (closed forms
//! evaluated with mpmath), energy identities and limits.

use railcontact::contact::Contact;
use railcontact::creepage::Creepage;
use railcontact::fastsim::{
    fastsim_curve, flexibilities_kalker, FallingFriction, FastsimOptions, FastsimResult,
    FastsimSolver, Flexibility, SlopeReduction, TractionBound,
};
use railcontact::hertz::ContactEllipse;
use railcontact::kalker::{kalker_coefficients_tabulated, KalkerCoefficients};
use railcontact::map::GridMethod;
use railcontact::material::Material;
use std::f64::consts::PI;

const G: f64 = 8.2e10;
const N: f64 = 1e5;
const MU: f64 = 0.3;

/// Kalker's nu = 0.25 coefficients at b/a = 1 (Kalker 1990, Table E3):
/// c11 = 4.12, c22 = 3.67, c23 = 1.47, c33 = 1.19.
fn k_circle() -> KalkerCoefficients {
    kalker_coefficients_tabulated(1.0, 0.25).unwrap()
}

/// The contact a x b with the coefficients `k` (G, N, mu above; FASTSIM
/// does not use nu, given as the coefficients' 0.25).
fn contact(a: f64, b: f64, k: KalkerCoefficients) -> Contact {
    let m = Material::from_shear(G, 0.25).unwrap();
    Contact::with_coefficients(m, ContactEllipse::new(a, b).unwrap(), k, N, MU).unwrap()
}

fn circle() -> Contact {
    contact(0.006, 0.006, k_circle())
}

fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
    Creepage::new(xi, eta, phi).unwrap()
}

fn opts(n: usize, bound: TractionBound, flexibility: Flexibility) -> FastsimOptions {
    FastsimOptions {
        nx: n,
        ny: n,
        bound,
        flexibility,
        modified: None,
    }
}

fn three(n: usize) -> FastsimOptions {
    opts(n, TractionBound::Elliptic, Flexibility::Three)
}

fn solve(c: &Contact, w: &Creepage, o: &FastsimOptions) -> FastsimResult {
    FastsimSolver::new().solve(c, w, o).unwrap()
}

fn rel(x: f64, reference: f64) -> f64 {
    (x / reference - 1.0).abs()
}

/// Linear theory: with no element slipping, Fx(xi), Fy(eta), Fy(phi) give
/// back c11, c22, c23 (Kalker 1990, Table E3, nu = 0.25) for both bounds.
/// The claim 1.4e-5 (README, fastsim docs) is the midpoint rule across
/// strips, 1/(2 ny^2) = 1.25e-5 at ny = 200 (c23: 1.33e-5 measured).
#[test]
fn linear_theory_coefficients_recovered_for_several_b_over_a() {
    for b_over_a in [0.2, 0.5, 1.0, 2.0, 5.0] {
        let k = kalker_coefficients_tabulated(b_over_a, 0.25).unwrap();
        let (a, b) = (0.006 / f64::sqrt(b_over_a), 0.006 * f64::sqrt(b_over_a));
        let c = f64::sqrt(a * b);
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let o = opts(200, bound, Flexibility::Three);
            let r = solve(&contact(a, b, k), &creep(1e-7, 0.0, 0.0), &o);
            assert_eq!(r.slip_fraction, 0.0);
            let c11 = -r.fx / (G * c * c * 1e-7);
            let r = solve(&contact(a, b, k), &creep(0.0, 1e-7, 0.0), &o);
            assert_eq!(r.slip_fraction, 0.0);
            let c22 = -r.fy / (G * c * c * 1e-7);
            let r = solve(&contact(a, b, k), &creep(0.0, 0.0, 1e-5), &o);
            assert_eq!(r.slip_fraction, 0.0);
            let c23 = -r.fy / (G * c * c * c * 1e-5);
            println!(
                "b/a {b_over_a} {bound:?}: c11 err {:.2e}, c22 err {:.2e}, c23 err {:.2e}",
                c11 / k.c11 - 1.0,
                c22 / k.c22 - 1.0,
                c23 / k.c23 - 1.0
            );
            assert!(rel(c11, k.c11) < 1.4e-5, "c11 {c11} vs {}", k.c11);
            assert!(rel(c22, k.c22) < 1.4e-5, "c22 {c22} vs {}", k.c22);
            assert!(rel(c23, k.c23) < 1.4e-5, "c23 {c23} vs {}", k.c23);
        }
    }
}

/// FASTSIM's moment is not Kalker's: the simplified theory has the closed
/// forms Mz(eta) = (3 pi/32) G c22 a^2 b eta and
/// Mz(phi) = -(32/(15 pi)) G c23 a^(1/2) b^(7/2) phi (integrals of the
/// adhesive tractions over the ellipse, derived in the module docs). The
/// grid reproduces them to 1e-4 at 200 x 200; their ratios to linear theory
/// are printed (0.7353 and 0.8389 at b/a = 1, nu = 0.25).
#[test]
fn spin_moment_follows_the_simplified_theory_not_c33() {
    for b_over_a in [0.5, 1.0, 2.0] {
        let k = kalker_coefficients_tabulated(b_over_a, 0.25).unwrap();
        let (a, b) = (0.006 / f64::sqrt(b_over_a), 0.006 * f64::sqrt(b_over_a));
        let c = f64::sqrt(a * b);
        let o = three(200);
        let r = solve(&contact(a, b, k), &creep(0.0, 1e-7, 0.0), &o);
        let mz_eta = 3.0 * PI / 32.0 * G * k.c22 * a * a * b * 1e-7;
        assert!(rel(r.mz, mz_eta) < 1e-4, "{} vs {mz_eta}", r.mz);
        let ratio_23 = r.mz / (G * c.powi(3) * k.c23 * 1e-7);
        let r = solve(&contact(a, b, k), &creep(0.0, 0.0, 1e-5), &o);
        let mz_phi = -32.0 / (15.0 * PI) * G * k.c23 * a.sqrt() * b.powf(3.5) * 1e-5;
        assert!(rel(r.mz, mz_phi) < 1e-4, "{} vs {mz_phi}", r.mz);
        let ratio_33 = -r.mz / (G * c.powi(4) * k.c33 * 1e-5);
        println!(
            "b/a {b_over_a}: Mz(eta)/linear {ratio_23:.4}, Mz(phi)/linear (c33) {ratio_33:.4}"
        );
        if b_over_a == 1.0 {
            assert!((ratio_23 - 0.7353).abs() < 5e-5);
            assert!((ratio_33 - 0.8389).abs() < 5e-5);
        }
    }
}

/// Continuum simplified theory, pure xi, b/a = 1 (a = b = 6 mm),
/// G = 8.2e10, c11 = 4.12, N = 1e5, mu = 0.3. Reference values from the
/// closed forms of the strip solution (adhesion from the leading edge,
/// traction on the bound behind the stick-slip point):
/// elliptic bound: r = (g^2 a^2 - mu^2 p0^2)/(g^2 a^2 + mu^2 p0^2),
/// g = xi/L1, Fx = -(4a^2 b/3)[g (1-r)^2/2 + (mu p0/a)((r sqrt(1-r^2) +
/// asin r)/2 + pi/4)], slip fraction (1+r)/2; parabolic bound: the strip
/// integrals integrated over y with mpmath.quad; W/V = ∫ mu p_n s dA with
/// s = xi + L1 mu dp_n/dx in the slip zone. Computed with mpmath (dps 30)
/// by tests/data/fastsim_reference.py: (xi, bound, Fx [N], slip fraction,
/// W/V [N]).
const CONTINUUM: [(f64, TractionBound, f64, f64, f64); 10] = [
    (
        1e-4,
        TractionBound::Elliptic,
        -1215.40272116,
        0.00101280145057,
        0.121540272116,
    ),
    (
        5e-4,
        TractionBound::Elliptic,
        -5980.65518391,
        0.0247191813196,
        2.99032759196,
    ),
    (
        1e-3,
        TractionBound::Elliptic,
        -11408.6244871,
        0.0920504872255,
        11.4086244871,
    ),
    (
        2e-3,
        TractionBound::Elliptic,
        -19482.9698182,
        0.288525273026,
        38.9659396364,
    ),
    (
        4e-3,
        TractionBound::Elliptic,
        -26564.1070591,
        0.618629958805,
        106.256428236,
    ),
    (
        1e-4,
        TractionBound::Parabolic,
        -1199.20234582,
        0.0152024387494,
        0.119920234582,
    ),
    (
        5e-4,
        TractionBound::Parabolic,
        -5664.2465576,
        0.0759688204714,
        2.8321232788,
    ),
    (
        1e-3,
        TractionBound::Parabolic,
        -10538.0412338,
        0.151665980656,
        10.5380412338,
    ),
    (
        2e-3,
        TractionBound::Parabolic,
        -18172.7396938,
        0.301140818201,
        36.3454793876,
    ),
    (
        4e-3,
        TractionBound::Parabolic,
        -26759.9171642,
        0.584128695228,
        107.039668657,
    ),
];

/// The 400 x 400 grid against the continuum: Fx within 9.1e-5 relative
/// (the fastsim docs' claim; measured at most 9.04e-5), except at xi = 1e-4 with the elliptic bound,
/// where the continuum slip zone (0.1 % of the area) is thinner than one
/// element, so the grid is fully adhesive: 1e-3 (measured 6.8e-4); slip
/// fraction within 1.2e-3 absolute (measured 1.13e-3; the stick-slip point is resolved to
/// one element); W/V within 2e-4 relative (measured 1.9e-4), 1e-3 at
/// xi = 1e-4 (measured 5.7e-4).
#[test]
fn continuum_simplified_theory_pure_longitudinal() {
    let mut s = FastsimSolver::new();
    for (xi, bound, fx, slip, power) in CONTINUUM {
        let r = s
            .solve(
                &circle(),
                &creep(xi, 0.0, 0.0),
                &opts(400, bound, Flexibility::Three),
            )
            .unwrap();
        println!(
            "xi {xi} {bound:?}: Fx err {:.1e}, slip {:.4} vs {slip:.4}, W err {:.1e}",
            r.fx / fx - 1.0,
            r.slip_fraction,
            r.friction_power_per_speed / power - 1.0
        );
        let (fx_tol, w_tol) = if xi < 2e-4 {
            (1e-3, 1e-3)
        } else {
            (9.1e-5, 2e-4)
        };
        assert!(rel(r.fx, fx) < fx_tol, "Fx {}", rel(r.fx, fx));
        assert!(
            (r.slip_fraction - slip).abs() < 1.2e-3,
            "slip {}",
            r.slip_fraction - slip
        );
        assert!(rel(r.friction_power_per_speed, power) < w_tol);
    }
}

/// Saturation: |(Fx, Fy)| <= mu N always (the pressures are scaled to sum
/// to N), and -> mu N at large creepage: at xi = 0.1 (40 times the
/// saturation creepage) |F| / mu N > 0.999 on 50 x 50.
#[test]
fn large_creepage_saturates_at_mu_n() {
    for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
        for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
            for (xi, eta, phi) in [(0.1, 0.0, 0.0), (0.05, -0.05, 0.0), (0.0, 0.08, 5.0)] {
                let r = solve(
                    &circle(),
                    &creep(xi, eta, phi),
                    &opts(50, bound, flexibility),
                );
                let f = r.fx.hypot(r.fy) / (MU * N);
                println!("{bound:?} {flexibility:?} ({xi}, {eta}, {phi}): |F|/mu N = {f:.6}");
                assert!(f <= 1.0 + 1e-12, "{f}");
                // With spin the slip direction turns over the contact, so
                // even full sliding stays below mu N.
                if phi == 0.0 {
                    assert!(f > 0.999, "{f}");
                }
            }
        }
    }
}

/// Large creepage with spin approaches Coulomb full sliding on the Hertz
/// pressure, F = -mu ∫ p_n w/|w| dA (w the rigid slip), computed with
/// scipy.integrate.dblquad (epsrel 1e-10) in polar coordinates
/// (tests/data/fastsim_reference.py):
/// (eta = 0.8, phi = 50 rad/m): Fy = -29571.505 N, Mz = -13.6406 N m;
/// (xi = eta = 0.3, phi = 30 rad/m; the same for any common scale,
/// here 0.9, 0.9, 90): Fx = Fy = -20823.605 N,
/// Mz = -15.4794 N m. One flexibility (traction parallel to slip), 200 x
/// 200: forces within 0.3 % of |F| (measured 0.16 %: the traction
/// direction lags the slip direction turning along a strip) and Mz within
/// 1 % (measured 0.3 %).
#[test]
fn large_spin_creepage_approaches_coulomb_full_sliding() {
    type Triple = (f64, f64, f64);
    let cases: [(Triple, Triple); 2] = [
        (
            (0.0, 0.8, 50.0),
            (0.0, -29571.505414826785, -13.640642118966435),
        ),
        (
            (0.9, 0.9, 90.0),
            (
                -20823.604646403794,
                -20823.604646403786,
                -15.479376116265229,
            ),
        ),
    ];
    for ((xi, eta, phi), (fx, fy, mz)) in cases {
        let r = solve(
            &circle(),
            &creep(xi, eta, phi),
            &opts(200, TractionBound::Elliptic, Flexibility::One),
        );
        println!(
            "({xi},{eta},{phi}): Fx {:.2} vs {fx:.2}, Fy {:.2} vs {fy:.2}, Mz {:.4} vs {mz:.4}",
            r.fx, r.fy, r.mz
        );
        let f = fx.hypot(fy);
        assert!((r.fx - fx).abs() < 3e-3 * f);
        assert!((r.fy - fy).abs() < 3e-3 * f);
        assert!(rel(r.mz, mz) < 1e-2);
    }
}

/// In full sliding the traction opposes the slip for one flexibility and
/// for the blend (weight 1 here), while three flexibilities turn the force
/// towards (xi/L1, eta/L2): for xi = eta the angle is atan(c22/c11) =
/// 41.69 deg instead of 45 deg.
#[test]
fn full_sliding_direction_by_flexibility_variant() {
    let (c, w) = (circle(), creep(0.05, 0.05, 0.0));
    let angle = |f: &FastsimResult| f64::atan2(f.fy, f.fx).to_degrees() + 180.0;
    let r3 = solve(
        &c,
        &w,
        &opts(100, TractionBound::Elliptic, Flexibility::Three),
    );
    let r1 = solve(
        &c,
        &w,
        &opts(100, TractionBound::Elliptic, Flexibility::One),
    );
    let rb = solve(
        &c,
        &w,
        &opts(100, TractionBound::Elliptic, Flexibility::Blended),
    );
    assert_eq!(rb.blend_weight, 1.0);
    let expected3 = (3.67f64 / 4.12).atan().to_degrees();
    println!(
        "angles: three {:.3}, one {:.3}, blended {:.3}",
        angle(&r3),
        angle(&r1),
        angle(&rb)
    );
    assert!((angle(&r3) - expected3).abs() < 0.05);
    assert!((angle(&r1) - 45.0).abs() < 0.01);
    assert!((angle(&rb) - 45.0).abs() < 0.01);
}

/// For a single creepage the single flexibility is L1 (L2, L3), so all
/// variants agree; the blend of pure xi is L1 for every weight.
#[test]
fn variants_agree_for_a_single_creepage() {
    let o = |f| opts(40, TractionBound::Elliptic, f);
    for (xi, eta) in [(1e-3, 0.0), (0.0, -2e-3)] {
        let (c, w) = (circle(), creep(xi, eta, 0.0));
        let r3 = solve(&c, &w, &o(Flexibility::Three));
        let r1 = solve(&c, &w, &o(Flexibility::One));
        let rb = solve(&c, &w, &o(Flexibility::Blended));
        for r in [r1, rb] {
            assert!((r.fx - r3.fx).abs() <= 1e-9 * r3.fx.abs().max(1.0));
            assert!((r.fy - r3.fy).abs() <= 1e-9 * r3.fy.abs().max(1.0));
        }
    }
    // The blend weight grows with creepage: 0 at zero, 1 at saturation.
    let w = |xi| solve(&circle(), &creep(xi, xi, 0.0), &o(Flexibility::Blended)).blend_weight;
    assert!(w(1e-5) < 0.01 && w(1e-3) > w(1e-4) && w(0.05) == 1.0);
    let l = flexibilities_kalker(&circle());
    let small = solve(&circle(), &creep(1e-6, 1e-6, 0.0), &o(Flexibility::Blended));
    assert!(rel(small.flexibilities.longitudinal, l.longitudinal) < 1e-3);
}

#[test]
fn pure_longitudinal_gives_zero_lateral_exactly_and_pure_lateral_zero_longitudinal() {
    for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let o = opts(37, bound, flexibility);
            for xi in [1e-5, 1e-3, -3e-3, 0.2] {
                let r = solve(&circle(), &creep(xi, 0.0, 0.0), &o);
                assert_eq!(r.fy, 0.0);
                // Mz = -sum y p_x cancels between mirrored strips up to
                // rounding of the summation.
                assert!(r.mz.abs() <= 1e-12 * r.fx.abs() * 0.006);
                let r = solve(&circle(), &creep(0.0, xi, 0.0), &o);
                assert_eq!(r.fx, 0.0);
            }
        }
    }
}

/// Odd symmetry: reversing all creepages reverses all forces.
#[test]
fn reversed_creepage_reverses_the_forces() {
    let o = three(60);
    let r = solve(&circle(), &creep(1e-3, -5e-4, 0.4), &o);
    let m = solve(&circle(), &creep(-1e-3, 5e-4, -0.4), &o);
    assert!((r.fx + m.fx).abs() < 1e-9 * r.fx.abs());
    assert!((r.fy + m.fy).abs() < 1e-9 * r.fy.abs());
    assert!((r.mz + m.mz).abs() < 1e-9 * r.mz.abs());
    assert_eq!(r.slip_fraction, m.slip_fraction);
}

/// Pure xi: in every strip the slip region is contiguous from the trailing
/// edge, and it grows forward with creepage (the first slipping element of
/// a strip never moves backward as |xi| grows).
#[test]
fn slip_starts_at_trailing_edge_and_grows_forward() {
    let (nx, ny) = (40, 30);
    for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
        let o = FastsimOptions {
            nx,
            ny,
            bound,
            flexibility: Flexibility::Three,
            modified: None,
        };
        let mut s = FastsimSolver::new();
        let mut first_prev = vec![nx; ny];
        for k in 1..=60 {
            let xi = 1e-4 * k as f64;
            s.solve(&circle(), &creep(xi, 0.0, 0.0), &o).unwrap();
            let m = s.map();
            for (j, first_prev) in first_prev.iter_mut().enumerate() {
                let strip = &m.slip[j * nx..(j + 1) * nx];
                let first = strip.iter().position(|&f| f == 1).unwrap_or(nx);
                assert!(
                    strip[first..].iter().all(|&f| f == 1),
                    "strip {j} not contiguous"
                );
                assert!(first <= *first_prev, "slip retreated in strip {j}");
                // Slipping elements carry traction on the bound.
                for i in first..nx {
                    let kk = j * nx + i;
                    let p = m.px[kk].hypot(m.py[kk]);
                    assert!((p - MU * m.pressure[kk]).abs() <= 1e-9 * p);
                    assert!(m.sx[kk] > 0.0 && m.px[kk] < 0.0);
                }
                *first_prev = first;
            }
            let x_slip = (0..nx * ny).filter(|&kk| m.slip[kk] == 1).map(|kk| m.x[kk]);
            if let Some(xmin) = x_slip.reduce(f64::min) {
                assert!(xmin < -0.8 * 0.006, "slip must include the trailing edge");
            }
        }
    }
}

/// The slip fraction (share of area) grows monotonically with |xi| and
/// does not depend on its sign.
#[test]
fn slip_fraction_monotone_in_xi() {
    let mut s = FastsimSolver::new();
    let o = three(50);
    let mut last = 0.0;
    for k in 0..=80 {
        let xi = 2.5e-4 * k as f64;
        let r = s.solve(&circle(), &creep(xi, 0.0, 0.0), &o).unwrap();
        let rm = s.solve(&circle(), &creep(-xi, 0.0, 0.0), &o).unwrap();
        assert_eq!(r.slip_fraction, rm.slip_fraction);
        assert!(
            r.slip_fraction >= last,
            "{} < {last} at xi {xi}",
            r.slip_fraction
        );
        last = r.slip_fraction;
    }
    assert!(last > 0.95);
}

/// Energy: in steady rolling the traction vanishes at both edges of a
/// strip, so the friction power equals the work of the creep forces,
/// W/V = -(Fx xi + Fy eta + Mz phi) (continuum identity; with three
/// flexibilities it holds without spin, with one flexibility also with
/// spin). Measured on 200 x 200: within 1e-3 relative.
#[test]
fn friction_power_equals_the_work_of_the_creep_forces() {
    let cases = [
        (Flexibility::Three, 1e-3, 5e-4, 0.0),
        (Flexibility::Three, -2e-3, 1e-3, 0.0),
        (Flexibility::One, 1e-3, 5e-4, 0.3),
        (Flexibility::One, 5e-3, 0.0, -1.0),
    ];
    for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
        for (flexibility, xi, eta, phi) in cases {
            let r = solve(
                &circle(),
                &creep(xi, eta, phi),
                &opts(200, bound, flexibility),
            );
            let work = -(r.fx * xi + r.fy * eta + r.mz * phi);
            println!(
                "{bound:?} {flexibility:?} ({xi},{eta},{phi}): W {:.5} work {work:.5}",
                r.friction_power_per_speed
            );
            assert!(rel(r.friction_power_per_speed, work) < 1e-3);
        }
    }
    // Full sliding: W/V -> mu N |w| for pure xi.
    let r = solve(&circle(), &creep(0.1, 0.0, 0.0), &three(100));
    assert!(rel(r.friction_power_per_speed, MU * N * 0.1) < 1e-3);
}

#[test]
fn curve_equals_separate_solves() {
    let (c, unit) = (circle(), creep(4e-3, 1e-3, 0.2));
    let o = three(40);
    let scales: Vec<f64> = (0..25).map(|k| k as f64 / 12.0).collect();
    let mut s = FastsimSolver::new();
    let curve = fastsim_curve(&mut s, &c, &unit, &o, &scales).unwrap();
    for p in &curve {
        assert_eq!(solve(&c, &p.creepage, &o), p.result);
    }
    // Saturating: |F| grows monotonically towards mu N.
    let f: Vec<f64> = curve
        .iter()
        .map(|p| p.result.fx.hypot(p.result.fy))
        .collect();
    assert!(f.windows(2).all(|w| w[1] >= w[0]));
    assert!(f[24] <= MU * N);
}

/// Grid convergence for the reference case of the module docs (b/a = 1,
/// c11 = 4.12, c22 = 3.67, c23 = 1.47, N = 1e5, mu = 0.3, xi = 1e-3,
/// eta = 5e-4, phi = 0.3 rad/m, elliptic bound, three flexibilities).
/// Prints the table; asserts 200 vs 400 agree within 0.1 % (Fx, Fy) and
/// 0.2 % (Mz), and that the change from 10 to 20 exceeds that from 200 to
/// 400.
#[test]
fn convergence_table_reference_case() {
    let (c, w) = (circle(), creep(1e-3, 5e-4, 0.3));
    let mut rows = Vec::new();
    println!("| n | Fx [N] | Fy [N] | Mz [N m] | slip fraction | W/V [N] |");
    for n in [10, 20, 50, 100, 200, 400] {
        let r = solve(&c, &w, &three(n));
        println!(
            "| {n} | {:.1} | {:.1} | {:.3} | {:.4} | {:.3} |",
            r.fx, r.fy, r.mz, r.slip_fraction, r.friction_power_per_speed
        );
        rows.push(r);
    }
    let (r200, r400) = (rows[4], rows[5]);
    assert!(rel(r200.fx, r400.fx) < 1e-3);
    assert!(rel(r200.fy, r400.fy) < 1e-3);
    assert!(rel(r200.mz, r400.mz) < 2e-3);
    assert!((rows[0].fy - rows[1].fy).abs() > (r200.fy - r400.fy).abs());
    assert!((rows[0].mz - rows[1].mz).abs() > (r200.mz - r400.mz).abs());
}

/// CONTACT's published `fastsim` example (eve70a/CONTACT,
/// `examples/fastsim.inp`: a = 8, b = 4 mm, nu = 0.28, G = 82 GPa,
/// N = 82 kN, mu = 0.3, xi = 0, eta = -6.25e-4, phi = 0.000625 rad/mm =
/// 0.625 rad/m) prints the blended flexibilities (M = 3, Vollebregt &
/// Voltr 2023) 0.4937e-4, 0.5152e-4, 0.4090e-4 mm^3/N (numbers from the
/// issue #13 brief, quoting CONTACT's output; 1 mm^3/N = 1e-9 m^3/N). The
/// weight counts xi and eta only; counting the spin too (the former
/// variant) gives 0.4917, 0.5124, 0.4096 (0.4 % off). The remaining
/// difference (<= 0.06 %) is the creepage coefficients: this crate
/// interpolates Kalker's Table E3 between nu = 0.25 and 0.5 (c11 = 5.2007
/// at b/a = 0.5, nu = 0.28), CONTACT by its own rule; the stored
/// `fastsim.ref_out` (2023) prints Kalker flexibilities only and no
/// blended forces, so there are no forces to compare.
#[test]
fn blended_flexibilities_match_contact_example() {
    let m = Material::from_shear(8.2e10, 0.28).unwrap();
    let e = ContactEllipse::new(0.008, 0.004).unwrap();
    let c = Contact::new(m, e, 82e3, 0.3).unwrap();
    let w = creep(0.0, -6.25e-4, 0.625);
    let r = solve(
        &c,
        &w,
        &opts(40, TractionBound::Elliptic, Flexibility::Blended),
    );
    let l = r.flexibilities;
    let contact_mm3_per_n = [0.4937e-4, 0.5152e-4, 0.4090e-4];
    for (got, want) in [l.longitudinal, l.lateral, l.spin]
        .into_iter()
        .zip(contact_mm3_per_n)
    {
        let want = want * 1e-9;
        assert!(rel(got, want) < 1e-3, "{got:e} vs CONTACT {want:e}");
    }
    // The weight: f = |eta| / |(ch_xi, ch_eta)| = 0.2395, w = f/3.
    assert!((r.blend_weight - 0.0798).abs() < 5e-4, "{}", r.blend_weight);
}

fn modified(k0: f64, alpha_inf: f64, beta: f64) -> Option<SlopeReduction> {
    Some(SlopeReduction {
        k0,
        alpha_inf,
        beta,
        ..SlopeReduction::default()
    })
}

/// Modified FASTSIM with k0 = alpha_inf = 1 is plain FASTSIM, bit for bit
/// (L / 1 = L), for every variant, with any beta.
#[test]
fn modified_fastsim_with_k_one_is_plain_fastsim_exactly() {
    let c = circle();
    for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
        for w in [
            creep(1e-3, 5e-4, 0.3),
            creep(-4e-3, 0.0, 0.0),
            creep(0.0, 2e-3, -2.0),
        ] {
            let plain = opts(40, TractionBound::Elliptic, flexibility);
            let m = FastsimOptions {
                modified: modified(1.0, 1.0, 7.0),
                ..plain
            };
            let (a, b) = (solve(&c, &w, &plain), solve(&c, &w, &m));
            assert_eq!((a.fx, a.fy, a.mz), (b.fx, b.fy, b.mz));
            assert_eq!(a.slip_fraction, b.slip_fraction);
            assert_eq!(b.reduction_factor, 1.0);
        }
    }
}

/// At vanishing creepage eps -> 0 and k -> k0: the initial slope of the
/// creep curve is k0 times FASTSIM's (Spiryagin et al. 2013, the reduced
/// initial slope of measured curves); at large creepage k -> k0 alpha_inf.
#[test]
fn modified_fastsim_initial_slope_is_k0_times_fastsim() {
    let c = circle();
    let plain = three(60);
    let m = FastsimOptions {
        modified: modified(0.54, 0.02, 0.64),
        ..plain
    };
    let w = creep(1e-7, 0.0, 0.0);
    let ratio = solve(&c, &w, &m).fx / solve(&c, &w, &plain).fx;
    assert!((ratio - 0.54).abs() < 1e-4, "{ratio}");
    // xi = 0.5: Polach's eps = k0 G pi a b c11 xi / (4 mu N) = 85.96 by
    // hand (c11 = 4.12, a = b = 6 mm), k = 0.54 (0.02 + 0.98 / (1 + 0.64 eps))
    // = 0.020246; k falls monotonically from k0 towards k0 alpha_inf.
    let eps = 0.54 * G * PI * 0.006 * 0.006 * 4.12 * 0.5 / (4.0 * MU * N);
    assert!((eps - 85.96).abs() < 0.01, "{eps}");
    let k_hand = 0.54 * (0.02 + 0.98 / (1.0 + 0.64 * eps));
    let mut prev = 0.54;
    for xi in [1e-4, 1e-3, 1e-2, 0.1, 0.5] {
        let k = solve(&c, &creep(xi, 0.0, 0.0), &m).reduction_factor;
        assert!(k < prev && k > 0.54 * 0.02, "{xi}: {k}");
        prev = k;
    }
    assert!((prev / k_hand - 1.0).abs() < 1e-12, "{prev} vs {k_hand}");
}

/// CONTACT's tractcurv example, 4th series (tests/data/
/// contact_tractcurv_modified_fastsim.csv): (cksi, k_eff, FX/(FSTAT FN)).
fn contact_tractcurv() -> Vec<(f64, f64, f64)> {
    let text = include_str!("data/contact_tractcurv_modified_fastsim.csv");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("case"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[1], v[2], v[4])
        })
        .collect()
}

/// The tractcurv case as this crate states it: G = 82 GPa, nu = 0.28,
/// CONTACT's printed semi-axes, N = 106.7 kN, mu0 = 0.36, Kalker's
/// coefficients from this crate's table; Modified FASTSIM with
/// CONTACT's k0, alpha_inf, beta and its exponential law written in
/// Polach's form: A = FKIN / FSTAT = 0.38, B = ln 2 / SABSH1 =
/// ln 2 / 0.99 s/m (CONTACT's SABSH1 is the half-value slip velocity), at
/// V = 10 m/s; parabolic bound (CONTACT's B = 3).
fn tractcurv_case(n: (usize, usize)) -> (Contact, FastsimOptions) {
    let m = Material::from_shear(8.2e10, 0.28).unwrap();
    let e = ContactEllipse::new(6.304e-3, 12.61e-3).unwrap();
    let c = Contact::new(m, e, 106.7e3, 0.36).unwrap();
    let o = FastsimOptions {
        nx: n.0,
        ny: n.1,
        bound: TractionBound::Parabolic,
        flexibility: Flexibility::Blended,
        modified: Some(SlopeReduction {
            k0: 0.54,
            alpha_inf: 0.02,
            beta: 0.62,
            falling_friction: Some(FallingFriction {
                a_ratio: 0.1368 / 0.36,
                b: std::f64::consts::LN_2 / 0.99,
            }),
            speed: 10.0,
        }),
    };
    (c, o)
}

/// Modified FASTSIM with velocity-dependent friction against CONTACT's
/// published curve (tractcurv, 4th series, 30 creepages from 1e-5 to
/// 0.25), this crate on 44 x 40 elements (CONTACT's 1376 elements in
/// contact are about 44 along x in 40 rows):
///
/// - full slip (xi >= 0.125): Fx / (mu0 N) equals CONTACT's FX/FSTAT/FN to
///   2e-4 (CONTACT prints 4 digits): the friction law, its slip velocity
///   and the bound's normalisation agree exactly;
/// - everywhere: within 1.5 % of CONTACT's peak value, and within 3.5 % of
///   CONTACT's value at each point;
/// - K_EFF (4 digits) to 0.6 %; the peak at the same creepage, 0.022, and
///   the same monotone fall after it.
///
/// The tolerance is CONTACT's own grid error: its first point (all
/// adhesion) is 3.2 % above the continuum value k G c^2 c11 xi of its own
/// printed K_EFF and FLX1 (asserted below: its march on a rectangular grid
/// starts each row with a whole step dx from the first interior cell,
/// where the leading edge lies on average half a cell ahead, so
/// 0.5 dx / a_j more traction), while this crate's FASTSIM is exact
/// there to 1e-4. The excess shrinks as the slip zone grows and vanishes
/// in full slip; the largest difference, 1.4 % of the peak at xi = 0.004,
/// is that bias. This crate's grid error is far smaller (44 x 40 against
/// 200 x 200: below 0.2 % of the peak, asserted).
#[test]
fn modified_fastsim_follows_contact_tractcurv() {
    let reference = contact_tractcurv();
    assert_eq!(reference.len(), 30);
    let (c, o) = tractcurv_case((44, 40));
    let (_, fine) = tractcurv_case((200, 200));
    println!("c11 = {:.4} (CONTACT 3.734)", c.kalker().c11);
    // CONTACT's own linear-regime excess: FX = -135.4 N at xi = 1e-5 with
    // K_EFF = 0.5391 and FLX1 = 0.5491e-4 mm^3/N = 8a/(3 G c11).
    let c11_contact: f64 = 8.0 * 6.304 / (3.0 * 82000.0 * 0.5491e-4);
    let continuum = 0.5391 * 8.2e10 * 6.304e-3 * 12.61e-3 * c11_contact * 1e-5;
    let excess = 135.4 / continuum - 1.0;
    println!("CONTACT's first point over its continuum value: {excess:.4}");
    assert!((excess - 0.032).abs() < 0.003, "{excess}");
    let mut s = FastsimSolver::new();
    let peak_ref = reference.iter().map(|r| -r.2).fold(0.0, f64::max);
    let mut ours = Vec::new();
    let (mut worst_peak, mut worst_rel, mut worst_k, mut worst_grid) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    println!("   xi      k CONTACT   k ours   F/muN CONTACT   ours     diff");
    for &(xi, k_ref, f_ref) in &reference {
        let w = creep(xi, 0.0, 0.0);
        let r = s.solve(&c, &w, &o).unwrap();
        let f = r.fx / c.mu_n();
        let d = f - f_ref;
        println!(
            "{xi:8.5} {k_ref:9.4} {:9.4} {f_ref:12.5} {f:11.5} {d:+9.5}",
            r.reduction_factor
        );
        worst_peak = worst_peak.max(d.abs() / peak_ref);
        worst_rel = worst_rel.max(d.abs() / f_ref.abs());
        worst_k = worst_k.max(rel(r.reduction_factor, k_ref));
        if xi >= 0.125 {
            assert!(d.abs() < 2e-4, "full slip at {xi}: {f} vs {f_ref}");
        }
        let rf = s.solve(&c, &w, &fine).unwrap();
        worst_grid = worst_grid.max((rf.fx - r.fx).abs() / (peak_ref * c.mu_n()));
        // The friction used is the law at w = V xi.
        let mu = 0.1368 + 0.2232 * (-std::f64::consts::LN_2 * 10.0 * xi / 0.99).exp();
        assert!(
            (r.friction_used - mu).abs() < 1e-12,
            "{xi}: {}",
            r.friction_used
        );
        ours.push(-f);
    }
    println!(
        "worst |dF|/peak = {worst_peak:.4}, |dF|/F = {worst_rel:.4}, k rel = {worst_k:.4}, \
         own grid 44x40 vs 200x200 = {worst_grid:.4} of the peak"
    );
    assert!(worst_peak < 0.015, "{worst_peak}");
    assert!(worst_rel < 0.035, "{worst_rel}");
    assert!(worst_k < 0.006, "{worst_k}");
    assert!(worst_grid < 0.002, "{worst_grid}");
    // Same shape: the peak at the same creepage, then a monotone fall to
    // the last point, as CONTACT's.
    let argmax = |v: &[f64]| {
        (0..v.len())
            .max_by(|&i, &j| v[i].partial_cmp(&v[j]).unwrap())
            .unwrap()
    };
    let refs: Vec<f64> = reference.iter().map(|r| -r.2).collect();
    let (i_ours, i_ref) = (argmax(&ours), argmax(&refs));
    assert_eq!(reference[i_ref].0, 0.022);
    assert_eq!(i_ours, i_ref, "peak at {}", reference[i_ours].0);
    for w in ours[i_ours..].windows(2) {
        assert!(w[1] < w[0], "falls after the peak: {w:?}");
    }
    assert!(ours[29] < 0.6 * ours[i_ours]);
}

/// With the falling law, plain FASTSIM (no slope reduction) peaks at a
/// smaller creepage and higher; Modified FASTSIM's initial slope is k0
/// times FASTSIM's (the falling law is mu0 at vanishing creepage).
#[test]
fn modified_fastsim_curve_peaks_later_than_fastsim_with_the_same_friction() {
    let (c, o) = tractcurv_case((40, 40));
    let r = o.modified.unwrap();
    let plain_falling = FastsimOptions {
        modified: Some(SlopeReduction {
            k0: 1.0,
            alpha_inf: 1.0,
            ..r
        }),
        ..o
    };
    let xs: Vec<f64> = (0..=70).map(|i| 1e-4 * 1.12f64.powi(i)).collect(); // to 0.28
    let unit = creep(1.0, 0.0, 0.0);
    let mut s = FastsimSolver::new();
    let curve = |s: &mut FastsimSolver, o: &FastsimOptions| -> Vec<f64> {
        fastsim_curve(s, &c, &unit, o, &xs)
            .unwrap()
            .iter()
            .map(|p| -p.result.fx / c.mu_n())
            .collect()
    };
    let (cm, cp) = (curve(&mut s, &o), curve(&mut s, &plain_falling));
    let argmax = |v: &[f64]| {
        (0..v.len())
            .max_by(|&i, &j| v[i].partial_cmp(&v[j]).unwrap())
            .unwrap()
    };
    let (im, ip) = (argmax(&cm), argmax(&cp));
    assert!(im > 0 && im < xs.len() - 1, "peak inside: {}", xs[im]);
    assert!(xs[im] > 1.5 * xs[ip], "{} vs {}", xs[im], xs[ip]);
    assert!(cm[im] < cp[ip]);
    assert!(cm[70] < 0.7 * cm[im], "falls: {} vs {}", cm[70], cm[im]);
    // Initial slope: k0 times FASTSIM's at xi = 1e-4 (both all adhesion,
    // the friction there 0.99995 mu0 and not in the adhesive traction).
    assert!((cm[0] / cp[0] - 0.54).abs() < 2e-3, "{}", cm[0] / cp[0]);
}

/// k0 = alpha_inf = 1 with a falling law is FASTSIM with the friction of
/// the law at this creepage, bit for bit; A = 1 or B = 0 is constant
/// friction, bit for bit.
#[test]
fn falling_friction_alone_is_fastsim_with_that_friction() {
    let (c, o) = tractcurv_case((30, 20));
    // Three flexibilities: the blend's weight counts mu N (the case's).
    let o = FastsimOptions {
        flexibility: Flexibility::Three,
        ..o
    };
    let r = o.modified.unwrap();
    let plain = FastsimOptions {
        modified: None,
        ..o
    };
    let mut s = FastsimSolver::new();
    for xi in [1e-3, 0.02, 0.2] {
        let w = creep(xi, 0.0, 0.0);
        let falling = FastsimOptions {
            modified: Some(SlopeReduction {
                k0: 1.0,
                alpha_inf: 1.0,
                ..r
            }),
            ..o
        };
        let a = s.solve(&c, &w, &falling).unwrap();
        let mu = a.friction_used;
        assert!(mu < 0.36);
        let cm = Contact::with_coefficients(
            *c.material(),
            *c.ellipse(),
            *c.kalker(),
            c.normal_load(),
            mu,
        )
        .unwrap();
        let b = s.solve(&cm, &w, &plain).unwrap();
        assert_eq!(
            (a.fx, a.fy, a.mz, a.slip_fraction),
            (b.fx, b.fy, b.mz, b.slip_fraction)
        );
        for law in [
            FallingFriction {
                a_ratio: 1.0,
                b: 0.7,
            },
            FallingFriction {
                a_ratio: 0.38,
                b: 0.0,
            },
        ] {
            let constant = FastsimOptions {
                modified: Some(SlopeReduction {
                    falling_friction: Some(law),
                    ..r
                }),
                ..o
            };
            let no_law = FastsimOptions {
                modified: Some(SlopeReduction {
                    falling_friction: None,
                    ..r
                }),
                ..o
            };
            let (p, q) = (
                s.solve(&c, &w, &constant).unwrap(),
                s.solve(&c, &w, &no_law).unwrap(),
            );
            assert_eq!(p, q);
            assert_eq!(p.friction_used, 0.36);
        }
    }
}

fn falling(a_ratio: f64, b: f64) -> Option<SlopeReduction> {
    modified(0.5, 0.5, 1.0).map(|m| SlopeReduction {
        falling_friction: Some(FallingFriction { a_ratio, b }),
        ..m
    })
}

#[test]
fn modified_fastsim_parameters_out_of_range_name_the_field() {
    let c = circle();
    let w = creep(1e-3, 0.0, 0.0);
    for (r, field) in [
        (modified(0.0, 0.5, 1.0), "fastsim.modified.k0"),
        (modified(1.2, 0.5, 1.0), "fastsim.modified.k0"),
        (modified(0.5, -0.1, 1.0), "fastsim.modified.alpha_inf"),
        (modified(0.5, 0.5, f64::NAN), "fastsim.modified.beta"),
        (modified(0.5, 0.5, 1e4), "fastsim.modified.beta"),
        (
            falling(0.005, 0.7),
            "fastsim.modified.falling_friction.a_ratio",
        ),
        (
            falling(1.5, 0.7),
            "fastsim.modified.falling_friction.a_ratio",
        ),
        (falling(0.4, -0.1), "fastsim.modified.falling_friction.b"),
        (
            falling(0.4, f64::INFINITY),
            "fastsim.modified.falling_friction.b",
        ),
        (
            modified(0.5, 0.5, 1.0).map(|m| SlopeReduction { speed: -1.0, ..m }),
            "speed",
        ),
    ] {
        let o = FastsimOptions {
            modified: r,
            ..three(10)
        };
        let e = FastsimSolver::new().solve(&c, &w, &o).unwrap_err();
        assert_eq!(e.field(), field);
    }
}

mod lane_pairs {
    include!("common/lane_pairs.rs");
}

/// The solve's lane-pair march (SSE2 here) gives the strip-by-strip
/// march's bits (tests/common/lane_pairs.rs; tests/web.rs runs the same
/// check in the browser).
#[test]
fn lane_pairs_give_the_strip_march_to_the_bit() {
    lane_pairs::lane_pairs_give_the_strip_march_to_the_bit();
}
