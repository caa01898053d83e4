//! Anti-aliasing: POV-Ray's sampling methods 1 and 2 over one render block (semantics reference §6).
//!
//! Each block is self-contained (method 1 traces its own helper row and column), so blocks can be
//! rendered in any order on any thread with identical results.

use super::PixelSampler;
use super::scene::GammaMode;
use crate::color::Color;

/// What the AA loops need, resolved from the options.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AaParams {
    pub threshold: f64,
    /// `Antialias_Depth`, ≥ 1.
    pub depth: u32,
    /// Jitter amount (0 = off).
    pub jitter: f64,
    /// Antialias gamma (≤ 0: no encoding).
    pub gamma: f64,
    /// Working gamma to decode before encoding (`None`: values are used as they are).
    pub working_gamma: Option<f64>,
}

impl AaParams {
    pub(crate) fn new(
        threshold: f64,
        depth: u32,
        jitter: f64,
        gamma: f64,
        mode: GammaMode,
    ) -> Self {
        AaParams {
            threshold,
            depth: depth.clamp(1, 9),
            jitter: jitter.clamp(0.0, 1.0),
            gamma,
            working_gamma: match mode {
                GammaMode::Off => None,
                GammaMode::Assumed(g) => Some(g),
            },
        }
    }

    /// One channel encoded for the colour difference.
    fn encode(&self, v: f64) -> f64 {
        let v = match self.working_gamma {
            Some(g) if g > 0.0 && g != 1.0 => v.max(0.0).powf(g),
            _ => v,
        };
        if self.gamma > 0.0 {
            v.max(0.0).powf(1.0 / self.gamma)
        } else {
            v
        }
    }

    /// L1 distance of the encoded rgb plus the transmit difference.
    pub(crate) fn distance(&self, a: &Color, b: &Color) -> f64 {
        (self.encode(a.r) - self.encode(b.r)).abs()
            + (self.encode(a.g) - self.encode(b.g)).abs()
            + (self.encode(a.b) - self.encode(b.b)).abs()
            + (a.t - b.t).abs()
    }

    fn differ(&self, a: &Color, b: &Color) -> bool {
        self.distance(a, b) >= self.threshold
    }
}

/// A deterministic pseudo-random offset in `[-0.5, 0.5)` for an integer sample key (tests).
#[cfg(test)]
pub(crate) fn hash_jitter(a: i64, b: i64, salt: u64) -> f64 {
    let mut h = (a as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (b as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ salt.wrapping_mul(0x1656_67B1_9E37_79F9);
    h ^= h >> 31;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 27;
    h = h.wrapping_mul(0x94D0_49BB_1331_11EB);
    h ^= h >> 33;
    (h >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

/// POV-Ray 3.7's jitter table: 256 offsets in `[-0.5, 0.5)`, a scrambled stratification of the
/// interval in steps of 1/512 (rebuilt here from its structure, see [`jitter_entry`]).
fn jitter_table() -> &'static [f64; 256] {
    static TABLE: std::sync::OnceLock<[f64; 256]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|i| jitter_entry(i as u32)))
}

/// Entry `i` of POV-Ray's jitter table. The table orders the 9-bit numerators `k` (value
/// `k / 512 − 0.5`) by a Gray code: `m` is the Gray code of `i` with bit 7 flipped for an odd
/// number of set bits in `i`, and `k = 2m + (bits 1, 3, 5 and 7 of m, exclusive-or'ed)`. Half of
/// the entries carry an extra 2⁻¹⁵ (those where bit 8 of `k` differs from bit 7 of `i`). The
/// values were printed with six decimals (halves away from zero) and read as single precision;
/// this reproduces all 256 to the bit.
fn jitter_entry(i: u32) -> f64 {
    let parity = |v: u32| v.count_ones() & 1;
    let m = ((i ^ (i >> 1)) ^ (parity(i) << 7)) & 0xff;
    let k = 2 * m + (((m >> 1) ^ (m >> 3) ^ (m >> 5) ^ (m >> 7)) & 1);
    let extra = ((k >> 8) ^ (i >> 7)) & 1;
    let v = f64::from(k) / 512.0 - 0.5 + f64::from(extra) / 32768.0;
    let printed = (v * 1e6).round() / 1e6;
    f64::from(printed as f32)
}

/// POV-Ray's `Jitter2d` for a real position: two table entries picked through the noise hash
/// table from the position scaled by the primes 1021 and 1019 (truncated towards zero, as C's
/// conversion does), so the same position always gets the same offsets in `[-0.5, 0.5)`.
pub(crate) fn povray_jitter2d(x: f64, y: f64) -> (f64, f64) {
    use crate::pattern::noise::hash_table_entry;
    let t = jitter_table();
    let pick = |a: f64, b: f64| {
        let h = i32::from(hash_table_entry(a as i32));
        t[usize::from(hash_table_entry(h ^ b as i32) & 0xff)]
    };
    (pick(x * 1021.0, y * 1019.0), pick(x * 1019.0, y * 1021.0))
}

/// Jitter pair of an anti-aliasing sub-sample keyed by its unjittered offset position (POV-Ray
/// keys it by `x + xx, y + yy`; shared positions get the same jitter).
fn jitter2d(x: f64, y: f64) -> (f64, f64) {
    povray_jitter2d(x, y)
}

/// Method 1 over the block at full-frame pixel `(bx, by)`, `w × h` pixels; row-major colours.
pub(crate) fn block_m1(
    s: &PixelSampler,
    aa: &AaParams,
    bx: i64,
    by: i64,
    w: usize,
    h: usize,
) -> Vec<Color> {
    // Grid with one helper column on the left and one helper row on top.
    let gw = w + 1;
    let mut col = vec![Color::default(); gw * (h + 1)];
    let mut done = vec![false; gw * (h + 1)];
    let idx = |i: usize, j: usize| j * gw + i;
    let centre = |x: i64, y: i64| s.sample(x as f64 + 0.5, y as f64 + 0.5);
    for i in 0..w {
        col[idx(i + 1, 0)] = centre(bx + i as i64, by - 1);
        done[idx(i + 1, 0)] = true;
    }
    let jitter_scale = aa.jitter / aa.depth as f64;
    for j in 0..h {
        let y = by + j as i64;
        col[idx(0, j + 1)] = centre(bx - 1, y);
        done[idx(0, j + 1)] = true;
        for i in 0..w {
            let x = bx + i as i64;
            let (cur, left, top) = (idx(i + 1, j + 1), idx(i, j + 1), idx(i + 1, j));
            col[cur] = centre(x, y);
            let left_diff = aa.differ(&col[left], &col[cur]);
            let top_diff = aa.differ(&col[top], &col[cur]);
            if left_diff && !done[left] {
                col[left] = supersample(s, aa, jitter_scale, x - 1, y, col[left]);
                done[left] = true;
            }
            if top_diff && !done[top] {
                col[top] = supersample(s, aa, jitter_scale, x, y - 1, col[top]);
                done[top] = true;
            }
            if left_diff || top_diff {
                col[cur] = supersample(s, aa, jitter_scale, x, y, col[cur]);
                done[cur] = true;
            }
        }
    }
    let mut out = Vec::with_capacity(w * h);
    for j in 0..h {
        out.extend_from_slice(&col[idx(1, j + 1)..idx(1, j + 1) + w]);
    }
    out
}

/// `depth²` sub-samples of pixel `(x, y)` averaged with its centre sample (÷ depth² + 1).
fn supersample(
    s: &PixelSampler,
    aa: &AaParams,
    jitter_scale: f64,
    x: i64,
    y: i64,
    centre: Color,
) -> Color {
    let n = aa.depth;
    let step = 1.0 / n as f64;
    let range = 0.5 - step * 0.5;
    let (xf, yf) = (x as f64, y as f64);
    let mut sum = centre;
    // Offsets accumulated like POV-Ray's loop so positions agree to the last bit.
    let mut yy = -range;
    for _ in 0..n {
        let mut xx = -range;
        for _ in 0..n {
            let (mut px, mut py) = (xf + 0.5 + xx, yf + 0.5 + yy);
            if jitter_scale > 0.0 {
                let (jx, jy) = jitter2d(xf + xx, yf + yy);
                px += jx * jitter_scale;
                py += jy * jitter_scale;
            }
            sum = sum + s.sample(px, py);
            xx += step;
        }
        yy += step;
    }
    sum / (n * n + 1) as f64
}

/// Method 2 over the block at `(bx, by)`, `w × h` pixels; row-major colours.
pub(crate) fn block_m2(
    s: &PixelSampler,
    aa: &AaParams,
    bx: i64,
    by: i64,
    w: usize,
    h: usize,
) -> Vec<Color> {
    let gw = w + 1;
    let mut corners = Vec::with_capacity(gw * (h + 1));
    for j in 0..=h {
        for i in 0..=w {
            corners.push(s.sample((bx + i as i64) as f64, (by + j as i64) as f64));
        }
    }
    let sub = 1usize << aa.depth;
    let jitter_scale = aa.jitter / ((1u64 << aa.depth) + 1) as f64;
    let mut buf = SubBuffer {
        size: sub + 1,
        samples: vec![None; (sub + 1) * (sub + 1)],
    };
    let mut out = Vec::with_capacity(w * h);
    for j in 0..h {
        for i in 0..w {
            buf.samples.iter_mut().for_each(|c| *c = None);
            buf.set(0, 0, corners[j * gw + i]);
            buf.set(0, sub, corners[(j + 1) * gw + i]);
            buf.set(sub, 0, corners[j * gw + i + 1]);
            buf.set(sub, sub, corners[(j + 1) * gw + i + 1]);
            let (x, y) = ((bx + i as i64) as f64, (by + j as i64) as f64);
            let level = aa.depth as i32 - 1;
            let c = subdivide(s, aa, jitter_scale, x, y, 0.5, (0, 0), sub, &mut buf, level);
            out.push(c);
        }
    }
    out
}

/// The sub-sample grid of one pixel for method 2.
struct SubBuffer {
    size: usize,
    samples: Vec<Option<Color>>,
}

impl SubBuffer {
    fn get(&self, u: usize, v: usize) -> Option<Color> {
        self.samples[v * self.size + u]
    }
    fn set(&mut self, u: usize, v: usize, c: Color) {
        self.samples[v * self.size + u] = Some(c);
    }
}

/// One square of method 2: `(x, y)` is the pixel-space position whose centre sample is at
/// `(x + 0.5, y + 0.5)`, `d` the half size, `(bu, bv)` / `step` its place in the buffer.
#[allow(clippy::too_many_arguments)]
fn subdivide(
    s: &PixelSampler,
    aa: &AaParams,
    jitter_scale: f64,
    x: f64,
    y: f64,
    d: f64,
    (bu, bv): (usize, usize),
    step: usize,
    buf: &mut SubBuffer,
    level: i32,
) -> Color {
    let get = |buf: &SubBuffer, u, v| buf.get(u, v).unwrap_or_default();
    let c00 = get(buf, bu, bv);
    let c02 = get(buf, bu, bv + step);
    let c20 = get(buf, bu + step, bv);
    let c22 = get(buf, bu + step, bv + step);
    let split = level > 0
        && step >= 2
        && (aa.differ(&c00, &c02)
            || aa.differ(&c00, &c20)
            || aa.differ(&c00, &c22)
            || aa.differ(&c02, &c20)
            || aa.differ(&c02, &c22)
            || aa.differ(&c20, &c22));
    if !split {
        return (c00 + c02 + c20 + c22) / 4.0;
    }
    let half = step / 2;
    let fill = |buf: &mut SubBuffer, u: usize, v: usize, dx: f64, dy: f64| {
        if buf.get(u, v).is_none() {
            let (mut px, mut py) = (x + 0.5 + dx, y + 0.5 + dy);
            if jitter_scale > 0.0 {
                let (jx, jy) = jitter2d(x + dx, y + dy);
                px += jx * jitter_scale;
                py += jy * jitter_scale;
            }
            buf.set(u, v, s.sample(px, py));
        }
    };
    fill(buf, bu, bv + half, -d, 0.0);
    fill(buf, bu + half, bv, 0.0, -d);
    fill(buf, bu + step, bv + half, d, 0.0);
    fill(buf, bu + half, bv + step, 0.0, d);
    fill(buf, bu + half, bv + half, 0.0, 0.0);
    let d2 = d * 0.5;
    let a = subdivide(
        s,
        aa,
        jitter_scale,
        x - d2,
        y - d2,
        d2,
        (bu, bv),
        half,
        buf,
        level - 1,
    );
    let b = subdivide(
        s,
        aa,
        jitter_scale,
        x - d2,
        y + d2,
        d2,
        (bu, bv + half),
        half,
        buf,
        level - 1,
    );
    let c = subdivide(
        s,
        aa,
        jitter_scale,
        x + d2,
        y - d2,
        d2,
        (bu + half, bv),
        half,
        buf,
        level - 1,
    );
    let e = subdivide(
        s,
        aa,
        jitter_scale,
        x + d2,
        y + d2,
        d2,
        (bu + half, bv + half),
        half,
        buf,
        level - 1,
    );
    (a + b + c + e) / 4.0
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use crate::color::Color;
    use crate::desc;
    use crate::render::tests::{finish, lowered, object, scene37, texture};
    use crate::render::{AntialiasOptions, RenderOptions, render};

    /// An orthographic view of a white box (ambient 1) on black: image x from 0 to `w` in world
    /// units (1 unit = 1 pixel), the box covering x < `edge`.
    fn edge_scene(w: u32, edge: f64) -> crate::render::Scene {
        let mut d = scene37();
        d.global.ambient_light = DVec3::ONE;
        d.background = Some(Color::rgb(0.0, 0.0, 0.0));
        let fin = finish(|f| {
            f.ambient = DVec3::ONE;
            f.diffuse = 0.0;
        });
        d.objects.push(object(
            desc::Shape::Box {
                min: DVec3::new(-1000.0, -1000.0, 0.0),
                max: DVec3::new(edge, 1000.0, 1.0),
            },
            Some(texture(Color::WHITE, fin)),
        ));
        d.camera = desc::Camera {
            kind: desc::CameraKind::Orthographic,
            location: DVec3::new(w as f64 / 2.0, 0.0, -10.0),
            direction: DVec3::Z,
            right: DVec3::X * w as f64,
            up: DVec3::Y * 4.0,
            ..desc::Camera::default()
        };
        lowered(&d)
    }

    fn row(scene: &crate::render::Scene, w: u32, method: u32, depth: u32, jitter: f64) -> Vec<f32> {
        let mut o = RenderOptions::new(w, 4);
        o.antialias = AntialiasOptions {
            threshold: Some(0.3),
            depth,
            jitter,
            method,
            gamma: 2.5,
        };
        let img = render(scene, &o);
        (0..w).map(|x| img.get(x, 1)[0]).collect()
    }

    /// Values measured with POV-Ray 3.7 (semantics reference §6.3, §6.4): an edge at 40 % of a pixel.
    #[test]
    fn edge_values_match_povray() {
        let s = edge_scene(10, 5.4);
        let close = |a: f32, b: f64| (a as f64 - b).abs() < 1e-6;
        for (depth, want) in [(3, 0.3), (2, 0.4), (4, 8.0 / 17.0)] {
            let r = row(&s, 10, 1, depth, 0.0);
            assert!(close(r[5], want), "m1 depth {depth}: {}", r[5]);
            assert!(close(r[4], 1.0) && close(r[6], 0.0), "{r:?}");
        }
        for (depth, want) in [(1, 0.5), (2, 0.25), (3, 0.375)] {
            let r = row(&s, 10, 2, depth, 0.0);
            assert!(close(r[5], want), "m2 depth {depth}: {}", r[5]);
        }
    }

    /// A pixel in a block's last column is only compared with its right neighbour from the next
    /// block, where it is a helper sample: it keeps its centre value (POV-Ray 3.7 does the same).
    #[test]
    fn method1_block_boundary() {
        let inside = edge_scene(40, 5.7);
        assert!((row(&inside, 40, 1, 3, 0.0)[5] - 0.7).abs() < 1e-6);
        let boundary = edge_scene(40, 31.7);
        assert_eq!(row(&boundary, 40, 1, 3, 0.0)[31], 1.0);
    }

    #[test]
    fn jitter_is_deterministic_across_threads() {
        let s = edge_scene(70, 40.3);
        let mut o = RenderOptions::new(70, 40);
        o.antialias.threshold = Some(0.1);
        for method in [1, 2] {
            o.antialias.method = method;
            o.threads = Some(1);
            let a = render(&s, &o);
            o.threads = Some(3);
            let b = render(&s, &o);
            assert_eq!(a.pixels, b.pixels);
            // Jitter moves edge samples.
            o.antialias.jitter = 0.0;
            let c = render(&s, &o);
            o.antialias.jitter = 1.0;
            assert_ne!(a.pixels, c.pixels, "method {method}");
        }
    }

    /// Entries of POV-Ray 3.7's jitter table (`source/core/math/jitter.cpp`, as single precision),
    /// and its structure: one entry in each 1/256 of the interval.
    #[test]
    fn jitter_table_is_povrays() {
        let t = super::jitter_table();
        for (i, v) in [
            (0, -0.5f32),
            (1, 0.005890),
            (3, -0.490234),
            (20, -0.382813),
            (127, 0.251984),
            (128, -0.249969),
            (129, 0.255859),
            (200, -0.328094),
            (252, 0.007813),
            (255, 0.001953),
        ] {
            assert_eq!(t[i], f64::from(v), "entry {i}");
        }
        // Numerators k of k/512 (to the table's six decimals), halved: one per 1/256.
        let mut cells: Vec<i64> = t
            .iter()
            .map(|v| ((v + 0.5) * 512.0).round() as i64 / 2)
            .collect();
        cells.sort_unstable();
        assert_eq!(cells, (0..256).collect::<Vec<_>>());
    }

    /// `Jitter2d` picks entries through the noise hash table: the same position gives the same
    /// pair, the two offsets of a pair differ, and positions spread over the whole table.
    #[test]
    fn povray_jitter2d_is_a_table_lookup() {
        let t = super::jitter_table();
        let mut seen = std::collections::HashSet::new();
        for i in 0..400 {
            let (x, y) = (f64::from(i) * 0.37 - 40.0, f64::from(i % 17) * 1.3);
            let (a, b) = super::povray_jitter2d(x, y);
            assert_eq!((a, b), super::povray_jitter2d(x, y));
            assert!(t.contains(&a) && t.contains(&b));
            seen.insert(a.to_bits());
        }
        assert!(seen.len() > 150, "{}", seen.len());
    }

    #[test]
    fn hash_jitter_range() {
        let mut sum = 0.0;
        for i in 0..1000 {
            let j = super::hash_jitter(i, -i * 7, 3);
            assert!((-0.5..0.5).contains(&j));
            sum += j;
        }
        assert!((sum / 1000.0).abs() < 0.05);
    }
}
