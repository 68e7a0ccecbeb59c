//! The march of a block of strips, two strips per instruction: strips
//! j, j + 1 in one pair of f64 lanes, j + 2, j + 3 in the next, and so
//! on, in WebAssembly's 128-bit SIMD (the page's module) or SSE2 (every
//! x86-64 processor); elsewhere strip by strip, element by element.
//!
//! Each lane does the scalar [`StripMarch::step`]'s operations in its
//! order (IEEE addition, multiplication, division and square root are
//! correctly rounded per lane, and Rust fuses no multiply-add), so the
//! totals are the same to the bit: tests/common/lane_pairs.rs compares
//! them with the strip march, natively and in the browser. A pair with no slipping lane
//! costs no square root or division; a pair with one computes the
//! saturation in both lanes and keeps it where the lane slips, so the
//! saturation's chain from element to element (a square root and a
//! division) serves two strips at a time.

use super::StripMarch;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod lanes {
    use core::arch::wasm32::*;

    /// Two f64 lanes.
    #[derive(Clone, Copy)]
    pub struct F2(v128);
    /// A per-lane test: all ones where true.
    #[derive(Clone, Copy)]
    pub struct Mask(v128);
    /// Two counters.
    #[derive(Clone, Copy)]
    pub struct Count(v128);

    impl F2 {
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> Self {
            F2(f64x2(a, b))
        }
        #[inline(always)]
        pub fn splat(a: f64) -> Self {
            F2(f64x2_splat(a))
        }
        #[inline(always)]
        pub fn lanes(self) -> [f64; 2] {
            [
                f64x2_extract_lane::<0>(self.0),
                f64x2_extract_lane::<1>(self.0),
            ]
        }
        #[inline(always)]
        pub fn add(self, o: Self) -> Self {
            F2(f64x2_add(self.0, o.0))
        }
        #[inline(always)]
        pub fn sub(self, o: Self) -> Self {
            F2(f64x2_sub(self.0, o.0))
        }
        #[inline(always)]
        pub fn mul(self, o: Self) -> Self {
            F2(f64x2_mul(self.0, o.0))
        }
        #[inline(always)]
        pub fn div(self, o: Self) -> Self {
            F2(f64x2_div(self.0, o.0))
        }
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            F2(f64x2_sqrt(self.0))
        }
        #[inline(always)]
        pub fn gt(self, o: Self) -> Mask {
            Mask(f64x2_gt(self.0, o.0))
        }
    }

    impl Mask {
        #[inline(always)]
        pub fn any(self) -> bool {
            v128_any_true(self.0)
        }
        /// `a` where true, `b` elsewhere.
        #[inline(always)]
        pub fn select(self, a: F2, b: F2) -> F2 {
            F2(v128_bitselect(a.0, b.0, self.0))
        }
        /// `a` where true, +0 elsewhere.
        #[inline(always)]
        pub fn keep(self, a: F2) -> F2 {
            F2(v128_and(a.0, self.0))
        }
    }

    impl Count {
        #[inline(always)]
        pub fn new(a: u32, b: u32) -> Self {
            Count(i64x2(a as i64, b as i64))
        }
        /// One more where the mask is true (its lanes are -1 there).
        #[inline(always)]
        pub fn add(self, m: Mask) -> Self {
            Count(i64x2_sub(self.0, m.0))
        }
        #[inline(always)]
        pub fn lanes(self) -> [u32; 2] {
            [
                i64x2_extract_lane::<0>(self.0) as u32,
                i64x2_extract_lane::<1>(self.0) as u32,
            ]
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[allow(unused_unsafe)] // SSE2 is in every x86-64 target's baseline.
mod lanes {
    use core::arch::x86_64::*;

    /// Two f64 lanes.
    #[derive(Clone, Copy)]
    pub struct F2(__m128d);
    /// A per-lane test: all ones where true.
    #[derive(Clone, Copy)]
    pub struct Mask(__m128d);
    /// Two counters.
    #[derive(Clone, Copy)]
    pub struct Count(__m128i);

    impl F2 {
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> Self {
            // _mm_set_pd takes the high lane first.
            F2(unsafe { _mm_set_pd(b, a) })
        }
        #[inline(always)]
        pub fn splat(a: f64) -> Self {
            F2(unsafe { _mm_set1_pd(a) })
        }
        #[inline(always)]
        pub fn lanes(self) -> [f64; 2] {
            let mut out = [0.0; 2];
            unsafe { _mm_storeu_pd(out.as_mut_ptr(), self.0) };
            out
        }
        #[inline(always)]
        pub fn add(self, o: Self) -> Self {
            F2(unsafe { _mm_add_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn sub(self, o: Self) -> Self {
            F2(unsafe { _mm_sub_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn mul(self, o: Self) -> Self {
            F2(unsafe { _mm_mul_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn div(self, o: Self) -> Self {
            F2(unsafe { _mm_div_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            F2(unsafe { _mm_sqrt_pd(self.0) })
        }
        #[inline(always)]
        pub fn gt(self, o: Self) -> Mask {
            Mask(unsafe { _mm_cmpgt_pd(self.0, o.0) })
        }
    }

    impl Mask {
        #[inline(always)]
        pub fn any(self) -> bool {
            unsafe { _mm_movemask_pd(self.0) != 0 }
        }
        /// `a` where true, `b` elsewhere.
        #[inline(always)]
        pub fn select(self, a: F2, b: F2) -> F2 {
            F2(unsafe { _mm_or_pd(_mm_and_pd(self.0, a.0), _mm_andnot_pd(self.0, b.0)) })
        }
        /// `a` where true, +0 elsewhere.
        #[inline(always)]
        pub fn keep(self, a: F2) -> F2 {
            F2(unsafe { _mm_and_pd(self.0, a.0) })
        }
    }

    impl Count {
        #[inline(always)]
        pub fn new(a: u32, b: u32) -> Self {
            Count(unsafe { _mm_set_epi64x(b as i64, a as i64) })
        }
        /// One more where the mask is true (its lanes are -1 there).
        #[inline(always)]
        pub fn add(self, m: Mask) -> Self {
            Count(unsafe { _mm_sub_epi64(self.0, _mm_castpd_si128(m.0)) })
        }
        #[inline(always)]
        pub fn lanes(self) -> [u32; 2] {
            let mut out = [0i64; 2];
            unsafe { _mm_storeu_si128(out.as_mut_ptr().cast(), self.0) };
            [out[0] as u32, out[1] as u32]
        }
    }
}

#[cfg(any(
    all(target_arch = "wasm32", target_feature = "simd128"),
    target_arch = "x86_64"
))]
mod pairs {
    use super::lanes::{Count, Mask, F2};
    use super::StripMarch;

    /// Two strips' march state, lane 0 the first strip.
    struct Pair {
        qx: F2,
        qy: F2,
        dpx: F2,
        c0: F2,
        c1: F2,
        bmu: F2,
        bmu2: F2,
        lxs: F2,
        lys: F2,
        sum_px: F2,
        sum_py: F2,
        sum_tpy: F2,
        sum_pow: F2,
        n_slip: Count,
    }

    impl Pair {
        fn load(a: &StripMarch, b: &StripMarch) -> Self {
            let two = |f: fn(&StripMarch) -> f64| F2::new(f(a), f(b));
            Pair {
                qx: two(|s| s.prev.0),
                qy: two(|s| s.prev.1),
                dpx: two(|s| s.dpx),
                c0: two(|s| s.c0),
                c1: two(|s| s.c1),
                bmu: two(|s| s.bmu),
                bmu2: two(|s| s.bmu2),
                lxs: two(|s| s.lxs),
                lys: two(|s| s.lys),
                sum_px: two(|s| s.sum_px),
                sum_py: two(|s| s.sum_py),
                sum_tpy: two(|s| s.sum_tpy),
                sum_pow: two(|s| s.sum_pow),
                n_slip: Count::new(a.n_slip, b.n_slip),
            }
        }

        fn store(&self, a: &mut StripMarch, b: &mut StripMarch) {
            let (qx, qy) = (self.qx.lanes(), self.qy.lanes());
            let (px, py) = (self.sum_px.lanes(), self.sum_py.lanes());
            let (tpy, pow) = (self.sum_tpy.lanes(), self.sum_pow.lanes());
            let n = self.n_slip.lanes();
            for (k, s) in [a, b].into_iter().enumerate() {
                s.prev = (qx[k], qy[k]);
                s.sum_px = px[k];
                s.sum_py = py[k];
                s.sum_tpy = tpy[k];
                s.sum_pow = pow[k];
                s.n_slip = n[k];
            }
        }

        /// [`StripMarch::step`] in both lanes.
        #[inline(always)]
        fn step(&mut self, t: F2, shape: F2, shape2: F2) {
            let (qx, qy) = (self.qx, self.qy);
            let tx = qx.add(self.dpx);
            let ty = qy.add(self.c0.add(self.c1.mul(t)));
            let t2 = tx.mul(tx).add(ty.mul(ty));
            let slip: Mask = t2.gt(self.bmu2.mul(shape2));
            let (px, py) = if slip.any() {
                let k = self.bmu.mul(shape).div(t2.sqrt());
                let (kx, ky) = (k.mul(tx), k.mul(ty));
                let sx = self.lxs.mul(kx.sub(tx));
                let sy = self.lys.mul(ky.sub(ty));
                let pow = kx.add(qx).mul(sx).add(ky.add(qy).mul(sy));
                // An adhering lane subtracts +0: its sum keeps its bits, as
                // the scalar march's untaken branch.
                self.sum_pow = self.sum_pow.sub(slip.keep(pow));
                self.n_slip = self.n_slip.add(slip);
                (slip.select(kx, tx), slip.select(ky, ty))
            } else {
                (tx, ty)
            };
            self.sum_px = self.sum_px.add(px);
            self.sum_py = self.sum_py.add(py);
            self.sum_tpy = self.sum_tpy.add(t.mul(py));
            self.qx = px;
            self.qy = py;
        }
    }

    /// Columns 1.. of strips whose first elements are marched, a pair of
    /// strips per lane pair.
    pub(in super::super) fn march_columns<const P: usize>(
        s: &mut [[StripMarch; 2]; P],
        t: &[f64],
        shape: &[f64],
        shape2: &[f64],
    ) {
        let mut pairs: [Pair; P] = std::array::from_fn(|k| Pair::load(&s[k][0], &s[k][1]));
        let n = t.len().min(shape.len()).min(shape2.len());
        for i in 1..n {
            let (t, sh, sh2) = (F2::splat(t[i]), F2::splat(shape[i]), F2::splat(shape2[i]));
            for p in pairs.iter_mut() {
                p.step(t, sh, sh2);
            }
        }
        for (p, [a, b]) in pairs.iter().zip(s.iter_mut()) {
            p.store(a, b);
        }
    }
}

#[cfg(any(
    all(target_arch = "wasm32", target_feature = "simd128"),
    target_arch = "x86_64"
))]
pub(super) use pairs::march_columns;

/// Columns 1.. of strips whose first elements are marched.
#[cfg(not(any(
    all(target_arch = "wasm32", target_feature = "simd128"),
    target_arch = "x86_64"
)))]
pub(super) fn march_columns<const P: usize>(
    s: &mut [[StripMarch; 2]; P],
    t: &[f64],
    shape: &[f64],
    shape2: &[f64],
) {
    let n = t.len().min(shape.len()).min(shape2.len());
    for i in 1..n {
        let (t, sh, sh2) = (t[i], shape[i], shape2[i]);
        for q in s.iter_mut().flatten() {
            q.step(i, t, sh, sh2, &mut super::NoSink);
        }
    }
}
