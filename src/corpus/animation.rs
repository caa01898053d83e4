//! The animation settings of a scene's INI file: POV-Ray's sample animations, and the portfolio
//! scenes that index arrays with `frame_number`, come with `scene.ini` beside them, and render as
//! intended only with its `Initial_Frame`/`Final_Frame`/clock settings (run alone, `frame_number` is
//! 0). The corpus and the sample-scene survey use the first frame those settings give, which is the
//! first image a POV-Ray user running the INI gets.

use std::path::{Path, PathBuf};

use crate::cli::settings::{Frame, Settings};
use crate::eval::EvalOptions;

/// The first frame of the animation that the INI file beside a scene describes.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstFrame {
    pub initial_frame: i64,
    pub final_frame: i64,
    pub initial_clock: f64,
    pub final_clock: f64,
    pub cyclic: bool,
    /// The frame rendered (its number, clock and clock step).
    pub frame: Frame,
}

/// The first frame of `scene`'s animation when `scene.ini` (same folder, same stem) describes one
/// (`Final_Frame` above `Initial_Frame`); `None` without such a file, when it does not animate, or
/// when it cannot be read (POV-Ray would stop on it too).
pub fn first_frame(scene: &Path) -> Option<FirstFrame> {
    let ini = scene.with_extension("ini");
    if !ini.is_file() {
        return None;
    }
    let mut s = Settings::default();
    s.apply_ini_file(&ini, None).ok()?;
    if !s.is_animation() {
        return None;
    }
    let frame = s.frames().into_iter().next()?;
    Some(FirstFrame {
        initial_frame: s.initial_frame,
        final_frame: s.final_frame,
        initial_clock: s.initial_clock,
        final_clock: s.final_clock,
        cyclic: s.cyclic,
        frame,
    })
}

impl FirstFrame {
    /// POV-Ray switches that render this frame alone.
    pub fn povray_args(&self) -> Vec<String> {
        let n = self.frame.number;
        let mut v = vec![
            format!("+KFI{}", self.initial_frame),
            format!("+KFF{}", self.final_frame),
            format!("+KI{}", self.initial_clock),
            format!("+KF{}", self.final_clock),
            format!("+SF{n}"),
            format!("+EF{n}"),
        ];
        if self.cyclic {
            v.push("+KC".into());
        }
        v
    }

    /// `whitted render` options that render this frame alone.
    pub fn whitted_args(&self) -> Vec<String> {
        let n = self.frame.number;
        let mut v = vec![
            format!("--initial-frame={}", self.initial_frame),
            format!("--final-frame={}", self.final_frame),
            format!("--initial-clock={}", self.initial_clock),
            format!("--final-clock={}", self.final_clock),
            format!("--frames={n}..{n}"),
        ];
        if self.cyclic {
            v.push("--cyclic".into());
        }
        v
    }

    /// `options` with this frame's number and clock, as the interpreter sees them.
    pub fn eval_options(&self, options: EvalOptions) -> EvalOptions {
        EvalOptions {
            clock: self.frame.clock,
            clock_delta: self.frame.clock_delta,
            clock_on: true,
            frame_number: self.frame.number,
            initial_frame: self.initial_frame,
            final_frame: self.final_frame,
            initial_clock: self.initial_clock,
            final_clock: self.final_clock,
            ..options
        }
    }

    /// Where both renderers write this frame when told to write `output` (`out01.png` for frame 1
    /// of 51, POV-Ray's naming).
    pub fn output_path(&self, output: &Path) -> PathBuf {
        crate::compare::protocol::frame_path(output, self.frame.number, self.final_frame)
    }

    /// Adds this frame's switches to both renderers' arguments of `request`.
    pub fn apply(&self, request: &mut crate::compare::protocol::RenderRequest) {
        request.povray_args.extend(self.povray_args());
        request.whitted_args.extend(self.whitted_args());
        request.frame = Some((self.frame.number, self.final_frame));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("whitted-corpus-anim-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn the_ini_beside_a_scene_gives_its_first_frame() {
        let dir = scratch("ini");
        let scene = dir.join("s.pov");
        std::fs::write(&scene, "sphere { 0, 1 }\n").unwrap();
        std::fs::write(
            dir.join("s.ini"),
            "; comment\n+w100\nInput_File_Name=s.pov\nInitial_Frame=1\nFinal_Frame=51\nInitial_Clock=0\nFinal_Clock=1\n",
        )
        .unwrap();
        let f = first_frame(&scene).expect("an animation");
        assert_eq!((f.initial_frame, f.final_frame), (1, 51));
        assert_eq!(f.frame.number, 1);
        assert_eq!(f.frame.clock, 0.0);
        assert!((f.frame.clock_delta - 0.02).abs() < 1e-12);
        assert_eq!(
            f.povray_args(),
            ["+KFI1", "+KFF51", "+KI0", "+KF1", "+SF1", "+EF1"]
        );
        assert_eq!(
            f.output_path(Path::new("/o/x-4x.png")),
            Path::new("/o/x-4x01.png")
        );
        let o = f.eval_options(EvalOptions::default());
        assert!(o.clock_on);
        assert_eq!((o.frame_number, o.final_frame), (1, 51));

        // No animation (one frame), or no INI: nothing.
        std::fs::write(dir.join("s.ini"), "Initial_Frame=1\nFinal_Frame=1\n").unwrap();
        assert!(first_frame(&scene).is_none());
        std::fs::remove_file(dir.join("s.ini")).unwrap();
        assert!(first_frame(&scene).is_none());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
