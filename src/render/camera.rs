//! Camera ray generation (semantics reference §1.4, §1.5), with focal blur's lens offset.

use glam::DVec3;

use super::focal::FocalBlur;
use super::ray::Ray;

/// Projection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Projection {
    Perspective,
    Orthographic,
}

/// The camera with POV-Ray's final vectors (no aspect correction).
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    pub projection: Projection,
    pub location: DVec3,
    pub direction: DVec3,
    pub right: DVec3,
    pub up: DVec3,
    /// Focal blur (`aperture != 0` and `blur_samples > 0`); `None`: a pinhole camera.
    pub focal_blur: Option<FocalBlur>,
}

impl Camera {
    /// The ray through image position `(x, y)` in pixels from the top-left corner (pixel centres at +0.5).
    pub fn ray(&self, x: f64, y: f64, width: u32, height: u32) -> Ray {
        let (origin, d) = self.unnormalised(x, y, width, height);
        Ray::new(origin, d.try_normalize().unwrap_or(DVec3::Z))
    }

    /// The ray through image position `(x, y)` from the lens point offset by `lens` (world space,
    /// perpendicular to the view): it meets the pinhole ray on the focal plane (POV-Ray's
    /// `JitterCameraRay`). Needs [`Camera::focal_blur`]; without it this is [`Camera::ray`].
    pub fn lens_ray(&self, x: f64, y: f64, width: u32, height: u32, lens: DVec3) -> Ray {
        let Some(fb) = &self.focal_blur else {
            return self.ray(x, y, width, height);
        };
        let (origin, d) = self.unnormalised(x, y, width, height);
        let d = d * fb.focal_scale - lens;
        Ray::new(origin + lens, d.try_normalize().unwrap_or(DVec3::Z))
    }

    /// Origin and unnormalised direction of the pinhole ray.
    fn unnormalised(&self, x: f64, y: f64, width: u32, height: u32) -> (DVec3, DVec3) {
        let x0 = x / width as f64 - 0.5;
        let y0 = 0.5 - y / height as f64;
        match self.projection {
            Projection::Perspective => (
                self.location,
                self.direction + self.right * x0 + self.up * y0,
            ),
            Projection::Orthographic => (
                self.location + self.right * x0 + self.up * y0,
                self.direction,
            ),
        }
    }
}
