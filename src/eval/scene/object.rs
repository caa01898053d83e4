//! Objects: dispatch on the block keyword, `object { Id ... }`, CSG, and the object modifiers of
//! reference §5.2a (transforms moving what is already attached, texture layering, flags...).

use super::args::{Body, check_ident, unexpected, wrong_type};
use super::finish::FinishExtras;
use super::interior::{apply_extras, interior_block, material_block};
use super::pigment::skip_block;
use super::texture::{default_texture, edit_plain, texture_block, top_plain};
use super::transform::{transform_light, transform_object};
use super::xform::transform_item;
use crate::desc::{CsgOp, Light, Object, ObjectFlags, Shape, Transform, Unsupported};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Item, ItemKind};

/// Shapes we describe.
pub const SHAPE_KEYWORDS: &[&str] = &[
    "sphere",
    "plane",
    "box",
    "cylinder",
    "cone",
    "torus",
    "disc",
    "triangle",
    "smooth_triangle",
    "mesh",
    "mesh2",
    "polygon",
    "quadric",
    "poly",
    "cubic",
    "quartic",
    "text",
];

/// CSG keywords.
pub const CSG_KEYWORDS: &[&str] = &["union", "merge", "intersection", "difference"];

/// Shapes POV-Ray has that we keep as `Shape::Unsupported`.
pub const UNSUPPORTED_SHAPES: &[&str] = &[
    "blob",
    "lathe",
    "sor",
    "prism",
    "superellipsoid",
    "height_field",
    "isosurface",
    "julia_fractal",
    "sphere_sweep",
    "bicubic_patch",
    "ovus",
    "lemon",
    "parametric",
    "polynomial",
    "light_group",
];

/// Whether a block keyword makes an object.
pub fn is_object_keyword(k: &str) -> bool {
    k == "object"
        || SHAPE_KEYWORDS.contains(&k)
        || CSG_KEYWORDS.contains(&k)
        || UNSUPPORTED_SHAPES.contains(&k)
}

/// Modifier keywords (for did-you-mean lists).
pub const MODIFIER_KEYWORDS: &[&str] = &[
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
    "texture",
    "pigment",
    "normal",
    "finish",
    "interior",
    "interior_texture",
    "material",
    "no_shadow",
    "no_image",
    "no_reflection",
    "no_radiosity",
    "double_illuminate",
    "hollow",
    "inverse",
    "clipped_by",
    "bounded_by",
    "uv_mapping",
    "sturm",
    "photons",
    "radiosity",
    "split_union",
    "cutaway_textures",
];

/// An object under construction, with the lights written inside it (CSG) and the deprecated interior
/// settings from its finishes.
#[derive(Debug, Clone)]
pub struct ObjectValue {
    pub obj: Object,
    pub lights: Vec<Light>,
    pub extras: FinishExtras,
}

impl ObjectValue {
    /// A new object of this shape, untransformed and untextured.
    pub fn new(shape: Shape, span: Span) -> ObjectValue {
        ObjectValue {
            obj: Object {
                shape,
                transform: Transform::IDENTITY,
                texture: None,
                interior_texture: None,
                interior: None,
                flags: ObjectFlags::default(),
                clipped_by: Vec::new(),
                bounded_by: Vec::new(),
                uv_mapping: false,
                span,
            },
            lights: Vec::new(),
            extras: FinishExtras::default(),
        }
    }

    /// From a declared value.
    pub fn from_value(v: Value<'_>, span: Span) -> Result<ObjectValue, Diag> {
        match v {
            Value::Object(o) => Ok(ObjectValue {
                obj: *o,
                lights: Vec::new(),
                extras: FinishExtras::default(),
            }),
            Value::ObjectWithLights(o, lights) => Ok(ObjectValue {
                obj: *o,
                lights,
                extras: FinishExtras::default(),
            }),
            Value::Light(l) => {
                let mut ov = ObjectValue::new(
                    Shape::Csg {
                        op: CsgOp::Union,
                        children: Vec::new(),
                    },
                    span,
                );
                ov.lights.push(*l);
                Ok(ov)
            }
            other => Err(wrong_type(span, "an object", &other)),
        }
    }

    /// As a value for `#declare`.
    pub fn into_value<'a>(self) -> Value<'a> {
        if self.lights.is_empty() {
            Value::Object(Box::new(self.obj))
        } else {
            Value::ObjectWithLights(Box::new(self.obj), self.lights)
        }
    }

    /// Applies an object transform to the object, everything attached and its lights.
    pub fn transform(&mut self, t: &Transform) {
        transform_object(&mut self.obj, t);
        for l in &mut self.lights {
            transform_light(l, t);
        }
    }

    /// Whether this is only a container of lights (a union of light sources).
    pub fn is_light_container(&self) -> bool {
        matches!(&self.obj.shape, Shape::Csg { children, .. } if children.is_empty())
            && !self.lights.is_empty()
    }
}

/// Completes a top-level object: the `#default` texture goes on an untextured object and the
/// deprecated finish interior settings go into its interior (reference §4.1).
pub fn complete_top_level(ip: &Interp<'_>, ov: &mut ObjectValue) {
    if ov.obj.texture.is_none() {
        ov.obj.texture = Some(default_texture(ip, ov.obj.span));
    }
    apply_pending_extras(ov);
}

fn apply_pending_extras(ov: &mut ObjectValue) {
    if !ov.extras.is_empty() {
        let mut i = ov.obj.interior.take().unwrap_or_default();
        apply_extras(&mut i, &ov.extras);
        ov.obj.interior = Some(i);
        ov.extras = FinishExtras::default();
    }
}

/// Finishes a block-built object (CSG and meshes share this with [`object_block`]).
pub fn close_object(ov: &mut ObjectValue) {
    apply_pending_extras(ov);
}

/// Reads any object block (shape, CSG, `object {}`, unsupported shape).
pub fn object_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<ObjectValue, Diag> {
    let kw = blk.keyword;
    ip.scene.objects_made += 1;
    if ip.scene.objects_made > super::MAX_OBJECTS {
        return Err(Diag::error(
            span,
            format!(
                "more than {} objects: is a loop endless?",
                super::MAX_OBJECTS
            ),
        )
        .with_label("this object would be one too many"));
    }
    let mut b = Body::of(blk, span);
    let mut ov = if kw == "object" {
        object_start(ip, &mut b, span)?
    } else if CSG_KEYWORDS.contains(&kw) {
        return csg_block(ip, blk, span);
    } else if UNSUPPORTED_SHAPES.contains(&kw) {
        skip_block(ip, blk)?;
        return Ok(ObjectValue::new(
            Shape::Unsupported(Unsupported {
                what: kw.to_string(),
                span,
            }),
            span,
        ));
    } else if kw == "text" {
        return super::text::text_block(ip, blk, span);
    } else if kw == "mesh" {
        return super::shapes::mesh_block(ip, blk, span);
    } else if kw == "mesh2" {
        return super::shapes::mesh2_block(ip, blk, span);
    } else {
        // `sphere { Id ... }` continues from a declared object, like `object { Id ... }`.
        if let Some(Item {
            kind: ItemKind::Expr(e),
            ..
        }) = b.peek(ip)?
            && let ast::ExprKind::Ident(n) = &e.kind
            && matches!(ip.lookup(n), Some(Value::Object(_)))
        {
            b.next(ip)?;
            let v = ip.eval_expr(e)?;
            ObjectValue::from_value(v, e.span)?
        } else {
            let shape = super::shapes::shape_args(ip, &mut b, kw, span)?;
            ObjectValue::new(shape, span)
        }
    };
    ov.obj.span = span;
    modifiers(ip, &mut b, &mut ov, kw)?;
    apply_pending_extras(&mut ov);
    Ok(ov)
}

/// The start of `object { ... }`: an identifier or an object block.
pub(super) fn object_start<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    span: Span,
) -> Result<ObjectValue, Diag> {
    let Some(first) = b.next(ip)? else {
        return Err(Diag::error(span, "empty object")
            .with_label("expected an object identifier or an object block"));
    };
    match &first.kind {
        ItemKind::Expr(e) => {
            check_ident(ip, first, "object", &[])?;
            let v = ip.eval_expr(e)?;
            ObjectValue::from_value(v, e.span)
        }
        ItemKind::Block(inner) if is_object_keyword(inner.keyword) => {
            object_block(ip, inner, first.span)
        }
        ItemKind::CondBlock {
            cond,
            then_keyword,
            else_keyword,
            block,
        } => {
            let k = if ip.condition(cond)? {
                *then_keyword
            } else {
                *else_keyword
            };
            if !CSG_KEYWORDS.contains(&k) {
                return Err(
                    Diag::error(first.span, format!("`{k}` cannot be chosen by #if here"))
                        .with_label("only CSG keywords are supported"),
                );
            }
            csg_body(ip, k, Body::of(block, first.span), first.span)
        }
        ItemKind::Block(inner) if inner.keyword == "light_source" => {
            let l = super::light::light_block(ip, inner, first.span)?;
            ObjectValue::from_value(Value::Light(Box::new(l)), first.span)
        }
        _ => Err(Diag::error(
            first.span,
            "expected an object identifier or an object block",
        )
        .with_label(format!("found {}", super::args::describe(first)))),
    }
}

/// The modifiers after a shape's arguments, to the end of the block.
pub fn modifiers<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    ov: &mut ObjectValue,
    kw: &str,
) -> Result<(), Diag> {
    while let Some(item) = b.next(ip)? {
        if shape_keyword(ip, b, ov, item)? || object_modifier(ip, b, ov, item)? {
            continue;
        }
        check_ident(ip, item, kw, &modifier_list(kw))?;
        return Err(unexpected(ip, item, kw, &modifier_list(kw)));
    }
    Ok(())
}

fn modifier_list(kw: &str) -> Vec<&'static str> {
    let mut v = MODIFIER_KEYWORDS.to_vec();
    match kw {
        "cylinder" | "cone" => v.push("open"),
        "mesh" | "mesh2" => v.extend(["inside_vector", "hierarchy"]),
        _ => {}
    }
    v
}

/// Shape-specific keywords that may follow the arguments (`open`).
fn shape_keyword<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    ov: &mut ObjectValue,
    item: &'a Item,
) -> Result<bool, Diag> {
    let ItemKind::Keyword(k) = item.kind else {
        return Ok(false);
    };
    match (&mut ov.obj.shape, k) {
        (Shape::Cylinder { open, .. } | Shape::Cone { open, .. }, "open") => {
            *open = b.opt_bool(ip)?;
            Ok(true)
        }
        (Shape::Mesh(_), "hierarchy") => {
            b.opt_bool(ip)?;
            Ok(true)
        }
        _ => Ok(false),
    }
}

/// One object modifier; `false` if `item` is not one.
pub fn object_modifier<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    ov: &mut ObjectValue,
    item: &'a Item,
) -> Result<bool, Diag> {
    if let Some(t) = transform_item(ip, b, item)? {
        ov.transform(&t);
        return Ok(true);
    }
    match &item.kind {
        ItemKind::Block(inner) => match inner.keyword {
            "texture" => {
                let (t, e) = texture_block(ip, inner, item.span)?;
                merge_extras(&mut ov.extras, e);
                // Each new texture goes on top (layers are bottom first).
                link_textures(&mut ov.obj.texture, t, item.span)?;
            }
            "pigment" | "normal" | "finish" => {
                // The default texture is copied only where it is used: an object's first
                // pigment/finish starts from it, later ones edit the layer already there.
                let tex = match &mut ov.obj.texture {
                    Some(t) => t,
                    none => none.insert(default_texture(ip, item.span)),
                };
                // On a patterned top layer POV-Ray layers a copy of the default texture over it,
                // which is the "cannot layer over a patterned texture" error.
                if top_plain(tex).is_none() {
                    check_layerable(tex, item.span)?;
                    tex.layers.extend(default_texture(ip, item.span).layers);
                }
                let Some(plain) = top_plain(tex) else {
                    unreachable!("a plain layer was just added")
                };
                let mut e = FinishExtras::default();
                edit_plain(ip, plain, inner, item.span, &mut e)?;
                merge_extras(&mut ov.extras, e);
            }
            "interior_texture" => {
                let (t, _) = texture_block(ip, inner, item.span)?;
                link_textures(&mut ov.obj.interior_texture, t, item.span)?;
            }
            "interior" => {
                let start = ov.obj.interior.take().unwrap_or_default();
                ov.obj.interior = Some(interior_block(ip, inner, item.span, start)?);
            }
            "material" => {
                let (t, i) = material_block(ip, inner, item.span)?;
                if let Some(t) = t {
                    link_textures(&mut ov.obj.texture, t, item.span)?;
                }
                if let Some(i) = i {
                    ov.obj.interior = Some(i);
                }
            }
            "clipped_by" | "bounded_by" => {
                let list = clip_list(ip, inner, item.span, ov)?;
                if inner.keyword == "clipped_by" {
                    ov.obj.clipped_by.extend(list);
                } else {
                    ov.obj.bounded_by.extend(list);
                }
            }
            "photons" | "radiosity" => skip_block(ip, inner)?,
            _ => return Ok(false),
        },
        ItemKind::Keyword(k) => {
            let f = &mut ov.obj.flags;
            match *k {
                "no_shadow" => f.no_shadow = true,
                "no_image" => f.no_image = b.opt_bool(ip)?,
                "no_reflection" => f.no_reflection = b.opt_bool(ip)?,
                "double_illuminate" => f.double_illuminate = b.opt_bool(ip)?,
                "hollow" => f.hollow = Some(b.opt_bool(ip)?),
                "inverse" => f.inverse = !f.inverse,
                "sturm" => f.sturm = b.opt_bool(ip)?,
                "uv_mapping" => {
                    if let Some(t) = &ov.obj.texture {
                        return Err(Diag::error(
                            item.span,
                            "uv_mapping must be specified before texture",
                        )
                        .with_label("the object already has a texture")
                        .with_note(t.span, "the texture"));
                    }
                    ov.obj.uv_mapping = true
                }
                "no_radiosity" | "cutaway_textures" => {}
                "split_union" => {
                    b.opt_bool(ip)?;
                }
                _ => return Ok(false),
            }
        }
        _ => return Ok(false),
    }
    Ok(true)
}

/// POV-Ray refuses to put a layer over a patterned (texture_map) texture.
fn check_layerable(tex: &crate::desc::Texture, span: Span) -> Result<(), Diag> {
    if matches!(
        tex.layers.last(),
        Some(crate::desc::TextureLayer::Mapped { .. })
    ) {
        return Err(Diag::error(span, "cannot layer over a patterned texture")
            .with_label("the object's texture is already a texture_map")
            .with_note(tex.span, "the patterned texture"));
    }
    Ok(())
}

/// Puts `new` (bottom layer first) on top of `existing` with POV-Ray's two layering errors
/// (`Link_Textures`): nothing goes over a patterned texture, and a patterned texture cannot go over
/// anything (it must be the only layer of its texture).
pub fn link_textures(
    existing: &mut Option<crate::desc::Texture>,
    new: crate::desc::Texture,
    span: Span,
) -> Result<(), Diag> {
    if let Some(old) = existing.as_ref() {
        check_layerable(old, span)?;
    }
    let below = existing.as_ref().is_some_and(|t| !t.layers.is_empty()) || new.layers.len() > 1;
    if below
        && matches!(
            new.layers.last(),
            Some(crate::desc::TextureLayer::Mapped { .. })
        )
    {
        let mut d = Diag::error(span, "cannot layer a patterned texture over another")
            .with_label("this texture is patterned, so it can only be the one layer of a texture");
        if let Some(old) = existing.as_ref() {
            d = d.with_note(old.span, "the texture it would go over");
        }
        return Err(d);
    }
    match existing {
        Some(old) => {
            old.layers.extend(new.layers);
            old.span = old.span.join(new.span);
        }
        None => *existing = Some(new),
    }
    Ok(())
}

fn merge_extras(into: &mut FinishExtras, e: FinishExtras) {
    if e.ior.is_some() {
        into.ior = e.ior;
    }
    if e.caustics.is_some() {
        into.caustics = e.caustics;
    }
    if e.refraction.is_some() {
        into.refraction = e.refraction;
    }
}

/// The objects of `clipped_by {}` / `bounded_by {}` (or the other list, with `bounded_by`/`clipped_by`).
fn clip_list<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    ov: &ObjectValue,
) -> Result<Vec<Object>, Diag> {
    let mut b = Body::of(blk, span);
    let mut out = Vec::new();
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Keyword("bounded_by") if blk.keyword == "clipped_by" => {
                out.extend(ov.obj.bounded_by.iter().cloned())
            }
            ItemKind::Keyword("clipped_by") if blk.keyword == "bounded_by" => {
                out.extend(ov.obj.clipped_by.iter().cloned())
            }
            ItemKind::Block(inner) if is_object_keyword(inner.keyword) => {
                out.push(object_block(ip, inner, item.span)?.obj)
            }
            ItemKind::Expr(e) => {
                check_ident(ip, item, blk.keyword, SHAPE_KEYWORDS)?;
                let v = ip.eval_expr(e)?;
                out.push(ObjectValue::from_value(v, e.span)?.obj);
            }
            _ => return Err(unexpected(ip, item, blk.keyword, SHAPE_KEYWORDS)),
        }
    }
    Ok(out)
}

/// `union`, `merge`, `intersection`, `difference`: children first, then modifiers.
pub fn csg_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<ObjectValue, Diag> {
    csg_body(ip, blk.keyword, Body::of(blk, span), span)
}

/// The body of a CSG block whose keyword is `kw` (also used for `#if ... merge { #else union { #end`).
pub fn csg_body<'a>(
    ip: &mut Interp<'a>,
    kw: &'static str,
    mut b: Body<'a>,
    span: Span,
) -> Result<ObjectValue, Diag> {
    let op = match kw {
        "union" => CsgOp::Union,
        "merge" => CsgOp::Merge,
        "intersection" => CsgOp::Intersection,
        _ => CsgOp::Difference,
    };
    let mut ov = ObjectValue::new(
        Shape::Csg {
            op,
            children: Vec::new(),
        },
        span,
    );
    let mut children: Vec<Object> = Vec::new();
    let mut lights: Vec<Light> = Vec::new();
    let mut modifiers_started: Option<Span> = None;
    while let Some(item) = b.next(ip)? {
        let child = match &item.kind {
            ItemKind::Block(inner) if is_object_keyword(inner.keyword) => {
                Some(object_block(ip, inner, item.span)?)
            }
            ItemKind::Block(inner) if inner.keyword == "light_source" => {
                let l = super::light::light_block(ip, inner, item.span)?;
                Some(ObjectValue::from_value(
                    Value::Light(Box::new(l)),
                    item.span,
                )?)
            }
            ItemKind::CondBlock {
                cond,
                then_keyword,
                else_keyword,
                block,
            } => {
                let k = if ip.condition(cond)? {
                    *then_keyword
                } else {
                    *else_keyword
                };
                Some(csg_body(ip, k, Body::of(block, item.span), item.span)?)
            }
            _ => None,
        };
        if let Some(mut c) = child {
            if let Some(m) = modifiers_started {
                return Err(Diag::error(
                    item.span,
                    format!("objects in a {kw} must come before its modifiers"),
                )
                .with_label("object after a modifier")
                .with_note(m, "the modifiers start here"));
            }
            apply_pending_extras(&mut c);
            let container = c.is_light_container();
            lights.append(&mut c.lights);
            if !container {
                children.push(c.obj);
            }
            continue;
        }
        // Put children in place before the first modifier so transforms reach them.
        if modifiers_started.is_none() {
            modifiers_started = Some(item.span);
            if let Shape::Csg { children: slot, .. } = &mut ov.obj.shape {
                *slot = std::mem::take(&mut children);
            }
            ov.lights = std::mem::take(&mut lights);
        }
        if object_modifier(ip, &mut b, &mut ov, item)? {
            continue;
        }
        check_ident(ip, item, kw, MODIFIER_KEYWORDS)?;
        return Err(unexpected(ip, item, kw, MODIFIER_KEYWORDS));
    }
    if modifiers_started.is_none() {
        if let Shape::Csg { children: slot, .. } = &mut ov.obj.shape {
            *slot = children;
        }
        ov.lights = lights;
    }
    if let Shape::Csg { children, .. } = &ov.obj.shape
        && children.is_empty()
        && ov.lights.is_empty()
    {
        ip.warn(span, format!("{kw} with no objects"));
    }
    apply_pending_extras(&mut ov);
    Ok(ov)
}
