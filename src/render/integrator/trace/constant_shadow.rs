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

use super::{MAX_SHADOW_SURFACES, OFFSET_ERRORS, shadow_absorbed};
use crate::render::ray::Ray;
use crate::render::shadow_casters::{CONSTANT_MAX, ConstantCasters, ConstantLeaf, FilteredSphere};
use crate::render::shapes::SphereRoots;

/// No roots: the entries of spheres whose line misses the ray.
const NO_ROOTS: SphereRoots = SphereRoots {
    first: f64::NAN,
    second: f64::NAN,
};

/// The walk's state: each filtering sphere's roots, their Newton steps and the error bounds
/// there, and the hit each sphere has ahead (`next`, where bit `k` of `live` is set) with the
/// error bound there (NaN: not known).
///
/// A probe is the first root in `(t0, tmax)`, refined if the Newton step stays there (what
/// [`crate::render::flat::SphereLeaf`]'s and the plain sphere's probes find for a leaf whose
/// conditions always hold): the step from a root does not depend on `t0`, so every root's step
/// and the error bound at it are computed once, in lanes ([`ConstantCasters::pairs`]), before
/// the walk. What we measured (callgrind, the Whitted scene at 240x180, whole process): 274.9
/// M instructions with a scalar step per probe after the first and a scalar bound per
/// crossing, 273.6 M with the lanes' (the one-pass filter, inclusive, from 48.4 to 47.2 M over
/// 94,152 segments, 46,559 of them walked).
struct Walk {
    roots: [SphereRoots; CONSTANT_MAX],
    steps: [[f64; 2]; CONSTANT_MAX],
    errors: [[f64; 2]; CONSTANT_MAX],
    next: [f64; CONSTANT_MAX],
    next_error: [f64; CONSTANT_MAX],
    live: u32,
}

impl Walk {
    /// The walk with no sphere met.
    fn new() -> Walk {
        Walk {
            roots: [NO_ROOTS; CONSTANT_MAX],
            steps: [[f64::NAN; 2]; CONSTANT_MAX],
            errors: [[f64::NAN; 2]; CONSTANT_MAX],
            next: [0.0; CONSTANT_MAX],
            next_error: [f64::NAN; CONSTANT_MAX],
            live: 0,
        }
    }

    /// The probe of sphere `k` from `t0`, with the error bound there when it is known.
    #[inline(always)]
    fn probe(&self, k: usize, t0: f64, tmax: f64) -> Option<(f64, f64)> {
        let r = &self.roots[k];
        // `SphereRoots::first_in`, knowing which root it took.
        let (t, j) = if r.first > t0 && r.first < tmax {
            (r.first, 0)
        } else if r.second > t0 && r.second < tmax {
            (r.second, 1)
        } else {
            return None;
        };
        let tr = self.steps[k][j];
        Some(if tr > t0 && tr < tmax {
            (tr, self.errors[k][j])
        } else {
            (t, f64::NAN)
        })
    }
}

impl ConstantCasters {
    /// The filter of the shadow segment `(tmin, tmax)` along `ray`, or `None` when a leaf
    /// without a constant filter has a hit there (the general walk decides it then).
    #[inline]
    pub(super) fn segment_filter(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<DVec3> {
        let a = ray.dir.length_squared();
        let Some(quad) = &self.quad else {
            return self.segment_filter_scalar(ray, a, tmin, tmax);
        };
        // Every sphere's roots at once (the same bits), with which lanes have a root on the
        // segment.
        let q = quad.roots(ray, a, tmin, tmax);
        // The general walk's start: an opaque leaf with a hit makes the filter zero, whatever
        // else the segment crosses. The opaque spheres are the first lanes.
        let lane = usize::from(self.opaque_spheres);
        if q.inside & ((1 << lane) - 1) != 0 {
            return Some(DVec3::ZERO);
        }
        if self
            .opaque
            .iter()
            .any(|l| matches!(l, ConstantLeaf::Plane { .. }) && l.has_hit(ray, a, tmin, tmax))
        {
            return Some(DVec3::ZERO);
        }
        if self.other.iter().any(|l| l.has_hit(ray, a, tmin, tmax)) {
            return None;
        }
        // No filtering sphere has a root on the segment: the walk would find no crossing (its
        // first probes are `first_in` on the segment).
        if q.inside >> lane == 0 {
            return Some(DVec3::ONE);
        }
        let spheres = &self.filtered[..self.filtered.len().min(CONSTANT_MAX)];
        let mut w = Walk::new();
        // Bit k: sphere k's line meets the ray.
        let mut met = 0u32;
        for (k, f) in spheres.iter().enumerate() {
            let j = lane + k;
            if f.within.is_some_and(|i| met & (1 << i) == 0) || q.met & (1 << j) == 0 {
                continue;
            }
            met |= 1 << k;
            w.roots[k] = SphereRoots {
                first: q.lo[j],
                second: q.hi[j],
            };
        }
        Some(self.walk(spheres, w, met, ray, tmin, tmax))
    }

    /// [`ConstantCasters::segment_filter`] without lanes (`a`: `ray.dir.length_squared()`).
    fn segment_filter_scalar(&self, ray: &Ray, a: f64, tmin: f64, tmax: f64) -> Option<DVec3> {
        if self.opaque.iter().any(|l| l.has_hit(ray, a, tmin, tmax)) {
            return Some(DVec3::ZERO);
        }
        if self.other.iter().any(|l| l.has_hit(ray, a, tmin, tmax)) {
            return None;
        }
        let spheres = &self.filtered[..self.filtered.len().min(CONSTANT_MAX)];
        let mut w = Walk::new();
        let mut met = 0u32;
        for (k, f) in spheres.iter().enumerate() {
            if f.within.is_some_and(|j| met & (1 << j) == 0) {
                continue;
            }
            let Some(r) = f.probe.roots(ray, a) else {
                continue;
            };
            met |= 1 << k;
            w.roots[k] = r;
        }
        if met == 0 {
            return Some(DVec3::ONE);
        }
        Some(self.walk(spheres, w, met, ray, tmin, tmax))
    }

    /// The walk over the crossings of the filtering spheres whose lines meet the ray (bit `k`
    /// of `met`; their roots are in `w`): each sphere's next hit is its probe from the walk's
    /// position, kept until the walk steps past it (as the general walk keeps it); the nearest
    /// wins (ties to the first sphere), the filter multiplies by its sphere's, and the walk
    /// steps past it by the sphere's error bound there.
    #[inline(always)]
    fn walk(
        &self,
        spheres: &[FilteredSphere],
        mut w: Walk,
        met: u32,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
    ) -> DVec3 {
        // Both roots' Newton steps and the error bounds at them, two spheres a pass.
        for (j, pair) in self.pairs.iter().enumerate().take(CONSTANT_MAX / 2) {
            let k = 2 * j;
            if met & (3 << k) == 0 {
                continue;
            }
            let (a, b) = (w.roots[k], w.roots[k + 1]);
            let steps = pair
                .probes
                .newton(ray, &[a.first, a.second, b.first, b.second]);
            let errors = pair.spheres.errors(ray, &steps);
            w.steps[k] = [steps[0], steps[1]];
            w.steps[k + 1] = [steps[2], steps[3]];
            w.errors[k] = [errors[0], errors[1]];
            w.errors[k + 1] = [errors[2], errors[3]];
        }
        // The first probes, from the segment's start.
        let mut todo = met;
        while todo != 0 {
            let k = todo.trailing_zeros() as usize;
            todo &= todo - 1;
            if let Some((t, e)) = w.probe(k, tmin, tmax) {
                w.next[k] = t;
                w.next_error[k] = e;
                w.live |= 1 << k;
            }
        }
        let mut filter = DVec3::ONE;
        let mut t0 = tmin;
        for _ in 0..MAX_SHADOW_SURFACES {
            if w.live == 0 {
                break;
            }
            let mut best: Option<(usize, f64)> = None;
            // The live spheres in order (lowest bit first), without visiting the others.
            let mut todo = w.live;
            while todo != 0 {
                let k = todo.trailing_zeros() as usize;
                todo &= todo - 1;
                let t = if w.next[k] > t0 {
                    w.next[k]
                } else {
                    // Stepped past: probed again from the walk's position.
                    match w.probe(k, t0, tmax) {
                        Some((t, e)) => {
                            w.next[k] = t;
                            w.next_error[k] = e;
                            t
                        }
                        None => {
                            w.live &= !(1 << k);
                            continue;
                        }
                    }
                };
                if best.is_none_or(|(_, bt)| t < bt) {
                    best = Some((k, t));
                }
            }
            let Some((k, t)) = best else { break };
            let Some(f) = spheres.get(k) else { break };
            filter *= f.filter;
            if shadow_absorbed(filter) {
                return DVec3::ZERO;
            }
            // An unrefined probe's bound (rare) is computed here; a NaN bound is NaN again.
            let e = w.next_error[k];
            let e = if e.is_nan() {
                f.sphere.error(ray, t)
            } else {
                e
            };
            t0 = t + OFFSET_ERRORS * e;
        }
        filter
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::super::shadow_hits::{ShadowHits, Step};
    use super::super::{MAX_SHADOW_SURFACES, OFFSET_ERRORS, shadow_absorbed};
    use crate::lower::LowerOptions;
    use crate::render::ray::Ray;
    use crate::render::tests::Gen;
    use crate::render::{RenderOptions, Scene, render};

    /// Spheres and planes of every kind the one-pass walk takes: an opaque sphere, a glass
    /// shell, a transparent sphere, a shell with another filter nested in it, a textured plane
    /// and a textured transparent sphere (both sent to the general walk when crossed).
    const SCENE: &str = "#version 3.7;
        global_settings { assumed_gamma 1 max_trace_level 10 }
        camera { location <0, 1.7, -6.5> look_at <0.3, 1, 0> }
        light_source { <-8, 12, -10> color rgb 1 }
        light_source { <1, 6, 3> color rgb 0.5 }
        plane { y, 0 pigment { checker color rgb <1, 0.2, 0.1> color rgbf <1, 1, 0, 0.5> } }
        sphere { <1.3, 1.35, 2.4>, 1.1 pigment { color rgb 0.15 } finish { reflection 0.5 } }
        difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <-0.7, 1, 0>
                     pigment { color rgbf <1, 1, 1, 0.96> } interior { ior 1.5 } }
        sphere { <0.6, 0.5, -1.2>, 0.45 pigment { color rgbt <0.2, 0.9, 0.3, 0.6> } }
        sphere { <-2, 2.2, 1>, 0.5 pigment { checker color rgbf <1, 0, 0, 0.5> color rgb 1 } }";

    fn scene() -> Scene {
        crate::render::tests::from_text(SCENE, &LowerOptions::default())
    }

    /// The general walk's filter with constant crossings only (`None` where it meets a surface
    /// whose texture gives the filter): the loop of `Tracer::shadow_filter_uncounted`.
    fn general(scene: &Scene, ray: &Ray, tmin: f64, tmax: f64) -> Option<DVec3> {
        let mut hits = ShadowHits::new(&scene.geometry, &scene.shadow_casters);
        if !hits.start(ray, tmin, tmax) {
            return Some(DVec3::ZERO);
        }
        let (mut filter, mut t0) = (DVec3::ONE, tmin);
        for _ in 0..MAX_SHADOW_SURFACES {
            match hits.next_crossing(ray, t0, tmax) {
                None => break,
                Some(Step::Surface(_)) => return None,
                Some(Step::Constant {
                    t,
                    error,
                    filter: k,
                }) => {
                    filter *= k;
                    if shadow_absorbed(filter) {
                        return Some(DVec3::ZERO);
                    }
                    t0 = t + OFFSET_ERRORS * error;
                }
            }
        }
        Some(filter)
    }

    /// On random segments (from inside and around the objects, many through the shell and
    /// from points on its surfaces, as shadow rays start there) the one-pass filter has the
    /// general walk's bits, and it hands over only segments that cross a textured leaf.
    #[test]
    fn one_pass_filter_is_the_general_walk() {
        let scene = scene();
        let casters = scene
            .shadow_casters
            .constant_for(&scene.geometry)
            .expect("every caster is a sphere or plane");
        assert_eq!(
            (
                casters.opaque.len(),
                casters.filtered.len(),
                casters.other.len()
            ),
            (1, 3, 2)
        );
        assert!(casters.quad.is_some(), "the spheres fit in the lanes");
        let mut lanes_off = casters.clone();
        lanes_off.quad = None;
        let mut g = Gen(0x5AD0);
        let (mut blocked, mut filtered, mut handed) = (0, 0, 0);
        for i in 0..40_000 {
            let centre = DVec3::new(-0.7, 1.0, 0.0);
            let origin = match i % 3 {
                // On the shell's surfaces, up to rounding.
                0 => centre + g.unit() * if i % 2 == 0 { 0.9 } else { 0.84 },
                1 => centre + g.point(1.2),
                _ => g.point(4.0) + DVec3::Y * 2.0,
            };
            let target = match i % 4 {
                0 => DVec3::new(-8.0, 12.0, -10.0),
                1 => centre + g.point(0.9),
                _ => g.point(6.0) + DVec3::Y * 3.0,
            };
            let Some(dir) = (target - origin).try_normalize() else {
                continue;
            };
            let ray = Ray::new(origin, dir);
            let tmin = [0.0, 1e-12, 1e-9, 1e-6][i % 4];
            let tmax = (target - origin).length() * [1.0, 0.5, 1.0 - 1e-9][i % 3];
            let got = casters.segment_filter(&ray, tmin, tmax);
            let want = general(&scene, &ray, tmin, tmax);
            let scalar = lanes_off.segment_filter(&ray, tmin, tmax);
            assert_eq!(
                scalar.map(|f| f.to_array().map(f64::to_bits)),
                got.map(|f| f.to_array().map(f64::to_bits)),
                "case {i}: the lanes and the scalar roots"
            );
            match got {
                Some(f) => {
                    assert_eq!(
                        want.map(|w| w.to_array().map(f64::to_bits)),
                        Some(f.to_array().map(f64::to_bits)),
                        "case {i}: {ray:?} ({tmin}, {tmax})"
                    );
                    if f == DVec3::ZERO {
                        blocked += 1;
                    } else if f != DVec3::ONE {
                        filtered += 1;
                    }
                }
                None => {
                    let textured = casters
                        .other
                        .iter()
                        .any(|l| l.has_hit(&ray, ray.dir.length_squared(), tmin, tmax));
                    assert!(textured, "case {i}: handed over without a textured hit");
                    handed += 1;
                }
            }
        }
        assert!(
            blocked > 800 && filtered > 5000 && handed > 500,
            "{blocked} blocked, {filtered} filtered, {handed} handed over"
        );
    }

    /// A render with the one-pass walk is the render without it, bit for bit.
    #[test]
    fn renders_as_without_the_one_pass_walk() {
        let fast = scene();
        assert!(fast.shadow_casters.constant.is_some());
        let mut plain = fast.clone();
        plain.shadow_casters.constant = None;
        let options = RenderOptions::new(64, 48);
        let (a, b) = (render(&fast, &options), render(&plain, &options));
        assert!(a.pixels == b.pixels, "the images differ");
    }
}
