//! Focal blur with POV-Ray 3.7's semantics: its lens sample grid, its sub-pixel positions and its
//! confidence test for stopping early.
//!
//! POV-Ray (`TraceRayWithFocalBlur`) traces up to `blur_samples` rays per image sample. Sample `k`
//! starts at a fixed lens point `grid[k]` (a hexagonal grid when there are at least 7 samples,
//! completed by a Halton(2, 3) sequence on the disc), moved by a small jitter; the image position
//! is one of 16 × 16 sub-pixel cells picked by POV-Ray's noise hash table from a per-pixel seed.
//! After each group of samples the variance of the mean is compared against a threshold derived
//! from `variance` and `confidence` (chi-square quantiles), and the loop stops once every channel is
//! below it. The lens points lie in a disc of radius 0.5 that is scaled by `aperture / 2`, so the
//! effective lens radius is a quarter of the aperture.
//!
//! Jitter comes from POV-Ray's fixed jitter table, indexed as POV-Ray indexes it, so the lens and
//! sub-pixel positions are POV-Ray's (the Halton fill beyond 37 samples follows POV-Ray's rule).

use glam::{DVec2, DVec3};

use super::PixelSampler;
use super::area_light::LightPoints;
use super::ray::Aabb;
use super::sampling::povray_jitter2d;
use super::scene::{Geometry, Solid};
use super::shapes::Shape;
use crate::color::Color;

/// Sub-pixel grid (per axis) for the image position of blur samples.
const SUB_PIXEL_GRID: i32 = 16;

/// Focal blur, resolved at lowering.
#[derive(Debug, Clone, PartialEq)]
pub struct FocalBlur {
    /// Lens points in the disc of radius 0.5, one per sample.
    pub grid: Vec<DVec2>,
    /// Half-width of the square jitter added to each lens point (in grid units).
    pub max_jitter: f64,
    /// Variance thresholds after `k + 1` samples, computed on the first stopping test (only
    /// POV-Ray's focal blur loop reads them; for 300 samples they cost 21M instructions, more than
    /// a 40x30 render at one sample per pixel, callgrind).
    thresholds: Thresholds,
    /// Samples per group before the first stopping tests (later groups have 4).
    pub groups: &'static [u32],
    /// `blur_samples` minimum (the test is skipped below it).
    pub min_samples: u32,
    /// `aperture / 2`.
    pub radius: f64,
    /// Unit lens axes: perpendicular to `up` and `direction`, and to `direction` and `x_perp`.
    pub x_perp: DVec3,
    pub y_perp: DVec3,
    /// `focal distance / |direction|`: the unnormalised camera direction scaled by it reaches the
    /// focal plane.
    pub focal_scale: f64,
}

/// POV-Ray's variance thresholds from `variance` and `confidence` (chi-square quantiles), made
/// when first needed.
#[derive(Debug, Clone)]
struct Thresholds {
    samples: usize,
    confidence: f64,
    variance: f64,
    values: std::sync::OnceLock<Vec<f64>>,
}

impl PartialEq for Thresholds {
    /// Equal settings give equal thresholds, whether computed yet or not.
    fn eq(&self, other: &Self) -> bool {
        (self.samples, self.confidence, self.variance)
            == (other.samples, other.confidence, other.variance)
    }
}

/// Samples per group (stopping tests after each) for the 7-, 19- and 37-point hexagonal grids.
const HEX_GROUPS_7: &[u32] = &[7];
const HEX_GROUPS_19: &[u32] = &[7, 6, 6];
const HEX_GROUPS_37: &[u32] = &[7, 6, 6, 4, 4, 4, 4, 2];

impl FocalBlur {
    /// Focal blur for `aperture`, `(min, max)` samples, `confidence`, `variance`, the camera's
    /// final `direction` and `up` and the focal distance (along `direction`).
    pub fn new(
        aperture: f64,
        (min_samples, max_samples): (u32, u32),
        confidence: f64,
        variance: f64,
        direction: DVec3,
        up: DVec3,
        focal_distance: f64,
    ) -> FocalBlur {
        let n = max_samples.max(1) as usize;
        let (standard, groups, hex_spacing) = if n >= 37 {
            (hex_grid(3), HEX_GROUPS_37, Some(hex_step(3)))
        } else if n >= 19 {
            (hex_grid(2), HEX_GROUPS_19, Some(hex_step(2)))
        } else if n >= 7 {
            (hex_grid(1), HEX_GROUPS_7, Some(hex_step(1)))
        } else {
            let q = 0.25;
            (
                vec![
                    DVec2::new(-q, q),
                    DVec2::new(q, q),
                    DVec2::new(-q, -q),
                    DVec2::new(q, -q),
                ],
                &[][..],
                None,
            )
        };
        // An exact hex grid jitters by half its spacing; otherwise by half the mean spacing.
        let max_jitter = match hex_spacing {
            Some(s) if standard.len() == n => s * 0.5,
            _ => 0.5 / (n as f64).sqrt(),
        };
        let mut grid: Vec<DVec2> = standard.iter().copied().take(n).collect();
        if n > standard.len() {
            fill_disc(&mut grid, &standard, n);
        }
        let x_perp = up.cross(direction).try_normalize().unwrap_or(DVec3::X);
        let y_perp = direction.cross(x_perp).try_normalize().unwrap_or(DVec3::Y);
        let len = direction.length();
        FocalBlur {
            grid,
            max_jitter,
            thresholds: Thresholds {
                samples: n,
                confidence,
                variance,
                values: std::sync::OnceLock::new(),
            },
            groups,
            min_samples,
            radius: aperture * 0.5,
            x_perp,
            y_perp,
            focal_scale: if len > 0.0 { focal_distance / len } else { 1.0 },
        }
    }

    /// Maximum samples per image sample.
    pub fn max_samples(&self) -> u32 {
        self.grid.len() as u32
    }

    /// The lens offset (world space) of sample `k` from the unit-square point `jit` ∈ [-0.5, 0.5)².
    pub fn lens_offset(&self, k: usize, jit: DVec2) -> DVec3 {
        let g = self.grid[k] + jit * (self.max_jitter * 2.0);
        self.lens_point(g * self.radius)
    }

    /// The world offset of lens point `l` (in world units along the two lens axes).
    pub fn lens_point(&self, l: DVec2) -> DVec3 {
        self.x_perp * l.x - self.y_perp * l.y
    }

    /// The image offset of blur sample `k` of the image sample at `(x, y)`: POV-Ray's 16 × 16
    /// sub-pixel cell picked from its noise hash table, jittered in the cell by POV-Ray's jitter
    /// table (offset by half a cell towards the top left, as POV-Ray's jitter is).
    pub fn subpixel(x: f64, y: f64, k: u32) -> DVec2 {
        let seed = ((x - 0.5) * 313.0 + 11.0) as i32 + ((y - 0.5) * 311.0 + 17.0) as i32;
        let pick = |v: i32| i32::from(crate::pattern::noise::hash_table_entry(v)) % SUB_PIXEL_GRID;
        let (dxi, dyi) = (pick(seed + k as i32), pick(seed + k as i32 + 1));
        let cell = |i: i32| f64::from(2 * i + 1) / f64::from(2 * SUB_PIXEL_GRID) - 0.5;
        let (dx, dy) = (cell(dxi), cell(dyi));
        let (jx, jy) = povray_jitter2d(dx, dy);
        let g = f64::from(SUB_PIXEL_GRID);
        DVec2::new(dx + (jx - 0.5) / g, dy + (jy - 0.5) / g)
    }

    /// Lens jitter in [-0.5, 0.5)² at image position `(x, y)` (POV-Ray's `Jitter2d` of the
    /// position: the same for every blur sample that lands there).
    pub fn lens_jitter(x: f64, y: f64) -> DVec2 {
        let (jx, jy) = povray_jitter2d(x, y);
        DVec2::new(jx, jy)
    }

    /// Whether the loop may stop after `n` samples with per-channel variance of the mean `v`.
    pub fn converged(&self, n: u32, v: [f64; 4]) -> bool {
        if n < self.min_samples || n == 0 {
            return false;
        }
        let t = self.thresholds()[(n as usize - 1).min(self.thresholds().len() - 1)];
        v.iter().all(|c| c.abs() < t)
    }

    /// The variance threshold after `k + 1` samples, for `k` below [`FocalBlur::max_samples`].
    pub fn thresholds(&self) -> &[f64] {
        let t = &self.thresholds;
        t.values.get_or_init(|| {
            let n = t.samples;
            if n > 1 {
                let t1 = t.variance / chdtri((n - 1) as f64, t.confidence);
                (0..n)
                    .map(|i| t1 * chdtri((i + 1) as f64, t.confidence))
                    .collect()
            } else {
                vec![0.0]
            }
        })
    }

    /// The size of stopping group `level` (4 after the listed ones).
    pub fn group(&self, level: usize) -> u32 {
        self.groups.get(level).copied().unwrap_or(4)
    }
}

/// POV-Ray's focal blur loop for the image sample at `(x, y)`: blur samples in groups until the
/// confidence test passes or `blur_samples` are taken; the mean of the traced colours.
pub(crate) fn sample_blurred(s: &PixelSampler, fb: &FocalBlur, x: f64, y: f64) -> Color {
    let camera = &s.tracer.scene.camera;
    let (w, h) = s.frame();
    let max = fb.max_samples();
    let mut sum = Color::default();
    let (mut s1, mut s2) = ([0.0f64; 4], [0.0f64; 4]);
    let mut nr = 0u32;
    let mut level = 0usize;
    while nr < max {
        let group = fb.group(level);
        level += 1;
        for _ in 0..group {
            if nr >= max {
                break;
            }
            let d = FocalBlur::subpixel(x, y, nr);
            let (px, py) = (x + d.x, y + d.y);
            let lens = fb.lens_offset(nr as usize, FocalBlur::lens_jitter(px, py));
            let ray = camera.lens_ray(px, py, w, h, lens);
            let c = s.trace_lens_ray(&ray, LightPoints::Grid);
            sum = sum + c;
            for (k, v) in [c.r, c.g, c.b, c.t].into_iter().enumerate() {
                s1[k] += v;
                s2[k] += v * v;
            }
            nr += 1;
        }
        let n = f64::from(nr);
        let var = std::array::from_fn(|k| (s2[k] / n - (s1[k] / n).powi(2)) / n);
        if fb.converged(nr, var) {
            break;
        }
    }
    sum / f64::from(nr.max(1))
}

/// The interiors a lens ray starts in, found once per render: for every top-level container,
/// whether the whole lens (a box around the camera location holding every lens point) is inside
/// it, outside it, or crossed by its surface. Only the crossed ones are tested per ray, and the
/// result is the same list, in the same order, as testing all of them at the ray's origin.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LensContainers {
    /// Per container (in [`Geometry::containers`] order): `Some(inside)` when constant over the
    /// lens.
    fixed: Vec<Option<bool>>,
    /// The list when every container is constant (the common case: nothing to test per ray).
    constant: Option<Vec<u32>>,
}

impl LensContainers {
    /// The classification for lens points within `lens` of the camera location.
    pub(crate) fn new(geometry: &Geometry, lens: Aabb) -> LensContainers {
        let fixed: Vec<Option<bool>> = geometry
            .containers
            .iter()
            .map(|&(s, _)| solid_over_box(geometry, s, &lens))
            .collect();
        let constant = fixed.iter().all(Option::is_some).then(|| {
            let mut v = Vec::new();
            for (&(_, interior), f) in geometry.containers.iter().zip(&fixed) {
                if *f == Some(true) && !v.contains(&interior) {
                    v.push(interior);
                }
            }
            v
        });
        LensContainers { fixed, constant }
    }

    /// The lens box of focal blur `fb` around `location` (every lens point of POV-Ray's grid with
    /// its jitter, and of the Sobol mode's disc, lies inside it).
    pub(crate) fn lens_box(fb: &FocalBlur, location: DVec3) -> Aabb {
        let reach = fb.radius.abs() * (0.5 + 2.0 * fb.max_jitter) * 1.01 + 1e-9;
        Aabb::new(
            location - DVec3::splat(reach),
            location + DVec3::splat(reach),
        )
    }

    /// The interiors containing lens point `p` (a point of the lens box).
    pub(crate) fn at(&self, geometry: &Geometry, p: DVec3) -> std::borrow::Cow<'_, [u32]> {
        if let Some(c) = &self.constant {
            return std::borrow::Cow::Borrowed(c);
        }
        let mut v = Vec::new();
        for (&(s, interior), f) in geometry.containers.iter().zip(&self.fixed) {
            let inside = f.unwrap_or_else(|| geometry.inside(s, p));
            if inside && !v.contains(&interior) {
                v.push(interior);
            }
        }
        std::borrow::Cow::Owned(v)
    }
}

/// `Some(inside)` when solid `s` is inside (or outside) at every point of `b`; `None` when its
/// surface may cross the box. A bounded shape is outside away from its (slightly enlarged)
/// bounds; a convex one (sphere, box) or a half-space (plane) holds the whole box when it holds
/// its eight corners, and a half-space is outside it when all eight corners are outside.
fn solid_over_box(geometry: &Geometry, s: u32, b: &Aabb) -> Option<bool> {
    match &geometry.solids[s as usize] {
        Solid::Shape { shape, inverted } => {
            let corners = |want: bool| {
                (0..8u32).all(|i| {
                    let c = DVec3::new(
                        if i & 1 == 0 { b.min.x } else { b.max.x },
                        if i & 2 == 0 { b.min.y } else { b.max.y },
                        if i & 4 == 0 { b.min.z } else { b.max.z },
                    );
                    shape.inside(c) == want
                })
            };
            let convex = matches!(
                shape.shape,
                Shape::Sphere(_) | Shape::Box(_) | Shape::Plane { .. }
            );
            if let Some(sb) = shape.bounds() {
                let pad = DVec3::splat(1e-6 * (1.0 + sb.max.abs().max(sb.min.abs()).max_element()));
                if Aabb::new(sb.min - pad, sb.max + pad)
                    .intersection(*b)
                    .is_empty()
                {
                    return Some(*inverted);
                }
            } else if matches!(shape.shape, Shape::Plane { .. }) && corners(false) {
                // The outside of a plane is a half-space too.
                return Some(*inverted);
            }
            (convex && corners(true)).then_some(!*inverted)
        }
        Solid::All(v) => {
            let mut all = Some(true);
            for &c in v {
                match solid_over_box(geometry, c, b) {
                    Some(false) => return Some(false),
                    Some(true) => {}
                    None => all = None,
                }
            }
            all
        }
        Solid::Any(v) => {
            let mut any = Some(false);
            for &c in v {
                match solid_over_box(geometry, c, b) {
                    Some(true) => return Some(true),
                    Some(false) => {}
                    None => any = None,
                }
            }
            any
        }
    }
}

/// Spacing of the hexagonal grid with `rings` rings inside the disc of radius 0.5.
fn hex_step(rings: u32) -> f64 {
    1.0 / ((rings + 1) as f64 * 3f64.sqrt())
}

/// A hexagonal grid of `1 + 3·rings·(rings + 1)` points within radius `rings · step`, in
/// coarse-to-fine order: the points of the sub-lattice of spacing `k · step` for
/// `k = rings, rings − 1, …, 1`, each class sorted by distance then angle. A prefix of this order
/// covers the disc evenly, which is what early stopping after a group needs.
fn hex_grid(rings: u32) -> Vec<DVec2> {
    let s = hex_step(rings);
    let r = rings as i32;
    let (a, b) = (
        DVec2::new(s, 0.0),
        DVec2::new(s * 0.5, s * 3f64.sqrt() * 0.5),
    );
    // (coarsest class, distance, angle, point) for every lattice point within `rings` steps.
    let mut pts = Vec::new();
    for i in -r..=r {
        for j in -r..=r {
            let k = -i - j;
            let hex_dist = i.abs().max(j.abs()).max(k.abs());
            if hex_dist > r {
                continue;
            }
            let p = a * i as f64 + b * j as f64;
            let class = (1..=rings as i32)
                .rev()
                .find(|&m| i % m == 0 && j % m == 0)
                .unwrap_or(1);
            let rank = if i == 0 && j == 0 { i32::MAX } else { class };
            let angle = p.y.atan2(p.x);
            pts.push((rank, p.length(), angle, p));
        }
    }
    pts.sort_by(|x, y| {
        y.0.cmp(&x.0)
            .then(x.1.total_cmp(&y.1))
            .then(x.2.total_cmp(&y.2))
    });
    pts.into_iter().map(|t| t.3).collect()
}

/// Completes `grid` to `n` points with Halton(2, 3) points uniform on the disc of radius 0.5,
/// skipping points whose cell in a coarse grid is taken while the draw budget (10 per sample)
/// allows, as POV-Ray does for "best coverage".
fn fill_disc(grid: &mut Vec<DVec2>, standard: &[DVec2], n: usize) {
    let size = 2 * (n as f64 / std::f64::consts::PI).sqrt().ceil() as usize + 1;
    let mut taken = vec![false; size * size];
    let cell = |v: DVec2| {
        let c = |t: f64| (((t + 0.5) * size as f64) as usize).min(size - 1);
        c(v.y) * size + c(v.x)
    };
    for &p in standard {
        taken[cell(p)] = true;
    }
    let mut remain = n * 10;
    let mut index = 0usize;
    let mut next = || {
        index += 1;
        let r = (radical_inverse(index, 2) * 0.25).sqrt();
        let theta = radical_inverse(index, 3) * std::f64::consts::TAU;
        DVec2::new(r * theta.cos(), r * theta.sin())
    };
    for i in standard.len()..n {
        let mut v = next();
        remain -= 1;
        while (taken[cell(v)] || v.length_squared() > 0.25) && remain > n - i {
            v = next();
            remain -= 1;
        }
        taken[cell(v)] = true;
        grid.push(v);
    }
}

/// The van der Corput radical inverse of `i` in `base`.
fn radical_inverse(mut i: usize, base: usize) -> f64 {
    let (mut h, mut q) = (0.0, 1.0 / base as f64);
    while i > 0 {
        h += (i % base) as f64 * q;
        i /= base;
        q /= base as f64;
    }
    h
}

/// `ln Γ(x)` for `x > 0` (Lanczos, g = 7, nine terms).
fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularised upper incomplete gamma function `Q(a, x)`.
fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let lead = -x + a * x.ln() - ln_gamma(a);
    if x < a + 1.0 {
        // Series for P.
        let (mut sum, mut term, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..1000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        1.0 - sum * lead.exp()
    } else {
        // Continued fraction for Q (modified Lentz).
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..1000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let del = d * c;
            h *= del;
            if (del - 1.0).abs() < 1e-16 {
                break;
            }
        }
        lead.exp() * h
    }
}

/// The `x` where the upper tail of the chi-square distribution with `df` degrees of freedom equals
/// `y` (Cephes' `chdtri`, which POV-Ray uses), by bisection.
pub fn chdtri(df: f64, y: f64) -> f64 {
    let tail = |x: f64| gamma_q(df * 0.5, x * 0.5);
    let (mut lo, mut hi) = (0.0, df.max(1.0));
    while tail(hi) > y && hi < 1e12 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if tail(mid) > y {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= hi * 1e-15 {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Chi-square quantiles from tables (upper tail 0.9 = 10th percentile; 0.5 = median).
    #[test]
    fn chdtri_matches_tables() {
        for (df, y, want) in [
            (1.0, 0.9, 0.015_790_8),
            (2.0, 0.9, 0.210_721),
            (10.0, 0.9, 4.865_18),
            (36.0, 0.9, 25.643_3),
            (3.0, 0.5, 2.365_97),
            (100.0, 0.9, 82.358_1),
        ] {
            let got = chdtri(df, y);
            assert!(
                (got - want).abs() < want * 2e-5,
                "chdtri({df}, {y}) = {got}"
            );
        }
    }

    /// The hexagonal grids are POV-Ray's point sets: 7, 19 and 37 points, spacing 1/(2√3), 1/(3√3)
    /// and 1/(4√3), all inside the disc of radius 0.5, with the coarse sub-grid first.
    #[test]
    fn hex_grids() {
        for (rings, n, s) in [(1, 7, 0.288675), (2, 19, 0.192450), (3, 37, 0.144338)] {
            let g = hex_grid(rings);
            assert_eq!(g.len(), n);
            assert!((hex_step(rings) - s).abs() < 1e-6);
            assert!(g.iter().all(|p| p.length() <= 0.5));
            // First 7: centre and the hexagon of the coarsest spacing.
            assert_eq!(g[0], DVec2::ZERO);
            for p in &g[1..7] {
                assert!(
                    (p.length() - hex_step(rings) * rings as f64).abs() < 1e-9,
                    "{p}"
                );
            }
        }
        // POV-Ray's outermost points of the 37 grid.
        let g = hex_grid(3);
        assert!(
            g.iter()
                .any(|p| (*p - DVec2::new(0.433013, 0.0)).length() < 1e-6)
        );
        assert!(
            g.iter()
                .any(|p| (*p - DVec2::new(-0.360844, 0.125)).length() < 1e-6)
        );
    }

    #[test]
    fn grid_sizes_and_jitter() {
        let mk = |n| FocalBlur::new(1.0, (0, n), 0.9, 1e-4, DVec3::Z, DVec3::Y, 5.0);
        for n in [1, 4, 5, 7, 8, 19, 20, 37, 50, 200] {
            let f = mk(n);
            assert_eq!(f.max_samples(), n);
            assert!(f.grid.iter().all(|p| p.length() <= 0.5 + 1e-12), "{n}");
        }
        assert!((mk(7).max_jitter - 0.144338).abs() < 1e-6);
        assert!((mk(37).max_jitter - 0.0721688).abs() < 1e-6);
        assert!((mk(50).max_jitter - 0.5 / 50f64.sqrt()).abs() < 1e-12);
        // Fill points are spread: no two of the 200 closer than a small fraction of the spacing.
        let f = mk(200);
        let mut close = 0;
        for i in 0..200 {
            for j in 0..i {
                if (f.grid[i] - f.grid[j]).length() < 0.01 {
                    close += 1;
                }
            }
        }
        assert!(close < 5, "{close}");
    }

    #[test]
    fn thresholds_grow_with_samples() {
        let f = FocalBlur::new(1.0, (0, 37), 0.9, 1e-4, DVec3::Z, DVec3::Y, 5.0);
        let t = f.thresholds();
        assert!((t[36] - 1e-4 * chdtri(37.0, 0.9) / chdtri(36.0, 0.9)).abs() < 1e-12);
        assert!(t.windows(2).all(|w| w[0] < w[1]));
        assert!(!f.converged(36, [0.0; 4]) || f.min_samples <= 36);
        let g = FocalBlur::new(1.0, (20, 37), 0.9, 1e-4, DVec3::Z, DVec3::Y, 5.0);
        assert!(!g.converged(19, [0.0; 4]));
        assert!(g.converged(20, [0.0; 4]));
    }

    #[test]
    fn subpixel_positions_in_pixel() {
        for k in 0..64 {
            let d = FocalBlur::subpixel(10.5, 3.5, k);
            assert!(d.x >= -0.5 - 1.0 / 16.0 && d.x < 0.5, "{d}");
            assert!(d.y >= -0.5 - 1.0 / 16.0 && d.y < 0.5, "{d}");
        }
    }
}

#[cfg(test)]
mod render_tests {
    use glam::DVec3;

    use crate::color::Color;
    use crate::desc;
    use crate::render::sobol::SobolOptions;
    use crate::render::tests::{finish, lowered, object, scene37, texture};
    use crate::render::{RenderOptions, render};

    /// A white half-plane (x < 0) at depth `z` on black, seen by a perspective camera focused at
    /// distance 5 with the given aperture.
    fn edge(z: f64, aperture: f64, samples: u32) -> crate::render::Scene {
        let mut d = scene37();
        d.global.ambient_light = DVec3::ONE;
        d.background = Some(Color::rgb(0.0, 0.0, 0.0));
        let fin = finish(|f| {
            f.ambient = DVec3::ONE;
            f.diffuse = 0.0;
        });
        d.objects.push(object(
            desc::Shape::Box {
                min: DVec3::new(-100.0, -100.0, z),
                max: DVec3::new(0.0, 100.0, z + 0.1),
            },
            Some(texture(Color::WHITE, fin)),
        ));
        d.camera = desc::Camera {
            location: DVec3::new(0.0, 0.0, -5.0),
            direction: DVec3::Z,
            right: DVec3::X,
            up: DVec3::Y * 0.75,
            aperture,
            blur_samples: (0, samples),
            focal_distance: 5.0,
            ..desc::Camera::default()
        };
        lowered(&d)
    }

    fn row(s: &crate::render::Scene, o: &RenderOptions) -> Vec<f32> {
        let img = render(s, o);
        (0..o.width).map(|x| img.get(x, o.height / 2)[0]).collect()
    }

    /// Gradient width of the edge: pixels strictly between black and white.
    fn soft(r: &[f32]) -> usize {
        r.iter().filter(|&&v| v > 0.02 && v < 0.98).count()
    }

    #[test]
    fn in_focus_stays_sharp_out_of_focus_blurs() {
        let o = RenderOptions::new(40, 30);
        assert!(soft(&row(&edge(0.0, 3.0, 37), &o)) <= 2);
        let far = row(&edge(10.0, 3.0, 37), &o);
        assert!(soft(&far) >= 3, "{far:?}");
        // Without aperture the far edge is sharp: blur comes from the lens.
        assert!(soft(&row(&edge(10.0, 0.0, 37), &o)) <= 1);
        // Sobol mode blurs the same edge by about as much.
        let mut so = o.clone();
        so.sobol = Some(SobolOptions {
            samples: 64,
            target_error: None,
            seed: 0,
        });
        let sob = row(&edge(10.0, 3.0, 37), &so);
        assert!(
            (soft(&sob) as i64 - soft(&far) as i64).abs() <= 2,
            "{sob:?} {far:?}"
        );
    }

    #[test]
    fn blur_and_sobol_are_thread_independent() {
        let s = edge(10.0, 3.0, 19);
        let mut o = RenderOptions::new(40, 30);
        for sobol in [
            None,
            Some(SobolOptions {
                samples: 32,
                target_error: Some(0.01),
                seed: 0,
            }),
        ] {
            o.sobol = sobol;
            o.antialias.threshold = sobol.is_none().then_some(0.1);
            o.threads = Some(1);
            let a = render(&s, &o);
            o.threads = Some(3);
            let b = render(&s, &o);
            assert_eq!(a.pixels, b.pixels);
        }
    }
}

#[cfg(test)]
mod lens_container_tests {
    use glam::{DVec2, DVec3};

    use super::{FocalBlur, LensContainers};
    use crate::lower::LowerOptions;
    use crate::render::Scene;

    fn scene(src: &str) -> Scene {
        crate::render::tests::from_text(src, &LowerOptions::default())
    }

    /// The per-render classification gives, at every lens point, exactly the list a full inside
    /// test gives: containers around the whole lens are fixed, far ones dropped, and only a
    /// surface through the lens (here a plane and a small sphere) is tested per ray.
    #[test]
    fn lens_containers_equal_the_full_test() {
        let s = scene(
            "#version 3.7;
             camera { location <0, 0, -5> look_at 0 aperture 2 blur_samples 20 focal_point 0 }
             sphere { <0, 0, -5>, 20 hollow pigment { color rgb 1 } }
             sphere { <0, 0, 8>, 1 pigment { color rgb 1 } }
             plane { y, 0.1 pigment { color rgb 1 } }
             sphere { <0.3, 0, -5>, 0.2 pigment { color rgb 1 } }
             intersection { sphere { <0, 0, -5>, 3 } box { <-4, -4, -9>, <4, 4, -1> } pigment { color rgb 1 } }",
        );
        let fb = s.camera.focal_blur.as_ref().expect("focal blur");
        let g = &s.geometry;
        let lens = LensContainers::lens_box(fb, s.camera.location);
        let lc = LensContainers::new(g, lens);
        assert_eq!(
            lc.fixed,
            vec![Some(true), Some(false), None, None, Some(true)]
        );
        assert!(lc.constant.is_none());
        let mut seen = std::collections::HashSet::new();
        for k in 0..fb.max_samples() {
            for j in 0..8u32 {
                let jit = DVec2::new(f64::from(j) / 8.0 - 0.5, f64::from(7 - j) / 8.0 - 0.5);
                let p = s.camera.location + fb.lens_offset(k as usize, jit);
                assert!(p.cmpge(lens.min).all() && p.cmple(lens.max).all(), "{p}");
                let want = g.containing_interiors(p);
                assert_eq!(&*lc.at(g, p), &want[..], "{p}");
                seen.insert(want);
            }
        }
        // The lens really straddles the plane and the small sphere.
        assert!(seen.len() >= 3, "{seen:?}");
        // Without the crossing surfaces the list is computed once.
        let s = scene(
            "#version 3.7;
             camera { location <0, 0, -5> look_at 0 aperture 2 blur_samples 20 focal_point 0 }
             sphere { <0, 0, -5>, 20 hollow pigment { color rgb 1 } }
             sphere { <0, 0, 8>, 1 pigment { color rgb 1 } }
             plane { y, -3 pigment { color rgb 1 } }",
        );
        let fb = s.camera.focal_blur.as_ref().expect("focal blur");
        let lc = LensContainers::new(&s.geometry, LensContainers::lens_box(fb, s.camera.location));
        let want = s
            .geometry
            .containing_interiors(s.camera.location + DVec3::X * 0.2);
        assert_eq!(lc.constant.as_deref(), Some(&want[..]));
        assert_eq!(want.len(), 1);
        let _ = FocalBlur::lens_jitter(0.5, 0.5);
    }
}
