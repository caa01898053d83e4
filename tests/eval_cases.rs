//! Runs every scene-language case in `tests/eval_cases/`: `name.pov` with its expected outcome beside
//! it, `name.out` (the exact `#debug` output of a run without errors) and/or `name.err` (expected
//! diagnostics, one per line: `file.pov:LINE:COL: error|warning: message-substring`). All mismatches are
//! reported together.

use std::path::{Path, PathBuf};

use whitted::diagnostics::{Diagnostic, Severity, SourceMap};
use whitted::eval::{EvalOptions, evaluate};

fn cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/eval_cases")
}

/// One expected diagnostic.
#[derive(Debug)]
struct Expected {
    file: String,
    line: usize,
    col: usize,
    severity: Severity,
    text: String,
}

fn parse_expectations(text: &str) -> Result<Vec<Expected>, String> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let mut parts = line.splitn(5, ':');
        let (Some(file), Some(l), Some(c), Some(sev), Some(msg)) = (
            parts.next(),
            parts.next(),
            parts.next(),
            parts.next(),
            parts.next(),
        ) else {
            return Err(format!(
                "line {}: expected `file:line:col: error: text`",
                n + 1
            ));
        };
        let severity = match sev.trim() {
            "error" => Severity::Error,
            "warning" => Severity::Warning,
            other => return Err(format!("line {}: unknown severity `{other}`", n + 1)),
        };
        out.push(Expected {
            file: file.trim().to_string(),
            line: l
                .trim()
                .parse()
                .map_err(|_| format!("line {}: bad line number", n + 1))?,
            col: c
                .trim()
                .parse()
                .map_err(|_| format!("line {}: bad column", n + 1))?,
            severity,
            text: msg.trim().to_string(),
        });
    }
    Ok(out)
}

/// `(file name, line, col)` of a diagnostic.
fn place(sources: &SourceMap, d: &Diagnostic) -> (String, usize, usize) {
    match sources.get(d.span.file) {
        Some(f) => {
            let (l, c) = f.line_col(d.span.start as usize);
            let name = f
                .path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            (name, l, c)
        }
        None => ("<built-in>".into(), 0, 0),
    }
}

fn describe(sources: &SourceMap, d: &Diagnostic) -> String {
    let (f, l, c) = place(sources, d);
    let sev = if d.is_error() { "error" } else { "warning" };
    format!("{f}:{l}:{c}: {sev}: {}", d.message)
}

/// Runs one case; returns the mismatches.
fn run_case(pov: &Path) -> Vec<String> {
    let mut problems = Vec::new();
    let name = pov.file_name().unwrap().to_string_lossy().into_owned();
    let text = match std::fs::read_to_string(pov) {
        Ok(t) => t,
        Err(e) => return vec![format!("{name}: cannot read: {e}")],
    };
    let out_path = pov.with_extension("out");
    let err_path = pov.with_extension("err");
    let expected_out = std::fs::read_to_string(&out_path).ok();
    let expected_err = std::fs::read_to_string(&err_path).ok();
    if expected_out.is_none() && expected_err.is_none() {
        return vec![format!("{name}: neither .out nor .err beside it")];
    }
    let mut sources = SourceMap::new();
    let id = sources.add(pov.to_path_buf(), text);
    let options = EvalOptions {
        debug_to_stderr: false,
        image_width: 320,
        image_height: 240,
        ..EvalOptions::default()
    };
    let output = evaluate(&mut sources, id, &options);

    if let Some(want) = &expected_out
        && &output.debug_output != want
    {
        problems.push(format!(
            "{name}: #debug output differs\n--- expected\n{want}\n--- got\n{}\n---",
            output.debug_output
        ));
    }
    let expectations = match &expected_err {
        Some(t) => match parse_expectations(t) {
            Ok(e) => e,
            Err(m) => return vec![format!("{}: {m}", err_path.display())],
        },
        None => Vec::new(),
    };
    let mut matched = vec![false; output.diagnostics.len()];
    for exp in &expectations {
        let hit = output.diagnostics.iter().enumerate().position(|(i, d)| {
            let (f, l, c) = place(&sources, d);
            !matched[i]
                && d.severity == exp.severity
                && f == exp.file
                && l == exp.line
                && c == exp.col
                && d.message.contains(&exp.text)
        });
        match hit {
            Some(i) => matched[i] = true,
            None => problems.push(format!(
                "{name}: expected diagnostic not reported: {}:{}:{}: {}: {}\n  reported: [{}]",
                exp.file,
                exp.line,
                exp.col,
                if exp.severity == Severity::Error {
                    "error"
                } else {
                    "warning"
                },
                exp.text,
                output
                    .diagnostics
                    .iter()
                    .map(|d| describe(&sources, d))
                    .collect::<Vec<_>>()
                    .join(" | ")
            )),
        }
    }
    // Every error must be expected (warnings only where listed).
    for (i, d) in output.diagnostics.iter().enumerate() {
        if d.is_error() && !matched[i] {
            problems.push(format!(
                "{name}: unexpected error: {}",
                describe(&sources, d)
            ));
        }
    }
    if expected_err.is_none() && output.scene.is_none() && problems.is_empty() {
        problems.push(format!("{name}: no scene was produced"));
    }
    problems
}

#[test]
fn eval_cases() {
    let mut cases: Vec<PathBuf> = std::fs::read_dir(cases_dir())
        .expect("tests/eval_cases exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "pov"))
        .collect();
    cases.sort();
    let filter = std::env::var("EVAL_CASE").ok();
    let mut problems = Vec::new();
    let mut ran = 0;
    for case in &cases {
        if let Some(f) = &filter
            && !case.to_string_lossy().contains(f.as_str())
        {
            continue;
        }
        ran += 1;
        problems.extend(run_case(case));
    }
    eprintln!("eval cases: {ran} run, {} problem(s)", problems.len());
    if !problems.is_empty() {
        panic!(
            "{} eval case problem(s):\n\n{}",
            problems.len(),
            problems.join("\n\n")
        );
    }
}

/// The standard include files evaluate without errors other than "unsupported: ...".
#[test]
fn standard_include_files_evaluate() {
    let dir = Path::new("/usr/share/povray-3.7/include");
    if !dir.is_dir() {
        eprintln!("skipped: {} not installed", dir.display());
        return;
    }
    let files = [
        "colors.inc",
        "math.inc",
        "consts.inc",
        "transforms.inc",
        "strings.inc",
        "rand.inc",
        "shapes.inc",
        "textures.inc",
        "metals.inc",
        "glass.inc",
        "woods.inc",
        "stones.inc",
        "skies.inc",
        "finish.inc",
    ];
    let mut problems = Vec::new();
    for inc in files {
        let mut sources = SourceMap::new();
        // Scenes include colors.inc first; stones.inc and skies.inc need it (in POV-Ray too).
        let text = format!("#version 3.7;\n#include \"colors.inc\"\n#include \"{inc}\"\n");
        let id = sources.add(format!("include_{inc}.pov"), text);
        let options = EvalOptions {
            debug_to_stderr: false,
            ..EvalOptions::default()
        };
        let out = evaluate(&mut sources, id, &options);
        for d in out.diagnostics.iter().filter(|d| d.is_error()) {
            if !d.message.starts_with("unsupported") {
                problems.push(format!("{inc}: {}", describe(&sources, d)));
            } else {
                eprintln!("{inc}: {}", describe(&sources, d));
            }
        }
    }
    if !problems.is_empty() {
        panic!(
            "{} include file error(s):\n{}",
            problems.len(),
            problems.join("\n")
        );
    }
}

/// Evaluates every sample scene of the povray-examples package and prints how often each kind of
/// error occurs (a survey, not a pass/fail test: `cargo test --test eval_cases sample -- --ignored --nocapture`).
#[test]
#[ignore]
fn sample_scenes_survey() {
    let root = Path::new("/usr/share/doc/povray/examples");
    if !root.is_dir() {
        eprintln!("skipped: {} not installed", root.display());
        return;
    }
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        if let Ok(rd) = std::fs::read_dir(dir) {
            for e in rd.flatten() {
                let p = e.path();
                if p.is_dir() {
                    walk(&p, out);
                } else if p.extension().is_some_and(|x| x == "pov") {
                    out.push(p);
                }
            }
        }
    }
    let mut scenes = Vec::new();
    walk(root, &mut scenes);
    // Scenes write files with #fopen into the current directory: give them a scratch one.
    let scratch =
        std::env::temp_dir().join(format!("whitted_sample_survey_{}", std::process::id()));
    let _ = std::fs::create_dir_all(&scratch);
    std::env::set_current_dir(&scratch).expect("scratch directory");
    scenes.sort();
    let mut counts: std::collections::BTreeMap<String, (usize, String)> = Default::default();
    let mut ok = 0;
    for scene in &scenes {
        let Ok(text) = std::fs::read_to_string(scene) else {
            continue;
        };
        let mut sources = SourceMap::new();
        let id = sources.add(scene.clone(), text);
        let mut options = EvalOptions {
            debug_to_stderr: false,
            ..EvalOptions::default()
        };
        // Animated scenes evaluate as the first frame of the INI beside them (as the corpus renders them).
        if let Some(first) = whitted::corpus::animation::first_frame(scene) {
            options = first.eval_options(options);
        }
        let out = evaluate(&mut sources, id, &options);
        match out.diagnostics.iter().find(|d| d.is_error()) {
            None => ok += 1,
            Some(d) => {
                // Group by message with quoted names and numbers removed.
                let key: String = d
                    .message
                    .split('`')
                    .step_by(2)
                    .collect::<Vec<_>>()
                    .join("`_`");
                let key: String = key
                    .chars()
                    .map(|c| if c.is_ascii_digit() { '#' } else { c })
                    .collect();
                let e = counts.entry(key).or_insert((0, describe(&sources, d)));
                e.0 += 1;
            }
        }
    }
    let mut sorted: Vec<_> = counts.into_iter().collect();
    sorted.sort_by_key(|e| std::cmp::Reverse(e.1.0));
    let _ = std::fs::remove_dir_all(&scratch);
    eprintln!(
        "{ok} of {} sample scenes evaluate without errors",
        scenes.len()
    );
    for (key, (n, example)) in sorted {
        eprintln!("{n:4}  {key}\n        e.g. {example}");
    }
}
