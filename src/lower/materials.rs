//! Textures, pigments, patterns, finishes and interiors: lowered once and shared by index.

use std::collections::HashMap;

use glam::DVec3;

use super::Report;
use crate::color::Color;
use crate::desc::{self, Transform};
use crate::render::pattern::{Pattern, PatternFn, Wave};
use crate::render::scene::{Features, Interior};
use crate::render::shade::{Finish, Reflection};
use crate::render::texture::{ColorMap, Layer, Pigment, PlainLayer, Texture};

/// The material tables being built.
#[derive(Default)]
pub(crate) struct Materials {
    pub textures: Vec<Texture>,
    texture_keys: HashMap<String, u32>,
    pub finishes: Vec<Finish>,
    finish_keys: HashMap<String, u32>,
    pub interiors: Vec<Interior>,
}

fn blue() -> Color {
    Color::rgb(0.0, 0.0, 1.0)
}

fn green() -> Color {
    Color::rgb(0.0, 1.0, 0.0)
}

impl Materials {
    /// Lowers a texture (with an extra placement applied after its own, for mesh face textures).
    pub fn texture(&mut self, t: &desc::Texture, post: Option<&Transform>, r: &mut Report) -> u32 {
        let mut layers = Vec::new();
        for layer in t.layers.iter().rev() {
            match layer {
                desc::TextureLayer::Plain(p) => {
                    if let Some(n) = &p.normal {
                        match &n.kind {
                            desc::NormalKind::Unsupported(u) => r.node(u),
                            _ => r.unsupported("normal perturbation", n.span),
                        }
                    }
                    let pigment = self.pigment(&p.pigment, post, r);
                    let finish = self.finish(&p.finish, t.span, r);
                    layers.push(Layer::Plain(PlainLayer { pigment, finish }));
                }
                desc::TextureLayer::Mapped {
                    pattern,
                    map,
                    transform,
                } => {
                    let tr = match post {
                        Some(post) => transform.then(post),
                        None => *transform,
                    };
                    let pattern = self.pattern(pattern, &tr, t.span, r);
                    let map = map
                        .iter()
                        .map(|(v, tex)| (*v, self.texture(tex, post, r)))
                        .collect();
                    layers.push(Layer::Mapped { pattern, map });
                }
                desc::TextureLayer::Unsupported(u) => r.node(u),
            }
        }
        if layers.is_empty() {
            let finish = self.finish(&desc::Finish::default(), t.span, r);
            layers.push(Layer::Plain(PlainLayer {
                pigment: Pigment::Solid(Color::BLACK),
                finish,
            }));
        }
        let tex = Texture { layers };
        let key = format!("{tex:?}");
        if let Some(&i) = self.texture_keys.get(&key) {
            return i;
        }
        self.textures.push(tex);
        let i = (self.textures.len() - 1) as u32;
        self.texture_keys.insert(key, i);
        i
    }

    /// POV-Ray's default texture: black pigment, default finish.
    pub fn default_texture(&mut self, r: &mut Report) -> u32 {
        let t = desc::Texture {
            layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
                pigment: desc::Pigment::solid(Color::BLACK),
                normal: None,
                finish: std::sync::Arc::new(desc::Finish::default()),
            })],
            span: crate::diagnostics::Span::detached(),
        };
        self.texture(&t, None, r)
    }

    /// Lowers a pigment.
    pub fn pigment(
        &mut self,
        p: &desc::Pigment,
        post: Option<&Transform>,
        r: &mut Report,
    ) -> Pigment {
        let tr = match post {
            Some(post) => p.transform.then(post),
            None => p.transform,
        };
        match &p.kind {
            desc::PigmentKind::Solid(c) => Pigment::Solid(*c),
            desc::PigmentKind::ColorMapped { pattern, map } => {
                let entries = if map.entries.is_empty() {
                    match pattern.kind {
                        desc::PatternKind::Checker => vec![(0.0, blue()), (1.0, green())],
                        _ => vec![(0.0, Color::BLACK), (1.0, Color::WHITE)],
                    }
                } else {
                    map.entries.clone()
                };
                Pigment::ColorMapped {
                    pattern: self.pattern(pattern, &tr, p.span, r),
                    map: ColorMap { entries },
                }
            }
            desc::PigmentKind::PigmentMapped { pattern, map } => {
                if map.is_empty() {
                    return Pigment::Solid(Color::BLACK);
                }
                let pattern = self.pattern(pattern, &tr, p.span, r);
                let map = map
                    .iter()
                    .map(|(v, sub)| (*v, self.pigment(sub, post, r)))
                    .collect();
                Pigment::PigmentMapped { pattern, map }
            }
            desc::PigmentKind::Image(_) => {
                r.unsupported("image_map", p.span);
                Pigment::Solid(Color::BLACK)
            }
            desc::PigmentKind::Unsupported(u) => {
                r.node(u);
                Pigment::Solid(Color::BLACK)
            }
        }
    }

    /// Lowers a pattern placed by `tr` (pattern space → world).
    pub fn pattern(
        &mut self,
        p: &desc::Pattern,
        tr: &Transform,
        span: crate::diagnostics::Span,
        r: &mut Report,
    ) -> Pattern {
        use desc::PatternKind as K;
        let func = match &p.kind {
            K::Checker => PatternFn::Checker,
            K::Gradient(v) => PatternFn::Gradient(v.try_normalize().unwrap_or(DVec3::ZERO)),
            K::Onion => PatternFn::Onion,
            K::Spherical => PatternFn::Spherical,
            K::Leopard => PatternFn::Leopard,
            K::Radial => PatternFn::Radial,
            K::Unsupported(u) => {
                r.node(u);
                PatternFn::Constant(0.0)
            }
            other => {
                let name = format!("{other:?}");
                let name = name
                    .split([' ', '(', '{'])
                    .next()
                    .unwrap_or("?")
                    .to_lowercase();
                r.unsupported(&format!("pattern {name}"), span);
                PatternFn::Constant(0.0)
            }
        };
        if p.turbulence.is_some() {
            r.unsupported("turbulence", span);
        }
        for w in &p.warps {
            match w {
                // Transforms inside the pattern are part of the pigment's transform already.
                desc::Warp::Transform(_) => {}
                desc::Warp::Unsupported(u) => r.node(u),
                _ => r.unsupported("warp", span),
            }
        }
        // Marble, wood and spirals default to the triangle wave, which the interpreter records.
        let wave = match p.wave {
            desc::Wave::Ramp => Wave::Ramp,
            desc::Wave::Triangle => Wave::Triangle,
            desc::Wave::Sine => Wave::Sine,
            desc::Wave::Scallop => Wave::Scallop,
            desc::Wave::Cubic => Wave::Cubic,
            desc::Wave::Poly(e) => Wave::Poly(e),
        };
        Pattern {
            func,
            pattern_from_render: (!tr.is_identity()).then_some(tr.inverse),
            frequency: p.frequency,
            phase: p.phase,
            wave,
        }
    }

    /// Lowers and shares a finish.
    pub fn finish(
        &mut self,
        f: &desc::Finish,
        span: crate::diagnostics::Span,
        r: &mut Report,
    ) -> u32 {
        if f.irid.is_some() {
            r.unsupported("irid", span);
        }
        let fin = Finish {
            ambient: f.ambient,
            emission: f.emission,
            diffuse: f.diffuse,
            diffuse_back: f.diffuse_back,
            brilliance: f.brilliance,
            phong: f.phong,
            phong_size: f.phong_size,
            specular: f.specular,
            specular_exponent: if f.roughness != 0.0 {
                1.0 / f.roughness
            } else {
                0.0
            },
            metallic: f.metallic,
            reflection: Reflection {
                min: f.reflection.min,
                max: f.reflection.max,
                fresnel: f.reflection.fresnel,
                falloff: f.reflection.falloff,
                inv_exponent: if f.reflection.exponent != 0.0 {
                    1.0 / f.reflection.exponent
                } else {
                    1.0
                },
                metallic: f.reflection.metallic,
            },
            conserve_energy: f.conserve_energy,
        };
        let key = format!("{fin:?}");
        if let Some(&i) = self.finish_keys.get(&key) {
            return i;
        }
        self.finishes.push(fin);
        let i = (self.finishes.len() - 1) as u32;
        self.finish_keys.insert(key, i);
        i
    }

    /// A new interior (interiors are never shared between objects: the ray container tells them apart).
    pub fn interior(
        &mut self,
        i: &desc::Interior,
        hollow: bool,
        span: crate::diagnostics::Span,
        r: &mut Report,
    ) -> u32 {
        for m in &i.media {
            r.node(m);
        }
        if i.dispersion != 1.0 {
            r.unsupported("dispersion", span);
        }
        self.interiors.push(Interior {
            ior: i.ior,
            fade_distance: i.fade_distance,
            fade_power: i.fade_power,
            fade_color: i.fade_color,
            hollow,
        });
        (self.interiors.len() - 1) as u32
    }

    /// Sets the feature flags that depend on materials.
    pub fn record_features(&self, f: &mut Features) {
        fn pig(p: &Pigment, f: &mut Features) {
            match p {
                Pigment::Solid(c) => f.transparency |= c.f != 0.0 || c.t != 0.0,
                Pigment::ColorMapped { map, .. } => {
                    f.varying_textures = true;
                    for (_, c) in &map.entries {
                        f.transparency |= c.f != 0.0 || c.t != 0.0;
                    }
                }
                Pigment::PigmentMapped { map, .. } => {
                    f.varying_textures = true;
                    for (_, p) in map {
                        pig(p, f);
                    }
                }
            }
        }
        for t in &self.textures {
            for l in &t.layers {
                match l {
                    Layer::Plain(pl) => pig(&pl.pigment, f),
                    Layer::Mapped { .. } => f.varying_textures = true,
                }
            }
        }
        for fin in &self.finishes {
            f.reflection |= fin.reflection.is_active();
            f.highlights |= fin.phong > 0.0 || fin.specular > 0.0;
        }
        for i in &self.interiors {
            f.refraction |= i.ior != 1.0;
            f.interior_fade |= i.fade_distance > 0.0 && i.fade_power > 0.0;
        }
    }
}
