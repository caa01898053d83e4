//! Render-ready patterns: POV-Ray's pattern functions, noise, warps, wave forms and colour maps.
//!
//! Shared by the renderer (pigments, normals, texture maps) and the interpreter (`vturbulence`,
//! `f_noise3d`, pattern functions). [`lower`] turns a scene-description [`desc::Pattern`] into a
//! span-free [`Pattern`]; [`Pattern::value`] evaluates POV-Ray's whole pipeline
//! (`Warp_EPoint` + `Evaluate_TPat`, semantics reference §4.2):
//!
//! 1. the warp chain (transforms as inverse maps, warps, and last the classic turbulence),
//! 2. the raw pattern value,
//! 3. `fmod(v·frequency + phase, 1.00001)` when the frequency is not 0, negative values wrapped,
//! 4. the wave form.
//!
//! Numbers POV-Ray keeps in single precision (frequency, phase, poly exponent, turbulence omega and
//! lambda, agate_turb, mortar, quilted controls, map entry values) are rounded to `f32` when lowering,
//! so that results agree with POV-Ray's to double precision.

mod kinds;
pub mod noise;
mod normal;
pub mod object;
mod rands;
pub mod warp;

use std::sync::Arc;

use glam::{DAffine3, DVec3};

pub use self::kinds::Crackle;
pub use self::noise::{Fbm, WaveSources};
pub use self::normal::{DEFAULT_ACCURACY, normal_perturbation, slope_map_value};
pub use self::warp::{Turb, WarpOp};
use crate::color::Color;
use crate::desc::{self, ColorMap, PatternKind, Unsupported, Wave};

/// A pattern function with its own parameters (what POV-Ray's `Evaluate_TPat` switches on).
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// `agate`, with `agate_turb` (POV-Ray default 1).
    Agate {
        turb_scale: f64,
    },
    /// `average`: has no value of its own. The renderer averages the map's entries, weighted by
    /// their values; [`Pattern::value`] returns 0.
    Average,
    Boxed,
    /// `brick`: `mortar` is stored as POV-Ray stores it (written value − 2·10⁻¹⁰, single precision).
    Brick {
        size: DVec3,
        mortar: f64,
    },
    /// `bozo`, `spotted` and `bumps` are all plain `Noise(p)`.
    Noise,
    Cells,
    Checker,
    Crackle(Crackle),
    Cylindrical,
    Dents,
    /// `gradient`: the direction is normalized.
    Gradient(DVec3),
    Granite,
    Hexagon,
    Leopard,
    Mandel {
        iterations: u32,
        exponent: u32,
    },
    Marble,
    Onion,
    Planar,
    Quilted {
        control0: f64,
        control1: f64,
    },
    Radial,
    Ripples,
    Spherical,
    /// `spiral1`/`spiral2`: POV-Ray keeps `arms` as a 16-bit integer (truncated).
    Spiral1 {
        arms: f64,
    },
    Spiral2 {
        arms: f64,
    },
    Square,
    Triangular,
    Cubic,
    Waves,
    Wood,
    Wrinkles,
    /// `function { ... }`: a user function of x, y, z; values above 1 wrap with `fmod(v, 1)`.
    Function(Arc<desc::FunctionRef>),
    /// `image_pattern` (and the placement of `image_map` pigments and `bump_map` normals).
    Image(Arc<desc::ImageMap>),
    /// `object { O }`: 1 inside the object, 0 outside.
    Object(Arc<object::InsideTest>),
    /// `pigment_pattern { P }`: the pigment's grey value (POV-Ray's `Colour::greyscale`).
    PigmentPattern(Arc<crate::render::texture::Pigment>),
}

/// A lowered pattern, ready for evaluation. Cheap to clone (wave sources are shared).
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern {
    pub kind: Kind,
    /// Which scene pattern this came from (bozo, spotted and bumps share [`Kind::Noise`] but differ
    /// as normals).
    pub normal_kind: NormalKind,
    pub wave: Wave,
    /// 0 for discrete patterns (no modulo step), as POV-Ray's parser sets it.
    pub frequency: f64,
    pub phase: f64,
    /// Warps and transforms in application order: world point → pattern space. The classic
    /// turbulence, when it displaces the point, is the last link.
    pub warps: Vec<WarpOp>,
    /// The classic `turbulence` (its value is also used directly by marble, wood, agate, spirals).
    pub classic_turbulence: Option<Turb>,
    /// 1, 2 or 3.
    pub noise_generator: u32,
    /// Wave sources for ripples and waves (global `number_of_waves`).
    pub wave_sources: Option<Arc<WaveSources>>,
}

/// Which built-in normal function POV-Ray uses for a pattern in a `normal {}` block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NormalKind {
    /// Sampled gradient of the pattern value (POV-Ray's pyramid of four samples).
    Sampled,
    Bumps,
    Dents,
    Ripples,
    Waves,
    Wrinkles,
    Quilted,
}

fn f32r(v: f64) -> f64 {
    v as f32 as f64
}

fn lower_turb(t: &desc::Turbulence) -> Turb {
    Turb {
        amount: t.amount,
        fbm: Fbm {
            octaves: t.octaves.clamp(1, 10),
            omega: f32r(t.omega),
            lambda: f32r(t.lambda),
        },
    }
}

/// Lower a scene pattern. `noise_generator` and `number_of_waves` are the global settings (the
/// pattern's own `noise_generator`, when given and not 0, wins). Object and function patterns, and
/// anything the description marks unsupported, give `Err`.
pub fn lower(
    p: &desc::Pattern,
    noise_generator: u32,
    number_of_waves: u32,
) -> Result<Pattern, Unsupported> {
    lower_with_object(p, noise_generator, number_of_waves, None)
}

/// [`lower`], with the inside test of an `object` pattern's object (lowered by the caller, which
/// knows how to lower objects).
pub fn lower_with_object(
    p: &desc::Pattern,
    noise_generator: u32,
    number_of_waves: u32,
    object: Option<Arc<object::InsideTest>>,
) -> Result<Pattern, Unsupported> {
    lower_with_parts(p, noise_generator, number_of_waves, object, None)
}

/// [`lower_with_object`], with the lowered pigment of a `pigment_pattern` as well (the caller
/// lowers pigments).
pub fn lower_with_parts(
    p: &desc::Pattern,
    noise_generator: u32,
    number_of_waves: u32,
    object: Option<Arc<object::InsideTest>>,
    pigment: Option<Arc<crate::render::texture::Pigment>>,
) -> Result<Pattern, Unsupported> {
    let unsupported = |what: &str| Unsupported {
        what: what.to_string(),
        span: crate::diagnostics::Span::detached(),
    };
    let mut normal_kind = NormalKind::Sampled;
    let mut discrete = false;
    let kind = match &p.kind {
        PatternKind::Agate { turbulence } => Kind::Agate {
            turb_scale: f32r(*turbulence),
        },
        PatternKind::Average => Kind::Average,
        PatternKind::Boxed => Kind::Boxed,
        PatternKind::Brick { size, mortar } => {
            discrete = true;
            Kind::Brick {
                size: *size,
                mortar: f32r(*mortar - 2.0 * kinds::EPSILON),
            }
        }
        PatternKind::Bozo | PatternKind::Spotted => Kind::Noise,
        PatternKind::Bumps => {
            normal_kind = NormalKind::Bumps;
            Kind::Noise
        }
        PatternKind::Cells => Kind::Cells,
        PatternKind::Checker => {
            discrete = true;
            Kind::Checker
        }
        PatternKind::Crackle(c) => Kind::Crackle(Crackle {
            form: c.form,
            metric: c.metric,
            offset: c.offset,
            solid: c.solid,
        }),
        PatternKind::Cylindrical => Kind::Cylindrical,
        PatternKind::Dents => {
            normal_kind = NormalKind::Dents;
            Kind::Dents
        }
        PatternKind::Gradient(v) => Kind::Gradient(v.normalize_or_zero()),
        PatternKind::Granite => Kind::Granite,
        PatternKind::Hexagon => {
            discrete = true;
            Kind::Hexagon
        }
        PatternKind::Leopard => Kind::Leopard,
        PatternKind::Mandel {
            iterations,
            exponent,
        } => Kind::Mandel {
            iterations: *iterations,
            exponent: *exponent,
        },
        PatternKind::Marble => Kind::Marble,
        PatternKind::Onion => Kind::Onion,
        PatternKind::Planar => Kind::Planar,
        PatternKind::Quilted { control0, control1 } => {
            discrete = true;
            normal_kind = NormalKind::Quilted;
            Kind::Quilted {
                control0: f32r(*control0),
                control1: f32r(*control1),
            }
        }
        PatternKind::Radial => Kind::Radial,
        PatternKind::Ripples => {
            normal_kind = NormalKind::Ripples;
            Kind::Ripples
        }
        PatternKind::Spherical => Kind::Spherical,
        PatternKind::Spiral1 { arms } => Kind::Spiral1 {
            arms: (*arms as i16) as f64,
        },
        PatternKind::Spiral2 { arms } => Kind::Spiral2 {
            arms: (*arms as i16) as f64,
        },
        PatternKind::Square => {
            discrete = true;
            Kind::Square
        }
        PatternKind::Triangular => {
            discrete = true;
            Kind::Triangular
        }
        PatternKind::Waves => {
            normal_kind = NormalKind::Waves;
            Kind::Waves
        }
        PatternKind::Wood => Kind::Wood,
        PatternKind::Wrinkles => {
            normal_kind = NormalKind::Wrinkles;
            Kind::Wrinkles
        }
        PatternKind::Image(im) => {
            // POV-Ray's parser gives image patterns frequency 0 (no modulo step).
            discrete = true;
            Kind::Image(im.clone())
        }
        PatternKind::Object(_) => match object {
            Some(test) => {
                discrete = true;
                Kind::Object(test)
            }
            None => return Err(unsupported("object pattern")),
        },
        PatternKind::Function(f) => {
            // A body the evaluator cannot run (e.g. an unsupported internal function) is reported
            // now rather than rendering as a silent 0.
            if let Err(e) = crate::eval::function::call(&f.body, &[0.0, 0.0, 0.0])
                && e.starts_with("unsupported")
            {
                return Err(unsupported(&format!("function pattern: {e}")));
            }
            // Noise functions inside use the scene's final noise generator (POV-Ray's render-time
            // scene data), not the one current when the function was declared.
            match crate::eval::function::rebind_noise_generator(&f.body, noise_generator) {
                Some(body) => Kind::Function(Arc::new(desc::FunctionRef { body })),
                None => Kind::Function(f.clone()),
            }
        }
        PatternKind::PigmentPattern(_) => match pigment {
            Some(pg) => Kind::PigmentPattern(pg),
            None => return Err(unsupported("pigment_pattern")),
        },
        PatternKind::Unsupported(u) => return Err(u.clone()),
    };

    // Agate always has a classic turbulence in POV-Ray (its octaves/omega/lambda drive the pattern).
    let mut classic = p.turbulence.as_ref().map(lower_turb);
    if classic.is_none() && matches!(kind, Kind::Agate { .. }) {
        classic = Some(Turb {
            amount: DVec3::ZERO,
            fbm: Fbm::default(),
        });
    }

    // The description lists warps and transforms in written order; POV-Ray prepends each one to
    // its chain, so the world point meets the last written first.
    let mut warps: Vec<WarpOp> = Vec::new();
    for w in p.warps.iter().rev() {
        let op = match w {
            desc::Warp::Transform(t) => {
                // Consecutive transforms merge into one map (POV-Ray composes them into one link).
                if let Some(last) = warps.last_mut()
                    && let WarpOp::Affine { map, .. } = last
                {
                    let merged = t.inverse * *map;
                    *last = WarpOp::affine(merged);
                    continue;
                }
                WarpOp::affine(t.inverse)
            }
            desc::Warp::Turbulence(t) => WarpOp::Turbulence(lower_turb(t)),
            desc::Warp::Repeat {
                direction,
                offset,
                flip,
            } => {
                let d = direction.to_array();
                let Some(axis) = d.iter().position(|c| *c != 0.0) else {
                    return Err(unsupported("repeat warp without a direction"));
                };
                let flip =
                    DVec3::from_array(flip.to_array().map(|f| if f != 0.0 { -1.0 } else { 1.0 }));
                WarpOp::Repeat {
                    axis,
                    width: f32r(d[axis]),
                    offset: *offset,
                    flip,
                }
            }
            desc::Warp::BlackHole {
                center,
                radius,
                strength,
                falloff,
                inverse,
                repeat,
                turbulence,
            } => {
                let mut center = *center;
                let mut repeat = *repeat;
                if let Some(rv) = repeat.as_mut() {
                    // POV-Ray's Check_BH_Parameters: with repetition, each axis keeps the hole
                    // inside its cell, lifting the centre and widening the repeat vector.
                    let u = turbulence.unwrap_or(DVec3::ZERO).to_array();
                    let (mut c, mut r) = (center.to_array(), rv.to_array());
                    for a in 0..3 {
                        if r[a] > 0.0 {
                            c[a] = c[a].max(*radius);
                            if r[a] < c[a] + radius + u[a] {
                                r[a] = c[a] + radius + u[a];
                            }
                            if r[a] < kinds::EPSILON {
                                r[a] = 0.0;
                            }
                        }
                    }
                    center = DVec3::from_array(c);
                    *rv = DVec3::from_array(r);
                }
                WarpOp::BlackHole {
                    center,
                    radius: *radius,
                    strength: *strength,
                    power: *falloff,
                    inverted: *inverse,
                    repeat,
                    uncertainty: if repeat.is_some() { *turbulence } else { None },
                }
            }
            // POV-Ray normalizes written orientations (the default +z stays exact).
            desc::Warp::Cylindrical {
                orientation,
                dist_exp,
            } => WarpOp::Cylindrical {
                orientation: orientation.normalize_or_zero(),
                dist_exp: *dist_exp,
            },
            desc::Warp::Spherical {
                orientation,
                dist_exp,
            } => WarpOp::Spherical {
                orientation: orientation.normalize_or_zero(),
                dist_exp: *dist_exp,
            },
            desc::Warp::Toroidal {
                orientation,
                dist_exp,
                major_radius,
            } => WarpOp::Toroidal {
                orientation: orientation.normalize_or_zero(),
                dist_exp: *dist_exp,
                major_radius: *major_radius,
            },
            desc::Warp::Planar {
                orientation,
                offset,
            } => WarpOp::Planar {
                orientation: orientation.normalize_or_zero(),
                offset: *offset,
            },
            desc::Warp::Unsupported(u) => return Err(u.clone()),
        };
        warps.push(op);
    }
    // The classic turbulence displaces the point last, except for marble and wood which use it
    // only inside the pattern function.
    if let Some(t) = classic
        && !matches!(kind, Kind::Marble | Kind::Wood)
        && t.amount != DVec3::ZERO
    {
        warps.push(WarpOp::Turbulence(t));
    }

    let noise_generator = match p.noise_generator {
        Some(n @ 1..=3) => n,
        _ => noise_generator.clamp(1, 3),
    };
    // POV-Ray's parser sets frequency 0 for discrete patterns; only an explicit `frequency` changes
    // it. The description cannot tell "default 1" from "written 1", so 1 means the default here.
    let frequency = if discrete && p.frequency == 1.0 {
        0.0
    } else {
        f32r(p.frequency)
    };
    let wave = match p.wave {
        Wave::Poly(e) => Wave::Poly(f32r(e)),
        w => w,
    };
    let wave_sources = matches!(kind, Kind::Ripples | Kind::Waves)
        .then(|| Arc::new(WaveSources::new(number_of_waves)));
    Ok(Pattern {
        kind,
        normal_kind,
        wave,
        frequency,
        phase: f32r(p.phase),
        warps,
        classic_turbulence: classic,
        noise_generator,
        wave_sources,
    })
}

/// A checker pattern moved only by transforms, for shading plans: its raw value is 0 or 1, so
/// what a pigment makes of the value can be fixed once per value.
#[derive(Debug, Clone, PartialEq)]
pub struct AffineChecker {
    /// The pattern's warp chain, every link an affine map.
    maps: Box<[DAffine3]>,
    /// When the chain is one map that only scales and translates (`scale`, `translate`): its
    /// finite diagonal and translation.
    axis_aligned: Option<(DVec3, DVec3)>,
}

impl AffineChecker {
    /// The compiled form of `pattern`, when it is a checker whose warps are all transforms.
    pub fn new(pattern: &Pattern) -> Option<AffineChecker> {
        if !matches!(pattern.kind, Kind::Checker) {
            return None;
        }
        let maps = (pattern.warps.iter())
            .map(|w| match w {
                WarpOp::Affine { map, .. } => Some(*map),
                _ => None,
            })
            .collect::<Option<Box<[DAffine3]>>>()?;
        let axis_aligned = match &maps[..] {
            [m] => {
                let d = DVec3::new(m.matrix3.x_axis.x, m.matrix3.y_axis.y, m.matrix3.z_axis.z);
                let off_diagonal = [
                    m.matrix3.x_axis.y,
                    m.matrix3.x_axis.z,
                    m.matrix3.y_axis.x,
                    m.matrix3.y_axis.z,
                    m.matrix3.z_axis.x,
                    m.matrix3.z_axis.y,
                ];
                (off_diagonal.iter().all(|&v| v == 0.0)
                    && d.is_finite()
                    && m.translation.is_finite())
                .then_some((d, m.translation))
            }
            _ => None,
        };
        Some(AffineChecker { maps, axis_aligned })
    }

    /// The pattern's raw value at `p` (0 or 1) as an index: [`Pattern::raw_value`] at
    /// [`Pattern::warp_point`], in the same operations.
    #[inline]
    pub fn raw_index(&self, p: DVec3) -> usize {
        // One scale-and-translate map at a finite point: `transform_point3` adds the zero
        // off-diagonal products too, which can change only the sign of a zero coordinate, and
        // `checker_odd` adds `EPSILON` to each coordinate first: the same cell (a test compares).
        if let Some((scale, offset)) = self.axis_aligned
            && p.is_finite()
        {
            return usize::from(kinds::checker_odd(warp::clamp_point(p * scale + offset)));
        }
        let mut tp = p;
        for m in &self.maps {
            tp = m.transform_point3(tp);
        }
        usize::from(kinds::checker_odd(warp::clamp_point(tp)))
    }
}

impl Pattern {
    /// A pattern with POV-Ray's default modifiers (ramp wave, frequency 1 or 0 for discrete kinds,
    /// no warps, noise generator 2). Marble, wood and the spirals get their triangle wave.
    pub fn new(kind: Kind) -> Pattern {
        let frequency = if is_discrete_kind(&kind) { 0.0 } else { 1.0 };
        let wave = if matches!(
            kind,
            Kind::Marble | Kind::Wood | Kind::Spiral1 { .. } | Kind::Spiral2 { .. }
        ) {
            Wave::Triangle
        } else {
            Wave::Ramp
        };
        let classic_turbulence = matches!(kind, Kind::Agate { .. }).then(|| Turb {
            amount: DVec3::ZERO,
            fbm: Fbm::default(),
        });
        let wave_sources =
            matches!(kind, Kind::Ripples | Kind::Waves).then(|| Arc::new(WaveSources::new(10)));
        Pattern {
            kind,
            normal_kind: NormalKind::Sampled,
            wave,
            frequency,
            phase: 0.0,
            warps: Vec::new(),
            classic_turbulence,
            noise_generator: 2,
            wave_sources,
        }
    }

    /// Whether the pattern gives blend-list indices (0, 1, 2, …) rather than a continuous value.
    pub fn is_discrete(&self) -> bool {
        is_discrete_kind(&self.kind)
    }

    /// The point in pattern space for a point `p` (world or uv space): all warps and transforms.
    pub fn warp_point(&self, p: DVec3) -> DVec3 {
        warp::apply_chain(&self.warps, p)
    }

    /// The pattern value at `p` (POV-Ray's `Warp_EPoint` followed by `Evaluate_TPat`).
    pub fn value(&self, p: DVec3) -> f64 {
        self.value_at_warped(self.warp_point(p))
    }

    /// The pattern value at a point already in pattern space (after [`Pattern::warp_point`]).
    pub fn value_at_warped(&self, tp: DVec3) -> f64 {
        let v = self.raw_value(tp);
        self.modify(v)
    }

    /// Frequency, phase and wave form applied to a raw value.
    pub fn modify(&self, raw: f64) -> f64 {
        let mut v = raw;
        if self.frequency != 0.0 {
            v = (v * self.frequency + self.phase) % 1.00001;
        }
        if v < 0.0 {
            v -= v.floor();
        }
        match self.wave {
            Wave::Ramp => v,
            Wave::Sine => (1.0 + noise::cycloidal(v)) * 0.5,
            Wave::Triangle => noise::triangle_wave(v),
            Wave::Scallop => noise::cycloidal(v * 0.5).abs(),
            Wave::Cubic => v * v * ((-2.0 * v) + 3.0),
            Wave::Poly(e) => v.powf(e),
        }
    }

    /// The raw pattern function at a pattern-space point (no frequency, phase or wave).
    pub fn raw_value(&self, p: DVec3) -> f64 {
        let ng = self.noise_generator;
        let turb_x = |p: DVec3| match &self.classic_turbulence {
            Some(t) => t.amount.x * noise::turbulence(p, &t.fbm, ng),
            None => 0.0,
        };
        match &self.kind {
            Kind::Agate { turb_scale } => {
                let fbm = self.classic_turbulence.map(|t| t.fbm).unwrap_or_default();
                kinds::agate(p, *turb_scale, &fbm, ng)
            }
            Kind::Average => 0.0,
            Kind::Boxed => kinds::boxed(p),
            Kind::Brick { size, mortar } => kinds::brick(p, *size, *mortar),
            Kind::Noise => noise::noise(p, ng),
            Kind::Cells => kinds::cells(p),
            Kind::Checker => kinds::checker(p),
            Kind::Crackle(c) => kinds::crackle(p, c, ng),
            Kind::Cylindrical => kinds::cylindrical(p),
            Kind::Dents => kinds::dents(p, ng),
            Kind::Gradient(d) => kinds::gradient(p, *d),
            Kind::Granite => kinds::granite(p, ng),
            Kind::Hexagon => kinds::hexagon(p),
            Kind::Leopard => kinds::leopard(p),
            Kind::Mandel {
                iterations,
                exponent,
            } => kinds::mandel(p, *iterations, *exponent),
            Kind::Marble => p.x + turb_x(p),
            Kind::Onion => kinds::onion(p),
            Kind::Planar => kinds::planar(p),
            Kind::Quilted { control0, control1 } => kinds::quilted(p, *control0, *control1),
            Kind::Radial => kinds::radial(p),
            Kind::Ripples => match &self.wave_sources {
                Some(w) => kinds::ripples(p, w, self.frequency, self.phase),
                None => 0.0,
            },
            Kind::Spherical => kinds::spherical(p),
            Kind::Spiral1 { arms } => kinds::spiral1(p, *arms, turb_x(p)),
            Kind::Spiral2 { arms } => kinds::spiral2(p, *arms, turb_x(p)),
            Kind::Square => kinds::square(p),
            Kind::Triangular => kinds::triangular(p),
            Kind::Cubic => kinds::cubic(p),
            Kind::Waves => match &self.wave_sources {
                Some(w) => kinds::waves(p, w, self.frequency, self.phase),
                None => 0.0,
            },
            Kind::Wood => kinds::wood(
                p,
                self.classic_turbulence.as_ref().map(|t| (t.amount, &t.fbm)),
            ),
            Kind::Wrinkles => kinds::wrinkles(p, ng),
            Kind::Image(im) => crate::render::image_map::image_value(im, p),
            Kind::Object(test) => {
                if test.inside(p) {
                    1.0
                } else {
                    0.0
                }
            }
            Kind::PigmentPattern(pg) => pg.eval(p).gray(),
            Kind::Function(f) => {
                let v = crate::eval::function::call(&f.body, &[p.x, p.y, p.z]).unwrap_or(0.0);
                // POV-Ray's function_pattern; NaN (0/0 in the user's function) becomes 0.
                if v.is_nan() {
                    0.0
                } else if v > 1.0 {
                    v % 1.0
                } else {
                    v
                }
            }
        }
    }
}

fn is_discrete_kind(kind: &Kind) -> bool {
    matches!(
        kind,
        Kind::Checker
            | Kind::Brick { .. }
            | Kind::Hexagon
            | Kind::Square
            | Kind::Triangular
            | Kind::Cubic
            | Kind::Quilted { .. }
            | Kind::Object(_)
    )
}

/// The colour map POV-Ray uses when a pigment gives none (`Post_Pigment` and the blend-list
/// defaults in `pigment.cpp`). Blend-list patterns get their default colours at 0, 1, 2, …
pub fn default_color_map(kind: &PatternKind) -> ColorMap {
    let c = Color::rgb;
    let entries: Vec<(f64, Color)> = match kind {
        PatternKind::Bozo => vec![
            (0.4, c(1.0, 1.0, 1.0)),
            (0.4, c(0.0, 1.0, 0.0)),
            (0.6, c(0.0, 1.0, 0.0)),
            (0.6, c(0.0, 0.0, 1.0)),
            (0.8, c(0.0, 0.0, 1.0)),
            (0.8, c(1.0, 0.0, 0.0)),
        ],
        PatternKind::Wood => vec![(0.6, c(0.666, 0.312, 0.2)), (0.6, c(0.4, 0.1333, 0.066))],
        PatternKind::Mandel { .. } => vec![
            (0.001, c(0.0, 0.0, 0.0)),
            (0.001, c(0.0, 1.0, 1.0)),
            (0.012, c(1.0, 1.0, 0.0)),
            (0.015, c(1.0, 0.0, 1.0)),
            (0.1, c(0.0, 1.0, 1.0)),
        ],
        PatternKind::Agate { .. } => vec![
            (0.0, c(1.0, 1.0, 1.0)),
            (0.5, c(0.95, 0.75, 0.5)),
            (0.5, c(0.9, 0.7, 0.5)),
            (0.6, c(0.9, 0.7, 0.4)),
            (0.6, c(1.0, 0.7, 0.4)),
            (1.0, c(0.6, 0.3, 0.0)),
        ],
        PatternKind::Radial => {
            vec![
                (0.0, c(0.0, 1.0, 1.0)),
                (0.333, c(1.0, 1.0, 0.0)),
                (0.666, c(1.0, 0.0, 1.0)),
                (1.0, c(0.0, 1.0, 1.0)),
            ]
        }
        PatternKind::Marble => vec![
            (0.0, c(0.9, 0.8, 0.8)),
            (0.9, c(0.9, 0.08, 0.08)),
            (0.9, c(0.0, 0.0, 0.0)),
        ],
        PatternKind::Brick { .. } => vec![(0.0, c(0.5, 0.5, 0.5)), (1.0, c(0.6, 0.15, 0.15))],
        PatternKind::Checker | PatternKind::Object(_) => {
            vec![(0.0, c(0.0, 0.0, 1.0)), (1.0, c(0.0, 1.0, 0.0))]
        }
        PatternKind::Hexagon => vec![
            (0.0, c(0.0, 0.0, 1.0)),
            (1.0, c(0.0, 1.0, 0.0)),
            (2.0, c(1.0, 0.0, 0.0)),
        ],
        // Square and triangular borrow the cubic pattern's six colours (as POV-Ray does).
        PatternKind::Square | PatternKind::Triangular => {
            let six = [
                c(1.0, 0.0, 0.0),
                c(0.0, 1.0, 0.0),
                c(0.0, 0.0, 1.0),
                c(1.0, 1.0, 0.0),
                c(0.0, 1.0, 1.0),
                c(1.0, 0.0, 1.0),
            ];
            let n = if matches!(kind, PatternKind::Square) {
                4
            } else {
                6
            };
            six.iter()
                .take(n)
                .enumerate()
                .map(|(i, col)| (i as f64, *col))
                .collect()
        }
        _ => vec![(0.0, c(0.0, 0.0, 0.0)), (1.0, c(1.0, 1.0, 1.0))],
    };
    ColorMap { entries }
}

/// POV-Ray's colour-map lookup (`Search_Blend_Map` + interpolation in `Compute_Pigment`):
/// below the first entry → first colour; at or above the last → last colour; otherwise the first
/// entry whose value is ≥ v: an equal value gives that entry exactly, else the five components are
/// interpolated linearly from the previous entry. Entry values are compared in single precision, as
/// POV-Ray stores them. An empty map gives black.
pub fn color_map_lookup(map: &ColorMap, v: f64) -> Color {
    let e = &map.entries;
    let Some(last) = e.last() else {
        return Color::BLACK;
    };
    if v >= f32r(last.0) {
        return last.1;
    }
    let mut prev = 0;
    let mut cur = 0;
    while v > f32r(e[cur].0) {
        prev = cur;
        cur += 1;
    }
    let cv = f32r(e[cur].0);
    if v == cv || prev == cur {
        return e[cur].1;
    }
    let pv = f32r(e[prev].0);
    let fraction = (v - pv) / (cv - pv);
    e[prev].1 + (e[cur].1 - e[prev].1) * fraction
}

/// Index and weight form of a map lookup, for pigment/normal/texture maps whose entries are not
/// colours: `(prev, cur, fraction)`, blend `prev·(1−fraction) + cur·fraction`; `prev == cur` means
/// use that entry alone. `values` are the entry values in map order (non-empty).
pub fn map_search(values: &[f64], v: f64) -> (usize, usize, f64) {
    let Some(&last) = values.last() else {
        return (0, 0, 0.0);
    };
    let n = values.len() - 1;
    if v >= f32r(last) {
        return (n, n, 0.0);
    }
    let mut prev = 0;
    let mut cur = 0;
    while v > f32r(values[cur]) {
        prev = cur;
        cur += 1;
    }
    let cv = f32r(values[cur]);
    if v == cv || prev == cur {
        return (cur, cur, 0.0);
    }
    let pv = f32r(values[prev]);
    (prev, cur, (v - pv) / (cv - pv))
}

#[cfg(test)]
mod tests {
    use glam::{DAffine3, DVec3};
    use proptest::prelude::*;

    use super::{AffineChecker, Kind, Pattern, warp::WarpOp};

    fn checker(maps: &[DAffine3]) -> Pattern {
        let mut p = Pattern::new(Kind::Checker);
        p.warps = maps.iter().map(|&m| WarpOp::affine(m)).collect();
        p
    }

    /// A coordinate: anywhere, near a cell boundary of the scaled checker, or a signed zero.
    fn coordinate() -> impl Strategy<Value = f64> {
        prop_oneof![
            -1e3..1e3f64,
            (-40i32..40, -1e-9..1e-9f64).prop_map(|(k, e)| f64::from(k) * 0.8 + e),
            Just(0.0),
            Just(-0.0),
            any::<f64>(),
        ]
    }

    proptest! {
        /// The scale-and-translate shortcut picks the cell the whole warp chain picks.
        #[test]
        fn axis_aligned_checker_is_the_chain(
            x in coordinate(), y in coordinate(), z in coordinate(),
            s in (0.01..10.0f64, 0.01..10.0f64, 0.01..10.0f64),
            t in prop_oneof![Just(DVec3::ZERO), (-5.0..5.0f64).prop_map(DVec3::splat)],
        ) {
            let map = DAffine3::from_scale_rotation_translation(
                DVec3::new(s.0, -s.1, s.2),
                glam::DQuat::IDENTITY,
                t,
            );
            let pattern = checker(&[map]);
            let fast = AffineChecker::new(&pattern).unwrap();
            prop_assert!(fast.axis_aligned.is_some());
            let p = DVec3::new(x, y, z);
            let chain = pattern.raw_value(pattern.warp_point(p));
            prop_assert_eq!(fast.raw_index(p) as f64, chain, "at {:?}", p);
        }
    }

    #[test]
    fn rotated_and_chained_checkers_take_the_chain() {
        let rotated = DAffine3::from_rotation_y(0.3);
        let scaled = DAffine3::from_scale(DVec3::splat(0.8));
        assert!(
            AffineChecker::new(&checker(&[rotated]))
                .unwrap()
                .axis_aligned
                .is_none()
        );
        let two = AffineChecker::new(&checker(&[scaled, scaled])).unwrap();
        assert!(two.axis_aligned.is_none());
        assert!(
            AffineChecker::new(&checker(&[scaled]))
                .unwrap()
                .axis_aligned
                .is_some()
        );
    }
}
