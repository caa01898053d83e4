//! Textures, pigments, normals, patterns, finishes and interiors: lowered once and shared by index.

use super::Report;
use crate::color::Color;
use crate::desc::{self, Transform};
use crate::hash::FxHashMap;
use crate::pattern::WarpOp;
use crate::pattern::object::InsideTest;
use crate::render::pattern::{Normal, Pattern};
use crate::render::scene::{Features, Interior};
use crate::render::shade::{Finish, Reflection};
use crate::render::texture::{Layer, Pigment, PlainLayer, Texture};

/// The material tables being built.
#[derive(Default)]
pub(crate) struct Materials {
    pub textures: Vec<Texture>,
    texture_keys: FxHashMap<TextureKey, u32>,
    pub finishes: Vec<Finish>,
    finish_keys: FxHashMap<FinishKey, u32>,
    /// The last finish lowered from a texture layer, with its index: evaluation shares one `Arc`
    /// between objects that write the same finish, so this skips building and hashing the key for
    /// them. The `Arc` is held so its address cannot be reused by another finish meanwhile.
    last_finish: Option<(std::sync::Arc<desc::Finish>, u32)>,
    pub interiors: Vec<Interior>,
    /// Global `noise_generator` (patterns may override it).
    pub noise_generator: u32,
    /// Global `number_of_waves` (ripples and waves).
    pub number_of_waves: u32,
    /// Pigments with a `quick_color` show it (render quality `+Q5` and below).
    pub quick_colors: bool,
}

// Sharing keys. What we measured: on the 10,000-sphere bench scene the Debug strings that keyed
// textures and finishes took 320M of the process's 741M instructions at 160x120 (callgrind), more
// than parsing, evaluating and rendering; bit patterns cost a few hundred. Hashed with FxHash: SipHash
// of the 208-byte finish key and the texture key was 17M of the 49M instructions lowering took.

/// A finish's sharing key: the bits of every field (so `-0` and `0` stay apart, as the Debug
/// strings kept them).
type FinishKey = [u64; 26];

fn finish_key(f: &Finish) -> FinishKey {
    // Exhaustive, so that a new field cannot be left out of the key.
    let Finish {
        ambient,
        emission,
        diffuse,
        diffuse_back,
        brilliance,
        phong,
        phong_size,
        specular,
        specular_exponent,
        metallic,
        reflection,
        conserve_energy,
        crand,
    } = f;
    let Reflection {
        min,
        max,
        fresnel,
        falloff,
        inv_exponent,
        metallic: reflection_metallic,
    } = reflection;
    let mut k = [0u64; 26];
    let values = [
        ambient.x,
        ambient.y,
        ambient.z,
        emission.x,
        emission.y,
        emission.z,
        *diffuse,
        *diffuse_back,
        *brilliance,
        *phong,
        *phong_size,
        *specular,
        *specular_exponent,
        *metallic,
        min.x,
        min.y,
        min.z,
        max.x,
        max.y,
        max.z,
        *falloff,
        *inv_exponent,
        *reflection_metallic,
        *crand,
    ];
    for (k, v) in k.iter_mut().zip(values) {
        *k = v.to_bits();
    }
    k[24] = u64::from(*fresnel);
    k[25] = u64::from(*conserve_energy);
    k
}

/// A texture's sharing key: one plain layer of a solid colour (most objects' textures) by bits,
/// anything else by its Debug text.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum TextureKey {
    Solid([u64; 5], u32),
    Other(String),
}

fn texture_key(t: &Texture) -> TextureKey {
    if let [
        Layer::Plain(PlainLayer {
            pigment: Pigment::Solid(c),
            normal: None,
            finish,
        }),
    ] = t.layers.as_slice()
    {
        let Color { r, g, b, f, t } = *c;
        return TextureKey::Solid([r, g, b, f, t].map(f64::to_bits), *finish);
    }
    TextureKey::Other(format!("{t:?}"))
}

/// `t` composed before `post` (object placement applied after the block's own transforms).
fn placed(t: &Transform, post: Option<&Transform>) -> Transform {
    match post {
        Some(post) => t.then(post),
        None => *t,
    }
}

impl Materials {
    /// Lowers a texture (with an extra placement applied after its own, for mesh face textures).
    /// Textures inside a texture map are evaluated at the map pattern's point, so they get no `post`.
    pub fn texture(&mut self, t: &desc::Texture, post: Option<&Transform>, r: &mut Report) -> u32 {
        // Sized exactly: a growing Vec starts at 4 layers of 432 bytes, which was a third of the
        // 10,000-sphere scene's peak memory (17 of 51 MB, massif).
        let mut layers = Vec::with_capacity(t.layers.len().max(1));
        for layer in t.layers.iter().rev() {
            match layer {
                desc::TextureLayer::Plain(p) => {
                    let normal = p.normal.as_ref().and_then(|n| self.normal(n, post, r));
                    let pigment = self.pigment(&p.pigment, post, r);
                    let finish = self.shared_finish(&p.finish, t.span, r);
                    layers.push(Layer::Plain(PlainLayer {
                        pigment,
                        normal,
                        finish,
                    }));
                }
                desc::TextureLayer::Mapped {
                    pattern,
                    map,
                    transform,
                } => {
                    let tr = placed(transform.get(), post);
                    let Some(pattern) = self.pattern(pattern, &tr, t.span, r) else {
                        continue;
                    };
                    let map: Vec<(f64, u32)> = map
                        .iter()
                        .map(|(v, tex)| (*v, self.texture(tex, None, r)))
                        .collect();
                    if !map.is_empty() {
                        layers.push(Layer::Mapped { pattern, map });
                    }
                }
                desc::TextureLayer::Unsupported(u) => r.node(u),
            }
        }
        if layers.is_empty() {
            let finish = self.finish(&desc::Finish::default(), t.span, r);
            layers.push(Layer::Plain(PlainLayer {
                pigment: Pigment::Solid(Color::BLACK),
                normal: None,
                finish,
            }));
        }
        let tex = Texture { layers };
        let key = texture_key(&tex);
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

    /// Lowers a pigment. Pigments inside a pigment map are lowered with `post = None` (they are
    /// evaluated at the outer pattern's point).
    pub fn pigment(
        &mut self,
        p: &desc::Pigment,
        post: Option<&Transform>,
        r: &mut Report,
    ) -> Pigment {
        let tr = || placed(p.transform.get(), post);
        match &p.kind {
            desc::PigmentKind::Solid(c) => Pigment::Solid(*c),
            desc::PigmentKind::ColorMapped { pattern, map } => {
                let map = if map.entries.is_empty() {
                    crate::pattern::default_color_map(&pattern.kind)
                } else {
                    map.clone()
                };
                match self.pattern(pattern, &tr(), p.span, r) {
                    Some(pattern) => Pigment::ColorMapped { pattern, map },
                    None => Pigment::Solid(Color::BLACK),
                }
            }
            desc::PigmentKind::PigmentMapped { pattern, map } => {
                if map.is_empty() {
                    return Pigment::Solid(Color::BLACK);
                }
                let Some(pattern) = self.pattern(pattern, &tr(), p.span, r) else {
                    return Pigment::Solid(Color::BLACK);
                };
                let map = map
                    .iter()
                    .map(|(v, sub)| (*v, self.pigment(sub, None, r)))
                    .collect();
                Pigment::PigmentMapped { pattern, map }
            }
            desc::PigmentKind::Image(pattern) => {
                let desc::PatternKind::Image(image) = &pattern.kind else {
                    return Pigment::Solid(Color::BLACK);
                };
                match self.pattern(pattern, &tr(), p.span, r) {
                    Some(pat) => Pigment::Image {
                        pattern: pat,
                        image: image.clone(),
                    },
                    None => Pigment::Solid(Color::BLACK),
                }
            }
            // The transforms outside a uv-mapped pigment (object placement) do not move it.
            desc::PigmentKind::Quick { color, full } => {
                if self.quick_colors {
                    Pigment::Solid(*color)
                } else {
                    let mut full = (**full).clone();
                    full.transform = full.transform.then(p.transform.get());
                    self.pigment(&full, post, r)
                }
            }
            desc::PigmentKind::UvMapped(inner) => {
                Pigment::UvMapped(Box::new(self.pigment(inner, None, r)))
            }
            desc::PigmentKind::Unsupported(u) => {
                r.node(u);
                Pigment::Solid(Color::BLACK)
            }
        }
    }

    /// Lowers a normal perturbation (`None`: nothing to perturb, or unsupported and reported).
    pub fn normal(
        &mut self,
        n: &desc::Normal,
        post: Option<&Transform>,
        r: &mut Report,
    ) -> Option<Normal> {
        let tr = placed(&n.transform, post);
        match &n.kind {
            desc::NormalKind::Pattern {
                pattern,
                amount,
                accuracy,
                slope_map,
            } => {
                if *amount == 0.0 {
                    return None;
                }
                Some(Normal::Pattern {
                    pattern: self.pattern(pattern, &tr, n.span, r)?,
                    amount: *amount,
                    accuracy: *accuracy,
                    slope_map: slope_map.clone().filter(|m| !m.is_empty()),
                })
            }
            desc::NormalKind::Mapped { pattern, map } => {
                let pattern = self.pattern(pattern, &tr, n.span, r)?;
                let map: Option<Vec<(f64, Normal)>> = map
                    .iter()
                    .map(|(v, sub)| {
                        // An entry without perturbation keeps the normal: a zero-amount bump.
                        let nm = self.normal(sub, None, r).unwrap_or(Normal::Pattern {
                            pattern: Pattern::new(crate::pattern::Kind::Noise),
                            amount: 0.0,
                            accuracy: crate::pattern::DEFAULT_ACCURACY,
                            slope_map: None,
                        });
                        Some((*v, nm))
                    })
                    .collect();
                let map = map?;
                (!map.is_empty()).then_some(Normal::Mapped { pattern, map })
            }
            desc::NormalKind::BumpMap { pattern, amount } => {
                let desc::PatternKind::Image(image) = &pattern.kind else {
                    return None;
                };
                if *amount == 0.0 {
                    return None;
                }
                Some(Normal::BumpMap {
                    pattern: self.pattern(pattern, &tr, n.span, r)?,
                    image: image.clone(),
                    amount: *amount,
                })
            }
            desc::NormalKind::UvMapped(inner) => {
                Some(Normal::UvMapped(Box::new(self.normal(inner, None, r)?)))
            }
            desc::NormalKind::Unsupported(u) => {
                r.node(u);
                None
            }
        }
    }

    /// Lowers a pattern placed by `tr` (pattern space → parent space): the inverse placement is the
    /// first link of the warp chain. `None` when the pattern is unsupported (reported).
    pub fn pattern(
        &mut self,
        p: &desc::Pattern,
        tr: &Transform,
        span: crate::diagnostics::Span,
        r: &mut Report,
    ) -> Option<Pattern> {
        // The object pattern's object is lowered to the same solids the render scene's inside
        // tests use.
        let object = match &p.kind {
            desc::PatternKind::Object(obj) => {
                let Some((solids, root)) = super::objects::lower_inside(obj, r, self) else {
                    r.unsupported("object pattern with an object whitted cannot lower", span);
                    return None;
                };
                Some(std::sync::Arc::new(InsideTest { solids, root }))
            }
            _ => None,
        };
        // A pigment_pattern's pigment is evaluated at the outer pattern's point (no placement of
        // its own beyond its transforms).
        let pigment = match &p.kind {
            desc::PatternKind::PigmentPattern(pg) => {
                Some(std::sync::Arc::new(self.pigment(pg, None, r)))
            }
            _ => None,
        };
        let lowered = crate::pattern::lower_with_parts(
            p,
            self.noise_generator,
            self.number_of_waves,
            object,
            pigment,
        );
        let mut pat = match lowered {
            Ok(pat) => pat,
            Err(u) => {
                let span = if u.span.is_detached() { span } else { u.span };
                r.unsupported(&u.what, span);
                return None;
            }
        };
        if !tr.is_identity() {
            // POV-Ray composes a transform with an adjacent transform link into one.
            match pat.warps.first_mut() {
                Some(WarpOp::Affine { map, .. }) => {
                    let merged = *map * tr.inverse;
                    pat.warps[0] = WarpOp::affine(merged);
                }
                _ => pat.warps.insert(0, WarpOp::affine(tr.inverse)),
            }
        }
        Some(pat)
    }

    /// [`Materials::finish`] of a texture layer's finish, remembered by pointer for the next layer
    /// that shares the same `Arc` (a finish with `irid` is lowered each time: each use reports it).
    fn shared_finish(
        &mut self,
        f: &std::sync::Arc<desc::Finish>,
        span: crate::diagnostics::Span,
        r: &mut Report,
    ) -> u32 {
        if let Some((last, i)) = &self.last_finish
            && std::sync::Arc::ptr_eq(last, f)
        {
            return *i;
        }
        let i = self.finish(f, span, r);
        if f.irid.is_none() {
            self.last_finish = Some((std::sync::Arc::clone(f), i));
        }
        i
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
            crand: f.crand,
        };
        let key = finish_key(&fin);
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
        _span: crate::diagnostics::Span,
        r: &mut Report,
    ) -> u32 {
        for m in &i.media {
            r.node(m);
        }
        self.interiors.push(Interior {
            ior: i.ior,
            fade_distance: i.fade_distance,
            fade_power: i.fade_power,
            fade_color: i.fade_color,
            hollow,
            dispersion: i.dispersion,
            dispersion_samples: i.dispersion_samples,
        });
        (self.interiors.len() - 1) as u32
    }

    /// Whether texture `i` (or a texture its texture maps select) is uv-mapped somewhere.
    pub fn texture_uses_uv(&self, i: u32) -> bool {
        let Some(t) = self.textures.get(i as usize) else {
            return false;
        };
        t.uses_uv()
            || t.layers.iter().any(|l| match l {
                Layer::Mapped { map, .. } => {
                    map.iter().any(|&(_, k)| k != i && self.texture_uses_uv(k))
                }
                Layer::Plain(_) => false,
            })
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
                Pigment::Image { image, .. } => {
                    f.varying_textures = true;
                    f.transparency |= crate::render::image_map::may_be_transparent(image);
                }
                Pigment::UvMapped(inner) => {
                    f.uv_mapping = true;
                    pig(inner, f);
                }
            }
        }
        for t in &self.textures {
            for l in &t.layers {
                match l {
                    Layer::Plain(pl) => {
                        pig(&pl.pigment, f);
                        f.varying_textures |= pl.normal.is_some();
                        f.uv_mapping |= pl.normal.as_ref().is_some_and(Normal::uses_uv);
                    }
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
            // Rays leaving a surface fade with any non-zero fade_distance (shadow rays need a
            // positive fade_power as well: `shade::interior_fade`).
            f.interior_fade |= i.fade_distance.abs() > crate::render::shade::EPSILON;
            f.dispersion |= i.dispersion != 1.0;
        }
    }
}
