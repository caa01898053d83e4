//! The closest-hit query of scenes tested without the BVH: one pass over a prepared list.
//!
//! A scene with at most [`DIRECT_MAX`] bounded entries tests every entry for every ray. The
//! generic path pays for each test a visibility match, a look at the primitive's conditions, the
//! shape dispatch and two calls, and recomputes `|dir|²` and `radius²` per sphere. The list made
//! at lowering has plain spheres and planes with those constants prepared, a visibility mask, and
//! a padded render-space box for the other bounded primitives (rays that miss it, or meet it only
//! beyond the nearest hit so far, skip the primitive, as the BVH would skip it). Every test
//! computes the bits the generic path computes, in the same order, so the same hit wins.

use glam::DVec3;

use super::csg::Hit;
use super::csg::{MAX_SKIPS, Nearest, RayKind, meets, orient};
use super::flat_quad::{QuadRoots, SphereQuad};
use super::ray::{Aabb, Ray};
use super::scene::{Geometry, Primitive};
use super::shapes::ShapeHit;
use super::shapes::{
    BoxShape, PlacedShape, PreparedCone, PreparedSphere, Probe, Shape, SphereRoots, plane_finish,
    plane_occludes, plane_probe_parts, plane_probe_unit, plane_unit,
};

/// The prepared entries of [`Geometry::unbounded`] then [`Geometry::bounded`], in that order.
#[derive(Debug, Clone, PartialEq)]
pub struct Flat {
    pub items: Vec<FlatItem>,
    /// The spheres of the [`FlatItem::Sphere`] and [`FlatItem::Shell`] entries, in list order
    /// (a shell's two), when there are two to four: their roots come from one pass over the
    /// lanes (see [`SphereQuad`]).
    pub quad: Option<SphereQuad>,
    /// Whether every entry is a sphere, plane or shell (see [`Geometry::closest_prepared`]).
    pub prepared_only: bool,
    /// Bit `k` of entry `b`: the primitive of `quad`'s lane `k` is hidden from the ray kinds
    /// of [`kind_bit`] `b` ([`hidden_mask`] per lane).
    pub hidden_lanes: [u8; 8],
    /// The lanes of shells' inner spheres (tested only where the outer sphere's line meets the
    /// ray, as the shell's test does).
    pub inner_lanes: u8,
}

/// One entry of [`Flat`].
#[derive(Debug, Clone, PartialEq)]
pub enum FlatItem {
    /// A plain sphere primitive (no placement, conditions, bound or cull box).
    Sphere {
        sphere: PreparedSphere,
        prim: u32,
        /// [`hidden_mask`] of the primitive.
        hidden: u8,
    },
    /// A plain plane primitive.
    Plane {
        normal: DVec3,
        distance: f64,
        /// [`plane_unit`] of the plane, for its refinement.
        unit: Option<(DVec3, f64)>,
        prim: u32,
        hidden: u8,
    },
    /// A CSG group of two unconditioned sphere leaves in render space, the second inside the
    /// first (a glass shell, once [`SphereLeaf::new`] has dropped the conditions its points
    /// always meet), tested in one piece: a ray whose line misses the first sphere misses the
    /// second, and each leaf's probe is its sphere's plain probe. What we measured (callgrind,
    /// the Whitted scene at 240x180, whole process): 463.8 M instructions through the group's
    /// walk, 421.4 M as a shell (the closest-hit query from 684 to 459 instructions).
    Shell {
        spheres: [PreparedSphere; 2],
        prims: [u32; 2],
        hidden: [u8; 2],
        /// The group's entry, for the generic test (when statistics are counted).
        item: u32,
    },
    /// Any other entry of `unbounded` or `bounded` (a primitive or [`Geometry::GROUP`] group),
    /// tested as the generic path tests it, after its padded render-space box when it has one.
    Item { item: u32, bounds: Option<Aabb> },
}

/// The [`FlatItem::Shell`] of group entry `item`, if it is one. The group's box only culls rays
/// the first sphere's own test rejects as cheaply (its hits lie inside the box), so the shell
/// leaves it out, as [`Nearest::offer_group`](super::csg) leaves out a sphere leaf's box.
fn shell(geo: &Geometry, item: u32) -> Option<FlatItem> {
    let g = &geo.groups[(item & !Geometry::GROUP) as usize];
    let [a, b] = g.members.as_slice() else {
        return None;
    };
    let plain = |m: &super::scene::GroupMember| {
        m.sphere
            .as_ref()
            .filter(|l| l.spheres.is_empty() && l.others.is_empty())
            .map(|l| l.sphere)
    };
    let (sa, sb) = (plain(a)?, plain(b)?);
    if g.placement.is_some() || !always(&sb, &sa, true) {
        return None;
    }
    Some(FlatItem::Shell {
        spheres: [sa, sb],
        prims: [a.prim, b.prim],
        hidden: [a.prim, b.prim].map(|p| hidden_mask(&geo.prims[p as usize])),
        item,
    })
}

/// The ray kinds that do not see primitive `p`, one bit each ([`kind_bit`]).
pub fn hidden_mask(p: &Primitive) -> u8 {
    u8::from(p.flags.no_image)
        | (u8::from(p.flags.no_reflection) << 1)
        | (u8::from(p.flags.no_shadow) << 2)
}

/// The bit of `kind` in a [`hidden_mask`] (none for rays that see everything); CSG interval
/// plans use the same bits.
#[inline(always)]
pub(crate) fn kind_bit(kind: RayKind) -> u8 {
    match kind {
        RayKind::Primary => 1,
        RayKind::Reflection => 2,
        RayKind::Any => 0,
        RayKind::Shadow => 4,
    }
}

impl Flat {
    /// The list for `geo` (whose `unbounded`, `bounded` and `prims` are final), with `boxes[i]`
    /// the render-space box of `bounded[i]`.
    pub fn new(geo: &Geometry, boxes: &[Aabb]) -> Flat {
        let entry = |item: u32, bounds: Option<Aabb>| {
            if item & Geometry::GROUP != 0 {
                if let Some(shell) = shell(geo, item) {
                    return shell;
                }
                // A group tests its own, tighter box in its own space.
                return FlatItem::Item { item, bounds: None };
            }
            let p = &geo.prims[item as usize];
            let plain = p.constraint.is_none()
                && p.cull_box.is_none()
                && p.bound.is_none()
                && p.shape.placement.is_none();
            match &p.shape.shape {
                Shape::Sphere(s) if plain => FlatItem::Sphere {
                    sphere: s.prepared(),
                    prim: item,
                    hidden: hidden_mask(p),
                },
                Shape::Plane { normal, distance } if plain => FlatItem::Plane {
                    normal: *normal,
                    distance: *distance,
                    unit: plane_unit(*normal, *distance),
                    prim: item,
                    hidden: hidden_mask(p),
                },
                // An unplaced box or a mesh starts with a box test of its own.
                Shape::Box(_) | Shape::Mesh { .. } if p.shape.placement.is_none() => {
                    FlatItem::Item { item, bounds: None }
                }
                _ => FlatItem::Item {
                    item,
                    bounds: bounds.map(pad),
                },
            }
        };
        let mut items: Vec<FlatItem> = geo.unbounded.iter().map(|&i| entry(i, None)).collect();
        items.extend(
            geo.bounded
                .iter()
                .zip(boxes)
                .map(|(&i, b)| entry(i, Some(*b))),
        );
        let spheres: Vec<PreparedSphere> = items
            .iter()
            .flat_map(|item| match item {
                FlatItem::Sphere { sphere, .. } => vec![*sphere],
                FlatItem::Shell { spheres, .. } => spheres.to_vec(),
                _ => Vec::new(),
            })
            .collect();
        let quad = (spheres.len() >= 2)
            .then(|| SphereQuad::new(&spheres))
            .flatten();
        let prepared_only = items.iter().all(|i| !matches!(i, FlatItem::Item { .. }));
        // Each lane's hidden mask, and which lanes are inner spheres.
        let lanes: Vec<(u8, bool)> = items
            .iter()
            .flat_map(|item| match item {
                FlatItem::Sphere { hidden, .. } => vec![(*hidden, false)],
                FlatItem::Shell { hidden, .. } => vec![(hidden[0], false), (hidden[1], true)],
                _ => Vec::new(),
            })
            .collect();
        let mut hidden_lanes = [0u8; 8];
        let mut inner_lanes = 0u8;
        if quad.is_some() {
            for (k, (hidden, inner)) in lanes.iter().enumerate() {
                for (b, mask) in hidden_lanes.iter_mut().enumerate() {
                    if hidden & (b as u8) != 0 {
                        *mask |= 1 << k;
                    }
                }
                inner_lanes |= u8::from(*inner) << k;
            }
        }
        Flat {
            items,
            quad,
            prepared_only,
            hidden_lanes,
            inner_lanes,
        }
    }
}

/// A box padded far beyond the rounding of a hit point (as the BVH's f32 boxes and the boxes of
/// CSG group leaves are).
pub fn pad(b: Aabb) -> Aabb {
    let pad = 1e-7 * (1.0 + b.min.abs().max(b.max.abs()).max_element());
    Aabb::new(b.min - DVec3::splat(pad), b.max + DVec3::splat(pad))
}

impl Geometry {
    /// [`Geometry::closest`]'s nearest probe over `flat` (the same probe, primitive and full
    /// hit the generic direct loop finds).
    #[inline(always)]
    pub(super) fn closest_flat(
        &self,
        flat: &Flat,
        n: &mut Nearest,
        ray: &Ray,
        tmin: f64,
        kind: RayKind,
    ) {
        let mut q = FlatQuery::new(flat, ray, tmin, n.limit, kind);
        let mut inv_dir = None;
        for item in &flat.items {
            if q.offer(item, &mut n.limit, &mut n.best) {
                continue;
            }
            match item {
                FlatItem::Shell { item, .. } => {
                    // The generic test counts the leaves' tests.
                    n.offer_item(self, *item, ray, tmin, kind);
                }
                FlatItem::Item { item, bounds } => {
                    if bounds.is_some() {
                        let inv = *inv_dir.get_or_insert_with(|| ray.dir.recip());
                        if !meets(bounds, ray, inv, tmin, n.limit) {
                            continue;
                        }
                    }
                    n.offer_item(self, *item, ray, tmin, kind);
                }
                _ => {}
            }
        }
    }

    /// [`Geometry::closest`] over a list of spheres, planes and shells only
    /// ([`Flat::prepared_only`]): the same hit, without the generic query's state (the full hit
    /// of entries that make one, the box test's inverse direction), which cost about 60
    /// instructions a query to set up.
    #[inline(never)]
    pub(super) fn closest_prepared(
        &self,
        flat: &Flat,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        kind: RayKind,
    ) -> Option<Hit> {
        let Some(quad) = &flat.quad else {
            let mut q = FlatQuery::new(flat, ray, tmin, tmax, kind);
            let (mut limit, mut best) = (tmax, None);
            for item in &flat.items {
                q.offer(item, &mut limit, &mut best);
            }
            let (prim, probe) = best?;
            return Some(Hit {
                prim,
                shape: self.prim_finish(prim, ray, probe, &ShapeHit::default()),
            });
        };
        let (prim, t, plane) = closest_lanes(flat, quad, ray, tmin, tmax, kind)?;
        // The hit without `prim_finish`'s dispatch on the probe's kind, the placement and the
        // shape, and a plane's without its `t` and refinement found again (the same hit: that
        // dispatch ends in `Sphere::finish`, or the plane's bound of these parts).
        let p = &self.prims[prim as usize];
        let mut shape = match (&p.shape, plane) {
            (
                _,
                Some((
                    FlatItem::Plane {
                        normal,
                        distance,
                        unit,
                        ..
                    },
                    parts,
                )),
            ) => plane_finish(ray, parts, *normal, *distance, *unit),
            (
                PlacedShape {
                    placement: None,
                    shape: Shape::Sphere(s),
                },
                _,
            ) => s.finish(ray, t),
            _ => {
                let shape = self.prim_finish(prim, ray, Probe::at(t), &ShapeHit::default());
                return Some(Hit { prim, shape });
            }
        };
        orient(p, &mut shape);
        Some(Hit { prim, shape })
    }
}

/// [`Geometry::closest_prepared`]'s nearest entry and `t` when the spheres are in lanes: the
/// walk of [`FlatQuery::offer`] over the entries in list order, with each sphere's candidate
/// (its first root in `(tmin, tmax)`) and that root's Newton step taken from the lanes. The walk
/// is the same: a sphere whose candidate lies below the nearest hit so far wins with its step
/// if the step stays in `(tmin, nearest)`, else with the root (what
/// [`PreparedSphere::refined`] keeps). Its first root in `(tmin, nearest)` is that candidate, as
/// the roots are ordered and `nearest <= tmax`; a shell's inner sphere is tested only where the
/// outer's line meets the ray, as [`FlatQuery::offer`] tests it. What we measured (callgrind,
/// the Whitted scene at 240x180, whole process): 313.1 M instructions with a scalar Newton step
/// per accepted candidate, 304.7 M with the lanes' (the query from 524 to 472 instructions).
/// When a plane wins, its entry and [`plane_probe_parts`] come with the hit.
#[inline(always)]
fn closest_lanes<'f>(
    flat: &'f Flat,
    quad: &SphereQuad,
    ray: &Ray,
    tmin: f64,
    tmax: f64,
    kind: RayKind,
) -> Option<PreparedHit<'f>> {
    let r = quad.roots(ray, ray.dir.length_squared(), tmin, tmax);
    let bit = kind_bit(kind);
    let inner_missed = u32::from(flat.inner_lanes) & !(r.met << 1);
    let lanes = r.inside & !u32::from(flat.hidden_lanes[bit as usize]) & !inner_missed;
    let steps = if lanes != 0 {
        quad.newton(ray, &r.first)
    } else {
        r.first
    };
    let (mut limit, mut best) = (tmax, None);
    let offer = |k: usize, prim: u32, limit: &mut f64, best: &mut Option<PreparedHit<'f>>| {
        if lanes & (1 << k) != 0 && r.first[k] < *limit {
            let tr = steps[k];
            let t = if tr > tmin && tr < *limit {
                tr
            } else {
                r.first[k]
            };
            *limit = t;
            *best = Some((prim, t, None));
        }
    };
    let mut lane = 0;
    for item in &flat.items {
        match item {
            FlatItem::Plane {
                normal,
                distance,
                unit,
                prim,
                hidden,
            } => {
                if hidden & bit == 0
                    && let Some(parts) =
                        plane_probe_parts(ray, tmin, limit, *normal, *distance, *unit)
                {
                    limit = parts.2;
                    best = Some((*prim, parts.2, Some((item, parts))));
                }
            }
            FlatItem::Sphere { prim, .. } => {
                offer(lane, *prim, &mut limit, &mut best);
                lane += 1;
            }
            FlatItem::Shell { prims, .. } => {
                offer(lane, prims[0], &mut limit, &mut best);
                offer(lane + 1, prims[1], &mut limit, &mut best);
                lane += 2;
            }
            // Not in a list of prepared entries.
            FlatItem::Item { .. } => {}
        }
    }
    best
}

/// The nearest entry's primitive and `t`, with the entry and [`plane_probe_parts`] of a plane.
type PreparedHit<'f> = (u32, f64, Option<(&'f FlatItem, (f64, f64, f64))>);

/// One closest-hit query's walk over a [`Flat`] list: what its prepared entries need of the ray.
struct FlatQuery<'r> {
    ray: &'r Ray,
    a: f64,
    bit: u8,
    tmin: f64,
    /// The spheres' roots for the whole list at once (they do not depend on the interval;
    /// which lanes have one in the query's is kept with them), taken lane by lane in list
    /// order.
    quad: Option<QuadRoots>,
    lane: usize,
}

impl<'r> FlatQuery<'r> {
    #[inline(always)]
    fn new(flat: &Flat, ray: &'r Ray, tmin: f64, tmax: f64, kind: RayKind) -> FlatQuery<'r> {
        let a = ray.dir.length_squared();
        FlatQuery {
            ray,
            a,
            bit: kind_bit(kind),
            tmin,
            quad: flat.quad.as_ref().map(|q| q.roots(ray, a, tmin, tmax)),
            lane: 0,
        }
    }

    /// Tests a prepared entry (sphere, plane or shell) below `limit`, lowering it and setting
    /// `best` on a hit; `false` for entries the generic test takes (and shells while
    /// statistics are counted).
    #[inline(always)]
    fn offer(&mut self, item: &FlatItem, limit: &mut f64, best: &mut Option<(u32, Probe)>) -> bool {
        let (ray, a, bit, tmin) = (self.ray, self.a, self.bit, self.tmin);
        match item {
            FlatItem::Sphere {
                sphere,
                prim,
                hidden,
            } => {
                let k = self.lane;
                self.lane += 1;
                if hidden & bit != 0 {
                    return true;
                }
                let t = match &self.quad {
                    Some(q) => q
                        .first_in(k, tmin, *limit)
                        .map(|t| sphere.refined(ray, t, tmin, *limit)),
                    None => sphere.probe(ray, a, tmin, *limit),
                };
                if let Some(t) = t {
                    *limit = t;
                    *best = Some((*prim, Probe::at(t)));
                }
                true
            }
            FlatItem::Plane {
                normal,
                distance,
                unit,
                prim,
                hidden,
            } => {
                if hidden & bit != 0 {
                    return true;
                }
                if let Some(t) = plane_probe_unit(ray, tmin, *limit, *normal, *distance, *unit) {
                    *limit = t;
                    *best = Some((*prim, Probe::at(t)));
                }
                true
            }
            FlatItem::Shell {
                spheres,
                prims,
                hidden,
                ..
            } => {
                let k = self.lane;
                self.lane += 2;
                if crate::stats::enabled() {
                    return false;
                }
                // The leaves in order, each probed below the nearest hit so far (what the
                // group's walk does); the second's line misses where the first's does.
                let outer = match &self.quad {
                    Some(q) => q.get(k),
                    None => spheres[0].roots(ray, a),
                };
                let Some(roots) = outer else {
                    return true;
                };
                if hidden[0] & bit == 0
                    && let Some(t) = roots.first_in(tmin, *limit)
                {
                    let t = spheres[0].refined(ray, t, tmin, *limit);
                    *limit = t;
                    *best = Some((prims[0], Probe::at(t)));
                }
                if hidden[1] & bit != 0 {
                    return true;
                }
                let t = match &self.quad {
                    Some(q) => q
                        .first_in(k + 1, tmin, *limit)
                        .map(|t| spheres[1].refined(ray, t, tmin, *limit)),
                    None => spheres[1].probe(ray, a, tmin, *limit),
                };
                if let Some(t) = t {
                    *limit = t;
                    *best = Some((prims[1], Probe::at(t)));
                }
                true
            }
            FlatItem::Item { .. } => false,
        }
    }
}

/// An inside test of a CSG condition (in a group's space) with the shape dispatch resolved and
/// a sphere's squared radius prepared: the answer of [`PlacedShape::inside`], bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub enum InsideTest {
    Sphere(PreparedSphere),
    Plane {
        normal: DVec3,
        distance: f64,
    },
    Box(BoxShape),
    Cone(PreparedCone),
    /// Any other shape, or one with a placement.
    Shape(PlacedShape),
}

impl InsideTest {
    /// The test of `s`.
    pub fn new(s: &PlacedShape) -> InsideTest {
        if s.placement.is_some() {
            return InsideTest::Shape(s.clone());
        }
        match &s.shape {
            Shape::Sphere(sp) => InsideTest::Sphere(sp.prepared()),
            Shape::Plane { normal, distance } => InsideTest::Plane {
                normal: *normal,
                distance: *distance,
            },
            Shape::Box(b) => InsideTest::Box(*b),
            Shape::Cone(c) => InsideTest::Cone(c.prepared()),
            _ => InsideTest::Shape(s.clone()),
        }
    }

    /// A rough cost, for testing the cheap conditions of a conjunction first (the order of pure
    /// tests joined by `and` does not change its answer).
    pub fn cost(&self) -> u32 {
        match self {
            InsideTest::Sphere(_) | InsideTest::Plane { .. } => 0,
            InsideTest::Box(_) => 1,
            InsideTest::Cone(_) => 2,
            InsideTest::Shape(_) => 3,
        }
    }

    /// Whether `p` is inside (as [`Shape::inside`] answers, before any `inverse`).
    #[inline(always)]
    pub fn inside(&self, p: DVec3) -> bool {
        match self {
            InsideTest::Sphere(s) => s.inside(p),
            // POV-Ray counts the plane itself (within 1e-10) as inside.
            InsideTest::Plane { normal, distance } => normal.dot(p) - *distance < 1e-10,
            InsideTest::Box(b) => b.inside(p),
            InsideTest::Cone(c) => c.inside(p),
            InsideTest::Shape(s) => s.inside(p),
        }
    }
}

impl Geometry {
    /// [`Geometry::any_shadow_hit`] over `flat`: the same answer.
    #[inline(always)]
    pub(super) fn any_shadow_hit_flat(&self, flat: &Flat, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let a = ray.dir.length_squared();
        let mut inv_dir = None;
        flat.items.iter().any(|item| match item {
            FlatItem::Sphere { sphere, hidden, .. } => {
                hidden & 4 == 0
                    && sphere
                        .roots(ray, a)
                        .is_some_and(|r| r.first_in(tmin, tmax).is_some())
            }
            FlatItem::Plane {
                normal,
                distance,
                hidden,
                ..
            } => hidden & 4 == 0 && plane_occludes(ray, tmin, tmax, *normal, *distance),
            FlatItem::Shell { item, .. } => self.item_occludes(*item, ray, tmin, tmax),
            FlatItem::Item { item, bounds } => {
                if bounds.is_some() {
                    let inv = *inv_dir.get_or_insert_with(|| ray.dir.recip());
                    if !meets(bounds, ray, inv, tmin, tmax) {
                        return false;
                    }
                }
                self.item_occludes(*item, ray, tmin, tmax)
            }
        })
    }
}

/// A CSG group leaf that is a sphere with no placement in the group's space, whose conditions are
/// one list of inside tests: its two roots are computed once, and the walk along its hits
/// takes them from there instead of solving the sphere again from each rejected hit.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereLeaf {
    pub sphere: PreparedSphere,
    /// The point must be inside (`true`) or outside each of these spheres (tested first, in a
    /// loop of their own: through [`InsideTest`] the Whitted scene's shell cost 3% more)...
    pub spheres: Vec<(PreparedSphere, bool)>,
    /// ... and each of these shapes.
    pub others: Vec<(InsideTest, bool)>,
}

impl SphereLeaf {
    /// The leaf on `sphere` whose points must be inside (`true`) or outside each of `spheres`
    /// and `others`, without the sphere conditions every point the walk can test meets.
    ///
    /// A glass shell (a sphere minus a smaller one inside it) asks its outer sphere's hits to be
    /// outside the inner sphere and the inner one's to be inside the outer: true of every point
    /// of the two surfaces, and of every computed point near them while the gap between the
    /// surfaces is far wider than the points' rounding. Such a test can only answer `want`, so
    /// leaving it out changes no hit. What we measured (callgrind, the Whitted scene at 240x180,
    /// whole process): 474.0 M instructions with the tests, 469.6 M without.
    pub fn new(
        sphere: PreparedSphere,
        mut spheres: Vec<(PreparedSphere, bool)>,
        others: Vec<(InsideTest, bool)>,
    ) -> SphereLeaf {
        spheres.retain(|(s, want)| !always(&sphere, s, *want));
        SphereLeaf {
            sphere,
            spheres,
            others,
        }
    }

    /// The first hit in `(tmin, tmax)` that passes the conditions: what the generic walk finds
    /// (the same candidates, each refined as a probe from the last rejected hit refines it).
    #[inline]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        if self.others.is_empty() {
            // The Whitted scene's shell: its loop alone, without the other list's (8 M more
            // instructions at 240x180 with it, callgrind).
            self.walk(ray, tmin, tmax, |p| {
                self.spheres.iter().all(|(s, want)| s.inside(p) == *want)
            })
        } else {
            self.walk(ray, tmin, tmax, |p| {
                self.spheres.iter().all(|(s, want)| s.inside(p) == *want)
                    && self.others.iter().all(|(s, want)| s.inside(p) == *want)
            })
        }
    }

    /// Whether the conditions hold at `p`.
    #[inline(always)]
    fn passes(&self, p: DVec3) -> bool {
        self.spheres.iter().all(|(s, want)| s.inside(p) == *want)
            && (self.others.is_empty() || self.others.iter().all(|(s, want)| s.inside(p) == *want))
    }

    /// The leaf's candidates along `ray` for walks that probe it again and again (`None`: the
    /// ray's line misses the sphere, so every probe finds nothing).
    #[inline(always)]
    pub fn candidates(&self, ray: &Ray) -> Option<LeafCandidates> {
        let roots = self.sphere.roots(ray, ray.dir.length_squared())?;
        Some(LeafCandidates {
            roots,
            refined: [None; 2],
        })
    }

    /// [`SphereLeaf::probe`] on the candidates `c` of the same ray: the same answer, with each
    /// root refined and tested at most once however often the leaf is probed.
    #[inline]
    pub fn probe_candidates(
        &self,
        c: &mut LeafCandidates,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
    ) -> Option<f64> {
        let mut t0 = tmin;
        for _ in 0..MAX_SKIPS {
            // `SphereRoots::first_in`, knowing which root it took.
            let k = if c.roots.first > t0 && c.roots.first < tmax {
                0
            } else if c.roots.second > t0 && c.roots.second < tmax {
                1
            } else {
                return None;
            };
            let t = if k == 0 {
                c.roots.first
            } else {
                c.roots.second
            };
            let (tr, tr_passes) = match c.refined[k] {
                Some(v) => v,
                None => {
                    let tr = self.sphere.newton(ray, t);
                    let v = (tr, self.passes(ray.at(tr)));
                    c.refined[k] = Some(v);
                    v
                }
            };
            // `PreparedSphere::refined`'s interval test, then the conditions at that point.
            let (t, ok) = if tr > t0 && tr < tmax {
                (tr, tr_passes)
            } else {
                (t, self.passes(ray.at(t)))
            };
            if ok {
                return Some(t);
            }
            if t.partial_cmp(&t0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            t0 = t;
        }
        None
    }

    /// The walk of [`SphereLeaf::probe`], with `passes` the conditions at a point.
    #[inline(always)]
    fn walk(&self, ray: &Ray, tmin: f64, tmax: f64, passes: impl Fn(DVec3) -> bool) -> Option<f64> {
        let roots = self.sphere.roots(ray, ray.dir.length_squared())?;
        let mut t0 = tmin;
        for _ in 0..MAX_SKIPS {
            let t = roots.first_in(t0, tmax)?;
            let t = self.sphere.refined(ray, t, t0, tmax);
            let p = ray.at(t);
            if passes(p) {
                return Some(t);
            }
            if t.partial_cmp(&t0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            t0 = t;
        }
        None
    }
}

/// Whether every point near the surface of `leaf` is inside `test` (`want`) or outside it: the
/// surfaces are apart by more than a margin (a millionth of the spheres' size and distance from
/// the origin, where a point the walk tests is off its surface by rounding of the order of
/// 1e-16 of that) plus the points' distance from the leaf's surface (the root, refined or not,
/// of a ray that meets the sphere).
pub(crate) fn always(leaf: &PreparedSphere, test: &PreparedSphere, want: bool) -> bool {
    let (rl, rt) = (leaf.r2.sqrt(), test.r2.sqrt());
    let d = (leaf.center - test.center).length();
    let scale = rl + rt + d + leaf.center.abs().max_element() + test.center.abs().max_element();
    let margin = 1e-6 * scale;
    if !(margin.is_finite() && rl > 0.0 && rt > 0.0) {
        return false;
    }
    if want {
        // The leaf lies inside the test sphere.
        d + rl + margin < rt
    } else {
        // The spheres are apart, or the test sphere lies inside the leaf.
        d - rl - margin > rt || rl - d - margin > rt
    }
}

/// A [`SphereLeaf`]'s two roots along one ray, each with its refined value and whether the
/// leaf's conditions hold there once a probe needed them (see [`SphereLeaf::probe_candidates`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeafCandidates {
    roots: SphereRoots,
    refined: [Option<(f64, bool)>; 2],
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use crate::lower::LowerOptions;
    use crate::render::csg::{Hit, RayKind};
    use crate::render::ray::Ray;
    use crate::render::scene::Geometry;

    use crate::render::tests::Gen;

    /// The geometry of `src` with its prepared paths (flat list, sphere leaves) and without.
    fn both(src: &str) -> (Geometry, Geometry) {
        let scene = crate::render::tests::from_text(src, &LowerOptions::default());
        let fast = scene.geometry;
        assert!(fast.flat.is_some(), "no flat list: {src}");
        let mut plain = fast.clone();
        plain.flat = None;
        for g in &mut plain.groups {
            for m in &mut g.members {
                m.sphere = None;
            }
        }
        (fast, plain)
    }

    fn same(a: &Option<Hit>, b: &Option<Hit>) -> bool {
        match (a, b) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                a.prim == b.prim
                    && a.shape.t.to_bits() == b.shape.t.to_bits()
                    && a.shape.normal.to_array().map(f64::to_bits)
                        == b.shape.normal.to_array().map(f64::to_bits)
                    && a.shape.error.to_bits() == b.shape.error.to_bits()
            }
            _ => false,
        }
    }

    /// Random rays from around and inside the objects, and rays leaving the surfaces they hit
    /// (as reflected and refracted rays do), for every ray kind: the prepared paths find the same
    /// primitive, `t`, normal and error bound, bit for bit, as the generic ones, and the same
    /// shadow answer.
    fn check(src: &str, rays: usize) {
        let (fast, plain) = both(src);
        let kinds = [
            RayKind::Primary,
            RayKind::Reflection,
            RayKind::Any,
            RayKind::Shadow,
        ];
        let mut g = Gen(0xF1A7);
        let mut hits = 0;
        for i in 0..rays {
            let kind = kinds[i % 4];
            let origin = if i % 3 == 0 {
                g.point(10.0)
            } else {
                g.point(3.0)
            };
            let mut dir = (g.point(2.5) + DVec3::Y - origin).normalize();
            if i % 7 == 0 {
                dir *= 0.37;
            }
            let (tmin, tmax) = match i % 5 {
                0 => (0.0, f64::INFINITY),
                1 => (1e-6, 1e9),
                2 => (g.uniform() * 4.0, 4.0 + g.uniform() * 8.0),
                _ => (1e-9, 1e7),
            };
            let ray = Ray::new(origin, dir);
            assert_eq!(
                fast.any_shadow_hit(&ray, tmin, tmax),
                plain.any_shadow_hit(&ray, tmin, tmax),
                "shadow {i}: {ray:?} ({tmin}, {tmax})"
            );
            let want = plain.closest(&ray, tmin, tmax, kind);
            let got = fast.closest(&ray, tmin, tmax, kind);
            assert!(
                same(&got, &want),
                "ray {i}: {ray:?} ({tmin}, {tmax}) {kind:?}: {got:?} against {want:?}"
            );
            let Some(h) = want else { continue };
            hits += 1;
            // A secondary ray from the hit point, in any direction.
            let from = Ray::new(ray.at(h.shape.t), g.point(1.0).normalize());
            let tmin = h.shape.error * 4.0;
            assert_eq!(
                fast.any_shadow_hit(&from, tmin, 5.0),
                plain.any_shadow_hit(&from, tmin, 5.0),
                "secondary shadow {i}: {from:?} {tmin}"
            );
            let want = plain.closest(&from, tmin, 1e9, kind);
            let got = fast.closest(&from, tmin, 1e9, kind);
            assert!(
                same(&got, &want),
                "secondary {i}: {from:?} {tmin} {kind:?}: {got:?} against {want:?}"
            );
        }
        assert!(hits > rays / 4, "too few hits ({hits} of {rays}): {src}");
    }

    /// A sphere leaf probed again and again along one ray from its kept candidates finds what
    /// probing it afresh finds, bit for bit, for any increasing sequence of interval starts
    /// (stepping past each hit by nothing, by a rounding-sized amount or by a lot).
    #[test]
    fn kept_candidates_probe_as_fresh_probes() {
        let scene = crate::render::tests::from_text(
            "#version 3.7;\ncamera { location <0, 2, -8> look_at 0 }\n\
             difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <-0.7, 1, 0> \
             pigment { rgb 1 } }\n\
             intersection { sphere { <0, 0, -1.2>, 1.5 } sphere { <0, 0, 1.2>, 1.5 } \
             translate <1.1, 1, 0> pigment { rgb 1 } }\n",
            &LowerOptions::default(),
        );
        let leaves: Vec<_> = scene
            .geometry
            .groups
            .iter()
            .flat_map(|g| &g.members)
            .filter_map(|m| m.sphere.as_ref())
            .collect();
        assert_eq!(leaves.len(), 4, "both objects are sphere leaves");
        let mut g = Gen(0xCA7E);
        let mut probes = 0;
        for i in 0..20_000 {
            let leaf = leaves[i % leaves.len()];
            let centre = leaf.sphere.center;
            let origin = centre + g.unit() * g.scale(-1.0, 1.0) * 2.0;
            // Aim through the sphere, at its rim or anywhere.
            let target = match i % 3 {
                0 => centre + g.unit() * g.uniform(),
                1 => centre + g.unit() * leaf.sphere.r2.sqrt(),
                _ => origin + g.unit(),
            };
            let Some(dir) = (target - origin).try_normalize() else {
                continue;
            };
            let ray = Ray::new(origin, dir * if i % 5 == 0 { 0.3 } else { 1.0 });
            let tmax = if i % 2 == 0 { 1e9 } else { g.uniform() * 6.0 };
            let mut kept = leaf.candidates(&ray);
            let mut t0 = if i % 4 == 0 { 0.0 } else { 1e-9 };
            for _ in 0..6 {
                let fresh = leaf.probe(&ray, t0, tmax);
                let again = kept
                    .as_mut()
                    .and_then(|c| leaf.probe_candidates(c, &ray, t0, tmax));
                assert_eq!(
                    fresh.map(f64::to_bits),
                    again.map(f64::to_bits),
                    "case {i}: {ray:?} from {t0} to {tmax}"
                );
                probes += 1;
                let Some(t) = fresh else { break };
                t0 = match g.below(3) {
                    0 => t,
                    1 => t + 4.0 * f64::EPSILON * t.abs(),
                    _ => t + g.uniform() * 0.5,
                };
            }
        }
        assert!(probes > 25_000, "the rays walk along the leaves ({probes})");
    }

    #[test]
    fn flat_list_and_sphere_leaves_find_the_generic_hits() {
        let head = "#version 3.7;\ncamera { location <0, 2, -8> look_at 0 }\n";
        let scenes = [
            // The Whitted scene: a plane, a sphere and a glass shell (difference of spheres),
            // with visibility flags on a second sphere.
            "plane { y, 0 pigment { rgb 1 } }\n\
             sphere { <1.3, 1.35, 2.4>, 1.1 pigment { rgb 1 } }\n\
             difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <-0.7, 1, 0> \
             pigment { rgbf <1, 1, 1, 0.9> } }\n\
             sphere { <-2, 0.5, -1>, 0.5 no_image no_shadow pigment { rgb 1 } }",
            // The focal-blur scene: a rotated box and a cylinder tested after their boxes.
            "plane { y, 0 pigment { rgb 1 } }\n\
             sphere { <-1.3, 0.8, -0.6>, 0.8 pigment { rgb 1 } }\n\
             sphere { <1.2, 0.6, 1.2>, 0.6 no_reflection pigment { rgb 1 } }\n\
             box { <-0.3, 0, -2.2>, <0.3, 1.6, -1.6> rotate y*30 pigment { rgb 1 } }\n\
             cylinder { <2.6, 0, -1.8>, <2.6, 2.2, -1.8>, 0.25 pigment { rgb 1 } }",
            // Sphere groups in a placed space, with inverse, intersection and an unplaced
            // sphere in a group with a plane condition (not a sphere leaf); a scaled sphere.
            "intersection { sphere { 0, 1.2 } sphere { x*0.8, 1 } inverse \
             rotate <20, 30, 0> scale <1, 1.5, 0.7> translate <1, 1, 0> pigment { rgb 1 } }\n\
             difference { sphere { 0, 1 } plane { y, 0.2 } sphere { y, 0.5 } \
             translate <-1.5, 0.5, 1> pigment { rgb 1 } }\n\
             merge { sphere { 0, 0.7 } sphere { x*0.6, 0.6 } translate <0, -1, -1> \
             pigment { rgb 1 } }\n\
             sphere { 0, 1 scale <0.5, 1, 2> translate <2, -1, 1> pigment { rgb 1 } }",
            // The csg bench object (a sphere leaf with box and cylinder conditions), a torus.
            "plane { y, -1 pigment { rgb 1 } }\n\
             difference { intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } } \
             cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 } cylinder { -z*2, z*2, 0.4 } \
             rotate <10, 20, 0> translate <0, 1, 0> pigment { rgb 1 } }\n\
             torus { 1, 0.2 translate <2, 0, 2> pigment { rgb 1 } }",
        ];
        for s in scenes {
            check(&format!("{head}{s}\n"), 40_000);
        }
    }
}
