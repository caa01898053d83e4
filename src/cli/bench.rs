//! `whitted bench`: the benchmark suite against POV-Ray.

use std::process::ExitCode;

use super::args::BenchArgs;

/// Runs the suite.
pub fn run(args: &BenchArgs) -> ExitCode {
    let _ = args;
    eprintln!("whitted bench: not implemented yet");
    ExitCode::FAILURE
}
