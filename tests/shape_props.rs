//! Properties of every intersection routine in `render::shapes` (sphere, plane, box, cylinder,
//! cone, disc, torus, triangle, smooth triangle, polygon, mesh) and of the polynomial root finder:
//!
//! - the hit point lies on the surface within the reported error bound (distance measured by an
//!   independent formula for each shape);
//! - the normal is finite, normalises to unit length and points out of the solid;
//! - no hit is missed and none is found too late against a brute-force reference (a dense march
//!   of the shape's own inside test for solids, an independent plane crossing and area test for
//!   flat shapes, Möller–Trumbore over every triangle for meshes);
//! - grazing rays over the top of a torus (double roots of the quartic) are hit;
//! - a sphere written as a quadric and a torus written as a quartic `poly` behave as those shapes.

use glam::DVec3;
use proptest::prelude::*;
use whitted::render::ray::Aabb;
use whitted::render::ray::Ray;
use whitted::render::shapes::{
    BoxShape, Cone, Disc, MeshAccel, MeshFace, Poly, Polygon, Quadric, Shape, ShapeHit,
    SmoothTriangle, Sphere, Torus, Triangle, poly,
};

fn vec3(r: f64) -> impl Strategy<Value = DVec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn unit() -> impl Strategy<Value = DVec3> {
    vec3(1.0).prop_filter_map("zero", |v| v.try_normalize())
}

/// A ray from a random point in a box of half-size `r` in a random direction; or aimed at a random
/// point near the origin (so that most rays meet the shape).
fn ray(r: f64) -> impl Strategy<Value = Ray> {
    (vec3(r), unit(), vec3(0.8), any::<bool>()).prop_map(|(o, d, target, aimed)| {
        let d = if aimed {
            (target - o).try_normalize().unwrap_or(d)
        } else {
            d
        };
        Ray::new(o, d)
    })
}

/// Rounding of the reference distance formulas themselves (they run in f64 too).
fn slack(p: DVec3, size: f64) -> f64 {
    16.0 * f64::EPSILON * (p.abs().max_element() + size)
}

/// The hit's own sanity: finite values, a non-zero normal that normalises to unit length and
/// agrees with the outward normal of the reference.
fn check_normal(h: &ShapeHit, outward: DVec3) -> Result<(), TestCaseError> {
    prop_assert!(
        h.t.is_finite() && h.error.is_finite() && h.error >= 0.0,
        "{h:?}"
    );
    let n = h.normal;
    prop_assert!(n.is_finite() && n.length_squared() > 0.0, "{h:?}");
    let u = n.normalize();
    prop_assert!((u.length() - 1.0).abs() < 1e-12);
    if let Some(o) = outward.try_normalize() {
        prop_assert!(u.dot(o) > 0.99, "normal {u} against {o}");
    }
    Ok(())
}

/// Checks a solid shape against a dense march of its inside test and the distance formula.
fn check_solid(
    shape: &Shape,
    ray: &Ray,
    size: f64,
    distance: impl Fn(DVec3) -> f64,
    outward: impl Fn(DVec3) -> DVec3,
) -> Result<(), TestCaseError> {
    check_solid_in(
        shape,
        shape.bounds(),
        |p| shape.inside(p),
        ray,
        size,
        distance,
        outward,
    )
}

/// [`check_solid`] marching through `bounds` (for shapes that report none of their own) with the
/// exact inside test `inside` (a poly's own counts a thin layer outside the surface as inside).
fn check_solid_in(
    shape: &Shape,
    bounds: Option<Aabb>,
    inside: impl Fn(DVec3) -> bool,
    ray: &Ray,
    size: f64,
    distance: impl Fn(DVec3) -> f64,
    outward: impl Fn(DVec3) -> DVec3,
) -> Result<(), TestCaseError> {
    let hit = shape.intersect(ray, 0.0, f64::INFINITY);
    if let Some(h) = &hit {
        let p = ray.at(h.t);
        let d = distance(p);
        prop_assert!(
            d <= h.error + slack(p, size),
            "hit {p} is {d:e} from the surface, bound {:e}",
            h.error
        );
        check_normal(h, outward(p))?;
    }
    // March through the bounds; the first sample inside must come after the hit (the origin itself
    // may be inside: then the hit is the way out and only its existence is checked).
    let Some((t0, t1)) = bounds.and_then(|b| b.hit_interval(ray, 0.0, f64::INFINITY)) else {
        return Ok(());
    };
    let n = 3000;
    let start_inside = inside(ray.origin);
    for i in 1..n {
        let t = t0 + (t1 - t0) * i as f64 / n as f64;
        if inside(ray.at(t)) != start_inside {
            let h = hit.as_ref();
            prop_assert!(
                h.is_some(),
                "no hit, but the march crosses the surface at t = {t}"
            );
            let tol = (t1 - t0) / n as f64 + 1e-9 * (1.0 + t.abs());
            prop_assert!(
                h.is_some_and(|h| h.t <= t + tol),
                "hit {:?} after the march's crossing at {t}",
                h.map(|h| h.t)
            );
            break;
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn sphere(center in vec3(1.0), radius in 0.05f64..2.0, scale in -3i32..4, r in ray(4.0)) {
        let s = 10f64.powi(scale);
        let shape = Shape::Sphere(Sphere { center: center * s, radius: radius * s });
        let ray = Ray::new(r.origin * s, r.dir);
        check_solid(&shape, &ray, (center.length() + radius) * s,
            |p| whitted::stress::spheres::sphere_distance(p, center * s, radius * s).abs(),
            |p| p - center * s)?;
    }

    #[test]
    fn boxes(a in vec3(1.5), b in vec3(1.5), r in ray(4.0)) {
        let (min, max) = (a.min(b), a.max(b));
        prop_assume!((max - min).min_element() > 1e-3);
        let shape = Shape::Box(BoxShape { min, max });
        let c = (min + max) * 0.5;
        let half = (max - min) * 0.5;
        let sdf = |p: DVec3| {
            let q = (p - c).abs() - half;
            q.max(DVec3::ZERO).length() + q.max_element().min(0.0)
        };
        check_solid(&shape, &r, 3.0, |p| sdf(p).abs(), |p| {
            let q = ((p - c) / half).abs();
            let k = if q.x >= q.y && q.x >= q.z { 0 } else if q.y >= q.z { 1 } else { 2 };
            let mut n = DVec3::ZERO;
            n[k] = (p - c)[k].signum();
            n
        })?;
    }

    #[test]
    fn cones_and_cylinders(
        base in vec3(1.0), axis in unit(), height in 0.2f64..2.5,
        r0 in 0.1f64..1.2, r1 in 0.0f64..1.2, cylinder in any::<bool>(), r in ray(4.0)
    ) {
        let r1 = if cylinder { r0 } else { r1 };
        let cone = Cone::new(base, r0, base + axis * height, r1, false).expect("valid");
        let shape = Shape::Cone(cone);
        let k = (r1 - r0) / height;
        let along = |p: DVec3| (p - base).dot(axis);
        let radial = |p: DVec3| {
            let w = p - base;
            (w - axis * w.dot(axis)).length()
        };
        // Distance to the side (perpendicular to the slanted line) or to a cap plane, whichever
        // surface the point is on.
        let dist = |p: DVec3| {
            let s = along(p);
            let side = (radial(p) - (r0 + k * s)).abs() / (1.0 + k * k).sqrt();
            side.min(s.abs()).min((s - height).abs())
        };
        let outward = |p: DVec3| {
            let s = along(p);
            let side = (radial(p) - (r0 + k * s)).abs() / (1.0 + k * k).sqrt();
            if s.abs() < side && s.abs() <= (s - height).abs() {
                -axis
            } else if (s - height).abs() < side {
                axis
            } else {
                let w = p - base;
                let rad = (w - axis * w.dot(axis)).normalize_or_zero();
                rad - axis * k
            }
        };
        check_solid(&shape, &r, 4.0, dist, outward)?;
    }

    /// The prepared inside test of a cylinder (or cone) answers exactly as `Cone::inside`, also
    /// for points within 1e-17..1e-6 (relative) of its side, its cap planes and the bands of the
    /// inside tolerance, at scales from 1e-3 to 1e3.
    #[test]
    fn prepared_cone_inside(
        base in vec3(1.0), axis in unit(), height in 0.01f64..20.0, r0 in 0.01f64..3.0,
        r1 in 0.0f64..3.0, cylinder in any::<bool>(), open in any::<bool>(), scale in -3i32..4,
        points in prop::collection::vec(
            (0.0f64..1.0, 0u8..5, 0u8..4, -17i32..-5, -1.0f64..1.0, unit()), 64
        )
    ) {
        let f = 10f64.powi(scale);
        let r1 = if cylinder { r0 } else { r1 };
        let cone = Cone::new(base * f, r0 * f, (base + axis * height) * f, r1 * f, open)
            .expect("valid");
        let prepared = cone.prepared();
        for (z, zk, rk, e, sign, dir) in points {
            let tiny = sign * 10f64.powi(e);
            // Axial position: anywhere, near a cap plane, or near the tolerance band around it.
            let z = match zk {
                0 => z * 1.2 - 0.1,
                1 => tiny,
                2 => 1.0 + tiny,
                3 => 1e-10 * sign.signum() + tiny * 1e-10,
                _ => 1.0 + 1e-10 * sign.signum() + tiny * 1e-10,
            };
            let rad = r0 + (r1 - r0) * z;
            // Radial distance: anywhere, near the side, or near its tolerance band.
            let rho = match rk {
                0 => z * 1.5,
                1 => 1.0 + tiny,
                2 => (1.0 + 1e-10 * sign.signum()).sqrt() * (1.0 + tiny * 1e-10),
                _ => (1.0f64 - 1e-10).sqrt() * (1.0 + tiny),
            };
            let perp = (dir - axis * dir.dot(axis)).normalize_or_zero();
            let p = (base + axis * (z * height) + perp * (rho * rad)) * f;
            prop_assert_eq!(prepared.inside(p), cone.inside(p), "{:?} at {}", cone, p);
        }
    }

    #[test]
    fn torus(major in 0.5f64..1.5, minor_frac in 0.05f64..0.9, r in ray(3.5)) {
        let minor = major * minor_frac;
        let shape = Shape::Torus(Torus { major, minor });
        let dist = |p: DVec3| {
            let q = (p.x * p.x + p.z * p.z).sqrt() - major;
            ((q * q + p.y * p.y).sqrt() - minor).abs()
        };
        let outward = |p: DVec3| {
            let ring = DVec3::new(p.x, 0.0, p.z).normalize_or_zero() * major;
            p - ring
        };
        check_solid(&shape, &r, major + minor, dist, outward)?;
    }

    #[test]
    fn sphere_as_quadric(center in vec3(1.0), radius in 0.05f64..2.0, r in ray(4.0)) {
        // |p − c|² − r² = x² + y² + z² − 2c·p + |c|² − r².
        let q = Quadric::new(DVec3::ONE, DVec3::ZERO, -2.0 * center, center.length_squared() - radius * radius);
        let shape = Shape::Quadric(q.into());
        let dist = |p: DVec3| ((p - center).length() - radius).abs();
        check_solid(&shape, &r, radius + center.abs().max_element(), dist, |p| p - center)?;
    }

    #[test]
    fn torus_as_quartic(major in 0.5f64..1.5, minor_frac in 0.05f64..0.9, r in ray(3.5)) {
        let minor = major * minor_frac;
        // (x²+y²+z²+R²−r²)² − 4R²(x²+z²), term by term in POV-Ray's order.
        let (rr, k) = (major * major, major * major - minor * minor);
        let mut coeffs = vec![0.0; 35];
        for (n, (i, j, l)) in whitted::desc::Polynomial::powers(4).enumerate() {
            coeffs[n] = match (i, j, l) {
                (4, 0, 0) | (0, 4, 0) | (0, 0, 4) => 1.0,
                (2, 2, 0) | (2, 0, 2) | (0, 2, 2) => 2.0,
                (2, 0, 0) | (0, 0, 2) => 2.0 * k - 4.0 * rr,
                (0, 2, 0) => 2.0 * k,
                (0, 0, 0) => k * k,
                _ => 0.0,
            };
        }
        let p = Poly::new(&whitted::desc::Polynomial { order: 4, coeffs }).unwrap();
        let shape = Shape::Poly(p.into());
        let dist = |p: DVec3| {
            let q = (p.x * p.x + p.z * p.z).sqrt() - major;
            ((q * q + p.y * p.y).sqrt() - minor).abs()
        };
        let outward = |p: DVec3| p - DVec3::new(p.x, 0.0, p.z).normalize_or_zero() * major;
        let torus = Torus { major, minor };
        let exact = |p: DVec3| torus.inside(p);
        check_solid_in(&shape, Some(torus.bounds()), exact, &r, major + minor, dist, outward)?;
    }

    /// Horizontal rays just below the top of the tube (a relative 1e-15 … 1e-4 of the minor radius)
    /// cross the torus near a double root of the quartic: they must hit it.
    #[test]
    fn torus_grazing_top(
        major in 0.5f64..2.0, minor_frac in 0.05f64..0.9, log_eps in -15.0f64..-4.0,
        angle in 0.0f64..std::f64::consts::TAU, rho_frac in 0.0f64..0.95, below in any::<bool>()
    ) {
        let minor = major * minor_frac;
        let shape = Shape::Torus(Torus { major, minor });
        let d = DVec3::new(angle.cos(), 0.0, angle.sin());
        let w = DVec3::new(-d.z, 0.0, d.x);
        let y = minor * (1.0 - 10f64.powf(log_eps)) * if below { -1.0 } else { 1.0 };
        let ray = Ray::new(w * (rho_frac * major) + DVec3::Y * y - d * 4.0 * major, d);
        let h = shape.intersect(&ray, 0.0, f64::INFINITY);
        prop_assert!(h.is_some(), "grazing ray at height {y} (minor {minor}) missed");
        let h = h.unwrap();
        let p = ray.at(h.t);
        let q = (p.x * p.x + p.z * p.z).sqrt() - major;
        let dist = ((q * q + p.y * p.y).sqrt() - minor).abs();
        prop_assert!(dist <= h.error + slack(p, major), "{dist:e} > {:e}", h.error);
        check_normal(&h, DVec3::Y * y.signum())?;
    }

    #[test]
    fn flat_shapes(
        kind in 0usize..5, pts in (vec3(1.5), vec3(1.5), vec3(1.5)), r in ray(4.0),
        normals in (unit(), unit(), unit())
    ) {
        let (a, b, c) = pts;
        let n = (b - a).cross(c - a);
        prop_assume!(n.length() > 1e-2);
        let nu = n.normalize();
        let ray = r;
        // The independent reference: the plane crossing, then an area test of the crossing point
        // (or the disc's radius), with a margin so that rounding at the boundary makes no claim.
        let nd = nu.dot(ray.dir);
        let t_star = nu.dot(a - ray.origin) / nd;
        let p_star = ray.at(t_star);
        let (shape, margin) = match kind {
            0 => (Shape::Triangle(Triangle { points: [a, b, c] }), triangle_margin(a, b, c, p_star)),
            1 => (Shape::SmoothTriangle(SmoothTriangle {
                    tri: Triangle { points: [a, b, c] },
                    normals: [normals.0, normals.1, normals.2],
                }), triangle_margin(a, b, c, p_star)),
            2 => {
                let radius = (b - a).length();
                (Shape::Disc(Disc { center: a, normal: nu, radius, hole_radius: 0.0 }),
                 radius - (p_star - a).length())
            }
            3 => {
                // A quadrilateral polygon: the triangle and its mirror across edge b–c.
                let d = b + c - a;
                let poly = Polygon::new(&[a, b, d, c, a]).expect("planar quadrilateral");
                let m = triangle_margin(a, b, c, p_star).max(triangle_margin(d, c, b, p_star));
                (Shape::Polygon(poly), m)
            }
            _ => (Shape::Plane { normal: nu, distance: nu.dot(a) }, 1.0),
        };
        let hit = shape.intersect(&ray, 0.0, f64::INFINITY);
        let ahead = nd != 0.0 && t_star > 1e-9 && t_star < 1e6;
        if ahead && margin > 1e-9 {
            prop_assert!(hit.is_some(), "missed a crossing at t = {t_star} (margin {margin:e})");
        }
        let behind = nd == 0.0 || t_star < -1e-9 || !t_star.is_finite();
        if behind || (ahead && margin < -1e-9) {
            prop_assert!(hit.is_none(), "false hit {hit:?} (t* {t_star}, margin {margin:e})");
        }
        if let Some(h) = hit {
            let p = ray.at(h.t);
            let dist = nu.dot(p - a).abs();
            prop_assert!(dist <= h.error + slack(p, 2.0), "{dist:e} > {:e}", h.error);
            let facing = if kind == 1 { h.normal } else { n };
            check_normal(&h, facing)?;
            if let Some(s) = h.shading {
                prop_assert!(s.is_finite());
            }
        }
    }

    #[test]
    fn mesh(scale in -3i32..4, r in ray(3.0)) {
        let s = 10f64.powi(scale);
        let m = whitted::stress::meshes::uv_sphere(6, 10);
        let verts: Vec<DVec3> = m.vertices.iter().map(|&v| v * s).collect();
        let faces = m.triangles.iter().map(|&t| MeshFace { vertices: t, ..MeshFace::default() });
        let mesh = MeshAccel::new(verts.clone(), Vec::new(), Vec::new(), faces, None);
        let ray = Ray::new(r.origin * s, r.dir);
        let hit = mesh.intersect(&ray, 0.0, f64::INFINITY);
        // Möller–Trumbore over every triangle: the nearest crossing well inside a triangle.
        let mut best: Option<f64> = None;
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| verts[i as usize]);
            if let Some((tt, margin)) = moller_trumbore(&ray, a, b, c)
                && margin > 1e-9 && tt > 1e-9 * s
            {
                best = Some(best.map_or(tt, |x: f64| x.min(tt)));
            }
        }
        if let Some(tt) = best {
            prop_assert!(hit.is_some(), "mesh missed a crossing at t = {tt}");
            prop_assert!(hit.unwrap().t <= tt * (1.0 + 1e-9), "{:?} after {tt}", hit);
        }
        if let Some(h) = hit {
            let p = ray.at(h.t);
            let dist = m.triangles.iter().map(|t| {
                let [a, b, c] = t.map(|i| verts[i as usize]);
                point_triangle_distance(p, a, b, c)
            }).fold(f64::INFINITY, f64::min);
            prop_assert!(dist <= h.error + slack(p, s), "{dist:e} > {:e}", h.error);
            check_normal(&h, DVec3::ZERO)?;
        }
    }

    /// Products of linear factors: every root in the interval is found, and each found value is a
    /// root (double roots included: squared factors).
    #[test]
    fn polynomial_roots(roots in prop::collection::vec(-3.0f64..3.0, 4), double in any::<bool>()) {
        let mut r = roots.clone();
        if double {
            r[1] = r[0];
        }
        // Expand Π(x − r_i), highest degree first.
        let mut c = vec![1.0];
        for &x in &r {
            let mut next = vec![0.0; c.len() + 1];
            for (i, &ci) in c.iter().enumerate() {
                next[i] += ci;
                next[i + 1] -= ci * x;
            }
            c = next;
        }
        let magnitudes: Vec<f64> = c.iter().map(|v| v.abs() * 4.0 + 1e-300).collect();
        let found = poly::roots_in_touching(&c, Some(&magnitudes), -4.0, 4.0);
        for &x in &r {
            prop_assert!(found.iter().any(|f| (f - x).abs() < 1e-5), "root {x} not in {found:?} ({r:?})");
        }
        // Inside a cluster of close roots the polynomial is flat: a value between them can be as
        // much a root in f64 as the true ones (CI found 1.50826 between 1.508249 (double) and
        // 1.508324, where |p| is 3e-15). So a found value counts as a root when it is near a true
        // one or when |p| there, computed from the factors, is within the rounding bound the
        // solver is allowed to call zero: 8 (n + 2) ε Σ magnitudes_i |x|^i (poly.rs's contract
        // for touching roots, written out here on its own).
        for &f in &found {
            let near = r.iter().any(|x| (f - x).abs() < 1e-5);
            let value: f64 = r.iter().map(|x| f - x).product::<f64>().abs();
            let size = magnitudes.iter().fold(0.0, |acc: f64, m| acc * f.abs() + m);
            let bound = 8.0 * (magnitudes.len() as f64 + 2.0) * f64::EPSILON * size;
            prop_assert!(near || value <= bound, "{f} is no root of {r:?} (|p| {value:e}, bound {bound:e})");
        }
    }
}

/// How far inside triangle abc (in its plane) `p` is: the smallest barycentric coordinate times the
/// triangle's size (negative outside), by signed areas.
fn triangle_margin(a: DVec3, b: DVec3, c: DVec3, p: DVec3) -> f64 {
    let n = (b - a).cross(c - a);
    let area = n.length_squared();
    let w = [
        (c - b).cross(p - b).dot(n) / area,
        (a - c).cross(p - c).dot(n) / area,
        (b - a).cross(p - a).dot(n) / area,
    ];
    let size = (b - a).length().min((c - b).length()).min((a - c).length());
    w[0].min(w[1]).min(w[2]) * size
}

/// Möller–Trumbore: `t` and the smallest barycentric coordinate.
fn moller_trumbore(ray: &Ray, a: DVec3, b: DVec3, c: DVec3) -> Option<(f64, f64)> {
    let e1 = b - a;
    let e2 = c - a;
    let p = ray.dir.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-300 {
        return None;
    }
    let s = ray.origin - a;
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = ray.dir.dot(q) / det;
    let t = e2.dot(q) / det;
    Some((t, u.min(v).min(1.0 - u - v)))
}

/// Distance from `p` to the triangle abc (closest point by regions).
fn point_triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let n = (b - a).cross(c - a).normalize();
    let q = p - n * n.dot(p - a);
    if triangle_margin(a, b, c, q) >= 0.0 {
        return n.dot(p - a).abs();
    }
    let seg = |u: DVec3, v: DVec3| {
        let d = v - u;
        let t = ((p - u).dot(d) / d.length_squared()).clamp(0.0, 1.0);
        (p - (u + d * t)).length()
    };
    seg(a, b).min(seg(b, c)).min(seg(c, a))
}
