//! Elastic constants of the wheel and rail steel (both bodies share one
//! material: Kalker's "quasi-identical" bodies).

use crate::error::InputError;
use crate::limits;
use serde::{Deserialize, Serialize};

/// Combined elastic constants. Construct with [`Material::from_shear`] or
/// [`Material::from_youngs`]; both validate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Shear modulus G \[Pa\], 1e6 <= G <= 1e12 (steel about 8.1e10).
    pub shear_modulus: f64,
    /// Poisson's ratio nu [-], 0 <= nu <= 0.5 (steel 0.28; 0.5 is incompressible).
    pub poisson_ratio: f64,
}

impl Material {
    /// Railway steel: E = 2.1e11 Pa and nu = 0.28, so G = 8.203e10 Pa.
    pub const STEEL: Material = Material {
        shear_modulus: 2.1e11 / (2.0 * 1.28),
        poisson_ratio: 0.28,
    };

    /// From the shear modulus G \[Pa\] and Poisson's ratio nu [-].
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `material.shear_modulus` or `material.poisson_ratio`.
    pub fn from_shear(shear_modulus: f64, poisson_ratio: f64) -> Result<Self, InputError> {
        let g = limits::SHEAR_MODULUS.check(shear_modulus)?;
        let nu = limits::POISSON_RATIO.check(poisson_ratio)?;
        Ok(Material {
            shear_modulus: g,
            poisson_ratio: nu,
        })
    }

    /// From Young's modulus E \[Pa\] and Poisson's ratio nu [-]:
    /// G = E / (2 (1 + nu)).
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `material.youngs_modulus` or `material.poisson_ratio`.
    pub fn from_youngs(youngs_modulus: f64, poisson_ratio: f64) -> Result<Self, InputError> {
        let e = limits::YOUNGS_MODULUS.check(youngs_modulus)?;
        let nu = limits::POISSON_RATIO.check(poisson_ratio)?;
        Ok(Material {
            shear_modulus: e / (2.0 * (1.0 + nu)),
            poisson_ratio: nu,
        })
    }

    /// Young's modulus E = 2 G (1 + nu) \[Pa\].
    pub fn youngs_modulus(&self) -> f64 {
        2.0 * self.shear_modulus * (1.0 + self.poisson_ratio)
    }

    /// Plane-strain contact modulus of the pair, E* = E / (2 (1 - nu^2))
    /// for two identical bodies \[Pa\] (Johnson 1985, eq. 4.22 with
    /// 1/E* = 2 (1 - nu^2) / E).
    pub fn contact_modulus(&self) -> f64 {
        self.youngs_modulus() / (2.0 * (1.0 - self.poisson_ratio * self.poisson_ratio))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn youngs_and_shear_agree() {
        let m = Material::from_youngs(2.1e11, 0.3).unwrap();
        assert!((m.shear_modulus - 2.1e11 / 2.6).abs() < 1.0);
        assert!((m.youngs_modulus() - 2.1e11).abs() < 1.0);
    }

    #[test]
    fn incompressible_is_allowed_and_beyond_is_not() {
        assert!(Material::from_shear(8e10, 0.5).is_ok());
        let e = Material::from_shear(8e10, 0.51).unwrap_err();
        assert_eq!(e.field(), "material.poisson_ratio");
        assert!(Material::from_shear(f64::NAN, 0.3).is_err());
        assert!(Material::from_shear(0.0, 0.3).is_err());
    }
}
