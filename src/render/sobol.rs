//! A sampling mode beyond POV-Ray: Owen-scrambled Sobol samples (Burley 2020, the `sobol_burley`
//! crate) per pixel, with adaptive stopping at a target error.
//!
//! Sample `i` of a pixel takes one 4-D point of the pixel's scrambled Sobol sequence for the image
//! position (dimensions 0, 1) and the lens (dimensions 2, 3), so pixel and lens are stratified
//! jointly; area lights get a 2-D point from a second sequence with an independent seed (the
//! seed shuffles the sample order too, which decorrelates it from pixel and lens while it stays a
//! (0, 2) sequence). The tracer's explicit-point interface applies one point list to every area
//! light, so all area lights share that point. Seeds come from the pixel position alone, so images do not depend on threads.
//!
//! Adaptive stopping: after 16, 32, 64, … samples the pixel's error is estimated as the largest
//! channel difference between the mean of all samples and the mean of the first half, on
//! display-encoded values (gamma 2.2); once it is below the target the pixel is done. For
//! scrambled Sobol points the error of `n / 2` samples is about twice that of `n`, so this is a
//! direct, cheap estimate of the error of the result.

use glam::DVec2;

use super::PixelSampler;
use super::area_light::LightPoints;
use crate::color::Color;

/// Settings of the Sobol mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SobolOptions {
    /// Maximum samples per pixel (at most 65536).
    pub samples: u32,
    /// Target error per pixel on display-encoded values in [0, 1] (`None`: always `samples`).
    pub target_error: Option<f64>,
    /// Scramble seed: images with different seeds have independent errors (a reference image for
    /// measuring error must not share the seed of the image measured).
    pub seed: u32,
}

/// Samples before the first stopping test.
const MIN_ADAPTIVE: u32 = 16;
/// Largest sample index the Sobol generator supports.
const MAX_SAMPLES: u32 = 1 << 16;

/// Per-pixel scramble seed.
pub(crate) fn pixel_seed(px: u32, py: u32) -> u32 {
    let mut h = u64::from(px).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ u64::from(py).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
    h ^= h >> 31;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 29;
    (h >> 32) as u32
}

/// The seed of area light `k`'s 2-D sequence in a pixel.
pub(crate) fn light_seed(seed: u32, k: usize) -> u32 {
    pixel_seed(seed, 0x5157_0000 + k as u32)
}

/// 2-D light sample `i` for area light `k` of the pixel with `seed`, in [0, 1)².
pub fn light_point(i: u32, seed: u32, k: usize) -> DVec2 {
    let s = light_seed(seed, k);
    DVec2::new(
        f64::from(sobol_burley::sample(i, 0, s)),
        f64::from(sobol_burley::sample(i, 1, s)),
    )
}

/// Uniform point on the unit disc from `u` ∈ [0, 1)² (Shirley–Chiu concentric map, which keeps
/// the stratification of `u`).
pub fn concentric_disc(u: DVec2) -> DVec2 {
    let o = u * 2.0 - DVec2::ONE;
    if o == DVec2::ZERO {
        return DVec2::ZERO;
    }
    let q = std::f64::consts::FRAC_PI_4;
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, q * (o.y / o.x))
    } else {
        (o.y, 2.0 * q - q * (o.x / o.y))
    };
    DVec2::new(r * theta.cos(), r * theta.sin())
}

/// Display encoding for the error estimate.
fn encode(v: f64) -> f64 {
    v.clamp(0.0, 1.0).powf(1.0 / 2.2)
}

/// One pixel in the Sobol mode.
pub(crate) fn sobol_pixel(s: &PixelSampler, o: &SobolOptions, px: u32, py: u32) -> Color {
    let camera = &s.tracer.scene.camera;
    let (w, h) = s.frame();
    let seed = pixel_seed(px, py) ^ pixel_seed(o.seed, 0x5EED);
    let max = o.samples.clamp(1, MAX_SAMPLES);
    // Lens radius: POV-Ray's lens points fill a disc of radius 0.5 scaled by aperture / 2.
    let lens = camera.focal_blur.as_ref().map(|fb| fb.radius * 0.5);
    let area_lights = s.tracer.scene.features.area_lights;
    let mut sum = Color::default();
    let mut half = Color::default();
    let mut next_check = MIN_ADAPTIVE;
    let mut n = 0u32;
    while n < max {
        let u = sobol_burley::sample_4d(n, 0, seed);
        let (x, y) = (
            f64::from(px) + f64::from(u[0]),
            f64::from(py) + f64::from(u[1]),
        );
        let light = [light_point(n, seed, 0)];
        let points = if area_lights {
            LightPoints::Explicit(&light)
        } else {
            LightPoints::Grid
        };
        let c = match (lens, camera.focal_blur.as_ref()) {
            (Some(r), Some(fb)) => {
                let d = concentric_disc(DVec2::new(f64::from(u[2]), f64::from(u[3]))) * r;
                let ray = camera.lens_ray(x, y, w, h, fb.lens_point(d));
                s.trace_camera_ray_with(&ray, false, points)
            }
            _ => {
                let ray = camera.ray(x, y, w, h);
                s.trace_camera_ray_with(&ray, true, points)
            }
        };
        sum = sum + c;
        n += 1;
        if n == next_check / 2 {
            half = sum;
        }
        if let Some(target) = o.target_error
            && n == next_check
        {
            let (a, b) = (sum / f64::from(n), half / f64::from(n / 2));
            let err = [(a.r, b.r), (a.g, b.g), (a.b, b.b)]
                .iter()
                .map(|&(p, q)| (encode(p) - encode(q)).abs())
                .fold((a.t - b.t).abs(), f64::max);
            if err < target {
                break;
            }
            next_check *= 2;
        }
    }
    sum / f64::from(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concentric_disc_is_uniform_and_inside() {
        let n = 4096;
        let (mut inner, mut sum) = (0, DVec2::ZERO);
        for i in 0..n {
            let u = DVec2::new(
                f64::from(sobol_burley::sample(i, 0, 7)),
                f64::from(sobol_burley::sample(i, 1, 7)),
            );
            let d = concentric_disc(u);
            assert!(d.length() <= 1.0 + 1e-12);
            if d.length() < 0.5 {
                inner += 1;
            }
            sum += d;
        }
        // A quarter of the area lies within radius 0.5.
        assert!(
            (f64::from(inner) / f64::from(n) - 0.25).abs() < 0.005,
            "{inner}"
        );
        assert!(sum.length() / f64::from(n) < 0.01);
    }

    #[test]
    fn seeds_differ_per_pixel_and_light() {
        assert_ne!(pixel_seed(1, 2), pixel_seed(2, 1));
        assert_ne!(light_seed(5, 0), light_seed(5, 1));
        let a = light_point(3, pixel_seed(4, 4), 0);
        assert!((0.0..1.0).contains(&a.x) && (0.0..1.0).contains(&a.y));
    }

    /// Owen-scrambled Sobol beats independent random points by far on a penumbra-like integral
    /// (a step edge across the unit square at 1024 samples).
    #[test]
    fn sobol_error_far_below_random() {
        let f = |p: DVec2| if p.x + 0.3 * p.y < 0.61 { 1.0 } else { 0.0 };
        let truth = 0.61 - 0.15;
        let (mut e_sobol, mut e_rand) = (0.0, 0.0);
        let trials = 64;
        for t in 0..trials {
            let (mut a, mut b) = (0.0f64, 0.0f64);
            for i in 0..1024u32 {
                a += f(DVec2::new(
                    f64::from(sobol_burley::sample(i, 0, t)),
                    f64::from(sobol_burley::sample(i, 1, t)),
                ));
                let r = |salt| {
                    super::super::sampling::hash_jitter(i64::from(i), i64::from(t), salt) + 0.5
                };
                b += f(DVec2::new(r(1), r(2)));
            }
            e_sobol += (a / 1024.0 - truth).powi(2);
            e_rand += (b / 1024.0 - truth).powi(2);
        }
        assert!(e_rand > 20.0 * e_sobol, "random {e_rand} sobol {e_sobol}");
    }
}
