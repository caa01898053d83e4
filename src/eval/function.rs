//! User functions: `function (x, y) { ... }` compiled to [`FnExpr`] trees and evaluated as floats.
//!
//! Sub-expressions that do not mention a parameter are evaluated once, at declaration, with the
//! ordinary SDL evaluator (so declared floats, array elements and macros work inside functions).

use std::sync::Arc;

use super::builtins::{FLOAT_FUNCTIONS, apply_float};
use super::interp::{Diag, EPSILON, Interp};
use super::value::{FunctionValue, Value, VectorFunction};
use crate::desc::{FnExpr, FunctionRef};
use crate::diagnostics::Span;
use crate::syntax::ast::{BinOp, Block, Body, Expr, ExprKind, Item, ItemKind, Name, UnOp};

/// The marker body of functions whose body is not a float expression (`function { pigment {...} }`).
const UNSUPPORTED: &str = "unsupported";
/// The marker of functions.inc's `internal(n)` functions.
const INTERNAL: &str = "internal";

impl<'a> Interp<'a> {
    /// `function [(params)] { body }` as a value.
    pub fn function_block(&mut self, block: &'a Block, span: Span) -> Result<Value<'a>, Diag> {
        // `function(a, b)` may reach us as bracketed "dims" of plain identifiers rather than params.
        let dim_names: Option<Vec<Name>> = block
            .dims
            .iter()
            .map(|d| match &d.kind {
                ExprKind::Ident(n) => Some(n.clone()),
                _ => None,
            })
            .collect();
        // Parameters written by the user (not the default x, y, z).
        let explicit_params =
            !block.params.is_empty() || dim_names.as_ref().is_some_and(|n| !n.is_empty());
        let params: Vec<Name> = if !block.params.is_empty() {
            block.params.iter().map(|(n, _)| n.clone()).collect()
        } else if let Some(names) = dim_names.filter(|n| !n.is_empty()) {
            names
        } else {
            vec!["x".into(), "y".into(), "z".into()]
        };
        let items = match &block.body {
            Some(Body::Items(items)) => items.as_slice(),
            _ => &[],
        };
        let mut vector = None;
        let body = match items {
            [item] => match &item.kind {
                ItemKind::Expr(e) => self.compile_fn(e, &params)?,
                ItemKind::Block(b) if b.keyword == "transform" || b.keyword == "pigment" => {
                    if b.keyword == "pigment" && explicit_params {
                        return Err(Diag::error(
                            span,
                            "function parameters for pigment functions are not allowed",
                        )
                        .with_label("a pigment function always has the parameters x, y, z"));
                    }
                    vector = Some(match self.item_value(item)? {
                        Value::Transform(t) => VectorFunction::Transform(*t),
                        Value::Pigment(p) => match crate::lower::probe::PigmentProbe::with_globals(
                            &p,
                            &self.scene.desc.global,
                        ) {
                            Ok(probe) => VectorFunction::Pigment(Arc::new(probe)),
                            // Kept as a function that fails when called from the scene language.
                            Err(_) => return Ok(self.unsupported_function(params, span)),
                        },
                        other => {
                            return Err(Diag::error(
                                item.span,
                                format!("{} found in a function body", other.type_name()),
                            ));
                        }
                    });
                    FnExpr::Builtin(UNSUPPORTED, vec![])
                }
                // `function { spline {...} }`: a spline called like a function, `F(t)` giving a vector.
                ItemKind::Block(b) if b.keyword == "spline" => {
                    return self.spline_block(b, item.span);
                }
                // `function { pattern {...} }`: the pattern's value at <x, y, z>.
                ItemKind::Block(b) if b.keyword == "pattern" => {
                    if explicit_params {
                        return Err(Diag::error(
                            span,
                            "function parameters for pattern functions are not allowed",
                        )
                        .with_label("a pattern function always has the parameters x, y, z"));
                    }
                    let (pattern, placement) =
                        super::scene::pattern::pattern_function_block(self, b, item.span)?;
                    match crate::lower::probe::pattern_function(
                        &pattern,
                        &placement,
                        item.span,
                        &self.scene.desc.global,
                    ) {
                        Ok(p) => FnExpr::Pattern(Arc::new(p)),
                        // Kept as a function that reports "unsupported" when it is used.
                        Err(_) => return Ok(self.unsupported_function(params, span)),
                    }
                }
                _ => FnExpr::Builtin(UNSUPPORTED, vec![]),
            },
            [] => return Err(Diag::error(span, "empty function body")),
            _ => FnExpr::Builtin(UNSUPPORTED, vec![]),
        };
        let func = Arc::new(FunctionRef { body });
        Ok(Value::Function(Arc::new(FunctionValue {
            params,
            func,
            vector,
            span,
        })))
    }

    /// A function whose body cannot be evaluated (calls report "unsupported").
    fn unsupported_function(&self, params: Vec<Name>, span: Span) -> Value<'a> {
        Value::Function(Arc::new(FunctionValue {
            params,
            func: Arc::new(FunctionRef {
                body: FnExpr::Builtin(UNSUPPORTED, vec![]),
            }),
            vector: None,
            span,
        }))
    }

    fn compile_fn(&mut self, e: &'a Expr, params: &[Name]) -> Result<FnExpr, Diag> {
        if !mentions(e, params) && !has_internal(e) {
            let v = self.eval_expr(e)?;
            return match v {
                Value::Float(f) => Ok(FnExpr::Const(f)),
                other => Err(Diag::error(
                    e.span,
                    format!(
                        "float expected in a function but {} found",
                        other.type_name()
                    ),
                )),
            };
        }
        Ok(match &e.kind {
            ExprKind::Ident(name) => match params.iter().position(|p| p == name) {
                Some(i) => FnExpr::Param(i),
                None => unreachable_const(e)?,
            },
            ExprKind::Unary(UnOp::Not, _) => {
                return Err(Diag::error(e.span, "`!` is not available inside functions")
                    .with_help("POV-Ray's function syntax has no `!`; compare with 0 instead"));
            }
            ExprKind::Unary(op, inner) => {
                FnExpr::Unary(*op, Box::new(self.compile_fn(inner, params)?))
            }
            ExprKind::Binary(op, l, r) => FnExpr::Binary(
                *op,
                Box::new(self.compile_fn(l, params)?),
                Box::new(self.compile_fn(r, params)?),
            ),
            ExprKind::Ternary(..) => {
                return Err(
                    Diag::error(e.span, "`? :` is not available inside functions")
                        .with_help("use select(condition, a, b) instead"),
                );
            }
            ExprKind::Call {
                callee,
                callee_span,
                args,
            } => {
                let compiled = self.compile_args(args, params)?;
                if &**callee == INTERNAL {
                    FnExpr::Builtin(INTERNAL, compiled)
                } else if let Some((name, arity)) =
                    FLOAT_FUNCTIONS.iter().find(|(n, _)| *n == &**callee)
                {
                    if let Some(n) = arity
                        && *n != compiled.len()
                    {
                        return Err(Diag::error(
                            e.span,
                            format!(
                                "{name}() takes {n} argument{}",
                                if *n == 1 { "" } else { "s" }
                            ),
                        ));
                    }
                    FnExpr::Builtin(name, compiled)
                } else {
                    match self.lookup(callee) {
                        Some(Value::Function(f)) => {
                            if f.params.len() != compiled.len() && !is_internal(&f.func.body) {
                                return Err(Diag::error(
                                    e.span,
                                    format!(
                                        "function `{callee}` takes {} argument{}, but {} {} given",
                                        f.params.len(),
                                        if f.params.len() == 1 { "" } else { "s" },
                                        compiled.len(),
                                        if compiled.len() == 1 { "was" } else { "were" }
                                    ),
                                )
                                .with_note(f.span, "function defined here"));
                            }
                            FnExpr::Call(self.bind_internal(&f.func), compiled)
                        }
                        Some(other) => {
                            return Err(Diag::error(
                                *callee_span,
                                format!(
                                    "a {} cannot be called inside a function",
                                    other.type_name()
                                ),
                            ));
                        }
                        None => return Err(self.undeclared(callee, *callee_span)),
                    }
                }
            }
            // `P(x, y, z).red` of a pigment function, `T(x, y, z).x` of a transform function.
            ExprKind::Member(base, member) => {
                let ExprKind::Call {
                    callee,
                    callee_span,
                    args,
                } = &base.kind
                else {
                    return Err(Diag::error(
                        e.span,
                        "only the result of a vector or pigment function call has members here",
                    ));
                };
                let vector = match self.lookup(callee) {
                    // `S(x).y` of a declared spline: POV-Ray's spline functions take one argument.
                    Some(Value::Spline(sp)) => {
                        let n = args.iter().filter(|a| !a.items.is_empty()).count();
                        if n != 1 {
                            return Err(Diag::error(
                                e.span,
                                format!("a spline takes one argument, but {n} were given"),
                            ));
                        }
                        Some(VectorFunction::Spline((**sp).clone()))
                    }
                    Some(Value::Function(f)) => match &f.vector {
                        Some(v) => Some(v.clone()),
                        // A function the evaluator cannot run (e.g. an unsupported pigment).
                        None if f.func.body == FnExpr::Builtin(UNSUPPORTED, vec![]) => None,
                        None => {
                            return Err(Diag::error(
                                e.span,
                                format!("`{callee}` is a float function: it has no `.{member}`"),
                            )
                            .with_label("members are for vector and pigment functions"));
                        }
                    },
                    Some(other) => {
                        return Err(Diag::error(
                            *callee_span,
                            format!("a {} cannot be called inside a function", other.type_name()),
                        ));
                    }
                    None => return Err(self.undeclared(callee, *callee_span)),
                };
                let Some(vector) = vector else {
                    return Ok(FnExpr::Builtin(UNSUPPORTED, vec![]));
                };
                let Some(weights) = member_weights(member) else {
                    return Err(Diag::error(e.span, format!("unknown member `.{member}`"))
                        .with_label(
                            "use .x .y .z .u .v .t, .red .green .blue .filter .transmit or .gray",
                        ));
                };
                let compiled = self.compile_args(args, params)?;
                FnExpr::VectorMember(Arc::new(vector), weights, compiled)
            }
            // `#if (C) x #else y #end` inside a body: the condition is decided now.
            ExprKind::Directive(item) => match &item.kind {
                ItemKind::Directive(crate::syntax::ast::Directive::If {
                    branches,
                    otherwise,
                }) => {
                    let mut chosen = otherwise.as_deref();
                    for (cond, body) in branches {
                        if super::expr::truth(self.expect_float(cond)?) {
                            chosen = Some(body);
                            break;
                        }
                    }
                    match chosen {
                        Some(
                            [
                                Item {
                                    kind: ItemKind::Expr(inner),
                                    ..
                                },
                            ],
                        ) => self.compile_fn(inner, params)?,
                        _ => {
                            return Err(Diag::error(
                                e.span,
                                "the branch taken must be one float expression inside a function",
                            ));
                        }
                    }
                }
                _ => {
                    return Err(Diag::error(
                        e.span,
                        "only `#if` can stand in an expression inside a function",
                    ));
                }
            },
            _ => {
                return Err(Diag::error(
                    e.span,
                    "this expression is not allowed inside a function",
                )
                .with_help("function bodies are float expressions over their parameters"));
            }
        })
    }
}

impl<'a> Interp<'a> {
    /// A function to call: functions.inc's noise internals (`f_noise3d`, `f_noise_generator`)
    /// get the scene's current noise generator bound as a second constant, since evaluation has
    /// no scene at hand; every other function is itself.
    pub fn bind_internal(&self, f: &Arc<FunctionRef>) -> Arc<FunctionRef> {
        match &f.body {
            FnExpr::Builtin(name, a) if *name == INTERNAL => match a.as_slice() {
                [FnExpr::Const(n)] if *n == 76.0 || *n == 78.0 => Arc::new(FunctionRef {
                    body: FnExpr::Builtin(
                        INTERNAL,
                        vec![
                            FnExpr::Const(*n),
                            FnExpr::Const(f64::from(self.scene.desc.global.noise_generator)),
                        ],
                    ),
                }),
                _ => f.clone(),
            },
            _ => f.clone(),
        }
    }

    /// The arguments of a call inside a function body, compiled (`F()` has none).
    fn compile_args(
        &mut self,
        args: &'a [crate::syntax::ast::Arg],
        params: &[Name],
    ) -> Result<Vec<FnExpr>, Diag> {
        let args = if args.len() == 1 && args[0].items.is_empty() {
            &args[..0]
        } else {
            args
        };
        let mut compiled = Vec::with_capacity(args.len());
        for a in args {
            match a.items.as_slice() {
                [
                    Item {
                        kind: ItemKind::Expr(ae),
                        ..
                    },
                ] => compiled.push(self.compile_fn(ae, params)?),
                _ => {
                    return Err(Diag::error(
                        a.span,
                        "function arguments must be float expressions",
                    ));
                }
            }
        }
        Ok(compiled)
    }
}

/// POV-Ray's members of a vector or colour function result inside a function (`compile_member`):
/// weights over `<x, y, z, filter, transmit>`; `.t` is the fourth component, `.gray` POV-Ray's
/// luminance.
fn member_weights(member: &str) -> Option<[f64; 5]> {
    Some(match member {
        "x" | "u" | "red" => [1.0, 0.0, 0.0, 0.0, 0.0],
        "y" | "v" | "green" => [0.0, 1.0, 0.0, 0.0, 0.0],
        "z" | "blue" => [0.0, 0.0, 1.0, 0.0, 0.0],
        "t" | "filter" => [0.0, 0.0, 0.0, 1.0, 0.0],
        "transmit" => [0.0, 0.0, 0.0, 0.0, 1.0],
        "gray" | "grey" => [0.297, 0.589, 0.114, 0.0, 0.0],
        _ => return None,
    })
}

fn unreachable_const(e: &Expr) -> Result<FnExpr, Diag> {
    Err(Diag::error(
        e.span,
        "internal error: constant identifier not folded",
    ))
}

/// Whether an expression mentions one of the parameters.
fn mentions(e: &Expr, params: &[Name]) -> bool {
    match &e.kind {
        ExprKind::Ident(n) => params.contains(n),
        ExprKind::Number(_) | ExprKind::String(_) | ExprKind::Block(_) => false,
        // Decided when the function is compiled; its branches may use the parameters.
        ExprKind::Directive(_) => true,
        ExprKind::Vector(v) => v.iter().any(|c| mentions(c, params)),
        ExprKind::Unary(_, a) | ExprKind::Color(_, a) | ExprKind::Member(a, _) => {
            mentions(a, params)
        }
        ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => {
            mentions(a, params) || mentions(b, params)
        }
        ExprKind::Ternary(a, b, c) => {
            mentions(a, params) || mentions(b, params) || mentions(c, params)
        }
        ExprKind::Call { args, .. } => args.iter().any(|a| {
            a.items
                .iter()
                .any(|i| matches!(&i.kind, ItemKind::Expr(x) if mentions(x, params)))
        }),
    }
}

/// Whether an expression calls `internal(...)` (which only exists inside functions).
fn has_internal(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Call { callee, args, .. } => {
            &**callee == INTERNAL
                || args.iter().any(|a| {
                    a.items
                        .iter()
                        .any(|i| matches!(&i.kind, ItemKind::Expr(x) if has_internal(x)))
                })
        }
        ExprKind::Unary(_, a) => has_internal(a),
        ExprKind::Binary(_, a, b) => has_internal(a) || has_internal(b),
        ExprKind::Ternary(a, b, c) => has_internal(a) || has_internal(b) || has_internal(c),
        _ => false,
    }
}

/// Evaluates a compiled function body for the given arguments.
pub fn call(body: &FnExpr, args: &[f64]) -> Result<f64, String> {
    Ok(match body {
        FnExpr::Const(c) => *c,
        FnExpr::Param(i) => args.get(*i).copied().unwrap_or(0.0),
        FnExpr::Unary(op, a) => {
            let a = call(a, args)?;
            match op {
                UnOp::Neg => -a,
                UnOp::Plus => a,
                UnOp::Not => f(a.abs() <= EPSILON),
            }
        }
        FnExpr::Binary(op, a, b) => {
            let (x, y) = (call(a, args)?, call(b, args)?);
            match op {
                BinOp::Add => x + y,
                BinOp::Sub => x - y,
                BinOp::Mul => x * y,
                BinOp::Div => x / y,
                BinOp::Lt => f(x < y),
                BinOp::Le => f(x <= y),
                BinOp::Eq => f(x == y),
                BinOp::Ne => f(x != y),
                BinOp::Ge => f(x >= y),
                BinOp::Gt => f(x > y),
                BinOp::And => f(x != 0.0 && y != 0.0),
                BinOp::Or => f(x != 0.0 || y != 0.0),
            }
        }
        FnExpr::Ternary(c, a, b) => {
            if call(c, args)? != 0.0 {
                call(a, args)?
            } else {
                call(b, args)?
            }
        }
        FnExpr::Builtin(name, a) => {
            if *name == INTERNAL {
                let constant = |i: usize| match a.get(i) {
                    Some(FnExpr::Const(c)) => Some(*c),
                    _ => None,
                };
                let n = constant(0);
                let arg = |i: usize| args.get(i).copied().unwrap_or(0.0);
                return match n {
                    // f_r: the distance from the origin.
                    Some(57.0) => Ok((arg(0) * arg(0) + arg(1) * arg(1) + arg(2) * arg(2)).sqrt()),
                    // f_sphere(x, y, z, radius): POV-Ray's `sqrt(x²+y²+z²) - radius`.
                    Some(61.0) => {
                        Ok((arg(0) * arg(0) + arg(1) * arg(1) + arg(2) * arg(2)).sqrt() - arg(3))
                    }
                    // f_noise3d and f_noise_generator, with the noise generator bound at the call
                    // (POV-Ray's default 2 if it was not).
                    Some(n @ (76.0 | 78.0)) => {
                        let generator = constant(1).unwrap_or(2.0) as u32;
                        crate::pattern::noise::internal_noise_function(n as u32, args, generator)
                            .ok_or_else(|| {
                                format!(
                                    "this noise function takes {} arguments",
                                    if n == 76.0 { 3 } else { 4 }
                                )
                            })
                    }
                    _ => Err(format!(
                        "unsupported: functions.inc internal function {}",
                        n.map(|n| n.to_string()).unwrap_or_default()
                    )),
                };
            }
            if *name == UNSUPPORTED {
                return Err(
                    "unsupported: a function whose body whitted cannot evaluate yet (a pattern, pigment or \
                     function kind it does not support)"
                        .into(),
                );
            }
            let vals = a
                .iter()
                .map(|e| call(e, args))
                .collect::<Result<Vec<_>, _>>()?;
            apply_float(name, &vals)?
        }
        FnExpr::Call(fr, a) => {
            let vals = a
                .iter()
                .map(|e| call(e, args))
                .collect::<Result<Vec<_>, _>>()?;
            call(&fr.body, &vals)?
        }
        FnExpr::VectorMember(v, weights, a) => {
            let mut p = [0.0; 3];
            for (slot, e) in p.iter_mut().zip(a) {
                *slot = call(e, args)?;
            }
            let p = glam::DVec3::from_array(p);
            let value = match &**v {
                VectorFunction::Transform(t) => {
                    let q = t.point(p);
                    [q.x, q.y, q.z, 0.0, 0.0]
                }
                VectorFunction::Pigment(pig) => {
                    let c = pig.eval(p);
                    [c.r, c.g, c.b, c.f, c.t]
                }
                VectorFunction::Spline(sp) => super::spline::eval(sp, p.x).c,
            };
            weights.iter().zip(value).map(|(w, v)| w * v).sum()
        }
        FnExpr::Pattern(pattern) => {
            let p = |i: usize| args.get(i).copied().unwrap_or(0.0);
            pattern.value(glam::DVec3::new(p(0), p(1), p(2)))
        }
    })
}

/// `body` with the noise generator bound to its `f_noise3d`/`f_noise_generator` calls replaced by
/// `generator`, or `None` when it has none: the renderer evaluates function patterns under the
/// scene's final `global_settings`, as POV-Ray does, while the interpreter bound the value current
/// when each function was compiled.
pub fn rebind_noise_generator(body: &FnExpr, generator: u32) -> Option<FnExpr> {
    let many = |v: &[FnExpr]| -> Option<Vec<FnExpr>> {
        let new: Vec<Option<FnExpr>> = v
            .iter()
            .map(|e| rebind_noise_generator(e, generator))
            .collect();
        new.iter().any(Option::is_some).then(|| {
            new.into_iter()
                .zip(v)
                .map(|(n, old)| n.unwrap_or_else(|| old.clone()))
                .collect()
        })
    };
    let one = |e: &FnExpr| rebind_noise_generator(e, generator);
    let boxed = |n: Option<FnExpr>, old: &FnExpr| Box::new(n.unwrap_or_else(|| old.clone()));
    match body {
        FnExpr::Builtin(name, a) if *name == INTERNAL => match a.as_slice() {
            [FnExpr::Const(n), FnExpr::Const(g)] if *g != f64::from(generator) => {
                Some(FnExpr::Builtin(
                    INTERNAL,
                    vec![FnExpr::Const(*n), FnExpr::Const(f64::from(generator))],
                ))
            }
            _ => None,
        },
        FnExpr::Builtin(name, a) => many(a).map(|a| FnExpr::Builtin(name, a)),
        FnExpr::Unary(op, a) => one(a).map(|a| FnExpr::Unary(*op, Box::new(a))),
        FnExpr::Binary(op, a, b) => {
            let (na, nb) = (one(a), one(b));
            (na.is_some() || nb.is_some()).then(|| FnExpr::Binary(*op, boxed(na, a), boxed(nb, b)))
        }
        FnExpr::Ternary(c, a, b) => {
            let (nc, na, nb) = (one(c), one(a), one(b));
            (nc.is_some() || na.is_some() || nb.is_some())
                .then(|| FnExpr::Ternary(boxed(nc, c), boxed(na, a), boxed(nb, b)))
        }
        FnExpr::Call(f, a) => {
            let (nf, na) = (one(&f.body), many(a));
            (nf.is_some() || na.is_some()).then(|| {
                let f = nf.map_or_else(|| f.clone(), |body| Arc::new(FunctionRef { body }));
                FnExpr::Call(f, na.unwrap_or_else(|| a.clone()))
            })
        }
        FnExpr::VectorMember(v, w, a) => many(a).map(|a| FnExpr::VectorMember(v.clone(), *w, a)),
        FnExpr::Const(_) | FnExpr::Param(_) | FnExpr::Pattern(_) => None,
    }
}

fn f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// Whether a function is one of functions.inc's `internal(n)` functions (their parameter count is
/// their own, not the `x, y, z` of `function { ... }`).
pub fn is_internal(body: &FnExpr) -> bool {
    matches!(body, FnExpr::Builtin(name, _) if *name == INTERNAL)
}
