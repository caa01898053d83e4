//! Scene blocks (objects, textures, pigments, finishes, camera, lights, global settings, background,
//! sky_sphere, fog) turned into [`crate::desc`] types. Owned by the "scene" part of the interpreter;
//! this is the stub the interpreter core compiles against.

use crate::desc::{self, SceneDesc};
use crate::syntax::ast;

use super::interp::{Diag, Interp};
use super::value::Value;

/// What the top-level statements have built so far.
#[derive(Debug, Default)]
pub struct SceneState<'a> {
    pub desc: SceneDesc,
    _marker: std::marker::PhantomData<&'a ()>,
}

/// A declared camera (placeholder until the scene part defines the modifier-order state it needs).
#[derive(Debug, Clone, Default)]
pub struct CameraValue {
    pub camera: desc::Camera,
}

/// A top-level item that is not a directive (`sphere {...}`, `camera {...}`, `light_source {...}`, ...).
pub fn statement<'a>(interp: &mut Interp<'a>, item: &'a ast::Item) -> Result<(), Diag> {
    Err(interp.unsupported(item.span, "scene statements"))
}

/// The value of a scene block in expression position (`#declare T = texture {...}`).
pub fn block_value<'a>(
    interp: &mut Interp<'a>,
    block: &'a ast::Block,
    span: ast::Span,
) -> Result<Value<'a>, Diag> {
    Err(interp.unsupported(span, block.keyword))
}

/// The value of a declaration right-hand side made of several items (`#declare C = color red 1 green 0.5;`).
pub fn items_value<'a>(
    interp: &mut Interp<'a>,
    items: &'a [ast::Item],
    span: ast::Span,
) -> Result<Value<'a>, Diag> {
    let _ = items;
    Err(interp.unsupported(span, "this declaration"))
}

/// Completes the scene after the last statement.
pub fn finish<'a>(interp: &mut Interp<'a>) -> Result<SceneDesc, Diag> {
    Ok(std::mem::take(&mut interp.scene.desc))
}

/// `#default { texture {...} | pigment {...} | finish {...} | normal {...} }`.
pub fn default_directive<'a>(
    interp: &mut Interp<'a>,
    items: &'a [ast::Item],
    span: ast::Span,
) -> Result<(), Diag> {
    let _ = items;
    Err(interp.unsupported(span, "#default"))
}
