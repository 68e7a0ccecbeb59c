//! Surface stresses along the rolling axis of a Hertz contact under full
//! sliding: normal pressure p = p0 sqrt(1 - x^2/a^2 - y^2/b^2) together
//! with the tangential traction q = mu p along x (seed 001, sec. 2).
//!
//! Two models are offered:
//!
//! - [`surface_stresses_full_sliding`]: the exact elastic half-space
//!   stresses on the surface line y = 0 of the **elliptical** contact. It
//!   reduces to Johnson's circular results (Johnson 1985, eqs 3.42-3.43 for
//!   the pressure; Hamilton & Goodman 1966 for the traction, whose peak
//!   tension at the trailing edge is p0 ((1 - 2 nu)/3 + pi (4 + nu) mu / 8)).
//! - [`surface_stresses_plane_strain_full_sliding`]: seed 001's eqs 1-5,
//!   the two-dimensional (cylinder, plane-strain) model the seed uses for a
//!   simplified analysis, with the signs restored from Johnson 1985
//!   sec. 7.1 (the OCR of seed 001 lost p0 in eq. 1, the sign of eq. 2 and
//!   the square in eq. 4).
//!
//! # Conventions
//!
//! - Tension positive; stresses in Pa; x along rolling, y lateral; the
//!   ellipse has semi-axis `a` along x and `b` along y (DESIGN.md).
//! - The stresses are those **in the rail** (the lower body), with z
//!   pointing into the wheel, i.e. out of the rail surface. `friction` is
//!   the signed coefficient of the traction the wheel exerts on the rail:
//!   q_x = friction * p. `friction > 0` is a braking wheel in full sliding
//!   (xi > 0; the force on the wheel is Fx = -mu N with the project's
//!   signs). Then the rail is pulled towards +x, the surface ahead is
//!   compressed and the surface behind stretched: the tensile peak sits at
//!   the **trailing edge x = -a**.
//! - On the contact surface sigma_z = -p and tau_xz = q_x = friction * p
//!   (continuous across the interface, so the same in both bodies);
//!   tau_xy = 0 on y = 0 by symmetry. In the **wheel** the in-plane stresses
//!   sigma_x, sigma_y have the friction part with the opposite sign (the
//!   wheel carries the opposite traction): evaluate with `-friction` and use
//!   those two components.
//!
//! # Method (elliptical model)
//!
//! With sigma_z = 0 for a purely tangential load, Hooke's law on the
//! surface and the surface displacements of Boussinesq's and Cerruti's
//! point loads (Johnson 1985, secs 3.2-3.3) give, on y = 0,
//!
//! - pressure: sigma_x = -2 nu p - (1 - 2 nu) chi_xx,
//!   sigma_y = -2 nu p - (1 - 2 nu) chi_yy, with chi the logarithmic
//!   potential (1/2pi) int p ln(rho) dA, so chi_xx + chi_yy = p;
//! - traction q_x: sigma_x = 2 (1 + nu) Phi_x - 2 nu Lambda_xxx,
//!   sigma_y = 2 nu Lambda_xxx, with Phi = (1/2pi) int q / rho dA and
//!   Lambda = (1/2pi) int q rho dA.
//!
//! chi_xx is written as a superposition of uniform elliptical disks
//! (p0 sqrt(1 - s^2) = p0 int_s^1 t / sqrt(1 - t^2) dt over homothetic
//! ellipses s < t), whose log-potential Hessian is elementary (inside
//! b/(a + b); outside -alpha beta / (S (S + |x|)), S^2 = x^2 - alpha^2 +
//! beta^2). Phi_x and Lambda_xxx follow from Dyson's ellipsoidal
//! potentials of the Hertz density (Johnson 1985, sec. 3.7): Phi_x is a
//! Carlson R_D, Lambda_xxx one smooth integral. The two remaining integrals
//! are evaluated by double-exponential (tanh-sinh) quadrature, which is
//! robust to the near-singular ends of slender ellipses. Measured against
//! direct mpmath integration of the point-load kernels (b/a = 0.05, 0.25,
//! 4, 20; inside and outside the contact): within 1e-15 p0; against
//! Johnson's closed forms for b/a from 0.01 to 100: within 1e-12 p0; the
//! quadrature is converged to rounding at b/a = 0.01 and 100 (step 1/32 vs
//! 1/128) (tests/surface_reference.rs). Cost: two 289-node quadratures per
//! point.
//!
//! ```
//! use railcontact::hertz::ContactEllipse;
//! use railcontact::surface::surface_stresses_full_sliding;
//! let e = ContactEllipse::new(0.006, 0.006).unwrap();
//! let n = 1e5;
//! let p0 = e.max_pressure(n);
//! let nu = 0.3;
//! // Centre of a circular contact without friction: Johnson eq. 3.43.
//! let s = surface_stresses_full_sliding(&e, n, 0.0, nu, 0.0).unwrap();
//! assert!((s.sigma_z + p0).abs() < 1e-12 * p0);
//! assert!((s.sigma_x + (1.0 + 2.0 * nu) / 2.0 * p0).abs() < 1e-12 * p0);
//! // Trailing-edge tension under full sliding (Hamilton & Goodman 1966).
//! let mu = 0.3;
//! let t = surface_stresses_full_sliding(&e, n, mu, nu, -0.006).unwrap();
//! let hg = p0 * ((1.0 - 2.0 * nu) / 3.0 + std::f64::consts::PI * (4.0 + nu) * mu / 8.0);
//! assert!((t.sigma_x - hg).abs() < 1e-12 * p0);
//! ```

use crate::elliptic::carlson_rd;
use crate::error::{out_of_range, InputError};
use crate::fmath::Libm;
use crate::hertz::ContactEllipse;
use crate::limits;
use crate::shakedown::golden_min;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The normal-stress criterion \[Pa\]: 1600 MPa. Seed 001 (Xia, Cole,
/// Wolfs), sec. 5: "According to BR standard criteria for wagon the normal
/// stress should be less than 1600 MPa" (British Rail's wagon criterion as
/// the seed cites it).
pub const STRESS_CRITERION: f64 = 1.6e9;

/// Allowed range of the position x in words.
pub const X_RANGE: &str = "finite x [m]";
/// Allowed range of the number of profile points in words.
pub const POINTS_RANGE: &str = "2 <= n <= 100000";

/// Stresses on the surface at (x, 0, 0), in the rail (see the module's
/// Conventions). Tension positive \[Pa\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SurfaceStress {
    /// Position along the rolling axis x \[m\].
    pub x: f64,
    /// Longitudinal normal stress sigma_x \[Pa\].
    pub sigma_x: f64,
    /// Lateral normal stress sigma_y \[Pa\].
    pub sigma_y: f64,
    /// Normal stress sigma_z = -p \[Pa\] (0 outside the contact).
    pub sigma_z: f64,
    /// Shear stress tau_xz = friction * p \[Pa\] (0 outside the contact).
    pub tau_xz: f64,
}

/// Which normal stress component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalComponent {
    /// sigma_x.
    SigmaX,
    /// sigma_y.
    SigmaY,
    /// sigma_z.
    SigmaZ,
}

/// The largest normal stress (in magnitude) on the rolling axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MaxNormalStress {
    /// The signed stress \[Pa\] (negative: compression).
    pub value: f64,
    /// Its magnitude |value| \[Pa\], the number compared with
    /// [`STRESS_CRITERION`].
    pub magnitude: f64,
    /// Where it occurs, x \[m\] in -a..=a.
    pub x: f64,
    /// Which component.
    pub component: NormalComponent,
}

impl MaxNormalStress {
    /// True when the magnitude exceeds the 1600 MPa criterion of seed 001
    /// ([`STRESS_CRITERION`]).
    pub fn exceeds_criterion(&self) -> bool {
        exceeds_stress_criterion(self.magnitude)
    }
}

/// True when a normal stress magnitude \[Pa\] exceeds [`STRESS_CRITERION`]
/// (1600 MPa, the BR wagon criterion cited by seed 001). NaN gives false.
pub fn exceeds_stress_criterion(stress_magnitude: f64) -> bool {
    stress_magnitude.abs() > STRESS_CRITERION
}

/// Validated inputs shared by both models.
#[derive(Debug, Clone, Copy)]
struct Loaded {
    a: f64,
    b: f64,
    p0: f64,
    mu: f64,
    nu: f64,
}

fn validate(
    ellipse: &ContactEllipse,
    normal_load: f64,
    friction: f64,
    nu: f64,
) -> Result<Loaded, InputError> {
    let e = ContactEllipse::new(ellipse.a, ellipse.b)?;
    let n = limits::NORMAL_LOAD.check(normal_load)?;
    // The signed traction coefficient: the friction range of the limits
    // table, either sign (> 0 pulls the rail towards +x).
    let signed = limits::Limit {
        field: "friction",
        min: -limits::FRICTION.max,
        ..limits::FRICTION
    };
    let mu = signed.check(friction)?;
    let nu = limits::POISSON_RATIO.check(nu)?;
    Ok(Loaded {
        a: e.a,
        b: e.b,
        p0: e.max_pressure(n),
        mu,
        nu,
    })
}

fn check_x(x: f64) -> Result<f64, InputError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(out_of_range("x", x, X_RANGE))
    }
}

/// Tanh-sinh quadrature of f over [0, len]. f receives (position, distance
/// to the upper end), so integrands can use the exact distance to an end
/// point (where slender ellipses put a near-singularity).
///
/// Step h = 1/32 in the tanh-sinh variable, nodes out to |t| = 4.5 (the
/// end nodes lie within 1e-60 of the ends, so even a 1/sqrt end
/// singularity loses < 1e-29): 289 evaluations.
fn tanh_sinh(len: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
    const H: f64 = 1.0 / 32.0;
    const N: i32 = 144; // 144 / 32 = 4.5
    let half = 0.5 * len;
    let mut sum = 0.0;
    for j in -N..=N {
        let t = f64::from(j) * H;
        let u = 0.5 * PI * t.sinh_libm();
        let cu = u.cosh_libm();
        // Distances to the lower and upper ends, without cancellation:
        // 1 + tanh u = e^u / cosh u, 1 - tanh u = e^-u / cosh u.
        let lower = half * u.exp_libm() / cu;
        let upper = half * (-u).exp_libm() / cu;
        let w = half * 0.5 * PI * t.cosh_libm() / (cu * cu);
        if lower <= 0.0 || upper <= 0.0 {
            continue;
        }
        sum += w * f(lower, upper);
    }
    sum * H
}

/// chi_xx / p0 on (x, 0): the x-x Hessian of the log potential of the Hertz
/// pressure, divided by p0.
///
/// Layer cake: p/p0 = int_0^1 1{inside (t a, t b)} t/sqrt(1 - t^2) dt.
/// A uniform elliptical disk (alpha, beta) of unit density has, on the x
/// axis, chi_xx = beta/(alpha + beta) inside and -alpha beta / (S (S + |x|))
/// outside, S^2 = x^2 - alpha^2 + beta^2 (from its exterior field
/// alpha beta (z - sqrt(z^2 - c^2)) / c^2, c^2 = alpha^2 - beta^2, the 2D
/// analogue of the homogeneous-ellipsoid result). With t = sin(theta):
/// chi_xx/p0 = b/(a+b) sqrt(1 - xi^2)_+ - a b int_0^Theta sin^3 / (S (S + X)),
/// X = |x|, xi = X/a, Theta = asin(min(xi, 1)).
fn chi_xx_over_p0(a: f64, b: f64, x: f64) -> f64 {
    let xx = x.abs();
    let xi = xx / a;
    let inside = if xi < 1.0 {
        b / (a + b) * ((1.0 - xi) * (1.0 + xi)).sqrt()
    } else {
        0.0
    };
    // The integral is about (b/a) xi^2 / 8 for small xi: below 1e-17 for
    // xi < 1e-10 even at b/a = 100 (and its integrand would underflow).
    if xi < 1e-10 {
        return inside;
    }
    let (theta_max, outside) = if xi < 1.0 {
        (xi.asin_libm(), false)
    } else {
        (0.5 * PI, true)
    };
    let integral = tanh_sinh(theta_max, |th, d| {
        let s_th = th.sin_libm();
        // X - a sin(theta), exact in the distance d to the upper end.
        let gap = if outside {
            (xx - a) + 2.0 * a * (0.5 * d).sin_libm().powi(2)
        } else {
            2.0 * a * (theta_max - 0.5 * d).cos_libm() * (0.5 * d).sin_libm()
        };
        let s2 = gap * (xx + a * s_th) + b * b * s_th * s_th;
        let s = s2.sqrt();
        s_th * s_th * s_th / (s * (s + xx))
    });
    inside - a * b * integral
}

/// Phi_x / q0 and Lambda_xxx / q0 on (x, 0) for the traction
/// q = q0 sqrt(1 - x^2/a^2 - y^2/b^2).
///
/// Dyson's potential of the Hertz density (Johnson 1985, sec. 3.7):
/// V = int q / R dA = C int_lambda^inf (1 - Sigma(w)) dw / Delta(w),
/// C = pi a b q0 / 2, Sigma = x^2/(a^2+w) + y^2/(b^2+w) + z^2/w,
/// Delta = sqrt((a^2+w)(b^2+w)w), lambda = max(0, x^2 - a^2) on the axis.
/// Then Phi_x = V_x / 2pi = -(a b q0 x / 3) R_D(lambda, b^2+lambda, a^2+lambda).
/// The R-potential W = int q R dA satisfies lap W = 2V; its x-gradient is
/// W_x = C x int_lambda^inf w (1 - Sigma) / ((a^2 + w) Delta) dw (checked
/// against the far field Q x / R), whence on the axis
/// W_xxx = C x (4 h1 - 6 I2), h1 = sqrt(lambda) / (|x|^3 sqrt(b^2 + lambda)),
/// I2 = int_lambda^inf w dw / ((a^2 + w)^2 Delta)
///    = 2 Z^(-3/2) int_0^1 v^2 sqrt(Z - a^2 v^2) / sqrt(Z - (a^2 - b^2) v^2) dv,
/// Z = a^2 + lambda (substitution a^2 + w = Z / v^2). Lambda = W / 2pi.
fn tangential_potentials_over_q0(a: f64, b: f64, x: f64) -> (f64, f64) {
    let lambda = if x.abs() > a {
        (x.abs() - a) * (x.abs() + a)
    } else {
        0.0
    };
    let phi_x = -a * b * x / 3.0 * carlson_rd(lambda, b * b + lambda, a * a + lambda);
    if x == 0.0 {
        return (phi_x, 0.0);
    }
    let z = a * a + lambda;
    let integral = tanh_sinh(1.0, |v, d| {
        // Z - a^2 v^2 = lambda + a^2 (1 - v)(1 + v), with 1 - v = d exactly.
        let one_minus_v2 = d * (2.0 - d);
        let num = lambda + a * a * one_minus_v2;
        let den = lambda + a * a * one_minus_v2 + b * b * v * v;
        v * v * (num / den).sqrt()
    });
    let i2 = 2.0 * integral / (z * z.sqrt());
    let h1 = if lambda > 0.0 {
        lambda.sqrt() / (x.abs().powi(3) * (b * b + lambda).sqrt())
    } else {
        0.0
    };
    // Lambda_xxx = W_xxx / 2pi = (a b q0 / 4) x (4 h1 - 6 I2).
    let lambda_xxx = a * b * x * (h1 - 1.5 * i2);
    (phi_x, lambda_xxx)
}

fn stresses_elliptic(l: &Loaded, x: f64) -> SurfaceStress {
    let (a, b, p0, mu, nu) = (l.a, l.b, l.p0, l.mu, l.nu);
    let xi = x / a;
    let rho2 = (1.0 - xi) * (1.0 + xi);
    let p = if rho2 > 0.0 { p0 * rho2.sqrt() } else { 0.0 };
    // Pressure part: chi_xx + chi_yy = p inside, = 0 outside.
    let chi_xx = p0 * chi_xx_over_p0(a, b, x);
    let chi_yy = p - chi_xx;
    let mut sigma_x = -2.0 * nu * p - (1.0 - 2.0 * nu) * chi_xx;
    let mut sigma_y = -2.0 * nu * p - (1.0 - 2.0 * nu) * chi_yy;
    if mu != 0.0 {
        let q0 = mu * p0;
        let (phi_x, lambda_xxx) = tangential_potentials_over_q0(a, b, x);
        sigma_x += q0 * (2.0 * (1.0 + nu) * phi_x - 2.0 * nu * lambda_xxx);
        sigma_y += q0 * (2.0 * nu * lambda_xxx);
    }
    SurfaceStress {
        x,
        sigma_x,
        sigma_y,
        sigma_z: -p,
        tau_xz: mu * p,
    }
}

/// Surface stresses at (x, 0) under full sliding, exact elastic
/// half-space for the elliptical Hertz contact (see the module docs for
/// the method and the sign conventions).
///
/// - `ellipse`: semi-axes a (along x), b \[m\], each 1e-6..=1;
/// - `normal_load`: N \[N\], 1e-3 <= N <= 1e7 (p0 = 3N/(2 pi a b));
/// - `friction`: signed traction coefficient, -2..=2 (q_x = friction * p on
///   the rail; 0 gives the frictionless Hertz stresses);
/// - `nu`: Poisson's ratio, 0..=0.5;
/// - `x`: position \[m\], any finite value (outside |x| > a the surface is
///   unloaded and sigma_z = tau_xz = 0).
///
/// # Errors
/// [`InputError::OutOfRange`] naming `a`, `b`, `normal_load`, `friction`,
/// `poisson_ratio` or `x`.
pub fn surface_stresses_full_sliding(
    ellipse: &ContactEllipse,
    normal_load: f64,
    friction: f64,
    nu: f64,
    x: f64,
) -> Result<SurfaceStress, InputError> {
    let l = validate(ellipse, normal_load, friction, nu)?;
    Ok(stresses_elliptic(&l, check_x(x)?))
}

/// `n` evenly spaced points x = -a..=a (both ends included) of
/// [`surface_stresses_full_sliding`].
///
/// # Errors
/// As [`surface_stresses_full_sliding`], and `n` when not in 2..=100000.
pub fn surface_stress_profile_full_sliding(
    ellipse: &ContactEllipse,
    normal_load: f64,
    friction: f64,
    nu: f64,
    n: usize,
) -> Result<Vec<SurfaceStress>, InputError> {
    let l = validate(ellipse, normal_load, friction, nu)?;
    if !(2..=100_000).contains(&n) {
        return Err(out_of_range("n", n as f64, POINTS_RANGE));
    }
    Ok((0..n)
        .map(|i| {
            let x = l.a * (2.0 * i as f64 / (n - 1) as f64 - 1.0);
            stresses_elliptic(&l, x)
        })
        .collect())
}

/// Seed 001's two-dimensional model (eqs 1-5): the surface stresses of a
/// cylinder in plane strain under full sliding, with half-width a (the
/// ellipse's semi-axis along x) and the elliptical contact's p0.
///
/// Inside |x| <= a (Johnson 1985 sec. 7.1 for the signs; seed 001 eqs 1-3):
/// sigma_x = -p0 sqrt(1 - x^2/a^2) - 2 mu p0 x/a, sigma_z = -p,
/// tau_xz = mu p. Outside (seed 001 eq. 4): sigma_x =
/// -2 mu p0 (x/a - sign(x) sqrt(x^2/a^2 - 1)), sigma_z = tau_xz = 0.
/// Plane strain (seed 001 eq. 5): sigma_y = nu (sigma_x + sigma_z).
/// Same arguments, conventions and errors as
/// [`surface_stresses_full_sliding`]. This model ignores the finite
/// lateral extent b: at the centre it gives sigma_x = -p0 and
/// sigma_y = -2 nu p0 instead of the elliptical contact's values.
///
/// # Errors
/// [`InputError::OutOfRange`] naming `a`, `b`, `normal_load`, `friction`,
/// `poisson_ratio` or `x`.
pub fn surface_stresses_plane_strain_full_sliding(
    ellipse: &ContactEllipse,
    normal_load: f64,
    friction: f64,
    nu: f64,
    x: f64,
) -> Result<SurfaceStress, InputError> {
    let l = validate(ellipse, normal_load, friction, nu)?;
    let x = check_x(x)?;
    let xi = x / l.a;
    let rho2 = (1.0 - xi) * (1.0 + xi);
    let (sigma_x, p) = if rho2 >= 0.0 {
        let root = rho2.sqrt();
        (-l.p0 * root - 2.0 * l.mu * l.p0 * xi, l.p0 * root)
    } else {
        // x/a - sign(x) sqrt(x^2/a^2 - 1) = sign(x) / (|xi| + sqrt(xi^2 - 1)),
        // written without cancellation far from the contact.
        let ax = xi.abs();
        let tail = 1.0 / (ax + ((ax - 1.0) * (ax + 1.0)).sqrt());
        (-2.0 * l.mu * l.p0 * tail.copysign(xi), 0.0)
    };
    Ok(SurfaceStress {
        x,
        sigma_x,
        sigma_y: l.nu * (sigma_x - p),
        sigma_z: -p,
        tau_xz: l.mu * p,
    })
}

/// The largest normal stress in magnitude on the rolling axis -a..=a of
/// [`surface_stresses_full_sliding`], over sigma_x, sigma_y and sigma_z:
/// 201 samples, then a golden-section refinement around the best one
/// (position to about 1e-9 a). Compare it with [`STRESS_CRITERION`]
/// through [`MaxNormalStress::exceeds_criterion`].
///
/// # Errors
/// As [`surface_stresses_full_sliding`].
///
/// ```
/// use railcontact::hertz::ContactEllipse;
/// use railcontact::surface::max_normal_stress;
/// let e = ContactEllipse::new(0.007, 0.005).unwrap();
/// let m = max_normal_stress(&e, 1e5, 0.0, 0.28).unwrap();
/// assert!((m.magnitude - e.max_pressure(1e5)).abs() < 1e-9 * m.magnitude); // p0 at the centre
/// assert!(!m.exceeds_criterion());
/// ```
pub fn max_normal_stress(
    ellipse: &ContactEllipse,
    normal_load: f64,
    friction: f64,
    nu: f64,
) -> Result<MaxNormalStress, InputError> {
    let l = validate(ellipse, normal_load, friction, nu)?;
    let comps = [
        NormalComponent::SigmaX,
        NormalComponent::SigmaY,
        NormalComponent::SigmaZ,
    ];
    let pick = |s: &SurfaceStress, c: NormalComponent| match c {
        NormalComponent::SigmaX => s.sigma_x,
        NormalComponent::SigmaY => s.sigma_y,
        NormalComponent::SigmaZ => s.sigma_z,
    };
    const M: usize = 201;
    let step = 2.0 * l.a / (M - 1) as f64;
    let mut best = (0.0f64, 0usize, NormalComponent::SigmaZ);
    for i in 0..M {
        let x = -l.a + step * i as f64;
        let s = stresses_elliptic(&l, x);
        for c in comps {
            if pick(&s, c).abs() > best.0 {
                best = (pick(&s, c).abs(), i, c);
            }
        }
    }
    let (_, i, comp) = best;
    let f = |x: f64| pick(&stresses_elliptic(&l, x), comp).abs();
    // Golden section on [x_{i-1}, x_{i+1}] clipped to the contact, for the
    // largest magnitude (the least of its negative).
    let (lo, hi) = (
        (-l.a + step * (i as f64 - 1.0)).max(-l.a),
        (-l.a + step * (i as f64 + 1.0)).min(l.a),
    );
    let (mut x_best, _) = golden_min(lo, hi, 1e-9 * l.a, |x| -f(x));
    // The best of the refined point, the bracket's ends (an edge maximum)
    // and the grid point.
    for xc in [lo, hi, -l.a + step * i as f64] {
        if f(xc) > f(x_best) {
            x_best = xc;
        }
    }
    let value = pick(&stresses_elliptic(&l, x_best), comp);
    Ok(MaxNormalStress {
        value,
        magnitude: value.abs(),
        x: x_best,
        component: comp,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tanh_sinh_integrates_endpoint_singularities() {
        // int_0^1 1/sqrt(1 - v) dv = 2, int_0^1 sqrt(v) dv = 2/3.
        let i = tanh_sinh(1.0, |_, d| 1.0 / d.sqrt());
        assert!((i - 2.0).abs() < 1e-13, "{i}");
        let j = tanh_sinh(1.0, |v, _| v.sqrt());
        assert!((j - 2.0 / 3.0).abs() < 1e-14, "{j}");
    }

    #[test]
    fn log_potential_hessian_matches_the_point_load_far_away() {
        // Far from the contact chi_xx -> -(P / p0) / (2 pi x^2), P/p0 = 2 pi a b / 3.
        let (a, b) = (0.007, 0.003);
        let x = 1e3 * a;
        let c = chi_xx_over_p0(a, b, x);
        let far = -(2.0 * PI * a * b / 3.0) / (2.0 * PI * x * x);
        assert!((c / far - 1.0).abs() < 1e-5, "{c} vs {far}");
    }
}
