//! `whitted bench-sampling`: image error against wall time for soft shadows, depth of field and
//! both with anti-aliasing — POV-Ray across its quality settings against whitted's Sobol mode.
//!
//! For each of three scenes of our own (written to the output folder), whitted renders a
//! very-high-sample reference, and POV-Ray a second one (at 4× the size with its highest settings,
//! box-filtered down); the FLIP between the two says whether both renderers converge to the same
//! image. Then every configuration of each renderer runs as a separate process (wall time of the
//! whole run, 2 threads) writing a 16-bit PNG, and the image is compared with the references: FLIP
//! mean (display-encoded) and relMSE on linear values (`mean((x − ref)² / (ref² + 0.01))`). The
//! report is a Markdown table and an SVG plot of error against time, with the time whitted needs
//! to reach each POV-Ray configuration's error.
//!
//! The area light's axes are written as `2.5·(n−1)/n` for POV-Ray's `n × n` jittered grid (`n` a
//! power of two): POV-Ray jitters every grid position by up to half a cell, so the corner samples
//! reach half a cell past the axes and the grid covers `n/(n−1)` of them. Scaled so, every POV-Ray
//! setting samples the same 2.5 × 2.5 square uniformly and converges to the same image, which is
//! the image whitted's Sobol mode converges to (it follows POV-Ray's grid limit, see
//! `AreaLight::grid_limit_offset`). Unscaled, a 2×2 grid would light the scene from a square twice
//! as wide as an 8×8 grid's.

use std::ffi::OsString;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use clap::Args;

use crate::compare::flip::flip;
use crate::compare::image::{Image, box_downsample_linear, load};
use crate::compare::srgb;

/// Options of `whitted bench-sampling`.
#[derive(Debug, Args, Clone)]
pub struct BenchSamplingArgs {
    /// Image width.
    #[arg(long, default_value_t = 160)]
    pub width: u32,
    /// Image height.
    #[arg(long, default_value_t = 120)]
    pub height: u32,
    /// Samples per pixel of whitted's reference image.
    #[arg(long, default_value_t = 4096)]
    pub reference_samples: u32,
    /// Bigger run: 320x240 and more configurations (higher POV-Ray settings).
    #[arg(long)]
    pub big: bool,
    /// Folder for the scenes, images and the report.
    #[arg(long, default_value = "target/bench-sampling")]
    pub out: PathBuf,
    /// Run only the scenes whose name contains this.
    #[arg(long)]
    pub only: Option<String>,
    /// Runs of every configuration; the wall time reported is their median (the images of a
    /// configuration are compared from its first run).
    #[arg(long, default_value_t = 3)]
    pub repeats: u32,
}

/// One POV-Ray quality setting.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PovSetting {
    /// Area light samples per axis.
    area: u32,
    /// `blur_samples` (0: no focal blur in the setting's name).
    blur: u32,
    /// Focal blur `variance` (`None`: POV-Ray's default 1/128).
    variance: Option<f64>,
    /// `+A` threshold (`None`: `-A`).
    aa: Option<f64>,
}

const fn pov(area: u32, blur: u32, variance: Option<f64>, aa: Option<f64>) -> PovSetting {
    PovSetting {
        area,
        blur,
        variance,
        aa,
    }
}

/// One scene of the study and its quality ladders.
struct Study {
    name: &'static str,
    about: &'static str,
    /// Scene text for a POV-Ray setting (whitted renders the highest one with its own sampler,
    /// which ignores the grid sizes and blur settings; light and lens are the same).
    scene: fn(&PovSetting) -> String,
    povray: Vec<PovSetting>,
    /// POV-Ray's reference setting, rendered at [`POVRAY_REFERENCE_SCALE`] times the size.
    reference: PovSetting,
}

/// POV-Ray's reference is rendered at this many times the size and box-filtered down.
const POVRAY_REFERENCE_SCALE: u32 = 4;

/// The reference's scramble seed: different from the measured images' (0), so that its own
/// remaining noise is independent of theirs.
const REFERENCE_SEED: u32 = 7919;

const COMMON: &str = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n";

fn objects() -> &'static str {
    "plane { y, 0 pigment { checker color rgb <0.85, 0.85, 0.8> color rgb <0.25, 0.3, 0.45> } }\n\
     sphere { <-1.3, 0.8, -0.6>, 0.8 pigment { color rgb <0.9, 0.25, 0.15> } finish { specular 0.4 } }\n\
     sphere { <1.2, 0.6, 1.2>, 0.6 pigment { color rgb <0.2, 0.7, 0.3> } finish { specular 0.4 } }\n\
     box { <-0.3, 0, -2.2>, <0.3, 1.6, -1.6> rotate y*30 pigment { color rgb <0.9, 0.8, 0.3> } }\n\
     cylinder { <2.6, 0, -1.8>, <2.6, 2.2, -1.8>, 0.25 pigment { color rgb 0.9 } }\n"
}

/// Side of the square the area light's samples cover.
const LIGHT_SIZE: f64 = 2.5;

/// The area light for POV-Ray's `n × n` jittered grid, its axes shortened to `(n−1)/n` of
/// [`LIGHT_SIZE`] so that the jittered grid covers exactly `LIGHT_SIZE` (module docs).
fn area_light(n: u32) -> String {
    let n = n.max(2);
    let side = LIGHT_SIZE * f64::from(n - 1) / f64::from(n);
    format!(
        "light_source {{ <-3, 6, -4> color rgb 1 area_light <{side}, 0, 0>, <0, 0, {side}>, {n}, {n} jitter adaptive 1 }}\n\
         light_source {{ <4, 5, -6> color rgb 0.25 shadowless }}\n"
    )
}

fn camera(blur: u32, variance: Option<f64>) -> String {
    let blur = if blur > 0 {
        let variance = variance.map_or(String::new(), |v| format!(" variance {v}"));
        format!("  aperture 0.5 blur_samples {blur}{variance} focal_point <-1.3, 0.8, -0.6>\n")
    } else {
        String::new()
    };
    format!("camera {{\n  location <0, 2.2, -7>\n  look_at <0, 0.7, 0>\n  angle 40\n{blur}}}\n")
}

fn area_scene(p: &PovSetting) -> String {
    format!(
        "{COMMON}{}{}{}",
        camera(0, None),
        area_light(p.area),
        objects()
    )
}

fn focal_scene(p: &PovSetting) -> String {
    format!(
        "{COMMON}{}light_source {{ <-3, 6, -4> color rgb 1 }}\nlight_source {{ <4, 5, -6> color rgb 0.25 shadowless }}\n{}",
        camera(p.blur.max(1), p.variance),
        objects()
    )
}

fn both_scene(p: &PovSetting) -> String {
    format!(
        "{COMMON}{}{}{}",
        camera(p.blur.max(1), p.variance),
        area_light(p.area),
        objects()
    )
}

fn studies(big: bool) -> Vec<Study> {
    let mut area = vec![
        pov(2, 0, None, None),
        pov(4, 0, None, None),
        pov(8, 0, None, None),
        pov(4, 0, None, Some(0.1)),
        pov(8, 0, None, Some(0.1)),
        pov(16, 0, None, Some(0.05)),
        pov(16, 0, None, Some(0.0)),
    ];
    let mut focal = vec![
        pov(1, 7, None, None),
        pov(1, 19, None, None),
        pov(1, 37, None, None),
        pov(1, 100, None, None),
        pov(1, 300, None, None),
        pov(1, 300, Some(1e-4), None),
    ];
    let mut both = vec![
        pov(2, 7, None, None),
        pov(4, 7, None, Some(0.3)),
        pov(4, 19, None, Some(0.3)),
        pov(8, 37, None, Some(0.1)),
        pov(8, 100, Some(1e-3), Some(0.1)),
    ];
    if big {
        area.extend([pov(16, 0, None, None), pov(32, 0, None, Some(0.02))]);
        focal.push(pov(1, 1000, Some(1e-5), None));
        both.push(pov(16, 300, Some(1e-4), Some(0.05)));
    }
    vec![
        Study {
            name: "area_light",
            about: "soft shadows from a 2.5 x 2.5 area light",
            scene: area_scene,
            povray: area,
            reference: pov(32, 0, None, Some(0.0)),
        },
        Study {
            name: "focal_blur",
            about: "depth of field, aperture 0.5",
            scene: focal_scene,
            povray: focal,
            reference: pov(1, 1000, Some(1e-5), None),
        },
        Study {
            name: "area_focal_aa",
            about: "area light, focal blur and anti-aliasing together",
            scene: both_scene,
            povray: both,
            reference: pov(16, 300, Some(1e-4), None),
        },
    ]
}

/// whitted's ladder: fixed sample counts, then target errors (with 4096 samples at most).
fn whitted_ladder(big: bool) -> Vec<(u32, Option<f64>)> {
    let mut v = vec![
        (1, None),
        (2, None),
        (4, None),
        (8, None),
        (16, None),
        (64, None),
        (4096, Some(0.03)),
        (4096, Some(0.025)),
        (4096, Some(0.02)),
        (4096, Some(0.0175)),
        (4096, Some(0.015)),
    ];
    if big {
        // Low targets cost many samples (see `sobol::threshold_for`).
        v.extend([(256, None), (1024, None), (4096, Some(0.01))]);
    }
    v
}

/// One measured point.
#[derive(Debug, Clone, PartialEq)]
struct Point {
    renderer: &'static str,
    setting: String,
    wall: f64,
    flip: f64,
    rel_mse: f64,
    /// FLIP against POV-Ray's reference (`None` without one).
    flip_povray_ref: Option<f64>,
}

fn find_povray() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("povray"))
        .find(|p| p.is_file())
}

/// Runs a process to completion; its wall time.
fn timed(program: &Path, args: &[OsString]) -> Result<Duration, String> {
    let start = Instant::now();
    let out = Command::new(program)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .map_err(|e| format!("cannot start {}: {e}", program.display()))?;
    let wall = start.elapsed();
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let tail: String = err.lines().rev().take(5).collect::<Vec<_>>().join(" | ");
        return Err(format!("{} failed: {tail}", program.display()));
    }
    Ok(wall)
}

/// The median wall time (seconds) of `repeats` runs (at least one).
fn median_timed(program: &Path, args: &[OsString], repeats: u32) -> Result<f64, String> {
    let mut t = Vec::new();
    for _ in 0..repeats.max(1) {
        t.push(timed(program, args)?.as_secs_f64());
    }
    Ok(median(&mut t))
}

/// The median of `v` (the mean of the middle two for an even count; 0 when empty).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => 0.0,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn whitted_args(
    scene: &Path,
    out: &Path,
    (w, h): (u32, u32),
    (samples, target, seed): (u32, Option<f64>, u32),
) -> Vec<OsString> {
    let mut v: Vec<OsString> = vec!["render".into(), scene.into()];
    let mut push = |s: String| v.push(s.into());
    push("--width".into());
    push(w.to_string());
    push("--height".into());
    push(h.to_string());
    push("--threads".into());
    push("2".into());
    push("--bit-depth".into());
    push("16".into());
    push("--samples".into());
    push(samples.to_string());
    if let Some(t) = target {
        push("--target-error".into());
        push(t.to_string());
    }
    push("--seed".into());
    push(seed.to_string());
    push("--output".into());
    v.push(out.into());
    v
}

fn povray_args(scene: &Path, out: &Path, w: u32, h: u32, aa: Option<f64>) -> Vec<OsString> {
    let mut v: Vec<String> = vec![
        format!("+I{}", scene.display()),
        format!("+O{}", out.display()),
        format!("+W{w}"),
        format!("+H{h}"),
        "-D".into(),
        "-GA".into(),
        "+WT2".into(),
        "+FN16".into(),
    ];
    match aa {
        // `{:?}` keeps the decimal point (POV-Ray rejects `+A0`).
        Some(t) => v.push(format!("+A{t:?}")),
        None => v.push("-A".into()),
    }
    v.into_iter().map(Into::into).collect()
}

/// FLIP mean of `test` against `reference`.
fn flip_mean(reference: &Image, test: &Image) -> Result<f64, String> {
    Ok(flip(reference, test)
        .ok_or("image size differs from the reference")?
        .stats()
        .mean)
}

/// FLIP mean and relMSE (linear) of `test` against `reference`, and FLIP against POV-Ray's
/// reference if there is one.
fn errors(
    reference: &Image,
    povray_reference: Option<&Image>,
    test: &Path,
) -> Result<(f64, f64, Option<f64>), String> {
    let image = load(test).map_err(|e| format!("{}: {e}", test.display()))?;
    let f = flip_mean(reference, &image)?;
    let fp = povray_reference.map(|r| flip_mean(r, &image)).transpose()?;
    Ok((f, rel_mse(reference, &image), fp))
}

/// POV-Ray's reference: `setting` at [`POVRAY_REFERENCE_SCALE`] times the size, box-filtered
/// down on linear values and written as a 16-bit PNG; its wall time.
fn povray_reference(
    povray: &Path,
    scene: &Path,
    out: &Path,
    (w, h): (u32, u32),
    aa: Option<f64>,
) -> Result<(Image, f64), String> {
    let big = out.with_extension("4x.png");
    let k = POVRAY_REFERENCE_SCALE;
    let t = timed(povray, &povray_args(scene, &big, w * k, h * k, aa))?;
    let image = load(&big).map_err(|e| e.to_string())?;
    let small = box_downsample_linear(&image, k);
    small.save_rgb16(out).map_err(|e| e.to_string())?;
    Ok((small, t.as_secs_f64()))
}

/// `mean((x − r)² / (r² + 0.01))` over pixels and channels, on linear values.
pub(crate) fn rel_mse(reference: &Image, test: &Image) -> f64 {
    let mut sum = 0.0;
    let mut n = 0usize;
    for (a, b) in reference.pixels.iter().zip(&test.pixels) {
        for c in 0..3 {
            let r = f64::from(srgb::decode(a[c]));
            let x = f64::from(srgb::decode(b[c]));
            sum += (x - r).powi(2) / (r * r + 0.01);
            n += 1;
        }
    }
    if n == 0 { 0.0 } else { sum / n as f64 }
}

/// The wall time whitted needs to reach error `e` (linear interpolation in log–log between the
/// two whitted points around it; `None` if no whitted point reaches it).
fn whitted_time_for(points: &[Point], e: f64, key: fn(&Point) -> f64) -> Option<f64> {
    let mut w: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.renderer == "whitted")
        .map(|p| (p.wall, key(p)))
        .collect();
    w.sort_by(|a, b| a.0.total_cmp(&b.0));
    // The first point at or below the error, interpolated from the previous one.
    let i = w.iter().position(|&(_, err)| err <= e)?;
    if i == 0 {
        return Some(w[0].0);
    }
    let ((t0, e0), (t1, e1)) = (w[i - 1], w[i]);
    if e0 <= e1 || e1 <= 0.0 || e <= 0.0 {
        return Some(t1);
    }
    let f = (e0.ln() - e.ln()) / (e0.ln() - e1.ln());
    Some((t0.ln() + f * (t1.ln() - t0.ln())).exp())
}

/// Markdown table for one scene and the speed-up summary.
fn markdown(name: &str, about: &str, points: &[Point], summary: &mut String) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "### {name}: {about}\n");
    let _ = writeln!(
        s,
        "| renderer | setting | wall s | FLIP | relMSE | FLIP vs POV-Ray's reference | whitted s at this FLIP | ratio | whitted s at this relMSE | ratio |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut ratios = Vec::new();
    let equal =
        |p: &Point, key: fn(&Point) -> f64, ratios: Option<&mut Vec<f64>>| match whitted_time_for(
            points,
            key(p),
            key,
        ) {
            Some(t) => {
                if let Some(r) = ratios {
                    r.push(p.wall / t);
                }
                (format!("{t:.3}"), format!("{:.1}x", p.wall / t))
            }
            None => ("not reached".into(), "-".into()),
        };
    for p in points {
        let cols = if p.renderer == "povray" {
            let (tf, rf) = equal(p, |q| q.flip, Some(&mut ratios));
            let (tr, rr) = equal(p, |q| q.rel_mse, None);
            format!("{tf} | {rf} | {tr} | {rr}")
        } else {
            " |  |  | ".to_string()
        };
        let fp = p.flip_povray_ref.map_or("-".into(), |f| format!("{f:.4}"));
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {:.4} | {:.5} | {fp} | {cols} |",
            p.renderer, p.setting, p.wall, p.flip, p.rel_mse
        );
    }
    let best_pov = points
        .iter()
        .filter(|p| p.renderer == "povray")
        .min_by(|a, b| a.flip.total_cmp(&b.flip));
    let min_ratio = ratios.iter().copied().fold(f64::INFINITY, f64::min);
    let mut sorted = ratios.clone();
    let med = median(&mut sorted);
    let _ = match best_pov {
        Some(b) => {
            let at_best = whitted_time_for(points, b.flip, |q| q.flip)
                .map_or("not reached".to_string(), |t| format!("{:.1}x", b.wall / t));
            writeln!(
                summary,
                "| {name} | {} ({:.2} s, FLIP {:.4}) | {at_best} | {} | {} |",
                b.setting,
                b.wall,
                b.flip,
                if min_ratio.is_finite() {
                    format!("{min_ratio:.1}x")
                } else {
                    "-".into()
                },
                if ratios.is_empty() {
                    "-".into()
                } else {
                    format!("{med:.1}x")
                }
            )
        }
        None => writeln!(summary, "| {name} | no POV-Ray run | - | - | - |"),
    };
    s.push('\n');
    s
}

/// SVG: FLIP (log) against wall time (log), one panel per scene.
fn svg(panels: &[(String, Vec<Point>)]) -> String {
    let (pw, ph, m) = (360.0, 260.0, 50.0);
    let width = pw * panels.len() as f64;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{ph}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    for (k, (name, pts)) in panels.iter().enumerate() {
        let ox = k as f64 * pw;
        let good: Vec<&Point> = pts
            .iter()
            .filter(|p| p.wall > 0.0 && p.flip > 0.0)
            .collect();
        if good.is_empty() {
            continue;
        }
        let (t0, t1) = good.iter().fold((f64::MAX, f64::MIN), |(a, b), p| {
            (a.min(p.wall), b.max(p.wall))
        });
        let (e0, e1) = good.iter().fold((f64::MAX, f64::MIN), |(a, b), p| {
            (a.min(p.flip), b.max(p.flip))
        });
        let (lt0, lt1) = ((t0 * 0.8).log10(), (t1 * 1.25).log10());
        let (le0, le1) = ((e0 * 0.8).log10(), (e1 * 1.25).log10());
        let x = |t: f64| ox + m + (t.log10() - lt0) / (lt1 - lt0) * (pw - 1.5 * m);
        let y = |e: f64| ph - m - (e.log10() - le0) / (le1 - le0) * (ph - 1.8 * m);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="16" font-weight="bold">{name}</text>"#,
            ox + m
        );
        let _ = writeln!(
            s,
            r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#888"/>"##,
            ox + m,
            0.8 * m,
            pw - 1.5 * m,
            ph - 1.8 * m
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}">wall time (s, log)</text>"#,
            ox + pw / 2.0 - 40.0,
            ph - 12.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" transform="rotate(-90 {} {})">FLIP mean (log)</text>"#,
            ox + 14.0,
            ph / 2.0 + 30.0,
            ox + 14.0,
            ph / 2.0 + 30.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}">{t0:.2}</text>"#,
            ox + m,
            ph - m + 14.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{t1:.2}</text>"#,
            ox + pw - 0.5 * m,
            ph - m + 14.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{e1:.3}</text>"#,
            ox + m - 3.0,
            0.8 * m + 10.0
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{e0:.4}</text>"#,
            ox + m - 3.0,
            ph - m
        );
        for (renderer, colour) in [("povray", "#d95f02"), ("whitted", "#1b9e77")] {
            let mut line: Vec<&&Point> = good.iter().filter(|p| p.renderer == renderer).collect();
            line.sort_by(|a, b| a.wall.total_cmp(&b.wall));
            let path: Vec<String> = line
                .iter()
                .map(|p| format!("{:.1},{:.1}", x(p.wall), y(p.flip)))
                .collect();
            if !path.is_empty() {
                let _ = writeln!(
                    s,
                    r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="1.5"/>"#,
                    path.join(" ")
                );
            }
            for p in &line {
                let _ = writeln!(
                    s,
                    r#"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{colour}"><title>{} {}: {:.2} s, FLIP {:.4}</title></circle>"#,
                    x(p.wall),
                    y(p.flip),
                    p.renderer,
                    p.setting,
                    p.wall,
                    p.flip
                );
            }
        }
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" fill="#d95f02">POV-Ray</text>"##,
            ox + pw - 110.0,
            0.8 * m + 14.0
        );
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" fill="#1b9e77">whitted Sobol</text>"##,
            ox + pw - 110.0,
            0.8 * m + 28.0
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The 1-, 5- and 15-minute load averages (`/proc/loadavg`), or "unknown".
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".into())
}

/// A POV-Ray setting as the table shows it.
fn setting_name(study: &str, c: &PovSetting) -> String {
    let mut setting = Vec::new();
    if study != "focal_blur" {
        setting.push(format!("area {0}x{0}", c.area));
    }
    if c.blur > 0 {
        setting.push(format!("blur_samples {}", c.blur));
    }
    if let Some(v) = c.variance {
        setting.push(format!("variance {v}"));
    }
    setting.push(c.aa.map_or("-A".into(), |t| format!("+A{t}")));
    setting.join(", ")
}

/// Runs the study.
pub fn run(args: &BenchSamplingArgs) -> ExitCode {
    let (w, h) = if args.big && args.width == 160 && args.height == 120 {
        (320, 240)
    } else {
        (args.width.max(1), args.height.max(1))
    };
    match study(args, w, h) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("whitted bench-sampling: {e}");
            ExitCode::FAILURE
        }
    }
}

fn study(args: &BenchSamplingArgs, w: u32, h: u32) -> Result<(), String> {
    let out = &args.out;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let exe =
        std::env::current_exe().map_err(|e| format!("cannot find the whitted executable: {e}"))?;
    let povray = find_povray();
    if povray.is_none() {
        eprintln!("whitted bench-sampling: povray is not installed; measuring whitted only");
    }
    // Start-up: an empty scene at 1x1 (parse, set-up and writing, no rendering to speak of).
    let empty = out.join("empty.pov");
    std::fs::write(
        &empty,
        format!("{COMMON}camera {{ location -z look_at 0 }}\n"),
    )
    .map_err(|e| e.to_string())?;
    let empty_png = out.join("empty.png");
    let whitted_start = median_timed(
        &exe,
        &whitted_args(&empty, &empty_png, (1, 1), (1, None, 0)),
        args.repeats,
    )?;
    let povray_start = match &povray {
        Some(p) => Some(median_timed(
            p,
            &povray_args(&empty, &empty_png, 1, 1, None),
            args.repeats,
        )?),
        None => None,
    };
    let mut report = format!(
        "## Error against time ({w}x{h}, 2 threads, wall time the median of {} runs; reference: whitted, {} Sobol samples per pixel)\n\n\
         Start-up (an empty scene at 1x1): whitted {whitted_start:.3} s, POV-Ray {}. Load average at the start: {}.\n\n",
        args.repeats.max(1),
        args.reference_samples,
        povray_start.map_or("not run".to_string(), |t| format!("{t:.3} s")),
        load_average()
    );
    let mut summary = String::from(
        "| scene | best POV-Ray setting | POV-Ray time / whitted time at its FLIP | smallest ratio over POV-Ray settings | median ratio |\n|---|---|---:|---:|---:|\n",
    );
    let mut panels = Vec::new();
    for st in studies(args.big) {
        if args
            .only
            .as_ref()
            .is_some_and(|o| !st.name.contains(o.as_str()))
        {
            continue;
        }
        eprintln!("whitted bench-sampling: {} ({})", st.name, st.about);
        let top = st
            .povray
            .iter()
            .max_by_key(|c| (c.area, c.blur))
            .copied()
            .unwrap_or(pov(8, 37, None, None));
        let wscene = out.join(format!("{}.pov", st.name));
        std::fs::write(&wscene, (st.scene)(&top)).map_err(|e| e.to_string())?;
        let refpath = out.join(format!("{}-reference.png", st.name));
        let t = timed(
            &exe,
            &whitted_args(
                &wscene,
                &refpath,
                (w, h),
                (args.reference_samples, None, REFERENCE_SEED),
            ),
        )?;
        eprintln!("  reference: {:.1} s", t.as_secs_f64());
        let reference = load(&refpath).map_err(|e| e.to_string())?;
        let mut pov_reference = None;
        if let Some(pov) = &povray {
            let scene = out.join(format!("{}-povray-reference.pov", st.name));
            std::fs::write(&scene, (st.scene)(&st.reference)).map_err(|e| e.to_string())?;
            let img = out.join(format!("{}-povray-reference.png", st.name));
            let (image, t) = povray_reference(pov, &scene, &img, (w, h), st.reference.aa)?;
            let f = flip_mean(&reference, &image)?;
            let r = rel_mse(&reference, &image);
            eprintln!("  POV-Ray reference: {t:.1} s, FLIP {f:.4} against whitted's");
            let _ = writeln!(
                report,
                "{}: POV-Ray's reference ({}, {k}x size box-filtered down, {t:.0} s) against whitted's: \
                 FLIP {f:.4}, relMSE {r:.5}.\n",
                st.name,
                setting_name(st.name, &st.reference),
                k = POVRAY_REFERENCE_SCALE,
            );
            pov_reference = Some(image);
        }
        let mut points = Vec::new();
        if let Some(pov) = &povray {
            for (k, c) in st.povray.iter().enumerate() {
                let scene = out.join(format!("{}-pov{k}.pov", st.name));
                std::fs::write(&scene, (st.scene)(c)).map_err(|e| e.to_string())?;
                let img = out.join(format!("{}-pov{k}.png", st.name));
                let wall = median_timed(pov, &povray_args(&scene, &img, w, h, c.aa), args.repeats)?;
                let (f, r, fp) = errors(&reference, pov_reference.as_ref(), &img)?;
                let p = Point {
                    renderer: "povray",
                    setting: setting_name(st.name, c),
                    wall,
                    flip: f,
                    rel_mse: r,
                    flip_povray_ref: fp,
                };
                eprintln!("  povray {}: {:.3} s FLIP {:.4}", p.setting, p.wall, p.flip);
                points.push(p);
            }
        }
        for (k, &(samples, target)) in whitted_ladder(args.big).iter().enumerate() {
            let img = out.join(format!("{}-whitted{k}.png", st.name));
            let wall = median_timed(
                &exe,
                &whitted_args(&wscene, &img, (w, h), (samples, target, 0)),
                args.repeats,
            )?;
            let (f, r, fp) = errors(&reference, pov_reference.as_ref(), &img)?;
            let setting = match target {
                Some(e) => format!("--target-error {e} (max {samples})"),
                None => format!("--samples {samples}"),
            };
            let p = Point {
                renderer: "whitted",
                setting,
                wall,
                flip: f,
                rel_mse: r,
                flip_povray_ref: fp,
            };
            eprintln!(
                "  whitted {}: {:.3} s FLIP {:.4}",
                p.setting, p.wall, p.flip
            );
            points.push(p);
        }
        report.push_str(&markdown(st.name, st.about, &points, &mut summary));
        panels.push((st.name.to_string(), points));
    }
    report.push_str("### Summary (ratio = POV-Ray's wall time / whitted's at the same FLIP)\n\n");
    report.push_str(&summary);
    let _ = writeln!(report, "\nLoad average at the end: {}.", load_average());
    print!("{report}");
    std::fs::write(out.join("sampling.md"), &report)
        .and_then(|_| std::fs::write(out.join("sampling.svg"), svg(&panels)))
        .map_err(|e| format!("cannot write the report: {e}"))?;
    eprintln!(
        "whitted bench-sampling: wrote {} and {}",
        out.join("sampling.md").display(),
        out.join("sampling.svg").display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pt(renderer: &'static str, wall: f64, flip: f64) -> Point {
        Point {
            renderer,
            setting: String::new(),
            wall,
            flip,
            rel_mse: flip,
            flip_povray_ref: None,
        }
    }

    #[test]
    fn interpolates_whitted_time_in_log_log() {
        let pts = vec![
            pt("whitted", 1.0, 0.04),
            pt("whitted", 4.0, 0.01),
            pt("povray", 10.0, 0.02),
        ];
        let t = whitted_time_for(&pts, 0.02, |p| p.flip).unwrap();
        assert!((t - 2.0).abs() < 1e-9, "{t}");
        assert_eq!(whitted_time_for(&pts, 0.001, |p| p.flip), None);
        assert_eq!(whitted_time_for(&pts, 0.5, |p| p.flip), Some(1.0));
    }

    #[test]
    fn rel_mse_of_identical_images_is_zero_and_grows() {
        let a = Image {
            width: 1,
            height: 1,
            pixels: vec![[0.5, 0.5, 0.5]],
        };
        let b = Image {
            width: 1,
            height: 1,
            pixels: vec![[0.6, 0.5, 0.5]],
        };
        assert_eq!(rel_mse(&a, &a), 0.0);
        assert!(rel_mse(&a, &b) > 0.0);
    }

    #[test]
    fn report_and_plot_hold_every_point() {
        let pts = vec![
            pt("povray", 8.0, 0.03),
            pt("whitted", 0.5, 0.05),
            pt("whitted", 1.0, 0.02),
        ];
        let mut summary = String::new();
        let md = markdown("s", "about", &pts, &mut summary);
        assert_eq!(md.matches("| povray |").count(), 1);
        assert_eq!(md.matches("| whitted |").count(), 2);
        assert!(summary.contains("| s |"), "{summary}");
        let svg = svg(&[("s".into(), pts)]);
        assert_eq!(svg.matches("<circle").count(), 3);
    }

    /// POV-Ray's jittered n-grid covers n/(n-1) of its axes: the axes are shortened so that every
    /// grid covers the same square; `+A0` keeps its decimal point.
    #[test]
    fn area_light_axes_and_povray_options() {
        for n in [2u32, 8, 16] {
            let s = area_light(n);
            let side = LIGHT_SIZE * f64::from(n - 1) / f64::from(n);
            assert!(s.contains(&format!("<{side}, 0, 0>")), "{s}");
            assert!((side * f64::from(n) / f64::from(n - 1) - LIGHT_SIZE).abs() < 1e-12);
        }
        let a = povray_args(Path::new("s.pov"), Path::new("o.png"), 4, 3, Some(0.0));
        assert!(a.iter().any(|x| x == "+A0.0"), "{a:?}");
        let a = povray_args(Path::new("s.pov"), Path::new("o.png"), 4, 3, None);
        assert!(a.iter().any(|x| x == "-A"));
    }

    #[test]
    fn scenes_use_the_settings() {
        assert!(area_scene(&pov(5, 0, None, None)).contains("5, 5 jitter"));
        let f = focal_scene(&pov(1, 37, None, None));
        assert!(f.contains("blur_samples 37 focal_point"), "{f}");
        assert!(
            focal_scene(&pov(1, 300, Some(1e-4), None))
                .contains("blur_samples 300 variance 0.0001")
        );
        let b = both_scene(&pov(3, 19, None, Some(0.3)));
        assert!(b.contains("3, 3 jitter") && b.contains("blur_samples 19"));
    }

    #[test]
    fn median_of_runs() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 2.0, 3.0]), 2.5);
        assert_eq!(median(&mut []), 0.0);
    }
}
