//! Kalker's FASTSIM: the simplified theory of rolling contact on an
//! elliptic contact, with the totals (Fx, Fy, Mz, slip fraction, friction
//! power) and the per-element map of tractions and slip.
//!
//! Sources: J.J. Kalker, "A fast algorithm for the simplified theory of
//! rolling contact", Vehicle System Dynamics 11 (1982) 1-13; the Handbook
//! of Railway Vehicle Dynamics, ch. 4, sec. H (seed 000, eqs. 4.27-4.33);
//! for the blended flexibility the CONTACT program of E.A.H. Vollebregt
//! (Vtech CMCC, Apache-2.0), module `m_hertz`, subroutine `simpflex`
//! (see [`Flexibility::Blended`]).
//!
//! # The model
//!
//! The simplified theory replaces the elastic half-space by independent
//! "brushes": the surface displacement is u = L p (flexibility L [m/Pa]).
//! In steady rolling the material flows through the contact in -x, so at
//! a point the slip (per unit rolling speed V) is s = w - du/dx, with the
//! rigid slip w = (xi - phi y, eta + phi x). In adhesion s = 0, hence,
//! marching from the leading edge x = a_y of a strip (where p = 0) towards
//! the trailing edge -a_y (Handbook eqs. 4.27-4.28, 4.33):
//!
//! ```text
//! p_x(x - dx) = p_x(x) - (xi / L1 - phi y / L3) dx
//! p_y(x - dx) = p_y(x) - (eta / L2 + phi x_m / L3) dx     (x_m: mid-step)
//! ```
//!
//! The minus sign is fixed by the convention that the traction acts on the
//! wheel: integrating the adhesive solution p_x = -(xi/L1)(a_y - x) over the
//! ellipse gives Fx = -(xi/L1) 8a^2 b/3 = -G c^2 c11 xi with
//! L1 = 8a/(3 G c11), Kalker's linear theory with its sign (Handbook eq.
//! 4.29; the same holds for Fy(eta) with L2 = 8a/(3 G c22) and for Fy(phi)
//! with L3 = pi a sqrt(a/b) / (4 G c23)).
//!
//! Each element takes the trial traction above; when |p| > mu p_n the
//! traction is scaled back onto the bound, keeping the trial direction
//! (Kalker 1982), and the element slips.
//!
//! # Discretisation (as the Handbook, sec. H.1, fig. 4.12)
//!
//! - `ny` strips of equal width dy = 2b/ny across the ellipse, strip j at
//!   y_j = b (2j + 1 - ny)/ny (j = 0 at y = -b); its half-length
//!   a_j = a sqrt(1 - (y_j/b)^2) is taken at the strip centre.
//! - each strip is cut into `nx` elements of equal length dx_j = 2 a_j/nx;
//!   element i (0 at the leading edge) has its centre at
//!   x = a_j (nx - 2i - 1)/nx. Tractions, pressure, slip and the traction
//!   bound are evaluated at the element centres (Handbook sec. H.1: "the
//!   pressure and elementary forces are considered in the centre of each
//!   element"). The march steps from the leading edge to the first centre
//!   (dx/2), then from centre to centre (dx), with the spin term taken at
//!   the middle of each step, so the unsaturated tractions at the centres
//!   are the exact simplified-theory values and the totals (midpoint rule)
//!   are second-order accurate without slip (observed order 2.00 on 50 to
//!   400 elements per side). In partial slip the stick-slip line cuts the
//!   elements irregularly and Fy, Mz and the friction power converge at
//!   first order only (observed 1.0 to 1.1 for Fy and W/V in the
//!   reference case below; tests/claims_fastsim.rs).
//! - The pressure is the Hertz ellipsoid p0 sqrt(1 - x^2/a^2 - y^2/b^2),
//!   p0 = 3N/(2 pi a b) ([`TractionBound::Elliptic`], default) or Kalker's
//!   parabola 2N/(pi a b) (1 - x^2/a^2 - y^2/b^2)
//!   ([`TractionBound::Parabolic`]), at the element centres, then scaled
//!   by one factor so that the element pressures sum to N exactly (the
//!   midpoint sums overestimate the load of a concave pressure). The
//!   factor (elliptic bound, n x n) is 0.9855 at n = 10, 0.9989 at 50,
//!   0.99964 at 100, 0.99996 at 400; it makes full sliding give mu N and
//!   keeps |(Fx, Fy)| <= mu N on every grid.
//!
//! # Outputs
//!
//! - Fx, Fy \[N\], Mz [N m] on the wheel, Mz = sum (x p_y - y p_x) dA about
//!   the contact centre; the same signs as [`crate::linear`].
//! - `slip_fraction`: slipping share of the AREA, sum of the slipping
//!   elements' areas dx_j dy over the sum of all element areas.
//! - `friction_power_per_speed` W/V \[N\]: the frictional power dissipated in
//!   the contact divided by the rolling speed, the sum over elements of
//!   -(p . s) dA = |p . s| dA (traction opposes slip), s the dimensionless
//!   slip. It equals the friction work per metre rolled [J/m]; multiply by
//!   V [m/s] for watts. See the last item for the quadrature used.
//! - the map (see [`FastsimSolver::map`]): per element centre (x, y), size
//!   (dx, dy), pressure, traction (px, py), slipping flag and slip
//!   (sx, sy) [-] (slip velocity per unit V). The slip of a slipping element
//!   is s_i = L_i (p_i - p_trial,i)/step (i = x, y), zero in adhesion and
//!   opposed to the traction; L_x, L_y are the flexibilities of the
//!   variant used (L1, L2 for three flexibilities); with three
//!   flexibilities the spin enters as the modified rigid slip
//!   (xi - phi y L1/L3, eta + phi x L2/L3), and the slip is relative to it
//!   (as CONTACT's simplified theory with three flexibilities).
//! - The friction power uses, per element, the traction averaged over the
//!   march step (p_prev + p)/2 with the element's slip, plus a last half
//!   step per strip from the last centre to the trailing edge x = -a_j,
//!   where the bound is zero and the stored elastic energy L p^2/2 is
//!   released by slip. This makes the discrete sum satisfy the energy
//!   identity of the continuum (W/V = work of the creep forces, see below)
//!   and converge, at first order with the elliptic bound (observed 0.98,
//!   0.99 even without slip: the energy released at the trailing edge is
//!   resolved to one element) and at second order with the parabolic one
//!   (1.94, 1.95 for pure xi); summing p . s at the centres alone
//!   would miss up to 4 % on 400 x 400.
//!
//! # Measured accuracy
//!
//! Linear regime (no element slipping; 200 x 200, Kalker's nu = 0.25
//! coefficients, b/a = 0.2, 0.5, 1, 2, 5; tests/fastsim_reference.rs):
//! Fx(xi), Fy(eta), Fy(phi) reproduce c11, c22, c23 to better than 1.4e-5
//! relative (the midpoint rule across strips errs by 1/(2 ny^2) =
//! 1.25e-5; c23 1.33e-5).
//! FASTSIM's moment is not Kalker's: the simplified theory gives the
//! closed forms Mz(eta) = (3 pi/32) G c22 a^2 b eta and
//! Mz(phi) = -(32/(15 pi)) G c23 a^(1/2) b^(7/2) phi, i.e. the ratios to
//! linear theory (3 pi/32)(c22/c23) sqrt(a/b) and
//! (32/(15 pi))(c23/c33)(b/a)^(3/2). For b/a = 1, nu = 0.25 these are
//! 0.7353 for the Mz-eta coupling and 0.8389 for c33 (measured 0.7353,
//! 0.8389 on 200 x 200); b/a = 0.5: 0.7790 and 0.7681; b/a = 2: 0.6748
//! and 0.9246. Over this range FASTSIM's spin moment is 8 to 23 % below
//! Kalker's c33 and its Mz-eta coupling 22 to 33 % below c23: use
//! [`crate::linear`] where the moment matters.
//!
//! Convergence, reference case b/a = 1 (a = b = 6 mm), G = 8.2e10 Pa,
//! c11 = 4.12, c22 = 3.67, c23 = 1.47, N = 1e5 N, mu = 0.3, xi = 1e-3,
//! eta = 5e-4, phi = 0.3 rad/m (partial slip), elliptic bound, three
//! flexibilities, n x n elements:
//!
//! | n | Fx \[N\] | Fy \[N\] | Mz [N m] | slip fraction | W/V \[N\] |
//! |---:|---:|---:|---:|---:|---:|
//! | 10 | -9771.4 | -12428.3 | -18.631 | 0.1954 | 22.145 |
//! | 20 | -9740.4 | -12336.4 | -18.350 | 0.1932 | 22.209 |
//! | 50 | -9729.9 | -12290.2 | -18.380 | 0.1919 | 22.272 |
//! | 100 | -9728.7 | -12278.1 | -18.410 | 0.1914 | 22.294 |
//! | 200 | -9728.7 | -12272.3 | -18.431 | 0.1914 | 22.306 |
//! | 400 | -9728.9 | -12269.6 | -18.442 | 0.1914 | 22.311 |
//!
//! (printed by the test `convergence_table_reference_case`; linear theory
//! gives Fx = -12162, Fy = -13228 N here). Fx settles to 1e-4 by n = 50, Fy
//! to 0.1 % by n = 100; Mz converges slowest (0.06 % from 200 to 400).
//!
//! Continuum check (pure xi, where the simplified theory has closed forms
//! per strip): on 400 x 400 Fx is within 9.1e-5 of the continuum value for
//! xi = 5e-4..4e-3 (both bounds), the slip fraction within 1.2e-3 and W/V
//! within 2e-4 (tests/fastsim_reference.rs). The friction power obeys the
//! energy identity W/V = -(Fx xi + Fy eta + Mz phi) to 1e-3 (without spin
//! for three flexibilities: with L3 != L1, L2 the spin enters the march as
//! a modified rigid slip, and the slip is measured against it).
//!
//! # Speed
//!
//! No allocation in the march; the geometry (centres, sizes, pressures) is
//! rebuilt only when the grid, ellipse, load or bound change, so a
//! saturation curve ([`fastsim_curve`]) only marches. Strips are marched
//! two at a time for instruction-level parallelism. Criterion medians
//! (benches/fastsim.rs, release profile, a shared 2-core machine):
//! 44 us for the partial-slip reference case on 100 x 100 (4.4 ns per
//! element), 1.09 ms for a 100-point saturation curve on 40 x 40 (6.8 ns
//! per element: more elements slip, and a slipping element needs a square
//! root and a division).
//!
//! # Example
//!
//! ```
//! use railcontact::creepage::Creepage;
//! use railcontact::fastsim::{FastsimInput, FastsimOptions, FastsimSolver};
//! use railcontact::hertz::ContactEllipse;
//! use railcontact::kalker::kalker_coefficients_tabulated;
//!
//! let input = FastsimInput {
//!     shear_modulus: 8.2e10,
//!     ellipse: ContactEllipse::new(0.006, 0.006).unwrap(),
//!     kalker: kalker_coefficients_tabulated(1.0, 0.25).unwrap(),
//!     normal_load: 1e5,
//!     friction: 0.3,
//!     creepage: Creepage::new(1e-6, 0.0, 0.0).unwrap(),
//! };
//! let mut solver = FastsimSolver::new();
//! let r = solver.solve(&input, &FastsimOptions::default()).unwrap();
//! // Tiny creepage: linear theory, Fx = -G c^2 c11 xi = -12.162 N (the
//! // 50 strips add 1/(2 ny^2) = 2e-4).
//! assert!((r.fx + 12.162).abs() < 3e-3);
//! assert_eq!(r.fy, 0.0);
//! assert_eq!(r.slip_fraction, 0.0);
//! ```

use crate::creepage::Creepage;
use crate::error::{check_positive_upto, out_of_range, InputError};
use crate::hertz::{check_normal_load, ContactEllipse};
use crate::kalker::KalkerCoefficients;
use crate::linear::CreepForces;
use crate::material::check_shear_modulus;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest number of strips or of elements per strip.
pub const MAX_ELEMENTS_PER_SIDE: usize = 1000;
/// Allowed range of `nx` and `ny` in words.
pub const GRID_RANGE: &str = "1 <= n <= 1000";
/// Allowed range of the friction coefficient in words.
pub const FRICTION_RANGE: &str = "0 < mu <= 2";
/// Allowed range of a Kalker coefficient in words.
pub const COEFFICIENT_RANGE: &str = "0 < c <= 1e4";
/// Largest number of points of [`fastsim_curve`].
pub const MAX_CURVE_POINTS: usize = 100_000;

/// The traction bound mu p_n: which normal pressure p_n is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TractionBound {
    /// The Hertz pressure p0 sqrt(1 - x^2/a^2 - y^2/b^2), p0 = 3N/(2 pi a b)
    /// (default).
    #[default]
    Elliptic,
    /// Kalker's parabolic pressure 2N/(pi a b) (1 - x^2/a^2 - y^2/b^2)
    /// (Kalker 1982), peak 4/3 of the Hertz p0.
    Parabolic,
}

/// Which flexibilities L [m/Pa] the march uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Flexibility {
    /// Kalker's three flexibilities L1 = 8a/(3 G c11), L2 = 8a/(3 G c22),
    /// L3 = pi a sqrt(a/b)/(4 G c23) (Handbook eq. 4.29) (default). Exact
    /// in the linear regime; in full sliding the traction follows
    /// (w_x/L1, w_y/L2) rather than the slip direction.
    #[default]
    Three,
    /// One weighted flexibility for all three creepages,
    /// L = (|xi| L1 + |eta| L2 + c |phi| L3) / sqrt(xi^2 + eta^2 + c^2 phi^2)
    /// (Kalker 1982, as stated in the project brief; the paper's text was
    /// not available here to check the formula). L = L1 at zero creepage
    /// (where any L gives zero traction). The traction is parallel to the
    /// slip in full sliding; linear forces are exact only for a single
    /// creepage.
    One,
    /// The blend from three flexibilities (small creepage) to one (large
    /// creepage) of Vollebregt & Voltr (2023), as implemented by Vollebregt
    /// in CONTACT (`m_hertz.f90`, `simpflex`, Apache-2.0; the paper itself
    /// was not available here):
    /// L_i <- (1 - w) L_i + w L_c with the combined flexibility
    /// L_c = (xi^2 + eta^2 + (k phi)^2) / (xi^2/L1 + eta^2/L2 + (k phi)^2/L3),
    /// k = (pi a^2/4)/(8a/3) = 3 pi a/32, and the weight
    /// w = clamp(f/3, 0, 1),
    /// f = sqrt((xi^2 + eta^2 + phi^2) / (ch_xi^2 + ch_eta^2 + ch_phi^2)),
    /// ch_xi = mu N/(G c^2 c11), ch_eta = mu N/(G c^2 c22),
    /// ch_phi = mu N/(G c^3 c23). CONTACT works in mm, so phi and ch_phi
    /// enter f in rad/mm; this module converts to rad/mm to reproduce it.
    Blended,
}

/// Grid and model options of FASTSIM (the `fastsim` section of a case).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FastsimOptions {
    /// Elements per strip along x, 1..=1000 (default 50).
    pub nx: usize,
    /// Strips across y, 1..=1000 (default 50).
    pub ny: usize,
    /// Traction bound (default elliptic).
    pub bound: TractionBound,
    /// Flexibility variant (default three).
    pub flexibility: Flexibility,
}

impl Default for FastsimOptions {
    fn default() -> Self {
        FastsimOptions {
            nx: 50,
            ny: 50,
            bound: TractionBound::Elliptic,
            flexibility: Flexibility::Three,
        }
    }
}

fn check_grid(field: &'static str, n: usize) -> Result<usize, InputError> {
    if (1..=MAX_ELEMENTS_PER_SIDE).contains(&n) {
        Ok(n)
    } else {
        Err(out_of_range(field, n as f64, GRID_RANGE))
    }
}

impl FastsimOptions {
    /// Checks the grid sizes.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `fastsim.nx` or `fastsim.ny` when
    /// 0 or above 1000.
    pub fn validated(self) -> Result<Self, InputError> {
        check_grid("fastsim.nx", self.nx)?;
        check_grid("fastsim.ny", self.ny)?;
        Ok(self)
    }
}

/// The physical inputs of one FASTSIM solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FastsimInput {
    /// Shear modulus G \[Pa\], 1e6..=1e12.
    pub shear_modulus: f64,
    /// The contact ellipse (a along rolling, b lateral) \[m\].
    pub ellipse: ContactEllipse,
    /// Kalker's coefficients for this ellipse; c11, c22, c23 in (0, 1e4]
    /// are used (c33 is not: FASTSIM's spin moment follows from L3).
    pub kalker: KalkerCoefficients,
    /// Normal load N \[N\], 1e-3 <= N <= 1e7.
    pub normal_load: f64,
    /// Friction coefficient mu [-], 0 < mu <= 2.
    pub friction: f64,
    /// Creepages at the contact centre (xi, eta [-] in -1..1; phi [rad/m]
    /// in -1000..1000).
    pub creepage: Creepage,
}

impl FastsimInput {
    /// Checks every field.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `material.shear_modulus`,
    /// `contact.a`, `contact.b`, `kalker.c11` (c22, c23), `normal_load`,
    /// `friction` or `creepage.longitudinal` (lateral, spin); NaN and
    /// infinities included.
    pub fn validate(&self) -> Result<(), InputError> {
        check_shear_modulus(self.shear_modulus).map_err(|e| e.within("material"))?;
        ContactEllipse::new(self.ellipse.a, self.ellipse.b).map_err(|e| e.within("contact"))?;
        check_positive_upto("c11", self.kalker.c11, 0.0, 1e4, COEFFICIENT_RANGE)
            .map_err(|e| e.within("kalker"))?;
        check_positive_upto("c22", self.kalker.c22, 0.0, 1e4, COEFFICIENT_RANGE)
            .map_err(|e| e.within("kalker"))?;
        check_positive_upto("c23", self.kalker.c23, 0.0, 1e4, COEFFICIENT_RANGE)
            .map_err(|e| e.within("kalker"))?;
        check_normal_load(self.normal_load)?;
        check_positive_upto("friction", self.friction, 0.0, 2.0, FRICTION_RANGE)?;
        self.creepage
            .validated()
            .map_err(|e| e.within("creepage"))?;
        Ok(())
    }
}

/// Flexibilities [m/Pa] for the longitudinal, lateral and spin creepage.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Flexibilities {
    /// L_x [m/Pa], used with xi (and for the x-slip).
    pub longitudinal: f64,
    /// L_y [m/Pa], used with eta (and for the y-slip).
    pub lateral: f64,
    /// L_spin [m/Pa], used with phi.
    pub spin: f64,
}

/// Kalker's three flexibilities L1 = 8a/(3 G c11), L2 = 8a/(3 G c22),
/// L3 = pi a sqrt(a/b)/(4 G c23) [m/Pa] (Handbook eq. 4.29;
/// REFERENCES.md). Inputs are not validated here.
///
/// ```
/// use railcontact::fastsim::flexibilities_kalker;
/// use railcontact::hertz::ContactEllipse;
/// use railcontact::kalker::kalker_coefficients_tabulated;
/// let e = ContactEllipse::new(0.006, 0.006).unwrap();
/// let k = kalker_coefficients_tabulated(1.0, 0.25).unwrap();
/// let l = flexibilities_kalker(8.2e10, &e, &k);
/// assert!((l.longitudinal - 8.0 * 0.006 / (3.0 * 8.2e10 * 4.12)).abs() < 1e-24);
/// ```
pub fn flexibilities_kalker(
    shear_modulus: f64,
    ellipse: &ContactEllipse,
    kalker: &KalkerCoefficients,
) -> Flexibilities {
    let (a, b, g) = (ellipse.a, ellipse.b, shear_modulus);
    Flexibilities {
        longitudinal: 8.0 * a / (3.0 * g * kalker.c11),
        lateral: 8.0 * a / (3.0 * g * kalker.c22),
        spin: PI * a * (a / b).sqrt() / (4.0 * g * kalker.c23),
    }
}

/// The flexibilities a solve with `variant` uses, and the blend weight w
/// (0 for [`Flexibility::Three`], 1 for [`Flexibility::One`]). Inputs are
/// assumed valid (see [`FastsimInput::validate`]).
pub fn flexibilities_for(input: &FastsimInput, variant: Flexibility) -> (Flexibilities, f64) {
    let l = flexibilities_kalker(input.shear_modulus, &input.ellipse, &input.kalker);
    let Creepage {
        longitudinal: xi,
        lateral: eta,
        spin: phi,
    } = input.creepage;
    match variant {
        Flexibility::Three => (l, 0.0),
        Flexibility::One => {
            let c = input.ellipse.c();
            // Kalker 1982 weighted mean (as given in the brief).
            let den = (xi * xi + eta * eta + c * c * phi * phi).sqrt();
            let single = if den > 0.0 {
                (xi.abs() * l.longitudinal + eta.abs() * l.lateral + c * phi.abs() * l.spin) / den
            } else {
                l.longitudinal
            };
            (
                Flexibilities {
                    longitudinal: single,
                    lateral: single,
                    spin: single,
                },
                1.0,
            )
        }
        Flexibility::Blended => {
            // CONTACT m_hertz::simpflex (Vollebregt & Voltr 2023 blending).
            let a = input.ellipse.a;
            let c = input.ellipse.c();
            let g = input.shear_modulus;
            let k = &input.kalker;
            let mun = input.friction * input.normal_load;
            let ch_xi = mun / (g * c * c * k.c11);
            let ch_eta = mun / (g * c * c * k.c22);
            // CONTACT's units are mm: spin in rad/mm.
            let ch_phi_mm = mun / (g * c * c * c * k.c23) * 1e-3;
            let phi_mm = phi * 1e-3;
            let f = ((xi * xi + eta * eta + phi_mm * phi_mm)
                / (ch_xi * ch_xi + ch_eta * ch_eta + ch_phi_mm * ch_phi_mm))
                .sqrt();
            let w = (f / 3.0).clamp(0.0, 1.0);
            if w > 0.0 {
                let ks = 3.0 * PI * a / 32.0 * phi; // (pi a^2/4)/(8a/3) phi
                let num = xi * xi + eta * eta + ks * ks;
                let den = xi * xi / l.longitudinal + eta * eta / l.lateral + ks * ks / l.spin;
                let lc = num / den;
                (
                    Flexibilities {
                        longitudinal: (1.0 - w) * l.longitudinal + w * lc,
                        lateral: (1.0 - w) * l.lateral + w * lc,
                        spin: (1.0 - w) * l.spin + w * lc,
                    },
                    w,
                )
            } else {
                (l, 0.0)
            }
        }
    }
}

/// Totals of one FASTSIM solve.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FastsimResult {
    /// Longitudinal force on the wheel Fx \[N\].
    pub fx: f64,
    /// Lateral force on the wheel Fy \[N\].
    pub fy: f64,
    /// Spin moment about z Mz [N m].
    pub mz: f64,
    /// Slipping share of the contact area [-], 0..=1.
    pub slip_fraction: f64,
    /// Friction power per rolling speed W/V = sum |p . s| dA \[N\] (= J/m).
    pub friction_power_per_speed: f64,
    /// The flexibilities used [m/Pa].
    pub flexibilities: Flexibilities,
    /// Weight of the single flexibility: 0 (three), 1 (one), or the blend.
    pub blend_weight: f64,
}

impl FastsimResult {
    /// Fx, Fy, Mz as [`CreepForces`], to overlay with other models.
    pub fn forces(&self) -> CreepForces {
        CreepForces {
            fx: self.fx,
            fy: self.fy,
            mz: self.mz,
        }
    }
}

/// What the geometry arrays were built for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct GeometryKey {
    nx: usize,
    ny: usize,
    a: f64,
    b: f64,
    normal_load: f64,
    bound: TractionBound,
}

/// Reusable FASTSIM workspace: the element map as struct-of-arrays.
///
/// Element k = j nx + i belongs to strip j (y increasing from -b) and is
/// the i-th from the leading edge. A second solve on the same grid,
/// ellipse, load and bound reuses the geometry and allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct FastsimSolver {
    key: Option<GeometryKey>,
    nx: usize,
    ny: usize,
    total_area: f64,
    peak_pressure: f64,
    pressure_scale: f64,
    friction: f64,
    slip_fraction: f64,
    strip_y: Vec<f64>,
    strip_dx: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    dx: Vec<f64>,
    dy: Vec<f64>,
    pressure: Vec<f64>,
    px: Vec<f64>,
    py: Vec<f64>,
    slip: Vec<u8>,
    sx: Vec<f64>,
    sy: Vec<f64>,
}

/// A read-only view of the last solve's element map (all slices have
/// length nx ny; empty before the first solve).
#[derive(Debug, Clone, Copy)]
pub struct FastsimMap<'a> {
    /// Elements per strip.
    pub nx: usize,
    /// Strips.
    pub ny: usize,
    /// Semi-axis along rolling a \[m\].
    pub a: f64,
    /// Lateral semi-axis b \[m\].
    pub b: f64,
    /// Friction coefficient mu [-].
    pub friction: f64,
    /// Peak of the (scaled) pressure used for the bound \[Pa\]: about p0
    /// (elliptic) or 4/3 p0 (parabolic).
    pub peak_pressure: f64,
    /// Slipping share of the area [-].
    pub slip_fraction: f64,
    /// Element centre x \[m\].
    pub x: &'a [f64],
    /// Element centre y \[m\].
    pub y: &'a [f64],
    /// Element length dx \[m\].
    pub dx: &'a [f64],
    /// Element width dy \[m\].
    pub dy: &'a [f64],
    /// Pressure p_n at the centre \[Pa\].
    pub pressure: &'a [f64],
    /// Traction on the wheel p_x \[Pa\].
    pub px: &'a [f64],
    /// Traction on the wheel p_y \[Pa\].
    pub py: &'a [f64],
    /// 1 where the element slips, 0 in adhesion.
    pub slip: &'a [u8],
    /// Slip s_x per unit rolling speed [-].
    pub sx: &'a [f64],
    /// Slip s_y per unit rolling speed [-].
    pub sy: &'a [f64],
}

impl FastsimMap<'_> {
    /// The map as CSV, one line per element: centre x, y \[m\], size dx, dy
    /// \[m\], pressure \[Pa\], traction px, py \[Pa\], slipping (0/1), slip per
    /// unit rolling speed sx, sy [-].
    pub fn to_csv(&self) -> String {
        let mut out = String::with_capacity(96 * (self.x.len() + 1));
        out.push_str("x_m,y_m,dx_m,dy_m,pressure_pa,px_pa,py_pa,slipping,sx,sy\n");
        for k in 0..self.x.len() {
            out.push_str(&format!(
                "{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e},{:e}\n",
                self.x[k],
                self.y[k],
                self.dx[k],
                self.dy[k],
                self.pressure[k],
                self.px[k] + 0.0,
                self.py[k] + 0.0,
                self.slip[k],
                self.sx[k] + 0.0,
                self.sy[k] + 0.0
            ));
        }
        out
    }

    /// The element whose rectangle holds the point (x, y) \[m\], if any.
    pub fn element_at(&self, x: f64, y: f64) -> Option<usize> {
        if self.ny == 0 || self.nx == 0 || !(x.is_finite() && y.is_finite()) {
            return None;
        }
        // Strips are of equal width 2b/ny from y = -b.
        let j = ((y + self.b) / (2.0 * self.b) * self.ny as f64).floor();
        if !(0.0..self.ny as f64).contains(&j) {
            return None;
        }
        let j = j as usize;
        let row = j * self.nx..(j + 1) * self.nx;
        row.clone()
            .find(|&k| (x - self.x[k]).abs() <= 0.5 * self.dx[k])
    }
}

/// One element of the march: the trial traction from the previous one,
/// saturated on the bound (Kalker 1982; Handbook eq. 4.33).
#[inline(always)]
fn element(
    prev: (f64, f64),
    dpx: f64,
    dpy: f64,
    bound: f64,
    lx_per_step: f64,
    ly_per_step: f64,
) -> (f64, f64, f64, f64, bool) {
    let tx = prev.0 + dpx;
    let ty = prev.1 + dpy;
    let t2 = tx * tx + ty * ty;
    if t2 > bound * bound {
        let k = bound / t2.sqrt();
        let (px, py) = (k * tx, k * ty);
        // s = L (p - p_trial) / step: zero in adhesion, opposed to p.
        (
            px,
            py,
            lx_per_step * (px - tx),
            ly_per_step * (py - ty),
            true,
        )
    } else {
        (tx, ty, 0.0, 0.0, false)
    }
}

/// Sums over the strips.
#[derive(Default)]
struct Totals {
    fx: f64,
    fy: f64,
    mz: f64,
    slip_area: f64,
    power: f64,
}

/// The element slices of one strip (all of length nx).
struct StripSlices<'a> {
    x: &'a [f64],
    pn: &'a [f64],
    px: &'a mut [f64],
    py: &'a mut [f64],
    sx: &'a mut [f64],
    sy: &'a mut [f64],
    slip: &'a mut [u8],
}

impl StripSlices<'_> {
    /// Checks the common length once, so that the march indexes without
    /// further bounds checks.
    fn len(&self) -> usize {
        let n = self.x.len();
        assert!(
            self.pn.len() == n
                && self.px.len() == n
                && self.py.len() == n
                && self.sx.len() == n
                && self.sy.len() == n
                && self.slip.len() == n
        );
        n
    }
}

/// The march along one strip, from the leading edge (Handbook eq. 4.33).
struct StripMarch {
    y: f64,
    dx: f64,
    half: f64,
    /// d p_x per unit travel, -(xi/L_x - phi y/L_spin).
    gx: f64,
    /// d p_y per unit travel is gy0 + gy1 x.
    gy0: f64,
    gy1: f64,
    mu: f64,
    /// L_x / dx and L_y / dx.
    lxs: f64,
    lys: f64,
    prev: (f64, f64),
    sum_px: f64,
    sum_py: f64,
    sum_xpy: f64,
    n_slip: u32,
    sum_pow: f64,
}

impl StripMarch {
    #[allow(clippy::too_many_arguments)]
    fn new(
        y: f64,
        dx: f64,
        xi: f64,
        phi: f64,
        gy0: f64,
        gy1: f64,
        mu: f64,
        l: &Flexibilities,
    ) -> Self {
        StripMarch {
            y,
            dx,
            half: 0.5 * dx,
            // Handbook eq. 4.27 with the sign for forces on the wheel.
            gx: -(xi / l.longitudinal - phi * y / l.spin),
            gy0,
            gy1,
            mu,
            lxs: l.longitudinal / dx,
            lys: l.lateral / dx,
            prev: (0.0, 0.0),
            sum_px: 0.0,
            sum_py: 0.0,
            sum_xpy: 0.0,
            n_slip: 0,
            sum_pow: 0.0,
        }
    }

    /// First element: half a step from the leading edge (p = 0), spin
    /// term at the middle of that step.
    #[inline(always)]
    fn first(&mut self, s: &mut StripSlices) {
        let x0 = s.x[0];
        let h = self.half;
        let (px, py, sx, sy, slipping) = element(
            (0.0, 0.0),
            self.gx * h,
            (self.gy0 + self.gy1 * (x0 + 0.5 * h)) * h,
            self.mu * s.pn[0],
            2.0 * self.lxs,
            2.0 * self.lys,
        );
        s.px[0] = px;
        s.py[0] = py;
        s.sx[0] = sx;
        s.sy[0] = sy;
        s.slip[0] = slipping as u8;
        self.sum_px = px;
        self.sum_py = py;
        self.sum_xpy = x0 * py;
        self.n_slip = slipping as u32;
        // Power of the half step with the step-mean traction p/2 (p_0 = 0):
        // -(p/2 . s) dx/2. `sum_pow` collects -((p_prev + p) . s) per full
        // step dx and is multiplied by dx/2 in `finish`, so this half step
        // enters as -(p . s)/2.
        self.sum_pow = -0.5 * (px * sx + py * sy);
        self.prev = (px, py);
    }

    /// Element i >= 1: a full step dx from the previous centre.
    #[inline(always)]
    fn step(&mut self, s: &mut StripSlices, i: usize) {
        let x = s.x[i];
        let (px, py, sx, sy, slipping) = element(
            self.prev,
            self.gx * self.dx,
            (self.gy0 + self.gy1 * (x + self.half)) * self.dx,
            self.mu * s.pn[i],
            self.lxs,
            self.lys,
        );
        s.px[i] = px;
        s.py[i] = py;
        s.sx[i] = sx;
        s.sy[i] = sy;
        s.slip[i] = slipping as u8;
        self.sum_px += px;
        self.sum_py += py;
        self.sum_xpy += x * py;
        self.n_slip += slipping as u32;
        // -((p_prev + p) . s): twice the step-mean traction times the slip.
        self.sum_pow -= (px + self.prev.0) * sx + (py + self.prev.1) * sy;
        self.prev = (px, py);
    }

    /// Adds the strip's forces, slip area and friction power.
    fn finish(&self, s: &StripSlices, l: &Flexibilities, dy: f64, t: &mut Totals) {
        let dx = self.dx;
        // Trailing half step to x = -a_j, where the bound is zero: the
        // traction drops to 0 and the stored elastic energy is released by
        // slip, -(p_mean . s) dx/2 with p_mean = p/2, s = w' - L p/(dx/2),
        // w' = -L g.
        let (px, py) = self.prev;
        let xm = s.x[s.x.len() - 1] - 0.25 * dx;
        let release = 0.25
            * dx
            * (px * self.gx * l.longitudinal + py * (self.gy0 + self.gy1 * xm) * l.lateral)
            + 0.5 * (l.longitudinal * px * px + l.lateral * py * py);
        let da = dx * dy;
        t.fx += self.sum_px * da;
        t.fy += self.sum_py * da;
        t.mz += (self.sum_xpy - self.y * self.sum_px) * da;
        t.slip_area += self.n_slip as f64 * da;
        t.power += 0.5 * self.sum_pow * da + release * dy;
    }
}

type Strip<'a> = (StripMarch, StripSlices<'a>);

fn march1(strip: Strip, l: &Flexibilities, dy: f64, t: &mut Totals) {
    let (mut m, mut s) = strip;
    let n = s.len();
    m.first(&mut s);
    for i in 1..n {
        m.step(&mut s, i);
    }
    m.finish(&s, l, dy, t);
}

fn march2(strips: [Strip; 2], l: &Flexibilities, dy: f64, t: &mut Totals) {
    let [(mut ma, mut sa), (mut mb, mut sb)] = strips;
    let n = sa.len();
    assert!(sb.len() == n);
    ma.first(&mut sa);
    mb.first(&mut sb);
    for i in 1..n {
        ma.step(&mut sa, i);
        mb.step(&mut sb, i);
    }
    ma.finish(&sa, l, dy, t);
    mb.finish(&sb, l, dy, t);
}

impl FastsimSolver {
    /// An empty workspace; buffers grow on the first solve.
    pub fn new() -> Self {
        Self::default()
    }

    /// Builds the element geometry and pressure when the grid, ellipse,
    /// load or bound changed.
    fn prepare(&mut self, input: &FastsimInput, options: &FastsimOptions) {
        let key = GeometryKey {
            nx: options.nx,
            ny: options.ny,
            a: input.ellipse.a,
            b: input.ellipse.b,
            normal_load: input.normal_load,
            bound: options.bound,
        };
        if self.key == Some(key) {
            return;
        }
        let (nx, ny) = (options.nx, options.ny);
        let (a, b) = (input.ellipse.a, input.ellipse.b);
        let n = nx * ny;
        for v in [
            &mut self.x,
            &mut self.y,
            &mut self.dx,
            &mut self.dy,
            &mut self.pressure,
            &mut self.px,
            &mut self.py,
            &mut self.sx,
            &mut self.sy,
        ] {
            v.clear();
            v.resize(n, 0.0);
        }
        self.slip.clear();
        self.slip.resize(n, 0);
        self.strip_y.clear();
        self.strip_dx.clear();
        let dy = 2.0 * b / ny as f64;
        // Peak pressure: Hertz p0 = 3N/(2 pi a b) (seed 001 eq. 1) or
        // Kalker's parabola 2N/(pi a b) (Kalker 1982).
        let peak = match options.bound {
            TractionBound::Elliptic => 1.5 * input.normal_load / (PI * a * b),
            TractionBound::Parabolic => 2.0 * input.normal_load / (PI * a * b),
        };
        let mut total_area = 0.0;
        let mut total_load = 0.0;
        for j in 0..ny {
            // Exactly antisymmetric in j <-> ny - 1 - j.
            let ty = ((2 * j + 1) as f64 - ny as f64) / ny as f64;
            let ey = 1.0 - ty * ty;
            let aj = a * ey.sqrt();
            let dxj = 2.0 * aj / nx as f64;
            self.strip_y.push(b * ty);
            self.strip_dx.push(dxj);
            let k0 = j * nx;
            let mut strip_load = 0.0;
            for i in 0..nx {
                let tx = (nx as f64 - (2 * i + 1) as f64) / nx as f64;
                let ex = 1.0 - tx * tx;
                // 1 - x^2/a^2 - y^2/b^2 = (1 - ty^2)(1 - tx^2) at the centre.
                let p = match options.bound {
                    TractionBound::Elliptic => peak * (ey * ex).sqrt(),
                    TractionBound::Parabolic => peak * ey * ex,
                };
                let k = k0 + i;
                self.x[k] = aj * tx;
                self.y[k] = b * ty;
                self.dx[k] = dxj;
                self.dy[k] = dy;
                self.pressure[k] = p;
                strip_load += p;
            }
            total_load += strip_load * dxj * dy;
            total_area += 2.0 * aj * dy;
        }
        // Scale so that the element pressures carry N exactly.
        let scale = input.normal_load / total_load;
        for p in &mut self.pressure {
            *p *= scale;
        }
        self.pressure_scale = scale;
        self.peak_pressure = peak * scale;
        self.total_area = total_area;
        self.nx = nx;
        self.ny = ny;
        self.key = Some(key);
    }

    /// Solves one FASTSIM case; the map stays in the workspace.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] for a bad option (`fastsim.nx`,
    /// `fastsim.ny`) or input (see [`FastsimInput::validate`]); the
    /// workspace then keeps the previous map.
    pub fn solve(
        &mut self,
        input: &FastsimInput,
        options: &FastsimOptions,
    ) -> Result<FastsimResult, InputError> {
        let options = options.validated()?;
        input.validate()?;
        Ok(self.solve_valid(input, &options))
    }

    fn solve_valid(&mut self, input: &FastsimInput, options: &FastsimOptions) -> FastsimResult {
        self.prepare(input, options);
        let (l, blend_weight) = flexibilities_for(input, options.flexibility);
        let Creepage {
            longitudinal: xi,
            lateral: eta,
            spin: phi,
        } = input.creepage;
        let mu = input.friction;
        let nx = self.nx;
        // Rates of change of the adhesive traction per unit of travel
        // (Handbook eq. 4.28, signs for forces on the wheel).
        let gy0 = -eta / l.lateral;
        let gy1 = -phi / l.spin;
        let dy = self.dy.first().copied().unwrap_or(0.0);
        let mut totals = Totals::default();
        let mut strips = self
            .x
            .chunks_exact(nx)
            .zip(self.pressure.chunks_exact(nx))
            .zip(self.px.chunks_exact_mut(nx))
            .zip(self.py.chunks_exact_mut(nx))
            .zip(self.sx.chunks_exact_mut(nx))
            .zip(self.sy.chunks_exact_mut(nx))
            .zip(self.slip.chunks_exact_mut(nx))
            .zip(self.strip_y.iter().zip(self.strip_dx.iter()))
            .map(|(((((((x, pn), px), py), sx), sy), slip), (&y, &dx))| {
                let march = StripMarch::new(y, dx, xi, phi, gy0, gy1, mu, &l);
                (
                    march,
                    StripSlices {
                        x,
                        pn,
                        px,
                        py,
                        sx,
                        sy,
                        slip,
                    },
                )
            });
        // Strips are independent: march two at a time so that the
        // latency of one strip's saturation (sqrt, division) overlaps the
        // other's work (measured 25 % faster than one at a time; four at a
        // time was slower, the state no longer fits the registers).
        while let Some(a) = strips.next() {
            match strips.next() {
                Some(b) => march2([a, b], &l, dy, &mut totals),
                None => march1(a, &l, dy, &mut totals),
            }
        }
        let Totals {
            fx,
            fy,
            mz,
            slip_area,
            power,
        } = totals;
        let slip_fraction = (slip_area / self.total_area).clamp(0.0, 1.0);
        self.friction = mu;
        self.slip_fraction = slip_fraction;
        FastsimResult {
            fx,
            fy,
            mz,
            slip_fraction,
            friction_power_per_speed: power,
            flexibilities: l,
            blend_weight,
        }
    }

    /// The element map of the last solve.
    pub fn map(&self) -> FastsimMap<'_> {
        let (a, b) = self.key.map(|k| (k.a, k.b)).unwrap_or((0.0, 0.0));
        FastsimMap {
            nx: self.nx,
            ny: self.ny,
            a,
            b,
            friction: self.friction,
            peak_pressure: self.peak_pressure,
            slip_fraction: self.slip_fraction,
            x: &self.x,
            y: &self.y,
            dx: &self.dx,
            dy: &self.dy,
            pressure: &self.pressure,
            px: &self.px,
            py: &self.py,
            slip: &self.slip,
            sx: &self.sx,
            sy: &self.sy,
        }
    }

    /// Number of elements nx ny of the last grid.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True before the first solve.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Element centres x \[m\].
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Element centres y \[m\].
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    /// Element lengths dx \[m\].
    pub fn dx(&self) -> &[f64] {
        &self.dx
    }
    /// Element widths dy \[m\].
    pub fn dy(&self) -> &[f64] {
        &self.dy
    }
    /// Pressures p_n at the centres \[Pa\].
    pub fn pressure(&self) -> &[f64] {
        &self.pressure
    }
    /// Tractions on the wheel p_x \[Pa\].
    pub fn px(&self) -> &[f64] {
        &self.px
    }
    /// Tractions on the wheel p_y \[Pa\].
    pub fn py(&self) -> &[f64] {
        &self.py
    }
    /// Slip flags (1 slip, 0 adhesion).
    pub fn slipping(&self) -> &[u8] {
        &self.slip
    }
    /// Slip s_x per unit rolling speed [-].
    pub fn sx(&self) -> &[f64] {
        &self.sx
    }
    /// Slip s_y per unit rolling speed [-].
    pub fn sy(&self) -> &[f64] {
        &self.sy
    }
    /// The factor applied to the centre pressures so that they sum to N
    /// (1 + O(n^-1.5); 0 before the first solve).
    pub fn pressure_scale(&self) -> f64 {
        self.pressure_scale
    }
}

/// One point of a saturation curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FastsimCurvePoint {
    /// The factor applied to the input creepage [-].
    pub scale: f64,
    /// The creepage solved (input creepage times `scale`).
    pub creepage: Creepage,
    /// The totals.
    pub result: FastsimResult,
}

/// A saturation curve: FASTSIM at the creepages `input.creepage * s` for
/// each s in `scales`, reusing the workspace (the geometry is built once;
/// the map holds the last point).
///
/// ```
/// use railcontact::creepage::Creepage;
/// use railcontact::fastsim::{fastsim_curve, FastsimInput, FastsimOptions, FastsimSolver};
/// use railcontact::hertz::ContactEllipse;
/// use railcontact::kalker::kalker_coefficients_tabulated;
/// let input = FastsimInput {
///     shear_modulus: 8.2e10,
///     ellipse: ContactEllipse::new(0.006, 0.006).unwrap(),
///     kalker: kalker_coefficients_tabulated(1.0, 0.25).unwrap(),
///     normal_load: 1e5,
///     friction: 0.3,
///     creepage: Creepage::new(1e-2, 0.0, 0.0).unwrap(),
/// };
/// let scales: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
/// let mut solver = FastsimSolver::new();
/// let curve = fastsim_curve(&mut solver, &input, &FastsimOptions::default(), &scales).unwrap();
/// assert_eq!(curve.len(), 11);
/// assert!(curve[10].result.fx.abs() <= 0.3 * 1e5);
/// ```
///
/// # Errors
/// As [`FastsimSolver::solve`]; also [`InputError::OutOfRange`] naming
/// `curve.points` for more than 100000 scales, or `curve.scales[i]` when a
/// scale is not finite or takes a creepage out of its range.
pub fn fastsim_curve(
    solver: &mut FastsimSolver,
    input: &FastsimInput,
    options: &FastsimOptions,
    scales: &[f64],
) -> Result<Vec<FastsimCurvePoint>, InputError> {
    let options = options.validated()?;
    input.validate()?;
    if scales.len() > MAX_CURVE_POINTS {
        return Err(out_of_range(
            "curve.points",
            scales.len() as f64,
            "at most 100000 points",
        ));
    }
    let c = input.creepage;
    let mut creepages = Vec::with_capacity(scales.len());
    for (i, &s) in scales.iter().enumerate() {
        let scaled = Creepage {
            longitudinal: c.longitudinal * s,
            lateral: c.lateral * s,
            spin: c.spin * s,
        };
        if !s.is_finite() || scaled.validated().is_err() {
            return Err(InputError::OutOfRange {
                field: format!("curve.scales[{i}]").into(),
                value: s,
                allowed: "finite, keeping -1 <= xi, eta <= 1 and |phi| <= 1000 rad/m".into(),
            });
        }
        creepages.push(scaled);
    }
    let mut point_input = *input;
    Ok(scales
        .iter()
        .zip(creepages)
        .map(|(&scale, creepage)| {
            point_input.creepage = creepage;
            FastsimCurvePoint {
                scale,
                creepage,
                result: solver.solve_valid(&point_input, &options),
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kalker::kalker_coefficients_tabulated;

    fn input(xi: f64, eta: f64, phi: f64) -> FastsimInput {
        FastsimInput {
            shear_modulus: 8.2e10,
            ellipse: ContactEllipse::new(0.006, 0.006).unwrap(),
            kalker: kalker_coefficients_tabulated(1.0, 0.25).unwrap(),
            normal_load: 1e5,
            friction: 0.3,
            creepage: Creepage {
                longitudinal: xi,
                lateral: eta,
                spin: phi,
            },
        }
    }

    fn opts(nx: usize, ny: usize) -> FastsimOptions {
        FastsimOptions {
            nx,
            ny,
            ..FastsimOptions::default()
        }
    }

    #[test]
    fn grid_sizes_zero_or_above_1000_name_the_option() {
        let mut s = FastsimSolver::new();
        let i = input(1e-3, 0.0, 0.0);
        assert_eq!(s.solve(&i, &opts(0, 10)).unwrap_err().field(), "fastsim.nx");
        assert_eq!(
            s.solve(&i, &opts(10, 1001)).unwrap_err().field(),
            "fastsim.ny"
        );
        assert!(s.solve(&i, &opts(1000, 1)).is_ok());
        assert!(s.solve(&i, &opts(1, 1000)).is_ok());
    }

    #[test]
    fn nan_creepage_and_nonpositive_friction_are_typed_errors() {
        let mut s = FastsimSolver::new();
        let o = FastsimOptions::default();
        let e = s.solve(&input(f64::NAN, 0.0, 0.0), &o).unwrap_err();
        assert_eq!(e.field(), "creepage.longitudinal");
        let e = s.solve(&input(0.0, 0.0, f64::INFINITY), &o).unwrap_err();
        assert_eq!(e.field(), "creepage.spin");
        for mu in [0.0, -0.1, f64::NAN] {
            let mut i = input(1e-3, 0.0, 0.0);
            i.friction = mu;
            assert_eq!(s.solve(&i, &o).unwrap_err().field(), "friction");
        }
        let mut i = input(1e-3, 0.0, 0.0);
        i.kalker.c23 = 0.0;
        assert_eq!(s.solve(&i, &o).unwrap_err().field(), "kalker.c23");
        i = input(1e-3, 0.0, 0.0);
        i.ellipse.b = f64::NAN;
        assert_eq!(s.solve(&i, &o).unwrap_err().field(), "contact.b");
        i = input(1e-3, 0.0, 0.0);
        i.shear_modulus = -1.0;
        assert_eq!(
            s.solve(&i, &o).unwrap_err().field(),
            "material.shear_modulus"
        );
        i = input(1e-3, 0.0, 0.0);
        i.normal_load = 0.0;
        assert_eq!(s.solve(&i, &o).unwrap_err().field(), "normal_load");
    }

    #[test]
    fn zero_creepage_gives_zero_everything() {
        for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
            let mut s = FastsimSolver::new();
            let o = FastsimOptions {
                flexibility,
                ..FastsimOptions::default()
            };
            let r = s.solve(&input(0.0, 0.0, 0.0), &o).unwrap();
            assert_eq!((r.fx, r.fy, r.mz), (0.0, 0.0, 0.0));
            assert_eq!(r.slip_fraction, 0.0);
            assert_eq!(r.friction_power_per_speed, 0.0);
            assert!(r.flexibilities.longitudinal.is_finite());
        }
    }

    #[test]
    fn element_at_finds_the_element_under_a_point_and_nothing_outside() {
        let mut s = FastsimSolver::new();
        let input = FastsimInput {
            shear_modulus: 8.2e10,
            ellipse: ContactEllipse::new(0.006, 0.004).unwrap(),
            kalker: kalker_coefficients_tabulated(0.7, 0.25).unwrap(),
            normal_load: 1e5,
            friction: 0.3,
            creepage: Creepage::new(1e-3, 0.0, 0.0).unwrap(),
        };
        s.solve(
            &input,
            &FastsimOptions {
                nx: 10,
                ny: 8,
                ..FastsimOptions::default()
            },
        )
        .unwrap();
        let m = s.map();
        for k in [0, 17, 79] {
            assert_eq!(m.element_at(m.x[k], m.y[k]), Some(k));
        }
        assert_eq!(m.element_at(0.0061, 0.0), None);
        assert_eq!(m.element_at(0.0, -0.0041), None);
        assert_eq!(m.element_at(f64::NAN, 0.0), None);
        let csv = m.to_csv();
        assert_eq!(csv.lines().count(), 81);
        assert!(!csv.contains("NaN") && !csv.contains("inf"));
    }

    #[test]
    fn second_solve_on_same_grid_reuses_buffers() {
        let mut s = FastsimSolver::new();
        let o = opts(30, 20);
        s.solve(&input(1e-3, 0.0, 0.0), &o).unwrap();
        let (px_ptr, x_ptr) = (s.px().as_ptr(), s.x().as_ptr());
        s.solve(&input(2e-3, 1e-4, 0.2), &o).unwrap();
        assert_eq!(s.px().as_ptr(), px_ptr);
        assert_eq!(s.x().as_ptr(), x_ptr);
        assert_eq!(s.len(), 600);
        assert_eq!(s.map().slip.len(), 600);
    }

    #[test]
    fn huge_creepage_saturates_at_mu_n_without_nan() {
        let mut s = FastsimSolver::new();
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let o = FastsimOptions {
                bound,
                ..opts(7, 3)
            };
            let r = s.solve(&input(1.0, -1.0, 1000.0), &o).unwrap();
            let f = r.fx.hypot(r.fy);
            assert!(f.is_finite() && f <= 0.3e5 * (1.0 + 1e-12), "{f}");
            assert!(r.slip_fraction > 0.9);
        }
    }

    #[test]
    fn extreme_ellipses_loads_and_friction_stay_finite() {
        let mut s = FastsimSolver::new();
        for (a, b) in [(1e-6, 1.0), (1.0, 1e-6), (1e-6, 1e-6), (1.0, 1.0)] {
            for (n, mu) in [(1e-3, 1e-9), (1e7, 2.0)] {
                for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
                    let mut i = input(0.5, -0.3, 700.0);
                    i.ellipse = ContactEllipse { a, b };
                    i.normal_load = n;
                    i.friction = mu;
                    let o = FastsimOptions {
                        flexibility,
                        ..opts(9, 4)
                    };
                    let r = s.solve(&i, &o).unwrap();
                    for v in [
                        r.fx,
                        r.fy,
                        r.mz,
                        r.slip_fraction,
                        r.friction_power_per_speed,
                    ] {
                        assert!(v.is_finite(), "{a} {b} {n} {mu} {flexibility:?}: {r:?}");
                    }
                    assert!(r.fx.hypot(r.fy) <= mu * n * (1.0 + 1e-9));
                }
            }
        }
    }

    #[test]
    fn pressure_sums_to_the_load_and_scale_is_near_one() {
        let mut s = FastsimSolver::new();
        s.solve(&input(1e-3, 0.0, 0.0), &opts(100, 100)).unwrap();
        let m = s.map();
        let load: f64 = (0..s.len())
            .map(|k| m.pressure[k] * m.dx[k] * m.dy[k])
            .sum();
        assert!((load - 1e5).abs() < 1e-8 * 1e5);
        assert!(
            (s.pressure_scale() - 0.99964).abs() < 1e-5,
            "{}",
            s.pressure_scale()
        );
    }

    #[test]
    fn options_deserialise_with_defaults_and_snake_case() {
        let o: FastsimOptions =
            serde_json::from_str(r#"{"nx": 20, "bound": "parabolic", "flexibility": "blended"}"#)
                .unwrap();
        assert_eq!(o.nx, 20);
        assert_eq!(o.ny, 50);
        assert_eq!(o.bound, TractionBound::Parabolic);
        assert_eq!(o.flexibility, Flexibility::Blended);
        assert!(serde_json::from_str::<FastsimOptions>(r#"{"nz": 1}"#).is_err());
    }

    #[test]
    fn curve_rejects_a_scale_that_leaves_the_creepage_range() {
        let mut s = FastsimSolver::new();
        let e = fastsim_curve(
            &mut s,
            &input(0.5, 0.0, 0.0),
            &FastsimOptions::default(),
            &[1.0, 3.0],
        )
        .unwrap_err();
        assert_eq!(e.field(), "curve.scales[1]");
        let e = fastsim_curve(
            &mut s,
            &input(0.5, 0.0, 0.0),
            &FastsimOptions::default(),
            &[f64::NAN],
        )
        .unwrap_err();
        assert_eq!(e.field(), "curve.scales[0]");
    }
}
