//! The unbounded entries of scenes tested with the BVH, when they are all plain planes (a floor,
//! a wall): each plane's constants prepared, tested without the generic dispatch.
//!
//! The generic path reaches a plane through the entry's group bit, the visibility match, a look
//! at the primitive's conditions, bound and cull box, the placement and the shape dispatch, and
//! divides by the normal's length for the refinement. What we measured (callgrind, the csg
//! bench scene at 240x180, one thread): about 110 instructions per closest-hit query and 85 per
//! shadow ray for its one plane; prepared, the whole process went from 301.4 to 292.2 M
//! instructions. (The prepared [`Flat`](super::flat::Flat) list over the same entries cost
//! 3.6 M more than the generic path there: its walk is made for mixed lists.) Each test
//! computes the bits the generic one computes, in the same order.

use glam::DVec3;

use super::flat::hidden_mask;
use super::ray::Ray;
use super::scene::Geometry;
use super::shapes::{Probe, Shape, plane_occludes, plane_probe_unit, plane_unit};

/// One plain plane primitive: no placement, conditions, bound or cull box.
#[derive(Debug, Clone, PartialEq)]
pub struct PlainPlane {
    pub normal: DVec3,
    pub distance: f64,
    /// [`plane_unit`] of the plane, for its refinement.
    pub unit: Option<(DVec3, f64)>,
    pub prim: u32,
    /// [`hidden_mask`] of the primitive.
    pub hidden: u8,
}

/// [`Geometry::unbounded`] as plain planes, in the same order.
#[derive(Debug, Clone, PartialEq)]
pub struct PlainPlanes(pub Vec<PlainPlane>);

impl PlainPlanes {
    /// The planes of `geo.unbounded`, when every entry is a plain plane and there is one.
    pub fn new(geo: &Geometry) -> Option<PlainPlanes> {
        if geo.unbounded.is_empty() {
            return None;
        }
        geo.unbounded
            .iter()
            .map(|&i| {
                if i & Geometry::GROUP != 0 {
                    return None;
                }
                let p = &geo.prims[i as usize];
                let plain = p.constraint.is_none()
                    && p.cull_box.is_none()
                    && p.bound.is_none()
                    && p.shape.placement.is_none();
                match &p.shape.shape {
                    Shape::Plane { normal, distance } if plain => Some(PlainPlane {
                        normal: *normal,
                        distance: *distance,
                        unit: plane_unit(*normal, *distance),
                        prim: i,
                        hidden: hidden_mask(p),
                    }),
                    _ => None,
                }
            })
            .collect::<Option<Vec<_>>>()
            .map(PlainPlanes)
    }

    /// Probes each plane a ray sees (`bit`: its kind's [`hidden_mask`] bit) below `limit`,
    /// lowering it and setting `best` on a hit, as the generic closest-hit query does.
    #[inline(always)]
    pub fn closest(
        &self,
        ray: &Ray,
        tmin: f64,
        bit: u8,
        limit: &mut f64,
        best: &mut Option<(u32, Probe)>,
    ) {
        for p in &self.0 {
            if p.hidden & bit == 0
                && let Some(t) = plane_probe_unit(ray, tmin, *limit, p.normal, p.distance, p.unit)
            {
                *limit = t;
                *best = Some((p.prim, Probe::at(t)));
            }
        }
    }

    /// Whether a shadow-casting plane is hit in `(tmin, tmax)`.
    #[inline(always)]
    pub fn occludes(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        self.0
            .iter()
            .any(|p| p.hidden & 4 == 0 && plane_occludes(ray, tmin, tmax, p.normal, p.distance))
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use crate::lower::LowerOptions;
    use crate::render::csg::RayKind;
    use crate::render::ray::Ray;
    use crate::render::tests::{Gen, assert_same_answers};

    /// Planes hidden from each ray kind, tilted and unit, among enough objects for the BVH
    /// (CSG groups and spheres): every query answers bit for bit as the generic path does.
    #[test]
    fn scene_queries_match_the_generic_path() {
        let src = r#"
            plane { y, -1 pigment { rgb 1 } }
            plane { <1, 2, 0.5>, 7 pigment { rgb 1 } no_shadow }
            plane { -x, 9 pigment { rgb 1 } no_image }
            plane { z, 8 pigment { rgb 1 } no_reflection }
            #for (I, -2, 2)
              #for (J, -1, 1)
                difference {
                  intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } }
                  cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 }
                  rotate <I*10, J*20, 0> translate <I*2.1, 0, J*2.1>
                  pigment { rgb 1 }
                }
                sphere { <I*2.1, 2, J*2.1>, 0.5 pigment { rgb 1 } }
              #end
            #end
        "#;
        let scene = crate::render::tests::from_text(src, &LowerOptions::default());
        let geo = &scene.geometry;
        assert!(
            geo.flat.is_none() && geo.planes.as_ref().is_some_and(|p| p.0.len() == 4),
            "the BVH scene's four planes are prepared"
        );
        let mut plain = geo.clone();
        plain.planes = None;
        let kinds = [
            RayKind::Primary,
            RayKind::Reflection,
            RayKind::Any,
            RayKind::Shadow,
        ];
        let mut g = Gen(0x91A_4E5);
        let (mut planes, mut shadowed) = (0, 0);
        for i in 0..20_000 {
            let origin = g.unit() * g.scale(-1.0, 1.2) * 6.0;
            let dir = match g.below(4) {
                0 => (g.unit() * 3.0 - origin).normalize(),
                1 => g.unit(),
                // Parallel to the floor, within POV-Ray's tolerance of it, or along an axis.
                2 => DVec3::new(g.uniform() - 0.5, g.special(1e-11), g.uniform() - 0.5),
                _ => g.unit() * g.scale(-3.0, 3.0),
            };
            let ray = Ray::new(origin, dir);
            let kind = kinds[g.below(4) as usize];
            let tmin = [1e-9, 0.0, 1e-4][g.below(3) as usize];
            let tmax = [f64::INFINITY, 5.0, 1e12][g.below(3) as usize];
            let (want, want_any) = assert_same_answers(geo, &plain, &ray, (tmin, tmax), kind, i);
            planes += want.is_some_and(|h| h.prim < 4) as usize;
            shadowed += want_any as usize;
        }
        assert!(
            planes > 3_000 && shadowed > 3_000,
            "{planes} plane hits, {shadowed} shadowed"
        );
    }
}
