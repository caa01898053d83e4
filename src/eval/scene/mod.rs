//! Scene blocks (objects, textures, pigments, finishes, camera, lights, global settings, background,
//! sky_sphere, fog) turned into [`crate::desc`] types: the "scene" part of the interpreter.
//!
//! The interpreter core hands over top-level statements ([`statement`]), scene blocks used as values
//! ([`block_value`], [`items_value`]) and `#default` ([`default_directive`]); [`finish`] completes the
//! description. Each block kind has its own module; [`args`] has the shared item reading.

pub mod args;
pub mod atmosphere;
pub mod camera;
pub mod finish;
pub mod global;
pub mod image;
pub mod interior;
pub mod light;
pub mod meshdata;
pub mod object;
pub mod pattern;
pub mod pigment;
pub mod shapes;
pub mod text;
pub mod texture;
pub mod transform;
pub mod xform;

#[cfg(test)]
mod tests;

use std::sync::Arc;

use crate::desc::{self, Finish, Pigment, PlainTexture, SceneDesc};
use crate::diagnostics::Span;
use crate::syntax::ast::{self, ItemKind};

use self::args::{Body, describe, unexpected};
use self::object::{complete_top_level, csg_body, is_object_keyword, object_block};
use super::interp::{Diag, Interp};
use super::value::Value;

/// How many objects a scene may build: an endless loop that adds objects must end in an error
/// before it exhausts memory (the iteration limit alone comes too late for that).
pub const MAX_OBJECTS: usize = 2_000_000;

/// What the top-level statements have built so far.
#[derive(Debug)]
pub struct SceneState<'a> {
    pub desc: SceneDesc,
    /// The `#default` texture (plain): black pigment and the default finish unless changed.
    pub default_texture: PlainTexture,
    /// The first camera's span, once a camera was seen (for the "more than one camera" warning).
    pub camera_seen: Option<Span>,
    /// Whether `noise_generator` was given in `global_settings`.
    pub noise_generator_set: bool,
    /// The first top-level statement (where scene-wide warnings point).
    pub first_statement: Option<Span>,
    /// Decoded image files by path, format and gamma handling (each file is read once).
    pub images: std::collections::HashMap<String, Arc<desc::ImageData>>,
    /// Objects built so far, nested ones included (bounded by [`MAX_OBJECTS`]).
    pub objects_made: usize,
    /// TrueType fonts read by `text` objects, by path (each file is read once).
    pub fonts: text::FontCache,
    /// The last finish block's result, shared by the next one that comes out the same (see
    /// [`SceneState::share_finish`]).
    last_finish: Option<Arc<Finish>>,
    _marker: std::marker::PhantomData<&'a ()>,
}

impl Default for SceneState<'_> {
    fn default() -> Self {
        SceneState {
            desc: SceneDesc::default(),
            default_texture: PlainTexture {
                pigment: Pigment::solid(crate::color::Color::BLACK),
                normal: None,
                finish: Arc::new(Finish::default()),
            },
            camera_seen: None,
            noise_generator_set: false,
            first_statement: None,
            images: std::collections::HashMap::new(),
            objects_made: 0,
            fonts: text::FontCache::default(),
            last_finish: None,
            _marker: std::marker::PhantomData,
        }
    }
}

impl SceneState<'_> {
    /// `f` in an `Arc`: the last finish block's own when `f` has the same bits, else a new one.
    ///
    /// A `finish { ... }` written in a loop body gives the same finish for every object; one shared
    /// `Arc` saves each object an allocation here and a free when the scene is dropped, and lets
    /// lowering recognise the finish by pointer (10,000 of each on the 10,000-sphere bench scene).
    pub fn share_finish(&mut self, f: Finish) -> Arc<Finish> {
        if let Some(last) = &self.last_finish
            && last.same_bits(&f)
        {
            return Arc::clone(last);
        }
        let shared = Arc::new(f);
        self.last_finish = Some(Arc::clone(&shared));
        shared
    }
}

/// A declared camera: its final vectors (POV-Ray only allows transforms after a camera identifier,
/// and applies them to the resolved vectors).
#[derive(Debug, Clone, Default)]
pub struct CameraValue {
    pub camera: desc::Camera,
}

const TOP_LEVEL_KEYWORDS: &[&str] = &[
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
    "union",
    "merge",
    "intersection",
    "difference",
    "object",
    "light_source",
    "camera",
    "global_settings",
    "background",
    "sky_sphere",
    "fog",
    "rainbow",
    "atmosphere",
    "media",
];

/// A top-level item that is not a directive (`sphere {...}`, `camera {...}`, `light_source {...}`, ...).
pub fn statement<'a>(interp: &mut Interp<'a>, item: &'a ast::Item) -> Result<(), Diag> {
    if interp.scene.first_statement.is_none() {
        interp.scene.first_statement = Some(item.span);
    }
    match &item.kind {
        ItemKind::Block(blk) => {
            let span = item.span;
            match blk.keyword {
                k if is_object_keyword(k) => {
                    let ov = object_block(interp, blk, span)?;
                    add_object(interp, ov);
                }
                "light_source" => {
                    let l = light::light_block(interp, blk, span)?;
                    interp.scene.desc.lights.push(l);
                }
                "camera" => {
                    let cam = camera::parse::camera_block(interp, blk, span)?;
                    if interp.scene.camera_seen.is_some() {
                        interp.warn(
                            span,
                            "more than one camera in the scene; ignoring the previous camera(s)",
                        );
                    }
                    interp.scene.camera_seen = Some(span);
                    interp.scene.desc.camera = cam;
                }
                "global_settings" => {
                    global::global_settings(interp, blk, span)?;
                    if has_keyword(blk, "noise_generator") {
                        interp.scene.noise_generator_set = true;
                    }
                }
                "background" => {
                    let c = atmosphere::background(interp, blk, span)?;
                    interp.scene.desc.background = Some(c);
                }
                "sky_sphere" => {
                    let s = atmosphere::sky_sphere(interp, blk, span)?;
                    interp.scene.desc.sky_spheres.push(s);
                }
                "fog" => {
                    let f = atmosphere::fog(interp, blk, span)?;
                    interp.scene.desc.fogs.push(f);
                }
                "rainbow" => {
                    let r = atmosphere::rainbow(interp, blk, span)?;
                    interp.scene.desc.rainbows.push(r);
                }
                // The old `default { ... }` without `#`.
                "default" => {
                    if let Some(ast::Body::Items(items)) = &blk.body {
                        default_directive(interp, items, span)?;
                    }
                }
                "atmosphere" | "media" => {
                    pigment::skip_block(interp, blk)?;
                    interp.scene.desc.unsupported.push(desc::Unsupported {
                        what: blk.keyword.to_string(),
                        span,
                    });
                }
                _ => {
                    return Err(unexpected(interp, item, "the scene", TOP_LEVEL_KEYWORDS)
                        .with_label(format!(
                            "`{}` cannot stand alone at the top level",
                            blk.keyword
                        )));
                }
            }
            Ok(())
        }
        ItemKind::CondBlock {
            cond,
            then_keyword,
            else_keyword,
            block,
        } => {
            let k = if interp.condition(cond)? {
                *then_keyword
            } else {
                *else_keyword
            };
            let ov = if object::CSG_KEYWORDS.contains(&k) {
                csg_body(interp, k, Body::of(block, item.span), item.span)?
            } else {
                return Err(Diag::error(
                    item.span,
                    format!("`#if` choosing `{k}` is only supported for CSG keywords"),
                )
                .with_label("conditional block keyword"));
            };
            add_object(interp, ov);
            Ok(())
        }
        _ => {
            args::check_ident(interp, item, "the scene", TOP_LEVEL_KEYWORDS)?;
            Err(Diag::error(
                item.span,
                "expected an object, a light, a camera or a directive",
            )
            .with_label(format!("found {}", describe(item)))
            .with_help("a declared object is placed with `object { Name }`"))
        }
    }
}

fn has_keyword(blk: &ast::Block, kw: &str) -> bool {
    match &blk.body {
        Some(ast::Body::Items(items)) => items
            .iter()
            .any(|i| matches!(i.kind, ItemKind::Keyword(k) if k == kw)),
        _ => false,
    }
}

/// Completes a top-level object and adds it (and its lights) to the scene.
fn add_object(interp: &mut Interp<'_>, mut ov: object::ObjectValue) {
    let container = ov.is_light_container();
    complete_top_level(interp, &mut ov);
    interp.scene.desc.lights.append(&mut ov.lights);
    if !container {
        interp.scene.desc.objects.push(ov.obj);
    }
}

/// The value of a scene block in expression position (`#declare T = texture {...}`).
pub fn block_value<'a>(
    interp: &mut Interp<'a>,
    block: &'a ast::Block,
    span: ast::Span,
) -> Result<Value<'a>, Diag> {
    Ok(match block.keyword {
        k if is_object_keyword(k) => object_block(interp, block, span)?.into_value(),
        "light_source" => Value::Light(Box::new(light::light_block(interp, block, span)?)),
        "texture" => Value::Texture(texture::texture_block(interp, block, span)?.0),
        "pigment" => Value::Pigment(Box::new(texture::declared_pigment(interp, block, span)?)),
        "normal" => {
            let start = interp.scene.default_texture.normal.as_deref().cloned();
            let n = texture::normal_block(interp, block, span, start)?;
            Value::Normal(Box::new(n.unwrap_or_else(|| texture::flat_normal(span))))
        }
        "finish" => {
            let start = (*interp.scene.default_texture.finish).clone();
            let (f, e) = finish::finish_block(interp, block, span, start)?;
            if !e.is_empty() {
                interp.warn(span, "ior, caustics and refraction in a declared finish are ignored; put them in interior {}");
            }
            Value::Finish(Arc::new(f))
        }
        "interior" => Value::Interior(Box::new(interior::interior_block(
            interp,
            block,
            span,
            desc::Interior::default(),
        )?)),
        "material" => {
            let (t, i) = interior::material_block(interp, block, span)?;
            Value::Material(t, i.map(Box::new))
        }
        "transform" => Value::Transform(Box::new(xform::transform_block(interp, block, span)?)),
        "color_map" | "colour_map" => {
            Value::ColorMap(pattern::color_map_block(interp, block, span)?)
        }
        "pigment_map" => Value::PigmentMap(pattern::pigment_map_block(interp, block, span)?),
        "normal_map" => Value::NormalMap(pattern::normal_map_block(interp, block, span)?),
        "texture_map" => Value::TextureMap(pattern::texture_map_block(interp, block, span)?),
        "slope_map" => Value::SlopeMap(pattern::slope_map_block(interp, block, span)?),
        "camera" => camera::parse::camera_value(interp, block, span)?,
        "fog" => Value::Fog(Box::new(atmosphere::fog(interp, block, span)?)),
        "sky_sphere" => Value::SkySphere(Box::new(atmosphere::sky_sphere(interp, block, span)?)),
        "rainbow" => Value::Rainbow(Box::new(atmosphere::rainbow(interp, block, span)?)),
        // Media and densities are not rendered: declared ones become unsupported stand-ins so that
        // the scene still evaluates (they are only ever used inside media, which is skipped).
        "density" => {
            pigment::skip_block(interp, block)?;
            Value::Pigment(Box::new(Pigment {
                kind: desc::PigmentKind::Unsupported(desc::Unsupported {
                    what: "density".into(),
                    span,
                }),
                transform: desc::Placement::IDENTITY,
                span,
            }))
        }
        "media" => {
            pigment::skip_block(interp, block)?;
            let mut i = desc::Interior::default();
            i.media.push(desc::Unsupported {
                what: "media".into(),
                span,
            });
            Value::Interior(Box::new(i))
        }
        other => {
            return Err(
                Diag::error(span, format!("`{other} {{...}}` cannot be used as a value"))
                    .with_label("not a value"),
            );
        }
    })
}

/// The value of a declaration right-hand side made of several items (`#declare C = color red 1 green 0.5;`).
pub fn items_value<'a>(
    interp: &mut Interp<'a>,
    items: &'a [ast::Item],
    span: ast::Span,
) -> Result<Value<'a>, Diag> {
    // `#if (C) merge { #else union { #end ... }` as a value (the result of a macro such as
    // shapes.inc's Bevelled_Text used as an argument).
    if let [
        item @ ast::Item {
            kind:
                ItemKind::CondBlock {
                    cond,
                    then_keyword,
                    else_keyword,
                    block,
                },
            ..
        },
    ] = items
    {
        let kw = if interp.condition(cond)? {
            *then_keyword
        } else {
            *else_keyword
        };
        if object::CSG_KEYWORDS.contains(&kw) {
            let mut ov = csg_body(interp, kw, Body::of(block, item.span), item.span)?;
            object::close_object(&mut ov);
            return Ok(ov.into_value());
        }
    }
    // `#declare T = texture {...} texture {...}`: a layered texture (later layers on top).
    if items
        .iter()
        .all(|i| matches!(&i.kind, ItemKind::Block(b) if b.keyword == "texture"))
    {
        let mut tex: Option<desc::Texture> = None;
        for item in items {
            if let ItemKind::Block(b) = &item.kind {
                let t = texture::texture_block(interp, b, item.span)?.0;
                object::link_textures(&mut tex, t, item.span)?;
            }
        }
        let layers = tex.map(|t| t.layers).unwrap_or_default();
        return Ok(Value::Texture(desc::Texture { layers, span }));
    }
    let mut b = Body::of_items(items, "declaration", span);
    let Some(first) = b.next(interp)? else {
        return Err(Diag::error(span, "a value is missing here"));
    };
    let c = b.color_from(interp, first)?;
    if let Some(extra) = b.next(interp)? {
        return Err(Diag::error(extra.span, "unexpected item in a colour value")
            .with_label(format!("found {}", describe(extra))));
    }
    Ok(Value::Color(c))
}

/// Completes the scene after the last statement.
pub fn finish<'a>(interp: &mut Interp<'a>) -> Result<SceneDesc, Diag> {
    let version = interp.effective_version();
    let span = interp.scene.first_statement.unwrap_or(Span::detached());
    // POV-Ray's two warnings about the gamma and version rules a scene falls under.
    if !interp.version_given {
        interp.warn(
            span,
            "this scene has no #version directive, so it is read as a POV-Ray 3.62 scene \
             (put `#version 3.7;` first for POV-Ray 3.7's rules)",
        );
    }
    if interp.scene.desc.global.assumed_gamma.is_none() {
        if version >= 3.7 {
            interp.warn(
                span,
                "assumed_gamma not specified, so gamma correction is on with assumed_gamma 1.0",
            );
        } else {
            interp.warn(
                span,
                "assumed_gamma not specified, so gamma correction is off for this pre-3.7 scene",
            );
        }
    }
    if version < 3.5 && !interp.scene.noise_generator_set {
        interp.scene.desc.global.noise_generator = 1;
    }
    Ok(std::mem::take(&mut interp.scene.desc))
}

/// `#default { texture {...} | pigment {...} | finish {...} | normal {...} }`.
pub fn default_directive<'a>(
    interp: &mut Interp<'a>,
    items: &'a [ast::Item],
    span: ast::Span,
) -> Result<(), Diag> {
    let mut b = Body::of_items(items, "#default", span);
    while let Some(item) = b.next(interp)? {
        let ItemKind::Block(blk) = &item.kind else {
            return Err(unexpected(
                interp,
                item,
                "#default",
                &["texture", "pigment", "finish", "normal"],
            ));
        };
        match blk.keyword {
            "texture" => {
                let (t, _) = texture::texture_block(interp, blk, item.span)?;
                match t.layers.into_iter().last() {
                    Some(desc::TextureLayer::Plain(p)) => interp.scene.default_texture = p,
                    _ => {
                        return Err(Diag::error(
                            item.span,
                            "the default texture must be a plain texture",
                        )
                        .with_label("patterned or unsupported texture"));
                    }
                }
            }
            "pigment" | "normal" | "finish" => {
                let mut plain = interp.scene.default_texture.clone();
                let mut extras = finish::FinishExtras::default();
                texture::edit_plain(interp, &mut plain, blk, item.span, &mut extras)?;
                interp.scene.default_texture = plain;
            }
            "camera" => {
                pigment::skip_block(interp, blk)?;
                interp.warn(item.span, "#default camera is not supported; ignored");
            }
            _ => {
                return Err(unexpected(
                    interp,
                    item,
                    "#default",
                    &["texture", "pigment", "finish", "normal"],
                ));
            }
        }
    }
    Ok(())
}
