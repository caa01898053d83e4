//! `whitted compare REFERENCE TEST`: FLIP statistics, RMSE and PSNR of two images.

use std::fmt;
use std::path::PathBuf;

use super::CompareError;
use super::flip::{self, FlipStats};
use super::image;

/// Arguments of `whitted compare`.
#[derive(Debug, Clone, clap::Args)]
pub struct CompareArgs {
    /// The reference image (PNG 8/16-bit or EXR).
    pub reference: PathBuf,
    /// The image to test against the reference (same size).
    pub test: PathBuf,
    /// Exit with status 1 unless the FLIP mean is at most this value.
    #[arg(long, value_name = "T")]
    pub max_flip: Option<f64>,
    /// Write the FLIP error map, coloured with the magma map, to this PNG.
    #[arg(long, value_name = "HEAT.png")]
    pub diff: Option<PathBuf>,
}

/// The figures `whitted compare` prints.
#[derive(Debug, Clone)]
pub struct CompareReport {
    pub flip: FlipStats,
    pub rmse: f64,
    pub psnr: f64,
    pub width: u32,
    pub height: u32,
    /// The threshold asked for, if any.
    pub max_flip: Option<f64>,
    /// Where the heat-map went, if asked for.
    pub diff: Option<PathBuf>,
}

impl CompareReport {
    /// Whether the FLIP threshold holds (true when none was given).
    pub fn holds(&self) -> bool {
        self.max_flip.is_none_or(|t| self.flip.mean <= t)
    }

    /// The exit status: 0 when the threshold holds (or none was given), 1 when it does not.
    pub fn exit_code(&self) -> u8 {
        if self.holds() { 0 } else { 1 }
    }
}

/// Compares the two images of `args`, writing the heat-map when asked.
pub fn run_compare(args: &CompareArgs) -> Result<CompareReport, CompareError> {
    let reference = image::load(&args.reference)?;
    let test = image::load(&args.test)?;
    let size_error = || CompareError::SizeMismatch {
        reference: (reference.width, reference.height),
        test: (test.width, test.height),
    };
    let map = flip::flip(&reference, &test).ok_or_else(size_error)?;
    let rmse = flip::rmse(&reference, &test).ok_or_else(size_error)?;
    if let Some(path) = &args.diff {
        image::save(&map.heatmap(), path)?;
    }
    Ok(CompareReport {
        flip: map.stats(),
        rmse,
        psnr: flip::psnr(rmse),
        width: reference.width,
        height: reference.height,
        max_flip: args.max_flip,
        diff: args.diff.clone(),
    })
}

/// Writes the FLIP lines shared by `compare`, `crosscheck` and the golden tests; the first line is
/// always `FLIP mean: 0.0123`.
pub fn write_flip_lines(f: &mut fmt::Formatter<'_>, stats: &FlipStats) -> fmt::Result {
    writeln!(f, "FLIP mean: {:.4}", stats.mean)?;
    writeln!(f, "FLIP median: {:.4}", stats.median)?;
    writeln!(f, "FLIP p95: {:.4}", stats.p95)?;
    writeln!(f, "FLIP p99: {:.4}", stats.p99)?;
    writeln!(f, "FLIP max: {:.4}", stats.max)
}

/// PSNR with "inf" for identical images.
pub fn format_psnr(psnr: f64) -> String {
    if psnr.is_finite() {
        format!("{psnr:.2} dB")
    } else {
        "inf dB".to_string()
    }
}

/// Exactly what `whitted compare` prints on stdout.
impl fmt::Display for CompareReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_flip_lines(f, &self.flip)?;
        writeln!(f, "RMSE: {:.6}", self.rmse)?;
        writeln!(f, "PSNR: {}", format_psnr(self.psnr))?;
        writeln!(f, "size: {}x{}", self.width, self.height)?;
        if let Some(path) = &self.diff {
            writeln!(f, "heat-map: {}", path.display())?;
        }
        if let Some(t) = self.max_flip {
            let verdict = if self.holds() { "holds" } else { "exceeded" };
            writeln!(f, "max FLIP {t:.4}: {verdict}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compare::Image;

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("whitted-compare-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn compares_files_and_checks_the_threshold() {
        let dir = temp_dir("files");
        let a = Image::from_fn(32, 32, |x, y| [x as f32 / 31.0, y as f32 / 31.0, 0.5]);
        let b = Image {
            pixels: a.pixels.iter().map(|p| [p[0], p[1], 0.6]).collect(),
            ..a.clone()
        };
        a.save_rgb8(&dir.join("a.png")).unwrap();
        b.save_rgb16(&dir.join("b.png")).unwrap();
        let mut args = CompareArgs {
            reference: dir.join("a.png"),
            test: dir.join("b.png"),
            max_flip: Some(0.5),
            diff: Some(dir.join("heat.png")),
        };
        let report = run_compare(&args).unwrap();
        assert!(report.flip.mean > 0.0 && report.flip.mean < 0.5);
        assert!(
            (report.rmse - 0.1 / 3f64.sqrt()).abs() < 2e-3,
            "{}",
            report.rmse
        );
        assert_eq!(report.exit_code(), 0);
        let text = report.to_string();
        assert!(
            text.starts_with(&format!("FLIP mean: {:.4}\n", report.flip.mean)),
            "{text}"
        );
        assert!(text.contains("max FLIP 0.5000: holds"));
        let heat = image::load(&dir.join("heat.png")).unwrap();
        assert_eq!((heat.width, heat.height), (32, 32));

        args.max_flip = Some(report.flip.mean / 2.0);
        let strict = run_compare(&args).unwrap();
        assert_eq!(strict.exit_code(), 1);
        assert!(strict.to_string().contains("exceeded"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn refuses_different_sizes_and_missing_files() {
        let dir = temp_dir("sizes");
        Image::filled(4, 4, [0.0; 3])
            .save_rgb8(&dir.join("a.png"))
            .unwrap();
        Image::filled(5, 4, [0.0; 3])
            .save_rgb8(&dir.join("b.png"))
            .unwrap();
        let args = CompareArgs {
            reference: dir.join("a.png"),
            test: dir.join("b.png"),
            max_flip: None,
            diff: None,
        };
        let err = run_compare(&args).unwrap_err();
        assert_eq!(
            err.to_string(),
            "images differ in size: reference is 4x4, test is 5x4"
        );
        assert_eq!(err.exit_code(), 2);
        let missing = CompareArgs {
            test: dir.join("nope.png"),
            ..args
        };
        assert!(
            run_compare(&missing)
                .unwrap_err()
                .to_string()
                .contains("nope.png")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn arguments_parse_as_a_subcommand() {
        use clap::Parser;
        #[derive(clap::Parser)]
        struct Cli {
            #[command(flatten)]
            args: CompareArgs,
        }
        let cli = Cli::parse_from([
            "compare",
            "r.png",
            "t.png",
            "--max-flip",
            "0.02",
            "--diff",
            "h.png",
        ]);
        assert_eq!(cli.args.reference, PathBuf::from("r.png"));
        assert_eq!(cli.args.max_flip, Some(0.02));
        assert_eq!(cli.args.diff, Some(PathBuf::from("h.png")));
    }
}
