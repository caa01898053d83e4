//! The texture gallery: every texture, pigment, material, finish, interior, colour and sky_sphere that
//! POV-Ray's standard include files declare, one object per tile, rendered by whitted and compared
//! tile by tile with POV-Ray's render.
//!
//! The list is not hard-coded: [`scan_declarations`] reads the installed include files
//! (`/usr/share/povray-3.7/include`), and the scenes in `tests/gallery/*.pov` are generated from
//! that list. The committed scenes must equal what the generator makes from the installed files (so a
//! changed include file is noticed); `WHITTED_GALLERY_WRITE=1` rewrites them. The references
//! `tests/gallery/<scene>.png` are POV-Ray's renders of those scenes under the like-with-like protocol
//! (4x size, no anti-aliasing, box-filtered down): `tools/make_gallery_refs.sh`.
//!
//! Every tile must be within FLIP 0.03 of POV-Ray's, except the tiles listed in
//! `tests/gallery/known_gaps.txt` with the reason (a feature whitted does not have yet); those are
//! reported as PENDING, and the test fails when one of them starts passing, so the list stays true.
//!
//! - `cargo test --test gallery -- --nocapture` prints the per-tile table.
//! - `WHITTED_GALLERY=metals,woods` runs only those scenes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

use whitted::compare::flip;
use whitted::compare::image::{self, Image};
use whitted::compare::protocol::{self, POVRAY_INCLUDE_DIR, RenderRequest, Renderer};

/// FLIP mean every tile must reach.
const MAX_TILE_FLIP: f64 = 0.03;
/// Compared tile size in pixels (renders are 4x this).
const TILE: u32 = 32;
/// Tiles per row of a grid scene.
const COLUMNS: u32 = 10;
/// Compared size of a sky_sphere scene (one tile).
const SKY_TILE: u32 = 48;

/// What a declaration is, by the keyword after `=`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Kind {
    Texture,
    Pigment,
    Material,
    Finish,
    Interior,
    Color,
    SkySphere,
}

impl Kind {
    fn keyword(word: &str) -> Option<Kind> {
        Some(match word {
            "texture" => Kind::Texture,
            "pigment" => Kind::Pigment,
            "material" => Kind::Material,
            "finish" => Kind::Finish,
            "interior" => Kind::Interior,
            "color" | "colour" => Kind::Color,
            "sky_sphere" => Kind::SkySphere,
            _ => return None,
        })
    }
}

/// A declared name and its kind.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Declaration {
    name: String,
    kind: Kind,
}

/// One include file of the gallery and the kinds of its declarations that get a tile.
///
/// The rule: the kinds a user applies to an object. Where a file declares textures, its pigments,
/// finishes and colours are mostly the parts those textures are built from, so only the files that
/// offer them to users directly (textures.inc's pigments and materials, glass.inc's finishes,
/// interiors and colours, skies.inc's pigments and sky_spheres) get tiles for them.
struct Source {
    file: &'static str,
    kinds: &'static [Kind],
}

const SOURCES: &[Source] = &[
    Source {
        file: "textures.inc",
        kinds: &[Kind::Texture, Kind::Pigment, Kind::Material],
    },
    Source {
        file: "woods.inc",
        kinds: &[Kind::Texture],
    },
    Source {
        file: "stones.inc",
        kinds: &[Kind::Texture],
    },
    Source {
        file: "metals.inc",
        kinds: &[Kind::Texture],
    },
    Source {
        file: "golds.inc",
        kinds: &[Kind::Texture],
    },
    Source {
        file: "glass.inc",
        kinds: &[Kind::Finish, Kind::Interior, Kind::Color],
    },
    Source {
        file: "skies.inc",
        kinds: &[Kind::Texture, Kind::Pigment, Kind::SkySphere],
    },
];

/// The text with comments blanked out (strings kept), so `#declare` inside a comment is not seen.
fn strip_comments(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i..].starts_with(b"//") {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
        } else if bytes[i..].starts_with(b"/*") {
            i += 2;
            while i < bytes.len() && !bytes[i..].starts_with(b"*/") {
                i += 1;
            }
            i = (i + 2).min(bytes.len());
            out.push(' ');
        } else if bytes[i] == b'"' {
            let start = i;
            i += 1;
            while i < bytes.len() && bytes[i] != b'"' {
                i += 1;
            }
            i = (i + 1).min(bytes.len());
            out.push_str(&String::from_utf8_lossy(&bytes[start..i]));
        } else {
            // Copy one (possibly multi-byte) character.
            let len = utf8_len(bytes[i]);
            out.push_str(&String::from_utf8_lossy(
                &bytes[i..(i + len).min(bytes.len())],
            ));
            i += len;
        }
    }
    out
}

fn utf8_len(first: u8) -> usize {
    match first {
        0xF0..=0xFF => 4,
        0xE0..=0xEF => 3,
        0xC0..=0xDF => 2,
        _ => 1,
    }
}

/// Splits into identifier-ish words, `#`-directives, string literals and single punctuation marks.
fn tokens(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c == '"' {
            let start = i;
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += 1;
            }
            i = (i + 1).min(chars.len());
            out.push(chars[start..i].iter().collect());
        } else if c == '#' || c.is_alphanumeric() || c == '_' {
            let start = i;
            i += 1;
            if c == '#' {
                while i < chars.len() && chars[i].is_whitespace() {
                    i += 1;
                }
            }
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(
                chars[start..i]
                    .iter()
                    .filter(|c| !c.is_whitespace())
                    .collect(),
            );
        } else {
            out.push(c.to_string());
            i += 1;
        }
    }
    out
}

/// The `#declare NAME = keyword` declarations at the top level of an include file (not inside a
/// `#macro`), in file order. A file that declares nothing of its own but includes others (stones.inc
/// includes stones1.inc and stones2.inc) stands for the declarations of those.
fn scan_declarations(dir: &Path, file: &str) -> Result<Vec<Declaration>, String> {
    let path = dir.join(file);
    let raw = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let text = strip_comments(&String::from_utf8_lossy(&raw));
    let tokens = tokens(&text);
    let mut declarations = Vec::new();
    let mut includes = Vec::new();
    // Directive nesting, with whether each level is a macro body.
    let mut blocks: Vec<bool> = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        match tokens[i].as_str() {
            "#if" | "#ifdef" | "#ifndef" | "#while" | "#switch" | "#for" => blocks.push(false),
            "#macro" => blocks.push(true),
            "#end" => {
                blocks.pop();
            }
            "#include" => {
                if let Some(name) = tokens.get(i + 1) {
                    includes.push(name.trim_matches('"').to_string());
                }
            }
            "#declare" if !blocks.iter().any(|&m| m) => {
                if let (Some(name), Some(eq), Some(word)) =
                    (tokens.get(i + 1), tokens.get(i + 2), tokens.get(i + 3))
                    && eq == "="
                    && let Some(kind) = Kind::keyword(word)
                {
                    declarations.push(Declaration {
                        name: name.clone(),
                        kind,
                    });
                }
            }
            _ => {}
        }
        i += 1;
    }
    if declarations.is_empty() {
        for name in includes {
            declarations.extend(scan_declarations(dir, &name)?);
        }
    }
    Ok(declarations)
}

/// One generated scene: its file stem, its grid and the name of each tile (row-major).
#[derive(Debug, Clone)]
struct Scene {
    stem: String,
    columns: u32,
    rows: u32,
    tile: u32,
    tiles: Vec<String>,
    text: String,
}

const HEADER: &str = "// Generated by tests/gallery.rs from POV-Ray's installed include files (do not edit:\n\
// WHITTED_GALLERY_WRITE=1 cargo test --test gallery rewrites it).\n#version 3.7;\n\
global_settings { assumed_gamma 1.0 max_trace_level 10 }\n";

/// The lights and surroundings shared by the grid scenes: a light above left, a sky to reflect and a
/// chequered wall behind the objects to see refraction through glass.
const STAGE: &str = "light_source { <-30, 40, -50> color rgb 1 }\n\
sky_sphere { pigment { gradient y color_map { [0 rgb <0.85, 0.8, 0.7>] [1 rgb <0.25, 0.45, 0.85>] } } }\n\
plane { z, 2.5 pigment { checker color rgb 0.85 color rgb 0.25 scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }\n";

/// How a tile applies a declaration to its sphere.
fn apply(file: &str, d: &Declaration) -> String {
    let n = &d.name;
    match d.kind {
        Kind::Texture => format!("texture {{ {n} }}"),
        Kind::Pigment => format!("pigment {{ {n} }}"),
        Kind::Material => format!("material {{ {n} }}"),
        // glass.inc's parts, each combined with plain glass for the other two.
        Kind::Finish => format!(
            "material {{ texture {{ pigment {{ color Col_Glass_Clear }} finish {{ {n} }} }} interior {{ I_Glass1 }} }}"
        ),
        Kind::Interior => format!(
            "material {{ texture {{ pigment {{ color Col_Glass_Bluish }} finish {{ F_Glass5 }} }} interior {{ {n} }} }}"
        ),
        Kind::Color if file == "glass.inc" => format!(
            "material {{ texture {{ pigment {{ color {n} }} finish {{ F_Glass5 }} }} interior {{ I_Glass1 }} }}"
        ),
        Kind::Color => format!("pigment {{ color {n} }}"),
        Kind::SkySphere => unreachable!("sky_spheres get scenes of their own"),
    }
}

fn scene_stem(file: &str) -> String {
    file.trim_end_matches(".inc").to_string()
}

/// The scenes of one include file: one grid of spheres, plus one scene per sky_sphere (an
/// orthographic view of a sky_sphere is one colour, so those get a perspective camera each).
fn generate(file: &str, declarations: &[Declaration]) -> Vec<Scene> {
    // Several of these files use colors.inc's names without including it (as POV-Ray's own
    // scenes do, they expect it first).
    let include = format!("#include \"colors.inc\"\n#include \"{file}\"\n");
    let mut scenes = Vec::new();
    let grid: Vec<&Declaration> = declarations
        .iter()
        .filter(|d| d.kind != Kind::SkySphere)
        .collect();
    if !grid.is_empty() {
        let columns = COLUMNS.min(grid.len() as u32);
        let rows = (grid.len() as u32).div_ceil(columns);
        let (w, h) = (2 * columns, 2 * rows);
        let mut text = String::from(HEADER);
        text.push_str(&include);
        text.push_str(&format!(
            "camera {{ orthographic location <{cx}, {cy}, -10> look_at <{cx}, {cy}, 0> right x * {w} up y * {h} }}\n",
            cx = columns,
            cy = -(rows as i64),
        ));
        text.push_str(STAGE);
        for (index, d) in grid.iter().enumerate() {
            let (c, r) = (index as u32 % columns, index as u32 / columns);
            text.push_str(&format!(
                "sphere {{ <{}, {}, 0>, 0.9 {} }} // {}\n",
                2 * c + 1,
                -(2 * r as i64 + 1),
                apply(file, d),
                d.name
            ));
        }
        scenes.push(Scene {
            stem: scene_stem(file),
            columns,
            rows,
            tile: TILE,
            tiles: grid.iter().map(|d| d.name.clone()).collect(),
            text,
        });
    }
    for d in declarations.iter().filter(|d| d.kind == Kind::SkySphere) {
        let mut text = String::from(HEADER);
        text.push_str(&include);
        text.push_str("camera { location <0, 0, 0> look_at <0, 0.4, 1> angle 100 }\n");
        text.push_str(&format!("sky_sphere {{ {} }}\n", d.name));
        scenes.push(Scene {
            stem: format!("{}_{}", scene_stem(file), d.name),
            columns: 1,
            rows: 1,
            tile: SKY_TILE,
            tiles: vec![d.name.clone()],
            text,
        });
    }
    scenes
}

fn gallery_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/gallery")
}

fn artifacts() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"))
        .join("gallery")
}

/// All scenes, generated from the installed include files; `None` (with a message) when absent.
fn all_scenes() -> Option<Vec<Scene>> {
    let dir = Path::new(POVRAY_INCLUDE_DIR);
    if !dir.is_dir() {
        println!("SKIPPED: POV-Ray's include files are not installed at {POVRAY_INCLUDE_DIR}");
        return None;
    }
    let mut scenes = Vec::new();
    for source in SOURCES {
        let declarations: Vec<Declaration> = scan_declarations(dir, source.file)
            .unwrap_or_else(|e| panic!("{e}"))
            .into_iter()
            .filter(|d| source.kinds.contains(&d.kind))
            .collect();
        assert!(
            !declarations.is_empty(),
            "{} declares none of {:?}",
            source.file,
            source.kinds
        );
        scenes.extend(generate(source.file, &declarations));
    }
    let selected = std::env::var("WHITTED_GALLERY").unwrap_or_default();
    let selected: Vec<&str> = selected
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if !selected.is_empty() {
        scenes.retain(|s| {
            selected
                .iter()
                .any(|n| s.stem == *n || s.stem.starts_with(&format!("{n}_")))
        });
    }
    Some(scenes)
}

/// Checks (or with `WHITTED_GALLERY_WRITE=1` rewrites) the committed scene file.
fn committed_scene(scene: &Scene) -> Result<PathBuf, String> {
    let path = gallery_dir().join(format!("{}.pov", scene.stem));
    let write = std::env::var("WHITTED_GALLERY_WRITE").is_ok_and(|v| !v.is_empty() && v != "0");
    let current = std::fs::read_to_string(&path).unwrap_or_default();
    if current != scene.text {
        if write {
            std::fs::create_dir_all(gallery_dir()).map_err(|e| e.to_string())?;
            std::fs::write(&path, &scene.text).map_err(|e| format!("{}: {e}", path.display()))?;
        } else {
            return Err(format!(
                "{} differs from what the installed include files give (new or changed \
                 declarations?): rewrite with WHITTED_GALLERY_WRITE=1 and re-render the \
                 reference with tools/make_gallery_refs.sh",
                path.display()
            ));
        }
    }
    Ok(path)
}

fn request(scene: &Scene, path: &Path) -> RenderRequest {
    let mut request = RenderRequest::new(path, scene.columns * scene.tile, scene.rows * scene.tile);
    request
        .include_paths
        .push(PathBuf::from(POVRAY_INCLUDE_DIR));
    request.timeout = Some(Duration::from_secs(1200));
    // A feature whitted lacks leaves its tiles wrong (listed in known_gaps.txt), not the scene.
    request.whitted_args.push("--allow-unsupported".to_string());
    request
}

fn crop(image: &Image, x0: u32, y0: u32, size: u32) -> Image {
    Image::from_fn(size, size, |x, y| image.get(x0 + x, y0 + y))
}

/// `tests/gallery/known_gaps.txt`: `tile-name reason...` lines, `#` comments.
fn known_gaps() -> BTreeMap<String, String> {
    let path = gallery_dir().join("known_gaps.txt");
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| match l.split_once(char::is_whitespace) {
            Some((name, why)) => (name.to_string(), why.trim().to_string()),
            None => (l.to_string(), String::new()),
        })
        .collect()
}

#[test]
fn scanner_sees_declarations_outside_comments_and_macros() {
    let dir = std::env::temp_dir().join(format!("whitted-gallery-scan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("a.inc"),
        "// #declare C1 = texture { }\n/* #declare C2 = pigment { } */\n#ifndef(X)\n\
         #declare T = texture { pigment { rgb 1 } }\n#macro M()\n#declare L = pigment { rgb 1 }\n#end\n\
         #declare  P =\n  pigment { \"//\" }\n#declare N = 3;\n#declare S = sky_sphere { }\n#end\n",
    )
    .unwrap();
    std::fs::write(dir.join("b.inc"), "#include \"a.inc\"\n").unwrap();
    let found = |file| {
        scan_declarations(&dir, file)
            .unwrap()
            .into_iter()
            .map(|d| (d.name, d.kind))
            .collect::<Vec<_>>()
    };
    let expected = vec![
        ("T".to_string(), Kind::Texture),
        ("P".to_string(), Kind::Pigment),
        ("S".to_string(), Kind::SkySphere),
    ];
    assert_eq!(found("a.inc"), expected);
    assert_eq!(found("b.inc"), expected);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn gallery_tiles_match_povray() {
    let Some(scenes) = all_scenes() else {
        return;
    };
    let whitted = PathBuf::from(env!("CARGO_BIN_EXE_whitted"));
    let gaps = known_gaps();
    let mut failures = Vec::new();
    let (mut passed, mut pending, mut total) = (0, 0, 0);
    for scene in &scenes {
        let path = match committed_scene(scene) {
            Ok(p) => p,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        let reference_path = gallery_dir().join(format!("{}.png", scene.stem));
        let reference = match image::load(&reference_path) {
            Ok(r) => r,
            Err(e) => {
                failures.push(format!("{e} (render it with tools/make_gallery_refs.sh)"));
                continue;
            }
        };
        let dir = artifacts();
        std::fs::create_dir_all(&dir).unwrap();
        let full = dir.join(format!("{}-4x.png", scene.stem));
        let started = std::time::Instant::now();
        let rendered = protocol::render_or_fail(
            &Renderer::Whitted(whitted.clone()),
            &request(scene, &path),
            &full,
        );
        let _ = std::fs::remove_file(&full);
        let actual = match rendered {
            Ok((image, _)) => image,
            Err(e) => {
                failures.push(format!("{}: {e}", scene.stem));
                continue;
            }
        };
        if (actual.width, actual.height) != (reference.width, reference.height) {
            failures.push(format!(
                "{}: image size differs from the reference",
                scene.stem
            ));
            continue;
        }
        println!(
            "gallery {} ({} tiles, whitted {:.1} s)",
            scene.stem,
            scene.tiles.len(),
            started.elapsed().as_secs_f64()
        );
        let mut failed_here = false;
        for (index, name) in scene.tiles.iter().enumerate() {
            total += 1;
            let (c, r) = (index as u32 % scene.columns, index as u32 / scene.columns);
            let (x0, y0) = (c * scene.tile, r * scene.tile);
            let map = flip::flip(
                &crop(&reference, x0, y0, scene.tile),
                &crop(&actual, x0, y0, scene.tile),
            )
            .expect("equal tile sizes");
            let mean = map.stats().mean;
            let ok = mean <= MAX_TILE_FLIP;
            let verdict = match (ok, gaps.get(name)) {
                (true, None) => {
                    passed += 1;
                    "ok".to_string()
                }
                (false, Some(why)) => {
                    pending += 1;
                    format!("PENDING: {why}")
                }
                (true, Some(_)) => {
                    failures.push(format!(
                        "{}/{name}: now passes (FLIP {mean:.4}): remove it from known_gaps.txt",
                        scene.stem
                    ));
                    "now passes".to_string()
                }
                (false, None) => {
                    failed_here = true;
                    failures.push(format!(
                        "{}/{name}: FLIP {mean:.4} > {MAX_TILE_FLIP}",
                        scene.stem
                    ));
                    "FAILED".to_string()
                }
            };
            println!("  {:<24} {mean:.4}  {verdict}", name);
        }
        if failed_here {
            actual
                .save_rgb8(&dir.join(format!("{}-actual.png", scene.stem)))
                .unwrap();
            if let Some(map) = flip::flip(&reference, &actual) {
                image::save(
                    &map.heatmap(),
                    &dir.join(format!("{}-heatmap.png", scene.stem)),
                )
                .unwrap();
            }
        }
    }
    println!(
        "gallery: {total} tiles, {passed} ok, {pending} pending (known gaps), {} failed; images of \
         failing scenes in {}",
        failures.len(),
        artifacts().display()
    );
    assert!(
        failures.is_empty(),
        "gallery failures:\n{}",
        failures.join("\n")
    );
}

/// Renders the references with POV-Ray (run by tools/make_gallery_refs.sh).
#[test]
#[ignore = "writes reference images; run through tools/make_gallery_refs.sh"]
fn make_gallery_references() {
    let Some(scenes) = all_scenes() else {
        return;
    };
    let Some(povray) = protocol::find_povray(
        std::env::var_os("POVRAY")
            .filter(|p| !p.is_empty())
            .map(PathBuf::from)
            .as_deref(),
    ) else {
        println!("SKIPPED: povray not installed");
        return;
    };
    let work = artifacts().join("povray-work");
    std::fs::create_dir_all(&work).unwrap();
    for scene in &scenes {
        let path = committed_scene(scene).unwrap_or_else(|e| panic!("{e}"));
        let full = work.join(format!("{}-povray-4x.png", scene.stem));
        let (image, _) = protocol::render_or_fail(
            &Renderer::Povray(povray.clone()),
            &request(scene, &path),
            &full,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", scene.stem));
        let _ = std::fs::remove_file(&full);
        let out = gallery_dir().join(format!("{}.png", scene.stem));
        image.save_rgb8(&out).unwrap();
        println!(
            "{}: wrote {} ({}x{})",
            scene.stem,
            out.display(),
            image.width,
            image.height
        );
    }
}
