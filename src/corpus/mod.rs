//! `whitted corpus`: render a folder of scenes (by default POV-Ray's sample scenes) with whitted and
//! POV-Ray under the like-with-like protocol, classify every outcome, and write CSV, Markdown and HTML
//! reports.
//!
//! - [`classify`]: whitted's exit status and stderr → [`Outcome`];
//! - [`cache`]: POV-Ray renders cached by scene file and options;
//! - [`report`]: the three report formats and the headline.

pub mod animation;
pub mod cache;
pub mod classify;
pub mod report;

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

pub use classify::Outcome;
pub use report::{Headline, SceneResult};

use crate::compare::image;
use crate::compare::protocol::{self, POVRAY_INCLUDE_DIR, RenderRequest, Renderer};
use crate::compare::{CompareError, flip};
use cache::{CachedRender, PovrayCache};

/// Where Debian's `povray-examples` package puts the sample scenes.
pub const DEFAULT_SCENE_DIRS: [&str; 2] = [
    "/usr/share/povray-3.7/scenes",
    "/usr/share/doc/povray/examples",
];

/// Arguments of `whitted corpus`.
#[derive(Debug, Clone, clap::Args)]
pub struct CorpusArgs {
    /// Folder searched (recursively) for .pov scenes [default: the installed POV-Ray sample scenes].
    pub dir: Option<PathBuf>,
    /// Scenes rendered at the same time.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Per-renderer time limit per scene, in seconds; slower renders are killed.
    #[arg(long, default_value_t = 60.0, value_name = "SECS")]
    pub timeout: f64,
    /// Width of the compared images (renders are 4 times larger, without anti-aliasing).
    #[arg(long, default_value_t = 160)]
    pub width: u32,
    /// Height of the compared images.
    #[arg(long, default_value_t = 120)]
    pub height: u32,
    /// Folder for corpus.csv, summary.md, index.html and the thumbnails.
    #[arg(long, default_value = "corpus-report", value_name = "DIR")]
    pub out: PathBuf,
    /// Only scenes whose path (relative to DIR) contains this text.
    #[arg(long, value_name = "TEXT")]
    pub filter: Option<String>,
    /// The POV-Ray executable (default: `povray` on PATH; without it no FLIP figures are computed).
    #[arg(long, value_name = "PATH")]
    pub povray: Option<PathBuf>,
    /// Folder of cached POV-Ray renders [default: ~/.cache/whitted/povray].
    #[arg(long, value_name = "DIR")]
    pub cache: Option<PathBuf>,
    /// Extra library paths for #include (POV-Ray's include folder is always added).
    #[arg(long = "include-path", value_name = "DIR")]
    pub include_paths: Vec<PathBuf>,
    /// Passed through to POV-Ray (e.g. `Declare=Detail=2`, `+KFF10`); repeatable.
    #[arg(long = "povray-arg", value_name = "ARG", allow_hyphen_values = true)]
    pub povray_args: Vec<String>,
    /// Passed through to `whitted render`; repeatable.
    #[arg(long = "whitted-arg", value_name = "ARG", allow_hyphen_values = true)]
    pub whitted_args: Vec<String>,
    /// Print nothing while running (normally one line per scene on stderr).
    #[arg(long)]
    pub quiet: bool,
    /// The whitted executable to test (default: this one).
    #[arg(long, value_name = "PATH", hide = true)]
    pub whitted: Option<PathBuf>,
}

impl CorpusArgs {
    /// Arguments for `dir` with the command's defaults.
    pub fn new(dir: impl Into<PathBuf>, out: impl Into<PathBuf>) -> CorpusArgs {
        CorpusArgs {
            dir: Some(dir.into()),
            jobs: 2,
            timeout: 60.0,
            width: 160,
            height: 120,
            out: out.into(),
            filter: None,
            povray: None,
            cache: None,
            include_paths: Vec::new(),
            povray_args: Vec::new(),
            whitted_args: Vec::new(),
            quiet: true,
            whitted: None,
        }
    }
}

/// Errors that stop a corpus run as a whole (a scene's failure is a result, not an error).
#[derive(Debug, thiserror::Error)]
pub enum CorpusError {
    #[error(
        "no scene folder given and the POV-Ray sample scenes are not installed (Debian package `povray-examples`)"
    )]
    NoSceneDir,
    #[error("no .pov scenes under {}", .0.display())]
    NoScenes(PathBuf),
    #[error(transparent)]
    Compare(#[from] CompareError),
}

impl CorpusError {
    /// The process exit status: 2.
    pub fn exit_code(&self) -> u8 {
        2
    }
}

/// The results of a corpus run and where the reports went.
#[derive(Debug, Clone)]
pub struct CorpusReport {
    pub dir: PathBuf,
    pub results: Vec<SceneResult>,
    pub povray_available: bool,
    pub csv: PathBuf,
    pub markdown: PathBuf,
    pub html: PathBuf,
}

impl CorpusReport {
    /// The counts of the headline.
    pub fn headline(&self) -> Headline {
        report::headline(&self.results)
    }
}

/// The sample-scene folder of the installed `povray-examples` package, if any.
pub fn default_scene_dir() -> Option<PathBuf> {
    DEFAULT_SCENE_DIRS
        .iter()
        .map(PathBuf::from)
        .find(|d| d.is_dir())
}

/// Every `.pov` file under `dir` (following symbolic links), sorted by path.
pub fn find_scenes(dir: &Path) -> Vec<PathBuf> {
    let mut scenes = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("pov"))
            {
                scenes.push(path);
            }
        }
    }
    scenes.sort();
    scenes
}

/// Runs the corpus: every scene through both renderers, `args.jobs` at a time, then the reports.
pub fn run_corpus(args: &CorpusArgs) -> Result<CorpusReport, CorpusError> {
    let dir = match &args.dir {
        Some(d) => d.clone(),
        None => default_scene_dir().ok_or(CorpusError::NoSceneDir)?,
    };
    let dir = protocol::absolute(&dir);
    let mut scenes = find_scenes(&dir);
    if let Some(filter) = &args.filter {
        scenes.retain(|s| relative_name(&dir, s).contains(filter.as_str()));
    }
    if scenes.is_empty() {
        return Err(CorpusError::NoScenes(dir));
    }
    let povray = protocol::find_povray(args.povray.as_deref());
    let whitted = protocol::whitted_program(args.whitted.as_deref());
    let cache = PovrayCache::new(args.cache.clone().unwrap_or_else(cache::default_cache_dir));
    let images_dir = args.out.join("images");
    let work_dir = args.out.join("work");
    for d in [&images_dir, &work_dir] {
        std::fs::create_dir_all(d).map_err(|source| CompareError::Io {
            path: d.clone(),
            source,
        })?;
    }
    let mut include_paths = args.include_paths.clone();
    if Path::new(POVRAY_INCLUDE_DIR).is_dir() {
        include_paths.push(PathBuf::from(POVRAY_INCLUDE_DIR));
    }

    let context = SceneContext {
        dir: &dir,
        povray: povray.as_deref(),
        whitted: &whitted,
        cache: &cache,
        images_dir: &images_dir,
        work_dir: &work_dir,
        include_paths: &include_paths,
        args,
    };
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<SceneResult>>> = Mutex::new(vec![None; scenes.len()]);
    std::thread::scope(|scope| {
        for _ in 0..args.jobs.max(1).min(scenes.len()) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(scene) = scenes.get(i) else { break };
                    let result = context.run_scene(scene);
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    if !args.quiet {
                        eprintln!(
                            "[{n}/{}] {}: {}",
                            scenes.len(),
                            result.name,
                            progress_line(&result)
                        );
                    }
                    if let Ok(mut all) = results.lock() {
                        all[i] = Some(result);
                    }
                }
            });
        }
    });
    let results: Vec<SceneResult> = results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .flatten()
        .collect();

    let report = CorpusReport {
        dir,
        povray_available: povray.is_some(),
        csv: args.out.join("corpus.csv"),
        markdown: args.out.join("summary.md"),
        html: args.out.join("index.html"),
        results,
    };
    write(&report.csv, &report::to_csv(&report.results))?;
    write(
        &report.markdown,
        &report::to_markdown(&report.results, report.povray_available),
    )?;
    write(&report.html, &report::to_html(&report.results))?;
    Ok(report)
}

fn write(path: &Path, text: &str) -> Result<(), CompareError> {
    std::fs::write(path, text).map_err(|source| CompareError::Io {
        path: path.to_path_buf(),
        source,
    })
}

fn progress_line(result: &SceneResult) -> String {
    match result.flip {
        Some(stats) => format!("rendered, FLIP {:.4}", stats.mean),
        None => result.outcome.to_string(),
    }
}

/// `scene` relative to `dir` with `/` separators.
fn relative_name(dir: &Path, scene: &Path) -> String {
    let rel = scene.strip_prefix(dir).unwrap_or(scene);
    rel.components()
        .map(|c| c.as_os_str().to_string_lossy())
        .collect::<Vec<_>>()
        .join("/")
}

/// A file-name-safe id for a scene: its relative path with `/` → `__` and without `.pov`.
pub fn scene_id(name: &str) -> String {
    let stem = name.strip_suffix(".pov").unwrap_or(name);
    stem.replace('/', "__")
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The file of the first diagnostic location in miette's output (`╭─[path:line:col]`), resolved
/// against the scene's folder and the include paths.
pub fn first_diagnostic_file(
    stderr: &str,
    scene: &Path,
    include_paths: &[PathBuf],
) -> Option<PathBuf> {
    let text = classify::strip_ansi(stderr);
    let start = text.find("─[")? + "─[".len();
    let location = &text[start..start + text[start..].find(']')?];
    let mut parts = location.rsplitn(3, ':');
    let (_col, _line, path) = (parts.next()?, parts.next()?, parts.next()?);
    let path = Path::new(path);
    if path.is_absolute() {
        return path.is_file().then(|| path.to_path_buf());
    }
    let scene_dir = scene.parent().unwrap_or(Path::new("."));
    std::iter::once(scene_dir)
        .chain(include_paths.iter().map(PathBuf::as_path))
        .map(|d| d.join(path))
        .find(|p| p.is_file())
}

/// Whether whitted's parser rejects the file the first diagnostic points at (else the scene itself).
fn fails_to_parse(stderr: &str, scene: &Path, include_paths: &[PathBuf]) -> bool {
    let file =
        first_diagnostic_file(stderr, scene, include_paths).unwrap_or_else(|| scene.to_path_buf());
    let Ok(text) = std::fs::read_to_string(&file) else {
        return false;
    };
    let mut sources = crate::diagnostics::SourceMap::new();
    let id = sources.add(file, text);
    let (_, diagnostics) = crate::syntax::parse(&sources, id);
    crate::diagnostics::has_errors(&diagnostics)
}

/// What every scene job shares.
struct SceneContext<'a> {
    dir: &'a Path,
    povray: Option<&'a Path>,
    whitted: &'a Path,
    cache: &'a PovrayCache,
    images_dir: &'a Path,
    work_dir: &'a Path,
    include_paths: &'a [PathBuf],
    args: &'a CorpusArgs,
}

impl SceneContext<'_> {
    fn run_scene(&self, scene: &Path) -> SceneResult {
        let name = relative_name(self.dir, scene);
        let id = scene_id(&name);
        let mut request = RenderRequest::new(scene, self.args.width, self.args.height);
        request.include_paths = self.include_paths.to_vec();
        request.timeout = Some(Duration::from_secs_f64(self.args.timeout.max(0.001)));
        request.povray_args = self.args.povray_args.clone();
        request.whitted_args = self.args.whitted_args.clone();
        // Scenes with an animation INI beside them render its first frame (see `animation`).
        if let Some(first) = animation::first_frame(scene) {
            first.apply(&mut request);
        }

        let reference = self
            .povray
            .map(|povray| self.povray_render(&request, povray, &id));

        let full = self.work_dir.join(format!("{id}-whitted-4x.png"));
        let (outcome, whitted_seconds, whitted_image) = match protocol::render(
            &Renderer::Whitted(self.whitted.to_path_buf()),
            &request,
            &full,
        ) {
            Ok(run) => {
                let mut outcome = classify::classify(&run.outcome, run.image.is_some());
                // Diagnostics do not say which stage they come from: re-parse the file the
                // first one points at with whitted's own parser to tell syntax from evaluation.
                if let Outcome::EvalError(message) = &outcome
                    && fails_to_parse(&run.outcome.stderr, scene, self.include_paths)
                {
                    outcome = Outcome::ParseError(message.clone());
                }
                (outcome, Some(run.outcome.wall.as_secs_f64()), run.image)
            }
            Err(e) => (Outcome::RenderFailure(e.to_string()), None, None),
        };
        let _ = std::fs::remove_file(&full);

        let mut result = SceneResult {
            name,
            outcome,
            flip: None,
            whitted_seconds,
            povray_seconds: reference.as_ref().map(|r| r.seconds),
            povray_status: reference
                .as_ref()
                .map_or("not run".to_string(), |r| r.status.clone()),
            povray_thumb: None,
            whitted_thumb: None,
            heatmap_thumb: None,
        };
        let thumb = |suffix: &str| {
            (
                self.images_dir.join(format!("{id}-{suffix}.png")),
                format!("images/{id}-{suffix}.png"),
            )
        };
        let save = |img: &crate::compare::Image, suffix: &str| -> Option<String> {
            let (path, rel) = thumb(suffix);
            img.save_rgb8(&path).ok().map(|_| rel)
        };
        let pov_image = reference.and_then(|r| r.image);
        if let Some(img) = &pov_image {
            result.povray_thumb = save(img, "povray");
        }
        if let Some(img) = &whitted_image {
            result.whitted_thumb = save(img, "whitted");
        }
        if let (Some(p), Some(w)) = (&pov_image, &whitted_image) {
            if let Some(map) = flip::flip(p, w) {
                result.flip = Some(map.stats());
                let (path, rel) = thumb("flip");
                if image::save(&map.heatmap(), &path).is_ok() {
                    result.heatmap_thumb = Some(rel);
                }
            } else {
                result.outcome = Outcome::RenderFailure(format!(
                    "image is {}x{}, POV-Ray's is {}x{}",
                    w.width, w.height, p.width, p.height
                ));
            }
        }
        result
    }

    /// POV-Ray's image for the request, from the cache or rendered (and then cached).
    fn povray_render(&self, request: &RenderRequest, povray: &Path, id: &str) -> CachedRender {
        let key = cache::cache_key(request, povray);
        if let Some(cached) = key.as_deref().and_then(|k| self.cache.load(k)) {
            return cached;
        }
        let full = self.work_dir.join(format!("{id}-povray-4x.png"));
        let rendered =
            match protocol::render(&Renderer::Povray(povray.to_path_buf()), request, &full) {
                Ok(run) => {
                    let status = match (&run.image, run.outcome.timed_out, run.outcome.code()) {
                        (Some(_), _, _) => "ok".to_string(),
                        (None, true, _) => "timeout".to_string(),
                        (None, false, Some(code)) if code != 0 => format!("exit status {code}"),
                        (None, false, _) => "no image".to_string(),
                    };
                    CachedRender {
                        image: run.image,
                        seconds: run.outcome.wall.as_secs_f64(),
                        status,
                    }
                }
                Err(e) => CachedRender {
                    image: None,
                    seconds: 0.0,
                    status: e.to_string(),
                },
            };
        let _ = std::fs::remove_file(&full);
        // A timeout depends on the limit and the machine's load: do not cache it.
        if let Some(key) = key.filter(|_| rendered.status != "timeout") {
            let _ = self.cache.store(&key, &request.scene, &rendered);
        }
        rendered
    }
}

/// Exactly what `whitted corpus` prints on stdout: the headline, outcome counts, the unsupported
/// features by scenes blocked, and where the reports are.
impl fmt::Display for CorpusReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.headline())?;
        if !self.povray_available {
            writeln!(f, "POV-Ray not available: no FLIP figures or speed ratios")?;
        }
        for (kind, n) in report::outcome_counts(&self.results) {
            if n > 0 {
                writeln!(f, "  {kind}: {n}")?;
            }
        }
        let unsupported = report::unsupported_counts(&self.results);
        if !unsupported.is_empty() {
            writeln!(f, "unsupported features (scenes blocked):")?;
            for (feature, n) in unsupported {
                writeln!(f, "  {n:4}  {feature}")?;
            }
        }
        writeln!(f, "CSV: {}", self.csv.display())?;
        writeln!(f, "summary: {}", self.markdown.display())?;
        writeln!(f, "HTML: {}", self.html.display())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scene_ids_are_file_names() {
        assert_eq!(
            scene_id("advanced/balcony/balcony.pov"),
            "advanced__balcony__balcony"
        );
        assert_eq!(scene_id("a b+c.pov"), "a_b_c");
    }

    #[test]
    fn finds_scenes_recursively_and_sorted() {
        let dir = std::env::temp_dir().join(format!("whitted-find-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("b/c")).unwrap();
        for f in ["z.pov", "b/c/y.POV", "b/x.pov", "b/readme.txt"] {
            std::fs::write(dir.join(f), "").unwrap();
        }
        let names: Vec<String> = find_scenes(&dir)
            .iter()
            .map(|s| relative_name(&dir, s))
            .collect();
        assert_eq!(names, ["b/c/y.POV", "b/x.pov", "z.pov"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn arguments_parse_as_a_subcommand() {
        use clap::Parser;
        #[derive(clap::Parser)]
        struct Cli {
            #[command(flatten)]
            args: CorpusArgs,
        }
        let cli = Cli::parse_from(["corpus", "--jobs", "4", "--timeout", "5"]);
        assert_eq!(cli.args.dir, None);
        assert_eq!(
            (
                cli.args.jobs,
                cli.args.timeout,
                cli.args.width,
                cli.args.height
            ),
            (4, 5.0, 160, 120)
        );
        assert_eq!(cli.args.out, PathBuf::from("corpus-report"));
        let cli = Cli::parse_from(["corpus", "scenes", "--filter", "csg"]);
        assert_eq!(cli.args.dir, Some(PathBuf::from("scenes")));
        assert_eq!(cli.args.filter.as_deref(), Some("csg"));
    }

    #[test]
    fn parse_errors_are_told_from_evaluation_errors_by_reparsing() {
        let dir = std::env::temp_dir().join(format!("whitted-reparse-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("inc")).unwrap();
        let scene = dir.join("s.pov");
        std::fs::write(&scene, "#include \"bad.inc\"\nsphere { 0, 1 }\n").unwrap();
        std::fs::write(dir.join("inc/bad.inc"), "sphere { <0, 0 0> 1 \n").unwrap();
        let includes = vec![dir.join("inc")];
        let stderr = "  \u{1b}[31m× unexpected `0`\u{1b}[0m\n    ╭─[bad.inc:1:15]\n";
        assert_eq!(
            first_diagnostic_file(stderr, &scene, &includes),
            Some(dir.join("inc/bad.inc"))
        );
        assert!(fails_to_parse(stderr, &scene, &includes));
        let eval = "  × undeclared identifier\n    ╭─[s.pov:2:10]\n";
        assert_eq!(
            first_diagnostic_file(eval, &scene, &includes),
            Some(scene.clone())
        );
        assert!(!fails_to_parse(eval, &scene, &includes));
        assert!(!fails_to_parse("no location", &scene, &includes));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
