//! The built-in functions that ask an object's geometry: `trace`, `inside`, `min_extent`,
//! `max_extent`. The object is lowered alone by [`crate::lower::probe`]; lowered objects are kept in
//! a small cache because scenes call `trace` thousands of times on the same object.

use std::rc::Rc;

use glam::DVec3;

use super::interp::{Diag, Interp};
use super::value::{Value, Vector};
use crate::desc;
use crate::diagnostics::Span;
use crate::lower::probe::{self, Probe};
use crate::syntax::ast::{Arg, ExprKind, Item, ItemKind};

/// How many lowered objects the interpreter keeps.
const PROBE_CACHE: usize = 8;

/// Recently lowered objects, most recent last.
#[derive(Default)]
pub struct ProbeCache {
    entries: Vec<(desc::Object, Rc<Probe>)>,
}

impl<'a> Interp<'a> {
    /// `trace(Obj, Start, Dir [, Normal])`, `inside(Obj, Point)`, `min_extent(Obj)`,
    /// `max_extent(Obj)`; `None` when `name` is none of them.
    pub(crate) fn geometry_call(
        &mut self,
        name: &str,
        args: &'a [Arg],
        span: Span,
    ) -> Result<Option<Value<'a>>, Diag> {
        let arity = |lo: usize, hi: usize| -> Result<(), Diag> {
            if args.len() < lo || args.len() > hi {
                let want = if lo == hi {
                    format!("{lo}")
                } else {
                    format!("{lo} or {hi}")
                };
                Err(Diag::error(
                    span,
                    format!("{name}() takes {want} arguments, but {} given", args.len()),
                ))
            } else {
                Ok(())
            }
        };
        match name {
            "trace" => {
                arity(3, 4)?;
                let obj = self.object_arg(&args[0])?;
                let origin = self.arg_vector3_of(&args[1])?;
                let dir = self.arg_vector3_of(&args[2])?;
                let normal_target = match args.get(3) {
                    Some(a) => Some(self.vector_variable(a)?),
                    None => None,
                };
                let probe = self.probe(&obj, args[0].span)?;
                let hit = probe.trace(origin, dir);
                let (point, normal) =
                    hit.map_or((DVec3::ZERO, DVec3::ZERO), |h| (h.point, h.normal));
                if let Some(target) = normal_target {
                    self.assign(&target, Value::Vector(Vector::v3(normal)), false);
                }
                Ok(Some(Value::Vector(Vector::v3(point))))
            }
            "inside" => {
                arity(2, 2)?;
                let obj = self.object_arg(&args[0])?;
                if probe::is_patch(&obj) {
                    return Err(Diag::error(args[0].span, "solid object expected")
                        .with_label("a surface without an inside")
                        .with_help(
                            "inside() needs a solid: triangles, polygons and meshes without \
                             inside_vector have no inside",
                        ));
                }
                let p = self.arg_vector3_of(&args[1])?;
                let probe = self.probe(&obj, args[0].span)?;
                Ok(Some(Value::Float(if probe.inside(p) { 1.0 } else { 0.0 })))
            }
            "min_extent" | "max_extent" => {
                arity(1, 1)?;
                let obj = self.object_arg(&args[0])?;
                let (lo, hi) = probe::bounding_box(&obj).map_err(|u| {
                    self.unsupported(args[0].span, &format!("{name}() of {}", u.what))
                })?;
                let v = if name == "min_extent" { lo } else { hi };
                Ok(Some(Value::Vector(Vector::v3(v))))
            }
            _ => Ok(None),
        }
    }

    /// The object an argument names.
    fn object_arg(&mut self, arg: &'a Arg) -> Result<desc::Object, Diag> {
        match self.arg_value(arg)? {
            Value::Object(o) | Value::ObjectWithLights(o, _) => Ok(*o),
            other => Err(Diag::error(
                arg.span,
                format!("object identifier expected but {} found", other.type_name()),
            )
            .with_label("not an object")),
        }
    }

    fn arg_vector3_of(&mut self, arg: &'a Arg) -> Result<DVec3, Diag> {
        let v = self.arg_value(arg)?;
        Self::to_vector3(&v, arg.span)
    }

    /// The name of the declared vector variable that receives `trace()`'s normal.
    fn vector_variable(&mut self, arg: &'a Arg) -> Result<crate::syntax::ast::Name, Diag> {
        let name = match arg.items.as_slice() {
            [
                Item {
                    kind: ItemKind::Expr(e),
                    ..
                },
            ] => match &e.kind {
                ExprKind::Ident(n) => Some(n.clone()),
                _ => None,
            },
            _ => None,
        };
        let err = |what: String| {
            Diag::error(arg.span, what)
                .with_label("the normal is stored here")
                .with_help("declare it first, e.g. `#declare Norm = <0, 0, 0>;`")
        };
        let Some(name) = name else {
            return Err(err("trace() stores the normal in a vector variable".into()));
        };
        match self.lookup(&name) {
            Some(Value::Vector(v)) if v.len <= 3 => Ok(name),
            Some(other) => Err(err(format!(
                "trace() stores the normal in a vector variable, but `{name}` is a {}",
                other.type_name()
            ))),
            None => Err(err(format!("undeclared identifier `{name}`"))),
        }
    }

    /// The lowered object, from the cache when the same object was lowered recently.
    fn probe(&mut self, obj: &desc::Object, span: Span) -> Result<Rc<Probe>, Diag> {
        let cache = &mut self.probes.entries;
        if let Some(i) = cache.iter().position(|(o, _)| o == obj) {
            let entry = cache.remove(i);
            let p = Rc::clone(&entry.1);
            cache.push(entry);
            return Ok(p);
        }
        let p = Rc::new(Probe::new(obj).map_err(|u| {
            self.unsupported(span, &format!("geometry queries on {}", u.what))
                .with_note(u.span, "this shape")
        })?);
        let cache = &mut self.probes.entries;
        if cache.len() >= PROBE_CACHE {
            cache.remove(0);
        }
        cache.push((obj.clone(), Rc::clone(&p)));
        Ok(p)
    }
}
