//! `global_settings {}` (reference §3.1, §2.2).

use super::args::{Body, check_ident, rgb_from, unexpected};
use super::pigment::skip_block;
use crate::desc::Unsupported;
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::syntax::ast::{self, ItemKind};

const GLOBAL_KEYWORDS: &[&str] = &[
    "assumed_gamma",
    "ambient_light",
    "max_trace_level",
    "adc_bailout",
    "noise_generator",
    "irid_wavelength",
    "number_of_waves",
    "radiosity",
    "photons",
    "subsurface",
    "charset",
    "hf_gray_16",
    "max_intersections",
    "mm_per_unit",
];

/// Applies a `global_settings { ... }` block to the scene.
pub fn global_settings<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<(), Diag> {
    let mut b = Body::of(blk, span);
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Keyword(k) => {
                match *k {
                    "assumed_gamma" => {
                        let (g, gs) = b.float_span(ip, "a gamma value")?;
                        if ip.scene.desc.global.assumed_gamma.is_some() {
                            ip.warn(
                                gs,
                                "assumed_gamma was already given; only the first one counts",
                            );
                        } else {
                            if g <= 0.0 {
                                return Err(Diag::error(gs, "assumed_gamma must be positive")
                                    .with_label("invalid gamma"));
                            }
                            ip.scene.desc.global.assumed_gamma = Some(g);
                            ip.assumed_gamma = Some(g);
                        }
                    }
                    "ambient_light" => {
                        let Some(first) = b.next(ip)? else {
                            return Err(Diag::error(b.end_span(), "a colour expected")
                                .with_label("missing"));
                        };
                        ip.scene.desc.global.ambient_light = rgb_from(&mut b, ip, first)?;
                    }
                    "max_trace_level" => {
                        let (v, vs) = b.float_span(ip, "a trace level")?;
                        let clamped = v.clamp(1.0, 256.0);
                        if clamped != v {
                            ip.warn(vs, format!("max_trace_level clamped to {clamped}"));
                        }
                        ip.scene.desc.global.max_trace_level = clamped as u32;
                    }
                    "adc_bailout" => {
                        ip.scene.desc.global.adc_bailout = b.float(ip, "a bailout value")?
                    }
                    "noise_generator" => {
                        let (v, vs) = b.float_span(ip, "a noise generator (1, 2 or 3)")?;
                        if !(1.0..=3.0).contains(&v) {
                            return Err(Diag::error(vs, "noise_generator must be 1, 2 or 3")
                                .with_label("out of range"));
                        }
                        ip.scene.desc.global.noise_generator = v as u32;
                    }
                    "irid_wavelength" => {
                        let Some(first) = b.next(ip)? else {
                            return Err(Diag::error(b.end_span(), "a colour expected")
                                .with_label("missing"));
                        };
                        ip.scene.desc.global.irid_wavelength = rgb_from(&mut b, ip, first)?;
                    }
                    "number_of_waves" => {
                        ip.scene.desc.global.number_of_waves =
                            b.float(ip, "a number of waves")?.max(1.0) as u32
                    }
                    "charset" => {
                        let set = b.next(ip)?;
                        ip.scene.fonts.unicode_charset = matches!(
                            set.map(|i| &i.kind),
                            Some(ItemKind::Keyword("utf8" | "sys"))
                        );
                    }
                    "hf_gray_16" => {
                        b.opt_bool(ip)?;
                    }
                    "max_intersections" | "mm_per_unit" => {
                        b.float(ip, "a number")?;
                    }
                    _ => return Err(unexpected(ip, item, "global_settings", GLOBAL_KEYWORDS)),
                }
            }
            ItemKind::Block(inner)
                if matches!(inner.keyword, "radiosity" | "photons" | "subsurface") =>
            {
                skip_block(ip, inner)?;
                ip.scene.desc.unsupported.push(Unsupported {
                    what: inner.keyword.to_string(),
                    span: item.span,
                });
            }
            _ => {
                check_ident(ip, item, "global_settings", GLOBAL_KEYWORDS)?;
                return Err(unexpected(ip, item, "global_settings", GLOBAL_KEYWORDS));
            }
        }
    }
    Ok(())
}
