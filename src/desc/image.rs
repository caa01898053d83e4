//! Decoded image files and the `image_map` / `bump_map` / `image_pattern` settings that use them.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use crate::color::Color;

/// A decoded image file, shared by every block that names it with the same gamma handling.
#[derive(Clone, PartialEq)]
pub struct ImageData {
    pub width: u32,
    pub height: u32,
    /// What each texel is.
    pub texels: Texels,
    /// Whether the file had an alpha channel (or a transparent palette entry).
    pub has_alpha: bool,
}

/// The texels of an image, row-major from the top row.
#[derive(Debug, Clone, PartialEq)]
pub enum Texels {
    /// `r g b f t` per texel in the scene's working space (filter 0, transmit `1 - alpha`).
    Direct(Vec<Color>),
    /// A palette image (PNG palette, GIF): the palette entry of each texel and the palette itself
    /// (working space, transmit `1 - alpha`).
    Indexed {
        indices: Vec<u8>,
        palette: Vec<Color>,
    },
}

/// Short on purpose: textures are told apart by their debug text, and an image's texels would
/// make that text huge. The address tells decoded files apart (each is decoded once).
impl std::fmt::Debug for ImageData {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ImageData({}x{} at {:p})",
            self.width, self.height, self as *const ImageData
        )
    }
}

impl ImageData {
    /// The palette, for palette images.
    pub fn palette(&self) -> Option<&[Color]> {
        match &self.texels {
            Texels::Indexed { palette, .. } => Some(palette),
            Texels::Direct(_) => None,
        }
    }
}

/// How the 2-D image is wrapped around the pattern space (`map_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapType {
    /// 0: the unit square of the x-y plane, repeated.
    Planar,
    /// 1: around the unit sphere (longitude, latitude).
    Spherical,
    /// 2: around the unit cylinder along y (angle, height).
    Cylindrical,
    /// 5: around a torus of major radius 1 in the x-z plane.
    Torus,
    /// 7: Debevec's mirror-ball (angular) mapping.
    Angular,
}

/// Texel interpolation (`interpolate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    None,
    /// 2: bilinear.
    Bilinear,
    /// 3: bicubic.
    Bicubic,
    /// 4: normalized distance.
    NormalizedDistance,
}

/// One `image_map {}`, `bump_map {}` or `image_pattern {}`: an image and how it is looked up.
#[derive(Debug, Clone, PartialEq)]
pub struct ImageMap {
    pub image: Arc<ImageData>,
    /// The palette with this block's `filter`/`transmit` entries applied (palette images only).
    pub palette: Option<Vec<Color>>,
    pub map_type: MapType,
    pub once: bool,
    pub interpolate: Interpolation,
    /// `use_color` (true, the default) or `use_index` (bump maps and image patterns of palette images).
    pub use_color: bool,
    /// `filter all` / `transmit all` for images without a palette (POV-Ray 3.7 adds them to every
    /// texel, before interpolation).
    pub filter_all: f64,
    pub transmit_all: f64,
    /// Which pattern axes give u (positive component) and v (negative component); POV-Ray's fixed
    /// `<1, -1, 0>`.
    pub gradient: DVec3,
    /// `use_alpha` (image_pattern): the value is the alpha channel.
    pub use_alpha: bool,
    /// `material_map`: the image picks one of this many textures, and the pattern's value is the
    /// texture's index (see `render::image_map::material_index`).
    pub materials: Option<u32>,
    /// `premultiplied on` (image_map): the file's colours are taken as premultiplied by alpha, so
    /// the lookup divides them by it (POV-Ray's `image_colour_at` for pigments).
    pub premultiplied: bool,
    /// `repeat <u, v>`: the image appears this many times per unit of the map's u and v (POV-Ray
    /// scales the mapped coordinates by it, then wraps them at the image size); default `<1, 1>`.
    pub repeat: DVec2,
    /// `offset <u, v>`: the image is shifted by this fraction of its size in u and v; default 0.
    pub offset: DVec2,
}

impl ImageMap {
    /// `image` mapped with POV-Ray's defaults: planar, repeated, not interpolated, colours used, no
    /// filter/transmit, the fixed `<1, -1, 0>` gradient.
    pub fn with_defaults(image: Arc<ImageData>) -> ImageMap {
        ImageMap {
            image,
            palette: None,
            map_type: MapType::Planar,
            once: false,
            interpolate: Interpolation::None,
            use_color: true,
            filter_all: 0.0,
            transmit_all: 0.0,
            gradient: DVec3::new(1.0, -1.0, 0.0),
            use_alpha: false,
            materials: None,
            premultiplied: false,
            repeat: DVec2::ONE,
            offset: DVec2::ZERO,
        }
    }
}
