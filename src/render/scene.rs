//! The flat render scene: primitives, solids for inside tests, materials, lights, camera, sky.
//! No names, no spans; everything the tracer needs is resolved.

use glam::DVec3;

use super::camera::Camera;
use super::light::Light;
use super::shade::Finish;
use super::shapes::{PlacedShape, Placement};
use super::texture::{Pigment, Texture};
use crate::accel::Bvh;
use crate::color::Color;

/// Boolean properties of a primitive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PrimFlags {
    pub no_shadow: bool,
    pub no_image: bool,
    pub no_reflection: bool,
    pub double_illuminate: bool,
    /// `inverse` (after pushing CSG inversions down to the leaves): normal and inside swapped.
    pub inverted: bool,
    /// `uv_mapping` on the object: its whole texture is evaluated at the surface's `<u, v, 0>`.
    pub uv_mapping: bool,
}

/// A traceable surface: a shape leaf with its material.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    pub shape: PlacedShape,
    pub texture: u32,
    pub interior_texture: Option<u32>,
    pub interior: u32,
    pub flags: PrimFlags,
    /// CSG/clip condition a hit point must satisfy (index into [`Geometry::constraints`]).
    pub constraint: Option<u32>,
    /// A kept `bounded_by`: the ray must meet this solid (or start inside it).
    pub bound: Option<u32>,
    /// POV-Ray's bounding-box cull (index into [`Geometry::cull_boxes`]): a ray is tested against
    /// this primitive only when it meets the box before its current nearest hit. Set only where the
    /// top-level object's box is smaller than its geometry (a `bounded_by` smaller than the object,
    /// kept or removed), since elsewhere the test cannot reject a hit.
    pub cull_box: Option<u32>,
}

/// A solid for inside tests (CSG siblings, clip objects, bounds, ray containers).
#[derive(Debug, Clone, PartialEq)]
pub enum Solid {
    Shape {
        shape: PlacedShape,
        inverted: bool,
    },
    /// Inside all of them (intersection).
    All(Vec<u32>),
    /// Inside any of them (union, merge).
    Any(Vec<u32>),
}

/// The leaves of one top-level CSG object, tested together in one space (the object's own when
/// some leaf needs a placement in render space): the ray is mapped there once for all of them, and
/// their conditions are evaluated there on solids stored in that space.
#[derive(Debug, Clone, PartialEq)]
pub struct CsgGroup {
    /// Group space to render space; `None` when the group's space is render space.
    pub placement: Option<Placement>,
    /// The leaves, in scene order.
    pub members: Vec<GroupMember>,
    /// The union of the members' bounds in group space (`None`: unbounded), tested first: in
    /// its own space a rotated object's box is much tighter than its render-space box.
    pub bounds: Option<super::ray::Aabb>,
    /// The group as one conjunction of convex solids, decided from their intervals along the
    /// ray, where it is one (see [`super::csg::intervals`]).
    pub plan: Option<super::csg::IntervalPlan>,
    /// A render-space ball around the plan's hits, tested first (see [`super::csg::ball`]).
    pub ball: Option<super::csg::ball::Ball>,
}

/// A leaf of a [`CsgGroup`].
#[derive(Debug, Clone, PartialEq)]
pub struct GroupMember {
    /// Its primitive (texture, flags, and the shape in render space for the hit's normal).
    pub prim: u32,
    /// The shape in group space.
    pub shape: PlacedShape,
    /// The conditions its hits must satisfy, on solids in group space (index into
    /// [`Geometry::constraints`]).
    pub constraint: Option<u32>,
    /// The same conditions as one list of shapes (in group space) the point must be inside
    /// (`true`) or outside, where they reduce to that (`None`: test `constraint`).
    /// Cheapest tests first.
    pub flat: Option<Vec<(super::flat::InsideTest, bool)>>,
    /// A box in group space around every hit that can pass the conditions, slightly enlarged
    /// (`None`: unbounded): rays that miss it, or meet it only beyond the nearest hit so far, skip
    /// the leaf.
    pub bounds: Option<super::ray::Aabb>,
    /// The leaf as a sphere with sphere conditions, where it is one (no placements): walked
    /// from its two roots, computed once (see [`super::flat::SphereLeaf`]).
    pub sphere: Option<super::flat::SphereLeaf>,
}

/// One condition: the point must be inside (`true`) or outside (`false`) the solid.
pub type Condition = (u32, bool);

/// All geometry.
#[derive(Debug, Clone, Default)]
pub struct Geometry {
    pub prims: Vec<Primitive>,
    /// BVH over `bounded` (item `i` is primitive `bounded[i]`, or group `bounded[i] & !GROUP` when
    /// [`Geometry::GROUP`] is set).
    pub bvh: Bvh,
    pub bounded: Vec<u32>,
    /// The BVH's leaves of plain spheres, gathered for testing four at a time.
    pub sphere_leaves: super::sphere_block::SphereLeaves,
    /// Infinite primitives (planes, unbounded CSG leaves) and groups, tested for every ray.
    pub unbounded: Vec<u32>,
    /// CSG objects whose leaves are tested together (their primitives are in no list above).
    pub groups: Vec<CsgGroup>,
    pub solids: Vec<Solid>,
    pub constraints: Vec<Vec<Condition>>,
    /// Boxes of [`Primitive::cull_box`].
    pub cull_boxes: Vec<super::ray::Aabb>,
    /// Top-level objects for the initial ray container: `(solid, interior)`.
    pub containers: Vec<(u32, u32)>,
    /// The entries of `unbounded` and `bounded` as one prepared list, when they are few enough to
    /// be tested without the BVH (see [`super::flat`]).
    pub flat: Option<super::flat::Flat>,
    /// The entries of `unbounded` as prepared planes, where they are all plain planes and the
    /// BVH tests the bounded entries (`flat` is `None`).
    pub planes: Option<super::planes::PlainPlanes>,
}

impl Geometry {
    /// Marks an entry of [`Geometry::bounded`] or [`Geometry::unbounded`] as a group.
    pub const GROUP: u32 = 1 << 31;
}

/// An interior.
#[derive(Debug, Clone, PartialEq)]
pub struct Interior {
    pub ior: f64,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub fade_color: DVec3,
    /// Fog and media exist inside (`hollow`).
    pub hollow: bool,
    /// `dispersion`: how much the ior grows from the red end of the spectrum to the violet end
    /// (a ratio; 1 is none).
    pub dispersion: f64,
    /// `dispersion_samples`: the spectral bands a dispersed refraction is split into.
    pub dispersion_samples: u32,
}

/// One `sky_sphere` layer.
#[derive(Debug, Clone, PartialEq)]
pub struct SkyLayer {
    /// Pigments top first, evaluated at the sky-space ray direction.
    pub pigments: Vec<Pigment>,
    pub emission: DVec3,
    pub sky_from_render: Option<glam::DAffine3>,
}

/// What rays that hit nothing see.
#[derive(Debug, Clone, PartialEq)]
pub struct Sky {
    /// Last declared first.
    pub spheres: Vec<SkyLayer>,
    /// Background colour, filter/transmit as POV-Ray keeps them for this language version.
    pub background: Color,
    /// Rainbows: POV-Ray adds them to every ray through the atmosphere (hit or not), before fog.
    pub rainbows: Vec<Rainbow>,
}

/// `rainbow {}`, prepared as POV-Ray prepares it: an orthonormal frame and angles in radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Rainbow {
    /// Unit direction away from the sun (`direction`).
    pub antisolar: DVec3,
    /// Unit `up`, made perpendicular to `antisolar`, and `up × antisolar`.
    pub up: DVec3,
    pub right: DVec3,
    /// Angle of the inner edge (`angle − width/2`) and the width, radians.
    pub angle: f64,
    pub width: f64,
    pub distance: f64,
    pub jitter: f64,
    /// Half the `arc_angle`, half the `falloff_angle` and their difference, radians.
    pub arc_angle: f64,
    pub falloff_angle: f64,
    pub falloff_width: f64,
    /// Looked up at the position across the band (0 inner edge, 1 outer).
    pub color_map: crate::desc::ColorMap,
}

/// `fog {}`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fog {
    pub ground: bool,
    pub distance: f64,
    pub color: Color,
    pub offset: f64,
    pub alt: f64,
    pub up: DVec3,
    /// `turbulence` thins the fog along each ray by a noise value (`None`: uniform fog).
    pub turbulence: Option<FogTurbulence>,
}

/// A fog's turbulence: POV-Ray scales the fog depth of a ray by
/// `1 - exp(-depth / distance) * min(1, turbulence(mid-point * amount) * turb_depth)`.
#[derive(Debug, Clone, PartialEq)]
pub struct FogTurbulence {
    /// Multiplies the segment's mid-point (per axis) before the noise lookup.
    pub amount: DVec3,
    /// `turb_depth`.
    pub depth: f64,
    pub fbm: crate::pattern::noise::Fbm,
    /// The scene's `noise_generator`.
    pub noise_generator: u32,
}

/// Global settings the tracer uses.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub ambient_light: DVec3,
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    /// Language version below 3.7: legacy opacity formula and background.
    pub legacy: bool,
    /// What the `+Q` quality level lets the tracer compute.
    pub quality: Quality,
}

/// What POV-Ray's quality level (`+Q0` .. `+Q9`) turns on, as POV-Ray 3.7's `QualityFlags` do.
/// Levels above 9 are 9.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quality {
    /// 0 and 1: each surface shows its pigment colour, unlit and opaque.
    pub ambient_only: bool,
    /// 4 and up: light is blocked by objects (shadow rays).
    pub shadows: bool,
    /// 5 and up: area lights are sampled over their area.
    pub area_lights: bool,
    /// 6 and up: transmitted and refracted rays.
    pub refractions: bool,
    /// 8 and up: reflected rays.
    pub reflections: bool,
    /// 8 and up: normal perturbation (`normal { }`).
    pub normals: bool,
}

impl Quality {
    /// The flags of quality level `level`.
    pub fn level(level: u32) -> Quality {
        Quality {
            ambient_only: level <= 1,
            shadows: level >= 4,
            area_lights: level >= 5,
            refractions: level >= 6,
            reflections: level >= 8,
            normals: level >= 8,
        }
    }
}

impl Default for Quality {
    /// Level 9, POV-Ray's default: everything.
    fn default() -> Self {
        Quality::level(9)
    }
}

/// How output values are encoded (semantics reference §2.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GammaMode {
    /// No gamma handling: the computed numbers are written as they are.
    Off,
    /// Gamma handling on: values are decoded with `assumed_gamma` and encoded with the file gamma.
    Assumed(f64),
}

/// Which features the scene uses, so that the tracer skips what is absent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Features {
    /// Some pigment has filter or transmit (transmitted rays, filtered shadows).
    pub transparency: bool,
    pub reflection: bool,
    /// Some interior has ior ≠ 1.
    pub refraction: bool,
    pub interior_fade: bool,
    pub fog: bool,
    pub csg: bool,
    pub area_lights: bool,
    /// Some pigment is not a single colour.
    pub varying_textures: bool,
    pub highlights: bool,
    /// Some texture is uv-mapped: hits compute their surface uv coordinates.
    pub uv_mapping: bool,
    /// Some interior has `dispersion` ≠ 1: refracted rays may split into spectral bands.
    pub dispersion: bool,
    /// Some mesh triangle has a texture per corner.
    pub corner_textures: bool,
}

/// The flat render scene.
#[derive(Debug, Clone)]
pub struct Scene {
    pub camera: Camera,
    pub geometry: Geometry,
    pub textures: Vec<Texture>,
    pub finishes: Vec<Finish>,
    pub interiors: Vec<Interior>,
    pub lights: Vec<Light>,
    pub sky: Sky,
    pub fogs: Vec<Fog>,
    pub settings: Settings,
    pub gamma: GammaMode,
    pub features: Features,
    /// Boxes around the shadow casters, for shadow rays of scenes tested without the BVH.
    pub shadow_casters: super::shadow_casters::ShadowCasters,
    /// Textures and lights the tracer shades through its solid-colour path.
    pub shade_plan: super::shade_plan::ShadePlan,
}
