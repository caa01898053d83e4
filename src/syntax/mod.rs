//! Stage 1: scene text to a spanned AST, with the pest grammar in `grammar/povray.pest`.
//!
//! Entry point: [`parse`].

pub mod ast;
pub mod keywords;
pub mod numbers;

use crate::diagnostics::{Diagnostic, Diagnostics, FileId, SourceMap, Span};

/// Parses one source file. On a syntax error the items parsed so far are returned... (the grammar
/// stops at the first error; the diagnostic says what was expected there).
pub fn parse(sources: &SourceMap, file: FileId) -> (ast::File, Diagnostics) {
    let _ = sources;
    let diag = Diagnostic::error(Span::new(file, 0, 0), "the parser is not written yet");
    (
        ast::File {
            id: file,
            items: Vec::new(),
        },
        vec![diag],
    )
}
