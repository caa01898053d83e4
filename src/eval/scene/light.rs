//! `light_source {}` (reference §3.8).

use glam::DVec3;

use super::args::{Body, check_ident, rgb_from, unexpected, wrong_type};
use super::object::{is_object_keyword, object_block};
use super::pigment::skip_block;
use super::transform::{transform_light, transform_object};
use super::xform::transform_item;
use crate::desc::{AreaLight, Light, LightKind, Transform};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Item, ItemKind};

const LIGHT_KEYWORDS: &[&str] = &[
    "color",
    "colour",
    "spotlight",
    "cylinder",
    "parallel",
    "point_at",
    "radius",
    "falloff",
    "tightness",
    "area_light",
    "adaptive",
    "jitter",
    "circular",
    "orient",
    "area_illumination",
    "fade_distance",
    "fade_power",
    "shadowless",
    "looks_like",
    "projected_through",
    "media_interaction",
    "media_attenuation",
    "photons",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
];

/// A point light at `location` with POV-Ray's defaults and a black colour (the colour is required).
pub fn new_light(location: DVec3, span: Span) -> Light {
    Light {
        kind: LightKind::Point,
        location,
        color: DVec3::ZERO,
        point_at: DVec3::Z,
        radius: 30.0,
        falloff: 45.0,
        tightness: 0.0,
        parallel: false,
        fade_distance: 0.0,
        fade_power: 0.0,
        shadowless: false,
        area: None,
        looks_like: None,
        projected_through: None,
        media_interaction: true,
        media_attenuation: false,
        span,
    }
}

/// `light_source { <location>, COLOUR modifiers }` or `light_source { LightId modifiers }`.
pub fn light_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Light, Diag> {
    let mut b = Body::of(blk, span);
    let first = b.expr(ip, "the location of the light source")?;
    let mut light = match ip.eval_expr(first)? {
        Value::Light(l) => *l,
        v => {
            let loc = Interp::to_vector3(&v, first.span)?;
            let mut l = new_light(loc, span);
            // The colour is part of the syntax; a missing one leaves the light black (POV-Ray).
            match b.peek(ip)? {
                Some(
                    item @ Item {
                        kind:
                            ItemKind::Expr(_)
                            | ItemKind::Keyword(
                                "color" | "colour" | "red" | "green" | "blue" | "filter"
                                | "transmit",
                            ),
                        ..
                    },
                ) => {
                    check_ident(ip, item, "light_source", LIGHT_KEYWORDS)?;
                    b.next(ip)?;
                    l.color = rgb_from(&mut b, ip, item)?;
                }
                _ => ip.warn(span, "light_source without a colour; it is black"),
            }
            l
        }
    };
    light.span = span;
    let mut area_given = false;
    while let Some(item) = b.next(ip)? {
        if let Some(t) = transform_item(ip, &mut b, item)? {
            transform_light(&mut light, &t);
            continue;
        }
        match &item.kind {
            ItemKind::Keyword(k) => match *k {
                "color" | "colour" => light.color = rgb_from(&mut b, ip, item)?,
                "spotlight" => {
                    light.kind = LightKind::Spot;
                    light.radius = 30.0;
                    light.falloff = 45.0;
                    light.tightness = 0.0;
                }
                "cylinder" => {
                    light.kind = LightKind::Cylinder;
                    light.radius = 0.75;
                    light.falloff = 1.0;
                    light.tightness = 0.0;
                    light.parallel = true;
                }
                "parallel" => light.parallel = true,
                "point_at" => light.point_at = b.vec3(ip, "a point after `point_at`")?,
                "radius" => light.radius = b.float(ip, "a radius")?,
                "falloff" => light.falloff = b.float(ip, "a falloff")?,
                "tightness" => light.tightness = b.float(ip, "a tightness")?,
                "area_light" => {
                    let axis1 = b.vec3(ip, "the first axis of the area light")?;
                    let axis2 = b.vec3(ip, "the second axis of the area light")?;
                    let (n1, s1) = b.float_span(ip, "the number of lights along the first axis")?;
                    let (n2, s2) =
                        b.float_span(ip, "the number of lights along the second axis")?;
                    for (n, s) in [(n1, s1), (n2, s2)] {
                        if n < 1.0 {
                            return Err(Diag::error(s, "area light size must be at least 1")
                                .with_label("too small"));
                        }
                    }
                    let a = light.area.get_or_insert(AreaLight {
                        axis1,
                        axis2,
                        size1: 1,
                        size2: 1,
                        adaptive: 100,
                        jitter: false,
                        circular: false,
                        orient: false,
                        area_illumination: false,
                    });
                    a.axis1 = axis1;
                    a.axis2 = axis2;
                    a.size1 = n1 as u32;
                    a.size2 = n2 as u32;
                    area_given = true;
                }
                "adaptive" | "jitter" | "circular" | "orient" | "area_illumination" => {
                    let kw = *k;
                    let v = match kw {
                        "adaptive" => Some(b.float(ip, "an adaptive level")?),
                        "area_illumination" => Some(if b.opt_bool(ip)? { 1.0 } else { 0.0 }),
                        _ => None,
                    };
                    match &mut light.area {
                        Some(a) => match kw {
                            "adaptive" => a.adaptive = v.unwrap_or(0.0).max(0.0) as u32,
                            "jitter" => a.jitter = true,
                            "circular" => a.circular = true,
                            "orient" => a.orient = true,
                            _ => a.area_illumination = v.unwrap_or(1.0) != 0.0,
                        },
                        None => ip.warn(
                            item.span,
                            format!("`{kw}` has no effect without area_light"),
                        ),
                    }
                }
                "fade_distance" => light.fade_distance = b.float(ip, "a fade distance")?,
                "fade_power" => light.fade_power = b.float(ip, "a fade power")?,
                "shadowless" => light.shadowless = true,
                "media_interaction" => light.media_interaction = b.opt_bool(ip)?,
                "media_attenuation" => light.media_attenuation = b.opt_bool(ip)?,
                _ => return Err(unexpected(ip, item, "light_source", LIGHT_KEYWORDS)),
            },
            ItemKind::Block(inner) => match inner.keyword {
                "looks_like" | "projected_through" => {
                    let mut obj = one_object(ip, inner, item.span)?;
                    if inner.keyword == "looks_like" {
                        // Placed at the light; the light's later transforms then move both.
                        transform_object(&mut obj, &Transform::translate(light.location));
                        light.looks_like = Some(Box::new(obj));
                    } else {
                        light.projected_through = Some(Box::new(obj));
                    }
                }
                "photons" => skip_block(ip, inner)?,
                _ => return Err(unexpected(ip, item, "light_source", LIGHT_KEYWORDS)),
            },
            _ => {
                check_ident(ip, item, "light_source", LIGHT_KEYWORDS)?;
                return Err(unexpected(ip, item, "light_source", LIGHT_KEYWORDS));
            }
        }
    }
    if let Some(a) = &light.area
        && a.orient
        && !a.circular
    {
        ip.warn(span, "orient requires circular; circular turned on");
        if let Some(a) = &mut light.area {
            a.circular = true;
        }
    }
    if area_given
        && let Some(a) = &light.area
        && a.circular
        && (a.size1 < 2 || a.size2 < 2)
    {
        return Err(Diag::error(
            span,
            "circular area light must have more than 1 point per axis",
        )
        .with_label("this light"));
    }
    // POV-Ray 3.7 ignores fade_power without a fade_distance.
    if light.fade_power != 0.0 && light.fade_distance.abs() < 1e-10 && ip.effective_version() < 3.8
    {
        ip.warn(span, "fade_power with fade_distance 0 is ignored");
        light.fade_power = 0.0;
        light.fade_distance = 0.0;
    }
    Ok(light)
}

/// The single object of `looks_like {}` / `projected_through {}`, completed with the default texture.
fn one_object<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<crate::desc::Object, Diag> {
    let mut b = Body::of(blk, span);
    let Some(item) = b.next(ip)? else {
        return Err(
            Diag::error(span, format!("{} needs an object", blk.keyword)).with_label("empty"),
        );
    };
    let mut ov = match &item.kind {
        ItemKind::Block(inner) if is_object_keyword(inner.keyword) => {
            object_block(ip, inner, item.span)?
        }
        ItemKind::Expr(e) => {
            let v = ip.eval_expr(e)?;
            super::object::ObjectValue::from_value(v, e.span)?
        }
        _ => return Err(unexpected(ip, item, blk.keyword, &["object"])),
    };
    if let Some(extra) = b.next(ip)? {
        return Err(
            Diag::error(extra.span, format!("{} takes one object", blk.keyword))
                .with_label("second object"),
        );
    }
    super::object::complete_top_level(ip, &mut ov);
    match ov.into_value() {
        Value::Object(o) => Ok(*o),
        other => Err(wrong_type(span, "an object without light sources", &other)),
    }
}
