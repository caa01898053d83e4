//! Bump normals against POV-Ray 3.7's renders.
//!
//! `tests/pattern_data/normal_<case>.png` are linear 16-bit renders of `normals.pov` (made by
//! `tools/pattern_reference.sh`): a white plane with normal −z, seen by an orthographic camera
//! (6×6 window, 24×24 pixels, no anti-aliasing) and lit by three parallel lights with pure diffuse
//! shading, so that the red, green and blue channels of a pixel are N·L for L = −z, (x−z)/√2 and
//! (y−z)/√2. The test recovers POV-Ray's perturbed normal N at each pixel centre and compares it with
//! `normal_perturbation` at the same point.

use glam::DVec3;
use whitted::desc::{self, PatternKind as K, Transform, Turbulence, Wave};
use whitted::pattern::{self, DEFAULT_ACCURACY};

const SIZE: u32 = 24;
const WINDOW: f64 = 6.0;

/// (case, pattern, amount, accuracy) as written in normals.pov.
fn cases() -> Vec<(u32, &'static str, desc::Pattern, f64, f64)> {
    let p = desc::Pattern::new;
    let with = |mut d: desc::Pattern, f: &dyn Fn(&mut desc::Pattern)| {
        f(&mut d);
        d
    };
    let acc = DEFAULT_ACCURACY;
    vec![
        (0, "bumps", p(K::Bumps), 0.5, acc),
        (1, "dents", p(K::Dents), 0.8, acc),
        (2, "wrinkles", p(K::Wrinkles), 0.6, acc),
        (3, "ripples", p(K::Ripples), 0.5, acc),
        (
            4,
            "waves frequency 2",
            with(p(K::Waves), &|d| d.frequency = 2.0),
            0.5,
            acc,
        ),
        (
            5,
            "quilted scale 0.7",
            with(
                p(K::Quilted {
                    control0: 1.0,
                    control1: 1.0,
                }),
                &|d| d.warps = vec![desc::Warp::Transform(Transform::scale(DVec3::splat(0.7)))],
            ),
            0.5,
            acc,
        ),
        (6, "granite (sampled)", p(K::Granite), 0.3, acc),
        (
            7,
            "bozo scale 0.5 (sampled)",
            with(p(K::Bozo), &|d| {
                d.warps = vec![desc::Warp::Transform(Transform::scale(DVec3::splat(0.5)))]
            }),
            0.7,
            acc,
        ),
        (
            8,
            "marble turbulence 0.3 (sampled)",
            with(p(K::Marble), &|d| {
                d.wave = Wave::Triangle;
                d.turbulence = Some(Turbulence::new(DVec3::splat(0.3)));
            }),
            0.5,
            acc,
        ),
        (9, "onion accuracy 0.05 (sampled)", p(K::Onion), 0.4, 0.05),
        (
            10,
            "bumps scale <1,2,1> rotate z*30",
            with(p(K::Bumps), &|d| {
                d.warps = vec![
                    desc::Warp::Transform(Transform::scale(DVec3::new(1.0, 2.0, 1.0))),
                    desc::Warp::Transform(Transform::rotate(DVec3::new(0.0, 0.0, 30.0))),
                ]
            }),
            0.5,
            acc,
        ),
        (
            11,
            "gradient x sine_wave frequency 1.5 (sampled)",
            with(p(K::Gradient(DVec3::X)), &|d| {
                d.wave = Wave::Sine;
                d.frequency = 1.5;
            }),
            0.6,
            acc,
        ),
    ]
}

/// Half a 16-bit step in each N·L channel, amplified by the reconstruction (`√2·g − r` gives up to
/// (1 + √2) half steps = 1.8e-5), plus a little for POV-Ray's single-precision colour arithmetic.
const TOLERANCE: f64 = 2.5e-5;

#[test]
fn normals_match_povray() {
    let s2 = 2f64.sqrt();
    let mut failures = Vec::new();
    for (case, name, d, amount, accuracy) in cases() {
        let path = format!(
            "{}/tests/pattern_data/normal_{case}.png",
            env!("CARGO_MANIFEST_DIR")
        );
        let img = image::open(&path)
            .unwrap_or_else(|e| panic!("{path}: {e}"))
            .to_rgb16();
        assert_eq!(img.dimensions(), (SIZE, SIZE));
        let lowered = pattern::lower(&d, 2, 10).expect("lowering");
        let mut max_err: f64 = 0.0;
        let mut used = 0;
        for j in 0..SIZE {
            for i in 0..SIZE {
                let px = img.get_pixel(i, j).0.map(|c| c as f64 / 65535.0);
                // A clamped channel (N·L ≤ 0 or ≥ 1) carries no information.
                if px.iter().any(|c| *c <= 1e-3 || *c >= 1.0 - 1e-3) {
                    continue;
                }
                let pov = DVec3::new(s2 * px[1] - px[0], s2 * px[2] - px[0], -px[0]);
                let x = ((i as f64 + 0.5) / SIZE as f64 - 0.5) * WINDOW;
                let y = (0.5 - (j as f64 + 0.5) / SIZE as f64) * WINDOW;
                let ours = pattern::normal_perturbation(
                    &lowered,
                    DVec3::new(x, y, 0.0),
                    -DVec3::Z,
                    amount,
                    accuracy,
                    None,
                );
                max_err = max_err.max((ours - pov).abs().max_element());
                used += 1;
            }
        }
        println!("normal {case:2} {name:45} max error {max_err:.2e} over {used} pixels");
        if used < (SIZE * SIZE / 4) as usize || max_err.is_nan() || max_err > TOLERANCE {
            failures.push(format!(
                "normal case {case} ({name}): max error {max_err:.2e} over {used} pixels"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
