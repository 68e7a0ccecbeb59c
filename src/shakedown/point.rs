//! Point contact: the three-dimensional elastic field of a Hertz pressure
//! with a full-slip traction on a circle (or an ellipse), and the limits
//! of the shakedown map computed from it.
//!
//! # The field
//!
//! Pressure p = p0 sqrt(1 - x^2/a^2 - y^2/b^2) and traction q = f p along
//! +x (the rolling direction) on the body, superposed from uniform loads
//! on an n x n grid of rectangles over the ellipse's bounding box (each
//! with the load at its centre), with the closed-form rectangle fields of
//! [`crate::subsurface`] (Love 1929; Johnson 1985, sec. 3.2). The field
//! points lie on the lattice of cell centres (x = i 2a/n, y = j 2b/n, n
//! odd), so each corner function is evaluated once per offset and depth
//! and the sum over corners is a discrete convolution; at z = 0 they sit
//! at cell centres, clear of the corners' singular lines. The circle's
//! grid error on the axis (Johnson 1985, eq. 3.45) is about 1e-4 p0 in
//! tau1 at n = 41 (`src/subsurface.rs`, "Accuracy"); the limits below
//! change by the amounts printed by
//! `tests/shakedown_reference.rs::point_contact_grid_convergence` (at most
//! 0.25 % between 41 and 81 cells).
//!
//! The grid cannot sample the contact edge itself (it is a cell
//! boundary), and next to it the staircase of cell loads misses the
//! traction's square-root edge: its surface stresses carry 4.5 % of f p0
//! there (about 1 % inside |x| <= 0.5 a), converging only as sqrt(h). Once
//! f exceeds about 0.25 the limits are set on the surface, by the
//! trailing edge's tension; so the surface's centre line y = 0 is added
//! with its exact stresses ([`crate::surface`]: Johnson 1985, eqs.
//! 3.42-3.43; Hamilton & Goodman 1966), every 0.0025 a with the edges
//! x = +-a, and tau_xy = tau_yz = 0 there by symmetry. Off the centre
//! line the surface is the grid's.
//!
//! # The limits
//!
//! k is the yield stress in shear and the yield condition von Mises',
//! sqrt(J2) <= k, as in Ponter, Hearle & Johnson 1985 (J. Mech. Phys.
//! Solids 33, 339-362), for nu = 0.3. The deviatoric stress is written in
//! coordinates whose Euclidean length is sqrt(J2):
//! v = ((s_xx - s_yy)/2, (s_xx + s_yy - 2 s_zz)/(2 sqrt 3), s_xy, s_xz,
//! s_yz). Every material point at (y, z) meets the stresses of every x as
//! the load passes (and the unloaded state far away):
//!
//! - **elastic limit** (first yield): 1 / max sqrt(J2);
//! - **plastic shakedown** (linear kinematic hardening, the stress range
//!   condition of Melan and Prager): the back stress of each point is
//!   free, so its cycle need only fit in some ball of radius k: the
//!   smallest enclosing ball in five dimensions; the limit is exact for
//!   the field;
//! - **elastic shakedown** (perfectly plastic, Melan's static theorem):
//!   any self-equilibrated residual stress with a free surface gives a
//!   lower bound. The steady residual stress does not depend on x; the
//!   class used here is sigma_xx^r(y, z) (any function: it balances
//!   trivially) with sigma_yy^r(z) (a function of depth alone, so that
//!   d sigma_yy / dy = 0), the others zero. sigma_xx^r shifts v along
//!   u1 = (1/2, 1/(2 sqrt 3), 0, 0, 0) at each point, sigma_yy^r along
//!   u2 = (-1/2, 1/(2 sqrt 3), 0, 0, 0) at each depth alike. Per depth:
//!   min over sigma_yy^r of max over y of min over sigma_xx^r of the
//!   ball's radius (convex in both; the inner minimum is exact,
//!   [`min_parabola_over_lines`], the outer by golden section). Residual
//!   fields with sigma_zz^r, tau_yz^r (a plane self-equilibrated field in
//!   y-z) or tau_xy^r, tau_xz^r are not searched, so the true perfectly
//!   plastic limit may lie above this bound, and it lies below Ponter,
//!   Hearle & Johnson's kinematic (upper) bound;
//! - **surface**: the elastic shakedown bound of the surface layer
//!   (z = 0) alone.
//!
//! Each limit is 1 / (the largest value over the sampled points): depths
//! every `dz`, lateral positions every cell from the centre line (the
//! field is symmetric in y), the cycle over |x| <= `x_range`.

use super::cycle::{golden_min, min_enclosing_ball, min_parabola_over_lines};
use super::ShakedownLimits;
use crate::subsurface::{corner_unit, Stress};
use std::f64::consts::PI;

/// The sampling of the point-contact field (units of a).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointGrid {
    /// Cells per side of the load grid (made odd) [-].
    pub n: usize,
    /// b/a of the contact ellipse (1: the circle of the published map).
    pub b_over_a: f64,
    /// The cycle runs over |x| <= x_range [a].
    pub x_range: f64,
    /// Lateral positions 0..=y_range [b].
    pub y_range: f64,
    /// Depth step [a].
    pub dz: f64,
    /// Deepest depth [a].
    pub z_max: f64,
    /// Poisson's ratio.
    pub nu: f64,
}

impl Default for PointGrid {
    /// The published map's case: a circle, nu = 0.3; 41 cells, the cycle
    /// over |x| <= 3 a, y up to 1.5 a, depths every 0.025 a to 1 a.
    fn default() -> Self {
        PointGrid {
            n: 41,
            b_over_a: 1.0,
            x_range: 3.0,
            y_range: 1.5,
            dz: 0.025,
            z_max: 1.0,
            nu: super::line::MAP_POISSON_RATIO,
        }
    }
}

/// The elastic field of the unit pressure (p0 = 1) and of the unit
/// full-slip traction (q = p along +x) on the lattice of a [`PointGrid`],
/// in units of p0.
#[derive(Debug, Clone)]
pub struct PointContactField {
    /// x positions [a].
    pub xs: Vec<f64>,
    /// y positions [a], from 0.
    pub ys: Vec<f64>,
    /// Depths [a], from 0.
    pub zs: Vec<f64>,
    /// Under the pressure, `p[(iz * ny + iy) * nx + ix]`.
    p: Vec<Stress>,
    /// Under the unit traction, same layout.
    q: Vec<Stress>,
    /// The exact surface stresses on the centre line y = 0 (x positions,
    /// then (sigma_x, sigma_y, sigma_z, tau_xz) under the pressure and
    /// under the unit traction) [p0].
    line_x: Vec<f64>,
    line_p: Vec<[f64; 4]>,
    line_q: Vec<[f64; 4]>,
}

impl PointContactField {
    /// The field on `grid`. Costs 1.2 to 2.6 s for the default grid (release
    /// build, one core).
    pub fn compute(grid: &PointGrid) -> PointContactField {
        let n = grid.n.max(3) | 1;
        let m = n / 2;
        let beta = grid.b_over_a;
        let (hx, hy) = (2.0 / n as f64, 2.0 * beta / n as f64);
        let nxh = (grid.x_range / hx).ceil() as usize;
        let nyp = (grid.y_range * beta / hy).ceil() as usize + 1;
        let nxp = 2 * nxh + 1;
        let nzp = (grid.z_max / grid.dz).round() as usize + 1;
        let xs: Vec<f64> = (0..nxp).map(|i| hx * (i as f64 - nxh as f64)).collect();
        let ys: Vec<f64> = (0..nyp).map(|j| hy * j as f64).collect();
        let zs: Vec<f64> = (0..nzp).map(|k| grid.dz * k as f64).collect();
        // Corner coefficients of the cell loads: cell (i, j) spans corners
        // (i, j) to (i + 1, j + 1), signs + - - +.
        let mut coef = vec![0.0f64; (n + 1) * (n + 1)];
        for j in 0..n {
            for i in 0..n {
                let x = -1.0 + hx * (i as f64 + 0.5);
                let y = -beta + hy * (j as f64 + 0.5);
                let r = 1.0 - x * x - (y / beta) * (y / beta);
                if r <= 0.0 {
                    continue;
                }
                let p = r.sqrt();
                for (di, dj, s) in [(0, 0, 1.0), (1, 0, -1.0), (0, 1, -1.0), (1, 1, 1.0)] {
                    coef[(j + dj) * (n + 1) + i + di] += s * p;
                }
            }
        }
        let corners: Vec<(usize, usize, f64)> = (0..(n + 1) * (n + 1))
            .filter(|&k| coef[k] != 0.0)
            .map(|k| (k % (n + 1), k / (n + 1), coef[k]))
            .collect();
        // Offsets: point i (x = hx (i - nxh)) from corner ci (x = -1 + hx
        // ci) is hx (i - ci + n - nxh - m - 1/2 + ...): index kx = i - ci +
        // n, X = hx (kx - n - nxh + m + 1/2); likewise ky = j - cj + n,
        // Y = hy (ky - n + m + 1/2).
        let nk = nxp + n;
        let nl = nyp + n;
        let mut p = vec![Stress::default(); nzp * nyp * nxp];
        let mut q = vec![Stress::default(); nzp * nyp * nxp];
        let mut table = vec![[0.0f64; 12]; nk * nl];
        let mut acc = vec![[0.0f64; 12]; nyp * nxp];
        for (iz, &z) in zs.iter().enumerate() {
            for ky in 0..nl {
                let yo = hy * (ky as f64 - n as f64 + m as f64 + 0.5);
                for kx in 0..nk {
                    let xo = hx * (kx as f64 - n as f64 - nxh as f64 + m as f64 + 0.5);
                    let [sp, sq, _] = corner_unit(xo, yo, z, grid.nu, true);
                    table[ky * nk + kx] = [
                        sp.sxx, sp.syy, sp.szz, sp.sxy, sp.sxz, sp.syz, sq.sxx, sq.syy, sq.szz,
                        sq.sxy, sq.sxz, sq.syz,
                    ];
                }
            }
            for a in acc.iter_mut() {
                *a = [0.0; 12];
            }
            for &(ci, cj, c) in &corners {
                for j in 0..nyp {
                    let row = &table[(j + n - cj) * nk + n - ci..][..nxp];
                    let out = &mut acc[j * nxp..(j + 1) * nxp];
                    for (o, t) in out.iter_mut().zip(row) {
                        for k in 0..12 {
                            o[k] += c * t[k];
                        }
                    }
                }
            }
            let scale = 1.0 / (2.0 * PI);
            for (k, a) in acc.iter().enumerate() {
                let at = iz * nyp * nxp + k;
                p[at] = Stress::from_scaled(scale, &a[..6]);
                q[at] = Stress::from_scaled(scale, &a[6..]);
            }
        }
        let (line_x, line_p, line_q) = centre_line_surface(grid);
        PointContactField {
            xs,
            ys,
            zs,
            p,
            q,
            line_x,
            line_p,
            line_q,
        }
    }

    fn index(&self, ix: usize, iy: usize, iz: usize) -> usize {
        (iz * self.ys.len() + iy) * self.xs.len() + ix
    }

    /// The stress at lattice point (ix, iy, iz) under p + f q [p0].
    pub fn stress(&self, ix: usize, iy: usize, iz: usize, f: f64) -> Stress {
        let k = self.index(ix, iy, iz);
        let (p, q) = (&self.p[k], &self.q[k]);
        Stress {
            sxx: p.sxx + f * q.sxx,
            syy: p.syy + f * q.syy,
            szz: p.szz + f * q.szz,
            sxy: p.sxy + f * q.sxy,
            sxz: p.sxz + f * q.sxz,
            syz: p.syz + f * q.syz,
        }
    }

    /// The cycle of the point (iy, iz) in deviatoric coordinates (length
    /// sqrt(J2)), the unloaded state first.
    fn cycle(&self, iy: usize, iz: usize, f: f64) -> Vec<[f64; 5]> {
        let mut out = Vec::with_capacity(self.xs.len() + 1);
        out.push([0.0; 5]);
        for ix in 0..self.xs.len() {
            out.push(deviator(&self.stress(ix, iy, iz, f)));
        }
        out
    }

    /// The largest sqrt(J2) and the largest principal shear
    /// (sigma_1 - sigma_3)/2 anywhere under p + f q [p0].
    pub fn max_shear(&self, f: f64) -> (f64, f64) {
        let (mut vm, mut tr) = (0.0f64, 0.0f64);
        for iz in 0..self.zs.len() {
            for iy in 0..self.ys.len() {
                for ix in 0..self.xs.len() {
                    let s = self.stress(ix, iy, iz, f);
                    vm = vm.max(s.von_mises() / 3f64.sqrt());
                    tr = tr.max(0.5 * s.tresca());
                }
            }
        }
        (vm, tr)
    }

    /// The stress range condition: the largest smallest-ball radius of a
    /// cycle [p0]. Cycles whose cheap upper bound (the farthest point from
    /// the middle of their bounding box) cannot beat the best so far are
    /// not solved.
    pub fn range_radius(&self, f: f64, depths: impl Iterator<Item = usize>) -> f64 {
        let mut cand: Vec<(f64, Vec<[f64; 5]>)> = Vec::new();
        let mut best = 0.0f64;
        for iz in depths {
            for iy in 0..self.ys.len() {
                let c = self.cycle(iy, iz, f);
                let mut lo = [f64::INFINITY; 5];
                let mut hi = [f64::NEG_INFINITY; 5];
                let mut far = 0.0f64;
                for v in &c {
                    far = far.max(norm(v));
                    for k in 0..5 {
                        lo[k] = lo[k].min(v[k]);
                        hi[k] = hi[k].max(v[k]);
                    }
                }
                let mid: [f64; 5] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
                let ub = c
                    .iter()
                    .map(|v| {
                        let d: [f64; 5] = std::array::from_fn(|k| v[k] - mid[k]);
                        norm(&d)
                    })
                    .fold(0.0, f64::max);
                // The unloaded state is in the cycle: the ball is at least
                // half the farthest state.
                best = best.max(0.5 * far);
                cand.push((ub, c));
            }
        }
        cand.sort_by(|a, b| b.0.total_cmp(&a.0));
        for (ub, c) in &cand {
            if *ub <= best {
                break;
            }
            best = best.max(min_enclosing_ball(c).1);
        }
        best
    }

    /// Melan's bound with the residual class of the module docs: the
    /// largest radius over the given depths [p0].
    pub fn melan_radius(&self, f: f64, depths: impl Iterator<Item = usize>) -> f64 {
        let mut best = 0.0f64;
        for iz in depths {
            let cycles: Vec<Vec<[f64; 5]>> =
                (0..self.ys.len()).map(|iy| self.cycle(iy, iz, f)).collect();
            best = best.max(melan_of_depth(&cycles));
        }
        best
    }

    /// The exact surface cycle on the centre line y = 0, with the
    /// unloaded state, in deviatoric coordinates (tau_xy = tau_yz = 0
    /// there by symmetry).
    fn centre_line_cycle(&self, f: f64) -> Vec<[f64; 5]> {
        let mut out = vec![[0.0; 5]];
        for (p, q) in self.line_p.iter().zip(&self.line_q) {
            let s = Stress {
                sxx: p[0] + f * q[0],
                syy: p[1] + f * q[1],
                szz: p[2] + f * q[2],
                sxz: p[3] + f * q[3],
                ..Stress::default()
            };
            out.push(deviator(&s));
        }
        out
    }

    /// The x positions of the exact centre-line surface values [a].
    pub fn centre_line_positions(&self) -> &[f64] {
        &self.line_x
    }
}

/// Melan's bound at one depth for the cycles of every lateral position:
/// min over the sigma_yy shift of max over y of min over the sigma_xx
/// shift of the ball's radius [p0].
fn melan_of_depth(cycles: &[Vec<[f64; 5]>]) -> f64 {
    let u1 = [0.5, 0.5 / 3f64.sqrt()];
    let u2 = [-0.5, 0.5 / 3f64.sqrt()];
    let curv = u1[0] * u1[0] + u1[1] * u1[1];
    // Per lateral position: the cycle's in-plane coordinates (v0, v1) and
    // the shear part |(v2, v3, v4)|^2, sorted by the slope along u1
    // (which the sigma_yy shift moves by the same amount for all).
    let rows: Vec<Vec<([f64; 2], f64)>> = cycles
        .iter()
        .map(|c| {
            let mut r: Vec<([f64; 2], f64)> = c
                .iter()
                .map(|v| ([v[0], v[1]], v[2] * v[2] + v[3] * v[3] + v[4] * v[4]))
                .collect();
            r.sort_by(|a, b| {
                let sa = a.0[0] * u1[0] + a.0[1] * u1[1];
                let sb = b.0[0] * u1[0] + b.0[1] * u1[1];
                sb.total_cmp(&sa)
            });
            r
        })
        .collect();
    let scale = rows
        .iter()
        .flatten()
        .map(|(p, w)| (p[0] * p[0] + p[1] * p[1] + w).sqrt())
        .fold(0.0, f64::max);
    if scale == 0.0 {
        return 0.0;
    }
    let mut lines: Vec<(f64, f64)> = Vec::new();
    // max over y of min over the sigma_xx shift r1, at the sigma_yy shift
    // r2: |p + r2 u2 + r1 u1|^2 + w = curv r1^2 + 2 r1 (p + r2 u2).u1 +
    // |p + r2 u2|^2 + w.
    let mut depth_value = |r2: f64| {
        let mut worst = 0.0f64;
        for row in &rows {
            lines.clear();
            for (p, w) in row {
                let s = [p[0] + r2 * u2[0], p[1] + r2 * u2[1]];
                let b = -2.0 * (s[0] * u1[0] + s[1] * u1[1]);
                lines.push((b, s[0] * s[0] + s[1] * s[1] + w));
            }
            // Sorted by descending p.u1: ascending slope -2 p.u1.
            worst = worst.max(min_parabola_over_lines(curv, &lines).1);
        }
        worst
    };
    // The centre stays within the cycle's extent: |r2| <= 4 scale is
    // ample.
    let (_, v) = golden_min(-4.0 * scale, 4.0 * scale, 1e-10 * scale, &mut depth_value);
    v.max(0.0).sqrt()
}

/// The exact surface stresses of the ellipse on the centre line y = 0
/// ([`crate::surface::surface_stresses_full_sliding`]: Johnson 1985,
/// eqs. 3.42-3.43, Hamilton & Goodman 1966), in this module's frame (z
/// into the body: tau_xz = -q): every 0.0025 a over |x| <= 1.5 a (the
/// contact edges x = +-a among them), every 0.05 a beyond, to
/// `x_range`.
fn centre_line_surface(grid: &PointGrid) -> (Vec<f64>, Vec<[f64; 4]>, Vec<[f64; 4]>) {
    let mut xs: Vec<f64> = (-600..=600).map(|i| i as f64 * 0.0025).collect();
    let far = (grid.x_range / 0.05).round() as i64;
    for i in 31..=far.max(30) {
        xs.push(i as f64 * 0.05);
        xs.push(-(i as f64) * 0.05);
    }
    let mut px = Vec::with_capacity(xs.len());
    let mut qx = Vec::with_capacity(xs.len());
    const A: f64 = 0.01;
    let (Ok(e), Ok(nu)) = (
        crate::hertz::ContactEllipse::new(A, A * grid.b_over_a),
        crate::limits::POISSON_RATIO.check(grid.nu),
    ) else {
        return (Vec::new(), Vec::new(), Vec::new());
    };
    // Any size and load: lengths are scaled by a, stresses by p0.
    let n = 1e5;
    let p0 = e.max_pressure(n);
    let mut keep = Vec::with_capacity(xs.len());
    for &x in &xs {
        let (Ok(s0), Ok(s1)) = (
            crate::surface::surface_stresses_full_sliding(&e, n, 0.0, nu, A * x),
            crate::surface::surface_stresses_full_sliding(&e, n, 1.0, nu, A * x),
        ) else {
            continue;
        };
        keep.push(x);
        px.push([s0.sigma_x / p0, s0.sigma_y / p0, s0.sigma_z / p0, 0.0]);
        qx.push([
            (s1.sigma_x - s0.sigma_x) / p0,
            (s1.sigma_y - s0.sigma_y) / p0,
            (s1.sigma_z - s0.sigma_z) / p0,
            -(s1.tau_xz - s0.tau_xz) / p0,
        ]);
    }
    (keep, px, qx)
}

/// Deviatoric coordinates of a stress, of Euclidean length sqrt(J2).
fn deviator(s: &Stress) -> [f64; 5] {
    [
        0.5 * (s.sxx - s.syy),
        (s.sxx + s.syy - 2.0 * s.szz) / (2.0 * 3f64.sqrt()),
        s.sxy,
        s.sxz,
        s.syz,
    ]
}

fn norm(v: &[f64; 5]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The four limits of the point-contact map at traction coefficient `f`,
/// p0/k, from a computed field.
pub fn point_contact_limits(field: &PointContactField, f: f64) -> ShakedownLimits {
    let nz = field.zs.len();
    // The lattice below the surface; on the surface's centre line the
    // exact values as well (the lattice samples cell centres, half a cell
    // from the contact edge, and the traction's surface stresses there
    // converge only as sqrt(h): they set the limits once f > 0.25).
    let line = field.centre_line_cycle(f);
    let line_vm = line.iter().map(norm).fold(0.0, f64::max);
    let line_range = min_enclosing_ball(&line).1;
    let line_melan = melan_of_depth(std::slice::from_ref(&line));
    let (vm, _) = field.max_shear(f);
    let vm = vm.max(line_vm);
    let range = field.range_radius(f, 0..nz).max(line_range);
    let melan = field.melan_radius(f, 0..nz).max(line_melan);
    let surface = field.melan_radius(f, 0..1).max(line_melan);
    ShakedownLimits {
        elastic_limit: 1.0 / vm,
        elastic_shakedown: 1.0 / melan,
        plastic_shakedown: 1.0 / range,
        surface: 1.0 / surface,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviator_length_is_root_j2() {
        let s = Stress {
            sxx: 3.0,
            syy: -1.0,
            szz: 0.5,
            sxy: 0.2,
            sxz: -0.7,
            syz: 0.4,
        };
        let j2 = s.von_mises().powi(2) / 3.0;
        assert!((norm(&deviator(&s)).powi(2) - j2).abs() < 1e-12);
        // A residual sigma_xx = r shifts the deviator by r u1.
        let mut t = s;
        t.sxx += 0.8;
        let (a, b) = (deviator(&s), deviator(&t));
        assert!((b[0] - a[0] - 0.4).abs() < 1e-15);
        assert!((b[1] - a[1] - 0.4 / 3f64.sqrt()).abs() < 1e-15);
    }
}
