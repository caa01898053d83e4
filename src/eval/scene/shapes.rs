//! Shape arguments (reference §5.1), `mesh {}` and `mesh2 {}`.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::args::{Body, check_ident, unexpected, wrong_type};
use super::meshdata::{Mesh2Sections, NumItem, NumSource, Section, build_mesh2, close_polygon};
use super::object::{ObjectValue, object_modifier};
use crate::desc::{Mesh, MeshFace, Polynomial, Shape, Texture, Unsupported};
use crate::diagnostics::Span;
use crate::eval::interp::{Diag, Interp};
use crate::eval::value::Value;
use crate::syntax::ast::{self, Item, ItemKind};

/// The coefficient vector `<c1, ..., cn>` of a `poly` (`order_span`: where its order was written),
/// `cubic` or `quartic`. Orders above [`Polynomial::MAX_ORDER`] are read and kept as unsupported.
fn poly_shape<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    kw: &str,
    order: u32,
    order_span: Option<Span>,
) -> Result<Shape, Diag> {
    let want = Polynomial::term_count(order);
    let e = b.expr(
        ip,
        &format!("the {want} coefficients <c1, ..., c{want}> of the {kw}"),
    )?;
    // POV-Ray reads the coefficients between angle brackets itself: a vector-valued identifier
    // is not accepted (and none could hold 10 or more components).
    let ast::ExprKind::Vector(comps) = &e.kind else {
        return Err(Diag::error(e.span, format!("{kw} coefficients expected"))
            .with_label(format!("expected the {want} coefficients as <c1, c2, ...>")));
    };
    if comps.len() != want {
        let what = match kw {
            "poly" => format!("a poly of order {order}"),
            _ => format!("a {kw}"),
        };
        let mut d = Diag::error(
            e.span,
            format!("{what} has {want} coefficients, found {}", comps.len()),
        )
        .with_label(format!("{} coefficients here", comps.len()));
        if let Some(os) = order_span {
            d = d.with_note(os, format!("order {order} has {want} terms"));
        }
        return Err(d);
    }
    let mut coeffs = Vec::with_capacity(want);
    for c in comps {
        coeffs.push(ip.expect_float(c)?);
    }
    if order > Polynomial::MAX_ORDER {
        return Ok(Shape::Unsupported(Unsupported {
            what: format!(
                "poly of order {order} (whitted solves up to {})",
                Polynomial::MAX_ORDER
            ),
            span: order_span.unwrap_or(e.span),
        }));
    }
    Ok(Shape::Poly(Arc::new(Polynomial { order, coeffs })))
}

/// Reads the positional arguments of a simple shape.
pub fn shape_args<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    kw: &str,
    span: Span,
) -> Result<Shape, Diag> {
    Ok(match kw {
        "sphere" => {
            let center = b.vec3(ip, "the centre of the sphere")?;
            let radius = b.float(ip, "the radius of the sphere")?;
            Shape::Sphere { center, radius }
        }
        "plane" => {
            let (n, ns) = b.vec3_span(ip, "the normal of the plane")?;
            let distance = b.float(ip, "the distance of the plane")?;
            if n.length_squared() == 0.0 {
                return Err(
                    Diag::error(ns, "degenerate plane normal").with_label("this normal is <0,0,0>")
                );
            }
            Shape::Plane {
                normal: n.normalize(),
                distance,
            }
        }
        "box" => {
            let a = b.vec3(ip, "the first corner of the box")?;
            let c = b.vec3(ip, "the second corner of the box")?;
            Shape::Box {
                min: a.min(c),
                max: a.max(c),
            }
        }
        "cylinder" => {
            let base = b.vec3(ip, "the base point of the cylinder")?;
            let cap = b.vec3(ip, "the cap point of the cylinder")?;
            let radius = b.float(ip, "the radius of the cylinder")?;
            if base == cap {
                return Err(Diag::error(
                    span,
                    "degenerate cylinder: base and cap are the same point",
                )
                .with_label("this cylinder has zero length"));
            }
            Shape::Cylinder {
                base,
                cap,
                radius,
                open: false,
            }
        }
        "cone" => {
            let base = b.vec3(ip, "the base point of the cone")?;
            let base_radius = b.float(ip, "the base radius of the cone")?;
            let cap = b.vec3(ip, "the cap point of the cone")?;
            let cap_radius = b.float(ip, "the cap radius of the cone")?;
            if base == cap {
                return Err(
                    Diag::error(span, "degenerate cone: base and cap are the same point")
                        .with_label("this cone has zero length"),
                );
            }
            Shape::Cone {
                base,
                base_radius,
                cap,
                cap_radius,
                open: false,
            }
        }
        "torus" => {
            let major = b.float(ip, "the major radius of the torus")?;
            let minor = b.float(ip, "the minor radius of the torus")?;
            Shape::Torus { major, minor }
        }
        "disc" => {
            let center = b.vec3(ip, "the centre of the disc")?;
            let (n, ns) = b.vec3_span(ip, "the normal of the disc")?;
            let radius = b.float(ip, "the radius of the disc")?;
            let hole_radius = b.opt_float(ip)?.unwrap_or(0.0);
            if n.length_squared() == 0.0 {
                return Err(
                    Diag::error(ns, "degenerate disc normal").with_label("this normal is <0,0,0>")
                );
            }
            Shape::Disc {
                center,
                normal: n.normalize(),
                radius,
                hole_radius,
            }
        }
        "triangle" => {
            let p = [
                b.vec3(ip, "the first corner of the triangle")?,
                b.vec3(ip, "the second corner of the triangle")?,
                b.vec3(ip, "the third corner of the triangle")?,
            ];
            Shape::Triangle { points: p }
        }
        "smooth_triangle" => {
            let mut points = [DVec3::ZERO; 3];
            let mut normals = [DVec3::ZERO; 3];
            for i in 0..3 {
                points[i] = b.vec3(ip, "a corner of the smooth_triangle")?;
                normals[i] = b.vec3(ip, "a corner normal of the smooth_triangle")?;
            }
            Shape::SmoothTriangle { points, normals }
        }
        "polygon" => {
            let (n, ns) = b.float_span(ip, "the number of points of the polygon")?;
            if n < 3.0 {
                return Err(Diag::error(ns, "polygon must have at least 3 points")
                    .with_label("too few points"));
            }
            let mut pts = Vec::with_capacity(n as usize);
            for _ in 0..n as usize {
                let e = b.expr(ip, "a polygon point")?;
                let v = ip.eval_expr(e)?;
                pts.push(Interp::to_vector3(&v, e.span)?);
            }
            let mut diags = Vec::new();
            let points = close_polygon(&pts, span, &mut diags).map_err(Diag::from)?;
            for d in diags {
                ip.warn(d.span, d.message);
            }
            Shape::Polygon { points }
        }
        "quadric" => {
            let square = b.vec3(ip, "the x², y², z² coefficients <A, B, C> of the quadric")?;
            let mixed = b.vec3(ip, "the xy, xz, yz coefficients <D, E, F> of the quadric")?;
            let linear = b.vec3(ip, "the x, y, z coefficients <G, H, I> of the quadric")?;
            let constant = b.float(ip, "the constant J of the quadric")?;
            Shape::Quadric {
                square,
                mixed,
                linear,
                constant,
            }
        }
        "cubic" => poly_shape(ip, b, kw, 3, None)?,
        "quartic" => poly_shape(ip, b, kw, 4, None)?,
        "poly" => {
            let (order, os) = b.float_span(ip, "the order of the poly")?;
            // POV-Ray truncates the order to an integer and accepts 2 to 35.
            let n = order.trunc();
            if !(2.0..=35.0).contains(&n) {
                return Err(Diag::error(os, "order of poly is out of range")
                    .with_label(format!("{order} is not an order from 2 to 35")));
            }
            poly_shape(ip, b, kw, n as u32, Some(os))?
        }
        _ => {
            return Err(Diag::error(span, format!("`{kw}` is not a shape"))
                .with_label("expected an object"));
        }
    })
}

/// `mesh { triangle {...} smooth_triangle {...} ... [inside_vector V] modifiers }`.
pub fn mesh_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<ObjectValue, Diag> {
    let mut b = Body::of(blk, span);
    let mut mesh = Mesh::default();
    let mut ov: Option<ObjectValue> = None;
    let mut first = true;
    while let Some(item) = b.peek(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        match &item.kind {
            ItemKind::Expr(e) if was_first => {
                b.next(ip)?;
                let v = ip.eval_expr(e)?;
                ov = Some(ObjectValue::from_value(v, e.span)?);
                break;
            }
            ItemKind::Block(t) if t.keyword == "triangle" || t.keyword == "smooth_triangle" => {
                b.next(ip)?;
                mesh_triangle(ip, t, item.span, &mut mesh)?;
            }
            ItemKind::Keyword("inside_vector") => {
                b.next(ip)?;
                mesh.inside_vector = Some(b.vec3(ip, "an inside vector")?);
            }
            _ => break,
        }
    }
    let mut ov = match ov {
        Some(ov) => ov,
        None => {
            if mesh.faces.is_empty() {
                return Err(Diag::error(span, "no triangles in triangle mesh")
                    .with_label("this mesh is empty"));
            }
            ObjectValue::new(Shape::Mesh(Arc::new(mesh)), span)
        }
    };
    ov.obj.span = span;
    mesh_modifiers(ip, &mut b, &mut ov)?;
    super::object::close_object(&mut ov);
    Ok(ov)
}

fn mesh_modifiers<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    ov: &mut ObjectValue,
) -> Result<(), Diag> {
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Keyword("inside_vector") => {
                let v = b.vec3(ip, "an inside vector")?;
                if let Shape::Mesh(m) = &mut ov.obj.shape {
                    Arc::make_mut(m).inside_vector = Some(v);
                }
            }
            ItemKind::Keyword("hierarchy") => {
                b.opt_bool(ip)?;
            }
            _ => {
                if object_modifier(ip, b, ov, item)? {
                    continue;
                }
                let mut allowed = super::object::MODIFIER_KEYWORDS.to_vec();
                allowed.extend(["inside_vector", "hierarchy", "triangle", "smooth_triangle"]);
                check_ident(ip, item, "mesh", &allowed)?;
                return Err(unexpected(ip, item, "mesh", &allowed));
            }
        }
    }
    // A zero inside vector means "no inside" (POV-Ray's rule).
    if let Shape::Mesh(m) = &mut ov.obj.shape
        && m.inside_vector.is_some_and(|v| v.length_squared() < 1e-20)
    {
        Arc::make_mut(m).inside_vector = None;
    }
    Ok(())
}

/// A `triangle {}` or `smooth_triangle {}` inside a mesh, with optional `uv_vectors` and `texture { T }`.
fn mesh_triangle<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    mesh: &mut Mesh,
) -> Result<(), Diag> {
    let mut b = Body::of(blk, span);
    let smooth = blk.keyword == "smooth_triangle";
    let mut pts = [DVec3::ZERO; 3];
    let mut nrm = [DVec3::ZERO; 3];
    for i in 0..3 {
        pts[i] = b.vec3(ip, "a triangle corner")?;
        if smooth {
            nrm[i] = b.vec3(ip, "a corner normal")?;
        }
    }
    let mut uvs: Option<[DVec2; 3]> = None;
    let mut texture: Option<Vec<Texture>> = None;
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Keyword("uv_vectors") => {
                let mut u = [DVec2::ZERO; 3];
                for slot in &mut u {
                    let e = b.expr(ip, "a uv vector")?;
                    *slot = ip.expect_vector2(e)?;
                }
                uvs = Some(u);
            }
            ItemKind::Block(t) if t.keyword == "texture" => {
                let (tex, _) = super::texture::texture_block(ip, t, item.span)?;
                texture = Some(vec![tex]);
            }
            // `texture_list { T1, T2, T3 }`: one texture identifier per corner, blended by the
            // hit's barycentric weights (POV-Ray's per-vertex textures).
            ItemKind::Block(t) if t.keyword == "texture_list" => {
                let mut lb = Body::of(t, item.span);
                let mut three = Vec::with_capacity(3);
                for _ in 0..3 {
                    let e = lb.expr(ip, "a texture identifier (one per corner)")?;
                    match ip.eval_expr(e)? {
                        Value::Texture(tex) => three.push(tex),
                        other => return Err(wrong_type(e.span, "a texture identifier", &other)),
                    }
                }
                if let Some(extra) = lb.next(ip)? {
                    return Err(Diag::error(
                        extra.span,
                        "a mesh triangle's texture_list has three textures",
                    )
                    .with_label("a fourth item"));
                }
                texture = Some(three);
            }
            _ => {
                return Err(unexpected(
                    ip,
                    item,
                    blk.keyword,
                    &["uv_vectors", "texture", "texture_list"],
                ));
            }
        }
    }
    let base = mesh.vertices.len() as u32;
    mesh.vertices.extend_from_slice(&pts);
    let normals = if smooth {
        let nb = mesh.normals.len() as u32;
        for n in nrm {
            mesh.normals.push(n.normalize_or_zero());
        }
        Some([nb, nb + 1, nb + 2])
    } else {
        None
    };
    let uv_idx = uvs.map(|u| {
        let ub = mesh.uvs.len() as u32;
        mesh.uvs.extend_from_slice(&u);
        [ub, ub + 1, ub + 2]
    });
    let tex_idx = texture.map(|list| {
        let mut idx = list.into_iter().map(|t| {
            // Consecutive triangles usually share one texture identifier: store it once.
            (match mesh.textures.iter().rposition(|last| *last == t) {
                Some(k) if k + 3 >= mesh.textures.len() => k,
                _ => {
                    mesh.textures.push(t);
                    mesh.textures.len() - 1
                }
            }) as u32
        });
        let first = idx.next().unwrap_or(0);
        [
            first,
            idx.next().unwrap_or(first),
            idx.next().unwrap_or(first),
        ]
    });
    mesh.faces.push(MeshFace {
        vertices: [base, base + 1, base + 2],
        normals,
        uvs: uv_idx,
        textures: tex_idx,
    });
    Ok(())
}

/// `mesh2 { vertex_vectors {...} ... face_indices {...} ... modifiers }`.
pub fn mesh2_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<ObjectValue, Diag> {
    let mut b = Body::of(blk, span);
    // The number lists, kept until face_indices is known.
    let mut lists: Vec<(&'static str, NumList, Span)> = Vec::new();
    let mut textures: Vec<Texture> = Vec::new();
    let mut inside: Option<DVec3> = None;
    let mut from_id: Option<ObjectValue> = None;
    let mut first = true;
    while let Some(item) = b.peek(ip)? {
        let was_first = std::mem::replace(&mut first, false);
        match &item.kind {
            ItemKind::Expr(e) if was_first => {
                b.next(ip)?;
                let v = ip.eval_expr(e)?;
                from_id = Some(ObjectValue::from_value(v, e.span)?);
                break;
            }
            ItemKind::Block(sec) => match sec.keyword {
                k @ ("vertex_vectors" | "normal_vectors" | "uv_vectors" | "face_indices"
                | "normal_indices" | "uv_indices") => {
                    b.next(ip)?;
                    let items = number_list(ip, sec, item.span)?;
                    lists.retain(|(name, _, s)| {
                        if *name == k {
                            ip.warn(
                                *s,
                                format!("duplicate {k} block; ignoring the previous one"),
                            );
                            false
                        } else {
                            true
                        }
                    });
                    lists.push((k, items, item.span));
                }
                "texture_list" => {
                    b.next(ip)?;
                    textures = texture_list(ip, sec, item.span)?;
                }
                _ => break,
            },
            ItemKind::Keyword("inside_vector") => {
                b.next(ip)?;
                inside = Some(b.vec3(ip, "an inside vector")?);
            }
            _ => break,
        }
    }
    let mut ov = match from_id {
        Some(ov) => ov,
        None => {
            let get = |name: &str| {
                lists
                    .iter()
                    .find(|(n, _, _)| *n == name)
                    .map(|(n, list, s)| Section {
                        source: match list {
                            NumList::Items(items) => NumSource::Items(items),
                            NumList::Text(t) => NumSource::Text {
                                text: ip.sources.snippet(*t),
                                span: *t,
                            },
                        },
                        span: *s,
                        name: n,
                    })
            };
            let secs = Mesh2Sections {
                vertex_vectors: get("vertex_vectors"),
                normal_vectors: get("normal_vectors"),
                uv_vectors: get("uv_vectors"),
                face_indices: get("face_indices"),
                normal_indices: get("normal_indices"),
                uv_indices: get("uv_indices"),
            };
            let mut diags = Vec::new();
            let mut mesh = build_mesh2(&secs, textures, span, &mut diags).map_err(Diag::from)?;
            for d in diags {
                ip.warn(d.span, d.message);
            }
            mesh.inside_vector = inside;
            ObjectValue::new(Shape::Mesh(Arc::new(mesh)), span)
        }
    };
    ov.obj.span = span;
    mesh_modifiers(ip, &mut b, &mut ov)?;
    super::object::close_object(&mut ov);
    Ok(ov)
}

/// `texture_list { n, texture {...} ... }`.
fn texture_list<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
) -> Result<Vec<Texture>, Diag> {
    let mut b = Body::of(blk, span);
    let (n, ns) = b.float_span(ip, "the number of textures")?;
    let mut out = Vec::with_capacity(n.max(0.0) as usize);
    while let Some(item) = b.next(ip)? {
        match &item.kind {
            ItemKind::Block(t) if t.keyword == "texture" => {
                out.push(super::texture::texture_block(ip, t, item.span)?.0)
            }
            ItemKind::Expr(e) => match ip.eval_expr(e)? {
                Value::Texture(t) => out.push(t),
                other => return Err(wrong_type(e.span, "a texture", &other)),
            },
            _ => return Err(unexpected(ip, item, "texture_list", &["texture"])),
        }
    }
    if out.len() != n as usize {
        return Err(Diag::error(
            ns,
            format!(
                "texture_list declares {} textures but has {}",
                n as usize,
                out.len()
            ),
        )
        .with_label("wrong count"));
    }
    Ok(out)
}

/// A mesh2 number list as written: the span of a plain list's raw text (scanned later, straight
/// into the mesh's arrays), or the values of a list with expressions in it.
enum NumList {
    Text(Span),
    Items(Vec<NumItem>),
}

/// The elements of a mesh2 number list: raw text kept for scanning, or generic items evaluated.
fn number_list<'a>(ip: &mut Interp<'a>, blk: &'a ast::Block, span: Span) -> Result<NumList, Diag> {
    match &blk.body {
        Some(ast::Body::Numbers(text_span)) => Ok(NumList::Text(*text_span)),
        _ => {
            let mut b = Body::of(blk, span);
            let mut out = Vec::new();
            while let Some(item) = b.next(ip)? {
                let Item {
                    kind: ItemKind::Expr(e),
                    ..
                } = item
                else {
                    return Err(unexpected(ip, item, blk.keyword, &[]));
                };
                let v = ip.eval_expr(e)?;
                out.push(match v {
                    Value::Float(f) => NumItem::Scalar(f, e.span),
                    Value::Vector(v) => NumItem::Vector(v.c, v.len, e.span),
                    other => return Err(wrong_type(e.span, "a number or a vector", &other)),
                });
            }
            Ok(NumList::Items(out))
        }
    }
}
