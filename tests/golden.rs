//! Golden-image tests: every case in tests/golden/ (see tests/golden/README.md).
//!
//! - `cargo test --test golden` checks all cases; a failing case leaves `actual.png`, `heatmap.png`
//!   and `reference.png` in `target/golden/<name>/`.
//! - `WHITTED_GOLDEN=a,b` runs only the named cases.
//! - `WHITTED_BLESS=1 cargo test --release --test golden` rewrites the references of whitted-sourced
//!   cases from whitted's current output (POV-Ray-sourced ones: tools/make_golden_refs.sh).

use std::path::{Path, PathBuf};

use whitted::compare::golden::{self, GoldenCase, ReferenceSource, Verdict};
use whitted::compare::protocol;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn artifacts() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"))
        .join("golden")
}

/// The cases selected by `WHITTED_GOLDEN` (all when unset).
fn selected_cases() -> Vec<GoldenCase> {
    let cases = golden::load_cases(&root()).unwrap_or_else(|e| panic!("bad golden case: {e}"));
    match std::env::var("WHITTED_GOLDEN") {
        Ok(names) if !names.trim().is_empty() => {
            let names: Vec<&str> = names.split(',').map(str::trim).collect();
            cases
                .into_iter()
                .filter(|c| names.contains(&c.name.as_str()))
                .collect()
        }
        _ => cases,
    }
}

#[test]
fn golden_images() {
    let whitted = PathBuf::from(env!("CARGO_BIN_EXE_whitted"));
    let bless = std::env::var("WHITTED_BLESS").is_ok_and(|v| !v.is_empty() && v != "0");
    let cases = selected_cases();
    assert!(
        !cases.is_empty(),
        "no golden cases under {}",
        root().display()
    );
    let mut failures = Vec::new();
    let (mut passed, mut pending, mut blessed) = (0, 0, 0);
    for case in &cases {
        let verdict = golden::check_case(case, &whitted, &artifacts(), bless);
        match &verdict {
            Verdict::Pass(stats) => {
                passed += 1;
                println!(
                    "golden {}: ok (FLIP mean {:.4} <= {})",
                    case.name, stats.mean, case.max_flip
                );
            }
            Verdict::Pending(why) => {
                pending += 1;
                println!("golden {}: PENDING: {why}", case.name);
            }
            Verdict::Blessed => {
                blessed += 1;
                println!(
                    "golden {}: blessed {}",
                    case.name,
                    case.reference().display()
                );
            }
            Verdict::Fail(why) => {
                println!("golden {}: FAILED: {why}", case.name);
                failures.push(format!("{}: {why}", case.name));
            }
        }
    }
    println!(
        "golden: {} cases, {passed} ok, {pending} pending, {blessed} blessed, {} failed",
        cases.len(),
        failures.len()
    );
    assert!(
        failures.is_empty(),
        "golden cases failed:\n{}",
        failures.join("\n")
    );
}

/// Renders the references of `source = "povray"` cases with POV-Ray (run by tools/make_golden_refs.sh).
#[test]
#[ignore = "writes reference images; run through tools/make_golden_refs.sh"]
fn make_povray_references() {
    let Some(povray) = protocol::find_povray(
        std::env::var_os("POVRAY")
            .filter(|p| !p.is_empty())
            .map(PathBuf::from)
            .as_deref(),
    ) else {
        println!("SKIPPED: povray not installed");
        return;
    };
    let work = artifacts().join("povray-work");
    for case in selected_cases()
        .iter()
        .filter(|c| c.source == ReferenceSource::Povray)
    {
        match golden::make_povray_reference(case, &povray, &work) {
            Ok(image) => println!(
                "{}: wrote {} ({}x{})",
                case.name,
                case.reference().display(),
                image.width,
                image.height
            ),
            Err(e) => panic!("{}: {e}", case.name),
        }
    }
}
