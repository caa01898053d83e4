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
    /// Rows of the shear-permute map: `(row_x·p, row_y·p, row_z·p)` are the ray-space coordinates
    /// of `p - origin`. Each row is a unit vector plus at most one shear term, so the dot products
    /// round exactly like the paper's `p[kx] - S_x·p[kz]` (the extra terms are exact zeros).
    row_x: DVec3,
    row_y: DVec3,
    row_z: DVec3,
    pub(crate) boxes: BoxRay,
}

impl RayPre {
    /// The setup for `ray` (its direction must not be zero).
    pub fn new(ray: &Ray) -> RayPre {
        let d = ray.dir;
        let a = d.abs();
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
        let sx = d[kx] / d[kz];
        let sy = d[ky] / d[kz];
        let sz = 1.0 / d[kz];
        let unit = |k: usize| DVec3::AXES[k];
        RayPre {
            origin: ray.origin,
            row_x: unit(kx) - unit(kz) * sx,
            row_y: unit(ky) - unit(kz) * sy,
            row_z: unit(kz) * sz,
            boxes: BoxRay::new(ray),
        }
    }

    /// Ray-space coordinates of vertex `p`: x, y in the plane normal to the ray, z scaled so that
    /// the barycentric combination of z values is the hit distance times the determinant.
    #[inline(always)]
    fn project(&self, p: DVec3) -> DVec3 {
        let q = p - self.origin;
        DVec3::new(self.row_x.dot(q), self.row_y.dot(q), self.row_z.dot(q))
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
