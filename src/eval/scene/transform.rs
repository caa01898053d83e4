//! Applying object-level transforms to everything already attached (reference §4.6, §5.3).
//!
//! POV-Ray transforms an object and, at that moment, every texture, interior texture, clip and bound
//! object and CSG child it already has; things attached later are not moved. Since the description keeps
//! every part in world space through its own transform, "transform the object" means composing the new
//! transform after each of those parts' transforms, recursively.

use glam::DVec3;

use crate::desc::{Light, Normal, Object, Pigment, Shape, Texture, TextureLayer, Transform};
use crate::diagnostics::{Diagnostic, Span};

/// Composes `t` after the object's transform and after everything attached to it.
pub fn transform_object(obj: &mut Object, t: &Transform) {
    obj.transform = obj.transform.then(t);
    // A uv-mapped object's textures live in uv space: POV-Ray does not move them.
    if !obj.uv_mapping {
        if let Some(tex) = &mut obj.texture {
            transform_texture(tex, t);
        }
        if let Some(tex) = &mut obj.interior_texture {
            transform_texture(tex, t);
        }
    }
    for o in obj.clipped_by.iter_mut().chain(obj.bounded_by.iter_mut()) {
        transform_object(o, t);
    }
    // Per-triangle textures of a mesh live in the mesh's object space and follow the object's
    // transform when rendered, so the shared mesh itself is never copied.
    if let Shape::Csg { children, .. } = &mut obj.shape {
        for c in children {
            transform_object(c, t);
        }
    }
}

/// Composes `t` after every layer's pattern transforms.
pub fn transform_texture(tex: &mut Texture, t: &Transform) {
    for layer in &mut tex.layers {
        match layer {
            TextureLayer::Plain(p) => {
                transform_pigment(&mut p.pigment, t);
                if let Some(n) = &mut p.normal {
                    transform_normal(n, t);
                }
            }
            // Only the blending pattern moves: the textures of the map are evaluated in its pattern
            // space (POV-Ray's Transform_Textures / Warp_EPoint), so they follow it implicitly.
            TextureLayer::Mapped { transform, .. } => *transform = transform.then(t),
            TextureLayer::Unsupported(_) => {}
        }
    }
}

/// Composes `t` after a pigment's transform (inner map pigments follow through the pattern space).
pub fn transform_pigment(p: &mut Pigment, t: &Transform) {
    p.transform = p.transform.then(t);
}

/// Composes `t` after a normal's transform.
pub fn transform_normal(n: &mut Normal, t: &Transform) {
    n.transform = n.transform.then(t);
}

/// Transforms a light (location and target as points, area axes as directions, looks_like and
/// projected_through objects along).
pub fn transform_light(l: &mut Light, t: &Transform) {
    l.location = t.point(l.location);
    l.point_at = t.point(l.point_at);
    if let Some(a) = &mut l.area {
        a.axis1 = t.vector(a.axis1);
        a.axis2 = t.vector(a.axis2);
    }
    if let Some(o) = &mut l.looks_like {
        transform_object(o, t);
    }
    if let Some(o) = &mut l.projected_through {
        transform_object(o, t);
    }
}

/// `scale V`: components equal to 0 are replaced by 1 with a warning, as POV-Ray does.
pub fn scale_vector(v: DVec3, span: Span, diags: &mut Vec<Diagnostic>) -> DVec3 {
    let mut v = v;
    let mut fixed = false;
    for c in [&mut v.x, &mut v.y, &mut v.z] {
        if *c == 0.0 {
            *c = 1.0;
            fixed = true;
        }
    }
    if fixed {
        diags.push(
            Diagnostic::warning(span, "illegal zero scale value; changed to 1")
                .with_label("a component of this scale is 0"),
        );
    }
    v
}

/// `matrix <...>`: a zero column of the 3×3 part is patched to 1 on the diagonal (with a warning),
/// so the transform stays invertible like in POV-Ray.
pub fn matrix_transform(m: [f64; 12], span: Span, diags: &mut Vec<Diagnostic>) -> Transform {
    let mut m = m;
    let mut patched = false;
    for col in 0..3 {
        if m[col] == 0.0 && m[3 + col] == 0.0 && m[6 + col] == 0.0 {
            m[col * 4] = 1.0;
            patched = true;
        }
    }
    if patched {
        diags.push(
            Diagnostic::warning(
                span,
                "matrix has a zero column; its diagonal element is set to 1",
            )
            .with_label("this matrix"),
        );
    }
    match Transform::pov_matrix(m) {
        Some(t) => t,
        None => {
            diags.push(
                Diagnostic::error(span, "singular matrix")
                    .with_label("this matrix cannot be inverted"),
            );
            Transform::IDENTITY
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::desc::{Finish, Interior, ObjectFlags, PlainTexture};
    use std::sync::Arc;

    fn sphere_with_texture() -> Object {
        Object {
            shape: Shape::Sphere {
                center: DVec3::ZERO,
                radius: 1.0,
            },
            transform: Transform::IDENTITY,
            texture: Some(Texture {
                layers: vec![TextureLayer::Plain(PlainTexture {
                    pigment: Pigment::solid(crate::color::Color::WHITE),
                    normal: None,
                    finish: Arc::new(Finish::default()),
                })],
                span: Span::detached(),
            }),
            interior_texture: None,
            interior: Some(Interior::default()),
            flags: ObjectFlags::default(),
            clipped_by: vec![],
            bounded_by: vec![],
            uv_mapping: false,
            span: Span::detached(),
        }
    }

    #[test]
    fn transform_moves_attached_texture() {
        let mut o = sphere_with_texture();
        transform_object(&mut o, &Transform::translate(DVec3::X));
        let Some(Texture { layers, .. }) = &o.texture else {
            panic!()
        };
        let TextureLayer::Plain(p) = &layers[0] else {
            panic!()
        };
        assert_eq!(p.pigment.transform.get().point(DVec3::ZERO), DVec3::X);
        assert_eq!(o.transform.point(DVec3::ZERO), DVec3::X);
    }

    #[test]
    fn zero_scale_is_replaced() {
        let mut d = Vec::new();
        assert_eq!(
            scale_vector(DVec3::new(0.0, 2.0, 3.0), Span::detached(), &mut d),
            DVec3::new(1.0, 2.0, 3.0)
        );
        assert_eq!(d.len(), 1);
    }

    #[test]
    fn zero_matrix_column_is_patched() {
        let mut d = Vec::new();
        let t = matrix_transform(
            [1., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0.],
            Span::detached(),
            &mut d,
        );
        assert_eq!(t.point(DVec3::Y), DVec3::Y);
        assert_eq!(d.len(), 1);
    }
}
