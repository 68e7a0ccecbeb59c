//! The constant-coefficient creep-force model of seeds 002 and 004 (Soomro
//! 2014; Soomro, Kalwar, Chowdhary): linear creep forces with user-given
//! coefficients, cut off at the Coulomb limit mu N, with the adhesion/slip
//! test.
//!
//! Forces on the wheel, in Kalker's signs (crate convention), with the
//! coefficients of Garg & Dukkipati, *Dynamics of Railway Vehicle Systems*
//! (1984) (reference 5 of seed 002, reference 1 of seed 004):
//!
//! `Fx = -f11 xi`, `Fy = -f22 eta - f23 phi`, `Mz = f23 eta - f33 phi`.
//!
//! **Notation.** In this numbering f11 is longitudinal, f22 lateral, f23
//! the lateral/spin coupling and f33 spin, matching Kalker's c_ij:
//! f11 = G c^2 c11, f22 = G c^2 c22, f23 = G c^3 c23, f33 = G c^4 c33 with
//! c^2 = ab ([`ConstantCoefficients::from_kalker`]). Other texts (the
//! Cooperrider/Law numbering) call the *lateral* coefficient f11 and the
//! longitudinal one f33: check before mixing sources. Seeds 002/004 use
//! f11 longitudinal and f22 lateral as here, but call f23 the "spin moment"
//! coefficient and apply it directly as a moment, M = f23 lambda_psi
//! (seed 002 eqs. 9, 19): that is the role of f33 in the numbering above.
//!
//! **Signs.** Seed 002 writes F = +f lambda. Its longitudinal creepage
//! lambda_x = (r omega - v)/v (eq. 4) is -xi, so Fx = f11 lambda_x =
//! -f11 xi agrees with ours; its lateral creepage lambda_y = y'/v - psi
//! (eq. 5) is our eta, so its Fy = +f22 eta would push along the slip and
//! feed energy in. We use Kalker's signs throughout.
//!
//! **Coulomb limit.** If |(Fx, Fy)| > mu N, (Fx, Fy) and Mz are scaled by
//! mu N / |(Fx, Fy)| (seed 002 sec. III: f_t <= mu f_n), so |(Fx, Fy)| <=
//! mu N always; the adhesion demand |(Fx, Fy)|_linear / N against mu tells
//! whether the wheel is in adhesion. Scaling Mz by the same factor is a
//! choice (the seeds do not limit the moment).
//!
//! ```
//! use railcontact::constant_coefficient::{creep_force_constant_coefficient, ConstantCoefficients};
//! use railcontact::creepage::Creepage;
//! let k = ConstantCoefficients::seed004();
//! let r = creep_force_constant_coefficient(&k, &Creepage::new(1e-3, 0.0, 0.0).unwrap(), 1e5, 0.3).unwrap();
//! assert!((r.forces.fx + 6728.0).abs() < 1e-9); // -f11 xi, below mu N = 30 kN
//! assert!(r.in_adhesion && (r.adhesion_demand - 0.06728).abs() < 1e-12);
//! ```

use crate::contact::Contact;
use crate::creepage::{Creepage, LeftRight, WheelsetCreepages};
use crate::error::InputError;
use crate::fmath::Libm;
use crate::limits;
use crate::linear::CreepForces;
use serde::{Deserialize, Serialize};

/// Creep coefficients of the constant-coefficient model (Garg & Dukkipati
/// numbering, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstantCoefficients {
    /// Longitudinal f11 \[N\], 0..=1e10.
    pub f11: f64,
    /// Lateral f22 \[N\], 0..=1e10.
    pub f22: f64,
    /// Lateral/spin coupling f23 [N m], -1e9..=1e9.
    pub f23: f64,
    /// Spin f33 [N m^2], 0..=1e8.
    #[serde(default)]
    pub f33: f64,
}

impl ConstantCoefficients {
    /// Validated coefficients.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `constant_coefficient.f11`, `.f22`,
    /// `.f23` or `.f33`, the case's paths ([`limits::CONSTANT_F11`], ...).
    pub fn new(f11: f64, f22: f64, f23: f64, f33: f64) -> Result<Self, InputError> {
        Ok(ConstantCoefficients {
            f11: limits::CONSTANT_F11.check(f11)?,
            f22: limits::CONSTANT_F22.check(f22)?,
            f23: limits::CONSTANT_F23.check(f23)?,
            f33: limits::CONSTANT_F33.check(f33)?,
        })
    }

    /// Checks coefficients built field by field (e.g. deserialised).
    ///
    /// # Errors
    /// As [`ConstantCoefficients::new`].
    pub fn validated(self) -> Result<Self, InputError> {
        ConstantCoefficients::new(self.f11, self.f22, self.f23, self.f33)
    }

    /// Seed 004's values (Conclusion): f11 = f22 = 6.728e6 N and the "spin
    /// creep coefficient" 1000 (printed "N/m^2"), here placed as f23 [N m];
    /// f33 = 0. To reproduce the seeds' own moment M = f23 lambda_psi, set
    /// f33 = 1000 and f23 = 0 instead (module docs).
    pub fn seed004() -> Self {
        ConstantCoefficients {
            f11: 6.728e6,
            f22: 6.728e6,
            f23: 1000.0,
            f33: 0.0,
        }
    }

    /// Kalker's linear-theory values of a contact: f11 = G c^2 c11,
    /// f22 = G c^2 c22, f23 = G c^3 c23, f33 = G c^4 c33 (seed 000
    /// eq. 4.12; Garg & Dukkipati's f_ij with c^2 = ab), so this model then
    /// equals [`crate::linear::creep_force_linear`] below the Coulomb limit.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] for a coefficient out of the range of
    /// [`ConstantCoefficients::new`] (an extreme contact).
    pub fn from_kalker(contact: &Contact) -> Result<Self, InputError> {
        let k = contact.stiffness();
        ConstantCoefficients::new(k.k11, k.k22, k.k23, k.k33)
    }
}

/// Forces of the constant-coefficient model at one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ConstantCoefficientForces {
    /// Forces on the wheel after the Coulomb limit [N, N, N m].
    pub forces: CreepForces,
    /// The linear forces before the limit [N, N, N m].
    pub unlimited: CreepForces,
    /// Adhesion demanded by the linear forces |(Fx, Fy)| / N [-].
    pub adhesion_demand: f64,
    /// Adhesion used |(Fx, Fy)| / N after the limit [-] (= min(demand, mu)).
    pub adhesion_used: f64,
    /// True when the demand does not exceed mu (no gross slip).
    pub in_adhesion: bool,
}

/// The constant-coefficient model at one wheel: linear forces from
/// `coefficients` and `creepage`, limited to mu N with the normal load
/// `normal_load` N \[N\] ([`limits::NORMAL_LOAD`]) and friction
/// coefficient `mu` ([`limits::FRICTION`]).
///
/// # Errors
/// [`InputError::OutOfRange`] naming `normal_load`, `friction`, a
/// coefficient (`constant_coefficient.f11`, ...) or a creepage
/// (`creepage.longitudinal`, ...).
pub fn creep_force_constant_coefficient(
    coefficients: &ConstantCoefficients,
    creepage: &Creepage,
    normal_load: f64,
    mu: f64,
) -> Result<ConstantCoefficientForces, InputError> {
    let k = coefficients.validated()?;
    let c = creepage.validated()?;
    let n = limits::NORMAL_LOAD.check(normal_load)?;
    let mu = limits::FRICTION.check(mu)?;
    let (xi, eta, phi) = (c.longitudinal, c.lateral, c.spin);
    // Garg & Dukkipati's linear forces in Kalker's signs (module docs).
    let unlimited = CreepForces {
        fx: -k.f11 * xi,
        fy: -k.f22 * eta - k.f23 * phi,
        mz: k.f23 * eta - k.f33 * phi,
    };
    let magnitude = unlimited.fx.hypot_libm(unlimited.fy);
    let limit = mu * n;
    // Coulomb: |F| <= mu N (seed 002 sec. III).
    let (forces, in_adhesion) = if magnitude <= limit {
        (unlimited, true)
    } else {
        let s = limit / magnitude;
        (
            CreepForces {
                fx: unlimited.fx * s,
                fy: unlimited.fy * s,
                mz: unlimited.mz * s,
            },
            false,
        )
    };
    Ok(ConstantCoefficientForces {
        forces,
        unlimited,
        adhesion_demand: magnitude / n,
        adhesion_used: forces.fx.hypot_libm(forces.fy) / n,
        in_adhesion,
    })
}

/// The model at both wheels of a wheelset.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelsetConstantCoefficientForces {
    /// Left wheel.
    pub left: ConstantCoefficientForces,
    /// Right wheel.
    pub right: ConstantCoefficientForces,
}

/// [`creep_force_constant_coefficient`] on the left and right wheels, with
/// their own normal loads \[N\].
///
/// # Errors
/// As [`creep_force_constant_coefficient`], the field prefixed with `left.`
/// or `right.`.
pub fn creep_force_constant_coefficient_wheelset(
    coefficients: &ConstantCoefficients,
    creepages: &WheelsetCreepages,
    normal_load: LeftRight,
    mu: f64,
) -> Result<WheelsetConstantCoefficientForces, InputError> {
    Ok(WheelsetConstantCoefficientForces {
        left: creep_force_constant_coefficient(coefficients, &creepages.left, normal_load.left, mu)
            .map_err(|e| e.within("left"))?,
        right: creep_force_constant_coefficient(
            coefficients,
            &creepages.right,
            normal_load.right,
            mu,
        )
        .map_err(|e| e.within("right"))?,
    })
}

/// The normal load at which a tangential force F_t \[N\] sits exactly at the
/// Coulomb limit: N = |F_t| / mu (seed 002 sec. IV: f_n = f_t / mu, here as
/// a magnitude). `mu` in the range of [`limits::FRICTION`], |F_t| <= 1e9 N.
///
/// ```
/// // seed 002: mu = 0.15, f_t = -8.5622e5 N  ->  |f_n| = 5.7081e6 N
/// let n = railcontact::constant_coefficient::normal_load_at_adhesion_limit(-8.5622e5, 0.15).unwrap();
/// assert!((n - 5.708_133e6).abs() < 1.0);
/// ```
///
/// # Errors
/// [`InputError::OutOfRange`] naming `tangential_force` or `friction`.
pub fn normal_load_at_adhesion_limit(tangential_force: f64, mu: f64) -> Result<f64, InputError> {
    let ft = limits::TANGENTIAL_FORCE.check(tangential_force)?;
    let mu = limits::FRICTION.check(mu)?;
    Ok(ft.abs() / mu)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smallest_friction_caps_the_forces_at_mu_n() {
        let k = ConstantCoefficients::seed004();
        let c = Creepage::new(1e-3, 1e-3, 0.0).unwrap();
        let r = creep_force_constant_coefficient(&k, &c, 1e5, 1e-4).unwrap();
        assert!((r.forces.fx.hypot_libm(r.forces.fy) - 10.0).abs() < 1e-9);
        assert!(!r.in_adhesion);
        assert!((r.adhesion_used - 1e-4).abs() < 1e-15);
        let e = creep_force_constant_coefficient(&k, &c, 1e5, 0.0).unwrap_err();
        assert_eq!(e.field(), "friction");
    }

    #[test]
    fn zero_creepage_is_in_adhesion_even_with_the_smallest_friction() {
        let k = ConstantCoefficients::seed004();
        let r = creep_force_constant_coefficient(&k, &Creepage::default(), 1e5, 1e-4).unwrap();
        assert!(r.in_adhesion);
        assert_eq!(r.adhesion_demand, 0.0);
    }

    #[test]
    fn nan_coefficient_and_zero_load_are_rejected() {
        let mut k = ConstantCoefficients::seed004();
        k.f22 = f64::NAN;
        let c = Creepage::default();
        assert_eq!(
            creep_force_constant_coefficient(&k, &c, 1e5, 0.3)
                .unwrap_err()
                .field(),
            "constant_coefficient.f22"
        );
        let k = ConstantCoefficients::seed004();
        assert_eq!(
            creep_force_constant_coefficient(&k, &c, 0.0, 0.3)
                .unwrap_err()
                .field(),
            "normal_load"
        );
    }
}
