//! The like-with-like protocol: render at 4× the size without anti-aliasing, box-filter 4×4 down in
//! linear light, then compare with FLIP. Both renderers go through the same steps, so differences in
//! anti-aliasing strategy do not count as differences.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use super::CompareError;
use super::image::{self, Image};
use super::process::{RunOutcome, run_with_timeout};

/// Supersampling factor per axis.
pub const SUPERSAMPLE: u32 = 4;

/// The default POV-Ray include directory of the Debian package `povray-includes`.
pub const POVRAY_INCLUDE_DIR: &str = "/usr/share/povray-3.7/include";

/// A renderer and the program that runs it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Renderer {
    /// POV-Ray 3.7 (`povray`).
    Povray(PathBuf),
    /// whitted's own `render` subcommand.
    Whitted(PathBuf),
}

impl Renderer {
    /// "POV-Ray" or "whitted".
    pub fn name(&self) -> &'static str {
        match self {
            Renderer::Povray(_) => "POV-Ray",
            Renderer::Whitted(_) => "whitted",
        }
    }
}

/// One scene to render under the protocol.
#[derive(Debug, Clone)]
pub struct RenderRequest {
    pub scene: PathBuf,
    /// Final (compared) size; the renderers run at [`SUPERSAMPLE`] times this.
    pub width: u32,
    pub height: u32,
    /// Library paths (`+L` for POV-Ray, `--include-path` for whitted).
    pub include_paths: Vec<PathBuf>,
    /// Kill the renderer after this long.
    pub timeout: Option<Duration>,
    /// Passed through to POV-Ray as they are (e.g. `Declare=Foo=1`, `+KFF10`).
    pub povray_args: Vec<String>,
    /// Passed through to `whitted render`.
    pub whitted_args: Vec<String>,
    /// `Some((n, last))` when the arguments make both renderers write frame `n` of an animation
    /// ending at frame `last`: they then append the frame number to the output name
    /// ([`frame_path`]), and [`render`] reads that file.
    pub frame: Option<(i64, i64)>,
}

impl RenderRequest {
    /// A request with no include paths, time limit or extra arguments.
    pub fn new(scene: impl Into<PathBuf>, width: u32, height: u32) -> RenderRequest {
        RenderRequest {
            scene: scene.into(),
            width,
            height,
            include_paths: Vec::new(),
            timeout: None,
            povray_args: Vec::new(),
            whitted_args: Vec::new(),
            frame: None,
        }
    }

    /// The scene's directory, used as working directory: POV-Ray searches it for includes.
    pub fn scene_dir(&self) -> PathBuf {
        match self.scene.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        }
    }
}

/// The command line that renders `request` with `renderer` into `output` (a 16-bit PNG at 4× size),
/// run in the scene's directory.
pub fn render_command(renderer: &Renderer, request: &RenderRequest, output: &Path) -> Command {
    let scene = absolute(&request.scene);
    let (w, h) = (request.width * SUPERSAMPLE, request.height * SUPERSAMPLE);
    let mut command;
    match renderer {
        Renderer::Povray(program) => {
            command = Command::new(program);
            command.arg(format!("+I{}", scene.display()));
            command.arg(format!("+O{}", output.display()));
            command.args([format!("+W{w}"), format!("+H{h}")]);
            // No display window, no console streams, no anti-aliasing, 16-bit PNG.
            command.args(["-D", "-GA", "-A", "+FN16"]);
            for dir in &request.include_paths {
                command.arg(format!("+L{}", absolute(dir).display()));
            }
            command.args(&request.povray_args);
        }
        Renderer::Whitted(program) => {
            command = Command::new(program);
            command.arg("render").arg(&scene);
            command.args(["--width", &w.to_string(), "--height", &h.to_string()]);
            command.arg("--output").arg(output);
            command.args(["--bit-depth", "16"]);
            for dir in &request.include_paths {
                command.arg("--include-path").arg(absolute(dir));
            }
            command.args(&request.whitted_args);
        }
    }
    command.current_dir(absolute(&request.scene_dir()));
    command
}

/// The result of rendering one scene with one renderer under the protocol.
#[derive(Debug, Clone)]
pub struct ProtocolRender {
    pub outcome: RunOutcome,
    /// The box-filtered image at the requested size; `None` when the render failed or wrote nothing.
    pub image: Option<Image>,
}

/// Renders `request` with `renderer`, writing the full-size image to `full_output`, and box-filters it
/// down. A renderer that fails is not an error here (the outcome says what happened); failing to start
/// the program is.
pub fn render(
    renderer: &Renderer,
    request: &RenderRequest,
    full_output: &Path,
) -> Result<ProtocolRender, CompareError> {
    let full_output = absolute(full_output);
    let _ = std::fs::remove_file(&full_output);
    let mut command = render_command(renderer, request, &full_output);
    let program = match renderer {
        Renderer::Povray(p) | Renderer::Whitted(p) => p.clone(),
    };
    let outcome = run_with_timeout(&mut command, request.timeout)
        .map_err(|source| CompareError::Spawn { program, source })?;
    if let Some((n, last)) = request.frame {
        let numbered = frame_path(&full_output, n, last);
        if numbered.exists() {
            let _ = std::fs::rename(&numbered, &full_output);
        }
    }
    let image = if outcome.success() && full_output.exists() {
        image::load(&full_output)
            .ok()
            .map(|full| image::box_downsample_linear(&full, SUPERSAMPLE))
    } else {
        None
    };
    Ok(ProtocolRender { outcome, image })
}

/// The file an animation frame is written to when the output is `output`: the frame number
/// appended to the stem with as many digits as the last frame number has (`out01.png` for frame 1
/// of 51), POV-Ray 3.7's rule, which `whitted render` follows.
pub fn frame_path(output: &Path, frame: i64, last: i64) -> PathBuf {
    let digits = last.abs().to_string().len();
    let stem = output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = output
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    output.with_file_name(format!("{stem}{frame:0digits$}{ext}"))
}

/// Like [`render`], but a failure (non-zero exit, timeout, no image) becomes an error carrying stderr.
pub fn render_or_fail(
    renderer: &Renderer,
    request: &RenderRequest,
    full_output: &Path,
) -> Result<(Image, RunOutcome), CompareError> {
    let result = render(renderer, request, full_output)?;
    match result.image {
        Some(image) => Ok((image, result.outcome)),
        None => {
            let outcome = &result.outcome;
            let reason = if outcome.timed_out {
                format!("timed out after {:.1} s", outcome.wall.as_secs_f64())
            } else if let Some(code) = outcome.code().filter(|&c| c != 0) {
                format!("exit status {code}")
            } else if let Some(signal) = outcome.signal() {
                format!("killed by signal {signal}")
            } else {
                format!("no readable image at {}", full_output.display())
            };
            Err(CompareError::RenderFailed {
                renderer: renderer.name(),
                scene: request.scene.clone(),
                reason,
                stderr: outcome.stderr.clone(),
            })
        }
    }
}

/// `povray` from an explicit path, or from `PATH`. `None` when it is not installed.
pub fn find_povray(explicit: Option<&Path>) -> Option<PathBuf> {
    if let Some(path) = explicit {
        return path.is_file().then(|| path.to_path_buf());
    }
    find_on_path("povray")
}

/// The first `name` in a `PATH` directory that is a file.
pub fn find_on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join(name))
        .find(|p| p.is_file())
}

/// The whitted binary to run: the explicit one, else the running executable.
pub fn whitted_program(explicit: Option<&Path>) -> PathBuf {
    explicit
        .map(Path::to_path_buf)
        .or_else(|| std::env::current_exe().ok())
        .unwrap_or_else(|| PathBuf::from("whitted"))
}

/// `path` made absolute against the current directory (without resolving symbolic links).
pub fn absolute(path: &Path) -> PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(command: &Command) -> Vec<String> {
        command
            .get_args()
            .map(|a| a.to_string_lossy().into_owned())
            .collect()
    }

    #[test]
    fn povray_command_line() {
        let mut request = RenderRequest::new("/scenes/a/b.pov", 40, 30);
        request.include_paths.push(PathBuf::from("/inc"));
        request.povray_args.push("Declare=X=2".into());
        let command = render_command(
            &Renderer::Povray("povray".into()),
            &request,
            Path::new("/o/x.png"),
        );
        assert_eq!(
            args(&command),
            [
                "+I/scenes/a/b.pov",
                "+O/o/x.png",
                "+W160",
                "+H120",
                "-D",
                "-GA",
                "-A",
                "+FN16",
                "+L/inc",
                "Declare=X=2"
            ]
        );
        assert_eq!(command.get_current_dir(), Some(Path::new("/scenes/a")));
    }

    #[test]
    fn whitted_command_line() {
        let mut request = RenderRequest::new("/scenes/b.pov", 10, 20);
        request.include_paths.push(PathBuf::from("/inc"));
        let command = render_command(
            &Renderer::Whitted("/bin/whitted".into()),
            &request,
            Path::new("/o/y.png"),
        );
        assert_eq!(
            args(&command),
            [
                "render",
                "/scenes/b.pov",
                "--width",
                "40",
                "--height",
                "80",
                "--output",
                "/o/y.png",
                "--bit-depth",
                "16",
                "--include-path",
                "/inc"
            ]
        );
        assert_eq!(command.get_current_dir(), Some(Path::new("/scenes")));
    }

    #[test]
    fn render_downsamples_what_the_program_writes() {
        // A fake renderer: a shell script that copies a prepared 4x image to the output path.
        let dir = std::env::temp_dir().join(format!("whitted-protocol-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let full = Image::from_fn(8, 4, |x, _| if x % 2 == 0 { [1.0; 3] } else { [0.0; 3] });
        let prepared = dir.join("prepared.png");
        full.save_rgb16(&prepared).unwrap();
        let script = dir.join("fake-renderer");
        std::fs::write(
            &script,
            format!(
                "#!/bin/sh\nfor a in \"$@\"; do case $a in +O*) cp {} \"${{a#+O}}\";; esac; done\n",
                prepared.display()
            ),
        )
        .unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755)).unwrap();
        let request = RenderRequest::new(dir.join("scene.pov"), 2, 1);
        let out = dir.join("out.png");
        let (image, outcome) =
            render_or_fail(&Renderer::Povray(script.clone()), &request, &out).unwrap();
        assert!(outcome.success());
        assert_eq!((image.width, image.height), (2, 1));
        assert!((image.get(0, 0)[0] - super::super::srgb::encode(0.5)).abs() < 1e-4);

        // A renderer that fails reports its stderr.
        std::fs::write(&script, "#!/bin/sh\necho 'Parse Error: boom' >&2\nexit 1\n").unwrap();
        let err = render_or_fail(&Renderer::Povray(script), &request, &out).unwrap_err();
        let message = err.to_string();
        assert!(
            message.contains("exit status 1") && message.contains("boom"),
            "{message}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
