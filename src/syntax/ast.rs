//! The abstract syntax tree of a POV-Ray scene file.
//!
//! POV-Ray expands directives and macros on its token stream, so the syntax is kept generic above the
//! level of expressions: a block body is a flat list of [`Item`]s (expressions, bare keywords, nested
//! blocks, map entries and directives), and the interpreter gives the items meaning by the block they
//! are in (`sphere { <0,0,0>, 1 translate x }` is the items `Expr Expr Keyword(translate) Expr`). That is
//! what lets directives and macro calls stand anywhere POV-Ray allows them. Expressions are fully
//! structured, with POV-Ray's precedence.
//!
//! Every node carries a [`Span`]; nothing here refers to pest.

use std::sync::Arc;

pub use crate::diagnostics::{FileId, Span};

pub use super::name::Name;

/// A parsed file: the items at its top level.
#[derive(Debug, Clone, PartialEq)]
pub struct File {
    pub id: FileId,
    pub items: Vec<Item>,
}

/// One element of a block body (or of a file, a directive branch, a macro body).
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    pub kind: ItemKind,
    pub span: Span,
}

/// What an [`Item`] is.
#[derive(Debug, Clone, PartialEq)]
pub enum ItemKind {
    /// An expression: `1`, `<0,1,0>`, `Red`, `rgb <1,0,0>`, `M(1)`, `2*x + y`.
    Expr(Expr),
    /// A reserved word that is not an expression and is not followed by a body:
    /// `translate`, `open`, `no_shadow`, `phong`, `color`, `red`, `interpolate`...
    /// The string is one of the keywords in [`crate::syntax::keywords::KEYWORDS`].
    Keyword(&'static str),
    /// A keyword followed by a body in braces: `sphere { ... }`, `pigment { ... }`, `function(x) { ... }`.
    Block(Block),
    /// POV-Ray's idiom `#if (C) merge { #else union { #end ... }`: the condition picks the block
    /// keyword, the body is shared.
    CondBlock {
        cond: Expr,
        then_keyword: &'static str,
        else_keyword: &'static str,
        block: Block,
    },
    /// A bracketed map entry: `[0.5 color Red]`, `[0.2, 0.4 color A color B]`, `[1 T_Wood]`.
    Entry(Vec<Item>),
    /// A directive: `#declare`, `#if`, `#macro`, `#include`, ...
    Directive(Directive),
}

/// `keyword [args] [(params)] { body }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// The keyword, one of [`crate::syntax::keywords::KEYWORDS`].
    pub keyword: &'static str,
    pub keyword_span: Span,
    /// Bracketed arguments before the body: the dimensions of `array[2][3] { ... }`.
    pub dims: Vec<Expr>,
    /// Parameter names of `function(x, y) { ... }` (empty for other blocks and for `function { }`).
    pub params: Vec<(Name, Span)>,
    /// `None` for `array[3]` written without an initialiser.
    pub body: Option<Body>,
}

/// The contents of a block's braces.
#[derive(Debug, Clone, PartialEq)]
pub enum Body {
    /// Generic items.
    Items(Vec<Item>),
    /// A list of numbers and vectors only (mesh2 `vertex_vectors`, `face_indices`, ...), kept as raw
    /// text (the span of what lies between the braces) so that huge meshes never become millions of nodes.
    /// The interpreter scans it with [`crate::syntax::numbers::scan_number_list`].
    Numbers(Span),
}

/// An expression node.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

/// What an [`Expr`] is.
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// A number literal.
    Number(f64),
    /// A string literal, escapes resolved.
    String(Arc<str>),
    /// An identifier: a user variable, a macro name, or a built-in constant such as `x`, `pi`, `clock`.
    Ident(Name),
    /// `< e1, e2, ... >` with 2 to 5 components (the parser accepts any count; the interpreter checks).
    Vector(Vec<Expr>),
    /// Prefix operator.
    Unary(UnOp, Box<Expr>),
    /// Infix operator.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `c ? a : b`.
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `rgb e`, `rgbf e`, `rgbt e`, `rgbft e`, `srgb e`, ... (binds like a unary operator).
    Color(ColorKind, Box<Expr>),
    /// `name(arg, arg, ...)`: a built-in function, a macro, a user function or a spline.
    /// Each argument is a list of items, since macro arguments may be whole blocks (`M(texture{T}, 2)`).
    Call {
        callee: Name,
        callee_span: Span,
        args: Vec<Arg>,
    },
    /// `base[index]`.
    Index(Box<Expr>, Box<Expr>),
    /// `base.member` (`.x`, `.red`, `.u`, `.gray`, ... as written, without the dot).
    Member(Box<Expr>, Name),
    /// A block in expression position: `function { ... }` inside an expression, `object{...}` as a call
    /// argument handled via [`Arg`]. Rare; kept so every syntactic form has a home.
    Block(Box<Block>),
    /// A conditional directive where an operand stands (`<1, #if (A) 2 #else 3 #end>`); the item is an
    /// [`ItemKind::Directive`], and the items its branch leaves are the operand's value.
    Directive(Box<Item>),
}

/// One argument of a call.
#[derive(Debug, Clone, PartialEq)]
pub struct Arg {
    pub items: Vec<Item>,
    pub span: Span,
}

/// Prefix operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnOp {
    Neg,
    Plus,
    Not,
}

/// Infix operators, in POV-Ray's precedence classes (see [`BinOp::precedence`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    And,
    Or,
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
    Add,
    Sub,
    Mul,
    Div,
}

impl BinOp {
    /// Higher binds tighter: `& |` 1, comparisons 2, `+ -` 3, `* /` 4.
    pub fn precedence(self) -> u8 {
        match self {
            BinOp::And | BinOp::Or => 1,
            BinOp::Lt | BinOp::Le | BinOp::Eq | BinOp::Ne | BinOp::Ge | BinOp::Gt => 2,
            BinOp::Add | BinOp::Sub => 3,
            BinOp::Mul | BinOp::Div => 4,
        }
    }
}

/// The colour literal keywords.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorKind {
    Rgb,
    Rgbf,
    Rgbt,
    Rgbft,
    Srgb,
    Srgbf,
    Srgbt,
    Srgbft,
}

/// The target of `#declare`/`#local`: a name with optional array indices (`A[1][2]`).
#[derive(Debug, Clone, PartialEq)]
pub struct LValue {
    pub name: Name,
    pub indices: Vec<Expr>,
    pub span: Span,
}

/// One parameter of a `#macro`.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    pub name: Name,
    /// Written `optional Name` (POV-Ray 3.7 allows the caller to leave it out).
    pub optional: bool,
    pub span: Span,
}

/// A `#macro` definition. Shared (`Arc`) so that calls never copy the body.
#[derive(Debug, Clone, PartialEq)]
pub struct MacroDef {
    pub name: Name,
    pub name_span: Span,
    pub params: Vec<Param>,
    pub body: Vec<Item>,
    /// The span of the whole definition, `#macro` to `#end`.
    pub span: Span,
}

/// A clause of `#switch`.
#[derive(Debug, Clone, PartialEq)]
pub enum SwitchLabel {
    /// `#case (v)`.
    Case(Expr),
    /// `#range (lo, hi)`, inclusive.
    Range(Expr, Expr),
    /// `#else`.
    Else,
}

/// A clause of `#switch`: its label and the items up to the next label.
#[derive(Debug, Clone, PartialEq)]
pub struct SwitchClause {
    pub label: SwitchLabel,
    pub label_span: Span,
    pub body: Vec<Item>,
}

/// Directives. Branch bodies are item lists, so directives nest anywhere items do.
#[derive(Debug, Clone, PartialEq)]
pub enum Directive {
    /// `#declare T = ...;` or `#local T = ...;`. The value is the items of the right-hand side
    /// (usually one: an expression or a block; `color red 1 green 1` gives several).
    Declare {
        local: bool,
        target: LValue,
        value: Vec<Item>,
    },
    /// `#undef Name`.
    Undef(Name, Span),
    /// `#if (c) ... #elseif (c) ... #else ... #end`.
    If {
        branches: Vec<(Expr, Vec<Item>)>,
        otherwise: Option<Vec<Item>>,
    },
    /// `#ifdef (Id)` / `#ifndef (Id)` (`negate` for ifndef); the target may be an array element.
    IfDef {
        negate: bool,
        target: LValue,
        then: Vec<Item>,
        otherwise: Option<Vec<Item>>,
    },
    /// `#while (c) ... #end`.
    While { cond: Expr, body: Vec<Item> },
    /// `#for (Var, start, end [, step]) ... #end`.
    For {
        var: Name,
        var_span: Span,
        start: Expr,
        end: Expr,
        step: Option<Expr>,
        body: Vec<Item>,
    },
    /// `#switch (v) clauses #end`.
    Switch {
        value: Expr,
        clauses: Vec<SwitchClause>,
    },
    /// `#break`.
    Break,
    /// `#macro Name(params) body #end`.
    Macro(Arc<MacroDef>),
    /// `#include "file"`.
    Include(Expr),
    /// `#version v;`.
    Version(Expr),
    /// `#default { texture{...} | pigment{...} | finish{...} | normal{...} }`.
    Default(Vec<Item>),
    /// `#debug`, `#warning`, `#error` with their message expression.
    Message { kind: MessageKind, text: Expr },
    /// File I/O and other rarely used directives (`#fopen`, `#read`, `#write`, `#fclose`), kept with
    /// their raw arguments so the interpreter can implement or reject them with a proper diagnostic.
    Other { name: &'static str, args: Vec<Item> },
}

/// Which message directive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MessageKind {
    Debug,
    Warning,
    Error,
}
