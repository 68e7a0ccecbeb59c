//! Kalker's creepage coefficients c11, c22, c23, c33 of the linear theory
//! of rolling contact, for any ellipse ratio 0.01 <= b/a <= 100 and any
//! Poisson's ratio 0 <= nu <= 0.5.
//!
//! # The table and how it was checked
//!
//! [`TABLE_A_OVER_B`] and [`TABLE_B_OVER_A`] are J.J. Kalker, *Three-
//! Dimensional Elastic Bodies in Rolling Contact*, Kluwer 1990, Appendix E,
//! Table E3 (the values of Kalker's 1967 thesis). Checked value by value:
//!
//! - **c11, c22, c23, all three nu, all 19 rows**: identical (180 of 180
//!   numbers) to the copy of Table E3 in CONTACT's `m_hertz.f90`,
//!   subroutine `linrol` (E.A.H. Vollebregt, Apache-2.0). An older copy of
//!   that table, in CONTACT's `usetab_table.f90`, has 1.15 for c23 at
//!   a/b = 0.8, nu = 1/4; that is a typo there (1.25 in `m_hertz.f90`,
//!   and 1.14 / 1.36 in the neighbouring rows), we keep 1.25.
//! - The same three coefficients and **c33 for nu = 0** agree with the
//!   OCR of the Handbook of Railway Vehicle Dynamics, Table 4.5 (seed 000)
//!   wherever the OCR is legible (the a/b = 0.8 row of c23/c33 is garbled
//!   there; its values are consistent with their neighbours). The OCR reads
//!   2.65 for c22 at a/b = 0.2, nu = 1/2 and 4.05 for c11 at b/a = 0.6,
//!   nu = 0; CONTACT has 2.66 and 4.06 (and c11 = c22 at nu = 0 in every
//!   row), so 2.66 and 4.06 stand.
//! - **c33 for nu = 1/4 and 1/2 has no second source**: no public copy of
//!   those two columns was found (searched: public code, CONTACT sources,
//!   web pages). They are as remembered from Kalker 1990, Table E3. What
//!   supports them: they are smooth (second differences of c33 in the b/a
//!   block, and of (a/b) c33 in the a/b block, below 2.4% of the values,
//!   as for the verified nu = 0 column), and they approach Kalker's
//!   slender-ellipse limit c33 -> pi^2 / (16 (1 - nu) a/b) (within +4%,
//!   +0.7%, -5% at a/b = 0.1 for nu = 0, 1/4, 1/2: the same pattern in nu
//!   as the verified c11 shows against its limit, +1.7%, +0.6%, -1.7%).
//!   Treat them as unverified.
//!
//! # Methods ([`KalkerMethod`])
//!
//! - [`KalkerMethod::Table`] (default, [`kalker_coefficients`]): smooth
//!   interpolation of the table, with Kalker's slender-ellipse asymptotes
//!   outside it. Exact at the printed points.
//! - [`KalkerMethod::HandbookFit`]: the Handbook's polynomial fit in b/a
//!   (seed 000, after eq. 4.19), fitted to nu ~ 0.28.
//! - [`KalkerMethod::ClosedForm`]: the elliptic-integral closed forms of
//!   seed 003 (after eq. 11). Off by up to tens of percent; for comparison
//!   only.
//!
//! ```
//! use railcontact::kalker::{kalker_coefficients, kalker_coefficients_with, KalkerMethod};
//! // A printed value is reproduced exactly (Kalker 1990, Table E3).
//! let k = kalker_coefficients(1.0, 0.25).unwrap();
//! assert_eq!(k.c11, 4.12);
//! // Between rows and columns the table is interpolated smoothly.
//! let k = kalker_coefficients(0.35, 0.28).unwrap();
//! assert!(k.c22 > 5.9 && k.c22 < 6.1);
//! // The Handbook fit, meant for nu near 0.28.
//! let f = kalker_coefficients_with(1.0, 0.28, KalkerMethod::HandbookFit).unwrap();
//! assert!((f.c11 - 4.2523).abs() < 1e-12);
//! // Out-of-range input is an error naming the field.
//! assert_eq!(kalker_coefficients(0.0, 0.28).unwrap_err().field(), "contact.shape.b_over_a");
//! ```

use crate::elliptic::{carlson_rd, carlson_rf};
use crate::error::InputError;
use crate::fmath::Libm;
use crate::limits::{self, Limit};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Smallest accepted ellipse ratio b/a [-] ([`limits::B_OVER_A`]).
pub const B_OVER_A_MIN: f64 = limits::B_OVER_A.min;
/// Largest accepted ellipse ratio b/a [-].
pub const B_OVER_A_MAX: f64 = limits::B_OVER_A.max;
/// Smallest b/a accepted by [`KalkerMethod::HandbookFit`] (1/25, seed 000).
pub const HANDBOOK_FIT_MIN: f64 = 1.0 / 25.0;
/// Largest b/a accepted by [`KalkerMethod::HandbookFit`] (25, seed 000).
pub const HANDBOOK_FIT_MAX: f64 = 25.0;
/// Allowed range of b/a for [`KalkerMethod::HandbookFit`] in words.
pub const HANDBOOK_FIT_RANGE: &str = "1/25 <= b/a <= 25 for the Handbook fit";

/// Poisson's ratios of the three tabulated columns.
pub const TABLE_NU: [f64; 3] = [0.0, 0.25, 0.5];

/// One row of Kalker's table: `[c11; 3]`, `[c22; 3]`, `[c23; 3]`, `[c33; 3]`,
/// each for nu = 0, 1/4, 1/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableRow {
    /// The row label g: a/b in [`TABLE_A_OVER_B`], b/a in [`TABLE_B_OVER_A`].
    pub g: f64,
    /// c11 for nu = 0, 1/4, 1/2.
    pub c11: [f64; 3],
    /// c22 for nu = 0, 1/4, 1/2.
    pub c22: [f64; 3],
    /// c23 for nu = 0, 1/4, 1/2.
    pub c23: [f64; 3],
    /// c33 for nu = 0, 1/4, 1/2 (nu = 1/4 and 1/2: no second source, see
    /// the module docs).
    pub c33: [f64; 3],
}

impl TableRow {
    /// The four coefficients for column `j` (0, 1, 2 for nu = 0, 1/4, 1/2).
    fn column(&self, j: usize) -> [f64; 4] {
        [self.c11[j], self.c22[j], self.c23[j], self.c33[j]]
    }
}

const fn row(g: f64, c11: [f64; 3], c22: [f64; 3], c23: [f64; 3], c33: [f64; 3]) -> TableRow {
    TableRow {
        g,
        c11,
        c22,
        c23,
        c33,
    }
}

/// Rows labelled a/b (a <= b: the ellipse is long laterally), g = a/b
/// from 0.1 to 1. Kalker 1990, Table E3.
#[allow(clippy::approx_constant)] // 3.14 is Kalker's c22, not pi
pub const TABLE_A_OVER_B: [TableRow; 10] = [
    row(
        0.1,
        [2.51, 3.31, 4.85],
        [2.51, 2.52, 2.53],
        [0.334, 0.473, 0.731],
        [6.42, 8.28, 11.7],
    ),
    row(
        0.2,
        [2.59, 3.37, 4.81],
        [2.59, 2.63, 2.66],
        [0.483, 0.603, 0.809],
        [3.46, 4.27, 5.66],
    ),
    row(
        0.3,
        [2.68, 3.44, 4.80],
        [2.68, 2.75, 2.81],
        [0.607, 0.715, 0.889],
        [2.49, 2.96, 3.72],
    ),
    row(
        0.4,
        [2.78, 3.53, 4.82],
        [2.78, 2.88, 2.98],
        [0.720, 0.823, 0.977],
        [2.02, 2.32, 2.77],
    ),
    row(
        0.5,
        [2.88, 3.62, 4.83],
        [2.88, 3.01, 3.14],
        [0.827, 0.929, 1.07],
        [1.74, 1.93, 2.22],
    ),
    row(
        0.6,
        [2.98, 3.72, 4.91],
        [2.98, 3.14, 3.31],
        [0.930, 1.03, 1.18],
        [1.56, 1.68, 1.86],
    ),
    row(
        0.7,
        [3.09, 3.81, 4.97],
        [3.09, 3.28, 3.48],
        [1.03, 1.14, 1.29],
        [1.43, 1.50, 1.60],
    ),
    row(
        0.8,
        [3.19, 3.91, 5.05],
        [3.19, 3.41, 3.65],
        [1.13, 1.25, 1.40],
        [1.34, 1.37, 1.42],
    ),
    row(
        0.9,
        [3.29, 4.01, 5.12],
        [3.29, 3.54, 3.82],
        [1.23, 1.36, 1.51],
        [1.27, 1.27, 1.27],
    ),
    row(
        1.0,
        [3.40, 4.12, 5.20],
        [3.40, 3.67, 3.98],
        [1.33, 1.47, 1.63],
        [1.21, 1.19, 1.16],
    ),
];

/// Rows labelled b/a (b <= a: the ellipse is long in the rolling
/// direction), g = b/a from 1 down to 0.1. Kalker 1990, Table E3.
pub const TABLE_B_OVER_A: [TableRow; 10] = [
    row(
        1.0,
        [3.40, 4.12, 5.20],
        [3.40, 3.67, 3.98],
        [1.33, 1.47, 1.63],
        [1.21, 1.19, 1.16],
    ),
    row(
        0.9,
        [3.51, 4.22, 5.30],
        [3.51, 3.81, 4.16],
        [1.44, 1.59, 1.77],
        [1.16, 1.11, 1.06],
    ),
    row(
        0.8,
        [3.65, 4.36, 5.42],
        [3.65, 3.99, 4.39],
        [1.58, 1.75, 1.94],
        [1.10, 1.04, 0.954],
    ),
    row(
        0.7,
        [3.82, 4.54, 5.58],
        [3.82, 4.21, 4.67],
        [1.76, 1.95, 2.18],
        [1.05, 0.965, 0.852],
    ),
    row(
        0.6,
        [4.06, 4.78, 5.80],
        [4.06, 4.50, 5.04],
        [2.01, 2.23, 2.50],
        [1.01, 0.892, 0.751],
    ),
    row(
        0.5,
        [4.37, 5.10, 6.11],
        [4.37, 4.90, 5.56],
        [2.35, 2.62, 2.96],
        [0.958, 0.819, 0.650],
    ),
    row(
        0.4,
        [4.84, 5.57, 6.57],
        [4.84, 5.48, 6.31],
        [2.88, 3.24, 3.70],
        [0.912, 0.747, 0.549],
    ),
    row(
        0.3,
        [5.57, 6.34, 7.34],
        [5.57, 6.40, 7.51],
        [3.79, 4.32, 5.01],
        [0.868, 0.674, 0.446],
    ),
    row(
        0.2,
        [6.96, 7.78, 8.82],
        [6.96, 8.14, 9.79],
        [5.72, 6.63, 7.89],
        [0.828, 0.601, 0.341],
    ),
    row(
        0.1,
        [10.7, 11.7, 12.9],
        [10.7, 12.8, 16.0],
        [12.2, 14.6, 18.0],
        [0.795, 0.526, 0.228],
    ),
];

/// Kalker's four creepage coefficients (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct KalkerCoefficients {
    /// Longitudinal c11 [-].
    pub c11: f64,
    /// Lateral c22 [-].
    pub c22: f64,
    /// Lateral-spin coupling c23 [-] (c32 = -c23).
    pub c23: f64,
    /// Spin c33 [-].
    pub c33: f64,
}

impl KalkerCoefficients {
    fn from_array(c: [f64; 4]) -> Self {
        KalkerCoefficients {
            c11: c[0],
            c22: c[1],
            c23: c[2],
            c33: c[3],
        }
    }
}

/// The table row at a tabulated b/a, if `b_over_a` is one of the 19 row
/// labels (0.1..1 as b/a, or 1/0.1..1/0.9 as a/b) within 1e-9 relative.
pub fn table_row_at(b_over_a: f64) -> Option<&'static TableRow> {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y;
    if b_over_a <= 1.0 {
        TABLE_B_OVER_A.iter().find(|r| close(r.g, b_over_a))
    } else {
        let a_over_b = 1.0 / b_over_a;
        TABLE_A_OVER_B.iter().find(|r| close(r.g, a_over_b))
    }
}

/// The coefficients at a tabulated row and tabulated Poisson's ratio
/// (nu = 0, 0.25 or 0.5), exactly as printed by Kalker; `None` elsewhere.
pub fn kalker_coefficients_tabulated(b_over_a: f64, nu: f64) -> Option<KalkerCoefficients> {
    let row = table_row_at(b_over_a)?;
    let k = TABLE_NU.iter().position(|&t| (t - nu).abs() < 1e-12)?;
    Some(KalkerCoefficients::from_array(row.column(k)))
}

/// How the coefficients are obtained.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum KalkerMethod {
    /// Kalker's Table E3, interpolated (see [`kalker_coefficients`]).
    /// Exact at the 19 x 3 printed points.
    #[default]
    Table,
    /// The Handbook's polynomial fit in b/a (seed 000, after eq. 4.19):
    ///
    /// - c11 = 3.2893 + 0.975 / (b/a) - 0.012 / (b/a)^2
    /// - c22 = 2.4014 + 1.3179 / (b/a) - 0.02 / (b/a)^2
    /// - c23 = 0.4147 + 1.0184 / (b/a) + 0.0565 / (b/a)^2 - 0.0013 / (b/a)^3
    ///
    /// (the OCR of seed 000 prints 0.6147 for c23's constant: at b/a = 1
    /// that gives 1.69 against Kalker's 1.47..1.63 for nu = 1/4..1/2, while
    /// 0.4147 gives 1.49. It prints 3.2803 for c11's constant: 3.2893 and
    /// 3.2803 fit the table equally well at
    /// nu = 0.28 (RMS 0.73% both, max 1.6% / 1.8%); 3.2893 is kept.
    /// REFERENCES.md lists the typos 2.3179 and 0.065, not used here).
    ///
    /// The fit does not depend on nu: it approximates Kalker's table at
    /// **nu = 0.28** (measured: the nu minimising the RMS error of c11 over
    /// 0.1 <= b/a <= 10 is 0.28; for c22 0.31, for c23 0.285). It has no
    /// c33: c33 is taken from the [`KalkerMethod::Table`] at the given
    /// (b/a, nu). Measured against the Table method at nu = 0.28
    /// (801 points log-spaced), max |relative error| of c11, c22, c23:
    /// 1.6%, 3.6%, 4.4% over 0.1 <= b/a <= 10 (the table itself), and
    /// 7.7%, 10.3%, 20.9% over 1/25 <= b/a <= 25 (beyond the table, against
    /// the asymptotic extension). Only accepted for 1/25 <= b/a <= 25, as
    /// seed 000 prescribes; outside that an error, not a clamp.
    HandbookFit,
    /// The closed forms of seed 003 (after its eq. 11), in the complete
    /// elliptic integrals B, C, D in Jahnke & Emde's notation (the OCR lost
    /// the sin^2 factors of D and C; restored here as B = int cos^2/Delta,
    /// D = int sin^2/Delta, C = int sin^2 cos^2/Delta^3 over 0..pi/2,
    /// Delta^2 = cos^2 + e^2 sin^2; read literally, D - C = 0 at the circle
    /// and c11 would not depend on nu, against Kalker's table). The
    /// formulas have the form of no-slip elliptical-contact stiffnesses
    /// (Vermeulen & Johnson 1964); not checked against that paper. With
    /// e = a/b:
    ///
    /// - c11 = pi / (B - nu (D - C)),  c22 = pi / (B - nu e^2 C)
    /// - c23 = c22 sqrt(e) / 3
    /// - c33 = pi/4 [1 - nu (L - 2) / ((1 - nu) L - 2 + 4 nu)] with the
    ///   seed's L(e) = ((2 - 4nu) pi - 8 (1 - 3nu)(1 - nu) e) /
    ///   (pi (1 - nu) - 4 (1 - nu)(1 - 2nu) e); this simplifies exactly to
    ///   c33 = pi^2 / (16 (1 - nu) e), Kalker's a/b -> 0 limit, which is
    ///   what is evaluated (no 0/0 at nu = 0).
    ///
    /// The seed takes e = min(a/b, b/a); for b/a < 1 that reading is off by
    /// up to -98% (c23) and +5000% (c33) at b/a = 0.1, so e = a/b is used
    /// for every b/a (the integrals are defined for any e > 0).
    /// Measured against the table at all 19 rows (max |relative error|
    /// over the rows, for nu = 0 / 0.25 / 0.5): c11 26.6 / 27.2 / 28.9%
    /// (always too high, the Vermeulen-Johnson no-slip stiffness);
    /// c22 26.6 / 26.6 / 26.7% (too high); c23 0.3 / 28.9 / 53.8%
    /// (c22(nu = 0) sqrt(a/b)/3 happens to match Kalker's nu = 0 column, the
    /// nu-dependence is wrong); c33 92.2 / 84.4 / 45.9% (it is the a/b -> 0
    /// limit; within 11% only for b/a >= 3). As a/b -> 0 the forms tend to
    /// c11 = pi/(1 - nu), c22 = pi: 4/pi = 1.27 times Kalker's limits
    /// pi^2/(4(1 - nu)), pi^2/4. Asserted in
    /// `tests/kalker_reference.rs`. Not for physics; for comparison.
    ClosedForm,
}

/// Checks b/a and nu against [`limits::B_OVER_A`] and
/// [`limits::POISSON_RATIO`].
fn check_inputs(b_over_a: f64, nu: f64) -> Result<(), InputError> {
    limits::B_OVER_A.check(b_over_a)?;
    limits::POISSON_RATIO.check(nu)?;
    Ok(())
}

/// Kalker's coefficients for the ellipse ratio `b_over_a` = b/a [-]
/// (b lateral, a along rolling), 0.01 <= b/a <= 100, and Poisson's ratio
/// `nu` [-], 0 <= nu <= 0.5: the [`KalkerMethod::Table`] method.
///
/// **In the table** (0.1 <= b/a <= 10): for each of the 12 columns
/// (4 coefficients x nu = 0, 1/4, 1/2) a natural cubic spline of ln(c)
/// against s = ln(b/a) through all 19 rows (both blocks of Table E3 as one
/// sequence, so the curve is C2 in b/a and has no kink at b/a = 1). Chosen by
/// leave-one-out (each interior row dropped and predicted from the other
/// 18, i.e. at twice the real row spacing; max relative error over all
/// rows and columns): natural spline in (s, ln c) 0.64% (c11), 0.31%
/// (c22), 0.45% (c23), 0.63% (c33); monotone Hermite (PCHIP) in (s, ln c)
/// 0.62 / 0.37 / 0.59 / 0.61%; not-a-knot spline 1.5 / 1.1 / 0.9 / 1.2%;
/// linear in (s, ln c) 2.5 / 1.8 / 2.2 / 2.3%; natural spline of c itself
/// (no log) 2.4 / 2.9 / 9.2 / 6.5%; linear in (b/a, c) 7 / 9 / 24 / 18%.
/// At the real spacing the interpolation error is several times smaller
/// than these figures.
///
/// **In nu**: the three columns are combined by the quadratic through
/// c (1 - nu) at nu = 0, 1/4, 1/2, divided by (1 - nu). Kalker's limits
/// for a/b -> 0 (c11 = pi^2/(4(1-nu)), c33 = pi^2/(16(1-nu) a/b),
/// c23 = pi sqrt(a/b)/(3(1-nu)) (1 + nu (ln(16 b/a) - 5))) are reproduced
/// exactly by it; against the b/a -> 0 limits (which carry ln terms) its
/// max error over 0 <= nu <= 0.5 is 0.09% (c11), 0.28% (c22), 0.28% (c23),
/// 1.4% (c33), measured for b/a = 0.1 .. 0.01. A quadratic in c itself
/// errs up to 4.4% (c23), one in 1/c (as CONTACT's `linrol`) up to 5.8%
/// (c23) and 63% (c33), one in ln c up to 20% (c33). On the table itself
/// (no exact values between the columns are available) the plausible
/// schemes differ from this one by at most 0.29 / 0.26 / 0.32% (1/c) and
/// 1.5 / 0.6 / 1.7% (c) for c11 / c22 / c23, and for c33 by 1.3% (c),
/// 5.1% (ln c), 12% (1/c, which misses c33's near-linear fall with nu at
/// small b/a). Between rows and columns (e.g. b/a = 0.35, nu = 0.28) the
/// estimated error against Kalker's exact theory is therefore a few
/// tenths of a percent for c11..c23 and about 1% for c33 (an estimate,
/// not a comparison with exact values).
///
/// **Outside the table** (b/a < 0.1 or > 10, g = min(b/a, a/b) < 0.1):
/// Kalker's slender-ellipse asymptote A(g, nu) (see [`kalker_asymptote`])
/// times a correction 1 + alpha u + beta u^2, u = g / 0.1, whose alpha,
/// beta make value and slope d ln c / d ln g continuous with the table
/// at g = 0.1 (so the curve is C1 there) and which tends to 1 (the exact
/// asymptote) as g -> 0. The correction stays within 0.91..1.08.
///
/// **Trends**: inside the table c22, c23 fall and c33 rises with b/a for
/// every nu, c11 falls for nu <= 1/4 (for nu near 1/2 it has a minimum
/// near b/a = 3.3, as the table has). Beyond the table c23 keeps falling;
/// c11 (nu <= 1/4) and c22 overshoot their constant b/a -> infinity limits
/// by less than 0.07% and 0.01% before settling on them; c33 below
/// b/a = 0.06 dips by up to 4.1% (nu near 1/4) before rising to its
/// b/a -> 0 limit: the table's c33 at b/a = 0.1 (0.526 for nu = 1/4) lies
/// below that (unverified) limit's value there (0.552), so no monotone
/// join exists. Treat c33 for b/a < 0.1 as uncertain by about 5%.
///
/// # Errors
/// [`InputError::OutOfRange`] naming `contact.shape.b_over_a` (NaN, infinite or outside
/// [`limits::B_OVER_A`]) or `poisson_ratio` (outside [`limits::POISSON_RATIO`]).
pub fn kalker_coefficients(b_over_a: f64, nu: f64) -> Result<KalkerCoefficients, InputError> {
    kalker_coefficients_with(b_over_a, nu, KalkerMethod::Table)
}

/// Kalker's coefficients by the chosen [`KalkerMethod`]; `b_over_a` = b/a
/// [-] in [`limits::B_OVER_A`], `nu` [-] in [`limits::POISSON_RATIO`]. The
/// errors of each method are documented on its variant.
///
/// # Errors
/// [`InputError::OutOfRange`] naming `contact.shape.b_over_a` or `material.poisson_ratio` when out
/// of range; for [`KalkerMethod::HandbookFit`] also `b_over_a` outside
/// [`HANDBOOK_FIT_RANGE`].
pub fn kalker_coefficients_with(
    b_over_a: f64,
    nu: f64,
    method: KalkerMethod,
) -> Result<KalkerCoefficients, InputError> {
    check_inputs(b_over_a, nu)?;
    Ok(match method {
        KalkerMethod::Table => KalkerCoefficients::from_array(table_method(b_over_a, nu)),
        KalkerMethod::HandbookFit => {
            let fit_range = Limit {
                min: HANDBOOK_FIT_MIN,
                max: HANDBOOK_FIT_MAX,
                ..limits::B_OVER_A
            };
            if !fit_range.contains(b_over_a) {
                // Say why 0.01..100 is not enough here.
                return Err(InputError::OutOfRange {
                    field: fit_range.field.into(),
                    value: b_over_a,
                    allowed: HANDBOOK_FIT_RANGE.into(),
                });
            }
            let fit = handbook_fit(b_over_a);
            let c33 = table_method(b_over_a, nu)[3];
            KalkerCoefficients {
                c11: fit[0],
                c22: fit[1],
                c23: fit[2],
                c33,
            }
        }
        KalkerMethod::ClosedForm => KalkerCoefficients::from_array(closed_form(b_over_a, nu)),
    })
}

/// Kalker's leading-order asymptotes for slender ellipses, evaluated at
/// `b_over_a` = b/a [-] (0.01..100) and `nu` [-] (0..0.5). They are
/// accurate only for g = min(b/a, a/b) << 1 (within 4.6% for c11, c22 and
/// within 7.2% for c23, c33 of the table at g = 0.1); [`kalker_coefficients`]
/// uses them below g = 0.1.
///
/// For b/a <= 1 (g = b/a, ellipse long in the rolling direction), with
/// L = ln(16 / g^2):
/// - c11 = 2 pi / ((L - 2nu) g) (1 + (3 - ln 4) / (L - 2nu))
/// - c22 = 2 pi / (((1-nu) L + 2nu) g) (1 + (1-nu)(3 - ln 4) / ((1-nu) L + 2nu))
/// - c23 = 2 pi / (3 g^1.5 ((1-nu) L - 2 + 4nu))
/// - c33 = pi/4 (1 - nu (L - 2) / ((1-nu) L - 2 + 4nu))
///
/// For b/a > 1 (g = a/b, ellipse long laterally):
/// - c11 = pi^2 / (4 (1-nu)),  c22 = pi^2 / 4
/// - c23 = pi sqrt(g) / (3 (1-nu)) (1 + nu (ln(16/g) - 5))
/// - c33 = pi^2 / (16 (1-nu) g)
///
/// Sources: c11, c22, c23 are Kalker 1990, Table E3's asymptotes as coded
/// in CONTACT's `m_hertz.f90` (`linrol`). c33 for a/b -> 0 follows from
/// the strip theory that gives the c11 limit (each strip a 2D rolling
/// contact with force pi G a(y) xi / (2 (1-nu)) per unit width, slip
/// -phi y), and seed 003's c33 formula reduces exactly to it. c33 for
/// b/a -> 0 is seed 003's c33 expression read with Kalker's L = ln(16/g^2)
/// (its denominator is that of the c23 limit); it is within 1.2%, 5%, 7%
/// of the table at b/a = 0.1 for nu = 0, 1/4, 1/2, but was not found in
/// Kalker's own text: unverified.
///
/// # Errors
/// [`InputError::OutOfRange`] naming `contact.shape.b_over_a` or `material.poisson_ratio`.
pub fn kalker_asymptote(b_over_a: f64, nu: f64) -> Result<KalkerCoefficients, InputError> {
    check_inputs(b_over_a, nu)?;
    let side = if b_over_a <= 1.0 {
        Side::LongRolling
    } else {
        Side::LongLateral
    };
    let g = b_over_a.min(1.0 / b_over_a);
    Ok(KalkerCoefficients::from_array(std::array::from_fn(|k| {
        asymptote(k, side, g, nu)
    })))
}

/// Which slender limit: b << a (long in rolling) or a << b (long laterally).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    LongRolling,
    LongLateral,
}

/// Asymptote of coefficient `k` (0..4 = c11, c22, c23, c33) at g < 1.
/// Formulas and sources: [`kalker_asymptote`].
fn asymptote(k: usize, side: Side, g: f64, nu: f64) -> f64 {
    match side {
        Side::LongRolling => {
            // Kalker 1990, Table E3 asymptotes (as in CONTACT m_hertz.f90).
            let l = (16.0 / (g * g)).ln_libm();
            let ln4 = 4.0_f64.ln_libm();
            match k {
                0 => 2.0 * PI / ((l - 2.0 * nu) * g) * (1.0 + (3.0 - ln4) / (l - 2.0 * nu)),
                1 => {
                    let d = (1.0 - nu) * l + 2.0 * nu;
                    2.0 * PI / (d * g) * (1.0 + (1.0 - nu) * (3.0 - ln4) / d)
                }
                2 => 2.0 * PI / (3.0 * g.powf_libm(1.5) * ((1.0 - nu) * l - 2.0 + 4.0 * nu)),
                // Seed 003 (after eq. 11) with L = ln(16/g^2): unverified.
                _ => PI / 4.0 * (1.0 - nu * (l - 2.0) / ((1.0 - nu) * l - 2.0 + 4.0 * nu)),
            }
        }
        Side::LongLateral => match k {
            // Kalker 1990, Table E3 asymptotes (as in CONTACT m_hertz.f90).
            0 => PI * PI / (4.0 * (1.0 - nu)),
            1 => PI * PI / 4.0,
            2 => PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln_libm() - 5.0)),
            // Strip theory limit; = seed 003's c33 formula simplified.
            _ => PI * PI / (16.0 * (1.0 - nu) * g),
        },
    }
}

/// Number of table rows in one sequence (b/a = 0.1 .. 1 .. 10).
const NODES: usize = 19;

/// Natural cubic splines of ln(c) against s = ln(b/a), one per
/// coefficient k and column j (series index 3 k + j).
struct TableSplines {
    s: [f64; NODES],
    y: [[f64; NODES]; 12],
    m: [[f64; NODES]; 12],
}

/// The 19 rows in increasing b/a: b/a = 0.1 .. 1 (TABLE_B_OVER_A
/// reversed), then b/a = 1/0.9 .. 1/0.1 (TABLE_A_OVER_B from 0.9 down).
fn row_in_order(i: usize) -> (f64, &'static TableRow) {
    if i < 10 {
        let r = &TABLE_B_OVER_A[9 - i];
        (r.g.ln_libm(), r)
    } else {
        let r = &TABLE_A_OVER_B[18 - i];
        (-r.g.ln_libm(), r)
    }
}

fn splines() -> &'static TableSplines {
    static SPLINES: OnceLock<TableSplines> = OnceLock::new();
    SPLINES.get_or_init(|| {
        let mut t = TableSplines {
            s: [0.0; NODES],
            y: [[0.0; NODES]; 12],
            m: [[0.0; NODES]; 12],
        };
        for i in 0..NODES {
            let (s, r) = row_in_order(i);
            t.s[i] = s;
            for j in 0..3 {
                for (k, c) in r.column(j).into_iter().enumerate() {
                    t.y[3 * k + j][i] = c.ln_libm();
                }
            }
        }
        for n in 0..12 {
            t.m[n] = natural_spline_second_derivatives(&t.s, &t.y[n]);
        }
        t
    })
}

/// Second derivatives of the natural cubic spline through (x, y): zero at
/// both ends, the tridiagonal system solved by the Thomas algorithm.
fn natural_spline_second_derivatives(x: &[f64; NODES], y: &[f64; NODES]) -> [f64; NODES] {
    let mut diag = [0.0; NODES];
    let mut rhs = [0.0; NODES];
    let mut upper = [0.0; NODES];
    let mut m = [0.0; NODES];
    for i in 1..NODES - 1 {
        let h0 = x[i] - x[i - 1];
        let h1 = x[i + 1] - x[i];
        diag[i] = 2.0 * (h0 + h1);
        upper[i] = h1;
        rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        if i > 1 {
            // Eliminate the sub-diagonal entry h0 with row i - 1.
            let w = h0 / diag[i - 1];
            diag[i] -= w * upper[i - 1];
            rhs[i] -= w * rhs[i - 1];
        }
    }
    for i in (1..NODES - 1).rev() {
        m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
    }
    m
}

/// Value and derivative d/ds of spline `n` at s (within the nodes).
fn spline_eval(t: &TableSplines, n: usize, s: f64) -> (f64, f64) {
    let x = &t.s;
    let i = x[1..NODES - 1].iter().take_while(|&&xi| xi <= s).count();
    let h = x[i + 1] - x[i];
    let a = (x[i + 1] - s) / h;
    let b = (s - x[i]) / h;
    let (y0, y1) = (t.y[n][i], t.y[n][i + 1]);
    let (m0, m1) = (t.m[n][i], t.m[n][i + 1]);
    let v = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
    let d = (y1 - y0) / h + (-(3.0 * a * a - 1.0) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
    (v, d)
}

/// The three columns of coefficient values c[k][j] and derivatives
/// dc/ds at b/a inside the table (exact printed values at a row).
fn columns(b_over_a: f64) -> ([[f64; 3]; 4], [[f64; 3]; 4]) {
    let t = splines();
    let s = b_over_a.ln_libm().clamp(t.s[0], t.s[NODES - 1]);
    let mut val = [[0.0; 3]; 4];
    let mut der = [[0.0; 3]; 4];
    for k in 0..4 {
        for j in 0..3 {
            let (lnc, dlnc) = spline_eval(t, 3 * k + j, s);
            let c = lnc.exp_libm();
            val[k][j] = c;
            der[k][j] = c * dlnc;
        }
    }
    if let Some(r) = table_row_at(b_over_a) {
        val = [r.c11, r.c22, r.c23, r.c33];
    }
    (val, der)
}

/// Combines the columns nu = 0, 1/4, 1/2 at `nu`: the quadratic through
/// v_j (1 - nu_j), divided by (1 - nu) (see [`kalker_coefficients`]);
/// exactly v_j at a tabulated nu. Linear in v, so it also combines
/// derivatives.
fn combine_nu(nu: f64, v: [f64; 3]) -> f64 {
    if let Some(j) = TABLE_NU.iter().position(|&t| t == nu) {
        return v[j];
    }
    // Lagrange basis on nodes 0, 1/4, 1/2.
    let l0 = (nu - 0.25) * (nu - 0.5) * 8.0;
    let l1 = -nu * (nu - 0.5) * 16.0;
    let l2 = nu * (nu - 0.25) * 8.0;
    (l0 * v[0] + l1 * 0.75 * v[1] + l2 * 0.5 * v[2]) / (1.0 - nu)
}

/// The Table method (inputs already validated).
fn table_method(b_over_a: f64, nu: f64) -> [f64; 4] {
    const G_EDGE: f64 = 0.1;
    let (side, g, edge) = if b_over_a < G_EDGE {
        (Side::LongRolling, b_over_a, G_EDGE)
    } else if b_over_a > 1.0 / G_EDGE {
        (Side::LongLateral, 1.0 / b_over_a, 1.0 / G_EDGE)
    } else {
        let (val, _) = columns(b_over_a);
        return std::array::from_fn(|k| combine_nu(nu, val[k]));
    };
    // Outside the table: asymptote times a quadratic correction in
    // u = g / 0.1 that matches value and slope at the table edge.
    let (val, der) = columns(edge);
    // d ln g / d s = +1 on the b/a side, -1 on the a/b side.
    let sign = if side == Side::LongRolling { 1.0 } else { -1.0 };
    let u = g / G_EDGE;
    std::array::from_fn(|k| {
        let c_edge = combine_nu(nu, val[k]);
        let slope_table = sign * combine_nu(nu, der[k]) / c_edge;
        let a_edge = asymptote(k, side, G_EDGE, nu);
        let h: f64 = 1e-5;
        let slope_asym = (asymptote(k, side, G_EDGE * h.exp_libm(), nu).ln_libm()
            - asymptote(k, side, G_EDGE * (-h).exp_libm(), nu).ln_libm())
            / (2.0 * h);
        let r1 = c_edge / a_edge;
        let beta = r1 * (slope_table - slope_asym) - (r1 - 1.0);
        let alpha = (r1 - 1.0) - beta;
        asymptote(k, side, g, nu) * (1.0 + alpha * u + beta * u * u)
    })
}

/// The Handbook fit (seed 000, after eq. 4.19): [c11, c22, c23].
fn handbook_fit(b_over_a: f64) -> [f64; 3] {
    let x = 1.0 / b_over_a;
    [
        3.2893 + 0.975 * x - 0.012 * x * x,
        2.4014 + 1.3179 * x - 0.02 * x * x,
        0.4147 + 1.0184 * x + 0.0565 * x * x - 0.0013 * x * x * x,
    ]
}

/// The integrals B, C, D of [`KalkerMethod::ClosedForm`] for e > 0:
/// with m = 1 - e^2 (negative for e > 1), B + D = K = R_F(0, e^2, 1),
/// D = R_D(0, e^2, 1)/3 (Carlson 1995; valid for any positive arguments),
/// C = (D - B)/m, which cancels near the circle, so for |m| < 0.05 the
/// series C = sum_n (3/2)_n/n! m^n int sin^(2n+2) cos^2 is used, with
/// int_0^(pi/2) sin^(2p) cos^2 = (pi/2) w_p / (2p + 2) and the Wallis
/// ratio w_p = (2p)! / (4^p p!^2).
fn integrals_bcd(e: f64) -> (f64, f64, f64) {
    let mc = e * e;
    let m = 1.0 - mc;
    let k = carlson_rf(0.0, mc, 1.0);
    let d = carlson_rd(0.0, mc, 1.0) / 3.0;
    let b = k - d;
    let c = if m.abs() >= 0.05 {
        (d - b) / m
    } else {
        let mut sum = 0.0;
        let mut coef = 1.0; // (3/2)_n / n!
        let mut w = 0.5; // w_(n+1)
        let mut mn = 1.0; // m^n
        for n in 0..40 {
            let nf = n as f64;
            sum += coef * mn * (PI / 2.0) * w / (2.0 * nf + 4.0);
            coef *= (1.5 + nf) / (nf + 1.0);
            w *= (2.0 * nf + 3.0) / (2.0 * nf + 4.0);
            mn *= m;
        }
        sum
    };
    (b, c, d)
}

/// The ClosedForm method (inputs validated): see [`KalkerMethod::ClosedForm`].
fn closed_form(b_over_a: f64, nu: f64) -> [f64; 4] {
    let e = 1.0 / b_over_a; // a/b
    let (b, c, d) = integrals_bcd(e);
    // Seed 003, after eq. 11 (B, C, D restored as in the variant's docs).
    let c11 = PI / (b - nu * (d - c));
    let c22 = PI / (b - nu * e * e * c);
    let c23 = c22 * e.sqrt() / 3.0;
    // Seed 003's c33 with its L(e), simplified exactly.
    let c33 = PI * PI / (16.0 * (1.0 - nu) * e);
    [c11, c22, c23, c33]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_blocks_meet_at_the_circle() {
        assert_eq!(TABLE_A_OVER_B[9].c11, TABLE_B_OVER_A[0].c11);
        assert_eq!(TABLE_A_OVER_B[9].c33, TABLE_B_OVER_A[0].c33);
    }

    #[test]
    fn tabulated_lookup_finds_both_blocks() {
        let k = kalker_coefficients_tabulated(0.5, 0.25).unwrap();
        assert_eq!(k.c22, 4.90);
        let k = kalker_coefficients_tabulated(2.0, 0.0).unwrap();
        assert_eq!(k.c33, 1.74);
        assert!(kalker_coefficients_tabulated(0.55, 0.25).is_none());
    }

    #[test]
    fn spline_reproduces_log_values_at_nodes() {
        let t = splines();
        for n in 0..12 {
            for i in 0..NODES {
                let (v, _) = spline_eval(t, n, t.s[i]);
                assert!((v - t.y[n][i]).abs() < 1e-14, "series {n} node {i}");
            }
        }
    }

    #[test]
    fn natural_spline_solves_its_system() {
        // Check the tridiagonal equations directly for one series.
        let t = splines();
        let (x, y, m) = (&t.s, &t.y[5], &t.m[5]);
        for i in 1..NODES - 1 {
            let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
            let lhs = h0 * m[i - 1] + 2.0 * (h0 + h1) * m[i] + h1 * m[i + 1];
            let rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
            assert!((lhs - rhs).abs() < 1e-12);
        }
        assert_eq!((m[0], m[NODES - 1]), (0.0, 0.0));
    }

    #[test]
    fn combine_nu_is_exact_for_one_over_one_minus_nu() {
        // c = K/(1 - nu) is reproduced exactly (c (1 - nu) is constant).
        let v = [1.0, 1.0 / 0.75, 2.0];
        for &nu in &[0.1, 0.28, 0.4] {
            assert!((combine_nu(nu, v) - 1.0 / (1.0 - nu)).abs() < 1e-14);
        }
    }

    #[test]
    fn bcd_series_and_carlson_agree_at_the_switch() {
        // Both branches near |m| = 0.05 (e^2 = 0.95 and 1.05).
        for &mc in &[0.95_f64, 1.05] {
            let e = mc.sqrt();
            let m = 1.0 - mc;
            let k = carlson_rf(0.0, mc, 1.0);
            let d = carlson_rd(0.0, mc, 1.0) / 3.0;
            let direct = (d - (k - d)) / m;
            let (_, series, _) = integrals_bcd((mc - 1e-12 * m.signum()).sqrt());
            assert!((direct / series - 1.0).abs() < 1e-10, "e = {e}");
        }
        let (b, c, d) = integrals_bcd(1.0);
        assert!((b - PI / 4.0).abs() < 1e-15 && (d - PI / 4.0).abs() < 1e-15);
        assert!((c - PI / 16.0).abs() < 1e-15);
    }
}
