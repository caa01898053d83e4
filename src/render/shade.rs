//! POV-Ray 3.7's finish model as pure functions (semantics reference §3.3–3.7, 3.9).

use std::sync::Arc;

use glam::DVec3;

/// `EPSILON` of POV-Ray's shading code.
pub const EPSILON: f64 = 1e-10;

/// A lowered finish.
#[derive(Debug, Clone, PartialEq)]
pub struct Finish {
    pub ambient: DVec3,
    pub emission: DVec3,
    pub diffuse: f64,
    pub diffuse_back: f64,
    pub brilliance: f64,
    pub phong: f64,
    pub phong_size: f64,
    pub specular: f64,
    /// Blinn exponent `1/roughness` (0 when roughness was 0).
    pub specular_exponent: f64,
    pub metallic: f64,
    pub reflection: Reflection,
    pub conserve_energy: bool,
    /// `crand`: each diffuse light contribution loses up to this much intensity at random.
    pub crand: f64,
}

/// Reflection parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Reflection {
    pub min: DVec3,
    pub max: DVec3,
    pub fresnel: bool,
    pub falloff: f64,
    /// `1/exponent` applied to the reflected colour.
    pub inv_exponent: f64,
    pub metallic: f64,
}

impl Reflection {
    /// Whether this finish reflects at all.
    pub fn is_active(&self) -> bool {
        self.min.max_element() > 0.0
            || self.max.max_element() > 0.0
            || self.min.min_element() < 0.0
            || self.max.min_element() < 0.0
    }
}

/// The layer opacity that weights ambient, emission and diffuse: 3.7 `1 − f − t`, legacy
/// `1 − (f·max(r,g,b) + t)`.
pub fn opacity(rgb: DVec3, f: f64, t: f64, legacy: bool) -> f64 {
    if legacy {
        1.0 - (f * rgb.max_element() + t)
    } else {
        1.0 - f - t
    }
}

/// A pseudo-random number in [0, 1] for a vector and a salt: what `crand` scales (point and light)
/// and rainbow `jitter` shifts (ray direction and rainbow).
///
/// POV-Ray draws these from per-thread sequences, so its grain differs from run to run; a hash of
/// the inputs keeps renders deterministic with the same statistics.
pub fn hash_random(p: DVec3, salt: usize) -> f64 {
    let mut h = p.x.to_bits() ^ (salt as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    h = splitmix(h) ^ p.y.to_bits();
    h = splitmix(h) ^ p.z.to_bits();
    (splitmix(h) >> 11) as f64 / (1u64 << 53) as f64
}

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Diffuse intensity `|cos|^brilliance`.
pub fn diffuse_intensity(cos: f64, brilliance: f64) -> f64 {
    let c = cos.abs();
    if brilliance == 1.0 {
        c
    } else {
        c.powf(brilliance)
    }
}

/// Phong highlight factor for incident direction `i`, normal `n`, light direction `l`.
pub fn phong(i: DVec3, n: DVec3, l: DVec3, phong: f64, size: f64) -> f64 {
    phong_mirrored(mirrored_view(i, n), l, phong, size)
}

/// The view direction `i` mirrored about the normal `n`, which [`phong`] compares with the light
/// direction (the same for every light of a hit).
#[inline]
pub fn mirrored_view(i: DVec3, n: DVec3) -> DVec3 {
    i - n * (2.0 * i.dot(n))
}

/// [`phong`] with the mirrored view direction `rv` ([`mirrored_view`]) computed once per hit.
#[inline]
pub fn phong_mirrored(rv: DVec3, l: DVec3, phong: f64, size: f64) -> f64 {
    let c = rv.dot(l);
    if c <= 0.0 || (size >= 60.0 && c <= 0.0008) {
        return 0.0;
    }
    phong * c.powf(size)
}

/// Cosine limits under which a phong highlight cannot change the colour it is added to, for one
/// finish's `phong` and `phong_size`: skipping the `powf` there gives the same bits.
///
/// `local + lc·(phong·c^size)` rounds back to `local` when every product is below a quarter of an
/// ulp of its component of `local` (a quarter: below a power of two the spacing halves). With `e`
/// the exponent fields, `|lc_j| < 2^(e(lc_j)−1022)`, `phong < 2^(e(phong)−1022)` and a quarter ulp
/// of `local_j` is `2^(e(local_j)−1077)`, so that holds when `c^size·(1+2^-50) < 2^-(k+1)` for
/// `k = e(max |lc|) + e(phong) − e(min |local|) − 968` (the `2^-50` covers the rounding of `powf`
/// and of the two products; the ranges below keep every value far from the subnormals, where
/// rounding errors are absolute). `limits[k]` is `2^(-(k+2)/size)`: a cosine under it has
/// `c^size < 2^-(k+2)`, a factor two inside the bound, which also covers the limit's own rounding.
#[derive(Debug, Clone, PartialEq)]
pub struct PhongCutoff {
    /// `e(phong) − 968`: the constant part of `k`.
    offset: i32,
    /// Per `k`, the cosine under which the highlight is negligible (shared by the finishes with
    /// the same `phong_size`: a scene of 10,000 spheres each with its own finish built 10,000
    /// tables, 70 M instructions).
    limits: Arc<[f64]>,
}

/// Exponent field of an `f64` (0 for zero and subnormals, 2047 for the infinities and NaN).
#[inline(always)]
fn exponent_field(v: f64) -> i32 {
    ((v.to_bits() >> 52) & 0x7ff) as i32
}

impl PhongCutoff {
    /// How many `k` the table covers: beyond, `local` is so much smaller than the light that the
    /// highlight is computed.
    const LEN: usize = 128;

    /// The table of limits for `phong_size` `size`; none for sizes where its margins are not
    /// worth checking (below 1, above 10⁶).
    pub fn limits(size: f64) -> Option<Arc<[f64]>> {
        (1.0..=1e6).contains(&size).then(|| {
            (0..Self::LEN)
                .map(|k| (-((k + 2) as f64) / size).exp2())
                .collect()
        })
    }

    /// The cutoff for a finish's `phong` with the [`PhongCutoff::limits`] of its `phong_size`;
    /// none for a `phong` that is tiny (below 10⁻²⁰⁰) or not finite.
    pub fn new(phong: f64, limits: Arc<[f64]>) -> Option<PhongCutoff> {
        (phong >= 1e-200 && phong.is_finite()).then(|| PhongCutoff {
            offset: exponent_field(phong) - 968,
            limits,
        })
    }

    /// Whether `local + lc * phong_mirrored(…)` is `local`, bit for bit, when the mirrored view
    /// and the light direction have cosine `c`: every component of `local` a normal number far
    /// from the subnormals, `lc` finite and `c` below the limit for `k` (see [`PhongCutoff`]).
    #[inline(always)]
    pub fn negligible(&self, c: f64, lc: DVec3, local: DVec3) -> bool {
        let (ex, ey, ez) = (
            exponent_field(local.x),
            exponent_field(local.y),
            exponent_field(local.z),
        );
        let (low, high) = (ex.min(ey).min(ez), ex.max(ey).max(ez));
        let light = exponent_field(lc.x)
            .max(exponent_field(lc.y))
            .max(exponent_field(lc.z));
        let k = (light + self.offset - low).max(0) as usize;
        low >= 200 && high < 2047 && light < 2047 && k < Self::LEN && c < self.limits[k]
    }
}

/// Blinn specular highlight factor.
pub fn specular(i: DVec3, n: DVec3, l: DVec3, specular: f64, exponent: f64) -> f64 {
    let h = (l - i) * 0.5;
    let len = h.length();
    if len == 0.0 {
        return 0.0;
    }
    let c = h.dot(n) / len;
    if c <= 0.0 {
        return 0.0;
    }
    specular * c.powf(exponent)
}

/// The metallic Fresnel-like curve `F(x)` with `x = acos(cos)/(π/2)`.
pub fn metallic_fresnel(cos: f64) -> f64 {
    let x = cos.clamp(-1.0, 1.0).acos() / std::f64::consts::FRAC_PI_2;
    (0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903).clamp(0.0, 1.0)
}

/// Colour factor of a metallic highlight: `1 + m·(1 − F)·(C − 1)`.
pub fn metallic_tint(pigment: DVec3, metallic: f64, cos: f64) -> DVec3 {
    if metallic <= 0.0 {
        return DVec3::ONE;
    }
    DVec3::ONE + (pigment - DVec3::ONE) * (metallic * (1.0 - metallic_fresnel(cos)))
}

/// Fresnel reflectance for relative ior `eta` (destination over source) and `cos = −I·N`.
/// `None` for total internal reflection.
#[inline]
pub fn fresnel(eta: f64, cos: f64) -> Option<f64> {
    let c = cos;
    let g2 = eta * eta + c * c - 1.0;
    if g2 <= 0.0 {
        return None;
    }
    let g = g2.sqrt();
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    Some((0.5 * a * a * (1.0 + b * b)).clamp(0.0, 1.0))
}

/// Reflectivity of a surface (§3.6): `cos = −I·N`, `eta` relative ior for fresnel, `pigment` for
/// reflection metallic.
#[inline(always)]
pub fn reflectivity(r: &Reflection, cos: f64, eta: f64, pigment: DVec3) -> DVec3 {
    let mut out = if r.fresnel {
        match fresnel(eta, cos) {
            Some(f) => r.max * f + r.min * (1.0 - f),
            None => r.max,
        }
    } else {
        let frac = if r.falloff == 1.0 {
            1.0 - cos
        } else {
            (1.0 - cos).max(0.0).powf(r.falloff)
        };
        r.max * frac + r.min * (1.0 - frac)
    };
    if r.metallic != 0.0 {
        out *= DVec3::ONE + (pigment - DVec3::ONE) * (r.metallic * (1.0 - metallic_fresnel(cos)));
    }
    out
}

/// Distance fade of a light: `2/(1 + (d/fd)^fp)` when both are set.
pub fn light_fade(d: f64, fade_distance: f64, fade_power: f64) -> f64 {
    if fade_power > 0.0 && fade_distance != 0.0 {
        2.0 / (1.0 + (d / fade_distance).powf(fade_power))
    } else {
        1.0
    }
}

/// Interior fade over `d` units inside (§3.9), as shadow rays see it: only with a positive
/// `fade_power` and a non-zero `fade_distance` (POV-Ray's `ComputeShadowTexture`).
pub fn interior_fade(d: f64, fade_distance: f64, fade_power: f64, fade_color: DVec3) -> DVec3 {
    if fade_power <= 0.0 {
        return DVec3::ONE;
    }
    interior_fade_surface(d, fade_distance, fade_power, fade_color)
}

/// Interior fade over `d` units inside as rays leaving a surface see it: with any non-zero
/// `fade_distance`, whatever `fade_power` (POV-Ray's `ComputeLightedTexture`; with the default power
/// 0 the light is halved towards `fade_color`, as `1 + (d/fd)^0 = 2`).
pub fn interior_fade_surface(
    d: f64,
    fade_distance: f64,
    fade_power: f64,
    fade_color: DVec3,
) -> DVec3 {
    if fade_distance.abs() <= EPSILON {
        return DVec3::ONE;
    }
    if fade_power >= 1000.0 {
        let k = -d / fade_distance;
        let e = (DVec3::ONE - fade_color) * k;
        DVec3::new(e.x.exp(), e.y.exp(), e.z.exp())
    } else {
        fade_color + (DVec3::ONE - fade_color) / (1.0 + (d / fade_distance).powf(fade_power))
    }
}

/// `smooth(lo, hi, p)` of POV-Ray's spotlight code.
pub fn smooth_step(lo: f64, hi: f64, p: f64) -> f64 {
    if p < lo {
        0.0
    } else if p >= hi {
        1.0
    } else {
        let s = (p - lo) / (hi - lo);
        s * s * (3.0 - 2.0 * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A colour component over many magnitudes and both signs.
    fn component() -> impl Strategy<Value = f64> {
        (any::<bool>(), -40.0..2.0f64)
            .prop_map(|(neg, e)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) })
    }

    fn vector() -> impl Strategy<Value = DVec3> {
        (component(), component(), component()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        /// Where the cutoff says a highlight is negligible, adding it changes no bit.
        #[test]
        fn negligible_highlights_change_nothing(
            local in vector(),
            lc in vector(),
            phong in 1e-3..3.0f64,
            size in prop_oneof![1.0..300.0f64, 300.0..1e6f64],
            c in prop_oneof![0.0..1.0f64, 0.9..1.0f64, 0.999..1.0f64],
        ) {
            let cut = cutoff(phong, size).unwrap();
            if cut.negligible(c, lc, local) {
                // `phong_mirrored` with a mirrored view whose cosine with the light is `c`.
                let h = phong_mirrored(DVec3::new(c, 0.0, 0.0), DVec3::X, phong, size);
                let sum = local + lc * h;
                prop_assert_eq!(sum.to_array().map(f64::to_bits), local.to_array().map(f64::to_bits));
            }
        }
    }

    fn cutoff(phong: f64, size: f64) -> Option<PhongCutoff> {
        PhongCutoff::new(phong, PhongCutoff::limits(size)?)
    }

    #[test]
    fn cutoff_skips_faint_highlights_only() {
        let cut = cutoff(0.9, 120.0).unwrap();
        let local = DVec3::new(0.03, 0.02, 0.05);
        // At 45° from the mirror direction, 0.707^120 ≈ 1e-18: far below an ulp of `local`.
        assert!(cut.negligible(0.5, DVec3::ONE, local));
        // Near the mirror direction the highlight counts.
        assert!(!cut.negligible(0.95, DVec3::ONE, local));
        // A black or subnormal component of `local` changes with any addition.
        assert!(!cut.negligible(0.1, DVec3::ONE, DVec3::new(0.0, 0.02, 0.05)));
        assert!(!cut.negligible(0.1, DVec3::ONE, DVec3::new(1e-310, 0.02, 0.05)));
        // Nor are infinite lights or colours, NaN cosines, or finishes out of the table's range.
        assert!(!cut.negligible(0.1, DVec3::new(f64::INFINITY, 1.0, 1.0), local));
        assert!(!cut.negligible(0.1, DVec3::ONE, DVec3::new(f64::INFINITY, 0.02, 0.05)));
        assert!(!cut.negligible(f64::NAN, DVec3::ONE, local));
        assert!(cutoff(0.9, 0.5).is_none());
        assert!(cutoff(0.0, 120.0).is_none());
        assert!(cutoff(f64::INFINITY, 120.0).is_none());
    }

    fn close(a: f64, b: f64, eps: f64) -> bool {
        (a - b).abs() < eps
    }

    #[test]
    fn light_fade_values() {
        // §3.8 ✔: (5,1) → 0.667; (5,2) → 0.4; (20,2) → 1.6 at distance 10.
        assert!(close(light_fade(10.0, 5.0, 1.0), 2.0 / 3.0, 1e-12));
        assert!(close(light_fade(10.0, 5.0, 2.0), 0.4, 1e-12));
        assert!(close(light_fade(10.0, 20.0, 2.0), 1.6, 1e-12));
        assert_eq!(light_fade(10.0, 0.0, 2.0), 1.0);
    }

    #[test]
    fn brilliance_and_diffuse() {
        // §3.4 ✔: parallel light at 60° → 0.1 + 0.6·0.5 = 0.4; brilliance 2 → 0.1 + 0.6·0.25.
        let cos = 60f64.to_radians().cos();
        assert!(close(0.1 + 0.6 * diffuse_intensity(cos, 1.0), 0.4, 1e-12));
        assert!(close(0.1 + 0.6 * diffuse_intensity(cos, 2.0), 0.25, 1e-12));
    }

    #[test]
    fn highlights() {
        // Viewer straight down the normal, light at 60°: the mirror ray makes 60° with the light.
        let n = DVec3::Y;
        let i = -DVec3::Y;
        let a = 60f64.to_radians();
        let l = DVec3::new(a.sin(), a.cos(), 0.0);
        assert!(close(phong(i, n, l, 1.0, 2.0), 0.25, 1e-12));
        // Specular roughness 0.5: half vector at 30° → cos²30° = 0.75.
        assert!(close(specular(i, n, l, 1.0, 1.0 / 0.5), 0.75, 1e-12));
    }

    #[test]
    fn metallic_highlight() {
        // §3.5 ✔: metallic phong 0.25 on pigment (1, .5, 0) at 60° → (0.25, 0.1324, 0.0148).
        let cos = 60f64.to_radians().cos();
        let c = metallic_tint(DVec3::new(1.0, 0.5, 0.0), 1.0, cos) * 0.25;
        assert!(
            close(c.x, 0.25, 1e-4) && close(c.y, 0.1324, 1e-4) && close(c.z, 0.0148, 1e-4),
            "{c}"
        );
    }

    #[test]
    fn reflection_values() {
        let r = |min: f64, max: f64, falloff: f64| Reflection {
            min: DVec3::splat(min),
            max: DVec3::splat(max),
            fresnel: false,
            falloff,
            inv_exponent: 1.0,
            metallic: 0.0,
        };
        let cos = 60f64.to_radians().cos();
        // §3.6 ✔: {.2,.8 falloff 2} at 60° → 0.35; without falloff → 0.5.
        assert!(close(
            reflectivity(&r(0.2, 0.8, 2.0), cos, 1.0, DVec3::ONE).x,
            0.35,
            1e-12
        ));
        assert!(close(
            reflectivity(&r(0.2, 0.8, 1.0), cos, 1.0, DVec3::ONE).x,
            0.5,
            1e-12
        ));
        // {0,1 fresnel} with ior 1.5 at normal incidence → 0.04.
        let mut f = r(0.0, 1.0, 1.0);
        f.fresnel = true;
        assert!(close(reflectivity(&f, 1.0, 1.5, DVec3::ONE).x, 0.04, 1e-12));
        // {0.5 metallic} with pigment (1,.5,0) at normal incidence → (0.5, 0.25, 0).
        let mut m = r(0.5, 0.5, 1.0);
        m.metallic = 1.0;
        let c = reflectivity(&m, 1.0, 1.0, DVec3::new(1.0, 0.5, 0.0));
        assert!(
            close(c.x, 0.5, 1e-9) && close(c.y, 0.25, 1e-3) && close(c.z, 0.0, 1e-2),
            "{c}"
        );
    }

    #[test]
    fn interior_fade_without_power() {
        // Measured: POV-Ray 3.7 shows a clear sphere with `interior { fade_distance 1 }` (power 0)
        // over a white background at 0.5 (0.50000763 in a 16-bit render), at any depth.
        for d in [0.1, 1.8, 7.0] {
            assert_eq!(
                interior_fade_surface(d, 1.0, 0.0, DVec3::ZERO),
                DVec3::splat(0.5)
            );
        }
        // Shadow rays do not fade without a power; nothing fades without a distance.
        assert_eq!(interior_fade(1.8, 1.0, 0.0, DVec3::ZERO), DVec3::ONE);
        assert_eq!(
            interior_fade_surface(1.8, 0.0, 2.0, DVec3::ZERO),
            DVec3::ONE
        );
    }

    #[test]
    fn interior_fade_values() {
        // §3.7 ✔: 2 units, fade_distance 1, fade_power 2, colour <0,.5,1> → (0.2, 0.6, 1.0);
        // fade_power 1001 → exp(−(1−fc)·2) = (0.1353, 0.3679, 1).
        let fc = DVec3::new(0.0, 0.5, 1.0);
        let a = interior_fade(2.0, 1.0, 2.0, fc);
        assert!((a - DVec3::new(0.2, 0.6, 1.0)).length() < 1e-12);
        let b = interior_fade(2.0, 1.0, 1001.0, fc);
        assert!((b - DVec3::new(0.1353, 0.3679, 1.0)).length() < 1e-4);
        // §3.9 ✔: fade_distance .5, fade_power 2, colour <1,0,0> over 1 unit → (1, 0.2, 0.2).
        let c = interior_fade(1.0, 0.5, 2.0, DVec3::X);
        assert!((c - DVec3::new(1.0, 0.2, 0.2)).length() < 1e-12);
    }
}
