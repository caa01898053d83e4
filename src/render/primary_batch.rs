//! Camera rays of a tile traced together where the scene is meshes: each mesh's rays in packets.
//!
//! A scene of a few top-level objects (the direct list `Geometry::closest` walks without its
//! BVH), one of them at least a plain mesh, finds the nearest hits of a tile's camera rays entry
//! by entry, in the list's order: each mesh once for all the rays, in packets of four that share
//! one walk of its tree ([`MeshAccel::intersect_batch`]), the other entries ray by ray. Every ray
//! keeps the query's own state (its nearest hit so far bounds the next entry's test), so every
//! hit, and so every pixel, is the one the ray finds alone.

use crate::color::Color;
use crate::render::PixelSampler;
use crate::render::area_light::LightPoints;
use crate::render::camera::Projection;
use crate::render::csg::{DIRECT_MAX, Hit, RayKind};
use crate::render::integrator::trace::{BOUND_HUGE, primary_tmin};
use crate::render::ray::Ray;
use crate::render::scene::{Geometry, Primitive};
use crate::render::shapes::{MeshAccel, Placement, Probe, Shape, ShapeHit};

/// Rows of a tile whose hits are found together: 256 rays of a 32-pixel-wide tile, one call of
/// the mesh's packet traversal, their hits few enough to stay in cache until they are shaded.
const ROWS: u32 = 8;

/// An entry of the scene's list, in the order the nearest-hit query offers them.
enum Entry<'s> {
    /// A primitive offered ray by ray, as the query offers it.
    Prim(u32),
    /// A plain mesh primitive (no conditions, bound or cull box) that camera rays see.
    Mesh {
        prim: u32,
        mesh: &'s MeshAccel,
        placement: Option<&'s Placement>,
    },
}

/// The batched nearest-hit query of a scene's camera rays (see the module docs).
pub(super) struct PrimaryBatch<'s> {
    entries: Vec<Entry<'s>>,
}

/// Whether `p`'s hits are its shape's (what `Geometry::prim_probe` tests without a loop).
fn plain(p: &Primitive) -> bool {
    p.constraint.is_none() && p.cull_box.is_none() && p.bound.is_none()
}

impl<'s> PrimaryBatch<'s> {
    /// The query for `sampler`'s scene, where it applies: pinhole perspective camera rays (one
    /// origin, so one `tmin`), no statistics counted (the generic query counts its tests), at
    /// most [`DIRECT_MAX`] bounded entries and no CSG group (their walk is the generic
    /// query's), and a mesh among the entries.
    pub(super) fn new(sampler: &PixelSampler<'s>) -> Option<PrimaryBatch<'s>> {
        let scene = sampler.tracer.scene;
        let (geo, camera) = (&scene.geometry, &scene.camera);
        if crate::stats::enabled()
            || camera.focal_blur.is_some()
            || camera.projection != Projection::Perspective
            || (sampler.container_matters && sampler.camera_container.is_none())
            || geo.bounded.len() > DIRECT_MAX
        {
            return None;
        }
        let mut entries = Vec::new();
        for &item in geo.unbounded.iter().chain(&geo.bounded) {
            if item & Geometry::GROUP != 0 {
                return None;
            }
            let p = &geo.prims[item as usize];
            entries.push(match &p.shape.shape {
                Shape::Mesh { mesh, .. } if plain(p) && Geometry::visible(p, RayKind::Primary) => {
                    Entry::Mesh {
                        prim: item,
                        mesh,
                        placement: p.shape.placement.as_deref(),
                    }
                }
                _ => Entry::Prim(item),
            });
        }
        entries
            .iter()
            .any(|e| matches!(e, Entry::Mesh { .. }))
            .then_some(PrimaryBatch { entries })
    }

    /// `geo.closest(ray, tmin, BOUND_HUGE, RayKind::Primary)` for each of `rays` into `out`
    /// (cleared first): the entries offered in list order as `Nearest` offers them, each ray's
    /// nearest hit so far the bound of its next test.
    fn closest(&self, geo: &Geometry, rays: &[Ray], tmin: f64, out: &mut Vec<Option<Hit>>) {
        let n = rays.len();
        let mut limit = vec![BOUND_HUGE; n];
        let mut best: Vec<Option<(u32, Probe)>> = vec![None; n];
        // The full hit of each ray's nearest probe when the probe wrote one.
        let mut full = vec![ShapeHit::default(); n];
        let mut found = vec![None; n];
        let mut object_rays = Vec::new();
        for entry in &self.entries {
            match *entry {
                Entry::Prim(i) => {
                    if !Geometry::visible(&geo.prims[i as usize], RayKind::Primary) {
                        continue;
                    }
                    let mut scratch = ShapeHit::default();
                    for (r, ray) in rays.iter().enumerate() {
                        if let Some(h) = geo.prim_probe(i, ray, tmin, limit[r], &mut scratch) {
                            limit[r] = h.t;
                            best[r] = Some((i, h));
                            if h.part == Probe::FULL {
                                std::mem::swap(&mut full[r], &mut scratch);
                            }
                        }
                    }
                }
                Entry::Mesh {
                    prim,
                    mesh,
                    placement,
                } => {
                    // What `PlacedShape::probe` tests: the ray in the mesh's space.
                    let shape_rays = match placement {
                        None => rays,
                        Some(pl) => {
                            object_rays.clear();
                            object_rays.extend(rays.iter().map(|r| pl.ray_to_object(r)));
                            &object_rays[..]
                        }
                    };
                    mesh.intersect_batch(shape_rays, tmin, &limit, &mut found);
                    for (r, h) in found.iter().enumerate() {
                        if let Some(h) = h {
                            limit[r] = h.t;
                            best[r] = Some((
                                prim,
                                Probe {
                                    t: h.t,
                                    part: Probe::FULL,
                                },
                            ));
                            full[r] = *h;
                        }
                    }
                }
            }
        }
        out.clear();
        out.extend(best.iter().zip(rays).zip(&full).map(|((b, ray), full)| {
            b.map(|(prim, probe)| Hit {
                prim,
                shape: geo.prim_finish(prim, ray, probe, full),
            })
        }));
    }

    /// The pixels of the tile at `(x0, y0)` (frame pixels), `w × h`, in row order, without
    /// anti-aliasing: what `PixelSampler::pixel` gives each. Every [`ROWS`] rows' rays are
    /// found together, in 2×2 quads (the most coherent packets of four).
    pub(super) fn tile(
        &self,
        sampler: &PixelSampler,
        x0: u32,
        y0: u32,
        w: u32,
        h: u32,
    ) -> Vec<[f32; 4]> {
        let scene = sampler.tracer.scene;
        let camera = &scene.camera;
        let (width, height) = sampler.frame();
        let tmin = primary_tmin(camera.location);
        let mut out = Vec::with_capacity((w * h) as usize);
        let (mut rays, mut pixel_of, mut ray_of, mut hits) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for top in (0..h).step_by(ROWS as usize) {
            let rows = ROWS.min(h - top);
            rays.clear();
            pixel_of.clear();
            for qy in (0..rows).step_by(2) {
                for qx in (0..w).step_by(2) {
                    for (dy, dx) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                        let (x, y) = (qx + dx, qy + dy);
                        if x < w && y < rows {
                            let (px, py) = (x0 + x, y0 + top + y);
                            rays.push(camera.ray(px as f64 + 0.5, py as f64 + 0.5, width, height));
                            pixel_of.push((y * w + x) as usize);
                        }
                    }
                }
            }
            self.closest(&scene.geometry, &rays, tmin, &mut hits);
            ray_of.clear();
            ray_of.resize(rays.len(), 0);
            for (k, &p) in pixel_of.iter().enumerate() {
                ray_of[p] = k;
            }
            for &k in &ray_of {
                let c = sampler.trace_camera_hit(&rays[k], hits[k].take());
                out.push(PixelSampler::to_pixel(&c));
            }
        }
        out
    }
}

impl PixelSampler<'_> {
    /// `trace_camera_ray(ray, true)` for a camera ray from the camera location whose nearest hit
    /// `hit` was found already. The interiors are the ones `trace_camera_ray_with` picks for
    /// such a ray ([`PrimaryBatch::new`] makes sure the camera's are known where they matter).
    fn trace_camera_hit(&self, ray: &Ray, hit: Option<Hit>) -> Color {
        crate::stats::bump(crate::stats::ray::CAMERA);
        let interiors: &[u32] = match &self.camera_container {
            Some(c) if self.container_matters => c,
            _ => &[],
        };
        Self::clean(
            self.tracer
                .trace_primary_hit(ray, interiors, LightPoints::Grid, hit),
        )
    }
}

#[cfg(test)]
mod tests;
