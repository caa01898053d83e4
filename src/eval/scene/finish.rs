//! `finish {}` (reference §3.2, §3.6): every keyword, albedo rescaling after the block, and the
//! deprecated `ior`/`caustics`/`refraction` that POV-Ray moves into the object's interior.

use glam::DVec3;

use super::args::{Body, check_ident, rgb_from, unexpected, wrong_type};
use crate::desc::{Finish, Irid, Reflection};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, ItemKind};

/// Interior settings written in a finish (deprecated syntax), applied to the object's interior.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FinishExtras {
    pub ior: Option<f64>,
    pub caustics: Option<f64>,
    pub refraction: Option<f64>,
}

impl FinishExtras {
    /// Whether anything was written.
    pub fn is_empty(&self) -> bool {
        *self == FinishExtras::default()
    }
}

const FINISH_KEYWORDS: &[&str] = &[
    "ambient",
    "emission",
    "diffuse",
    "brilliance",
    "phong",
    "phong_size",
    "specular",
    "roughness",
    "metallic",
    "reflection",
    "reflection_exponent",
    "conserve_energy",
    "crand",
    "irid",
    "ior",
    "caustics",
    "refraction",
    "subsurface",
    "albedo",
    "use_alpha",
];

/// `finish { ... }` starting from `start`; returns the finish and any deprecated interior settings.
pub fn finish_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    start: Finish,
) -> Result<(Finish, FinishExtras), Diag> {
    let mut b = Body::of(blk, span);
    let mut f = start;
    let mut extras = FinishExtras::default();
    let (mut diffuse_albedo, mut phong_albedo, mut specular_albedo) = (false, false, false);
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        match &item.kind {
            ItemKind::Expr(e) if was_first => {
                check_ident(ip, item, "finish", FINISH_KEYWORDS)?;
                match ip.eval_expr(e)? {
                    Value::Finish(x) => f = (*x).clone(),
                    other => return Err(wrong_type(e.span, "a finish identifier", &other)),
                }
            }
            ItemKind::Keyword(k) => match *k {
                "ambient" => f.ambient = b.rgb(ip, "an ambient colour")?,
                "emission" => f.emission = b.rgb(ip, "an emission colour")?,
                "diffuse" => {
                    if b.eat_keyword(ip, "albedo")? {
                        diffuse_albedo = true;
                    }
                    f.diffuse = b.float(ip, "a diffuse amount")?;
                    if let Some(back) = b.opt_float(ip)? {
                        f.diffuse_back = back;
                    }
                }
                "brilliance" => f.brilliance = b.float(ip, "a brilliance")?,
                "phong" => {
                    if b.eat_keyword(ip, "albedo")? {
                        phong_albedo = true;
                    }
                    f.phong = b.float(ip, "a phong amount")?;
                }
                "phong_size" => f.phong_size = b.float(ip, "a phong size")?,
                "specular" => {
                    if b.eat_keyword(ip, "albedo")? {
                        specular_albedo = true;
                    }
                    f.specular = b.float(ip, "a specular amount")?;
                }
                "roughness" => {
                    let (r, rs) = b.float_span(ip, "a roughness")?;
                    if r == 0.0 {
                        ip.warn(rs, "zero roughness used");
                    }
                    f.roughness = r;
                }
                "metallic" => f.metallic = b.opt_float(ip)?.unwrap_or(1.0),
                "reflection" => reflection(ip, &mut b, &mut f.reflection)?,
                "reflection_exponent" => {
                    f.reflection.exponent = b.float(ip, "a reflection exponent")?
                }
                "conserve_energy" => f.conserve_energy = b.opt_bool(ip)?,
                "crand" => f.crand = b.float(ip, "a crand amount")?,
                "irid" => {
                    return Err(Diag::error(
                        item.span,
                        "irid needs a block: irid { amount thickness t turbulence t }",
                    )
                    .with_label("expected `irid {`"));
                }
                "ior" => extras.ior = Some(b.float(ip, "an ior")?),
                "caustics" => extras.caustics = Some(b.float(ip, "a caustics amount")?),
                "refraction" => extras.refraction = Some(b.float(ip, "a refraction amount")?),
                "use_alpha" => {}
                _ => return Err(unexpected(ip, item, "finish", FINISH_KEYWORDS)),
            },
            ItemKind::Block(inner) => match inner.keyword {
                "reflection" => reflection_block(ip, inner, item.span, &mut f.reflection)?,
                "irid" => f.irid = Some(irid_block(ip, inner, item.span)?),
                "subsurface" => {
                    super::pigment::skip_block(ip, inner)?;
                    ip.warn(
                        item.span,
                        "subsurface light transport is not supported; ignored",
                    );
                }
                _ => return Err(unexpected(ip, item, "finish", FINISH_KEYWORDS)),
            },
            _ => {
                check_ident(ip, item, "finish", FINISH_KEYWORDS)?;
                return Err(unexpected(ip, item, "finish", FINISH_KEYWORDS));
            }
        }
    }
    // Albedo rescaling uses the final brilliance, phong_size and roughness (reference §3.2).
    if diffuse_albedo {
        f.diffuse *= (f.brilliance + 1.0) / 2.0;
    }
    if phong_albedo {
        f.phong *= (f.phong_size + 1.0) / 2.0;
    }
    if specular_albedo && f.roughness != 0.0 {
        let e = 1.0 / f.roughness;
        f.specular *= (e + 2.0) / (4.0 * (2.0 - (2f64).powf(-e / 2.0)));
    }
    Ok((f, extras))
}

/// The old form `reflection C`.
fn reflection<'a>(ip: &mut Interp<'a>, b: &mut Body<'a>, r: &mut Reflection) -> Result<(), Diag> {
    let Some(item) = b.next(ip)? else {
        return Err(Diag::error(b.end_span(), "a reflection colour expected").with_label("missing"));
    };
    let c = rgb_from(b, ip, item)?;
    r.min = c;
    r.max = c;
    r.fresnel = false;
    r.falloff = 1.0;
    Ok(())
}

/// `reflection { Cmin [, Cmax] [fresnel [b]] [falloff F] [exponent E] [metallic [M]] }`.
fn reflection_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    r: &mut Reflection,
) -> Result<(), Diag> {
    let mut b = Body::of(blk, span);
    let mut colors: Vec<DVec3> = Vec::new();
    let allowed = [
        "fresnel", "falloff", "exponent", "metallic", "color", "colour", "rgb",
    ];
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Keyword("fresnel") => r.fresnel = b.opt_bool(ip)?,
            ItemKind::Keyword("falloff") => r.falloff = b.float(ip, "a falloff")?,
            ItemKind::Keyword("exponent") => r.exponent = b.float(ip, "an exponent")?,
            ItemKind::Keyword("metallic") => r.metallic = b.opt_float(ip)?.unwrap_or(1.0),
            ItemKind::Expr(_) | ItemKind::Keyword(_) if colors.len() < 2 => {
                if let ItemKind::Keyword(k) = item.kind
                    && !matches!(
                        k,
                        "color" | "colour" | "red" | "green" | "blue" | "filter" | "transmit"
                    )
                {
                    return Err(unexpected(ip, item, "reflection", &allowed));
                }
                check_ident(ip, item, "reflection", &allowed)?;
                colors.push(rgb_from(&mut b, ip, item)?);
            }
            _ => return Err(unexpected(ip, item, "reflection", &allowed)),
        }
    }
    match colors.as_slice() {
        [] => {
            return Err(Diag::error(span, "reflection needs a colour")
                .with_label("no colour in this block"));
        }
        [c] if r.fresnel => {
            r.min = DVec3::ZERO;
            r.max = *c;
        }
        [c] => {
            r.min = *c;
            r.max = *c;
        }
        [lo, hi, ..] => {
            r.min = *lo;
            r.max = *hi;
        }
    }
    Ok(())
}

fn irid_block<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block, span: Span) -> Result<Irid, Diag> {
    let mut b = Body::of(blk, span);
    let mut irid = Irid {
        amount: 0.0,
        thickness: 0.0,
        turbulence: 0.0,
    };
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        match &item.kind {
            ItemKind::Expr(e) if was_first => irid.amount = ip.expect_float(e)?,
            ItemKind::Keyword("thickness") => irid.thickness = b.float(ip, "a thickness")?,
            ItemKind::Keyword("turbulence") => irid.turbulence = b.vec3(ip, "a turbulence")?.x,
            _ => return Err(unexpected(ip, item, "irid", &["thickness", "turbulence"])),
        }
    }
    Ok(irid)
}
