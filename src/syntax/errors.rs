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
        return "end of file".to_string();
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

/// The byte offset (in the parsed text) where a pest error was found.
pub(crate) fn error_pos(e: &Error<Rule>) -> usize {
    match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    }
}

/// Directives that start a statement: where parsing may resume after a syntax error.
const STATEMENT_DIRECTIVES: &[&str] = &[
    "declare", "local", "macro", "include", "version", "default", "if", "ifdef", "ifndef", "while",
    "for", "switch", "debug", "warning", "error", "undef",
];

/// The first offset after `pos` where a statement starts at the beginning of a line, outside every
/// bracket, string, comment and block directive: a `#declare`-like directive or a keyword followed by
/// `{` (`sphere {`, `camera {`). `None` when there is none (the error left something open).
pub(crate) fn resync_point(text: &str, pos: usize) -> Option<usize> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut directives = 0usize;
    let mut line_start = true;
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if line_start && (c == b' ' || c == b'\t' || c == b'\r') {
            i += 1;
            continue;
        }
        let at_line_start = std::mem::replace(&mut line_start, false);
        if at_line_start && i > pos && depth == 0 && directives == 0 && starts_statement(text, i) {
            return Some(i);
        }
        match c {
            b'\n' => {
                line_start = true;
                i += 1;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => i = skip_block_comment(b, i, b.len()),
            b'"' => {
                i += 1;
                while i < b.len() && b[i] != b'"' && b[i] != b'\n' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
            }
            b'{' | b'(' | b'[' => {
                depth += 1;
                i += 1;
            }
            b'}' | b')' | b']' => {
                depth = depth.saturating_sub(1);
                i += 1;
            }
            b'#' => {
                let mut j = i + 1;
                while j < b.len() && (b[j] == b' ' || b[j] == b'\t') {
                    j += 1;
                }
                let start = j;
                while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
                    j += 1;
                }
                match text.get(start..j).unwrap_or("") {
                    "if" | "ifdef" | "ifndef" | "while" | "for" | "switch" | "macro" => {
                        directives += 1
                    }
                    "end" => directives = directives.saturating_sub(1),
                    _ => {}
                }
                i = j.max(i + 1);
            }
            _ => i += 1,
        }
    }
    None
}

/// Whether a statement starts at `i` (see [`resync_point`]).
fn starts_statement(text: &str, i: usize) -> bool {
    let rest = &text[i..];
    let word_len = |s: &str| {
        s.find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
            .unwrap_or(s.len())
    };
    if let Some(after) = rest.strip_prefix('#') {
        let after = after.trim_start_matches([' ', '\t']);
        return STATEMENT_DIRECTIVES.contains(&&after[..word_len(after)]);
    }
    let n = word_len(rest);
    n > 0 && keywords::is_keyword(&rest[..n]) && rest[n..].trim_start().starts_with('{')
}

/// A diagnostic for a pest error. `text` is the text that was parsed; `base` its offset in `file`.
pub(crate) fn from_pest(e: &Error<Rule>, text: &str, file: FileId, base: usize) -> Diagnostic {
    let pos = error_pos(e);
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
    let mut span = Span::new(file, base + pos, base + end.min(text.len()));
    if rest.trim().is_empty() {
        // At the end of the file an empty span would show no label: mark the last character instead.
        let last = text.trim_end();
        if let Some(c) = last.chars().last() {
            span = Span::new(file, base + last.len() - c.len_utf8(), base + last.len());
        }
    }
    let mut expected: Vec<&'static str> = Vec::new();
    if let ErrorVariant::ParsingError { positives, .. } = &e.variant {
        for r in positives {
            if let Some(d) = describe(*r)
                && !expected.contains(&d)
            {
                expected.push(d);
            }
        }
    }
    // Closing punctuation first: "expected `}`" is the most useful thing to read.
    let rank = |d: &str| match d {
        "`}`" | "`)`" | "`]`" | "`>` or `,`" => 0,
        _ if d.starts_with('`') => 1,
        _ => 2,
    };
    expected.sort_by_key(|d| (rank(d), *d));
    let list = match expected.len() {
        0 => String::new(),
        1 => expected[0].to_string(),
        n => format!("{} or {}", expected[..n - 1].join(", "), expected[n - 1]),
    };
    let trimmed = rest.trim_start_matches('#').trim_start_matches([' ', '\t']);
    let opens = open_at(text, pos);
    let unclosed_string = rest.starts_with('"') && {
        let mut chars = rest[1..].chars();
        let mut closed = false;
        while let Some(c) = chars.next() {
            match c {
                '\\' => {
                    chars.next();
                }
                '"' => {
                    closed = true;
                    break;
                }
                _ => {}
            }
        }
        !closed
    };
    let mut d = if unclosed_string {
        Diagnostic::error(
            Span::new(file, base + pos, base + pos + 1),
            "this string is never closed",
        )
        .with_label("the string starts here")
        .with_help("add the closing `\"`")
    } else if rest.starts_with("/*") {
        Diagnostic::error(
            Span::new(file, base + pos, base + pos + 2),
            "this comment is never closed",
        )
        .with_label("the comment starts here")
        .with_help("block comments end with `*/` (and nest: each `/*` needs its own `*/`)")
    } else if rest.starts_with(['}', ')', ']']) && opens.brackets.is_empty() {
        let (close, open) = match rest.as_bytes()[0] {
            b'}' => ('}', '{'),
            b')' => (')', '('),
            _ => (']', '['),
        };
        Diagnostic::error(
            span,
            format!("unexpected `{close}`: there is no open `{open}` it could close"),
        )
        .with_label(format!("unmatched `{close}`"))
    } else if rest.starts_with('#')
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
        // pest names no rule when every attempt failed inside atomic rules: guess from what precedes.
        let before = text.get(..pos).unwrap_or("").trim_end();
        let want = match before.chars().last() {
            Some('=') => "a value",
            Some(',' | '(' | '<' | '+' | '-' | '*' | '/') => "an expression",
            _ => "",
        };
        if want.is_empty() {
            Diagnostic::error(span, format!("syntax error: unexpected {found}"))
                .with_label("unexpected here")
        } else {
            Diagnostic::error(span, format!("unexpected {found}, expected {want}"))
                .with_label(format!("expected {want}"))
        }
    } else {
        Diagnostic::error(span, format!("unexpected {found}, expected {list}"))
            .with_label(format!("expected {list}"))
    };
    // Point at the bracket or directive that is still open, which is usually where the mistake is.
    let closer_wanted = |c: &str| expected.contains(&c);
    if let Some(&(at, c)) = opens.brackets.last() {
        let want = match c {
            b'{' => "`}`",
            b'(' => "`)`",
            _ => "`]`",
        };
        if closer_wanted(want) {
            let ch = c as char;
            d = d.with_note(
                Span::new(file, base + at, base + at + 1),
                format!("this `{ch}` is not closed"),
            );
        }
    }
    if let Some(&(at, len)) = opens.directives.last()
        && closer_wanted("`#end`")
    {
        let what = text.get(at..at + len).unwrap_or("#if");
        d = d.with_note(
            Span::new(file, base + at, base + at + len),
            format!("this `{what}` has no `#end`"),
        );
    }
    if rest.starts_with('#') && expected.contains(&"`#end`") {
        d = d.with_help("a directive is still open here; each `#if`, `#while`, `#for`, `#switch` and `#macro` needs an `#end`");
    }
    let word = &rest[..word_end];
    if !word.is_empty()
        && word.starts_with(|c: char| c.is_ascii_alphabetic())
        && !keywords::is_keyword(word)
        && let Some(s) = did_you_mean(word, keywords::KEYWORDS.iter().copied())
    {
        d = d.with_help(format!("did you mean `{s}`?"));
    }
    d
}

/// Brackets and block directives still open at a position.
struct Open {
    /// Offset and byte of each open `{`, `(` or `[`.
    brackets: Vec<(usize, u8)>,
    /// Offset and length of each open `#if`, `#while`, ... (up to the end of its name).
    directives: Vec<(usize, usize)>,
}

/// Scans `text` up to `pos` (skipping strings and comments) for what is still open there.
fn open_at(text: &str, pos: usize) -> Open {
    let b = text.as_bytes();
    let end = pos.min(b.len());
    let mut open = Open {
        brackets: Vec::new(),
        directives: Vec::new(),
    };
    let mut i = 0;
    while i < end {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < end && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => i = skip_block_comment(b, i, end),
            b'"' => {
                i += 1;
                while i < end && b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
            }
            c @ (b'{' | b'(' | b'[') => {
                open.brackets.push((i, c));
                i += 1;
            }
            b'}' | b')' | b']' => {
                open.brackets.pop();
                i += 1;
            }
            b'#' => {
                let mut j = i + 1;
                while j < b.len() && (b[j] == b' ' || b[j] == b'\t') {
                    j += 1;
                }
                let start = j;
                while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
                    j += 1;
                }
                match text.get(start..j).unwrap_or("") {
                    "if" | "ifdef" | "ifndef" | "while" | "for" | "switch" | "macro" => {
                        open.directives.push((i, j - i))
                    }
                    "end" => {
                        open.directives.pop();
                    }
                    _ => {}
                }
                i = j.max(i + 1);
            }
            _ => i += 1,
        }
    }
    open
}

/// The index after the (nested) block comment that starts at `i`, or `end` if it is never closed.
fn skip_block_comment(b: &[u8], mut i: usize, end: usize) -> usize {
    let mut level = 0usize;
    while i < end {
        if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
            level += 1;
            i += 2;
        } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
            level = level.saturating_sub(1);
            i += 2;
            if level == 0 {
                break;
            }
        } else {
            i += 1;
        }
    }
    i
}
