//! Triangle meshes: corners in leaf order, four to a block, their own BVH, watertight queries.

use super::aabb::Aabb;
use super::build::BuildOptions;
#[cfg(target_arch = "x86_64")]
use super::bvh::BatchLeaf;
use super::bvh::{AnyLeaf, Bvh, ClosestLeaf, Visit};
#[cfg(target_arch = "x86_64")]
use super::triangle::block4_avx2;
use super::triangle::{RayPre, TriBlock, TriHit, intersect_triangle};
use glam::DVec3;
use rayon::prelude::*;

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
///
/// The triangles' corners are stored in leaf order, four to a [`TriBlock`], and no leaf of up
/// to four triangles straddles two blocks (see [`block_layout`]): a leaf's test is one block's
/// loads, with no index triples to follow.
#[derive(Clone, Debug)]
pub struct TriMesh {
    /// Slot `s` is lane `s % 4` of block `s / 4`.
    blocks: Vec<TriBlock>,
    /// `ids[slot]`: the input index of the triangle at slot `slot` ([`GAP`] for a gap).
    ids: Vec<u32>,
    /// Number of triangles.
    len: usize,
    bvh: Bvh,
}

/// Rays per call of [`TriMesh::closest_batch_avx2`] (their hits so far are kept on the stack).
#[cfg(target_arch = "x86_64")]
const BATCH: usize = 256;

/// The id of a slot no triangle uses.
const GAP: u32 = u32::MAX;

/// Blocks that a leaf may still join in [`block_layout`]: the last few opened, so that leaves
/// sharing a block are near each other in the tree.
const OPEN_BLOCKS: usize = 8;

/// Where each leaf starts once leaves are laid out in blocks of four, none of up to four
/// triangles straddling two blocks: taken in slot order, each leaf goes into the fullest of the
/// last [`OPEN_BLOCKS`] blocks it fits in, or starts a new one (a leaf of more than four starts
/// whole blocks of its own). Returns the new starts and the number of slots, a multiple of four.
fn block_layout(leaves: &[(u32, u32)]) -> (Vec<u32>, usize) {
    let mut starts = Vec::with_capacity(leaves.len());
    // (block, lanes used) of the open blocks, oldest first.
    let mut open: Vec<(u32, u32)> = Vec::with_capacity(OPEN_BLOCKS + 1);
    let mut blocks = 0u32;
    for &(_, count) in leaves {
        if count > 4 {
            starts.push(4 * blocks);
            blocks += count.div_ceil(4);
            continue;
        }
        let fit = open
            .iter_mut()
            .filter(|o| o.1 + count <= 4)
            .max_by_key(|o| o.1);
        if let Some(o) = fit {
            starts.push(4 * o.0 + o.1);
            o.1 += count;
        } else {
            starts.push(4 * blocks);
            open.push((blocks, count));
            blocks += 1;
            if open.len() > OPEN_BLOCKS {
                open.remove(0);
            }
        }
        open.retain(|o| o.1 < 4);
    }
    (starts, 4 * blocks as usize)
}

impl TriMesh {
    /// Builds a mesh from vertices and index triples (object space). Neither is kept: the mesh
    /// holds its own copy of the corners, so both may be borrowed.
    pub fn new(
        vertices: impl AsRef<[DVec3]>,
        triangles: &[[u32; 3]],
    ) -> Result<TriMesh, MeshError> {
        TriMesh::build(vertices.as_ref(), triangles, BuildOptions::default())
    }

    /// [`TriMesh::new`] on the triples `0..count` that `triple` returns, with no list of them
    /// made (for a caller whose triples are computed, or a subset of a bigger list).
    pub fn from_fn(
        vertices: &[DVec3],
        count: usize,
        triple: &(impl Fn(usize) -> [u32; 3] + Sync),
    ) -> Result<TriMesh, MeshError> {
        TriMesh::build_fn(vertices, count, triple, BuildOptions::default())
    }

    /// [`TriMesh::new`] taking the triples by value (they are freed when the build ends).
    pub fn from_triangles(
        vertices: impl AsRef<[DVec3]>,
        triangles: Vec<[u32; 3]>,
    ) -> Result<TriMesh, MeshError> {
        TriMesh::build(vertices.as_ref(), &triangles, BuildOptions::default())
    }

    /// [`TriMesh::from_triangles`] with leaves of at most `max_leaf` triangles (for measuring).
    #[doc(hidden)]
    pub fn with_leaf(
        vertices: impl AsRef<[DVec3]>,
        triangles: Vec<[u32; 3]>,
        max_leaf: usize,
    ) -> Result<TriMesh, MeshError> {
        let options = BuildOptions {
            max_leaf,
            ..BuildOptions::default()
        };
        TriMesh::build(vertices.as_ref(), &triangles, options)
    }

    /// [`TriMesh::from_triangles`] with the given build choices (for measuring).
    #[doc(hidden)]
    pub fn with_options(
        vertices: impl AsRef<[DVec3]>,
        triangles: impl AsRef<[[u32; 3]]>,
        options: BuildOptions,
    ) -> Result<TriMesh, MeshError> {
        TriMesh::build(vertices.as_ref(), triangles.as_ref(), options)
    }

    /// The build. Memory matters here (the peak of a big mesh's render is this function's): the
    /// ids are filled from the BVH's order, which is freed before the blocks are allocated,
    /// and the leaves' new starts are looked up in the sorted leaf list rather than in a table
    /// over all slots.
    fn build(
        vertices: &[DVec3],
        triangles: &[[u32; 3]],
        options: BuildOptions,
    ) -> Result<TriMesh, MeshError> {
        TriMesh::build_fn(vertices, triangles.len(), &|i| triangles[i], options)
    }

    /// [`TriMesh::build`] on the triples `triple(0..count)`.
    fn build_fn(
        vertices: &[DVec3],
        count: usize,
        triple: &(impl Fn(usize) -> [u32; 3] + Sync),
        options: BuildOptions,
    ) -> Result<TriMesh, MeshError> {
        let n = vertices.len();
        for (triangle, t) in (0..count).map(triple).enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i as usize >= n) {
                return Err(MeshError {
                    triangle,
                    index,
                    vertices: n,
                });
            }
        }
        let tri_bounds = |i: usize| {
            let [a, b, c] = triple(i).map(|k| vertices[k as usize]);
            Aabb::new(a.min(b).min(c), a.max(b).max(c))
        };
        let mut bvh = Bvh::build_fn(count, &tri_bounds, options);
        bvh.allow_fused();
        let order = bvh.take_order();
        let leaves = bvh.leaf_ranges();
        let (starts, slots) = block_layout(&leaves);
        let mut ids = vec![GAP; slots];
        for (&(start, count), &to) in leaves.iter().zip(&starts) {
            let (start, to, count) = (start as usize, to as usize, count as usize);
            ids[to..to + count].copy_from_slice(&order[start..start + count]);
        }
        drop(order);
        // In parallel (each block depends only on its own ids), into an exactly sized vector.
        let mut blocks = Vec::new();
        ids.par_chunks_exact(4)
            .with_min_len(4096)
            .map(|lanes| {
                let mut block = TriBlock::default();
                for (lane, &id) in lanes.iter().enumerate() {
                    if id != GAP {
                        block.set(lane, triple(id as usize).map(|k| vertices[k as usize]));
                    }
                }
                block
            })
            .collect_into_vec(&mut blocks);
        // Leaves are sorted by start and no two share one.
        bvh.move_leaves(|start| {
            let i = leaves.partition_point(|l| l.0 < start);
            starts[i]
        });
        Ok(TriMesh {
            blocks,
            ids,
            len: count,
            bvh,
        })
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the mesh has no triangle.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Object-space box of all triangles (`None` for an empty mesh).
    pub fn bounds(&self) -> Option<Aabb> {
        self.bvh.bounds()
    }

    /// Bytes held by the mesh: the triangles' corners, their ids and the BVH.
    pub fn memory_bytes(&self) -> usize {
        self.blocks.capacity() * size_of::<TriBlock>()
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
        self.blocks[slot as usize / 4].corners(slot as usize % 4)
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

    /// [`TriMesh::closest`] for each ray of `pres`: `out[i]` is the closest hit of `pres[i]`,
    /// exactly the single-ray answer. Coherent rays (a tile of camera rays) are traced in
    /// packets of four that share one walk of the tree (see `bvh::stream`): consecutive rays
    /// of `pres` should be neighbours. `out` must be as long as `pres`.
    pub fn closest_batch(
        &self,
        pres: &[RayPre],
        t_min: f64,
        t_max: f64,
        out: &mut [Option<MeshHit>],
    ) {
        self.closest_batch_by(pres, t_min, |_| t_max, out);
    }

    /// [`TriMesh::closest_batch`] with a bound per ray: `out[i]` is
    /// `self.closest(&pres[i], t_min, t_max[i])` (a scene's nearest hit so far, from the
    /// objects tested before the mesh). `t_max` and `out` must be as long as `pres`.
    pub fn closest_batch_within(
        &self,
        pres: &[RayPre],
        t_min: f64,
        t_max: &[f64],
        out: &mut [Option<MeshHit>],
    ) {
        assert_eq!(pres.len(), t_max.len(), "one bound per ray");
        self.closest_batch_by(pres, t_min, |i| t_max[i], out);
    }

    /// [`TriMesh::closest_batch_within`] with ray `i`'s bound `t_max(i)`.
    #[inline(always)]
    fn closest_batch_by(
        &self,
        pres: &[RayPre],
        t_min: f64,
        t_max: impl Fn(usize) -> f64 + Copy,
        out: &mut [Option<MeshHit>],
    ) {
        assert_eq!(pres.len(), out.len(), "one answer per ray");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            for (k, (pres, out)) in pres.chunks(BATCH).zip(out.chunks_mut(BATCH)).enumerate() {
                let base = k * BATCH;
                // SAFETY: the CPU has AVX2.
                unsafe { self.closest_batch_avx2(pres, t_min, |i| t_max(base + i), out) };
            }
            return;
        }
        for (i, (pre, out)) in pres.iter().zip(out).enumerate() {
            *out = self.closest_portable(pre, t_min, t_max(i));
        }
    }

    /// [`TriMesh::closest_batch_by`] for at most [`BATCH`] rays.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[cfg(target_arch = "x86_64")]
    unsafe fn closest_batch_avx2(
        &self,
        pres: &[RayPre],
        t_min: f64,
        t_max: impl Fn(usize) -> f64,
        out: &mut [Option<MeshHit>],
    ) {
        let mut best = [None; BATCH];
        let best = &mut best[..pres.len()];
        let mut leaf = ClosestBatchAvx2 {
            mesh: self,
            pres,
            t_min,
            best,
        };
        self.bvh
            .closest_slots_batch(pres.len(), |i| pres[i].boxes, t_min, t_max, &mut leaf);
        for (o, b) in out.iter_mut().zip(leaf.best.iter()) {
            *o = b.map(|(h, slot)| self.hit_of(h, slot));
        }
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

    /// What the closest-hit query of the ray of `pre` visits, for measurements: the leaves, the
    /// triangles in them, and the blocks of four they span.
    #[doc(hidden)]
    pub fn closest_visits(&self, pre: &RayPre, t_min: f64, t_max: f64) -> [u32; 3] {
        let mut n = [0u32; 3];
        self.bvh.closest_slots(
            &pre.boxes,
            t_min,
            t_max,
            Visit(|start: u32, count: u32, t_max: f64| {
                n[0] += 1;
                n[1] += count;
                n[2] += (start + count - 1) / 4 - start / 4 + 1;
                let mut t_max = t_max;
                let mut found = false;
                for slot in start..start + count {
                    let [a, b, c] = self.corners(slot);
                    if let Some(h) = intersect_triangle(pre, a, b, c, t_min, t_max) {
                        t_max = h.t;
                        found = true;
                    }
                }
                found.then_some(t_max)
            }),
        );
        n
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
        // SAFETY: a ClosestAvx2 exists only where the CPU has AVX2.
        unsafe {
            closest_leaf_avx2(
                self.mesh,
                self.pre,
                self.t_min,
                start,
                count,
                t_max,
                &mut self.best,
            )
        }
    }
}

/// The AVX2 leaf test of [`TriMesh::closest`] for slots `start..start + count`: the new `t_max`
/// when a triangle there is hit closer than `t_max`, with the hit and its slot in `best`.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn closest_leaf_avx2(
    mesh: &TriMesh,
    pre: &RayPre,
    t_min: f64,
    start: u32,
    count: u32,
    t_max: f64,
    best: &mut Option<(TriHit, u32)>,
) -> Option<f64> {
    let mut t_max = t_max;
    let mut found = false;
    let end = start + count;
    let mut first = start;
    while first < end {
        let (block, lane0) = (first / 4, first % 4);
        let last = end.min(4 * block + 4);
        let lanes = ((1 << (last - first)) - 1) << lane0;
        // SAFETY: the caller's CPU has AVX2.
        let b = unsafe { block4_avx2(pre, &mesh.blocks[block as usize], lanes, t_min, t_max) };
        if b.exact == 0 {
            // The usual case: the lanes in `hit` are all below `t_max`, and the slot-order
            // loop below would keep the first of those with the least `t`.
            if b.hit != 0 {
                let lane = b.first_nearest();
                let h = b.get(lane as usize);
                t_max = h.t;
                *best = Some((h, 4 * block + lane));
                found = true;
            }
            first = last;
            continue;
        }
        let mut lanes = b.hit | b.exact;
        while lanes != 0 {
            let lane = lanes.trailing_zeros();
            lanes &= lanes - 1;
            let slot = 4 * block + lane;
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
                *best = Some((h, slot));
                found = true;
            }
        }
        first = last;
    }
    found.then_some(t_max)
}

/// The leaf test of [`TriMesh::closest_batch`]: [`closest_leaf_avx2`] for ray `i` of `pres`,
/// its closest hit so far in `best[i]`. Only made where the CPU has AVX2.
#[cfg(target_arch = "x86_64")]
struct ClosestBatchAvx2<'a> {
    mesh: &'a TriMesh,
    pres: &'a [RayPre],
    t_min: f64,
    best: &'a mut [Option<(TriHit, u32)>],
}

#[cfg(target_arch = "x86_64")]
impl BatchLeaf for ClosestBatchAvx2<'_> {
    #[inline(always)]
    fn visit(&mut self, ray: usize, start: u32, count: u32, t_max: f64) -> Option<f64> {
        // SAFETY: a ClosestBatchAvx2 exists only where the CPU has AVX2; the traversal passes
        // ray indices below the batch's length, which is `pres`'s and `best`'s.
        unsafe {
            closest_leaf_avx2(
                self.mesh,
                self.pres.get_unchecked(ray),
                self.t_min,
                start,
                count,
                t_max,
                self.best.get_unchecked_mut(ray),
            )
        }
    }

    #[inline(always)]
    fn reset(&mut self, ray: usize) {
        self.best[ray] = None;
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
            let (block, lane0) = (first / 4, first % 4);
            let last = end.min(4 * block + 4);
            let lanes = ((1 << (last - first)) - 1) << lane0;
            // SAFETY: as in ClosestAvx2.
            let b = unsafe {
                block4_avx2(
                    pre,
                    &mesh.blocks[block as usize],
                    lanes,
                    self.t_min,
                    self.t_max,
                )
            };
            if b.hit != 0 {
                return true;
            }
            let mut lanes = b.exact;
            while lanes != 0 {
                let slot = 4 * block + lanes.trailing_zeros();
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
