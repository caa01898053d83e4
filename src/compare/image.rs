//! Images as the comparison code sees them: RGB, display-encoded (sRGB) values in [0,1], f32.

use std::path::{Path, PathBuf};

use super::CompareError;
use super::srgb;

/// An RGB image of display-encoded values in [0,1], row 0 at the top.
///
/// "Display-encoded" means what an 8- or 16-bit PNG stores: sRGB-curved values, which is what FLIP
/// (in its LDR mode) and a viewer take as input. Linear data (EXR) is encoded on load.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// Row-major, tightly packed.
    pub pixels: Vec<[f32; 3]>,
}

impl Image {
    /// A `width`×`height` image filled with one colour.
    pub fn filled(width: u32, height: u32, rgb: [f32; 3]) -> Image {
        Image {
            width,
            height,
            pixels: vec![rgb; width as usize * height as usize],
        }
    }

    /// An image from a function of (x, y).
    pub fn from_fn(width: u32, height: u32, mut f: impl FnMut(u32, u32) -> [f32; 3]) -> Image {
        let mut pixels = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                pixels.push(f(x, y));
            }
        }
        Image {
            width,
            height,
            pixels,
        }
    }

    /// The pixel at (x, y).
    pub fn get(&self, x: u32, y: u32) -> [f32; 3] {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Quantised to 8 bits per channel (round to nearest), as POV-Ray and PNG writers do.
    pub fn to_rgb8(&self) -> image::RgbImage {
        let mut data = Vec::with_capacity(self.pixels.len() * 3);
        for p in &self.pixels {
            data.extend(p.iter().map(|&c| quantize(c, 255.0) as u8));
        }
        image::RgbImage::from_raw(self.width, self.height, data)
            .expect("buffer length matches the dimensions")
    }

    /// Quantised to 16 bits per channel.
    pub fn to_rgb16(&self) -> image::ImageBuffer<image::Rgb<u16>, Vec<u16>> {
        let mut data = Vec::with_capacity(self.pixels.len() * 3);
        for p in &self.pixels {
            data.extend(p.iter().map(|&c| quantize(c, 65535.0) as u16));
        }
        image::ImageBuffer::from_raw(self.width, self.height, data)
            .expect("buffer length matches the dimensions")
    }

    /// Writes an 8-bit PNG (any format `image` infers from the extension, in fact).
    pub fn save_rgb8(&self, path: &Path) -> Result<(), CompareError> {
        save(&self.to_rgb8(), path)
    }

    /// Writes a 16-bit PNG.
    pub fn save_rgb16(&self, path: &Path) -> Result<(), CompareError> {
        let buffer = self.to_rgb16();
        buffer
            .save(path)
            .map_err(|source| CompareError::ImageWrite {
                path: path.to_path_buf(),
                source,
            })
    }
}

/// `floor(clip(x,0,1)·max + 0.5)`: POV-Ray's quantisation (semantics reference §2.2).
fn quantize(c: f32, max: f32) -> u32 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    (c * max + 0.5).floor() as u32
}

/// Writes an 8-bit RGB buffer, with the error naming the path.
pub fn save(buffer: &image::RgbImage, path: &Path) -> Result<(), CompareError> {
    buffer
        .save(path)
        .map_err(|source| CompareError::ImageWrite {
            path: path.to_path_buf(),
            source,
        })
}

/// Reads a PNG (8 or 16 bits, grey or colour, alpha ignored) or an OpenEXR file.
///
/// PNG values are taken as display-encoded (that is how POV-Ray writes them, and what its `gAMA`/`sRGB`
/// chunks say); floating-point files (EXR) hold linear light and are sRGB-encoded here.
pub fn load(path: &Path) -> Result<Image, CompareError> {
    let dynamic = image::open(path).map_err(|source| CompareError::ImageRead {
        path: path.to_path_buf(),
        source,
    })?;
    let linear = matches!(
        dynamic.color(),
        image::ColorType::Rgb32F | image::ColorType::Rgba32F
    );
    let rgb = dynamic.into_rgb32f();
    let (width, height) = rgb.dimensions();
    let pixels = rgb
        .pixels()
        .map(|p| {
            if linear {
                [srgb::encode(p[0]), srgb::encode(p[1]), srgb::encode(p[2])]
            } else {
                [p[0], p[1], p[2]]
            }
        })
        .collect();
    Ok(Image {
        width,
        height,
        pixels,
    })
}

/// Box-filters `factor`×`factor` blocks down to one pixel, averaging in linear light.
///
/// Decodes the sRGB curve, averages, encodes again: averaging encoded values would darken edges
/// (the mean of black and white is 0.5 linear, i.e. 0.735 encoded, not 0.5). Width and height must be
/// multiples of `factor`; a remainder is cut off.
pub fn box_downsample_linear(image: &Image, factor: u32) -> Image {
    let factor = factor.max(1);
    let width = image.width / factor;
    let height = image.height / factor;
    let scale = 1.0 / (factor * factor) as f64;
    Image::from_fn(width, height, |x, y| {
        let mut sum = [0.0f64; 3];
        for dy in 0..factor {
            for dx in 0..factor {
                let p = image.get(x * factor + dx, y * factor + dy);
                for c in 0..3 {
                    sum[c] += srgb::decode(p[c]) as f64;
                }
            }
        }
        sum.map(|s| srgb::encode((s * scale) as f32))
    })
}

/// Lays images out left to right on a black background (heights may differ), `gap` pixels apart.
pub fn side_by_side(images: &[&Image], gap: u32) -> Image {
    let width =
        images.iter().map(|i| i.width).sum::<u32>() + gap * (images.len().saturating_sub(1) as u32);
    let height = images.iter().map(|i| i.height).max().unwrap_or(0);
    let mut out = Image::filled(width, height, [0.0; 3]);
    let mut x0 = 0;
    for image in images {
        for y in 0..image.height {
            for x in 0..image.width {
                out.pixels[(y * width + x0 + x) as usize] = image.get(x, y);
            }
        }
        x0 += image.width + gap;
    }
    out
}

/// A file name next to `path` with `suffix` inserted before the extension (`a.png` → `a-suffix.png`).
pub fn sibling_path(path: &Path, suffix: &str) -> PathBuf {
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("image");
    path.with_file_name(format!("{stem}-{suffix}.png"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_filter_averages_in_linear_light() {
        // A 2x2 checker of black and white averages to linear 0.5, encoded ≈ 0.7354, not 0.5.
        let image = Image::from_fn(
            4,
            2,
            |x, y| if (x + y) % 2 == 0 { [1.0; 3] } else { [0.0; 3] },
        );
        let small = box_downsample_linear(&image, 2);
        assert_eq!((small.width, small.height), (2, 1));
        for p in &small.pixels {
            for c in p {
                assert!((c - srgb::encode(0.5)).abs() < 1e-6);
                assert!((c - 0.7354).abs() < 1e-3);
            }
        }
    }

    #[test]
    fn box_filter_keeps_flat_colours_and_blocks() {
        let image = Image::from_fn(8, 8, |x, _| {
            if x < 4 {
                [0.2, 0.4, 0.6]
            } else {
                [0.9, 0.1, 0.3]
            }
        });
        let small = box_downsample_linear(&image, 4);
        assert_eq!((small.width, small.height), (2, 2));
        for y in 0..2 {
            let left = small.get(0, y);
            let right = small.get(1, y);
            for c in 0..3 {
                assert!((left[c] - [0.2, 0.4, 0.6][c]).abs() < 1e-5);
                assert!((right[c] - [0.9, 0.1, 0.3][c]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn box_filter_cuts_remainders() {
        let image = Image::filled(9, 7, [0.5; 3]);
        let small = box_downsample_linear(&image, 4);
        assert_eq!((small.width, small.height), (2, 1));
    }

    #[test]
    fn png_round_trips_8_and_16_bit() {
        let dir = std::env::temp_dir().join(format!("whitted-image-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let image = Image::from_fn(5, 3, |x, y| [x as f32 / 4.0, y as f32 / 2.0, 0.25]);
        let p8 = dir.join("a8.png");
        let p16 = dir.join("a16.png");
        image.save_rgb8(&p8).unwrap();
        image.save_rgb16(&p16).unwrap();
        let back8 = load(&p8).unwrap();
        let back16 = load(&p16).unwrap();
        for (i, p) in image.pixels.iter().enumerate() {
            for (c, &v) in p.iter().enumerate() {
                assert!((back8.pixels[i][c] - v).abs() <= 0.5 / 255.0 + 1e-6);
                assert!((back16.pixels[i][c] - v).abs() <= 0.5 / 65535.0 + 1e-6);
            }
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn side_by_side_places_images() {
        let a = Image::filled(2, 2, [1.0, 0.0, 0.0]);
        let b = Image::filled(3, 1, [0.0, 1.0, 0.0]);
        let s = side_by_side(&[&a, &b], 1);
        assert_eq!((s.width, s.height), (6, 2));
        assert_eq!(s.get(1, 1), [1.0, 0.0, 0.0]);
        assert_eq!(s.get(2, 0), [0.0; 3]);
        assert_eq!(s.get(3, 0), [0.0, 1.0, 0.0]);
        assert_eq!(s.get(3, 1), [0.0; 3]);
    }

    #[test]
    fn exr_is_linear_and_gets_encoded() {
        let dir = std::env::temp_dir().join(format!("whitted-exr-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.exr");
        let linear =
            ::image::Rgb32FImage::from_raw(2, 1, vec![0.5, 0.2, 0.0, 1.0, 2.0, 0.01]).unwrap();
        ::image::DynamicImage::ImageRgb32F(linear)
            .save(&path)
            .unwrap();
        let back = load(&path).unwrap();
        let expected = [
            [srgb::encode(0.5), srgb::encode(0.2), 0.0],
            [1.0, 1.0, srgb::encode(0.01)],
        ];
        for (p, e) in back.pixels.iter().zip(expected) {
            for (a, b) in p.iter().zip(e) {
                assert!((a - b).abs() < 1e-3, "{p:?} {e:?}");
            }
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
