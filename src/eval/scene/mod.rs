//! Scene blocks (objects, textures, camera, lights, atmosphere) evaluated into the description.

pub mod camera;
pub mod meshdata;
pub mod transform;
