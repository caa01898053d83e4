//! Sorting one whitted run into what happened to it, from its exit status and stderr.
//!
//! The `whitted render` contract: exit 0 with an image on success; 1 with diagnostics on stderr for
//! errors in the scene (a diagnostic that mentions "parse error" or "syntax error", or whose code is
//! in the `parse`/`syntax` family, is a parse error; other errors are evaluation errors, unless the
//! corpus finds by re-parsing that the file they point at does not parse); 3 with lines
//! `unsupported: <what>` for features not implemented yet. A signal, a Rust panic (status 101 or
//! "panicked at") is a crash.

use std::fmt;

use crate::compare::process::RunOutcome;

/// What happened when whitted rendered one scene.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// The scene does not parse.
    ParseError(String),
    /// The scene parses but evaluating it fails.
    EvalError(String),
    /// The scene uses features whitted does not have (each named once).
    Unsupported(Vec<String>),
    /// whitted exited with an unexpected status or wrote no image.
    RenderFailure(String),
    /// A signal or a panic.
    Crash(String),
    /// Killed after the time limit.
    Timeout,
    /// An image came out.
    Rendered,
}

impl Outcome {
    /// A short machine-friendly name used in the CSV and the reports.
    pub fn kind(&self) -> &'static str {
        match self {
            Outcome::ParseError(_) => "parse-error",
            Outcome::EvalError(_) => "eval-error",
            Outcome::Unsupported(_) => "unsupported",
            Outcome::RenderFailure(_) => "render-failure",
            Outcome::Crash(_) => "crash",
            Outcome::Timeout => "timeout",
            Outcome::Rendered => "rendered",
        }
    }

    /// The message, the features, or "".
    pub fn detail(&self) -> String {
        match self {
            Outcome::ParseError(m)
            | Outcome::EvalError(m)
            | Outcome::RenderFailure(m)
            | Outcome::Crash(m) => m.clone(),
            Outcome::Unsupported(features) => features.join("; "),
            Outcome::Timeout | Outcome::Rendered => String::new(),
        }
    }
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let detail = self.detail();
        if detail.is_empty() {
            write!(f, "{}", self.kind())
        } else {
            write!(f, "{}: {detail}", self.kind())
        }
    }
}

/// The features named by `unsupported: <what>` lines, in order of first mention, without repeats.
///
/// The feature is what follows the prefix up to a location or explanation in parentheses or after
/// " at ", so `unsupported: isosurface (scene.pov:3:1)` counts as `isosurface`.
pub fn unsupported_features(stderr: &str) -> Vec<String> {
    let mut features: Vec<String> = Vec::new();
    for line in stderr.lines() {
        let line = strip_ansi(line);
        let Some(rest) = line.trim_start().strip_prefix("unsupported:") else {
            continue;
        };
        let mut feature = rest.trim();
        for cut in [" (", " at ", "\t"] {
            if let Some(i) = feature.find(cut) {
                feature = &feature[..i];
            }
        }
        let feature = feature.trim().trim_end_matches(['.', ',', ';']).to_string();
        if !feature.is_empty() && !features.contains(&feature) {
            features.push(feature);
        }
    }
    features
}

/// Classifies a whitted run; `image_ok` says whether the output image exists and could be read.
pub fn classify(outcome: &RunOutcome, image_ok: bool) -> Outcome {
    if outcome.timed_out {
        return Outcome::Timeout;
    }
    let stderr = strip_ansi(&outcome.stderr);
    if let Some(signal) = outcome.signal() {
        return Outcome::Crash(format!("killed by signal {signal}"));
    }
    if outcome.code() == Some(101) || stderr.contains("panicked at") {
        return Outcome::Crash(
            first_line_containing(&stderr, "panicked at").unwrap_or_else(|| "panic".to_string()),
        );
    }
    let features = unsupported_features(&stderr);
    match outcome.code() {
        Some(0) if image_ok => Outcome::Rendered,
        Some(0) => Outcome::RenderFailure("exit status 0 but no readable image".to_string()),
        Some(code) if !features.is_empty() && code != 0 => Outcome::Unsupported(features),
        Some(3) => Outcome::Unsupported(vec!["(unnamed)".to_string()]),
        Some(1) => {
            let message = first_error_message(&stderr);
            let lower = stderr.to_lowercase();
            let parse = [
                "parse error",
                "syntax error",
                "parse::",
                "syntax::",
                "error[parse",
                "error[syntax",
            ]
            .iter()
            .any(|m| lower.contains(m));
            if parse {
                Outcome::ParseError(message)
            } else {
                Outcome::EvalError(message)
            }
        }
        Some(code) => Outcome::RenderFailure(format!("exit status {code}")),
        None => Outcome::Crash("no exit status".to_string()),
    }
}

/// The first line that looks like the headline of an error, trimmed of miette's decoration.
fn first_error_message(stderr: &str) -> String {
    let decorated = |l: &str| {
        l.trim_start_matches(|c: char| !c.is_alphanumeric())
            .trim()
            .to_string()
    };
    for line in stderr.lines() {
        let t = line.trim();
        if t.starts_with('×') || t.starts_with("Error") || t.starts_with("error") {
            return truncate(&decorated(t), 200);
        }
    }
    stderr
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .map(|l| truncate(l, 200))
        .unwrap_or_default()
}

fn first_line_containing(text: &str, needle: &str) -> Option<String> {
    text.lines()
        .find(|l| l.contains(needle))
        .map(|l| truncate(l.trim(), 200))
}

fn truncate(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        s.to_string()
    } else {
        s.chars().take(max).collect::<String>() + "…"
    }
}

/// Removes ANSI escape sequences (colours in miette's output).
pub fn strip_ansi(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\u{1b}' {
            if chars.peek() == Some(&'[') {
                chars.next();
                for d in chars.by_ref() {
                    if ('@'..='~').contains(&d) {
                        break;
                    }
                }
            }
            continue;
        }
        out.push(c);
    }
    out
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::process::ExitStatusExt;
    use std::process::ExitStatus;
    use std::time::Duration;

    fn run(code: Option<i32>, signal: Option<i32>, stderr: &str) -> RunOutcome {
        let status = match (code, signal) {
            (Some(c), _) => Some(ExitStatus::from_raw(c << 8)),
            (None, Some(s)) => Some(ExitStatus::from_raw(s)),
            (None, None) => None,
        };
        RunOutcome {
            status,
            timed_out: code.is_none() && signal.is_none(),
            wall: Duration::from_millis(10),
            stdout: String::new(),
            stderr: stderr.to_string(),
        }
    }

    #[test]
    fn success_needs_an_image() {
        assert_eq!(classify(&run(Some(0), None, ""), true), Outcome::Rendered);
        assert!(matches!(
            classify(&run(Some(0), None, ""), false),
            Outcome::RenderFailure(_)
        ));
    }

    #[test]
    fn unsupported_features_are_named_once() {
        let stderr = "warning: something\nunsupported: isosurface (scene.pov:12:3)\n\
                      unsupported: media at scene.pov:20:1\nunsupported: isosurface\n  unsupported: photons.\n";
        assert_eq!(
            classify(&run(Some(3), None, stderr), false),
            Outcome::Unsupported(vec!["isosurface".into(), "media".into(), "photons".into()])
        );
        assert_eq!(
            classify(&run(Some(3), None, "nothing said"), false),
            Outcome::Unsupported(vec!["(unnamed)".into()])
        );
    }

    #[test]
    fn parse_and_evaluation_errors() {
        let parse = "\u{1b}[31m  × parse error: expected `}`\u{1b}[0m\n   ╭─[scene.pov:3:1]\n";
        assert_eq!(
            classify(&run(Some(1), None, parse), false),
            Outcome::ParseError("parse error: expected `}`".into())
        );
        let eval = "Error: undeclared identifier `Foo`\n  --> scene.pov:4:5\n";
        assert_eq!(
            classify(&run(Some(1), None, eval), false),
            Outcome::EvalError("Error: undeclared identifier `Foo`".into())
        );
    }

    #[test]
    fn crashes_and_timeouts() {
        assert_eq!(
            classify(&run(None, Some(11), ""), false),
            Outcome::Crash("killed by signal 11".into())
        );
        let panic = "thread 'main' panicked at src/render/mod.rs:10:5:\nindex out of bounds\n";
        assert_eq!(
            classify(&run(Some(101), None, panic), false),
            Outcome::Crash("thread 'main' panicked at src/render/mod.rs:10:5:".into())
        );
        assert_eq!(classify(&run(None, None, ""), false), Outcome::Timeout);
        assert_eq!(
            classify(&run(Some(7), None, ""), false),
            Outcome::RenderFailure("exit status 7".into())
        );
    }

    #[test]
    fn strips_colours() {
        assert_eq!(strip_ansi("\u{1b}[1;31mred\u{1b}[0m text"), "red text");
    }

    #[test]
    fn outcome_text() {
        assert_eq!(
            Outcome::Unsupported(vec!["a".into(), "b".into()]).to_string(),
            "unsupported: a; b"
        );
        assert_eq!(Outcome::Timeout.to_string(), "timeout");
    }
}
