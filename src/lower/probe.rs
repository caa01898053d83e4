//! Geometry queries on one object for the interpreter: `trace()`, `inside()`, `min_extent()` and
//! `max_extent()`.
//!
//! `trace` and `inside` lower the object alone (with the renderer's own shapes and CSG conditions)
//! and ask the resulting geometry; the extents follow POV-Ray's bounding-box rules, which are looser
//! than the render bounds (transformed boxes of the unit shapes, `f32` storage, CSG and
//! `clipped_by`/`bounded_by` rules), so they are computed here on the description.

use super::objects::{is_axis_scale, similarity_scale};
use glam::{DAffine3, DVec3};

use super::materials::Materials;
use super::{LowerOptions, Report, objects};
use crate::desc::{self, CsgOp, SceneDesc, Transform, Unsupported};
use crate::render::csg::RayKind;
use crate::render::ray::Ray;
use crate::render::scene::{Features, Geometry};
use crate::render::shapes::Shape;

/// POV-Ray's smallest accepted intersection depth (`MIN_ISECT_DEPTH`).
const MIN_ISECT_DEPTH: f64 = 1.0e-4;

/// One object lowered for `trace()` and `inside()` queries.
pub struct Probe {
    geometry: Geometry,
    /// The object's top-level solid (with its clip objects), if it has a renderable shape.
    solid: Option<u32>,
}

/// The result of a successful `trace()`: the intersection point and the surface normal there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceHit {
    pub point: DVec3,
    /// Unit normal, pointing out of the object (flipped for `inverse` objects), as POV-Ray reports it.
    pub normal: DVec3,
}

impl Probe {
    /// Lowers `obj` alone. Fails with the first shape the renderer cannot represent (the answers
    /// would be wrong without it).
    pub fn new(obj: &desc::Object) -> Result<Probe, Unsupported> {
        if let Some(u) = unsupported_shape(obj) {
            return Err(u.clone());
        }
        let scene = SceneDesc {
            objects: vec![obj.clone()],
            ..SceneDesc::default()
        };
        let mut report = Report {
            diags: Vec::new(),
            strict: false,
        };
        let mut mats = Materials::default();
        let mut features = Features::default();
        // Bounds are still in place while POV-Ray parses (they are removed after parsing).
        let options = LowerOptions {
            strict: false,
            remove_bounds: false,
            quick_colors: false,
        };
        let geometry =
            objects::lower_objects(&scene, &options, &mut report, &mut mats, &mut features);
        let solid = geometry.containers.first().map(|&(s, _)| s);
        Ok(Probe { geometry, solid })
    }

    /// The nearest intersection of the ray `origin + t·dir` (`dir` is normalized first) with the
    /// object, POV-Ray's `trace()`; `None` on a miss or for a zero direction.
    pub fn trace(&self, origin: DVec3, dir: DVec3) -> Option<TraceHit> {
        let dir = dir.try_normalize()?;
        if !origin.is_finite() {
            return None;
        }
        let ray = Ray::new(origin, dir);
        let hit = self
            .geometry
            .closest(&ray, MIN_ISECT_DEPTH, f64::INFINITY, RayKind::Any)?;
        let n = match (
            hit.shape.shading,
            &self.geometry.prims[hit.prim as usize].shape.shape,
        ) {
            (Some(n), _) => n,
            // POV-Ray's triangle normal is (P1 - P2) × (P3 - P2), the opposite of the renderer's
            // (which shading does not care about, but trace() reports it).
            (None, Shape::Triangle(_) | Shape::Mesh { .. }) => DVec3::ZERO - hit.shape.normal,
            (None, _) => hit.shape.normal,
        };
        Some(TraceHit {
            point: ray.at(hit.shape.t),
            normal: n.try_normalize().unwrap_or(DVec3::ZERO),
        })
    }

    /// Whether `p` is inside the object (and all its clip objects), POV-Ray's `inside()`.
    pub fn inside(&self, p: DVec3) -> bool {
        self.solid.is_some_and(|s| self.geometry.inside(s, p))
    }
}

/// A pigment lowered for `function { pigment { ... } }` called from the scene language.
#[derive(Debug, Clone, PartialEq)]
pub struct PigmentProbe {
    pigment: crate::render::texture::Pigment,
}

impl PigmentProbe {
    /// Lowers a pigment with the default global settings; fails with the first part the renderer
    /// cannot evaluate.
    pub fn new(p: &desc::Pigment) -> Result<PigmentProbe, String> {
        Self::with_globals(p, &desc::GlobalSettings::default())
    }

    /// Lowers a pigment under `global`'s `noise_generator` and `number_of_waves`.
    pub fn with_globals(
        p: &desc::Pigment,
        global: &desc::GlobalSettings,
    ) -> Result<PigmentProbe, String> {
        let mut report = Report {
            diags: Vec::new(),
            strict: true,
        };
        let mut mats = materials_under(global);
        let pigment = mats.pigment(p, None, &mut report);
        match report.diags.into_iter().find(|d| d.is_error()) {
            Some(d) => Err(d.message),
            None => Ok(PigmentProbe { pigment }),
        }
    }

    /// The colour at a point.
    pub fn eval(&self, p: DVec3) -> crate::color::Color {
        self.pigment.eval(p)
    }
}

/// The pattern of `function { pattern { ... } }`, lowered as a pigment's pattern is (placed by
/// `transform`, under `global`'s `noise_generator` and `number_of_waves`); fails with the first part
/// the renderer cannot evaluate.
pub fn pattern_function(
    p: &desc::Pattern,
    transform: &Transform,
    span: crate::diagnostics::Span,
    global: &desc::GlobalSettings,
) -> Result<crate::pattern::Pattern, String> {
    let mut report = Report {
        diags: Vec::new(),
        strict: true,
    };
    let mut mats = materials_under(global);
    let pattern = mats.pattern(p, transform, span, &mut report);
    match (report.diags.into_iter().find(|d| d.is_error()), pattern) {
        (None, Some(pattern)) => Ok(pattern),
        (Some(d), _) => Err(d.message),
        (None, None) => Err("unsupported: this pattern".into()),
    }
}

/// Whether an object is a surface without an inside (POV-Ray's patch objects: triangles, polygons,
/// meshes without `inside_vector`), for which `inside()` is an error.
pub fn is_patch(obj: &desc::Object) -> bool {
    match &obj.shape {
        desc::Shape::Triangle { .. }
        | desc::Shape::SmoothTriangle { .. }
        | desc::Shape::Polygon { .. } => true,
        desc::Shape::Mesh(m) => m.inside_vector.is_none(),
        _ => false,
    }
}

/// The first shape in the object (its children, clip and bound objects) that cannot be lowered.
fn unsupported_shape(obj: &desc::Object) -> Option<&Unsupported> {
    if let desc::Shape::Unsupported(u) = &obj.shape {
        return Some(u);
    }
    if let desc::Shape::Csg { children, .. } = &obj.shape
        && let Some(u) = children.iter().find_map(unsupported_shape)
    {
        return Some(u);
    }
    obj.clipped_by
        .iter()
        .chain(&obj.bounded_by)
        .find_map(unsupported_shape)
}

// ---------------------------------------------------------------- POV-Ray's bounding boxes

/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2.0e10;
/// POV-Ray's `CRITICAL_LENGTH`: CSG boxes larger than this become the huge box.
const CRITICAL_LENGTH: f64 = 1.0e6;
/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1.0e-10;
/// POV-Ray's `SMALL_TOLERANCE`.
const SMALL_TOLERANCE: f64 = 0.001;

/// A bounding box as POV-Ray stores it: lower-left corner and size in `f32`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BBox {
    lower_left: [f32; 3],
    size: [f32; 3],
}

impl BBox {
    /// `Make_BBox`: corner and size rounded to `f32` separately.
    fn make(ll: DVec3, size: DVec3) -> BBox {
        BBox {
            lower_left: [ll.x as f32, ll.y as f32, ll.z as f32],
            size: [size.x as f32, size.y as f32, size.z as f32],
        }
    }

    /// `Make_BBox_from_min_max` from `f64` corners: the size is taken in `f64`, then rounded.
    fn from_min_max(min: DVec3, max: DVec3) -> BBox {
        BBox::make(min, max - min)
    }

    /// The box of infinite objects.
    fn huge() -> BBox {
        BBox::make(DVec3::splat(-BOUND_HUGE / 2.0), DVec3::splat(BOUND_HUGE))
    }

    fn min(&self) -> DVec3 {
        DVec3::new(
            self.lower_left[0] as f64,
            self.lower_left[1] as f64,
            self.lower_left[2] as f64,
        )
    }

    /// The upper corner, added in `f32` as POV-Ray does.
    fn max(&self) -> DVec3 {
        DVec3::new(
            (self.lower_left[0] + self.size[0]) as f64,
            (self.lower_left[1] + self.size[1]) as f64,
            (self.lower_left[2] + self.size[2]) as f64,
        )
    }

    fn size(&self) -> DVec3 {
        DVec3::new(
            self.size[0] as f64,
            self.size[1] as f64,
            self.size[2] as f64,
        )
    }

    /// `BOUNDS_VOLUME` (a product in `f32`; negative for an empty box).
    fn volume(&self) -> f64 {
        (self.size[0] * self.size[1] * self.size[2]) as f64
    }

    /// `Recompute_BBox`: the box of the eight transformed corners, clipped to the huge box.
    fn transformed(&self, m: &DAffine3) -> BBox {
        if *m == DAffine3::IDENTITY {
            return *self;
        }
        let (ll, len) = (self.min(), self.size());
        let mut lo = DVec3::splat(BOUND_HUGE);
        let mut hi = DVec3::splat(-BOUND_HUGE);
        for i in 1..=8 {
            let mut c = ll;
            if i & 1 != 0 {
                c.x += len.x;
            }
            if i & 2 != 0 {
                c.y += len.y;
            }
            if i & 4 != 0 {
                c.z += len.z;
            }
            let c = m.transform_point3(c);
            lo = lo.min(c);
            hi = hi.max(c);
        }
        let lim = DVec3::splat(BOUND_HUGE / 2.0);
        BBox::from_min_max(lo.max(-lim), hi.min(lim))
    }
}

/// POV-Ray's bounding box of an object in world space, as `min_extent()` and `max_extent()` report
/// it; `Err` with the first shape whose box is not known.
pub fn bounding_box(obj: &desc::Object) -> Result<(DVec3, DVec3), Unsupported> {
    let b = object_box(obj, &DAffine3::IDENTITY)?;
    Ok((b.min(), b.max()))
}

/// The object's own transform: the part of its world transform below its parent's.
fn local(obj: &desc::Object, parent_inverse: &DAffine3) -> DAffine3 {
    *parent_inverse * obj.transform.forward
}

/// The box of `obj` in its parent's frame (`parent_inverse` maps world to that frame), after the
/// `bounded_by` and `clipped_by` rules of POV-Ray's object modifiers.
fn object_box(obj: &desc::Object, parent_inverse: &DAffine3) -> Result<BBox, Unsupported> {
    let m = local(obj, parent_inverse);
    let mut b = match &obj.shape {
        desc::Shape::Csg { op, children } => {
            // Children are combined in the CSG's own frame; its own transforms then move that box.
            let own_inverse = obj.transform.inverse;
            csg_box(*op, children, &own_inverse)?.transformed(&m)
        }
        shape => shape_box(shape, &m, obj.span)?,
    };
    // A bounding or clipping object replaces the box when its box is smaller.
    for list in [&obj.bounded_by, &obj.clipped_by] {
        if list.is_empty() {
            continue;
        }
        let mut lo = DVec3::splat(-BOUND_HUGE);
        let mut hi = DVec3::splat(BOUND_HUGE);
        for o in list.iter().filter(|o| !o.flags.inverse) {
            let ob = object_box(o, parent_inverse)?;
            lo = lo.max(ob.min());
            hi = hi.min(ob.max());
        }
        let cand = BBox::from_min_max(lo, hi);
        if cand.volume() < b.volume() {
            b = cand;
        }
    }
    Ok(b)
}

/// The box of a union, merge, intersection or difference of `children` (in the CSG's frame).
fn csg_box(
    op: CsgOp,
    children: &[desc::Object],
    own_inverse: &DAffine3,
) -> Result<BBox, Unsupported> {
    let (mut lo, mut hi);
    match op {
        CsgOp::Union | CsgOp::Merge => {
            lo = DVec3::splat(BOUND_HUGE);
            hi = DVec3::splat(-BOUND_HUGE);
            for c in children {
                let b = object_box(c, own_inverse)?;
                lo = lo.min(b.min());
                hi = hi.max(b.max());
            }
        }
        CsgOp::Intersection | CsgOp::Difference => {
            lo = DVec3::splat(-BOUND_HUGE);
            hi = DVec3::splat(BOUND_HUGE);
            for (k, c) in children.iter().enumerate() {
                // `difference` inverts every child after the first.
                let inverted = c.flags.inverse != (op == CsgOp::Difference && k > 0);
                let (clo, chi) = match &c.shape {
                    // Planes are never flagged inverted (inverting flips them); axis-aligned ones
                    // bound one side.
                    desc::Shape::Plane { normal, distance } => {
                        plane_min_max(c, own_inverse, *normal, *distance, inverted)
                    }
                    // Inverted objects do not bound an intersection.
                    _ if inverted => continue,
                    _ => {
                        let b = object_box(c, own_inverse)?;
                        (b.min(), b.max())
                    }
                };
                lo = lo.max(clo);
                hi = hi.min(chi);
            }
        }
    }
    let mut b = BBox::huge();
    if lo.x > hi.x || lo.y > hi.y || lo.z > hi.z {
        // A degenerate box is not used.
        return Ok(b);
    }
    let d = hi - lo;
    if d.x * d.y * d.z < b.volume() {
        b = BBox::from_min_max(lo, hi);
        let s = b.size();
        if s.x > CRITICAL_LENGTH || s.y > CRITICAL_LENGTH || s.z > CRITICAL_LENGTH {
            b = BBox::huge();
        }
    }
    Ok(b)
}

/// The half-space bounds of a plane inside an intersection (`Compute_Plane_Min_Max`): only planes
/// perpendicular to an axis bound anything.
fn plane_min_max(
    c: &desc::Object,
    own_inverse: &DAffine3,
    normal: DVec3,
    distance: f64,
    inverted: bool,
) -> (DVec3, DVec3) {
    let t = Transform {
        forward: local(c, own_inverse),
        inverse: c.transform.inverse * own_inverse.inverse(),
    };
    // The plane `n·p = d` in the CSG's frame, with `n` normalized as POV-Ray keeps it.
    let p0 = t.point(normal * distance);
    let mut n = t.normal(normal).try_normalize().unwrap_or(normal);
    let mut d = n.dot(p0);
    if inverted {
        n = -n;
        d = -d;
    }
    let mut lo = DVec3::splat(-BOUND_HUGE / 2.0);
    let mut hi = DVec3::splat(BOUND_HUGE / 2.0);
    for axis in 0..3 {
        let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
        if n[a].abs() < EPSILON && n[b].abs() < EPSILON {
            if n[axis] > 0.0 {
                hi[axis] = d;
            } else {
                lo[axis] = -d;
            }
        }
    }
    (lo, hi)
}

/// `Compute_Coordinate_Transform`: the unit shape along +z scaled by `radius` across and `length`
/// along, turned onto `up` and moved to `origin` (cones, cylinders, discs).
fn coordinate_transform(origin: DVec3, up: DVec3, radius: f64, length: f64) -> DAffine3 {
    let scale = DAffine3::from_scale(DVec3::new(radius, radius, length));
    let mut up = up;
    let axis = if up.z.abs() > 1.0 - EPSILON {
        up.z = up.z.signum();
        DVec3::X
    } else {
        DVec3::new(-up.y, up.x, 0.0)
    };
    let rot = Transform::axis_rotate(axis, up.z.clamp(-1.0, 1.0).acos().to_degrees()).forward;
    DAffine3::from_translation(origin) * rot * scale
}

/// The box of a cone (`Compute_Cone_Data`) or cylinder: the unit cone's box `[-1,1]² × [dist,1]` under
/// its coordinate transform. POV-Ray calls the first point written the apex and the second the base,
/// so callers pass the second point as `base`; the axis direction decides the box's orientation.
fn cone_box(base: DVec3, r0: f64, apex: DVec3, r1: f64, m: &DAffine3) -> Option<BBox> {
    let axis = apex - base;
    let len = axis.length();
    if len < EPSILON {
        return None;
    }
    let axis = axis / len;
    let cylinder = |base: DVec3, axis: DVec3, r: f64| {
        let c = coordinate_transform(base, axis, r, len);
        BBox::make(DVec3::new(-1.0, -1.0, 0.0), DVec3::new(2.0, 2.0, 1.0)).transformed(&(*m * c))
    };
    if (r1 - r0).abs() < EPSILON {
        return Some(cylinder(base, axis, r1));
    }
    // The bigger end on top.
    let (base, r0, r1, axis) = if r1 < r0 {
        (apex, r1, r0, -axis)
    } else {
        (base, r0, r1, axis)
    };
    let tmpf = r0 * len / (r1 - r0);
    let origin = base - axis * tmpf;
    let tlen = tmpf + len;
    if (r1 - r0) * len / tlen < EPSILON {
        return Some(cylinder(base, axis, r1));
    }
    let dist = tmpf / tlen;
    let c = coordinate_transform(origin, axis, r1, tlen);
    Some(
        BBox::make(
            DVec3::new(-1.0, -1.0, dist),
            DVec3::new(2.0, 2.0, 1.0 - dist),
        )
        .transformed(&(*m * c)),
    )
}

/// The box of a leaf shape under its own transform `m`.
fn shape_box(
    shape: &desc::Shape,
    m: &DAffine3,
    span: crate::diagnostics::Span,
) -> Result<BBox, Unsupported> {
    let identity = *m == DAffine3::IDENTITY;
    let degenerate = || Unsupported {
        what: "the bounding box of a degenerate cone or cylinder".into(),
        span,
    };
    Ok(match shape {
        desc::Shape::Sphere { center, radius } => {
            let r = radius.abs();
            match similarity_scale(m) {
                Some(k) => {
                    let (c, r) = (m.transform_point3(*center), r * k);
                    BBox::make(c - DVec3::splat(r), DVec3::splat(2.0 * r))
                }
                // An ellipsoid: POV-Ray moves the sphere's own box with the transforms from the
                // first non-uniform scale on (earlier translations and uniform scales are the
                // same either way).
                None => BBox::make(*center - DVec3::splat(r), DVec3::splat(2.0 * r)).transformed(m),
            }
        }
        desc::Shape::Plane { .. } => BBox::huge(),
        desc::Shape::Box { min, max } => {
            if is_axis_scale(m) {
                // Translations and scales move the corners themselves.
                let (a, b) = (m.transform_point3(*min), m.transform_point3(*max));
                BBox::from_min_max(a.min(b), a.max(b))
            } else {
                BBox::from_min_max(*min, *max).transformed(m)
            }
        }
        desc::Shape::Cylinder {
            base, cap, radius, ..
        } => cone_box(*cap, *radius, *base, *radius, m).ok_or_else(degenerate)?,
        desc::Shape::Cone {
            base,
            base_radius,
            cap,
            cap_radius,
            ..
        } => cone_box(*cap, *cap_radius, *base, *base_radius, m).ok_or_else(degenerate)?,
        desc::Shape::Glyph { outline, depth } => {
            // POV-Ray's glyph box: the header box in em units, z padded by its tolerance.
            let (lo, hi) = (outline.min, outline.max);
            let z0 = -1.0e-6;
            let z1 = depth + 1.0e-6;
            BBox::make(
                DVec3::new(lo.x, lo.y, z0),
                DVec3::new(hi.x - lo.x, hi.y - lo.y, z1 - z0),
            )
            .transformed(m)
        }
        desc::Shape::Torus { major, minor } => {
            let (r1, r2) = (minor.abs(), major + minor.abs());
            BBox::make(
                DVec3::new(-r2, -r1, -r2),
                DVec3::new(2.0 * r2, 2.0 * r1, 2.0 * r2),
            )
            .transformed(m)
        }
        desc::Shape::Disc {
            center,
            normal,
            radius,
            ..
        } => {
            let c = coordinate_transform(*center, *normal, 1.0, 1.0);
            let r = radius.abs();
            BBox::make(
                DVec3::new(-r, -r, -SMALL_TOLERANCE),
                DVec3::new(2.0 * r, 2.0 * r, 2.0 * SMALL_TOLERANCE),
            )
            .transformed(&(*m * c))
        }
        desc::Shape::Triangle { points } | desc::Shape::SmoothTriangle { points, .. } => {
            let p = points.map(|p| m.transform_point3(p));
            let lo = p[0].min(p[1]).min(p[2]) - DVec3::splat(EPSILON);
            let hi = p[0].max(p[1]).max(p[2]) + DVec3::splat(EPSILON);
            BBox::from_min_max(lo, hi)
        }
        desc::Shape::Mesh(mesh) => {
            let mut lo = DVec3::splat(BOUND_HUGE);
            let mut hi = DVec3::splat(-BOUND_HUGE);
            let faces = mesh.faces.iter().map(|f| f.vertices);
            for vertices in faces.chain(mesh.indexed.vertices.iter().copied()) {
                for &v in &vertices {
                    if let Some(p) = mesh.vertices.get(v as usize) {
                        lo = lo.min(*p);
                        hi = hi.max(*p);
                    }
                }
            }
            let b = BBox::from_min_max(lo, hi);
            if identity { b } else { b.transformed(m) }
        }
        desc::Shape::Polygon { points } => {
            let mut lo = DVec3::splat(BOUND_HUGE);
            let mut hi = DVec3::splat(-BOUND_HUGE);
            for p in points {
                let p = m.transform_point3(*p);
                lo = lo.min(p);
                hi = hi.max(p);
            }
            let mut b = BBox::from_min_max(lo, hi);
            // Flat along an axis: widened by the tolerance on both sides.
            for k in 0..3 {
                if (b.size[k] as f64).abs() < SMALL_TOLERANCE {
                    b.lower_left[k] = (b.lower_left[k] as f64 - SMALL_TOLERANCE) as f32;
                    b.size[k] = (b.size[k] as f64 + 2.0 * SMALL_TOLERANCE) as f32;
                }
            }
            b
        }
        // POV-Ray gives a poly no box of its own, and a quadric one only in its normal form (no
        // mixed terms): of its cases, the ellipsoid's is computed here (the others, cylinders,
        // cones and hyperboloids cut by clip boxes, are left at the huge box).
        desc::Shape::Poly(_) => BBox::huge(),
        desc::Shape::Quadric {
            square,
            mixed,
            linear,
            constant,
        } => {
            // Completing the squares: A(x − cx)² + ... = k.
            let center = -*linear / (2.0 * *square);
            let k = (*square * center * center).element_sum() - constant;
            if *mixed == DVec3::ZERO && square.cmpgt(DVec3::ZERO).all() && k > 0.0 {
                let h = DVec3::splat(k) / *square;
                let half = DVec3::new(h.x.sqrt(), h.y.sqrt(), h.z.sqrt());
                BBox::from_min_max(center - half, center + half).transformed(m)
            } else {
                BBox::huge()
            }
        }
        desc::Shape::Unsupported(u) => return Err(u.clone()),
        desc::Shape::Csg { .. } => BBox::huge(),
    })
}

/// An empty material table lowering under `global`'s `noise_generator` and `number_of_waves`.
fn materials_under(global: &desc::GlobalSettings) -> Materials {
    let mut mats = Materials::default();
    mats.noise_generator = global.noise_generator;
    mats.number_of_waves = global.number_of_waves;
    mats
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f32_storage_of_the_upper_corner() {
        // POV-Ray reports max_extent(sphere { <1,2,3>, 0.7 }).x as 1.700000048 (f32 of 1.7).
        let b = BBox::make(DVec3::new(0.3, 1.3, 2.3), DVec3::splat(1.4));
        assert_eq!(b.max().x, (0.3f32 + 1.4f32) as f64);
        assert_eq!(format!("{:.9}", b.max().x), "1.700000048");
    }

    #[test]
    fn rotated_box_takes_the_transformed_corners() {
        let m = Transform::rotate(DVec3::new(0.0, 30.0, 0.0)).forward;
        let b = BBox::from_min_max(DVec3::new(-1.0, -2.0, -3.0), DVec3::new(3.0, 2.0, 1.0))
            .transformed(&m);
        // POV-Ray: -2.366025448, -2, -4.098076344 / 3.098076344, 2, ...
        assert_eq!(format!("{:.9}", b.min().x), "-2.366025448");
        assert_eq!(format!("{:.9}", b.min().z), "-4.098076344");
        assert_eq!(format!("{:.9}", b.max().x), "3.098076344");
    }
}
