//! `text { ttf "font.ttf" "string" thickness, offset ... }`: the font is read, each character's
//! glyph outline taken from it and placed along +x as POV-Ray 3.7 lays text out, and the object
//! becomes a union of one extruded glyph per character.
//!
//! POV-Ray's layout, which this reproduces (its quirks included, since scenes are placed by them):
//! the first glyph's left edge (the `xMin` of its glyph header) is put at x = 0 and the pen then
//! moves by its advance less its left side bearing; every later glyph is put at the pen plus its
//! side bearing plus the kerning of the pair (from the `kern` table's format-0 subtables), and the
//! pen moves by its advance plus that kerning. After each character the pen also moves by the
//! offset vector, of which only x and y ever reach a glyph. The union is then turned by 0.001° about
//! each axis (POV-Ray's guard against cracks in axis-aligned text) before the scene's modifiers.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

use glam::{DVec2, DVec3};
use ttf_parser::{Face, GlyphId, OutlineBuilder, Tag};

use super::args::Body;
use super::object::{ObjectValue, close_object, modifiers};
use crate::desc::{CsgOp, GlyphOutline, GlyphSegment, Object, Shape, Transform};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::syntax::ast::{self, ItemKind};

/// The font files behind POV-Ray's `internal N` fonts (any other number is the logo font).
const INTERNAL_FONTS: [&str; 4] = ["povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf"];

/// Fonts read so far, by path.
#[derive(Debug, Default)]
pub struct FontCache {
    fonts: HashMap<PathBuf, Arc<Font>>,
    /// `global_settings { charset utf8 }` or `sys` (POV-Ray then prefers Unicode character maps).
    pub unicode_charset: bool,
}

/// A parsed font: what layout needs, and the glyph outlines built so far.
#[derive(Debug)]
pub struct Font {
    data: Vec<u8>,
    units_per_em: f64,
    kern: Vec<KernSubtable>,
    glyphs: std::sync::Mutex<HashMap<(u16, bool), Arc<GlyphOutline>>>,
}

/// A format-0 subtable of the (Windows) `kern` table.
#[derive(Debug)]
struct KernSubtable {
    coverage: u16,
    /// (left, right, value), in file order.
    pairs: Vec<(u16, u16, i16)>,
}

const KERN_HORIZONTAL: u16 = 0x01;
const KERN_MINIMUM: u16 = 0x02;
const KERN_CROSS_STREAM: u16 = 0x04;
const KERN_OVERRIDE: u16 = 0x08;

/// Reads a `text { }` block.
pub fn text_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<ObjectValue, Diag> {
    let mut b = Body::of(blk, span);
    let (name, name_span) = font_name(ip, &mut b)?;
    let se = b.expr(ip, "the text string")?;
    let string = ip.expect_string(se)?;
    let depth = b.float(ip, "the thickness of the text")?;
    let offset = b.vec3(ip, "the offset vector of the text")?;
    let font = open_font(ip, &name, name_span)?;
    let Ok(face) = Face::parse(&font.data, 0) else {
        return Err(
            Diag::error(name_span, format!("cannot read font \"{name}\""))
                .with_label("not a TrueType font"),
        );
    };
    let unicode = ip.scene.fonts.unicode_charset;
    // Without `charset utf8` (or `sys`) POV-Ray reads a string's bytes as ASCII and puts a space
    // for each byte of a non-ASCII character.
    let chars: Vec<char> = if unicode || string.is_ascii() {
        string.chars().collect()
    } else {
        ip.warn(
            se.span,
            "non-ASCII character replaced by a space (as POV-Ray does without `charset utf8`)",
        );
        string
            .bytes()
            .map(|b| if b.is_ascii() { char::from(b) } else { ' ' })
            .collect()
    };
    let children = layout(&font, &face, &chars, depth, offset, unicode, span);
    let mut ov = ObjectValue::new(
        Shape::Csg {
            op: CsgOp::Union,
            children,
        },
        span,
    );
    ov.transform(&Transform::rotate(DVec3::splat(0.001)));
    modifiers(ip, &mut b, &mut ov, "text")?;
    close_object(&mut ov);
    Ok(ov)
}

/// `ttf "file"` or `internal N`: the font file's name and where it was written.
fn font_name<'a>(ip: &mut Interp<'a>, b: &mut Body<'a>) -> Result<(String, Span), Diag> {
    if b.eat_keyword(ip, "ttf")? {
        let e = b.expr(ip, "the font file name")?;
        let name = ip.expect_string(e)?;
        return Ok((name.to_string(), e.span));
    }
    if let Some(item) = b.peek(ip)?
        && let ItemKind::Expr(e) = &item.kind
        && matches!(&e.kind, ast::ExprKind::Ident(n) if &**n == "internal")
    {
        b.next(ip)?;
        let (n, ns) = b.float_span(ip, "the number of the internal font")?;
        let file = INTERNAL_FONTS
            .get(n as usize)
            .filter(|_| n >= 0.0)
            .unwrap_or(&INTERNAL_FONTS[0]);
        return Ok((file.to_string(), ns));
    }
    let at = match b.peek(ip)? {
        Some(item) => item.span,
        None => b.end_span(),
    };
    Err(Diag::error(at, "ttf or internal expected")
        .with_label("a text object starts with `ttf \"font.ttf\"` or `internal N`"))
}

/// Finds, reads and indexes a font file (once per path).
fn open_font(ip: &mut Interp<'_>, name: &str, span: Span) -> Result<Arc<Font>, Diag> {
    // POV-Ray tries the `.ttf` extension on a name without one.
    let with_ext = std::path::Path::new(name)
        .extension()
        .is_none()
        .then(|| ip.find_file(&format!("{name}.ttf"), false))
        .flatten();
    let Some(path) = with_ext.or_else(|| ip.find_file(name, false)) else {
        return Err(
            Diag::error(span, format!("cannot find font file \"{name}\""))
                .with_label("not found in the scene's folder or the library paths")
                .with_help(
                    "font files are searched like #include files (add folders with --include-path)",
                ),
        );
    };
    if let Some(f) = ip.scene.fonts.fonts.get(&path) {
        return Ok(f.clone());
    }
    let data = std::fs::read(&path).map_err(|e| {
        Diag::error(span, format!("cannot read font file \"{name}\"")).with_label(e.to_string())
    })?;
    let face = Face::parse(&data, 0).map_err(|e| {
        Diag::error(span, format!("cannot read font file \"{name}\""))
            .with_label(format!("not a TrueType font: {e}"))
    })?;
    if face.tables().glyf.is_none() {
        return Err(
            Diag::error(span, format!("cannot read font file \"{name}\"")).with_label(
                "the font has no TrueType outlines (glyf table); POV-Ray reads only those",
            ),
        );
    }
    let units_per_em = f64::from(face.units_per_em());
    let kern = face
        .raw_face()
        .table(Tag::from_bytes(b"kern"))
        .map(kern_subtables)
        .unwrap_or_default();
    let font = Arc::new(Font {
        data,
        units_per_em,
        kern,
        glyphs: Default::default(),
    });
    ip.scene.fonts.fonts.insert(path, font.clone());
    Ok(font)
}

/// The format-0 subtables of a version-0 `kern` table (the others POV-Ray skips).
fn kern_subtables(data: &[u8]) -> Vec<KernSubtable> {
    let u16_at = |o: usize| data.get(o..o + 2).map(|b| u16::from_be_bytes([b[0], b[1]]));
    let mut out = Vec::new();
    let Some(n) = u16_at(2) else {
        return out;
    };
    let mut at = 4;
    for _ in 0..n {
        let (Some(length), Some(coverage)) = (u16_at(at + 2), u16_at(at + 4)) else {
            break;
        };
        let mut pairs = Vec::new();
        if coverage >> 8 == 0 {
            let count = u16_at(at + 6).unwrap_or(0);
            let start = at + 14;
            for k in 0..usize::from(count) {
                let o = start + 6 * k;
                let (Some(l), Some(r), Some(v)) = (u16_at(o), u16_at(o + 2), u16_at(o + 4)) else {
                    break;
                };
                pairs.push((l, r, v as i16));
            }
        }
        out.push(KernSubtable { coverage, pairs });
        if length < 6 {
            break;
        }
        at += usize::from(length);
    }
    out
}

/// The kerning POV-Ray applies between glyphs `left` and `right`, in font units (x, y). It takes
/// the coverage flags of the first subtable for all of them, scans each subtable's pairs in order
/// until the left glyph passes, and keeps the result at or above minus one em.
fn kerning(font: &Font, left: u16, right: u16) -> (i32, i32) {
    let upem = font.units_per_em as i32;
    let (mut kx, mut ky) = (0i32, 0i32);
    let (mut min_x, mut min_y) = (-upem, -upem);
    let coverage = font.kern.first().map_or(0, |t| t.coverage);
    for t in &font.kern {
        if coverage & KERN_HORIZONTAL == 0 {
            continue;
        }
        for &(l, r, v) in &t.pairs {
            if l == left && r == right {
                let v = i32::from(v);
                if coverage & KERN_MINIMUM != 0 {
                    if coverage & KERN_CROSS_STREAM != 0 {
                        min_y = v;
                    } else {
                        min_x = v;
                    }
                } else if coverage & KERN_CROSS_STREAM != 0 {
                    if v == -0x8000 {
                        ky = 0;
                    } else if coverage & KERN_OVERRIDE != 0 {
                        ky = v;
                    } else {
                        ky += v;
                    }
                } else if coverage & KERN_OVERRIDE != 0 {
                    kx = v;
                } else {
                    kx += v;
                }
                break;
            } else if l > left {
                break;
            }
        }
    }
    (kx.max(min_x), ky.max(min_y))
}

/// One child object per character, placed as POV-Ray places them.
fn layout(
    font: &Font,
    face: &Face<'_>,
    string: &[char],
    depth: f64,
    offset: DVec3,
    unicode: bool,
    span: Span,
) -> Vec<Object> {
    let funit = 1.0 / font.units_per_em;
    let mut children = Vec::new();
    let mut total = DVec3::ZERO;
    let mut last = 0u16;
    for (i, &c) in string.iter().enumerate() {
        let gid = char_glyph(face, c, unicode);
        let outline = glyph(font, face, gid, c == ' ');
        let advance = f64::from(face.glyph_hor_advance(GlyphId(gid)).unwrap_or(0));
        let lsb = f64::from(face.glyph_hor_side_bearing(GlyphId(gid)).unwrap_or(0));
        let x_min = outline.min.x * font.units_per_em;
        let at = if i == 0 {
            let at = DVec3::new(-outline.min.x, 0.0, 0.0);
            total.x = (advance - lsb) * funit;
            at
        } else {
            let (kx, ky) = kerning(font, last, gid);
            let (kx, ky) = (f64::from(kx), f64::from(ky));
            let at = DVec3::new(
                total.x + (lsb - x_min + kx) * funit,
                total.y + ky * funit,
                0.0,
            );
            total.x += (advance + kx) * funit;
            at
        };
        total += offset;
        last = gid;
        let mut child = ObjectValue::new(Shape::Glyph { outline, depth }, span).obj;
        child.transform = Transform::translate(at);
        children.push(child);
    }
    children
}

/// The glyph of character `c` as POV-Ray 3.7 finds it: in the first character map of the first
/// platform, in its order of preference, that has one (Macintosh, Windows, Unicode for ASCII
/// strings; Unicode, Windows, Macintosh for `charset utf8` or `sys`), whatever that map answers;
/// a Windows map is also searched at U+F000 plus the code (symbol fonts). Glyph 0 when not found.
fn char_glyph(face: &Face<'_>, c: char, unicode: bool) -> u16 {
    use ttf_parser::PlatformId as P;
    use ttf_parser::cmap::Format;
    let Some(cmap) = face.tables().cmap else {
        return 0;
    };
    let order: [P; 3] = if unicode {
        [P::Unicode, P::Windows, P::Macintosh]
    } else {
        [P::Macintosh, P::Windows, P::Unicode]
    };
    let code = u32::from(c);
    for platform in order {
        for sub in cmap.subtables {
            if sub.platform_id != platform {
                continue;
            }
            return match sub.format {
                Format::ByteEncodingTable(_) | Format::TrimmedTableMapping(_) => {
                    sub.glyph_index(code).map_or(0, |g| g.0)
                }
                Format::SegmentMappingToDeltaValues(_) => sub
                    .glyph_index(code)
                    .or_else(|| {
                        (code < 0x100)
                            .then(|| sub.glyph_index(0xF000 + code))
                            .flatten()
                    })
                    .map_or(0, |g| g.0),
                _ => continue,
            };
        }
    }
    0
}

/// The outline of glyph `gid` (a space is always empty, as in POV-Ray), built once per font.
fn glyph(font: &Font, face: &Face<'_>, gid: u16, space: bool) -> Arc<GlyphOutline> {
    let mut cache = match font.glyphs.lock() {
        Ok(c) => c,
        Err(p) => p.into_inner(),
    };
    cache
        .entry((gid, space))
        .or_insert_with(|| Arc::new(build_glyph(font, face, gid, space)))
        .clone()
}

fn build_glyph(font: &Font, face: &Face<'_>, gid: u16, space: bool) -> GlyphOutline {
    let empty = GlyphOutline {
        segments: Vec::new(),
        min: DVec2::ZERO,
        max: DVec2::ZERO,
    };
    if space {
        return empty;
    }
    let Some((contours, header)) = glyph_header(face, gid) else {
        return empty;
    };
    let mut b = Collect {
        scale: 1.0 / font.units_per_em,
        segments: Vec::new(),
        start: DVec2::ZERO,
        pen: DVec2::ZERO,
        points: Vec::new(),
    };
    if contours == 0 || face.outline_glyph(GlyphId(gid), &mut b).is_none() {
        let f = 1.0 / font.units_per_em;
        return GlyphOutline {
            segments: Vec::new(),
            min: DVec2::new(f64::from(header[0]), f64::from(header[1])) * f,
            max: DVec2::new(f64::from(header[2]), f64::from(header[3])) * f,
        };
    }
    // The box is the header's, widened to every point: in font units for a simple glyph; for a
    // composite POV-Ray compares the header with the components' em coordinates and stores them
    // truncated to integers, which is what this repeats.
    let [mut x0, mut y0, mut x1, mut y1] = header.map(f64::from);
    let upem = font.units_per_em;
    for p in &b.points {
        let q = if contours > 0 { *p * upem } else { *p };
        let fix = |v: f64| if contours > 0 { v } else { v.trunc() };
        if q.x > x1 {
            x1 = fix(q.x);
        }
        if q.x < x0 {
            x0 = fix(q.x);
        }
        if q.y > y1 {
            y1 = fix(q.y);
        }
        if q.y < y0 {
            y0 = fix(q.y);
        }
    }
    GlyphOutline {
        segments: b.segments,
        min: DVec2::new(x0, y0) / upem,
        max: DVec2::new(x1, y1) / upem,
    }
}

/// A glyph's contour count and header box (`xMin, yMin, xMax, yMax`, font units) from `glyf`.
fn glyph_header(face: &Face<'_>, gid: u16) -> Option<(i16, [i16; 4])> {
    let raw = face.raw_face();
    let loca = raw.table(Tag::from_bytes(b"loca"))?;
    let glyf = raw.table(Tag::from_bytes(b"glyf"))?;
    let long = matches!(
        face.tables().head.index_to_location_format,
        ttf_parser::head::IndexToLocationFormat::Long
    );
    let g = usize::from(gid);
    let (start, end) = if long {
        let at = |i: usize| {
            loca.get(4 * i..4 * i + 4)
                .map(|b| u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as usize)
        };
        (at(g)?, at(g + 1)?)
    } else {
        let at = |i: usize| {
            loca.get(2 * i..2 * i + 2)
                .map(|b| 2 * usize::from(u16::from_be_bytes([b[0], b[1]])))
        };
        (at(g)?, at(g + 1)?)
    };
    if end <= start {
        return None;
    }
    let d = glyf.get(start..start + 10)?;
    let i = |k: usize| i16::from_be_bytes([d[k], d[k + 1]]);
    Some((i(0), [i(2), i(4), i(6), i(8)]))
}

/// Collects a glyph's contours as segments in em units (the points as given, for the box).
struct Collect {
    scale: f64,
    segments: Vec<GlyphSegment>,
    start: DVec2,
    pen: DVec2,
    points: Vec<DVec2>,
}

impl Collect {
    fn point(&mut self, x: f32, y: f32) -> DVec2 {
        let p = DVec2::new(f64::from(x), f64::from(y)) * self.scale;
        self.points.push(p);
        p
    }
}

impl OutlineBuilder for Collect {
    fn move_to(&mut self, x: f32, y: f32) {
        let p = self.point(x, y);
        self.start = p;
        self.pen = p;
    }

    fn line_to(&mut self, x: f32, y: f32) {
        let p = self.point(x, y);
        self.segments.push(GlyphSegment::Line(self.pen, p));
        self.pen = p;
    }

    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let c = self.point(x1, y1);
        let p = self.point(x, y);
        self.segments.push(GlyphSegment::Quad(self.pen, c, p));
        self.pen = p;
    }

    fn curve_to(&mut self, _: f32, _: f32, _: f32, _: f32, x: f32, y: f32) {
        // TrueType outlines have no cubic segments (only CFF fonts do, and those are refused).
        let p = self.point(x, y);
        self.segments.push(GlyphSegment::Line(self.pen, p));
        self.pen = p;
    }

    fn close(&mut self) {
        // ttf-parser closes each contour with a segment of its own; POV-Ray also tests the
        // closing edge, which is that segment.
        self.pen = self.start;
    }
}
