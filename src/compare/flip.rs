//! FLIP (NVIDIA's perceptual difference, LDR mode) through the `nv-flip` binding of the reference C++
//! code, plus RMSE/PSNR and the magma heat-map.

use super::image::Image;

/// Pixels per degree of visual angle used for every comparison: FLIP's default viewing condition, a
/// 0.7 m wide 3840-pixel monitor seen from 0.7 m (≈ 67.02).
pub fn pixels_per_degree() -> f32 {
    nv_flip::pixels_per_degree(0.7, 3840.0, 0.7)
}

/// The per-pixel FLIP error of a test image against a reference, each value in [0,1].
#[derive(Debug, Clone)]
pub struct FlipMap {
    pub width: u32,
    pub height: u32,
    pub errors: Vec<f32>,
}

/// Summary statistics of a [`FlipMap`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlipStats {
    /// The mean error: the single number FLIP's authors recommend.
    pub mean: f64,
    pub median: f64,
    pub p95: f64,
    pub p99: f64,
    pub max: f64,
}

/// Computes the FLIP error map. Both images are quantised to 8 bits first, because that is the input
/// the reference implementation takes (and what an 8-bit PNG holds anyway).
///
/// Returns `None` when the sizes differ.
pub fn flip(reference: &Image, test: &Image) -> Option<FlipMap> {
    if (reference.width, reference.height) != (test.width, test.height) {
        return None;
    }
    let (width, height) = (reference.width, reference.height);
    if width == 0 || height == 0 {
        return Some(FlipMap {
            width,
            height,
            errors: Vec::new(),
        });
    }
    let r = reference.to_rgb8();
    let t = test.to_rgb8();
    let r = nv_flip::FlipImageRgb8::with_data(width, height, r.as_raw());
    let t = nv_flip::FlipImageRgb8::with_data(width, height, t.as_raw());
    let map = nv_flip::flip(r, t, pixels_per_degree());
    Some(FlipMap {
        width,
        height,
        errors: map.to_vec(),
    })
}

impl FlipMap {
    /// Mean, median, 95th and 99th percentile and maximum of the per-pixel errors.
    ///
    /// Percentiles are exact order statistics of the pixel values (linear interpolation between the
    /// two nearest ranks), not the weighted histogram percentiles of NVIDIA's command-line tool.
    pub fn stats(&self) -> FlipStats {
        if self.errors.is_empty() {
            return FlipStats {
                mean: 0.0,
                median: 0.0,
                p95: 0.0,
                p99: 0.0,
                max: 0.0,
            };
        }
        let mean = self.errors.iter().map(|&e| e as f64).sum::<f64>() / self.errors.len() as f64;
        let mut sorted: Vec<f32> = self.errors.clone();
        sorted.sort_by(f32::total_cmp);
        FlipStats {
            mean,
            median: percentile(&sorted, 0.5),
            p95: percentile(&sorted, 0.95),
            p99: percentile(&sorted, 0.99),
            max: *sorted.last().unwrap_or(&0.0) as f64,
        }
    }

    /// The error map coloured with FLIP's magma colour map (black = no error, yellow-white = 1), as
    /// NVIDIA's tool writes it.
    pub fn heatmap(&self) -> image::RgbImage {
        if self.errors.is_empty() {
            return image::RgbImage::new(self.width, self.height);
        }
        let map = nv_flip::FlipImageFloat::with_data(self.width, self.height, &self.errors);
        let coloured = map.apply_color_lut(&nv_flip::magma_lut());
        image::RgbImage::from_raw(self.width, self.height, coloured.to_vec())
            .expect("the binding returns width*height*3 bytes")
    }
}

/// Linear-interpolated percentile `q` in [0,1] of ascending `sorted` values.
pub fn percentile(sorted: &[f32], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let rank = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let lo = rank.floor() as usize;
    let hi = rank.ceil() as usize;
    let t = rank - lo as f64;
    sorted[lo] as f64 * (1.0 - t) + sorted[hi] as f64 * t
}

/// Root-mean-square difference of the encoded values (all three channels, scale [0,1]).
pub fn rmse(reference: &Image, test: &Image) -> Option<f64> {
    if (reference.width, reference.height) != (test.width, test.height) {
        return None;
    }
    if reference.pixels.is_empty() {
        return Some(0.0);
    }
    let sum: f64 = reference
        .pixels
        .iter()
        .zip(&test.pixels)
        .flat_map(|(a, b)| (0..3).map(move |c| ((a[c] - b[c]) as f64).powi(2)))
        .sum();
    Some((sum / (reference.pixels.len() * 3) as f64).sqrt())
}

/// Peak signal-to-noise ratio in dB for a peak of 1 (infinite for identical images).
pub fn psnr(rmse: f64) -> f64 {
    if rmse <= 0.0 {
        f64::INFINITY
    } else {
        -20.0 * rmse.log10()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise(width: u32, height: u32, seed: u32) -> Image {
        let mut state = seed.wrapping_mul(2_654_435_761).wrapping_add(1);
        Image::from_fn(width, height, |_, _| {
            let mut next = || {
                state ^= state << 13;
                state ^= state >> 17;
                state ^= state << 5;
                (state % 1000) as f32 / 999.0
            };
            [next(), next(), next()]
        })
    }

    #[test]
    fn identical_images_have_zero_error() {
        let a = noise(32, 24, 1);
        let map = flip(&a, &a).unwrap();
        let stats = map.stats();
        assert_eq!(stats.max, 0.0);
        assert_eq!(stats.mean, 0.0);
        assert_eq!(rmse(&a, &a), Some(0.0));
        assert!(psnr(0.0).is_infinite());
    }

    #[test]
    fn black_against_white_is_a_large_error() {
        let black = Image::filled(16, 16, [0.0; 3]);
        let white = Image::filled(16, 16, [1.0; 3]);
        let stats = flip(&black, &white).unwrap().stats();
        assert!(stats.mean > 0.5, "mean {}", stats.mean);
        assert!(stats.median <= stats.p95 && stats.p95 <= stats.p99 && stats.p99 <= stats.max);
        assert!((rmse(&black, &white).unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(psnr(1.0), 0.0);
    }

    #[test]
    fn larger_differences_give_larger_errors() {
        let base = noise(32, 32, 7);
        let shifted = |d: f32| Image {
            pixels: base
                .pixels
                .iter()
                .map(|p| p.map(|c| (c + d).min(1.0)))
                .collect(),
            ..base.clone()
        };
        let small = flip(&base, &shifted(0.02)).unwrap().stats().mean;
        let large = flip(&base, &shifted(0.2)).unwrap().stats().mean;
        assert!(0.0 < small && small < large, "{small} {large}");
    }

    #[test]
    fn size_mismatch_is_refused() {
        let a = Image::filled(4, 4, [0.0; 3]);
        let b = Image::filled(4, 5, [0.0; 3]);
        assert!(flip(&a, &b).is_none());
        assert!(rmse(&a, &b).is_none());
    }

    #[test]
    fn percentiles_interpolate() {
        let v = [0.0, 1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile(&v, 0.5), 2.0);
        assert_eq!(percentile(&v, 1.0), 4.0);
        assert_eq!(percentile(&v, 0.0), 0.0);
        assert!((percentile(&v, 0.95) - 3.8).abs() < 1e-9);
    }

    #[test]
    fn heatmap_uses_magma() {
        let map = FlipMap {
            width: 3,
            height: 1,
            errors: vec![0.0, 0.5, 1.0],
        };
        let heat = map.heatmap();
        // Magma starts black-purple and ends pale yellow; the middle is a red-pink.
        let p0 = heat.get_pixel(0, 0).0;
        let p1 = heat.get_pixel(1, 0).0;
        let p2 = heat.get_pixel(2, 0).0;
        assert!(p0.iter().all(|&c| c < 10), "{p0:?}");
        assert!(p1[0] > p1[1] && p1[0] > 150, "{p1:?}");
        assert!(p2.iter().all(|&c| c > 180), "{p2:?}");
    }

    #[test]
    fn default_viewing_condition() {
        assert!((pixels_per_degree() - 67.02).abs() < 0.01);
    }
}
