//! Shading plans compiled at lowering: which textures and lights the tracer can shade through its
//! lean solid-colour path (`integrator::trace::solid`), with their constant terms ready.
//!
//! A texture qualifies when it is one plain layer (its pigment's terms precomputed when it is a
//! single colour, or a colour map over a transformed checker) with no normal perturbation and a finish without `crand` or metallic highlights; the scene qualifies when every
//! light is a point light without fade, spot, cylinder, parallel or area (lights that can bring no
//! light are dropped), and no interior fades or disperses. Everything the plan precomputes is the
//! same expression, in the same order, as the general path computes per hit, so both give the
//! same bits (a test compares them).

use std::collections::HashMap;
use std::sync::Arc;

use glam::DVec3;

use super::light::{Light, LightKind};
use super::scene::{Features, Settings};
use super::shade::{self, Finish, PhongCutoff};
use super::texture::{Layer, Pigment, Texture};
use crate::color::Color;
use crate::pattern::{AffineChecker, color_map_lookup};

/// A point light as the solid path reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    pub location: DVec3,
    pub color: DVec3,
    pub shadowless: bool,
}

/// A one-layer texture without normal perturbation: its pigment, finish and, where the pigment
/// has few colours, the terms each colour fixes.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidShade {
    /// The layer's pigment (evaluated per hit when `terms` is [`SolidTerms::PerHit`]).
    pub pigment: Pigment,
    /// The pigment's terms, as far as lowering can fix them.
    pub terms: SolidTerms,
    /// The finish (index into the scene's finishes).
    pub finish: u32,
    /// The finish reflects (its reflection is active and the scene has reflection).
    pub reflects: bool,
    /// The finish has a phong or specular highlight.
    pub highlights: bool,
    /// Where the finish's phong highlight is too faint to matter, for finishes with phong and
    /// no specular (with both, the two terms are summed before they are added).
    pub phong_cutoff: Option<PhongCutoff>,
}

/// What lowering fixes of a pigment's [`PigmentTerms`].
#[derive(Debug, Clone, PartialEq)]
pub enum SolidTerms {
    /// A single colour.
    Constant(PigmentTerms),
    /// A colour map over a checker moved only by transforms: the checker's raw value (0 or 1)
    /// picks the terms of the colour the map gives that value.
    Checker {
        pattern: AffineChecker,
        terms: [PigmentTerms; 2],
    },
    /// Anything else: the pigment is evaluated per hit.
    PerHit,
}

/// What a pigment colour fixes in a layer's shading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PigmentTerms {
    /// The rgb part of the colour.
    pub rgb: DVec3,
    /// The layer's opacity (weights ambient, emission and diffuse).
    pub att: f64,
    /// Ambient and emission: `rgb·ambient·ambient_light·att + rgb·emission·att`.
    pub ambient: DVec3,
    /// The layer's filter before `conserve_energy`: `rgb·f + t`.
    pub filter: DVec3,
}

impl PigmentTerms {
    /// The terms of colour `c` under finish `fin` (the general path's expressions).
    #[inline]
    pub fn new(c: Color, fin: &Finish, settings: &Settings) -> PigmentTerms {
        let rgb = c.rgb_vec();
        let att = shade::opacity(rgb, c.f, c.t, settings.legacy);
        PigmentTerms {
            rgb,
            att,
            ambient: rgb * fin.ambient * settings.ambient_light * att + rgb * fin.emission * att,
            filter: rgb * c.f + DVec3::splat(c.t),
        }
    }
}

/// The plan of a whole scene: per texture its solid shade, if it has one, and the lights.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShadePlan {
    /// Per texture index; empty when the scene's lights or features rule the path out.
    pub textures: Vec<Option<SolidShade>>,
    /// The lights that can bring light, in scene order.
    pub lights: Vec<PointLight>,
}

impl ShadePlan {
    /// Compiles the plan of a lowered scene.
    pub fn compile(
        textures: &[Texture],
        finishes: &[Finish],
        lights: &[Light],
        settings: &Settings,
        features: &Features,
    ) -> ShadePlan {
        let simple_light = |l: &Light| {
            l.parallel.is_none()
                && matches!(l.kind, LightKind::Point)
                && !(l.fade_power > 0.0 && l.fade_distance != 0.0)
                && l.area.is_none()
        };
        if features.dispersion
            || features.interior_fade
            || features.corner_textures
            || !lights.iter().all(simple_light)
        {
            return ShadePlan::default();
        }
        let lights = lights
            .iter()
            // `Light::sample` brings no light from these.
            .filter(|l| l.color.abs().max_element() >= 1e-10)
            .map(|l| PointLight {
                location: l.location,
                color: l.color,
                shadowless: l.shadowless,
            })
            .collect();
        // One table of phong limits per `phong_size` (by its bits).
        let mut limits: HashMap<u64, Option<Arc<[f64]>>> = HashMap::new();
        let textures = textures
            .iter()
            .map(|t| solid_shade(t, finishes, settings, features, &mut limits))
            .collect();
        ShadePlan { textures, lights }
    }

    /// The solid shade of texture `tex`, if it has one.
    #[inline]
    pub fn solid(&self, tex: u32) -> Option<&SolidShade> {
        self.textures.get(tex as usize).and_then(Option::as_ref)
    }
}

// The finish tests are the general path's, negated as written there (NaN included).
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn solid_shade(
    t: &Texture,
    finishes: &[Finish],
    settings: &Settings,
    features: &Features,
    limits: &mut HashMap<u64, Option<Arc<[f64]>>>,
) -> Option<SolidShade> {
    let [Layer::Plain(pl)] = t.layers.as_slice() else {
        return None;
    };
    if pl.normal.is_some() {
        return None;
    }
    let fin = finishes.get(pl.finish as usize)?;
    // The general path's tests, negated as written there (`crand > 0`, `metallic <= 0`).
    if fin.crand > 0.0 || !(fin.metallic <= 0.0) {
        return None;
    }
    let terms = match &pl.pigment {
        Pigment::Solid(c) => SolidTerms::Constant(PigmentTerms::new(*c, fin, settings)),
        // `Pigment::eval_uv`'s colour for each raw value: the map's colour at the modified value.
        Pigment::ColorMapped { pattern, map } => match AffineChecker::new(pattern) {
            Some(checker) => SolidTerms::Checker {
                pattern: checker,
                terms: [0.0, 1.0].map(|raw| {
                    let c = color_map_lookup(map, pattern.modify(raw));
                    PigmentTerms::new(c, fin, settings)
                }),
            },
            None => SolidTerms::PerHit,
        },
        _ => SolidTerms::PerHit,
    };
    Some(SolidShade {
        pigment: pl.pigment.clone(),
        terms,
        finish: pl.finish,
        reflects: features.reflection && fin.reflection.is_active(),
        highlights: fin.phong > 0.0 || fin.specular > 0.0,
        phong_cutoff: (fin.phong > 0.0 && !(fin.specular > 0.0))
            .then(|| {
                let table = limits
                    .entry(fin.phong_size.to_bits())
                    .or_insert_with(|| PhongCutoff::limits(fin.phong_size));
                PhongCutoff::new(fin.phong, table.clone()?)
            })
            .flatten(),
    })
}
