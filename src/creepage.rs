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

use crate::error::{check_closed, out_of_range, InputError};
use crate::limits;
use serde::{Deserialize, Serialize};

/// Allowed range of xi and eta in words.
pub const CREEPAGE_RANGE: &str = "-1 <= creepage <= 1";
/// Allowed range of the spin in words.
pub const SPIN_RANGE: &str = "-1000 rad/m <= spin <= 1000 rad/m";

/// The three creepages at the contact centre.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
/// [`InputError::OutOfRange`] naming `eta0` (|eta0| <= 1) or
/// `contact_angle`.
pub fn lateral_creepage_with_contact_angle(
    eta0: f64,
    gamma: f64,
    family: LateralFamily,
) -> Result<f64, InputError> {
    let eta0 = check_closed("eta0", eta0, -1.0, 1.0, CREEPAGE_RANGE)?;
    let gamma = check_contact_angle("contact_angle", gamma)?;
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
        LateralFamily::Cosine => eta0 * gamma.cos(), // seed 001 eq. 21
        LateralFamily::InverseCosine => eta0 / gamma.cos(), // seed 001 eq. 23
    }
}

/// Allowed range of a contact angle in words.
pub const CONTACT_ANGLE_RANGE: &str = "-1.4 rad <= contact angle <= 1.4 rad";

fn check_contact_angle(field: &'static str, g: f64) -> Result<f64, InputError> {
    check_closed(field, g, -1.4, 1.4, CONTACT_ANGLE_RANGE)
}

/// The motion of a wheelset on straight track (or relative to a curved
/// track's centreline, see [`CurveKinematics`]). Axes and signs: see the
/// module docs. Small yaw angles are assumed (first order in psi).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WheelsetKinematics {
    /// Running speed V [m/s], 0.1..=150 (default 20).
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
/// [`InputError::OutOfRange`] naming the input field (e.g. `speed`,
/// `radii.conicity`, `contact_angle.left`), or the output creepage
/// (`left.spin`, ...) when the motion gives a creepage outside the range of
/// [`Creepage::new`].
pub fn creepage_straight_track(
    input: &WheelsetKinematics,
) -> Result<WheelsetCreepages, InputError> {
    wheelset_creepages(input, 0.0)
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
/// As [`creepage_straight_track`], and `curve_radius` when |R| < 10 m,
/// |R| > 1e6 m or not finite.
pub fn creepage_in_curve(input: &CurveKinematics) -> Result<WheelsetCreepages, InputError> {
    let r = input.curve_radius;
    if !(r.is_finite() && (10.0..=1e6).contains(&r.abs())) {
        return Err(out_of_range(
            "curve_radius",
            r,
            "10 m <= |R| <= 1e6 m (> 0 curve to the left)",
        ));
    }
    wheelset_creepages(&input.wheelset, 1.0 / r).map_err(|e| {
        if e.field().starts_with("left.") || e.field().starts_with("right.") {
            e
        } else {
            e.within("wheelset")
        }
    })
}

struct Checked {
    v: f64,
    r0: f64,
    l0: f64,
    eta0: f64,
    yaw_rate: f64,
    dr: LeftRight,
    gamma: LeftRight,
}

fn check_wheelset(k: &WheelsetKinematics) -> Result<Checked, InputError> {
    let v = check_closed("speed", k.speed, 0.1, 150.0, "0.1 m/s <= V <= 150 m/s")?;
    let r0 = check_closed(
        "nominal_rolling_radius",
        k.nominal_rolling_radius,
        0.1,
        1.5,
        "0.1 m <= r0 <= 1.5 m",
    )?;
    let l0 = check_closed(
        "half_contact_distance",
        k.half_contact_distance,
        0.2,
        1.5,
        "0.2 m <= l0 <= 1.5 m",
    )?;
    let y = check_closed(
        "lateral_displacement",
        k.lateral_displacement,
        -0.1,
        0.1,
        "-0.1 m <= y <= 0.1 m",
    )?;
    let psi = check_closed(
        "yaw_angle",
        k.yaw_angle,
        -0.2,
        0.2,
        "-0.2 rad <= psi <= 0.2 rad",
    )?;
    let yd = check_closed(
        "lateral_velocity",
        k.lateral_velocity,
        -10.0,
        10.0,
        "-10 m/s <= y' <= 10 m/s",
    )?;
    let yaw_rate = check_closed(
        "yaw_rate",
        k.yaw_rate,
        -10.0,
        10.0,
        "-10 rad/s <= psi' <= 10 rad/s",
    )?;
    let roll_rate = check_closed(
        "roll_rate",
        k.roll_rate,
        -10.0,
        10.0,
        "-10 rad/s <= phi_w' <= 10 rad/s",
    )?;
    let (dr, cone_gamma) = match k.radii {
        RollingRadii::Conical { conicity } => {
            let lambda = check_closed("radii.conicity", conicity, 0.0, 1.0, "0 <= lambda <= 1")?;
            // seed 000 eq. 4.14: dr = +-lambda y
            (
                LeftRight {
                    left: lambda * y,
                    right: -lambda * y,
                },
                lambda.atan(),
            )
        }
        RollingRadii::Given(d) => {
            const R: &str = "-0.05 m <= dr <= 0.05 m";
            let left = check_closed("radii.given.left", d.left, -0.05, 0.05, R)?;
            let right = check_closed("radii.given.right", d.right, -0.05, 0.05, R)?;
            (LeftRight { left, right }, 0.0)
        }
    };
    let gamma = match k.contact_angle {
        Some(g) => LeftRight {
            left: check_contact_angle("contact_angle.left", g.left)?,
            right: check_contact_angle("contact_angle.right", g.right)?,
        },
        None => LeftRight::both(cone_gamma),
    };
    if let Some(c) = k.contact_c {
        const R: &str = "1e-6 m <= c <= 1 m";
        check_closed("contact_c.left", c.left, 1e-6, 1.0, R)?;
        check_closed("contact_c.right", c.right, 1e-6, 1.0, R)?;
    }
    Ok(Checked {
        v,
        r0,
        l0,
        // seed 000 eq. 4.17, seed 002 eq. 5; roll term: seed 001 eq. 15 in our axes
        eta0: (yd + r0 * roll_rate) / v - psi,
        yaw_rate,
        dr,
        gamma,
    })
}

/// The common kernel; `curvature` = 1/R [1/m] (0 on straight track).
fn wheelset_creepages(
    k: &WheelsetKinematics,
    curvature: f64,
) -> Result<WheelsetCreepages, InputError> {
    let s = check_wheelset(k)?;
    // Absolute yaw rate over V: psi'/V + 1/R (track frame turns at V/R).
    let yaw_per_m = s.yaw_rate / s.v + curvature;
    // Longitudinal (module docs; seed 000 eqs. 4.14, 4.17), curve term -+l0/R.
    let xi_l = -s.dr.left / s.r0 - s.l0 * yaw_per_m;
    let xi_r = -s.dr.right / s.r0 + s.l0 * yaw_per_m;
    // Lateral (seed 000 eqs. 4.15, 4.17; seed 001 eqs. 21/23 on request).
    let eta = |g: f64| match k.lateral_family {
        None => s.eta0,
        Some(f) => lateral_family_apply(s.eta0, g, f),
    };
    // Spin (seed 000 eq. 4.16; seed 003 eqs. 7-8 at t = 0).
    let phi_l = -s.gamma.left.sin() / s.r0 + s.gamma.left.cos() * yaw_per_m;
    let phi_r = s.gamma.right.sin() / s.r0 + s.gamma.right.cos() * yaw_per_m;
    finish(
        (xi_l, eta(s.gamma.left), phi_l),
        (xi_r, eta(s.gamma.right), phi_r),
        k.contact_c,
    )
}

fn finish(
    l: (f64, f64, f64),
    r: (f64, f64, f64),
    contact_c: Option<LeftRight>,
) -> Result<WheelsetCreepages, InputError> {
    let left = Creepage::new(l.0, l.1, l.2).map_err(|e| e.within("left"))?;
    let right = Creepage::new(r.0, r.1, r.2).map_err(|e| e.within("right"))?;
    Ok(WheelsetCreepages {
        left,
        right,
        dimensionless_spin: contact_c.map(|c| LeftRight {
            left: dimensionless_spin(left.spin, c.left),
            right: dimensionless_spin(right.spin, c.right),
        }),
    })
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
/// [`InputError::OutOfRange`] naming `axle_spacing` (0.5..=30 m),
/// `curve_radius` (10..=1e6 m, positive: the seed's geometry is unsigned),
/// `lateral_displacement` (|y| <= 0.1 m), or `alpha_s` when the asin
/// argument leaves -1..=1.
pub fn yaw_angle_range_in_curve(
    axle_spacing: f64,
    curve_radius: f64,
    lateral_displacement: f64,
) -> Result<(f64, f64), InputError> {
    let ap = check_closed(
        "axle_spacing",
        axle_spacing,
        0.5,
        30.0,
        "0.5 m <= a_p <= 30 m",
    )?;
    let r = check_closed(
        "curve_radius",
        curve_radius,
        10.0,
        1e6,
        "10 m <= R <= 1e6 m",
    )?;
    let y = check_closed(
        "lateral_displacement",
        lateral_displacement,
        -0.1,
        0.1,
        "-0.1 m <= y <= 0.1 m",
    )?;
    let alpha_c = (ap / (2.0 * r)).asin(); // seed 003 eq. 2
    let arg = (ap * ap + 2.0 * r * y - y * y) / (2.0 * r * ap); // seed 003 eq. 2
    if !(-1.0..=1.0).contains(&arg) {
        return Err(out_of_range(
            "alpha_s",
            arg,
            "-1 <= (a_p^2 + 2 R y - y^2) / (2 R a_p) <= 1",
        ));
    }
    Ok((alpha_c, arg.asin()))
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
    /// Forward speed v [m/s], 0.1..=150.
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
/// [`InputError::OutOfRange`] naming the input field, or `left.*` /
/// `right.*` when a creepage leaves the range of [`Creepage::new`].
pub fn creepage_in_curve_seed003(
    input: &Seed003CurveInput,
) -> Result<WheelsetCreepages, InputError> {
    let r = check_closed(
        "nominal_rolling_radius",
        input.nominal_rolling_radius,
        0.1,
        1.5,
        "0.1 m <= r <= 1.5 m",
    )?;
    let g = check_contact_angle("gamma", input.gamma)?;
    let yc = check_closed(
        "rolling_circle_shift",
        input.rolling_circle_shift,
        -0.1,
        0.1,
        "-0.1 m <= y_c <= 0.1 m",
    )?;
    let ec = check_closed(
        "half_contact_distance",
        input.half_contact_distance,
        0.2,
        1.5,
        "0.2 m <= e_c <= 1.5 m",
    )?;
    let v = check_closed("speed", input.speed, 0.1, 150.0, "0.1 m/s <= v <= 150 m/s")?;
    let t = check_closed("time", input.time, 0.0, 1e4, "0 s <= t <= 1e4 s")?;
    let a_s = check_closed(
        "yaw_angle",
        input.yaw_angle,
        -0.2,
        0.2,
        "-0.2 rad <= alpha_s <= 0.2 rad",
    )?;
    let a_v = check_closed(
        "yaw_rate",
        input.yaw_rate,
        -10.0,
        10.0,
        "-10 rad/s <= alpha_v <= 10 rad/s",
    )?;
    let ycv = check_closed(
        "lateral_velocity",
        input.lateral_velocity,
        -10.0,
        10.0,
        "-10 m/s <= y_cv <= 10 m/s",
    )?;
    let th = v * t / r;
    let (s, c) = th.sin_cos();
    // seed 003 eq. 3 (left) and eq. 4 (right)
    let xi_l = (1.0 - (r + g * yc) / r) * a_s.cos() + ((yc + ec) * c - (r + g * yc) * s) * a_v / v;
    let xi_r = (1.0 - (r - g * yc) / r) * a_s.cos() + ((yc - ec) * c - (r - g * yc) * s) * a_v / v;
    // seed 003 eqs. 5-6, reconstructable part only (see docs)
    let eta0 = -a_s.sin() + a_s.cos() * ycv / v;
    let eta_l = eta0 * (th + g).cos();
    let eta_r = eta0 * (th - g).cos();
    // seed 003 eq. 7 (left) and eq. 8 (right)
    let phi_l = -g.sin() / r + (g + th).cos() * a_v / v;
    let phi_r = g.sin() / r + (g - th).cos() * a_v / v;
    finish((xi_l, eta_l, phi_l), (xi_r, eta_r, phi_r), None)
}

/// Inputs for creepages from measured wheel angular speeds (seeds 002 and
/// 004: left and right wheel creepages from omega, r and V).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelSpeedKinematics {
    /// Vehicle (wheelset centre) speed V [m/s], 0.1..=150.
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
/// [`InputError::OutOfRange`] naming the input field, or `left.*` /
/// `right.*` for a creepage out of the range of [`Creepage::new`] (e.g. a
/// wheel spinning at many times the rolling speed).
pub fn creepage_from_wheel_speeds(
    input: &WheelSpeedKinematics,
) -> Result<WheelsetCreepages, InputError> {
    let v = check_closed("speed", input.speed, 0.1, 150.0, "0.1 m/s <= V <= 150 m/s")?;
    const W: &str = "0 rad/s <= omega <= 2000 rad/s";
    let wl = check_closed(
        "angular_speed.left",
        input.angular_speed.left,
        0.0,
        2000.0,
        W,
    )?;
    let wr = check_closed(
        "angular_speed.right",
        input.angular_speed.right,
        0.0,
        2000.0,
        W,
    )?;
    const RR: &str = "0.1 m <= r <= 1.5 m";
    let rl = check_closed(
        "rolling_radius.left",
        input.rolling_radius.left,
        0.1,
        1.5,
        RR,
    )?;
    let rr = check_closed(
        "rolling_radius.right",
        input.rolling_radius.right,
        0.1,
        1.5,
        RR,
    )?;
    let l0 = check_closed(
        "half_contact_distance",
        input.half_contact_distance,
        0.2,
        1.5,
        "0.2 m <= l0 <= 1.5 m",
    )?;
    let yd = check_closed(
        "lateral_velocity",
        input.lateral_velocity,
        -10.0,
        10.0,
        "-10 m/s <= y' <= 10 m/s",
    )?;
    let psi = check_closed(
        "yaw_angle",
        input.yaw_angle,
        -1.0,
        1.0,
        "-1 rad <= psi <= 1 rad",
    )?;
    let pd = check_closed(
        "yaw_rate",
        input.yaw_rate,
        -10.0,
        10.0,
        "-10 rad/s <= psi' <= 10 rad/s",
    )?;
    let gl = check_contact_angle("contact_angle.left", input.contact_angle.left)?;
    let gr = check_contact_angle("contact_angle.right", input.contact_angle.right)?;
    // Longitudinal: xi = (V -+ l0 psi' - omega r) / V (our sign; = -seed 002 eqs. 4/10).
    let xi_l = (v - l0 * pd - wl * rl) / v;
    let xi_r = (v + l0 * pd - wr * rr) / v;
    let eta = yd / v - psi; // seed 002 eqs. 5/11
                            // Spin: (omega_wheel . n) / V (module docs).
    let phi_l = (-wl * gl.sin() + pd * gl.cos()) / v;
    let phi_r = (wr * gr.sin() + pd * gr.cos()) / v;
    finish((xi_l, eta, phi_l), (xi_r, eta, phi_r), None)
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
/// [`InputError::OutOfRange`] naming `spin_length`.
pub fn total_creepage(
    w: &WheelsetCreepages,
    spin_length: f64,
) -> Result<TotalCreepage, InputError> {
    let l = check_closed("spin_length", spin_length, 0.0, 1.0, "0 m <= L <= 1 m")?;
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
        assert_eq!(creepage_straight_track(&k).unwrap_err().field(), "speed");
    }

    #[test]
    fn curve_errors_name_the_nested_field() {
        let mut k = CurveKinematics {
            wheelset: WheelsetKinematics::default(),
            curve_radius: 5.0,
        };
        assert_eq!(creepage_in_curve(&k).unwrap_err().field(), "curve_radius");
        k.curve_radius = 300.0;
        k.wheelset.radii = RollingRadii::Conical { conicity: 2.0 };
        assert_eq!(
            creepage_in_curve(&k).unwrap_err().field(),
            "wheelset.radii.conicity"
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
            "left.creepage.longitudinal"
        );
    }
}
