//! Instances: one mesh (or any object-space shape) placed many times, each with its own transform.

use super::aabb::{Aabb, Ray};
use glam::{DAffine3, DVec3};

/// A placement of an object-space shape in the world. The top-level BVH over instances is a plain
/// [`super::Bvh`] over their [`Instance::world_bounds`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    /// Object → world.
    pub world_from_object: DAffine3,
    /// World → object.
    pub object_from_world: DAffine3,
}

impl Instance {
    /// The instance placed by `world_from_object`; `None` when the map is singular or not finite.
    pub fn new(world_from_object: DAffine3) -> Option<Instance> {
        let det = world_from_object.matrix3.determinant();
        if det == 0.0 || !det.is_finite() || !world_from_object.is_finite() {
            return None;
        }
        let object_from_world = world_from_object.inverse();
        object_from_world.is_finite().then_some(Instance {
            world_from_object,
            object_from_world,
        })
    }

    /// The world ray in object space. The direction is transformed, not normalised, so a hit
    /// distance `t` means the same point in both spaces and instances' hits compare directly.
    #[inline]
    pub fn ray_to_object(&self, ray: &Ray) -> Ray {
        Ray {
            origin: self.object_from_world.transform_point3(ray.origin),
            dir: self.object_from_world.transform_vector3(ray.dir),
        }
    }

    /// A world box holding the image of the object box `object`.
    pub fn world_bounds(&self, object: &Aabb) -> Aabb {
        object.transformed(&self.world_from_object)
    }

    /// An object-space normal in world space (inverse transpose), not normalised.
    #[inline]
    pub fn normal_to_world(&self, n: DVec3) -> DVec3 {
        self.object_from_world.matrix3.transpose() * n
    }
}
