//! The command line: POV-Ray-style switches and INI files, and the modern subcommands.

use std::process::ExitCode;

/// Runs the command line.
pub fn main() -> ExitCode {
    eprintln!("whitted: not yet");
    ExitCode::FAILURE
}
