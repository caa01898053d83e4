//! Fuzz target: any bytes as a scene file, through parser, interpreter, lowering and a tiny render.
//! Every input must end in an image or a diagnostic; a panic (even one a stage catches and reports
//! as an internal error) or an abort is a finding.
#![no_main]

use libfuzzer_sys::fuzz_target;
use whitted::stress::bad_input::{Outcome, RunOptions, run_source};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let options = RunOptions {
        width: 4,
        height: 3,
        ..RunOptions::default()
    };
    let (outcome, _) = run_source(text, &options);
    match outcome {
        Outcome::InternalError(m) => panic!("internal error: {m}"),
        Outcome::Image { nan_pixels } => assert_eq!(nan_pixels, 0, "NaN pixels"),
        Outcome::Diagnostic(_) => {}
    }
});
