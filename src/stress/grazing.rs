//! Figure group 4: grazing and tangent rays, rays with zero direction components, and degenerate
//! and NaN triangles. Each ray family has a known answer (it passes a relative `ε` inside or
//! outside a tangent position, or a dense march along it finds the inside of the solid); the
//! renderer's shape routines must agree with it and never return a non-finite hit.

use glam::DVec3;

use super::Rng;
use crate::render::ray::Ray;
use crate::render::shapes::{
    BoxShape, Cone, Disc, MeshAccel, MeshFace, Polygon, Shape, ShapeHit, Sphere, Torus, Triangle,
};

/// Relative distances from tangency of the grazing families.
pub const EPSILONS: [f64; 6] = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12];

/// Figures of one shape.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GrazingRow {
    pub shape: String,
    pub rays: usize,
    /// Hits with a non-finite `t`, normal or error bound, or a zero normal.
    pub nan: usize,
    /// Rays that pass through the solid (by the reference) but got no hit.
    pub misses: usize,
    /// Rays that pass outside (by the reference) but got a hit.
    pub false_hits: usize,
}

/// Whether a hit is finite and has a usable normal.
pub fn hit_is_sane(h: &ShapeHit) -> bool {
    h.t.is_finite()
        && h.normal.is_finite()
        && h.normal.length_squared() > 0.0
        && h.error.is_finite()
        && h.error >= 0.0
        && h.shading.is_none_or(|s| s.is_finite())
}

struct Tally<'a> {
    shape: &'a Shape,
    row: GrazingRow,
}

impl Tally<'_> {
    /// One ray with a known answer (`None`: no claim, only the NaN check).
    fn ray(&mut self, ray: Ray, expect: Option<bool>) {
        self.row.rays += 1;
        let hit = self.shape.intersect(&ray, 0.0, f64::INFINITY);
        if let Some(h) = &hit
            && !hit_is_sane(h)
        {
            self.row.nan += 1;
        }
        match (expect, hit.is_some()) {
            (Some(true), false) => self.row.misses += 1,
            (Some(false), true) => self.row.false_hits += 1,
            _ => {}
        }
    }
}

/// Whether a dense march (`n` steps through the shape's bounds) finds a point inside the solid,
/// away from the segment's ends.
pub fn march_finds_inside(shape: &Shape, ray: &Ray, n: usize) -> bool {
    let Some(b) = shape.bounds() else {
        return false;
    };
    let Some((t0, t1)) = b.hit_interval(ray, 0.0, f64::INFINITY) else {
        return false;
    };
    (1..n).any(|i| shape.inside(ray.at(t0 + (t1 - t0) * i as f64 / n as f64)))
}

/// A horizontal-or-not ray whose line passes `offset` (a vector) from the origin, travelling along
/// the unit `dir` (perpendicular to `offset`), starting 10 units before that point.
fn passing(offset: DVec3, dir: DVec3) -> Ray {
    Ray::new(offset - dir * 10.0, dir)
}

fn perpendicular(rng: &mut Rng, d: DVec3) -> DVec3 {
    loop {
        let v = rng.unit_vector();
        let w = v - d * v.dot(d);
        if let Some(w) = w.try_normalize() {
            return w;
        }
    }
}

fn horizontal(rng: &mut Rng) -> DVec3 {
    let a = std::f64::consts::TAU * rng.uniform();
    DVec3::new(a.cos(), 0.0, a.sin())
}

/// Directions with zero components: every `{-1, 0, 1}³` direction but the zero vector.
fn axis_directions() -> Vec<DVec3> {
    let mut v = Vec::new();
    for x in -1..=1 {
        for y in -1..=1 {
            for z in -1..=1 {
                if (x, y, z) != (0, 0, 0) {
                    v.push(DVec3::new(x as f64, y as f64, z as f64).normalize());
                }
            }
        }
    }
    v
}

/// Rays with zero direction components from random origins around the shape, checked against a
/// dense march (only where the march finds the inside; rays it finds outside make no claim, since a
/// march can step over a thin sliver).
fn zero_component_rays(t: &mut Tally, rng: &mut Rng, count: usize, size: f64) {
    let dirs = axis_directions();
    for i in 0..count {
        let d = dirs[i % dirs.len()];
        let o = DVec3::new(
            rng.uniform() - 0.5,
            rng.uniform() - 0.5,
            rng.uniform() - 0.5,
        ) * size
            - d * (2.0 * size);
        let ray = Ray::new(o, d);
        let inside = march_finds_inside(t.shape, &ray, 4000);
        t.ray(ray, inside.then_some(true));
    }
}

/// The figures, `per_case` rays for each ε and sign (and as many zero-component rays).
pub fn rows(per_case: usize) -> Vec<GrazingRow> {
    let mut out = Vec::new();
    let mut rng = Rng::new(0x64A2_1116);
    let signs = [-1.0, 1.0];

    // Sphere: lines passing the centre at (1 ± ε)·r.
    let sphere = Shape::Sphere(Sphere {
        center: DVec3::ZERO,
        radius: 1.0,
    });
    let mut t = Tally {
        shape: &sphere,
        row: GrazingRow {
            shape: "sphere".into(),
            ..GrazingRow::default()
        },
    };
    for eps in EPSILONS {
        for s in signs {
            for _ in 0..per_case {
                let d = rng.unit_vector();
                let w = perpendicular(&mut rng, d);
                t.ray(passing(w * (1.0 + s * eps), d), Some(s < 0.0));
            }
        }
    }
    zero_component_rays(&mut t, &mut rng, per_case * 4, 2.2);
    out.push(t.row);

    // Torus R = 1, r = 0.3: horizontal lines at height (1 ± ε)·r crossing the ring over the tube
    // (double roots near the top), and lines in the equator plane passing the axis at (1 ± ε)(R + r).
    let torus = Shape::Torus(Torus {
        major: 1.0,
        minor: 0.3,
    });
    let mut t = Tally {
        shape: &torus,
        row: GrazingRow {
            shape: "torus".into(),
            ..GrazingRow::default()
        },
    };
    for eps in EPSILONS {
        for s in signs {
            for _ in 0..per_case {
                let d = horizontal(&mut rng);
                let w = perpendicular_horizontal(d);
                let rho = 0.9 * rng.uniform();
                let y = 0.3 * (1.0 + s * eps) * if rng.uniform() < 0.5 { 1.0 } else { -1.0 };
                t.ray(passing(w * rho + DVec3::Y * y, d), Some(s < 0.0));
                let d = horizontal(&mut rng);
                let w = perpendicular_horizontal(d);
                t.ray(passing(w * (1.3 * (1.0 + s * eps)), d), Some(s < 0.0));
            }
        }
    }
    zero_component_rays(&mut t, &mut rng, per_case * 4, 2.8);
    out.push(t.row);

    // Cylinder (radius 1, y from 0 to 1) and cone (radius 1 at y = 0 to 0.5 at y = 1): lines
    // perpendicular to the axis passing it at (1 ± ε) times the radius, lines parallel to the axis at
    // (1 ± ε) times the cap radius, and horizontal lines at the caps' height ± ε.
    for (name, cap_radius) in [("cylinder", 1.0), ("cone", 0.5)] {
        let cone = Cone::new(DVec3::ZERO, 1.0, DVec3::Y, cap_radius, false).expect("valid cone");
        let shape = Shape::Cone(cone);
        let mut t = Tally {
            shape: &shape,
            row: GrazingRow {
                shape: name.into(),
                ..GrazingRow::default()
            },
        };
        for eps in EPSILONS {
            for s in signs {
                for _ in 0..per_case {
                    let h = 0.1 + 0.8 * rng.uniform();
                    let radius = 1.0 + (cap_radius - 1.0) * h;
                    let d = horizontal(&mut rng);
                    let w = perpendicular_horizontal(d);
                    // A horizontal line stays at height h, where the solid is a disc of `radius`.
                    let along = w * (radius * (1.0 + s * eps)) + DVec3::Y * h;
                    t.ray(passing(along, d), Some(s < 0.0));
                    let w = horizontal(&mut rng);
                    // A vertical line meets the solid iff it passes within the widest radius (1).
                    t.ray(
                        Ray::new(w * (1.0 + s * eps) + DVec3::Y * 3.0, -DVec3::Y),
                        Some(s < 0.0),
                    );
                    let d = horizontal(&mut rng);
                    let w = perpendicular_horizontal(d);
                    let y = if rng.uniform() < 0.5 {
                        1.0 + s * eps
                    } else {
                        -s * eps
                    };
                    t.ray(
                        passing(w * (0.4 * rng.uniform()) + DVec3::Y * y, d),
                        Some(s < 0.0),
                    );
                }
            }
        }
        zero_component_rays(&mut t, &mut rng, per_case * 4, 2.4);
        out.push(t.row);
    }

    // Box [-1, 1]³: lines parallel to a face at (1 ± ε) from the centre, along its edges.
    let boxed = Shape::Box(BoxShape {
        min: DVec3::splat(-1.0),
        max: DVec3::ONE,
    });
    let mut t = Tally {
        shape: &boxed,
        row: GrazingRow {
            shape: "box".into(),
            ..GrazingRow::default()
        },
    };
    for eps in EPSILONS {
        for s in signs {
            for _ in 0..per_case {
                let axis = (rng.uniform() * 3.0) as usize % 3;
                let mut o = DVec3::new(
                    rng.uniform() * 1.8 - 0.9,
                    rng.uniform() * 1.8 - 0.9,
                    rng.uniform() * 1.8 - 0.9,
                );
                o[axis] = 1.0 + s * eps;
                let other = (axis + 1 + (rng.uniform() * 2.0) as usize % 2) % 3;
                let mut d = DVec3::ZERO;
                d[other] = 1.0;
                o[other] = -5.0;
                t.ray(Ray::new(o, d), Some(s < 0.0));
            }
        }
    }
    zero_component_rays(&mut t, &mut rng, per_case * 4, 2.4);
    out.push(t.row);

    // Flat shapes hit at grazing angles (normal component of the direction down to 1e-12): they
    // must be hit inside and give finite hits.
    let tri = Shape::Triangle(Triangle {
        points: [DVec3::ZERO, DVec3::X, DVec3::Y],
    });
    let disc = Shape::Disc(Disc {
        center: DVec3::ZERO,
        normal: DVec3::Z,
        radius: 1.0,
        hole_radius: 0.0,
    });
    let square = Polygon::new(&[
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(-1.0, 1.0, 0.0),
        DVec3::new(-1.0, -1.0, 0.0),
    ])
    .map(Shape::Polygon)
    .expect("a square");
    let plane = Shape::Plane {
        normal: DVec3::Z,
        distance: 0.0,
    };
    // Each flat shape: points just inside and just outside an edge (a relative ε), approached from
    // random directions, and points well inside approached at the grazing slope ε.
    type EdgePoint = fn(f64, f64) -> DVec3;
    let tri_edge: EdgePoint = |u, off| {
        DVec3::X + (DVec3::Y - DVec3::X) * (0.1 + 0.8 * u) + DVec3::new(1.0, 1.0, 0.0) * off
    };
    let disc_edge: EdgePoint = |u, off| {
        let a = std::f64::consts::TAU * u;
        DVec3::new(a.cos(), a.sin(), 0.0) * (1.0 + off)
    };
    let square_edge: EdgePoint = |u, off| DVec3::new(1.0 + off, 1.8 * u - 0.9, 0.0);
    for (name, shape, inner, edge) in [
        ("triangle", &tri, 0.25, Some(tri_edge)),
        ("disc", &disc, 0.5, Some(disc_edge)),
        ("polygon", &square, 0.7, Some(square_edge)),
        ("plane", &plane, 0.7, None),
    ] {
        let mut t = Tally {
            shape,
            row: GrazingRow {
                shape: name.into(),
                ..GrazingRow::default()
            },
        };
        for eps in EPSILONS {
            for s in signs {
                for _ in 0..per_case {
                    if let Some(edge) = edge {
                        let target = edge(rng.uniform(), s * eps);
                        let mut d = rng.unit_vector();
                        if d.z.abs() < 0.05 {
                            d.z = 0.05;
                        }
                        let d = d.normalize();
                        t.ray(Ray::new(target - d * 2.0, d), Some(s < 0.0));
                    }
                    let target = DVec3::new(inner * rng.uniform(), inner * rng.uniform(), 0.0);
                    let h = horizontal(&mut rng);
                    let d = DVec3::new(h.x, h.z, -s * eps).normalize();
                    t.ray(Ray::new(target - d * 0.5, d), Some(true));
                }
            }
        }
        out.push(t.row);
    }

    out.push(degenerate_triangles(&mut rng, per_case));
    out
}

fn perpendicular_horizontal(d: DVec3) -> DVec3 {
    DVec3::new(-d.z, 0.0, d.x)
}

/// Degenerate and non-finite triangles, alone and in a mesh: no hit may be non-finite, and a
/// mesh keeps none of them.
fn degenerate_triangles(rng: &mut Rng, per_case: usize) -> GrazingRow {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let bad: Vec<[DVec3; 3]> = vec![
        [DVec3::ZERO, DVec3::ZERO, DVec3::ZERO],
        [DVec3::ZERO, DVec3::X, DVec3::X],
        [DVec3::ZERO, DVec3::X, DVec3::X * 2.0],
        [DVec3::ZERO, DVec3::X, DVec3::new(0.5, 1e-300, 0.0)],
        [DVec3::ZERO, DVec3::splat(nan), DVec3::Y],
        [DVec3::splat(nan), DVec3::splat(nan), DVec3::splat(nan)],
        [DVec3::ZERO, DVec3::new(inf, 0.0, 0.0), DVec3::Y],
        [
            DVec3::new(-inf, 0.0, 0.0),
            DVec3::new(inf, 0.0, 0.0),
            DVec3::Y,
        ],
        [
            DVec3::splat(1e300),
            DVec3::new(-1e300, 1e300, 0.0),
            DVec3::Y * 1e300,
        ],
        [DVec3::ZERO, DVec3::X * 1e-300, DVec3::Y * 1e-300],
    ];
    let mut row = GrazingRow {
        shape: "degenerate/NaN triangles".into(),
        ..GrazingRow::default()
    };
    let mut rays: Vec<Ray> = Vec::new();
    for _ in 0..per_case * 4 {
        let o = rng.unit_vector() * 3.0;
        rays.push(Ray::new(o, -o.normalize()));
    }
    for d in axis_directions() {
        rays.push(Ray::new(DVec3::new(0.25, 0.25, 0.0) - d * 3.0, d));
    }
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for p in &bad {
        let shape = Shape::Triangle(Triangle { points: *p });
        let smooth = Shape::SmoothTriangle(crate::render::shapes::SmoothTriangle {
            tri: Triangle { points: *p },
            normals: [DVec3::Z, DVec3::splat(nan), DVec3::ZERO],
        });
        for s in [&shape, &smooth] {
            let mut t = Tally {
                shape: s,
                row: GrazingRow::default(),
            };
            for r in &rays {
                t.ray(*r, None);
            }
            row.rays += t.row.rays;
            row.nan += t.row.nan;
        }
        let base = vertices.len() as u32;
        vertices.extend_from_slice(p);
        faces.push(MeshFace {
            vertices: [base, base + 1, base + 2],
            ..MeshFace::default()
        });
    }
    let mesh = MeshAccel::new(vertices, Vec::new(), Vec::new(), faces, None);
    // A kept face would be a triangle the mesh test could return as a (non-finite) hit.
    row.false_hits += mesh.len();
    for r in &rays {
        row.rays += 1;
        if let Some(h) = mesh.intersect(r, 0.0, f64::INFINITY) {
            row.false_hits += 1;
            if !hit_is_sane(&h) {
                row.nan += 1;
            }
        }
    }
    row
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn march_reference() {
        let s = Shape::Sphere(Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        });
        assert!(march_finds_inside(
            &s,
            &Ray::new(DVec3::new(0.0, 0.5, -3.0), DVec3::Z),
            100
        ));
        assert!(!march_finds_inside(
            &s,
            &Ray::new(DVec3::new(0.0, 1.5, -3.0), DVec3::Z),
            100
        ));
    }
}
