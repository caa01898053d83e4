//! Stage 1: scene text to a spanned AST, with the pest grammar in `grammar/povray.pest`.
//!
//! Entry point: [`parse`].

pub mod ast;
mod depth;
mod errors;
pub mod keywords;
pub mod numbers;
mod parser;

use crate::diagnostics::{Diagnostic, Diagnostics, FileId, SourceMap, Span};

/// How deeply brackets, vectors, prefix operators and directives may nest before the parser refuses
/// the file (a recursive-descent parser must not overflow its stack on hostile input).
pub const MAX_NESTING: usize = 256;

/// Stack size of the parsing thread: generous, since pest recurses once per grammar rule.
const PARSE_STACK: usize = 256 << 20;

/// Parses one source file. On a syntax error the result has no items and one diagnostic that says
/// what was expected where (the grammar stops at the first error); unknown block keywords and
/// directives are reported without stopping.
pub fn parse(sources: &SourceMap, file: FileId) -> (ast::File, Diagnostics) {
    let Some(src) = sources.get(file) else {
        let d = Diagnostic::error(Span::new(file, 0, 0), "internal error: no such source file");
        return (
            ast::File {
                id: file,
                items: Vec::new(),
            },
            vec![d],
        );
    };
    let text: &str = &src.text;
    if let Some((pos, what)) = depth::check(text, MAX_NESTING) {
        let d = Diagnostic::error(
            Span::new(file, pos, pos + 1),
            format!("{what} nest too deeply"),
        )
        .with_label(format!("more than {MAX_NESTING} levels deep here"));
        return (
            ast::File {
                id: file,
                items: Vec::new(),
            },
            vec![d],
        );
    }
    // Run pest on a thread with a big stack; memory is only committed as it is used.
    let result = std::thread::scope(|s| {
        std::thread::Builder::new()
            .name("whitted-parse".into())
            .stack_size(PARSE_STACK)
            .spawn_scoped(s, || parser::parse_text(text, file))
            .map(|h| h.join())
    });
    let (items, diags) = match result {
        Ok(Ok(r)) => r,
        // Thread creation failed (resource limits): parse here instead.
        Err(_) => parser::parse_text(text, file),
        Ok(Err(_)) => {
            let d = Diagnostic::error(
                Span::new(file, 0, 0),
                "internal error: the parser crashed on this file",
            );
            (Vec::new(), vec![d])
        }
    };
    (ast::File { id: file, items }, diags)
}

/// Parses a single expression (with the full operator set, as inside parentheses). For tests and
/// tools; scenes go through [`parse`].
pub fn parse_expr(text: &str, file: FileId) -> Result<ast::Expr, Diagnostic> {
    parser::parse_expr_text(text, file)
}
