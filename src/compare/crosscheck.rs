//! `whitted crosscheck SCENE.pov`: render with POV-Ray and whitted under the like-with-like protocol,
//! report FLIP and both wall times, and write a POV-Ray | whitted | heat-map sheet.

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::CompareError;
use super::command::{format_psnr, write_flip_lines};
use super::flip::{self, FlipStats};
use super::image::{self, Image};
use super::label;
use super::protocol::{self, POVRAY_INCLUDE_DIR, RenderRequest, Renderer};

/// Arguments of `whitted crosscheck`.
#[derive(Debug, Clone, clap::Args)]
pub struct CrosscheckArgs {
    /// The scene to render with both renderers.
    pub scene: PathBuf,
    /// Width of the compared images (both renderers run at 4 times this, without anti-aliasing).
    #[arg(long, default_value_t = 160)]
    pub width: u32,
    /// Height of the compared images.
    #[arg(long, default_value_t = 120)]
    pub height: u32,
    /// The POV-Ray executable (default: `povray` on PATH).
    #[arg(long, value_name = "PATH")]
    pub povray: Option<PathBuf>,
    /// Directory for the images (default: `crosscheck-<scene name>` in the current directory).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Library paths for #include, given to both renderers (POV-Ray's own include folder is always
    /// added).
    #[arg(long = "include-path", value_name = "DIR")]
    pub include_paths: Vec<PathBuf>,
    /// Passed through to POV-Ray (e.g. `Declare=Detail=2`, `+KFF10`); repeatable.
    #[arg(long = "povray-arg", value_name = "ARG", allow_hyphen_values = true)]
    pub povray_args: Vec<String>,
    /// Passed through to `whitted render`; repeatable.
    #[arg(long = "whitted-arg", value_name = "ARG", allow_hyphen_values = true)]
    pub whitted_args: Vec<String>,
    /// Give up on a renderer after this many seconds.
    #[arg(long, value_name = "SECS")]
    pub timeout: Option<f64>,
    /// The whitted executable to test (default: this one).
    #[arg(long, value_name = "PATH", hide = true)]
    pub whitted: Option<PathBuf>,
}

/// What `whitted crosscheck` measured.
#[derive(Debug, Clone)]
pub struct CrosscheckReport {
    pub scene: PathBuf,
    pub flip: FlipStats,
    pub rmse: f64,
    pub povray_time: Duration,
    pub whitted_time: Duration,
    /// The box-filtered images and the heat-map, and the sheet of all three.
    pub povray_image: PathBuf,
    pub whitted_image: PathBuf,
    pub heatmap: PathBuf,
    pub sheet: PathBuf,
}

impl CrosscheckReport {
    /// POV-Ray's wall time over whitted's (above 1: whitted is faster).
    pub fn speedup(&self) -> f64 {
        self.povray_time.as_secs_f64() / self.whitted_time.as_secs_f64().max(1e-9)
    }
}

/// Renders the scene with both renderers and compares them. Fails with
/// [`CompareError::PovrayNotFound`] (exit status 2) when POV-Ray is not available.
pub fn run_crosscheck(args: &CrosscheckArgs) -> Result<CrosscheckReport, CompareError> {
    let povray =
        protocol::find_povray(args.povray.as_deref()).ok_or(CompareError::PovrayNotFound)?;
    let whitted = protocol::whitted_program(args.whitted.as_deref());
    let stem = scene_stem(&args.scene);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("crosscheck-{stem}")));
    std::fs::create_dir_all(&out).map_err(|source| CompareError::Io {
        path: out.clone(),
        source,
    })?;

    let mut request = RenderRequest::new(&args.scene, args.width, args.height);
    request.include_paths = args.include_paths.clone();
    if Path::new(POVRAY_INCLUDE_DIR).is_dir() {
        request
            .include_paths
            .push(PathBuf::from(POVRAY_INCLUDE_DIR));
    }
    request.timeout = args.timeout.map(Duration::from_secs_f64);
    request.povray_args = args.povray_args.clone();
    request.whitted_args = args.whitted_args.clone();

    let (pov, pov_run) = protocol::render_or_fail(
        &Renderer::Povray(povray),
        &request,
        &out.join("povray-4x.png"),
    )?;
    let (wht, wht_run) = protocol::render_or_fail(
        &Renderer::Whitted(whitted),
        &request,
        &out.join("whitted-4x.png"),
    )?;
    let size_error = || CompareError::SizeMismatch {
        reference: (pov.width, pov.height),
        test: (wht.width, wht.height),
    };
    let map = flip::flip(&pov, &wht).ok_or_else(size_error)?;
    let rmse = flip::rmse(&pov, &wht).ok_or_else(size_error)?;
    let stats = map.stats();

    let report = CrosscheckReport {
        scene: args.scene.clone(),
        flip: stats,
        rmse,
        povray_time: pov_run.wall,
        whitted_time: wht_run.wall,
        povray_image: out.join("povray.png"),
        whitted_image: out.join("whitted.png"),
        heatmap: out.join("flip.png"),
        sheet: out.join(format!("{stem}-crosscheck.png")),
    };
    pov.save_rgb8(&report.povray_image)?;
    wht.save_rgb8(&report.whitted_image)?;
    let heat = map.heatmap();
    image::save(&heat, &report.heatmap)?;
    let sheet = comparison_sheet(&pov, &wht, &heat, stats.mean);
    sheet.save_rgb8(&report.sheet)?;
    Ok(report)
}

/// POV-Ray | whitted | heat-map, 4 pixels apart, each labelled when it is large enough.
pub fn comparison_sheet(
    povray: &Image,
    whitted: &Image,
    heat: &::image::RgbImage,
    mean: f64,
) -> Image {
    let mut panels = [povray.clone(), whitted.clone(), from_rgb8(heat)];
    let labels = [
        "POV-RAY".to_string(),
        "WHITTED".to_string(),
        format!("FLIP {mean:.4}"),
    ];
    for (panel, text) in panels.iter_mut().zip(&labels) {
        // A label wider than a third of the panel would hide too much of it.
        let scale = if panel.width >= 300 { 2 } else { 1 };
        if (text.len() as u32 * 4 + 1) * scale <= panel.width * 2 / 3 {
            label::stamp(panel, text, scale);
        }
    }
    image::side_by_side(&[&panels[0], &panels[1], &panels[2]], 4)
}

/// An 8-bit image as display-encoded floats.
pub fn from_rgb8(buffer: &::image::RgbImage) -> Image {
    Image {
        width: buffer.width(),
        height: buffer.height(),
        pixels: buffer
            .pixels()
            .map(|p| p.0.map(|c| c as f32 / 255.0))
            .collect(),
    }
}

fn scene_stem(scene: &Path) -> String {
    scene
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("scene")
        .to_string()
}

/// Exactly what `whitted crosscheck` prints on stdout.
impl fmt::Display for CrosscheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_flip_lines(f, &self.flip)?;
        writeln!(f, "RMSE: {:.6}", self.rmse)?;
        writeln!(f, "PSNR: {}", format_psnr(flip::psnr(self.rmse)))?;
        writeln!(f, "POV-Ray time: {:.3} s", self.povray_time.as_secs_f64())?;
        writeln!(f, "whitted time: {:.3} s", self.whitted_time.as_secs_f64())?;
        writeln!(
            f,
            "speed-up: {:.2}x (POV-Ray time / whitted time)",
            self.speedup()
        )?;
        writeln!(f, "side-by-side: {}", self.sheet.display())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_povray_is_exit_status_2() {
        let args = CrosscheckArgs {
            scene: "x.pov".into(),
            width: 8,
            height: 8,
            povray: Some("/nonexistent/povray".into()),
            out: None,
            include_paths: vec![],
            timeout: None,
            povray_args: vec![],
            whitted_args: vec![],
            whitted: None,
        };
        let err = run_crosscheck(&args).unwrap_err();
        assert!(matches!(err, CompareError::PovrayNotFound));
        assert_eq!(err.exit_code(), 2);
        assert!(err.to_string().contains("povray not found"));
    }

    #[test]
    fn sheet_has_three_panels() {
        let a = Image::filled(20, 10, [1.0, 0.0, 0.0]);
        let b = Image::filled(20, 10, [0.0, 1.0, 0.0]);
        let heat = ::image::RgbImage::from_pixel(20, 10, ::image::Rgb([0, 0, 255]));
        let sheet = comparison_sheet(&a, &b, &heat, 0.5);
        assert_eq!((sheet.width, sheet.height), (68, 10));
        assert_eq!(sheet.get(10, 9), [1.0, 0.0, 0.0]);
        assert_eq!(sheet.get(34, 9), [0.0, 1.0, 0.0]);
        assert_eq!(sheet.get(58, 9), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn report_text() {
        let report = CrosscheckReport {
            scene: "s.pov".into(),
            flip: FlipStats {
                mean: 0.01234,
                median: 0.01,
                p95: 0.05,
                p99: 0.1,
                max: 0.5,
            },
            rmse: 0.01,
            povray_time: Duration::from_millis(2000),
            whitted_time: Duration::from_millis(500),
            povray_image: "o/povray.png".into(),
            whitted_image: "o/whitted.png".into(),
            heatmap: "o/flip.png".into(),
            sheet: "o/s-crosscheck.png".into(),
        };
        let text = report.to_string();
        assert!(text.starts_with("FLIP mean: 0.0123\n"), "{text}");
        assert!(text.contains("POV-Ray time: 2.000 s\nwhitted time: 0.500 s\nspeed-up: 4.00x"));
        assert!(text.contains("PSNR: 40.00 dB"));
    }

    #[test]
    fn arguments_parse_as_a_subcommand() {
        use clap::Parser;
        #[derive(clap::Parser)]
        struct Cli {
            #[command(flatten)]
            args: CrosscheckArgs,
        }
        let cli = Cli::parse_from([
            "crosscheck",
            "s.pov",
            "--width",
            "80",
            "--povray-arg",
            "Declare=A=1",
            "--out",
            "o",
        ]);
        assert_eq!((cli.args.width, cli.args.height), (80, 120));
        assert_eq!(cli.args.povray_args, ["Declare=A=1"]);
        assert_eq!(cli.args.out, Some(PathBuf::from("o")));
        assert_eq!(cli.args.povray, None);
    }
}
