//! Patterns with their parameters and value modifiers (waves, frequency, turbulence, warps), and the
//! maps that turn pattern values into colours, pigments, normals and textures (reference §4.2–§4.4).
//!
//! Placement, as the description holds it: transforms written after the last `warp {}` of a block
//! (and object transforms applied later) are the block's own `transform` (pattern space → parent
//! space); transforms written before a warp stay in `Pattern::warps` as `Warp::Transform`, in written
//! order, so a world point goes through `transform.inverse`, then the warps from the last written to
//! the first, then the classic `turbulence` (innermost). Pigments/normals/textures inside a map are
//! evaluated at the outer pattern's point (POV-Ray's `Warp_EPoint` before the map lookup), so their
//! transforms are relative to the outer pattern space. `marble`, `wood` and `spiral1/2` get
//! `Wave::Triangle` unless a wave keyword was written.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::args::{Body, describe, unexpected, wrong_type};
use super::xform::transform_item;
use crate::color::Color;
use crate::desc::{
    ColorMap, CrackleForm, Normal, Pattern, PatternKind, Pigment, Texture, Transform, Turbulence,
    Unsupported, Warp, Wave,
};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Item, ItemKind};

/// Pattern keywords we can describe.
pub const PATTERN_KEYWORDS: &[&str] = &[
    "agate",
    "average",
    "boxed",
    "brick",
    "bozo",
    "bumps",
    "cells",
    "checker",
    "crackle",
    "cylindrical",
    "dents",
    "gradient",
    "granite",
    "hexagon",
    "leopard",
    "mandel",
    "marble",
    "onion",
    "planar",
    "quilted",
    "radial",
    "ripples",
    "spherical",
    "spiral1",
    "spiral2",
    "spotted",
    "square",
    "triangular",
    "waves",
    "wood",
    "wrinkles",
];

/// Pattern keywords POV-Ray has that we keep as `Unsupported`.
pub const UNSUPPORTED_PATTERNS: &[&str] = &[
    "aoi",
    "cubic",
    "density_file",
    "facets",
    "fractal",
    "julia",
    "magnet",
    "pavement",
    "pigment_pattern",
    "slope",
    "tiling",
    "image_pattern",
    "potential",
    "projection",
];

/// Pattern modifiers (for did-you-mean lists).
pub const PATTERN_MODIFIERS: &[&str] = &[
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
    "warp",
    "turbulence",
    "octaves",
    "omega",
    "lambda",
    "frequency",
    "phase",
    "ramp_wave",
    "triangle_wave",
    "sine_wave",
    "scallop_wave",
    "cubic_wave",
    "poly_wave",
    "noise_generator",
    "agate_turb",
    "brick_size",
    "mortar",
    "form",
    "metric",
    "offset",
    "solid",
    "control0",
    "control1",
    "exponent",
];

/// A pattern under construction inside a pigment, normal, texture or density block.
#[derive(Debug, Clone)]
pub struct PatternBuild {
    pub kind: Option<PatternKind>,
    pub kind_span: Span,
    pub wave: Option<Wave>,
    pub frequency: f64,
    pub phase: f64,
    pub turbulence: Option<Turbulence>,
    pub warps: Vec<Warp>,
    pub noise_generator: Option<u32>,
    /// Transforms written after the last warp (they become the block's own transform).
    pub trailing: Transform,
}

impl PatternBuild {
    /// No pattern yet.
    pub fn new(span: Span) -> PatternBuild {
        PatternBuild {
            kind: None,
            kind_span: span,
            wave: None,
            frequency: 1.0,
            phase: 0.0,
            turbulence: None,
            warps: Vec::new(),
            noise_generator: None,
            trailing: Transform::IDENTITY,
        }
    }

    /// Continues from an existing pattern (identifier at the start of a block).
    pub fn from_pattern(p: Option<&Pattern>, transform: Transform, span: Span) -> PatternBuild {
        let mut b = PatternBuild::new(span);
        b.trailing = transform;
        if let Some(p) = p {
            b.kind = Some(p.kind.clone());
            b.wave = Some(p.wave);
            b.frequency = p.frequency;
            b.phase = p.phase;
            b.turbulence = p.turbulence;
            b.warps = p.warps.clone();
            b.noise_generator = p.noise_generator;
        }
        b
    }

    /// Sets a new pattern kind (a later pattern keyword replaces an earlier one, as in POV-Ray).
    pub fn set_kind(&mut self, kind: PatternKind, span: Span) {
        self.kind = Some(kind);
        self.kind_span = span;
    }

    /// The finished pattern (if any) and the block's transform.
    pub fn finish(self) -> (Option<Pattern>, Transform) {
        let Some(kind) = self.kind else {
            return (None, self.trailing);
        };
        let default_wave = match kind {
            PatternKind::Marble
            | PatternKind::Wood
            | PatternKind::Spiral1 { .. }
            | PatternKind::Spiral2 { .. } => Wave::Triangle,
            _ => Wave::Ramp,
        };
        let p = Pattern {
            kind,
            wave: self.wave.unwrap_or(default_wave),
            frequency: self.frequency,
            phase: self.phase,
            turbulence: self.turbulence,
            warps: self.warps,
            noise_generator: self.noise_generator,
        };
        (Some(p), self.trailing)
    }

    fn push_warp(&mut self, w: Warp) {
        if !self.trailing.is_identity() {
            self.warps.push(Warp::Transform(self.trailing));
            self.trailing = Transform::IDENTITY;
        }
        self.warps.push(w);
    }

    fn turb(&mut self) -> &mut Turbulence {
        self.turbulence
            .get_or_insert_with(|| Turbulence::new(DVec3::ZERO))
    }
}

/// Where a pattern is used (decides what a blend list holds).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ctx {
    Pigment,
    Normal,
    Texture,
}

/// If `kw` starts a pattern, reads its immediate arguments and returns the kind.
pub fn pattern_kind<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    kw: &str,
    span: Span,
) -> Result<Option<PatternKind>, Diag> {
    let k = match kw {
        "agate" => PatternKind::Agate { turbulence: 1.0 },
        "average" => PatternKind::Average,
        "boxed" => PatternKind::Boxed,
        "brick" => PatternKind::Brick {
            size: DVec3::new(8.0, 3.0, 4.5),
            mortar: 0.5,
        },
        "bozo" => PatternKind::Bozo,
        "bumps" => PatternKind::Bumps,
        "cells" => PatternKind::Cells,
        "checker" => PatternKind::Checker,
        "crackle" => PatternKind::Crackle(CrackleForm {
            form: DVec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        }),
        "cylindrical" => PatternKind::Cylindrical,
        "dents" => PatternKind::Dents,
        "gradient" => {
            let v = b.vec3(ip, "a direction vector after `gradient`")?;
            PatternKind::Gradient(v)
        }
        "granite" => PatternKind::Granite,
        "hexagon" => PatternKind::Hexagon,
        "leopard" => PatternKind::Leopard,
        "mandel" => {
            let n = b.float(ip, "a number of iterations after `mandel`")?;
            PatternKind::Mandel {
                iterations: n.max(0.0) as u32,
                exponent: 2,
            }
        }
        "marble" => PatternKind::Marble,
        "onion" => PatternKind::Onion,
        "planar" => PatternKind::Planar,
        "quilted" => PatternKind::Quilted {
            control0: 1.0,
            control1: 1.0,
        },
        "radial" => PatternKind::Radial,
        "ripples" => PatternKind::Ripples,
        "spherical" => PatternKind::Spherical,
        "spiral1" => PatternKind::Spiral1 {
            arms: b.float(ip, "a number of arms after `spiral1`")?,
        },
        "spiral2" => PatternKind::Spiral2 {
            arms: b.float(ip, "a number of arms after `spiral2`")?,
        },
        "spotted" => PatternKind::Spotted,
        "square" => PatternKind::Square,
        "triangular" => PatternKind::Triangular,
        "waves" => PatternKind::Waves,
        "wood" => PatternKind::Wood,
        "wrinkles" => PatternKind::Wrinkles,
        k if UNSUPPORTED_PATTERNS.contains(&k) => {
            // Consume the arguments the common ones take so the block still reads.
            match k {
                "slope" | "aoi" => {
                    if let Some(Item {
                        kind: ItemKind::Expr(_),
                        ..
                    }) = b.peek(ip)?
                    {
                        b.next(ip)?;
                    }
                }
                "density_file" => {
                    // density_file df3 "name"
                    b.eat_keyword(ip, "df3")?;
                    if let Some(Item {
                        kind: ItemKind::Expr(_),
                        ..
                    }) = b.peek(ip)?
                    {
                        b.next(ip)?;
                    }
                }
                "julia" => {
                    b.expr(ip, "a complex number")?;
                    b.expr(ip, "a number of iterations")?;
                }
                "magnet" => {
                    b.expr(ip, "a magnet type")?;
                    if b.eat_keyword(ip, "mandel")? {
                        b.expr(ip, "a number of iterations")?;
                    } else if b.eat_keyword(ip, "julia")? {
                        b.expr(ip, "a complex number")?;
                        b.expr(ip, "a number of iterations")?;
                    }
                }
                "fractal" => {}
                _ => {}
            }
            PatternKind::Unsupported(Unsupported {
                what: format!("pattern {k}"),
                span,
            })
        }
        _ => return Ok(None),
    };
    Ok(Some(k))
}

/// The blend list written inside an object pattern's braces.
pub enum ObjectEntries {
    Colors(Vec<Color>),
    Pigments(Vec<Pigment>),
    Normals(Vec<Normal>),
    Textures(Vec<Texture>),
}

/// `object { OBJECT [entry [,] entry] }` used as a pattern: one object (an identifier or an object
/// block), then up to two blend-list entries of the enclosing block's kind (colours or `pigment {}`s
/// in a pigment, `normal {}`s in a normal, `texture {}`s in a texture), as POV-Ray reads them inside
/// the braces. Missing entries are filled in by the caller.
pub fn object_pattern<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    ctx: Ctx,
) -> Result<(PatternKind, ObjectEntries), Diag> {
    let mut b = Body::of(blk, span);
    let obj = super::object::object_start(ip, &mut b, span)?;
    if obj.is_light_container() {
        return Err(Diag::error(span, "object or object identifier expected")
            .with_label("a light source cannot be an object pattern"));
    }
    let kind = PatternKind::Object(Arc::new(obj.obj));
    let wrong = |_: &Interp<'a>, item: &'a Item, what: &str| {
        Diag::error(
            item.span,
            format!("unexpected {} in an object pattern", describe(item)),
        )
        .with_label(format!(
            "after its object, an object pattern takes up to two {what}"
        ))
    };
    let entries = match ctx {
        Ctx::Pigment => {
            let pigments = matches!(
                b.peek(ip)?,
                Some(Item { kind: ItemKind::Block(inner), .. }) if inner.keyword == "pigment"
            );
            if pigments {
                let mut v = Vec::new();
                while let Some(item) = b.next(ip)? {
                    match &item.kind {
                        ItemKind::Block(inner) if inner.keyword == "pigment" && v.len() < 2 => {
                            let start = super::pigment::default_pigment(ip);
                            v.push(super::pigment::pigment_block(ip, inner, item.span, start)?);
                        }
                        _ => return Err(wrong(ip, item, "pigments")),
                    }
                }
                ObjectEntries::Pigments(v)
            } else {
                let mut v = Vec::new();
                while let Some(item) = b.next(ip)? {
                    let is_color = match &item.kind {
                        ItemKind::Expr(_) | ItemKind::Keyword("color" | "colour") => true,
                        ItemKind::Keyword(k) => super::args::is_component(k),
                        _ => false,
                    };
                    if !is_color || v.len() >= 2 {
                        return Err(wrong(ip, item, "colours"));
                    }
                    v.push(b.color_from(ip, item)?);
                }
                ObjectEntries::Colors(v)
            }
        }
        Ctx::Normal => {
            let mut v = Vec::new();
            while let Some(item) = b.next(ip)? {
                match &item.kind {
                    ItemKind::Block(inner) if inner.keyword == "normal" && v.len() < 2 => {
                        let start = ip.scene.default_texture.normal.as_deref().cloned();
                        let n = super::texture::normal_block(ip, inner, item.span, start)?;
                        v.push(n.unwrap_or_else(|| super::texture::flat_normal(item.span)));
                    }
                    _ => return Err(wrong(ip, item, "normals")),
                }
            }
            ObjectEntries::Normals(v)
        }
        Ctx::Texture => {
            let mut v = Vec::new();
            while let Some(item) = b.next(ip)? {
                match &item.kind {
                    ItemKind::Block(inner) if inner.keyword == "texture" && v.len() < 2 => {
                        v.push(super::texture::texture_block(ip, inner, item.span)?.0);
                    }
                    _ => return Err(wrong(ip, item, "textures")),
                }
            }
            ObjectEntries::Textures(v)
        }
    };
    Ok((kind, entries))
}

/// Block patterns: `object { ... }` and `function { ... }` inside a pigment/normal/texture, and
/// `pigment_pattern { ... }`, `image_pattern { ... }`.
pub fn block_pattern<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Option<PatternKind>, Diag> {
    Ok(Some(match blk.keyword {
        "object" => {
            let v = ip.block_value(blk, span)?;
            match v {
                Value::Object(o) => PatternKind::Object(Arc::new(*o)),
                other => return Err(wrong_type(span, "an object", &other)),
            }
        }
        "function" => match ip.block_value(blk, span)? {
            Value::Function(f) => PatternKind::Function(f.func.clone()),
            other => return Err(wrong_type(span, "a function", &other)),
        },
        "image_pattern" => {
            match super::image::image_block(ip, blk, span, super::image::ImageUse::Pattern)? {
                Ok(im) => PatternKind::Image(Arc::new(im.map)),
                Err(u) => PatternKind::Unsupported(u),
            }
        }
        // POV-Ray reads a whole pigment (starting from a fresh one) and uses its grey value.
        "pigment_pattern" => {
            let start = super::pigment::default_pigment(ip);
            let pg = super::pigment::pigment_block(ip, blk, span, start)?;
            PatternKind::PigmentPattern(Arc::new(pg))
        }
        "slope" | "tiles" => PatternKind::Unsupported(Unsupported {
            what: format!("pattern {}", blk.keyword),
            span,
        }),
        _ => return Ok(None),
    }))
}

/// The `pattern { ... }` of `function { pattern { ... } }` (POV-Ray's `Parse_PatternFunction`): one
/// pattern (a keyword with its arguments, or `pigment_pattern {}`, `function {}`, `object {}`,
/// `image_pattern {}`) and its modifiers; no maps, since the function's value is the pattern's
/// number. Returns the pattern and the transform written after its last warp.
pub fn pattern_function_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<(Pattern, Transform), Diag> {
    let allowed = || {
        let mut v: Vec<&str> = PATTERN_KEYWORDS.to_vec();
        v.extend_from_slice(&["pigment_pattern", "function", "object", "image_pattern"]);
        v.extend_from_slice(PATTERN_MODIFIERS);
        v
    };
    let mut b = Body::of(blk, span);
    let mut pb = PatternBuild::new(span);
    while let Some(item) = b.next(ip)? {
        if pattern_modifier(ip, &mut b, &mut pb, item)? {
            continue;
        }
        let kind = match &item.kind {
            ItemKind::Keyword(k) => pattern_kind(ip, &mut b, k, item.span)?,
            ItemKind::Block(inner) => block_pattern(ip, inner, item.span)?,
            _ => None,
        };
        match kind {
            Some(kind) => pb.set_kind(kind, item.span),
            None => return Err(unexpected(ip, item, "a pattern function", &allowed())),
        }
    }
    match pb.finish() {
        (Some(p), tr) => Ok((p, tr)),
        (None, _) => Err(Diag::error(span, "a pattern function needs a pattern")
            .with_label("expected a pattern such as `bozo` or `pigment_pattern { ... }` here")),
    }
}

/// If `item` is a pattern modifier, applies it to `pb`.
pub fn pattern_modifier<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    pb: &mut PatternBuild,
    item: &'a Item,
) -> Result<bool, Diag> {
    if let Some(t) = transform_item(ip, b, item)? {
        pb.trailing = pb.trailing.then(&t);
        return Ok(true);
    }
    match &item.kind {
        ItemKind::Block(blk) if blk.keyword == "warp" => {
            let w = warp_block(ip, blk, item.span)?;
            pb.push_warp(w);
            Ok(true)
        }
        ItemKind::Keyword(k) => {
            match *k {
                "turbulence" => pb.turb().amount = b.vec3(ip, "a turbulence amount")?,
                "octaves" => {
                    pb.turb().octaves = b.float(ip, "a number of octaves")?.clamp(1.0, 10.0) as u32
                }
                "omega" => pb.turb().omega = b.float(ip, "an omega value")?,
                "lambda" => pb.turb().lambda = b.float(ip, "a lambda value")?,
                "frequency" => pb.frequency = b.float(ip, "a frequency")?,
                "phase" => pb.phase = b.float(ip, "a phase")?,
                "ramp_wave" => pb.wave = Some(Wave::Ramp),
                "triangle_wave" => pb.wave = Some(Wave::Triangle),
                "sine_wave" => pb.wave = Some(Wave::Sine),
                "scallop_wave" => pb.wave = Some(Wave::Scallop),
                "cubic_wave" => pb.wave = Some(Wave::Cubic),
                "poly_wave" => pb.wave = Some(Wave::Poly(b.opt_float(ip)?.unwrap_or(1.0))),
                "noise_generator" => {
                    let (n, span) = b.float_span(ip, "a noise generator (1, 2 or 3)")?;
                    if !(1.0..=3.0).contains(&n) {
                        return Err(Diag::error(span, "noise_generator must be 1, 2 or 3")
                            .with_label("out of range"));
                    }
                    pb.noise_generator = Some(n as u32);
                }
                "agate_turb" => {
                    let v = b.float(ip, "a float after `agate_turb`")?;
                    match &mut pb.kind {
                        Some(PatternKind::Agate { turbulence }) => *turbulence = v,
                        _ => ip.warn(
                            item.span,
                            "agate_turb is only used with the agate pattern; ignored",
                        ),
                    }
                }
                "brick_size" => {
                    let v = b.vec3(ip, "a vector after `brick_size`")?;
                    match &mut pb.kind {
                        Some(PatternKind::Brick { size, .. }) => *size = v,
                        _ => ip.warn(
                            item.span,
                            "brick_size is only used with the brick pattern; ignored",
                        ),
                    }
                }
                "mortar" => {
                    let v = b.float(ip, "a float after `mortar`")?;
                    match &mut pb.kind {
                        Some(PatternKind::Brick { mortar, .. }) => *mortar = v,
                        _ => ip.warn(
                            item.span,
                            "mortar is only used with the brick pattern; ignored",
                        ),
                    }
                }
                "form" | "metric" | "offset" | "solid" => {
                    let kw = *k;
                    let arg = match kw {
                        "form" => Some(b.vec3(ip, "a vector after `form`")?),
                        "solid" => None,
                        _ => Some(DVec3::splat(b.float(ip, &format!("a float after `{kw}`"))?)),
                    };
                    match &mut pb.kind {
                        Some(PatternKind::Crackle(c)) => match kw {
                            "form" => c.form = arg.unwrap_or_default(),
                            "metric" => c.metric = arg.unwrap_or_default().x,
                            "offset" => c.offset = arg.unwrap_or_default().x,
                            _ => c.solid = true,
                        },
                        _ => ip.warn(
                            item.span,
                            format!("{kw} is only used with the crackle pattern; ignored"),
                        ),
                    }
                }
                "control0" | "control1" => {
                    let kw = *k;
                    let v = b.float(ip, &format!("a float after `{kw}`"))?;
                    match &mut pb.kind {
                        Some(PatternKind::Quilted { control0, control1 }) => {
                            if kw == "control0" {
                                *control0 = v
                            } else {
                                *control1 = v
                            }
                        }
                        _ => ip.warn(
                            item.span,
                            format!("{kw} is only used with the quilted pattern; ignored"),
                        ),
                    }
                }
                // Fractal patterns' inside/outside colouring (`interior 2, .5`), facets' options.
                "interior" | "exterior" => {
                    b.float(ip, "an interior/exterior type")?;
                    b.float(ip, "an interior/exterior factor")?;
                }
                "coords" | "size" | "interpolate" => {
                    b.float(ip, "a float")?;
                }
                "exponent" => {
                    let v = b.float(ip, "a float after `exponent`")?;
                    match &mut pb.kind {
                        Some(PatternKind::Mandel { exponent, .. }) => *exponent = v.max(2.0) as u32,
                        _ => ip.warn(
                            item.span,
                            "exponent is only used with the mandel pattern; ignored",
                        ),
                    }
                }
                _ => return Ok(false),
            }
            Ok(true)
        }
        _ => Ok(false),
    }
}

/// `warp { ... }`.
pub fn warp_block<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block, span: Span) -> Result<Warp, Diag> {
    let mut b = Body::of(blk, span);
    let Some(first) = b.next(ip)? else {
        return Err(Diag::error(span, "empty warp").with_label("expected a warp type"));
    };
    let ItemKind::Keyword(kind) = first.kind else {
        return Err(unexpected(ip, first, "warp", WARP_TYPES));
    };
    let mut allowed: Vec<&str> = Vec::new();
    let mut w = match kind {
        "turbulence" => {
            let v = b.vec3(ip, "a turbulence amount")?;
            allowed.extend(["octaves", "omega", "lambda"]);
            Warp::Turbulence(Turbulence::new(v))
        }
        "repeat" => {
            let v = b.vec3(ip, "a repeat direction")?;
            allowed.extend(["offset", "flip"]);
            Warp::Repeat {
                direction: v,
                offset: DVec3::ZERO,
                flip: DVec3::ZERO,
            }
        }
        "black_hole" => {
            let c = b.vec3(ip, "a centre")?;
            let r = b.float(ip, "a radius")?;
            allowed.extend(["strength", "falloff", "inverse", "repeat", "turbulence"]);
            Warp::BlackHole {
                center: c,
                radius: r,
                strength: 1.0,
                falloff: 2.0,
                inverse: false,
                repeat: None,
                turbulence: None,
            }
        }
        "cylindrical" | "spherical" | "toroidal" => {
            allowed.extend(["orientation", "dist_exp"]);
            match kind {
                "cylindrical" => Warp::Cylindrical {
                    orientation: DVec3::Z,
                    dist_exp: 0.0,
                },
                "spherical" => Warp::Spherical {
                    orientation: DVec3::Z,
                    dist_exp: 0.0,
                },
                _ => {
                    allowed.push("major_radius");
                    Warp::Toroidal {
                        orientation: DVec3::Z,
                        dist_exp: 0.0,
                        major_radius: 1.0,
                    }
                }
            }
        }
        "planar" => {
            let mut orientation = DVec3::Z;
            let mut offset = 0.0;
            if let Some(Item {
                kind: ItemKind::Expr(_),
                ..
            }) = b.peek(ip)?
            {
                orientation = b.vec3(ip, "an orientation")?;
                offset = b.float(ip, "an offset")?;
            }
            Warp::Planar {
                orientation,
                offset,
            }
        }
        "cubic" => {
            while b.next(ip)?.is_some() {}
            return Ok(Warp::Unsupported(Unsupported {
                what: "cubic warp".into(),
                span,
            }));
        }
        _ => return Err(unexpected(ip, first, "warp", WARP_TYPES)),
    };
    while let Some(item) = b.next(ip)? {
        let ItemKind::Keyword(k) = item.kind else {
            return Err(unexpected(ip, item, "warp", &allowed));
        };
        if !allowed.contains(&k) {
            return Err(unexpected(ip, item, "warp", &allowed));
        }
        match (&mut w, k) {
            (Warp::Turbulence(t), "octaves") => {
                t.octaves = b.float(ip, "octaves")?.clamp(1.0, 10.0) as u32
            }
            (Warp::Turbulence(t), "omega") => t.omega = b.float(ip, "omega")?,
            (Warp::Turbulence(t), "lambda") => t.lambda = b.float(ip, "lambda")?,
            (Warp::Repeat { offset, .. }, "offset") => *offset = b.vec3(ip, "an offset vector")?,
            (Warp::Repeat { flip, .. }, "flip") => *flip = b.vec3(ip, "a flip vector")?,
            (Warp::BlackHole { strength, .. }, "strength") => {
                *strength = b.float(ip, "a strength")?
            }
            (Warp::BlackHole { falloff, .. }, "falloff") => *falloff = b.float(ip, "a falloff")?,
            (Warp::BlackHole { inverse, .. }, "inverse") => *inverse = true,
            (Warp::BlackHole { repeat, .. }, "repeat") => {
                *repeat = Some(b.vec3(ip, "a repeat vector")?)
            }
            (Warp::BlackHole { turbulence, .. }, "turbulence") => {
                *turbulence = Some(b.vec3(ip, "a turbulence vector")?)
            }
            (
                Warp::Cylindrical { orientation, .. }
                | Warp::Spherical { orientation, .. }
                | Warp::Toroidal { orientation, .. },
                "orientation",
            ) => *orientation = b.vec3(ip, "an orientation vector")?,
            (
                Warp::Cylindrical { dist_exp, .. }
                | Warp::Spherical { dist_exp, .. }
                | Warp::Toroidal { dist_exp, .. },
                "dist_exp",
            ) => *dist_exp = b.float(ip, "a distance exponent")?,
            (Warp::Toroidal { major_radius, .. }, "major_radius") => {
                *major_radius = b.float(ip, "a major radius")?
            }
            _ => return Err(unexpected(ip, item, "warp", &allowed)),
        }
    }
    Ok(w)
}

const WARP_TYPES: &[&str] = &[
    "turbulence",
    "repeat",
    "black_hole",
    "cylindrical",
    "spherical",
    "toroidal",
    "planar",
    "cubic",
];

/// An entry's value and the items after it.
fn entry_value<'a>(ip: &mut Interp<'a>, b: &mut Body<'a>) -> Result<f64, Diag> {
    b.float(ip, "a map entry value")
}

/// `color_map { [v colour] ... }` (also the old `[v1 v2 colour1 colour2]` form and `color_map { Id }`).
pub fn color_map_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<ColorMap, Diag> {
    let mut b = Body::of(blk, span);
    let mut map = ColorMap::default();
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Entry(items) => {
                let mut eb = Body::of_items(items, "color_map entry", item.span);
                let v = entry_value(ip, &mut eb)?;
                // Old syntax: a second value, then two colours.
                let old = matches!(eb.peek(ip)?, Some(Item { kind: ItemKind::Expr(e), .. })
                    if items.len() >= 4 && is_float_expr(ip, e));
                if old {
                    let v2 = eb.float(ip, "a second entry value")?;
                    let c1 = eb.color(ip, "a colour")?;
                    let c2 = eb.color(ip, "a second colour")?;
                    map.entries.push((v, c1));
                    map.entries.push((v2, c2));
                } else {
                    let c = eb.color(ip, "a colour")?;
                    map.entries.push((v, c));
                }
                if let Some(extra) = eb.next(ip)? {
                    return Err(
                        Diag::error(extra.span, "unexpected item in color_map entry")
                            .with_label(format!("found {}", describe(extra))),
                    );
                }
            }
            ItemKind::Expr(e) => match ip.eval_expr(e)? {
                Value::ColorMap(m) => map = m,
                other => {
                    return Err(wrong_type(
                        e.span,
                        "a color_map identifier or an entry `[value colour]`",
                        &other,
                    ));
                }
            },
            _ => return Err(unexpected(ip, item, "color_map", &[])),
        }
    }
    Ok(map)
}

fn is_float_expr<'a>(ip: &Interp<'a>, e: &'a ast::Expr) -> bool {
    // Literal numbers and float identifiers only; evaluation happens again when the entry is read.
    match &e.kind {
        ast::ExprKind::Number(_) => true,
        ast::ExprKind::Ident(n) => matches!(ip.lookup(n), Some(Value::Float(_))),
        ast::ExprKind::Unary(_, inner) => is_float_expr(ip, inner),
        _ => false,
    }
}

/// Reads a map of blocks or identifiers: `pigment_map`, `normal_map`, `texture_map`.
fn block_map<'a, T>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    what: &str,
    from_id: impl Fn(Value<'a>) -> Option<Vec<(f64, T)>>,
    mut entry: impl FnMut(&mut Interp<'a>, Body<'a>, Span) -> Result<T, Diag>,
) -> Result<Vec<(f64, T)>, Diag> {
    let mut b = Body::of(blk, span);
    let mut map = Vec::new();
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Entry(items) => {
                let mut eb = Body::of_items(items, "map entry", item.span);
                // The value may be left out (average maps weigh such entries 1).
                let v = match eb.peek(ip)? {
                    Some(Item {
                        kind: ItemKind::Expr(_),
                        ..
                    }) => entry_value(ip, &mut eb)?,
                    _ => 1.0,
                };
                if eb.peek(ip)?.is_none() {
                    return Err(
                        Diag::error(item.span, format!("{what} entry without a value"))
                            .with_label("incomplete entry"),
                    );
                }
                map.push((v, entry(ip, eb, item.span)?));
            }
            ItemKind::Expr(e) => {
                let v = ip.eval_expr(e)?;
                let tn = v.type_name();
                match from_id(v) {
                    Some(m) => map = m,
                    None => {
                        return Err(Diag::error(
                            e.span,
                            format!("expected a {what} identifier, found a {tn}"),
                        )
                        .with_label(format!("this is a {tn}")));
                    }
                }
            }
            _ => return Err(unexpected(ip, item, what, &[])),
        }
    }
    Ok(map)
}

/// `pigment_map { [v pigment{...} | v Id | v colour] ... }`.
pub fn pigment_map_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Vec<(f64, Pigment)>, Diag> {
    block_map(
        ip,
        blk,
        span,
        "pigment_map",
        |v| {
            if let Value::PigmentMap(m) = v {
                Some(m)
            } else {
                None
            }
        },
        super::pigment::pigment_entry,
    )
}

/// `normal_map { [v normal{...} | v Id] ... }`.
pub fn normal_map_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Vec<(f64, Normal)>, Diag> {
    block_map(
        ip,
        blk,
        span,
        "normal_map",
        |v| {
            if let Value::NormalMap(m) = v {
                Some(m)
            } else {
                None
            }
        },
        super::texture::normal_entry,
    )
}

/// `texture_map { [v texture{...} | v Id] ... }`.
pub fn texture_map_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Vec<(f64, Texture)>, Diag> {
    block_map(
        ip,
        blk,
        span,
        "texture_map",
        |v| {
            if let Value::TextureMap(m) = v {
                Some(m)
            } else {
                None
            }
        },
        super::texture::texture_entry,
    )
}

/// `slope_map { [v <height, slope>] ... }`.
pub fn slope_map_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Vec<(f64, DVec2)>, Diag> {
    block_map(
        ip,
        blk,
        span,
        "slope_map",
        |v| {
            if let Value::SlopeMap(m) = v {
                Some(m)
            } else {
                None
            }
        },
        |ip, mut eb, _span| {
            let e = eb.expr(ip, "<height, slope>")?;
            let v = ip.expect_vector2(e)?;
            if let Some(extra) = eb.next(ip)? {
                return Err(
                    Diag::error(extra.span, "unexpected item in slope_map entry")
                        .with_label(format!("found {}", describe(extra))),
                );
            }
            Ok(v)
        },
    )
}

/// Blend-list colours for discrete patterns turned into a map with entries at 0, 1, 2, ...
pub fn list_map(colors: &[Color]) -> ColorMap {
    ColorMap {
        entries: colors
            .iter()
            .enumerate()
            .map(|(i, c)| (i as f64, *c))
            .collect(),
    }
}
