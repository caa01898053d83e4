//! Transform modifiers as written: `translate`, `rotate`, `scale`, `matrix`, `transform`.

use super::args::{Body, wrong_type};
use super::transform::{matrix_transform, scale_vector};
use crate::desc::Transform;
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, ExprKind, Item, ItemKind};

/// The keywords [`transform_item`] understands.
pub const TRANSFORM_KEYWORDS: &[&str] = &["translate", "rotate", "scale", "matrix", "transform"];

/// If `item` is a transform modifier, reads its argument and returns the transform.
pub fn transform_item<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    item: &'a Item,
) -> Result<Option<Transform>, Diag> {
    match &item.kind {
        ItemKind::Keyword(k) => {
            let t = match *k {
                "translate" => Transform::translate(b.vec3(ip, "a vector after `translate`")?),
                "rotate" => Transform::rotate(b.vec3(ip, "a vector after `rotate`")?),
                "scale" => {
                    let (v, span) = b.vec3_span(ip, "a vector after `scale`")?;
                    let mut diags = Vec::new();
                    let v = scale_vector(v, span, &mut diags);
                    for d in diags {
                        ip.warn(d.span, d.message);
                    }
                    Transform::scale(v)
                }
                "matrix" => {
                    let e = b.expr(ip, "a 12-component matrix after `matrix`")?;
                    matrix(ip, e)?
                }
                "transform" => {
                    // `transform Id` (a `transform { ... }` block is an ItemKind::Block).
                    let e = b.expr(ip, "a transform after `transform`")?;
                    let v = ip.eval_expr(e)?;
                    match v {
                        Value::Transform(t) => *t,
                        other => return Err(wrong_type(e.span, "a transform", &other)),
                    }
                }
                _ => return Ok(None),
            };
            Ok(Some(t))
        }
        ItemKind::Block(blk) if blk.keyword == "transform" => {
            Ok(Some(transform_block(ip, blk, item.span)?))
        }
        _ => Ok(None),
    }
}

/// `matrix <m00, ..., m32>`: a 12-component vector literal (or an identifier of one).
fn matrix<'a>(ip: &mut Interp<'a>, e: &'a ast::Expr) -> Result<Transform, Diag> {
    let ExprKind::Vector(elems) = &e.kind else {
        return Err(
            Diag::error(e.span, "matrix expects 12 numbers in angle brackets")
                .with_label("expected <m00, m01, ..., m32>"),
        );
    };
    if elems.len() != 12 {
        return Err(Diag::error(
            e.span,
            format!("matrix expects 12 numbers, found {}", elems.len()),
        )
        .with_label("wrong number of components"));
    }
    let mut m = [0.0; 12];
    for (slot, el) in m.iter_mut().zip(elems) {
        *slot = ip.expect_float(el)?;
    }
    let mut diags = Vec::new();
    let t = matrix_transform(m, e.span, &mut diags);
    for d in diags {
        if d.is_error() {
            return Err(Diag::from(d));
        }
        ip.warn(d.span, d.message);
    }
    Ok(t)
}

/// `transform { [Id] modifiers... [inverse] }`.
pub fn transform_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Transform, Diag> {
    let mut b = Body::of(blk, span);
    let mut t = Transform::IDENTITY;
    while let Some(item) = b.next(ip)? {
        if let Some(x) = transform_item(ip, &mut b, item)? {
            t = t.then(&x);
            continue;
        }
        match &item.kind {
            ItemKind::Keyword("inverse") => t = t.inverted(),
            ItemKind::Expr(e) => match ip.eval_expr(e)? {
                Value::Transform(x) => t = t.then(&x),
                other => return Err(wrong_type(e.span, "a transform", &other)),
            },
            _ => {
                let mut allowed = TRANSFORM_KEYWORDS.to_vec();
                allowed.push("inverse");
                return Err(super::args::unexpected(ip, item, "transform", &allowed));
            }
        }
    }
    Ok(t)
}
