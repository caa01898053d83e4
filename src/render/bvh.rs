//! A bounding volume hierarchy over boxes: binned SAH build, closest-hit and any-hit traversal.
//!
//! Node boxes are stored in f32, rounded outward, so that they always contain the f64 boxes they stand for.

use glam::DVec3;

use super::ray::{Aabb, Ray};

/// One node: a leaf holds `count > 0` items starting at `first`; an inner node has its left child at
/// the next index and its right child at `first`.
#[derive(Debug, Clone, Copy)]
struct Node {
    min: [f32; 3],
    max: [f32; 3],
    first: u32,
    count: u32,
}

/// A BVH over item indices `0..n`.
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Item indices in leaf order.
    items: Vec<u32>,
}

const BINS: usize = 12;
const MAX_LEAF: usize = 4;
/// Deeper subtrees become (large) leaves, so the traversal stack cannot overflow.
const MAX_DEPTH: usize = 60;

fn down(x: f64) -> f32 {
    let f = x as f32;
    if (f as f64) > x { f.next_down() } else { f }
}

fn up(x: f64) -> f32 {
    let f = x as f32;
    if (f as f64) < x { f.next_up() } else { f }
}

impl Bvh {
    /// Builds over `bounds` (one finite box per item).
    pub fn build(bounds: &[Aabb]) -> Bvh {
        let mut bvh = Bvh {
            nodes: Vec::new(),
            items: (0..bounds.len() as u32).collect(),
        };
        if !bounds.is_empty() {
            let centers: Vec<DVec3> = bounds.iter().map(|b| b.center()).collect();
            let n = bounds.len();
            bvh.build_node(bounds, &centers, 0, n, 0);
        }
        bvh
    }

    /// Whether there are no items.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    fn build_node(
        &mut self,
        bounds: &[Aabb],
        centers: &[DVec3],
        start: usize,
        end: usize,
        depth: usize,
    ) -> usize {
        let items = &self.items[start..end];
        let bb = items
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.union(bounds[i as usize]));
        let node_index = self.nodes.len();
        self.nodes.push(Node {
            min: [down(bb.min.x), down(bb.min.y), down(bb.min.z)],
            max: [up(bb.max.x), up(bb.max.y), up(bb.max.z)],
            first: start as u32,
            count: (end - start) as u32,
        });
        let n = end - start;
        if n <= MAX_LEAF || depth >= MAX_DEPTH {
            return node_index;
        }
        let cb = items
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.with_point(centers[i as usize]));
        let extent = cb.max - cb.min;
        // Binned SAH over all three axes.
        let mut best: Option<(usize, f64, f64)> = None; // axis, split position, cost
        for axis in 0..3 {
            if extent[axis] <= 0.0 {
                continue;
            }
            let mut bin_box = [Aabb::EMPTY; BINS];
            let mut bin_count = [0usize; BINS];
            let scale = BINS as f64 / extent[axis];
            for &i in items {
                let b =
                    (((centers[i as usize][axis] - cb.min[axis]) * scale) as usize).min(BINS - 1);
                bin_box[b] = bin_box[b].union(bounds[i as usize]);
                bin_count[b] += 1;
            }
            let mut right_area = [0.0; BINS];
            let mut right_count = [0usize; BINS];
            let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
            for b in (1..BINS).rev() {
                acc = acc.union(bin_box[b]);
                cnt += bin_count[b];
                right_area[b] = acc.area();
                right_count[b] = cnt;
            }
            let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
            for b in 0..BINS - 1 {
                acc = acc.union(bin_box[b]);
                cnt += bin_count[b];
                if cnt == 0 || right_count[b + 1] == 0 {
                    continue;
                }
                let cost = acc.area() * cnt as f64 + right_area[b + 1] * right_count[b + 1] as f64;
                if best.is_none_or(|(_, _, c)| cost < c) {
                    best = Some((axis, cb.min[axis] + (b + 1) as f64 / scale, cost));
                }
            }
        }
        let items = &mut self.items[start..end];
        let mid = match best {
            Some((axis, pos, cost)) if cost < bb.area() * n as f64 || n > 16 => {
                // Partition: centres below the split go left.
                let mut l = 0;
                for k in 0..items.len() {
                    if centers[items[k] as usize][axis] < pos {
                        items.swap(k, l);
                        l += 1;
                    }
                }
                if l == 0 || l == n { n / 2 } else { l }
            }
            // All centres coincide: split by index so that leaves stay small.
            None if n > MAX_LEAF => n / 2,
            _ => return node_index,
        };
        self.nodes[node_index].count = 0;
        self.build_node(bounds, centers, start, start + mid, depth + 1);
        let right = self.build_node(bounds, centers, start + mid, end, depth + 1);
        self.nodes[node_index].first = right as u32;
        node_index
    }

    fn node_hit(node: &Node, org: DVec3, inv: DVec3, tmax: f64) -> Option<f64> {
        let mut t0 = 0.0f64;
        let mut t1 = tmax;
        for a in 0..3 {
            let mut near = (node.min[a] as f64 - org[a]) * inv[a];
            let mut far = (node.max[a] as f64 - org[a]) * inv[a];
            if near > far {
                std::mem::swap(&mut near, &mut far);
            }
            if near > t0 {
                t0 = near;
            }
            if far < t1 {
                t1 = far;
            }
        }
        if t0 <= t1 { Some(t0) } else { None }
    }

    /// Visits the items whose boxes the ray meets before `*tmax`, nearest boxes first; `visit` may
    /// shrink `*tmax` (closest-hit search) or return `true` to stop (any-hit search).
    pub fn traverse(
        &self,
        ray: &Ray,
        tmax: &mut f64,
        mut visit: impl FnMut(u32, &mut f64) -> bool,
    ) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let inv = ray.dir.recip();
        let org = ray.origin;
        let mut stack = [0u32; 64];
        let mut sp = 0;
        let mut current = 0usize;
        if Self::node_hit(&self.nodes[0], org, inv, *tmax).is_none() {
            return false;
        }
        loop {
            let node = &self.nodes[current];
            if node.count > 0 {
                let s = node.first as usize;
                for &item in &self.items[s..s + node.count as usize] {
                    if visit(item, tmax) {
                        return true;
                    }
                }
            } else {
                let left = current + 1;
                let right = node.first as usize;
                let hl = Self::node_hit(&self.nodes[left], org, inv, *tmax);
                let hr = Self::node_hit(&self.nodes[right], org, inv, *tmax);
                match (hl, hr) {
                    (Some(a), Some(b)) => {
                        let (near, far) = if a <= b { (left, right) } else { (right, left) };
                        stack[sp] = far as u32;
                        sp += 1;
                        current = near;
                        continue;
                    }
                    (Some(_), None) => {
                        current = left;
                        continue;
                    }
                    (None, Some(_)) => {
                        current = right;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop the next node that is still in range.
            loop {
                if sp == 0 {
                    return false;
                }
                sp -= 1;
                let n = stack[sp] as usize;
                if Self::node_hit(&self.nodes[n], org, inv, *tmax).is_some() {
                    current = n;
                    break;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_every_box_on_the_ray() {
        // A line of unit boxes along x; a ray along x visits all of them, a ray above none.
        let boxes: Vec<Aabb> = (0..100)
            .map(|i| {
                Aabb::new(
                    DVec3::new(i as f64 * 2.0, 0.0, 0.0),
                    DVec3::new(i as f64 * 2.0 + 1.0, 1.0, 1.0),
                )
            })
            .collect();
        let bvh = Bvh::build(&boxes);
        let mut seen = vec![false; 100];
        let mut tmax = f64::INFINITY;
        bvh.traverse(
            &Ray::new(DVec3::new(-1.0, 0.5, 0.5), DVec3::X),
            &mut tmax,
            |i, _| {
                seen[i as usize] = true;
                false
            },
        );
        assert!(seen.iter().all(|&s| s));
        let mut count = 0;
        bvh.traverse(
            &Ray::new(DVec3::new(-1.0, 2.5, 0.5), DVec3::X),
            &mut tmax,
            |_, _| {
                count += 1;
                false
            },
        );
        assert_eq!(count, 0);
    }
}
