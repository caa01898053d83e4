//! Unit tests of the interpreter core that need more than a `#debug` comparison (the case suite in
//! `tests/eval_cases/` covers the language itself).

use typed_arena::Arena;

use super::interp::Interp;
use super::{EvalOptions, EvalOutput, evaluate};
use crate::diagnostics::SourceMap;

fn run_with(src: &str, options: &EvalOptions) -> (EvalOutput, SourceMap) {
    let mut sources = SourceMap::new();
    let id = sources.add("test.pov", src);
    let out = evaluate(&mut sources, id, options);
    (out, sources)
}

fn run(src: &str) -> (EvalOutput, SourceMap) {
    run_with(
        src,
        &EvalOptions {
            debug_to_stderr: false,
            ..EvalOptions::default()
        },
    )
}

fn first_error(out: &EvalOutput) -> &crate::diagnostics::Diagnostic {
    out.diagnostics
        .iter()
        .find(|d| d.is_error())
        .expect("an error")
}

#[test]
fn endless_loop_stops_with_an_error() {
    let mut sources = SourceMap::new();
    let id = sources.add("loop.pov", "#while (1) #end\n");
    let (file, diags) = crate::syntax::parse(&sources, id);
    assert!(diags.is_empty(), "{diags:?}");
    let arena = Arena::new();
    let file = arena.alloc(file);
    let options = EvalOptions {
        debug_to_stderr: false,
        ..EvalOptions::default()
    };
    let mut interp = Interp::new(&mut sources, &arena, &options, id);
    interp.loop_limit = 1000;
    let err = interp
        .run_top_level(&file.items)
        .expect_err("the loop must be stopped");
    assert!(
        err.diagnostic()
            .message
            .contains("more than 1000 loop iterations"),
        "{}",
        err.diagnostic().message
    );
}

#[test]
fn errors_in_macros_name_the_call_chain() {
    let (out, sources) =
        run("#macro Inner(A) #declare B = A + Nope; #end\n#macro Outer() Inner(1) #end\nOuter()\n");
    let d = first_error(&out);
    assert!(d.message.contains("undeclared identifier `Nope`"));
    let notes: Vec<String> = d
        .notes
        .iter()
        .map(|n| format!("{} {}", sources.location(n.span), n.message))
        .collect();
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert!(
        notes[0].contains("test.pov:2:") && notes[0].contains("macro `Inner`"),
        "{notes:?}"
    );
    assert!(
        notes[1].contains("test.pov:3:") && notes[1].contains("macro `Outer`"),
        "{notes:?}"
    );
}

#[test]
fn errors_in_expression_macros_name_the_call() {
    let (out, _) = run("#macro Half(A) (A / Missing) #end\n#declare X = Half(4);\n");
    let d = first_error(&out);
    assert_eq!(d.notes.len(), 1);
    assert!(d.notes[0].message.contains("macro `Half`"));
}

#[test]
fn command_line_declares_are_visible() {
    let options = EvalOptions {
        declares: vec![("Quality".into(), 3.0)],
        debug_to_stderr: false,
        ..EvalOptions::default()
    };
    let (out, _) = run_with("#debug str(Quality, 0, 0)\n", &options);
    assert_eq!(out.debug_output, "3");
}

#[test]
fn animation_options_reach_the_scene() {
    let options = EvalOptions {
        clock: 0.25,
        clock_on: true,
        frame_number: 7,
        image_width: 64,
        debug_to_stderr: false,
        ..EvalOptions::default()
    };
    let (out, _) = run_with(
        "#debug concat(str(clock,0,2), \" \", str(clock_on,0,0), \" \", str(frame_number,0,0), \" \", str(image_width,0,0))\n",
        &options,
    );
    assert_eq!(out.debug_output, "0.25 1 7 64");
}

#[test]
fn version_is_recorded_for_the_scene() {
    let (out, _) = run("#version 3.7;\n");
    let scene = out.scene.expect("a scene");
    assert_eq!(scene.language_version, 3.7);
    assert!(scene.version_given);
    let (out, _) = run("#declare A = 1;\n");
    let scene = out.scene.expect("a scene");
    assert_eq!(scene.language_version, 3.62);
    assert!(!scene.version_given);
}

#[test]
fn deep_recursion_is_an_error_not_a_crash() {
    let (out, _) = run("#macro R(N) R(N+1) #end\n#declare X = R(0);\n");
    assert!(first_error(&out).message.contains("nested more than 256"));
}

#[test]
fn huge_arrays_are_refused() {
    let (out, _) = run("#declare A = array[100000][100000];\n");
    assert!(first_error(&out).message.contains("array larger than"));
}

#[test]
fn debug_output_is_collected_in_order() {
    let (out, _) = run("#debug \"a\"\n#for (I, 1, 3) #debug str(I, 0, 0) #end\n#debug \"b\\n\"\n");
    assert_eq!(out.debug_output, "a123b\n");
}

#[test]
fn srgb_needs_assumed_gamma() {
    let (out, _) = run("#version 3.7;\n#declare C = srgb 0.5;\n");
    assert!(
        first_error(&out).message.contains("assumed_gamma"),
        "{:?}",
        out.diagnostics
    );
}

#[test]
fn file_write_and_read_back_like_povray() {
    // Expected text and output from POV-Ray 3.7 on the same scene (with its own temporary path).
    let path = std::env::temp_dir().join(format!("whitted_eval_io_{}.txt", std::process::id()));
    let p = path.display().to_string();
    let src = format!(
        "#version 3.7;\n#fopen F \"{p}\" write\n#write (F, 1.5, \",\", <1,2,3>, \",\", \"\\\"str\\\"\", \",\", 1234567, \",\", 0.00001234, \"\\n\")\n#fclose F\n#fopen G \"{p}\" read\n#read (G, A, B, C, D)\n#debug concat(str(A,0,3), \" \", vstr(3,B,\",\",0,1), \" \", C, \" \", str(D,0,0), \"\\n\")\n#ifdef (G) #debug \"G open\\n\" #end\n#read (G, E)\n#debug concat(str(E,0,8), \"\\n\")\n#ifdef (G) #debug \"G still open\\n\" #else #debug \"G closed at end\\n\" #end\n"
    );
    let (out, _) = run(&src);
    let written = std::fs::read_to_string(&path).unwrap_or_default();
    let _ = std::fs::remove_file(&path);
    assert!(
        out.diagnostics.iter().all(|d| !d.is_error()),
        "{:?}",
        out.diagnostics
    );
    assert_eq!(written, "1.5,<1,2,3> ,\"str\",1.23457e+06,1.234e-05\n");
    assert_eq!(
        out.debug_output,
        "1.500 1.0,2.0,3.0 str 1234570\nG open\n0.00001234\nG closed at end\n"
    );
}

/// A timing probe: `cargo test --lib perf_million -- --ignored --nocapture` (POV-Ray 3.7 parses the same
/// loop in about 0.8 s of CPU).
#[test]
#[ignore]
fn perf_million_iterations() {
    let t = std::time::Instant::now();
    let (out, _) = run(
        "#declare S = 0;\n#for (I, 1, 1000000) #declare S = S + sin(I)*2; #end\n#debug concat(str(S,0,3), \"\\n\")\n",
    );
    assert!(out.diagnostics.is_empty(), "{:?}", out.diagnostics);
    eprintln!("{} in {:?}", out.debug_output.trim_end(), t.elapsed());
}

/// The finish of every object's only layer.
fn finishes(out: &EvalOutput) -> Vec<std::sync::Arc<crate::desc::Finish>> {
    let scene = out.scene.as_ref().expect("a scene");
    scene
        .objects
        .iter()
        .map(|o| match o.texture.as_ref().map(|t| &t.layers[..]) {
            Some([crate::desc::TextureLayer::Plain(p)]) => std::sync::Arc::clone(&p.finish),
            other => panic!("one plain layer expected, got {other:?}"),
        })
        .collect()
}

#[test]
fn equal_finishes_share_one_arc_and_different_ones_do_not() {
    let (out, _) = run(
        "#for (I, 0, 2)\n sphere { 0, 1 finish { phong 0.4 } }\n#end\n\
         sphere { 0, 1 finish { phong 0.5 } }\n\
         sphere { 0, 1 finish { phong 0.4 } }\n\
         sphere { 0, 1 finish { phong 0.4 ambient -0 } }\n\
         sphere { 0, 1 finish { phong 0.4 ambient 0 } }\n",
    );
    let f = finishes(&out);
    assert_eq!(f.len(), 7);
    assert!(std::sync::Arc::ptr_eq(&f[0], &f[1]) && std::sync::Arc::ptr_eq(&f[1], &f[2]));
    assert!(!std::sync::Arc::ptr_eq(&f[2], &f[3]));
    assert_eq!(f[3].phong, 0.5);
    assert!(!std::sync::Arc::ptr_eq(&f[3], &f[4]));
    assert_eq!(*f[4], *f[0]);
    // `-0` and `0` compare equal as floats but are kept apart, as lowering's keys keep them.
    assert!(!std::sync::Arc::ptr_eq(&f[5], &f[6]));
    assert!(f[5].ambient.x.is_sign_negative() && !f[6].ambient.x.is_sign_negative());
}

#[test]
fn same_bits_tells_every_field_apart() {
    use crate::desc::{Finish, Irid};
    let base = Finish::default();
    assert!(base.same_bits(&base.clone()));
    let edits: Vec<fn(&mut Finish)> = vec![
        |f| f.ambient.y = 0.3,
        |f| f.emission.z = 1.0,
        |f| f.diffuse = 0.7,
        |f| f.diffuse_back = 0.1,
        |f| f.brilliance = 2.0,
        |f| f.phong = 1.0,
        |f| f.phong_size = 10.0,
        |f| f.specular = 0.2,
        |f| f.roughness = 0.01,
        |f| f.metallic = 1.0,
        |f| f.reflection.min.x = 0.1,
        |f| f.reflection.max.y = 0.1,
        |f| f.reflection.fresnel = true,
        |f| f.reflection.falloff = 2.0,
        |f| f.reflection.exponent = 2.0,
        |f| f.reflection.metallic = 1.0,
        |f| f.conserve_energy = true,
        |f| f.crand = 0.1,
        |f| {
            f.irid = Some(Irid {
                amount: 0.1,
                thickness: 0.2,
                turbulence: 0.3,
            })
        },
    ];
    for (i, edit) in edits.iter().enumerate() {
        let mut f = base.clone();
        edit(&mut f);
        assert!(!base.same_bits(&f) && !f.same_bits(&base), "field edit {i}");
        assert!(f.same_bits(&f.clone()), "field edit {i}");
    }
}

#[test]
fn interned_names_keep_dynamic_scoping() {
    // A macro's parameter hides the global of the same name, `#local` stays in the macro, `#declare`
    // inside it reaches the global, `#undef` removes the innermost, and names from an included file
    // are the same names.
    let dir = std::env::temp_dir().join(format!("whitted-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let inc = dir.join("names_inc.inc");
    std::fs::write(&inc, "#declare FromInc = A + 100;\n#local IncLocal = 1;\n").expect("write");
    let src = format!(
        "#declare A = 1;\n\
         #macro M(A) #local B = A * 2; #declare C = B + A; #end\n\
         M(5)\n\
         #debug concat(str(A,0,0), \" \", str(C,0,0), \" \")\n\
         #ifdef (B) #debug \"B leaked \" #end\n\
         #include \"{}\"\n\
         #debug concat(str(FromInc,0,0), \" \")\n\
         #ifdef (IncLocal) #debug \"IncLocal leaked \" #end\n\
         #declare D = 1; #undef D\n\
         #ifndef (D) #debug \"D gone\" #end\n",
        inc.display()
    );
    let (out, _) = run(&src);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        !out.diagnostics.iter().any(|d| d.is_error()),
        "{:?}",
        out.diagnostics
    );
    assert_eq!(out.debug_output, "1 15 101 D gone");
}

#[test]
fn discard_still_drops_values_that_own_memory() {
    use super::value::{Array, Value};
    use std::cell::RefCell;
    use std::rc::Rc;
    let arr = Rc::new(RefCell::new(Array {
        dims: vec![1],
        elems: vec![Some(Value::Float(1.0))],
        span: crate::diagnostics::Span::detached(),
    }));
    Value::Array(Rc::clone(&arr)).discard();
    assert_eq!(Rc::strong_count(&arr), 1);
    let s: std::sync::Arc<str> = std::sync::Arc::from("text");
    Value::String(std::sync::Arc::clone(&s)).discard();
    assert_eq!(std::sync::Arc::strong_count(&s), 1);
    Value::Float(2.0).discard();
}

#[test]
fn float_fast_paths_agree_with_the_general_evaluation() {
    // `expect_float` reads numbers, float variables, `rand(R)` and binary operations on them without
    // building values; it must give what `eval_expr` + `to_float` give: the same bits, the same
    // errors at the same spans, the same warnings and the same random stream afterwards.
    let exprs = [
        "-0.0 * A",
        "A - 49.5",
        "rand(R) * 2",
        "2 * rand(R)",
        "rand(R) - rand(R)",
        "A / Z",
        "rand(R) / Z",
        "A * V",
        "rand(R) + V.x",
        "V.y - A",
        "(A < 4)",
        "(rand(R) >= 0.5)",
        "(A & Z)",
        "A - <1, 1, 1>",
        "rand(R) * <1, 2>",
        "rand(Q)",
        "rand(R, 2)",
        "rand(R) * rand(Q)",
        "S - 1",
        "Z * -1",
        "(A - 1) * rand(R)",
        "rand(R) + rand(R) * 3",
    ];
    let decls = "#declare R = seed(7); #declare A = 3; #declare Z = 0; #declare V = <1, 2, 3>; \
                 #declare Q = 5; #declare S = \"s\";\n";
    let mut src = String::from(decls);
    for e in &exprs {
        src.push_str(e);
        src.push('\n');
    }
    src.push_str("rand(R)\n");
    let outcome = |fast: bool| {
        let mut sources = SourceMap::new();
        let id = sources.add("fast.pov", src.as_str());
        let (file, diags) = crate::syntax::parse(&sources, id);
        assert!(diags.is_empty(), "{diags:?}");
        let arena = Arena::new();
        let file = arena.alloc(file);
        let options = EvalOptions {
            debug_to_stderr: false,
            ..EvalOptions::default()
        };
        let mut interp = Interp::new(&mut sources, &arena, &options, id);
        let (decl_items, expr_items) = file.items.split_at(6);
        interp.run_top_level(decl_items).expect("declarations");
        let mut results = Vec::new();
        for item in expr_items {
            let crate::syntax::ast::ItemKind::Expr(e) = &item.kind else {
                panic!("not an expression: {item:?}");
            };
            let r = if fast {
                interp.expect_float(e)
            } else {
                interp
                    .eval_expr(e)
                    .and_then(|v| Interp::to_float(&v, e.span))
            };
            results.push(match r {
                Ok(f) => format!("{:#x}", f.to_bits()),
                Err(d) => format!("{:?}", d.diagnostic()),
            });
        }
        (results, format!("{:?}", interp.diagnostics))
    };
    let (fast, fast_diags) = outcome(true);
    let (general, general_diags) = outcome(false);
    assert_eq!(fast.len(), exprs.len() + 1);
    for ((e, a), b) in exprs
        .iter()
        .chain(["rand(R) after"].iter())
        .zip(&fast)
        .zip(&general)
    {
        assert_eq!(a, b, "{e}");
    }
    assert_eq!(fast_diags, general_diags);
    assert!(fast_diags.contains("divide by zero"), "{fast_diags}");
    assert!(
        fast.iter().any(|r| r.contains("float expected")),
        "{fast:?}"
    );
}
