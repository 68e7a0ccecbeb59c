//! Hyperbolic-tangent saturation, spin neglected.
//!
//! Source: Handbook of Railway Vehicle Dynamics (2006), sec. 4.G.3 (seed
//! 000: "some other saturation expressions have been proposed, such as the
//! hyperbolic tangent"). The Handbook names the function only; the form
//! here is `F / (mu N) = tanh(u)`, with `u` the reduced creepage of
//! eq. 4.23 (`u = sqrt(u_x^2 + u_y^2)`, `u_x = G c^2 c11 xi / (mu N)`,
//! `u_y = G c^2 c22 eta / (mu N)`), the scaling that gives Kalker's slope
//! at zero (tanh'(0) = 1) and mu N at large creepage. Force split in
//! proportion to the reduced creepages.
//!
//! ```
//! use railcontact::laws::tanh::saturation;
//! assert!((saturation(0.5) - 0.5f64.tanh()).abs() < 1e-16);
//! ```

use crate::fmath::Libm;

/// `g(u) = tanh(u)` for the reduced creepage `u >= 0`.
pub fn saturation(u: f64) -> f64 {
    u.tanh_libm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limit_is_one() {
        assert_eq!(saturation(f64::INFINITY), 1.0);
        assert_eq!(saturation(0.0), 0.0);
    }
}
