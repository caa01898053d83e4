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
    // §5.2, corrected by POV-Ray 3.7.0.10's renders (golden case bounded_by_removed): Remove_Bounds
    // drops a simple object's bound but keeps the bound's box as the object's box, so a ray that
    // misses the box misses the object either way; hits are never clipped to the bound.
    let bound = |h: f64| {
        object(
            desc::Shape::Box {
                min: DVec3::splat(-h),
                max: DVec3::splat(h),
            },
            None,
        )
    };
    // Misses the small box [-0.5, 0.5]^3, meets the sphere.
    let beside = Ray::new(DVec3::new(0.9, 0.0, -5.0), DVec3::Z);
    // Meets the sphere at z ~ -0.93 (outside the box), then passes through the box.
    let through = Ray::new(
        DVec3::new(0.8, 0.0, -5.0),
        DVec3::new(-0.1, 0.0, 1.0).normalize(),
    );
    let hit = |d: &desc::SceneDesc, remove_bounds, ray: &Ray| {
        let (s, _) = lower(
            d,
            &LowerOptions {
                remove_bounds,
                ..LowerOptions::default()
            },
        );
        s.unwrap()
            .geometry
            .closest(ray, 1e-4, 1e9, RayKind::Primary)
            .map(|h| h.shape.t)
    };
    let sphere = |h: f64| {
        let mut s = object(
            desc::Shape::Sphere {
                center: DVec3::ZERO,
                radius: 1.0,
            },
            None,
        );
        s.bounded_by.push(bound(h));
        s
    };
    let mut d = scene37();
    d.objects.push(sphere(0.5));
    for remove in [true, false] {
        assert!(hit(&d, remove, &beside).is_none(), "remove_bounds {remove}");
        let t = hit(&d, remove, &through).expect("the ray meets the box");
        assert!(through.at(t).z < -0.9, "hits outside the bound are kept");
    }
    // A bound larger than the object changes nothing.
    let mut d = scene37();
    d.objects.push(sphere(2.0));
    assert!(hit(&d, true, &beside).is_some());
    let mut d = scene37();
    let mut u = object(
        desc::Shape::Csg {
            op: desc::CsgOp::Union,
            children: vec![sphere(2.0)],
        },
        None,
    );
    u.bounded_by.push(bound(0.5));
    d.objects.push(u);
    assert!(hit(&d, true, &beside).is_none());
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
