//! Exponential saturation: Ohyama's law, later Ayasse-Chollet-Pascal's
//! CHOPAYA, spin neglected.
//!
//! Source: Handbook of Railway Vehicle Dynamics (2006), eq. 4.26 (seed
//! 000: "a classical exponential saturation starting from forces
//! measurement in railways conditions"): `F / (mu N) = 1 - exp(-u)` with `u`
//! the reduced creepage of eq. 4.23, `u = sqrt(u_x^2 + u_y^2)`,
//! `u_x = G c^2 c11 xi / (mu N)`, `u_y = G c^2 c22 eta / (mu N)`. The
//! printed right-hand side of eq. 4.26 is lost in the OCR of seed 000; the
//! form used here is the one the text describes (exponential, slope
//! Kalker's c_ij, limit mu N) and is the unique exponential with both
//! properties. Force split in proportion to the reduced creepages.
//!
//! ```
//! use railcontact::laws::exponential::saturation;
//! assert!((saturation(1.0) - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
//! ```

use crate::fmath::Libm;

/// `g(u) = 1 - exp(-u)` for the reduced creepage `u >= 0` (computed as
/// `-expm1(-u)`, accurate at small u).
pub fn saturation(u: f64) -> f64 {
    -(-u).exp_m1_libm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_u_keeps_full_precision() {
        let u = 1e-12;
        assert!((saturation(u) / u - 1.0).abs() < 1e-12);
        assert_eq!(saturation(f64::INFINITY), 1.0);
    }
}
