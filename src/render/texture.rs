//! Lowered pigments and textures, and colour map lookup (semantics reference §4.4).

use super::pattern::Pattern;
use crate::color::Color;
use glam::DVec3;

/// A colour map: entries ascending by value.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ColorMap {
    pub entries: Vec<(f64, Color)>,
}

impl ColorMap {
    /// POV-Ray's lookup: clamp at the ends, exact at entries, linear in between; with equal values
    /// the lower entry wins at exactly that value.
    pub fn lookup(&self, v: f64) -> Color {
        let e = &self.entries;
        match e.len() {
            0 => Color::BLACK,
            1 => e[0].1,
            _ => {
                if v <= e[0].0 {
                    return e[0].1;
                }
                let Some(i) = e.iter().position(|(x, _)| *x >= v) else {
                    return e[e.len() - 1].1;
                };
                if e[i].0 == v {
                    return e[i].1;
                }
                let (x0, c0) = e[i - 1];
                let (x1, c1) = e[i];
                c0.lerp(c1, (v - x0) / (x1 - x0))
            }
        }
    }
}

/// A lowered pigment.
#[derive(Debug, Clone, PartialEq)]
pub enum Pigment {
    Solid(Color),
    ColorMapped {
        pattern: Pattern,
        map: ColorMap,
    },
    /// Pigments selected (and blended) by a pattern.
    PigmentMapped {
        pattern: Pattern,
        map: Vec<(f64, Pigment)>,
    },
}

impl Pigment {
    /// The colour at a render-space point.
    pub fn eval(&self, p: DVec3) -> Color {
        match self {
            Pigment::Solid(c) => *c,
            Pigment::ColorMapped { pattern, map } => map.lookup(pattern.value(p)),
            Pigment::PigmentMapped { pattern, map } => {
                let v = pattern.value(p);
                let (a, b, s) = blend_entries(map.iter().map(|(x, _)| *x), v);
                let ca = map[a].1.eval(p);
                if s == 0.0 || a == b {
                    ca
                } else {
                    ca.lerp(map[b].1.eval(p), s)
                }
            }
        }
    }

    /// Whether the pigment is the same everywhere.
    pub fn is_constant(&self) -> bool {
        matches!(self, Pigment::Solid(_))
    }
}

/// The two entries of a blend map around `v` and the weight of the second (map lookup rules).
/// An empty map gives `(0, 0, 0)`; callers never build empty maps.
pub fn blend_entries(values: impl Iterator<Item = f64>, v: f64) -> (usize, usize, f64) {
    let vals: Vec<f64> = values.collect();
    if vals.len() <= 1 || v <= vals[0] {
        return (0, 0, 0.0);
    }
    match vals.iter().position(|x| *x >= v) {
        None => (vals.len() - 1, vals.len() - 1, 0.0),
        Some(i) if vals[i] == v => (i, i, 0.0),
        Some(i) => (i - 1, i, (v - vals[i - 1]) / (vals[i] - vals[i - 1])),
    }
}

/// One plain layer: a pigment and a finish (by index into the scene's finishes).
#[derive(Debug, Clone, PartialEq)]
pub struct PlainLayer {
    pub pigment: Pigment,
    pub finish: u32,
}

/// A texture layer.
#[derive(Debug, Clone, PartialEq)]
pub enum Layer {
    Plain(PlainLayer),
    /// A texture map: textures (scene indices) blended by a pattern.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn color_map_lookup() {
        // §4.4 ✔: [0.25 red][0.75 blue].
        let m = ColorMap {
            entries: vec![
                (0.25, Color::rgb(1.0, 0.0, 0.0)),
                (0.75, Color::rgb(0.0, 0.0, 1.0)),
            ],
        };
        assert_eq!(m.lookup(0.1), Color::rgb(1.0, 0.0, 0.0));
        assert_eq!(m.lookup(0.9), Color::rgb(0.0, 0.0, 1.0));
        assert_eq!(m.lookup(0.5), Color::rgb(0.5, 0.0, 0.5));
        // A hard step: the lower entry is used at exactly that value.
        let s = ColorMap {
            entries: vec![
                (0.0, Color::BLACK),
                (0.5, Color::BLACK),
                (0.5, Color::WHITE),
                (1.0, Color::WHITE),
            ],
        };
        assert_eq!(s.lookup(0.5), Color::BLACK);
        assert_eq!(s.lookup(0.5001), Color::WHITE);
    }
}
