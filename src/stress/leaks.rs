//! Figure group 1, leaks: rays from inside closed meshes through every vertex, every edge midpoint
//! and many random directions, at several scales and far from the origin. Every such ray must hit
//! the mesh; a miss is a leak. The rays go through the renderer's own mesh code
//! ([`MeshAccel::intersect`]: the 4-wide BVH with conservative slabs and the watertight test).

use glam::DVec3;
use rayon::prelude::*;

use super::Rng;
use super::meshes::TestMesh;
use crate::render::ray::Ray;
use crate::render::shapes::{MeshAccel, MeshFace};

/// One placement of a mesh: `p · scale + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub scale: f64,
    pub offset: f64,
}

/// The placements of the figures: scales 1e-4 … 1e4 at the origin, and scale 1 moved to 1e5.
pub fn placements() -> Vec<Placement> {
    let mut v: Vec<Placement> = (-4..=4)
        .map(|k| Placement {
            scale: 10f64.powi(k),
            offset: 0.0,
        })
        .collect();
    v.push(Placement {
        scale: 1.0,
        offset: 1e5,
    });
    v
}

/// Misses of one mesh at one placement.
#[derive(Debug, Clone, PartialEq)]
pub struct LeakRow {
    pub mesh: String,
    pub triangles: usize,
    pub placement: Placement,
    pub vertex_rays: usize,
    pub vertex_misses: usize,
    pub edge_rays: usize,
    pub edge_misses: usize,
    pub random_rays: usize,
    pub random_misses: usize,
}

impl LeakRow {
    /// All misses.
    pub fn misses(&self) -> usize {
        self.vertex_misses + self.edge_misses + self.random_misses
    }
}

/// Counts the leaks of `mesh` at each placement, with `random` random rays per placement.
pub fn measure(
    name: &str,
    mesh: &TestMesh,
    placements: &[Placement],
    random: usize,
) -> Vec<LeakRow> {
    let edges = mesh.edge_midpoints();
    // Random rays: an inside point and a direction, the same for every placement.
    let mut rng = Rng::new(0x1EA4_5EED);
    let random_rays: Vec<(DVec3, DVec3)> = (0..random)
        .map(|_| (mesh.inside_point(rng.uniform()), rng.unit_vector()))
        .collect();
    placements
        .iter()
        .map(|&pl| {
            let place = |p: DVec3| p * pl.scale + DVec3::splat(pl.offset);
            let vertices: Vec<DVec3> = mesh.vertices.iter().map(|&p| place(p)).collect();
            let faces = mesh.triangles.iter().map(|&t| MeshFace {
                vertices: t,
                ..MeshFace::default()
            });
            let accel = MeshAccel::new(vertices, Vec::new(), Vec::new(), faces, None);
            let misses_towards = |targets: &[DVec3]| {
                targets
                    .par_iter()
                    .filter(|&&target| {
                        let origin = place(mesh.inside_point_for(target));
                        let ray = Ray::new(origin, place(target) - origin);
                        accel.intersect(&ray, 0.0, f64::INFINITY).is_none()
                    })
                    .count()
            };
            let random_misses = random_rays
                .par_iter()
                .filter(|(o, d)| {
                    let ray = Ray::new(place(*o), *d);
                    accel.intersect(&ray, 0.0, f64::INFINITY).is_none()
                })
                .count();
            LeakRow {
                mesh: name.to_string(),
                triangles: accel.len(),
                placement: pl,
                vertex_rays: mesh.vertices.len(),
                vertex_misses: misses_towards(&mesh.vertices),
                edge_rays: edges.len(),
                edge_misses: misses_towards(&edges),
                random_rays: random,
                random_misses,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stress::meshes::{torus, uv_sphere};

    #[test]
    fn small_meshes_do_not_leak() {
        let pl = placements();
        for (name, mesh) in [
            ("sphere", uv_sphere(8, 12)),
            ("torus", torus(1.0, 0.4, 12, 8)),
        ] {
            for row in measure(name, &mesh, &pl, 200) {
                assert_eq!(row.misses(), 0, "{row:?}");
                assert!(row.vertex_rays > 0 && row.edge_rays > row.vertex_rays);
            }
        }
    }
}
