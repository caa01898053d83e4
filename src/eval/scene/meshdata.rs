//! mesh2 sections and polygons from plain number lists: counts, index checks and POV-Ray's implicit
//! index rules (reference §5.1), independent of how the numbers were read.

use glam::{DVec2, DVec3};

use crate::desc::{IndexTriples, Mesh, MeshIndices};
use crate::diagnostics::{Diagnostic, Span};

/// One element of a mesh2 section: a number or a vector (2 to 5 components), with its source.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NumItem {
    Scalar(f64, Span),
    Vector([f64; 5], u8, Span),
}

impl NumItem {
    /// The span of the element.
    pub fn span(&self) -> Span {
        match self {
            NumItem::Scalar(_, s) | NumItem::Vector(_, _, s) => *s,
        }
    }

    /// As a 3-vector, with POV-Ray's promotion of a float to all components.
    pub fn vec3(&self) -> DVec3 {
        match *self {
            NumItem::Scalar(v, _) => DVec3::splat(v),
            NumItem::Vector(c, _, _) => DVec3::new(c[0], c[1], c[2]),
        }
    }

    /// As a 2-vector (uv coordinates).
    pub fn vec2(&self) -> DVec2 {
        match *self {
            NumItem::Scalar(v, _) => DVec2::splat(v),
            NumItem::Vector(c, _, _) => DVec2::new(c[0], c[1]),
        }
    }
}

/// Where a section's elements come from.
#[derive(Debug, Clone, Copy)]
pub enum NumSource<'s> {
    /// Elements already evaluated (a list with expressions or directives in it).
    Items(&'s [NumItem]),
    /// The raw text of a plain number list, scanned as it is read (`span`: where the text lies), so
    /// that a huge mesh2 goes straight into the mesh's arrays.
    Text { text: &'s str, span: Span },
}

/// A section that starts with its element count: `{ n, e1, e2, ... }`.
pub struct Section<'s> {
    pub source: NumSource<'s>,
    /// The whole section (for count errors).
    pub span: Span,
    pub name: &'static str,
}

fn err(span: Span, msg: impl Into<String>, label: &str) -> Diagnostic {
    Diagnostic::error(span, msg).with_label(label)
}

/// Reads the elements of a section in order, with one element of look-ahead.
struct Reader<'s> {
    kind: ReaderKind<'s>,
    peeked: Option<NumItem>,
}

enum ReaderKind<'s> {
    Items(std::slice::Iter<'s, NumItem>),
    Text {
        scanner: crate::syntax::numbers::NumberScanner<'s>,
        span: Span,
    },
}

impl<'s> Reader<'s> {
    fn new(source: NumSource<'s>) -> Reader<'s> {
        let kind = match source {
            NumSource::Items(items) => ReaderKind::Items(items.iter()),
            NumSource::Text { text, span } => ReaderKind::Text {
                scanner: crate::syntax::numbers::NumberScanner::new(text),
                span,
            },
        };
        Reader { kind, peeked: None }
    }

    fn next(&mut self) -> Result<Option<NumItem>, Diagnostic> {
        if let Some(p) = self.peeked.take() {
            return Ok(Some(p));
        }
        match &mut self.kind {
            ReaderKind::Items(it) => Ok(it.next().copied()),
            ReaderKind::Text { scanner, span } => {
                use crate::syntax::numbers::NumberListEntry;
                let at = |off: usize| {
                    let a = span.start as usize + off;
                    Span::new(span.file, a, a + 1)
                };
                match scanner.next() {
                    None => Ok(None),
                    Some(Err((off, msg))) => Err(err(at(off), msg, "in this number list")),
                    Some(Ok((NumberListEntry::Float(v), off))) => {
                        Ok(Some(NumItem::Scalar(v, at(off))))
                    }
                    Some(Ok((NumberListEntry::Vector { comps, len }, off))) => {
                        Ok(Some(NumItem::Vector(comps, len, at(off))))
                    }
                }
            }
        }
    }

    fn peek(&mut self) -> Result<Option<NumItem>, Diagnostic> {
        if self.peeked.is_none() {
            self.peeked = self.next()?;
        }
        Ok(self.peeked)
    }

    /// A bound on the elements left, for reserving memory without trusting a count in the file.
    fn max_remaining(&self) -> usize {
        match &self.kind {
            ReaderKind::Items(it) => it.len(),
            ReaderKind::Text { scanner, .. } => scanner.max_remaining(),
        }
    }
}

impl Section<'_> {
    /// The declared count and a reader over the elements after it.
    fn counted(&self) -> Result<(usize, Reader<'_>), Diagnostic> {
        let mut r = Reader::new(self.source);
        match r.next()? {
            Some(NumItem::Scalar(n, s)) => {
                if n < 0.0 || !n.is_finite() {
                    return Err(err(
                        s,
                        format!("invalid element count in {}", self.name),
                        "this count",
                    ));
                }
                Ok((n as usize, r))
            }
            Some(other) => Err(err(
                other.span(),
                format!("{} must start with the number of elements", self.name),
                "expected a count",
            )),
            None => Err(err(
                self.span,
                format!("empty {}", self.name),
                "expected a count",
            )),
        }
    }

    /// Exactly the declared number of elements, each converted by `each`, in order.
    fn vectors<T>(
        &self,
        mut each: impl FnMut(NumItem) -> Result<T, Diagnostic>,
    ) -> Result<Vec<T>, Diagnostic> {
        let (n, mut r) = self.counted()?;
        let mut out = Vec::with_capacity(n.min(r.max_remaining()));
        for k in 0..n {
            match r.next()? {
                Some(item) => out.push(each(item)?),
                None => {
                    return Err(err(
                        self.span,
                        format!("{} declares {} elements but has {}", self.name, n, k),
                        "not enough elements",
                    ));
                }
            }
        }
        if let Some(extra) = r.next()? {
            return Err(err(
                extra.span(),
                format!("{} declares {} elements but has more", self.name, n),
                "unexpected element",
            ));
        }
        Ok(out)
    }
}

/// Everything written in a mesh2 besides the texture list.
#[derive(Default)]
pub struct Mesh2Sections<'s> {
    pub vertex_vectors: Option<Section<'s>>,
    pub normal_vectors: Option<Section<'s>>,
    pub uv_vectors: Option<Section<'s>>,
    pub face_indices: Option<Section<'s>>,
    pub normal_indices: Option<Section<'s>>,
    pub uv_indices: Option<Section<'s>>,
}

fn index3(item: &NumItem, limit: usize, what: &str) -> Result<[u32; 3], Diagnostic> {
    let v = match item {
        NumItem::Vector(c, n, _) if *n >= 3 => [c[0], c[1], c[2]],
        other => {
            return Err(err(
                other.span(),
                format!("expected a vector of three {what} indices"),
                "expected <a, b, c>",
            ));
        }
    };
    let mut out = [0u32; 3];
    for (o, x) in out.iter_mut().zip(v) {
        let i = x as i64;
        if i < 0 || i as usize >= limit {
            return Err(err(
                item.span(),
                format!("mesh2 {what} index out of range"),
                &format!("must be 0 to {}", limit as i64 - 1),
            ));
        }
        *o = i as u32;
    }
    Ok(out)
}

/// An index section (`normal_indices`, `uv_indices`) read into triples.
fn index_list(sec: &Section<'_>, limit: usize, what: &str) -> Result<Vec<[u32; 3]>, Diagnostic> {
    sec.vectors(|it| index3(&it, limit, what))
}

/// Builds the mesh data of a mesh2 (`textures` is the parsed `texture_list`). The triangles go
/// into [`Mesh::indexed`], read from the sections in one pass without intermediate lists.
pub fn build_mesh2(
    s: &Mesh2Sections<'_>,
    textures: Vec<crate::desc::Texture>,
    span: Span,
    diags: &mut Vec<Diagnostic>,
) -> Result<Mesh, Diagnostic> {
    let Some(vsec) = &s.vertex_vectors else {
        return Err(err(span, "vertex_vectors not found in mesh2", "this mesh2"));
    };
    let vertices = vsec.vectors(|it| Ok(it.vec3()))?;
    let nv = vertices.len();
    if nv == 0 {
        return Err(err(vsec.span, "no vertices in triangle mesh", "empty"));
    }

    let mut normals = Vec::new();
    if let Some(nsec) = &s.normal_vectors {
        let mut warned = false;
        normals = nsec.vectors(|it| {
            let mut n = it.vec3();
            if n.x.abs() < 1e-10 && n.y.abs() < 1e-10 && n.z.abs() < 1e-10 {
                n = DVec3::X;
                if !warned {
                    diags.push(
                        Diagnostic::warning(
                            it.span(),
                            "normal vector in mesh2 cannot be zero; changed to <1,0,0>",
                        )
                        .with_label("zero normal"),
                    );
                    warned = true;
                }
            }
            Ok(n.normalize())
        })?;
    }
    let mut uvs = Vec::new();
    if let Some(usec) = &s.uv_vectors {
        uvs = usec.vectors(|it| Ok(it.vec2()))?;
    }

    let Some(fsec) = &s.face_indices else {
        return Err(err(span, "face_indices not found in mesh2", "this mesh2"));
    };
    let (nf, mut r) = fsec.counted()?;
    if nf == 0 {
        return Err(err(fsec.span, "no triangles in triangle mesh", "empty"));
    }
    let mut indexed = MeshIndices::default();
    indexed.vertices.reserve_exact(nf.min(r.max_remaining()));
    let ntex = textures.len();
    for f in 0..nf {
        let Some(item) = r.next()? else {
            return Err(err(
                fsec.span,
                format!("face_indices declares {nf} faces but has {f}"),
                "not enough faces",
            ));
        };
        indexed.vertices.push(index3(&item, nv, "face")?);
        let mut tex = [0u32; 3];
        let mut k = 0;
        while k < 3 {
            let Some(NumItem::Scalar(t, ts)) = r.peek()? else {
                break;
            };
            r.next()?;
            let t = t as i64;
            if t < 0 || t as usize >= ntex {
                return Err(err(
                    ts,
                    "texture index out of range in mesh2",
                    &format!("the texture_list has {ntex} textures"),
                ));
            }
            tex[k] = t as u32;
            k += 1;
        }
        let face_textures = match k {
            0 => None,
            1 => Some([tex[0]; 3]),
            2 => Some([tex[0], tex[1], tex[0]]),
            _ => Some(tex),
        };
        if face_textures.is_some() || !indexed.textures.is_empty() {
            // Only meshes with texture indices pay for the list.
            indexed.textures.resize(f, None);
            indexed.textures.push(face_textures);
        }
    }
    if !indexed.textures.is_empty() {
        indexed.textures.resize(nf, None);
    }
    if let Some(extra) = r.next()? {
        return Err(err(
            extra.span(),
            format!("face_indices declares {nf} faces but has more"),
            "unexpected element",
        ));
    }

    indexed.uvs = match &s.uv_indices {
        Some(sec) => {
            let list = index_list(sec, uvs.len(), "uv")?;
            if list.len() != nf {
                return Err(err(
                    sec.span,
                    "number of uv indices must equal number of faces",
                    "wrong count",
                ));
            }
            IndexTriples::List(list)
        }
        None if !uvs.is_empty() && uvs.len() == nv => IndexTriples::SameAsVertices,
        None if uvs.len() <= 1 => IndexTriples::None,
        None => {
            return Err(err(
                span,
                "missing uv_indices section in mesh2",
                "uv_vectors count differs from vertex count",
            ));
        }
    };

    indexed.normals = match &s.normal_indices {
        Some(sec) => {
            let list = index_list(sec, normals.len(), "normal")?;
            if list.len() > nf {
                return Err(err(
                    sec.span,
                    "number of normal indices cannot be more than the number of faces",
                    "too many",
                ));
            }
            IndexTriples::List(list)
        }
        None if !normals.is_empty() && normals.len() == nv => IndexTriples::SameAsVertices,
        None if normals.is_empty() => IndexTriples::None,
        None => {
            return Err(err(
                span,
                "missing normal_indices section in mesh2",
                "normal_vectors count differs from vertex count",
            ));
        }
    };

    Ok(Mesh {
        vertices,
        normals,
        uvs,
        faces: Vec::new(),
        textures,
        inside_vector: None,
        indexed,
    })
}

/// Splits a polygon's point list into closed sub-polygons (each ends with a repeat of its first point),
/// closing an unfinished last one with a warning like POV-Ray.
pub fn close_polygon(
    points: &[DVec3],
    span: Span,
    diags: &mut Vec<Diagnostic>,
) -> Result<Vec<DVec3>, Diagnostic> {
    if points.len() < 3 {
        return Err(err(
            span,
            "polygon must have at least 3 points",
            "this polygon",
        ));
    }
    let mut out = Vec::with_capacity(points.len() + 1);
    let mut first = 0;
    for (i, p) in points.iter().enumerate() {
        out.push(*p);
        if i > first && *p == points[first] {
            first = i + 1;
        }
    }
    if first < points.len() {
        out.push(points[first]);
        diags.push(
            Diagnostic::warning(span, "polygon not closed; closing it")
                .with_label("the last vertex does not repeat the first"),
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(a: f64, b: f64, c: f64) -> NumItem {
        NumItem::Vector([a, b, c, 0.0, 0.0], 3, Span::detached())
    }
    fn n(a: f64) -> NumItem {
        NumItem::Scalar(a, Span::detached())
    }
    fn sec<'a>(items: &'a [NumItem], name: &'static str) -> Option<Section<'a>> {
        Some(Section {
            source: NumSource::Items(items),
            span: Span::detached(),
            name,
        })
    }

    #[test]
    fn mesh2_with_textures_and_implicit_normals() {
        let verts = [
            n(4.0),
            v(0., 0., 0.),
            v(1., 0., 0.),
            v(0., 1., 0.),
            v(1., 1., 0.),
        ];
        let norms = [
            n(4.0),
            v(0., 0., 2.),
            v(0., 0., 1.),
            v(0., 0., 1.),
            v(0., 0., 1.),
        ];
        let faces = [
            n(2.0),
            v(0., 1., 2.),
            n(0.0),
            v(1., 3., 2.),
            n(0.0),
            n(1.0),
            n(1.0),
        ];
        let s = Mesh2Sections {
            vertex_vectors: sec(&verts, "vertex_vectors"),
            normal_vectors: sec(&norms, "normal_vectors"),
            face_indices: sec(&faces, "face_indices"),
            ..Default::default()
        };
        let tex = crate::desc::Texture {
            layers: vec![],
            span: Span::detached(),
        };
        let mut d = Vec::new();
        let m = build_mesh2(&s, vec![tex.clone(), tex], Span::detached(), &mut d).unwrap();
        assert_eq!(m.triangle_count(), 2);
        assert_eq!(m.face(0).unwrap().textures, Some([0, 0, 0]));
        assert_eq!(m.face(1).unwrap().textures, Some([0, 1, 1]));
        assert_eq!(m.face(1).unwrap().normals, Some([1, 3, 2]));
        assert_eq!(m.indexed.normals, IndexTriples::SameAsVertices);
        assert_eq!(m.normals[0], DVec3::Z);
    }

    fn text(text: &str) -> Option<Section<'_>> {
        Some(Section {
            source: NumSource::Text {
                text,
                span: Span::detached(),
            },
            span: Span::detached(),
            name: "list",
        })
    }

    #[test]
    fn mesh2_from_raw_text_streams_into_compact_arrays() {
        let s = Mesh2Sections {
            vertex_vectors: text("4, <0,0,0>, <1,0,0> // c\n <0,1,0> /* x */ <1,1,-2.5e1>"),
            face_indices: text("2, <0,1,2>, <1,3,2>"),
            uv_vectors: text("4, <0,0>, <1,0>, <0,1>, <1,1>"),
            ..Default::default()
        };
        let m = build_mesh2(&s, vec![], Span::detached(), &mut Vec::new()).unwrap();
        assert_eq!(m.vertices[3], DVec3::new(1.0, 1.0, -25.0));
        assert_eq!(m.indexed.vertices, vec![[0, 1, 2], [1, 3, 2]]);
        assert!(
            m.indexed.textures.is_empty(),
            "no texture list without texture indices"
        );
        assert_eq!(m.face(1).unwrap().uvs, Some([1, 3, 2]));
        assert_eq!(m.face(2), None);
    }

    #[test]
    fn mesh2_counts_and_scan_errors_from_raw_text() {
        let build = |v: &str, f: &str| {
            let s = Mesh2Sections {
                vertex_vectors: text(v),
                face_indices: text(f),
                ..Default::default()
            };
            build_mesh2(&s, vec![], Span::detached(), &mut Vec::new()).map_err(|d| d.message)
        };
        let verts = "3, <0,0,0>, <1,0,0>, <0,1,0>";
        assert!(build(verts, "1, <0,1,2>").is_ok());
        let e = build("4, <0,0,0>, <1,0,0>, <0,1,0>", "1, <0,1,2>").unwrap_err();
        assert!(e.contains("declares 4 elements but has 3"), "{e}");
        let e = build(verts, "1, <0,1,2>, <0,1,2>").unwrap_err();
        assert!(e.contains("has more"), "{e}");
        let e = build(verts, "2, <0,1,2>").unwrap_err();
        assert!(e.contains("declares 2 faces but has 1"), "{e}");
        let e = build(verts, "1, <0,1,x>").unwrap_err();
        assert!(e.contains("expected a number"), "{e}");
        // A count written in the file is not trusted for reserving memory.
        let e = build("4000000000000, <0,0,0>", "1, <0,1,2>").unwrap_err();
        assert!(e.contains("but has 1"), "{e}");
    }

    #[test]
    fn mesh2_index_out_of_range() {
        let verts = [n(3.0), v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)];
        let faces = [n(1.0), v(0., 1., 3.)];
        let s = Mesh2Sections {
            vertex_vectors: sec(&verts, "vertex_vectors"),
            face_indices: sec(&faces, "face_indices"),
            ..Default::default()
        };
        assert!(build_mesh2(&s, vec![], Span::detached(), &mut Vec::new()).is_err());
    }

    #[test]
    fn polygon_sub_polygons_and_auto_close() {
        let p = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let pts = [
            p(0., 0.),
            p(4., 0.),
            p(4., 4.),
            p(0., 0.),
            p(1., 1.),
            p(2., 1.),
            p(2., 2.),
        ];
        let mut d = Vec::new();
        let out = close_polygon(&pts, Span::detached(), &mut d).unwrap();
        assert_eq!(out.len(), 8);
        assert_eq!(out[7], p(1., 1.));
        assert_eq!(d.len(), 1);
    }
}
