//! Top-level BVH leaves made only of plain spheres, tested four at a time: their centres and radii
//! gathered in leaf order into structure-of-arrays blocks, each lane computing exactly what
//! [`Sphere::probe`] computes (AVX2 f64 lanes, or [`Sphere::probe`] itself on other CPUs).
//!
//! A plain sphere is a primitive whose shape is an untransformed [`Sphere`] with no CSG condition,
//! bound or cull box: its probe is the shape's. A leaf with any other item is tested item by item
//! through the caller, as before.
//!
//! What we measured (callgrind, the `spheres_10k` bench scene at 240x180, one thread): a probe of a
//! plain sphere through the leaf loop (visibility test, `prim_probe`, `Shape::probe`, the probe)
//! cost about 170 instructions, and a camera ray made four of them. With the blocks (and leaves
//! of 8, see [`SphereLeaves::leaf_size`]) a camera ray makes 4.1 node tests, 1.5 leaf visits and
//! 2.6 block tests, of which 0.65 pass the discriminant test; at 1024x768 the closest-hit queries
//! went from 1502 M to 1148 M instructions and the shadow queries from 793 M to 679 M. Tried and
//! not kept: skipping the divisions and the product by `|dir|²` when it is exactly 1 (exact, and
//! shorter latency on the miss path, but +0.2% instructions and no time difference measurable on
//! the loaded machine).

use glam::DVec3;

use super::csg::RayKind;
use super::ray::Ray;
use super::scene::Geometry;
use super::shapes::error::refine;
use super::shapes::{Shape, Sphere};
use crate::accel::{AnyLeaf, BoxRay, ClosestLeaf};

/// No block: the leaf holds an item that is not a plain sphere.
const NONE: u32 = u32::MAX;

/// Up to four plain spheres of one leaf, in slot order: lane `i` is the leaf's `i`-th sphere of
/// this block.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(32))]
pub struct SphereBlock {
    cx: [f64; 4],
    cy: [f64; 4],
    cz: [f64; 4],
    radius: [f64; 4],
    /// The lanes' primitives.
    prim: [u32; 4],
    /// Per ray kind ([`kind_index`]), the lanes in use whose primitive that kind sees.
    visible: [u8; 4],
}

impl SphereBlock {
    /// The sphere in `lane`.
    #[inline(always)]
    fn sphere(&self, lane: usize) -> Sphere {
        Sphere {
            center: DVec3::new(self.cx[lane], self.cy[lane], self.cz[lane]),
            radius: self.radius[lane],
        }
    }

    /// Puts sphere `s` of primitive `prim` into `lane`, seen by the ray kinds whose bit is set in
    /// `kinds`.
    fn set(&mut self, lane: usize, s: &Sphere, prim: u32, kinds: u8) {
        self.cx[lane] = s.center.x;
        self.cy[lane] = s.center.y;
        self.cz[lane] = s.center.z;
        self.radius[lane] = s.radius;
        self.prim[lane] = prim;
        for (k, v) in self.visible.iter_mut().enumerate() {
            if kinds & (1 << k) != 0 {
                *v |= 1 << lane;
            }
        }
    }
}

/// The index of a ray kind in [`SphereBlock::visible`].
#[inline(always)]
fn kind_index(kind: RayKind) -> usize {
    match kind {
        RayKind::Primary => 0,
        RayKind::Reflection => 1,
        RayKind::Any => 2,
        RayKind::Shadow => 3,
    }
}

const KINDS: [RayKind; 4] = [
    RayKind::Primary,
    RayKind::Reflection,
    RayKind::Any,
    RayKind::Shadow,
];

/// The blocks of the top-level BVH's plain-sphere leaves.
#[derive(Clone, Debug, Default)]
pub struct SphereLeaves {
    /// `first[s]`: the first block of the leaf that starts at BVH slot `s` (its `n` items fill
    /// blocks `first[s] .. first[s] + ⌈n/4⌉`), or [`NONE`]. Empty when no leaf qualifies.
    first: Vec<u32>,
    blocks: Vec<SphereBlock>,
}

/// The sphere of entry `entry` of [`Geometry::bounded`] when it is a plain sphere: a primitive
/// whose probe is its untransformed sphere's (no condition, bound, cull box or placement).
fn plain_sphere(geo: &Geometry, entry: u32) -> Option<&Sphere> {
    if entry & Geometry::GROUP != 0 {
        return None;
    }
    let p = &geo.prims[entry as usize];
    if p.constraint.is_some()
        || p.bound.is_some()
        || p.cull_box.is_some()
        || p.shape.placement.is_some()
    {
        return None;
    }
    match &p.shape.shape {
        Shape::Sphere(s) => Some(s),
        _ => None,
    }
}

impl SphereLeaves {
    /// The leaf size for the BVH over `geo.bounded`: 8 (two blocks) when at least half of the
    /// entries are plain spheres, else the BVH's default of 4.
    ///
    /// What we measured (callgrind, `spheres_10k` at 240x180, one thread): leaves of 4 / 6 / 8
    /// ran 351.8 / 350.4 / 350.3 M instructions for the whole process, the same image; a
    /// camera ray made 4.1 node tests and 1.5 leaf visits with leaves of 8.
    pub fn leaf_size(geo: &Geometry) -> usize {
        let plain = geo
            .bounded
            .iter()
            .filter(|&&e| plain_sphere(geo, e).is_some())
            .count();
        if plain * 2 >= geo.bounded.len() { 8 } else { 4 }
    }

    /// The blocks for `geo`'s BVH (none when `geo` has no BVH or no leaf of plain spheres).
    pub fn build(geo: &Geometry) -> SphereLeaves {
        if geo.bounded.len() <= super::csg::DIRECT_MAX {
            return SphereLeaves::default();
        }
        let order = geo.bvh.order();
        let plain = |slot: usize| -> Option<(u32, &Sphere)> {
            let entry = geo.bounded[order[slot] as usize];
            plain_sphere(geo, entry).map(|s| (entry, s))
        };
        let mut first = vec![NONE; order.len()];
        let mut blocks = Vec::new();
        for (start, count) in geo.bvh.leaf_ranges() {
            let slots = start as usize..(start + count) as usize;
            if !slots.clone().all(|s| plain(s).is_some()) {
                continue;
            }
            first[start as usize] = blocks.len() as u32;
            let mut block = SphereBlock::default();
            for (i, slot) in slots.enumerate() {
                let Some((prim, s)) = plain(slot) else {
                    continue;
                };
                let p = &geo.prims[prim as usize];
                let kinds = KINDS
                    .iter()
                    .enumerate()
                    .filter(|(_, k)| Geometry::visible(p, **k))
                    .fold(0u8, |m, (i, _)| m | 1 << i);
                block.set(i % 4, s, prim, kinds);
                if i % 4 == 3 {
                    blocks.push(std::mem::take(&mut block));
                }
            }
            if count % 4 != 0 {
                blocks.push(block);
            }
        }
        if blocks.is_empty() {
            return SphereLeaves::default();
        }
        SphereLeaves { first, blocks }
    }

    /// Whether no leaf is made of plain spheres (then the caller's item-by-item path is all).
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.blocks.is_empty()
    }

    /// The closest-hit traversal of `geo`'s BVH from `limit` down: leaves of plain spheres are
    /// tested here, other items by `other(item, limit)` (`item` an index into
    /// [`Geometry::bounded`]), which returns the new limit when it found a nearer hit. Returns the
    /// nearest hit, as `(primitive, t)`, when it lies on a sphere tested here, and `None` when
    /// the nearest is `other`'s or there is none: every hit found is nearer than all before it.
    #[inline]
    pub fn closest(
        &self,
        geo: &Geometry,
        ray: &Ray,
        tmin: f64,
        limit: f64,
        kind: RayKind,
        other: impl FnMut(u32, f64) -> Option<f64>,
    ) -> Option<(u32, f64)> {
        let box_ray = BoxRay::new(&crate::accel::Ray::new(ray.origin, ray.dir));
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut leaf = Closest::<_, true>::new(self, geo, ray, tmin, kind, other);
            geo.bvh
                .closest_slots(&box_ray, tmin.max(0.0), limit, &mut leaf);
            return leaf.best;
        }
        let mut leaf = Closest::<_, false>::new(self, geo, ray, tmin, kind, other);
        geo.bvh
            .closest_slots(&box_ray, tmin.max(0.0), limit, &mut leaf);
        leaf.best
    }

    /// Whether a shadow ray meets something in `(tmin, tmax)`: leaves of plain spheres are tested
    /// here (spheres that cast shadows), other items by `other(item)`.
    #[inline]
    pub fn any_shadow(
        &self,
        geo: &Geometry,
        ray: &Ray,
        tmin: f64,
        tmax: f64,
        other: impl FnMut(u32) -> bool,
    ) -> bool {
        let box_ray = BoxRay::new(&crate::accel::Ray::new(ray.origin, ray.dir));
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut leaf = Any::<_, true>::new(self, geo, ray, tmin, tmax, other);
            return geo.bvh.any_slots(&box_ray, tmin.max(0.0), tmax, &mut leaf);
        }
        let mut leaf = Any::<_, false>::new(self, geo, ray, tmin, tmax, other);
        geo.bvh.any_slots(&box_ray, tmin.max(0.0), tmax, &mut leaf)
    }

    /// The blocks of the leaf at `start` with `count` items (`None`: not plain spheres).
    #[inline(always)]
    fn leaf(&self, start: u32, count: u32) -> Option<&[SphereBlock]> {
        let first = self.first[start as usize];
        if first == NONE {
            return None;
        }
        let first = first as usize;
        Some(&self.blocks[first..first + count.div_ceil(4) as usize])
    }
}

/// A ray as the lanes read it: origin, direction and `|dir|²`, and whether a sphere can be hit
/// at all ([`Sphere::root_in`] rejects an infinite `|dir|²`; a NaN fails every lane anyway).
#[derive(Clone, Copy)]
struct RayLanes {
    o: [f64; 3],
    d: [f64; 3],
    a: f64,
    enabled: u32,
}

impl RayLanes {
    #[inline(always)]
    fn new(ray: &Ray) -> RayLanes {
        let a = ray.dir.length_squared();
        RayLanes {
            o: ray.origin.to_array(),
            d: ray.dir.to_array(),
            a,
            enabled: if a == f64::INFINITY { 0 } else { 0xf },
        }
    }
}

/// Per-lane outcome of [`roots_avx2`].
#[derive(Clone, Copy)]
struct Roots {
    /// Lanes whose nearer root in the interval is in `t`.
    hit: u32,
    /// Lanes that need [`Sphere::probe`] itself (`q = 0`, where the root is exactly zero).
    exact: u32,
    t: [f64; 4],
}

/// [`Sphere::root_in`] on the four lanes of `b` at once with AVX2: the same operations in the
/// same order per lane, so each lane's root is bit-identical to the scalar one. Lanes outside
/// `lanes` are reported in neither mask.
///
/// A `#[target_feature]` function: inlined into the AVX2 BVH traversal, which has the feature,
/// and called as a whole from any caller without it. (Written as a plain `#[inline(always)]`
/// function, its intrinsics became one call each wherever LLVM kept a caller out of line, as it
/// did for the shadow leaf's iterator once the BVH had a second AVX2 traversal: spheres_10k took
/// 1.6x the CPU time at 10% more instructions.)
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn roots_avx2(b: &SphereBlock, ray: &RayLanes, lanes: u32, tmin: f64, tmax: f64) -> Roots {
    use std::arch::x86_64::*;
    // SAFETY: the caller guarantees AVX2; the block's rows are 32 aligned bytes each.
    unsafe {
        let zero = _mm256_setzero_pd();
        let ocx = _mm256_sub_pd(_mm256_set1_pd(ray.o[0]), _mm256_load_pd(b.cx.as_ptr()));
        let ocy = _mm256_sub_pd(_mm256_set1_pd(ray.o[1]), _mm256_load_pd(b.cy.as_ptr()));
        let ocz = _mm256_sub_pd(_mm256_set1_pd(ray.o[2]), _mm256_load_pd(b.cz.as_ptr()));
        let (dx, dy, dz) = (
            _mm256_set1_pd(ray.d[0]),
            _mm256_set1_pd(ray.d[1]),
            _mm256_set1_pd(ray.d[2]),
        );
        let a = _mm256_set1_pd(ray.a);
        // b = oc·dir, summed as glam's dot: (x + y) + z.
        let bb = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(ocx, dx), _mm256_mul_pd(ocy, dy)),
            _mm256_mul_pd(ocz, dz),
        );
        let s = _mm256_div_pd(bb, a);
        let lx = _mm256_sub_pd(ocx, _mm256_mul_pd(dx, s));
        let ly = _mm256_sub_pd(ocy, _mm256_mul_pd(dy, s));
        let lz = _mm256_sub_pd(ocz, _mm256_mul_pd(dz, s));
        let ll = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(lx, lx), _mm256_mul_pd(ly, ly)),
            _mm256_mul_pd(lz, lz),
        );
        let r = _mm256_load_pd(b.radius.as_ptr());
        let r2 = _mm256_mul_pd(r, r);
        let disc = _mm256_mul_pd(a, _mm256_sub_pd(r2, ll));
        // Not NaN and not negative (an ordered comparison is false for NaN).
        let ok = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_GE_OQ>(disc, zero)) as u32 & lanes;
        if ok == 0 {
            return Roots {
                hit: 0,
                exact: 0,
                t: [0.0; 4],
            };
        }
        // q = -(b + copysign(√disc, b)); negation and copysign are sign-bit operations.
        let sign = _mm256_set1_pd(-0.0);
        let root = _mm256_sqrt_pd(disc);
        let signed = _mm256_or_pd(_mm256_andnot_pd(sign, root), _mm256_and_pd(sign, bb));
        let q = _mm256_xor_pd(_mm256_add_pd(bb, signed), sign);
        let exact = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_EQ_OQ>(q, zero)) as u32 & ok;
        let c = _mm256_sub_pd(
            _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(ocx, ocx), _mm256_mul_pd(ocy, ocy)),
                _mm256_mul_pd(ocz, ocz),
            ),
            r2,
        );
        let x = _mm256_div_pd(c, q);
        let y = _mm256_div_pd(q, a);
        // The nearer root first; with a NaN, `y` first (as `x <= y` is then false).
        let le = _mm256_cmp_pd::<_CMP_LE_OQ>(x, y);
        let lo = _mm256_blendv_pd(y, x, le);
        let hi = _mm256_blendv_pd(x, y, le);
        let (tlo, thi) = (_mm256_set1_pd(tmin), _mm256_set1_pd(tmax));
        let in0 = _mm256_and_pd(
            _mm256_cmp_pd::<_CMP_GT_OQ>(lo, tlo),
            _mm256_cmp_pd::<_CMP_LT_OQ>(lo, thi),
        );
        let in1 = _mm256_and_pd(
            _mm256_cmp_pd::<_CMP_GT_OQ>(hi, tlo),
            _mm256_cmp_pd::<_CMP_LT_OQ>(hi, thi),
        );
        let hit = _mm256_movemask_pd(_mm256_or_pd(in0, in1)) as u32 & ok & !exact;
        let mut t = [0.0f64; 4];
        _mm256_storeu_pd(t.as_mut_ptr(), _mm256_blendv_pd(hi, lo, in0));
        Roots { hit, exact, t }
    }
}

/// [`Sphere::probe`]'s result from its unrefined root `t` (what [`Sphere::root_in`] returned
/// for the same ray and interval): the same refinement, written as it is there.
#[inline(always)]
fn refined(s: &Sphere, ray: &Ray, t: f64, tmin: f64, tmax: f64) -> f64 {
    let oc = ray.origin - s.center;
    let r2 = s.radius * s.radius;
    let tr = refine(t, |t: f64| {
        let p = oc + ray.dir * t;
        (p.length_squared() - r2, 2.0 * p.dot(ray.dir))
    });
    if tr > tmin && tr < tmax { tr } else { t }
}

/// The nearest-hit test of one block's `lanes` below `limit`, in lane order as the item-by-item
/// loop would probe them: each accepted hit lowers the limit. Returns the new limit and the lane
/// of the last hit accepted.
///
/// Exact against [`Sphere::probe`] with the limit of the moment: the roots are found once for
/// the limit at entry, and a lane's root `t` found there is the probe's root under a lower limit
/// exactly when `t` is below it (an interval's nearer root stays the nearer root of a smaller
/// interval, and a root beyond the limit leaves the other beyond it too); the refinement does not
/// depend on the limit, only its acceptance does, which is tested with the limit of the moment.
#[inline(always)]
fn closest_in_block<const AVX2: bool>(
    b: &SphereBlock,
    ray: &Ray,
    lanes_ray: &RayLanes,
    lanes: u32,
    tmin: f64,
    mut limit: f64,
) -> (f64, Option<usize>) {
    let mut best = None;
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: AVX2 is true only where the CPU has AVX2.
        let r = unsafe { roots_avx2(b, lanes_ray, lanes, tmin, limit) };
        let mut m = r.hit | r.exact;
        while m != 0 {
            let lane = m.trailing_zeros() as usize;
            m &= m - 1;
            let s = b.sphere(lane);
            let t = if r.exact & (1 << lane) != 0 {
                s.probe(ray, tmin, limit)
            } else {
                let t = r.t[lane];
                (t < limit).then(|| refined(&s, ray, t, tmin, limit))
            };
            if let Some(t) = t {
                limit = t;
                best = Some(lane);
            }
        }
        return (limit, best);
    }
    let _ = lanes_ray;
    let mut m = lanes;
    while m != 0 {
        let lane = m.trailing_zeros() as usize;
        m &= m - 1;
        if let Some(t) = b.sphere(lane).probe(ray, tmin, limit) {
            limit = t;
            best = Some(lane);
        }
    }
    (limit, best)
}

/// Whether one of the block's `lanes` has a root in `(tmin, tmax)` ([`Sphere::root_in`]).
#[inline(always)]
fn any_in_block<const AVX2: bool>(
    b: &SphereBlock,
    ray: &Ray,
    lanes_ray: &RayLanes,
    lanes: u32,
    tmin: f64,
    tmax: f64,
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: AVX2 is true only where the CPU has AVX2.
        let r = unsafe { roots_avx2(b, lanes_ray, lanes, tmin, tmax) };
        if r.hit != 0 {
            return true;
        }
        let mut m = r.exact;
        while m != 0 {
            let lane = m.trailing_zeros() as usize;
            m &= m - 1;
            if b.sphere(lane).root_in(ray, tmin, tmax).is_some() {
                return true;
            }
        }
        return false;
    }
    let _ = lanes_ray;
    let mut m = lanes;
    while m != 0 {
        let lane = m.trailing_zeros() as usize;
        m &= m - 1;
        if b.sphere(lane).root_in(ray, tmin, tmax).is_some() {
            return true;
        }
    }
    false
}

/// The closest-hit leaf visitor of [`SphereLeaves::closest`].
struct Closest<'a, F, const AVX2: bool> {
    leaves: &'a SphereLeaves,
    order: &'a [u32],
    ray: &'a Ray,
    lanes: RayLanes,
    tmin: f64,
    kind: usize,
    /// The nearest hit so far when it lies on a sphere of a block: `(primitive, t)`.
    best: Option<(u32, f64)>,
    other: F,
}

impl<'a, F, const AVX2: bool> Closest<'a, F, AVX2> {
    #[inline(always)]
    fn new(
        leaves: &'a SphereLeaves,
        geo: &'a Geometry,
        ray: &'a Ray,
        tmin: f64,
        kind: RayKind,
        other: F,
    ) -> Self {
        Closest {
            leaves,
            order: geo.bvh.order(),
            ray,
            lanes: RayLanes::new(ray),
            tmin,
            kind: kind_index(kind),
            best: None,
            other,
        }
    }
}

impl<F: FnMut(u32, f64) -> Option<f64>, const AVX2: bool> ClosestLeaf
    for &mut Closest<'_, F, AVX2>
{
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32, t_max: f64) -> Option<f64> {
        let mut limit = t_max;
        let mut found = false;
        let Some(blocks) = self.leaves.leaf(start, count) else {
            for slot in start..start + count {
                if let Some(t) = (self.other)(self.order[slot as usize], limit) {
                    limit = t;
                    self.best = None;
                    found = true;
                }
            }
            return found.then_some(limit);
        };
        for b in blocks {
            let lanes = u32::from(b.visible[self.kind]) & self.lanes.enabled;
            if lanes == 0 {
                continue;
            }
            let (l, lane) =
                closest_in_block::<AVX2>(b, self.ray, &self.lanes, lanes, self.tmin, limit);
            if let Some(lane) = lane {
                limit = l;
                self.best = Some((b.prim[lane], l));
                found = true;
            }
        }
        found.then_some(limit)
    }
}

/// The any-hit leaf visitor of [`SphereLeaves::any_shadow`].
struct Any<'a, F, const AVX2: bool> {
    leaves: &'a SphereLeaves,
    order: &'a [u32],
    ray: &'a Ray,
    lanes: RayLanes,
    tmin: f64,
    tmax: f64,
    other: F,
}

impl<'a, F, const AVX2: bool> Any<'a, F, AVX2> {
    #[inline(always)]
    fn new(
        leaves: &'a SphereLeaves,
        geo: &'a Geometry,
        ray: &'a Ray,
        tmin: f64,
        tmax: f64,
        other: F,
    ) -> Self {
        Any {
            leaves,
            order: geo.bvh.order(),
            ray,
            lanes: RayLanes::new(ray),
            tmin,
            tmax,
            other,
        }
    }
}

/// By reference, as [`Closest`]: the traversal takes its visitor by value, and moving this one
/// (about 150 bytes) cost a `memcpy` call per shadow ray (21.6 M instructions in `spheres_10k`
/// at 1024x768).
impl<F: FnMut(u32) -> bool, const AVX2: bool> AnyLeaf for &mut Any<'_, F, AVX2> {
    #[inline(always)]
    fn visit(&mut self, start: u32, count: u32) -> bool {
        let Some(blocks) = self.leaves.leaf(start, count) else {
            return (start..start + count).any(|slot| (self.other)(self.order[slot as usize]));
        };
        let shadow = kind_index(RayKind::Shadow);
        for b in blocks {
            let lanes = u32::from(b.visible[shadow]) & self.lanes.enabled;
            if lanes != 0
                && any_in_block::<AVX2>(b, self.ray, &self.lanes, lanes, self.tmin, self.tmax)
            {
                return true;
            }
        }
        false
    }
}

#[cfg(test)]
mod tests;
