//! Triangles with the watertight test of Woop, Benthin and Wald (2013), and smooth triangles.

use glam::{DVec2, DVec3};

use super::ShapeHit;
use super::error::{max_abs, planar_in};
use crate::render::ray::Ray;

/// A flat triangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    pub points: [DVec3; 3],
}

/// A triangle with per-vertex normals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmoothTriangle {
    pub tri: Triangle,
    pub normals: [DVec3; 3],
}

/// Watertight ray/triangle test: `(t, barycentrics of p0, p1, p2)` with `tmin < t < tmax`.
pub fn watertight(p: &[DVec3; 3], ray: &Ray, tmin: f64, tmax: f64) -> Option<(f64, [f64; 3])> {
    let d = ray.dir;
    let ad = d.abs();
    let kz = if ad.x > ad.y {
        if ad.x > ad.z { 0 } else { 2 }
    } else if ad.y > ad.z {
        1
    } else {
        2
    };
    let mut kx = (kz + 1) % 3;
    let mut ky = (kx + 1) % 3;
    if d[kz] < 0.0 {
        std::mem::swap(&mut kx, &mut ky);
    }
    if d[kz] == 0.0 {
        return None;
    }
    let sx = d[kx] / d[kz];
    let sy = d[ky] / d[kz];
    let sz = 1.0 / d[kz];
    let a = p[0] - ray.origin;
    let b = p[1] - ray.origin;
    let c = p[2] - ray.origin;
    let (ax, ay) = (a[kx] - sx * a[kz], a[ky] - sy * a[kz]);
    let (bx, by) = (b[kx] - sx * b[kz], b[ky] - sy * b[kz]);
    let (cx, cy) = (c[kx] - sx * c[kz], c[ky] - sy * c[kz]);
    let u = cx * by - cy * bx;
    let v = ax * cy - ay * cx;
    let w = bx * ay - by * ax;
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let tt = u * (sz * a[kz]) + v * (sz * b[kz]) + w * (sz * c[kz]);
    let t = tt / det;
    if !(t > tmin && t < tmax) {
        return None;
    }
    Some((t, [u / det, v / det, w / det]))
}

impl Triangle {
    /// The geometric normal (right-handed order of the points; its side only matters for meshes with
    /// `inside_vector`, which count crossings).
    pub fn normal(&self) -> DVec3 {
        (self.points[1] - self.points[0]).cross(self.points[2] - self.points[0])
    }

    /// Whether the triangle spans a plane (a usable normal): collinear, coincident and non-finite
    /// corners are invisible, as POV-Ray drops degenerate triangles, rather than hit with a zero
    /// normal.
    pub fn has_plane(&self) -> bool {
        let n = self.normal();
        n.length_squared() > 0.0 && n.is_finite()
    }

    /// `t` refined onto the triangle's plane (staying in `range`) and the error bound of `ray.at(t)`.
    pub fn refined(&self, ray: &Ray, t: f64, range: (f64, f64)) -> (f64, f64) {
        let n = self.normal();
        let p = self.points;
        let magnitude = max_abs(p[0]).max(max_abs(p[1])).max(max_abs(p[2]));
        planar_in(ray, t, range, n, n.dot(p[0]), magnitude)
    }

    /// Nearest hit in `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let (t, b) = watertight(&self.points, ray, tmin, tmax)?;
        if !self.has_plane() {
            return None;
        }
        let (t, err) = self.refined(ray, t, (tmin, tmax));
        let mut h = ShapeHit::new(t, self.normal()).with_error(err);
        h.uv = DVec2::new(b[1], b[2]);
        Some(h)
    }
}

impl SmoothTriangle {
    /// Nearest hit in `(tmin, tmax)` with the interpolated shading normal.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let (t, b) = watertight(&self.tri.points, ray, tmin, tmax)?;
        if !self.tri.has_plane() {
            return None;
        }
        let (t, err) = self.tri.refined(ray, t, (tmin, tmax));
        let mut h = ShapeHit::new(t, self.tri.normal()).with_error(err);
        h.uv = DVec2::new(b[1], b[2]);
        let s = self.normals[0] * b[0] + self.normals[1] * b[1] + self.normals[2] * b[2];
        if s.length_squared() > 0.0 && s.is_finite() {
            // Keep the geometric normal on the side the shading normal chose.
            if s.dot(h.normal) < 0.0 {
                h.normal = -h.normal;
            }
            h.shading = Some(s);
        }
        Some(h)
    }
}
