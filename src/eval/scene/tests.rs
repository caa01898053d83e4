//! Scene-description tests: small scenes built as ASTs (independent of the grammar) and evaluated
//! end to end through the interpreter; the assertions are on the resulting [`SceneDesc`].

use std::sync::Arc;

use glam::DVec3;

use crate::color::Color;
use crate::desc::{
    LightKind, NormalKind, PatternKind, PigmentKind, SceneDesc, Shape, TextureLayer,
};
use crate::diagnostics::{Diagnostic, FileId, SourceMap, Span};
use crate::eval::EvalOptions;
use crate::eval::interp::Interp;
use crate::syntax::ast::{self, Block, Body, ColorKind, Expr, ExprKind, Item, ItemKind};

const S: Span = Span {
    file: FileId(0),
    start: 0,
    end: 0,
};

fn ex(kind: ExprKind) -> Expr {
    Expr { kind, span: S }
}
fn n(v: f64) -> Item {
    e(num(v))
}
fn num(v: f64) -> Expr {
    ex(ExprKind::Number(v))
}
fn e(x: Expr) -> Item {
    Item {
        kind: ItemKind::Expr(x),
        span: S,
    }
}
fn v3(a: f64, b: f64, c: f64) -> Item {
    e(ex(ExprKind::Vector(vec![num(a), num(b), num(c)])))
}
fn id(name: &str) -> Item {
    e(ex(ExprKind::Ident(ast::Name::from(name))))
}
fn rgb(a: f64, b: f64, c: f64) -> Item {
    e(ex(ExprKind::Color(
        ColorKind::Rgb,
        Box::new(ex(ExprKind::Vector(vec![num(a), num(b), num(c)]))),
    )))
}
fn rgbt(a: f64, b: f64, c: f64, t: f64) -> Item {
    e(ex(ExprKind::Color(
        ColorKind::Rgbt,
        Box::new(ex(ExprKind::Vector(vec![num(a), num(b), num(c), num(t)]))),
    )))
}
fn kw(k: &'static str) -> Item {
    Item {
        kind: ItemKind::Keyword(k),
        span: S,
    }
}
fn blk(k: &'static str, items: Vec<Item>) -> Item {
    Item {
        kind: ItemKind::Block(Block {
            keyword: k,
            keyword_span: S,
            dims: vec![],
            params: vec![],
            body: Some(Body::Items(items)),
        }),
        span: S,
    }
}
fn entry(items: Vec<Item>) -> Item {
    Item {
        kind: ItemKind::Entry(items),
        span: S,
    }
}
fn declare(name: &str, value: Item) -> Item {
    Item {
        kind: ItemKind::Directive(ast::Directive::Declare {
            local: false,
            target: ast::LValue {
                name: ast::Name::from(name),
                indices: vec![],
                span: S,
            },
            value: vec![value],
        }),
        span: S,
    }
}
fn default(items: Vec<Item>) -> Item {
    Item {
        kind: ItemKind::Directive(ast::Directive::Default(items)),
        span: S,
    }
}
fn sphere(extra: Vec<Item>) -> Item {
    let mut items = vec![v3(0.0, 0.0, 0.0), n(1.0)];
    items.extend(extra);
    blk("sphere", items)
}

/// Evaluates top-level items; returns the scene (or panics with the error) and the diagnostics.
fn eval(items: Vec<Item>) -> (SceneDesc, Vec<Diagnostic>) {
    try_eval(items).unwrap_or_else(|d| panic!("evaluation failed: {d:?}"))
}

fn try_eval(items: Vec<Item>) -> Result<(SceneDesc, Vec<Diagnostic>), Diagnostic> {
    let mut sources = SourceMap::new();
    let main = sources.add("test.pov", "");
    let arena = typed_arena::Arena::new();
    let options = EvalOptions::default();
    let file: &ast::File = arena.alloc(ast::File { id: main, items });
    let mut ip = Interp::new(&mut sources, &arena, &options, main);
    let r = ip
        .run_top_level(&file.items)
        .and_then(|()| super::finish(&mut ip));
    match r {
        Ok(d) => Ok((d, std::mem::take(&mut ip.diagnostics))),
        Err(d) => Err(*d.0),
    }
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-9
}

fn solid(o: &crate::desc::Object) -> Color {
    let TextureLayer::Plain(p) = &o.texture.as_ref().unwrap().layers.last().unwrap() else {
        panic!()
    };
    let PigmentKind::Solid(c) = p.pigment.kind else {
        panic!("{:?}", p.pigment.kind)
    };
    c
}

#[test]
fn camera_look_at_angle_and_transforms() {
    // camera { location <0,0,-5> look_at 0 angle 60 rotate y*90 }: angle applies before look_at.
    let (d, _) = eval(vec![blk(
        "camera",
        vec![
            kw("location"),
            v3(0.0, 0.0, -5.0),
            kw("look_at"),
            v3(0.0, 0.0, 0.0),
            kw("angle"),
            n(60.0),
            kw("rotate"),
            v3(0.0, 90.0, 0.0),
        ],
    )]);
    let len = 1.33 / (2.0 * 30f64.to_radians().tan());
    assert!(close(d.camera.location, DVec3::new(-5.0, 0.0, 0.0)));
    assert!(close(d.camera.direction, DVec3::X * len));
    assert!(close(d.camera.up, DVec3::Y));
    assert!((d.camera.focal_distance - len).abs() < 1e-12);
}

#[test]
fn only_the_last_camera_counts() {
    let (d, diags) = eval(vec![
        blk("camera", vec![kw("location"), v3(1.0, 2.0, 3.0)]),
        blk("camera", vec![kw("location"), v3(0.0, 1.0, 0.0)]),
    ]);
    assert_eq!(d.camera.location, DVec3::Y);
    assert!(
        diags
            .iter()
            .any(|d| d.message.contains("more than one camera"))
    );
}

#[test]
fn declared_camera_takes_only_transforms() {
    let (d, _) = eval(vec![
        declare(
            "C",
            blk(
                "camera",
                vec![
                    kw("location"),
                    v3(0.0, 0.0, -5.0),
                    kw("look_at"),
                    v3(0.0, 0.0, 0.0),
                ],
            ),
        ),
        blk("camera", vec![id("C"), kw("translate"), v3(1.0, 0.0, 0.0)]),
    ]);
    assert!(close(d.camera.location, DVec3::new(1.0, 0.0, -5.0)));
    assert!(
        try_eval(vec![
            declare("C", blk("camera", vec![])),
            blk("camera", vec![id("C"), kw("location"), v3(0.0, 0.0, 0.0)]),
        ])
        .is_err()
    );
}

#[test]
fn spotlight_defaults_fade_and_colour() {
    let (d, diags) = eval(vec![
        blk(
            "light_source",
            vec![
                v3(0.0, 10.0, 0.0),
                n(1.0),
                kw("radius"),
                n(5.0),
                kw("spotlight"),
                kw("fade_distance"),
                n(5.0),
                kw("fade_power"),
                n(2.0),
            ],
        ),
        blk("light_source", vec![v3(1.0, 2.0, 3.0)]),
    ]);
    let l = &d.lights[0];
    assert_eq!(l.kind, LightKind::Spot);
    // `spotlight` resets radius/falloff to its defaults (POV-Ray sets them when the type is read).
    assert_eq!((l.radius, l.falloff, l.tightness), (30.0, 45.0, 0.0));
    assert_eq!(l.color, DVec3::ONE);
    assert_eq!((l.fade_distance, l.fade_power), (5.0, 2.0));
    assert_eq!(l.point_at, DVec3::Z);
    // A light without a colour is black, with a warning.
    assert_eq!(d.lights[1].color, DVec3::ZERO);
    assert!(diags.iter().any(|d| d.message.contains("without a colour")));
}

#[test]
fn area_light_defaults_and_looks_like() {
    let (d, _) = eval(vec![blk(
        "light_source",
        vec![
            v3(0.0, 5.0, 0.0),
            rgb(1.0, 1.0, 1.0),
            kw("area_light"),
            v3(1.0, 0.0, 0.0),
            v3(0.0, 0.0, 1.0),
            n(3.0),
            n(3.0),
            kw("jitter"),
            blk("looks_like", vec![sphere(vec![])]),
            kw("translate"),
            v3(1.0, 0.0, 0.0),
        ],
    )]);
    let l = &d.lights[0];
    let a = l.area.as_ref().unwrap();
    assert_eq!((a.size1, a.size2, a.adaptive, a.jitter), (3, 3, 100, true));
    assert_eq!(l.location, DVec3::new(1.0, 5.0, 0.0));
    let o = l.looks_like.as_ref().unwrap();
    assert!(close(
        o.transform.point(DVec3::ZERO),
        DVec3::new(1.0, 5.0, 0.0)
    ));
}

#[test]
fn texture_layers_are_bottom_first_and_transforms_move_earlier_textures() {
    let (d, _) = eval(vec![sphere(vec![
        blk("texture", vec![blk("pigment", vec![rgb(1.0, 0.0, 0.0)])]),
        kw("translate"),
        v3(1.0, 0.0, 0.0),
        blk(
            "texture",
            vec![blk("pigment", vec![rgbt(0.0, 0.0, 1.0, 0.5)])],
        ),
    ])]);
    let o = &d.objects[0];
    let layers = &o.texture.as_ref().unwrap().layers;
    assert_eq!(layers.len(), 2);
    let (TextureLayer::Plain(bottom), TextureLayer::Plain(top)) = (&layers[0], &layers[1]) else {
        panic!()
    };
    assert_eq!(
        bottom.pigment.kind,
        PigmentKind::Solid(Color::rgb(1.0, 0.0, 0.0))
    );
    assert_eq!(
        top.pigment.kind,
        PigmentKind::Solid(Color::rgbft(0.0, 0.0, 1.0, 0.0, 0.5))
    );
    // The translate moved the first texture, not the second.
    assert_eq!(bottom.pigment.transform.get().point(DVec3::ZERO), DVec3::X);
    assert_eq!(top.pigment.transform.get().point(DVec3::ZERO), DVec3::ZERO);
    assert_eq!(o.transform.point(DVec3::ZERO), DVec3::X);
}

#[test]
fn pigment_in_object_edits_a_copy_of_the_default_texture() {
    let (d, _) = eval(vec![
        default(vec![blk("finish", vec![kw("ambient"), n(1.0)])]),
        sphere(vec![blk("pigment", vec![kw("color"), n(0.5)])]),
        sphere(vec![]),
    ]);
    let o = &d.objects[0];
    let TextureLayer::Plain(p) = &o.texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    // `color 0.5` is promoted to all five components.
    assert_eq!(p.pigment.kind, PigmentKind::Solid(Color::splat5(0.5)));
    assert_eq!(p.finish.ambient, DVec3::ONE);
    // The untextured sphere gets the default texture: black, ambient 1.
    assert_eq!(solid(&d.objects[1]), Color::BLACK);
}

#[test]
fn default_texture_is_attached_when_a_declared_object_is_placed() {
    let (d, _) = eval(vec![
        declare("S", sphere(vec![])),
        default(vec![blk("pigment", vec![rgb(0.0, 1.0, 0.0)])]),
        blk("object", vec![id("S")]),
    ]);
    assert_eq!(solid(&d.objects[0]), Color::rgb(0.0, 1.0, 0.0));
}

#[test]
fn csg_children_without_texture_inherit() {
    let (d, _) = eval(vec![blk(
        "union",
        vec![
            sphere(vec![]),
            sphere(vec![blk("pigment", vec![rgb(0.2, 0.2, 0.2)])]),
            blk("light_source", vec![v3(0.0, 0.0, 0.0), n(1.0)]),
            blk("pigment", vec![rgb(1.0, 0.0, 0.0)]),
            kw("translate"),
            v3(0.0, 3.0, 0.0),
        ],
    )]);
    let o = &d.objects[0];
    let Shape::Csg { children, .. } = &o.shape else {
        panic!()
    };
    assert_eq!(children.len(), 2);
    assert!(children[0].texture.is_none());
    assert!(children[1].texture.is_some());
    assert_eq!(solid(o), Color::rgb(1.0, 0.0, 0.0));
    assert_eq!(
        children[0].transform.point(DVec3::ZERO),
        DVec3::new(0.0, 3.0, 0.0)
    );
    // The light inside the union is a global light, moved with the union.
    assert_eq!(d.lights.len(), 1);
    assert_eq!(d.lights[0].location, DVec3::new(0.0, 3.0, 0.0));
}

#[test]
fn declared_union_with_light_keeps_it() {
    let (d, _) = eval(vec![
        declare(
            "U",
            blk(
                "union",
                vec![
                    sphere(vec![]),
                    blk("light_source", vec![v3(0.0, 0.0, 0.0), n(1.0)]),
                ],
            ),
        ),
        blk("object", vec![id("U"), kw("translate"), v3(2.0, 0.0, 0.0)]),
        blk("object", vec![id("U")]),
    ]);
    assert_eq!(d.lights.len(), 2);
    assert_eq!(d.lights[0].location, DVec3::X * 2.0);
    assert_eq!(d.lights[1].location, DVec3::ZERO);
}

#[test]
fn mesh2_declared_once_is_shared() {
    let mesh = blk(
        "mesh2",
        vec![
            blk(
                "vertex_vectors",
                vec![
                    n(3.0),
                    v3(0.0, 0.0, 0.0),
                    v3(1.0, 0.0, 0.0),
                    v3(0.0, 1.0, 0.0),
                ],
            ),
            blk("face_indices", vec![n(1.0), v3(0.0, 1.0, 2.0)]),
        ],
    );
    let (d, _) = eval(vec![
        declare("M", mesh),
        blk("object", vec![id("M")]),
        blk("object", vec![id("M"), kw("translate"), v3(1.0, 0.0, 0.0)]),
    ]);
    let (Shape::Mesh(a), Shape::Mesh(b)) = (&d.objects[0].shape, &d.objects[1].shape) else {
        panic!()
    };
    assert!(Arc::ptr_eq(a, b));
    assert_eq!(a.triangle_count(), 1);
}

#[test]
fn shapes_are_normalized() {
    let (d, _) = eval(vec![
        blk("plane", vec![v3(0.0, 2.0, 0.0), n(1.0)]),
        blk("box", vec![v3(1.0, -1.0, 1.0), v3(-1.0, 1.0, -1.0)]),
        blk(
            "cylinder",
            vec![v3(0.0, 0.0, 0.0), v3(0.0, 1.0, 0.0), n(0.5), kw("open")],
        ),
    ]);
    assert_eq!(
        d.objects[0].shape,
        Shape::Plane {
            normal: DVec3::Y,
            distance: 1.0
        }
    );
    assert_eq!(
        d.objects[1].shape,
        Shape::Box {
            min: DVec3::splat(-1.0),
            max: DVec3::ONE
        }
    );
    assert!(matches!(
        d.objects[2].shape,
        Shape::Cylinder { open: true, .. }
    ));
}

#[test]
fn scale_float_promotion_and_zero_scale() {
    let (d, diags) = eval(vec![
        sphere(vec![kw("scale"), n(2.0)]),
        sphere(vec![kw("scale"), v3(0.0, 2.0, 2.0)]),
    ]);
    assert_eq!(d.objects[0].transform.point(DVec3::ONE), DVec3::splat(2.0));
    assert_eq!(
        d.objects[1].transform.point(DVec3::ONE),
        DVec3::new(1.0, 2.0, 2.0)
    );
    assert!(diags.iter().any(|d| d.message.contains("zero scale")));
}

#[test]
fn finish_albedo_and_reflection_forms() {
    let (d, _) = eval(vec![sphere(vec![blk(
        "finish",
        vec![
            kw("diffuse"),
            kw("albedo"),
            n(0.6),
            kw("brilliance"),
            n(2.0),
            kw("ambient"),
            n(0.2),
            kw("metallic"),
            blk("reflection", vec![n(0.5), kw("fresnel")]),
        ],
    )])]);
    let TextureLayer::Plain(p) = &d.objects[0].texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    let f = &p.finish;
    assert!((f.diffuse - 0.9).abs() < 1e-12);
    assert_eq!(f.ambient, DVec3::splat(0.2));
    assert_eq!(f.metallic, 1.0);
    assert_eq!(
        (f.reflection.min, f.reflection.max, f.reflection.fresnel),
        (DVec3::ZERO, DVec3::splat(0.5), true)
    );
}

#[test]
fn checker_blend_list_and_color_map_entries() {
    let (d, _) = eval(vec![
        sphere(vec![blk(
            "pigment",
            vec![kw("checker"), rgb(1.0, 0.0, 0.0), rgb(0.0, 0.0, 1.0)],
        )]),
        sphere(vec![blk(
            "pigment",
            vec![
                kw("gradient"),
                v3(0.0, 1.0, 0.0),
                blk(
                    "color_map",
                    vec![
                        entry(vec![n(0.0), kw("color"), rgb(1.0, 1.0, 1.0)]),
                        entry(vec![n(1.0), rgb(0.0, 0.0, 0.0)]),
                    ],
                ),
                kw("turbulence"),
                n(0.5),
                kw("scale"),
                n(2.0),
            ],
        )]),
    ]);
    let TextureLayer::Plain(p) = &d.objects[0].texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    let PigmentKind::ColorMapped { pattern, map } = &p.pigment.kind else {
        panic!()
    };
    assert_eq!(pattern.kind, PatternKind::Checker);
    assert_eq!(
        map.entries,
        vec![
            (0.0, Color::rgb(1.0, 0.0, 0.0)),
            (1.0, Color::rgb(0.0, 0.0, 1.0))
        ]
    );
    let TextureLayer::Plain(p) = &d.objects[1].texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    let PigmentKind::ColorMapped { pattern, map } = &p.pigment.kind else {
        panic!()
    };
    assert_eq!(pattern.kind, PatternKind::Gradient(DVec3::Y));
    assert_eq!(pattern.turbulence.unwrap().amount, DVec3::splat(0.5));
    assert_eq!(map.entries.len(), 2);
    assert_eq!(
        p.pigment.transform.get().point(DVec3::ONE),
        DVec3::splat(2.0)
    );
}

#[test]
fn normal_amount_after_pattern() {
    let (d, _) = eval(vec![sphere(vec![blk(
        "normal",
        vec![kw("bumps"), n(0.3), kw("scale"), n(0.1)],
    )])]);
    let TextureLayer::Plain(p) = &d.objects[0].texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    let n = p.normal.as_ref().unwrap();
    let NormalKind::Pattern {
        pattern, amount, ..
    } = &n.kind
    else {
        panic!()
    };
    assert_eq!(pattern.kind, PatternKind::Bumps);
    assert_eq!(*amount, 0.3);
}

#[test]
fn background_premultiplies_transmit_in_3_7_only() {
    // No #version: legacy (3.62) drops filter/transmit.
    let (d, _) = eval(vec![blk("background", vec![rgbt(1.0, 0.0, 0.0, 0.25)])]);
    assert_eq!(d.background, Some(Color::rgb(1.0, 0.0, 0.0)));
}

#[test]
fn misspelt_keyword_gets_a_suggestion() {
    let err = try_eval(vec![sphere(vec![id("tranlsate"), v3(1.0, 0.0, 0.0)])]).unwrap_err();
    assert!(err.message.contains("tranlsate"), "{}", err.message);
    assert_eq!(err.help.as_deref(), Some("did you mean `translate`?"));
}

#[test]
fn wrong_argument_type_is_reported() {
    let err = try_eval(vec![blk(
        "sphere",
        vec![v3(0.0, 0.0, 0.0), v3(1.0, 1.0, 1.0)],
    )])
    .unwrap_err();
    assert!(err.message.contains("float expected"), "{}", err.message);
}

#[test]
fn unsupported_shapes_still_evaluate() {
    let (d, _) = eval(vec![blk("blob", vec![kw("threshold"), n(0.5)])]);
    assert!(matches!(&d.objects[0].shape, Shape::Unsupported(u) if u.what == "blob"));
}

#[test]
fn polygon_is_closed_with_a_warning() {
    let (d, diags) = eval(vec![blk(
        "polygon",
        vec![
            n(3.0),
            v3(0.0, 0.0, 0.0),
            v3(1.0, 0.0, 0.0),
            v3(0.0, 1.0, 0.0),
        ],
    )]);
    let Shape::Polygon { points } = &d.objects[0].shape else {
        panic!()
    };
    assert_eq!(points.len(), 4);
    assert!(diags.iter().any(|d| d.message.contains("not closed")));
}

#[test]
fn assumed_gamma_first_one_counts() {
    let (d, diags) = eval(vec![
        blk(
            "global_settings",
            vec![
                kw("assumed_gamma"),
                n(1.0),
                kw("max_trace_level"),
                n(1000.0),
            ],
        ),
        blk("global_settings", vec![kw("assumed_gamma"), n(2.2)]),
    ]);
    assert_eq!(d.global.assumed_gamma, Some(1.0));
    assert_eq!(d.global.max_trace_level, 256);
    assert!(diags.iter().any(|d| d.message.contains("only the first")));
}

/// Evaluates scene text through the whole front end (grammar and interpreter).
pub(super) fn eval_text(src: &str) -> (Option<SceneDesc>, Vec<String>, String) {
    let mut sources = SourceMap::new();
    let main = sources.add("test.pov", src);
    let options = EvalOptions {
        debug_to_stderr: false,
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
        ..EvalOptions::default()
    };
    let out = crate::eval::evaluate(&mut sources, main, &options);
    let diags = out.diagnostics.iter().map(|d| d.short(&sources)).collect();
    (out.scene, diags, out.debug_output)
}

/// Developer aid: `WHITTED_SCENE=file.pov cargo test --lib dump_scene -- --ignored --nocapture`.
#[test]
#[ignore]
fn dump_scene() {
    let Ok(path) = std::env::var("WHITTED_SCENE") else {
        return;
    };
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let (scene, diags, _) = eval_text(&text);
    for d in &diags {
        println!("{d}");
    }
    if let Some(s) = scene {
        println!(
            "objects {} lights {} unsupported {:?}",
            s.objects.len(),
            s.lights.len(),
            s.unsupported
        );
        if std::env::var("WHITTED_DUMP").is_ok() {
            println!("{s:#?}");
        }
    }
}

/// Developer aid: evaluates every installed sample scene and prints the first error of each
/// (`cargo test --lib corpus_errors -- --ignored --nocapture`). Skips when the samples are absent.
#[test]
#[ignore]
fn corpus_errors() {
    let root = std::path::Path::new("/usr/share/doc/povray/examples");
    if !root.exists() {
        println!("skipped: povray-examples not installed");
        return;
    }
    let mut files = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "pov") {
                files.push(p);
            }
        }
    }
    files.sort();
    let (mut ok, mut failed) = (0, 0);
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap_or_default();
        let _ = std::env::set_current_dir(f.parent().unwrap_or(root));
        let (scene, diags, _) = eval_text(&text);
        if std::env::var("WHITTED_WARNINGS").is_ok() {
            for d in diags.iter().filter(|d| d.contains(": warning: ")) {
                println!("WARN {} {d}", f.display());
            }
        }
        if scene.is_some() {
            ok += 1;
        } else {
            failed += 1;
            let first = diags
                .iter()
                .find(|d| d.contains(": error: "))
                .cloned()
                .unwrap_or_default();
            println!("FAIL {} :: {first}", f.display());
        }
    }
    println!("corpus: {ok} evaluated, {failed} failed of {}", files.len());
}

#[test]
fn mesh2_from_text_with_textures_and_normals() {
    let (scene, diags, _) = eval_text(
        "#declare M = mesh2 {\n\
           vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <1,1,0> }\n\
           normal_vectors { 4, z, z, z, <0,0,2> }\n\
           texture_list { 2, texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }\n\
           face_indices { 2, <0,1,2>, 0, <1,3,2>, 0, 1, 1 }\n\
           inside_vector y\n\
         }\n\
         object { M }\n\
         object { M translate x }\n",
    );
    let scene = scene.unwrap_or_else(|| panic!("{diags:?}"));
    let (Shape::Mesh(a), Shape::Mesh(b)) = (&scene.objects[0].shape, &scene.objects[1].shape)
    else {
        panic!()
    };
    assert!(Arc::ptr_eq(a, b));
    assert_eq!(a.vertices.len(), 4);
    assert_eq!(a.normals[3], DVec3::Z);
    assert_eq!(a.face(0).and_then(|f| f.normals), Some([0, 1, 2]));
    assert_eq!(a.face(1).and_then(|f| f.textures), Some([0, 1, 1]));
    assert_eq!(a.textures.len(), 2);
    assert_eq!(a.inside_vector, Some(DVec3::Y));
}

#[test]
fn text_scene_camera_lights_and_includes() {
    let (scene, diags, _) = eval_text(
        "#include \"colors.inc\"\n\
         camera { orthographic location <0,0,-10> look_at 0 }\n\
         light_source { <0,10,0> White spotlight point_at 0 radius 10 falloff 20 tightness 5 }\n\
         plane { y, -1 pigment { checker Red White } }\n",
    );
    let scene = scene.unwrap_or_else(|| panic!("{diags:?}"));
    assert!((scene.camera.right.length() - 13.3).abs() < 1e-9);
    assert!((scene.camera.up.length() - 10.0).abs() < 1e-9);
    let l = &scene.lights[0];
    assert_eq!((l.radius, l.falloff, l.tightness), (10.0, 20.0, 5.0));
    assert_eq!(l.color, DVec3::ONE);
    let TextureLayer::Plain(p) = &scene.objects[0].texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    let PigmentKind::ColorMapped { map, .. } = &p.pigment.kind else {
        panic!()
    };
    assert_eq!(map.entries[0].1, Color::rgb(1.0, 0.0, 0.0));
}

#[test]
fn background_and_srgb_in_3_7() {
    let (scene, diags, _) = eval_text(
        "#version 3.7;\n\
         global_settings { assumed_gamma 1 }\n\
         background { rgbt <1, 0, 0, 0.25> }\n\
         sphere { 0, 1 pigment { srgb 0.5 } finish { ambient srgb 0.5 } }\n",
    );
    let scene = scene.unwrap_or_else(|| panic!("{diags:?}"));
    // Reference §2.6: rendered as 0.75 red without alpha output.
    assert_eq!(scene.background, Some(Color::rgb(0.75, 0.0, 0.0)));
    let c = solid(&scene.objects[0]);
    // Reference §2.4: srgb 0.5 is linear 0.2140.
    assert!((c.r - 0.2140).abs() < 1e-4, "{c:?}");
    assert!(
        diags
            .iter()
            .all(|d| !d.contains("assumed_gamma not specified"))
    );
    let (_, diags, _) = eval_text("#version 3.7;\nsphere { 0, 1 }\n");
    assert!(
        diags
            .iter()
            .any(|d| d.contains("assumed_gamma not specified")),
        "{diags:?}"
    );
}

#[test]
fn patterned_texture_and_maps_from_text() {
    let (scene, diags, _) = eval_text(
        "#declare T1 = texture { pigment { rgb 1 } }\n\
         #declare T2 = texture { pigment { rgb 0 } finish { phong 1 } }\n\
         plane { y, 0 texture { checker texture { T1 } texture { T2 } scale 2 } }\n\
         plane { y, 0 texture { gradient x texture_map { [0 T1] [1 pigment { rgb x }] } } }\n\
         sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 1] [0.5 bozo color_map { [0 rgb 0] [1 rgb 1] }] } } }\n",
    );
    let scene = scene.unwrap_or_else(|| panic!("{diags:?}"));
    let t = scene.objects[0].texture.as_ref().unwrap();
    let TextureLayer::Mapped {
        pattern,
        map,
        transform,
    } = &t.layers[0]
    else {
        panic!("{t:?}")
    };
    assert_eq!(pattern.kind, PatternKind::Checker);
    assert_eq!(map.len(), 2);
    assert_eq!(transform.get().point(DVec3::ONE), DVec3::splat(2.0));
    let t = scene.objects[1].texture.as_ref().unwrap();
    let TextureLayer::Mapped { map, .. } = &t.layers[0] else {
        panic!()
    };
    assert_eq!(map[1].0, 1.0);
    let TextureLayer::Plain(p) = &scene.objects[2].texture.as_ref().unwrap().layers[0] else {
        panic!()
    };
    let PigmentKind::PigmentMapped { map, .. } = &p.pigment.kind else {
        panic!()
    };
    assert!(matches!(map[1].1.kind, PigmentKind::ColorMapped { .. }));
}
