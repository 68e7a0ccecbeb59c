//! The normal contact problem: the Hertz contact ellipse and its pressure.
//!
//! Sources: K.L. Johnson, *Contact Mechanics*, CUP 1985, sec. 4.2, the
//! elliptic-integral relations for A, B and the approach (cited here as
//! eqs 4.39-4.41; they restate the ellipsoidal-pressure results of
//! sec. 3.7; the equation numbers were not checked against the print);
//! seed 001 (Xia, Cole, Wolfs),
//! p0 = 3N / (2 pi a b) and the load scaling eq. 26; seed 000 (Handbook of
//! Railway Vehicle Dynamics) eq. 4.20, a = a1 N^(1/3).
//!
//! The gap between the undeformed bodies is h = A x^2 + B y^2 with A along
//! the rolling direction x and B laterally. Both bodies share one
//! [`Material`], so 1/E* = 2 (1 - nu^2)/E ([`Material::contact_modulus`]).
//! The eccentricity equation is solved exactly with the complete elliptic
//! integrals of [`crate::elliptic`] (no curve fits).
//!
//! ```
//! use railcontact::hertz::hertz_ellipse_from_curvatures;
//! use railcontact::material::Material;
//! // A circle: A = B = 1/(2R) with R = 0.1 m, N = 10 kN.
//! let s = hertz_ellipse_from_curvatures(5.0, 5.0, 1e4, &Material::STEEL).unwrap();
//! let estar = Material::STEEL.contact_modulus();
//! let a = (3.0 * 1e4 * 0.1 / (4.0 * estar)).powf(1.0 / 3.0); // Johnson eq. 4.22
//! assert!((s.ellipse.a - a).abs() < 1e-14 * a);
//! assert_eq!(s.ellipse.a, s.ellipse.b);
//! ```

use crate::elliptic::{ellip_d, ellip_k};
use crate::error::{out_of_range, InputError};
use crate::fmath::Libm;
use crate::limits;
use crate::material::Material;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A contact ellipse: semi-axis `a` along the rolling direction x and `b`
/// laterally along y. Deserialising checks the semi-axes (as
/// [`ContactEllipse::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SemiAxesFields")]
pub struct ContactEllipse {
    /// Semi-axis along the rolling direction a \[m\], 1e-6..1.
    pub a: f64,
    /// Lateral semi-axis b \[m\], 1e-6..1.
    pub b: f64,
}

/// The semi-axes of a [`ContactEllipse`] as written, before the check.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SemiAxesFields {
    a: f64,
    b: f64,
}

impl TryFrom<SemiAxesFields> for ContactEllipse {
    type Error = InputError;

    fn try_from(f: SemiAxesFields) -> Result<Self, InputError> {
        ContactEllipse::new(f.a, f.b)
    }
}

impl ContactEllipse {
    /// Validated ellipse from its semi-axes \[m\].
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `contact.semi_axes.a` or
    /// `contact.semi_axes.b` when not in 1e-6..=1 m
    /// ([`limits::SEMI_AXIS_A`]).
    pub fn new(a: f64, b: f64) -> Result<Self, InputError> {
        // A relative slack of 1e-12 at the lower end absorbs the rounding
        // of an ellipse scaled from a range-end one.
        let slack = |l: &limits::Limit, v: f64| {
            if v >= l.min * (1.0 - 1e-12) && v < l.min {
                Ok(v)
            } else {
                l.check(v)
            }
        };
        let a = slack(&limits::SEMI_AXIS_A, a)?;
        let b = slack(&limits::SEMI_AXIS_B, b)?;
        Ok(ContactEllipse { a, b })
    }

    /// The ratio b/a [-].
    pub fn b_over_a(&self) -> f64 {
        self.b / self.a
    }

    /// Kalker's characteristic length c = sqrt(a b) \[m\].
    pub fn c(&self) -> f64 {
        (self.a * self.b).sqrt()
    }

    /// Area pi a b [m^2].
    pub fn area(&self) -> f64 {
        PI * self.a * self.b
    }

    /// Hertz maximum pressure p0 = 3 N / (2 pi a b) \[Pa\] (seed 001, eq. 1;
    /// Johnson 1985, eq. 4.37).
    pub fn max_pressure(&self, normal_load: f64) -> f64 {
        1.5 * normal_load / self.area()
    }

    /// Mean pressure N / (pi a b) \[Pa\].
    pub fn mean_pressure(&self, normal_load: f64) -> f64 {
        normal_load / self.area()
    }
}

/// Allowed range of the curvature ratio in words.
pub const CURVATURE_RATIO_RANGE: &str =
    "1e-3 <= curvature_a / curvature_b <= 1e3 (A/B of the gap h = A x^2 + B y^2)";
/// Message when load and curvatures give an ellipse outside [`SEMI_AXIS_RANGE`].
const SIZE_RANGE: &str =
    "1e-3 <= N <= 1e7 N, and load and curvatures must give semi-axes in 1e-6 m..1 m";

/// Lower and upper curvature bounds [1/m] ([`limits::CURVATURE_A`]).
const CURVATURE_MIN: f64 = limits::CURVATURE_A.min;
const CURVATURE_MAX: f64 = limits::CURVATURE_A.max;
/// Curvature ratio bounds (a relative slack of 1e-12 absorbs the rounding
/// of a ratio formed from range-end inputs).
const RATIO_MIN: f64 = 1e-3 * (1.0 - 1e-12);
const RATIO_MAX: f64 = 1e3 * (1.0 + 1e-12);

impl ContactEllipse {
    /// The same contact under another load: both semi-axes scale as
    /// N^(1/3) (Handbook eq. 4.20, a = a1 N^(1/3); seed 001 eq. 26,
    /// a_d = a_0 (F_nd / F_n0)^(1/3)). Loads \[N\] in 1e-3 <= N <= 1e7.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `normal_load` for a bad load, or
    /// `a`/`b` when the scaled ellipse leaves 1e-6..1 m.
    pub fn scaled_to_load(&self, from_load: f64, to_load: f64) -> Result<Self, InputError> {
        let n0 = limits::NORMAL_LOAD.check(from_load)?;
        let n1 = limits::NORMAL_LOAD.check(to_load)?;
        let s = (n1 / n0).cbrt_libm();
        ContactEllipse::new(self.a * s, self.b * s)
    }
}

/// The solution of the Hertz normal problem for an elliptical contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HertzSolution {
    /// The contact ellipse: `a` along x (rolling), `b` along y \[m\].
    pub ellipse: ContactEllipse,
    /// Maximum (central) pressure p0 = 3N/(2 pi a b) \[Pa\].
    pub max_pressure: f64,
    /// Mean pressure N/(pi a b) = 2 p0 / 3 \[Pa\].
    pub mean_pressure: f64,
    /// Mutual approach of distant points of the two bodies delta \[m\]
    /// (Johnson 1985, eq. 4.41: delta = (p0 / E*) b_minor K(e)).
    pub approach: f64,
    /// Curvature A of the gap along x [1/m].
    pub curvature_a: f64,
    /// Curvature B of the gap along y [1/m].
    pub curvature_b: f64,
}

/// Principal radii of the wheel and rail surfaces at the contact point \[m\]:
/// convex positive, concave negative (e.g. a worn wheel's hollow or flange
/// root), `None` for flat. Each given radius must satisfy
/// 1e-3 m <= |R| <= 1e4 m.
///
/// In a case this is the `contact.radii` object (null or absent: flat).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactRadii {
    /// Wheel rolling radius, in the x-z plane \[m\] (about 0.3..0.6 m).
    #[serde(default)]
    pub wheel_rolling: Option<f64>,
    /// Wheel profile radius, in the y-z plane \[m\] (`None` for a cone).
    #[serde(default)]
    pub wheel_transverse: Option<f64>,
    /// Rail head profile radius, in the y-z plane \[m\] (crown about 0.3 m).
    #[serde(default)]
    pub rail_transverse: Option<f64>,
    /// Rail radius along the track, in the x-z plane \[m\] (`None` straight).
    #[serde(default)]
    pub rail_longitudinal: Option<f64>,
}

/// ln(B/A) of the gap as a function of t = ln(b/a) <= 0, where a is the
/// semi-major axis (along the smaller curvature A) and b/a = sqrt(mc).
///
/// From Johnson 1985, eqs 4.39-4.40 with e^2 = m = 1 - mc:
/// A = (p0/E*) (b/a^2) (K - E)/m and B = (p0/E*) (b/a^2) ((a/b)^2 E - K)/m.
/// With D = (K - E)/m this is B/A = (K - D) / (mc D), which has no
/// cancellation anywhere in 0 < mc <= 1 (B/A = 1 at mc = 1).
fn log_curvature_ratio(t: f64) -> f64 {
    let mc = (2.0 * t).exp_libm();
    let d = ellip_d(mc);
    ((ellip_k(mc) - d) / (mc * d)).ln_libm()
}

/// Solves B/A = ratio >= 1 for the axis ratio b/a <= 1 (minor over major).
///
/// Bracketed Newton in t = ln(b/a) on f(t) = ln(B/A)(t) - ln(ratio): f is
/// smooth and decreasing in t, f(0) = -ln(ratio) <= 0, and f(ln 1e-4) > 0 for
/// every ratio up to 1e3 (B/A(1e-4) is about 1e7), so the bracket always
/// holds a root; a Newton step leaving the bracket is replaced by bisection.
fn axis_ratio_from_curvature_ratio(ratio: f64) -> f64 {
    if ratio <= 1.0 {
        return 1.0; // the circle, exactly
    }
    let target = ratio.ln_libm();
    let f = |t: f64| log_curvature_ratio(t) - target;
    let (mut lo, mut hi) = (1e-4f64.ln_libm(), 0.0f64); // f(lo) > 0 >= f(hi)
                                                        // Start from b/a ~ (A/B)^(2/3) (the small-eccentricity trend).
    let mut t = (-2.0 / 3.0 * target).max(lo);
    for _ in 0..100 {
        let ft = f(t);
        if ft == 0.0 {
            return t.exp_libm();
        }
        if ft > 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let h = 1e-6;
        let slope = (f(t + h) - f(t - h)) / (2.0 * h);
        let mut next = t - ft / slope;
        if !(next > lo && next < hi && next.is_finite()) {
            next = 0.5 * (lo + hi);
        }
        let step = (next - t).abs();
        t = next;
        if step < 1e-15 || hi - lo < 1e-15 {
            break;
        }
    }
    t.exp_libm()
}

/// Size of the ellipse from the axis ratio k = minor/major <= 1, the
/// smaller curvature `c_min` (the one along the major axis), the load and
/// E*: (major semi-axis, minor semi-axis, approach).
///
/// Johnson 1985 eq. 4.39 with p0 = 3N/(2 pi a b): A = 3 N D / (2 pi E* a^3),
/// so a^3 = 3 N D / (2 pi E* A); eq. 4.41: delta = (p0/E*) b K = 3 N K /
/// (2 pi E* a).
fn size_from_axis_ratio(k: f64, c_min: f64, n: f64, estar: f64) -> (f64, f64, f64) {
    let mc = k * k;
    let major = (3.0 * n * ellip_d(mc) / (2.0 * PI * estar * c_min)).cbrt_libm();
    let approach = 3.0 * n * ellip_k(mc) / (2.0 * PI * estar * major);
    (major, k * major, approach)
}

/// Assembles the solution, checking that the ellipse is representable.
fn solution(
    a: f64,
    b: f64,
    approach: f64,
    ca: f64,
    cb: f64,
    n: f64,
) -> Result<HertzSolution, InputError> {
    let ellipse =
        ContactEllipse::new(a, b).map_err(|_| out_of_range("normal_load", n, SIZE_RANGE))?;
    Ok(HertzSolution {
        ellipse,
        max_pressure: ellipse.max_pressure(n),
        mean_pressure: ellipse.mean_pressure(n),
        approach,
        curvature_a: ca,
        curvature_b: cb,
    })
}

/// The Hertz contact ellipse from the curvatures A, B of the gap
/// h = A x^2 + B y^2 and the normal load N (Johnson 1985, eqs 4.39-4.41).
///
/// - `a_curv`: A along the rolling direction x [1/m], 1e-3..=1e4;
/// - `b_curv`: B laterally [1/m], 1e-3..=1e4, with 1e-3 <= A/B <= 1e3;
/// - `normal_load`: N \[N\], 1e-3 <= N <= 1e7.
///
/// The semi-axis is longer along the smaller curvature: a > b when A < B.
/// A = B gives the circle a = (3 N R / (4 E*))^(1/3), R = 1/(2A), exactly.
/// Relative accuracy of a, b, p0 within 1e-15 over the whole ratio range
/// (tests/hertz_reference.rs, against mpmath at 30 digits).
///
/// # Errors
/// [`InputError::OutOfRange`] naming `curvature_a` or `curvature_b` (range
/// or ratio), or `normal_load` (also when the resulting semi-axes leave
/// 1e-6..1 m).
///
/// ```
/// use railcontact::hertz::hertz_ellipse_from_curvatures;
/// use railcontact::material::Material;
/// let s = hertz_ellipse_from_curvatures(1.0, 3.0, 1e5, &Material::STEEL).unwrap();
/// assert!(s.ellipse.a > s.ellipse.b);
/// assert!(hertz_ellipse_from_curvatures(0.0, 3.0, 1e5, &Material::STEEL).is_err());
/// ```
pub fn hertz_ellipse_from_curvatures(
    a_curv: f64,
    b_curv: f64,
    normal_load: f64,
    material: &Material,
) -> Result<HertzSolution, InputError> {
    let ca = limits::CURVATURE_A.check(a_curv)?;
    let cb = limits::CURVATURE_B.check(b_curv)?;
    let n = limits::NORMAL_LOAD.check(normal_load)?;
    let ratio = ca / cb;
    if ratio < RATIO_MIN {
        return Err(out_of_range(
            limits::CURVATURE_A.field,
            ca,
            CURVATURE_RATIO_RANGE,
        ));
    }
    if ratio > RATIO_MAX {
        return Err(out_of_range(
            limits::CURVATURE_B.field,
            cb,
            CURVATURE_RATIO_RANGE,
        ));
    }
    let estar = material.contact_modulus();
    // The major semi-axis lies along the smaller curvature.
    let (c_min, c_max) = if ca <= cb { (ca, cb) } else { (cb, ca) };
    let k = axis_ratio_from_curvature_ratio(c_max / c_min);
    let (major, minor, approach) = size_from_axis_ratio(k, c_min, n, estar);
    let (a, b) = if ca <= cb {
        (major, minor)
    } else {
        (minor, major)
    };
    solution(a, b, approach, ca, cb, n)
}

/// Curvature 1/R of one optional radius, validated [1/m].
fn radius_curvature(limit: &limits::Limit, r: Option<f64>) -> Result<f64, InputError> {
    match r {
        None => Ok(0.0),
        Some(r) => Ok(1.0 / limit.check(r)?),
    }
}

/// Combined curvature (1/R1 + 1/R2)/2 of one direction, with an error
/// naming the offending radius when it is not > 0 or out of range.
fn direction_curvature(
    (l1, r1): (&limits::Limit, Option<f64>),
    (l2, r2): (&limits::Limit, Option<f64>),
    allowed: &'static str,
) -> Result<f64, InputError> {
    let (k1, k2) = (radius_curvature(l1, r1)?, radius_curvature(l2, r2)?);
    let (f1, f2) = (l1.field, l2.field);
    let c = 0.5 * (k1 + k2);
    if (CURVATURE_MIN..=CURVATURE_MAX).contains(&c) {
        return Ok(c);
    }
    // Name the radius responsible: a concave one when the sum is too small
    // (or the flat first field when both are flat), else the sharpest one.
    let culprit = if c < CURVATURE_MIN {
        if k2 < 0.0 {
            (f2, r2)
        } else if k1 < 0.0 || r1.is_none() {
            (f1, r1)
        } else {
            (f2, r2)
        }
    } else if k1.abs() >= k2.abs() {
        (f1, r1)
    } else {
        (f2, r2)
    };
    Err(out_of_range(
        culprit.0,
        culprit.1.unwrap_or(f64::INFINITY),
        allowed,
    ))
}

/// The Hertz contact ellipse from the principal radii of wheel and rail
/// (relative curvatures of two bodies whose principal planes coincide,
/// Johnson 1985 sec. 4.1; DESIGN.md's `radii` contact):
/// A = (1/R_wheel_rolling + 1/R_rail_longitudinal)/2,
/// B = (1/R_wheel_transverse + 1/R_rail_transverse)/2, then
/// [`hertz_ellipse_from_curvatures`].
///
/// Radii \[m\]: convex > 0, concave < 0, `None` flat; 1e-3 <= |R| <= 1e4.
/// A and B must come out in 1e-3..=1e4 1/m (so > 0) with 1e-3 <= A/B <= 1e3.
///
/// # Errors
/// [`InputError::OutOfRange`] naming the radius field (`wheel_rolling`,
/// `wheel_transverse`, `rail_transverse`, `rail_longitudinal`; a flat
/// field reports the value inf), or `normal_load`.
///
/// ```
/// use railcontact::hertz::{hertz_ellipse_from_radii, ContactRadii};
/// use railcontact::material::Material;
/// // A 0.46 m wheel with a conical tread on a 0.3 m rail crown.
/// let r = ContactRadii { wheel_rolling: Some(0.46), rail_transverse: Some(0.3), ..Default::default() };
/// let s = hertz_ellipse_from_radii(&r, 1e5, &Material::STEEL).unwrap();
/// assert!(s.ellipse.a > s.ellipse.b); // A = 1.09 < B = 1.67
/// ```
pub fn hertz_ellipse_from_radii(
    radii: &ContactRadii,
    normal_load: f64,
    material: &Material,
) -> Result<HertzSolution, InputError> {
    const A_RANGE: &str = "(1/wheel_rolling + 1/rail_longitudinal)/2 must lie in 1e-3..1e4 1/m \
         (a concave radius must be larger in magnitude than the convex one)";
    const B_RANGE: &str = "(1/wheel_transverse + 1/rail_transverse)/2 must lie in 1e-3..1e4 1/m \
         (a concave radius must be larger in magnitude than the convex one)";
    let ca = direction_curvature(
        (&limits::WHEEL_ROLLING_RADIUS, radii.wheel_rolling),
        (&limits::RAIL_LONGITUDINAL_RADIUS, radii.rail_longitudinal),
        A_RANGE,
    )?;
    let cb = direction_curvature(
        (&limits::WHEEL_TRANSVERSE_RADIUS, radii.wheel_transverse),
        (&limits::RAIL_TRANSVERSE_RADIUS, radii.rail_transverse),
        B_RANGE,
    )?;
    hertz_ellipse_from_curvatures(ca, cb, normal_load, material).map_err(|e| match e.field() {
        f if f == limits::CURVATURE_A.field => out_of_range(
            limits::WHEEL_ROLLING_RADIUS.field,
            radii.wheel_rolling.unwrap_or(f64::INFINITY),
            CURVATURE_RATIO_RANGE,
        ),
        f if f == limits::CURVATURE_B.field => out_of_range(
            limits::WHEEL_TRANSVERSE_RADIUS.field,
            radii.wheel_transverse.unwrap_or(f64::INFINITY),
            CURVATURE_RATIO_RANGE,
        ),
        _ => e,
    })
}

/// The inverse problem for the page's b/a slider: the ellipse from its
/// axis ratio b/a, the curvature sum A + B and the load.
///
/// Given b/a the eccentricity is known, so B/A follows explicitly from
/// Johnson 1985 eq. 4.40 (no iteration); A + B then fixes A and B, and
/// eq. 4.39 the size. Constant cost (two elliptic integrals), exact to
/// rounding for every b/a in the range.
///
/// - `b_over_a`: b/a [-], 0.01..=100 (b/a > 1: the ellipse is long
///   laterally and A > B);
/// - `curvature_sum`: A + B [1/m], 2e-3..=2e4;
/// - `normal_load`: N \[N\], 1e-3 <= N <= 1e7.
///
/// The A and B returned may lie outside the range that
/// [`hertz_ellipse_from_curvatures`] accepts (b/a = 0.01 needs A/B of about
/// 5e-4).
///
/// # Errors
/// [`InputError::OutOfRange`] naming `b_over_a`, `curvature_sum` or
/// `normal_load`.
///
/// ```
/// use railcontact::hertz::hertz_ellipse_from_shape;
/// use railcontact::material::Material;
/// let s = hertz_ellipse_from_shape(0.5, 4.0, 1e5, &Material::STEEL).unwrap();
/// assert!((s.ellipse.b_over_a() - 0.5).abs() < 1e-14);
/// assert!((s.curvature_a + s.curvature_b - 4.0).abs() < 1e-14);
/// ```
pub fn hertz_ellipse_from_shape(
    b_over_a: f64,
    curvature_sum: f64,
    normal_load: f64,
    material: &Material,
) -> Result<HertzSolution, InputError> {
    let q = limits::B_OVER_A.check(b_over_a)?;
    let s = limits::CURVATURE_SUM.check(curvature_sum)?;
    let n = limits::NORMAL_LOAD.check(normal_load)?;
    let estar = material.contact_modulus();
    let k = if q <= 1.0 { q } else { 1.0 / q };
    let mc = k * k;
    let d = ellip_d(mc);
    let kk = ellip_k(mc);
    // Johnson eqs 4.39-4.40: C_max / C_min = (K - D) / (mc D).
    let g = (kk - d) / (mc * d);
    let c_min = s / (1.0 + g);
    let c_max = s - c_min;
    // a^3 = 3 N D / (2 pi E* C_min) = 3 N (D + (K - D)/mc) / (2 pi E* (A + B)).
    let major = (3.0 * n * (d + (kk - d) / mc) / (2.0 * PI * estar * s)).cbrt_libm();
    let mut minor = k * major;
    // At the ends of its range (b/a = 0.01 or 100) the ratio must read back
    // within it from the semi-axes (b / a), not an ulp outside.
    for _ in 0..4 {
        let ratio = if q <= 1.0 {
            minor / major
        } else {
            major / minor
        };
        if limits::B_OVER_A.contains(ratio) {
            break;
        }
        minor = f64::from_bits(minor.to_bits() + 1);
    }
    let approach = 3.0 * n * kk / (2.0 * PI * estar * major);
    if q <= 1.0 {
        solution(major, minor, approach, c_min, c_max, n)
    } else {
        solution(minor, major, approach, c_max, c_min, n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_pressure_integrates_to_the_load() {
        // The ellipsoidal pressure p0 sqrt(1 - x^2/a^2 - y^2/b^2) has volume
        // (2/3) p0 pi a b, which must equal N.
        let e = ContactEllipse::new(0.006, 0.004).unwrap();
        let n = 1e5;
        let vol = 2.0 / 3.0 * e.max_pressure(n) * e.area();
        assert!((vol - n).abs() < 1e-9 * n);
    }

    #[test]
    fn eccentricity_solve_has_tiny_residual_over_the_ratio_range() {
        // ln(B/A) of the returned axis ratio against the requested one.
        let mut r = 1.0f64;
        while r <= 1e3 * (1.0 + 1e-12) {
            let k = axis_ratio_from_curvature_ratio(r);
            assert!(k > 0.0 && k <= 1.0);
            let res = if r == 1.0 {
                0.0
            } else {
                log_curvature_ratio(k.ln_libm()) - r.ln_libm()
            };
            assert!(res.abs() < 1e-14, "B/A = {r}: residual {res:e}");
            r *= 1.05;
        }
        assert_eq!(axis_ratio_from_curvature_ratio(1.0), 1.0);
    }

    #[test]
    fn zero_and_negative_sizes_are_rejected() {
        assert_eq!(
            ContactEllipse::new(0.0, 0.01).unwrap_err().field(),
            "contact.semi_axes.a"
        );
        assert_eq!(
            ContactEllipse::new(0.01, -1.0).unwrap_err().field(),
            "contact.semi_axes.b"
        );
        assert!(limits::NORMAL_LOAD.check(0.0).is_err());
    }
}
