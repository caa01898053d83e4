//! Reading the items of a scene block: typed arguments after a keyword, optional arguments, colours
//! with POV-Ray's component keywords, and the "unknown keyword" diagnostics.

use glam::DVec3;

use crate::color::Color;
use crate::diagnostics::{Span, did_you_mean};
use crate::eval::interp::{Cursor, Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Expr, ExprKind, Item, ItemKind};

/// A block body being read, with what is needed for messages.
pub struct Body<'a> {
    pub cur: Cursor<'a>,
    /// The block keyword (`sphere`, `pigment`...).
    pub keyword: &'static str,
    /// The whole block.
    pub span: Span,
    /// End of the last item consumed, for "missing argument" errors.
    pub last: Span,
}

impl<'a> Body<'a> {
    /// A reader over a block's body.
    pub fn of(block: &'a ast::Block, span: Span) -> Body<'a> {
        Body {
            cur: Cursor::of_block(block),
            keyword: block.keyword,
            span,
            last: block.keyword_span,
        }
    }

    /// A reader over a list of items (map entries, declaration right-hand sides).
    pub fn of_items(items: &'a [Item], keyword: &'static str, span: Span) -> Body<'a> {
        Body {
            cur: Cursor::new(items),
            keyword,
            span,
            last: span,
        }
    }

    /// The next item (directives are run on the way).
    pub fn next(&mut self, ip: &mut Interp<'a>) -> Result<Option<&'a Item>, Diag> {
        let item = ip.next_item(&mut self.cur)?;
        if let Some(i) = item {
            self.last = i.span;
        }
        Ok(item)
    }

    /// The next item without consuming it.
    pub fn peek(&mut self, ip: &mut Interp<'a>) -> Result<Option<&'a Item>, Diag> {
        ip.peek_item(&mut self.cur)
    }

    /// Whether the next item is the keyword `kw` (consumed if so).
    pub fn eat_keyword(&mut self, ip: &mut Interp<'a>, kw: &str) -> Result<bool, Diag> {
        if let Some(Item {
            kind: ItemKind::Keyword(k),
            ..
        }) = self.peek(ip)?
            && *k == kw
        {
            self.next(ip)?;
            return Ok(true);
        }
        Ok(false)
    }

    /// The next item, which must be an expression (the argument of `what`).
    pub fn expr(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<&'a Expr, Diag> {
        match self.peek(ip)? {
            Some(Item {
                kind: ItemKind::Expr(e),
                ..
            }) => {
                self.next(ip)?;
                Ok(e)
            }
            Some(other) => Err(Diag::error(other.span, format!("{what} expected"))
                .with_label(format!("expected {what} here, found {}", describe(other)))),
            None => Err(
                Diag::error(self.end_span(), format!("{what} expected")).with_label(format!(
                    "{what} is missing at the end of this {}",
                    self.keyword
                )),
            ),
        }
    }

    /// Where a missing argument would have been.
    pub fn end_span(&self) -> Span {
        Span {
            start: self.last.end,
            end: self.last.end,
            ..self.last
        }
    }

    /// A float argument.
    pub fn float(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<f64, Diag> {
        let e = self.expr(ip, what)?;
        ip.expect_float(e)
    }

    /// A float argument with its span.
    pub fn float_span(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<(f64, Span), Diag> {
        let e = self.expr(ip, what)?;
        Ok((ip.expect_float(e)?, e.span))
    }

    /// A 3-vector argument (a float is promoted).
    pub fn vec3(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<DVec3, Diag> {
        let e = self.expr(ip, what)?;
        ip.expect_vector3(e)
    }

    /// A 3-vector argument with its span.
    pub fn vec3_span(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<(DVec3, Span), Diag> {
        let e = self.expr(ip, what)?;
        Ok((ip.expect_vector3(e)?, e.span))
    }

    /// An optional float: taken if the next item is an expression.
    pub fn opt_float(&mut self, ip: &mut Interp<'a>) -> Result<Option<f64>, Diag> {
        if let Some(Item {
            kind: ItemKind::Expr(e),
            ..
        }) = self.peek(ip)?
        {
            self.next(ip)?;
            return Ok(Some(ip.expect_float(e)?));
        }
        Ok(None)
    }

    /// An optional boolean after a flag keyword (`hollow`, `hollow on`, `hollow false`).
    pub fn opt_bool(&mut self, ip: &mut Interp<'a>) -> Result<bool, Diag> {
        Ok(self
            .opt_float(ip)?
            .is_none_or(|v| v.abs() > crate::eval::interp::EPSILON))
    }

    /// A colour: `[color|colour] expr [red r] [green g] ...` or component keywords alone.
    /// `first` is an item already taken from the body that starts the colour.
    pub fn color_from(&mut self, ip: &mut Interp<'a>, first: &'a Item) -> Result<Color, Diag> {
        let mut c = Color::BLACK;
        let mut first = Some(first);
        if let Some(Item {
            kind: ItemKind::Keyword("color" | "colour"),
            ..
        }) = first
        {
            first = None;
            // `color` followed by an expression or by component keywords.
            if let Some(Item {
                kind: ItemKind::Expr(e),
                ..
            }) = self.peek(ip)?
            {
                self.next(ip)?;
                c = color_value(ip, e)?;
            }
        } else if let Some(Item {
            kind: ItemKind::Expr(e),
            ..
        }) = first
        {
            first = None;
            c = color_value(ip, e)?;
        }
        loop {
            let item = match first.take() {
                Some(i) => i,
                None => match self.peek(ip)? {
                    Some(
                        i @ Item {
                            kind: ItemKind::Keyword(k),
                            ..
                        },
                    ) if is_component(k) => {
                        self.next(ip)?;
                        i
                    }
                    _ => break,
                },
            };
            let ItemKind::Keyword(k) = item.kind else {
                return Err(Diag::error(item.span, "color expected")
                    .with_label(format!("found {}", describe(item))));
            };
            if !is_component(k) {
                return Err(
                    Diag::error(item.span, "color expected").with_label(format!("found `{k}`"))
                );
            }
            let v = self.float(ip, &format!("a float after `{k}`"))?;
            match k {
                "red" => c.r = v,
                "green" => c.g = v,
                "blue" => c.b = v,
                "filter" => c.f = v,
                _ => c.t = v,
            }
        }
        Ok(c)
    }

    /// The next colour of the body (see [`Body::color_from`]).
    pub fn color(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<Color, Diag> {
        match self.next(ip)? {
            Some(item) => self.color_from(ip, item),
            None => Err(Diag::error(self.end_span(), format!("{what} expected"))
                .with_label("missing colour")),
        }
    }

    /// A colour where POV-Ray takes only red, green and blue (ambient, emission, light colours):
    /// a float is replicated to three components; filter/transmit are ignored with a warning.
    pub fn rgb(&mut self, ip: &mut Interp<'a>, what: &str) -> Result<DVec3, Diag> {
        let Some(item) = self.next(ip)? else {
            return Err(Diag::error(self.end_span(), format!("{what} expected"))
                .with_label("missing colour"));
        };
        rgb_from(self, ip, item)
    }
}

/// See [`Body::rgb`]; `item` starts the colour.
pub fn rgb_from<'a>(b: &mut Body<'a>, ip: &mut Interp<'a>, item: &'a Item) -> Result<DVec3, Diag> {
    if let ItemKind::Expr(e) = &item.kind {
        let is_component_next =
            matches!(b.peek(ip)?, Some(Item { kind: ItemKind::Keyword(k), .. }) if is_component(k));
        if !is_component_next {
            let v = ip.eval_expr(e)?;
            if let Value::Float(f) = v {
                return Ok(DVec3::splat(f));
            }
            let c = Interp::to_color(&v, e.span)?;
            warn_ft(ip, c, e.span);
            return Ok(c.rgb_vec());
        }
    }
    let span = item.span;
    let c = b.color_from(ip, item)?;
    warn_ft(ip, c, span);
    Ok(c.rgb_vec())
}

fn warn_ft(ip: &mut Interp<'_>, c: Color, span: Span) {
    if c.f != 0.0 || c.t != 0.0 {
        ip.warn(
            span,
            "filter and transmit are ignored here (only red, green and blue are used)",
        );
    }
}

/// A colour expression's value (a float is promoted to all five components, POV-Ray's rule).
pub fn color_value<'a>(ip: &mut Interp<'a>, e: &'a Expr) -> Result<Color, Diag> {
    ip.expect_color(e)
}

/// Whether `k` is a colour component keyword.
pub fn is_component(k: &str) -> bool {
    matches!(k, "red" | "green" | "blue" | "filter" | "transmit")
}

/// A short description of an item for "found ..." labels.
pub fn describe(item: &Item) -> String {
    match &item.kind {
        ItemKind::Expr(e) => match &e.kind {
            ExprKind::Ident(n) => format!("`{n}`"),
            ExprKind::Number(_) => "a number".into(),
            ExprKind::String(_) => "a string".into(),
            ExprKind::Vector(_) => "a vector".into(),
            _ => "an expression".into(),
        },
        ItemKind::Keyword(k) => format!("`{k}`"),
        ItemKind::Block(b) => format!("`{} {{...}}`", b.keyword),
        ItemKind::CondBlock { .. } => "a conditional block".into(),
        ItemKind::Entry(_) => "a map entry `[...]`".into(),
        ItemKind::Directive(_) => "a directive".into(),
    }
}

/// The "this does not belong here" error for an item of a block, with did-you-mean help among the
/// keywords valid in that block.
pub fn unexpected<'a>(ip: &Interp<'a>, item: &'a Item, block: &str, allowed: &[&str]) -> Diag {
    let word: Option<&str> = match &item.kind {
        ItemKind::Keyword(k) => Some(k),
        ItemKind::Block(b) => Some(b.keyword),
        ItemKind::Expr(Expr {
            kind: ExprKind::Ident(n),
            ..
        }) if ip.lookup(n).is_none() => Some(n),
        _ => None,
    };
    let mut d = match (&item.kind, word) {
        (ItemKind::Expr(_), Some(w)) => {
            Diag::error(item.span, format!("unknown keyword `{w}` in {block}"))
                .with_label("not a keyword of this block nor a declared identifier")
        }
        (_, Some(w)) => Diag::error(item.span, format!("`{w}` is not allowed in {block}"))
            .with_label(format!("unexpected in {block}")),
        _ => Diag::error(
            item.span,
            format!("unexpected {} in {block}", describe(item)),
        )
        .with_label(format!("unexpected in {block}")),
    };
    if let Some(w) = word
        && let Some(s) = did_you_mean(w, allowed.iter().copied())
    {
        d = d.with_help(format!("did you mean `{s}`?"));
    } else if !allowed.is_empty() {
        let mut list: Vec<&str> = allowed.to_vec();
        list.sort_unstable();
        list.dedup();
        d = d.with_help(format!("allowed here: {}", list.join(", ")));
    }
    d
}

/// The error for a value of the wrong type.
pub fn wrong_type(span: Span, expected: &str, found: &Value<'_>) -> Diag {
    Diag::error(
        span,
        format!("expected {expected}, found {}", article(found.type_name())),
    )
    .with_label(format!("this is {}", article(found.type_name())))
}

/// "a float", "an object".
pub fn article(name: &str) -> String {
    if name.starts_with(['a', 'e', 'i', 'o', 'u']) {
        format!("an {name}")
    } else {
        format!("a {name}")
    }
}

/// If `item` is an identifier nobody declared, the "unknown keyword" error (a misspelt keyword is
/// parsed as an identifier).
pub fn check_ident<'a>(
    ip: &Interp<'a>,
    item: &'a Item,
    block: &str,
    allowed: &[&str],
) -> Result<(), Diag> {
    if let ItemKind::Expr(Expr {
        kind: ExprKind::Ident(n),
        ..
    }) = &item.kind
        && ip.lookup(n).is_none()
        && !is_builtin_ident(n)
    {
        return Err(unexpected(ip, item, block, allowed));
    }
    Ok(())
}

/// Identifiers the interpreter provides without a declaration.
fn is_builtin_ident(n: &str) -> bool {
    matches!(
        n,
        "x" | "y"
            | "z"
            | "t"
            | "u"
            | "v"
            | "pi"
            | "tau"
            | "clock"
            | "clock_delta"
            | "clock_on"
            | "final_clock"
            | "final_frame"
            | "frame_number"
            | "initial_clock"
            | "initial_frame"
            | "image_width"
            | "image_height"
            | "version"
            | "true"
            | "false"
            | "yes"
            | "no"
            | "on"
            | "off"
            | "now"
            | "input_file_name"
    )
}
