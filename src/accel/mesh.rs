//! Triangle meshes: shared vertices, index triples and their own BVH, with watertight queries.

use super::aabb::Aabb;
use super::build::BuildOptions;
use super::bvh::{AnyLeaf, Bvh, ClosestLeaf, Visit};
#[cfg(target_arch = "x86_64")]
use super::triangle::batch4_avx2;
use super::triangle::{RayPre, TriHit, intersect_triangle};
use glam::DVec3;

/// A mesh that cannot be built: an index triple names a vertex that does not exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("triangle {triangle} refers to vertex {index}, but the mesh has {vertices} vertices")]
pub struct MeshError {
    /// The offending triangle (in input order).
    pub triangle: usize,
    /// The out-of-range vertex index.
    pub index: u32,
    /// Number of vertices.
    pub vertices: usize,
}

/// A hit on a mesh, in the mesh's (object) space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshHit {
    /// Ray parameter.
    pub t: f64,
    /// Barycentric weight of the triangle's second vertex.
    pub u: f64,
    /// Barycentric weight of the triangle's third vertex.
    pub v: f64,
    /// The triangle, as its index in the triples the mesh was built from.
    pub triangle: u32,
    /// The geometric normal `(v1 - v0) × (v2 - v0)`, not normalised.
    pub normal: DVec3,
    /// The triangle's vertices (for refining the hit onto its plane).
    pub corners: [DVec3; 3],
}

/// A triangle mesh in object space with its own BVH. Instances share one mesh; see
/// [`super::Instance`].
#[derive(Clone, Debug)]
pub struct TriMesh {
    vertices: Vec<DVec3>,
    /// Index triples in BVH leaf order, so leaves index them directly.
    tris: Vec<[u32; 3]>,
    /// `ids[slot]`: the input index of the triangle at leaf slot `slot`.
    ids: Vec<u32>,
    bvh: Bvh,
}

impl TriMesh {
    /// Builds a mesh from vertices and index triples (object space).
    pub fn new(vertices: Vec<DVec3>, triangles: &[[u32; 3]]) -> Result<TriMesh, MeshError> {
        TriMesh::from_triangles(vertices, triangles.to_vec())
    }

    /// [`TriMesh::new`] taking the triples by value, so that no copy of them outlives the build.
    pub fn from_triangles(
        vertices: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
    ) -> Result<TriMesh, MeshError> {
        TriMesh::with_options(vertices, triangles, BuildOptions::default())
    }

    /// [`TriMesh::from_triangles`] with leaves of at most `max_leaf` triangles (for measuring).
    #[doc(hidden)]
    pub fn with_leaf(
        vertices: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        max_leaf: usize,
    ) -> Result<TriMesh, MeshError> {
        let options = BuildOptions {
            max_leaf,
            ..BuildOptions::default()
        };
        TriMesh::with_options(vertices, triangles, options)
    }

    /// [`TriMesh::from_triangles`] with the given build choices (for measuring).
    #[doc(hidden)]
    pub fn with_options(
        vertices: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        options: BuildOptions,
    ) -> Result<TriMesh, MeshError> {
        let n = vertices.len();
        for (triangle, t) in triangles.iter().enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i as usize >= n) {
                return Err(MeshError {
                    triangle,
                    index,
                    vertices: n,
                });
            }
        }
        let tri_bounds = |i: usize| {
            let [a, b, c] = triangles[i].map(|k| vertices[k as usize]);
            Aabb::new(a.min(b).min(c), a.max(b).max(c))
        };
        let mut bvh = Bvh::build_fn(triangles.len(), &tri_bounds, options);
        let ids = bvh.take_order();
        let tris = ids.iter().map(|&i| triangles[i as usize]).collect();
        drop(triangles);
        Ok(TriMesh {
            vertices,
            tris,
            ids,
            bvh,
        })
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.tris.len()
    }

    /// Whether the mesh has no triangle.
    pub fn is_empty(&self) -> bool {
        self.tris.is_empty()
    }

    /// The vertices, as given.
    pub fn vertices(&self) -> &[DVec3] {
        &self.vertices
    }

    /// Object-space box of all triangles (`None` for an empty mesh).
    pub fn bounds(&self) -> Option<Aabb> {
        self.bvh.bounds()
    }

    /// Bytes held by the mesh: vertices, triangles, the triangle order and the BVH.
    pub fn memory_bytes(&self) -> usize {
        self.vertices.capacity() * size_of::<DVec3>()
            + self.tris.capacity() * 12
            + self.ids.capacity() * 4
            + self.bvh.memory_bytes()
    }

    /// The mesh's BVH (for measurements).
    #[doc(hidden)]
    pub fn bvh(&self) -> &Bvh {
        &self.bvh
    }

    #[inline(always)]
    fn corners(&self, slot: u32) -> [DVec3; 3] {
        let [a, b, c] = self.tris[slot as usize];
        let v = &self.vertices;
        [v[a as usize], v[b as usize], v[c as usize]]
    }

    /// The closest hit of the ray of `pre` in `(t_min, t_max)`. `t_min` must not be negative.
    #[inline]
    pub fn closest(&self, pre: &RayPre, t_min: f64, t_max: f64) -> Option<MeshHit> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.closest_avx2(pre, t_min, t_max) };
        }
        self.closest_portable(pre, t_min, t_max)
    }

    /// [`TriMesh::closest`] with the triangles of a leaf tested four at a time. The same hit as
    /// the portable loop: each lane's test is bit-identical to the scalar one, and lanes are
    /// taken in slot order with the same strict `t < t_max` rule.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    unsafe fn closest_avx2(&self, pre: &RayPre, t_min: f64, t_max: f64) -> Option<MeshHit> {
        let mut leaf = ClosestAvx2 {
            mesh: self,
            pre,
            t_min,
            best: None,
        };
        self.bvh.closest_slots(&pre.boxes, t_min, t_max, &mut leaf);
        leaf.best.map(|(h, slot)| self.hit_of(h, slot))
    }

    #[inline(always)]
    fn hit_of(&self, h: TriHit, slot: u32) -> MeshHit {
        let [a, b, c] = self.corners(slot);
        MeshHit {
            t: h.t,
            u: h.u,
            v: h.v,
            triangle: self.ids[slot as usize],
            normal: (b - a).cross(c - a),
            corners: [a, b, c],
        }
    }

    /// [`TriMesh::closest`] one triangle at a time (any CPU).
    #[doc(hidden)]
    pub fn closest_portable(&self, pre: &RayPre, t_min: f64, t_max: f64) -> Option<MeshHit> {
        let mut best = None;
        self.bvh.closest_slots(
            &pre.boxes,
            t_min,
            t_max,
            Visit(|start: u32, count: u32, t_max: f64| {
                let mut t_max = t_max;
                let mut found = false;
                for slot in start..start + count {
                    let [a, b, c] = self.corners(slot);
                    if let Some(h) = intersect_triangle(pre, a, b, c, t_min, t_max) {
                        t_max = h.t;
                        best = Some((h, slot));
                        found = true;
                    }
                }
                found.then_some(t_max)
            }),
        );
        best.map(|(h, slot)| self.hit_of(h, slot))
    }

    /// Whether the ray of `pre` hits any triangle in `(t_min, t_max)` (shadow rays).
    #[inline]
    pub fn any(&self, pre: &RayPre, t_min: f64, t_max: f64) -> bool {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.any_avx2(pre, t_min, t_max) };
        }
        self.any_portable(pre, t_min, t_max)
    }

    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    unsafe fn any_avx2(&self, pre: &RayPre, t_min: f64, t_max: f64) -> bool {
        let leaf = AnyAvx2 {
            mesh: self,
            pre,
            t_min,
            t_max,
        };
        self.bvh.any_slots(&pre.boxes, t_min, t_max, leaf)
    }

    /// [`TriMesh::any`] one triangle at a time (any CPU).
    #[doc(hidden)]
    pub fn any_portable(&self, pre: &RayPre, t_min: f64, t_max: f64) -> bool {
        self.bvh.any_slots(
            &pre.boxes,
            t_min,
            t_max,
            Visit(|start: u32, count: u32| {
                (start..start + count).any(|slot| {
                    let [a, b, c] = self.corners(slot);
                    intersect_triangle(pre, a, b, c, t_min, t_max).is_some()
                })
            }),
        )
    }

    /// How many triangles the ray of `pre` crosses in `(t_min, t_max)`, counting every triangle
    /// (inside tests by crossing parity). `t_min` must not be negative.
    pub fn count_hits(&self, pre: &RayPre, t_min: f64, t_max: f64) -> usize {
        let mut count = 0;
        self.bvh.closest_slots(
            &pre.boxes,
            t_min,
            t_max,
            Visit(|start: u32, count_in_leaf: u32, _| {
                for slot in start..start + count_in_leaf {
                    let [a, b, c] = self.corners(slot);
                    if intersect_triangle(pre, a, b, c, t_min, t_max).is_some() {
                        count += 1;
                    }
                }
                None
            }),
        );
        count
    }
}

/// The AVX2 leaf test of [`TriMesh::closest`]: up to four triangles at a time, the closest hit so
/// far in `best` as (hit, slot). Only made where the CPU has AVX2.
#[cfg(target_arch = "x86_64")]
struct ClosestAvx2<'a> {
    mesh: &'a TriMesh,
    pre: &'a RayPre,
    t_min: f64,
    best: Option<(TriHit, u32)>,
}

#[cfg(target_arch = "x86_64")]
impl ClosestLeaf for &mut ClosestAvx2<'_> {
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32, t_max: f64) -> Option<f64> {
        let (mesh, pre, t_min) = (self.mesh, self.pre, self.t_min);
        let mut t_max = t_max;
        let mut found = false;
        let end = start + count;
        let mut first = start;
        while first < end {
            let last = end.min(first + 4);
            let tris = &mesh.tris[first as usize..last as usize];
            // SAFETY: a ClosestAvx2 exists only where the CPU has AVX2; 1 to 4 triples whose
            // indices were checked against the vertices when the mesh was built.
            let b = unsafe { batch4_avx2(pre, &mesh.vertices, tris, t_min, t_max) };
            let mut lanes = b.hit | b.exact;
            while lanes != 0 {
                let lane = lanes.trailing_zeros();
                lanes &= lanes - 1;
                let slot = first + lane;
                let h = if b.exact & (1 << lane) != 0 {
                    let [a, b, c] = mesh.corners(slot);
                    intersect_triangle(pre, a, b, c, t_min, t_max)
                } else {
                    Some(b.get(lane as usize))
                };
                if let Some(h) = h
                    && h.t < t_max
                {
                    t_max = h.t;
                    self.best = Some((h, slot));
                    found = true;
                }
            }
            first = last;
        }
        found.then_some(t_max)
    }
}

/// The AVX2 leaf test of [`TriMesh::any`]. Only made where the CPU has AVX2.
#[cfg(target_arch = "x86_64")]
struct AnyAvx2<'a> {
    mesh: &'a TriMesh,
    pre: &'a RayPre,
    t_min: f64,
    t_max: f64,
}

#[cfg(target_arch = "x86_64")]
impl AnyLeaf for AnyAvx2<'_> {
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32) -> bool {
        let (mesh, pre) = (self.mesh, self.pre);
        let end = start + count;
        let mut first = start;
        while first < end {
            let last = end.min(first + 4);
            let tris = &mesh.tris[first as usize..last as usize];
            // SAFETY: as in ClosestAvx2.
            let b = unsafe { batch4_avx2(pre, &mesh.vertices, tris, self.t_min, self.t_max) };
            if b.hit != 0 {
                return true;
            }
            let mut lanes = b.exact;
            while lanes != 0 {
                let slot = first + lanes.trailing_zeros();
                lanes &= lanes - 1;
                let [a, b, c] = mesh.corners(slot);
                if intersect_triangle(pre, a, b, c, self.t_min, self.t_max).is_some() {
                    return true;
                }
            }
            first = last;
        }
        false
    }
}
