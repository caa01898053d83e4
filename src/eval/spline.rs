//! `spline { ... }` blocks and their evaluation.

use std::rc::Rc;

use super::interp::{Cursor, Diag, Interp};
use super::value::{SplineKind, SplineValue, Value, Vector};
use crate::diagnostics::Span;
use crate::syntax::ast::{Block, ItemKind};

impl<'a> Interp<'a> {
    /// `spline { [kind] t1, V1  t2, V2 ... }`, also `spline { S ... }` copying a declared spline.
    pub fn spline_block(&mut self, block: &'a Block, span: Span) -> Result<Value<'a>, Diag> {
        let mut kind = SplineKind::Linear;
        let mut points: Vec<(f64, Vector)> = Vec::new();
        let mut cur = Cursor::of_block(block);
        let mut pending: Option<f64> = None;
        while let Some(item) = self.next_item(&mut cur)? {
            match &item.kind {
                ItemKind::Keyword(k) => {
                    kind = match *k {
                        "linear_spline" => SplineKind::Linear,
                        "quadratic_spline" => SplineKind::Quadratic,
                        "cubic_spline" => SplineKind::Cubic,
                        "natural_spline" => SplineKind::Natural,
                        other => {
                            return Err(Diag::error(
                                item.span,
                                format!("`{other}` is not allowed in a spline"),
                            ));
                        }
                    };
                }
                ItemKind::Expr(e) => {
                    let v = self.eval_expr(e)?;
                    match (pending.take(), v) {
                        (None, Value::Spline(s)) => {
                            kind = s.kind;
                            points.extend(s.points.iter().copied());
                        }
                        (None, Value::Float(t)) => pending = Some(t),
                        (None, other) => {
                            return Err(Diag::error(
                                item.span,
                                format!(
                                    "spline parameter (a float) expected but {} found",
                                    other.type_name()
                                ),
                            ));
                        }
                        (Some(t), Value::Float(f)) => {
                            points.push((t, Vector::new(&[f, f, f, f, f]).resized(5)))
                        }
                        (Some(t), Value::Vector(v)) => points.push((t, v)),
                        (Some(t), Value::Color(c)) => points.push((t, Vector::new(&c.to_array()))),
                        (Some(_), other) => {
                            return Err(Diag::error(
                                item.span,
                                format!(
                                    "spline point (a vector) expected but {} found",
                                    other.type_name()
                                ),
                            ));
                        }
                    }
                }
                _ => {
                    return Err(Diag::error(
                        item.span,
                        "spline points are `t, <vector>` pairs",
                    ));
                }
            }
        }
        if pending.is_some() {
            return Err(Diag::error(span, "the last spline parameter has no point"));
        }
        if kind != SplineKind::Linear {
            return Err(self.unsupported(span, "spline types other than linear_spline"));
        }
        // Points are kept sorted by parameter; a repeated parameter replaces the earlier point.
        let mut sorted: Vec<(f64, Vector)> = Vec::with_capacity(points.len());
        for (t, v) in points {
            match sorted.iter().position(|(s, _)| *s == t) {
                Some(i) => sorted[i].1 = v,
                None => sorted.push((t, v)),
            }
        }
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        if sorted.is_empty() {
            return Err(Diag::error(span, "a spline needs at least one point"));
        }
        Ok(Value::Spline(Rc::new(SplineValue {
            kind,
            points: sorted,
            span,
        })))
    }
}

/// The spline's value at `t` (clamped to the first and last points outside their range).
pub fn eval(s: &SplineValue, t: f64) -> Vector {
    let p = &s.points;
    let len = p.iter().map(|(_, v)| v.len).max().unwrap_or(3);
    if t <= p[0].0 {
        return p[0].1.resized(len);
    }
    let last = p.len() - 1;
    if t >= p[last].0 {
        return p[last].1.resized(len);
    }
    let i = p.iter().position(|(pt, _)| *pt > t).unwrap_or(last).max(1);
    let (t0, a) = p[i - 1];
    let (t1, b) = p[i];
    let w = (t - t0) / (t1 - t0);
    let mut c = [0.0; 5];
    for (k, v) in c.iter_mut().enumerate() {
        *v = a.c[k] + (b.c[k] - a.c[k]) * w;
    }
    Vector { len, c }
}
