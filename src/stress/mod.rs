//! The stress suite behind `whitted stress`: numerical robustness figures (leaks, acne across
//! scales, far and huge spheres, grazing and degenerate cases, each against POV-Ray where it can
//! render the scene) and the bad-input runner of the fuzz target and the mutation test.

pub mod bad_input;
pub mod grazing;
pub mod leaks;
pub mod meshes;
pub mod render;
pub mod report;
pub mod scales;
pub mod spheres;

use std::path::PathBuf;
use std::process::ExitCode;

use glam::DVec3;

pub use report::{Report, Size, run_suite};

/// Options of `whitted stress`.
#[derive(Debug, Clone, clap::Args)]
pub struct StressArgs {
    /// The small version (the one `cargo test` runs): meshes of a few thousand triangles, fewer
    /// rays, 64x48 images.
    #[arg(long)]
    pub quick: bool,
    /// Triangles of each leak mesh (default 1000000; --quick: 2000).
    #[arg(long)]
    pub triangles: Option<usize>,
    /// Random rays per mesh and placement (default 1000000; --quick: 2000).
    #[arg(long)]
    pub random_rays: Option<usize>,
    /// Width of the rendered stress images (default 320; --quick: 64); the height is 3/4 of it.
    #[arg(long)]
    pub width: Option<u32>,
    /// Do not render with POV-Ray even when it is installed.
    #[arg(long)]
    pub no_povray: bool,
    /// The POV-Ray program (default: `povray` on PATH).
    #[arg(long)]
    pub povray: Option<PathBuf>,
    /// Folder for the report (`stress.md`) and POV-Ray's scene files and images.
    #[arg(long, default_value = "target/stress")]
    pub out: PathBuf,
}

/// Runs `whitted stress`: prints the Markdown report and writes it to `<out>/stress.md`. Exit
/// status 0 when every target holds, 1 when one does not, 2 when the report cannot be written.
pub fn run(args: &StressArgs) -> ExitCode {
    let size = Size::from_args(args);
    let povray = if args.no_povray {
        None
    } else {
        crate::compare::protocol::find_povray(args.povray.as_deref())
    };
    let report = run_suite(&size, povray.as_deref(), &args.out);
    let text = report.markdown();
    print!("{text}");
    let path = args.out.join("stress.md");
    if let Err(e) = std::fs::create_dir_all(&args.out).and_then(|_| std::fs::write(&path, &text)) {
        eprintln!("whitted: cannot write {}: {e}", path.display());
        return ExitCode::from(2);
    }
    eprintln!("whitted: report written to {}", path.display());
    if report.targets_hold() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// A small deterministic generator (xorshift64*), so that every run measures the same rays.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a non-zero seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed.max(1))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform on the unit sphere.
    pub fn unit_vector(&mut self) -> DVec3 {
        let z = 2.0 * self.uniform() - 1.0;
        let a = std::f64::consts::TAU * self.uniform();
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * a.cos(), r * a.sin(), z)
    }
}
