//! Camera, lights, sky, fog, global settings and the gamma mode.

use glam::DVec3;

use super::Report;
use super::materials::Materials;
use crate::color::Color;
use crate::desc::{self, SceneDesc};
use crate::pattern::noise::Fbm;
use crate::render::area_light::AreaLight;
use crate::render::camera::{Camera, Projection};
use crate::render::focal::FocalBlur;
use crate::render::light::{Light, LightKind};
use crate::render::scene::{
    Features, Fog, FogTurbulence, GammaMode, Rainbow, Settings, Sky, SkyLayer,
};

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
    // POV-Ray's condition for focal blur; otherwise the camera is a pinhole and pays nothing.
    let focal_blur = (c.aperture != 0.0 && c.blur_samples.1 > 0).then(|| {
        FocalBlur::new(
            c.aperture,
            c.blur_samples,
            c.confidence,
            c.variance,
            c.direction,
            c.up,
            c.focal_distance,
        )
    });
    let camera = Camera {
        projection,
        location: c.location,
        direction: c.direction,
        right: c.right,
        up: c.up,
        focal_blur,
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
            let turbulence = f.turbulence.map(|amount| FogTurbulence {
                amount,
                depth: f.turb_depth,
                fbm: Fbm {
                    octaves: f.octaves,
                    omega: f.omega,
                    lambda: f.lambda,
                },
                noise_generator: mats.noise_generator,
            });
            Fog {
                ground: f.fog_type == 2,
                distance: f.distance,
                color: f.color,
                offset: f.offset,
                alt: f.alt,
                up: f.transform.vector(f.up).try_normalize().unwrap_or(DVec3::Y),
                turbulence,
            }
        })
        .collect();
    let rainbows = d.rainbows.iter().filter_map(|rb| rainbow(rb, r)).collect();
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
            rainbows,
        },
        fogs,
        settings,
        gamma,
    }
}

/// A rainbow set up as POV-Ray's parser does it; `None` (with a warning) for one that cannot show.
fn rainbow(rb: &desc::Rainbow, r: &mut Report) -> Option<Rainbow> {
    // POV-Ray draws no rainbow without a colour map, or with zero distance or width.
    if rb.color_map.entries.is_empty() || rb.distance == 0.0 || rb.width == 0.0 {
        r.warn(
            rb.span,
            "this rainbow has no colour map, distance or width, so it is not drawn",
        );
        return None;
    }
    let (Some(antisolar), Some(up)) = (rb.direction.try_normalize(), rb.up.try_normalize()) else {
        r.warn(
            rb.span,
            "a rainbow's direction and up vectors must not be zero",
        );
        return None;
    };
    let right = up.cross(antisolar).try_normalize();
    let Some(right) = right.filter(|_| (1.0 - up.dot(antisolar).abs()).abs() >= 1e-10) else {
        r.warn(
            rb.span,
            "a rainbow's up and direction vectors must not be parallel",
        );
        return None;
    };
    let up = antisolar.cross(right).normalize();
    // Half angles in radians. A falloff angle wider than the arc can only be the default (POV-Ray
    // rejects a larger one written out), and then the falloff starts at the arc: no falloff.
    let arc_angle = rb.arc_angle.to_radians() * 0.5;
    let falloff_angle = (rb.falloff_angle.to_radians() * 0.5).min(arc_angle);
    Some(Rainbow {
        antisolar,
        up,
        right,
        angle: (rb.angle - 0.5 * rb.width).to_radians(),
        width: rb.width.to_radians(),
        distance: rb.distance,
        jitter: rb.jitter,
        arc_angle,
        falloff_angle,
        falloff_width: arc_angle - falloff_angle,
        color_map: rb.color_map.clone(),
    })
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
    let area = l.area.as_ref().map(|a| {
        features.area_lights = true;
        Box::new(AreaLight {
            axis1: a.axis1,
            axis2: a.axis2,
            size1: a.size1.max(1),
            size2: a.size2.max(1),
            adaptive: a.adaptive,
            jitter: a.jitter,
            // POV-Ray needs more than one sample per axis for a disc (the interpreter already
            // refuses it; keep the tracer safe anyway).
            circular: a.circular && a.size1 > 1 && a.size2 > 1,
            orient: a.orient,
            full_area: a.area_illumination,
            point_at: l.point_at,
        })
    });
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
        area,
    }
}
