//! Rays and axis-aligned bounding boxes in render space.

use glam::DVec3;

/// A ray `origin + t·dir`. Directions of camera, reflected and refracted rays are unit vectors, so
/// `t` is a world distance; rays mapped into object space keep the same `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    pub origin: DVec3,
    pub dir: DVec3,
}

impl Ray {
    /// A ray.
    pub fn new(origin: DVec3, dir: DVec3) -> Ray {
        Ray { origin, dir }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// An axis-aligned box in f64.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    /// The empty box (union identity).
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::splat(f64::INFINITY),
        max: DVec3::splat(f64::NEG_INFINITY),
    };

    /// From two corners in any order.
    pub fn new(a: DVec3, b: DVec3) -> Aabb {
        Aabb {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// The smallest box around `points`.
    pub fn from_points(points: impl IntoIterator<Item = DVec3>) -> Aabb {
        points.into_iter().fold(Aabb::EMPTY, |b, p| b.with_point(p))
    }

    /// This box grown to contain `p`.
    pub fn with_point(self, p: DVec3) -> Aabb {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    /// The union of two boxes.
    pub fn union(self, o: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(o.min),
            max: self.max.max(o.max),
        }
    }

    /// The intersection of two boxes (may be empty).
    pub fn intersection(self, o: Aabb) -> Aabb {
        Aabb {
            min: self.min.max(o.min),
            max: self.max.min(o.max),
        }
    }

    /// Whether the box contains no point.
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    /// Whether all coordinates are finite.
    pub fn is_finite(&self) -> bool {
        self.min.is_finite() && self.max.is_finite()
    }

    /// The centre.
    pub fn center(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    /// Surface area (0 for an empty box).
    pub fn area(&self) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        let d = self.max - self.min;
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }

    /// The box of the eight transformed corners.
    pub fn transformed(&self, m: &glam::DAffine3) -> Aabb {
        let mut b = Aabb::EMPTY;
        for i in 0..8 {
            let p = DVec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            );
            b = b.with_point(m.transform_point3(p));
        }
        b
    }

    /// Slab test: the parameter interval `[t0, t1]` of the ray inside the box, clipped to `[tmin, tmax]`.
    pub fn hit_interval(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<(f64, f64)> {
        let inv = ray.dir.recip();
        let mut t0 = tmin;
        let mut t1 = tmax;
        for a in 0..3 {
            let (o, i) = (ray.origin[a], inv[a]);
            let mut near = (self.min[a] - o) * i;
            let mut far = (self.max[a] - o) * i;
            if near > far {
                std::mem::swap(&mut near, &mut far);
            }
            // NaN (0·inf on a slab boundary) must not narrow the interval.
            if near > t0 {
                t0 = near;
            }
            if far < t1 {
                t1 = far;
            }
            if t0 > t1 {
                return None;
            }
        }
        Some((t0, t1))
    }
}
