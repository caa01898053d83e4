//! The raw pattern functions: pattern-space point → value, before frequency, phase and wave form.
//!
//! Each function follows POV-Ray 3.7.0.10's `pattern.cpp` in the order of its floating-point
//! operations, so values agree to the last bit where the C++ does not use single precision.

use glam::DVec3;

use super::noise::{self, Fbm, TWO_M_PI, WaveSources, cycloidal, hash3d, triangle_wave};
use super::rands::pattern_rand;

/// POV-Ray's `EPSILON`.
pub(crate) const EPSILON: f64 = 1.0e-10;
// POV-Ray's M_PI and M_PI_2 literals round to exactly these doubles.
const M_PI: f64 = std::f64::consts::PI;
const M_PI_2: f64 = std::f64::consts::FRAC_PI_2;
const SQRT3: f64 = 1.7320508075688772935274463415059;
const SQRT3_2: f64 = 0.86602540378443864676372317075294;

/// POV-Ray's `CLIP_DENSITY`: 1 at the centre falling to 0 at distance 1 (0 outside).
#[inline]
pub(crate) fn clip_density(r: f64) -> f64 {
    if r < 0.0 {
        1.0
    } else if r > 1.0 {
        0.0
    } else {
        1.0 - r
    }
}

/// POV-Ray's `FLOOR` macro (mirror-safe floor).
#[inline]
fn pov_floor(x: f64) -> f64 {
    if x >= 0.0 {
        x.floor()
    } else {
        0.0 - (0.0 - x).floor() - 1.0
    }
}

pub(crate) fn agate(p: DVec3, turb_scale: f64, fbm: &Fbm, noise_generator: u32) -> f64 {
    let turb_val = turb_scale * noise::turbulence(p, fbm, noise_generator);
    let n = 0.5 * (cycloidal(1.3 * turb_val + 1.1 * p.z) + 1.0);
    if n < 0.0 { 0.0 } else { n.min(1.0).powf(0.77) }
}

pub(crate) fn boxed(p: DVec3) -> f64 {
    clip_density(p.x.abs().max(p.y.abs().max(p.z.abs())))
}

/// Fractional part the way POV-Ray's brick code takes it (truncate, then lift negatives).
#[inline]
fn brick_frac(v: f64) -> f64 {
    let f = v - (v as i32) as f64;
    if f < 0.0 { f + 1.0 } else { f }
}

/// `mortar` here is POV-Ray's stored value: the written mortar minus 2·EPSILON, in single precision.
pub(crate) fn brick(p: DVec3, size: DVec3, mortar: f64) -> f64 {
    let fudgit = EPSILON + mortar;
    let x = p.x + fudgit;
    let y = p.y + fudgit;
    let z = p.z + fudgit;
    let mortarwidth = mortar / size.x;
    let mortarheight = mortar / size.y;
    let mortardepth = mortar / size.z;

    if brick_frac(y / size.y) <= mortarheight {
        return 0.0;
    }
    let bricky = brick_frac((y / size.y) * 0.5);
    if brick_frac(x / size.x) <= mortarwidth && bricky <= 0.5 {
        return 0.0;
    }
    if brick_frac((x / size.x) + 0.5) <= mortarwidth && bricky > 0.5 {
        return 0.0;
    }
    if brick_frac(z / size.z) <= mortardepth && bricky > 0.5 {
        return 0.0;
    }
    if brick_frac((z / size.z) + 0.5) <= mortardepth && bricky <= 0.5 {
        return 0.0;
    }
    1.0
}

pub(crate) fn cells(p: DVec3) -> f64 {
    let h = hash3d(
        (p.x + EPSILON).floor() as i32,
        (p.y + EPSILON).floor() as i32,
        (p.z + EPSILON).floor() as i32,
    );
    pattern_rand(h).min(1.0)
}

pub(crate) fn checker(p: DVec3) -> f64 {
    if checker_odd(p) { 1.0 } else { 0.0 }
}

/// Whether the checker cell of `p` is an odd one (where [`checker`] is 1).
#[inline]
pub(crate) fn checker_odd(p: DVec3) -> bool {
    let (x, y, z) = (p.x + EPSILON, p.y + EPSILON, p.z + EPSILON);
    // Most points lie within 2^29 of the origin: there the floors, their sum and its parity come
    // from adding and subtracting 1.5·2^52 (`checker_odd_near`), without the conversions and
    // range tests of `floor` and `as i32` (about 45 instructions a checker value, callgrind).
    // The negated tests are true for NaN, which takes the general formula.
    if x.abs() < NEAR && y.abs() < NEAR && z.abs() < NEAR {
        return checker_odd_near(x, y, z);
    }
    let v = (floor(x) + floor(y) + floor(z)) as i32;
    v & 1 != 0
}

/// Where [`checker_odd_near`] applies: the sum of three floors stays within `i32`, so the
/// general formula's saturating `as i32` keeps it.
const NEAR: f64 = 536_870_912.0;
/// 1.5·2^52: from 2^52 to 2^53 the doubles are the integers, so adding this to a number of
/// magnitude below 2^51 rounds it to the nearest integer, and the sum's lowest mantissa bit is the
/// parity of that integer (the constant is even).
const ROUND: f64 = 6_755_399_441_055_744.0;

/// The general formula's parity of `floor(x) + floor(y) + floor(z)`, for `|x|, |y|, |z| < 2^29`:
/// each floor is exact (the nearest integer, one less where that lies above), so is their sum,
/// and the sum's parity is read off its bits.
#[inline(always)]
fn checker_odd_near(x: f64, y: f64, z: f64) -> bool {
    let floor_near = |v: f64| {
        let r = (v + ROUND) - ROUND;
        if r > v { r - 1.0 } else { r }
    };
    let sum = floor_near(x) + floor_near(y) + floor_near(z);
    (sum + ROUND).to_bits() & 1 != 0
}

/// `x.floor()`, bit for bit, in a few inline instructions: the baseline x86-64 target has no
/// rounding instruction (SSE4.1's `roundsd`), so `f64::floor` is a libm call (about 20
/// instructions a call, three a checker value; callgrind on the Whitted scene).
// The negated test is true for NaN too, which is its own floor.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
pub(crate) fn floor(x: f64) -> f64 {
    // From 2^52 up every f64 is an integer; NaN and the infinities are their own floor too.
    if !(x.abs() < 4_503_599_627_370_496.0) {
        return x;
    }
    // The conversions truncate towards zero exactly in this range; one step down for negative
    // fractions. The sign of `x` keeps `floor(-0.0) = -0.0`.
    let t = x as i64 as f64;
    let f = if t > x { t - 1.0 } else { t };
    f.copysign(x)
}

/// Crackle's parameters as POV-Ray stores them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crackle {
    pub form: DVec3,
    pub metric: f64,
    pub offset: f64,
    pub solid: bool,
}

/// The 81 neighbour-cube offsets (a "3-D knight move" around the centre cube), in POV-Ray's order.
fn crackle_cubes() -> &'static [[i32; 3]; 81] {
    static CUBES: std::sync::OnceLock<[[i32; 3]; 81]> = std::sync::OnceLock::new();
    CUBES.get_or_init(|| {
        let mut t = [[0; 3]; 81];
        let mut n = 0;
        for ax in -2i32..=2 {
            for ay in -2i32..=2 {
                for az in -2i32..=2 {
                    if (ax.abs() == 2) as i32 + (ay.abs() == 2) as i32 + (az.abs() == 2) as i32 <= 1
                    {
                        t[n] = [ax, ay, az];
                        n += 1;
                    }
                }
            }
        }
        t
    })
}

/// POV-Ray's `IntPickInCube`: the random feature point of lattice cube `(x, y, z)`.
fn pick_in_cube(x: i32, y: i32, z: i32) -> DVec3 {
    let seed = hash3d(x & 0xFFF, y & 0xFFF, z & 0xFFF);
    DVec3::new(
        x as f64 + pattern_rand(seed),
        y as f64 + pattern_rand(seed + 1),
        z as f64 + pattern_rand(seed + 2),
    )
}

pub(crate) fn crackle(p: DVec3, c: &Crackle, noise_generator: u32) -> f64 {
    let metric = c.metric;
    let use_square = metric == 2.0;
    let use_unity = metric == 1.0;
    let flo = [
        (p.x - EPSILON).floor() as i32,
        (p.y - EPSILON).floor() as i32,
        (p.z - EPSILON).floor() as i32,
    ];
    let mut pts = [DVec3::ZERO; 81];
    for (pt, off) in pts.iter_mut().zip(crackle_cubes()) {
        *pt = pick_in_cube(flo[0] + off[0], flo[1] + off[1], flo[2] + off[2]);
    }
    let dist = |q: DVec3| {
        let dv = q - p;
        if use_square {
            dv.x * dv.x + dv.y * dv.y + dv.z * dv.z
        } else if use_unity {
            dv.x.abs() + dv.y.abs() + dv.z.abs()
        } else {
            dv.x.abs().powf(metric) + dv.y.abs().powf(metric) + dv.z.abs().powf(metric)
        }
    };
    let mut min1 = dist(pts[0]);
    let mut min2 = dist(pts[1]);
    let mut min3 = dist(pts[2]);
    let mut min_idx = 0;
    if min2 < min1 {
        std::mem::swap(&mut min1, &mut min2);
        min_idx = 1;
    }
    if min3 < min1 {
        std::mem::swap(&mut min1, &mut min3);
        min_idx = 2;
    }
    if min3 < min2 {
        std::mem::swap(&mut min2, &mut min3);
    }
    for (i, q) in pts.iter().enumerate().skip(3) {
        let s = dist(*q);
        if s < min1 {
            min3 = min2;
            min2 = min1;
            min1 = s;
            min_idx = i;
        } else if s < min2 {
            min3 = min2;
            min2 = s;
        } else if s < min3 {
            min3 = s;
        }
    }
    if c.offset != 0.0 {
        let o = if use_square {
            c.offset * c.offset
        } else if use_unity {
            c.offset
        } else {
            c.offset.powf(metric)
        };
        min1 += o;
        min2 += o;
        min3 += o;
    }
    let f = c.form;
    let tf = if c.solid {
        noise::noise(pts[min_idx], noise_generator)
    } else if use_square {
        f.x * min1.sqrt() + f.y * min2.sqrt() + f.z * min3.sqrt()
    } else if use_unity {
        f.x * min1 + f.y * min2 + f.z * min3
    } else {
        f.x * min1.powf(1.0 / metric)
            + f.y * min2.powf(1.0 / metric)
            + f.z * min3.powf(1.0 / metric)
    };
    // min/max rather than clamp: a NaN distance gives 1, never a NaN value.
    #[allow(clippy::manual_clamp)]
    tf.min(1.0).max(0.0)
}

pub(crate) fn cylindrical(p: DVec3) -> f64 {
    clip_density((p.x * p.x + p.z * p.z).sqrt())
}

pub(crate) fn dents(p: DVec3, noise_generator: u32) -> f64 {
    let n = noise::noise(p, noise_generator);
    n * n * n
}

/// `direction` is already normalized (POV-Ray normalizes the gradient vector when parsing).
pub(crate) fn gradient(p: DVec3, direction: DVec3) -> f64 {
    let r = p.x * direction.x + p.y * direction.y + p.z * direction.z;
    if r > 1.0 { r % 1.0 } else { r }
}

pub(crate) fn granite(p: DVec3, noise_generator: u32) -> f64 {
    let tv1 = p * 4.0;
    let mut n = 0.0;
    let mut freq = 1.0;
    for _ in 0..6 {
        let tv2 = tv1 * freq;
        let temp = if noise_generator == 1 {
            (0.5 - noise::noise(tv2, noise_generator)).abs()
        } else {
            (1.0 - 2.0 * noise::noise(tv2, noise_generator))
                .abs()
                .min(0.5)
        };
        n += temp / freq;
        freq *= 2.0;
    }
    n
}

pub(crate) fn hexagon(p: DVec3) -> f64 {
    const XFACTOR: f64 = 0.5;
    const ZFACTOR: f64 = 0.866025404;
    let x = p.x.abs();
    // Map negative z so that the pattern does not mirror about the x axis.
    let z = if p.z < 0.0 {
        5.196152424 - p.z.abs()
    } else {
        p.z
    };
    let mut xs = x / XFACTOR;
    let mut zs = z / ZFACTOR;
    xs -= (xs / 6.0).floor() * 6.0;
    zs -= (zs / 6.0).floor() * 6.0;
    let xm = (pov_floor(xs) as i32) % 6;
    let zm = (pov_floor(zs) as i32) % 6;
    let value = match xm {
        0 | 5 => match zm {
            0 | 5 => 0.0,
            1 | 2 => 1.0,
            3 | 4 => 2.0,
            _ => 0.0,
        },
        2 | 3 => match zm {
            0 | 1 => 2.0,
            2 | 3 => 0.0,
            4 | 5 => 1.0,
            _ => 0.0,
        },
        1 | 4 => {
            let mut xl = xs - xm as f64;
            let zl = zs - zm as f64;
            if (xm + zm) % 2 == 1 {
                xl = 1.0 - xl;
            }
            if xl == 0.0 {
                xl = 0.0001;
            }
            if zl / xl < 1.0 {
                match zm {
                    0 | 3 => 0.0,
                    2 | 5 => 1.0,
                    _ => 2.0,
                }
            } else {
                match zm {
                    0 | 3 => 2.0,
                    2 | 5 => 0.0,
                    _ => 1.0,
                }
            }
        }
        _ => 0.0,
    };
    value % 3.0
}

pub(crate) fn cubic(p: DVec3) -> f64 {
    let (x, y, z) = (p.x, p.y, p.z);
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    if x >= 0.0 && x >= ay && x >= az {
        0.0
    } else if y >= 0.0 && y >= ax && y >= az {
        1.0
    } else if z >= 0.0 && z >= ax && z >= ay {
        2.0
    } else if x < 0.0 && x <= -ay && x <= -az {
        3.0
    } else if y < 0.0 && y <= -ax && y <= -az {
        4.0
    } else {
        5.0
    }
}

pub(crate) fn square(p: DVec3) -> f64 {
    let vx = p.x.floor() as i32;
    let vz = p.z.floor() as i32;
    match (vx & 1 != 0, vz & 1 != 0) {
        (true, true) => 2.0,
        (true, false) => 3.0,
        (false, true) => 1.0,
        (false, false) => 0.0,
    }
}

pub(crate) fn triangular(p: DVec3) -> f64 {
    let (x, z) = (p.x, p.z);
    let mut xs = x - 3.0 * (x / 3.0).floor();
    let mut zs = z - SQRT3 * (z / SQRT3).floor();
    let a = xs.floor() as i32;
    xs -= a as f64;
    let b = zs >= SQRT3_2;
    if b {
        zs = SQRT3 - zs;
    }
    let k = 1.0 - xs;
    let mut answer = if xs != 0.0 && k != 0.0 {
        let slop1 = zs / xs;
        let slop2 = zs / k;
        match (slop1 < SQRT3) as i32 + if slop2 < SQRT3 { 2 } else { 0 } {
            3 => 0.0,
            2 => 1.0,
            1 => 3.0,
            // Cannot happen in the folded half-cell (POV-Ray leaves the value undefined).
            _ => 0.0,
        }
    } else {
        1.0
    };
    let mask = answer as i32;
    answer = if mask & 1 != 0 {
        (answer + 2.0 * a as f64) % 6.0
    } else {
        (6.0 + answer - 2.0 * a as f64) % 6.0
    };
    if b { 5.0 - answer } else { answer }
}

pub(crate) fn leopard(p: DVec3) -> f64 {
    let v = (p.x.sin() + p.y.sin() + p.z.sin()) / 3.0;
    v * v
}

/// `mandel` with POV-Ray's default exterior (iterations / max) and interior (1) colouring. Exponents
/// 2, 3 and 4 have their own closed forms in POV-Ray; 5..=33 use the binomial expansion.
pub(crate) fn mandel(p: DVec3, it_max: u32, exponent: u32) -> f64 {
    let (x, y) = (p.x, p.y);
    let exterior = |col: u32| col as f64 / it_max as f64;
    let interior = 1.0;
    match exponent {
        3 | 4 => {
            let (mut a, mut b) = (x, y);
            let (mut a2, mut b2) = (a * a, b * b);
            for col in 0..it_max {
                if exponent == 3 {
                    b = 3.0 * a2 * b - b2 * b + y;
                    a = a2 * a - 3.0 * a * b2 + x;
                } else {
                    b = 4.0 * (a2 * a * b - a * b2 * b) + y;
                    a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + x;
                }
                a2 = a * a;
                b2 = b * b;
                if a2 + b2 > 4.0 {
                    return exterior(col);
                }
            }
            interior
        }
        5..=33 => {
            let e = exponent as i32;
            let coeff: Vec<f64> = (0..=e)
                .map(|k| {
                    let c = binomial(e, k) as f64;
                    if k & 2 != 0 { -c } else { c }
                })
                .collect();
            let (mut a, mut b) = (x, y);
            for col in 0..it_max {
                let mut new_a = a.powf(e as f64);
                let mut k = 2;
                while k <= e {
                    new_a += coeff[k as usize] * a.powf((e - k) as f64) * b.powf(k as f64);
                    k += 2;
                }
                let mut new_b = 0.0;
                let mut l = 1;
                while l <= e {
                    new_b += coeff[l as usize] * a.powf((e - l) as f64) * b.powf(l as f64);
                    l += 2;
                }
                a = new_a + x;
                b = new_b + y;
                if a * a + b * b > 4.0 {
                    return exterior(col);
                }
            }
            interior
        }
        _ => {
            let (mut a, mut b) = (x, y);
            let (mut a2, mut b2) = (a * a, b * b);
            for col in 0..it_max {
                b = 2.0 * a * b + y;
                a = a2 - b2 + x;
                a2 = a * a;
                b2 = b * b;
                if a2 + b2 > 4.0 {
                    return exterior(col);
                }
            }
            interior
        }
    }
}

fn binomial(n: i32, k: i32) -> i64 {
    let mut c: i64 = 1;
    for i in 0..k as i64 {
        c = c * (n as i64 - i) / (i + 1);
    }
    c
}

pub(crate) fn onion(p: DVec3) -> f64 {
    (p.x * p.x + p.y * p.y + p.z * p.z).sqrt() % 1.0
}

pub(crate) fn planar(p: DVec3) -> f64 {
    clip_density(p.y.abs())
}

/// POV-Ray's `quilt_cubic` (a Bézier with end points 0 and 1), scaled by 1/√(3/4).
pub(crate) fn quilt_cubic(t: f64, p1: f64, p2: f64) -> f64 {
    const INV_SQRT_3_4: f64 = 1.154700538;
    let it = 1.0 - t;
    let itsqrd = it * it;
    let tsqrd = t * t;
    let tcubed = t * tsqrd;
    (tcubed + 3.0 * t * itsqrd * p1 + 3.0 * tsqrd * it * p2) * INV_SQRT_3_4
}

/// The quilted displacement vector (also the quilted normal's perturbation).
pub(crate) fn quilted_vector(p: DVec3, c0: f64, c1: f64) -> DVec3 {
    let v = DVec3::new(
        p.x - pov_floor(p.x) - 0.5,
        p.y - pov_floor(p.y) - 0.5,
        p.z - pov_floor(p.z) - 0.5,
    );
    let t = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
    let t = quilt_cubic(t, c0, c1);
    DVec3::new(v.x * t, v.y * t, v.z * t)
}

pub(crate) fn quilted(p: DVec3, c0: f64, c1: f64) -> f64 {
    let v = quilted_vector(p, c0, c1);
    (v.x.abs() + v.y.abs() + v.z.abs()) / 3.0
}

pub(crate) fn radial(p: DVec3) -> f64 {
    if p.x.abs() < 0.001 && p.z.abs() < 0.001 {
        0.25
    } else {
        0.25 + (p.x.atan2(p.z) + M_PI) / TWO_M_PI
    }
}

/// `ripples`: POV-Ray applies the pattern's frequency and phase here as well as afterwards.
pub(crate) fn ripples(p: DVec3, waves: &WaveSources, frequency: f64, phase: f64) -> f64 {
    let n = waves.sources.len();
    let mut scalar = 0.0;
    for src in &waves.sources {
        let d = p - *src;
        let mut length = d.length();
        if length == 0.0 {
            length = 1.0;
        }
        scalar += cycloidal(length * frequency + phase);
    }
    0.5 * (1.0 + (scalar / n as f64))
}

pub(crate) fn waves(p: DVec3, waves: &WaveSources, frequency: f64, phase: f64) -> f64 {
    let n = waves.sources.len();
    let mut scalar = 0.0;
    for (src, f) in waves.sources.iter().zip(&waves.frequencies) {
        let d = p - *src;
        let mut length = d.length();
        if length == 0.0 {
            length = 1.0;
        }
        scalar += cycloidal(length * frequency * f + phase) / f;
    }
    0.2 * (2.5 + (scalar / n as f64))
}

/// Angle around the z axis as POV-Ray's spirals measure it (0 … 2π).
fn spiral_angle(x: f64, y: f64, rad: f64) -> f64 {
    if rad == 0.0 {
        0.0
    } else if x < 0.0 {
        3.0 * M_PI_2 - (y / rad).asin()
    } else {
        M_PI_2 + (y / rad).asin()
    }
}

/// `turb_val` is `turbulence.x · Turbulence(p)` of the classic turbulence (0 without one).
pub(crate) fn spiral1(p: DVec3, arms: f64, turb_val: f64) -> f64 {
    let rad = (p.x * p.x + p.y * p.y).sqrt();
    let phi = spiral_angle(p.x, p.y, rad);
    p.z + rad + arms * phi / TWO_M_PI + turb_val
}

pub(crate) fn spiral2(p: DVec3, arms: f64, turb_val: f64) -> f64 {
    let rad = (p.x * p.x + p.y * p.y).sqrt();
    let phi = spiral_angle(p.x, p.y, rad);
    let t = triangle_wave(p.z + rad + arms * phi / TWO_M_PI + turb_val);
    triangle_wave(rad) + t
}

pub(crate) fn spherical(p: DVec3) -> f64 {
    clip_density(p.length())
}

/// `turb` is the classic turbulence: its amount and fractal parameters.
pub(crate) fn wood(p: DVec3, turb: Option<(DVec3, &Fbm)>) -> f64 {
    let (mut px, mut py) = (0.0, 0.0);
    if let Some((amount, fbm)) = turb {
        let wt = noise::dturbulence(p, fbm);
        px = cycloidal((p.x + wt.x) * amount.x);
        py = cycloidal((p.y + wt.y) * amount.y);
    }
    px += p.x;
    py += p.y;
    (px * px + py * py + 0.0).sqrt()
}

pub(crate) fn wrinkles(p: DVec3, noise_generator: u32) -> f64 {
    let mut lambda = 2.0;
    let mut omega = 0.5;
    let mut value = if noise_generator > 1 {
        (noise::noise(p, noise_generator) * 2.0 - 0.5).clamp(0.0, 1.0)
    } else {
        noise::noise(p, noise_generator)
    };
    for _ in 1..10 {
        let temp = p * lambda;
        if noise_generator > 1 {
            let n = noise::noise(temp, noise_generator) * 2.0 - 0.5;
            value += omega * n.clamp(0.0, 1.0);
        } else {
            value += omega * noise::noise(temp, noise_generator);
        }
        lambda *= 2.0;
        omega *= 0.5;
    }
    value / 2.0
}

#[cfg(test)]
mod tests {
    use super::floor;
    use proptest::prelude::*;

    /// A coordinate near cell boundaries, anywhere in the near range, around its edge, or not a
    /// number at all.
    fn checker_coordinate() -> impl Strategy<Value = f64> {
        prop_oneof![
            (-1000i64..1000, -1e-9..1e-9f64).prop_map(|(k, e)| k as f64 + e),
            -6e8..6e8f64,
            (-1e3..1e3f64).prop_map(|e| 536_870_912.0 + e),
            (-1e3..1e3f64).prop_map(|e| -536_870_912.0 + e),
            Just(-0.5),
            Just(0.0),
            any::<f64>(),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        /// The near-origin parity is the general formula's.
        #[test]
        fn checker_parity_is_the_floor_formula(
            x in checker_coordinate(), y in checker_coordinate(), z in checker_coordinate(),
        ) {
            let e = super::EPSILON;
            let general = (floor(x + e) + floor(y + e) + floor(z + e)) as i32 & 1 != 0;
            prop_assert_eq!(super::checker_odd(glam::DVec3::new(x, y, z)), general);
        }
    }

    #[test]
    fn floor_is_f64_floor_bit_for_bit() {
        let mut vals = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.0 - f64::EPSILON / 2.0,
            -(1.0 - f64::EPSILON / 2.0),
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
            4_503_599_627_370_496.0,
            -4_503_599_627_370_497.0,
            9.3e18,
            -9.3e18,
            1e300,
            -1e300,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        // Around every power of two, and across the range in steps of odd bit patterns.
        for e in -60..70 {
            let x = 2f64.powi(e);
            for v in [x, x.next_up(), x.next_down()] {
                vals.extend([v, -v, v + 0.5, -v - 0.5]);
            }
        }
        let mut bits = 0u64;
        while bits < 0x7FF0_0000_0000_0000 {
            vals.extend([f64::from_bits(bits), -f64::from_bits(bits)]);
            bits += 0x0000_3F1B_0A7C_3E51;
        }
        for x in vals {
            assert_eq!(floor(x).to_bits(), x.floor().to_bits(), "{x:e}");
        }
        assert!(floor(f64::NAN).is_nan());
    }
}
