//! The block tests against [`Sphere::probe`] and [`Sphere::root_in`], lane by lane and through a
//! whole scene's queries.

use glam::DVec3;

use super::*;
use crate::lower::LowerOptions;

use crate::render::tests::{Gen, assert_same_answers};

/// A ray with its interval: unit or scaled directions, now and then a degenerate one.
fn ray_case(g: &mut Gen) -> (Ray, f64, f64) {
    let origin = g.unit() * g.scale(-3.0, 6.0) * (g.below(4) as f64);
    let mut dir = g.unit();
    if g.below(3) == 0 {
        dir *= g.scale(-200.0, 200.0);
    }
    if g.below(50) == 0 {
        dir = g.unit() * g.special(1.0);
    }
    let (tmin, tmax) = match g.below(5) {
        0 => (0.0, f64::INFINITY),
        1 => (1e-6, g.scale(-3.0, 8.0)),
        2 => (-g.scale(-3.0, 3.0), g.scale(-3.0, 3.0)),
        3 => (g.special(1e-9), g.special(1e9)),
        _ => (g.scale(-12.0, -3.0), f64::INFINITY),
    };
    (Ray::new(origin, dir), tmin, tmax)
}

/// A sphere placed against `ray`: around a point of its line (met, grazed or missed, origin
/// inside or on the surface), tangent to it at its origin (the `q = 0` case), or anywhere.
fn sphere_case(g: &mut Gen, ray: &Ray) -> Sphere {
    let radius = match g.below(10) {
        0 => g.scale(-300.0, -100.0),
        1 => g.scale(100.0, 160.0),
        _ => g.scale(-4.0, 7.0),
    } * if g.below(20) == 0 { -1.0 } else { 1.0 };
    let r = radius.abs();
    let dir = ray.dir.normalize_or_zero();
    let center = match g.below(6) {
        // Through a point of the line at distance up to 1.5 r.
        0 | 1 => {
            ray.at(g.scale(-2.0, 4.0) * (g.below(3) as f64 - 1.0))
                + g.unit() * r * 1.5 * g.uniform()
        }
        // Grazing: the line passes at about r from the centre.
        2 => {
            let side = g.unit().reject_from(dir).normalize_or_zero();
            ray.at(g.scale(-2.0, 4.0))
                + side * r * (1.0 + (g.uniform() - 0.5) * g.scale(-16.0, -2.0))
        }
        // The origin on the surface, the direction tangent: b = 0 and disc = 0 where exact.
        3 => {
            let side = DVec3::new(dir.y, -dir.x, 0.0).normalize_or_zero();
            ray.origin + side * r
        }
        // The origin inside, near the surface, or on it.
        4 => ray.origin + g.unit() * r * [g.uniform(), 1.0, 1.0 + 1e-12][g.below(3) as usize],
        _ => g.unit() * g.scale(-3.0, 8.0),
    };
    Sphere {
        center: if g.below(100) == 0 {
            center * g.special(1.0)
        } else {
            center
        },
        radius: g.special(radius),
    }
}

fn bits(t: Option<f64>) -> Option<u64> {
    t.map(f64::to_bits)
}

/// One block's nearest-hit and any-hit tests against [`Sphere::probe`] and [`Sphere::root_in`]
/// on the same lanes in lane order, for the AVX2 lanes (where the CPU has them) and the portable
/// loop. Returns how many blocks had a hit.
fn check_blocks<const AVX2: bool>(cases: usize, seed: u64) -> usize {
    let mut g = Gen(seed);
    let mut hit_blocks = 0;
    for case in 0..cases {
        let (ray, tmin, tmax) = ray_case(&mut g);
        let mut block = SphereBlock::default();
        let spheres: Vec<Sphere> = (0..4).map(|_| sphere_case(&mut g, &ray)).collect();
        for (lane, s) in spheres.iter().enumerate() {
            block.set(lane, s, lane as u32, 0xf);
        }
        let lanes = match g.below(4) {
            0 => g.below(16) as u32,
            _ => 0xf,
        };
        // The item-by-item loop: each probe below the limit of the moment.
        let mut limit = tmax;
        let mut want = None;
        for (lane, s) in spheres.iter().enumerate() {
            if lanes & (1 << lane) != 0
                && let Some(t) = s.probe(&ray, tmin, limit)
            {
                limit = t;
                want = Some(lane);
            }
        }
        let lanes_ray = RayLanes::new(&ray);
        let (got_limit, got) = closest_in_block::<AVX2>(
            &block,
            &ray,
            &lanes_ray,
            lanes & lanes_ray.enabled,
            tmin,
            tmax,
        );
        assert_eq!(
            (got, got_limit.to_bits()),
            (want, limit.to_bits()),
            "closest, case {case}: {spheres:?} {ray:?} ({tmin}, {tmax}), lanes {lanes:b}"
        );
        let want_any = spheres
            .iter()
            .enumerate()
            .any(|(lane, s)| lanes & (1 << lane) != 0 && s.root_in(&ray, tmin, tmax).is_some());
        let got_any = any_in_block::<AVX2>(
            &block,
            &ray,
            &lanes_ray,
            lanes & lanes_ray.enabled,
            tmin,
            tmax,
        );
        assert_eq!(
            got_any, want_any,
            "any, case {case}: {spheres:?} {ray:?} ({tmin}, {tmax})"
        );
        // Each lane alone, for the bits of its t.
        for (lane, s) in spheres.iter().enumerate() {
            let (t, l) = closest_in_block::<AVX2>(
                &block,
                &ray,
                &lanes_ray,
                (1 << lane) & lanes_ray.enabled,
                tmin,
                tmax,
            );
            assert_eq!(
                bits(l.map(|_| t)),
                bits(s.probe(&ray, tmin, tmax)),
                "lane {lane}, case {case}: {s:?} {ray:?} ({tmin}, {tmax})"
            );
        }
        hit_blocks += want.is_some() as usize;
    }
    hit_blocks
}

#[test]
fn block_lanes_match_sphere_probe_bit_for_bit() {
    const CASES: usize = 100_000;
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        let hits = check_blocks::<true>(CASES, 0x5EED_B10C);
        // Both outcomes in bulk, or the comparison proves little.
        assert!(
            hits > CASES / 4 && hits < CASES * 3 / 4,
            "{hits} of {CASES} blocks hit"
        );
    } else {
        eprintln!("no AVX2 on this CPU: only the portable lanes are tested");
    }
    let hits = check_blocks::<false>(CASES / 4, 0x5EED_B10D);
    assert!(hits > CASES / 16, "{hits} blocks hit");
}

/// The `q = 0` lanes (origin on the surface, direction tangent) take the exact path and agree.
#[test]
fn tangent_lanes_agree() {
    let s = Sphere {
        center: DVec3::ZERO,
        radius: 1.0,
    };
    let ray = Ray::new(DVec3::X, DVec3::Y);
    let mut block = SphereBlock::default();
    block.set(0, &s, 0, 0xf);
    let lanes_ray = RayLanes::new(&ray);
    for (tmin, tmax) in [(-1.0, 1.0), (0.0, 1.0), (-1.0, 0.0)] {
        let want = s.probe(&ray, tmin, tmax);
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: checked just above.
            let r = unsafe { roots_avx2(&block, &lanes_ray, 1, tmin, tmax) };
            assert_eq!((r.hit, r.exact), (0, 1), "the lane needs the exact probe");
            let (t, l) = closest_in_block::<true>(&block, &ray, &lanes_ray, 1, tmin, tmax);
            assert_eq!(bits(l.map(|_| t)), bits(want));
        }
        let (t, l) = closest_in_block::<false>(&block, &ray, &lanes_ray, 1, tmin, tmax);
        assert_eq!(bits(l.map(|_| t)), bits(want));
    }
    assert_eq!(s.probe(&ray, -1.0, 1.0), Some(0.0));
}

/// A scene of spheres of every kind the blocks take or leave to the item-by-item path (hidden
/// from some ray kinds, scaled, in CSG, clipped, among boxes): every query answers as it does
/// without the blocks.
#[test]
fn scene_queries_match_the_item_by_item_path() {
    let src = r#"
        #declare R = seed(3);
        #for (I, 0, 599)
          #declare P = <rand(R) - 0.5, rand(R) - 0.5, rand(R) - 0.5> * 20;
          #declare K = mod(I, 13);
          #if (K = 0)
            sphere { P, 0.2 + rand(R) pigment { rgb 1 } no_shadow }
          #elseif (K = 1)
            sphere { P, 0.2 + rand(R) pigment { rgb 1 } no_image }
          #elseif (K = 2)
            sphere { P, 0.2 + rand(R) pigment { rgb 1 } no_reflection }
          #elseif (K = 3)
            sphere { 0, 0.5 scale <1, 2, 0.5> translate P pigment { rgb 1 } }
          #elseif (K = 4)
            box { P - 0.4, P + 0.4 pigment { rgb 1 } }
          #elseif (K = 5)
            union { sphere { P, 0.5 } sphere { P + 0.4, 0.5 } pigment { rgb 1 } }
          #elseif (K = 6)
            sphere { P, 0.6 clipped_by { plane { y, P.y } } pigment { rgb 1 } }
          #elseif (K = 7)
            sphere { P, 1e-3 pigment { rgb 1 } }
          #else
            sphere { P, 0.1 + rand(R) * 0.5 pigment { rgb 1 } }
          #end
        #end
        // Coincident spheres: ties go to the first in slot order either way.
        #for (I, 0, 9)
          sphere { <I, 11, 0>, 0.5 pigment { rgb 1 } }
          sphere { <I, 11, 0>, 0.5 pigment { rgb 1 } }
        #end
        plane { y, -12 pigment { rgb 1 } }
    "#;
    let scene = crate::render::tests::from_text(src, &LowerOptions::default());
    let geo = &scene.geometry;
    assert!(
        !geo.sphere_leaves.is_empty(),
        "the scene has leaves of plain spheres"
    );
    let mut plain = geo.clone();
    plain.sphere_leaves = SphereLeaves::default();
    let mut g = Gen(0xA11_5FE4E);
    let (mut hits, mut shadowed) = (0, 0);
    let kinds = [
        RayKind::Primary,
        RayKind::Reflection,
        RayKind::Any,
        RayKind::Shadow,
    ];
    for i in 0..20_000 {
        let origin = g.unit() * g.scale(-1.0, 1.6) * 10.0;
        let dir = match g.below(3) {
            0 => (g.unit() * 9.0 - origin).normalize(),
            1 => g.unit(),
            _ => g.unit() * g.scale(-3.0, 3.0),
        };
        let ray = Ray::new(origin, dir);
        let kind = kinds[g.below(4) as usize];
        let tmin = [1e-9, 0.0, 1e-4][g.below(3) as usize];
        let tmax = [f64::INFINITY, 5.0, 1e12][g.below(3) as usize];
        let (want, want_any) = assert_same_answers(geo, &plain, &ray, (tmin, tmax), kind, i);
        hits += want.is_some() as usize;
        shadowed += want_any as usize;
    }
    assert!(
        hits > 5_000 && shadowed > 5_000,
        "{hits} hits, {shadowed} shadowed"
    );
}
