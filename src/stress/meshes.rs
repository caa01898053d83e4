//! Closed test meshes for the leak figures: a latitude/longitude sphere (long thin triangles and
//! high-valence poles, the hard case for triangle tests) and a torus, both as plain vertex and
//! index lists, with a point inside the solid for each ray target.

use glam::DVec3;

/// A closed triangle mesh.
#[derive(Debug, Clone)]
pub struct TestMesh {
    pub vertices: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
    /// Which solid it bounds (for the inside point of a ray).
    pub kind: MeshKind,
}

/// The solid a [`TestMesh`] bounds, in its own (unscaled) space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeshKind {
    /// Unit sphere at the origin.
    Sphere,
    /// Torus around the y axis.
    Torus { major: f64, minor: f64 },
}

/// `(cos, sin)` of `k / n` of a full turn, exact at the quarter turns (so that meridians and the
/// equator lie exactly in coordinate planes, where camera rays in the image's centre row and column
/// run exactly along them).
fn turn(k: u32, n: u32) -> (f64, f64) {
    let k = k % n;
    if (4 * k).is_multiple_of(n) {
        return match 4 * k / n {
            0 => (1.0, 0.0),
            1 => (0.0, 1.0),
            2 => (-1.0, 0.0),
            _ => (0.0, -1.0),
        };
    }
    let a = std::f64::consts::TAU * k as f64 / n as f64;
    (a.cos(), a.sin())
}

/// A unit latitude/longitude sphere: `rings` bands of `segs` quads (two triangles each), fans at
/// the poles; `2·segs·(rings−1)` triangles.
pub fn uv_sphere(rings: u32, segs: u32) -> TestMesh {
    let rings = rings.max(2);
    let segs = segs.max(3);
    let mut v = vec![DVec3::Y, -DVec3::Y];
    for i in 1..rings {
        // Polar angle i/rings of a half turn = 2i/(2·rings) of a full one.
        let (c, s) = turn(i, 2 * rings);
        for j in 0..segs {
            let (cp, sp) = turn(j, segs);
            v.push(DVec3::new(s * cp, c, s * sp));
        }
    }
    let ring = |i: u32, j: u32| 2 + (i - 1) * segs + (j % segs);
    let mut f = Vec::with_capacity((2 * segs * (rings - 1)) as usize);
    for j in 0..segs {
        f.push([0, ring(1, j + 1), ring(1, j)]);
        f.push([1, ring(rings - 1, j), ring(rings - 1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segs {
            let (a, b, c, d) = (
                ring(i, j),
                ring(i, j + 1),
                ring(i + 1, j),
                ring(i + 1, j + 1),
            );
            f.push([a, b, d]);
            f.push([a, d, c]);
        }
    }
    TestMesh {
        vertices: v,
        triangles: f,
        kind: MeshKind::Sphere,
    }
}

/// A torus around the y axis: `n` steps around the axis, `m` around the tube; `2·n·m` triangles.
pub fn torus(major: f64, minor: f64, n: u32, m: u32) -> TestMesh {
    let (n, m) = (n.max(3), m.max(3));
    let mut v = Vec::with_capacity((n * m) as usize);
    for i in 0..n {
        let (cu, su) = turn(i, n);
        for j in 0..m {
            let (cv, sv) = turn(j, m);
            let r = major + minor * cv;
            v.push(DVec3::new(r * cu, minor * sv, r * su));
        }
    }
    let at = |i: u32, j: u32| (i % n) * m + (j % m);
    let mut f = Vec::with_capacity((2 * n * m) as usize);
    for i in 0..n {
        for j in 0..m {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
            f.push([a, b, d]);
            f.push([a, d, c]);
        }
    }
    TestMesh {
        vertices: v,
        triangles: f,
        kind: MeshKind::Torus { major, minor },
    }
}

impl TestMesh {
    /// A point inside the solid from which `target` (on or near the surface) is seen along a ray
    /// that stays inside until it meets the surface there: the centre of the sphere, or the point of
    /// the torus's core circle in the target's meridian plane.
    pub fn inside_point_for(&self, target: DVec3) -> DVec3 {
        match self.kind {
            MeshKind::Sphere => DVec3::ZERO,
            MeshKind::Torus { major, .. } => core_point(major, target.x, target.z),
        }
    }

    /// A point inside the solid from a parameter in [0, 1) (origins of the random rays).
    pub fn inside_point(&self, u: f64) -> DVec3 {
        match self.kind {
            MeshKind::Sphere => DVec3::ZERO,
            MeshKind::Torus { major, .. } => {
                let a = std::f64::consts::TAU * u;
                core_point(major, a.cos(), a.sin())
            }
        }
    }

    /// Midpoints of every edge (each shared edge once).
    pub fn edge_midpoints(&self) -> Vec<DVec3> {
        let mut edges: Vec<(u32, u32)> = self
            .triangles
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .map(|(a, b)| (a.min(b), a.max(b)))
            .collect();
        edges.sort_unstable();
        edges.dedup();
        edges
            .into_iter()
            .map(|(a, b)| (self.vertices[a as usize] + self.vertices[b as usize]) * 0.5)
            .collect()
    }
}

/// The point of the core circle of radius `major` in the direction `(x, z)` (any point for the axis).
fn core_point(major: f64, x: f64, z: f64) -> DVec3 {
    let len = (x * x + z * z).sqrt();
    if len > 0.0 {
        DVec3::new(x / len * major, 0.0, z / len * major)
    } else {
        DVec3::new(major, 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meshes_are_closed() {
        // Every edge of a closed 2-manifold is shared by exactly two triangles.
        for mesh in [uv_sphere(6, 8), torus(1.0, 0.3, 8, 6)] {
            let mut count = std::collections::HashMap::new();
            for t in &mesh.triangles {
                for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            assert!(count.values().all(|&c| c == 2), "{:?}", mesh.kind);
        }
        assert_eq!(uv_sphere(6, 8).triangles.len(), 2 * 8 * 5);
        assert_eq!(torus(1.0, 0.3, 8, 6).triangles.len(), 2 * 8 * 6);
    }
}
