//! One implementation of the elementary functions on every target.
//!
//! Rust's `f64::exp`, `ln`, `powf`, `hypot`, `sin`, ... call the platform's
//! C library natively (glibc here) and the Rust port of musl's libm that
//! the standard library carries in WebAssembly. The two round differently
//! in the last bit for a few per cent of arguments, so the page (wasm) and
//! the CLI (native) would print reports that differ in the last digits.
//! Every transcendental function of the core goes through this trait
//! instead: natively it calls the `libm` crate, the same Rust port, and in
//! WebAssembly the standard library's copy of it (so that the module does
//! not carry it twice). The same case gives the same report, bit for bit,
//! through every face (checked by the end-to-end corpus test). `sqrt` and
//! arithmetic are IEEE-exact everywhere and need no such care.
//!
//! ```
//! use railcontact::fmath::Libm;
//! assert_eq!(0.5f64.exp_libm(), libm::exp(0.5));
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

/// Each method calls `libm::$libm` natively and `f64::$std` (the standard
/// library's copy of the same code) in WebAssembly.
macro_rules! one_argument {
    ($($name:ident => $libm:ident, $std:ident;)*) => {
        $(
            #[cfg(not(target_arch = "wasm32"))]
            fn $name(self) -> f64 {
                libm::$libm(self)
            }
            #[cfg(target_arch = "wasm32")]
            fn $name(self) -> f64 {
                self.$std()
            }
        )*
    };
}

/// As `one_argument`, for the functions of two arguments.
macro_rules! two_arguments {
    ($($name:ident => $libm:ident, $std:ident;)*) => {
        $(
            #[cfg(not(target_arch = "wasm32"))]
            fn $name(self, y: f64) -> f64 {
                libm::$libm(self, y)
            }
            #[cfg(target_arch = "wasm32")]
            fn $name(self, y: f64) -> f64 {
                self.$std(y)
            }
        )*
    };
}

impl Libm for f64 {
    /// asinh x = sign(x) ln(1 + |x| + |x| / (hypot(1, 1/|x|) + 1/|x|)): the
    /// standard library's formula, from the functions above, so that it
    /// is the same on every target (the standard library computes asinh
    /// itself rather than calling the C library).
    fn asinh_libm(self) -> f64 {
        let ax = self.abs();
        let ix = 1.0 / ax;
        (ax + (ax / (1f64.hypot_libm(ix) + ix)))
            .ln_1p_libm()
            .copysign(self)
    }

    one_argument! {
    exp_libm => exp, exp;
    exp_m1_libm => expm1, exp_m1;
    ln_libm => log, ln;
    ln_1p_libm => log1p, ln_1p;
    log10_libm => log10, log10;
    cbrt_libm => cbrt, cbrt;
    sin_libm => sin, sin;
    cos_libm => cos, cos;
    tan_libm => tan, tan;
    asin_libm => asin, asin;
    acos_libm => acos, acos;
    atan_libm => atan, atan;
    tanh_libm => tanh, tanh;
    sinh_libm => sinh, sinh;
    cosh_libm => cosh, cosh;
    }
    two_arguments! {
        powf_libm => pow, powf;
        hypot_libm => hypot, hypot;
        atan2_libm => atan2, atan2;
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
