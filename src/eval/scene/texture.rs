//! `texture {}` (plain and patterned), `normal {}` and their map entries (reference §4.1, §4.5).

use std::sync::Arc;

use super::args::{Body, check_ident, unexpected, wrong_type};
use super::finish::{FinishExtras, finish_block};
use super::image::{ImageUse, image_block};
use super::pattern::{
    Ctx, ObjectEntries, PATTERN_KEYWORDS, PATTERN_MODIFIERS, PatternBuild, block_pattern,
    normal_map_block, object_pattern, pattern_kind, pattern_modifier, slope_map_block,
    texture_map_block,
};
use super::pigment::{default_pigment, pigment_block, skip_block, takes_list};
use super::transform::transform_texture;
use crate::desc::{
    Normal, NormalKind, PatternKind, Pigment, PigmentKind, PlainTexture, Texture, TextureLayer,
    Transform, Unsupported,
};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Item, ItemKind};

/// `texture { uv_mapping ... }`: every layer's pigment and normal evaluated in uv space.
fn uv_mapped(mut tex: Texture, span: Span) -> Texture {
    for layer in &mut tex.layers {
        match layer {
            TextureLayer::Plain(p) => {
                let inner = std::mem::replace(&mut p.pigment, Pigment::solid(Default::default()));
                p.pigment = Pigment {
                    span: inner.span,
                    kind: PigmentKind::UvMapped(Box::new(inner)),
                    transform: crate::desc::Placement::IDENTITY,
                };
                if let Some(n) = p.normal.take() {
                    p.normal = Some(Box::new(Normal {
                        span: n.span,
                        kind: NormalKind::UvMapped(n),
                        transform: Transform::IDENTITY,
                    }));
                }
            }
            TextureLayer::Mapped { .. } => {
                *layer = TextureLayer::Unsupported(Unsupported {
                    what: "uv_mapping on a texture_map".into(),
                    span,
                });
            }
            TextureLayer::Unsupported(_) => {}
        }
    }
    tex
}

/// A texture made of the `#default` texture alone.
pub fn default_texture(ip: &Interp<'_>, span: Span) -> Texture {
    Texture {
        layers: vec![TextureLayer::Plain(ip.scene.default_texture.clone())],
        span,
    }
}

/// The keywords of this block (for did-you-mean help); built once, since the unknown-identifier
/// check asks for them on every item.
fn texture_keywords() -> &'static [&'static str] {
    static LIST: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    LIST.get_or_init(|| {
        let mut v = vec![
            "pigment",
            "normal",
            "finish",
            "texture_map",
            "material_map",
            "texture",
        ];
        v.extend_from_slice(PATTERN_KEYWORDS);
        v.extend_from_slice(PATTERN_MODIFIERS);
        v
    })
}

/// The top layer if it is plain (where `pigment`/`normal`/`finish` written directly go).
pub fn top_plain(tex: &mut Texture) -> Option<&mut PlainTexture> {
    match tex.layers.last_mut() {
        Some(TextureLayer::Plain(p)) => Some(p),
        _ => None,
    }
}

/// `texture { ... }`: plain (starting from the `#default` texture) or patterned.
pub fn texture_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<(Texture, FinishExtras), Diag> {
    texture_body(ip, Body::of(blk, span), span)
}

/// The items of a texture body (a `texture {}` block or a bare texture_map entry).
pub fn texture_body<'a>(
    ip: &mut Interp<'a>,
    mut b: Body<'a>,
    span: Span,
) -> Result<(Texture, FinishExtras), Diag> {
    let mut tex = default_texture(ip, span);
    let mut extras = FinishExtras::default();
    let mut pb = PatternBuild::new(span);
    let mut map: Option<Vec<(f64, Texture)>> = None;
    let mut list: Vec<Texture> = Vec::new();
    let mut unsupported: Option<Unsupported> = None;
    let mut first = true;
    // POV-Ray's `texture { [TEXTURE_ID] [PIGMENT_ID] [NORMAL_ID] [FINISH_ID] ... }`: identifiers at
    // the start replace the parts of the (plain) texture they start from.
    let mut ids = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        let in_ids = std::mem::replace(&mut ids, false);
        let patterned = pb.kind.is_some();
        if patterned && pattern_modifier(ip, &mut b, &mut pb, item)? {
            continue;
        }
        if !patterned && let Some(t) = super::xform::transform_item(ip, &mut b, item)? {
            transform_texture(&mut tex, &t);
            continue;
        }
        match &item.kind {
            ItemKind::Expr(e) if in_ids => {
                check_ident(ip, item, "texture", texture_keywords())?;
                let v = ip.eval_expr(e)?;
                let part = match v {
                    Value::Texture(t) if was_first => {
                        tex = t;
                        ids = true;
                        continue;
                    }
                    v @ (Value::Pigment(_) | Value::Normal(_) | Value::Finish(_)) => v,
                    other => {
                        let expected = if was_first {
                            "a texture, pigment, normal or finish identifier"
                        } else {
                            "a pigment, normal or finish identifier"
                        };
                        return Err(wrong_type(e.span, expected, &other));
                    }
                };
                let Some(plain) = top_plain(&mut tex) else {
                    return Err(Diag::error(
                        e.span,
                        format!(
                            "a {} identifier cannot change a patterned texture",
                            part.type_name()
                        ),
                    )
                    .with_label("the texture identifier before it is a texture_map"));
                };
                match part {
                    Value::Pigment(p) => plain.pigment = *p,
                    Value::Normal(n) => plain.normal = Some(n),
                    Value::Finish(f) => plain.finish = f,
                    _ => {}
                }
                ids = true;
            }
            ItemKind::Block(inner) => match inner.keyword {
                "pigment" | "normal" | "finish" => {
                    let Some(plain) = top_plain(&mut tex) else {
                        return Err(Diag::error(
                            item.span,
                            format!("{} cannot be used with a patterned texture", inner.keyword),
                        )
                        .with_label("this texture is a texture_map"));
                    };
                    edit_plain(ip, plain, inner, item.span, &mut extras)?;
                }
                "texture_map" => map = Some(texture_map_block(ip, inner, item.span)?),
                "texture" if patterned && !matches!(pb.kind, Some(PatternKind::Object(_))) => {
                    list.push(texture_block(ip, inner, item.span)?.0)
                }
                "object" => {
                    let (kind, entries) = object_pattern(ip, inner, item.span, Ctx::Texture)?;
                    pb.set_kind(kind, item.span);
                    list.clear();
                    if let ObjectEntries::Textures(t) = entries {
                        list = t;
                    }
                    // Entries left out are the default texture (POV-Ray's blend list).
                    while list.len() < 2 {
                        list.push(default_texture(ip, item.span));
                    }
                }
                "tiles" | "tile2" => {
                    skip_block(ip, inner)?;
                    unsupported = Some(Unsupported {
                        what: "tiles texture".into(),
                        span: item.span,
                    });
                }
                "material_map" => match material_map(ip, inner, item.span)? {
                    Ok(layer) => {
                        tex = Texture {
                            layers: vec![layer],
                            span,
                        };
                    }
                    Err(u) => unsupported = Some(u),
                },
                // POV-Ray: "image_map only in pigment" (there is no texture shortcut).
                "image_map" => {
                    return Err(
                        Diag::error(item.span, "image_map is only allowed in a pigment")
                            .with_label("not in a texture")
                            .with_help("write `texture { pigment { image_map { ... } } }`"),
                    );
                }
                _ => match block_pattern(ip, inner, item.span)? {
                    Some(kind) => pb.set_kind(kind, item.span),
                    None => return Err(unexpected(ip, item, "texture", texture_keywords())),
                },
            },
            ItemKind::Keyword(k) => match pattern_kind(ip, &mut b, k, item.span)? {
                Some(kind) => {
                    pb.set_kind(kind, item.span);
                    list.clear();
                }
                None if *k == "uv_mapping" => {
                    // The rest of the block is the texture evaluated in uv space.
                    let (inner, e) = texture_body(ip, b, span)?;
                    return Ok((uv_mapped(inner, item.span), e));
                }
                None => return Err(unexpected(ip, item, "texture", texture_keywords())),
            },
            _ => {
                check_ident(ip, item, "texture", texture_keywords())?;
                return Err(unexpected(ip, item, "texture", texture_keywords()));
            }
        }
    }
    if let Some(u) = unsupported {
        return Ok((
            Texture {
                layers: vec![TextureLayer::Unsupported(u)],
                span,
            },
            extras,
        ));
    }
    let (pattern, transform) = pb.finish();
    if let Some(pattern) = pattern {
        let map = match map {
            Some(m) => m,
            None if takes_list(&pattern.kind) || !list.is_empty() => list
                .into_iter()
                .enumerate()
                .map(|(i, t)| (i as f64, t))
                .collect(),
            None => {
                return Err(Diag::error(
                    span,
                    "a patterned texture needs a texture_map or a list of textures",
                )
                .with_label("no texture_map in this texture"));
            }
        };
        tex = Texture {
            layers: vec![TextureLayer::Mapped {
                pattern,
                map,
                transform: transform.into(),
            }],
            span,
        };
    }
    tex.span = span;
    Ok((tex, extras))
}

/// `material_map { [type] "file" [once] [interpolate n] [map_type n] texture {..} texture {..} ... }`:
/// the image's palette index (or red channel) at each point picks one of the textures, as a
/// texture map whose entries sit at 0, 1, 2, ... (the index is computed by the image pattern).
fn material_map<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Result<TextureLayer, Unsupported>, Diag> {
    let mut b = Body::of(blk, span);
    let image = super::image::image_body(ip, &mut b, span, blk.keyword, ImageUse::Material)?;
    let mut textures = Vec::new();
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Block(inner) if inner.keyword == "texture" => {
                textures.push(texture_block(ip, inner, item.span)?.0);
            }
            _ => return Err(unexpected(ip, item, "material_map", &["texture"])),
        }
    }
    let mut im = match image {
        Ok(im) => im.map,
        Err(u) => return Ok(Err(u)),
    };
    if textures.is_empty() {
        return Err(
            Diag::error(span, "a material_map needs at least one texture")
                .with_label("no texture {} in this material_map"),
        );
    }
    im.materials = Some(textures.len() as u32);
    let map = textures
        .into_iter()
        .enumerate()
        .map(|(i, t)| (i as f64, t))
        .collect();
    Ok(Ok(TextureLayer::Mapped {
        pattern: crate::desc::Pattern::new(PatternKind::Image(Arc::new(im))),
        map,
        transform: crate::desc::Placement::IDENTITY,
    }))
}

/// `pigment {}`, `normal {}` or `finish {}` written on a plain texture (in a texture block or
/// directly in an object): edits that layer, starting from its current value.
pub fn edit_plain<'a>(
    ip: &mut Interp<'a>,
    plain: &mut PlainTexture,
    blk: &'a ast::Block,
    span: Span,
    extras: &mut FinishExtras,
) -> Result<(), Diag> {
    // The block starts from what the layer has (pigment and normal taken, not copied: the result
    // replaces them, and an error ends the evaluation).
    match blk.keyword {
        "pigment" => {
            let start = std::mem::replace(&mut plain.pigment, Pigment::solid(Default::default()));
            plain.pigment = pigment_block(ip, blk, span, start)?
        }
        "normal" => {
            let start = plain.normal.take().map(|n| *n);
            plain.normal = normal_block(ip, blk, span, start)?.map(Box::new)
        }
        _ => {
            let (f, e) = finish_block(ip, blk, span, (*plain.finish).clone())?;
            if !e.is_empty() {
                *extras = e;
            }
            plain.finish = ip.scene.share_finish(f);
        }
    }
    Ok(())
}

/// The keywords of this block (for did-you-mean help); built once, since the unknown-identifier
/// check asks for them on every item.
fn normal_keywords() -> &'static [&'static str] {
    static LIST: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    LIST.get_or_init(|| {
        let mut v = vec![
            "bump_size",
            "accuracy",
            "slope_map",
            "normal_map",
            "bump_map",
            "normal",
        ];
        v.extend_from_slice(PATTERN_KEYWORDS);
        v.extend_from_slice(PATTERN_MODIFIERS);
        v
    })
}

/// `normal { ... }` starting from `start`; `None` when no pattern was given (no perturbation).
pub fn normal_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    start: Option<Normal>,
) -> Result<Option<Normal>, Diag> {
    normal_body(ip, Body::of(blk, span), span, start)
}

/// The items of a normal body (a `normal {}` block or a bare normal_map entry).
pub fn normal_body<'a>(
    ip: &mut Interp<'a>,
    mut b: Body<'a>,
    span: Span,
    start: Option<Normal>,
) -> Result<Option<Normal>, Diag> {
    let mut amount = 0.5;
    let mut accuracy = 0.02;
    let mut slope_map = None;
    let mut normal_map: Option<Vec<(f64, Normal)>> = None;
    let mut list: Vec<Normal> = Vec::new();
    let mut unsupported: Option<Unsupported> = None;
    let mut pb = PatternBuild::new(span);
    // The pattern is a bump_map's; a uv-mapped normal identifier is kept whole.
    let mut bump = false;
    let mut uv_whole: Option<Normal> = None;
    let apply_start = |s: Normal,
                       pb: &mut PatternBuild,
                       amount: &mut f64,
                       accuracy: &mut f64,
                       slope_map: &mut Option<Vec<(f64, glam::DVec2)>>,
                       normal_map: &mut Option<Vec<(f64, Normal)>>,
                       unsupported: &mut Option<Unsupported>,
                       bump: &mut bool,
                       uv_whole: &mut Option<Normal>| {
        if matches!(s.kind, NormalKind::UvMapped(_)) {
            *uv_whole = Some(s);
            return;
        }
        match s.kind {
            NormalKind::Pattern {
                pattern,
                amount: a,
                accuracy: acc,
                slope_map: sm,
            } => {
                *pb = PatternBuild::from_pattern(Some(&pattern), s.transform, span);
                *amount = a;
                *accuracy = acc;
                *slope_map = sm;
            }
            NormalKind::Mapped { pattern, map } => {
                *pb = PatternBuild::from_pattern(Some(&pattern), s.transform, span);
                *normal_map = Some(map);
            }
            NormalKind::BumpMap { pattern, amount: a } => {
                *pb = PatternBuild::from_pattern(Some(&pattern), s.transform, span);
                *amount = a;
                *bump = true;
            }
            NormalKind::UvMapped(_) => {}
            NormalKind::Unsupported(u) => *unsupported = Some(u),
        }
    };
    if let Some(s) = start {
        apply_start(
            s,
            &mut pb,
            &mut amount,
            &mut accuracy,
            &mut slope_map,
            &mut normal_map,
            &mut unsupported,
            &mut bump,
            &mut uv_whole,
        );
    }
    let mut first = true;
    let mut after_pattern = false;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        if was_first
            && let ItemKind::Expr(e) = &item.kind
            && matches!(&e.kind, ast::ExprKind::Ident(_) | ast::ExprKind::Index(..))
        {
            check_ident(ip, item, "normal", normal_keywords())?;
            let s = match ip.eval_expr(e)? {
                Value::Normal(s) => *s,
                other => return Err(wrong_type(e.span, "a normal identifier", &other)),
            };
            apply_start(
                s,
                &mut pb,
                &mut amount,
                &mut accuracy,
                &mut slope_map,
                &mut normal_map,
                &mut unsupported,
                &mut bump,
                &mut uv_whole,
            );
            after_pattern = true;
            continue;
        }
        if pattern_modifier(ip, &mut b, &mut pb, item)? {
            after_pattern = false;
            continue;
        }
        match &item.kind {
            // The bump size right after the pattern: `normal { bumps 0.5 }`.
            ItemKind::Expr(e) if after_pattern => {
                amount = ip.expect_float(e)?;
                after_pattern = false;
            }
            ItemKind::Keyword("bump_size") => amount = b.float(ip, "a bump size")?,
            ItemKind::Keyword("accuracy") => accuracy = b.float(ip, "an accuracy")?,
            ItemKind::Keyword("uv_mapping") => {
                // The rest of the block is the normal evaluated in uv space.
                let inner = normal_body(ip, b, span, None)?;
                return Ok(inner.map(|n| Normal {
                    kind: NormalKind::UvMapped(Box::new(n)),
                    transform: crate::desc::Transform::IDENTITY,
                    span,
                }));
            }
            ItemKind::Keyword(k) => match pattern_kind(ip, &mut b, k, item.span)? {
                Some(kind) => {
                    pb.set_kind(kind, item.span);
                    list.clear();
                    after_pattern = true;
                    bump = false;
                    uv_whole = None;
                }
                None => return Err(unexpected(ip, item, "normal", normal_keywords())),
            },
            ItemKind::Block(inner) => match inner.keyword {
                "slope_map" => slope_map = Some(slope_map_block(ip, inner, item.span)?),
                "normal_map" => normal_map = Some(normal_map_block(ip, inner, item.span)?),
                "normal"
                    if pb.kind.is_some() && !matches!(pb.kind, Some(PatternKind::Object(_))) =>
                {
                    if let Some(n) = normal_block(ip, inner, item.span, None)? {
                        list.push(n);
                    }
                }
                "object" => {
                    let (kind, entries) = object_pattern(ip, inner, item.span, Ctx::Normal)?;
                    pb.set_kind(kind, item.span);
                    list.clear();
                    // With no entries the object pattern itself is the bump pattern (POV-Ray's
                    // blend list of normals is then empty); entries left out are the default
                    // normal, which does not perturb here.
                    if let ObjectEntries::Normals(n) = entries
                        && !n.is_empty()
                    {
                        list = n;
                        while list.len() < 2 {
                            let d = ip.scene.default_texture.normal.as_deref().cloned();
                            list.push(d.unwrap_or_else(|| flat_normal(item.span)));
                        }
                    }
                    after_pattern = true;
                    bump = false;
                    uv_whole = None;
                }
                "bump_map" => {
                    match image_block(ip, inner, item.span, ImageUse::Bump)? {
                        Ok(im) => {
                            pb.set_kind(PatternKind::Image(Arc::new(im.map)), item.span);
                            list.clear();
                            if let Some(a) = im.bump_size {
                                amount = a;
                            }
                            bump = true;
                            uv_whole = None;
                        }
                        Err(u) => unsupported = Some(u),
                    }
                    after_pattern = true;
                }
                _ => match block_pattern(ip, inner, item.span)? {
                    Some(kind) => {
                        pb.set_kind(kind, item.span);
                        after_pattern = true;
                        bump = false;
                        uv_whole = None;
                    }
                    None => return Err(unexpected(ip, item, "normal", normal_keywords())),
                },
            },
            _ => {
                check_ident(ip, item, "normal", normal_keywords())?;
                return Err(unexpected(ip, item, "normal", normal_keywords()));
            }
        }
    }
    let (pattern, transform) = pb.finish();
    if let Some(u) = unsupported {
        return Ok(Some(Normal {
            kind: NormalKind::Unsupported(u),
            transform,
            span,
        }));
    }
    // POV-Ray accepts a normal without a pattern (`normal { bump_size 1.5 }` in `#default`); it does
    // not perturb. (Its bump_size is not kept for a later pattern: a known small difference.)
    let Some(pattern) = pattern else {
        return Ok(uv_whole);
    };
    let kind = if bump {
        NormalKind::BumpMap { pattern, amount }
    } else if let Some(map) = normal_map {
        NormalKind::Mapped { pattern, map }
    } else if !list.is_empty() {
        NormalKind::Mapped {
            pattern,
            map: list
                .into_iter()
                .enumerate()
                .map(|(i, n)| (i as f64, n))
                .collect(),
        }
    } else {
        NormalKind::Pattern {
            pattern,
            amount,
            accuracy,
            slope_map,
        }
    };
    Ok(Some(Normal {
        kind,
        transform,
        span,
    }))
}

/// One entry of a normal_map after its value: `normal {...}`, an identifier or a bare normal body.
pub fn normal_entry<'a>(ip: &mut Interp<'a>, mut eb: Body<'a>, span: Span) -> Result<Normal, Diag> {
    let start = ip.scene.default_texture.normal.as_deref().cloned();
    let n = match eb.peek(ip)? {
        Some(Item {
            kind: ItemKind::Block(blk),
            span: bs,
        }) if blk.keyword == "normal" => {
            let bs = *bs;
            eb.next(ip)?;
            let n = normal_block(ip, blk, bs, start)?;
            if let Some(extra) = eb.next(ip)? {
                return Err(unexpected(ip, extra, "normal_map entry", &[]));
            }
            n
        }
        _ => normal_body(ip, eb, span, start)?,
    };
    Ok(n.unwrap_or_else(|| flat_normal(span)))
}

/// A normal that does not perturb (an empty `normal {}` in a map).
pub fn flat_normal(span: Span) -> Normal {
    Normal {
        kind: NormalKind::Pattern {
            pattern: crate::desc::Pattern::new(crate::desc::PatternKind::Planar),
            amount: 0.0,
            accuracy: 0.02,
            slope_map: None,
        },
        transform: Transform::IDENTITY,
        span,
    }
}

/// One entry of a texture_map after its value: `texture {...}` (several layer), an identifier, or a
/// bare texture body.
pub fn texture_entry<'a>(
    ip: &mut Interp<'a>,
    mut eb: Body<'a>,
    span: Span,
) -> Result<Texture, Diag> {
    let mut out: Option<Texture> = None;
    while let Some(Item {
        kind: ItemKind::Block(blk),
        span: bs,
    }) = eb.peek(ip)?
    {
        if blk.keyword != "texture" {
            break;
        }
        let bs = *bs;
        eb.next(ip)?;
        let t = texture_block(ip, blk, bs)?.0;
        match &mut out {
            Some(o) => o.layers.extend(t.layers),
            None => out = Some(t),
        }
    }
    if let Some(t) = out {
        if let Some(extra) = eb.next(ip)? {
            return Err(unexpected(ip, extra, "texture_map entry", &[]));
        }
        return Ok(t);
    }
    Ok(texture_body(ip, eb, span)?.0)
}

/// A pigment block read where a texture's default pigment is the start (declarations).
pub fn declared_pigment<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<crate::desc::Pigment, Diag> {
    let start = default_pigment(ip);
    pigment_block(ip, blk, span, start)
}
