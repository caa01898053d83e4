//! `#fopen`, `#write`, `#read` and `#fclose`: the scene's user files.
//!
//! A file handle is an identifier; while the file is open it is declared (as the file's path, so that
//! `#ifdef (F)` and `defined(F)` work), and reading past the end undefines it, which is how scenes end
//! their `#while (defined(F))` read loops.

use std::collections::HashMap;
use std::io::Write;
use std::path::PathBuf;

use super::format::printf_g;
use super::interp::{Diag, Interp};
use super::value::{Value, Vector};
use crate::diagnostics::Span;
use crate::syntax::ast::{ExprKind, Item, ItemKind, Name};

/// An open user file.
#[derive(Debug)]
pub enum UserFile {
    /// Read: the whole text and the position of the next value.
    Read { text: String, pos: usize },
    Write {
        out: std::io::BufWriter<std::fs::File>,
        path: PathBuf,
    },
}

/// The open files by handle name.
pub type UserFiles = HashMap<Name, UserFile>;

fn handle_of(item: Option<&Item>, span: Span) -> Result<Name, Diag> {
    match item.map(|i| &i.kind) {
        Some(ItemKind::Expr(e)) => match &e.kind {
            ExprKind::Ident(n) => Ok(n.clone()),
            _ => Err(Diag::error(e.span, "a file identifier expected")),
        },
        _ => Err(Diag::error(span, "a file identifier expected")),
    }
}

impl<'a> Interp<'a> {
    /// Runs one of the file directives (`name` without the `#`).
    pub fn file_directive(&mut self, name: &str, args: &'a [Item], span: Span) -> Result<(), Diag> {
        match name {
            "fopen" => self.fopen(args, span),
            "fclose" => {
                let h = handle_of(args.first(), span)?;
                if let Some(UserFile::Write { mut out, path }) = self.files.remove(&h) {
                    out.flush().map_err(|e| {
                        Diag::error(span, format!("cannot write {}: {e}", path.display()))
                    })?;
                }
                self.undef(&h);
                Ok(())
            }
            "write" => self.write_file(args, span),
            "read" => self.read_file(args, span),
            other => Err(self.unsupported(span, &format!("#{other}"))),
        }
    }

    fn fopen(&mut self, args: &'a [Item], span: Span) -> Result<(), Diag> {
        let h = handle_of(args.first(), span)?;
        let Some(Item {
            kind: ItemKind::Expr(name_expr),
            ..
        }) = args.get(1)
        else {
            return Err(Diag::error(span, "#fopen needs a file name"));
        };
        let name = self.expect_string(name_expr)?;
        let mode = match args.get(2).map(|i| &i.kind) {
            Some(ItemKind::Keyword(k)) => *k,
            _ => {
                return Err(Diag::error(
                    span,
                    "#fopen needs `read`, `write` or `append`",
                ));
            }
        };
        let file = match mode {
            "read" => {
                let path = self.find_file(&name, false).ok_or_else(|| {
                    Diag::error(name_expr.span, format!("cannot find file \"{name}\""))
                        .with_label("not found")
                })?;
                let text = std::fs::read_to_string(&path).map_err(|e| {
                    Diag::error(name_expr.span, format!("cannot read \"{name}\": {e}"))
                })?;
                UserFile::Read { text, pos: 0 }
            }
            "write" | "append" => {
                let path = PathBuf::from(&*name);
                let f = std::fs::OpenOptions::new()
                    .create(true)
                    .write(true)
                    .append(mode == "append")
                    .truncate(mode == "write")
                    .open(&path)
                    .map_err(|e| {
                        Diag::error(
                            name_expr.span,
                            format!("cannot open \"{name}\" for writing: {e}"),
                        )
                    })?;
                // A file written now may be included later: forget earlier parses of any file.
                self.forget_parsed_files();
                UserFile::Write {
                    out: std::io::BufWriter::new(f),
                    path,
                }
            }
            other => return Err(Diag::error(span, format!("`{other}` is not a #fopen mode"))),
        };
        self.files.insert(h.clone(), file);
        self.assign(&h, Value::String(name), false);
        Ok(())
    }

    fn write_file(&mut self, args: &'a [Item], span: Span) -> Result<(), Diag> {
        let h = handle_of(args.first(), span)?;
        let mut text = String::new();
        for item in &args[1..] {
            match self.item_value(item)? {
                Value::String(s) => text.push_str(&s),
                Value::Float(f) => text.push_str(&printf_g(f)),
                Value::Vector(v) => text.push_str(&vector_text(&v)),
                Value::Color(c) => text.push_str(&vector_text(&Vector::new(&c.to_array()))),
                other => {
                    return Err(Diag::error(
                        item.span,
                        format!("cannot #write a {}", other.type_name()),
                    ));
                }
            }
        }
        match self.files.get_mut(&h) {
            Some(UserFile::Write { out, path }) => out
                .write_all(text.as_bytes())
                .map_err(|e| Diag::error(span, format!("cannot write {}: {e}", path.display()))),
            Some(UserFile::Read { .. }) => {
                Err(Diag::error(span, format!("`{h}` is open for reading only")))
            }
            None => Err(Diag::error(span, format!("`{h}` is not an open file"))),
        }
    }

    fn read_file(&mut self, args: &'a [Item], span: Span) -> Result<(), Diag> {
        let h = handle_of(args.first(), span)?;
        let mut values = Vec::new();
        let mut at_end = false;
        {
            let Some(UserFile::Read { text, pos }) = self.files.get_mut(&h) else {
                return Err(Diag::error(
                    span,
                    format!("`{h}` is not a file open for reading"),
                ));
            };
            for _ in &args[1..] {
                match next_value(text, pos) {
                    Ok(Some(v)) => values.push(v),
                    Ok(None) => {
                        at_end = true;
                        break;
                    }
                    Err(m) => return Err(Diag::error(span, format!("cannot #read: {m}"))),
                }
            }
            if skip_separators(text, *pos) >= text.len() {
                at_end = true;
            }
        }
        for (item, v) in args[1..].iter().zip(values) {
            let name = handle_of(Some(item), item.span)?;
            self.assign(&name, v, false);
        }
        if at_end {
            self.files.remove(&h);
            self.undef(&h);
        }
        Ok(())
    }

    fn forget_parsed_files(&mut self) {
        self.clear_parse_cache();
    }
}

/// `#write`'s form of a vector: `<%g,%g,%g> ` (with the trailing blank POV-Ray writes).
fn vector_text(v: &Vector) -> String {
    let parts: Vec<String> = v.comps().iter().map(|c| printf_g(*c)).collect();
    format!("<{}> ", parts.join(","))
}

fn skip_separators(text: &str, mut pos: usize) -> usize {
    let b = text.as_bytes();
    while pos < b.len() && (b[pos].is_ascii_whitespace() || b[pos] == b',') {
        pos += 1;
    }
    pos
}

/// The next value of a data file: a number, a `<...>` vector or a `"..."` string.
fn next_value<'a>(text: &str, pos: &mut usize) -> Result<Option<Value<'a>>, String> {
    let b = text.as_bytes();
    let mut p = skip_separators(text, *pos);
    if p >= b.len() {
        *pos = p;
        return Ok(None);
    }
    let v = if b[p] == b'"' {
        let end = text[p + 1..].find('"').ok_or("unterminated string")? + p + 1;
        let s = &text[p + 1..end];
        p = end + 1;
        Value::String(s.into())
    } else if b[p] == b'<' {
        let end = text[p..].find('>').ok_or("unterminated vector")? + p;
        let comps: Vec<f64> = text[p + 1..end]
            .split(',')
            .map(super::format::atof)
            .collect();
        if comps.len() < 2 || comps.len() > 5 {
            return Err(format!("a vector with {} components", comps.len()));
        }
        p = end + 1;
        Value::Vector(Vector::new(&comps))
    } else {
        let start = p;
        while p < b.len() && !(b[p].is_ascii_whitespace() || b[p] == b',') {
            p += 1;
        }
        let word = &text[start..p];
        if word.parse::<f64>().is_err() {
            return Err(format!("`{word}` is not a number, vector or string"));
        }
        Value::Float(super::format::atof(word))
    };
    *pos = p;
    Ok(Some(v))
}
