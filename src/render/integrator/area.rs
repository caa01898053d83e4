//! The tracer's side of area lights: averaged shadow visibility (POV-Ray's
//! `TraceAreaLightShadowRay`) and per-sample lighting for `area_illumination`
//! (`ComputeFullAreaDiffuseLight`).

use glam::{DVec2, DVec3};

use super::trace::Tracer;
use crate::render::area_light::{self, AreaLight, LightPoints};
use crate::render::light::{Light, LightSample};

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
        p: DVec3,
        centre: &LightSample,
        points: LightPoints,
    ) -> DVec3 {
        let l = &self.scene.lights[light];
        let Some(a) = l.area.as_deref() else {
            return centre.color * self.shadow_filter(p, centre);
        };
        let axes = a.axes(centre.dir);
        let through = |offset: DVec3| match l.toward(p, offset) {
            Some((dir, distance)) => {
                let s = LightSample {
                    dir,
                    distance,
                    color: centre.color,
                };
                centre.color * self.shadow_filter(p, &s)
            }
            None => centre.color,
        };
        match points {
            LightPoints::Explicit(pts) if !pts.is_empty() => {
                let sum: DVec3 = pts
                    .iter()
                    .map(|&s| through(a.unit_offset(axes, s)))
                    .sum();
                sum / pts.len() as f64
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
    /// points map onto the light as [`AreaLight::unit_offset`] says (rectangle spanned by the axes,
    /// or POV-Ray's disc with `circular`, oriented with `orient`); uniform points converge to
    /// POV-Ray's full-grid average. A point light (or an empty slice) gives its single shadow ray's
    /// filter. Spot and cylinder profiles and fade are not applied (this is visibility only).
    /// Shadowless lights give 1; `None` for a black light, a light index out of range, or `p`
    /// exactly at the light. To render whole images with such points, use
    /// [`Tracer::trace_primary_with`] with [`LightPoints::Explicit`].
    pub fn light_visibility(&self, light: usize, p: DVec3, points: &[DVec2]) -> Option<DVec3> {
        let l = self.scene.lights.get(light)?;
        let mut centre = l.sample_unattenuated(p)?;
        if l.shadowless {
            return Some(DVec3::ONE);
        }
        // Unit colour: the result is the filter itself.
        centre.color = DVec3::ONE;
        Some(self.area_shadow(light, p, &centre, LightPoints::Explicit(points)))
    }

    /// `area_illumination`: calls `shade(dir, colour)` for every sample of area light `light`,
    /// with `colour` = `shadowed` (the light's unattenuated colour after [`Tracer::area_shadow`])
    /// divided by the number of samples and attenuated for that sample's direction and distance.
    pub(crate) fn area_illumination(
        &self,
        light: &Light,
        index: usize,
        a: &AreaLight,
        p: DVec3,
        centre_dir: DVec3,
        shadowed: DVec3,
        points: LightPoints,
        mut shade: impl FnMut(DVec3, DVec3),
    ) {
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
