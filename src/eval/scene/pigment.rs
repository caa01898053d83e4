//! `pigment {}`: solid colours, patterns with colour maps, pigment maps and blend lists.

use std::sync::Arc;

use super::args::{Body, check_ident, is_component, unexpected};
use super::image::{ImageUse, image_block};
use super::pattern::{
    Ctx, ObjectEntries, PATTERN_KEYWORDS, PATTERN_MODIFIERS, PatternBuild, block_pattern,
    color_map_block, list_map, object_pattern, pattern_kind, pattern_modifier, pigment_map_block,
};
use crate::color::Color;
use crate::desc::{ColorMap, PatternKind, Pigment, PigmentKind, Unsupported};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Item, ItemKind};

/// One element of a blend list (`checker Red, White`, `checker pigment{A} pigment{B}`).
enum ListEntry {
    Color(Color),
    Pigment(Box<Pigment>),
}

/// Whether a pattern takes a blend list of colours/pigments/normals/textures after its keyword.
pub fn takes_list(kind: &PatternKind) -> bool {
    matches!(
        kind,
        PatternKind::Checker
            | PatternKind::Brick { .. }
            | PatternKind::Hexagon
            | PatternKind::Square
            | PatternKind::Triangular
    )
}

/// The default pigment blocks start from: the `#default` texture's pigment.
pub fn default_pigment(ip: &Interp<'_>) -> Pigment {
    ip.scene.default_texture.pigment.clone()
}

/// `pigment { ... }` starting from `start` (the default pigment, or the object's current one).
pub fn pigment_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    start: Pigment,
) -> Result<Pigment, Diag> {
    pigment_body(ip, Body::of(blk, span), span, start)
}

/// The items of a pigment body (a `pigment {}` block or a bare pigment_map entry).
pub fn pigment_body<'a>(
    ip: &mut Interp<'a>,
    mut b: Body<'a>,
    span: Span,
    start: Pigment,
) -> Result<Pigment, Diag> {
    let mut st = PigmentState::from(start, span);
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = first;
        first = false;
        if was_first
            && let ItemKind::Expr(e) = &item.kind
            && let Some(p) = pigment_identifier(ip, e)?
        {
            st = PigmentState::from(p, span);
            continue;
        }
        if pattern_modifier(ip, &mut b, &mut st.pattern, item)? {
            continue;
        }
        match &item.kind {
            ItemKind::Expr(_) | ItemKind::Keyword("color" | "colour") => {
                check_ident(ip, item, "pigment", pigment_keywords())?;
                st.check_not_object_list(item)?;
                let c = b.color_from(ip, item)?;
                st.color(c);
            }
            ItemKind::Keyword(k) if is_component(k) => {
                st.check_not_object_list(item)?;
                let c = b.color_from(ip, item)?;
                st.color(c);
            }
            ItemKind::Keyword("quick_color" | "quick_colour") => {
                st.quick = Some(b.color(ip, "a colour after quick_color")?);
            }
            ItemKind::Keyword("uv_mapping") => {
                // POV-Ray reads the rest of the block as the pigment evaluated in uv space; the
                // block's own transforms after that point belong to the inner pigment.
                let inner = pigment_body(ip, b, span, default_pigment(ip))?;
                return Ok(Pigment {
                    kind: PigmentKind::UvMapped(Box::new(inner)),
                    transform: crate::desc::Placement::IDENTITY,
                    span,
                });
            }
            ItemKind::Keyword(k) => match pattern_kind(ip, &mut b, k, item.span)? {
                Some(kind) => st.set_pattern(kind, item.span),
                None => return Err(unexpected(ip, item, "pigment", pigment_keywords())),
            },
            ItemKind::Block(inner) => match inner.keyword {
                "color_map" | "colour_map" => {
                    st.color_map = Some(color_map_block(ip, inner, item.span)?)
                }
                "pigment_map" => st.pigment_map = Some(pigment_map_block(ip, inner, item.span)?),
                "pigment" if st.pattern.kind.is_some() => {
                    let p = pigment_block(ip, inner, item.span, default_pigment(ip))?;
                    st.list.push(ListEntry::Pigment(Box::new(p)));
                }
                "object" => {
                    let (kind, entries) = object_pattern(ip, inner, item.span, Ctx::Pigment)?;
                    let defaults = crate::pattern::default_color_map(&kind);
                    st.set_pattern(kind, item.span);
                    // Entries left out take the default map's colours (pigments: the default
                    // pigment), as POV-Ray's blend lists do.
                    match entries {
                        ObjectEntries::Colors(c) if !c.is_empty() => {
                            let n = c.len();
                            st.list = c.into_iter().map(ListEntry::Color).collect();
                            for (_, d) in defaults.entries.iter().skip(n).take(2 - n.min(2)) {
                                st.list.push(ListEntry::Color(*d));
                            }
                        }
                        ObjectEntries::Pigments(p) if !p.is_empty() => {
                            st.list = p
                                .into_iter()
                                .map(|p| ListEntry::Pigment(Box::new(p)))
                                .collect();
                            while st.list.len() < 2 {
                                st.list
                                    .push(ListEntry::Pigment(Box::new(default_pigment(ip))));
                            }
                        }
                        _ => {}
                    }
                }
                "image_map" => {
                    match image_block(ip, inner, item.span, ImageUse::Pigment)? {
                        Ok(im) => st.set_pattern(PatternKind::Image(Arc::new(im.map)), item.span),
                        Err(u) => st.unsupported = Some(u),
                    }
                    st.image = true;
                }
                _ => match block_pattern(ip, inner, item.span)? {
                    Some(kind) => st.set_pattern(kind, item.span),
                    None => return Err(unexpected(ip, item, "pigment", pigment_keywords())),
                },
            },
            _ => return Err(unexpected(ip, item, "pigment", pigment_keywords())),
        }
    }
    let quick = st.quick;
    let full = st.finish(span);
    Ok(match quick {
        Some(color) => Pigment {
            kind: PigmentKind::Quick {
                color,
                full: Box::new(full),
            },
            transform: crate::desc::Placement::IDENTITY,
            span,
        },
        None => full,
    })
}

/// The keywords of this block (for did-you-mean help); built once, since the unknown-identifier
/// check asks for them on every item.
fn pigment_keywords() -> &'static [&'static str] {
    static LIST: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    LIST.get_or_init(|| {
        let mut v = vec![
            "color",
            "colour",
            "red",
            "green",
            "blue",
            "filter",
            "transmit",
            "color_map",
            "colour_map",
            "pigment_map",
            "image_map",
            "quick_color",
            "object",
            "function",
        ];
        v.extend_from_slice(PATTERN_KEYWORDS);
        v.extend_from_slice(PATTERN_MODIFIERS);
        v
    })
}

/// A pigment named by an identifier or an array element (`P`, `Pigs[i]`) at the start of a body;
/// `None` for anything else (colours are read as colours).
fn pigment_identifier<'a>(ip: &mut Interp<'a>, e: &'a ast::Expr) -> Result<Option<Pigment>, Diag> {
    match &e.kind {
        ast::ExprKind::Ident(n) if matches!(ip.lookup(n), Some(Value::Pigment(_))) => {}
        // Indexing has no side effects, so looking at the element first is safe.
        ast::ExprKind::Index(..) => {}
        _ => return Ok(None),
    }
    match ip.eval_expr(e)? {
        Value::Pigment(p) => Ok(Some(*p)),
        _ => Ok(None),
    }
}

/// Runs through a block we do not interpret, so that its directives still run.
pub fn skip_block<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block) -> Result<(), Diag> {
    let mut cur = crate::eval::interp::Cursor::of_block(blk);
    while ip.next_item(&mut cur)?.is_some() {}
    Ok(())
}

struct PigmentState {
    solid: Color,
    pattern: PatternBuild,
    color_map: Option<ColorMap>,
    pigment_map: Option<Vec<(f64, Pigment)>>,
    list: Vec<ListEntry>,
    unsupported: Option<Unsupported>,
    /// The pattern is an `image_map`'s (the image gives the colours).
    image: bool,
    /// A uv-mapped pigment named by an identifier, kept whole.
    uv: Option<Pigment>,
    /// `quick_color`.
    quick: Option<Color>,
}

impl PigmentState {
    fn from(p: Pigment, span: Span) -> PigmentState {
        let mut st = PigmentState {
            solid: Color::BLACK,
            pattern: PatternBuild::from_pattern(None, *p.transform.get(), span),
            color_map: None,
            pigment_map: None,
            list: Vec::new(),
            unsupported: None,
            image: false,
            uv: None,
            quick: None,
        };
        if let PigmentKind::Quick { color, full } = p.kind {
            let mut full = *full;
            full.transform = full.transform.then(p.transform.get());
            let mut st = PigmentState::from(full, span);
            st.quick = Some(color);
            return st;
        }
        if matches!(p.kind, PigmentKind::UvMapped(_)) {
            // Modifiers after a uv-mapped pigment identifier cannot reach its inner pigment:
            // keep it whole (later transforms do not move uv-mapped pigments anyway).
            st.uv = Some(p);
            return st;
        }
        match p.kind {
            PigmentKind::Solid(c) => st.solid = c,
            PigmentKind::ColorMapped { pattern, map } => {
                st.pattern = PatternBuild::from_pattern(Some(&pattern), *p.transform.get(), span);
                st.color_map = Some(map);
            }
            PigmentKind::PigmentMapped { pattern, map } => {
                st.pattern = PatternBuild::from_pattern(Some(&pattern), *p.transform.get(), span);
                st.pigment_map = Some(map);
            }
            PigmentKind::Image(pattern) => {
                st.pattern = PatternBuild::from_pattern(Some(&pattern), *p.transform.get(), span);
                st.image = true;
            }
            // Handled above.
            PigmentKind::UvMapped(_) | PigmentKind::Quick { .. } => {}
            PigmentKind::Unsupported(u) => st.unsupported = Some(u),
        }
        st
    }

    fn set_pattern(&mut self, kind: PatternKind, span: Span) {
        self.pattern.set_kind(kind, span);
        self.list.clear();
        self.image = false;
        self.uv = None;
    }

    /// POV-Ray reads an object pattern's colours inside its braces; one written after them is an
    /// error there ("No matching }"), with a clearer message here.
    fn check_not_object_list(&self, item: &Item) -> Result<(), Diag> {
        if matches!(self.pattern.kind, Some(PatternKind::Object(_)))
            && self.color_map.is_none()
            && self.pigment_map.is_none()
        {
            return Err(Diag::error(item.span, "colour after an object pattern")
                .with_label("the object pattern's colours go inside its braces")
                .with_help("write `object { Obj color A color B }`"));
        }
        Ok(())
    }

    /// A colour in the block: a blend-list entry after a list pattern, else the solid colour.
    fn color(&mut self, c: Color) {
        match &self.pattern.kind {
            Some(k) if takes_list(k) && self.color_map.is_none() && self.pigment_map.is_none() => {
                self.list.push(ListEntry::Color(c))
            }
            _ => {
                // A colour makes the pigment plain again (POV-Ray's behaviour).
                self.solid = c;
                self.image = false;
                self.uv = None;
                self.pattern.kind = None;
                self.color_map = None;
                self.pigment_map = None;
                self.list.clear();
            }
        }
    }

    fn finish(self, span: Span) -> Pigment {
        let (pattern, transform) = self.pattern.finish();
        if let Some(u) = self.unsupported {
            return Pigment {
                kind: PigmentKind::Unsupported(u),
                transform: transform.into(),
                span,
            };
        }
        if let Some(p) = self.uv
            && pattern.is_none()
        {
            return p;
        }
        let kind = match pattern {
            None => PigmentKind::Solid(self.solid),
            Some(pattern) if self.image => PigmentKind::Image(pattern),
            Some(pattern) => {
                if let Some(map) = self.pigment_map {
                    PigmentKind::PigmentMapped { pattern, map }
                } else if self.list.iter().any(|e| matches!(e, ListEntry::Pigment(_))) {
                    let map = self
                        .list
                        .into_iter()
                        .enumerate()
                        .map(|(i, e)| {
                            let p = match e {
                                ListEntry::Pigment(p) => *p,
                                ListEntry::Color(c) => Pigment::solid(c),
                            };
                            (i as f64, p)
                        })
                        .collect();
                    PigmentKind::PigmentMapped { pattern, map }
                } else if !self.list.is_empty() {
                    let colors: Vec<Color> = self
                        .list
                        .iter()
                        .map(|e| match e {
                            ListEntry::Color(c) => *c,
                            ListEntry::Pigment(_) => Color::BLACK,
                        })
                        .collect();
                    PigmentKind::ColorMapped {
                        pattern,
                        map: list_map(&colors),
                    }
                } else {
                    // An empty map stands for the pattern's default map (the renderer's job).
                    PigmentKind::ColorMapped {
                        pattern,
                        map: self.color_map.unwrap_or_default(),
                    }
                }
            }
        };
        Pigment {
            kind,
            transform: transform.into(),
            span,
        }
    }
}

/// One entry of a pigment_map after its value: `pigment {...}`, a pigment identifier, a colour, or
/// the items of a pigment body written bare (`[0.5 bozo color_map {...}]`).
pub fn pigment_entry<'a>(ip: &mut Interp<'a>, eb: Body<'a>, span: Span) -> Result<Pigment, Diag> {
    let mut eb = eb;
    if let Some(Item {
        kind: ItemKind::Block(blk),
        span: bs,
    }) = eb.peek(ip)?
        && blk.keyword == "pigment"
    {
        let bs = *bs;
        eb.next(ip)?;
        let p = pigment_block(ip, blk, bs, default_pigment(ip))?;
        if let Some(extra) = eb.next(ip)? {
            return Err(unexpected(ip, extra, "pigment_map entry", &[]));
        }
        return Ok(p);
    }
    pigment_body(ip, eb, span, default_pigment(ip))
}
