//! Runs arbitrary scene text through the whole pipeline and classifies the outcome, for the fuzz
//! target and the mutation test: every input must end in an image or a diagnostic.

use std::time::{Duration, Instant};

use crate::diagnostics::{Diagnostics, SourceMap, has_errors};
use crate::eval::EvalOptions;
use crate::lower::LowerOptions;
use crate::render::RenderOptions;

/// How one input ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// The scene rendered; `nan_pixels` counts non-finite channel values (must be 0).
    Image { nan_pixels: usize },
    /// A user error, reported as a diagnostic (the first message is kept).
    Diagnostic(String),
    /// A stage caught a panic of its own and reported an internal error: a bug.
    InternalError(String),
}

/// Options of [`run_source`].
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Size of the image rendered when the scene is valid (small: the test is about not crashing).
    pub width: u32,
    pub height: u32,
    /// The file name given to the text (include files are searched next to it).
    pub path: std::path::PathBuf,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            width: 8,
            height: 6,
            path: "fuzz.pov".into(),
        }
    }
}

/// Parses, evaluates, lowers and (if all went well) renders `text`, single-threaded. The result says
/// how it ended and how long it took. Panics that a stage does not catch itself propagate (the fuzzer
/// wants to see them).
pub fn run_source(text: &str, options: &RunOptions) -> (Outcome, Duration) {
    let t0 = Instant::now();
    let outcome = run_inner(text, options);
    (outcome, t0.elapsed())
}

fn run_inner(text: &str, options: &RunOptions) -> Outcome {
    let mut sources = SourceMap::new();
    let id = sources.add(options.path.clone(), text);
    let eval_options = EvalOptions {
        image_width: options.width,
        image_height: options.height,
        debug_to_stderr: false,
        ..EvalOptions::default()
    };
    let out = crate::eval::evaluate(&mut sources, id, &eval_options);
    if let Some(o) = classify(&out.diagnostics) {
        return o;
    }
    let Some(desc) = out.scene else {
        return Outcome::InternalError("evaluation gave neither a scene nor an error".into());
    };
    let (scene, diags) = crate::lower::lower(&desc, &LowerOptions::default());
    if let Some(o) = classify(&diags) {
        return o;
    }
    let Some(scene) = scene else {
        return Outcome::InternalError("lowering gave neither a scene nor an error".into());
    };
    let mut render_options = RenderOptions::new(options.width, options.height);
    render_options.threads = Some(1);
    let image = crate::render::render(&scene, &render_options);
    let nan_pixels = image
        .pixels
        .iter()
        .flat_map(|p| p.iter())
        .filter(|v| !v.is_finite())
        .count();
    Outcome::Image { nan_pixels }
}

/// `Some` when the diagnostics end the run: an internal error (a caught panic) or a user error.
fn classify(diags: &Diagnostics) -> Option<Outcome> {
    if let Some(d) = diags
        .iter()
        .find(|d| d.message.starts_with("internal error"))
    {
        return Some(Outcome::InternalError(d.message.clone()));
    }
    if has_errors(diags) {
        let first = diags
            .iter()
            .find(|d| d.is_error())
            .map(|d| d.message.clone());
        return Some(Outcome::Diagnostic(first.unwrap_or_default()));
    }
    None
}
