//! The values an SDL expression or declaration can have.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use glam::{DVec2, DVec3};

use crate::color::Color;
use crate::desc;
use crate::diagnostics::Span;
use crate::syntax::ast;

/// A 2- to 5-component vector as SDL has them (`<1,2>`, `x`, `<1,2,3,4,5>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vector {
    /// Number of components in use (2..=5).
    pub len: u8,
    /// The components; those past `len` are zero.
    pub c: [f64; 5],
}

impl Vector {
    /// A vector from its components (at most five are kept).
    pub fn new(comps: &[f64]) -> Vector {
        let mut c = [0.0; 5];
        let n = comps.len().min(5);
        c[..n].copy_from_slice(&comps[..n]);
        Vector { len: n as u8, c }
    }

    /// A 3-vector.
    pub fn v3(v: DVec3) -> Vector {
        Vector::new(&[v.x, v.y, v.z])
    }

    /// The first three components (missing ones are zero).
    pub fn to_dvec3(&self) -> DVec3 {
        DVec3::new(self.c[0], self.c[1], self.c[2])
    }

    /// The first two components.
    pub fn to_dvec2(&self) -> DVec2 {
        DVec2::new(self.c[0], self.c[1])
    }

    /// The components in use.
    pub fn comps(&self) -> &[f64] {
        &self.c[..self.len as usize]
    }

    /// This vector with `len` components (padded with zeros or cut).
    pub fn resized(&self, len: u8) -> Vector {
        let mut c = self.c;
        for v in c.iter_mut().skip(len as usize) {
            *v = 0.0;
        }
        Vector { len, c }
    }
}

/// A (possibly multi-dimensional) SDL array. Elements are stored row-major; `None` is an element that
/// was never assigned.
#[derive(Debug, Clone)]
pub struct Array<'a> {
    pub dims: Vec<usize>,
    pub elems: Vec<Option<Value<'a>>>,
    /// Where the array was created (for messages).
    pub span: Span,
}

impl<'a> Array<'a> {
    /// An array of the given dimensions with no element assigned.
    pub fn new(dims: Vec<usize>, span: Span) -> Array<'a> {
        let n = dims.iter().product();
        Array {
            dims,
            elems: vec![None; n],
            span,
        }
    }

    /// The flat index of a full index tuple, or `None` when out of range or of the wrong arity.
    pub fn flat_index(&self, idx: &[usize]) -> Option<usize> {
        if idx.len() != self.dims.len() {
            return None;
        }
        let mut flat = 0;
        for (i, d) in idx.iter().zip(&self.dims) {
            if i >= d {
                return None;
            }
            flat = flat * d + i;
        }
        Some(flat)
    }
}

/// The element kind POV-Ray's typed arrays keep: all elements of an array have the same one.
fn element_kind(v: &Value<'_>) -> (&'static str, u8) {
    match v {
        Value::Vector(v) if v.len == 5 => ("color", 0),
        Value::Vector(v) => ("vector", v.len),
        other => (other.type_name(), 0),
    }
}

impl<'a> Array<'a> {
    /// The type an element must have to be stored here, if an element is already assigned: `None`
    /// when `v` fits, else the type name of the existing elements.
    pub fn type_mismatch(&self, v: &Value<'a>) -> Option<&'static str> {
        let existing = self.elems.iter().flatten().next()?;
        let (a, b) = (element_kind(existing), element_kind(v));
        if a == b { None } else { Some(a.0) }
    }
}

/// A user function (`function (x, y) { ... }`), compiled to an expression tree.
#[derive(Debug, Clone, PartialEq)]
pub struct FunctionValue {
    /// Parameter names (`x, y, z` for `function { ... }`).
    pub params: Vec<ast::Name>,
    /// The compiled body, shared with render-time function patterns.
    pub func: Arc<desc::FunctionRef>,
    /// For `function { transform {...} }` and `function { pigment {...} }`: what a call from the scene
    /// language gives (a vector or a colour); `func` is then the unsupported marker.
    pub vector: Option<VectorFunction>,
    pub span: Span,
}

/// The vector- and colour-valued kinds of user function.
#[derive(Debug, Clone, PartialEq)]
pub enum VectorFunction {
    /// `function { transform { T } }`: `F(x, y, z)` is the transformed point.
    Transform(desc::Transform),
    /// `function { pigment { P } }`: `F(x, y, z)` is the colour there.
    Pigment(Arc<crate::lower::probe::PigmentProbe>),
    /// A spline called inside a function (`S(x).y`): the spline's vector at the first argument.
    Spline(SplineValue),
}

/// Spline kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SplineKind {
    Linear,
    Quadratic,
    Cubic,
    Natural,
}

/// A `spline { ... }`: control points sorted by parameter value.
#[derive(Debug, Clone, PartialEq)]
pub struct SplineValue {
    pub kind: SplineKind,
    pub points: Vec<(f64, Vector)>,
    pub span: Span,
}

/// Any value of the scene language.
///
/// Kept at 56 bytes (a vector or colour and the tag): every expression returns one, and a loop body
/// evaluates thousands, so the large descriptions (pigments, normals, transforms, interiors) are
/// boxed. Unboxed, moving values (`memcpy`) was 63M of the 292M instructions of the 10,000-sphere
/// bench scene at 32x24 (callgrind).
#[derive(Debug, Clone)]
pub enum Value<'a> {
    Float(f64),
    Vector(Vector),
    Color(Color),
    String(Arc<str>),
    Array(Rc<RefCell<Array<'a>>>),
    Macro(&'a ast::MacroDef),
    Function(Arc<FunctionValue>),
    Spline(Rc<SplineValue>),
    Object(Box<desc::Object>),
    /// An object that contains light sources (`union { light_source {...} sphere {...} }`): the lights
    /// are global but move with the object when it is placed with `object { Id transforms }`.
    ObjectWithLights(Box<desc::Object>, Vec<desc::Light>),
    Texture(desc::Texture),
    Pigment(Box<desc::Pigment>),
    Normal(Box<desc::Normal>),
    Finish(Arc<desc::Finish>),
    Interior(Box<desc::Interior>),
    /// `material { texture {...} interior {...} }`.
    Material(Option<desc::Texture>, Option<Box<desc::Interior>>),
    Transform(Box<desc::Transform>),
    ColorMap(desc::ColorMap),
    PigmentMap(Vec<(f64, desc::Pigment)>),
    NormalMap(Vec<(f64, desc::Normal)>),
    TextureMap(Vec<(f64, desc::Texture)>),
    SlopeMap(Vec<(f64, DVec2)>),
    Camera(Box<crate::eval::scene::CameraValue>),
    Light(Box<desc::Light>),
    Fog(Box<desc::Fog>),
    SkySphere(Box<desc::SkySphere>),
    Rainbow(Box<desc::Rainbow>),
}

const _: () = assert!(std::mem::size_of::<Value<'static>>() <= 56);

impl<'a> Value<'a> {
    /// The type's name as used in messages ("float", "vector", "texture", ...).
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Float(_) => "float",
            Value::Vector(_) => "vector",
            Value::Color(_) => "color",
            Value::String(_) => "string",
            Value::Array(_) => "array",
            Value::Macro(_) => "macro",
            Value::Function(_) => "function",
            Value::Spline(_) => "spline",
            Value::Object(_) | Value::ObjectWithLights(..) => "object",
            Value::Texture(_) => "texture",
            Value::Pigment(_) => "pigment",
            Value::Normal(_) => "normal",
            Value::Finish(_) => "finish",
            Value::Interior(_) => "interior",
            Value::Material(..) => "material",
            Value::Transform(_) => "transform",
            Value::ColorMap(_) => "color_map",
            Value::PigmentMap(_) => "pigment_map",
            Value::NormalMap(_) => "normal_map",
            Value::TextureMap(_) => "texture_map",
            Value::SlopeMap(_) => "slope_map",
            Value::Camera(_) => "camera",
            Value::Light(_) => "light_source",
            Value::Fog(_) => "fog",
            Value::SkySphere(_) => "sky_sphere",
            Value::Rainbow(_) => "rainbow",
        }
    }

    /// Drops the value, without the out-of-line drop glue for floats, vectors and colours (they own
    /// no memory). The expression paths drop a float per operand, and the glue call was 18
    /// instructions each time (150,000 times on the 10,000-sphere bench scene).
    #[inline(always)]
    pub fn discard(self) {
        match self {
            v @ (Value::Float(_) | Value::Vector(_) | Value::Color(_)) => std::mem::forget(v),
            other => drop(other),
        }
    }

    /// A copy for storing under a new name: arrays are copied element by element (SDL arrays have
    /// value semantics on `#declare B = A;`), everything else is an ordinary clone.
    pub fn deep_clone(&self) -> Value<'a> {
        match self {
            Value::Array(a) => {
                let a = a.borrow();
                let copy = Array {
                    dims: a.dims.clone(),
                    elems: a
                        .elems
                        .iter()
                        .map(|e| e.as_ref().map(Value::deep_clone))
                        .collect(),
                    span: a.span,
                };
                Value::Array(Rc::new(RefCell::new(copy)))
            }
            other => other.clone(),
        }
    }
}
