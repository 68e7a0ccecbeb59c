//! Stresses below the surface of the rail: the elastic half-space under
//! any traction grid the calculator has (the Hertz pressure alone, or with
//! FASTSIM's, FaStrip's or the exact theory's tangential traction), by
//! superposing the closed-form fields of **uniform loads on rectangles**
//! over the elements of an [`ElementMap`].
//!
//! # Conventions
//!
//! - The body is the **rail**; depth z > 0 points into it (DESIGN.md);
//!   x along rolling, y lateral as everywhere. Stresses tension positive
//!   \[Pa\]. (Isotropic elasticity is invariant under the reflection
//!   z -> -z, so the frame's handedness does not matter.)
//! - The rail carries the pressure p (into the rail) and the reaction of
//!   the traction on the wheel: q = -(p_x, p_y) of the [`ElementMap`]
//!   (whose tractions act on the wheel). A braking wheel (xi > 0) pulls the
//!   rail towards +x. On the surface sigma_zz = -p, tau_xz = -q_x,
//!   tau_yz = -q_y (the surface's outward normal is -z).
//!
//! # Method
//!
//! Love's and Cerruti's potentials (Johnson 1985, sec. 3.2, eqs. 3.6-3.8:
//! F1, G1, H1 = int q_x, q_y, p Omega dA with Omega = z ln(rho + z) - rho,
//! their z-derivatives F, G, H, and psi1, psi) give, for a uniform load
//! over a rectangle, stresses that are sums over its four corners of
//! derivatives of the double antiderivatives of 1/rho, ln(rho + z) and
//! Omega (Love 1929 for the pressure; the tangential loads as in Johnson
//! 1985 ch. 3 and Kalker 1990 app. C). With X, Y the distances from a
//! corner, rho^2 = X^2 + Y^2 + z^2, A = atan(X Y / (z rho)) and
//! L_X = asinh(X / sqrt(Y^2 + z^2)), L_Y = asinh(Y / sqrt(X^2 + z^2)) (ln(X +
//! rho), ln(Y + rho) less a term of one variable), the corner terms are (K = load /
//! 2 pi; terms of one variable only cancel over the four corners and are
//! dropped):
//!
//! - pressure p: sigma_xx = K [-2 nu A - (1 - 2 nu) B_x - z X / (rho (Y +
//!   rho))], with B_x = atan(X Y (X^2 + Y^2) / ((rho + z)(X^2 rho + z
//!   Y^2))) and B_x + B_y = A; sigma_zz = K [-A - z X Y (1/(X^2 + z^2) +
//!   1/(Y^2 + z^2)) / rho] (Love's corner formula); tau_xy = K [-(1 - 2 nu)
//!   ln(rho + z) - z / rho]; tau_xz = -K z^2 / (rho (Y + rho));
//! - traction q_x: sigma_xx = K [2 L_Y + 2 nu Y/(rho + z) +
//!   z Y/(rho (rho + z)) + z^2/(rho (Y + rho))];
//!   sigma_yy = K [2 nu L_Y - 2 nu Y/(rho + z) - z Y/(rho (rho + z))];
//!   sigma_zz = -K z^2/(rho (Y + rho));
//!   tau_xy = K [L_X - 2 nu X/(rho + z) - z X/(rho (rho + z))];
//!   tau_xz = K [-A - z X/(rho (Y + rho))]; tau_yz = -K z/rho;
//!   q_y by exchanging x and y.
//!
//! Derived here from Johnson's potentials and checked, independently of
//! the derivation, against the point-load kernels of Boussinesq and
//! Cerruti (Johnson 1985, eqs. 3.20, 3.22) integrated over a rectangle by
//! quadrature, against equilibrium (the divergence of the field by finite
//! differences) and against the surface tractions
//! (`tests/subsurface_reference.rs`).
//!
//! Corners shared by neighbouring elements are merged (their loads
//! subtract), so an FASTSIM strip of nx elements costs 2 (nx + 1) corner
//! evaluations per field point, and the exact theory's regular grid about
//! one per element.
//!
//! # Accuracy (Hertz pressure, circular contact, nu = 0.3, on the axis)
//!
//! The pressure is sampled at element centres and held uniform over each
//! element. Against Johnson 1985 eq. 3.45 (tests/subsurface_reference.rs,
//! `grid_convergence_table`), largest error on 0 <= z <= 3a over p0:
//!
//! | FASTSIM grid | sigma_zz | sigma_rr | tau1 max |
//! |---|---|---|---|
//! | 10 x 10 | 1.0e-2 | 8.0e-3 | 1.8e-3 |
//! | 20 x 20 | 2.5e-3 | 2.1e-3 | 5.0e-4 |
//! | 40 x 40 | 6.3e-4 | 5.5e-4 | 1.4e-4 |
//! | 80 x 80 | 1.6e-4 | 1.5e-4 | 4.2e-5 |
//!
//! (second order; the default 50 x 50 grid: 4.0e-4, 3.6e-4, 9.6e-5.)
//! tau1 max = 0.3100 p0 at z = 0.480 a on 80 x 80 against the closed
//! form's 0.3100 at 0.481 a (Johnson: 0.31 p0 at 0.48 a). Under full
//! sliding on a circle the largest von Mises stress leaves its depth of
//! 0.45 a for the surface between f = 0.25 and 0.30 (FASTSIM 40 x 40
//! superposed directly; between 0.20 and 0.25 on the page's resampled
//! 41 x 41 grid; steps of 0.05).

use crate::contact::Contact;
use crate::fmath::Libm;
use crate::map::ElementMap;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The stress tensor at a point \[Pa\], tension positive, z into the rail.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Stress {
    /// sigma_xx \[Pa\].
    pub sxx: f64,
    /// sigma_yy \[Pa\].
    pub syy: f64,
    /// sigma_zz \[Pa\].
    pub szz: f64,
    /// tau_xy \[Pa\].
    pub sxy: f64,
    /// tau_xz \[Pa\] (the orthogonal shear of rolling contact).
    pub sxz: f64,
    /// tau_yz \[Pa\].
    pub syz: f64,
}

impl Stress {
    /// Hydrostatic stress (sxx + syy + szz) / 3 \[Pa\].
    pub fn hydrostatic(&self) -> f64 {
        (self.sxx + self.syy + self.szz) / 3.0
    }

    /// von Mises equivalent stress sqrt(3 J2) \[Pa\].
    pub fn von_mises(&self) -> f64 {
        let (a, b, c) = (
            self.sxx - self.syy,
            self.syy - self.szz,
            self.szz - self.sxx,
        );
        let shear = self.sxy * self.sxy + self.sxz * self.sxz + self.syz * self.syz;
        (0.5 * (a * a + b * b + c * c) + 3.0 * shear)
            .max(0.0)
            .sqrt()
    }

    /// Principal stresses, largest first \[Pa\] (the trigonometric
    /// solution of the characteristic cubic of a symmetric 3 x 3 matrix).
    pub fn principal(&self) -> [f64; 3] {
        let m = self.hydrostatic();
        let (dx, dy, dz) = (self.sxx - m, self.syy - m, self.szz - m);
        let off = self.sxy * self.sxy + self.sxz * self.sxz + self.syz * self.syz;
        let j2 = 0.5 * (dx * dx + dy * dy + dz * dz) + off;
        if j2 <= 1e-30 * (m * m).max(f64::MIN_POSITIVE) {
            return [m, m, m];
        }
        let j3 = dx * (dy * dz - self.syz * self.syz)
            - self.sxy * (self.sxy * dz - self.syz * self.sxz)
            + self.sxz * (self.sxy * self.syz - dy * self.sxz);
        let r = (j2 / 3.0).sqrt();
        let c = (j3 / (2.0 * r * r * r)).clamp(-1.0, 1.0);
        let theta = c.acos_libm() / 3.0;
        let s1 = m + 2.0 * r * theta.cos_libm();
        let s3 = m + 2.0 * r * (theta + 2.0 * PI / 3.0).cos_libm();
        let s2 = 3.0 * m - s1 - s3;
        [s1, s2, s3]
    }

    /// Tresca equivalent stress sigma1 - sigma3 (twice the largest shear)
    /// \[Pa\].
    pub fn tresca(&self) -> f64 {
        let [s1, _, s3] = self.principal();
        (s1 - s3).max(0.0)
    }

    /// The value of one measure \[Pa\].
    pub fn measure(&self, m: Measure) -> f64 {
        match m {
            Measure::VonMises => self.von_mises(),
            Measure::Tresca => self.tresca(),
            Measure::OrthogonalShear => self.sxz,
            Measure::Hydrostatic => self.hydrostatic(),
            Measure::Sxx => self.sxx,
            Measure::Syy => self.syy,
            Measure::Szz => self.szz,
            Measure::Sxy => self.sxy,
            Measure::Syz => self.syz,
        }
    }
}

/// A stress measure, for the depth slice and its maxima.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// von Mises sqrt(3 J2).
    VonMises,
    /// Tresca sigma1 - sigma3.
    Tresca,
    /// The orthogonal shear tau_xz.
    OrthogonalShear,
    /// (sxx + syy + szz) / 3.
    Hydrostatic,
    /// sigma_xx.
    Sxx,
    /// sigma_yy.
    Syy,
    /// sigma_zz.
    Szz,
    /// tau_xy.
    Sxy,
    /// tau_yz.
    Syz,
}

impl Measure {
    /// Every measure, in the page's order.
    pub const ALL: [Measure; 9] = [
        Measure::VonMises,
        Measure::Tresca,
        Measure::OrthogonalShear,
        Measure::Hydrostatic,
        Measure::Sxx,
        Measure::Syy,
        Measure::Szz,
        Measure::Sxy,
        Measure::Syz,
    ];

    /// The key as the JSON writes it.
    pub fn key(self) -> &'static str {
        match self {
            Measure::VonMises => "von_mises",
            Measure::Tresca => "tresca",
            Measure::OrthogonalShear => "orthogonal_shear",
            Measure::Hydrostatic => "hydrostatic",
            Measure::Sxx => "sxx",
            Measure::Syy => "syy",
            Measure::Szz => "szz",
            Measure::Sxy => "sxy",
            Measure::Syz => "syz",
        }
    }

    /// A label for the page.
    pub fn label(self) -> &'static str {
        match self {
            Measure::VonMises => "von Mises σ_vM",
            Measure::Tresca => "Tresca σ1 − σ3",
            Measure::OrthogonalShear => "orthogonal shear τ_xz",
            Measure::Hydrostatic => "hydrostatic σ_m",
            Measure::Sxx => "σ_xx",
            Measure::Syy => "σ_yy",
            Measure::Szz => "σ_zz",
            Measure::Sxy => "τ_xy",
            Measure::Syz => "τ_yz",
        }
    }

    /// The measure of a key.
    pub fn from_key(key: &str) -> Option<Measure> {
        Measure::ALL.into_iter().find(|m| m.key() == key)
    }

    /// True for a signed measure (its colour scale is centred on zero).
    pub fn signed(self) -> bool {
        !matches!(self, Measure::VonMises | Measure::Tresca)
    }
}

/// The depth, in units of the smallest element side, at which the
/// surface row (z = 0) is evaluated: a grid of uniform rectangles has
/// log-singular stresses at the corners on the surface (the loads of
/// neighbours differ), which fade within a fraction of an element below
/// it. The surface values are those 1/100 of an element down.
pub const SURFACE_FLOOR: f64 = 0.01;

/// One merged corner of the rectangle loads: its position and the signed
/// sums of the loads meeting there \[Pa\].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Corner {
    x: f64,
    y: f64,
    p: f64,
    qx: f64,
    qy: f64,
}

/// The surface loads of a traction grid, ready for stress evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceLoads {
    corners: Vec<Corner>,
    nu: f64,
    /// Smallest depth evaluated \[m\] (see [`SURFACE_FLOOR`]).
    z_floor: f64,
}

impl SurfaceLoads {
    /// The loads of an element map on the rail: the Hertz pressure of
    /// `contact` at each element centre, and (unless `normal_only`) the
    /// reaction -(p_x, p_y) of the map's traction on the wheel.
    pub fn from_map(contact: &Contact, map: &ElementMap, normal_only: bool) -> SurfaceLoads {
        let (a, b, p0) = (contact.a(), contact.b(), contact.max_pressure());
        let mut raw = Vec::with_capacity(4 * map.len());
        for k in 0..map.len() {
            let (x, y) = (map.x[k], map.y[k]);
            let r = 1.0 - (x / a) * (x / a) - (y / b) * (y / b);
            let p = if r > 0.0 { p0 * r.sqrt() } else { 0.0 };
            let (qx, qy) = if normal_only {
                (0.0, 0.0)
            } else {
                (-map.px[k], -map.py[k])
            };
            if p == 0.0 && qx == 0.0 && qy == 0.0 {
                continue;
            }
            let (hx, hy) = (0.5 * map.dx[k], 0.5 * map.dy[k]);
            for (cx, sx) in [(x - hx, 1.0), (x + hx, -1.0)] {
                for (cy, sy) in [(y - hy, 1.0), (y + hy, -1.0)] {
                    let s = sx * sy;
                    raw.push(Corner {
                        x: cx,
                        y: cy,
                        p: s * p,
                        qx: s * qx,
                        qy: s * qy,
                    });
                }
            }
        }
        let size = (0..map.len())
            .map(|k| map.dx[k].min(map.dy[k]))
            .fold(a + b, f64::min);
        SurfaceLoads {
            corners: merge_corners(raw, 1e-9 * (a + b)),
            nu: contact.poisson_ratio(),
            z_floor: SURFACE_FLOOR * size,
        }
    }

    /// The same loads with the surface row evaluated at depth `z` \[m\]
    /// instead (for tests of the surface limit).
    pub fn with_surface_depth(mut self, z: f64) -> SurfaceLoads {
        self.z_floor = z.max(0.0);
        self
    }

    /// Number of corner evaluations per field point.
    pub fn corners(&self) -> usize {
        self.corners.len()
    }

    /// The stress at (x, y, z) \[m\], z >= 0 into the rail.
    pub fn stress_at(&self, x: f64, y: f64, z: f64) -> Stress {
        let z = z.max(self.z_floor);
        let mut s = Stress::default();
        for c in &self.corners {
            corner_terms(&mut s, x - c.x, y - c.y, z, self.nu, c);
        }
        s.scaled(1.0 / (2.0 * PI))
    }
}

/// Sorts corners and adds up those at the same place (within `tol`):
/// only an optimisation, the sum is the same either way.
fn merge_corners(mut raw: Vec<Corner>, tol: f64) -> Vec<Corner> {
    let key = |v: f64| (v / tol).round();
    raw.sort_unstable_by(|a, b| {
        key(a.y)
            .total_cmp(&key(b.y))
            .then(key(a.x).total_cmp(&key(b.x)))
    });
    let mut out: Vec<Corner> = Vec::with_capacity(raw.len());
    for c in raw {
        match out.last_mut() {
            Some(l) if key(l.x) == key(c.x) && key(l.y) == key(c.y) => {
                l.p += c.p;
                l.qx += c.qx;
                l.qy += c.qy;
            }
            _ => out.push(c),
        }
    }
    // Loads that cancel exactly (interior corners of a uniform load).
    out.retain(|c| c.p != 0.0 || c.qx != 0.0 || c.qy != 0.0);
    out
}

/// 2 pi times the stresses of a unit pressure, a unit q_x and a unit q_y
/// at corner offset (X, Y, z) (see the module docs for the formulas); the
/// tangential ones only when `tangential`.
#[inline]
pub(crate) fn corner_unit(x: f64, y: f64, z: f64, nu: f64, tangential: bool) -> [Stress; 3] {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let rho = (x2 + y2 + z2).sqrt();
    let inv_rho = 1.0 / rho;
    let rpz = rho + z;
    let inv_rpz = 1.0 / rpz;
    // 1/(Y + rho) and 1/(X + rho) without cancellation for negative Y, X.
    let inv_yr = if y >= 0.0 {
        1.0 / (y + rho)
    } else {
        (rho - y) / (x2 + z2)
    };
    let inv_xr = if x >= 0.0 {
        1.0 / (x + rho)
    } else {
        (rho - x) / (y2 + z2)
    };
    // Love's solid-angle term A = atan(X Y / (z rho)).
    let a = (x * y).atan2_libm(z * rho);
    let zr = z * inv_rho;
    let bx = (x * y * (x2 + y2)).atan2_libm(rpz * (x2 * rho + z * y2));
    let by = a - bx;
    let m = 1.0 - 2.0 * nu;
    let p = Stress {
        sxx: -2.0 * nu * a - m * bx - zr * x * inv_yr,
        syy: -2.0 * nu * a - m * by - zr * y * inv_xr,
        szz: -a - zr * x * y * (1.0 / (x2 + z2) + 1.0 / (y2 + z2)),
        sxy: -m * rpz.ln_libm() - zr,
        sxz: -z * zr * inv_yr,
        syz: -z * zr * inv_xr,
    };
    if !tangential {
        return [p, Stress::default(), Stress::default()];
    }
    // ln(Y + rho) = asinh(Y / sqrt(X^2 + z^2)) + ln sqrt(X^2 + z^2); the
    // second term, of X alone, cancels over the corners and is dropped
    // (for every corner alike: the asinh is odd and free of
    // cancellation for negative Y). As for X.
    let ly = (y / (x2 + z2).sqrt()).asinh_libm();
    let lx = (x / (y2 + z2).sqrt()).asinh_libm();
    let yt = y * inv_rpz;
    let xt = x * inv_rpz;
    let qx = Stress {
        sxx: 2.0 * ly + 2.0 * nu * yt + zr * yt + z * zr * inv_yr,
        syy: 2.0 * nu * ly - 2.0 * nu * yt - zr * yt,
        szz: -z * zr * inv_yr,
        sxy: lx - 2.0 * nu * xt - zr * xt,
        sxz: -a - zr * x * inv_yr,
        syz: -zr,
    };
    let qy = Stress {
        sxx: 2.0 * nu * lx - 2.0 * nu * xt - zr * xt,
        syy: 2.0 * lx + 2.0 * nu * xt + zr * xt + z * zr * inv_xr,
        szz: -z * zr * inv_xr,
        sxy: ly - 2.0 * nu * yt - zr * yt,
        sxz: -zr,
        syz: -a - zr * y * inv_xr,
    };
    [p, qx, qy]
}

impl Stress {
    pub(crate) fn add_scaled(&mut self, k: f64, s: &Stress) {
        self.sxx += k * s.sxx;
        self.syy += k * s.syy;
        self.szz += k * s.szz;
        self.sxy += k * s.sxy;
        self.sxz += k * s.sxz;
        self.syz += k * s.syz;
    }

    /// The stress with components k c (c in the order sxx, syy, szz,
    /// sxy, sxz, syz; its first six entries).
    pub(crate) fn from_scaled(k: f64, c: &[f64]) -> Stress {
        Stress {
            sxx: k * c[0],
            syy: k * c[1],
            szz: k * c[2],
            sxy: k * c[3],
            sxz: k * c[4],
            syz: k * c[5],
        }
    }

    fn scaled(&self, k: f64) -> Stress {
        let mut s = Stress::default();
        s.add_scaled(k, self);
        s
    }
}

/// Adds 2 pi times the corner's stress at offset (X, Y, z).
#[inline]
fn corner_terms(s: &mut Stress, x: f64, y: f64, z: f64, nu: f64, c: &Corner) {
    let [p, qx, qy] = corner_unit(x, y, z, nu, c.qx != 0.0 || c.qy != 0.0);
    s.add_scaled(c.p, &p);
    if c.qx != 0.0 {
        s.add_scaled(c.qx, &qx);
    }
    if c.qy != 0.0 {
        s.add_scaled(c.qy, &qy);
    }
}

/// Which plane the depth slice cuts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlicePlane {
    /// The x-z plane through the centre (y = 0).
    #[default]
    Xz,
    /// The y-z plane through the centre (x = 0).
    Yz,
}

/// The stress field on a depth slice: `nh` positions across, `nz` depths
/// from the surface down, stored depth by depth.
#[derive(Debug, Clone, PartialEq)]
pub struct DepthSlice {
    /// The plane.
    pub plane: SlicePlane,
    /// Horizontal positions (x for `xz`, y for `yz`) \[m\].
    pub h: Vec<f64>,
    /// Depths, 0 first \[m\].
    pub z: Vec<f64>,
    /// The stresses, `stress[iz * h.len() + ih]`.
    pub stress: Vec<Stress>,
}

/// The largest value of a measure on a slice and where it is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// The value \[Pa\] (largest magnitude for a signed measure, with its
    /// sign).
    pub value: f64,
    /// Where: x, y, z \[m\] (z > 0 into the rail).
    pub at: Point,
}

/// A point below the surface \[m\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// x \[m\].
    pub x: f64,
    /// y \[m\].
    pub y: f64,
    /// z \[m\], depth into the rail.
    pub z: f64,
}

impl DepthSlice {
    /// The field of `loads` on `plane`, `nh` points over +-1.5 semi-axes
    /// (a for `xz`, b for `yz`) and `nz` depths over 0..=`depth` (counts
    /// >= 2, depth > 0, as checked by the case).
    pub fn compute(
        loads: &SurfaceLoads,
        contact: &Contact,
        plane: SlicePlane,
        depth: f64,
        nh: usize,
        nz: usize,
    ) -> DepthSlice {
        let half = 1.5
            * match plane {
                SlicePlane::Xz => contact.a(),
                SlicePlane::Yz => contact.b(),
            };
        let step = |n: usize, i: usize| i as f64 / (n.max(2) - 1) as f64;
        let h: Vec<f64> = (0..nh).map(|i| half * (2.0 * step(nh, i) - 1.0)).collect();
        let z: Vec<f64> = (0..nz).map(|i| depth * step(nz, i)).collect();
        let mut stress = Vec::with_capacity(nh * nz);
        for &zk in &z {
            for &hk in &h {
                let (x, y) = match plane {
                    SlicePlane::Xz => (hk, 0.0),
                    SlicePlane::Yz => (0.0, hk),
                };
                stress.push(loads.stress_at(x, y, zk));
            }
        }
        DepthSlice {
            plane,
            h,
            z,
            stress,
        }
    }

    /// The field of a traction map resampled on a regular grid of n x n
    /// cells over the ellipse's bounding box (n made odd, 3..=201; each
    /// cell takes the Hertz pressure at its centre and the traction of the
    /// map element holding its centre), on `plane`, at every half cell
    /// over about +-1.5 semi-axes (2 ceil(1.5 n) + 1 points) and `nz`
    /// depths over 0..=`depth`.
    ///
    /// The points lie on a half-cell lattice aligned with the cell edges,
    /// so each corner function is evaluated once per offset (5 n + 1 of
    /// them per edge row and depth) instead of once per point and corner,
    /// and the sum over corners is a discrete convolution: about 100
    /// times fewer transcendental evaluations than [`Self::compute`] at
    /// n = 40. The page's depth slice uses it; on a regular map (the
    /// exact theory's) it equals [`Self::compute`] on the same points
    /// (tests/subsurface_reference.rs).
    pub fn regular(
        contact: &Contact,
        map: &ElementMap,
        normal_only: bool,
        plane: SlicePlane,
        depth: f64,
        n: usize,
        nz: usize,
    ) -> DepthSlice {
        // n odd: the plane v = 0 runs through cell centres, never along an
        // edge, so no point of the slice sits on a corner.
        let n = n.clamp(3, 201) | 1;
        let nz = nz.max(2);
        let (a, b, p0, nu) = (
            contact.a(),
            contact.b(),
            contact.max_pressure(),
            contact.poisson_ratio(),
        );
        // u along the plane, v across it.
        let (su, sv) = match plane {
            SlicePlane::Xz => (a, b),
            SlicePlane::Yz => (b, a),
        };
        let (hu, hv) = (2.0 * su / n as f64, 2.0 * sv / n as f64);
        let to_xy = |u: f64, v: f64| match plane {
            SlicePlane::Xz => (u, v),
            SlicePlane::Yz => (v, u),
        };
        // Cell loads, then corner coefficients on the (n + 1)^2 lattice.
        let m = n + 1;
        let mut corner = vec![[0.0f64; 3]; m * m];
        let mut any_traction = false;
        for iv in 0..n {
            for iu in 0..n {
                let (x, y) = to_xy(-su + hu * (iu as f64 + 0.5), -sv + hv * (iv as f64 + 0.5));
                let r = 1.0 - (x / a) * (x / a) - (y / b) * (y / b);
                let p = if r > 0.0 { p0 * r.sqrt() } else { 0.0 };
                let (qx, qy) = match (normal_only, map.element_at(x, y)) {
                    (false, Some(k)) => (-map.px[k], -map.py[k]),
                    _ => (0.0, 0.0),
                };
                any_traction |= qx != 0.0 || qy != 0.0;
                for (du, dv, sign) in [(0, 0, 1.0), (1, 0, -1.0), (0, 1, -1.0), (1, 1, 1.0)] {
                    let c = &mut corner[(iv + dv) * m + iu + du];
                    c[0] += sign * p;
                    c[1] += sign * qx;
                    c[2] += sign * qy;
                }
            }
        }
        // Points at integer multiples of hu/2 (the edges are at odd ones),
        // from -c to c, c = ceil(1.5 n): about +-1.5 su.
        let c = (3 * n).div_ceil(2);
        let nh = 2 * c + 1;
        let h: Vec<f64> = (0..nh).map(|i| 0.5 * hu * (i as f64 - c as f64)).collect();
        let z: Vec<f64> = (0..nz)
            .map(|k| depth * k as f64 / (nz - 1) as f64)
            .collect();
        // Offsets u_i - edge_j = (i - c - 2 j + n) hu/2 = (k - k0) hu/2
        // with k = i - 2 j + 2 n, 0..=2 c + 2 n, k0 = c + n.
        let k0 = c + n;
        let nk = 2 * c + 2 * n + 1;
        let z_floor = SURFACE_FLOOR * hu.min(hv);
        let mut stress = vec![Stress::default(); nh * nz];
        let mut table = vec![[Stress::default(); 3]; nk];
        for (iz, &zk) in z.iter().enumerate() {
            let zk = zk.max(z_floor);
            for jv in 0..m {
                let row = &corner[jv * m..(jv + 1) * m];
                if row
                    .iter()
                    .all(|c| c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0)
                {
                    continue;
                }
                let dv = -(-sv + hv * jv as f64); // the field is on v = 0
                for (k, t) in table.iter_mut().enumerate() {
                    let du = 0.5 * hu * (k as f64 - k0 as f64);
                    let (dx, dy) = to_xy(du, dv);
                    *t = corner_unit(dx, dy, zk, nu, any_traction);
                }
                let out = &mut stress[iz * nh..(iz + 1) * nh];
                for (i, s) in out.iter_mut().enumerate() {
                    for (j, c) in row.iter().enumerate() {
                        let t = &table[i + 2 * n - 2 * j];
                        s.add_scaled(c[0], &t[0]);
                        if any_traction {
                            s.add_scaled(c[1], &t[1]);
                            s.add_scaled(c[2], &t[2]);
                        }
                    }
                }
            }
        }
        for s in &mut stress {
            *s = s.scaled(1.0 / (2.0 * PI));
        }
        DepthSlice {
            plane,
            h,
            z,
            stress,
        }
    }

    /// The point of element `k`.
    pub fn point(&self, k: usize) -> Point {
        let (ih, iz) = (k % self.h.len(), k / self.h.len());
        let (x, y) = match self.plane {
            SlicePlane::Xz => (self.h[ih], 0.0),
            SlicePlane::Yz => (0.0, self.h[ih]),
        };
        Point {
            x,
            y,
            z: self.z[iz],
        }
    }

    /// The largest value of a measure (largest magnitude, signed, for a
    /// signed measure) and its place.
    pub fn peak(&self, m: Measure) -> Peak {
        let mut best = (0.0f64, 0usize);
        for (k, s) in self.stress.iter().enumerate() {
            let v = s.measure(m);
            if v.abs() > best.0.abs() {
                best = (v, k);
            }
        }
        Peak {
            value: best.0,
            at: self.point(best.1),
        }
    }

    /// A slice with no points (nothing computed yet).
    pub fn empty() -> DepthSlice {
        DepthSlice {
            plane: SlicePlane::Xz,
            h: Vec::new(),
            z: Vec::new(),
            stress: Vec::new(),
        }
    }

    /// The index of the point nearest to (`h`, `z`) \[m\] (h along the
    /// plane), or None when it lies outside the slice.
    pub fn nearest(&self, h: f64, z: f64) -> Option<usize> {
        let (first, last) = (*self.h.first()?, *self.h.last()?);
        let deepest = *self.z.last()?;
        if !(h >= first && h <= last && z >= 0.0 && z <= deepest) {
            return None;
        }
        let pick = |p: &[f64], v: f64| {
            let k = p.partition_point(|&q| q < v).min(p.len() - 1);
            if k > 0 && (v - p[k - 1]).abs() <= (p[k] - v).abs() {
                k - 1
            } else {
                k
            }
        };
        Some(pick(&self.z, z) * self.h.len() + pick(&self.h, h))
    }

    /// The slice as numbers, for handing it between threads: plane (0
    /// x-z, 1 y-z), the counts, the positions, then the six components of
    /// each point.
    pub fn to_packed(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(3 + self.h.len() + self.z.len() + 6 * self.stress.len());
        out.push(match self.plane {
            SlicePlane::Xz => 0.0,
            SlicePlane::Yz => 1.0,
        });
        out.push(self.h.len() as f64);
        out.push(self.z.len() as f64);
        out.extend_from_slice(&self.h);
        out.extend_from_slice(&self.z);
        for s in &self.stress {
            out.extend_from_slice(&[s.sxx, s.syy, s.szz, s.sxy, s.sxz, s.syz]);
        }
        out
    }

    /// The slice of [`Self::to_packed`]'s numbers; None for numbers that
    /// are not one (wrong length, counts below 2, non-finite values).
    pub fn from_packed(v: &[f64]) -> Option<DepthSlice> {
        let (&plane, rest) = v.split_first()?;
        let plane = if plane == 0.0 {
            SlicePlane::Xz
        } else if plane == 1.0 {
            SlicePlane::Yz
        } else {
            return None;
        };
        let count = |x: f64| (x.fract() == 0.0 && (2.0..=1e6).contains(&x)).then_some(x as usize);
        let (nh, nz) = (count(*rest.first()?)?, count(*rest.get(1)?)?);
        let rest = &rest[2..];
        if rest.len() != nh + nz + 6 * nh * nz || rest.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let (h, rest) = rest.split_at(nh);
        let (z, rest) = rest.split_at(nz);
        let stress = rest
            .chunks_exact(6)
            .map(|c| Stress {
                sxx: c[0],
                syy: c[1],
                szz: c[2],
                sxy: c[3],
                sxz: c[4],
                syz: c[5],
            })
            .collect();
        Some(DepthSlice {
            plane,
            h: h.to_vec(),
            z: z.to_vec(),
            stress,
        })
    }

    /// The field as CSV: `x_m,y_m,z_m,sxx_pa,syy_pa,szz_pa,sxy_pa,sxz_pa,
    /// syz_pa,von_mises_pa,tresca_pa`, one line per point, depth by depth.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "x_m,y_m,z_m,sxx_pa,syy_pa,szz_pa,sxy_pa,sxz_pa,syz_pa,von_mises_pa,tresca_pa\n",
        );
        for (k, s) in self.stress.iter().enumerate() {
            let p = self.point(k);
            let row = [
                p.x,
                p.y,
                p.z,
                s.sxx,
                s.syy,
                s.szz,
                s.sxy,
                s.sxz,
                s.syz,
                s.von_mises(),
                s.tresca(),
            ];
            let cells: Vec<String> = row.iter().map(|v| format!("{:e}", v + 0.0)).collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_slice_round_trips_and_rejects_bad_numbers() {
        let slice = DepthSlice {
            plane: SlicePlane::Yz,
            h: vec![-1.0, 0.0, 1.0],
            z: vec![0.0, 2.0],
            stress: (0..6)
                .map(|k| Stress {
                    sxx: k as f64,
                    sxz: -(k as f64),
                    ..Stress::default()
                })
                .collect(),
        };
        let packed = slice.to_packed();
        assert_eq!(DepthSlice::from_packed(&packed), Some(slice.clone()));
        assert_eq!(DepthSlice::from_packed(&packed[..packed.len() - 1]), None);
        let mut nan = packed.clone();
        nan[5] = f64::NAN;
        assert_eq!(DepthSlice::from_packed(&nan), None);
        assert_eq!(slice.nearest(0.4, 1.2), Some(4));
        assert_eq!(slice.nearest(-0.6, 0.9), Some(0));
        assert_eq!(slice.nearest(1.5, 0.0), None);
    }

    #[test]
    fn principal_stresses_of_a_diagonal_and_a_shear_tensor() {
        let s = Stress {
            sxx: 3.0,
            syy: -1.0,
            szz: 2.0,
            ..Stress::default()
        };
        let [a, b, c] = s.principal();
        assert!((a - 3.0).abs() < 1e-12 && (b - 2.0).abs() < 1e-12 && (c + 1.0).abs() < 1e-12);
        let t = Stress {
            sxz: 1.0,
            ..Stress::default()
        };
        assert!((t.tresca() - 2.0).abs() < 1e-12);
        assert!((t.von_mises() - 3f64.sqrt()).abs() < 1e-12);
    }
}
