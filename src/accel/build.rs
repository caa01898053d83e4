//! Binned SAH construction of a binary BVH (the intermediate tree that [`super::Bvh`] collapses).

use super::aabb::Aabb;
use glam::DVec3;

/// Bins per axis for the SAH sweep.
const BINS: usize = 16;
/// Cost of visiting a node relative to intersecting one primitive (measured: see the module docs).
const TRAVERSAL_COST: f64 = 2.0;
/// Past this depth, nodes are split at the object median: bounds the depth of any tree (and so the
/// traversal stack) whatever the input, at log2(n) more levels.
const SAH_MAX_DEPTH: u32 = 48;
/// Subtrees with more primitives than this are built in parallel.
const PARALLEL_MIN: usize = 8192;

/// A node of the binary build tree.
pub(crate) enum BNode {
    /// Primitives `order[start..start + count]`.
    Leaf {
        bounds: Aabb,
        start: u32,
        count: u32,
    },
    /// Two subtrees.
    Inner { bounds: Aabb, kids: Box<[BNode; 2]> },
}

impl BNode {
    pub(crate) fn bounds(&self) -> &Aabb {
        match self {
            BNode::Leaf { bounds, .. } | BNode::Inner { bounds, .. } => bounds,
        }
    }
}

/// The binary tree over `bounds` and the primitive order its leaves index into.
pub(crate) struct Built {
    pub root: Option<BNode>,
    pub order: Vec<u32>,
}

/// Builds a binary BVH over `bounds` with leaves of at most `max_leaf` primitives.
pub(crate) fn build_binary(bounds: &[Aabb], max_leaf: usize) -> Built {
    assert!(
        bounds.len() < (1 << 28),
        "at most 2^28 primitives in one BVH"
    );
    let mut order: Vec<u32> = (0..bounds.len() as u32).collect();
    if bounds.is_empty() {
        return Built { root: None, order };
    }
    // Centroids are recomputed from the boxes where needed rather than stored: for a 1M-triangle
    // mesh that is 23 MB less at the build's peak, for a few additions per visit.
    let ctx = Ctx {
        bounds,
        max_leaf: max_leaf.max(1),
    };
    let root = ctx.build(&mut order, 0, 0);
    Built {
        root: Some(root),
        order,
    }
}

/// A finite binning key for a primitive: its box centre, with unbounded or NaN boxes pinned so
/// that they cannot poison the bin arithmetic.
fn centroid(b: &Aabb) -> DVec3 {
    let c = b.centroid();
    let c = DVec3::select(c.is_nan_mask(), DVec3::ZERO, c);
    c.clamp(DVec3::splat(-1e300), DVec3::splat(1e300))
}

struct Ctx<'a> {
    bounds: &'a [Aabb],
    max_leaf: usize,
}

impl Ctx<'_> {
    #[inline(always)]
    fn centroid(&self, i: u32) -> DVec3 {
        centroid(&self.bounds[i as usize])
    }

    fn build(&self, idx: &mut [u32], start: u32, depth: u32) -> BNode {
        let n = idx.len();
        let mut bounds = Aabb::EMPTY;
        let mut cbounds = Aabb::EMPTY;
        for &i in idx.iter() {
            bounds = bounds.union(self.bounds[i as usize]);
            cbounds = cbounds.grow(self.centroid(i));
        }
        let leaf = BNode::Leaf {
            bounds,
            start,
            count: n as u32,
        };
        if n == 1 {
            return leaf;
        }
        let ext = cbounds.extent();
        let axis = if ext.x >= ext.y && ext.x >= ext.z {
            0
        } else if ext.y >= ext.z {
            1
        } else {
            2
        };
        let mid = if ext[axis] <= 0.0 {
            // All centres coincide: no split separates them.
            if n <= self.max_leaf {
                return leaf;
            }
            n / 2
        } else if depth >= SAH_MAX_DEPTH {
            idx.select_nth_unstable_by(n / 2, |&a, &b| {
                self.centroid(a)[axis].total_cmp(&self.centroid(b)[axis])
            });
            n / 2
        } else {
            match self.sah_split(idx, &bounds, &cbounds) {
                Some(m) => m,
                None if n <= self.max_leaf => return leaf,
                None => {
                    idx.select_nth_unstable_by(n / 2, |&a, &b| {
                        self.centroid(a)[axis].total_cmp(&self.centroid(b)[axis])
                    });
                    n / 2
                }
            }
        };
        let (l, r) = idx.split_at_mut(mid);
        let rstart = start + mid as u32;
        let (a, b) = if n >= PARALLEL_MIN {
            rayon::join(
                || self.build(l, start, depth + 1),
                || self.build(r, rstart, depth + 1),
            )
        } else {
            (
                self.build(l, start, depth + 1),
                self.build(r, rstart, depth + 1),
            )
        };
        BNode::Inner {
            bounds,
            kids: Box::new([a, b]),
        }
    }

    /// Finds the cheapest binned SAH split over all three axes, partitions `idx` by it and returns
    /// the size of the left part; `None` when a leaf is cheaper (and `idx` is left as it was).
    fn sah_split(&self, idx: &mut [u32], bounds: &Aabb, cbounds: &Aabb) -> Option<usize> {
        let n = idx.len();
        let ext = cbounds.extent();
        let scale = DVec3::select(
            ext.cmpgt(DVec3::ZERO),
            DVec3::splat(BINS as f64 * (1.0 - f64::EPSILON)) / ext,
            DVec3::ZERO,
        );
        let bin_of = |c: DVec3, axis: usize| -> usize {
            (((c[axis] - cbounds.min[axis]) * scale[axis]) as usize).min(BINS - 1)
        };
        let mut bins = [[(Aabb::EMPTY, 0u32); BINS]; 3];
        for &i in idx.iter() {
            let b = self.bounds[i as usize];
            let c = centroid(&b);
            for (axis, axis_bins) in bins.iter_mut().enumerate() {
                let k = bin_of(c, axis);
                axis_bins[k].0 = axis_bins[k].0.union(b);
                axis_bins[k].1 += 1;
            }
        }
        let parent_area = bounds.surface_area();
        let mut best: Option<(f64, usize, usize)> = None;
        for (axis, axis_bins) in bins.iter().enumerate() {
            if ext[axis] <= 0.0 {
                continue;
            }
            // right_cost[k] = area × count of bins k.. (for splits before bin k).
            let mut right_cost = [0.0; BINS];
            let mut acc = (Aabb::EMPTY, 0u32);
            for k in (1..BINS).rev() {
                acc = (acc.0.union(axis_bins[k].0), acc.1 + axis_bins[k].1);
                right_cost[k] = acc.0.surface_area() * acc.1 as f64;
            }
            let mut left = (Aabb::EMPTY, 0u32);
            for k in 1..BINS {
                left = (
                    left.0.union(axis_bins[k - 1].0),
                    left.1 + axis_bins[k - 1].1,
                );
                if left.1 == 0 || left.1 as usize == n {
                    continue;
                }
                let cost = left.0.surface_area() * left.1 as f64 + right_cost[k];
                if best.is_none_or(|(c, _, _)| cost < c) {
                    best = Some((cost, axis, k));
                }
            }
        }
        let (cost, axis, k) = best?;
        let split_cost = if parent_area > 0.0 {
            TRAVERSAL_COST + cost / parent_area
        } else {
            TRAVERSAL_COST
        };
        if n <= self.max_leaf && split_cost >= n as f64 {
            return None;
        }
        // Partition in place: left bins first.
        let mut i = 0;
        let mut j = n;
        while i < j {
            if bin_of(self.centroid(idx[i]), axis) < k {
                i += 1;
            } else {
                j -= 1;
                idx.swap(i, j);
            }
        }
        Some(i)
    }
}
