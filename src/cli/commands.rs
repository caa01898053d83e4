//! What each subcommand does, on top of the library stages.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use super::args::{CheckArgs, Command};
use super::settings::{Frame, OutputType, Settings};
use crate::diagnostics::{Diagnostic, SourceMap, has_errors, render_report};
use crate::eval::{EvalOptions, EvalOutput};
use crate::render::Image;
use crate::stats::{self, Phase, Report};

/// The scene `whitted render` draws when it is given none.
pub const BUILTIN_SCENE: &str = include_str!("../../examples/whitted.pov");

/// Exit status for a scene that uses features whitted cannot render (the corpus relies on it).
pub const EXIT_UNSUPPORTED: u8 = 3;

fn print_diagnostics(sources: &SourceMap, diags: &[Diagnostic], show_warnings: bool) {
    let fancy = std::io::stderr().is_terminal();
    for d in diags {
        if !d.is_error() && !show_warnings {
            continue;
        }
        eprint!("{}", render_report(sources, d, fancy));
    }
}

/// Reads the scene text (or the built-in scene) into a fresh source map.
fn load(input: Option<&Path>) -> Result<(SourceMap, crate::diagnostics::FileId), String> {
    let mut sources = SourceMap::new();
    let id = match input {
        Some(p) => {
            let text = crate::syntax::read_source(p)
                .map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            sources.add(p.to_path_buf(), text)
        }
        None => sources.add(PathBuf::from("<built-in whitted.pov>"), BUILTIN_SCENE),
    };
    Ok((sources, id))
}

fn eval_options(s: &Settings, frame: &Frame) -> EvalOptions {
    EvalOptions {
        library_paths: s.library_paths.clone(),
        declares: s.declares.clone(),
        image_width: s.width,
        image_height: s.height,
        clock: frame.clock,
        clock_delta: frame.clock_delta,
        clock_on: s.is_animation(),
        frame_number: frame.number,
        initial_frame: s.initial_frame,
        final_frame: s.final_frame,
        initial_clock: s.initial_clock,
        final_clock: s.final_clock,
        version: s.version,
        debug_to_stderr: s.debug_stream,
    }
}

/// Parses and evaluates a scene for one frame, printing diagnostics unless `quiet`.
fn evaluate(s: &Settings, frame: &Frame, quiet: bool) -> Result<(SourceMap, EvalOutput), ExitCode> {
    let (mut sources, id) = load(s.input.as_deref()).map_err(|e| {
        if !quiet {
            eprintln!("whitted: {e}");
        }
        ExitCode::FAILURE
    })?;
    let out = crate::eval::evaluate(&mut sources, id, &eval_options(s, frame));
    if !quiet {
        print_diagnostics(&sources, &out.diagnostics, s.warning_stream);
    }
    if has_errors(&out.diagnostics) || out.scene.is_none() {
        return Err(ExitCode::FAILURE);
    }
    Ok((sources, out))
}

/// `whitted render` and the POV-Ray-style command line (spread over MPI ranks when started by
/// `mpirun` and built with the `mpi` feature).
pub fn render(s: Settings) -> ExitCode {
    if let Err(e) = s.check_region().and_then(|_| s.check_size()) {
        eprintln!("whitted: {e}");
        return ExitCode::from(2);
    }
    let frames = s.frames();
    if frames.is_empty() {
        eprintln!("whitted: the frame subset selects no frames");
        return ExitCode::from(2);
    }
    if let Some(n) = s.threads {
        // The render has its own pool of `n` threads, but the BVH build and the PNG encoding run
        // on rayon's global pool, which would otherwise take every core: `--threads` bounds all
        // of the work. An error means the global pool exists already (a second call), which is
        // harmless.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global();
    }
    #[cfg(feature = "mpi")]
    if super::mpi::launched_by_mpirun() {
        return super::mpi::render(&s, &frames);
    }
    for frame in &frames {
        let code = render_frame(&s, frame);
        if code != ExitCode::SUCCESS {
            return code;
        }
    }
    ExitCode::SUCCESS
}

/// A frame evaluated and lowered, ready to render.
pub(super) struct Prepared {
    pub scene: crate::render::Scene,
    /// The statistics so far: size and the parse/evaluate/lower/BVH times.
    pub report: Report,
}

/// Parses, evaluates and lowers the scene for one frame. `quiet`: print no diagnostics (the other
/// MPI ranks, which repeat rank 0's work).
pub(super) fn prepare(s: &Settings, frame: &Frame, quiet: bool) -> Result<Prepared, ExitCode> {
    let t0 = Instant::now();
    let parse0 = stats::accumulated(Phase::Parse);
    let mut settings = s.clone();
    if quiet {
        settings.debug_stream = false;
        settings.warning_stream = false;
    }
    let s = &settings;
    let (sources, out) = evaluate(s, frame, quiet)?;
    let Some(desc) = out.scene else {
        return Err(ExitCode::FAILURE);
    };
    let t_eval = t0.elapsed();
    let t_parse = stats::accumulated(Phase::Parse) - parse0;
    let bvh0 = stats::accumulated(Phase::BuildBvh);
    let lower_opts = crate::lower::LowerOptions {
        strict: !s.allow_unsupported,
        remove_bounds: s.remove_bounds,
        quick_colors: s.quality <= 5,
    };
    let (scene, diags) = crate::lower::lower(&desc, &lower_opts);
    let t_bvh = stats::accumulated(Phase::BuildBvh) - bvh0;
    if !quiet {
        print_diagnostics(&sources, &diags, s.warning_stream);
    }
    let unsupported: Vec<&Diagnostic> = diags
        .iter()
        .filter(|d| d.message.starts_with("unsupported"))
        .collect();
    if !quiet {
        for d in &unsupported {
            // One plain line per feature, for scripts (and the corpus) to read.
            eprintln!("{}", d.message);
        }
    }
    let failed = || {
        if unsupported.is_empty() {
            ExitCode::FAILURE
        } else {
            ExitCode::from(EXIT_UNSUPPORTED)
        }
    };
    let Some(mut scene) = scene else {
        return Err(failed());
    };
    if has_errors(&diags) {
        return Err(failed());
    }
    scene.settings.quality = crate::render::scene::Quality::level(s.quality);
    let t_lower = t0.elapsed() - t_eval;
    let mut report = Report {
        width: s.width,
        height: s.height,
        threads: s.threads.unwrap_or_else(rayon::current_num_threads),
        processes: 1,
        ..Report::default()
    };
    report.set(Phase::Parse, t_parse);
    report.set(Phase::Evaluate, t_eval.saturating_sub(t_parse));
    report.set(Phase::BuildBvh, t_bvh);
    report.set(Phase::Lower, t_lower.saturating_sub(t_bvh));
    Ok(Prepared { scene, report })
}

/// The renderer's options for these settings.
pub(super) fn render_options(s: &Settings) -> crate::render::RenderOptions {
    let mut options = crate::render::RenderOptions::new(s.width, s.height);
    options.threads = s.threads;
    // Settings give inclusive bounds; the renderer takes end-exclusive ones.
    options.region = s.region().map(|(x0, y0, x1, y1)| (x0, y0, x1 + 1, y1 + 1));
    if s.antialias {
        options.antialias.threshold = Some(s.aa_threshold);
    }
    options.antialias.depth = s.aa_depth;
    options.antialias.jitter = if s.jitter { s.jitter_amount } else { 0.0 };
    options.antialias.method = s.aa_method;
    options.antialias.gamma = s.aa_gamma;
    options.sobol = super::sampling_mode::sobol_options(s);
    options
}

/// A region rendered alone is written as POV-Ray 3.7 writes it: the full frame, opaque black
/// outside the region.
pub(super) fn full_frame(image: Image, width: u32, height: u32) -> Image {
    if image.offset == (0, 0) && (image.width, image.height) == (width, height) {
        return image;
    }
    let mut full = Image::new(width, height, image.gamma);
    full.pixels.fill([0.0, 0.0, 0.0, 1.0]);
    let (ox, oy) = image.offset;
    for y in 0..image.height.min(height.saturating_sub(oy)) {
        let w = image.width.min(width.saturating_sub(ox)) as usize;
        let src = (y * image.width) as usize;
        let dst = ((oy + y) * width + ox) as usize;
        full.pixels[dst..dst + w].copy_from_slice(&image.pixels[src..src + w]);
    }
    full
}

/// Writes a frame's image (if the settings ask for a file), returning the time it took.
pub(super) fn write_image(s: &Settings, frame: &Frame, image: Image) -> Result<Duration, ExitCode> {
    let t0 = Instant::now();
    let Some(path) = &frame.output else {
        return Ok(t0.elapsed());
    };
    let image = full_frame(image, s.width, s.height);
    let res = match s.output_type {
        OutputType::Png => crate::render::output::write_png(
            path,
            &image,
            &crate::render::output::OutputOptions {
                bit_depth: s.bits_per_color,
                alpha: s.alpha,
                gamma: match s.file_gamma {
                    None => crate::render::output::FileGamma::Srgb,
                    Some(g) => crate::render::output::FileGamma::Power(g),
                },
            },
        ),
        OutputType::Exr => crate::render::output::write_exr(path, &image),
    };
    match res {
        Ok(()) => Ok(t0.elapsed()),
        Err(e) => {
            eprintln!("whitted: cannot write {}: {e}", path.display());
            Err(ExitCode::FAILURE)
        }
    }
}

fn render_frame(s: &Settings, frame: &Frame) -> ExitCode {
    let Prepared { scene, mut report } = match prepare(s, frame, false) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let options = render_options(s);
    let show = s
        .show_progress
        .unwrap_or_else(|| std::io::stderr().is_terminal());
    // Counting switches off the tracer's fast paths (the Whitted scene at 240x180: 282 M
    // instructions without, 512 M with), so the progress bar does not ask for it: it shows pixels
    // per second, and rays per second only when `--stats` counts them anyway.
    stats::set_enabled(s.stats);
    let t_render = Instant::now();
    let (image, counts) = super::progress::render_with_progress(&scene, &options, show);
    report.set(Phase::Render, t_render.elapsed());
    report.pixels = u64::from(image.width) * u64::from(image.height);
    report.counts = counts;
    match write_image(s, frame, image) {
        Ok(t) => report.set(Phase::Write, t),
        Err(code) => return code,
    }
    if s.stats {
        eprint!("{report}");
    }
    ExitCode::SUCCESS
}

/// `whitted check`: parse and evaluate, then a one-line summary.
pub fn check(c: &CheckArgs) -> ExitCode {
    let mut s = Settings {
        input: Some(c.scene.clone()),
        library_paths: c.include_path.clone(),
        ..Settings::default()
    };
    for d in &c.declare {
        if let Err(e) = s.apply_ini_key("Declare", d) {
            eprintln!("whitted: {e}");
            return ExitCode::from(2);
        }
    }
    s.debug_stream = true;
    let frame = &s.frames()[0];
    let (sources, out) = match evaluate(&s, frame, false) {
        Ok(v) => v,
        Err(code) => return code,
    };
    let Some(desc) = out.scene else {
        return ExitCode::FAILURE;
    };
    let (_, diags) = crate::lower::lower(
        &desc,
        &crate::lower::LowerOptions {
            strict: false,
            remove_bounds: true,
            quick_colors: false,
        },
    );
    let unsupported: Vec<&Diagnostic> = diags
        .iter()
        .filter(|d| d.message.starts_with("unsupported"))
        .collect();
    print_diagnostics(&sources, &diags, true);
    let cam = &desc.camera;
    let kind = match cam.kind {
        crate::desc::CameraKind::Perspective => "perspective",
        crate::desc::CameraKind::Orthographic => "orthographic",
        crate::desc::CameraKind::Unsupported(_) => "unsupported",
    };
    let warnings = out.diagnostics.iter().filter(|d| !d.is_error()).count();
    println!(
        "{}: ok: {} objects, {} lights, {} camera at <{}, {}, {}>{}{}",
        c.scene.display(),
        desc.objects.len(),
        desc.lights.len(),
        kind,
        cam.location.x,
        cam.location.y,
        cam.location.z,
        if warnings > 0 {
            format!(", {warnings} warnings")
        } else {
            String::new()
        },
        if unsupported.is_empty() {
            String::new()
        } else {
            format!(", {} unsupported features", unsupported.len())
        }
    );
    ExitCode::SUCCESS
}

/// Prints to stdout, ignoring a closed pipe (`whitted compare a b | head -1` must not panic).
fn print_stdout(v: &dyn std::fmt::Display) {
    use std::io::Write;
    let _ = write!(std::io::stdout(), "{v}");
}

/// The subcommands implemented in other modules.
pub fn other(cmd: Command) -> ExitCode {
    match cmd {
        Command::Compare(a) => match crate::compare::run_compare(&a) {
            Ok(r) => {
                print_stdout(&r);
                ExitCode::from(r.exit_code())
            }
            Err(e) => {
                eprintln!("whitted: {e}");
                ExitCode::from(e.exit_code())
            }
        },
        Command::Crosscheck(a) => match crate::compare::run_crosscheck(&a) {
            Ok(r) => {
                print_stdout(&r);
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("whitted: {e}");
                ExitCode::from(e.exit_code())
            }
        },
        Command::Corpus(a) => match crate::corpus::run_corpus(&a) {
            Ok(r) => {
                print_stdout(&r);
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("whitted: {e}");
                ExitCode::from(e.exit_code())
            }
        },
        Command::Bench(a) => super::bench::run(&a),
        Command::BenchSampling(a) => super::bench_sampling::run(&a),
        Command::Stress(a) => crate::stress::run(&a),
        Command::Render(_) | Command::Check(_) | Command::Completions { .. } => ExitCode::FAILURE,
    }
}
