//! Built-in identifiers (`pi`, `clock`, `x`, ...) and functions (`sin`, `str`, `vrotate`, `rand`, ...),
//! and the dispatch of calls to macros, user functions and splines.

use std::rc::Rc;

use glam::DVec3;

use super::interp::{Diag, Interp};
use super::value::{Value, Vector};
use crate::desc::Transform;
use crate::diagnostics::Span;
use crate::syntax::ast::{Arg, Expr, ExprKind, Item, ItemKind};

/// Names of the built-in constants, which cannot be passed by reference or redeclared.
const BUILTIN_IDENTS: &[&str] = &[
    "pi",
    "tau",
    "true",
    "yes",
    "on",
    "false",
    "no",
    "off",
    "clock",
    "clock_delta",
    "clock_on",
    "frame_number",
    "initial_frame",
    "final_frame",
    "initial_clock",
    "final_clock",
    "image_width",
    "image_height",
    "version",
    "now",
    "x",
    "y",
    "z",
    "t",
    "u",
    "v",
];

/// Whether `name` is a built-in constant.
pub fn is_builtin_ident(name: &str) -> bool {
    BUILTIN_IDENTS.contains(&name)
}

/// The built-in float functions that user functions (`function { ... }`) may call, with their arity
/// (`None` for variadic). Also the names the function compiler keeps as `&'static str`.
pub const FLOAT_FUNCTIONS: &[(&str, Option<usize>)] = &[
    ("abs", Some(1)),
    ("acos", Some(1)),
    ("acosh", Some(1)),
    ("asin", Some(1)),
    ("asinh", Some(1)),
    ("atan", Some(1)),
    ("atan2", Some(2)),
    ("atanh", Some(1)),
    ("ceil", Some(1)),
    ("cos", Some(1)),
    ("cosh", Some(1)),
    ("degrees", Some(1)),
    ("div", Some(2)),
    ("exp", Some(1)),
    ("floor", Some(1)),
    ("int", Some(1)),
    ("ln", Some(1)),
    ("log", Some(1)),
    ("max", None),
    ("min", None),
    ("mod", Some(2)),
    ("pow", Some(2)),
    ("radians", Some(1)),
    ("select", None),
    ("sin", Some(1)),
    ("sinh", Some(1)),
    ("sqrt", Some(1)),
    ("tan", Some(1)),
    ("tanh", Some(1)),
    ("bitwise_and", None),
    ("bitwise_or", None),
    ("bitwise_xor", None),
];

/// The arity of a built-in float function (`Some(None)` for variadic ones), `None` if `name` is not
/// one. A table lookup: calls like `rand(R)` in a loop body ask this for every call.
pub fn float_function_arity(name: &str) -> Option<Option<usize>> {
    static TABLE: std::sync::OnceLock<crate::hash::FxHashMap<&'static str, Option<usize>>> =
        std::sync::OnceLock::new();
    TABLE
        .get_or_init(|| FLOAT_FUNCTIONS.iter().copied().collect())
        .get(name)
        .copied()
}

/// C's `(int)` conversion as POV-Ray uses it (truncation toward zero, saturating instead of UB).
pub fn c_int(v: f64) -> f64 {
    if v.is_nan() { 0.0 } else { (v as i32) as f64 }
}

/// A float function applied to numbers, shared by SDL calls and user functions. Errors are messages.
pub fn apply_float(name: &str, a: &[f64]) -> Result<f64, String> {
    let arg = |i: usize| a.get(i).copied().unwrap_or(0.0);
    let x = arg(0);
    Ok(match name {
        "abs" => x.abs(),
        "acos" => x.clamp(-1.0, 1.0).acos(),
        "asin" => x.clamp(-1.0, 1.0).asin(),
        "acosh" => x.acosh(),
        "asinh" => x.asinh(),
        "atanh" => x.atanh(),
        "atan" => x.atan(),
        "atan2" => {
            let y = arg(1);
            if x.abs() > 1e-10 || y.abs() > 1e-10 {
                x.atan2(y)
            } else {
                return Err("domain error in atan2(0, 0)".into());
            }
        }
        "ceil" => x.ceil(),
        "cos" => x.cos(),
        "cosh" => x.cosh(),
        "degrees" => x / (std::f64::consts::PI / 180.0),
        "radians" => x * (std::f64::consts::PI / 180.0),
        "div" => c_int(x / arg(1)),
        "exp" => x.exp(),
        "floor" => x.floor(),
        "int" => c_int(x),
        "ln" => {
            if x <= 0.0 {
                return Err(format!("ln of a non-positive number {x}"));
            }
            x.ln()
        }
        "log" => {
            if x <= 0.0 {
                return Err(format!("log of a non-positive number {x}"));
            }
            x.log10()
        }
        "max" => a.iter().copied().fold(x, |m, v| if v > m { v } else { m }),
        "min" => a.iter().copied().fold(x, |m, v| if v < m { v } else { m }),
        "mod" => x % arg(1),
        "pow" => {
            if x == 0.0 && arg(1) == 0.0 {
                return Err("domain error: pow(0, 0)".into());
            }
            x.powf(arg(1))
        }
        "select" => {
            if a.len() == 4 {
                if x < 0.0 {
                    a[1]
                } else if x == 0.0 {
                    a[2]
                } else {
                    a[3]
                }
            } else if x < 0.0 {
                arg(1)
            } else {
                arg(2)
            }
        }
        "sin" => x.sin(),
        "sinh" => x.sinh(),
        "sqrt" => {
            if x < 0.0 {
                return Err(format!("sqrt of a negative number {x}"));
            }
            x.sqrt()
        }
        "tan" => x.tan(),
        "tanh" => x.tanh(),
        "bitwise_and" | "bitwise_or" | "bitwise_xor" => {
            let mut acc = c_int(x) as i32;
            for v in &a[1..] {
                let v = c_int(*v) as i32;
                acc = match name {
                    "bitwise_and" => acc & v,
                    "bitwise_or" => acc | v,
                    _ => acc ^ v,
                };
            }
            acc as f64
        }
        other => return Err(format!("unknown function `{other}`")),
    })
}

impl<'a> Interp<'a> {
    /// The value of a built-in constant.
    pub fn builtin_ident(&self, name: &str) -> Option<Value<'a>> {
        let o = self.options;
        let f = |v: f64| Some(Value::Float(v));
        match name {
            "pi" => f(std::f64::consts::PI),
            "tau" => f(std::f64::consts::TAU),
            "true" | "yes" | "on" => f(1.0),
            "false" | "no" | "off" => f(0.0),
            "clock" => f(o.clock),
            "clock_delta" => f(o.clock_delta),
            "clock_on" => f(if o.clock_on { 1.0 } else { 0.0 }),
            "frame_number" => f(o.frame_number as f64),
            "initial_frame" => f(o.initial_frame as f64),
            "final_frame" => f(o.final_frame as f64),
            "initial_clock" => f(o.initial_clock),
            "final_clock" => f(o.final_clock),
            "image_width" => f(o.image_width as f64),
            "image_height" => f(o.image_height as f64),
            "version" => f(self.version),
            "now" => {
                // Days since 2000-01-01 00:00 UTC (946684800 s after the Unix epoch).
                let secs = std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map(|d| d.as_secs_f64())
                    .unwrap_or(0.0);
                f((secs - 946_684_800.0) / 86_400.0)
            }
            "x" => Some(Value::Vector(Vector::new(&[1.0, 0.0, 0.0]))),
            "y" => Some(Value::Vector(Vector::new(&[0.0, 1.0, 0.0]))),
            "z" => Some(Value::Vector(Vector::new(&[0.0, 0.0, 1.0]))),
            "t" => Some(Value::Vector(Vector::new(&[0.0, 0.0, 0.0, 1.0]))),
            "u" => Some(Value::Vector(Vector::new(&[1.0, 0.0]))),
            "v" => Some(Value::Vector(Vector::new(&[0.0, 1.0]))),
            _ => None,
        }
    }

    /// `name(args)`: a built-in function, a macro, a user function or a spline.
    pub fn call(
        &mut self,
        name: &crate::syntax::ast::Name,
        callee_span: Span,
        args: &'a [Arg],
        span: Span,
    ) -> Result<Value<'a>, Diag> {
        // `rand` by its interned number, before the general built-in dispatch: scenes call it in
        // loops (40,000 times for spheres_10k), and entering `builtin_call` cost more than the
        // generator.
        if name.id() == crate::syntax::ast::Name::RAND {
            return Ok(Value::Float(self.rand_call(args, span)?));
        }
        // Built-in function names are reserved words in POV-Ray, so they win over user symbols.
        if let Some(v) = self.builtin_call(name, args, span)? {
            return Ok(v);
        }
        let target = match self.lookup(name) {
            Some(Value::Macro(m)) => Callee::Macro(m),
            Some(Value::Function(f)) => Callee::Function(f.clone()),
            Some(Value::Spline(s)) => Callee::Spline(Rc::clone(s)),
            Some(other) => {
                return Err(Diag::error(
                    callee_span,
                    format!("`{name}` is a {}, it cannot be called", other.type_name()),
                ));
            }
            None => {
                return Err(self
                    .undeclared(name, callee_span)
                    .with_label("unknown function or macro"));
            }
        };
        match target {
            Callee::Macro(m) => self.call_macro_value(m, args, span),
            Callee::Function(f) => {
                let args = self.args_nonempty(args);
                if args.len() != f.params.len() && !super::function::is_internal(&f.func.body) {
                    return Err(Diag::error(
                        span,
                        format!(
                            "function `{name}` takes {} argument{}, but {} {} given",
                            f.params.len(),
                            if f.params.len() == 1 { "" } else { "s" },
                            args.len(),
                            if args.len() == 1 { "was" } else { "were" }
                        ),
                    )
                    .with_note(f.span, "function defined here"));
                }
                let mut vals = Vec::with_capacity(args.len());
                for a in args {
                    vals.push(self.arg_float(a)?);
                }
                if let Some(v) = &f.vector {
                    let p = DVec3::new(
                        vals.first().copied().unwrap_or(0.0),
                        vals.get(1).copied().unwrap_or(0.0),
                        vals.get(2).copied().unwrap_or(0.0),
                    );
                    return Ok(match v {
                        super::value::VectorFunction::Transform(t) => {
                            Value::Vector(Vector::v3(t.point(p)))
                        }
                        super::value::VectorFunction::Pigment(pig) => Value::Color(pig.eval(p)),
                        super::value::VectorFunction::Spline(sp) => {
                            Value::Vector(super::spline::eval(sp, p.x))
                        }
                    });
                }
                // Noise internals see the scene's noise generator as it is now (POV-Ray reads its
                // scene data at each call), wherever in the function they are.
                let bound = self.bind_internal(&f.func);
                let generator = self.scene.desc.global.noise_generator;
                let rebound = super::function::rebind_noise_generator(&bound.body, generator);
                super::function::call(rebound.as_ref().unwrap_or(&bound.body), &vals)
                    .map(Value::Float)
                    .map_err(|m| {
                        if m.starts_with("unsupported") {
                            Diag::error(span, m).with_label("in this function call")
                        } else {
                            Diag::error(span, format!("in function `{name}`: {m}"))
                        }
                    })
            }
            Callee::Spline(s) => {
                let args = self.args_nonempty(args);
                if args.is_empty() || args.len() > 2 {
                    return Err(Diag::error(span, "a spline call takes one argument: S(t)"));
                }
                let t = self.arg_float(&args[0])?;
                Ok(Value::Vector(super::spline::eval(&s, t)))
            }
        }
    }

    /// `f()` has one empty argument syntactically; it means no arguments.
    fn args_nonempty(&self, args: &'a [Arg]) -> &'a [Arg] {
        if args.len() == 1 && args[0].items.is_empty() {
            &[]
        } else {
            args
        }
    }

    /// The value of one call argument.
    pub fn arg_value(&mut self, arg: &'a Arg) -> Result<Value<'a>, Diag> {
        self.items_value(&arg.items, arg.span)
    }

    /// A float call argument.
    pub fn arg_float(&mut self, arg: &'a Arg) -> Result<f64, Diag> {
        // A lone number or float variable (`rand(R)`, `sin(A)`) is read without building and
        // dropping a value: spheres_10k's 40,000 `rand(R)` calls went through four calls each.
        if let [item] = arg.items.as_slice()
            && let ItemKind::Expr(e) = &item.kind
            && let Some(f) = self.direct_float(e)
        {
            return Ok(f);
        }
        let v = self.arg_value(arg)?;
        Self::to_float(&v, arg.span)
    }

    fn arg_vector3(&mut self, arg: &'a Arg) -> Result<DVec3, Diag> {
        let v = self.arg_value(arg)?;
        Self::to_vector3(&v, arg.span)
    }

    fn arg_string(&mut self, arg: &'a Arg) -> Result<std::sync::Arc<str>, Diag> {
        let v = self.arg_value(arg)?;
        Self::to_string_value(&v, arg.span)
    }

    /// The single expression of an argument, if it is one.
    fn arg_expr(arg: &'a Arg) -> Option<&'a Expr> {
        match arg.items.as_slice() {
            [
                Item {
                    kind: ItemKind::Expr(e),
                    ..
                },
            ] => Some(e),
            _ => None,
        }
    }

    /// A built-in function call, or `None` if `name` is not a built-in function.
    /// `rand(R)`: the next number of stream `R` (POV-Ray's generator).
    pub(super) fn rand_call(&mut self, args: &'a [Arg], span: Span) -> Result<f64, Diag> {
        let args = self.args_nonempty(args);
        if args.len() != 1 {
            return Err(Diag::error(
                span,
                format!(
                    "rand() takes 1 argument, but {} {} given",
                    args.len(),
                    if args.len() == 1 { "was" } else { "were" }
                ),
            ));
        }
        let i = c_int(self.arg_float(&args[0])?);
        if i < 0.0 || i as usize >= self.rand_streams.len() {
            return Err(Diag::error(args[0].span, "illegal random number generator")
                .with_label("not a stream made by seed()")
                .with_help("create a stream with `#declare R = seed(123);` and call rand(R)"));
        }
        let s = &mut self.rand_streams[i as usize];
        *s = s.wrapping_mul(1_812_433_253).wrapping_add(12_345);
        Ok(*s as f64 / 4_294_967_295.0)
    }

    fn builtin_call(
        &mut self,
        name: &str,
        args: &'a [Arg],
        span: Span,
    ) -> Result<Option<Value<'a>>, Diag> {
        let args = self.args_nonempty(args);
        let count = |n: usize| -> Result<(), Diag> {
            if args.len() != n {
                Err(Diag::error(
                    span,
                    format!(
                        "{name}() takes {n} argument{}, but {} {} given",
                        if n == 1 { "" } else { "s" },
                        args.len(),
                        if args.len() == 1 { "was" } else { "were" }
                    ),
                ))
            } else {
                Ok(())
            }
        };
        let fl = |v: f64| Ok(Some(Value::Float(v)));
        let vec3 = |v: DVec3| Ok(Some(Value::Vector(Vector::v3(v))));
        // (`rand` never comes here: `call` takes it first, by its interned number.)
        if let Some(arity) = float_function_arity(name) {
            match arity {
                Some(n) => count(n)?,
                None => {
                    let min = if name == "select" { 3 } else { 1 };
                    let max = if name == "select" { 4 } else { usize::MAX };
                    if args.len() < min || args.len() > max {
                        return Err(Diag::error(
                            span,
                            if name == "select" {
                                "select() takes 3 or 4 arguments".to_string()
                            } else {
                                format!("{name}() takes at least one argument")
                            },
                        ));
                    }
                }
            }
            let mut vals = Vec::with_capacity(args.len());
            for a in args {
                vals.push(self.arg_float(a)?);
            }
            if (name == "acos" || name == "asin") && vals[0].abs() > 1.0 {
                self.warn(
                    span,
                    format!("domain error in {name}: argument clamped to [-1, 1]"),
                );
            }
            return match apply_float(name, &vals) {
                Ok(v) => fl(v),
                Err(m) => Err(Diag::error(span, m)),
            };
        }
        match name {
            "vlength" => {
                count(1)?;
                fl(self.arg_vector3(&args[0])?.length())
            }
            "vnormalize" => {
                count(1)?;
                let v = self.arg_vector3(&args[0])?;
                if v == DVec3::ZERO {
                    self.warn(span, "normalizing a zero-length vector");
                    vec3(DVec3::ZERO)
                } else {
                    vec3(v / v.length())
                }
            }
            "vdot" => {
                count(2)?;
                let a = self.arg_vector3(&args[0])?;
                let b = self.arg_vector3(&args[1])?;
                fl(a.dot(b))
            }
            "vcross" => {
                count(2)?;
                let a = self.arg_vector3(&args[0])?;
                let b = self.arg_vector3(&args[1])?;
                vec3(a.cross(b))
            }
            "vrotate" => {
                count(2)?;
                let a = self.arg_vector3(&args[0])?;
                let r = self.arg_vector3(&args[1])?;
                vec3(Transform::rotate(r).point(a))
            }
            "vaxis_rotate" => {
                count(3)?;
                let a = self.arg_vector3(&args[0])?;
                let axis = self.arg_vector3(&args[1])?;
                let deg = self.arg_float(&args[2])?;
                vec3(Transform::axis_rotate(axis, deg).point(a))
            }
            "vturbulence" => {
                count(4)?;
                let lambda = self.arg_float(&args[0])?;
                let omega = self.arg_float(&args[1])?;
                let octaves = self.arg_float(&args[2])?;
                let p = self.arg_vector3(&args[3])?;
                vec3(crate::pattern::noise::vturbulence(
                    lambda, omega, octaves, p,
                ))
            }
            "trace" | "inside" | "min_extent" | "max_extent" => {
                self.geometry_call(name, args, span)
            }
            "seed" => {
                count(1)?;
                let s = c_int(self.arg_float(&args[0])?) as i32;
                self.rand_streams.push(s as u32);
                fl((self.rand_streams.len() - 1) as f64)
            }
            "defined" => {
                count(1)?;
                let target = self.lvalue_of(&args[0])?;
                let d = self.is_defined_ref(&target)?;
                fl(if d { 1.0 } else { 0.0 })
            }
            "dimensions" | "dimension_size" => {
                count(if name == "dimensions" { 1 } else { 2 })?;
                let v = self.arg_value(&args[0])?;
                let Value::Array(arr) = v else {
                    return Err(Diag::error(
                        args[0].span,
                        format!("array expected but {} found", v.type_name()),
                    ));
                };
                let dims = arr.borrow().dims.clone();
                if name == "dimensions" {
                    fl(dims.len() as f64)
                } else {
                    let k = c_int(self.arg_float(&args[1])?) as i64 - 1;
                    fl(if k < 0 || k as usize >= dims.len() {
                        0.0
                    } else {
                        dims[k as usize] as f64
                    })
                }
            }
            "file_exists" => {
                count(1)?;
                let s = self.arg_string(&args[0])?;
                fl(if self.find_file(&s, false).is_some() {
                    1.0
                } else {
                    0.0
                })
            }
            "strlen" => {
                count(1)?;
                fl(self.arg_string(&args[0])?.chars().count() as f64)
            }
            "strcmp" => {
                count(2)?;
                let a = self.arg_string(&args[0])?;
                let b = self.arg_string(&args[1])?;
                fl(match a.as_bytes().cmp(b.as_bytes()) {
                    std::cmp::Ordering::Less => -1.0,
                    std::cmp::Ordering::Equal => 0.0,
                    std::cmp::Ordering::Greater => 1.0,
                })
            }
            "asc" => {
                count(1)?;
                fl(self
                    .arg_string(&args[0])?
                    .chars()
                    .next()
                    .map(|c| c as u32 as f64)
                    .unwrap_or(0.0))
            }
            "val" => {
                count(1)?;
                fl(super::format::atof(&self.arg_string(&args[0])?))
            }
            "str" => {
                count(3)?;
                let v = self.arg_float(&args[0])?;
                let l = c_int(self.arg_float(&args[1])?) as i32;
                let p = c_int(self.arg_float(&args[2])?) as i32;
                Ok(Some(
                    self.checked_string(super::format::printf_f(v, l, p), span)?,
                ))
            }
            "vstr" => {
                count(5)?;
                let n = (c_int(self.arg_float(&args[0])?) as i32).clamp(2, 5) as usize;
                let v = self.arg_value(&args[1])?;
                let mut num = self.num(&v, args[1].span, "a vector")?;
                num.promote(5);
                let sep = self.arg_string(&args[2])?;
                let l = c_int(self.arg_float(&args[3])?) as i32;
                let p = c_int(self.arg_float(&args[4])?) as i32;
                let parts: Vec<String> = num.c[..n]
                    .iter()
                    .map(|c| super::format::printf_f(*c, l, p))
                    .collect();
                Ok(Some(self.checked_string(parts.join(&sep), span)?))
            }
            "concat" => {
                if args.is_empty() {
                    return Err(Diag::error(span, "concat() takes at least one string"));
                }
                let mut s = String::new();
                for a in args {
                    s.push_str(&self.arg_string(a)?);
                    if s.len() > super::interp::MAX_STRING_LEN {
                        return Err(Diag::error(span, "string too long"));
                    }
                }
                Ok(Some(self.checked_string(s, span)?))
            }
            "chr" => {
                count(1)?;
                let n = c_int(self.arg_float(&args[0])?) as i64;
                let c = u32::try_from(n)
                    .ok()
                    .and_then(char::from_u32)
                    .ok_or_else(|| {
                        Diag::error(args[0].span, format!("chr({n}) is not a character"))
                    })?;
                Ok(Some(Value::String(c.to_string().into())))
            }
            "substr" => {
                count(3)?;
                let s = self.arg_string(&args[0])?;
                let start = c_int(self.arg_float(&args[1])?) as i64;
                let len = c_int(self.arg_float(&args[2])?) as i64;
                let chars: Vec<char> = s.chars().collect();
                if start < 1 || len < 0 || (start - 1 + len) as usize > chars.len() {
                    return Err(Diag::error(
                        span,
                        format!("substr(\"{s}\", {start}, {len}) is out of range"),
                    )
                    .with_label(format!("the string has {} characters", chars.len())));
                }
                let sub: String = chars[(start - 1) as usize..(start - 1 + len) as usize]
                    .iter()
                    .collect();
                Ok(Some(Value::String(sub.into())))
            }
            "strupr" => {
                count(1)?;
                Ok(Some(Value::String(
                    self.arg_string(&args[0])?.to_uppercase().into(),
                )))
            }
            "strlwr" => {
                count(1)?;
                Ok(Some(Value::String(
                    self.arg_string(&args[0])?.to_lowercase().into(),
                )))
            }
            _ => Ok(None),
        }
    }

    /// The identifier (or array element) named by a `defined(...)` argument.
    fn lvalue_of(&mut self, arg: &'a Arg) -> Result<LValueRef<'a>, Diag> {
        let Some(e) = Self::arg_expr(arg) else {
            return Err(Diag::error(arg.span, "defined() takes an identifier"));
        };
        let mut indices = Vec::new();
        let mut base = e;
        while let ExprKind::Index(b, i) = &base.kind {
            indices.push(&**i);
            base = b;
        }
        indices.reverse();
        match &base.kind {
            ExprKind::Ident(name) => Ok(LValueRef {
                name: name.clone(),
                indices,
                span: e.span,
            }),
            _ => Err(Diag::error(arg.span, "defined() takes an identifier")),
        }
    }
}

enum Callee<'a> {
    Macro(&'a crate::syntax::ast::MacroDef),
    Function(std::sync::Arc<super::value::FunctionValue>),
    Spline(Rc<super::value::SplineValue>),
}

/// A borrowed view of an identifier with indices (from an expression rather than an `LValue`).
pub struct LValueRef<'a> {
    pub name: crate::syntax::ast::Name,
    pub indices: Vec<&'a Expr>,
    pub span: Span,
}

impl<'a> Interp<'a> {
    /// `defined()` on an expression view.
    fn is_defined_ref(&mut self, t: &LValueRef<'a>) -> Result<bool, Diag> {
        let Some(v) = self.lookup(&t.name) else {
            return Ok(false);
        };
        if t.indices.is_empty() {
            return Ok(true);
        }
        let Value::Array(arr) = v else {
            return Ok(false);
        };
        let arr = Rc::clone(arr);
        let mut idx = Vec::new();
        for i in &t.indices {
            idx.push((self.expect_float(i)? as i64, i.span));
        }
        let a = arr.borrow();
        Ok(match super::interp::array_index(&a, &idx, t.span) {
            Ok(flat) => a.elems[flat].is_some(),
            Err(_) => false,
        })
    }
}
