//! Acceleration structures: a 4-wide BVH over boxes and watertight triangle meshes with instancing.
//!
//! Independent of the renderer's types: a [`Bvh`] knows its primitives only by their [`Aabb`]s and
//! calls back into the caller to intersect them; a [`TriMesh`] is vertices plus index triples.
//!
//! * [`Bvh::build`] — binned SAH (16 bins on each axis, subtrees built in parallel with rayon),
//!   then collapsed into 4-wide nodes whose boxes are f32, rounded outward.
//! * [`Bvh::closest`] / [`Bvh::any`] — front-to-back closest hit with a shrinking `t_max`, and
//!   early-out any hit for shadow rays. The slab test runs in f64 on the exactly widened f32 boxes
//!   with Ize's robust far-distance factor `1 + 2γ₃`, so no box a ray really crosses is missed.
//!   It uses AVX2 when the CPU has it (checked at run time) and a portable loop otherwise.
//! * [`TriMesh`] — the watertight test of Woop, Benthin and Wald in f64 with a per-ray
//!   [`RayPre`]; hits carry `t`, barycentrics and the input triangle index.
//! * [`Instance`] — transforms for sharing one mesh between many placements.
//!
//! Node boxes are stored relative to the centre of all primitives of their BVH (with an absolute
//! padding that keeps the test conservative, see `bvh::ROBUST_FAR`): a small mesh far from the
//! world origin keeps boxes as tight as at the origin.
//!
//! # Measurements
//!
//! Machine: 2 cores shared with about 15 other compile jobs, so wall-clock figures are inflated
//! several times; the per-ray figures below are CPU time of the tracing thread (Linux schedstat,
//! median of 5), from `ACCEL_CPU=1` on the bench binary (`cargo bench --bench accel --no-run`,
//! then run the printed executable with `ACCEL_CPU=1`; `ACCEL_MEM=1` prints the memory figures).
//! Scene: a bumpy latitude/longitude sphere seen by a 1024×768 pinhole camera (22% of the rays
//! hit it), whitted at opt-level 3.
//!
//! | mesh | primary (all rays) | primary (hitting rays) | shadow (any hit) | build (wall, 2 threads) |
//! |------|-------------------|------------------------|------------------|-------------------------|
//! | 100k | 181 ns, 5.5 M/s/core | 377 ns, 2.7 M/s | 401 ns, 2.5 M/s | 0.17 s |
//! | 1M   | 214 ns, 4.7 M/s/core | 490 ns, 2.0 M/s | 606 ns, 1.7 M/s | 2.9 s (contended) |
//!
//! The watertight triangle test alone: ~126 M tests/s (wall, contended).
//!
//! Memory, 1M triangles (501k shared vertices): 50.6 bytes per triangle held by the [`TriMesh`]
//! (vertices 12, index triples 12, triangle ids 4, BVH nodes 23); peak RSS of building it, with
//! the generator's own arrays, 192 MB — POV-Ray 3.7 rendering the same mesh as `mesh2` peaks at
//! 246 MB (18.5 MB for an empty scene), measured with `/usr/bin/time -v`.
//!
//! SAH traversal cost (relative to one primitive test) 1 / 2 / 3: 1M primary hitting rays 494 /
//! 490 / 510 ns, mesh 61.8 / 50.6 / 47.6 B per triangle, build peak 239 / 192 / 159 MB; 2 is kept.
//!
//! Design choices measured so far (wall time on the contended machine, medians of 5, 100k mesh):
//! leaves of at most 2 / 4 / 8 triangles gave 1.82 / 1.70 / 1.56 M rays/s — 2 and 4 are within
//! the noise, 4 is kept for memory; the AVX2 slab test 1.70 vs the scalar one 1.69 M rays/s: the
//! traversal is bound by memory and the triangle tests, not by the box arithmetic. A binary
//! and an 8-wide variant were not measured (see the report); 4-wide was chosen because the slab
//! test runs in f64 (for Ize's bound on f64 rays) and AVX2 holds exactly four f64 lanes.

mod aabb;
mod build;
mod bvh;
mod instance;
mod mesh;
mod triangle;

pub use aabb::{Aabb, Ray};
pub use bvh::Bvh;
pub use instance::Instance;
pub use mesh::{MeshError, MeshHit, TriMesh};
pub use triangle::{RayPre, TriHit, hits_triangle, intersect_triangle};
