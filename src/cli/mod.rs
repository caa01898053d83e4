//! The command line: the modern subcommands (clap) and POV-Ray's switches and INI files.
//!
//! `whitted render scene.pov --width 640` and `whitted +Iscene.pov +W640` both become one
//! [`settings::Settings`], so they render the same image.

pub mod args;
mod bench;
pub mod bench_sampling;
pub mod bench_scenes;
#[cfg(feature = "mpi")]
mod mpi;
mod progress;
mod sampling_mode;
pub mod settings;

use std::process::ExitCode;

use clap::{CommandFactory, Parser};

pub use self::args::{Cli, Command};

/// Runs the command line with the process arguments.
pub fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().collect();
    run(&argv)
}

/// Whether the arguments are POV-Ray style (`+W640`, `scene.ini`, `Width=640`) rather than a subcommand.
fn is_povray_style(args: &[String]) -> bool {
    let Some(first) = args.get(1) else {
        return false;
    };
    let pov_switch = |a: &str| {
        (a.starts_with('+') || a.starts_with('-'))
            && a.chars().nth(1).is_some_and(|c| c.is_ascii_uppercase())
    };
    pov_switch(first)
        || first.to_ascii_lowercase().ends_with(".ini")
        || first.to_ascii_lowercase().contains(".ini[")
        || first.to_ascii_lowercase().ends_with(".pov")
        || (first.contains('=') && !first.starts_with('-'))
}

/// Runs the command line with the given arguments (the first is the program name).
pub fn run(argv: &[String]) -> ExitCode {
    if is_povray_style(argv) {
        return match settings::Settings::from_povray_args(&argv[1..]) {
            Ok(s) => commands::render(s),
            Err(e) => {
                eprintln!("whitted: {e}");
                ExitCode::from(2)
            }
        };
    }
    let cli = match Cli::try_parse_from(argv) {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match cli.command {
        Command::Render(r) => match r.to_settings() {
            Ok(s) => commands::render(s),
            Err(e) => {
                eprintln!("whitted: {e}");
                ExitCode::from(2)
            }
        },
        Command::Check(c) => commands::check(&c),
        Command::Completions { shell } => {
            let mut cmd = Cli::command();
            clap_complete::generate(shell, &mut cmd, "whitted", &mut std::io::stdout());
            ExitCode::SUCCESS
        }
        other => commands::other(other),
    }
}

mod commands;
