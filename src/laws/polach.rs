//! Polach's creep-force method: the 1999/2000 form with spin, and the 2005
//! extension for large creepage (reduction factors kA, kS and friction
//! falling with the slip velocity).
//!
//! ## Sources
//! - O. Polach, "A fast wheel-rail forces calculation computer code",
//!   Vehicle System Dynamics Suppl. 33 (1999) 728-739 (the method usually
//!   cited as "Polach 2000"), cited by seed 002.
//! - O. Polach, "Creep forces in simulations of traction vehicles running on
//!   adhesion limit", Wear 258 (2005) 992-1000, cited by seed 004.
//!
//! Neither paper's full text was reachable with the project's search tools
//! (only the title page and abstract of the 2005 paper): the formulas below
//! are the published method as reproduced in the literature that cites it,
//! checked here against its own limits (slope = Kalker's linear theory,
//! limit mu Q, Polach 2005 -> Polach 2000 when kA = kS = A = 1).
//!
//! ## Polach 2000 (creep part)
//! ```text
//! F = (2 Q mu / pi) (eps / (1 + eps^2) + arctan eps)
//! eps = (2/3) (C pi a^2 b / (Q mu)) s,   C = (3/8) (G / a) c_jj,  i.e.
//! eps = (1/4) (G pi a b c_jj / (Q mu)) s,
//! s = sqrt(xi^2 + eta^2),   c_jj = sqrt((c11 xi / s)^2 + (c22 eta / s)^2)
//! Fx = -F xi / s,   Fy = -F eta / s            (Kalker's signs)
//! ```
//! C is the contact shear stiffness \[N/m^3\]; `C = 3 G c_jj / (8 a)` makes
//! the slope at zero creepage `dF/ds = (8/3) C a^2 b = G a b c_jj`, Kalker's
//! linear theory along each axis. The split by `xi / s`, `eta / s` is
//! Polach's: for combined creepage the force points along the creepage,
//! not along Kalker's linear force (they differ when c11 != c22).
//!
//! ## Polach 2000 (spin part)
//! ```text
//! F_yS = -(9/16) a Q mu K_M [1 + 6.3 (1 - exp(-a/b))] phi / s_C
//! K_M  = |eps_M| (delta^3/3 - delta^2/2 + 1/6) - (1/3) sqrt((1 - delta^2)^3)
//! delta = (eps_M^2 - 1) / (eps_M^2 + 1)
//! eps_M = (8/3) (G b sqrt(ab) / (Q mu)) c23 s_C / (1 + 6.3 (1 - exp(-a/b)))
//! s_C = sqrt(xi^2 + s_yC^2),  s_yC = eta + phi a if |eta + phi a| > |eta|, else eta
//! ```
//! Written out, `K_M = -(2/3) |eps_M| / (1 + eps_M^2)^2` exactly (expand
//! delta; [`spin_factor_km`] keeps the published form, the test
//! `km_closed_form_matches_published_form` shows they agree), so in
//! Kalker's signs the spin force is
//! `Fy_spin = -G c^3 c23 phi / (1 + eps_M^2)^2`: the linear-theory spin term
//! times a saturation factor, with no division by s_C (finite at s_C = 0).
//! It is added to the lateral creep force.
//!
//! ## Polach 2005
//! ```text
//! F = (2 Q mu / pi) (kA eps / (1 + (kA eps)^2) + arctan(kS eps)),  kS <= kA <= 1
//! mu = mu0 [(1 - A) exp(-B w) + A],   A = mu_inf / mu0,   w = V s [m/s]
//! ```
//! The denominator is `1 + (kA eps)^2`: the adhesion term is Polach 2000's
//! `x / (1 + x^2)` at `x = kA eps` (ports that write `1 + kA eps^2` are
//! wrong, REFERENCES.md). The slope at zero is reduced by
//! `k = (kA + kS) / 2` (Polach 2005's definition of the initial-slope
//! reduction). The spin force is Polach 2000's with mu = mu(w) and no kA, kS
//! reduction (an assumption: the 2005 paper's treatment of spin could not
//! be checked). With kA = kS = 1 and A = 1 the law is Polach 2000 exactly.
//!
//! ## Guard not in the papers
//! Polach's spin force is added to an already saturated creep force, so the
//! resultant can exceed mu Q (a random sweep found up to 1.8 mu Q with
//! lateral creepage and spin of the same sense on a long ellipse). The
//! project's contract is |(Fx, Fy)| <= mu N for every law, so a resultant
//! above mu Q is scaled back onto the circle mu Q, direction kept. Below the
//! limit the published formulas are returned unchanged.
//!
//! ```
//! use railcontact::laws::polach::{polach_saturation, Polach2005Params};
//! // At eps = 1: (2/pi)(1/2 + pi/4) = 1/pi + 1/2
//! assert!((polach_saturation(1.0) - (1.0 / std::f64::consts::PI + 0.5)).abs() < 1e-15);
//! assert_eq!(Polach2005Params::default(), Polach2005Params::DRY);
//! ```

use super::LawForces;
use crate::contact::Contact;
use crate::creepage::Creepage;
use crate::error::InputError;
use crate::fmath::Libm;
use crate::limits;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_2_PI, FRAC_PI_4};

/// Polach 2005 parameters (Polach, Wear 258 (2005) 992-1000).
///
/// Ranges: `0 < k_s <= k_a <= 1` (Polach: kS <= kA <= 1, which also keeps
/// F <= mu Q), `0 < a_ratio <= 1`, `0 <= b <= 100` s/m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Polach2005Params {
    /// Reduction factor in the area of adhesion kA [-], 0 < kA <= 1.
    pub k_a: f64,
    /// Reduction factor in the area of slip kS [-], 0 < kS <= kA.
    pub k_s: f64,
    /// Ratio of the limit friction at infinite slip velocity to mu0,
    /// A = mu_inf / mu0 [-], 0 < A <= 1.
    pub a_ratio: f64,
    /// Coefficient of the exponential friction decrease B \[s/m\], 0..100.
    pub b: f64,
}

impl Polach2005Params {
    /// Dry rail: kA = 1.00, kS = 0.40, A = 0.40, B = 0.60 s/m, for
    /// mu0 = [`Polach2005Params::DRY_FRICTION`] = 0.55. The set that
    /// circulates as Polach 2005's recommended "dry" parameters; the paper's
    /// table could not be read directly (see the module docs). Consistent
    /// with the Open Rails simulator's interpolation of Polach's sets, whose
    /// straight lines in mu0 pass exactly through this set at mu0 = 0.55.
    pub const DRY: Polach2005Params = Polach2005Params {
        k_a: 1.0,
        k_s: 0.4,
        a_ratio: 0.4,
        b: 0.6,
    };
    /// mu0 that goes with [`Polach2005Params::DRY`].
    pub const DRY_FRICTION: f64 = 0.55;
    /// Wet rail: kA = 0.30, kS = 0.10, A = 0.40, B = 0.20 s/m, for
    /// mu0 = [`Polach2005Params::WET_FRICTION`] = 0.30 (same provenance and
    /// caveat as [`Polach2005Params::DRY`]).
    pub const WET: Polach2005Params = Polach2005Params {
        k_a: 0.3,
        k_s: 0.1,
        a_ratio: 0.4,
        b: 0.2,
    };
    /// mu0 that goes with [`Polach2005Params::WET`].
    pub const WET_FRICTION: f64 = 0.30;
    /// No reduction and constant friction: Polach 2005 becomes Polach 2000.
    pub const NONE: Polach2005Params = Polach2005Params {
        k_a: 1.0,
        k_s: 1.0,
        a_ratio: 1.0,
        b: 0.0,
    };

    /// Checks the ranges given in the type docs.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `laws.polach2005.k_a`,
    /// `laws.polach2005.k_s` (also when kS > kA), `laws.polach2005.a_ratio`
    /// or `laws.polach2005.b` ([`limits`]).
    pub fn validate(&self) -> Result<(), InputError> {
        limits::POLACH_K_A.check(self.k_a)?;
        limits::POLACH_K_S.check(self.k_s)?;
        if self.k_s > self.k_a {
            return Err(InputError::OutOfRange {
                field: limits::POLACH_K_S.field.into(),
                value: self.k_s,
                allowed: format!("{}, and kS <= kA", limits::POLACH_K_S.allowed()).into(),
            });
        }
        limits::POLACH_A_RATIO.check(self.a_ratio)?;
        limits::POLACH_B.check(self.b)?;
        Ok(())
    }

    /// Friction at slip velocity `w` \[m/s\]: mu0 [(1 - A) exp(-B w) + A]
    /// (Polach 2005). Equals mu0 at w = 0 and tends to A mu0.
    pub fn friction(&self, mu0: f64, w: f64) -> f64 {
        mu0 * ((1.0 - self.a_ratio) * (-self.b * w).exp_libm() + self.a_ratio)
    }
}

impl Default for Polach2005Params {
    fn default() -> Self {
        Polach2005Params::DRY
    }
}

/// `x / (1 + x^2)` without overflow for huge x (NaN-free for x >= 0,
/// including infinity).
fn x_over_one_plus_x2(x: f64) -> f64 {
    if x <= 1.0 {
        x / (1.0 + x * x)
    } else {
        1.0 / (x + 1.0 / x)
    }
}

/// Polach 2000's saturation F / (mu Q) = (2/pi) (eps / (1 + eps^2) +
/// arctan eps) for the stress gradient `eps >= 0`. Rises monotonically from
/// 0 (slope 4/pi) to 1.
pub fn polach_saturation(eps: f64) -> f64 {
    FRAC_2_PI * (x_over_one_plus_x2(eps) + eps.atan_libm())
}

/// Polach 2005's saturation
/// `F / (mu Q) = (2/pi) (kA eps / (1 + (kA eps)^2) + arctan(kS eps))` for
/// `eps >= 0` and `0 < kS <= kA <= 1`; at most 1, tends to 1.
pub fn polach2005_saturation(eps: f64, k_a: f64, k_s: f64) -> f64 {
    FRAC_2_PI * (x_over_one_plus_x2(k_a * eps) + (k_s * eps).atan_libm())
}

/// Polach's spin coefficient K_M(eps_M) in its published form (Polach 1999):
/// `|eps| (delta^3/3 - delta^2/2 + 1/6) - (1/3) sqrt((1 - delta^2)^3)`,
/// `delta = (eps^2 - 1) / (eps^2 + 1)`. Equal to
/// `-(2/3) |eps| / (1 + eps^2)^2`; minimum `-sqrt(3)/8` at
/// `eps = 1/sqrt(3)`. For reference and tests; the law uses the closed form.
pub fn spin_factor_km(eps_m: f64) -> f64 {
    let e = eps_m.abs();
    let d = (e * e - 1.0) / (e * e + 1.0);
    e * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - (1.0 - d * d).max(0.0).powf_libm(1.5) / 3.0
}

/// Polach 2000 creep forces \[N\] with spin, Kalker's signs.
pub fn creep_force_polach2000(contact: &Contact, creepage: &Creepage) -> LawForces {
    polach_core(contact, creepage, contact.friction(), 1.0, 1.0)
}

/// Polach 2005 creep forces \[N\] with spin, Kalker's signs; the contact's
/// friction is mu0, and `speed` \[m/s\] the rolling speed V that makes the
/// slip velocity w = V sqrt(xi^2 + eta^2). `params` are assumed checked
/// ([`Polach2005Params::validate`]).
pub fn creep_force_polach2005(
    contact: &Contact,
    creepage: &Creepage,
    speed: f64,
    params: &Polach2005Params,
) -> LawForces {
    let s = creepage.longitudinal.hypot_libm(creepage.lateral);
    let w = speed * s; // slip velocity [m/s], Polach 2005
    polach_core(
        contact,
        creepage,
        params.friction(contact.friction(), w),
        params.k_a,
        params.k_s,
    )
}

/// Polach's creep and spin parts for friction `mu` and reduction factors
/// (kA = kS = 1 is Polach 2000), with the mu Q guard.
fn polach_core(contact: &Contact, creepage: &Creepage, mu: f64, k_a: f64, k_s: f64) -> LawForces {
    let g = contact.shear_modulus();
    let (a, b) = (contact.a(), contact.b());
    let c = contact.c();
    let k = contact.kalker();
    let xi = creepage.longitudinal;
    let eta = creepage.lateral;
    let phi = creepage.spin;
    let mu_q = mu * contact.normal_load();
    if mu_q == 0.0 {
        return LawForces::default();
    }

    // Creep part: eps = (1/4) G pi a b c_jj s / (Q mu), c_jj s = |(c11 xi, c22 eta)|.
    let mut fx = 0.0;
    let mut fy = 0.0;
    let s = xi.hypot_libm(eta);
    if s > 0.0 {
        let eps = FRAC_PI_4 * (g * a * b) * (k.c11 * xi).hypot_libm(k.c22 * eta) / mu_q;
        let f = mu_q * polach2005_saturation(eps, k_a, k_s);
        fx = -f * (xi / s);
        fy = -f * (eta / s);
    }

    // Spin part (Polach 1999): -G c^3 c23 phi / (1 + eps_M^2)^2 in Kalker's signs.
    if phi != 0.0 && k.c23 > 0.0 {
        let shifted = eta + phi * a;
        let s_yc = if shifted.abs() > eta.abs() {
            shifted
        } else {
            eta
        };
        let s_c = xi.hypot_libm(s_yc);
        let shape = 1.0 + 6.3 * (1.0 - (-a / b).exp_libm());
        let eps_m = (8.0 / 3.0) * (g * b * c * k.c23) * s_c / (mu_q * shape);
        let t = 1.0 / (1.0 + eps_m * eps_m);
        fy -= contact.stiffness().k23 * phi * t * t;
    }

    // Guard (not in Polach's papers): keep the resultant within mu Q.
    let m = fx.hypot_libm(fy);
    if m > mu_q {
        fx = mu_q * (fx / m);
        fy = mu_q * (fy / m);
    }
    LawForces { fx, fy }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn km_closed_form_matches_published_form() {
        for i in 0..2000 {
            let e = 10f64.powf_libm(-4.0 + 8.0 * i as f64 / 2000.0);
            let closed = -(2.0 / 3.0) * e / (1.0 + e * e).powi(2);
            assert!(
                (spin_factor_km(e) - closed).abs() <= 1e-12 * (1.0 + closed.abs()),
                "eps_M = {e}"
            );
        }
        let e = 1.0 / 3f64.sqrt();
        assert!((spin_factor_km(e) + 3f64.sqrt() / 8.0).abs() < 1e-15);
    }

    #[test]
    fn saturations_are_bounded_and_nan_free() {
        for x in [0.0, 1e-300, 1.0, 1e10, 1e300, f64::INFINITY] {
            let p = polach_saturation(x);
            assert!(p.is_finite() && (0.0..=1.0).contains(&p), "eps = {x}");
            let q = polach2005_saturation(x, 0.3, 0.1);
            assert!(q.is_finite() && (0.0..=1.0).contains(&q), "eps = {x}");
        }
    }

    #[test]
    fn bad_polach2005_params_are_rejected() {
        let mut p = Polach2005Params::DRY;
        p.k_s = 1.0; // kS > kA is allowed by neither the paper nor the bound
        p.k_a = 0.5;
        assert_eq!(p.validate().unwrap_err().field(), "laws.polach2005.k_s");
        let mut p = Polach2005Params::DRY;
        p.a_ratio = 0.0;
        assert_eq!(p.validate().unwrap_err().field(), "laws.polach2005.a_ratio");
        let mut p = Polach2005Params::WET;
        p.b = f64::NAN;
        assert_eq!(p.validate().unwrap_err().field(), "laws.polach2005.b");
        assert!(Polach2005Params::NONE.validate().is_ok());
    }

    #[test]
    fn friction_falls_from_mu0_to_a_mu0() {
        let p = Polach2005Params::DRY;
        assert_eq!(p.friction(0.55, 0.0), 0.55);
        assert!((p.friction(0.55, 1e4) - 0.4 * 0.55).abs() < 1e-15);
    }
}
