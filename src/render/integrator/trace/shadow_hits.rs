//! The surfaces along a shadow segment, nearest first, for the filtered-shadow walk.
//!
//! The walk asks for the nearest surface beyond `t0`, steps past it and asks again. In a scene
//! tested without the BVH (at most [`DIRECT_MAX`] bounded primitives) each primitive's answer
//! stays valid until the walk steps past it: a primitive whose next hit lies beyond the new `t0`
//! would give the same hit again, so only the primitive just stepped past (or any other the step
//! jumped over) is probed again. The surfaces met and their order are those of a nearest-hit query
//! per step (ties go to the first primitive in the same order), at a fraction of the probes.
//!
//! What we measured (callgrind, the Whitted scene at 240x180): a shadow ray through the glass
//! shell made five nearest-hit queries of four primitives each (1,019 instructions a query).

use glam::DVec3;
use smallvec::SmallVec;

use crate::render::csg::meets;
use crate::render::csg::{DIRECT_MAX, Hit, RayKind};
use crate::render::flat::{LeafCandidates, SphereLeaf};
use crate::render::ray::Ray;
use crate::render::scene::{Geometry, GroupMember};
use crate::render::shadow_casters::{PlainLeaf, ShadowCasters};
use crate::render::shapes::{Probe, Shape, ShapeHit};

/// The most primitives the walk keeps candidates for (beyond it, a query per step).
const CANDIDATES_MAX: usize = 6;

/// The primitives of one geometry entry.
enum Leaves<'g> {
    One(u32),
    Group(u32, &'g [GroupMember]),
}

impl Leaves<'_> {
    #[inline]
    fn len(&self) -> usize {
        match self {
            Leaves::One(_) => 1,
            Leaves::Group(_, m) => m.len(),
        }
    }

    /// Leaf `k`: its primitive, and its group and place there (a grouped leaf's conditions live
    /// in the group, so it is probed through it).
    #[inline]
    fn get(&self, k: usize) -> (u32, Option<(u32, u32)>) {
        match self {
            Leaves::One(p) => (*p, None),
            Leaves::Group(g, m) => (m[k].prim, Some((*g, k as u32))),
        }
    }
}

/// One primitive's next hit beyond the walk's position.
pub(super) struct Candidate<'g> {
    prim: u32,
    /// A grouped sphere leaf in render space, with its roots along the ray: probed again from
    /// them (a shadow ray through a glass shell probes each of its two spheres three times).
    leaf: Option<(&'g SphereLeaf, LeafCandidates)>,
    /// A plain sphere or plane, probed as prepared.
    plain: Option<&'g PlainLeaf>,
    /// Its group and its place there, for a leaf of a CSG group.
    member: Option<(u32, u32)>,
    /// Its nearest passing hit in `(from, tmax)` for the last `from` it was probed at; `None`
    /// once it has none.
    next: Option<Probe>,
    /// The full hit of a shape without a separate finish (see [`Probe::FULL`]).
    full: ShapeHit,
    /// The leaf's constant shadow filter, if it has one (see [`ShadowCasters::set_filters`]).
    filter: Option<DVec3>,
}

/// The surfaces shadow-casting primitives have along one shadow segment. Filled in place by
/// [`ShadowHits::start`] (returning it moved a kilobyte of candidates, 120 instructions a ray).
pub(super) struct ShadowHits<'g> {
    geo: &'g Geometry,
    /// Boxes around the leaves, when they were made for `geo`.
    casters: Option<&'g ShadowCasters>,
    /// Whether every primitive is a candidate (else a nearest-hit query through the BVH per step).
    direct: bool,
    candidates: SmallVec<[Candidate<'g>; 6]>,
}

impl<'g> ShadowHits<'g> {
    /// An empty walk over `geo`.
    #[inline]
    pub(super) fn new(geo: &'g Geometry, casters: &'g ShadowCasters) -> ShadowHits<'g> {
        // A CSG group stands for its leaves, which the walk probes one by one as primitives
        // (each keeps its render-space shape and conditions): worth it only while they are few.
        let casters = casters.applies_to(geo).then_some(casters);
        // The count is kept with the casters: summed here it cost 65 instructions a shadow ray.
        let direct = match casters {
            Some(c) => c.all_leaves <= CANDIDATES_MAX,
            None => {
                geo.bounded.len() <= DIRECT_MAX
                    && geo
                        .unbounded
                        .iter()
                        .chain(&geo.bounded)
                        .map(|&item| Self::leaves(geo, item).len())
                        .sum::<usize>()
                        <= CANDIDATES_MAX
            }
        };
        ShadowHits {
            geo,
            casters,
            direct,
            candidates: SmallVec::new(),
        }
    }

    /// The primitives an entry of [`Geometry::bounded`] or [`Geometry::unbounded`] stands for,
    /// in scene order: itself, or a group's leaves (a group takes its first leaf's place, so the
    /// order, and with it the tie-break, is that of the primitives).
    #[inline]
    fn leaves(geo: &Geometry, item: u32) -> Leaves<'_> {
        if item & Geometry::GROUP == 0 {
            Leaves::One(item)
        } else {
            let g = item & !Geometry::GROUP;
            Leaves::Group(g, &geo.groups[g as usize].members)
        }
    }

    /// One leaf's nearest passing hit in `(tmin, tmax)`.
    #[inline]
    fn probe(
        geo: &Geometry,
        prim: u32,
        member: Option<(u32, u32)>,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        full: &mut ShapeHit,
    ) -> Option<Probe> {
        match member {
            None => geo.prim_probe(prim, ray, tmin, tmax, full),
            Some((g, m)) => geo.group_member_probe(g, m, ray, tmin, tmax, full),
        }
    }

    /// The sphere leaf a grouped leaf is probed as, when its group is in render space (the
    /// shadow ray is then the leaf's ray).
    #[inline]
    fn sphere_leaf(geo: &Geometry, member: Option<(u32, u32)>) -> Option<&SphereLeaf> {
        let (g, m) = member?;
        let group = &geo.groups[g as usize];
        if group.placement.is_some() || crate::stats::enabled() {
            return None;
        }
        group.members[m as usize].sphere.as_ref()
    }

    /// Adds leaf `prim` (of `member`; `plain` its prepared probe) as a candidate if it has a
    /// hit in `(tmin, tmax)`; `false` when it is a sphere leaf whose line the ray misses.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn add(
        &mut self,
        prim: u32,
        member: Option<(u32, u32)>,
        plain: Option<&'g PlainLeaf>,
        filter: Option<DVec3>,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
    ) -> bool {
        let geo = self.geo;
        // The prepared probe is the plain primitive's (which counting bypasses).
        if let Some(pl) = plain.filter(|_| !crate::stats::enabled()) {
            if let Some(t) = pl.probe(ray, tmin, tmax) {
                self.candidates.push(Candidate {
                    prim,
                    leaf: None,
                    plain: Some(pl),
                    member,
                    next: Some(Probe::at(t)),
                    full: ShapeHit::default(),
                    filter,
                });
            }
            return true;
        }
        if let Some(leaf) = Self::sphere_leaf(geo, member) {
            // What `group_member_probe` finds, from roots kept for the later probes.
            let Some(mut c) = leaf.candidates(ray) else {
                return false;
            };
            if let Some(t) = leaf.probe_candidates(&mut c, ray, tmin, tmax) {
                self.candidates.push(Candidate {
                    prim,
                    leaf: Some((leaf, c)),
                    plain: None,
                    member,
                    next: Some(Probe::at(t)),
                    full: ShapeHit::default(),
                    filter,
                });
            }
            return true;
        }
        let mut full = ShapeHit::default();
        let next = Self::probe(geo, prim, member, ray, tmin, tmax, &mut full);
        if next.is_some() {
            self.candidates.push(Candidate {
                prim,
                leaf: None,
                plain: None,
                member,
                next,
                full,
                filter,
            });
        }
        true
    }

    /// Starts the walk along `ray` for hits in `(tmin, tmax)`; `false` when an opaque leaf (one
    /// whose constant filter is zero) has a hit there, which makes the walk's filter zero.
    ///
    /// The leaves after the opaque one need no probe. The walk would meet the opaque hit and
    /// return zero too, unless it stopped short of it (after [`super::MAX_SHADOW_SURFACES`] surfaces, or stepping over it within a
    /// rounding error of a coincident surface).
    pub(super) fn start(&mut self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        if !self.direct {
            return true;
        }
        let geo = self.geo;
        if let Some(casters) = self.casters {
            // The same leaves in the same order, without those whose box the segment misses
            // (they have no hit in it).
            // A leaf inside an earlier one (a glass shell's inner sphere) is skipped when the
            // segment missed that one's box or line (`missed`, one bit per leaf).
            let inv_dir = ray.dir.recip();
            let mut missed = 0u64;
            for (k, leaf) in casters.leaves.iter().enumerate() {
                if leaf.within.is_some_and(|j| missed & (1 << j) != 0) {
                    missed |= 1 << (k & 63);
                    continue;
                }
                if !meets(&leaf.bounds, ray, inv_dir, tmin, tmax) {
                    missed |= 1 << (k & 63);
                    continue;
                }
                let before = self.candidates.len();
                let (plain, filter) = (leaf.plain.as_ref(), leaf.filter);
                if !self.add(leaf.prim, leaf.member, plain, filter, ray, tmin, tmax) {
                    missed |= 1 << (k & 63);
                }
                if leaf.opaque && self.candidates.len() > before {
                    return false;
                }
            }
            return true;
        }
        for &item in geo.unbounded.iter().chain(&geo.bounded) {
            let leaves = Self::leaves(geo, item);
            for k in 0..leaves.len() {
                let (prim, member) = leaves.get(k);
                if geo.prims[prim as usize].flags.no_shadow {
                    continue;
                }
                self.add(prim, member, None, None, ray, tmin, tmax);
            }
        }
        true
    }

    /// The nearest surface in `(t0, tmax)`; `t0` never decreases from call to call.
    pub(super) fn next(&mut self, ray: &Ray, t0: f64, tmax: f64) -> Option<Hit> {
        let geo = self.geo;
        if !self.direct {
            return geo.closest(ray, t0, tmax, RayKind::Shadow);
        }
        let k = self.nearest(ray, t0, tmax)?;
        let c = &self.candidates[k];
        let probe = c.next?;
        Some(Hit {
            prim: c.prim,
            shape: geo.prim_finish(c.prim, ray, probe, &c.full),
        })
    }

    /// [`ShadowHits::next`] for a walk that needs no more of a leaf with a constant filter
    /// than where it crosses it: such a crossing comes as its `t`, its error bound and the
    /// filter, without the rest of the hit (a plain sphere's normal).
    pub(super) fn next_crossing(&mut self, ray: &Ray, t0: f64, tmax: f64) -> Option<Step> {
        let geo = self.geo;
        if !self.direct {
            return geo
                .closest(ray, t0, tmax, RayKind::Shadow)
                .map(Step::Surface);
        }
        let k = self.nearest(ray, t0, tmax)?;
        let c = &self.candidates[k];
        let probe = c.next?;
        let Some(filter) = c.filter else {
            let shape = geo.prim_finish(c.prim, ray, probe, &c.full);
            return Some(Step::Surface(Hit {
                prim: c.prim,
                shape,
            }));
        };
        let shape = &geo.prims[c.prim as usize].shape;
        // `prim_finish`'s error bound: a sphere's from `Sphere::finish`, others' from the hit.
        let error = match (&shape.placement, &shape.shape) {
            (None, Shape::Sphere(s)) if probe.part != Probe::FULL => s.error(ray, probe.t),
            _ => {
                return Some(crossing(
                    geo.prim_finish(c.prim, ray, probe, &c.full),
                    filter,
                ));
            }
        };
        Some(Step::Constant {
            t: probe.t,
            error,
            filter,
        })
    }

    /// The candidate with the nearest hit in `(t0, tmax)` (its `next` probed from `t0`).
    #[inline(always)]
    fn nearest(&mut self, ray: &Ray, t0: f64, tmax: f64) -> Option<usize> {
        let geo = self.geo;
        let mut best: Option<(usize, f64)> = None;
        for (k, c) in self.candidates.iter_mut().enumerate() {
            let Some(p) = c.next else { continue };
            let t = if p.t > t0 {
                p.t
            } else {
                // Stepped past: what a query from `t0` would find.
                c.next = match (&mut c.leaf, c.plain) {
                    (Some((leaf, lc)), _) => {
                        leaf.probe_candidates(lc, ray, t0, tmax).map(Probe::at)
                    }
                    (None, Some(pl)) => pl.probe(ray, t0, tmax).map(Probe::at),
                    (None, None) => Self::probe(geo, c.prim, c.member, ray, t0, tmax, &mut c.full),
                };
                match c.next {
                    Some(p) => p.t,
                    None => continue,
                }
            };
            if best.is_none_or(|(_, bt)| t < bt) {
                best = Some((k, t));
            }
        }
        best.map(|(k, _)| k)
    }
}

/// What the shadow walk meets next (see [`ShadowHits::next_crossing`]).
pub(super) enum Step {
    /// A surface whose texture gives the filter.
    Surface(Hit),
    /// A leaf with a constant filter, crossed at `t` (error bound `error`).
    Constant { t: f64, error: f64, filter: DVec3 },
}

/// The crossing of a finished hit on a leaf with a constant filter.
fn crossing(h: ShapeHit, filter: DVec3) -> Step {
    Step::Constant {
        t: h.t,
        error: h.error,
        filter,
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::ShadowHits;
    use crate::lower::LowerOptions;
    use crate::render::Scene;
    use crate::render::csg::{DIRECT_MAX, RayKind};
    use crate::render::ray::Ray;

    fn scene(src: &str) -> Scene {
        crate::render::tests::from_text(src, &LowerOptions::default())
    }

    /// The walk meets the same surfaces, in the same order and with the same hits, as a
    /// nearest-hit query per step: a glass shell (difference of spheres, hits rejected by CSG
    /// conditions), a sphere that casts no shadow, a transparent plane and coincident surfaces.
    #[test]
    fn same_surfaces_as_a_query_per_step() {
        walk_matches_queries(
            "camera { location <0, 1, -5> look_at 0 }
             plane { y, 0 pigment { rgbf <1, 1, 1, 0.5> } }
             plane { y, 0 pigment { rgbt <1, 0, 0, 0.5> } }
             difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <-0.7, 1, 0>
                          pigment { rgbf <1, 1, 1, 0.96> } interior { ior 1.5 } }
             sphere { <1.3, 1.35, 2.4>, 1.1 pigment { rgbt 0.5 } no_shadow }
             sphere { <1.3, 0.5, -1>, 0.5 pigment { rgbt 0.5 } }",
        );
    }

    /// The same for leaves of CSG groups, whose conditions live in the group: a lens (two
    /// spheres, tested in render space) and a rotated rounded box (tested in its own space).
    #[test]
    fn grouped_leaves_give_the_same_surfaces_as_a_query_per_step() {
        walk_matches_queries(
            "camera { location <0, 1, -5> look_at 0 }
             plane { y, 0 pigment { rgbf <1, 1, 1, 0.5> } }
             intersection { sphere { <0, 0, -1.2>, 1.5 } sphere { <0, 0, 1.2>, 1.5 }
                            pigment { rgbf <0.95, 1, 0.95, 0.95> } translate <1.1, 1, 0> }
             intersection { box { -0.6, 0.6 } sphere { 0, 0.8 }
                            pigment { rgbt 0.5 } rotate <20, 35, 10> translate <-1, 1, 0.5> }",
        );
    }

    /// With constant filters (an opaque sphere, a glass shell, a transparent sphere) the walk's
    /// crossings are the surfaces of a query per step, with their `t` and error bound, and a
    /// segment `start` calls blocked meets an opaque surface.
    #[test]
    fn constant_crossings_are_the_surfaces_of_a_query_per_step() {
        let scene = scene(
            "camera { location <0, 1, -5> look_at 0 }
             plane { y, 0 pigment { checker color rgb 1 color rgb 0 } }
             sphere { <1.3, 1.35, 2.4>, 1.1 pigment { color rgb 0.15 } }
             difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <-0.7, 1, 0>
                          pigment { rgbf <1, 1, 1, 0.96> } interior { ior 1.5 } }
             sphere { <1.3, 0.5, -1>, 0.5 pigment { rgbt 0.5 } }",
        );
        let geo = &scene.geometry;
        let casters = &scene.shadow_casters;
        assert!(casters.leaves.iter().any(|l| l.opaque), "an opaque leaf");
        assert!(
            casters.leaves.iter().any(|l| l.within.is_some()),
            "a nested leaf"
        );
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let (mut blocked, mut crossings) = (0, 0);
        for _ in 0..4000 {
            let origin = DVec3::new(next() * 3.0, next() * 1.5 + 1.0, next() * 3.0);
            let Some(dir) = DVec3::new(next(), next(), next()).try_normalize() else {
                continue;
            };
            let ray = Ray::new(origin, dir);
            let (tmin, tmax) = (1e-9, 20.0);
            let mut hits = ShadowHits::new(geo, casters);
            if !hits.start(&ray, tmin, tmax) {
                // Some surface of a query per step is an opaque leaf's.
                let mut t0 = tmin;
                let mut opaque = false;
                while let Some(h) = geo.closest(&ray, t0, tmax, RayKind::Shadow) {
                    opaque |= casters.leaves.iter().any(|l| l.opaque && l.prim == h.prim);
                    t0 = h.shape.t + 4.0 * h.shape.error;
                }
                assert!(opaque, "ray {ray:?}");
                blocked += 1;
                continue;
            }
            let mut t0 = tmin;
            for _ in 0..64 {
                let queried = geo.closest(&ray, t0, tmax, RayKind::Shadow);
                let (t, error) = match (hits.next_crossing(&ray, t0, tmax), queried) {
                    (None, None) => break,
                    (Some(super::Step::Surface(h)), Some(q)) => {
                        assert_eq!(h, q, "ray {ray:?}");
                        (h.shape.t, h.shape.error)
                    }
                    (Some(super::Step::Constant { t, error, .. }), Some(q)) => {
                        assert_eq!((t, error), (q.shape.t, q.shape.error), "ray {ray:?}");
                        crossings += 1;
                        (t, error)
                    }
                    (a, b) => panic!("ray {ray:?}: {} against {b:?}", a.is_some()),
                };
                t0 = t + 4.0 * error;
            }
        }
        assert!(
            blocked > 200 && crossings > 1000,
            "{blocked} blocked, {crossings} crossings"
        );
    }

    fn walk_matches_queries(src: &str) {
        let scene = scene(src);
        let geo = &scene.geometry;
        assert!(
            geo.bounded.len() <= DIRECT_MAX,
            "the scene is tested without the BVH"
        );
        assert!(
            ShadowHits::new(geo, &scene.shadow_casters).direct,
            "the walk keeps a candidate per primitive"
        );
        let mut surfaces = 0;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..4000 {
            let origin = DVec3::new(next() * 3.0, next() * 2.0 + 1.0, next() * 3.0);
            let Some(dir) = DVec3::new(next(), next(), next()).try_normalize() else {
                continue;
            };
            let ray = Ray::new(origin, dir);
            let (tmin, tmax) = (1e-9, 20.0);
            let mut hits = ShadowHits::new(geo, &scene.shadow_casters);
            hits.start(&ray, tmin, tmax);
            let mut t0 = tmin;
            for _ in 0..64 {
                let walked = hits.next(&ray, t0, tmax);
                let queried = geo.closest(&ray, t0, tmax, RayKind::Shadow);
                assert_eq!(walked, queried, "ray {ray:?} from {t0}");
                let Some(h) = walked else { break };
                surfaces += 1;
                t0 = h.shape.t + 4.0 * h.shape.error;
            }
        }
        assert!(surfaces > 2000, "the rays meet surfaces ({surfaces})");
    }
}
