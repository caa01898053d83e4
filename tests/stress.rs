//! The quick version of `whitted stress` (the same code as the command, small sizes): every target
//! of issue 7 must hold — no leak, no acne or wrongly lit pixel, FLIP at most 0.005 across scales,
//! no NaN, no grazing miss, every sphere error bound holds.

use whitted::stress::{Size, run_suite};

#[test]
fn quick_stress_targets_hold() {
    let out = std::env::temp_dir().join(format!("whitted-stress-test-{}", std::process::id()));
    // POV-Ray's half of the report is not asserted (it is the comparison, not a target), so the
    // test does not spend time on it.
    let report = run_suite(&Size::quick(), None, &out);
    let text = report.markdown();
    assert!(
        report.targets_hold(),
        "targets missed:\n{}\n\n{text}",
        report.failures().join("\n")
    );
    // The report carries every group, with real counts.
    for heading in ["## 1.", "## 2.", "## 3.", "## 4.", "## 5.", "SKIPPED"] {
        assert!(text.contains(heading), "{heading} missing:\n{text}");
    }
    assert_eq!(report.leaks.len(), 20);
    assert!(
        report
            .leaks
            .iter()
            .all(|r| r.edge_rays > r.vertex_rays && r.random_rays == 2000)
    );
    assert_eq!(report.whitted.scales.len(), 11);
    // Something is drawn: the scale scene at scale 1 is not black.
    let lit = report
        .whitted
        .scale_one
        .pixels
        .iter()
        .filter(|p| p[0] > 0.05)
        .count();
    assert!(lit > 500, "{lit} lit pixels");
    let _ = std::fs::remove_dir_all(&out);
}
