//! Creepages: the rigid slip of the wheel relative to the rail, divided by
//! the rolling speed, and how a wheelset's motion produces them.
//!
//! Convention (see the crate docs): longitudinal xi and lateral eta are
//! dimensionless, spin phi is in rad/m; the rigid slip at (x, y) is
//! (xi - phi y, eta + phi x).
//!
//! # Wheelset kinematics: frame and signs
//!
//! Track frame: x forward along the track, z up (into the wheel), so y
//! points to the **left** (right-handed). A wheelset runs at speed V with
//! lateral displacement y (> 0 to the left), yaw angle psi about z (> 0
//! counter-clockwise seen from above: the left wheel moves back), lateral
//! velocity y' and yaw rate psi'. The left wheel's contact point sits at
//! +l0 from the wheelset centre, the right one at -l0. With tread conicity
//! the left wheel's rolling radius is r_L = r0 + dr_L, the right one
//! r_R = r0 + dr_R; for a conical wheelset of conicity lambda,
//! dr_L = +lambda y and dr_R = -lambda y (a shift to the left puts the left
//! contact nearer the flange).
//!
//! Contact normal (into the wheel): n_L = (0, -sin g_L, cos g_L),
//! n_R = (0, +sin g_R, cos g_R), with contact angles g_L, g_R > 0 for the
//! usual tread/flange slope (the normal tilts towards the track centre);
//! for a cone g = atan(lambda). The contact frame is the track frame
//! turned about x by the contact angle, so its x axis is the track's x.
//!
//! Rigid-body slip of the wheel's contact point (rail at rest), divided by
//! V, with axle speed omega (free rolling omega = V / r0):
//!
//! - longitudinal: xi_L = (V - l0 psi' - omega r_L) / V, so with
//!   omega = V / r0, **xi_L = -dr_L / r0 - l0 psi' / V** and
//!   **xi_R = -dr_R / r0 + l0 psi' / V**. For a cone: xi_L = -lambda y / r0
//!   (Handbook, seed 000, eq. 4.14: "nu_xl = -gamma y / r0, nu_xr = -nu_xl")
//!   and the yaw-rate terms are the damping terms of seed 000 eq. 4.17.
//!   Sign check in our convention (xi > 0 braking): the wheel with the
//!   larger radius turns faster than it travels, i.e. it is driven, so
//!   xi < 0 and Fx = -G c^2 c11 xi > 0 pushes it forward.
//! - lateral: **eta = y' / V - psi** for both wheels (seed 000 eqs. 4.15,
//!   4.17; seed 002 eq. 5), to first order in psi, plus r0 phi_w' / V for a
//!   roll rate phi_w' (seed 001 eq. 15). In the contact plane the
//!   lateral axis is tilted by the contact angle: see
//!   [`lateral_creepage_with_contact_angle`] for the two families of seed
//!   001 (eqs. 20-23). Kinematic functions apply a family only when asked
//!   (`lateral_family`), else they return the planar value (Handbook).
//! - spin: phi = (omega_wheel . n) / V with omega_wheel = (0, omega, psi'):
//!   **phi_L = -sin g_L / r0 + cos g_L psi' / V**,
//!   **phi_R = +sin g_R / r0 + cos g_R psi' / V** (seed 000 eq. 4.16,
//!   "phi = sin gamma / r0, algebraic, different for the two wheels", and
//!   seed 003 eqs. 7-8 at t = 0, which have exactly these signs).
//!
//! In a curve of radius R (> 0 to the left), the track frame turns at V/R:
//! the wheelset's absolute yaw rate is psi' + V/R and the rail under the
//! left wheel is shorter by the factor (1 - l0/R), so
//! xi_L gains -l0/R, xi_R gains +l0/R and both spins gain cos g / R
//! (see [`creepage_in_curve`]).
//!
//! Cross-check: these are the standard linearised wheelset creepages
//! (Wickens, *Fundamentals of Rail Vehicle Dynamics*, 2003, ch. 2; Garg &
//! Dukkipati, *Dynamics of Railway Vehicle Systems*, 1984, ch. 5), written in
//! this crate's axes: the pure-rolling line in a curve,
//! y = -l0 r0 / (lambda R), is tested.
//!
//! ```
//! use railcontact::creepage::{creepage_straight_track, RollingRadii, WheelsetKinematics};
//! let k = WheelsetKinematics {
//!     lateral_displacement: 0.002,
//!     radii: RollingRadii::Conical { conicity: 0.05 },
//!     ..WheelsetKinematics::default()
//! };
//! let c = creepage_straight_track(&k).unwrap();
//! // xi_L = -lambda y / r0 = -0.05 * 0.002 / 0.46
//! assert!((c.left.longitudinal + 0.05 * 0.002 / 0.46).abs() < 1e-15);
//! assert_eq!(c.right.longitudinal, -c.left.longitudinal);
//! ```

use crate::error::InputError;
use crate::fmath::Libm;
use crate::limits::{self, Limit};
use serde::{Deserialize, Serialize};

/// The three creepages at the contact centre. Deserialising checks the
/// ranges (as [`Creepage::new`]), so a case cannot carry a bad one.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, try_from = "CreepageFields")]
pub struct Creepage {
    /// Longitudinal creepage xi [-], -1..1 (> 0 braking: xi = (V - omega R) / V).
    #[serde(default)]
    pub longitudinal: f64,
    /// Lateral creepage eta [-], -1..1.
    #[serde(default)]
    pub lateral: f64,
    /// Spin creepage phi [rad/m], -1000..1000.
    #[serde(default)]
    pub spin: f64,
}

/// The fields of a [`Creepage`] as written, before the range check.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CreepageFields {
    #[serde(default)]
    longitudinal: f64,
    #[serde(default)]
    lateral: f64,
    #[serde(default)]
    spin: f64,
}

impl TryFrom<CreepageFields> for Creepage {
    type Error = InputError;

    fn try_from(f: CreepageFields) -> Result<Self, InputError> {
        Creepage::new(f.longitudinal, f.lateral, f.spin)
    }
}

impl Creepage {
    /// Validated creepages.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `creepage.longitudinal`,
    /// `creepage.lateral` or `creepage.spin` ([`limits`]).
    pub fn new(longitudinal: f64, lateral: f64, spin: f64) -> Result<Self, InputError> {
        Ok(Creepage {
            longitudinal: limits::LONGITUDINAL_CREEPAGE.check(longitudinal)?,
            lateral: limits::LATERAL_CREEPAGE.check(lateral)?,
            spin: limits::SPIN_CREEPAGE.check(spin)?,
        })
    }

    /// Checks a creepage built field by field (e.g. deserialised).
    ///
    /// # Errors
    /// As [`Creepage::new`].
    pub fn validated(self) -> Result<Self, InputError> {
        Creepage::new(self.longitudinal, self.lateral, self.spin)
    }
}

/// Dimensionless spin c phi [-] (seed 000, eq. 4.18), with Kalker's
/// characteristic length c = sqrt(a b) \[m\] and the spin phi [rad/m].
///
/// ```
/// assert_eq!(railcontact::creepage::dimensionless_spin(0.1, 0.006), 0.1 * 0.006);
/// ```
pub fn dimensionless_spin(spin: f64, c: f64) -> f64 {
    spin * c
}

/// A pair of per-wheel values, left (y > 0 side) and right.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LeftRight {
    /// Value at the left wheel.
    pub left: f64,
    /// Value at the right wheel.
    pub right: f64,
}

impl LeftRight {
    /// The same value on both wheels.
    pub fn both(v: f64) -> Self {
        LeftRight { left: v, right: v }
    }
}

/// How the rolling radii of the two wheels differ from the nominal r0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum RollingRadii {
    /// A conical (or equivalent-conicity) wheelset: dr_L = +lambda y,
    /// dr_R = -lambda y (seed 000 eq. 4.14 and Appendix 4.1).
    Conical {
        /// Conicity or equivalent conicity lambda [-], 0..=1.
        conicity: f64,
    },
    /// Rolling-radius deviations from r0 given per wheel, e.g. from a
    /// profile contact table: r = r0 + dr \[m\], each -0.05..=0.05.
    Given(LeftRight),
}

/// Which of seed 001's two lateral-creepage families to apply in the
/// contact plane (Xia, Cole, Wolfs, eqs. 20-23).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LateralFamily {
    /// eta = eta0 cos(gamma): the normal slip velocity is simply dropped
    /// (seed 001 eqs. 6 and 21).
    Cosine,
    /// eta = eta0 / cos(gamma): the normal slip velocity is zero, no
    /// penetration or separation (seed 001 eqs. 7, 22, 23; the one seed 001
    /// selects for its wagon model).
    InverseCosine,
}

/// Lateral creepage in the tilted contact plane from its planar value
/// `eta0` = (y' - r phi_roll' - V psi) / V (seed 001's "(*)" term) and the
/// contact angle `gamma` \[rad\], |gamma| <= 1.4.
///
/// Seed 001 eq. 21: eta = eta0 cos(gamma); eq. 23: eta = eta0 / cos(gamma).
/// The ratio is 1 / cos^2(gamma) (eq. 8); both are even in gamma, so the
/// sign convention of the contact angle does not matter here.
///
/// ```
/// use railcontact::creepage::{lateral_creepage_with_contact_angle, LateralFamily};
/// let g = std::f64::consts::FRAC_PI_4;
/// let e = lateral_creepage_with_contact_angle(-0.004, g, LateralFamily::InverseCosine).unwrap();
/// assert!((e + 0.004 * 2f64.sqrt()).abs() < 1e-15);
/// ```
///
/// # Errors
/// [`InputError::OutOfRange`] naming `eta0` ([`limits::PLANAR_LATERAL_CREEPAGE`])
/// or `contact_angle` ([`limits::CONTACT_ANGLE`]).
pub fn lateral_creepage_with_contact_angle(
    eta0: f64,
    gamma: f64,
    family: LateralFamily,
) -> Result<f64, InputError> {
    let eta0 = limits::PLANAR_LATERAL_CREEPAGE.check(eta0)?;
    let gamma = limits::CONTACT_ANGLE.check(gamma)?;
    Ok(lateral_family_apply(eta0, gamma, family))
}

/// Both families of [`lateral_creepage_with_contact_angle`] at once, so a
/// caller can compare them: `(cosine, inverse_cosine)`.
///
/// # Errors
/// As [`lateral_creepage_with_contact_angle`].
pub fn lateral_creepage_both_families(eta0: f64, gamma: f64) -> Result<(f64, f64), InputError> {
    Ok((
        lateral_creepage_with_contact_angle(eta0, gamma, LateralFamily::Cosine)?,
        lateral_creepage_with_contact_angle(eta0, gamma, LateralFamily::InverseCosine)?,
    ))
}

fn lateral_family_apply(eta0: f64, gamma: f64, family: LateralFamily) -> f64 {
    match family {
        LateralFamily::Cosine => eta0 * gamma.cos_libm(), // seed 001 eq. 21
        LateralFamily::InverseCosine => eta0 / gamma.cos_libm(), // seed 001 eq. 23
    }
}

/// The motion of a wheelset on straight track (or relative to a curved
/// track's centreline, see [`CurveKinematics`]). Axes and signs: see the
/// module docs. Small yaw angles are assumed (first order in psi).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WheelsetKinematics {
    /// Running speed V [m/s], 0.1..=200, the ceiling of [`limits::SPEED`] (default 20).
    pub speed: f64,
    /// Nominal rolling radius r0 \[m\], 0.1..=1.5 (default 0.46).
    pub nominal_rolling_radius: f64,
    /// Half the lateral distance between the two contact points l0 \[m\],
    /// 0.2..=1.5 (default 0.75, standard gauge).
    pub half_contact_distance: f64,
    /// Lateral displacement y \[m\] of the wheelset from the track centre,
    /// > 0 to the left, -0.1..=0.1 (default 0).
    pub lateral_displacement: f64,
    /// Yaw angle psi \[rad\], > 0 counter-clockwise from above,
    /// -0.2..=0.2 (default 0).
    pub yaw_angle: f64,
    /// Lateral velocity y' [m/s], -10..=10 (default 0): dynamic term.
    pub lateral_velocity: f64,
    /// Yaw rate psi' [rad/s], -10..=10 (default 0): dynamic term.
    pub yaw_rate: f64,
    /// Roll rate phi_w' [rad/s] about x (> 0 lifts the left wheel),
    /// -10..=10 (default 0): moves the contact points laterally by
    /// +r0 phi_w', so eta gains r0 phi_w' / V (seed 001's "- r phi'_w" in its
    /// y-to-the-right axes).
    pub roll_rate: f64,
    /// Rolling radii (default conical, lambda = 0.05).
    pub radii: RollingRadii,
    /// Contact angles gamma_L, gamma_R \[rad\], each -1.4..=1.4, > 0 when the
    /// normal tilts towards the track centre (default: atan(lambda) on both
    /// wheels for a conical wheelset, 0 for given radii).
    pub contact_angle: Option<LeftRight>,
    /// Lateral creepage family in the contact plane (default `None`: the
    /// planar eta = y'/V - psi of seed 000 eqs. 4.15/4.17).
    pub lateral_family: Option<LateralFamily>,
    /// Kalker's characteristic length c = sqrt(ab) \[m\] of each contact,
    /// each 1e-6..=1; when given the dimensionless spins c phi are filled in
    /// (default `None`).
    pub contact_c: Option<LeftRight>,
}

impl Default for WheelsetKinematics {
    fn default() -> Self {
        WheelsetKinematics {
            speed: 20.0,
            nominal_rolling_radius: 0.46,
            half_contact_distance: 0.75,
            lateral_displacement: 0.0,
            yaw_angle: 0.0,
            lateral_velocity: 0.0,
            yaw_rate: 0.0,
            roll_rate: 0.0,
            radii: RollingRadii::Conical { conicity: 0.05 },
            contact_angle: None,
            lateral_family: None,
            contact_c: None,
        }
    }
}

/// A wheelset in a curve: its motion relative to the curved track and the
/// curve radius.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveKinematics {
    /// Lateral displacement, yaw (angle of attack, relative to the track
    /// tangent), their rates, radii and contact angles, as on straight track.
    pub wheelset: WheelsetKinematics,
    /// Signed curve radius R \[m\], > 0 for a curve to the left (centre on the
    /// +y side), < 0 to the right; 10 <= |R| <= 1e6. The left wheel is then
    /// on the inner rail for R > 0.
    pub curve_radius: f64,
}

/// Creepages of both wheels of a wheelset.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelsetCreepages {
    /// Left wheel (y > 0 side).
    pub left: Creepage,
    /// Right wheel.
    pub right: Creepage,
    /// Dimensionless spins c phi [-] (seed 000 eq. 4.18), when the contact
    /// sizes were given.
    pub dimensionless_spin: Option<LeftRight>,
}

/// Creepages of a wheelset on straight track, quasi-static plus the
/// dynamic (damping) terms, from the formulas in the module docs:
/// xi_L = -dr_L / r0 - l0 psi'/V, xi_R = -dr_R / r0 + l0 psi'/V
/// (seed 000 eqs. 4.14, 4.17), eta = y'/V - psi (eqs. 4.15, 4.17, optionally
/// in the contact plane by seed 001 eqs. 21/23), phi_L = -sin g_L / r0 +
/// cos g_L psi'/V, phi_R = +sin g_R / r0 + cos g_R psi'/V (eq. 4.16;
/// seed 003 eqs. 7-8 at t = 0).
///
/// ```
/// use railcontact::creepage::{creepage_straight_track, WheelsetKinematics};
/// let k = WheelsetKinematics { yaw_angle: 0.004, ..WheelsetKinematics::default() };
/// let c = creepage_straight_track(&k).unwrap();
/// assert_eq!(c.left.lateral, -0.004); // eta = -psi
/// ```
///
/// # Errors
/// [`InputError::OutOfRange`] naming the input as the case writes it,
/// `kinematics.straight_track.<field>` ([`limits`], e.g.
/// `kinematics.straight_track.radii.conical.conicity`). When the motion
/// gives a creepage outside the range of [`Creepage::new`], the error names
/// the input whose term of that creepage is largest (e.g.
/// `kinematics.straight_track.lateral_velocity` for eta = y'/V = 100), and
/// its allowed text says the creepage must stay within its range.
pub fn creepage_straight_track(
    input: &WheelsetKinematics,
) -> Result<WheelsetCreepages, InputError> {
    wheelset_creepages(input, None)
}

/// Creepages of a wheelset in a curve of signed radius R: the straight-track
/// formulas of [`creepage_straight_track`] plus the curve terms, derived
/// from rigid-body kinematics in the track frame turning at V/R:
/// xi_L += -l0/R, xi_R += +l0/R (the inner rail is shorter), and
/// phi += cos(g)/R on both wheels (the wheelset yaws at V/R).
/// The lateral creepage keeps y'/V - psi with psi relative to the track
/// tangent. Cant does not enter: it tilts the track plane but creates no
/// rigid slip in it (its effect is on the loads).
///
/// Seed 003 (eqs. 3-8) lets the curve enter only through the yaw angle of
/// eq. 2 and has no rail-length term l0/R; see [`creepage_in_curve_seed003`]
/// for that form.
///
/// ```
/// use railcontact::creepage::{creepage_in_curve, CurveKinematics, RollingRadii, WheelsetKinematics};
/// // pure rolling line: y = -l0 r0 / (lambda R)
/// let (l0, r0, lambda, r) = (0.75, 0.46, 0.2, 600.0);
/// let k = CurveKinematics {
///     wheelset: WheelsetKinematics {
///         lateral_displacement: -l0 * r0 / (lambda * r),
///         radii: RollingRadii::Conical { conicity: lambda },
///         ..WheelsetKinematics::default()
///     },
///     curve_radius: r,
/// };
/// let c = creepage_in_curve(&k).unwrap();
/// assert!(c.left.longitudinal.abs() < 1e-15 && c.right.longitudinal.abs() < 1e-15);
/// ```
///
/// # Errors
/// As [`creepage_straight_track`], the wheelset's fields under
/// `kinematics.curve.wheelset.`, and `kinematics.curve.curve_radius`
/// ([`limits::CURVE_RADIUS`]) when |R| < 10 m, |R| > 1e6 m or not finite.
pub fn creepage_in_curve(input: &CurveKinematics) -> Result<WheelsetCreepages, InputError> {
    let r = limits::CURVE_RADIUS.check(input.curve_radius)?;
    wheelset_creepages(&input.wheelset, Some(r)).map_err(in_curve)
}

/// The wheelset's entries of [`limits`] carry the straight-track path; in a
/// curve the same description sits at `kinematics.curve.wheelset`.
fn in_curve(e: InputError) -> InputError {
    const STRAIGHT: &str = "kinematics.straight_track.";
    const CURVE: &str = "kinematics.curve.wheelset.";
    let moved = |f: std::borrow::Cow<'static, str>| match f.strip_prefix(STRAIGHT) {
        Some(rest) => format!("{CURVE}{rest}").into(),
        None => f,
    };
    match e {
        InputError::OutOfRange {
            field,
            value,
            allowed,
        } => InputError::OutOfRange {
            field: moved(field),
            value,
            allowed,
        },
        InputError::Invalid { field, message } => InputError::Invalid {
            field: moved(field),
            message,
        },
    }
}

/// One term of a computed creepage and the input that drives it.
#[derive(Debug, Clone, Copy)]
struct Term {
    /// The term's contribution to the creepage.
    value: f64,
    /// The input's entry of [`limits`].
    input: &'static Limit,
    /// The input's value.
    input_value: f64,
}

impl Term {
    fn new(value: f64, input: &'static Limit, input_value: f64) -> Term {
        Term {
            value,
            input,
            input_value,
        }
    }
}

/// Checks a creepage computed from the inputs against `output`'s range.
/// Out of range, the error names the input of the largest term (an input
/// the case has: every term of an input left at its default is zero or
/// in range) and says which creepage must stay in which range.
fn computed(
    output: &Limit,
    what: &str,
    formula: &str,
    value: f64,
    terms: &[Term],
) -> Result<f64, InputError> {
    if output.contains(value) {
        return Ok(value);
    }
    let largest = terms
        .iter()
        .filter(|t| t.value.is_finite() && t.value != 0.0)
        .max_by(|a, b| a.value.abs().total_cmp(&b.value.abs()));
    match largest {
        Some(t) => Err(InputError::OutOfRange {
            field: t.input.field.into(),
            value: t.input_value,
            allowed: format!(
                "{}, and the resulting {what} {formula} = {value} must stay within {}",
                t.input.allowed(),
                output.allowed()
            )
            .into(),
        }),
        None => Err(output.error(value)),
    }
}

struct Checked {
    v: f64,
    r0: f64,
    l0: f64,
    /// eta0 = (y' + r0 phi_w') / V - psi.
    eta0: f64,
    /// Its terms y'/V, r0 phi_w'/V and -psi.
    eta0_terms: [Term; 3],
    yaw_rate: f64,
    /// dr_L, dr_R with the input that sets each.
    dr: [Term; 2],
    /// gamma_L, gamma_R with the input that sets each.
    gamma: [Term; 2],
}

fn check_wheelset(k: &WheelsetKinematics) -> Result<Checked, InputError> {
    use limits::*;
    let v = WHEELSET_SPEED.check(k.speed)?;
    let r0 = WHEELSET_NOMINAL_ROLLING_RADIUS.check(k.nominal_rolling_radius)?;
    let l0 = WHEELSET_HALF_CONTACT_DISTANCE.check(k.half_contact_distance)?;
    let y = WHEELSET_LATERAL_DISPLACEMENT.check(k.lateral_displacement)?;
    let psi = WHEELSET_YAW_ANGLE.check(k.yaw_angle)?;
    let yd = WHEELSET_LATERAL_VELOCITY.check(k.lateral_velocity)?;
    let yaw_rate = WHEELSET_YAW_RATE.check(k.yaw_rate)?;
    let roll_rate = WHEELSET_ROLL_RATE.check(k.roll_rate)?;
    let (dr, cone_gamma) = match k.radii {
        RollingRadii::Conical { conicity } => {
            let lambda = WHEELSET_CONICITY.check(conicity)?;
            // seed 000 eq. 4.14: dr = +-lambda y, set by y (lambda has a default)
            let d = |dr| Term::new(dr, &WHEELSET_LATERAL_DISPLACEMENT, y);
            (
                [d(lambda * y), d(-lambda * y)],
                Some(Term::new(lambda.atan_libm(), &WHEELSET_CONICITY, lambda)),
            )
        }
        RollingRadii::Given(d) => {
            let left = WHEELSET_RADIUS_DEVIATION_LEFT.check(d.left)?;
            let right = WHEELSET_RADIUS_DEVIATION_RIGHT.check(d.right)?;
            (
                [
                    Term::new(left, &WHEELSET_RADIUS_DEVIATION_LEFT, left),
                    Term::new(right, &WHEELSET_RADIUS_DEVIATION_RIGHT, right),
                ],
                None,
            )
        }
    };
    let gamma = match (k.contact_angle, cone_gamma) {
        (Some(g), _) => {
            let left = WHEELSET_CONTACT_ANGLE_LEFT.check(g.left)?;
            let right = WHEELSET_CONTACT_ANGLE_RIGHT.check(g.right)?;
            [
                Term::new(left, &WHEELSET_CONTACT_ANGLE_LEFT, left),
                Term::new(right, &WHEELSET_CONTACT_ANGLE_RIGHT, right),
            ]
        }
        (None, Some(cone)) => [cone, cone],
        (None, None) => [
            Term::new(0.0, &WHEELSET_CONTACT_ANGLE_LEFT, 0.0),
            Term::new(0.0, &WHEELSET_CONTACT_ANGLE_RIGHT, 0.0),
        ],
    };
    if let Some(c) = k.contact_c {
        WHEELSET_CONTACT_C_LEFT.check(c.left)?;
        WHEELSET_CONTACT_C_RIGHT.check(c.right)?;
    }
    Ok(Checked {
        v,
        r0,
        l0,
        // seed 000 eq. 4.17, seed 002 eq. 5; roll term: seed 001 eq. 15 in our axes
        eta0: (yd + r0 * roll_rate) / v - psi,
        eta0_terms: [
            Term::new(yd / v, &WHEELSET_LATERAL_VELOCITY, yd),
            Term::new(r0 * roll_rate / v, &WHEELSET_ROLL_RATE, roll_rate),
            Term::new(-psi, &WHEELSET_YAW_ANGLE, psi),
        ],
        yaw_rate,
        dr,
        gamma,
    })
}

/// The common kernel; `curve_radius` R \[m\] in a curve (None: straight
/// track).
fn wheelset_creepages(
    k: &WheelsetKinematics,
    curve_radius: Option<f64>,
) -> Result<WheelsetCreepages, InputError> {
    use limits::{
        CURVE_RADIUS, LATERAL_CREEPAGE, LONGITUDINAL_CREEPAGE, SPIN_CREEPAGE, WHEELSET_YAW_RATE,
    };
    let s = check_wheelset(k)?;
    let curvature = curve_radius.map_or(0.0, |r| 1.0 / r);
    let r = curve_radius.unwrap_or(f64::INFINITY);
    let curve = |value| Term::new(value, &CURVE_RADIUS, r);
    let yaw = |value| Term::new(value, &WHEELSET_YAW_RATE, s.yaw_rate);
    // Absolute yaw rate over V: psi'/V + 1/R (track frame turns at V/R).
    let yaw_per_m = s.yaw_rate / s.v + curvature;
    // The formulas of the allowed texts, per wheel (left, right).
    let (xi_text, phi_text) = if curve_radius.is_some() {
        (
            [
                "xi_L = -dr_L / r0 - l0 (psi'/V + 1/R)",
                "xi_R = -dr_R / r0 + l0 (psi'/V + 1/R)",
            ],
            [
                "phi_L = -sin(gamma_L) / r0 + cos(gamma_L) (psi'/V + 1/R)",
                "phi_R = sin(gamma_R) / r0 + cos(gamma_R) (psi'/V + 1/R)",
            ],
        )
    } else {
        (
            [
                "xi_L = -dr_L / r0 - l0 psi'/V",
                "xi_R = -dr_R / r0 + l0 psi'/V",
            ],
            [
                "phi_L = -sin(gamma_L) / r0 + cos(gamma_L) psi'/V",
                "phi_R = sin(gamma_R) / r0 + cos(gamma_R) psi'/V",
            ],
        )
    };
    let eta0 = s.eta0;
    let eta_text = match k.lateral_family {
        None => "(y' + r0 phi_w') / V - psi",
        Some(LateralFamily::Cosine) => "((y' + r0 phi_w') / V - psi) cos(gamma)",
        Some(LateralFamily::InverseCosine) => "((y' + r0 phi_w') / V - psi) / cos(gamma)",
    };
    let wheel = |side: usize, sign: f64, name: &str| -> Result<Creepage, InputError> {
        let (dr, g) = (s.dr[side], s.gamma[side]);
        // Longitudinal (module docs; seed 000 eqs. 4.14, 4.17), curve term -+l0/R.
        let xi_terms = [
            Term {
                value: -dr.value / s.r0,
                ..dr
            },
            yaw(-sign * s.l0 * s.yaw_rate / s.v),
            curve(-sign * s.l0 * curvature),
        ];
        let xi = -dr.value / s.r0 - sign * s.l0 * yaw_per_m;
        // Lateral (seed 000 eqs. 4.15, 4.17; seed 001 eqs. 21/23 on request).
        let eta = match k.lateral_family {
            None => eta0,
            Some(f) => lateral_family_apply(eta0, g.value, f),
        };
        // Spin (seed 000 eq. 4.16; seed 003 eqs. 7-8 at t = 0).
        let (sin, cos) = (g.value.sin_libm(), g.value.cos_libm());
        let phi_terms = [
            Term {
                value: -sign * sin / s.r0,
                ..g
            },
            yaw(cos * s.yaw_rate / s.v),
            curve(cos * curvature),
        ];
        let phi = -sign * sin / s.r0 + cos * yaw_per_m;
        Ok(Creepage {
            longitudinal: computed(
                &LONGITUDINAL_CREEPAGE,
                &format!("{name} longitudinal creepage"),
                xi_text[side],
                xi,
                &xi_terms,
            )?,
            lateral: computed(
                &LATERAL_CREEPAGE,
                &format!("{name} lateral creepage"),
                &format!("eta = {eta_text}"),
                eta,
                &s.eta0_terms,
            )?,
            spin: computed(
                &SPIN_CREEPAGE,
                &format!("{name} spin"),
                phi_text[side],
                phi,
                &phi_terms,
            )?,
        })
    };
    let left = wheel(0, 1.0, "left")?;
    let right = wheel(1, -1.0, "right")?;
    Ok(with_dimensionless_spin(left, right, k.contact_c))
}

fn with_dimensionless_spin(
    left: Creepage,
    right: Creepage,
    contact_c: Option<LeftRight>,
) -> WheelsetCreepages {
    WheelsetCreepages {
        left,
        right,
        dimensionless_spin: contact_c.map(|c| LeftRight {
            left: dimensionless_spin(left.spin, c.left),
            right: dimensionless_spin(right.spin, c.right),
        }),
    }
}

/// Validates creepages computed by a form no case reaches (seed 003's),
/// naming the output (`left.creepage.spin`, ...).
fn finish(
    l: (f64, f64, f64),
    r: (f64, f64, f64),
    contact_c: Option<LeftRight>,
) -> Result<WheelsetCreepages, InputError> {
    let left = Creepage::new(l.0, l.1, l.2).map_err(|e| e.within("left"))?;
    let right = Creepage::new(r.0, r.1, r.2).map_err(|e| e.within("right"))?;
    Ok(with_dimensionless_spin(left, right, contact_c))
}

/// Seed 003, eq. 2: the range of the yaw angle of a rigid wheelset pair of
/// axle spacing a_p \[m\] in a curve of radius R \[m\] with lateral shift y \[m\]:
/// `(alpha_c, alpha_s)` \[rad\] with alpha_c = asin(a_p / (2R)) and
/// alpha_s = asin((a_p^2 + 2 R y - y^2) / (2 R a_p)). At y = 0 both agree.
///
/// ```
/// let (ac, as_) = railcontact::creepage::yaw_angle_range_in_curve(2.0, 200.0, 0.0).unwrap();
/// assert!((ac - (0.005f64).asin()).abs() < 1e-15 && (as_ - ac).abs() < 1e-15);
/// ```
///
/// # Errors
/// [`InputError::OutOfRange`] naming `axle_spacing` ([`limits::AXLE_SPACING`]),
/// `curve_radius` ([`limits::YAW_RANGE_CURVE_RADIUS`], positive: the seed's
/// geometry is unsigned), `lateral_displacement`
/// ([`limits::YAW_RANGE_LATERAL_DISPLACEMENT`]), or `alpha_s` when the asin
/// argument leaves -1..=1 ([`limits::YAW_RANGE_SINE`]).
pub fn yaw_angle_range_in_curve(
    axle_spacing: f64,
    curve_radius: f64,
    lateral_displacement: f64,
) -> Result<(f64, f64), InputError> {
    let ap = limits::AXLE_SPACING.check(axle_spacing)?;
    let r = limits::YAW_RANGE_CURVE_RADIUS.check(curve_radius)?;
    let y = limits::YAW_RANGE_LATERAL_DISPLACEMENT.check(lateral_displacement)?;
    let alpha_c = (ap / (2.0 * r)).asin_libm(); // seed 003 eq. 2
    let arg = (ap * ap + 2.0 * r * y - y * y) / (2.0 * r * ap); // seed 003 eq. 2
    let arg = limits::YAW_RANGE_SINE.check(arg)?;
    Ok((alpha_c, arg.asin_libm()))
}

/// Inputs of seed 003's curve creepages (eqs. 3-8), in the seed's own
/// symbols and signs, converted to SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Seed003CurveInput {
    /// Nominal rolling radius r \[m\], 0.1..=1.5.
    pub nominal_rolling_radius: f64,
    /// The seed's gamma, used both as conicity (r +- gamma y_c) and as
    /// contact angle \[rad\], -1.4..=1.4.
    pub gamma: f64,
    /// y_c \[m\]: distance from the nominal to the instant rolling circle,
    /// -0.1..=0.1.
    pub rolling_circle_shift: f64,
    /// e_c \[m\]: distance from the wheelset centre to the nominal rolling
    /// circle, 0.2..=1.5.
    pub half_contact_distance: f64,
    /// Forward speed v [m/s], 0.1..=200.
    pub speed: f64,
    /// Time t \[s\], 0..=1e4: the seed's formulas carry the wheel's rotation
    /// angle v t / r.
    pub time: f64,
    /// Yaw angle alpha_s \[rad\], -0.2..=0.2 (from eq. 2; the seed counts it
    /// clockwise).
    pub yaw_angle: f64,
    /// Yaw rate alpha_v [rad/s], -10..=10.
    pub yaw_rate: f64,
    /// Lateral velocity of the wheelset centre y_cv [m/s], -10..=10.
    pub lateral_velocity: f64,
}

/// Seed 003's creepages in a curve, eqs. 3-8, as printed (theta = v t / r):
///
/// - xi_l = (1 - (r + g y_c)/r) cos a_s + [(y_c + e_c) cos theta -
///   (r + g y_c) sin theta] a_v / v (eq. 3); xi_r the same with
///   (r - g y_c) and (y_c - e_c) (eq. 4);
/// - phi_l = -sin g / r + cos(g + theta) a_v / v (eq. 7),
///   phi_r = sin g / r + cos(g - theta) a_v / v (eq. 8);
/// - eta (eqs. 5-6) only in its reconstructable part:
///   eta_l = (-sin a_s + cos a_s y_cv / v) cos(theta + g), eta_r the same
///   with cos(theta - g). The rest of the printed brackets
///   (-y_cv + (r + g y_c) theta cos g, ...) mixes m/s with m and
///   dimensionless terms and is left out.
///
/// Against the rigid-body derivation of [`creepage_in_curve`] at t = 0:
/// the radius and spin terms agree, but the yaw-rate term of eq. 3
/// (+e_c a_v / v on the left wheel) has the sign of -l0 psi'/V only if
/// a_v = -psi', while eq. 7 needs a_v = +psi'; the seed is not consistent
/// with one yaw sign, and has no rail-length term l0/R. Use
/// [`creepage_in_curve`] for computation; this form is here to compare with
/// the seed.
///
/// # Errors
/// [`InputError::OutOfRange`] naming the input field as `seed003.<field>`
/// ([`limits`]), or `left.creepage.*` / `right.creepage.*` when a creepage
/// leaves the range of [`Creepage::new`].
pub fn creepage_in_curve_seed003(
    input: &Seed003CurveInput,
) -> Result<WheelsetCreepages, InputError> {
    use limits::*;
    let r = SEED003_NOMINAL_ROLLING_RADIUS.check(input.nominal_rolling_radius)?;
    let g = SEED003_GAMMA.check(input.gamma)?;
    let yc = SEED003_ROLLING_CIRCLE_SHIFT.check(input.rolling_circle_shift)?;
    let ec = SEED003_HALF_CONTACT_DISTANCE.check(input.half_contact_distance)?;
    let v = SEED003_SPEED.check(input.speed)?;
    let t = SEED003_TIME.check(input.time)?;
    let a_s = SEED003_YAW_ANGLE.check(input.yaw_angle)?;
    let a_v = SEED003_YAW_RATE.check(input.yaw_rate)?;
    let ycv = SEED003_LATERAL_VELOCITY.check(input.lateral_velocity)?;
    let th = v * t / r;
    let (s, c) = (th.sin_libm(), th.cos_libm());
    // seed 003 eq. 3 (left) and eq. 4 (right)
    let xi_l =
        (1.0 - (r + g * yc) / r) * a_s.cos_libm() + ((yc + ec) * c - (r + g * yc) * s) * a_v / v;
    let xi_r =
        (1.0 - (r - g * yc) / r) * a_s.cos_libm() + ((yc - ec) * c - (r - g * yc) * s) * a_v / v;
    // seed 003 eqs. 5-6, reconstructable part only (see docs)
    let eta0 = -a_s.sin_libm() + a_s.cos_libm() * ycv / v;
    let eta_l = eta0 * (th + g).cos_libm();
    let eta_r = eta0 * (th - g).cos_libm();
    // seed 003 eq. 7 (left) and eq. 8 (right)
    let phi_l = -g.sin_libm() / r + (g + th).cos_libm() * a_v / v;
    let phi_r = g.sin_libm() / r + (g - th).cos_libm() * a_v / v;
    finish((xi_l, eta_l, phi_l), (xi_r, eta_r, phi_r), None)
}

/// Inputs for creepages from measured wheel angular speeds (seeds 002 and
/// 004: left and right wheel creepages from omega, r and V).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelSpeedKinematics {
    /// Vehicle (wheelset centre) speed V [m/s], 0.1..=200.
    pub speed: f64,
    /// Wheel angular speeds omega_L, omega_R [rad/s], each 0..=2000 (equal
    /// for a solid axle, different for independently rotating wheels).
    pub angular_speed: LeftRight,
    /// Rolling radii at the contact r_L, r_R \[m\], each 0.1..=1.5.
    pub rolling_radius: LeftRight,
    /// Half the lateral distance between the contacts l0 \[m\], 0.2..=1.5.
    pub half_contact_distance: f64,
    /// Lateral velocity y' [m/s], -10..=10.
    pub lateral_velocity: f64,
    /// Yaw angle psi \[rad\], -1..=1 (first-order formula; seed 002 uses
    /// psi = 0.925 rad, far beyond where eta = y'/V - psi is accurate).
    pub yaw_angle: f64,
    /// Yaw rate psi' [rad/s], -10..=10.
    pub yaw_rate: f64,
    /// Contact angles gamma_L, gamma_R \[rad\], each -1.4..=1.4 (> 0 when the
    /// normal tilts towards the track centre).
    pub contact_angle: LeftRight,
}

/// Creepages of the two wheels from their angular speeds, in this crate's
/// signs:
///
/// - xi_L = (V - l0 psi' - omega_L r_L) / V, xi_R = (V + l0 psi' -
///   omega_R r_R) / V. Seed 002 eqs. 4/10 and seed 004 eqs. 1-2 define
///   lambda_x = (r omega - V) / V, the **opposite sign** (positive when
///   driving) and without the yaw-rate term; xi = -lambda_x at psi' = 0.
/// - eta = y'/V - psi on both wheels (seed 002 eqs. 5/11).
/// - phi_L = (-omega_L sin g_L + psi' cos g_L) / V, phi_R =
///   (omega_R sin g_R + psi' cos g_R) / V: the wheel's angular velocity
///   projected on the contact normal. Seed 002 eqs. 6/12 write
///   "psi'_L = W_L / v" without the projection sin(gamma); that ratio is
///   omega / V ~ 1/r, not a spin creepage, and is not used here.
///
/// With omega = V / r0 on both wheels this equals [`creepage_straight_track`].
///
/// # Errors
/// [`InputError::OutOfRange`] naming the input as the case writes it,
/// `kinematics.wheel_speeds.<field>` ([`limits`]). A creepage out of the
/// range of [`Creepage::new`] (e.g. a wheel spinning at many times the
/// rolling speed) is reported against the input of its largest term (e.g.
/// `kinematics.wheel_speeds.angular_speed.left`), with an allowed text that
/// says the creepage must stay within its range.
pub fn creepage_from_wheel_speeds(
    input: &WheelSpeedKinematics,
) -> Result<WheelsetCreepages, InputError> {
    use limits::*;
    let v = WHEEL_SPEEDS_SPEED.check(input.speed)?;
    let wl = WHEEL_SPEEDS_ANGULAR_SPEED_LEFT.check(input.angular_speed.left)?;
    let wr = WHEEL_SPEEDS_ANGULAR_SPEED_RIGHT.check(input.angular_speed.right)?;
    let rl = WHEEL_SPEEDS_ROLLING_RADIUS_LEFT.check(input.rolling_radius.left)?;
    let rr = WHEEL_SPEEDS_ROLLING_RADIUS_RIGHT.check(input.rolling_radius.right)?;
    let l0 = WHEEL_SPEEDS_HALF_CONTACT_DISTANCE.check(input.half_contact_distance)?;
    let yd = WHEEL_SPEEDS_LATERAL_VELOCITY.check(input.lateral_velocity)?;
    let psi = WHEEL_SPEEDS_YAW_ANGLE.check(input.yaw_angle)?;
    let pd = WHEEL_SPEEDS_YAW_RATE.check(input.yaw_rate)?;
    let gl = WHEEL_SPEEDS_CONTACT_ANGLE_LEFT.check(input.contact_angle.left)?;
    let gr = WHEEL_SPEEDS_CONTACT_ANGLE_RIGHT.check(input.contact_angle.right)?;
    let eta = yd / v - psi; // seed 002 eqs. 5/11
    let eta_terms = [
        Term::new(yd / v, &WHEEL_SPEEDS_LATERAL_VELOCITY, yd),
        Term::new(-psi, &WHEEL_SPEEDS_YAW_ANGLE, psi),
    ];
    let yaw = |value| Term::new(value, &WHEEL_SPEEDS_YAW_RATE, pd);
    let wheel = |name: &str,
                 sign: f64,
                 w: f64,
                 omega: &'static Limit,
                 r: f64,
                 g: f64|
     -> Result<Creepage, InputError> {
        // Longitudinal: xi = (V -+ l0 psi' - omega r) / V (our sign; = -seed 002 eqs. 4/10).
        let xi = (v - sign * l0 * pd - w * r) / v;
        // Spin: (omega_wheel . n) / V (module docs).
        let (sin, cos) = (g.sin_libm(), g.cos_libm());
        let phi = (-sign * w * sin + pd * cos) / v;
        Ok(Creepage {
            longitudinal: computed(
                &LONGITUDINAL_CREEPAGE,
                &format!("{name} longitudinal creepage"),
                if sign > 0.0 {
                    "xi_L = (V - l0 psi' - omega_L r_L) / V"
                } else {
                    "xi_R = (V + l0 psi' - omega_R r_R) / V"
                },
                xi,
                &[Term::new(-w * r / v, omega, w), yaw(-sign * l0 * pd / v)],
            )?,
            lateral: computed(
                &LATERAL_CREEPAGE,
                &format!("{name} lateral creepage"),
                "eta = y'/V - psi",
                eta,
                &eta_terms,
            )?,
            spin: computed(
                &SPIN_CREEPAGE,
                &format!("{name} spin"),
                if sign > 0.0 {
                    "phi_L = (-omega_L sin(gamma_L) + psi' cos(gamma_L)) / V"
                } else {
                    "phi_R = (omega_R sin(gamma_R) + psi' cos(gamma_R)) / V"
                },
                phi,
                &[Term::new(-sign * w * sin / v, omega, w), yaw(pd * cos / v)],
            )?,
        })
    };
    let left = wheel("left", 1.0, wl, &WHEEL_SPEEDS_ANGULAR_SPEED_LEFT, rl, gl)?;
    let right = wheel("right", -1.0, wr, &WHEEL_SPEEDS_ANGULAR_SPEED_RIGHT, rr, gr)?;
    Ok(with_dimensionless_spin(left, right, None))
}

/// Seed 002's "total creepage" of a wheelset (eqs. 13-16; seed 004
/// eqs. 3, 5-7): the sums over the two wheels and the root-sum-square.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TotalCreepage {
    /// lambda_x = xi_L + xi_R [-] (seed 002 eq. 13), in this crate's sign.
    pub longitudinal: f64,
    /// lambda_y = eta_L + eta_R [-] (seed 002 eq. 14).
    pub lateral: f64,
    /// lambda_psi = phi_L + phi_R [rad/m] (seed 002 eq. 15).
    pub spin: f64,
    /// lambda = sqrt(lambda_x^2 + lambda_y^2 + (L lambda_psi)^2) [-]
    /// (seed 002 eq. 16) with the spin made dimensionless by the length L.
    pub magnitude: f64,
}

/// Seed 002's total creepage (eqs. 13-16). The seed adds a spin in rad/m to
/// dimensionless creepages; here the spin is multiplied by `spin_length`
/// L \[m\] first (0..=1): L = c = sqrt(ab) follows seed 000 eq. 4.18, L = 1 m
/// reproduces the seed's numbers in SI. (Seed 004 eq. 7 prints the spin
/// term unsquared, an evident slip; the square of eq. 16 is used.) Only the
/// magnitude is sign-independent; the sums follow this crate's xi sign.
///
/// ```
/// use railcontact::creepage::{total_creepage, Creepage, WheelsetCreepages};
/// let w = WheelsetCreepages {
///     left: Creepage::new(0.003, 0.0, 0.0).unwrap(),
///     right: Creepage::new(0.001, 0.0, 0.0).unwrap(),
///     dimensionless_spin: None,
/// };
/// assert!((total_creepage(&w, 0.0).unwrap().magnitude - 0.004).abs() < 1e-15);
/// ```
///
/// # Errors
/// [`InputError::OutOfRange`] naming `spin_length` ([`limits::SPIN_LENGTH`]).
pub fn total_creepage(
    w: &WheelsetCreepages,
    spin_length: f64,
) -> Result<TotalCreepage, InputError> {
    let l = limits::SPIN_LENGTH.check(spin_length)?;
    let lx = w.left.longitudinal + w.right.longitudinal; // seed 002 eq. 13
    let ly = w.left.lateral + w.right.lateral; // seed 002 eq. 14
    let lp = w.left.spin + w.right.spin; // seed 002 eq. 15
    Ok(TotalCreepage {
        longitudinal: lx,
        lateral: ly,
        spin: lp,
        magnitude: (lx * lx + ly * ly + (l * lp) * (l * lp)).sqrt(), // seed 002 eq. 16
    })
}

#[cfg(test)]
mod tests {

    use super::*;

    #[test]
    fn out_of_range_spin_names_the_field() {
        assert_eq!(
            Creepage::new(0.0, 0.0, 2000.0).unwrap_err().field(),
            "creepage.spin"
        );
        assert_eq!(
            Creepage::new(f64::NAN, 0.0, 0.0).unwrap_err().field(),
            "creepage.longitudinal"
        );
    }

    #[test]
    fn yaw_rate_gives_opposite_longitudinal_creepage_on_the_two_wheels() {
        let k = WheelsetKinematics {
            yaw_rate: 0.1,
            radii: RollingRadii::Conical { conicity: 0.0 },
            ..WheelsetKinematics::default()
        };
        let c = creepage_straight_track(&k).unwrap();
        // xi_L = -l0 psi'/V = -0.75 * 0.1 / 20
        assert!((c.left.longitudinal + 0.75 * 0.1 / 20.0).abs() < 1e-16);
        assert_eq!(c.right.longitudinal, -c.left.longitudinal);
        // spin psi'/V on both wheels when gamma = 0
        assert!((c.left.spin - 0.005).abs() < 1e-16 && (c.right.spin - 0.005).abs() < 1e-16);
    }

    #[test]
    fn nan_speed_is_rejected_naming_speed() {
        let k = WheelsetKinematics {
            speed: f64::NAN,
            ..WheelsetKinematics::default()
        };
        assert_eq!(
            creepage_straight_track(&k).unwrap_err().field(),
            "kinematics.straight_track.speed"
        );
    }

    #[test]
    fn curve_errors_name_the_nested_field() {
        let mut k = CurveKinematics {
            wheelset: WheelsetKinematics::default(),
            curve_radius: 5.0,
        };
        assert_eq!(
            creepage_in_curve(&k).unwrap_err().field(),
            "kinematics.curve.curve_radius"
        );
        k.curve_radius = 300.0;
        k.wheelset.radii = RollingRadii::Conical { conicity: 2.0 };
        assert_eq!(
            creepage_in_curve(&k).unwrap_err().field(),
            "kinematics.curve.wheelset.radii.conical.conicity"
        );
    }

    #[test]
    fn huge_creepage_from_wheel_speeds_is_an_error_not_a_value() {
        let k = WheelSpeedKinematics {
            speed: 1.0,
            angular_speed: LeftRight::both(2000.0),
            rolling_radius: LeftRight::both(0.5),
            half_contact_distance: 0.75,
            lateral_velocity: 0.0,
            yaw_angle: 0.0,
            yaw_rate: 0.0,
            contact_angle: LeftRight::both(0.0),
        };
        assert_eq!(
            creepage_from_wheel_speeds(&k).unwrap_err().field(),
            "kinematics.wheel_speeds.angular_speed.left"
        );
    }

    #[test]
    fn computed_creepage_errors_name_the_driving_input() {
        let k = WheelsetKinematics {
            speed: 0.1,
            lateral_velocity: 10.0,
            ..WheelsetKinematics::default()
        };
        let e = creepage_straight_track(&k).unwrap_err();
        assert_eq!(e.field(), "kinematics.straight_track.lateral_velocity");
        assert_eq!(e.value(), Some(10.0));
        assert!(e.allowed().unwrap().contains("-1 <= eta <= 1"), "{e}");
        let c = CurveKinematics {
            wheelset: WheelsetKinematics {
                roll_rate: 10.0,
                ..k
            },
            curve_radius: -300.0,
        };
        assert_eq!(
            creepage_in_curve(&c).unwrap_err().field(),
            "kinematics.curve.wheelset.lateral_velocity"
        );
        // The yaw rate dominates the longitudinal creepage at low speed.
        let k = WheelsetKinematics {
            speed: 0.1,
            yaw_rate: 1.0,
            ..WheelsetKinematics::default()
        };
        assert_eq!(
            creepage_straight_track(&k).unwrap_err().field(),
            "kinematics.straight_track.yaw_rate"
        );
    }

    #[test]
    fn kinematic_speeds_reach_the_case_speed_ceiling() {
        let k = WheelsetKinematics {
            speed: limits::SPEED.max,
            ..WheelsetKinematics::default()
        };
        assert!(creepage_straight_track(&k).is_ok());
        let k = WheelsetKinematics {
            speed: limits::SPEED.max * 1.01,
            ..k
        };
        assert_eq!(
            creepage_straight_track(&k).unwrap_err().field(),
            "kinematics.straight_track.speed"
        );
    }
}
