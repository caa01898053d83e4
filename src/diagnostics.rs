//! Source files and the diagnostics that point into them.
//!
//! Every stage reports user-caused problems as [`Diagnostic`]s: a message, a severity and a primary
//! [`Span`], plus optional secondary labels (for example the chain of macro calls that led to the error).
//! Diagnostics are collected, not thrown; [`render_report`] turns them into miette reports against the
//! [`SourceMap`] that owns the text of every file read (the scene and everything it `#include`s).

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Index of a file in the [`SourceMap`]. Copyable and 4 bytes, so every AST node can carry one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct FileId(pub u32);

/// A byte range in one source file. Small and `Copy` (12 bytes), as in typst.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    /// A span covering `start..end` of `file`.
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end.max(start) as u32,
        }
    }

    /// The span used for values that do not come from any source text (built-ins, defaults).
    pub const fn detached() -> Span {
        Span {
            file: FileId(u32::MAX),
            start: 0,
            end: 0,
        }
    }

    /// Whether this span points at no source text.
    pub fn is_detached(&self) -> bool {
        self.file.0 == u32::MAX
    }

    /// The smallest span covering both (the first one if they are in different files).
    pub fn join(self, other: Span) -> Span {
        if self.file != other.file || other.is_detached() {
            return self;
        }
        if self.is_detached() {
            return other;
        }
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    /// Length in bytes.
    pub fn len(&self) -> usize {
        (self.end - self.start) as usize
    }

    /// Whether the span is empty.
    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }
}

/// One source file: its path (as the user would recognise it) and its text.
#[derive(Debug)]
pub struct SourceFile {
    pub path: PathBuf,
    pub text: Arc<str>,
    /// Byte offset of the start of every line, for line/column look-ups: built on the first
    /// look-up, since most files never need one (a 1M-line mesh file would spend 8 MB on it).
    line_starts: std::sync::OnceLock<Vec<u32>>,
}

impl SourceFile {
    fn new(path: PathBuf, text: Arc<str>) -> SourceFile {
        SourceFile {
            path,
            text,
            line_starts: std::sync::OnceLock::new(),
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let starts = self.line_starts.get_or_init(|| {
            // Offsets fit in u32: spans are u32 too.
            let mut v = vec![0u32];
            v.extend(self.text.match_indices('\n').map(|(i, _)| (i + 1) as u32));
            v
        });
        let line = match starts.binary_search(&(offset as u32)) {
            Ok(l) => l,
            Err(l) => l - 1,
        };
        let start = starts[line] as usize;
        let col = self
            .text
            .get(start..offset)
            .map(|s| s.chars().count())
            .unwrap_or(offset - start);
        (line + 1, col + 1)
    }
}

/// Owns the text of every file that took part in a run, indexed by [`FileId`].
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    /// An empty map.
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    /// Adds a file and returns its id.
    pub fn add(&mut self, path: impl Into<PathBuf>, text: impl Into<Arc<str>>) -> FileId {
        let id = FileId(self.files.len() as u32);
        self.files.push(SourceFile::new(path.into(), text.into()));
        id
    }

    /// The id of a file already added under this path, if any.
    pub fn find(&self, path: &Path) -> Option<FileId> {
        self.files
            .iter()
            .position(|f| f.path == path)
            .map(|i| FileId(i as u32))
    }

    /// The file with this id.
    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.0 as usize)
    }

    /// The source text a span covers ("" for detached or out-of-range spans).
    pub fn snippet(&self, span: Span) -> &str {
        self.get(span.file)
            .and_then(|f| f.text.get(span.start as usize..span.end as usize))
            .unwrap_or("")
    }

    /// `path:line:col` of the start of a span, as used in test expectations and plain-text output.
    pub fn location(&self, span: Span) -> String {
        match self.get(span.file) {
            Some(f) => {
                let (l, c) = f.line_col(span.start as usize);
                format!("{}:{}:{}", f.path.display(), l, c)
            }
            None => "<built-in>".to_string(),
        }
    }
}

/// How bad a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Printed, but the scene still renders (POV-Ray's warnings).
    Warning,
    /// The scene cannot be evaluated or rendered.
    Error,
}

/// A secondary label: another place in the source that explains the primary one.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    pub span: Span,
    pub message: String,
}

/// One problem the user can fix, with the place in their source that causes it.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub message: String,
    /// The offending source.
    pub span: Span,
    /// What the primary label says (e.g. "expected a float").
    pub label: String,
    /// Further places: macro call sites (innermost first), include sites, the earlier declaration...
    pub notes: Vec<Label>,
    /// Free-form advice ("did you mean `Red`?").
    pub help: Option<String>,
}

impl Diagnostic {
    /// An error at `span`.
    pub fn error(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            span,
            label: String::new(),
            notes: Vec::new(),
            help: None,
        }
    }

    /// A warning at `span`.
    pub fn warning(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(span, message)
        }
    }

    /// Sets the primary label text.
    pub fn with_label(mut self, label: impl Into<String>) -> Diagnostic {
        self.label = label.into();
        self
    }

    /// Adds a secondary label.
    pub fn with_note(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.notes.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    /// Sets the help text.
    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// Whether this diagnostic stops the run.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// A one-line plain-text form: `path:line:col: error: message`. Used by tests and pipes.
    pub fn short(&self, sources: &SourceMap) -> String {
        let kind = match self.severity {
            Severity::Warning => "warning",
            Severity::Error => "error",
        };
        format!(
            "{}: {}: {}",
            sources.location(self.span),
            kind,
            self.message
        )
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// The diagnostics of one stage; errors and warnings in the order they were found.
pub type Diagnostics = Vec<Diagnostic>;

/// Whether any diagnostic in the list is an error.
pub fn has_errors(diags: &[Diagnostic]) -> bool {
    diags.iter().any(Diagnostic::is_error)
}

/// A miette-renderable view of one diagnostic. Labels in other files than the primary one are shown as
/// separate related reports, since a miette report carries one source.
#[derive(Debug)]
struct MietteView {
    message: String,
    severity: miette::Severity,
    help: Option<String>,
    src: miette::NamedSource<Arc<str>>,
    labels: Vec<miette::LabeledSpan>,
    related: Vec<MietteView>,
}

impl fmt::Display for MietteView {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for MietteView {}

impl miette::Diagnostic for MietteView {
    fn severity(&self) -> Option<miette::Severity> {
        Some(self.severity)
    }
    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.help
            .as_ref()
            .map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(&self.src)
    }
    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        Some(Box::new(self.labels.iter().cloned()))
    }
    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn miette::Diagnostic> + 'a>> {
        if self.related.is_empty() {
            None
        } else {
            Some(Box::new(
                self.related.iter().map(|r| r as &dyn miette::Diagnostic),
            ))
        }
    }
}

fn view_for(sources: &SourceMap, span: Span) -> (miette::NamedSource<Arc<str>>, bool) {
    match sources.get(span.file) {
        Some(f) => (
            miette::NamedSource::new(f.path.display().to_string(), f.text.clone()),
            true,
        ),
        None => (miette::NamedSource::new("<built-in>", Arc::from("")), false),
    }
}

fn labeled(span: Span, text: &str, primary: bool) -> miette::LabeledSpan {
    let label = if text.is_empty() {
        None
    } else {
        Some(text.to_string())
    };
    let s = miette::SourceSpan::new((span.start as usize).into(), span.len());
    if primary {
        miette::LabeledSpan::new_primary_with_span(label, s)
    } else {
        miette::LabeledSpan::new_with_span(label, s)
    }
}

/// Renders one diagnostic as a miette report (with colours when `fancy` is true) into a string.
pub fn render_report(sources: &SourceMap, diag: &Diagnostic, fancy: bool) -> String {
    let (src, real) = view_for(sources, diag.span);
    let mut labels = Vec::new();
    if real {
        labels.push(labeled(diag.span, &diag.label, true));
    }
    let mut related = Vec::new();
    for note in &diag.notes {
        if note.span.file == diag.span.file && real {
            labels.push(labeled(note.span, &note.message, false));
        } else {
            let (nsrc, nreal) = view_for(sources, note.span);
            related.push(MietteView {
                message: note.message.clone(),
                severity: miette::Severity::Advice,
                help: None,
                src: nsrc,
                labels: if nreal {
                    vec![labeled(note.span, "", true)]
                } else {
                    vec![]
                },
                related: vec![],
            });
        }
    }
    let view = MietteView {
        message: diag.message.clone(),
        severity: match diag.severity {
            Severity::Warning => miette::Severity::Warning,
            Severity::Error => miette::Severity::Error,
        },
        help: diag.help.clone(),
        src,
        labels,
        related,
    };
    let handler = if fancy {
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode())
    } else {
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
    };
    let mut out = String::new();
    if handler.render_report(&mut out, &view).is_err() {
        out = diag.short(sources);
    }
    out
}

/// The closest of `candidates` to `word` by edit distance, for "did you mean" help.
pub fn did_you_mean<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let limit = (word.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .filter(|c| *c != word)
        .map(|c| (edit_distance(word, c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, c)| (*d, c.len()))
        .map(|(_, c)| c)
}

/// Levenshtein distance, case-insensitive for the comparison of letters (POV-Ray users often get case wrong).
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().flat_map(char::to_lowercase).collect();
    let b: Vec<char> = b.chars().flat_map(char::to_lowercase).collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        cur[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one() {
        let mut map = SourceMap::new();
        let id = map.add("a.pov", "ab\ncd\n");
        let f = map.get(id).unwrap();
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(3), (2, 1));
        assert_eq!(f.line_col(4), (2, 2));
    }

    #[test]
    fn suggestions_pick_nearest() {
        assert_eq!(
            did_you_mean("spher", ["sphere", "plane", "box"]),
            Some("sphere")
        );
        assert_eq!(did_you_mean("xyzzy", ["sphere", "plane"]), None);
    }
}
