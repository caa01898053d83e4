//! Stage 3: lowering. Turns the scene description into the flat render scene.
//!
//! Entry point: [`lower`]. Objects become primitives with baked transforms and CSG conditions
//! ([`objects`]), textures and finishes are shared by index ([`materials`]), and camera, lights,
//! sky, fog and global settings are resolved ([`environment`]). Every unsupported feature that
//! reaches the scene becomes a diagnostic "unsupported: ..." (a warning, or an error when strict).

mod environment;
mod materials;
mod objects;
pub mod probe;
mod uv;

use crate::desc::{SceneDesc, Unsupported};
use crate::diagnostics::{Diagnostic, Diagnostics, Span};
use crate::render::Scene;
use crate::render::scene::Features;

/// Lowering options.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LowerOptions {
    /// Unsupported features are errors (and no scene is produced) instead of warnings.
    pub strict: bool,
    /// POV-Ray's `Remove_Bounds` (default on): `bounded_by` on simple top-level objects is dropped.
    pub remove_bounds: bool,
    /// Render quality `+Q5` or below: pigments with a `quick_color` show it instead.
    pub quick_colors: bool,
}

impl Default for LowerOptions {
    fn default() -> Self {
        LowerOptions {
            strict: false,
            remove_bounds: true,
            quick_colors: false,
        }
    }
}

/// Diagnostics and options shared by the lowering passes.
pub(crate) struct Report {
    pub diags: Diagnostics,
    pub strict: bool,
}

impl Report {
    /// Records an unsupported feature.
    pub fn unsupported(&mut self, what: &str, span: Span) {
        let msg = format!("unsupported: {what}");
        let d = if self.strict {
            Diagnostic::error(span, msg)
        } else {
            Diagnostic::warning(span, msg)
        };
        self.diags.push(d.with_label("not rendered"));
    }

    /// Records a desc `Unsupported` node.
    pub fn node(&mut self, u: &Unsupported) {
        self.unsupported(&u.what, u.span);
    }

    /// A warning.
    pub fn warn(&mut self, span: Span, msg: impl Into<String>) {
        self.diags.push(Diagnostic::warning(span, msg));
    }
}

/// Lowers a scene description. Unsupported features that reach the scene become diagnostics.
pub fn lower(desc: &SceneDesc, options: &LowerOptions) -> (Option<Scene>, Diagnostics) {
    let mut report = Report {
        diags: Vec::new(),
        strict: options.strict,
    };
    let mut mats = materials::Materials::default();
    mats.noise_generator = desc.global.noise_generator;
    mats.number_of_waves = desc.global.number_of_waves;
    mats.quick_colors = options.quick_colors;
    let mut features = Features::default();
    let env = environment::lower_environment(desc, &mut report, &mut mats, &mut features);
    let geometry = objects::lower_objects(desc, options, &mut report, &mut mats, &mut features);
    mats.record_features(&mut features);
    features.fog = !env.fogs.is_empty();
    let mut shadow_casters = crate::render::shadow_casters::ShadowCasters::new(&geometry);
    shadow_casters.set_filters(&geometry, &mats.textures);
    let shade_plan = crate::render::shade_plan::ShadePlan::compile(
        &mats.textures,
        &mats.finishes,
        &env.lights,
        &env.settings,
        &features,
    );
    let scene = Scene {
        camera: env.camera,
        geometry,
        textures: mats.textures,
        finishes: mats.finishes,
        interiors: mats.interiors,
        lights: env.lights,
        sky: env.sky,
        fogs: env.fogs,
        settings: env.settings,
        gamma: env.gamma,
        features,
        shadow_casters,
        shade_plan,
    };
    let failed = report.diags.iter().any(|d| d.is_error());
    (if failed { None } else { Some(scene) }, report.diags)
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod group_tests;
