//! One validated contact: what every tangential model needs besides the
//! creepage. A [`Contact`] is made once, by [`Contact::new`] (which checks
//! everything), and from then on linear theory, the laws, FASTSIM, the
//! exact theory, the stresses and the power take it and cannot fail on it.
//!
//! ```
//! use railcontact::contact::Contact;
//! use railcontact::hertz::ContactEllipse;
//! use railcontact::material::Material;
//! let e = ContactEllipse::new(0.006, 0.006).unwrap();
//! let m = Material::from_shear(8.2e10, 0.25).unwrap();
//! let contact = Contact::new(m, e, 1e5, 0.3).unwrap();
//! assert_eq!(contact.kalker().c11, 4.12); // Kalker's Table E3, b/a = 1, nu = 1/4
//! assert_eq!(contact.mu_n(), 0.3 * 1e5);
//! assert!(Contact::new(m, e, 1e5, 5.0).is_err()); // friction out of range
//! ```

use crate::error::InputError;
use crate::hertz::ContactEllipse;
use crate::kalker::{kalker_coefficients_with, KalkerCoefficients, KalkerMethod};
use crate::limits;
use crate::material::Material;
use serde::Serialize;

/// The linear-theory stiffnesses of a contact: G c^2 c11, G c^2 c22,
/// G c^3 c23 and G c^4 c33 (Kalker 1990; Handbook eq. 4.12), so that
/// `Fx = -k11 xi`, `Fy = -k22 eta - k23 phi`, `Mz = k23 eta - k33 phi`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stiffness {
    /// G c^2 c11 \[N\].
    pub k11: f64,
    /// G c^2 c22 \[N\].
    pub k22: f64,
    /// G c^3 c23 [N m].
    pub k23: f64,
    /// G c^4 c33 [N m^2].
    pub k33: f64,
}

/// A validated contact: material, ellipse, Kalker's coefficients, normal
/// load and friction. Fields are private: the only ways in are
/// [`Contact::new`] and [`Contact::with_coefficients`], which check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    material: Material,
    ellipse: ContactEllipse,
    kalker: KalkerCoefficients,
    normal_load: f64,
    friction: f64,
}

/// Allowed range of a given Kalker coefficient (library use only: a case
/// always takes them from [`crate::kalker`]).
const COEFFICIENT_MAX: f64 = 1e4;

fn check_coefficient(name: &'static str, v: f64, open: bool) -> Result<f64, InputError> {
    let ok = v.is_finite() && v <= COEFFICIENT_MAX && if open { v > 0.0 } else { v >= 0.0 };
    if ok {
        Ok(v)
    } else {
        Err(InputError::OutOfRange {
            field: name.into(),
            value: v,
            allowed: if open {
                "0 < c <= 1e4".into()
            } else {
                "0 <= c <= 1e4".into()
            },
        })
    }
}

/// The error for an ellipse outside the b/a range of Kalker's
/// coefficients (0.01..100), or of the Handbook fit (1/25..25).
fn kalker_range_error(ellipse: &ContactEllipse, method: KalkerMethod) -> InputError {
    let ratio = ellipse.b_over_a();
    if method == KalkerMethod::HandbookFit && limits::B_OVER_A.contains(ratio) {
        InputError::Invalid {
            field: "kalker.method".into(),
            message: format!(
                "handbook_fit covers 1/25 <= b/a <= 25 and this contact has b/a = {ratio:.4}: \
                 use table or closed_form"
            )
            .into(),
        }
    } else {
        InputError::OutOfRange {
            field: limits::SEMI_AXIS_B.field.into(),
            value: ellipse.b,
            allowed: format!(
                "b/a within {} for Kalker's coefficients (here b/a = {ratio:e})",
                limits::B_OVER_A.allowed()
            )
            .into(),
        }
    }
}

/// A material and an ellipse built field by field, checked again.
fn checked(
    material: Material,
    ellipse: ContactEllipse,
) -> Result<(Material, ContactEllipse), InputError> {
    Ok((
        Material::from_shear(material.shear_modulus, material.poisson_ratio)?,
        ContactEllipse::new(ellipse.a, ellipse.b)?,
    ))
}

impl Contact {
    /// The contact with Kalker's coefficients from his table (interpolated
    /// in b/a and nu, [`crate::kalker`]).
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `normal_load`, `friction`, a
    /// `material.` field or a `contact.semi_axes.` field (a material or
    /// ellipse built field by field is checked again).
    pub fn new(
        material: Material,
        ellipse: ContactEllipse,
        normal_load: f64,
        friction: f64,
    ) -> Result<Contact, InputError> {
        Contact::with_method(
            material,
            ellipse,
            normal_load,
            friction,
            KalkerMethod::Table,
        )
    }

    /// As [`Contact::new`], with the coefficients from `method`.
    ///
    /// # Errors
    /// As [`Contact::new`]; also `contact.semi_axes.b` when b/a leaves
    /// 0.01..100 (the range of Kalker's coefficients), and `kalker.method`
    /// when the Handbook fit does not cover the ellipse.
    pub fn with_method(
        material: Material,
        ellipse: ContactEllipse,
        normal_load: f64,
        friction: f64,
        method: KalkerMethod,
    ) -> Result<Contact, InputError> {
        let (material, ellipse) = checked(material, ellipse)?;
        let ratio = ellipse.b_over_a();
        let kalker = kalker_coefficients_with(ratio, material.poisson_ratio, method)
            .map_err(|_| kalker_range_error(&ellipse, method))?;
        Contact::with_coefficients(material, ellipse, kalker, normal_load, friction)
    }

    /// The contact with given coefficients (for example from a published
    /// table or another program).
    ///
    /// # Errors
    /// As [`Contact::new`]; also `kalker.c11` (`c22`, `c23`, `c33`) for a
    /// coefficient out of 0 < c11, c22 <= 1e4 or 0 <= c23, c33 <= 1e4
    /// (c23 = 0: no coupling of spin and lateral force).
    pub fn with_coefficients(
        material: Material,
        ellipse: ContactEllipse,
        kalker: KalkerCoefficients,
        normal_load: f64,
        friction: f64,
    ) -> Result<Contact, InputError> {
        let (material, ellipse) = checked(material, ellipse)?;
        let kalker = KalkerCoefficients {
            c11: check_coefficient("kalker.c11", kalker.c11, true)?,
            c22: check_coefficient("kalker.c22", kalker.c22, true)?,
            c23: check_coefficient("kalker.c23", kalker.c23, false)?,
            c33: check_coefficient("kalker.c33", kalker.c33, false)?,
        };
        Ok(Contact {
            material,
            ellipse,
            kalker,
            normal_load: limits::NORMAL_LOAD.check(normal_load)?,
            friction: limits::FRICTION.check(friction)?,
        })
    }

    /// The elastic constants.
    pub fn material(&self) -> &Material {
        &self.material
    }

    /// Shear modulus G \[Pa\].
    pub fn shear_modulus(&self) -> f64 {
        self.material.shear_modulus
    }

    /// Poisson's ratio nu [-].
    pub fn poisson_ratio(&self) -> f64 {
        self.material.poisson_ratio
    }

    /// The contact ellipse.
    pub fn ellipse(&self) -> &ContactEllipse {
        &self.ellipse
    }

    /// Semi-axis a along the rolling direction \[m\].
    pub fn a(&self) -> f64 {
        self.ellipse.a
    }

    /// Lateral semi-axis b \[m\].
    pub fn b(&self) -> f64 {
        self.ellipse.b
    }

    /// Kalker's characteristic length c = sqrt(a b) \[m\].
    pub fn c(&self) -> f64 {
        self.ellipse.c()
    }

    /// Kalker's coefficients.
    pub fn kalker(&self) -> &KalkerCoefficients {
        &self.kalker
    }

    /// Normal load N \[N\].
    pub fn normal_load(&self) -> f64 {
        self.normal_load
    }

    /// Friction coefficient mu [-].
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// The Coulomb limit mu N \[N\].
    pub fn mu_n(&self) -> f64 {
        self.friction * self.normal_load
    }

    /// Hertz maximum pressure p0 = 3 N / (2 pi a b) \[Pa\] (seed 001, eq. 1;
    /// Johnson 1985, eq. 4.37).
    pub fn max_pressure(&self) -> f64 {
        self.ellipse.max_pressure(self.normal_load)
    }

    /// Mean pressure N / (pi a b) \[Pa\].
    pub fn mean_pressure(&self) -> f64 {
        self.ellipse.mean_pressure(self.normal_load)
    }

    /// The linear-theory stiffnesses G c^2 c11, G c^2 c22, G c^3 c23,
    /// G c^4 c33.
    pub fn stiffness(&self) -> Stiffness {
        let c = self.ellipse.c();
        let gc2 = self.material.shear_modulus * c * c;
        let k = &self.kalker;
        Stiffness {
            k11: gc2 * k.c11,
            k22: gc2 * k.c22,
            k23: gc2 * c * k.c23,
            k33: gc2 * c * c * k.c33,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_contact_built_field_by_field_is_checked_again() {
        let bad = ContactEllipse { a: -1.0, b: 0.005 };
        let e = Contact::new(Material::STEEL, bad, 1e5, 0.3).unwrap_err();
        assert_eq!(e.field(), "contact.semi_axes.a");
        let nan = Material {
            shear_modulus: f64::NAN,
            poisson_ratio: 0.3,
        };
        let ok = ContactEllipse::new(0.006, 0.005).unwrap();
        let e = Contact::new(nan, ok, 1e5, 0.3).unwrap_err();
        assert_eq!(e.field(), "material.shear_modulus");
        assert_eq!(
            Contact::new(Material::STEEL, ok, 0.0, 0.3)
                .unwrap_err()
                .field(),
            "normal_load"
        );
    }

    #[test]
    fn stiffnesses_are_the_linear_theory_products() {
        let e = ContactEllipse::new(0.008, 0.004).unwrap();
        let m = Material::from_shear(8e10, 0.25).unwrap();
        let c = Contact::new(m, e, 1e5, 0.3).unwrap();
        let s = c.stiffness();
        let cc = (0.008f64 * 0.004).sqrt();
        let k = c.kalker();
        assert!((s.k11 - 8e10 * cc * cc * k.c11).abs() <= 1e-9 * s.k11);
        assert!((s.k33 - 8e10 * cc.powi(4) * k.c33).abs() <= 1e-9 * s.k33);
        let p0 = 1.5 * 1e5 / (std::f64::consts::PI * 0.008 * 0.004);
        assert!((c.max_pressure() - p0).abs() < 1e-3);
    }
}
