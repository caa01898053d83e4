//! A sampling mode beyond POV-Ray: Owen-scrambled Sobol samples (Burley 2020, the `sobol_burley`
//! crate) per pixel, with adaptive stopping at a target error.
//!
//! Sample `i` of a pixel takes one 4-D point of the pixel's scrambled Sobol sequence for the image
//! position (dimensions 0, 1) and the lens (dimensions 2, 3), so pixel and lens are stratified
//! jointly; each area light `k` takes a 2-D point from a sequence of its own, whose seed mixes the
//! pixel's seed with `k` (the seed shuffles the sample order too, which decorrelates the lights
//! from each other and from pixel and lens while each stays a (0, 2) sequence). Seeds come from the
//! pixel position alone, so images do not depend on threads.
//!
//! Adaptive stopping ([`Stopping`]): the samples taken so far are split into [`BLOCKS`]
//! consecutive blocks of equal power-of-two size (each block is itself a scrambled net), and the
//! spread of the block means gives the standard error of the pixel's mean. That error is taken
//! to display space (gamma 2.2, through the slope over ± one standard error) and the pixel stops
//! once that error divided by the [`STOP_POWER`]th power of its sample count is below a threshold
//! derived from the target; checks come after 8, 16, 32, … samples. The threshold is calibrated
//! so that the image's FLIP against a converged reference comes out near the target (see
//! [`threshold_for`]).
//!
//! Why that power (session 7): the image error is a mean of per-pixel FLIP values, a pixel's
//! error `e(n)` falls as a power of `n`, and FLIP grows more slowly than the error (it is a
//! concave perceptual function of it), so the sample that gains most is not in the noisiest
//! pixel. Stopping at the same `e/n^p` gives `n ∝ σ^(1/(p + ½))` for independent samples: `p = 0`
//! (the same error everywhere, session 4) spends the budget on the noisiest pixels, `p = 1`
//! (session 5) less so, and larger `p` flattens the allocation further; all of them still stop
//! flat pixels at the first check. Measured on the three `bench-sampling` scenes at 160x120 (FLIP
//! against the 4096-sample reference, the mean over seeds 0-2): on the focal-blur scene `p = 1`
//! gave 0.0246, 0.0188, 0.0156 at 11.4, 19.7, 33.1 samples per pixel, `p = 4` 0.0208, 0.0176,
//! 0.0150 at 14.7, 19.5, 32.1 (`p` = 3 and 5 were about as good, 1.5, 2 and 8 worse; fixed 16
//! samples give 0.0212); on the combined scene `p = 4` gave 0.0188 at 20.5 where `p = 1` gave
//! 0.0200 at 20.6, on the area light 0.0112 at 17.6 against 0.0124 at 15.6. That is 4-7 % lower
//! FLIP at the same mean count, or about 12 % fewer samples for the same FLIP (17 instead of 19
//! for FLIP 0.0191 on the focal-blur scene). Tried and dropped: a first check after 4 samples
//! (FLIP 0.0188 instead of 0.0176 for 2.5 % fewer samples: four alike samples are too often a
//! thin feature missed), and two or four area-light points per camera sample (FLIP 5-8 % lower
//! for 23-70 % more cost per sample: the area scene's error is mostly in edges and texture, not
//! in the penumbrae).

use glam::DVec2;
use sobol_burley::parts::Int4;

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

/// Samples before the first stopping test. With 8 the blocks hold one sample each, and the
/// spread of independent-looking samples overestimates a stratified mean's error, which errs on
/// the side of more samples; flat pixels (every sample alike) stop here.
const MIN_ADAPTIVE: u32 = 8;
/// Blocks whose means estimate the error (a power of two).
pub const BLOCKS: usize = 8;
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
    // One 4-D evaluation (SIMD) costs about what one dimension does; two dimensions are used.
    let u = Sequence4::new(light_seed(seed, k)).point(i);
    DVec2::new(f64::from(u[0]), f64::from(u[1]))
}

/// The first four dimensions of one seeded Owen-scrambled Sobol sequence: the points of
/// `sobol_burley::sample_4d(i, 0, seed)`, bit for bit, at less cost.
///
/// `sample_4d` hashes the seed into the index shuffle and the four lanes' scrambles at every call
/// and multiplies the (shuffled, bit-reversed) index into the direction vectors bit by bit, about
/// eight table rows a point. Here the hashes are made once per sequence and the direction
/// vectors are combined by two byte tables (the index has 16 bits): the same integers reach the
/// crate's own scramble, bit reversal and conversion, so the points are identical (a test
/// compares them).
#[derive(Debug, Clone, Copy)]
pub struct Sequence4 {
    index_scramble: u32,
    lanes: Int4,
}

impl PartialEq for Sequence4 {
    fn eq(&self, other: &Self) -> bool {
        let lanes = |q: &Sequence4| -> [u32; 4] { q.lanes.into() };
        self.index_scramble == other.index_scramble && lanes(self) == lanes(other)
    }
}

/// `XOR` of the direction vectors selected by each byte of the top two bytes of a bit-reversed
/// shuffled index: `TABLES[0][b]` for bits 31..24 (vectors 0..7), `TABLES[1][b]` for 23..16.
type Tables = [[[u32; 4]; 256]; 2];

fn tables() -> &'static Tables {
    static TABLES: std::sync::OnceLock<Box<Tables>> = std::sync::OnceLock::new();
    TABLES.get_or_init(|| {
        // Vector `m` is the product of the index with only bit `31 - m` set.
        let vector =
            |m: u32| -> [u32; 4] { sobol_burley::parts::sobol_int4_rev(1 << (31 - m), 0).into() };
        let mut t = Box::new([[[0u32; 4]; 256]; 2]);
        for (half, table) in t.iter_mut().enumerate() {
            for (b, row) in table.iter_mut().enumerate() {
                for bit in 0..8u32 {
                    if b & (0x80 >> bit) != 0 {
                        let v = vector(8 * half as u32 + bit);
                        for lane in 0..4 {
                            row[lane] ^= v[lane];
                        }
                    }
                }
            }
        }
        t
    })
}

impl Sequence4 {
    /// The sequence `sample_4d(·, 0, seed)`.
    pub fn new(seed: u32) -> Sequence4 {
        use sobol_burley::parts::{hash, hash_int4};
        // sample_4d's constants for dimension set 0.
        let s = seed.wrapping_mul(0x9c8f2d3b);
        let scramble = Int4::from([
            s ^ 0x912f69ba,
            s ^ 0x174f18ab,
            s ^ 0x691e72ca,
            s ^ 0xb40cc1b8,
        ]);
        Sequence4 {
            index_scramble: hash(seed ^ 0x79c68e4a),
            lanes: hash_int4(scramble),
        }
    }

    /// Point `i` (below 2¹⁶), in [0, 1)⁴.
    #[inline]
    pub fn point(&self, i: u32) -> [f32; 4] {
        use sobol_burley::parts::{owen_scramble_int4_rev, owen_scramble_rev};
        let s = owen_scramble_rev(i.reverse_bits(), self.index_scramble);
        let t = tables();
        let (a, b) = (
            &t[0][(s >> 24) as usize],
            &t[1][((s >> 16) & 0xff) as usize],
        );
        let v = Int4::from([a[0] ^ b[0], a[1] ^ b[1], a[2] ^ b[2], a[3] ^ b[3]]);
        owen_scramble_int4_rev(v, self.lanes)
            .reverse_bits()
            .to_f32_norm()
    }
}

/// Uniform point on the unit disc from `u` ∈ [0, 1)² (Shirley–Chiu concentric map, which keeps
/// the stratification of `u`; a polar map loses it and gave FLIP 5-9 % higher at 4-8 samples on
/// `bench-sampling`'s focal-blur scene).
pub fn concentric_disc(u: DVec2) -> DVec2 {
    let o = u * 2.0 - DVec2::ONE;
    if o == DVec2::ZERO {
        return DVec2::ZERO;
    }
    let q = std::f64::consts::FRAC_PI_4;
    // The angle is `q·(o.y/o.x)` in the first case and `π/2 − q·(o.x/o.y)` in the second; both
    // need sine and cosine of an angle within ±π/4 only.
    if o.x.abs() > o.y.abs() {
        let (s, c) = sin_cos_quarter(q * (o.y / o.x));
        DVec2::new(o.x * c, o.x * s)
    } else {
        let (s, c) = sin_cos_quarter(q * (o.x / o.y));
        DVec2::new(o.y * s, o.y * c)
    }
}

/// `(sin φ, cos φ)` for `|φ| ≤ π/4` from their Taylor series to the 15th and 16th power, whose
/// remainders there are below 5·10⁻¹⁷: a lens sample's sine and cosine took 185 instructions
/// in libm's `sincos`, 4 % of a focal-blur sample (callgrind), these take about 40.
fn sin_cos_quarter(phi: f64) -> (f64, f64) {
    let x2 = phi * phi;
    // 1/k! for the odd and even powers.
    const S: [f64; 8] = [
        1.0,
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
    ];
    const C: [f64; 9] = [
        1.0,
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
    ];
    let s = S.iter().rev().fold(0.0, |acc, &k| acc * x2 + k) * phi;
    let c = C.iter().rev().fold(0.0, |acc, &k| acc * x2 + k);
    (s, c)
}

/// Display encoding for the error estimate.
fn encode(v: f64) -> f64 {
    v.clamp(0.0, 1.0).powf(1.0 / 2.2)
}

/// Power of the sample count in the stopping rule (module docs).
pub const STOP_POWER: i32 = 4;

/// The per-pixel threshold on the display-encoded standard error divided by the [`STOP_POWER`]th
/// power of the sample count that gives an image FLIP of about `target` against a converged
/// reference.
///
/// Calibrated on the worst of the three `bench-sampling` scenes at 160x120 (area light, focal
/// blur, both with anti-aliasing), the combined scene, so that the image FLIP comes out at or
/// below the target on each (FLIP the mean over seeds 0-2): thresholds of 2.74e-6, 4.36e-7,
/// 6.93e-8, 1.39e-8 and 1.62e-9 gave FLIP 0.0236, 0.0220, 0.0188, 0.0158 and 0.0140 at 11.8,
/// 15.2, 20.5, 33.3 and 41.9 samples per pixel on average; this is their least-squares power law
/// in log–log. Image FLIP grows only as about the 0.08th power of the threshold (thresholds at
/// successive checkpoints differ by 2⁴ and most pixels stop at the first or second), so the
/// threshold falls steeply with the target and low targets cost many samples. Above a FLIP of
/// about 0.025 almost every pixel stops at its first check (8 samples).
pub fn threshold_for(target: f64) -> f64 {
    CALIBRATION_SCALE * target.max(0.0).powf(CALIBRATION_POWER)
}

/// The fit's slope (the combined scene's five points above).
const CALIBRATION_POWER: f64 = 13.08;
/// The fit's scale.
const CALIBRATION_SCALE: f64 = 3.31e15;

/// The block statistics of one pixel: sums over [`BLOCKS`] consecutive blocks of `block` samples
/// each (the last one partly filled while sampling).
#[derive(Debug, Clone)]
pub struct Stopping {
    sums: [Color; BLOCKS],
    block: u32,
}

impl Stopping {
    /// Empty statistics for checks from `MIN_ADAPTIVE` samples on.
    pub fn new() -> Stopping {
        Stopping {
            sums: [Color::default(); BLOCKS],
            block: MIN_ADAPTIVE / BLOCKS as u32,
        }
    }

    /// Adds sample `n` (0-based) of the pixel.
    pub fn add(&mut self, n: u32, c: Color) {
        let k = ((n / self.block) as usize).min(BLOCKS - 1);
        self.sums[k] = self.sums[k] + c;
    }

    /// Whether `n` samples is a checkpoint (`BLOCKS` full blocks).
    pub fn is_check(&self, n: u32) -> bool {
        n == self.block * BLOCKS as u32
    }

    /// The estimated display-space standard error of the mean at a checkpoint (largest over
    /// rgb and transmit); afterwards the blocks are merged pairwise, so that the next checkpoint
    /// (twice the samples) again has `BLOCKS` blocks.
    pub fn error_and_advance(&mut self) -> f64 {
        let b = f64::from(self.block);
        let k = BLOCKS as f64;
        let channel = |f: fn(&Color) -> f64, enc: bool| {
            let means: [f64; BLOCKS] = std::array::from_fn(|i| f(&self.sums[i]) / b);
            let m = means.iter().sum::<f64>() / k;
            let var = means.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (k - 1.0);
            let se = (var / k).sqrt();
            if enc {
                (encode(m + se) - encode(m - se)) * 0.5
            } else {
                se
            }
        };
        let err = channel(|c| c.r, true)
            .max(channel(|c| c.g, true))
            .max(channel(|c| c.b, true))
            .max(channel(|c| c.t, false));
        for i in 0..BLOCKS / 2 {
            self.sums[i] = self.sums[2 * i] + self.sums[2 * i + 1];
        }
        for s in &mut self.sums[BLOCKS / 2..] {
            *s = Color::default();
        }
        self.block *= 2;
        err
    }
}

impl Default for Stopping {
    fn default() -> Self {
        Stopping::new()
    }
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
    // Each light's sequence, made once for the pixel's samples.
    let sequences: smallvec::SmallVec<[Sequence4; 4]> = if area_lights {
        (0..s.tracer.scene.lights.len())
            .map(|k| Sequence4::new(light_seed(seed, k)))
            .collect()
    } else {
        smallvec::SmallVec::new()
    };
    let points = |index| {
        if area_lights {
            LightPoints::Sequences {
                index,
                sequences: &sequences,
            }
        } else {
            LightPoints::Grid
        }
    };
    let threshold = o.target_error.map(threshold_for);
    let mut stop = Stopping::new();
    let mut sum = Color::default();
    let mut n = 0u32;
    let sequence = Sequence4::new(seed);
    while n < max {
        let u = sequence.point(n);
        let (x, y) = (
            f64::from(px) + f64::from(u[0]),
            f64::from(py) + f64::from(u[1]),
        );
        let c = match (lens, camera.focal_blur.as_ref()) {
            (Some(r), Some(fb)) => {
                let d = concentric_disc(DVec2::new(f64::from(u[2]), f64::from(u[3]))) * r;
                let ray = camera.lens_ray(x, y, w, h, fb.lens_point(d));
                s.trace_lens_ray(&ray, points(n))
            }
            _ => {
                let ray = camera.ray(x, y, w, h);
                s.trace_camera_ray_with(&ray, true, points(n))
            }
        };
        sum = sum + c;
        if let Some(t) = threshold {
            stop.add(n, c);
            n += 1;
            if stop.is_check(n) && stop.error_and_advance() < t * f64::from(n).powi(STOP_POWER) {
                break;
            }
        } else {
            n += 1;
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

    /// The series agree with libm's sine and cosine to a few units in the last place over the
    /// whole range, and the map agrees with the textbook formula.
    #[test]
    fn sin_cos_quarter_is_accurate() {
        let q = std::f64::consts::FRAC_PI_4;
        for i in -1000..=1000 {
            let phi = q * f64::from(i) / 1000.0;
            let (s, c) = sin_cos_quarter(phi);
            assert!((s - phi.sin()).abs() < 4e-16, "{phi}: {s} {}", phi.sin());
            assert!((c - phi.cos()).abs() < 4e-16, "{phi}: {c} {}", phi.cos());
        }
        for i in 0..64 {
            let u = DVec2::new(f64::from(i % 8) / 8.0 + 0.03, f64::from(i / 8) / 8.0 + 0.07);
            let o = u * 2.0 - DVec2::ONE;
            let (r, t) = if o.x.abs() > o.y.abs() {
                (o.x, q * (o.y / o.x))
            } else {
                (o.y, 2.0 * q - q * (o.x / o.y))
            };
            let want = DVec2::new(r * t.cos(), r * t.sin());
            assert!((concentric_disc(u) - want).length() < 1e-15, "{u}");
        }
    }

    /// The fast sequence gives sobol_burley's points bit for bit, at every index and for seeds
    /// from pixels, lights and the extremes.
    #[test]
    fn sequence4_is_sample_4d() {
        let mut seeds: Vec<u32> = vec![0, 1, 7919, u32::MAX, 0x79c68e4a];
        seeds.extend((0..40).map(|k| pixel_seed(k * 37, k * 11 + 3)));
        seeds.extend((0..8).map(|k| light_seed(pixel_seed(5, 9), k)));
        for &seed in &seeds {
            let q = Sequence4::new(seed);
            let step = if seed == 7919 { 1 } else { 61 };
            for i in (0..MAX_SAMPLES).step_by(step) {
                let (a, b) = (q.point(i), sobol_burley::sample_4d(i, 0, seed));
                assert_eq!(
                    a.map(f32::to_bits),
                    b.map(f32::to_bits),
                    "seed {seed} index {i}"
                );
            }
        }
    }

    #[test]
    fn seeds_differ_per_pixel_and_light() {
        assert_ne!(pixel_seed(1, 2), pixel_seed(2, 1));
        assert_ne!(light_seed(5, 0), light_seed(5, 1));
        let a = light_point(3, pixel_seed(4, 4), 0);
        assert!((0.0..1.0).contains(&a.x) && (0.0..1.0).contains(&a.y));
    }

    /// Two area lights of one pixel get uncorrelated points (each light its own scrambled
    /// sequence), while each light's points stay stratified.
    #[test]
    fn lights_are_decorrelated() {
        let seed = pixel_seed(17, 23);
        let n = 1024;
        let (mut sab, mut sa, mut sb, mut saa, mut sbb) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..n {
            let (a, b) = (light_point(i, seed, 0).x, light_point(i, seed, 1).x);
            sab += a * b;
            sa += a;
            sb += b;
            saa += a * a;
            sbb += b * b;
        }
        let k = f64::from(n);
        let cov = sab / k - sa / k * sb / k;
        let corr = cov / ((saa / k - (sa / k).powi(2)) * (sbb / k - (sb / k).powi(2))).sqrt();
        assert!(corr.abs() < 0.1, "correlation {corr}");
        // Stratified: each of the 1024 intervals of width 1/1024 holds one x coordinate.
        let mut cells: Vec<u32> = (0..n)
            .map(|i| (light_point(i, seed, 1).x * k) as u32)
            .collect();
        cells.sort_unstable();
        assert_eq!(cells, (0..n).collect::<Vec<_>>());
    }

    /// The block estimate: zero for a constant pixel; for independent noise of standard deviation
    /// σ (in linear units around 0.5) about σ/√n, carried to display space by the slope there.
    #[test]
    fn block_error_estimate() {
        let mut st = Stopping::new();
        for n in 0..MIN_ADAPTIVE {
            st.add(n, Color::rgb(0.3, 0.3, 0.3));
        }
        assert!(st.is_check(MIN_ADAPTIVE));
        assert_eq!(st.error_and_advance(), 0.0);
        let mut errs = Vec::new();
        let trials = 200;
        for t in 0..trials {
            let mut st = Stopping::new();
            let mut n = 0;
            let mut e = 0.0;
            while n < 256 {
                let v = 0.5
                    + 0.1
                        * 3f64.sqrt()
                        * 2.0
                        * crate::render::sampling::hash_jitter(i64::from(n), t, 9);
                st.add(n, Color::rgb(v, v, v));
                n += 1;
                if st.is_check(n) {
                    e = st.error_and_advance();
                }
            }
            errs.push(e);
        }
        let mean = errs.iter().sum::<f64>() / f64::from(trials as u32);
        // σ = 0.1, n = 256: 0.00625 linear; slope of v^(1/2.2) at 0.5 is 0.661.
        let want = 0.1 / 16.0 * (1.0 / 2.2) * 0.5f64.powf(1.0 / 2.2 - 1.0);
        assert!((mean / want - 1.0).abs() < 0.15, "{mean} vs {want}");
    }

    /// The calibration passes between its measured points: target 0.02 lies between the
    /// thresholds that gave FLIP 0.0188 and 0.0220 on the combined scene, 0.015 between those
    /// that gave 0.0140 and 0.0158.
    #[test]
    fn threshold_calibration() {
        let t = threshold_for(0.02);
        assert!(6.93e-8 < t && t < 4.36e-7, "{t}");
        let t = threshold_for(0.015);
        assert!(1.62e-9 < t && t < 1.39e-8, "{t}");
        assert!(threshold_for(0.005) < threshold_for(0.01));
        assert_eq!(threshold_for(-1.0), 0.0);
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
