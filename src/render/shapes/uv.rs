//! Surface `(u, v)` coordinates for `uv_mapping`, as POV-Ray 3.7 defines them per shape
//! (its `UVCoord` methods); shapes without their own use the world point's x and y.

use std::f64::consts::{PI, TAU};

use glam::{DVec2, DVec3};

use super::{PlacedShape, Shape, ShapeHit};

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

impl PlacedShape {
    /// The uv coordinates of the render-space hit point `p` (`hit` as returned by `intersect`).
    pub fn uv(&self, p: DVec3, hit: &ShapeHit) -> DVec2 {
        let local = match &self.placement {
            Some(pl) => pl.object_from_render.transform_point3(p),
            None => p,
        };
        match &self.shape {
            Shape::Sphere(s) => sphere_uv(local - s.center),
            Shape::Box(b) => box_uv((local - b.min) / (b.max - b.min)),
            Shape::Torus(t) => torus_uv(local, t.major),
            Shape::Mesh { .. } => hit.uv,
            // POV-Ray 3.7's default: the intersection point's x and y (in world space); cones
            // and cylinders get their own uv coordinates only in 3.8.
            Shape::Cone(_)
            | Shape::Plane { .. }
            | Shape::Disc(_)
            | Shape::Triangle(_)
            | Shape::SmoothTriangle(_)
            | Shape::Polygon(_)
            | Shape::Quadric(_)
            | Shape::Poly(_)
            | Shape::Glyph(_) => DVec2::new(p.x, p.y),
        }
    }
}

/// The angle of `(a, b)` from the `a` axis towards `b`, as a fraction of a turn in `[0, 1)`.
fn turn(a: f64, b: f64, len: f64) -> f64 {
    let theta = if b == 0.0 {
        if a > 0.0 { 0.0 } else { PI }
    } else {
        let t = (a / len).clamp(-1.0, 1.0).acos();
        if b < 0.0 { TAU - t } else { t }
    };
    theta / TAU
}

/// Longitude from +x towards +z, latitude from the south pole, both in `[0, 1]`.
fn sphere_uv(d: DVec3) -> DVec2 {
    let len = d.length();
    if len == 0.0 {
        return DVec2::ZERO;
    }
    let d = d / len;
    let v = 0.5 + d.y.clamp(-1.0, 1.0).asin() / PI;
    let l2 = d.x * d.x + d.z * d.z;
    let u = if l2 > EPSILON {
        turn(d.x, d.z, l2.sqrt())
    } else {
        0.0
    };
    DVec2::new(u, v)
}

/// A cube map: the six faces laid out in a 4x3 cross (POV-Ray's `Box::UVCoord`). `q` is the
/// point with the box scaled to the unit cube.
fn box_uv(q: DVec3) -> DVec2 {
    // The face is the one the point lies on: the coordinate nearest 0 or 1.
    let mut face = 0;
    let mut best = f64::INFINITY;
    for a in 0..3 {
        for (k, d) in [q[a].abs(), (q[a] - 1.0).abs()].into_iter().enumerate() {
            if d < best {
                best = d;
                face = 2 * a + k;
            }
        }
    }
    let third = 1.0 / 3.0;
    match face {
        0 => DVec2::new(q.z / 4.0, third + q.y / 3.0),
        1 => DVec2::new(0.75 - q.z / 4.0, third + q.y / 3.0),
        2 => DVec2::new(0.25 + q.x / 4.0, q.z / 3.0),
        3 => DVec2::new(0.25 + q.x / 4.0, 1.0 - q.z / 3.0),
        4 => DVec2::new(1.0 - q.x / 4.0, third + q.y / 3.0),
        _ => DVec2::new(0.25 + q.x / 4.0, third + q.y / 3.0),
    }
}

/// Around the y axis for u, around the tube for v (POV-Ray's `Torus::CalcUV`).
fn torus_uv(p: DVec3, major: f64) -> DVec2 {
    let u = 1.0 - (p.z.atan2(p.x) + PI) / TAU;
    let x = (p.x * p.x + p.z * p.z).sqrt() - major;
    let v = (p.y.atan2(x) + PI) / TAU;
    DVec2::new(u, v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_front_is_three_quarters_round() {
        // -z (towards a default camera) is 270 degrees from +x towards +z.
        let uv = sphere_uv(DVec3::new(0.0, 0.0, -1.0));
        assert!((uv.x - 0.75).abs() < 1e-12 && (uv.y - 0.5).abs() < 1e-12);
        assert!((sphere_uv(DVec3::Y).y - 1.0).abs() < 1e-12);
    }

    #[test]
    fn box_front_face() {
        // The -z face (z = 0 in unit-cube space) counts x from the right.
        let uv = box_uv(DVec3::new(0.25, 0.5, 0.0));
        assert!((uv.x - (1.0 - 0.0625)).abs() < 1e-12 && (uv.y - 0.5).abs() < 1e-12);
    }
}
