//! Vermeulen & Johnson's cubic saturation law, spin neglected.
//!
//! Source: P.J. Vermeulen, K.L. Johnson, "Contact of nonspherical elastic
//! bodies transmitting tangential forces", J. Appl. Mech. 31 (1964)
//! 338-340, in the form of the Handbook of Railway Vehicle Dynamics (2006),
//! eqs 4.23-4.24 (seed 000): with the reduced creepage
//! `u = sqrt(u_x^2 + u_y^2)`, `u_x = G c^2 c11 xi / (mu N)`,
//! `u_y = G c^2 c22 eta / (mu N)` (eq. 4.23),
//!
//! ```text
//! F / (mu N) = u - u^2/3 + u^3/27 = 1 - (1 - u/3)^3   for u < 3
//!            = 1                                     for u >= 3
//! ```
//!
//! The cubic is Vermeulen & Johnson's; their own creep coefficients came
//! from a simplified elastic analysis of the ellipse. Like the Handbook,
//! this module uses **Kalker's c11, c22** instead, so that the slope at zero
//! creepage is Kalker's linear theory and the curve overlays the other
//! laws. The force is split in proportion to the reduced creepages
//! (`Fx = -F u_x / u`, `Fy = -F u_y / u`). Spin is **neglected**, as in
//! the Handbook's statement of the law ("a function of a reduced creepage
//! coefficient neglecting the spin"); Shen-Hedrick-Elkins
//! ([`super::shen_hedrick_elkins`]) is the same cubic with spin.
//!
//! ```
//! use railcontact::laws::vermeulen_johnson::saturation;
//! assert_eq!(saturation(3.0), 1.0);
//! assert!((saturation(1.5) - 0.875).abs() < 1e-15);
//! ```

/// The Johnson-Vermeulen cubic `g(u) = u - u^2/3 + u^3/27` for
/// `0 <= u < 3`, 1 beyond (Handbook eq. 4.24 written in u = 3 nu'); `u` is
/// the reduced creepage (>= 0; NaN-free for every `u >= 0`, including
/// infinity).
pub fn saturation(u: f64) -> f64 {
    if u < 3.0 {
        let t = 1.0 - u / 3.0;
        1.0 - t * t * t
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_is_smooth_at_full_sliding() {
        // g(3) = 1, g'(3) = (1 - u/3)^2 = 0, g''(3) = 0: the curve meets the
        // Coulomb limit with zero slope and curvature.
        assert_eq!(saturation(3.0), 1.0);
        assert!((saturation(3.0 - 1e-6) - 1.0).abs() < 1e-17);
        assert_eq!(saturation(f64::INFINITY), 1.0);
    }

    #[test]
    fn expanded_and_factored_forms_agree() {
        for i in 0..300 {
            let u = i as f64 * 0.01;
            let expanded = u - u * u / 3.0 + u * u * u / 27.0;
            assert!((saturation(u) - expanded).abs() < 1e-14);
        }
    }
}
