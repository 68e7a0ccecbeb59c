//! Reference tests for the creep-force saturation laws (src/laws/).
//!
//! References: (1) values computed independently in Python with mpmath at
//! 40 digits straight from the published formulas (script below), (2)
//! closed-form limits and identities of each law, (3) Kalker's linear
//! theory (src/linear.rs) for the slope at zero creepage.

use railcontact::case::parse_case;
use railcontact::contact::Contact;
use railcontact::creepage::Creepage;
use railcontact::hertz::ContactEllipse;
use railcontact::kalker::{kalker_coefficients_tabulated, KalkerCoefficients};
use railcontact::laws::polach::{polach2005_saturation, polach_saturation, spin_factor_km};
use railcontact::laws::{creep_force_law, Law, LawForces, LawParams, Polach2005Params, ALL_LAWS};
use railcontact::linear::creep_force_linear;
use railcontact::material::Material;
use std::f64::consts::PI;

/// Rolling speed of the reference cases [m/s] (only Polach 2005 uses it).
const V: f64 = 20.0;

/// A contact with given coefficients (the laws do not use nu).
fn contact(g: f64, e: ContactEllipse, k: KalkerCoefficients, load: f64, mu: f64) -> Contact {
    let m = Material::from_shear(g, 0.25).unwrap();
    Contact::with_coefficients(m, e, k, load, mu).unwrap()
}

/// The reference contact: G = 8.2e10 Pa, a = 6 mm, b = 4 mm, Kalker's
/// b/a = 0.7, nu = 0.25 row (c11 = 4.54, c22 = 4.21, c23 = 1.95: used as
/// given numbers, the ellipse need not be exactly b/a = 0.7 for these
/// tests), N = 80 kN, mu = 0.35; the speed is V = 20 m/s.
fn reference_with(g: f64, load: f64, mu: f64) -> Contact {
    let e = ContactEllipse::new(0.006, 0.004).unwrap();
    contact(
        g,
        e,
        kalker_coefficients_tabulated(0.7, 0.25).unwrap(),
        load,
        mu,
    )
}

fn reference() -> Contact {
    reference_with(8.2e10, 8e4, 0.35)
}

fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
    Creepage::new(xi, eta, phi).unwrap()
}

fn force(law: Law, c: &Contact, w: &Creepage, p: &LawParams) -> LawForces {
    creep_force_law(law, c, w, V, p).unwrap()
}

fn with_polach(p: Polach2005Params) -> LawParams {
    LawParams { polach2005: p }
}

fn has_spin(law: Law) -> bool {
    matches!(
        law,
        Law::ShenHedrickElkins | Law::Polach2000 | Law::Polach2005
    )
}

/// One reference point: (xi, eta, phi [rad/m], Fx [N], Fy [N]).
type Row = (f64, f64, f64, f64, f64);

/// Values from tests/data/laws_reference.py (mpmath, mp.dps = 40), an independent
/// transcription of the formulas: Handbook eqs 4.23-4.26 for the heuristic
/// laws, SHE 1983, Polach 1999 with the published delta-form of K_M and the
/// -(9/16) a Q mu K_M [1 + 6.3(1 - e^(-a/b))] phi / s_C spin force (not the
/// simplified form the Rust code uses), Polach 2005 with
/// 1 + (kA eps)^2, and the mu Q guard. Rows: (xi, eta, phi, Fx, Fy).
#[rustfmt::skip]
const REFERENCE: [(&str, [Row; 4]); 8] = [
    ("vermeulen_johnson", [
        (0.002, -0.001, 0.5, -14006.825389291058, 6494.354062655876),
        (0.01, 0.004, -2.0, -26252.21905242508, -9737.607243234324),
        (-0.0003, 0.0, 0.0, 2595.7944511477954, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -3941.6953808330327)]),
    ("shen_hedrick_elkins", [
        (0.002, -0.001, 0.5, -14331.264861593563, -894.133609898327),
        (0.01, 0.004, -2.0, -27965.18765485203, 1395.8078051478612),
        (-0.0003, 0.0, 0.0, 2595.7944511477954, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -27390.317628366036)]),
    ("exponential", [
        (0.002, -0.001, 0.5, -12831.439344501343, 5949.378815016592),
        (0.01, 0.004, -2.0, -25379.08364344912, -9413.73939549963),
        (-0.0003, 0.0, 0.0, 2556.116825819548, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -3850.7558468210777)]),
    ("tanh", [
        (0.002, -0.001, 0.5, -15407.972986158518, 7144.005096005216),
        (0.01, 0.004, -2.0, -26194.20315297516, -9716.087689341448),
        (-0.0003, 0.0, 0.0, 2672.25806377919, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -4112.675392619955)]),
    ("arctan", [
        (0.002, -0.001, 0.5, -13507.069873335888, 6262.639225412344),
        (0.01, 0.004, -2.0, -23161.771593052697, -8591.282679008975),
        (-0.0003, 0.0, 0.0, 2660.4830539807544, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -4070.385435994719)]),
    ("polach2000", [
        (0.002, -0.001, 0.5, -14796.204187464373, -1628.0848427555281),
        (0.01, 0.004, -2.0, -25503.96709771122, 8436.110017769503),
        (-0.0003, 0.0, 0.0, 2670.3657748239502, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -20110.026105803783)]),
    ("polach2005_dry", [
        (0.002, -0.001, 0.5, -10163.638813458858, -3932.573821392787),
        (0.01, 0.004, -2.0, -17894.243863452444, 9803.474805204401),
        (-0.0003, 0.0, 0.0, 1868.5631398599342, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -18768.273850245558)]),
    ("polach2005_wet", [
        (0.002, -0.001, 0.5, -3451.1632093714575, -7296.699328387255),
        (0.01, 0.004, -2.0, -12232.520974348943, 13177.819299164861),
        (-0.0003, 0.0, 0.0, 535.8759285684228, 0.0),
        (0.0, 0.0005, 3.0, 0.0, -16796.12504870185)]),
];

// Made by tests/data/laws_reference.py (python3, mpmath), which prints
// this table and checks the pasted numbers against its own.

fn law_and_params(key: &str) -> (Law, LawParams) {
    match key {
        "polach2005_dry" => (Law::Polach2005, with_polach(Polach2005Params::DRY)),
        "polach2005_wet" => (Law::Polach2005, with_polach(Polach2005Params::WET)),
        _ => (
            *ALL_LAWS.iter().find(|l| l.name() == key).unwrap(),
            LawParams::default(),
        ),
    }
}

#[test]
fn reference_values_match_mpmath_transcription_of_the_papers() {
    // Tolerance: 1e-12 relative to the resultant, i.e. rounding only; the
    // Python side is an independent transcription of the published forms.
    for (key, rows) in REFERENCE {
        let (law, params) = law_and_params(key);
        for (xi, eta, phi, fx, fy) in rows {
            let f = force(law, &reference(), &creep(xi, eta, phi), &params);
            let scale = fx.hypot(fy).max(1.0);
            assert!(
                (f.fx - fx).abs() <= 1e-12 * scale && (f.fy - fy).abs() <= 1e-12 * scale,
                "{key} at ({xi}, {eta}, {phi}): got ({}, {}), want ({fx}, {fy})",
                f.fx,
                f.fy
            );
        }
    }
}

/// Relative slope error against Kalker's linear theory at a creepage so
/// small that the reduced creepage is about 3e-6 (xi, eta = 1e-8) or the
/// linear spin force about 7e-6 of mu N (phi = 1e-5 rad/m): the cubic laws
/// then differ from their slope by u/3, about 1e-6 and 2e-6.
fn slope_errors(law: Law, params: &LawParams) -> Vec<(&'static str, f64)> {
    let reduction = if law == Law::Polach2005 {
        (params.polach2005.k_a + params.polach2005.k_s) / 2.0
    } else {
        1.0
    };
    let mut out = Vec::new();
    let c = reference();
    for (axis, cr, factor) in [
        ("xi", Creepage::new(1e-8, 0.0, 0.0).unwrap(), reduction),
        ("eta", Creepage::new(0.0, 1e-8, 0.0).unwrap(), reduction),
        ("phi", Creepage::new(0.0, 0.0, 1e-5).unwrap(), 1.0),
    ] {
        if axis == "phi" && !has_spin(law) {
            continue;
        }
        let lin = creep_force_linear(&c, &cr);
        let f = force(law, &c, &cr, params);
        let (got, want) = if axis == "xi" {
            (f.fx, lin.fx * factor)
        } else {
            (f.fy, lin.fy * factor)
        };
        out.push((axis, (got / want - 1.0).abs()));
    }
    out
}

#[test]
fn slope_at_zero_creepage_is_kalker_linear_theory_for_every_law() {
    // Claim (README, "Physics and sources"): slope = linear theory to
    // < 2e-5 (Polach 2005: (kA + kS)/2 times it, the paper's initial-slope
    // reduction; its spin term is not reduced). Measured errors are
    // printed (--nocapture): at most 2.2e-6.
    for law in ALL_LAWS {
        let sets: Vec<LawParams> = if law == Law::Polach2005 {
            vec![
                with_polach(Polach2005Params::DRY),
                with_polach(Polach2005Params::WET),
            ]
        } else {
            vec![LawParams::default()]
        };
        for p in sets {
            for (axis, err) in slope_errors(law, &p) {
                eprintln!("slope error {:>20} {axis:>3}: {err:.2e}", law.name());
                assert!(err < 2e-5, "{} {axis}: {err}", law.name());
            }
        }
    }
}

#[test]
fn spin_free_laws_ignore_spin() {
    for law in [
        Law::VermeulenJohnson,
        Law::Exponential,
        Law::Tanh,
        Law::Arctan,
    ] {
        let f = force(
            law,
            &reference(),
            &creep(0.0, 0.0, 500.0),
            &LawParams::default(),
        );
        assert_eq!(f, LawForces::default(), "{}", law.name());
    }
}

/// A small deterministic generator (64-bit LCG, Knuth's MMIX constants).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    /// Signed log-uniform magnitude in [10^lo_exp, 1] * max, or an exact
    /// end value (0, +-max) one time in five each way.
    fn creepage(&mut self, max: f64, lo_exp: f64) -> f64 {
        let r = self.next();
        if r < 0.1 {
            0.0
        } else if r < 0.2 {
            if self.next() < 0.5 {
                max
            } else {
                -max
            }
        } else {
            let m = max * 10f64.powf(self.range(lo_exp, 0.0));
            if self.next() < 0.5 {
                m
            } else {
                -m
            }
        }
    }
}

fn random_row(r: &mut Lcg) -> KalkerCoefficients {
    // A random tabulated row and column of Kalker's table.
    let rows = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];
    let g = rows[(r.next() * 10.0) as usize % 10];
    let b_over_a = if r.next() < 0.5 { g } else { 1.0 / g };
    let nu = [0.0, 0.25, 0.5][(r.next() * 3.0) as usize % 3];
    kalker_coefficients_tabulated(b_over_a, nu).unwrap()
}

#[test]
fn resultant_never_exceeds_mu_n_on_a_dense_random_sweep() {
    // 30 000 random cases x 7 laws (+ 2 extra Polach 2005 parameter sets),
    // including the range ends: creepage +-1, spin +-1000 rad/m, friction
    // down to 1e-4 (the floor of every model), loads from 1 N, speeds
    // 0..200 m/s. Bound:
    // |F| <= mu N (1 + 1e-12), rounding only.
    let mut r = Lcg(0x5eed_1aa5);
    let sets = [
        Polach2005Params::DRY,
        Polach2005Params::WET,
        Polach2005Params::NONE,
    ];
    for _ in 0..30_000 {
        let a = 10f64.powf(r.range(-4.0, -1.5));
        let b = (a * 10f64.powf(r.range(-1.2, 1.2))).clamp(1e-6, 1.0);
        // Drawn in the order of the former input struct's fields.
        let g = 10f64.powf(r.range(9.0, 11.5));
        let k = random_row(&mut r);
        let load = 10f64.powf(r.range(0.0, 6.5));
        let mu = if r.next() < 0.05 {
            1e-4
        } else {
            r.range(0.01, 2.0)
        };
        let speed = if r.next() < 0.2 {
            0.0
        } else {
            r.range(0.0, 200.0)
        };
        let c = contact(g, ContactEllipse::new(a, b).unwrap(), k, load, mu);
        let w = creep(
            r.creepage(1.0, -8.0),
            r.creepage(1.0, -8.0),
            r.creepage(1000.0, -6.0),
        );
        let mu_n = c.mu_n();
        for law in ALL_LAWS {
            let p = with_polach(sets[(r.next() * 3.0) as usize % 3]);
            let f = creep_force_law(law, &c, &w, speed, &p).unwrap();
            let case = format!("{c:?} {w:?} V = {speed}");
            assert!(
                f.fx.is_finite() && f.fy.is_finite(),
                "{} {case}",
                law.name()
            );
            assert!(
                f.magnitude() <= mu_n * (1.0 + 1e-12),
                "{}: |F| = {} > mu N = {mu_n} for {case}",
                law.name(),
                f.magnitude()
            );
        }
    }
}

#[test]
fn large_creepage_tends_to_mu_n() {
    // xi = 1: reduced creepage u = G c^2 c11 / (mu N) = 319 for the
    // reference contact. Each law is checked against its own asymptote.
    let (contact, w) = (reference(), creep(1.0, 0.0, 0.0));
    let mu_n = 0.35 * 8e4;
    let c = (0.006f64 * 0.004).sqrt();
    let u = 8.2e10 * c * c * 4.54 / mu_n;
    let p = LawParams::default();
    let ratio = |law| force(law, &contact, &w, &p).magnitude() / mu_n;
    // VJ and SHE: exactly mu N for u >= 3.
    assert_eq!(ratio(Law::VermeulenJohnson), 1.0);
    assert_eq!(ratio(Law::ShenHedrickElkins), 1.0);
    // 1 - exp(-319) and tanh(319) are 1 in f64.
    assert_eq!(ratio(Law::Exponential), 1.0);
    assert_eq!(ratio(Law::Tanh), 1.0);
    // arctan: 1 - 4/(pi^2 u) + O(u^-3).
    assert!((ratio(Law::Arctan) - (1.0 - 4.0 / (PI * PI * u))).abs() < 1e-8);
    // Polach 2000: 1 - (4 / (3 pi)) eps^-3 + ..., eps = (pi/4) u.
    assert!((ratio(Law::Polach2000) - 1.0).abs() < 1e-6);
    // Opposes the creepage.
    assert!(force(Law::Polach2000, &contact, &w, &p).fx < 0.0);
}

#[test]
fn polach2005_tends_to_a_mu0_at_large_slip_velocity_and_mu0_at_rest() {
    // V = 200 m/s, xi = 1: w = 200 m/s, exp(-B w) = exp(-120) ~ 0, so
    // mu -> A mu0. Remainder of the saturation: (2/pi)(1/(kS eps) - ...).
    let (contact, w) = (reference(), creep(1.0, 0.0, 0.0));
    let at = |speed, p: &LawParams| creep_force_law(Law::Polach2005, &contact, &w, speed, p);
    for set in [Polach2005Params::DRY, Polach2005Params::WET] {
        let f = at(200.0, &with_polach(set)).unwrap();
        let limit = set.a_ratio * 0.35 * 8e4;
        let c = (0.006f64 * 0.004).sqrt();
        let eps = PI / 4.0 * 8.2e10 * c * c * 4.54 / limit;
        let remainder = 2.0 / PI / (set.k_s * eps);
        assert!(
            (f.magnitude() / limit - 1.0).abs() <= remainder,
            "{set:?}: {}",
            f.magnitude() / limit
        );
    }
    // V = 0: w = 0, mu = mu0, so the large-creepage limit is mu0 N.
    let f = at(0.0, &LawParams::default()).unwrap();
    assert!((f.magnitude() / (0.35 * 8e4) - 1.0).abs() < 1e-2);
    assert!(f.magnitude() <= 0.35 * 8e4);
}

#[test]
fn odd_symmetry_in_each_creepage() {
    // Flipping xi flips Fx and keeps Fy; flipping (eta, phi) together flips
    // Fy and keeps Fx; pure eta and pure phi are odd. Exact in f64 (the
    // formulas only see |.| and signs).
    let mut r = Lcg(42);
    for _ in 0..2000 {
        let xi = r.creepage(0.05, -6.0);
        let eta = r.creepage(0.05, -6.0);
        let phi = r.creepage(20.0, -4.0);
        for law in ALL_LAWS {
            let p = LawParams::default();
            let f = force(law, &reference(), &creep(xi, eta, phi), &p);
            let fx = force(law, &reference(), &creep(-xi, eta, phi), &p);
            let fyp = force(law, &reference(), &creep(xi, -eta, -phi), &p);
            assert_eq!((fx.fx, fx.fy), (-f.fx, f.fy), "{} xi", law.name());
            assert_eq!((fyp.fx, fyp.fy), (f.fx, -f.fy), "{} eta,phi", law.name());
            let e = force(law, &reference(), &creep(0.0, eta, 0.0), &p);
            let em = force(law, &reference(), &creep(0.0, -eta, 0.0), &p);
            assert_eq!(em.fy, -e.fy, "{} eta", law.name());
            let s = force(law, &reference(), &creep(0.0, 0.0, phi), &p);
            let sm = force(law, &reference(), &creep(0.0, 0.0, -phi), &p);
            assert_eq!(sm.fy, -s.fy, "{} phi", law.name());
        }
    }
}

#[test]
fn forces_oppose_the_creepage_with_kalker_signs() {
    for law in ALL_LAWS {
        let p = LawParams::default();
        let f = force(law, &reference(), &creep(1e-3, 0.0, 0.0), &p);
        assert!(f.fx < 0.0 && f.fy == 0.0, "{}", law.name());
        let f = force(law, &reference(), &creep(0.0, 1e-3, 0.0), &p);
        assert!(f.fy < 0.0 && f.fx == 0.0, "{}", law.name());
        if has_spin(law) {
            let f = force(law, &reference(), &creep(0.0, 0.0, 1.0), &p);
            assert!(f.fy < 0.0 && f.fx == 0.0, "{} spin", law.name());
        }
    }
}

#[test]
fn zero_creepage_gives_exactly_zero_force_not_nan() {
    for law in ALL_LAWS {
        let f = force(
            law,
            &reference(),
            &creep(0.0, 0.0, 0.0),
            &LawParams::default(),
        );
        assert_eq!(f, LawForces::default(), "{}", law.name());
    }
}

#[test]
fn tiny_friction_and_tiny_load_stay_finite_and_bounded() {
    // The smallest load allowed is 1e-3 N (limits::NORMAL_LOAD), the
    // smallest friction 1e-4 (limits::FRICTION).
    for (mu, n) in [(1e-4, 8e4), (0.3, 1e-3), (1e-4, 1e-3), (2.0, 1e7)] {
        let c = reference_with(8.2e10, n, mu);
        for (xi, eta, phi) in [(1.0, 1.0, 1000.0), (1e-12, 0.0, 0.0), (0.0, 0.0, -1000.0)] {
            for law in ALL_LAWS {
                let f = force(law, &c, &creep(xi, eta, phi), &LawParams::default());
                assert!(f.fx.is_finite() && f.fy.is_finite(), "{}", law.name());
                assert!(f.magnitude() <= mu * n * (1.0 + 1e-12), "{}", law.name());
            }
        }
    }
}

#[test]
fn zero_c23_means_no_spin_force() {
    let mut k = kalker_coefficients_tabulated(0.7, 0.25).unwrap();
    k.c23 = 0.0;
    let c = contact(
        8.2e10,
        ContactEllipse::new(0.006, 0.004).unwrap(),
        k,
        8e4,
        0.35,
    );
    for law in ALL_LAWS {
        assert_eq!(
            force(law, &c, &creep(0.0, 0.0, 10.0), &LawParams::default()),
            LawForces::default(),
            "{}",
            law.name()
        );
    }
}

/// The field a case with the reference contact and `extra` members
/// fails on when read (a creepage checks itself) or resolved.
fn resolve_error(extra: &str) -> String {
    let json = format!(
        r#"{{"normal_load": 8e4, "friction": 0.35,
            "contact": {{"semi_axes": {{"a": 0.006, "b": 0.004}}}}{extra}}}"#
    );
    parse_case(&json)
        .and_then(|c| c.resolve())
        .unwrap_err()
        .field()
        .to_string()
}

/// The laws take a validated contact and creepage: bad inputs are caught
/// where those are made (`Creepage::new`, `Contact::new`), and the speed
/// and the law parameters where a case is resolved.
#[test]
fn nan_and_out_of_range_inputs_are_typed_errors() {
    let e = Creepage::new(f64::NAN, 0.0, 0.0).unwrap_err();
    assert_eq!(e.field(), "creepage.longitudinal");
    assert_eq!(resolve_error(r#", "speed": 200.1"#), "speed");
    assert_eq!(
        resolve_error(r#", "creepage": {"longitudinal": 1.5}"#),
        "creepage.longitudinal"
    );
    let mut bad = Polach2005Params::DRY;
    bad.k_a = 1.5;
    let e = with_polach(bad).validate().unwrap_err();
    assert_eq!(e.field(), "laws.polach2005.k_a");
    assert_eq!(
        resolve_error(
            r#", "laws": {"polach2005": {"k_a": 1.5, "k_s": 0.4, "a_ratio": 0.4, "b": 0.6}}"#
        ),
        "laws.polach2005.k_a"
    );
    let e = Contact::new(*reference().material(), *reference().ellipse(), 8e4, 0.0);
    assert_eq!(e.unwrap_err().field(), "friction");
}

#[test]
fn shen_hedrick_elkins_without_spin_is_vermeulen_johnson() {
    let p = LawParams::default();
    for (xi, eta) in [(1e-3, 2e-3), (-0.02, 0.0), (0.0, -5e-4)] {
        let (c, w) = (reference(), creep(xi, eta, 0.0));
        assert_eq!(
            force(Law::ShenHedrickElkins, &c, &w, &p),
            force(Law::VermeulenJohnson, &c, &w, &p)
        );
    }
}

#[test]
fn shen_hedrick_elkins_saturates_both_components_by_the_same_factor() {
    let (c, w) = (reference(), creep(2e-3, 1e-3, 2.0));
    let f = force(Law::ShenHedrickElkins, &c, &w, &LawParams::default());
    let lin = creep_force_linear(&c, &w);
    assert!((f.fx / lin.fx - f.fy / lin.fy).abs() < 1e-14);
    let u = lin.fx.hypot(lin.fy) / (0.35 * 8e4);
    let cubic = u - u * u / 3.0 + u * u * u / 27.0;
    assert!((f.magnitude() / (0.35 * 8e4) - cubic).abs() < 1e-14);
}

#[test]
fn polach2005_without_reduction_is_polach2000_with_and_without_spin() {
    let none = with_polach(Polach2005Params::NONE);
    for (xi, eta, phi) in [(2e-3, -1e-3, 0.5), (0.3, 0.1, -40.0), (0.0, 4e-4, 0.0)] {
        let (c, w) = (reference(), creep(xi, eta, phi));
        assert_eq!(
            force(Law::Polach2005, &c, &w, &none),
            force(Law::Polach2000, &c, &w, &none)
        );
    }
}

#[test]
fn polach2005_denominator_is_one_plus_ka_eps_squared() {
    // With kA = kS = k and A = 1, Polach 2005 with G equals Polach 2000
    // with k G (no spin): the whole curve is Polach 2000 at eps' = k eps.
    // That holds for 1 + (kA eps)^2 and fails for the circulating
    // 1 + kA eps^2 (REFERENCES.md).
    let k = 0.3;
    let p = with_polach(Polach2005Params {
        k_a: k,
        k_s: k,
        a_ratio: 1.0,
        b: 0.0,
    });
    for xi in [1e-5, 1e-4, 1e-3, 1e-2, 0.1] {
        let w = creep(xi, 0.0, 0.0);
        let scaled = reference_with(8.2e10 * k, 8e4, 0.35);
        let f5 = force(Law::Polach2005, &reference(), &w, &p).fx;
        let f0 = force(Law::Polach2000, &scaled, &w, &p).fx;
        assert!((f5 - f0).abs() <= 1e-12 * f0.abs(), "xi = {xi}");
    }
    // At kA eps = 1 the adhesion term is exactly 1/2 (the port's form would
    // give kA / (1 + kA) = 0.2308 at eps = 1/kA for kA = 0.3).
    let (ka, ks) = (0.3, 0.1);
    let got = polach2005_saturation(1.0 / ka, ka, ks);
    assert!((got - 2.0 / PI * (0.5 + (ks / ka).atan())).abs() < 1e-15);
}

#[test]
fn polach2000_splits_along_the_creepage_as_the_paper() {
    // Fx / Fy = xi / eta (Polach: Fx = F sx/s, Fy = F sy/s), not
    // (c11 xi) / (c22 eta).
    let f = force(
        Law::Polach2000,
        &reference(),
        &creep(2e-3, 1e-3, 0.0),
        &LawParams::default(),
    );
    assert!((f.fx / f.fy - 2.0).abs() < 1e-14);
}

#[test]
fn polach_closed_form_points() {
    // eps = 1: (2/pi)(1/2 + pi/4); eps -> inf: 1; K_M minimum -sqrt(3)/8
    // at eps_M = 1/sqrt(3) (from the published delta form).
    assert!((polach_saturation(1.0) - (0.5 + 1.0 / PI)).abs() < 1e-15);
    assert_eq!(polach_saturation(f64::INFINITY), 1.0);
    assert!((spin_factor_km(1.0 / 3f64.sqrt()) + 3f64.sqrt() / 8.0).abs() < 1e-15);
}

#[test]
fn polach2005_parameter_sets_are_the_published_ones() {
    // Polach 2005 recommended sets as circulated (see src/laws/polach.rs
    // for the provenance caveat).
    let d = Polach2005Params::DRY;
    assert_eq!((d.k_a, d.k_s, d.a_ratio, d.b), (1.0, 0.4, 0.4, 0.6));
    assert_eq!(Polach2005Params::DRY_FRICTION, 0.55);
    let w = Polach2005Params::WET;
    assert_eq!((w.k_a, w.k_s, w.a_ratio, w.b), (0.3, 0.1, 0.4, 0.2));
    assert_eq!(Polach2005Params::WET_FRICTION, 0.30);
}

#[test]
fn polach_spin_only_force_peaks_below_mu_q() {
    // Pure spin: |Fy| = (9/16) mu Q [1 + 6.3(1 - e^(-a/b))] |K_M|, at most
    // (9/16)(sqrt(3)/8) mu Q times the shape factor; checked on a sweep.
    let c = reference();
    let shape = 1.0 + 6.3 * (1.0 - (-0.006f64 / 0.004).exp());
    let peak = 9.0 / 16.0 * 3f64.sqrt() / 8.0 * shape;
    let mut max: f64 = 0.0;
    for k in 0..4000 {
        let phi = 10f64.powf(-3.0 + 6.0 * k as f64 / 4000.0);
        let f = force(
            Law::Polach2000,
            &c,
            &creep(0.0, 0.0, phi),
            &LawParams::default(),
        );
        max = max.max(f.fy.abs() / (0.35 * 8e4));
    }
    assert!(
        max <= peak * (1.0 + 1e-12) && max > 0.99 * peak,
        "{max} vs {peak}"
    );
}

#[test]
fn polach_guard_caps_additive_spin_force_at_mu_q() {
    // eta = -3e-3, phi = -1 rad/m on the reference contact: Polach's creep
    // part is 0.686 mu Q and its spin part 0.460 mu Q, of the same sense, so
    // the published sum (1.146 mu Q) breaks the Coulomb bound; the guard
    // scales it back onto mu Q, direction kept (pure +y here).
    let mu_q = 0.35 * 8e4;
    let f = force(
        Law::Polach2000,
        &reference(),
        &creep(0.0, -3e-3, -1.0),
        &LawParams::default(),
    );
    assert_eq!(f.fx, 0.0);
    assert!((f.fy / mu_q - 1.0).abs() < 1e-14, "{}", f.fy / mu_q);
}
