//! The batched camera-ray query against the one-ray query, bit for bit.

use super::PrimaryBatch;
use crate::lower::LowerOptions;
use crate::render::PixelSampler;
use crate::render::csg::RayKind;
use crate::render::integrator::trace::{BOUND_HUGE, primary_tmin};
use crate::render::tests::{from_text, hit_key};

/// A `mesh2` declared as `name`: a bumpy latitude/longitude sphere of radius about `r` with
/// `2·rings·segs` triangles (`flat`: a `rings × segs` grid of unit squares in the plane z = 0,
/// whose shared edges and corners tie camera rays between triangles).
fn mesh2(name: &str, rings: u32, segs: u32, r: f64, flat: bool) -> String {
    let mut v = Vec::new();
    let cols = if flat { segs + 1 } else { segs };
    for i in 0..=rings {
        for j in 0..cols {
            if flat {
                let (x, y) = (j as f64 / segs as f64 - 0.5, i as f64 / rings as f64 - 0.5);
                v.push(format!("<{},{},0>", 2.0 * x, 2.0 * y));
                continue;
            }
            let th = std::f64::consts::PI * i as f64 / rings as f64;
            let ph = std::f64::consts::TAU * j as f64 / segs as f64;
            let rr = r * (1.0 + 0.05 * (5.0 * th).sin() * (7.0 * ph).sin());
            v.push(format!(
                "<{},{},{}>",
                rr * th.sin() * ph.cos(),
                rr * th.cos(),
                rr * th.sin() * ph.sin()
            ));
        }
    }
    let mut f = Vec::new();
    for i in 0..rings {
        for j in 0..segs {
            let a = i * cols + j;
            let b = if flat {
                a + 1
            } else {
                i * cols + (j + 1) % segs
            };
            f.push(format!("<{},{},{}>", a, b, a + cols));
            f.push(format!("<{},{},{}>", b, b + cols, a + cols));
        }
    }
    format!(
        "#declare {name} = mesh2 {{ vertex_vectors {{ {}, {} }} face_indices {{ {}, {} }} }}\n",
        v.len(),
        v.join(","),
        f.len(),
        f.join(",")
    )
}

const HEAD: &str = "#version 3.7;
global_settings { assumed_gamma 1.0 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
";

/// The bench's mesh scene; a sphere, a box and two placed copies of one mesh; a grid of ties,
/// a mesh hidden from camera rays, a clipped one (offered ray by ray) and a glass sphere
/// around the camera (the camera's interiors matter).
fn scenes() -> Vec<String> {
    let ball = mesh2("M", 24, 48, 1.0, false);
    let grid = mesh2("G", 8, 8, 0.0, true);
    let camera = "camera { location <0, 0.6, -3.2> look_at <0, 0, 0> angle 45 }\n";
    vec![
        format!(
            "{HEAD}{camera}{ball}object {{ M pigment {{ color rgb <0.9, 0.6, 0.3> }} finish {{ phong 0.5 }} }}
             plane {{ y, -1.1 pigment {{ color rgb 0.7 }} }}"
        ),
        format!(
            "{HEAD}{camera}{ball}sphere {{ <0.6, 0.2, -0.5>, 0.4 pigment {{ rgb 1 }} finish {{ reflection 0.3 }} }}
             object {{ M scale 0.5 rotate 30*y translate <-0.7, 0.1, 0> pigment {{ rgb x }} }}
             object {{ M pigment {{ rgb y }} }}
             box {{ -1.2, <1.2, -0.95, 1.2> pigment {{ rgb 0.5 }} }}
             plane {{ y, -1.1 pigment {{ checker rgb 1 rgb 0 }} }}"
        ),
        format!(
            "{HEAD}camera {{ location <0, 0, -3> look_at <0, 0, 0> angle 50 }}\n{grid}{ball}
             object {{ G pigment {{ rgb <1, 0.5, 0> }} }}
             object {{ M scale 0.4 translate <0.5, 0.3, -0.6> no_image pigment {{ rgb 1 }} }}
             object {{ M scale 0.3 translate <-0.5, -0.3, -0.5> clipped_by {{ plane {{ x, -0.45 }} }}
                       pigment {{ rgb z }} }}
             sphere {{ <0, 0, -3>, 10 hollow pigment {{ rgbt 1 }} interior {{ ior 1.3 }} }}"
        ),
    ]
}

/// Every camera ray's batched hit is `Geometry::closest`'s (primitive, `t`, normal and error
/// bound bit for bit), and every pixel of a batched tile is `PixelSampler::pixel`'s, for tiles
/// of several sizes (partial quads and rows of [`super::ROWS`]).
#[test]
fn batched_tiles_equal_single_rays() {
    for src in scenes() {
        let scene = from_text(&src, &LowerOptions::default());
        let (w, h) = (67, 45);
        let sampler = PixelSampler::new(&scene, w, h);
        let batch = PrimaryBatch::new(&sampler).expect("the scene is batched");
        let camera = &scene.camera;
        let rays: Vec<_> = (0..w * h)
            .map(|i| camera.ray((i % w) as f64 + 0.5, (i / w) as f64 + 0.5, w, h))
            .collect();
        let tmin = primary_tmin(camera.location);
        let (mut nearest, mut hits) = (Vec::new(), Vec::new());
        batch.closest(&scene.geometry, &rays, tmin, &mut nearest, &mut hits);
        let mut seen = 0;
        for (i, (ray, got)) in rays.iter().zip(&hits).enumerate() {
            let want = scene
                .geometry
                .closest(ray, tmin, BOUND_HUGE, RayKind::Primary);
            assert_eq!(hit_key(got), hit_key(&want), "ray {i}: {ray:?}\n{src}");
            seen += usize::from(want.is_some());
        }
        assert!(seen > rays.len() / 4, "too few hits: {seen}");
        for (x0, y0, tw, th) in [
            (0, 0, 32, 32),
            (32, 0, 32, 32),
            (64, 32, 3, 13),
            (5, 7, 17, 9),
        ] {
            let got = batch.tile(&sampler, x0, y0, tw, th);
            let want: Vec<[f32; 4]> = (y0..y0 + th)
                .flat_map(|y| (x0..x0 + tw).map(move |x| (x, y)))
                .map(|(x, y)| sampler.pixel(x, y))
                .collect();
            let bits = |p: &Vec<[f32; 4]>| -> Vec<[u32; 4]> {
                p.iter().map(|c| c.map(f32::to_bits)).collect()
            };
            assert_eq!(bits(&got), bits(&want), "tile {x0} {y0} {tw}x{th}\n{src}");
        }
    }
}

/// Scenes the batch does not take: no mesh, or a CSG group among the entries.
#[test]
fn scenes_without_plain_meshes_are_not_batched() {
    let camera = "camera { location <0, 0.6, -3.2> look_at <0, 0, 0> angle 45 }\n";
    let ball = mesh2("M", 6, 12, 1.0, false);
    for src in [
        format!("{HEAD}{camera}sphere {{ 0, 1 pigment {{ rgb 1 }} }}"),
        format!(
            "{HEAD}{camera}{ball}object {{ M pigment {{ rgb 1 }} }}
             difference {{ sphere {{ 0, 1 }} sphere {{ x, 0.5 }} pigment {{ rgb 1 }} }}"
        ),
    ] {
        let scene = from_text(&src, &LowerOptions::default());
        let sampler = PixelSampler::new(&scene, 16, 12);
        assert!(PrimaryBatch::new(&sampler).is_none(), "{src}");
    }
}
