//! Kalker's linear theory of rolling contact (no slip anywhere).
//!
//! Seed 000 eq. 4.12 with Kalker's signs (as the CONTACT program):
//! `Fx = -G c^2 c11 xi`, `Fy = -G c^2 c22 eta - G c^3 c23 phi`,
//! `Mz = G c^3 c23 eta - G c^4 c33 phi`, with c = sqrt(a b).

use crate::contact::Contact;
use crate::creepage::Creepage;
use serde::{Deserialize, Serialize};

/// Creep forces on the wheel and the spin moment about z.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CreepForces {
    /// Longitudinal force Fx \[N\].
    pub fx: f64,
    /// Lateral force Fy \[N\].
    pub fy: f64,
    /// Spin moment Mz [N m].
    pub mz: f64,
}

/// Linear-theory creep forces on `contact` at `creepage`.
///
/// ```
/// use railcontact::{contact::Contact, creepage::Creepage, hertz::ContactEllipse};
/// use railcontact::{linear::creep_force_linear, material::Material};
/// let e = ContactEllipse::new(0.006, 0.006).unwrap();
/// let c = Contact::new(Material::from_shear(8.2e10, 0.25).unwrap(), e, 1e5, 0.3).unwrap();
/// let f = creep_force_linear(&c, &Creepage::new(1e-3, 0.0, 0.0).unwrap());
/// // Fx = -G c^2 c11 xi = -8.2e10 * 3.6e-5 * 4.12 * 1e-3
/// assert!((f.fx + 12_162.24).abs() < 0.01);
/// assert_eq!(f.fy, 0.0);
/// ```
pub fn creep_force_linear(contact: &Contact, creepage: &Creepage) -> CreepForces {
    let k = contact.stiffness();
    let Creepage {
        longitudinal: xi,
        lateral: eta,
        spin: phi,
    } = *creepage;
    CreepForces {
        fx: -k.k11 * xi,
        fy: -k.k22 * eta - k.k23 * phi,
        mz: k.k23 * eta - k.k33 * phi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::ContactEllipse;
    use crate::material::Material;

    #[test]
    fn forces_oppose_the_creepage_and_spin_couples_lateral() {
        let e = ContactEllipse::new(0.008, 0.004).unwrap();
        let c = Contact::new(Material::from_shear(8e10, 0.25).unwrap(), e, 1e5, 0.3).unwrap();
        let f = creep_force_linear(&c, &Creepage::new(0.0, 0.0, 1.0).unwrap());
        assert_eq!(f.fx, 0.0);
        assert!(f.fy < 0.0, "positive spin gives Fy = -G c^3 c23 phi < 0");
        assert!(f.mz < 0.0);
        let f2 = creep_force_linear(&c, &Creepage::new(0.0, 1e-3, 0.0).unwrap());
        assert!(f2.fy < 0.0 && f2.mz > 0.0);
    }
}
