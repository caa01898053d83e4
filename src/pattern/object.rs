//! The `object` pattern's inside test: an object's solids, lowered like the render scene's.

use glam::DVec3;

use crate::render::scene::Solid;

/// The solids of one object (CSG, clipping and inversion included) and the one that stands for
/// the whole object. A point inside it gives the `object` pattern the value 1, outside 0.
#[derive(Debug, Clone, PartialEq)]
pub struct InsideTest {
    pub solids: Vec<Solid>,
    pub root: u32,
}

impl InsideTest {
    /// Whether `p` (in the pattern's space) is inside the object.
    pub fn inside(&self, p: DVec3) -> bool {
        self.solid_inside(self.root, p)
    }

    fn solid_inside(&self, s: u32, p: DVec3) -> bool {
        match self.solids.get(s as usize) {
            Some(Solid::Shape { shape, inverted }) => shape.inside(p) != *inverted,
            Some(Solid::All(v)) => v.iter().all(|&c| self.solid_inside(c, p)),
            Some(Solid::Any(v)) => v.iter().any(|&c| self.solid_inside(c, p)),
            None => false,
        }
    }
}
