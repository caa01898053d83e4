//! Golden-image cases: `tests/golden/<name>/{scene.pov, case.toml, reference.png}`, checked by
//! rendering the scene with whitted under the like-with-like protocol and comparing with FLIP.
//!
//! `case.toml` holds simple `key = value` lines (a subset of TOML):
//!
//! ```toml
//! width = 64            # compared size (renders are 4x this, box-filtered down)
//! height = 48
//! max_flip = 0.02       # the FLIP mean must not exceed this
//! source = "povray"     # where reference.png comes from: "povray" (tools/make_golden_refs.sh)
//!                       # or "whitted" (blessed with WHITTED_BLESS=1)
//! pending = true        # optional: report the result, never fail (for features not landed yet)
//! ```

use std::path::{Path, PathBuf};

use super::CompareError;
use super::flip::{self, FlipStats};
use super::image::{self, Image};
use super::protocol::{self, POVRAY_INCLUDE_DIR, RenderRequest, Renderer};

/// Where a case's reference image comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReferenceSource {
    /// Rendered by POV-Ray under the protocol (tools/make_golden_refs.sh).
    Povray,
    /// whitted's own earlier output, re-blessed after intended changes.
    Whitted,
}

/// One golden case.
#[derive(Debug, Clone, PartialEq)]
pub struct GoldenCase {
    pub name: String,
    pub dir: PathBuf,
    pub width: u32,
    pub height: u32,
    pub max_flip: f64,
    pub source: ReferenceSource,
    pub pending: bool,
}

impl GoldenCase {
    /// `<dir>/scene.pov`.
    pub fn scene(&self) -> PathBuf {
        self.dir.join("scene.pov")
    }

    /// `<dir>/reference.png`.
    pub fn reference(&self) -> PathBuf {
        self.dir.join("reference.png")
    }

    /// The protocol request for this case (POV-Ray's include folder on the library path).
    pub fn request(&self) -> RenderRequest {
        let mut request = RenderRequest::new(self.scene(), self.width, self.height);
        if Path::new(POVRAY_INCLUDE_DIR).is_dir() {
            request
                .include_paths
                .push(PathBuf::from(POVRAY_INCLUDE_DIR));
        }
        request.timeout = Some(std::time::Duration::from_secs(300));
        request
    }
}

/// Parses a `case.toml` text (see the module docs) for the case `name` in `dir`.
pub fn parse_case(name: &str, dir: &Path, text: &str) -> Result<GoldenCase, String> {
    let mut case = GoldenCase {
        name: name.to_string(),
        dir: dir.to_path_buf(),
        width: 0,
        height: 0,
        max_flip: 0.02,
        source: ReferenceSource::Whitted,
        pending: false,
    };
    for (number, raw) in text.lines().enumerate() {
        let line = strip_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        let at = |msg: String| format!("case.toml line {}: {msg}", number + 1);
        let (key, value) = line
            .split_once('=')
            .ok_or_else(|| at("expected `key = value`".into()))?;
        let (key, value) = (key.trim(), value.trim());
        let number_value = || {
            value
                .parse::<f64>()
                .map_err(|_| at(format!("`{key}` needs a number")))
        };
        let size = || {
            value
                .parse::<u32>()
                .ok()
                .filter(|&v| v > 0)
                .ok_or_else(|| at(format!("`{key}` needs a positive whole number")))
        };
        match key {
            "width" => case.width = size()?,
            "height" => case.height = size()?,
            "max_flip" => case.max_flip = number_value()?,
            "pending" => {
                case.pending = match value {
                    "true" => true,
                    "false" => false,
                    _ => return Err(at("`pending` is true or false".into())),
                }
            }
            "source" => {
                case.source = match value.trim_matches('"') {
                    "povray" => ReferenceSource::Povray,
                    "whitted" => ReferenceSource::Whitted,
                    other => {
                        return Err(at(format!("unknown source `{other}` (povray or whitted)")));
                    }
                }
            }
            other => return Err(at(format!("unknown key `{other}`"))),
        }
    }
    if case.width == 0 || case.height == 0 {
        return Err("case.toml needs `width` and `height`".to_string());
    }
    Ok(case)
}

/// The line without a `#` comment (outside a quoted string).
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => quoted = !quoted,
            '#' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

/// Every case under `root` (one folder each, with a `case.toml`), sorted by name.
pub fn load_cases(root: &Path) -> Result<Vec<GoldenCase>, String> {
    let entries = std::fs::read_dir(root).map_err(|e| format!("{}: {e}", root.display()))?;
    let mut cases = Vec::new();
    for entry in entries.flatten() {
        let dir = entry.path();
        let file = dir.join("case.toml");
        if !file.is_file() {
            continue;
        }
        let name = entry.file_name().to_string_lossy().into_owned();
        let text =
            std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        cases.push(parse_case(&name, &dir, &text).map_err(|e| format!("{name}: {e}"))?);
    }
    cases.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(cases)
}

/// How one case went.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// FLIP within the tolerance.
    Pass(FlipStats),
    /// Above the tolerance, or no image; the message says why and where the artifacts are.
    Fail(String),
    /// A pending case: what would have happened (never fails the suite).
    Pending(String),
    /// The reference was (re)written from whitted's image.
    Blessed,
}

/// Checks one case: renders with `whitted` under the protocol, compares with the reference, and on
/// failure writes `actual.png`, `heatmap.png` and `reference.png` to `artifacts/<name>/`.
///
/// With `bless` (and a whitted-sourced case) the rendered image becomes the new reference instead.
pub fn check_case(case: &GoldenCase, whitted: &Path, artifacts: &Path, bless: bool) -> Verdict {
    let outcome = run_case(
        case,
        whitted,
        artifacts,
        bless && case.source == ReferenceSource::Whitted,
    );
    match (outcome, case.pending) {
        (Ok(Some(stats)), false) if stats.mean <= case.max_flip => Verdict::Pass(stats),
        (Ok(Some(stats)), true) if stats.mean <= case.max_flip => Verdict::Pending(format!(
            "now passes (FLIP mean {:.4} <= {}): remove `pending = true`",
            stats.mean, case.max_flip
        )),
        (Ok(Some(stats)), pending) => {
            let dir = artifacts.join(&case.name);
            let message = format!(
                "FLIP mean {:.4} > {} (p95 {:.4}, max {:.4}); actual image and heat-map in {}",
                stats.mean,
                case.max_flip,
                stats.p95,
                stats.max,
                dir.display()
            );
            if pending {
                Verdict::Pending(message)
            } else {
                Verdict::Fail(message)
            }
        }
        (Ok(None), _) => Verdict::Blessed,
        (Err(message), true) => Verdict::Pending(message),
        (Err(message), false) => Verdict::Fail(message),
    }
}

/// Renders and compares; `Ok(None)` when blessed.
fn run_case(
    case: &GoldenCase,
    whitted: &Path,
    artifacts: &Path,
    bless: bool,
) -> Result<Option<FlipStats>, String> {
    let dir = artifacts.join(&case.name);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let full = dir.join("actual-4x.png");
    let rendered = protocol::render_or_fail(
        &Renderer::Whitted(whitted.to_path_buf()),
        &case.request(),
        &full,
    );
    let _ = std::fs::remove_file(&full);
    let (actual, _) = rendered.map_err(|e| e.to_string())?;
    if bless {
        actual
            .save_rgb8(&case.reference())
            .map_err(|e| e.to_string())?;
        return Ok(None);
    }
    let reference = image::load(&case.reference()).map_err(|e| {
        format!("{e} (render it with tools/make_golden_refs.sh, or bless with WHITTED_BLESS=1)")
    })?;
    let map = flip::flip(&reference, &actual).ok_or_else(|| {
        format!(
            "whitted's image is {}x{}, the reference {}x{}",
            actual.width, actual.height, reference.width, reference.height
        )
    })?;
    let stats = map.stats();
    if stats.mean > case.max_flip {
        let write = || -> Result<(), CompareError> {
            actual.save_rgb8(&dir.join("actual.png"))?;
            image::save(&map.heatmap(), &dir.join("heatmap.png"))?;
            reference.save_rgb8(&dir.join("reference.png"))
        };
        write().map_err(|e| e.to_string())?;
    }
    Ok(Some(stats))
}

/// Renders a case's reference with POV-Ray under the protocol and writes it as `reference.png`.
pub fn make_povray_reference(
    case: &GoldenCase,
    povray: &Path,
    work: &Path,
) -> Result<Image, CompareError> {
    std::fs::create_dir_all(work).map_err(|source| CompareError::Io {
        path: work.to_path_buf(),
        source,
    })?;
    let full = work.join(format!("{}-povray-4x.png", case.name));
    let (image, _) = protocol::render_or_fail(
        &Renderer::Povray(povray.to_path_buf()),
        &case.request(),
        &full,
    )?;
    let _ = std::fs::remove_file(&full);
    image.save_rgb8(&case.reference())?;
    Ok(image)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_case_files() {
        let text = "# sphere\nwidth = 64\nheight = 48 # small\nmax_flip = 0.03\nsource = \"povray\"\npending = true\n";
        let case = parse_case("s", Path::new("/g/s"), text).unwrap();
        assert_eq!((case.width, case.height), (64, 48));
        assert_eq!(case.max_flip, 0.03);
        assert_eq!(case.source, ReferenceSource::Povray);
        assert!(case.pending);
        assert_eq!(case.scene(), Path::new("/g/s/scene.pov"));
        let defaults = parse_case("t", Path::new("t"), "width=8\nheight=8").unwrap();
        assert_eq!(
            (defaults.max_flip, defaults.source, defaults.pending),
            (0.02, ReferenceSource::Whitted, false)
        );
    }

    #[test]
    fn rejects_bad_case_files() {
        let err = |t: &str| parse_case("x", Path::new("x"), t).unwrap_err();
        assert_eq!(
            err("width = 8\nheigth = 8"),
            "case.toml line 2: unknown key `heigth`"
        );
        assert_eq!(
            err("width = -1"),
            "case.toml line 1: `width` needs a positive whole number"
        );
        assert_eq!(err("width = 8"), "case.toml needs `width` and `height`");
        assert!(err("width 8").contains("expected `key = value`"));
        assert!(err("width=8\nheight=8\nsource=\"blender\"").contains("unknown source"));
    }

    #[test]
    fn failing_render_fails_unless_pending() {
        let dir = std::env::temp_dir().join(format!("whitted-golden-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("case")).unwrap();
        let mut case = parse_case("case", &dir.join("case"), "width=4\nheight=4").unwrap();
        let whitted = Path::new("/bin/false");
        match check_case(&case, whitted, &dir.join("artifacts"), false) {
            Verdict::Fail(message) => assert!(message.contains("exit status 1"), "{message}"),
            other => panic!("{other:?}"),
        }
        case.pending = true;
        assert!(matches!(
            check_case(&case, whitted, &dir.join("artifacts"), false),
            Verdict::Pending(_)
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A fake `whitted render` writing a flat image of the grey level in `$WHITTED_FAKE_GREY`.
    #[cfg(unix)]
    fn fake_whitted(dir: &Path, grey: &str) -> PathBuf {
        use std::os::unix::fs::PermissionsExt;
        let image = Image::filled(16, 12, [grey.parse().unwrap(); 3]);
        let prepared = dir.join(format!("prepared-{grey}.png"));
        image.save_rgb16(&prepared).unwrap();
        let script = dir.join(format!("fake-whitted-{grey}"));
        let body = format!(
            "#!/bin/sh\nwhile [ $# -gt 0 ]; do [ \"$1\" = --output ] && cp {} \"$2\"; shift; done\n",
            prepared.display()
        );
        std::fs::write(&script, body).unwrap();
        std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755)).unwrap();
        script
    }

    #[cfg(unix)]
    #[test]
    fn bless_pass_and_fail_with_artifacts() {
        let dir = std::env::temp_dir().join(format!("whitted-golden-fake-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("case")).unwrap();
        let case = parse_case(
            "case",
            &dir.join("case"),
            "width=4\nheight=3\nmax_flip=0.02",
        )
        .unwrap();
        let artifacts = dir.join("artifacts");
        let grey = fake_whitted(&dir, "0.5");
        // No reference yet: a failure that says how to make one.
        match check_case(&case, &grey, &artifacts, false) {
            Verdict::Fail(m) => assert!(m.contains("WHITTED_BLESS=1"), "{m}"),
            other => panic!("{other:?}"),
        }
        assert_eq!(check_case(&case, &grey, &artifacts, true), Verdict::Blessed);
        let reference = image::load(&case.reference()).unwrap();
        assert_eq!((reference.width, reference.height), (4, 3));
        assert!(
            matches!(check_case(&case, &grey, &artifacts, false), Verdict::Pass(s) if s.mean == 0.0)
        );
        // A different image fails and leaves the actual image and heat-map behind.
        let dark = fake_whitted(&dir, "0.2");
        match check_case(&case, &dark, &artifacts, false) {
            Verdict::Fail(m) => assert!(
                m.contains(&artifacts.join("case").display().to_string()),
                "{m}"
            ),
            other => panic!("{other:?}"),
        }
        for file in ["actual.png", "heatmap.png", "reference.png"] {
            assert!(artifacts.join("case").join(file).is_file(), "{file}");
        }
        // POV-Ray-sourced references are never overwritten by blessing.
        let povray_case = GoldenCase {
            source: ReferenceSource::Povray,
            ..case.clone()
        };
        assert!(matches!(
            check_case(&povray_case, &dark, &artifacts, true),
            Verdict::Fail(_)
        ));
        assert_eq!(image::load(&case.reference()).unwrap(), reference);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
