//! Patterns, noise and turbulence against POV-Ray 3.7's own values.
//!
//! `tests/pattern_data/patterns.txt` holds values POV-Ray printed for the pattern functions of
//! `tests/pattern_data/patterns.pov` at fixed points (regenerate with `tools/pattern_reference.sh`).
//! Each named case is rebuilt here as the scene description the interpreter would produce for the
//! same SDL, lowered and evaluated at the same points. Run with `--nocapture` to see the maximum
//! error per case.

use std::collections::BTreeMap;

use glam::DVec3;
use whitted::color::Color;
use whitted::desc::{self, CrackleForm, PatternKind as K, Transform, Turbulence, Warp, Wave};
use whitted::pattern::{self, noise};

struct Sample {
    p: DVec3,
    values: Vec<f64>,
}

/// The reference lines of one kind: `V` pattern values, `C` colour-map colours.
fn load(prefix: &str) -> BTreeMap<String, Vec<Sample>> {
    let text = include_str!("pattern_data/patterns.txt");
    let mut cases: BTreeMap<String, Vec<Sample>> = BTreeMap::new();
    for line in text.lines().filter(|l| l.starts_with(prefix)) {
        let mut f = line.split_whitespace().skip(1);
        let name = f.next().expect("name").to_string();
        let nums: Vec<f64> = f.map(|s| s.parse().expect("number")).collect();
        let p = DVec3::new(nums[0], nums[1], nums[2]);
        cases.entry(name).or_default().push(Sample {
            p,
            values: nums[3..].to_vec(),
        });
    }
    cases
}

fn pat(kind: K) -> desc::Pattern {
    let mut p = desc::Pattern::new(kind);
    // What the interpreter does for these kinds (POV-Ray's parser default).
    if matches!(
        p.kind,
        K::Marble | K::Wood | K::Spiral1 { .. } | K::Spiral2 { .. }
    ) {
        p.wave = Wave::Triangle;
    }
    p
}

fn with(mut p: desc::Pattern, f: impl FnOnce(&mut desc::Pattern)) -> desc::Pattern {
    f(&mut p);
    p
}

fn turb(amount: DVec3, octaves: u32, omega: f64, lambda: f64) -> Turbulence {
    Turbulence {
        amount,
        octaves,
        omega,
        lambda,
    }
}

fn crackle(form: DVec3, metric: f64, offset: f64, solid: bool) -> K {
    K::Crackle(CrackleForm {
        form,
        metric,
        offset,
        solid,
    })
}

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// The scene description of each named case of patterns.pov.
fn case(name: &str) -> Option<desc::Pattern> {
    let default_crackle = || crackle(v(-1.0, 1.0, 0.0), 2.0, 0.0, false);
    let grad_x = || pat(K::Gradient(DVec3::X));
    let p = match name {
        "agate" => pat(K::Agate { turbulence: 1.0 }),
        "agate_turb" => with(pat(K::Agate { turbulence: 0.7 }), |p| {
            p.turbulence = Some(turb(DVec3::splat(0.3), 4, 0.6, 2.5))
        }),
        "boxed" => pat(K::Boxed),
        "brick" => pat(K::Brick {
            size: v(8.0, 3.0, 4.5),
            mortar: 0.5,
        }),
        "brick_sized" => pat(K::Brick {
            size: v(1.0, 0.5, 0.7),
            mortar: 0.1,
        }),
        "bozo" => pat(K::Bozo),
        "bozo_ng1" => with(pat(K::Bozo), |p| p.noise_generator = Some(1)),
        "bozo_ng3" => with(pat(K::Bozo), |p| p.noise_generator = Some(3)),
        "bumps" => pat(K::Bumps),
        "spotted" => pat(K::Spotted),
        "cells" => pat(K::Cells),
        "checker" => pat(K::Checker),
        "crackle" => pat(default_crackle()),
        "crackle_form_metric1" => pat(crackle(v(1.0, 0.0, 0.0), 1.0, 0.0, false)),
        "crackle_metric3_offset" => pat(crackle(v(0.5, 0.5, -0.2), 3.0, 0.2, false)),
        "crackle_solid" => pat(crackle(v(-1.0, 1.0, 0.0), 2.0, 0.0, true)),
        "cylindrical" => pat(K::Cylindrical),
        "dents" => pat(K::Dents),
        "gradient" => pat(K::Gradient(v(1.0, 2.0, 3.0))),
        "granite" => pat(K::Granite),
        "granite_ng1" => with(pat(K::Granite), |p| p.noise_generator = Some(1)),
        "granite_ng3" => with(pat(K::Granite), |p| p.noise_generator = Some(3)),
        "hexagon" => pat(K::Hexagon),
        "leopard" => pat(K::Leopard),
        "mandel" => pat(K::Mandel {
            iterations: 25,
            exponent: 2,
        }),
        "mandel3" => pat(K::Mandel {
            iterations: 30,
            exponent: 3,
        }),
        "mandel4" => pat(K::Mandel {
            iterations: 30,
            exponent: 4,
        }),
        "mandel5" => pat(K::Mandel {
            iterations: 20,
            exponent: 5,
        }),
        "marble" => pat(K::Marble),
        "marble_turb" => with(pat(K::Marble), |p| {
            p.turbulence = Some(Turbulence::new(DVec3::splat(0.5)))
        }),
        "onion" => pat(K::Onion),
        "planar" => pat(K::Planar),
        "quilted" => pat(K::Quilted {
            control0: 1.0,
            control1: 1.0,
        }),
        "quilted_controls" => pat(K::Quilted {
            control0: 0.3,
            control1: 0.8,
        }),
        "radial" => pat(K::Radial),
        "ripples" => pat(K::Ripples),
        "ripples_freq" => with(pat(K::Ripples), |p| {
            p.frequency = 3.0;
            p.phase = 0.2;
        }),
        "spherical" => pat(K::Spherical),
        "spiral1" => pat(K::Spiral1 { arms: 3.0 }),
        "spiral2_turb" => with(pat(K::Spiral2 { arms: 5.0 }), |p| {
            p.turbulence = Some(Turbulence::new(DVec3::splat(0.2)))
        }),
        "square" => pat(K::Square),
        "triangular" => pat(K::Triangular),
        "waves" => pat(K::Waves),
        "waves_freq" => with(pat(K::Waves), |p| {
            p.frequency = 2.0;
            p.phase = 0.1;
        }),
        "wood" => pat(K::Wood),
        "wood_turb" => with(pat(K::Wood), |p| {
            p.turbulence = Some(Turbulence::new(v(0.1, 0.2, 0.0)))
        }),
        "wrinkles" => pat(K::Wrinkles),
        "agate_ng1" => with(pat(K::Agate { turbulence: 1.0 }), |p| {
            p.noise_generator = Some(1)
        }),
        "agate_ng3" => with(pat(K::Agate { turbulence: 1.0 }), |p| {
            p.noise_generator = Some(3)
        }),
        "marble_turb_ng3" => with(pat(K::Marble), |p| {
            p.turbulence = Some(Turbulence::new(DVec3::splat(0.6)));
            p.noise_generator = Some(3);
        }),
        "spiral1_turb_ng1" => with(pat(K::Spiral1 { arms: 2.0 }), |p| {
            p.turbulence = Some(Turbulence::new(DVec3::splat(0.4)));
            p.noise_generator = Some(1);
        }),
        "wrinkles_ng1" => with(pat(K::Wrinkles), |p| p.noise_generator = Some(1)),
        "wrinkles_ng3" => with(pat(K::Wrinkles), |p| p.noise_generator = Some(3)),
        "dents_ng1" => with(pat(K::Dents), |p| p.noise_generator = Some(1)),
        "crackle_solid_ng3" => with(pat(crackle(v(-1.0, 1.0, 0.0), 2.0, 0.0, true)), |p| {
            p.noise_generator = Some(3)
        }),
        "warp_turb_ng3" => with(pat(K::Bozo), |p| {
            p.warps = vec![Warp::Turbulence(Turbulence::new(DVec3::splat(0.5)))];
            p.noise_generator = Some(3);
        }),
        "function" => {
            use std::sync::Arc;
            use whitted::desc::FnExpr as E;
            use whitted::syntax::ast::BinOp;
            let b = |op, l, r| E::Binary(op, Box::new(l), Box::new(r));
            let body = b(
                BinOp::Sub,
                b(
                    BinOp::Add,
                    b(BinOp::Mul, E::Param(0), E::Const(0.3)),
                    b(
                        BinOp::Mul,
                        b(BinOp::Mul, E::Param(1), E::Param(1)),
                        E::Const(0.1),
                    ),
                ),
                b(BinOp::Mul, E::Param(2), E::Const(0.2)),
            );
            pat(K::Function(Arc::new(desc::FunctionRef { body })))
        }
        "wave_sine" => with(grad_x(), |p| p.wave = Wave::Sine),
        "wave_triangle" => with(grad_x(), |p| p.wave = Wave::Triangle),
        "wave_scallop" => with(grad_x(), |p| p.wave = Wave::Scallop),
        "wave_cubic" => with(grad_x(), |p| p.wave = Wave::Cubic),
        "wave_poly" => with(grad_x(), |p| p.wave = Wave::Poly(2.5)),
        "freq_phase" => with(grad_x(), |p| {
            p.frequency = 2.3;
            p.phase = 0.37;
        }),
        "freq_negative" => with(grad_x(), |p| p.frequency = -1.5),
        "bozo_freq_sine" => with(pat(K::Bozo), |p| {
            p.frequency = 3.0;
            p.wave = Wave::Sine;
        }),
        "turb_classic" => with(pat(K::Bozo), |p| {
            p.turbulence = Some(turb(v(0.3, 0.5, 0.7), 3, 0.7, 2.2))
        }),
        "transforms" => with(pat(K::Bozo), |p| {
            p.warps = vec![
                Warp::Transform(Transform::scale(DVec3::splat(2.0))),
                Warp::Transform(Transform::rotate(v(10.0, 20.0, 30.0))),
                Warp::Transform(Transform::translate(v(1.0, 2.0, 3.0))),
            ]
        }),
        "turb_then_scale" => with(pat(K::Bozo), |p| {
            p.turbulence = Some(Turbulence::new(DVec3::splat(0.4)));
            p.warps = vec![Warp::Transform(Transform::scale(DVec3::splat(3.0)))];
        }),
        "warp_turb_order" => with(grad_x(), |p| {
            p.warps = vec![
                Warp::Transform(Transform::scale(DVec3::splat(2.0))),
                Warp::Turbulence(Turbulence::new(DVec3::splat(0.3))),
                Warp::Transform(Transform::translate(DVec3::splat(1.0))),
            ]
        }),
        "warp_turb" => with(pat(K::Bozo), |p| {
            p.warps = vec![Warp::Turbulence(turb(v(0.5, 0.2, 0.1), 4, 0.4, 3.0))]
        }),
        "warp_repeat" => with(grad_x(), |p| {
            p.warps = vec![Warp::Repeat {
                direction: v(0.7, 0.0, 0.0),
                offset: v(0.0, 0.3, 0.0),
                flip: DVec3::X,
            }]
        }),
        "warp_repeat_flip" => with(pat(K::Gradient(v(1.0, 1.0, 0.0))), |p| {
            p.warps = vec![Warp::Repeat {
                direction: v(0.0, 1.3, 0.0),
                offset: DVec3::ZERO,
                flip: v(1.0, 0.0, 1.0),
            }]
        }),
        "warp_black_hole" => with(pat(K::Bozo), |p| {
            p.warps = vec![Warp::BlackHole {
                center: v(0.5, 0.2, 0.0),
                radius: 2.0,
                strength: 1.5,
                falloff: 3.0,
                inverse: false,
                repeat: None,
                turbulence: None,
            }]
        }),
        "warp_black_hole_inverse" => with(pat(K::Bozo), |p| {
            p.warps = vec![Warp::BlackHole {
                center: DVec3::ZERO,
                radius: 1.2,
                strength: 1.0,
                falloff: 2.0,
                inverse: true,
                repeat: None,
                turbulence: None,
            }]
        }),
        "warp_black_hole_repeat" => with(pat(K::Bozo), |p| {
            p.warps = vec![Warp::BlackHole {
                center: v(0.2, 0.0, 0.0),
                radius: 0.8,
                strength: 1.0,
                falloff: 2.0,
                inverse: false,
                repeat: Some(DVec3::splat(2.0)),
                turbulence: Some(DVec3::splat(0.3)),
            }]
        }),
        "warp_cylindrical" => with(pat(K::Checker), |p| {
            p.warps = vec![Warp::Cylindrical {
                orientation: DVec3::Z,
                dist_exp: 0.0,
            }]
        }),
        "warp_cylindrical_y" => with(pat(K::Checker), |p| {
            p.warps = vec![Warp::Cylindrical {
                orientation: DVec3::Y,
                dist_exp: 1.0,
            }]
        }),
        "warp_spherical" => with(pat(K::Gradient(DVec3::ONE)), |p| {
            p.warps = vec![Warp::Spherical {
                orientation: v(1.0, 1.0, 0.0),
                dist_exp: 0.5,
            }]
        }),
        "warp_toroidal" => with(pat(K::Gradient(v(1.0, 2.0, 3.0))), |p| {
            p.warps = vec![Warp::Toroidal {
                orientation: DVec3::Z,
                dist_exp: 0.5,
                major_radius: 2.0,
            }]
        }),
        "warp_planar" => with(pat(K::Gradient(v(1.0, 2.0, 3.0))), |p| {
            p.warps = vec![Warp::Planar {
                orientation: DVec3::Y,
                offset: 0.3,
            }]
        }),
        _ => return None,
    };
    Some(p)
}

/// Absolute tolerance on values in about [0, 1]: POV-Ray's results are double precision, our
/// arithmetic follows its order of operations, so only transform composition rounds differently.
const TOLERANCE: f64 = 1e-9;

#[test]
fn patterns_match_povray() {
    let cases = load("V ");
    assert!(cases.len() > 70, "reference data missing cases");
    let mut failures = Vec::new();
    let mut report = Vec::new();
    for (name, samples) in &cases {
        let eval: Box<dyn Fn(DVec3) -> Vec<f64>> = match name.as_str() {
            "noise1" => Box::new(|p| vec![noise::noise(p, 1)]),
            "noise2" => Box::new(|p| vec![noise::noise(p, 2)]),
            "noise3" => Box::new(|p| vec![noise::noise(p, 3)]),
            "dnoise" => Box::new(|p| noise::vturbulence(2.0, 0.5, 1.0, p).to_array().to_vec()),
            "dturb" => Box::new(|p| noise::vturbulence(2.0, 0.5, 6.0, p).to_array().to_vec()),
            "dturb_params" => {
                Box::new(|p| noise::vturbulence(2.3, 0.6, 4.0, p).to_array().to_vec())
            }
            _ => {
                let Some(d) = case(name) else {
                    failures.push(format!(
                        "{name}: no scene description for this reference case"
                    ));
                    continue;
                };
                let lowered = pattern::lower(&d, 2, 10).unwrap_or_else(|e| panic!("{name}: {e:?}"));
                Box::new(move |p| vec![lowered.value(p)])
            }
        };
        let mut max_err: f64 = 0.0;
        let mut worst = None;
        for s in samples {
            let got = eval(s.p);
            for (g, want) in got.iter().zip(&s.values) {
                let err = (g - want).abs();
                if err.is_nan() || err > max_err {
                    max_err = err;
                    worst = Some((s.p, *g, *want));
                }
            }
        }
        report.push(format!(
            "{name:28} max error {max_err:.3e} over {} points",
            samples.len()
        ));
        if max_err.is_nan() || max_err > TOLERANCE {
            let (p, g, w) = worst.expect("a sample");
            failures.push(format!(
                "{name}: max error {max_err:.3e} at {p:?}: got {g}, POV-Ray {w}"
            ));
        }
    }
    println!("{}", report.join("\n"));
    assert!(
        failures.is_empty(),
        "{} cases differ from POV-Ray:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The pigment of each colour-map case of patterns.pov: its pattern and the map the renderer
/// would use (the default map when the pigment gives none).
fn map_case(name: &str) -> Option<(desc::Pattern, desc::ColorMap)> {
    let default = |k: K| {
        let m = pattern::default_color_map(&k);
        (pat(k), m)
    };
    Some(match name {
        "map_default_gradient" => default(K::Gradient(DVec3::X)),
        "map_default_bozo" => default(K::Bozo),
        "map_default_wood" => default(K::Wood),
        "map_default_marble" => default(K::Marble),
        "map_default_agate" => default(K::Agate { turbulence: 1.0 }),
        "map_default_radial" => default(K::Radial),
        "map_default_mandel" => default(K::Mandel {
            iterations: 25,
            exponent: 2,
        }),
        "map_default_brick" => default(K::Brick {
            size: v(8.0, 3.0, 4.5),
            mortar: 0.5,
        }),
        "map_default_checker" => default(K::Checker),
        "map_default_hexagon" => default(K::Hexagon),
        "map_default_square" => default(K::Square),
        "map_default_triangular" => default(K::Triangular),
        "map_custom" => (
            pat(K::Gradient(DVec3::X)),
            desc::ColorMap {
                entries: vec![
                    (0.1, Color::rgbft(0.2, 0.4, 0.6, 0.1, 0.3)),
                    (0.25, Color::rgb(1.0, 1.0, 1.0)),
                    (0.25, Color::rgbft(1.0, 0.0, 0.0, 0.5, 0.0)),
                    (0.8, Color::rgbft(0.0, 0.3, 1.0, 0.0, 0.7)),
                ],
            },
        ),
        "map_single" => (
            pat(K::Gradient(DVec3::Y)),
            desc::ColorMap {
                entries: vec![(0.3, Color::rgb(1.0, 0.5, 0.0))],
            },
        ),
        _ => return None,
    })
}

/// POV-Ray keeps colours in single precision: its colours carry f32 rounding of the map entries
/// and of the interpolation.
const COLOR_TOLERANCE: f64 = 1e-6;

#[test]
fn color_maps_match_povray() {
    let cases = load("C ");
    assert!(cases.len() >= 14, "reference colour data missing cases");
    let mut failures = Vec::new();
    for (name, samples) in &cases {
        let Some((d, map)) = map_case(name) else {
            failures.push(format!(
                "{name}: no scene description for this reference case"
            ));
            continue;
        };
        let lowered = pattern::lower(&d, 2, 10).unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let mut max_err: f64 = 0.0;
        let mut worst = None;
        for s in samples {
            let got = pattern::color_map_lookup(&map, lowered.value(s.p)).to_array();
            for (g, want) in got.iter().zip(&s.values) {
                let err = (g - want).abs();
                if err.is_nan() || err > max_err {
                    max_err = err;
                    worst = Some((s.p, got, s.values.clone()));
                }
            }
        }
        println!(
            "{name:28} max error {max_err:.3e} over {} points",
            samples.len()
        );
        if max_err.is_nan() || max_err > COLOR_TOLERANCE {
            let (p, g, w) = worst.expect("a sample");
            failures.push(format!(
                "{name}: max error {max_err:.3e} at {p:?}: got {g:?}, POV-Ray {w:?}"
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} colour maps differ from POV-Ray:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
