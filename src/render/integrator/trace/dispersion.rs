//! POV-Ray 3.7's dispersion: a refraction into or out of an interior with `dispersion` splits into
//! `dispersion_samples` spectral bands, each refracted with its own ior and tinted by its band's hue.
//!
//! What POV-Ray does (its `ComputeRefraction`, `SpectralBand`):
//! - The visible range 380-730 nm is cut into `N` equal bands; band `k`'s centre is
//!   `380 + 350·(k + ½)/N`. The refraction ratio `η` of the surface becomes
//!   `η · δ^((λ − 555)/350)` for the band at `λ`, where `δ` is the ratio of the two interiors'
//!   `dispersion`s taken the same way round as `η` (from over to): so inside the glass red (long
//!   waves) sees a lower ior and violet a higher one, spread by the factor `dispersion` over the range.
//! - Each band's ray is traced with the full ray weight; the colours are weighted by the bands' hues
//!   and averaged: the result is `Σ hue_k · c_k / N`, with no transmit left for the alpha channel.
//!   A band ray that is totally reflected brings its reflection instead (POV-Ray then reports no total
//!   reflection for the surface).
//! - A band ray is monochromatic: below it, every refraction at a dispersive surface uses the band's
//!   ior and does not split again. Reflections inherit the band.
//! - A band's hue is the mean of a colour-matching curve over the band: the difference of the curve's
//!   running integral at the band's two ends, scaled by 350/bandwidth. The running integral is a
//!   table at 5 nm steps from 375 nm to 740 nm, interpolated linearly, which POV-Ray derived from the
//!   hue formula of its earlier versions (its "variant 3", read as gamma 1.8 colours).
//!   [`hue_integral_table`] rebuilds it from that formula; rounded to four decimals as POV-Ray
//!   prints it, it equals POV-Ray's table in every entry (checked in the tests below).

use std::sync::LazyLock;

use glam::DVec3;

use super::{RayState, Surface, Tracer};

/// Short end of the visible range, nm.
const VIOLET: f64 = 380.0;
/// Width of the visible range, nm.
const BANDWIDTH: f64 = 350.0;
/// The wavelength whose ior is the nominal one, nm.
const CENTER: f64 = VIOLET + BANDWIDTH / 2.0;
/// Wavelength of the hue table's first entry, nm.
const TABLE_BASE: f64 = 375.0;
/// Step of the hue table, nm.
const TABLE_STEP: f64 = 5.0;
/// Entries of the hue table (375 to 740 nm).
const TABLE_SIZE: usize = 74;

/// One spectral band a dispersed ray carries. POV-Ray keeps both numbers in single precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Band {
    /// Centre wavelength, nm.
    wavelength: f32,
    /// Width, nm.
    bandwidth: f32,
}

impl Band {
    /// Band `index` of `count` equal bands over the visible range.
    pub(crate) fn new(index: u32, count: u32) -> Band {
        let count = count.max(1);
        Band {
            wavelength: (VIOLET + BANDWIDTH * ((index as f32 as f64 + 0.5) / count as f32 as f64))
                as f32,
            bandwidth: (BANDWIDTH / count as f32 as f64) as f32,
        }
    }

    /// The refraction ratio `eta` (from over to) for this band, where `ratio` is the interiors'
    /// dispersion ratio taken the same way round.
    pub(crate) fn eta(&self, eta: f64, ratio: f64) -> f64 {
        eta * ratio.powf(-(self.wavelength as f64 - CENTER) / BANDWIDTH)
    }

    /// The colour weight of this band (the mean hue over it).
    pub(crate) fn hue(&self) -> DVec3 {
        let half = self.bandwidth / 2.0;
        let hi = hue_integral((self.wavelength + half) as f64);
        let lo = hue_integral((self.wavelength - half) as f64);
        (hi - lo) * (BANDWIDTH / self.bandwidth as f64)
    }
}

/// The hue of the earlier POV-Ray versions' dispersion at wavelength `wl` (nm): three clipped
/// parabolas over a hue parameter running from 0.03 at 375 nm to 0.964 at 740 nm (red has a second,
/// small peak at the violet end).
fn hue_formula(wl: f64) -> DVec3 {
    let hc = 0.03 + 0.934 * (wl - TABLE_BASE) / (TABLE_STEP * (TABLE_SIZE - 1) as f64);
    let sq = |x: f64| x * x;
    let b = (0.98 * (1.0 - sq(4.0 * (hc - 0.28)))).max(0.0);
    let g = (0.97 * (1.1 - sq(4.5 * (hc - 0.57)))).max(0.0);
    let mut r = 1.15 - sq(5.0 * (hc - 0.75));
    if r < 0.0 {
        r = (0.12 - sq(4.0 * (hc - 0.12))).max(0.0);
    }
    DVec3::new(r, g, b)
}

/// The running integral of [`hue_formula`] at 5 nm steps from 375 nm, each channel normalised to
/// end at 1 and rounded to four decimals: entry `k` sums the formula at `375 + 5j` nm for
/// `j = 1..=k`.
fn hue_integral_table() -> [DVec3; TABLE_SIZE] {
    let mut table = [DVec3::ZERO; TABLE_SIZE];
    let mut sum = DVec3::ZERO;
    for (k, entry) in table.iter_mut().enumerate().skip(1) {
        sum += hue_formula(TABLE_BASE + TABLE_STEP * k as f64);
        *entry = sum;
    }
    let total = sum;
    for entry in &mut table {
        // Single precision, as POV-Ray's table.
        let v = (*entry / total * 10_000.0).round() / 10_000.0;
        *entry = v.as_vec3().as_dvec3();
    }
    table
}

static HUE_INTEGRAL: LazyLock<[DVec3; TABLE_SIZE]> = LazyLock::new(hue_integral_table);

/// The running hue integral at wavelength `wl` (nm), interpolated in the table and clamped to it.
fn hue_integral(wl: f64) -> DVec3 {
    let table = &*HUE_INTEGRAL;
    let offset = ((wl - TABLE_BASE) / TABLE_STEP).clamp(0.0, (TABLE_SIZE - 1) as f64);
    let index = (offset as usize).min(TABLE_SIZE - 2);
    let f = offset - index as f64;
    table[index] * (1.0 - f) + table[index + 1] * f
}

/// How the dispersion changes where a ray crosses the surface of `interior`: the dispersion ratio
/// (from over to, as the refraction ratio) and the number of bands (POV-Ray's `ComputeRefraction`).
#[derive(Debug, Clone, Copy)]
pub(super) struct DispersionCrossing {
    pub(super) ratio: f64,
    pub(super) samples: u32,
}

impl Tracer<'_> {
    /// The dispersion ratio and band count for a ray inside `interiors` crossing `interior`'s
    /// surface.
    pub(super) fn dispersion_crossing(
        &self,
        interiors: &[u32],
        interior: u32,
    ) -> DispersionCrossing {
        let of = |k: u32| &self.scene.interiors[k as usize];
        let atmosphere = 1.0;
        let own = of(interior);
        let samples = own.dispersion_samples;
        match interiors.iter().position(|&k| k == interior) {
            None => DispersionCrossing {
                ratio: interiors.last().map_or(atmosphere, |&k| of(k).dispersion) / own.dispersion,
                samples,
            },
            Some(pos) if pos + 1 == interiors.len() => match pos.checked_sub(1) {
                None => DispersionCrossing {
                    ratio: own.dispersion / atmosphere,
                    samples,
                },
                Some(next) => {
                    let next = of(interiors[next]);
                    DispersionCrossing {
                        ratio: own.dispersion / next.dispersion,
                        samples: samples.max(next.dispersion_samples),
                    }
                }
            },
            // Leaving an interior the ray entered before the innermost one: no refraction.
            Some(_) => DispersionCrossing {
                ratio: 1.0,
                samples,
            },
        }
    }

    /// The refraction at `sf` split into spectral bands: the hue-weighted mean of the bands'
    /// colours. `eta` is the refraction ratio, `n` the refracting normal, `tst` the state of the
    /// transmitted rays, `outer` the container the totally reflected rays stay in.
    pub(super) fn refract_dispersed(
        &self,
        sf: &Surface,
        n: DVec3,
        eta: f64,
        disp: DispersionCrossing,
        tst: &RayState,
        outer: &[u32],
    ) -> DVec3 {
        let count = disp.samples.max(1);
        let mut sum = DVec3::ZERO;
        for k in 0..count {
            let band = Band::new(k, count);
            let (c, _) = self.refract(sf, n, band.eta(eta, disp.ratio), Some(band), tst, outer);
            sum += c.rgb_vec() * band.hue();
        }
        sum / count as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// POV-Ray 3.7's table (source/backend/colour/spectral.cpp, variant 3) at a few wavelengths,
    /// as it prints them.
    #[test]
    fn hue_table_matches_povray_entries() {
        let t = hue_integral_table();
        let at = |nm: usize| t[(nm - 375) / 5];
        let close =
            |a: DVec3, r: f64, g: f64, b: f64| (a - DVec3::new(r, g, b)).abs().max_element() < 1e-7;
        assert!(close(at(375), 0.0, 0.0, 0.0));
        assert!(close(at(380), 0.0009, 0.0, 0.0038));
        assert!(close(at(440), 0.0404, 0.0, 0.2753));
        assert!(close(at(500), 0.0404, 0.0045, 0.7218));
        assert!(close(at(575), 0.0429, 0.4297, 1.0));
        assert!(close(at(650), 0.4873, 0.9501, 1.0));
        assert!(close(at(700), 0.8767, 1.0, 1.0));
        assert!(close(at(735), 0.9998, 1.0, 1.0));
        assert!(close(at(740), 1.0, 1.0, 1.0));
    }

    #[test]
    fn bands_cover_the_range_and_their_hues_add_to_near_white() {
        let n = 7;
        let b0 = Band::new(0, n);
        assert!((b0.wavelength as f64 - (380.0 + 25.0)).abs() < 1e-4);
        assert!((b0.bandwidth as f64 - 50.0).abs() < 1e-4);
        let sum: DVec3 = (0..n).map(|k| Band::new(k, n).hue()).sum();
        // The integral from 380 to 730 nm, times N: (0.9947 − 0.0009, 1, 1 − 0.0038).
        let white = (sum / n as f64 - DVec3::new(0.9938, 1.0, 0.9962)).abs();
        assert!(white.max_element() < 1e-6, "{white}");
    }

    #[test]
    fn red_sees_a_lower_ior_than_violet_inside() {
        // Entering glass of ior 1.5 with dispersion 1.1: eta = 1/1.5, ratio = 1/1.1.
        let (eta, ratio) = (1.0 / 1.5, 1.0 / 1.1);
        let red = Band::new(6, 7).eta(eta, ratio);
        let violet = Band::new(0, 7).eta(eta, ratio);
        // The ior seen inside is 1/eta.
        assert!(1.0 / red < 1.5 && 1.0 / violet > 1.5);
        // The spread between the extreme band centres is dispersion^(300/350).
        assert!(((1.0 / violet) / (1.0 / red) - 1.1f64.powf(300.0 / 350.0)).abs() < 1e-6);
        assert!((Band::new(3, 7).eta(eta, ratio) - eta).abs() < 1e-12);
    }
}
