//! Axis-aligned boxes (in object space).

use glam::DVec3;

use super::ShapeHit;
use super::error::{at_error, gamma, refine};
use crate::render::ray::Ray;

/// A box with sorted corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxShape {
    pub min: DVec3,
    pub max: DVec3,
}

impl BoxShape {
    /// Nearest hit in `(tmin, tmax)`: the entry face, or the exit face when the entry is out of range.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let mut t0 = f64::NEG_INFINITY;
        let mut t1 = f64::INFINITY;
        let (mut a0, mut a1) = (0usize, 0usize);
        let (mut s0, mut s1) = (0.0, 0.0);
        for a in 0..3 {
            let d = ray.dir[a];
            let o = ray.origin[a];
            if d == 0.0 {
                if o < self.min[a] || o > self.max[a] {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / d;
            let (near, far, sn) = if d > 0.0 {
                ((self.min[a] - o) * inv, (self.max[a] - o) * inv, -1.0)
            } else {
                ((self.max[a] - o) * inv, (self.min[a] - o) * inv, 1.0)
            };
            if near > t0 {
                t0 = near;
                a0 = a;
                s0 = sn;
            }
            if far < t1 {
                t1 = far;
                a1 = a;
                s1 = -sn;
            }
        }
        if t0 > t1 {
            return None;
        }
        // The hit lies on the plane of one face: refine `t` onto it and bound the rest.
        let face_hit = |t: f64, axis: usize, sign: f64| {
            let face = if sign < 0.0 {
                self.min[axis]
            } else {
                self.max[axis]
            };
            let d = ray.dir[axis];
            let tr = refine(t, |t| (ray.at(t)[axis] - face, d));
            // Never lose an accepted hit to a last-bit change.
            let t = if tr > tmin && tr < tmax { tr } else { t };
            let residual = (ray.at(t)[axis] - face).abs();
            let err = residual + gamma(2) * face.abs() + at_error(ray, t);
            let mut n = DVec3::ZERO;
            n[axis] = sign;
            ShapeHit::new(t, n).with_error(err)
        };
        if t0 > tmin && t0 < tmax {
            return Some(face_hit(t0, a0, s0));
        }
        if t1 > tmin && t1 < tmax {
            return Some(face_hit(t1, a1, s1));
        }
        None
    }

    /// Inside or on the surface (POV-Ray's box is closed).
    pub fn inside(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}
