//! CSG groups: the leaves of a top-level CSG object tested together in one space must find the
//! hits the per-leaf path finds (the same object made ungroupable by a bound that contains it).

use glam::DVec3;

use crate::render::Scene;
use crate::render::csg::RayKind;
use crate::render::ray::Ray;
use crate::stress::render::scene_of;

/// The object `csg` (SDL, without its closing brace) lowered once as a group and once with a
/// `bounded_by` around everything, which keeps it on the per-leaf path and culls nothing.
fn both(csg: &str) -> (Scene, Scene) {
    let text = |extra: &str| {
        format!(
            "#version 3.7;\ncamera {{ location <0, 0, -10> look_at 0 }}\n{csg} {extra} }}\n\
             plane {{ y, -3 pigment {{ rgb 1 }} }}\n"
        )
    };
    let grouped = scene_of(&text(""), 64, 48).expect("grouped scene");
    let plain = scene_of(&text("bounded_by { sphere { 0, 1000 } }"), 64, 48).expect("plain");
    assert!(!grouped.geometry.groups.is_empty(), "not grouped: {csg}");
    assert!(
        plain.geometry.groups.is_empty(),
        "grouped despite a bound: {csg}"
    );
    (grouped, plain)
}

/// Rays from several origins through a grid around the object; the number whose nearest hit
/// (primitive, `t`, normal) or shadow answer differs between the two scenes.
fn mismatches(a: &Scene, b: &Scene) -> (usize, usize) {
    let origins = [
        DVec3::new(0.3, 0.7, -9.0),
        DVec3::new(-6.0, 4.0, -5.0),
        DVec3::new(5.0, -1.0, 6.0),
        DVec3::new(0.1, 8.0, 0.2),
    ];
    let (mut bad, mut hits) = (0, 0);
    for o in origins {
        for i in 0..41 {
            for j in 0..41 {
                let target = DVec3::new(i as f64 * 0.1 - 2.0, j as f64 * 0.1 - 2.0, 0.37);
                let ray = Ray::new(o, (target - o).normalize());
                let (ha, hb) = (
                    a.geometry.closest(&ray, 1e-4, 1e9, RayKind::Primary),
                    b.geometry.closest(&ray, 1e-4, 1e9, RayKind::Primary),
                );
                let same = match (ha, hb) {
                    (None, None) => true,
                    (Some(x), Some(y)) => {
                        hits += 1;
                        x.prim == y.prim
                            && (x.shape.t - y.shape.t).abs() <= 1e-9 * (1.0 + y.shape.t)
                            && (x.shape.normal.normalize() - y.shape.normal.normalize()).length()
                                < 1e-9
                    }
                    _ => false,
                };
                let shadow = |s: &Scene| s.geometry.any_shadow_hit(&ray, 1e-4, 20.0);
                if !same || shadow(a) != shadow(b) {
                    bad += 1;
                }
            }
        }
    }
    (bad, hits)
}

#[test]
fn grouped_csg_finds_the_hits_of_the_per_leaf_path() {
    let cases = [
        // The csg bench object: a rotated box, so the group works in the object's space.
        "difference { intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } } \
         cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 } cylinder { -z*2, z*2, 0.4 } \
         rotate <30, 40, 0> translate <0.2, 0, 0.5> pigment { rgb 1 }",
        // The Whitted scene's glass shell: everything bakes, the group works in render space.
        "difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <-0.7, 1, 0> \
         pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 }",
        // Members with their own transforms (one not a similarity), a cone, a merge, inverse.
        "merge { box { -1, 1 rotate z*20 } sphere { 0, 1 scale <1, 0.5, 1.5> translate x } \
         cone { -y, 0.8, y*1.5, 0.1 } difference { sphere { 0, 1.2 } box { 0, 2 } inverse } \
         rotate <10, 20, 30> scale 1.3 pigment { rgb 1 }",
        // Intersection with a plane (an unbounded leaf), clipped_by, a child without shadow.
        "intersection { sphere { 0, 1.5 } plane { <1, 1, 0>, 0.3 } \
         box { -1, 1 rotate y*45 no_shadow } clipped_by { box { -1.2, <1.2, 0.9, 1.2> } } \
         rotate x*15 pigment { rgb 1 }",
    ];
    for csg in cases {
        let (grouped, plain) = both(csg);
        let (bad, hits) = mismatches(&grouped, &plain);
        assert!(hits > 300, "too few hits to compare ({hits}): {csg}");
        // Rounding in another space may move a hit on an edge; no more than a few rays.
        assert!(bad <= 3, "{bad} of 6724 rays differ: {csg}");
    }
}

#[test]
fn groups_choose_their_space() {
    // Everything bakes under a translation: no placement, the leaves as the per-leaf path has them.
    let (g, _) = both("difference { sphere { 0, 0.9 } sphere { 0, 0.84 } translate <1, 0, 0>");
    assert!(g.geometry.groups[0].placement.is_none());
    assert_eq!(g.geometry.groups[0].members.len(), 2);
    // A rotated box: the object's own space, where the box and the cylinder are axis-aligned.
    let (g, _) = both("difference { box { -1, 1 } cylinder { -2*x, 2*x, 0.5 } rotate y*30");
    assert!(g.geometry.groups[0].placement.is_some());
    assert!(
        g.geometry.groups[0]
            .members
            .iter()
            .all(|m| m.shape.placement.is_none() && m.flat.is_some())
    );
    // Leaves that can never be hit (an empty intersection) are left out, as before.
    let s = scene_of(
        "#version 3.7;\nintersection { sphere { 0, 1 } sphere { 5*x, 1 } rotate y*30 }\n",
        8,
        8,
    )
    .unwrap();
    assert!(s.geometry.bounded.is_empty() && s.geometry.unbounded.is_empty());
}

/// The object `csg` (SDL, closing brace included) in a scene, lowered with its interval plan,
/// and the same geometry with the plan taken away (the member-by-member walk).
fn with_and_without_plan(csg: &str) -> (Scene, Scene) {
    let text = format!(
        "#version 3.7;\ncamera {{ location <0, 0, -10> look_at 0 }}\n{csg}\n\
         plane {{ y, -3 pigment {{ rgb 1 }} }}\n"
    );
    let planned = scene_of(&text, 64, 48).expect("scene");
    assert!(
        planned.geometry.groups.iter().any(|g| g.plan.is_some()),
        "no plan: {csg}"
    );
    let mut walked = scene_of(&text, 64, 48).expect("scene");
    for g in &mut walked.geometry.groups {
        g.plan = None;
    }
    (planned, walked)
}

#[test]
fn interval_plans_find_the_hits_of_the_member_walk() {
    let cases = [
        // The csg bench object.
        "difference { intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } } \
         cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 } cylinder { -z*2, z*2, 0.4 } \
         rotate <30, 40, 0> translate <0.2, 0, 0.5> pigment { rgb 1 } }",
        // A cylinder off the axes, a box hollowed by a sphere, members hidden from some rays.
        "difference { box { -1, 1 } sphere { <0.3, 0.2, -0.4>, 0.9 no_reflection } \
         cylinder { <-2, -1, 0.2>, <2, 1.5, -0.3>, 0.35 no_shadow } \
         rotate <-20, 10, 35> pigment { rgb 1 } }",
        // Intersection of cylinders (a Steinmetz solid) with a box face on one of their caps.
        "intersection { cylinder { -x, x, 1 } cylinder { -y*1.5, y*1.5, 1 } box { <-1, -2, -2>, 2 } \
         rotate y*25 scale 1.2 pigment { rgb 1 } }",
        // Holes whose caps lie in the box's faces (where the walk keeps the faces, since a
        // cylinder's inside test shrinks it at its caps), and caps inside a box. (Not a
        // wanted-inside cylinder's cap in a box's face: there the walk rejects the face and
        // takes the cap as the last bit of the point decides, and sees through where it does
        // not; the plan always finds the face.)
        "difference { box { -1, 1 } cylinder { -z, z, 0.5 } cylinder { <0.3, -1, 0.2>, \
         <0.3, 1, 0.2>, 0.3 } rotate <15, 25, 5> pigment { rgb 1 } }",
        "intersection { box { -1, 1 } cylinder { -z*0.8, z*0.8, 0.9 } rotate <-35, 5, 10> \
         pigment { rgb 1 } }",
    ];
    let origins = [
        DVec3::new(0.3, 0.7, -9.0),
        DVec3::new(-6.0, 4.0, -5.0),
        DVec3::new(5.0, -1.0, 6.0),
        DVec3::new(0.1, 8.0, 0.2),
        // Inside the solids or their holes.
        DVec3::new(0.05, -0.02, 0.03),
        DVec3::new(0.6, 0.55, -0.5),
    ];
    let kinds = [
        RayKind::Primary,
        RayKind::Reflection,
        RayKind::Shadow,
        RayKind::Any,
    ];
    for csg in cases {
        let (a, b) = with_and_without_plan(csg);
        let (mut bad, mut hits, mut total) = (0, 0, 0);
        for o in origins {
            for i in 0..41 {
                for j in 0..41 {
                    let target = DVec3::new(i as f64 * 0.07 - 1.4, j as f64 * 0.07 - 1.4, 0.13);
                    let ray = Ray::new(o, (target - o).normalize());
                    for kind in kinds {
                        total += 1;
                        let (ha, hb) = (
                            a.geometry.closest(&ray, 1e-4, 1e9, kind),
                            b.geometry.closest(&ray, 1e-4, 1e9, kind),
                        );
                        let same = match (ha, hb) {
                            (None, None) => true,
                            // The same point on the same plane: where a hole's cap lies in a
                            // box's face, the walk takes the cap or the face as the last bit of
                            // the point decides, the plan always the face (the point and the
                            // plane are what the image sees).
                            (Some(x), Some(y)) => {
                                hits += 1;
                                let (nx, ny) =
                                    (x.shape.normal.normalize(), y.shape.normal.normalize());
                                (x.shape.t - y.shape.t).abs() <= 1e-9 * (1.0 + y.shape.t)
                                    && nx.dot(ny).abs() > 1.0 - 1e-9
                            }
                            _ => false,
                        };
                        if !same {
                            bad += 1;
                        }
                    }
                    for tmax in [0.5, 3.0, 9.5, 20.0] {
                        total += 1;
                        let shadow = |s: &Scene| s.geometry.any_shadow_hit(&ray, 1e-4, tmax);
                        if shadow(&a) != shadow(&b) {
                            bad += 1;
                        }
                    }
                }
            }
        }
        assert!(hits > 2000, "too few hits to compare ({hits}): {csg}");
        // Only a ray within rounding of an edge, where the walk's point tests and the plan's
        // comparisons of `t`s may disagree, may differ.
        assert!(
            bad * 2000 <= total,
            "{bad} of {total} answers differ: {csg}"
        );
    }
}
