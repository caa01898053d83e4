//! From the settings to the renderer's sampling mode (POV-Ray's, or whitted's Sobol mode).

use super::settings::Settings;
use crate::render::sobol::SobolOptions;

/// Samples per pixel when only a target error is given.
const DEFAULT_MAX_SAMPLES: u32 = 1024;

/// The Sobol mode when `--samples` or `--target-error` (or their INI keys) ask for it.
pub fn sobol_options(s: &Settings) -> Option<SobolOptions> {
    if s.sobol_samples.is_none() && s.target_error.is_none() {
        return None;
    }
    Some(SobolOptions {
        samples: s.sobol_samples.unwrap_or(DEFAULT_MAX_SAMPLES),
        target_error: s.target_error,
        seed: s.sobol_seed,
    })
}
