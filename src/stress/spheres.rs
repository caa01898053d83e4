//! Figure group 3, far and huge spheres: the distance of computed hit points from the true sphere,
//! measured in double-double arithmetic, for whitted's sphere routine and for the textbook
//! quadratic (`b² − 4ac`), and whether the reported error bound holds.

use glam::DVec3;

use super::Rng;
use crate::render::ray::Ray;
use crate::render::shapes::Sphere;

/// An unevaluated sum `hi + lo` with `|lo| ≤ ulp(hi)/2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// `a + b` exactly (Knuth's two-sum).
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    Dd { hi: s, lo: e }
}

/// `a · b` exactly (with a fused multiply-add).
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd {
        hi: p,
        lo: a.mul_add(b, -p),
    }
}

impl Dd {
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.hi, o.hi);
        let lo = s.lo + self.lo + o.lo;
        two_sum(s.hi, lo)
    }

    fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.hi, o.hi);
        let lo = p.lo + self.hi * o.lo + self.lo * o.hi;
        two_sum(p.hi, lo)
    }

    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

/// Distance of `p` from the sphere (positive outside), to about 30 significant digits of `F =
/// |p − c|² − r²` divided by `|p − c| + r`.
pub fn sphere_distance(p: DVec3, center: DVec3, radius: f64) -> f64 {
    let mut f = two_prod(radius, radius).neg();
    let mut len2 = 0.0;
    for k in 0..3 {
        let d = two_sum(p[k], -center[k]);
        f = f.add(d.mul(d));
        len2 += d.hi * d.hi;
    }
    (f.hi + f.lo) / (len2.sqrt() + radius)
}

/// The textbook intersection: `t = (−b − √(b² − 4ac)) / 2a`, nearest root in front.
pub fn naive_sphere_t(ray: &Ray, center: DVec3, radius: f64) -> Option<f64> {
    let oc = ray.origin - center;
    let a = ray.dir.dot(ray.dir);
    let b = 2.0 * oc.dot(ray.dir);
    let c = oc.dot(oc) - radius * radius;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    let t0 = (-b - s) / (2.0 * a);
    let t1 = (-b + s) / (2.0 * a);
    [t0, t1].into_iter().find(|&t| t > 0.0)
}

/// Figures of one sphere configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereRow {
    pub name: String,
    pub radius: f64,
    pub distance: f64,
    pub rays: usize,
    /// Rays whitted's routine missed although they aim at a point of the sphere.
    pub misses: usize,
    /// Largest distance of a hit point from the sphere, whitted.
    pub max_error: f64,
    /// Largest reported bound (for scale).
    pub max_bound: f64,
    /// Hits whose true distance exceeds the reported bound.
    pub bound_violations: usize,
    /// The textbook quadratic: misses and largest distance.
    pub naive_misses: usize,
    pub naive_max_error: f64,
}

/// Rays from `eye` to random points of the sphere's near side (within `cap` radians of the point
/// nearest the eye), hit by both routines.
pub fn measure(
    name: &str,
    center: DVec3,
    radius: f64,
    eye: DVec3,
    cap: f64,
    rays: usize,
) -> SphereRow {
    let sphere = Sphere { center, radius };
    let mut rng = Rng::new(0x5F_E4E5);
    let axis = (eye - center).normalize();
    let mut row = SphereRow {
        name: name.to_string(),
        radius,
        distance: (eye - center).length(),
        rays,
        misses: 0,
        max_error: 0.0,
        max_bound: 0.0,
        bound_violations: 0,
        naive_misses: 0,
        naive_max_error: 0.0,
    };
    for _ in 0..rays {
        // A point on the cap around `axis`: polar angle up to `cap`, any azimuth.
        let (u, v) = basis(axis);
        let theta = cap * rng.uniform();
        let phi = std::f64::consts::TAU * rng.uniform();
        let n = axis * theta.cos() + (u * phi.cos() + v * phi.sin()) * theta.sin();
        let target = center + n * radius;
        let ray = Ray::new(eye, (target - eye).normalize());
        match sphere.intersect(&ray, 0.0, f64::INFINITY) {
            Some(h) => {
                let e = sphere_distance(ray.at(h.t), center, radius).abs();
                row.max_error = row.max_error.max(e);
                row.max_bound = row.max_bound.max(h.error);
                if e > h.error {
                    row.bound_violations += 1;
                }
            }
            None => row.misses += 1,
        }
        match naive_sphere_t(&ray, center, radius) {
            Some(t) => {
                let e = sphere_distance(ray.at(t), center, radius).abs();
                row.naive_max_error = row.naive_max_error.max(e);
            }
            None => row.naive_misses += 1,
        }
    }
    row
}

/// Two unit vectors perpendicular to the unit `a` and to each other.
fn basis(a: DVec3) -> (DVec3, DVec3) {
    let helper = if a.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = a.cross(helper).normalize();
    (u, a.cross(u))
}

/// The configurations of the figures.
pub fn rows(rays: usize) -> Vec<SphereRow> {
    vec![
        measure(
            "radius 1 at distance 1e4",
            DVec3::new(3e3, -4e3, 1e4 * (1.0f64 - 0.09 - 0.16).sqrt()),
            1.0,
            DVec3::ZERO,
            1.2,
            rays,
        ),
        measure(
            "radius 1e3 at distance 1e7",
            DVec3::new(0.0, 6e6, 8e6),
            1e3,
            DVec3::ZERO,
            1.2,
            rays,
        ),
        measure(
            "radius 1e6 ground, eye 2 above it",
            DVec3::new(0.0, -1e6, 0.0),
            1e6,
            DVec3::new(0.0, 2.0, -6.0),
            5e-5,
            rays,
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_double_distance() {
        // A point 1e-12 outside a sphere of radius 1e6: f64 alone gives 0 or an ulp of 1e12.
        let p = DVec3::new(1e6 + 1e-10, 0.0, 0.0);
        let d = sphere_distance(p, DVec3::ZERO, 1e6);
        assert!((d - (p.x - 1e6)).abs() < 1e-20, "{d}");
        let q = DVec3::new(0.6, 0.8, 0.0);
        assert!(sphere_distance(q, DVec3::ZERO, 1.0).abs() < 1e-16);
    }

    #[test]
    fn whitted_beats_the_textbook_far_away() {
        let r = measure("far", DVec3::new(0.0, 0.0, 1e4), 1.0, DVec3::ZERO, 1.2, 500);
        assert_eq!((r.misses, r.bound_violations), (0, 0), "{r:?}");
        assert!(r.max_error < 1e-11, "{r:?}");
        assert!(r.naive_max_error > 10.0 * r.max_error, "{r:?}");
    }
}
