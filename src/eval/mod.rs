//! Stage 2: the interpreter. Runs directives and macros over the AST and builds the checked
//! scene description ([`crate::desc::SceneDesc`]).
//!
//! Entry point: [`evaluate`].

use std::path::PathBuf;

use crate::desc::SceneDesc;
use crate::diagnostics::{Diagnostic, Diagnostics, FileId, SourceMap, Span};

/// What the command line tells the interpreter.
#[derive(Debug, Clone)]
pub struct EvalOptions {
    /// `+L` / `--include-path` folders, searched after the current directory.
    pub library_paths: Vec<PathBuf>,
    /// `Declare=Name=Value` from the command line.
    pub declares: Vec<(String, f64)>,
    pub image_width: u32,
    pub image_height: u32,
    pub clock: f64,
    pub clock_delta: f64,
    pub clock_on: bool,
    pub frame_number: i64,
    pub initial_frame: i64,
    pub final_frame: i64,
    pub initial_clock: f64,
    pub final_clock: f64,
    /// `+MV` version override.
    pub version: Option<f64>,
    /// Where `#debug` output goes (tests capture it).
    pub debug_to_stderr: bool,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions {
            library_paths: Vec::new(),
            declares: Vec::new(),
            image_width: 800,
            image_height: 600,
            clock: 0.0,
            clock_delta: 0.0,
            clock_on: false,
            frame_number: 0,
            initial_frame: 1,
            final_frame: 1,
            initial_clock: 0.0,
            final_clock: 1.0,
            version: None,
            debug_to_stderr: true,
        }
    }
}

/// The interpreter's result: the scene (if no error stopped it), everything `#debug` printed, and the
/// diagnostics (warnings and errors).
#[derive(Debug, Default)]
pub struct EvalOutput {
    pub scene: Option<SceneDesc>,
    pub debug_output: String,
    pub diagnostics: Diagnostics,
}

/// Evaluates the scene file `main` (already in `sources`); included files are read and added to `sources`.
pub fn evaluate(sources: &mut SourceMap, main: FileId, options: &EvalOptions) -> EvalOutput {
    let _ = options;
    let (_file, mut diagnostics) = crate::syntax::parse(sources, main);
    diagnostics.push(Diagnostic::error(
        Span::new(main, 0, 0),
        "the interpreter is not written yet",
    ));
    EvalOutput {
        scene: None,
        debug_output: String::new(),
        diagnostics,
    }
}
pub mod scene;
