//! `camera {}`: collecting the modifiers and resolving them with POV-Ray's fixed order (reference §1.3).

use glam::DVec3;

use crate::desc::{Camera, CameraKind, Transform, Unsupported};
use crate::diagnostics::{Diagnostic, Span};

/// The modifiers of one `camera {}` block as written, before the resolution rules run. POV-Ray's
/// order does not depend on the written order except for the transforms, so collecting first and
/// resolving at the end of the block is exact.
#[derive(Debug, Clone)]
pub struct CameraSettings {
    pub kind: CameraKind,
    pub location: DVec3,
    pub direction: DVec3,
    pub up: Option<DVec3>,
    pub right: Option<DVec3>,
    pub sky: DVec3,
    pub look_at: Option<DVec3>,
    /// With the span of the value, for the "must be smaller than 180" error.
    pub angle: Option<(f64, Span)>,
    pub look_at_span: Span,
    pub focal_point: Option<DVec3>,
    pub aperture: f64,
    pub blur_samples: (u32, u32),
    pub confidence: f64,
    pub variance: f64,
    /// Transforms in written order.
    pub transform: Transform,
    pub span: Span,
}

impl CameraSettings {
    /// POV-Ray's default camera (reference §1.2).
    pub fn new(span: Span) -> CameraSettings {
        CameraSettings {
            kind: CameraKind::Perspective,
            location: DVec3::ZERO,
            direction: DVec3::Z,
            up: None,
            right: None,
            sky: DVec3::Y,
            look_at: None,
            angle: None,
            look_at_span: span,
            focal_point: None,
            aperture: 0.0,
            blur_samples: (0, 0),
            confidence: 0.9,
            variance: 1.0 / 10000.0,
            transform: Transform::IDENTITY,
            span,
        }
    }

    /// Sets the projection from its keyword; projections we cannot render become `Unsupported`.
    pub fn set_kind(&mut self, keyword: &str, span: Span) {
        self.kind = match keyword {
            "perspective" => CameraKind::Perspective,
            "orthographic" => CameraKind::Orthographic,
            other => CameraKind::Unsupported(Unsupported {
                what: format!("{other} camera"),
                span,
            }),
        };
    }
}

/// Applies the resolution rules of reference §1.3–§1.6 and returns the final camera, with warnings
/// and errors pushed to `diags`.
pub fn resolve(s: &CameraSettings, diags: &mut Vec<Diagnostic>) -> Camera {
    const EPSILON: f64 = 1e-10;
    let mut direction = s.direction;
    let mut up = s.up.unwrap_or(DVec3::Y);
    let mut right = s.right.unwrap_or(DVec3::new(1.33, 0.0, 0.0));
    let projective = matches!(s.kind, CameraKind::Perspective | CameraKind::Orthographic);
    // The parser's running "direction length" used as the default focal distance.
    let mut direction_length = 1.0;

    if let Some((angle, span)) = s.angle {
        if angle >= 180.0 && projective {
            diags.push(
                Diagnostic::error(span, "viewing angle has to be smaller than 180 degrees")
                    .with_label("this angle"),
            );
        } else if angle > 0.0 && projective {
            direction = direction.normalize_or_zero();
            direction_length = right.length() / (angle.to_radians() / 2.0).tan() / 2.0;
            direction *= direction_length;
        }
    }

    let look_at = s.look_at.unwrap_or(DVec3::Z);
    if let Some(target) = s.look_at {
        direction_length = direction.length();
        let up_length = up.length();
        let right_length = right.length();
        let handedness = up.cross(direction).dot(right);
        let d = target - s.location;
        if d.length_squared() < EPSILON {
            diags.push(
                Diagnostic::error(
                    s.look_at_span,
                    "camera location and look_at point must be different",
                )
                .with_label("same point as the location"),
            );
        } else {
            let d = d.normalize();
            let mut r = s.sky.cross(d);
            if r.x.abs() < EPSILON && r.y.abs() < EPSILON && r.z.abs() < EPSILON {
                diags.push(
                    Diagnostic::warning(
                        s.look_at_span,
                        "camera location to look_at direction and sky direction should be different; \
                         using the default/supplied right vector instead",
                    )
                    .with_label("parallel to sky"),
                );
                r = right;
            }
            let r = r.normalize_or_zero();
            let u = d.cross(r);
            direction = d * direction_length;
            right = if handedness > 0.0 {
                r * right_length
            } else {
                -r * right_length
            };
            up = u * up_length;
        }
    }

    if s.kind == CameraKind::Orthographic
        && ((s.up.is_none() && s.right.is_none()) || s.angle.is_some())
    {
        let k1 = (look_at - s.location).length();
        let k2 = direction.length();
        if k1 > EPSILON && k2 > EPSILON {
            right *= k1 / k2;
            up *= k1 / k2;
        }
    }

    let mut focal_distance = match s.focal_point {
        Some(f) => (f - s.location).length(),
        None => direction_length,
    };
    if focal_distance == 0.0 {
        focal_distance = 1.0;
    }

    let t = &s.transform;
    let camera = Camera {
        kind: s.kind.clone(),
        location: t.point(s.location),
        direction: t.vector(direction),
        right: t.vector(right),
        up: t.vector(up),
        aperture: s.aperture,
        blur_samples: s.blur_samples,
        focal_distance,
        confidence: s.confidence,
        variance: s.variance,
        span: s.span,
    };
    check_perpendicular(&camera, diags);
    camera
}

/// `camera { CameraId transforms }`: from language 3.5 on only transforms may follow the identifier,
/// and they apply to the already resolved vectors.
pub fn transform_resolved(camera: &Camera, t: &Transform) -> Camera {
    Camera {
        location: t.point(camera.location),
        direction: t.vector(camera.direction),
        right: t.vector(camera.right),
        up: t.vector(camera.up),
        ..camera.clone()
    }
}

/// POV-Ray's "Camera vectors are not perpendicular" warning.
pub fn check_perpendicular(c: &Camera, diags: &mut Vec<Diagnostic>) {
    const EPSILON: f64 = 1e-10;
    if c.right.dot(c.up).abs() > EPSILON
        || c.right.dot(c.direction).abs() > EPSILON
        || c.up.dot(c.direction).abs() > EPSILON
    {
        diags.push(
            Diagnostic::warning(c.span, "camera vectors are not perpendicular")
                .with_label("this camera")
                .with_help("making look_at the last statement may help"),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-9
    }

    fn resolved(f: impl FnOnce(&mut CameraSettings)) -> Camera {
        let mut s = CameraSettings::new(Span::detached());
        f(&mut s);
        let mut d = Vec::new();
        let c = resolve(&s, &mut d);
        assert!(!d.iter().any(|d| d.is_error()), "{d:?}");
        c
    }

    #[test]
    fn default_camera() {
        let c = resolved(|_| {});
        assert_eq!(c.direction, DVec3::Z);
        assert_eq!(c.right, DVec3::new(1.33, 0.0, 0.0));
        assert_eq!(c.up, DVec3::Y);
        assert_eq!(c.focal_distance, 1.0);
    }

    #[test]
    fn look_at_only() {
        // location <0,2,-5> look_at 0: direction points at the origin with length 1, right stays
        // horizontal with length 1.33, up is perpendicular to both.
        let c = resolved(|s| {
            s.location = DVec3::new(0.0, 2.0, -5.0);
            s.look_at = Some(DVec3::ZERO);
        });
        let d = DVec3::new(0.0, -2.0, 5.0).normalize();
        assert!(close(c.direction, d));
        assert!(close(c.right, DVec3::new(1.33, 0.0, 0.0)));
        assert!(close(c.up, d.cross(DVec3::X)));
        assert!(c.up.y > 0.0);
    }

    #[test]
    fn angle_sets_direction_length_from_right() {
        let c = resolved(|s| {
            s.angle = Some((60.0, Span::detached()));
            s.location = DVec3::new(0.0, 0.0, -5.0);
            s.look_at = Some(DVec3::ZERO);
        });
        let len = 1.33 / (2.0 * 30f64.to_radians().tan());
        assert!(close(c.direction, DVec3::Z * len));
        assert!((c.focal_distance - len).abs() < 1e-12);
    }

    #[test]
    fn angle_with_wide_right() {
        // right x*2 ... angle 50: the written order does not matter.
        let c = resolved(|s| {
            s.right = Some(DVec3::X * 2.0);
            s.angle = Some((50.0, Span::detached()));
        });
        assert!(close(
            c.direction,
            DVec3::Z * (2.0 / (2.0 * 25f64.to_radians().tan()))
        ));
    }

    #[test]
    fn sky_tilts_right_and_up() {
        let c = resolved(|s| {
            s.location = DVec3::new(0.0, 0.0, -5.0);
            s.sky = DVec3::new(1.0, 1.0, 0.0);
            s.look_at = Some(DVec3::ZERO);
        });
        let r = DVec3::new(1.0, 1.0, 0.0).cross(DVec3::Z).normalize();
        assert!(close(c.right, r * 1.33));
        assert!(close(c.up, DVec3::Z.cross(r)));
    }

    #[test]
    fn mirrored_right_keeps_handedness() {
        let c = resolved(|s| {
            s.right = Some(DVec3::new(-1.33, 0.0, 0.0));
            s.location = DVec3::new(0.0, 0.0, -5.0);
            s.look_at = Some(DVec3::ZERO);
        });
        assert!(close(c.right, DVec3::new(-1.33, 0.0, 0.0)));
    }

    #[test]
    fn orthographic_sizing() {
        // Reference §1.5: location <0,0,-10> look_at 0 → window 13.3 × 10.
        let c = resolved(|s| {
            s.kind = CameraKind::Orthographic;
            s.location = DVec3::new(0.0, 0.0, -10.0);
            s.look_at = Some(DVec3::ZERO);
        });
        assert!((c.right.length() - 13.3).abs() < 1e-9);
        assert!((c.up.length() - 10.0).abs() < 1e-9);
        // Explicit right/up are the literal size.
        let c = resolved(|s| {
            s.kind = CameraKind::Orthographic;
            s.location = DVec3::new(0.0, 0.0, -10.0);
            s.right = Some(DVec3::X * 4.0);
            s.up = Some(DVec3::Y * 4.0);
            s.look_at = Some(DVec3::ZERO);
        });
        assert!((c.right.length() - 4.0).abs() < 1e-9);
        // No look_at: the internal look_at <0,0,1> is used, distance 11.
        let c = resolved(|s| {
            s.kind = CameraKind::Orthographic;
            s.location = DVec3::new(0.0, 0.0, -10.0);
        });
        assert!((c.up.length() - 11.0).abs() < 1e-9);
        // angle 90 → 20 × 15.04.
        let c = resolved(|s| {
            s.kind = CameraKind::Orthographic;
            s.location = DVec3::new(0.0, 0.0, -10.0);
            s.look_at = Some(DVec3::ZERO);
            s.angle = Some((90.0, Span::detached()));
        });
        assert!((c.right.length() - 20.0).abs() < 1e-9);
        assert!((c.up.length() - 15.037593984962406).abs() < 1e-9);
    }

    #[test]
    fn transforms_apply_last_around_origin() {
        let c = resolved(|s| {
            s.location = DVec3::new(0.0, 0.0, -5.0);
            s.look_at = Some(DVec3::ZERO);
            s.transform = Transform::rotate(DVec3::Y * 90.0);
        });
        assert!(close(c.location, DVec3::new(-5.0, 0.0, 0.0)));
        assert!(close(c.direction, DVec3::X));
    }

    #[test]
    fn focal_point_uses_untransformed_location() {
        let c = resolved(|s| {
            s.location = DVec3::new(0.0, 0.0, -5.0);
            s.focal_point = Some(DVec3::new(0.0, 0.0, 3.0));
            s.transform = Transform::translate(DVec3::X * 100.0);
        });
        assert_eq!(c.focal_distance, 8.0);
    }

    #[test]
    fn angle_180_is_an_error() {
        let mut s = CameraSettings::new(Span::detached());
        s.angle = Some((180.0, Span::detached()));
        let mut d = Vec::new();
        resolve(&s, &mut d);
        assert!(d.iter().any(|d| d.is_error()));
    }
}

/// Reading `camera {}` blocks.
pub mod parse {
    use super::{CameraSettings, resolve, transform_resolved};
    use crate::desc::{Camera, Transform};
    use crate::diagnostics::Span;
    use crate::eval::interp::{Diag, Interp};
    use crate::eval::scene::CameraValue;
    use crate::eval::scene::args::{Body, check_ident, unexpected};
    use crate::eval::scene::xform::transform_item;
    use crate::eval::value::Value;
    use crate::syntax::ast::{self, ItemKind};

    const CAMERA_KEYWORDS: &[&str] = &[
        "perspective",
        "orthographic",
        "fisheye",
        "ultra_wide_angle",
        "omnimax",
        "panoramic",
        "spherical",
        "cylinder",
        "mesh_camera",
        "user_defined",
        "location",
        "direction",
        "right",
        "up",
        "sky",
        "look_at",
        "angle",
        "focal_point",
        "aperture",
        "blur_samples",
        "confidence",
        "variance",
        "normal",
        "bokeh",
        "translate",
        "rotate",
        "scale",
        "matrix",
        "transform",
    ];

    /// `camera { ... }` to its final vectors.
    pub fn camera_block<'a>(
        ip: &mut Interp<'a>,
        blk: &'a ast::Block,
        span: Span,
    ) -> Result<Camera, Diag> {
        let mut b = Body::of(blk, span);
        // `camera { CameraId transforms }`: only transforms may follow (language >= 3.5).
        if let Some(item) = b.peek(ip)?
            && let ItemKind::Expr(e) = &item.kind
        {
            check_ident(ip, item, "camera", CAMERA_KEYWORDS)?;
            b.next(ip)?;
            let cam = match ip.eval_expr(e)? {
                Value::Camera(c) => c.camera,
                other => {
                    return Err(crate::eval::scene::args::wrong_type(
                        e.span,
                        "a camera identifier",
                        &other,
                    ));
                }
            };
            let mut t = Transform::IDENTITY;
            while let Some(item) = b.next(ip)? {
                match transform_item(ip, &mut b, item)? {
                    Some(x) => t = t.then(&x),
                    None => {
                        return Err(unexpected(
                            ip,
                            item,
                            "camera",
                            &["translate", "rotate", "scale", "matrix", "transform"],
                        )
                        .with_help("after a camera identifier only transforms are allowed"));
                    }
                }
            }
            let mut c = transform_resolved(&cam, &t);
            c.span = span;
            return Ok(c);
        }
        let mut s = CameraSettings::new(span);
        let mut diags = Vec::new();
        while let Some(item) = b.next(ip)? {
            if let Some(t) = transform_item(ip, &mut b, item)? {
                s.transform = s.transform.then(&t);
                continue;
            }
            match &item.kind {
                ItemKind::Keyword(k) => match *k {
                    "perspective" | "orthographic" | "fisheye" | "ultra_wide_angle" | "omnimax"
                    | "panoramic" | "spherical" | "mesh_camera" | "user_defined" => {
                        s.set_kind(k, item.span)
                    }
                    "cylinder" => {
                        let n = b.float(ip, "a cylinder camera type (1 to 4)")?;
                        s.set_kind(&format!("cylinder {}", n as i64), item.span);
                    }
                    "location" => s.location = b.vec3(ip, "a location")?,
                    "direction" => s.direction = b.vec3(ip, "a direction")?,
                    "right" => s.right = Some(b.vec3(ip, "a right vector")?),
                    "up" => s.up = Some(b.vec3(ip, "an up vector")?),
                    "sky" => s.sky = b.vec3(ip, "a sky vector")?,
                    "look_at" => {
                        let (v, vs) = b.vec3_span(ip, "a look_at point")?;
                        s.look_at = Some(v);
                        s.look_at_span = vs;
                    }
                    "angle" => {
                        let (a, sp) = b.float_span(ip, "a viewing angle")?;
                        if a < 0.0 {
                            return Err(Diag::error(sp, "negative viewing angle")
                                .with_label("must be positive"));
                        }
                        // A second number (spherical camera's vertical angle) is accepted and ignored.
                        if matches!(s.kind, crate::desc::CameraKind::Unsupported(_)) {
                            b.opt_float(ip)?;
                        }
                        s.angle = Some((a, sp));
                    }
                    "focal_point" => s.focal_point = Some(b.vec3(ip, "a focal point")?),
                    "aperture" => s.aperture = b.float(ip, "an aperture")?,
                    "blur_samples" => {
                        let (n, sp) = b.float_span(ip, "a number of blur samples")?;
                        if n <= 0.0 {
                            return Err(Diag::error(sp, "illegal number of focal blur samples")
                                .with_label("must be positive"));
                        }
                        match b.opt_float(ip)? {
                            Some(max) if max != 0.0 => {
                                if n > max {
                                    return Err(Diag::error(sp, "focal blur samples minimum must not be larger than maximum")
                                        .with_label("minimum"));
                                }
                                s.blur_samples = (n as u32, max as u32);
                            }
                            _ => s.blur_samples = (0, n as u32),
                        }
                    }
                    "confidence" => {
                        let (v, sp) = b.float_span(ip, "a confidence")?;
                        if v > 0.0 && v < 1.0 {
                            s.confidence = v;
                        } else {
                            ip.warn(sp, "illegal confidence value; the default is used");
                        }
                    }
                    "variance" => {
                        let (v, sp) = b.float_span(ip, "a variance")?;
                        if (0.0..=1.0).contains(&v) {
                            s.variance = v;
                        } else {
                            ip.warn(sp, "illegal variance value; the default is used");
                        }
                    }
                    _ => return Err(unexpected(ip, item, "camera", CAMERA_KEYWORDS)),
                },
                ItemKind::Block(inner) if inner.keyword == "normal" || inner.keyword == "bokeh" => {
                    crate::eval::scene::pigment::skip_block(ip, inner)?;
                    ip.warn(
                        item.span,
                        format!("camera {} is not supported; ignored", inner.keyword),
                    );
                }
                _ => {
                    check_ident(ip, item, "camera", CAMERA_KEYWORDS)?;
                    return Err(unexpected(ip, item, "camera", CAMERA_KEYWORDS));
                }
            }
        }
        let cam = resolve(&s, &mut diags);
        for d in diags {
            if d.is_error() {
                return Err(Diag::from(d));
            }
            ip.warn(d.span, d.message);
        }
        Ok(cam)
    }

    /// `#declare C = camera {...}`.
    pub fn camera_value<'a>(
        ip: &mut Interp<'a>,
        blk: &'a ast::Block,
        span: Span,
    ) -> Result<Value<'a>, Diag> {
        let camera = camera_block(ip, blk, span)?;
        Ok(Value::Camera(Box::new(CameraValue { camera })))
    }
}
