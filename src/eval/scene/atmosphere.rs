//! `background`, `sky_sphere`, `fog` and `rainbow` (reference §3.10, §3.12, §2.6).

use glam::DVec3;

use super::args::{Body, check_ident, unexpected, wrong_type};
use super::pattern::color_map_block;
use super::pigment::{default_pigment, pigment_block};
use super::xform::transform_item;
use crate::color::Color;
use crate::desc::{ColorMap, Fog, Rainbow, SkySphere, Transform};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, ItemKind};

/// `background { colour }`: in 3.7 the transmit is composed over black right away (no alpha output);
/// before 3.7 filter and transmit are dropped.
pub fn background<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block, span: Span) -> Result<Color, Diag> {
    let mut b = Body::of(blk, span);
    let c = b.color(ip, "a background colour")?;
    if let Some(extra) = b.next(ip)? {
        return Err(unexpected(ip, extra, "background", &["color"]));
    }
    Ok(if ip.effective_version() < 3.7 {
        Color::rgb(c.r, c.g, c.b)
    } else {
        let opacity = 1.0 - c.f - c.t;
        Color::rgb(c.r * opacity, c.g * opacity, c.b * opacity)
    })
}

/// `sky_sphere { [Id] pigment {...}... [emission C] transforms }`.
pub fn sky_sphere<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<SkySphere, Diag> {
    let mut b = Body::of(blk, span);
    let mut s = SkySphere {
        pigments: Vec::new(),
        emission: DVec3::ONE,
        transform: Transform::IDENTITY,
        span,
    };
    let allowed = [
        "pigment",
        "emission",
        "translate",
        "rotate",
        "scale",
        "matrix",
        "transform",
    ];
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        if let Some(t) = transform_item(ip, &mut b, item)? {
            s.transform = s.transform.then(&t);
            continue;
        }
        match &item.kind {
            ItemKind::Expr(e) if was_first => {
                check_ident(ip, item, "sky_sphere", &allowed)?;
                match ip.eval_expr(e)? {
                    Value::SkySphere(x) => s = *x,
                    other => return Err(wrong_type(e.span, "a sky_sphere identifier", &other)),
                }
            }
            ItemKind::Block(inner) if inner.keyword == "pigment" => {
                let start = default_pigment(ip);
                s.pigments.push(pigment_block(ip, inner, item.span, start)?);
            }
            ItemKind::Keyword("emission") => s.emission = b.rgb(ip, "an emission colour")?,
            _ => {
                check_ident(ip, item, "sky_sphere", &allowed)?;
                return Err(unexpected(ip, item, "sky_sphere", &allowed));
            }
        }
    }
    s.span = span;
    Ok(s)
}

const FOG_KEYWORDS: &[&str] = &[
    "fog_type",
    "distance",
    "color",
    "colour",
    "turbulence",
    "turb_depth",
    "octaves",
    "omega",
    "lambda",
    "fog_offset",
    "fog_alt",
    "up",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
];

/// `fog { ... }` with POV-Ray's defaults.
pub fn fog<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block, span: Span) -> Result<Fog, Diag> {
    let mut b = Body::of(blk, span);
    let mut f = Fog {
        fog_type: 1,
        distance: 0.0,
        color: Color::BLACK,
        turbulence: None,
        turb_depth: 0.5,
        octaves: 6,
        omega: 0.5,
        lambda: 2.0,
        offset: 0.0,
        alt: 0.0,
        up: DVec3::Y,
        transform: Transform::IDENTITY,
        span,
    };
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        if let Some(t) = transform_item(ip, &mut b, item)? {
            f.transform = f.transform.then(&t);
            continue;
        }
        match &item.kind {
            ItemKind::Expr(e)
                if was_first
                    && matches!(&e.kind, ast::ExprKind::Ident(n) if matches!(ip.lookup(n), Some(Value::Fog(_)))) =>
            {
                if let Value::Fog(x) = ip.eval_expr(e)? {
                    f = *x;
                }
            }
            ItemKind::Expr(_)
            | ItemKind::Keyword(
                "color" | "colour" | "red" | "green" | "blue" | "filter" | "transmit",
            ) => {
                check_ident(ip, item, "fog", FOG_KEYWORDS)?;
                f.color = b.color_from(ip, item)?;
            }
            ItemKind::Keyword(k) => match *k {
                "fog_type" => {
                    let (t, ts) = b.float_span(ip, "a fog type (1 or 2)")?;
                    if t != 1.0 && t != 2.0 {
                        return Err(Diag::error(ts, "fog_type must be 1 or 2")
                            .with_label("unknown fog type"));
                    }
                    f.fog_type = t as u32;
                }
                "distance" => f.distance = b.float(ip, "a fog distance")?,
                "turbulence" => f.turbulence = Some(b.vec3(ip, "a turbulence amount")?),
                "turb_depth" => f.turb_depth = b.float(ip, "a turbulence depth")?,
                "octaves" => {
                    f.octaves = b.float(ip, "a number of octaves")?.clamp(1.0, 10.0) as u32
                }
                "omega" => f.omega = b.float(ip, "omega")?,
                "lambda" => f.lambda = b.float(ip, "lambda")?,
                "fog_offset" => f.offset = b.float(ip, "a fog offset")?,
                "fog_alt" => f.alt = b.float(ip, "a fog altitude")?,
                "up" => f.up = b.vec3(ip, "an up vector")?,
                _ => return Err(unexpected(ip, item, "fog", FOG_KEYWORDS)),
            },
            _ => return Err(unexpected(ip, item, "fog", FOG_KEYWORDS)),
        }
    }
    if f.distance == 0.0 {
        ip.warn(span, "fog distance is 0; the fog has no effect");
    }
    f.span = span;
    Ok(f)
}

const RAINBOW_KEYWORDS: &[&str] = &[
    "direction",
    "angle",
    "width",
    "distance",
    "jitter",
    "up",
    "arc_angle",
    "falloff_angle",
    "color_map",
    "colour_map",
];

/// `rainbow { ... }`.
pub fn rainbow<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block, span: Span) -> Result<Rainbow, Diag> {
    let mut b = Body::of(blk, span);
    let mut r = Rainbow {
        direction: DVec3::Z,
        angle: 0.0,
        width: 0.0,
        distance: 1e7,
        jitter: 0.0,
        up: DVec3::Y,
        arc_angle: 180.0,
        falloff_angle: 180.0,
        color_map: ColorMap::default(),
        span,
    };
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        match &item.kind {
            ItemKind::Expr(e) if was_first => match ip.eval_expr(e)? {
                Value::Rainbow(x) => r = *x,
                other => return Err(wrong_type(e.span, "a rainbow identifier", &other)),
            },
            ItemKind::Keyword(k) => match *k {
                "direction" => r.direction = b.vec3(ip, "a direction")?,
                "angle" => r.angle = b.float(ip, "an angle")?,
                "width" => r.width = b.float(ip, "a width")?,
                "distance" => r.distance = b.float(ip, "a distance")?,
                "jitter" => r.jitter = b.float(ip, "a jitter amount")?,
                "up" => r.up = b.vec3(ip, "an up vector")?,
                "arc_angle" => r.arc_angle = b.float(ip, "an arc angle")?,
                "falloff_angle" => r.falloff_angle = b.float(ip, "a falloff angle")?,
                _ => return Err(unexpected(ip, item, "rainbow", RAINBOW_KEYWORDS)),
            },
            ItemKind::Block(inner) if matches!(inner.keyword, "color_map" | "colour_map") => {
                r.color_map = color_map_block(ip, inner, item.span)?;
            }
            _ => {
                check_ident(ip, item, "rainbow", RAINBOW_KEYWORDS)?;
                return Err(unexpected(ip, item, "rainbow", RAINBOW_KEYWORDS));
            }
        }
    }
    r.span = span;
    Ok(r)
}
