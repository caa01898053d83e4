//! Area lights as POV-Ray 3.7 samples them (semantics reference §3.8): the `size1 × size2` grid,
//! its adaptive corner subdivision, deterministic jitter, circular and oriented shapes, and an
//! explicit-point interface for other sampling modes.
//!
//! Only the shadow visibility is averaged over the area; diffuse and highlights use the light's
//! centre, unless `area_illumination` is on (then each sample shades with `1/(size1·size2)` of the
//! colour, attenuated for its own direction and distance). The tracer side is
//! `src/render/integrator/area.rs`.
//!
//! # Driving the light samples from another sampler
//!
//! A sampling mode that chooses its own points (e.g. Owen-scrambled Sobol) renders a camera ray
//! with [`Tracer::trace_primary_with`](crate::render::integrator::trace::Tracer::trace_primary_with)
//! and `LightPoints::Explicit(&points)`: every area light at every surface of that ray tree
//! (reflections and refractions included) then averages its shadow rays over exactly those
//! points in `[0,1)²`, equally weighted, instead of POV-Ray's grid. With `area_illumination` the
//! same points also place the per-sample diffuse and highlights. Point, spot, cylinder and parallel
//! lights without `area_light` ignore the points. The mapping onto the light is
//! [`AreaLight::unit_offset`]: `s = (0.5, 0.5)` is the centre, the unit square covers the rectangle
//! spanned by the two axes (the disc with `circular`), so uniformly distributed points converge to
//! the continuous light, which POV-Ray's grid approaches as its sizes grow. At a given size the
//! grid converges to something else (a jittered `n`-grid reaches half a cell past the axes, and
//! sizes that are not powers of two weight their seams unevenly); the Sobol mode therefore maps its
//! points with [`AreaLight::grid_limit_offset`], which reproduces the grid's limit. For one shading point,
//! [`Tracer::light_visibility`](crate::render::integrator::trace::Tracer::light_visibility)
//! returns the mean shadow filter of a light over a point list directly.
//!
//! ```ignore
//! // Per pixel sample i: two Sobol dimensions for the light, others for pixel and lens.
//! let pts = [DVec2::new(sobol(i, 4), sobol(i, 5))];
//! let c = tracer.trace_primary_with(&ray, &container, LightPoints::Explicit(&pts));
//! ```

use glam::{DVec2, DVec3};

/// A lowered `area_light`.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaLight {
    /// The two axes in world space; the light spans `centre ± axis/2` along each.
    pub axis1: DVec3,
    pub axis2: DVec3,
    /// Samples along each axis (at least 1; an axis with one sample contributes no extent).
    pub size1: u32,
    pub size2: u32,
    /// Subdivision levels done whatever the corners show (POV-Ray's default 100 means "all").
    pub adaptive: u32,
    pub jitter: bool,
    pub circular: bool,
    /// Axes rebuilt per shading point perpendicular to the direction to the centre (`orient`).
    pub orient: bool,
    /// `area_illumination`: diffuse and highlights per sample.
    pub full_area: bool,
    /// `point_at` of the light: parallel and cylinder area lights aim every sample from it.
    pub point_at: DVec3,
}

/// Where the positions on an area light come from while shading one ray tree.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum LightPoints<'p> {
    /// POV-Ray's grid: `size1 × size2` positions, averaged hierarchically with adaptive subdivision;
    /// with `jitter`, each position moves by up to half a cell, seeded from the shading point, the
    /// light and the grid position (so images do not depend on threads or tile order).
    #[default]
    Grid,
    /// Explicit points in `[0,1)²` on the light's shape (see [`AreaLight::unit_offset`]), each with
    /// weight `1/len`; an empty slice falls back to [`LightPoints::Grid`]. The same points are used
    /// for every area light and for every surface the ray tree meets; `size1`/`size2` only decide
    /// whether an axis has extent, and `adaptive` and `jitter` do not apply.
    Explicit(&'p [DVec2]),
    /// One point per light: area light `k` (its index in the scene's lights) takes point `index`
    /// of its own Owen-scrambled Sobol sequence, [`crate::render::sobol::light_point`]`(index,
    /// seed, k)`, so that two area lights get decorrelated points (and noise), mapped with
    /// [`AreaLight::grid_limit_offset`] so that the image converges to POV-Ray's for the same
    /// sizes and `jitter`. Used for every surface the ray tree meets; `adaptive` does not apply.
    Sobol { index: u32, seed: u32 },
    /// [`LightPoints::Sobol`] with every light's sequence prepared once (per pixel rather than
    /// per point): light `k` takes point `index` of `sequences[k]`, which is
    /// `Sequence4::new(light_seed(seed, k))` for the pixel's `seed`, so the points are the same.
    Sequences {
        index: u32,
        sequences: &'p [crate::render::sobol::Sequence4],
    },
}

impl LightPoints<'_> {
    /// Light `light`'s point in `[0,1)²` in the Sobol modes (`None` for the grid and explicit
    /// points, and for a light without a prepared sequence).
    #[inline]
    pub fn sobol_point(&self, light: usize) -> Option<DVec2> {
        match *self {
            LightPoints::Sobol { index, seed } => {
                Some(crate::render::sobol::light_point(index, seed, light))
            }
            LightPoints::Sequences { index, sequences } => {
                let u = sequences.get(light)?.point(index);
                Some(DVec2::new(f64::from(u[0]), f64::from(u[1])))
            }
            _ => None,
        }
    }
}

/// POV-Ray's threshold on `|Δr| + |Δg| + |Δb|` between neighbouring corners above which a region is
/// subdivided even past the `adaptive` level.
pub const ADAPTIVE_THRESHOLD: f64 = 0.1;

impl AreaLight {
    /// The axes at a shading point whose unit direction to the light centre is `dir_to_centre`:
    /// the written axes, or with `orient` a square of side `|axis1|` facing the point.
    pub fn axes(&self, dir_to_centre: DVec3) -> (DVec3, DVec3) {
        if !self.orient {
            return (self.axis1, self.axis2);
        }
        let len = self.axis1.length();
        // Too close to the z axis for a cross product with it: use y instead.
        let helper = if (dir_to_centre.z.abs() - 1.0).abs() < 0.01 {
            DVec3::Y
        } else {
            DVec3::Z
        };
        let a1 = dir_to_centre.cross(helper).normalize_or_zero();
        let a2 = dir_to_centre.cross(a1).normalize_or_zero();
        (a1 * len, a2 * len)
    }

    /// Offset from the centre of grid position `(gu, gv)` (`0..size-1`, fractional when jittered).
    pub fn grid_offset(&self, axes: (DVec3, DVec3), gu: f64, gv: f64) -> DVec3 {
        let t = |g: f64, n: u32| g / f64::from(n.max(2) - 1);
        self.offset(axes, t(gu, self.size1), t(gv, self.size2))
    }

    /// Offset from the centre of the point `s ∈ [0,1)²` of the light's shape: the limit of the
    /// grid as the sizes grow (a rectangle, or POV-Ray's square-to-disc map with `circular`; an axis
    /// with `size 1` stays a point along it). Uniform points here give the continuous light; for
    /// the image of POV-Ray's grid at its own size use [`AreaLight::grid_limit_offset`].
    pub fn unit_offset(&self, axes: (DVec3, DVec3), s: DVec2) -> DVec3 {
        self.offset(axes, s.x, s.y)
    }

    /// Offset from the centre of the point `s ∈ [0,1)²` mapped onto the distribution of
    /// positions that POV-Ray's fully subdivided grid converges to: along each axis, grid position
    /// `k` carries its subdivision weight (uniform for power-of-two sizes, halved at the seams
    /// otherwise, see [`adaptive_average`]) and, with `jitter`, spreads uniformly over
    /// `k ± ½` cells, so a jittered `n`-sample axis covers `n/(n−1)` of its length (the grid's
    /// corner samples jitter past the ends). Without jitter the positions are the grid points
    /// themselves. Uniform points `s` therefore converge to the image POV-Ray's grid converges
    /// to, which is what a sampler replacing the grid must reproduce; the map is monotone within
    /// each subdivision cell, so stratified `s` stay stratified.
    pub fn grid_limit_offset(&self, axes: (DVec3, DVec3), s: DVec2) -> DVec3 {
        let gu = grid_limit_coordinate(self.size1, self.jitter, s.x);
        let gv = grid_limit_coordinate(self.size2, self.jitter, s.y);
        self.grid_offset(axes, gu, gv)
    }

    /// Offset for grid coordinates scaled to `[0,1]` along each axis.
    fn offset(&self, (a1, a2): (DVec3, DVec3), tu: f64, tv: f64) -> DVec3 {
        if self.circular {
            // Square shells onto circles: scale by max(|u|,|v|)/|(u,v)| (the 0.001 keeps the
            // centre sample off the singularity, as in POV-Ray).
            let ju = tu - 0.5 + 0.001;
            let jv = tv - 0.5 + 0.001;
            let k = ju.abs().max(jv.abs()) / (ju * ju + jv * jv).sqrt();
            return a1 * (ju * k) + a2 * (jv * k);
        }
        let o1 = if self.size1 > 1 {
            a1 * (tu - 0.5)
        } else {
            DVec3::ZERO
        };
        let o2 = if self.size2 > 1 {
            a2 * (tv - 0.5)
        } else {
            DVec3::ZERO
        };
        o1 + o2
    }
}

/// The grid coordinate (`0..n−1`, fractional when jittered) for `s ∈ [0,1)` along an axis of `n`
/// positions, following [`adaptive_average`]'s full subdivision: a span wider than one cell
/// halves (both halves share the middle position when the span is even) and a span of one cell
/// gives each end half of its weight. Descending that tree with `s` picks a position with
/// probability equal to its weight in `O(log n)`; the rest of `s` places the jitter.
fn grid_limit_coordinate(n: u32, jitter: bool, s: f64) -> f64 {
    if n <= 1 {
        return 0.0;
    }
    let s = s.clamp(0.0, 1.0);
    if n.is_power_of_two() && s < 1.0 {
        // For `n = 2^m` every span of the descent holds a power of two of positions, so the
        // descent reads the first `m` binary digits of `s`: `k = ⌊s·n⌋` and the rest is
        // `s·n − k`. Each halving step is exact (doubling, and subtracting 1 from a value in
        // [1, 2)), and so are `s·n` and the subtraction here: the same bits, without the loop.
        // (`as u32` is the floor here, and turns a -0 into the descent's +0.)
        let scaled = s * f64::from(n);
        let k = f64::from(scaled as u32);
        let rest = scaled - k;
        return if jitter {
            k + rest.min(1.0 - f64::EPSILON) - 0.5
        } else {
            k
        };
    }
    grid_limit_descent(n, jitter, s)
}

/// [`grid_limit_coordinate`] by descending the subdivision tree (any `n ≥ 2`, `s` in [0, 1]).
fn grid_limit_descent(n: u32, jitter: bool, mut s: f64) -> f64 {
    let (mut a, mut b) = (0u32, n - 1);
    let half = |s: &mut f64| -> bool {
        let low = *s < 0.5;
        *s = if low { *s * 2.0 } else { *s * 2.0 - 1.0 };
        low
    };
    while b - a > 1 {
        if half(&mut s) {
            b = (a + b) / 2;
        } else {
            a = (a + b).div_ceil(2);
        }
    }
    let k = if a == b || half(&mut s) { a } else { b };
    if jitter {
        f64::from(k) + s.min(1.0 - f64::EPSILON) - 0.5
    } else {
        f64::from(k)
    }
}

/// `|Δr| + |Δg| + |Δb|`.
fn colour_distance(a: DVec3, b: DVec3) -> f64 {
    (a - b).abs().element_sum()
}

/// POV-Ray's hierarchical average over an `n1 × n2` grid (`TraceAreaLightSubsetShadowRay`).
///
/// A region samples its four corners; when it spans more than two positions along an axis and
/// either `level < adaptive` or two neighbouring corners differ by more than
/// [`ADAPTIVE_THRESHOLD`], it is split into quadrants at the midpoint (rounded down for the lower,
/// up for the upper half, so even spans share the middle line), and its value is the mean of
/// the four quadrant values; otherwise the mean of its corners. The weights are not uniform.
/// `sample(u, v)` is called at most once per grid position.
pub fn adaptive_average(
    n1: u32,
    n2: u32,
    adaptive: u32,
    mut sample: impl FnMut(u32, u32) -> DVec3,
) -> DVec3 {
    let (n1, n2) = (n1.max(1), n2.max(1));
    // On the stack up to 8×8 (the shading point's samples; a heap vector per shading point cost
    // about 2% of an 8×8 area-light render, callgrind).
    let mut grid: smallvec::SmallVec<[Option<DVec3>; 64]> =
        smallvec::smallvec![None; n1 as usize * n2 as usize];
    let mut ctx = Subdivision {
        n2,
        adaptive,
        grid: &mut grid,
        sample: &mut sample,
    };
    ctx.region(0, 0, n1 - 1, n2 - 1, 0)
}

struct Subdivision<'g, F> {
    n2: u32,
    adaptive: u32,
    grid: &'g mut [Option<DVec3>],
    sample: &'g mut F,
}

impl<F: FnMut(u32, u32) -> DVec3> Subdivision<'_, F> {
    fn at(&mut self, u: u32, v: u32) -> DVec3 {
        let i = (u * self.n2 + v) as usize;
        match self.grid[i] {
            Some(c) => c,
            None => {
                let c = (self.sample)(u, v);
                self.grid[i] = Some(c);
                c
            }
        }
    }

    fn region(&mut self, u1: u32, v1: u32, u2: u32, v2: u32, level: u32) -> DVec3 {
        let mut c = [
            self.at(u1, v1),
            self.at(u2, v1),
            self.at(u1, v2),
            self.at(u2, v2),
        ];
        if (u2 - u1 > 1 || v2 - v1 > 1)
            && (level < self.adaptive
                || colour_distance(c[0], c[1]) > ADAPTIVE_THRESHOLD
                || colour_distance(c[1], c[3]) > ADAPTIVE_THRESHOLD
                || colour_distance(c[3], c[2]) > ADAPTIVE_THRESHOLD
                || colour_distance(c[2], c[0]) > ADAPTIVE_THRESHOLD)
        {
            let (ul, uh) = ((u1 + u2) / 2, (u1 + u2).div_ceil(2));
            let (vl, vh) = ((v1 + v2) / 2, (v1 + v2).div_ceil(2));
            c[0] = self.region(u1, v1, ul, vl, level + 1);
            c[1] = self.region(uh, v1, u2, vl, level + 1);
            c[2] = self.region(u1, vh, ul, v2, level + 1);
            c[3] = self.region(uh, vh, u2, v2, level + 1);
        }
        (c[0] + c[1] + c[2] + c[3]) * 0.25
    }
}

/// A seed for the jitter at one shading point and light (a hash of the point's bits).
pub fn jitter_seed(p: DVec3, light: usize, salt: u64) -> u64 {
    let mut h = mix(salt ^ 0x9e37_79b9_7f4a_7c15);
    for x in [p.x, p.y, p.z] {
        h = mix(h ^ x.to_bits());
    }
    mix(h ^ light as u64)
}

/// The jitter of grid position `(u, v)`: two values in `[-0.5, 0.5)`.
pub fn jitter(seed: u64, u: u32, v: u32) -> (f64, f64) {
    let h = mix(seed ^ (u64::from(u) << 32 | u64::from(v)));
    let h2 = mix(h);
    (unit(h) - 0.5, unit(h2) - 0.5)
}

/// A 64-bit finaliser (splitmix64's).
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The top 53 bits as a float in `[0, 1)`.
fn unit(h: u64) -> f64 {
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The weight each grid position gets when only it is dark (others lit), for a light whose
    /// corners never differ enough to subdivide on their own (full subdivision via `adaptive`).
    fn weights(n1: u32, n2: u32, adaptive: u32) -> Vec<f64> {
        let mut w = Vec::new();
        for u in 0..n1 {
            for v in 0..n2 {
                // A colour difference below the threshold so that it never triggers subdivision.
                let avg = adaptive_average(n1, n2, adaptive, |a, b| {
                    if (a, b) == (u, v) {
                        DVec3::ZERO
                    } else {
                        DVec3::splat(0.01)
                    }
                });
                w.push(1.0 - avg.x / 0.01);
            }
        }
        w
    }

    fn close_all(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn full_subdivision_weights_in_one_dimension() {
        // Semantics reference §3.8, verified against POV-Ray with 1-D lights.
        let e = 1.0 / 8.0;
        assert!(close_all(&weights(1, 3, 100), &[0.25, 0.5, 0.25]));
        assert!(close_all(&weights(1, 4, 100), &[0.25; 4]));
        assert!(close_all(&weights(1, 5, 100), &[e, 0.25, 0.25, 0.25, e]));
        assert!(close_all(&weights(1, 6, 100), &[e, 0.25, e, e, 0.25, e]));
        assert!(close_all(&weights(1, 7, 100), &[e, e, e, 0.25, e, e, e]));
        let mut nine = vec![e; 9];
        nine[0] = 1.0 / 16.0;
        nine[8] = 1.0 / 16.0;
        assert!(close_all(&weights(9, 1, 100), &nine));
    }

    #[test]
    fn two_dimensional_weights_are_products() {
        // A 3 × 3 grid fully subdivided: the weights are (¼,½,¼) ⊗ (¼,½,¼).
        let w = weights(3, 3, 100);
        let one = [0.25, 0.5, 0.25];
        let expect: Vec<f64> = one
            .iter()
            .flat_map(|a| one.iter().map(move |b| a * b))
            .collect();
        assert!(close_all(&w, &expect), "{w:?}");
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn adaptive_zero_samples_corners_unless_they_differ() {
        // Faint differences: only the four corners are looked at.
        let mut calls = 0;
        let avg = adaptive_average(5, 5, 0, |u, v| {
            calls += 1;
            DVec3::splat(if (u, v) == (2, 2) { 0.0 } else { 1.0 })
        });
        assert_eq!(calls, 4);
        assert_eq!(avg, DVec3::ONE);
        // One dark corner: the corner differs by 3 > 0.1, so the regions around it are refined.
        let mut calls = 0;
        let avg = adaptive_average(5, 5, 0, |u, v| {
            calls += 1;
            DVec3::splat(if (u, v) == (0, 0) { 0.0 } else { 1.0 })
        });
        // Level 0 splits into four 3×3 quadrants; only the one with the dark corner differs and
        // is split again into 2×2 cells (the 3×3 points of that quadrant and the 5 other corners
        // of the level-1 quadrants); the dark corner weighs ¼·¼·¼.
        assert_eq!(avg, DVec3::splat(1.0 - 1.0 / 64.0));
        assert_eq!(calls, 14);
    }

    /// The limit map picks grid position `k` with exactly its subdivision weight, for power-of-two
    /// and other sizes, and jitters within `k ± ½`.
    #[test]
    fn grid_limit_follows_the_subdivision_weights() {
        for n in [2u32, 3, 5, 6, 8, 9, 16] {
            let w = weights(n, 1, 100);
            let m = 1 << 14;
            let mut hits = vec![0u32; n as usize];
            for i in 0..m {
                let s = (f64::from(i) + 0.5) / f64::from(m);
                let g = grid_limit_coordinate(n, false, s);
                assert_eq!(g.fract(), 0.0);
                hits[g as usize] += 1;
                let j = grid_limit_coordinate(n, true, s);
                assert!((j - g).abs() <= 0.5, "{n} {s} {g} {j}");
            }
            for k in 0..n as usize {
                let got = f64::from(hits[k]) / f64::from(m);
                assert!((got - w[k]).abs() < 1e-3, "n {n} k {k}: {got} vs {}", w[k]);
            }
        }
        assert_eq!(grid_limit_coordinate(1, true, 0.7), 0.0);
        // The shortcut for powers of two gives the descent's bits, at f32 points and at f64 ones
        // near every cell boundary.
        for n in [2u32, 4, 8, 16, 64, 1024] {
            let mut points: Vec<f64> = (0..4096).map(|i| f64::from(i as f32 / 4096.0)).collect();
            for k in 0..=n {
                let b = f64::from(k) / f64::from(n);
                points.extend([b, b.next_down(), b.next_up(), 1.0 - f64::EPSILON / 2.0]);
            }
            points.push(-0.0);
            for s in points.into_iter().filter(|s| (0.0..=1.0).contains(s)) {
                for jitter in [false, true] {
                    let (a, b) = (
                        grid_limit_coordinate(n, jitter, s),
                        grid_limit_descent(n, jitter, s),
                    );
                    assert_eq!(a.to_bits(), b.to_bits(), "n {n} s {s} jitter {jitter}");
                }
            }
        }
    }

    /// A jittered power-of-two grid converges to a uniform light `n/(n−1)` times the written size.
    #[test]
    fn jittered_grid_limit_is_wider_than_the_axes() {
        let mut a = light(8, 8, false, false);
        a.jitter = true;
        let ax = a.axes(DVec3::Y);
        let lo = a.grid_limit_offset(ax, DVec2::new(0.0, 0.0));
        let hi = a.grid_limit_offset(ax, DVec2::new(1.0 - 1e-12, 1.0 - 1e-12));
        // axis1 is 2 long: the samples span 2·8/7.
        assert!(
            (lo.x + 8.0 / 7.0).abs() < 1e-9 && (hi.x - 8.0 / 7.0).abs() < 1e-9,
            "{lo} {hi}"
        );
        assert!((lo.z + 16.0 / 7.0).abs() < 1e-9, "{lo}");
        // Uniform: the mid-point of s is the centre and a quarter of s lies a quarter along.
        let q = a.grid_limit_offset(ax, DVec2::new(0.25, 0.5));
        assert!((q.x + 8.0 / 7.0 / 2.0).abs() < 1e-9, "{q}");
    }

    #[test]
    fn every_position_sampled_once() {
        let mut seen = vec![0u32; 7 * 4];
        adaptive_average(7, 4, 100, |u, v| {
            seen[(u * 4 + v) as usize] += 1;
            DVec3::ONE
        });
        assert!(seen.iter().all(|&k| k == 1), "{seen:?}");
    }

    fn light(size1: u32, size2: u32, circular: bool, orient: bool) -> AreaLight {
        AreaLight {
            axis1: DVec3::new(2.0, 0.0, 0.0),
            axis2: DVec3::new(0.0, 0.0, 4.0),
            size1,
            size2,
            adaptive: 100,
            jitter: false,
            circular,
            orient,
            full_area: false,
            point_at: DVec3::ZERO,
        }
    }

    #[test]
    fn grid_positions_span_the_axes() {
        let a = light(3, 5, false, false);
        let ax = a.axes(DVec3::Y);
        assert_eq!(a.grid_offset(ax, 0.0, 0.0), DVec3::new(-1.0, 0.0, -2.0));
        assert_eq!(a.grid_offset(ax, 2.0, 4.0), DVec3::new(1.0, 0.0, 2.0));
        assert_eq!(a.grid_offset(ax, 1.0, 2.0), DVec3::ZERO);
        assert_eq!(
            a.unit_offset(ax, DVec2::new(0.75, 0.25)),
            DVec3::new(0.5, 0.0, -1.0)
        );
        // An axis with one sample has no extent.
        let b = light(1, 5, false, false);
        assert_eq!(b.grid_offset(ax, 0.0, 0.0), DVec3::new(0.0, 0.0, -2.0));
    }

    #[test]
    fn circular_grid_lies_on_the_disc() {
        let a = light(5, 5, true, false);
        let ax = (DVec3::X * 2.0, DVec3::Z * 2.0);
        for u in 0..5 {
            for v in 0..5 {
                let o = a.grid_offset(ax, f64::from(u), f64::from(v));
                let ju = f64::from(u) / 4.0 - 0.5 + 0.001;
                let jv = f64::from(v) / 4.0 - 0.5 + 0.001;
                // The square shell at half-size max(|ju|,|jv|) maps to the circle of that radius.
                let r = ju.abs().max(jv.abs()) * 2.0;
                assert!((o.length() - r).abs() < 1e-12, "{u} {v} {o}");
            }
        }
    }

    #[test]
    fn orient_faces_the_point() {
        let a = light(5, 5, true, true);
        let d = DVec3::new(1.0, 2.0, 3.0).normalize();
        let (a1, a2) = a.axes(d);
        assert!(a1.dot(d).abs() < 1e-12 && a2.dot(d).abs() < 1e-12 && a1.dot(a2).abs() < 1e-12);
        assert!((a1.length() - 2.0).abs() < 1e-12 && (a2.length() - 2.0).abs() < 1e-12);
        // Straight down the z axis the helper is y.
        let (b1, _) = a.axes(DVec3::Z);
        assert!((b1 - DVec3::new(-2.0, 0.0, 0.0)).length() < 1e-12, "{b1}");
    }

    #[test]
    fn jitter_is_deterministic_and_bounded() {
        let s = jitter_seed(DVec3::new(0.1, 0.2, 0.3), 2, 0);
        assert_eq!(jitter(s, 3, 4), jitter(s, 3, 4));
        assert_ne!(jitter(s, 3, 4), jitter(s, 4, 3));
        assert_ne!(s, jitter_seed(DVec3::new(0.1, 0.2, 0.3), 1, 0));
        let mut mean = 0.0;
        for u in 0..100 {
            for v in 0..100 {
                let (a, b) = jitter(s, u, v);
                assert!((-0.5..0.5).contains(&a) && (-0.5..0.5).contains(&b));
                mean += a + b;
            }
        }
        assert!((mean / 20000.0).abs() < 0.01, "{mean}");
    }
}
