//! Axis-aligned boxes and rays in f64, and conservative rounding of boxes to f32.

use glam::{DAffine3, DVec3};

/// An axis-aligned box in f64. A box with `min > max` on some axis is empty.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Lower corner.
    pub min: DVec3,
    /// Upper corner.
    pub max: DVec3,
}

impl Aabb {
    /// The empty box: the identity of [`Aabb::union`].
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };

    /// The box from `min` to `max`.
    pub fn new(min: DVec3, max: DVec3) -> Aabb {
        Aabb { min, max }
    }

    /// The smallest box holding all `points` (empty for no points).
    pub fn from_points(points: impl IntoIterator<Item = DVec3>) -> Aabb {
        points.into_iter().fold(Aabb::EMPTY, Aabb::grow)
    }

    /// The smallest box holding `self` and `other`.
    pub fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The smallest box holding `self` and the point `p`.
    pub fn grow(self, p: DVec3) -> Aabb {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    /// Whether the box holds no point.
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y && self.min.z <= self.max.z)
    }

    /// Whether `p` lies in the closed box.
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// The centre of the box.
    pub fn centroid(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    /// Edge lengths (negative on an empty axis).
    pub fn extent(&self) -> DVec3 {
        self.max - self.min
    }

    /// Surface area; 0 for an empty box.
    pub fn surface_area(&self) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        let e = self.extent();
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }

    /// A box holding the image of `self` under `m` (Arvo's method: exact for affine maps up to
    /// rounding, which is outward-padded by a relative 2⁻⁵⁰ so the result stays conservative).
    pub fn transformed(&self, m: &DAffine3) -> Aabb {
        if self.is_empty() {
            return Aabb::EMPTY;
        }
        let mut min = m.translation;
        let mut max = m.translation;
        let cols = [m.matrix3.x_axis, m.matrix3.y_axis, m.matrix3.z_axis];
        for (j, col) in cols.iter().enumerate() {
            let a = *col * self.min[j];
            let b = *col * self.max[j];
            min += a.min(b);
            max += a.max(b);
        }
        // Four roundings per coordinate at most; pad by a few ulps of the magnitudes involved.
        let pad = (min.abs().max(max.abs())) * (8.0 * f64::EPSILON);
        Aabb {
            min: min - pad,
            max: max + pad,
        }
    }
}

/// A ray `origin + t * dir`. `dir` need not be normalised; distances are in units of `dir`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Origin.
    pub origin: DVec3,
    /// Direction (not necessarily unit length, never zero).
    pub dir: DVec3,
}

impl Ray {
    /// The ray from `origin` along `dir`.
    pub fn new(origin: DVec3, dir: DVec3) -> Ray {
        Ray { origin, dir }
    }

    /// The point at distance `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// The largest f32 not above `x` (so a box lower bound only grows outward).
#[inline(always)]
pub(crate) fn f32_down(x: f64) -> f32 {
    let r = x as f32;
    if f64::from(r) > x {
        // r is above x, so neither −∞ nor NaN: its predecessor by bits (negative ones count up).
        let b = r.to_bits();
        f32::from_bits(if r == 0.0 {
            0x8000_0001
        } else if b >> 31 == 0 {
            b - 1
        } else {
            b + 1
        })
    } else {
        r
    }
}

/// The smallest f32 not below `x`.
#[inline(always)]
pub(crate) fn f32_up(x: f64) -> f32 {
    let r = x as f32;
    if f64::from(r) < x {
        // r is below x, so neither +∞ nor NaN: its successor by bits (negative ones count down).
        let b = r.to_bits();
        f32::from_bits(if r == 0.0 {
            1
        } else if b >> 31 == 0 {
            b + 1
        } else {
            b - 1
        })
    } else {
        r
    }
}

/// γ(n) = n·u / (1 − n·u) for f64 (u = 2⁻⁵³): the relative error bound of n roundings.
pub(crate) const fn gamma(n: u32) -> f64 {
    let nu = n as f64 * (f64::EPSILON * 0.5);
    nu / (1.0 - nu)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f32_rounding_is_conservative() {
        for &x in &[
            0.1, -0.1, 1.0, 1e-40, -1e-40, 3.0e38, 1e300, -1e300, 123456.789,
        ] {
            assert!(f64::from(f32_down(x)) <= x, "{x}");
            assert!(f64::from(f32_up(x)) >= x, "{x}");
            assert!(f64::from(f32_up(x)) - f64::from(f32_down(x)) >= 0.0);
        }
        assert_eq!(f32_down(0.5), 0.5);
        assert_eq!(f32_up(0.5), 0.5);
        assert_eq!(f32_down(f64::INFINITY), f32::INFINITY);
        assert_eq!(f32_up(f64::NEG_INFINITY), f32::NEG_INFINITY);
    }

    #[test]
    fn f32_rounding_is_the_neighbouring_f32() {
        // The bit-twiddled steps agree with the standard library's next_up / next_down.
        let mut xs = vec![
            0.0,
            -0.0,
            1e-50,
            -1e-50,
            1e-45,
            -1e-45,
            1e-39,
            -1e-39,
            1e39,
            -1e39,
            1e300,
            -1e300,
            f64::from(f32::MAX) * (1.0 + 1e-12),
            -f64::from(f32::MAX) * (1.0 + 1e-12),
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..10_000 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            xs.push(f64::from_bits(state));
        }
        for x in xs {
            let r = x as f32;
            let down = if f64::from(r) > x { r.next_down() } else { r };
            let up = if f64::from(r) < x { r.next_up() } else { r };
            assert_eq!(f32_down(x).to_bits(), down.to_bits(), "{x:e}");
            assert_eq!(f32_up(x).to_bits(), up.to_bits(), "{x:e}");
        }
    }

    #[test]
    fn transformed_box_holds_transformed_corners() {
        let b = Aabb::new(DVec3::new(-1.0, 0.5, 2.0), DVec3::new(3.0, 1.5, 2.25));
        let m = DAffine3::from_scale_rotation_translation(
            DVec3::new(2.0, 0.3, 5.0),
            glam::DQuat::from_euler(glam::EulerRot::XYZ, 0.3, 1.1, -0.7),
            DVec3::new(10.0, -3.0, 1e5),
        );
        let t = b.transformed(&m);
        for i in 0..8 {
            let c = DVec3::new(
                if i & 1 == 0 { b.min.x } else { b.max.x },
                if i & 2 == 0 { b.min.y } else { b.max.y },
                if i & 4 == 0 { b.min.z } else { b.max.z },
            );
            assert!(t.contains(m.transform_point3(c)));
        }
    }
}
