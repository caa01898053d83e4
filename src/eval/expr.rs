//! Expression evaluation: operators with POV-Ray's promotion and tolerance rules, identifiers,
//! member access, array indexing, colour literals and the typed conversions the scene part uses.

use std::rc::Rc;
use std::sync::Arc;

use glam::DVec3;

use super::interp::{Diag, EPSILON, Interp, MAX_STRING_LEN, array_index};
use super::value::{Value, Vector};
use crate::color::Color;
use crate::diagnostics::{Span, did_you_mean};
use crate::syntax::ast::{BinOp, ColorKind, Expr, ExprKind, Name, UnOp};

/// A float, vector or colour seen as POV-Ray's expression vector: 1 to 5 terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num {
    pub terms: usize,
    pub c: [f64; 5],
    /// The value was a colour (so the result of arithmetic on it is one too).
    pub color: bool,
}

impl Num {
    /// A float.
    pub fn float(v: f64) -> Num {
        Num {
            terms: 1,
            c: [v, 0.0, 0.0, 0.0, 0.0],
            color: false,
        }
    }

    /// The numeric view of a value, if it has one.
    pub fn of(v: &Value<'_>) -> Option<Num> {
        match v {
            Value::Float(f) => Some(Num::float(*f)),
            Value::Vector(v) => Some(Num {
                terms: v.len as usize,
                c: v.c,
                color: false,
            }),
            Value::Color(c) => Some(Num {
                terms: 5,
                c: c.to_array(),
                color: true,
            }),
            _ => None,
        }
    }

    /// POV-Ray's `Promote_Express`: a float is replicated, a shorter vector padded with zeros.
    pub fn promote(&mut self, terms: usize) {
        if self.terms >= terms {
            return;
        }
        if self.terms == 1 {
            for i in 1..terms {
                self.c[i] = self.c[0];
            }
        } else {
            for i in self.terms..terms {
                self.c[i] = 0.0;
            }
        }
        self.terms = terms;
    }

    /// Back to a value: a float, a vector or a colour.
    pub fn into_value<'a>(self) -> Value<'a> {
        if self.color {
            let mut s = self;
            s.promote(5);
            Value::Color(Color::from_array(s.c))
        } else if self.terms == 1 {
            Value::Float(self.c[0])
        } else {
            Value::Vector(Vector {
                len: self.terms as u8,
                c: self.c,
            })
        }
    }
}

pub(crate) fn truth(v: f64) -> bool {
    v.abs() > EPSILON
}

fn b2f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

impl<'a> Interp<'a> {
    /// Evaluates an expression.
    pub fn eval_expr(&mut self, e: &'a Expr) -> Result<Value<'a>, Diag> {
        match &e.kind {
            ExprKind::Number(n) => Ok(Value::Float(*n)),
            ExprKind::String(s) => Ok(Value::String(s.clone())),
            ExprKind::Ident(name) => self.ident_value(name, e.span),
            ExprKind::Vector(comps) => {
                if comps.len() < 2 || comps.len() > 5 {
                    return Err(Diag::error(
                        e.span,
                        format!(
                            "a vector has 2 to 5 components, this one has {}",
                            comps.len()
                        ),
                    ));
                }
                let mut c = [0.0; 5];
                for (i, comp) in comps.iter().enumerate() {
                    c[i] = self.expect_float(comp)?;
                }
                Ok(Value::Vector(Vector {
                    len: comps.len() as u8,
                    c,
                }))
            }
            ExprKind::Unary(op, inner) => {
                let v = self.eval_expr(inner)?;
                let mut n = self.num(&v, inner.span, "a number")?;
                for x in n.c.iter_mut().take(n.terms) {
                    *x = match op {
                        UnOp::Neg => -*x,
                        UnOp::Plus => *x,
                        UnOp::Not => b2f(!truth(*x)),
                    };
                }
                Ok(n.into_value())
            }
            ExprKind::Binary(op, l, r) => {
                if is_arith(*op)
                    && let Some(kind) = leftmost_color(l)
                {
                    // POV-Ray reads `rgb` followed by a whole expression: `rgb 1 + 0.5` is `rgb (1 + 0.5)`.
                    let v = self.eval_without_color(e)?;
                    return self.color_from_value(kind, v, e.span);
                }
                self.binary(*op, l, r, e.span)
            }
            ExprKind::Ternary(c, a, b) => {
                let cv = self.eval_expr(c)?;
                let Value::Float(f) = cv else {
                    return Err(Diag::error(c.span, "conditional must evaluate to a float")
                        .with_label(format!("this is a {}", cv.type_name())));
                };
                if truth(f) {
                    self.eval_expr(a)
                } else {
                    self.eval_expr(b)
                }
            }
            ExprKind::Color(kind, inner) => self.color_literal(*kind, inner),
            ExprKind::Call {
                callee,
                callee_span,
                args,
            } => self.call(callee, *callee_span, args, e.span),
            ExprKind::Index(..) => self.index_value(e),
            ExprKind::Member(base, member) => {
                let v = self.eval_expr(base)?;
                self.member(v, member, base.span, e.span)
            }
            ExprKind::Block(b) => self.block_value(b, e.span),
            ExprKind::Directive(item) => {
                self.expanded_value(std::slice::from_ref(&**item), e.span, "this directive")
            }
        }
    }

    /// The numeric view of a value, or an error naming what was expected.
    pub fn num(&self, v: &Value<'a>, span: Span, what: &str) -> Result<Num, Diag> {
        Num::of(v).ok_or_else(|| {
            Diag::error(span, format!("{what} expected but {} found", v.type_name()))
                .with_label(format!("this is a {}", v.type_name()))
        })
    }

    /// Evaluates an arithmetic chain whose leftmost operand is a colour literal, with that literal
    /// replaced by its operand.
    fn eval_without_color(&mut self, e: &'a Expr) -> Result<Value<'a>, Diag> {
        match &e.kind {
            ExprKind::Binary(op, l, r) if is_arith(*op) => {
                let lv = self.eval_without_color(l)?;
                let rv = self.eval_expr(r)?;
                self.binary_values(*op, lv, l.span, rv, r.span, e.span)
            }
            ExprKind::Color(_, inner) => self.eval_expr(inner),
            _ => self.eval_expr(e),
        }
    }

    fn binary(
        &mut self,
        op: BinOp,
        l: &'a Expr,
        r: &'a Expr,
        span: Span,
    ) -> Result<Value<'a>, Diag> {
        let lv = self.eval_expr(l)?;
        let rv = self.eval_expr(r)?;
        // Two floats, as `binary_values` computes them, without moving both values into it.
        if let (Value::Float(x), Value::Float(y)) = (&lv, &rv) {
            let (v, div_zero) = float_op(op, *x, *y);
            if div_zero {
                self.warn(r.span, "divide by zero");
            }
            lv.discard();
            rv.discard();
            return Ok(Value::Float(v));
        }
        self.binary_values(op, lv, l.span, rv, r.span, span)
    }

    pub(crate) fn binary_values(
        &mut self,
        op: BinOp,
        lv: Value<'a>,
        lspan: Span,
        rv: Value<'a>,
        rspan: Span,
        span: Span,
    ) -> Result<Value<'a>, Diag> {
        let (l, r) = (Spanned { span: lspan }, Spanned { span: rspan });
        // Two floats, by far the most common case (loop bodies), without the vector machinery.
        if let (Value::Float(x), Value::Float(y)) = (&lv, &rv) {
            let (v, div_zero) = float_op(op, *x, *y);
            if div_zero {
                self.warn(r.span, "divide by zero");
            }
            return Ok(Value::Float(v));
        }
        if let (Value::String(a), Value::String(b)) = (&lv, &rv) {
            let ord = a.as_bytes().cmp(b.as_bytes());
            use std::cmp::Ordering::*;
            let res = match op {
                BinOp::Lt => ord == Less,
                BinOp::Le => ord != Greater,
                BinOp::Eq => ord == Equal,
                BinOp::Ne => ord != Equal,
                BinOp::Ge => ord != Less,
                BinOp::Gt => ord == Greater,
                _ => {
                    return Err(Diag::error(
                        span,
                        format!("the operator `{}` does not apply to strings", op_str(op)),
                    )
                    .with_help("use concat(a, b) to join strings"));
                }
            };
            return Ok(Value::Float(b2f(res)));
        }
        if matches!(lv, Value::String(_)) || matches!(rv, Value::String(_)) {
            let (bad, bspan) = if matches!(lv, Value::String(_)) {
                (&rv, r.span)
            } else {
                (&lv, l.span)
            };
            if Num::of(bad).is_some() {
                return Err(Diag::error(
                    bspan,
                    format!(
                        "cannot combine a string and a {} with `{}`",
                        bad.type_name(),
                        op_str(op)
                    ),
                ));
            }
        }
        let mut a = self.num(&lv, l.span, "a number")?;
        let mut b = self.num(&rv, r.span, "a number")?;
        let terms = a.terms.max(b.terms);
        a.promote(terms);
        b.promote(terms);
        let mut out = Num {
            terms,
            c: [0.0; 5],
            color: a.color || b.color,
        };
        let mut div_zero = false;
        for i in 0..terms {
            let (v, dz) = float_op(op, a.c[i], b.c[i]);
            out.c[i] = v;
            div_zero |= dz;
        }
        if div_zero {
            self.warn(r.span, "divide by zero");
        }
        Ok(out.into_value())
    }

    fn color_literal(&mut self, kind: ColorKind, inner: &'a Expr) -> Result<Value<'a>, Diag> {
        let v = self.eval_expr(inner)?;
        self.color_from_value(kind, v, inner.span)
    }

    /// `rgb V` (and the other colour keywords) applied to a value.
    fn color_from_value(
        &mut self,
        kind: ColorKind,
        v: Value<'a>,
        span: Span,
    ) -> Result<Value<'a>, Diag> {
        let inner = Spanned { span };
        let n = self.num(&v, inner.span, "a float or vector")?;
        v.discard();
        let want = match kind {
            ColorKind::Rgb | ColorKind::Srgb => 3,
            ColorKind::Rgbf | ColorKind::Rgbt | ColorKind::Srgbf | ColorKind::Srgbt => 4,
            ColorKind::Rgbft | ColorKind::Srgbft => 5,
        };
        let mut m = n;
        if m.terms == 1 {
            m.promote(want);
        } else if m.terms < want {
            return Err(Diag::error(
                inner.span,
                format!(
                    "this colour needs {want} components, the vector has {}",
                    m.terms
                ),
            ));
        }
        let c = m.c;
        let mut col = match kind {
            ColorKind::Rgb | ColorKind::Srgb => Color::rgb(c[0], c[1], c[2]),
            ColorKind::Rgbf | ColorKind::Srgbf => Color::rgbft(c[0], c[1], c[2], c[3], 0.0),
            ColorKind::Rgbt | ColorKind::Srgbt => Color::rgbft(c[0], c[1], c[2], 0.0, c[3]),
            ColorKind::Rgbft | ColorKind::Srgbft => Color::rgbft(c[0], c[1], c[2], c[3], c[4]),
        };
        if matches!(
            kind,
            ColorKind::Srgb | ColorKind::Srgbf | ColorKind::Srgbt | ColorKind::Srgbft
        ) {
            let Some(gamma) = self.assumed_gamma else {
                return Err(Diag::error(
                    inner.span,
                    "cannot use srgb colours before assumed_gamma has been set",
                )
                .with_help("add `global_settings { assumed_gamma 1.0 }` before this colour"));
            };
            let conv = |v: f64| {
                let lin = if v < 0.04045 {
                    v / 12.92
                } else {
                    ((v + 0.055) / 1.055).powf(2.4)
                };
                if gamma == 1.0 {
                    lin
                } else {
                    lin.powf(1.0 / gamma)
                }
            };
            col.r = conv(col.r);
            col.g = conv(col.g);
            col.b = conv(col.b);
        }
        Ok(Value::Color(col))
    }

    fn ident_value(&mut self, name: &Name, span: Span) -> Result<Value<'a>, Diag> {
        if let Some(v) = self.lookup(name) {
            return Ok(match v {
                // Floats first: loop counters and streams, read most often, skip the clone call.
                Value::Float(f) => Value::Float(*f),
                Value::Array(a) => Value::Array(Rc::clone(a)),
                other => other.clone(),
            });
        }
        if let Some(v) = self.builtin_ident(name) {
            return Ok(v);
        }
        Err(self.undeclared(name, span))
    }

    /// "undeclared identifier" with a did-you-mean suggestion.
    pub fn undeclared(&self, name: &str, span: Span) -> Diag {
        let names = self.visible_names();
        let d =
            Diag::error(span, format!("undeclared identifier `{name}`")).with_label("not declared");
        match did_you_mean(name, names.iter().map(|n| &**n)) {
            Some(s) => d.with_help(format!("did you mean `{s}`?")),
            None => d,
        }
    }

    fn index_value(&mut self, e: &'a Expr) -> Result<Value<'a>, Diag> {
        let mut indices = Vec::new();
        let mut base = e;
        while let ExprKind::Index(b, i) = &base.kind {
            indices.push(&**i);
            base = b;
        }
        indices.reverse();
        let bv = self.eval_expr(base)?;
        let Value::Array(arr) = bv else {
            return Err(Diag::error(
                base.span,
                format!("only arrays can be indexed, this is a {}", bv.type_name()),
            ));
        };
        let mut idx = Vec::with_capacity(indices.len());
        for i in indices {
            idx.push((self.expect_float(i)? as i64, i.span));
        }
        let a = arr.borrow();
        let flat = array_index(&a, &idx, e.span)?;
        match &a.elems[flat] {
            Some(v) => Ok(v.clone()),
            None => Err(Diag::error(e.span, "this array element was never assigned")
                .with_label("uninitialised element")
                .with_note(a.span, "array created here")),
        }
    }

    fn member(
        &mut self,
        v: Value<'a>,
        member: &str,
        base_span: Span,
        span: Span,
    ) -> Result<Value<'a>, Diag> {
        let n = self.num(&v, base_span, "a vector or colour")?;
        let i = match member {
            "x" | "u" | "red" => 0,
            "y" | "v" | "green" => 1,
            "z" | "blue" => 2,
            "t" | "filter" => 3,
            "transmit" => 4,
            "gray" | "grey" => {
                let mut m = n;
                m.promote(3);
                if n.terms == 1 {
                    m.c = [n.c[0]; 5];
                }
                return Ok(Value::Float(
                    0.297 * m.c[0] + 0.589 * m.c[1] + 0.114 * m.c[2],
                ));
            }
            "hf" => return Err(self.unsupported(span, ".hf")),
            other => {
                return Err(Diag::error(span, format!("unknown component `.{other}`"))
                    .with_help("components are .x .y .z .t .u .v .red .green .blue .filter .transmit .gray"));
            }
        };
        if i >= n.terms {
            return Err(Diag::error(
                span,
                format!("a {} has no component `.{member}`", v.type_name()),
            )
            .with_label(format!(
                "this {} has {} component{}",
                v.type_name(),
                n.terms,
                if n.terms == 1 { "" } else { "s" }
            )));
        }
        Ok(Value::Float(n.c[i]))
    }

    // ----------------------------------------------------------------------------------------
    // Typed helpers

    /// A number or a float variable, read without building and dropping a value (what
    /// `eval_expr` would give for it); `None` for any other expression.
    #[inline]
    pub(super) fn direct_float(&self, e: &Expr) -> Option<f64> {
        match &e.kind {
            ExprKind::Number(n) => Some(*n),
            ExprKind::Ident(name) => match self.lookup(name) {
                Some(Value::Float(f)) => Some(*f),
                _ => None,
            },
            _ => None,
        }
    }

    /// A float operand read without building a value: a number, a float variable, or `rand(R)`
    /// (which `call` would take the same way). `None`, with nothing evaluated, for anything else.
    fn float_operand(&mut self, e: &'a Expr) -> Option<Result<f64, Diag>> {
        if let Some(f) = self.direct_float(e) {
            return Some(Ok(f));
        }
        match &e.kind {
            ExprKind::Call { callee, args, .. } if callee.id() == Name::RAND => {
                Some(self.rand_call(args, e.span))
            }
            _ => None,
        }
    }

    /// Evaluates a float expression.
    pub fn expect_float(&mut self, e: &'a Expr) -> Result<f64, Diag> {
        if let Some(f) = self.float_operand(e) {
            return f;
        }
        // `I - 49.5`, `rand(R) * 2`: operands read as `binary` reads them (left first, then right),
        // without the values in between. The left operand is never a colour, so `rgb`'s whole-
        // expression rule (see `eval_expr`) cannot apply.
        if let ExprKind::Binary(op, l, r) = &e.kind
            && let Some(x) = self.float_operand(l)
        {
            let x = x?;
            let y = match self.float_operand(r) {
                Some(y) => y?,
                None => {
                    let rv = self.eval_expr(r)?;
                    let v = self.binary_values(*op, Value::Float(x), l.span, rv, r.span, e.span)?;
                    let f = Self::to_float(&v, e.span);
                    v.discard();
                    return f;
                }
            };
            let (v, div_zero) = float_op(*op, x, y);
            if div_zero {
                self.warn(r.span, "divide by zero");
            }
            return Ok(v);
        }
        let v = self.eval_expr(e)?;
        let f = Self::to_float(&v, e.span);
        v.discard();
        f
    }

    /// A float value, or the error POV-Ray gives.
    pub fn to_float(v: &Value<'a>, span: Span) -> Result<f64, Diag> {
        match v {
            Value::Float(f) => Ok(*f),
            other => Err(Diag::error(
                span,
                format!("float expected but {} found", other.type_name()),
            )
            .with_label(format!("this is a {}", other.type_name()))),
        }
    }

    /// Evaluates a vector of any size (a float stays a 1-term float promoted by the caller).
    pub fn expect_num(&mut self, e: &'a Expr) -> Result<Num, Diag> {
        let v = self.eval_expr(e)?;
        self.num(&v, e.span, "a float or vector")
    }

    /// Evaluates a 3-vector: a float is replicated, a 2-vector gets z = 0; 4/5-vectors and colours are errors.
    pub fn expect_vector3(&mut self, e: &'a Expr) -> Result<DVec3, Diag> {
        let v = self.eval_expr(e)?;
        let r = Self::to_vector3(&v, e.span);
        v.discard();
        r
    }

    /// A value as a 3-vector (see [`Interp::expect_vector3`]).
    pub fn to_vector3(v: &Value<'a>, span: Span) -> Result<DVec3, Diag> {
        match v {
            Value::Float(f) => Ok(DVec3::splat(*f)),
            Value::Vector(v) if v.len <= 3 => Ok(v.to_dvec3()),
            Value::Vector(v) => Err(Diag::error(
                span,
                format!("vector expected but {}-component vector found", v.len),
            )),
            Value::Color(_) => Err(Diag::error(
                span,
                "vector expected but color expression found",
            )),
            other => Err(Diag::error(
                span,
                format!("vector expected but {} found", other.type_name()),
            )
            .with_label(format!("this is a {}", other.type_name()))),
        }
    }

    /// Evaluates a 2-vector (`u`/`v` style; a float is replicated).
    pub fn expect_vector2(&mut self, e: &'a Expr) -> Result<glam::DVec2, Diag> {
        let v = self.eval_expr(e)?;
        match v {
            Value::Float(f) => Ok(glam::DVec2::splat(f)),
            Value::Vector(v) => Ok(v.to_dvec2()),
            other => Err(Diag::error(
                e.span,
                format!("vector expected but {} found", other.type_name()),
            )),
        }
    }

    /// Evaluates a colour: a float goes to all five components, a vector is padded with zeros.
    pub fn expect_color(&mut self, e: &'a Expr) -> Result<Color, Diag> {
        let v = self.eval_expr(e)?;
        let c = Self::to_color(&v, e.span);
        v.discard();
        c
    }

    /// A value as a colour (see [`Interp::expect_color`]).
    pub fn to_color(v: &Value<'a>, span: Span) -> Result<Color, Diag> {
        match v {
            Value::Color(c) => Ok(*c),
            Value::Float(f) => Ok(Color::splat5(*f)),
            Value::Vector(v) => Ok(Color::from_array(v.resized(5).c)),
            other => Err(Diag::error(
                span,
                format!("color expected but {} found", other.type_name()),
            )
            .with_label(format!("this is a {}", other.type_name()))),
        }
    }

    /// Evaluates a string expression.
    pub fn expect_string(&mut self, e: &'a Expr) -> Result<Arc<str>, Diag> {
        let v = self.eval_expr(e)?;
        Self::to_string_value(&v, e.span)
    }

    /// A string value.
    pub fn to_string_value(v: &Value<'a>, span: Span) -> Result<Arc<str>, Diag> {
        match v {
            Value::String(s) => Ok(s.clone()),
            other => Err(Diag::error(
                span,
                format!("string expected but {} found", other.type_name()),
            )
            .with_label(format!("this is a {}", other.type_name()))),
        }
    }

    /// Checks a string built by a string function against the length limit.
    pub fn checked_string(&self, s: String, span: Span) -> Result<Value<'a>, Diag> {
        if s.len() > MAX_STRING_LEN {
            return Err(Diag::error(
                span,
                format!("string longer than {MAX_STRING_LEN} bytes"),
            ));
        }
        Ok(Value::String(Arc::from(s)))
    }
}

/// A binary operator on two numbers (one component of a vector operation), and whether it divided
/// by zero (the result is then infinite, with a warning, as in POV-Ray).
fn float_op(op: BinOp, x: f64, y: f64) -> (f64, bool) {
    let v = match op {
        BinOp::Add => x + y,
        BinOp::Sub => x - y,
        BinOp::Mul => x * y,
        BinOp::Div => {
            if y == 0.0 {
                return (f64::INFINITY, true);
            }
            x / y
        }
        BinOp::Lt => b2f(x < y),
        BinOp::Le => b2f(x <= y || !truth(x - y)),
        BinOp::Eq => b2f(!truth(x - y)),
        BinOp::Ne => b2f(truth(x - y)),
        BinOp::Ge => b2f(x >= y || !truth(x - y)),
        BinOp::Gt => b2f(x > y),
        BinOp::And => b2f(truth(x) && truth(y)),
        BinOp::Or => b2f(truth(x) || truth(y)),
    };
    (v, false)
}

/// Just a span, so that messages can point at operands that were evaluated already.
struct Spanned {
    span: Span,
}

fn is_arith(op: BinOp) -> bool {
    matches!(op, BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div)
}

/// The colour keyword of the leftmost operand of an arithmetic chain, if it is a colour literal.
fn leftmost_color(e: &Expr) -> Option<ColorKind> {
    match &e.kind {
        ExprKind::Color(k, _) => Some(*k),
        ExprKind::Binary(op, l, _) if is_arith(*op) => leftmost_color(l),
        _ => None,
    }
}

fn op_str(op: BinOp) -> &'static str {
    match op {
        BinOp::And => "&",
        BinOp::Or => "|",
        BinOp::Lt => "<",
        BinOp::Le => "<=",
        BinOp::Eq => "=",
        BinOp::Ne => "!=",
        BinOp::Ge => ">=",
        BinOp::Gt => ">",
        BinOp::Add => "+",
        BinOp::Sub => "-",
        BinOp::Mul => "*",
        BinOp::Div => "/",
    }
}
