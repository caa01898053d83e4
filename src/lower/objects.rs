//! Objects → primitives: shapes with baked placements, CSG as inside conditions on leaves
//! (De Morgan pushes `inverse` down to the leaves), clip and bound objects, the BVH.

use std::collections::HashMap;
use std::sync::Arc;

use glam::{DAffine3, DVec3};

use super::LowerOptions;
use super::Report;
use super::materials::Materials;
use crate::accel;
use crate::desc::{self, CsgOp, SceneDesc, Transform};
use crate::render::csg::DIRECT_MAX;
use crate::render::csg::IntervalPlan;
use crate::render::csg::ball::Ball;
use crate::render::csg::intervals::MemberLiterals;
use crate::render::flat::{Flat, InsideTest, SphereLeaf};
use crate::render::ray::Aabb;
use crate::render::scene::{
    Condition, CsgGroup, Features, Geometry, GroupMember, PrimFlags, Primitive, Solid,
};
use crate::render::shapes::{
    BoxShape, Cone, CornerTextures, Disc, Glyph, MeshAccel, MeshFace, PlacedShape, Placement, Poly,
    Polygon, Quadric, Shape, SmoothTriangle, Sphere, Torus, Triangle,
};

/// What CSG children inherit from their parents.
#[derive(Clone)]
struct Inherited<'d> {
    texture: Option<&'d desc::Texture>,
    interior_texture: Option<&'d desc::Texture>,
    /// Interior index and the desc it came from.
    interior: Option<u32>,
    flags: desc::ObjectFlags,
    /// A kept `bounded_by` solid.
    bound: Option<u32>,
    /// `uv_mapping` travels with the texture it applies to.
    uv_mapping: bool,
}

/// Solid indices of an object and its children (for sibling conditions).
struct Built {
    solid: u32,
    children: Vec<Built>,
}

/// The normalized CSG operation after pushing inversion down.
#[derive(Clone, Copy, PartialEq)]
enum Op {
    Union,
    Merge,
    Intersection,
}

struct Lowerer<'r> {
    report: &'r mut Report,
    mats: &'r mut Materials,
    geo: Geometry,
    meshes: HashMap<*const desc::Mesh, Arc<MeshAccel>>,
    default_texture: Option<u32>,
    csg: bool,
    /// The space leaf shapes are built in: `None` for render space, else the object space of the
    /// top-level CSG object whose group is being lowered.
    space: Option<Transform>,
}

pub(crate) fn lower_objects(
    d: &SceneDesc,
    options: &LowerOptions,
    report: &mut Report,
    mats: &mut Materials,
    features: &mut Features,
) -> Geometry {
    let mut l = Lowerer {
        report,
        mats,
        geo: Geometry::default(),
        meshes: HashMap::new(),
        default_texture: None,
        csg: false,
        space: None,
    };
    // At least one primitive and one solid per object: reserved, not grown by doubling (which left
    // up to half of each vector unused at the peak of a 10,000-object scene).
    l.geo.prims.reserve(d.objects.len());
    l.geo.solids.reserve(d.objects.len());
    for obj in &d.objects {
        l.top_level(obj, options, false);
    }
    for light in &d.lights {
        if let Some(obj) = &light.looks_like {
            l.top_level(obj, options, true);
        }
    }
    features.csg = l.csg;
    features.uv_mapping |= l.geo.prims.iter().any(|p| p.flags.uv_mapping);
    features.corner_textures = l
        .geo
        .prims
        .iter()
        .any(|p| matches!(&p.shape.shape, Shape::Mesh { corners, .. } if !corners.is_empty()));
    l.finish()
}

/// The solids of one object on its own and the one that stands for it, for the `object` pattern's
/// inside test (`None` when the object has no shape whitted can lower, reported as usual).
pub(crate) fn lower_inside(
    obj: &desc::Object,
    report: &mut Report,
    mats: &mut Materials,
) -> Option<(Vec<Solid>, u32)> {
    let mut l = Lowerer {
        report,
        mats,
        geo: Geometry::default(),
        meshes: HashMap::new(),
        default_texture: None,
        csg: false,
        space: None,
    };
    let built = l.build(obj, false)?;
    Some((std::mem::take(&mut l.geo.solids), built.solid))
}

/// Whether `m` is a similarity (rotation/reflection times a uniform scale); returns the scale.
pub(super) fn similarity_scale(m: &DAffine3) -> Option<f64> {
    let a = m.matrix3;
    let s2 = a.x_axis.length_squared();
    let tol = 1e-12 * s2;
    let ok = (a.y_axis.length_squared() - s2).abs() <= tol
        && (a.z_axis.length_squared() - s2).abs() <= tol
        && a.x_axis.dot(a.y_axis).abs() <= tol
        && a.y_axis.dot(a.z_axis).abs() <= tol
        && a.z_axis.dot(a.x_axis).abs() <= tol;
    (ok && s2 > 0.0).then(|| s2.sqrt())
}

/// Whether `m` is a pure per-axis scale (no rotation or shear).
pub(super) fn is_axis_scale(m: &DAffine3) -> bool {
    let a = m.matrix3;
    a.x_axis.y == 0.0
        && a.x_axis.z == 0.0
        && a.y_axis.x == 0.0
        && a.y_axis.z == 0.0
        && a.z_axis.x == 0.0
        && a.z_axis.y == 0.0
}

/// A shape in object space with the object's transform as its placement.
pub(super) fn placed(shape: Shape, t: &Transform) -> PlacedShape {
    if t.is_identity() {
        PlacedShape {
            shape,
            placement: None,
        }
    } else {
        PlacedShape {
            shape,
            placement: Some(Box::new(Placement::new(t.forward, t.inverse))),
        }
    }
}

/// A shape in group space placed in render space by the group's placement.
fn in_render(group: &Placement, s: &PlacedShape) -> PlacedShape {
    let placement = match &s.placement {
        None => *group,
        Some(m) => Placement::new(
            group.render_from_object * m.render_from_object,
            m.object_from_render * group.object_from_render,
        ),
    };
    PlacedShape {
        shape: s.shape.clone(),
        placement: Some(Box::new(placement)),
    }
}

/// A group leaf as a [`SphereLeaf`]: a sphere with no placement, with no conditions
/// (`unconstrained`) or conditions that are one list of inside tests (`flat`).
fn sphere_leaf(
    shape: &PlacedShape,
    unconstrained: bool,
    flat: Option<&[(InsideTest, bool)]>,
) -> Option<SphereLeaf> {
    let Shape::Sphere(sphere) = (shape.placement.is_none()).then_some(&shape.shape)? else {
        return None;
    };
    let (mut spheres, mut others) = (Vec::new(), Vec::new());
    match flat {
        None if unconstrained => {}
        None => return None,
        Some(list) => {
            for (test, want) in list {
                match test {
                    InsideTest::Sphere(s) => spheres.push((*s, *want)),
                    _ => others.push((test.clone(), *want)),
                }
            }
        }
    }
    Some(SphereLeaf::new(sphere.prepared(), spheres, others))
}

/// A group member's primitive, whether its own solid is wanted inside, its hidden ray kinds
/// and its conditions as one list of literals (see [`MemberLiterals`]).
type MemberConditions = (u32, bool, u8, Option<Vec<(PlacedShape, bool)>>);

/// Whether `lower` bakes the shape of a leaf with this transform into render space (no placement).
fn bakes(shape: &desc::Shape, m: &DAffine3) -> bool {
    match shape {
        desc::Shape::Sphere { .. }
        | desc::Shape::Cylinder { .. }
        | desc::Shape::Cone { .. }
        | desc::Shape::Disc { .. } => similarity_scale(m).is_some(),
        desc::Shape::Box { .. } => is_axis_scale(m),
        desc::Shape::Plane { .. }
        | desc::Shape::Triangle { .. }
        | desc::Shape::SmoothTriangle { .. }
        | desc::Shape::Polygon { .. }
        | desc::Shape::Quadric { .. }
        | desc::Shape::Unsupported(_) => true,
        desc::Shape::Torus { .. }
        | desc::Shape::Mesh(_)
        | desc::Shape::Poly(_)
        | desc::Shape::Glyph { .. } => false,
        desc::Shape::Csg { .. } => true,
    }
}

/// Whether an object, its CSG children and clip objects all bake into render space.
fn all_bake(o: &desc::Object) -> bool {
    let own = match &o.shape {
        desc::Shape::Csg { children, .. } => children.iter().all(all_bake),
        s => bakes(s, &o.transform.forward),
    };
    own && o.clipped_by.iter().all(all_bake)
}

/// Whether the leaves of a top-level CSG object can be tested as one [`CsgGroup`]: no bounds
/// anywhere in it (a kept bound is per leaf), and leaves whose probes leave the hit's normal to
/// the primitive's finish (so that probe and finish may run in different spaces).
fn groupable(obj: &desc::Object) -> bool {
    fn tree(o: &desc::Object) -> bool {
        o.bounded_by.is_empty()
            && match &o.shape {
                desc::Shape::Csg { children, .. } => children.iter().all(tree),
                desc::Shape::Sphere { .. }
                | desc::Shape::Box { .. }
                | desc::Shape::Cylinder { .. }
                | desc::Shape::Cone { .. }
                | desc::Shape::Plane { .. } => true,
                _ => false,
            }
    }
    matches!(obj.shape, desc::Shape::Csg { .. }) && tree(obj)
}

impl Lowerer<'_> {
    fn finish(mut self) -> Geometry {
        let mut boxes = Vec::new();
        let mut grouped = vec![None; self.geo.prims.len()];
        for (k, g) in self.geo.groups.iter().enumerate() {
            for m in &g.members {
                grouped[m.prim as usize] = Some(k);
            }
        }
        for (i, group) in grouped.into_iter().enumerate() {
            let (item, bounds) = match group {
                None => (i as u32, self.prim_bounds(i)),
                // A group takes the place of its first leaf.
                Some(k) if self.geo.groups[k].members[0].prim == i as u32 => {
                    (k as u32 | Geometry::GROUP, self.group_bounds(k))
                }
                Some(_) => continue,
            };
            match bounds {
                Some(b) if b.is_empty() => {}
                Some(b) if b.is_finite() => {
                    self.geo.bounded.push(item);
                    boxes.push(b);
                }
                _ => self.geo.unbounded.push(item),
            }
        }
        if self.geo.bounded.len() <= DIRECT_MAX {
            self.geo.flat = Some(Flat::new(&self.geo, &boxes));
        } else {
            self.geo.planes = crate::render::planes::PlainPlanes::new(&self.geo);
        }
        let boxes: Vec<accel::Aabb> = boxes
            .iter()
            .map(|b| accel::Aabb::new(b.min, b.max))
            .collect();
        // Leaves of plain spheres are tested in blocks of four: bigger leaves cost little there.
        let leaf = crate::render::csg::leaf_size(&self.geo)
            .unwrap_or_else(|| crate::render::sphere_block::SphereLeaves::leaf_size(&self.geo));
        self.geo.bvh = accel::Bvh::build_with_leaf(&boxes, leaf);
        self.geo.sphere_leaves = crate::render::sphere_block::SphereLeaves::build(&self.geo);
        self.geo
    }

    /// World bounds of a primitive, tightened by the solids its hits must lie inside.
    fn prim_bounds(&self, i: usize) -> Option<Aabb> {
        let p = &self.geo.prims[i];
        self.leaf_bounds(&p.shape, p.constraint)
    }

    /// Render-space bounds of group `k`: its leaves' bounds in group space, placed, each cut by
    /// the render-space bounds of the spheres its hits must lie in (a rotated box's placed
    /// bounds are up to 1.7 times as wide as the box; a sphere's are exact under any placement).
    fn group_bounds(&self, k: usize) -> Option<Aabb> {
        let g = &self.geo.groups[k];
        let mut acc = Aabb::EMPTY;
        for m in &g.members {
            let b = self.leaf_bounds(&m.shape, m.constraint)?;
            if b.is_empty() {
                continue;
            }
            let Some(pl) = &g.placement else {
                acc = acc.union(b);
                continue;
            };
            let mut placed = b.transformed(&pl.render_from_object);
            let own = std::iter::once((&m.shape, true));
            let wanted = m
                .constraint
                .map(|c| self.geo.constraints[c as usize].as_slice())
                .unwrap_or(&[])
                .iter()
                .filter_map(|&(s, want)| match &self.geo.solids[s as usize] {
                    Solid::Shape { shape, inverted } => Some((shape, want != *inverted)),
                    _ => None,
                });
            for (shape, inside) in own.chain(wanted) {
                if let (true, None, Shape::Sphere(s)) = (inside, &shape.placement, &shape.shape) {
                    placed = placed.intersection(placed_sphere_bounds(s, &pl.render_from_object));
                }
            }
            acc = acc.union(placed);
        }
        Some(acc)
    }

    /// Bounds of a shape, tightened by the solids (in the same space) its hits must lie inside.
    fn leaf_bounds(&self, shape: &PlacedShape, constraint: Option<u32>) -> Option<Aabb> {
        let mut b = shape.bounds();
        if let Some(c) = constraint {
            for &(s, want) in &self.geo.constraints[c as usize] {
                if want && let Some(sb) = self.solid_bounds(s) {
                    b = Some(b.map_or(sb, |b| b.intersection(sb)));
                }
            }
        }
        b
    }

    fn solid_bounds(&self, s: u32) -> Option<Aabb> {
        match &self.geo.solids[s as usize] {
            Solid::Shape { shape, inverted } => {
                if *inverted {
                    None
                } else {
                    shape.bounds()
                }
            }
            Solid::All(v) => v
                .iter()
                .filter_map(|&c| self.solid_bounds(c))
                .reduce(Aabb::intersection),
            Solid::Any(v) => {
                let mut acc = Aabb::EMPTY;
                for &c in v {
                    acc = acc.union(self.solid_bounds(c)?);
                }
                Some(acc)
            }
        }
    }

    fn top_level(&mut self, obj: &desc::Object, options: &LowerOptions, looks_like: bool) {
        let mut flags = desc::ObjectFlags::default();
        if looks_like {
            flags.no_shadow = true;
        }
        let inherited = Inherited {
            texture: None,
            interior_texture: None,
            interior: None,
            flags,
            bound: None,
            uv_mapping: false,
        };
        // POV-Ray never removes the bound of a poly or quadric (they have no box of their own).
        let simple = !matches!(
            obj.shape,
            desc::Shape::Csg { .. } | desc::Shape::Poly(_) | desc::Shape::Quadric { .. }
        );
        let drop_bounds = simple && options.remove_bounds;
        if drop_bounds && !obj.bounded_by.is_empty() {
            self.report.warn(
                obj.span,
                "bounded_by on a simple object is removed (Remove_Bounds)",
            );
        }
        let Some(built) = self.build(obj, false) else {
            return;
        };
        let interior = self.interior_of(obj, &inherited);
        self.geo.containers.push((built.solid, interior));
        let first_prim = self.geo.prims.len();
        if !groupable(obj) {
            self.emit(
                obj,
                &built,
                &[],
                false,
                &inherited,
                drop_bounds,
                Some(interior),
            );
            self.cull_by_bounds(obj, first_prim);
            return;
        }
        // Render space when every leaf bakes there (nothing to map), else the object's own space,
        // where its leaves share one placement.
        let space = (!all_bake(obj) && !obj.transform.is_identity()).then_some(obj.transform);
        self.space = space;
        let built = match space {
            Some(_) => self.build(obj, false),
            None => Some(built),
        };
        if let Some(built) = built {
            self.emit(obj, &built, &[], false, &inherited, false, Some(interior));
        }
        self.space = None;
        self.group(first_prim, space);
    }

    /// Makes the primitives from `first` on (the leaves of one top-level object, lowered in
    /// `space`) a [`CsgGroup`]: their shapes and conditions move to the group's members, and
    /// each primitive keeps its shape placed in render space for the hit's normal.
    fn group(&mut self, first: usize, space: Option<Transform>) {
        if first == self.geo.prims.len() {
            return;
        }
        let placement = space.map(|t| Placement::new(t.forward, t.inverse));
        let mut members = Vec::new();
        // Each member's conditions as one list of literals, for the group's interval plan.
        let mut literals: Vec<MemberConditions> = Vec::new();
        for i in first..self.geo.prims.len() {
            let p = &self.geo.prims[i];
            // Padded far beyond the rounding of a hit point (the BVH's f32 boxes, which culled
            // these leaves before, are padded by about 1e-7 too).
            let bounds = self.leaf_bounds(&p.shape, p.constraint);
            if bounds.is_some_and(|b| b.is_empty()) {
                // Never hit: left out of the group, the primitive is dropped with the others
                // whose bounds are empty.
                continue;
            }
            let bounds = bounds
                .filter(|b| b.is_finite())
                .map(crate::render::flat::pad);
            let flat = p.constraint.and_then(|c| {
                let mut out = Vec::new();
                self.geo.constraints[c as usize]
                    .iter()
                    .all(|&(s, want)| self.flatten(s, want, &mut out))
                    .then_some(out)
            });
            literals.push((
                i as u32,
                !p.flags.inverted,
                crate::render::flat::hidden_mask(p),
                flat.clone(),
            ));
            let flat = flat.map(|list| {
                let mut tests: Vec<(InsideTest, bool)> = list
                    .iter()
                    .map(|(s, want)| (InsideTest::new(s), *want))
                    .collect();
                tests.sort_by_key(|(t, _)| t.cost());
                tests
            });
            let sphere = sphere_leaf(&p.shape, p.constraint.is_none(), flat.as_deref());
            let p = &mut self.geo.prims[i];
            members.push(GroupMember {
                prim: i as u32,
                shape: p.shape.clone(),
                constraint: p.constraint.take(),
                flat,
                bounds,
                sphere,
            });
            if let Some(g) = &placement {
                p.shape = in_render(g, &p.shape);
            }
        }
        if members.is_empty() {
            return;
        }
        let bounds = members
            .iter()
            .map(|m| m.bounds)
            .try_fold(Aabb::EMPTY, |acc, b| Some(acc.union(b?)));
        // A leaf whose box is the group's needs no test of its own.
        for m in &mut members {
            if m.bounds == bounds {
                m.bounds = None;
            }
        }
        let plan = {
            let described: Vec<MemberLiterals> = members
                .iter()
                .zip(&literals)
                .map(|(m, (prim, want, hidden, conditions))| MemberLiterals {
                    prim: *prim,
                    shape: &m.shape,
                    want: *want,
                    hidden: *hidden,
                    conditions: conditions.as_deref(),
                })
                .collect();
            IntervalPlan::new(&described)
        };
        let ball = plan
            .as_ref()
            .and_then(|p| p.inside_sphere())
            .and_then(|s| Ball::new(s.center, s.r2, placement.as_ref()));
        self.geo.groups.push(CsgGroup {
            placement,
            members,
            bounds,
            plan,
            ball,
        });
    }

    /// Appends to `out` the shapes whose inside tests say whether `inside(s, p) == want`, when
    /// that is a conjunction of them; `false` when it is not.
    fn flatten(&self, s: u32, want: bool, out: &mut Vec<(PlacedShape, bool)>) -> bool {
        match &self.geo.solids[s as usize] {
            Solid::Shape { shape, inverted } => {
                out.push((shape.clone(), want != *inverted));
                true
            }
            Solid::All(v) if want => v.iter().all(|&c| self.flatten(c, true, out)),
            Solid::Any(v) if !want => v.iter().all(|&c| self.flatten(c, false, out)),
            _ => false,
        }
    }

    /// An object's transform relative to the space leaves are built in.
    fn local(&self, t: &Transform) -> Transform {
        match &self.space {
            None => *t,
            Some(g) if t == g => Transform::IDENTITY,
            Some(g) => t.then(&g.inverted()),
        }
    }

    /// POV-Ray gives a top-level object the box of its `bounded_by` objects when that box has the
    /// smaller volume, and keeps it when Remove_Bounds drops the bound itself; every ray is then
    /// first tested against that box (up to its current nearest hit). A bound smaller than the
    /// object therefore culls the rays that miss it, though hits outside it are kept. Recorded
    /// only where the box can cull, so other objects pay nothing.
    fn cull_by_bounds(&mut self, obj: &desc::Object, first_prim: usize) {
        if obj.bounded_by.is_empty() || first_prim == self.geo.prims.len() {
            return;
        }
        let mut bound_box: Option<Aabb> = None;
        for b in &obj.bounded_by {
            if b.flags.inverse {
                continue;
            }
            let Some(built) = self.build(b, false) else {
                continue;
            };
            if let Some(bb) = self.solid_bounds(built.solid) {
                bound_box = Some(bound_box.map_or(bb, |a| a.intersection(bb)));
            }
        }
        let Some(bound_box) = bound_box.filter(|b| b.is_finite()) else {
            return;
        };
        let mut object_box = Some(Aabb::EMPTY);
        for i in first_prim..self.geo.prims.len() {
            object_box = match (object_box, self.prim_bounds(i)) {
                (Some(acc), Some(b)) if b.is_finite() => Some(acc.union(b)),
                _ => None,
            };
        }
        let volume = |b: &Aabb| {
            if b.is_empty() {
                0.0
            } else {
                let d = b.max - b.min;
                d.x * d.y * d.z
            }
        };
        let smaller = object_box.is_none_or(|o| volume(&bound_box) < volume(&o));
        let contained = object_box
            .is_some_and(|o| o.min.cmpge(bound_box.min).all() && o.max.cmple(bound_box.max).all());
        if !smaller || contained {
            return;
        }
        self.geo.cull_boxes.push(bound_box);
        let c = (self.geo.cull_boxes.len() - 1) as u32;
        for p in &mut self.geo.prims[first_prim..] {
            p.cull_box = Some(c);
        }
    }

    fn interior_of(&mut self, obj: &desc::Object, inh: &Inherited) -> u32 {
        let hollow = obj.flags.hollow.or(inh.flags.hollow).unwrap_or(false);
        match (&obj.interior, inh.interior) {
            (Some(i), _) => self.mats.interior(i, hollow, obj.span, self.report),
            (None, Some(k)) => {
                if obj
                    .flags
                    .hollow
                    .is_some_and(|h| h != self.mats.interiors[k as usize].hollow)
                {
                    let mut copy = self.mats.interiors[k as usize].clone();
                    copy.hollow = hollow;
                    self.mats.interiors.push(copy);
                    (self.mats.interiors.len() - 1) as u32
                } else {
                    k
                }
            }
            (None, None) => {
                self.mats
                    .interior(&desc::Interior::default(), hollow, obj.span, self.report)
            }
        }
    }

    fn push_solid(&mut self, s: Solid) -> u32 {
        self.geo.solids.push(s);
        (self.geo.solids.len() - 1) as u32
    }

    /// The normalized operation and per-child extra inversion of a CSG node under inversion `inv`.
    fn normalized(op: CsgOp, inv: bool, n: usize) -> (Op, Vec<bool>) {
        let (op, pushes): (Op, Vec<bool>) = match op {
            CsgOp::Union => (Op::Union, vec![false; n]),
            CsgOp::Merge => (Op::Merge, vec![false; n]),
            CsgOp::Intersection => (Op::Intersection, vec![false; n]),
            CsgOp::Difference => (Op::Intersection, (0..n).map(|k| k > 0).collect()),
        };
        if !inv {
            return (op, pushes);
        }
        let dual = match op {
            Op::Union | Op::Merge => Op::Intersection,
            Op::Intersection => Op::Merge,
        };
        (dual, pushes.into_iter().map(|p| !p).collect())
    }

    /// Builds the solids of an object (for inside tests); `None` if it has no renderable shape.
    fn build(&mut self, obj: &desc::Object, push: bool) -> Option<Built> {
        let inv = push != obj.flags.inverse;
        let (own, children) = match &obj.shape {
            desc::Shape::Csg { op, children } => {
                let (op, pushes) = Self::normalized(*op, inv, children.len());
                let mut built = Vec::new();
                let mut ids = Vec::new();
                for (c, p) in children.iter().zip(pushes) {
                    match self.build(c, p) {
                        Some(b) => {
                            ids.push(b.solid);
                            built.push(b);
                        }
                        // An unrenderable child still takes part in the set operation as empty.
                        None => {
                            // Empty (never inside), or everything when inverted.
                            let s = if p != c.flags.inverse {
                                Solid::All(Vec::new())
                            } else {
                                Solid::Any(Vec::new())
                            };
                            let s = self.push_solid(s);
                            ids.push(s);
                            built.push(Built {
                                solid: s,
                                children: Vec::new(),
                            });
                        }
                    }
                }
                let s = match op {
                    Op::Union | Op::Merge => Solid::Any(ids),
                    Op::Intersection => Solid::All(ids),
                };
                (self.push_solid(s), built)
            }
            _ => {
                let shape = self.shape(obj)?;
                (
                    self.push_solid(Solid::Shape {
                        shape,
                        inverted: inv,
                    }),
                    Vec::new(),
                )
            }
        };
        let solid = if obj.clipped_by.is_empty() {
            own
        } else {
            let mut all = vec![own];
            for c in &obj.clipped_by {
                if let Some(b) = self.build(c, false) {
                    all.push(b.solid);
                }
            }
            self.push_solid(Solid::All(all))
        };
        Some(Built { solid, children })
    }

    /// Emits primitives for an object whose solids are `built`.
    #[allow(clippy::too_many_arguments)]
    fn emit(
        &mut self,
        obj: &desc::Object,
        built: &Built,
        conds: &[Condition],
        push: bool,
        inh: &Inherited,
        drop_bounds: bool,
        own_interior: Option<u32>,
    ) {
        let inv = push != obj.flags.inverse;
        let mut conds = conds.to_vec();
        // The clip solids were built in `build`: the parts after the object's own solid.
        if !obj.clipped_by.is_empty()
            && let Solid::All(parts) = &self.geo.solids[built.solid as usize]
        {
            for &s in &parts[1..] {
                conds.push((s, true));
            }
        }
        let f = obj.flags;
        let flags = desc::ObjectFlags {
            no_shadow: f.no_shadow || inh.flags.no_shadow,
            no_image: f.no_image || inh.flags.no_image,
            no_reflection: f.no_reflection || inh.flags.no_reflection,
            double_illuminate: f.double_illuminate || inh.flags.double_illuminate,
            hollow: f.hollow.or(inh.flags.hollow),
            inverse: inv,
            sturm: f.sturm,
        };
        let mut bound = inh.bound;
        if !drop_bounds && !obj.bounded_by.is_empty() {
            let mut parts: Vec<u32> = obj
                .bounded_by
                .iter()
                .filter_map(|b| self.build(b, false))
                .map(|b| b.solid)
                .collect();
            if let Some(outer) = bound {
                parts.push(outer);
            }
            bound = Some(self.push_solid(Solid::All(parts)));
        }
        let interior = match own_interior {
            Some(k) => k,
            None => self.interior_of(obj, inh),
        };
        let inh = Inherited {
            texture: obj.texture.as_ref().or(inh.texture),
            interior_texture: obj.interior_texture.as_ref().or(inh.interior_texture),
            interior: Some(interior),
            flags,
            bound,
            uv_mapping: if obj.texture.is_some() {
                obj.uv_mapping
            } else {
                obj.uv_mapping || inh.uv_mapping
            },
        };
        match &obj.shape {
            desc::Shape::Csg { op, children } => {
                self.csg = true;
                let (op, pushes) = Self::normalized(*op, inv, children.len());
                for (k, (child, p)) in children.iter().zip(pushes).enumerate() {
                    let mut cc = conds.clone();
                    match op {
                        Op::Union => {}
                        Op::Merge => cc.extend(
                            built
                                .children
                                .iter()
                                .enumerate()
                                .filter(|(j, _)| *j != k)
                                .map(|(_, b)| (b.solid, false)),
                        ),
                        Op::Intersection => cc.extend(
                            built
                                .children
                                .iter()
                                .enumerate()
                                .filter(|(j, _)| *j != k)
                                .map(|(_, b)| (b.solid, true)),
                        ),
                    }
                    self.emit(child, &built.children[k], &cc, p, &inh, false, None);
                }
            }
            desc::Shape::Unsupported(_) => {}
            _ => {
                let Some(Solid::Shape { shape, .. }) = self.leaf_solid(built).cloned() else {
                    return;
                };
                let texture = match inh.texture {
                    Some(t) => self.mats.texture(t, None, self.report),
                    None => *self
                        .default_texture
                        .get_or_insert_with(|| self.mats.default_texture(self.report)),
                };
                let interior_texture = inh
                    .interior_texture
                    .map(|t| self.mats.texture(t, None, self.report));
                let constraint = if conds.is_empty() {
                    None
                } else {
                    self.csg = true;
                    self.geo.constraints.push(conds);
                    Some((self.geo.constraints.len() - 1) as u32)
                };
                // Surface uv coordinates need the shape in its own space (baking a rotation or
                // translation into the shape would lose them).
                let uv = inh.uv_mapping
                    || self.mats.texture_uses_uv(texture)
                    || interior_texture.is_some_and(|t| self.mats.texture_uses_uv(t));
                let shape = if uv && shape.placement.is_none() {
                    super::uv::unbaked(obj, &self.local(&obj.transform)).unwrap_or(shape)
                } else {
                    shape
                };
                let shape = match shape.shape {
                    Shape::Mesh { mesh, .. } => {
                        let (textures, corners) = self.mesh_textures(obj);
                        PlacedShape {
                            shape: Shape::Mesh {
                                mesh,
                                textures,
                                corners,
                            },
                            placement: shape.placement,
                        }
                    }
                    _ => shape,
                };
                self.geo.prims.push(Primitive {
                    shape,
                    texture,
                    interior_texture,
                    interior,
                    flags: PrimFlags {
                        no_shadow: flags.no_shadow,
                        no_image: flags.no_image,
                        no_reflection: flags.no_reflection,
                        double_illuminate: flags.double_illuminate,
                        inverted: inv,
                        uv_mapping: inh.uv_mapping,
                    },
                    constraint,
                    bound,
                    cull_box: None,
                });
            }
        }
    }

    /// The shape solid of a leaf (under its clip wrapper, if any).
    fn leaf_solid(&self, built: &Built) -> Option<&Solid> {
        match &self.geo.solids[built.solid as usize] {
            s @ Solid::Shape { .. } => Some(s),
            Solid::All(parts) => parts.first().map(|&p| &self.geo.solids[p as usize]),
            _ => None,
        }
    }

    /// The scene textures of a mesh's texture slots, and its faces with a texture per corner
    /// (their slots follow the textures', in face order: see [`mesh_accel`]).
    fn mesh_textures(&mut self, obj: &desc::Object) -> (Arc<[u32]>, Arc<[CornerTextures]>) {
        let desc::Shape::Mesh(m) = &obj.shape else {
            return (Arc::from(Vec::new()), Arc::from(Vec::new()));
        };
        let post = (!obj.transform.is_identity()).then_some(obj.transform);
        let textures: Vec<u32> = m
            .textures
            .iter()
            .map(|t| self.mats.texture(t, post.as_ref(), self.report))
            .collect();
        let corners: Vec<CornerTextures> = (0..m.triangle_count())
            .filter_map(|i| m.face(i))
            .filter_map(|f| Some((f.textures.filter(|t| !single(t))?, f.vertices)))
            .map(|(t, v)| CornerTextures {
                textures: t.map(|k| textures.get(k as usize).copied().unwrap_or(0)),
                vertices: v.map(|k| m.vertices.get(k as usize).copied().unwrap_or_default()),
            })
            .collect();
        (textures.into(), corners.into())
    }

    /// The render shape of a leaf object, with its placement baked where the shape allows it.
    fn shape(&mut self, obj: &desc::Object) -> Option<PlacedShape> {
        let t = &self.local(&obj.transform);
        let m = &t.forward;
        let sim = similarity_scale(m);
        let bake = |s: Shape| {
            Some(PlacedShape {
                shape: s,
                placement: None,
            })
        };
        match &obj.shape {
            desc::Shape::Sphere { center, radius } => {
                let s = Sphere {
                    center: *center,
                    radius: radius.abs(),
                };
                match sim {
                    Some(k) => bake(Shape::Sphere(Sphere {
                        center: t.point(s.center),
                        radius: s.radius * k,
                    })),
                    None => Some(placed(Shape::Sphere(s), t)),
                }
            }
            desc::Shape::Plane { normal, distance } => {
                let n = normal.try_normalize()?;
                let p0 = t.point(n * *distance);
                let nw = t.normal(n).try_normalize()?;
                bake(Shape::Plane {
                    normal: nw,
                    distance: nw.dot(p0),
                })
            }
            desc::Shape::Box { min, max } => {
                if is_axis_scale(m) {
                    let (a, b) = (t.point(*min), t.point(*max));
                    bake(Shape::Box(BoxShape {
                        min: a.min(b),
                        max: a.max(b),
                    }))
                } else {
                    Some(placed(
                        Shape::Box(BoxShape {
                            min: min.min(*max),
                            max: min.max(*max),
                        }),
                        t,
                    ))
                }
            }
            desc::Shape::Cylinder {
                base,
                cap,
                radius,
                open,
            } => Self::cone(t, *base, *radius, *cap, *radius, *open, sim),
            desc::Shape::Cone {
                base,
                base_radius,
                cap,
                cap_radius,
                open,
            } => Self::cone(t, *base, *base_radius, *cap, *cap_radius, *open, sim),
            desc::Shape::Torus { major, minor } => Some(placed(
                Shape::Torus(Torus {
                    major: *major,
                    minor: minor.abs(),
                }),
                t,
            )),
            desc::Shape::Disc {
                center,
                normal,
                radius,
                hole_radius,
            } => {
                let n = normal.try_normalize()?;
                match sim {
                    Some(k) => bake(Shape::Disc(Disc {
                        center: t.point(*center),
                        normal: t.normal(n).try_normalize()?,
                        radius: radius * k,
                        hole_radius: hole_radius * k,
                    })),
                    None => Some(placed(
                        Shape::Disc(Disc {
                            center: *center,
                            normal: n,
                            radius: *radius,
                            hole_radius: *hole_radius,
                        }),
                        t,
                    )),
                }
            }
            desc::Shape::Triangle { points } => bake(Shape::Triangle(Triangle {
                points: points.map(|p| t.point(p)),
            })),
            desc::Shape::SmoothTriangle { points, normals } => {
                bake(Shape::SmoothTriangle(SmoothTriangle {
                    tri: Triangle {
                        points: points.map(|p| t.point(p)),
                    },
                    // POV-Ray normalizes the vertex normals (when parsed and when transformed).
                    normals: normals.map(|n| unit_or_x(t.normal(unit_or_x(n)))),
                }))
            }
            desc::Shape::Polygon { points } => {
                let pts: Vec<DVec3> = points.iter().map(|p| t.point(*p)).collect();
                match Polygon::new(&pts) {
                    Some(p) => bake(Shape::Polygon(p)),
                    None => None,
                }
            }
            desc::Shape::Mesh(mesh) => {
                let key = Arc::as_ptr(mesh);
                let accel = match self.meshes.get(&key) {
                    Some(a) => a.clone(),
                    None => {
                        let a = Arc::new(mesh_accel(mesh));
                        self.meshes.insert(key, a.clone());
                        a
                    }
                };
                Some(placed(
                    Shape::Mesh {
                        mesh: accel,
                        textures: Arc::from(Vec::new()),
                        corners: Arc::from(Vec::new()),
                    },
                    t,
                ))
            }
            desc::Shape::Quadric {
                square,
                mixed,
                linear,
                constant,
            } => {
                let q = Quadric::new(*square, *mixed, *linear, *constant);
                // POV-Ray transforms the coefficients themselves; so do we.
                let q = if t.is_identity() {
                    q
                } else {
                    q.transformed(&t.inverse)
                };
                bake(Shape::Quadric(Arc::new(q)))
            }
            desc::Shape::Poly(p) => Some(placed(Shape::Poly(Arc::new(Poly::new(p)?)), t)),
            desc::Shape::Glyph { outline, depth } => Some(placed(
                Shape::Glyph(Glyph {
                    outline: outline.clone(),
                    depth: *depth,
                }),
                t,
            )),
            desc::Shape::Unsupported(u) => {
                self.report.node(u);
                None
            }
            desc::Shape::Csg { .. } => None,
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn cone(
        t: &Transform,
        base: DVec3,
        r0: f64,
        cap: DVec3,
        r1: f64,
        open: bool,
        sim: Option<f64>,
    ) -> Option<PlacedShape> {
        match sim {
            Some(k) => Some(PlacedShape {
                shape: Shape::Cone(Cone::new(
                    t.point(base),
                    r0 * k,
                    t.point(cap),
                    r1 * k,
                    open,
                )?),
                placement: None,
            }),
            None => Some(placed(Shape::Cone(Cone::new(base, r0, cap, r1, open)?), t)),
        }
    }
}

/// A unit vector; POV-Ray replaces zero normals by `<1,0,0>`.
fn unit_or_x(n: DVec3) -> DVec3 {
    n.try_normalize().unwrap_or(DVec3::X)
}

/// Whether a face's three texture slots are one texture.
fn single(t: &[u32; 3]) -> bool {
    t[0] == t[1] && t[1] == t[2]
}

fn mesh_accel(m: &desc::Mesh) -> MeshAccel {
    let normals = || m.normals.iter().map(|&n| unit_or_x(n)).collect();
    // A bare mesh2 (the common big mesh) is built from the description's arrays, not a copy.
    let ix = &m.indexed;
    if m.faces.is_empty()
        && ix.normals == desc::IndexTriples::None
        && ix.uvs == desc::IndexTriples::None
        && ix.textures.is_empty()
    {
        return MeshAccel::from_triples(
            &m.vertices,
            &ix.vertices,
            normals(),
            m.uvs.clone(),
            m.inside_vector,
        );
    }
    // Streamed: no per-face list is built between the description and the mesh. Faces with a
    // texture per corner get slots after the mesh's textures, one each, in face order.
    let mut next_corner = m.textures.len() as u32;
    let faces = (0..m.triangle_count())
        .filter_map(|i| m.face(i))
        .map(move |f| MeshFace {
            vertices: f.vertices,
            normals: f.normals,
            uvs: f.uvs,
            texture: f.textures.map(|t| {
                if single(&t) {
                    t[0]
                } else {
                    next_corner += 1;
                    next_corner - 1
                }
            }),
        });
    MeshAccel::new(
        &m.vertices,
        normals(),
        m.uvs.clone(),
        faces,
        m.inside_vector,
    )
}

/// The bounds of sphere `s` placed by `m`: an ellipsoid centred at `m(centre)` whose extent along
/// render axis `i` is the radius times the length of row `i` of `m`'s linear part (exact),
/// widened by a relative 1e-9 for the rounding of the placed points.
fn placed_sphere_bounds(s: &Sphere, m: &DAffine3) -> Aabb {
    let rows = m.matrix3.transpose();
    let half = DVec3::new(
        rows.x_axis.length(),
        rows.y_axis.length(),
        rows.z_axis.length(),
    ) * s.radius.abs();
    let c = m.transform_point3(s.center);
    let pad = half * 1e-9 + c.abs() * 1e-12;
    Aabb::new(c - half - pad, c + half + pad)
}
