//! `pigment {}`: solid colours, patterns with colour maps, pigment maps and blend lists.

use super::args::{Body, check_ident, is_component, unexpected, wrong_type};
use super::pattern::{
    PATTERN_KEYWORDS, PATTERN_MODIFIERS, PatternBuild, block_pattern, color_map_block, list_map,
    pattern_kind, pattern_modifier, pigment_map_block,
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
    Pigment(Pigment),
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
            | PatternKind::Object(_)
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
    let mut b = Body::of(blk, span);
    let mut st = PigmentState::from(start, span);
    let mut first = true;
    while let Some(item) = b.next(ip)? {
        let was_first = first;
        first = false;
        if was_first
            && let ItemKind::Expr(e) = &item.kind
            && let ast::ExprKind::Ident(n) = &e.kind
            && let Some(Value::Pigment(_)) = ip.lookup(n)
        {
            let Value::Pigment(p) = ip.eval_expr(e)? else {
                unreachable!()
            };
            st = PigmentState::from(p, span);
            continue;
        }
        if pattern_modifier(ip, &mut b, &mut st.pattern, item)? {
            continue;
        }
        match &item.kind {
            ItemKind::Expr(_) | ItemKind::Keyword("color" | "colour") => {
                check_ident(ip, item, "pigment", &pigment_keywords())?;
                let c = b.color_from(ip, item)?;
                st.color(c);
            }
            ItemKind::Keyword(k) if is_component(k) => {
                let c = b.color_from(ip, item)?;
                st.color(c);
            }
            ItemKind::Keyword("quick_color" | "quick_colour") => {
                b.color(ip, "a colour after quick_color")?;
            }
            ItemKind::Keyword("uv_mapping") => {
                st.unsupported = Some(Unsupported {
                    what: "uv_mapping in a pigment".into(),
                    span: item.span,
                });
            }
            ItemKind::Keyword(k) => match pattern_kind(ip, &mut b, k, item.span)? {
                Some(kind) => st.set_pattern(kind, item.span),
                None => return Err(unexpected(ip, item, "pigment", &pigment_keywords())),
            },
            ItemKind::Block(inner) => match inner.keyword {
                "color_map" | "colour_map" => {
                    st.color_map = Some(color_map_block(ip, inner, item.span)?)
                }
                "pigment_map" => st.pigment_map = Some(pigment_map_block(ip, inner, item.span)?),
                "pigment" if st.pattern.kind.is_some() => {
                    let p = pigment_block(ip, inner, item.span, default_pigment(ip))?;
                    st.list.push(ListEntry::Pigment(p));
                }
                "image_map" => {
                    skip_block(ip, inner)?;
                    st.unsupported = Some(Unsupported {
                        what: "image_map".into(),
                        span: item.span,
                    });
                }
                _ => match block_pattern(ip, inner, item.span)? {
                    Some(kind) => st.set_pattern(kind, item.span),
                    None => return Err(unexpected(ip, item, "pigment", &pigment_keywords())),
                },
            },
            _ => return Err(unexpected(ip, item, "pigment", &pigment_keywords())),
        }
    }
    Ok(st.finish(span))
}

fn pigment_keywords() -> Vec<&'static str> {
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
}

impl PigmentState {
    fn from(p: Pigment, span: Span) -> PigmentState {
        let mut st = PigmentState {
            solid: Color::BLACK,
            pattern: PatternBuild::from_pattern(None, p.transform, span),
            color_map: None,
            pigment_map: None,
            list: Vec::new(),
            unsupported: None,
        };
        match p.kind {
            PigmentKind::Solid(c) => st.solid = c,
            PigmentKind::ColorMapped { pattern, map } => {
                st.pattern = PatternBuild::from_pattern(Some(&pattern), p.transform, span);
                st.color_map = Some(map);
            }
            PigmentKind::PigmentMapped { pattern, map } => {
                st.pattern = PatternBuild::from_pattern(Some(&pattern), p.transform, span);
                st.pigment_map = Some(map);
            }
            PigmentKind::Image(_) => {
                st.unsupported = Some(Unsupported {
                    what: "image_map".into(),
                    span: p.span,
                });
            }
            PigmentKind::Unsupported(u) => st.unsupported = Some(u),
        }
        st
    }

    fn set_pattern(&mut self, kind: PatternKind, span: Span) {
        self.pattern.set_kind(kind, span);
        self.list.clear();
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
                transform,
                span,
            };
        }
        let kind = match pattern {
            None => PigmentKind::Solid(self.solid),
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
                                ListEntry::Pigment(p) => p,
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
            transform,
            span,
        }
    }
}

/// One entry of a pigment_map: `pigment {...}`, a pigment identifier, or a colour.
pub fn pigment_entry<'a>(
    ip: &mut Interp<'a>,
    eb: &mut Body<'a>,
    first: &'a Item,
) -> Result<Pigment, Diag> {
    match &first.kind {
        ItemKind::Block(blk) if blk.keyword == "pigment" => {
            pigment_block(ip, blk, first.span, default_pigment(ip))
        }
        ItemKind::Expr(e) => {
            if let ast::ExprKind::Ident(n) = &e.kind
                && let Some(Value::Pigment(_)) = ip.lookup(n)
            {
                return match ip.eval_expr(e)? {
                    Value::Pigment(p) => Ok(p),
                    other => Err(wrong_type(e.span, "a pigment", &other)),
                };
            }
            let c = eb.color_from(ip, first)?;
            Ok(Pigment {
                span: first.span,
                ..Pigment::solid(c)
            })
        }
        ItemKind::Keyword(_) => {
            let c = eb.color_from(ip, first)?;
            Ok(Pigment {
                span: first.span,
                ..Pigment::solid(c)
            })
        }
        _ => Err(unexpected(ip, first, "pigment_map entry", &["pigment"])),
    }
}
