//! A render-space ball around every hit of a CSG group, tested before the ray is mapped into
//! the group's space.
//!
//! A group whose [`IntervalPlan`](super::IntervalPlan) wants its points inside a sphere has all
//! its hits in that sphere; placed into render space (rotations and translations keep a sphere
//! a sphere of the same radius, other maps stretch it by at most the map's norm) and padded, it
//! rejects the rays whose line misses it for the price of one discriminant, before the ray
//! is mapped (two matrix products), its direction inverted (three divisions) and the plan's
//! first intervals computed. The padding (a millionth of the radius) and the test's tolerance
//! (a billionth of the size of its terms) lie far beyond the rounding of the two computations,
//! so a rejected ray is one the plan would reject too: the images do not change.
//!
//! What we measured (callgrind, the csg bench scene at 240x180, one thread): the ball rejects
//! 28% of the closest-hit visits of a group and a third of the shadow rays' ones, at about 20
//! instructions a visit against about 120 a rejection saves; the whole process went from 292.2
//! to 290.9 M instructions.

use glam::{DMat3, DVec3};

use crate::render::ray::Ray;
use crate::render::shapes::Placement;

/// A ball in render space (centre and squared radius, padded).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball {
    center: DVec3,
    r2: f64,
}

impl Ball {
    /// The ball around the group-space sphere `(center, r2)` (squared radius) placed by
    /// `placement` (`None`: group space is render space); `None` for a sphere or map that is
    /// not finite.
    pub fn new(center: DVec3, r2: f64, placement: Option<&Placement>) -> Option<Ball> {
        let (center, stretch2) = match placement {
            None => (center, 1.0),
            Some(pl) => (
                pl.render_from_object.transform_point3(center),
                norm2_bound(&pl.render_from_object.matrix3),
            ),
        };
        let radius = (r2 * stretch2).sqrt() * (1.0 + 1e-6) + 1e-9 * center.abs().max_element();
        let ball = Ball {
            center,
            r2: radius * radius,
        };
        (center.is_finite() && ball.r2.is_finite()).then_some(ball)
    }

    /// Whether the line of `ray` misses the ball by more than any rounding: then no hit of the
    /// group lies on it. (A NaN anywhere, or a zero direction, never misses.)
    #[inline(always)]
    pub fn misses(&self, ray: &Ray) -> bool {
        let oc = ray.origin - self.center;
        let a = ray.dir.length_squared();
        let b = oc.dot(ray.dir);
        let o2 = oc.length_squared();
        // The line's squared distance from the centre, times `a`, is `a·o2 - b²`: it misses
        // where that exceeds `a·r2`, with a tolerance of a billionth of the terms' size (their
        // rounding is a few units of 10⁻¹⁶ of it).
        let disc = b * b - a * (o2 - self.r2);
        disc < -1e-9 * (b * b + a * (o2 + self.r2))
    }
}

/// An upper bound on the squared norm of `m` (the largest eigenvalue of `mᵀm`, bounded by its
/// largest absolute row sum), slightly widened for its rounding: 1 and a few ulps for a
/// rotation.
fn norm2_bound(m: &DMat3) -> f64 {
    let g = m.transpose() * *m;
    let rows = [g.row(0), g.row(1), g.row(2)];
    let largest = rows
        .iter()
        .map(|r| r.abs().element_sum())
        .fold(0.0, f64::max);
    largest * (1.0 + 1e-12)
}

#[cfg(test)]
mod tests {
    use glam::DAffine3;

    use super::*;
    use crate::render::csg::RayKind;
    use crate::render::shapes::ShapeHit;
    use crate::render::tests::{Gen, assert_same_answers};

    /// Rays whose line passes the unit sphere within 1e-7 of its surface (inside, outside and
    /// grazing it), from near and far, under rotations, stretches and translations: a ray the
    /// ball rejects has its line outside the sphere by more than the rounding of the distance,
    /// measured in group space.
    #[test]
    fn a_rejected_line_misses_the_sphere() {
        let mut g = Gen(0xBA11);
        let (mut rejected, mut kept_close) = (0, 0);
        for i in 0..100_000 {
            let axis = g.unit();
            let angle = g.uniform() * 6.3;
            let stretch = match g.below(3) {
                0 => DVec3::ONE,
                1 => DVec3::splat(g.scale(-2.0, 2.0)),
                _ => DVec3::new(g.scale(-1.0, 1.0), g.scale(-1.0, 1.0), g.scale(-1.0, 1.0)),
            };
            let m = DAffine3::from_translation(g.unit() * g.scale(-2.0, 3.0))
                * DAffine3::from_axis_angle(axis, angle)
                * DAffine3::from_scale(stretch);
            let pl = Placement::new(m, m.inverse());
            let (center, r) = (g.unit() * g.uniform() * 2.0, g.scale(-1.0, 1.0));
            let ball = Ball::new(center, r * r, Some(&pl)).unwrap();
            // A group-space line at distance `h` from the centre.
            let d = g.unit();
            let side = g.unit().reject_from(d).normalize();
            let h = r * (1.0 + (g.uniform() - 0.5) * [1e-7, 1e-3, 1.0][g.below(3) as usize]);
            let along = (g.uniform() - 0.5) * g.scale(-1.0, 4.0);
            let origin_g = center + side * h + d * along;
            let ray = Ray::new(
                m.transform_point3(origin_g),
                m.transform_vector3(d * g.scale(-1.0, 1.0)),
            );
            // The exact distance, up to rounding of about 1e-15 of the sizes.
            let exact = (origin_g - center).reject_from(d).length();
            if ball.misses(&ray) {
                rejected += 1;
                assert!(
                    exact > r * (1.0 + 1e-7),
                    "case {i}: the line at {exact} from the centre of a sphere of radius {r} \
                     was rejected"
                );
            } else if exact > r * (1.0 + 1e-5)
                && stretch == DVec3::ONE
                && along.abs() < 4.0
                && m.translation.length() < 10.0
            {
                kept_close += 1;
            }
        }
        assert!(rejected > 20_000, "{rejected} rejected");
        // Unstretched and from near, only lines within the padding of the surface (or the
        // tolerance, which grows with the origin's distance) are kept though they miss.
        assert_eq!(kept_close, 0, "missing lines kept");
    }

    /// Groups placed by rotations, stretches and translations, with and without their balls:
    /// every query answers bit for bit the same, and the balls reject rays.
    #[test]
    fn scene_queries_match_the_plans_alone() {
        let src = r#"
            #for (I, -2, 2)
              #for (J, -1, 1)
                difference {
                  intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } }
                  cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 }
                  rotate <I*10, J*20, 0>
                  #if (J = 1) scale <1, 1.5, 0.5> #end
                  translate <I*2.1, 0, J*2.1>
                  pigment { rgb 1 }
                }
              #end
            #end
            intersection { box { -1, 1 } sphere { 0, 1.3 } translate y*3 pigment { rgb 1 } }
        "#;
        let scene = crate::render::tests::from_text(src, &crate::lower::LowerOptions::default());
        let geo = &scene.geometry;
        assert!(
            geo.groups.len() == 16 && geo.groups.iter().all(|g| g.ball.is_some()),
            "every group has a ball"
        );
        let mut plain = geo.clone();
        for g in &mut plain.groups {
            g.ball = None;
        }
        let kinds = [RayKind::Primary, RayKind::Reflection, RayKind::Shadow];
        let mut g = Gen(0xBA115);
        let (mut hits, mut shadowed, mut rejected) = (0, 0, 0);
        for i in 0..20_000 {
            let origin = g.unit() * g.scale(-1.0, 1.0) * 6.0;
            let target = match g.below(3) {
                // At a group's sphere, grazing it or near it.
                0 => {
                    let k = g.below(geo.groups.len() as u64) as usize;
                    let b = geo.groups[k].ball.unwrap();
                    b.center + g.unit() * b.r2.sqrt() * (1.0 + (g.uniform() - 0.5) * 1e-3)
                }
                _ => g.unit() * 4.0,
            };
            let ray = Ray::new(origin, (target - origin) * g.scale(-1.0, 1.0));
            rejected += geo
                .groups
                .iter()
                .filter(|g| g.ball.unwrap().misses(&ray))
                .count();
            let kind = kinds[g.below(3) as usize];
            let tmin = [1e-9, 1e-4][g.below(2) as usize];
            let tmax = [f64::INFINITY, 5.0][g.below(2) as usize];
            let (want, want_any) = assert_same_answers(geo, &plain, &ray, (tmin, tmax), kind, i);
            hits += want.is_some() as usize;
            shadowed += want_any as usize;
        }
        assert!(
            hits > 3_000 && shadowed > 3_000 && rejected > 100_000,
            "{hits} hits, {shadowed} shadowed, {rejected} rejected"
        );
    }

    /// The finish of a placed group's plan hit from the group-space ray the query kept is
    /// the finish from the render-space ray, bit for bit, on every kind of surface (box
    /// faces, the sphere, the holes' walls), and the query returns it.
    #[test]
    fn group_space_finishes_match_the_render_space_ones() {
        let src = r#"
            #for (I, -2, 2)
              difference {
                intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } }
                cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 } cylinder { -z*2, z*2, 0.4 }
                rotate <I*10, I*20, 5> translate <I*2.1, 0, 0>
                #if (I = 1) inverse #end
                pigment { rgb 1 }
              }
            #end
        "#;
        let scene = crate::render::tests::from_text(src, &crate::lower::LowerOptions::default());
        let geo = &scene.geometry;
        let planned: Vec<_> = geo
            .groups
            .iter()
            .filter_map(|g| Some((g.placement.as_ref()?, g.plan.as_ref()?)))
            .collect();
        assert!(planned.len() >= 4, "placed groups with plans");
        let mut g = Gen(0xF1215);
        let (mut hits, mut parts) = (0, [0usize; 3]);
        for i in 0..20_000 {
            let (pl, plan) = planned[g.below(planned.len() as u64) as usize];
            let centre = pl.render_from_object.transform_point3(DVec3::ZERO);
            let origin = centre + g.unit() * g.scale(0.0, 1.0) * 3.0;
            let target = centre + g.point(0.9);
            let ray = Ray::new(origin, (target - origin) * g.scale(-1.0, 1.0));
            let group_ray = pl.ray_to_object(&ray);
            let Some((prim, probe)) = plan.closest(
                &group_ray,
                group_ray.dir.recip(),
                1e-9,
                f64::INFINITY,
                RayKind::Primary,
            ) else {
                continue;
            };
            hits += 1;
            parts[(probe.part as usize).min(2)] += 1;
            let full = ShapeHit::default();
            let want = geo.prim_finish(prim, &ray, probe, &full);
            let got = geo.finish_in_group(prim, &ray, &group_ray, probe, &full);
            assert_eq!(format!("{got:?}"), format!("{want:?}"), "ray {i}: {ray:?}");
            let hit = geo
                .closest(&ray, 1e-9, f64::INFINITY, RayKind::Primary)
                .expect("the query finds a hit where the plan does");
            if hit.prim == prim {
                assert_eq!(format!("{:?}", hit.shape), format!("{want:?}"), "ray {i}");
            }
        }
        assert!(
            hits > 5_000 && parts.iter().all(|&n| n > 300),
            "{hits} hits, parts {parts:?}"
        );
    }

    /// Zero, NaN and infinite directions and origins are never rejected.
    #[test]
    fn degenerate_rays_are_kept() {
        let ball = Ball::new(DVec3::ZERO, 1.0, None).unwrap();
        for (o, d) in [
            (DVec3::new(5.0, 0.0, 0.0), DVec3::ZERO),
            (DVec3::new(5.0, 0.0, 0.0), DVec3::new(f64::NAN, 0.0, 0.0)),
            (DVec3::new(f64::NAN, 5.0, 0.0), DVec3::X),
            (DVec3::new(f64::INFINITY, 5.0, 0.0), DVec3::X),
            (
                DVec3::new(5.0, 5.0, 0.0),
                DVec3::new(f64::INFINITY, 0.0, 0.0),
            ),
        ] {
            assert!(!ball.misses(&Ray::new(o, d)), "{o} {d}");
        }
        assert!(ball.misses(&Ray::new(DVec3::new(5.0, 2.0, 0.0), DVec3::X)));
    }
}
