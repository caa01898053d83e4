//! Discs (flat annuli).

use glam::DVec3;

use super::ShapeHit;
use super::error::{max_abs, planar_in};
use crate::render::ray::{Aabb, Ray};

/// A disc through `center` perpendicular to the unit `normal`, between `hole_radius` and `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    pub center: DVec3,
    pub normal: DVec3,
    pub radius: f64,
    pub hole_radius: f64,
}

impl Disc {
    /// Nearest hit in `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let nd = self.normal.dot(ray.dir);
        // Only an exactly parallel ray cannot meet the plane: a grazing one (slope below POV-Ray's
        // 1e-10) still does, and the range check rejects its far-away hits.
        if nd == 0.0 || !nd.is_finite() {
            return None;
        }
        let t = (self.center - ray.origin).dot(self.normal) / nd;
        if !(t > tmin && t < tmax) {
            return None;
        }
        let d2 = (ray.at(t) - self.center).length_squared();
        if !(d2 <= self.radius * self.radius && d2 >= self.hole_radius * self.hole_radius) {
            return None;
        }
        let (t, err) = planar_in(
            ray,
            t,
            (tmin, tmax),
            self.normal,
            self.normal.dot(self.center),
            max_abs(self.center),
        );
        Some(ShapeHit::new(t, self.normal).with_error(err))
    }

    /// POV-Ray treats a disc as the half space behind its normal for inside tests.
    pub fn inside(&self, p: DVec3) -> bool {
        (p - self.center).dot(self.normal) < 0.0
    }

    /// Bounds.
    pub fn bounds(&self) -> Aabb {
        let n = self.normal;
        let e = DVec3::new(
            (1.0 - n.x * n.x).max(0.0).sqrt(),
            (1.0 - n.y * n.y).max(0.0).sqrt(),
            (1.0 - n.z * n.z).max(0.0).sqrt(),
        ) * self.radius;
        Aabb::new(self.center - e, self.center + e)
    }
}
