//! The spans of up to four capped cylinders along coordinate axes in AVX2 f64 lanes, for an
//! [`IntervalPlan`](super::IntervalPlan) whose wanted-outside literals are all such cylinders
//! (holes drilled along the axes).
//!
//! Each lane computes what [`Cone::line_span_along`] computes for its cylinder, the same
//! operations in the same order, so each span is bit-identical to the scalar one; lanes whose
//! ray takes one of the scalar code's special branches (a direction with no component along the
//! axis or across it, a zero `q`, a NaN anywhere) are handed to [`Cone::line_span_along`]
//! itself. CPUs without AVX2 take the scalar code for every lane.

use std::mem::MaybeUninit;

use crate::render::ray::Ray;
use crate::render::shapes::{Cone, CylinderSpan};

/// Up to four capped cylinders along coordinate axes, as lanes.
#[derive(Debug, Clone, PartialEq)]
#[repr(C, align(32))]
pub struct AxisLanes {
    /// Per lane: the base's component along the axis, and along the two other axes (in the
    /// order the scalar dot products add them).
    base_s: [f64; 4],
    base_u: [f64; 4],
    base_v: [f64; 4],
    height: [f64; 4],
    /// `base_radius * base_radius`, as the scalar code rounds it.
    rr: [f64; 4],
    /// 32-bit lane indices picking each lane's axis component (`s`) and the two others (`u`,
    /// `v`) out of a vector `[x, y, z, 0]`.
    pick_s: [i32; 8],
    pick_u: [i32; 8],
    pick_v: [i32; 8],
    /// The cylinders and their axes, for the scalar lanes.
    cones: Vec<(Cone, u8)>,
}

/// The span of a line that misses.
pub const EMPTY: CylinderSpan = CylinderSpan {
    t0: f64::INFINITY,
    t1: f64::NEG_INFINITY,
    m0: f64::INFINITY,
    m1: f64::NEG_INFINITY,
    p0: 0,
    p1: 0,
};

/// [`Cone::line_span_along`] for axis `k`, [`EMPTY`] when there is no span.
#[inline(always)]
pub fn scalar_span(c: &Cone, k: u8, ray: &Ray) -> CylinderSpan {
    match k {
        0 => c.line_span_along::<0>(ray),
        1 => c.line_span_along::<1>(ray),
        _ => c.line_span_along::<2>(ray),
    }
    .unwrap_or(EMPTY)
}

/// What an [`IntervalPlan`](super::IntervalPlan) keeps of a wanted-outside interval `s` for a
/// window `[lo, hi]` of passing hits: `None` when `s` covers the whole window (only its own
/// ends could pass there, and they lie outside the window), [`EMPTY`] when it cannot matter
/// there, else `s`.
#[inline(always)]
pub fn outside_slot(s: CylinderSpan, lo: f64, hi: f64) -> Option<CylinderSpan> {
    if s.t1 < lo || s.t0 > hi {
        return Some(EMPTY);
    }
    if s.m0 < lo && s.m1 > hi {
        return None;
    }
    Some(s)
}

/// [`AxisLanes::clearly_outside`]'s margin, relative to the size of the quadratic's terms: a
/// million times the few ulps of rounding in the roots and in the point's radial distance.
const CLEAR_MARGIN: f64 = 1e-8;
/// Bounds on the terms of [`AxisLanes::clearly_outside`]: no product of the span's computation
/// overflows below them, and no absolute rounding of an underflow matters above the lower one.
const CLEAR_SIZE_MAX: f64 = 1e200;
const CLEAR_SIZE_MIN: f64 = 1e-280;
const CLEAR_TERM_MAX: f64 = 1e100;

/// The lanes' spans and their parts as [`AxisLanes::lanes_avx2`] computes them.
#[cfg(target_arch = "x86_64")]
struct LaneSpans {
    t0: std::arch::x86_64::__m256d,
    t1: std::arch::x86_64::__m256d,
    m0: std::arch::x86_64::__m256d,
    m1: std::arch::x86_64::__m256d,
    /// Lane bits: handed to the scalar code, without a span, and the part masks (the entry on
    /// the side, the exit on the side, the entry at the base).
    fallback: u32,
    empty: u32,
    side0: u32,
    side1: u32,
    base_first: u32,
}

impl AxisLanes {
    /// The lanes of `cones` (each with its coordinate axis, [`Cone::coordinate_axis`]), when
    /// there are one to four of them.
    pub fn new(cones: &[(Cone, u8)]) -> Option<AxisLanes> {
        if cones.is_empty() || cones.len() > 4 || cones.iter().any(|&(_, k)| k > 2) {
            return None;
        }
        let mut l = AxisLanes {
            base_s: [0.0; 4],
            base_u: [0.0; 4],
            base_v: [0.0; 4],
            height: [1.0; 4],
            rr: [1.0; 4],
            pick_s: [6, 7, 6, 7, 6, 7, 6, 7],
            pick_u: [6, 7, 6, 7, 6, 7, 6, 7],
            pick_v: [6, 7, 6, 7, 6, 7, 6, 7],
            cones: cones.to_vec(),
        };
        for (i, (c, k)) in cones.iter().enumerate() {
            let k = *k as usize;
            let (u, v) = match k {
                0 => (1, 2),
                1 => (0, 2),
                _ => (0, 1),
            };
            let b = c.base.to_array();
            l.base_s[i] = b[k];
            l.base_u[i] = b[u];
            l.base_v[i] = b[v];
            l.height[i] = c.height;
            l.rr[i] = c.base_radius * c.base_radius;
            for (pick, comp) in [(&mut l.pick_s, k), (&mut l.pick_u, u), (&mut l.pick_v, v)] {
                pick[2 * i] = 2 * comp as i32;
                pick[2 * i + 1] = 2 * comp as i32 + 1;
            }
        }
        Some(l)
    }

    /// How many lanes are in use.
    #[inline(always)]
    pub fn len(&self) -> usize {
        self.cones.len()
    }

    /// Whether no lane is in use (never, for lanes [`AxisLanes::new`] made).
    pub fn is_empty(&self) -> bool {
        self.cones.is_empty()
    }

    /// Hands each lane's span ([`scalar_span`]) to `sink(lane, span)`, in lane order, while
    /// it returns true; whether it always did.
    #[inline]
    pub fn each(&self, ray: &Ray, sink: impl FnMut(usize, CylinderSpan) -> bool) -> bool {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.each_avx2(ray, sink) };
        }
        self.each_scalar(ray, sink)
    }

    /// [`AxisLanes::each`] one lane after the other.
    pub fn each_scalar(
        &self,
        ray: &Ray,
        mut sink: impl FnMut(usize, CylinderSpan) -> bool,
    ) -> bool {
        self.cones
            .iter()
            .enumerate()
            .all(|(i, (c, k))| sink(i, scalar_span(c, *k, ray)))
    }

    /// The lanes' spans in AVX2: what [`Cone::line_span_along`] computes, lane by lane.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn lanes_avx2(&self, ray: &Ray) -> LaneSpans {
        use std::arch::x86_64::*;
        // SAFETY: the CPU has AVX2; every load reads four f64 or eight i32 of this struct.
        unsafe {
            let o = _mm256_setr_pd(ray.origin.x, ray.origin.y, ray.origin.z, 0.0);
            let d = _mm256_setr_pd(ray.dir.x, ray.dir.y, ray.dir.z, 0.0);
            // (A macro, not a closure: a closure would not inherit the AVX2 feature.)
            macro_rules! pick {
                ($v:expr, $idx:expr) => {
                    _mm256_castps_pd(_mm256_permutevar8x32_ps(
                        _mm256_castpd_ps($v),
                        _mm256_loadu_si256($idx.as_ptr().cast()),
                    ))
                };
            }
            let zero = _mm256_setzero_pd();
            // The caps: `caps_span`.
            let s0 = _mm256_sub_pd(pick!(o, &self.pick_s), _mm256_load_pd(self.base_s.as_ptr()));
            let sd = pick!(d, &self.pick_s);
            let h = _mm256_load_pd(self.height.as_ptr());
            let ta = _mm256_div_pd(_mm256_sub_pd(zero, s0), sd);
            let tb = _mm256_div_pd(_mm256_sub_pd(h, s0), sd);
            let le = _mm256_cmp_pd::<_CMP_LE_OQ>(ta, tb);
            let mut t0 = _mm256_blendv_pd(tb, ta, le);
            let mut t1 = _mm256_blendv_pd(ta, tb, le);
            let shrink = _mm256_mul_pd(_mm256_set1_pd(1e-10), _mm256_sub_pd(t1, t0));
            let m0 = _mm256_add_pd(t0, shrink);
            let m1 = _mm256_sub_pd(t1, shrink);
            // The side: `line_span_along`'s coefficients and `poly::quadratic`.
            let wu = _mm256_sub_pd(pick!(o, &self.pick_u), _mm256_load_pd(self.base_u.as_ptr()));
            let wv = _mm256_sub_pd(pick!(o, &self.pick_v), _mm256_load_pd(self.base_v.as_ptr()));
            let du = pick!(d, &self.pick_u);
            let dv = pick!(d, &self.pick_v);
            let a = _mm256_add_pd(_mm256_mul_pd(du, du), _mm256_mul_pd(dv, dv));
            let b = _mm256_mul_pd(
                _mm256_set1_pd(2.0),
                _mm256_add_pd(_mm256_mul_pd(du, wu), _mm256_mul_pd(dv, wv)),
            );
            let c = _mm256_sub_pd(
                _mm256_add_pd(_mm256_mul_pd(wu, wu), _mm256_mul_pd(wv, wv)),
                _mm256_load_pd(self.rr.as_ptr()),
            );
            let disc = _mm256_sub_pd(
                _mm256_mul_pd(b, b),
                _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(4.0), a), c),
            );
            let no_roots = _mm256_cmp_pd::<_CMP_LT_OQ>(disc, zero);
            // q = -0.5 (b + signum(b) √disc): `signum(b) * √disc` is √disc with b's sign.
            let sign = _mm256_set1_pd(-0.0);
            let root = _mm256_sqrt_pd(disc);
            let signed = _mm256_or_pd(_mm256_andnot_pd(sign, root), _mm256_and_pd(sign, b));
            let q = _mm256_mul_pd(_mm256_set1_pd(-0.5), _mm256_add_pd(b, signed));
            let r0 = _mm256_div_pd(q, a);
            let r1 = _mm256_div_pd(c, q);
            let le2 = _mm256_cmp_pd::<_CMP_LE_OQ>(r0, r1);
            let ra = _mm256_blendv_pd(r1, r0, le2);
            let rb = _mm256_blendv_pd(r0, r1, le2);
            // `with_side`.
            let gt = _mm256_cmp_pd::<_CMP_GT_OQ>(ra, t0);
            let lt = _mm256_cmp_pd::<_CMP_LT_OQ>(rb, t1);
            t0 = _mm256_blendv_pd(t0, ra, gt);
            t1 = _mm256_blendv_pd(t1, rb, lt);
            let m0 = _mm256_max_pd(m0, ra);
            let m1 = _mm256_min_pd(m1, rb);
            let reversed = _mm256_cmp_pd::<_CMP_GT_OQ>(t0, t1);
            // Lanes the scalar code treats apart: no component along or across the axis, a
            // zero `q`, or a NaN in the caps, the discriminant or the roots (where a negative
            // discriminant leaves the roots NaN, the lane has no span, and is not apart).
            let special = _mm256_or_pd(
                _mm256_or_pd(
                    _mm256_cmp_pd::<_CMP_EQ_OQ>(sd, zero),
                    _mm256_cmp_pd::<_CMP_EQ_OQ>(a, zero),
                ),
                _mm256_or_pd(
                    _mm256_cmp_pd::<_CMP_EQ_OQ>(q, zero),
                    _mm256_or_pd(
                        _mm256_cmp_pd::<_CMP_UNORD_Q>(ta, tb),
                        _mm256_cmp_pd::<_CMP_UNORD_Q>(disc, disc),
                    ),
                ),
            );
            let nan_roots = _mm256_andnot_pd(no_roots, _mm256_cmp_pd::<_CMP_UNORD_Q>(ra, rb));
            let fallback = _mm256_movemask_pd(_mm256_or_pd(special, nan_roots)) as u32;
            let empty = _mm256_movemask_pd(_mm256_or_pd(no_roots, reversed)) as u32;
            LaneSpans {
                t0,
                t1,
                m0,
                m1,
                fallback,
                empty,
                side0: _mm256_movemask_pd(gt) as u32,
                side1: _mm256_movemask_pd(lt) as u32,
                base_first: _mm256_movemask_pd(le) as u32,
            }
        }
    }

    /// The entry and exit parts of lane bit `bit` with a span: the side (0) when its root won,
    /// else the cap nearer the start (1 entering at the base when `ta <= tb`, 2 at the top);
    /// the exit alike.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn parts(l: &LaneSpans, bit: u32) -> (u32, u32) {
        let base_first = l.base_first & bit != 0;
        let p0 = if l.side0 & bit != 0 {
            0
        } else if base_first {
            1
        } else {
            2
        };
        let p1 = if l.side1 & bit != 0 {
            0
        } else if base_first {
            2
        } else {
            1
        };
        (p0, p1)
    }

    /// [`AxisLanes::each`] in AVX2 lanes (for the tests: the plans take
    /// [`AxisLanes::outside`]).
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub unsafe fn each_avx2(
        &self,
        ray: &Ray,
        mut sink: impl FnMut(usize, CylinderSpan) -> bool,
    ) -> bool {
        use std::arch::x86_64::*;
        // SAFETY: the CPU has AVX2; the stores write four lanes into four-lane arrays.
        let (l, v) = unsafe {
            let l = self.lanes_avx2(ray);
            let mut v = [[0.0f64; 4]; 4];
            _mm256_storeu_pd(v[0].as_mut_ptr(), l.t0);
            _mm256_storeu_pd(v[1].as_mut_ptr(), l.t1);
            _mm256_storeu_pd(v[2].as_mut_ptr(), l.m0);
            _mm256_storeu_pd(v[3].as_mut_ptr(), l.m1);
            (l, v)
        };
        for (i, (c, k)) in self.cones.iter().enumerate() {
            let bit = 1 << i;
            let span = if l.fallback & bit != 0 {
                scalar_span(c, *k, ray)
            } else if l.empty & bit != 0 {
                EMPTY
            } else {
                let (p0, p1) = Self::parts(&l, bit);
                CylinderSpan {
                    t0: v[0][i],
                    t1: v[1][i],
                    m0: v[2][i],
                    m1: v[3][i],
                    p0,
                    p1,
                }
            };
            if !sink(i, span) {
                return false;
            }
        }
        true
    }

    /// Writes [`outside_slot`] of each lane's span for the window `[lo, hi]` into `slots`
    /// (one per lane), or returns false when a lane's span covers the window: the same slots
    /// and answer as [`AxisLanes::each`] with that sink. The window tests run on the lanes
    /// and each span is stored from one vector (a span built lane by lane and handed to a
    /// sink cost about 150 instructions a call for three cylinders).
    #[inline]
    pub fn outside(
        &self,
        ray: &Ray,
        lo: f64,
        hi: f64,
        slots: &mut [MaybeUninit<CylinderSpan>],
    ) -> bool {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.outside_avx2(ray, lo, hi, slots) };
        }
        self.outside_scalar(ray, lo, hi, slots)
    }

    /// Whether the point at `t` on `ray` lies outside every lane's cylinder side by far more
    /// than the rounding of the lanes' spans: then `t` lies outside each lane's interval
    /// `[m0, m1]` as [`AxisLanes::outside`] and [`scalar_span`] compute it, and those spans
    /// need not be computed to know that. `false` says nothing.
    ///
    /// Why that holds: a lane's side interval is the pair of computed roots of the line's
    /// quadratic `a t² + b t + c` (`m0`, `m1` lie inside it). Each computed root `r` is an exact
    /// root of a quadratic whose discriminant and coefficients are off by a few ulps, so the
    /// quadratic is within a few ulps of `b²/a + |c| + a r² + |b r|` of zero at `r`, and, being
    /// convex, at most that small on the whole computed interval; and at `t` it is within a few
    /// ulps of `a t² + |b t| + |c|` of the point's squared radial distance minus `r²`, as
    /// computed. With `w` the origin's offset across the axis, `b²/a <= 4 w²` (Cauchy-Schwarz),
    /// `|b t| <= a t² + w²` and `|b r|`, `a r²` are at most a few times `b²/a + |c|`, so all
    /// those terms are a few times `a t² + w² + r²`: a point whose squared radial distance
    /// exceeds `r²` by a hundred-millionth of that (a million times the rounding) lies
    /// outside. Lanes whose terms are not moderate (huge or tiny coordinates, where a product
    /// of the span's computation could overflow or underflow) never pass.
    ///
    /// What we measured: see [`IntervalPlan`](super::IntervalPlan)'s shortcut that uses it.
    #[inline]
    pub fn clearly_outside(&self, ray: &Ray, t: f64) -> bool {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.clearly_outside_avx2(ray, t) };
        }
        self.clearly_outside_scalar(ray, t)
    }

    /// [`AxisLanes::clearly_outside`] one lane after the other (CPUs without AVX2).
    pub fn clearly_outside_scalar(&self, ray: &Ray, t: f64) -> bool {
        self.cones.iter().all(|(c, k)| {
            let k = *k as usize;
            let (u, v) = match k {
                0 => (1, 2),
                1 => (0, 2),
                _ => (0, 1),
            };
            let (o, d, base) = (ray.origin.to_array(), ray.dir.to_array(), c.base.to_array());
            let (wu, wv) = (o[u] - base[u], o[v] - base[v]);
            let rr = c.base_radius * c.base_radius;
            let (pu, pv) = (wu + t * d[u], wv + t * d[v]);
            let a = d[u] * d[u] + d[v] * d[v];
            let c0 = wu * wu + wv * wv;
            let size = a * t * t + (c0 + rr);
            pu * pu + pv * pv - rr > CLEAR_MARGIN * size
                && size < CLEAR_SIZE_MAX
                && size > CLEAR_SIZE_MIN
                && a < CLEAR_TERM_MAX
                && c0 + rr < CLEAR_TERM_MAX
        })
    }

    /// [`AxisLanes::clearly_outside`] in AVX2 lanes.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub unsafe fn clearly_outside_avx2(&self, ray: &Ray, t: f64) -> bool {
        use std::arch::x86_64::*;
        let all = (1i32 << self.cones.len()) - 1;
        // SAFETY: the CPU has AVX2; every load reads four f64 or eight i32 of this struct.
        unsafe {
            let o = _mm256_setr_pd(ray.origin.x, ray.origin.y, ray.origin.z, 0.0);
            let d = _mm256_setr_pd(ray.dir.x, ray.dir.y, ray.dir.z, 0.0);
            macro_rules! pick {
                ($v:expr, $idx:expr) => {
                    _mm256_castps_pd(_mm256_permutevar8x32_ps(
                        _mm256_castpd_ps($v),
                        _mm256_loadu_si256($idx.as_ptr().cast()),
                    ))
                };
            }
            let wu = _mm256_sub_pd(pick!(o, &self.pick_u), _mm256_load_pd(self.base_u.as_ptr()));
            let wv = _mm256_sub_pd(pick!(o, &self.pick_v), _mm256_load_pd(self.base_v.as_ptr()));
            let du = pick!(d, &self.pick_u);
            let dv = pick!(d, &self.pick_v);
            let rr = _mm256_load_pd(self.rr.as_ptr());
            let tt = _mm256_set1_pd(t);
            let pu = _mm256_add_pd(wu, _mm256_mul_pd(tt, du));
            let pv = _mm256_add_pd(wv, _mm256_mul_pd(tt, dv));
            let f = _mm256_sub_pd(
                _mm256_add_pd(_mm256_mul_pd(pu, pu), _mm256_mul_pd(pv, pv)),
                rr,
            );
            let a = _mm256_add_pd(_mm256_mul_pd(du, du), _mm256_mul_pd(dv, dv));
            let c0 = _mm256_add_pd(_mm256_mul_pd(wu, wu), _mm256_mul_pd(wv, wv));
            let c0_rr = _mm256_add_pd(c0, rr);
            let size = _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(a, tt), tt), c0_rr);
            let term_max = _mm256_set1_pd(CLEAR_TERM_MAX);
            // Ordered comparisons: a NaN anywhere fails the lane.
            let ok = _mm256_and_pd(
                _mm256_and_pd(
                    _mm256_cmp_pd::<_CMP_GT_OQ>(
                        f,
                        _mm256_mul_pd(_mm256_set1_pd(CLEAR_MARGIN), size),
                    ),
                    _mm256_and_pd(
                        _mm256_cmp_pd::<_CMP_LT_OQ>(size, _mm256_set1_pd(CLEAR_SIZE_MAX)),
                        _mm256_cmp_pd::<_CMP_GT_OQ>(size, _mm256_set1_pd(CLEAR_SIZE_MIN)),
                    ),
                ),
                _mm256_and_pd(
                    _mm256_cmp_pd::<_CMP_LT_OQ>(a, term_max),
                    _mm256_cmp_pd::<_CMP_LT_OQ>(c0_rr, term_max),
                ),
            );
            _mm256_movemask_pd(ok) & all == all
        }
    }

    /// [`AxisLanes::outside`] one lane after the other (CPUs without AVX2, and the reference).
    pub fn outside_scalar(
        &self,
        ray: &Ray,
        lo: f64,
        hi: f64,
        slots: &mut [MaybeUninit<CylinderSpan>],
    ) -> bool {
        self.each_scalar(ray, |i, s| match outside_slot(s, lo, hi) {
            Some(s) => {
                slots[i].write(s);
                true
            }
            None => false,
        })
    }

    /// [`AxisLanes::outside`] in AVX2 lanes.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub unsafe fn outside_avx2(
        &self,
        ray: &Ray,
        lo: f64,
        hi: f64,
        slots: &mut [MaybeUninit<CylinderSpan>],
    ) -> bool {
        use std::arch::x86_64::*;
        let n = self.cones.len();
        let all = (1u32 << n) - 1;
        // SAFETY: the CPU has AVX2; each store writes the four `t`s of a slot of `slots`
        // (`CylinderSpan` is `repr(C)` with them first), at most `n` of them.
        unsafe {
            let l = self.lanes_avx2(ray);
            let (vlo, vhi) = (_mm256_set1_pd(lo), _mm256_set1_pd(hi));
            // `outside_slot` on the lanes (ordered comparisons: a NaN takes no branch, as there).
            let disjoint = _mm256_movemask_pd(_mm256_or_pd(
                _mm256_cmp_pd::<_CMP_LT_OQ>(l.t1, vlo),
                _mm256_cmp_pd::<_CMP_GT_OQ>(l.t0, vhi),
            )) as u32;
            let covers = _mm256_movemask_pd(_mm256_and_pd(
                _mm256_cmp_pd::<_CMP_LT_OQ>(l.m0, vlo),
                _mm256_cmp_pd::<_CMP_GT_OQ>(l.m1, vhi),
            )) as u32;
            // A lane without a span is `EMPTY`, which `outside_slot` keeps `EMPTY`.
            let gone = l.empty | disjoint;
            if covers & !gone & !l.fallback & all != 0 {
                return false;
            }
            // The kept spans, `EMPTY` in the other lanes, one slot per lane.
            let mask = _mm256_castsi256_pd(_mm256_setr_epi64x(
                -i64::from(gone & 1 != 0),
                -i64::from(gone & 2 != 0),
                -i64::from(gone & 4 != 0),
                -i64::from(gone & 8 != 0),
            ));
            let (inf, ninf) = (
                _mm256_set1_pd(f64::INFINITY),
                _mm256_set1_pd(f64::NEG_INFINITY),
            );
            let t0 = _mm256_blendv_pd(l.t0, inf, mask);
            let t1 = _mm256_blendv_pd(l.t1, ninf, mask);
            let m0 = _mm256_blendv_pd(l.m0, inf, mask);
            let m1 = _mm256_blendv_pd(l.m1, ninf, mask);
            // Transposed: lane i's [t0, t1, m0, m1].
            let (a, b) = (_mm256_unpacklo_pd(t0, t1), _mm256_unpackhi_pd(t0, t1));
            let (c, d) = (_mm256_unpacklo_pd(m0, m1), _mm256_unpackhi_pd(m0, m1));
            let rows = [
                _mm256_permute2f128_pd::<0x20>(a, c),
                _mm256_permute2f128_pd::<0x20>(b, d),
                _mm256_permute2f128_pd::<0x31>(a, c),
                _mm256_permute2f128_pd::<0x31>(b, d),
            ];
            for (i, (slot, row)) in slots[..n].iter_mut().zip(rows).enumerate() {
                let bit = 1 << i;
                let span = slot.as_mut_ptr();
                _mm256_storeu_pd(span.cast::<f64>(), row);
                let (p0, p1) = if gone & bit != 0 {
                    (0, 0)
                } else {
                    Self::parts(&l, bit)
                };
                std::ptr::addr_of_mut!((*span).p0).write(p0);
                std::ptr::addr_of_mut!((*span).p1).write(p1);
            }
            // The lanes the scalar code decides.
            let mut rest = l.fallback & all;
            while rest != 0 {
                let i = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                let (c, k) = &self.cones[i];
                match outside_slot(scalar_span(c, *k, ray), lo, hi) {
                    Some(s) => {
                        slots[i].write(s);
                    }
                    None => return false,
                }
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    /// Equal bits, but for the sign of a zero `m` (which `f64::max` leaves unspecified and
    /// no comparison sees).
    fn same(a: &CylinderSpan, b: &CylinderSpan) -> bool {
        let m = |x: f64, y: f64| x.to_bits() == y.to_bits() || (x == 0.0 && y == 0.0);
        a.t0.to_bits() == b.t0.to_bits()
            && a.t1.to_bits() == b.t1.to_bits()
            && m(a.m0, b.m0)
            && m(a.m1, b.m1)
            && a.p0 == b.p0
            && a.p1 == b.p1
    }

    /// A point [`AxisLanes::clearly_outside`] passes lies outside every lane's interval
    /// `[m0, m1]`, in AVX2 and lane by lane: over random cylinders and rays, lines grazing a
    /// cylinder within 1e-12 to 1e-3 of its radius, nearly along its axis, tiny and huge
    /// coordinates, and points at and around the spans' ends.
    #[test]
    fn clearly_outside_points_lie_outside_the_spans() {
        use crate::render::tests::Gen;
        let mut g = Gen(0xC1EA2);
        let (mut clear, mut outside) = (0, 0);
        for case in 0..40000 {
            let n = 1 + case % 4;
            let scale = [1.0, 1.0, 1e-6, 1e6, 1e-150, 1e120][g.below(6) as usize];
            let mut cones = Vec::new();
            for i in 0..n {
                let k = ((case / 4 + i) % 3) as u8;
                let mut axis = DVec3::ZERO;
                axis[k as usize] = 1.0;
                let r = (g.uniform() * 1.5 + 0.01) * scale;
                let c = Cone {
                    base: g.point(3.0) * scale,
                    axis,
                    height: (g.uniform() * 4.0 + 0.01) * scale,
                    base_radius: r,
                    cap_radius: r,
                    open: false,
                };
                cones.push((c, k));
            }
            let lanes = AxisLanes::new(&cones).unwrap();
            // A line through a point at radius r(1 + e) of the first cylinder's axis (or
            // anywhere), in a random direction or nearly along the axis.
            let (c0, k0) = cones[0];
            let k0 = k0 as usize;
            let mut across = g.unit();
            across[k0] = 0.0;
            let e = [0.0, 1e-12, -1e-12, 1e-9, 1e-6, -1e-6, 1e-3, 0.5][g.below(8) as usize];
            let through = match g.below(3) {
                0 => g.point(4.0) * scale,
                _ => {
                    c0.base
                        + across.normalize() * c0.base_radius * (1.0 + e)
                        + c0.axis * g.uniform() * c0.height
                }
            };
            let mut d = match g.below(4) {
                0 => c0.axis + g.unit() * [1e-9, 1e-4][g.below(2) as usize],
                _ => g.unit(),
            };
            if g.below(3) == 0 {
                // Tangent to the cylinder at `through`.
                d = d.reject_from(across).normalize_or_zero();
            }
            d *= g.scale(-3.0, 3.0);
            let along = g.uniform() * 6.0 - 3.0;
            let ray = Ray::new(through - d * along, d);
            let spans: Vec<CylinderSpan> = cones
                .iter()
                .map(|(c, k)| scalar_span(c, *k, &ray))
                .collect();
            let mut ts = vec![along, along * (1.0 + 1e-9), g.uniform() * 8.0 - 4.0];
            for s in &spans {
                for x in [s.t0, s.t1, s.m0, s.m1] {
                    if x.is_finite() {
                        let rel = [0.0, 1e-15, -1e-15, 1e-9, -1e-9, 1e-4][g.below(6) as usize];
                        ts.push(x + rel * x.abs().max(1e-300));
                    }
                }
            }
            for t in ts {
                let inside = spans.iter().any(|s| s.m0 <= t && t <= s.m1);
                if !inside {
                    outside += 1;
                }
                let mut answers = vec![lanes.clearly_outside_scalar(&ray, t)];
                // SAFETY: the CPU has AVX2 (tested).
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("avx2") {
                    answers.push(unsafe { lanes.clearly_outside_avx2(&ray, t) });
                }
                for a in answers {
                    if a {
                        clear += 1;
                        assert!(
                            !inside,
                            "case {case}: t = {t} passed but lies in a span: {spans:?} ({ray:?})"
                        );
                    }
                }
            }
        }
        assert!(
            clear > 40000 && clear * 2 > outside,
            "{clear} clear of {outside} outside"
        );
    }

    /// Bit for bit the scalar spans, over random rays and cylinders and rays with zero, tiny,
    /// huge, infinite and NaN components; and the plans' slots and answers for windows
    /// around those spans.
    #[test]
    fn lanes_match_the_scalar_spans_bit_for_bit() {
        #[cfg(target_arch = "x86_64")]
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2: only the scalar lanes run here");
            return;
        }
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let specials = [
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            1e300,
            f64::INFINITY,
            f64::NAN,
            1.0,
        ];
        let mut spans = 0;
        let mut outcomes = [0; 2];
        for case in 0..40000 {
            let n = 1 + case % 4;
            let mut cones = Vec::new();
            for i in 0..n {
                let k = ((case / 4 + i) % 3) as u8;
                let mut dir = DVec3::ZERO;
                dir[k as usize] = 1.0;
                let base = DVec3::new(next(), next(), next()) * 3.0;
                let h = next().abs() * 4.0 + 0.01;
                let r = next().abs() * 1.5 + 0.01;
                let c = Cone {
                    base,
                    axis: dir,
                    height: h,
                    base_radius: r,
                    cap_radius: r,
                    open: false,
                };
                assert_eq!(c.coordinate_axis(), Some(k as usize));
                cones.push((c, k));
            }
            let lanes = AxisLanes::new(&cones).unwrap();
            let mut o = DVec3::new(next(), next(), next()) * 4.0;
            let mut d = DVec3::new(next(), next(), next());
            if case % 7 == 0 {
                let j = (case / 7) % 3;
                d[j] = specials[(case / 21) % specials.len()];
            }
            if case % 11 == 0 {
                o[(case / 11) % 3] = specials[(case / 33) % specials.len()];
            }
            if case % 13 == 0 {
                // Along an axis (no component across it).
                d = DVec3::ZERO;
                d[(case / 13) % 3] = next();
            }
            let ray = Ray::new(o, d);
            let mut simd = [EMPTY; 4];
            let mut scalar = [EMPTY; 4];
            // SAFETY: the CPU has AVX2 (tested above).
            #[cfg(target_arch = "x86_64")]
            unsafe {
                lanes.each_avx2(&ray, |i, s| {
                    simd[i] = s;
                    true
                })
            };
            lanes.each_scalar(&ray, |i, s| {
                scalar[i] = s;
                true
            });
            for i in 0..n {
                assert!(
                    same(&simd[i], &scalar[i]),
                    "case {case} lane {i}: {:?} against {:?} ({o} {d})",
                    simd[i],
                    scalar[i]
                );
                if scalar[i].t0 <= scalar[i].t1 {
                    spans += 1;
                }
            }
            // The plans' form: the same answer and slots for windows around the spans' ends
            // (disjoint from a span, covered by it, overlapping it, unbounded).
            let ends: Vec<f64> = scalar[..n]
                .iter()
                .flat_map(|s| [s.t0, s.t1, s.m0, s.m1])
                .filter(|t| t.is_finite())
                .collect();
            for w in 0..4 {
                let mut pick = || match ends.len() {
                    0 => next() * 4.0,
                    k => {
                        ends[(next().abs() * k as f64) as usize % k]
                            + next() * [0.0, 1e-9, 0.5][w % 3]
                    }
                };
                let (a, b) = (pick(), pick());
                let (lo, hi) = match w {
                    3 => (f64::NEG_INFINITY, a.max(b)),
                    _ => (a.min(b), a.max(b)),
                };
                let mut simd = [MaybeUninit::new(EMPTY); 4];
                let mut scalar = [MaybeUninit::new(EMPTY); 4];
                // SAFETY: the CPU has AVX2 (tested above).
                #[cfg(target_arch = "x86_64")]
                let kept = unsafe { lanes.outside_avx2(&ray, lo, hi, &mut simd) };
                let want = lanes.outside_scalar(&ray, lo, hi, &mut scalar);
                assert_eq!(kept, want, "case {case} window {lo} {hi}: ({o} {d})");
                outcomes[usize::from(want)] += 1;
                if want {
                    for i in 0..n {
                        // SAFETY: both wrote every lane's slot (and they start initialised).
                        let (a, b) = unsafe { (simd[i].assume_init(), scalar[i].assume_init()) };
                        assert!(
                            same(&a, &b),
                            "case {case} lane {i} window {lo} {hi}: {a:?} against {b:?}"
                        );
                    }
                }
            }
        }
        assert!(
            spans > 5000,
            "the rays meet the cylinders often enough ({spans})"
        );
        assert!(
            outcomes[0] > 2000 && outcomes[1] > 20000,
            "windows covered and kept: {outcomes:?}"
        );
    }
}
