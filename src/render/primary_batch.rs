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
use crate::render::csg::{DIRECT_MAX, Hit, Nearest, RayKind};
use crate::render::integrator::trace::{BOUND_HUGE, primary_tmin};
use crate::render::ray::Ray;
use crate::render::scene::{Geometry, Primitive};
use crate::render::shapes::{MeshAccel, Placement, Shape};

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
    /// (cleared first): each ray's [`Nearest`] offered the entries in list order, a mesh's
    /// hits found for all the rays at once below their limits.
    fn closest(
        &self,
        geo: &Geometry,
        rays: &[Ray],
        tmin: f64,
        nearest: &mut Vec<Nearest>,
        out: &mut Vec<Option<Hit>>,
    ) {
        // The queries' records kept from strip to strip (two hit records each).
        nearest.iter_mut().for_each(|n| n.reset(BOUND_HUGE));
        nearest.resize_with(rays.len(), || Nearest::new(BOUND_HUGE));
        let (mut limits, mut found, mut object_rays) =
            (Vec::new(), vec![None; rays.len()], Vec::new());
        for entry in &self.entries {
            match *entry {
                Entry::Prim(i) => {
                    for (n, ray) in nearest.iter_mut().zip(rays) {
                        n.offer(geo, i, ray, tmin, RayKind::Primary);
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
                    limits.clear();
                    limits.extend(nearest.iter().map(|n| n.limit));
                    mesh.intersect_batch(shape_rays, tmin, &limits, &mut found);
                    for (n, h) in nearest.iter_mut().zip(&found) {
                        if let Some(h) = h {
                            n.take_full(prim, *h);
                        }
                    }
                }
            }
        }
        out.clear();
        out.extend(nearest.iter().zip(rays).map(|(n, ray)| n.finish(geo, ray)));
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
        let (mut rays, mut pixel_of, mut ray_of, mut hits, mut nearest) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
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
            self.closest(&scene.geometry, &rays, tmin, &mut nearest, &mut hits);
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
