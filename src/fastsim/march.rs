//! The march of FASTSIM along the strips, and its reusable workspace.
//!
//! The totals need no per-element storage: each strip is marched from the
//! leading edge with the element centres and pressures computed on the
//! fly from two column tables (nx values: the centre in units of the
//! strip's half-length and the pressure shape along the strip) and two
//! strip tables (ny values: half-length and peak pressure of the strip),
//! so a solve touches O(nx + ny) memory. The element map is filled by the
//! same march only when [`GridMethod::map`] asks for it.

use super::{
    flexibilities_for_options, FastsimOptions, FastsimResult, Flexibilities, TractionBound,
};
use crate::contact::Contact;
use crate::creepage::Creepage;
use crate::map::{ElementMap, GridMethod};
use std::cell::{OnceCell, RefCell};
use std::f64::consts::PI;

mod simd;

/// What the geometry tables were built for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct GeometryKey {
    nx: usize,
    ny: usize,
    a: f64,
    b: f64,
    normal_load: f64,
    bound: TractionBound,
}

/// The creepage-dependent constants of the last solve, from which any
/// strip can be marched again (for the map, or strip by strip).
#[derive(Debug, Clone, Copy, PartialEq)]
struct MarchInput {
    xi: f64,
    phi: f64,
    /// d p_y per unit travel is gy0 + gy1 x (Handbook eq. 4.28).
    gy0: f64,
    gy1: f64,
    mu: f64,
    l: Flexibilities,
}

/// Reusable FASTSIM workspace: the strip and column tables of the grid
/// (rebuilt only when the grid, ellipse, load or bound change), the
/// inputs of the last solve, and the element map of the last solve, built
/// on the first call of [`GridMethod::map`] after the solve (see
/// [`ElementMap`] for its layout: strip j is row j, y increasing from -b,
/// each from the leading edge).
///
/// A solve allocates nothing once the tables exist (O(nx + ny) memory); a
/// map of the same grid as the previous one reuses that map's buffers.
#[derive(Debug, Clone, Default)]
pub struct FastsimSolver {
    key: Option<GeometryKey>,
    nx: usize,
    dy: f64,
    total_area: f64,
    pressure_scale: f64,
    peak_pressure: f64,
    /// Per strip j: centre y_j, element length dx_j, half-length a_j, and
    /// the peak pressure of the strip (scaled) p_j, so that the element
    /// pressure is p_j * shape_i.
    strip_y: Vec<f64>,
    strip_dx: Vec<f64>,
    strip_a: Vec<f64>,
    strip_p: Vec<f64>,
    /// Per column i (0 at the leading edge): centre x_i / a_j and the
    /// pressure shape sqrt(1 - t_i^2) (elliptic) or 1 - t_i^2 (parabolic).
    col_t: Vec<f64>,
    col_shape: Vec<f64>,
    /// shape_i^2 (1 - t_i^2 or its square), for the adhesion test.
    col_shape2: Vec<f64>,
    last: Option<MarchInput>,
    slip_fraction: f64,
    /// The map of the last solve, once asked for.
    map: OnceCell<ElementMap>,
    /// The buffers of an earlier map, reused by the next one.
    spare: RefCell<ElementMap>,
}

/// One element of the march: the trial traction (tx, ty) from the
/// previous one, saturated on the bound (Kalker 1982; Handbook eq. 4.33).
/// `bound2` is the square of `bound`, taken from its own table so that the
/// adhesion test needs one multiplication.
#[inline(always)]
fn element(
    tx: f64,
    ty: f64,
    bound: f64,
    bound2: f64,
    lx_per_step: f64,
    ly_per_step: f64,
) -> (f64, f64, f64, f64, bool) {
    let t2 = tx * tx + ty * ty;
    if t2 > bound2 {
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

/// One element of a strip as the march leaves it (the map's values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripElement {
    /// Centre x \[m\].
    pub x: f64,
    /// Pressure p_n at the centre \[Pa\].
    pub pressure: f64,
    /// Traction on the wheel (p_x, p_y) \[Pa\].
    pub px: f64,
    /// See `px`.
    pub py: f64,
    /// Slip per unit rolling speed (s_x, s_y) [-], zero in adhesion.
    pub sx: f64,
    /// See `sx`.
    pub sy: f64,
    /// True in slip.
    pub slipping: bool,
}

/// Receives the elements of a strip in march order (i = 0 at the leading
/// edge). The totals march uses a sink that drops them.
pub trait StripSink {
    /// Element `i` of the strip.
    fn element(&mut self, i: usize, e: &StripElement);
}

/// Drops every element (the totals-only march).
struct NoSink;

impl StripSink for NoSink {
    #[inline(always)]
    fn element(&mut self, _: usize, _: &StripElement) {}
}

impl<F: FnMut(usize, &StripElement)> StripSink for F {
    #[inline(always)]
    fn element(&mut self, i: usize, e: &StripElement) {
        self(i, e)
    }
}

/// One strip's share of the totals.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StripTotals {
    /// Strip centre y_j \[m\].
    pub y: f64,
    /// Element length dx_j \[m\] (the width is 2b/ny).
    pub dx: f64,
    /// Force on the wheel from this strip (Fx, Fy) \[N\].
    pub fx: f64,
    /// See `fx`.
    pub fy: f64,
    /// Moment about the contact centre [N m].
    pub mz: f64,
    /// Slipping area [m^2].
    pub slip_area: f64,
    /// Friction power per rolling speed \[N\].
    pub power: f64,
}

/// The march along one strip, from the leading edge (Handbook eq. 4.33).
#[derive(Clone, Copy, Default)]
struct StripMarch {
    y: f64,
    /// Half-length a_j and peak traction bound mu p_j of the strip (and
    /// its square).
    aj: f64,
    bmu: f64,
    bmu2: f64,
    dx: f64,
    half: f64,
    /// d p_x per unit travel, -(xi/L_x - phi y/L_spin), and per step.
    gx: f64,
    dpx: f64,
    /// d p_y per unit travel is gy0 + gy1 x; per step from the centre
    /// x = a_j t it is c0 + c1 t (spin term at the middle of the step).
    gy0: f64,
    gy1: f64,
    c0: f64,
    c1: f64,
    /// L_x / dx and L_y / dx.
    lxs: f64,
    lys: f64,
    prev: (f64, f64),
    sum_px: f64,
    sum_py: f64,
    /// sum of t p_y (the moment arm x = a_j t, a_j applied at the end).
    sum_tpy: f64,
    n_slip: u32,
    sum_pow: f64,
}

impl StripMarch {
    fn new(solver: &FastsimSolver, j: usize, m: &MarchInput) -> Self {
        let (y, dx, aj) = (solver.strip_y[j], solver.strip_dx[j], solver.strip_a[j]);
        let l = &m.l;
        // Handbook eq. 4.27 with the sign for forces on the wheel.
        let gx = -(m.xi / l.longitudinal - m.phi * y / l.spin);
        let half = 0.5 * dx;
        let bmu = m.mu * solver.strip_p[j];
        StripMarch {
            y,
            aj,
            bmu,
            bmu2: bmu * bmu,
            dx,
            half,
            gx,
            dpx: gx * dx,
            gy0: m.gy0,
            gy1: m.gy1,
            // (gy0 + gy1 (a_j t + dx/2)) dx
            c0: (m.gy0 + m.gy1 * half) * dx,
            c1: m.gy1 * aj * dx,
            lxs: l.longitudinal / dx,
            lys: l.lateral / dx,
            prev: (0.0, 0.0),
            sum_px: 0.0,
            sum_py: 0.0,
            sum_tpy: 0.0,
            n_slip: 0,
            sum_pow: 0.0,
        }
    }

    /// First element: half a step from the leading edge (p = 0), spin
    /// term at the middle of that step.
    #[inline(always)]
    fn first<S: StripSink>(&mut self, t: f64, shape: f64, shape2: f64, sink: &mut S) {
        let x0 = self.aj * t;
        let h = self.half;
        let (px, py, sx, sy, slipping) = element(
            self.gx * h,
            (self.gy0 + self.gy1 * (x0 + 0.5 * h)) * h,
            self.bmu * shape,
            self.bmu2 * shape2,
            2.0 * self.lxs,
            2.0 * self.lys,
        );
        self.sum_px = px;
        self.sum_py = py;
        self.sum_tpy = t * py;
        self.n_slip = slipping as u32;
        // Power of the half step with the step-mean traction p/2 (p_0 = 0):
        // -(p/2 . s) dx/2. `sum_pow` collects -((p_prev + p) . s) per full
        // step dx and is multiplied by dx/2 in `finish`, so this half step
        // enters as -(p . s)/2.
        self.sum_pow = -0.5 * (px * sx + py * sy);
        self.prev = (px, py);
        self.emit(sink, 0, x0, (px, py, sx, sy, slipping));
    }

    /// Element i >= 1: a full step dx from the previous centre. No
    /// division and no square root unless the element slips, and all the
    /// work of a slipping element in one branch: the size-optimised wasm
    /// build (the page's module) does not merge a second test of the same
    /// condition, and took 20 % longer per element with it (interleaved in
    /// one headless Chromium, 100 x 100 and 1000 x 1000; natively no
    /// change). The results are the same to the bit.
    #[inline(always)]
    fn step<S: StripSink>(&mut self, i: usize, t: f64, shape: f64, shape2: f64, sink: &mut S) {
        let (qx, qy) = self.prev;
        let tx = qx + self.dpx;
        let ty = qy + (self.c0 + self.c1 * t);
        let t2 = tx * tx + ty * ty;
        let (px, py) = if t2 > self.bmu2 * shape2 {
            let k = self.bmu * shape / t2.sqrt();
            let (px, py) = (k * tx, k * ty);
            let (sx, sy) = (self.lxs * (px - tx), self.lys * (py - ty));
            self.n_slip += 1;
            self.sum_pow -= (px + qx) * sx + (py + qy) * sy;
            self.emit(sink, i, self.aj * t, (px, py, sx, sy, true));
            (px, py)
        } else {
            self.emit(sink, i, self.aj * t, (tx, ty, 0.0, 0.0, false));
            (tx, ty)
        };
        self.sum_px += px;
        self.sum_py += py;
        self.sum_tpy += t * py;
        self.prev = (px, py);
    }

    /// Hands the element to the sink (without its pressure, which only a
    /// sink that keeps it needs: [`FastsimSolver::march_strip`] adds it).
    #[inline(always)]
    fn emit<S: StripSink>(
        &self,
        sink: &mut S,
        i: usize,
        x: f64,
        (px, py, sx, sy, slipping): (f64, f64, f64, f64, bool),
    ) {
        let e = StripElement {
            x,
            pressure: 0.0,
            px,
            py,
            sx,
            sy,
            slipping,
        };
        sink.element(i, &e);
    }

    /// The strip's forces, slip area and friction power; `t_last` is the
    /// last element centre over a_j.
    fn finish(&self, t_last: f64, l: &Flexibilities, dy: f64) -> StripTotals {
        let x_last = self.aj * t_last;
        let dx = self.dx;
        // Trailing half step to x = -a_j, where the bound is zero: the
        // traction drops to 0 and the stored elastic energy is released by
        // slip, -(p_mean . s) dx/2 with p_mean = p/2, s = w' - L p/(dx/2),
        // w' = -L g.
        let (px, py) = self.prev;
        let xm = x_last - 0.25 * dx;
        let release = 0.25
            * dx
            * (px * self.gx * l.longitudinal + py * (self.gy0 + self.gy1 * xm) * l.lateral)
            + 0.5 * (l.longitudinal * px * px + l.lateral * py * py);
        let da = dx * dy;
        StripTotals {
            y: self.y,
            dx,
            fx: self.sum_px * da,
            fy: self.sum_py * da,
            mz: (self.aj * self.sum_tpy - self.y * self.sum_px) * da,
            slip_area: self.n_slip as f64 * da,
            power: 0.5 * self.sum_pow * da + release * dy,
        }
    }
}

/// Sums over the strips, in strip order.
#[derive(Default)]
struct Totals {
    fx: f64,
    fy: f64,
    mz: f64,
    slip_area: f64,
    power: f64,
}

impl Totals {
    fn add(&mut self, s: &StripTotals) {
        self.fx += s.fx;
        self.fy += s.fy;
        self.mz += s.mz;
        self.slip_area += s.slip_area;
        self.power += s.power;
    }
}

impl FastsimSolver {
    /// An empty workspace; buffers grow on the first solve.
    pub fn new() -> Self {
        Self::default()
    }

    /// Builds the strip and column tables when the grid, ellipse, load or
    /// bound changed.
    fn prepare(&mut self, contact: &Contact, options: &FastsimOptions) {
        let key = GeometryKey {
            nx: options.nx,
            ny: options.ny,
            a: contact.a(),
            b: contact.b(),
            normal_load: contact.normal_load(),
            bound: options.bound,
        };
        if self.key == Some(key) {
            return;
        }
        let (nx, ny) = (options.nx, options.ny);
        let (a, b) = (contact.a(), contact.b());
        let dy = 2.0 * b / ny as f64;
        // Peak pressure: Hertz p0 = 3N/(2 pi a b) (seed 001 eq. 1) or
        // Kalker's parabola 2N/(pi a b) (Kalker 1982).
        let peak = match options.bound {
            TractionBound::Elliptic => contact.max_pressure(),
            TractionBound::Parabolic => 2.0 * contact.normal_load() / (PI * a * b),
        };
        // 1 - x^2/a^2 - y^2/b^2 = (1 - ty^2)(1 - tx^2) at a centre, so the
        // pressure is a strip factor times a column factor.
        let shape = |e: f64| match options.bound {
            TractionBound::Elliptic => e.sqrt(),
            TractionBound::Parabolic => e,
        };
        self.col_t.clear();
        self.col_shape.clear();
        self.col_shape2.clear();
        let mut shape_sum = 0.0;
        for i in 0..nx {
            let tx = (nx as f64 - (2 * i + 1) as f64) / nx as f64;
            let ex = 1.0 - tx * tx;
            let s = shape(ex);
            self.col_t.push(tx);
            self.col_shape.push(s);
            self.col_shape2.push(match options.bound {
                TractionBound::Elliptic => ex,
                TractionBound::Parabolic => ex * ex,
            });
            shape_sum += s;
        }
        for v in [
            &mut self.strip_y,
            &mut self.strip_dx,
            &mut self.strip_a,
            &mut self.strip_p,
        ] {
            v.clear();
        }
        let mut total_area = 0.0;
        let mut total_load = 0.0;
        for j in 0..ny {
            // Exactly antisymmetric in j <-> ny - 1 - j.
            let ty = ((2 * j + 1) as f64 - ny as f64) / ny as f64;
            let ey = 1.0 - ty * ty;
            let aj = a * ey.sqrt();
            let dxj = 2.0 * aj / nx as f64;
            let pj = peak * shape(ey);
            self.strip_y.push(b * ty);
            self.strip_dx.push(dxj);
            self.strip_a.push(aj);
            self.strip_p.push(pj);
            total_load += pj * shape_sum * dxj * dy;
            total_area += 2.0 * aj * dy;
        }
        // Scale so that the element pressures carry N exactly.
        let scale = contact.normal_load() / total_load;
        for p in &mut self.strip_p {
            *p *= scale;
        }
        self.nx = nx;
        self.dy = dy;
        self.pressure_scale = scale;
        self.peak_pressure = peak * scale;
        self.total_area = total_area;
        self.key = Some(key);
    }

    /// Marches strip `j` with the inputs `m`, every element to `sink`.
    #[inline(always)]
    fn march_one<S: StripSink>(&self, j: usize, m: &MarchInput, sink: &mut S) -> StripTotals {
        let mut s = StripMarch::new(self, j, m);
        let nx = self.nx;
        let (t, shape, shape2) = (
            &self.col_t[..nx],
            &self.col_shape[..nx],
            &self.col_shape2[..nx],
        );
        s.first(t[0], shape[0], shape2[0], sink);
        for i in 1..nx {
            s.step(i, t[i], shape[i], shape2[i], sink);
        }
        s.finish(t[t.len() - 1], &m.l, self.dy)
    }

    /// Marches strips j..j + 2P together, dropping the elements and
    /// adding each strip's totals to `totals` in strip order: the latency
    /// of one strip's saturation (a square root and a division on the
    /// chain from element to element) overlaps the others' work, and on
    /// WebAssembly and x86-64 two strips share each instruction
    /// ([`simd`]). Measured in one process, interleaved with the scalar
    /// four-strip march this replaced, ns per element: partial-slip
    /// reference case 1000 x 1000 2.74 -> 1.73 natively, 3.36 -> 2.14 in
    /// headless Chromium; 100 x 100 3.02 -> 1.92 and 3.80 -> 2.78; a
    /// 100-point saturation curve on 40 x 40, 0.82 -> 0.56 ms natively,
    /// 1.1 -> 0.8 ms in Chromium. Four strips in lane pairs were as fast
    /// natively and 10 % slower in Chromium; two strips, one pair, a third
    /// slower (one saturation chain in flight). The block is filled in
    /// place: built by `array::from_fn` and its totals returned by value,
    /// it cost a call and a copy per strip, a third of the time on short
    /// strips.
    fn march_block<const P: usize>(&self, j: usize, m: &MarchInput, totals: &mut Totals) {
        let mut s = [[StripMarch::default(); 2]; P];
        for (k, pair) in s.iter_mut().enumerate() {
            for (l, q) in pair.iter_mut().enumerate() {
                *q = StripMarch::new(self, j + 2 * k + l, m);
            }
        }
        let nx = self.nx;
        let (t, shape, shape2) = (
            &self.col_t[..nx],
            &self.col_shape[..nx],
            &self.col_shape2[..nx],
        );
        for q in s.iter_mut().flatten() {
            q.first(t[0], shape[0], shape2[0], &mut NoSink);
        }
        simd::march_columns(&mut s, t, shape, shape2);
        let last = t[t.len() - 1];
        for q in s.iter().flatten() {
            totals.add(&q.finish(last, &m.l, self.dy));
        }
    }

    fn march(
        &mut self,
        contact: &Contact,
        creepage: &Creepage,
        options: &FastsimOptions,
    ) -> FastsimResult {
        self.prepare(contact, options);
        let chosen = flexibilities_for_options(contact, creepage, options);
        let l = chosen.flexibilities;
        let Creepage {
            longitudinal: xi,
            lateral: eta,
            spin: phi,
        } = *creepage;
        // Rates of change of the adhesive traction per unit of travel
        // (Handbook eq. 4.28, signs for forces on the wheel).
        let m = MarchInput {
            xi,
            phi,
            gy0: -eta / l.lateral,
            gy1: -phi / l.spin,
            // One friction coefficient for the whole contact: the
            // contact's, or Modified FASTSIM's falling law at this creepage.
            mu: chosen.friction,
            l,
        };
        let ny = self.strip_y.len();
        let mut totals = Totals::default();
        let mut j = 0;
        // Eight strips at a time, then four and two, then one by one.
        while j + 8 <= ny {
            self.march_block::<4>(j, &m, &mut totals);
            j += 8;
        }
        if j + 4 <= ny {
            self.march_block::<2>(j, &m, &mut totals);
            j += 4;
        }
        if j + 2 <= ny {
            self.march_block::<1>(j, &m, &mut totals);
            j += 2;
        }
        // The last strip of an odd count.
        if j < ny {
            totals.add(&self.march_one(j, &m, &mut NoSink));
        }
        let Totals {
            fx,
            fy,
            mz,
            slip_area,
            power,
        } = totals;
        let slip_fraction = (slip_area / self.total_area).clamp(0.0, 1.0);
        self.slip_fraction = slip_fraction;
        self.last = Some(m);
        // The map of the previous solve is stale: keep its buffers.
        if let Some(old) = self.map.take() {
            *self.spare.get_mut() = old;
        }
        FastsimResult {
            fx,
            fy,
            mz,
            slip_fraction,
            friction_power_per_speed: power,
            flexibilities: l,
            blend_weight: chosen.blend_weight,
            reduction_factor: chosen.reduction_factor,
            friction_used: chosen.friction,
        }
    }

    /// The factor applied to the centre pressures so that they sum to N
    /// (1 + O(n^-1.5); 0 before the first solve).
    pub fn pressure_scale(&self) -> f64 {
        self.pressure_scale
    }

    /// Number of strips of the last solve (0 before the first).
    pub fn strips(&self) -> usize {
        if self.last.is_some() {
            self.strip_y.len()
        } else {
            0
        }
    }

    /// Marches strip `j` (0 at y = -b) of the last solve again, handing
    /// each element (with its pressure) to `sink`, and returns the strip's
    /// share of the totals: the same arithmetic as the solve, so the
    /// strips' shares add up to the solve's totals. For methods built on
    /// FASTSIM strip by strip (FaStrip) and for the map.
    ///
    /// # Panics
    /// If `j >= self.strips()`.
    pub fn march_strip<S: StripSink>(&self, j: usize, sink: &mut S) -> StripTotals {
        let m = self.last.expect("march_strip: no solve yet");
        assert!(
            j < self.strip_y.len(),
            "march_strip: strip {j} out of range"
        );
        let pj = self.strip_p[j];
        let shape = &self.col_shape[..self.nx];
        self.march_one(j, &m, &mut |i: usize, e: &StripElement| {
            let e = StripElement {
                pressure: pj * shape[i],
                ..*e
            };
            sink.element(i, &e);
        })
    }

    /// Fills `map` with the elements of the last solve (strip j is row j),
    /// reusing its buffers: the map itself, or the one of a method built
    /// on this solve (FaStrip).
    pub(crate) fn fill_map(&self, map: &mut ElementMap) {
        let (nx, ny) = (self.nx, self.strip_y.len());
        let key = self.key.expect("fill_map after a solve");
        map.reset("fastsim", nx, ny, key.a, key.b);
        let n = nx * ny;
        for v in [
            &mut map.x,
            &mut map.y,
            &mut map.dx,
            &mut map.dy,
            &mut map.pressure,
            &mut map.px,
            &mut map.py,
            &mut map.sx,
            &mut map.sy,
        ] {
            v.resize(n, 0.0);
        }
        map.slip.resize(n, 0);
        for j in 0..ny {
            let (y, dx) = (self.strip_y[j], self.strip_dx[j]);
            let k0 = j * nx;
            let dy = self.dy;
            self.march_strip(j, &mut |i: usize, e: &StripElement| {
                let k = k0 + i;
                map.x[k] = e.x;
                map.y[k] = y;
                map.dx[k] = dx;
                map.dy[k] = dy;
                map.pressure[k] = e.pressure;
                map.px[k] = e.px;
                map.py[k] = e.py;
                map.sx[k] = e.sx;
                map.sy[k] = e.sy;
                map.slip[k] = e.slipping as u8;
            });
        }
        map.peak_pressure = self.peak_pressure;
        map.friction = self.last.map_or(0.0, |m| m.mu);
        map.slip_fraction = self.slip_fraction;
    }
}

impl GridMethod for FastsimSolver {
    type Options = FastsimOptions;
    type Totals = FastsimResult;

    fn solve_checked(
        &mut self,
        contact: &Contact,
        creepage: &Creepage,
        options: &FastsimOptions,
    ) -> FastsimResult {
        self.march(contact, creepage, options)
    }

    /// The element map of the last solve, marched again on the first call
    /// after a solve (the solve itself keeps no per-element arrays).
    fn map(&self) -> &ElementMap {
        self.map.get_or_init(|| {
            let mut map = std::mem::take(&mut *self.spare.borrow_mut());
            if self.last.is_some() {
                self.fill_map(&mut map);
            } else {
                map = ElementMap::default();
            }
            map
        })
    }
}
