//! The roots of up to four spheres along one ray at once (AVX2 f64 lanes), for the flat lists of
//! small scenes: the closest-hit query's spheres and the shadow segment's.
//!
//! Each lane computes what [`PreparedSphere::roots`] computes, in the same operations and order,
//! so its roots are bit-identical to the scalar ones; what a query does with them (which root is
//! in the interval, the refinement, the order of the primitives) stays scalar and unchanged. On
//! CPUs without AVX2 the lanes are [`PreparedSphere::roots`] itself. The lanes also give each
//! sphere's first root in the query's interval and that root's Newton step
//! ([`PreparedSphere::newton`], the same bits), so that a query refines its candidates in one
//! pass instead of one scalar step per candidate; [`ErrorQuad`] gives the error bounds of hits on
//! four spheres at once ([`Sphere::error`], the same bits) for the filtered-shadow walk.
//!
//! What we measured (callgrind, the Whitted scene at 240x180): a sphere's roots cost about 45
//! instructions scalar, and each closest-hit query solved three spheres, each shadow segment
//! two to three.

use super::ray::Ray;
use super::shapes::error::{gamma, max_abs};
use super::shapes::{PreparedSphere, Sphere, SphereRoots};

/// Up to four prepared spheres, one per lane (unused lanes hold a sphere no line meets).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(32))]
pub struct SphereQuad {
    cx: [f64; 4],
    cy: [f64; 4],
    cz: [f64; 4],
    r2: [f64; 4],
    /// How many lanes hold spheres.
    len: u8,
}

/// The roots of a [`SphereQuad`]'s lanes: lane `k`'s roots are `(lo[k], hi[k])` where bit `k`
/// of `met` is set, and the line misses sphere `k` where it is clear. Bit `k` of `inside` is set
/// where one of them lies in the interval the roots were asked for
/// ([`SphereRoots::first_in`] finds one there), and `first[k]` is that root.
#[derive(Debug, Clone, Copy)]
pub struct QuadRoots {
    pub met: u32,
    pub inside: u32,
    pub lo: [f64; 4],
    pub hi: [f64; 4],
    pub first: [f64; 4],
}

/// [`QuadRoots`] with nothing met.
const MISSED: QuadRoots = QuadRoots {
    met: 0,
    inside: 0,
    lo: [0.0; 4],
    hi: [0.0; 4],
    first: [0.0; 4],
};

impl QuadRoots {
    /// Lane `k`'s roots, if the line meets its sphere ([`PreparedSphere::roots`]).
    #[inline(always)]
    pub fn get(&self, k: usize) -> Option<SphereRoots> {
        (self.met & (1 << k) != 0).then(|| SphereRoots {
            first: self.lo[k],
            second: self.hi[k],
        })
    }

    /// Lane `k`'s first root in `(tmin, tmax)`, for an interval inside the one the roots were
    /// asked for ([`SphereRoots::first_in`]; lanes without a root in the wider interval have
    /// none in it).
    #[inline(always)]
    pub fn first_in(&self, k: usize, tmin: f64, tmax: f64) -> Option<f64> {
        if self.inside & (1 << k) == 0 {
            return None;
        }
        SphereRoots {
            first: self.lo[k],
            second: self.hi[k],
        }
        .first_in(tmin, tmax)
    }
}

impl SphereQuad {
    /// The quad of `spheres` (at most four).
    pub fn new(spheres: &[PreparedSphere]) -> Option<SphereQuad> {
        if spheres.len() > 4 {
            return None;
        }
        // A sphere of radius zero far away: `disc` is negative for every ray that is not NaN;
        // the lane is masked out anyway.
        let mut q = SphereQuad {
            cx: [0.0; 4],
            cy: [0.0; 4],
            cz: [0.0; 4],
            r2: [0.0; 4],
            len: spheres.len() as u8,
        };
        for (k, s) in spheres.iter().enumerate() {
            q.cx[k] = s.center.x;
            q.cy[k] = s.center.y;
            q.cz[k] = s.center.z;
            q.r2[k] = s.r2;
        }
        Some(q)
    }

    /// How many lanes hold spheres.
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// Whether no lane holds a sphere.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Lane `k`'s sphere.
    #[inline(always)]
    pub fn sphere(&self, k: usize) -> PreparedSphere {
        PreparedSphere {
            center: glam::DVec3::new(self.cx[k], self.cy[k], self.cz[k]),
            r2: self.r2[k],
        }
    }

    /// The roots of every lane along `ray` (`a`: `ray.dir.length_squared()`), and which lanes
    /// have one in `(tmin, tmax)`.
    #[inline]
    pub fn roots(&self, ray: &Ray, a: f64, tmin: f64, tmax: f64) -> QuadRoots {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { roots_avx2(self, ray, a, tmin, tmax) };
        }
        self.roots_scalar(ray, a, tmin, tmax)
    }

    /// [`SphereQuad::roots`] lane by lane through [`PreparedSphere::roots`].
    #[inline]
    pub fn roots_scalar(&self, ray: &Ray, a: f64, tmin: f64, tmax: f64) -> QuadRoots {
        let mut out = MISSED;
        for k in 0..self.len() {
            if let Some(r) = self.sphere(k).roots(ray, a) {
                out.met |= 1 << k;
                out.lo[k] = r.first;
                out.hi[k] = r.second;
                if let Some(t) = r.first_in(tmin, tmax) {
                    out.inside |= 1 << k;
                    out.first[k] = t;
                }
            }
        }
        out
    }

    /// The Newton step ([`PreparedSphere::newton`]) of every lane from `t[k]` along `ray`.
    #[inline]
    pub fn newton(&self, ray: &Ray, t: &[f64; 4]) -> [f64; 4] {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { newton_avx2(self, ray, t) };
        }
        self.newton_scalar(ray, t)
    }

    /// [`SphereQuad::newton`] lane by lane through [`PreparedSphere::newton`].
    #[inline]
    pub fn newton_scalar(&self, ray: &Ray, t: &[f64; 4]) -> [f64; 4] {
        let mut out = *t;
        for (k, o) in out.iter_mut().enumerate().take(self.len()) {
            *o = self.sphere(k).newton(ray, t[k]);
        }
        out
    }
}

/// Up to four spheres, one per lane, for the error bounds of hits on them at four `t` at once
/// ([`Sphere::error`], the same bits): the filtered-shadow walk steps past each crossing by
/// that bound (unused lanes hold a sphere of radius zero at the origin).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(32))]
pub struct ErrorQuad {
    cx: [f64; 4],
    cy: [f64; 4],
    cz: [f64; 4],
    radius: [f64; 4],
    /// `max_abs(center)` of each lane, as [`Sphere::error`] computes it.
    max_center: [f64; 4],
    /// How many lanes hold spheres.
    len: u8,
}

impl ErrorQuad {
    /// The quad of `spheres` (at most four).
    pub fn new(spheres: &[Sphere]) -> Option<ErrorQuad> {
        if spheres.len() > 4 {
            return None;
        }
        let mut q = ErrorQuad {
            cx: [0.0; 4],
            cy: [0.0; 4],
            cz: [0.0; 4],
            radius: [0.0; 4],
            max_center: [0.0; 4],
            len: spheres.len() as u8,
        };
        for (k, s) in spheres.iter().enumerate() {
            q.cx[k] = s.center.x;
            q.cy[k] = s.center.y;
            q.cz[k] = s.center.z;
            q.radius[k] = s.radius;
            q.max_center[k] = max_abs(s.center);
        }
        Some(q)
    }

    /// Lane `k`'s sphere.
    #[inline(always)]
    pub fn sphere(&self, k: usize) -> Sphere {
        Sphere {
            center: glam::DVec3::new(self.cx[k], self.cy[k], self.cz[k]),
            radius: self.radius[k],
        }
    }

    /// [`Sphere::error`] of every lane at `t[k]` along `ray`.
    #[inline]
    pub fn errors(&self, ray: &Ray, t: &[f64; 4]) -> [f64; 4] {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { errors_avx2(self, ray, t) };
        }
        self.errors_scalar(ray, t)
    }

    /// [`ErrorQuad::errors`] lane by lane through [`Sphere::error`] (unused lanes are zero).
    #[inline]
    pub fn errors_scalar(&self, ray: &Ray, t: &[f64; 4]) -> [f64; 4] {
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate().take(usize::from(self.len)) {
            *o = self.sphere(k).error(ray, t[k]);
        }
        out
    }
}

/// [`Sphere::error`] on the four lanes at once, in its operations and order (glam's dot product
/// and `max_element` fold `x, y` first, then `z`; `max_element`'s `if a > b { a } else { b }` is
/// what `maxpd` returns, NaN operands included; no fused multiply-add), so each lane has the
/// scalar bound's bits.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn errors_avx2(q: &ErrorQuad, ray: &Ray, t: &[f64; 4]) -> [f64; 4] {
    use std::arch::x86_64::*;
    // SAFETY: the caller guarantees AVX2; the quad's rows are 32 aligned bytes each.
    unsafe {
        let sign = _mm256_set1_pd(-0.0);
        let abs = |x| _mm256_andnot_pd(sign, x);
        let max3 = |x, y, z| _mm256_max_pd(_mm256_max_pd(abs(x), abs(y)), abs(z));
        let tv = _mm256_loadu_pd(t.as_ptr());
        let ocx = _mm256_sub_pd(_mm256_set1_pd(ray.origin.x), _mm256_load_pd(q.cx.as_ptr()));
        let ocy = _mm256_sub_pd(_mm256_set1_pd(ray.origin.y), _mm256_load_pd(q.cy.as_ptr()));
        let ocz = _mm256_sub_pd(_mm256_set1_pd(ray.origin.z), _mm256_load_pd(q.cz.as_ptr()));
        // `ray.dir * t` and `rel = oc + ray.dir * t`.
        let dtx = _mm256_mul_pd(_mm256_set1_pd(ray.dir.x), tv);
        let dty = _mm256_mul_pd(_mm256_set1_pd(ray.dir.y), tv);
        let dtz = _mm256_mul_pd(_mm256_set1_pd(ray.dir.z), tv);
        let (rx, ry, rz) = (
            _mm256_add_pd(ocx, dtx),
            _mm256_add_pd(ocy, dty),
            _mm256_add_pd(ocz, dtz),
        );
        let len = _mm256_sqrt_pd(_mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry)),
            _mm256_mul_pd(rz, rz),
        ));
        let radius = _mm256_load_pd(q.radius.as_ptr());
        let residual = abs(_mm256_sub_pd(len, radius));
        let max_dt = max3(dtx, dty, dtz);
        let shape = _mm256_mul_pd(
            _mm256_set1_pd(gamma(6)),
            _mm256_add_pd(_mm256_add_pd(max3(rx, ry, rz), abs(radius)), max_dt),
        );
        let max_origin = _mm256_set1_pd(max_abs(ray.origin));
        let centre = _mm256_mul_pd(
            _mm256_set1_pd(gamma(1)),
            _mm256_add_pd(max_origin, _mm256_load_pd(q.max_center.as_ptr())),
        );
        // `at_error(ray, t)`.
        let at = _mm256_mul_pd(_mm256_set1_pd(gamma(2)), _mm256_add_pd(max_origin, max_dt));
        let sum = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(residual, shape), centre), at);
        let mut out = [0.0; 4];
        _mm256_storeu_pd(out.as_mut_ptr(), sum);
        out
    }
}

/// [`PreparedSphere::roots`] on the four lanes at once: the same operations in the same order
/// per lane (glam's dot product sums `(x + y) + z`; negation and `copysign` are sign-bit
/// operations; no fused multiply-add), so the roots are bit-identical; and
/// [`SphereRoots::first_in`]'s interval test on them (ordered comparisons, false for NaN as
/// the scalar ones are).
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn roots_avx2(q: &SphereQuad, ray: &Ray, a: f64, tmin: f64, tmax: f64) -> QuadRoots {
    use std::arch::x86_64::*;
    // SAFETY: the caller guarantees AVX2; the quad's rows are 32 aligned bytes each.
    unsafe {
        let zero = _mm256_setzero_pd();
        let ocx = _mm256_sub_pd(_mm256_set1_pd(ray.origin.x), _mm256_load_pd(q.cx.as_ptr()));
        let ocy = _mm256_sub_pd(_mm256_set1_pd(ray.origin.y), _mm256_load_pd(q.cy.as_ptr()));
        let ocz = _mm256_sub_pd(_mm256_set1_pd(ray.origin.z), _mm256_load_pd(q.cz.as_ptr()));
        let (dx, dy, dz) = (
            _mm256_set1_pd(ray.dir.x),
            _mm256_set1_pd(ray.dir.y),
            _mm256_set1_pd(ray.dir.z),
        );
        let av = _mm256_set1_pd(a);
        let b = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(ocx, dx), _mm256_mul_pd(ocy, dy)),
            _mm256_mul_pd(ocz, dz),
        );
        let s = _mm256_div_pd(b, av);
        let lx = _mm256_sub_pd(ocx, _mm256_mul_pd(dx, s));
        let ly = _mm256_sub_pd(ocy, _mm256_mul_pd(dy, s));
        let lz = _mm256_sub_pd(ocz, _mm256_mul_pd(dz, s));
        let ll = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(lx, lx), _mm256_mul_pd(ly, ly)),
            _mm256_mul_pd(lz, lz),
        );
        let r2 = _mm256_load_pd(q.r2.as_ptr());
        let disc = _mm256_mul_pd(av, _mm256_sub_pd(r2, ll));
        // Not NaN and not negative (an ordered comparison is false for NaN); an infinite `a`
        // misses as in the scalar test.
        let lanes = if a == f64::INFINITY {
            0
        } else {
            (1u32 << q.len) - 1
        };
        let met = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_GE_OQ>(disc, zero)) as u32 & lanes;
        if met == 0 {
            return MISSED;
        }
        let sign = _mm256_set1_pd(-0.0);
        let root = _mm256_sqrt_pd(disc);
        let signed = _mm256_or_pd(_mm256_andnot_pd(sign, root), _mm256_and_pd(sign, b));
        let qq = _mm256_xor_pd(_mm256_add_pd(b, signed), sign);
        let c = _mm256_sub_pd(
            _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(ocx, ocx), _mm256_mul_pd(ocy, ocy)),
                _mm256_mul_pd(ocz, ocz),
            ),
            r2,
        );
        let x = _mm256_div_pd(c, qq);
        let y = _mm256_div_pd(qq, av);
        // The nearer root first; with a NaN, `y` first (as `x <= y` is then false).
        let le = _mm256_cmp_pd::<_CMP_LE_OQ>(x, y);
        let mut lo = _mm256_blendv_pd(y, x, le);
        let mut hi = _mm256_blendv_pd(x, y, le);
        // `q = 0`: both roots are 0.
        let qzero = _mm256_cmp_pd::<_CMP_EQ_OQ>(qq, zero);
        lo = _mm256_blendv_pd(lo, zero, qzero);
        hi = _mm256_blendv_pd(hi, zero, qzero);
        let (t0, t1) = (_mm256_set1_pd(tmin), _mm256_set1_pd(tmax));
        let within = |r| {
            _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GT_OQ>(r, t0),
                _mm256_cmp_pd::<_CMP_LT_OQ>(r, t1),
            )
        };
        let lo_in = within(lo);
        let inside = _mm256_movemask_pd(_mm256_or_pd(lo_in, within(hi))) as u32 & met;
        let mut out = QuadRoots {
            met,
            inside,
            ..MISSED
        };
        _mm256_storeu_pd(out.lo.as_mut_ptr(), lo);
        _mm256_storeu_pd(out.hi.as_mut_ptr(), hi);
        _mm256_storeu_pd(out.first.as_mut_ptr(), _mm256_blendv_pd(hi, lo, lo_in));
        out
    }
}

/// [`PreparedSphere::newton`] on the four lanes at once, in its operations and order (the
/// safeguarded step of [`crate::render::shapes::error::refine`]: no step from a zero or
/// non-finite value or slope, and the step kept only where it lowers `|f|`), so each lane has
/// the scalar step's bits.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn newton_avx2(q: &SphereQuad, ray: &Ray, t: &[f64; 4]) -> [f64; 4] {
    use std::arch::x86_64::*;
    // SAFETY: the caller guarantees AVX2; the quad's rows are 32 aligned bytes each.
    unsafe {
        let ocx = _mm256_sub_pd(_mm256_set1_pd(ray.origin.x), _mm256_load_pd(q.cx.as_ptr()));
        let ocy = _mm256_sub_pd(_mm256_set1_pd(ray.origin.y), _mm256_load_pd(q.cy.as_ptr()));
        let ocz = _mm256_sub_pd(_mm256_set1_pd(ray.origin.z), _mm256_load_pd(q.cz.as_ptr()));
        let (dx, dy, dz) = (
            _mm256_set1_pd(ray.dir.x),
            _mm256_set1_pd(ray.dir.y),
            _mm256_set1_pd(ray.dir.z),
        );
        let r2 = _mm256_load_pd(q.r2.as_ptr());
        let sign = _mm256_set1_pd(-0.0);
        let inf = _mm256_set1_pd(f64::INFINITY);
        let zero = _mm256_setzero_pd();
        let abs = |x| _mm256_andnot_pd(sign, x);
        let finite = |x| _mm256_cmp_pd::<_CMP_LT_OQ>(abs(x), inf);
        // `f(t) = |oc + dir·t|² − r²` at the lanes' `t`.
        let f = |t| {
            let px = _mm256_add_pd(ocx, _mm256_mul_pd(dx, t));
            let py = _mm256_add_pd(ocy, _mm256_mul_pd(dy, t));
            let pz = _mm256_add_pd(ocz, _mm256_mul_pd(dz, t));
            let len2 = _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(px, px), _mm256_mul_pd(py, py)),
                _mm256_mul_pd(pz, pz),
            );
            (px, py, pz, _mm256_sub_pd(len2, r2))
        };
        let t0 = _mm256_loadu_pd(t.as_ptr());
        let (px, py, pz, v) = f(t0);
        let dot = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(px, dx), _mm256_mul_pd(py, dy)),
            _mm256_mul_pd(pz, dz),
        );
        let dv = _mm256_mul_pd(_mm256_set1_pd(2.0), dot);
        // Where a step is taken at all.
        let step = _mm256_and_pd(
            _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_NEQ_UQ>(v, zero),
                _mm256_cmp_pd::<_CMP_NEQ_UQ>(dv, zero),
            ),
            _mm256_and_pd(finite(v), finite(dv)),
        );
        let t1 = _mm256_sub_pd(t0, _mm256_div_pd(v, dv));
        let (_, _, _, v1) = f(t1);
        let better = _mm256_and_pd(finite(t1), _mm256_cmp_pd::<_CMP_LT_OQ>(abs(v1), abs(v)));
        let mut out = [0.0; 4];
        _mm256_storeu_pd(
            out.as_mut_ptr(),
            _mm256_blendv_pd(t0, t1, _mm256_and_pd(step, better)),
        );
        out
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::{ErrorQuad, SphereQuad};
    use crate::render::ray::Ray;
    use crate::render::shapes::{PreparedSphere, Sphere};
    use crate::render::tests::Gen;

    /// Every lane's roots are the scalar ones bit for bit, on random spheres of any scale and
    /// rays from far away, near, on and inside them, grazing ones and degenerate numbers.
    #[test]
    fn lanes_are_the_scalar_roots() {
        let mut g = Gen(0x9A4D);
        let mut met = 0;
        for i in 0..100_000 {
            let n = 1 + (i % 4);
            let scale = g.scale(-3.0, 3.0);
            let spheres: Vec<PreparedSphere> = (0..n)
                .map(|_| {
                    Sphere {
                        center: g.point(4.0) * scale,
                        radius: g.scale(-2.0, 1.0) * scale,
                    }
                    .prepared()
                })
                .collect();
            let quad = SphereQuad::new(&spheres).expect("at most four");
            let target = spheres[i % n].center + g.unit() * spheres[i % n].r2.sqrt() * g.uniform();
            let origin = match i % 4 {
                0 => spheres[0].center + g.unit() * spheres[0].r2.sqrt(),
                1 => g.point(50.0) * scale,
                _ => g.point(4.0) * scale,
            };
            let mut dir = match i % 3 {
                0 => target - origin,
                _ => g.unit() * g.scale(-2.0, 2.0),
            };
            if i % 97 == 0 {
                dir = DVec3::new(g.special(dir.x), g.special(dir.y), dir.z);
            }
            let ray = Ray::new(origin, dir);
            let a = ray.dir.length_squared();
            let (tmin, tmax) = match i % 5 {
                0 => (0.0, f64::INFINITY),
                1 => (-f64::INFINITY, f64::INFINITY),
                _ => {
                    let t = g.point(2.0).x * scale;
                    (t, t + g.uniform() * 4.0 * scale)
                }
            };
            let got = quad.roots(&ray, a, tmin, tmax);
            for (k, s) in spheres.iter().enumerate() {
                let want = s.roots(&ray, a);
                let first = want.and_then(|r| r.first_in(tmin, tmax));
                assert_eq!(
                    got.inside & (1 << k) != 0,
                    first.is_some(),
                    "case {i} lane {k}: inside ({tmin}, {tmax})"
                );
                if let Some(t) = first {
                    assert_eq!(got.first[k].to_bits(), t.to_bits(), "case {i} lane {k}");
                }
                let bits = |r: Option<crate::render::shapes::SphereRoots>| {
                    r.map(|r| (r.first.to_bits(), r.second.to_bits()))
                };
                assert_eq!(
                    bits(got.get(k)),
                    bits(want),
                    "case {i} lane {k}: {ray:?} {s:?}"
                );
                met += usize::from(want.is_some());
            }
            assert_eq!(got.met >> n, 0, "case {i}: unused lanes");
            assert_eq!(got.inside & !got.met, 0, "case {i}: inside lanes are met");
            // The Newton steps from the lanes' roots (refined where the line meets the sphere,
            // near-tangent and all) and from anywhere.
            let mut from = [0.0; 4];
            for (k, t) in from.iter_mut().enumerate().take(n) {
                *t = match (got.get(k), g.below(4)) {
                    (Some(r), 0) => r.first,
                    (Some(r), 1) => r.second,
                    (Some(r), 2) => r.first * (1.0 + (g.uniform() - 0.5) * 1e-9),
                    _ => {
                        let t = g.point(3.0).x * scale;
                        g.special(t)
                    }
                };
            }
            let steps = quad.newton(&ray, &from);
            let scalar = quad.newton_scalar(&ray, &from);
            for (k, s) in spheres.iter().enumerate() {
                let want = s.newton(&ray, from[k]);
                assert_eq!(
                    steps[k].to_bits(),
                    want.to_bits(),
                    "case {i} lane {k}: Newton step from {}",
                    from[k]
                );
                assert_eq!(scalar[k].to_bits(), want.to_bits(), "case {i} lane {k}");
            }
        }
        assert!(met > 50_000, "the lines meet the spheres ({met})");
    }

    /// Every lane's error bound is [`Sphere::error`]'s bit for bit (NaN where it is NaN), at
    /// the refined roots of random spheres of any scale and sign of radius, at far and
    /// degenerate `t`, for rays of any length from anywhere.
    #[test]
    fn error_lanes_are_the_scalar_bounds() {
        let mut g = Gen(0xE770);
        let mut finite = 0;
        for i in 0..100_000 {
            let n = 1 + (i % 4);
            let scale = g.scale(-3.0, 3.0);
            let spheres: Vec<Sphere> = (0..n)
                .map(|_| Sphere {
                    center: g.point(4.0) * scale,
                    radius: g.scale(-2.0, 1.0) * scale * if i % 11 == 0 { -1.0 } else { 1.0 },
                })
                .collect();
            let quad = ErrorQuad::new(&spheres).expect("at most four");
            let prepared: Vec<PreparedSphere> = spheres.iter().map(|s| s.prepared()).collect();
            let roots = SphereQuad::new(&prepared).expect("at most four");
            let origin = match i % 3 {
                0 => spheres[0].center + g.unit() * spheres[0].radius,
                _ => g.point(20.0) * scale,
            };
            let mut dir = (spheres[i % n].center + g.point(1.0) * scale - origin)
                * if i % 5 == 0 { g.scale(-3.0, 3.0) } else { 1.0 };
            if i % 97 == 0 {
                dir = DVec3::new(g.special(dir.x), dir.y, g.special(dir.z));
            }
            let ray = Ray::new(origin, dir);
            let r = roots.roots(
                &ray,
                ray.dir.length_squared(),
                f64::NEG_INFINITY,
                f64::INFINITY,
            );
            let mut at = [0.0; 4];
            for (k, t) in at.iter_mut().enumerate().take(n) {
                *t = match (r.get(k), g.below(4)) {
                    (Some(r), 0) => r.first,
                    (Some(r), 1) => r.second,
                    _ => {
                        let t = g.point(3.0).x * scale * g.scale(-3.0, 3.0);
                        g.special(t)
                    }
                };
            }
            let at = roots.newton(&ray, &at);
            let got = quad.errors(&ray, &at);
            let scalar = quad.errors_scalar(&ray, &at);
            for (k, s) in spheres.iter().enumerate() {
                let want = s.error(&ray, at[k]);
                let bits = |x: f64| if x.is_nan() { None } else { Some(x.to_bits()) };
                assert_eq!(bits(got[k]), bits(want), "case {i} lane {k}: at {}", at[k]);
                assert_eq!(scalar[k].to_bits(), want.to_bits(), "case {i} lane {k}");
                finite += usize::from(want.is_finite() && want > 0.0);
            }
        }
        assert!(finite > 200_000, "the bounds are numbers ({finite})");
    }
}
