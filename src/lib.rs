//! whitted: a compiler, interpreter and ray tracer for the POV-Ray scene description language.
//!
//! The pipeline, one module per stage:
//! `.pov` text → [`syntax`] (pest grammar → spanned AST) → [`eval`] (interpreter → [`desc`], the
//! checked scene description) → [`lower`] (flat [`render::Scene`]) → [`render`] (the tracer) → image.
//! [`diagnostics`] is shared by all stages; [`compare`] measures images against each other (FLIP) and
//! [`cli`] is the command line.

pub mod accel;
pub mod cli;
pub mod color;
pub mod compare;
pub mod corpus;
pub mod desc;
pub mod diagnostics;
pub mod eval;
pub mod hash;
pub mod lower;
pub mod pattern;
pub mod render;
pub mod stats;
pub mod stress;
pub mod syntax;
