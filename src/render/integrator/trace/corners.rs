//! Mesh triangles with a texture per corner (POV-Ray's `Mesh::Determine_Textures`): each of the
//! three textures is shaded in full and the colours are blended by the hit's barycentric weights.
//!
//! POV-Ray computes each corner's weight as `1 − t`, where `t` is how far the hit lies along the line
//! from that corner to the opposite edge (its `Calculate_Smooth_T`, in the mesh's object space, in
//! single precision), normalises the three to sum to 1, and skips a texture whose weight is below
//! `adc_bailout` (without renormalising the others). Shadow rays blend the textures' filters the same
//! way, times the sum of the weights (the filter channel of the blended colour).

use glam::DVec3;

use super::{Hit, Layers, RayState, Surface, Tracer};
use crate::color::Color;
use crate::render::shapes::{CornerTextures, Shape};

/// POV-Ray's `EPSILON` in `Calculate_Smooth_T`.
const EPSILON: f64 = 1e-10;

/// How far `p` lies from `a` towards the edge `b`–`c`, along the line from `a` through `p`
/// (0 at `a`, 1 on the edge). Degenerate configurations give 0, as POV-Ray's.
fn smooth_t(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (pa, bc, ba) = (p - a, b - c, b - a);
    // Solve p − a = r·(b − a) + s·... in the best-conditioned coordinate plane.
    let dm1 = pa.x * bc.y - pa.y * bc.x;
    let dm2 = pa.x * bc.z - pa.z * bc.x;
    let dm3 = pa.y * bc.z - pa.z * bc.y;
    let s = if dm1 * dm1 >= EPSILON {
        (pa.x * ba.y - pa.y * ba.x) / dm1
    } else if dm2 * dm2 >= EPSILON {
        (pa.x * ba.z - pa.z * ba.x) / dm2
    } else if dm3 * dm3 >= EPSILON {
        (pa.y * ba.z - pa.z * ba.y) / dm3
    } else {
        return 0.0;
    };
    // Where the line from a through p meets the edge.
    let q = b + (c - b) * s;
    let qa = q - a;
    if qa.x * qa.x >= EPSILON {
        pa.x / qa.x
    } else if qa.y * qa.y >= EPSILON {
        pa.y / qa.y
    } else if qa.z * qa.z >= EPSILON {
        pa.z / qa.z
    } else {
        0.0
    }
}

/// The three corner weights of object-space point `p`, normalised (single precision, as POV-Ray's).
fn corner_weights(p: DVec3, v: &[DVec3; 3]) -> [f64; 3] {
    let w = [
        1.0 - smooth_t(p, v[0], v[1], v[2]) as f32,
        1.0 - smooth_t(p, v[1], v[2], v[0]) as f32,
        1.0 - smooth_t(p, v[2], v[0], v[1]) as f32,
    ];
    let inv = 1.0 / (w[0] + w[1] + w[2]);
    w.map(|x| (x * inv) as f64)
}

impl<'a> Tracer<'a> {
    /// The corner textures of a hit and the corners' weights, if its face has them (and the
    /// interior texture does not take over).
    fn corners_of(
        &self,
        hit: &Hit,
        p: DVec3,
        back: bool,
    ) -> Option<(&'a CornerTextures, [f64; 3])> {
        let prim = &self.scene.geometry.prims[hit.prim as usize];
        if back && prim.interior_texture.is_some() {
            return None;
        }
        let Shape::Mesh {
            textures, corners, ..
        } = &prim.shape.shape
        else {
            return None;
        };
        let slot = (hit.shape.face_texture? as usize).checked_sub(textures.len())?;
        let c = corners.get(slot)?;
        let p_obj = match &prim.shape.placement {
            Some(pl) => pl.object_from_render.transform_point3(p),
            None => p,
        };
        Some((c, corner_weights(p_obj, &c.vertices)))
    }

    /// The blended shading of a corner-textured hit, or `None` for any other hit.
    pub(super) fn shade_corners(&self, sf: &Surface, st: &RayState, back: bool) -> Option<Color> {
        let (c, w) = self.corners_of(sf.hit, sf.p, back)?;
        let mut rgb = DVec3::ZERO;
        let mut t = 0.0;
        for (&tex, &w) in c.textures.iter().zip(&w) {
            if w < self.scene.settings.adc_bailout {
                continue;
            }
            let col = self.shade_texture(tex, sf, st);
            rgb += col.rgb_vec() * w;
            t += col.t * w;
        }
        Some(Color::rgbft(rgb.x, rgb.y, rgb.z, 0.0, t))
    }

    /// The filter a shadow ray picks up at a corner-textured hit (`tq`, `uv`: where its patterns
    /// are evaluated), or `None` for any other hit.
    pub(super) fn corner_filter(
        &self,
        hit: &Hit,
        q: DVec3,
        tq: DVec3,
        uv: glam::DVec2,
        back: bool,
        layers: &mut Layers<'a>,
    ) -> Option<DVec3> {
        let (c, w) = self.corners_of(hit, q, back)?;
        let mut sum = DVec3::ZERO;
        let mut total = 0.0;
        for (&tex, &w) in c.textures.iter().zip(&w) {
            if w < self.scene.settings.adc_bailout {
                continue;
            }
            layers.clear();
            self.collect_layers(tex, tq, layers);
            let mut f = DVec3::ONE;
            for (layer, tq) in layers.iter() {
                let c = layer.pigment.eval_uv(*tq, uv);
                f *= c.shadow_filter();
            }
            sum += f * w;
            total += w;
        }
        Some(sum * total)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_are_barycentric() {
        let v = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.0, 1.0, 0.5),
        ];
        let p = v[0] * 0.2 + v[1] * 0.5 + v[2] * 0.3;
        let w = corner_weights(p, &v);
        for (a, b) in w.iter().zip([0.2, 0.5, 0.3]) {
            assert!((a - b).abs() < 1e-6, "{w:?}");
        }
        // At a corner, all weight is that corner's.
        let w = corner_weights(v[1], &v);
        assert!((w[1] - 1.0).abs() < 1e-6 && w[0].abs() < 1e-6 && w[2].abs() < 1e-6);
    }

    #[test]
    fn tiny_triangles_degenerate_as_povray() {
        // Every determinant below POV-Ray's EPSILON: t = 0 for every corner, equal weights.
        let v = [
            DVec3::ZERO,
            DVec3::new(1e-4, 0.0, 0.0),
            DVec3::new(0.0, 1e-4, 0.0),
        ];
        let w = corner_weights(DVec3::new(2e-5, 3e-5, 0.0), &v);
        for x in w {
            assert!((x - 1.0 / 3.0).abs() < 1e-6, "{w:?}");
        }
    }
}
