//! Watertightness of the mesh query: rays from inside closed spheres never escape.

use glam::DVec3;
use std::collections::HashMap;
use whitted::accel::{Ray, RayPre, TriMesh};

/// An icosphere: the icosahedron subdivided `levels` times, vertices on the unit sphere.
/// 20·4^levels triangles sharing vertices (each edge midpoint made once).
fn icosphere(levels: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let p = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<DVec3> = [
        (-1.0, p, 0.0),
        (1.0, p, 0.0),
        (-1.0, -p, 0.0),
        (1.0, -p, 0.0),
        (0.0, -1.0, p),
        (0.0, 1.0, p),
        (0.0, -1.0, -p),
        (0.0, 1.0, -p),
        (p, 0.0, -1.0),
        (p, 0.0, 1.0),
        (-p, 0.0, -1.0),
        (-p, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut m = |a: u32, b: u32, v: &mut Vec<DVec3>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                v.push(((v[a as usize] + v[b as usize]) * 0.5).normalize());
                v.len() as u32 - 1
            })
        };
        let mut g = Vec::with_capacity(f.len() * 4);
        for &[a, b, c] in &f {
            let ab = m(a, b, &mut v);
            let bc = m(b, c, &mut v);
            let ca = m(c, a, &mut v);
            g.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = g;
    }
    (v, f)
}

/// A latitude/longitude sphere: `rings` bands of `segs` quads, fans at the poles. Long thin
/// triangles and poles of high valence are what trip non-watertight tests.
fn uv_sphere(rings: u32, segs: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut v = vec![DVec3::Y, -DVec3::Y];
    for i in 1..rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segs {
            let ph = std::f64::consts::TAU * j as f64 / segs as f64;
            v.push(DVec3::new(
                th.sin() * ph.cos(),
                th.cos(),
                th.sin() * ph.sin(),
            ));
        }
    }
    let at = |i: u32, j: u32| 2 + (i - 1) * segs + j % segs;
    let mut f = Vec::new();
    for j in 0..segs {
        f.push([0, at(1, j + 1), at(1, j)]);
        f.push([1, at(rings - 1, j), at(rings - 1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segs {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
            f.push([a, b, c]);
            f.push([b, d, c]);
        }
    }
    (v, f)
}

/// Directions spread over the sphere by a fixed-seed xorshift (no test-order dependence).
fn random_dirs(n: usize, seed: u64) -> Vec<DVec3> {
    let mut s = seed;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let z = 2.0 * next() - 1.0;
            let ph = std::f64::consts::TAU * next();
            let r = (1.0 - z * z).sqrt();
            DVec3::new(r * ph.cos(), r * ph.sin(), z)
        })
        .collect()
}

/// Shoots rays from the centre through every vertex, every edge midpoint and `random` directions
/// at the sphere scaled by `scale` and moved to `centre`; asserts every ray hits, at a distance
/// between the inscribed radius `inner` and 1 (in units of the scale).
fn assert_watertight(unit: &(Vec<DVec3>, Vec<[u32; 3]>), inner: f64, random: usize) {
    let (uv, faces) = unit;
    for &(scale, centre) in &[
        (1e-4, DVec3::ZERO),
        (1e-2, DVec3::ZERO),
        (1.0, DVec3::ZERO),
        (1e2, DVec3::ZERO),
        (1e4, DVec3::ZERO),
        (1e-4, DVec3::new(1e5, -1e5, 1e5)),
        (1.0, DVec3::new(1e5, 1e5, -1e5)),
        (1e4, DVec3::new(-1e5, 1e5, 1e5)),
    ] {
        let verts: Vec<DVec3> = uv.iter().map(|&p| centre + p * scale).collect();
        let mesh = TriMesh::new(verts.clone(), faces).expect("valid indices");
        let mut dirs: Vec<DVec3> = verts.iter().map(|&p| p - centre).collect();
        for &[a, b, c] in faces {
            for (i, j) in [(a, b), (b, c), (c, a)] {
                if i < j {
                    dirs.push((verts[i as usize] + verts[j as usize]) * 0.5 - centre);
                }
            }
        }
        dirs.extend(
            random_dirs(random, 0x9e37_79b9_7f4a_7c15)
                .iter()
                .map(|&d| d * scale),
        );
        let mut misses = 0;
        for &d in &dirs {
            let pre = RayPre::new(&Ray::new(centre, d));
            match mesh.closest(&pre, 0.0, f64::INFINITY) {
                None => misses += 1,
                Some(h) => {
                    // Vertices far from the origin carry the rounding of their absolute coordinates.
                    let slack = 1e-9 + 8.0 * f64::EPSILON * centre.abs().max_element() / scale;
                    let r = (d * h.t).length() / scale;
                    assert!(
                        (inner - slack..=1.0 + slack).contains(&r),
                        "scale {scale} centre {centre}: hit at radius {r}"
                    );
                    assert!(mesh.any(&pre, 0.0, f64::INFINITY));
                }
            }
        }
        assert_eq!(
            misses,
            0,
            "scale {scale} centre {centre}: {misses} of {} rays escaped",
            dirs.len()
        );
    }
}

#[test]
fn icosphere_20k_is_watertight() {
    let s = icosphere(5);
    assert_eq!(s.1.len(), 20480);
    assert_watertight(&s, 0.998, 100_000);
}

#[test]
fn uv_sphere_10k_is_watertight() {
    let s = uv_sphere(50, 100);
    assert_eq!(s.1.len(), 9800);
    assert_watertight(&s, 0.99, 100_000);
}

#[test]
fn uv_sphere_100k_is_watertight() {
    let s = uv_sphere(158, 316);
    assert!(s.1.len() > 99_000);
    assert_watertight(&s, 0.999, 100_000);
}
