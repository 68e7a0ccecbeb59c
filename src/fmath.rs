//! One implementation of the elementary functions on every target.
//!
//! Rust's `f64::exp`, `ln`, `powf`, `hypot`, `sin`, ... call the platform's
//! C library natively (glibc here) and a Rust port of musl's libm in
//! WebAssembly. The two round differently in the last bit for a few per
//! cent of arguments, so the page (wasm) and the CLI (native) would print
//! reports that differ in the last digits. Every transcendental function
//! of the core goes through this trait instead, which calls the `libm`
//! crate on both targets: the same case gives the same report, bit for
//! bit, through every face. (`sqrt` and arithmetic are IEEE-exact
//! everywhere and need no such care.)
//!
//! ```
//! use railcontact::fmath::Libm;
//! assert_eq!(1f64.exp_libm(), libm::exp(1.0));
//! assert_eq!(3f64.hypot_libm(4.0), 5.0);
//! ```

/// The elementary functions of `f64`, computed by the `libm` crate.
pub trait Libm {
    /// e^x.
    fn exp_libm(self) -> Self;
    /// e^x - 1, accurate near 0.
    fn exp_m1_libm(self) -> Self;
    /// Natural logarithm.
    fn ln_libm(self) -> Self;
    /// ln(1 + x), accurate near 0.
    fn ln_1p_libm(self) -> Self;
    /// Base-10 logarithm.
    fn log10_libm(self) -> Self;
    /// x^y.
    fn powf_libm(self, y: Self) -> Self;
    /// sqrt(x^2 + y^2) without overflow.
    fn hypot_libm(self, y: Self) -> Self;
    /// Cube root.
    fn cbrt_libm(self) -> Self;
    /// Sine.
    fn sin_libm(self) -> Self;
    /// Cosine.
    fn cos_libm(self) -> Self;
    /// Tangent.
    fn tan_libm(self) -> Self;
    /// Arcsine.
    fn asin_libm(self) -> Self;
    /// Arccosine.
    fn acos_libm(self) -> Self;
    /// Arctangent.
    fn atan_libm(self) -> Self;
    /// Four-quadrant arctangent of self / x.
    fn atan2_libm(self, x: Self) -> Self;
    /// Hyperbolic tangent.
    fn tanh_libm(self) -> Self;
    /// Hyperbolic sine.
    fn sinh_libm(self) -> Self;
    /// Hyperbolic cosine.
    fn cosh_libm(self) -> Self;
    /// Inverse hyperbolic sine.
    fn asinh_libm(self) -> Self;
}

impl Libm for f64 {
    fn exp_libm(self) -> f64 {
        libm::exp(self)
    }
    fn exp_m1_libm(self) -> f64 {
        libm::expm1(self)
    }
    fn ln_libm(self) -> f64 {
        libm::log(self)
    }
    fn ln_1p_libm(self) -> f64 {
        libm::log1p(self)
    }
    fn log10_libm(self) -> f64 {
        libm::log10(self)
    }
    fn powf_libm(self, y: f64) -> f64 {
        libm::pow(self, y)
    }
    fn hypot_libm(self, y: f64) -> f64 {
        libm::hypot(self, y)
    }
    fn cbrt_libm(self) -> f64 {
        libm::cbrt(self)
    }
    fn sin_libm(self) -> f64 {
        libm::sin(self)
    }
    fn cos_libm(self) -> f64 {
        libm::cos(self)
    }
    fn tan_libm(self) -> f64 {
        libm::tan(self)
    }
    fn asin_libm(self) -> f64 {
        libm::asin(self)
    }
    fn acos_libm(self) -> f64 {
        libm::acos(self)
    }
    fn atan_libm(self) -> f64 {
        libm::atan(self)
    }
    fn atan2_libm(self, x: f64) -> f64 {
        libm::atan2(self, x)
    }
    fn tanh_libm(self) -> f64 {
        libm::tanh(self)
    }
    fn sinh_libm(self) -> f64 {
        libm::sinh(self)
    }
    fn cosh_libm(self) -> f64 {
        libm::cosh(self)
    }
    fn asinh_libm(self) -> f64 {
        libm::asinh(self)
    }
}

#[cfg(test)]
mod tests {
    use super::Libm;

    #[test]
    fn the_functions_are_the_usual_ones_to_an_ulp_or_two() {
        for i in 1..200 {
            let x = i as f64 * 0.037;
            let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1e-300);
            assert!(close(x.exp_libm(), x.exp()));
            assert!(close(x.ln_libm(), x.ln()) || (x.ln()).abs() < 1e-14);
            assert!(close(x.powf_libm(1.7), x.powf(1.7)));
            assert!(close(x.hypot_libm(0.3), x.hypot(0.3)));
            assert!(close(x.atan_libm(), x.atan()));
            assert!(close(x.tanh_libm(), x.tanh()));
            assert!(close(x.cbrt_libm(), x.cbrt()));
        }
    }
}
