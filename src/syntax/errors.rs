//! Turning pest's parse errors into readable diagnostics (no grammar rule names reach the user).

use pest::error::{Error, ErrorVariant, InputLocation};

use super::keywords;
use super::parser::Rule;
use crate::diagnostics::{Diagnostic, FileId, Span, did_you_mean};

/// What the user should read for a rule pest expected. `None`: not worth naming.
fn describe(rule: Rule) -> Option<&'static str> {
    use Rule::*;
    Some(match rule {
        rbrace => "`}`",
        lbrace => "`{`",
        rparen => "`)`",
        rbracket => "`]`",
        rangle => "`>` or `,`",
        colon => "`:`",
        expr | full_expr | number | string | ident | call | paren | vector | neg | pos | not
        | color_prefix | fn_expr | arg => "an expression",
        add | sub | mul | div | lt | le | gt | ge | eq | ne | and | or | ternary => "an operator",
        member | index => "an operator",
        keyword | keyword_item | block | generic_block | numbers_block | array_block
        | function_block => "a keyword",
        bad_block => "a keyword",
        entry => "`[`",
        directive | declare | undef | if_dir | ifdef_dir | while_dir | for_dir | switch_dir
        | break_dir | macro_dir | include_dir | version_dir | default_dir | message_dir
        | fopen_dir | fclose_dir | rw_dir | render_dir | bad_directive | cond_block => {
            "a directive"
        }
        d_end => "`#end`",
        d_else => "`#else`",
        d_elseif => "`#elseif`",
        d_case => "`#case`",
        d_range => "`#range`",
        d_declare | d_local | d_undef | d_if | d_ifdef | d_ifndef | d_while | d_for | d_switch
        | d_break | d_macro | d_include | d_version | d_default | d_debug | d_warning | d_error
        | d_fopen | d_fclose | d_read | d_write | d_render | d_statistics => "a directive",
        lvalue => "an identifier",
        param | optional => "a parameter name",
        fn_params | fn_param => "a parameter name",
        dim => "`[`",
        color_kw | color_component => "a colour keyword",
        case_clause => "`#case`",
        range_clause => "`#range`",
        else_clause => "`#else`",
        elseif_clause => "`#elseif`",
        EOI => "the end of the file",
        _ => return None,
    })
}

/// The token found at `pos`, for "unexpected ..." (a word, a directive, a number or one character).
fn found_at(text: &str, pos: usize) -> String {
    let rest = text.get(pos..).unwrap_or("");
    let mut chars = rest.char_indices();
    let Some((_, c)) = chars.next() else {
        return "the end of the file".to_string();
    };
    let word_len = |s: &str| {
        s.find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
            .unwrap_or(s.len())
    };
    if c.is_ascii_alphabetic() || c == '_' {
        return format!("`{}`", &rest[..word_len(rest)]);
    }
    if c == '#' {
        let after = rest[1..].trim_start_matches([' ', '\t']);
        let skipped = rest.len() - after.len();
        let n = word_len(after);
        return format!("`{}`", &rest[..skipped + n]);
    }
    if c.is_ascii_digit() {
        let n = rest
            .find(|ch: char| !(ch.is_ascii_digit() || ch == '.'))
            .unwrap_or(rest.len());
        return format!("`{}`", &rest[..n]);
    }
    format!("`{c}`")
}

/// A diagnostic for a pest error. `text` is the text that was parsed; `base` its offset in `file`.
pub(crate) fn from_pest(e: &Error<Rule>, text: &str, file: FileId, base: usize) -> Diagnostic {
    let pos = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let found = found_at(text, pos);
    let rest = text.get(pos..).unwrap_or("");
    let word_end = rest
        .find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
        .unwrap_or(rest.len());
    let end = if rest.starts_with('#') {
        pos + found.len().saturating_sub(2)
    } else {
        pos + word_end.max(rest.chars().next().map(char::len_utf8).unwrap_or(0))
    };
    let span = Span::new(file, base + pos, base + end.min(text.len()));
    let mut expected: Vec<&'static str> = Vec::new();
    if let ErrorVariant::ParsingError { positives, .. } = &e.variant {
        for r in positives {
            if let Some(d) = describe(*r) {
                if !expected.contains(&d) {
                    expected.push(d);
                }
            }
        }
    }
    // Punctuation first: "expected `}`" is the most useful thing to read.
    expected.sort_by_key(|d| (!d.starts_with('`'), *d));
    let list = match expected.len() {
        0 => String::new(),
        1 => expected[0].to_string(),
        n => format!("{} or {}", expected[..n - 1].join(", "), expected[n - 1]),
    };
    let trimmed = rest.trim_start_matches('#').trim_start_matches([' ', '\t']);
    let mut d = if rest.starts_with('#')
        && ["end", "else", "elseif", "case", "range"].iter().any(|w| {
            trimmed.starts_with(w)
                && !trimmed[w.len()..].starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_')
        })
        && !expected.contains(&"`#end`")
    {
        Diagnostic::error(
            span,
            format!("unexpected {found}: there is no open directive it could belong to"),
        )
        .with_label(format!("unexpected {found}"))
    } else if list.is_empty() {
        Diagnostic::error(span, format!("syntax error: unexpected {found}"))
            .with_label("unexpected here")
    } else {
        Diagnostic::error(span, format!("unexpected {found}, expected {list}"))
            .with_label(format!("expected {list}"))
    };
    if rest.starts_with('#') && expected.contains(&"`#end`") {
        d = d.with_help("a directive is still open here; each `#if`, `#while`, `#for`, `#switch` and `#macro` needs an `#end`");
    }
    let word = &rest[..word_end];
    if !word.is_empty()
        && word.starts_with(|c: char| c.is_ascii_alphabetic())
        && !keywords::is_keyword(word)
    {
        if let Some(s) = did_you_mean(word, keywords::KEYWORDS.iter().copied()) {
            d = d.with_help(format!("did you mean `{s}`?"));
        }
    }
    d
}
