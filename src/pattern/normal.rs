//! Bump normals of patterns, as POV-Ray's `Perturb_Normal` computes them (`texture/normal.cpp`).

use glam::{DVec2, DVec3};

use super::noise::{cycloidal, dnoise, noise};
use super::warp::WarpOp;
use super::{Kind, NormalKind, Pattern, kinds};

/// POV-Ray's default `accuracy` (the sampling distance of the gradient of a pattern).
pub const DEFAULT_ACCURACY: f64 = 0.02;

/// POV-Ray's four sampling directions (a regular tetrahedron) for pattern gradients.
const PYRAMID: [DVec3; 4] = [
    DVec3::new(0.942809041, -0.333333333, 0.0),
    DVec3::new(-0.471404521, -0.333333333, 0.816496581),
    DVec3::new(-0.471404521, -0.333333333, -0.816496581),
    DVec3::new(0.0, 1.0, 0.0),
];

/// The perturbed normal of a `normal { pattern amount … }` layer at world point `p` with unit
/// normal `n` (both in the space the pattern's transforms start from). `amount` is the bump size
/// (POV-Ray's default 0.5), `accuracy` the gradient sampling distance ([`DEFAULT_ACCURACY`]).
///
/// Bumps, dents, ripples, waves, wrinkles and quilted use POV-Ray's own normal functions; every
/// other pattern uses the sampled gradient of its value (after frequency and wave form), passed
/// through `slope_map` when there is one (`(value, <height, slope>)` entries). The result is
/// normalized, as POV-Ray's caller normalizes it.
pub fn normal_perturbation(
    pattern: &Pattern,
    p: DVec3,
    n: DVec3,
    amount: f64,
    accuracy: f64,
    slope_map: Option<&[(f64, DVec2)]>,
) -> DVec3 {
    // POV-Ray stores the bump size and the accuracy in single precision.
    let amount = amount as f32 as f64;
    let delta = accuracy as f32 as f64;
    let mut np = pattern.normal_to_pattern(n);
    let tp = pattern.warp_point(p);
    match pattern.normal_kind {
        NormalKind::Bumps => np += dnoise(tp) * amount,
        NormalKind::Dents => {
            let v = noise(tp, pattern.noise_generator);
            np += dnoise(tp) * (v * v * v * amount);
        }
        NormalKind::Ripples | NormalKind::Waves => {
            if let Some(w) = &pattern.wave_sources {
                let count = w.sources.len() as f64;
                let waves = pattern.normal_kind == NormalKind::Waves;
                for (src, f) in w.sources.iter().zip(&w.frequencies) {
                    let d = tp - *src;
                    let mut length = d.length();
                    if length == 0.0 {
                        length = 1.0;
                    }
                    let scalar = if waves {
                        cycloidal(length * pattern.frequency * f + pattern.phase) * amount / f
                    } else {
                        cycloidal(length * pattern.frequency + pattern.phase) * amount
                    };
                    np += d * (scalar / (length * count));
                }
            }
        }
        NormalKind::Wrinkles => {
            let mut result = DVec3::ZERO;
            let mut scale = 1.0;
            for _ in 0..10 {
                let v = dnoise(tp * scale);
                result.x += (v.x / scale).abs();
                result.y += (v.y / scale).abs();
                result.z += (v.z / scale).abs();
                scale *= 2.0;
            }
            np += result * amount;
        }
        NormalKind::Quilted => {
            if let Kind::Quilted { control0, control1 } = pattern.kind {
                np += kinds::quilted_vector(tp, control0, control1) * amount;
            }
        }
        NormalKind::Sampled => {
            // POV-Ray's "fudge factor" and accuracy scaling.
            let a = amount * -5.0 * (0.02 / delta);
            for d in PYRAMID {
                let mut v = pattern.value_at_warped(tp + d * delta);
                if let Some(map) = slope_map {
                    v = slope_map_value(map, v);
                }
                np += d * (v * a);
            }
        }
    }
    pattern.normal_from_pattern(np).normalize_or_zero()
}

/// POV-Ray's `Do_Slope_Map`: the height of the slope map at `v`, a Hermite cubic between entries.
pub fn slope_map_value(map: &[(f64, DVec2)], v: f64) -> f64 {
    if map.is_empty() {
        return v;
    }
    let values: Vec<f64> = map.iter().map(|e| e.0).collect();
    let (prev, cur, t) = super::map_search(&values, v);
    if prev == cur {
        return map[cur].1.x;
    }
    let (a, b) = (map[prev].1, map[cur].1);
    let tt = t * t;
    let ttt = tt * t;
    let mut rv = ttt * (a.y + b.y + 2.0 * (a.x - b.x));
    rv += -tt * (2.0 * a.y + b.y + 3.0 * (a.x - b.x));
    rv += t * a.y + a.x;
    rv
}

impl Pattern {
    /// A normal in the space the pattern's chain starts from → pattern space, through the
    /// transform links in chain order (POV-Ray's `Warp_Normal`; normalized before and after).
    pub fn normal_to_pattern(&self, n: DVec3) -> DVec3 {
        let mut t = n.normalize_or_zero();
        for w in &self.warps {
            if let WarpOp::Affine { normal_in, .. } = w {
                t = *normal_in * t;
            }
        }
        t.normalize_or_zero()
    }

    /// A pattern-space normal back through the transform links in reverse order (POV-Ray's
    /// `UnWarp_Normal`; normalized before and after).
    pub fn normal_from_pattern(&self, n: DVec3) -> DVec3 {
        let mut t = n.normalize_or_zero();
        for w in self.warps.iter().rev() {
            if let WarpOp::Affine { normal_out, .. } = w {
                t = *normal_out * t;
            }
        }
        t.normalize_or_zero()
    }
}
