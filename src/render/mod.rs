//! Stage 4: the tracer. Renders a flat [`Scene`]; it cannot fail.

/// The flat render scene: primitives, materials, lights, camera. No names, no spans.
#[derive(Debug, Default)]
pub struct Scene {}
