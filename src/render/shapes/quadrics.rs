//! Cylinders and cones (capped unless `open`), as one truncated-cone solver in f64.

use glam::DVec3;

use super::error::{at_error, gamma, max_abs, planar, refine};
use super::{ShapeHit, poly};
use crate::render::ray::{Aabb, Ray};

/// A truncated cone from `base` (radius `base_radius`) along the unit `axis` for `height`
/// (radius `cap_radius`). A cylinder is a cone with equal radii.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    pub base: DVec3,
    pub axis: DVec3,
    pub height: f64,
    pub base_radius: f64,
    pub cap_radius: f64,
    pub open: bool,
}

/// Cylinders are cones with equal radii.
pub type Cylinder = Cone;

impl Cone {
    /// From the two end points; `None` when they coincide.
    pub fn new(
        base: DVec3,
        base_radius: f64,
        cap: DVec3,
        cap_radius: f64,
        open: bool,
    ) -> Option<Cone> {
        let d = cap - base;
        let height = d.length();
        if height.is_nan() || height <= 0.0 || !height.is_finite() {
            return None;
        }
        Some(Cone {
            base,
            axis: d / height,
            height,
            base_radius,
            cap_radius,
            open,
        })
    }

    fn slope(&self) -> f64 {
        (self.cap_radius - self.base_radius) / self.height
    }

    /// Nearest hit in `(tmin, tmax)` on the side or the caps.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let k = self.slope();
        let w0 = ray.origin - self.base;
        let s0 = w0.dot(self.axis);
        let sd = ray.dir.dot(self.axis);
        let r0v = w0 - self.axis * s0;
        let rdv = ray.dir - self.axis * sd;
        let rad0 = self.base_radius + k * s0;
        let a = rdv.length_squared() - k * k * sd * sd;
        let b = 2.0 * (rdv.dot(r0v) - k * sd * rad0);
        let c = r0v.length_squared() - rad0 * rad0;
        let mut best: Option<ShapeHit> = None;
        let consider = |h: ShapeHit, best: &mut Option<ShapeHit>| {
            if h.t > tmin && h.t < tmax && best.is_none_or(|b| h.t < b.t) {
                *best = Some(h);
            }
        };
        // Size of the numbers the side's equation is built from (for its rounding bound).
        let scale = max_abs(w0) + self.base_radius.abs() + self.cap_radius.abs() + self.height;
        let side = |t: f64| {
            let radial = r0v + rdv * t;
            let rad = rad0 + k * sd * t;
            (
                radial.length_squared() - rad * rad,
                2.0 * (rdv.dot(radial) - k * sd * rad),
            )
        };
        if let Some((ta, tb)) = poly::quadratic(a, b, c) {
            for t in [ta, tb] {
                let t = refine(t, side);
                let s = s0 + t * sd;
                // The radius must be the sheet we meant (a double cone has two).
                if s >= 0.0 && s <= self.height && self.base_radius + k * s >= 0.0 {
                    let radial = r0v + rdv * t;
                    let len = radial.length();
                    if len > 0.0 {
                        let n = radial / len - self.axis * k;
                        let residual =
                            (len - (self.base_radius + k * s)).abs() / (1.0 + k * k).sqrt();
                        let err = residual
                            + gamma(10) * (scale + max_abs(ray.dir * t)) * (1.0 + k.abs())
                            + gamma(1) * (max_abs(ray.origin) + max_abs(self.base))
                            + at_error(ray, t);
                        consider(ShapeHit::new(t, n).with_error(err), &mut best);
                    }
                }
            }
        }
        if !self.open && sd != 0.0 {
            for (s_cap, r, sign) in [
                (0.0, self.base_radius, -1.0),
                (self.height, self.cap_radius, 1.0),
            ] {
                if r <= 0.0 {
                    continue;
                }
                let t = (s_cap - s0) / sd;
                let radial = r0v + rdv * t;
                if radial.length_squared() <= r * r {
                    let centre = self.base + self.axis * s_cap;
                    let (t, err) =
                        planar(ray, t, self.axis, self.axis.dot(centre), max_abs(centre));
                    consider(
                        ShapeHit::new(t, self.axis * sign).with_error(err),
                        &mut best,
                    );
                }
            }
        }
        best
    }

    /// Inside the solid, with POV-Ray's tolerance in normalized units: a capped shape shrinks by
    /// 1e-10, an open one grows by it.
    pub fn inside(&self, p: DVec3) -> bool {
        let eps = if self.open { 1e-10 } else { -1e-10 };
        let w = p - self.base;
        let z = w.dot(self.axis) / self.height;
        if z < -eps || z > 1.0 + eps {
            return false;
        }
        let r = self.base_radius + (self.cap_radius - self.base_radius) * z;
        if r <= 0.0 {
            return false;
        }
        (w - self.axis * (z * self.height)).length_squared() / (r * r) <= 1.0 + eps
    }

    /// Bounds: the box around both end discs.
    pub fn bounds(&self) -> Aabb {
        let cap = self.base + self.axis * self.height;
        let disc_extent = |r: f64| {
            let a = self.axis;
            DVec3::new(
                (1.0 - a.x * a.x).max(0.0).sqrt(),
                (1.0 - a.y * a.y).max(0.0).sqrt(),
                (1.0 - a.z * a.z).max(0.0).sqrt(),
            ) * r
        };
        let e0 = disc_extent(self.base_radius.abs());
        let e1 = disc_extent(self.cap_radius.abs());
        Aabb::new(self.base - e0, self.base + e0).union(Aabb::new(cap - e1, cap + e1))
    }
}
