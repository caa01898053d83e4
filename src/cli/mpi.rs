//! Rendering across MPI ranks (`mpirun -n N whitted render ...`, cargo feature `mpi`).
//!
//! Every rank reads and evaluates the scene itself (evaluation is deterministic, so all ranks get
//! the same render scene). An animation with at least as many frames as ranks is split by frames
//! (frame k on rank k mod N); otherwise each frame's tiles are dealt out (tile k on rank k mod N).
//! A tile is rendered as a region that starts on the single-process tile grid, so it has exactly the
//! pixels (and anti-aliasing blocks) it has in a one-process render. Rank 0 gathers pixels and
//! statistics and writes every file: the output is bit-identical to a single-process render.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use mpi::traits::*;
use rayon::prelude::*;

use super::commands::{Prepared, prepare, render_options, write_image};
use super::settings::{Frame, Settings};
use crate::render::scene::GammaMode;
use crate::render::{Image, RenderOptions, render_with_stats};
use crate::stats::{Counts, Phase};

/// Tile size of the split; a multiple of the renderer's tile (and anti-aliasing block) size.
const TILE: u32 = 32;

const TAG_STATUS: i32 = 1;
const TAG_PIXELS: i32 = 2;
const TAG_COUNTS: i32 = 3;
const TAG_META: i32 = 4;

/// Whether this process was started by an MPI launcher (`mpirun`/`mpiexec`, or Slurm's `srun`),
/// in which case MPI is initialised. A plain `whitted` run never touches MPI.
pub fn launched_by_mpirun() -> bool {
    [
        "OMPI_COMM_WORLD_SIZE",
        "PMI_SIZE",
        "PMIX_RANK",
        "MPI_LOCALNRANKS",
    ]
    .iter()
    .any(|v| std::env::var_os(v).is_some())
}

/// What one rank sends to rank 0 for one frame.
struct Part {
    /// 0 = rendered; otherwise the exit code of the failure.
    status: u8,
    /// The scene's gamma mode (negative: off) and the phase times in seconds.
    meta: Vec<f64>,
    /// The pixels of the rank's tiles, in tile order, row by row inside each tile.
    pixels: Vec<f32>,
    counts: Counts,
}

/// Renders the frames across the ranks of `MPI_COMM_WORLD`.
pub fn render(s: &Settings, frames: &[Frame]) -> ExitCode {
    let Some((universe, _)) = mpi::initialize_with_threading(mpi::Threading::Funneled) else {
        eprintln!("whitted: MPI could not be initialised");
        return ExitCode::FAILURE;
    };
    let world = universe.world();
    crate::stats::set_enabled(s.stats);
    let (rank, size) = (world.rank() as usize, world.size() as usize);
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(s.threads.unwrap_or(0))
        .build()
    {
        Ok(p) => p,
        Err(e) => {
            eprintln!("whitted: cannot start worker threads: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut code = 0u8;
    if frames.len() >= size && frames.len() > 1 {
        for (k, frame) in frames.iter().enumerate() {
            let owner = k % size;
            let c = if owner == rank {
                let part = pool.install(|| whole_frame(s, frame));
                if rank == 0 {
                    finish_frame(s, frame, part)
                } else {
                    send(&world, &part);
                    part.status
                }
            } else if rank == 0 {
                let part = receive(&world, owner);
                finish_frame(s, frame, part)
            } else {
                0
            };
            code = code.max(c);
        }
    } else {
        for frame in frames {
            let c = split_frame(s, frame, &world, rank, size, &pool);
            code = code.max(c);
            if c != 0 {
                break;
            }
        }
    }
    if code == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(code)
    }
}

fn exit_code_u8(c: ExitCode) -> u8 {
    if c == ExitCode::SUCCESS {
        0
    } else if c == ExitCode::from(2) {
        2
    } else if c == ExitCode::from(super::commands::EXIT_UNSUPPORTED) {
        super::commands::EXIT_UNSUPPORTED
    } else {
        1
    }
}

/// Renders a whole frame on this rank (frame splitting).
fn whole_frame(s: &Settings, frame: &Frame) -> Part {
    match prepare(s, frame, false) {
        Ok(Prepared { scene, mut report }) => {
            let mut options = render_options(s);
            options.threads = None;
            let t = Instant::now();
            let (img, counts) = render_with_stats(&scene, &options);
            report.set(Phase::Render, t.elapsed());
            let mut meta = vec![match scene.gamma {
                GammaMode::Off => -1.0,
                GammaMode::Assumed(g) => g,
            }];
            meta.extend(report.times.iter().map(|d| d.as_secs_f64()));
            Part {
                status: 0,
                meta,
                pixels: img.pixels.iter().flatten().copied().collect(),
                counts,
            }
        }
        Err(c) => Part {
            status: exit_code_u8(c),
            meta: Vec::new(),
            pixels: Vec::new(),
            counts: Counts::default(),
        },
    }
}

/// The render region (end-exclusive) cut into tiles on the single-process grid.
fn tiles(options: &RenderOptions) -> Vec<(u32, u32, u32, u32)> {
    let (w, h) = (options.width.max(1), options.height.max(1));
    let (x0, y0, x1, y1) = options.region.unwrap_or((0, 0, w, h));
    let (x1, y1) = (x1.min(w), y1.min(h));
    let (x0, y0) = (x0.min(x1), y0.min(y1));
    let mut v = Vec::new();
    let mut y = y0;
    while y < y1 {
        let mut x = x0;
        while x < x1 {
            v.push((x, y, (x + TILE).min(x1), (y + TILE).min(y1)));
            x += TILE;
        }
        y += TILE;
    }
    v
}

/// Renders one frame with its tiles dealt out over the ranks.
fn split_frame(
    s: &Settings,
    frame: &Frame,
    world: &mpi::topology::SimpleCommunicator,
    rank: usize,
    size: usize,
    pool: &rayon::ThreadPool,
) -> u8 {
    let t0 = Instant::now();
    let prepared = prepare(s, frame, rank != 0);
    let options = render_options(s);
    let all = tiles(&options);
    let t_render = Instant::now();
    let (mine, status, counts) = match &prepared {
        Ok(p) => {
            let mine: Vec<(Image, Counts)> = pool.install(|| {
                all.par_iter()
                    .enumerate()
                    .filter(|(k, _)| k % size == rank)
                    .map(|(_, &t)| {
                        let o = RenderOptions {
                            region: Some(t),
                            threads: None,
                            ..options.clone()
                        };
                        render_with_stats(&p.scene, &o)
                    })
                    .collect()
            });
            let mut counts = Counts::default();
            for (_, c) in &mine {
                counts.merge(c);
            }
            (mine, 0, counts)
        }
        Err(c) => (Vec::new(), exit_code_u8(*c), Counts::default()),
    };
    if rank != 0 {
        let pixels = mine
            .iter()
            .flat_map(|(img, _)| img.pixels.iter().flatten().copied())
            .collect();
        send(
            world,
            &Part {
                status,
                meta: Vec::new(),
                pixels,
                counts,
            },
        );
        return status;
    }
    // Rank 0: put its own tiles and everyone else's into one image of the region.
    let (x0, y0, x1, y1) = options
        .region
        .unwrap_or((0, 0, options.width, options.height));
    let (x1, y1) = (x1.min(options.width), y1.min(options.height));
    let gamma = prepared.as_ref().map_or(GammaMode::Off, |p| p.scene.gamma);
    let mut image = Image::new(x1 - x0, y1 - y0, gamma);
    image.offset = (x0, y0);
    let mut status = status;
    let mut total = counts;
    let place = |image: &mut Image, k: usize, px: &[f32]| {
        let (tx0, ty0, tx1, ty1) = all[k];
        let tw = (tx1 - tx0) as usize;
        for (row, y) in (ty0..ty1).enumerate() {
            let dst = ((y - y0) * image.width + (tx0 - x0)) as usize;
            for i in 0..tw {
                let at = (row * tw + i) * 4;
                if let Some(p) = px.get(at..at + 4) {
                    image.pixels[dst + i] = [p[0], p[1], p[2], p[3]];
                }
            }
        }
    };
    let own: Vec<usize> = (0..all.len()).filter(|k| k % size == 0).collect();
    for (k, (img, _)) in own.iter().zip(&mine) {
        let flat: Vec<f32> = img.pixels.iter().flatten().copied().collect();
        place(&mut image, *k, &flat);
    }
    for r in 1..size {
        let part = receive(world, r);
        status = status.max(part.status);
        total.merge(&part.counts);
        let mut at = 0usize;
        for k in (0..all.len()).filter(|k| k % size == r) {
            let (tx0, ty0, tx1, ty1) = all[k];
            let n = ((tx1 - tx0) * (ty1 - ty0)) as usize * 4;
            if let Some(px) = part.pixels.get(at..at + n) {
                place(&mut image, k, px);
            }
            at += n;
        }
    }
    if status != 0 {
        return status;
    }
    let Ok(Prepared { mut report, .. }) = prepared else {
        return 1;
    };
    report.set(Phase::Render, t_render.elapsed());
    report.processes = size;
    report.pixels = u64::from(image.width) * u64::from(image.height);
    report.counts = total;
    match write_image(s, frame, image) {
        Ok(t) => report.set(Phase::Write, t),
        Err(c) => return exit_code_u8(c),
    }
    if s.stats {
        eprint!("{report}");
        eprintln!(
            "Wall time of the frame: {:.3} s",
            t0.elapsed().as_secs_f64()
        );
    }
    0
}

/// Rank 0 writes a frame rendered whole (by itself or another rank).
fn finish_frame(s: &Settings, frame: &Frame, part: Part) -> u8 {
    if part.status != 0 {
        return part.status;
    }
    let (x0, y0, x1, y1) = render_options(s)
        .region
        .unwrap_or((0, 0, s.width, s.height));
    let (x1, y1) = (x1.min(s.width), y1.min(s.height));
    let gamma = match part.meta.first() {
        Some(&g) if g >= 0.0 => GammaMode::Assumed(g),
        _ => GammaMode::Off,
    };
    let mut image = Image::new(x1 - x0, y1 - y0, gamma);
    image.offset = (x0, y0);
    for (px, chunk) in image.pixels.iter_mut().zip(part.pixels.chunks_exact(4)) {
        *px = [chunk[0], chunk[1], chunk[2], chunk[3]];
    }
    let t_write = match write_image(s, frame, image) {
        Ok(t) => t,
        Err(c) => return exit_code_u8(c),
    };
    if s.stats {
        let mut report = crate::stats::Report {
            width: s.width,
            height: s.height,
            pixels: u64::from(x1 - x0) * u64::from(y1 - y0),
            counts: part.counts,
            processes: 1,
            threads: s.threads.unwrap_or_else(rayon::current_num_threads),
            ..Default::default()
        };
        for (p, &t) in Phase::ALL.iter().zip(part.meta.iter().skip(1)) {
            report.set(*p, Duration::from_secs_f64(t.max(0.0)));
        }
        report.set(Phase::Write, t_write);
        eprintln!("frame {}:", frame.number);
        eprint!("{report}");
    }
    0
}

fn send(world: &mpi::topology::SimpleCommunicator, part: &Part) {
    let root = world.process_at_rank(0);
    root.send_with_tag(&[part.status][..], TAG_STATUS);
    root.send_with_tag(&part.meta[..], TAG_META);
    root.send_with_tag(&part.pixels[..], TAG_PIXELS);
    root.send_with_tag(&part.counts.values[..], TAG_COUNTS);
}

fn receive(world: &mpi::topology::SimpleCommunicator, from: usize) -> Part {
    let p = world.process_at_rank(from as i32);
    let (status, _) = p.receive_vec_with_tag::<u8>(TAG_STATUS);
    let (meta, _) = p.receive_vec_with_tag::<f64>(TAG_META);
    let (pixels, _) = p.receive_vec_with_tag::<f32>(TAG_PIXELS);
    let (values, _) = p.receive_vec_with_tag::<u64>(TAG_COUNTS);
    let mut counts = Counts::default();
    for (a, b) in counts.values.iter_mut().zip(values) {
        *a = b;
    }
    Part {
        status: status.first().copied().unwrap_or(1),
        meta,
        pixels,
        counts,
    }
}
