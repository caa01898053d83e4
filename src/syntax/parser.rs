//! The pest parser and the conversion of its pairs into the AST of [`super::ast`].

use std::cell::RefCell;
use std::sync::{Arc, LazyLock};

use pest::Parser as _;
use pest::iterators::{Pair, Pairs};
use pest::pratt_parser::{Assoc, Op, PrattParser};

use super::ast::*;
use super::errors;
use super::keywords;
use crate::diagnostics::{Diagnostic, Diagnostics, FileId};

/// The parser generated from `grammar/povray.pest`.
#[derive(pest_derive::Parser)]
#[grammar = "../grammar/povray.pest"]
pub(crate) struct PovParser;

/// POV-Ray's operator precedence, lowest first (semantics reference 7.2). A colour prefix takes the
/// whole arithmetic expression after it, as POV-Ray's `Parse_Colour` does (`rgb 1 + 0.5` is
/// `rgb (1 + 0.5)`, and the filter/transmit channels stay 0).
static PRATT: LazyLock<PrattParser<Rule>> = LazyLock::new(|| {
    PrattParser::new()
        .op(Op::infix(Rule::ternary, Assoc::Right))
        .op(Op::infix(Rule::and, Assoc::Left) | Op::infix(Rule::or, Assoc::Left))
        .op(Op::infix(Rule::lt, Assoc::Left)
            | Op::infix(Rule::le, Assoc::Left)
            | Op::infix(Rule::eq, Assoc::Left)
            | Op::infix(Rule::ne, Assoc::Left)
            | Op::infix(Rule::ge, Assoc::Left)
            | Op::infix(Rule::gt, Assoc::Left))
        .op(Op::prefix(Rule::color_prefix))
        .op(Op::infix(Rule::add, Assoc::Left) | Op::infix(Rule::sub, Assoc::Left))
        .op(Op::infix(Rule::mul, Assoc::Left) | Op::infix(Rule::div, Assoc::Left))
        .op(Op::prefix(Rule::neg) | Op::prefix(Rule::pos) | Op::prefix(Rule::not))
        .op(Op::postfix(Rule::member) | Op::postfix(Rule::index))
});

/// Parses `text` (the whole of `file`) with the grammar's `file` rule.
pub(crate) fn parse_text(text: &str, file: FileId) -> (Vec<Item>, Diagnostics) {
    match PovParser::parse(Rule::file, text) {
        Ok(mut pairs) => {
            let b = Builder::new(text, file, 0);
            let items = match pairs.next() {
                Some(file_pair) => b.items_of(file_pair),
                None => Vec::new(),
            };
            (items, b.diags.into_inner())
        }
        Err(e) => (Vec::new(), recover(text, file, &e)),
    }
}

/// At most this many syntax errors are reported for one file.
const MAX_SYNTAX_ERRORS: usize = 20;

/// The diagnostics of a file that does not parse: the first error, then the errors found by parsing
/// on from the next statement that starts outside every bracket and directive after it (typst-style
/// recovery: later mistakes are reported too, without cascades from the first one).
fn recover(text: &str, file: FileId, first: &pest::error::Error<Rule>) -> Diagnostics {
    let mut diags = vec![errors::from_pest(first, text, file, 0)];
    let mut pos = errors::error_pos(first);
    while diags.len() < MAX_SYNTAX_ERRORS {
        let Some(start) = errors::resync_point(text, pos) else {
            break;
        };
        let rest = &text[start..];
        match PovParser::parse(Rule::items_only, rest) {
            Ok(mut pairs) => {
                // The rest parses: its AST is dropped (the file has errors), its warnings and
                // errors from building (unknown blocks, ...) are kept.
                let b = Builder::new(rest, file, start);
                if let Some(p) = pairs.next() {
                    let _ = b.items_of(p);
                }
                diags.extend(b.diags.into_inner());
                break;
            }
            Err(e) => {
                diags.push(errors::from_pest(&e, rest, file, start));
                pos = start + errors::error_pos(&e).max(1);
            }
        }
    }
    diags
}

/// Builds AST nodes from pairs. `base` is the byte offset of the parsed text in the file (non-zero
/// when a piece of a file, such as a macro body, is parsed on its own).
struct Builder<'t> {
    _text: std::marker::PhantomData<&'t str>,
    file: FileId,
    base: usize,
    diags: RefCell<Diagnostics>,
}

impl<'t> Builder<'t> {
    fn new(text: &'t str, file: FileId, base: usize) -> Builder<'t> {
        let _ = text;
        Builder {
            _text: std::marker::PhantomData,
            file,
            base,
            diags: RefCell::new(Vec::new()),
        }
    }

    fn span(&self, p: &Pair<Rule>) -> Span {
        let s = p.as_span();
        // pest lets a rule that ends in a repetition swallow the blanks after it; spans should not.
        let end = s.start() + s.as_str().trim_end().len();
        Span::new(self.file, self.base + s.start(), self.base + end)
    }

    fn error(&self, d: Diagnostic) {
        self.diags.borrow_mut().push(d);
    }

    /// The `&'static str` of a keyword the grammar matched.
    fn keyword(&self, p: &Pair<Rule>) -> &'static str {
        let text = p.as_str().trim();
        match keywords::lookup(text) {
            Some(k) => k,
            None => {
                // Only possible if the grammar's list and KEYWORDS disagree (a test guards this).
                self.error(
                    Diagnostic::error(
                        self.span(p),
                        format!("internal error: `{text}` is not in the keyword table"),
                    )
                    .with_label("unknown keyword"),
                );
                "object"
            }
        }
    }

    /// The items inside a pair (a `file`, `items`, `array_items`... node, or any node whose children
    /// are items).
    fn items_of(&self, p: Pair<Rule>) -> Vec<Item> {
        let mut out = Vec::new();
        self.push_items(p.into_inner(), &mut out);
        out
    }

    fn push_items(&self, pairs: Pairs<Rule>, out: &mut Vec<Item>) {
        for p in pairs {
            match p.as_rule() {
                Rule::items | Rule::array_items => self.push_items(p.into_inner(), out),
                _ => {
                    if let Some(item) = self.item(p) {
                        out.push(item);
                    }
                }
            }
        }
    }

    fn item(&self, p: Pair<Rule>) -> Option<Item> {
        let span = self.span(&p);
        let kind = match p.as_rule() {
            Rule::expr | Rule::full_expr => ItemKind::Expr(self.expr(p)),
            Rule::keyword_item => ItemKind::Keyword(self.keyword(&p)),
            Rule::block => ItemKind::Block(self.block(p)),
            Rule::array_group => ItemKind::Block(self.array_group(p)),
            Rule::bad_block => {
                self.bad_block(p);
                return None;
            }
            Rule::entry => ItemKind::Entry(self.items_of(p)),
            Rule::cond_block => self.cond_block(p),
            Rule::cond_wrapper => self.cond_wrapper(p)?,
            Rule::stray_hash => {
                self.error(
                    Diagnostic::warning(span, "a `#` without a directive name is ignored")
                        .with_label("stray `#`"),
                );
                return None;
            }
            Rule::directive => ItemKind::Directive(self.directive(p)?),
            Rule::EOI | Rule::rbrace | Rule::lbrace | Rule::rbracket | Rule::rparen => return None,
            _ => return None,
        };
        Some(Item { kind, span })
    }

    // ------------------------------------------------------------------ expressions

    fn expr(&self, p: Pair<Rule>) -> Expr {
        PRATT
            .map_primary(|q| self.primary(q))
            .map_prefix(|op, rhs| {
                let span = self.span(&op).join(rhs.span);
                let kind = match op.as_rule() {
                    Rule::neg => ExprKind::Unary(UnOp::Neg, Box::new(rhs)),
                    Rule::pos => ExprKind::Unary(UnOp::Plus, Box::new(rhs)),
                    Rule::not => ExprKind::Unary(UnOp::Not, Box::new(rhs)),
                    _ => ExprKind::Color(color_kind(op.as_str()), Box::new(rhs)),
                };
                Expr { kind, span }
            })
            .map_postfix(|lhs, op| {
                let span = lhs.span.join(self.span(&op));
                let kind = match op.as_rule() {
                    Rule::member => {
                        let name = op.as_str().trim_start_matches('.').trim();
                        ExprKind::Member(Box::new(lhs), Name::from(name))
                    }
                    _ => {
                        let index = match op.into_inner().next() {
                            Some(q) => self.expr(q),
                            None => Expr {
                                kind: ExprKind::Number(0.0),
                                span,
                            },
                        };
                        ExprKind::Index(Box::new(lhs), Box::new(index))
                    }
                };
                Expr { kind, span }
            })
            .map_infix(|lhs, op, rhs| {
                let span = lhs.span.join(rhs.span);
                let bin = match op.as_rule() {
                    Rule::add => Some(BinOp::Add),
                    Rule::sub => Some(BinOp::Sub),
                    Rule::mul => Some(BinOp::Mul),
                    Rule::div => Some(BinOp::Div),
                    Rule::lt => Some(BinOp::Lt),
                    Rule::le => Some(BinOp::Le),
                    Rule::eq => Some(BinOp::Eq),
                    Rule::ne => Some(BinOp::Ne),
                    Rule::ge => Some(BinOp::Ge),
                    Rule::gt => Some(BinOp::Gt),
                    Rule::and => Some(BinOp::And),
                    Rule::or => Some(BinOp::Or),
                    _ => None,
                };
                let kind = match bin {
                    Some(o) => ExprKind::Binary(o, Box::new(lhs), Box::new(rhs)),
                    None => {
                        // The ternary operator carries its middle operand.
                        let middle = match op.into_inner().find(|q| q.as_rule() == Rule::full_expr)
                        {
                            Some(q) => self.expr(q),
                            None => Expr {
                                kind: ExprKind::Number(0.0),
                                span,
                            },
                        };
                        ExprKind::Ternary(Box::new(lhs), Box::new(middle), Box::new(rhs))
                    }
                };
                Expr { kind, span }
            })
            .parse(p.into_inner())
    }

    fn primary(&self, p: Pair<Rule>) -> Expr {
        let span = self.span(&p);
        let kind = match p.as_rule() {
            Rule::number => ExprKind::Number(parse_number(p.as_str())),
            Rule::string => {
                let raw = p.into_inner().next().map(|q| q.as_str()).unwrap_or("");
                ExprKind::String(Arc::from(unescape(raw)))
            }
            Rule::ident | Rule::gamma_word => ExprKind::Ident(Name::from(p.as_str())),
            Rule::expr_directive => match self.directive(p) {
                Some(d) => ExprKind::Directive(Box::new(Item {
                    kind: ItemKind::Directive(d),
                    span,
                })),
                None => ExprKind::Number(0.0),
            },
            Rule::paren => {
                return match p.into_inner().find(|q| q.as_rule() == Rule::full_expr) {
                    Some(q) => Expr {
                        span,
                        ..self.expr(q)
                    },
                    None => Expr {
                        kind: ExprKind::Number(0.0),
                        span,
                    },
                };
            }
            Rule::vector => ExprKind::Vector(
                p.into_inner()
                    .filter(|q| q.as_rule() == Rule::expr)
                    .map(|q| self.expr(q))
                    .collect(),
            ),
            Rule::call | Rule::full_call => {
                let mut inner = p.into_inner();
                let (callee, callee_span) = match inner.next() {
                    Some(q) => (Name::from(q.as_str()), self.span(&q)),
                    None => (Name::from(""), span),
                };
                let mut args: Vec<Arg> = inner
                    .filter(|q| matches!(q.as_rule(), Rule::arg | Rule::full_arg | Rule::empty_arg))
                    .map(|q| {
                        if q.as_rule() == Rule::empty_arg {
                            // Point at the `,` or `)` where the argument is missing.
                            let at = self.base + q.as_span().start();
                            return Arg {
                                items: Vec::new(),
                                span: Span::new(self.file, at, at + 1),
                            };
                        }
                        let aspan = self.span(&q);
                        let mut items = Vec::new();
                        self.push_items(q.into_inner(), &mut items);
                        Arg { items, span: aspan }
                    })
                    .collect();
                // `f(a, b,)`: a trailing comma adds no argument (`f()` keeps its one empty argument).
                if args.len() > 1 && args.last().is_some_and(|a| a.items.is_empty()) {
                    args.pop();
                }
                ExprKind::Call {
                    callee,
                    callee_span,
                    args,
                }
            }
            _ => ExprKind::Number(0.0),
        };
        Expr { kind, span }
    }

    // ------------------------------------------------------------------ blocks

    fn block(&self, p: Pair<Rule>) -> Block {
        let span = self.span(&p);
        let Some(inner) = p.into_inner().next() else {
            return Block {
                keyword: "object",
                keyword_span: span,
                dims: vec![],
                params: vec![],
                body: None,
            };
        };
        let rule = inner.as_rule();
        let mut parts = inner.into_inner();
        let (keyword, keyword_span) = match parts.next() {
            Some(k) => (self.keyword(&k), self.span(&k)),
            None => ("object", span),
        };
        let mut block = Block {
            keyword,
            keyword_span,
            dims: vec![],
            params: vec![],
            body: None,
        };
        match rule {
            Rule::array_block => {
                for q in parts {
                    match q.as_rule() {
                        Rule::dim => {
                            if let Some(e) = q.into_inner().find(|r| r.as_rule() == Rule::full_expr)
                            {
                                block.dims.push(self.expr(e));
                            }
                        }
                        Rule::array_items => block.body = Some(Body::Items(self.items_of(q))),
                        _ => {}
                    }
                }
            }
            Rule::function_block => {
                let mut body = Vec::new();
                for q in parts {
                    match q.as_rule() {
                        Rule::expr => block.dims.push(self.expr(q)),
                        Rule::fn_params => {
                            block.params = q
                                .into_inner()
                                .filter(|r| r.as_rule() == Rule::fn_param)
                                .map(|r| (Name::from(r.as_str()), self.span(&r)))
                                .collect()
                        }
                        Rule::fn_expr => {
                            let ispan = self.span(&q);
                            if let Some(e) = q.into_inner().next() {
                                body.push(Item {
                                    kind: ItemKind::Expr(self.expr(e)),
                                    span: ispan,
                                });
                            }
                        }
                        Rule::items => self.push_items(q.into_inner(), &mut body),
                        _ => {}
                    }
                }
                block.body = Some(Body::Items(body));
            }
            Rule::numbers_block => {
                for q in parts {
                    if q.as_rule() == Rule::number_text {
                        block.body = Some(self.number_body(&q));
                    }
                }
            }
            _ => {
                let mut body = Vec::new();
                for q in parts {
                    if q.as_rule() == Rule::items {
                        self.push_items(q.into_inner(), &mut body);
                    }
                }
                block.body = Some(Body::Items(body));
            }
        }
        block
    }

    /// The body of a mesh2 number list: raw text when it is a plain number list (the grammar only
    /// found its closing brace), otherwise the text parsed as generic items.
    fn number_body(&self, q: &Pair<Rule>) -> Body {
        let text = q.as_str();
        if super::numbers::is_plain_number_list(text) {
            return Body::Numbers(self.span(q));
        }
        let base = self.base + q.as_span().start();
        match PovParser::parse(Rule::items_only, text) {
            Ok(mut pairs) => {
                let b = Builder::new(text, self.file, base);
                let items = pairs.next().map(|p| b.items_of(p)).unwrap_or_default();
                self.diags.borrow_mut().extend(b.diags.into_inner());
                Body::Items(items)
            }
            Err(e) => {
                self.error(errors::from_pest(&e, text, self.file, base));
                Body::Items(Vec::new())
            }
        }
    }

    /// A nested `{ ... }` initialiser of a multi-dimensional array: an `array` block without dims.
    fn array_group(&self, p: Pair<Rule>) -> Block {
        let span = self.span(&p);
        let keyword_span = Span::new(self.file, span.start as usize, (span.start as usize) + 1);
        let mut body = Vec::new();
        for q in p.into_inner() {
            if q.as_rule() == Rule::array_items {
                self.push_items(q.into_inner(), &mut body);
            }
        }
        Block {
            keyword: "array",
            keyword_span,
            dims: vec![],
            params: vec![],
            body: Some(Body::Items(body)),
        }
    }

    fn bad_block(&self, p: Pair<Rule>) {
        let mut inner = p.into_inner();
        let Some(word) = inner.next() else { return };
        let name = word.as_str();
        let mut d = Diagnostic::error(
            self.span(&word),
            format!("`{name}` is not a keyword that takes a `{{ }}` block"),
        )
        .with_label("unknown block keyword");
        if let Some(s) = crate::diagnostics::did_you_mean(name, keywords::KEYWORDS.iter().copied())
        {
            d = d.with_help(format!("did you mean `{s}`?"));
        }
        self.error(d);
        // Still build the body so that the errors inside it are reported as well.
        for q in inner {
            if q.as_rule() == Rule::items {
                let _ = self.items_of(q);
            }
        }
    }

    fn cond_block(&self, p: Pair<Rule>) -> ItemKind {
        let span = self.span(&p);
        let mut cond = None;
        let mut kws = Vec::new();
        let mut body = Vec::new();
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::full_expr => cond = Some(self.expr(q)),
                Rule::keyword => kws.push((self.keyword(&q), self.span(&q))),
                Rule::items => self.push_items(q.into_inner(), &mut body),
                _ => {}
            }
        }
        let cond = cond.unwrap_or(Expr {
            kind: ExprKind::Number(0.0),
            span,
        });
        let (then_keyword, keyword_span) = kws.first().copied().unwrap_or(("union", span));
        let else_keyword = kws.get(1).map(|k| k.0).unwrap_or(then_keyword);
        let block = Block {
            keyword: then_keyword,
            keyword_span,
            dims: vec![],
            params: vec![],
            body: Some(Body::Items(body)),
        };
        ItemKind::CondBlock {
            cond,
            then_keyword,
            else_keyword,
            block,
        }
    }

    /// `#if (C) kw { #end items #if (C) tail } #end` becomes `#if (C) kw { items tail } #else items #end`.
    fn cond_wrapper(&self, p: Pair<Rule>) -> Option<ItemKind> {
        let span = self.span(&p);
        let mut conds = Vec::new();
        let mut kw = None;
        let mut items = Vec::new();
        let mut tail = Vec::new();
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::full_expr => {
                    let text: String = q.as_str().split_whitespace().collect();
                    conds.push((text, self.expr(q)));
                }
                Rule::keyword => kw = Some((self.keyword(&q), self.span(&q))),
                Rule::items => self.push_items(q.into_inner(), &mut items),
                Rule::wrapper_tail => self.push_items(q.into_inner(), &mut tail),
                _ => {}
            }
        }
        let (keyword, keyword_span) = kw?;
        let mut conds = conds.into_iter();
        let (first_text, cond) = conds.next()?;
        if let Some((second_text, second)) = conds.next()
            && second_text != first_text
        {
            self.error(
                Diagnostic::error(
                    second.span,
                    "this `#if` closes a block that another condition opened",
                )
                .with_label("not the same condition as the opening `#if`")
                .with_note(cond.span, "the block was opened under this condition")
                .with_help("write the block out in both branches of one `#if`"),
            );
            return None;
        }
        let mut wrapped_items = items.clone();
        wrapped_items.extend(tail);
        let block = Block {
            keyword,
            keyword_span,
            dims: vec![],
            params: vec![],
            body: Some(Body::Items(wrapped_items)),
        };
        let wrapped = Item {
            kind: ItemKind::Block(block),
            span,
        };
        Some(ItemKind::Directive(Directive::If {
            branches: vec![(cond, vec![wrapped])],
            otherwise: Some(items),
        }))
    }

    // ------------------------------------------------------------------ directives

    fn directive(&self, p: Pair<Rule>) -> Option<Directive> {
        let p = p.into_inner().next()?;
        let span = self.span(&p);
        let rule = p.as_rule();
        let head = p.as_str();
        let mut inner = p.into_inner();
        let d = match rule {
            Rule::declare => {
                let local = inner
                    .next()
                    .map(|k| k.as_rule() == Rule::d_local)
                    .unwrap_or(false);
                if inner.peek().map(|q| q.as_rule()) == Some(Rule::deprecation) {
                    // The deprecation message is only shown by POV-Ray when the name is used.
                    let _ = inner.next();
                }
                let target = match inner.next() {
                    Some(l) => self.lvalue(l),
                    None => LValue {
                        name: Name::from(""),
                        indices: vec![],
                        span,
                    },
                };
                let mut value = Vec::new();
                if let Some(v) = inner.next() {
                    self.decl_value(v, &mut value);
                }
                Directive::Declare {
                    local,
                    target,
                    value,
                }
            }
            Rule::undef => {
                let _ = inner.next();
                let id = inner.next()?;
                Directive::Undef(Name::from(id.as_str()), self.span(&id))
            }
            Rule::if_dir => {
                let _ = inner.next();
                let mut branches = Vec::new();
                let mut otherwise = None;
                let mut cond = None;
                for q in inner {
                    match q.as_rule() {
                        Rule::full_expr | Rule::expr => cond = Some(self.expr(q)),
                        Rule::items => {
                            let c = cond.take().unwrap_or(Expr {
                                kind: ExprKind::Number(0.0),
                                span,
                            });
                            branches.push((c, self.items_of(q)));
                        }
                        Rule::elseif_clause => {
                            let mut c = None;
                            let mut body = Vec::new();
                            for r in q.into_inner() {
                                match r.as_rule() {
                                    Rule::full_expr | Rule::expr => c = Some(self.expr(r)),
                                    Rule::items => body = self.items_of(r),
                                    _ => {}
                                }
                            }
                            let c = c.unwrap_or(Expr {
                                kind: ExprKind::Number(0.0),
                                span,
                            });
                            branches.push((c, body));
                        }
                        Rule::else_clause => otherwise = Some(self.clause_items(q)),
                        _ => {}
                    }
                }
                Directive::If {
                    branches,
                    otherwise,
                }
            }
            Rule::ifdef_dir => {
                let negate = inner
                    .next()
                    .map(|k| k.as_rule() == Rule::d_ifndef)
                    .unwrap_or(false);
                let mut target = LValue {
                    name: Name::from(""),
                    indices: vec![],
                    span,
                };
                let mut then = Vec::new();
                let mut otherwise = None;
                let mut elseifs = Vec::new();
                for q in inner {
                    match q.as_rule() {
                        Rule::lvalue => target = self.lvalue(q),
                        Rule::items => then = self.items_of(q),
                        Rule::elseif_clause => {
                            let qspan = self.span(&q);
                            let mut c = Expr {
                                kind: ExprKind::Number(0.0),
                                span: qspan,
                            };
                            let mut body = Vec::new();
                            for r in q.into_inner() {
                                match r.as_rule() {
                                    Rule::full_expr | Rule::expr => c = self.expr(r),
                                    Rule::items => body = self.items_of(r),
                                    _ => {}
                                }
                            }
                            elseifs.push((c, body, qspan));
                        }
                        Rule::else_clause => otherwise = Some(self.clause_items(q)),
                        _ => {}
                    }
                }
                // `#ifdef (A) ... #elseif (c) ... #else ... #end`: the `#elseif`s become an `#if` in
                // the `#else` branch.
                if let Some(first) = elseifs.first() {
                    let span = elseifs.iter().fold(first.2, |s, e| s.join(e.2));
                    let branches = elseifs.into_iter().map(|(c, b, _)| (c, b)).collect();
                    let nested = Directive::If {
                        branches,
                        otherwise,
                    };
                    otherwise = Some(vec![Item {
                        kind: ItemKind::Directive(nested),
                        span,
                    }]);
                }
                Directive::IfDef {
                    negate,
                    target,
                    then,
                    otherwise,
                }
            }
            Rule::while_dir => {
                let mut cond = Expr {
                    kind: ExprKind::Number(0.0),
                    span,
                };
                let mut body = Vec::new();
                for q in inner {
                    match q.as_rule() {
                        Rule::full_expr | Rule::expr => cond = self.expr(q),
                        Rule::items => body = self.items_of(q),
                        _ => {}
                    }
                }
                Directive::While { cond, body }
            }
            Rule::for_dir => {
                let mut var = (Name::from(""), span);
                let mut exprs = Vec::new();
                let mut body = Vec::new();
                for q in inner {
                    match q.as_rule() {
                        Rule::ident => var = (Name::from(q.as_str()), self.span(&q)),
                        Rule::expr => exprs.push(self.expr(q)),
                        Rule::items => body = self.items_of(q),
                        _ => {}
                    }
                }
                let mut exprs = exprs.into_iter();
                let zero = Expr {
                    kind: ExprKind::Number(0.0),
                    span,
                };
                let start = exprs.next().unwrap_or_else(|| zero.clone());
                let end = exprs.next().unwrap_or(zero);
                let step = exprs.next();
                Directive::For {
                    var: var.0,
                    var_span: var.1,
                    start,
                    end,
                    step,
                    body,
                }
            }
            Rule::switch_dir => {
                let mut value = Expr {
                    kind: ExprKind::Number(0.0),
                    span,
                };
                let mut clauses = Vec::new();
                for q in inner {
                    let label_span = self.span(&q);
                    match q.as_rule() {
                        Rule::full_expr | Rule::expr => value = self.expr(q),
                        Rule::case_clause | Rule::range_clause => {
                            let is_case = q.as_rule() == Rule::case_clause;
                            let mut es = Vec::new();
                            let mut body = Vec::new();
                            let mut label_end = label_span.start;
                            for r in q.into_inner() {
                                match r.as_rule() {
                                    Rule::full_expr => es.push(self.expr(r)),
                                    Rule::rparen => label_end = self.span(&r).end,
                                    Rule::items => body = self.items_of(r),
                                    _ => {}
                                }
                            }
                            let mut es = es.into_iter();
                            let zero = Expr {
                                kind: ExprKind::Number(0.0),
                                span: label_span,
                            };
                            let a = es.next().unwrap_or_else(|| zero.clone());
                            let label = if is_case {
                                SwitchLabel::Case(a)
                            } else {
                                SwitchLabel::Range(a, es.next().unwrap_or(zero))
                            };
                            let label_span = Span {
                                end: label_end,
                                ..label_span
                            };
                            clauses.push(SwitchClause {
                                label,
                                label_span,
                                body,
                            });
                        }
                        Rule::else_clause => {
                            let mut inner = q.into_inner();
                            let label_span =
                                inner.next().map(|k| self.span(&k)).unwrap_or(label_span);
                            let mut body = Vec::new();
                            for r in inner {
                                if r.as_rule() == Rule::items {
                                    body = self.items_of(r);
                                }
                            }
                            clauses.push(SwitchClause {
                                label: SwitchLabel::Else,
                                label_span,
                                body,
                            });
                        }
                        _ => {}
                    }
                }
                Directive::Switch { value, clauses }
            }
            Rule::break_dir => Directive::Break,
            Rule::macro_dir => {
                return Some(Directive::Macro(Arc::new(self.macro_def(inner, span))));
            }
            Rule::include_dir => Directive::Include(self.first_expr(inner, span)),
            Rule::version_dir => Directive::Version(self.first_expr(inner, span)),
            Rule::default_dir => {
                let mut body = Vec::new();
                for q in inner {
                    if q.as_rule() == Rule::items {
                        body = self.items_of(q);
                    }
                }
                Directive::Default(body)
            }
            Rule::message_dir => {
                let kind = match inner.peek().map(|k| k.as_rule()) {
                    Some(Rule::d_warning) => MessageKind::Warning,
                    Some(Rule::d_error) => MessageKind::Error,
                    _ => MessageKind::Debug,
                };
                Directive::Message {
                    kind,
                    text: self.first_expr(inner, span),
                }
            }
            Rule::fopen_dir | Rule::fclose_dir | Rule::rw_dir | Rule::render_dir => {
                let name = match inner.next().map(|k| k.as_rule()) {
                    Some(Rule::d_fopen) => "fopen",
                    Some(Rule::d_fclose) => "fclose",
                    Some(Rule::d_read) => "read",
                    Some(Rule::d_write) => "write",
                    Some(Rule::d_render) => "render",
                    _ => "statistics",
                };
                let mut args = Vec::new();
                for q in inner {
                    let qspan = self.span(&q);
                    match q.as_rule() {
                        Rule::ident => args.push(Item {
                            kind: ItemKind::Expr(Expr {
                                kind: ExprKind::Ident(Name::from(q.as_str())),
                                span: qspan,
                            }),
                            span: qspan,
                        }),
                        Rule::keyword => args.push(Item {
                            kind: ItemKind::Keyword(self.keyword(&q)),
                            span: qspan,
                        }),
                        Rule::expr => args.push(Item {
                            kind: ItemKind::Expr(self.expr(q)),
                            span: qspan,
                        }),
                        Rule::items => self.push_items(q.into_inner(), &mut args),
                        _ => {}
                    }
                }
                Directive::Other { name, args }
            }
            Rule::bad_directive => {
                let word = head.trim_start_matches('#').trim_start();
                let word = &word[..word
                    .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                    .unwrap_or(word.len())];
                let span = Span::new(
                    self.file,
                    span.start as usize,
                    span.start as usize + head.find(word).unwrap_or(0) + word.len(),
                );
                let mut d = Diagnostic::error(span, format!("unknown directive `#{word}`"))
                    .with_label("unknown directive (the rest of the line is skipped)");
                if let Some(s) =
                    crate::diagnostics::did_you_mean(word, keywords::DIRECTIVES.iter().copied())
                {
                    d = d.with_help(format!("did you mean `#{s}`?"));
                }
                self.error(d);
                return None;
            }
            _ => return None,
        };
        Some(d)
    }

    fn clause_items(&self, p: Pair<Rule>) -> Vec<Item> {
        p.into_inner()
            .find(|q| q.as_rule() == Rule::items)
            .map(|q| self.items_of(q))
            .unwrap_or_default()
    }

    fn first_expr(&self, pairs: Pairs<Rule>, span: Span) -> Expr {
        for q in pairs {
            if matches!(q.as_rule(), Rule::expr | Rule::full_expr) {
                return self.expr(q);
            }
        }
        Expr {
            kind: ExprKind::Number(0.0),
            span,
        }
    }

    fn lvalue(&self, p: Pair<Rule>) -> LValue {
        let span = self.span(&p);
        let mut name: Name = Name::from("");
        let mut indices = Vec::new();
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::ident => name = Name::from(q.as_str()),
                Rule::full_expr => indices.push(self.expr(q)),
                _ => {}
            }
        }
        LValue {
            name,
            indices,
            span,
        }
    }

    fn decl_value(&self, p: Pair<Rule>, out: &mut Vec<Item>) {
        for q in p.into_inner() {
            let span = self.span(&q);
            match q.as_rule() {
                Rule::color_seq => self.decl_value(q, out),
                Rule::color_kw | Rule::color_component => {
                    let word = q.as_str();
                    let kw = keywords::lookup(word).unwrap_or("color");
                    out.push(Item {
                        kind: ItemKind::Keyword(kw),
                        span,
                    });
                }
                _ => {
                    if let Some(item) = self.item(q) {
                        out.push(item);
                    }
                }
            }
        }
    }

    fn macro_def(&self, pairs: Pairs<Rule>, span: Span) -> MacroDef {
        let mut name: Name = Name::from("");
        let mut name_span = span;
        let mut params = Vec::new();
        let mut body = Vec::new();
        for q in pairs {
            match q.as_rule() {
                Rule::ident => {
                    name = Name::from(q.as_str());
                    name_span = self.span(&q);
                }
                Rule::param => {
                    let pspan = self.span(&q);
                    let mut optional = false;
                    let mut pname: Name = Name::from("");
                    for r in q.into_inner() {
                        match r.as_rule() {
                            Rule::optional => optional = true,
                            Rule::ident => pname = Name::from(r.as_str()),
                            _ => {}
                        }
                    }
                    params.push(Param {
                        name: pname,
                        optional,
                        span: pspan,
                    });
                }
                Rule::items => body = self.items_of(q),
                Rule::raw_macro_body => body = vec![self.raw_macro_error(&q, &name)],
                _ => {}
            }
        }
        MacroDef {
            name,
            name_span,
            params,
            body,
            span,
        }
    }

    /// A macro body that does not parse on its own becomes an `#error` that fires when the macro is
    /// called (POV-Ray, which expands macros token by token, would only fail, if at all, at that
    /// point). The message says where the structural parse of the body failed.
    fn raw_macro_error(&self, q: &Pair<Rule>, name: &str) -> Item {
        let span = self.span(q);
        let body = q.as_str();
        let start = self.base + q.as_span().start();
        let (err_span, detail) = match PovParser::parse(Rule::items_only, body) {
            Ok(_) => (span, String::from("its body is not complete")),
            Err(e) => {
                let d = errors::from_pest(&e, body, self.file, start);
                (d.span, d.message)
            }
        };
        let text = format!(
            "macro `{name}` cannot be run: its body is not a complete piece of syntax ({detail}); \
             whitted does not support macros that open or close braces or parentheses for their caller"
        );
        let msg = Expr {
            kind: ExprKind::String(Arc::from(text)),
            span: err_span,
        };
        Item {
            kind: ItemKind::Directive(Directive::Message {
                kind: MessageKind::Error,
                text: msg,
            }),
            span: err_span,
        }
    }
}

fn color_kind(s: &str) -> ColorKind {
    match s.trim() {
        "rgbf" => ColorKind::Rgbf,
        "rgbt" => ColorKind::Rgbt,
        "rgbft" => ColorKind::Rgbft,
        "srgb" => ColorKind::Srgb,
        "srgbf" => ColorKind::Srgbf,
        "srgbt" => ColorKind::Srgbt,
        "srgbft" => ColorKind::Srgbft,
        _ => ColorKind::Rgb,
    }
}

/// Parses a number literal as the grammar matched it (`1`, `1.5`, `.5`, `1e3`, `1.e-3`).
pub(crate) fn parse_number(s: &str) -> f64 {
    if let Ok(v) = s.parse::<f64>() {
        return v;
    }
    // Rust does not read `1.e3`; insert the missing fraction digit.
    let fixed = s.replacen(".e", ".0e", 1).replacen(".E", ".0E", 1);
    fixed.parse::<f64>().unwrap_or(0.0)
}

/// Resolves POV-Ray string escapes: `\n \t \r \b \f \v \a \\ \" \'` and `\uXXXX`. An unknown escape
/// keeps the backslash, as POV-Ray does (it only warns).
pub(crate) fn unescape(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('b') => out.push('\u{8}'),
            Some('f') => out.push('\u{c}'),
            Some('v') => out.push('\u{b}'),
            Some('a') => out.push('\u{7}'),
            Some('\\') => out.push('\\'),
            Some('"') => out.push('"'),
            Some('\'') => out.push('\''),
            Some('u') => {
                let hex: String = chars.clone().take(4).collect();
                match (hex.len() == 4)
                    .then(|| u32::from_str_radix(&hex, 16).ok())
                    .flatten()
                    .and_then(char::from_u32)
                {
                    Some(ch) => {
                        out.push(ch);
                        for _ in 0..4 {
                            chars.next();
                        }
                    }
                    None => out.push_str("\\u"),
                }
            }
            Some(other) => {
                out.push('\\');
                out.push(other);
            }
            None => out.push('\\'),
        }
    }
    out
}

/// Parses `text` as one full expression.
pub(crate) fn parse_expr_text(text: &str, file: FileId) -> Result<Expr, Diagnostic> {
    let mut pairs = PovParser::parse(Rule::expr_only, text)
        .map_err(|e| errors::from_pest(&e, text, file, 0))?;
    let b = Builder::new(text, file, 0);
    let e = pairs
        .next()
        .and_then(|p| p.into_inner().find(|q| q.as_rule() == Rule::full_expr))
        .map(|q| b.expr(q))
        .unwrap_or(Expr {
            kind: ExprKind::Number(0.0),
            span: Span::new(file, 0, 0),
        });
    match b.diags.into_inner().into_iter().next() {
        Some(d) => Err(d),
        None => Ok(e),
    }
}
