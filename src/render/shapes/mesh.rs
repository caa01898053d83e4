//! Triangle meshes (mesh and mesh2) with their own BVH, shared between instances.

use glam::{DVec2, DVec3};

use super::ShapeHit;
use super::triangle::watertight;
use crate::render::bvh::Bvh;
use crate::render::ray::{Aabb, Ray};

/// One mesh triangle in object space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshTriangle {
    pub points: [DVec3; 3],
    pub normals: Option<[DVec3; 3]>,
    pub uvs: Option<[DVec2; 3]>,
    /// Texture slot of the mesh (mapped per instance).
    pub texture: Option<u32>,
}

/// A mesh ready for tracing.
#[derive(Debug, Clone, Default)]
pub struct MeshAccel {
    pub triangles: Vec<MeshTriangle>,
    pub inside_vector: Option<DVec3>,
    bvh: Bvh,
    bounds: Option<Aabb>,
}

impl PartialEq for MeshAccel {
    fn eq(&self, other: &MeshAccel) -> bool {
        std::ptr::eq(self, other)
    }
}

impl MeshAccel {
    /// Builds the BVH (degenerate triangles are dropped).
    pub fn new(triangles: Vec<MeshTriangle>, inside_vector: Option<DVec3>) -> MeshAccel {
        let triangles: Vec<MeshTriangle> = triangles
            .into_iter()
            .filter(|t| {
                let n = (t.points[1] - t.points[0]).cross(t.points[2] - t.points[0]);
                n.length_squared() > 0.0 && n.is_finite()
            })
            .collect();
        let boxes: Vec<Aabb> = triangles
            .iter()
            .map(|t| Aabb::from_points(t.points))
            .collect();
        let bounds = boxes.iter().copied().reduce(Aabb::union);
        MeshAccel {
            bvh: Bvh::build(&boxes),
            triangles,
            inside_vector: inside_vector.filter(|v| v.length_squared() > 0.0),
            bounds,
        }
    }

    /// Bounds (a point at the origin for an empty mesh).
    pub fn bounds(&self) -> Aabb {
        self.bounds.unwrap_or(Aabb::new(DVec3::ZERO, DVec3::ZERO))
    }

    /// Nearest hit in `(tmin, tmax)`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let mut best: Option<(f64, u32, [f64; 3])> = None;
        let mut limit = tmax;
        self.bvh.traverse(ray, &mut limit, |i, limit| {
            if let Some((t, b)) = watertight(&self.triangles[i as usize].points, ray, tmin, *limit)
            {
                *limit = t;
                best = Some((t, i, b));
            }
            false
        });
        let (t, i, b) = best?;
        let tri = &self.triangles[i as usize];
        let mut normal = (tri.points[1] - tri.points[0]).cross(tri.points[2] - tri.points[0]);
        let mut shading = None;
        if let Some(n) = tri.normals {
            let s = n[0] * b[0] + n[1] * b[1] + n[2] * b[2];
            if s.length_squared() > 0.0 && s.is_finite() {
                if s.dot(normal) < 0.0 {
                    normal = -normal;
                }
                shading = Some(s);
            }
        }
        let uv = match tri.uvs {
            Some(uv) => uv[0] * b[0] + uv[1] * b[1] + uv[2] * b[2],
            None => DVec2::new(b[1], b[2]),
        };
        Some(ShapeHit {
            t,
            normal,
            shading,
            uv,
            face_texture: tri.texture,
        })
    }

    /// With an `inside_vector`: odd number of crossings along it; without: never inside.
    pub fn inside(&self, p: DVec3) -> bool {
        let Some(v) = self.inside_vector else {
            return false;
        };
        let ray = Ray::new(p, v);
        let mut count = 0u32;
        let mut limit = f64::INFINITY;
        self.bvh.traverse(&ray, &mut limit, |i, _| {
            if watertight(&self.triangles[i as usize].points, &ray, 0.0, f64::INFINITY).is_some() {
                count += 1;
            }
            false
        });
        count % 2 == 1
    }
}
