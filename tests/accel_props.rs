//! Property tests of the BVH and mesh queries against brute force over all primitives.

use glam::{DAffine3, DQuat, DVec3};
use proptest::prelude::*;
use whitted::accel::{Aabb, Bvh, Instance, Ray, RayPre, TriMesh, intersect_triangle};

fn vec3(r: f64) -> impl Strategy<Value = DVec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Triangle soups: small triangles scattered in a box (so BVHs get real structure), with shared
/// vertex indices, and a sprinkling of exactly degenerate ones.
fn soup() -> impl Strategy<Value = (Vec<DVec3>, Vec<[u32; 3]>)> {
    prop::collection::vec((vec3(10.0), vec3(2.0), vec3(2.0), any::<bool>()), 1..120).prop_map(
        |tris| {
            let mut v = Vec::new();
            let mut f = Vec::new();
            for (c, a, b, degenerate) in tris {
                let i = v.len() as u32;
                v.push(c);
                v.push(c + a);
                v.push(if degenerate { c + a * 0.5 } else { c + b });
                f.push([i, i + 1, i + 2]);
            }
            (v, f)
        },
    )
}

fn ray() -> impl Strategy<Value = Ray> {
    (vec3(15.0), vec3(1.0))
        .prop_filter("non-zero direction", |(_, d)| d.length() > 1e-3)
        .prop_map(|(o, d)| Ray::new(o, d))
}

/// The closest hit by testing every triangle: (t, triangle).
fn brute(v: &[DVec3], f: &[[u32; 3]], pre: &RayPre, t_min: f64) -> Option<(f64, u32)> {
    let mut best: Option<(f64, u32)> = None;
    for (i, t) in f.iter().enumerate() {
        let [a, b, c] = t.map(|k| v[k as usize]);
        if let Some(h) = intersect_triangle(pre, a, b, c, t_min, f64::INFINITY)
            && best.is_none_or(|(bt, _)| h.t < bt)
        {
            best = Some((h.t, i as u32));
        }
    }
    best
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn mesh_closest_matches_brute_force((v, f) in soup(), rays in prop::collection::vec(ray(), 16)) {
        let mesh = TriMesh::new(v.clone(), &f).unwrap();
        for r in &rays {
            let pre = RayPre::new(r);
            let want = brute(&v, &f, &pre, 0.0);
            let got = mesh.closest(&pre, 0.0, f64::INFINITY);
            prop_assert_eq!(want.map(|w| w.0), got.map(|g| g.t), "ray {:?}", r);
            // The SIMD leaf test (where the CPU has it) and the one-at-a-time loop agree exactly.
            prop_assert_eq!(got, mesh.closest_portable(&pre, 0.0, f64::INFINITY), "ray {:?}", r);
            prop_assert_eq!(want.is_some(), mesh.any(&pre, 0.0, f64::INFINITY));
            prop_assert_eq!(want.is_some(), mesh.any_portable(&pre, 0.0, f64::INFINITY));
            if let Some(g) = got {
                // The reported triangle really has this hit (ties between triangles may differ).
                let [a, b, c] = f[g.triangle as usize].map(|k| v[k as usize]);
                let h = intersect_triangle(&pre, a, b, c, 0.0, f64::INFINITY).unwrap();
                prop_assert_eq!(h.t, g.t);
                prop_assert_eq!((h.u, h.v), (g.u, g.v));
                prop_assert_eq!(g.normal, (b - a).cross(c - a));
                // Shadow rays stopping at the closest hit find nothing in front of it.
                prop_assert!(!mesh.any(&pre, 0.0, g.t));
            }
        }
    }

    #[test]
    fn hits_lie_on_the_triangle((v, f) in soup(), rays in prop::collection::vec(ray(), 16)) {
        for r in &rays {
            let pre = RayPre::new(r);
            for t in &f {
                let [a, b, c] = t.map(|k| v[k as usize]);
                let Some(h) = intersect_triangle(&pre, a, b, c, 0.0, f64::INFINITY) else { continue };
                prop_assert!(h.u >= 0.0 && h.v >= 0.0, "{:?}", h);
                prop_assert!(h.u <= 1.0 + 1e-12 && h.v <= 1.0 + 1e-12 && h.u + h.v <= 1.0 + 1e-12, "{:?}", h);
                let p = r.at(h.t);
                let q = a * (1.0 - h.u - h.v) + b * h.u + c * h.v;
                let n = (b - a).cross(c - a).normalize();
                let scale = r.origin.abs().max_element() + p.abs().max_element()
                    + a.abs().max(b.abs()).max(c.abs()).max_element();
                // On the plane to within a few hundred roundings of the magnitudes involved.
                prop_assert!(n.dot(p - a).abs() <= 1e-13 * scale, "off plane by {}", n.dot(p - a));
                // And the barycentric point is the ray point, up to the conditioning of grazing rays.
                let cos = n.dot(r.dir.normalize()).abs();
                prop_assert!((p - q).length() * cos <= 1e-12 * scale, "{} vs {}", p, q);
            }
        }
    }

    #[test]
    fn bvh_closest_and_any_match_brute_force((v, f) in soup(), rays in prop::collection::vec(ray(), 16), leaf in 1usize..9) {
        let bounds: Vec<Aabb> = f.iter().map(|t| Aabb::from_points(t.map(|k| v[k as usize]))).collect();
        let bvh = Bvh::build_with_leaf(&bounds, leaf);
        prop_assert_eq!(bvh.len(), f.len());
        for r in &rays {
            let pre = RayPre::new(r);
            let tri = |i: u32, t_max: f64| {
                let [a, b, c] = f[i as usize].map(|k| v[k as usize]);
                intersect_triangle(&pre, a, b, c, 0.0, t_max).map(|h| h.t)
            };
            let want = brute(&v, &f, &pre, 0.0).map(|w| w.0);
            prop_assert_eq!(want, bvh.closest(r, 0.0, f64::INFINITY, tri).map(|h| h.1));
            prop_assert_eq!(want, bvh.closest_scalar(r, 0.0, f64::INFINITY, tri).map(|h| h.1));
            prop_assert_eq!(want, bvh.closest_exact(r, 0.0, f64::INFINITY, tri).map(|h| h.1));
            prop_assert_eq!(want.is_some(), bvh.any(r, 0.0, f64::INFINITY, |i, t| tri(i, t).is_some()));
            // A t_max at the hit excludes it; a t_min past it finds only farther ones.
            if let Some(t) = want {
                prop_assert_eq!(None, bvh.closest(r, 0.0, t, tri).filter(|h| h.1 >= t));
                let farther = bvh.closest(r, t, f64::INFINITY, |i, t_max| {
                    let [a, b, c] = f[i as usize].map(|k| v[k as usize]);
                    intersect_triangle(&pre, a, b, c, t, t_max).map(|h| h.t)
                });
                prop_assert!(farther.is_none_or(|h| h.1 > t));
                prop_assert_eq!(farther.map(|h| h.1), brute(&v, &f, &pre, t).map(|w| w.0));
            }
        }
    }

    #[test]
    fn instances_match_transformed_meshes((v, f) in soup(), rays in prop::collection::vec(ray(), 8),
        placements in prop::collection::vec((vec3(20.0), vec3(1.0), 0.2f64..3.0), 1..6)) {
        let mesh = TriMesh::new(v.clone(), &f).unwrap();
        let obj_box = mesh.bounds().unwrap();
        let instances: Vec<Instance> = placements.iter().map(|&(t, axis, s)| {
            let rot = if axis.length() > 1e-3 { DQuat::from_axis_angle(axis.normalize(), axis.length() * 3.0) } else { DQuat::IDENTITY };
            Instance::new(DAffine3::from_scale_rotation_translation(DVec3::new(s, s * 0.5, s * 2.0), rot, t)).unwrap()
        }).collect();
        let world_boxes: Vec<Aabb> = instances.iter().map(|i| i.world_bounds(&obj_box)).collect();
        let top = Bvh::build(&world_boxes);
        for r in &rays {
            let got = top.closest(r, 0.0, f64::INFINITY, |i, t_max| {
                let local = instances[i as usize].ray_to_object(r);
                mesh.closest(&RayPre::new(&local), 0.0, t_max).map(|h| h.t)
            });
            // Brute force in world space over every instance's transformed triangles.
            let mut want: Option<f64> = None;
            for inst in &instances {
                let wv: Vec<DVec3> = v.iter().map(|&p| inst.world_from_object.transform_point3(p)).collect();
                if let Some((t, _)) = brute(&wv, &f, &RayPre::new(r), 0.0) {
                    want = Some(want.map_or(t, |w: f64| w.min(t)));
                }
            }
            match (want, got) {
                (None, None) => {}
                (Some(w), Some((_, g))) => prop_assert!((w - g).abs() <= 1e-9 * w.max(1.0), "{} vs {}", w, g),
                // Edge-grazing rays may hit in one space and not the other.
                (w, g) => {
                    let t = w.or(g.map(|g| g.1)).unwrap();
                    let p = r.at(t);
                    let near_edge = instances.iter().any(|inst| {
                        let q = inst.object_from_world.transform_point3(p);
                        f.iter().any(|tri| {
                            let [a, b, c] = tri.map(|k| v[k as usize]);
                            [(a, b), (b, c), (c, a)].iter().any(|&(x, y)| {
                                let e = y - x;
                                let s = ((q - x).dot(e) / e.length_squared()).clamp(0.0, 1.0);
                                (x + e * s - q).length() < 1e-7
                            })
                        })
                    });
                    prop_assert!(near_edge, "instance hit {:?} vs world {:?}", g, w);
                }
            }
        }
    }
}

/// Rays the f32 slab test must not get wrong: direction components of ±0 or of extreme size
/// (inverse ±∞, beyond f32, subnormal in f32), origins far away, and rays along an axis through
/// a vertex (lying in the planes of the triangles' boxes).
fn extreme_ray(v: Vec<DVec3>) -> impl Strategy<Value = Ray> {
    let comp = prop_oneof![
        4 => -1.0..1.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => prop_oneof![Just(1e-35), Just(-1e-35), Just(1e-300), Just(3e38), Just(-1e35)],
    ];
    let n = v.len();
    (
        vec3(15.0),
        comp.clone(),
        comp.clone(),
        comp,
        0..n,
        0..5usize,
        any::<bool>(),
    )
        .prop_map(move |(o, x, y, z, k, kind, flip)| {
            let mut d = DVec3::new(x, y, z);
            if d == DVec3::ZERO {
                d = DVec3::X;
            }
            match kind {
                // Along an axis through vertex k, from outside the soup.
                0..=2 => {
                    let axis = DVec3::AXES[kind];
                    let s = if flip { 1.0 } else { -1.0 };
                    Ray::new(v[k] - axis * (30.0 * s), axis * s)
                }
                3 => Ray::new(o * 1e31, d),
                _ => Ray::new(o, d),
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn extreme_rays_match_brute_force(
        ((v, f), rays) in soup().prop_flat_map(|(v, f)| {
            let rays = prop::collection::vec(extreme_ray(v.clone()), 16);
            (Just((v, f)), rays)
        }),
        leaf in 1usize..9,
    ) {
        let mesh = TriMesh::new(v.clone(), &f).unwrap();
        let bounds: Vec<Aabb> = f.iter().map(|t| Aabb::from_points(t.map(|k| v[k as usize]))).collect();
        let bvh = Bvh::build_with_leaf(&bounds, leaf);
        for r in &rays {
            let pre = RayPre::new(r);
            let want = brute(&v, &f, &pre, 0.0).map(|w| w.0);
            prop_assert_eq!(want, mesh.closest(&pre, 0.0, f64::INFINITY).map(|g| g.t), "ray {:?}", r);
            prop_assert_eq!(want.is_some(), mesh.any(&pre, 0.0, f64::INFINITY), "ray {:?}", r);
            let tri = |i: u32, t_max: f64| {
                let [a, b, c] = f[i as usize].map(|k| v[k as usize]);
                intersect_triangle(&pre, a, b, c, 0.0, t_max).map(|h| h.t)
            };
            prop_assert_eq!(want, bvh.closest(r, 0.0, f64::INFINITY, tri).map(|h| h.1), "ray {:?}", r);
            prop_assert_eq!(want, bvh.closest_scalar(r, 0.0, f64::INFINITY, tri).map(|h| h.1), "ray {:?}", r);
            prop_assert_eq!(want, bvh.closest_exact(r, 0.0, f64::INFINITY, tri).map(|h| h.1), "ray {:?}", r);
        }
    }
}

#[test]
fn empty_and_single_primitive_bvhs() {
    let empty = Bvh::build(&[]);
    assert!(empty.is_empty());
    let r = Ray::new(DVec3::ZERO, DVec3::X);
    assert_eq!(
        empty.closest(&r, 0.0, f64::INFINITY, |_, _| Some(1.0)),
        None
    );
    assert!(!empty.any(&r, 0.0, f64::INFINITY, |_, _| true));
    let one = Bvh::build(&[Aabb::new(
        DVec3::new(1.0, -1.0, -1.0),
        DVec3::new(2.0, 1.0, 1.0),
    )]);
    assert_eq!(
        one.closest(&r, 0.0, f64::INFINITY, |p, _| Some(1.5 + p as f64)),
        Some((0, 1.5))
    );
    // The box is behind t_max = 0.5: never called.
    assert_eq!(one.closest(&r, 0.0, 0.5, |_, _| panic!("culled")), None);
}

#[test]
fn axis_parallel_rays_in_box_faces_hit() {
    // Rays lying exactly in a box's face planes, with zero direction components (inverse ±∞,
    // NaN slab distances) must still count the closed box as hit.
    let b = Aabb::new(DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 1.0));
    let bvh = Bvh::build(&[b, Aabb::new(DVec3::splat(5.0), DVec3::splat(6.0))]);
    for (o, d) in [
        (DVec3::new(-1.0, 0.0, 0.5), DVec3::X),
        (DVec3::new(-1.0, 1.0, 1.0), DVec3::X),
        (DVec3::new(0.0, -1.0, 0.0), DVec3::Y),
        (DVec3::new(1.0, 1.0, 2.0), -DVec3::Z),
        (DVec3::new(0.5, 0.5, 0.5), DVec3::new(-0.0, 0.0, 1.0)),
    ] {
        let r = Ray::new(o, d);
        assert_eq!(
            bvh.closest(&r, 0.0, f64::INFINITY, |p, _| (p == 0).then_some(1.0)),
            Some((0, 1.0)),
            "{o} {d}"
        );
        assert_eq!(
            bvh.closest_scalar(&r, 0.0, f64::INFINITY, |p, _| (p == 0).then_some(1.0)),
            Some((0, 1.0)),
            "{o} {d}"
        );
    }
}

#[test]
fn out_of_range_index_is_an_error() {
    let e = TriMesh::new(vec![DVec3::ZERO; 3], &[[0, 1, 2], [0, 1, 3]]).unwrap_err();
    assert_eq!((e.triangle, e.index, e.vertices), (1, 3, 3));
}

#[test]
fn small_objects_far_from_the_origin_keep_tight_boxes() {
    // 10k boxes of size 1e-6 on a line near 1e5: a ray through one of them must test only a few
    // primitives (f32 boxes in world coordinates would all be 0.008 wide and overlap).
    let base = DVec3::new(1e5, -1e5, 1e5);
    let bounds: Vec<Aabb> = (0..10_000)
        .map(|i| {
            let c = base + DVec3::X * (i as f64 * 2e-6);
            Aabb::new(c - DVec3::splat(5e-7), c + DVec3::splat(5e-7))
        })
        .collect();
    let bvh = Bvh::build(&bounds);
    let target = base + DVec3::X * (5000.0 * 2e-6);
    let r = Ray::new(target - DVec3::Y, DVec3::Y);
    let mut calls = 0;
    let hit = bvh.closest(&r, 0.0, f64::INFINITY, |p, _| {
        calls += 1;
        (p == 5000).then_some(1.0)
    });
    assert_eq!(hit, Some((5000, 1.0)));
    assert!(calls <= 16, "{calls} primitives tested");
}

/// A flat grid of `n`×`n` unit squares split into triangles (shared vertices and edges) in the
/// plane z = 0, with dyadic corners: rays aimed at its vertices and edges hit several triangles
/// at exactly the same distance, so these are the rays where the order of leaf visits decides
/// which triangle a closest hit reports.
fn grid(n: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut v = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            v.push(DVec3::new(
                f64::from(i) - f64::from(n) / 2.0,
                f64::from(j) - f64::from(n) / 2.0,
                0.0,
            ));
        }
    }
    let mut f = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            let (b, c, d) = (a + 1, a + n + 1, a + n + 2);
            f.push([a, b, d]);
            f.push([a, d, c]);
        }
    }
    (v, f)
}

/// Rays for the batch test: a fan from one eye (coherent, as a tile of camera rays, in
/// several octants), rays aimed at grid points on the plane z = 0 in steps of a quarter
/// (vertices, edge midpoints, square centres: ties), and the extreme rays the fused slab
/// test does not take.
fn batch_rays(v: Vec<DVec3>) -> impl Strategy<Value = Vec<Ray>> {
    let fan = (vec3(15.0), -1.0..1.0f64, -1.0..1.0f64, 1usize..40).prop_map(|(eye, u0, v0, k)| {
        (0..k)
            .map(|i| {
                let s = i as f64 / 40.0;
                Ray::new(eye, DVec3::new(u0 + s, v0 - s, 1.0) - eye * 0.05)
            })
            .collect::<Vec<_>>()
    });
    let aimed = (vec3(15.0), -40i32..40, -40i32..40).prop_map(|(eye, i, j)| {
        let target = DVec3::new(f64::from(i) / 4.0, f64::from(j) / 4.0, 0.0);
        vec![Ray::new(eye, target - eye)]
    });
    let extreme = extreme_ray(v).prop_map(|r| vec![r]);
    prop::collection::vec(prop_oneof![2 => fan, 2 => aimed, 1 => extreme], 1..24)
        .prop_map(|groups| groups.into_iter().flatten().collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// [`TriMesh::closest_batch`] gives every ray exactly the hit [`TriMesh::closest`] gives it
    /// alone (distance, barycentrics, triangle, normal and corners bit for bit), whatever the
    /// mix of octants and of rays the fused test does not take, for batches shorter and longer
    /// than the internal chunks, on triangle soups and on a grid where rays tie between
    /// triangles.
    #[test]
    fn batch_closest_equals_single_ray_closest(
        ((v, f), rays) in prop_oneof![soup(), (2u32..24, any::<bool>()).prop_map(|(n, tilt)| {
            let (mut v, f) = grid(n);
            // The grid sits at z = 0 (where the aimed rays' targets are) or is tilted.
            if tilt {
                for p in &mut v {
                    p.z = p.x * 0.5;
                }
            }
            (v, f)
        })]
        .prop_flat_map(|(v, f)| (Just((v.clone(), f)), batch_rays(v))),
        repeat in 1usize..16,
        t_min in prop_oneof![Just(0.0), 0.0..5.0f64],
        t_max in prop_oneof![Just(f64::INFINITY), 1.0..40.0f64],
    ) {
        let mesh = TriMesh::new(v, &f).unwrap();
        // Repeated, the rays make batches of up to a few hundred.
        let rays: Vec<Ray> = std::iter::repeat_n(rays, repeat).flatten().collect();
        let pres: Vec<RayPre> = rays.iter().map(RayPre::new).collect();
        let mut out = vec![None; pres.len()];
        mesh.closest_batch(&pres, t_min, t_max, &mut out);
        for (pre, (r, got)) in pres.iter().zip(rays.iter().zip(&out)) {
            prop_assert_eq!(*got, mesh.closest(pre, t_min, t_max), "ray {:?}", r);
        }
    }

    /// [`TriMesh::closest_batch_within`] with a bound of its own per ray (the renderer's nearest
    /// hit so far, from the objects before the mesh) gives every ray the single-ray hit below
    /// that bound: bounds that are infinite, the same, below the ray's own closest hit, or
    /// exactly at it (which must exclude that hit, the test being strict).
    #[test]
    fn batch_closest_within_per_ray_bounds_equals_single_ray_closest(
        ((v, f), rays) in prop_oneof![soup(), (2u32..24).prop_map(grid)]
            .prop_flat_map(|(v, f)| (Just((v.clone(), f)), batch_rays(v))),
        repeat in 1usize..8,
        t_min in prop_oneof![Just(0.0), 0.0..5.0f64],
        scale in 0.2..1.5f64,
    ) {
        let mesh = TriMesh::new(v, &f).unwrap();
        let rays: Vec<Ray> = std::iter::repeat_n(rays, repeat).flatten().collect();
        let pres: Vec<RayPre> = rays.iter().map(RayPre::new).collect();
        let t_max: Vec<f64> = pres
            .iter()
            .enumerate()
            .map(|(i, pre)| {
                let own = mesh.closest(pre, t_min, f64::INFINITY).map_or(30.0, |h| h.t);
                match i % 4 {
                    0 => f64::INFINITY,
                    1 => own,
                    2 => own * scale,
                    _ => 20.0 * scale,
                }
            })
            .collect();
        let mut out = vec![None; pres.len()];
        mesh.closest_batch_within(&pres, t_min, &t_max, &mut out);
        for (i, (pre, got)) in pres.iter().zip(&out).enumerate() {
            prop_assert_eq!(*got, mesh.closest(pre, t_min, t_max[i]), "ray {:?}", rays[i]);
        }
    }
}
