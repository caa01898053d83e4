//! Lowering tests: diagnostics, bounds removal, baked placements, shared materials.

use glam::DVec3;

use super::{LowerOptions, lower};
use crate::color::Color;
use crate::desc::{self, Transform};
use crate::diagnostics::{FileId, Span};
use crate::render::csg::RayKind;
use crate::render::ray::Ray;
use crate::render::shapes::Shape;
use crate::render::tests::{finish, object, scene37, texture};

fn unsupported_scene() -> desc::SceneDesc {
    let mut d = scene37();
    let span = Span::new(FileId(0), 10, 20);
    d.objects.push(object(
        desc::Shape::Unsupported(desc::Unsupported {
            what: "isosurface".into(),
            span,
        }),
        None,
    ));
    d.objects.push(object(
        desc::Shape::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        },
        None,
    ));
    d
}

#[test]
fn unsupported_features_are_diagnostics() {
    let (scene, diags) = lower(&unsupported_scene(), &LowerOptions::default());
    let scene = scene.expect("a scene when not strict");
    let d = diags
        .iter()
        .find(|d| d.message == "unsupported: isosurface")
        .expect("diagnostic");
    assert!(!d.is_error());
    assert_eq!(d.span, Span::new(FileId(0), 10, 20));
    // The rest of the scene is kept.
    assert_eq!(scene.geometry.prims.len(), 1);
    let (scene, diags) = lower(
        &unsupported_scene(),
        &LowerOptions {
            strict: true,
            ..LowerOptions::default()
        },
    );
    assert!(scene.is_none());
    assert!(
        diags
            .iter()
            .any(|d| d.is_error() && d.message == "unsupported: isosurface")
    );
}

#[test]
fn bounds_removed_on_simple_objects_only() {
    // §5.2 ✔: a sphere with a small bound renders whole by default, clipped with -UR; a union keeps it.
    let bound = || {
        object(
            desc::Shape::Box {
                min: DVec3::splat(-0.5),
                max: DVec3::splat(0.5),
            },
            None,
        )
    };
    let ray = Ray::new(DVec3::new(0.9, 0.0, -5.0), DVec3::Z);
    let hits = |d: &desc::SceneDesc, remove_bounds| {
        let (s, _) = lower(
            d,
            &LowerOptions {
                remove_bounds,
                ..LowerOptions::default()
            },
        );
        s.unwrap()
            .geometry
            .closest(&ray, 1e-4, 1e9, RayKind::Primary)
            .is_some()
    };
    let mut d = scene37();
    let mut s = object(
        desc::Shape::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        },
        None,
    );
    s.bounded_by.push(bound());
    d.objects.push(s.clone());
    assert!(hits(&d, true));
    assert!(!hits(&d, false));
    let mut d = scene37();
    let mut u = object(
        desc::Shape::Csg {
            op: desc::CsgOp::Union,
            children: vec![s],
        },
        None,
    );
    u.bounded_by.push(bound());
    d.objects.push(u);
    assert!(!hits(&d, true));
}

#[test]
fn placements_are_baked_and_materials_shared() {
    let mut d = scene37();
    let tex = texture(Color::rgb(1.0, 0.0, 0.0), finish(|f| f.phong = 1.0));
    for k in 0..3 {
        let mut s = object(
            desc::Shape::Sphere {
                center: DVec3::ZERO,
                radius: 1.0,
            },
            Some(tex.clone()),
        );
        s.transform =
            Transform::translate(DVec3::X * k as f64).then(&Transform::scale(DVec3::splat(2.0)));
        d.objects.push(s);
    }
    let mut b = object(
        desc::Shape::Box {
            min: DVec3::ZERO,
            max: DVec3::ONE,
        },
        Some(tex.clone()),
    );
    b.transform = Transform::rotate(DVec3::new(0.0, 30.0, 0.0));
    d.objects.push(b);
    let (s, _) = lower(&d, &LowerOptions::default());
    let s = s.unwrap();
    // A translated, uniformly scaled sphere becomes a world-space sphere.
    match &s.geometry.prims[2].shape {
        p if p.placement.is_none() => match &p.shape {
            Shape::Sphere(sp) => assert!(
                (sp.center - DVec3::new(4.0, 0.0, 0.0)).length() < 1e-12 && sp.radius == 2.0
            ),
            other => panic!("{other:?}"),
        },
        other => panic!("not baked: {other:?}"),
    }
    // A rotated box keeps its placement.
    assert!(s.geometry.prims[3].shape.placement.is_some());
    // One texture and one finish for all four objects.
    assert!(
        s.geometry
            .prims
            .iter()
            .all(|p| p.texture == s.geometry.prims[0].texture)
    );
    assert_eq!(s.textures.len(), 1);
    assert_eq!(s.finishes.len(), 1);
    assert!(
        s.features.highlights
            && !s.features.transparency
            && !s.features.reflection
            && !s.features.csg
    );
}

#[test]
fn gamma_mode_follows_version_and_assumed_gamma() {
    use crate::render::scene::GammaMode;
    let mode = |version: f64, assumed: Option<f64>| {
        let mut d = desc::SceneDesc {
            language_version: version,
            ..desc::SceneDesc::default()
        };
        d.global.assumed_gamma = assumed;
        lower(&d, &LowerOptions::default()).0.unwrap().gamma
    };
    // §2.2 ✔.
    assert_eq!(mode(3.62, None), GammaMode::Off);
    assert_eq!(mode(3.7, None), GammaMode::Assumed(1.0));
    assert_eq!(mode(3.6, Some(2.2)), GammaMode::Assumed(2.2));
    assert_eq!(mode(3.7, Some(1.0)), GammaMode::Assumed(1.0));
}
