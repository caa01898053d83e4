//! Polygons: planar, possibly several sub-polygons, even–odd inside rule.

use glam::{DVec2, DVec3};

use super::{ShapeHit, error};
use crate::render::ray::{Aabb, Ray};

/// A planar polygon. The points form one cyclic list (sub-polygons closed by repeating their first
/// point); edges that join sub-polygons appear twice and cancel in the even–odd count.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    pub normal: DVec3,
    pub distance: f64,
    /// Points projected on the two axes where the plane is widest.
    pub projected: Vec<DVec2>,
    axes: (usize, usize),
    bounds: Aabb,
}

impl Polygon {
    /// From planar points; `None` if they span no plane.
    pub fn new(points: &[DVec3]) -> Option<Polygon> {
        if points.len() < 3 {
            return None;
        }
        // Newell's normal.
        let mut n = DVec3::ZERO;
        for i in 0..points.len() {
            let a = points[i];
            let b = points[(i + 1) % points.len()];
            n += DVec3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        let n = n.try_normalize()?;
        let an = n.abs();
        let axes = if an.x >= an.y && an.x >= an.z {
            (1, 2)
        } else if an.y >= an.z {
            (2, 0)
        } else {
            (0, 1)
        };
        let projected = points
            .iter()
            .map(|p| DVec2::new(p[axes.0], p[axes.1]))
            .collect();
        Some(Polygon {
            normal: n,
            distance: n.dot(points[0]),
            projected,
            axes,
            bounds: Aabb::from_points(points.iter().copied()),
        })
    }

    /// Bounds.
    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// Nearest hit in `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let nd = self.normal.dot(ray.dir);
        // Only an exactly parallel ray cannot meet the plane: a grazing one (slope below POV-Ray's
        // 1e-10) still does, and the range check rejects its far-away hits.
        if nd == 0.0 || !nd.is_finite() {
            return None;
        }
        let t = (self.distance - self.normal.dot(ray.origin)) / nd;
        if !(t > tmin && t < tmax) {
            return None;
        }
        let p = ray.at(t);
        let q = DVec2::new(p[self.axes.0], p[self.axes.1]);
        let pts = &self.projected;
        let mut inside = false;
        for i in 0..pts.len() {
            let a = pts[i];
            let b = pts[(i + 1) % pts.len()];
            if (a.y > q.y) != (b.y > q.y) {
                let x = a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if q.x < x {
                    inside = !inside;
                }
            }
        }
        if !inside {
            return None;
        }
        let (t, err) = error::planar_in(
            ray,
            t,
            (tmin, tmax),
            self.normal,
            self.distance,
            self.distance.abs(),
        );
        Some(ShapeHit::new(t, self.normal).with_error(err))
    }
}
