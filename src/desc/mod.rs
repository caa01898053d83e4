//! The checked scene description: what the interpreter produces and lowering consumes.
//!
//! Plain data with spans and no pest types. Values are already resolved the way POV-Ray resolves them
//! at parse time: colours are five-component, transforms are composed in written order and already
//! applied to the textures attached before them (so every [`Texture`] and [`Object`] is in world space
//! through its own transform), default textures are attached, and camera vectors are final.
//! A feature the renderer cannot draw yet is an `Unsupported` node carrying its span: it becomes a
//! diagnostic only if lowering meets it.

pub mod image;
pub mod pattern;
pub mod text;
pub mod transform;

use std::sync::Arc;

use glam::{DVec2, DVec3};

pub use self::image::*;
pub use self::pattern::*;
pub use self::text::{GlyphOutline, GlyphSegment};
pub use self::transform::{Placement, Transform};
pub use crate::color::Color;
use crate::diagnostics::Span;

/// A whole scene, ready for lowering.
#[derive(Debug, Clone, Default)]
pub struct SceneDesc {
    /// Top-level objects in the order written (light sources are in `lights`).
    pub objects: Vec<Object>,
    /// All light sources, including those written inside CSG (POV-Ray treats them as global lights).
    pub lights: Vec<Light>,
    /// The last `camera {}` of the scene (or the default camera).
    pub camera: Camera,
    pub global: GlobalSettings,
    /// `background { colour }` (POV-Ray's default is `rgbt <0,0,0,1>`).
    pub background: Option<Color>,
    /// `sky_sphere {}`s in the order written (the last one is the top layer).
    pub sky_spheres: Vec<SkySphere>,
    /// `fog {}`s in the order written (all apply).
    pub fogs: Vec<Fog>,
    /// `rainbow {}`s.
    pub rainbows: Vec<Rainbow>,
    /// Language version: the `#version` value, or 3.62 when the scene has no `#version` (POV-Ray's rule).
    pub language_version: f64,
    /// Whether a `#version` directive (or `+MV`) was seen at all.
    pub version_given: bool,
    /// Scene-level features that cannot be rendered yet (media in `atmosphere`, radiosity, photons...).
    pub unsupported: Vec<Unsupported>,
}

/// Something the scene uses that `whitted` cannot render yet.
#[derive(Debug, Clone, PartialEq)]
pub struct Unsupported {
    /// What it is, as the user would name it: "isosurface", "media", "pattern crackle", "radiosity".
    pub what: String,
    pub span: Span,
}

/// `global_settings {}` with POV-Ray's defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct GlobalSettings {
    /// Only the first `assumed_gamma` counts.
    pub assumed_gamma: Option<f64>,
    pub ambient_light: DVec3,
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    pub noise_generator: u32,
    pub irid_wavelength: DVec3,
    pub number_of_waves: u32,
}

impl Default for GlobalSettings {
    fn default() -> Self {
        GlobalSettings {
            assumed_gamma: None,
            ambient_light: DVec3::ONE,
            max_trace_level: 5,
            adc_bailout: 1.0 / 255.0,
            noise_generator: 2,
            irid_wavelength: DVec3::new(0.70, 0.52, 0.48),
            number_of_waves: 10,
        }
    }
}

/// The camera with all of POV-Ray's modifier rules already applied (semantics reference §1.3): the
/// vectors here are the ones the ray generator uses, in world space.
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    pub kind: CameraKind,
    pub location: DVec3,
    pub direction: DVec3,
    pub right: DVec3,
    pub up: DVec3,
    /// Focal blur: on when `aperture != 0` and `blur_samples.1 > 0`.
    pub aperture: f64,
    /// `(min, max)` samples; `blur_samples N` gives `(N, N)`... as POV-Ray: min defaults to 0.
    pub blur_samples: (u32, u32),
    pub focal_distance: f64,
    pub confidence: f64,
    pub variance: f64,
    pub span: Span,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            kind: CameraKind::Perspective,
            location: DVec3::ZERO,
            direction: DVec3::Z,
            right: DVec3::new(1.33, 0.0, 0.0),
            up: DVec3::Y,
            aperture: 0.0,
            blur_samples: (0, 0),
            focal_distance: 1.0,
            confidence: 0.9,
            variance: 1.0 / 10000.0,
            span: Span::detached(),
        }
    }
}

/// Camera projections.
#[derive(Debug, Clone, PartialEq)]
pub enum CameraKind {
    Perspective,
    Orthographic,
    /// fisheye, panoramic, spherical, ...
    Unsupported(Unsupported),
}

/// An object: a shape or CSG node with its modifiers.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    pub shape: Shape,
    /// Object space to world space (all transforms written on the object and its parents).
    pub transform: Transform,
    /// The texture; `None` means "inherit from the parent CSG", and top-level objects always have one
    /// (the `#default` texture is attached when the object is completed).
    pub texture: Option<Texture>,
    /// `interior_texture {}`: used for hits on the back side.
    pub interior_texture: Option<Texture>,
    /// `None` means inherit from the parent (or the default interior).
    pub interior: Option<Interior>,
    pub flags: ObjectFlags,
    /// `clipped_by {}` objects (in world space); hits are kept only inside all of them.
    pub clipped_by: Vec<Object>,
    /// `bounded_by {}` objects (in world space). Whether they clip is decided in lowering (POV-Ray
    /// removes bounds on simple top-level objects).
    pub bounded_by: Vec<Object>,
    /// Pattern coordinates come from the surface's (u, v) (`uv_mapping` on the object).
    pub uv_mapping: bool,
    pub span: Span,
}

/// Boolean object modifiers. `None` where a flag was not written, so that CSG children can inherit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObjectFlags {
    pub no_shadow: bool,
    pub no_image: bool,
    pub no_reflection: bool,
    pub double_illuminate: bool,
    pub hollow: Option<bool>,
    /// `inverse`: inside and outside swapped.
    pub inverse: bool,
    /// `sturm` asked for (polynomial shapes).
    pub sturm: bool,
}

/// Shapes, in object space (before `Object::transform`).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Sphere {
        center: DVec3,
        radius: f64,
    },
    /// `plane { normal, distance }`; `normal` is already normalized: the surface is `p·normal = distance`,
    /// inside is `p·normal < distance`.
    Plane {
        normal: DVec3,
        distance: f64,
    },
    /// Corners sorted per axis.
    Box {
        min: DVec3,
        max: DVec3,
    },
    Cylinder {
        base: DVec3,
        cap: DVec3,
        radius: f64,
        open: bool,
    },
    Cone {
        base: DVec3,
        base_radius: f64,
        cap: DVec3,
        cap_radius: f64,
        open: bool,
    },
    /// In the XZ plane around the Y axis.
    Torus {
        major: f64,
        minor: f64,
    },
    /// `normal` normalized.
    Disc {
        center: DVec3,
        normal: DVec3,
        radius: f64,
        hole_radius: f64,
    },
    Triangle {
        points: [DVec3; 3],
    },
    SmoothTriangle {
        points: [DVec3; 3],
        normals: [DVec3; 3],
    },
    /// mesh and mesh2. Shared so that a `#declare`d mesh used many times is stored once.
    Mesh(Arc<Mesh>),
    /// Sub-polygons already split and closed; points in the polygon's plane (POV-Ray's polygons lie in
    /// z = 0 after its own transform; we keep the 3-D points as written).
    Polygon {
        points: Vec<DVec3>,
    },
    /// `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`: `A x² + B y² + C z² + D xy + E xz + F yz + G x +
    /// H y + I z + J = 0`, inside where the left side is `<= 0`.
    Quadric {
        /// `<A, B, C>`: the x², y², z² coefficients.
        square: DVec3,
        /// `<D, E, F>`: the xy, xz, yz coefficients.
        mixed: DVec3,
        /// `<G, H, I>`: the x, y, z coefficients.
        linear: DVec3,
        /// `J`.
        constant: f64,
    },
    /// `poly`, `cubic` (order 3) and `quartic` (order 4): `Σ c·xⁱyʲzᵏ = 0` over `i + j + k <=
    /// order`, inside where the sum is below POV-Ray's tolerance.
    Poly(Arc<Polynomial>),
    /// One glyph of a `text` object (which is a union of them): the outline in the z = 0 plane
    /// extruded from z = 0 to z = `depth`.
    Glyph {
        outline: Arc<GlyphOutline>,
        depth: f64,
    },
    /// union, merge, intersection, difference.
    Csg {
        op: CsgOp,
        children: Vec<Object>,
    },
    /// A shape we cannot render yet (blob, isosurface, text, ...).
    Unsupported(Unsupported),
}

/// The polynomial of a `poly`, `cubic` or `quartic`, in POV-Ray's term order.
#[derive(Debug, Clone, PartialEq)]
pub struct Polynomial {
    /// The total degree (2..=[`Polynomial::MAX_ORDER`]).
    pub order: u32,
    /// One coefficient per term, `(order+1)(order+2)(order+3)/6` of them, in POV-Ray's order: the
    /// power of x falls from `order` to 0, within it the power of y, within that the power of z
    /// (for order 2: x², xy, xz, x, y², yz, y, z², z, 1).
    pub coeffs: Vec<f64>,
}

impl Polynomial {
    /// The highest order whitted solves (POV-Ray 3.7 accepts up to 35 but is only reliable with
    /// `sturm` at high orders; our root isolation works in f64 without it).
    pub const MAX_ORDER: u32 = 15;

    /// The number of terms of a polynomial of this order in three variables.
    pub fn term_count(order: u32) -> usize {
        let n = order as usize;
        (n + 1) * (n + 2) * (n + 3) / 6
    }

    /// The powers `(i, j, k)` of x, y, z of each term, in coefficient order.
    pub fn powers(order: u32) -> impl Iterator<Item = (u32, u32, u32)> {
        (0..=order).rev().flat_map(move |i| {
            (0..=order - i)
                .rev()
                .flat_map(move |j| (0..=order - i - j).rev().map(move |k| (i, j, k)))
        })
    }
}

/// CSG operations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CsgOp {
    Union,
    Merge,
    Intersection,
    /// `difference { A B C }` = A ∩ ¬B ∩ ¬C.
    Difference,
}

/// Triangle mesh data (mesh or mesh2), in object space.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    pub vertices: Vec<DVec3>,
    pub normals: Vec<DVec3>,
    pub uvs: Vec<DVec2>,
    /// One entry per triangle.
    pub faces: Vec<MeshFace>,
    /// Per-triangle textures (`texture_list` / `texture{}` inside mesh triangles), indexed by
    /// `MeshFace::textures`.
    pub textures: Vec<Texture>,
    /// `inside_vector`: makes the mesh solid for CSG and inside tests.
    pub inside_vector: Option<DVec3>,
    /// More triangles, after those of `faces`, in compact structure-of-arrays form: what a mesh2
    /// is read into (12 bytes a triangle when it has no per-face normals, uvs or textures).
    pub indexed: MeshIndices,
}

impl Mesh {
    /// Number of triangles: `faces` and then `indexed`.
    pub fn triangle_count(&self) -> usize {
        self.faces.len() + self.indexed.vertices.len()
    }

    /// Triangle `i` (counting `faces` first, then `indexed`), or `None` past the end.
    pub fn face(&self, i: usize) -> Option<MeshFace> {
        if let Some(f) = self.faces.get(i) {
            return Some(*f);
        }
        self.indexed.face(i - self.faces.len())
    }
}

/// Triangles as parallel index arrays (mesh2's `face_indices`, `normal_indices`, `uv_indices` and
/// the texture indices of `face_indices`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeshIndices {
    /// Vertex index triples, one per triangle.
    pub vertices: Vec<[u32; 3]>,
    pub normals: IndexTriples,
    pub uvs: IndexTriples,
    /// Empty when no triangle has a texture index; otherwise one entry per triangle.
    pub textures: Vec<Option<[u32; 3]>>,
}

impl MeshIndices {
    /// Triangle `i` as a [`MeshFace`].
    pub fn face(&self, i: usize) -> Option<MeshFace> {
        let vertices = *self.vertices.get(i)?;
        Some(MeshFace {
            vertices,
            normals: self.normals.get(i, vertices),
            uvs: self.uvs.get(i, vertices),
            textures: self.textures.get(i).copied().flatten(),
        })
    }
}

/// Per-triangle normal or uv indices of a [`MeshIndices`].
#[derive(Debug, Clone, PartialEq, Default)]
pub enum IndexTriples {
    /// No triangle has them.
    #[default]
    None,
    /// The same indices as the triangle's vertices (mesh2 with as many normals or uvs as vertices
    /// and no index section).
    SameAsVertices,
    /// Triangle `i` has `list[i]`; triangles past the end of the list have none (POV-Ray allows
    /// fewer `normal_indices` than faces).
    List(Vec<[u32; 3]>),
}

impl IndexTriples {
    /// The indices of triangle `i` whose vertex indices are `vertices`.
    pub fn get(&self, i: usize, vertices: [u32; 3]) -> Option<[u32; 3]> {
        match self {
            IndexTriples::None => None,
            IndexTriples::SameAsVertices => Some(vertices),
            IndexTriples::List(l) => l.get(i).copied(),
        }
    }
}

/// One mesh triangle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeshFace {
    pub vertices: [u32; 3],
    /// Indices into `Mesh::normals` for smooth triangles.
    pub normals: Option<[u32; 3]>,
    pub uvs: Option<[u32; 3]>,
    /// Index into `Mesh::textures`: one (flat) or three (interpolated per vertex).
    pub textures: Option<[u32; 3]>,
}

/// A texture: layers, bottom first (the last `texture{}` written is the top layer).
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    pub layers: Vec<TextureLayer>,
    pub span: Span,
}

/// One texture layer.
// Plain layers are the common case and are read on every lookup; boxing them to shrink the rare
// map variant would add an indirection where it costs most.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum TextureLayer {
    Plain(PlainTexture),
    /// `texture { pattern texture_map { [v T] ... } }` (and `material_map`): textures blended by a pattern.
    Mapped {
        pattern: Pattern,
        map: Vec<(f64, Texture)>,
        /// Out of line like a pigment's: inline it was the largest part of every layer.
        transform: Placement,
    },
    Unsupported(Unsupported),
}

/// A pigment, a normal and a finish.
#[derive(Debug, Clone, PartialEq)]
pub struct PlainTexture {
    pub pigment: Pigment,
    /// Boxed: most layers have none, and an inline normal (416 bytes) doubled the size of every
    /// layer the interpreter moves and clones.
    pub normal: Option<Box<Normal>>,
    pub finish: Arc<Finish>,
}

/// A pigment with its world-to-pattern placement.
#[derive(Debug, Clone, PartialEq)]
pub struct Pigment {
    pub kind: PigmentKind,
    /// Pattern space to world space (transforms inside the pigment and on the object after it).
    pub transform: Placement,
    pub span: Span,
}

impl Pigment {
    /// A solid colour pigment.
    pub fn solid(color: Color) -> Pigment {
        Pigment {
            kind: PigmentKind::Solid(color),
            transform: Placement::IDENTITY,
            span: Span::detached(),
        }
    }
}

/// What a pigment is.
#[derive(Debug, Clone, PartialEq)]
pub enum PigmentKind {
    Solid(Color),
    /// A pattern looked up in a colour map (or the pattern's default map).
    ColorMapped {
        pattern: Pattern,
        map: ColorMap,
    },
    /// A pattern selecting pigments (`pigment_map`, and blend lists of pigments such as
    /// `checker pigment{..} pigment{..}`).
    PigmentMapped {
        pattern: Pattern,
        map: Vec<(f64, Pigment)>,
    },
    /// `image_map {}`: colours from the image of the pattern (always [`PatternKind::Image`]), whose
    /// warps and transforms place it.
    Image(Pattern),
    /// `uv_mapping` (in the pigment, its texture or its object): the inner pigment is evaluated at
    /// the surface's `<u, v, 0>`; transforms outside it do not move it.
    UvMapped(Box<Pigment>),
    /// A pigment with a `quick_color`: render qualities `+Q5` and below show `color` instead of
    /// `full` (POV-Ray's quick colours). The outer transform composes after `full`'s own.
    Quick {
        color: Color,
        full: Box<Pigment>,
    },
    Unsupported(Unsupported),
}

/// A normal perturbation.
#[derive(Debug, Clone, PartialEq)]
pub struct Normal {
    pub kind: NormalKind,
    pub transform: Transform,
    pub span: Span,
}

/// What a normal is.
#[derive(Debug, Clone, PartialEq)]
pub enum NormalKind {
    /// A pattern used as a height field with `bump_size` (amount), with an optional slope map.
    Pattern {
        pattern: Pattern,
        amount: f64,
        accuracy: f64,
        slope_map: Option<Vec<(f64, DVec2)>>,
    },
    /// `normal_map`.
    Mapped {
        pattern: Pattern,
        map: Vec<(f64, Normal)>,
    },
    /// `bump_map {}`.
    BumpMap {
        /// Always [`PatternKind::Image`].
        pattern: Pattern,
        amount: f64,
    },
    /// `uv_mapping`: the inner normal is evaluated at the surface's `<u, v, 0>`.
    UvMapped(Box<Normal>),
    Unsupported(Unsupported),
}

/// `finish {}` with POV-Ray's defaults (semantics reference §3.2). Albedo rescaling already applied.
#[derive(Debug, Clone, PartialEq)]
pub struct Finish {
    pub ambient: DVec3,
    pub emission: DVec3,
    pub diffuse: f64,
    pub diffuse_back: f64,
    pub brilliance: f64,
    pub phong: f64,
    pub phong_size: f64,
    pub specular: f64,
    /// As written; the Blinn exponent is `1/roughness`.
    pub roughness: f64,
    pub metallic: f64,
    pub reflection: Reflection,
    pub conserve_energy: bool,
    pub crand: f64,
    pub irid: Option<Irid>,
}

impl Default for Finish {
    fn default() -> Self {
        Finish {
            ambient: DVec3::splat(0.1),
            emission: DVec3::ZERO,
            diffuse: 0.6,
            diffuse_back: 0.0,
            brilliance: 1.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            roughness: 0.05,
            metallic: 0.0,
            reflection: Reflection::default(),
            conserve_energy: false,
            crand: 0.0,
            irid: None,
        }
    }
}

impl Finish {
    /// Whether `other` holds the same bits in every field (so `-0` and `0`, or two NaNs, are told
    /// apart as lowering's sharing keys tell them apart). Lets evaluation share one `Arc` between
    /// the objects that write the same `finish { ... }`.
    pub fn same_bits(&self, other: &Finish) -> bool {
        // Exhaustive, so that a new field cannot be left out of the comparison.
        let Finish {
            ambient,
            emission,
            diffuse,
            diffuse_back,
            brilliance,
            phong,
            phong_size,
            specular,
            roughness,
            metallic,
            reflection,
            conserve_energy,
            crand,
            irid,
        } = self;
        let Reflection {
            min,
            max,
            fresnel,
            falloff,
            exponent,
            metallic: reflection_metallic,
        } = reflection;
        let o = &other.reflection;
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        let same3 = |a: DVec3, b: DVec3| same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
        let same_irid = match (irid, &other.irid) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                let Irid {
                    amount,
                    thickness,
                    turbulence,
                } = a;
                same(*amount, b.amount)
                    && same(*thickness, b.thickness)
                    && same(*turbulence, b.turbulence)
            }
            _ => false,
        };
        same3(*ambient, other.ambient)
            && same3(*emission, other.emission)
            && same(*diffuse, other.diffuse)
            && same(*diffuse_back, other.diffuse_back)
            && same(*brilliance, other.brilliance)
            && same(*phong, other.phong)
            && same(*phong_size, other.phong_size)
            && same(*specular, other.specular)
            && same(*roughness, other.roughness)
            && same(*metallic, other.metallic)
            && same3(*min, o.min)
            && same3(*max, o.max)
            && *fresnel == o.fresnel
            && same(*falloff, o.falloff)
            && same(*exponent, o.exponent)
            && same(*reflection_metallic, o.metallic)
            && *conserve_energy == other.conserve_energy
            && same(*crand, other.crand)
            && same_irid
    }
}

/// Reflection in all its forms (semantics reference §3.6).
#[derive(Debug, Clone, PartialEq)]
pub struct Reflection {
    pub min: DVec3,
    pub max: DVec3,
    pub fresnel: bool,
    pub falloff: f64,
    /// As written (`reflection_exponent`/`exponent`); the output is `R^(1/exponent)`... see §3.3 step 8.
    pub exponent: f64,
    pub metallic: f64,
}

impl Default for Reflection {
    fn default() -> Self {
        Reflection {
            min: DVec3::ZERO,
            max: DVec3::ZERO,
            fresnel: false,
            falloff: 1.0,
            exponent: 1.0,
            metallic: 0.0,
        }
    }
}

/// Iridescence.
#[derive(Debug, Clone, PartialEq)]
pub struct Irid {
    pub amount: f64,
    pub thickness: f64,
    pub turbulence: f64,
}

/// `interior {}`.
#[derive(Debug, Clone, PartialEq)]
pub struct Interior {
    pub ior: f64,
    pub caustics: f64,
    pub dispersion: f64,
    pub dispersion_samples: u32,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub fade_color: DVec3,
    /// `media {}` blocks (not rendered yet).
    pub media: Vec<Unsupported>,
}

impl Default for Interior {
    fn default() -> Self {
        Interior {
            ior: 1.0,
            caustics: 0.0,
            dispersion: 1.0,
            dispersion_samples: 7,
            fade_distance: 0.0,
            fade_power: 0.0,
            fade_color: DVec3::ZERO,
            media: Vec::new(),
        }
    }
}

/// A light source (semantics reference §3.8), in world space.
#[derive(Debug, Clone, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    pub location: DVec3,
    pub color: DVec3,
    /// spotlight/cylinder/parallel target.
    pub point_at: DVec3,
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
    pub parallel: bool,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub shadowless: bool,
    pub area: Option<AreaLight>,
    /// `looks_like {}`: already translated to the light's location and transformed with it.
    pub looks_like: Option<Box<Object>>,
    pub projected_through: Option<Box<Object>>,
    pub media_interaction: bool,
    pub media_attenuation: bool,
    pub span: Span,
}

/// Kinds of light.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightKind {
    Point,
    Spot,
    Cylinder,
}

/// `area_light` parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaLight {
    pub axis1: DVec3,
    pub axis2: DVec3,
    pub size1: u32,
    pub size2: u32,
    pub adaptive: u32,
    pub jitter: bool,
    pub circular: bool,
    pub orient: bool,
    pub area_illumination: bool,
}

/// `sky_sphere {}`.
#[derive(Debug, Clone, PartialEq)]
pub struct SkySphere {
    /// Pigments bottom first.
    pub pigments: Vec<Pigment>,
    pub emission: DVec3,
    /// Sky space to world space.
    pub transform: Transform,
    pub span: Span,
}

/// `fog {}`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fog {
    /// 1 constant, 2 ground fog.
    pub fog_type: u32,
    pub distance: f64,
    pub color: Color,
    pub turbulence: Option<DVec3>,
    pub turb_depth: f64,
    pub octaves: u32,
    pub omega: f64,
    pub lambda: f64,
    pub offset: f64,
    pub alt: f64,
    pub up: DVec3,
    pub transform: Transform,
    pub span: Span,
}

/// `rainbow {}`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rainbow {
    pub direction: DVec3,
    pub angle: f64,
    pub width: f64,
    pub distance: f64,
    pub jitter: f64,
    pub up: DVec3,
    pub arc_angle: f64,
    pub falloff_angle: f64,
    pub color_map: ColorMap,
    pub span: Span,
}
