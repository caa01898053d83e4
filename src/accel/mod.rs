//! Acceleration structures: an 8-wide BVH over boxes and watertight triangle meshes with instancing.
//!
//! Independent of the renderer's types: a [`Bvh`] knows its primitives only by their [`Aabb`]s and
//! calls back into the caller to intersect them; a [`TriMesh`] is vertices plus index triples.
//!
//! * [`Bvh::build`] — binned SAH (16 bins on each axis, one per primitive for smaller nodes;
//!   nodes of up to 4 primitives become leaves directly), then collapsed into 8-wide nodes whose
//!   boxes are f32, rounded outward. The build works on its own 32-byte f32 copy of the boxes,
//!   relative to the BVH's centre and rounded outward, kept in build order so that every pass
//!   reads memory sequentially; a node's box and centroid box come from its parent's bins and
//!   partition pass. Subtrees, the binning of big nodes and the box setup run in parallel with
//!   rayon; everything that is combined across threads is a min, max or count, so the tree is
//!   the same for any thread count. A [`TriMesh`] computes triangle boxes on demand and never
//!   holds an f64 box array.
//! * [`Bvh::closest`] / [`Bvh::any`] — front-to-back closest hit with a shrinking `t_max`, and
//!   early-out any hit for shadow rays. The slab test runs in f32 on all eight children at once
//!   (AVX2 when the CPU has it, checked at run time; a portable loop with the same results
//!   otherwise). It stays conservative: the ray origin is rounded towards the near planes for
//!   entry distances and away from the far planes for exit distances, and the exit distance is
//!   widened by Ize's relative factor plus a tiny absolute term, so no box a ray really crosses
//!   is missed. Rays with extreme components (inverse direction beyond 10³⁰ or below 10⁻³⁰,
//!   origins beyond 10³⁰) take an exact f64 test on the same boxes.
//! * [`TriMesh`] — the watertight test of Woop, Benthin and Wald in f64 with a per-ray
//!   [`RayPre`], four triangles of a leaf at a time with AVX2 (bit-identical to the scalar
//!   test); hits carry `t`, barycentrics and the input triangle index. The corners are stored
//!   in leaf order, four triangles to a 288-byte structure-of-arrays block, and no leaf
//!   straddles two blocks, so a leaf's test is nine aligned loads (no index triples, no
//!   gathers).
//! * [`Instance`] — transforms for sharing one mesh between many placements.
//!
//! Node boxes are stored relative to the centre of all primitives of their BVH (with an absolute
//! padding that keeps the test conservative, see `bvh::ROBUST_FAR`): a small mesh far from the
//! world origin keeps boxes as tight as at the origin.
//!
//! # Measurements
//!
//! Machine: 2 cores shared with 10-14 other compile jobs (load average 8-13), so every figure is
//! inflated; they are CPU time of the tracing thread (Linux schedstat, median of 5) from the
//! bench binary (`cargo bench --bench accel --no-run`, then run the printed executable with
//! `ACCEL_CPU=1`, or `ACCEL_VARIANTS=1` for the design choices below), and comparisons were run
//! back to back. Scene: the suite's `mesh_1m` mesh (`bench_scenes::mesh_sphere_geometry`) from
//! the suite's camera, 1024×768 primary rays, 64% of them hit.
//!
//! | suite mesh, primary rays | 4-wide f64 slab, scalar triangles (session 2) | 8-wide f32 slab, 4 triangles at once |
//! |---|---|---|
//! | 1M  | 421 / 365 ns, 2.4-2.7 M rays/s/core | 217 / 237 ns, 4.2-4.6 M rays/s/core |
//! | 100k | 326 / 296 ns, 3.1-3.4 M rays/s/core | 204 / 177 ns, 4.9-5.7 M rays/s/core |
//!
//! Design choices (`ACCEL_VARIANTS=1`, 1M suite mesh, one run under load, ±10% noise):
//! * Slab test, through the generic closure API: AVX2 f32 8 lanes 254 ns/ray, the portable f32
//!   loop 274, the exact f64 test on the same nodes 599: f32 is kept, f64 only for extreme rays.
//! * Leaf size 1 / 2 / 3 / 4 / 6 / 8: 310 / 238 / 261 / 234 / 221 / 261 ns/ray at 112 / 69 / 61 /
//!   50 / 50 / 50 bytes per triangle; 4 is kept (one AVX2 batch, least memory among the fast).
//! * Four triangles at once 234 ns/ray against one at a time 242: the mesh needs 3.4 triangle
//!   tests per ray, so traversal (node loads: a node is 224 bytes) dominates, not triangles.
//! * A profile (`perf record`, cpu-clock) of the primary pass: 64% in traversal, 25% in the
//!   triangle test. Not done: compressed (8-bit quantised) nodes, which would halve the node
//!   bytes per visit, and pre-gathered SoA triangle packets (72 bytes per triangle, which would
//!   break the memory target).
//! * The traversal stack is not cleared on entry: session 2's zeroed 4 KiB stack per traversal
//!   cost more than the whole traversal of a scene with a handful of objects (the Whitted scene).
//!
//! Memory, 1M triangles (501k shared vertices): 50.4 bytes per triangle held by the [`TriMesh`]
//! (vertices 12, index triples 12, triangle ids 4, BVH nodes and order 22).
//!
//! SAH traversal cost (relative to one primitive test) 1 / 2 / 3, measured on the 4-wide BVH:
//! 1M primary hitting rays 494 / 490 / 510 ns; 2 is kept.
//!
//! ## Session 4: the build (issue 6, mesh_1m whole-process time)
//!
//! The machine was loaded all session (load average 7-13 on 2 cores), so the figures that count
//! are callgrind instruction counts, which the load does not change (bench binary,
//! `ACCEL_CALLGRIND=100k` or `1m`, `valgrind --tool=callgrind --collect-atstart=no
//! --toggle-collect='*cg_build*'` or `*cg_primary*` / `*cg_shadow*`; suite mesh and camera).
//! CPU times are one thread's (median of 3 or 5) and inflated by the load.
//!
//! * Before: perf samples (cpu-clock) in the SAH code were 2.3× those in closest-hit traversal
//!   within one `mesh_1m` render; in the build's phase timer 0.55 s of 1.58 s (quiet machine,
//!   2 threads). The build re-read every primitive's f64 box through an index (random access to
//!   48 MB) three times per level and computed each node's box in a pass of its own.
//! * Compact f32 build boxes in build order, child boxes from the bins: 1.2× traversal in the
//!   same profile; 1M build 0.66 s CPU on one thread (loaded).
//! * Fewer bins for small nodes, nodes of 2 made leaves without a sweep (the same tree), two
//!   sets of bins filled alternately: suite 100k build 388.6 M instructions.
//! * Leaves of up to 4 made directly instead of asking the SAH (`BuildOptions::direct_leaves`):
//!   100k build 400.6 M → 344.1 M instructions (−14%, with 32-bin arrays at the time), SAH cost
//!   19.54 → 20.61, but primary rays 980.7 M → 978.6 M instructions (1244 per ray): the SAH's
//!   extra splits of 3- and 4-triangle nodes bought nothing in an 8-wide tree. 1M: 87175 instead
//!   of 99759 nodes, 47.6 instead of 50.4 bytes per triangle. Kept.
//! * 8 bins instead of 16: build −5%, primary rays +1.7% instructions (997.2 M), SAH cost 19.70;
//!   32 bins: SAH cost 22.17 against 22.16 on the 1M mesh, slower build. 16 is kept.
//! * Final (16-bin arrays again): suite 100k build 321.6 M instructions with direct leaves,
//!   368.4 M with SAH leaves; 1M build 0.605 s CPU on one thread (loaded; `ACCEL_BUILD=1`,
//!   which also prints the 8-bin and SAH-leaf variants). The 1M build with direct leaves and
//!   32-bin arrays was 3.66 G instructions (3660 per triangle; 37% binning, most of the rest the
//!   sweeps and partitions of the ~350k binary nodes; 6.5% the serial collapse into wide nodes,
//!   which now runs over the root's subtrees in parallel).
//! * Traversal, unchanged in kind: suite 100k primary rays 978.6 M instructions (1244 per ray),
//!   shadow rays from their hits 813.0 M (1611 per ray); suite 1M primary 220 ns/ray, 4.54 M
//!   rays/s/core (loaded; `ACCEL_CPU=1`).
//! * Peak memory of `whitted render mesh_1m` (GNU time, max RSS): 202 MB → 172 MB (POV-Ray
//!   252 MB), from not holding the 48 MB f64 box array.
//! * Shadow rays on meshes now take [`TriMesh::any`] (render's `Shape::occludes`) instead of
//!   the closest hit and its refinement; the image is bit-identical.
//! * Not done (measured to matter less than their cost here, or no time): quantised nodes
//!   (traversal reads 224-byte nodes, ~12 per primary ray on the 100k mesh, 317 of the 1244
//!   instructions per ray are the AVX slab tests, ~340 the leaves, ~80 the ray setup), ray
//!   packets, pre-gathered triangle leaves, a partition pass in parallel at the root.
//!
//! ## Session 5: primary rays on the 1M mesh (issue 6)
//!
//! Load average 7-9 on the 2 cores all session, so CPU times (`ACCEL_CPU=suite`: the suite
//! meshes' primary rays, CPU time of the tracing thread, median of 5) were taken as A/B pairs of
//! saved bench binaries run back to back; instruction counts are callgrind's
//! (`ACCEL_CALLGRIND=100k`, `--toggle-collect='*cg_primary*'`). `ACCEL_CHECK=1` prints a digest of every primary hit of
//! both suite meshes (t, barycentrics, triangle, normal, corners, bit for bit): unchanged by
//! every change below, and the `mesh_1m` bench image is byte-identical to main's.
//!
//! * Start (main at dc68e5b): suite 100k 171-176 ns/ray, suite 1M 213-238 ns/ray (4.2-4.7 M
//!   rays/s/core); 1243 instructions per 100k primary ray, 1317 per 1M ray. The 1M mesh runs
//!   at a lower IPC than the 100k one (+6% instructions, +30% time): cachegrind with a 4 MiB
//!   last level (the L2 here) sees 5.3 L1 and 1.1 L2 misses per 1M primary ray in the slab and
//!   triangle loads.
//! * Triangle corners pre-gathered in leaf order, four to a 288-byte SoA block, no leaf of up to
//!   four straddling two blocks (leaves placed best-fit into the last 8 open blocks: 9% empty
//!   lanes; placing each after the previous one left 20%): the leaf test is nine aligned loads
//!   instead of an index load and nine gathers. Suite 1M 227/213 → 211/209 ns, 100k 171/175 →
//!   162/160 ns (A/B pairs). Memory: 47.6 → 102 bytes per triangle (blocks 78, ids 4, BVH
//!   nodes 20; no vertex array or index triples are kept); `whitted render mesh_1m` peak RSS
//!   160 → 232 MiB (POV-Ray 252 MiB).
//! * Peak memory of the mesh build (massif, `--pages-as-heap=no`, at 64×48; GNU time's max RSS
//!   at 1024×768, load average 5): the peak is the block fill at the end of [`TriMesh`]'s build,
//!   when the source text (38.6 MB), the description's mesh (vertices 12 MB, triples 12 MB),
//!   the BVH nodes (19.5 MB) and the new blocks (78 MB) and ids (4.3 MB) are all alive. The
//!   build no longer takes a copy of the vertices (they are borrowed), a bare mesh2 is built
//!   from the description's triples (dropped faces skipped through a list of their positions)
//!   instead of a 12.6 MB copy, the BVH order (4 MB) is freed before the blocks are made, and
//!   the leaves' new starts are found in the sorted leaf list instead of a 4 MB table: heap
//!   peak 202.7 → 160.5 MB, `whitted render mesh_1m` peak RSS 238 → 211 MB (232 → 206 MiB;
//!   27 MB of it is the process's own baseline, a one-sphere scene's). The images and the
//!   `ACCEL_CHECK=1` digests are unchanged.
//! * f32 outward rounding by bit steps instead of `next_up`/`next_down`, a hit's corners read
//!   without `array::map` (not inlined): 1243 → 1158 instructions per ray.
//! * The four-triangle test returns before the division when no lane is inside its edges (most
//!   blocks a ray reaches), and `RayPre` makes its five quotients in three divisions (SSE2
//!   pairs; the shear's S_z is the slab inverse's kz lane): 1158 → 1124 instructions.
//! * End: suite 100k 156-158 ns/ray (6.3-6.4 M rays/s/core), suite 1M 204-207 ns/ray (4.8-4.9
//!   M rays/s/core), loaded (the best of the A/B runs; later runs at load 5 scattered from 165
//!   to 209 and 214 to 264 ns); 1124 instructions per 100k primary ray, 1201 per 1M ray. The
//!   issue's 8 M on the 1M mesh is not reached.
//! * Tried and rejected: the AVX2 ray setup vectorised (origin rounding, fast-path bounds and
//!   broadcasts in SIMD from the `BoxRay`, bit-identical to `in_frame` + `prepare`): 1124 →
//!   1075 instructions, but 156-158 → 160 ns on 100k in three A/B pairs (a serial chain of
//!   permutes before the first slab test, where the scalar setup overlaps). Leaf sizes with
//!   the blocks (`ACCEL_VARIANTS=1`, suite 1M, one loaded run): 1 / 2 / 3 / 4 / 6 / 8 →
//!   271 / 251 / 236 / 205 / 232 / 231 ns at 160 / 117 / 115 / 102 / 108 / 105 bytes per
//!   triangle: 4 stays.
//! * Not done, with the estimate that decided it: quantised (8-bit, parent-relative) nodes.
//!   A visited node costs ~45 instructions now (slab test plus traversal); decoding six planes
//!   (zero-extend, convert, multiply-add each) adds ~18, about +200 per ray (+19%), against
//!   the memory stall they could remove: the 1M mesh's whole penalty over the 100k mesh is
//!   ~50 ns/ray, nodes part of it, and a 96- or 128-byte node still spans two cache lines.
//!   Embree and CWBVH quantise for footprint and bandwidth; here the traversal is mostly
//!   instruction-bound. Also not done: ray packets (the renderer traces single rays), a
//!   cheaper ordered traversal (octant-presorted children instead of the insertion sort).
//!
//! ## Session 6: primary rays (issue 6)
//!
//! Load average 3-10 on the 2 cores; CPU times are A/B pairs of saved bench binaries run back
//! to back (`ACCEL_CPU=suite`), instruction counts callgrind's as in session 5. The
//! `ACCEL_CHECK=1` digests (100k `a3d2c77dd9989751`, 1M `96fe341820c6011b`) and the
//! `mesh_1m` bench image are unchanged.
//!
//! * A profile (`perf record -e cpu-clock`) of the start: in the traversal function, 54% of
//!   the samples in the node test, 24% in the leaves, 11% in ordering and pushing children,
//!   6% in the ray setup; the hottest instructions are the first uses of a node's planes and
//!   of a child reference (a chain of dependent loads and tests, not throughput).
//! * The fused slab test (`bvh::Fused`: one FMA per plane, the far planes' widening folded into
//!   their own inverse, max/min in pairs): a node's chain is load, FMA, two max or min, compare,
//!   instead of load, subtract, multiply, three max or min, multiply, add, min, compare. Suite
//!   100k 157-159 → 134-140 ns/ray, 1M 203-208 → 178-180 ns/ray (two A/B pairs at load 9:
//!   7.2-7.5 and 5.5-5.6 M rays/s/core), although instructions rose from 1124 to 1181 per 100k
//!   ray and from 1201 to 1248 per 1M ray (the setup of 12 per-ray vectors). A first version
//!   whose per-ray constants were rounded with `f32_up`/`next_up` (branches) cost 1339 per
//!   100k ray and was slower than the start; the constants are now pushed outward by a relative
//!   2⁻²² before a plain rounding (no branch). Rays with a zero direction component keep the
//!   subtract-and-multiply test (an FMA would make ∞ − ∞ there).
//! * `ACCEL_VISITS=1`: a suite primary ray visits 1.19 leaves (100k) / 1.16 (1M), 4.1 triangles,
//!   1.2 blocks of four. So a conservative f32 prefilter of a leaf's triangles could save at
//!   most about one four-lane f64 block test (~60 instructions, ~5%) per ray: not the largest
//!   gain left, and not built. What is left is the chain of node loads: the 1M mesh's
//!   ~45 ns/ray over the 100k mesh are about one last-level miss per ray, close to the
//!   compulsory traffic (each pixel sees about one new triangle: ~0.7 cache lines of blocks
//!   and ~0.2 of nodes per ray), so smaller nodes and blocks (quantised nodes, f32 blocks with
//!   the exact test on f64 data only for survivors) are what could still pay on the 1M mesh.
//!
//! ## Session 7: primary rays and the build (issue 6)
//!
//! Load average 4-10 on the 2 cores all session (four helpers building), so the figures that
//! count are callgrind's (a small stand-alone harness over this module, the suite meshes and
//! camera, `--toggle-collect` on the primary pass or the build). The `ACCEL_CHECK=1` digests
//! (100k `a3d2c77dd9989751`, 1M `96fe341820c6011b`) and the `mesh_1m` and `mesh_100k` bench
//! images are unchanged.
//!
//! * A ray traced twice in a row (the second time from a warm cache) costs 127 ns (100k) and
//!   ~145 ns (1M) against 132 and 167 ns cold: even on the 1M mesh most of the time is
//!   instructions and branch mispredictions (callgrind's model: 7 a ray, most in the
//!   leaf / one-child / two-child decisions of the traversal), not cache misses. Prefetching
//!   the children pushed on the stack (nodes and triangle blocks) made no difference.
//! * Rays the fused test takes skip the f32 origin rounding of the other tests
//!   (`BoxRay::in_frame_fused`): 1182 → 1061 instructions per 100k ray.
//! * The fused traversal is compiled once per ray octant (`Fused<OCT>`: the near and far
//!   planes at fixed offsets, no per-ray plane indices to load) and, where the CPU has
//!   AVX-512F/VL, with 32 vector registers (the same 256-bit operations, so the same results;
//!   the 12 per-ray vectors no longer spill); the CPU features are detected once; node loads
//!   skip the bounds check. 1M: 1249 → 1031 instructions per primary ray, 100k 1182 → 976.
//! * CPU time (loaded, best of two A/B pairs of bench binaries, `ACCEL_CPU=suite`): 100k
//!   137.5 → 127.7 ns/ray (7.8 M rays/s/core), 1M 178.8 → 166.5 ns/ray (6.0 M); in the
//!   renderer's order (32×32 tiles, now also printed) 124.7 and 161.3 ns (8.0 and 6.2 M).
//! * Build (1M suite mesh, one thread): 4.05 → 3.80 G instructions (the partition reads the
//!   split axis from a lane compare instead of a match per primitive, bin lookups without
//!   bounds checks); the serial tail of [`TriMesh`]'s build (block fill, moving the leaves,
//!   sorting them) runs in parallel. Tried: bin arrays sized to the node's bin count (0.2%).
//!   In the renderer, `MeshAccel::from_triples` looked up every triangle through a binary
//!   search over the dropped faces (the suite sphere's poles drop 2000): about 400 M of the
//!   whole process's 8.1 G instructions, now a block table.
//! * Left: the 1M mesh is at 6 M rays/s/core, not 8. Per ray: ~7 node visits of ~35
//!   instructions, 1.2 leaf blocks of ~90, ~200 of setup (`RayPre`, framing, fused
//!   constants) and the hit; what would still pay is fewer mispredicted branches (the
//!   traversal's child-count cases) and a cheaper setup.
//!
//! ## Session 8: primary rays on the 1M mesh (issue 6)
//!
//! Load average 4-8 on the 2 cores all session and no hardware counters in the VM (`perf stat`
//! reports cycles, instructions and branch misses as not supported), so the figures are
//! callgrind's instructions and its branch-predictor model (`--branch-sim=yes`), and CPU times
//! of A/B binaries run back to back (the minimum of 15 passes of a small stand-alone harness
//! over this module, the suite 1M mesh and camera, rays in 32×32 tiles; the minimum is what
//! the load inflates least). The `ACCEL_CHECK=1` digests (100k `a3d2c77dd9989751`, 1M
//! `96fe341820c6011b`) and the `mesh_1m` and `mesh_100k` bench images are unchanged.
//!
//! * Start: 811 M instructions for the 786k suite primary rays (1031 a ray), 4.09 M
//!   mispredicted branches in callgrind's model (5.2 a ray): 0.8 on whether the next child is
//!   a leaf, 0.7 on one hit child or more, 0.7 on any hit child, 0.35 on `f32_up`'s rounding
//!   test in [`Bvh`]'s `box_t_max` (a coin toss for the predictor at every hit), 0.6 on pops,
//!   0.4 in the insertion sort and 0.6 in the leaves. Harness: 154-155 ns a ray.
//! * `box_t_max` rounds up by a factor instead of a test (at most a few f32 steps above the
//!   exact upward rounding, property-tested): 801 M, 3.69 M mispredicts, 144-147 ns. The
//!   largest gain of the session, for 1% of the instructions: the random branches cost more
//!   than the model's count suggests.
//! * The first three children of a node with three or more ordered by selects (a stable
//!   bubble sort), and a leaf block without exact lanes takes its nearest hit lane without the
//!   per-lane loop: 800 M, 3.32 M mispredicts, about 142 ns.
//! * Inner child references hold the node's offset in 8-byte units (index × 28): the node
//!   address is one scaled load, no multiply by 224 on the chain from a child reference to
//!   the next node's planes: 794 M, 1-3% faster.
//! * The fused traversal starts from a lean `FusedFrame` (framed origin, inverse, octant)
//!   instead of a `FrameRay` with plane indices and zeroed f32 fields: 780 M (991 a ray in
//!   tiles, 995 in rows in the bench's `ACCEL_CALLGRIND=1m`); no time change measurable.
//! * Tried and dropped: the two- and three-child cases merged into one select sort with an
//!   infinitely far stand-in (838 M, more mispredicts: the selects on pairs and the stack
//!   writes compiled worse); a leaf taken without its early-out branch and its hit by selects
//!   (805-828 M, more mispredicts: LLVM turned the selects on the hit back into branches);
//!   Morton order inside the 32×32 tiles (within the noise in the harness, so the renderer's
//!   order stays).
//! * What is left: the traversal is one chain of dependent loads and tests (load, FMA, two
//!   max or min, compare, mask, bit scan, next load: about 30 cycles a node, ~6.9 nodes a
//!   ray), plus about 4 mispredicted branches a ray that are the tree's shape (leaf or not,
//!   how many children). Single-ray code has little left to give; hiding the chain needs
//!   several rays in flight at once (packets, or two interleaved traversals, each ray's
//!   result the single-ray one), which needs the renderer to hand its primary rays over in
//!   batches.
//!
//! ## Session 9: a batch API for primary rays (issue 6)
//!
//! Load average 5-9 on the 2 cores all session; CPU times are the minimum of 9 passes of a
//! stand-alone harness over this module (suite meshes and camera, rays in 32×32 tiles, one
//! thread) or the bench's `ACCEL_CPU=suite` medians; instruction counts and mispredicts are
//! callgrind's (`--branch-sim=yes`, which models a predictor with global history).
//!
//! * [`TriMesh::closest_batch`] answers a slice of rays (the renderer's tile of camera rays):
//!   rays the fused test takes were sorted into octants (128 at a time) and traversed two at a
//!   time, one step of each in turn (replaced by packets in session 10), each ray's steps, leaf visits and hit
//!   exactly those of [`TriMesh::closest`] (`tests/accel_props.rs` checks this on soups and
//!   on grids where rays tie between triangles, with the other rays mixed in; `ACCEL_CHECK=1`
//!   on all suite rays). The others take the single-ray path. A batch's hits are turned into
//!   [`MeshHit`]s after its traversals, so their triangle-id loads overlap.
//! * What it gains is small. Full hits in tiles (what the renderer needs), 1M suite mesh:
//!   158-163 ns a ray one at a time, 154-161 batched; 100k 127 and 120 (harness, loaded).
//!   The bench's long-standing figure counts hits only (`count_hits`), which lets the
//!   compiler drop most of [`MeshHit`]'s construction (the triangle id is a load from a 4 MB
//!   array): 137-145 ns on the same runs. So the 8 M rays/s/core (125 ns) is not
//!   reached by either measure.
//! * Why interleaving gives little: the two rays' branches share the predictor's history,
//!   so each predicts worse (callgrind: 2.4 → 4.1 M mispredicted branches on the 100k suite
//!   rays, 803 against 759 M instructions), and a mispredicted branch of one ray also
//!   discards the other's work issued after it. Tried: four lanes (state in arrays indexed by
//!   lane: slower, the chain from a node's test to the next node's address went through a
//!   store and a load; the two-lane version keeps each lane in locals); one lane through the
//!   batch machinery (no gain: the interleaving is what gains); the one- and two-child cases
//!   of a node without a branch on which (selects and an unconditional stack write:
//!   +8% instructions and slower single rays, as in session 8); the single-ray loop written
//!   as `closest_step` in a loop (+1.6% instructions, +9% mispredicts, so `closest_impl`
//!   keeps its own loop).
//! * Left: the renderer does not call the batch yet (its tile loop traces each camera ray
//!   through `Tracer::trace_primary_with`, which finds the closest hit over all top-level
//!   objects; a batched primary hit needs that query batched for the scene, with the same
//!   order of objects and ties, in integrator/trace.rs); packets that share one node walk
//!   (fewer branches per ray, but each ray must see its leaves in its own single-ray order,
//!   or ties would resolve differently).
//!
//! ## Session 10: packets of four for the batch API (issue 6)
//!
//! Load average 7-9 on the 2 cores all session (a library build took 6-7 minutes), so the
//! figures are the bench's `ACCEL_CPU=suite` medians, as A/B runs of saved bench binaries back
//! to back, and callgrind's instructions (`ACCEL_CALLGRIND=100k`).
//!
//! * [`TriMesh::closest_batch`] now traces packets of four rays of one octant that share one
//!   walk of the tree (`bvh::stream`): one node test for the four (the planes loaded once,
//!   each ray's own fused slab test and bound), one decision per node, a child visited
//!   nearest first by the least entry distance when some ray enters it before its closest hit
//!   so far; each ray keeps its own closest distance and its own leaf tests. A ray's closest
//!   distance is the single-ray one whatever the order of leaves; which triangle is reported
//!   when two share that distance depends on the order, so a leaf is tested with the bound just
//!   above the ray's closest distance so far, and a ray that meets an equal distance is traced
//!   again alone (`tests/accel_props.rs`' batch test fails when that second trace is left
//!   out, so its grids do produce such ties; `ACCEL_CHECK=1` finds every suite hit equal).
//! * Counted on the suite rays in tiles: 6.8 node visits per packet (1.7 a ray, against 6.9
//!   for a ray alone) with 3.7 of the 4 rays active at a node, 1.8 leaf visits per packet with
//!   2.6 rays each (1.18 leaf tests a ray, as alone), 4.9 pops per packet. So the rays of a
//!   packet are coherent and the walk is shared well; but a packet's node costs about four
//!   single-ray node tests' instructions, so the instruction count falls little (100k batched
//!   primary rays with full hits 800.5 M → 743.8 M; one at a time 759.9 M) and the gain is in
//!   the branches and the chain: suite 1M, full hits in 32×32 tiles, batched 162-188 →
//!   139-153 ns a ray (6.5-7.2 M rays/s/core), one ray at a time 162-172.
//! * 2×2 quads instead of 1×4 strips of a tile's row order: no difference measurable.
//! * The "full hits" figure's ~20 ns a ray over the hit count is mostly the bench's storing
//!   of 136-byte hits into a tile-sized array (139 KB, beyond L1): hits made whole one by one
//!   (`black_box`, not stored) cost 145-148 ns one ray at a time, batched 141-143 ns (batches
//!   of 64 or 256 rays); not the construction of the hit record itself.
//! * Left: the renderer does not call the batch (see session 9); 125 ns a ray (8 M) is not
//!   reached. Next: with AVX-512, two rays per 512-bit vector in the packet's node test (the
//!   planes broadcast to both halves, the hit masks straight from a mask register) would
//!   halve its instructions; the per-ray setup (`RayPre`, framing, the fused constants, ~200
//!   instructions) is now a large part of what is left.
//! * Found at the end of the session: the bench's CPU clock read `/proc/thread-self/schedstat`,
//!   which the kernel brings up to date only at ticks and switches, so every `ACCEL_CPU` figure
//!   above and in earlier sessions sits on 4 ms steps (3-5% of a pass). It now reads
//!   `CLOCK_THREAD_CPUTIME_ID`; on the quiet machine at the end, 1M full hits in tiles: 162-163 ns
//!   one ray at a time (6.1 M), 133-141 batched (7.1-7.5 M); 100k 130-131 and 105-106 ns.

mod aabb;
mod build;
mod bvh;
mod instance;
mod mesh;
mod triangle;

pub use aabb::{Aabb, Ray};
pub use build::BuildOptions;
pub use bvh::Bvh;
pub(crate) use bvh::{AnyLeaf, BoxRay, ClosestLeaf};
pub use instance::Instance;
pub use mesh::{MeshError, MeshHit, TriMesh};
pub use triangle::{RayPre, TriHit, hits_triangle, intersect_triangle};
