//! Friction power at a wheel-rail contact: the rate at which the creep
//! forces do work on the rigid slip, from any model's forces.
//!
//! With forces on the wheel (crate convention) and creepages (xi, eta, phi)
//! of the wheel relative to the rail, the rigid slip velocity is
//! V (xi, eta) plus the spin V phi, so the power the contact dissipates is
//!
//! `P = -V (Fx xi + Fy eta + Mz phi)` \[W\]
//!
//! (seed 003 eq. 12, P_f = a^2 G v_r P_af with P_af = F_ax xi + F_ay eta +
//! a M_az phi, made dimensional: F_ax = Fx / (a^2 G), M_az = Mz / (a^3 G)).
//! The minus sign is ours: forces on the wheel oppose the creepage, so the
//! bracket is negative and P >= 0. Seed 003 prints no sign and multiplies
//! the lateral term by y_cv / v_r as well; that factor has no counterpart in
//! the work of the creep forces and is not used (a Tgamma wear number, e.g.
//! GENSYS's energy dissipation, is Fx xi + Fy eta [+ Mz phi] up to sign).
//!
//! P / V [J/m = N] is the energy dissipated per metre rolled (the "Tgamma"
//! wear number when the spin term is left out); P / A [W/m^2] is the
//! specific friction power (seed 003 eq. 13, P_afs = P_f / (pi a^2 e_e G v_r)
//! with pi a^2 e_e = pi a b = A).
//!
//! In Kalker's linear theory the c23 cross terms cancel and
//! P / V = G c^2 (c11 xi^2 + c22 eta^2 + c^2 c33 phi^2), a positive
//! quadratic form (tested).
//!
//! ```
//! use railcontact::{contact::Contact, creepage::Creepage, hertz::ContactEllipse};
//! use railcontact::{linear::CreepForces, material::Material, power::friction_power};
//! let e = ContactEllipse::new(0.006, 0.006).unwrap();
//! let contact = Contact::new(Material::STEEL, e, 1e5, 0.3).unwrap();
//! let f = CreepForces { fx: -12_000.0, fy: 0.0, mz: 0.0 };
//! let c = Creepage::new(1e-3, 0.0, 0.0).unwrap();
//! let p = friction_power(&contact, &f, &c, 20.0);
//! assert!((p.power - 240.0).abs() < 1e-9); // 12 kN * 1e-3 * 20 m/s
//! assert!((p.per_distance - 12.0).abs() < 1e-12); // J/m
//! ```

use crate::contact::Contact;
use crate::creepage::Creepage;
use crate::linear::CreepForces;
use serde::{Deserialize, Serialize};

/// Friction power of one contact.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FrictionPower {
    /// P = -V (Fx xi + Fy eta + Mz phi) \[W\]; >= 0 when the forces oppose
    /// the creepage (negative values flag forces that feed energy in).
    pub power: f64,
    /// P / V [J/m = N]: energy dissipated per metre rolled.
    pub per_distance: f64,
    /// -(Fx xi + Fy eta) \[N\]: the same without the spin term (Tgamma).
    pub per_distance_without_spin: f64,
    /// P / A [W/m^2]: specific friction power (seed 003 eq. 13).
    pub specific: f64,
}

/// Friction power from any model's forces on the wheel `forces` on
/// `contact` (its area pi a b for the specific power), the creepages
/// `creepage` and the rolling speed `speed` V [m/s] (in the range of
/// [`crate::limits::SPEED`]).
pub fn friction_power(
    contact: &Contact,
    forces: &CreepForces,
    creepage: &Creepage,
    speed: f64,
) -> FrictionPower {
    let c = creepage;
    // Work of the forces on the wheel on the rigid slip, per metre (seed 003 eq. 12, our sign).
    let tgamma = -(forces.fx * c.longitudinal + forces.fy * c.lateral);
    let per_distance = tgamma - forces.mz * c.spin;
    let power = per_distance * speed;
    FrictionPower {
        power,
        per_distance,
        per_distance_without_spin: tgamma,
        specific: power / contact.ellipse().area(), // seed 003 eq. 13
    }
}

/// Seed 003's dimensionless friction powers `(P_af, P_afs)` from a power
/// P \[W\] on `contact` at the rolling speed V [m/s]: P_af = P / (a^2 G V)
/// (eq. 12) and P_afs = P / (pi a b G V) = P_af / (pi e_e) with
/// e_e = b/a (eq. 13); None unless V > 0 (both are per unit speed).
///
/// ```
/// use railcontact::{contact::Contact, hertz::ContactEllipse, material::Material};
/// let e = ContactEllipse::new(0.003, 0.0006).unwrap();
/// let c = Contact::new(Material::from_shear(8e10, 0.28).unwrap(), e, 1e4, 0.3).unwrap();
/// let (paf, pafs) = railcontact::power::friction_power_dimensionless(&c, 1.0, 10.0).unwrap();
/// assert!((pafs - paf / (std::f64::consts::PI * 0.2)).abs() < 1e-12 * paf);
/// assert!(railcontact::power::friction_power_dimensionless(&c, 1.0, 0.0).is_none());
/// ```
pub fn friction_power_dimensionless(
    contact: &Contact,
    power: f64,
    speed: f64,
) -> Option<(f64, f64)> {
    if !(speed > 0.0 && speed.is_finite() && power.is_finite()) {
        return None;
    }
    let (a, b, g) = (contact.a(), contact.b(), contact.shear_modulus());
    let paf = power / (a * a * g * speed); // seed 003 eq. 12
    let pafs = power / (std::f64::consts::PI * a * b * g * speed); // seed 003 eq. 13
    Some((paf, pafs))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::ContactEllipse;
    use crate::material::Material;

    fn contact() -> Contact {
        let e = ContactEllipse::new(0.006, 0.0053).unwrap();
        Contact::new(Material::STEEL, e, 1e5, 0.3).unwrap()
    }

    #[test]
    fn zero_creepage_dissipates_nothing() {
        let f = CreepForces {
            fx: -1e4,
            fy: 3e3,
            mz: 10.0,
        };
        let p = friction_power(&contact(), &f, &Creepage::default(), 30.0);
        assert_eq!(p.power, 0.0);
        assert_eq!(p.specific, 0.0);
    }

    #[test]
    fn zero_speed_gives_zero_power_but_finite_energy_per_metre() {
        let f = CreepForces {
            fx: -1e4,
            fy: 0.0,
            mz: 0.0,
        };
        let c = Creepage::new(1e-3, 0.0, 0.0).unwrap();
        let p = friction_power(&contact(), &f, &c, 0.0);
        assert_eq!(p.power, 0.0);
        assert_eq!(p.per_distance, 10.0);
    }
}
