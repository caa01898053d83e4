//! mesh2 sections and polygons from plain number lists: counts, index checks and POV-Ray's implicit
//! index rules (reference §5.1), independent of how the numbers were read.

use glam::{DVec2, DVec3};

use crate::desc::{Mesh, MeshFace};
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

/// A section that starts with its element count: `{ n, e1, e2, ... }`.
pub struct Section<'s> {
    pub items: &'s [NumItem],
    /// The whole section (for count errors).
    pub span: Span,
    pub name: &'static str,
}

fn err(span: Span, msg: impl Into<String>, label: &str) -> Diagnostic {
    Diagnostic::error(span, msg).with_label(label)
}

impl<'s> Section<'s> {
    /// The declared count and the elements after it.
    fn counted(&self) -> Result<(usize, &'s [NumItem]), Diagnostic> {
        match self.items.first() {
            Some(NumItem::Scalar(n, s)) => {
                if *n < 0.0 || !n.is_finite() {
                    return Err(err(
                        *s,
                        format!("invalid element count in {}", self.name),
                        "this count",
                    ));
                }
                Ok((*n as usize, &self.items[1..]))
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

    /// `n` vectors, exactly.
    fn vectors(&self) -> Result<(usize, &'s [NumItem]), Diagnostic> {
        let (n, rest) = self.counted()?;
        if rest.len() < n {
            return Err(err(
                self.span,
                format!(
                    "{} declares {} elements but has {}",
                    self.name,
                    n,
                    rest.len()
                ),
                "not enough elements",
            ));
        }
        if rest.len() > n {
            return Err(err(
                rest[n].span(),
                format!("{} declares {} elements but has more", self.name, n),
                "unexpected element",
            ));
        }
        Ok((n, rest))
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

/// Builds the mesh data of a mesh2 (`textures` is the parsed `texture_list`).
pub fn build_mesh2(
    s: &Mesh2Sections<'_>,
    textures: Vec<crate::desc::Texture>,
    span: Span,
    diags: &mut Vec<Diagnostic>,
) -> Result<Mesh, Diagnostic> {
    let Some(vsec) = &s.vertex_vectors else {
        return Err(err(span, "vertex_vectors not found in mesh2", "this mesh2"));
    };
    let (nv, vitems) = vsec.vectors()?;
    if nv == 0 {
        return Err(err(vsec.span, "no vertices in triangle mesh", "empty"));
    }
    let vertices: Vec<DVec3> = vitems.iter().map(NumItem::vec3).collect();

    let mut normals = Vec::new();
    if let Some(nsec) = &s.normal_vectors {
        let (_, items) = nsec.vectors()?;
        let mut warned = false;
        for it in items {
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
            normals.push(n.normalize());
        }
    }
    let mut uvs = Vec::new();
    if let Some(usec) = &s.uv_vectors {
        let (_, items) = usec.vectors()?;
        uvs = items.iter().map(NumItem::vec2).collect();
    }

    let Some(fsec) = &s.face_indices else {
        return Err(err(span, "face_indices not found in mesh2", "this mesh2"));
    };
    let (nf, fitems) = fsec.counted()?;
    if nf == 0 {
        return Err(err(fsec.span, "no triangles in triangle mesh", "empty"));
    }
    let mut faces = Vec::with_capacity(nf);
    let mut i = 0;
    let ntex = textures.len();
    for _ in 0..nf {
        let Some(item) = fitems.get(i) else {
            return Err(err(
                fsec.span,
                format!("face_indices declares {nf} faces but has {}", faces.len()),
                "not enough faces",
            ));
        };
        let vertices3 = index3(item, nv, "face")?;
        i += 1;
        let mut tex = Vec::new();
        while tex.len() < 3 {
            match fitems.get(i) {
                Some(NumItem::Scalar(t, ts)) => {
                    let t = *t as i64;
                    if t < 0 || t as usize >= ntex {
                        return Err(err(
                            *ts,
                            "texture index out of range in mesh2",
                            &format!("the texture_list has {ntex} textures"),
                        ));
                    }
                    tex.push(t as u32);
                    i += 1;
                }
                _ => break,
            }
        }
        let textures = match tex.len() {
            0 => None,
            1 => Some([tex[0]; 3]),
            2 => Some([tex[0], tex[1], tex[0]]),
            _ => Some([tex[0], tex[1], tex[2]]),
        };
        faces.push(MeshFace {
            vertices: vertices3,
            normals: None,
            uvs: None,
            textures,
        });
    }
    if let Some(extra) = fitems.get(i) {
        return Err(err(
            extra.span(),
            format!("face_indices declares {nf} faces but has more"),
            "unexpected element",
        ));
    }

    match &s.uv_indices {
        Some(sec) => {
            let (n, items) = sec.vectors()?;
            if n != nf {
                return Err(err(
                    sec.span,
                    "number of uv indices must equal number of faces",
                    "wrong count",
                ));
            }
            for (f, it) in faces.iter_mut().zip(items) {
                f.uvs = Some(index3(it, uvs.len(), "uv")?);
            }
        }
        None if !uvs.is_empty() && uvs.len() == nv => {
            for f in &mut faces {
                f.uvs = Some(f.vertices);
            }
        }
        None if uvs.len() <= 1 => {}
        None => {
            return Err(err(
                span,
                "missing uv_indices section in mesh2",
                "uv_vectors count differs from vertex count",
            ));
        }
    }

    match &s.normal_indices {
        Some(sec) => {
            let (n, items) = sec.vectors()?;
            if n > nf {
                return Err(err(
                    sec.span,
                    "number of normal indices cannot be more than the number of faces",
                    "too many",
                ));
            }
            for (f, it) in faces.iter_mut().zip(items) {
                f.normals = Some(index3(it, normals.len(), "normal")?);
            }
        }
        None if !normals.is_empty() && normals.len() == nv => {
            for f in &mut faces {
                f.normals = Some(f.vertices);
            }
        }
        None if normals.is_empty() => {}
        None => {
            return Err(err(
                span,
                "missing normal_indices section in mesh2",
                "normal_vectors count differs from vertex count",
            ));
        }
    }

    Ok(Mesh {
        vertices,
        normals,
        uvs,
        faces,
        textures,
        inside_vector: None,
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

/// Scans the raw text of a number-only list (`1, <0,1,2>, 3e-2, ...`) without building an AST: numbers
/// (with sign and exponent), vectors in angle brackets, commas, whitespace and comments. `span` is the
/// span of `text` in its file (for error positions).
pub fn scan_numbers(text: &str, span: Span) -> Result<Vec<NumItem>, Diagnostic> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let at =
        |a: usize, b: usize| Span::new(span.file, span.start as usize + a, span.start as usize + b);
    let mut vec: Option<(usize, [f64; 5], u8)> = None;
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            b' ' | b'\t' | b'\r' | b'\n' | b',' => i += 1,
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let end = text[i + 2..]
                    .find("*/")
                    .map(|p| i + 2 + p + 2)
                    .unwrap_or(bytes.len());
                i = end;
            }
            b'<' => {
                if vec.is_some() {
                    return Err(err(
                        at(i, i + 1),
                        "nested vector in a number list",
                        "unexpected `<`",
                    ));
                }
                vec = Some((i, [0.0; 5], 0));
                i += 1;
            }
            b'>' => {
                let Some((start, c5, n)) = vec.take() else {
                    return Err(err(
                        at(i, i + 1),
                        "`>` without `<` in a number list",
                        "unexpected `>`",
                    ));
                };
                if n < 2 {
                    return Err(err(
                        at(start, i + 1),
                        "a vector needs at least 2 components",
                        "this vector",
                    ));
                }
                out.push(NumItem::Vector(c5, n, at(start, i + 1)));
                i += 1;
            }
            b'+' | b'-' | b'.' | b'0'..=b'9' => {
                let start = i;
                if c == b'+' || c == b'-' {
                    i += 1;
                    while i < bytes.len() && bytes[i].is_ascii_whitespace() {
                        i += 1;
                    }
                }
                let num_start = i;
                while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
                    i += 1;
                }
                if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
                    let mut j = i + 1;
                    if j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-') {
                        j += 1;
                    }
                    if j < bytes.len() && bytes[j].is_ascii_digit() {
                        i = j;
                        while i < bytes.len() && bytes[i].is_ascii_digit() {
                            i += 1;
                        }
                    }
                }
                let Ok(mut v) = text[num_start..i].parse::<f64>() else {
                    return Err(err(
                        at(start, i.max(start + 1)),
                        "malformed number",
                        "not a number",
                    ));
                };
                if c == b'-' {
                    v = -v;
                }
                match &mut vec {
                    Some((vs, c5, n)) => {
                        if *n >= 5 {
                            return Err(err(
                                at(*vs, i),
                                "a vector has at most 5 components",
                                "too many components",
                            ));
                        }
                        c5[*n as usize] = v;
                        *n += 1;
                    }
                    None => out.push(NumItem::Scalar(v, at(start, i))),
                }
            }
            _ => {
                let ch = text[i..].chars().next().unwrap_or('?');
                return Err(err(
                    at(i, i + ch.len_utf8()),
                    format!("unexpected `{ch}` in a number list"),
                    "only numbers and vectors may appear here",
                ));
            }
        }
    }
    if let Some((start, _, _)) = vec {
        return Err(err(
            at(start, bytes.len()),
            "unclosed vector in a number list",
            "missing `>`",
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn scans_numbers_and_vectors() {
        let items = scan_numbers(
            "3, <0,1, -2.5e1>, // c\n 4 /* x */ ,<1,2>",
            Span::detached(),
        )
        .unwrap();
        assert_eq!(items.len(), 4);
        assert_eq!(items[0], NumItem::Scalar(3.0, items[0].span()));
        assert_eq!(items[1].vec3(), DVec3::new(0.0, 1.0, -25.0));
        assert_eq!(items[3].vec2(), DVec2::new(1.0, 2.0));
        assert!(scan_numbers("1, foo", Span::detached()).is_err());
    }

    use super::*;

    fn v(a: f64, b: f64, c: f64) -> NumItem {
        NumItem::Vector([a, b, c, 0.0, 0.0], 3, Span::detached())
    }
    fn n(a: f64) -> NumItem {
        NumItem::Scalar(a, Span::detached())
    }
    fn sec<'a>(items: &'a [NumItem], name: &'static str) -> Option<Section<'a>> {
        Some(Section {
            items,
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
        assert_eq!(m.faces.len(), 2);
        assert_eq!(m.faces[0].textures, Some([0, 0, 0]));
        assert_eq!(m.faces[1].textures, Some([0, 1, 1]));
        assert_eq!(m.faces[1].normals, Some([1, 3, 2]));
        assert_eq!(m.normals[0], DVec3::Z);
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
