//! The tracer's side of area lights: averaged shadow visibility (POV-Ray's
//! `TraceAreaLightShadowRay`) and per-sample lighting for `area_illumination`
//! (`ComputeFullAreaDiffuseLight`).

use glam::{DVec2, DVec3};

use super::trace::{ShadowStart, Tracer};
use crate::render::area_light::{self, LightPoints};
use crate::render::light::LightSample;

/// Seed salts, so that shadows and `area_illumination` jitter independently.
const SHADOW_SALT: u64 = 0;
const ILLUMINATION_SALT: u64 = 1;

impl<'a> Tracer<'a> {
    /// The colour of an area light arriving at `p` after shadows: `centre.color` (the light as
    /// lowered at its centre) times the weighted mean shadow filter over the light's positions.
    /// `light` is the index of the light in the scene (it seeds the jitter).
    pub(crate) fn area_shadow(
        &self,
        light: usize,
        start: ShadowStart,
        centre: &LightSample,
        points: LightPoints,
    ) -> DVec3 {
        let p = start.p;
        let l = &self.scene.lights[light];
        let Some(a) = l.area.as_deref() else {
            return centre.color * self.shadow_filter(start, centre);
        };
        let axes = a.axes(centre.dir);
        let through = |offset: DVec3| match l.toward(p, offset) {
            Some((dir, distance)) => {
                let s = LightSample {
                    dir,
                    distance,
                    color: centre.color,
                };
                centre.color * self.shadow_filter(start, &s)
            }
            None => centre.color,
        };
        match points {
            LightPoints::Explicit(pts) if !pts.is_empty() => {
                let sum: DVec3 = pts.iter().map(|&s| through(a.unit_offset(axes, s))).sum();
                sum / pts.len() as f64
            }
            LightPoints::Sobol { .. } | LightPoints::Sequences { .. } => {
                match points.sobol_point(light) {
                    Some(s) => through(a.grid_limit_offset(axes, s)),
                    None => centre.color * self.shadow_filter(start, centre),
                }
            }
            _ => {
                let seed = a
                    .jitter
                    .then(|| area_light::jitter_seed(p, light, SHADOW_SALT));
                area_light::adaptive_average(a.size1, a.size2, a.adaptive, |u, v| {
                    let (gu, gv) = grid_point(seed, u, v);
                    through(a.grid_offset(axes, gu, gv))
                })
            }
        }
    }

    /// The mean shadow filter (per channel, 0 = blocked, 1 = clear) of light `light` at `p`, over
    /// explicit points in `[0,1)²` on the light's shape, each with weight `1/points.len()`.
    ///
    /// This is the hook for other sampling modes: feed it, e.g., Owen-scrambled Sobol points. The
    /// points map onto the light as
    /// [`AreaLight::unit_offset`](crate::render::area_light::AreaLight::unit_offset) says
    /// (rectangle spanned by the axes, or POV-Ray's disc with `circular`, oriented with `orient`);
    /// uniform points converge to the continuous light (POV-Ray's grid limit at large sizes; see
    /// `AreaLight::grid_limit_offset` for the limit at a given size). A point light (or an empty slice)
    /// gives its single shadow ray's filter. Spot and cylinder profiles and fade are not applied
    /// (this is visibility only). Shadowless lights give 1; `None` for a black light, a light index
    /// out of range, or `p` exactly at the light. To render whole images with such points, use
    /// [`Tracer::trace_primary_with`] with [`LightPoints::Explicit`].
    pub fn light_visibility(&self, light: usize, p: DVec3, points: &[DVec2]) -> Option<DVec3> {
        let l = self.scene.lights.get(light)?;
        let mut centre = l.sample_unattenuated(p)?;
        if l.shadowless {
            return Some(DVec3::ONE);
        }
        // Unit colour: the result is the filter itself.
        centre.color = DVec3::ONE;
        Some(self.area_shadow(
            light,
            ShadowStart::at(p),
            &centre,
            LightPoints::Explicit(points),
        ))
    }

    /// `area_illumination`: calls `shade(dir, colour)` for every sample of area light `light`,
    /// with `colour` = `shadowed` (the light's unattenuated colour after [`Tracer::area_shadow`])
    /// divided by the number of samples and attenuated for that sample's direction and distance.
    pub(crate) fn area_illumination(
        &self,
        index: usize,
        p: DVec3,
        centre_dir: DVec3,
        shadowed: DVec3,
        points: LightPoints,
        mut shade: impl FnMut(DVec3, DVec3),
    ) {
        let light = &self.scene.lights[index];
        let Some(a) = light.area.as_deref() else {
            return;
        };
        let axes = a.axes(centre_dir);
        let mut one = |offset: DVec3, colour: DVec3| {
            if let Some((dir, distance)) = light.toward(p, offset)
                && let Some(att) = light.attenuation(p, dir, distance)
            {
                shade(dir, colour * att);
            }
        };
        match points {
            LightPoints::Explicit(pts) if !pts.is_empty() => {
                let colour = shadowed / pts.len() as f64;
                for &s in pts {
                    one(a.unit_offset(axes, s), colour);
                }
            }
            LightPoints::Sobol { .. } | LightPoints::Sequences { .. } => {
                if let Some(s) = points.sobol_point(index) {
                    one(a.grid_limit_offset(axes, s), shadowed);
                }
            }
            _ => {
                let colour = shadowed / f64::from(a.size1 * a.size2);
                let seed = a
                    .jitter
                    .then(|| area_light::jitter_seed(p, index, ILLUMINATION_SALT));
                for v in 0..a.size2 {
                    for u in 0..a.size1 {
                        let (gu, gv) = grid_point(seed, u, v);
                        one(a.grid_offset(axes, gu, gv), colour);
                    }
                }
            }
        }
    }
}

/// Grid coordinates of position `(u, v)`, jittered when a seed is given.
fn grid_point(seed: Option<u64>, u: u32, v: u32) -> (f64, f64) {
    let (gu, gv) = (f64::from(u), f64::from(v));
    match seed {
        Some(s) => {
            let (ju, jv) = area_light::jitter(s, u, v);
            (gu + ju, gv + jv)
        }
        None => (gu, gv),
    }
}

#[cfg(test)]
mod tests {
    use glam::{DVec2, DVec3};

    use crate::lower::LowerOptions;
    use crate::render::area_light::LightPoints;
    use crate::render::integrator::trace::Tracer;
    use crate::render::ray::Ray;
    use crate::render::{RenderOptions, Scene, render};

    /// Front end and lowering of scene text (strict: nothing unsupported).
    fn scene(src: &str) -> Scene {
        let strict = LowerOptions {
            strict: true,
            ..LowerOptions::default()
        };
        crate::render::tests::from_text(src, &strict)
    }

    /// A 1×5 line light straight above the point seen by a 1-pixel orthographic camera; `blocked`
    /// sample positions are shadowed by thin boxes near the light, so the pixel is the weighted
    /// visibility (diffuse 1, cos 1).
    fn line_light(adaptive: u32, blocked: &[u32]) -> String {
        let mut s = format!(
            "#version 3.7; global_settings {{ assumed_gamma 1.0 }}
             camera {{ orthographic location <0, 1, 0> direction -y up z*0.001 right x*0.001 }}
             light_source {{ <0, 10, 0> color rgb 1 area_light <4, 0, 0>, <0, 0, 1>, 5, 1 adaptive {adaptive} }}
             plane {{ y, 0 pigment {{ color rgb 1 }} finish {{ ambient 0 diffuse 1 }} }}\n"
        );
        for &k in blocked {
            let x = (f64::from(k) - 2.0) * 0.925;
            s += &format!(
                "box {{ <{}, 9, -1>, <{}, 9.5, 1> pigment {{ color rgb 0 }} }}\n",
                x - 0.3,
                x + 0.3
            );
        }
        s
    }

    fn pixel(src: &str) -> f64 {
        let img = render(&scene(src), &RenderOptions::new(1, 1));
        f64::from(img.get(0, 0)[0])
    }

    #[test]
    fn line_light_weights_match_povray() {
        // POV-Ray 3.7.0.10, the same scene, 16-bit linear PNG (+FN16 File_Gamma=1.0): the weights
        // of adaptive subdivision on a 5-sample line are 1/8, 1/4, 1/4, 1/4, 1/8, and adaptive
        // 0/1 skip the middle samples unless the corners they lie between differ.
        let cases: &[(u32, &[u32], f64)] = &[
            (100, &[0], 0.8749980926222629),
            (100, &[1], 0.7499961852445258),
            (100, &[2], 0.7499961852445258),
            (100, &[0, 1], 0.6249942778667887),
            (100, &[1, 3], 0.5000076295109483),
            (100, &[0, 4], 0.7499961852445258),
            (0, &[0], 0.8749980926222629),
            (0, &[1], 1.0),
            (0, &[2], 1.0),
            (0, &[0, 1], 0.6249942778667887),
            (0, &[1, 3], 1.0),
            (0, &[0, 4], 0.0),
            (1, &[0], 0.8749980926222629),
            (1, &[1], 1.0),
            (1, &[2], 0.7499961852445258),
            (1, &[0, 1], 0.6249942778667887),
            (1, &[1, 3], 1.0),
            (1, &[0, 4], 0.7499961852445258),
        ];
        for &(adaptive, blocked, pov) in cases {
            let v = pixel(&line_light(adaptive, blocked));
            // POV-Ray's value is quantised to 16 bits.
            assert!(
                (v - pov).abs() < 1.0 / 65535.0,
                "adaptive {adaptive}, blocked {blocked:?}: {v} vs POV-Ray {pov}"
            );
        }
    }

    #[test]
    fn explicit_points_measure_visibility() {
        let s = scene(&line_light(100, &[0, 1]));
        let t = Tracer::new(&s);
        let p = DVec3::ZERO;
        // Points along axis 1 (a size-1 axis 2 has no extent): the first two fifths are blocked
        // (samples at grid 0 and 1 lie at s = 0 and 0.25).
        let pts: Vec<DVec2> = (0..5)
            .map(|k| DVec2::new(f64::from(k) / 4.0, 0.5))
            .collect();
        let vis = t.light_visibility(0, p, &pts).expect("light arrives");
        assert!((vis - DVec3::splat(0.6)).length() < 1e-12, "{vis}");
        // Any single point is either fully blocked or clear.
        let one = t
            .light_visibility(0, p, &[DVec2::new(0.0, 0.5)])
            .expect("light");
        assert_eq!(one, DVec3::ZERO);
        // Through the whole tracer: the pixel seen with explicit points is their mean visibility.
        let ray = Ray::new(DVec3::new(0.0, 1.0, 0.0), -DVec3::Y);
        let c = t.trace_primary_with(&ray, &[], LightPoints::Explicit(&pts));
        assert!((c.r - 0.6).abs() < 1e-12, "{c:?}");
        let g = t.trace_primary_with(&ray, &[], LightPoints::Grid);
        assert!((g.r - 0.625).abs() < 1e-12, "{g:?}");
    }

    #[test]
    fn jittered_images_do_not_depend_on_threads() {
        let s = scene(
            "#version 3.7; global_settings { assumed_gamma 1.0 }
             camera { location <0, 3, -5> look_at 0 }
             light_source { <0, 5, 0> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 4, 4 jitter adaptive 0 }
             plane { y, 0 pigment { color rgb 1 } }
             sphere { <0, 1, 0>, 1 pigment { color rgb 1 } }",
        );
        let mut o = RenderOptions::new(48, 36);
        o.threads = Some(1);
        let a = render(&s, &o);
        o.threads = Some(2);
        let b = render(&s, &o);
        assert_eq!(a.pixels, b.pixels);
    }

    #[test]
    fn area_illumination_shades_each_sample() {
        // A 2-sample line light (x = ±1, 1 above the point) with area_illumination: diffuse is the
        // mean of the two cosines, 1/√2, instead of the centre's 1 (POV-Ray 3.7: 0.7071031 in a
        // 16-bit linear PNG).
        let src = |extra: &str| {
            format!(
                "#version 3.7; global_settings {{ assumed_gamma 1.0 }}
                 camera {{ orthographic location <0, 0.5, 0> direction -y up z*0.001 right x*0.001 }}
                 light_source {{ <0, 1, 0> color rgb 1 area_light <2, 0, 0>, <0, 0, 1>, 2, 1 {extra} }}
                 plane {{ y, 0 pigment {{ color rgb 1 }} finish {{ ambient 0 diffuse 1 }} }}"
            )
        };
        assert!((pixel(&src("")) - 1.0).abs() < 1e-6);
        let v = pixel(&src("area_illumination"));
        assert!((v - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-6, "{v}");
    }
}
