//! Acceleration structures: an 8-wide BVH over boxes and watertight triangle meshes with instancing.
//!
//! Independent of the renderer's types: a [`Bvh`] knows its primitives only by their [`Aabb`]s and
//! calls back into the caller to intersect them; a [`TriMesh`] is vertices plus index triples.
//!
//! * [`Bvh::build`] — binned SAH (16 bins on each axis, subtrees built in parallel with rayon),
//!   then collapsed into 8-wide nodes whose boxes are f32, rounded outward.
//! * [`Bvh::closest`] / [`Bvh::any`] — front-to-back closest hit with a shrinking `t_max`, and
//!   early-out any hit for shadow rays. The slab test runs in f32 on all eight children at once
//!   (AVX2 when the CPU has it, checked at run time; a portable loop with the same results
//!   otherwise). It stays conservative: the ray origin is rounded towards the near planes for
//!   entry distances and away from the far planes for exit distances, and the exit distance is
//!   widened by Ize's relative factor plus a tiny absolute term, so no box a ray really crosses
//!   is missed. Rays with extreme components (inverse direction beyond 10³⁰ or below 10⁻³⁰,
//!   origins beyond 10³⁰) take an exact f64 test on the same boxes.
//! * [`TriMesh`] — the watertight test of Woop, Benthin and Wald in f64 with a per-ray
//!   [`RayPre`], four triangles of a leaf at a time with AVX2 (bit-identical to the scalar
//!   test); hits carry `t`, barycentrics and the input triangle index.
//! * [`Instance`] — transforms for sharing one mesh between many placements.
//!
//! Node boxes are stored relative to the centre of all primitives of their BVH (with an absolute
//! padding that keeps the test conservative, see `bvh::ROBUST_FAR`): a small mesh far from the
//! world origin keeps boxes as tight as at the origin.
//!
//! # Measurements
//!
//! Machine: 2 cores shared with 10-14 other compile jobs (load average 8-13), so every figure is
//! inflated; they are CPU time of the tracing thread (Linux schedstat, median of 5) from the
//! bench binary (`cargo bench --bench accel --no-run`, then run the printed executable with
//! `ACCEL_CPU=1`, or `ACCEL_VARIANTS=1` for the design choices below), and comparisons were run
//! back to back. Scene: the suite's `mesh_1m` mesh (`bench_scenes::mesh_sphere_geometry`) from
//! the suite's camera, 1024×768 primary rays, 64% of them hit.
//!
//! | suite mesh, primary rays | 4-wide f64 slab, scalar triangles (session 2) | 8-wide f32 slab, 4 triangles at once |
//! |---|---|---|
//! | 1M  | 421 / 365 ns, 2.4-2.7 M rays/s/core | 217 / 237 ns, 4.2-4.6 M rays/s/core |
//! | 100k | 326 / 296 ns, 3.1-3.4 M rays/s/core | 204 / 177 ns, 4.9-5.7 M rays/s/core |
//!
//! Design choices (`ACCEL_VARIANTS=1`, 1M suite mesh, one run under load, ±10% noise):
//! * Slab test, through the generic closure API: AVX2 f32 8 lanes 254 ns/ray, the portable f32
//!   loop 274, the exact f64 test on the same nodes 599: f32 is kept, f64 only for extreme rays.
//! * Leaf size 1 / 2 / 3 / 4 / 6 / 8: 310 / 238 / 261 / 234 / 221 / 261 ns/ray at 112 / 69 / 61 /
//!   50 / 50 / 50 bytes per triangle; 4 is kept (one AVX2 batch, least memory among the fast).
//! * Four triangles at once 234 ns/ray against one at a time 242: the mesh needs 3.4 triangle
//!   tests per ray, so traversal (node loads: a node is 224 bytes) dominates, not triangles.
//! * A profile (`perf record`, cpu-clock) of the primary pass: 64% in traversal, 25% in the
//!   triangle test. Not done: compressed (8-bit quantised) nodes, which would halve the node
//!   bytes per visit, and pre-gathered SoA triangle packets (72 bytes per triangle, which would
//!   break the memory target).
//! * The traversal stack is not cleared on entry: session 2's zeroed 4 KiB stack per traversal
//!   cost more than the whole traversal of a scene with a handful of objects (the Whitted scene).
//!
//! Memory, 1M triangles (501k shared vertices): 50.4 bytes per triangle held by the [`TriMesh`]
//! (vertices 12, index triples 12, triangle ids 4, BVH nodes and order 22).
//!
//! SAH traversal cost (relative to one primitive test) 1 / 2 / 3, measured on the 4-wide BVH:
//! 1M primary hitting rays 494 / 490 / 510 ns; 2 is kept.

mod aabb;
mod build;
mod bvh;
mod instance;
mod mesh;
mod triangle;

pub use aabb::{Aabb, Ray};
pub use build::BuildOptions;
pub use bvh::Bvh;
pub use instance::Instance;
pub use mesh::{MeshError, MeshHit, TriMesh};
pub use triangle::{RayPre, TriHit, hits_triangle, intersect_triangle};
