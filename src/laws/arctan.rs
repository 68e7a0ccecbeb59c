//! Arctangent saturation, spin neglected.
//!
//! Source: Handbook of Railway Vehicle Dynamics (2006), sec. 4.G.3 (seed
//! 000: "...or the arctangent"). The Handbook names the function only; the
//! form here is `F / (mu N) = (2/pi) arctan(pi u / 2)`, with `u` the
//! reduced creepage of eq. 4.23 (`u = sqrt(u_x^2 + u_y^2)`,
//! `u_x = G c^2 c11 xi / (mu N)`, `u_y = G c^2 c22 eta / (mu N)`): the
//! scaling with slope 1 at zero (d/du = 1 / (1 + (pi u / 2)^2) = 1 at
//! u = 0) and limit 1. It approaches mu N slowly, as
//! `1 - 4 / (pi^2 u)`. Force split in proportion to the reduced creepages.
//!
//! ```
//! use railcontact::laws::arctan::saturation;
//! // (2/pi) arctan(pi/2 * 2/pi) = (2/pi)(pi/4) = 1/2 at u = 2/pi
//! assert!((saturation(2.0 / std::f64::consts::PI) - 0.5).abs() < 1e-15);
//! ```

use crate::fmath::Libm;
use std::f64::consts::FRAC_PI_2;

/// `g(u) = (2/pi) arctan(pi u / 2)` for the reduced creepage `u >= 0`.
pub fn saturation(u: f64) -> f64 {
    (FRAC_PI_2 * u).atan_libm() / FRAC_PI_2
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slow_approach_to_the_limit() {
        let u = 1e6;
        let expect = 1.0 - 4.0 / (std::f64::consts::PI.powi(2) * u);
        assert!((saturation(u) - expect).abs() < 1e-12);
        assert!(saturation(f64::INFINITY) <= 1.0);
    }
}
