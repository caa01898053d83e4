//! Spheres.

use glam::DVec3;

use super::ShapeHit;
use super::error::{at_error, gamma, max_abs, refine};
use crate::render::ray::Ray;

/// A sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

impl Sphere {
    /// Nearest hit in `(tmin, tmax)`, in the numerically stable form of Ray Tracing Gems ch. 7: the
    /// discriminant from the distance of closest approach (no cancellation for distant or large
    /// spheres), the roots by the cancellation-free quadratic formula, and the accepted root refined
    /// onto the sphere by a Newton step.
    ///
    /// What we measured (callgrind, Whitted scene): two thirds of the sphere tests meet the sphere's
    /// line but have no root in range (behind the ray, beyond the nearest hit so far); refining
    /// both roots before the range test made a test cost 228 instructions against 73 before the
    /// refinement existed. The range test now comes first, on the unrefined roots, and only the
    /// accepted root is refined (kept unrefined if the step would leave the interval, so a hit is
    /// never lost to a last-bit change); its error bound is computed once.
    #[inline]
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let t = self.probe(ray, tmin, tmax)?;
        Some(self.finish(ray, t))
    }

    /// The `t` of [`Sphere::intersect`]'s hit, without its normal and error bound (closest-hit
    /// traversal asks this of every candidate and finishes only the winner).
    #[inline]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        self.prepared()
            .probe(ray, ray.dir.length_squared(), tmin, tmax)
    }

    /// The sphere with its squared radius, for queries that test it often.
    #[inline(always)]
    pub fn prepared(&self) -> PreparedSphere {
        PreparedSphere {
            center: self.center,
            r2: self.radius * self.radius,
        }
    }

    /// The hit at a `t` found by [`Sphere::probe`]: normal and error bound.
    #[inline]
    pub fn finish(&self, ray: &Ray, t: f64) -> ShapeHit {
        let p = ray.at(t);
        ShapeHit::new(t, p - self.center).with_error(self.error(ray, t))
    }

    /// The error bound of [`Sphere::finish`]'s hit at `t`, without its normal (the shadow walk
    /// steps past a crossing by it).
    #[inline(always)]
    pub fn error(&self, ray: &Ray, t: f64) -> f64 {
        let oc = ray.origin - self.center;
        let rel = oc + ray.dir * t;
        let residual = (rel.length() - self.radius).abs();
        residual
            + gamma(6) * (max_abs(rel) + self.radius.abs() + max_abs(ray.dir * t))
            + gamma(1) * (max_abs(ray.origin) + max_abs(self.center))
            + at_error(ray, t)
    }

    /// The nearer unrefined root in `(tmin, tmax)`: what [`Sphere::intersect`] accepts, without
    /// its refinement and error bound (shadow rays only ask whether there is one).
    #[inline(always)]
    pub fn root_in(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        let roots = self.prepared().roots(ray, ray.dir.length_squared())?;
        roots.first_in(tmin, tmax)
    }
}

/// A sphere as queries test it: its centre and squared radius (`radius * radius`, the value
/// [`Sphere`]'s tests compute each time). Every test below gives the bits [`Sphere`]'s do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedSphere {
    pub center: DVec3,
    pub r2: f64,
}

/// The two unrefined roots of a ray's line through a sphere, in the order its tests try them
/// (the nearer first; with a NaN root, the quotient `q / a` first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereRoots {
    pub first: f64,
    pub second: f64,
}

impl SphereRoots {
    /// The first root in `(tmin, tmax)`.
    #[inline(always)]
    pub fn first_in(&self, tmin: f64, tmax: f64) -> Option<f64> {
        if self.first > tmin && self.first < tmax {
            Some(self.first)
        } else if self.second > tmin && self.second < tmax {
            Some(self.second)
        } else {
            None
        }
    }
}

impl PreparedSphere {
    /// The roots of the ray's line (`a`: `ray.dir.length_squared()`), `None` when it misses,
    /// in the numerically stable form of Ray Tracing Gems ch. 7: the discriminant from the
    /// distance of closest approach (no cancellation for distant or large spheres), the roots by
    /// the cancellation-free quadratic formula.
    ///
    /// The tests are written for the cost of the common miss: the discriminant's sign test also
    /// rejects a NaN or zero `|dir|²`; a NaN `b` always makes `disc` NaN, so past the `disc` test
    /// `b` is a number and `copysign` gives what `signum` would; the roots are ordered by one
    /// comparison. None of this changes a returned bit (the tests module compares it with the
    /// straightforward form on random rays).
    #[inline(always)]
    pub fn roots(&self, ray: &Ray, a: f64) -> Option<SphereRoots> {
        let oc = ray.origin - self.center;
        let b = oc.dot(ray.dir);
        let l = oc - ray.dir * (b / a);
        let disc = a * (self.r2 - l.length_squared());
        // A NaN or zero `a` (the only values below the normal range a sum of squares can take
        // apart from subnormals, which work) makes `disc` NaN: `b / a` is NaN or infinite, so
        // `l` has a NaN or infinite component and `disc` is `0 · −∞`, `NaN · x` or NaN. So this
        // one test rejects them, and only an infinite `a` needs its own test, off the miss path.
        if disc.is_nan() || disc < 0.0 || a == f64::INFINITY {
            return None;
        }
        // `signum(b) · √disc` up to the sign of a zero, which only matters when `b` is a zero too,
        // and then `q` is a zero of either sign: both roots are 0.
        let q = -(b + disc.sqrt().copysign(b));
        if q == 0.0 {
            return Some(SphereRoots {
                first: 0.0,
                second: 0.0,
            });
        }
        let c = oc.length_squared() - self.r2;
        let (x, y) = (c / q, q / a);
        // The nearer root first; with a NaN root, `y` first (as the sorted pair would be).
        Some(if x <= y {
            SphereRoots {
                first: x,
                second: y,
            }
        } else {
            SphereRoots {
                first: y,
                second: x,
            }
        })
    }

    /// [`Sphere::probe`] (`a`: `ray.dir.length_squared()`): the nearer root in `(tmin, tmax)`,
    /// refined onto the sphere (see [`Sphere::intersect`]).
    #[inline(always)]
    pub fn probe(&self, ray: &Ray, a: f64, tmin: f64, tmax: f64) -> Option<f64> {
        let t = self.roots(ray, a)?.first_in(tmin, tmax)?;
        Some(self.refined(ray, t, tmin, tmax))
    }

    /// The root `t` (in `(tmin, tmax)`) after one Newton step onto the sphere, if the step
    /// stays in the interval.
    #[inline(always)]
    pub fn refined(&self, ray: &Ray, t: f64, tmin: f64, tmax: f64) -> f64 {
        let tr = self.newton(ray, t);
        if tr > tmin && tr < tmax { tr } else { t }
    }

    /// The root `t` after one Newton step onto the sphere, before [`PreparedSphere::refined`]'s
    /// interval test (which walks along a ray's hits can then repeat for each interval).
    #[inline(always)]
    pub fn newton(&self, ray: &Ray, t: f64) -> f64 {
        let oc = ray.origin - self.center;
        let r2 = self.r2;
        refine(t, |t: f64| {
            let p = oc + ray.dir * t;
            (p.length_squared() - r2, 2.0 * p.dot(ray.dir))
        })
    }

    /// Whether `p` is inside ([`Shape::inside`](super::Shape::inside) of the sphere).
    #[inline(always)]
    pub fn inside(&self, p: DVec3) -> bool {
        (p - self.center).length_squared() < self.r2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `root_in` as it was written before its tests were reordered for the miss path: the
    /// reference the fast form must match bit for bit.
    fn reference_root_in(s: &Sphere, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        let oc = ray.origin - s.center;
        let a = ray.dir.length_squared();
        if a.is_nan() || a <= 0.0 || a.is_infinite() {
            return None;
        }
        let b = oc.dot(ray.dir);
        let l = oc - ray.dir * (b / a);
        let r2 = s.radius * s.radius;
        let disc = a * (r2 - l.length_squared());
        if disc.is_nan() || disc < 0.0 {
            return None;
        }
        let q = -(b + b.signum() * disc.sqrt());
        let c = oc.length_squared() - r2;
        let (t0, t1) = if q == 0.0 {
            (0.0, 0.0)
        } else {
            let (x, y) = (c / q, q / a);
            if x <= y { (x, y) } else { (y, x) }
        };
        if t0 > tmin && t0 < tmax {
            Some(t0)
        } else if t1 > tmin && t1 < tmax {
            Some(t1)
        } else {
            None
        }
    }

    /// `probe` as it was, on the reference roots.
    fn reference_probe(s: &Sphere, ray: &Ray, tmin: f64, tmax: f64) -> Option<f64> {
        let t = reference_root_in(s, ray, tmin, tmax)?;
        let oc = ray.origin - s.center;
        let r2 = s.radius * s.radius;
        let tr = refine(t, |t: f64| {
            let p = oc + ray.dir * t;
            (p.length_squared() - r2, 2.0 * p.dot(ray.dir))
        });
        Some(if tr > tmin && tr < tmax { tr } else { t })
    }

    use crate::render::tests::Gen;

    /// A sphere and a ray in one of the configurations that matter: origin far away, near, on
    /// the surface or inside; aimed at the sphere, past it, grazing it; radii and directions of
    /// any scale; and now and then a degenerate number.
    fn case(g: &mut Gen) -> (Sphere, Ray, f64, f64) {
        let radius = match g.below(10) {
            0 => g.scale(-300.0, -100.0),
            1 => g.scale(100.0, 160.0),
            2 => g.scale(160.0, 300.0),
            _ => g.scale(-4.0, 7.0),
        } * if g.below(20) == 0 { -1.0 } else { 1.0 };
        let center = g.unit() * g.scale(-3.0, 8.0) * (g.below(4) as f64);
        let r = radius.abs();
        let origin = match g.below(5) {
            0 => center + g.unit() * r * g.scale(0.0, 10.0),
            1 => center + g.unit() * r,
            2 => center + g.unit() * r * g.uniform(),
            3 => center + g.unit() * r * (1.0 + (g.uniform() - 0.5) * 1e-12),
            _ => center + g.unit() * r * (1.0 + g.scale(-6.0, 1.0)),
        };
        // Aim at a point around the sphere: inside it, on its rim (grazing) or beyond.
        let target = match g.below(4) {
            0 => center + g.unit() * r * g.uniform(),
            1 => {
                let to = (center - origin).normalize_or_zero();
                let side = g.unit().reject_from(to).normalize_or_zero();
                center + side * r * (1.0 + (g.uniform() - 0.5) * g.scale(-16.0, -2.0))
            }
            2 => center + g.unit() * r * g.scale(0.0, 3.0),
            _ => origin + g.unit(),
        };
        let mut dir = (target - origin).normalize_or_zero();
        if g.below(3) == 0 {
            dir *= g.scale(-200.0, 200.0);
        }
        if g.below(50) == 0 {
            dir = g.unit() * g.special(1.0);
        }
        let (tmin, tmax) = match g.below(5) {
            0 => (0.0, f64::INFINITY),
            1 => (1e-6, g.scale(-3.0, 8.0)),
            2 => (-g.scale(-3.0, 3.0), g.scale(-3.0, 3.0)),
            3 => (g.special(1e-9), g.special(1e9)),
            _ => (g.scale(-12.0, -3.0), f64::INFINITY),
        };
        let sphere = Sphere {
            center: if g.below(100) == 0 {
                center * g.special(1.0)
            } else {
                center
            },
            radius: g.special(radius),
        };
        (sphere, Ray::new(origin, dir), tmin, tmax)
    }

    fn bits(t: Option<f64>) -> Option<u64> {
        t.map(f64::to_bits)
    }

    #[test]
    fn fast_probe_matches_the_reference_bit_for_bit() {
        let mut g = Gen(0x5EED_5EED);
        let (mut hits, mut misses) = (0, 0);
        for i in 0..400_000 {
            let (s, ray, tmin, tmax) = case(&mut g);
            let want = reference_root_in(&s, &ray, tmin, tmax);
            assert_eq!(
                bits(s.root_in(&ray, tmin, tmax)),
                bits(want),
                "root_in, case {i}: {s:?} {ray:?} ({tmin}, {tmax})"
            );
            assert_eq!(
                bits(s.probe(&ray, tmin, tmax)),
                bits(reference_probe(&s, &ray, tmin, tmax)),
                "probe, case {i}: {s:?} {ray:?} ({tmin}, {tmax})"
            );
            if want.is_some() {
                hits += 1
            } else {
                misses += 1
            }
        }
        // The cases must exercise both outcomes in bulk, or the comparison proves little.
        assert!(
            hits > 100_000 && misses > 100_000,
            "{hits} hits, {misses} misses"
        );
    }
}
