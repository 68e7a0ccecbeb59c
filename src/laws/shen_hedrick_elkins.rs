//! Shen, Hedrick & Elkins: Kalker's linear forces **with spin**, saturated
//! by the Johnson-Vermeulen cubic on their resultant.
//!
//! Source: Z.Y. Shen, J.K. Hedrick, J.A. Elkins, "A comparison of
//! alternative creep force models for rail vehicle dynamic analysis",
//! Proc. 8th IAVSD Symposium, Cambridge MA, 1983 (cited by seed 001). The
//! linear forces are Kalker's (seed 000 eq. 4.12, Kalker's signs):
//!
//! ```text
//! Fx' = -G c^2 c11 xi,   Fy' = -G c^2 c22 eta - G c^3 c23 phi,
//! F'  = sqrt(Fx'^2 + Fy'^2),   u = F' / (mu N)
//! F   = mu N (u - u^2/3 + u^3/27)   for u < 3,   mu N beyond
//! Fx  = (F / F') Fx',   Fy = (F / F') Fy'
//! ```
//!
//! Both components are scaled by the same factor eps = F / F', so the force
//! points along the linear-theory force, including its spin part. Without
//! spin the law equals [`super::vermeulen_johnson`]. The spin moment Mz of
//! the original paper is not returned.
//!
//! ```
//! use railcontact::contact::Contact;
//! use railcontact::creepage::Creepage;
//! use railcontact::hertz::ContactEllipse;
//! use railcontact::laws::shen_hedrick_elkins::creep_force_shen_hedrick_elkins;
//! use railcontact::material::Material;
//! let m = Material::from_shear(8.2e10, 0.25).unwrap();
//! let contact = Contact::new(m, ContactEllipse::new(0.006, 0.006).unwrap(), 1e5, 0.3).unwrap();
//! let f = creep_force_shen_hedrick_elkins(&contact, &Creepage::new(0.0, 0.0, 1.0).unwrap());
//! assert!(f.fy < 0.0 && f.fx == 0.0); // Fy = -G c^3 c23 phi, saturated
//! ```

use super::vermeulen_johnson::saturation;
use super::{linear_parts, saturate_along, LawForces};
use crate::contact::Contact;
use crate::creepage::Creepage;

/// Shen-Hedrick-Elkins creep forces \[N\], Kalker's signs, spin included in
/// the linear lateral force.
pub fn creep_force_shen_hedrick_elkins(contact: &Contact, creepage: &Creepage) -> LawForces {
    let (lx, ly_creep, ly_spin) = linear_parts(contact, creepage);
    saturate_along(lx, ly_creep + ly_spin, contact.mu_n(), saturation)
}
