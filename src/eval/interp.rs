//! The interpreter state: symbol tables, the item cursor that runs directives and splices macro
//! calls, `#include`, and the error type shared by the whole interpreter.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use smallvec::{SmallVec, smallvec};
use typed_arena::Arena;

use super::EvalOptions;
use super::scene::SceneState;
use super::value::Value;
use crate::diagnostics::{Diagnostic, Diagnostics, FileId, SourceMap, Span};
use crate::hash::FxHashMap;
use crate::syntax::ast::{self, Directive, Expr, ExprKind, Item, ItemKind, Name, SwitchLabel};

/// The most nested macro calls (expression or item level) before evaluation stops.
pub const MAX_MACRO_DEPTH: usize = 256;
/// The most nested `#include`s.
pub const MAX_INCLUDE_DEPTH: usize = 64;
/// The most loop iterations (all `#while`/`#for` loops together) in one evaluation.
pub const MAX_LOOP_ITERATIONS: u64 = 100_000_000;
/// The largest array (elements).
pub const MAX_ARRAY_ELEMENTS: usize = 100_000_000;
/// The longest string (characters).
pub const MAX_STRING_LEN: usize = 16 * 1024 * 1024;
/// Tolerance of SDL's `=`, `!=`, `<=`, `>=` and of truth tests.
pub const EPSILON: f64 = 1e-10;

/// An error that stops evaluation. Boxed so that `Result<Value, Diag>` stays small.
#[derive(Debug, Clone)]
pub struct Diag(pub Box<Diagnostic>);

impl Diag {
    /// An error at `span`.
    pub fn error(span: Span, message: impl Into<String>) -> Diag {
        Diag(Box::new(Diagnostic::error(span, message)))
    }

    /// The diagnostic.
    pub fn diagnostic(&self) -> &Diagnostic {
        &self.0
    }

    /// Sets the primary label.
    pub fn with_label(mut self, label: impl Into<String>) -> Diag {
        self.0.label = label.into();
        self
    }

    /// Sets the help text.
    pub fn with_help(mut self, help: impl Into<String>) -> Diag {
        self.0.help = Some(help.into());
        self
    }

    /// Adds a secondary label.
    pub fn with_note(mut self, span: Span, message: impl Into<String>) -> Diag {
        self.0.notes.push(crate::diagnostics::Label {
            span,
            message: message.into(),
        });
        self
    }
}

impl From<Diagnostic> for Diag {
    fn from(d: Diagnostic) -> Diag {
        Diag(Box::new(d))
    }
}

/// A symbol-table entry: a value, or (for a macro parameter bound to a bare identifier) an alias of
/// the caller's variable.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // values are the common case; boxing them would cost every lookup
enum Entry<'a> {
    Value(Value<'a>),
    Alias { scope: usize, name: Name },
}

/// One symbol table (the global one, or one per active macro call or include file).
#[derive(Debug, Default)]
struct Scope<'a> {
    table: FxHashMap<Name, Entry<'a>>,
}

/// An evaluated macro argument (`None`: left empty) and where it was written.
type ArgEntry<'a> = (Option<Entry<'a>>, Span);

/// An active macro call or include, for the notes of an error raised inside it.
#[derive(Debug, Clone)]
struct CallSite {
    span: Span,
    note: String,
    is_macro: bool,
}

/// A position in a body of items, with the directive frames (loops, branches, macro bodies, included
/// files) that are being executed inside it.
#[derive(Debug)]
pub struct Cursor<'a> {
    // Inline room for the body and one nested frame: every scene block reads its body through a
    // cursor, and a heap-allocated stack cost a malloc and a free per block (30,000 of each, 4.5 M
    // instructions, on the 10,000-sphere bench scene).
    frames: SmallVec<[Frame<'a>; 2]>,
}

#[derive(Debug)]
struct Frame<'a> {
    items: &'a [Item],
    pos: usize,
    kind: FrameKind<'a>,
}

#[derive(Debug)]
enum FrameKind<'a> {
    /// The body itself, or a chosen `#if` branch.
    Plain,
    While {
        cond: &'a Expr,
    },
    For {
        var: &'a Name,
        var_span: Span,
        end: f64,
        step: f64,
    },
    Switch {
        clauses: &'a [ast::SwitchClause],
        idx: usize,
    },
    /// A macro body or an included file: leaving it drops its symbol table.
    Call {
        scope_depth: usize,
        call_depth: usize,
    },
}

impl<'a> Cursor<'a> {
    /// A cursor at the start of `items`.
    pub fn new(items: &'a [Item]) -> Cursor<'a> {
        Cursor {
            frames: smallvec![Frame {
                items,
                pos: 0,
                kind: FrameKind::Plain,
            }],
        }
    }

    /// A cursor over a block's body (an empty one for `Body::Numbers` or no body).
    pub fn of_block(block: &'a ast::Block) -> Cursor<'a> {
        match &block.body {
            Some(ast::Body::Items(items)) => Cursor::new(items),
            _ => Cursor::new(&[]),
        }
    }
}

/// An item with the item list it belongs to and its index there.
pub type Located<'a> = (&'a Item, &'a [Item], usize);

/// The interpreter.
pub struct Interp<'a> {
    /// Every source file read so far (included files are added as they are read).
    pub sources: &'a mut SourceMap,
    arena: &'a Arena<ast::File>,
    /// Parsed include files by path, so that a file included in a loop is parsed once.
    parsed: HashMap<PathBuf, &'a ast::File>,
    scopes: Vec<Scope<'a>>,
    pub options: &'a EvalOptions,
    /// Warnings (and non-fatal errors) found so far.
    pub diagnostics: Diagnostics,
    /// Everything `#debug` printed.
    pub debug_output: String,
    /// The value of the last `#version` (3.7 before any).
    pub version: f64,
    /// Whether a `#version` (or `+MV`) was given: without one the effective version is 3.62.
    pub version_given: bool,
    /// `assumed_gamma` once `global_settings` gave it (set by the scene part; `srgb` colours need it).
    pub assumed_gamma: Option<f64>,
    /// The scene built by the top-level statements.
    pub scene: SceneState<'a>,
    calls: Vec<CallSite>,
    macro_depth: usize,
    include_depth: usize,
    loop_iterations: u64,
    /// The iteration limit (tests lower it).
    pub(crate) loop_limit: u64,
    pub(crate) rand_streams: Vec<u32>,
    /// Files opened with `#fopen`.
    pub(crate) files: super::fileio::UserFiles,
    /// Objects lowered for `trace()` and `inside()`.
    pub(crate) probes: super::geometry::ProbeCache,
    main_file: FileId,
}

impl<'a> Interp<'a> {
    /// A fresh interpreter for the scene file `main`.
    pub fn new(
        sources: &'a mut SourceMap,
        arena: &'a Arena<ast::File>,
        options: &'a EvalOptions,
        main: FileId,
    ) -> Interp<'a> {
        let mut interp = Interp {
            sources,
            arena,
            parsed: HashMap::new(),
            scopes: vec![Scope::default()],
            options,
            diagnostics: Vec::new(),
            debug_output: String::new(),
            version: options.version.unwrap_or(3.7),
            version_given: options.version.is_some(),
            assumed_gamma: None,
            scene: SceneState::default(),
            calls: Vec::new(),
            macro_depth: 0,
            include_depth: 0,
            loop_iterations: 0,
            loop_limit: MAX_LOOP_ITERATIONS,
            rand_streams: Vec::new(),
            files: Default::default(),
            probes: Default::default(),
            main_file: main,
        };
        for (name, value) in &options.declares {
            interp.scopes[0].table.insert(
                Name::from(name.as_str()),
                Entry::Value(Value::Float(*value)),
            );
        }
        interp
    }

    /// The language version the scene is parsed with: `#version`, else 3.62 (POV-Ray's rule).
    pub fn effective_version(&self) -> f64 {
        if self.version_given {
            self.version
        } else {
            3.62
        }
    }

    /// Runs a whole file's items: directives, and top-level statements handed to the scene part.
    pub fn run_top_level(&mut self, items: &'a [Item]) -> Result<(), Diag> {
        let mut cur = Cursor::new(items);
        while let Some(item) = self.next_item(&mut cur)? {
            super::scene::statement(self, item)?;
        }
        Ok(())
    }

    /// Adds the call chain (innermost first) to an error raised while macros or includes were active.
    pub fn with_call_notes(&self, mut diag: Diagnostic) -> Diagnostic {
        for call in self.calls.iter().rev() {
            diag.notes.push(crate::diagnostics::Label {
                span: call.span,
                message: call.note.clone(),
            });
        }
        diag
    }

    /// Records a warning.
    pub fn warn(&mut self, span: Span, message: impl Into<String>) {
        let d = self.with_call_notes(Diagnostic::warning(span, message));
        self.diagnostics.push(d);
    }

    /// An "unsupported: ..." error for a feature the interpreter does not implement.
    pub fn unsupported(&self, span: Span, what: &str) -> Diag {
        Diag::error(span, format!("unsupported: {what}"))
            .with_label("whitted cannot evaluate this yet")
    }

    // ----------------------------------------------------------------------------------------
    // Symbols

    /// The value of a user identifier, following by-reference parameters.
    pub fn lookup(&self, name: &Name) -> Option<&Value<'a>> {
        for scope in self.scopes.iter().rev() {
            match scope.table.get(name) {
                Some(Entry::Value(v)) => return Some(v),
                Some(Entry::Alias { scope, name }) => {
                    return match self.scopes.get(*scope)?.table.get(name) {
                        Some(Entry::Value(v)) => Some(v),
                        _ => None,
                    };
                }
                None => {}
            }
        }
        None
    }

    /// Where `name` resolves: (scope index, name in that scope), following aliases.
    fn resolve_slot(&self, name: &Name) -> Option<(usize, Name)> {
        for (i, scope) in self.scopes.iter().enumerate().rev() {
            if let Some((key, entry)) = scope.table.get_key_value(name) {
                return Some(match entry {
                    Entry::Value(_) => (i, key.clone()),
                    Entry::Alias { scope, name } => (*scope, name.clone()),
                });
            }
        }
        None
    }

    /// Mutable access to the value stored at a resolved slot.
    fn slot_mut(&mut self, scope: usize, name: &Name) -> Option<&mut Value<'a>> {
        match self.scopes.get_mut(scope)?.table.get_mut(name) {
            Some(Entry::Value(v)) => Some(v),
            _ => None,
        }
    }

    /// `#declare name = value` (`local == false`) or `#local name = value`.
    pub fn assign(&mut self, name: &Name, value: Value<'a>, local: bool) {
        // A local that exists already (a `#for` variable on every iteration) is replaced in place:
        // what the insert below would do, with one look-up instead of two and no key copy.
        if local
            && let Some(top) = self.scopes.last_mut()
            && let Some(Entry::Value(v)) = top.table.get_mut(name)
        {
            std::mem::replace(v, value).discard();
            return;
        }
        let (scope, key) = if local {
            let top = self.scopes.len() - 1;
            match self.scopes[top].table.get(name) {
                Some(Entry::Alias { scope, name }) => (*scope, name.clone()),
                _ => (top, name.clone()),
            }
        } else {
            self.resolve_slot(name).unwrap_or((0, name.clone()))
        };
        self.scopes[scope].table.insert(key, Entry::Value(value));
    }

    /// `#undef name`; returns whether it existed.
    pub fn undef(&mut self, name: &Name) -> bool {
        for scope in self.scopes.iter_mut().rev() {
            if scope.table.remove(name).is_some() {
                return true;
            }
        }
        false
    }

    /// Names visible now (for "did you mean" help), sorted so that the suggestion among equally
    /// close names does not depend on the tables' order.
    pub fn visible_names(&self) -> Vec<Name> {
        let mut names: Vec<Name> = self
            .scopes
            .iter()
            .flat_map(|s| s.table.keys().cloned())
            .collect();
        names.sort_unstable();
        names
    }

    fn push_scope(&mut self) -> usize {
        let depth = self.scopes.len();
        self.scopes.push(Scope::default());
        depth
    }

    // ----------------------------------------------------------------------------------------
    // The cursor

    /// The next item of the body that is not a directive, after running every directive met on the
    /// way and splicing in the bodies of macros called as items. `None` at the end of the body.
    pub fn next_item(&mut self, cur: &mut Cursor<'a>) -> Result<Option<&'a Item>, Diag> {
        let item = self.advance(cur)?;
        if let Some(frame) = cur.frames.last_mut()
            && item.is_some()
        {
            frame.pos += 1;
        }
        Ok(item)
    }

    /// Like [`Interp::next_item`], also giving the item list the item belongs to and its index there.
    pub fn next_item_located(&mut self, cur: &mut Cursor<'a>) -> Result<Option<Located<'a>>, Diag> {
        let Some(item) = self.advance(cur)? else {
            return Ok(None);
        };
        let Some(frame) = cur.frames.last_mut() else {
            return Ok(None);
        };
        let at = frame.pos;
        frame.pos += 1;
        Ok(Some((item, frame.items, at)))
    }

    /// Runs `items` as a body (directives and macro calls expanded) and evaluates what it leaves as one
    /// value: a single item, or several consecutive items of one list (`color red 1 green 0`).
    pub fn expanded_value(
        &mut self,
        items: &'a [Item],
        span: Span,
        what: &str,
    ) -> Result<Value<'a>, Diag> {
        let mut cur = Cursor::new(items);
        let mut got: Vec<Located<'a>> = Vec::new();
        let mut first_value = None;
        while let Some(found) = self.next_item_located(&mut cur)? {
            if got.is_empty() {
                // Evaluated at once: it may be the last item of a macro whose locals go when we move on.
                first_value = Some(self.item_value(found.0));
            }
            got.push(found);
        }
        match (got.len(), first_value) {
            (0, _) | (_, None) => Err(Diag::error(span, format!("{what} gives no value"))),
            (1, Some(v)) => v,
            (n, Some(_)) => {
                let (_, list, start) = got[0];
                let consecutive = got
                    .iter()
                    .enumerate()
                    .all(|(k, (_, l, i))| std::ptr::eq(*l, list) && *i == start + k);
                if !consecutive {
                    return Err(Diag::error(span, format!("{what} gives several values")));
                }
                let slice = &list[start..start + n];
                let whole = slice[0].span.join(slice[n - 1].span);
                self.items_value(slice, whole)
            }
        }
    }

    /// The item [`Interp::next_item`] would return, without consuming it (directives before it are
    /// run, since they cannot be skipped anyway).
    ///
    /// Evaluate an item taken with `next_item` *before* peeking past it: if it was the last item of a
    /// macro body, peeking leaves the macro and drops its local variables.
    pub fn peek_item(&mut self, cur: &mut Cursor<'a>) -> Result<Option<&'a Item>, Diag> {
        self.advance(cur)
    }

    /// Runs directives until the top frame's next item is a plain item (returned, not consumed).
    fn advance(&mut self, cur: &mut Cursor<'a>) -> Result<Option<&'a Item>, Diag> {
        loop {
            let Some(frame) = cur.frames.last_mut() else {
                return Ok(None);
            };
            if frame.pos >= frame.items.len() {
                self.end_frame(cur)?;
                continue;
            }
            let items: &'a [Item] = frame.items;
            let item = &items[frame.pos];
            match &item.kind {
                ItemKind::Directive(d) => {
                    frame.pos += 1;
                    self.directive(cur, d, item.span)?;
                }
                ItemKind::Expr(e) => {
                    if let Some((def, args, call_span)) = self.macro_call_of(e) {
                        frame.pos += 1;
                        self.enter_macro(cur, def, args, call_span)?;
                    } else {
                        return Ok(Some(item));
                    }
                }
                _ => return Ok(Some(item)),
            }
        }
    }

    /// If `e` is a bare call of a user macro, the macro, its arguments and the call's span.
    fn macro_call_of(&self, e: &'a Expr) -> Option<(&'a ast::MacroDef, &'a [ast::Arg], Span)> {
        if let ExprKind::Call { callee, args, .. } = &e.kind
            && let Some(Value::Macro(def)) = self.lookup(callee)
        {
            return Some((def, args, e.span));
        }
        None
    }

    /// The end of a frame's items: loop again, go to the next `#switch` clause, or leave the frame.
    #[inline(never)]
    fn end_frame(&mut self, cur: &mut Cursor<'a>) -> Result<(), Diag> {
        let Some(frame) = cur.frames.last_mut() else {
            return Ok(());
        };
        match &mut frame.kind {
            FrameKind::Plain => {
                cur.frames.pop();
            }
            FrameKind::While { cond } => {
                let cond: &'a Expr = cond;
                self.count_iteration(cond.span)?;
                if self.condition(cond)? {
                    if let Some(f) = cur.frames.last_mut() {
                        f.pos = 0;
                    }
                } else {
                    cur.frames.pop();
                }
            }
            FrameKind::For {
                var,
                var_span,
                end,
                step,
            } => {
                let (var, var_span, end, step): (&'a Name, Span, f64, f64) =
                    (var, *var_span, *end, *step);
                self.count_iteration(var_span)?;
                let current = match self.lookup(var) {
                    Some(Value::Float(f)) => *f,
                    Some(other) => {
                        return Err(Diag::error(
                            var_span,
                            format!(
                                "the #for variable `{var}` was changed to a {}",
                                other.type_name()
                            ),
                        ));
                    }
                    None => {
                        return Err(Diag::error(
                            var_span,
                            format!("the #for variable `{var}` was undefined"),
                        ));
                    }
                };
                let next = current + step;
                self.assign(var, Value::Float(next), true);
                if for_continues(next, end, step) {
                    if let Some(f) = cur.frames.last_mut() {
                        f.pos = 0;
                    }
                } else {
                    cur.frames.pop();
                }
            }
            FrameKind::Switch { clauses, idx } => {
                *idx += 1;
                if *idx < clauses.len() {
                    frame.items = &clauses[*idx].body;
                    frame.pos = 0;
                } else {
                    cur.frames.pop();
                }
            }
            FrameKind::Call {
                scope_depth,
                call_depth,
            } => {
                let (s, c) = (*scope_depth, *call_depth);
                self.leave_call(s, c);
                cur.frames.pop();
            }
        }
        Ok(())
    }

    fn leave_call(&mut self, scope_depth: usize, call_depth: usize) {
        self.scopes.truncate(scope_depth.max(1));
        for call in self.calls.drain(call_depth..) {
            if call.is_macro {
                self.macro_depth -= 1;
            } else {
                self.include_depth -= 1;
            }
        }
    }

    fn count_iteration(&mut self, span: Span) -> Result<(), Diag> {
        self.loop_iterations += 1;
        if self.loop_iterations > self.loop_limit {
            return Err(Diag::error(
                span,
                format!(
                    "more than {} loop iterations: is this loop endless?",
                    self.loop_limit
                ),
            ));
        }
        Ok(())
    }

    /// The truth of an `#if`/`#while` condition (a float; `|v| > 1e-10` is true).
    pub fn condition(&mut self, cond: &'a Expr) -> Result<bool, Diag> {
        let v = self.eval_expr(cond)?;
        match v {
            Value::Float(f) => Ok(f.abs() > EPSILON),
            other => Err(Diag::error(
                cond.span,
                format!("float expected but {} expression found", other.type_name()),
            )
            .with_label("a condition must be a float")),
        }
    }

    // ----------------------------------------------------------------------------------------
    // Directives

    // Kept out of line (as are `end_frame` and `enter_macro`): inlined into `advance`, which runs
    // for every item of every block, its locals made `advance`'s stack frame large enough that the
    // prologue and epilogue cost more than the item dispatch itself (7.6 M instructions of the
    // 10,000-sphere bench scene).
    #[inline(never)]
    fn directive(
        &mut self,
        cur: &mut Cursor<'a>,
        d: &'a Directive,
        span: Span,
    ) -> Result<(), Diag> {
        match d {
            Directive::Declare {
                local,
                target,
                value,
            } => {
                let v = self.items_value(value, span)?;
                self.store(target, v, *local)
            }
            Directive::Undef(name, _) => {
                self.undef(name);
                Ok(())
            }
            Directive::If {
                branches,
                otherwise,
            } => {
                for (cond, body) in branches {
                    if self.condition(cond)? {
                        cur.frames.push(Frame {
                            items: body,
                            pos: 0,
                            kind: FrameKind::Plain,
                        });
                        return Ok(());
                    }
                }
                if let Some(body) = otherwise {
                    cur.frames.push(Frame {
                        items: body,
                        pos: 0,
                        kind: FrameKind::Plain,
                    });
                }
                Ok(())
            }
            Directive::IfDef {
                negate,
                target,
                then,
                otherwise,
            } => {
                let defined = self.is_defined(target)?;
                let body = if defined != *negate {
                    Some(then)
                } else {
                    otherwise.as_ref()
                };
                if let Some(body) = body {
                    cur.frames.push(Frame {
                        items: body,
                        pos: 0,
                        kind: FrameKind::Plain,
                    });
                }
                Ok(())
            }
            Directive::While { cond, body } => {
                if self.condition(cond)? {
                    cur.frames.push(Frame {
                        items: body,
                        pos: 0,
                        kind: FrameKind::While { cond },
                    });
                }
                Ok(())
            }
            Directive::For {
                var,
                var_span,
                start,
                end,
                step,
                body,
            } => {
                let start = self.expect_float(start)?;
                let end = self.expect_float(end)?;
                let step = match step {
                    Some(s) => {
                        let v = self.expect_float(s)?;
                        if v == 0.0 {
                            return Err(Diag::error(s.span, "the #for step must not be 0"));
                        }
                        v
                    }
                    None => 1.0,
                };
                // POV-Ray creates the loop variable in the current table (like #local).
                self.assign(var, Value::Float(start), true);
                if for_continues(start, end, step) {
                    let kind = FrameKind::For {
                        var,
                        var_span: *var_span,
                        end,
                        step,
                    };
                    cur.frames.push(Frame {
                        items: body,
                        pos: 0,
                        kind,
                    });
                }
                Ok(())
            }
            Directive::Switch { value, clauses } => self.switch(cur, value, clauses),
            Directive::Break => self.break_out(cur, span),
            Directive::Macro(def) => {
                let def: &'a ast::MacroDef = def;
                self.scopes[0]
                    .table
                    .insert(def.name.clone(), Entry::Value(Value::Macro(def)));
                Ok(())
            }
            Directive::Include(e) => self.include(cur, e, span),
            Directive::Version(e) => {
                let v = self.expect_float(e)?;
                if !(1.0..=10.0).contains(&v) {
                    self.warn(e.span, format!("unusual language version {v}"));
                }
                self.version = v;
                self.version_given = true;
                Ok(())
            }
            Directive::Default(items) => super::scene::default_directive(self, items, span),
            Directive::Message { kind, text } => {
                let s = self.expect_string(text)?;
                match kind {
                    ast::MessageKind::Debug => {
                        self.debug_output.push_str(&s);
                        if self.options.debug_to_stderr {
                            eprint!("{s}");
                        }
                    }
                    ast::MessageKind::Warning => {
                        let msg = s.trim_end().to_string();
                        self.warn(span, msg);
                    }
                    ast::MessageKind::Error => {
                        return Err(
                            Diag::error(span, s.trim_end().to_string()).with_label("#error")
                        );
                    }
                }
                Ok(())
            }
            Directive::Other { name, args } => self.file_directive(name, args, span),
        }
    }

    /// Stores `value` into a declaration target (a name or an array element).
    pub fn store(
        &mut self,
        target: &'a ast::LValue,
        value: Value<'a>,
        local: bool,
    ) -> Result<(), Diag> {
        let value = value.deep_clone();
        if target.indices.is_empty() {
            self.assign(&target.name, value, local);
            return Ok(());
        }
        let idx = self.eval_indices(&target.indices)?;
        let (scope, key) = if local {
            (self.scopes.len() - 1, target.name.clone())
        } else {
            self.resolve_slot(&target.name)
                .unwrap_or((0, target.name.clone()))
        };
        let arr = match self.slot_mut(scope, &key) {
            Some(Value::Array(a)) => Rc::clone(a),
            Some(other) => {
                let t = other.type_name();
                return Err(Diag::error(
                    target.span,
                    format!("`{}` is a {t}, not an array", target.name),
                ));
            }
            None => {
                return Err(Diag::error(
                    target.span,
                    format!("undeclared array `{}`", target.name),
                ));
            }
        };
        let mut a = arr.borrow_mut();
        let flat = array_index(&a, &idx, target.span)?;
        if let Some(existing) = a.type_mismatch(&value) {
            return Err(Diag::error(
                target.span,
                format!(
                    "cannot store a {} in an array of {existing}s",
                    value.type_name()
                ),
            )
            .with_label("POV-Ray arrays hold one type"));
        }
        a.elems[flat] = Some(value);
        Ok(())
    }

    /// Array indices as non-negative integers.
    pub fn eval_indices(&mut self, indices: &'a [Expr]) -> Result<Vec<(i64, Span)>, Diag> {
        indices
            .iter()
            .map(|e| Ok((self.expect_float(e)? as i64, e.span)))
            .collect()
    }

    /// Whether a name (or array element) is defined (`#ifdef`, `defined()`).
    pub fn is_defined(&mut self, target: &'a ast::LValue) -> Result<bool, Diag> {
        let Some(v) = self.lookup(&target.name) else {
            return Ok(false);
        };
        if target.indices.is_empty() {
            return Ok(true);
        }
        let Value::Array(arr) = v else {
            return Ok(false);
        };
        let arr = Rc::clone(arr);
        let idx = self.eval_indices(&target.indices)?;
        let a = arr.borrow();
        Ok(match array_index(&a, &idx, target.span) {
            Ok(flat) => a.elems[flat].is_some(),
            Err(_) => false,
        })
    }

    fn switch(
        &mut self,
        cur: &mut Cursor<'a>,
        value: &'a Expr,
        clauses: &'a [ast::SwitchClause],
    ) -> Result<(), Diag> {
        let v = self.expect_float(value)?;
        for (i, clause) in clauses.iter().enumerate() {
            let matches = match &clause.label {
                SwitchLabel::Case(c) => (self.expect_float(c)? - v).abs() < EPSILON,
                SwitchLabel::Range(lo, hi) => {
                    let lo = self.expect_float(lo)?;
                    let hi = self.expect_float(hi)?;
                    lo <= v && v <= hi
                }
                SwitchLabel::Else => true,
            };
            if matches {
                let kind = FrameKind::Switch { clauses, idx: i };
                cur.frames.push(Frame {
                    items: &clause.body,
                    pos: 0,
                    kind,
                });
                return Ok(());
            }
        }
        Ok(())
    }

    /// `#break`: leaves the innermost `#while`, `#for` or `#switch` (or, with none inside the current
    /// macro body, the macro).
    fn break_out(&mut self, cur: &mut Cursor<'a>, span: Span) -> Result<(), Diag> {
        while let Some(frame) = cur.frames.last() {
            match frame.kind {
                FrameKind::While { .. } | FrameKind::For { .. } | FrameKind::Switch { .. } => {
                    if let FrameKind::For { var, end, step, .. } = frame.kind {
                        // As in POV-Ray, the variable keeps its value when the loop is left early.
                        let _ = (var, end, step);
                    }
                    cur.frames.pop();
                    return Ok(());
                }
                FrameKind::Call {
                    scope_depth,
                    call_depth,
                } => {
                    self.leave_call(scope_depth, call_depth);
                    cur.frames.pop();
                    return Ok(());
                }
                FrameKind::Plain => {
                    if cur.frames.len() == 1 {
                        break;
                    }
                    cur.frames.pop();
                }
            }
        }
        Err(Diag::error(
            span,
            "#break outside #while, #for, #switch or a macro body",
        ))
    }

    // ----------------------------------------------------------------------------------------
    // Macros

    /// Binds a macro's parameters and pushes its body as a frame of `cur`.
    #[inline(never)]
    fn enter_macro(
        &mut self,
        cur: &mut Cursor<'a>,
        def: &'a ast::MacroDef,
        args: &'a [ast::Arg],
        call_span: Span,
    ) -> Result<(), Diag> {
        let (scope_depth, call_depth) = self.bind_macro(def, args, call_span)?;
        cur.frames.push(Frame {
            items: &def.body,
            pos: 0,
            kind: FrameKind::Call {
                scope_depth,
                call_depth,
            },
        });
        Ok(())
    }

    /// Evaluates the arguments in the caller's scope, then opens the macro's table with the parameters.
    /// Returns the depths to truncate to when the call ends.
    fn bind_macro(
        &mut self,
        def: &'a ast::MacroDef,
        args: &'a [ast::Arg],
        call_span: Span,
    ) -> Result<(usize, usize), Diag> {
        if self.macro_depth >= MAX_MACRO_DEPTH {
            return Err(Diag::error(
                call_span,
                format!(
                    "macro calls nested more than {MAX_MACRO_DEPTH} deep (endless recursion of `{}`?)",
                    def.name
                ),
            ));
        }
        // `M()` is a call without arguments, not one empty argument.
        let args: &'a [ast::Arg] =
            if def.params.is_empty() && args.len() == 1 && args[0].items.is_empty() {
                &[]
            } else {
                args
            };
        let required = def.params.iter().filter(|p| !p.optional).count();
        if args.len() < required
            && let Some(entries) = self.split_object_args(args, def.params.len())?
        {
            return self.bind_entries(def, entries, call_span);
        }
        if args.len() > def.params.len() || args.len() < required {
            let expected = if required == def.params.len() {
                format!("{}", def.params.len())
            } else {
                format!("{required} to {}", def.params.len())
            };
            return Err(Diag::error(
                call_span,
                format!(
                    "macro `{}` takes {expected} argument{}, but {} {} given",
                    def.name,
                    if def.params.len() == 1 { "" } else { "s" },
                    args.len(),
                    if args.len() == 1 { "was" } else { "were" }
                ),
            )
            .with_note(def.name_span, "macro defined here"));
        }
        let mut bound: Vec<(Name, Entry<'a>)> = Vec::with_capacity(def.params.len());
        for (i, param) in def.params.iter().enumerate() {
            let arg = args.get(i);
            let entry = match arg {
                None => None,
                Some(arg) if arg.items.is_empty() => {
                    if !param.optional {
                        return Err(Diag::error(
                            arg.span,
                            format!(
                                "missing argument for parameter `{}` of macro `{}`",
                                param.name, def.name
                            ),
                        ));
                    }
                    None
                }
                Some(arg) => {
                    if let [
                        Item {
                            kind:
                                ItemKind::Expr(Expr {
                                    kind: ExprKind::Ident(name),
                                    ..
                                }),
                            ..
                        },
                    ] = arg.items.as_slice()
                        && !super::builtins::is_builtin_ident(name)
                    {
                        match self.resolve_slot(name) {
                            Some((scope, key)) => Some(Entry::Alias { scope, name: key }),
                            None => {
                                return Err(Diag::error(
                                    arg.span,
                                    format!("cannot pass the undeclared identifier `{name}` as a macro argument"),
                                )
                                .with_label("not declared")
                                .with_help("declare it before the call"));
                            }
                        }
                    } else {
                        Some(Entry::Value(
                            self.items_value(&arg.items, arg.span)?.deep_clone(),
                        ))
                    }
                }
            };
            if let Some(entry) = entry {
                bound.push((param.name.clone(), entry));
            }
        }
        Ok(self.open_macro_scope(def, bound, call_span))
    }

    /// Opens the macro's scope with its bound parameters.
    fn open_macro_scope(
        &mut self,
        def: &'a ast::MacroDef,
        bound: Vec<(Name, Entry<'a>)>,
        call_span: Span,
    ) -> (usize, usize) {
        let call_depth = self.calls.len();
        self.calls.push(CallSite {
            span: call_span,
            note: format!("in this call of macro `{}`", def.name),
            is_macro: true,
        });
        self.macro_depth += 1;
        let scope_depth = self.push_scope();
        self.scopes[scope_depth].table.extend(bound);
        (scope_depth, call_depth)
    }

    /// POV-Ray ends an expression after an object (or other non-numeric) value, so that
    /// `Align_Object(Obj -y, <0,0,0>)` passes `Obj` and `-y` as two arguments (commas between macro
    /// arguments are optional). Used only when a call has too few arguments: when one of them is a
    /// `+`/`-` chain starting with such a value, every argument is evaluated here, in order, and the
    /// chain is split. `None` when no argument is such a chain.
    fn split_object_args(
        &mut self,
        args: &'a [ast::Arg],
        params: usize,
    ) -> Result<Option<Vec<ArgEntry<'a>>>, Diag> {
        fn spine(e: &Expr) -> (&Expr, Vec<(ast::BinOp, &Expr)>) {
            let mut terms = Vec::new();
            let mut cur = e;
            while let ExprKind::Binary(op @ (ast::BinOp::Add | ast::BinOp::Sub), l, r) = &cur.kind {
                terms.push((*op, &**r));
                cur = l;
            }
            terms.reverse();
            (cur, terms)
        }
        let chain = |a: &'a ast::Arg| -> Option<&'a Expr> {
            match a.items.as_slice() {
                [
                    Item {
                        kind: ItemKind::Expr(e),
                        ..
                    },
                ] if matches!(spine(e).0.kind, ExprKind::Ident(_) | ExprKind::Call { .. })
                    && !spine(e).1.is_empty() =>
                {
                    Some(e)
                }
                _ => None,
            }
        };
        // `M(object { O } -y)`: a block followed by more items.
        let block_then_more =
            |a: &'a ast::Arg| a.items.len() >= 2 && matches!(a.items[0].kind, ItemKind::Block(_));
        if !args
            .iter()
            .any(|a| chain(a).is_some() || block_then_more(a))
        {
            return Ok(None);
        }
        let mut out = Vec::with_capacity(params);
        for arg in args {
            if block_then_more(arg) {
                let (first, rest) = arg.items.split_at(1);
                let v = self.item_value(&first[0])?;
                out.push((Some(Entry::Value(v)), first[0].span));
                let whole = rest[0].span.join(rest[rest.len() - 1].span);
                let r = self.items_value(rest, whole)?.deep_clone();
                out.push((Some(Entry::Value(r)), whole));
                continue;
            }
            let Some(e) = chain(arg) else {
                if arg.items.is_empty() {
                    out.push((None, arg.span));
                } else {
                    let v = self.items_value(&arg.items, arg.span)?.deep_clone();
                    out.push((Some(Entry::Value(v)), arg.span));
                }
                continue;
            };
            let (first, terms) = spine(e);
            let v = self.eval_expr(first)?;
            let numeric = super::expr::Num::of(&v).is_some() || matches!(v, Value::String(_));
            let mut rest: Option<(Value<'a>, Span)> = None;
            let mut acc = if numeric {
                Some((v.clone(), first.span))
            } else {
                None
            };
            for (op, t) in terms {
                let tv = self.eval_expr(t)?;
                let next = match acc.take().or_else(|| rest.take()) {
                    Some((a, sp)) => {
                        let whole = sp.join(t.span);
                        (self.binary_values(op, a, sp, tv, t.span, whole)?, whole)
                    }
                    // The first term after the object: its sign is a prefix.
                    None => {
                        let mut n = self.num(&tv, t.span, "a number")?;
                        if op == ast::BinOp::Sub {
                            for x in n.c.iter_mut().take(n.terms) {
                                *x = -*x;
                            }
                        }
                        (n.into_value(), t.span)
                    }
                };
                if numeric {
                    acc = Some(next);
                } else {
                    rest = Some(next);
                }
            }
            if let Some((a, sp)) = acc {
                out.push((Some(Entry::Value(a)), sp));
                continue;
            }
            // The object itself, by reference when it is a plain identifier.
            let entry = match &first.kind {
                ExprKind::Ident(name) if !super::builtins::is_builtin_ident(name) => {
                    match self.resolve_slot(name) {
                        Some((scope, key)) => Entry::Alias { scope, name: key },
                        None => Entry::Value(v),
                    }
                }
                _ => Entry::Value(v),
            };
            out.push((Some(entry), first.span));
            if let Some((r, sp)) = rest {
                out.push((Some(Entry::Value(r)), sp));
            }
        }
        Ok(Some(out))
    }

    /// Binds already evaluated arguments (see [`Interp::split_object_args`]).
    fn bind_entries(
        &mut self,
        def: &'a ast::MacroDef,
        entries: Vec<ArgEntry<'a>>,
        call_span: Span,
    ) -> Result<(usize, usize), Diag> {
        let required = def.params.iter().filter(|p| !p.optional).count();
        if entries.len() > def.params.len() || entries.len() < required {
            return Err(Diag::error(
                call_span,
                format!(
                    "macro `{}` takes {} argument{}, but {} {} given",
                    def.name,
                    def.params.len(),
                    if def.params.len() == 1 { "" } else { "s" },
                    entries.len(),
                    if entries.len() == 1 { "was" } else { "were" }
                ),
            )
            .with_note(def.name_span, "macro defined here"));
        }
        let mut bound = Vec::with_capacity(entries.len());
        for (param, (entry, span)) in def.params.iter().zip(entries) {
            match entry {
                Some(e) => bound.push((param.name.clone(), e)),
                None if param.optional => {}
                None => {
                    return Err(Diag::error(
                        span,
                        format!(
                            "missing argument for parameter `{}` of macro `{}`",
                            param.name, def.name
                        ),
                    ));
                }
            }
        }
        Ok(self.open_macro_scope(def, bound, call_span))
    }

    /// A macro called inside an expression: its body must leave exactly one item, whose value is the
    /// call's value.
    pub fn call_macro_value(
        &mut self,
        def: &'a ast::MacroDef,
        args: &'a [ast::Arg],
        call_span: Span,
    ) -> Result<Value<'a>, Diag> {
        let (scope_depth, call_depth) = self.bind_macro(def, args, call_span)?;
        let value = self.expanded_value(&def.body, call_span, &format!("macro `{}`", def.name))?;
        // The body was the cursor's root frame, so the call itself is closed here.
        self.leave_call(scope_depth, call_depth);
        Ok(value)
    }

    // ----------------------------------------------------------------------------------------
    // Values of items

    /// The value of a declaration right-hand side or macro argument (one item or several).
    pub fn items_value(&mut self, items: &'a [Item], span: Span) -> Result<Value<'a>, Diag> {
        match items {
            [] => Err(Diag::error(span, "a value is missing here")),
            _ if items
                .iter()
                .any(|i| matches!(i.kind, ItemKind::Directive(_))) =>
            {
                // `#declare T = #if (A) texture {...} #else texture {...} #end`
                self.expanded_value(items, span, "this declaration")
            }
            [single] => self.item_value(single),
            _ if items
                .iter()
                .all(|i| matches!(&i.kind, ItemKind::Block(b) if b.keyword == "texture")) =>
            {
                // `#declare T = texture {...} texture {...}`: a layered texture, the last on top.
                let mut tex: Option<crate::desc::Texture> = None;
                for item in items {
                    match self.item_value(item)? {
                        Value::Texture(t) => {
                            crate::eval::scene::object::link_textures(&mut tex, t, item.span)?
                        }
                        other => {
                            return Err(Diag::error(
                                item.span,
                                format!("texture expected but {} found", other.type_name()),
                            ));
                        }
                    }
                }
                let layers = tex.map(|t| t.layers).unwrap_or_default();
                Ok(Value::Texture(crate::desc::Texture { layers, span }))
            }
            _ => super::scene::items_value(self, items, span),
        }
    }

    /// The value of one item: an expression, or a block (`function`, `spline` and `array` here,
    /// scene blocks by the scene part).
    pub fn item_value(&mut self, item: &'a Item) -> Result<Value<'a>, Diag> {
        match &item.kind {
            ItemKind::Expr(e) => self.eval_expr(e),
            ItemKind::Block(b) => self.block_value(b, item.span),
            ItemKind::Keyword(_) | ItemKind::CondBlock { .. } => {
                super::scene::items_value(self, std::slice::from_ref(item), item.span)
            }
            ItemKind::Entry(_) => Err(Diag::error(
                item.span,
                "a map entry `[...]` is not a value here",
            )),
            ItemKind::Directive(_) => Err(Diag::error(item.span, "a directive is not a value")),
        }
    }

    /// The value of a block: the interpreter's own blocks, or the scene part's.
    pub fn block_value(&mut self, block: &'a ast::Block, span: Span) -> Result<Value<'a>, Diag> {
        match block.keyword {
            "function" => self.function_block(block, span),
            "array" => self.array_block(block, span),
            "spline" => self.spline_block(block, span),
            _ => super::scene::block_value(self, block, span),
        }
    }

    /// The next item of a body evaluated as a value, with its span.
    pub fn next_value(&mut self, cur: &mut Cursor<'a>) -> Result<Option<(Value<'a>, Span)>, Diag> {
        match self.next_item(cur)? {
            Some(item) => Ok(Some((self.item_value(item)?, item.span))),
            None => Ok(None),
        }
    }

    // ----------------------------------------------------------------------------------------
    // #include

    fn include(&mut self, cur: &mut Cursor<'a>, e: &'a Expr, span: Span) -> Result<(), Diag> {
        let name = self.expect_string(e)?;
        if self.include_depth >= MAX_INCLUDE_DEPTH {
            let chain: Vec<String> = self
                .calls
                .iter()
                .filter(|c| !c.is_macro)
                .map(|c| self.sources.snippet(c.span).to_string())
                .collect();
            let cyclic = chain.iter().any(|c| c.contains(&*name));
            return Err(Diag::error(
                e.span,
                format!(
                    "#include nested more than {MAX_INCLUDE_DEPTH} deep{}",
                    if cyclic {
                        ": the files include each other in a cycle"
                    } else {
                        ""
                    }
                ),
            ));
        }
        let Some(path) = self.find_file(&name, true) else {
            return Err(
                Diag::error(e.span, format!("cannot find include file \"{name}\""))
                    .with_label("not found")
                    .with_help(format!(
                        "searched: {}",
                        self.search_dirs()
                            .iter()
                            .map(|p| p.display().to_string())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )),
            );
        };
        let file = self.parse_file(&path, e.span)?;
        self.include_depth += 1;
        let call_depth = self.calls.len();
        self.calls.push(CallSite {
            span,
            note: format!("in the file included here (\"{name}\")"),
            is_macro: false,
        });
        let scope_depth = self.push_scope();
        cur.frames.push(Frame {
            items: &file.items,
            pos: 0,
            kind: FrameKind::Call {
                scope_depth,
                call_depth,
            },
        });
        Ok(())
    }

    fn parse_file(&mut self, path: &Path, span: Span) -> Result<&'a ast::File, Diag> {
        if let Some(f) = self.parsed.get(path) {
            return Ok(f);
        }
        let text = crate::syntax::read_source(path).map_err(|err| {
            Diag::error(span, format!("cannot read \"{}\": {err}", path.display()))
        })?;
        let id = self.sources.add(path.to_path_buf(), text);
        let (file, diags) = crate::syntax::parse(self.sources, id);
        let mut first_error = None;
        for d in diags {
            if d.is_error() && first_error.is_none() {
                first_error = Some(d);
            } else {
                self.diagnostics.push(d);
            }
        }
        if let Some(d) = first_error {
            return Err(Diag::from(d));
        }
        let file: &'a ast::File = self.arena.alloc(file);
        self.parsed.insert(path.to_path_buf(), file);
        Ok(file)
    }

    /// Forgets the parsed include files (a scene may rewrite a file with `#write` and include it again).
    pub(crate) fn clear_parse_cache(&mut self) {
        self.parsed.clear();
    }

    /// The folders searched for include files, in order.
    pub fn search_dirs(&self) -> Vec<PathBuf> {
        let mut dirs = vec![PathBuf::from(".")];
        dirs.extend(self.options.library_paths.iter().cloned());
        if let Some(dir) = self
            .sources
            .get(self.main_file)
            .and_then(|f| f.path.parent())
        {
            let dir = if dir.as_os_str().is_empty() {
                PathBuf::from(".")
            } else {
                dir.to_path_buf()
            };
            dirs.push(dir);
        }
        let system = PathBuf::from("/usr/share/povray-3.7/include");
        if system.is_dir() {
            dirs.push(system);
        }
        dirs
    }

    /// Finds a file the way `#include` and `file_exists` do (with `.inc` tried for names without an
    /// extension when `try_inc`).
    pub fn find_file(&self, name: &str, try_inc: bool) -> Option<PathBuf> {
        let p = Path::new(name);
        let mut names = vec![PathBuf::from(name)];
        if try_inc && p.extension().is_none() {
            names.insert(0, PathBuf::from(format!("{name}.inc")));
        }
        if p.is_absolute() {
            return names.into_iter().find(|n| n.is_file());
        }
        for dir in self.search_dirs() {
            for n in &names {
                let candidate = dir.join(n);
                if candidate.is_file() {
                    return Some(candidate);
                }
            }
        }
        None
    }
}

/// Whether a `#for` loop runs for `value`.
fn for_continues(value: f64, end: f64, step: f64) -> bool {
    if step > 0.0 {
        value <= end + EPSILON
    } else {
        value >= end - EPSILON
    }
}

/// The flat index of an element, with POV-Ray's errors for wrong arity and out-of-range indices.
pub fn array_index(
    a: &super::value::Array<'_>,
    idx: &[(i64, Span)],
    span: Span,
) -> Result<usize, Diag> {
    if idx.len() != a.dims.len() {
        return Err(Diag::error(
            span,
            format!(
                "the array has {} dimension{}, but {} ind{} given",
                a.dims.len(),
                if a.dims.len() == 1 { "" } else { "s" },
                idx.len(),
                if idx.len() == 1 {
                    "ex was"
                } else {
                    "ices were"
                }
            ),
        ));
    }
    let mut flat = 0usize;
    for ((i, ispan), d) in idx.iter().zip(&a.dims) {
        if *i < 0 || *i as usize >= *d {
            return Err(
                Diag::error(*ispan, format!("array index {i} out of range 0..{}", d - 1))
                    .with_label("out of range"),
            );
        }
        flat = flat * d + *i as usize;
    }
    Ok(flat)
}
