//! Lowered pigments and textures: colour maps, pigment maps and texture layers (reference §4.4).

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::image_map::{ImageMap, image_color};
use super::pattern::{Normal, Pattern};
use crate::color::Color;
pub use crate::desc::ColorMap;
use crate::pattern::{Kind, color_map_lookup, map_search};

/// A lowered pigment.
#[derive(Debug, Clone, PartialEq)]
pub enum Pigment {
    Solid(Color),
    /// A pattern looked up in a colour map (the pattern's default map when none was written).
    ColorMapped {
        pattern: Pattern,
        map: ColorMap,
    },
    /// Pigments selected (and blended) by a pattern, evaluated at the pattern's point.
    PigmentMapped {
        pattern: Pattern,
        map: Vec<(f64, Pigment)>,
    },
    /// `image_map`: the image's colour at the pattern's point (the pattern only places it).
    Image {
        pattern: Pattern,
        image: Arc<ImageMap>,
    },
    /// `uv_mapping`: the inner pigment at the surface's `<u, v, 0>`.
    UvMapped(Box<Pigment>),
}

impl Pigment {
    /// The colour at a point (world space, or the outer pattern's space inside a map), for
    /// surfaces without uv coordinates (uv-mapped parts see `<0, 0, 0>`).
    pub fn eval(&self, p: DVec3) -> Color {
        self.eval_uv(p, DVec2::ZERO)
    }

    /// The colour at a point of a surface whose uv coordinates there are `uv`.
    #[inline]
    pub fn eval_uv(&self, p: DVec3, uv: DVec2) -> Color {
        // A plain colour without a call (most pigments of most scenes).
        match self {
            Pigment::Solid(c) => *c,
            _ => self.eval_varying(p, uv),
        }
    }

    /// [`Pigment::eval_uv`] for pigments that are not a single colour.
    fn eval_varying(&self, p: DVec3, uv: DVec2) -> Color {
        match self {
            Pigment::Solid(c) => *c,
            Pigment::ColorMapped { pattern, map } => {
                if matches!(pattern.kind, Kind::Average) {
                    return average(map.entries.iter().map(|(v, c)| (*v, *c)));
                }
                color_map_lookup(map, pattern.value(p))
            }
            Pigment::PigmentMapped { pattern, map } => {
                let tp = pattern.warp_point(p);
                if matches!(pattern.kind, Kind::Average) {
                    return average(map.iter().map(|(v, pig)| (*v, pig.eval_uv(tp, uv))));
                }
                let v = pattern.value_at_warped(tp);
                let (a, b, s) = entry_search(map.iter().map(|e| e.0), v);
                let cb = map[b].1.eval_uv(tp, uv);
                if a == b {
                    cb
                } else {
                    let ca = map[a].1.eval_uv(tp, uv);
                    ca + (cb - ca) * s
                }
            }
            Pigment::Image { pattern, image } => image_color(image, pattern.warp_point(p)),
            Pigment::UvMapped(inner) => inner.eval_uv(DVec3::new(uv.x, uv.y, 0.0), uv),
        }
    }

    /// Whether the pigment (or a pigment inside it) is uv-mapped.
    pub fn uses_uv(&self) -> bool {
        match self {
            Pigment::UvMapped(_) => true,
            Pigment::PigmentMapped { map, .. } => map.iter().any(|(_, p)| p.uses_uv()),
            _ => false,
        }
    }

    /// Whether the pigment is the same everywhere.
    pub fn is_constant(&self) -> bool {
        matches!(self, Pigment::Solid(_))
    }
}

/// POV-Ray's `average` pattern: the entries weighted by their values (plain mean when all are 0).
fn average(entries: impl Iterator<Item = (f64, Color)>) -> Color {
    let mut sum = Color::rgbft(0.0, 0.0, 0.0, 0.0, 0.0);
    let mut total = 0.0;
    let mut count = 0usize;
    let mut plain = Color::rgbft(0.0, 0.0, 0.0, 0.0, 0.0);
    for (w, c) in entries {
        sum = sum + c * w;
        plain = plain + c;
        total += w;
        count += 1;
    }
    if total != 0.0 {
        sum * (1.0 / total)
    } else if count > 0 {
        plain * (1.0 / count as f64)
    } else {
        Color::BLACK
    }
}

/// The two entries of a blend map around `v` and the weight of the second (`a == b`: that entry
/// alone). The map must not be empty.
pub fn entry_search(values: impl Iterator<Item = f64>, v: f64) -> (usize, usize, f64) {
    // On the stack for maps of up to 16 entries: this runs for every hit on a mapped texture.
    let vals: smallvec::SmallVec<[f64; 16]> = values.collect();
    map_search(&vals, v)
}

/// One plain layer: a pigment, an optional normal and a finish (by index into the scene's finishes).
#[derive(Debug, Clone, PartialEq)]
pub struct PlainLayer {
    pub pigment: Pigment,
    pub normal: Option<Normal>,
    pub finish: u32,
}

/// A texture layer.
// Plain layers are what the tracer reads for nearly every hit; boxing them to shrink the rare map
// variant would add a pointer chase in the hot path.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Layer {
    Plain(PlainLayer),
    /// A texture map: textures (scene indices) blended by a pattern, evaluated at its point.
    Mapped {
        pattern: Pattern,
        map: Vec<(f64, u32)>,
    },
}

/// A texture: layers, **top first**.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    pub layers: Vec<Layer>,
}

impl Texture {
    /// Whether some plain layer is uv-mapped (texture maps refer to other textures by index,
    /// which lowering checks separately).
    pub fn uses_uv(&self) -> bool {
        self.layers.iter().any(|l| match l {
            Layer::Plain(pl) => {
                pl.pigment.uses_uv() || pl.normal.as_ref().is_some_and(Normal::uses_uv)
            }
            Layer::Mapped { .. } => false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pattern::Kind;

    #[test]
    fn pigment_map_blends_at_the_pattern_point() {
        // gradient x pigment_map { [0 red] [1 blue] }: halfway is the mean of the two.
        let map = vec![
            (0.0, Pigment::Solid(Color::rgb(1.0, 0.0, 0.0))),
            (1.0, Pigment::Solid(Color::rgb(0.0, 0.0, 1.0))),
        ];
        let p = Pigment::PigmentMapped {
            pattern: Pattern::new(Kind::Gradient(DVec3::X)),
            map,
        };
        let c = p.eval(DVec3::new(0.5, 0.0, 0.0));
        assert!((c.r - 0.5).abs() < 1e-12 && (c.b - 0.5).abs() < 1e-12 && c.g == 0.0);
        let c = p.eval(DVec3::new(0.25, 3.0, 0.0));
        assert!((c.r - 0.75).abs() < 1e-12, "{c:?}");
    }

    #[test]
    fn average_weights_entries() {
        let map = ColorMap {
            entries: vec![
                (1.0, Color::rgb(1.0, 0.0, 0.0)),
                (3.0, Color::rgb(0.0, 0.0, 1.0)),
            ],
        };
        let p = Pigment::ColorMapped {
            pattern: Pattern::new(Kind::Average),
            map,
        };
        let c = p.eval(DVec3::ZERO);
        assert!((c.r - 0.25).abs() < 1e-12 && (c.b - 0.75).abs() < 1e-12);
    }
}
