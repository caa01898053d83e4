//! The filtered-shadow walk in one pass, for scenes whose shadow casters are spheres and planes
//! (see [`ConstantCasters`]).
//!
//! The general walk ([`super::shadow_hits`]) keeps a candidate struct per leaf (its probe, the
//! shape's full hit, the leaf's roots) and asks for the nearest surface again after each
//! crossing. Here a blocked segment is decided by one root test per opaque leaf, and the
//! crossings of the filtering spheres come from their roots computed once, in fixed arrays. The
//! walk is the general one step for step: each sphere's next hit is its probe from the walk's
//! position, kept until the walk steps past it (as the general walk keeps it), the nearest
//! wins with ties to the first leaf, the filter multiplies per crossing, and the walk steps
//! past a crossing by the sphere's error bound. So the filter has the same bits.
//!
//! What we measured (callgrind, the Whitted scene at 240x180, whole process): the shadow walk
//! took 113 M instructions of 416 M (about 1,209 a shadow ray) through the general walk.

use glam::DVec3;

use super::{MAX_SHADOW_SURFACES, OFFSET_ERRORS};
use crate::render::ray::Ray;
use crate::render::shadow_casters::{CONSTANT_MAX, ConstantCasters, FilteredSphere};
use crate::render::shapes::SphereRoots;

/// The probe of a filtering sphere with roots `r` from `t0`: the first root in `(t0, tmax)`,
/// refined if the Newton step stays there (what [`crate::render::flat::SphereLeaf`]'s and the
/// plain sphere's probes find for a leaf whose conditions always hold).
#[inline(always)]
fn probe(f: &FilteredSphere, r: &SphereRoots, ray: &Ray, t0: f64, tmax: f64) -> Option<f64> {
    let t = r.first_in(t0, tmax)?;
    let tr = f.probe.newton(ray, t);
    Some(if tr > t0 && tr < tmax { tr } else { t })
}

impl ConstantCasters {
    /// The filter of the shadow segment `(tmin, tmax)` along `ray`, or `None` when a leaf
    /// without a constant filter has a hit there (the general walk decides it then).
    #[inline]
    pub(super) fn segment_filter(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<DVec3> {
        let a = ray.dir.length_squared();
        // The general walk's start: an opaque leaf with a hit makes the filter zero, whatever
        // else the segment crosses.
        if self.opaque.iter().any(|l| l.has_hit(ray, a, tmin, tmax)) {
            return Some(DVec3::ZERO);
        }
        if self.other.iter().any(|l| l.has_hit(ray, a, tmin, tmax)) {
            return None;
        }
        let spheres = &self.filtered[..self.filtered.len().min(CONSTANT_MAX)];
        let none = SphereRoots {
            first: f64::NAN,
            second: f64::NAN,
        };
        let mut roots = [none; CONSTANT_MAX];
        let mut next = [0.0f64; CONSTANT_MAX];
        // Bit k: sphere k's line meets the ray; `live`: it still has a hit ahead.
        let (mut met, mut live) = (0u32, 0u32);
        for (k, f) in spheres.iter().enumerate() {
            if f.within.is_some_and(|j| met & (1 << j) == 0) {
                continue;
            }
            let Some(r) = f.probe.roots(ray, a) else {
                continue;
            };
            met |= 1 << k;
            roots[k] = r;
            if let Some(t) = probe(f, &r, ray, tmin, tmax) {
                next[k] = t;
                live |= 1 << k;
            }
        }
        let mut filter = DVec3::ONE;
        let mut t0 = tmin;
        for _ in 0..MAX_SHADOW_SURFACES {
            if live == 0 {
                break;
            }
            let mut best: Option<(usize, f64)> = None;
            for (k, f) in spheres.iter().enumerate() {
                if live & (1 << k) == 0 {
                    continue;
                }
                let t = if next[k] > t0 {
                    next[k]
                } else {
                    // Stepped past: probed again from the walk's position.
                    match probe(f, &roots[k], ray, t0, tmax) {
                        Some(t) => {
                            next[k] = t;
                            t
                        }
                        None => {
                            live &= !(1 << k);
                            continue;
                        }
                    }
                };
                if best.is_none_or(|(_, bt)| t < bt) {
                    best = Some((k, t));
                }
            }
            let Some((k, t)) = best else { break };
            let f = &spheres[k];
            filter *= f.filter;
            if filter == DVec3::ZERO || filter.abs().max_element() < 1e-12 {
                return Some(DVec3::ZERO);
            }
            t0 = t + OFFSET_ERRORS * f.sphere.error(ray, t);
        }
        Some(filter)
    }
}
