//! The clap definition of the modern command line.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use super::settings::{Bound, OutputType, Settings, SettingsError};

/// whitted: a fast ray tracer for POV-Ray scenes.
///
/// POV-Ray's own switches and INI files work too: `whitted +Iscene.pov +W640 +H480 +A0.3`,
/// `whitted scene.ini`.
#[derive(Debug, Parser)]
#[command(name = "whitted", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene to an image (with no scene: a built-in copy of Whitted's 1979 scene).
    Render(RenderArgs),
    /// Parse and evaluate a scene without rendering it: a one-line summary, or diagnostics.
    Check(CheckArgs),
    /// Compare two images: FLIP mean and percentiles, RMSE, PSNR, and a heat-map.
    Compare(crate::compare::CompareArgs),
    /// Render a scene with POV-Ray and with whitted (4x size, box-filtered down) and compare.
    Crosscheck(crate::compare::CrosscheckArgs),
    /// Run a folder of scenes (default: POV-Ray's sample scenes) and report conformance.
    Corpus(crate::corpus::CorpusArgs),
    /// Run the benchmark suite against POV-Ray.
    Bench(BenchArgs),
    /// Error against time: POV-Ray's quality settings against whitted's Sobol sampling on an
    /// area-light, a focal-blur and a combined scene (Markdown table and SVG plot).
    BenchSampling(super::bench_sampling::BenchSamplingArgs),
    /// Numerical robustness figures: leaks, acne across scales, far and huge spheres, grazing
    /// rays, each against POV-Ray where it renders the scene (Markdown report).
    Stress(crate::stress::StressArgs),
    /// Print a shell completion script.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
}

/// Options of `whitted render`.
#[derive(Debug, Args, Clone, Default)]
pub struct RenderArgs {
    /// The scene file. Without one, the built-in Whitted scene is rendered.
    pub scene: Option<PathBuf>,
    /// Image width in pixels (POV-Ray's +W); at least 1.
    #[arg(long, short = 'W', value_parser = clap::value_parser!(u32).range(1..))]
    pub width: Option<u32>,
    /// Image height in pixels (+H); at least 1.
    #[arg(long, short = 'H', value_parser = clap::value_parser!(u32).range(1..))]
    pub height: Option<u32>,
    /// Output file (+O). Default: the scene's name with .png (or .exr) in the current folder.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
    /// Bits per colour channel of PNG output: 8 or 16 (+FN16).
    #[arg(long, value_parser = clap::builder::PossibleValuesParser::new(["8", "16"]))]
    pub bit_depth: Option<String>,
    /// Write linear floating-point OpenEXR instead of PNG (+FE).
    #[arg(long)]
    pub exr: bool,
    /// Write an alpha channel (+UA).
    #[arg(long)]
    pub alpha: bool,
    /// Worker threads (+WT). Default: all cores. The image does not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// A folder searched for #include files after the current folder (+L). Repeatable.
    #[arg(long = "include-path", short = 'L')]
    pub include_path: Vec<PathBuf>,
    /// Declare a float identifier, NAME=VALUE (Declare=).
    #[arg(long = "declare", short = 'D')]
    pub declare: Vec<String>,
    /// Anti-alias with this threshold (+A0.3).
    #[arg(long)]
    pub antialias: Option<f64>,
    /// Anti-aliasing depth (+R).
    #[arg(long)]
    pub aa_depth: Option<u32>,
    /// Anti-aliasing method, 1 or 2 (+AM).
    #[arg(long)]
    pub aa_method: Option<u32>,
    /// Jitter amount for anti-aliasing (+J).
    #[arg(long)]
    pub jitter: Option<f64>,
    /// No anti-aliasing jitter (-J).
    #[arg(long)]
    pub no_jitter: bool,
    /// whitted's own sampling instead of POV-Ray's: N Owen-scrambled Sobol samples per pixel, shared
    /// by pixel area, lens (focal blur) and area lights; replaces anti-aliasing and blur_samples
    /// (INI: Sobol_Samples=N). Default with --target-error: 1024.
    #[arg(long)]
    pub samples: Option<u32>,
    /// With whitted's sampling: aim at an image FLIP of about E against a converged image; each
    /// pixel stops once the spread of its sample blocks says it is there, checked after 8, 16,
    /// 32, ... samples (INI: Target_Error=E). E.g. 0.01.
    #[arg(long)]
    pub target_error: Option<f64>,
    /// With whitted's sampling: the scramble seed (INI: Sobol_Seed=S). Images with different seeds
    /// have independent noise.
    #[arg(long)]
    pub seed: Option<u32>,
    /// Language version as with POV-Ray's +MV.
    #[arg(long = "language-version")]
    pub language_version: Option<f64>,
    /// The clock value of a single frame (+K).
    #[arg(long)]
    pub clock: Option<f64>,
    /// Animation: first frame number (+KFI).
    #[arg(long)]
    pub initial_frame: Option<i64>,
    /// Animation: last frame number (+KFF).
    #[arg(long)]
    pub final_frame: Option<i64>,
    /// Animation: clock at the first frame (+KI).
    #[arg(long)]
    pub initial_clock: Option<f64>,
    /// Animation: clock at the last frame (+KF).
    #[arg(long)]
    pub final_clock: Option<f64>,
    /// Cyclic animation (+KC).
    #[arg(long)]
    pub cyclic: bool,
    /// Render only frames FIRST..LAST of the animation (+SF, +EF), e.g. 3..7.
    #[arg(long)]
    pub frames: Option<String>,
    /// Render only the region X0,Y0,X1,Y1 (0-based pixels, inclusive), like +SC +SR +EC +ER.
    #[arg(long)]
    pub region: Option<String>,
    /// File gamma: "srgb" (default) or a power such as 1.0 (linear) or 2.2.
    #[arg(long)]
    pub file_gamma: Option<String>,
    /// Keep bounded_by on simple objects (POV-Ray's -UR).
    #[arg(long)]
    pub keep_bounds: bool,
    /// Print statistics after the render.
    #[arg(long)]
    pub stats: bool,
    /// Show a progress bar even when not on a terminal.
    #[arg(long, conflicts_with = "no_progress")]
    pub progress: bool,
    /// Never show a progress bar.
    #[arg(long)]
    pub no_progress: bool,
    /// Render even if the scene uses features whitted does not support (they are left out, with a warning).
    #[arg(long)]
    pub allow_unsupported: bool,
}

impl RenderArgs {
    /// The settings these options describe (the same as the equivalent POV-Ray switches).
    pub fn to_settings(&self) -> Result<Settings, SettingsError> {
        let mut s = Settings {
            input: self.scene.clone(),
            output: self.output.clone(),
            ..Settings::default()
        };
        let e = |m: String| SettingsError { message: m };
        // clap rejects 0 already; a RenderArgs built in code gets the same error.
        if let Some(w) = self.width {
            s.width = super::settings::image_size("--width", w)?;
        }
        if let Some(h) = self.height {
            s.height = super::settings::image_size("--height", h)?;
        }
        if let Some(b) = &self.bit_depth {
            s.bits_per_color = if b == "16" { 16 } else { 8 };
        }
        if self.exr {
            s.output_type = OutputType::Exr;
        }
        s.alpha = self.alpha;
        s.threads = self.threads;
        s.library_paths = self.include_path.clone();
        for d in &self.declare {
            s.apply_ini_key("Declare", d)?;
        }
        if let Some(t) = self.antialias {
            s.antialias = true;
            s.aa_threshold = t.clamp(0.0, 1.0);
        }
        if let Some(d) = self.aa_depth {
            s.aa_depth = d.clamp(1, 9);
        }
        if let Some(m) = self.aa_method {
            s.aa_method = m.clamp(1, 2);
        }
        if let Some(j) = self.jitter {
            s.jitter = true;
            s.jitter_amount = j.clamp(0.0, 1.0);
        }
        if self.no_jitter {
            s.jitter = false;
        }
        if let Some(n) = self.samples {
            s.sobol_samples = Some(n.clamp(1, 65536));
        }
        if let Some(t) = self.target_error {
            s.target_error = Some(t.max(0.0));
        }
        if let Some(seed) = self.seed {
            s.sobol_seed = seed;
        }
        s.version = self.language_version;
        if let Some(c) = self.clock {
            s.clock = c;
        }
        if let Some(f) = self.initial_frame {
            s.initial_frame = f;
        }
        if let Some(f) = self.final_frame {
            s.final_frame = f;
        }
        if let Some(c) = self.initial_clock {
            s.initial_clock = c;
        }
        if let Some(c) = self.final_clock {
            s.final_clock = c;
        }
        s.cyclic = self.cyclic;
        if let Some(fr) = &self.frames {
            let (a, b) = fr
                .split_once("..")
                .ok_or_else(|| e(format!("--frames {fr}: expected FIRST..LAST")))?;
            let p = |v: &str| {
                v.trim()
                    .parse::<i64>()
                    .map_err(|_| e(format!("--frames {fr}: `{v}` is not a number")))
            };
            s.subset_start = Some(p(a)?);
            s.subset_end = Some(p(b)?);
        }
        if let Some(r) = &self.region {
            let v: Vec<u32> = r
                .split(',')
                .map(|p| p.trim().parse::<u32>())
                .collect::<Result<_, _>>()
                .map_err(|_| e(format!("--region {r}: expected X0,Y0,X1,Y1")))?;
            if v.len() != 4 || v[2] < v[0] || v[3] < v[1] {
                return Err(e(format!(
                    "--region {r}: expected X0,Y0,X1,Y1 with X1 >= X0 and Y1 >= Y0"
                )));
            }
            s.start_col = Some(Bound::Pixel(v[0] + 1));
            s.start_row = Some(Bound::Pixel(v[1] + 1));
            s.end_col = Some(Bound::Pixel(v[2] + 1));
            s.end_row = Some(Bound::Pixel(v[3] + 1));
        }
        if let Some(g) = &self.file_gamma {
            s.apply_ini_key("File_Gamma", g)?;
        }
        s.remove_bounds = !self.keep_bounds;
        s.stats = self.stats;
        s.show_progress = if self.progress {
            Some(true)
        } else if self.no_progress {
            Some(false)
        } else {
            None
        };
        s.allow_unsupported = self.allow_unsupported;
        Ok(s)
    }
}

/// Options of `whitted check`.
#[derive(Debug, Args, Clone)]
pub struct CheckArgs {
    /// The scene file.
    pub scene: PathBuf,
    /// A folder searched for #include files. Repeatable.
    #[arg(long = "include-path", short = 'L')]
    pub include_path: Vec<PathBuf>,
    /// Declare a float identifier, NAME=VALUE.
    #[arg(long = "declare", short = 'D')]
    pub declare: Vec<String>,
}

/// Options of `whitted bench`.
#[derive(Debug, Args, Clone)]
pub struct BenchArgs {
    /// Image width.
    #[arg(long, default_value_t = 1024)]
    pub width: u32,
    /// Image height.
    #[arg(long, default_value_t = 768)]
    pub height: u32,
    /// Folder for the report (Markdown table and plot).
    #[arg(long, default_value = "target/bench")]
    pub out: PathBuf,
    /// Run only the scenes whose name contains this.
    #[arg(long)]
    pub only: Option<String>,
    /// Internal: parse and evaluate this scene and exit (the measured child of the parse benchmark).
    #[arg(long, hide = true)]
    pub parse_only: Option<PathBuf>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[test]
    fn render_subcommand_equals_povray_switches() {
        let cli = Cli::try_parse_from([
            "whitted",
            "render",
            "a.pov",
            "--width",
            "640",
            "--height",
            "480",
            "--antialias",
            "0.3",
            "--aa-depth",
            "3",
            "-o",
            "out.png",
            "--bit-depth",
            "16",
        ])
        .unwrap();
        let Command::Render(r) = cli.command else {
            panic!("not render")
        };
        let modern = r.to_settings().unwrap();
        let pov = Settings::from_povray_args([
            "+Ia.pov",
            "+W640",
            "+H480",
            "+A0.3",
            "+R3",
            "+Oout.png",
            "+FN16",
        ])
        .unwrap();
        assert_eq!(modern, pov);
    }

    #[test]
    fn zero_width_or_height_is_refused() {
        for flag in ["--width", "--height"] {
            let e = Cli::try_parse_from(["whitted", "render", "a.pov", flag, "0"]).unwrap_err();
            assert_eq!(e.kind(), clap::error::ErrorKind::ValueValidation, "{flag}");
        }
        assert!(Cli::try_parse_from(["whitted", "render", "a.pov", "--width", "1"]).is_ok());
    }
}
