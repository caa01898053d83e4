//! Render statistics (`--stats`): rays by kind and intersection tests by shape kind, counted per
//! thread, and the time spent in the pipeline's phases.
//!
//! The tracer bumps plain counters in a thread-local block (no atomics), and only after one test of
//! a process-wide flag, so that a render without `--stats` pays one predictable branch per hook.
//! [`crate::render::render_with_stats`] takes each tile's counts when the tile is done and sums
//! them, so the totals are the same for any thread count or tile order.

use std::cell::Cell;
use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use crate::render::shapes::Shape;

/// Shape kinds as the statistics name them, in the order they are printed.
pub const SHAPE_KINDS: [&str; 14] = [
    "Sphere",
    "Plane",
    "Box",
    "Cone",
    "Cylinder",
    "Torus",
    "Disc",
    "Triangle",
    "Smooth Triangle",
    "Mesh",
    "Polygon",
    "Quadric",
    "Poly",
    "Text",
];

/// The statistics index of a shape's kind (into [`SHAPE_KINDS`]).
#[inline]
pub fn shape_kind(s: &Shape) -> usize {
    match s {
        Shape::Sphere(_) => 0,
        Shape::Plane { .. } => 1,
        Shape::Box(_) => 2,
        Shape::Cone(c) if c.base_radius != c.cap_radius => 3,
        Shape::Cone(_) => 4,
        Shape::Torus(_) => 5,
        Shape::Disc(_) => 6,
        Shape::Triangle(_) => 7,
        Shape::SmoothTriangle(_) => 8,
        Shape::Mesh { .. } => 9,
        Shape::Polygon(_) => 10,
        Shape::Quadric(_) => 11,
        Shape::Poly(_) => 12,
        Shape::Glyph(_) => 13,
    }
}

/// Ray counters (indices into [`Counts::values`]).
pub mod ray {
    /// Rays from the camera (one per sample).
    pub const CAMERA: usize = 0;
    /// Mirror rays of `reflection`.
    pub const REFLECTED: usize = 1;
    /// Total internal reflections (a refraction that became a reflection).
    pub const INTERNAL_REFLECTED: usize = 2;
    /// Refracted rays (through a surface whose ior ratio is not 1).
    pub const REFRACTED: usize = 3;
    /// Rays continued straight through a transparent surface (ior ratio 1).
    pub const TRANSMITTED: usize = 4;
    /// Shadow rays towards a light.
    pub const SHADOW: usize = 5;
    /// Shadow rays that met something between the point and the light.
    pub const SHADOW_BLOCKED: usize = 6;
    /// The deepest trace level reached (a maximum, not a sum).
    pub const MAX_LEVEL: usize = 7;
}

const RAY_COUNTERS: usize = 8;
const TESTS: usize = RAY_COUNTERS;
const HITS: usize = TESTS + SHAPE_KINDS.len();
/// Number of counters.
pub const COUNTERS: usize = HITS + SHAPE_KINDS.len();

/// Whether the tracer counts (set by the command line for `--stats` and the progress bar).
static ENABLED: AtomicBool = AtomicBool::new(false);

/// Turns counting on or off for the whole process.
pub fn set_enabled(on: bool) {
    ENABLED.store(on, Ordering::Relaxed);
}

/// Whether counting is on (hot paths test it once and skip all their hooks when it is off).
#[inline(always)]
pub fn enabled() -> bool {
    ENABLED.load(Ordering::Relaxed)
}

thread_local! {
    static LOCAL: [Cell<u64>; COUNTERS] = const { [const { Cell::new(0) }; COUNTERS] };
}

/// Adds one to counter `i` of this thread.
#[inline(always)]
pub fn bump(i: usize) {
    if enabled() {
        LOCAL.with(|c| c[i].set(c[i].get() + 1));
    }
}

/// Records that a ray reached trace level `level`.
#[inline(always)]
pub fn level(level: u32) {
    if enabled() {
        LOCAL.with(|c| {
            let m = &c[ray::MAX_LEVEL];
            m.set(m.get().max(u64::from(level)))
        });
    }
}

/// Counts an intersection test of `shape`.
#[inline(always)]
pub fn test(shape: &Shape) -> usize {
    if !enabled() {
        return 0;
    }
    let k = shape_kind(shape);
    bump(TESTS + k);
    k
}

/// Counts a hit of a shape of kind `kind` (as returned by [`test`]).
#[inline(always)]
pub fn hit(kind: usize) {
    bump(HITS + kind);
}

/// Takes (and zeroes) this thread's counters.
pub fn take() -> Counts {
    LOCAL.with(|c| {
        let mut values = [0; COUNTERS];
        for (v, cell) in values.iter_mut().zip(c) {
            *v = cell.replace(0);
        }
        Counts { values }
    })
}

/// Counter values of one tile, one render or several merged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    pub values: [u64; COUNTERS],
}

impl Default for Counts {
    fn default() -> Self {
        Counts {
            values: [0; COUNTERS],
        }
    }
}

impl Counts {
    /// Adds `other` (the maximum level is a maximum).
    pub fn merge(&mut self, other: &Counts) {
        for (i, (a, b)) in self.values.iter_mut().zip(&other.values).enumerate() {
            *a = if i == ray::MAX_LEVEL {
                (*a).max(*b)
            } else {
                *a + b
            };
        }
    }

    /// One ray counter.
    pub fn ray(&self, i: usize) -> u64 {
        self.values[i]
    }

    /// Intersection tests of shape kind `k` (index into [`SHAPE_KINDS`]).
    pub fn tests(&self, k: usize) -> u64 {
        self.values[TESTS + k]
    }

    /// Hits of shape kind `k`.
    pub fn hits(&self, k: usize) -> u64 {
        self.values[HITS + k]
    }

    /// All rays traced: camera, reflected, refracted, transmitted and shadow rays.
    pub fn total_rays(&self) -> u64 {
        [
            ray::CAMERA,
            ray::REFLECTED,
            ray::INTERNAL_REFLECTED,
            ray::REFRACTED,
            ray::TRANSMITTED,
            ray::SHADOW,
        ]
        .iter()
        .map(|&i| self.values[i])
        .sum()
    }
}

/// The pipeline's phases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Parse,
    Evaluate,
    Lower,
    BuildBvh,
    Render,
    Write,
}

impl Phase {
    /// All phases in pipeline order.
    pub const ALL: [Phase; 6] = [
        Phase::Parse,
        Phase::Evaluate,
        Phase::Lower,
        Phase::BuildBvh,
        Phase::Render,
        Phase::Write,
    ];

    fn name(self) -> &'static str {
        match self {
            Phase::Parse => "Parse",
            Phase::Evaluate => "Evaluate",
            Phase::Lower => "Lower",
            Phase::BuildBvh => "Build BVH",
            Phase::Render => "Render",
            Phase::Write => "Write",
        }
    }
}

/// Nanoseconds spent in parsing and in BVH builds, which happen deep inside other stages; the
/// command line reads them around each stage.
static ACCUMULATED: [AtomicU64; 2] = [AtomicU64::new(0), AtomicU64::new(0)];

fn slot(p: Phase) -> Option<usize> {
    match p {
        Phase::Parse => Some(0),
        Phase::BuildBvh => Some(1),
        _ => None,
    }
}

/// Adds the time until it is dropped to `phase`'s process-wide total (parse and BVH build only).
pub struct PhaseTimer(Phase, Instant);

impl PhaseTimer {
    /// Starts timing.
    pub fn start(phase: Phase) -> PhaseTimer {
        PhaseTimer(phase, Instant::now())
    }
}

impl Drop for PhaseTimer {
    fn drop(&mut self) {
        if let Some(i) = slot(self.0) {
            let ns = u64::try_from(self.1.elapsed().as_nanos()).unwrap_or(u64::MAX);
            ACCUMULATED[i].fetch_add(ns, Ordering::Relaxed);
        }
    }
}

/// The process-wide total of a timed phase so far (zero for phases not timed by [`PhaseTimer`]).
pub fn accumulated(phase: Phase) -> Duration {
    slot(phase).map_or(Duration::ZERO, |i| {
        Duration::from_nanos(ACCUMULATED[i].load(Ordering::Relaxed))
    })
}

/// Everything `--stats` prints about one frame.
#[derive(Debug, Clone, Default)]
pub struct Report {
    pub width: u32,
    pub height: u32,
    /// Pixels rendered (the region's).
    pub pixels: u64,
    pub counts: Counts,
    /// Wall time of each phase, in [`Phase::ALL`] order.
    pub times: [Duration; 6],
    /// Worker threads (per process) and processes.
    pub threads: usize,
    pub processes: usize,
}

impl Report {
    /// Sets a phase's time.
    pub fn set(&mut self, p: Phase, d: Duration) {
        self.times[p as usize] = d;
    }
}

fn rule(f: &mut fmt::Formatter<'_>) -> fmt::Result {
    writeln!(f, "{}", "-".repeat(76))
}

fn pct(a: u64, b: u64) -> f64 {
    if b == 0 {
        0.0
    } else {
        100.0 * a as f64 / b as f64
    }
}

impl fmt::Display for Report {
    /// POV-Ray's layout of the render statistics, then the phase times.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let c = &self.counts;
        rule(f)?;
        writeln!(f, "Render Statistics")?;
        writeln!(f, "Image Resolution {} x {}", self.width, self.height)?;
        rule(f)?;
        let samples = c.ray(ray::CAMERA);
        writeln!(
            f,
            "Pixels:    {:>12}   Samples: {:>12}   Smpls/Pxl: {:.2}",
            self.pixels,
            samples,
            if self.pixels == 0 {
                0.0
            } else {
                samples as f64 / self.pixels as f64
            }
        )?;
        writeln!(
            f,
            "Rays:      {:>12}   Max Level: {}",
            c.total_rays(),
            c.ray(ray::MAX_LEVEL)
        )?;
        rule(f)?;
        writeln!(
            f,
            "{:<24}{:>16}{:>16}{:>12}",
            "Ray->Shape Intersection", "Tests", "Succeeded", "Percentage"
        )?;
        rule(f)?;
        for (k, name) in SHAPE_KINDS.iter().enumerate() {
            let (t, h) = (c.tests(k), c.hits(k));
            if t > 0 {
                writeln!(f, "{name:<24}{t:>16}{h:>16}{:>12.2}", pct(h, t))?;
            }
        }
        rule(f)?;
        writeln!(f, "Camera Rays:      {:>12}", c.ray(ray::CAMERA))?;
        writeln!(
            f,
            "Shadow Ray Tests: {:>12}   Succeeded:      {:>12}",
            c.ray(ray::SHADOW),
            c.ray(ray::SHADOW_BLOCKED)
        )?;
        writeln!(
            f,
            "Reflected Rays:   {:>12}   Total Internal: {:>12}",
            c.ray(ray::REFLECTED),
            c.ray(ray::INTERNAL_REFLECTED)
        )?;
        writeln!(f, "Refracted Rays:   {:>12}", c.ray(ray::REFRACTED))?;
        writeln!(f, "Transmitted Rays: {:>12}", c.ray(ray::TRANSMITTED))?;
        rule(f)?;
        writeln!(
            f,
            "Time by phase ({} thread(s) x {} process(es))",
            self.threads, self.processes
        )?;
        for p in Phase::ALL {
            writeln!(
                f,
                "  {:<12}{:>10.3} s",
                format!("{}:", p.name()),
                self.times[p as usize].as_secs_f64()
            )?;
        }
        let render = self.times[Phase::Render as usize].as_secs_f64().max(1e-9);
        writeln!(
            f,
            "  Rays per second: {:.0} ({:.2} Mpx/s)",
            c.total_rays() as f64 / render,
            self.pixels as f64 / render / 1e6
        )?;
        rule(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counters_are_per_thread_and_taken_once() {
        set_enabled(true);
        take();
        bump(ray::CAMERA);
        bump(ray::CAMERA);
        level(3);
        level(2);
        let other = std::thread::spawn(|| {
            bump(ray::SHADOW);
            take()
        })
        .join()
        .unwrap();
        let mine = take();
        assert_eq!(mine.ray(ray::CAMERA), 2);
        assert_eq!(mine.ray(ray::SHADOW), 0);
        assert_eq!(mine.ray(ray::MAX_LEVEL), 3);
        assert_eq!(other.ray(ray::SHADOW), 1);
        assert_eq!(take(), Counts::default());
        let mut sum = mine;
        sum.merge(&other);
        assert_eq!(sum.total_rays(), 3);
        assert_eq!(sum.ray(ray::MAX_LEVEL), 3);
    }
}
