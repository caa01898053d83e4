//! Stage 1: scene text to a spanned AST, with the pest grammar in `grammar/povray.pest`.
//!
//! Entry point: [`parse`].
//!
//! Conventions of the tree that the interpreter relies on (beyond the shapes in [`ast`]):
//! - Commas and stray `;` between items are dropped; `#declare`'s own `;` is consumed.
//! - A colour prefix takes the whole arithmetic expression after it: `rgb 1 + 0.5` is
//!   `Color(Rgb, 1 + 0.5)`, as in POV-Ray's `Parse_Colour`. Trailing `filter 0.5` etc. are items.
//! - Parenthesised expressions keep no node of their own; the inner expression gets the span of
//!   the parentheses.
//! - A nested initialiser `{1, 2}` inside `array[2][2] { ... }` is a `Block` with keyword `array`,
//!   no dims and a body.
//! - `function W, H { ... }` (the image-map form) stores `W` and `H` in `Block::dims`. A function body
//!   that is one expression is `Body::Items` with a single `Expr` item (which may contain
//!   comparisons, `& |` and `?:`); otherwise it holds the items (`function { pigment { ... } }`).
//! - The right-hand side of `#declare` may be a directive (`#declare A = #if (B) 1 #else 2 #end`),
//!   several `texture` blocks (a layered texture), or `color`/`colour` followed by expressions and
//!   `red`/`green`/`blue`/`filter`/`transmit`/`gray` keywords.
//! - `#declare deprecated once "message" Name = ...` parses; the deprecation is dropped.
//! - `#fopen F "name" write` gives `Other { name: "fopen", args: [Ident F, String, Keyword write] }`;
//!   `#read (F, A)` and `#write (F, ...)` give the items inside the parentheses, with `F` first.
//! - A macro whose body does not parse on its own (it opens or closes braces or parentheses for its
//!   caller, like `HFCreate_` in shapes.inc) gets a body of one `#error` directive (a
//!   `Directive::Message` of kind `Error` whose span is where the structural parse failed), so the
//!   file still parses and calling the macro reports why it cannot run.
//! - A `#` with no directive name is ignored with a warning, as POV-Ray does.

pub mod ast;
mod depth;
mod errors;
pub mod keywords;
pub mod name;
pub mod numbers;
mod parser;
mod source;

pub use source::read_source;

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
    let _timer = crate::stats::PhaseTimer::start(crate::stats::Phase::Parse);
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
