//! POV-Ray 3.7's whole-ray algorithm (semantics reference §3.13): nearest hit, layered shading with
//! lights and filtered shadows, transmission/refraction with interior fade, reflection, sky and fog.

use glam::{DVec2, DVec3};
use smallvec::SmallVec;

use crate::color::{Color, gray};
use crate::render::area_light::LightPoints;
use crate::render::csg::{Hit, RayKind};
use crate::render::light::LightSample;
use crate::render::pattern::{Normal, Pattern};
use crate::render::ray::Ray;
use crate::render::scene::Scene;
use crate::render::shade::{self, EPSILON, Finish};
use crate::render::shapes::Shape;
use crate::render::texture::{Layer, PlainLayer, entry_search};
use crate::stats;

mod constant_shadow;
mod corners;
mod dispersion;
mod exact;
mod one_layer;
mod shadow_hits;
mod solid;
use dispersion::Band;
use shadow_hits::{ShadowHits, Step};

/// POV-Ray's `MIN_ISECT_DEPTH`: POV-Ray ignores hits closer than this along every ray. whitted does
/// not use it: secondary rays start off the surface by the hit point's error bound (see
/// [`Surface::spawn`]), which works at every scale, where a fixed distance leaks light below it.
pub const MIN_ISECT_DEPTH: f64 = 1e-4;
/// POV-Ray's shadow-ray tolerance (ignored near both ends); kept for reference, see [`MIN_ISECT_DEPTH`].
pub const SHADOW_TOLERANCE: f64 = 1e-3;
/// Secondary rays start this many error bounds off the surface and ignore hits closer than that:
/// the bound covers the hit point, the factor covers the rounding of the next intersection's own `t`.
const OFFSET_ERRORS: f64 = 4.0;
/// Shadow rays stop this fraction short of the light (lights are points: nothing is hidden there).
const SHADOW_END: f64 = 1e-9;
/// POV-Ray's "infinite" distance.
pub const BOUND_HUGE: f64 = 2e10;
/// Guard against endless walks along shadow rays through many transparent surfaces.
pub(super) const MAX_SHADOW_SURFACES: usize = 256;

/// Whether a shadow segment's filter product has fallen so low that no light passes: where the
/// filtered-shadow walks stop.
#[inline(always)]
fn shadow_absorbed(filter: DVec3) -> bool {
    filter == DVec3::ZERO || filter.abs().max_element() < 1e-12
}

/// Traces rays through one scene. Holds no mutable state, so one tracer serves all threads.
#[derive(Debug, Clone, Copy)]
pub struct Tracer<'a> {
    pub scene: &'a Scene,
}

/// Where a ray is and what it carries.
#[derive(Debug, Clone)]
struct RayState<'s> {
    /// Trace level of the ray being shaded (the primary ray is level 1).
    level: u32,
    weight: f64,
    kind: RayKind,
    /// Interiors the ray is inside, innermost last.
    interiors: &'s [u32],
    /// Where area lights are sampled (the same for the whole ray tree).
    light_points: LightPoints<'s>,
    /// The spectral band of a ray split by dispersion (and of the rays below it).
    band: Option<Band>,
}

// Shading buffers live on the stack up to these sizes (a heap allocation per hit and buffer cost
// about 10% of the Whitted scene's instructions, measured with callgrind).
/// Interiors a ray is inside.
type Interiors = SmallVec<[u32; 8]>;
/// Plain layers of a texture at a point, top first.
type Layers<'a> = SmallVec<[(&'a PlainLayer, DVec3); 4]>;

/// A reflecting layer's reflectivity, reflected-ray weight, normal and `1/exponent`.
type Reflected = (DVec3, f64, DVec3, f64);

/// The outcome of crossing a surface with an interior.
struct Crossing {
    /// Refraction ratio `n_from / n_to`.
    eta: f64,
    /// The container after crossing.
    interiors: Interiors,
    /// Whether the ray leaves the innermost interior it was in (interior fade applies).
    leaving: bool,
}

/// What one light contributes at the current hit (computed lazily).
#[derive(Debug, Clone, Copy)]
enum LightState {
    Unknown,
    /// No light arrives (outside a spot cone, zero colour).
    Dark,
    /// Attenuated, shadow not yet traced.
    Lit(LightSample),
    /// Attenuated and filtered by shadows.
    Shadowed(LightSample),
}

fn sample_color(s: &LightState) -> DVec3 {
    match s {
        LightState::Shadowed(s) => s.color,
        _ => DVec3::ZERO,
    }
}

/// The `tmin` of a camera ray from `origin`, the rounding bound of the origin given as a point:
/// only the rounding of the camera position limits how close a visible surface may be.
pub(crate) fn primary_tmin(origin: DVec3) -> f64 {
    crate::render::shapes::error::gamma(3) * origin.abs().max_element()
}

impl<'s> RayState<'s> {
    /// The state of a camera ray (level 1: the caller sets a ray's own level).
    fn primary(interiors: &'s [u32], light_points: LightPoints<'s>) -> RayState<'s> {
        RayState {
            level: 1,
            weight: 1.0,
            kind: RayKind::Primary,
            interiors,
            light_points,
            band: None,
        }
    }
}

impl Surface<'_> {
    /// A secondary ray leaving this point along the unit `dir`, and the `tmin` it must use (pbrt-v4's
    /// spawned rays): the origin is pushed off the surface along the geometric normal, to the side the
    /// ray leaves to, by a multiple of the hit point's error bound, so the surface it starts on lies
    /// behind it at any scale; hits closer than that push are ignored as well.
    // Always inlined: with the solid path's early refusals it became a call (callgrind).
    #[inline(always)]
    fn spawn(&self, dir: DVec3) -> (Ray, f64) {
        self.shadow_start().spawn(dir)
    }

    /// Where this point's shadow rays start (for the area-light code, which spawns many).
    pub(crate) fn shadow_start(&self) -> ShadowStart {
        let off = OFFSET_ERRORS * self.hit.shape.error;
        ShadowStart {
            p: self.p,
            nraw: self.nraw,
            off: if off.is_finite() { off } else { 0.0 },
        }
    }
}

/// A surface point with the push its spawned rays need (see [`Surface::spawn`]); copyable so that
/// the area-light code can spawn one shadow ray per light sample.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ShadowStart {
    /// The hit point.
    pub(crate) p: DVec3,
    /// Geometric normal facing the incoming ray.
    nraw: DVec3,
    /// Error-bound push off the surface (also the ray's `tmin`).
    off: f64,
}

impl ShadowStart {
    /// A bare point with no surface under it (API callers that only know a position): rays start
    /// at the point and ignore hits closer than POV-Ray's shadow tolerance.
    pub(crate) fn at(p: DVec3) -> ShadowStart {
        ShadowStart {
            p,
            nraw: DVec3::ZERO,
            off: SHADOW_TOLERANCE,
        }
    }

    /// A ray from this point along the unit `dir`, and its `tmin`.
    #[inline(always)]
    pub(crate) fn spawn(&self, dir: DVec3) -> (Ray, f64) {
        let side = if self.nraw.dot(dir) < 0.0 { -1.0 } else { 1.0 };
        (
            Ray::new(self.p + self.nraw * (side * self.off), dir),
            self.off,
        )
    }
}

/// One surface point being shaded.
struct Surface<'h> {
    p: DVec3,
    /// Unit ray direction.
    i: DVec3,
    /// Geometric normal facing the ray.
    nraw: DVec3,
    /// Shading normal facing the ray.
    n: DVec3,
    hit: &'h Hit,
    /// Where textures are evaluated: `p`, or the texture map pattern's point inside a map entry.
    tp: DVec3,
    /// Texture map patterns the texture sits in, outermost first (layer normals are warped
    /// through them, as POV-Ray's `Warp_Normal` does).
    maps: Vec<&'h Pattern>,
    /// The surface's uv coordinates (zero unless the scene uses uv mapping).
    uv: DVec2,
}

impl<'a> Tracer<'a> {
    /// A tracer for `scene`.
    pub fn new(scene: &'a Scene) -> Tracer<'a> {
        Tracer { scene }
    }

    /// The colour seen along a camera ray: rgb and transmit (`t`) of the result.
    pub fn trace_primary(&self, ray: &Ray, interiors: &[u32]) -> Color {
        self.trace_primary_with(ray, interiors, LightPoints::Grid)
    }

    /// [`Tracer::trace_primary`] with area lights sampled at `light_points` at every surface the
    /// ray tree meets (see [`LightPoints`]); `LightPoints::Grid` is POV-Ray's sampling.
    pub fn trace_primary_with(
        &self,
        ray: &Ray,
        interiors: &[u32],
        light_points: LightPoints,
    ) -> Color {
        let st = RayState::primary(interiors, light_points);
        self.trace(ray, primary_tmin(ray.origin), &st, false)
    }

    /// [`Tracer::trace_primary_with`] for a ray whose nearest hit `hit` has been found already:
    /// what `Geometry::closest` returns for the ray in `(primary_tmin(origin), BOUND_HUGE)`
    /// (camera rays traced in packets, see `render::primary_batch`).
    pub(crate) fn trace_primary_hit(
        &self,
        ray: &Ray,
        interiors: &[u32],
        light_points: LightPoints,
        hit: Option<Hit>,
    ) -> Color {
        let st = RayState::primary(interiors, light_points);
        self.trace_nearest(ray, primary_tmin(ray.origin), &st, false, Some(&hit))
    }

    /// The interiors a camera ray starting at `p` is inside.
    pub fn camera_container(&self, p: DVec3) -> Vec<u32> {
        self.scene.geometry.containing_interiors(p)
    }

    /// Whether [`Tracer::trace`] refuses a ray of weight `weight` spawned at a hit of a ray at
    /// level `parent_level` (black, and nothing counted): callers that can test this early skip
    /// spawning it.
    #[inline(always)]
    fn refuses(&self, parent_level: u32, weight: f64) -> bool {
        let s = &self.scene.settings;
        parent_level >= s.max_trace_level || weight < s.adc_bailout
    }

    /// `TraceRay`: `st` is the state of the ray, `st.level` its own level: one more than its
    /// parent's, or the parent's for a `continued` ray (ior-matched transmission). Taking the
    /// level from the caller saves a copy of the state per ray.
    #[inline(always)]
    fn trace(&self, ray: &Ray, tmin: f64, st: &RayState, continued: bool) -> Color {
        self.trace_nearest(ray, tmin, st, continued, None)
    }

    /// [`Tracer::trace`], with the ray's nearest hit in `(tmin, BOUND_HUGE)` given as `known`
    /// where it was found already (one body for both: two copies made the compiler stop
    /// inlining `shade`, +0.35 M instructions on the Whitted scene at 240x180, callgrind).
    fn trace_nearest(
        &self,
        ray: &Ray,
        tmin: f64,
        st: &RayState,
        continued: bool,
        known: Option<&Option<Hit>>,
    ) -> Color {
        // POV-Ray checks the level before counting this ray, so a continued ray at the last level is refused too.
        let parent_level = if continued {
            st.level
        } else {
            st.level.saturating_sub(1)
        };
        if self.refuses(parent_level, st.weight) {
            return Color::BLACK;
        }
        stats::level(st.level);
        let found;
        let hit = match known {
            Some(hit) => hit,
            None => {
                found = self.scene.geometry.closest(ray, tmin, BOUND_HUGE, st.kind);
                &found
            }
        };
        // By reference: moving the hit out of the option copied its 104 bytes (callgrind).
        let (col, dist) = match hit {
            Some(h) => (self.shade(ray, h, st), h.shape.t),
            None => (self.sky(ray.dir), BOUND_HUGE),
        };
        let atmosphere = !self.scene.sky.rainbows.is_empty() || self.scene.features.fog;
        if atmosphere && self.is_hollow(st.interiors) {
            // POV-Ray adds rainbows first, then fog.
            let col = self.rainbows(col, ray, dist);
            return if self.scene.features.fog {
                self.fog(col, ray, dist)
            } else {
                col
            };
        }
        col
    }

    fn is_hollow(&self, interiors: &[u32]) -> bool {
        interiors
            .iter()
            .all(|&i| self.scene.interiors[i as usize].hollow)
    }

    /// The texture that applies to a hit.
    fn texture_of(&self, hit: &Hit, back: bool) -> u32 {
        let prim = &self.scene.geometry.prims[hit.prim as usize];
        if back && let Some(t) = prim.interior_texture {
            return t;
        }
        if let (Some(slot), Shape::Mesh { textures, .. }) =
            (hit.shape.face_texture, &prim.shape.shape)
            && let Some(&t) = textures.get(slot as usize)
        {
            return t;
        }
        prim.texture
    }

    /// Plain layers of a texture at `p`, top first, each with the point its patterns are evaluated
    /// at (texture maps inside layered textures choose their nearest entry).
    fn collect_layers(&self, tex: u32, p: DVec3, out: &mut Layers<'a>) {
        for layer in &self.scene.textures[tex as usize].layers {
            match layer {
                Layer::Plain(pl) => out.push((pl, p)),
                Layer::Mapped { pattern, map } => {
                    if map.is_empty() {
                        continue;
                    }
                    let tp = pattern.warp_point(p);
                    let v = pattern.value_at_warped(tp);
                    let (a, b, s) = entry_search(map.iter().map(|e| e.0), v);
                    self.collect_layers(map[if s < 0.5 { a } else { b }].1, tp, out);
                }
            }
        }
    }

    /// A layer's perturbed normal (POV-Ray's `Perturb_Normal`, warped through the texture maps
    /// around the layer).
    fn layer_normal(&self, normal: &Normal, tp: DVec3, sf: &Surface) -> DVec3 {
        let mut n = sf.n;
        for m in &sf.maps {
            n = m.normal_to_pattern(n);
        }
        n = normal.perturb_uv(tp, n, sf.uv);
        for m in sf.maps.iter().rev() {
            n = m.normal_from_pattern(n);
        }
        if n == DVec3::ZERO || !n.is_finite() {
            sf.n
        } else {
            n
        }
    }

    fn shade(&self, ray: &Ray, hit: &Hit, st: &RayState) -> Color {
        let (sf, back) = self.surface(ray, hit);
        // Mesh triangles with a texture per corner blend three shaded textures (own file).
        if self.scene.features.corner_textures
            && let Some(c) = self.shade_corners(&sf, st, back)
        {
            return c;
        }
        let tex = self.texture_of(hit, back);
        // One plain colour lit by point lights: the plan compiled at lowering (own file).
        if let Some(plan) = self.scene.shade_plan.solid(tex)
            && self.solid_path_on()
        {
            return self.shade_solid(plan, &sf, st);
        }
        // A texture made of one texture map blends the shaded results of its entries.
        self.shade_texture(tex, &sf, st)
    }

    /// The surface point a ray's hit shades, and whether the ray meets its back.
    fn surface<'h>(&self, ray: &Ray, hit: &'h Hit) -> (Surface<'h>, bool) {
        let i = ray.dir;
        let p = ray.at(hit.shape.t);
        // Like POV-Ray, smooth shapes have only their interpolated normal: it decides the side too.
        // glam's `try_normalize` then `is_finite`, in fewer instructions (own file).
        let n_out = hit
            .shape
            .shading
            .and_then(exact::try_normalize_finite)
            .or_else(|| exact::try_normalize_finite(hit.shape.normal))
            .unwrap_or(-i);
        let back = n_out.dot(i) > 0.0;
        let nraw = if back { -n_out } else { n_out };
        let n = nraw;
        let (uv, tp) = self.surface_uv(hit, p);
        let sf = Surface {
            p,
            i,
            nraw,
            n,
            hit,
            tp,
            maps: Vec::new(),
            uv,
        };
        (sf, back)
    }

    /// The hit's uv coordinates and the point its texture is evaluated at: `<u, v, 0>` for objects
    /// with `uv_mapping`, else `p` (POV-Ray switches the whole texture to uv space there).
    fn surface_uv(&self, hit: &Hit, p: DVec3) -> (DVec2, DVec3) {
        if !self.scene.features.uv_mapping {
            return (DVec2::ZERO, p);
        }
        let prim = &self.scene.geometry.prims[hit.prim as usize];
        let uv = prim.shape.uv(p, &hit.shape);
        let tp = if prim.flags.uv_mapping {
            DVec3::new(uv.x, uv.y, 0.0)
        } else {
            p
        };
        (uv, tp)
    }

    fn shade_texture(&self, tex: u32, sf: &Surface, st: &RayState) -> Color {
        let layers = &self.scene.textures[tex as usize].layers;
        if let [Layer::Mapped { pattern, map }] = layers.as_slice()
            && !map.is_empty()
        {
            // The entries are shaded at the pattern's point (POV-Ray's `Warp_EPoint` before the
            // blend map lookup), with normals warped through the pattern.
            let tp = pattern.warp_point(sf.tp);
            let v = pattern.value_at_warped(tp);
            let (a, b, s) = entry_search(map.iter().map(|e| e.0), v);
            let mut maps = sf.maps.clone();
            maps.push(pattern);
            let inner = Surface {
                tp,
                maps,
                hit: sf.hit,
                ..*sf
            };
            let cb = self.shade_texture(map[b].1, &inner, st);
            if a == b {
                return cb;
            }
            let ca = self.shade_texture(map[a].1, &inner, st);
            return ca + (cb - ca) * s;
        }
        // One plain layer (most textures) without the layer list.
        if let [Layer::Plain(pl)] = layers.as_slice() {
            return self.shade_one_layer(pl, sf.tp, sf, st);
        }
        let mut plain = Layers::new();
        self.collect_layers(tex, sf.tp, &mut plain);
        self.shade_layers(&plain, sf, st)
    }

    /// How the ray's container changes when it crosses the surface of `interior`.
    fn crossing(&self, interiors: &[u32], interior: u32) -> Crossing {
        let ior = |k: u32| self.scene.interiors[k as usize].ior;
        let atmosphere = 1.0;
        match interiors.iter().position(|&k| k == interior) {
            None => {
                let outside = interiors.last().map_or(atmosphere, |&k| ior(k));
                let mut v = Interiors::from_slice(interiors);
                v.push(interior);
                Crossing {
                    eta: outside / ior(interior),
                    interiors: v,
                    leaving: false,
                }
            }
            Some(pos) => {
                let mut v = Interiors::from_slice(interiors);
                v.remove(pos);
                if pos + 1 == interiors.len() {
                    let next = v.last().map_or(atmosphere, |&k| ior(k));
                    Crossing {
                        eta: ior(interior) / next,
                        interiors: v,
                        leaving: true,
                    }
                } else {
                    Crossing {
                        eta: 1.0,
                        interiors: v,
                        leaving: false,
                    }
                }
            }
        }
    }

    /// The relative ior fresnel reflection uses (POV-Ray's `ComputeRelativeIOR`). It is not the
    /// refraction ratio inverted: for a ray inside several interiors that hits one of them,
    /// POV-Ray divides the innermost interior's ior by the hit one's, which is 1 when the hit
    /// interior is the innermost (a glass sphere seen from a camera inside a plane's half-space:
    /// its inner surface reflects only `reflection`'s minimum).
    #[inline(always)]
    fn fresnel_ior(&self, interiors: &[u32], interior: u32) -> f64 {
        let ior = |k: u32| self.scene.interiors[k as usize].ior;
        let atmosphere = 1.0;
        match interiors.last() {
            None => ior(interior) / atmosphere,
            Some(&last) if interiors.contains(&interior) => {
                if interiors.len() == 1 {
                    atmosphere / ior(interior)
                } else {
                    ior(last) / ior(interior)
                }
            }
            Some(&last) => ior(interior) / ior(last),
        }
    }

    fn shade_layers(&self, layers: &[(&PlainLayer, DVec3)], sf: &Surface, st: &RayState) -> Color {
        let scene = self.scene;
        let settings = &scene.settings;
        let features = &scene.features;
        let prim = &scene.geometry.prims[sf.hit.prim as usize];
        let interior = prim.interior;
        let (p, i) = (sf.p, sf.i);
        // Refraction uses the top layer's normal (POV-Ray's `TopNormal`).
        let mut top_n = None;

        let mut light_states: SmallVec<[LightState; 8]> =
            smallvec::smallvec![LightState::Unknown; scene.lights.len()];
        // One slice for the whole hit: each access through the buffer tested where it lives, and
        // each state was copied out and back (about 60 instructions a hit, callgrind).
        let lights = light_states.as_mut_slice();

        let mut fil = DVec3::ONE;
        let mut trans = 1.0f64;
        let mut result = DVec3::ZERO;
        let mut reflections: SmallVec<[Reflected; 2]> = SmallVec::new();

        for &(layer, tp) in layers {
            if trans <= settings.adc_bailout {
                break;
            }
            let n = match &layer.normal {
                Some(normal) if settings.quality.normals => self.layer_normal(normal, tp, sf),
                _ => sf.n,
            };
            top_n.get_or_insert(n);
            let cos_view = -i.dot(n);
            let c = layer.pigment.eval_uv(tp, sf.uv);
            let fin = &scene.finishes[layer.finish as usize];
            let rgb = c.rgb_vec();

            let mut r_l = DVec3::ZERO;
            if features.reflection && settings.quality.reflections && fin.reflection.is_active() {
                let eta = if fin.reflection.fresnel {
                    self.fresnel_ior(st.interiors, interior)
                } else {
                    1.0
                };
                r_l = shade::reflectivity(&fin.reflection, cos_view, eta, rgb);
                if r_l != DVec3::ZERO {
                    reflections.push((r_l, st.weight * trans, n, fin.reflection.inv_exponent));
                }
            }

            let att = shade::opacity(rgb, c.f, c.t, settings.legacy);
            let mut local =
                rgb * fin.ambient * settings.ambient_light * att + rgb * fin.emission * att;
            // At quality 0 and 1 POV-Ray shows the pigment colour, unlit.
            let lit = if settings.quality.ambient_only {
                &[][..]
            } else {
                &scene.lights[..]
            };
            for ((j, light), state) in lit.iter().enumerate().zip(lights.iter_mut()) {
                // `area_illumination` shades per sample, each attenuated on its own.
                let full_area = match &light.area {
                    Some(a) if a.full_area && settings.quality.area_lights => Some(&**a),
                    _ => None,
                };
                if let LightState::Unknown = *state {
                    let s = match full_area {
                        None => light.sample(p),
                        Some(_) => light.sample_unattenuated(p),
                    };
                    *state = s.map_or(LightState::Dark, LightState::Lit);
                }
                let sample = match *state {
                    LightState::Lit(s) | LightState::Shadowed(s) => s,
                    LightState::Unknown | LightState::Dark => continue,
                };
                let cos = n.dot(sample.dir);
                let mut backside = false;
                // POV-Ray skips this test for `area_illumination` lights (each sample has its own).
                if !prim.flags.double_illuminate && cos < EPSILON && full_area.is_none() {
                    if fin.diffuse_back != 0.0 {
                        backside = true;
                    } else {
                        continue;
                    }
                }
                // Shadow rays are traced once per hit and light, and only when some layer needs them.
                if let LightState::Lit(s) = *state {
                    let color = if light.shadowless || !settings.quality.shadows {
                        s.color
                    } else {
                        // Below quality 5 POV-Ray lights an area light as a point light.
                        match &light.area {
                            Some(_) if settings.quality.area_lights => {
                                self.area_shadow(j, sf.shadow_start(), &s, st.light_points)
                            }
                            _ => s.color * self.shadow_filter(sf.shadow_start(), &s),
                        }
                    };
                    *state = LightState::Shadowed(LightSample { color, ..s });
                }
                let lc = sample_color(state);
                if lc == DVec3::ZERO {
                    continue;
                }
                let term = LightTerm {
                    fin,
                    att,
                    rgb,
                    p,
                    i,
                    n,
                    light: j,
                    shadowless: light.shadowless,
                };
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
            if settings.quality.ambient_only {
                result = rgb;
            } else {
                result += fil * local;
            }
            fil *= rgb * c.f + DVec3::splat(c.t);
            if fin.conserve_energy {
                fil *= (DVec3::ONE - r_l).min(DVec3::ONE);
            }
            trans = gray(fil).abs().min(1.0);
        }

        let n = top_n.unwrap_or(sf.n);
        self.transmit_and_reflect(sf, st, n, fil, trans, result, &reflections)
    }

    /// The rest of shading once the layers are lit: the transmitted (or refracted) ray through
    /// the layers' filter `fil` (with `trans` its grey value), the reflected rays, and the
    /// clean-up of the colour. `n` is the top layer's normal.
    #[allow(clippy::too_many_arguments)]
    fn transmit_and_reflect(
        &self,
        sf: &Surface,
        st: &RayState,
        n: DVec3,
        fil: DVec3,
        trans: f64,
        mut result: DVec3,
        reflections: &[Reflected],
    ) -> Color {
        let scene = self.scene;
        let settings = &scene.settings;
        let features = &scene.features;
        let interior = scene.geometry.prims[sf.hit.prim as usize].interior;
        let i = sf.i;
        let mut out_t = 0.0;
        let mut tir = false;
        if features.transparency && settings.quality.refractions && trans > settings.adc_bailout {
            let cr = self.crossing(st.interiors, interior);
            let inter = &scene.interiors[interior as usize];
            let fade = if cr.leaving && features.interior_fade {
                shade::interior_fade_surface(
                    sf.hit.shape.t,
                    inter.fade_distance,
                    inter.fade_power,
                    inter.fade_color,
                )
            } else {
                DVec3::ONE
            };
            let w = st.weight * fil.abs().max_element();
            // Transmitted rays of camera rays are still image rays; below a reflection they stay
            // reflection rays (POV-Ray's ray flags).
            let kind = if st.kind == RayKind::Reflection {
                RayKind::Reflection
            } else {
                RayKind::Primary
            };
            let tst = RayState {
                weight: w,
                kind,
                interiors: &cr.interiors,
                ..st.clone()
            };
            // Dispersion (its own file): the ratio of the two sides' `dispersion`s.
            let disp = features
                .dispersion
                .then(|| self.dispersion_crossing(st.interiors, interior))
                .filter(|d| (d.ratio - 1.0).abs() >= EPSILON);
            if (cr.eta - 1.0).abs() < EPSILON && disp.is_none() {
                stats::bump(stats::ray::TRANSMITTED);
                let (ray, tmin) = sf.spawn(i);
                let tc = self.trace(&ray, tmin, &tst, true);
                result += fade * tc.rgb_vec() * fil;
                out_t = gray(fade) * tc.t * trans;
            } else if let (Some(d), None) = (disp, st.band) {
                // Split into spectral bands: no total reflection reported, no transmit kept.
                let c = self.refract_dispersed(sf, n, cr.eta, d, &tst, st.interiors);
                result += fade * c * fil;
            } else {
                // A band ray refracts with its band's ior.
                let eta = match (disp, st.band) {
                    (Some(d), Some(band)) => band.eta(cr.eta, d.ratio),
                    _ => cr.eta,
                };
                let (tc, total) = self.refract(sf, n, eta, st.band, &tst, st.interiors);
                if total {
                    tir = true;
                    result += fade * tc.rgb_vec();
                } else {
                    result += fade * tc.rgb_vec() * fil;
                    out_t = gray(fade) * tc.t * trans;
                }
            }
        }

        for &(r, w, nl, inv_exp) in reflections {
            if tir && nl == n {
                continue;
            }
            let dir = mirror(i, nl, sf.nraw);
            stats::bump(stats::ray::REFLECTED);
            let rst = RayState {
                level: st.level + 1,
                weight: w * r.abs().max_element(),
                kind: RayKind::Reflection,
                ..st.clone()
            };
            let (ray, tmin) = sf.spawn(dir);
            let rc = self.trace(&ray, tmin, &rst, false).rgb_vec();
            let rc = if inv_exp == 1.0 {
                rc
            } else {
                rc.max(DVec3::ZERO).powf(inv_exp)
            };
            result += r * rc;
        }

        let result = if result.is_finite() {
            result
        } else {
            DVec3::ZERO
        };
        Color::rgbft(result.x, result.y, result.z, 0.0, out_t)
    }

    /// The ray refracted at `sf` about the normal `n` with the ratio `eta`, carrying `band`, or the
    /// totally reflected one (which stays in `outer`, the container before the surface); the
    /// colour it brings and whether it was totally reflected. `tst` is the transmitted rays' state.
    fn refract(
        &self,
        sf: &Surface,
        n: DVec3,
        eta: f64,
        band: Option<Band>,
        tst: &RayState,
        outer: &[u32],
    ) -> (Color, bool) {
        let i = sf.i;
        let c = -i.dot(n);
        let k = 1.0 + eta * eta * (c * c - 1.0);
        if k < 0.0 {
            stats::bump(stats::ray::INTERNAL_REFLECTED);
            let dir = mirror(i, n, sf.nraw);
            let rst = RayState {
                level: tst.level + 1,
                interiors: outer,
                kind: RayKind::Reflection,
                ..tst.clone()
            };
            let (ray, tmin) = sf.spawn(dir);
            (self.trace(&ray, tmin, &rst, false), true)
        } else {
            let dir = (i * eta + n * (eta * c - k.sqrt()))
                .try_normalize()
                .unwrap_or(i);
            stats::bump(stats::ray::REFRACTED);
            let rst = RayState {
                level: tst.level + 1,
                band,
                ..tst.clone()
            };
            let (ray, tmin) = sf.spawn(dir);
            (self.trace(&ray, tmin, &rst, false), false)
        }
    }

    /// The filter a light's shadow ray accumulates on its way from `p` (§3.9).
    pub(crate) fn shadow_filter(&self, start: ShadowStart, s: &LightSample) -> DVec3 {
        stats::bump(stats::ray::SHADOW);
        let filter = self.shadow_filter_uncounted(start, s);
        if filter != DVec3::ONE {
            stats::bump(stats::ray::SHADOW_BLOCKED);
        }
        filter
    }

    fn shadow_filter_uncounted(&self, start: ShadowStart, s: &LightSample) -> DVec3 {
        let (ray, tmin) = start.spawn(s.dir);
        let tmax = s.distance * (1.0 - SHADOW_END);
        if tmax.partial_cmp(&tmin) != Some(std::cmp::Ordering::Greater) {
            return DVec3::ONE;
        }
        let geo = &self.scene.geometry;
        if !self.scene.features.transparency {
            let casters = &self.scene.shadow_casters;
            let blocked = if casters.applies_to(geo) {
                casters.any_hit(geo, &ray, tmin, tmax)
            } else {
                geo.any_shadow_hit(&ray, tmin, tmax)
            };
            return if blocked { DVec3::ZERO } else { DVec3::ONE };
        }
        // Leaves with a constant filter need no texture look-up where nothing else (interior
        // fade, corner textures) depends on the side or the point: the product below, same bits.
        let constant = !self.scene.features.interior_fade && !self.scene.features.corner_textures;
        // Spheres and planes only: the same walk in one pass (trace/constant_shadow.rs).
        if constant
            && !stats::enabled()
            && let Some(f) = self
                .scene
                .shadow_casters
                .constant_for(geo)
                .and_then(|c| c.segment_filter(&ray, tmin, tmax))
        {
            return f;
        }
        let mut filter = DVec3::ONE;
        let mut t0 = tmin;
        let mut entered: SmallVec<[(u32, f64); 8]> = SmallVec::new();
        let mut layers = Layers::new();
        let mut hits = ShadowHits::new(geo, &self.scene.shadow_casters);
        if !hits.start(&ray, t0, tmax) {
            // An opaque leaf blocks the segment (see `ShadowHits::start`).
            return DVec3::ZERO;
        }
        for _ in 0..MAX_SHADOW_SURFACES {
            let next = if constant {
                hits.next_crossing(&ray, t0, tmax)
            } else {
                hits.next(&ray, t0, tmax).map(Step::Surface)
            };
            let hit = match next {
                None => break,
                Some(Step::Surface(hit)) => hit,
                Some(Step::Constant {
                    t,
                    error,
                    filter: k,
                }) => {
                    filter *= k;
                    if shadow_absorbed(filter) {
                        return DVec3::ZERO;
                    }
                    t0 = t + OFFSET_ERRORS * error;
                    continue;
                }
            };
            let q = ray.at(hit.shape.t);
            let back = hit.shape.shading.unwrap_or(hit.shape.normal).dot(s.dir) > 0.0;
            let (uv, tq) = self.surface_uv(&hit, q);
            let corner = if self.scene.features.corner_textures {
                self.corner_filter(&hit, q, tq, uv, back, &mut layers)
            } else {
                None
            };
            if let Some(f) = corner {
                filter *= f;
            } else {
                let tex = self.texture_of(&hit, back);
                if let [Layer::Plain(pl)] = self.scene.textures[tex as usize].layers.as_slice() {
                    // One plain layer (most textures) without the layer list.
                    let c = pl.pigment.eval_uv(tq, uv);
                    filter *= c.shadow_filter();
                } else {
                    layers.clear();
                    self.collect_layers(tex, tq, &mut layers);
                    for (layer, tq) in &layers {
                        let c = layer.pigment.eval_uv(*tq, uv);
                        filter *= c.shadow_filter();
                    }
                }
            }
            if filter == DVec3::ZERO {
                return DVec3::ZERO;
            }
            if self.scene.features.interior_fade {
                let k = geo.prims[hit.prim as usize].interior;
                if back {
                    let start = entered
                        .iter()
                        .rposition(|e| e.0 == k)
                        .map_or(0.0, |pos| entered.remove(pos).1);
                    let inter = &self.scene.interiors[k as usize];
                    filter *= shade::interior_fade(
                        hit.shape.t - start,
                        inter.fade_distance,
                        inter.fade_power,
                        inter.fade_color,
                    );
                } else {
                    entered.push((k, hit.shape.t));
                }
            }
            if filter.abs().max_element() < 1e-12 {
                return DVec3::ZERO;
            }
            // Step past this surface by its own error bound, so that it is not met again.
            t0 = hit.shape.t + OFFSET_ERRORS * hit.shape.error;
        }
        filter
    }

    /// What a ray that hits nothing sees (§3.10).
    // Inlined, with the sky spheres out of line: most scenes have none, and the call cost more
    // than the background's arithmetic (about 60 instructions a miss, callgrind).
    #[inline]
    pub fn sky(&self, dir: DVec3) -> Color {
        let sky = &self.scene.sky;
        let (mut col, fil) = if sky.spheres.is_empty() {
            (DVec3::ZERO, DVec3::ONE)
        } else {
            self.sky_spheres(dir)
        };
        let bg = sky.background;
        col += bg.rgb_vec() * (1.0 - bg.f - bg.t) * fil;
        Color::rgbft(
            col.x,
            col.y,
            col.z,
            0.0,
            gray(fil).clamp(0.0, 1.0) * (bg.f + bg.t),
        )
    }

    /// The colour the sky spheres add along `dir` and the filter they leave for the background.
    #[inline(never)]
    fn sky_spheres(&self, dir: DVec3) -> (DVec3, DVec3) {
        let sky = &self.scene.sky;
        let mut col = DVec3::ZERO;
        let mut fil = DVec3::ONE;
        for layer in &sky.spheres {
            let d = match &layer.sky_from_render {
                Some(m) => m.transform_vector3(dir).try_normalize().unwrap_or(dir),
                None => dir,
            };
            for pig in &layer.pigments {
                let c = pig.eval(d);
                col += c.rgb_vec() * (1.0 - c.f - c.t) * fil * layer.emission;
                fil *= c.shadow_filter();
            }
        }
        (col, fil)
    }

    /// The rainbows seen along a ray whose segment has length `dist` (POV-Ray's `ComputeRainbow`):
    /// each rainbow the ray meets blends its colour-map colour in, the more the farther the
    /// segment reaches; the results of several rainbows are averaged.
    fn rainbows(&self, col: Color, ray: &Ray, dist: f64) -> Color {
        let rainbows = &self.scene.sky.rainbows;
        if rainbows.is_empty() {
            return col;
        }
        let d = ray.dir;
        let mut sum = DVec3::ZERO;
        let mut transm = 1.0;
        let mut n = 0usize;
        for (index, rb) in rainbows.iter().enumerate() {
            let x = d.dot(rb.right);
            let mut y = d.dot(rb.up);
            let l = (x * x + y * y).sqrt();
            if l > 0.0 {
                y /= l;
            }
            let angle = y.clamp(-1.0, 1.0).acos().abs();
            if angle > rb.arc_angle {
                continue;
            }
            let cos_antisolar = d.dot(rb.antisolar);
            if cos_antisolar < 0.0 {
                continue;
            }
            let mut v = (cos_antisolar.min(1.0).acos() - rb.angle) / rb.width;
            if rb.jitter > 0.0 {
                v += (2.0 * shade::hash_random(d, index) - 1.0) * rb.jitter;
            }
            if !(0.0..=1.0 - EPSILON).contains(&v) {
                continue;
            }
            let cr = crate::pattern::color_map_lookup(&rb.color_map, v);
            let fade = if rb.falloff_width > 0.0 && angle > rb.falloff_angle {
                let f = (angle - rb.falloff_angle) / rb.falloff_width;
                (3.0 - 2.0 * f) * f * f
            } else {
                0.0
            };
            // The colour's transmit is the least attenuation.
            let k = (-dist / rb.distance).exp().max(fade * (1.0 - cr.t) + cr.t);
            let ki = 1.0 - k;
            let f = cr.f * ki;
            let c = cr.rgb_vec();
            sum += k * col.rgb_vec() * (DVec3::splat(1.0 - f) + f * c) + ki * c;
            transm *= k * cr.t;
            n += 1;
        }
        if n == 0 {
            return col;
        }
        let rgb = sum / n as f64;
        Color::rgbft(rgb.x, rgb.y, rgb.z, col.f, col.t * transm)
    }

    /// Fog over a ray segment of length `dist` (§3.12). All fogs see the same segment: their
    /// colours add up, their attenuations multiply.
    fn fog(&self, col: Color, ray: &Ray, dist: f64) -> Color {
        let mut sum_att = DVec3::ONE;
        let mut sum_col = DVec3::ZERO;
        for fog in &self.scene.fogs {
            let density = if fog.ground {
                ground_density(fog, ray, dist)
            } else {
                1.0
            };
            let depth = match &fog.turbulence {
                Some(turb) => turbulent_depth(turb, fog.distance, ray, dist),
                None => dist,
            };
            let att = (-depth * density / fog.distance).exp().max(fog.color.t);
            let c = fog.color.rgb_vec();
            sum_att *= att * (DVec3::splat(1.0 - fog.color.f) + c * fog.color.f);
            sum_col += (1.0 - att) * c;
        }
        let rgb = sum_col + sum_att * col.rgb_vec();
        Color::rgbft(rgb.x, rgb.y, rgb.z, 0.0, col.t * gray(sum_att))
    }
}

/// The fog depth of a ray segment thinned by the fog's turbulence at the segment's mid-point; the
/// farther the segment reaches, the less the turbulence counts (POV-Ray's fog turbulence).
fn turbulent_depth(
    turb: &crate::render::scene::FogTurbulence,
    distance: f64,
    ray: &Ray,
    dist: f64,
) -> f64 {
    let k = (-dist / distance).exp();
    if k == 0.0 {
        // Rays to the sky: no turbulence left (and no noise lookup at huge coordinates).
        return dist;
    }
    let p = ray.at(dist * 0.5) * turb.amount;
    let t = crate::pattern::noise::turbulence(p, &turb.fbm, turb.noise_generator);
    dist * (1.0 - k * (t * turb.depth).min(1.0))
}

/// Mean ground-fog density along the segment: 1 below height 0, `1/(1+h²)` above.
fn ground_density(fog: &crate::render::scene::Fog, ray: &Ray, dist: f64) -> f64 {
    let alt = if fog.alt != 0.0 { fog.alt } else { 1.0 };
    let h0 = (ray.origin.dot(fog.up) - fog.offset) / alt;
    let h1 = (ray.at(dist).dot(fog.up) - fog.offset) / alt;
    let integral = |a: f64, b: f64| {
        // ∫ρ dh from a to b (a ≤ b).
        let below = (b.min(0.0) - a.min(0.0)).max(0.0);
        let above = if b > 0.0 {
            b.atan() - a.max(0.0).atan()
        } else {
            0.0
        };
        below + above
    };
    if (h1 - h0).abs() < 1e-12 {
        return if h0 < 0.0 { 1.0 } else { 1.0 / (1.0 + h0 * h0) };
    }
    let (a, b) = if h0 < h1 { (h0, h1) } else { (h1, h0) };
    integral(a, b) / (b - a)
}

/// What one light's diffuse and highlight terms need of the layer being shaded.
struct LightTerm<'f> {
    fin: &'f Finish,
    /// The layer's opacity (weights diffuse).
    att: f64,
    rgb: DVec3,
    p: DVec3,
    i: DVec3,
    /// The layer's shading normal.
    n: DVec3,
    /// The light's index (salts `crand`).
    light: usize,
    shadowless: bool,
}

impl LightTerm<'_> {
    /// Adds the diffuse and highlights of light `lc` arriving along `dir` to `local`.
    // Always inlined: as a closure called from two places it stayed out of line (callgrind).
    #[inline(always)]
    fn add(&self, local: &mut DVec3, dir: DVec3, lc: DVec3, cos: f64, backside: bool) {
        let fin = self.fin;
        let dk = if backside {
            fin.diffuse_back
        } else {
            fin.diffuse
        };
        if dk > 0.0 {
            let mut intensity = dk * self.att * shade::diffuse_intensity(cos, fin.brilliance);
            if fin.crand > 0.0 {
                intensity -= crand_loss(self.p, self.light, fin.crand);
            }
            *local += lc * self.rgb * intensity;
        }
        if !backside && !self.shadowless && cos > 0.0 && (fin.phong > 0.0 || fin.specular > 0.0) {
            let tint = shade::metallic_tint(self.rgb, fin.metallic, cos);
            let mut h = 0.0;
            if fin.phong > 0.0 {
                h += shade::phong(self.i, self.n, dir, fin.phong, fin.phong_size);
            }
            if fin.specular > 0.0 {
                h += shade::specular(self.i, self.n, dir, fin.specular, fin.specular_exponent);
            }
            *local += lc * tint * h;
        }
    }
}

/// How much intensity `crand` takes from light `light` at `p`.
// Out of line: inlined, the compiler computed the point's hash ahead of the `crand` test for every
// layer, crand or not (about 50 instructions a layer, callgrind).
#[cold]
#[inline(never)]
fn crand_loss(p: DVec3, light: usize, crand: f64) -> f64 {
    shade::hash_random(p, light) * crand
}

/// The mirror direction of `i` about `n`; if it points into the surface (perturbed normals),
/// mirror about the raw normal instead.
fn mirror(i: DVec3, n: DVec3, nraw: DVec3) -> DVec3 {
    let r = i - n * (2.0 * i.dot(n));
    if r.dot(nraw) < 0.0 {
        i - nraw * (2.0 * i.dot(nraw))
    } else {
        r
    }
}
