//! The 8-wide BVH: f32 node boxes rounded outward, a conservative f32 slab test (AVX2 over the
//! eight children at once, or a portable loop), an exact f64 test for extreme rays, and closest-
//! and any-hit traversal.

use std::mem::MaybeUninit;

use super::aabb::{Aabb, Ray, f32_down, f32_up, gamma};
use super::build::{BNode, Box32, BuildOptions, build_binary, root_bounds};
use glam::DVec3;

#[cfg(target_arch = "x86_64")]
mod frame_avx2;
mod stream;

pub(crate) use stream::BatchLeaf;

/// Children per node.
pub(crate) const WIDTH: usize = 8;
/// Largest leaf; a leaf's size is stored in 3 bits of a child reference.
pub(crate) const MAX_LEAF: usize = 8;
/// Capacity of the traversal stack. The build bounds the binary depth at 48 SAH levels plus 28
/// median levels (and one for a 1-versus-rest split), a wide node is never deeper than the binary
/// node it came from, and each wide level pushes at most 7 entries: 7 × 77 = 539.
const STACK: usize = 544;
/// Ize's factor for the far slab distance of the exact (f64) test. Boxes are stored relative to
/// the BVH's centre, so the ray origin is moved there first; that rounding, the subtraction, the
/// product and the reciprocal each round once, and the part of the origin's rounding that is not
/// relative to the slab distance is covered by padding the boxes ([`box_pad`]). So
/// t_far · (1 + 2γ₅) bounds the exact t_far of the stored box from above.
const ROBUST_FAR: f64 = 1.0 + 2.0 * gamma(5);
/// The same factor for the f32 test, generously: its far distance carries at most five f32
/// roundings relative to the exact one (the reciprocal in f64 and its rounding to f32, the
/// subtraction, the product, the product with this factor and the sum with [`TINY32`]), so
/// 2γ₅ ≈ 6·10⁻⁷ would do; 2⁻¹⁹ ≈ 1.9·10⁻⁶ costs nothing measurable in culling.
const ROBUST_FAR32: f32 = 1.0 + 1.0 / (1u32 << 19) as f32;
/// Absolute slack added to every f32 far distance: covers products that fall into the subnormal
/// range, where rounding is absolute (at most 2⁻¹⁴⁹) rather than relative.
const TINY32: f32 = 1.0e-30;
/// The f32 test is used for rays whose (framed) origin and inverse direction components lie
/// within these magnitudes (an inverse of ±∞, a direction component of zero, is fine too); the
/// rest take the exact f64 test, so that neither overflow nor subnormal rounding can lose a box.
const FAST_ORIGIN_MAX: f64 = 1.0e30;
const FAST_INV_MIN: f64 = 1.0e-30;
const FAST_INV_MAX: f64 = 1.0e30;

const LEAF_BIT: u32 = 1 << 31;

/// A child reference: an inner node index, or a leaf `(start, count)` into the primitive order.
#[inline(always)]
fn leaf_ref(start: u32, count: u32) -> u32 {
    debug_assert!((1..=MAX_LEAF as u32).contains(&count) && start < (1 << 28));
    LEAF_BIT | ((count - 1) << 28) | start
}

/// 8-byte units in a [`Node8`]: an inner child reference is its node's index times this, the
/// node's offset in the node array in 8-byte units, so that traversal finds a node's address in
/// one scaled addressing mode rather than a multiply by 224 on the chain from one node to the
/// next. References stay below [`LEAF_BIT`] for up to 76 million nodes (the leaf starts' 2²⁸
/// limit is reached first).
const NODE_UNITS: usize = size_of::<Node8>() / 8;
const _: () = assert!(size_of::<Node8>().is_multiple_of(32));

/// The child reference of the inner node at `index`.
#[inline(always)]
fn inner_ref(index: usize) -> u32 {
    debug_assert!(index * NODE_UNITS < LEAF_BIT as usize);
    (index * NODE_UNITS) as u32
}

/// The node an inner child reference `r` refers to.
///
/// # Safety
/// `r` must be a reference the build made for a node of `nodes` ([`inner_ref`]).
#[inline(always)]
unsafe fn node_at(nodes: &[Node8], r: u32) -> &Node8 {
    debug_assert!(
        (r as usize) < nodes.len() * NODE_UNITS && (r as usize).is_multiple_of(NODE_UNITS)
    );
    // SAFETY: `r` is `index * NODE_UNITS` for an index in `nodes`, so the offset is that node's
    // (224 = 7 · 32 bytes apart, so aligned as the array is).
    unsafe { &*nodes.as_ptr().cast::<u64>().add(r as usize).cast::<Node8>() }
}

#[inline(always)]
fn is_leaf(r: u32) -> bool {
    r & LEAF_BIT != 0
}

#[inline(always)]
fn leaf_range(r: u32) -> (u32, u32) {
    (r & ((1 << 28) - 1), ((r >> 28) & 7) + 1)
}

/// Eight children: their boxes in structure-of-arrays form (f32, rounded outward) and references.
/// An unused slot has an empty box (`lo = +∞`, `hi = −∞`), which no ray hits.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
pub(crate) struct Node8 {
    /// `planes[2·axis]` are the lower bounds on `axis`, `planes[2·axis + 1]` the upper ones, one
    /// lane per child: a ray picks its near and far plane of an axis by its direction's sign.
    planes: [[f32; WIDTH]; 6],
    child: [u32; WIDTH],
}

impl Node8 {
    const EMPTY: Node8 = Node8 {
        planes: [
            [f32::INFINITY; WIDTH],
            [f32::NEG_INFINITY; WIDTH],
            [f32::INFINITY; WIDTH],
            [f32::NEG_INFINITY; WIDTH],
            [f32::INFINITY; WIDTH],
            [f32::NEG_INFINITY; WIDTH],
        ],
        child: [0; WIDTH],
    };

    /// Stores box `b` (already relative to the frame centre) padded by the frame's padding, and
    /// reference `child`, in `slot`.
    fn set(&mut self, slot: usize, b: &Box32, child: u32, frame: &Frame) {
        for axis in 0..3 {
            self.planes[2 * axis][slot] = f32_down(f64::from(b.lo[axis]) - frame.pad);
            self.planes[2 * axis + 1][slot] = f32_up(f64::from(b.hi[axis]) + frame.pad);
        }
        self.child[slot] = child;
    }
}

/// Where node boxes are stored from: relative to the centre of all primitives, so that f32 keeps
/// the precision of the object's size rather than of its distance from the world origin (a small
/// mesh placed at 10⁵ would otherwise get boxes 0.008 wide).
#[derive(Clone, Copy, Debug, Default)]
struct Frame {
    centre: [f64; 3],
    /// Absolute outward padding of every stored box.
    pad: f64,
}

impl Frame {
    fn new(root: &Aabb) -> Frame {
        if !(root.min.is_finite() && root.max.is_finite()) {
            // Unbounded primitives: keep world coordinates (subtracting 0 is exact).
            return Frame::default();
        }
        let c = root.centroid();
        let reach = (root.max - c).abs().max((c - root.min).abs()).max_element();
        Frame {
            centre: c.to_array(),
            pad: box_pad(reach),
        }
    }
}

/// Padding for boxes within `reach` of the frame centre. It covers the roundings of `b - centre`
/// (at most u·reach each) and the absolute part of rounding `origin - centre` in the slab test,
/// which is at most u·(reach + slab distance): the relative part is in [`ROBUST_FAR`].
fn box_pad(reach: f64) -> f64 {
    reach * f64::EPSILON * 16.0
}

/// A bounding volume hierarchy over primitives known only by their boxes.
///
/// Built once with [`Bvh::build`]; queried with [`Bvh::closest`] and [`Bvh::any`], which call back
/// into the caller to intersect a primitive.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node8>,
    /// Leaves index this: `order[slot]` is the caller's primitive index.
    order: Vec<u32>,
    bounds: Option<Aabb>,
    /// The root node (always an inner node).
    root: u32,
    frame: Frame,
    /// Whether traversal may take the fused slab test ([`Fused`]); see [`Bvh::allow_fused`].
    fused: bool,
}

/// Per-ray data for the slab test, in world (or object) space.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BoxRay {
    org: [f64; 3],
    inv: [f64; 3],
    neg: [bool; 3],
}

impl BoxRay {
    #[inline]
    pub(crate) fn new(ray: &Ray) -> BoxRay {
        BoxRay::with_inv(ray, ray.dir.recip().to_array())
    }

    /// [`BoxRay::new`] with the inverse direction `inv` (`1 / ray.dir`, per component) given.
    #[inline(always)]
    pub(crate) fn with_inv(ray: &Ray, inv: [f64; 3]) -> BoxRay {
        BoxRay {
            org: ray.origin.to_array(),
            inv,
            // Decided on the sign bit so that -0 (inverse -∞) takes the mirrored slab order.
            neg: [
                ray.dir.x.is_sign_negative(),
                ray.dir.y.is_sign_negative(),
                ray.dir.z.is_sign_negative(),
            ],
        }
    }

    /// [`BoxRay::in_frame`] for a ray the fused test ([`Fused`]) takes, or `None`: every inverse
    /// direction component finite with 10⁻³⁰ ≤ |inv| ≤ 10³⁰ (no zero direction component),
    /// |origin| ≤ 10³⁰ and |origin · inv| ≤ 10³⁰ on each axis. Only what that
    /// test reads (the framed origin, the inverse and the plane choice), without the rounded f32
    /// origins of the other tests (about 90 instructions a ray on a mesh).
    #[inline(always)]
    fn in_frame_fused(&self, frame: &Frame) -> Option<FusedFrame> {
        let org = [
            self.org[0] - frame.centre[0],
            self.org[1] - frame.centre[1],
            self.org[2] - frame.centre[2],
        ];
        let mut fused = true;
        for (&o, &inv) in org.iter().zip(&self.inv) {
            let a = inv.abs();
            // With a finite inverse, `in_frame`'s `fast` only asks for |o| ≤ 10³⁰ in addition.
            // `&` rather than `&&`: no branch per condition.
            fused &= (FAST_INV_MIN..=FAST_INV_MAX).contains(&a)
                & (o.abs() <= FAST_ORIGIN_MAX)
                & ((o * inv).abs() <= FAST_ORIGIN_MAX);
        }
        let octant =
            self.neg[0] as usize | (self.neg[1] as usize) << 1 | (self.neg[2] as usize) << 2;
        fused.then_some(FusedFrame {
            org,
            inv: self.inv,
            octant,
        })
    }

    /// The ray with its origin moved into `frame` (see [`ROBUST_FAR`] for why that is safe), and
    /// its f32 form when the f32 test is safe for it.
    #[inline(always)]
    fn in_frame(&self, frame: &Frame) -> FrameRay {
        #[cfg(target_arch = "x86_64")]
        if has_avx2() {
            // SAFETY: the CPU has AVX2.
            return unsafe { frame_avx2::in_frame(self, frame) };
        }
        self.in_frame_scalar(frame)
    }

    /// [`BoxRay::in_frame`] axis by axis (CPUs without AVX2, and the reference for
    /// [`frame_avx2`]).
    #[inline(always)]
    fn in_frame_scalar(&self, frame: &Frame) -> FrameRay {
        let org = [
            self.org[0] - frame.centre[0],
            self.org[1] - frame.centre[1],
            self.org[2] - frame.centre[2],
        ];
        let mut fast = true;
        let mut o_near = [0.0f32; 3];
        let mut o_far = [0.0f32; 3];
        let mut inv32 = [0.0f32; 3];
        let mut near_plane = [0usize; 3];
        let mut far_plane = [0usize; 3];
        for axis in 0..3 {
            let (o, inv, neg) = (org[axis], self.inv[axis], self.neg[axis]);
            let a = inv.abs();
            let finite = (FAST_INV_MIN..=FAST_INV_MAX).contains(&a);
            fast &= o.abs() <= FAST_ORIGIN_MAX && (a == f64::INFINITY || finite);
            // Near distances must not come out larger than exact, far ones not smaller: the origin
            // is rounded towards the near plane for the one and away from the far plane for the
            // other (for either sign of the direction), the rest of the error is relative.
            let (up, down) = (f32_up(o), f32_down(o));
            (o_near[axis], o_far[axis]) = if neg { (down, up) } else { (up, down) };
            inv32[axis] = inv as f32;
            near_plane[axis] = 2 * axis + neg as usize;
            far_plane[axis] = 2 * axis + 1 - neg as usize;
        }
        FrameRay {
            org,
            inv: self.inv,
            o_near,
            o_far,
            inv32,
            near_plane,
            far_plane,
            fast,
        }
    }
}

/// A ray in a BVH's frame for the fused test: only what it reads (built by
/// [`BoxRay::in_frame_fused`], a few stores rather than [`FrameRay`]'s nine arrays).
#[derive(Clone, Copy, Debug)]
struct FusedFrame {
    /// f64 origin relative to the frame, and inverse direction.
    org: [f64; 3],
    inv: [f64; 3],
    /// Bit `axis` set where the direction is negative (its near plane on that axis is the
    /// upper one).
    octant: usize,
}

/// A ray in a BVH's frame, ready for the slab tests.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FrameRay {
    /// f64 origin relative to the frame, and inverse direction (exact test).
    org: [f64; 3],
    inv: [f64; 3],
    /// f32 test: the origin rounded for near and far distances, and the inverse direction.
    o_near: [f32; 3],
    o_far: [f32; 3],
    inv32: [f32; 3],
    /// Which of a node's six planes is the near (far) one on each axis.
    near_plane: [usize; 3],
    far_plane: [usize; 3],
    /// Whether the f32 test is safe for this ray. (Whether the fused test is, is
    /// [`BoxRay::in_frame_fused`]'s answer.)
    fast: bool,
}

/// The f32 bound for box entry distances standing for the f64 `t_max`: rounded up, with room for
/// the relative and absolute error of a computed entry distance, so that a box entered before
/// `t_max` is never dropped.
///
/// Upward without a branch (the closest-hit traversal calls this at every hit, where
/// [`f32_up`]'s test mispredicted about a third of the time): for `x = t_max·(1 + 2⁻¹⁹) + 10⁻³⁰`,
/// which is positive and normal in f32 for any `t_max ≥ 0`, `y = x·(1 + 2⁻²²)` rounds once in
/// f64 (relative 2⁻⁵³) and once to the nearest f32 (relative 2⁻²⁴, or to +∞ beyond the f32
/// range), so the result is at least `x·(1 + 2⁻²² − 2⁻²⁴ − 2⁻⁵³) > x`: never below what
/// [`f32_up`] gives, and at most a few f32 steps above it, which costs nothing in culling.
/// A box culled with a larger bound is never one with a hit below `t_max`, so no result depends
/// on the exact bound. (A NaN `t_max` stays NaN, as before.)
#[inline(always)]
fn box_t_max(t_max: f64) -> f32 {
    ((t_max * f64::from(ROBUST_FAR32) + f64::from(TINY32)) * BOX_T_MAX_UP) as f32
}

/// The upward factor of [`box_t_max`], 1 + 2⁻²².
const BOX_T_MAX_UP: f64 = 1.0 + 1.0 / (1u64 << 22) as f64;

impl Bvh {
    /// Builds a BVH over primitives with the given boxes (binned SAH, in parallel for large inputs).
    /// Primitive `i` is the one with box `bounds[i]`. Empty boxes are never hit.
    pub fn build(bounds: &[Aabb]) -> Bvh {
        Bvh::build_with_leaf(bounds, 4)
    }

    /// [`Bvh::build`] taking the boxes by value (kept for callers that own them; the build copies
    /// them into its own compact form either way).
    pub fn build_owned(bounds: Vec<Aabb>) -> Bvh {
        Bvh::build_with_leaf(&bounds, 4)
    }

    /// [`Bvh::build_owned`] with leaves of at most `max_leaf` (clamped to 1..=8) primitives.
    pub fn build_owned_with_leaf(bounds: Vec<Aabb>, max_leaf: usize) -> Bvh {
        Bvh::build_with_leaf(&bounds, max_leaf)
    }

    /// [`Bvh::build`] with leaves of at most `max_leaf` (clamped to 1..=8) primitives.
    pub fn build_with_leaf(bounds: &[Aabb], max_leaf: usize) -> Bvh {
        let options = BuildOptions {
            max_leaf,
            ..BuildOptions::default()
        };
        Bvh::build_fn(bounds.len(), &|i| bounds[i], options)
    }

    /// A BVH over `n` primitives whose boxes `bound(i)` are computed on demand (twice each), so
    /// that no array of f64 boxes needs to exist: a 1M-triangle mesh saves 48 MB at its peak.
    pub(crate) fn build_fn(
        n: usize,
        bound: &(impl Fn(usize) -> Aabb + Sync),
        options: BuildOptions,
    ) -> Bvh {
        let _timer = crate::stats::PhaseTimer::start(crate::stats::Phase::BuildBvh);
        let root = root_bounds(n, bound);
        let frame = Frame::new(&root);
        let options = BuildOptions {
            max_leaf: options.max_leaf.clamp(1, MAX_LEAF),
            ..options
        };
        let built = build_binary(n, bound, DVec3::from_array(frame.centre), options);
        Bvh::from_binary(built, root, frame)
    }

    fn from_binary(built: super::build::Built, bounds: Aabb, frame: Frame) -> Bvh {
        let Some(root) = built.root else {
            return Bvh::default();
        };
        let (mut nodes, top) = if built.order.len() >= PARALLEL_COLLAPSE_MIN {
            collapse_parallel(&root, &frame)
        } else {
            let mut nodes = Vec::with_capacity(built.order.len() / 12 + 1);
            let top = collapse(&root, &mut nodes, &frame);
            (nodes, top)
        };
        let mut root_ref = 0;
        if is_leaf(top) {
            // Keep the traversal uniform: the root is always an inner node.
            let mut n = Node8::EMPTY;
            n.set(0, root.bounds(), top, &frame);
            nodes.push(n);
        } else {
            root_ref = top;
        }
        drop_tree(root, 0);
        nodes.shrink_to_fit();
        Bvh {
            nodes,
            order: built.order,
            bounds: Some(bounds),
            root: root_ref,
            frame,
            fused: false,
        }
    }

    /// Lets traversal use the fused slab test ([`Fused`]) for rays it suits. Measured in
    /// session 6 (hyperfine, 1024x768, 2 threads): it makes mesh BVHs faster (mesh_100k 1.16x)
    /// but the top-level BVH slower (spheres_10k and csg 1.3x, with the same instruction
    /// count), so only triangle meshes turn it on.
    pub(crate) fn allow_fused(&mut self) {
        self.fused = true;
    }

    /// Number of primitives.
    pub fn len(&self) -> usize {
        self.order.len()
    }

    /// Whether the BVH holds no primitive.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The box of all primitives (`None` when empty).
    pub fn bounds(&self) -> Option<Aabb> {
        self.bounds
    }

    /// Bytes held by the nodes and the primitive order.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.capacity() * size_of::<Node8>() + self.order.capacity() * 4
    }

    /// Number of 8-wide nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The SAH cost of the tree relative to one primitive test, for comparing builds: each
    /// child box's area over the root's, times 1 for an inner child (one node test) or its count
    /// for a leaf, summed.
    #[doc(hidden)]
    pub fn sah_cost(&self) -> f64 {
        let area = |n: &Node8, c: usize| {
            let e = |a: usize| f64::from(n.planes[2 * a + 1][c]) - f64::from(n.planes[2 * a][c]);
            let (x, y, z) = (e(0), e(1), e(2));
            if x < 0.0 || y < 0.0 || z < 0.0 {
                0.0
            } else {
                2.0 * (x * y + y * z + z * x)
            }
        };
        let Some(b) = self.bounds else { return 0.0 };
        let root = b.surface_area();
        if root <= 0.0 {
            return 0.0;
        }
        let mut sum = 0.0;
        for n in &self.nodes {
            for c in 0..WIDTH {
                let a = area(n, c);
                if a == 0.0 {
                    continue;
                }
                let r = n.child[c];
                sum += a * if is_leaf(r) {
                    leaf_range(r).1 as f64
                } else {
                    1.0
                };
            }
        }
        1.0 + sum / root
    }

    /// Every leaf's `(start, count)` slot range, in slot order (the leaves partition the slots).
    pub(crate) fn leaf_ranges(&self) -> Vec<(u32, u32)> {
        // An unused child slot holds reference 0, an inner node's.
        let refs = || {
            self.nodes
                .iter()
                .flat_map(|n| n.child)
                .filter(|&r| is_leaf(r))
        };
        // Sized exactly: this list lives through the mesh build's peak.
        let mut leaves = Vec::with_capacity(refs().count());
        leaves.extend(refs().map(leaf_range));
        // Starts are unique, so the order does not depend on the sort.
        rayon::slice::ParallelSliceMut::par_sort_unstable(&mut leaves[..]);
        leaves
    }

    /// Moves every leaf to new slots: a leaf at `start` starts at `new_start(start)` after this
    /// (for a caller that lays its primitives out with gaps; the order must not be used after).
    pub(crate) fn move_leaves(&mut self, new_start: impl Fn(u32) -> u32 + Sync) {
        use rayon::prelude::*;
        // Each node on its own: the same result in any order.
        self.nodes.par_iter_mut().with_min_len(1024).for_each(|n| {
            for r in &mut n.child {
                if is_leaf(*r) {
                    let (start, count) = leaf_range(*r);
                    *r = leaf_ref(new_start(start), count);
                }
            }
        });
    }

    /// The primitive order: slot `s` of a leaf holds primitive `order()[s]` (for callers that keep
    /// data per slot and traverse with the slot-based queries).
    pub(crate) fn order(&self) -> &[u32] {
        &self.order
    }

    /// Takes the primitive order out, for a caller that permutes its primitives into leaf order
    /// and then only uses the slot-based traversals (which do not read the order).
    pub(crate) fn take_order(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.order)
    }

    /// The closest hit in `(t_min, t_max)`. `hit(prim, t_max)` intersects primitive `prim` and
    /// returns its hit distance when it is closer than `t_max`. Children are visited front to back
    /// and `t_max` shrinks with each hit. Returns the closest primitive and its distance.
    /// `t_min` must not be negative.
    #[inline]
    pub fn closest<F: FnMut(u32, f64) -> Option<f64>>(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        hit: F,
    ) -> Option<(u32, f64)> {
        self.closest_with(ray, t_min, t_max, hit, Path::Dispatch)
    }

    /// Whether any primitive is hit in `(t_min, t_max)` (for shadow rays): `hit(prim, t_max)` says
    /// whether primitive `prim` is; traversal stops at the first that is. `t_min` must not be negative.
    #[inline]
    pub fn any<F: FnMut(u32, f64) -> bool>(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        mut hit: F,
    ) -> bool {
        let order = &self.order;
        self.any_slots(
            &BoxRay::new(ray),
            t_min,
            t_max,
            Visit(|start: u32, count: u32| {
                (start..start + count).any(|slot| hit(order[slot as usize], t_max))
            }),
        )
    }

    #[inline(always)]
    fn closest_with<F: FnMut(u32, f64) -> Option<f64>>(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        mut hit: F,
        path: Path,
    ) -> Option<(u32, f64)> {
        let mut best = None;
        let order = &self.order;
        let leaf = |start: u32, count: u32, t_max: f64| {
            let mut t_max = t_max;
            let mut found = false;
            for slot in start..start + count {
                let prim = order[slot as usize];
                if let Some(t) = hit(prim, t_max)
                    && t < t_max
                {
                    t_max = t;
                    best = Some((prim, t));
                    found = true;
                }
            }
            found.then_some(t_max)
        };
        self.closest_slots_path(&BoxRay::new(ray), t_min, t_max, Visit(leaf), path);
        best
    }

    /// Closest-hit traversal over leaf slot ranges: `leaf(start, count, t_max)` returns the new
    /// `t_max` when something in the leaf is hit closer.
    #[inline]
    pub(crate) fn closest_slots<F: ClosestLeaf>(
        &self,
        ray: &BoxRay,
        t_min: f64,
        t_max: f64,
        leaf: F,
    ) {
        self.closest_slots_path(ray, t_min, t_max, leaf, Path::Dispatch)
    }

    #[inline(always)]
    fn closest_slots_path<F: ClosestLeaf>(
        &self,
        ray: &BoxRay,
        t_min: f64,
        t_max: f64,
        leaf: F,
        path: Path,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        let (nodes, root) = (&self.nodes[..], self.root);
        #[cfg(target_arch = "x86_64")]
        if self.fused
            && path == Path::Dispatch
            && let Some(ray) = ray.in_frame_fused(&self.frame)
            && let level = fused_level()
            && level != FUSED_NONE
        {
            let wide = level == FUSED_AVX512;
            // SAFETY: the CPU has AVX2 and FMA, and AVX-512F and VL where `wide`.
            return unsafe {
                by_octant!(
                    octant(&ray),
                    if wide {
                        closest_fused512
                    } else {
                        closest_fused
                    },
                    (nodes, root, &ray, t_min, t_max, leaf)
                )
            };
        }
        // Rays the fused test suits took it above. One feature test for the frame and the
        // traversal (each costs about 6 instructions a query).
        #[cfg(target_arch = "x86_64")]
        if path == Path::Dispatch && has_avx2() {
            // SAFETY: the CPU has AVX2.
            let ray = &unsafe { frame_avx2::in_frame(ray, &self.frame) };
            if !ray.fast {
                return closest_impl::<Exact, F>(nodes, root, ray, t_min, t_max, leaf);
            }
            // SAFETY: the CPU has AVX2.
            return unsafe { closest_avx2(nodes, root, ray, t_min, t_max, leaf) };
        }
        let ray = &ray.in_frame(&self.frame);
        if !ray.fast || path == Path::Exact {
            return closest_impl::<Exact, F>(nodes, root, ray, t_min, t_max, leaf);
        }
        closest_impl::<Portable, F>(nodes, root, ray, t_min, t_max, leaf)
    }

    /// Any-hit traversal over leaf slot ranges: stops when `leaf(start, count)` returns true.
    #[inline]
    pub(crate) fn any_slots<F: AnyLeaf>(
        &self,
        ray: &BoxRay,
        t_min: f64,
        t_max: f64,
        leaf: F,
    ) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let (nodes, root) = (&self.nodes[..], self.root);
        #[cfg(target_arch = "x86_64")]
        if self.fused
            && let Some(ray) = ray.in_frame_fused(&self.frame)
            && let level = fused_level()
            && level != FUSED_NONE
        {
            let wide = level == FUSED_AVX512;
            // SAFETY: the CPU has AVX2 and FMA, and AVX-512F and VL where `wide`.
            return unsafe {
                by_octant!(
                    octant(&ray),
                    if wide { any_fused512 } else { any_fused },
                    (nodes, root, &ray, t_min, t_max, leaf)
                )
            };
        }
        // One feature test for the frame and the traversal.
        #[cfg(target_arch = "x86_64")]
        if has_avx2() {
            // SAFETY: the CPU has AVX2.
            let ray = &unsafe { frame_avx2::in_frame(ray, &self.frame) };
            if !ray.fast {
                return any_impl::<Exact, F>(nodes, root, ray, t_min, t_max, leaf);
            }
            // SAFETY: the CPU has AVX2.
            return unsafe { any_avx2(nodes, root, ray, t_min, t_max, leaf) };
        }
        let ray = &ray.in_frame(&self.frame);
        if !ray.fast {
            return any_impl::<Exact, F>(nodes, root, ray, t_min, t_max, leaf);
        }
        any_impl::<Portable, F>(nodes, root, ray, t_min, t_max, leaf)
    }

    /// Closest-hit traversal forced onto the portable f32 slab test (for tests and measurements).
    #[doc(hidden)]
    pub fn closest_scalar<F: FnMut(u32, f64) -> Option<f64>>(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        hit: F,
    ) -> Option<(u32, f64)> {
        self.closest_with(ray, t_min, t_max, hit, Path::Portable)
    }

    /// Closest-hit traversal forced onto the exact f64 slab test (for tests and measurements).
    #[doc(hidden)]
    pub fn closest_exact<F: FnMut(u32, f64) -> Option<f64>>(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        hit: F,
    ) -> Option<(u32, f64)> {
        self.closest_with(ray, t_min, t_max, hit, Path::Exact)
    }
}

/// Which slab test a traversal uses.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Path {
    /// AVX2 when the CPU has it, else the portable f32 loop (and the exact test for extreme rays).
    Dispatch,
    Portable,
    Exact,
}

/// Whether the CPU has AVX2 (the standard library caches the answer, so this is one load).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

/// Which fused traversal the CPU can run: [`FUSED_NONE`], [`FUSED_AVX2`] (AVX2 and FMA) or
/// [`FUSED_AVX512`] (also AVX-512F and VL: 32 vector registers for the same 256-bit code).
/// Detected once: four feature tests per ray cost about 10 instructions.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn fused_level() -> u8 {
    use std::sync::atomic::{AtomicU8, Ordering};
    static LEVEL: AtomicU8 = AtomicU8::new(0);
    let level = LEVEL.load(Ordering::Relaxed);
    if level != 0 {
        return level;
    }
    let level = if !(has_avx2() && has_fma()) {
        FUSED_NONE
    } else if std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512vl")
    {
        FUSED_AVX512
    } else {
        FUSED_AVX2
    };
    LEVEL.store(level, Ordering::Relaxed);
    level
}

#[cfg(target_arch = "x86_64")]
const FUSED_NONE: u8 = 1;
#[cfg(target_arch = "x86_64")]
const FUSED_AVX2: u8 = 2;
#[cfg(target_arch = "x86_64")]
const FUSED_AVX512: u8 = 3;

/// Whether the CPU has FMA (for [`Fused`]).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn has_fma() -> bool {
    std::arch::is_x86_feature_detected!("fma")
}

/// Emits the wide subtree for `node` (pre-order, so a parent precedes its children) and returns
/// its child reference. Each wide node takes a binary node's children and keeps opening the
/// largest inner one among them until it has eight.
fn collapse(node: &BNode, nodes: &mut Vec<Node8>, frame: &Frame) -> u32 {
    let group = match node {
        BNode::Leaf { start, count, .. } => return leaf_ref(*start, *count),
        BNode::Inner { kids, .. } => wide_group(kids),
    };
    let index = nodes.len();
    nodes.push(Node8::EMPTY);
    for (slot, kid) in group.into_iter().enumerate() {
        let r = collapse(kid, nodes, frame);
        let b = *kid.bounds();
        nodes[index].set(slot, &b, r, frame);
    }
    inner_ref(index)
}

/// The binary descendants that become the children of one wide node: starting from `kids`, the
/// largest inner one is opened until there are eight.
fn wide_group(kids: &[BNode; 2]) -> Vec<&BNode> {
    let mut group: Vec<&BNode> = Vec::with_capacity(WIDTH);
    group.extend([&kids[0], &kids[1]]);
    while group.len() < WIDTH {
        let widest = group
            .iter()
            .enumerate()
            .filter(|(_, n)| matches!(n, BNode::Inner { .. }))
            .max_by(|a, b| {
                a.1.bounds()
                    .surface_area()
                    .total_cmp(&b.1.bounds().surface_area())
            });
        let Some((i, _)) = widest else { break };
        let BNode::Inner { kids, .. } = group.swap_remove(i) else {
            unreachable!()
        };
        group.push(&kids[0]);
        group.push(&kids[1]);
    }
    group
}

/// Trees over at least this many primitives are collapsed in parallel.
const PARALLEL_COLLAPSE_MIN: usize = 1 << 15;

/// Number of wide nodes [`collapse`] emits for `node`.
fn wide_count(node: &BNode) -> usize {
    match node {
        BNode::Leaf { .. } => 0,
        BNode::Inner { kids, .. } => {
            1 + wide_group(kids).into_iter().map(wide_count).sum::<usize>()
        }
    }
}

/// [`collapse`] into a slice of exactly the right length, whose first node has index `base`.
fn collapse_into(
    node: &BNode,
    out: &mut [Node8],
    len: &mut usize,
    base: u32,
    frame: &Frame,
) -> u32 {
    let group = match node {
        BNode::Leaf { start, count, .. } => return leaf_ref(*start, *count),
        BNode::Inner { kids, .. } => wide_group(kids),
    };
    let index = *len;
    out[index] = Node8::EMPTY;
    *len += 1;
    for (slot, kid) in group.into_iter().enumerate() {
        let r = collapse_into(kid, out, len, base, frame);
        let b = *kid.bounds();
        out[index].set(slot, &b, r, frame);
    }
    inner_ref(base as usize + index)
}

/// [`collapse`] of the whole tree with the root's children collapsed in parallel, each into
/// its own part of one array (sized by a counting pass, so the nodes exist once): the same wide
/// tree (the same children in the same slots) in a different node order, whatever the thread
/// count. Returns the nodes and the root's reference.
fn collapse_parallel(root: &BNode, frame: &Frame) -> (Vec<Node8>, u32) {
    use rayon::prelude::*;
    let group = match root {
        BNode::Leaf { start, count, .. } => return (Vec::new(), leaf_ref(*start, *count)),
        BNode::Inner { kids, .. } => wide_group(kids),
    };
    let counts: Vec<usize> = group.par_iter().map(|kid| wide_count(kid)).collect();
    let total = 1 + counts.iter().sum::<usize>();
    let mut nodes = vec![Node8::EMPTY; total];
    let (head, mut rest) = nodes.split_at_mut(1);
    let mut parts = Vec::with_capacity(group.len());
    let mut base = 1u32;
    for (&kid, &count) in group.iter().zip(&counts) {
        let (part, tail) = rest.split_at_mut(count);
        parts.push((kid, part, base));
        base += count as u32;
        rest = tail;
    }
    let refs: Vec<u32> = parts
        .into_par_iter()
        .map(|(kid, part, base)| {
            let mut len = 0;
            let r = collapse_into(kid, part, &mut len, base, frame);
            debug_assert_eq!(len, part.len());
            r
        })
        .collect();
    for (slot, (kid, r)) in group.iter().zip(refs).enumerate() {
        head[0].set(slot, kid.bounds(), r, frame);
    }
    (nodes, 0)
}

/// Drops the binary tree, its top levels' subtrees in parallel (freeing a 1M-primitive tree is
/// a few hundred thousand deallocations).
fn drop_tree(node: BNode, depth: u32) {
    if depth < 4
        && let BNode::Inner { kids, .. } = node
    {
        let [a, b] = *kids;
        rayon::join(|| drop_tree(a, depth + 1), || drop_tree(b, depth + 1));
    }
}

/// A slab test of one ray against the eight boxes of a node: entry distances (rounded down to
/// f32) and a hit mask. `prepare` does the per-ray work once per traversal.
trait SlabTest {
    /// The framed ray the test starts from.
    type Input;
    type Ray: Copy;
    fn prepare(ray: &Self::Input, t_min: f64) -> Self::Ray;
    fn test(node: &Node8, ray: &Self::Ray, t_max32: f32) -> ([f32; WIDTH], u32);
}

/// The portable f32 test: the same operations as the AVX2 one, lane by lane, so both give the
/// same masks and distances.
struct Portable;

impl SlabTest for Portable {
    type Input = FrameRay;
    type Ray = (FrameRay, f32);

    #[inline(always)]
    fn prepare(ray: &FrameRay, t_min: f64) -> (FrameRay, f32) {
        (*ray, f32_down(t_min))
    }

    #[inline(always)]
    fn test(node: &Node8, (ray, t_min32): &(FrameRay, f32), t_max32: f32) -> ([f32; WIDTH], u32) {
        let mut near = [*t_min32; WIDTH];
        let mut far = [f32::INFINITY; WIDTH];
        for axis in 0..3 {
            let n = &node.planes[ray.near_plane[axis]];
            let f = &node.planes[ray.far_plane[axis]];
            for c in 0..WIDTH {
                let tn = (n[c] - ray.o_near[axis]) * ray.inv32[axis];
                let tf = (f[c] - ray.o_far[axis]) * ray.inv32[axis];
                // As _mm256_max_ps/_mm256_min_ps: a NaN distance (ray in the slab's plane)
                // leaves the running interval as it was.
                near[c] = if tn > near[c] { tn } else { near[c] };
                far[c] = if tf < far[c] { tf } else { far[c] };
            }
        }
        let mut mask = 0;
        for c in 0..WIDTH {
            let f = far[c] * ROBUST_FAR32 + TINY32;
            let f = if f < t_max32 { f } else { t_max32 };
            mask |= ((near[c] <= f) as u32) << c;
        }
        (near, mask)
    }
}

/// The exact test in f64 on the same f32 boxes (Ize's bound), for rays the f32 test cannot take.
struct Exact;

impl SlabTest for Exact {
    type Input = FrameRay;
    type Ray = (FrameRay, f64);

    #[inline(always)]
    fn prepare(ray: &FrameRay, t_min: f64) -> (FrameRay, f64) {
        (*ray, t_min)
    }

    fn test(node: &Node8, (ray, t_min): &(FrameRay, f64), t_max32: f32) -> ([f32; WIDTH], u32) {
        let mut near = [*t_min; WIDTH];
        let mut far = [f64::from(t_max32); WIDTH];
        for axis in 0..3 {
            let n = &node.planes[ray.near_plane[axis]];
            let f = &node.planes[ray.far_plane[axis]];
            for c in 0..WIDTH {
                // f64::max/min drop a NaN operand: a ray in a slab's plane is inside the slab.
                let tn = (f64::from(n[c]) - ray.org[axis]) * ray.inv[axis];
                let tf = (f64::from(f[c]) - ray.org[axis]) * ray.inv[axis] * ROBUST_FAR;
                near[c] = near[c].max(tn);
                far[c] = far[c].min(tf);
            }
        }
        let mut mask = 0;
        for c in 0..WIDTH {
            mask |= ((near[c] <= far[c]) as u32) << c;
        }
        (near.map(f32_down), mask)
    }
}

#[cfg(target_arch = "x86_64")]
struct Avx2;

#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Avx2Ray {
    o_near: [std::arch::x86_64::__m256; 3],
    o_far: [std::arch::x86_64::__m256; 3],
    inv: [std::arch::x86_64::__m256; 3],
    near_plane: [usize; 3],
    far_plane: [usize; 3],
    t_min: std::arch::x86_64::__m256,
}

#[cfg(target_arch = "x86_64")]
impl SlabTest for Avx2 {
    type Input = FrameRay;
    type Ray = Avx2Ray;

    #[inline(always)]
    fn prepare(ray: &FrameRay, t_min: f64) -> Avx2Ray {
        use std::arch::x86_64::_mm256_set1_ps as splat;
        // SAFETY: only instantiated inside functions compiled for (and called with) AVX2.
        unsafe {
            let [a, b, c] = ray.o_near;
            let [d, e, f] = ray.o_far;
            let [g, h, i] = ray.inv32;
            Avx2Ray {
                o_near: [splat(a), splat(b), splat(c)],
                o_far: [splat(d), splat(e), splat(f)],
                inv: [splat(g), splat(h), splat(i)],
                near_plane: ray.near_plane,
                far_plane: ray.far_plane,
                t_min: splat(f32_down(t_min)),
            }
        }
    }

    #[inline(always)]
    fn test(node: &Node8, ray: &Avx2Ray, t_max32: f32) -> ([f32; WIDTH], u32) {
        // SAFETY: only instantiated inside functions compiled for (and called with) AVX2.
        unsafe { slab_avx2(node, ray, t_max32) }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn slab_avx2(node: &Node8, ray: &Avx2Ray, t_max32: f32) -> ([f32; WIDTH], u32) {
    use std::arch::x86_64::*;
    let mut near = ray.t_min;
    let mut far = _mm256_set1_ps(f32::INFINITY);
    for axis in 0..3 {
        // SAFETY: each plane is 32 aligned readable bytes (Node8 is 32-byte aligned).
        let (n, f) = unsafe {
            (
                _mm256_load_ps(node.planes[ray.near_plane[axis]].as_ptr()),
                _mm256_load_ps(node.planes[ray.far_plane[axis]].as_ptr()),
            )
        };
        let tn = _mm256_mul_ps(_mm256_sub_ps(n, ray.o_near[axis]), ray.inv[axis]);
        let tf = _mm256_mul_ps(_mm256_sub_ps(f, ray.o_far[axis]), ray.inv[axis]);
        // max/min return the second operand when either is NaN: a NaN slab distance (ray in the
        // slab's plane) leaves the running interval as it was.
        near = _mm256_max_ps(tn, near);
        far = _mm256_min_ps(tf, far);
    }
    let far = _mm256_add_ps(
        _mm256_mul_ps(far, _mm256_set1_ps(ROBUST_FAR32)),
        _mm256_set1_ps(TINY32),
    );
    let far = _mm256_min_ps(far, _mm256_set1_ps(t_max32));
    let hit = _mm256_cmp_ps::<_CMP_LE_OQ>(near, far);
    let mut out = [0.0; WIDTH];
    // SAFETY: out is 32 writable bytes.
    unsafe { _mm256_storeu_ps(out.as_mut_ptr(), near) };
    (out, _mm256_movemask_ps(hit) as u32)
}

/// The f32 slab test with one fused multiply-add per plane, `t = plane · inv + c` (AVX2 and
/// FMA): a shorter dependency chain per node than [`Avx2`]'s subtract, multiply and final
/// widening, which matters because traversal is one long chain of node loads and tests. Only
/// for `fused` rays: every inverse direction component finite with 10⁻³⁰ ≤ |inv| ≤ 10³⁰,
/// |origin| ≤ 10³⁰ and |origin · inv| ≤ 10³⁰ (so `c` is a finite f32 and no operation
/// can produce a NaN: the planes are finite or, in empty slots, ±∞).
///
/// Why it is conservative (no box the ray crosses within `(t_min, t_max)` is dropped). Let
/// `o` be the framed origin (its own rounding is covered by the box padding and a relative
/// 2⁻⁵³ in `T`, see [`ROBUST_FAR`], far inside the margin below), `d` the direction, and on
/// one axis `T = (p − o)/d` the exact distance to plane `p` (an f32). Write u = 2⁻²⁴.
/// * `inv` is the f32 rounding of the f64 reciprocal: `inv = (1/d)(1 + δ)`, |δ| ≤ 1.01·u.
/// * Near planes: `c_n ≤ −o·inv − 2⁻¹⁴¹` ([`fused_constants`]), so the fused sum's exact value
///   is below `X_n = (p − o)·inv = T(1 + δ)` by at least 2⁻¹⁴¹; its one rounding adds at most
///   u·|X_n|, or 2⁻¹⁵⁰ for a subnormal result. So `tn ≤ T(1 + 2.03u)` for T ≥ 0, and
///   `tn < 0` for T < 0.
/// * Far planes use `inv_f`, of the sign of `inv` and magnitude at least |inv|·[`FUSED_FAR`]
///   (= 1 + 2⁻¹⁹), and `c_f ≥ −o·inv_f + 2⁻¹⁴¹`: by the same argument
///   `tf ≥ T(1 + δ)(1 + 2⁻¹⁹)(1 − u) ≥ T(1 + 2⁻¹⁹ − 2.03u)` and `tf > 0` for T ≥ 0.
/// * A box crossed at some `t` in `(t_min, t_max)` has `T_n ≤ t ≤ T_f` for the near plane
///   of every axis and the far plane of every axis, so `T_f > t_min ≥ 0`. If `T_n ≥ 0`:
///   `tn ≤ T_n(1 + 2.03u) ≤ T_f(1 + 2.03u) ≤ tf`, because 2⁻¹⁹ = 32u > 4.06u; if `T_n < 0`,
///   `tn < 0 ≤ tf`. `t_min`'s f32 form is at most `t_min`, and [`box_t_max`] rounds `t_max`
///   up by more than 2.03u, so the comparisons with them keep the box too. Overflow rounds towards ±∞ monotonically and keeps every inequality.
///
/// `OCT` is the ray's octant (bit `axis` set where the direction is negative, see [`octant`]):
/// each octant has its own copy of the traversal, so that the near and far planes of a node
/// are fixed offsets rather than per-ray indices (which took registers and a load each).
#[cfg(target_arch = "x86_64")]
struct Fused<const OCT: usize>;

/// The octant of a framed ray: bit `axis` is set where its direction is negative (its near
/// plane on that axis is the upper one).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn octant(ray: &FusedFrame) -> usize {
    ray.octant
}

/// Calls `$f::<OCT, _>$args` for the octant `$oct` (0 to 7).
#[cfg(target_arch = "x86_64")]
macro_rules! by_octant {
    ($oct:expr, if $c:ident { $a:ident } else { $b:ident }, $args:tt) => {
        match ($oct, $c) {
            (0, true) => by_octant!(@call $a, 0, $args),
            (1, true) => by_octant!(@call $a, 1, $args),
            (2, true) => by_octant!(@call $a, 2, $args),
            (3, true) => by_octant!(@call $a, 3, $args),
            (4, true) => by_octant!(@call $a, 4, $args),
            (5, true) => by_octant!(@call $a, 5, $args),
            (6, true) => by_octant!(@call $a, 6, $args),
            (_, true) => by_octant!(@call $a, 7, $args),
            (0, false) => by_octant!(@call $b, 0, $args),
            (1, false) => by_octant!(@call $b, 1, $args),
            (2, false) => by_octant!(@call $b, 2, $args),
            (3, false) => by_octant!(@call $b, 3, $args),
            (4, false) => by_octant!(@call $b, 4, $args),
            (5, false) => by_octant!(@call $b, 5, $args),
            (6, false) => by_octant!(@call $b, 6, $args),
            (_, false) => by_octant!(@call $b, 7, $args),
        }
    };
    (@call $f:ident, $k:literal, ($($arg:expr),*)) => {
        $f::<$k, _>($($arg),*)
    };
}
#[cfg(target_arch = "x86_64")]
use by_octant;

/// The far-plane factor of [`Fused`].
const FUSED_FAR: f64 = 1.0 + 1.0 / (1u64 << 19) as f64;

/// Per-ray data of the [`Fused`] test, on each axis: the inverse for near and for far planes
/// and the matching constants `c`.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct FusedRay {
    inv: [std::arch::x86_64::__m256; 3],
    inv_far: [std::arch::x86_64::__m256; 3],
    c_near: [std::arch::x86_64::__m256; 3],
    c_far: [std::arch::x86_64::__m256; 3],
    t_min: std::arch::x86_64::__m256,
}

/// Relative margin of [`Fused`]'s per-ray constants: a few f32 roundings (2⁻²⁴ each) and far
/// more than the f64 ones.
const FUSED_MARGIN: f64 = 1.0 / (1u64 << 22) as f64;
/// Absolute margin of [`Fused`]'s constants, 2⁻¹⁴⁰: more than a subnormal f32 rounding (2⁻¹⁵⁰).
const FUSED_TINY: f64 = f64::from_bits((1023 - 140) << 52);

/// `(c_n, c_f)` with `c_n ≤ −o·i_n − 2⁻¹⁴¹` and `c_f ≥ −o·i_f + 2⁻¹⁴¹`, without branches: the f64
/// products (relative error 2⁻⁵³) pushed outward by [`FUSED_MARGIN`] and [`FUSED_TINY`] before
/// their rounding to f32 (relative error 2⁻²⁴, absolute 2⁻¹⁵⁰ when subnormal). In space this
/// moves the origin by about 2⁻²²·|o| on each axis, which costs nothing measurable in culling.
#[inline(always)]
fn fused_constants(o: f64, i_n: f32, i_f: f32) -> (f32, f32) {
    let p = o * f64::from(i_n);
    let q = o * f64::from(i_f);
    (
        (-p - p.abs() * FUSED_MARGIN - FUSED_TINY) as f32,
        (-q + q.abs() * FUSED_MARGIN + FUSED_TINY) as f32,
    )
}

#[cfg(target_arch = "x86_64")]
impl<const OCT: usize> SlabTest for Fused<OCT> {
    type Input = FusedFrame;
    type Ray = FusedRay;

    #[inline(always)]
    fn prepare(ray: &FusedFrame, t_min: f64) -> FusedRay {
        use std::arch::x86_64::_mm256_set1_ps as splat;
        let mut inv = [0.0f32; 3];
        let mut inv_far = [0.0f32; 3];
        let mut c_near = [0.0f32; 3];
        let mut c_far = [0.0f32; 3];
        for axis in 0..3 {
            let i = ray.inv[axis] as f32;
            // Magnitude at least |i|·(1 + 2⁻¹⁹): 2⁻¹⁸ more than the f64 inverse, less two f32
            // roundings of 2⁻²⁴.
            let f = (ray.inv[axis] * (2.0 * FUSED_FAR - 1.0)) as f32;
            inv[axis] = i;
            inv_far[axis] = f;
            (c_near[axis], c_far[axis]) = fused_constants(ray.org[axis], i, f);
        }
        // SAFETY: only instantiated inside functions compiled for (and called with) AVX2.
        unsafe {
            FusedRay {
                inv: inv.map(|x| splat(x)),
                inv_far: inv_far.map(|x| splat(x)),
                c_near: c_near.map(|x| splat(x)),
                c_far: c_far.map(|x| splat(x)),
                // At most t_min (t_min ≥ 0), without a branch.
                t_min: splat((t_min * (1.0 - FUSED_MARGIN) - FUSED_TINY) as f32),
            }
        }
    }

    #[inline(always)]
    fn test(node: &Node8, ray: &FusedRay, t_max32: f32) -> ([f32; WIDTH], u32) {
        // SAFETY: only instantiated inside functions compiled for (and called with) AVX2 and FMA.
        unsafe { slab_fused::<OCT>(node, ray, t_max32) }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn slab_fused<const OCT: usize>(
    node: &Node8,
    ray: &FusedRay,
    t_max32: f32,
) -> ([f32; WIDTH], u32) {
    use std::arch::x86_64::*;
    // SAFETY: each plane is 32 aligned readable bytes (Node8 is 32-byte aligned).
    let plane = |k: usize| unsafe { _mm256_load_ps(node.planes[k].as_ptr()) };
    let neg = |axis: usize| (OCT >> axis) & 1;
    let t = |axis: usize| {
        (
            _mm256_fmadd_ps(plane(2 * axis + neg(axis)), ray.inv[axis], ray.c_near[axis]),
            _mm256_fmadd_ps(
                plane(2 * axis + 1 - neg(axis)),
                ray.inv_far[axis],
                ray.c_far[axis],
            ),
        )
    };
    let ((nx, fx), (ny, fy), (nz, fz)) = (t(0), t(1), t(2));
    // No NaN can occur (see Fused), so the order of the operands does not matter; pairs keep
    // the chain short.
    let near = _mm256_max_ps(_mm256_max_ps(nx, ny), _mm256_max_ps(nz, ray.t_min));
    let far = _mm256_min_ps(
        _mm256_min_ps(fx, fy),
        _mm256_min_ps(fz, _mm256_set1_ps(t_max32)),
    );
    let hit = _mm256_cmp_ps::<_CMP_LE_OQ>(near, far);
    let mut out = [0.0; WIDTH];
    // SAFETY: out is 32 writable bytes.
    unsafe { _mm256_storeu_ps(out.as_mut_ptr(), near) };
    (out, _mm256_movemask_ps(hit) as u32)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn closest_fused<const OCT: usize, F: ClosestLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &FusedFrame,
    t_min: f64,
    t_max: f64,
    leaf: F,
) {
    closest_impl::<Fused<OCT>, F>(nodes, root, ray, t_min, t_max, leaf)
}

/// [`closest_fused`] compiled with AVX-512F and VL as well: the same 256-bit operations, but
/// with 32 vector registers the per-ray constants of the slab test are not spilled.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
unsafe fn closest_fused512<const OCT: usize, F: ClosestLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &FusedFrame,
    t_min: f64,
    t_max: f64,
    leaf: F,
) {
    closest_impl::<Fused<OCT>, F>(nodes, root, ray, t_min, t_max, leaf)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn any_fused<const OCT: usize, F: AnyLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &FusedFrame,
    t_min: f64,
    t_max: f64,
    leaf: F,
) -> bool {
    any_impl::<Fused<OCT>, F>(nodes, root, ray, t_min, t_max, leaf)
}

/// [`any_fused`] with AVX-512F and VL (see [`closest_fused512`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
unsafe fn any_fused512<const OCT: usize, F: AnyLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &FusedFrame,
    t_min: f64,
    t_max: f64,
    leaf: F,
) -> bool {
    any_impl::<Fused<OCT>, F>(nodes, root, ray, t_min, t_max, leaf)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn closest_avx2<F: ClosestLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &FrameRay,
    t_min: f64,
    t_max: f64,
    leaf: F,
) {
    closest_impl::<Avx2, F>(nodes, root, ray, t_min, t_max, leaf)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn any_avx2<F: AnyLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &FrameRay,
    t_min: f64,
    t_max: f64,
    leaf: F,
) -> bool {
    any_impl::<Avx2, F>(nodes, root, ray, t_min, t_max, leaf)
}

/// What a closest-hit traversal does at a leaf: test slots `start..start + count` and return the
/// new `t_max` when something there is hit closer than `t_max`. A trait rather than a closure so
/// that an implementation can be `#[inline(always)]`: then the whole traversal, leaf tests
/// included, is compiled into the one AVX2 function.
pub(crate) trait ClosestLeaf {
    fn visit(&mut self, start: u32, count: u32, t_max: f64) -> Option<f64>;
}

/// What an any-hit traversal does at a leaf: whether something in slots `start..start + count`
/// is hit.
pub(crate) trait AnyLeaf {
    fn visit(&mut self, start: u32, count: u32) -> bool;
}

/// A closure as a leaf visitor.
pub(crate) struct Visit<F>(pub F);

impl<F: FnMut(u32, u32, f64) -> Option<f64>> ClosestLeaf for Visit<F> {
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32, t_max: f64) -> Option<f64> {
        (self.0)(start, count, t_max)
    }
}

impl<F: FnMut(u32, u32) -> bool> AnyLeaf for Visit<F> {
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32) -> bool {
        (self.0)(start, count)
    }
}

/// A traversal stack that is not cleared on entry (4 KiB of zeroes per ray would cost more than
/// the traversal of a small scene).
struct Stack<T: Copy> {
    items: [MaybeUninit<T>; STACK],
    len: usize,
}

impl<T: Copy> Stack<T> {
    #[inline(always)]
    const fn new() -> Self {
        Stack {
            items: [const { MaybeUninit::uninit() }; STACK],
            len: 0,
        }
    }

    #[inline(always)]
    fn push(&mut self, x: T) {
        // The depth bound (see STACK) keeps this in range; the index check stays as a guard.
        self.items[self.len] = MaybeUninit::new(x);
        self.len += 1;
    }

    #[inline(always)]
    fn pop(&mut self) -> Option<T> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        // SAFETY: items below len were written by push.
        Some(unsafe { self.items[self.len].assume_init() })
    }
}

#[inline(always)]
fn closest_impl<T: SlabTest, F: ClosestLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &T::Input,
    t_min: f64,
    mut t_max: f64,
    mut leaf: F,
) {
    let ray = T::prepare(ray, t_min);
    let mut t_max32 = box_t_max(t_max);
    let mut stack = Stack::<(u32, f32)>::new();
    let mut cur = root;
    loop {
        if is_leaf(cur) {
            let (start, count) = leaf_range(cur);
            if let Some(t) = leaf.visit(start, count, t_max) {
                t_max = t;
                t_max32 = box_t_max(t);
            }
        } else {
            // SAFETY: inner references are those of nodes the build emitted into `nodes`
            // (`collapse`, `collapse_parallel`, [`inner_ref`]), and the root is one; a bounds
            // check per visit would sit on the chain from a child reference to its node's loads.
            let node = unsafe { node_at(nodes, cur) };
            let (near, mut mask) = T::test(node, &ray, t_max32);
            if mask != 0 {
                let first = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                if mask == 0 {
                    cur = node.child[first];
                    continue;
                }
                let second = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                if mask == 0 {
                    // Two children (the commonest case after one): the nearer first, the first
                    // of equals first, as the sort below would.
                    let (a, b) = (
                        (node.child[first], near[first]),
                        (node.child[second], near[second]),
                    );
                    let (next, later) = if b.1 < a.1 { (b, a) } else { (a, b) };
                    stack.push(later);
                    cur = next.0;
                    continue;
                }
                let third = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let mut hits = [(0u32, 0.0f32); WIDTH];
                hits[0] = (node.child[first], near[first]);
                hits[1] = (node.child[second], near[second]);
                hits[2] = (node.child[third], near[third]);
                // Three or more children: the first three in order by a stable bubble sort of
                // selects (no branch to mispredict; equal distances keep the slot order), the
                // rest by insertion (at most 8).
                let cswap = |hits: &mut [(u32, f32); WIDTH], i: usize| {
                    let (a, b) = (hits[i], hits[i + 1]);
                    let swap = b.1 < a.1;
                    hits[i] = std::hint::select_unpredictable(swap, b, a);
                    hits[i + 1] = std::hint::select_unpredictable(swap, a, b);
                };
                cswap(&mut hits, 0);
                cswap(&mut hits, 1);
                cswap(&mut hits, 0);
                let mut k = 3;
                while mask != 0 {
                    let c = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    let e = (node.child[c], near[c]);
                    let mut j = k;
                    while j > 0 && hits[j - 1].1 > e.1 {
                        hits[j] = hits[j - 1];
                        j -= 1;
                    }
                    hits[j] = e;
                    k += 1;
                }
                // Farthest first onto the stack; continue with the nearest.
                for &h in hits[1..k].iter().rev() {
                    stack.push(h);
                }
                cur = hits[0].0;
                continue;
            }
        }
        // Pop the next child still in front of the closest hit.
        loop {
            let Some((r, near)) = stack.pop() else {
                return;
            };
            if near <= t_max32 {
                cur = r;
                break;
            }
        }
    }
}

#[inline(always)]
fn any_impl<T: SlabTest, F: AnyLeaf>(
    nodes: &[Node8],
    root: u32,
    ray: &T::Input,
    t_min: f64,
    t_max: f64,
    mut leaf: F,
) -> bool {
    let ray = T::prepare(ray, t_min);
    let t_max32 = box_t_max(t_max);
    let mut stack = Stack::<u32>::new();
    let mut cur = root;
    loop {
        if is_leaf(cur) {
            let (start, count) = leaf_range(cur);
            if leaf.visit(start, count) {
                return true;
            }
        } else {
            // SAFETY: inner references are those of nodes the build emitted into `nodes`
            // (`collapse`, `collapse_parallel`, [`inner_ref`]), and the root is one; a bounds
            // check per visit would sit on the chain from a child reference to its node's loads.
            let node = unsafe { node_at(nodes, cur) };
            let (_, mut mask) = T::test(node, &ray, t_max32);
            if mask != 0 {
                let first = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                while mask != 0 {
                    let c = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    stack.push(node.child[c]);
                }
                cur = node.child[first];
                continue;
            }
        }
        match stack.pop() {
            Some(r) => cur = r,
            None => return false,
        }
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;

    /// A small deterministic generator (xorshift*), so the test needs no dependency.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }

        /// A dyadic number `k / 2⁸` with |k| < 2¹⁰, times `scale`: few enough bits that the
        /// points below are exact in f64 and in f32.
        fn dyadic(&mut self, scale: f64) -> f64 {
            let k = (self.next() % 2047) as f64 - 1023.0;
            k / 256.0 * scale
        }
    }

    /// [`box_t_max`] is never below the f32 rounding upward of the widened `t_max` (what
    /// [`f32_up`] gives, the bound the slab tests' proofs ask for), and at most a few f32 steps
    /// above it, for `t_max` from 0 over the subnormal, normal and overflowing ranges.
    #[test]
    fn box_t_max_rounds_up_by_a_few_steps() {
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let mut values = vec![
            0.0,
            f64::MIN_POSITIVE,
            1e-300,
            1.0,
            3.4e38,
            f64::MAX,
            f64::INFINITY,
        ];
        for _ in 0..200_000 {
            // Random bits of a positive f64, so every exponent and mantissa is covered.
            values.push(f64::from_bits(rng.next() >> 1));
        }
        for t in values {
            if t.is_nan() {
                continue;
            }
            let exact = t * f64::from(ROBUST_FAR32) + f64::from(TINY32);
            let up = f32_up(exact);
            let b = box_t_max(t);
            assert!(b >= up, "{t:e}: {b:e} below {up:e}");
            if up.is_finite() && up < f32::MAX {
                let steps = b.to_bits() - up.to_bits();
                assert!(steps <= 8, "{t:e}: {steps} steps above");
            }
        }
        assert!(box_t_max(f64::NAN).is_nan());
    }

    /// The fused f32 slab test keeps every box that a ray touches at some `t` in
    /// `(t_min, t_max)`, also when it only grazes a face, an edge or a corner; and it drops
    /// boxes the ray clearly misses. Rays and boxes are dyadic, so the touching point
    /// `o + t·d` is exact and lies on the faces exactly.
    #[test]
    fn fused_slab_test_keeps_every_touched_box() {
        if !(has_avx2() && has_fma()) {
            eprintln!("skipped: the CPU has no AVX2 and FMA");
            return;
        }
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let (mut kept, mut dropped) = (0, 0);
        for round in 0..20_000 {
            // Scales from 2⁻²⁰ to 2²⁰ (powers of two keep everything exact).
            let scale = f64::from_bits((1023 + (round % 41) as u64 - 20) << 52);
            let o = DVec3::new(rng.dyadic(scale), rng.dyadic(scale), rng.dyadic(scale));
            let mut d = DVec3::new(rng.dyadic(1.0), rng.dyadic(1.0), rng.dyadic(1.0));
            if d.abs().min_element() == 0.0 {
                d += DVec3::splat(1.0 / 256.0);
            }
            let ray = Ray::new(o, d);
            let Some(framed) = BoxRay::new(&ray).in_frame_fused(&Frame::default()) else {
                continue;
            };
            // A touching parameter t0 = j/16 in (t_min, t_max), exact with the dyadics above.
            let t0 = (1 + rng.next() % 64) as f64 / 16.0 * scale;
            let (t_min, t_max) = if round % 3 == 0 {
                (0.0, f64::INFINITY)
            } else {
                (t0 * 0.5, t0 * 2.0)
            };
            let p = o + d * t0;
            let mut node = Node8::EMPTY;
            for slot in 0..WIDTH {
                // Each axis: the point on the lower face, the upper face, or inside.
                let mut b = Box32 {
                    lo: glam::Vec4::ZERO,
                    hi: glam::Vec4::ZERO,
                };
                for axis in 0..3 {
                    let x = p[axis] as f32;
                    assert_eq!(f64::from(x), p[axis], "the point must be exact in f32");
                    let w = (1 + rng.next() % 8) as f32 * scale as f32;
                    (b.lo[axis], b.hi[axis]) = match rng.next() % 3 {
                        0 => (x, x + w),
                        1 => (x - w, x),
                        _ => (x - w, x + w),
                    };
                }
                if slot >= 6 {
                    // Clearly missed: moved by s = 40·scale along an axis a with
                    // |d_a| ≤ |d_m|/4 (m the dominant axis). Inside the moved slab the ray is
                    // at least s − w from p on axis a, so |t − t0| ≥ (s − w)/|d_a|, while
                    // the box keeps it within w of p on axis m, |t − t0| ≤ w/|d_m|: both
                    // hold only if s ≤ w(1 + |d_a|/|d_m|) ≤ 1.25·w, and w ≤ 8·scale.
                    let axis = (rng.next() % 3) as usize;
                    if d[axis].abs() > d.abs().max_element() * 0.25 {
                        continue;
                    }
                    let shift = 40.0 * scale as f32;
                    b.lo[axis] += shift;
                    b.hi[axis] += shift;
                }
                node.set(slot, &b, 0, &Frame::default());
            }
            let test = |node: &Node8| -> u32 {
                macro_rules! with {
                    ($k:literal) => {{
                        let fused = Fused::<$k>::prepare(&framed, t_min);
                        // SAFETY: the CPU has AVX2 and FMA (checked above).
                        unsafe { slab_fused::<$k>(node, &fused, box_t_max(t_max)) }.1
                    }};
                }
                match octant(&framed) {
                    0 => with!(0),
                    1 => with!(1),
                    2 => with!(2),
                    3 => with!(3),
                    4 => with!(4),
                    5 => with!(5),
                    6 => with!(6),
                    _ => with!(7),
                }
            };
            let mask = test(&node);
            for slot in 0..WIDTH {
                let empty = node.planes[0][slot] == f32::INFINITY;
                let hit = mask & (1 << slot) != 0;
                if slot < 6 {
                    assert!(hit, "touched box {slot} dropped: o {o} d {d} t0 {t0}");
                    kept += 1;
                } else if !empty {
                    assert!(!hit, "missed box {slot} kept: o {o} d {d} t0 {t0}");
                    dropped += 1;
                } else {
                    assert!(!hit, "empty slot {slot} kept");
                }
            }
        }
        assert!(
            kept > 50_000 && dropped > 1_000,
            "{kept} kept, {dropped} dropped"
        );
    }
}
