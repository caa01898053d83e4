//! Shading of a hit whose texture is one plain layer (most textures of most scenes).
//!
//! The same arithmetic as [`Tracer::shade_layers`] on a one-entry layer list, in the same order,
//! without what only several layers need: each light is seen once, so it is sampled and its
//! shadow traced on the spot, with no per-light state kept for the layers below; the filter
//! starts at one. A test renders scenes both ways and compares the colours bit for bit.
//!
//! What we measured (callgrind, focal-blur scene of `bench-sampling`, 17,112 hits): shading a hit
//! without its shadow ray cost about 1,000 instructions through the layer list; this path saves
//! about 135 of them (the per-light state buffer, initialised for every hit and read and written
//! back per light), one light term per hit instead of one per light about 30 more a light.

use glam::DVec3;

use super::{LightTerm, RayState, Reflected, Surface, Tracer};
use crate::color::{Color, gray};
use crate::render::shade::{self, EPSILON};
use crate::render::texture::PlainLayer;

impl Tracer<'_> {
    /// [`Tracer::shade_layers`] for the single layer `layer` evaluated at `tp`.
    pub(super) fn shade_one_layer(
        &self,
        layer: &PlainLayer,
        tp: DVec3,
        sf: &Surface,
        st: &RayState,
    ) -> Color {
        let scene = self.scene;
        let settings = &scene.settings;
        // The layer loop would skip the layer (`trans` starts at 1), or show it unlit: rare
        // settings, left to the general code.
        if settings.adc_bailout >= 1.0 || settings.quality.ambient_only {
            return self.shade_layers(&[(layer, tp)], sf, st);
        }
        let features = &scene.features;
        let prim = &scene.geometry.prims[sf.hit.prim as usize];
        let (p, i) = (sf.p, sf.i);
        let n = match &layer.normal {
            Some(normal) if settings.quality.normals => self.layer_normal(normal, tp, sf),
            _ => sf.n,
        };
        let c = layer.pigment.eval_uv(tp, sf.uv);
        let fin = &scene.finishes[layer.finish as usize];
        let rgb = c.rgb_vec();

        let mut reflection: Option<Reflected> = None;
        let mut r_l = DVec3::ZERO;
        if features.reflection && settings.quality.reflections && fin.reflection.is_active() {
            let cos_view = -i.dot(n);
            let eta = if fin.reflection.fresnel {
                self.fresnel_ior(st.interiors, prim.interior)
            } else {
                1.0
            };
            r_l = shade::reflectivity(&fin.reflection, cos_view, eta, rgb);
            if r_l != DVec3::ZERO {
                // The layer list weighs this by the transmission above the layer: 1 here.
                reflection = Some((r_l, st.weight * 1.0, n, fin.reflection.inv_exponent));
            }
        }

        let att = shade::opacity(rgb, c.f, c.t, settings.legacy);
        let mut local = rgb * fin.ambient * settings.ambient_light * att + rgb * fin.emission * att;
        // One term for all lights (built per light, it cost about 30 instructions a light).
        let mut term = LightTerm {
            fin,
            att,
            rgb,
            p,
            i,
            n,
            light: 0,
            shadowless: false,
        };
        for (j, light) in scene.lights.iter().enumerate() {
            let full_area = match &light.area {
                Some(a) if a.full_area && settings.quality.area_lights => Some(&**a),
                _ => None,
            };
            let sample = match full_area {
                None => light.sample(p),
                Some(_) => light.sample_unattenuated(p),
            };
            let Some(sample) = sample else { continue };
            let cos = n.dot(sample.dir);
            let mut backside = false;
            if !prim.flags.double_illuminate && cos < EPSILON && full_area.is_none() {
                if fin.diffuse_back != 0.0 {
                    backside = true;
                } else {
                    continue;
                }
            }
            let lc = if light.shadowless || !settings.quality.shadows {
                sample.color
            } else {
                match &light.area {
                    Some(_) if settings.quality.area_lights => {
                        self.area_shadow(j, sf.shadow_start(), &sample, st.light_points)
                    }
                    _ => sample.color * self.shadow_filter(sf.shadow_start(), &sample),
                }
            };
            if lc == DVec3::ZERO {
                continue;
            }
            term.light = j;
            term.shadowless = light.shadowless;
            match full_area {
                None => term.add(&mut local, sample.dir, lc, cos, backside),
                Some(_) => {
                    let double = prim.flags.double_illuminate;
                    let back = fin.diffuse_back != 0.0;
                    self.area_illumination(j, p, sample.dir, lc, st.light_points, |dir, c| {
                        let cos = n.dot(dir);
                        let backside = !double && cos < EPSILON;
                        if !backside || back {
                            let mut t = DVec3::ZERO;
                            term.add(&mut t, dir, c, cos, backside);
                            local += t;
                        }
                    });
                }
            }
        }
        // The layer list's running sums, which start at zero (result) and one (filter).
        let result = DVec3::ZERO + local;
        let mut fil = rgb * c.f + DVec3::splat(c.t);
        if fin.conserve_energy {
            fil *= (DVec3::ONE - r_l).min(DVec3::ONE);
        }
        let trans = gray(fil).abs().min(1.0);
        self.transmit_and_reflect(sf, st, n, fil, trans, result, reflection.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::super::{BOUND_HUGE, RayState, Tracer};
    use crate::lower::LowerOptions;
    use crate::render::area_light::LightPoints;
    use crate::render::csg::RayKind;
    use crate::render::ray::Ray;
    use crate::render::texture::Layer;

    /// The one-layer path gives the layer list's colour bit for bit on hits all over `src`.
    fn same_as_the_layer_list(src: &str) {
        let scene = crate::render::tests::from_text(src, &LowerOptions::default());
        let tracer = Tracer::new(&scene);
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut compared = 0;
        for _ in 0..3000 {
            let origin = DVec3::new(next() * 3.0, next() * 1.5 + 2.0, next() * 2.0 - 5.0);
            let Some(dir) = (DVec3::new(next() * 0.6, next() * 0.5 - 0.3, 1.0)).try_normalize()
            else {
                continue;
            };
            let ray = Ray::new(origin, dir);
            let container = tracer.camera_container(origin);
            let st = RayState {
                level: 1,
                weight: 1.0,
                kind: RayKind::Primary,
                interiors: &container,
                light_points: LightPoints::Grid,
                band: None,
            };
            let Some(hit) = scene
                .geometry
                .closest(&ray, 1e-9, BOUND_HUGE, RayKind::Primary)
            else {
                continue;
            };
            let (sf, back) = tracer.surface(&ray, &hit);
            let tex = tracer.texture_of(&hit, back);
            let [Layer::Plain(pl)] = scene.textures[tex as usize].layers.as_slice() else {
                continue;
            };
            let fast = tracer.shade_one_layer(pl, sf.tp, &sf, &st);
            let list = tracer.shade_layers(&[(pl, sf.tp)], &sf, &st);
            let bits = |c: crate::color::Color| [c.r, c.g, c.b, c.f, c.t].map(f64::to_bits);
            assert_eq!(bits(fast), bits(list), "ray {ray:?}");
            compared += 1;
        }
        assert!(
            compared > 1500,
            "the rays meet one-layer surfaces ({compared})"
        );
    }

    #[test]
    fn plain_materials_shade_as_the_layer_list() {
        same_as_the_layer_list(
            "camera { location <0, 2, -6> look_at 0 }
             light_source { <-3, 6, -4> color rgb 1 }
             light_source { <4, 5, -6> color rgb 0.25 shadowless }
             light_source { <0, 8, 0> color rgb <0.3, 0.2, 0.1> spotlight point_at 0 radius 20
                            falloff 35 tightness 5 fade_distance 4 fade_power 2 }
             plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 }
                     finish { reflection 0.2 crand 0.1 } }
             sphere { <-1.3, 0.8, -0.6>, 0.8 pigment { color rgb <0.9, 0.25, 0.15> }
                      finish { specular 0.4 roughness 0.02 metallic } }
             sphere { <1.2, 0.6, 1.2>, 0.6 pigment { color rgbf <0.2, 0.7, 0.3, 0.6> }
                      finish { phong 0.8 reflection { 0.1, 0.7 fresnel } conserve_energy }
                      interior { ior 1.4 } }
             box { <-0.3, 0, -2.2>, <0.3, 1.6, -1.6> rotate y*30 pigment { color rgbt <0.9, 0.8, 0.3, 0.3> }
                   finish { diffuse 0.6, 0.3 brilliance 2 } double_illuminate }
             cylinder { <2.6, 0, -1.8>, <2.6, 2.2, -1.8>, 0.25 pigment { bozo scale 0.2 }
                        normal { bumps 0.5 scale 0.1 } finish { ambient 0.3 emission 0.1 } }",
        );
    }

    #[test]
    fn area_lights_shade_as_the_layer_list() {
        same_as_the_layer_list(
            "camera { location <0, 2, -6> look_at 0 }
             light_source { <-3, 6, -4> color rgb 1 area_light x, z, 3, 3 adaptive 1 jitter }
             light_source { <3, 5, -3> color rgb 0.5 area_light x, y, 2, 2 area_illumination }
             plane { y, 0 pigment { color rgb 0.7 } }
             sphere { <-1, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.25, 0.15> } finish { phong 0.5 } }
             sphere { <1, 0.6, 0.5>, 0.6 pigment { color rgbf <0.2, 0.7, 0.3, 0.5> } }",
        );
    }
}
