//! Patterns, colour maps, wave forms, turbulence and warps, as the scene describes them.
//!
//! A pattern maps a point in pattern space to a number in [0, 1] (discrete patterns such as checker
//! give 0, 1, 2, ... indices into their blend list); maps turn the number into a colour, pigment,
//! normal or texture. The render stage evaluates these; this module only describes them.

use std::sync::Arc;

use glam::DVec3;

use super::{Color, Object, Transform, Unsupported};

/// A pattern with its value modifiers.
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern {
    pub kind: PatternKind,
    pub wave: Wave,
    /// `frequency` (default 1; discrete patterns ignore it).
    pub frequency: f64,
    pub phase: f64,
    /// Classic `turbulence` written in the pattern block (acts innermost, see §4.6 of the reference).
    pub turbulence: Option<Turbulence>,
    /// `warp {}`s and transforms in the order written, inside the pattern's own space.
    pub warps: Vec<Warp>,
    /// `noise_generator` for this pattern (None: the global setting).
    pub noise_generator: Option<u32>,
}

impl Pattern {
    /// A pattern with default modifiers.
    pub fn new(kind: PatternKind) -> Pattern {
        Pattern {
            kind,
            wave: Wave::Ramp,
            frequency: 1.0,
            phase: 0.0,
            turbulence: None,
            warps: Vec::new(),
            noise_generator: None,
        }
    }
}

/// Classic turbulence parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turbulence {
    pub amount: DVec3,
    pub octaves: u32,
    pub omega: f64,
    pub lambda: f64,
}

impl Turbulence {
    /// `turbulence v` with POV-Ray's defaults (octaves 6, omega 0.5, lambda 2).
    pub fn new(amount: DVec3) -> Turbulence {
        Turbulence {
            amount,
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

/// Wave forms applied to a pattern's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Wave {
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    Poly(f64),
}

/// `warp {}` and pattern transforms, applied in order.
#[derive(Debug, Clone, PartialEq)]
pub enum Warp {
    /// A transform inside the pattern (stored so that warps and transforms keep their relative order).
    Transform(Transform),
    Turbulence(Turbulence),
    Repeat {
        direction: DVec3,
        offset: DVec3,
        flip: DVec3,
    },
    BlackHole {
        center: DVec3,
        radius: f64,
        strength: f64,
        falloff: f64,
        inverse: bool,
        repeat: Option<DVec3>,
        turbulence: Option<DVec3>,
    },
    Cylindrical {
        orientation: DVec3,
        dist_exp: f64,
    },
    Spherical {
        orientation: DVec3,
        dist_exp: f64,
    },
    Toroidal {
        orientation: DVec3,
        dist_exp: f64,
        major_radius: f64,
    },
    Planar {
        orientation: DVec3,
        offset: f64,
    },
    Unsupported(Unsupported),
}

/// Crackle's options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrackleForm {
    pub form: DVec3,
    pub metric: f64,
    pub offset: f64,
    pub solid: bool,
}

/// The pattern functions. Parameters are as written in the scene.
#[derive(Debug, Clone, PartialEq)]
pub enum PatternKind {
    Agate {
        turbulence: f64,
    },
    Average,
    Boxed,
    Brick {
        size: DVec3,
        mortar: f64,
    },
    Bozo,
    Bumps,
    Cells,
    Checker,
    Crackle(CrackleForm),
    Cylindrical,
    Dents,
    Gradient(DVec3),
    Granite,
    Hexagon,
    Leopard,
    Mandel {
        iterations: u32,
        exponent: u32,
    },
    Marble,
    Onion,
    Planar,
    Quilted {
        control0: f64,
        control1: f64,
    },
    Radial,
    Ripples,
    Spherical,
    Spiral1 {
        arms: f64,
    },
    Spiral2 {
        arms: f64,
    },
    Spotted,
    Square,
    Triangular,
    Waves,
    Wood,
    Wrinkles,
    /// `object { O }` pattern: 1 inside, 0 outside.
    Object(Arc<Object>),
    /// `image_pattern {}` (also the pattern of `image_map` pigments and `bump_map` normals, which
    /// carries their warps).
    Image(Arc<crate::desc::ImageMap>),
    /// `function { ... }` pattern.
    Function(Arc<crate::desc::FunctionRef>),
    /// `pigment_pattern { P }`: the grey value (`0.297 r + 0.589 g + 0.114 b`) of the pigment.
    PigmentPattern(Arc<crate::desc::Pigment>),
    /// A pattern we cannot evaluate yet.
    Unsupported(Unsupported),
}

/// An opaque handle to a user function compiled by the interpreter (see `eval::function`).
#[derive(Debug, Clone, PartialEq)]
pub struct FunctionRef {
    /// The compiled function (a small expression tree over x, y, z).
    pub body: crate::desc::FnExpr,
}

/// A user function body as an expression tree, evaluated at render time for function patterns.
#[derive(Debug, Clone, PartialEq)]
pub enum FnExpr {
    Const(f64),
    /// Parameter `i` (x, y, z are 0, 1, 2 for pattern functions).
    Param(usize),
    Unary(crate::syntax::ast::UnOp, Box<FnExpr>),
    Binary(crate::syntax::ast::BinOp, Box<FnExpr>, Box<FnExpr>),
    Ternary(Box<FnExpr>, Box<FnExpr>, Box<FnExpr>),
    /// A built-in float function (`sin`, `sqrt`, `f_noise3d`, ...) by name.
    Builtin(&'static str, Vec<FnExpr>),
    /// Another user function.
    Call(Arc<FunctionRef>, Vec<FnExpr>),
    /// One component of a vector- or colour-valued user function called with float arguments
    /// (`P(x, y, z).red`, `T(x, y, z).x`, `.gray`): the weights times its value read as
    /// `<x|red, y|green, z|blue, filter, transmit>`.
    VectorMember(
        Arc<crate::eval::value::VectorFunction>,
        [f64; 5],
        Vec<FnExpr>,
    ),
    /// `function { pattern { ... } }`: the pattern's value (warps, turbulence, frequency, phase and
    /// wave form included) at the point `<x, y, z>` of the function's three parameters.
    Pattern(Arc<crate::pattern::Pattern>),
}

/// A colour map: `(value, colour)` entries in ascending order of value.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ColorMap {
    pub entries: Vec<(f64, Color)>,
}
