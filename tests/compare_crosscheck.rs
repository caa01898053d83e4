//! `crosscheck` end to end: POV-Ray against a fake whitted that is POV-Ray itself, so the protocol
//! must report no difference, two wall times and a three-panel sheet.

#![cfg(unix)]

use std::os::unix::fs::PermissionsExt;

use whitted::compare::protocol::find_on_path;
use whitted::compare::{CrosscheckArgs, image, run_crosscheck};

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
exec povray "+I$scene" "+O$out" "+W$w" "+H$h" -D -GA -A +FN16 >/dev/null 2>&1
"#;

#[test]
fn crosscheck_against_povray_itself() {
    if find_on_path("povray").is_none() {
        println!("SKIPPED: povray not installed");
        return;
    }
    let dir = std::env::temp_dir().join(format!("whitted-crosscheck-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let fake = dir.join("fake-whitted");
    std::fs::write(&fake, FAKE_WHITTED).unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden/sphere_checker/scene.pov");
    let args = CrosscheckArgs {
        scene,
        width: 40,
        height: 30,
        povray: None,
        out: Some(dir.join("out")),
        include_paths: vec![],
        timeout: Some(120.0),
        povray_args: vec![],
        whitted_args: vec![],
        whitted: Some(fake),
    };
    let report = run_crosscheck(&args).unwrap();
    let text = report.to_string();
    println!("{text}");
    assert!(text.starts_with("FLIP mean: 0.0000\n"), "{text}");
    assert_eq!(report.flip.max, 0.0);
    assert!(report.povray_time.as_secs_f64() > 0.0 && report.whitted_time.as_secs_f64() > 0.0);
    let sheet = image::load(&report.sheet).unwrap();
    assert_eq!((sheet.width, sheet.height), (3 * 40 + 2 * 4, 30));
    let pov = image::load(&report.povray_image).unwrap();
    assert_eq!((pov.width, pov.height), (40, 30));

    if std::env::var_os("WHITTED_KEEP_TEST_OUTPUT").is_none() {
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
