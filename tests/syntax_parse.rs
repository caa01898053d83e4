//! Parser behaviour: precedence, lexical rules, items, directives, idioms and error messages.

use whitted::diagnostics::{Diagnostics, SourceMap, has_errors};
use whitted::syntax::ast::*;
use whitted::syntax::{self, numbers};

fn parse(text: &str) -> (File, Diagnostics, SourceMap) {
    let mut sources = SourceMap::new();
    let id = sources.add("test.pov", text.to_string());
    let (file, diags) = syntax::parse(&sources, id);
    (file, diags, sources)
}

fn parse_ok(text: &str) -> Vec<Item> {
    let (file, diags, sources) = parse(text);
    let msgs: Vec<String> = diags.iter().map(|d| d.short(&sources)).collect();
    assert!(
        !has_errors(&diags),
        "unexpected errors for {text:?}: {msgs:?}"
    );
    file.items
}

/// The first error, as `line:col: message`.
fn parse_err(text: &str) -> (String, whitted::diagnostics::Diagnostic) {
    let (_, diags, sources) = parse(text);
    let d = diags
        .into_iter()
        .find(|d| d.is_error())
        .unwrap_or_else(|| panic!("no error for {text:?}"));
    let loc = sources.location(d.span);
    (
        loc.trim_start_matches("test.pov:").to_string() + ": " + &d.message,
        d,
    )
}

/// A compact prefix form of an expression.
fn sx(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Number(v) => format!("{v}"),
        ExprKind::String(s) => format!("{s:?}"),
        ExprKind::Ident(n) => n.to_string(),
        ExprKind::Vector(cs) => format!("<{}>", cs.iter().map(sx).collect::<Vec<_>>().join(" ")),
        ExprKind::Unary(op, a) => {
            let o = match op {
                UnOp::Neg => "-",
                UnOp::Plus => "+",
                UnOp::Not => "!",
            };
            format!("({o} {})", sx(a))
        }
        ExprKind::Binary(op, a, b) => {
            let o = match op {
                BinOp::And => "&",
                BinOp::Or => "|",
                BinOp::Lt => "<",
                BinOp::Le => "<=",
                BinOp::Eq => "=",
                BinOp::Ne => "!=",
                BinOp::Ge => ">=",
                BinOp::Gt => ">",
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                BinOp::Div => "/",
            };
            format!("({o} {} {})", sx(a), sx(b))
        }
        ExprKind::Ternary(c, a, b) => format!("(? {} {} {})", sx(c), sx(a), sx(b)),
        ExprKind::Color(k, a) => format!("({} {})", format!("{k:?}").to_lowercase(), sx(a)),
        ExprKind::Call { callee, args, .. } => {
            let args: Vec<String> = args
                .iter()
                .map(|a| a.items.iter().map(sitem).collect::<Vec<_>>().join(" "))
                .collect();
            format!("{callee}({})", args.join(", "))
        }
        ExprKind::Index(a, i) => format!("{}[{}]", sx(a), sx(i)),
        ExprKind::Member(a, m) => format!("{}.{m}", sx(a)),
        ExprKind::Block(b) => format!("{}{{}}", b.keyword),
        ExprKind::Directive(item) => format!("(directive {})", sitem(item)),
    }
}

/// A compact form of an item.
fn sitem(i: &Item) -> String {
    match &i.kind {
        ItemKind::Expr(e) => sx(e),
        ItemKind::Keyword(k) => k.to_string(),
        ItemKind::Block(b) => sblock(b),
        ItemKind::CondBlock {
            cond,
            then_keyword,
            else_keyword,
            block,
        } => {
            format!(
                "cond({} {then_keyword}|{else_keyword} {})",
                sx(cond),
                sbody(&block.body)
            )
        }
        ItemKind::Entry(items) => format!("[{}]", sitems(items)),
        ItemKind::Directive(d) => format!("#{d:?}").chars().take(12).collect(),
    }
}

fn sitems(items: &[Item]) -> String {
    items.iter().map(sitem).collect::<Vec<_>>().join(" ")
}

fn sbody(b: &Option<Body>) -> String {
    match b {
        None => String::new(),
        Some(Body::Items(items)) => format!("{{{}}}", sitems(items)),
        Some(Body::Numbers(s)) => format!("{{numbers {}..{}}}", s.start, s.end),
    }
}

fn sblock(b: &Block) -> String {
    let dims: String = b.dims.iter().map(|d| format!("[{}]", sx(d))).collect();
    let params = if b.params.is_empty() {
        String::new()
    } else {
        format!(
            "({})",
            b.params
                .iter()
                .map(|p| p.0.to_string())
                .collect::<Vec<_>>()
                .join(",")
        )
    };
    format!("{}{dims}{params}{}", b.keyword, sbody(&b.body))
}

/// The single expression of `#declare X = <text>;`.
fn decl(text: &str) -> String {
    let items = parse_ok(&format!("#declare X = {text};"));
    match &items[..] {
        [
            Item {
                kind: ItemKind::Directive(Directive::Declare { value, .. }),
                ..
            },
        ] => sitems(value),
        other => panic!("not a declaration: {other:?}"),
    }
}

fn expr(text: &str) -> String {
    match syntax::parse_expr(text, whitted::diagnostics::FileId(0)) {
        Ok(e) => sx(&e),
        Err(d) => panic!("{text:?}: {}", d.message),
    }
}

#[test]
fn arithmetic_precedence() {
    assert_eq!(decl("1 + 2 * 3"), "(+ 1 (* 2 3))");
    assert_eq!(decl("1 - 2 - 3"), "(- (- 1 2) 3)");
    assert_eq!(decl("8 / 4 / 2"), "(/ (/ 8 4) 2)");
    assert_eq!(decl("-a.x * 2"), "(* (- a.x) 2)");
    assert_eq!(decl("- - 1"), "(- (- 1))");
    assert_eq!(decl("A[1][2].y"), "A[1][2].y");
    assert_eq!(decl("<1, 2, 3> * 2 + x"), "(+ (* <1 2 3> 2) x)");
    assert_eq!(decl("(1 + 2) * 3"), "(* (+ 1 2) 3)");
}

#[test]
fn colour_prefixes_take_the_whole_arithmetic_expression() {
    // POV-Ray's Parse_Colour reads a full expression after `rgb`: `rgb 1 + 0.5` is `rgb 1.5`.
    assert_eq!(decl("rgb 1 + 0.5"), "(rgb (+ 1 0.5))");
    assert_eq!(
        decl("rgb <1, 0, 0> * 0.5 + x"),
        "(rgb (+ (* <1 0 0> 0.5) x))"
    );
    assert_eq!(decl("srgbft <1, 1, 1, 0, 0>"), "(srgbft <1 1 1 0 0>)");
    assert_eq!(decl("rgbt -x"), "(rgbt (- x))");
    assert_eq!(decl("rgb <1, 0, 0> filter 0.5"), "(rgb <1 0 0>) filter 0.5");
    assert_eq!(expr("rgb 1 + 1 = 2"), "(= (rgb (+ 1 1)) 2)");
}

#[test]
fn full_operators_inside_parentheses() {
    assert_eq!(expr("1 | 0 & 0"), "(& (| 1 0) 0)");
    assert_eq!(expr("3 < 2 < 1"), "(< (< 3 2) 1)");
    assert_eq!(expr("a < b + 1"), "(< a (+ b 1))");
    assert_eq!(expr("a ? b : c ? d : e"), "(? a b (? c d e))");
    assert_eq!(expr("a | b ? 1 : 2"), "(? (| a b) 1 2)");
    assert_eq!(expr("a >= b & c != d"), "(& (>= a b) (!= c d))");
    assert_eq!(expr("!a = 0"), "(= (! a) 0)");
    assert_eq!(expr("<1,2,3> = <1,0,3>"), "(= <1 2 3> <1 0 3>)");
    assert_eq!(decl("(1 < 2)"), "(< 1 2)");
    assert_eq!(decl("str((1 < 2), 0, 3)"), "str((< 1 2), 0, 3)");
}

#[test]
fn comparisons_outside_parentheses_are_errors() {
    // As in POV-Ray: `#declare A = 1 < 2;` does not parse.
    assert!(has_errors(&parse("#declare A = 1 < 2;").1));
    // The tokenizer is greedy: `>=` is one token, so this vector is not closed.
    assert!(has_errors(&parse("#declare A = (<1,2,3>=<1,0,3>);").1));
}

#[test]
fn commas_end_expressions() {
    let items = parse_ok("sphere { C, -1 } sphere { C -1 }");
    assert_eq!(sitems(&items), "sphere{C (- 1)} sphere{(- C 1)}");
    let items = parse_ok("sphere { <0,1,0>, 1 translate -x*2 pigment { rgb <1,0,0> } no_shadow }");
    assert_eq!(
        sitems(&items),
        "sphere{<0 1 0> 1 translate (* (- x) 2) pigment{(rgb <1 0 0>)} no_shadow}"
    );
}

#[test]
fn vectors_accept_blank_separated_components() {
    assert_eq!(decl("< -1 0 0 >"), "<(- 1) 0 0>");
    assert_eq!(decl("<1, 2, 3,>"), "<1 2 3>");
}

#[test]
fn keywords_respect_word_boundaries() {
    assert_eq!(decl("translate_x + boxed_in"), "(+ translate_x boxed_in)");
    assert_eq!(sitems(&parse_ok("box { 0, 1 } boxed")), "box{0 1} boxed");
    assert_eq!(
        decl("sin(pi/2) + vrotate(x, y)"),
        "(+ sin((/ pi 2)) vrotate(x, y))"
    );
}

#[test]
fn comments_and_whitespace() {
    let items = parse_ok("/* a /* nested */ comment */ sphere // line\n { 0, /**/1 }\r\n// end");
    assert_eq!(sitems(&items), "sphere{0 1}");
    assert!(has_errors(
        &parse("/* /* only one closed */ sphere {0,1}").1
    ));
}

#[test]
fn strings_resolve_escapes() {
    assert_eq!(decl(r#""a\n\t\\\"b""#), r#""a\n\t\\\"b""#);
    assert_eq!(decl(r#""C:\dir""#), r#""C:\\dir""#);
    assert_eq!(decl(r#""\u00e9""#), "\"é\"");
    assert_eq!(decl(r#"concat("a", "b")"#), r#"concat("a", "b")"#);
}

#[test]
fn number_forms() {
    assert_eq!(decl("<1, 1.5, .5, 1e3, 1.e-3>"), "<1 1.5 0.5 1000 0.001>");
    assert_eq!(decl("2E+2"), "200");
}

#[test]
fn calls_take_items_as_arguments() {
    assert_eq!(decl("M(texture { T }, 2)"), "M(texture{T}, 2)");
    assert_eq!(decl("M()"), "M()");
    assert_eq!(decl("M(1 translate x, <1,2>)"), "M(1 translate x, <1 2>)");
}

#[test]
fn blocks_arrays_functions_and_entries() {
    assert_eq!(decl("array[2][3]"), "array[2][3]");
    assert_eq!(
        decl("array[2][2] { {1, 2}, {3, 4} }"),
        "array[2][2]{array{1 2} array{3 4}}"
    );
    assert_eq!(
        decl("function(x, y) { select(x < 0, 1, y) }"),
        "function(x,y){select((< x 0), 1, y)}"
    );
    assert_eq!(
        decl("function { x*x + (y > 0) }"),
        "function{(+ (* x x) (> y 0))}"
    );
    assert_eq!(
        decl("function { pigment { checker } }"),
        "function{pigment{checker}}"
    );
    assert_eq!(
        sitems(&parse_ok("pigment { image_map { function 10, 20 { x } } }")),
        "pigment{image_map{function[10][20]{x}}}"
    );
    assert_eq!(
        sitems(&parse_ok(
            "pigment { gradient y color_map { [0 rgb 0] [0.5, 1 color Red] } }"
        )),
        "pigment{gradient y color_map{[0 (rgb 0)] [0.5 1 color Red]}}"
    );
}

#[test]
fn colour_keyword_sequences_in_declarations() {
    assert_eq!(decl("color red 1 green 0.5"), "color red 1 green 0.5");
    assert_eq!(decl("colour Red filter 0.3"), "colour Red filter 0.3");
    assert_eq!(decl("color rgb <1, 0, 0>"), "color (rgb <1 0 0>)");
    assert_eq!(decl("texture { A } texture { B }"), "texture{A} texture{B}");
}

fn directive(text: &str) -> Directive {
    match parse_ok(text).into_iter().next().map(|i| i.kind) {
        Some(ItemKind::Directive(d)) => d,
        other => panic!("not a directive: {other:?}"),
    }
}

#[test]
fn declarations() {
    match directive("#local A[1][J+1] = 2;") {
        Directive::Declare {
            local: true,
            target,
            value,
        } => {
            assert_eq!(&*target.name, "A");
            assert_eq!(target.indices.len(), 2);
            assert_eq!(sitems(&value), "2");
        }
        d => panic!("{d:?}"),
    }
    match directive("#  declare S = sphere { 0, 1 }") {
        Directive::Declare {
            local: false,
            value,
            ..
        } => assert_eq!(sitems(&value), "sphere{0 1}"),
        d => panic!("{d:?}"),
    }
    match directive("#declare deprecated once \"old\" T = 1;") {
        Directive::Declare { target, .. } => assert_eq!(&*target.name, "T"),
        d => panic!("{d:?}"),
    }
    assert!(matches!(directive("#undef A"), Directive::Undef(n, _) if &*n == "A"));
}

#[test]
fn conditionals_and_loops() {
    match directive("#if (A < 1) 1 #elseif (B) 2 #else 3 #end") {
        Directive::If {
            branches,
            otherwise,
        } => {
            assert_eq!(branches.len(), 2);
            assert_eq!(sx(&branches[0].0), "(< A 1)");
            assert_eq!(sitems(&branches[1].1), "2");
            assert_eq!(sitems(&otherwise.unwrap()), "3");
        }
        d => panic!("{d:?}"),
    }
    match directive("#ifndef (A[2]) 1 #else 2 #end") {
        Directive::IfDef {
            negate: true,
            target,
            otherwise: Some(_),
            ..
        } => assert_eq!(target.indices.len(), 1),
        d => panic!("{d:?}"),
    }
    assert!(matches!(
        directive("#ifdef(A) #end"),
        Directive::IfDef {
            negate: false,
            otherwise: None,
            ..
        }
    ));
    match directive("#while (I < 10) #declare I = I + 1; #end") {
        Directive::While { cond, body } => {
            assert_eq!(sx(&cond), "(< I 10)");
            assert_eq!(body.len(), 1);
        }
        d => panic!("{d:?}"),
    }
    match directive("#for (J, 0, 1, 0.25) sphere { J*x, 0.1 } #end") {
        Directive::For {
            var,
            start,
            end,
            step: Some(step),
            body,
            ..
        } => {
            assert_eq!(
                (&*var, sx(&start), sx(&end), sx(&step)),
                ("J", "0".into(), "1".into(), "0.25".into())
            );
            assert_eq!(body.len(), 1);
        }
        d => panic!("{d:?}"),
    }
    assert!(matches!(
        directive("#for (J, 1, 10) #end"),
        Directive::For { step: None, .. }
    ));
}

#[test]
fn ifdef_with_elseif() {
    match directive("#ifdef (A) 1 #elseif (B) 2 #else 3 #end") {
        Directive::IfDef {
            otherwise: Some(other),
            ..
        } => match &other[..] {
            [
                Item {
                    kind:
                        ItemKind::Directive(Directive::If {
                            branches,
                            otherwise: Some(o),
                        }),
                    ..
                },
            ] => {
                assert_eq!(
                    (sx(&branches[0].0), sitems(&branches[0].1), sitems(o)),
                    ("B".into(), "2".into(), "3".into())
                );
            }
            o => panic!("{o:?}"),
        },
        d => panic!("{d:?}"),
    }
}

#[test]
fn switch_clauses_and_break() {
    let text = "#switch (N) #case (1) A #case (2) B #break #range (3, 5) #if (X) #break #end C #else D #end";
    match directive(text) {
        Directive::Switch { value, clauses } => {
            assert_eq!(sx(&value), "N");
            assert_eq!(clauses.len(), 4);
            assert!(matches!(clauses[0].label, SwitchLabel::Case(_)));
            assert!(matches!(
                clauses[1].body[1].kind,
                ItemKind::Directive(Directive::Break)
            ));
            assert!(matches!(clauses[2].label, SwitchLabel::Range(_, _)));
            assert!(matches!(clauses[3].label, SwitchLabel::Else));
        }
        d => panic!("{d:?}"),
    }
}

#[test]
fn macros_and_other_directives() {
    match directive("#macro M(A, optional B, C) sphere { A, B } #end") {
        Directive::Macro(m) => {
            assert_eq!(&*m.name, "M");
            let opt: Vec<bool> = m.params.iter().map(|p| p.optional).collect();
            assert_eq!(opt, vec![false, true, false]);
            assert_eq!(sitems(&m.body), "sphere{A B}");
        }
        d => panic!("{d:?}"),
    }
    assert!(matches!(
        directive("#include \"colors.inc\""),
        Directive::Include(_)
    ));
    assert!(matches!(directive("#version 3.7;"), Directive::Version(_)));
    assert!(
        matches!(directive("#default { finish { ambient 0 } }"), Directive::Default(items) if items.len() == 1)
    );
    assert!(matches!(
        directive("#debug concat(\"a\", str(1, 0, 2))"),
        Directive::Message {
            kind: MessageKind::Debug,
            ..
        }
    ));
    assert!(matches!(
        directive("#warning \"w\""),
        Directive::Message {
            kind: MessageKind::Warning,
            ..
        }
    ));
    assert!(matches!(
        directive("#error \"e\""),
        Directive::Message {
            kind: MessageKind::Error,
            ..
        }
    ));
    assert!(
        matches!(directive("#fopen F \"a.txt\" write"), Directive::Other { name: "fopen", args } if args.len() == 3)
    );
    assert!(
        matches!(directive("#write (F, \"x\", A, \"\\n\")"), Directive::Other { name: "write", args } if args.len() == 4)
    );
    assert!(matches!(
        directive("#read (F, A, B)"),
        Directive::Other { name: "read", .. }
    ));
    assert!(matches!(
        directive("#fclose F"),
        Directive::Other { name: "fclose", .. }
    ));
    assert!(matches!(
        directive("#render \"r\""),
        Directive::Other { name: "render", .. }
    ));
}

#[test]
fn directives_inside_bodies() {
    let items = parse_ok(
        "union { #if (A) sphere { 0, 1 } #end box { 0, 1 #if (B) translate x #else texture { #declare T = 1; pigment { P } } #end } }",
    );
    assert_eq!(items.len(), 1);
    let text = "mesh2 { vertex_vectors { 2, #for (I, 0, 1) <I, 0, 0>, #end } face_indices { 1, <0, 1, 1> } }";
    let items = parse_ok(text);
    match &items[0].kind {
        ItemKind::Block(Block {
            body: Some(Body::Items(inner)),
            ..
        }) => {
            // The list with a directive falls back to items; the plain one is raw numbers.
            assert!(matches!(
                &inner[0].kind,
                ItemKind::Block(Block {
                    body: Some(Body::Items(_)),
                    ..
                })
            ));
            assert!(matches!(
                &inner[1].kind,
                ItemKind::Block(Block {
                    body: Some(Body::Numbers(_)),
                    ..
                })
            ));
        }
        k => panic!("{k:?}"),
    }
    let items = parse_ok("color_map { #for (I, 0, 1) [I rgb I] #end }");
    assert_eq!(items.len(), 1);
}

#[test]
fn number_lists_are_kept_as_text() {
    let text = "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0> /* c */ <0,1,0> } face_indices { 1 <0,1,2>, 0 } }";
    let (file, diags, sources) = parse(text);
    assert!(diags.is_empty());
    let ItemKind::Block(mesh) = &file.items[0].kind else {
        panic!()
    };
    let Some(Body::Items(lists)) = &mesh.body else {
        panic!()
    };
    let ItemKind::Block(vv) = &lists[0].kind else {
        panic!()
    };
    let Some(Body::Numbers(span)) = vv.body else {
        panic!("{:?}", vv.body)
    };
    let entries = numbers::scan_number_list(sources.snippet(span)).unwrap();
    assert_eq!(entries.len(), 4);
    assert_eq!(entries[3].0.components(), &[0.0, 1.0, 0.0]);
    // A list that uses an identifier is parsed as items.
    let items = parse_ok("mesh2 { vertex_vectors { 1, P } }");
    assert_eq!(sitems(&items), "mesh2{vertex_vectors{1 P}}");
}

#[test]
fn conditional_block_opener() {
    let items =
        parse_ok("#if (UseMerge) merge { #else union { #end sphere { 0, 1 } box { 0, 1 } }");
    assert_eq!(
        sitems(&items),
        "cond(UseMerge merge|union {sphere{0 1} box{0 1}})"
    );
    // Inside a macro, as in shapes.inc.
    let items = parse_ok("#macro R(M) #if(M) merge{ #else union{ #end sphere{0,1} } #end");
    match &items[0].kind {
        ItemKind::Directive(Directive::Macro(m)) => {
            assert!(matches!(m.body[0].kind, ItemKind::CondBlock { .. }))
        }
        k => panic!("{k:?}"),
    }
}

#[test]
fn optional_wrapper_block() {
    let text = "intersection { A #if (abs(S) >= 180) merge { #end box { 0, 1 } B #if (abs(S)>=180) } #end }";
    let items = parse_ok(text);
    let ItemKind::Block(b) = &items[0].kind else {
        panic!()
    };
    let Some(Body::Items(inner)) = &b.body else {
        panic!()
    };
    match &inner[1].kind {
        ItemKind::Directive(Directive::If {
            branches,
            otherwise: Some(other),
        }) => {
            assert_eq!(sx(&branches[0].0), "(>= abs(S) 180)");
            assert_eq!(sitems(&branches[0].1), "merge{box{0 1} B}");
            assert_eq!(sitems(other), "box{0 1} B");
        }
        k => panic!("{k:?}"),
    }
    let items = parse_ok("#if (F = 0) difference { #end A #if (F = 0) cylinder { 0, x, 1 } } #end");
    match &items[0].kind {
        ItemKind::Directive(Directive::If {
            branches,
            otherwise: Some(other),
        }) => {
            assert_eq!(sitems(&branches[0].1), "difference{A cylinder{0 x 1}}");
            assert_eq!(sitems(other), "A");
        }
        k => panic!("{k:?}"),
    }
    let (msg, _) = parse_err("#if (A) merge { #end B #if (C) } #end");
    assert!(
        msg.contains("closes a block that another condition opened"),
        "{msg}"
    );
}

#[test]
fn macro_closing_its_callers_braces_is_a_clean_error() {
    // The macro body cannot stand alone: it becomes an error raised when it is called.
    let items = parse_ok("#macro Close() } } #end mesh2 { vertex_vectors { 1, <0,0,0> } }");
    match &items[0].kind {
        ItemKind::Directive(Directive::Macro(m)) => match &m.body[..] {
            [
                Item {
                    kind:
                        ItemKind::Directive(Directive::Message {
                            kind: MessageKind::Error,
                            text,
                        }),
                    ..
                },
            ] => {
                let ExprKind::String(s) = &text.kind else {
                    panic!()
                };
                assert!(s.contains("macro `Close` cannot be run"), "{s}");
            }
            b => panic!("{b:?}"),
        },
        k => panic!("{k:?}"),
    }
    // The caller that relies on it is missing its braces: a plain syntax error.
    let (msg, _) =
        parse_err("#macro Close() } #end\nmesh2 { vertex_vectors { 1, <0,0,0> } Close()\n");
    assert_eq!(
        msg,
        "2:45: unexpected end of file, expected `}`, `[`, a directive, a keyword, an expression or an operator"
    );
}

#[test]
fn error_positions_and_messages() {
    let (msg, d) = parse_err("union {\n sphere {\n  <0, 0, 0>, 1\n }\n");
    assert!(
        msg.starts_with("4:2: unexpected end of file, expected `}`"),
        "{msg}"
    );
    assert!(!d.label.is_empty());
    // The note points at the brace that is still open.
    assert_eq!(
        (d.notes[0].span.start, d.notes[0].message.as_str()),
        (6, "this `{` is not closed")
    );
    let (_, d) = parse_err("#while (1)\n #if (2)\n #end\n");
    assert_eq!(
        (d.notes[0].span.start, d.notes[0].message.as_str()),
        (0, "this `#while` has no `#end`")
    );
    let (msg, _) = parse_err("#declare A = <1, 2;\n");
    assert_eq!(
        msg,
        "1:19: unexpected `;`, expected `>` or `,`, an expression or an operator"
    );
    let (msg, _) = parse_err("#if (1)\nsphere { 0, 1 }\n");
    assert!(
        msg.starts_with("2:15: unexpected end of file, expected `#else`, `#elseif`, `#end`"),
        "{msg}"
    );
    let (msg, _) = parse_err("sphere { 0, 1 }\n#end\n");
    assert_eq!(
        msg,
        "2:1: unexpected `#end`: there is no open directive it could belong to"
    );
    let (msg, _) = parse_err("#declare A = ;");
    assert!(msg == "1:14: unexpected `;`, expected a value", "{msg}");
    for (text, _) in [("sphere { 0, 1 ) }", ")"), ("box { 0 1 ] ", "]")] {
        let (msg, d) = parse_err(text);
        assert!(!msg.contains("rule") && !msg.contains("_"), "{msg}");
        assert!(!d.span.is_empty());
    }
}

#[test]
fn did_you_mean_for_unknown_words() {
    let (msg, d) = parse_err("spher { 0, 1 }");
    assert_eq!(
        msg,
        "1:1: `spher` is not a keyword that takes a `{ }` block"
    );
    assert_eq!(d.help.as_deref(), Some("did you mean `sphere`?"));
    let (msg, d) = parse_err("#declar A = 1;");
    assert_eq!(msg, "1:1: unknown directive `#declar`");
    assert_eq!(d.help.as_deref(), Some("did you mean `#declare`?"));
    // Several unknown blocks are all reported.
    let (_, diags, _) = parse("spher { 0, 1 } bx { 0, 1 }");
    assert_eq!(diags.len(), 2);
}

#[test]
fn deep_nesting_is_refused_not_crashing() {
    for text in [
        "(".repeat(100_000),
        "-".repeat(100_000),
        "<".repeat(100_000),
        "#if (1) ".repeat(5000),
        "{".repeat(100_000),
    ] {
        let (_, diags, _) = parse(&text);
        assert!(has_errors(&diags));
    }
    // 200 levels are fine.
    let text = format!("#declare A = {}1{};", "(".repeat(200), ")".repeat(200));
    parse_ok(&text);
}

#[test]
fn stray_hash_and_semicolons_are_tolerated() {
    let (file, diags, _) = parse("camera { look_at <0,2,0># }");
    assert_eq!(file.items.len(), 1);
    assert!(!has_errors(&diags) && diags.len() == 1);
    parse_ok("#declare P = 1; sphere { 0, P; }");
}

#[test]
fn spans_point_into_the_source() {
    let text = "sphere { <1, 2, 3>, 4 }";
    let (file, _, sources) = parse(text);
    let ItemKind::Block(b) = &file.items[0].kind else {
        panic!()
    };
    assert_eq!(sources.snippet(b.keyword_span), "sphere");
    let Some(Body::Items(items)) = &b.body else {
        panic!()
    };
    assert_eq!(sources.snippet(items[0].span), "<1, 2, 3>");
    assert_eq!(sources.snippet(items[1].span), "4");
    assert_eq!(sources.snippet(file.items[0].span), text);
}

mod no_panics {
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]
        #[test]
        fn arbitrary_text_never_panics(s in "[ -~\\n]{0,80}") {
            let _ = super::parse(&s);
        }

        #[test]
        fn token_soup_never_panics(toks in proptest::collection::vec(
            prop_oneof![
                Just("sphere"), Just("{"), Just("}"), Just("<"), Just(">"), Just("("), Just(")"),
                Just("["), Just("]"), Just(","), Just("#if"), Just("#else"), Just("#end"), Just("#macro"),
                Just("#declare"), Just("="), Just(";"), Just("1"), Just("x"), Just("-"), Just("?"),
                Just(":"), Just("\""), Just("/*"), Just("*/"), Just("rgb"), Just("vertex_vectors"),
            ], 0..40)) {
            let _ = super::parse(&toks.join(" "));
        }
    }
}
