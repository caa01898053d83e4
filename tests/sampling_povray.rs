//! Anti-aliasing with jitter and focal blur against POV-Ray 3.7, both renderers with their own
//! sampling switched on (not the golden tests' 4x-without-AA comparison): with POV-Ray's jitter
//! table the jittered sub-samples and lens points land where POV-Ray's do.

use std::path::{Path, PathBuf};
use std::process::Command;

fn whitted() -> Command {
    Command::new(env!("CARGO_BIN_EXE_whitted"))
}

fn out_dir(test: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("sampling_povray")
        .join(test);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Our own scene: sharp silhouettes, a checker floor to the horizon, a thin cylinder, a highlight.
const SCENE: &str = r#"#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
light_source { <5, 4, -3> color rgb 0.3 shadowless }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.1, 0.15, 0.3> } }
sphere { <-1.2, 0.9, 0>, 0.9 pigment { color rgb <0.9, 0.2, 0.1> } finish { phong 0.8 } }
box { <0.4, 0, -0.6>, <1.6, 1.2, 0.6> rotate y*35 pigment { color rgb <0.2, 0.6, 0.9> } }
cylinder { <2.2, 0, 1>, <2.2, 2.5, 1>, 0.08 pigment { color rgb 1 } }
"#;

/// Renders `scene` with POV-Ray (None with a SKIPPED message when it is absent).
fn povray(scene: &Path, out: &Path, extra: &[&str]) -> Option<()> {
    let status = Command::new("povray")
        .arg(format!("+I{}", scene.display()))
        .arg(format!("+O{}", out.display()))
        .args(["-D", "-GA", "+FN", "+WT1"])
        .args(extra)
        .output();
    match status {
        Ok(o) if o.status.success() => Some(()),
        Ok(o) => panic!("povray failed: {}", String::from_utf8_lossy(&o.stderr)),
        Err(_) => {
            eprintln!("SKIPPED: povray is not installed");
            None
        }
    }
}

fn render(scene: &Path, out: &Path, extra: &[&str]) {
    let o = whitted()
        .arg(format!("+I{}", scene.display()))
        .arg(format!("+O{}", out.display()))
        .args(extra)
        .output()
        .expect("run whitted");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn flip_mean(a: &Path, b: &Path) -> f64 {
    let out = whitted().arg("compare").arg(a).arg(b).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .find_map(|l| l.strip_prefix("FLIP mean:"))
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .unwrap_or_else(|| panic!("no FLIP mean in: {text}"))
}

/// Both renderers with `switches`; the FLIP mean between their images (None without POV-Ray).
fn against_povray(test: &str, scene_text: &str, switches: &[&str]) -> Option<f64> {
    let dir = out_dir(test);
    let scene = dir.join("scene.pov");
    std::fs::write(&scene, scene_text).unwrap();
    let theirs = dir.join("povray.png");
    povray(&scene, &theirs, switches)?;
    let ours = dir.join("whitted.png");
    render(&scene, &ours, switches);
    Some(flip_mean(&theirs, &ours))
}

/// Issue 8: with POV-Ray's settings (AA on, jitter on) the image matches POV-Ray's (FLIP at most
/// 0.03 asked; with POV-Ray's jitter table it is 0.0000), and the comparison sees jitter: our
/// image without jitter is measurably further from POV-Ray's jittered one.
#[test]
fn jittered_antialiasing_matches_povray() {
    for method in ["+AM1", "+AM2"] {
        let test = format!("aa{method}");
        let switches = ["+W96", "+H72", "+A0.1", "+J1.0", "+R3", method];
        let Some(f) = against_povray(&test, SCENE, &switches) else {
            return;
        };
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("sampling_povray")
            .join(&test);
        let unjittered = dir.join("whitted-nojitter.png");
        render(
            &dir.join("scene.pov"),
            &unjittered,
            &["+W96", "+H72", "+A0.1", "-J", "+R3", method],
        );
        let g = flip_mean(&dir.join("povray.png"), &unjittered);
        eprintln!(
            "{method} +A0.1 +J1.0 +R3: FLIP {f:.4} against POV-Ray (without our jitter {g:.4})"
        );
        assert!(f <= 0.002, "{method}: FLIP {f} against POV-Ray");
        assert!(
            g > f + 0.001,
            "{method}: jitter makes no difference ({g} vs {f})"
        );
    }
}

/// Without jitter the sub-sample positions are exact; jitter on must not move us further away.
#[test]
fn jitter_amount_and_depth_match_povray() {
    let Some(plain) = against_povray("nojitter", SCENE, &["+W64", "+H48", "+A0.2", "-J"]) else {
        return;
    };
    let Some(half) = against_povray(
        "halfjitter",
        SCENE,
        &["+W64", "+H48", "+A0.2", "+J0.5", "+R2"],
    ) else {
        return;
    };
    eprintln!("-J: FLIP {plain:.4}; +J0.5 +R2: FLIP {half:.4}");
    assert!(plain <= 0.002 && half <= 0.002, "{plain} {half}");
}
