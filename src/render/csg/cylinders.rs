//! The spans of up to four capped cylinders along coordinate axes in AVX2 f64 lanes, for an
//! [`IntervalPlan`](super::IntervalPlan) whose wanted-outside literals are all such cylinders
//! (holes drilled along the axes).
//!
//! Each lane computes what [`Cone::line_span_along`] computes for its cylinder, the same
//! operations in the same order, so each span is bit-identical to the scalar one; lanes whose
//! ray takes one of the scalar code's special branches (a direction with no component along the
//! axis or across it, a zero `q`, a NaN anywhere) are handed to [`Cone::line_span_along`]
//! itself. CPUs without AVX2 take the scalar code for every lane.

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

    /// [`AxisLanes::each`] in AVX2 lanes (the spans written straight to the sink: an array of
    /// them in between cost about 50 instructions a call).
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    pub unsafe fn each_avx2(
        &self,
        ray: &Ray,
        mut sink: impl FnMut(usize, CylinderSpan) -> bool,
    ) -> bool {
        use std::arch::x86_64::*;
        let n = self.cones.len();
        // SAFETY: the CPU has AVX2; every load reads four f64 or eight i32 of this struct.
        let (fallback, empty, t0, t1, m0, m1, p0a, p0b, p1a, p1b) = unsafe {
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
            let (p0a, p0b) = (_mm256_movemask_pd(gt) as u32, _mm256_movemask_pd(le) as u32);
            let p1b = p0b;
            let p1a = _mm256_movemask_pd(lt) as u32;
            let mut v = [[0.0f64; 4]; 4];
            _mm256_storeu_pd(v[0].as_mut_ptr(), t0);
            _mm256_storeu_pd(v[1].as_mut_ptr(), t1);
            _mm256_storeu_pd(v[2].as_mut_ptr(), m0);
            _mm256_storeu_pd(v[3].as_mut_ptr(), m1);
            (fallback, empty, v[0], v[1], v[2], v[3], p0a, p0b, p1a, p1b)
        };
        for i in 0..n {
            let bit = 1 << i;
            let span = if fallback & bit != 0 {
                let (c, k) = &self.cones[i];
                scalar_span(c, *k, ray)
            } else if empty & bit != 0 {
                EMPTY
            } else {
                CylinderSpan {
                    t0: t0[i],
                    // The entry: the side (0) when its root won, else the cap nearer the start
                    // (1 entering at the base when `ta <= tb`, 2 at the top); the exit alike.
                    p0: if p0a & bit != 0 {
                        0
                    } else if p0b & bit != 0 {
                        1
                    } else {
                        2
                    },
                    t1: t1[i],
                    p1: if p1a & bit != 0 {
                        0
                    } else if p1b & bit != 0 {
                        2
                    } else {
                        1
                    },
                    m0: m0[i],
                    m1: m1[i],
                }
            };
            if !sink(i, span) {
                return false;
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

    /// Bit for bit the scalar spans, over random rays and cylinders and rays with zero, tiny,
    /// huge, infinite and NaN components.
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
        }
        assert!(
            spans > 5000,
            "the rays meet the cylinders often enough ({spans})"
        );
    }
}
