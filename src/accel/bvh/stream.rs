//! Closest-hit traversal of a batch of rays in packets: up to four rays of one octant walk the
//! tree together, one node test for all of them and one decision per node where single rays
//! take one each (a single-ray traversal is one chain of dependent loads, tests and
//! hard-to-predict branches, ~30 cycles a node). Each ray keeps its own closest distance and
//! its own leaf tests, so it finds the same closest distance as alone; where the packet's
//! order of leaves could pick a different one of several triangles at exactly that distance,
//! the ray is traced again alone ([`Bvh::closest_slots`]), so every hit is the single-ray one.

use super::{BoxRay, Bvh, ClosestLeaf};
#[cfg(target_arch = "x86_64")]
use super::{
    FUSED_AVX512, FUSED_NONE, Fused, FusedFrame, FusedRay, Node8, SlabTest, Stack, WIDTH,
    box_t_max, by_octant, fused_level, is_leaf, leaf_range, node_at,
};

/// What a batched closest-hit traversal does at a leaf for ray `ray` of the batch: as
/// [`ClosestLeaf::visit`], one visitor state per ray.
pub(crate) trait BatchLeaf {
    fn visit(&mut self, ray: usize, start: u32, count: u32, t_max: f64) -> Option<f64>;
    /// Forgets ray `ray`'s closest hit so far (before the ray is traced again alone).
    fn reset(&mut self, ray: usize);
}

/// Ray `.1`'s view of a batch visitor, for the single-ray traversal.
struct Nth<'a, F>(&'a mut F, usize);

impl<F: BatchLeaf> ClosestLeaf for Nth<'_, F> {
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32, t_max: f64) -> Option<f64> {
        self.0.visit(self.1, start, count, t_max)
    }
}

/// Rays sorted into octants at a time (a `u8` index each).
#[cfg(target_arch = "x86_64")]
const CHUNK: usize = 128;

/// Rays in a packet.
#[cfg(target_arch = "x86_64")]
const LANES: usize = 4;

impl Bvh {
    /// The closest-hit traversal of [`Bvh::closest_slots`] for each of `n` rays, `ray(i)`
    /// being the `i`-th, in `(t_min, t_max(i))`; `leaf.visit(i, ..)` is ray `i`'s leaf test.
    /// Rays the fused test takes are traversed in packets of up to four (consecutive rays of
    /// the same octant, in batch order: neighbouring camera rays should be neighbours in the
    /// batch); the others one at a time.
    pub(crate) fn closest_slots_batch<F: BatchLeaf>(
        &self,
        n: usize,
        ray: impl Fn(usize) -> BoxRay,
        t_min: f64,
        t_max: impl Fn(usize) -> f64,
        leaf: &mut F,
    ) {
        self.closest_slots_batch_at(true, n, ray, t_min, t_max, leaf);
    }

    /// [`Bvh::closest_slots_batch`], with the AVX-512 build of the packet walk only where
    /// `wide_ok` (the tests walk both on a CPU that has AVX-512).
    #[inline(always)]
    fn closest_slots_batch_at<F: BatchLeaf>(
        &self,
        wide_ok: bool,
        n: usize,
        ray: impl Fn(usize) -> BoxRay,
        t_min: f64,
        t_max: impl Fn(usize) -> f64,
        leaf: &mut F,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        #[cfg(target_arch = "x86_64")]
        if self.fused
            && let level = fused_level()
            && level != FUSED_NONE
        {
            let wide = wide_ok && level == FUSED_AVX512;
            let (nodes, root) = (&self.nodes[..], self.root);
            let blank = FusedFrame {
                org: [0.0; 3],
                inv: [0.0; 3],
                octant: 0,
            };
            let mut frames = [blank; CHUNK];
            for base in (0..n).step_by(CHUNK) {
                let len = CHUNK.min(n - base);
                let mut ids = [[0u8; CHUNK]; 8];
                let mut count = [0usize; 8];
                for (i, frame) in frames[..len].iter_mut().enumerate() {
                    let r = ray(base + i);
                    match r.in_frame_fused(&self.frame) {
                        Some(f) => {
                            *frame = f;
                            ids[f.octant][count[f.octant]] = i as u8;
                            count[f.octant] += 1;
                        }
                        None => {
                            let who = base + i;
                            self.closest_slots(&r, t_min, t_max(who), Nth(&mut *leaf, who));
                        }
                    }
                }
                for (oct, (ids, &k)) in ids.iter().zip(&count).enumerate() {
                    for group in ids[..k].chunks(LANES) {
                        let last = group.len() - 1;
                        let packet = Packet {
                            frames: &frames[..len],
                            ids: group,
                            base,
                            t_max: [0, 1, 2, 3].map(|j| t_max(base + group[j.min(last)] as usize)),
                        };
                        // SAFETY: the CPU has AVX2 and FMA, and AVX-512F and VL where `wide`.
                        let tied = unsafe {
                            by_octant!(
                                oct,
                                if wide { packet_fused512 } else { packet_fused },
                                (nodes, root, &packet, t_min, &mut *leaf)
                            )
                        };
                        // Rays whose closest distance two triangles share: the single-ray
                        // order of leaves decides which one is reported.
                        for (j, &i) in group.iter().enumerate() {
                            if tied & (1 << j) != 0 {
                                let who = base + i as usize;
                                leaf.reset(who);
                                let t_max = t_max(who);
                                self.closest_slots(&ray(who), t_min, t_max, Nth(&mut *leaf, who));
                            }
                        }
                    }
                }
            }
            return;
        }
        for i in 0..n {
            self.closest_slots(&ray(i), t_min, t_max(i), Nth(&mut *leaf, i));
        }
    }
}

/// Up to [`LANES`] rays of one octant: `frames[ids[j]]` is ray `base + ids[j]` of the batch,
/// searched below `t_max[j]` (missing rays repeat the last one's).
#[cfg(target_arch = "x86_64")]
struct Packet<'a> {
    frames: &'a [FusedFrame],
    ids: &'a [u8],
    base: usize,
    t_max: [f64; LANES],
}

/// A child a packet has still to visit: which rays hit its box and where each entered it
/// (+∞ for the others), so that a ray whose closest hit has come nearer since drops it.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Entry {
    near: [f32; LANES],
    node: u32,
    rays: u32,
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn packet_fused<const OCT: usize, F: BatchLeaf>(
    nodes: &[Node8],
    root: u32,
    packet: &Packet,
    t_min: f64,
    leaf: &mut F,
) -> u32 {
    packet_impl::<OCT, F>(nodes, root, packet, t_min, leaf)
}

/// [`packet_fused`] with AVX-512F and VL: 32 vector registers for the same 256-bit code.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
unsafe fn packet_fused512<const OCT: usize, F: BatchLeaf>(
    nodes: &[Node8],
    root: u32,
    packet: &Packet,
    t_min: f64,
    leaf: &mut F,
) -> u32 {
    packet_impl::<OCT, F>(nodes, root, packet, t_min, leaf)
}

/// The fused slab test ([`Fused`]) of every ray of a packet against one node, the planes
/// loaded once: ray `j`'s hit children in bits `8j..8j + 8` of the result, its entry distances
/// in `near[j]` (+∞ where it misses) and their least over the rays in `key`. Ray `j` keeps
/// the boxes it enters before `t_max32[j]`; −∞ there leaves it out.
///
/// # Safety
/// The CPU must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn slab_packet<const OCT: usize>(
    node: &Node8,
    rays: &[FusedRay; LANES],
    t_max32: &[f32; LANES],
    near: &mut [[f32; WIDTH]; LANES],
    key: &mut [f32; WIDTH],
) -> u32 {
    use std::arch::x86_64::*;
    let neg = [OCT & 1, (OCT >> 1) & 1, (OCT >> 2) & 1];
    // SAFETY: each plane is 32 aligned readable bytes (Node8 is 32-byte aligned).
    let (pn, pf) = unsafe {
        let p = &node.planes;
        (
            [
                _mm256_load_ps(p[neg[0]].as_ptr()),
                _mm256_load_ps(p[2 + neg[1]].as_ptr()),
                _mm256_load_ps(p[4 + neg[2]].as_ptr()),
            ],
            [
                _mm256_load_ps(p[1 - neg[0]].as_ptr()),
                _mm256_load_ps(p[3 - neg[1]].as_ptr()),
                _mm256_load_ps(p[5 - neg[2]].as_ptr()),
            ],
        )
    };
    let inf = _mm256_set1_ps(f32::INFINITY);
    let mut least = inf;
    let mut masks = 0;
    for j in 0..LANES {
        let r = &rays[j];
        // As `slab_fused`, ray by ray.
        let nx = _mm256_fmadd_ps(pn[0], r.inv[0], r.c_near[0]);
        let ny = _mm256_fmadd_ps(pn[1], r.inv[1], r.c_near[1]);
        let nz = _mm256_fmadd_ps(pn[2], r.inv[2], r.c_near[2]);
        let fx = _mm256_fmadd_ps(pf[0], r.inv_far[0], r.c_far[0]);
        let fy = _mm256_fmadd_ps(pf[1], r.inv_far[1], r.c_far[1]);
        let fz = _mm256_fmadd_ps(pf[2], r.inv_far[2], r.c_far[2]);
        let n = _mm256_max_ps(_mm256_max_ps(nx, ny), _mm256_max_ps(nz, r.t_min));
        let f = _mm256_min_ps(
            _mm256_min_ps(fx, fy),
            _mm256_min_ps(fz, _mm256_set1_ps(t_max32[j])),
        );
        let hit = _mm256_cmp_ps::<_CMP_LE_OQ>(n, f);
        let n = _mm256_blendv_ps(inf, n, hit);
        least = _mm256_min_ps(least, n);
        // SAFETY: near[j] is 32 writable bytes.
        unsafe { _mm256_storeu_ps(near[j].as_mut_ptr(), n) };
        masks |= (_mm256_movemask_ps(hit) as u32) << (8 * j);
    }
    // SAFETY: key is 32 writable bytes.
    unsafe { _mm256_storeu_ps(key.as_mut_ptr(), least) };
    masks
}

/// The rays (bit `j` for ray `j`) whose bit `c` is set in `masks` as [`slab_packet`] returns
/// them: bits `c`, `8 + c`, `16 + c` and `24 + c` gathered by one multiply (the four partial
/// products that land in bits 24 to 27 are those bits; the others fall below or overflow).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn rays_of(masks: u32, c: usize) -> u32 {
    ((masks >> c) & 0x0101_0101).wrapping_mul(0x0102_0408) >> 24 & 0xf
}

/// The closest-hit traversal of one packet: each ray's leaf tests and closest distance are its
/// own, the walk is shared (a child is visited when some ray of the packet enters it before
/// its closest hit so far, nearest first by the least entry distance). Returns the rays whose
/// closest distance another triangle also reached: the packet's order of leaves need not be
/// theirs alone, so they must be traced again to report the same triangle.
///
/// Why the others are exact: a ray alone reports the first triangle, in its order of leaves,
/// at its least hit distance t*, and every leaf holding a triangle at t* is visited before
/// the ray's bound passes below t* (the boxes are conservative). Here the same holds for each
/// ray (its bound is its own hit distance, its node tests [`Fused`]'s); a leaf is tested with
/// the bound just above the ray's closest distance so far, so a triangle at exactly that
/// distance is seen, and a ray where that happens is reported as tied. A ray with no tie has
/// one triangle at t*, which both orders find.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn packet_impl<const OCT: usize, F: BatchLeaf>(
    nodes: &[Node8],
    root: u32,
    packet: &Packet,
    t_min: f64,
    leaf: &mut F,
) -> u32 {
    use std::arch::x86_64::*;
    let (ids, frames) = (packet.ids, packet.frames);
    let n = ids.len();
    debug_assert!((1..=LANES).contains(&n));
    // Missing rays repeat the last one and are never active.
    let ray = |j: usize| ids[j.min(n - 1)] as usize;
    let rays = [
        Fused::<OCT>::prepare(&frames[ray(0)], t_min),
        Fused::<OCT>::prepare(&frames[ray(1)], t_min),
        Fused::<OCT>::prepare(&frames[ray(2)], t_min),
        Fused::<OCT>::prepare(&frames[ray(3)], t_min),
    ];
    let who = [0, 1, 2, 3].map(|j| packet.base + ray(j));
    let mut live = (1u32 << n) - 1;
    let mut closest = packet.t_max;
    let mut bound32 = packet.t_max.map(box_t_max);
    let mut found = 0u32;
    let mut tied = 0u32;
    let mut near = [[0.0f32; WIDTH]; LANES];
    let mut key = [0.0f32; WIDTH];
    let mut stack = Stack::<Entry>::new();
    let mut cur = root;
    let mut active = live;
    loop {
        if is_leaf(cur) {
            let (start, count) = leaf_range(cur);
            let mut m = active;
            while m != 0 {
                let j = m.trailing_zeros() as usize;
                m &= m - 1;
                let bit = 1 << j;
                let seen = found & bit != 0;
                // Inclusive of the closest distance so far once there is one: a tie shows.
                let bound = if seen {
                    closest[j].next_up()
                } else {
                    closest[j]
                };
                if let Some(t) = leaf.visit(who[j], start, count, bound) {
                    if seen && t == closest[j] {
                        tied |= bit;
                        live &= !bit;
                    }
                    closest[j] = t;
                    bound32[j] = box_t_max(t);
                    found |= bit;
                }
            }
        } else {
            // SAFETY: inner references are those of nodes the build emitted into `nodes`,
            // and the root is one (as in `closest_impl`).
            let node = unsafe { node_at(nodes, cur) };
            let mut limit = [f32::NEG_INFINITY; LANES];
            for j in 0..LANES {
                if active & (1 << j) != 0 {
                    limit[j] = bound32[j];
                }
            }
            // SAFETY: the CPU has AVX2 and FMA (this is only compiled into `packet_fused*`).
            let masks = unsafe { slab_packet::<OCT>(node, &rays, &limit, &mut near, &mut key) };
            let union = (masks | masks >> 8 | masks >> 16 | masks >> 24) & 0xff;
            if union != 0 {
                let first = union.trailing_zeros() as usize;
                if union & (union - 1) == 0 {
                    cur = node.child[first];
                    active = rays_of(masks, first);
                    continue;
                }
                // Nearest first by the least entry distance (insertion, at most 8; equal
                // distances keep the slot order).
                let mut order = [(0.0f32, 0usize); WIDTH];
                let mut k = 0;
                let mut m = union;
                while m != 0 {
                    let c = m.trailing_zeros() as usize;
                    m &= m - 1;
                    let e = (key[c], c);
                    let mut i = k;
                    while i > 0 && order[i - 1].0 > e.0 {
                        order[i] = order[i - 1];
                        i -= 1;
                    }
                    order[i] = e;
                    k += 1;
                }
                for &(_, c) in order[1..k].iter().rev() {
                    stack.push(Entry {
                        near: [near[0][c], near[1][c], near[2][c], near[3][c]],
                        node: node.child[c],
                        rays: rays_of(masks, c),
                    });
                }
                let c = order[0].1;
                cur = node.child[c];
                active = rays_of(masks, c);
                continue;
            }
        }
        // Pop the next child some live ray still enters before its closest hit.
        loop {
            let Some(e) = stack.pop() else {
                return tied;
            };
            // SAFETY: SSE is part of x86-64; both arrays are 16 readable bytes.
            let before = unsafe {
                _mm_movemask_ps(_mm_cmple_ps(
                    _mm_loadu_ps(e.near.as_ptr()),
                    _mm_loadu_ps(bound32.as_ptr()),
                ))
            } as u32;
            let a = e.rays & live & before;
            if a != 0 {
                cur = e.node;
                active = a;
                break;
            }
        }
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::super::{FUSED_AVX512, fused_level};
    use super::*;
    use crate::accel::{Aabb, Ray};
    use glam::DVec3;

    /// A leaf visitor that records every call, and reports a hit a tenth below the bound at
    /// every third leaf of a ray, so the rays' bounds shrink as the walk goes.
    #[derive(Default)]
    struct Log(Vec<(usize, u32, u32, u64)>);

    impl BatchLeaf for Log {
        fn visit(&mut self, ray: usize, start: u32, count: u32, t_max: f64) -> Option<f64> {
            self.0.push((ray, start, count, t_max.to_bits()));
            (start as usize + ray)
                .is_multiple_of(3)
                .then_some(0.9 * t_max)
        }

        fn reset(&mut self, ray: usize) {
            self.0.push((ray, u32::MAX, 0, 0));
        }
    }

    /// Where the CPU has AVX-512, the packet walk built for it ([`packet_fused512`]) walks
    /// exactly as the AVX2 build does: the same leaves, in the same order, with the same bounds,
    /// for fans of camera-like rays of several octants over a cloud of small boxes.
    #[test]
    fn avx512_packets_walk_as_avx2_packets() {
        if fused_level() != FUSED_AVX512 {
            return;
        }
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let boxes: Vec<Aabb> = (0..3000)
            .map(|_| {
                let c = DVec3::new(next(), next(), next()) * 4.0 - 2.0;
                let h = DVec3::new(next(), next(), next()) * 0.08 + 0.01;
                Aabb::new(c - h, c + h)
            })
            .collect();
        let mut bvh = Bvh::build(&boxes);
        bvh.allow_fused();
        let mut rays = Vec::new();
        for eye in [
            DVec3::new(0.3, 0.5, -6.0),
            DVec3::new(-5.0, -4.0, 3.0),
            DVec3::new(4.0, 6.0, 5.0),
        ] {
            for i in 0..24 {
                for j in 0..24 {
                    let target = DVec3::new(i as f64 / 6.0 - 2.0, j as f64 / 6.0 - 2.0, 0.0);
                    rays.push(BoxRay::new(&Ray::new(eye, target - eye)));
                }
            }
        }
        let walk = |wide_ok: bool| {
            let mut log = Log::default();
            bvh.closest_slots_batch_at(
                wide_ok,
                rays.len(),
                |i| rays[i],
                0.0,
                |i| 20.0 + (i % 7) as f64,
                &mut log,
            );
            log.0
        };
        let (wide, narrow) = (walk(true), walk(false));
        assert!(narrow.len() > rays.len(), "{} leaf visits", narrow.len());
        assert!(wide == narrow, "the AVX-512 walk differs from the AVX2 one");
    }
}
