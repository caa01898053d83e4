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
    /// spheres), the roots by the cancellation-free quadratic formula, and the accepted root refined
    /// onto the sphere by a Newton step.
    ///
    /// What we measured (callgrind, Whitted scene): two thirds of the sphere tests meet the sphere's
    /// line but have no root in range (behind the ray, beyond the nearest hit so far); refining
    /// both roots before the range test made a test cost 228 instructions against 73 before the
    /// refinement existed. The range test now comes first, on the unrefined roots, and only the
    /// accepted root is refined (kept unrefined if the step would leave the interval, so a hit is
    /// never lost to a last-bit change); its error bound is computed once.
    #[inline]
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let t = self.probe(ray, tmin, tmax)?;
        Some(self.finish(ray, t))
    }

    /// The `t` of [`Sphere::intersect`]'s hit, without its normal and error bound (closest-hit
    /// traversal asks this of every candidate and finishes only the winner).
    #[inline]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        let t = self.root_in(ray, tmin, tmax)?;
        let oc = ray.origin - self.center;
        let r2 = self.radius * self.radius;
        let tr = refine(t, |t: f64| {
            let p = oc + ray.dir * t;
            (p.length_squared() - r2, 2.0 * p.dot(ray.dir))
        });
        Some(if tr > tmin && tr < tmax { tr } else { t })
    }

    /// The hit at a `t` found by [`Sphere::probe`]: normal and error bound.
    #[inline]
    pub fn finish(&self, ray: &Ray, t: f64) -> ShapeHit {
        let oc = ray.origin - self.center;
        let p = ray.at(t);
        let rel = oc + ray.dir * t;
        let residual = (rel.length() - self.radius).abs();
        let err = residual
            + gamma(6) * (max_abs(rel) + self.radius.abs() + max_abs(ray.dir * t))
            + gamma(1) * (max_abs(ray.origin) + max_abs(self.center))
            + at_error(ray, t);
        ShapeHit::new(t, p - self.center).with_error(err)
    }

    /// The nearer unrefined root in `(tmin, tmax)`: what [`Sphere::intersect`] accepts, without
    /// its refinement and error bound (shadow rays only ask whether there is one).
    #[inline]
    pub fn root_in(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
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
        if t0 > tmin && t0 < tmax {
            Some(t0)
        } else if t1 > tmin && t1 < tmax {
            Some(t1)
        } else {
            None
        }
    }
}
