//! Spheres.

use glam::DVec3;

use super::ShapeHit;
use super::error::{at_error, gamma, max_abs, refine};
use crate::render::ray::Ray;

/// A sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

impl Sphere {
    /// Nearest hit in `(tmin, tmax)`, in the numerically stable form of Ray Tracing Gems ch. 7: the
    /// discriminant from the distance of closest approach (no cancellation for distant or large
    /// spheres), the roots by the cancellation-free quadratic formula, and each root refined onto the
    /// sphere by a Newton step.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let oc = ray.origin - self.center;
        let a = ray.dir.length_squared();
        if a.is_nan() || a <= 0.0 || a.is_infinite() {
            return None;
        }
        let b = oc.dot(ray.dir);
        let l = oc - ray.dir * (b / a);
        let r2 = self.radius * self.radius;
        let disc = a * (r2 - l.length_squared());
        if disc.is_nan() || disc < 0.0 {
            return None;
        }
        let q = -(b + b.signum() * disc.sqrt());
        let c = oc.length_squared() - r2;
        let (t0, t1) = if q == 0.0 {
            (0.0, 0.0)
        } else {
            let (x, y) = (c / q, q / a);
            if x <= y { (x, y) } else { (y, x) }
        };
        let f = |t: f64| {
            let p = oc + ray.dir * t;
            (p.length_squared() - r2, 2.0 * p.dot(ray.dir))
        };
        for t in [t0, t1] {
            let t = refine(t, f);
            if t > tmin && t < tmax {
                let p = ray.at(t);
                let rel = oc + ray.dir * t;
                let residual = (rel.length() - self.radius).abs();
                let err = residual
                    + gamma(6) * (max_abs(rel) + self.radius.abs() + max_abs(ray.dir * t))
                    + gamma(1) * (max_abs(ray.origin) + max_abs(self.center))
                    + at_error(ray, t);
                return Some(ShapeHit::new(t, p - self.center).with_error(err));
            }
        }
        None
    }
}
