//! What each subcommand does, on top of the library stages.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use super::args::{CheckArgs, Command};
use super::settings::{Frame, OutputType, Settings};
use crate::diagnostics::{Diagnostic, SourceMap, has_errors, render_report};
use crate::eval::{EvalOptions, EvalOutput};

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
            let text = std::fs::read_to_string(p)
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

/// Parses and evaluates a scene for one frame, printing diagnostics.
fn evaluate(s: &Settings, frame: &Frame) -> Result<(SourceMap, EvalOutput), ExitCode> {
    let (mut sources, id) = load(s.input.as_deref()).map_err(|e| {
        eprintln!("whitted: {e}");
        ExitCode::FAILURE
    })?;
    let out = crate::eval::evaluate(&mut sources, id, &eval_options(s, frame));
    print_diagnostics(&sources, &out.diagnostics, s.warning_stream);
    if has_errors(&out.diagnostics) || out.scene.is_none() {
        return Err(ExitCode::FAILURE);
    }
    Ok((sources, out))
}

/// `whitted render` and the POV-Ray-style command line.
pub fn render(s: Settings) -> ExitCode {
    let frames = s.frames();
    if frames.is_empty() {
        eprintln!("whitted: the frame subset selects no frames");
        return ExitCode::from(2);
    }
    for frame in &frames {
        let code = render_frame(&s, frame);
        if code != ExitCode::SUCCESS {
            return code;
        }
    }
    ExitCode::SUCCESS
}

fn render_frame(s: &Settings, frame: &Frame) -> ExitCode {
    let t0 = Instant::now();
    let (sources, out) = match evaluate(s, frame) {
        Ok(v) => v,
        Err(code) => return code,
    };
    let Some(desc) = out.scene else {
        return ExitCode::FAILURE;
    };
    let t_parse = t0.elapsed();
    let lower_opts = crate::lower::LowerOptions {
        strict: !s.allow_unsupported,
        remove_bounds: s.remove_bounds,
    };
    let (scene, diags) = crate::lower::lower(&desc, &lower_opts);
    print_diagnostics(&sources, &diags, s.warning_stream);
    let unsupported: Vec<&Diagnostic> = diags
        .iter()
        .filter(|d| d.message.starts_with("unsupported"))
        .collect();
    for d in &unsupported {
        // One plain line per feature, for scripts (and the corpus) to read.
        eprintln!("{}", d.message);
    }
    let Some(scene) = scene else {
        return if unsupported.is_empty() {
            ExitCode::FAILURE
        } else {
            ExitCode::from(EXIT_UNSUPPORTED)
        };
    };
    if has_errors(&diags) {
        return if unsupported.is_empty() {
            ExitCode::FAILURE
        } else {
            ExitCode::from(EXIT_UNSUPPORTED)
        };
    }
    let t_lower = t0.elapsed();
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
    let show = s
        .show_progress
        .unwrap_or_else(|| std::io::stderr().is_terminal());
    let image = super::progress::render_with_progress(&scene, &options, show);
    let t_render = t0.elapsed();
    if let Some(path) = &frame.output {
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
        if let Err(e) = res {
            eprintln!("whitted: cannot write {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
    }
    if s.stats {
        eprintln!("Parse and evaluate: {:>9.3} s", t_parse.as_secs_f64());
        eprintln!(
            "Lower:              {:>9.3} s",
            (t_lower - t_parse).as_secs_f64()
        );
        eprintln!(
            "Render:             {:>9.3} s",
            (t_render - t_lower).as_secs_f64()
        );
        let px = u64::from(image.width) * u64::from(image.height);
        let secs = (t_render - t_lower).as_secs_f64().max(1e-9);
        eprintln!(
            "Pixels:             {px:>9} ({:.2} Mpx/s)",
            px as f64 / secs / 1e6
        );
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
    let (sources, out) = match evaluate(&s, frame) {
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
        Command::Render(_) | Command::Check(_) | Command::Completions { .. } => ExitCode::FAILURE,
    }
}
