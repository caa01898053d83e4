//! Render-space boxes around the shadow casters of scenes tested without the BVH, so that a
//! shadow segment skips the objects whose box it misses before any shape test.
//!
//! Without the BVH (at most [`DIRECT_MAX`] bounded objects) a shadow query tested every object,
//! and a box, a cylinder or a rotated object costs a ray transform and a full intersection even
//! when the segment passes far from it. Every hit of an object lies inside its shape's bounds,
//! padded here far beyond the rounding of a hit point, so skipping an object whose box the segment
//! misses changes no answer.
//!
//! What we measured (callgrind, the focal-blur scene of `bench-sampling`: a plane, two spheres, a
//! rotated box and a cylinder): a shadow query cost about 1,020 instructions, 370 with the boxes.

use super::csg::{DIRECT_MAX, meets};
use super::flat::pad;
use super::flat_quad::{ErrorQuad, SphereQuad};
use super::ray::{Aabb, Ray};
use super::scene::{Geometry, Primitive};
use super::shapes::{PlacedShape, PreparedSphere, Shape, Sphere, plane_probe_unit, plane_unit};
use super::texture::{Layer, Pigment, Texture};
use glam::DVec3;

/// The shadow casters of a scene tested without the BVH (empty for other scenes).
#[derive(Debug, Clone, Default)]
pub struct ShadowCasters {
    /// How many primitives the geometry had when the list was made (a list made for other
    /// geometry is not used).
    prims: usize,

    /// Whether the list stands for the scene (a scene tested without the BVH).
    direct: bool,
    /// How many leaves the entries have, shadow casters or not (primitives, and the leaves of
    /// CSG groups).
    pub all_leaves: usize,
    /// The entries of [`Geometry::unbounded`] and [`Geometry::bounded`], in that order, with a box
    /// around their hits (`None`: unbounded); primitives that cast no shadow are left out.
    pub items: Vec<(u32, Option<Aabb>)>,
    /// The same objects leaf by leaf for the filtered-shadow walk, in scene order: primitive,
    /// its group and place there (leaves of CSG groups), box around its hits.
    pub leaves: Vec<CasterLeaf>,
    /// The same leaves as spheres and planes for the one-pass filtered-shadow walk, when every
    /// leaf is one (see [`ConstantCasters`]).
    pub constant: Option<ConstantCasters>,
}

/// The most leaves [`ConstantCasters`] takes (the walk's candidate limit, so that the walk it
/// stands for keeps a candidate per leaf).
pub const CONSTANT_MAX: usize = 6;

/// A scene's shadow casters when every leaf is a sphere (plain, or a leaf of a CSG group in
/// render space whose conditions its points always meet) or a plain plane: what the
/// filtered-shadow walk needs of them, without candidate structs, shape dispatch or boxes.
///
/// A shadow segment is then decided in one pass (`integrator::trace::constant_shadow`): a
/// leaf whose filter is zero and that has a hit on the segment blocks it; a leaf without a
/// constant filter that has a hit sends the segment to the general walk; the others' crossings
/// are walked as the general walk walks them (the same roots, refinements, error bounds and
/// steps), so the filter has the same bits.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantCasters {
    /// Leaves whose filter is zero.
    pub opaque: Vec<ConstantLeaf>,
    /// Leaves without a constant filter (a textured sphere or plane), and planes.
    pub other: Vec<ConstantLeaf>,
    /// Spheres with a constant non-zero filter, in scene order (the walk's tie-break).
    pub filtered: Vec<FilteredSphere>,
    /// The spheres of `opaque` then those of `filtered`, in that order, when there are two to
    /// four: their roots come from one pass over the lanes.
    pub quad: Option<SphereQuad>,
    /// How many spheres `opaque` holds (the first lanes of `quad`).
    pub opaque_spheres: u8,
    /// The spheres of `filtered` two by two, each twice ([`SpherePair`]).
    pub pairs: Vec<SpherePair>,
}

/// Two entries of [`ConstantCasters::filtered`] (or the last one alone), each in two lanes:
/// lanes `0, 1` hold entry `2j`, lanes `2, 3` entry `2j + 1`, so that one pass refines both
/// roots of both spheres and bounds the errors there.
#[derive(Debug, Clone, PartialEq)]
pub struct SpherePair {
    /// The probes' spheres ([`FilteredSphere::probe`]), for the Newton steps.
    pub probes: SphereQuad,
    /// The primitives' spheres ([`FilteredSphere::sphere`]), for the error bounds.
    pub spheres: ErrorQuad,
}

/// A sphere or plane leaf as its probe tests it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ConstantLeaf {
    Sphere(PreparedSphere),
    Plane {
        normal: DVec3,
        distance: f64,
        unit: Option<(DVec3, f64)>,
    },
}

impl ConstantLeaf {
    /// Whether the leaf has a hit in `(tmin, tmax)` (`a`: `ray.dir.length_squared()`): its
    /// probe's unrefined root is in the interval (the refinement never takes it out).
    #[inline(always)]
    pub fn has_hit(&self, ray: &Ray, a: f64, tmin: f64, tmax: f64) -> bool {
        match self {
            ConstantLeaf::Sphere(s) => s
                .roots(ray, a)
                .is_some_and(|r| r.first_in(tmin, tmax).is_some()),
            ConstantLeaf::Plane {
                normal,
                distance,
                unit,
            } => plane_probe_unit(ray, tmin, tmax, *normal, *distance, *unit).is_some(),
        }
    }
}

/// A sphere leaf with a constant, non-zero shadow filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilteredSphere {
    /// The sphere its probe solves (the leaf's, in render space).
    pub probe: PreparedSphere,
    /// The primitive's sphere, whose error bound the walk steps past a crossing by.
    pub sphere: Sphere,
    pub filter: DVec3,
    /// An earlier entry of [`ConstantCasters::filtered`] whose sphere holds this one (see
    /// [`CasterLeaf::within`]): a ray whose line misses that one misses this one.
    pub within: Option<u8>,
}

impl ConstantCasters {
    /// The list for `casters` (whose filters are set), if every leaf is a sphere or plane.
    fn new(geo: &Geometry, casters: &ShadowCasters) -> Option<ConstantCasters> {
        if !casters.direct || casters.all_leaves > CONSTANT_MAX {
            return None;
        }
        let mut out = ConstantCasters {
            opaque: Vec::new(),
            other: Vec::new(),
            filtered: Vec::new(),
            quad: None,
            opaque_spheres: 0,
            pairs: Vec::new(),
        };
        // Index into `filtered` of each leaf that went there.
        let mut place: Vec<Option<u8>> = Vec::with_capacity(casters.leaves.len());
        for leaf in &casters.leaves {
            let prim_sphere = match &geo.prims[leaf.prim as usize].shape {
                PlacedShape {
                    placement: None,
                    shape: Shape::Sphere(s),
                } => Some(*s),
                _ => None,
            };
            let shape = match (&leaf.plain, leaf.member) {
                (Some(PlainLeaf::Sphere(s)), _) => ConstantLeaf::Sphere(*s),
                (
                    Some(PlainLeaf::Plane {
                        normal,
                        distance,
                        unit,
                    }),
                    _,
                ) => ConstantLeaf::Plane {
                    normal: *normal,
                    distance: *distance,
                    unit: *unit,
                },
                (None, Some((g, m))) => {
                    let group = &geo.groups[g as usize];
                    let sl = group.members[m as usize].sphere.as_ref()?;
                    if group.placement.is_some() || !sl.spheres.is_empty() || !sl.others.is_empty()
                    {
                        return None;
                    }
                    ConstantLeaf::Sphere(sl.sphere)
                }
                (None, None) => return None,
            };
            let mut slot = None;
            match (shape, leaf.filter) {
                _ if leaf.opaque => out.opaque.push(shape),
                (ConstantLeaf::Sphere(probe), Some(filter)) => {
                    slot = u8::try_from(out.filtered.len()).ok();
                    out.filtered.push(FilteredSphere {
                        probe,
                        sphere: prim_sphere?,
                        filter,
                        within: leaf
                            .within
                            .and_then(|j| place.get(j as usize).copied().flatten()),
                    });
                }
                _ => out.other.push(shape),
            }
            place.push(slot);
        }
        let spheres: Vec<PreparedSphere> = out
            .opaque
            .iter()
            .filter_map(|l| match l {
                ConstantLeaf::Sphere(s) => Some(*s),
                ConstantLeaf::Plane { .. } => None,
            })
            .chain(out.filtered.iter().map(|f| f.probe))
            .collect();
        out.quad = (spheres.len() >= 2)
            .then(|| SphereQuad::new(&spheres))
            .flatten();
        out.opaque_spheres = (spheres.len() - out.filtered.len()) as u8;
        out.pairs = out
            .filtered
            .chunks(2)
            .map(|c| {
                let probes: Vec<_> = c.iter().flat_map(|f| [f.probe, f.probe]).collect();
                let spheres: Vec<_> = c.iter().flat_map(|f| [f.sphere, f.sphere]).collect();
                Some(SpherePair {
                    probes: SphereQuad::new(&probes)?,
                    spheres: ErrorQuad::new(&spheres)?,
                })
            })
            .collect::<Option<_>>()?;
        Some(out)
    }
}

/// How many leaves at the end of `leaves` belong to group `g`.
fn group_leaves(leaves: &[CasterLeaf], g: u32) -> usize {
    leaves
        .iter()
        .rev()
        .take_while(|l| l.member.is_some_and(|(lg, _)| lg == g))
        .count()
}

/// Whether `inner` and `outer` are sphere leaves of one group in render space, `inner`'s sphere
/// inside `outer`'s by far more than rounding (see [`crate::render::flat::always`]): then its
/// padded box lies inside the outer's, and a line that misses the outer sphere misses it.
fn nested(geo: &Geometry, inner: &CasterLeaf, outer: &CasterLeaf) -> bool {
    let sphere = |l: &CasterLeaf| {
        let (g, m) = l.member?;
        let group = &geo.groups[g as usize];
        if group.placement.is_some() {
            return None;
        }
        group.members[m as usize].sphere.as_ref().map(|s| s.sphere)
    };
    match (sphere(inner), sphere(outer)) {
        (Some(i), Some(o)) => crate::render::flat::always(&i, &o, true),
        _ => false,
    }
}

/// The constant shadow filter of primitive `p` (see [`ShadowCasters::set_filters`]).
fn constant_filter(p: &Primitive, textures: &[Texture]) -> Option<DVec3> {
    if p.interior_texture.is_some() || matches!(p.shape.shape, Shape::Mesh { .. }) {
        return None;
    }
    let [Layer::Plain(pl)] = textures.get(p.texture as usize)?.layers.as_slice() else {
        return None;
    };
    let Pigment::Solid(c) = pl.pigment else {
        return None;
    };
    let k = c.shadow_filter();
    k.is_finite().then_some(k)
}

/// One shadow-casting leaf.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CasterLeaf {
    pub prim: u32,
    pub member: Option<(u32, u32)>,
    pub bounds: Option<Aabb>,
    /// The leaf as a plain sphere or plane, prepared (`None`: probed as its primitive).
    pub plain: Option<PlainLeaf>,
    /// What a shadow ray's filter is multiplied by where it crosses the leaf, when that is the
    /// same at every point and from both sides (see [`ShadowCasters::set_filters`]).
    pub filter: Option<DVec3>,
    /// Whether that filter is zero (the leaf blocks every shadow ray it has a hit on).
    pub opaque: bool,
    /// An earlier leaf (index into [`ShadowCasters::leaves`]) that is a sphere leaf of the
    /// same CSG group whose sphere holds this leaf's sphere (a glass shell's inner sphere):
    /// a segment that misses the outer sphere's box or line misses this leaf.
    pub within: Option<u8>,
}

/// A plain primitive (no conditions, bound, cull box or placement) whose probe is prepared: the
/// probe [`Geometry::prim_probe`] makes, without the shape dispatch and the per-probe constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlainLeaf {
    Sphere(PreparedSphere),
    Plane {
        normal: DVec3,
        distance: f64,
        unit: Option<(DVec3, f64)>,
    },
}

impl PlainLeaf {
    /// The leaf for primitive `p`, if it is a plain sphere or plane.
    fn new(p: &Primitive) -> Option<PlainLeaf> {
        if p.constraint.is_some()
            || p.cull_box.is_some()
            || p.bound.is_some()
            || p.shape.placement.is_some()
        {
            return None;
        }
        match &p.shape.shape {
            Shape::Sphere(s) => Some(PlainLeaf::Sphere(s.prepared())),
            Shape::Plane { normal, distance } => Some(PlainLeaf::Plane {
                normal: *normal,
                distance: *distance,
                unit: plane_unit(*normal, *distance),
            }),
            _ => None,
        }
    }

    /// The `t` of the primitive's probe in `(tmin, tmax)` (what [`Shape::probe`] finds).
    #[inline(always)]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        match self {
            PlainLeaf::Sphere(s) => s.probe(ray, ray.dir.length_squared(), tmin, tmax),
            PlainLeaf::Plane {
                normal,
                distance,
                unit,
            } => plane_probe_unit(ray, tmin, tmax, *normal, *distance, *unit),
        }
    }
}

impl ShadowCasters {
    /// The casters of `geo` (an empty list when the scene is tested through the BVH).
    pub fn new(geo: &Geometry) -> ShadowCasters {
        let mut out = ShadowCasters {
            prims: geo.prims.len(),
            ..ShadowCasters::default()
        };
        if geo.bounded.len() > DIRECT_MAX {
            return out;
        }
        out.direct = true;
        out.all_leaves = geo
            .unbounded
            .iter()
            .chain(&geo.bounded)
            .map(|&item| {
                if item & Geometry::GROUP == 0 {
                    1
                } else {
                    geo.groups[(item & !Geometry::GROUP) as usize].members.len()
                }
            })
            .sum();
        let leaf_box = |prim: u32| geo.prims[prim as usize].shape.bounds().and_then(padded);
        for &item in geo.unbounded.iter().chain(&geo.bounded) {
            if item & Geometry::GROUP == 0 {
                if geo.prims[item as usize].flags.no_shadow {
                    continue;
                }
                let bounds = leaf_box(item);
                out.items.push((item, bounds));
                out.leaves.push(CasterLeaf {
                    prim: item,
                    member: None,
                    bounds,
                    plain: PlainLeaf::new(&geo.prims[item as usize]),
                    filter: None,
                    opaque: false,
                    within: None,
                });
                continue;
            }
            let g = item & !Geometry::GROUP;
            let group = &geo.groups[g as usize];
            let mut union: Option<Option<Aabb>> = None;
            for (k, m) in group.members.iter().enumerate() {
                if geo.prims[m.prim as usize].flags.no_shadow {
                    continue;
                }
                let bounds = leaf_box(m.prim);
                union = Some(match (union, bounds) {
                    (None, b) => b,
                    (Some(Some(a)), Some(b)) => Some(a.union(b)),
                    _ => None,
                });
                out.leaves.push(CasterLeaf {
                    prim: m.prim,
                    member: Some((g, k as u32)),
                    bounds,
                    plain: None,
                    filter: None,
                    opaque: false,
                    within: None,
                });
            }
            // Sphere leaves nested in earlier sphere leaves of the group.
            let first = out.leaves.len() - group_leaves(&out.leaves, g);
            for k in first..out.leaves.len() {
                out.leaves[k].within = (first..k)
                    .find(|&j| nested(geo, &out.leaves[k], &out.leaves[j]))
                    .and_then(|j| u8::try_from(j).ok());
            }
            if let Some(bounds) = union {
                out.items.push((item, bounds));
            }
        }
        out
    }

    /// Records each leaf's constant shadow filter: a primitive whose texture (`textures` indexed
    /// by [`Primitive::texture`]) is one plain layer of one colour, with no interior texture and
    /// no textures per mesh face, filters every shadow ray that crosses it by `rgb * filter +
    /// transmit` of that colour, the product the filtered-shadow walk computes per crossing (the
    /// same expression: the same bits). The walk then takes the product without looking at the
    /// texture, and a leaf whose filter is zero blocks any segment it has a hit in.
    pub fn set_filters(&mut self, geo: &Geometry, textures: &[Texture]) {
        for leaf in &mut self.leaves {
            let p = &geo.prims[leaf.prim as usize];
            leaf.filter = constant_filter(p, textures);
            leaf.opaque = leaf.filter == Some(DVec3::ZERO);
        }
        self.constant = ConstantCasters::new(geo, self);
    }

    /// The one-pass list, when it stands for `geo`'s shadow casters.
    #[inline]
    pub fn constant_for(&self, geo: &Geometry) -> Option<&ConstantCasters> {
        self.constant.as_ref().filter(|_| self.applies_to(geo))
    }

    /// Whether this list stands for `geo`'s shadow casters.
    #[inline]
    pub fn applies_to(&self, geo: &Geometry) -> bool {
        self.direct && self.prims == geo.prims.len()
    }

    /// Whether some shadow caster has a hit in `(tmin, tmax)` along `ray` (the answer of
    /// [`Geometry::any_shadow_hit`]); the list must apply to `geo`.
    #[inline]
    pub fn any_hit(&self, geo: &Geometry, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let inv_dir = ray.dir.recip();
        self.items.iter().any(|(item, bounds)| {
            meets(bounds, ray, inv_dir, tmin, tmax) && geo.item_occludes(*item, ray, tmin, tmax)
        })
    }
}

/// The box padded as CSG group leaves' are ([`pad`]); `None` for infinite boxes.
fn padded(b: Aabb) -> Option<Aabb> {
    b.is_finite().then(|| pad(b))
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::ShadowCasters;
    use crate::lower::LowerOptions;
    use crate::render::ray::Ray;

    /// The boxed query answers as [`Geometry::any_shadow_hit`](crate::render::scene::Geometry)
    /// on random segments, some from surfaces and many grazing the objects.
    #[test]
    fn same_answers_as_the_plain_query() {
        let scene = crate::render::tests::from_text(
            "camera { location <0, 2, -6> look_at 0 }
             plane { y, 0 pigment { color rgb 1 } }
             sphere { <-1.3, 0.8, -0.6>, 0.8 pigment { color rgb 1 } }
             box { <-0.3, 0, -2.2>, <0.3, 1.6, -1.6> rotate y*30 pigment { color rgb 1 } }
             cylinder { <2.6, 0, -1.8>, <2.6, 2.2, -1.8>, 0.25 pigment { color rgb 1 } }
             difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <1, 1, 1> scale <1, 2, 1>
                          pigment { color rgb 1 } }
             plane { x, 1.5 pigment { color rgb 1 } no_shadow }",
            &LowerOptions::default(),
        );
        let geo = &scene.geometry;
        let casters = ShadowCasters::new(geo);
        assert!(
            casters.applies_to(geo),
            "the scene is tested without the BVH"
        );
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let (mut blocked, mut clear) = (0, 0);
        for k in 0..20000 {
            let origin = DVec3::new(next() * 3.0, next() * 2.0 + 1.5, next() * 3.0);
            // Every fourth ray aims at a point on an object's box, to graze its edges.
            let target = if k % 4 == 0 {
                DVec3::new(
                    2.6 + 0.25 * next().signum(),
                    next() + 1.1,
                    -1.8 + 0.25 * next(),
                )
            } else {
                DVec3::new(next() * 4.0, next() * 3.0 + 1.0, next() * 4.0)
            };
            let Some(dir) = (target - origin).try_normalize() else {
                continue;
            };
            let ray = Ray::new(origin, dir);
            let (tmin, tmax) = (1e-6, (target - origin).length() * (1.0 + next() * 0.1));
            let plain = geo.any_shadow_hit(&ray, tmin, tmax);
            assert_eq!(
                casters.any_hit(geo, &ray, tmin, tmax),
                plain,
                "{ray:?} to {tmax}"
            );
            if plain {
                blocked += 1;
            } else {
                clear += 1;
            }
        }
        assert!(
            blocked > 3000 && clear > 3000,
            "{blocked} blocked, {clear} clear"
        );
    }
}
