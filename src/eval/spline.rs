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

/// Index of the first point whose parameter is not below `t` (POV-Ray's `findt`): 0 at or before the
/// first point, `len` at or after the last.
fn findt(p: &[(f64, Vector)], t: f64) -> usize {
    if p.is_empty() || t <= p[0].0 {
        return 0;
    }
    if t >= p[p.len() - 1].0 {
        return p.len();
    }
    p.iter().position(|(pt, _)| *pt >= t).unwrap_or(p.len())
}

fn linear(p: &[(f64, Vector)], i: usize, k: usize, t: f64) -> f64 {
    let (p1, p2) = (p[i].0, p[i + 1].0);
    let (v1, v2) = (p[i].1.c[k], p[i + 1].1.c[k]);
    (t - p1) * (v2 - v1) / (p2 - p1) + v1
}

fn quadratic(p: &[(f64, Vector)], i: usize, k: usize, t: f64) -> f64 {
    let (p1, p2, p3) = (p[i - 1].0, p[i].0, p[i + 1].0);
    let (v1, v2, v3) = (p[i - 1].1.c[k], p[i].1.c[k], p[i + 1].1.c[k]);
    let n = (p2 - p1) * (p3 - p1) * (p3 - p2);
    let a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
    let b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3
        - p2 * p2 * v3)
        / n;
    let c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2
        - p1 * p3 * p3 * v2
        - p1 * p1 * p2 * v3
        + p1 * p2 * p2 * v3)
        / n;
    (a * t + b) * t + c
}

fn catmull_rom(p: &[(f64, Vector)], i: usize, k: usize, t: f64) -> f64 {
    let dt = p[i + 1].0 - p[i].0;
    let u = (t - p[i].0) / dt;
    let v = |j: usize| p[j].1.c[k];
    let par = |j: usize| p[j].0;
    let dp0 = ((v(i) - v(i - 1)) / (par(i) - par(i - 1))
        + (v(i + 1) - v(i)) / (par(i + 1) - par(i)))
        / 2.0
        * dt;
    let dp1 = ((v(i + 2) - v(i + 1)) / (par(i + 2) - par(i + 1))
        + (v(i + 1) - v(i)) / (par(i + 1) - par(i)))
        / 2.0
        * dt;
    v(i) * (2.0 * u * u * u - 3.0 * u * u + 1.0)
        + v(i + 1) * (3.0 * u * u - 2.0 * u * u * u)
        + dp0 * (u * u * u - 2.0 * u * u + u)
        + dp1 * (u * u * u - u * u)
}

/// Second-derivative coefficients of a natural cubic spline, per point and component.
#[allow(clippy::needless_range_loop)] // the index arithmetic follows the tridiagonal solve
fn natural_coeffs(p: &[(f64, Vector)]) -> Vec<[f64; 5]> {
    let n = p.len();
    let mut coeff = vec![[0.0; 5]; n];
    if n < 3 {
        return coeff;
    }
    let mut h = vec![0.0; n];
    let mut b = vec![0.0; n];
    let mut u = vec![0.0; n];
    let mut v = vec![0.0; n];
    for k in 0..5 {
        for i in 0..=n - 2 {
            h[i] = p[i + 1].0 - p[i].0;
            b[i] = (p[i + 1].1.c[k] - p[i].1.c[k]) / h[i];
        }
        u[1] = 2.0 * (h[0] + h[1]);
        v[1] = 6.0 * (b[1] - b[0]);
        for i in 2..=n - 2 {
            u[i] = 2.0 * (h[i] + h[i - 1]) - (h[i - 1] * h[i - 1]) / u[i - 1];
            v[i] = 6.0 * (b[i] - b[i - 1]) - (h[i - 1] * v[i - 1]) / u[i - 1];
        }
        coeff[n - 1][k] = 0.0;
        for i in (1..=n - 2).rev() {
            coeff[i][k] = (v[i] - h[i] * coeff[i + 1][k]) / u[i];
        }
        coeff[0][k] = 0.0;
    }
    coeff
}

fn natural(p: &[(f64, Vector)], coeff: &[[f64; 5]], i: usize, k: usize, t: f64) -> f64 {
    let h = p[i + 1].0 - p[i].0;
    let d = t - p[i].0;
    let mut tmp = coeff[i][k] / 2.0 + (d * (coeff[i + 1][k] - coeff[i][k])) / (6.0 * h);
    tmp = -(h / 6.0) * (coeff[i + 1][k] + 2.0 * coeff[i][k])
        + (p[i + 1].1.c[k] - p[i].1.c[k]) / h
        + d * tmp;
    p[i].1.c[k] + d * tmp
}

/// The spline's value at `t`, with POV-Ray's rules outside the range and for too few points.
pub fn eval(s: &SplineValue, t: f64) -> Vector {
    let p = &s.points;
    let len = p.iter().map(|(_, v)| v.len).max().unwrap_or(3).max(2);
    let last = p.len() - 1;
    if last == 0 {
        return p[0].1.resized(len);
    }
    let i = findt(p, t);
    let coeff = if s.kind == SplineKind::Natural {
        natural_coeffs(p)
    } else {
        Vec::new()
    };
    let mut c = [0.0; 5];
    for (k, out) in c.iter_mut().enumerate() {
        *out = match s.kind {
            SplineKind::Linear | SplineKind::Quadratic | SplineKind::Natural if i == 0 => {
                p[0].1.c[k]
            }
            SplineKind::Linear | SplineKind::Quadratic | SplineKind::Natural if i > last => {
                p[last].1.c[k]
            }
            SplineKind::Linear => linear(p, i - 1, k, t),
            SplineKind::Quadratic if last == 1 => linear(p, i - 1, k, t),
            SplineKind::Quadratic if i > 1 => quadratic(p, i - 1, k, t),
            SplineKind::Quadratic => quadratic(p, i, k, t),
            SplineKind::Natural => natural(p, &coeff, i - 1, k, t),
            SplineKind::Cubic if last == 1 => (p[0].1.c[k] + p[1].1.c[k]) / 2.0,
            SplineKind::Cubic if i < 2 => p[1].1.c[k],
            SplineKind::Cubic if i >= last => p[last - 1].1.c[k],
            SplineKind::Cubic => catmull_rom(p, i - 1, k, t),
        };
    }
    Vector { len, c }.resized(len)
}
