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
