//! Timing of a huge mesh2 (run with `cargo test --release --test syntax_mesh_timing -- --ignored --nocapture`).

use std::fmt::Write as _;
use std::time::Instant;

use whitted::diagnostics::SourceMap;
use whitted::syntax::{self, ast::*, numbers};

/// Peak resident set size of this process, from /proc (0 where unavailable).
fn peak_rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|kb| kb.parse::<f64>().ok())
        .map(|kb| kb / 1024.0)
        .unwrap_or(0.0)
}

#[test]
#[ignore = "generates and parses a 60 MB scene; run explicitly for timings"]
fn million_triangle_mesh2() {
    const N: usize = 1_000_000;
    let mut text = String::with_capacity(64 << 20);
    text.push_str("mesh2 {\n  vertex_vectors {\n    ");
    let _ = writeln!(text, "{N},");
    for i in 0..N {
        let f = i as f64;
        let _ = writeln!(
            text,
            "    <{:.6}, {:.6}, {:.6}>,",
            (f * 0.37).sin(),
            (f * 0.11).cos(),
            f * 1e-6
        );
    }
    text.push_str("  }\n  face_indices {\n");
    let _ = writeln!(text, "    {N},");
    for i in 0..N {
        let _ = writeln!(text, "    <{}, {}, {}>,", i, (i + 1) % N, (i + 2) % N);
    }
    text.push_str("  }\n  pigment { rgb 1 }\n}\n");
    let mib = text.len() as f64 / (1 << 20) as f64;

    let mut sources = SourceMap::new();
    let id = sources.add("mesh.pov", text);
    let t = Instant::now();
    let (file, diags) = syntax::parse(&sources, id);
    let parse_time = t.elapsed();
    assert!(
        diags.is_empty(),
        "{:?}",
        diags.first().map(|d| d.short(&sources))
    );

    let ItemKind::Block(mesh) = &file.items[0].kind else {
        panic!("not a block")
    };
    let Some(Body::Items(lists)) = &mesh.body else {
        panic!("no body")
    };
    let t = Instant::now();
    let mut entries = 0;
    for list in lists {
        if let ItemKind::Block(Block {
            body: Some(Body::Numbers(span)),
            ..
        }) = &list.kind
        {
            entries += numbers::scan_number_list(sources.snippet(*span))
                .expect("scan")
                .len();
        }
    }
    let scan_time = t.elapsed();
    assert_eq!(entries, 2 * N + 2);
    println!(
        "mesh2 with {N} triangles ({mib:.1} MiB): parse {parse_time:.2?}, number scan {scan_time:.2?}, \
         peak RSS {:.0} MiB",
        peak_rss_mib()
    );
}
