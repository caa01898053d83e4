//! Runs the five figure groups of the stress suite and writes them as Markdown.

use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

use super::grazing::GrazingRow;
use super::leaks::{LeakRow, Placement};
use super::render::{Linear, flip_mean};
use super::scales::{self, SCALE_EXPONENTS, ScaleRow};
use super::spheres::SphereRow;
use super::{StressArgs, grazing, leaks, meshes, spheres};

/// FLIP across scales must stay at or below this.
pub const FLIP_TARGET: f64 = 0.005;

/// How big a run is.
#[derive(Debug, Clone, PartialEq)]
pub struct Size {
    pub quick: bool,
    /// Triangles of each leak mesh (about).
    pub triangles: usize,
    pub random_rays: usize,
    pub width: u32,
    pub height: u32,
    pub sphere_rays: usize,
    /// Rays per ε and sign of each grazing family.
    pub grazing_rays: usize,
    /// Rings of the rendered leak scene's sphere (twice as many segments).
    pub leak_scene_rings: u32,
}

impl Size {
    /// The full run.
    pub fn full() -> Size {
        Size {
            quick: false,
            triangles: 1_000_000,
            random_rays: 1_000_000,
            width: 320,
            height: 240,
            sphere_rays: 100_000,
            grazing_rays: 500,
            leak_scene_rings: 100,
        }
    }

    /// The version `cargo test` runs.
    pub fn quick() -> Size {
        Size {
            quick: true,
            triangles: 2000,
            random_rays: 2000,
            width: 64,
            height: 48,
            sphere_rays: 2000,
            grazing_rays: 20,
            leak_scene_rings: 16,
        }
    }

    /// From the command line.
    pub fn from_args(a: &StressArgs) -> Size {
        let mut s = if a.quick { Size::quick() } else { Size::full() };
        if let Some(t) = a.triangles {
            s.triangles = t.max(16);
        }
        if let Some(r) = a.random_rays {
            s.random_rays = r;
        }
        if let Some(w) = a.width {
            s.width = w.max(4);
            s.height = (w * 3 / 4).max(3);
        }
        s
    }
}

/// The rendered scenes of one renderer.
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    pub scales: Vec<ScaleRow>,
    /// Leak-scene pixels that escaped, per placement.
    pub leak_pixels: Vec<(Placement, usize)>,
    pub leak_image_pixels: usize,
    /// The radius-1e6 ground against the plane: FLIP, wrongly shadowed, wrongly lit, acne, NaN.
    pub ground: ScaleRow,
    /// Scale-1 image of the scale scene (for the cross-renderer FLIP).
    pub scale_one: Linear,
}

/// Every figure of one run.
#[derive(Debug, Clone)]
pub struct Report {
    pub size: Size,
    pub leaks: Vec<LeakRow>,
    pub spheres: Vec<SphereRow>,
    pub grazing: Vec<GrazingRow>,
    pub whitted: Rendered,
    /// POV-Ray's figures, or why there are none.
    pub povray: Result<Rendered, String>,
    pub seconds: f64,
}

/// Runs every group. `povray`: the program, or `None` to skip its renders (the report says so).
pub fn run_suite(size: &Size, povray: Option<&Path>, out: &Path) -> Report {
    let t0 = Instant::now();
    let rings = ((size.triangles as f64 / 4.0).sqrt().round() as u32).max(3);
    let placements = leaks::placements();
    let mut leak_rows = leaks::measure(
        "uv sphere",
        &meshes::uv_sphere(rings, 2 * rings),
        &placements,
        size.random_rays,
    );
    leak_rows.extend(leaks::measure(
        "torus",
        &meshes::torus(1.0, 0.4, 2 * rings, rings),
        &placements,
        size.random_rays,
    ));
    let spheres = spheres::rows(size.sphere_rays);
    let grazing = grazing::rows(size.grazing_rays);
    let whitted = render_all(size, &mut |_, text, w, h| {
        super::render::whitted(text, w, h)
    })
    .expect("the stress scenes are valid SDL");
    let povray = match povray {
        None => Err("POV-Ray not installed (or --no-povray): its figures are skipped".to_string()),
        Some(program) => {
            let dir = out.join("povray");
            render_all(size, &mut |name, text, w, h| {
                super::render::povray(program, &dir, name, text, w, h)
            })
        }
    };
    Report {
        size: size.clone(),
        leaks: leak_rows,
        spheres,
        grazing,
        whitted,
        povray,
        seconds: t0.elapsed().as_secs_f64(),
    }
}

type RenderFn<'a> = dyn FnMut(&str, &str, u32, u32) -> Result<Linear, String> + 'a;

/// Renders the scale, leak and ground scenes with one renderer; the acne test takes the surface
/// cosines from whitted's geometry (the same scene for both renderers).
fn render_all(size: &Size, render: &mut RenderFn) -> Result<Rendered, String> {
    let (w, h) = (size.width, size.height);
    let mut images = Vec::new();
    let mut cosines = Vec::new();
    for k in SCALE_EXPONENTS {
        let text = scales::scale_scene(10f64.powi(k));
        let scene = super::render::scene_of(&text, w, h)?;
        cosines.push(scales::eye_cosines(&scene, w, h));
        images.push(render(&format!("scale_{k}"), &text, w, h)?);
    }
    let scale_rows = scales::scale_rows(&images, &cosines);
    let zero = SCALE_EXPONENTS.iter().position(|&k| k == 0).unwrap_or(0);

    // Odd sizes, so the centre column runs exactly along a meridian of the mesh.
    let (lw, lh) = (w | 1, h | 1);
    let mut leak_pixels = Vec::new();
    for pl in leaks::placements() {
        let text = scales::leak_scene(
            size.leak_scene_rings,
            2 * size.leak_scene_rings,
            pl.scale,
            pl.offset,
        );
        let name = format!("leak_{:e}_{:e}", pl.scale, pl.offset);
        let img = render(&name, &text, lw, lh)?;
        leak_pixels.push((pl, scales::leak_pixels(&img)));
    }

    let plane = render("ground_plane", &scales::ground_scene(false), w, h)?;
    let huge_text = scales::ground_scene(true);
    let huge = render("ground_sphere", &huge_text, w, h)?;
    let scene = super::render::scene_of(&huge_text, w, h)?;
    let cos = scales::eye_cosines(&scene, w, h);
    let (dark, bright) = scales::wrong_pixels(&plane, &huge);
    let ground = ScaleRow {
        exponent: 0,
        flip: flip_mean(&plane, &huge).unwrap_or(f64::NAN),
        wrongly_shadowed: dark,
        wrongly_lit: bright,
        acne: scales::acne_pixels(&huge, &cos),
        nan: huge.nan_count(),
    };
    Ok(Rendered {
        scales: scale_rows,
        leak_pixels,
        leak_image_pixels: (lw * lh) as usize,
        ground,
        scale_one: images.swap_remove(zero),
    })
}

impl Report {
    /// Whether whitted meets every target: no leak, no acne or wrong pixel, FLIP at most
    /// [`FLIP_TARGET`] across scales, no NaN, no grazing miss or false hit, every sphere bound holds.
    pub fn targets_hold(&self) -> bool {
        self.failures().is_empty()
    }

    /// The targets whitted misses, one line each.
    pub fn failures(&self) -> Vec<String> {
        let mut f = Vec::new();
        for r in &self.leaks {
            if r.misses() > 0 {
                f.push(format!(
                    "leaks: {} at scale {:e} offset {:e}: {} misses",
                    r.mesh,
                    r.placement.scale,
                    r.placement.offset,
                    r.misses()
                ));
            }
        }
        for r in &self.whitted.scales {
            if r.flip > FLIP_TARGET || r.flip.is_nan() {
                f.push(format!("scale 1e{}: FLIP {:.4}", r.exponent, r.flip));
            }
            if r.acne + r.wrongly_shadowed + r.wrongly_lit + r.nan > 0 {
                f.push(format!(
                    "scale 1e{}: {} acne, {} wrongly shadowed, {} wrongly lit, {} NaN",
                    r.exponent, r.acne, r.wrongly_shadowed, r.wrongly_lit, r.nan
                ));
            }
        }
        for (pl, n) in &self.whitted.leak_pixels {
            if *n > 0 {
                f.push(format!(
                    "leak scene at scale {:e} offset {:e}: {n} pixels",
                    pl.scale, pl.offset
                ));
            }
        }
        let g = &self.whitted.ground;
        if g.acne + g.wrongly_shadowed + g.wrongly_lit + g.nan > 0 || g.flip > FLIP_TARGET {
            f.push(format!("huge ground: {g:?}"));
        }
        for r in &self.spheres {
            if r.misses + r.bound_violations > 0 {
                f.push(format!(
                    "{}: {} misses, {} bound violations",
                    r.name, r.misses, r.bound_violations
                ));
            }
        }
        for r in &self.grazing {
            if r.nan + r.misses + r.false_hits > 0 {
                f.push(format!(
                    "grazing {}: {} NaN, {} misses, {} false hits",
                    r.shape, r.nan, r.misses, r.false_hits
                ));
            }
        }
        f
    }

    /// The report as Markdown.
    pub fn markdown(&self) -> String {
        let mut t = String::new();
        let s = &self.size;
        let _ = writeln!(
            t,
            "# whitted stress{}\n",
            if s.quick { " (quick)" } else { "" }
        );
        let _ = writeln!(
            t,
            "Leak meshes of about {} triangles, {} random rays each per placement; images {}x{} \
             without anti-aliasing; {:.1} s.\n",
            s.triangles, s.random_rays, s.width, s.height, self.seconds
        );
        let fails = self.failures();
        if fails.is_empty() {
            let _ = writeln!(
                t,
                "**All targets hold**: 0 leaks, 0 acne pixels, FLIP <= {FLIP_TARGET} across \
                 scales, 0 NaN.\n"
            );
        } else {
            let _ = writeln!(t, "**Targets missed:**\n");
            for l in &fails {
                let _ = writeln!(t, "- {l}");
            }
            t.push('\n');
        }
        self.leak_section(&mut t);
        self.scale_section(&mut t);
        self.sphere_section(&mut t);
        self.grazing_section(&mut t);
        self.povray_section(&mut t);
        t
    }

    fn leak_section(&self, t: &mut String) {
        let _ = writeln!(
            t,
            "## 1. Leaks: rays from inside closed meshes (whitted's mesh BVH and watertight test)\n"
        );
        let _ = writeln!(
            t,
            "| mesh | triangles | scale | offset | vertex rays | misses | edge-midpoint rays | \
             misses | random rays | misses |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for r in &self.leaks {
            let _ = writeln!(
                t,
                "| {} | {} | {:e} | {:e} | {} | {} | {} | {} | {} | {} |",
                r.mesh,
                r.triangles,
                r.placement.scale,
                r.placement.offset,
                r.vertex_rays,
                r.vertex_misses,
                r.edge_rays,
                r.edge_misses,
                r.random_rays,
                r.random_misses
            );
        }
        t.push('\n');
    }

    fn scale_section(&self, t: &mut String) {
        let _ = writeln!(
            t,
            "## 2. Acne and light leaks: one scene at scales 10^k (whitted)\n\n\
             FLIP against scale 1; pixels darker/brighter than at scale 1 by more than {} in a \
             channel; acne: pixels facing the camera light (at the camera) but black in red.\n",
            scales::WRONG
        );
        scale_table(t, &self.whitted.scales);
    }

    fn sphere_section(&self, t: &mut String) {
        let _ = writeln!(
            t,
            "## 3. Far and huge spheres: distance of hit points from the true sphere\n\n\
             Measured in double-double arithmetic; \"bound\" is the largest error bound whitted \
             reported, \"violations\" the hits farther from the sphere than their bound.\n"
        );
        let _ = writeln!(
            t,
            "| sphere | rays | whitted misses | whitted max error | max bound | violations | \
             textbook misses | textbook max error |\n|---|---:|---:|---:|---:|---:|---:|---:|"
        );
        for r in &self.spheres {
            let _ = writeln!(
                t,
                "| {} | {} | {} | {:.2e} | {:.2e} | {} | {} | {:.2e} |",
                r.name,
                r.rays,
                r.misses,
                r.max_error,
                r.max_bound,
                r.bound_violations,
                r.naive_misses,
                r.naive_max_error
            );
        }
        let g = &self.whitted.ground;
        let _ = writeln!(
            t,
            "\nRendered: a scene on a radius-1e6 sphere against the same on a plane: FLIP {:.4}, \
             {} wrongly shadowed, {} wrongly lit, {} acne, {} NaN pixels.\n",
            g.flip, g.wrongly_shadowed, g.wrongly_lit, g.acne, g.nan
        );
    }

    fn grazing_section(&self, t: &mut String) {
        let _ = writeln!(
            t,
            "## 4. Grazing and tangent rays, zero direction components, degenerate triangles\n\n\
             Lines passing a relative {:e} … {:e} inside or outside tangency (and rays along the \
             axes, checked by a dense march); misses and false hits against that reference.\n",
            grazing::EPSILONS[0],
            grazing::EPSILONS[grazing::EPSILONS.len() - 1]
        );
        let _ = writeln!(
            t,
            "| shape | rays | NaN | misses | false hits |\n|---|---:|---:|---:|---:|"
        );
        for r in &self.grazing {
            let _ = writeln!(
                t,
                "| {} | {} | {} | {} | {} |",
                r.shape, r.rays, r.nan, r.misses, r.false_hits
            );
        }
        t.push('\n');
    }

    fn povray_section(&self, t: &mut String) {
        let _ = writeln!(t, "## 5. The rendered stress scenes, whitted and POV-Ray\n");
        let p = match &self.povray {
            Ok(p) => p,
            Err(why) => {
                let _ = writeln!(t, "SKIPPED: {why}\n");
                return;
            }
        };
        let cross = flip_mean(&p.scale_one, &self.whitted.scale_one).unwrap_or(f64::NAN);
        let _ = writeln!(
            t,
            "At scale 1 the two renderers agree: FLIP {cross:.4} between POV-Ray's and whitted's \
             image of the scale scene.\n\nPOV-Ray across scales (against its own scale-1 image):\n"
        );
        scale_table(t, &p.scales);
        let _ = writeln!(
            t,
            "Camera inside a closed mesh2 sphere ({} triangles; black mesh on a white \
             background), escaped pixels of {}:\n",
            2 * 2 * self.size.leak_scene_rings * (self.size.leak_scene_rings - 1),
            p.leak_image_pixels
        );
        let _ = writeln!(
            t,
            "| scale | offset | whitted | POV-Ray |\n|---:|---:|---:|---:|"
        );
        for ((pl, w), (_, q)) in self.whitted.leak_pixels.iter().zip(&p.leak_pixels) {
            let _ = writeln!(t, "| {:e} | {:e} | {w} | {q} |", pl.scale, pl.offset);
        }
        let (g, h) = (&self.whitted.ground, &p.ground);
        let _ = writeln!(
            t,
            "\nRadius-1e6 ground against a plane:\n\n| renderer | FLIP | wrongly shadowed | \
             wrongly lit | acne | NaN |\n|---|---:|---:|---:|---:|---:|\n\
             | whitted | {:.4} | {} | {} | {} | {} |\n| POV-Ray | {:.4} | {} | {} | {} | {} |\n",
            g.flip,
            g.wrongly_shadowed,
            g.wrongly_lit,
            g.acne,
            g.nan,
            h.flip,
            h.wrongly_shadowed,
            h.wrongly_lit,
            h.acne,
            h.nan
        );
    }
}

fn scale_table(t: &mut String, rows: &[ScaleRow]) {
    let _ = writeln!(
        t,
        "| scale | FLIP | wrongly shadowed | wrongly lit | acne | NaN |\n|---:|---:|---:|---:|---:|---:|"
    );
    for r in rows {
        let _ = writeln!(
            t,
            "| 1e{} | {:.4} | {} | {} | {} | {} |",
            r.exponent, r.flip, r.wrongly_shadowed, r.wrongly_lit, r.acne, r.nan
        );
    }
    t.push('\n');
}
