//! CSG groups that are intersections of convex solids, decided from the solids' intervals along
//! the ray instead of inside tests at each candidate hit.
//!
//! An intersection or difference of boxes, spheres and capped cylinders is the set of points
//! inside some of those solids and outside the others: a conjunction of *literals* "inside
//! (`want`) or outside solid `j`". Each member's hits must satisfy every literal but its own. The
//! ray's line crosses each convex solid in one interval, computed once per ray; a candidate hit
//! (an end of its own solid's interval) then passes a literal when it lies in that literal's
//! closed interval or outside it, as wanted. That is the per-member walk's answer with the point
//! tests replaced by comparisons of `t`s: the two differ only where rounding decides (a hit
//! within a few ulps of another surface, such as coincident faces of two boxes, where the
//! walk's answer is itself a matter of the last bit), and the hit that wins is refined as the
//! walk refines it. A wanted-outside cylinder's interval keeps its inside test's tolerance at
//! the caps (1e-10 of the height), so that a hole drilled with caps in a box's faces leaves the
//! faces as the walk does; a wanted-inside cylinder's is its surface's (so where such a cap lies
//! in a box's face, the plan finds the face everywhere, where the walk takes the cap or sees
//! through as the last bit of each point decides).

use std::mem::MaybeUninit;

use glam::DVec3;

use crate::render::ray::Ray;
use crate::render::shapes::{
    BoxShape, Cone, CylinderSpan, PlacedShape, PreparedSphere, Probe, Shape,
};

use super::RayKind;
use super::cylinders::{AxisLanes, EMPTY, outside_slot};
use crate::render::flat::kind_bit;

/// The most literals a plan holds (the per-ray intervals live on the stack).
pub const MAX_LITERALS: usize = 8;

/// A convex solid of a plan, in the group's space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Convex {
    Box(BoxShape),
    Sphere(PreparedSphere),
    /// A capped cylinder ([`Cone::is_solid_cylinder`]).
    Cylinder(Cone),
    /// A capped cylinder along coordinate axis `.1` ([`Cone::coordinate_axis`]).
    AxisCylinder(Cone, u8),
}

impl Convex {
    /// The solid of a group-space shape, where it is one of those a plan handles.
    pub fn of(s: &PlacedShape) -> Option<Convex> {
        if s.placement.is_some() {
            return None;
        }
        match &s.shape {
            Shape::Box(b) => Some(Convex::Box(*b)),
            Shape::Sphere(sp) if sp.radius > 0.0 && sp.radius.is_finite() => {
                Some(Convex::Sphere(sp.prepared()))
            }
            Shape::Cone(c) if c.is_solid_cylinder() => Some(match c.coordinate_axis() {
                Some(k) => Convex::AxisCylinder(*c, k as u8),
                None => Convex::Cylinder(*c),
            }),
            _ => None,
        }
    }

    /// Where the ray's line is inside, unrefined ([`EMPTY`] when nowhere).
    #[inline(always)]
    fn span(&self, ray: &Ray, inv_dir: DVec3, a: f64) -> Span {
        match self {
            Convex::Box(b) => box_span(b, ray, inv_dir),
            Convex::Sphere(s) => sphere_span(s, ray, a),
            Convex::Cylinder(c) => c.line_span(ray).unwrap_or(EMPTY),
            Convex::AxisCylinder(c, 0) => c.line_span_along::<0>(ray).unwrap_or(EMPTY),
            Convex::AxisCylinder(c, 1) => c.line_span_along::<1>(ray).unwrap_or(EMPTY),
            Convex::AxisCylinder(c, _) => c.line_span_along::<2>(ray).unwrap_or(EMPTY),
        }
    }

    /// The `t` the member's own probe returns for its candidate at unrefined `t` on `part`.
    #[inline]
    fn refine(&self, ray: &Ray, t: f64, part: u32, tmin: f64, tmax: f64) -> f64 {
        match self {
            Convex::Box(b) => b.refine_on_face(ray, t, part, tmin, tmax),
            Convex::Sphere(s) => s.refined(ray, t, tmin, tmax),
            Convex::Cylinder(c) | Convex::AxisCylinder(c, _) => {
                c.refine_part(ray, t, part, tmin, tmax)
            }
        }
    }
}

/// [`Convex::span`] of a box.
#[inline(always)]
fn box_span(b: &BoxShape, ray: &Ray, inv_dir: DVec3) -> Span {
    let s = b.span_or_empty(ray, inv_dir);
    Span {
        t0: s.t0,
        t1: s.t1,
        m0: s.t0,
        m1: s.t1,
        p0: s.f0,
        p1: s.f1,
    }
}

/// [`Convex::span`] of a sphere (`a`: the squared length of the ray's direction).
#[inline(always)]
fn sphere_span(s: &PreparedSphere, ray: &Ray, a: f64) -> Span {
    match s.roots(ray, a) {
        // (`<=` also drops a NaN root.)
        Some(r) if r.first <= r.second => Span {
            t0: r.first,
            t1: r.second,
            m0: r.first,
            m1: r.second,
            p0: 0,
            p1: 0,
        },
        _ => EMPTY,
    }
}

/// One literal: the point must be inside (`want`) or outside `solid`, whose surface is the
/// group's primitive `prim` ([`NO_PRIM`]: a solid that only constrains, such as a leaf left
/// out of the group because it can never be hit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Literal {
    pub solid: Convex,
    pub want: bool,
    pub prim: u32,
    /// The ray kinds that do not see `prim` (bit 1 camera, 2 reflected, 4 shadow rays).
    pub hidden: u8,
}

/// [`Literal::prim`] of a literal without a surface in the group.
pub const NO_PRIM: u32 = u32::MAX;

/// An unrefined interval `[t0, t1]` along the ray between the solid's surface crossings, the
/// parts of its two ends, and the interval `[m0, m1]` where the solid's inside test holds (the
/// same but for a cylinder, whose test has a tolerance at its caps): the cylinder's own
/// [`CylinderSpan`], which boxes and spheres fill with `m` equal to `t`.
type Span = CylinderSpan;

/// A group decided from its literals' intervals: the wanted-inside literals first.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalPlan {
    literals: Vec<Literal>,
    /// How many of `literals` (the first ones) are wanted inside.
    inside: usize,
    /// The ray kinds ([`Literal::hidden`] bits) for which some literal has no surface seen:
    /// their queries try each literal's ends in turn.
    blind: u8,
    /// The wanted-outside literals as AVX2 lanes, when they are one to four capped cylinders
    /// along coordinate axes.
    outside_lanes: Option<AxisLanes>,
    /// Copies of the wanted-inside literals' solids when they are a box and then a sphere (a
    /// rounded box), for a window without the loop over literals and its match per solid.
    box_sphere: Option<(BoxShape, PreparedSphere)>,
}

/// What lowering knows of a group member: its primitive, its group-space shape, whether its own
/// solid is wanted inside (not `inverse`), its hidden kinds and its conditions as one list of
/// literals (`None`: not a conjunction).
pub struct MemberLiterals<'a> {
    pub prim: u32,
    pub shape: &'a PlacedShape,
    pub want: bool,
    pub hidden: u8,
    pub conditions: Option<&'a [(PlacedShape, bool)]>,
}

impl IntervalPlan {
    /// The plan of a group whose members are described by `members`, when the group is one
    /// conjunction of literals on convex solids: every member's conditions are all the
    /// literals but its own. `None` otherwise, and for groups of spheres only (their members
    /// have a prepared walk of their own, see [`crate::render::flat::SphereLeaf`]).
    pub fn new(members: &[MemberLiterals]) -> Option<IntervalPlan> {
        let first = members.first()?;
        if members.len() < 2 {
            return None;
        }
        // Every literal: the first member's conditions and its own.
        let mut all: Vec<(PlacedShape, bool)> = first.conditions?.to_vec();
        all.push((first.shape.clone(), first.want));
        if all.len() > MAX_LITERALS {
            return None;
        }
        // Shapes that appear twice would make the member of a literal ambiguous.
        for (i, (s, _)) in all.iter().enumerate() {
            if all[..i].iter().any(|(o, _)| o == s) {
                return None;
            }
        }
        let mut prims = vec![(NO_PRIM, 0u8); all.len()];
        for m in members {
            let own = all.iter().position(|(s, w)| s == m.shape && *w == m.want)?;
            if prims[own].0 != NO_PRIM {
                return None;
            }
            prims[own] = (m.prim, m.hidden);
            // Its conditions: exactly the other literals.
            let conditions = m.conditions?;
            if conditions.len() + 1 != all.len()
                || !conditions
                    .iter()
                    .all(|c| all.iter().enumerate().any(|(k, l)| k != own && l == c))
            {
                return None;
            }
        }
        let mut literals = Vec::with_capacity(all.len());
        for ((shape, want), (prim, hidden)) in all.iter().zip(prims) {
            literals.push(Literal {
                solid: Convex::of(shape)?,
                want: *want,
                prim,
                hidden,
            });
        }
        if literals
            .iter()
            .all(|l| matches!(l.solid, Convex::Sphere(_)))
        {
            return None;
        }
        // Wanted-inside first (their intervals' intersection rejects most rays), boxes first
        // among them (the cheapest test, and usually the tightest), in scene order otherwise;
        // ties between members at the same `t` go to the earlier literal.
        literals.sort_by_key(|l| (!l.want, !matches!(l.solid, Convex::Box(_))));
        let inside = literals.iter().filter(|l| l.want).count();
        let blind = literals
            .iter()
            .map(|l| if l.prim == NO_PRIM { 7 } else { l.hidden })
            .fold(0, |a, b| a | b);
        let outs: Option<Vec<(Cone, u8)>> = literals[inside..]
            .iter()
            .map(|l| match l.solid {
                Convex::AxisCylinder(c, k) => Some((c, k)),
                _ => None,
            })
            .collect();
        let outside_lanes = outs.and_then(|o| AxisLanes::new(&o));
        let box_sphere = match &literals[..inside] {
            [
                Literal {
                    solid: Convex::Box(b),
                    ..
                },
                Literal {
                    solid: Convex::Sphere(s),
                    ..
                },
            ] => Some((*b, *s)),
            _ => None,
        };
        Some(IntervalPlan {
            literals,
            inside,
            blind,
            outside_lanes,
            box_sphere,
        })
    }

    /// The literals, wanted-inside ones first.
    pub fn literals(&self) -> &[Literal] {
        &self.literals
    }

    /// The smallest sphere every hit lies in, of the wanted-inside literals (group space).
    pub fn inside_sphere(&self) -> Option<PreparedSphere> {
        self.literals[..self.inside]
            .iter()
            .filter_map(|l| match l.solid {
                Convex::Sphere(s) => Some(s),
                _ => None,
            })
            .min_by(|a, b| a.r2.total_cmp(&b.r2))
    }

    /// The wanted-inside literals' intervals along `ray` (group space; `inv_dir` its
    /// direction's reciprocal) and the [`Window`] every passing hit lies in, or `None` when no
    /// hit can pass in `(tmin, tmax)`. When it returns `Some`, the first `inside` slots of
    /// `spans` are written (the array is not cleared first: that cost 16 stores a query).
    #[inline(always)]
    fn window(
        &self,
        spans: &mut [MaybeUninit<Span>; MAX_LITERALS],
        ray: &Ray,
        inv_dir: DVec3,
        tmin: f64,
        tmax: f64,
    ) -> Option<Window> {
        let mut w = Window {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
            lo_at: usize::MAX,
            hi_at: usize::MAX,
            lo_part: 0,
        };
        // The same steps as the loop below, unrolled. What we measured (callgrind, the csg
        // bench scene at 240x180, one thread): about 40 instructions less a group visit, the
        // whole process 272.8 -> 267.8 M instructions, the same image.
        if let Some((b, sphere)) = &self.box_sphere {
            let s = box_span(b, ray, inv_dir);
            if !w.take(0, &s, tmin, tmax) {
                return None;
            }
            spans[0].write(s);
            let s = sphere_span(sphere, ray, ray.dir.length_squared());
            if !w.take(1, &s, tmin, tmax) {
                return None;
            }
            spans[1].write(s);
            return Some(w);
        }
        let a = ray.dir.length_squared();
        for (j, (l, slot)) in self.literals[..self.inside]
            .iter()
            .zip(spans.iter_mut())
            .enumerate()
        {
            let s = l.solid.span(ray, inv_dir, a);
            if !w.take(j, &s, tmin, tmax) {
                return None;
            }
            slot.write(s);
        }
        Some(w)
    }

    /// Writes the wanted-outside literals' intervals along `ray` into the slots after the
    /// first `inside` ones, those that cannot matter in window `w` left empty; `false` (and
    /// some slots unwritten) when one of them covers the window, so that no hit can pass.
    #[inline(always)]
    fn outside_spans(
        &self,
        spans: &mut [MaybeUninit<Span>; MAX_LITERALS],
        ray: &Ray,
        inv_dir: DVec3,
        w: &Window,
    ) -> bool {
        // The wanted-outside intervals, as `outside_slot` keeps them for the window.
        if let Some(lanes) = &self.outside_lanes {
            return lanes.outside(ray, w.lo, w.hi, &mut spans[self.inside..]);
        }
        let a = ray.dir.length_squared();
        for (l, slot) in self.literals[self.inside..]
            .iter()
            .zip(spans[self.inside..].iter_mut())
        {
            match outside_slot(l.solid.span(ray, inv_dir, a), w.lo, w.hi) {
                Some(s) => slot.write(s),
                None => return false,
            };
        }
        true
    }

    /// Whether the point at `t` on `ray` lies outside every wanted-outside solid for sure,
    /// without their intervals: then `t` passes [`IntervalPlan::free`] for any `skip` (see
    /// [`AxisLanes::clearly_outside`]). `false` says nothing.
    ///
    /// What we measured (callgrind, the csg bench scene at 240x180, one thread): most hits
    /// and shadowed rays meet a drilled group at the window's entry, away from the holes; the
    /// three cylinders' spans in AVX2 and the candidate search cost about 250 instructions
    /// there, the point test about 40. The whole process went from 279.7 to 272.8 M
    /// instructions, the same image.
    #[inline(always)]
    fn clear_at(&self, ray: &Ray, t: f64) -> bool {
        match &self.outside_lanes {
            Some(lanes) => lanes.clearly_outside(ray, t),
            None => self.inside == self.literals.len(),
        }
    }

    /// The literals' intervals that [`IntervalPlan::window`] and [`IntervalPlan::outside_spans`]
    /// wrote into `slots` (call only after they returned `Some` and `true`).
    #[inline(always)]
    fn written<'s>(&self, slots: &'s [MaybeUninit<Span>; MAX_LITERALS]) -> &'s [Span] {
        let n = self.literals.len().min(MAX_LITERALS);
        // SAFETY: `window` returned `Some` and `outside_spans` true, so they wrote slots
        // `0..literals.len()` (the wanted-inside literals' slots, then every other one), and
        // `MaybeUninit<Span>` has `Span`'s layout.
        unsafe { std::slice::from_raw_parts(slots.as_ptr().cast::<Span>(), n) }
    }

    /// Whether `t` lies outside every wanted-outside interval but literal `skip`'s.
    #[inline(always)]
    fn free(&self, spans: &[Span], t: f64, skip: usize) -> bool {
        spans[self.inside..]
            .iter()
            .enumerate()
            .all(|(k, s)| k + self.inside == skip || !(s.m0 <= t && t <= s.m1))
    }

    /// Whether a candidate at `t` of literal `j` passes the other literals: inside the window
    /// (the wanted-inside literals, `j`'s own interval included, which holds its own ends) and
    /// outside every other wanted-outside interval.
    #[inline(always)]
    fn passes(&self, spans: &[Span], j: usize, t: f64, w: &Window) -> bool {
        t >= w.lo && t <= w.hi && self.free(spans, t, j)
    }

    /// The nearest hit in `(tmin, tmax)` that passes the conditions, on a surface `kind` sees:
    /// its primitive and probe (refined as the member's own probe refines it).
    #[inline(always)]
    pub fn closest(
        &self,
        ray: &Ray,
        inv_dir: DVec3,
        tmin: f64,
        tmax: f64,
        kind: RayKind,
    ) -> Option<(u32, Probe)> {
        self.closest_with::<true>(ray, inv_dir, tmin, tmax, kind)
    }

    /// [`IntervalPlan::closest`], with the shortcut of [`IntervalPlan::clear_at`] where
    /// `CLEAR` (the tests compare both forms).
    #[inline(always)]
    fn closest_with<const CLEAR: bool>(
        &self,
        ray: &Ray,
        inv_dir: DVec3,
        tmin: f64,
        tmax: f64,
        kind: RayKind,
    ) -> Option<(u32, Probe)> {
        let mut slots = [MaybeUninit::uninit(); MAX_LITERALS];
        let w = self.window(&mut slots, ray, inv_dir, tmin, tmax)?;
        let bit = kind_bit(kind);
        // The window's entry when it passes: `nearest_candidate`'s first answer, decided
        // without the wanted-outside intervals where the entry lies clear of their solids.
        let (j, t, part) = if CLEAR
            && self.blind & bit == 0
            && w.lo > tmin
            && w.lo < tmax
            && self.clear_at(ray, w.lo)
        {
            (w.lo_at, w.lo, w.lo_part)
        } else {
            self.closest_in(&mut slots, ray, inv_dir, &w, tmin, tmax, bit)?
        };
        let l = &self.literals[j];
        let t = l.solid.refine(ray, t, part, tmin, tmax);
        Some((l.prim, Probe { t, part }))
    }

    /// [`IntervalPlan::closest`]'s candidate from every literal's interval, in window `w`
    /// (`slots` holding the wanted-inside literals' intervals).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn closest_in(
        &self,
        slots: &mut [MaybeUninit<Span>; MAX_LITERALS],
        ray: &Ray,
        inv_dir: DVec3,
        w: &Window,
        tmin: f64,
        tmax: f64,
        bit: u8,
    ) -> Option<(usize, f64, u32)> {
        if !self.outside_spans(slots, ray, inv_dir, w) {
            return None;
        }
        let spans = self.written(slots);
        if self.blind & bit == 0 {
            self.nearest_candidate(spans, w, tmin, tmax)
        } else {
            self.nearest_visible(spans, w, tmin, tmax, bit)
        }
    }

    /// The nearest passing candidate when every literal's surface is seen: the window's entry
    /// when it passes (no candidate can be nearer), else the nearest passing end of a
    /// wanted-outside interval inside the window, or the window's exit. (A wanted-inside
    /// literal's other ends lie outside the window or at its ends, where they are the ends'
    /// own candidates.)
    #[inline(always)]
    fn nearest_candidate(
        &self,
        spans: &[Span],
        w: &Window,
        tmin: f64,
        tmax: f64,
    ) -> Option<(usize, f64, u32)> {
        if w.lo > tmin && w.lo < tmax && self.free(spans, w.lo, usize::MAX) {
            return Some((w.lo_at, w.lo, spans[w.lo_at].p0));
        }
        let mut best: Option<(usize, f64, u32)> = None;
        let mut limit = tmax;
        for k in self.inside..self.literals.len() {
            let s = spans[k];
            for (t, part) in [(s.t0, s.p0), (s.t1, s.p1)] {
                if t > tmin && t < limit && self.passes(spans, k, t, w) {
                    best = Some((k, t, part));
                    limit = t;
                    break;
                }
            }
        }
        if w.hi > tmin && w.hi < limit && self.free(spans, w.hi, usize::MAX) {
            return Some((w.hi_at, w.hi, spans[w.hi_at].p1));
        }
        best
    }

    /// The nearest passing candidate on a surface of a literal that bit `bit` of
    /// [`Literal::hidden`] does not hide: every literal's ends tried in turn.
    #[inline(never)]
    fn nearest_visible(
        &self,
        spans: &[Span],
        w: &Window,
        tmin: f64,
        tmax: f64,
        bit: u8,
    ) -> Option<(usize, f64, u32)> {
        let mut best: Option<(usize, f64, u32)> = None;
        let mut limit = tmax;
        for (j, l) in self.literals.iter().enumerate() {
            if l.prim == NO_PRIM || l.hidden & bit != 0 {
                continue;
            }
            let s = spans[j];
            // The entry first: when it passes, the exit is farther.
            for (t, part) in [(s.t0, s.p0), (s.t1, s.p1)] {
                if t > tmin && t < limit && self.passes(spans, j, t, w) {
                    best = Some((j, t, part));
                    limit = t;
                    break;
                }
            }
        }
        best
    }

    /// Whether a hit in `(tmin, tmax)` on a shadow-casting surface passes the conditions.
    #[inline(always)]
    pub fn occludes(&self, ray: &Ray, inv_dir: DVec3, tmin: f64, tmax: f64) -> bool {
        self.occludes_with::<true>(ray, inv_dir, tmin, tmax)
    }

    /// [`IntervalPlan::occludes`], with the shortcut of [`IntervalPlan::clear_at`] where
    /// `CLEAR`.
    #[inline(always)]
    fn occludes_with<const CLEAR: bool>(
        &self,
        ray: &Ray,
        inv_dir: DVec3,
        tmin: f64,
        tmax: f64,
    ) -> bool {
        let mut slots = [MaybeUninit::uninit(); MAX_LITERALS];
        let Some(w) = self.window(&mut slots, ray, inv_dir, tmin, tmax) else {
            return false;
        };
        let inside = |t: f64| t > tmin && t < tmax;
        // The window's ends that pass for sure, without the wanted-outside intervals.
        if CLEAR
            && self.blind & 4 == 0
            && ((inside(w.lo) && self.clear_at(ray, w.lo))
                || (inside(w.hi) && self.clear_at(ray, w.hi)))
        {
            return true;
        }
        if !self.outside_spans(&mut slots, ray, inv_dir, &w) {
            return false;
        }
        let spans = self.written(&slots);
        if self.blind & 4 == 0 {
            return (inside(w.lo) && self.free(spans, w.lo, usize::MAX))
                || (self.inside..self.literals.len()).any(|k| {
                    [spans[k].t0, spans[k].t1]
                        .iter()
                        .any(|&t| inside(t) && self.passes(spans, k, t, &w))
                })
                || (inside(w.hi) && self.free(spans, w.hi, usize::MAX));
        }
        self.nearest_visible(spans, &w, tmin, tmax, 4).is_some()
    }
}

/// The part of the ray every passing hit lies in: the intersection `[lo, hi]` of the
/// wanted-inside literals' intervals, and the literals whose ends those are (`usize::MAX`:
/// none, the window is unbounded there).
struct Window {
    lo: f64,
    hi: f64,
    lo_at: usize,
    hi_at: usize,
    /// The part of literal `lo_at`'s surface at `lo`.
    lo_part: u32,
}

impl Window {
    /// Narrows the window to wanted-inside literal `j`'s interval `s`; whether a hit can still
    /// pass in `(tmin, tmax)`.
    #[inline(always)]
    fn take(&mut self, j: usize, s: &Span, tmin: f64, tmax: f64) -> bool {
        // The first literal of the largest entry (smallest exit) holds the window's end, as
        // the earlier literal wins a tie in the member-by-member search. (A NaN end takes no
        // part, as `f64::max` drops it.)
        if s.t0 > self.lo {
            (self.lo, self.lo_at, self.lo_part) = (s.t0, j, s.p0);
        }
        if s.t1 < self.hi {
            (self.hi, self.hi_at) = (s.t1, j);
        }
        !(self.lo > self.hi || self.hi <= tmin || self.lo >= tmax)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::tests::{Gen, from_text};

    /// Bit for bit the same nearest hits and shadow answers with and without the shortcut of
    /// [`IntervalPlan::clear_at`] and the unrolled window of a box and a sphere, for the csg
    /// bench object and variants (holes off centre,
    /// caps inside the box, members hidden from some rays; the objects overlap, each plan is
    /// asked on its own), from outside, from inside and along the holes, with
    /// bounded and unbounded segments; and the shortcut is taken often.
    #[test]
    fn the_shortcuts_change_no_answer() {
        let src = r#"
            difference {
              intersection { box { -0.8, 0.8 } sphere { 0, 1.05 } }
              cylinder { -x*2, x*2, 0.4 } cylinder { -y*2, y*2, 0.4 } cylinder { -z*2, z*2, 0.4 }
              rotate <20, 30, 0> pigment { rgb 1 }
            }
            difference {
              box { -1, 1 } cylinder { -x*0.5, x*2, 0.3 } cylinder { <0.2, -2, 0.1>, <0.2, 2, 0.1>, 0.5 }
              pigment { rgb 1 }
            }
            difference {
              box { -1, 1 } cylinder { -z*2, z*2, 0.5 no_shadow } cylinder { -y*2, y*2, 0.25 }
              rotate y*10 pigment { rgb 1 }
            }
            intersection { box { -1, 1 } sphere { 0, 1.2 } pigment { rgb 1 } }
        "#;
        let scene = from_text(src, &crate::lower::LowerOptions::default());
        let plans: Vec<&IntervalPlan> = scene
            .geometry
            .groups
            .iter()
            .filter_map(|g| g.plan.as_ref())
            .collect();
        assert_eq!(plans.len(), 4, "every object has a plan");
        assert!(plans[..3].iter().all(|p| p.outside_lanes.is_some()));
        assert!(plans[0].box_sphere.is_some() && plans[3].box_sphere.is_some());
        assert!(plans[1].box_sphere.is_none());
        // The reference: the loop over literals, without the shortcut.
        let looped: Vec<IntervalPlan> = plans
            .iter()
            .map(|&p| IntervalPlan {
                box_sphere: None,
                ..p.clone()
            })
            .collect();
        let kinds = [RayKind::Primary, RayKind::Reflection, RayKind::Shadow];
        let mut g = Gen(0xC1EA2E);
        let (mut hits, mut shadowed, mut shortcuts) = (0, 0, 0);
        for i in 0..200_000 {
            let (plan, reference) = (plans[i % plans.len()], &looped[i % plans.len()]);
            let origin = match g.below(4) {
                0 => g.point(0.9),
                // Along a hole.
                1 => {
                    let mut o = g.point(0.35);
                    o[g.below(3) as usize] = 3.0;
                    o
                }
                _ => g.unit() * g.scale(0.0, 1.0) * 2.0,
            };
            let target = match g.below(3) {
                0 => g.point(0.4),
                _ => g.point(1.1),
            };
            let ray = Ray::new(origin, (target - origin) * g.scale(-1.0, 1.0));
            let inv_dir = ray.dir.recip();
            let tmin = [1e-9, 1e-4, 0.3][g.below(3) as usize];
            let tmax = [f64::INFINITY, 0.6, 2.0][g.below(3) as usize];
            let kind = kinds[g.below(3) as usize];
            let want = reference.closest_with::<false>(&ray, inv_dir, tmin, tmax, kind);
            let got = plan.closest_with::<true>(&ray, inv_dir, tmin, tmax, kind);
            let bits = |h: Option<(u32, Probe)>| h.map(|(p, h)| (p, h.t.to_bits(), h.part));
            assert_eq!(
                bits(got),
                bits(want),
                "ray {i}: {ray:?} in ({tmin}, {tmax})"
            );
            let want_any = reference.occludes_with::<false>(&ray, inv_dir, tmin, tmax);
            let got_any = plan.occludes_with::<true>(&ray, inv_dir, tmin, tmax);
            assert_eq!(got_any, want_any, "ray {i}: {ray:?} in ({tmin}, {tmax})");
            hits += usize::from(want.is_some());
            shadowed += usize::from(want_any);
            let mut slots = [MaybeUninit::uninit(); MAX_LITERALS];
            if let Some(w) = plan.window(&mut slots, &ray, inv_dir, tmin, tmax)
                && w.lo > tmin
                && w.lo < tmax
                && plan.clear_at(&ray, w.lo)
            {
                shortcuts += 1;
            }
        }
        assert!(
            hits > 30_000 && shadowed > 30_000 && shortcuts > 20_000,
            "{hits} hits, {shadowed} shadowed, {shortcuts} shortcuts"
        );
    }
}
