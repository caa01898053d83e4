//! Algebraic surfaces: `quadric` (baked into render space, as POV-Ray transforms its coefficients)
//! and `poly`/`cubic`/`quartic` (a polynomial in three variables, solved along the ray in object
//! space by real-root isolation in f64).

use glam::{DAffine3, DMat4, DVec3};
use std::cmp::Ordering;

use super::error::{at_error, gamma, max_abs, refine};
use super::{ShapeHit, poly};
use crate::render::ray::{Aabb, Ray};

/// POV-Ray's quadric ignores hits closer than this to the ray origin (world distance).
const QUADRIC_DEPTH_TOLERANCE: f64 = 1e-6;
/// POV-Ray's `MAX_DISTANCE`: quadric hits beyond are dropped.
const QUADRIC_MAX_DISTANCE: f64 = 1e7;
/// POV-Ray's poly ignores roots closer than this to the ray origin (object-space distance along
/// the normalized object ray); its solver also drops a root this close to 0.
const POLY_DEPTH_TOLERANCE: f64 = 1e-4;
/// POV-Ray's poly counts a point as inside where the polynomial is below this (not below 0).
const POLY_INSIDE_TOLERANCE: f64 = 1e-4;
/// POV-Ray's solver treats leading coefficients below this as zero (lowering the degree): along
/// such directions the far roots are lost in POV-Ray too.
const SMALL_ENOUGH: f64 = 1e-10;

/// `p·A·p + 2 b·p + c = 0` with `A` symmetric; inside where the left side is `<= 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Quadric {
    /// Rows of the symmetric quadratic part.
    pub a: [DVec3; 3],
    /// Half the linear coefficients.
    pub b: DVec3,
    pub c: f64,
}

impl Quadric {
    /// From POV-Ray's coefficients `<A,B,C>` (x², y², z²), `<D,E,F>` (xy, xz, yz), `<G,H,I>`
    /// (x, y, z) and `J`.
    pub fn new(square: DVec3, mixed: DVec3, linear: DVec3, constant: f64) -> Quadric {
        let (d, e, f) = (mixed.x * 0.5, mixed.y * 0.5, mixed.z * 0.5);
        Quadric {
            a: [
                DVec3::new(square.x, d, e),
                DVec3::new(d, square.y, f),
                DVec3::new(e, f, square.z),
            ],
            b: linear * 0.5,
            c: constant,
        }
    }

    fn matrix(&self) -> DMat4 {
        DMat4::from_cols(
            self.a[0].extend(self.b.x),
            self.a[1].extend(self.b.y),
            self.a[2].extend(self.b.z),
            self.b.extend(self.c),
        )
    }

    /// The same surface in the space `render_from_object` maps to, given its inverse: `Q' =
    /// M⁻ᵀ Q M⁻¹` on the 4×4 symmetric matrix (exactly what transforming every point does).
    pub fn transformed(&self, object_from_render: &DAffine3) -> Quadric {
        let inv = DMat4::from(*object_from_render);
        let q = inv.transpose() * self.matrix() * inv;
        // Symmetrize: the product is symmetric up to rounding.
        let s = |i: usize, j: usize| 0.5 * (q.col(i)[j] + q.col(j)[i]);
        Quadric {
            a: [
                DVec3::new(s(0, 0), s(0, 1), s(0, 2)),
                DVec3::new(s(1, 0), s(1, 1), s(1, 2)),
                DVec3::new(s(2, 0), s(2, 1), s(2, 2)),
            ],
            b: DVec3::new(s(0, 3), s(1, 3), s(2, 3)),
            c: s(3, 3),
        }
    }

    fn apply(&self, p: DVec3) -> DVec3 {
        DVec3::new(self.a[0].dot(p), self.a[1].dot(p), self.a[2].dot(p))
    }

    /// The quadric's value at `p`.
    pub fn value(&self, p: DVec3) -> f64 {
        p.dot(self.apply(p) + 2.0 * self.b) + self.c
    }

    /// The gradient at `p` (the outward normal, not normalized).
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        2.0 * (self.apply(p) + self.b)
    }

    /// The size of the terms the value at `p` is made of (for rounding bounds).
    fn magnitude(&self, p: DVec3) -> f64 {
        let q = p.abs();
        let aa = DVec3::new(
            self.a[0].abs().dot(q),
            self.a[1].abs().dot(q),
            self.a[2].abs().dot(q),
        );
        q.dot(aa + 2.0 * self.b.abs()) + self.c.abs()
    }

    /// Inside (the surface included, as POV-Ray).
    pub fn inside(&self, p: DVec3) -> bool {
        self.value(p) <= 0.0
    }

    /// Bounds of the solid: finite only for an ellipsoid (positive definite quadratic part), whose
    /// box is exact. Other quadrics are unbounded (or bound an unbounded inside).
    pub fn bounds(&self) -> Option<Aabb> {
        let [r0, r1, r2] = self.a;
        // Sylvester's test, with a margin: a rotated cylinder's singular matrix comes out with a
        // determinant of rounding size and either sign, and an ellipsoid too thin to pass (axes
        // beyond 1:30000) is merely left unbounded.
        let size = max_abs(r0).max(max_abs(r1)).max(max_abs(r2));
        let m2 = r0.x * r1.y - r0.y * r1.x;
        let det = r0.dot(r1.cross(r2));
        const MARGIN: f64 = 1e-9;
        if !(r0.x > MARGIN * size && m2 > MARGIN * size * size && det > MARGIN * size.powi(3)) {
            return None;
        }
        let inv = glam::DMat3::from_cols(r0, r1, r2).inverse();
        let center = -(inv * self.b);
        // (p − centre)·A·(p − centre) = k on the surface.
        let k = self.b.dot(inv * self.b) - self.c;
        if k.partial_cmp(&0.0) != Some(Ordering::Greater) {
            return Some(Aabb::EMPTY);
        }
        let half = DVec3::new(inv.x_axis.x, inv.y_axis.y, inv.z_axis.z) * k;
        let half = DVec3::new(half.x.sqrt(), half.y.sqrt(), half.z.sqrt());
        // Widened by the rounding of the inverse (relative 1e-7 at the margin's condition).
        let pad = 1e-6 * (max_abs(center) + max_abs(half));
        let b = Aabb::new(center - half - pad, center + half + pad);
        b.is_finite().then_some(b)
    }

    /// The nearest hit in `(tmin, tmax)`, with POV-Ray's depth limits.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let len = ray.dir.length();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let lo = tmin.max(QUADRIC_DEPTH_TOLERANCE / len);
        let hi = tmax.min(QUADRIC_MAX_DISTANCE / len);
        let (o, d) = (ray.origin, ray.dir);
        let ad = self.apply(d);
        let qa = d.dot(ad);
        let qb = d.dot(self.apply(o) + self.b);
        let qc = self.value(o);
        let (r0, r1) = if qa != 0.0 {
            let disc = qb * qb - qa * qc;
            // POV-Ray: a tangent ray (zero discriminant) misses.
            if disc.partial_cmp(&0.0) != Some(Ordering::Greater) {
                return None;
            }
            let q = -(qb + qb.signum() * disc.sqrt());
            let (x, y) = (q / qa, qc / q);
            if x <= y { (x, y) } else { (y, x) }
        } else {
            if qb == 0.0 {
                return None;
            }
            let t = -0.5 * qc / qb;
            (t, t)
        };
        for t0 in [r0, r1] {
            let t = refine(t0, |t| {
                let p = ray.at(t);
                (self.value(p), self.gradient(p).dot(d))
            });
            if t > lo && t < hi {
                let p = ray.at(t);
                let n = self.gradient(p);
                let err =
                    surface_error(self.value(p), self.magnitude(p), n, 8, p) + at_error(ray, t);
                return Some(ShapeHit::new(t, n).with_error(err));
            }
        }
        None
    }
}

/// A bound on the distance of `p` from the surface through it, from the value `f` of the
/// surface's function there, the size of that value's terms (rounded about `ops` times) and the
/// gradient: `|f|/|∇f|` estimates the distance.
fn surface_error(f: f64, magnitude: f64, grad: DVec3, ops: u32, p: DVec3) -> f64 {
    let glen = grad.length();
    let rounding = gamma(ops) * magnitude;
    if glen > 0.0 && glen.is_finite() {
        (f.abs() + rounding) / glen + gamma(4) * max_abs(p)
    } else {
        gamma(ops) * (1.0 + max_abs(p))
    }
}

/// A root whose residual is above this fraction of the size of the polynomial's terms there is no
/// zero of the surface (a true root's residual is of rounding size, about 1e-15 of the terms).
const SPURIOUS_RESIDUAL: f64 = 1e-6;

/// The most coefficients of the polynomial along a ray (order + 1).
const MAX_COEFFS: usize = crate::desc::Polynomial::MAX_ORDER as usize + 1;

/// One non-zero term `c·xⁱyʲzᵏ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Term {
    pub powers: [u8; 3],
    pub c: f64,
}

/// `Σ c·xⁱyʲzᵏ = 0` in object space; inside where the sum is below [`POLY_INSIDE_TOLERANCE`].
#[derive(Debug, Clone, PartialEq)]
pub struct Poly {
    /// Total degree (at most [`crate::desc::Polynomial::MAX_ORDER`]).
    pub order: u32,
    /// The non-zero terms.
    pub terms: Vec<Term>,
}

/// Powers `v⁰ … vⁿ` of one coordinate.
fn powers(v: f64, n: usize) -> [f64; MAX_COEFFS] {
    let mut p = [1.0; MAX_COEFFS];
    for i in 1..=n {
        p[i] = p[i - 1] * v;
    }
    p
}

impl Poly {
    /// From the description's coefficients in POV-Ray's term order; `None` above the order we
    /// solve.
    pub fn new(p: &crate::desc::Polynomial) -> Option<Poly> {
        if p.order > crate::desc::Polynomial::MAX_ORDER {
            return None;
        }
        let terms = crate::desc::Polynomial::powers(p.order)
            .zip(&p.coeffs)
            .filter(|(_, c)| **c != 0.0)
            .map(|((i, j, k), &c)| Term {
                powers: [i as u8, j as u8, k as u8],
                c,
            })
            .collect();
        Some(Poly {
            order: p.order,
            terms,
        })
    }

    /// The value at `p` and the sizes of its terms (summed absolute values).
    pub fn value(&self, p: DVec3) -> (f64, f64) {
        let n = self.order as usize;
        let (x, y, z) = (powers(p.x, n), powers(p.y, n), powers(p.z, n));
        let mut v = 0.0;
        let mut m = 0.0;
        for t in &self.terms {
            let [i, j, k] = t.powers.map(usize::from);
            let term = t.c * x[i] * y[j] * z[k];
            v += term;
            m += term.abs();
        }
        (v, m)
    }

    /// The gradient at `p` (the outward normal where the polynomial grows outwards).
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let n = self.order as usize;
        let (x, y, z) = (powers(p.x, n), powers(p.y, n), powers(p.z, n));
        let mut g = DVec3::ZERO;
        for t in &self.terms {
            let [i, j, k] = t.powers.map(usize::from);
            if i > 0 {
                g.x += t.c * i as f64 * x[i - 1] * y[j] * z[k];
            }
            if j > 0 {
                g.y += t.c * j as f64 * x[i] * y[j - 1] * z[k];
            }
            if k > 0 {
                g.z += t.c * k as f64 * x[i] * y[j] * z[k - 1];
            }
        }
        g
    }

    /// Inside, with POV-Ray's tolerance.
    pub fn inside(&self, p: DVec3) -> bool {
        self.value(p).0 < POLY_INSIDE_TOLERANCE
    }

    /// The polynomial in `u` of the surface along `o + u·d`, highest degree first
    /// (`out[..=order]`).
    pub fn along(&self, o: DVec3, d: DVec3, out: &mut [f64; MAX_COEFFS]) {
        // Tables sized for quartics where they suffice (the full size is 6 KiB to clear).
        if self.order <= 4 {
            self.along_in::<5>(o, d, out)
        } else {
            self.along_in::<MAX_COEFFS>(o, d, out)
        }
    }

    fn along_in<const N: usize>(&self, o: DVec3, d: DVec3, out: &mut [f64; MAX_COEFFS]) {
        let n = self.order as usize;
        // lin[a][p][m]: the coefficient of uᵐ in (o_a + d_a·u)ᵖ, lowest degree first.
        let mut lin = [[[0.0; N]; N]; 3];
        for a in 0..3 {
            lin[a][0][0] = 1.0;
            for p in 1..=n {
                for m in 0..=p {
                    let from_o = if m < p { lin[a][p - 1][m] * o[a] } else { 0.0 };
                    let from_d = if m > 0 {
                        lin[a][p - 1][m - 1] * d[a]
                    } else {
                        0.0
                    };
                    lin[a][p][m] = from_o + from_d;
                }
            }
        }
        let mut acc = [0.0; N];
        for t in &self.terms {
            let [i, j, k] = t.powers.map(usize::from);
            let mut xy = [0.0; N];
            for a in 0..=i {
                for b in 0..=j {
                    xy[a + b] += lin[0][i][a] * lin[1][j][b];
                }
            }
            for ab in 0..=i + j {
                let s = t.c * xy[ab];
                if s != 0.0 {
                    for c in 0..=k {
                        acc[ab + c] += s * lin[2][k][c];
                    }
                }
            }
        }
        for m in 0..=n {
            out[n - m] = acc[m];
        }
    }

    /// The nearest hit in `(tmin, tmax)`. The polynomial along the ray is set up in unit steps
    /// from the ray's point nearest the object's origin (where the surface's coefficients are
    /// defined), which keeps it far better conditioned than one set up at a distant camera.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let len = ray.dir.length();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let d = ray.dir / len;
        let shift = -ray.origin.dot(d);
        let o = ray.origin + d * shift;
        let n = self.order as usize;
        let mut c = [0.0; MAX_COEFFS];
        self.along(o, d, &mut c);
        let mut first = 0;
        while first < n && c[first].abs() < SMALL_ENOUGH {
            first += 1;
        }
        let c = &c[first..=n];
        if c.len() < 2 || !c.iter().all(|x| x.is_finite()) {
            return None;
        }
        // Fujiwara's bound on the roots' size (far tighter than Cauchy's when the leading
        // coefficient is small, which keeps the isolation's intervals short).
        let deg = c.len() - 1;
        let bound = 2.0
            * c[1..].iter().enumerate().fold(0.0f64, |m, (i, x)| {
                let r = (x / c[0]).abs() / if i + 1 == deg { 2.0 } else { 1.0 };
                m.max(match i {
                    0 => r,
                    1 => r.sqrt(),
                    2 => r.cbrt(),
                    3 => r.sqrt().sqrt(),
                    _ => r.powf(1.0 / (i + 1) as f64),
                })
            });
        let bound = bound * (1.0 + 1e-12) + f64::MIN_POSITIVE;
        let lo = (tmin * len).max(POLY_DEPTH_TOLERANCE) - shift;
        let hi = (tmax * len - shift).min(bound);
        let lo = lo.max(-bound);
        if !matches!(lo.partial_cmp(&hi), Some(Ordering::Less | Ordering::Equal)) {
            return None;
        }
        let f = |t: f64| {
            let p = ray.at(t);
            (self.value(p).0, self.gradient(p).dot(ray.dir))
        };
        let mut found = [0.0; MAX_COEFFS];
        let count = roots(c, lo, hi, &mut found);
        for &u in &found[..count] {
            let t0 = (u + shift) / len;
            // Polish on the surface's own function (free of the expansion's rounding); near a
            // double root a Newton step could jump to the other root, so only a small correction
            // is kept.
            let polished = refine(t0, f);
            let t = if ((polished - t0) * len).abs() <= 1e-7 * (1.0 + u.abs()) {
                polished
            } else {
                t0
            };
            if t > tmin && t < tmax && t * len > POLY_DEPTH_TOLERANCE {
                let p = ray.at(t);
                let (v, m) = self.value(p);
                // A root of the polynomial along the ray that is no zero of the surface's own:
                // where a tiny leading coefficient was dropped, the lower-degree rest can have a
                // far root the true polynomial lacks (its value there is of the size of its terms).
                if !matches!(
                    v.abs().partial_cmp(&(SPURIOUS_RESIDUAL * m)),
                    Some(Ordering::Less | Ordering::Equal)
                ) {
                    continue;
                }
                let g = self.gradient(p);
                let err = surface_error(v, m, g, 3 * self.order + 8, p) + at_error(ray, t);
                return Some(ShapeHit::new(t, g).with_error(err));
            }
        }
        None
    }
}

/// The real roots of `c` (highest degree first, degree below [`MAX_COEFFS`]) in `[lo, hi]`,
/// ascending, written to `out`; returns how many. The same isolation as [`poly::roots_in`] (the
/// derivative's roots split the interval into monotone pieces, each bracketed root is found by
/// safeguarded Newton steps, here from a false-position first guess), on the stack: a quartic's
/// test made a dozen allocations there.
fn roots(c: &[f64], lo: f64, hi: f64, out: &mut [f64; MAX_COEFFS]) -> usize {
    let mut c = c;
    while c.len() > 1 && c[0] == 0.0 {
        c = &c[1..];
    }
    let mut count = 0;
    let mut push = |r: f64, count: &mut usize| {
        if r >= lo && r <= hi && (*count == 0 || r > out[*count - 1]) {
            out[*count] = r;
            *count += 1;
        }
    };
    match c.len() {
        0 | 1 => {}
        2 => push(-c[1] / c[0], &mut count),
        3 => {
            if let Some((a, b)) = poly::quadratic(c[0], c[1], c[2]) {
                push(a, &mut count);
                push(b, &mut count);
            }
        }
        len => {
            let n = len - 1;
            let mut d = [0.0; MAX_COEFFS];
            for (i, &x) in c[..n].iter().enumerate() {
                d[i] = x * (n - i) as f64;
            }
            let d = &d[..n];
            let mut crit = [0.0; MAX_COEFFS];
            let k = roots(d, lo, hi, &mut crit);
            let mut a = lo;
            for &b in crit[..k].iter().chain(std::iter::once(&hi)) {
                if let Some(r) = poly::bracketed(c, d, a, b) {
                    push(r, &mut count);
                }
                a = b;
            }
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::desc::Polynomial;

    fn poly(order: u32, coeffs: &[f64]) -> Poly {
        Poly::new(&Polynomial {
            order,
            coeffs: coeffs.to_vec(),
        })
        .unwrap()
    }

    #[test]
    fn term_order_is_povrays() {
        // POV-Ray's order 2: x², xy, xz, x, y², yz, y, z², z, 1.
        let p: Vec<_> = Polynomial::powers(2).collect();
        assert_eq!(
            p,
            [
                (2, 0, 0),
                (1, 1, 0),
                (1, 0, 1),
                (1, 0, 0),
                (0, 2, 0),
                (0, 1, 1),
                (0, 1, 0),
                (0, 0, 2),
                (0, 0, 1),
                (0, 0, 0)
            ]
        );
        assert_eq!(Polynomial::powers(3).count(), 20);
        assert_eq!(Polynomial::powers(4).count(), 35);
        assert_eq!(Polynomial::term_count(4), 35);
        // The quartic's a20 is y⁴ and a30 is z⁴ (POV-Ray's table in polynomial.cpp).
        let q: Vec<_> = Polynomial::powers(4).collect();
        assert_eq!(q[20], (0, 4, 0));
        assert_eq!(q[30], (0, 0, 4));
        assert_eq!(q[34], (0, 0, 0));
    }

    #[test]
    fn value_matches_a_hand_expanded_cubic() {
        // 2x³ − 3xyz + 5y² − 7z + 11, coefficients placed by term order.
        let mut c = vec![0.0; 20];
        let idx = |t: (u32, u32, u32)| Polynomial::powers(3).position(|p| p == t).unwrap();
        c[idx((3, 0, 0))] = 2.0;
        c[idx((1, 1, 1))] = -3.0;
        c[idx((0, 2, 0))] = 5.0;
        c[idx((0, 0, 1))] = -7.0;
        c[idx((0, 0, 0))] = 11.0;
        assert_eq!(idx((1, 1, 1)), 5);
        assert_eq!(idx((0, 2, 0)), 12);
        let p = poly(3, &c);
        let at = DVec3::new(1.5, -2.0, 0.5);
        let (x, y, z) = (at.x, at.y, at.z);
        let want = 2.0 * x * x * x - 3.0 * x * y * z + 5.0 * y * y - 7.0 * z + 11.0;
        assert_eq!(p.value(at).0, want);
        let g = p.gradient(at);
        assert_eq!(
            g,
            DVec3::new(
                6.0 * x * x - 3.0 * y * z,
                -3.0 * x * z + 10.0 * y,
                -3.0 * x * y - 7.0
            )
        );
        // Along a ray the expansion agrees with the value at every point.
        let (o, d) = (DVec3::new(0.3, -1.0, 2.0), DVec3::new(0.6, 0.0, -0.8));
        let mut u = [0.0; MAX_COEFFS];
        p.along(o, d, &mut u);
        for s in [-2.0, -0.5, 0.0, 1.0, 3.0] {
            let direct = p.value(o + d * s).0;
            assert!((poly::eval(&u[..4], s) - direct).abs() < 1e-12 * (1.0 + direct.abs()));
        }
    }

    #[test]
    fn sphere_as_a_poly_hits_where_a_sphere_does() {
        // x² + y² + z² − 1 as poly order 2.
        let p = poly(2, &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -1.0]);
        let ray = Ray::new(DVec3::new(0.5, 0.0, -5.0), DVec3::Z);
        let h = p.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        let want = 5.0 - (1.0f64 - 0.25).sqrt();
        assert!((h.t - want).abs() < 1e-14, "{}", h.t);
        let h2 = p.intersect(&ray, h.t, f64::INFINITY).unwrap();
        assert!((h2.t - (5.0 + 0.75f64.sqrt())).abs() < 1e-14);
        assert!(p.inside(DVec3::ZERO) && !p.inside(DVec3::splat(1.0)));
        assert!(p.intersect(&ray, h2.t, f64::INFINITY).is_none());
    }

    #[test]
    fn torus_quartic_finds_four_roots() {
        // (x²+y²+z²+R²−r²)² − 4R²(x²+z²) with R = 2, r = 0.5, as POV-Ray's 35 quartic terms.
        let (rr, r) = (4.0, 0.25);
        let k = rr - r;
        let mut c = vec![0.0; 35];
        let idx = |t: (u32, u32, u32)| Polynomial::powers(4).position(|p| p == t).unwrap();
        c[idx((4, 0, 0))] = 1.0;
        c[idx((0, 4, 0))] = 1.0;
        c[idx((0, 0, 4))] = 1.0;
        c[idx((2, 2, 0))] = 2.0;
        c[idx((2, 0, 2))] = 2.0;
        c[idx((0, 2, 2))] = 2.0;
        c[idx((2, 0, 0))] = 2.0 * k - 4.0 * rr;
        c[idx((0, 2, 0))] = 2.0 * k;
        c[idx((0, 0, 2))] = 2.0 * k - 4.0 * rr;
        c[idx((0, 0, 0))] = k * k;
        let p = poly(4, &c);
        let ray = Ray::new(DVec3::new(-10.0, 0.0, 0.0), DVec3::X);
        let mut t = 0.0;
        let mut hits = Vec::new();
        while let Some(h) = p.intersect(&ray, t, f64::INFINITY) {
            hits.push(h.t);
            t = h.t;
        }
        let want = [7.5, 8.5, 11.5, 12.5];
        assert_eq!(hits.len(), 4, "{hits:?}");
        for (h, w) in hits.iter().zip(want) {
            assert!((h - w).abs() < 1e-12, "{h} {w}");
        }
    }

    #[test]
    fn stack_roots_agree_with_the_shared_solver() {
        // (t−1)(t−2)(t−3)(t−4)(t+0.5)(t−7.25): six simple roots, and a window that cuts two off.
        let mut c = vec![1.0];
        for r in [1.0, 2.0, 3.0, 4.0, -0.5, 7.25] {
            let mut next = c.clone();
            next.push(0.0);
            for (i, x) in c.iter().enumerate() {
                next[i + 1] -= r * x;
            }
            c = next;
        }
        for (lo, hi) in [(-10.0, 10.0), (1.5, 5.0)] {
            let mut out = [0.0; MAX_COEFFS];
            let n = roots(&c, lo, hi, &mut out);
            let shared = poly::roots_in(&c, lo, hi);
            assert_eq!(n, shared.len());
            for (a, b) in out[..n].iter().zip(&shared) {
                assert!((a - b).abs() < 1e-13, "{a} {b}");
            }
        }
        let mut out = [0.0; MAX_COEFFS];
        assert_eq!(roots(&c, -10.0, 10.0, &mut out), 6);
        for (x, e) in out.iter().zip([-0.5, 1.0, 2.0, 3.0, 4.0, 7.25]) {
            assert!((x - e).abs() < 1e-10, "{x} {e}");
        }
    }

    #[test]
    fn quadric_transforms_like_its_points() {
        // A unit sphere scaled by <2,1,1> and moved by <1,2,3>: x²/4 + y² + z² = 1 there.
        let q = Quadric::new(DVec3::ONE, DVec3::ZERO, DVec3::ZERO, -1.0);
        let m = DAffine3::from_scale_rotation_translation(
            DVec3::new(2.0, 1.0, 1.0),
            glam::DQuat::IDENTITY,
            DVec3::new(1.0, 2.0, 3.0),
        );
        let w = q.transformed(&m.inverse());
        for p in [
            DVec3::new(3.0, 2.0, 3.0),
            DVec3::new(1.0, 3.0, 3.0),
            DVec3::new(-1.0, 2.0, 3.0),
        ] {
            assert!(w.value(p).abs() < 1e-14, "{p}");
        }
        let b = w.bounds().unwrap();
        // Exact up to the 1e-6 relative padding.
        assert!((b.min - DVec3::new(-1.0, 1.0, 2.0)).abs().max_element() < 1e-5);
        assert!((b.max - DVec3::new(3.0, 3.0, 4.0)).abs().max_element() < 1e-5);
        assert!(b.min.cmple(DVec3::new(-1.0, 1.0, 2.0)).all());
        // A hyperboloid is unbounded.
        let h = Quadric::new(DVec3::new(1.0, -1.0, 1.0), DVec3::ZERO, DVec3::ZERO, -1.0);
        assert!(h.bounds().is_none());
        let ray = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let hit = h.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert!((hit.t - 4.0).abs() < 1e-14);
        assert!(h.inside(DVec3::ZERO));
    }
}
