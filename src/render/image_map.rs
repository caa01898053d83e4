//! Image lookups: `image_map` colours, `image_pattern` values and `bump_map` normals at a
//! pattern-space point, with POV-Ray's map types, `once` and interpolation.

use glam::DVec3;

use crate::color::Color;
pub use crate::desc::ImageMap;
use crate::desc::{Interpolation, MapType, Texels};

/// POV-Ray's `EPSILON`, added to texel coordinates so that exact texel borders fall inside.
const EPSILON: f64 = 1e-10;

/// What an `image_map` gives outside its `once` area: fully transmitting white.
const CLEAR: Color = Color::rgbft(1.0, 1.0, 1.0, 0.0, 1.0);

/// `val` wrapped into `[0, limit)`.
fn wrap(val: f64, limit: f64) -> f64 {
    let mut v = val % limit;
    if v < 0.0 {
        v += limit;
    }
    if v >= limit {
        v -= limit;
    }
    v
}

/// The angle of `(x, z)` around the y axis as a fraction of a turn, starting at +x towards +z.
fn turn_fraction(x: f64, z: f64, len: f64) -> f64 {
    let theta = if z == 0.0 {
        if x > 0.0 { 0.0 } else { std::f64::consts::PI }
    } else {
        let t = (x / len).clamp(-1.0, 1.0).acos();
        if z < 0.0 {
            std::f64::consts::TAU - t
        } else {
            t
        }
    };
    theta / std::f64::consts::TAU
}

/// Texel coordinates `(x, y)` (y down from the top row) of pattern point `p`; `None` where the
/// image is not (outside a `once` image, or at a singular point).
pub fn map_pos(im: &ImageMap, p: DVec3) -> Option<(f64, f64)> {
    let (iw, ih) = (im.image.width as f64, im.image.height as f64);
    // The repeated size (POV-Ray keeps it in single precision), which the map types scale by;
    // wrapping below is at the image's own size.
    let (w, h) = if im.repeat == glam::DVec2::ONE {
        (iw, ih)
    } else {
        (
            (iw * im.repeat.x) as f32 as f64,
            (ih * im.repeat.y) as f32 as f64,
        )
    };
    let (mut u, mut v) = (0.0, 0.0);
    match im.map_type {
        MapType::Planar => {
            for (c, g) in p.to_array().into_iter().zip(im.gradient.to_array()) {
                if g == 0.0 {
                    continue;
                }
                if im.once && !(0.0..=1.0).contains(&c) {
                    return None;
                }
                if g > 0.0 {
                    u = (c * w) % w;
                } else {
                    v = (c * h) % h;
                }
            }
        }
        MapType::Spherical => {
            let len = p.length();
            if len == 0.0 {
                return None;
            }
            let d = p / len;
            let phi = 0.5 + d.y.clamp(-1.0, 1.0).asin() / std::f64::consts::PI;
            let lxz = (d.x * d.x + d.z * d.z).sqrt();
            let theta = if lxz == 0.0 {
                0.0
            } else {
                turn_fraction(d.x, d.z, lxz)
            };
            u = theta * w;
            v = phi * h;
        }
        MapType::Cylindrical => {
            if im.once && !(0.0..=1.0).contains(&p.y) {
                return None;
            }
            v = (p.y * h) % h;
            let len = p.length();
            if len == 0.0 {
                return None;
            }
            let (x, z) = (p.x / len, p.z / len);
            let lxz = (x * x + z * z).sqrt();
            if lxz == 0.0 {
                return None;
            }
            u = turn_fraction(x, z, lxz) * w;
        }
        MapType::Torus => {
            let major = im.gradient.x;
            let len = (p.x * p.x + p.z * p.z).sqrt();
            if len == 0.0 {
                return None;
            }
            let theta = -turn_fraction(p.x, p.z, len);
            let x = len - major;
            let l2 = (x * x + p.y * p.y).sqrt();
            let mut phi = (-x / l2).clamp(-1.0, 1.0).acos();
            if p.y > 0.0 {
                phi = std::f64::consts::TAU - phi;
            }
            u = -theta * w;
            v = phi / std::f64::consts::TAU * h;
        }
        MapType::Angular => {
            let len = p.length();
            if len == 0.0 {
                return None;
            }
            let d = p / len;
            let r = if d.x == 0.0 && d.y == 0.0 {
                0.0
            } else {
                d.z.clamp(-1.0, 1.0).acos() / std::f64::consts::PI / (d.x * d.x + d.y * d.y).sqrt()
            };
            u = (d.x * r + 1.0) / 2.0 * iw;
            v = (d.y * r + 1.0) / 2.0 * ih;
        }
    }
    // `offset` moves the image by a fraction of its size (POV-Ray adds `-offset·size + EPSILON`).
    let x = u + (-im.offset.x * iw + EPSILON);
    let y = v + (-im.offset.y * ih + EPSILON);
    if !(x.is_finite() && y.is_finite()) {
        return None;
    }
    if im.once && (x >= iw || y >= ih || x < 0.0 || y < 0.0) {
        return None;
    }
    // Images are stored top row first; pattern v grows upwards.
    Some((wrap(x, iw), wrap(-y, ih)))
}

/// One texel (clamped for `once` images, wrapped otherwise) and its palette index.
fn texel(im: &ImageMap, x: f64, y: f64) -> (Color, Option<u8>) {
    let (w, h) = (im.image.width as usize, im.image.height as usize);
    let pick = |c: f64, n: usize| -> usize {
        if im.once {
            if c < 0.0 {
                0
            } else if c >= n as f64 {
                n - 1
            } else {
                c as usize
            }
        } else {
            (wrap(c, n as f64) as usize).min(n - 1)
        }
    };
    let (ix, iy) = (pick(x, w), pick(y, h));
    let k = iy * w + ix;
    match &im.image.texels {
        Texels::Direct(t) => {
            let mut c = t.get(k).copied().unwrap_or(Color::BLACK);
            // POV-Ray 3.7 adds `filter all`/`transmit all` to each texel of a non-palette image.
            c.f += im.filter_all;
            c.t += im.transmit_all;
            (c, None)
        }
        Texels::Indexed { indices, palette } => {
            let i = indices.get(k).copied().unwrap_or(0);
            let pal = im.palette.as_deref().unwrap_or(palette);
            (
                pal.get(i as usize).copied().unwrap_or(Color::BLACK),
                Some(i),
            )
        }
    }
}

/// The (interpolated) colour at texel coordinates, and the (interpolated) palette index.
pub fn colour_at(im: &ImageMap, x: f64, y: f64) -> (Color, Option<f64>) {
    match im.interpolate {
        Interpolation::None => {
            let (c, i) = texel(im, x, y);
            (c, i.map(f64::from))
        }
        Interpolation::Bicubic => {
            let (x, y) = (x + 0.5, y + 0.5);
            let (ix, iy) = (x.trunc(), y.trunc());
            let fx = cubic_weights(x);
            let fy = cubic_weights(y);
            let mut c = Color::rgbft(0.0, 0.0, 0.0, 0.0, 0.0);
            let mut index = 0.0;
            let mut indexed = true;
            for (i, wx) in fx.iter().enumerate() {
                for (j, wy) in fy.iter().enumerate() {
                    let (t, k) = texel(im, ix + i as f64 - 2.0, iy + j as f64 - 2.0);
                    let w = wx * wy;
                    c = c + t * w;
                    match k {
                        Some(k) => index += f64::from(k) * w,
                        None => indexed = false,
                    }
                }
            }
            (c, indexed.then_some(index.trunc()))
        }
        Interpolation::Bilinear | Interpolation::NormalizedDistance => {
            let (x, y) = (x + 0.5, y + 0.5);
            let (ix, iy) = (x.trunc(), y.trunc());
            let (p, q) = (x - ix, y - iy);
            let corners = [
                (ix, iy),
                (ix - 1.0, iy),
                (ix, iy - 1.0),
                (ix - 1.0, iy - 1.0),
            ];
            let weights = if im.interpolate == Interpolation::Bilinear {
                [p * q, (1.0 - p) * q, p * (1.0 - q), (1.0 - p) * (1.0 - q)]
            } else {
                let sq = |a: f64, b: f64| a * a + b * b;
                let w = [
                    1.0 / sq(1.0 - p, 1.0 - q),
                    1.0 / sq(p, 1.0 - q),
                    1.0 / sq(1.0 - p, q),
                    1.0 / sq(p, q),
                ];
                let sum: f64 = w.iter().sum();
                if sum.is_finite() && sum > 0.0 {
                    w.map(|v| v / sum)
                } else {
                    // Exactly on a texel centre: that texel alone.
                    w.map(|v| if v.is_infinite() { 1.0 } else { 0.0 })
                }
            };
            let mut c = Color::rgbft(0.0, 0.0, 0.0, 0.0, 0.0);
            let mut index = 0.0;
            let mut indexed = true;
            for ((cx, cy), w) in corners.into_iter().zip(weights) {
                let (t, k) = texel(im, cx, cy);
                c = c + t * w;
                match k {
                    Some(k) => index += f64::from(k) * w,
                    None => indexed = false,
                }
            }
            (c, indexed.then_some(index.trunc()))
        }
    }
}

/// Catmull-Rom weights of the four texels around `x` (POV-Ray 3.8's bicubic interpolation).
fn cubic_weights(x: f64) -> [f64; 4] {
    let p = x - x.trunc();
    let q = 1.0 - p;
    [
        -0.5 * p * q * q,
        0.5 * q * (q * (3.0 * p + 1.0) + 1.0),
        0.5 * p * (p * (3.0 * q + 1.0) + 1.0),
        -0.5 * q * p * p,
    ]
}

/// Whether an `image_map` can give filter or transmit somewhere (alpha, `once`, `filter`/`transmit`).
pub fn may_be_transparent(im: &ImageMap) -> bool {
    let pal = im.palette.as_deref().or(im.image.palette());
    im.once
        || im.image.has_alpha
        || im.filter_all != 0.0
        || im.transmit_all != 0.0
        || pal.is_some_and(|p| p.iter().any(|c| c.f != 0.0 || c.t != 0.0))
}

/// The `image_map` colour at pattern point `p`.
pub fn image_color(im: &ImageMap, p: DVec3) -> Color {
    match map_pos(im, p) {
        None => CLEAR,
        Some((x, y)) => {
            let c = colour_at(im, x, y).0;
            if im.premultiplied && im.image.has_alpha {
                // POV-Ray 3.7: the (interpolated) premultiplied colour divided by its alpha, in
                // its `float` colours.
                let a = (1.0 - c.t) as f32;
                if f64::from(a) > 1.0e-10 {
                    let div = |v: f64| f64::from(v as f32 / a);
                    return Color {
                        r: div(c.r),
                        g: div(c.g),
                        b: div(c.b),
                        ..c
                    };
                }
            }
            c
        }
    }
}

/// POV-Ray's `material_map` lookup: the texel's palette index (for a true-colour image its red
/// channel times 255, truncated, read as POV-Ray's `float` colours), wrapped into `n` materials the
/// way POV-Ray does (`m > n` becomes `m % n`, `m = n` the last one); 0 off a `once` image.
pub fn material_index(im: &ImageMap, p: DVec3, n: u32) -> u32 {
    let Some((x, y)) = map_pos(im, p) else {
        return 0;
    };
    let (c, index) = colour_at(im, x, y);
    let m = match index {
        Some(i) => i.max(0.0) as u32,
        None => ((c.r as f32) as f64 * 255.0).max(0.0) as u32,
    };
    let n = n.max(1);
    if m > n { m % n } else { m.min(n - 1) }
}

/// The `image_pattern` value at pattern point `p`, in `[0, 1]` (a `material_map`'s: the index of
/// its texture).
pub fn image_value(im: &ImageMap, p: DVec3) -> f64 {
    if let Some(n) = im.materials {
        return f64::from(material_index(im, p, n));
    }
    let Some((x, y)) = map_pos(im, p) else {
        return 0.0;
    };
    let (c, index) = colour_at(im, x, y);
    let v = match index {
        Some(i) if !im.use_color => i / 255.0,
        _ if im.use_alpha => {
            if im.image.has_alpha {
                c.t
            } else {
                c.r
            }
        }
        _ => c.gray(),
    };
    v.clamp(0.0, 1.0)
}

/// A `bump_map`'s perturbed normal for the pattern-space normal `n` at pattern point `p`
/// (POV-Ray's `bump_map`: three texel heights span a small surface, tilted into `n`'s frame).
pub fn bump_normal(im: &ImageMap, p: DVec3, n: DVec3, amount: f64) -> DVec3 {
    let Some((x, y)) = map_pos(im, p) else {
        return n;
    };
    let (iw, ih) = (im.image.width as f64, im.image.height as f64);
    let fold = |c: f64, lim: f64| {
        if c < 0.0 {
            c + lim
        } else if c >= lim {
            c - lim
        } else {
            c
        }
    };
    let (c1, i1) = colour_at(im, x, y);
    let (x2, y2) = (fold(x - 1.0, iw), fold(y + 1.0, ih));
    let (c2, i2) = colour_at(im, x2, y2);
    let x3 = fold(x2 + 2.0, iw);
    let (c3, i3) = colour_at(im, x3, y2);
    let heights = match (i1, i2, i3) {
        (Some(a), Some(b), Some(c)) if !im.use_color => [a, b, c],
        _ => [c1.gray(), c2.gray(), c3.gray()],
    };
    let p1 = DVec3::new(0.0, amount * heights[0], 0.0);
    let p2 = DVec3::new(-1.0, amount * heights[1], 1.0);
    let p3 = DVec3::new(1.0, amount * heights[2], 1.0);
    let bump = (p3 - p2).cross(p1 - p2).normalize_or_zero();
    let mut yp = n;
    let mut xp = yp.cross(DVec3::Y);
    let mut len = xp.length();
    if len < EPSILON {
        yp = if (n.y - 1.0).abs() < EPSILON {
            DVec3::Y
        } else {
            -DVec3::Y
        };
        xp = DVec3::X;
        len = 1.0;
    }
    xp /= len;
    let zp = xp.cross(yp).normalize_or_zero();
    xp * bump.x + yp * bump.y - zp * bump.z
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::desc::ImageData;

    fn image(w: u32, h: u32, f: impl Fn(u32, u32) -> f64) -> ImageMap {
        let texels = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| {
                let v = f(x, y);
                Color::rgb(v, v, v)
            })
            .collect();
        ImageMap::with_defaults(Arc::new(ImageData {
            width: w,
            height: h,
            texels: Texels::Direct(texels),
            has_alpha: false,
        }))
    }

    #[test]
    fn planar_map_puts_the_top_row_at_y_one() {
        // Row 0 (top) is white, row 1 black.
        let im = image(2, 2, |_, y| if y == 0 { 1.0 } else { 0.0 });
        assert_eq!(image_color(&im, DVec3::new(0.3, 0.75, 0.0)).r, 1.0);
        assert_eq!(image_color(&im, DVec3::new(0.3, 0.25, 0.0)).r, 0.0);
        // Repeats with period 1.
        assert_eq!(image_color(&im, DVec3::new(5.3, -0.25, 0.0)).r, 1.0);
    }

    #[test]
    fn once_leaves_clear_outside() {
        let mut im = image(2, 2, |_, _| 0.5);
        im.once = true;
        assert_eq!(image_color(&im, DVec3::new(1.5, 0.5, 0.0)), CLEAR);
        assert_eq!(image_color(&im, DVec3::new(0.5, 0.5, 0.0)).r, 0.5);
    }

    #[test]
    fn bilinear_blends_neighbours() {
        let mut im = image(2, 1, |x, _| x as f64);
        im.interpolate = Interpolation::Bilinear;
        // Halfway between the two texel centres (x = 0.5 of the unit square) is their mean.
        let c = image_color(&im, DVec3::new(0.5, 0.5, 0.0));
        assert!((c.r - 0.5).abs() < 1e-6, "{c:?}");
    }

    #[test]
    fn flat_bump_map_keeps_the_normal() {
        let im = image(4, 4, |_, _| 0.3);
        let n = DVec3::new(0.0, 0.0, -1.0);
        let out = bump_normal(&im, DVec3::new(0.2, 0.2, 0.0), n, 1.0);
        assert!((out - n).length() < 1e-9, "{out:?}");
    }
}
