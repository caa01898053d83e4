//! Geometry queries: nearest accepted hit (CSG and clip conditions), inside tests, ray containers.

use glam::DVec3;

use super::ray::Ray;
use super::scene::{Geometry, Primitive, Solid};
use super::shapes::ShapeHit;

/// Which surfaces a ray can see.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayKind {
    /// Camera rays and their transmitted continuations (`no_image` objects are skipped).
    Primary,
    /// Reflected rays and everything below them (`no_reflection` objects are skipped).
    Reflection,
    /// Rays that see every surface (inside queries, tests).
    Any,
    /// Shadow rays (`no_shadow` objects are skipped).
    Shadow,
}

/// A hit on a primitive, normals in render space (already flipped for `inverse`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    pub prim: u32,
    pub shape: ShapeHit,
}

/// How many rejected hits a constrained leaf may skip before giving up (guards endless loops on
/// degenerate geometry).
const MAX_SKIPS: usize = 64;

impl Geometry {
    fn visible(p: &Primitive, kind: RayKind) -> bool {
        match kind {
            RayKind::Primary => !p.flags.no_image,
            RayKind::Reflection => !p.flags.no_reflection,
            RayKind::Any => true,
            RayKind::Shadow => !p.flags.no_shadow,
        }
    }

    /// The nearest hit of primitive `i` with `tmin < t < tmax` that passes its conditions.
    #[inline]
    pub fn prim_hit(&self, i: u32, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let p = &self.prims[i as usize];
        if let Some(c) = p.cull_box
            && self.cull_boxes[c as usize]
                .hit_interval(ray, 0.0, tmax)
                .is_none()
        {
            return None;
        }
        if let Some(b) = p.bound
            && !self.ray_meets(b, ray)
        {
            return None;
        }
        let counting = crate::stats::enabled();
        let kind = if counting {
            crate::stats::test(&p.shape.shape)
        } else {
            0
        };
        let mut t0 = tmin;
        for _ in 0..MAX_SKIPS {
            let mut h = p.shape.intersect(ray, t0, tmax)?;
            if p.constraint.is_none_or(|c| self.satisfies(c, ray.at(h.t))) {
                if p.flags.inverted {
                    h.normal = -h.normal;
                    h.shading = h.shading.map(|n| -n);
                }
                if counting {
                    crate::stats::hit(kind);
                }
                return Some(h);
            }
            if h.t.partial_cmp(&t0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            t0 = h.t;
        }
        None
    }

    /// Whether primitive `i` has a hit in `(tmin, tmax)` that passes its conditions: the same
    /// answer as `prim_hit(..).is_some()`, cheaper for a plain primitive (no CSG condition, bound
    /// or cull box), whose shape need not compute the hit itself.
    #[inline]
    pub fn prim_occludes(&self, i: u32, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let p = &self.prims[i as usize];
        if p.constraint.is_some() || p.bound.is_some() || p.cull_box.is_some() {
            return self.prim_hit(i, ray, tmin, tmax).is_some();
        }
        let hit = p.shape.occludes(ray, tmin, tmax);
        if crate::stats::enabled() {
            let kind = crate::stats::test(&p.shape.shape);
            if hit {
                crate::stats::hit(kind);
            }
        }
        hit
    }

    /// The nearest hit of any primitive visible to `kind` in `(tmin, tmax)`.
    pub fn closest(&self, ray: &Ray, tmin: f64, tmax: f64, kind: RayKind) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let mut limit = tmax;
        for &i in &self.unbounded {
            if Self::visible(&self.prims[i as usize], kind)
                && let Some(h) = self.prim_hit(i, ray, tmin, limit)
            {
                limit = h.t;
                best = Some(Hit { prim: i, shape: h });
            }
        }
        let accel_ray = crate::accel::Ray::new(ray.origin, ray.dir);
        self.bvh
            .closest(&accel_ray, tmin.max(0.0), limit, |item, limit| {
                let i = self.bounded[item as usize];
                if !Self::visible(&self.prims[i as usize], kind) {
                    return None;
                }
                let h = self.prim_hit(i, ray, tmin, limit)?;
                best = Some(Hit { prim: i, shape: h });
                Some(h.t)
            });
        best
    }

    /// Whether any shadow-casting primitive is hit in `(tmin, tmax)`.
    pub fn any_shadow_hit(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        for &i in &self.unbounded {
            if !self.prims[i as usize].flags.no_shadow && self.prim_occludes(i, ray, tmin, tmax) {
                return true;
            }
        }
        let accel_ray = crate::accel::Ray::new(ray.origin, ray.dir);
        self.bvh
            .any(&accel_ray, tmin.max(0.0), tmax, |item, limit| {
                let i = self.bounded[item as usize];
                !self.prims[i as usize].flags.no_shadow && self.prim_occludes(i, ray, tmin, limit)
            })
    }

    /// Whether all conditions of constraint `c` hold at `p`.
    pub fn satisfies(&self, c: u32, p: DVec3) -> bool {
        self.constraints[c as usize]
            .iter()
            .all(|&(s, want)| self.inside(s, p) == want)
    }

    /// Whether `p` is inside solid `s`.
    pub fn inside(&self, s: u32, p: DVec3) -> bool {
        match &self.solids[s as usize] {
            Solid::Shape { shape, inverted } => shape.inside(p) != *inverted,
            Solid::All(v) => v.iter().all(|&c| self.inside(c, p)),
            Solid::Any(v) => v.iter().any(|&c| self.inside(c, p)),
        }
    }

    /// Whether the ray meets the surface of solid `s` ahead of its origin, or starts inside it
    /// (POV-Ray's `bounded_by` test).
    pub fn ray_meets(&self, s: u32, ray: &Ray) -> bool {
        self.inside(s, ray.origin) || self.surface_ahead(s, ray)
    }

    fn surface_ahead(&self, s: u32, ray: &Ray) -> bool {
        match &self.solids[s as usize] {
            Solid::Shape { shape, .. } => shape.intersect(ray, 0.0, f64::INFINITY).is_some(),
            Solid::All(v) | Solid::Any(v) => v.iter().any(|&c| self.surface_ahead(c, ray)),
        }
    }

    /// The interiors that contain `p` (the container of a ray starting there), in scene order.
    pub fn containing_interiors(&self, p: DVec3) -> Vec<u32> {
        let mut v = Vec::new();
        for &(s, interior) in &self.containers {
            if self.inside(s, p) && !v.contains(&interior) {
                v.push(interior);
            }
        }
        v
    }
}
