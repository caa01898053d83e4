//! Reading image files for `image_map`, `bump_map` and `image_pattern`, with POV-Ray 3.7's gamma rules.
//!
//! PNG and GIF are read with their own decoders (PNG gamma chunks, palette indices); the other
//! formats through the `image` crate. Texels end up in the scene's working space.

use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use crate::color::Color;
use crate::desc::{ImageData, Texels};

/// The file formats POV-Ray names in an image block.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    Png,
    Jpeg,
    Tga,
    Ppm,
    Pgm,
    Gif,
    Bmp,
    Tiff,
    Exr,
    Hdr,
    Iff,
    /// `sys`: the platform's format; decided from the file's content.
    Sys,
}

impl Format {
    /// The format keyword (`png`, `jpeg`, ...).
    pub fn from_keyword(k: &str) -> Option<Format> {
        Some(match k {
            "png" => Format::Png,
            "jpeg" => Format::Jpeg,
            "tga" => Format::Tga,
            "ppm" => Format::Ppm,
            "pgm" => Format::Pgm,
            "gif" => Format::Gif,
            "bmp" => Format::Bmp,
            "tiff" => Format::Tiff,
            "exr" => Format::Exr,
            "hdr" => Format::Hdr,
            "iff" => Format::Iff,
            "sys" => Format::Sys,
            _ => return None,
        })
    }

    /// The format a file name's extension names (POV-Ray's `InferFileTypeFromExt`).
    pub fn from_extension(ext: &str) -> Option<Format> {
        Some(match ext.to_ascii_lowercase().as_str() {
            "png" => Format::Png,
            "jpg" | "jpeg" => Format::Jpeg,
            "tga" => Format::Tga,
            "ppm" => Format::Ppm,
            "pgm" => Format::Pgm,
            "gif" => Format::Gif,
            "bmp" => Format::Bmp,
            "tif" | "tiff" => Format::Tiff,
            "exr" => Format::Exr,
            "hdr" => Format::Hdr,
            "iff" => Format::Iff,
            _ => return None,
        })
    }
}

/// A transfer function (`gamma 2.2`, `gamma srgb`, ...).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Curve {
    /// Decoding exponent.
    Power(f64),
    Srgb,
    Bt709,
    Bt2020,
}

impl Curve {
    /// Encoded value in `[0, 1]` to linear.
    pub fn decode(self, v: f64) -> f64 {
        match self {
            Curve::Power(g) => {
                if v <= 0.0 {
                    0.0
                } else {
                    v.powf(g)
                }
            }
            Curve::Srgb => {
                if v <= 0.04045 {
                    v / 12.92
                } else {
                    ((v + 0.055) / 1.055).powf(2.4)
                }
            }
            Curve::Bt709 | Curve::Bt2020 => {
                // Both use the same curve at 8-12 bit precision.
                if v < 0.081 {
                    v / 4.5
                } else {
                    ((v + 0.099) / 1.099).powf(1.0 / 0.45)
                }
            }
        }
    }

    /// A key for caching.
    fn key(self) -> String {
        format!("{self:?}")
    }
}

/// How texel values are brought into the working space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decoding {
    /// Gamma handling at all (false: values are used as stored).
    pub correct: bool,
    /// A `gamma` written in the image block: overrides what the file says.
    pub overridden: Option<Curve>,
    /// For files that carry no gamma information: `None` is the format's own default (sRGB,
    /// linear for PPM/PGM, as POV-Ray 3.7 does).
    pub default: Option<Curve>,
    /// The working space's exponent (`assumed_gamma`); `None` keeps linear values.
    pub working: Option<f64>,
}

impl Decoding {
    /// A key that tells decodings apart, for the image cache.
    pub fn key(&self) -> String {
        format!(
            "{} {} {} {:?}",
            self.correct,
            self.overridden.map(Curve::key).unwrap_or_default(),
            self.default.map(Curve::key).unwrap_or_default(),
            self.working
        )
    }

    /// The curve for a file whose own gamma information is `file` (`None`: none given) and whose
    /// format default is `format_default` (`None`: linear). `None` means values pass unchanged.
    fn curve(&self, file: Option<Curve>, format_default: Option<Curve>) -> Option<Curve> {
        if !self.correct {
            return None;
        }
        if let Some(c) = self.overridden {
            return Some(c);
        }
        file.or(self.default).or(format_default)
    }

    /// Converts one encoded value in `[0, 1]` with `curve` into the working space.
    fn apply(&self, curve: Option<Curve>, v: f64) -> f64 {
        let Some(c) = curve else {
            return v;
        };
        let lin = c.decode(v);
        match self.working {
            Some(g) if g != 1.0 && g > 0.0 && lin > 0.0 => lin.powf(1.0 / g),
            _ => lin,
        }
    }

    /// A lookup table for `n` encoded levels (`n - 1` is full scale).
    fn table(&self, curve: Option<Curve>, n: usize) -> Vec<f64> {
        let max = (n.max(2) - 1) as f64;
        (0..n).map(|i| self.apply(curve, i as f64 / max)).collect()
    }
}

/// The largest image file read (8192², about 3 GiB once decoded into colours): a bigger size in a
/// file's header is an error rather than an allocation that aborts the process.
pub const MAX_IMAGE_MAP_PIXELS: u64 = 1 << 26;

/// Checks a size read from a file's header against [`MAX_IMAGE_MAP_PIXELS`].
fn check_pixels(w: u32, h: u32) -> Result<(), String> {
    if u64::from(w) * u64::from(h) > MAX_IMAGE_MAP_PIXELS {
        return Err(format!(
            "the image is {w}x{h} pixels; at most {MAX_IMAGE_MAP_PIXELS} (8192x8192) are supported"
        ));
    }
    Ok(())
}

/// Reads and decodes an image file. The error is a short reason for the diagnostic.
pub fn load(path: &Path, format: Format, dec: &Decoding) -> Result<ImageData, String> {
    let format = match format {
        Format::Sys => guess(path).unwrap_or(Format::Png),
        f => f,
    };
    match format {
        Format::Png => load_png(path, dec),
        Format::Gif => load_gif(path, dec),
        Format::Tga => match load_tga_colour_mapped(path, dec)? {
            Some(img) => Ok(img),
            None => load_other(path, format, dec),
        },
        _ => load_other(path, format, dec),
    }
}

/// The format from a file's first bytes (for `sys`).
fn guess(path: &Path) -> Option<Format> {
    let f = image::ImageReader::open(path)
        .ok()?
        .with_guessed_format()
        .ok()?;
    Some(match f.format()? {
        image::ImageFormat::Png => Format::Png,
        image::ImageFormat::Gif => Format::Gif,
        image::ImageFormat::Jpeg => Format::Jpeg,
        image::ImageFormat::Bmp => Format::Bmp,
        image::ImageFormat::Tiff => Format::Tiff,
        image::ImageFormat::Pnm => Format::Ppm,
        image::ImageFormat::Tga => Format::Tga,
        image::ImageFormat::OpenExr => Format::Exr,
        image::ImageFormat::Hdr => Format::Hdr,
        _ => return None,
    })
}

fn open(path: &Path) -> Result<BufReader<File>, String> {
    File::open(path)
        .map(BufReader::new)
        .map_err(|e| format!("cannot open the file: {e}"))
}

fn load_png(path: &Path, dec: &Decoding) -> Result<ImageData, String> {
    let mut decoder = png::Decoder::new(open(path)?);
    // Palette images keep their indices; everything else is expanded to 8 or 16 bits per sample.
    decoder.set_transformations(png::Transformations::IDENTITY);
    let probe = decoder
        .read_info()
        .map_err(|e| format!("not a readable PNG file: {e}"))?;
    let indexed = probe.info().color_type == png::ColorType::Indexed;
    drop(probe);
    let mut decoder = png::Decoder::new(open(path)?);
    decoder.set_transformations(if indexed {
        png::Transformations::IDENTITY
    } else {
        png::Transformations::EXPAND
    });
    let mut reader = decoder
        .read_info()
        .map_err(|e| format!("not a readable PNG file: {e}"))?;
    let info = reader.info().clone();
    check_pixels(info.width, info.height)?;
    let file_curve = if info.srgb.is_some() {
        Some(Curve::Srgb)
    } else {
        info.gama_chunk
            .map(|g| g.into_value() as f64)
            .filter(|g| *g > 0.0)
            .map(|g| Curve::Power(1.0 / g))
    };
    let curve = dec.curve(file_curve, Some(Curve::Srgb));
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| "the PNG image is too large".to_string())?;
    let mut buf = vec![0u8; size];
    let out = reader
        .next_frame(&mut buf)
        .map_err(|e| format!("corrupt PNG data: {e}"))?;
    let (w, h) = (out.width, out.height);
    let n = (w as usize) * (h as usize);
    if indexed {
        let bits = out.bit_depth as usize;
        let mut indices = Vec::with_capacity(n);
        for row in buf.chunks(out.line_size).take(h as usize) {
            for x in 0..w as usize {
                let bit = x * bits;
                let byte = row.get(bit / 8).copied().unwrap_or(0);
                let shift = 8 - bits - (bit % 8);
                indices.push((byte >> shift) & ((1u16 << bits) - 1) as u8);
            }
        }
        let plte = info.palette.as_deref().unwrap_or(&[]);
        let trns = info.trns.as_deref().unwrap_or(&[]);
        let table = dec.table(curve, 256);
        let palette: Vec<Color> = plte
            .chunks_exact(3)
            .enumerate()
            .map(|(i, c)| {
                let a = trns.get(i).copied().unwrap_or(255) as f64 / 255.0;
                Color::rgbft(
                    table[c[0] as usize],
                    table[c[1] as usize],
                    table[c[2] as usize],
                    0.0,
                    1.0 - a,
                )
            })
            .collect();
        let has_alpha = !trns.is_empty();
        return Ok(ImageData {
            width: w,
            height: h,
            texels: Texels::Indexed { indices, palette },
            has_alpha,
        });
    }
    let channels = out.color_type.samples();
    let wide = out.bit_depth == png::BitDepth::Sixteen;
    let levels = if wide { 65536 } else { 256 };
    let table = dec.table(curve, levels);
    let mut texels = Vec::with_capacity(n);
    let has_alpha = matches!(
        out.color_type,
        png::ColorType::GrayscaleAlpha | png::ColorType::Rgba
    );
    for row in buf.chunks(out.line_size).take(h as usize) {
        for x in 0..w as usize {
            let sample = |k: usize| -> usize {
                let i = x * channels + k;
                if wide {
                    (row.get(2 * i).copied().unwrap_or(0) as usize) << 8
                        | row.get(2 * i + 1).copied().unwrap_or(0) as usize
                } else {
                    row.get(i).copied().unwrap_or(0) as usize
                }
            };
            let full = (levels - 1) as f64;
            let (r, g, b, a) = match channels {
                1 => (sample(0), sample(0), sample(0), None),
                2 => (sample(0), sample(0), sample(0), Some(sample(1))),
                3 => (sample(0), sample(1), sample(2), None),
                _ => (sample(0), sample(1), sample(2), Some(sample(3))),
            };
            // Alpha is never gamma-encoded.
            let t = a.map_or(0.0, |a| 1.0 - a as f64 / full);
            texels.push(Color::rgbft(table[r], table[g], table[b], 0.0, t));
        }
    }
    Ok(ImageData {
        width: w,
        height: h,
        texels: Texels::Direct(texels),
        has_alpha,
    })
}

fn load_gif(path: &Path, dec: &Decoding) -> Result<ImageData, String> {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::Indexed);
    let mut d = opts
        .read_info(open(path)?)
        .map_err(|e| format!("not a readable GIF file: {e}"))?;
    let (w, h) = (d.width() as u32, d.height() as u32);
    check_pixels(w, h)?;
    let global = d.global_palette().map(<[u8]>::to_vec);
    let bg = d.bg_color().unwrap_or(0) as u8;
    let frame = d
        .read_next_frame()
        .map_err(|e| format!("corrupt GIF data: {e}"))?
        .ok_or_else(|| "the GIF file has no image".to_string())?;
    let pal = frame
        .palette
        .clone()
        .or(global)
        .ok_or_else(|| "the GIF file has no palette".to_string())?;
    let mut indices = vec![bg; (w as usize) * (h as usize)];
    let (fl, ft, fw) = (
        frame.left as usize,
        frame.top as usize,
        frame.width as usize,
    );
    for (k, &ix) in frame.buffer.iter().enumerate() {
        let (x, y) = (fl + k % fw.max(1), ft + k / fw.max(1));
        if x < w as usize && y < h as usize {
            indices[y * w as usize + x] = ix;
        }
    }
    let curve = dec.curve(None, Some(Curve::Srgb));
    let table = dec.table(curve, 256);
    let palette: Vec<Color> = pal
        .chunks_exact(3)
        .enumerate()
        .map(|(i, c)| {
            let t = if frame.transparent == Some(i as u8) {
                1.0
            } else {
                0.0
            };
            Color::rgbft(
                table[c[0] as usize],
                table[c[1] as usize],
                table[c[2] as usize],
                0.0,
                t,
            )
        })
        .collect();
    Ok(ImageData {
        width: w,
        height: h,
        texels: Texels::Indexed { indices, palette },
        has_alpha: frame.transparent.is_some(),
    })
}

/// A TGA file with a colour map, read as POV-Ray 3.7 reads it: as a palette image whose indices
/// are kept (for `use_index`, `material_map` and palette `filter`/`transmit`), any file type with a
/// colour map of up to 256 entries and 8-bit pixels, raw or run-length encoded. `None` for files
/// without a colour map (read as true colour).
fn load_tga_colour_mapped(path: &Path, dec: &Decoding) -> Result<Option<ImageData>, String> {
    let data = std::fs::read(path).map_err(|e| format!("cannot open the file: {e}"))?;
    let bad = |why: &str| format!("not a readable TGA file: {why}");
    let Some(header) = data.get(..18) else {
        return Err(bad("the header is cut short"));
    };
    let id_len = header[0] as usize;
    let ftype = header[2];
    let map_len = u16::from_le_bytes([header[5], header[6]]) as usize;
    let map_bits = header[7] as usize;
    let width = u16::from_le_bytes([header[12], header[13]]) as usize;
    let height = u16::from_le_bytes([header[14], header[15]]) as usize;
    let pixel_bits = header[16];
    let top_down = header[17] & 0x20 != 0;
    if map_len == 0 {
        return Ok(None);
    }
    if !matches!(ftype, 1..=3 | 9..=11) {
        return Err(bad("unsupported file type"));
    }
    if map_len > 256 {
        return Err(bad("a colour map longer than 256 entries"));
    }
    if pixel_bits != 8 {
        return Err(bad("a colour map needs 8-bit pixels"));
    }
    let entry_bytes = map_bits.div_ceil(8);
    let mut pos = 18 + id_len;
    let map = data
        .get(pos..pos + map_len * entry_bytes)
        .ok_or_else(|| bad("the colour map is cut short"))?;
    pos += map_len * entry_bytes;
    let table = dec.table(dec.curve(None, Some(Curve::Srgb)), 256);
    let mut has_alpha = false;
    let mut palette = Vec::with_capacity(map_len);
    for e in map.chunks_exact(entry_bytes) {
        let (r, g, b, a) = match map_bits {
            8 => (e[0], e[0], e[0], 255),
            15 | 16 => {
                let r = (e[1] & 0x7c) << 1;
                let g = (((e[1] & 0x03) << 3) | ((e[0] & 0xe0) >> 5)) << 3;
                let b = (e[0] & 0x1f) << 3;
                let a = if map_bits == 16 && e[1] & 0x80 == 0 {
                    0
                } else {
                    255
                };
                (r, g, b, a)
            }
            24 => (e[2], e[1], e[0], 255),
            32 => (e[2], e[1], e[0], e[3]),
            _ => return Err(bad("unsupported colour map entry size")),
        };
        has_alpha |= a != 255;
        palette.push(Color::rgbft(
            table[r as usize],
            table[g as usize],
            table[b as usize],
            0.0,
            1.0 - a as f64 / 255.0,
        ));
    }
    let n = width * height;
    let mut indices = vec![0u8; n];
    let rle = ftype >= 9;
    let mut k = 0;
    let mut put = |k: &mut usize, v: u8| -> Result<(), String> {
        if v as usize >= map_len {
            return Err(bad("a colour index past the colour map"));
        }
        if *k < n {
            let (x, y) = (*k % width, *k / width);
            let row = if top_down { y } else { height - 1 - y };
            indices[row * width + x] = v;
        }
        *k += 1;
        Ok(())
    };
    let next = |pos: &mut usize| -> Result<u8, String> {
        let v = *data
            .get(*pos)
            .ok_or_else(|| bad("the pixel data is cut short"))?;
        *pos += 1;
        Ok(v)
    };
    while k < n {
        if rle {
            let h = next(&mut pos)?;
            let count = (h & 0x7f) as usize + 1;
            if h & 0x80 != 0 {
                let v = next(&mut pos)?;
                for _ in 0..count {
                    put(&mut k, v)?;
                }
            } else {
                for _ in 0..count {
                    let v = next(&mut pos)?;
                    put(&mut k, v)?;
                }
            }
        } else {
            let v = next(&mut pos)?;
            put(&mut k, v)?;
        }
    }
    Ok(Some(ImageData {
        width: width as u32,
        height: height as u32,
        texels: Texels::Indexed { indices, palette },
        has_alpha,
    }))
}

fn load_other(path: &Path, format: Format, dec: &Decoding) -> Result<ImageData, String> {
    let fmt = match format {
        Format::Jpeg => Some(image::ImageFormat::Jpeg),
        Format::Tga => Some(image::ImageFormat::Tga),
        Format::Ppm | Format::Pgm => Some(image::ImageFormat::Pnm),
        Format::Bmp => Some(image::ImageFormat::Bmp),
        Format::Tiff => Some(image::ImageFormat::Tiff),
        Format::Exr => Some(image::ImageFormat::OpenExr),
        Format::Hdr => Some(image::ImageFormat::Hdr),
        _ => None,
    };
    let Some(fmt) = fmt else {
        return Err(
            "this image format cannot be read (use PNG, JPEG, TGA, PPM, PGM or GIF)".into(),
        );
    };
    let mut r = image::ImageReader::new(open(path)?);
    r.set_format(fmt);
    let img = r
        .decode()
        .map_err(|e| format!("cannot decode the image: {e}"))?;
    let has_alpha = img.color().has_alpha();
    let float = matches!(format, Format::Exr | Format::Hdr);
    // POV-Ray 3.7 reads Netpbm files without gamma adjustment, float formats as linear, the rest as
    // sRGB unless told otherwise.
    let format_default = match format {
        Format::Ppm | Format::Pgm | Format::Exr | Format::Hdr => None,
        _ => Some(Curve::Srgb),
    };
    let curve = dec.curve(None, format_default);
    let (w, h) = (img.width(), img.height());
    check_pixels(w, h)?;
    let wide = matches!(
        img.color(),
        image::ColorType::L16
            | image::ColorType::La16
            | image::ColorType::Rgb16
            | image::ColorType::Rgba16
    );
    let texels: Vec<Color> = if float {
        let buf = img.to_rgba32f();
        buf.pixels()
            .map(|p| {
                let c = |v: f32| dec.apply(curve, v as f64);
                Color::rgbft(c(p[0]), c(p[1]), c(p[2]), 0.0, 1.0 - p[3] as f64)
            })
            .collect()
    } else if wide {
        let table = dec.table(curve, 65536);
        img.to_rgba16()
            .pixels()
            .map(|p| {
                Color::rgbft(
                    table[p[0] as usize],
                    table[p[1] as usize],
                    table[p[2] as usize],
                    0.0,
                    1.0 - p[3] as f64 / 65535.0,
                )
            })
            .collect()
    } else {
        let table = dec.table(curve, 256);
        img.to_rgba8()
            .pixels()
            .map(|p| {
                Color::rgbft(
                    table[p[0] as usize],
                    table[p[1] as usize],
                    table[p[2] as usize],
                    0.0,
                    1.0 - p[3] as f64 / 255.0,
                )
            })
            .collect()
    };
    Ok(ImageData {
        width: w,
        height: h,
        texels: Texels::Direct(texels),
        has_alpha,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_and_power_curves() {
        assert!((Curve::Srgb.decode(1.0) - 1.0).abs() < 1e-12);
        assert!((Curve::Srgb.decode(0.5) - 0.214_041).abs() < 1e-5);
        assert!((Curve::Power(2.2).decode(0.5) - 0.5f64.powf(2.2)).abs() < 1e-12);
    }

    #[test]
    fn extension_guessing() {
        assert_eq!(Format::from_extension("JPG"), Some(Format::Jpeg));
        assert_eq!(Format::from_extension("pgm"), Some(Format::Pgm));
        assert_eq!(Format::from_extension("xyz"), None);
    }

    #[test]
    fn decoding_rules() {
        let off = Decoding {
            correct: false,
            overridden: None,
            default: None,
            working: None,
        };
        assert_eq!(off.curve(Some(Curve::Srgb), Some(Curve::Srgb)), None);
        let on = Decoding {
            correct: true,
            ..off
        };
        assert_eq!(on.curve(None, Some(Curve::Srgb)), Some(Curve::Srgb));
        assert_eq!(
            on.curve(Some(Curve::Power(1.0)), Some(Curve::Srgb)),
            Some(Curve::Power(1.0))
        );
        let working = Decoding {
            working: Some(2.2),
            ..on
        };
        // Decoded with sRGB, then encoded for a gamma 2.2 working space.
        let v = working.apply(Some(Curve::Srgb), 0.5);
        assert!((v - 0.214_041f64.powf(1.0 / 2.2)).abs() < 1e-5);
    }
}
