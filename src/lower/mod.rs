//! Stage 3: lowering. Turns the scene description into the flat render scene.
//!
//! Entry point: [`lower`].

use crate::desc::SceneDesc;
use crate::diagnostics::Diagnostics;
use crate::render::Scene;

/// Lowers a scene description. Unsupported features that reach the scene become diagnostics.
pub fn lower(desc: &SceneDesc) -> (Option<Scene>, Diagnostics) {
    let _ = desc;
    (None, Vec::new())
}
