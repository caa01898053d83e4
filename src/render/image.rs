//! Rendered images: linear float RGBA as computed, before clipping.

use super::scene::GammaMode;

/// A rendered image (or a region of one).
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// Position of this image's top-left pixel in the full frame.
    pub offset: (u32, u32),
    /// Row-major from the top: linear `[r, g, b, alpha]`, alpha = 1 − transmit.
    pub pixels: Vec<[f32; 4]>,
    /// How the scene's numbers are to be encoded in files.
    pub gamma: GammaMode,
}

impl Image {
    /// A black transparent image.
    pub fn new(width: u32, height: u32, gamma: GammaMode) -> Image {
        Image {
            width,
            height,
            offset: (0, 0),
            pixels: vec![[0.0; 4]; width as usize * height as usize],
            gamma,
        }
    }

    /// The pixel at `(x, y)` of this image.
    pub fn get(&self, x: u32, y: u32) -> [f32; 4] {
        self.pixels[y as usize * self.width as usize + x as usize]
    }
}
