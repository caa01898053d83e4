//! One glyph of a `text` object: a TrueType outline in the z = 0 plane extruded to z = `depth`.
//!
//! The tests follow POV-Ray 3.7's: front and back faces are hit where the point of the plane lies
//! inside the outline by the even-odd crossing rule (a ray along +x from the point, straight edges
//! and quadratic arcs counted separately, with POV-Ray's tolerances at the ends of arcs), and the
//! walls are each segment swept along z, met where the ray's projection onto the xy plane crosses
//! the segment (a linear equation for an edge, a quadratic in the arc parameter for an arc), with
//! the curve's normal there. All hits are in the glyph's own space, where one em is 1.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::ShapeHit;
use super::error::{max_abs, planar_in};
use crate::desc::{GlyphOutline, GlyphSegment};
use crate::render::ray::{Aabb, Ray};

/// POV-Ray's tolerance on the plane's direction and in the crossing tests.
const EPSILON: f64 = 1.0e-10;
/// Below this a quadratic's leading coefficient counts as zero (POV-Ray's).
const COEFF_LIMIT: f64 = 1.0e-20;
/// POV-Ray pads a glyph's box by this along z.
const Z_PAD: f64 = 1.0e-6;
/// Relative bound on the position error of a wall hit (the root of a quadratic in the arc
/// parameter, mapped back through the ray): far above the few roundings involved, far below
/// anything visible.
const WALL_ERROR: f64 = 1.0e-9;

/// An extruded glyph.
#[derive(Debug, Clone, PartialEq)]
pub struct Glyph {
    pub outline: Arc<GlyphOutline>,
    pub depth: f64,
}

impl Glyph {
    /// The nearest hit in `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        if self.outline.segments.is_empty() {
            return None;
        }
        let (p, d) = (ray.origin, ray.dir);
        let mut best: Option<(f64, DVec3)> = None;
        let mut keep = |t: f64, n: DVec3| {
            if t > tmin && t < tmax && best.is_none_or(|(bt, _)| t < bt) {
                best = Some((t, n));
            }
        };
        // Front (z = 0) and back (z = depth) faces.
        if d.z.abs() >= EPSILON {
            let t0 = -p.z / d.z;
            if t0 > 0.0 && self.inside_outline(p.x + t0 * d.x, p.y + t0 * d.y) {
                keep(t0, DVec3::NEG_Z);
            }
            let t1 = t0 + self.depth / d.z;
            if t1 > 0.0 && self.inside_outline(p.x + t1 * d.x, p.y + t1 * d.y) {
                keep(t1, DVec3::Z);
            }
        }
        // Walls, unless the ray runs parallel to them.
        let by_x = d.x.abs() >= EPSILON;
        if by_x || d.y.abs() >= EPSILON {
            let (a, b, c) = (d.y, -d.x, p.y * d.x - p.x * d.y);
            let on_wall = |q: DVec2| -> Option<f64> {
                let t = if by_x {
                    (q.x - p.x) / d.x
                } else {
                    (q.y - p.y) / d.y
                };
                let z = p.z + t * d.z;
                (z >= 0.0 && z <= self.depth).then_some(t)
            };
            for seg in &self.outline.segments {
                match *seg {
                    GlyphSegment::Line(q0, q1) => {
                        let e = q1 - q0;
                        let den = e.y * d.x - e.x * d.y;
                        if den.abs() < EPSILON {
                            continue;
                        }
                        let s = (d.x * (p.y - q0.y) - d.y * (p.x - q0.x)) / den;
                        if !(0.0..=1.0).contains(&s) {
                            continue;
                        }
                        if let Some(t) = on_wall(q0 + s * e) {
                            keep(t, DVec3::new(-e.y, e.x, 0.0));
                        }
                    }
                    GlyphSegment::Quad(q0, q1, q2) => {
                        let k2 = q0 - 2.0 * q1 + q2;
                        let k1 = 2.0 * (q1 - q0);
                        let coeffs = [
                            a * k2.x + b * k2.y,
                            a * k1.x + b * k1.y,
                            a * q0.x + b * q0.y + c,
                        ];
                        let (roots, n) = solve_quad(coeffs);
                        for &s in &roots[..n] {
                            let q = (s * k2 + k1) * s + q0;
                            if let Some(t) = on_wall(q) {
                                let tangent = 2.0 * k2 * s + k1;
                                keep(t, DVec3::new(-tangent.y, tangent.x, 0.0));
                            }
                        }
                    }
                }
            }
        }
        let (t, n) = best?;
        let hit = ray.at(t);
        let (t, err) = planar_in(ray, t, (tmin, tmax), n, n.dot(hit), max_abs(hit));
        let wall = if n.z == 0.0 {
            WALL_ERROR * (max_abs(hit) + self.depth.abs())
        } else {
            0.0
        };
        Some(ShapeHit::new(t, n).with_error(err + wall))
    }

    /// Whether `p` lies in the extruded solid.
    pub fn inside(&self, p: DVec3) -> bool {
        p.z >= 0.0 && p.z <= self.depth && self.inside_outline(p.x, p.y)
    }

    /// The box POV-Ray gives the glyph: its header box, padded along z.
    pub fn bounds(&self) -> Aabb {
        let (lo, hi) = (self.outline.min, self.outline.max);
        Aabb::new(
            DVec3::new(lo.x, lo.y, -Z_PAD),
            DVec3::new(hi.x, hi.y, self.depth + Z_PAD),
        )
    }

    /// POV-Ray's crossing test: whether `(x, y)` is inside the outline by the even-odd rule.
    fn inside_outline(&self, x: f64, y: f64) -> bool {
        let mut crossings = 0u32;
        for seg in &self.outline.segments {
            match *seg {
                GlyphSegment::Line(q0, q1) => {
                    if q0.y == q1.y || (q0.y < y) == (q1.y < y) {
                        continue;
                    }
                    let (r0, r1) = (q0.x > x, q1.x > x);
                    if r0 && r1 {
                        crossings += 1;
                    } else if r0 || r1 {
                        let m = (q1.y - q0.y) / (q1.x - q0.x);
                        let b = (q1.y - y) - m * (q1.x - x);
                        if b / m < EPSILON {
                            crossings += 1;
                        }
                    }
                }
                GlyphSegment::Quad(q0, q1, q2) => {
                    let (y0, y1, y2) = (q0.y, q1.y, q2.y);
                    if (y0 < y && y1 < y && y2 < y) || (y0 > y && y1 > y && y2 > y) {
                        continue;
                    }
                    let (roots, n) = solve_quad([y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0 - y]);
                    // Roots at the ends count only where the arc really reaches `y` there.
                    let kept = roots[..n].iter().filter(|&&s| {
                        if s <= EPSILON {
                            !((y <= y0 && y < y1) || (y >= y0 && y > y1))
                        } else if s >= 1.0 - EPSILON {
                            !((y < y2 && y < y1) || (y > y2 && y > y1))
                        } else {
                            true
                        }
                    });
                    let k2 = q0.x - 2.0 * q1.x + q2.x;
                    let k1 = 2.0 * (q1.x - q0.x);
                    for &s in kept {
                        if (k2 * s + k1) * s + q0.x > x {
                            crossings += 1;
                        }
                    }
                }
            }
        }
        crossings & 1 == 1
    }
}

/// The roots in `[0, 1]` of `c[0] s² + c[1] s + c[2]`, as POV-Ray's glyph solver finds them: a
/// discriminant below its tolerance has none, a tiny leading coefficient makes the equation linear.
fn solve_quad(c: [f64; 3]) -> ([f64; 2], usize) {
    let (a, b, cc) = (c[0], -c[1], c[2]);
    let ok = |q: f64| (0.0..=1.0).contains(&q);
    if a.abs() < COEFF_LIMIT {
        if b.abs() < COEFF_LIMIT {
            return ([0.0; 2], 0);
        }
        let q = cc / b;
        return if ok(q) { ([q, 0.0], 1) } else { ([0.0; 2], 0) };
    }
    let disc = b * b - 4.0 * a * cc;
    if disc < EPSILON {
        return ([0.0; 2], 0);
    }
    let r = disc.sqrt();
    let (q0, q1) = ((b + r) / (2.0 * a), (b - r) / (2.0 * a));
    match (ok(q0), ok(q1)) {
        (true, true) => ([q0, q1], 2),
        (true, false) => ([q0, 0.0], 1),
        (false, true) => ([q1, 0.0], 1),
        (false, false) => ([0.0; 2], 0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit square outline with a square hole (outer clockwise, inner counter-clockwise, as
    /// TrueType winds them) and one arc side.
    fn glyph() -> Glyph {
        let p = |x: f64, y: f64| DVec2::new(x, y);
        let segments = vec![
            GlyphSegment::Line(p(0.0, 0.0), p(0.0, 1.0)),
            GlyphSegment::Line(p(0.0, 1.0), p(1.0, 1.0)),
            // Bulges out to x = 1.25 at y = 0.5.
            GlyphSegment::Quad(p(1.0, 1.0), p(1.5, 0.5), p(1.0, 0.0)),
            GlyphSegment::Line(p(1.0, 0.0), p(0.0, 0.0)),
            GlyphSegment::Line(p(0.25, 0.25), p(0.75, 0.25)),
            GlyphSegment::Line(p(0.75, 0.25), p(0.75, 0.75)),
            GlyphSegment::Line(p(0.75, 0.75), p(0.25, 0.75)),
            GlyphSegment::Line(p(0.25, 0.75), p(0.25, 0.25)),
        ];
        Glyph {
            outline: Arc::new(GlyphOutline {
                segments,
                min: p(0.0, 0.0),
                max: p(1.5, 1.0),
            }),
            depth: 0.5,
        }
    }

    #[test]
    fn inside_follows_the_even_odd_rule() {
        let g = glyph();
        assert!(g.inside(DVec3::new(0.1, 0.5, 0.25)));
        assert!(!g.inside(DVec3::new(0.5, 0.5, 0.25)), "in the hole");
        assert!(
            g.inside(DVec3::new(1.2, 0.5, 0.25)),
            "inside the arc's bulge"
        );
        assert!(!g.inside(DVec3::new(1.3, 0.5, 0.25)), "beyond the arc");
        assert!(!g.inside(DVec3::new(0.1, 0.5, 0.6)), "behind the back face");
        assert!(!g.inside(DVec3::new(-0.1, 0.5, 0.25)));
    }

    #[test]
    fn faces_and_walls_are_hit_with_outward_normals() {
        let g = glyph();
        // Straight on to the front face.
        let h = g
            .intersect(&Ray::new(DVec3::new(0.1, 0.5, -1.0), DVec3::Z), 0.0, 10.0)
            .unwrap();
        assert!((h.t - 1.0).abs() < 1e-12 && h.normal.z < 0.0);
        // Straight through the hole: nothing.
        let h = g
            .intersect(&Ray::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z), 0.0, 10.0)
            .map(|h| h.t);
        assert_eq!(h, None);
        // Along -x into the arc's apex.
        let h = g
            .intersect(
                &Ray::new(DVec3::new(3.0, 0.5, 0.25), DVec3::NEG_X),
                0.0,
                10.0,
            )
            .unwrap();
        assert!((h.t - 1.75).abs() < 1e-9, "t = {}", h.t);
        assert!(h.normal.x > 0.0 && h.normal.y.abs() < 1e-9);
        // Along +x from inside the hole: the hole's wall, normal pointing into the hole.
        let h = g
            .intersect(&Ray::new(DVec3::new(0.5, 0.5, 0.25), DVec3::X), 0.0, 10.0)
            .unwrap();
        assert!((h.t - 0.25).abs() < 1e-12 && h.normal.x < 0.0);
        // Every hit found lies on the solid's boundary: just before it outside, just after inside.
        for k in 0..200 {
            let a = k as f64 * 0.0314;
            let o = DVec3::new(
                0.6 + 2.0 * a.cos(),
                0.5 + 2.0 * a.sin(),
                0.25 + 0.1 * a.sin(),
            );
            let dir = (DVec3::new(0.1, 0.5, 0.25) - o).normalize();
            let ray = Ray::new(o, dir);
            if let Some(h) = g.intersect(&ray, 0.0, 10.0) {
                assert!(
                    !g.inside(ray.at(h.t - 1e-6)),
                    "ray {k} enters at t = {}",
                    h.t
                );
                assert!(
                    g.inside(ray.at(h.t + 1e-6)),
                    "ray {k} enters at t = {}",
                    h.t
                );
                assert!(h.normal.dot(dir) < 0.0, "ray {k}: normal faces the ray");
            }
        }
    }
}
