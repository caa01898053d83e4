//! Binned SAH construction of a binary BVH (the intermediate tree that [`super::Bvh`] collapses).
//!
//! The build works on a compact copy of the primitives' boxes: f32, relative to the BVH's frame
//! centre and rounded outward (16 bytes per corner, SIMD-friendly), stored in the order the
//! build permutes them into, so every pass over a node reads memory sequentially. A node's box
//! and its centroid box come from its parent (the bins of the chosen split and the partition
//! pass), so each node costs two passes over its primitives: binning on all three axes and the
//! partition. The binning of large nodes runs in parallel over fixed chunks; min/max and counts
//! are exact, so the result does not depend on how the work is scheduled.

use super::aabb::{Aabb, f32_down, f32_up};
use glam::{DVec3, Vec4};
use rayon::prelude::*;

/// Most bins per axis for the SAH sweep (see [`BuildOptions::bins`]); a power of two.
const BINS: usize = 16;
const _: () = assert!(BINS.is_power_of_two());
/// Cost of visiting a node relative to intersecting one primitive (measured: see the module docs).
const TRAVERSAL_COST: f64 = 2.0;
/// Past this depth, nodes are split at the object median: bounds the depth of any tree (and so the
/// traversal stack) whatever the input, at log2(n) more levels.
const SAH_MAX_DEPTH: u32 = 48;
/// Subtrees with more primitives than this are built in parallel.
const PARALLEL_MIN: usize = 8192;
/// Nodes with more primitives than this are binned in parallel, in chunks of this many.
const BIN_CHUNK: usize = 1 << 15;
/// Centroids are clamped to this magnitude so that bin arithmetic stays finite.
const CENTROID_MAX: f32 = 1.0e30;

/// An f32 box relative to the frame centre (the `w` lanes are zero and unused).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Box32 {
    pub lo: Vec4,
    pub hi: Vec4,
}

impl Box32 {
    const EMPTY: Box32 = Box32 {
        lo: Vec4::new(f32::INFINITY, f32::INFINITY, f32::INFINITY, 0.0),
        hi: Vec4::new(f32::NEG_INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY, 0.0),
    };

    #[inline(always)]
    fn union(self, o: Box32) -> Box32 {
        Box32 {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    #[inline(always)]
    fn grow(self, p: Vec4) -> Box32 {
        Box32 {
            lo: self.lo.min(p),
            hi: self.hi.max(p),
        }
    }

    /// Surface area (0 for an empty box), branch-free: the extent is clamped at zero, so the
    /// empty box (and a box that is empty on every axis) has none.
    #[inline(always)]
    pub fn surface_area(&self) -> f32 {
        use glam::Vec4Swizzles;
        let e = (self.hi - self.lo).max(Vec4::ZERO);
        2.0 * (e * e.yzxw()).element_sum()
    }

    /// The box of `b` relative to `centre`, rounded outward to f32. NaN corners become infinite
    /// (a box that cannot be trusted is treated as unbounded on that axis).
    fn of(b: &Aabb, centre: DVec3) -> Box32 {
        let lo = DVec3::select(b.min.is_nan_mask(), DVec3::NEG_INFINITY, b.min) - centre;
        let hi = DVec3::select(b.max.is_nan_mask(), DVec3::INFINITY, b.max) - centre;
        Box32 {
            lo: Vec4::new(f32_down(lo.x), f32_down(lo.y), f32_down(lo.z), 0.0),
            hi: Vec4::new(f32_up(hi.x), f32_up(hi.y), f32_up(hi.z), 0.0),
        }
    }

    /// A finite binning key: the box centre, with unbounded or empty boxes pinned so that they
    /// cannot poison the bin arithmetic.
    #[inline(always)]
    fn centroid(&self) -> Vec4 {
        let c = (self.lo + self.hi) * 0.5;
        let c = Vec4::select(c.cmpeq(c), c, Vec4::ZERO);
        c.clamp(Vec4::splat(-CENTROID_MAX), Vec4::splat(CENTROID_MAX))
    }
}

/// A node of the binary build tree.
pub(crate) enum BNode {
    /// Primitives `order[start..start + count]`.
    Leaf {
        bounds: Box32,
        start: u32,
        count: u32,
    },
    /// Two subtrees.
    Inner {
        bounds: Box32,
        kids: Box<[BNode; 2]>,
    },
}

impl BNode {
    pub(crate) fn bounds(&self) -> &Box32 {
        match self {
            BNode::Leaf { bounds, .. } | BNode::Inner { bounds, .. } => bounds,
        }
    }
}

/// The binary tree and the primitive order its leaves index into.
pub(crate) struct Built {
    pub root: Option<BNode>,
    pub order: Vec<u32>,
}

/// The union of `n` boxes `bound(i)` in f64 (NaN corners are dropped, as [`Aabb::union`] does).
pub(crate) fn root_bounds(n: usize, bound: &(impl Fn(usize) -> Aabb + Sync)) -> Aabb {
    if n < PARALLEL_MIN {
        return (0..n).fold(Aabb::EMPTY, |a, i| a.union(bound(i)));
    }
    // min/max are exact, so the reduction order does not matter.
    (0..n)
        .into_par_iter()
        .with_min_len(BIN_CHUNK)
        .fold(|| Aabb::EMPTY, |a, i| a.union(bound(i)))
        .reduce(|| Aabb::EMPTY, Aabb::union)
}

/// Choices of the build (the defaults are what was measured best; see the module docs of
/// `accel`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuildOptions {
    /// Largest leaf (clamped to 1..=8).
    pub max_leaf: usize,
    /// Bins per axis for nodes of at least that many primitives (clamped to 4..=16); smaller
    /// nodes get one bin per primitive (at least 4).
    pub bins: usize,
    /// Make every node of at most `max_leaf` primitives a leaf without asking the SAH (fewer
    /// nodes and sweeps; the same traversal work, measured).
    pub direct_leaves: bool,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            max_leaf: 4,
            bins: 16,
            direct_leaves: true,
        }
    }
}

/// Builds a binary BVH over `n` boxes `bound(i)`, stored relative to `centre`.
pub(crate) fn build_binary(
    n: usize,
    bound: &(impl Fn(usize) -> Aabb + Sync),
    centre: DVec3,
    options: BuildOptions,
) -> Built {
    assert!(n < (1 << 28), "at most 2^28 primitives in one BVH");
    let mut order: Vec<u32> = (0..n as u32).collect();
    if n == 0 {
        return Built { root: None, order };
    }
    let mut prims: Vec<Box32> = Vec::with_capacity(n);
    (0..n)
        .into_par_iter()
        .with_min_len(BIN_CHUNK)
        .map(|i| Box32::of(&bound(i), centre))
        .collect_into_vec(&mut prims);
    let (bounds, cbounds) = bounds_of(&prims);
    let ctx = Ctx {
        max_leaf: options.max_leaf.clamp(1, 8),
        bins: options.bins.clamp(4, BINS),
        direct_leaves: options.direct_leaves,
    };
    let root = ctx.build(
        Part {
            prims: &mut prims,
            ids: &mut order,
        },
        bounds,
        cbounds,
        0,
        0,
    );
    Built {
        root: Some(root),
        order,
    }
}

/// The box and the centroid box of `prims`.
fn bounds_of(prims: &[Box32]) -> (Box32, Box32) {
    let one = |acc: (Box32, Box32), p: &Box32| (acc.0.union(*p), acc.1.grow(p.centroid()));
    let join = |a: (Box32, Box32), b: (Box32, Box32)| (a.0.union(b.0), a.1.union(b.1));
    if prims.len() <= BIN_CHUNK {
        return prims.iter().fold((Box32::EMPTY, Box32::EMPTY), one);
    }
    prims
        .par_chunks(BIN_CHUNK)
        .map(|c| c.iter().fold((Box32::EMPTY, Box32::EMPTY), one))
        .reduce(|| (Box32::EMPTY, Box32::EMPTY), join)
}

/// The primitives of a node: their boxes and, in step, their input indices.
struct Part<'a> {
    prims: &'a mut [Box32],
    ids: &'a mut [u32],
}

impl<'a> Part<'a> {
    fn split_at(self, mid: usize) -> (Part<'a>, Part<'a>) {
        let (pl, pr) = self.prims.split_at_mut(mid);
        let (il, ir) = self.ids.split_at_mut(mid);
        (Part { prims: pl, ids: il }, Part { prims: pr, ids: ir })
    }

    #[inline(always)]
    fn swap(&mut self, i: usize, j: usize) {
        self.prims.swap(i, j);
        self.ids.swap(i, j);
    }

    /// Puts the object median on `axis` at `n / 2` (smaller centroids before it).
    fn median(&mut self, axis: usize) -> usize {
        let n = self.prims.len();
        let mut pairs: Vec<(Box32, u32)> = self
            .prims
            .iter()
            .copied()
            .zip(self.ids.iter().copied())
            .collect();
        pairs.select_nth_unstable_by(n / 2, |a, b| {
            a.0.centroid()[axis].total_cmp(&b.0.centroid()[axis])
        });
        for (k, (p, id)) in pairs.into_iter().enumerate() {
            self.prims[k] = p;
            self.ids[k] = id;
        }
        n / 2
    }
}

/// One bin: the box of its primitives and how many there are.
#[derive(Clone, Copy)]
struct Bin {
    b: Box32,
    count: u32,
}

type Bins = [[Bin; BINS]; 3];

const EMPTY_BINS: Bins = [[Bin {
    b: Box32::EMPTY,
    count: 0,
}; BINS]; 3];

/// Maps centroids to bins: `bin = (c - origin) * scale`, clamped to `0..=last`.
#[derive(Clone, Copy)]
struct Binning {
    origin: Vec4,
    /// Zero on an axis whose bins are not used.
    scale: Vec4,
    last: Vec4,
}

impl Binning {
    /// The bins of centroid `c` on the three axes (in the first three lanes).
    #[inline(always)]
    fn bins(&self, c: Vec4) -> [u32; 4] {
        // `c - origin` is finite (centroids are clamped) and `scale` finite, so the product is
        // finite or infinite but never NaN, and the clamp makes it a valid bin.
        let k = ((c - self.origin) * self.scale).clamp(Vec4::ZERO, self.last);
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::x86_64::{__m128i, _mm_cvttps_epi32};
            // SAFETY: SSE2 is part of x86_64; the lanes are in 0..=last, so the conversion is exact.
            unsafe { std::mem::transmute::<__m128i, [u32; 4]>(_mm_cvttps_epi32(k.into())) }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            [k.x as u32, k.y as u32, k.z as u32, 0]
        }
    }

    fn fill(&self, prims: &[Box32]) -> Bins {
        if prims.len() < 64 {
            let mut bins = EMPTY_BINS;
            for p in prims {
                self.add(&mut bins, p);
            }
            return bins;
        }
        // Neighbouring primitives tend to fall into the same bins: two sets of bins, filled
        // alternately, halve the chains of dependent loads and stores through one bin.
        let mut even = EMPTY_BINS;
        let mut odd = EMPTY_BINS;
        let mut pairs = prims.chunks_exact(2);
        for pair in &mut pairs {
            self.add(&mut even, &pair[0]);
            self.add(&mut odd, &pair[1]);
        }
        for p in pairs.remainder() {
            self.add(&mut even, p);
        }
        merge_bins(even, odd)
    }

    #[inline(always)]
    fn add(&self, bins: &mut Bins, p: &Box32) {
        let k = self.bins(p.centroid());
        for axis in 0..3 {
            // The clamp in `bins` keeps k below BINS (a power of two): the mask changes nothing
            // but lets the compiler drop the bounds check.
            let bin = &mut bins[axis][k[axis] as usize & (BINS - 1)];
            bin.b = bin.b.union(*p);
            bin.count += 1;
        }
    }
}

fn merge_bins(mut a: Bins, b: Bins) -> Bins {
    for (ra, rb) in a.iter_mut().zip(b.iter()) {
        for (x, y) in ra.iter_mut().zip(rb.iter()) {
            x.b = x.b.union(y.b);
            x.count += y.count;
        }
    }
    a
}

/// A chosen split: primitives before `mid` go left, with these boxes and centroid boxes.
struct Split {
    mid: usize,
    left: (Box32, Box32),
    right: (Box32, Box32),
}

struct Ctx {
    max_leaf: usize,
    bins: usize,
    direct_leaves: bool,
}

impl Ctx {
    fn build(
        &self,
        mut part: Part,
        bounds: Box32,
        cbounds: Box32,
        start: u32,
        depth: u32,
    ) -> BNode {
        let n = part.prims.len();
        let leaf = BNode::Leaf {
            bounds,
            start,
            count: n as u32,
        };
        // A split costs at least TRAVERSAL_COST, so no split can beat a leaf this small: skipping
        // the sweep gives the same tree.
        if n == 1 || (n <= self.max_leaf && (self.direct_leaves || n as f64 <= TRAVERSAL_COST)) {
            return leaf;
        }
        let ext = cbounds.hi - cbounds.lo;
        let axis = if ext.x >= ext.y && ext.x >= ext.z {
            0
        } else if ext.y >= ext.z {
            1
        } else {
            2
        };
        let split = if ext[axis] <= 0.0 {
            // All centres coincide: no split separates them.
            if n <= self.max_leaf {
                return leaf;
            }
            median_split(&part, n / 2)
        } else if depth >= SAH_MAX_DEPTH {
            let mid = part.median(axis);
            median_split(&part, mid)
        } else {
            match self.sah_split(&mut part, &bounds, &cbounds) {
                Some(s) => s,
                None if n <= self.max_leaf => return leaf,
                None => {
                    let mid = part.median(axis);
                    median_split(&part, mid)
                }
            }
        };
        let Split { mid, left, right } = split;
        let (l, r) = part.split_at(mid);
        let rstart = start + mid as u32;
        let (a, b) = if n >= PARALLEL_MIN {
            rayon::join(
                || self.build(l, left.0, left.1, start, depth + 1),
                || self.build(r, right.0, right.1, rstart, depth + 1),
            )
        } else {
            (
                self.build(l, left.0, left.1, start, depth + 1),
                self.build(r, right.0, right.1, rstart, depth + 1),
            )
        };
        BNode::Inner {
            bounds,
            kids: Box::new([a, b]),
        }
    }

    /// Finds the cheapest binned SAH split over all three axes and partitions by it; `None` when
    /// a leaf is cheaper (and the primitives are left as they were).
    fn sah_split(&self, part: &mut Part, bounds: &Box32, cbounds: &Box32) -> Option<Split> {
        let n = part.prims.len();
        // Small nodes get fewer bins: the sweep, not the binning, dominates their cost.
        let nb = n.clamp(4, self.bins);
        let ext = cbounds.hi - cbounds.lo;
        let scale = Vec4::splat(nb as f32 * (1.0 - f32::EPSILON)) / ext;
        let used = ext.cmpgt(Vec4::ZERO) & scale.cmplt(Vec4::splat(f32::INFINITY));
        let scale = Vec4::select(used, scale, Vec4::ZERO);
        let binning = Binning {
            origin: cbounds.lo,
            scale,
            last: Vec4::splat((nb - 1) as f32),
        };
        let bins = if n > 2 * BIN_CHUNK {
            part.prims
                .par_chunks(BIN_CHUNK)
                .map(|c| binning.fill(c))
                .reduce(|| EMPTY_BINS, merge_bins)
        } else {
            binning.fill(part.prims)
        };
        let parent_area = bounds.surface_area();
        let mut best: Option<(f32, usize, usize)> = None;
        for (axis, axis_bins) in bins.iter().enumerate() {
            if scale[axis] == 0.0 {
                continue;
            }
            let axis_bins = &axis_bins[..nb];
            // right_cost[k] = area × count of bins k.. (for splits before bin k).
            let mut right_cost = [0.0f32; BINS];
            let mut acc = Bin {
                b: Box32::EMPTY,
                count: 0,
            };
            for k in (1..nb).rev() {
                acc.b = acc.b.union(axis_bins[k].b);
                acc.count += axis_bins[k].count;
                right_cost[k] = acc.b.surface_area() * acc.count as f32;
            }
            let mut left = Bin {
                b: Box32::EMPTY,
                count: 0,
            };
            for k in 1..nb {
                left.b = left.b.union(axis_bins[k - 1].b);
                left.count += axis_bins[k - 1].count;
                if left.count == 0 || left.count as usize == n {
                    continue;
                }
                let cost = left.b.surface_area() * left.count as f32 + right_cost[k];
                if best.is_none_or(|(c, _, _)| cost < c) {
                    best = Some((cost, axis, k));
                }
            }
        }
        let (cost, axis, k) = best?;
        let split_cost = if parent_area > 0.0 {
            TRAVERSAL_COST + f64::from(cost) / f64::from(parent_area)
        } else {
            TRAVERSAL_COST
        };
        if n <= self.max_leaf && split_cost >= n as f64 {
            return None;
        }
        let (lb, rb) =
            bins[axis]
                .iter()
                .enumerate()
                .fold((Box32::EMPTY, Box32::EMPTY), |(l, r), (j, bin)| {
                    if j < k {
                        (l.union(bin.b), r)
                    } else {
                        (l, r.union(bin.b))
                    }
                });
        // Partition in place (left bins first), collecting each side's centroid box. A centroid
        // is in a bin before k when its unclamped bin coordinate is below k: the clamp to
        // [0, last] with 1 ≤ k ≤ last does not change that comparison, and truncation of a
        // value x ≥ 0 is below the integer k exactly when x is.
        let (mut lc, mut rc) = (Box32::EMPTY, Box32::EMPTY);
        // (Computed on all lanes and read on `axis`'s: indexing a Vec4 by a run-time axis is a
        // match per primitive.)
        let (kf, bit) = (Vec4::splat(k as f32), 1 << axis);
        let mut i = 0;
        let mut j = n;
        while i < j {
            let c = part.prims[i].centroid();
            if ((c - binning.origin) * binning.scale).cmplt(kf).bitmask() & bit != 0 {
                lc = lc.grow(c);
                i += 1;
            } else {
                rc = rc.grow(c);
                j -= 1;
                part.swap(i, j);
            }
        }
        Some(Split {
            mid: i,
            left: (lb, lc),
            right: (rb, rc),
        })
    }
}

/// A split at `mid` (already partitioned), with the boxes of each side computed afresh.
fn median_split(part: &Part, mid: usize) -> Split {
    Split {
        mid,
        left: bounds_of(&part.prims[..mid]),
        right: bounds_of(&part.prims[mid..]),
    }
}
