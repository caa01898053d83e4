//! The corpus runner on a few of POV-Ray's installed sample scenes, with the real whitted binary:
//! POV-Ray must render them (from each scene's own folder, with the include path) and every scene
//! must get an outcome. Skips when POV-Ray or its sample scenes are not installed.

use std::path::PathBuf;

use whitted::compare::protocol::find_on_path;
use whitted::corpus::{CorpusArgs, default_scene_dir, run_corpus};

#[test]
fn sample_scenes_get_outcomes_and_povray_references() {
    if find_on_path("povray").is_none() {
        println!("SKIPPED: povray not installed");
        return;
    }
    let Some(scenes) = default_scene_dir() else {
        println!("SKIPPED: povray-examples not installed");
        return;
    };
    let dir = std::env::temp_dir().join(format!("whitted-corpus-samples-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut args = CorpusArgs::new(scenes.join("objects"), dir.join("report"));
    // torus1.pov, wtorus.pov, quartic/*torus*: small scenes that include colors.inc etc. from the library path.
    args.filter = Some("torus".into());
    args.width = 40;
    args.height = 30;
    args.timeout = 120.0;
    args.whitted = Some(PathBuf::from(env!("CARGO_BIN_EXE_whitted")));
    args.cache = Some(dir.join("cache"));
    let report = run_corpus(&args).unwrap();
    println!("{report}");
    assert!(report.results.len() >= 2, "{} scenes", report.results.len());
    for result in &report.results {
        assert_eq!(
            result.povray_status, "ok",
            "POV-Ray failed on {}",
            result.name
        );
        assert!(result.povray_thumb.is_some());
        println!(
            "{}: {} (POV-Ray {:.2} s)",
            result.name,
            result.outcome,
            result.povray_seconds.unwrap()
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
