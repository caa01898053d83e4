//! Rendering stress scenes written as SDL text: in-process with whitted (the same pipeline as
//! `whitted render`) and, when it is installed, with POV-Ray, both to linear RGB.

use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::compare::process::run_with_timeout;
use crate::diagnostics::{SourceMap, has_errors};
use crate::eval::EvalOptions;
use crate::lower::LowerOptions;
use crate::render::{RenderOptions, Scene};

/// A rendered image: linear RGB, row-major from the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Linear {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<[f32; 3]>,
}

impl Linear {
    /// Display-encoded (sRGB) for FLIP.
    pub fn encoded(&self) -> crate::compare::Image {
        let e = crate::compare::srgb::encode;
        crate::compare::Image {
            width: self.width,
            height: self.height,
            pixels: self
                .pixels
                .iter()
                .map(|p| [e(p[0]), e(p[1]), e(p[2])])
                .collect(),
        }
    }

    /// Non-finite channel values.
    pub fn nan_count(&self) -> usize {
        self.pixels
            .iter()
            .flatten()
            .filter(|v| !v.is_finite())
            .count()
    }
}

/// FLIP mean of `test` against `reference` (`None` when the sizes differ).
pub fn flip_mean(reference: &Linear, test: &Linear) -> Option<f64> {
    crate::compare::flip::flip(&reference.encoded(), &test.encoded()).map(|m| m.stats().mean)
}

/// Parses, evaluates and lowers SDL text (the first error as a message).
pub fn scene_of(text: &str, width: u32, height: u32) -> Result<Scene, String> {
    let mut sources = SourceMap::new();
    let id = sources.add(PathBuf::from("stress.pov"), text);
    let options = EvalOptions {
        image_width: width,
        image_height: height,
        debug_to_stderr: false,
        ..EvalOptions::default()
    };
    let out = crate::eval::evaluate(&mut sources, id, &options);
    let first_error = |d: &crate::diagnostics::Diagnostics| {
        d.iter()
            .find(|d| d.is_error())
            .map(|d| d.message.clone())
            .unwrap_or_default()
    };
    if has_errors(&out.diagnostics) {
        return Err(first_error(&out.diagnostics));
    }
    let desc = out.scene.ok_or("no scene")?;
    let (scene, diags) = crate::lower::lower(&desc, &LowerOptions::default());
    if has_errors(&diags) {
        return Err(first_error(&diags));
    }
    scene.ok_or_else(|| "no render scene".to_string())
}

/// Renders a lowered scene without anti-aliasing (all threads; the image does not depend on them).
pub fn render_scene(scene: &Scene, width: u32, height: u32) -> Linear {
    let image = crate::render::render(scene, &RenderOptions::new(width, height));
    Linear {
        width,
        height,
        pixels: image.pixels.iter().map(|p| [p[0], p[1], p[2]]).collect(),
    }
}

/// Renders SDL text with whitted.
pub fn whitted(text: &str, width: u32, height: u32) -> Result<Linear, String> {
    Ok(render_scene(&scene_of(text, width, height)?, width, height))
}

/// Renders SDL text with POV-Ray into `dir` (scene `name.pov`, 16-bit linear PNG), without
/// anti-aliasing. The scene must say `assumed_gamma 1`.
pub fn povray(
    program: &Path,
    dir: &Path,
    name: &str,
    text: &str,
    width: u32,
    height: u32,
) -> Result<Linear, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let scene = dir.join(format!("{name}.pov"));
    let out = dir.join(format!("{name}.png"));
    std::fs::write(&scene, text).map_err(|e| format!("{}: {e}", scene.display()))?;
    let mut cmd = std::process::Command::new(program);
    cmd.arg(format!("+I{}", scene.display()))
        .arg(format!("+O{}", out.display()))
        .arg(format!("+W{width}"))
        .arg(format!("+H{height}"))
        .args(["-D", "-GA", "-A", "+FN16", "File_Gamma=1.0"]);
    let run = run_with_timeout(&mut cmd, Some(Duration::from_secs(600)))
        .map_err(|e| format!("cannot start {}: {e}", program.display()))?;
    if !run.success() {
        let tail: String = run
            .stderr
            .lines()
            .rev()
            .take(3)
            .collect::<Vec<_>>()
            .join(" / ");
        return Err(format!("POV-Ray failed on {name}: {tail}"));
    }
    let img = ::image::open(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let rgb = img.to_rgb32f();
    let (w, h) = rgb.dimensions();
    Ok(Linear {
        width: w,
        height: h,
        pixels: rgb.pixels().map(|p| [p[0], p[1], p[2]]).collect(),
    })
}
