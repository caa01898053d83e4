//! Mutation test: our own test scenes with random token and line deletions, duplications and swaps
//! (deterministic seed). Every mutant must end in an image or a diagnostic within a bounded time:
//! never a panic, an internal error, a NaN pixel, a hang or an abort.

use std::path::{Path, PathBuf};
use std::time::Duration;

use whitted::stress::bad_input::{Outcome, RunOptions, run_source};

/// A small deterministic generator (xorshift64*), so a failure names a reproducible mutant.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Splits scene text into tokens that keep their trailing whitespace, so that joining them gives the
/// text back: words (identifiers, numbers, directives), strings, and single punctuation characters.
fn tokens(text: &str) -> Vec<&str> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let start = i;
        let c = b[i];
        if c == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' {
                i += 1;
            }
            i = (i + 1).min(b.len());
        } else if c.is_ascii_alphanumeric() || c == b'_' || c == b'#' || c == b'.' {
            i += 1;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_' || b[i] == b'.') {
                i += 1;
            }
        } else {
            // One character (a UTF-8 sequence stays whole).
            i += 1;
            while i < b.len() && !text.is_char_boundary(i) {
                i += 1;
            }
        }
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        out.push(&text[start..i]);
    }
    out
}

#[derive(Debug, Clone, Copy)]
enum Op {
    Delete,
    Duplicate,
    Swap,
}

/// One mutant: 1 to 3 edits, each on tokens or on whole lines.
fn mutate(text: &str, rng: &mut Rng) -> String {
    let edits = 1 + rng.below(3);
    let mut s = text.to_string();
    for _ in 0..edits {
        let by_lines = rng.below(2) == 0;
        let mut parts: Vec<String> = if by_lines {
            s.split_inclusive('\n').map(str::to_string).collect()
        } else {
            tokens(&s).into_iter().map(str::to_string).collect()
        };
        if parts.len() < 2 {
            break;
        }
        let op = [Op::Delete, Op::Duplicate, Op::Swap][rng.below(3)];
        let i = rng.below(parts.len());
        match op {
            Op::Delete => {
                parts.remove(i);
            }
            Op::Duplicate => {
                let p = parts[i].clone();
                parts.insert(i, p);
            }
            Op::Swap => {
                let j = rng.below(parts.len());
                parts.swap(i, j);
            }
        }
        s = parts.concat();
    }
    s
}

fn scenes() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut v: Vec<PathBuf> = Vec::new();
    for dir in ["tests/golden", "examples", "tests/cli_scenes"] {
        let Ok(rd) = std::fs::read_dir(root.join(dir)) else {
            continue;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                let s = p.join("scene.pov");
                if s.exists() {
                    v.push(s);
                }
            } else if p.extension().is_some_and(|x| x == "pov") {
                v.push(p);
            }
        }
    }
    v.sort();
    v
}

/// Mutants per scene (the whole test stays within a minute or two in the dev profile).
const MUTANTS_PER_SCENE: usize = 12;
/// No single mutant may take longer than this (a generous bound for a loaded machine: the point is
/// that none hangs).
const MAX_TIME: Duration = Duration::from_secs(60);

#[test]
fn mutants_give_an_image_or_a_diagnostic() {
    let scenes = scenes();
    assert!(
        scenes.len() >= 40,
        "expected our test scenes, found {}",
        scenes.len()
    );
    let mut rng = Rng(0x5EED_1234_ABCD_0007);
    let (mut images, mut diagnostics) = (0usize, 0usize);
    let mut failures = Vec::new();
    for path in &scenes {
        let text = std::fs::read_to_string(path).unwrap();
        for k in 0..MUTANTS_PER_SCENE {
            let mutant = mutate(&text, &mut rng);
            let options = RunOptions {
                width: 4,
                height: 3,
                path: path.clone(),
            };
            if std::env::var_os("WHITTED_MUTATION_TRACE").is_some() {
                eprintln!("{} mutant {k}", path.display());
                let _ = std::fs::write(
                    std::env::temp_dir().join("whitted-mutant-current.pov"),
                    &mutant,
                );
            }
            let (outcome, took) = run_source(&mutant, &options);
            let bad = match &outcome {
                Outcome::Image { nan_pixels } => {
                    images += 1;
                    (*nan_pixels > 0).then(|| format!("{nan_pixels} NaN channel values"))
                }
                Outcome::Diagnostic(_) => {
                    diagnostics += 1;
                    None
                }
                Outcome::InternalError(m) => Some(m.clone()),
            };
            let slow = (took > MAX_TIME).then(|| format!("took {took:?}"));
            if let Some(why) = bad.or(slow) {
                let dump = std::env::temp_dir().join(format!(
                    "whitted-mutant-{}-{k}.pov",
                    path.parent()
                        .and_then(|p| p.file_name())
                        .unwrap_or_default()
                        .to_string_lossy()
                ));
                let _ = std::fs::write(&dump, &mutant);
                failures.push(format!(
                    "{} mutant {k}: {why} (saved to {})",
                    path.display(),
                    dump.display()
                ));
            }
        }
    }
    eprintln!(
        "{} mutants of {} scenes: {images} rendered, {diagnostics} diagnostics",
        scenes.len() * MUTANTS_PER_SCENE,
        scenes.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Both kinds of ending must occur, or the mutations are not exercising anything.
    assert!(images > 0 && diagnostics > 0);
}

#[test]
fn tokens_join_back_to_the_text() {
    let t = "#declare A = <1, 2.5, -3>; // c\nsphere { A, 1 pigment { rgb \"x y\" } }\n";
    assert_eq!(tokens(t).concat(), t);
    assert!(tokens(t).len() > 20);
}

/// Runs `text` (as `dir/main.pov`) and returns the diagnostic it must end in, checking the time.
fn must_fail(dir: &Path, text: &str, limit: Duration) -> String {
    let options = RunOptions {
        width: 4,
        height: 3,
        path: dir.join("main.pov"),
    };
    std::fs::write(&options.path, text).unwrap();
    let (outcome, took) = run_source(text, &options);
    assert!(took < limit, "took {took:?} (limit {limit:?})");
    match outcome {
        Outcome::Diagnostic(m) => m,
        other => panic!("expected a diagnostic, got {other:?}"),
    }
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("whitted-limits-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn include_cycle_is_an_error() {
    let d = scratch("include");
    std::fs::write(d.join("a.inc"), "#include \"b.inc\"\n").unwrap();
    std::fs::write(d.join("b.inc"), "#include \"a.inc\"\n").unwrap();
    let m = must_fail(&d, "#include \"a.inc\"\n", Duration::from_secs(30));
    assert!(m.contains("#include nested more than"), "{m}");
    let m = must_fail(&d, "#include \"main.pov\"\n", Duration::from_secs(30));
    assert!(m.contains("#include nested more than"), "{m}");
}

#[test]
fn runaway_recursion_is_an_error() {
    let d = scratch("recursion");
    let m = must_fail(
        &d,
        "#macro M(N) M(N + 1) #end\nM(0)\n",
        Duration::from_secs(30),
    );
    assert!(m.contains("macro calls nested more than"), "{m}");
    // Mutual recursion through two macros.
    let m = must_fail(
        &d,
        "#macro A(N) B(N) #end\n#macro B(N) A(N) #end\nA(0)\n",
        Duration::from_secs(30),
    );
    assert!(m.contains("macro calls nested more than"), "{m}");
}

#[test]
fn endless_loop_is_an_error() {
    let d = scratch("loop");
    let m = must_fail(&d, "#while (1) #end\n", Duration::from_secs(120));
    assert!(m.contains("loop iterations"), "{m}");
}

#[test]
fn huge_array_is_an_error() {
    let d = scratch("array");
    let m = must_fail(
        &d,
        "#declare A = array[100000][100000][100000];\n",
        Duration::from_secs(30),
    );
    assert!(m.contains("array"), "{m}");
    let m = must_fail(&d, "#declare A = array[1e300];\n", Duration::from_secs(30));
    assert!(m.contains("array"), "{m}");
    // Below the element limit but gigabytes of memory: refused before anything is allocated
    // (it used to allocate 3 GiB and go on), so it ends at once.
    let m = must_fail(
        &d,
        "#declare A = array[99999999];\n",
        Duration::from_secs(5),
    );
    assert!(m.contains("GiB") && m.contains("limited to 1 GiB"), "{m}");
    let m = must_fail(
        &d,
        "#declare A = array[10000][10000];\n",
        Duration::from_secs(5),
    );
    assert!(m.contains("GiB"), "{m}");
}

#[test]
fn huge_strings_are_an_error() {
    let d = scratch("string");
    let m = must_fail(
        &d,
        "#declare S = \"xxxxxxxxxxxxxxxx\";\n#while (1) #declare S = concat(S, S); #end\n",
        Duration::from_secs(30),
    );
    assert!(m.contains("long") || m.contains("string"), "{m}");
}

#[test]
fn endless_loop_adding_objects_is_an_error_before_memory_runs_out() {
    let d = scratch("objects");
    let m = must_fail(
        &d,
        "#while (1) sphere { 0, 1 pigment { rgb 1 } } #end\n",
        Duration::from_secs(300),
    );
    assert!(m.contains("objects"), "{m}");
}
