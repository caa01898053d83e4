//! Geometry queries: nearest accepted hit (CSG and clip conditions), inside tests, ray containers.

use glam::DVec3;

use super::ray::{Aabb, Ray};
use super::scene::{CsgGroup, Geometry, GroupMember, Primitive, Solid};
use super::shapes::{PlacedShape, Probe, Shape, ShapeHit};

pub mod ball;
pub mod cylinders;
pub mod intervals;

pub use intervals::IntervalPlan;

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
pub(super) const MAX_SKIPS: usize = 64;

/// Up to this many bounded primitives are tested one after the other, without the BVH.
///
/// What we measured (callgrind, the Whitted scene: three spheres and a plane): a BVH walk cost
/// about 300 instructions per query before the first primitive test (ray set-up for the f32 slab
/// test, the node test, the leaf), more than testing each sphere, whose miss test is about 65.
pub const DIRECT_MAX: usize = 4;

/// The top-level BVH's leaf size for scenes whose bounded entries are mostly CSG groups: one, so
/// that the BVH's own box test culls each group before its (costlier) group-space test.
///
/// What we measured (callgrind, the csg bench scene at 240x180, one thread, 45 groups): leaves of
/// 4 / 2 / 1 ran 494.2 / 463.5 / 438.8 M instructions for the whole process, the same image; with
/// leaves of 4 the group box rejected 80% of the visits (246k visits, 85k with leaves of 1).
pub fn leaf_size(geo: &Geometry) -> Option<usize> {
    let groups = geo
        .bounded
        .iter()
        .filter(|&&e| e & Geometry::GROUP != 0)
        .count();
    (groups > 0 && groups * 2 >= geo.bounded.len()).then_some(1)
}

/// The nearest probe so far of a closest-hit query, and the full hit of shapes that have no
/// separate finish.
pub(super) struct Nearest {
    pub(super) limit: f64,
    pub(super) best: Option<(u32, Probe)>,
    best_full: ShapeHit,
    scratch: ShapeHit,
    /// The last primitive a placed group's plan made the nearest, with the ray in that
    /// group's space, for its finish (see [`Geometry::finish_in_group`]). It may be stale,
    /// which does not matter: the group-space ray is the same for any hit of that primitive.
    group_ray: Option<(u32, Ray)>,
}

impl Nearest {
    /// No probe yet, hits wanted below `limit`.
    #[inline(always)]
    pub(super) fn new(limit: f64) -> Nearest {
        Nearest {
            limit,
            best: None,
            best_full: ShapeHit::default(),
            scratch: ShapeHit::default(),
            group_ray: None,
        }
    }

    /// Starts a new query below `limit`, keeping the hit records' memory (they are written
    /// before they are read).
    #[inline(always)]
    pub(super) fn reset(&mut self, limit: f64) {
        self.limit = limit;
        self.best = None;
        self.group_ray = None;
    }

    /// Probes primitive `i` below the current limit; whether it is the new nearest.
    #[inline(always)]
    pub(super) fn offer(
        &mut self,
        geo: &Geometry,
        i: u32,
        ray: &Ray,
        tmin: f64,
        kind: RayKind,
    ) -> bool {
        if !Geometry::visible(&geo.prims[i as usize], kind) {
            return false;
        }
        let Some(h) = geo.prim_probe(i, ray, tmin, self.limit, &mut self.scratch) else {
            return false;
        };
        self.limit = h.t;
        self.best = Some((i, h));
        if h.part == Probe::FULL {
            std::mem::swap(&mut self.best_full, &mut self.scratch);
        }
        true
    }

    /// Takes `h`, the full hit of primitive `prim` that a query of its own found below the
    /// limit (a mesh's packet of camera rays), as [`Nearest::offer`] takes a probe that wrote
    /// its full hit.
    #[inline(always)]
    pub(super) fn take_full(&mut self, prim: u32, h: ShapeHit) {
        self.limit = h.t;
        self.best = Some((
            prim,
            Probe {
                t: h.t,
                part: Probe::FULL,
            },
        ));
        self.best_full = h;
    }

    /// The query's answer for `ray`: the nearest probe finished into its hit (from the
    /// group-space ray kept for it where a placed group's plan found it).
    #[inline(always)]
    pub(super) fn finish(&self, geo: &Geometry, ray: &Ray) -> Option<Hit> {
        let (prim, probe) = self.best?;
        let shape = match &self.group_ray {
            Some((p, group_ray)) if *p == prim => {
                geo.finish_in_group(prim, ray, group_ray, probe, &self.best_full)
            }
            _ => geo.prim_finish(prim, ray, probe, &self.best_full),
        };
        Some(Hit { prim, shape })
    }

    /// [`Nearest::offer`] for an entry of [`Geometry::bounded`] or [`Geometry::unbounded`].
    #[inline(always)]
    pub(super) fn offer_item(
        &mut self,
        geo: &Geometry,
        item: u32,
        ray: &Ray,
        tmin: f64,
        kind: RayKind,
    ) -> bool {
        if item & Geometry::GROUP == 0 {
            return self.offer(geo, item, ray, tmin, kind);
        }
        self.offer_group(
            geo,
            &geo.groups[(item & !Geometry::GROUP) as usize],
            ray,
            tmin,
            kind,
        )
    }

    /// Probes the leaves of group `g` below the current limit, the ray mapped into the group's
    /// space once for all of them; whether one is the new nearest.
    ///
    /// The ball test runs inline in the caller, so that the 28% of the visits it rejects make
    /// no call. What we measured (callgrind, the csg bench scene at 240x180, one thread): with
    /// [`Geometry::finish_in_group`], the whole process went from 267.1 to 264.8 M
    /// instructions, the same image.
    #[inline(always)]
    fn offer_group(
        &mut self,
        geo: &Geometry,
        g: &CsgGroup,
        ray: &Ray,
        tmin: f64,
        kind: RayKind,
    ) -> bool {
        if g.ball_misses(ray) {
            return false;
        }
        self.offer_group_mapped(geo, g, ray, tmin, kind)
    }

    /// [`Nearest::offer_group`] past the ball.
    #[inline(never)]
    fn offer_group_mapped(
        &mut self,
        geo: &Geometry,
        g: &CsgGroup,
        ray: &Ray,
        tmin: f64,
        kind: RayKind,
    ) -> bool {
        let group_ray;
        let ray = match &g.placement {
            None => ray,
            Some(pl) => {
                group_ray = pl.ray_to_object(ray);
                &group_ray
            }
        };
        let inv_dir = ray.dir.recip();
        // A plan's own intervals reject what the group's box would (it bounds them).
        if let Some(plan) = &g.plan
            && !crate::stats::enabled()
        {
            let Some((prim, h)) = plan.closest(ray, inv_dir, tmin, self.limit, kind) else {
                return false;
            };
            self.limit = h.t;
            self.best = Some((prim, h));
            if g.placement.is_some() {
                self.group_ray = Some((prim, *ray));
            }
            return true;
        }
        if !meets(&g.bounds, ray, inv_dir, tmin, self.limit) {
            return false;
        }
        let mut found = false;
        for m in &g.members {
            // A sphere leaf's own root test rejects a ray as cheaply as its box and about as
            // often (the box only bounds hits the test would find): its box is skipped.
            if !Geometry::visible(&geo.prims[m.prim as usize], kind)
                || (m.sphere.is_none() && !meets(&m.bounds, ray, inv_dir, tmin, self.limit))
            {
                continue;
            }
            let Some(h) = geo.member_probe(m, ray, tmin, self.limit, &mut self.scratch) else {
                continue;
            };
            self.limit = h.t;
            self.best = Some((m.prim, h));
            if h.part == Probe::FULL {
                std::mem::swap(&mut self.best_full, &mut self.scratch);
            }
            found = true;
        }
        found
    }
}

/// Whether the ray (in group space, `inv_dir` the reciprocal of its direction) meets `bounds`
/// (`None`: everywhere) somewhere in `[tmin, tmax]` (`bounds` is never empty).
#[inline(always)]
pub(crate) fn meets(
    bounds: &Option<Aabb>,
    ray: &Ray,
    inv_dir: DVec3,
    tmin: f64,
    tmax: f64,
) -> bool {
    let Some(b) = bounds else {
        return true;
    };
    let lo = (b.min - ray.origin) * inv_dir;
    let hi = (b.max - ray.origin) * inv_dir;
    // A NaN (0·inf: a ray in a slab's plane) is dropped by `f64::min`/`max`; such a ray may be
    // rejected, which is safe because the boxes are padded beyond the geometry they bound.
    let near = lo.min(hi).max_element().max(tmin);
    let far = lo.max(hi).min_element().min(tmax);
    near <= far
}

impl Geometry {
    /// Whether rays of `kind` see primitive `p`.
    pub(crate) fn visible(p: &Primitive, kind: RayKind) -> bool {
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
        let mut full = ShapeHit::default();
        let probe = self.prim_probe(i, ray, tmin, tmax, &mut full)?;
        Some(self.prim_finish(i, ray, probe, &full))
    }

    /// The `t` of [`Geometry::prim_hit`]'s hit (see [`Shape::probe`](super::shapes::Shape::probe)):
    /// CSG conditions are tested on the probed point, normal and error bound are left to
    /// [`Geometry::prim_finish`].
    #[inline]
    pub fn prim_probe(
        &self,
        i: u32,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        full: &mut ShapeHit,
    ) -> Option<Probe> {
        let p = &self.prims[i as usize];
        // A plain primitive is its shape: no loop, no object ray kept across iterations (their
        // set-up cost a plain sphere test 40 instructions, callgrind).
        if p.constraint.is_none()
            && p.cull_box.is_none()
            && p.bound.is_none()
            && !crate::stats::enabled()
        {
            return p.shape.probe(ray, tmin, tmax, full);
        }
        self.prim_probe_constrained(p, ray, tmin, tmax, full)
    }

    /// [`Geometry::prim_probe`] for a primitive with conditions, a bound or a cull box (or while
    /// counting): the shape's hits are walked until one passes.
    #[inline(never)]
    fn prim_probe_constrained(
        &self,
        p: &Primitive,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        full: &mut ShapeHit,
    ) -> Option<Probe> {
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
        let passes = |t: f64| p.constraint.is_none_or(|c| self.satisfies(c, ray.at(t)));
        self.walk(&p.shape, ray, passes, tmin, tmax, full)
    }

    /// The probe of leaf `member` of group `group` on `ray` in render space: what the group's
    /// nearest-hit query finds for that leaf (ray mapped into the group's space, its conditions
    /// tested there), for walks that follow each leaf on its own.
    #[inline]
    pub fn group_member_probe(
        &self,
        group: u32,
        member: u32,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        full: &mut ShapeHit,
    ) -> Option<Probe> {
        let g = &self.groups[group as usize];
        let m = &g.members[member as usize];
        match &g.placement {
            None => self.member_probe(m, ray, tmin, tmax, full),
            Some(pl) => self.member_probe(m, &pl.ray_to_object(ray), tmin, tmax, full),
        }
    }

    /// The probe of group member `m` on `ray` (in the group's space), its conditions tested there.
    #[inline(always)]
    fn member_probe(
        &self,
        m: &GroupMember,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        full: &mut ShapeHit,
    ) -> Option<Probe> {
        if let Some(leaf) = &m.sphere
            && !crate::stats::enabled()
        {
            return leaf.probe(ray, tmin, tmax).map(Probe::at);
        }
        match &m.flat {
            // One inside test per shape, without walking the solid tree.
            Some(flat) => {
                let passes = |t: f64| {
                    let p = ray.at(t);
                    flat.iter().all(|(s, want)| s.inside(p) == *want)
                };
                self.walk(&m.shape, ray, passes, tmin, tmax, full)
            }
            None => {
                let passes = |t: f64| m.constraint.is_none_or(|c| self.satisfies(c, ray.at(t)));
                self.walk(&m.shape, ray, passes, tmin, tmax, full)
            }
        }
    }

    /// The first hit of `shape` on `ray` in `(tmin, tmax)` that `passes` (given its `t`; shape
    /// and conditions in the space of `ray`): the shape's hits are walked until one passes.
    #[inline(always)]
    fn walk(
        &self,
        shape: &PlacedShape,
        ray: &Ray,
        passes: impl Fn(f64) -> bool,
        tmin: f64,
        tmax: f64,
        full: &mut ShapeHit,
    ) -> Option<Probe> {
        let counting = crate::stats::enabled();
        let kind = if counting {
            crate::stats::test(&shape.shape)
        } else {
            0
        };
        // The object-space ray once for all the hits walked (what `PlacedShape::probe` computes).
        let object_ray;
        let shape_ray = match &shape.placement {
            None => ray,
            Some(pl) => {
                object_ray = pl.ray_to_object(ray);
                &object_ray
            }
        };
        if let Shape::Box(b) = &shape.shape {
            // The box's slabs once for all the hits walked.
            let span = b.span(shape_ray)?;
            let mut t0 = tmin;
            for _ in 0..MAX_SKIPS {
                let (t, part) = b.pick(shape_ray, &span, t0, tmax)?;
                if passes(t) {
                    if counting {
                        crate::stats::hit(kind);
                    }
                    return Some(Probe { t, part });
                }
                if t.partial_cmp(&t0) != Some(std::cmp::Ordering::Greater) {
                    return None;
                }
                t0 = t;
            }
            return None;
        }
        if let Shape::Cone(cone) = &shape.shape {
            // All hits at once: the same sequence as probing again from each rejected hit.
            let (all, n) = cone.probe_all(shape_ray, tmin, tmax);
            let &(t, part) = all[..n].iter().take(MAX_SKIPS).find(|h| passes(h.0))?;
            if counting {
                crate::stats::hit(kind);
            }
            return Some(Probe { t, part });
        }
        let mut t0 = tmin;
        for _ in 0..MAX_SKIPS {
            let h = shape.shape.probe(shape_ray, t0, tmax, full)?;
            if passes(h.t) {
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

    /// The hit of primitive `i` at a probe of [`Geometry::prim_probe`] on the same ray (`full`:
    /// the slot that probe wrote), normals flipped for `inverse`.
    #[inline]
    pub fn prim_finish(&self, i: u32, ray: &Ray, probe: Probe, full: &ShapeHit) -> ShapeHit {
        let p = &self.prims[i as usize];
        let mut h = p.shape.finish(ray, probe, full);
        orient(p, &mut h);
        h
    }

    /// [`Geometry::prim_finish`] for a leaf of a placed group, `group_ray` the ray in the
    /// group's space: what the leaf's render-space shape maps `ray` to, since its placement is
    /// the group's (a plan's leaves have no placement of their own), so the same hit without
    /// mapping the ray again (as [`PlacedShape::finish`] would).
    #[inline]
    pub(crate) fn finish_in_group(
        &self,
        i: u32,
        ray: &Ray,
        group_ray: &Ray,
        probe: Probe,
        full: &ShapeHit,
    ) -> ShapeHit {
        let p = &self.prims[i as usize];
        let mut h = match &p.shape.placement {
            Some(pl) => pl.hit_to_render(ray, p.shape.shape.finish(group_ray, probe, full)),
            None => p.shape.finish(ray, probe, full),
        };
        orient(p, &mut h);
        h
    }

    /// Whether primitive `i` has a hit in `(tmin, tmax)` that passes its conditions: the same
    /// answer as `prim_hit(..).is_some()`, cheaper for a plain primitive (no CSG condition, bound
    /// or cull box), whose shape need not compute the hit itself.
    #[inline]
    pub fn prim_occludes(&self, i: u32, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let p = &self.prims[i as usize];
        if p.constraint.is_some() || p.bound.is_some() || p.cull_box.is_some() {
            let mut full = ShapeHit::default();
            return self.prim_probe(i, ray, tmin, tmax, &mut full).is_some();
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

    /// [`Geometry::prim_occludes`] for an entry of [`Geometry::bounded`] or
    /// [`Geometry::unbounded`]: a shadow-casting primitive, or any shadow-casting leaf of a group.
    #[inline(always)]
    pub(crate) fn item_occludes(&self, item: u32, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        if item & Geometry::GROUP == 0 {
            return !self.prims[item as usize].flags.no_shadow
                && self.prim_occludes(item, ray, tmin, tmax);
        }
        self.group_occludes(
            &self.groups[(item & !Geometry::GROUP) as usize],
            ray,
            tmin,
            tmax,
        )
    }

    /// Whether a shadow-casting leaf of group `g` is hit in `(tmin, tmax)` (the ball test
    /// inline in the caller, as in [`Nearest::offer_group`]).
    #[inline(always)]
    fn group_occludes(&self, g: &CsgGroup, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        if g.ball_misses(ray) {
            return false;
        }
        self.group_occludes_mapped(g, ray, tmin, tmax)
    }

    /// [`Geometry::group_occludes`] past the ball.
    #[inline(never)]
    fn group_occludes_mapped(&self, g: &CsgGroup, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let group_ray;
        let ray = match &g.placement {
            None => ray,
            Some(pl) => {
                group_ray = pl.ray_to_object(ray);
                &group_ray
            }
        };
        let inv_dir = ray.dir.recip();
        if let Some(plan) = &g.plan
            && !crate::stats::enabled()
        {
            return plan.occludes(ray, inv_dir, tmin, tmax);
        }
        if !meets(&g.bounds, ray, inv_dir, tmin, tmax) {
            return false;
        }
        let mut full = ShapeHit::default();
        g.members.iter().any(|m| {
            !self.prims[m.prim as usize].flags.no_shadow
                && meets(&m.bounds, ray, inv_dir, tmin, tmax)
                && self.member_probe(m, ray, tmin, tmax, &mut full).is_some()
        })
    }

    /// The nearest hit of any primitive visible to `kind` in `(tmin, tmax)`.
    ///
    /// Inlined into its callers so that a list of spheres, planes and shells goes straight to
    /// its query: through the general query's body, whose stack frame is 5.6 KB, each query
    /// paid about 40 instructions of prologue and stack probe before the dispatch (callgrind,
    /// the Whitted scene at 240x180: 6.2 M instructions of 148,489 queries).
    #[inline(always)]
    pub fn closest(&self, ray: &Ray, tmin: f64, tmax: f64, kind: RayKind) -> Option<Hit> {
        // Spheres, planes and shells only: a query without the generic state (flat.rs).
        if let Some(flat) = &self.flat
            && flat.prepared_only
            && !crate::stats::enabled()
        {
            return self.closest_prepared(flat, ray, tmin, tmax, kind);
        }
        self.closest_general(ray, tmin, tmax, kind)
    }

    /// [`Geometry::closest`] of every other scene (and of every scene while statistics are
    /// counted).
    #[inline(never)]
    fn closest_general(&self, ray: &Ray, tmin: f64, tmax: f64, kind: RayKind) -> Option<Hit> {
        let mut n = Nearest::new(tmax);
        if let Some(flat) = &self.flat
            && !crate::stats::enabled()
        {
            self.closest_flat(flat, &mut n, ray, tmin, kind);
        } else if self.bounded.len() <= DIRECT_MAX {
            for &i in &self.unbounded {
                n.offer_item(self, i, ray, tmin, kind);
            }
            for &i in &self.bounded {
                n.offer_item(self, i, ray, tmin, kind);
            }
        } else if !self.sphere_leaves.is_empty() && !crate::stats::enabled() {
            self.offer_unbounded(&mut n, ray, tmin, kind);
            // Leaves of plain spheres are tested four at a time there, the rest here.
            let limit = n.limit;
            let sphere = self
                .sphere_leaves
                .closest(self, ray, tmin, limit, kind, |item, limit| {
                    n.limit = limit;
                    n.offer_item(self, self.bounded[item as usize], ray, tmin, kind)
                        .then_some(n.limit)
                });
            if let Some((prim, t)) = sphere {
                n.best = Some((prim, Probe { t, part: 0 }));
            }
        } else {
            self.offer_unbounded(&mut n, ray, tmin, kind);
            let accel_ray = crate::accel::Ray::new(ray.origin, ray.dir);
            self.bvh
                .closest(&accel_ray, tmin.max(0.0), n.limit, |item, _| {
                    n.offer_item(self, self.bounded[item as usize], ray, tmin, kind)
                        .then_some(n.limit)
                });
        }
        n.finish(self, ray)
    }

    /// Offers every entry of [`Geometry::unbounded`] to `n`, in order (through
    /// [`Geometry::planes`] where there are those: the same probes).
    #[inline(always)]
    fn offer_unbounded(&self, n: &mut Nearest, ray: &Ray, tmin: f64, kind: RayKind) {
        if let Some(planes) = &self.planes
            && !crate::stats::enabled()
        {
            let bit = crate::render::flat::kind_bit(kind);
            return planes.closest(ray, tmin, bit, &mut n.limit, &mut n.best);
        }
        for &i in &self.unbounded {
            n.offer_item(self, i, ray, tmin, kind);
        }
    }

    /// Whether any shadow-casting primitive is hit in `(tmin, tmax)`.
    pub fn any_shadow_hit(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        if let Some(flat) = &self.flat
            && !crate::stats::enabled()
        {
            return self.any_shadow_hit_flat(flat, ray, tmin, tmax);
        }
        if let Some(planes) = &self.planes
            && !crate::stats::enabled()
        {
            if planes.occludes(ray, tmin, tmax) {
                return true;
            }
        } else if self
            .unbounded
            .iter()
            .any(|&i| self.item_occludes(i, ray, tmin, tmax))
        {
            return true;
        }
        if self.bounded.len() <= DIRECT_MAX {
            return self
                .bounded
                .iter()
                .any(|&i| self.item_occludes(i, ray, tmin, tmax));
        }
        if !self.sphere_leaves.is_empty() && !crate::stats::enabled() {
            return self
                .sphere_leaves
                .any_shadow(self, ray, tmin, tmax, |item| {
                    self.item_occludes(self.bounded[item as usize], ray, tmin, tmax)
                });
        }
        let accel_ray = crate::accel::Ray::new(ray.origin, ray.dir);
        self.bvh
            .any(&accel_ray, tmin.max(0.0), tmax, |item, limit| {
                self.item_occludes(self.bounded[item as usize], ray, tmin, limit)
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
        match &self.solids[s as usize] {
            // A ray that meets an intersection meets each of its parts (and POV-Ray tests each
            // object of a `bounded_by` list on its own): a tighter test that still never culls
            // a ray that meets the whole.
            Solid::All(v) => v.iter().all(|&c| self.ray_meets(c, ray)),
            _ => self.inside(s, ray.origin) || self.surface_ahead(s, ray),
        }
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

impl CsgGroup {
    /// Whether the group's ball rejects `ray` (no hit of the group lies on its line). Only
    /// where the plan decides: the generic walk counts its tests.
    #[inline(always)]
    fn ball_misses(&self, ray: &Ray) -> bool {
        self.ball
            .as_ref()
            .is_some_and(|ball| !crate::stats::enabled() && ball.misses(ray))
    }
}

/// Flips the normals of `h`, a hit of primitive `p`'s shape, for `inverse` (in place: taking
/// and returning the hit by value cost a copy of it per finished hit, 6.3 M instructions on the
/// area_focal scene at 240x180).
#[inline(always)]
pub(crate) fn orient(p: &Primitive, h: &mut ShapeHit) {
    if p.flags.inverted {
        h.normal = -h.normal;
        h.shading = h.shading.map(|n| -n);
    }
}
