//! Camera, lights, sky, fog, global settings and the gamma mode.

use glam::DVec3;

use super::Report;
use super::materials::Materials;
use crate::color::Color;
use crate::desc::{self, SceneDesc};
use crate::render::camera::{Camera, Projection};
use crate::render::light::{Light, LightKind};
use crate::render::scene::{Features, Fog, GammaMode, Settings, Sky, SkyLayer};

/// Everything but geometry and materials.
pub(crate) struct Environment {
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub sky: Sky,
    pub fogs: Vec<Fog>,
    pub settings: Settings,
    pub gamma: GammaMode,
}

/// POV-Ray's effective version below which legacy behaviour applies.
const V37: f64 = 3.7 - 1e-9;

pub(crate) fn lower_environment(
    d: &SceneDesc,
    r: &mut Report,
    mats: &mut Materials,
    features: &mut Features,
) -> Environment {
    for u in &d.unsupported {
        r.node(u);
    }
    let legacy = d.language_version < V37;
    let gamma = match d.global.assumed_gamma {
        Some(g) => GammaMode::Assumed(g),
        None if !legacy => GammaMode::Assumed(1.0),
        None => GammaMode::Off,
    };
    let c = &d.camera;
    let projection = match &c.kind {
        desc::CameraKind::Perspective => Projection::Perspective,
        desc::CameraKind::Orthographic => Projection::Orthographic,
        desc::CameraKind::Unsupported(u) => {
            r.node(u);
            Projection::Perspective
        }
    };
    if c.aperture != 0.0 && c.blur_samples.1 > 0 {
        r.unsupported("focal blur", c.span);
    }
    let camera = Camera {
        projection,
        location: c.location,
        direction: c.direction,
        right: c.right,
        up: c.up,
    };

    let lights = d.lights.iter().map(|l| light(l, r, features)).collect();

    let mut spheres: Vec<SkyLayer> = Vec::new();
    for s in d.sky_spheres.iter().rev() {
        let pigments = s
            .pigments
            .iter()
            .rev()
            .map(|p| mats.pigment(p, None, r))
            .collect();
        spheres.push(SkyLayer {
            pigments,
            emission: s.emission,
            sky_from_render: (!s.transform.is_identity()).then_some(s.transform.inverse),
        });
    }
    let mut background = d
        .background
        .unwrap_or(Color::rgbft(0.0, 0.0, 0.0, 0.0, 1.0));
    if legacy {
        background.f = 0.0;
        background.t = 0.0;
    }
    let fogs = d
        .fogs
        .iter()
        // POV-Ray ignores fogs with zero distance.
        .filter(|f| f.distance.abs() > 1e-10)
        .map(|f| {
            if f.turbulence.is_some() {
                r.unsupported("fog turbulence", f.span);
            }
            Fog {
                ground: f.fog_type == 2,
                distance: f.distance,
                color: f.color,
                offset: f.offset,
                alt: f.alt,
                up: f.transform.vector(f.up).try_normalize().unwrap_or(DVec3::Y),
            }
        })
        .collect();
    for rb in &d.rainbows {
        r.unsupported("rainbow", rb.span);
    }
    let settings = Settings {
        ambient_light: d.global.ambient_light,
        max_trace_level: d.global.max_trace_level.clamp(1, 256),
        adc_bailout: d.global.adc_bailout,
        legacy,
        quality: Default::default(),
    };
    Environment {
        camera,
        lights,
        sky: Sky {
            spheres,
            background,
        },
        fogs,
        settings,
        gamma,
    }
}

fn light(l: &desc::Light, r: &mut Report, features: &mut Features) -> Light {
    let axis = (l.point_at - l.location)
        .try_normalize()
        .unwrap_or(DVec3::Z);
    let kind = match l.kind {
        desc::LightKind::Point => LightKind::Point,
        desc::LightKind::Spot => LightKind::Spot {
            axis,
            cos_radius: l.radius.to_radians().cos(),
            cos_falloff: l.falloff.to_radians().cos(),
            tightness: l.tightness,
        },
        desc::LightKind::Cylinder => LightKind::Cylinder {
            axis,
            radius: l.radius,
            falloff: l.falloff,
            tightness: l.tightness,
        },
    };
    if l.area.is_some() {
        features.area_lights = true;
        r.unsupported("area_light (lit as a point light at its centre)", l.span);
    }
    if l.projected_through.is_some() {
        r.unsupported("projected_through", l.span);
    }
    Light {
        kind,
        location: l.location,
        color: l.color,
        parallel: l.parallel.then_some(axis),
        fade_distance: l.fade_distance,
        fade_power: l.fade_power,
        shadowless: l.shadowless,
    }
}
