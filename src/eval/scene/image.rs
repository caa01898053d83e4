//! `image_map {}`, `bump_map {}` and `image_pattern {}` blocks: the file (found like an include,
//! decoded once per file and gamma handling) and the lookup settings.

use std::sync::Arc;

use super::args::{Body, unexpected};
use crate::desc::{ImageData, ImageMap, Interpolation, MapType, Unsupported};
use crate::diagnostics::Span;
use crate::eval::imagefile::{self, Curve, Decoding, Format};
use crate::eval::interp::{Diag, Interp};
use crate::syntax::ast::{self, ExprKind, ItemKind};

/// Which block is being read (they accept slightly different settings).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageUse {
    /// `image_map` in a pigment: gamma-corrected colours, `filter`/`transmit`.
    Pigment,
    /// `bump_map` in a normal: raw values, `bump_size`.
    Bump,
    /// `image_pattern`: raw values, `use_alpha`.
    Pattern,
    /// `material_map` in a texture: raw values (palette indices or red), followed by the textures.
    Material,
}

/// A read image block.
pub struct ImageBlock {
    pub map: ImageMap,
    /// `bump_size` written inside a bump_map.
    pub bump_size: Option<f64>,
}

/// The keywords an image block accepts after the file name.
const IMAGE_KEYWORDS: &[&str] = &[
    "once",
    "interpolate",
    "map_type",
    "use_color",
    "use_colour",
    "use_index",
    "use_alpha",
    "filter",
    "transmit",
    "bump_size",
    "gamma",
    "premultiplied",
    "repeat",
    "offset",
];

/// Reads an image block. `Ok(Err(..))`: a form we cannot render (a function image).
pub fn image_block<'a>(
    ip: &mut Interp<'a>,
    blk: &'a ast::Block,
    span: Span,
    usage: ImageUse,
) -> Result<Result<ImageBlock, Unsupported>, Diag> {
    let mut b = Body::of(blk, span);
    image_body(ip, &mut b, span, blk.keyword, usage)
}

/// The file and settings of an image block read from `b`; a `material_map`'s stop before its first
/// `texture {}`.
pub fn image_body<'a>(
    ip: &mut Interp<'a>,
    b: &mut Body<'a>,
    span: Span,
    what: &'static str,
    usage: ImageUse,
) -> Result<Result<ImageBlock, Unsupported>, Diag> {
    // The file: `[format] "name"`, or `function W, H { ... }`.
    let mut format: Option<Format> = None;
    let (name, name_span) = loop {
        let Some(item) = b.next(ip)? else {
            return Err(
                Diag::error(span, format!("{what} needs an image file name"))
                    .with_label("no file name in this block"),
            );
        };
        match &item.kind {
            ItemKind::Keyword(k) if format.is_none() && Format::from_keyword(k).is_some() => {
                format = Format::from_keyword(k);
            }
            ItemKind::Keyword("function")
            | ItemKind::Block(ast::Block {
                keyword: "function",
                ..
            }) => {
                while b.next(ip)?.is_some() {}
                return Ok(Err(Unsupported {
                    what: format!("{what} from a function"),
                    span: item.span,
                }));
            }
            ItemKind::Expr(e) => break (ip.expect_string(e)?, e.span),
            _ => {
                return Err(unexpected(
                    ip,
                    item,
                    what,
                    &["png", "jpeg", "tga", "gif", "ppm", "pgm", "sys"],
                ));
            }
        }
    };
    let format = match format {
        Some(f) => f,
        None => {
            let ext = std::path::Path::new(&*name)
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("");
            if ext.is_empty() {
                // POV-Ray then uses the output file type, which is PNG here.
                Format::Png
            } else {
                Format::from_extension(ext).ok_or_else(|| {
                    Diag::error(
                        name_span,
                        "cannot tell the image type from the file extension",
                    )
                    .with_label(format!("`.{ext}` is not an image type POV-Ray reads"))
                    .with_help(
                        "write the type before the name: png, jpeg, tga, gif, ppm, pgm, tiff",
                    )
                })?
            }
        }
    };

    // Gamma handling as POV-Ray 3.7 sets it up in `Parse_Image` (colours for image maps only).
    let version = if ip.version_given { ip.version } else { 3.62 };
    let assumed = ip.scene.desc.global.assumed_gamma;
    let gamma_on = usage == ImageUse::Pigment;
    let mut dec = if version >= 3.7 {
        Decoding {
            correct: gamma_on,
            overridden: None,
            default: None,
            working: gamma_on.then(|| assumed.unwrap_or(1.0)),
        }
    } else if let Some(g) = assumed.filter(|_| gamma_on) {
        Decoding {
            correct: true,
            overridden: None,
            default: Some(Curve::Power(g)),
            working: Some(g),
        }
    } else {
        Decoding {
            correct: false,
            overridden: None,
            default: None,
            working: None,
        }
    };

    let mut map = ImageMap::with_defaults(Arc::new(ImageData {
        width: 1,
        height: 1,
        texels: crate::desc::Texels::Direct(vec![crate::color::Color::BLACK]),
        has_alpha: false,
    }));
    let mut bump_size = None;
    let mut loaded = false;
    // `gamma` and `premultiplied` come right after the file name; the file is read after them.
    loop {
        if usage == ImageUse::Material
            && let Some(ast::Item {
                kind: ItemKind::Block(inner),
                ..
            }) = b.peek(ip)?
            && inner.keyword == "texture"
        {
            break;
        }
        let Some(item) = b.next(ip)? else {
            break;
        };
        let kw = match &item.kind {
            ItemKind::Keyword(k) => *k,
            _ => return Err(unexpected(ip, item, what, IMAGE_KEYWORDS)),
        };
        if !loaded && !matches!(kw, "gamma" | "premultiplied") {
            map.image = load(ip, &name, name_span, format, &dec)?;
            loaded = true;
        }
        match kw {
            "gamma" if !loaded => {
                let e = b.expr(ip, "a gamma value")?;
                let curve = match &e.kind {
                    ExprKind::Ident(n) if &**n == "srgb" => Curve::Srgb,
                    ExprKind::Ident(n) if &**n == "bt709" => Curve::Bt709,
                    ExprKind::Ident(n) if &**n == "bt2020" => Curve::Bt2020,
                    _ => {
                        let g = ip.expect_float(e)?;
                        if g <= 0.0 {
                            return Err(Diag::error(e.span, "gamma value must be positive")
                                .with_label(format!("this is {g}")));
                        }
                        Curve::Power(g)
                    }
                };
                dec.correct = true;
                dec.overridden = Some(curve);
                dec.working = gamma_on.then(|| assumed.unwrap_or(1.0));
            }
            "premultiplied" if !loaded => {
                // The formats read here store straight alpha, so `premultiplied on` declares the
                // data premultiplied: image_map lookups divide by alpha then (POV-Ray 3.7).
                let v = b.float(ip, "0 or 1 after premultiplied")?;
                map.premultiplied = (v as i64) != 0 && usage == ImageUse::Pigment;
            }
            "once" => map.once = true,
            "interpolate" => {
                let (v, sp) = b.float_span(ip, "an interpolation type (2, 3 or 4)")?;
                map.interpolate = match v as i64 {
                    2 => Interpolation::Bilinear,
                    3 => Interpolation::Bicubic,
                    4 => Interpolation::NormalizedDistance,
                    // Bump maps take any value; only 2-4 interpolate.
                    _ if usage != ImageUse::Pigment => Interpolation::None,
                    _ => {
                        return Err(Diag::error(sp, "invalid interpolate value").with_label(
                            "POV-Ray accepts 2 (bilinear), 3 (bicubic) or 4 (normalized distance)",
                        ));
                    }
                };
            }
            "map_type" => {
                let (v, sp) = b.float_span(ip, "a map type (0, 1, 2, 5 or 7)")?;
                map.map_type = match v as i64 {
                    0 => MapType::Planar,
                    1 => MapType::Spherical,
                    2 => MapType::Cylindrical,
                    5 => MapType::Torus,
                    7 => MapType::Angular,
                    _ if usage != ImageUse::Pigment => MapType::Planar,
                    _ => {
                        return Err(Diag::error(sp, "invalid map_type value").with_label(
                            "0 planar, 1 spherical, 2 cylindrical, 5 torus or 7 angular",
                        ));
                    }
                };
            }
            "use_color" | "use_colour" => map.use_color = true,
            "use_index" => map.use_color = false,
            "use_alpha" if usage == ImageUse::Pattern => map.use_alpha = true,
            "repeat" => {
                let e = b.expr(ip, "a uv vector after `repeat`")?;
                let r = ip.expect_vector2(e)?;
                // Also NaN: the lookup divides by the repeated size.
                if !(r.x > 0.0 && r.y > 0.0) {
                    return Err(Diag::error(e.span, "zero or negative image repeat vector")
                        .with_label(format!("this is <{}, {}>", r.x, r.y))
                        .with_help("both components must be greater than 0"));
                }
                map.repeat = r;
            }
            "offset" => {
                let e = b.expr(ip, "a uv vector after `offset`")?;
                map.offset = ip.expect_vector2(e)?;
            }
            "bump_size" if usage == ImageUse::Bump => {
                bump_size = Some(b.float(ip, "a bump size")?);
            }
            "filter" | "transmit" if usage == ImageUse::Pigment => {
                let filter = kw == "filter";
                let all = b.eat_keyword(ip, "all")?;
                if all {
                    let v = b.float(ip, "a value after `all`")?;
                    if filter {
                        map.filter_all = v;
                    } else {
                        map.transmit_all = v;
                    }
                    if let Some(pal) = map.image.palette() {
                        let mut pal = map.palette.take().unwrap_or_else(|| pal.to_vec());
                        for c in &mut pal {
                            if filter {
                                c.f = v;
                            } else {
                                c.t = v;
                            }
                        }
                        map.palette = Some(pal);
                    }
                } else {
                    let (reg, sp) = b.float_span(ip, "a palette index")?;
                    let v = b.float(ip, "a value after the palette index")?;
                    let Some(pal) = map.image.palette() else {
                        return Err(Diag::error(
                            sp,
                            format!("`{kw} N, value` needs a palette image"),
                        )
                        .with_label("this image has no palette")
                        .with_help(format!("use `{kw} all {v}` for a true-colour image")));
                    };
                    let reg = (reg + 0.01).floor();
                    let mut pal = map.palette.take().unwrap_or_else(|| pal.to_vec());
                    if reg < 0.0 || reg as usize >= pal.len() {
                        return Err(
                            Diag::error(sp, format!("{kw} colour register out of range"))
                                .with_label(format!(
                                    "the palette has entries 0 to {}",
                                    pal.len() - 1
                                )),
                        );
                    }
                    let c = &mut pal[reg as usize];
                    if filter {
                        c.f = v;
                    } else {
                        c.t = v;
                    }
                    map.palette = Some(pal);
                }
            }
            _ => return Err(unexpected(ip, item, what, IMAGE_KEYWORDS)),
        }
    }
    if !loaded {
        map.image = load(ip, &name, name_span, format, &dec)?;
    }
    // POV-Ray's palette filter/transmit apply only to palette images; `all` on a true-colour image
    // is added per texel (3.7's legacy behaviour), which the lookup does.
    if map.image.palette().is_some() {
        map.filter_all = 0.0;
        map.transmit_all = 0.0;
    }
    Ok(Ok(ImageBlock { map, bump_size }))
}

/// Finds and decodes an image file (once per file and decoding).
fn load(
    ip: &mut Interp<'_>,
    name: &str,
    span: Span,
    format: Format,
    dec: &Decoding,
) -> Result<Arc<ImageData>, Diag> {
    let Some(path) = ip.find_file(name, false) else {
        return Err(Diag::error(span, format!("cannot find image file \"{name}\""))
            .with_label("not found in the scene's folder or the library paths")
            .with_help("image files are searched like #include files (add folders with --include-path)"));
    };
    let key = format!("{}|{format:?}|{}", path.display(), dec.key());
    if let Some(img) = ip.scene.images.get(&key) {
        return Ok(img.clone());
    }
    let img = imagefile::load(&path, format, dec).map_err(|why| {
        Diag::error(span, format!("cannot read image file \"{name}\"")).with_label(why)
    })?;
    if img.width == 0 || img.height == 0 {
        return Err(Diag::error(span, format!("image file \"{name}\" is empty"))
            .with_label("the image has no pixels"));
    }
    let img = Arc::new(img);
    ip.scene.images.insert(key, img.clone());
    Ok(img)
}

#[cfg(test)]
mod tests {
    use crate::desc::{PatternKind, PigmentKind, Shape, Texels};
    use crate::diagnostics::SourceMap;
    use crate::eval::{EvalOptions, EvalOutput, evaluate};

    fn images() -> String {
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/images/").to_string()
    }

    fn run(src: &str) -> (EvalOutput, SourceMap) {
        let mut sources = SourceMap::new();
        let id = sources.add("test.pov", src);
        let options = EvalOptions {
            debug_to_stderr: false,
            ..EvalOptions::default()
        };
        let out = evaluate(&mut sources, id, &options);
        (out, sources)
    }

    fn image_of(out: &EvalOutput) -> std::sync::Arc<crate::desc::ImageMap> {
        let desc = out.scene.as_ref().expect("a scene");
        let obj = &desc.objects[0];
        assert!(matches!(obj.shape, Shape::Sphere { .. }));
        let tex = obj.texture.as_ref().expect("a texture");
        let crate::desc::TextureLayer::Plain(p) = &tex.layers[0] else {
            panic!("a plain layer");
        };
        let PigmentKind::Image(pat) = &p.pigment.kind else {
            panic!("an image pigment: {:?}", p.pigment.kind);
        };
        let PatternKind::Image(im) = &pat.kind else {
            panic!("an image pattern");
        };
        im.clone()
    }

    #[test]
    fn missing_image_points_at_the_file_name() {
        let src = "#version 3.7;\nsphere { 0, 1 pigment { image_map { png \"nowhere.png\" } } }\n";
        let (out, _) = run(src);
        let d = out
            .diagnostics
            .iter()
            .find(|d| d.is_error())
            .expect("an error");
        assert!(
            d.message.contains("cannot find image file"),
            "{}",
            d.message
        );
        let at = src.find("\"nowhere").unwrap();
        assert_eq!(d.span.start as usize, at, "{d:?}");
        assert_eq!(d.span.end as usize, at + "\"nowhere.png\"".len());
    }

    #[test]
    fn png_texels_are_decoded_into_linear_light() {
        let src = format!(
            "#version 3.7;\nglobal_settings {{ assumed_gamma 1 }}\nsphere {{ 0, 1 pigment {{ image_map {{ png \"{}rgb8.png\" once interpolate 2 }} }} }}\n",
            images()
        );
        let (out, _) = run(&src);
        let im = image_of(&out);
        assert_eq!((im.image.width, im.image.height), (8, 6));
        assert!(im.once);
        let Texels::Direct(t) = &im.image.texels else {
            panic!("a true-colour image");
        };
        // The top-left pixel is (0, 0, 255); pixel (3, 0) has red 109, which sRGB decodes to 0.1529.
        assert_eq!((t[0].r, t[0].b), (0.0, 1.0));
        assert!((t[3].r - 0.152_926).abs() < 1e-5, "{:?}", t[3]);
    }

    #[test]
    fn palette_entries_take_filter_and_transmit() {
        let src = format!(
            "#version 3.7;\nsphere {{ 0, 1 pigment {{ image_map {{ png \"{}palette.png\" filter 0, 0.8 transmit all 0.25 }} }} }}\n",
            images()
        );
        let (out, _) = run(&src);
        let im = image_of(&out);
        let pal = im.palette.as_ref().expect("a palette");
        assert_eq!(pal.len(), 4);
        assert_eq!((pal[0].f, pal[0].t), (0.8, 0.25));
        assert_eq!((pal[1].f, pal[1].t), (0.0, 0.25));
    }

    #[test]
    fn palette_register_out_of_range_is_an_error() {
        let src = format!(
            "#version 3.7;\nsphere {{ 0, 1 pigment {{ image_map {{ png \"{}palette.png\" filter 9, 0.5 }} }} }}\n",
            images()
        );
        let (out, _) = run(&src);
        let d = out
            .diagnostics
            .iter()
            .find(|d| d.is_error())
            .expect("an error");
        assert!(d.message.contains("out of range"), "{}", d.message);
    }

    #[test]
    fn uv_mapping_after_the_texture_is_an_error() {
        let (out, _) = run("#version 3.7;\nsphere { 0, 1 pigment { rgb 1 } uv_mapping }\n");
        let d = out
            .diagnostics
            .iter()
            .find(|d| d.is_error())
            .expect("an error");
        assert!(
            d.message
                .contains("uv_mapping must be specified before texture"),
            "{}",
            d.message
        );
    }
}
