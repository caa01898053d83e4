//! Affine transforms with their inverses, composed in POV-Ray's written order.

use glam::{DAffine3, DMat3, DVec3};

/// An affine map from some local space to its parent space, with its inverse kept alongside so that
/// rays and pattern points can be taken back without inverting per use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform {
    /// Local → parent (for an object: object → world).
    pub forward: DAffine3,
    /// Parent → local.
    pub inverse: DAffine3,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    /// The identity.
    pub const IDENTITY: Transform = Transform {
        forward: DAffine3::IDENTITY,
        inverse: DAffine3::IDENTITY,
    };

    /// From a forward map; `None` if it is singular (the interpreter reports that).
    pub fn from_affine(forward: DAffine3) -> Option<Transform> {
        let det = forward.matrix3.determinant();
        if !det.is_finite() || det.abs() < 1e-300 {
            return None;
        }
        Some(Transform {
            forward,
            inverse: forward.inverse(),
        })
    }

    /// `translate v`.
    pub fn translate(v: DVec3) -> Transform {
        Transform {
            forward: DAffine3::from_translation(v),
            inverse: DAffine3::from_translation(-v),
        }
    }

    /// `scale v` (components equal to 0 must be replaced by 1 before, as POV-Ray does with a warning).
    pub fn scale(v: DVec3) -> Transform {
        Transform {
            forward: DAffine3::from_scale(v),
            inverse: DAffine3::from_scale(v.recip()),
        }
    }

    /// `rotate <a, b, c>` in degrees: about x by a, then y by b, then z by c, with POV-Ray's
    /// left-handed sense (semantics reference §5.3).
    pub fn rotate(degrees: DVec3) -> Transform {
        let r = rotate_x(degrees.x.to_radians());
        let r = rotate_y(degrees.y.to_radians()) * r;
        let r = rotate_z(degrees.z.to_radians()) * r;
        let forward = DAffine3::from_mat3(r);
        Transform {
            forward,
            inverse: DAffine3::from_mat3(r.transpose()),
        }
    }

    /// Rotation about an arbitrary axis through the origin by `degrees` (same sense as `rotate`).
    pub fn axis_rotate(axis: DVec3, degrees: f64) -> Transform {
        let a = axis.normalize_or_zero();
        if a == DVec3::ZERO {
            return Transform::IDENTITY;
        }
        // POV-Ray's row-vector formulas written as column matrices are glam's rotations with the same
        // angle (checked by `vaxis_rotate(x, y, 90) = −z` in the tests).
        let m = DMat3::from_axis_angle(a, degrees.to_radians());
        Transform {
            forward: DAffine3::from_mat3(m),
            inverse: DAffine3::from_mat3(m.transpose()),
        }
    }

    /// POV-Ray's `matrix <m00..m32>` (12 numbers, rows of the 4×3 row-vector matrix).
    pub fn pov_matrix(m: [f64; 12]) -> Option<Transform> {
        let cols = DMat3::from_cols(
            DVec3::new(m[0], m[1], m[2]),
            DVec3::new(m[3], m[4], m[5]),
            DVec3::new(m[6], m[7], m[8]),
        );
        Transform::from_affine(DAffine3::from_mat3_translation(
            cols,
            DVec3::new(m[9], m[10], m[11]),
        ))
    }

    /// First `self`, then `next` (the order in which modifiers are written).
    pub fn then(&self, next: &Transform) -> Transform {
        Transform {
            forward: next.forward * self.forward,
            inverse: self.inverse * next.inverse,
        }
    }

    /// The inverse transform.
    pub fn inverted(&self) -> Transform {
        Transform {
            forward: self.inverse,
            inverse: self.forward,
        }
    }

    /// Whether this is (exactly) the identity.
    pub fn is_identity(&self) -> bool {
        self.forward == DAffine3::IDENTITY
    }

    /// Maps a point.
    pub fn point(&self, p: DVec3) -> DVec3 {
        self.forward.transform_point3(p)
    }

    /// Maps a direction.
    pub fn vector(&self, v: DVec3) -> DVec3 {
        self.forward.transform_vector3(v)
    }

    /// Maps a surface normal (transposed inverse); not normalized.
    pub fn normal(&self, n: DVec3) -> DVec3 {
        self.inverse.matrix3.transpose() * n
    }
}

fn rotate_x(a: f64) -> DMat3 {
    let (s, c) = a.sin_cos();
    // y' = y c − z s, z' = y s + z c
    DMat3::from_cols(DVec3::X, DVec3::new(0.0, c, s), DVec3::new(0.0, -s, c))
}

fn rotate_y(a: f64) -> DMat3 {
    let (s, c) = a.sin_cos();
    // x' = x c + z s, z' = −x s + z c
    DMat3::from_cols(DVec3::new(c, 0.0, -s), DVec3::Y, DVec3::new(s, 0.0, c))
}

fn rotate_z(a: f64) -> DMat3 {
    let (s, c) = a.sin_cos();
    // x' = x c − y s, y' = x s + y c
    DMat3::from_cols(DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0), DVec3::Z)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotations_match_povray() {
        // Values from the semantics reference §5.3 (verified against POV-Ray's vrotate).
        assert!(close(
            Transform::rotate(DVec3::new(90.0, 0.0, 0.0)).point(DVec3::Y),
            DVec3::Z
        ));
        assert!(close(
            Transform::rotate(DVec3::new(0.0, 90.0, 0.0)).point(DVec3::X),
            -DVec3::Z
        ));
        assert!(close(
            Transform::rotate(DVec3::new(0.0, 90.0, 0.0)).point(DVec3::Z),
            DVec3::X
        ));
        assert!(close(
            Transform::rotate(DVec3::new(0.0, 0.0, 90.0)).point(DVec3::X),
            DVec3::Y
        ));
        assert!(close(
            Transform::rotate(DVec3::new(90.0, 90.0, 0.0)).point(DVec3::Y),
            DVec3::X
        ));
        assert!(close(
            Transform::rotate(DVec3::new(90.0, 0.0, 90.0)).point(DVec3::Z),
            DVec3::X
        ));
        assert!(close(
            Transform::axis_rotate(DVec3::Y, 90.0).point(DVec3::X),
            -DVec3::Z
        ));
    }

    #[test]
    fn composition_is_in_written_order() {
        // sphere{0,1 translate x*2 rotate z*90} ends at (0,2,0)
        let t = Transform::translate(DVec3::X * 2.0).then(&Transform::rotate(DVec3::Z * 90.0));
        assert!(close(t.point(DVec3::ZERO), DVec3::new(0.0, 2.0, 0.0)));
        let t = Transform::rotate(DVec3::Z * 90.0).then(&Transform::translate(DVec3::X * 2.0));
        assert!(close(t.point(DVec3::ZERO), DVec3::new(2.0, 0.0, 0.0)));
        assert!(close(
            t.inverse.transform_point3(DVec3::new(2.0, 0.0, 0.0)),
            DVec3::ZERO
        ));
    }

    #[test]
    fn pov_matrix_rows() {
        let t = Transform::pov_matrix([1., 0., 0., 0., 1., 0., 0., 0., 1., 3., 4., 5.]).unwrap();
        assert!(close(t.point(DVec3::ZERO), DVec3::new(3.0, 4.0, 5.0)));
        let shear =
            Transform::pov_matrix([1., 0., 0., 1., 1., 0., 0., 0., 1., 0., 0., 0.]).unwrap();
        assert!(close(
            shear.point(DVec3::new(0.0, 1.0, 0.0)),
            DVec3::new(1.0, 1.0, 0.0)
        ));
    }
}
