//! POV-Ray's reserved words that are not expressions.

/// Sorted list of keywords that the grammar treats as [`crate::syntax::ast::ItemKind::Keyword`] or
/// block keywords (not identifiers).
pub static KEYWORDS: &[&str] = &[];
