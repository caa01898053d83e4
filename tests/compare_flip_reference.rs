//! whitted's FLIP agrees with NVIDIA's Python reference (`flip-evaluator`) on generated image pairs.
//!
//! The pairs and the reference values in tests/data/flip_reference/ are produced by
//! tools/flip_reference/make.py.

use std::path::Path;

use whitted::compare::{flip, image};

const TOLERANCE: f64 = 0.001;

#[test]
fn flip_matches_nvidia_reference_values() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/flip_reference");
    let values = std::fs::read_to_string(dir.join("values.txt")).expect("values.txt");
    let mut checked = 0;
    let mut failures = Vec::new();
    for line in values
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let mut fields = line.split_whitespace();
        let name = fields.next().unwrap();
        let reference = image::load(&dir.join(format!("{name}-reference.png"))).unwrap();
        let test = image::load(&dir.join(format!("{name}-test.png"))).unwrap();
        let stats = flip::flip(&reference, &test).expect("same size").stats();
        for field in fields {
            let (key, value) = field.split_once('=').unwrap();
            let expected: f64 = value.parse().unwrap();
            let ours = match key {
                "mean" => stats.mean,
                "median" => stats.median,
                "p95" => stats.p95,
                "p99" => stats.p99,
                "max" => stats.max,
                other => panic!("unknown figure {other}"),
            };
            println!("{name} {key}: ours {ours:.6}, reference {expected:.6}");
            if (ours - expected).abs() > TOLERANCE {
                failures.push(format!(
                    "{name} {key}: ours {ours:.6}, reference {expected:.6}"
                ));
            }
            checked += 1;
        }
    }
    assert!(checked >= 25, "only {checked} figures checked");
    assert!(
        failures.is_empty(),
        "FLIP differs from the reference:\n{}",
        failures.join("\n")
    );
}
