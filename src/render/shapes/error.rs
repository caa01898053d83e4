//! Floating-point error bounds of hit points (pbrt-v4 §6.8) and the refinement of a hit onto the
//! surface, so that secondary rays can start at a conservative distance from the surface instead of
//! a fixed epsilon.

use glam::{DAffine3, DVec3};

use crate::render::ray::Ray;

/// Unit roundoff of f64: half the machine epsilon.
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON * 0.5;

/// `γ(n) = n·u / (1 − n·u)`: bounds the relative error of `n` chained floating-point operations.
pub const fn gamma(n: u32) -> f64 {
    let nu = n as f64 * UNIT_ROUNDOFF;
    nu / (1.0 - nu)
}

/// The largest absolute component.
pub fn max_abs(v: DVec3) -> f64 {
    v.abs().max_element()
}

/// Rounding bound of `ray.at(t)` itself (two operations per component).
pub fn at_error(ray: &Ray, t: f64) -> f64 {
    gamma(2) * (max_abs(ray.origin) + max_abs(ray.dir * t))
}

/// One safeguarded Newton step on `f(t) = 0`, with `f` returning the value and its derivative: the
/// step is taken only when it lowers `|f|`, so a grazing hit with a tiny derivative never jumps away.
pub fn refine(t: f64, f: impl Fn(f64) -> (f64, f64)) -> f64 {
    let (v, dv) = f(t);
    if v == 0.0 || dv == 0.0 || !v.is_finite() || !dv.is_finite() {
        return t;
    }
    let t1 = t - v / dv;
    if t1.is_finite() && f(t1).0.abs() < v.abs() {
        t1
    } else {
        t
    }
}

/// [`refine`] for a root that is kept only inside `(lo, hi)`: `None` when its refined value
/// cannot lie there, else exactly what [`refine`] returns. The refined value is `t` or the Newton
/// step `t1`, so when neither is inside, the second evaluation of `f` is not needed (most roots of
/// a closest-hit query lie behind the ray or beyond the nearest hit so far).
#[inline]
pub fn refine_within(t: f64, f: impl Fn(f64) -> (f64, f64), lo: f64, hi: f64) -> Option<f64> {
    let inside = |x: f64| x > lo && x < hi;
    let (v, dv) = f(t);
    if v == 0.0 || dv == 0.0 || !v.is_finite() || !dv.is_finite() {
        return Some(t);
    }
    let t1 = t - v / dv;
    if !inside(t) && !inside(t1) {
        return None;
    }
    Some(if t1.is_finite() && f(t1).0.abs() < v.abs() {
        t1
    } else {
        t
    })
}

/// A hit on the plane `normal·p = distance` (normal of any length): the refined `t` and the bound on
/// the distance of `ray.at(t)` from the plane. `magnitude` bounds the size of the numbers that define
/// the plane (a point on it, or `|distance|`).
pub fn planar(ray: &Ray, t: f64, normal: DVec3, distance: f64, magnitude: f64) -> (f64, f64) {
    let Some((n, d)) = plane_unit(normal, distance) else {
        return (t, at_error(ray, t) + gamma(4) * magnitude);
    };
    let t = planar_refine(ray, t, n, d);
    (t, planar_bound(ray, t, n, d, magnitude))
}

/// [`planar`]'s bound at its refined `t`, for the unit plane `n·p = d` ([`plane_unit`]).
#[inline(always)]
fn planar_bound(ray: &Ray, t: f64, n: DVec3, d: f64, magnitude: f64) -> f64 {
    let p = ray.at(t);
    let residual = (n.dot(p) - d).abs();
    // The residual is itself computed with rounding of the size of |p| and |d|.
    let eval = gamma(5) * (max_abs(p) * 3.0 + d.abs() + magnitude);
    residual + eval + at_error(ray, t)
}

/// [`planar_in_error`] for a probe that kept its unrefined `t` and refined `tr`
/// ([`planar_t`], whose unit plane is `unit`) and returned `t_final`: the same bound, without
/// refining again.
#[inline]
pub fn planar_in_error_refined(
    ray: &Ray,
    (t, tr, t_final): (f64, f64, f64),
    normal: DVec3,
    unit: Option<(DVec3, f64)>,
    magnitude: f64,
) -> f64 {
    let err = match unit {
        Some((n, d)) => planar_bound(ray, tr, n, d, magnitude),
        None => at_error(ray, t) + gamma(4) * magnitude,
    };
    if t_final == tr {
        err
    } else {
        err + (tr - t).abs() * normal_speed(ray, normal)
    }
}

/// The `t` of [`planar`] alone (for probes, which leave the error bound to the winning hit).
#[inline]
pub fn planar_t(ray: &Ray, t: f64, normal: DVec3, distance: f64) -> f64 {
    match plane_unit(normal, distance) {
        Some((n, d)) => planar_refine(ray, t, n, d),
        None => t,
    }
}

/// `normal / |normal|` and `distance / |normal|`, or `None` for a zero, infinite or NaN normal: the
/// unit normal and distance [`planar_t`] divides the plane by, also kept by planes probed often.
///
/// A normal whose squared length is exactly 1 (an axis, as in most planes: lowering normalises
/// every plane normal) is returned as it is: its length is exactly 1 and dividing by 1 changes no
/// bit, so the square root and the four divisions a plane probe paid per ray are skipped with the
/// same result.
#[inline(always)]
pub fn plane_unit(normal: DVec3, distance: f64) -> Option<(DVec3, f64)> {
    let l2 = normal.length_squared();
    if l2 == 1.0 {
        return Some((normal, distance));
    }
    // `normal.length()` is this square root.
    let len = l2.sqrt();
    if len.is_nan() || len <= 0.0 || len.is_infinite() {
        return None;
    }
    Some((normal / len, distance / len))
}

/// The Newton step of [`planar`] onto the plane `n·p = d` (`n` a unit vector).
#[inline]
pub(crate) fn planar_refine(ray: &Ray, t: f64, n: DVec3, d: f64) -> f64 {
    let nd = n.dot(ray.dir);
    refine(t, |t| (n.dot(ray.at(t)) - d, nd))
}

/// [`planar`] for a hit already accepted in `(tmin, tmax)`: the refined `t` only if it stays there
/// (a hit is never lost to a last-bit change).
pub fn planar_in(
    ray: &Ray,
    t: f64,
    (tmin, tmax): (f64, f64),
    normal: DVec3,
    distance: f64,
    magnitude: f64,
) -> (f64, f64) {
    let (tr, err) = planar(ray, t, normal, distance, magnitude);
    if tr > tmin && tr < tmax {
        (tr, err)
    } else {
        (t, err + (tr - t).abs() * normal_speed(ray, normal))
    }
}

/// The error bound of [`planar_in`]'s hit from the unrefined `t` and the `t_final` it returned
/// (for hits whose `t` was found first and whose bound is computed only if they win).
pub fn planar_in_error(
    ray: &Ray,
    t: f64,
    t_final: f64,
    normal: DVec3,
    distance: f64,
    magnitude: f64,
) -> f64 {
    let (tr, err) = planar(ray, t, normal, distance, magnitude);
    // `planar_in` keeps the refined `t` exactly when it stays in the interval.
    if t_final == tr {
        err
    } else {
        err + (tr - t).abs() * normal_speed(ray, normal)
    }
}

/// How fast the ray approaches the plane with this normal, per unit of `t`.
fn normal_speed(ray: &Ray, normal: DVec3) -> f64 {
    let l2 = normal.length_squared();
    if l2 == 1.0 {
        // As in `plane_unit`: the same bits as dividing by the length 1.
        return normal.dot(ray.dir).abs();
    }
    let len = l2.sqrt();
    if len > 0.0 {
        (normal.dot(ray.dir) / len).abs()
    } else {
        0.0
    }
}

/// Operator ∞-norm bound of the linear part of an affine map (largest absolute row sum).
fn linear_norm(m: &DAffine3) -> f64 {
    let c = m.matrix3;
    let rows = [
        c.x_axis.x.abs() + c.y_axis.x.abs() + c.z_axis.x.abs(),
        c.x_axis.y.abs() + c.y_axis.y.abs() + c.z_axis.y.abs(),
        c.x_axis.z.abs() + c.y_axis.z.abs() + c.z_axis.z.abs(),
    ];
    rows[0].max(rows[1]).max(rows[2])
}

/// What [`to_render`] reads of its two maps: their linear parts' norms ([`linear_norm`]) and
/// their translations' largest components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapSizes {
    pub forward: f64,
    pub inverse: f64,
    pub forward_translation: f64,
    pub inverse_translation: f64,
}

impl MapSizes {
    /// The sizes of `render_from_object` and `object_from_render`.
    pub fn of(render_from_object: &DAffine3, object_from_render: &DAffine3) -> MapSizes {
        MapSizes {
            forward: linear_norm(render_from_object),
            inverse: linear_norm(object_from_render),
            forward_translation: max_abs(render_from_object.translation),
            inverse_translation: max_abs(object_from_render.translation),
        }
    }
}

/// [`to_render`] with the maps' sizes computed beforehand: the same expression, the same bits.
#[inline]
pub fn to_render_sized(object_error: f64, render_ray: &Ray, t: f64, m: &MapSizes) -> f64 {
    let size = max_abs(render_ray.origin) + max_abs(render_ray.dir * t);
    let inverse = m.inverse;
    let object_ray_error = gamma(3) * (inverse * size + m.inverse_translation);
    let forward = m.forward;
    forward * (object_error + object_ray_error)
        + gamma(3) * (forward * (inverse * size) + m.forward_translation)
        + at_error(render_ray, t)
}

/// Carries an object-space error bound into render space: the object ray was computed from the
/// render ray with rounding (mapped back through `render_from_object`), the object-space bound grows
/// with the map's norm, and the render-space point `render_ray.at(t)` has its own rounding.
pub fn to_render(
    object_error: f64,
    render_ray: &Ray,
    t: f64,
    render_from_object: &DAffine3,
    object_from_render: &DAffine3,
) -> f64 {
    let size = max_abs(render_ray.origin) + max_abs(render_ray.dir * t);
    let inverse = linear_norm(object_from_render);
    let object_ray_error = gamma(3) * (inverse * size + max_abs(object_from_render.translation));
    let forward = linear_norm(render_from_object);
    forward * (object_error + object_ray_error)
        + gamma(3) * (forward * (inverse * size) + max_abs(render_from_object.translation))
        + at_error(render_ray, t)
}
