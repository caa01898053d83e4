//! POV-Ray 3.7's lattice noise, vector noise, Perlin solid noise and turbulence, bit for bit.
//!
//! Everything here reproduces `source/backend/texture/texture.cpp` of POV-Ray 3.7.0.10 so that
//! noise-based patterns (bozo, granite, agate, turbulence warps, ...) give the same numbers as
//! POV-Ray: the same tables built by the same generator, the same lattice offsets and the same order
//! of floating-point operations. Tables are built once, on first use.

use std::sync::OnceLock;

use glam::DVec3;

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1.0e-10;
/// Lattice offset POV-Ray subtracts before masking to the 4096-periodic grid ("ridiculously large
/// scaling values").
const MIN_LATTICE: i32 = -10000;
/// POV-Ray's `TWO_M_PI` (its literal rounds to exactly τ).
pub const TWO_M_PI: f64 = std::f64::consts::TAU;

/// The 267 gradient/offset values of POV-Ray's `RTable`. These numeric constants are part of the
/// definition of POV-Ray's noise function: they are POV-Ray's table values, entered as data because
/// identical output is impossible without them. POV-Ray interleaves each value with half of it.
#[rustfmt::skip]
const RTABLE_VALUES: [f64; 267] = [
    -1.0, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593, 0.432334, 0.103685,
    0.590539, 0.0286412, 0.46981, -0.84622, -0.0734112, -0.304097, -0.40206, -0.210132,
    -0.919127, 0.652033, -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195, 0.899474, 0.490623,
    0.221729, -0.400381, -0.853727, -0.932586, 0.659113, 0.961303, 0.325948, -0.750851,
    0.842466, 0.734401, -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408, -0.90396, -0.686549,
    -0.785214, 0.488548, 0.0246433, 0.142473, -0.602136, 0.375845, -0.00779736, 0.498955,
    -0.268147, 0.856382, -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388, -0.767971, -0.314748,
    0.824308, -0.342092, 0.721431, -0.24004, -0.63653, 0.553277, 0.376272, 0.158984,
    -0.452659, 0.396323, -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516, -0.697139, 0.742702,
    -0.900786, 0.471489, -0.133532, 0.119127, -0.889769, -0.23183, -0.669673, -0.046891,
    -0.803433, -0.966735, 0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908, 0.480797, 0.535668,
    -0.250172, -0.83093, -0.653773, -0.443809, 0.119982, -0.897642, 0.89453, 0.165789,
    0.633875, -0.886839, 0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469, -0.598779, 0.929656,
    -0.170794, -0.537163, 0.312581, 0.959442, 0.722652, 0.499931, 0.175616, -0.534874,
    -0.685115, 0.444999, 0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184, -0.33138, -0.629206,
    0.0606546, 0.722866, -0.0979477, 0.821561, 0.0931258, -0.972808, 0.0318151, -0.867033,
    -0.387228, 0.280995, -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132, 0.581079, 0.209461,
    -0.317433, -0.284993, 0.181323, 0.341634, 0.804959, -0.229572, -0.758907, -0.336721,
    0.605463, -0.991272, -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686, 0.439078, 0.66128,
    0.694514, 0.0565042, 0.54342, -0.438804, -0.0228428, -0.687068, 0.857267, 0.301991,
    -0.494255, -0.941039, 0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444, -0.848112, 0.724697,
    0.473503, 0.998749, 0.174701, 0.559625, -0.029099, -0.337392, -0.958129, -0.659785,
    0.236042, -0.246937, 0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
];

/// POV-Ray's classic `rand()` step (`next = next * 1812433253 + 12345` in 32-bit arithmetic) and the
/// 15-bit value POV-Ray takes from it (`(next >> 16) & 0x7FFF`).
fn lcg15(state: &mut i32) -> i32 {
    *state = state.wrapping_mul(1812433253).wrapping_add(12345);
    (*state >> 16) & 0x7FFF
}

/// The noise tables, built exactly as POV-Ray's `Initialize_Noise` builds them.
struct Tables {
    /// 4096-entry permutation of 0..4095, duplicated to 8192 entries so indices need no mask.
    hash: [u16; 8192],
    /// [`noise`]'s four `RTable` terms for each masked hash `k` (its `m = 2k`): the constant
    /// `r[m+1]` and the factors of x, y and z, `r[m+2]`, `r[m+4]`, `r[m+6]`, side by side (one
    /// 32-byte row instead of four strided reads).
    ntab: Box<[[f64; 4]; 256]>,
    /// [`dnoise`]'s terms for each masked hash `k`, transposed: `dtab[k][term][c]` is term `term`
    /// (constant, x, y, z as in `ntab`) of component `c`, which starts 8 entries after component
    /// `c - 1`; lane 3 is zero. One corner's three components are then lanes of one vector.
    dtab: Box<[[[f64; 4]; 4]; 256]>,
    /// Solid noise (generator 3) permutation, 2·(2048+1) entries.
    perm: Vec<i32>,
    /// Solid noise unit gradients, 2·(2048+1) entries.
    grad: Vec<DVec3>,
}

const SOLID_ENTRIES: usize = 2048;
const ROLLOVER: f64 = 10000000.023157213;

fn tables() -> &'static Tables {
    static TABLES: OnceLock<Tables> = OnceLock::new();
    TABLES.get_or_init(build_tables)
}

fn build_tables() -> Tables {
    // Hash table: Fisher-Yates-like swaps from the top, driven by the LCG seeded with 0.
    let mut hash = [0u16; 8192];
    for (i, h) in hash.iter_mut().enumerate().take(4096) {
        *h = i as u16;
    }
    let mut state = 0i32;
    for i in (0..4096usize).rev() {
        let j = (lcg15(&mut state) % 4096) as usize;
        hash.swap(i, j);
    }
    for i in 0..4096 {
        hash[4096 + i] = hash[i];
    }

    // `RTable`: value `v_i` at `2i`, `v_i / 2` at `2i + 1`.
    let mut rtable = [0.0; 534];
    for (i, v) in RTABLE_VALUES.iter().enumerate() {
        rtable[2 * i] = *v;
        rtable[2 * i + 1] = *v * 0.5;
    }
    let mut ntab = Box::new([[0.0; 4]; 256]);
    let mut dtab = Box::new([[[0.0; 4]; 4]; 256]);
    for k in 0..256 {
        let m = 2 * k;
        for (term, offset) in [1, 2, 4, 6].into_iter().enumerate() {
            ntab[k][term] = rtable[m + offset];
            for c in 0..3 {
                dtab[k][term][c] = rtable[m + 8 * c + offset];
            }
        }
    }

    // Solid noise: gradients uniformly on the unit sphere by rejection, then a permutation.
    let n = SOLID_ENTRIES;
    let mut grad = vec![DVec3::ZERO; 2 * (n + 1)];
    let mut perm = vec![0i32; 2 * (n + 1)];
    let mut state = 1i32;
    for g in grad.iter_mut().take(n) {
        let v = loop {
            let mut c = [0.0f64; 3];
            for cj in &mut c {
                *cj = ((lcg15(&mut state) % (n as i32 * 2)) - n as i32) as f64 / n as f64;
            }
            let v = DVec3::from_array(c);
            let s = v.x * v.x + v.y * v.y + v.z * v.z;
            if (1.0e-5..=1.0).contains(&s) {
                break v * (1.0 / s.sqrt());
            }
        };
        *g = v;
    }
    for (i, p) in perm.iter_mut().enumerate().take(n) {
        *p = i as i32;
    }
    // POV-Ray starts at index n (still 0 in its zero-initialised static array) and steps by 2.
    let mut i = n;
    while i > 0 {
        let k = perm[i];
        let j = (lcg15(&mut state) % n as i32) as usize;
        perm[i] = perm[j];
        perm[j] = k;
        i -= 2;
    }
    // Duplicate in sequence (later copies read entries written by earlier ones, as in POV-Ray).
    for i in 0..n + 2 {
        perm[n + i] = perm[i];
        grad[n + i] = grad[i];
    }
    Tables {
        hash,
        ntab,
        dtab,
        perm,
        grad,
    }
}

/// One axis of the lattice setup: the 12-bit cell index and the offset inside the cell.
#[inline]
fn lattice(x: f64) -> (usize, f64) {
    // POV-Ray's "JB fix": truncate towards zero, stepping down for negative coordinates.
    let tmp = if x >= 0.0 {
        x as i32
    } else {
        (x - (1.0 - EPSILON)) as i32
    };
    (
        ((tmp.wrapping_sub(MIN_LATTICE)) & 0xFFF) as usize,
        x - tmp as f64,
    )
}

#[inline]
fn scurve(a: f64) -> f64 {
    a * a * (3.0 - 2.0 * a)
}

impl Tables {
    #[inline(always)]
    fn hash2d(&self, a: usize, b: usize) -> usize {
        // `a <= 4096` and `b <= 4096` (12-bit cells and their successors): the masks change no
        // index and let the compiler drop the bounds checks.
        self.hash[(self.hash[a & 0x1FFF] as usize ^ b) & 0x1FFF] as usize
    }
    /// The masked hash `k` of a corner: its `RTable` terms start at `m = 2k`.
    #[inline(always)]
    fn rkey(&self, a: usize, b: usize) -> usize {
        (self.hash[(a ^ b) & 0x1FFF] & 0xFF) as usize
    }
}

/// The lattice cell around a point as [`noise`] and [`dnoise`] see it: per corner, in POV-Ray's
/// order of summation for `noise`, the masked hash, the weight and the offsets from the corner.
#[inline(always)]
fn cell(t: &Tables, p: DVec3) -> [(usize, f64, f64, f64, f64); 8] {
    let (ix, x_ix) = lattice(p.x);
    let (iy, y_iy) = lattice(p.y);
    let (iz, z_iz) = lattice(p.z);
    let (x_jx, y_jy, z_jz) = (x_ix - 1.0, y_iy - 1.0, z_iz - 1.0);
    let (sx, sy, sz) = (scurve(x_ix), scurve(y_iy), scurve(z_iz));
    let (tx, ty, tz) = (1.0 - sx, 1.0 - sy, 1.0 - sz);
    let txty = tx * ty;
    let sxty = sx * ty;
    let txsy = tx * sy;
    let sxsy = sx * sy;
    let ixiy = t.hash2d(ix, iy);
    let jxiy = t.hash2d(ix + 1, iy);
    let ixjy = t.hash2d(ix, iy + 1);
    let jxjy = t.hash2d(ix + 1, iy + 1);
    [
        (t.rkey(ixiy, iz), txty * tz, x_ix, y_iy, z_iz),
        (t.rkey(jxiy, iz), sxty * tz, x_jx, y_iy, z_iz),
        (t.rkey(ixjy, iz), txsy * tz, x_ix, y_jy, z_iz),
        (t.rkey(jxjy, iz), sxsy * tz, x_jx, y_jy, z_iz),
        (t.rkey(ixiy, iz + 1), txty * sz, x_ix, y_iy, z_jz),
        (t.rkey(jxiy, iz + 1), sxty * sz, x_jx, y_iy, z_jz),
        (t.rkey(ixjy, iz + 1), txsy * sz, x_ix, y_jy, z_jz),
        (t.rkey(jxjy, iz + 1), sxsy * sz, x_jx, y_jy, z_jz),
    ]
}

/// POV-Ray's `Noise(p, noise_generator)`: a value in [0, 1]. Generators: 1 original, 2 range-corrected
/// (POV-Ray's default), 3 Perlin's solid noise.
pub fn noise(p: DVec3, noise_generator: u32) -> f64 {
    if noise_generator == 3 {
        // POV-Ray's bias correction for the solid noise.
        let sum = 0.5 * (1.59 * solid_noise(p) + 0.985);
        return sum.clamp(0.0, 1.0);
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2.
        return unsafe { lattice_noise_avx2(p, noise_generator) };
    }
    lattice_noise(p, noise_generator)
}

/// [`lattice_noise`] compiled for AVX2 (three-operand instructions: fewer register copies).
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn lattice_noise_avx2(p: DVec3, noise_generator: u32) -> f64 {
    lattice_noise(p, noise_generator)
}

/// [`noise`] for generators 1 and 2.
#[inline(always)]
fn lattice_noise(p: DVec3, noise_generator: u32) -> f64 {
    let t = tables();
    let corners = cell(t, p);
    // (Four corners to a register in AVX2 lanes, their rows transposed, cost more: 6.5 M
    // instructions in `textured` at 240x180 against 8.2 M, but 2% more for the whole process.)
    let mut sum = corner_sum(t, &corners);

    if noise_generator == 2 {
        // POV-Ray maps the measured range [-1.05242, 0.988997] onto [0, 1].
        sum += 1.05242;
        sum *= 0.48985582;
    } else {
        sum += 0.5;
    }
    sum.clamp(0.0, 1.0)
}

/// [`noise`]'s sum over the corners: each adds `s·(r[m+1] + r[m+2]·x + r[m+4]·y + r[m+6]·z)`,
/// in POV-Ray's order.
#[inline(always)]
fn corner_sum(t: &Tables, corners: &[(usize, f64, f64, f64, f64); 8]) -> f64 {
    let term = |&(k, s, x, y, z): &(usize, f64, f64, f64, f64)| {
        let e = &t.ntab[k];
        s * (e[0] + e[1] * x + e[2] * y + e[3] * z)
    };
    let mut sum = term(&corners[0]);
    for c in &corners[1..] {
        sum += term(c);
    }
    sum
}

/// POV-Ray's `DNoise(p)`: vector-valued lattice noise (components roughly in [-1, 1]). The same for
/// every noise generator (POV-Ray's vector noise has no generator choice).
///
/// The three components of a corner are computed side by side as lanes (the same operations in
/// the same order per component, so the same bits). What we measured (callgrind, the `textured`
/// bench scene at 1024x768, one thread): the scalar form with its per-component `RTable` reads
/// took 545 instructions a call and 20% of the whole process.
pub fn dnoise(p: DVec3) -> DVec3 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2.
        return unsafe { dnoise_avx2(p) };
    }
    dnoise_lanes(p)
}

/// [`dnoise_lanes`] with a corner's three components in the lanes of one AVX2 register (LLVM
/// keeps the portable form's lanes scalar).
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn dnoise_avx2(p: DVec3) -> DVec3 {
    use std::arch::x86_64::*;
    let t = tables();
    let c = cell(t, p);
    let lanes = |(k, s, x, y, z): (usize, f64, f64, f64, f64)| {
        let e = &t.dtab[k];
        // SAFETY: AVX2 is enabled here; each row is four f64.
        unsafe {
            let row = |i: usize| _mm256_loadu_pd(e[i].as_ptr());
            let v = _mm256_add_pd(row(0), _mm256_mul_pd(row(1), _mm256_set1_pd(x)));
            let v = _mm256_add_pd(v, _mm256_mul_pd(row(2), _mm256_set1_pd(y)));
            let v = _mm256_add_pd(v, _mm256_mul_pd(row(3), _mm256_set1_pd(z)));
            _mm256_mul_pd(_mm256_set1_pd(s), v)
        }
    };
    let mut r = lanes(c[0]);
    for i in [1, 3, 2, 6, 7, 5, 4] {
        r = _mm256_add_pd(r, lanes(c[i]));
    }
    let mut out = [0.0f64; 4];
    // SAFETY: `out` holds four f64.
    unsafe { _mm256_storeu_pd(out.as_mut_ptr(), r) };
    DVec3::new(out[0], out[1], out[2])
}

#[inline(always)]
fn dnoise_lanes(p: DVec3) -> DVec3 {
    let t = tables();
    let c = cell(t, p);
    // POV-Ray's order of the corners for the vector noise (the order of the additions matters for
    // the last bit): around the bottom face, then back around the top one.
    let corners = [c[0], c[1], c[3], c[2], c[6], c[7], c[5], c[4]];
    let lanes = |(k, s, x, y, z): (usize, f64, f64, f64, f64)| -> [f64; 4] {
        let e = &t.dtab[k];
        std::array::from_fn(|i| s * (e[0][i] + e[1][i] * x + e[2][i] * y + e[3][i] * z))
    };
    // The first corner's terms are the sums' start (not `0 + v`: that would turn -0 into +0).
    let mut r = lanes(corners[0]);
    for &corner in &corners[1..] {
        let v = lanes(corner);
        for (ri, vi) in r.iter_mut().zip(v) {
            *ri += vi;
        }
    }
    DVec3::new(r[0], r[1], r[2])
}

#[inline]
fn setup_solid(v: f64) -> (usize, usize, f64, f64) {
    let t = v + ROLLOVER;
    let it = t.floor() as i32;
    let b0 = (it & (SOLID_ENTRIES as i32 - 1)) as usize;
    let b1 = (b0 + 1) & (SOLID_ENTRIES - 1);
    let r0 = t - it as f64;
    (b0, b1, r0, r0 - 1.0)
}

#[inline]
fn lerp(t: f64, a: f64, b: f64) -> f64 {
    a + t * (b - a)
}

/// Perlin's gradient ("solid") noise as POV-Ray implements it for `noise_generator 3`, in about [-1, 1].
fn solid_noise(p: DVec3) -> f64 {
    let t = tables();
    let (bx0, bx1, rx0, rx1) = setup_solid(p.x);
    let (by0, by1, ry0, ry1) = setup_solid(p.y);
    let (bz0, bz1, rz0, rz1) = setup_solid(p.z);
    let i = t.perm[bx0] as usize;
    let j = t.perm[bx1] as usize;
    let b00 = t.perm[i + by0] as usize;
    let b10 = t.perm[j + by0] as usize;
    let b01 = t.perm[i + by1] as usize;
    let b11 = t.perm[j + by1] as usize;
    let sx = scurve(rx0);
    let sy = scurve(ry0);
    let sz = scurve(rz0);
    let at = |g: DVec3, rx: f64, ry: f64, rz: f64| rx * g.x + ry * g.y + rz * g.z;

    let u = at(t.grad[b00 + bz0], rx0, ry0, rz0);
    let v = at(t.grad[b10 + bz0], rx1, ry0, rz0);
    let a = lerp(sx, u, v);
    let u = at(t.grad[b01 + bz0], rx0, ry1, rz0);
    let v = at(t.grad[b11 + bz0], rx1, ry1, rz0);
    let b = lerp(sx, u, v);
    let c = lerp(sy, a, b);
    let u = at(t.grad[b00 + bz1], rx0, ry0, rz1);
    let v = at(t.grad[b10 + bz1], rx1, ry0, rz1);
    let a = lerp(sx, u, v);
    let u = at(t.grad[b01 + bz1], rx0, ry1, rz1);
    let v = at(t.grad[b11 + bz1], rx1, ry1, rz1);
    let b = lerp(sx, u, v);
    let d = lerp(sy, a, b);
    lerp(sz, c, d)
}

/// Octaves, omega and lambda of a turbulence (the `amount` vector is applied by the caller).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fbm {
    pub octaves: u32,
    pub omega: f64,
    pub lambda: f64,
}

impl Default for Fbm {
    /// POV-Ray's defaults: 6 octaves, omega 0.5, lambda 2.
    fn default() -> Self {
        Fbm {
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

/// POV-Ray's scalar `Turbulence(p, turb, noise_generator)` (fractal sum of [`noise`]).
pub fn turbulence(p: DVec3, fbm: &Fbm, noise_generator: u32) -> f64 {
    let mut value = if noise_generator > 1 {
        (2.0 * noise(p, noise_generator) - 0.5).clamp(0.0, 1.0)
    } else {
        noise(p, noise_generator)
    };
    let mut l = fbm.lambda;
    let mut o = fbm.omega;
    for i in 2..=fbm.octaves {
        let temp = p * l;
        if noise_generator > 1 {
            value += o * (2.0 * noise(temp, noise_generator) - 0.5);
        } else {
            value += o * noise(temp, noise_generator);
        }
        if i < fbm.octaves {
            l *= fbm.lambda;
            o *= fbm.omega;
        }
    }
    value
}

/// POV-Ray's vector `DTurbulence(p, turb)` (fractal sum of [`dnoise`]).
pub fn dturbulence(p: DVec3, fbm: &Fbm) -> DVec3 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2.
        return unsafe { dturbulence_avx2(p, fbm) };
    }
    dturbulence_with(p, fbm, dnoise_lanes)
}

/// [`dturbulence`] with [`dnoise_avx2`] inlined into its octave loop (one feature test a call
/// instead of one an octave).
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn dturbulence_avx2(p: DVec3, fbm: &Fbm) -> DVec3 {
    // SAFETY: AVX2 is enabled here.
    dturbulence_with(p, fbm, |q| unsafe { dnoise_avx2(q) })
}

#[inline(always)]
fn dturbulence_with(p: DVec3, fbm: &Fbm, dnoise: impl Fn(DVec3) -> DVec3) -> DVec3 {
    let mut result = dnoise(p);
    let mut l = fbm.lambda;
    let mut o = fbm.omega;
    for i in 2..=fbm.octaves {
        let v = dnoise(p * l);
        result.x += o * v.x;
        result.y += o * v.y;
        result.z += o * v.z;
        if i < fbm.octaves {
            l *= fbm.lambda;
            o *= fbm.omega;
        }
    }
    result
}

/// The SDL function `vturbulence(lambda, omega, octaves, p)`: [`dturbulence`] with POV-Ray's
/// clamping of the octaves to 1..=10 and its single-precision storage of lambda and omega.
pub fn vturbulence(lambda: f64, omega: f64, octaves: f64, p: DVec3) -> DVec3 {
    let octaves = (octaves as i32).clamp(1, 10) as u32;
    dturbulence(
        p,
        &Fbm {
            octaves,
            omega: omega as f32 as f64,
            lambda: lambda as f32 as f64,
        },
    )
}

/// The functions.inc internals built on noise: `internal(76)` is `f_noise3d(x, y, z)` (the global
/// noise generator) and `internal(78)` is `f_noise_generator(x, y, z, n)` (generator `n & 3`;
/// 0 behaves like 1). Other numbers give `None`.
pub fn internal_noise_function(
    number: u32,
    args: &[f64],
    global_noise_generator: u32,
) -> Option<f64> {
    let p = DVec3::new(*args.first()?, *args.get(1)?, *args.get(2)?);
    match number {
        76 => Some(noise(p, global_noise_generator)),
        78 => Some(noise(p, (*args.get(3)? as i32 & 3) as u32)),
        _ => None,
    }
}

/// POV-Ray's `cycloidal(v)`: `sin(2π v)` evaluated on the fractional part of `v` (odd in `v`).
pub fn cycloidal(value: f64) -> f64 {
    if value >= 0.0 {
        ((value - value.floor()) * 50000.0 / 50000.0 * TWO_M_PI).sin()
    } else {
        0.0 - ((0.0 - (value + (0.0 - value).floor())) * 50000.0 / 50000.0 * TWO_M_PI).sin()
    }
}

/// POV-Ray's `Triangle_Wave(v)`: 0 → 1 → 0 over each unit interval.
pub fn triangle_wave(value: f64) -> f64 {
    let offset = if value >= 0.0 {
        value - value.floor()
    } else {
        value + 1.0 + value.abs().floor()
    };
    if offset >= 0.5 {
        2.0 * (1.0 - offset)
    } else {
        2.0 * offset
    }
}

/// The wave sources and frequencies POV-Ray derives for `ripples` and `waves` from
/// `global_settings { number_of_waves N }` (`Initialize_Waves`).
#[derive(Debug, Clone, PartialEq)]
pub struct WaveSources {
    pub sources: Vec<DVec3>,
    pub frequencies: Vec<f64>,
}

impl WaveSources {
    /// `number_of_waves` sources (POV-Ray's default is 10).
    pub fn new(number_of_waves: u32) -> WaveSources {
        let mut sources = Vec::with_capacity(number_of_waves as usize);
        let mut frequencies = Vec::with_capacity(number_of_waves as usize);
        let mut state: i32 = -560851967;
        for i in 0..number_of_waves {
            sources.push(dnoise(DVec3::new(i as f64, 0.0, 0.0)).normalize_or_zero());
            let r = lcg15(&mut state);
            frequencies.push(r as f64 * 0.000030518509476 + 0.01);
        }
        WaveSources {
            sources,
            frequencies,
        }
    }
}

/// Hash of an integer lattice cell, POV-Ray's `Hash3d` (each coordinate masked to 12 bits).
pub fn hash3d(a: i32, b: i32, c: i32) -> usize {
    let h = &tables().hash;
    h[h[h[(a & 0xfff) as usize] as usize ^ (b & 0xfff) as usize] as usize ^ (c & 0xfff) as usize]
        as usize
}

/// POV-Ray's `PseudoRandom(v)`: entry `v & 0xfff` of the noise hash table (a permutation of
/// 0..4095). POV-Ray's focal blur picks its sub-pixel cells with it.
pub fn hash_table_entry(v: i32) -> u16 {
    tables().hash[(v & 0xfff) as usize]
}

#[cfg(test)]
mod tests;
