//! Stage 4: the tracer. Renders a flat [`Scene`]; it cannot fail.
//!
//! Entry point: [`render`]. Pixels are independent (one sample function per pixel position), so
//! the image is bit-identical for any thread count and tile order.

pub mod area_light;
pub mod camera;
pub mod csg;
pub mod flat;
pub mod flat_quad;
pub mod focal;
pub mod image;
pub mod image_map;
pub mod integrator;
pub mod light;
pub mod output;
pub mod pattern;
pub mod planes;
mod primary_batch;
pub mod ray;
pub mod sampling;
pub mod scene;
pub mod shade;
pub mod shade_plan;
pub mod shadow_casters;
pub mod shapes;
pub mod sobol;
pub mod sphere_block;
pub mod texture;

#[cfg(test)]
pub(crate) mod tests;

use rayon::prelude::*;

use self::camera::Projection;
pub use self::image::Image;
use self::integrator::trace::Tracer;
use self::ray::Ray;
pub use self::scene::Scene;
use crate::color::Color;

/// Anti-aliasing options (semantics reference §6).
#[derive(Debug, Clone, PartialEq)]
pub struct AntialiasOptions {
    /// `+A` threshold; `None` = off.
    pub threshold: Option<f64>,
    /// `+R`: sub-samples per axis (method 1) or recursion depth (method 2).
    pub depth: u32,
    /// Jitter amount (0 = off).
    pub jitter: f64,
    /// `+AM`: 1 (non-recursive) or 2 (adaptive recursive).
    pub method: u32,
    /// `Antialias_Gamma`: colours are compared after encoding with it.
    pub gamma: f64,
}

impl Default for AntialiasOptions {
    /// POV-Ray's defaults with AA off.
    fn default() -> Self {
        AntialiasOptions {
            threshold: None,
            depth: 3,
            jitter: 1.0,
            method: 1,
            gamma: 2.5,
        }
    }
}

/// How to render.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    /// Worker threads (`None`: all cores).
    pub threads: Option<usize>,
    /// `(x0, y0, x1, y1)` in pixels, end exclusive; `None`: the whole frame.
    pub region: Option<(u32, u32, u32, u32)>,
    pub antialias: AntialiasOptions,
    /// The Sobol sampling mode (`None`: POV-Ray's sampling, anti-aliasing and focal blur).
    pub sobol: Option<sobol::SobolOptions>,
}

impl RenderOptions {
    /// The whole frame at `width × height`, all cores, no AA.
    pub fn new(width: u32, height: u32) -> RenderOptions {
        RenderOptions {
            width,
            height,
            threads: None,
            region: None,
            antialias: AntialiasOptions::default(),
            sobol: None,
        }
    }
}

/// Render block size; also POV-Ray's AA block (method 1 compares only inside a block).
const TILE: u32 = 32;

/// Samples one image position (pixel centre = integer + 0.5) of the full frame.
pub struct PixelSampler<'a> {
    tracer: Tracer<'a>,
    width: u32,
    height: u32,
    /// Container of camera rays when they all start at the same point (perspective).
    camera_container: Option<Vec<u32>>,
    /// Containers of lens rays (perspective camera with focal blur), classified once.
    lens_containers: Option<focal::LensContainers>,
    /// Whether anything reads a ray's container: refraction and interior fade (transparency),
    /// fresnel reflection (its ior ratio), fog and rainbows (only in hollow interiors). Without
    /// them camera rays from lens points skip the inside tests (on the area_focal bench scene
    /// those cost 120M instructions at 160x120, callgrind).
    container_matters: bool,
}

impl<'a> PixelSampler<'a> {
    /// A sampler for a `width × height` frame.
    pub fn new(scene: &'a Scene, width: u32, height: u32) -> PixelSampler<'a> {
        let tracer = Tracer::new(scene);
        let camera_container = (scene.camera.projection == Projection::Perspective)
            .then(|| tracer.camera_container(scene.camera.location));
        let f = &scene.features;
        let container_matters = f.transparency
            || f.fog
            || !scene.sky.rainbows.is_empty()
            || scene
                .finishes
                .iter()
                .any(|fin| fin.reflection.fresnel && fin.reflection.is_active());
        let camera = &scene.camera;
        let lens_containers = match (&camera.focal_blur, camera.projection) {
            (Some(fb), Projection::Perspective) if container_matters => {
                Some(focal::LensContainers::new(
                    &scene.geometry,
                    focal::LensContainers::lens_box(fb, camera.location),
                ))
            }
            _ => None,
        };
        PixelSampler {
            tracer,
            width,
            height,
            camera_container,
            lens_containers,
            container_matters,
        }
    }

    /// The colour (rgb + transmit) at image position `(x, y)`: one camera ray, or POV-Ray's focal
    /// blur loop when the camera has an aperture.
    pub fn sample(&self, x: f64, y: f64) -> Color {
        let camera = &self.tracer.scene.camera;
        match &camera.focal_blur {
            None => {
                let ray = camera.ray(x, y, self.width, self.height);
                self.trace_camera_ray(&ray, true)
            }
            Some(fb) => focal::sample_blurred(self, fb, x, y),
        }
    }

    /// Traces one camera ray; `from_location`: it starts at the camera location (the precomputed
    /// container applies), otherwise its container is found.
    pub(crate) fn trace_camera_ray(&self, ray: &Ray, from_location: bool) -> Color {
        self.trace_camera_ray_with(ray, from_location, area_light::LightPoints::Grid)
    }

    /// [`PixelSampler::trace_camera_ray`] with area lights sampled at `points`.
    pub(crate) fn trace_camera_ray_with(
        &self,
        ray: &Ray,
        from_location: bool,
        points: area_light::LightPoints,
    ) -> Color {
        crate::stats::bump(crate::stats::ray::CAMERA);
        let c = match (&self.camera_container, from_location) {
            _ if !self.container_matters => self.tracer.trace_primary_with(ray, &[], points),
            (Some(c), true) => self.tracer.trace_primary_with(ray, c, points),
            _ => self.tracer.trace_primary_with(
                ray,
                &self.tracer.camera_container(ray.origin),
                points,
            ),
        };
        Self::clean(c)
    }

    /// A traced colour without non-finite channels and without filter.
    fn clean(c: Color) -> Color {
        let clean = |v: f64| if v.is_finite() { v } else { 0.0 };
        Color::rgbft(clean(c.r), clean(c.g), clean(c.b), 0.0, clean(c.t))
    }

    /// Traces a focal-blur camera ray (its origin on the lens), with the lens containers found
    /// once per render where they apply.
    pub(crate) fn trace_lens_ray(&self, ray: &Ray, points: area_light::LightPoints) -> Color {
        match &self.lens_containers {
            Some(lc) => {
                crate::stats::bump(crate::stats::ray::CAMERA);
                let interiors = lc.at(&self.tracer.scene.geometry, ray.origin);
                Self::clean(self.tracer.trace_primary_with(ray, &interiors, points))
            }
            None => self.trace_camera_ray_with(ray, false, points),
        }
    }

    /// Frame size in pixels.
    pub(crate) fn frame(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// One pixel without anti-aliasing.
    pub fn pixel(&self, px: u32, py: u32) -> [f32; 4] {
        Self::to_pixel(&self.sample(px as f64 + 0.5, py as f64 + 0.5))
    }

    /// A sample colour as an image pixel (alpha = 1 − transmit).
    pub fn to_pixel(c: &Color) -> [f32; 4] {
        [c.r as f32, c.g as f32, c.b as f32, (1.0 - c.t) as f32]
    }
}

/// Renders the scene (or a region of it).
pub fn render(scene: &Scene, options: &RenderOptions) -> Image {
    render_with_stats(scene, options).0
}

/// [`render`], with the ray and intersection counts of the render (summed over tiles).
pub fn render_with_stats(scene: &Scene, options: &RenderOptions) -> (Image, crate::stats::Counts) {
    let (w, h) = (options.width.max(1), options.height.max(1));
    let (x0, y0, x1, y1) = options.region.unwrap_or((0, 0, w, h));
    let (x1, y1) = (x1.min(w), y1.min(h));
    let (x0, y0) = (x0.min(x1), y0.min(y1));
    let (rw, rh) = (x1 - x0, y1 - y0);
    let mut image = Image::new(rw, rh, scene.gamma);
    image.offset = (x0, y0);
    let sampler = PixelSampler::new(scene, w, h);
    // Camera rays through meshes in packets, where the scene allows it (own module).
    let batch = primary_batch::PrimaryBatch::new(&sampler);
    let tiles: Vec<(u32, u32)> = (0..rh.div_ceil(TILE))
        .flat_map(|ty| (0..rw.div_ceil(TILE)).map(move |tx| (tx * TILE, ty * TILE)))
        .collect();
    let aa = options.antialias.threshold.map(|thr| {
        let a = &options.antialias;
        (
            a.method,
            sampling::AaParams::new(thr, a.depth, a.jitter, a.gamma, scene.gamma),
        )
    });
    let tile = |tx: u32, ty: u32| -> Vec<[f32; 4]> {
        let (tw, th) = ((TILE).min(rw - tx), (TILE).min(rh - ty));
        if let Some(so) = &options.sobol {
            let mut out = Vec::with_capacity((tw * th) as usize);
            for y in ty..ty + th {
                for x in tx..tx + tw {
                    let c = sobol::sobol_pixel(&sampler, so, x0 + x, y0 + y);
                    out.push(PixelSampler::to_pixel(&c));
                }
            }
            return out;
        }
        let Some((method, params)) = &aa else {
            if let Some(batch) = &batch {
                return batch.tile(&sampler, x0 + tx, y0 + ty, tw, th);
            }
            let mut out = Vec::with_capacity((tw * th) as usize);
            for y in ty..ty + th {
                for x in tx..tx + tw {
                    out.push(sampler.pixel(x0 + x, y0 + y));
                }
            }
            return out;
        };
        let (bx, by) = (i64::from(x0 + tx), i64::from(y0 + ty));
        let colours = if *method == 2 {
            sampling::block_m2(&sampler, params, bx, by, tw as usize, th as usize)
        } else {
            sampling::block_m1(&sampler, params, bx, by, tw as usize, th as usize)
        };
        colours.iter().map(PixelSampler::to_pixel).collect()
    };
    let work = || -> Vec<(Vec<[f32; 4]>, crate::stats::Counts)> {
        tiles
            .par_iter()
            .map(|&(tx, ty)| {
                // Counts left on this thread by earlier work are not this tile's.
                crate::stats::take();
                let pixels = tile(tx, ty);
                (pixels, crate::stats::take())
            })
            .collect()
    };
    let results = match options.threads {
        Some(n) => match rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
        {
            Ok(pool) => pool.install(work),
            Err(_) => work(),
        },
        None => work(),
    };
    let mut counts = crate::stats::Counts::default();
    // Row by row (this runs on one thread after the render: pixel by pixel it took 11 M
    // instructions at 1024x768, callgrind).
    for (&(tx, ty), (tile, tile_counts)) in tiles.iter().zip(results) {
        counts.merge(&tile_counts);
        let tw = TILE.min(rw - tx) as usize;
        for (row, y) in tile.chunks_exact(tw).zip(ty..) {
            let start = (y * rw + tx) as usize;
            image.pixels[start..start + tw].copy_from_slice(row);
        }
    }
    (image, counts)
}
