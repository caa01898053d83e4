//! "Pay only for what a scene uses": a plain scene rendered with the feature flags the lowering
//! computed against the same scene with every flag forced on.
//!
//! The lowering records in `Scene::features` which features the scene uses (transparency,
//! reflection, refraction, interior fade, fog, CSG, area lights, varying textures, highlights);
//! the tracer tests one flag before entering a feature's per-ray work. The plain scene (opaque
//! single-colour spheres on a plane, one point light) uses none of them, so with the computed
//! flags it skips every such path. Forcing the flags on makes the tracer run those paths' set-up
//! and checks for a scene that does not need them: the difference between the two is what the
//! feature support would cost the plain scene without the flags, and with them the plain scene
//! pays one predictable branch per feature. The two images must be identical (a forced-on flag
//! only enables work that finds nothing to do); the bench checks that before timing.
//!
//! `cargo bench --bench features` (divan, wall time; one render thread). With `FEATURES_CPU=1`
//! it prints CPU-time medians of the rendering thread instead (for a machine shared with other
//! jobs), the figures quoted in the report.

use std::sync::LazyLock;

use divan::{Bencher, black_box};
use whitted::diagnostics::SourceMap;
use whitted::render::scene::Features;
use whitted::render::{self, RenderOptions, Scene};

const W: u32 = 160;
const H: u32 = 120;

const PLAIN: &str = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n\
camera { location <0, 12, -24> look_at <0, 0, 0> angle 50 right x*4/3 }\n\
light_source { <-20, 40, -30> color rgb 1 }\n\
background { color rgb <0.2, 0.3, 0.4> }\n\
plane { y, -0.5 pigment { color rgb 0.6 } }\n\
#declare R = seed(3);\n\
#for (I, 0, 19) #for (J, 0, 19)\n\
 sphere { <I - 9.5, rand(R), J - 9.5>, 0.45 pigment { color rgb <rand(R), rand(R), rand(R)> } }\n\
#end #end\n";

fn lowered() -> Scene {
    let mut sources = SourceMap::new();
    let id = sources.add("plain.pov", PLAIN);
    let out = whitted::eval::evaluate(&mut sources, id, &whitted::eval::EvalOptions::default());
    let desc = out.scene.expect("the plain scene evaluates");
    let (scene, _) = whitted::lower::lower(&desc, &whitted::lower::LowerOptions::default());
    scene.expect("the plain scene lowers")
}

static AS_LOWERED: LazyLock<Scene> = LazyLock::new(lowered);

static ALL_ON: LazyLock<Scene> = LazyLock::new(|| {
    let mut s = lowered();
    s.features = Features {
        transparency: true,
        reflection: true,
        refraction: true,
        interior_fade: true,
        fog: true,
        csg: true,
        area_lights: true,
        varying_textures: true,
        highlights: true,
        // Flags added later stay as lowered.
        ..s.features
    };
    s
});

fn options() -> RenderOptions {
    RenderOptions {
        threads: Some(1),
        ..RenderOptions::new(W, H)
    }
}

fn render_pixels(scene: &Scene) -> Vec<[f32; 4]> {
    render::render(scene, &options()).pixels
}

fn main() {
    let (a, b) = (render_pixels(&AS_LOWERED), render_pixels(&ALL_ON));
    assert_eq!(
        a, b,
        "forcing the feature flags on must not change the image"
    );
    println!("features as lowered: {:?}", AS_LOWERED.features);
    if std::env::var_os("FEATURES_CPU").is_some() {
        let t_lowered = cpu_median(|| render_pixels(&AS_LOWERED).len());
        let t_on = cpu_median(|| render_pixels(&ALL_ON).len());
        let px = (W * H) as f64;
        println!(
            "plain scene {W}x{H}, one thread: flags as lowered {:.0} ns/pixel, all forced on {:.0} \
             ns/pixel ({:+.1}%)",
            t_lowered / px,
            t_on / px,
            100.0 * (t_on / t_lowered - 1.0)
        );
        return;
    }
    divan::main();
}

/// CPU nanoseconds of the whole process (user + system, Linux /proc): the render runs on one
/// worker thread, and unlike wall time this is not inflated by other jobs on the machine.
fn process_cpu_ns() -> u64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the command name (which is in parentheses): utime is the 12th, stime the 13th.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    // Index by position: the first field (the state) is a letter, so parsing must not drop it.
    let f: Vec<u64> = rest
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0))
        .collect();
    let ticks = f.get(11).copied().unwrap_or(0) + f.get(12).copied().unwrap_or(0);
    // Linux reports in clock ticks of 1/100 s on every architecture this runs on.
    ticks * 10_000_000
}

/// Renders per CPU-time sample: the clock ticks are 10 ms and one render takes a few, so each
/// sample times this many renders (and reports the time of one).
const REPS: u32 = 50;

/// The median over 7 samples of the CPU time of `f`.
fn cpu_median(mut f: impl FnMut() -> usize) -> f64 {
    let mut v: Vec<f64> = (0..7)
        .map(|_| {
            let t = process_cpu_ns();
            for _ in 0..REPS {
                black_box(f());
            }
            (process_cpu_ns() - t) as f64 / f64::from(REPS)
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[3]
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn plain_flags_as_lowered(bencher: Bencher) {
    bencher.bench(|| render_pixels(black_box(&AS_LOWERED)));
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn plain_flags_all_on(bencher: Bencher) {
    bencher.bench(|| render_pixels(black_box(&ALL_ON)));
}
