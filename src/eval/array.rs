//! `array[n][m] { ... }` blocks.

use std::cell::RefCell;
use std::rc::Rc;

use super::interp::{Cursor, Diag, Interp, MAX_ARRAY_ELEMENTS};
use super::value::{Array, Value};
use crate::diagnostics::Span;
use crate::syntax::ast::{Block, Body, Item, ItemKind};

/// The most memory one array's elements may take (about 33 million elements).
pub const MAX_ARRAY_BYTES: usize = 1 << 30;

impl<'a> Interp<'a> {
    /// An array value, with its initialiser if one is written.
    pub fn array_block(&mut self, block: &'a Block, span: Span) -> Result<Value<'a>, Diag> {
        if block.dims.is_empty() {
            return Err(Diag::error(
                span,
                "an array needs its size: `array[N] { ... }`",
            ));
        }
        let mut dims = Vec::with_capacity(block.dims.len());
        let mut total: usize = 1;
        for d in &block.dims {
            let n = self.expect_float(d)?;
            if n.is_nan() || n < 1.0 || n.is_infinite() {
                return Err(Diag::error(
                    d.span,
                    format!("array size must be at least 1, not {n}"),
                ));
            }
            let n = n as usize;
            total = total.saturating_mul(n);
            if total > MAX_ARRAY_ELEMENTS {
                return Err(Diag::error(
                    span,
                    format!("array larger than {MAX_ARRAY_ELEMENTS} elements"),
                ));
            }
            dims.push(n);
        }
        // The elements are allocated at once, so the limit that matters is their memory.
        let element = std::mem::size_of::<Option<Value>>();
        if total.saturating_mul(element) > MAX_ARRAY_BYTES {
            let gib = (total as f64) * (element as f64) / f64::from(1u32 << 30);
            return Err(Diag::error(
                span,
                format!(
                    "an array of {total} elements would need {gib:.1} GiB ({element} bytes each); \
                     arrays are limited to {} GiB",
                    MAX_ARRAY_BYTES >> 30
                ),
            ));
        }
        let mut array = Array::new(dims, span);
        if let Some(Body::Items(items)) = &block.body {
            let mut flat = 0;
            self.fill(&mut array, items, 0, &mut flat, span)?;
        }
        Ok(Value::Array(Rc::new(RefCell::new(array))))
    }

    /// Fills the elements of dimension `level` from a (nested) initialiser list.
    fn fill(
        &mut self,
        array: &mut Array<'a>,
        items: &'a [Item],
        level: usize,
        flat: &mut usize,
        span: Span,
    ) -> Result<(), Diag> {
        let want = array.dims[level];
        let last = level + 1 == array.dims.len();
        let mut count = 0;
        let mut cur = Cursor::new(items);
        while let Some((item, list, at)) = self.next_item_located(&mut cur)? {
            count += 1;
            if count > want {
                return Err(Diag::error(
                    item.span,
                    format!(
                        "too many elements in the array initialiser: dimension {} has size {want}",
                        level + 1
                    ),
                ));
            }
            let group = match &item.kind {
                ItemKind::Block(b) if b.keyword == "array" && b.dims.is_empty() => Some(b),
                _ => None,
            };
            if last {
                if group.is_some() {
                    return Err(Diag::error(
                        item.span,
                        "too many nested `{ }` in the array initialiser",
                    ));
                }
                let v = match &item.kind {
                    // `color rgb <...>` is one element made of two items.
                    ItemKind::Keyword("color" | "colour") => {
                        let Some((next, _, _)) = self.next_item_located(&mut cur)? else {
                            return Err(Diag::error(
                                item.span,
                                "a colour is missing after `color`",
                            ));
                        };
                        let end = list
                            .iter()
                            .position(|i| std::ptr::eq(i, next))
                            .filter(|e| *e > at);
                        match end {
                            Some(e) => {
                                self.items_value(&list[at..=e], item.span.join(next.span))?
                            }
                            None => self.item_value(next)?,
                        }
                    }
                    _ => self.item_value(item)?,
                }
                .deep_clone();
                if let Some(existing) = array.type_mismatch(&v) {
                    return Err(Diag::error(
                        item.span,
                        format!(
                            "cannot store a {} in an array of {existing}s",
                            v.type_name()
                        ),
                    )
                    .with_label("POV-Ray arrays hold one type"));
                }
                array.elems[*flat] = Some(v);
                *flat += 1;
            } else {
                let Some(g) = group else {
                    return Err(Diag::error(
                        item.span,
                        format!("a `{{ ... }}` list for dimension {} expected", level + 2),
                    ));
                };
                let inner: &'a [Item] = match &g.body {
                    Some(Body::Items(i)) => i,
                    _ => &[],
                };
                self.fill(array, inner, level + 1, flat, item.span)?;
            }
        }
        if count < want {
            return Err(Diag::error(
                span,
                format!("too few elements in the array initialiser: {count} of {want}"),
            ));
        }
        Ok(())
    }
}
