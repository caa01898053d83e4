//! Axis-aligned boxes (in object space).

use glam::DVec3;

use super::ShapeHit;
use super::error::{at_error, gamma, refine};
use crate::render::ray::Ray;

/// The unrefined entry and exit of a ray's line through a box, and their faces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxSpan {
    pub t0: f64,
    pub f0: u32,
    pub t1: f64,
    pub f1: u32,
}

/// A box with sorted corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxShape {
    pub min: DVec3,
    pub max: DVec3,
}

impl BoxShape {
    /// Nearest hit in `(tmin, tmax)`: the entry face, or the exit face when the entry is out of range.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let (t, face) = self.probe(ray, tmin, tmax)?;
        Some(self.finish(ray, t, face))
    }

    /// The `t` of [`BoxShape::intersect`]'s hit and its face (`2·axis`, plus 1 for the upper
    /// face), without normal and error bound.
    #[inline]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<(f64, u32)> {
        let span = self.span(ray)?;
        self.pick(ray, &span, tmin, tmax)
    }

    /// Where the ray's line enters and leaves the box, unrefined, with the faces (`None` when it
    /// misses): what [`BoxShape::probe`] computes before choosing a hit in its interval, so that
    /// CSG can walk both hits from one computation.
    #[inline]
    pub fn span(&self, ray: &Ray) -> Option<BoxSpan> {
        let mut t0 = f64::NEG_INFINITY;
        let mut t1 = f64::INFINITY;
        let (mut f0, mut f1) = (0u32, 0u32);
        let (o, dir, lo, hi) = (
            ray.origin.to_array(),
            ray.dir.to_array(),
            self.min.to_array(),
            self.max.to_array(),
        );
        for a in 0..3 {
            let d = dir[a];
            let o = o[a];
            if d == 0.0 {
                if o < lo[a] || o > hi[a] {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / d;
            // Entering through the lower face when moving up, leaving through the upper one.
            let (near, far, up) = if d > 0.0 {
                ((lo[a] - o) * inv, (hi[a] - o) * inv, 0)
            } else {
                ((hi[a] - o) * inv, (lo[a] - o) * inv, 1)
            };
            if near > t0 {
                t0 = near;
                f0 = 2 * a as u32 + up;
            }
            if far < t1 {
                t1 = far;
                f1 = 2 * a as u32 + 1 - up;
            }
        }
        if t0 > t1 {
            return None;
        }
        Some(BoxSpan { t0, f0, t1, f1 })
    }

    /// [`BoxShape::span`] with the reciprocal of the ray's direction given (`inv_dir`, as
    /// `ray.dir.recip()` computes it): the same bits, without a division per axis (`1 / d` is
    /// what `span` multiplies by), and a miss as the empty span `t0 = ∞`, `t1 = −∞`.
    #[inline(always)]
    pub fn span_or_empty(&self, ray: &Ray, inv_dir: DVec3) -> BoxSpan {
        const MISS: BoxSpan = BoxSpan {
            t0: f64::INFINITY,
            f0: 0,
            t1: f64::NEG_INFINITY,
            f1: 0,
        };
        let (o, d) = (ray.origin, ray.dir);
        if d.x == 0.0 || d.y == 0.0 || d.z == 0.0 {
            return self.span_inv_axial(ray).unwrap_or(MISS);
        }
        // Without zero components, `span`'s loop without its branches: each axis's near and
        // far plane by the direction's sign, the first axis of the largest near (smallest far)
        // `t` winning as the loop's strict comparisons let it.
        let lo = (self.min - o) * inv_dir;
        let hi = (self.max - o) * inv_dir;
        let up = [d.x < 0.0, d.y < 0.0, d.z < 0.0];
        let near = [
            if up[0] { hi.x } else { lo.x },
            if up[1] { hi.y } else { lo.y },
            if up[2] { hi.z } else { lo.z },
        ];
        let far = [
            if up[0] { lo.x } else { hi.x },
            if up[1] { lo.y } else { hi.y },
            if up[2] { lo.z } else { hi.z },
        ];
        let (mut t0, mut a0) = (near[0], 0);
        if near[1] > t0 {
            (t0, a0) = (near[1], 1);
        }
        if near[2] > t0 {
            (t0, a0) = (near[2], 2);
        }
        let (mut t1, mut a1) = (far[0], 0);
        if far[1] < t1 {
            (t1, a1) = (far[1], 1);
        }
        if far[2] < t1 {
            (t1, a1) = (far[2], 2);
        }
        // (`span` starts from ±∞: a NaN plane `t` never wins there.)
        if t0.is_nan() || t1.is_nan() {
            return self.span_inv_axial(ray).unwrap_or(MISS);
        }
        if t0 > t1 {
            return MISS;
        }
        BoxSpan {
            t0,
            f0: 2 * a0 + u32::from(up[a0 as usize]),
            t1,
            f1: 2 * a1 + 1 - u32::from(up[a1 as usize]),
        }
    }

    /// [`BoxShape::span_or_empty`] for directions with a zero component or a NaN plane `t`:
    /// `span` itself, kept out of line (its `1 / d` is the same bits as `inv_dir`'s component,
    /// so nothing changes but a division per axis on this rare path).
    #[inline(never)]
    fn span_inv_axial(&self, ray: &Ray) -> Option<BoxSpan> {
        self.span(ray)
    }

    /// The refined `t` of a hit at unrefined `t` on `face` (what [`BoxShape::pick`] returns
    /// for it): kept unrefined when refining takes it out of `(tmin, tmax)`.
    #[inline]
    pub fn refine_on_face(&self, ray: &Ray, t: f64, face: u32, tmin: f64, tmax: f64) -> f64 {
        let (axis, f) = self.face(face);
        let (o, d) = (ray.origin[axis], ray.dir[axis]);
        let tr = refine(t, |t| (o + d * t - f, d));
        if tr > tmin && tr < tmax { tr } else { t }
    }

    /// [`BoxShape::probe`]'s hit in `(tmin, tmax)` from the ray's [`BoxShape::span`].
    #[inline]
    pub fn pick(&self, ray: &Ray, span: &BoxSpan, tmin: f64, tmax: f64) -> Option<(f64, u32)> {
        // The hit lies on the plane of one face: refine `t` onto it.
        let on_face = |t: f64, face: u32| {
            let (axis, f) = self.face(face);
            let (o, d) = (ray.origin[axis], ray.dir[axis]);
            // `ray.at(t)[axis]`, one component of it.
            let tr = refine(t, |t| (o + d * t - f, d));
            // Never lose an accepted hit to a last-bit change.
            let t = if tr > tmin && tr < tmax { tr } else { t };
            (t, face)
        };
        if span.t0 > tmin && span.t0 < tmax {
            return Some(on_face(span.t0, span.f0));
        }
        if span.t1 > tmin && span.t1 < tmax {
            return Some(on_face(span.t1, span.f1));
        }
        None
    }

    /// Axis and plane coordinate of a face of [`BoxShape::probe`].
    #[inline]
    fn face(&self, face: u32) -> (usize, f64) {
        let axis = (face / 2) as usize;
        let f = if face & 1 == 0 {
            self.min[axis]
        } else {
            self.max[axis]
        };
        (axis, f)
    }

    /// The hit at a `t` and face found by [`BoxShape::probe`]: normal and error bound.
    #[inline]
    pub fn finish(&self, ray: &Ray, t: f64, face: u32) -> ShapeHit {
        let (axis, f) = self.face(face);
        let residual = (ray.at(t)[axis] - f).abs();
        let err = residual + gamma(2) * f.abs() + at_error(ray, t);
        let mut n = DVec3::ZERO;
        n[axis] = if face & 1 == 0 { -1.0 } else { 1.0 };
        ShapeHit::new(t, n).with_error(err)
    }

    /// Inside or on the surface (POV-Ray's box is closed).
    #[inline]
    pub fn inside(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}
