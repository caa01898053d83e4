//! Shapes kept in their own space for uv mapping (POV-Ray's uv coordinates are defined there).

use super::objects::placed;
use crate::desc::{self, Transform};
use crate::render::shapes::{BoxShape, PlacedShape, Shape, Sphere};

/// The object's shape in object space, placed by `t` (its transform, or that transform relative to
/// the space its CSG group is lowered in); `None` for shapes whose uv coordinates do not depend on
/// their own space (or that lowering never bakes).
pub(super) fn unbaked(obj: &desc::Object, t: &Transform) -> Option<PlacedShape> {
    let shape = match &obj.shape {
        desc::Shape::Sphere { center, radius } => Shape::Sphere(Sphere {
            center: *center,
            radius: radius.abs(),
        }),
        desc::Shape::Box { min, max } => Shape::Box(BoxShape {
            min: min.min(*max),
            max: min.max(*max),
        }),
        _ => return None,
    };
    Some(placed(shape, t))
}
