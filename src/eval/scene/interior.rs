//! `interior {}` and `material {}`.

use super::args::{Body, check_ident, rgb_from, unexpected, wrong_type};
use super::finish::FinishExtras;
use crate::desc::{Interior, Texture, Unsupported};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, ItemKind};

const INTERIOR_KEYWORDS: &[&str] = &[
    "ior",
    "caustics",
    "dispersion",
    "dispersion_samples",
    "fade_distance",
    "fade_power",
    "fade_color",
    "fade_colour",
    "media",
];

/// `interior { [Id] ... }` starting from `start`.
pub fn interior_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    start: Interior,
) -> Result<Interior, Diag> {
    let mut b = Body::of(blk, span);
    let mut i = start;
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        match &item.kind {
            ItemKind::Expr(e) if was_first => {
                check_ident(ip, item, "interior", INTERIOR_KEYWORDS)?;
                match ip.eval_expr(e)? {
                    Value::Interior(x) => i = *x,
                    other => return Err(wrong_type(e.span, "an interior identifier", &other)),
                }
            }
            ItemKind::Keyword(k) => match *k {
                "ior" => i.ior = b.float(ip, "an ior")?,
                "caustics" => i.caustics = b.float(ip, "a caustics amount")?,
                "dispersion" => i.dispersion = b.float(ip, "a dispersion")?,
                "dispersion_samples" => {
                    let (n, s) = b.float_span(ip, "a number of samples")?;
                    if n < 2.0 {
                        return Err(Diag::error(s, "dispersion_samples must be at least 2")
                            .with_label("too small"));
                    }
                    i.dispersion_samples = n as u32;
                }
                "fade_distance" => i.fade_distance = b.float(ip, "a fade distance")?,
                "fade_power" => i.fade_power = b.float(ip, "a fade power")?,
                "fade_color" | "fade_colour" => {
                    let Some(first) = b.next(ip)? else {
                        return Err(Diag::error(b.end_span(), "a fade colour expected")
                            .with_label("missing"));
                    };
                    i.fade_color = rgb_from(&mut b, ip, first)?;
                }
                _ => return Err(unexpected(ip, item, "interior", INTERIOR_KEYWORDS)),
            },
            ItemKind::Block(inner) if inner.keyword == "media" => {
                super::pigment::skip_block(ip, inner)?;
                i.media.push(Unsupported {
                    what: "media".into(),
                    span: item.span,
                });
            }
            _ => {
                check_ident(ip, item, "interior", INTERIOR_KEYWORDS)?;
                return Err(unexpected(ip, item, "interior", INTERIOR_KEYWORDS));
            }
        }
    }
    Ok(i)
}

/// Applies the deprecated finish settings to an interior (POV-Ray's post-processing).
pub fn apply_extras(i: &mut Interior, e: &FinishExtras) {
    if let Some(ior) = e.ior {
        i.ior = ior;
    }
    if let Some(c) = e.caustics {
        i.caustics = c;
    }
}

/// `material { [Id] texture {...} interior {...} transforms }`.
pub fn material_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<(Option<Texture>, Option<Interior>), Diag> {
    let mut b = Body::of(blk, span);
    let (mut tex, mut int): (Option<Texture>, Option<Interior>) = (None, None);
    let mut first = true;
    let allowed = [
        "texture",
        "interior",
        "interior_texture",
        "translate",
        "rotate",
        "scale",
        "matrix",
        "transform",
    ];
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        if let Some(t) = super::xform::transform_item(ip, &mut b, item)? {
            if let Some(tex) = &mut tex {
                super::transform::transform_texture(tex, &t);
            }
            continue;
        }
        match &item.kind {
            ItemKind::Expr(e) if was_first => {
                check_ident(ip, item, "material", &allowed)?;
                match ip.eval_expr(e)? {
                    Value::Material(t, i) => {
                        tex = t;
                        int = i.map(|i| *i);
                    }
                    other => return Err(wrong_type(e.span, "a material identifier", &other)),
                }
            }
            ItemKind::Block(inner) if inner.keyword == "texture" => {
                let (t, _) = super::texture::texture_block(ip, inner, item.span)?;
                super::object::link_textures(&mut tex, t, item.span)?;
            }
            ItemKind::Block(inner) if inner.keyword == "interior" => {
                let start = int.take().unwrap_or_default();
                int = Some(interior_block(ip, inner, item.span, start)?);
            }
            _ => return Err(unexpected(ip, item, "material", &allowed)),
        }
    }
    Ok((tex, int))
}
