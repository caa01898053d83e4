//! The corpus runner end to end with a fake `whitted` (a shell script that renders with POV-Ray,
//! fails, hangs or crashes depending on the scene), and the HTML report in headless Chromium.

#![cfg(unix)]

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use whitted::compare::process::run_with_timeout;
use whitted::compare::protocol::find_on_path;
use whitted::compare::{FlipStats, Image};
use whitted::corpus::report::{self, SceneResult};
use whitted::corpus::{CorpusArgs, Outcome, run_corpus};

fn temp_dir(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("whitted-corpus-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const SCENE: &str = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n\
    camera { location <0, 1, -3> look_at <0, 0.5, 0> right x*4/3 }\n\
    light_source { <2, 4, -3> color rgb 1 }\n\
    plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.2 } }\n\
    sphere { <0, 0.7, 0>, 0.7 pigment { color rgb <0.2, 0.4, 0.9> } finish { phong 0.5 } }\n";

/// A stand-in for `whitted render` following its command-line contract.
const FAKE_WHITTED: &str = r#"#!/bin/sh
scene=$2; shift 2
while [ $# -gt 0 ]; do
  case $1 in
    --width) w=$2; shift;;
    --height) h=$2; shift;;
    --output) out=$2; shift;;
  esac
  shift
done
case $(basename "$scene") in
  ok.pov) exec povray "+I$scene" "+O$out" "+W$w" "+H$h" -D -GA -A +FN16 >/dev/null 2>&1;;
  unsupported.pov) echo "unsupported: media (unsupported.pov:5:1)" >&2; echo "unsupported: photons" >&2; exit 3;;
  unsupported2.pov) echo "unsupported: media" >&2; exit 3;;
  parse.pov) printf '  \033[31m× parse error: expected a float\033[0m\n' >&2; exit 1;;
  eval.pov) echo "Error: undeclared identifier Foo" >&2; exit 1;;
  slow.pov) sleep 30;;
  crash.pov) kill -SEGV $$;;
esac
"#;

#[test]
fn corpus_run_classifies_every_outcome() {
    let dir = temp_dir("run");
    let scenes = dir.join("scenes");
    std::fs::create_dir_all(scenes.join("sub")).unwrap();
    for name in [
        "ok",
        "unsupported",
        "unsupported2",
        "parse",
        "eval",
        "slow",
        "sub/crash",
    ] {
        std::fs::write(scenes.join(format!("{name}.pov")), SCENE).unwrap();
    }
    let fake = dir.join("fake-whitted");
    std::fs::write(&fake, FAKE_WHITTED).unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let povray = find_on_path("povray");
    if povray.is_none() {
        println!("SKIPPED: povray not installed (the corpus runs without FLIP figures)");
    }

    let mut args = CorpusArgs::new(&scenes, dir.join("report"));
    args.width = 32;
    args.height = 24;
    args.timeout = 3.0;
    args.jobs = 2;
    args.whitted = Some(fake.clone());
    args.cache = Some(dir.join("cache"));
    let report = run_corpus(&args).unwrap();
    println!("{report}");
    let outcome = |name: &str| {
        report
            .results
            .iter()
            .find(|r| r.name == name)
            .unwrap_or_else(|| panic!("{name} missing"))
            .clone()
    };
    assert_eq!(report.results.len(), 7);
    assert_eq!(
        outcome("unsupported.pov").outcome,
        Outcome::Unsupported(vec!["media".into(), "photons".into()])
    );
    assert_eq!(
        outcome("parse.pov").outcome,
        Outcome::ParseError("parse error: expected a float".into())
    );
    assert_eq!(
        outcome("eval.pov").outcome,
        Outcome::EvalError("Error: undeclared identifier Foo".into())
    );
    assert_eq!(outcome("slow.pov").outcome, Outcome::Timeout);
    assert!(outcome("slow.pov").whitted_seconds.unwrap() < 15.0);
    assert_eq!(
        outcome("sub/crash.pov").outcome,
        Outcome::Crash("killed by signal 11".into())
    );
    assert_eq!(
        report::unsupported_counts(&report.results)[0],
        ("media".to_string(), 2)
    );
    let text = report.to_string();
    assert!(
        text.contains("unsupported features (scenes blocked):\n     2  media\n     1  photons"),
        "{text}"
    );

    let csv = std::fs::read_to_string(&report.csv).unwrap();
    assert_eq!(csv.lines().count(), 8);
    let html = std::fs::read_to_string(&report.html).unwrap();
    assert!(html.contains("<table id=\"scenes\">"));
    assert!(
        std::fs::read_to_string(&report.markdown)
            .unwrap()
            .starts_with("# whitted corpus report")
    );

    if let Some(_povray) = povray {
        // The fake renders ok.pov with POV-Ray itself: the protocol must find no difference.
        let ok = outcome("ok.pov");
        assert_eq!(ok.outcome, Outcome::Rendered);
        let stats = ok.flip.expect("FLIP against POV-Ray");
        assert!(stats.mean < 1e-6, "same renderer, FLIP {}", stats.mean);
        assert!(ok.speedup().is_some());
        assert!(
            text.starts_with("1 of 7 scenes render; 1 within FLIP 0.02, 1 within 0.05\n"),
            "{text}"
        );
        for thumb in [&ok.povray_thumb, &ok.whitted_thumb, &ok.heatmap_thumb] {
            let path = report
                .html
                .parent()
                .unwrap()
                .join(thumb.as_ref().expect("thumbnail"));
            let image = whitted::compare::image::load(&path).unwrap();
            assert_eq!((image.width, image.height), (32, 24));
        }
        // POV-Ray's renders are cached: a second run takes them from the cache (same wall times).
        let cached = std::fs::read_dir(dir.join("cache")).unwrap().count();
        assert_eq!(cached, 2 * 7, "an image and a metadata file per scene");
        args.filter = Some("ok".into());
        let again = run_corpus(&args).unwrap();
        assert_eq!(again.results.len(), 1);
        assert_eq!(again.results[0].povray_seconds, ok.povray_seconds);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

fn chromium() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|n| find_on_path(n))
}

/// Loads `page` in headless Chromium and returns the serialised DOM after its scripts ran.
fn dump_dom(chromium: &Path, page: &Path, profile: &Path) -> String {
    let url = format!("file://{}", page.display());
    let mut command = Command::new(chromium);
    command.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--allow-file-access-from-files",
        "--virtual-time-budget=5000",
    ]);
    command.arg(format!("--user-data-dir={}", profile.display()));
    command.arg("--dump-dom").arg(url);
    let outcome = run_with_timeout(&mut command, Some(Duration::from_secs(120))).unwrap();
    assert!(
        outcome.success(),
        "chromium failed: {:?}\n{}",
        outcome.status,
        outcome.stderr
    );
    outcome.stdout
}

fn span_text(dom: &str, id: &str) -> String {
    let start = dom
        .find(&format!("id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no #{id} in DOM"))
        + id.len()
        + 6;
    dom[start..].split('<').next().unwrap().to_string()
}

#[test]
fn html_report_thumbnails_load_in_chromium() {
    let Some(chromium) = chromium() else {
        println!("SKIPPED: chromium not installed (Debian package `chromium`)");
        return;
    };
    let dir = temp_dir("html");
    std::fs::create_dir_all(dir.join("images")).unwrap();
    let mut results = Vec::new();
    for (i, name) in ["a b.pov", "sub/c#1.pov"].iter().enumerate() {
        let id = format!("scene{i}");
        let mut thumbs = Vec::new();
        for (k, suffix) in ["povray", "whitted", "flip"].iter().enumerate() {
            let rel = format!("images/{id} {suffix}.png");
            Image::filled(16, 12, [k as f32 / 2.0, 0.5, 0.2])
                .save_rgb8(&dir.join(&rel))
                .unwrap();
            thumbs.push(Some(rel));
        }
        results.push(SceneResult {
            name: name.to_string(),
            outcome: Outcome::Rendered,
            flip: Some(FlipStats {
                mean: 0.01 * i as f64,
                median: 0.0,
                p95: 0.0,
                p99: 0.0,
                max: 0.0,
            }),
            whitted_seconds: Some(0.1),
            povray_seconds: Some(0.4),
            povray_status: "ok".into(),
            povray_thumb: thumbs[0].clone(),
            whitted_thumb: thumbs[1].clone(),
            heatmap_thumb: thumbs[2].clone(),
        });
    }
    let page = dir.join("index.html");
    std::fs::write(&page, report::to_html(&results)).unwrap();
    let dom = dump_dom(&chromium, &page, &dir.join("profile-1"));
    assert!(
        dom.contains("data-images-checked=\"yes\""),
        "the page's script did not run"
    );
    assert_eq!(span_text(&dom, "images-total"), "6");
    assert_eq!(span_text(&dom, "images-loaded"), "6");

    // A missing thumbnail is noticed.
    std::fs::remove_file(dir.join("images/scene1 flip.png")).unwrap();
    let dom = dump_dom(&chromium, &page, &dir.join("profile-2"));
    assert_eq!(span_text(&dom, "images-loaded"), "5");
    std::fs::remove_dir_all(&dir).unwrap();
}
