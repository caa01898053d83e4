//! The command line: POV-Ray switches, INI files and `whitted render` give the same image; regions,
//! animations and error handling.

use std::path::{Path, PathBuf};
use std::process::Command;

fn whitted() -> Command {
    Command::new(env!("CARGO_BIN_EXE_whitted"))
}

fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/cli_scenes")
        .join(name)
}

fn out_dir(test: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli")
        .join(test);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().expect("run whitted");
    assert!(
        out.status.success(),
        "whitted failed: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn pixels(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

#[test]
fn povray_switches_ini_and_render_subcommand_agree() {
    let dir = out_dir("agree");
    let a = dir.join("a.png");
    let b = dir.join("b.png");
    let c = dir.join("c.png");
    let s = scene("ball.pov");
    run_ok(
        whitted()
            .args([
                "render",
                s.to_str().unwrap(),
                "--width",
                "96",
                "--height",
                "72",
                "-o",
            ])
            .arg(&a),
    );
    run_ok(
        whitted()
            .arg(format!("+I{}", s.display()))
            .arg(format!("+O{}", b.display()))
            .args(["+W96", "+H72"]),
    );
    let ini = dir.join("ball.ini");
    std::fs::write(
        &ini,
        format!("; an INI file as POV-Ray reads it\nInput_File_Name={}\nOutput_File_Name={}\nWidth=96\nHeight=72\n", s.display(), c.display()),
    )
    .unwrap();
    run_ok(whitted().arg(&ini));
    let (pa, pb, pc) = (pixels(&a), pixels(&b), pixels(&c));
    assert_eq!(pa.dimensions(), (96, 72));
    assert!(pa == pb, "+I/+O/+W/+H differs from `render`");
    assert!(pa == pc, "the INI file differs from `render`");
    // And the picture is not blank: the ball and the checker give many distinct colours.
    let mut colours: Vec<[u8; 4]> = pa.pixels().map(|p| p.0).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 50, "only {} colours", colours.len());
}

#[test]
fn a_region_has_exactly_the_pixels_of_the_full_render() {
    let dir = out_dir("region");
    let full = dir.join("full.png");
    let part = dir.join("part.png");
    let s = scene("ball.pov");
    run_ok(
        whitted()
            .args([
                "render",
                s.to_str().unwrap(),
                "--width",
                "96",
                "--height",
                "72",
                "-o",
            ])
            .arg(&full),
    );
    // POV-Ray's switches: rows 11..40 and columns 21..70, 1-based and inclusive.
    run_ok(
        whitted()
            .arg(format!("+I{}", s.display()))
            .arg(format!("+O{}", part.display()))
            .args(["+W96", "+H72", "+SR11", "+ER40", "+SC21", "+EC70"]),
    );
    let (f, p) = (pixels(&full), pixels(&part));
    assert_eq!(p.dimensions(), (50, 30));
    for y in 0..30 {
        for x in 0..50 {
            assert_eq!(
                p.get_pixel(x, y),
                f.get_pixel(x + 20, y + 10),
                "pixel ({x}, {y}) of the region"
            );
        }
    }
}

#[test]
fn animation_numbers_frames_and_advances_the_clock() {
    let dir = out_dir("anim");
    let s = scene("clock.pov");
    let log = run_ok(
        whitted()
            .current_dir(&dir)
            .arg(format!("+I{}", s.display()))
            .args([
                "+W48", "+H36", "+KFI1", "+KFF10", "+KI0", "+KF1", "+SF2", "+EF4",
            ]),
    );
    for n in 2..=4 {
        assert!(
            dir.join(format!("clock{n:02}.png")).exists(),
            "frame {n} missing; stderr:\n{log}"
        );
    }
    assert!(!dir.join("clock01.png").exists() && !dir.join("clock05.png").exists());
    assert!(log.contains("frame 2 clock 0.111 delta 0.111"), "{log}");
    assert!(log.contains("frame 4 clock 0.333"), "{log}");
    // The ball moves between frames.
    assert!(pixels(&dir.join("clock02.png")) != pixels(&dir.join("clock04.png")));
}

#[test]
fn unknown_switches_and_missing_files_are_named() {
    let out = whitted().args(["+Iball.pov", "+Zoom"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("+Zoom"));
    let out = whitted()
        .args(["render", "/nonexistent/x.pov"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/x.pov"));
}

#[test]
fn check_summarises_or_points_at_the_error() {
    let out = whitted()
        .arg("check")
        .arg(scene("ball.pov"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("ok: 2 objects, 1 lights, perspective camera"),
        "{text}"
    );
    let dir = out_dir("check");
    let bad = dir.join("bad.pov");
    std::fs::write(
        &bad,
        "#declare A = 1;\nsphere { <0,0,0>, A pigment { rgb <1,0,0> }\n",
    )
    .unwrap();
    let out = whitted().arg("check").arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.pov"));
}

#[test]
fn render_without_a_scene_draws_the_builtin_whitted_scene() {
    let dir = out_dir("builtin");
    run_ok(
        whitted()
            .current_dir(&dir)
            .args(["render", "--width", "64", "--height", "48"]),
    );
    let img = pixels(&dir.join("whitted.png"));
    assert_eq!(img.dimensions(), (64, 48));
}

#[test]
fn completions_are_generated() {
    let out = whitted().args(["completions", "bash"]).output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("crosscheck"));
}
