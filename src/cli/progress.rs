//! Rendering with a progress bar (indicatif) on a terminal.
//!
//! The renderer has no callback; instead the frame is rendered as horizontal bands through the
//! region option. Pixels are independent, so the image is bit-identical to a single render call.

use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use crate::render::{Image, RenderOptions, Scene, render_with_stats};
use crate::stats::Counts;

/// Rows per band: enough tiles per band to keep every core busy.
const BAND: u32 = 64;

/// Renders `options`' region (or the whole frame), showing a bar with ETA and pixels per second
/// (and rays per second when counting is on, see [`crate::stats::enabled`]) if `show`; returns the
/// image and the render's ray and intersection counts.
pub fn render_with_progress(scene: &Scene, options: &RenderOptions, show: bool) -> (Image, Counts) {
    if !show {
        return render_with_stats(scene, options);
    }
    let (x0, y0, x1, y1) = options
        .region
        .unwrap_or((0, 0, options.width, options.height));
    let (x1, y1) = (x1.min(options.width), y1.min(options.height));
    let rows = y1.saturating_sub(y0);
    let bar = ProgressBar::new(u64::from(rows) * u64::from(x1.saturating_sub(x0)));
    bar.set_style(
        ProgressStyle::with_template("{bar:40.cyan/blue} {percent:>3}% {msg} ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let start = Instant::now();
    let mut full: Option<Image> = None;
    let mut counts = Counts::default();
    let mut y = y0;
    while y < y1 {
        let band_end = (y + BAND).min(y1);
        let (band, band_counts) = render_with_stats(
            scene,
            &RenderOptions {
                region: Some((x0, y, x1, band_end)),
                ..options.clone()
            },
        );
        let img = full.get_or_insert_with(|| {
            let mut i = Image::new(x1 - x0, rows, band.gamma);
            i.offset = (x0, y0);
            i
        });
        let w = (x1 - x0) as usize;
        let at = (y - y0) as usize * w;
        img.pixels[at..at + band.pixels.len()].copy_from_slice(&band.pixels);
        counts.merge(&band_counts);
        bar.inc(band.pixels.len() as u64);
        let secs = start.elapsed().as_secs_f64().max(1e-6);
        let mpx = bar.position() as f64 / secs / 1e6;
        bar.set_message(if crate::stats::enabled() {
            format!(
                "{:.2} Mrays/s, {mpx:.2} Mpx/s",
                counts.total_rays() as f64 / secs / 1e6
            )
        } else {
            format!("{mpx:.2} Mpx/s")
        });
        y = band_end;
    }
    bar.finish_and_clear();
    match full {
        Some(img) => (img, counts),
        None => render_with_stats(scene, options),
    }
}
