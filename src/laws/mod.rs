//! Creep-force saturation laws: closed-form curves that bend Kalker's linear
//! theory over to the Coulomb limit mu N, one file per law, one entry point
//! ([`creep_force_law`]).
//!
//! ## Conventions shared by every law
//!
//! - Forces act on the wheel with Kalker's linear-theory signs (crate docs):
//!   in the linear limit `Fx = -G c^2 c11 xi` and
//!   `Fy = -G c^2 c22 eta - G c^3 c23 phi` (the spin term only for the laws
//!   that model spin). So Fx has the sign of -xi, and Fy the sign of
//!   -(c22 eta + c c23 phi).
//! - Every law has Kalker's linear theory as its slope at zero creepage
//!   (Polach 2005: reduced by (kA + kS)/2, as its paper defines), so all
//!   curves overlay the linear theory near the origin.
//! - The **reduced creepage** `u` is the no-slip force of Kalker's linear
//!   theory divided by mu N, Handbook eq. 4.23 (seed 000, "no-slip reduced
//!   friction forces"): `u_x = G c^2 c11 xi / (mu N)`,
//!   `u_y = G c^2 c22 eta / (mu N)`, `u = sqrt(u_x^2 + u_y^2)`. The
//!   heuristic laws give the force magnitude `F = mu N g(u)` with
//!   `g(0) = 0`, `g'(0) = 1`, `g -> 1`, and split it **in proportion to
//!   the reduced creepages**: `Fx = -F u_x / u`, `Fy = -F u_y / u`
//!   (which, times mu N, are the linear forces: the force points along the
//!   linear-theory force).
//! - `|(Fx, Fy)| <= mu N` for every law (Polach 2005: `<= mu(w) N <= mu0 N`).
//!
//! | law | file | spin | combined creepage |
//! |---|---|---|---|
//! | Vermeulen & Johnson 1964 | [`vermeulen_johnson`] | neglected | resultant of reduced creepages |
//! | Kalker's empirical (Handbook 4.25) | [`kalker_empirical`] | - | **not implemented** (source unverifiable) |
//! | Shen, Hedrick & Elkins 1983 | [`shen_hedrick_elkins`] | in Fy (linear c23 term) | resultant of linear forces |
//! | exponential (Ohyama, CHOPAYA) | [`exponential`] | neglected | resultant of reduced creepages |
//! | tanh | [`tanh`] | neglected | resultant of reduced creepages |
//! | arctan | [`arctan`] | neglected | resultant of reduced creepages |
//! | Polach 1999/2000 | [`polach`] | Polach's F_yS | Polach: split by xi/s, eta/s |
//! | Polach 2005 | [`polach`] | Polach's F_yS | as Polach 2000, falling friction |
//!
//! ```
//! use railcontact::contact::Contact;
//! use railcontact::creepage::Creepage;
//! use railcontact::hertz::ContactEllipse;
//! use railcontact::laws::{creep_force_law, Law, LawParams};
//! use railcontact::material::Material;
//!
//! let m = Material::from_shear(8.2e10, 0.25).unwrap();
//! let contact = Contact::new(m, ContactEllipse::new(0.006, 0.006).unwrap(), 1e5, 0.3).unwrap();
//! let creepage = Creepage::new(1e-3, 0.0, 0.0).unwrap();
//! let f = creep_force_law(Law::VermeulenJohnson, &contact, &creepage, 30.0, &LawParams::default())
//!     .unwrap();
//! // Linear force 12 162 N is u = 0.4054 mu N; u - u^2/3 + u^3/27 = 0.35309, braking.
//! assert!((f.fx / 3e4 + 0.353_090_6).abs() < 1e-7);
//! assert_eq!(f.fy, 0.0);
//! ```

pub mod arctan;
pub mod exponential;
pub mod kalker_empirical;
pub mod polach;
pub mod shen_hedrick_elkins;
pub mod tanh;
pub mod vermeulen_johnson;

pub use polach::Polach2005Params;

use crate::contact::Contact;
use crate::creepage::Creepage;
use crate::error::InputError;
use crate::fmath::Libm;
use crate::model::law_model;
use serde::{Deserialize, Serialize};

/// Kalker's linear-theory forces without and with spin,
/// `(Fx, Fy_creep, Fy_spin)` \[N\]: `-G c^2 c11 xi`, `-G c^2 c22 eta`,
/// `-G c^3 c23 phi` (seed 000 eq. 4.12 with Kalker's signs).
pub(crate) fn linear_parts(contact: &Contact, creepage: &Creepage) -> (f64, f64, f64) {
    let k = contact.stiffness();
    (
        -k.k11 * creepage.longitudinal,
        -k.k22 * creepage.lateral,
        -k.k23 * creepage.spin,
    )
}

/// The saturation laws. The JSON key of each is [`Law::name`]
/// (serde `snake_case`), e.g. `"vermeulen_johnson"`, `"polach2005"`.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// Vermeulen & Johnson 1964, cubic in the reduced creepage, spin
    /// neglected ([`vermeulen_johnson`]).
    VermeulenJohnson,
    /// Kalker's empirical proposition (Handbook eq. 4.25). **Not
    /// implemented**: its only available copy is OCR-garbled and the
    /// original could not be found; [`creep_force_law`] returns an error
    /// ([`kalker_empirical`]).
    KalkerEmpirical,
    /// Shen, Hedrick & Elkins 1983: linear forces with spin, saturated by
    /// the Johnson-Vermeulen cubic ([`shen_hedrick_elkins`]).
    ShenHedrickElkins,
    /// Exponential saturation 1 - exp(-u) (Ohyama; CHOPAYA), Handbook
    /// eq. 4.26 ([`exponential`]).
    Exponential,
    /// Hyperbolic tangent tanh(u) ([`tanh`]).
    Tanh,
    /// Arctangent (2/pi) arctan(pi u / 2) ([`arctan`]).
    Arctan,
    /// Polach 1999/2000 with spin ([`polach`]).
    Polach2000,
    /// Polach 2005: kA, kS and slip-velocity dependent friction
    /// ([`polach`]).
    Polach2005,
}

/// Every law [`creep_force_law`] evaluates, in display order (seven: Kalker's
/// empirical proposition is left out, see [`Law::KalkerEmpirical`]).
pub const ALL_LAWS: [Law; 7] = [
    Law::VermeulenJohnson,
    Law::ShenHedrickElkins,
    Law::Exponential,
    Law::Tanh,
    Law::Arctan,
    Law::Polach2000,
    Law::Polach2005,
];

impl Law {
    /// The snake_case key used in JSON (equal to the serde name).
    pub fn name(&self) -> &'static str {
        match self {
            Law::VermeulenJohnson => "vermeulen_johnson",
            Law::KalkerEmpirical => "kalker_empirical",
            Law::ShenHedrickElkins => "shen_hedrick_elkins",
            Law::Exponential => "exponential",
            Law::Tanh => "tanh",
            Law::Arctan => "arctan",
            Law::Polach2000 => "polach2000",
            Law::Polach2005 => "polach2005",
        }
    }

    /// A human label for legends and tables (from [`crate::model`]).
    pub fn label(&self) -> &'static str {
        law_model(*self).map_or("Kalker empirical (not available)", |m| m.label)
    }

    /// The source the implementation follows (from [`crate::model`]).
    pub fn source(&self) -> &'static str {
        law_model(*self).map_or(
            "Handbook of Railway Vehicle Dynamics (2006) eq 4.25 (OCR-garbled; not implemented)",
            |m| m.source,
        )
    }

    /// Whether [`creep_force_law`] evaluates this law (all but
    /// [`Law::KalkerEmpirical`]).
    pub fn is_implemented(&self) -> bool {
        !matches!(self, Law::KalkerEmpirical)
    }
}

/// Saturated creep forces on the wheel \[N\], Kalker's signs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LawForces {
    /// Longitudinal force Fx \[N\].
    pub fx: f64,
    /// Lateral force Fy \[N\].
    pub fy: f64,
}

impl LawForces {
    /// The resultant |(Fx, Fy)| \[N\].
    pub fn magnitude(&self) -> f64 {
        self.fx.hypot_libm(self.fy)
    }
}

/// Constants of the laws that have any (default: Polach 2005 dry set).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LawParams {
    /// Polach 2005 parameters (default [`Polach2005Params::DRY`]).
    #[serde(default)]
    pub polach2005: Polach2005Params,
}

impl LawParams {
    /// Checks every parameter set.
    ///
    /// # Errors
    /// As [`Polach2005Params::validate`].
    pub fn validate(&self) -> Result<(), InputError> {
        self.polach2005.validate()
    }
}

/// Saturated creep forces of `law` on `contact` at `creepage`, with
/// Kalker's signs; `speed` \[m/s\] is the rolling speed (only Polach 2005
/// uses it, for its slip velocity), `params` the laws' constants (assumed
/// checked, [`LawParams::validate`]).
///
/// ```
/// use railcontact::contact::Contact;
/// use railcontact::creepage::Creepage;
/// use railcontact::hertz::ContactEllipse;
/// use railcontact::laws::{creep_force_law, Law, LawParams};
/// use railcontact::material::Material;
/// let m = Material::from_shear(8.2e10, 0.25).unwrap();
/// let c = Contact::new(m, ContactEllipse::new(0.006, 0.006).unwrap(), 1e5, 0.3).unwrap();
/// let f = creep_force_law(Law::Tanh, &c, &Creepage::new(1.0, 0.0, 0.0).unwrap(), 20.0,
///     &LawParams::default()).unwrap();
/// assert!((f.fx + 0.3 * 1e5).abs() < 1e-6); // full sliding: mu N
/// ```
///
/// # Errors
/// [`InputError::Invalid`] with field `law` for [`Law::KalkerEmpirical`],
/// which is not implemented. Every other law is infallible and finite for
/// finite creepages.
pub fn creep_force_law(
    law: Law,
    contact: &Contact,
    creepage: &Creepage,
    speed: f64,
    params: &LawParams,
) -> Result<LawForces, InputError> {
    let spin_free = |g: fn(f64) -> f64| saturate_without_spin(contact, creepage, g);
    Ok(match law {
        Law::VermeulenJohnson => spin_free(vermeulen_johnson::saturation),
        Law::KalkerEmpirical => return Err(kalker_empirical::not_available()),
        Law::ShenHedrickElkins => {
            shen_hedrick_elkins::creep_force_shen_hedrick_elkins(contact, creepage)
        }
        Law::Exponential => spin_free(exponential::saturation),
        Law::Tanh => spin_free(tanh::saturation),
        Law::Arctan => spin_free(arctan::saturation),
        Law::Polach2000 => polach::creep_force_polach2000(contact, creepage),
        Law::Polach2005 => {
            polach::creep_force_polach2005(contact, creepage, speed, &params.polach2005)
        }
    })
}

/// Saturates a linear-theory force vector `(lx, ly)` \[N\]: the magnitude
/// becomes `mu N g(|l| / (mu N))`, the direction stays. `g` must satisfy
/// `g(0) = 0`, `g'(0) = 1`, `0 <= g <= 1`, `g(inf) = 1`.
///
/// Stays finite for every finite input: a zero vector gives zero forces
/// and an overflowing reduced creepage gives `g(inf) = 1`.
pub(crate) fn saturate_along(lx: f64, ly: f64, mu_n: f64, g: fn(f64) -> f64) -> LawForces {
    let l = lx.hypot_libm(ly);
    if l == 0.0 || mu_n == 0.0 {
        return LawForces::default();
    }
    let f = mu_n * g(l / mu_n);
    // Direction cosines first, so that neither product under- nor overflows.
    LawForces {
        fx: f * (lx / l),
        fy: f * (ly / l),
    }
}

/// The spin-free laws: saturate the reduced creepages of Handbook eq. 4.23
/// with `g` (the resultant of the reduced creepages, split in proportion).
pub(crate) fn saturate_without_spin(
    contact: &Contact,
    creepage: &Creepage,
    g: fn(f64) -> f64,
) -> LawForces {
    let (lx, ly, _) = linear_parts(contact, creepage);
    saturate_along(lx, ly, contact.mu_n(), g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::ContactEllipse;
    use crate::material::Material;

    fn contact() -> Contact {
        let m = Material::from_shear(8.2e10, 0.25).unwrap();
        Contact::new(m, ContactEllipse::new(0.006, 0.004).unwrap(), 8e4, 0.35).unwrap()
    }

    #[test]
    fn names_are_the_serde_keys() {
        for law in ALL_LAWS.iter().chain([Law::KalkerEmpirical].iter()) {
            let json = serde_json::to_string(law).unwrap();
            assert_eq!(json, format!("\"{}\"", law.name()));
            let back: Law = serde_json::from_str(&json).unwrap();
            assert_eq!(back, *law);
            assert!(!law.label().is_empty() && !law.source().is_empty());
        }
    }

    #[test]
    fn kalker_empirical_is_a_typed_error_not_a_guess() {
        let w = Creepage::new(2e-3, -1e-3, 0.5).unwrap();
        let p = LawParams::default();
        let e = creep_force_law(Law::KalkerEmpirical, &contact(), &w, 20.0, &p).unwrap_err();
        assert_eq!(e.field(), "law");
        assert!(!Law::KalkerEmpirical.is_implemented());
        assert!(ALL_LAWS.iter().all(|l| l.is_implemented()));
    }

    #[test]
    fn saturate_along_zero_vector_and_overflow_stay_finite() {
        let g = |u: f64| u.tanh_libm();
        assert_eq!(saturate_along(0.0, 0.0, 1.0, g), LawForces::default());
        let f = saturate_along(1e300, 1e300, 1e-300, g);
        assert!(f.fx.is_finite() && f.fy.is_finite());
        assert!((f.magnitude() - 1e-300).abs() <= 1e-312);
    }

    #[test]
    fn params_deserialize_with_defaults() {
        let p: LawParams = serde_json::from_str("{}").unwrap();
        assert_eq!(p.polach2005, Polach2005Params::DRY);
        assert!(serde_json::from_str::<LawParams>("{\"x\":1}").is_err());
        let bad = LawParams {
            polach2005: Polach2005Params {
                k_s: 0.9,
                k_a: 0.5,
                ..Polach2005Params::DRY
            },
        };
        assert_eq!(bad.validate().unwrap_err().field(), "laws.polach2005.k_s");
    }
}
