//! Closest-hit traversal of a batch of rays with several rays in flight at once: the steps of
//! two single-ray traversals interleaved, so that one ray's node tests run while the other's
//! node loads are on their way (a traversal is one chain of dependent loads and tests, ~30
//! cycles a node). Each ray's steps, leaf visits and results are exactly those of
//! [`Bvh::closest_slots`] for that ray alone; only the order between rays changes.

use super::{BoxRay, Bvh, ClosestLeaf, Stack, Walk, closest_step};
#[cfg(target_arch = "x86_64")]
use super::{FUSED_AVX512, FUSED_NONE, Fused, FusedFrame, Node8, SlabTest, by_octant, fused_level};

/// What a batched closest-hit traversal does at a leaf for ray `ray` of the batch: as
/// [`ClosestLeaf::visit`], one visitor state per ray.
pub(crate) trait BatchLeaf {
    fn visit(&mut self, ray: usize, start: u32, count: u32, t_max: f64) -> Option<f64>;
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

impl Bvh {
    /// The closest-hit traversal of [`Bvh::closest_slots`] for each of `n` rays, `ray(i)`
    /// being the `i`-th, all in `(t_min, t_max)`; `leaf.visit(i, ..)` is ray `i`'s leaf test.
    /// Rays the fused test takes are traversed two at a time (those in the same octant, in
    /// batch order); the others one at a time.
    pub(crate) fn closest_slots_batch<F: BatchLeaf>(
        &self,
        n: usize,
        ray: impl Fn(usize) -> BoxRay,
        t_min: f64,
        t_max: f64,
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
            let wide = level == FUSED_AVX512;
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
                        None => self.closest_slots(&r, t_min, t_max, Nth(&mut *leaf, base + i)),
                    }
                }
                for (oct, (ids, &k)) in ids.iter().zip(&count).enumerate() {
                    if k == 0 {
                        continue;
                    }
                    let batch = Batch {
                        frames: &frames[..len],
                        ids: &ids[..k],
                        base,
                    };
                    // SAFETY: the CPU has AVX2 and FMA, and AVX-512F and VL where `wide`.
                    unsafe {
                        by_octant!(
                            oct,
                            if wide { stream_fused512 } else { stream_fused },
                            (nodes, root, &batch, t_min, t_max, &mut *leaf)
                        )
                    };
                }
            }
            return;
        }
        for i in 0..n {
            self.closest_slots(&ray(i), t_min, t_max, Nth(&mut *leaf, i));
        }
    }
}

/// Rays of one octant: `frames[ids[j]]` is ray `base + ids[j]` of the batch.
#[cfg(target_arch = "x86_64")]
struct Batch<'a> {
    frames: &'a [FusedFrame],
    ids: &'a [u8],
    base: usize,
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn stream_fused<const OCT: usize, F: BatchLeaf>(
    nodes: &[Node8],
    root: u32,
    batch: &Batch,
    t_min: f64,
    t_max: f64,
    leaf: &mut F,
) {
    stream_impl::<OCT, F>(nodes, root, batch, t_min, t_max, leaf)
}

/// [`stream_fused`] with AVX-512F and VL: 32 vector registers for the same 256-bit code.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
unsafe fn stream_fused512<const OCT: usize, F: BatchLeaf>(
    nodes: &[Node8],
    root: u32,
    batch: &Batch,
    t_min: f64,
    t_max: f64,
    leaf: &mut F,
) {
    stream_impl::<OCT, F>(nodes, root, batch, t_min, t_max, leaf)
}

/// Two traversals in flight over the rays of `batch`, one step of each in turn; a ray that
/// finishes hands its lane to the next ray of the batch. Each lane's state is in locals of its
/// own (not arrays indexed by lane), so that it stays in registers: the chain from one node's
/// test to the next node's loads must not pass through a store and a load.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn stream_impl<const OCT: usize, F: BatchLeaf>(
    nodes: &[Node8],
    root: u32,
    batch: &Batch,
    t_min: f64,
    t_max: f64,
    leaf: &mut F,
) {
    // No closures here: a closure is compiled without the caller's target features, so the
    // AVX2 code of `prepare` would not be inlined into it.
    let (ids, frames, base) = (batch.ids, batch.frames, batch.base);
    let mut next = 0;
    macro_rules! lane {
        () => {{
            let j = next.min(ids.len() - 1);
            next += 1;
            (
                Fused::<OCT>::prepare(&frames[ids[j] as usize], t_min),
                Walk::new(root, t_max),
                base + ids[j] as usize,
                j + 1 == next,
            )
        }};
    }
    let (mut ray_a, mut walk_a, mut who_a, mut live_a) = lane!();
    let (mut ray_b, mut walk_b, mut who_b, mut live_b) = lane!();
    let mut stack_a = Stack::<(u32, f32)>::new();
    let mut stack_b = Stack::<(u32, f32)>::new();
    while live_a | live_b {
        if live_a
            && !closest_step::<Fused<OCT>, _>(
                nodes,
                &ray_a,
                &mut walk_a,
                &mut stack_a,
                &mut Nth(&mut *leaf, who_a),
            )
        {
            // Done (its stack is empty): the next ray takes this lane.
            (ray_a, walk_a, who_a, live_a) = lane!();
        }
        if live_b
            && !closest_step::<Fused<OCT>, _>(
                nodes,
                &ray_b,
                &mut walk_b,
                &mut stack_b,
                &mut Nth(&mut *leaf, who_b),
            )
        {
            (ray_b, walk_b, who_b, live_b) = lane!();
        }
    }
}
