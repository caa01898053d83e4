//! Micro-benchmarks of src/accel: BVH build, primary and shadow rays on bumpy spheres, triangle test.
//!
//! `cargo bench --bench accel` prints rays/s (items/s) per benchmark. `suite_1m_primary` is the
//! figure of issue 6: the `mesh_1m` suite scene's mesh (`bench_scenes::mesh_sphere_geometry`) seen
//! from the suite's camera, 1024×768 primary rays on one thread. With `ACCEL_MEM=1` it instead
//! builds the 1M-triangle mesh, prints its size and the process's peak RSS, and exits (for
//! comparing with POV-Ray under `/usr/bin/time -v`). `ACCEL_CPU=1` (or `suite`: only the suite
//! meshes' primary rays, in row order and in the renderer's 32×32 tiles, and with full hits one
//! ray at a time, stored or made whole one by one, and batched through `TriMesh::closest_batch`
//! by tile, in 1×4 strips or 2×2 quads) prints CPU time per ray;
//! `ACCEL_CHECK=1` a digest of every suite hit, to check that a change to the BVH or the leaves
//! finds the same hits bit for bit, and whether the batched hits equal the single-ray ones.
//! `ACCEL_RENDER=1m` (or `100k`) renders the suite's mesh scene at 1024×768 on one thread and
//! prints CPU time per pixel, through `render` (camera rays in packets) and one ray at a time.

use divan::{Bencher, black_box, counter::ItemsCount};
use glam::DVec3;
use std::sync::LazyLock;
use whitted::accel::{Aabb, BuildOptions, Bvh, MeshHit, Ray, RayPre, TriMesh, intersect_triangle};
use whitted::cli::bench_scenes;

const W: usize = 1024;
const H: usize = 768;

/// A bumpy latitude/longitude sphere of about `2·rings·segs` triangles (radius ≈ 1 at the origin).
fn bumpy_sphere(rings: u32, segs: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut v = Vec::with_capacity(((rings + 1) * segs) as usize);
    for i in 0..=rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segs {
            let ph = std::f64::consts::TAU * j as f64 / segs as f64;
            let r = 1.0 + 0.02 * (17.0 * th).sin() * (23.0 * ph).sin();
            v.push(DVec3::new(
                r * th.sin() * ph.cos(),
                r * th.cos(),
                r * th.sin() * ph.sin(),
            ));
        }
    }
    let mut f = Vec::with_capacity((2 * rings * segs) as usize);
    for i in 0..rings {
        for j in 0..segs {
            let a = i * segs + j;
            let b = i * segs + (j + 1) % segs;
            f.push([a, b, a + segs]);
            f.push([b, b + segs, a + segs]);
        }
    }
    (v, f)
}

struct Scene {
    mesh: TriMesh,
    bounds: Vec<Aabb>,
    faces: usize,
}

fn scene(rings: u32, segs: u32) -> Scene {
    scene_of(bumpy_sphere(rings, segs))
}

fn scene_of((v, f): (Vec<DVec3>, Vec<[u32; 3]>)) -> Scene {
    let bounds = f
        .iter()
        .map(|t| Aabb::from_points(t.map(|k| v[k as usize])))
        .collect();
    Scene {
        faces: f.len(),
        mesh: TriMesh::new(v, &f).unwrap(),
        bounds,
    }
}

static S100K: LazyLock<Scene> = LazyLock::new(|| scene(158, 316));
/// The suite's `mesh_1m` and `mesh_100k` meshes.
static SUITE1M: LazyLock<Scene> =
    LazyLock::new(|| scene_of(bench_scenes::mesh_sphere_geometry(1_000_000)));
static SUITE100K: LazyLock<Scene> =
    LazyLock::new(|| scene_of(bench_scenes::mesh_sphere_geometry(100_000)));

/// Rays of a pinhole camera at `eye` looking at the origin, `W`×`H` in row order, through pixel
/// centres; `angle` (degrees) spans the image width when `horizontal`, else its height.
fn pinhole_rays(eye: DVec3, angle: f64, horizontal: bool) -> Vec<Ray> {
    let fwd = (-eye).normalize();
    let right = DVec3::Y.cross(fwd).normalize();
    let up = fwd.cross(right);
    let (w, h) = (W as f64, H as f64);
    let half = (0.5 * angle.to_radians()).tan();
    let (half_x, half_y) = if horizontal {
        (half, half * h / w)
    } else {
        (half * w / h, half)
    };
    let mut rays = Vec::with_capacity(W * H);
    for y in 0..H {
        for x in 0..W {
            let sx = (2.0 * (x as f64 + 0.5) / w - 1.0) * half_x;
            let sy = (1.0 - 2.0 * (y as f64 + 0.5) / h) * half_y;
            rays.push(Ray::new(eye, fwd + right * sx + up * sy));
        }
    }
    rays
}

/// The suite's mesh camera (`location <0, 0.6, -3.2> look_at 0 angle 45`, 4:3), 1024×768 rays in
/// row order.
fn suite_rays() -> Vec<Ray> {
    pinhole_rays(DVec3::new(0.0, 0.6, -3.2), 45.0, true)
}

static SUITE_PRIMARY: LazyLock<Vec<Ray>> = LazyLock::new(suite_rays);

/// Side of the square tiles the renderer traces in (`render::TILE`).
const TILE: usize = 32;

/// [`suite_rays`] in the order the renderer traces them: 32×32 tiles in row order, each tile's
/// pixels in row order.
fn suite_rays_tiled() -> Vec<Ray> {
    let rows = suite_rays();
    let mut rays = Vec::with_capacity(rows.len());
    for ty in (0..H).step_by(TILE) {
        for tx in (0..W).step_by(TILE) {
            for y in ty..(ty + TILE).min(H) {
                rays.extend_from_slice(&rows[y * W + tx..y * W + (tx + TILE).min(W)]);
            }
        }
    }
    rays
}

static SUITE_TILED: LazyLock<Vec<Ray>> = LazyLock::new(suite_rays_tiled);

/// [`SUITE_TILED`] with each 32×32 tile's pixels in 2×2 quads (quads in row order, each quad's
/// pixels in row order): the order in which a tile's camera rays make the most coherent packets
/// of four for [`TriMesh::closest_batch`].
fn suite_rays_quads() -> Vec<Ray> {
    let tiled = &*SUITE_TILED;
    let mut rays = Vec::with_capacity(tiled.len());
    for tile in tiled.chunks(TILE * TILE) {
        for qy in (0..TILE).step_by(2) {
            for qx in (0..TILE).step_by(2) {
                for (dy, dx) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                    rays.push(tile[(qy + dy) * TILE + qx + dx]);
                }
            }
        }
    }
    rays
}

static SUITE_QUADS: LazyLock<Vec<Ray>> = LazyLock::new(suite_rays_quads);
static S1M: LazyLock<Scene> = LazyLock::new(|| scene(500, 1000));

/// Pinhole camera at (0, 0.3, -3) looking at the origin, 1024×768: the sphere fills most of the
/// middle of the image, the rest of the rays miss (as in a real primary pass).
fn primary_rays() -> Vec<Ray> {
    pinhole_rays(DVec3::new(0.0, 0.3, -3.0), 60.0, false)
}

static PRIMARY: LazyLock<Vec<Ray>> = LazyLock::new(primary_rays);

/// Shadow rays from the primary hits towards a point light, stopping at the light.
fn shadow_rays(mesh: &TriMesh) -> Vec<(Ray, f64)> {
    let light = DVec3::new(5.0, 5.0, -5.0);
    PRIMARY
        .iter()
        .filter_map(|r| {
            let h = mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY)?;
            let p = r.at(h.t);
            Some((Ray::new(p, light - p), 1.0))
        })
        .collect()
}

static SHADOW_100K: LazyLock<Vec<(Ray, f64)>> = LazyLock::new(|| shadow_rays(&S100K.mesh));
static SHADOW_1M: LazyLock<Vec<(Ray, f64)>> = LazyLock::new(|| shadow_rays(&S1M.mesh));

fn main() {
    if std::env::var_os("ACCEL_MEM").is_some() {
        let (v, f) = bumpy_sphere(500, 1000);
        let mesh = TriMesh::new(v, &f).unwrap();
        drop(f);
        let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
        let hwm = status
            .lines()
            .find(|l| l.starts_with("VmHWM"))
            .unwrap_or("VmHWM: ?");
        println!(
            "1M mesh: {} triangles, {} bytes held ({:.1} B/triangle); peak {hwm}",
            mesh.len(),
            mesh.memory_bytes(),
            mesh.memory_bytes() as f64 / mesh.len() as f64
        );
        return;
    }
    if let Some(which) = std::env::var_os("ACCEL_CALLGRIND") {
        callgrind_run(&which.to_string_lossy());
        return;
    }
    if std::env::var_os("ACCEL_BUILD").is_some() {
        build_report();
        return;
    }
    if let Some(which) = std::env::var_os("ACCEL_CPU") {
        cpu_report(which != "suite");
        return;
    }
    if std::env::var_os("ACCEL_CHECK").is_some() {
        check_report();
        return;
    }
    if let Some(which) = std::env::var_os("ACCEL_RENDER") {
        render_report(&which.to_string_lossy());
        return;
    }
    if std::env::var_os("ACCEL_VISITS").is_some() {
        visits_report();
        return;
    }
    if std::env::var_os("ACCEL_VARIANTS").is_some() {
        variants_report();
        return;
    }
    for (name, s, rays) in [
        ("suite 100k", &*SUITE100K, &*SUITE_PRIMARY),
        ("suite 1M", &*SUITE1M, &*SUITE_PRIMARY),
        ("100k", &*S100K, &*PRIMARY),
        ("1M", &*S1M, &*PRIMARY),
    ] {
        let hits = count_hits(&s.mesh, rays);
        println!(
            "{name}: {} triangles, mesh {:.1} B/triangle, {hits} of {} primary rays hit ({:.0}%), {} miss",
            s.faces,
            s.mesh.memory_bytes() as f64 / s.faces as f64,
            rays.len(),
            100.0 * hits as f64 / rays.len() as f64,
            rays.len() - hits
        );
    }
    divan::main();
}

fn bench_build(bencher: Bencher, s: &Scene) {
    bencher
        .counter(ItemsCount::new(s.faces))
        .bench(|| Bvh::build(black_box(&s.bounds)));
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn build_100k(bencher: Bencher) {
    bench_build(bencher, &S100K);
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn build_1m(bencher: Bencher) {
    bench_build(bencher, &S1M);
}

fn bench_primary(bencher: Bencher, s: &Scene) {
    bench_primary_rays(bencher, s, &PRIMARY);
}

fn bench_primary_rays(bencher: Bencher, s: &Scene, rays: &[Ray]) {
    bencher.counter(ItemsCount::new(rays.len())).bench(|| {
        let mut n = 0u32;
        for r in rays {
            if let Some(h) = s.mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY) {
                n = n.wrapping_add(h.triangle);
            }
        }
        n
    });
}

/// Issue 6's figure: primary rays on the suite's 1M-triangle mesh, one thread.
#[divan::bench(sample_count = 7, sample_size = 1)]
fn suite_1m_primary(bencher: Bencher) {
    bench_primary_rays(bencher, &SUITE1M, &SUITE_PRIMARY);
}

/// [`suite_1m_primary`] with the rays in the renderer's order (32×32 tiles).
#[divan::bench(sample_count = 7, sample_size = 1)]
fn suite_1m_primary_tiles(bencher: Bencher) {
    bench_primary_rays(bencher, &SUITE1M, &SUITE_TILED);
}

#[divan::bench(sample_count = 7, sample_size = 1)]
fn suite_100k_primary(bencher: Bencher) {
    bench_primary_rays(bencher, &SUITE100K, &SUITE_PRIMARY);
}

#[divan::bench(sample_count = 7, sample_size = 1)]
fn primary_100k(bencher: Bencher) {
    bench_primary(bencher, &S100K);
}

#[divan::bench(sample_count = 7, sample_size = 1)]
fn primary_1m(bencher: Bencher) {
    bench_primary(bencher, &S1M);
}

fn bench_shadow(bencher: Bencher, s: &Scene, rays: &[(Ray, f64)]) {
    bencher.counter(ItemsCount::new(rays.len())).bench(|| {
        rays.iter()
            .filter(|(r, t_max)| s.mesh.any(&RayPre::new(r), 1e-9, *t_max))
            .count()
    });
}

#[divan::bench(sample_count = 7, sample_size = 1)]
fn shadow_100k(bencher: Bencher) {
    bench_shadow(bencher, &S100K, &SHADOW_100K);
}

#[divan::bench(sample_count = 7, sample_size = 1)]
fn shadow_1m(bencher: Bencher) {
    bench_shadow(bencher, &S1M, &SHADOW_1M);
}

/// The triangle test alone: 1024 rays × 64 triangles, about half of the pairs hit.
#[divan::bench(sample_count = 20)]
fn triangle_test(bencher: Bencher) {
    let tris: Vec<[DVec3; 3]> = (0..64)
        .map(|i| {
            let z = 1.0 + i as f64 * 0.01;
            let s = 0.3 + (i % 7) as f64 * 0.1;
            [
                DVec3::new(-s, -s, z),
                DVec3::new(s, -s, z),
                DVec3::new(0.0, s, z),
            ]
        })
        .collect();
    let pres: Vec<RayPre> = (0..1024)
        .map(|i| {
            let (x, y) = ((i % 32) as f64 / 16.0 - 1.0, (i / 32) as f64 / 16.0 - 1.0);
            RayPre::new(&Ray::new(DVec3::ZERO, DVec3::new(x * 0.6, y * 0.6, 1.0)))
        })
        .collect();
    bencher
        .counter(ItemsCount::new(tris.len() * pres.len()))
        .bench(|| {
            let mut n = 0u32;
            for pre in &pres {
                for t in &tris {
                    n += intersect_triangle(pre, t[0], t[1], t[2], 0.0, f64::INFINITY).is_some()
                        as u32;
                }
            }
            n
        });
}

/// Variants for choosing the design (same rays and triangles, through the generic [`Bvh`] API
/// with a triangle callback): the slab test forced scalar vs the run-time dispatched one (AVX2),
/// and leaf sizes 2 / 4 / 8.
struct Generic {
    v: Vec<DVec3>,
    f: Vec<[u32; 3]>,
    bvh: [Bvh; 3],
}

static G100K: LazyLock<Generic> = LazyLock::new(|| {
    let (v, f) = bumpy_sphere(158, 316);
    let bounds: Vec<Aabb> = f
        .iter()
        .map(|t| Aabb::from_points(t.map(|k| v[k as usize])))
        .collect();
    let bvh = [2, 4, 8].map(|leaf| Bvh::build_with_leaf(&bounds, leaf));
    Generic { v, f, bvh }
});

fn bench_generic(bencher: Bencher, which: usize, scalar: bool) {
    let g = &*G100K;
    let rays = &*PRIMARY;
    bencher.counter(ItemsCount::new(rays.len())).bench(|| {
        let mut n = 0u32;
        for r in rays {
            let pre = RayPre::new(r);
            let tri = |i: u32, t_max: f64| {
                let [a, b, c] = g.f[i as usize].map(|k| g.v[k as usize]);
                intersect_triangle(&pre, a, b, c, 0.0, t_max).map(|h| h.t)
            };
            let bvh = &g.bvh[which];
            let h = if scalar {
                bvh.closest_scalar(r, 0.0, f64::INFINITY, tri)
            } else {
                bvh.closest(r, 0.0, f64::INFINITY, tri)
            };
            n = n.wrapping_add(h.map_or(0, |h| h.0));
        }
        n
    });
}

#[divan::bench(sample_count = 5, sample_size = 1, args = [2, 4, 8])]
fn variant_100k_leaf(bencher: Bencher, leaf: usize) {
    bench_generic(
        bencher,
        [2, 4, 8].iter().position(|&l| l == leaf).unwrap(),
        false,
    );
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn variant_100k_leaf4_scalar_slab(bencher: Bencher) {
    bench_generic(bencher, 1, true);
}

/// Nanoseconds this thread has run on a CPU: unlike wall time, not inflated when other processes
/// share the cores. `CLOCK_THREAD_CPUTIME_ID`, not `/proc/thread-self/schedstat`: the kernel brings
/// schedstat's figure up to date only at scheduler ticks and switches, so read from the running
/// thread itself it lagged by up to a tick (4 ms here, 3-5% of a 1024x768 pass, and every mode's
/// figure came out on the same 4 ms steps).
fn thread_cpu_ns() -> u64 {
    cpu_ns(libc::CLOCK_THREAD_CPUTIME_ID)
}

/// Nanoseconds the whole process has run on a CPU (for a render on a one-thread pool, whose
/// worker is not the calling thread; the caller waits meanwhile).
fn process_cpu_ns() -> u64 {
    cpu_ns(libc::CLOCK_PROCESS_CPUTIME_ID)
}

/// `clock`'s reading in nanoseconds (0 if it cannot be read).
fn cpu_ns(clock: libc::clockid_t) -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the call only writes it.
    let ok = unsafe { libc::clock_gettime(clock, &mut ts) } == 0;
    if !ok {
        return 0;
    }
    u64::try_from(ts.tv_sec).unwrap_or(0) * 1_000_000_000 + u64::try_from(ts.tv_nsec).unwrap_or(0)
}

/// `ACCEL_RENDER=1m` (or `100k`): the `mesh_1m` (`mesh_100k`) suite scene rendered at
/// 1024×768 on one thread, CPU time per pixel (medians of 5, interleaved): `whitted::render`
/// (camera rays in packets where the scene is meshes), and `PixelSampler::pixel` pixel by pixel
/// in the renderer's tile order (one camera ray at a time), whose pixels must be the same.
fn render_report(which: &str) {
    use whitted::render::{PixelSampler, RenderOptions};
    let name = if which == "100k" {
        "mesh_100k"
    } else {
        "mesh_1m"
    };
    let text = bench_scenes::suite()
        .into_iter()
        .find(|b| b.name == name)
        .expect("a suite scene")
        .text;
    let mut sources = whitted::diagnostics::SourceMap::new();
    let main = sources.add("bench.pov", text);
    let eval_options = whitted::eval::EvalOptions {
        image_width: W as _,
        image_height: H as _,
        debug_to_stderr: false,
        ..Default::default()
    };
    let desc = whitted::eval::evaluate(&mut sources, main, &eval_options)
        .scene
        .expect("the suite scene evaluates");
    let scene = whitted::lower::lower(&desc, &Default::default())
        .0
        .expect("the suite scene lowers");
    let (w, h) = (W as u32, H as u32);
    let mut options = RenderOptions::new(w, h);
    options.threads = Some(1);
    let pixels = (w * h) as usize;
    let (mut batched, mut single) = (Vec::new(), Vec::new());
    let mut same = true;
    for _ in 0..5 {
        let t = process_cpu_ns();
        let image = black_box(whitted::render::render(&scene, &options));
        batched.push((process_cpu_ns() - t) as f64 / pixels as f64);
        let t = thread_cpu_ns();
        let sampler = PixelSampler::new(&scene, w, h);
        let mut out = vec![[0.0f32; 4]; pixels];
        for ty in (0..h).step_by(TILE) {
            for tx in (0..w).step_by(TILE) {
                for y in ty..(ty + TILE as u32).min(h) {
                    for x in tx..(tx + TILE as u32).min(w) {
                        out[(y * w + x) as usize] = sampler.pixel(x, y);
                    }
                }
            }
        }
        single.push((thread_cpu_ns() - t) as f64 / pixels as f64);
        same &= image.pixels == out;
    }
    for v in [&mut batched, &mut single] {
        v.sort_by(f64::total_cmp);
    }
    println!(
        "{name} 1024x768, one thread: render {:.1} ns/pixel ({:.2} M pixels/s), \
         one camera ray at a time {:.1} ns/pixel ({:.2} M pixels/s); same pixels: {same}",
        batched[2],
        1e3 / batched[2],
        single[2],
        1e3 / single[2]
    );
}

/// The median over 5 runs of CPU time per item of `f` (which handles `items` items).
fn cpu_median(items: usize, mut f: impl FnMut() -> usize) -> f64 {
    let mut v: Vec<f64> = (0..5)
        .map(|_| {
            let t = thread_cpu_ns();
            black_box(f());
            (thread_cpu_ns() - t) as f64 / items as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[2]
}

/// `ACCEL_CHECK=1`: a digest of every primary hit on the suite meshes (distance, barycentrics,
/// triangle, normal and corners, bit for bit), for checking that a change to the traversal or the
/// leaf layout finds the same hits.
fn check_report() {
    use std::hash::{DefaultHasher, Hash, Hasher};
    let rays = &*SUITE_PRIMARY;
    for (name, s) in [("suite 100k", &*SUITE100K), ("suite 1M", &*SUITE1M)] {
        let mut h = DefaultHasher::new();
        let mut hits = 0;
        for r in rays {
            if let Some(m) = s.mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY) {
                hits += 1;
                (m.t.to_bits(), m.u.to_bits(), m.v.to_bits(), m.triangle).hash(&mut h);
                for p in std::iter::once(m.normal).chain(m.corners) {
                    p.to_array().map(f64::to_bits).hash(&mut h);
                }
            } else {
                u64::MAX.hash(&mut h);
            }
        }
        let mut pres = Vec::new();
        let mut out = Vec::new();
        let mut same = true;
        for rays in [&*SUITE_TILED, &*SUITE_QUADS] {
            for (tile, singles) in rays.chunks(TILE * TILE).zip(tiled_singles(&s.mesh, rays)) {
                pres.clear();
                pres.extend(tile.iter().map(RayPre::new));
                out.resize(tile.len(), None);
                s.mesh.closest_batch(&pres, 0.0, f64::INFINITY, &mut out);
                same &= out == singles;
            }
        }
        println!(
            "{name}: {hits} hits, digest {:016x}, {:.1} B/triangle, {} nodes; batched hits {}",
            h.finish(),
            s.mesh.memory_bytes() as f64 / s.faces as f64,
            s.mesh.bvh().node_count(),
            if same { "identical" } else { "DIFFERENT" }
        );
    }
}

/// The single-ray hits of `rays` (in tiles) on `mesh`, tile by tile.
fn tiled_singles<'a>(
    mesh: &'a TriMesh,
    rays: &'a [Ray],
) -> impl Iterator<Item = Vec<Option<MeshHit>>> + 'a {
    rays.chunks(TILE * TILE).map(|tile| {
        tile.iter()
            .map(|r| mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY))
            .collect()
    })
}

/// `ACCEL_VISITS=1`: what a suite primary ray visits on average (leaves, triangles in them, the
/// blocks of four they span).
fn visits_report() {
    let rays = &*SUITE_PRIMARY;
    for (name, s) in [("suite 100k", &*SUITE100K), ("suite 1M", &*SUITE1M)] {
        let mut sum = [0u64; 3];
        for r in rays {
            let n = s.mesh.closest_visits(&RayPre::new(r), 0.0, f64::INFINITY);
            for (a, b) in sum.iter_mut().zip(n) {
                *a += u64::from(b);
            }
        }
        let per = |x: u64| x as f64 / rays.len() as f64;
        println!(
            "{name}: per primary ray {:.2} leaves, {:.2} triangles, {:.2} blocks",
            per(sum[0]),
            per(sum[1]),
            per(sum[2])
        );
    }
}

/// `ACCEL_CPU=1`: per-ray CPU times (medians of 5), for a machine shared with other jobs;
/// `ACCEL_CPU=suite` only the suite meshes' primary rays.
fn cpu_report(all: bool) {
    for (name, s) in [("suite 100k", &*SUITE100K), ("suite 1M", &*SUITE1M)] {
        for (order, rays) in [
            ("rows", &*SUITE_PRIMARY),
            ("32x32 tiles, the renderer's order", &*SUITE_TILED),
        ] {
            let p = cpu_median(rays.len(), || count_hits(&s.mesh, rays));
            println!(
                "{name}: primary {p:.1} ns/ray ({:.2} M rays/s/core), rays in {order}",
                1e3 / p
            );
        }
        // What the renderer needs: every hit in full (`MeshHit`, whose triangle id and corners
        // the hit count above lets the compiler skip), one ray at a time and batched by tile.
        let rays = &*SUITE_TILED;
        let mut out = Vec::new();
        let p = cpu_median(rays.len(), || single_hits(&s.mesh, rays, &mut out));
        println!(
            "{name}: primary {p:.1} ns/ray ({:.2} M rays/s/core), 32x32 tiles, full hits, one ray at a time",
            1e3 / p
        );
        let p = cpu_median(rays.len(), || {
            let mut n = 0usize;
            for r in rays {
                if let Some(h) = s.mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY) {
                    n += consume(&h);
                }
            }
            n
        });
        println!(
            "{name}: primary {p:.1} ns/ray ({:.2} M rays/s/core), 32x32 tiles, full hits consumed one by one",
            1e3 / p
        );
        let mut pres = Vec::new();
        let p = cpu_median(rays.len(), || {
            batch_hits(&s.mesh, rays, &mut pres, &mut out)
        });
        println!(
            "{name}: primary {p:.1} ns/ray ({:.2} M rays/s/core), 32x32 tiles, full hits, \
             batched by tile (TriMesh::closest_batch)",
            1e3 / p
        );
        let p = cpu_median(rays.len(), || {
            batch_hits(&s.mesh, &SUITE_QUADS, &mut pres, &mut out)
        });
        println!(
            "{name}: primary {p:.1} ns/ray ({:.2} M rays/s/core), 32x32 tiles, full hits, \
             batched by tile in 2x2 quads",
            1e3 / p
        );
        for batch in [64, 256] {
            let p = cpu_median(rays.len(), || {
                let mut n = 0usize;
                for chunk in SUITE_QUADS.chunks(batch) {
                    pres.clear();
                    pres.extend(chunk.iter().map(RayPre::new));
                    out.resize(chunk.len(), None);
                    s.mesh.closest_batch(&pres, 0.0, f64::INFINITY, &mut out);
                    n += out.iter().flatten().map(consume).sum::<usize>();
                }
                n
            });
            println!(
                "{name}: primary {p:.1} ns/ray ({:.2} M rays/s/core), 32x32 tiles, full hits, \
                 batches of {batch} rays in 2x2 quads, hits consumed one by one",
                1e3 / p
            );
        }
    }
    if !all {
        return;
    }
    for (name, s, shadow) in [("100k", &*S100K, &*SHADOW_100K), ("1M", &*S1M, &*SHADOW_1M)] {
        let rays = &*PRIMARY;
        let p = cpu_median(rays.len(), || count_hits(&s.mesh, rays));
        let hits: Vec<Ray> = rays
            .iter()
            .filter(|r| {
                s.mesh
                    .closest(&RayPre::new(r), 0.0, f64::INFINITY)
                    .is_some()
            })
            .copied()
            .collect();
        let ph = cpu_median(hits.len(), || count_hits(&s.mesh, &hits));
        let sh = cpu_median(shadow.len(), || {
            shadow
                .iter()
                .filter(|(r, t)| s.mesh.any(&RayPre::new(r), 1e-9, *t))
                .count()
        });
        let t = std::time::Instant::now();
        let c = thread_cpu_ns();
        black_box(Bvh::build(&s.bounds));
        let (bw, bc) = (
            t.elapsed().as_secs_f64(),
            (thread_cpu_ns() - c) as f64 * 1e-9,
        );
        println!(
            "{name}: primary {p:.0} ns/ray ({:.2} M rays/s/core), primary hitting {ph:.0} ns/ray \
             ({:.2} M/s), shadow {sh:.0} ns/ray ({:.2} M/s); build {bw:.2} s wall, {bc:.2} s on this thread",
            1e3 / p,
            1e3 / ph,
            1e3 / sh
        );
    }
}

/// `ACCEL_VARIANTS=1`: the design choices on the suite's 1M mesh and camera, CPU time per ray
/// (median of 5): leaf sizes, the four-triangle SIMD test against one at a time, and the AVX2 f32
/// slab test against the portable f32 loop and the exact f64 test.
fn variants_report() {
    let (v, f) = bench_scenes::mesh_sphere_geometry(1_000_000);
    let rays = &*SUITE_PRIMARY;
    let per_ray =
        |name: &str, ns: f64| println!("{name:<44} {ns:6.1} ns/ray  {:5.2} M rays/s", 1e3 / ns);
    for leaf in [1, 2, 3, 4, 6, 8] {
        let mesh = TriMesh::with_leaf(v.clone(), f.clone(), leaf).unwrap();
        let ns = cpu_median(rays.len(), || count_hits(&mesh, rays));
        per_ray(
            &format!(
                "leaf {leaf} ({:.1} B/tri)",
                mesh.memory_bytes() as f64 / f.len() as f64
            ),
            ns,
        );
        if leaf == 4 {
            let ns = cpu_median(rays.len(), || {
                rays.iter()
                    .filter(|r| {
                        mesh.closest_portable(&RayPre::new(r), 0.0, f64::INFINITY)
                            .is_some()
                    })
                    .count()
            });
            per_ray("leaf 4, triangles one at a time", ns);
        }
    }
    let bounds: Vec<Aabb> = f
        .iter()
        .map(|t| Aabb::from_points(t.map(|k| v[k as usize])))
        .collect();
    let bvh = Bvh::build(&bounds);
    for (name, which) in [
        ("generic BVH, AVX2 f32 slab", 0),
        ("generic BVH, portable f32 slab", 1),
        ("generic BVH, exact f64 slab", 2),
    ] {
        let mut tests = 0u64;
        let ns = cpu_median(rays.len(), || {
            let mut n = 0;
            for r in rays {
                let pre = RayPre::new(r);
                let tri = |i: u32, t_max: f64| {
                    tests += 1;
                    let [a, b, c] = f[i as usize].map(|k| v[k as usize]);
                    intersect_triangle(&pre, a, b, c, 0.0, t_max).map(|h| h.t)
                };
                let h = match which {
                    0 => bvh.closest(r, 0.0, f64::INFINITY, tri),
                    1 => bvh.closest_scalar(r, 0.0, f64::INFINITY, tri),
                    _ => bvh.closest_exact(r, 0.0, f64::INFINITY, tri),
                };
                n += h.is_some() as usize;
            }
            n
        });
        per_ray(
            &format!(
                "{name} ({:.1} tri tests/ray)",
                tests as f64 / 5.0 / rays.len() as f64
            ),
            ns,
        );
    }
}

/// `ACCEL_BUILD=1`: building the suite's 1M-triangle mesh ([`TriMesh::with_options`], the
/// renderer's path) with several build choices: CPU time on one thread (a one-thread rayon pool,
/// median of 3), wall time on all threads (median of 3), the tree's SAH cost, and the CPU time
/// per primary ray of the suite camera (median of 5), which is what the choices trade against.
fn build_report() {
    let (v, f) = bench_scenes::mesh_sphere_geometry(1_000_000);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    let rays = &*SUITE_PRIMARY;
    let default = BuildOptions::default();
    for options in [
        default,
        BuildOptions { bins: 8, ..default },
        BuildOptions {
            direct_leaves: false,
            ..default
        },
        BuildOptions {
            bins: 8,
            direct_leaves: false,
            ..default
        },
    ] {
        let make = || TriMesh::with_options(v.clone(), f.clone(), options).unwrap();
        let mut cpu: Vec<f64> = (0..3)
            .map(|_| {
                one.install(|| {
                    let c = thread_cpu_ns();
                    black_box(make());
                    (thread_cpu_ns() - c) as f64 * 1e-9
                })
            })
            .collect();
        cpu.sort_by(f64::total_cmp);
        let mut wall: Vec<f64> = (0..3)
            .map(|_| {
                let t = std::time::Instant::now();
                black_box(make());
                t.elapsed().as_secs_f64()
            })
            .collect();
        wall.sort_by(f64::total_cmp);
        let mesh = make();
        let ns = cpu_median(rays.len(), || count_hits(&mesh, rays));
        println!(
            "suite 1M build, {} bins{}: {:.3} s CPU on one thread, {:.3} s wall on {} threads; \
             SAH cost {:.2}, {} nodes, {:.1} B/triangle; primary {ns:.1} ns/ray ({:.2} M rays/s/core)",
            options.bins,
            if options.direct_leaves {
                ", direct leaves"
            } else {
                ", SAH leaves"
            },
            cpu[1],
            wall[1],
            rayon::current_num_threads(),
            mesh.bvh().sah_cost(),
            mesh.bvh().node_count(),
            mesh.memory_bytes() as f64 / mesh.len() as f64,
            1e3 / ns
        );
    }
}

/// Builds the suite's 1M-triangle mesh (the part `--toggle-collect=*cg_build*` counts).
#[inline(never)]
fn cg_build(v: &[DVec3], f: &[[u32; 3]], options: BuildOptions) -> TriMesh {
    TriMesh::with_options(v, f, options).unwrap()
}

/// Traces the suite's primary rays on `mesh` (`--toggle-collect=*cg_primary*`).
#[inline(never)]
fn cg_primary(mesh: &TriMesh, rays: &[Ray]) -> usize {
    count_hits(mesh, rays)
}

/// Makes the whole of hit `h` exist (as a caller that shades it would) without storing it.
#[inline(always)]
fn consume(h: &MeshHit) -> usize {
    let h = black_box(*h);
    (h.triangle as usize) ^ (h.t.to_bits() as usize)
}

/// The full hits of `rays` (in 32×32 tiles) on `mesh`, one closest-hit query each, into `out`
/// one tile at a time; returns how many hit.
fn single_hits(mesh: &TriMesh, rays: &[Ray], out: &mut Vec<Option<MeshHit>>) -> usize {
    let mut n = 0;
    for tile in rays.chunks(TILE * TILE) {
        out.resize(tile.len(), None);
        for (r, o) in tile.iter().zip(out.iter_mut()) {
            *o = mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY);
        }
        n += black_box(&*out).iter().filter(|h| h.is_some()).count();
    }
    n
}

/// [`single_hits`] through [`TriMesh::closest_batch`], one call per tile (as the renderer
/// would hand over a tile's camera rays).
fn batch_hits(
    mesh: &TriMesh,
    rays: &[Ray],
    pres: &mut Vec<RayPre>,
    out: &mut Vec<Option<MeshHit>>,
) -> usize {
    let mut n = 0;
    for tile in rays.chunks(TILE * TILE) {
        pres.clear();
        pres.extend(tile.iter().map(RayPre::new));
        out.resize(tile.len(), None);
        mesh.closest_batch(pres, 0.0, f64::INFINITY, out);
        n += black_box(&*out).iter().filter(|h| h.is_some()).count();
    }
    n
}

/// Traces the suite's primary rays (in tiles) through the batch API
/// (`--toggle-collect=*cg_batch*`).
#[inline(never)]
fn cg_batch(mesh: &TriMesh, rays: &[Ray]) -> usize {
    batch_hits(mesh, rays, &mut Vec::new(), &mut Vec::new())
}

/// [`cg_batch`] with each tile's rays in 2×2 quads (`--toggle-collect=*cg_batch_quads*`).
#[inline(never)]
fn cg_batch_quads(mesh: &TriMesh, rays: &[Ray]) -> usize {
    batch_hits(mesh, rays, &mut Vec::new(), &mut Vec::new())
}

/// Traces the suite's primary rays (in tiles) one at a time with full hits
/// (`--toggle-collect=*cg_single_hits*`).
#[inline(never)]
fn cg_single_hits(mesh: &TriMesh, rays: &[Ray]) -> usize {
    single_hits(mesh, rays, &mut Vec::new())
}

/// How many of `rays` hit `mesh` (one closest-hit query each).
fn count_hits(mesh: &TriMesh, rays: &[Ray]) -> usize {
    rays.iter()
        .filter(|r| mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY).is_some())
        .count()
}

/// Shadow rays from the primary hits towards the suite's light (`--toggle-collect=*cg_shadow*`).
#[inline(never)]
fn cg_shadow(mesh: &TriMesh, rays: &[(Ray, f64)]) -> usize {
    rays.iter()
        .filter(|(r, t)| mesh.any(&RayPre::new(r), 1e-9, *t))
        .count()
}

/// `ACCEL_CALLGRIND=1m` (or `100k`; build choices from `ACCEL_BINS=n` and `ACCEL_DIRECT=0|1`): one build of the suite mesh on one thread, one pass of its
/// primary rays and of shadow rays from their hits, each in its own function, for
/// `valgrind --tool=callgrind --collect-atstart=no --toggle-collect=*cg_primary*` and the like:
/// instruction counts do not change with the machine's load.
fn callgrind_run(which: &str) {
    let tris = if which == "100k" { 100_000 } else { 1_000_000 };
    let (v, f) = bench_scenes::mesh_sphere_geometry(tris);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    let env = |k: &str| std::env::var(k).ok().and_then(|s| s.parse().ok());
    let options = BuildOptions {
        bins: env("ACCEL_BINS").unwrap_or(16),
        direct_leaves: env("ACCEL_DIRECT").unwrap_or(1) != 0,
        ..BuildOptions::default()
    };
    let mesh = one.install(|| cg_build(&v, &f, options));
    let rays = &*SUITE_PRIMARY;
    let hits = cg_primary(&mesh, rays);
    let tiled = &*SUITE_TILED;
    assert_eq!(cg_single_hits(&mesh, tiled), hits);
    assert_eq!(cg_batch(&mesh, tiled), hits);
    assert_eq!(cg_batch_quads(&mesh, &SUITE_QUADS), hits);
    let light = DVec3::new(-5.0, 8.0, -6.0);
    let shadow: Vec<(Ray, f64)> = rays
        .iter()
        .filter_map(|r| {
            let h = mesh.closest(&RayPre::new(r), 0.0, f64::INFINITY)?;
            let p = r.at(h.t);
            Some((Ray::new(p, light - p), 1.0))
        })
        .collect();
    let blocked = cg_shadow(&mesh, &shadow);
    println!(
        "suite {which}: {} primary rays, {hits} hit; {} shadow rays, {blocked} blocked; SAH cost {:.2}",
        rays.len(),
        shadow.len(),
        mesh.bvh().sah_cost()
    );
}
