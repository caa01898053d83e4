//! Render tests on scenes built as desc by hand: exact values from the semantics reference and
//! from POV-Ray 3.7 renders of the equivalent `.pov` scenes.

use std::sync::Arc;

use glam::DVec3;

use crate::color::Color;
use crate::desc::{self, SceneDesc, Transform};
use crate::diagnostics::Span;
use crate::lower::{LowerOptions, lower};
use crate::render::csg::RayKind;
use crate::render::ray::Ray;
use crate::render::{RenderOptions, Scene, render};

pub(crate) fn finish(f: impl FnOnce(&mut desc::Finish)) -> Arc<desc::Finish> {
    let mut fin = desc::Finish::default();
    f(&mut fin);
    Arc::new(fin)
}

pub(crate) fn texture(c: Color, fin: Arc<desc::Finish>) -> desc::Texture {
    desc::Texture {
        layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
            pigment: desc::Pigment::solid(c),
            normal: None,
            finish: fin,
        })],
        span: Span::detached(),
    }
}

pub(crate) fn object(shape: desc::Shape, tex: Option<desc::Texture>) -> desc::Object {
    desc::Object {
        shape,
        transform: Transform::IDENTITY,
        texture: tex,
        interior_texture: None,
        interior: None,
        flags: desc::ObjectFlags::default(),
        clipped_by: Vec::new(),
        bounded_by: Vec::new(),
        uv_mapping: false,
        span: Span::detached(),
    }
}

pub(crate) fn light(location: DVec3, color: DVec3) -> desc::Light {
    desc::Light {
        kind: desc::LightKind::Point,
        location,
        color,
        point_at: DVec3::Z,
        radius: 30.0,
        falloff: 45.0,
        tightness: 0.0,
        parallel: false,
        fade_distance: 0.0,
        fade_power: 0.0,
        shadowless: false,
        area: None,
        looks_like: None,
        projected_through: None,
        media_interaction: true,
        media_attenuation: false,
        span: Span::detached(),
    }
}

/// A 3.7 scene with `assumed_gamma 1`.
pub(crate) fn scene37() -> SceneDesc {
    let mut d = SceneDesc {
        language_version: 3.7,
        version_given: true,
        ..SceneDesc::default()
    };
    d.global.assumed_gamma = Some(1.0);
    d
}

/// SplitMix64: a small deterministic generator for the property tests' rays and shapes (one copy
/// for the sphere, sphere-block and flat-list tests).
pub(crate) struct Gen(pub(crate) u64);

impl Gen {
    pub(crate) fn u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub(crate) fn uniform(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub(crate) fn below(&mut self, n: u64) -> u64 {
        self.u64() % n
    }

    /// `10^e` for `e` uniform in `[lo, hi]`.
    pub(crate) fn scale(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(lo + (hi - lo) * self.uniform())
    }

    /// A uniform unit vector.
    pub(crate) fn unit(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.uniform(), self.uniform(), self.uniform()) * 2.0 - 1.0;
            let l2 = v.length_squared();
            if l2 > 1e-6 && l2 <= 1.0 {
                return v / l2.sqrt();
            }
        }
    }

    /// `x`, now and then replaced by a special value.
    pub(crate) fn special(&mut self, x: f64) -> f64 {
        match self.below(200) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 0.0,
            4 => -0.0,
            5 => f64::MIN_POSITIVE,
            _ => x,
        }
    }

    /// A uniform point in the cube of half-side `half` around the origin.
    pub(crate) fn point(&mut self, half: f64) -> DVec3 {
        DVec3::new(self.uniform(), self.uniform(), self.uniform()) * (2.0 * half) - half
    }
}

/// Front end and lowering of scene text with `options` (test scenes must evaluate and lower).
pub(crate) fn from_text(src: &str, options: &LowerOptions) -> Scene {
    let mut sources = crate::diagnostics::SourceMap::new();
    let main = sources.add("test.pov", src);
    let eval_options = crate::eval::EvalOptions {
        debug_to_stderr: false,
        ..crate::eval::EvalOptions::default()
    };
    let desc = crate::eval::evaluate(&mut sources, main, &eval_options)
        .scene
        .expect("scene evaluates");
    lower(&desc, options).0.expect("scene lowers")
}

pub(crate) fn lowered(d: &SceneDesc) -> Scene {
    let (s, diags) = lower(d, &LowerOptions::default());
    assert!(diags.iter().all(|d| !d.is_error()), "{diags:?}");
    s.expect("scene")
}

fn ortho_down(d: &mut SceneDesc, height: f64, size: f64) {
    d.camera = desc::Camera {
        kind: desc::CameraKind::Orthographic,
        location: DVec3::new(0.0, height, 0.0),
        direction: -DVec3::Y,
        right: DVec3::X * size,
        up: DVec3::Z * size,
        ..desc::Camera::default()
    };
}

fn pixel(s: &Scene, w: u32, h: u32, x: u32, y: u32) -> [f32; 4] {
    let mut o = RenderOptions::new(w, h);
    o.region = Some((x, y, x + 1, y + 1));
    o.threads = Some(1);
    render(s, &o).pixels[0]
}

fn close3(p: [f32; 4], e: [f64; 3], tol: f64) -> bool {
    (0..3).all(|i| (p[i] as f64 - e[i]).abs() <= tol)
}

#[test]
fn plane_normal_is_normalized_first() {
    // §5.1 ✔: plane{<0,2,0>,1} is y = 1.
    let mut d = scene37();
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::new(0.0, 2.0, 0.0).normalize(),
            distance: 1.0,
        },
        None,
    ));
    let s = lowered(&d);
    let h = s
        .geometry
        .closest(
            &Ray::new(DVec3::new(0.0, 5.0, 0.0), -DVec3::Y),
            1e-4,
            1e9,
            RayKind::Primary,
        )
        .unwrap();
    assert!((h.shape.t - 4.0).abs() < 1e-12);
}

/// A white plane at y = 0 (ambient 0, diffuse 1) lit straight from above by a parallel light,
/// seen by an orthographic camera from above; `extra` objects are added with `no_image`.
fn shadow_scene(extra: Vec<desc::Object>) -> SceneDesc {
    let mut d = scene37();
    let fin = finish(|f| {
        f.ambient = DVec3::ZERO;
        f.diffuse = 1.0;
    });
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: 0.0,
        },
        Some(texture(Color::WHITE, fin)),
    ));
    for mut o in extra {
        o.flags.no_image = true;
        d.objects.push(o);
    }
    let mut l = light(DVec3::new(0.0, 20.0, 0.0), DVec3::ONE);
    l.parallel = true;
    l.point_at = DVec3::ZERO;
    d.lights.push(l);
    ortho_down(&mut d, 10.0, 4.0);
    d
}

fn slab(y0: f64, y1: f64, c: Color) -> desc::Object {
    object(
        desc::Shape::Box {
            min: DVec3::new(-5.0, y0, -5.0),
            max: DVec3::new(5.0, y1, 5.0),
        },
        Some(texture(c, finish(|_| {}))),
    )
}

#[test]
fn filtered_shadows() {
    // §3.9 ✔: slab rgbf <1,.5,0,.6> → light ⊙ (0.36, 0.09, 0) (two surfaces); rgbt → 0.36 grey;
    // two layers... ; with ior 1.5 unchanged.
    let s = lowered(&shadow_scene(vec![slab(
        1.0,
        2.0,
        Color::rgbft(1.0, 0.5, 0.0, 0.6, 0.0),
    )]));
    assert!(
        close3(pixel(&s, 8, 8, 4, 4), [0.36, 0.09, 0.0], 1e-6),
        "{:?}",
        pixel(&s, 8, 8, 4, 4)
    );
    let s = lowered(&shadow_scene(vec![slab(
        1.0,
        2.0,
        Color::rgbft(1.0, 0.5, 0.0, 0.0, 0.6),
    )]));
    assert!(close3(pixel(&s, 8, 8, 4, 4), [0.36, 0.36, 0.36], 1e-6));
    let mut glass = slab(1.0, 2.0, Color::rgbft(1.0, 0.5, 0.0, 0.6, 0.0));
    glass.interior = Some(desc::Interior {
        ior: 1.5,
        ..desc::Interior::default()
    });
    let s = lowered(&shadow_scene(vec![glass]));
    assert!(close3(pixel(&s, 8, 8, 4, 4), [0.36, 0.09, 0.0], 1e-6));
    // Opaque: black.
    let s = lowered(&shadow_scene(vec![slab(
        1.0,
        2.0,
        Color::rgb(1.0, 1.0, 1.0),
    )]));
    assert!(close3(pixel(&s, 8, 8, 4, 4), [0.0, 0.0, 0.0], 0.0));
    // Fade: fade_distance .5, fade_power 2, fade_color <1,0,0> on a 1-unit slab → (1, 0.2, 0.2).
    let mut faded = slab(1.0, 2.0, Color::rgbft(1.0, 1.0, 1.0, 0.0, 1.0));
    faded.interior = Some(desc::Interior {
        fade_distance: 0.5,
        fade_power: 2.0,
        fade_color: DVec3::X,
        ..desc::Interior::default()
    });
    let s = lowered(&shadow_scene(vec![faded]));
    assert!(
        close3(pixel(&s, 8, 8, 4, 4), [1.0, 0.2, 0.2], 1e-6),
        "{:?}",
        pixel(&s, 8, 8, 4, 4)
    );
}

/// N slabs of `rgbf 1` with `ior` in front of a white background, seen head-on.
fn slabs_scene(n: usize, ior: f64) -> SceneDesc {
    let mut d = scene37();
    d.background = Some(Color::WHITE);
    for k in 0..n {
        let z = k as f64 * 2.0;
        let mut o = object(
            desc::Shape::Box {
                min: DVec3::new(-5.0, -5.0, z),
                max: DVec3::new(5.0, 5.0, z + 1.0),
            },
            Some(texture(
                Color::rgbft(1.0, 1.0, 1.0, 1.0, 0.0),
                finish(|f| {
                    f.ambient = DVec3::ZERO;
                    f.diffuse = 0.0;
                }),
            )),
        );
        o.interior = Some(desc::Interior {
            ior,
            ..desc::Interior::default()
        });
        d.objects.push(o);
    }
    d.camera = desc::Camera {
        kind: desc::CameraKind::Orthographic,
        location: DVec3::new(0.0, 0.0, -10.0),
        direction: DVec3::Z,
        right: DVec3::X,
        up: DVec3::Y,
        ..desc::Camera::default()
    };
    d
}

#[test]
fn trace_level_counting() {
    // §3.7 ✔: max_trace_level 5: 1–2 slabs show white, 3 slabs black; with ior 1 even 10 slabs white.
    for (n, ior, expect) in [(1, 1.5, 1.0), (2, 1.5, 1.0), (3, 1.5, 0.0), (10, 1.0, 1.0)] {
        let s = lowered(&slabs_scene(n, ior));
        let p = pixel(&s, 4, 4, 2, 2);
        assert!(close3(p, [expect; 3], 1e-9), "{n} slabs ior {ior}: {p:?}");
    }
}

#[test]
fn total_internal_reflection_and_interior_fade() {
    // §3.7 ✔: a 2-unit slab with fade_distance 1, fade_power 2, fade_color <0,.5,1> in front of
    // white → (0.2, 0.6, 1.0).
    let mut d = slabs_scene(0, 1.0);
    let mut o = object(
        desc::Shape::Box {
            min: DVec3::new(-5.0, -5.0, 0.0),
            max: DVec3::new(5.0, 5.0, 2.0),
        },
        Some(texture(
            Color::rgbft(1.0, 1.0, 1.0, 1.0, 0.0),
            finish(|f| {
                f.ambient = DVec3::ZERO;
                f.diffuse = 0.0;
            }),
        )),
    );
    o.interior = Some(desc::Interior {
        fade_distance: 1.0,
        fade_power: 2.0,
        fade_color: DVec3::new(0.0, 0.5, 1.0),
        ..desc::Interior::default()
    });
    d.objects.push(o);
    let s = lowered(&d);
    assert!(
        close3(pixel(&s, 4, 4, 2, 2), [0.2, 0.6, 1.0], 1e-6),
        "{:?}",
        pixel(&s, 4, 4, 2, 2)
    );
}

#[test]
fn csg_hits_and_inside() {
    // §5.2 ✔: two unit spheres at 0 and x; ray from +x toward −x: union hits at x = 2,
    // intersection at x = 1, difference (first minus second) at x = 0 (the inner surface).
    let sph = |c: DVec3| {
        object(
            desc::Shape::Sphere {
                center: c,
                radius: 1.0,
            },
            None,
        )
    };
    for (op, hit_x) in [
        (desc::CsgOp::Union, 2.0),
        (desc::CsgOp::Intersection, 1.0),
        (desc::CsgOp::Difference, 0.0),
    ] {
        let mut d = scene37();
        d.objects.push(object(
            desc::Shape::Csg {
                op,
                children: vec![sph(DVec3::ZERO), sph(DVec3::X)],
            },
            None,
        ));
        let s = lowered(&d);
        let h = s.geometry.closest(
            &Ray::new(DVec3::new(5.0, 0.0, 0.0), -DVec3::X),
            1e-4,
            1e9,
            RayKind::Primary,
        );
        let x = 5.0 - h.expect("hit").shape.t;
        assert!((x - hit_x).abs() < 1e-9, "{op:?}: {x}");
        if op == desc::CsgOp::Difference {
            // inside(difference, <-.5,0,0>) = 1, <.5,0,0> = 0.
            let top = s.geometry.containers[0].0;
            assert!(s.geometry.inside(top, DVec3::new(-0.5, 0.0, 0.0)));
            assert!(!s.geometry.inside(top, DVec3::new(0.5, 0.0, 0.0)));
        }
    }
    // Inverse sphere: inside(0) = 0, inside(5) = 1.
    let mut d = scene37();
    let mut o = sph(DVec3::ZERO);
    o.flags.inverse = true;
    d.objects.push(o);
    let s = lowered(&d);
    let top = s.geometry.containers[0].0;
    assert!(!s.geometry.inside(top, DVec3::ZERO) && s.geometry.inside(top, DVec3::splat(5.0)));
    // Clipped by plane{x,0}: only x < 0 remains, so a ray from +x hits the far side at x = −1.
    let mut d = scene37();
    let mut o = sph(DVec3::ZERO);
    o.clipped_by.push(object(
        desc::Shape::Plane {
            normal: DVec3::X,
            distance: 0.0,
        },
        None,
    ));
    d.objects.push(o);
    let s = lowered(&d);
    let h = s
        .geometry
        .closest(
            &Ray::new(DVec3::new(5.0, 0.0, 0.0), -DVec3::X),
            1e-4,
            1e9,
            RayKind::Primary,
        )
        .unwrap();
    assert!((5.0 - h.shape.t + 1.0).abs() < 1e-9);
}

/// The first end-to-end scene: checkered plane, reflective sphere, point light with shadows.
pub(crate) fn demo_scene() -> SceneDesc {
    let mut d = scene37();
    let checker = desc::Pigment {
        kind: desc::PigmentKind::ColorMapped {
            pattern: desc::Pattern::new(desc::PatternKind::Checker),
            map: desc::ColorMap {
                entries: vec![
                    (0.0, Color::rgb(1.0, 1.0, 1.0)),
                    (1.0, Color::rgb(0.2, 0.2, 0.2)),
                ],
            },
        },
        transform: desc::Placement::IDENTITY,
        span: Span::detached(),
    };
    let plane_tex = desc::Texture {
        layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
            pigment: checker,
            normal: None,
            finish: finish(|_| {}),
        })],
        span: Span::detached(),
    };
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: -1.0,
        },
        Some(plane_tex),
    ));
    let mirror = finish(|f| {
        f.reflection.min = DVec3::splat(0.5);
        f.reflection.max = DVec3::splat(0.5);
        f.phong = 1.0;
    });
    d.objects.push(object(
        desc::Shape::Sphere {
            center: DVec3::new(0.0, 0.0, 3.0),
            radius: 1.0,
        },
        Some(texture(Color::rgb(1.0, 0.3, 0.2), mirror)),
    ));
    d.lights
        .push(light(DVec3::new(-5.0, 8.0, -4.0), DVec3::ONE));
    d.background = Some(Color::rgb(0.2, 0.3, 0.6));
    d.camera.location = DVec3::new(0.0, 1.0, -3.0);
    d.camera.right = DVec3::X;
    d
}

#[test]
fn deterministic_for_any_thread_count() {
    let s = lowered(&demo_scene());
    let run = |threads| {
        let mut o = RenderOptions::new(48, 40);
        o.threads = Some(threads);
        render(&s, &o)
    };
    let one = run(1);
    for n in [2, 4] {
        assert!(one.pixels == run(n).pixels, "{n} threads differ");
    }
    // A region is exactly the same pixels as that part of the full frame.
    let mut o = RenderOptions::new(48, 40);
    o.region = Some((5, 7, 40, 33));
    let part = render(&s, &o);
    for y in 0..part.height {
        for x in 0..part.width {
            assert_eq!(part.get(x, y), one.get(x + 5, y + 7));
        }
    }
}

#[test]
fn render_benchmark() {
    // Not a timing assertion: prints rays per second for a scene of 400 spheres (reflective and
    // transparent), a checkered plane and two lights, at 320×240.
    let mut d = demo_scene();
    for i in 0..20 {
        for k in 0..20 {
            let c = DVec3::new(i as f64 - 9.5, -0.7, k as f64 + 2.0) * DVec3::new(0.6, 1.0, 0.6);
            let col = if (i + k) % 3 == 0 {
                Color::rgbft(0.8, 0.9, 1.0, 0.6, 0.0)
            } else {
                Color::rgb(0.9, 0.5, 0.3)
            };
            let mut o = object(
                desc::Shape::Sphere {
                    center: c,
                    radius: 0.25,
                },
                Some(texture(
                    col,
                    finish(|f| {
                        f.reflection.min = DVec3::splat(0.2);
                        f.reflection.max = DVec3::splat(0.2);
                        f.phong = 0.5;
                    }),
                )),
            );
            o.interior = Some(desc::Interior {
                ior: 1.3,
                ..desc::Interior::default()
            });
            d.objects.push(o);
        }
    }
    d.lights
        .push(light(DVec3::new(6.0, 5.0, -2.0), DVec3::splat(0.5)));
    let s = lowered(&d);
    let (w, h) = (320, 240);
    let start = std::time::Instant::now();
    let img = render(&s, &RenderOptions::new(w, h));
    let secs = start.elapsed().as_secs_f64();
    assert!(img.pixels.iter().all(|p| p.iter().all(|c| c.is_finite())));
    println!(
        "render benchmark: {w}x{h}, {} primitives, {:.3} s = {:.0} pixels/s on {} threads",
        s.geometry.prims.len(),
        secs,
        (w * h) as f64 / secs,
        rayon::current_num_threads()
    );
}

/// Renders `pov` with the installed POV-Ray as linear 16-bit PNG; `None` (with a message) when
/// POV-Ray is not installed.
pub(crate) fn povray_linear(name: &str, pov: &str, w: u32, h: u32) -> Option<Vec<[f64; 3]>> {
    if !std::path::Path::new("/usr/bin/povray").exists() {
        eprintln!("SKIPPED: /usr/bin/povray not installed, cannot cross-check {name}");
        return None;
    }
    let dir = std::env::temp_dir().join(format!("whitted-tracer-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).ok()?;
    let src = dir.join("scene.pov");
    let out = dir.join("out.png");
    std::fs::write(&src, pov).ok()?;
    let status = std::process::Command::new("/usr/bin/povray")
        .arg(format!("+I{}", src.display()))
        .arg(format!("+O{}", out.display()))
        .args([
            format!("+W{w}"),
            format!("+H{h}"),
            "-D".into(),
            "-GA".into(),
            "+FN16".into(),
            "File_Gamma=1.0".into(),
        ])
        .current_dir(&dir)
        .output()
        .ok()?;
    assert!(
        status.status.success(),
        "povray failed: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let img = image::open(&out).expect("povray output").to_rgb16();
    let _ = std::fs::remove_dir_all(&dir);
    Some(
        img.pixels()
            .map(|p| [0, 1, 2].map(|i| p.0[i] as f64 / 65535.0))
            .collect(),
    )
}

/// Compares our render with POV-Ray's: returns (fraction of pixels off by more than `tol`, max diff).
pub(crate) fn compare_with_povray(
    s: &Scene,
    reference: &[[f64; 3]],
    w: u32,
    h: u32,
    tol: f64,
) -> (f64, f64) {
    let img = render(s, &RenderOptions::new(w, h));
    let mut bad = 0usize;
    let mut worst = 0.0f64;
    for (p, r) in img.pixels.iter().zip(reference) {
        let d = (0..3)
            .map(|i| ((p[i] as f64).clamp(0.0, 1.0) - r[i]).abs())
            .fold(0.0, f64::max);
        worst = worst.max(d);
        if d > tol {
            bad += 1;
        }
    }
    eprintln!(
        "cross-check: {bad} of {} pixels off by more than {tol:.4}, max difference {worst:.4}",
        img.pixels.len()
    );
    (bad as f64 / img.pixels.len() as f64, worst)
}

const DEMO_POV: &str = "#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,1,-3> direction z right x up y }
background { rgb <0.2,0.3,0.6> }
light_source { <-5,8,-4> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb 0.2 } }
sphere { <0,0,3>, 1 pigment { rgb <1,0.3,0.2> } finish { reflection 0.5 phong 1 } }
";

#[test]
fn demo_matches_povray() {
    let (w, h) = (64, 48);
    let Some(reference) = povray_linear("demo", DEMO_POV, w, h) else {
        return;
    };
    let (bad, worst) = compare_with_povray(&lowered(&demo_scene()), &reference, w, h, 2.0 / 255.0);
    // Edge pixels of the checker and the silhouette may fall either side; everything else matches.
    assert!(
        bad < 0.01,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

fn with_transform(mut o: desc::Object, t: Transform) -> desc::Object {
    o.transform = t;
    o
}

fn lit(c: Color) -> Option<desc::Texture> {
    Some(texture(c, finish(|f| f.phong = 0.5)))
}

const SHAPES_POV: &str = "#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,3,-8> look_at <0,0.5,0> right x*4/3 }
background { rgb <0.1,0.1,0.2> }
light_source { <-6,10,-8> rgb 1 }
light_source { <6,4,-3> rgb <0.3,0.3,0.4> }
plane { y, -1 pigment { checker rgb 0.9, rgb 0.4 } }
box { <-0.7,-0.7,-0.7>, <0.7,0.7,0.7> rotate <20,35,0> translate <-2.6,0,0> pigment { rgb <1,0.2,0.2> } finish { phong 0.5 } }
cylinder { <-0.9,-1,1.5>, <-0.9,1.2,1.8>, 0.5 pigment { rgb <0.2,1,0.2> } finish { phong 0.5 } }
cone { <0.9,-1,1.5>, 0.7, <0.9,1.2,1.5>, 0.1 pigment { rgb <0.2,0.4,1> } finish { phong 0.5 } }
torus { 0.8, 0.25 rotate x*60 translate <2.6,0.2,0> pigment { rgb <1,1,0.2> } finish { phong 0.5 } }
disc { <0,-0.5,-1.5>, <0,1,-0.5>, 0.8, 0.3 pigment { rgb <1,0.5,0> } finish { phong 0.5 } }
triangle { <-1,1.6,0.5>, <1,1.6,0.5>, <0,2.6,1> pigment { rgb <0.8,0.2,1> } finish { phong 0.5 } }
cylinder { <2.4,-1,2>, <2.4,0.5,2>, 0.4 open scale <1,1,1.5> pigment { rgb 1 } finish { phong 0.5 } }
";

fn shapes_scene() -> SceneDesc {
    let mut d = scene37();
    d.background = Some(Color::rgb(0.1, 0.1, 0.2));
    d.lights
        .push(light(DVec3::new(-6.0, 10.0, -8.0), DVec3::ONE));
    d.lights
        .push(light(DVec3::new(6.0, 4.0, -3.0), DVec3::new(0.3, 0.3, 0.4)));
    let checker = desc::Pigment {
        kind: desc::PigmentKind::ColorMapped {
            pattern: desc::Pattern::new(desc::PatternKind::Checker),
            map: desc::ColorMap {
                entries: vec![
                    (0.0, Color::rgb(0.9, 0.9, 0.9)),
                    (1.0, Color::rgb(0.4, 0.4, 0.4)),
                ],
            },
        },
        transform: desc::Placement::IDENTITY,
        span: Span::detached(),
    };
    let plane_tex = desc::Texture {
        layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
            pigment: checker,
            normal: None,
            finish: finish(|_| {}),
        })],
        span: Span::detached(),
    };
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: -1.0,
        },
        Some(plane_tex),
    ));
    d.objects.push(with_transform(
        object(
            desc::Shape::Box {
                min: DVec3::splat(-0.7),
                max: DVec3::splat(0.7),
            },
            lit(Color::rgb(1.0, 0.2, 0.2)),
        ),
        Transform::rotate(DVec3::new(20.0, 35.0, 0.0))
            .then(&Transform::translate(DVec3::new(-2.6, 0.0, 0.0))),
    ));
    d.objects.push(object(
        desc::Shape::Cylinder {
            base: DVec3::new(-0.9, -1.0, 1.5),
            cap: DVec3::new(-0.9, 1.2, 1.8),
            radius: 0.5,
            open: false,
        },
        lit(Color::rgb(0.2, 1.0, 0.2)),
    ));
    d.objects.push(object(
        desc::Shape::Cone {
            base: DVec3::new(0.9, -1.0, 1.5),
            base_radius: 0.7,
            cap: DVec3::new(0.9, 1.2, 1.5),
            cap_radius: 0.1,
            open: false,
        },
        lit(Color::rgb(0.2, 0.4, 1.0)),
    ));
    d.objects.push(with_transform(
        object(
            desc::Shape::Torus {
                major: 0.8,
                minor: 0.25,
            },
            lit(Color::rgb(1.0, 1.0, 0.2)),
        ),
        Transform::rotate(DVec3::X * 60.0).then(&Transform::translate(DVec3::new(2.6, 0.2, 0.0))),
    ));
    d.objects.push(object(
        desc::Shape::Disc {
            center: DVec3::new(0.0, -0.5, -1.5),
            normal: DVec3::new(0.0, 1.0, -0.5).normalize(),
            radius: 0.8,
            hole_radius: 0.3,
        },
        lit(Color::rgb(1.0, 0.5, 0.0)),
    ));
    d.objects.push(object(
        desc::Shape::Triangle {
            points: [
                DVec3::new(-1.0, 1.6, 0.5),
                DVec3::new(1.0, 1.6, 0.5),
                DVec3::new(0.0, 2.6, 1.0),
            ],
        },
        lit(Color::rgb(0.8, 0.2, 1.0)),
    ));
    d.objects.push(with_transform(
        object(
            desc::Shape::Cylinder {
                base: DVec3::new(2.4, -1.0, 2.0),
                cap: DVec3::new(2.4, 0.5, 2.0),
                radius: 0.4,
                open: true,
            },
            lit(Color::WHITE),
        ),
        Transform::scale(DVec3::new(1.0, 1.0, 1.5)),
    ));
    d.camera = look_at_camera(
        DVec3::new(0.0, 3.0, -8.0),
        DVec3::new(0.0, 0.5, 0.0),
        4.0 / 3.0,
    );
    d
}

/// POV-Ray's `location L look_at T right x*aspect` camera (§1.3), computed here as the interpreter will.
fn look_at_camera(location: DVec3, target: DVec3, aspect: f64) -> desc::Camera {
    let d = (target - location).normalize();
    let r = DVec3::Y.cross(d).normalize();
    let u = d.cross(r);
    desc::Camera {
        location,
        direction: d,
        right: r * aspect,
        up: u,
        ..desc::Camera::default()
    }
}

#[test]
fn shapes_match_povray() {
    let (w, h) = (80, 60);
    let Some(reference) = povray_linear("shapes", SHAPES_POV, w, h) else {
        return;
    };
    let (bad, worst) =
        compare_with_povray(&lowered(&shapes_scene()), &reference, w, h, 2.0 / 255.0);
    assert!(
        bad < 0.02,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

const GLASS_POV: &str = "#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,2,-5> look_at <0,0,0> right x }
background { rgb <0.3,0.5,0.8> }
light_source { <-4,8,-6> rgb 1 }
plane { y, -1 pigment { checker rgb <1,0.9,0.8>, rgb <0.1,0.2,0.3> } }
sphere { <0,0,0>, 1 pigment { rgbf <0.95,1,0.95,0.9> } finish { phong 0.8 reflection { 0, 1 fresnel } conserve_energy }
  interior { ior 1.5 fade_distance 2 fade_power 2 fade_color <0.5,0.8,1> } }
difference { box { <-0.6,-0.9,-0.6>, <0.6,0.2,0.6> } sphere { <0,0.2,0>, 0.5 } translate <2,0,1.5>
  pigment { rgbt <1,0.4,0.4,0.5> } }
";

fn glass_scene() -> SceneDesc {
    let mut d = scene37();
    d.background = Some(Color::rgb(0.3, 0.5, 0.8));
    d.lights
        .push(light(DVec3::new(-4.0, 8.0, -6.0), DVec3::ONE));
    let checker = desc::Pigment {
        kind: desc::PigmentKind::ColorMapped {
            pattern: desc::Pattern::new(desc::PatternKind::Checker),
            map: desc::ColorMap {
                entries: vec![
                    (0.0, Color::rgb(1.0, 0.9, 0.8)),
                    (1.0, Color::rgb(0.1, 0.2, 0.3)),
                ],
            },
        },
        transform: desc::Placement::IDENTITY,
        span: Span::detached(),
    };
    let plane_tex = desc::Texture {
        layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
            pigment: checker,
            normal: None,
            finish: finish(|_| {}),
        })],
        span: Span::detached(),
    };
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: -1.0,
        },
        Some(plane_tex),
    ));
    let glass_fin = finish(|f| {
        f.phong = 0.8;
        f.reflection.max = DVec3::ONE;
        f.reflection.fresnel = true;
        f.conserve_energy = true;
    });
    let mut s = object(
        desc::Shape::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        },
        Some(texture(Color::rgbft(0.95, 1.0, 0.95, 0.9, 0.0), glass_fin)),
    );
    s.interior = Some(desc::Interior {
        ior: 1.5,
        fade_distance: 2.0,
        fade_power: 2.0,
        fade_color: DVec3::new(0.5, 0.8, 1.0),
        ..desc::Interior::default()
    });
    d.objects.push(s);
    let t = Transform::translate(DVec3::new(2.0, 0.0, 1.5));
    let a = with_transform(
        object(
            desc::Shape::Box {
                min: DVec3::new(-0.6, -0.9, -0.6),
                max: DVec3::new(0.6, 0.2, 0.6),
            },
            None,
        ),
        t,
    );
    let b = with_transform(
        object(
            desc::Shape::Sphere {
                center: DVec3::new(0.0, 0.2, 0.0),
                radius: 0.5,
            },
            None,
        ),
        t,
    );
    d.objects.push(with_transform(
        object(
            desc::Shape::Csg {
                op: desc::CsgOp::Difference,
                children: vec![a, b],
            },
            Some(texture(
                Color::rgbft(1.0, 0.4, 0.4, 0.0, 0.5),
                finish(|_| {}),
            )),
        ),
        t,
    ));
    d.camera = look_at_camera(DVec3::new(0.0, 2.0, -5.0), DVec3::ZERO, 1.0);
    d
}

#[test]
fn glass_and_csg_match_povray() {
    let (w, h) = (64, 64);
    let Some(reference) = povray_linear("glass", GLASS_POV, w, h) else {
        return;
    };
    let (bad, worst) = compare_with_povray(&lowered(&glass_scene()), &reference, w, h, 2.0 / 255.0);
    assert!(
        bad < 0.03,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

fn spot(
    location: DVec3,
    point_at: DVec3,
    radius: f64,
    falloff: f64,
    tightness: f64,
) -> desc::Light {
    desc::Light {
        kind: desc::LightKind::Spot,
        point_at,
        radius,
        falloff,
        tightness,
        ..light(location, DVec3::ONE)
    }
}

const LIGHTS_POV: &str = "#version 3.7;
global_settings { assumed_gamma 1 ambient_light 0.5 }
camera { location <0,6,-6> look_at <0,0,0> right x }
plane { y, 0 pigment { rgb 1 } finish { diffuse 0.8 } }
sphere { <-1.5,0.7,0>, 0.7 pigment { rgb <1,0.6,0.2> } finish { specular 0.6 roughness 0.02 metallic } }
sphere { <1.5,0.7,0>, 0.7 pigment { rgb <0.3,0.6,1> } finish { phong 0.9 phong_size 80 brilliance 2 } no_shadow }
light_source { <0,5,0> rgb <1,0.9,0.8> spotlight point_at <0,0,0> radius 25 falloff 40 tightness 5 }
light_source { <-6,3,-2> rgb <0.3,0.3,0.5> fade_distance 3 fade_power 2 }
light_source { <4,6,-4> rgb <0.4,0.2,0.2> parallel point_at <0,0,0> }
light_source { <3,2,-6> rgb 0.3 shadowless }
light_source { <0,4,3> rgb <0.2,0.5,0.2> cylinder point_at <0,0,-1> radius 1 falloff 2 tightness 2 }
";

fn lights_scene() -> SceneDesc {
    let mut d = scene37();
    d.global.ambient_light = DVec3::splat(0.5);
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: 0.0,
        },
        Some(texture(Color::WHITE, finish(|f| f.diffuse = 0.8))),
    ));
    d.objects.push(object(
        desc::Shape::Sphere {
            center: DVec3::new(-1.5, 0.7, 0.0),
            radius: 0.7,
        },
        Some(texture(
            Color::rgb(1.0, 0.6, 0.2),
            finish(|f| {
                f.specular = 0.6;
                f.roughness = 0.02;
                f.metallic = 1.0;
            }),
        )),
    ));
    let mut s2 = object(
        desc::Shape::Sphere {
            center: DVec3::new(1.5, 0.7, 0.0),
            radius: 0.7,
        },
        Some(texture(
            Color::rgb(0.3, 0.6, 1.0),
            finish(|f| {
                f.phong = 0.9;
                f.phong_size = 80.0;
                f.brilliance = 2.0;
            }),
        )),
    );
    s2.flags.no_shadow = true;
    d.objects.push(s2);
    let mut l = spot(DVec3::new(0.0, 5.0, 0.0), DVec3::ZERO, 25.0, 40.0, 5.0);
    l.color = DVec3::new(1.0, 0.9, 0.8);
    d.lights.push(l);
    let mut l = light(DVec3::new(-6.0, 3.0, -2.0), DVec3::new(0.3, 0.3, 0.5));
    l.fade_distance = 3.0;
    l.fade_power = 2.0;
    d.lights.push(l);
    let mut l = light(DVec3::new(4.0, 6.0, -4.0), DVec3::new(0.4, 0.2, 0.2));
    l.parallel = true;
    l.point_at = DVec3::ZERO;
    d.lights.push(l);
    let mut l = light(DVec3::new(3.0, 2.0, -6.0), DVec3::splat(0.3));
    l.shadowless = true;
    d.lights.push(l);
    let mut l = light(DVec3::new(0.0, 4.0, 3.0), DVec3::new(0.2, 0.5, 0.2));
    l.kind = desc::LightKind::Cylinder;
    l.point_at = DVec3::new(0.0, 0.0, -1.0);
    l.radius = 1.0;
    l.falloff = 2.0;
    l.tightness = 2.0;
    d.lights.push(l);
    d.camera = look_at_camera(DVec3::new(0.0, 6.0, -6.0), DVec3::ZERO, 1.0);
    d
}

#[test]
fn lights_match_povray() {
    let (w, h) = (64, 64);
    let Some(reference) = povray_linear("lights", LIGHTS_POV, w, h) else {
        return;
    };
    let (bad, worst) =
        compare_with_povray(&lowered(&lights_scene()), &reference, w, h, 2.0 / 255.0);
    assert!(
        bad < 0.005,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

const LEGACY_FOG_POV: &str = "global_settings { max_trace_level 3 }
camera { location <0,1,-6> look_at <0,1,0> right x }
background { rgbt <0.4,0.6,0.9,0.5> }
fog { distance 12 color rgbt <0.8,0.8,0.9,0.1> }
fog { fog_type 2 distance 3 color rgb <1,0.9,0.8> fog_offset 0.2 fog_alt 0.4 }
light_source { <3,6,-5> rgb 1 }
plane { y, 0 hollow pigment { checker rgb 1, rgb <0.3,0.1,0.1> } finish { reflection 0.3 } }
sphere { <0,1,2>, 1 pigment { rgbf <1,0.6,0.6,0.5> } finish { ambient 0.3 } }
sphere { <0,1,2>, 1.5 hollow pigment { rgbt 1 } }
";

fn legacy_fog_scene() -> SceneDesc {
    // No #version and no assumed_gamma: legacy opacity, background without filter/transmit, no gamma.
    let mut d = SceneDesc {
        language_version: 3.62,
        version_given: false,
        ..SceneDesc::default()
    };
    d.global.max_trace_level = 3;
    d.background = Some(Color::rgbft(0.4, 0.6, 0.9, 0.0, 0.5));
    let fog = |fog_type, distance, color| desc::Fog {
        fog_type,
        distance,
        color,
        turbulence: None,
        turb_depth: 0.5,
        octaves: 6,
        omega: 0.5,
        lambda: 2.0,
        offset: 0.0,
        alt: 0.0,
        up: DVec3::Y,
        transform: Transform::IDENTITY,
        span: Span::detached(),
    };
    d.fogs
        .push(fog(1, 12.0, Color::rgbft(0.8, 0.8, 0.9, 0.0, 0.1)));
    let mut g = fog(2, 3.0, Color::rgb(1.0, 0.9, 0.8));
    g.offset = 0.2;
    g.alt = 0.4;
    d.fogs.push(g);
    d.lights.push(light(DVec3::new(3.0, 6.0, -5.0), DVec3::ONE));
    let checker = desc::Pigment {
        kind: desc::PigmentKind::ColorMapped {
            pattern: desc::Pattern::new(desc::PatternKind::Checker),
            map: desc::ColorMap {
                entries: vec![(0.0, Color::WHITE), (1.0, Color::rgb(0.3, 0.1, 0.1))],
            },
        },
        transform: desc::Placement::IDENTITY,
        span: Span::detached(),
    };
    let plane_fin = finish(|f| {
        f.reflection.min = DVec3::splat(0.3);
        f.reflection.max = DVec3::splat(0.3);
    });
    let mut plane = object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: 0.0,
        },
        Some(desc::Texture {
            layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
                pigment: checker,
                normal: None,
                finish: plane_fin,
            })],
            span: Span::detached(),
        }),
    );
    plane.flags.hollow = Some(true);
    d.objects.push(plane);
    d.objects.push(object(
        desc::Shape::Sphere {
            center: DVec3::new(0.0, 1.0, 2.0),
            radius: 1.0,
        },
        Some(texture(
            Color::rgbft(1.0, 0.6, 0.6, 0.5, 0.0),
            finish(|f| f.ambient = DVec3::splat(0.3)),
        )),
    ));
    let mut shell = object(
        desc::Shape::Sphere {
            center: DVec3::new(0.0, 1.0, 2.0),
            radius: 1.5,
        },
        Some(texture(
            Color::rgbft(1.0, 1.0, 1.0, 0.0, 1.0),
            finish(|_| {}),
        )),
    );
    shell.flags.hollow = Some(true);
    d.objects.push(shell);
    d.camera = look_at_camera(DVec3::new(0.0, 1.0, -6.0), DVec3::new(0.0, 1.0, 0.0), 1.0);
    d
}

#[test]
fn legacy_and_fog_match_povray() {
    // POV-Ray writes legacy scenes linearly: the 16-bit file holds the computed values even without File_Gamma.
    let (w, h) = (64, 64);
    let Some(reference) = povray_linear("legacyfog", LEGACY_FOG_POV, w, h) else {
        return;
    };
    let s = lowered(&legacy_fog_scene());
    assert_eq!(s.gamma, crate::render::scene::GammaMode::Off);
    let (bad, worst) = compare_with_povray(&s, &reference, w, h, 2.0 / 255.0);
    assert!(
        bad < 0.005,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

const MESH_SKY_POV: &str = "#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,2.5,-6> look_at <0,0.6,0> right x*4/3 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9,0.9,1>] [0.5 rgb <0.3,0.4,0.9>] [1 rgb <0.1,0.1,0.5>] } } }
light_source { <-5,9,-7> rgb 1 }
plane { y, -1 pigment { rgb 0.7 } }
mesh2 {
  vertex_vectors { 5, <-1,-1,-1>, <1,-1,-1>, <1,-1,1>, <-1,-1,1>, <0,0.8,0> }
  normal_vectors { 5, <-1,0.3,-1>, <1,0.3,-1>, <1,0.3,1>, <-1,0.3,1>, <0,1,0> }
  texture_list { 2, texture { pigment { rgb <1,0.3,0.1> } finish { phong 0.6 } } texture { pigment { rgb <0.2,0.8,0.3> } } }
  face_indices { 4, <0,1,4>, 0, <1,2,4>, 1, <2,3,4>, 0, <3,0,4>, 1 }
  normal_indices { 4, <0,1,4>, <1,2,4>, <2,3,4>, <3,0,4> }
  inside_vector y
  translate <-2.2,0,0.5>
}
polygon { 10, <0,0>, <2,0>, <2,2>, <0,2>, <0,0>, <0.5,0.5>, <1.5,0.5>, <1.5,1.5>, <0.5,1.5>, <0.5,0.5>
  pigment { rgb <1,0.9,0.2> } translate <-0.6,-0.9,-1> }
smooth_triangle { <1.2,-1,0>, <-0.5,0,-1>, <3,-1,0>, <0.5,0,-1>, <2.1,1.6,0.5>, <0,1,-0.5> pigment { rgb <0.4,0.6,1> } finish { phong 0.7 } }
intersection { sphere { <0,0,0>, 1 } box { <-0.7,-0.7,-0.7>, <0.7,0.7,0.7> } inverse clipped_by { plane { -z, 0.2 } }
  pigment { rgb <0.9,0.5,0.9> } translate <1.9,1.6,2.5> }
merge { sphere { <-0.4,0,0>, 0.6 } sphere { <0.4,0,0>, 0.6 } pigment { rgbf <0.6,1,0.8,0.7> } interior { ior 1.3 } translate <0,1.9,1.2> }
";

fn mesh_sky_scene() -> SceneDesc {
    let mut d = scene37();
    let sky = desc::Pigment {
        kind: desc::PigmentKind::ColorMapped {
            pattern: desc::Pattern::new(desc::PatternKind::Gradient(DVec3::Y)),
            map: desc::ColorMap {
                entries: vec![
                    (0.0, Color::rgb(0.9, 0.9, 1.0)),
                    (0.5, Color::rgb(0.3, 0.4, 0.9)),
                    (1.0, Color::rgb(0.1, 0.1, 0.5)),
                ],
            },
        },
        transform: desc::Placement::IDENTITY,
        span: Span::detached(),
    };
    d.sky_spheres.push(desc::SkySphere {
        pigments: vec![sky],
        emission: DVec3::ONE,
        transform: Transform::IDENTITY,
        span: Span::detached(),
    });
    d.lights
        .push(light(DVec3::new(-5.0, 9.0, -7.0), DVec3::ONE));
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: -1.0,
        },
        Some(texture(Color::rgb(0.7, 0.7, 0.7), finish(|_| {}))),
    ));
    let v = |x, y, z| DVec3::new(x, y, z);
    let face = |a, b, c, t| desc::MeshFace {
        vertices: [a, b, c],
        normals: Some([a, b, c]),
        uvs: None,
        textures: Some([t, t, t]),
    };
    let mesh = desc::Mesh {
        vertices: vec![
            v(-1.0, -1.0, -1.0),
            v(1.0, -1.0, -1.0),
            v(1.0, -1.0, 1.0),
            v(-1.0, -1.0, 1.0),
            v(0.0, 0.8, 0.0),
        ],
        normals: vec![
            v(-1.0, 0.3, -1.0),
            v(1.0, 0.3, -1.0),
            v(1.0, 0.3, 1.0),
            v(-1.0, 0.3, 1.0),
            v(0.0, 1.0, 0.0),
        ],
        uvs: Vec::new(),
        faces: vec![
            face(0, 1, 4, 0),
            face(1, 2, 4, 1),
            face(2, 3, 4, 0),
            face(3, 0, 4, 1),
        ],
        textures: vec![
            texture(Color::rgb(1.0, 0.3, 0.1), finish(|f| f.phong = 0.6)),
            texture(Color::rgb(0.2, 0.8, 0.3), finish(|_| {})),
        ],
        inside_vector: Some(DVec3::Y),
        indexed: Default::default(),
    };
    d.objects.push(with_transform(
        object(desc::Shape::Mesh(Arc::new(mesh)), None),
        Transform::translate(v(-2.2, 0.0, 0.5)),
    ));
    let poly = [
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 2.0),
        (0.0, 2.0),
        (0.0, 0.0),
        (0.5, 0.5),
        (1.5, 0.5),
        (1.5, 1.5),
        (0.5, 1.5),
        (0.5, 0.5),
    ];
    d.objects.push(with_transform(
        object(
            desc::Shape::Polygon {
                points: poly.iter().map(|&(x, y)| v(x, y, 0.0)).collect(),
            },
            Some(texture(Color::rgb(1.0, 0.9, 0.2), finish(|_| {}))),
        ),
        Transform::translate(v(-0.6, -0.9, -1.0)),
    ));
    d.objects.push(object(
        desc::Shape::SmoothTriangle {
            points: [v(1.2, -1.0, 0.0), v(3.0, -1.0, 0.0), v(2.1, 1.6, 0.5)],
            normals: [v(-0.5, 0.0, -1.0), v(0.5, 0.0, -1.0), v(0.0, 1.0, -0.5)],
        },
        Some(texture(
            Color::rgb(0.4, 0.6, 1.0),
            finish(|f| f.phong = 0.7),
        )),
    ));
    let t = Transform::translate(v(1.9, 1.6, 2.5));
    let mut inter = object(
        desc::Shape::Csg {
            op: desc::CsgOp::Intersection,
            children: vec![
                with_transform(
                    object(
                        desc::Shape::Sphere {
                            center: DVec3::ZERO,
                            radius: 1.0,
                        },
                        None,
                    ),
                    t,
                ),
                with_transform(
                    object(
                        desc::Shape::Box {
                            min: DVec3::splat(-0.7),
                            max: DVec3::splat(0.7),
                        },
                        None,
                    ),
                    t,
                ),
            ],
        },
        Some(texture(Color::rgb(0.9, 0.5, 0.9), finish(|_| {}))),
    );
    inter.flags.inverse = true;
    inter.clipped_by.push(with_transform(
        object(
            desc::Shape::Plane {
                normal: -DVec3::Z,
                distance: 0.2,
            },
            None,
        ),
        t,
    ));
    d.objects.push(with_transform(inter, t));
    let t = Transform::translate(v(0.0, 1.9, 1.2));
    let mut merge = object(
        desc::Shape::Csg {
            op: desc::CsgOp::Merge,
            children: vec![
                with_transform(
                    object(
                        desc::Shape::Sphere {
                            center: v(-0.4, 0.0, 0.0),
                            radius: 0.6,
                        },
                        None,
                    ),
                    t,
                ),
                with_transform(
                    object(
                        desc::Shape::Sphere {
                            center: v(0.4, 0.0, 0.0),
                            radius: 0.6,
                        },
                        None,
                    ),
                    t,
                ),
            ],
        },
        Some(texture(
            Color::rgbft(0.6, 1.0, 0.8, 0.7, 0.0),
            finish(|_| {}),
        )),
    );
    merge.interior = Some(desc::Interior {
        ior: 1.3,
        ..desc::Interior::default()
    });
    d.objects.push(with_transform(merge, t));
    d.camera = look_at_camera(v(0.0, 2.5, -6.0), v(0.0, 0.6, 0.0), 4.0 / 3.0);
    d
}

#[test]
fn meshes_sky_and_csg_match_povray() {
    let (w, h) = (80, 60);
    let Some(reference) = povray_linear("meshsky", MESH_SKY_POV, w, h) else {
        return;
    };
    let (bad, worst) =
        compare_with_povray(&lowered(&mesh_sky_scene()), &reference, w, h, 2.0 / 255.0);
    assert!(
        bad < 0.005,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

/// One pixel of a flat-lit scene: an orthographic camera looking along +z at objects in front of
/// a background, ambient 1 and no lights.
fn flat_pixel(objects: Vec<desc::Object>, background: Color, legacy: bool) -> [f32; 4] {
    let mut d = if legacy {
        SceneDesc {
            language_version: 3.62,
            ..SceneDesc::default()
        }
    } else {
        scene37()
    };
    d.background = Some(background);
    d.objects = objects;
    d.camera = desc::Camera {
        kind: desc::CameraKind::Orthographic,
        location: DVec3::new(0.0, 0.0, -10.0),
        direction: DVec3::Z,
        right: DVec3::X,
        up: DVec3::Y,
        ..desc::Camera::default()
    };
    pixel(&lowered(&d), 2, 2, 1, 1)
}

fn flat_plane(layers: Vec<(Color, Arc<desc::Finish>)>) -> desc::Object {
    let tex = desc::Texture {
        layers: layers
            .into_iter()
            .map(|(c, f)| {
                desc::TextureLayer::Plain(desc::PlainTexture {
                    pigment: desc::Pigment::solid(c),
                    normal: None,
                    finish: f,
                })
            })
            .collect(),
        span: Span::detached(),
    };
    let mut o = object(
        desc::Shape::Plane {
            normal: -DVec3::Z,
            distance: 0.0,
        },
        Some(tex),
    );
    o.flags.hollow = Some(true);
    o
}

#[test]
fn layers_filter_transmit_and_reflection_rules() {
    let amb1 = || finish(|f| f.ambient = DVec3::ONE);
    let green = Color::rgb(0.0, 1.0, 0.0);
    // §3.3 ✔: top rgbt <0,0,1,0.5> over opaque red, ambient 1 → (0.5, 0, 0.5) (last layer written is the top).
    let p = flat_pixel(
        vec![flat_plane(vec![
            (Color::rgb(1.0, 0.0, 0.0), amb1()),
            (Color::rgbft(0.0, 0.0, 1.0, 0.0, 0.5), amb1()),
        ])],
        Color::BLACK,
        false,
    );
    assert!(close3(p, [0.5, 0.0, 0.5], 1e-6), "{p:?}");
    // rgbf <1,0,0,0.5> over green → (0.5,0,0); rgbt → (0.5,0.5,0); rgbft <1,0,0,.3,.3> over <.5,1,0> → (0.7, 0.3, 0).
    let p = flat_pixel(
        vec![flat_plane(vec![(
            Color::rgbft(1.0, 0.0, 0.0, 0.5, 0.0),
            amb1(),
        )])],
        green,
        false,
    );
    assert!(close3(p, [0.5, 0.0, 0.0], 1e-6), "{p:?}");
    let p = flat_pixel(
        vec![flat_plane(vec![(
            Color::rgbft(1.0, 0.0, 0.0, 0.0, 0.5),
            amb1(),
        )])],
        green,
        false,
    );
    assert!(close3(p, [0.5, 0.5, 0.0], 1e-6), "{p:?}");
    let p = flat_pixel(
        vec![flat_plane(vec![(
            Color::rgbft(1.0, 0.0, 0.0, 0.3, 0.3),
            amb1(),
        )])],
        Color::rgb(0.5, 1.0, 0.0),
        false,
    );
    assert!(close3(p, [0.7, 0.3, 0.0], 1e-6), "{p:?}");
    // §2.5 ✔: rgbf <.5,.5,.5,.5>, ambient 1 over black → 0.25 (3.7) vs 0.375 (legacy).
    let half = Color::rgbft(0.5, 0.5, 0.5, 0.5, 0.0);
    assert!(close3(
        flat_pixel(vec![flat_plane(vec![(half, amb1())])], Color::BLACK, false),
        [0.25; 3],
        1e-6
    ));
    assert!(close3(
        flat_pixel(vec![flat_plane(vec![(half, amb1())])], Color::BLACK, true),
        [0.375; 3],
        1e-6
    ));
    // Reflection is added: ambient 1 red + reflection 0.5 of a green background = (1, 0.5, 0).
    let refl = finish(|f| {
        f.ambient = DVec3::ONE;
        f.reflection.min = DVec3::splat(0.5);
        f.reflection.max = DVec3::splat(0.5);
    });
    let mut mirror = flat_plane(vec![(Color::rgb(1.0, 0.0, 0.0), refl)]);
    // Tilt it so that the reflected ray misses the plane and sees the background.
    mirror.transform = Transform::rotate(DVec3::new(0.0, 30.0, 0.0));
    let p = flat_pixel(vec![mirror], green, false);
    assert!(close3(p, [1.0, 0.5, 0.0], 1e-6), "{p:?}");
    // conserve_energy: transparent rgbt 1, reflection 0.5, background green 0.5 → 0.75 without, 0.5 with.
    for (conserve, expect) in [(false, 0.75), (true, 0.5)] {
        let fin = finish(|f| {
            f.ambient = DVec3::ZERO;
            f.diffuse = 0.0;
            f.reflection.min = DVec3::splat(0.5);
            f.reflection.max = DVec3::splat(0.5);
            f.conserve_energy = conserve;
        });
        let mut o = flat_plane(vec![(Color::rgbft(1.0, 1.0, 1.0, 0.0, 1.0), fin)]);
        o.transform = Transform::rotate(DVec3::new(0.0, 30.0, 0.0));
        let p = flat_pixel(vec![o], Color::rgb(0.0, 0.5, 0.0), false);
        assert!(
            (p[1] as f64 - expect).abs() < 1e-6,
            "conserve {conserve}: {p:?}"
        );
    }
    // §2.6 ✔: background rgbt <1,0,0,0.25> renders as 0.75 red (3.7); legacy drops transmit → 1.0.
    assert!(close3(
        flat_pixel(Vec::new(), Color::rgbft(1.0, 0.0, 0.0, 0.0, 0.25), false),
        [0.75, 0.0, 0.0],
        1e-6
    ));
    assert!(close3(
        flat_pixel(Vec::new(), Color::rgbft(1.0, 0.0, 0.0, 0.0, 0.25), true),
        [1.0, 0.0, 0.0],
        1e-6
    ));
}

#[test]
fn camera_inside_solid_plane_gets_no_fog() {
    // §3.12 ✔ pitfall: plane{z,0} contains a camera at z = −10, so camera rays get no fog; hollow restores it.
    let fog = desc::Fog {
        fog_type: 1,
        distance: 10.0,
        color: Color::rgb(1.0, 0.0, 0.0),
        turbulence: None,
        turb_depth: 0.5,
        octaves: 6,
        omega: 0.5,
        lambda: 2.0,
        offset: 0.0,
        alt: 0.0,
        up: DVec3::Y,
        transform: Transform::IDENTITY,
        span: Span::detached(),
    };
    for hollow in [false, true] {
        let mut d = scene37();
        d.fogs.push(fog.clone());
        let mut wall = object(
            desc::Shape::Plane {
                normal: DVec3::Z,
                distance: 0.0,
            },
            Some(texture(Color::WHITE, finish(|f| f.ambient = DVec3::ONE))),
        );
        wall.flags.hollow = Some(hollow);
        d.objects.push(wall);
        d.camera.location = DVec3::new(0.0, 0.0, -10.0);
        let p = pixel(&lowered(&d), 1, 1, 0, 0);
        // With fog, a white surface at distance 10 → (1, e⁻¹, e⁻¹).
        let e = if hollow { (-1.0f64).exp() } else { 1.0 };
        assert!(close3(p, [1.0, e, e], 1e-6), "hollow {hollow}: {p:?}");
    }
}

#[test]
fn png_and_exr_output() {
    use crate::render::output::{OutputOptions, write_exr, write_png};
    let mut img = crate::render::Image::new(2, 1, crate::render::scene::GammaMode::Assumed(1.0));
    img.pixels = vec![[0.5, 0.2, 0.01, 1.0], [2.0, -1.0, 0.0, 0.5]];
    let dir = std::env::temp_dir().join(format!("whitted-output-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p8 = dir.join("a.png");
    write_png(&p8, &img, &OutputOptions::default()).unwrap();
    let back = image::open(&p8).unwrap().to_rgb8();
    assert_eq!(back.get_pixel(0, 0).0, [188, 124, 25]);
    assert_eq!(back.get_pixel(1, 0).0, [255, 0, 0]);
    let p16 = dir.join("b.png");
    write_png(
        &p16,
        &img,
        &OutputOptions {
            bit_depth: 16,
            alpha: true,
            ..OutputOptions::default()
        },
    )
    .unwrap();
    let back = image::open(&p16).unwrap().to_rgba16();
    assert_eq!(back.get_pixel(1, 0).0[3], 32768);
    let exr = dir.join("c.exr");
    write_exr(&exr, &img).unwrap();
    let back = image::open(&exr).unwrap().to_rgba32f();
    assert_eq!(back.get_pixel(1, 0).0, [2.0, -1.0, 0.0, 0.5]);
    // Only the three files: no temporary file left behind.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 3);
    let _ = std::fs::remove_dir_all(&dir);
}

const MISC_POV: &str = "#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 6 }
camera { location <0,3,-7> look_at <0,0.5,0> right x*4/3 }
background { rgb <0.2,0.2,0.25> }
light_source { <-4,7,-6> rgb 1 }
light_source { <2,1,6> rgb <0.5,0.4,0.3> }
plane { y, -1 pigment { checker rgb 0.8, rgb 0.3 scale 0.7 } }
plane { z, 4 pigment { rgb 0.1 } finish { reflection 0.7 } }
sphere { <-2.5,0.3,0>, 1 clipped_by { plane { -z, 0.2 } } pigment { rgb <1,0.4,0.3> } interior_texture { pigment { rgb <0.3,1,0.4> } } }
disc { <0,0.5,1>, <0,0,1>, 0.9 pigment { rgb <0.9,0.9,0.3> } double_illuminate }
box { <1.5,-1,-0.5>, <3,1,1> pigment { rgb <0.5,0.7,1> } finish { diffuse 0.6, 0.5 } }
sphere { <0,2.3,0>, 0.5 pigment { rgb <1,0,1> } no_reflection }
sphere { <-1,2.3,1>, 0.5 pigment { rgb <0,1,1> } no_image }
#declare I = 0;
#while (I < 8)
  #declare K = 0;
  #while (K < 8)
    sphere { <I*0.5-1.75, -0.8, K*0.5-2.5>, 0.2 pigment { rgbf <1,0.8,0.6,0.7> } finish { phong 0.5 } interior { ior 1.4 } }
    #declare K = K + 1;
  #end
  #declare I = I + 1;
#end
";

fn misc_scene() -> SceneDesc {
    let mut d = scene37();
    d.global.max_trace_level = 6;
    d.background = Some(Color::rgb(0.2, 0.2, 0.25));
    d.lights
        .push(light(DVec3::new(-4.0, 7.0, -6.0), DVec3::ONE));
    d.lights
        .push(light(DVec3::new(2.0, 1.0, 6.0), DVec3::new(0.5, 0.4, 0.3)));
    let checker = desc::Pigment {
        kind: desc::PigmentKind::ColorMapped {
            pattern: desc::Pattern::new(desc::PatternKind::Checker),
            map: desc::ColorMap {
                entries: vec![
                    (0.0, Color::rgb(0.8, 0.8, 0.8)),
                    (1.0, Color::rgb(0.3, 0.3, 0.3)),
                ],
            },
        },
        transform: Transform::scale(DVec3::splat(0.7)).into(),
        span: Span::detached(),
    };
    let plane_tex = desc::Texture {
        layers: vec![desc::TextureLayer::Plain(desc::PlainTexture {
            pigment: checker,
            normal: None,
            finish: finish(|_| {}),
        })],
        span: Span::detached(),
    };
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Y,
            distance: -1.0,
        },
        Some(plane_tex),
    ));
    let mirror = finish(|f| {
        f.reflection.min = DVec3::splat(0.7);
        f.reflection.max = DVec3::splat(0.7);
    });
    d.objects.push(object(
        desc::Shape::Plane {
            normal: DVec3::Z,
            distance: 4.0,
        },
        Some(texture(Color::rgb(0.1, 0.1, 0.1), mirror)),
    ));
    let mut s = object(
        desc::Shape::Sphere {
            center: DVec3::new(-2.5, 0.3, 0.0),
            radius: 1.0,
        },
        Some(texture(Color::rgb(1.0, 0.4, 0.3), finish(|_| {}))),
    );
    s.clipped_by.push(object(
        desc::Shape::Plane {
            normal: -DVec3::Z,
            distance: 0.2,
        },
        None,
    ));
    s.interior_texture = Some(texture(Color::rgb(0.3, 1.0, 0.4), finish(|_| {})));
    d.objects.push(s);
    let mut disc = object(
        desc::Shape::Disc {
            center: DVec3::new(0.0, 0.5, 1.0),
            normal: DVec3::Z,
            radius: 0.9,
            hole_radius: 0.0,
        },
        Some(texture(Color::rgb(0.9, 0.9, 0.3), finish(|_| {}))),
    );
    disc.flags.double_illuminate = true;
    d.objects.push(disc);
    d.objects.push(object(
        desc::Shape::Box {
            min: DVec3::new(1.5, -1.0, -0.5),
            max: DVec3::new(3.0, 1.0, 1.0),
        },
        Some(texture(
            Color::rgb(0.5, 0.7, 1.0),
            finish(|f| f.diffuse_back = 0.5),
        )),
    ));
    let mut a = object(
        desc::Shape::Sphere {
            center: DVec3::new(0.0, 2.3, 0.0),
            radius: 0.5,
        },
        Some(texture(Color::rgb(1.0, 0.0, 1.0), finish(|_| {}))),
    );
    a.flags.no_reflection = true;
    d.objects.push(a);
    let mut b = object(
        desc::Shape::Sphere {
            center: DVec3::new(-1.0, 2.3, 1.0),
            radius: 0.5,
        },
        Some(texture(Color::rgb(0.0, 1.0, 1.0), finish(|_| {}))),
    );
    b.flags.no_image = true;
    d.objects.push(b);
    for i in 0..8 {
        for k in 0..8 {
            let mut o = object(
                desc::Shape::Sphere {
                    center: DVec3::new(i as f64 * 0.5 - 1.75, -0.8, k as f64 * 0.5 - 2.5),
                    radius: 0.2,
                },
                Some(texture(
                    Color::rgbft(1.0, 0.8, 0.6, 0.7, 0.0),
                    finish(|f| f.phong = 0.5),
                )),
            );
            o.interior = Some(desc::Interior {
                ior: 1.4,
                ..desc::Interior::default()
            });
            d.objects.push(o);
        }
    }
    d.camera = look_at_camera(
        DVec3::new(0.0, 3.0, -7.0),
        DVec3::new(0.0, 0.5, 0.0),
        4.0 / 3.0,
    );
    d
}

#[test]
fn object_flags_and_many_glass_spheres_match_povray() {
    let (w, h) = (80, 60);
    let Some(reference) = povray_linear("misc", MISC_POV, w, h) else {
        return;
    };
    let (bad, worst) = compare_with_povray(&lowered(&misc_scene()), &reference, w, h, 2.0 / 255.0);
    assert!(
        bad < 0.005,
        "{:.2}% pixels differ (max {worst})",
        bad * 100.0
    );
}

/// What the scene-query comparisons compare of a hit: the primitive, and the distance, normal
/// and error bound bit for bit.
pub(crate) fn hit_key(h: &Option<crate::render::csg::Hit>) -> Option<(u32, u64, [u64; 3], u64)> {
    h.map(|h| {
        (
            h.prim,
            h.shape.t.to_bits(),
            h.shape.normal.to_array().map(f64::to_bits),
            h.shape.error.to_bits(),
        )
    })
}

/// Asserts that `geo` answers the closest-hit query and the any-hit (shadow) query along `ray`
/// exactly as `plain` (the same scene without some fast path) does: the same primitive, and the
/// distance, normal and error bound bit for bit. Returns `plain`'s closest hit and whether the
/// segment is shadowed, for the callers' coverage counts; `i` names the ray in a failure.
pub(crate) fn assert_same_answers(
    geo: &crate::render::scene::Geometry,
    plain: &crate::render::scene::Geometry,
    ray: &Ray,
    (tmin, tmax): (f64, f64),
    kind: RayKind,
    i: usize,
) -> (Option<crate::render::csg::Hit>, bool) {
    let want = plain.closest(ray, tmin, tmax, kind);
    assert_eq!(
        hit_key(&geo.closest(ray, tmin, tmax, kind)),
        hit_key(&want),
        "closest, ray {i}: {ray:?} {kind:?} ({tmin}, {tmax})"
    );
    let want_any = plain.any_shadow_hit(ray, tmin, tmax);
    assert_eq!(
        geo.any_shadow_hit(ray, tmin, tmax),
        want_any,
        "any, ray {i}: {ray:?} ({tmin}, {tmax})"
    );
    (want, want_any)
}
