//! Figure group 2 (acne and light leaks across scales) and the rendered scenes of groups 1, 3 and 5:
//! each scene is SDL text, rendered by whitted and, when installed, by POV-Ray, and judged the same
//! way for both.
//!
//! The scale scene has a red light at the camera and a cyan light above a thin roof. The red light
//! shines along the camera rays, so nothing can shadow it: a visible point lit by it at a slant
//! but black in red is shadowed by its own surface (acne). Against the same renderer's image at
//! scale 1, a pixel darker by more than [`WRONG`] in some channel is "wrongly shadowed", a pixel
//! brighter by as much is "wrongly lit" (light leaking, e.g. under the roof).

use glam::DVec3;

use super::render::Linear;
use crate::render::Scene;
use crate::render::csg::RayKind;
use crate::render::integrator::trace::BOUND_HUGE;

/// A channel differing from the reference by more than this (linear) counts as wrong.
pub const WRONG: f32 = 0.05;

/// The scale scene at scale `s` (every coordinate times `s`).
pub fn scale_scene(s: f64) -> String {
    format!(
        r#"#version 3.7;
global_settings {{ assumed_gamma 1 ambient_light 0 max_trace_level 5 }}
#declare S = {s:e};
#declare F = finish {{ ambient 0 diffuse 0.8 }}
#declare W = pigment {{ rgb 1 }}
camera {{ location <0, 3, -7>*S look_at <0, 0.8, 0>*S angle 55 }}
light_source {{ <0, 3, -7>*S color rgb <1, 0, 0> }}
light_source {{ <3, 8, -2>*S color rgb <0, 1, 1> }}
box {{ <-6, -1, -6>*S, <6, 0, 6>*S pigment {{ W }} finish {{ F }} }}
sphere {{ <-1.6, 1, 0>*S, S pigment {{ W }} finish {{ F }} }}
sphere {{ <0.3, 0.6, -1.6>*S, 0.6*S pigment {{ W }} finish {{ ambient 0 diffuse 0.3 reflection 0.6 }} }}
cylinder {{ <1.7, 0, 0>*S, <1.7, 1.5, 0>*S, 0.5*S pigment {{ W }} finish {{ F }} }}
cone {{ <-0.4, 0, 1.6>*S, 0.6*S, <-0.4, 1.3, 1.6>*S, 0.1*S pigment {{ W }} finish {{ F }} }}
torus {{ 0.6*S, 0.2*S translate <2.2, 0.2, -1.9>*S pigment {{ W }} finish {{ F }} }}
triangle {{ <-3.4, 0, -2.2>*S, <-2.2, 1.6, -1.4>*S, <-3.6, 1.3, 0>*S pigment {{ W }} finish {{ F }} }}
box {{ <-0.8, 1.9, 0.8>*S, <3.2, 1.905, 3.6>*S pigment {{ W }} finish {{ F }} }}
"#
    )
}

/// The exponents `k` of the scales `10^k`.
pub const SCALE_EXPONENTS: [i32; 11] = [-4, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6];

/// One scale's figures for one renderer.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaleRow {
    pub exponent: i32,
    /// FLIP mean against the same renderer's image at scale 1.
    pub flip: f64,
    /// Pixels darker than at scale 1 (some channel by more than [`WRONG`]).
    pub wrongly_shadowed: usize,
    /// Pixels brighter than at scale 1.
    pub wrongly_lit: usize,
    /// Pixels black in red although the red (camera) light reaches them at a slant: self-shadowing.
    pub acne: usize,
    pub nan: usize,
}

/// Pixels darker and brighter than the reference.
pub fn wrong_pixels(reference: &Linear, test: &Linear) -> (usize, usize) {
    let mut dark = 0;
    let mut bright = 0;
    for (r, t) in reference.pixels.iter().zip(&test.pixels) {
        if (0..3).any(|c| t[c] < r[c] - WRONG) {
            dark += 1;
        }
        if (0..3).any(|c| t[c] > r[c] + WRONG) {
            bright += 1;
        }
    }
    (dark, bright)
}

/// The cosine between each pixel's primary-hit normal and the direction back to the camera (0 for
/// background), from the renderer's own camera and geometry. The red light sits at the camera, so
/// this is also the cosine of the red light there.
pub fn eye_cosines(scene: &Scene, width: u32, height: u32) -> Vec<f64> {
    let mut out = Vec::with_capacity(width as usize * height as usize);
    for y in 0..height {
        for x in 0..width {
            let ray = scene
                .camera
                .ray(x as f64 + 0.5, y as f64 + 0.5, width, height);
            let c = scene
                .geometry
                .closest(&ray, 0.0, BOUND_HUGE, RayKind::Primary)
                .and_then(|h| h.shape.normal.try_normalize())
                .map_or(0.0, |n| n.dot(-ray.dir).abs());
            out.push(c);
        }
    }
    out
}

/// Pixels whose surface faces the camera light by more than a grazing angle but that have no red.
pub fn acne_pixels(image: &Linear, cosines: &[f64]) -> usize {
    image
        .pixels
        .iter()
        .zip(cosines)
        .filter(|(p, c)| **c > 0.1 && p[0] <= 1e-4)
        .count()
}

/// Scale rows for a list of images (index `k` of [`SCALE_EXPONENTS`]); `cosines[k]` from
/// [`eye_cosines`] of that scale's scene.
pub fn scale_rows(images: &[Linear], cosines: &[Vec<f64>]) -> Vec<ScaleRow> {
    let zero = SCALE_EXPONENTS
        .iter()
        .position(|&k| k == 0)
        .expect("scale 1 is among the exponents");
    let reference = &images[zero];
    images
        .iter()
        .zip(SCALE_EXPONENTS)
        .zip(cosines)
        .map(|((img, k), cos)| {
            let (dark, bright) = wrong_pixels(reference, img);
            ScaleRow {
                exponent: k,
                flip: super::render::flip_mean(reference, img).unwrap_or(f64::NAN),
                wrongly_shadowed: dark,
                wrongly_lit: bright,
                acne: acne_pixels(img, cos),
                nan: img.nan_count(),
            }
        })
        .collect()
}

/// A closed mesh2 (a latitude/longitude sphere of `rings × segs`) around a camera at its centre,
/// at scale `s` and moved by `offset`: black mesh, white background, so every non-black pixel is a
/// ray that escaped. The image's centre row and column run exactly along the equator and a meridian
/// (odd image sizes), where a non-watertight test leaks.
pub fn leak_scene(rings: u32, segs: u32, s: f64, offset: f64) -> String {
    use std::fmt::Write;
    let mesh = super::meshes::uv_sphere(rings, segs);
    let o = DVec3::splat(offset);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "#version 3.7;\nglobal_settings {{ assumed_gamma 1 }}\nbackground {{ rgb 1 }}"
    );
    let _ = writeln!(
        t,
        "camera {{ location <{0:e}, {0:e}, {0:e}> look_at <{0:e}, {1:e}, {2:e}> angle 100 }}",
        offset,
        offset + 0.6 * s,
        offset + s
    );
    let _ = writeln!(t, "mesh2 {{\n vertex_vectors {{ {}", mesh.vertices.len());
    for v in &mesh.vertices {
        let p = *v * s + o;
        let _ = writeln!(t, "  <{:e}, {:e}, {:e}>", p.x, p.y, p.z);
    }
    let _ = writeln!(t, " }}\n face_indices {{ {}", mesh.triangles.len());
    for f in &mesh.triangles {
        let _ = writeln!(t, "  <{}, {}, {}>", f[0], f[1], f[2]);
    }
    let _ = writeln!(
        t,
        " }}\n pigment {{ rgb 0 }} finish {{ ambient 0 diffuse 0 }}\n}}"
    );
    t
}

/// Pixels of a leak-scene image that are not black.
pub fn leak_pixels(image: &Linear) -> usize {
    image
        .pixels
        .iter()
        .filter(|p| p.iter().any(|&c| c > 0.01))
        .count()
}

/// A small scene on a ground of a sphere of radius 1e6 (`huge = true`) or on the plane it touches.
/// Light at the camera, so every lit pixel must be lit; the plane version is the reference.
pub fn ground_scene(huge: bool) -> String {
    let ground = if huge {
        "sphere { <0, -1e6, 0>, 1e6"
    } else {
        "plane { y, 0"
    };
    format!(
        r#"#version 3.7;
global_settings {{ assumed_gamma 1 ambient_light 0 }}
camera {{ location <0, 2, -6> look_at <0, 0.5, 0> angle 60 }}
light_source {{ <0, 2, -6> color rgb <1, 0, 0> }}
light_source {{ <4, 9, -3> color rgb <0, 1, 1> }}
{ground} pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0.8 }} }}
sphere {{ <0, 1, 0>, 1 pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0.8 }} }}
box {{ <1.5, 0, -1>, <2.5, 0.8, 0> pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0.8 }} }}
"#
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenes_evaluate() {
        for s in [1e-4, 1.0, 1e6] {
            super::super::render::scene_of(&scale_scene(s), 8, 6).expect("scale scene");
        }
        super::super::render::scene_of(&leak_scene(4, 8, 1.0, 0.0), 8, 6).expect("leak scene");
        super::super::render::scene_of(&ground_scene(true), 8, 6).expect("ground scene");
    }

    #[test]
    fn wrong_pixel_counts() {
        let a = Linear {
            width: 2,
            height: 1,
            pixels: vec![[0.5, 0.5, 0.5], [0.0, 0.0, 0.0]],
        };
        let b = Linear {
            width: 2,
            height: 1,
            pixels: vec![[0.5, 0.3, 0.5], [0.0, 0.2, 0.0]],
        };
        assert_eq!(wrong_pixels(&a, &b), (1, 1));
        assert_eq!(wrong_pixels(&a, &a), (0, 0));
    }
}
