//! Camera ray generation (semantics reference §1.4, §1.5).

use glam::DVec3;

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
}

impl Camera {
    /// The ray through image position `(x, y)` in pixels from the top-left corner (pixel centres at +0.5).
    pub fn ray(&self, x: f64, y: f64, width: u32, height: u32) -> Ray {
        let x0 = x / width as f64 - 0.5;
        let y0 = 0.5 - y / height as f64;
        match self.projection {
            Projection::Perspective => {
                let d = self.direction + self.right * x0 + self.up * y0;
                Ray::new(self.location, d.try_normalize().unwrap_or(DVec3::Z))
            }
            Projection::Orthographic => Ray::new(
                self.location + self.right * x0 + self.up * y0,
                self.direction.try_normalize().unwrap_or(DVec3::Z),
            ),
        }
    }
}
