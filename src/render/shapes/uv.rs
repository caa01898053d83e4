//! Surface `(u, v)` coordinates for `uv_mapping`, as POV-Ray 3.7 defines them per shape
//! (its `UVCoord` methods); shapes without their own use the world point's x and y.

use std::f64::consts::{PI, TAU};

use glam::{DMat3, DVec2, DVec3};

use super::{Cone, PlacedShape, Shape, ShapeHit};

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
            Shape::Cone(c) => cone_uv(c, local),
            Shape::Torus(t) => torus_uv(local, t.major),
            Shape::Mesh { .. } => hit.uv,
            // POV-Ray's default: the intersection point's x and y (in world space).
            Shape::Plane { .. }
            | Shape::Disc(_)
            | Shape::Triangle(_)
            | Shape::SmoothTriangle(_)
            | Shape::Polygon(_) => DVec2::new(p.x, p.y),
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

/// The rotation POV-Ray uses to stand its canonical cone (axis +z) along `up`: about
/// `<-up.y, up.x, 0>` by `acos(up.z)`.
fn standing_rotation(up: DVec3) -> DMat3 {
    if up.z.abs() > 1.0 - EPSILON {
        let angle = if up.z < 0.0 { PI } else { 0.0 };
        return DMat3::from_axis_angle(DVec3::X, angle);
    }
    let axis = DVec3::new(-up.y, up.x, 0.0).normalize();
    DMat3::from_axis_angle(axis, up.z.clamp(-1.0, 1.0).acos())
}

/// POV-Ray's canonical cone space for a cone or cylinder: `(point, dist)` where the surface is
/// `x² + y² = z²` for `dist <= z <= 1` (cones) or `x² + y² = 1`, `0 <= z <= 1` (cylinders, dist 0).
fn canonical(c: &Cone, p: DVec3) -> (DVec3, f64) {
    let (base, base_r, apex_r, len) = (c.base, c.base_radius, c.cap_radius, c.height);
    let cylinder = |origin: DVec3, up: DVec3, r: f64| {
        let q = standing_rotation(up).transpose() * (p - origin);
        (DVec3::new(q.x / r, q.y / r, q.z / len), 0.0)
    };
    if (apex_r - base_r).abs() < EPSILON {
        return cylinder(base, c.axis, apex_r);
    }
    // The wider end is the apex.
    let (base, up, base_r, apex_r) = if apex_r < base_r {
        (base + c.axis * len, -c.axis, apex_r, base_r)
    } else {
        (base, c.axis, base_r, apex_r)
    };
    let tip = base_r * len / (apex_r - base_r);
    let origin = base - up * tip;
    let tlen = tip + len;
    if (apex_r - base_r) * len / tlen < EPSILON {
        return cylinder(base, up, apex_r);
    }
    let q = standing_rotation(up).transpose() * (p - origin);
    (
        DVec3::new(q.x / apex_r, q.y / apex_r, q.z / tlen),
        tip / tlen,
    )
}

/// Angle around the axis for u; v runs 0-0.25 over the base cap, 0.25-0.75 up the side and
/// 0.75-1 over the top cap (POV-Ray's `Cone::CalcUV`).
fn cone_uv(c: &Cone, p: DVec3) -> DVec2 {
    let (q, dist) = canonical(c, p);
    let l2 = q.x * q.x + q.y * q.y;
    let v = if q.z > dist + EPSILON && q.z < 1.0 - EPSILON {
        0.75 - 0.5 * (q.z - dist) / (1.0 - dist)
    } else if q.z > dist + EPSILON {
        l2.sqrt() / 4.0
    } else {
        // The narrower end (POV-Ray's base after it puts the wide end on top).
        let (narrow, wide) = (
            c.base_radius.min(c.cap_radius),
            c.base_radius.max(c.cap_radius),
        );
        if narrow != 0.0 {
            1.0 - l2.sqrt() * wide / (narrow * 4.0)
        } else {
            1.0
        }
    };
    let u = if l2 > EPSILON {
        turn(q.x, q.y, l2.sqrt())
    } else {
        0.0
    };
    DVec2::new(u, v)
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
    fn standing_rotation_maps_z_to_up() {
        for up in [DVec3::Y, -DVec3::Z, DVec3::new(1.0, 2.0, -0.5).normalize()] {
            let r = standing_rotation(up);
            assert!((r * DVec3::Z - up).length() < 1e-12, "{up}");
        }
    }

    #[test]
    fn cylinder_side_spans_the_middle_half() {
        let c = Cone::new(DVec3::ZERO, 1.0, DVec3::Y * 2.0, 1.0, false).unwrap();
        let mid = cone_uv(&c, DVec3::new(1.0, 1.0, 0.0));
        assert!((mid.y - 0.5).abs() < 1e-9, "{mid}");
        let low = cone_uv(&c, DVec3::new(1.0, 0.5, 0.0));
        assert!((low.y - 0.625).abs() < 1e-9, "{low}");
    }

    #[test]
    fn box_front_face() {
        // The -z face (z = 0 in unit-cube space) counts x from the right.
        let uv = box_uv(DVec3::new(0.25, 0.5, 0.0));
        assert!((uv.x - (1.0 - 0.0625)).abs() < 1e-12 && (uv.y - 0.5).abs() < 1e-12);
    }
}
