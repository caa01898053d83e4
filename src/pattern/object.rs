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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::shapes::{PlacedShape, Shape, Sphere};

    fn ball(center: DVec3, radius: f64, inverted: bool) -> Solid {
        Solid::Shape {
            shape: PlacedShape {
                shape: Shape::Sphere(Sphere { center, radius }),
                placement: None,
            },
            inverted,
        }
    }

    #[test]
    fn difference_is_inside_the_first_and_outside_the_second() {
        // difference { sphere { 0, 1 } sphere { <1, 0, 0>, 0.5 } } as lowering builds it.
        let test = InsideTest {
            solids: vec![
                ball(DVec3::ZERO, 1.0, false),
                ball(DVec3::X, 0.5, true),
                Solid::All(vec![0, 1]),
            ],
            root: 2,
        };
        assert!(test.inside(DVec3::new(-0.5, 0.0, 0.0)));
        assert!(!test.inside(DVec3::new(0.9, 0.0, 0.0)), "in the hole");
        assert!(!test.inside(DVec3::new(0.0, 2.0, 0.0)), "outside both");
        // A root that does not exist is never inside (no panic).
        let broken = InsideTest {
            solids: Vec::new(),
            root: 3,
        };
        assert!(!broken.inside(DVec3::ZERO));
    }
}
