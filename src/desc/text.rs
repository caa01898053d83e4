//! The outline of one TrueType glyph, as the `text` object extrudes it.

use glam::DVec2;

/// One piece of a glyph contour, in em units (one em is 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GlyphSegment {
    /// A straight edge from the first point to the second.
    Line(DVec2, DVec2),
    /// A quadratic Bézier from the first point to the third, the second its control point.
    Quad(DVec2, DVec2, DVec2),
}

/// A glyph's contours (the segments of all its contours in file order) and the box POV-Ray gives
/// it, both in em units. A glyph with no contours (a space) is never hit but still has its box.
#[derive(Debug, Clone, PartialEq)]
pub struct GlyphOutline {
    pub segments: Vec<GlyphSegment>,
    /// Lower left of the glyph's box (the font's glyph header, widened to every point).
    pub min: DVec2,
    /// Upper right of the glyph's box.
    pub max: DVec2,
}
