//! Cylinders and cones (capped unless `open`), as one truncated-cone solver in f64.

use glam::DVec3;

use super::error::{at_error, gamma, max_abs, planar, planar_t, refine, refine_within};
use super::{ShapeHit, poly};
use crate::render::ray::{Aabb, Ray};

/// A truncated cone from `base` (radius `base_radius`) along the unit `axis` for `height`
/// (radius `cap_radius`). A cylinder is a cone with equal radii.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    pub base: DVec3,
    pub axis: DVec3,
    pub height: f64,
    pub base_radius: f64,
    pub cap_radius: f64,
    pub open: bool,
}

/// Cylinders are cones with equal radii.
pub type Cylinder = Cone;

impl Cone {
    /// From the two end points; `None` when they coincide.
    pub fn new(
        base: DVec3,
        base_radius: f64,
        cap: DVec3,
        cap_radius: f64,
        open: bool,
    ) -> Option<Cone> {
        let d = cap - base;
        let height = d.length();
        if height.is_nan() || height <= 0.0 || !height.is_finite() {
            return None;
        }
        Some(Cone {
            base,
            axis: d / height,
            height,
            base_radius,
            cap_radius,
            open,
        })
    }

    fn slope(&self) -> f64 {
        (self.cap_radius - self.base_radius) / self.height
    }

    /// Nearest hit in `(tmin, tmax)` on the side or the caps.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<ShapeHit> {
        let (t, part) = self.probe(ray, tmin, tmax)?;
        Some(self.finish(ray, t, part))
    }

    /// The ray in the cone's frame: what both the probe and the finish start from.
    #[inline]
    fn frame(&self, ray: &Ray) -> ConeRay {
        let k = self.slope();
        let w0 = ray.origin - self.base;
        let s0 = w0.dot(self.axis);
        let sd = ray.dir.dot(self.axis);
        let r0v = w0 - self.axis * s0;
        let rdv = ray.dir - self.axis * sd;
        let rad0 = self.base_radius + k * s0;
        ConeRay {
            k,
            w0,
            s0,
            sd,
            r0v,
            rdv,
            rad0,
        }
    }

    /// The cap `part` (1 base, 2 top): its axial position, radius and normal sign.
    #[inline]
    fn cap(&self, part: u32) -> (f64, f64, f64) {
        if part == 1 {
            (0.0, self.base_radius, -1.0)
        } else {
            (self.height, self.cap_radius, 1.0)
        }
    }

    /// The unrefined `t` of the ray on a cap's plane, and the cap's centre.
    #[inline]
    fn cap_plane(&self, f: &ConeRay, s_cap: f64) -> (f64, DVec3) {
        let t = (s_cap - f.s0) / f.sd;
        let centre = self.base + self.axis * s_cap;
        (t, centre)
    }

    /// The `t` of [`Cone::intersect`]'s hit and the part it lies on (0 side, 1 base cap, 2 top
    /// cap), without normal and error bound: every candidate is refined as the full test refines
    /// it, so the same one wins.
    // Not inlined: inside `Shape::probe` its register pressure cost every sphere and plane probe
    // about 10 instructions (callgrind, Whitted scene).
    #[inline(never)]
    pub fn probe(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<(f64, u32)> {
        let mut best: Option<(f64, u32)> = None;
        self.candidates(ray, tmin, tmax, |t, part| {
            // The hits `consider` keeps: in range and nearer than the one so far (the first of
            // equal ones).
            if t > tmin && t < tmax && best.is_none_or(|b| t < b.0) {
                best = Some((t, part));
            }
            best.map_or(tmax, |b| b.0.min(tmax))
        });
        best
    }

    /// All hits of the cone in `(tmin, tmax)` in the order of their `t`, each distinct `t` once
    /// (the first part found there): what calling [`Cone::probe`] again from each hit's `t`
    /// returns, computed once (CSG walks the hits of a cylinder until one passes its conditions).
    #[inline(never)]
    pub fn probe_all(&self, ray: &Ray, tmin: f64, tmax: f64) -> ([(f64, u32); 4], usize) {
        let mut all = [(0.0, 0u32); 4];
        let mut n = 0;
        self.candidates(ray, tmin, tmax, |t, part| {
            if t > tmin && t < tmax {
                all[n] = (t, part);
                n += 1;
            }
            tmax
        });
        // Stable insertion sort, then drop repeats of a `t` (the later probe starts above it).
        for i in 1..n {
            let mut j = i;
            while j > 0 && all[j - 1].0 > all[j].0 {
                all.swap(j - 1, j);
                j -= 1;
            }
        }
        let mut kept = 0;
        for i in 0..n {
            if kept == 0 || all[i].0 > all[kept - 1].0 {
                all[kept] = all[i];
                kept += 1;
            }
        }
        (all, kept)
    }

    /// Feeds the candidate hits, side roots then caps, to `offer(t, part)`, which returns the
    /// upper end of the range still wanted (side roots beyond it are not refined).
    #[inline(always)]
    fn candidates(&self, ray: &Ray, tmin: f64, tmax: f64, mut offer: impl FnMut(f64, u32) -> f64) {
        let f = self.frame(ray);
        let (k, s0, sd, r0v, rdv, rad0) = (f.k, f.s0, f.sd, f.r0v, f.rdv, f.rad0);
        let a = rdv.length_squared() - k * k * sd * sd;
        let b = 2.0 * (rdv.dot(r0v) - k * sd * rad0);
        let c = r0v.length_squared() - rad0 * rad0;
        let side = |t: f64| {
            let radial = r0v + rdv * t;
            let rad = rad0 + k * sd * t;
            (
                radial.length_squared() - rad * rad,
                2.0 * (rdv.dot(radial) - k * sd * rad),
            )
        };
        let mut hi = tmax;
        if let Some((ta, tb)) = poly::quadratic(a, b, c) {
            for t in [ta, tb] {
                // A root that cannot end up in the wanted range is not refined.
                let Some(t) = refine_within(t, side, tmin, hi) else {
                    continue;
                };
                let s = s0 + t * sd;
                // The radius must be the sheet we meant (a double cone has two).
                if s >= 0.0
                    && s <= self.height
                    && self.base_radius + k * s >= 0.0
                    && (r0v + rdv * t).length_squared() > 0.0
                {
                    hi = offer(t, 0);
                }
            }
        }
        if !self.open && sd != 0.0 {
            for part in [1, 2] {
                let (s_cap, r, _) = self.cap(part);
                if r <= 0.0 {
                    continue;
                }
                let (t, centre) = self.cap_plane(&f, s_cap);
                let radial = r0v + rdv * t;
                if radial.length_squared() <= r * r {
                    offer(planar_t(ray, t, self.axis, self.axis.dot(centre)), part);
                }
            }
        }
    }

    /// Whether [`Cone::line_span`] applies: a capped cylinder of positive finite radius (a
    /// convex solid, so the ray's line crosses it in one interval).
    pub fn is_solid_cylinder(&self) -> bool {
        !self.open
            && self.cap_radius == self.base_radius
            && self.base_radius > 0.0
            && self.base_radius.is_finite()
            && self.height.is_finite()
    }

    /// For a capped cylinder ([`Cone::is_solid_cylinder`]): where the ray's line enters and
    /// leaves the solid, unrefined, with the parts it crosses there (0 side, 1 base cap, 2 top
    /// cap), and where [`Cone::inside`] holds along it; `None` when the line misses. The side roots and cap `t`s are the values
    /// [`Cone::probe`] starts from (the same expressions: with equal radii its slope terms are
    /// zeros), so [`Cone::refine_part`] turns them into the `t`s the probe would return.
    #[inline(always)]
    pub fn line_span(&self, ray: &Ray) -> Option<CylinderSpan> {
        let w0 = ray.origin - self.base;
        let s0 = w0.dot(self.axis);
        let sd = ray.dir.dot(self.axis);
        let caps = self.caps_span(s0, sd)?;
        // Within the side's infinite cylinder.
        let r0v = w0 - self.axis * s0;
        let rdv = ray.dir - self.axis * sd;
        let r = self.base_radius;
        let a = rdv.length_squared();
        let b = 2.0 * rdv.dot(r0v);
        let c = r0v.length_squared() - r * r;
        Self::with_side(caps, a, b, c)
    }

    /// Where the ray's line lies between the caps' planes (`s0`, `sd`: the origin's and the
    /// direction's components along the axis from the base), with the parts (1 base cap, 2 top
    /// cap) and the band where [`Cone::inside`]'s axial test holds; `None` when it never does.
    #[inline(always)]
    fn caps_span(&self, s0: f64, sd: f64) -> Option<CylinderSpan> {
        let (t0, p0, t1, p1) = if sd != 0.0 {
            let ta = (0.0 - s0) / sd;
            let tb = (self.height - s0) / sd;
            if ta <= tb {
                (ta, 1, tb, 2)
            } else {
                (tb, 2, ta, 1)
            }
        } else if s0 >= 0.0 && s0 <= self.height {
            (f64::NEG_INFINITY, 1, f64::INFINITY, 2)
        } else {
            return None;
        };
        // `inside`'s axial tolerance: the solid shrinks by 1e-10 of its height at each cap,
        // along the ray 1e-10 of the span between the caps' planes (`h / |sd|`; a ray parallel
        // to the caps is left to its side roots).
        let shrink = if sd != 0.0 {
            INSIDE_SHRINK * (t1 - t0)
        } else {
            0.0
        };
        Some(CylinderSpan {
            t0,
            p0,
            t1,
            p1,
            m0: t0 + shrink,
            m1: t1 - shrink,
        })
    }

    /// The span between the caps' planes (`caps`) cut by the side's infinite cylinder, whose
    /// line equation is `a t² + b t + c = 0`: shared by [`Cone::line_span`] and
    /// [`Cone::line_span_along`].
    #[inline(always)]
    fn with_side(caps: CylinderSpan, a: f64, b: f64, c: f64) -> Option<CylinderSpan> {
        let CylinderSpan {
            mut t0,
            mut p0,
            mut t1,
            mut p1,
            mut m0,
            mut m1,
        } = caps;
        match poly::quadratic(a, b, c) {
            Some((ra, rb)) => {
                if ra > t0 {
                    (t0, p0) = (ra, 0);
                }
                if rb < t1 {
                    (t1, p1) = (rb, 0);
                }
                (m0, m1) = (m0.max(ra), m1.min(rb));
            }
            // Along the axis: inside the side everywhere or nowhere.
            None if a == 0.0 && c <= 0.0 => {}
            None => return None,
        }
        if t0.is_nan() || t1.is_nan() || t0 > t1 {
            return None;
        }
        Some(CylinderSpan {
            t0,
            p0,
            t1,
            p1,
            m0,
            m1,
        })
    }

    /// The coordinate axis `k` when the cone's axis is exactly that unit vector (for
    /// [`Cone::line_span_along`]).
    pub fn coordinate_axis(&self) -> Option<usize> {
        let a = self.axis.to_array();
        (0..3).find(|&k| a[k] == 1.0 && (0..3).all(|j| j == k || a[j] == 0.0))
    }

    /// [`Cone::line_span`] for a cylinder along coordinate axis `K` ([`Cone::coordinate_axis`]):
    /// the same bits (the dot products with a unit coordinate vector and the radial vectors'
    /// zero component, which the general form computes, add only zeros for finite inputs;
    /// other inputs give no span either way or an unrefined end the caller refines), with the
    /// products by the axis' zero components left out.
    #[inline(always)]
    pub fn line_span_along<const K: usize>(&self, ray: &Ray) -> Option<CylinderSpan> {
        let w0 = (ray.origin - self.base).to_array();
        let d = ray.dir.to_array();
        let s0 = w0[K];
        let sd = d[K];
        let caps = self.caps_span(s0, sd)?;
        // The two other components, in the order the dot products add them.
        let (u, v) = match K {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let r = self.base_radius;
        let a = d[u] * d[u] + d[v] * d[v];
        let b = 2.0 * (d[u] * w0[u] + d[v] * w0[v]);
        let c = (w0[u] * w0[u] + w0[v] * w0[v]) - r * r;
        Self::with_side(caps, a, b, c)
    }

    /// The `t` [`Cone::probe`] returns for a candidate of [`Cone::line_span`] at unrefined `t`
    /// on `part`: a side root refined as the probe refines it, a cap `t` moved onto the cap's
    /// plane; kept unrefined when refining takes it out of `(tmin, tmax)`.
    #[inline(never)]
    pub fn refine_part(&self, ray: &Ray, t: f64, part: u32, tmin: f64, tmax: f64) -> f64 {
        let f = self.frame(ray);
        let tr = if part == 0 {
            let (k, sd, r0v, rdv, rad0) = (f.k, f.sd, f.r0v, f.rdv, f.rad0);
            refine(t, |t: f64| {
                let radial = r0v + rdv * t;
                let rad = rad0 + k * sd * t;
                (
                    radial.length_squared() - rad * rad,
                    2.0 * (rdv.dot(radial) - k * sd * rad),
                )
            })
        } else {
            let (s_cap, _, _) = self.cap(part);
            let centre = self.base + self.axis * s_cap;
            planar_t(ray, t, self.axis, self.axis.dot(centre))
        };
        if tr > tmin && tr < tmax { tr } else { t }
    }

    /// The hit at a `t` and part found by [`Cone::probe`]: normal and error bound, computed as
    /// the full test computes them.
    #[inline]
    pub fn finish(&self, ray: &Ray, t: f64, part: u32) -> ShapeHit {
        let f = self.frame(ray);
        if part == 0 {
            let k = f.k;
            let s = f.s0 + t * f.sd;
            let radial = f.r0v + f.rdv * t;
            let len = radial.length();
            let n = radial / len - self.axis * k;
            // Size of the numbers the side's equation is built from (for its rounding bound).
            let scale =
                max_abs(f.w0) + self.base_radius.abs() + self.cap_radius.abs() + self.height;
            let residual = (len - (self.base_radius + k * s)).abs() / (1.0 + k * k).sqrt();
            let err = residual
                + gamma(10) * (scale + max_abs(ray.dir * t)) * (1.0 + k.abs())
                + gamma(1) * (max_abs(ray.origin) + max_abs(self.base))
                + at_error(ray, t);
            return ShapeHit::new(t, n).with_error(err);
        }
        let (s_cap, _, sign) = self.cap(part);
        let (t0, centre) = self.cap_plane(&f, s_cap);
        let (tr, err) = planar(ray, t0, self.axis, self.axis.dot(centre), max_abs(centre));
        debug_assert!(tr == t || tr.is_nan());
        ShapeHit::new(t, self.axis * sign).with_error(err)
    }

    /// Inside the solid, with POV-Ray's tolerance in normalized units: a capped shape shrinks by
    /// 1e-10, an open one grows by it.
    #[inline]
    pub fn inside(&self, p: DVec3) -> bool {
        let eps = if self.open { 1e-10 } else { -1e-10 };
        let w = p - self.base;
        let z = w.dot(self.axis) / self.height;
        if z < -eps || z > 1.0 + eps {
            return false;
        }
        let r = self.base_radius + (self.cap_radius - self.base_radius) * z;
        if r <= 0.0 {
            return false;
        }
        (w - self.axis * (z * self.height)).length_squared() / (r * r) <= 1.0 + eps
    }

    /// [`Cone::inside`] with its constants prepared (see [`PreparedCone`]).
    pub fn prepared(&self) -> PreparedCone {
        let eps = if self.open { 1e-10 } else { -1e-10 };
        let (h, r) = (self.height, self.base_radius);
        // `inside` compares `z = s / h` with these two and `len² / r²` with the upper one.
        let (lo, hi) = (-eps, 1.0 + eps);
        // Relative margins far beyond the rounding the fast test differs by (see `inside`).
        let axial = 1e-13;
        let radial = 1e-12 * (1.0 + h / r);
        let t = hi * (r * r);
        let cylinder = self.cap_radius == r
            && r > 0.0
            && r.is_finite()
            && h.is_finite()
            && t.is_finite()
            && t > 0.0
            && radial.is_finite();
        PreparedCone {
            cone: *self,
            cylinder,
            s_lo_pass: h * (lo + axial),
            s_lo_fail: h * (lo - axial),
            s_hi_pass: (hi * h) * (1.0 - axial),
            s_hi_fail: (hi * h) * (1.0 + axial),
            len2_in: t * (1.0 - radial),
            len2_out: t * (1.0 + radial),
        }
    }

    /// Bounds: the box around both end discs.
    pub fn bounds(&self) -> Aabb {
        let cap = self.base + self.axis * self.height;
        let disc_extent = |r: f64| {
            let a = self.axis;
            DVec3::new(
                (1.0 - a.x * a.x).max(0.0).sqrt(),
                (1.0 - a.y * a.y).max(0.0).sqrt(),
                (1.0 - a.z * a.z).max(0.0).sqrt(),
            ) * r
        };
        let e0 = disc_extent(self.base_radius.abs());
        let e1 = disc_extent(self.cap_radius.abs());
        Aabb::new(self.base - e0, self.base + e0).union(Aabb::new(cap - e1, cap + e1))
    }
}

/// How much [`Cone::inside`] shrinks a capped cone along its axis at each cap (relative to the
/// height).
const INSIDE_SHRINK: f64 = 1e-10;

/// Where a ray's line crosses a capped cylinder ([`Cone::line_span`]): the unrefined entry `t0`
/// and exit `t1` on parts `p0` and `p1` (0 side, 1 base cap, 2 top cap), and the part
/// `[m0, m1]` where [`Cone::inside`] holds, which its axial tolerance keeps about 1e-10 of the
/// height inside the caps (the side's tolerance, 1e-10 of the radius squared, is left out:
/// it only decides rays that graze the side). `m0 > m1` when the inside part is empty.
///
/// (In C layout, the four `t`s first: CSG interval plans store a span from one vector.)
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub struct CylinderSpan {
    pub t0: f64,
    pub t1: f64,
    pub m0: f64,
    pub m1: f64,
    pub p0: u32,
    pub p1: u32,
}

/// A ray in a cone's frame: offsets along and across the axis.
#[derive(Clone, Copy)]
struct ConeRay {
    k: f64,
    w0: DVec3,
    s0: f64,
    sd: f64,
    r0v: DVec3,
    rdv: DVec3,
    rad0: f64,
}

/// A cone's inside test with its constants ready: for a cylinder (equal radii), the same answer as
/// [`Cone::inside`] without its two divisions in all but a band of about 1e-12 (relative) around
/// the surface, where it asks [`Cone::inside`].
///
/// Why the answers agree: `inside` compares `z = fl(s / h)` with the doubles `lo` and `hi`;
/// division rounds monotonically, so `s ≥ h·lo` gives `z ≥ lo` and `s ≤ h·hi` gives `z ≤ hi`,
/// and a margin of 1e-13 relative on `s` (against the few ulps of the thresholds' own rounding)
/// makes the other side certain too. For a cylinder the radius at `z` is exactly `base_radius`
/// (`(cap − base)·z` is ±0), so `inside` then compares `fl(len² / r²)` with `hi`: certain when
/// `len²` is below `hi·r²` or above `hi·r²·(1 + 4u)`. The fast test computes `len²` from
/// `w − axis·s` instead of `w − axis·fl(fl(s / h)·h)`: the two radial vectors differ by at most
/// `4u·|s|` along the axis plus a rounding of each component, so the two `len²` by at most about
/// `8u·|s|·|v| + 10u·|v|²`, which the relative margin `1e-12·(1 + h/r)` covers wherever `|s| ≤ h`
/// (the axial test passed) and `|v|` is near `r`; far from the surface the margin is relative
/// to `|v|²` and covers it too.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedCone {
    pub cone: Cone,
    /// Equal radii, positive and finite: the fast test applies.
    cylinder: bool,
    s_lo_pass: f64,
    s_lo_fail: f64,
    s_hi_pass: f64,
    s_hi_fail: f64,
    len2_in: f64,
    len2_out: f64,
}

impl PreparedCone {
    /// Whether `p` is inside: exactly [`Cone::inside`]'s answer.
    #[inline(always)]
    pub fn inside(&self, p: DVec3) -> bool {
        if !self.cylinder {
            return self.cone.inside(p);
        }
        let c = &self.cone;
        let w = p - c.base;
        let s = w.dot(c.axis);
        if !(s >= self.s_lo_pass && s <= self.s_hi_pass) {
            if s < self.s_lo_fail || s > self.s_hi_fail {
                return false;
            }
            return c.inside(p);
        }
        let len2 = (w - c.axis * s).length_squared();
        if len2 <= self.len2_in {
            return true;
        }
        if len2 > self.len2_out {
            return false;
        }
        c.inside(p)
    }
}
