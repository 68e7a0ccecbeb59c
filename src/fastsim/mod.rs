//! Kalker's FASTSIM: the simplified theory of rolling contact on an
//! elliptic contact, with the totals (Fx, Fy, Mz, slip fraction, friction
//! power) and the per-element map of tractions and slip.
//!
//! Sources: J.J. Kalker, "A fast algorithm for the simplified theory of
//! rolling contact", Vehicle System Dynamics 11 (1982) 1-13; the Handbook
//! of Railway Vehicle Dynamics, ch. 4, sec. H (seed 000, eqs. 4.27-4.33);
//! for the blended flexibility the CONTACT program of E.A.H. Vollebregt
//! (Vtech CMCC, Apache-2.0), module `m_hertz`, subroutine `simpflex`
//! (see [`Flexibility::Blended`]); for Modified FASTSIM Spiryagin, Polach
//! & Cole, Vehicle System Dynamics 51(11) (2013) 1765-1783, as CONTACT's
//! `m_solvpt` implements it (see [`SlopeReduction`]).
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
//! - the map (see [`crate::map::GridMethod::map`]): per element centre (x, y), size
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
//! # Modified FASTSIM
//!
//! [`SlopeReduction`] (`fastsim.modified`): Spiryagin, Polach & Cole,
//! Vehicle System Dynamics 51(11) (2013) 1765-1783, as CONTACT implements
//! it (`fastsim_params`, `modif_fastsim` in m_solvpt.f90): the
//! flexibilities divided by k(eps), and optionally a friction falling
//! with the slip velocity ([`FallingFriction`]), evaluated once per case
//! at w = V |(xi, eta)| and used in eps and in the traction bound. Against
//! CONTACT's published example `tractcurv`, 4th series (Eurosprinter,
//! N = 106.7 kN, a = 6.304, b = 12.61 mm, k0 = 0.54, alpha_inf = 0.02,
//! beta = 0.62, mu = 0.1368 + 0.2232 2^(-w / 0.99 m/s), V = 10 m/s,
//! parabolic bound; this crate on 44 x 40 elements, CONTACT on its 48 x 44
//! rectangle), Fx / (mu0 N) and k:
//!
//! | xi | CONTACT | here | CONTACT k | k here |
//! |---:|---:|---:|---:|---:|
//! | 1e-5 | -0.003526 | -0.003415 | 0.5391 | 0.5391 |
//! | 0.002 | -0.4388 | -0.4285 | 0.4064 | 0.4070 |
//! | 0.004 | -0.6224 | -0.6106 | 0.3256 | 0.3263 |
//! | 0.010 | -0.7979 | -0.7887 | 0.2035 | 0.2041 |
//! | 0.022 (peak) | -0.8451 | -0.8397 | 0.1158 | 0.1163 |
//! | 0.050 | -0.7999 | -0.7976 | 0.05787 | 0.0581 |
//! | 0.100 | -0.6874 | -0.6871 | 0.03169 | 0.0318 |
//! | 0.250 | -0.4877 | -0.4877 | 0.01690 | 0.0169 |
//!
//! In full slip (xi >= 0.125) the two agree to 2e-4 (CONTACT's printed
//! digits); before it this crate is up to 1.4 % of the peak below
//! CONTACT, whose own grid puts its all-adhesion point 3.2 % above the
//! continuum value of its inputs (a whole first step per row); this
//! crate's 44 x 40 result is within 0.02 % of the peak of its 200 x 200
//! one. Both peak at xi = 0.022 and fall alike
//! (`tests/fastsim_reference.rs::modified_fastsim_follows_contact_tractcurv`,
//! data in `tests/data/contact_tractcurv_modified_fastsim.csv`).
//!
//! # Speed
//!
//! The totals keep no per-element array: each strip is marched from the
//! leading edge with the element centres and pressures computed from two
//! column tables (the centre over a_j and the pressure shape, nx values)
//! and the strip tables (ny values), so a solve touches O(nx + ny) memory
//! and allocates nothing once the tables exist. The element map is
//! marched again, with the same arithmetic, only when
//! [`crate::map::GridMethod::map`] asks for it (the map panel,
//! `railcontact map`); [`FastsimSolver::march_strip`] marches one strip
//! of the last solve for methods built on FASTSIM strip by strip. The
//! tables are rebuilt only when the grid, ellipse, load or bound change,
//! so a saturation curve ([`fastsim_curve`]) only marches. An adhering
//! element costs no division and no square root (the adhesion test uses
//! the squared bound from its own table); strips are marched eight at a
//! time for instruction-level parallelism (a slipping element's square
//! root and division lie on the chain from element to element), two per
//! instruction in WebAssembly's SIMD and x86-64's SSE2, with the same
//! bits as one at a time.
//!
//! Measured (release profile, partial-slip reference case, a 2-core
//! machine shared with other jobs, so the numbers carry 20 to 30 %
//! noise): criterion medians at load 1.3, with the strips in lane pairs,
//! 19.6 us on 100 x 100 (2.0 ns per element), 1.74 ms on 1000 x 1000
//! (1.7 ns), 0.56 ms for a 100-point saturation curve on 40 x 40 (3.5
//! ns: more elements slip); before the lane pairs, at load 3.5 to 5.5,
//! 33 us, 3.3 ms and 1.02 ms (57 us on 100 x 100 with per-element
//! arrays). The whole CLI (`railcontact eval`, `fastsim` 1000 x 1000)
//! took 6 ms and 14 MB resident, against 70 ms and 73 MB with the
//! per-element arrays (medians of 15 interleaved runs); `make bench`
//! prints its marginal cost per element.
//!
//! The totals differ from the march with per-element arrays by the
//! rounding of the reordered products only (at most 7e-16 relative to
//! |F| over 288 cases, slip fractions equal): the pressure is the
//! product of the strip and column factors instead of one square root of
//! their product, the spin increment of p_y is c0 + c1 t instead of
//! (gy0 + gy1 (x + dx/2)) dx, and the moment arm a_j multiplies the
//! strip's sum of t p_y instead of each element.
//!
//! # Example
//!
//! ```
//! use railcontact::contact::Contact;
//! use railcontact::creepage::Creepage;
//! use railcontact::fastsim::{FastsimOptions, FastsimSolver};
//! use railcontact::hertz::ContactEllipse;
//! use railcontact::map::GridMethod;
//! use railcontact::material::Material;
//!
//! let material = Material::from_shear(8.2e10, 0.25).unwrap();
//! let ellipse = ContactEllipse::new(0.006, 0.006).unwrap();
//! let contact = Contact::new(material, ellipse, 1e5, 0.3).unwrap();
//! let creepage = Creepage::new(1e-6, 0.0, 0.0).unwrap();
//! let mut solver = FastsimSolver::new();
//! let r = solver.solve(&contact, &creepage, &FastsimOptions::default()).unwrap();
//! // Tiny creepage: linear theory, Fx = -G c^2 c11 xi = -12.162 N (the
//! // 50 strips add 1/(2 ny^2) = 2e-4).
//! assert!((r.fx + 12.162).abs() < 3e-3);
//! assert_eq!(r.fy, 0.0);
//! assert_eq!(r.slip_fraction, 0.0);
//! ```

mod curve;
mod flexibility;
mod march;

pub use curve::{fastsim_curve, FastsimCurvePoint, MAX_CURVE_POINTS};
pub use flexibility::{
    flexibilities_for, flexibilities_for_options, flexibilities_kalker, slope_reduction_factor,
    Flexibilities, OptionFlexibilities,
};
pub use march::{FastsimSolver, StripElement, StripSink, StripTotals};

use crate::creepage::Creepage;
use crate::error::InputError;
use crate::fmath::Libm;
use crate::limits;
use crate::linear::CreepForces;
use crate::map::CheckedOptions;
use serde::{Deserialize, Serialize};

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
    /// f = sqrt((xi^2 + eta^2) / (ch_xi^2 + ch_eta^2)),
    /// ch_xi = mu N/(G c^2 c11), ch_eta = mu N/(G c^2 c22) (mu the case's
    /// friction, also under a falling friction law): the weight counts
    /// the longitudinal and lateral creepages only (as `simpflex` does);
    /// the spin enters through L_c. Checked against CONTACT's published
    /// blended flexibilities for its `fastsim` example (a = 8, b = 4 mm,
    /// eta = -6.25e-4, phi = 0.625 rad/m) in
    /// `tests/fastsim_reference.rs::blended_flexibilities_match_contact_example`.
    Blended,
}

/// Modified FASTSIM (Spiryagin, Polach & Cole, "Creep force modelling for
/// rail traction vehicles based on the Fastsim algorithm", Vehicle System
/// Dynamics 51(11) (2013) 1765-1783), the `fastsim.modified` section of a
/// case: every flexibility is divided by
///
/// ```text
/// k = k0 (alpha_inf + (1 - alpha_inf) / (1 + beta eps)),
/// eps = k0 G pi a b c11 s / (4 mu N),   s = |(xi, eta_c)|,
/// eta_c = eta + phi a  if |eta + phi a| > |eta|, else eta
/// ```
///
/// eps is Polach's gradient of the tangential stress in the area of
/// adhesion (Polach 1999/2005, with Polach's combined creepage for spin),
/// scaled by k0, as CONTACT's `fastsim_params` (m_solvpt.f90) evaluates it
/// for the paper's method; the paper itself could not be read here.
/// k0 = 1, alpha_inf = 1 (the defaults) give plain FASTSIM exactly.
///
/// # Velocity-dependent friction
///
/// The method pairs the slope reduction with a friction coefficient that
/// falls with the slip velocity. As CONTACT's `fastsim_params` does, the
/// friction is evaluated once per case, at the total absolute rigid slip
/// w = V |(xi, eta)| (V the case's `speed`), and that one mu is used both
/// in eps and in FASTSIM's traction bound mu p at every element
/// ([`FallingFriction`], Polach's form; absent: the case's constant
/// friction). Along a creep curve mu then depends on the creepage, which
/// gives the falling branch after the peak.
///
/// Published parameter set: CONTACT's example `tractcurv` (Eurosprinter
/// locomotive, its 4th series) uses k0 = 0.54, alpha_inf = 0.02,
/// beta = 0.62 with the exponential law mu = 0.1368 + 0.2232 2^(-w/0.99 m/s),
/// i.e. mu0 = 0.36, A = 0.38, B = ln 2 / 0.99 = 0.7002 s/m (CONTACT's
/// SABSH1 is the half-value velocity: its law is
/// FKIN + FEXP1 exp(-ln 2 w / SABSH1), `fric_veldep_mu_steady`); its user
/// guide quotes beta = 0.64 "as specified in" the paper. The paper's own
/// dry and wet sets could not be checked here. This crate's curve against
/// CONTACT's printed one: `tests/fastsim_reference.rs`
/// (`modified_fastsim_follows_contact_tractcurv`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SlopeReduction {
    /// Initial reduction k0 at small creepage, 0 < k0 <= 1 (default 1).
    pub k0: f64,
    /// k_inf / k0 at large creepage, 0 <= alpha_inf <= 1 (default 1).
    pub alpha_inf: f64,
    /// How fast k falls with eps, 0 <= beta <= 1000 (default 0).
    pub beta: f64,
    /// The friction's fall with the slip velocity (absent: constant
    /// friction, the case's `friction`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub falling_friction: Option<FallingFriction>,
    /// The rolling speed V [m/s] of the slip velocity w = V |(xi, eta)|.
    /// Not a field of the section: [`crate::case::Case::resolve`] copies
    /// the case's `speed` here (default 20 m/s, the case's default).
    #[serde(skip)]
    pub speed: f64,
}

/// Polach's falling friction mu(w) = mu0 [(1 - A) exp(-B w) + A] (Polach,
/// Wear 258 (2005) 992-1000, as `laws.polach2005`), mu0 the case's
/// `friction`, w the slip velocity [m/s]: the
/// `fastsim.modified.falling_friction` section, both fields required.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FallingFriction {
    /// A = mu_inf / mu0, 0.01 <= A <= 1 (1: constant friction).
    pub a_ratio: f64,
    /// B [s/m], 0 <= B <= 100 (0: constant friction).
    pub b: f64,
}

impl FallingFriction {
    /// The friction at slip velocity `w` [m/s] for static friction `mu0`:
    /// mu0 at w = 0, falling towards A mu0.
    pub fn friction(&self, mu0: f64, w: f64) -> f64 {
        mu0 * ((1.0 - self.a_ratio) * (-self.b * w).exp_libm() + self.a_ratio)
    }
}

impl Default for SlopeReduction {
    fn default() -> Self {
        SlopeReduction {
            k0: limits::MODIFIED_K0.default_value(),
            alpha_inf: limits::MODIFIED_ALPHA_INF.default_value(),
            beta: limits::MODIFIED_BETA.default_value(),
            falling_friction: None,
            speed: limits::SPEED.default_value(),
        }
    }
}

impl SlopeReduction {
    /// Checks the ranges (via [`limits`]).
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `fastsim.modified.k0`,
    /// `fastsim.modified.alpha_inf`, `fastsim.modified.beta`,
    /// `fastsim.modified.falling_friction.a_ratio` or
    /// `fastsim.modified.falling_friction.b`, or `speed`.
    pub fn validated(self) -> Result<Self, InputError> {
        limits::MODIFIED_K0.check(self.k0)?;
        limits::MODIFIED_ALPHA_INF.check(self.alpha_inf)?;
        limits::MODIFIED_BETA.check(self.beta)?;
        if let Some(f) = self.falling_friction {
            limits::MODIFIED_A_RATIO.check(f.a_ratio)?;
            limits::MODIFIED_B.check(f.b)?;
        }
        limits::SPEED.check(self.speed)?;
        Ok(self)
    }

    /// The friction coefficient the method uses for `creepage` on a
    /// contact of friction `mu0`: mu0 without a falling law, else the law
    /// at the total absolute rigid slip w = V |(xi, eta)| (as CONTACT's
    /// `fastsim_params`; the spin does not enter w).
    pub fn friction(&self, mu0: f64, creepage: &Creepage) -> f64 {
        match self.falling_friction {
            None => mu0,
            Some(f) => {
                let w = self.speed * creepage.longitudinal.hypot_libm(creepage.lateral);
                f.friction(mu0, w)
            }
        }
    }
}

/// Grid and model options of FASTSIM (the `fastsim` section of a case).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
    /// Modified FASTSIM's flexibility reduction (absent: plain FASTSIM).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modified: Option<SlopeReduction>,
}

impl Default for FastsimOptions {
    fn default() -> Self {
        FastsimOptions {
            nx: limits::FASTSIM_NX.default_count(),
            ny: limits::FASTSIM_NY.default_count(),
            bound: TractionBound::Elliptic,
            flexibility: Flexibility::Three,
            modified: None,
        }
    }
}

impl CheckedOptions for FastsimOptions {
    /// Checks the grid sizes.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming `fastsim.nx` or `fastsim.ny` when
    /// 0 or above 1000.
    fn validated(self) -> Result<Self, InputError> {
        limits::FASTSIM_NX.check_count(self.nx)?;
        limits::FASTSIM_NY.check_count(self.ny)?;
        if let Some(m) = self.modified {
            m.validated()?;
        }
        Ok(self)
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
    /// Modified FASTSIM's factor k the flexibilities were divided by (1
    /// for plain FASTSIM).
    pub reduction_factor: f64,
    /// The friction coefficient of the traction bound [-]: the contact's,
    /// or Modified FASTSIM's falling friction at this creepage.
    pub friction_used: f64,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::Contact;
    use crate::creepage::Creepage;
    use crate::hertz::ContactEllipse;
    use crate::kalker::kalker_coefficients_tabulated;
    use crate::map::GridMethod;
    use crate::material::Material;

    /// Kalker's b/a = 1, nu = 1/4 coefficients on any ellipse (so that
    /// the extreme ellipses need no coefficients of their own).
    fn contact_with(a: f64, b: f64, n: f64, mu: f64) -> Contact {
        let m = Material::from_shear(8.2e10, 0.25).unwrap();
        let k = kalker_coefficients_tabulated(1.0, 0.25).unwrap();
        Contact::with_coefficients(m, ContactEllipse::new(a, b).unwrap(), k, n, mu).unwrap()
    }

    fn contact() -> Contact {
        contact_with(0.006, 0.006, 1e5, 0.3)
    }

    fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
        Creepage::new(xi, eta, phi).unwrap()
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
        let (c, w) = (contact(), creep(1e-3, 0.0, 0.0));
        assert_eq!(
            s.solve(&c, &w, &opts(0, 10)).unwrap_err().field(),
            "fastsim.nx"
        );
        assert_eq!(
            s.solve(&c, &w, &opts(10, 1001)).unwrap_err().field(),
            "fastsim.ny"
        );
        assert!(s.solve(&c, &w, &opts(1000, 1)).is_ok());
        assert!(s.solve(&c, &w, &opts(1, 1000)).is_ok());
    }

    /// The checks of the former FASTSIM input now live in `Creepage::new`
    /// and `Contact::new` / `Contact::with_coefficients`.
    #[test]
    fn nan_creepage_and_nonpositive_friction_are_typed_errors() {
        let e = Creepage::new(f64::NAN, 0.0, 0.0).unwrap_err();
        assert_eq!(e.field(), "creepage.longitudinal");
        let e = Creepage::new(0.0, 0.0, f64::INFINITY).unwrap_err();
        assert_eq!(e.field(), "creepage.spin");
        let (m, e) = (*contact().material(), *contact().ellipse());
        for mu in [0.0, -0.1, f64::NAN] {
            let err = Contact::new(m, e, 1e5, mu).unwrap_err();
            assert_eq!(err.field(), "friction");
        }
        let mut k = *contact().kalker();
        k.c11 = 0.0;
        let err = Contact::with_coefficients(m, e, k, 1e5, 0.3).unwrap_err();
        assert_eq!(err.field(), "kalker.c11");
        let bad = ContactEllipse {
            a: 0.006,
            b: f64::NAN,
        };
        let err = Contact::new(m, bad, 1e5, 0.3).unwrap_err();
        assert_eq!(err.field(), "contact.semi_axes.b");
        let g = Material {
            shear_modulus: -1.0,
            ..m
        };
        let err = Contact::new(g, e, 1e5, 0.3).unwrap_err();
        assert_eq!(err.field(), "material.shear_modulus");
        let err = Contact::new(m, e, 0.0, 0.3).unwrap_err();
        assert_eq!(err.field(), "normal_load");
    }

    #[test]
    fn zero_creepage_gives_zero_everything() {
        for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
            let mut s = FastsimSolver::new();
            let o = FastsimOptions {
                flexibility,
                ..FastsimOptions::default()
            };
            let r = s.solve(&contact(), &creep(0.0, 0.0, 0.0), &o).unwrap();
            assert_eq!((r.fx, r.fy, r.mz), (0.0, 0.0, 0.0));
            assert_eq!(r.slip_fraction, 0.0);
            assert_eq!(r.friction_power_per_speed, 0.0);
            assert!(r.flexibilities.longitudinal.is_finite());
        }
    }

    #[test]
    fn element_at_finds_the_element_under_a_point_and_nothing_outside() {
        let mut s = FastsimSolver::new();
        let c = contact_with(0.006, 0.004, 1e5, 0.3);
        s.solve(&c, &creep(1e-3, 0.0, 0.0), &opts(10, 8)).unwrap();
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
        s.solve(&contact(), &creep(1e-3, 0.0, 0.0), &o).unwrap();
        let (px_ptr, x_ptr) = (s.map().px.as_ptr(), s.map().x.as_ptr());
        s.solve(&contact(), &creep(2e-3, 1e-4, 0.2), &o).unwrap();
        assert_eq!(s.map().px.as_ptr(), px_ptr);
        assert_eq!(s.map().x.as_ptr(), x_ptr);
        assert_eq!(s.map().len(), 600);
        assert!(s.map().is_consistent());
    }

    /// The totals march keeps no element; the map and the strip entry
    /// point march again with the same arithmetic, so they reproduce the
    /// totals exactly (same operations, same order).
    #[test]
    fn map_and_strip_march_reproduce_the_totals_of_the_solve() {
        let mut s = FastsimSolver::new();
        let c = contact_with(0.006, 0.004, 1e5, 0.3);
        // Strip counts that take every block of the solve's march (eight,
        // four, two and one strips at a time; see `march_block`).
        for (nx, ny) in [(31, 17), (40, 40), (1, 3), (12, 15), (9, 6), (5, 1)] {
            let r = s.solve(&c, &creep(1e-3, 5e-4, 0.3), &opts(nx, ny)).unwrap();
            assert!(r.slip_fraction > 0.0 || nx == 1 || ny == 1);
            assert_eq!(s.strips(), ny);
            let (mut fx, mut fy, mut mz, mut pow, mut area) = (0.0, 0.0, 0.0, 0.0, 0.0);
            let mut count = 0;
            for j in 0..ny {
                let t = s.march_strip(j, &mut |_: usize, e: &StripElement| {
                    assert!(e.pressure > 0.0 && e.px.is_finite());
                    count += 1;
                });
                (fx, fy, mz, pow, area) = (
                    fx + t.fx,
                    fy + t.fy,
                    mz + t.mz,
                    pow + t.power,
                    area + t.slip_area,
                );
            }
            assert_eq!(count, nx * ny);
            // Strip order is the solve's summation order: equal bits.
            assert_eq!(
                (fx, fy, mz, pow),
                (r.fx, r.fy, r.mz, r.friction_power_per_speed)
            );
            let m = s.map();
            assert_eq!(m.len(), nx * ny);
            let da = |k: usize| m.dx[k] * m.dy[k];
            let mfx: f64 = (0..m.len()).map(|k| m.px[k] * da(k)).sum();
            let slip: f64 = (0..m.len()).map(|k| m.slip[k] as f64 * da(k)).sum();
            assert!((mfx - r.fx).abs() < 1e-12 * r.fx.abs(), "{mfx} {}", r.fx);
            assert!((slip - area).abs() < 1e-12 * area.max(1e-30));
            assert_eq!(m.slip_fraction, r.slip_fraction);
        }
    }

    #[test]
    fn huge_creepage_saturates_at_mu_n_without_nan() {
        let mut s = FastsimSolver::new();
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let o = FastsimOptions {
                bound,
                ..opts(7, 3)
            };
            let r = s.solve(&contact(), &creep(1.0, -1.0, 1000.0), &o).unwrap();
            let f = r.fx.hypot(r.fy);
            assert!(f.is_finite() && f <= 0.3e5 * (1.0 + 1e-12), "{f}");
            assert!(r.slip_fraction > 0.9);
        }
    }

    #[test]
    fn extreme_ellipses_loads_and_friction_stay_finite() {
        let mut s = FastsimSolver::new();
        for (a, b) in [(1e-6, 1.0), (1.0, 1e-6), (1e-6, 1e-6), (1.0, 1.0)] {
            for (n, mu) in [(1e-3, 1e-4), (1e7, 2.0)] {
                for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
                    let c = contact_with(a, b, n, mu);
                    let o = FastsimOptions {
                        flexibility,
                        ..opts(9, 4)
                    };
                    let r = s.solve(&c, &creep(0.5, -0.3, 700.0), &o).unwrap();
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

    /// Modified FASTSIM at the ends of its ranges, with the falling law
    /// at its extremes (A = 0.01, B = 100 s/m at 200 m/s): finite
    /// totals and map, within the bound of the friction used.
    #[test]
    fn modified_fastsim_extremes_stay_finite() {
        let mut s = FastsimSolver::new();
        for (a, b) in [(1e-6, 1.0), (1.0, 1e-6), (0.006, 0.006)] {
            for (n, mu) in [(1e-3, 1e-4), (1e7, 2.0)] {
                for (k0, alpha_inf, beta) in
                    [(1e-300, 0.0, 1000.0), (1.0, 0.0, 1000.0), (0.5, 1.0, 0.0)]
                {
                    for (a_ratio, bb) in [(0.01, 100.0), (1.0, 0.0), (0.4, 1e-300)] {
                        let c = contact_with(a, b, n, mu);
                        let o = FastsimOptions {
                            modified: Some(SlopeReduction {
                                k0,
                                alpha_inf,
                                beta,
                                falling_friction: Some(FallingFriction { a_ratio, b: bb }),
                                speed: 200.0,
                            }),
                            ..opts(9, 4)
                        };
                        for w in [
                            creep(1.0, -1.0, 1000.0),
                            creep(1e-12, 0.0, 0.0),
                            creep(0.0, 0.0, 1e-9),
                        ] {
                            let r = s.solve(&c, &w, &o).unwrap();
                            let all = [
                                r.fx,
                                r.fy,
                                r.mz,
                                r.slip_fraction,
                                r.friction_power_per_speed,
                                r.reduction_factor,
                                r.friction_used,
                            ];
                            assert!(
                                all.iter().all(|v| v.is_finite()),
                                "{a} {b} {n} {mu} {k0} {a_ratio}: {r:?}"
                            );
                            assert!(r.friction_used > 0.0 && r.friction_used <= mu);
                            assert!(r.fx.hypot(r.fy) <= r.friction_used * n * (1.0 + 1e-9));
                            let m = s.map();
                            assert!(
                                m.sx.iter().chain(&m.sy).chain(&m.px).all(|v| v.is_finite()),
                                "{r:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn falling_friction_is_mu0_at_rest_and_falls_to_a_mu0() {
        let law = FallingFriction {
            a_ratio: 0.38,
            b: 0.7,
        };
        assert_eq!(law.friction(0.36, 0.0), 0.36);
        assert!((law.friction(0.36, 1e4) - 0.38 * 0.36).abs() < 1e-15);
        // The case's speed times |(xi, eta)|; the spin does not enter.
        let r = SlopeReduction {
            falling_friction: Some(law),
            speed: 10.0,
            ..SlopeReduction::default()
        };
        let w = (0.03f64).hypot(0.04) * 10.0;
        let mu = r.friction(0.36, &creep(0.03, -0.04, 5.0));
        assert!((mu - 0.36 * (0.62 * (-0.7 * w).exp() + 0.38)).abs() < 1e-15);
        assert_eq!(r.friction(0.36, &creep(0.0, 0.0, 5.0)), 0.36);
        let none = SlopeReduction::default();
        assert_eq!(none.friction(0.36, &creep(0.03, 0.0, 0.0)), 0.36);
    }

    #[test]
    fn falling_friction_deserialises_and_the_speed_is_not_a_field() {
        let o: FastsimOptions = serde_json::from_str(
            r#"{"modified": {"k0": 0.5, "falling_friction": {"a_ratio": 0.4, "b": 0.6}}}"#,
        )
        .unwrap();
        let m = o.modified.unwrap();
        assert_eq!(
            m.falling_friction,
            Some(FallingFriction {
                a_ratio: 0.4,
                b: 0.6
            })
        );
        assert_eq!((m.alpha_inf, m.speed), (1.0, 20.0));
        let text = serde_json::to_string(&o).unwrap();
        assert!(!text.contains("speed"), "{text}");
        assert!(serde_json::from_str::<FastsimOptions>(r#"{"modified": {"speed": 3}}"#).is_err());
        assert!(serde_json::from_str::<FastsimOptions>(
            r#"{"modified": {"falling_friction": {"a_ratio": 0.4}}}"#
        )
        .is_err());
        let plain: FastsimOptions = serde_json::from_str(r#"{"modified": {"k0": 0.5}}"#).unwrap();
        assert!(!serde_json::to_string(&plain).unwrap().contains("falling"));
    }

    #[test]
    fn zero_c23_gives_no_spin_traction_and_no_nan() {
        let m = Material::from_shear(8.2e10, 0.25).unwrap();
        let e = ContactEllipse::new(0.006, 0.006).unwrap();
        let mut k = *contact().kalker();
        k.c23 = 0.0;
        let c = Contact::with_coefficients(m, e, k, 1e5, 0.3).unwrap();
        let mut s = FastsimSolver::new();
        for flexibility in [Flexibility::Three, Flexibility::One, Flexibility::Blended] {
            let o = FastsimOptions {
                flexibility,
                ..opts(20, 20)
            };
            let spin = s.solve(&c, &creep(0.0, 0.0, 2.0), &o).unwrap();
            assert_eq!((spin.fx, spin.fy), (0.0, 0.0), "{flexibility:?}");
            let r = s.solve(&c, &creep(1e-3, 1e-3, 2.0), &o).unwrap();
            for v in [r.fx, r.fy, r.mz, r.friction_power_per_speed] {
                assert!(v.is_finite(), "{flexibility:?}: {r:?}");
            }
            assert!(s.map().sx.iter().chain(&s.map().sy).all(|v| v.is_finite()));
        }
    }

    #[test]
    fn pressure_sums_to_the_load_and_scale_is_near_one() {
        let mut s = FastsimSolver::new();
        s.solve(&contact(), &creep(1e-3, 0.0, 0.0), &opts(100, 100))
            .unwrap();
        let m = s.map();
        let load: f64 = (0..m.len())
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
        let (c, unit) = (contact(), creep(0.5, 0.0, 0.0));
        let o = FastsimOptions::default();
        let e = fastsim_curve(&mut s, &c, &unit, &o, &[1.0, 3.0]).unwrap_err();
        assert_eq!(e.field(), "curve.scales[1]");
        let e = fastsim_curve(&mut s, &c, &unit, &o, &[f64::NAN]).unwrap_err();
        assert_eq!(e.field(), "curve.scales[0]");
    }
}
