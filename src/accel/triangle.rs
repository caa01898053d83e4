//! The watertight ray/triangle test of Woop, Benthin and Wald (2013), in f64.

use super::aabb::Ray;
use super::bvh::BoxRay;
use glam::DVec3;

/// Per-ray setup for triangle and box tests, done once per ray and mesh query: the shear that maps
/// the ray onto +z (dominant axis chosen so the division is well conditioned) and the slab data.
#[derive(Clone, Copy, Debug)]
pub struct RayPre {
    /// The ray origin.
    pub origin: DVec3,
    /// The axis permutation `(kx, ky, kz)`: `kz` is the dominant axis of the direction.
    pub(crate) k: [usize; 3],
    /// The shear `(S_x, S_y, S_z)`: ray-space coordinates of `q = p - origin` are
    /// `(q[kx] - S_x·q[kz], q[ky] - S_y·q[kz], S_z·q[kz])`.
    pub(crate) shear: [f64; 3],
    pub(crate) boxes: BoxRay,
}

impl RayPre {
    /// The setup for `ray` (its direction must not be zero).
    pub fn new(ray: &Ray) -> RayPre {
        let d = ray.dir.to_array();
        let a = ray.dir.abs();
        let kz = if a.x >= a.y && a.x >= a.z {
            0
        } else if a.y >= a.z {
            1
        } else {
            2
        };
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        // Keep the winding (and so the sign of the edge functions) for a ray along −kz.
        if d[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        // Five quotients in three divisions (each lane rounds as its own division would): the
        // slab test's inverse direction, and the shear, whose S_z is the inverse's kz part.
        let [ix, iy] = div2([1.0, 1.0], [d[0], d[1]]);
        let [sx, sy] = div2([d[kx], d[ky]], [d[kz], d[kz]]);
        let inv = [ix, iy, 1.0 / d[2]];
        RayPre {
            origin: ray.origin,
            k: [kx, ky, kz],
            shear: [sx, sy, inv[kz]],
            boxes: BoxRay::with_inv(ray, inv),
        }
    }

    /// Ray-space coordinates of vertex `p`: x, y in the plane normal to the ray, z scaled so that
    /// the barycentric combination of z values is the hit distance times the determinant.
    #[inline(always)]
    fn project(&self, p: DVec3) -> DVec3 {
        let q = (p - self.origin).to_array();
        let [kx, ky, kz] = self.k;
        let [sx, sy, sz] = self.shear;
        DVec3::new(q[kx] - sx * q[kz], q[ky] - sy * q[kz], sz * q[kz])
    }
}

/// `[a₀ / b₀, a₁ / b₁]`, in one SSE2 division on x86-64.
#[inline(always)]
fn div2(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86-64; the arrays are 16 readable (writable) bytes.
        unsafe {
            let q = _mm_div_pd(_mm_loadu_pd(a.as_ptr()), _mm_loadu_pd(b.as_ptr()));
            let mut out = [0.0; 2];
            _mm_storeu_pd(out.as_mut_ptr(), q);
            out
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        [a[0] / b[0], a[1] / b[1]]
    }
}

/// A ray/triangle hit: distance and barycentrics, with `hit = (1-u-v)·v0 + u·v1 + v·v2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriHit {
    /// Ray parameter of the hit.
    pub t: f64,
    /// Weight of the second vertex.
    pub u: f64,
    /// Weight of the third vertex.
    pub v: f64,
}

/// `a·d - b·c` with the sign decided exactly: the fallback when the rounded value is zero, so
/// that a ray through an edge or vertex is classified consistently and not by a rounding accident.
/// Exact negation under swapped operands is what keeps neighbouring triangles watertight.
#[inline(never)]
#[cold]
fn exact_diff_of_products(a: f64, d: f64, b: f64, c: f64) -> f64 {
    let p = a * d;
    let e = a.mul_add(d, -p);
    let q = b * c;
    let f = b.mul_add(c, -q);
    (p - q) + (e - f)
}

/// Intersects the ray of `pre` with the triangle `(v0, v1, v2)` in `(t_min, t_max)`.
/// Watertight: a ray through a shared edge or vertex of a closed mesh hits at least one of the
/// triangles around it. Both sides of the triangle are hit; degenerate triangles never are.
#[inline(always)]
pub fn intersect_triangle(
    pre: &RayPre,
    v0: DVec3,
    v1: DVec3,
    v2: DVec3,
    t_min: f64,
    t_max: f64,
) -> Option<TriHit> {
    let a = pre.project(v0);
    let b = pre.project(v1);
    let c = pre.project(v2);
    // Edge functions: twice the signed areas of the sub-triangles seen from the ray.
    let mut e0 = c.x * b.y - c.y * b.x;
    let mut e1 = a.x * c.y - a.y * c.x;
    let mut e2 = b.x * a.y - b.y * a.x;
    if e0 == 0.0 || e1 == 0.0 || e2 == 0.0 {
        e0 = exact_diff_of_products(c.x, b.y, c.y, b.x);
        e1 = exact_diff_of_products(a.x, c.y, a.y, c.x);
        e2 = exact_diff_of_products(b.x, a.y, b.y, a.x);
    }
    if (e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0) {
        return None;
    }
    let det = e0 + e1 + e2;
    if det == 0.0 || det.is_nan() {
        return None;
    }
    let t_scaled = e0 * a.z + e1 * b.z + e2 * c.z;
    let inv = 1.0 / det;
    let t = t_scaled * inv;
    if !(t > t_min && t < t_max) {
        return None;
    }
    Some(TriHit {
        t,
        u: e1 * inv,
        v: e2 * inv,
    })
}

/// Whether the ray of `pre` hits the triangle in `(t_min, t_max)` (same test, no barycentrics).
#[inline(always)]
pub fn hits_triangle(
    pre: &RayPre,
    v0: DVec3,
    v1: DVec3,
    v2: DVec3,
    t_min: f64,
    t_max: f64,
) -> bool {
    intersect_triangle(pre, v0, v1, v2, t_min, t_max).is_some()
}

/// Per-lane results of [`block4_avx2`]: lanes that hit (in range), lanes whose edge functions
/// need the exact fallback (one of them rounded to zero), and the values to finish a hit with.
#[cfg(target_arch = "x86_64")]
pub(crate) struct Batch4 {
    pub hit: u32,
    pub exact: u32,
    t: std::arch::x86_64::__m256d,
    e1: std::arch::x86_64::__m256d,
    e2: std::arch::x86_64::__m256d,
    inv: std::arch::x86_64::__m256d,
}

#[cfg(target_arch = "x86_64")]
impl Batch4 {
    /// The lane of [`Batch4::hit`] (which must not be empty) with the least `t`, the lowest of
    /// equals: the one a slot-order pass with a strict `t < t_max` keeps.
    #[inline(always)]
    pub fn first_nearest(&self) -> u32 {
        let hit = self.hit;
        if hit & (hit - 1) == 0 {
            return hit.trailing_zeros();
        }
        let mut t = [0.0f64; 4];
        // SAFETY: t is 32 writable bytes; Batch4 exists only where the CPU has AVX2.
        unsafe { std::arch::x86_64::_mm256_storeu_pd(t.as_mut_ptr(), self.t) };
        let mut lanes = hit;
        let mut best = lanes.trailing_zeros();
        lanes &= lanes - 1;
        while lanes != 0 {
            let lane = lanes.trailing_zeros();
            lanes &= lanes - 1;
            if t[lane as usize] < t[best as usize] {
                best = lane;
            }
        }
        best
    }

    /// The hit of lane `lane` (which must be in [`Batch4::hit`]).
    #[inline(always)]
    pub fn get(&self, lane: usize) -> TriHit {
        let lanes = |v| {
            let mut a = [0.0f64; 4];
            // SAFETY: a is 32 writable bytes; Batch4 exists only where the CPU has AVX2.
            unsafe { std::arch::x86_64::_mm256_storeu_pd(a.as_mut_ptr(), v) };
            a[lane]
        };
        let inv = lanes(self.inv);
        TriHit {
            t: lanes(self.t),
            u: lanes(self.e1) * inv,
            v: lanes(self.e2) * inv,
        }
    }
}

/// Four triangles' corners in structure-of-arrays form, as the four-lane test reads them:
/// `c[3·corner + axis][lane]`. A mesh stores its triangles in these blocks in leaf order, so a
/// leaf's test loads its corners directly (no index triples, no gathers); lanes no triangle
/// uses hold zeros and are masked out.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(32))]
pub(crate) struct TriBlock {
    pub(crate) c: [[f64; 4]; 9],
}

impl TriBlock {
    /// The corners of the triangle in `lane`.
    #[inline(always)]
    pub(crate) fn corners(&self, lane: usize) -> [DVec3; 3] {
        let c = &self.c;
        [
            DVec3::new(c[0][lane], c[1][lane], c[2][lane]),
            DVec3::new(c[3][lane], c[4][lane], c[5][lane]),
            DVec3::new(c[6][lane], c[7][lane], c[8][lane]),
        ]
    }

    /// Stores triangle `(a, b, c)` in `lane`.
    pub(crate) fn set(&mut self, lane: usize, corners: [DVec3; 3]) {
        for (j, p) in corners.into_iter().enumerate() {
            for (axis, x) in p.to_array().into_iter().enumerate() {
                self.c[3 * j + axis][lane] = x;
            }
        }
    }
}

/// [`intersect_triangle`] on the four triangles of a block at once (AVX2, four f64 lanes), with
/// the same operations in the same order, so every lane's result is bit-identical to the scalar
/// test. Only lanes in `lanes` (a bit mask) are reported: lanes whose edge functions round to
/// zero in [`Batch4::exact`] for the scalar test (its exact fallback), hits in [`Batch4::hit`].
///
/// Not a `#[target_feature]` function, so that it can be `#[inline(always)]`: it is meant to be
/// inlined into the AVX2 traversal (where the intrinsics are inlined in turn).
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn block4_avx2(
    pre: &RayPre,
    block: &TriBlock,
    lanes: u32,
    t_min: f64,
    t_max: f64,
) -> Batch4 {
    use std::arch::x86_64::*;
    // SAFETY: the caller guarantees AVX2; every row of the block is 32 aligned bytes.
    unsafe {
        let [kx, ky, kz] = pre.k;
        let o = pre.origin.to_array();
        let (ox, oy, oz) = (
            _mm256_set1_pd(o[kx]),
            _mm256_set1_pd(o[ky]),
            _mm256_set1_pd(o[kz]),
        );
        let (sx, sy, sz) = (
            _mm256_set1_pd(pre.shear[0]),
            _mm256_set1_pd(pre.shear[1]),
            _mm256_set1_pd(pre.shear[2]),
        );
        let rows = &block.c;
        macro_rules! project {
            ($j:expr) => {{
                let px = _mm256_load_pd(rows[3 * $j + kx].as_ptr());
                let py = _mm256_load_pd(rows[3 * $j + ky].as_ptr());
                let pz = _mm256_load_pd(rows[3 * $j + kz].as_ptr());
                let (qx, qy, qz) = (
                    _mm256_sub_pd(px, ox),
                    _mm256_sub_pd(py, oy),
                    _mm256_sub_pd(pz, oz),
                );
                (
                    _mm256_sub_pd(qx, _mm256_mul_pd(sx, qz)),
                    _mm256_sub_pd(qy, _mm256_mul_pd(sy, qz)),
                    _mm256_mul_pd(sz, qz),
                )
            }};
        }
        let (ax, ay, az) = project!(0);
        let (bx, by, bz) = project!(1);
        let (cx, cy, cz) = project!(2);
        let e0 = _mm256_sub_pd(_mm256_mul_pd(cx, by), _mm256_mul_pd(cy, bx));
        let e1 = _mm256_sub_pd(_mm256_mul_pd(ax, cy), _mm256_mul_pd(ay, cx));
        let e2 = _mm256_sub_pd(_mm256_mul_pd(bx, ay), _mm256_mul_pd(by, ax));
        let zero = _mm256_setzero_pd();
        let eq0 = _mm256_or_pd(
            _mm256_or_pd(
                _mm256_cmp_pd::<_CMP_EQ_OQ>(e0, zero),
                _mm256_cmp_pd::<_CMP_EQ_OQ>(e1, zero),
            ),
            _mm256_cmp_pd::<_CMP_EQ_OQ>(e2, zero),
        );
        let neg = _mm256_or_pd(
            _mm256_or_pd(
                _mm256_cmp_pd::<_CMP_LT_OQ>(e0, zero),
                _mm256_cmp_pd::<_CMP_LT_OQ>(e1, zero),
            ),
            _mm256_cmp_pd::<_CMP_LT_OQ>(e2, zero),
        );
        let pos = _mm256_or_pd(
            _mm256_or_pd(
                _mm256_cmp_pd::<_CMP_GT_OQ>(e0, zero),
                _mm256_cmp_pd::<_CMP_GT_OQ>(e1, zero),
            ),
            _mm256_cmp_pd::<_CMP_GT_OQ>(e2, zero),
        );
        let exact = _mm256_movemask_pd(eq0) as u32 & lanes;
        let sided = _mm256_and_pd(neg, pos);
        if (exact | !(_mm256_movemask_pd(sided) as u32)) & lanes == 0 {
            // No lane inside its edges (most blocks a ray reaches): skip the division.
            return Batch4 {
                hit: 0,
                exact: 0,
                t: zero,
                e1: zero,
                e2: zero,
                inv: zero,
            };
        }
        let det = _mm256_add_pd(_mm256_add_pd(e0, e1), e2);
        let t_scaled = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(e0, az), _mm256_mul_pd(e1, bz)),
            _mm256_mul_pd(e2, cz),
        );
        let inv = _mm256_div_pd(_mm256_set1_pd(1.0), det);
        let t = _mm256_mul_pd(t_scaled, inv);
        // NEQ_OQ is false for a NaN determinant, as the scalar test's `det.is_nan()`.
        let ok = _mm256_and_pd(
            _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_NEQ_OQ>(det, zero),
                _mm256_cmp_pd::<_CMP_GT_OQ>(t, _mm256_set1_pd(t_min)),
            ),
            _mm256_cmp_pd::<_CMP_LT_OQ>(t, _mm256_set1_pd(t_max)),
        );
        let ok = _mm256_andnot_pd(sided, ok);
        let hit = _mm256_movemask_pd(ok) as u32 & lanes & !exact;
        Batch4 {
            hit,
            exact,
            t,
            e1,
            e2,
            inv,
        }
    }
}
