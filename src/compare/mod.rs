//! Image comparison: FLIP, RMSE and PSNR, heat-maps, and the like-with-like cross-check protocol.
//!
//! - [`image`]: loading PNG (8/16-bit) and EXR, the linear-light box filter, side-by-side sheets;
//! - [`flip`]: FLIP error maps and their statistics, RMSE/PSNR, the magma heat-map;
//! - [`process`]: running a renderer with captured output, wall time and a time limit;
//! - [`protocol`]: render both renderers at 4× without anti-aliasing and box-filter down;
//! - [`golden`]: golden-image cases (tests/golden);
//! - [`command`]: `whitted compare`; [`crosscheck`]: `whitted crosscheck`.

pub mod command;
pub mod crosscheck;
pub mod flip;
pub mod golden;
pub mod image;
pub mod label;
pub mod process;
pub mod protocol;
pub mod srgb;

use std::path::PathBuf;

pub use command::{CompareArgs, CompareReport, run_compare};
pub use crosscheck::{CrosscheckArgs, CrosscheckReport, run_crosscheck};
pub use flip::{FlipMap, FlipStats};
pub use image::Image;

/// Everything that can go wrong while comparing or cross-checking.
///
/// Every error maps to exit status 2 ([`CompareError::exit_code`]); status 1 is kept for "compared,
/// but the FLIP threshold does not hold".
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    #[error("cannot read image {}: {source}", path.display())]
    ImageRead {
        path: PathBuf,
        #[source]
        source: ::image::ImageError,
    },
    #[error("cannot write image {}: {source}", path.display())]
    ImageWrite {
        path: PathBuf,
        #[source]
        source: ::image::ImageError,
    },
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("images differ in size: reference is {}x{}, test is {}x{}", reference.0, reference.1, test.0, test.1)]
    SizeMismatch {
        reference: (u32, u32),
        test: (u32, u32),
    },
    #[error(
        "povray not found on PATH (install the Debian packages `povray povray-includes`, or pass --povray PATH)"
    )]
    PovrayNotFound,
    #[error("cannot start {}: {source}", program.display())]
    Spawn {
        program: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{renderer} failed on {}: {reason}{}", scene.display(), stderr_tail(stderr))]
    RenderFailed {
        renderer: &'static str,
        scene: PathBuf,
        reason: String,
        stderr: String,
    },
}

impl CompareError {
    /// The process exit status for this error: always 2.
    pub fn exit_code(&self) -> u8 {
        2
    }
}

/// The last lines of a renderer's stderr, indented, for error messages.
fn stderr_tail(stderr: &str) -> String {
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    if lines.is_empty() {
        return String::new();
    }
    let start = lines.len().saturating_sub(15);
    let mut out = String::from("\n");
    for line in &lines[start..] {
        out.push_str("  | ");
        out.push_str(line);
        out.push('\n');
    }
    out.pop();
    out
}
