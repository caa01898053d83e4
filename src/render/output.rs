//! Writing images: POV-Ray's gamma rules and quantisation (semantics reference §2.2), PNG and EXR,
//! written atomically (temporary file in the same folder, then rename).

use std::io;
use std::path::{Path, PathBuf};

use super::image::Image;
use super::scene::GammaMode;

/// The transfer curve of the output file (`File_Gamma`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FileGamma {
    /// The sRGB curve (POV-Ray's default).
    Srgb,
    /// A pure power law `c^(1/g)`; `Power(1.0)` is linear.
    Power(f64),
}

/// PNG output options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputOptions {
    /// 8 or 16.
    pub bit_depth: u8,
    pub alpha: bool,
    pub gamma: FileGamma,
}

impl Default for OutputOptions {
    fn default() -> Self {
        OutputOptions {
            bit_depth: 8,
            alpha: false,
            gamma: FileGamma::Srgb,
        }
    }
}

/// sRGB encoding of a linear value.
pub fn srgb_encode(c: f64) -> f64 {
    if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// sRGB decoding to linear.
pub fn srgb_decode(c: f64) -> f64 {
    if c < 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The file value in [0, 1] for a computed colour component.
pub fn encode(c: f64, mode: GammaMode, file: FileGamma) -> f64 {
    let c = if c.is_finite() {
        c.clamp(0.0, 1.0)
    } else {
        0.0
    };
    match mode {
        GammaMode::Off => c,
        GammaMode::Assumed(g) => {
            let lin = if g == 1.0 { c } else { c.powf(g) };
            match file {
                FileGamma::Srgb => srgb_encode(lin),
                FileGamma::Power(1.0) => lin,
                FileGamma::Power(fg) => lin.powf(1.0 / fg),
            }
        }
    }
}

/// `floor(x·(2^bits − 1) + 0.5)`.
pub fn quantize(x: f64, bits: u8) -> u32 {
    let max = ((1u32 << bits) - 1) as f64;
    (x.clamp(0.0, 1.0) * max + 0.5).floor() as u32
}

fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

fn write_atomic(path: &Path, write: impl FnOnce(&Path) -> io::Result<()>) -> io::Result<()> {
    let tmp = temp_path(path);
    if let Err(e) = write(&tmp) {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}

fn to_io(e: image::ImageError) -> io::Error {
    io::Error::other(e)
}

/// `quantize(encode(c))` for 8-bit output through a table of the 255 linear values where the
/// file value steps up, found once per image by bisection over the f32 bit patterns; a pixel
/// then costs a table look-up instead of two `pow` calls.
///
/// What we measured: on the Whitted scene at 160x120 `write_png` took 650 instructions per pixel
/// (callgrind), nearly all in `powf`; at 1024x768 that was ~0.1 s of one core, most of the
/// whole-process budget of issue 6's 10x target. A binary search over the steps still took 75
/// instructions per component (178M of the 200M `write_png` took at 1024x768); the buckets below
/// bring that to about 10.
///
/// The table assumes the encoding is monotone in `c` (it is: clamp, powers and the sRGB curve all
/// are); the tests compare it with [`encode`] around every step and across the range.
pub struct Encoder8 {
    mode: GammaMode,
    file: FileGamma,
    /// `steps[k]`: the bits of the smallest positive finite f32 whose file value is above `k`.
    steps: [u32; 255],
    /// For each bucket of bit patterns of positive f32 below 1.0: the file values at the bucket's
    /// first and last bit pattern. Most buckets hold one value; the others search only
    /// the steps between the two.
    buckets: Box<[[u8; 2]; BUCKETS]>,
    /// The file value of 1.0 and everything above (the encoding clamps first).
    one: u8,
}

/// The bit pattern of 1.0f32: [`Encoder8`]'s buckets cover the positive floats below it.
const ONE_BITS: u32 = 0x3F80_0000;
/// The low bits a bucket spans: buckets of 2^14 bit patterns (130 KB in all) leave few of them
/// holding a step, where a search is needed (2^16 left a quarter of a smooth gradient's pixels
/// searching).
const BUCKET_SHIFT: u32 = 14;
/// One bucket per value of the bits above [`BUCKET_SHIFT`], below [`ONE_BITS`].
const BUCKETS: usize = (ONE_BITS >> BUCKET_SHIFT) as usize;

impl Encoder8 {
    /// The table for one gamma mode and file curve.
    pub fn new(mode: GammaMode, file: FileGamma) -> Encoder8 {
        let q = |bits: u32| quantize(encode(f32::from_bits(bits) as f64, mode, file), 8);
        // Positive finite f32 are ordered like their bit patterns.
        const MAX: u32 = 0x7F7F_FFFF;
        let mut steps = [MAX + 1; 255];
        let mut lo = 1u32;
        for (k, step) in steps.iter_mut().enumerate() {
            let level = k as u32 + 1;
            if q(MAX) < level {
                break;
            }
            // Smallest bits in [lo, MAX] with q(bits) >= level.
            let mut hi = MAX;
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                if q(mid) >= level {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            *step = lo;
        }
        // The level of a bit pattern is the number of steps at or below it; buckets go up, so one
        // walk over the steps serves them all.
        let mut buckets = Box::new([[0u8; 2]; BUCKETS]);
        let mut k = 0usize;
        for (i, bucket) in (0u32..).zip(buckets.iter_mut()) {
            let first = i << BUCKET_SHIFT;
            let last = first | ((1 << BUCKET_SHIFT) - 1);
            while k < steps.len() && steps[k] <= first {
                k += 1;
            }
            let mut k2 = k;
            while k2 < steps.len() && steps[k2] <= last {
                k2 += 1;
            }
            *bucket = [k as u8, k2 as u8];
        }
        let one = steps.partition_point(|&s| s <= ONE_BITS) as u8;
        Encoder8 {
            mode,
            file,
            steps,
            buckets,
            one,
        }
    }

    /// The 8-bit file value of a computed component.
    #[inline(always)]
    pub fn encode(&self, c: f32) -> u8 {
        let bits = c.to_bits();
        if c > 0.0 && bits < ONE_BITS {
            let [lo, hi] = self.buckets[(bits >> BUCKET_SHIFT) as usize];
            if lo == hi {
                return lo;
            }
            let (lo, hi) = (lo as usize, hi as usize);
            (lo + self.steps[lo..hi].partition_point(|&s| s <= bits)) as u8
        } else if c >= 1.0 && c.is_finite() {
            self.one
        } else {
            // Zero, negative, NaN and infinity: as rare as they are cheap to compute directly.
            quantize(encode(c as f64, self.mode, self.file), 8) as u8
        }
    }
}

/// Writes a PNG with POV-Ray's encoding rules.
pub fn write_png(path: &Path, img: &Image, opts: &OutputOptions) -> io::Result<()> {
    let bits = if opts.bit_depth == 16 { 16 } else { 8 };
    let channels = if opts.alpha { 4 } else { 3 };
    if bits == 8 {
        use rayon::prelude::*;
        let enc = Encoder8::new(img.gamma, opts.gamma);
        let mut bytes = vec![0u8; img.pixels.len() * channels];
        // Rows in parallel: at 1024x768 (spheres_10k, callgrind) the encoding was 46 M of the
        // write's 100 M instructions; the PNG encoder's 48 M stay serial.
        let row = (img.width as usize).max(1);
        bytes
            .par_chunks_mut(row * channels)
            .zip(img.pixels.par_chunks(row))
            .for_each(|(out, pixels)| {
                for (out, px) in out.chunks_exact_mut(channels).zip(pixels) {
                    out[0] = enc.encode(px[0]);
                    out[1] = enc.encode(px[1]);
                    out[2] = enc.encode(px[2]);
                    if opts.alpha {
                        out[3] = quantize(px[3] as f64, 8) as u8;
                    }
                }
            });
        let color = if opts.alpha {
            image::ExtendedColorType::Rgba8
        } else {
            image::ExtendedColorType::Rgb8
        };
        let (w, h) = (img.width, img.height);
        return write_atomic(path, |tmp| write_png8(tmp, &bytes, w, h, color));
    }
    let mut values: Vec<u32> = Vec::with_capacity(img.pixels.len() * channels);
    for px in &img.pixels {
        for c in &px[..3] {
            values.push(quantize(encode(*c as f64, img.gamma, opts.gamma), bits));
        }
        if opts.alpha {
            values.push(quantize(px[3] as f64, bits));
        }
    }
    let (w, h) = (img.width, img.height);
    write_atomic(path, |tmp| {
        let color = match (bits, opts.alpha) {
            (8, false) => image::ExtendedColorType::Rgb8,
            (8, true) => image::ExtendedColorType::Rgba8,
            (_, false) => image::ExtendedColorType::Rgb16,
            (_, true) => image::ExtendedColorType::Rgba16,
        };
        let bytes: Vec<u8> = if bits == 8 {
            values.iter().map(|&v| v as u8).collect()
        } else {
            values
                .iter()
                .flat_map(|&v| (v as u16).to_ne_bytes())
                .collect()
        };
        image::save_buffer_with_format(tmp, &bytes, w, h, color, image::ImageFormat::Png)
            .map_err(to_io)
    })
}

/// Encodes 8-bit samples as a PNG file.
fn write_png8(
    path: &Path,
    bytes: &[u8],
    w: u32,
    h: u32,
    color: image::ExtendedColorType,
) -> io::Result<()> {
    use image::ImageEncoder;
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    let file = io::BufWriter::new(std::fs::File::create(path)?);
    // image's defaults, written out: fdeflate's fast mode, and the adaptive filter (per row, the
    // filter with the smallest sum). Measured at 1024x768: the adaptive filter costs 16M of the
    // encoder's 22M instructions; Sub or Paeth alone would save up to 15M (5 ms) but make the
    // spheres_10k image 12% (Sub) larger or a smooth background 22% (Paeth) larger.
    let enc = PngEncoder::new_with_quality(file, CompressionType::Fast, FilterType::Adaptive);
    enc.write_image(bytes, w, h, color).map_err(to_io)
}

/// Writes linear float RGBA (unclipped) as OpenEXR.
pub fn write_exr(path: &Path, img: &Image) -> io::Result<()> {
    let data: Vec<f32> = img.pixels.iter().flatten().copied().collect();
    let buf = image::Rgba32FImage::from_raw(img.width, img.height, data)
        .ok_or_else(|| io::Error::other("image buffer size mismatch"))?;
    write_atomic(path, |tmp| {
        buf.save_with_format(tmp, image::ImageFormat::OpenExr)
            .map_err(to_io)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_table() {
        // §2.2 ✔: linear 0.01/0.05/0.1/0.2/0.3/0.5/0.7/0.8/0.9 → 25/63/89/124/149/188/218/231/243 (sRGB).
        let on = GammaMode::Assumed(1.0);
        let got: Vec<u32> = [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9]
            .iter()
            .map(|&c| quantize(encode(c, on, FileGamma::Srgb), 8))
            .collect();
        assert_eq!(got, vec![25, 63, 89, 124, 149, 188, 218, 231, 243]);
        // background rgb <0.5,0.2,0.01>: legacy → (128, 51, 3); assumed_gamma 2.2 → (128, 48, 0);
        // File_Gamma=2.2 with assumed_gamma 1 → 186 for 0.5.
        let q = |c, m, f| quantize(encode(c, m, f), 8);
        assert_eq!(
            [0.5, 0.2, 0.01].map(|c| q(c, GammaMode::Off, FileGamma::Srgb)),
            [128, 51, 3]
        );
        assert_eq!(
            [0.5, 0.2, 0.01].map(|c| q(c, GammaMode::Assumed(2.2), FileGamma::Srgb)),
            [128, 48, 0]
        );
        assert_eq!(q(0.5, on, FileGamma::Power(2.2)), 186);
        assert_eq!(quantize(encode(2.0, on, FileGamma::Srgb), 16), 65535);
        assert_eq!(quantize(encode(f64::NAN, on, FileGamma::Srgb), 8), 0);
    }

    #[test]
    fn encoder8_matches_the_direct_encoding() {
        let modes = [
            (GammaMode::Assumed(1.0), FileGamma::Srgb),
            (GammaMode::Assumed(2.2), FileGamma::Srgb),
            (GammaMode::Off, FileGamma::Srgb),
            (GammaMode::Assumed(1.0), FileGamma::Power(2.2)),
            (GammaMode::Assumed(1.0), FileGamma::Power(1.0)),
            (GammaMode::Assumed(0.5), FileGamma::Power(1.8)),
        ];
        for (mode, file) in modes {
            let enc = Encoder8::new(mode, file);
            let direct = |c: f32| quantize(encode(c as f64, mode, file), 8) as u8;
            // Around every step, where a wrong table entry would show first.
            for &s in &enc.steps {
                for d in -3i64..=3 {
                    let bits = (i64::from(s) + d).clamp(0, 0x7F7F_FFFF) as u32;
                    let c = f32::from_bits(bits);
                    assert_eq!(enc.encode(c), direct(c), "{mode:?} {file:?} {c:e}");
                }
            }
            // Across the range (every 4099th bit pattern up to 2.0), and the special values.
            let mut bits = 0u32;
            while bits <= 2.0f32.to_bits() {
                let c = f32::from_bits(bits);
                assert_eq!(enc.encode(c), direct(c), "{mode:?} {file:?} {c:e}");
                bits += 4099;
            }
            for c in [
                0.0,
                -0.0,
                -1.0,
                1.0,
                1e30,
                f32::INFINITY,
                f32::NAN,
                f32::MAX,
            ] {
                assert_eq!(enc.encode(c), direct(c), "{mode:?} {file:?} {c:e}");
            }
        }
    }
}
