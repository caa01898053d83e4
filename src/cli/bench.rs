//! `whitted bench`: the benchmark suite against POV-Ray — wall time, peak memory, pixels per second
//! and FLIP against a 2×-supersampled POV-Ray reference, as a table, Markdown and an SVG plot.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use super::args::BenchArgs;
use super::bench_scenes::{BenchScene, suite};
use super::commands::EXIT_UNSUPPORTED;
use crate::compare::flip::flip;
use crate::compare::image::{box_downsample_linear, load};

/// Runs per renderer and scene; the median is reported.
const RUNS: usize = 3;
/// POV-Ray renders the reference at this many times the size, box-filtered down.
const REFERENCE_SCALE: u32 = 2;

/// How one process run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RunStats {
    wall: Duration,
    /// Peak resident set size in bytes.
    max_rss: u64,
    /// Exit status (`None`: killed by a signal or not waited for).
    code: Option<i32>,
}

/// The median-of-`RUNS` figures of one renderer on one scene.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Measured {
    wall: Duration,
    max_rss: u64,
    flip: Option<f64>,
    /// Rays traced, from a separate run with the renderer's statistics on (camera, reflected,
    /// refracted and shadow rays, as each renderer counts them).
    rays: Option<u64>,
}

/// One row of the report.
#[derive(Debug, Clone, PartialEq)]
struct Row {
    name: String,
    whitted: Option<Measured>,
    povray: Option<Measured>,
    note: String,
}

/// GNU time, which reports the peak memory of the process it runs.
const GNU_TIME: &str = "/usr/bin/time";

/// Runs `program args` to completion and measures its wall time and, through GNU time's `-v`
/// report when it is installed, its peak memory.
fn run_measured(program: &Path, args: &[std::ffi::OsString]) -> std::io::Result<RunStats> {
    run_with_stderr(program, args).map(|(r, _)| r)
}

/// [`run_measured`], also returning what the program wrote to stderr (followed by GNU time's report).
fn run_with_stderr(
    program: &Path,
    args: &[std::ffi::OsString],
) -> std::io::Result<(RunStats, String)> {
    let time = Path::new(GNU_TIME);
    let mut cmd = if time.is_file() {
        let mut c = Command::new(time);
        c.arg("-v").arg(program).args(args);
        c
    } else {
        let mut c = Command::new(program);
        c.args(args);
        c
    };
    let start = Instant::now();
    let out = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()?;
    let wall = start.elapsed();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    Ok((
        RunStats {
            wall,
            max_rss: max_rss_kib(&stderr).map_or(0, |k| k * 1024),
            code: out.status.code(),
        },
        stderr,
    ))
}

/// The peak memory GNU time's `-v` report gives, in KiB.
fn max_rss_kib(report: &str) -> Option<u64> {
    report
        .lines()
        .rev()
        .find_map(|l| l.trim().strip_prefix("Maximum resident set size (kbytes):"))
        .and_then(|v| v.trim().parse().ok())
}

/// The median of the runs by wall time (memory taken from the same run).
fn median(mut runs: Vec<RunStats>) -> Option<RunStats> {
    if runs.is_empty() {
        return None;
    }
    runs.sort_by_key(|a| a.wall);
    Some(runs[runs.len() / 2])
}

/// `povray` on the `PATH`, if any.
fn find_povray() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("povray"))
        .find(|p| p.is_file())
}

fn povray_args(scene: &Path, out: &Path, w: u32, h: u32) -> Vec<std::ffi::OsString> {
    [
        format!("+I{}", scene.display()),
        format!("+O{}", out.display()),
        format!("+W{w}"),
        format!("+H{h}"),
        "-D".into(),
        "-GA".into(),
        "+WT2".into(),
        "+FN8".into(),
    ]
    .into_iter()
    .map(Into::into)
    .collect()
}

/// whitted's sampling mode on a suite scene, when it is not POV-Ray's: the extra `render`
/// arguments and the note the table gives. On `area_focal` (an 8×8 jittered area light and
/// 20 blur samples) the Sobol mode at 8 samples per pixel is the least that reaches POV-Ray's
/// FLIP against a converged image (at 512x384: 6 samples FLIP 0.0258, 8 samples 0.0218,
/// POV-Ray 0.0223; docs/sampling/README.md).
fn whitted_mode(scene: &str) -> Option<(&'static [&'static str], &'static str)> {
    match scene {
        "area_focal" => Some((
            &["--samples", "8"],
            "whitted: Sobol mode, --samples 8 (pixel, lens and light sampled together)",
        )),
        _ => None,
    }
}

/// The reference of a scene when it is not POV-Ray's 2× render: whitted's `render` arguments.
///
/// On `area_focal` POV-Ray's 2× render is not converged, and its error is correlated with
/// POV-Ray's 1× image: both sample every pixel's lens at the same 20 points of a fixed
/// hexagonal pattern (jittered little), so both show the same ghosts of in-focus detail. At
/// 512x384 it lies FLIP 0.0186 from a 128-sample Sobol image, as far as POV-Ray's 1× image lies
/// from that (0.0223), while POV-Ray's 1× image is only 0.0173 from it. The reference is
/// therefore whitted's Sobol mode at 64 samples per pixel with a seed of its own (its noise is
/// independent of the measured images'); POV-Ray's and whitted's own converged references agree
/// to FLIP 0.011 on the comparable `bench-sampling` scene. The FLIP against POV-Ray's 2×
/// render is still given in the note.
fn sobol_reference(scene: &str) -> Option<&'static [&'static str]> {
    match scene {
        "area_focal" => Some(&["--samples", "64", "--seed", "7919"]),
        _ => None,
    }
}

fn whitted_args(scene: &Path, out: &Path, w: u32, h: u32) -> Vec<std::ffi::OsString> {
    let mut v = whitted_base_args(scene, out, w, h);
    let name = scene.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    if let Some((extra, _)) = whitted_mode(name) {
        v.extend(extra.iter().map(Into::into));
    }
    v
}

/// `whitted render` at `w × h` on 2 threads, in POV-Ray's sampling mode.
fn whitted_base_args(scene: &Path, out: &Path, w: u32, h: u32) -> Vec<std::ffi::OsString> {
    let mut v: Vec<std::ffi::OsString> = vec!["render".into(), scene.into()];
    for a in [
        "--width".to_string(),
        w.to_string(),
        "--height".into(),
        h.to_string(),
        "--threads".into(),
        "2".into(),
        "--output".into(),
    ] {
        v.push(a.into());
    }
    v.push(out.into());
    v
}

/// Mean FLIP of the image at `test` against `reference` (`None` if either is missing or sizes differ).
fn flip_against(reference: Option<&crate::compare::image::Image>, test: &Path) -> Option<f64> {
    let reference = reference?;
    let image = load(test).ok()?;
    Some(flip(reference, &image)?.stats().mean)
}

/// Runs `make()` `RUNS` times; stops at the first failing run.
fn repeat(program: &Path, args: &[std::ffi::OsString]) -> Result<RunStats, String> {
    let mut runs = Vec::new();
    for _ in 0..RUNS {
        let r = run_measured(program, args).map_err(|e| format!("cannot start: {e}"))?;
        match r.code {
            Some(0) => runs.push(r),
            Some(c) => return Err(format!("exit status {c}")),
            None => return Err("killed by a signal".into()),
        }
    }
    median(runs).ok_or_else(|| "no run".into())
}

fn bench_scene(
    scene: &BenchScene,
    args: &BenchArgs,
    exe: &Path,
    povray: Option<&Path>,
) -> std::io::Result<Row> {
    let (w, h) = (args.width, args.height);
    let pov = args.out.join(format!("{}.pov", scene.name));
    std::fs::write(&pov, &scene.text)?;
    let whitted_png = args.out.join(format!("{}.whitted.png", scene.name));
    let povray_png = args.out.join(format!("{}.povray.png", scene.name));
    let reference_png = args.out.join(format!("{}.reference.png", scene.name));
    let mut row = Row {
        name: scene.name.to_string(),
        whitted: None,
        povray: None,
        note: String::new(),
    };
    let mut notes = Vec::new();
    if let Some((_, note)) = whitted_mode(scene.name) {
        notes.push(note.to_string());
    }

    // The reference first, so that both renderers are scored against the same image.
    let mut reference = None;
    if let Some(p) = povray {
        let (rw, rh) = (w * REFERENCE_SCALE, h * REFERENCE_SCALE);
        match run_measured(p, &povray_args(&pov, &reference_png, rw, rh)) {
            Ok(RunStats { code: Some(0), .. }) => match load(&reference_png) {
                Ok(img) => reference = Some(box_downsample_linear(&img, REFERENCE_SCALE)),
                Err(e) => notes.push(format!("reference unreadable: {e}")),
            },
            Ok(r) => notes.push(format!("POV-Ray reference failed ({:?})", r.code)),
            Err(e) => notes.push(format!("POV-Ray reference: {e}")),
        }
    }
    let mut povray_2x = None;
    if let Some(extra) = sobol_reference(scene.name) {
        let png = args.out.join(format!("{}.sobol-reference.png", scene.name));
        let mut a = whitted_base_args(&pov, &png, w, h);
        a.extend(extra.iter().map(Into::into));
        match run_measured(exe, &a) {
            Ok(RunStats { code: Some(0), .. }) => match load(&png) {
                Ok(img) => {
                    notes.push(format!(
                        "reference: whitted {} (POV-Ray's 2x render is not converged here)",
                        extra.join(" ")
                    ));
                    povray_2x = reference.replace(img);
                }
                Err(e) => notes.push(format!("Sobol reference unreadable: {e}")),
            },
            Ok(r) => notes.push(format!("Sobol reference failed ({:?})", r.code)),
            Err(e) => notes.push(format!("Sobol reference: {e}")),
        }
    }

    // A first run decides whether whitted supports the scene at all.
    match run_measured(exe, &whitted_args(&pov, &whitted_png, w, h)) {
        Ok(RunStats { code: Some(0), .. }) => {
            match repeat(exe, &whitted_args(&pov, &whitted_png, w, h)) {
                Ok(r) => {
                    let mut a = whitted_args(&pov, &whitted_png, w, h);
                    a.push("--stats".into());
                    let rays = run_with_stderr(exe, &a)
                        .ok()
                        .and_then(|(_, err)| whitted_rays(&err));
                    row.whitted = Some(Measured {
                        wall: r.wall,
                        max_rss: r.max_rss,
                        flip: flip_against(reference.as_ref(), &whitted_png),
                        rays,
                    })
                }
                Err(e) => notes.push(format!("whitted: {e}")),
            }
        }
        Ok(RunStats { code: Some(c), .. }) if c == EXIT_UNSUPPORTED as i32 => {
            notes.push("skipped: whitted reports unsupported features".into())
        }
        Ok(r) => notes.push(format!("whitted failed ({:?})", r.code)),
        Err(e) => notes.push(format!("whitted: {e}")),
    }

    if let Some(p) = povray {
        match repeat(p, &povray_args(&pov, &povray_png, w, h)) {
            Ok(r) => {
                // The timed runs are silent (-GA); this one keeps the statistics stream.
                let a: Vec<std::ffi::OsString> = povray_args(&pov, &povray_png, w, h)
                    .into_iter()
                    .filter(|a| a != "-GA")
                    .collect();
                let rays = run_with_stderr(p, &a)
                    .ok()
                    .and_then(|(_, err)| povray_rays(&err));
                row.povray = Some(Measured {
                    wall: r.wall,
                    max_rss: r.max_rss,
                    flip: flip_against(reference.as_ref(), &povray_png),
                    rays,
                })
            }
            Err(e) => notes.push(format!("POV-Ray: {e}")),
        }
    }
    if povray_2x.is_some() {
        let f = |png: &Path| {
            flip_against(povray_2x.as_ref(), png).map_or("–".into(), |f| format!("{f:.4}"))
        };
        notes.push(format!(
            "FLIP against POV-Ray's 2x render: whitted {}, POV-Ray {}",
            f(&whitted_png),
            f(&povray_png)
        ));
    }
    row.note = notes.join("; ");
    Ok(row)
}

fn secs(m: Option<&Measured>) -> String {
    m.map_or("–".into(), |m| format!("{:.3}", m.wall.as_secs_f64()))
}

fn mib(m: Option<&Measured>) -> String {
    m.map_or("–".into(), |m| {
        format!("{:.1}", m.max_rss as f64 / (1024.0 * 1024.0))
    })
}

fn mpix(m: Option<&Measured>, pixels: f64) -> String {
    m.map_or("–".into(), |m| {
        format!("{:.3}", pixels / m.wall.as_secs_f64() / 1e6)
    })
}

/// The first number after `label` at the start of a line of a statistics report.
fn stat_count(report: &str, label: &str) -> Option<u64> {
    report.lines().find_map(|l| {
        l.trim_start()
            .strip_prefix(label)?
            .split_whitespace()
            .next()?
            .parse()
            .ok()
    })
}

/// Rays in whitted's `--stats` report: its `Rays:` line counts camera, reflected, refracted and
/// shadow rays.
fn whitted_rays(report: &str) -> Option<u64> {
    stat_count(report, "Rays:")
}

/// Rays in POV-Ray's render statistics: its `Rays:` line counts camera, reflected and refracted
/// rays (total internal reflections among the reflected), so its shadow ray tests are added.
fn povray_rays(report: &str) -> Option<u64> {
    Some(stat_count(report, "Rays:")? + stat_count(report, "Shadow Ray Tests:")?)
}

fn mrays(m: Option<&Measured>) -> String {
    match m {
        Some(Measured {
            wall,
            rays: Some(n),
            ..
        }) => format!("{:.2}", *n as f64 / wall.as_secs_f64() / 1e6),
        _ => "–".into(),
    }
}

fn flip_cell(m: Option<&Measured>) -> String {
    match m.and_then(|m| m.flip) {
        Some(f) => format!("{f:.4}"),
        None => "–".into(),
    }
}

/// The report as a Markdown table.
fn markdown(rows: &[Row], width: u32, height: u32) -> String {
    let pixels = width as f64 * height as f64;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# whitted bench, {width}×{height}\n\nWhole-process wall time (median of {RUNS}), peak RSS, \
         megapixels per second, million rays per second (rays as each renderer counts them in its \
         statistics: camera, reflected, refracted and shadow rays; POV-Ray counts a shadow test per \
         light, shadowless ones included), and mean FLIP against POV-Ray at {REFERENCE_SCALE}× size \
         box-filtered down.\n"
    );
    s.push_str("| scene | whitted s | POV-Ray s | speed-up | whitted MiB | POV-Ray MiB | whitted Mpx/s | POV-Ray Mpx/s | whitted Mrays/s | POV-Ray Mrays/s | FLIP whitted | FLIP POV-Ray | note |\n");
    s.push_str("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
    for r in rows {
        let (w, p) = (r.whitted.as_ref(), r.povray.as_ref());
        let ratio = match (w, p) {
            (Some(w), Some(p)) => format!("{:.2}×", p.wall.as_secs_f64() / w.wall.as_secs_f64()),
            _ => "–".into(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.name,
            secs(w),
            secs(p),
            ratio,
            mib(w),
            mib(p),
            mpix(w, pixels),
            mpix(p, pixels),
            mrays(w),
            mrays(p),
            flip_cell(w),
            flip_cell(p),
            r.note
        );
    }
    s
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Time (log scale) against FLIP for both renderers, one labelled point per scene and renderer.
fn svg(rows: &[Row]) -> String {
    let (w, h) = (720.0, 440.0);
    let (left, right, top, bottom) = (70.0, 20.0, 30.0, 50.0);
    let points: Vec<(&str, bool, f64, f64)> = rows
        .iter()
        .flat_map(|r| {
            [(r.whitted.as_ref(), true), (r.povray.as_ref(), false)]
                .into_iter()
                .filter_map(|(m, is_whitted)| {
                    let m = m?;
                    Some((
                        r.name.as_str(),
                        is_whitted,
                        m.wall.as_secs_f64().max(1e-3),
                        m.flip?,
                    ))
                })
        })
        .collect();
    let tmin = points.iter().map(|p| p.2).fold(f64::INFINITY, f64::min);
    let tmax = points.iter().map(|p| p.2).fold(0.0, f64::max);
    let (lmin, lmax) = if points.is_empty() {
        (-1.0, 1.0)
    } else {
        let (a, b) = (tmin.log10().floor(), tmax.log10().ceil());
        (a, if b > a { b } else { a + 1.0 })
    };
    let fmax = points.iter().map(|p| p.3).fold(0.0, f64::max);
    let fmax = if fmax > 0.0 {
        (fmax * 1.15 * 100.0).ceil() / 100.0
    } else {
        0.05
    };
    let x = |t: f64| left + (t.log10() - lmin) / (lmax - lmin) * (w - left - right);
    let y = |f: f64| h - bottom - f / fmax * (h - top - bottom);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="18" text-anchor="middle" font-size="14">time against FLIP (lower left is better)</text>"#,
        w / 2.0
    );
    // Axes, decades on x and five steps on y.
    let _ = writeln!(
        s,
        r#"<path d="M{left},{top} V{} H{}" stroke="black" fill="none"/>"#,
        h - bottom,
        w - right
    );
    let mut d = lmin;
    while d <= lmax + 1e-9 {
        let t = 10f64.powf(d);
        let px = x(t);
        let _ = writeln!(
            s,
            r#"<line x1="{px:.1}" y1="{}" x2="{px:.1}" y2="{}" stroke="black"/><text x="{px:.1}" y="{}" text-anchor="middle">{} s</text>"#,
            h - bottom,
            h - bottom + 5.0,
            h - bottom + 18.0,
            (t * 1000.0).round() / 1000.0
        );
        d += 1.0;
    }
    for k in 0..=5 {
        let f = fmax * k as f64 / 5.0;
        let py = y(f);
        let _ = writeln!(
            s,
            r#"<line x1="{}" y1="{py:.1}" x2="{left}" y2="{py:.1}" stroke="black"/><text x="{}" y="{:.1}" text-anchor="end">{f:.3}</text>"#,
            left - 5.0,
            left - 8.0,
            py + 4.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">whole-process wall time (log)</text>"#,
        (left + w - right) / 2.0,
        h - 12.0
    );
    let _ = writeln!(
        s,
        r#"<text x="16" y="{}" text-anchor="middle" transform="rotate(-90 16 {})">mean FLIP</text>"#,
        (top + h - bottom) / 2.0,
        (top + h - bottom) / 2.0
    );
    for (name, is_whitted, t, f) in &points {
        let colour = if *is_whitted { "#d62728" } else { "#1f77b4" };
        let (px, py) = (x(*t), y(*f));
        // Labels of points near the right edge go to the left of the point, so they are not cut off.
        let (label_x, anchor) = if px > w - right - 90.0 {
            (px - 6.0, "end")
        } else {
            (px + 6.0, "start")
        };
        let _ = writeln!(
            s,
            r#"<circle cx="{px:.1}" cy="{py:.1}" r="4" fill="{colour}"><title>{} {}: {t:.3} s, FLIP {f:.4}</title></circle><text x="{:.1}" y="{:.1}" fill="{colour}" text-anchor="{anchor}">{}</text>"#,
            if *is_whitted { "whitted" } else { "POV-Ray" },
            xml_escape(name),
            label_x,
            py - 6.0,
            xml_escape(name)
        );
    }
    let _ = writeln!(
        s,
        r##"<circle cx="{0}" cy="{1}" r="4" fill="#d62728"/><text x="{2}" y="{3}">whitted</text><circle cx="{0}" cy="{4}" r="4" fill="#1f77b4"/><text x="{2}" y="{5}">POV-Ray</text>"##,
        w - right - 80.0,
        top + 10.0,
        w - right - 70.0,
        top + 14.0,
        top + 28.0,
        top + 32.0
    );
    s.push_str("</svg>\n");
    s
}

/// POV-Ray's own "Parse Time" statistic (seconds), from its stderr.
fn povray_parse_time(stderr: &str) -> Option<f64> {
    let line = stderr
        .lines()
        .find(|l| l.trim_start().starts_with("Parse Time:"))?;
    let inner = line.rsplit_once('(')?.1.split_whitespace().next()?;
    inner.parse().ok()
}

/// The figures of the mesh2 parse benchmark.
#[derive(Debug, Clone, PartialEq)]
struct ParseRow {
    file_bytes: u64,
    /// `whitted bench --parse-only`: parse and evaluation, the whole process.
    whitted: Option<RunStats>,
    /// POV-Ray rendering one pixel: the whole process.
    povray: Option<RunStats>,
    /// POV-Ray's "Parse Time" statistic of the same run.
    povray_parse: Option<f64>,
    /// POV-Ray rendering one pixel of an empty scene (its start-up and shut-down).
    povray_empty: Option<RunStats>,
    note: String,
}

/// Parse and evaluation of the 1M-triangle mesh2 scene: `whitted bench --parse-only` (whole process) against
/// POV-Ray rendering it at 1×1 (its "Parse Time" statistic, and its whole-process time minus
/// that of an empty scene), with peak memory of both. Median of [`RUNS`] runs each.
fn bench_parse(args: &BenchArgs, exe: &Path, povray: Option<&Path>) -> std::io::Result<ParseRow> {
    let Some(scene) = suite().into_iter().find(|s| s.name == "mesh_1m") else {
        return Err(std::io::Error::other("no mesh_1m scene in the suite"));
    };
    let pov = args.out.join("parse_mesh_1m.pov");
    std::fs::write(&pov, &scene.text)?;
    let mut row = ParseRow {
        file_bytes: scene.text.len() as u64,
        whitted: None,
        povray: None,
        povray_parse: None,
        povray_empty: None,
        note: String::new(),
    };
    let mut notes = Vec::new();
    match repeat(
        exe,
        &["bench".into(), "--parse-only".into(), pov.clone().into()],
    ) {
        Ok(r) => row.whitted = Some(r),
        Err(e) => notes.push(format!("whitted parse: {e}")),
    }
    if let Some(p) = povray {
        let png = args.out.join("parse_mesh_1m.povray.png");
        let pargs: Vec<std::ffi::OsString> = [
            format!("+I{}", pov.display()),
            format!("+O{}", png.display()),
            "+W1".into(),
            "+H1".into(),
            "-D".into(),
            "+WT2".into(),
        ]
        .into_iter()
        .map(Into::into)
        .collect();
        let mut runs = Vec::new();
        for _ in 0..RUNS {
            match run_with_stderr(p, &pargs) {
                Ok((r, err)) if r.code == Some(0) => runs.push((r, povray_parse_time(&err))),
                Ok((r, _)) => {
                    notes.push(format!("POV-Ray failed ({:?})", r.code));
                    break;
                }
                Err(e) => {
                    notes.push(format!("POV-Ray: {e}"));
                    break;
                }
            }
        }
        runs.sort_by_key(|(r, _)| r.wall);
        if let Some((r, parse)) = runs.get(runs.len() / 2) {
            row.povray = Some(*r);
            row.povray_parse = *parse;
        }
        let empty = args.out.join("parse_empty.pov");
        std::fs::write(
            &empty,
            "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n",
        )?;
        let mut eargs = pargs.clone();
        eargs[0] = format!("+I{}", empty.display()).into();
        match repeat(p, &eargs) {
            Ok(r) => row.povray_empty = Some(r),
            Err(e) => notes.push(format!("POV-Ray empty scene: {e}")),
        }
    }
    row.note = notes.join("; ");
    Ok(row)
}

/// The parse benchmark as a Markdown table.
fn parse_markdown(r: &ParseRow) -> String {
    let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
    let secs =
        |r: &Option<RunStats>| r.map_or("–".into(), |r| format!("{:.3}", r.wall.as_secs_f64()));
    let mem = |r: &Option<RunStats>| r.map_or("–".into(), |r| format!("{:.1}", mib(r.max_rss)));
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n## mesh2 parse, 1M triangles ({:.1} MiB file)\n\n`whitted bench --parse-only` (parse and evaluate, \
         whole process) against POV-Ray rendering the same file at 1×1: its \"Parse Time\" \
         statistic, and its whole-process time minus that of an empty scene. Median of {RUNS}.\n",
        mib(r.file_bytes)
    );
    s.push_str("| | whitted | POV-Ray |\n|---|---:|---:|\n");
    let pov_net = match (r.povray, r.povray_empty) {
        (Some(a), Some(b)) => format!(
            "{:.3}",
            (a.wall.as_secs_f64() - b.wall.as_secs_f64()).max(0.0)
        ),
        _ => "–".into(),
    };
    let _ = writeln!(
        s,
        "| parse + evaluate s | {} | {} (Parse Time statistic) |",
        secs(&r.whitted),
        r.povray_parse.map_or("–".into(), |t| format!("{t:.3}"))
    );
    let _ = writeln!(
        s,
        "| whole process s | {} | {} ({} net of an empty scene) |",
        secs(&r.whitted),
        secs(&r.povray),
        pov_net
    );
    let _ = writeln!(s, "| peak MiB | {} | {} |", mem(&r.whitted), mem(&r.povray));
    let _ = writeln!(
        s,
        "| peak / file size | {} | {} |",
        r.whitted.map_or("–".into(), |w| format!(
            "{:.2}",
            w.max_rss as f64 / r.file_bytes as f64
        )),
        r.povray.map_or("–".into(), |p| format!(
            "{:.2}",
            p.max_rss as f64 / r.file_bytes as f64
        ))
    );
    if !r.note.is_empty() {
        let _ = writeln!(s, "\n{}", r.note);
    }
    s
}

/// `whitted bench --parse-only SCENE`: parses and evaluates the scene (no lowering) and exits;
/// the process the parse benchmark times.
fn parse_only(path: &Path) -> ExitCode {
    let t = Instant::now();
    let text = match crate::syntax::read_source(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("whitted bench: cannot read {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
    };
    let mut sources = crate::diagnostics::SourceMap::new();
    let id = sources.add(path.to_path_buf(), text);
    let out = crate::eval::evaluate(&mut sources, id, &crate::eval::EvalOptions::default());
    let Some(scene) = out.scene else {
        eprintln!("whitted bench: {} did not evaluate", path.display());
        return ExitCode::FAILURE;
    };
    eprintln!(
        "whitted bench: parsed and evaluated {} ({} objects) in {:.3} s",
        path.display(),
        scene.objects.len(),
        t.elapsed().as_secs_f64()
    );
    ExitCode::SUCCESS
}

/// Runs the suite.
pub fn run(args: &BenchArgs) -> ExitCode {
    if let Some(p) = &args.parse_only {
        return parse_only(p);
    }
    if args.width == 0 || args.height == 0 {
        eprintln!("whitted bench: width and height must be positive");
        return ExitCode::FAILURE;
    }
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("whitted bench: cannot create {}: {e}", args.out.display());
        return ExitCode::FAILURE;
    }
    let exe = match std::env::current_exe() {
        Ok(e) => e,
        Err(e) => {
            eprintln!("whitted bench: cannot find the whitted executable: {e}");
            return ExitCode::FAILURE;
        }
    };
    let povray = find_povray();
    if povray.is_none() {
        eprintln!("whitted bench: povray is not installed; measuring whitted only (no FLIP)");
    }
    let scenes: Vec<BenchScene> = suite()
        .into_iter()
        .filter(|s| {
            args.only
                .as_ref()
                .is_none_or(|o| s.name.contains(o.as_str()))
        })
        .collect();
    // The parse benchmark counts as a scene named "parse" for `--only`.
    let want_parse = args
        .only
        .as_ref()
        .is_none_or(|o| "parse".contains(o.as_str()));
    if scenes.is_empty() && !want_parse {
        eprintln!("whitted bench: no scene matches");
        return ExitCode::FAILURE;
    }
    let mut rows = Vec::new();
    for scene in &scenes {
        eprintln!("whitted bench: {} ({})", scene.name, scene.about);
        match bench_scene(scene, args, &exe, povray.as_deref()) {
            Ok(r) => rows.push(r),
            Err(e) => {
                eprintln!("whitted bench: {}: {e}", scene.name);
                return ExitCode::FAILURE;
            }
        }
    }
    let mut md = markdown(&rows, args.width, args.height);
    if want_parse {
        eprintln!("whitted bench: parse (the 1M-triangle mesh2, parse and evaluation only)");
        match bench_parse(args, &exe, povray.as_deref()) {
            Ok(r) => md.push_str(&parse_markdown(&r)),
            Err(e) => eprintln!("whitted bench: parse: {e}"),
        }
    }
    print!("{md}");
    let written = std::fs::write(args.out.join("bench.md"), &md)
        .and_then(|_| std::fs::write(args.out.join("bench.svg"), svg(&rows)));
    if let Err(e) = written {
        eprintln!("whitted bench: cannot write the report: {e}");
        return ExitCode::FAILURE;
    }
    eprintln!(
        "whitted bench: wrote {} and {}",
        args.out.join("bench.md").display(),
        args.out.join("bench.svg").display()
    );
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    fn measured(secs: f64, flip: Option<f64>) -> Measured {
        Measured {
            wall: Duration::from_secs_f64(secs),
            max_rss: 64 << 20,
            flip,
            rays: Some(3_000_000),
        }
    }

    #[test]
    fn measures_a_child_process() {
        let r =
            run_measured(Path::new("/bin/sh"), &["-c".into(), "exit 7".into()]).expect("sh runs");
        assert_eq!(r.code, Some(7));
        if Path::new(GNU_TIME).is_file() {
            assert!(r.max_rss > 0);
        }
    }

    #[test]
    fn reads_gnu_time_peak_memory() {
        let report = "\tUser time (seconds): 0.00\n\tMaximum resident set size (kbytes): 3456\n\tExit status: 0\n";
        assert_eq!(max_rss_kib(report), Some(3456));
        assert_eq!(max_rss_kib("nothing"), None);
    }

    #[test]
    fn median_picks_the_middle_run() {
        let run = |ms| RunStats {
            wall: Duration::from_millis(ms),
            max_rss: ms,
            code: Some(0),
        };
        assert_eq!(median(vec![run(30), run(10), run(20)]), Some(run(20)));
        assert_eq!(median(Vec::new()), None);
    }

    /// area_focal runs in the Sobol mode against a Sobol reference with a seed of its own; other
    /// scenes in POV-Ray's mode.
    #[test]
    fn area_focal_uses_the_sobol_mode() {
        let args = |name: &str| -> Vec<String> {
            whitted_args(
                Path::new(&format!("o/{name}.pov")),
                Path::new("o/x.png"),
                8,
                6,
            )
            .into_iter()
            .map(|a| a.to_string_lossy().into_owned())
            .collect()
        };
        let a = args("area_focal");
        let i = a.iter().position(|x| x == "--samples").expect("Sobol mode");
        assert_eq!(a[i + 1], "8");
        assert!(!args("whitted").contains(&"--samples".to_string()));
        let r = sobol_reference("area_focal").expect("own reference");
        assert!(r.contains(&"--seed") && !r.contains(&"0"));
        assert!(sobol_reference("csg").is_none());
    }

    #[test]
    fn table_and_plot_hold_every_measurement() {
        let rows = vec![
            Row {
                name: "a".into(),
                whitted: Some(measured(0.5, Some(0.01))),
                povray: Some(measured(2.0, Some(0.005))),
                note: String::new(),
            },
            Row {
                name: "b<c".into(),
                whitted: None,
                povray: Some(measured(1.0, None)),
                note: "skipped".into(),
            },
        ];
        let md = markdown(&rows, 100, 100);
        assert!(md.contains("| a | 0.500 | 2.000 | 4.00× |"), "{md}");
        assert!(md.contains("| 6.00 | 1.50 | 0.0100 | 0.0050 |"), "{md}");
        assert!(md.contains("| b<c | – | 1.000 | – |"), "{md}");
        let plot = svg(&rows);
        // Points only where a FLIP exists: a's two.
        assert_eq!(plot.matches("<circle").count(), 2 + 2, "{plot}");
        assert!(!plot.contains("b<c"));
    }

    #[test]
    fn ray_counts_from_both_reports() {
        let ours = "Pixels:  19200   Samples: 19200\nRays:            126782   Max Level: 10\n\
                    Rays per second: 6876397 (1.04 Mpx/s)\n";
        assert_eq!(whitted_rays(ours), Some(126782));
        let theirs = "Rays:              84837   Saved:   18640   Max Level: 10/10\n\
                      Shadow Ray Tests:             87643   Succeeded:   46262\n";
        assert_eq!(povray_rays(theirs), Some(84837 + 87643));
        assert_eq!(povray_rays("Rays: 5\n"), None);
    }

    /// Writes the suite's scenes to `$WHITTED_BENCH_SCENES` (for timing renders by hand).
    #[test]
    #[ignore = "writes files; run by hand"]
    fn write_suite_scenes() {
        let dir =
            std::env::var("WHITTED_BENCH_SCENES").unwrap_or_else(|_| "target/bench-scenes".into());
        std::fs::create_dir_all(&dir).expect("create dir");
        for s in suite() {
            std::fs::write(Path::new(&dir).join(format!("{}.pov", s.name)), &s.text)
                .expect("write");
        }
    }
}
