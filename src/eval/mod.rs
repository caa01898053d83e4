//! Stage 2: the interpreter. Runs directives and macros over the AST and builds the checked
//! scene description ([`crate::desc::SceneDesc`]).
//!
//! Entry point: [`evaluate`].

pub mod array;
pub mod builtins;
pub mod expr;
pub mod fileio;
pub mod format;
pub mod function;
pub mod geometry;
pub mod imagefile;
pub mod interp;
pub mod scene;
pub mod spline;
pub mod value;

#[cfg(test)]
mod tests;

use std::path::PathBuf;

use typed_arena::Arena;

pub use self::interp::{Cursor, Diag, Interp};
pub use self::value::Value;
use crate::desc::SceneDesc;
use crate::diagnostics::{Diagnostic, Diagnostics, FileId, SourceMap, Span, has_errors};
use crate::syntax::ast;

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
            // POV-Ray's values when no animation is asked for (checked with `#debug`).
            frame_number: 0,
            initial_frame: 0,
            final_frame: 0,
            initial_clock: 0.0,
            final_clock: 0.0,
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
///
/// Runs on a thread of its own with a large stack, so that deep (but bounded) macro recursion and
/// nesting never overflow the caller's stack; a panic there becomes an error diagnostic.
pub fn evaluate(sources: &mut SourceMap, main: FileId, options: &EvalOptions) -> EvalOutput {
    let result = std::thread::scope(|s| {
        std::thread::Builder::new()
            .name("whitted-eval".into())
            .stack_size(EVAL_STACK_BYTES)
            .spawn_scoped(s, || evaluate_here(sources, main, options))
            .map(|h| h.join())
    });
    match result {
        Ok(Ok(out)) => out,
        Ok(Err(_)) | Err(_) => EvalOutput {
            scene: None,
            debug_output: String::new(),
            diagnostics: vec![Diagnostic::error(
                Span::new(main, 0, 0),
                "internal error: the interpreter crashed (please report this scene)",
            )],
        },
    }
}

/// Stack of the evaluation thread.
const EVAL_STACK_BYTES: usize = 512 * 1024 * 1024;

fn evaluate_here(sources: &mut SourceMap, main: FileId, options: &EvalOptions) -> EvalOutput {
    let (file, mut diagnostics) = crate::syntax::parse(sources, main);
    if has_errors(&diagnostics) {
        return EvalOutput {
            scene: None,
            debug_output: String::new(),
            diagnostics,
        };
    }
    let arena = Arena::new();
    let file: &ast::File = arena.alloc(file);
    let mut interp = Interp::new(sources, &arena, options, main);
    let result = interp
        .run_top_level(&file.items)
        .and_then(|()| scene::finish(&mut interp));
    diagnostics.append(&mut interp.diagnostics);
    let scene = match result {
        Ok(mut desc) => {
            desc.language_version = interp.effective_version();
            desc.version_given = interp.version_given;
            Some(desc)
        }
        Err(d) => {
            diagnostics.push(interp.with_call_notes(*d.0));
            None
        }
    };
    EvalOutput {
        scene,
        debug_output: std::mem::take(&mut interp.debug_output),
        diagnostics,
    }
}
