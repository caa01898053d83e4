//! The 4-wide BVH: f32 node boxes rounded outward, robust slab test, closest- and any-hit traversal.

use super::aabb::{Aabb, Ray, f32_down, f32_up, gamma};
use super::build::{BNode, build_binary};

/// Largest leaf; a leaf's size is stored in 3 bits of a child reference.
pub(crate) const MAX_LEAF: usize = 8;
/// Capacity of the traversal stack. The build bounds the binary depth at 48 SAH levels plus
/// 28 median levels, and each 4-wide level pushes at most 3 entries: 3 × 76 < 256.
const STACK: usize = 256;
/// Ize's factor for the far slab distance. Boxes are stored relative to the BVH's centre, so the
/// ray origin is moved there first; that rounding, the subtraction, the product and the reciprocal
/// each round once, and the part of the origin's rounding that is not relative to the slab
/// distance is covered by padding the boxes ([`box_pad`]). So t_far · (1 + 2γ₅) bounds the
/// exact t_far of the stored box from above, and no box the ray crosses is missed.
const ROBUST_FAR: f64 = 1.0 + 2.0 * gamma(5);

const LEAF_BIT: u32 = 1 << 31;

/// A child reference: an inner node index, or a leaf `(start, count)` into the primitive order.
#[inline(always)]
fn leaf_ref(start: u32, count: u32) -> u32 {
    debug_assert!((1..=MAX_LEAF as u32).contains(&count) && start < (1 << 28));
    LEAF_BIT | ((count - 1) << 28) | start
}

#[inline(always)]
fn is_leaf(r: u32) -> bool {
    r & LEAF_BIT != 0
}

#[inline(always)]
fn leaf_range(r: u32) -> (u32, u32) {
    (r & ((1 << 28) - 1), ((r >> 28) & 7) + 1)
}

/// Four children: their boxes in structure-of-arrays form (f32, rounded outward) and references.
/// An unused slot has an empty box, which no ray hits.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(crate) struct Node4 {
    /// `lo[axis][child]`.
    lo: [[f32; 4]; 3],
    /// `hi[axis][child]`.
    hi: [[f32; 4]; 3],
    child: [u32; 4],
}

impl Node4 {
    const EMPTY: Node4 = Node4 {
        lo: [[f32::INFINITY; 4]; 3],
        hi: [[f32::NEG_INFINITY; 4]; 3],
        child: [0; 4],
    };

    /// Stores box `b` (relative to `frame`) and reference `child` in `slot`.
    fn set(&mut self, slot: usize, b: &Aabb, child: u32, frame: &Frame) {
        for axis in 0..3 {
            self.lo[axis][slot] = f32_down(b.min[axis] - frame.centre[axis] - frame.pad);
            self.hi[axis][slot] = f32_up(b.max[axis] - frame.centre[axis] + frame.pad);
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
    nodes: Vec<Node4>,
    /// Leaves index this: `order[slot]` is the caller's primitive index.
    order: Vec<u32>,
    bounds: Option<Aabb>,
    /// The root node (always an inner node).
    root: u32,
    frame: Frame,
}

/// Per-ray data for the slab test.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BoxRay {
    org: [f64; 3],
    inv: [f64; 3],
    neg: [bool; 3],
}

impl BoxRay {
    /// The ray with its origin moved into `frame` (see [`ROBUST_FAR`] for why that is safe).
    #[inline(always)]
    fn in_frame(&self, frame: &Frame) -> BoxRay {
        BoxRay {
            org: [
                self.org[0] - frame.centre[0],
                self.org[1] - frame.centre[1],
                self.org[2] - frame.centre[2],
            ],
            ..*self
        }
    }

    #[inline]
    pub(crate) fn new(ray: &Ray) -> BoxRay {
        let inv = ray.dir.recip();
        BoxRay {
            org: ray.origin.to_array(),
            inv: inv.to_array(),
            // Decided on the sign bit so that -0 (inverse -∞) takes the mirrored slab order.
            neg: [
                ray.dir.x.is_sign_negative(),
                ray.dir.y.is_sign_negative(),
                ray.dir.z.is_sign_negative(),
            ],
        }
    }
}

impl Bvh {
    /// Builds a BVH over primitives with the given boxes (binned SAH, in parallel for large inputs).
    /// Primitive `i` is the one with box `bounds[i]`. Empty boxes are never hit.
    pub fn build(bounds: &[Aabb]) -> Bvh {
        Bvh::build_with_leaf(bounds, 4)
    }

    /// [`Bvh::build`] taking the boxes by value: they are freed before the binary tree is
    /// collapsed into 4-wide nodes, which lowers the peak memory of building a big mesh.
    pub fn build_owned(bounds: Vec<Aabb>) -> Bvh {
        let _timer = crate::stats::PhaseTimer::start(crate::stats::Phase::BuildBvh);
        let built = build_binary(&bounds, 4);
        drop(bounds);
        Bvh::from_binary(built)
    }

    /// [`Bvh::build`] with leaves of at most `max_leaf` (clamped to 1..=8) primitives.
    pub fn build_with_leaf(bounds: &[Aabb], max_leaf: usize) -> Bvh {
        let _timer = crate::stats::PhaseTimer::start(crate::stats::Phase::BuildBvh);
        Bvh::from_binary(build_binary(bounds, max_leaf.clamp(1, MAX_LEAF)))
    }

    fn from_binary(built: super::build::Built) -> Bvh {
        let Some(root) = built.root else {
            return Bvh::default();
        };
        let frame = Frame::new(root.bounds());
        let mut nodes = Vec::with_capacity(built.order.len() / 6 + 1);
        let top = collapse(&root, &mut nodes, &frame);
        let mut root_ref = 0;
        if is_leaf(top) {
            // Keep the traversal uniform: the root is always an inner node.
            let mut n = Node4::EMPTY;
            n.set(0, root.bounds(), top, &frame);
            nodes.push(n);
        } else {
            root_ref = top;
        }
        nodes.shrink_to_fit();
        Bvh {
            nodes,
            order: built.order,
            bounds: Some(*root.bounds()),
            root: root_ref,
            frame,
        }
    }

    /// Number of primitives.
    pub fn len(&self) -> usize {
        self.order.len()
    }

    /// Whether the BVH holds no primitive.
    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// The box of all primitives (`None` when empty).
    pub fn bounds(&self) -> Option<Aabb> {
        self.bounds
    }

    /// Bytes held by the nodes and the primitive order.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.capacity() * size_of::<Node4>() + self.order.capacity() * 4
    }

    /// Number of 4-wide nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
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
        mut hit: F,
    ) -> Option<(u32, f64)> {
        let mut best = None;
        let order = &self.order;
        self.closest_slots(&BoxRay::new(ray), t_min, t_max, |start, count, t_max| {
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
        });
        best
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
        self.any_slots(&BoxRay::new(ray), t_min, t_max, |start, count| {
            (start..start + count).any(|slot| hit(order[slot as usize], t_max))
        })
    }

    /// Closest-hit traversal over leaf slot ranges: `leaf(start, count, t_max)` returns the new
    /// `t_max` when something in the leaf is hit closer.
    #[inline]
    pub(crate) fn closest_slots<F: FnMut(u32, u32, f64) -> Option<f64>>(
        &self,
        ray: &BoxRay,
        t_min: f64,
        t_max: f64,
        leaf: F,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        let ray = &ray.in_frame(&self.frame);
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { closest_avx2(&self.nodes, self.root, ray, t_min, t_max, leaf) };
        }
        closest_impl::<Scalar, F>(&self.nodes, self.root, ray, t_min, t_max, leaf)
    }

    /// Any-hit traversal over leaf slot ranges: stops when `leaf(start, count)` returns true.
    #[inline]
    pub(crate) fn any_slots<F: FnMut(u32, u32) -> bool>(
        &self,
        ray: &BoxRay,
        t_min: f64,
        t_max: f64,
        leaf: F,
    ) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let ray = &ray.in_frame(&self.frame);
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { any_avx2(&self.nodes, self.root, ray, t_min, t_max, leaf) };
        }
        any_impl::<Scalar, F>(&self.nodes, self.root, ray, t_min, t_max, leaf)
    }

    /// Closest-hit traversal forced onto the portable slab test (for tests and measurements).
    #[doc(hidden)]
    pub fn closest_scalar<F: FnMut(u32, f64) -> Option<f64>>(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        mut hit: F,
    ) -> Option<(u32, f64)> {
        if self.nodes.is_empty() {
            return None;
        }
        let mut best = None;
        let order = &self.order;
        closest_impl::<Scalar, _>(
            &self.nodes,
            self.root,
            &BoxRay::new(ray).in_frame(&self.frame),
            t_min,
            t_max,
            |start, count, t_max| {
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
            },
        );
        best
    }
}

/// Emits the 4-wide subtree for `node` (pre-order, so a parent precedes its children) and returns
/// its child reference. Each 4-wide node takes a binary node's children and keeps opening the
/// largest inner one among them until it has four.
fn collapse(node: &BNode, nodes: &mut Vec<Node4>, frame: &Frame) -> u32 {
    let kids = match node {
        BNode::Leaf { start, count, .. } => return leaf_ref(*start, *count),
        BNode::Inner { kids, .. } => kids,
    };
    let mut group: Vec<&BNode> = vec![&kids[0], &kids[1]];
    while group.len() < 4 {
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
    let index = nodes.len();
    nodes.push(Node4::EMPTY);
    for (slot, kid) in group.into_iter().enumerate() {
        let r = collapse(kid, nodes, frame);
        let b = *kid.bounds();
        nodes[index].set(slot, &b, r, frame);
    }
    index as u32
}

/// A slab test of one ray against the four boxes of a node: entry distances and a hit mask.
trait SlabTest {
    fn test(node: &Node4, ray: &BoxRay, t_min: f64, t_max: f64) -> ([f64; 4], u32);
}

/// The portable slab test.
struct Scalar;

impl SlabTest for Scalar {
    #[inline(always)]
    fn test(node: &Node4, ray: &BoxRay, t_min: f64, t_max: f64) -> ([f64; 4], u32) {
        let mut near = [t_min; 4];
        let mut far = [t_max; 4];
        for axis in 0..3 {
            let (n, f) = if ray.neg[axis] {
                (&node.hi[axis], &node.lo[axis])
            } else {
                (&node.lo[axis], &node.hi[axis])
            };
            for c in 0..4 {
                // f64::max/min drop a NaN operand: a ray in a slab's plane is inside the slab.
                let tn = (f64::from(n[c]) - ray.org[axis]) * ray.inv[axis];
                let tf = (f64::from(f[c]) - ray.org[axis]) * ray.inv[axis] * ROBUST_FAR;
                near[c] = near[c].max(tn);
                far[c] = far[c].min(tf);
            }
        }
        let mut mask = 0;
        for c in 0..4 {
            mask |= ((near[c] <= far[c]) as u32) << c;
        }
        (near, mask)
    }
}

#[cfg(target_arch = "x86_64")]
struct Avx2;

#[cfg(target_arch = "x86_64")]
impl SlabTest for Avx2 {
    #[inline(always)]
    fn test(node: &Node4, ray: &BoxRay, t_min: f64, t_max: f64) -> ([f64; 4], u32) {
        // SAFETY: only instantiated inside functions compiled for (and called with) AVX2.
        unsafe { slab_avx2(node, ray, t_min, t_max) }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn slab_avx2(node: &Node4, ray: &BoxRay, t_min: f64, t_max: f64) -> ([f64; 4], u32) {
    use std::arch::x86_64::*;
    let mut near = _mm256_set1_pd(t_min);
    let mut far = _mm256_set1_pd(t_max);
    let robust = _mm256_set1_pd(ROBUST_FAR);
    for axis in 0..3 {
        let (n, f) = if ray.neg[axis] {
            (&node.hi[axis], &node.lo[axis])
        } else {
            (&node.lo[axis], &node.hi[axis])
        };
        let o = _mm256_set1_pd(ray.org[axis]);
        let inv = _mm256_set1_pd(ray.inv[axis]);
        // SAFETY: [f32; 4] is 16 readable bytes.
        let (n, f) = unsafe { (_mm_loadu_ps(n.as_ptr()), _mm_loadu_ps(f.as_ptr())) };
        let tn = _mm256_mul_pd(_mm256_sub_pd(_mm256_cvtps_pd(n), o), inv);
        let tf = _mm256_mul_pd(
            _mm256_mul_pd(_mm256_sub_pd(_mm256_cvtps_pd(f), o), inv),
            robust,
        );
        // max/min return the second operand when either is NaN: a NaN slab distance (ray in the
        // slab's plane) leaves the running interval as it was.
        near = _mm256_max_pd(tn, near);
        far = _mm256_min_pd(tf, far);
    }
    let hit = _mm256_cmp_pd::<_CMP_LE_OQ>(near, far);
    let mut out = [0.0; 4];
    // SAFETY: out is 32 writable bytes.
    unsafe { _mm256_storeu_pd(out.as_mut_ptr(), near) };
    (out, _mm256_movemask_pd(hit) as u32)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn closest_avx2<F: FnMut(u32, u32, f64) -> Option<f64>>(
    nodes: &[Node4],
    root: u32,
    ray: &BoxRay,
    t_min: f64,
    t_max: f64,
    leaf: F,
) {
    closest_impl::<Avx2, F>(nodes, root, ray, t_min, t_max, leaf)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn any_avx2<F: FnMut(u32, u32) -> bool>(
    nodes: &[Node4],
    root: u32,
    ray: &BoxRay,
    t_min: f64,
    t_max: f64,
    leaf: F,
) -> bool {
    any_impl::<Avx2, F>(nodes, root, ray, t_min, t_max, leaf)
}

#[inline(always)]
fn closest_impl<T: SlabTest, F: FnMut(u32, u32, f64) -> Option<f64>>(
    nodes: &[Node4],
    root: u32,
    ray: &BoxRay,
    t_min: f64,
    mut t_max: f64,
    mut leaf: F,
) {
    let mut stack = [(0u32, 0.0f64); STACK];
    let mut sp = 0usize;
    let mut cur = root;
    loop {
        if is_leaf(cur) {
            let (start, count) = leaf_range(cur);
            if let Some(t) = leaf(start, count, t_max) {
                t_max = t;
            }
        } else {
            let node = &nodes[cur as usize];
            let (near, mut mask) = T::test(node, ray, t_min, t_max);
            if mask != 0 {
                // Sort the hit children by entry distance (at most four: insertion sort).
                let mut hits = [(0u32, 0.0f64); 4];
                let mut k = 0;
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
                    stack[sp] = h;
                    sp += 1;
                }
                cur = hits[0].0;
                continue;
            }
        }
        // Pop the next child still in front of the closest hit.
        loop {
            if sp == 0 {
                return;
            }
            sp -= 1;
            let (r, near) = stack[sp];
            if near <= t_max {
                cur = r;
                break;
            }
        }
    }
}

#[inline(always)]
fn any_impl<T: SlabTest, F: FnMut(u32, u32) -> bool>(
    nodes: &[Node4],
    root: u32,
    ray: &BoxRay,
    t_min: f64,
    t_max: f64,
    mut leaf: F,
) -> bool {
    let mut stack = [0u32; STACK];
    let mut sp = 0usize;
    let mut cur = root;
    loop {
        if is_leaf(cur) {
            let (start, count) = leaf_range(cur);
            if leaf(start, count) {
                return true;
            }
        } else {
            let node = &nodes[cur as usize];
            let (_, mut mask) = T::test(node, ray, t_min, t_max);
            if mask != 0 {
                let first = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                while mask != 0 {
                    let c = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    stack[sp] = node.child[c];
                    sp += 1;
                }
                cur = node.child[first];
                continue;
            }
        }
        if sp == 0 {
            return false;
        }
        sp -= 1;
        cur = stack[sp];
    }
}
