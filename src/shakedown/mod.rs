//! Rolling-contact limits of the steel: Johnson's shakedown map, computed
//! from the elastic stress fields, the operating point on it, and
//! Ekberg's surface fatigue index.
//!
//! # The map (Johnson 1989; Ponter, Hearle & Johnson 1985)
//!
//! The load factor p0/k (peak Hertz pressure over the shear yield stress
//! k) against the traction coefficient f = |F|/N, for a Hertz pressure
//! with a full-slip traction f p along the rolling direction, rolled
//! repeatedly over the same track. Four limits, each the largest load
//! factor at which its condition holds everywhere below the surface:
//!
//! | key | condition | material |
//! |---|---|---|
//! | `elastic_limit` | no yield in the first pass | any |
//! | `elastic_shakedown` | Melan: a residual stress of steady rolling keeps every state of every point's cycle within yield | elastic-perfectly plastic |
//! | `plastic_shakedown` | the stress range condition: every point's cycle fits within the yield surface about some centre | linear kinematic hardening |
//! | `surface` | `elastic_shakedown` for the surface layer alone | elastic-perfectly plastic |
//!
//! The regimes between them (Johnson 1989): below the elastic limit the
//! response is **elastic**; up to the elastic shakedown limit the first
//! passes yield, but residual stresses (and hardening) leave the steady
//! state elastic (**elastic shakedown**); up to the plastic shakedown
//! limit the steady cycle of plastic strain is closed (**plastic
//! shakedown**: cyclic plasticity, no net accumulation); beyond it the
//! plastic strain grows every pass (**ratchetting**; in line contact for
//! f > 0.26 that is the surface layer, above p0/k = 1/f). The ratchetting
//! boundary is therefore the plastic shakedown curve.
//!
//! - **Line contact** ([`line`]): plane strain under McEwen's field
//!   (closed form), Tresca in the x-z plane; the curves are nu-free except
//!   the elastic limit (nu = 0.3).
//! - **Point contact** ([`point`]): the circle, von Mises, nu = 0.3; the
//!   field superposed from rectangle loads ([`crate::subsurface`]) below
//!   the surface, with the exact surface stresses on the centre line
//!   ([`crate::surface`]); the elastic shakedown curve is a lower bound (a
//!   restricted class of residual stresses, see [`point`]).
//!
//! Both are computed offline by the functions of [`line`] and [`point`]
//! into a table (`table.rs`, f from 0 to 2); a test recomputes it
//! (`tests/shakedown_reference.rs`, `table_is_the_computation`: every
//! line row, four point rows), and `regenerate_shakedown_table` (ignored;
//! `RAILCONTACT_WRITE_TABLE=1 cargo test --release --test
//! shakedown_reference -- --ignored regenerate`) writes it. Reading the
//! table costs nothing at run time (interpolated linearly, steps of 0.01
//! up to f = 0.6); computing it takes 0.8 to 1.5 s (line, 89 traction
//! coefficients) and 10 to 25 s (point: the field 1.2 to 2.6 s, then
//! 0.1 to 0.25 s per coefficient) natively in release on this machine.
//!
//! # Measured against the published values
//!
//! (`tests/shakedown_reference.rs`; nu = 0.3; limits as p0/k.)
//!
//! | quantity | computed | published |
//! |---|---|---|
//! | line, principal shear below the centre, f = 0 | 0.3003 p0 at 0.786 a: first yield (Tresca) 3.33 | 0.300 p0 at 0.78 a (Johnson 1985, sec. 4.2) |
//! | line, von Mises first yield, f = 0 | p0 = 1.794 Y | 1.79 Y (ibid.) |
//! | line, elastic shakedown, f = 0 | 4.000 | 4.0 (Johnson & Jefferis 1963; Johnson 1985, sec. 9.2) |
//! | line, elastic shakedown meets 1/f | f = 0.3672 | 0.367 (Johnson 1989) |
//! | line, plastic shakedown, f = 0 | 4.000 | 4.0: both conditions reduce to the orthogonal shear 0.25 p0 |
//! | line, plastic shakedown meets 1/f | f = 0.256 | no verified figure |
//! | point, principal shear on the axis, f = 0 | 0.3099 p0; von Mises first yield p0 = 1.613 Y (2.79) | 0.31 p0 at 0.48 a, p0 = 1.60 Y (Johnson 1985, eq. 3.45) |
//! | point, plastic shakedown, f = 0 | 4.69 | 4.7 (Ponter, Hearle & Johnson 1985, as quoted by Johnson 1989) |
//! | point, elastic shakedown, f = 0 | 4.63 (lower bound) | 4.7 (ibid., a kinematic upper bound) |
//!
//! With traction, on the point-contact map the surface's centre line
//! governs the stress range limit from f = 0.24 (it falls to 3.61 at f =
//! 0.3 and 1.85 at 0.6, above 1/f: the trailing edge's tension is part of
//! the cycle), the Melan bound from f = 0.30 (3.28 at 0.3, 1.5 % below
//! 1/f, and within 1e-6 of 1/f from f = 0.5) and first yield from f =
//! 0.31 (Hamilton 1983 finds surface yield of a sliding sphere above f of
//! about 0.3). The grid's effect on the point-contact values is at most
//! 0.25 % (41 against 81 cells, depth step 0.025 a against 0.0125 a,
//! cycle over |x| <= 3 a against 5 a; `point_contact_grid_convergence`),
//! the surface values on the centre line are exact to 1e-12 p0.
//!
//! # The operating point
//!
//! [`shakedown_check`] places (f, p0/k) of a case on the map of
//! [`contact_kind_for`] its ellipse, names the [`Regime`] and gives
//! Ekberg's surface fatigue index:
//!
//! - Ekberg, Kabo & Andersson, Fatigue Fract. Engng Mater. Struct. 25
//!   (2002) 899-909: FI_surf = f - 2 pi a b k / (3 N) = f - k / p0 (since
//!   p0 = 3 N / (2 pi a b)); surface-initiated fatigue (ratchetting of the
//!   surface layer) is predicted for FI_surf > 0. It is the line-contact
//!   surface branch p0/k = 1/f (Johnson 1989) applied to any ellipse.
//!
//! Not implemented: Ekberg's subsurface index FI_sub (no verified copy of
//! its equation and of its Dang Van constant was at hand); the perfectly
//! plastic point-contact limit beyond the lower bound (it needs the
//! kinematic theorem's mechanisms or the full residual field); the
//! surface of the point contact off its centre line other than through
//! the grid (whose surface values carry about 1 % of f p0 inside the
//! contact and 4.5 % next to its edge); maps for ellipses other than the
//! circle and the line; rail-grade presets of k (EN 13674-1 specifies the
//! grades by hardness and tensile strength, not by a yield or shear yield
//! stress, and no published k per grade was verified).

mod cycle;
pub mod line;
pub mod point;
mod table;

pub(crate) use cycle::golden_min;
pub use cycle::min_enclosing_ball;

use crate::contact::Contact;
use serde::{Deserialize, Serialize};

/// Which map: plane-strain line contact or the circular point contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactKind {
    /// Plane strain (b/a -> infinity): Johnson's map.
    Line,
    /// The circle (b/a = 1): Ponter, Hearle & Johnson's map.
    Point,
}

impl ContactKind {
    /// The key as the JSON writes it.
    pub fn key(self) -> &'static str {
        match self {
            ContactKind::Line => "line",
            ContactKind::Point => "point",
        }
    }
}

/// The b/a from which a contact ellipse is placed on the line-contact map.
pub const LINE_CONTACT_FROM_B_OVER_A: f64 = 1.6;

/// The map for a contact ellipse of b/a (lateral over rolling semi-axis):
/// the line-contact map from b/a >= [`LINE_CONTACT_FROM_B_OVER_A`], the
/// point-contact (circle's) map below, including ellipses long in the
/// rolling direction (b/a < 1), for which the circle is the nearer of the
/// two maps.
///
/// The threshold is measured, not assumed: with the same field and yield
/// condition as the circle, the frictionless stress range limit of an
/// ellipse falls from the circle's 4.69 to the line's 4.0 quickly (4.51
/// at b/a = 1.25, 4.37 at 1.5, 4.28 at 1.75, 4.23 at 2, 4.05 at 5) and
/// passes halfway (4.35) near b/a = 1.6; the Melan bound does the same
/// (`tests/shakedown_reference.rs`,
/// `the_line_map_takes_over_between_b_over_a_1_25_and_2` and
/// `elliptic_contacts_lie_between_the_maps`). The first-yield limit
/// approaches the line's more slowly (2.84 at b/a = 2, 2.96 at 5 against
/// 2.79 and 3.11), so near the threshold the elastic limit of the chosen
/// map is off by up to 5 %. Ellipses between the two maps are not
/// interpolated.
pub fn contact_kind_for(b_over_a: f64) -> ContactKind {
    if b_over_a >= LINE_CONTACT_FROM_B_OVER_A {
        ContactKind::Line
    } else {
        ContactKind::Point
    }
}

/// The four limits of the map at one traction coefficient, each as p0/k.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShakedownLimits {
    /// First yield.
    pub elastic_limit: f64,
    /// Elastic shakedown, elastic-perfectly plastic (Melan).
    pub elastic_shakedown: f64,
    /// Plastic shakedown: the stress range condition (kinematic
    /// hardening); ratchetting beyond.
    pub plastic_shakedown: f64,
    /// Elastic shakedown of the surface layer alone (infinite for f = 0
    /// in line contact).
    pub surface: f64,
}

/// The traction coefficients of the table: 0 to 0.6 every 0.01, then to 2
/// every 0.05.
pub fn table_traction_coefficients() -> Vec<f64> {
    let mut f: Vec<f64> = (0..=60).map(|i| i as f64 / 100.0).collect();
    f.extend((13..=40).map(|i| i as f64 / 20.0));
    f
}

fn table_rows(kind: ContactKind) -> &'static [[f64; 4]] {
    match kind {
        ContactKind::Line => &table::LINE,
        ContactKind::Point => &table::POINT,
    }
}

/// The limits of the map at traction coefficient `f` (clamped to 0..=2),
/// interpolated linearly in the table (steps of 0.01 up to f = 0.6).
pub fn shakedown_limits(kind: ContactKind, f: f64) -> ShakedownLimits {
    let fs = table_traction_coefficients();
    let rows = table_rows(kind);
    let f = if f.is_finite() {
        f.clamp(0.0, fs[fs.len() - 1])
    } else {
        fs[fs.len() - 1]
    };
    let i = fs.partition_point(|&v| v <= f).clamp(1, fs.len() - 1);
    let t = (f - fs[i - 1]) / (fs[i] - fs[i - 1]);
    let lerp = |k: usize| {
        let (a, b) = (rows[i - 1][k], rows[i][k]);
        if a.is_finite() {
            a + t * (b - a)
        } else {
            // 1/f at f = 0: the surface limit grows without bound.
            b * fs[i] / f.max(fs[i] * 1e-300)
        }
    };
    ShakedownLimits {
        elastic_limit: lerp(0),
        elastic_shakedown: lerp(1),
        plastic_shakedown: lerp(2),
        surface: lerp(3),
    }
}

/// The source of `table.rs` for computed rows (one per
/// [`table_traction_coefficients`]): what `regenerate_shakedown_table`
/// writes. Numbers in Rust's shortest round-trip form, so the table holds
/// the computation's values exactly.
pub fn render_table(line: &[ShakedownLimits], point: &[ShakedownLimits]) -> String {
    let mut out = String::from(
        "//! The shakedown map's limits as computed by [`super::line`] and\n\
         //! [`super::point`] (default grid), one row per\n\
         //! [`super::table_traction_coefficients`]: elastic limit, elastic\n\
         //! shakedown, plastic shakedown, surface (p0/k). Written by\n\
         //! `tests/shakedown_reference.rs` (`regenerate_shakedown_table`);\n\
         //! `table_is_the_computation` recomputes it. Do not edit.\n\n",
    );
    for (name, rows) in [("LINE", line), ("POINT", point)] {
        out.push_str(&format!(
            "pub(super) static {name}: [[f64; 4]; {}] = [\n",
            rows.len()
        ));
        for r in rows {
            let v = [
                r.elastic_limit,
                r.elastic_shakedown,
                r.plastic_shakedown,
                r.surface,
            ];
            let cells: Vec<String> = v
                .iter()
                .map(|x| {
                    if x.is_finite() {
                        format!("{x:?}")
                    } else {
                        "f64::INFINITY".to_string()
                    }
                })
                .collect();
            out.push_str(&format!("    [{}],\n", cells.join(", ")));
        }
        out.push_str("];\n");
    }
    out
}

/// One curve of the map: (f, p0/k) points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShakedownCurve {
    /// `elastic_limit`, `elastic_shakedown`, `plastic_shakedown` or
    /// `surface`.
    pub key: &'static str,
    /// A label for the page.
    pub label: &'static str,
    /// Which map.
    pub contact: ContactKind,
    /// (f, p0/k) over 0 <= f <= 0.6, every 0.01 (the surface curve from
    /// the first finite value).
    pub points: Vec<[f64; 2]>,
}

/// The curves' keys and labels, in drawing order.
pub const CURVES: [(&str, &str); 4] = [
    ("elastic_limit", "elastic limit (first yield)"),
    (
        "elastic_shakedown",
        "elastic shakedown limit (perfectly plastic)",
    ),
    (
        "plastic_shakedown",
        "plastic shakedown limit (kinematic hardening); ratchetting above",
    ),
    ("surface", "surface layer: elastic shakedown limit"),
];

/// The map of one contact kind: the four curves over 0 <= f <= 0.6.
pub fn shakedown_map_for(kind: ContactKind) -> Vec<ShakedownCurve> {
    let fs = table_traction_coefficients();
    let rows = table_rows(kind);
    CURVES
        .iter()
        .enumerate()
        .map(|(k, &(key, label))| ShakedownCurve {
            key,
            label,
            contact: kind,
            points: fs
                .iter()
                .zip(rows)
                .filter(|(&f, r)| f <= 0.6 + 1e-12 && r[k].is_finite())
                .map(|(&f, r)| [f, r[k]])
                .collect(),
        })
        .collect()
}

/// Both maps: the line-contact curves, then the point-contact curves.
pub fn shakedown_map() -> Vec<ShakedownCurve> {
    let mut m = shakedown_map_for(ContactKind::Line);
    m.extend(shakedown_map_for(ContactKind::Point));
    m
}

/// Both maps as CSV, `contact,curve,traction_coefficient,load_factor`,
/// one line per point (what `railcontact shakedown-map` writes).
pub fn shakedown_map_csv() -> String {
    let mut out = String::from("contact,curve,traction_coefficient,load_factor\n");
    for c in shakedown_map() {
        for p in &c.points {
            out.push_str(&format!(
                "{},{},{},{}\n",
                c.contact.key(),
                c.key,
                p[0],
                p[1]
            ));
        }
    }
    out
}

/// Where the operating point lies (Johnson 1989).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// p0/k at or below the elastic limit.
    Elastic,
    /// Above the elastic limit, at or below the elastic shakedown limit.
    ElasticShakedown,
    /// Above the elastic shakedown limit, at or below the plastic
    /// shakedown limit (closed cycles of plastic strain).
    PlasticShakedown,
    /// Above the plastic shakedown limit (plastic strain accumulating).
    Ratchetting,
}

impl Regime {
    /// The regime of load factor `load_factor` against `limits`.
    pub fn of(load_factor: f64, limits: &ShakedownLimits) -> Regime {
        if load_factor <= limits.elastic_limit {
            Regime::Elastic
        } else if load_factor <= limits.elastic_shakedown {
            Regime::ElasticShakedown
        } else if load_factor <= limits.plastic_shakedown {
            Regime::PlasticShakedown
        } else {
            Regime::Ratchetting
        }
    }
}

/// The shakedown section of a report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShakedownReport {
    /// Shear yield strength k \[Pa\].
    pub shear_yield_strength: f64,
    /// p0 / k [-].
    pub load_factor: f64,
    /// f = |(Fx, Fy)| / N [-] of the model given.
    pub traction_coefficient: f64,
    /// The model whose forces give f (registry key).
    pub model: String,
    /// The map the point is placed on ([`contact_kind_for`] b/a).
    pub contact_kind: ContactKind,
    /// Where the operating point lies.
    pub regime: Regime,
    /// The map's elastic limit at f, p0/k [-].
    pub elastic_limit: f64,
    /// The map's elastic shakedown limit at f, p0/k [-].
    pub elastic_shakedown_limit: f64,
    /// The map's plastic shakedown limit at f, p0/k [-] (ratchetting
    /// above).
    pub plastic_shakedown_limit: f64,
    /// Ekberg's FI_surf = f - 2 pi a b k / (3 N) [-].
    pub fatigue_index_surface: f64,
}

/// The shakedown check of `contact` under the tangential force magnitude
/// `force` \[N\] of `model`, for the shear yield strength `k` \[Pa\]
/// (validated by the case).
pub fn shakedown_check(contact: &Contact, force: f64, k: f64, model: &str) -> ShakedownReport {
    let n = contact.normal_load();
    let f = force / n;
    let load_factor = contact.max_pressure() / k;
    // Ekberg, Kabo & Andersson 2002: FI_surf = f - 2 pi a b k / (3 N).
    let fi = f - 2.0 * std::f64::consts::PI * contact.a() * contact.b() * k / (3.0 * n);
    let kind = contact_kind_for(contact.ellipse().b_over_a());
    let limits = shakedown_limits(kind, f);
    ShakedownReport {
        shear_yield_strength: k,
        load_factor,
        traction_coefficient: f,
        model: model.to_string(),
        contact_kind: kind,
        regime: Regime::of(load_factor, &limits),
        elastic_limit: limits.elastic_limit,
        elastic_shakedown_limit: limits.elastic_shakedown,
        plastic_shakedown_limit: limits.plastic_shakedown,
        fatigue_index_surface: fi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::ContactEllipse;
    use crate::material::Material;

    #[test]
    fn the_surface_index_is_the_one_over_f_branch() {
        let e = ContactEllipse::new(0.007, 0.005).unwrap();
        let c = Contact::new(Material::STEEL, e, 1e5, 0.4).unwrap();
        let p0 = c.max_pressure();
        // FI_surf = 0 exactly on p0/k = 1/f.
        for f in [0.1, 0.3, 0.5] {
            let k = f * p0;
            let r = shakedown_check(&c, f * 1e5, k, "fastsim");
            assert!(r.fatigue_index_surface.abs() < 1e-12, "{r:?}");
        }
    }

    #[test]
    fn regimes_follow_the_limits_upwards() {
        let l = ShakedownLimits {
            elastic_limit: 3.0,
            elastic_shakedown: 4.0,
            plastic_shakedown: 4.5,
            surface: 5.0,
        };
        assert_eq!(Regime::of(2.9, &l), Regime::Elastic);
        assert_eq!(Regime::of(3.5, &l), Regime::ElasticShakedown);
        assert_eq!(Regime::of(4.2, &l), Regime::PlasticShakedown);
        assert_eq!(Regime::of(4.6, &l), Regime::Ratchetting);
        assert_eq!(Regime::of(f64::INFINITY, &l), Regime::Ratchetting);
    }

    #[test]
    fn limits_interpolate_the_table_and_clamp() {
        let fs = table_traction_coefficients();
        assert_eq!(fs.len(), table::LINE.len());
        assert_eq!(fs.len(), table::POINT.len());
        for kind in [ContactKind::Line, ContactKind::Point] {
            let rows = table_rows(kind);
            let l = shakedown_limits(kind, 0.3);
            assert_eq!(l.elastic_shakedown, rows[30][1]);
            let mid = shakedown_limits(kind, 0.305);
            assert!((mid.plastic_shakedown - 0.5 * (rows[30][2] + rows[31][2])).abs() < 1e-12);
            assert_eq!(shakedown_limits(kind, 9.0), shakedown_limits(kind, 2.0));
            assert_eq!(shakedown_limits(kind, -1.0), shakedown_limits(kind, 0.0));
            let nan = shakedown_limits(kind, f64::NAN);
            assert!(nan.elastic_limit.is_finite());
        }
        // Between f = 0 and 0.01 the line's surface limit follows 1/f.
        let s = shakedown_limits(ContactKind::Line, 0.005).surface;
        assert!((s - 200.0).abs() < 1e-6, "{s}");
    }

    #[test]
    fn the_map_has_four_curves_per_contact() {
        let m = shakedown_map();
        assert_eq!(m.len(), 8);
        for c in &m {
            assert!(c.points.len() >= 60, "{}", c.key);
            assert!(c.points.iter().all(|p| p[1].is_finite() && p[1] > 0.0));
            assert!(c.points.last().unwrap()[0] <= 0.6 + 1e-12);
        }
    }

    #[test]
    fn contact_kind_by_b_over_a() {
        assert_eq!(contact_kind_for(1.0), ContactKind::Point);
        assert_eq!(contact_kind_for(0.2), ContactKind::Point);
        assert_eq!(contact_kind_for(1.59), ContactKind::Point);
        assert_eq!(contact_kind_for(1.6), ContactKind::Line);
        assert_eq!(contact_kind_for(50.0), ContactKind::Line);
    }
}
