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

/// A transform that is most often the identity, kept out of line: pigments are moved and cloned
/// several times while the interpreter builds each object, and an inline [`Transform`] was 192 of
/// a pigment's 408 bytes (24 M instructions of `memcpy` on the 10,000-sphere scene).
///
/// The identity is stored without its matrices; any other transform is boxed. Only a transform whose
/// bits are the identity's is stored as the identity, so reading one back gives exactly what was
/// stored (a `-0.0` entry stays `-0.0`).
#[derive(Debug, Clone, Default)]
pub struct Placement(Option<Box<Transform>>);

impl Placement {
    /// The identity.
    pub const IDENTITY: Placement = Placement(None);

    /// Keeps `t` (without an allocation if it is bit for bit the identity).
    pub fn new(t: Transform) -> Placement {
        if t.is_bitwise_identity() {
            Placement::IDENTITY
        } else {
            Placement(Some(Box::new(t)))
        }
    }

    /// The transform.
    pub fn get(&self) -> &Transform {
        self.0.as_deref().unwrap_or(&Transform::IDENTITY)
    }

    /// First `self`, then `next` (computed as [`Transform::then`] computes it).
    pub fn then(&self, next: &Transform) -> Placement {
        Placement::new(self.get().then(next))
    }
}

impl PartialEq for Placement {
    fn eq(&self, other: &Placement) -> bool {
        self.get() == other.get()
    }
}

impl From<Transform> for Placement {
    fn from(t: Transform) -> Placement {
        Placement::new(t)
    }
}

impl Transform {
    /// Whether every number of both maps has the identity's bits (`is_identity` also takes `-0.0`).
    fn is_bitwise_identity(&self) -> bool {
        let same = |a: &DAffine3| {
            a.to_cols_array()
                .iter()
                .zip(DAffine3::IDENTITY.to_cols_array())
                .all(|(x, y)| x.to_bits() == y.to_bits())
        };
        same(&self.forward) && same(&self.inverse)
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
    fn placement_keeps_the_exact_transform() {
        assert_eq!(Placement::new(Transform::IDENTITY).0, None);
        assert_eq!(Placement::IDENTITY.get(), &Transform::IDENTITY);
        let t = Transform::translate(DVec3::new(1.0, 2.0, 3.0));
        let p = Placement::new(t);
        assert!(p.0.is_some());
        assert_eq!(p.get(), &t);
        // A negative zero is not the identity's bits: it is kept, not replaced by +0.
        let z = Transform::translate(DVec3::new(0.0, -0.0, 0.0));
        let pz = Placement::new(z);
        assert_eq!(
            pz.get().forward.translation.y.to_bits(),
            (-0.0f64).to_bits()
        );
        // `then` gives the bits `Transform::then` gives.
        let r = Transform::rotate(DVec3::new(10.0, 20.0, 30.0));
        let a = Placement::IDENTITY.then(&r).then(&t);
        let b = Transform::IDENTITY.then(&r).then(&t);
        assert_eq!(
            a.get().forward.to_cols_array().map(f64::to_bits),
            b.forward.to_cols_array().map(f64::to_bits)
        );
        assert_eq!(
            a.get().inverse.to_cols_array().map(f64::to_bits),
            b.inverse.to_cols_array().map(f64::to_bits)
        );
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
