//! Parses POV-Ray's installed include files and sample scenes (skipped when they are not installed).

use std::path::{Path, PathBuf};

use whitted::diagnostics::SourceMap;
use whitted::syntax;

const INCLUDE_DIR: &str = "/usr/share/povray-3.7/include";
const SCENE_DIRS: &[&str] = &[
    "/usr/share/doc/povray/examples",
    "/usr/share/doc/povray-examples",
];

fn files_with_ext(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            files_with_ext(&p, ext, out);
        } else if p.extension().and_then(|x| x.to_str()) == Some(ext) {
            out.push(p);
        }
    }
}

/// Parses each file; returns the failures as printable reports.
fn parse_all(files: &[PathBuf]) -> Vec<String> {
    let mut failures = Vec::new();
    for path in files {
        let Ok(bytes) = std::fs::read(path) else {
            continue;
        };
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let mut sources = SourceMap::new();
        let id = sources.add(path.clone(), text);
        let (_, diags) = syntax::parse(&sources, id);
        if whitted::diagnostics::has_errors(&diags) {
            let msgs: Vec<String> = diags.iter().map(|d| d.short(&sources)).collect();
            failures.push(msgs.join("\n    "));
        }
    }
    failures
}

#[test]
fn every_standard_include_file_parses() {
    let mut files = Vec::new();
    files_with_ext(Path::new(INCLUDE_DIR), "inc", &mut files);
    if files.is_empty() {
        println!("SKIPPED: no .inc files under {INCLUDE_DIR} (POV-Ray is not installed)");
        return;
    }
    files.sort();
    let failures = parse_all(&files);
    for f in &failures {
        println!("FAIL {f}");
    }
    println!(
        "{} of {} include files parse",
        files.len() - failures.len(),
        files.len()
    );
    assert!(
        failures.is_empty(),
        "{} include files fail to parse",
        failures.len()
    );
}

#[test]
fn nearly_all_sample_scenes_parse() {
    let mut files = Vec::new();
    for dir in SCENE_DIRS {
        files_with_ext(Path::new(dir), "pov", &mut files);
    }
    if files.is_empty() {
        println!(
            "SKIPPED: no sample scenes under {SCENE_DIRS:?} (povray-examples is not installed)"
        );
        return;
    }
    files.sort();
    let failures = parse_all(&files);
    for f in &failures {
        println!("FAIL {f}");
    }
    let ok = files.len() - failures.len();
    let pct = 100.0 * ok as f64 / files.len() as f64;
    println!("{ok} of {} sample scenes parse ({pct:.1}%)", files.len());
    assert!(pct >= 97.0, "only {pct:.1}% of the sample scenes parse");
}
