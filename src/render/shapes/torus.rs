//! Tori around the y axis, by quartic root isolation in f64.

use glam::DVec3;

use super::error::{at_error, gamma, max_abs, refine};
use super::{ShapeHit, poly};
use crate::render::ray::{Aabb, Ray};

/// `(sqrt(x²+z²) − major)² + y² = minor²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torus {
    pub major: f64,
    pub minor: f64,
}

impl Torus {
    /// Bounds.
    pub fn bounds(&self) -> Aabb {
        let r = self.major.abs() + self.minor.abs();
        Aabb::new(
            DVec3::new(-r, -self.minor.abs(), -r),
            DVec3::new(r, self.minor.abs(), r),
        )
    }

    /// Nearest hit in `(tmin, tmax)`. The quartic is set up from the point where the ray enters the
    /// bounding box, in unit-length steps, which keeps its coefficients well conditioned.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let len = ray.dir.length();
        if len == 0.0 {
            return None;
        }
        let (t0, t1) = self.bounds().hit_interval(ray, tmin.max(f64::MIN), tmax)?;
        let dir = ray.dir / len;
        let start = t0.max(tmin);
        let o = ray.at(start);
        let (rr, r) = (self.major * self.major, self.minor * self.minor);
        let e = o.dot(dir);
        let g = o.length_squared() + rr - r;
        let a = dir.x * dir.x + dir.z * dir.z;
        let b = 2.0 * (o.x * dir.x + o.z * dir.z);
        let c = o.x * o.x + o.z * o.z;
        let coeffs = [
            1.0,
            4.0 * e,
            4.0 * e * e + 2.0 * g - 4.0 * rr * a,
            4.0 * e * g - 4.0 * rr * b,
            g * g - 4.0 * rr * c,
        ];
        // Sizes of the terms each coefficient is made of: a tangent (double) root is only found
        // when the value at the critical point is compared with the rounding of those terms.
        let magnitudes = [
            1.0,
            4.0 * e.abs(),
            4.0 * e * e + 2.0 * g.abs() + 4.0 * rr * a,
            4.0 * (e * g).abs() + 4.0 * rr * b.abs(),
            g * g + 4.0 * rr * c,
        ];
        let span = (t1 - start) * len;
        for u in poly::roots_in_touching(&coeffs, Some(&magnitudes), 0.0, span + 1e-9) {
            // Polish the root on the torus equation itself, in the ray's own parameter; at a
            // tangent root the derivative vanishes and a Newton step could jump to another root,
            // so only a small correction is kept.
            let t0 = start + u / len;
            let polished = refine(t0, |t| {
                let (f, g) = self.eval(ray.at(t));
                (f, g.dot(ray.dir))
            });
            let t = if (polished - t0).abs() * len <= 1e-9 * (1.0 + self.major.abs()) {
                polished
            } else {
                t0
            };
            if t > tmin && t < tmax {
                let p = ray.at(t);
                let (f, n) = self.eval(p);
                let s = p.length_squared() + rr + r;
                let glen = n.length();
                // |F|/|∇F| estimates the distance to the surface; F's own rounding is of the
                // size of its terms.
                let err = if glen > 0.0 {
                    (f.abs() + gamma(12) * s * s) / glen
                } else {
                    gamma(12) * (max_abs(p) + self.major.abs() + self.minor.abs())
                } + gamma(4) * (max_abs(p) + self.major.abs())
                    + at_error(ray, t);
                return Some(ShapeHit::new(t, n).with_error(err));
            }
        }
        None
    }

    /// `F(p) = (|p|² + R² − r²)² − 4R²(x² + z²)` and its gradient (the outward normal).
    fn eval(&self, p: DVec3) -> (f64, DVec3) {
        let (rr, r) = (self.major * self.major, self.minor * self.minor);
        let s = p.length_squared() + rr - r;
        let f = s * s - 4.0 * rr * (p.x * p.x + p.z * p.z);
        let g = DVec3::new(p.x * (s - 2.0 * rr), p.y * s, p.z * (s - 2.0 * rr)) * 4.0;
        (f, g)
    }

    /// Inside the tube.
    pub fn inside(&self, p: DVec3) -> bool {
        let q = (p.x * p.x + p.z * p.z).sqrt() - self.major;
        q * q + p.y * p.y <= self.minor * self.minor
    }
}
