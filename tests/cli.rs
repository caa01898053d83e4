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
    // POV-Ray 3.7 writes the whole frame, opaque black outside the region.
    assert_eq!(p.dimensions(), (96, 72));
    for y in 0..72 {
        for x in 0..96 {
            let inside = (20..70).contains(&x) && (10..40).contains(&y);
            let want = if inside {
                *f.get_pixel(x, y)
            } else {
                image::Rgba([0, 0, 0, 255])
            };
            assert_eq!(*p.get_pixel(x, y), want, "pixel ({x}, {y})");
        }
    }
    // The modern spelling (0-based, inclusive) gives the same file.
    let part2 = dir.join("part2.png");
    run_ok(
        whitted()
            .args([
                "render",
                s.to_str().unwrap(),
                "--width",
                "96",
                "--height",
                "72",
                "--region",
                "20,10,69,39",
                "-o",
            ])
            .arg(&part2),
    );
    assert!(pixels(&part2) == p);
    // A region beyond the image is refused, as POV-Ray refuses it.
    let out = whitted()
        .arg(format!("+I{}", s.display()))
        .args(["+W96", "+H72", "+SC97", "-F"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("start column"));
}

/// Renders `scene` with POV-Ray into `out` (None with a SKIPPED message when POV-Ray is absent).
fn povray(scene: &Path, out: &Path, extra: &[&str]) -> Option<()> {
    let status = Command::new("povray")
        .arg(format!("+I{}", scene.display()))
        .arg(format!("+O{}", out.display()))
        .args(["-D", "-GA", "+FN"])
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

fn flip_mean(a: &Path, b: &Path) -> f64 {
    let out = whitted().arg("compare").arg(a).arg(b).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .find_map(|l| l.strip_prefix("FLIP mean:"))
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .unwrap_or_else(|| panic!("no FLIP mean in: {text}"))
}

#[test]
fn quality_levels_do_what_povray_does() {
    let dir = out_dir("quality");
    let s = scene("glass.pov");
    let mut images = Vec::new();
    for q in [0, 1, 3, 4, 5, 7, 9] {
        let ours = dir.join(format!("q{q}.png"));
        run_ok(
            whitted()
                .arg(format!("+I{}", s.display()))
                .arg(format!("+O{}", ours.display()))
                .args(["+W96", "+H72", &format!("+Q{q}")]),
        );
        images.push(pixels(&ours));
        let theirs = dir.join(format!("q{q}-povray.png"));
        if povray(&s, &theirs, &["+W96", "+H72", &format!("+Q{q}")]).is_none() {
            continue;
        }
        let m = flip_mean(&theirs, &ours);
        eprintln!("+Q{q}: FLIP {m:.4} against POV-Ray");
        assert!(m <= 0.02, "+Q{q}: FLIP {m} against POV-Ray");
    }
    // 0 and 1 are the same level; every other step changes the picture.
    assert!(images[0] == images[1], "+Q0 and +Q1 differ");
    for w in images[1..].windows(2) {
        assert!(w[0] != w[1], "two quality levels give the same image");
    }
    // At +Q0 a surface is its pigment, unlit: the mirror ball's centre is rgb <0.9, 0.9, 1> in sRGB.
    let centre = images[0].get_pixel(26, 33).0;
    assert_eq!(&centre[..3], &[243, 243, 255], "{centre:?}");
}

fn stats_lines(log: &str) -> Vec<String> {
    // The counts, without the times, which differ from run to run (and without what mpirun prints).
    log.lines()
        .skip_while(|l| !l.starts_with("Render Statistics"))
        .take_while(|l| !l.starts_with("Time by phase"))
        .map(str::to_string)
        .collect()
}

#[test]
fn stats_count_rays_and_tests_the_same_for_any_thread_count() {
    let s = scene("glass.pov");
    let run = |threads: &str| {
        let out = whitted()
            .arg(format!("+I{}", s.display()))
            .args(["+W64", "+H48", "+A0.3", "-F", "+GS", "-GD"])
            .arg(format!("+WT{threads}"))
            .output()
            .unwrap();
        assert!(out.status.success());
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let one = run("1");
    let two = run("2");
    assert!(stats_lines(&one).len() > 10, "{one}");
    assert_eq!(stats_lines(&one), stats_lines(&two), "{one}\n{two}");
    let num = |label: &str| -> u64 {
        one.lines()
            .find_map(|l| l.trim_start().strip_prefix(label))
            .and_then(|v| v.split_whitespace().next()?.parse().ok())
            .unwrap_or_else(|| panic!("no `{label}` in:\n{one}"))
    };
    assert_eq!(num("Pixels:"), 64 * 48);
    // Anti-aliasing adds samples: more camera rays than pixels.
    assert!(num("Camera Rays:") > 64 * 48, "{one}");
    assert!(num("Shadow Ray Tests:") > 0 && num("Reflected Rays:") > 0);
    assert!(num("Refracted Rays:") > 0 && num("Transmitted Rays:") > 0);
    for shape in ["Sphere", "Plane", "Box"] {
        assert!(num(shape) > 0, "{shape}: {one}");
    }
    for phase in [
        "Parse:",
        "Evaluate:",
        "Lower:",
        "Build BVH:",
        "Render:",
        "Write:",
    ] {
        assert!(one.contains(phase), "{phase} missing: {one}");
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
    // POV-Ray 3.7's numbering (checked with povray): as many digits as the final frame number has,
    // after the name given with +O.
    run_ok(
        whitted()
            .current_dir(&dir)
            .arg(format!("+I{}", s.display()))
            .args(["+W16", "+H12", "+KFI1", "+KFF5", "+SF4", "+EF4", "-GD"]),
    );
    assert!(dir.join("clock4.png").exists());
    run_ok(
        whitted()
            .current_dir(&dir)
            .arg(format!("+I{}", s.display()))
            .args([
                "+W16", "+H12", "+KFI8", "+KFF12", "+SF8", "+EF8", "+Ocl.png", "-GD",
            ]),
    );
    assert!(dir.join("cl08.png").exists());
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

/// `mpirun` with what it needs on one machine (as root, more ranks than cores), or None with a
/// SKIPPED message where MPI is not there.
fn mpirun(ranks: u32) -> Option<Command> {
    if !cfg!(feature = "mpi") {
        eprintln!(
            "SKIPPED: whitted was built without the `mpi` feature (tools/test.sh turns it on where mpicc is installed)"
        );
        return None;
    }
    if Command::new("mpirun").arg("--version").output().is_err() {
        eprintln!("SKIPPED: mpirun is not installed");
        return None;
    }
    let mut c = Command::new("mpirun");
    c.args(["--allow-run-as-root", "--oversubscribe", "-n"])
        .arg(ranks.to_string())
        // Shared memory between the ranks without the kernel's cross-memory attach (containers).
        .env("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
        .arg(env!("CARGO_BIN_EXE_whitted"));
    Some(c)
}

#[test]
fn mpi_ranks_give_the_single_process_image_and_statistics() {
    let Some(mut tiles) = mpirun(3) else { return };
    let dir = out_dir("mpi");
    let s = scene("glass.pov");
    let single = dir.join("single.png");
    let common = |c: &mut Command| {
        c.arg(format!("+I{}", s.display()))
            .args(["+W100", "+H70", "+A0.1", "+AM2", "+GS", "-GD", "+WT1"]);
    };
    let mut one = whitted();
    common(&mut one);
    let log1 = run_ok(one.arg(format!("+O{}", single.display())));
    // Tiles dealt out over 3 ranks.
    let split = dir.join("split.png");
    common(&mut tiles);
    let log3 = run_ok(tiles.arg(format!("+O{}", split.display())));
    assert!(
        std::fs::read(&single).unwrap() == std::fs::read(&split).unwrap(),
        "3 ranks give another file than one process"
    );
    assert!(stats_lines(&log1).len() > 10, "{log1}");
    assert_eq!(stats_lines(&log1), stats_lines(&log3), "{log1}\n{log3}");
    assert!(log3.contains("1 thread(s) x 3 process(es)"), "{log3}");
    // A region over 3 ranks.
    let region1 = dir.join("region1.png");
    let region3 = dir.join("region3.png");
    let reg = ["+SR7", "+ER60", "+SC15", "+EC81"];
    let mut one = whitted();
    common(&mut one);
    run_ok(one.args(reg).arg(format!("+O{}", region1.display())));
    let mut three = mpirun(3).unwrap();
    common(&mut three);
    run_ok(three.args(reg).arg(format!("+O{}", region3.display())));
    assert!(std::fs::read(&region1).unwrap() == std::fs::read(&region3).unwrap());
    // An animation of 4 frames over 3 ranks: split by frames, rank 0 writes every file.
    let anim = dir.join("anim");
    std::fs::create_dir_all(&anim).unwrap();
    let clock = scene("clock.pov");
    let frames = ["+W40", "+H30", "+KFI1", "+KFF4", "-GD"];
    run_ok(
        whitted()
            .arg(format!("+I{}", clock.display()))
            .arg(format!("+O{}/one.png", anim.display()))
            .args(frames),
    );
    let mut three = mpirun(3).unwrap();
    run_ok(
        three
            .arg(format!("+I{}", clock.display()))
            .arg(format!("+O{}/three.png", anim.display()))
            .args(frames),
    );
    for n in 1..=4 {
        let a = std::fs::read(anim.join(format!("one{n}.png"))).unwrap();
        let b = std::fs::read(anim.join(format!("three{n}.png")))
            .unwrap_or_else(|e| panic!("frame {n} of the MPI run: {e}"));
        assert!(a == b, "frame {n} differs");
    }
}
