//! Shading of a hit whose texture has a compiled solid shade ([`crate::render::shade_plan`]): one
//! plain layer without normal perturbation lit by point lights.
//!
//! The arithmetic of [`Tracer::shade_one_layer`] in the same order, with what the plan fixed at
//! lowering taken out of the hit: a single-colour pigment's opacity, ambient and emission and the
//! layer's filter are constants; lights are plain points (position, colour, shadowless); there is no normal
//! perturbation, `crand`, metallic tint, area light or spectral band to test for. The phong mirror
//! direction is computed once per hit rather than once per light. A test compares the colours with
//! the general path bit for bit.

use glam::DVec3;

use super::{RayState, Surface, Tracer, exact, mirror};
use crate::color::{Color, gray};
use crate::render::csg::RayKind;
use crate::render::light::LightSample;
use crate::render::shade::{self, EPSILON};
use crate::render::shade_plan::{PigmentTerms, SolidShade, SolidTerms};
use crate::stats;

impl Tracer<'_> {
    /// Whether the settings let the solid path shade (the others it reads per hit).
    #[inline]
    pub(super) fn solid_path_on(&self) -> bool {
        let s = &self.scene.settings;
        !(s.adc_bailout >= 1.0 || s.quality.ambient_only)
    }

    /// The colour of the mirror ray at `sf` for incoming `i` and shading normal `n`, one level
    /// below `st`, of weight `weight` (total internal and plain reflection spawn it alike).
    #[inline(always)]
    fn trace_mirror(&self, i: DVec3, n: DVec3, sf: &Surface, st: &RayState, weight: f64) -> Color {
        let dir = mirror(i, n, sf.nraw);
        let rst = RayState {
            level: st.level + 1,
            weight,
            kind: RayKind::Reflection,
            ..st.clone()
        };
        let (ray, tmin) = sf.spawn(dir);
        self.trace(&ray, tmin, &rst, false)
    }

    /// [`Tracer::shade_one_layer`] for a texture with the solid shade `plan`.
    #[inline(never)]
    pub(super) fn shade_solid(&self, plan: &SolidShade, sf: &Surface, st: &RayState) -> Color {
        let scene = self.scene;
        let settings = &scene.settings;
        let prim = &scene.geometry.prims[sf.hit.prim as usize];
        let (p, i, n) = (sf.p, sf.i, sf.n);
        let fin = &scene.finishes[plan.finish as usize];
        let terms = match &plan.terms {
            SolidTerms::Constant(k) => *k,
            SolidTerms::Checker { pattern, terms } => terms[pattern.raw_index(sf.tp)],
            SolidTerms::PerHit => {
                PigmentTerms::new(plan.pigment.eval_uv(sf.tp, sf.uv), fin, settings)
            }
        };
        let rgb = terms.rgb;

        // Reflectivity, reflected-ray weight and `1/exponent` (the layer's normal is `n`).
        let mut reflection: Option<(DVec3, f64, f64)> = None;
        let mut r_l = DVec3::ZERO;
        if plan.reflects && settings.quality.reflections {
            let cos_view = -i.dot(n);
            let eta = if fin.reflection.fresnel {
                self.fresnel_ior(st.interiors, prim.interior)
            } else {
                1.0
            };
            r_l = shade::reflectivity(&fin.reflection, cos_view, eta, rgb);
            if r_l != DVec3::ZERO {
                reflection = Some((r_l, st.weight * 1.0, fin.reflection.inv_exponent));
            }
        }

        let att = terms.att;
        let mut local = terms.ambient;
        let rv = shade::mirrored_view(i, n);
        let shadows = settings.quality.shadows;
        let double = prim.flags.double_illuminate;
        let start = sf.shadow_start();
        for light in &scene.shade_plan.lights {
            let to_light = light.location - p;
            let d = to_light.length();
            if d.is_nan() || d <= 0.0 {
                continue;
            }
            let dir = to_light / d;
            let cos = n.dot(dir);
            let mut backside = false;
            if !double && cos < EPSILON {
                if fin.diffuse_back != 0.0 {
                    backside = true;
                } else {
                    continue;
                }
            }
            let lc = if light.shadowless || !shadows {
                light.color
            } else {
                let sample = LightSample {
                    dir,
                    distance: d,
                    color: light.color,
                };
                light.color * self.shadow_filter(start, &sample)
            };
            if lc == DVec3::ZERO {
                continue;
            }
            let dk = if backside {
                fin.diffuse_back
            } else {
                fin.diffuse
            };
            if dk > 0.0 {
                let intensity = dk * att * shade::diffuse_intensity(cos, fin.brilliance);
                local += lc * rgb * intensity;
            }
            if !backside && !light.shadowless && cos > 0.0 && plan.highlights {
                // A phong highlight too faint to change `local` is not computed: the same bits
                // without the `powf` (the plan has a cutoff only for finishes without specular).
                if let Some(cut) = &plan.phong_cutoff
                    && cut.negligible(rv.dot(dir), lc, local)
                {
                    continue;
                }
                // No metallic tint: the plan has none (its factor is exactly one).
                let mut h = 0.0;
                if fin.phong > 0.0 {
                    h += shade::phong_mirrored(rv, dir, fin.phong, fin.phong_size);
                }
                if fin.specular > 0.0 {
                    h += shade::specular(i, n, dir, fin.specular, fin.specular_exponent);
                }
                local += lc * h;
            }
        }
        // The layer list's running sums, which start at zero (result) and one (filter).
        let result = DVec3::ZERO + local;
        let mut fil = terms.filter;
        if fin.conserve_energy {
            fil *= (DVec3::ONE - r_l).min(DVec3::ONE);
        }
        let trans = gray(fil).abs().min(1.0);
        self.transmit_and_reflect_solid(sf, st, prim.interior, fil, trans, result, reflection)
    }

    /// [`Tracer::transmit_and_reflect`] (with [`Tracer::refract`]) for the solid path: one layer
    /// whose normal is the surface's, no interior fade (its factor is exactly one), no dispersion
    /// and so no spectral band. Child rays that [`Tracer::trace`] would refuse are not spawned:
    /// their black enters the same sums.
    #[allow(clippy::too_many_arguments)]
    fn transmit_and_reflect_solid(
        &self,
        sf: &Surface,
        st: &RayState,
        interior: u32,
        fil: DVec3,
        trans: f64,
        mut result: DVec3,
        reflection: Option<(DVec3, f64, f64)>,
    ) -> Color {
        let settings = &self.scene.settings;
        let (i, n) = (sf.i, sf.n);
        let mut out_t = 0.0;
        let mut tir = false;
        if self.scene.features.transparency
            && settings.quality.refractions
            && trans > settings.adc_bailout
        {
            // Leaving the innermost interior, the container is a prefix of this one: no copy.
            let owned;
            let (eta, interiors) = match st.interiors.split_last() {
                Some((&last, outer)) if last == interior && !outer.contains(&interior) => {
                    let ior = |k: u32| self.scene.interiors[k as usize].ior;
                    // A `match`: `map_or` stayed a call here (callgrind).
                    let next = match outer.last() {
                        Some(&k) => ior(k),
                        None => 1.0,
                    };
                    (ior(interior) / next, outer)
                }
                _ => {
                    let cr = self.crossing(st.interiors, interior);
                    owned = cr.interiors;
                    (cr.eta, &owned[..])
                }
            };
            // The general path's `gray(fade)` with the fade of one.
            let gray_fade = gray(DVec3::ONE);
            let kind = if st.kind == RayKind::Reflection {
                RayKind::Reflection
            } else {
                RayKind::Primary
            };
            // Rays `trace` would refuse bring its black without being spawned (the totally
            // reflected ray has the transmitted weight too).
            let weight = st.weight * fil.abs().max_element();
            if (eta - 1.0).abs() < EPSILON {
                stats::bump(stats::ray::TRANSMITTED);
                let tc = if self.refuses(st.level, weight) {
                    Color::BLACK
                } else {
                    let tst = RayState {
                        weight,
                        kind,
                        interiors,
                        ..st.clone()
                    };
                    let (ray, tmin) = sf.spawn(i);
                    self.trace(&ray, tmin, &tst, true)
                };
                result += tc.rgb_vec() * fil;
                out_t = gray_fade * tc.t * trans;
            } else {
                let refused = self.refuses(st.level, weight);
                let c = -i.dot(n);
                let k = 1.0 + eta * eta * (c * c - 1.0);
                if k < 0.0 {
                    stats::bump(stats::ray::INTERNAL_REFLECTED);
                    tir = true;
                    let tc = if refused {
                        Color::BLACK
                    } else {
                        self.trace_mirror(i, n, sf, st, weight)
                    };
                    result += tc.rgb_vec();
                } else {
                    stats::bump(stats::ray::REFRACTED);
                    let tc = if refused {
                        Color::BLACK
                    } else {
                        let dir =
                            exact::try_normalize(i * eta + n * (eta * c - k.sqrt())).unwrap_or(i);
                        let tst = RayState {
                            level: st.level + 1,
                            weight,
                            kind,
                            interiors,
                            ..st.clone()
                        };
                        let (ray, tmin) = sf.spawn(dir);
                        self.trace(&ray, tmin, &tst, false)
                    };
                    result += tc.rgb_vec() * fil;
                    out_t = gray_fade * tc.t * trans;
                }
            }
        }

        if let Some((r, w, inv_exp)) = reflection
            && !tir
        {
            stats::bump(stats::ray::REFLECTED);
            let weight = w * r.abs().max_element();
            let rc = if self.refuses(st.level, weight) {
                Color::BLACK.rgb_vec()
            } else {
                self.trace_mirror(i, n, sf, st, weight).rgb_vec()
            };
            let rc = if inv_exp == 1.0 {
                rc
            } else {
                rc.max(DVec3::ZERO).powf(inv_exp)
            };
            result += r * rc;
        }

        let result = if exact::all_finite(result) {
            result
        } else {
            DVec3::ZERO
        };
        Color::rgbft(result.x, result.y, result.z, 0.0, out_t)
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::super::{BOUND_HUGE, Tracer};
    use crate::lower::LowerOptions;
    use crate::render::csg::RayKind;
    use crate::render::ray::Ray;
    use crate::render::shade_plan::{ShadePlan, SolidTerms};

    /// Whole ray trees traced with the scene's plan give the colours they give without it (every
    /// hit through the general path), bit for bit, on rays all over `src`; returns how many camera
    /// rays met a surface with a solid shade first.
    fn same_as_one_layer(src: &str) -> usize {
        let scene = crate::render::tests::from_text(src, &LowerOptions::default());
        let mut general = scene.clone();
        general.shade_plan = ShadePlan::default();
        let (fast, slow) = (Tracer::new(&scene), Tracer::new(&general));
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut solid = 0;
        for _ in 0..4000 {
            let origin = DVec3::new(next() * 3.0, next() * 1.5 + 2.0, next() * 2.0 - 5.0);
            let Some(dir) = (DVec3::new(next() * 0.6, next() * 0.5 - 0.3, 1.0)).try_normalize()
            else {
                continue;
            };
            let ray = Ray::new(origin, dir);
            let container = fast.camera_container(origin);
            let bits = |c: crate::color::Color| [c.r, c.g, c.b, c.f, c.t].map(f64::to_bits);
            let a = fast.trace_primary(&ray, &container);
            let b = slow.trace_primary(&ray, &container);
            assert_eq!(bits(a), bits(b), "ray {ray:?}");
            if let Some(hit) = scene
                .geometry
                .closest(&ray, 1e-9, BOUND_HUGE, RayKind::Primary)
            {
                let (_, back) = fast.surface(&ray, &hit);
                solid += usize::from(
                    scene
                        .shade_plan
                        .solid(fast.texture_of(&hit, back))
                        .is_some(),
                );
            }
        }
        solid
    }

    #[test]
    fn solid_textures_shade_as_one_layer() {
        let n = same_as_one_layer(
            "global_settings { assumed_gamma 1 max_trace_level 6 ambient_light <0.9, 1, 1.1> }
             camera { location <0, 2, -6> look_at 0 }
             light_source { <-3, 6, -4> color rgb 1 }
             light_source { <4, 5, -6> color rgb 0.25 shadowless }
             light_source { <0, 9, 2> color rgb 0 }
             plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 }
                     finish { reflection 0.2 } }
             plane { x, -2.5 pigment { checker color rgbf <0.9, 0.2, 0.1, 0.3> color rgb 0.3
                                       scale 0.7 rotate <10, 30, 5> translate 0.2 }
                     finish { ambient 0.1 diffuse 0.7 phong 0.4 } }
             plane { x, 3.5 pigment { checker scale 0.5 } }
             plane { z, 6 pigment { color rgb <0.4, 0.5, 0.6> } finish { ambient 0.3 emission 0.05 } }
             sphere { <-1.3, 0.8, -0.6>, 0.8 pigment { color rgb <0.9, 0.25, 0.15> }
                      finish { specular 0.4 roughness 0.02 phong 0.3 phong_size 30 brilliance 1.7 } }
             sphere { <1.2, 0.6, 1.2>, 0.6 pigment { color rgbf <0.2, 0.7, 0.3, 0.6> }
                      finish { phong 0.8 phong_size 120 reflection { 0.1, 0.7 fresnel } conserve_energy }
                      interior { ior 1.4 } }
             difference { sphere { <0.2, 1, -1.5>, 0.7 } sphere { <0.2, 1, -1.5>, 0.64 }
                      pigment { color rgbf <1, 1, 1, 0.96> }
                      finish { diffuse 0.02 reflection { 0.02, 0.6 fresnel } phong 1 phong_size 250
                               conserve_energy }
                      interior { ior 1.5 } }
             box { <-0.3, 0, -2.2>, <0.3, 1.6, -1.6> rotate y*30 pigment { color rgbt <0.9, 0.8, 0.3, 0.3> }
                   finish { diffuse 0.6, 0.3 } double_illuminate }
             cylinder { <2.6, 0, -1.8>, <2.6, 2.2, -1.8>, 0.25 pigment { color rgb 0.5 }
                        finish { reflection { 0.3 falloff 2 } } }",
        );
        assert!(n > 2500, "the rays meet solid surfaces ({n})");
    }

    #[test]
    fn complex_lights_and_textures_have_no_solid_shade() {
        let scene = |s: &str| crate::render::tests::from_text(s, &LowerOptions::default());
        let spot = scene(
            "light_source { <0, 5, 0> color rgb 1 spotlight point_at 0 }
             sphere { 0, 1 pigment { color rgb 1 } }",
        );
        assert!(spot.shade_plan.textures.is_empty());
        let plain = scene(
            "light_source { <0, 5, 0> color rgb 1 }
             sphere { 0, 1 pigment { color rgb 1 } finish { metallic } }
             sphere { 0, 1 pigment { color rgb 1 } normal { bumps 0.3 } }
             sphere { 0, 1 pigment { color rgb 1 } finish { crand 0.1 } }
             sphere { 0, 1 pigment { bozo } }
             sphere { 0, 1 pigment { color rgb 1 } finish { phong 1 } }
             sphere { 0, 1 pigment { checker color rgb 1 color rgb 0 scale 2 rotate y*20 } }
             sphere { 0, 1 pigment { checker color rgb 1 color rgb 0 warp { repeat x*2 } } }
             sphere { 0, 1 pigment { checker color rgb 1 color rgb 0 turbulence 0.3 } }",
        );
        let shades: Vec<_> = (plain.geometry.prims.iter())
            .map(|p| {
                plain.shade_plan.solid(p.texture).map(|s| match s.terms {
                    SolidTerms::Constant(_) => "constant",
                    SolidTerms::Checker { .. } => "checker",
                    SolidTerms::PerHit => "per hit",
                })
            })
            .collect();
        assert_eq!(
            shades,
            [
                None,
                None,
                None,
                Some("per hit"),
                Some("constant"),
                Some("checker"),
                Some("per hit"),
                Some("per hit")
            ]
        );
    }
}
