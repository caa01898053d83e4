//! Render-time pattern values against POV-Ray 3.7's renders.
//!
//! Ripples and waves take their wave sources from `global_settings { number_of_waves }`, which
//! POV-Ray applies only at render time (parse-time pattern functions always see 10 waves), so these
//! cases are checked on renders: `tests/pattern_data/pigment_<case>.png` are linear 16-bit images of
//! `pigments.pov` (made by `tools/pattern_reference.sh`), a plane seen by an orthographic camera
//! (6×6 window, 24×24 pixels, no anti-aliasing) whose pigment maps the pattern value from black to
//! white, so every channel of a pixel is the value at the pixel centre.

use glam::DVec3;
use whitted::desc::{self, PatternKind as K};
use whitted::pattern;

const SIZE: u32 = 24;
const WINDOW: f64 = 6.0;

/// Half a 16-bit step plus POV-Ray's single-precision colour interpolation.
const TOLERANCE: f64 = 1e-5;

#[test]
fn render_time_wave_sources_match_povray() {
    let mut waves = desc::Pattern::new(K::Waves);
    waves.frequency = 2.0;
    let cases = [
        (
            0,
            "ripples, number_of_waves 5",
            desc::Pattern::new(K::Ripples),
            5,
        ),
        (1, "waves frequency 2, number_of_waves 3", waves, 3),
    ];
    let mut failures = Vec::new();
    for (case, name, d, number_of_waves) in cases {
        let path = format!(
            "{}/tests/pattern_data/pigment_{case}.png",
            env!("CARGO_MANIFEST_DIR")
        );
        let img = image::open(&path)
            .unwrap_or_else(|e| panic!("{path}: {e}"))
            .to_rgb16();
        assert_eq!(img.dimensions(), (SIZE, SIZE));
        let lowered = pattern::lower(&d, 2, number_of_waves).expect("lowering");
        let map = pattern::default_color_map(&d.kind);
        let mut max_err: f64 = 0.0;
        for j in 0..SIZE {
            for i in 0..SIZE {
                let pov = img.get_pixel(i, j).0[0] as f64 / 65535.0;
                let x = ((i as f64 + 0.5) / SIZE as f64 - 0.5) * WINDOW;
                let y = (0.5 - (j as f64 + 0.5) / SIZE as f64) * WINDOW;
                let ours = pattern::color_map_lookup(&map, lowered.value(DVec3::new(x, y, 0.0))).r;
                let err = (ours - pov).abs();
                if err.is_nan() || err > max_err {
                    max_err = err;
                }
            }
        }
        println!(
            "pigment {case} {name:40} max error {max_err:.2e} over {} pixels",
            SIZE * SIZE
        );
        if max_err.is_nan() || max_err > TOLERANCE {
            failures.push(format!(
                "pigment case {case} ({name}): max error {max_err:.2e}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
