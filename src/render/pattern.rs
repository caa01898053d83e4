//! Lowered patterns and normal perturbations: the renderer evaluates [`crate::pattern`] directly.
//!
//! A [`Pattern`] carries its whole placement (pigment/normal transforms are the first links of its
//! warp chain), so the tracer hands it world-space points (or the outer pattern's point for map
//! entries, as POV-Ray's `Warp_EPoint` does before a map lookup).

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::image_map::{ImageMap, bump_normal};

pub use crate::pattern::Pattern;
use crate::pattern::{map_search, normal_perturbation};

/// A lowered `normal {}`.
#[derive(Debug, Clone, PartialEq)]
pub enum Normal {
    /// A pattern used as a height field (or one of POV-Ray's own normal functions).
    Pattern {
        pattern: Pattern,
        /// `bump_size`.
        amount: f64,
        accuracy: f64,
        slope_map: Option<Vec<(f64, DVec2)>>,
    },
    /// `normal_map`: normals blended by a pattern, evaluated at the pattern's point.
    Mapped {
        pattern: Pattern,
        map: Vec<(f64, Normal)>,
    },
    /// `bump_map`: heights from the image at the pattern's point (the pattern only places it).
    BumpMap {
        pattern: Pattern,
        image: Arc<ImageMap>,
        amount: f64,
    },
    /// `uv_mapping`: the inner normal at the surface's `<u, v, 0>`.
    UvMapped(Box<Normal>),
}

impl Normal {
    /// The perturbed unit normal at point `p` for the unit normal `n` (POV-Ray's `Perturb_Normal`),
    /// on a surface without uv coordinates.
    pub fn perturb(&self, p: DVec3, n: DVec3) -> DVec3 {
        self.perturb_uv(p, n, DVec2::ZERO)
    }

    /// Whether the normal (or one inside it) is uv-mapped.
    pub fn uses_uv(&self) -> bool {
        match self {
            Normal::UvMapped(_) => true,
            Normal::Mapped { map, .. } => map.iter().any(|(_, n)| n.uses_uv()),
            _ => false,
        }
    }

    /// [`Normal::perturb`] on a surface whose uv coordinates at `p` are `uv`.
    pub fn perturb_uv(&self, p: DVec3, n: DVec3, uv: DVec2) -> DVec3 {
        match self {
            Normal::Pattern {
                pattern,
                amount,
                accuracy,
                slope_map,
            } => normal_perturbation(pattern, p, n, *amount, *accuracy, slope_map.as_deref()),
            Normal::Mapped { pattern, map } => {
                if map.is_empty() {
                    return n;
                }
                let tp = pattern.warp_point(p);
                let v = pattern.value_at_warped(tp);
                let values: Vec<f64> = map.iter().map(|e| e.0).collect();
                let (prev, cur, s) = map_search(&values, v);
                let np = pattern.normal_to_pattern(n);
                let mut out = map[cur].1.perturb_uv(tp, np, uv);
                if prev != cur {
                    let a = map[prev].1.perturb_uv(tp, np, uv);
                    out = out * s + a * (1.0 - s);
                }
                pattern.normal_from_pattern(out).normalize_or_zero()
            }
            Normal::BumpMap {
                pattern,
                image,
                amount,
            } => {
                let np = pattern.normal_to_pattern(n);
                let out = bump_normal(image, pattern.warp_point(p), np, *amount);
                pattern.normal_from_pattern(out).normalize_or_zero()
            }
            Normal::UvMapped(inner) => inner
                .perturb_uv(DVec3::new(uv.x, uv.y, 0.0), n, uv)
                .normalize_or_zero(),
        }
    }
}
