//! Spheres.

use glam::DVec3;

use super::ShapeHit;
use crate::render::ray::Ray;

/// A sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

impl Sphere {
    /// Nearest hit in `(tmin, tmax)`. The discriminant is computed from the distance of the closest
    /// approach (no cancellation for distant spheres).
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let oc = ray.origin - self.center;
        let a = ray.dir.length_squared();
        if a == 0.0 {
            return None;
        }
        let tc = -oc.dot(ray.dir) / a;
        let l = oc + ray.dir * tc;
        let r2 = self.radius * self.radius;
        let disc = r2 - l.length_squared();
        if disc < 0.0 {
            return None;
        }
        let h = (disc / a).sqrt();
        for t in [tc - h, tc + h] {
            if t > tmin && t < tmax {
                let n = ray.at(t) - self.center;
                return Some(ShapeHit::new(t, n));
            }
        }
        None
    }
}
