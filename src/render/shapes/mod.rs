//! Shapes in their own space: intersection (the nearest hit in an open interval, so that callers can
//! walk along all hits), inside tests and bounds. One module per shape family.

mod boxes;
mod disc;
pub mod error;
mod mesh;
pub mod poly;
mod polygon;
mod polynomial;
mod quadrics;
mod sphere;
mod text;
mod torus;
mod triangle;
mod uv;

use std::sync::Arc;

use glam::{DAffine3, DVec2, DVec3};

pub use self::boxes::BoxShape;
pub use self::disc::Disc;
pub use self::error::plane_unit;
pub use self::mesh::{MeshAccel, MeshFace};
pub use self::polygon::Polygon;
pub use self::polynomial::{Poly, Quadric};
pub use self::quadrics::{Cone, Cylinder, CylinderSpan, PreparedCone};

pub use self::sphere::{PreparedSphere, Sphere, SphereRoots};
pub use self::text::Glyph;
pub use self::torus::Torus;
pub use self::triangle::{SmoothTriangle, Triangle};
use super::ray::{Aabb, Ray};

/// A hit on a shape, in the shape's space.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShapeHit {
    pub t: f64,
    /// Geometric normal pointing out of the solid (for non-solid shapes: a fixed side); not normalized.
    pub normal: DVec3,
    /// Interpolated shading normal (smooth triangles), same side as `normal`; not normalized.
    pub shading: Option<DVec3>,
    /// Surface parameters where the shape defines them.
    pub uv: DVec2,
    /// Per-face texture slot (meshes).
    pub face_texture: Option<u32>,
    /// Conservative bound on the distance of the computed point `ray.at(t)` from the true surface,
    /// in the space of the ray (object space inside a shape, render space after placement). Secondary
    /// rays start this far (times a safety factor) off the surface.
    pub error: f64,
}

impl ShapeHit {
    fn new(t: f64, normal: DVec3) -> ShapeHit {
        ShapeHit {
            t,
            normal,
            shading: None,
            uv: DVec2::ZERO,
            face_texture: None,
            error: 0.0,
        }
    }

    /// The same hit with its error bound.
    fn with_error(mut self, error: f64) -> ShapeHit {
        self.error = error;
        self
    }
}

/// A candidate hit found by [`Shape::probe`]: its distance and the part of the shape it lies on,
/// which is what [`Shape::finish`] needs to compute the rest of the hit.
///
/// What we measured (callgrind, the suite's Whitted and CSG scenes): a closest-hit query tests
/// several candidates and keeps one, and computing normal and error bound for every candidate that
/// was hit (a cylinder refines and bounds both side roots and both caps) was most of the cost of a
/// test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    pub t: f64,
    /// Shape-specific (face of a box, side or cap of a cone), or [`Probe::FULL`].
    pub part: u32,
}

impl Probe {
    /// The probe wrote its full hit into the caller's slot (shapes without a separate finish).
    pub const FULL: u32 = u32::MAX;

    pub fn at(t: f64) -> Probe {
        Probe { t, part: 0 }
    }
}

/// The closed set of shapes.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    /// `p·normal = distance`, inside where `p·normal < distance`; `normal` is a unit vector.
    Plane {
        normal: DVec3,
        distance: f64,
    },
    Box(BoxShape),
    /// Cones and cylinders.
    Cone(Cone),
    Torus(Torus),
    Disc(Disc),
    Triangle(Triangle),
    SmoothTriangle(SmoothTriangle),
    /// A mesh with its own BVH; `textures` maps the mesh's texture slots to scene textures for this instance.
    Mesh {
        mesh: Arc<MeshAccel>,
        textures: Arc<[u32]>,
        /// Faces with a texture per corner: face texture slot `textures.len() + j` is entry `j`.
        corners: Arc<[CornerTextures]>,
    },
    Polygon(Polygon),
    /// A quadric in the space it is stored in (lowering bakes placements into its coefficients).
    Quadric(Arc<Quadric>),
    /// `poly`, `cubic`, `quartic`.
    Poly(Arc<Poly>),
    /// One glyph of a `text` object.
    Glyph(Glyph),
}

/// A mesh triangle with one texture per corner (mesh2 `face_indices` with three texture indices,
/// mesh `triangle { ... texture_list { A, B, C } }`): POV-Ray shades each texture and blends the
/// results by the hit's barycentric weights.
#[derive(Debug, Clone, PartialEq)]
pub struct CornerTextures {
    /// Scene textures of the three corners.
    pub textures: [u32; 3],
    /// The corners in the mesh's object space (where POV-Ray computes the weights).
    pub vertices: [DVec3; 3],
}

/// POV-Ray discards plane hits farther than this.
const PLANE_MAX_DISTANCE: f64 = 1e7;

/// The unrefined `t` where `ray` meets the plane `normal · p = distance`, if it lies in
/// `(tmin, tmax)` and within [`PLANE_MAX_DISTANCE`].
#[inline]
fn plane_t(ray: &Ray, tmin: f64, tmax: f64, normal: DVec3, distance: f64) -> Option<f64> {
    let nd = normal.dot(ray.dir);
    // Only an exactly parallel ray cannot meet the plane: a grazing one (slope below POV-Ray's
    // 1e-10) still does, and the range check rejects its far-away hits.
    if nd == 0.0 || !nd.is_finite() {
        return None;
    }
    let t = (distance - normal.dot(ray.origin)) / nd;
    (t > tmin && t < tmax && t <= PLANE_MAX_DISTANCE).then_some(t)
}

/// The `t` of a plane's [`Shape::probe`]: [`plane_t`], refined as `planar_in` refines it (the
/// refined `t` only if it stays in the interval).
#[inline(always)]
pub fn plane_probe(ray: &Ray, tmin: f64, tmax: f64, normal: DVec3, distance: f64) -> Option<f64> {
    let t = plane_t(ray, tmin, tmax, normal, distance)?;
    let tr = error::planar_t(ray, t, normal, distance);
    Some(if tr > tmin && tr < tmax { tr } else { t })
}

/// [`plane_probe`] with the plane's [`plane_unit`] computed beforehand: the same bits, without a
/// square root and four divisions per probe.
#[inline(always)]
pub fn plane_probe_unit(
    ray: &Ray,
    tmin: f64,
    tmax: f64,
    normal: DVec3,
    distance: f64,
    unit: Option<(DVec3, f64)>,
) -> Option<f64> {
    plane_probe_parts(ray, tmin, tmax, normal, distance, unit).map(|(_, _, t)| t)
}

/// [`plane_probe_unit`]'s unrefined `t`, its refinement, and the `t` it returns (for
/// [`plane_finish`]).
#[inline(always)]
pub fn plane_probe_parts(
    ray: &Ray,
    tmin: f64,
    tmax: f64,
    normal: DVec3,
    distance: f64,
    unit: Option<(DVec3, f64)>,
) -> Option<(f64, f64, f64)> {
    let t = plane_t(ray, tmin, tmax, normal, distance)?;
    let tr = match unit {
        Some((n, d)) => error::planar_refine(ray, t, n, d),
        None => t,
    };
    Some((t, tr, if tr > tmin && tr < tmax { tr } else { t }))
}

/// A plane's [`Shape::finish`] from its probe's [`plane_probe_parts`] (`unit`: the plane's
/// [`plane_unit`]): the same hit, without computing `t` and its refinement again.
#[inline(always)]
pub fn plane_finish(
    ray: &Ray,
    parts: (f64, f64, f64),
    normal: DVec3,
    distance: f64,
    unit: Option<(DVec3, f64)>,
) -> ShapeHit {
    let err = error::planar_in_error_refined(ray, parts, normal, unit, distance.abs());
    ShapeHit::new(parts.2, normal).with_error(err)
}

/// A plane's [`Shape::occludes`]: the unrefined hit in `(tmin, tmax)`, for a ray not parallel
/// to the plane within POV-Ray's 1e-10.
#[inline(always)]
pub fn plane_occludes(ray: &Ray, tmin: f64, tmax: f64, normal: DVec3, distance: f64) -> bool {
    let nd = normal.dot(ray.dir);
    if nd.abs() < 1e-10 {
        return false;
    }
    let t = (distance - normal.dot(ray.origin)) / nd;
    t > tmin && t < tmax && t <= PLANE_MAX_DISTANCE
}

impl Shape {
    /// The nearest hit with `tmin < t < tmax`.
    // Inlined into the BVH leaf loop: the call chain leaf → prim_hit → PlacedShape → Shape moved a
    // 100-byte hit through every level (about 30 instructions per test, callgrind).
    #[inline]
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        match self {
            Shape::Sphere(s) => s.intersect(ray, tmin, tmax),
            Shape::Plane { normal, distance } => {
                let t = plane_t(ray, tmin, tmax, *normal, *distance)?;
                let (t, err) =
                    error::planar_in(ray, t, (tmin, tmax), *normal, *distance, distance.abs());
                Some(ShapeHit::new(t, *normal).with_error(err))
            }
            Shape::Box(b) => b.intersect(ray, tmin, tmax),
            Shape::Cone(c) => c.intersect(ray, tmin, tmax),
            Shape::Torus(t) => t.intersect(ray, tmin, tmax),
            Shape::Disc(d) => d.intersect(ray, tmin, tmax),
            Shape::Triangle(t) => t.intersect(ray, tmin, tmax),
            Shape::SmoothTriangle(t) => t.intersect(ray, tmin, tmax),
            Shape::Mesh { mesh, .. } => mesh.intersect(ray, tmin, tmax),
            Shape::Polygon(p) => p.intersect(ray, tmin, tmax),
            Shape::Quadric(q) => q.intersect(ray, tmin, tmax),
            Shape::Poly(p) => p.intersect(ray, tmin, tmax),
            Shape::Glyph(g) => g.intersect(ray, tmin, tmax),
        }
    }

    /// The `t` of [`Shape::intersect`]'s hit, without normal and error bound where the shape can
    /// compute those later ([`Shape::finish`]); other shapes write their whole hit into `full`.
    #[inline]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64, full: &mut ShapeHit) -> Option<Probe> {
        match self {
            Shape::Sphere(s) => s.probe(ray, tmin, tmax).map(Probe::at),
            Shape::Plane { normal, distance } => {
                plane_probe(ray, tmin, tmax, *normal, *distance).map(Probe::at)
            }
            Shape::Box(b) => b.probe(ray, tmin, tmax).map(|(t, part)| Probe { t, part }),
            Shape::Cone(c) => c.probe(ray, tmin, tmax).map(|(t, part)| Probe { t, part }),
            _ => {
                *full = self.intersect(ray, tmin, tmax)?;
                Some(Probe {
                    t: full.t,
                    part: Probe::FULL,
                })
            }
        }
    }

    /// The hit of a [`Shape::probe`] on the same ray (`full`: the slot that probe wrote, if any):
    /// the same as [`Shape::intersect`] would have returned.
    #[inline]
    pub fn finish(&self, ray: &Ray, probe: Probe, full: &ShapeHit) -> ShapeHit {
        if probe.part == Probe::FULL {
            return *full;
        }
        match self {
            Shape::Sphere(s) => s.finish(ray, probe.t),
            Shape::Plane { normal, distance } => {
                let t = (distance - normal.dot(ray.origin)) / normal.dot(ray.dir);
                let err =
                    error::planar_in_error(ray, t, probe.t, *normal, *distance, distance.abs());
                ShapeHit::new(probe.t, *normal).with_error(err)
            }
            Shape::Box(b) => b.finish(ray, probe.t, probe.part),
            Shape::Cone(c) => c.finish(ray, probe.t, probe.part),
            _ => *full,
        }
    }

    /// Whether [`Shape::intersect`] finds a hit in `(tmin, tmax)`, for shadow rays: spheres and
    /// planes answer from their unrefined roots (the refinement never moves an accepted hit out
    /// of the interval), without normals or error bounds.
    ///
    /// What we measured (callgrind, area_focal scene): the shadow rays' plane and sphere tests cost
    /// about 130 instructions each through the full intersection.
    #[inline]
    pub fn occludes(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        match self {
            Shape::Sphere(s) => s.root_in(ray, tmin, tmax).is_some(),
            Shape::Plane { normal, distance } => {
                plane_occludes(ray, tmin, tmax, *normal, *distance)
            }
            Shape::Mesh { mesh, .. } => mesh.occludes(ray, tmin, tmax),
            // The probe finds the hit `intersect` finishes.
            Shape::Box(b) => b.probe(ray, tmin, tmax).is_some(),
            Shape::Cone(c) => c.probe(ray, tmin, tmax).is_some(),
            _ => self.intersect(ray, tmin, tmax).is_some(),
        }
    }

    /// Whether `p` is inside the solid (before any `inverse`).
    #[inline]
    pub fn inside(&self, p: DVec3) -> bool {
        match self {
            Shape::Sphere(s) => (p - s.center).length_squared() < s.radius * s.radius,
            // POV-Ray counts the plane itself (within 1e-10) as inside.
            Shape::Plane { normal, distance } => normal.dot(p) - *distance < 1e-10,
            Shape::Box(b) => b.inside(p),
            Shape::Cone(c) => c.inside(p),
            Shape::Torus(t) => t.inside(p),
            Shape::Disc(d) => d.inside(p),
            Shape::Triangle(_) | Shape::SmoothTriangle(_) | Shape::Polygon(_) => false,
            Shape::Mesh { mesh, .. } => mesh.inside(p),
            Shape::Quadric(q) => q.inside(p),
            Shape::Poly(q) => q.inside(p),
            Shape::Glyph(g) => g.inside(p),
        }
    }

    /// Bounds in the shape's space; `None` for infinite shapes.
    pub fn bounds(&self) -> Option<Aabb> {
        match self {
            Shape::Sphere(s) => Some(Aabb::new(
                s.center - DVec3::splat(s.radius),
                s.center + DVec3::splat(s.radius),
            )),
            Shape::Plane { .. } => None,
            Shape::Box(b) => Some(Aabb::new(b.min, b.max)),
            Shape::Cone(c) => Some(c.bounds()),
            Shape::Torus(t) => Some(t.bounds()),
            Shape::Disc(d) => Some(d.bounds()),
            Shape::Triangle(t) => Some(Aabb::from_points(t.points)),
            Shape::SmoothTriangle(t) => Some(Aabb::from_points(t.tri.points)),
            Shape::Mesh { mesh, .. } => Some(mesh.bounds()),
            Shape::Polygon(p) => Some(p.bounds()),
            Shape::Quadric(q) => q.bounds(),
            Shape::Poly(_) => None,
            Shape::Glyph(g) => Some(g.bounds()),
        }
    }

    /// Whether the shape is bounded.
    pub fn is_finite(&self) -> bool {
        match self {
            Shape::Plane { .. } | Shape::Poly(_) => false,
            Shape::Quadric(q) => q.bounds().is_some(),
            _ => true,
        }
    }
}

/// A render-space placement of a shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub render_from_object: DAffine3,
    pub object_from_render: DAffine3,
    /// The error bounds' sizes of the two maps ([`error::MapSizes::of`]), computed once here
    /// rather than at each hit.
    pub sizes: error::MapSizes,
}

impl Placement {
    /// The placement of the two maps (each the other's inverse).
    pub fn new(render_from_object: DAffine3, object_from_render: DAffine3) -> Placement {
        Placement {
            render_from_object,
            object_from_render,
            sizes: error::MapSizes::of(&render_from_object, &object_from_render),
        }
    }

    /// The ray in object space (same `t` parameter).
    pub fn ray_to_object(&self, ray: &Ray) -> Ray {
        Ray::new(
            self.object_from_render.transform_point3(ray.origin),
            self.object_from_render.transform_vector3(ray.dir),
        )
    }

    /// An object-space normal mapped to render space (transposed inverse).
    pub fn normal_to_render(&self, n: DVec3) -> DVec3 {
        self.object_from_render.matrix3.transpose() * n
    }

    /// An object-space hit of `ray` (given in render space) mapped to render space: its error
    /// bound, geometric and shading normals.
    #[inline]
    pub fn hit_to_render(&self, ray: &Ray, mut h: ShapeHit) -> ShapeHit {
        h.error = error::to_render_sized(h.error, ray, h.t, &self.sizes);
        h.normal = self.normal_to_render(h.normal);
        h.shading = h.shading.map(|n| self.normal_to_render(n));
        h
    }
}

/// A shape with an optional placement (identity placements are baked into the shape at lowering).
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedShape {
    pub shape: Shape,
    pub placement: Option<Box<Placement>>,
}

impl PlacedShape {
    /// The nearest hit with `tmin < t < tmax`, normals in render space.
    #[inline]
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        match &self.placement {
            None => self.shape.intersect(ray, tmin, tmax),
            Some(pl) => {
                let h = self.shape.intersect(&pl.ray_to_object(ray), tmin, tmax)?;
                Some(pl.hit_to_render(ray, h))
            }
        }
    }

    /// [`Shape::probe`] on the placed shape.
    #[inline]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64, full: &mut ShapeHit) -> Option<Probe> {
        match &self.placement {
            None => self.shape.probe(ray, tmin, tmax, full),
            Some(pl) => self.shape.probe(&pl.ray_to_object(ray), tmin, tmax, full),
        }
    }

    /// [`Shape::finish`] on the placed shape: the hit [`PlacedShape::intersect`] would return.
    #[inline]
    pub fn finish(&self, ray: &Ray, probe: Probe, full: &ShapeHit) -> ShapeHit {
        match &self.placement {
            None => self.shape.finish(ray, probe, full),
            Some(pl) => {
                pl.hit_to_render(ray, self.shape.finish(&pl.ray_to_object(ray), probe, full))
            }
        }
    }

    /// Whether [`PlacedShape::intersect`] finds a hit in `(tmin, tmax)` (see [`Shape::occludes`]).
    #[inline]
    pub fn occludes(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        match &self.placement {
            None => self.shape.occludes(ray, tmin, tmax),
            Some(pl) => self.shape.occludes(&pl.ray_to_object(ray), tmin, tmax),
        }
    }

    /// Whether the render-space point `p` is inside.
    pub fn inside(&self, p: DVec3) -> bool {
        match &self.placement {
            None => self.shape.inside(p),
            Some(pl) => self.shape.inside(pl.object_from_render.transform_point3(p)),
        }
    }

    /// Render-space bounds.
    pub fn bounds(&self) -> Option<Aabb> {
        let b = self.shape.bounds()?;
        Some(match &self.placement {
            None => b,
            Some(pl) => b.transformed(&pl.render_from_object),
        })
    }
}
