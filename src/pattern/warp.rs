//! Warps and pattern transforms as POV-Ray applies them to a point (`Warp_EPoint` in `warps.cpp`).

use glam::{DAffine3, DMat3, DVec3};

use super::kinds::EPSILON;
use super::noise::{self, Fbm, TWO_M_PI, hash3d};

/// POV-Ray's M_PI literal rounds to exactly this double.
const M_PI: f64 = std::f64::consts::PI;
/// POV-Ray clamps warped coordinates to ±1e17.
const COORDINATE_LIMIT: f64 = 1.0e17;

/// A turbulence: displacement amount per axis and its fractal parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turb {
    pub amount: DVec3,
    pub fbm: Fbm,
}

impl Turb {
    /// Displace `p` by `amount ⊙ DTurbulence(p)`.
    pub fn displace(&self, p: DVec3) -> DVec3 {
        let d = noise::dturbulence(p, &self.fbm);
        DVec3::new(
            p.x + d.x * self.amount.x,
            p.y + d.y * self.amount.y,
            p.z + d.z * self.amount.z,
        )
    }
}

/// One link of the warp chain, applied to the point in chain order (world → pattern space).
#[derive(Debug, Clone, PartialEq)]
pub enum WarpOp {
    /// A pattern transform: `map` takes the point by the inverse of the written transform;
    /// `normal_in` (= forwardᵀ) takes a normal the same way and `normal_out` (= mapᵀ) takes a
    /// pattern-space normal back.
    Affine {
        map: DAffine3,
        normal_in: DMat3,
        normal_out: DMat3,
    },
    Turbulence(Turb),
    Repeat {
        axis: usize,
        width: f64,
        offset: DVec3,
        flip: DVec3,
    },
    BlackHole {
        center: DVec3,
        radius: f64,
        strength: f64,
        power: f64,
        inverted: bool,
        repeat: Option<DVec3>,
        uncertainty: Option<DVec3>,
    },
    Cylindrical {
        orientation: DVec3,
        dist_exp: f64,
    },
    Spherical {
        orientation: DVec3,
        dist_exp: f64,
    },
    Toroidal {
        orientation: DVec3,
        dist_exp: f64,
        major_radius: f64,
    },
    Planar {
        orientation: DVec3,
        offset: f64,
    },
}

impl WarpOp {
    /// Apply this link to a point.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        match self {
            WarpOp::Affine { map, .. } => map.transform_point3(p),
            WarpOp::Turbulence(t) => t.displace(p),
            WarpOp::Repeat {
                axis,
                width,
                offset,
                flip,
            } => {
                let mut rp = p.to_array();
                let tp = p.to_array();
                // POV-Ray keeps the block number in single precision.
                let blk = (tp[*axis] / width).floor() as f32 as f64;
                // Block number and width are both single precision in POV-Ray, so is their product.
                rp[*axis] = tp[*axis] - (blk as f32 * *width as f32) as f64;
                if (blk as i32) & 1 != 0 {
                    let f = flip.to_array();
                    for (r, fi) in rp.iter_mut().zip(f) {
                        *r *= fi;
                    }
                    if f[*axis] < 0.0 {
                        rp[*axis] += width;
                    }
                }
                let o = offset.to_array();
                for (r, oi) in rp.iter_mut().zip(o) {
                    *r += blk * oi;
                }
                DVec3::from_array(rp)
            }
            WarpOp::BlackHole {
                center,
                radius,
                strength,
                power,
                inverted,
                repeat,
                uncertainty,
            } => {
                let mut c = *center;
                if let Some(rv) = repeat {
                    let block = |t: f64, r: f64| {
                        if r >= EPSILON {
                            (t / r).floor() as i32
                        } else {
                            0
                        }
                    };
                    let (bx, by, bz) = (block(p.x, rv.x), block(p.y, rv.y), block(p.z, rv.z));
                    if let Some(u) = uncertainty {
                        // POV-Ray's WarpRands: the pattern random table seeded by the block hash.
                        let seed = hash3d(bx, by, bz);
                        c.x += super::rands::pattern_rand(seed) * u.x;
                        c.y += super::rands::pattern_rand(seed + 1) * u.y;
                        c.z += super::rands::pattern_rand(seed + 2) * u.z;
                    }
                    c.x += rv.x * bx as f64;
                    c.y += rv.y * by as f64;
                    c.z += rv.z * bz as f64;
                }
                let delta = p - c;
                let length = delta.length();
                if length >= *radius {
                    return p;
                }
                let l = (radius - length) / radius;
                let s = (l.powf(*power) * strength).min(1.0);
                let s = if *inverted { -s } else { s };
                p + delta * s
            }
            WarpOp::Cylindrical {
                orientation,
                dist_exp,
            } => {
                let (x, y, z) = (p.x, p.y, p.z);
                let len = (x * x + z * z).sqrt();
                if len == 0.0 {
                    return p;
                }
                let mut theta = angle_xz(x, z, len) / TWO_M_PI;
                theta *= dist_factor(len, *dist_exp);
                orient(DVec3::new(theta, y, len), *orientation)
            }
            WarpOp::Spherical {
                orientation,
                dist_exp,
            } => {
                let dist = (p.x * p.x + p.y * p.y + p.z * p.z).sqrt();
                if dist == 0.0 {
                    return p;
                }
                let (x, y, z) = (p.x / dist, p.y / dist, p.z / dist);
                let mut phi = 0.5 + y.asin() / M_PI;
                let len = (x * x + z * z).sqrt();
                let mut theta = if len == 0.0 {
                    0.0
                } else {
                    angle_xz(x, z, len) / TWO_M_PI
                };
                let f = dist_factor(dist, *dist_exp);
                theta *= f;
                phi *= f;
                orient(DVec3::new(theta, phi, dist), *orientation)
            }
            WarpOp::Toroidal {
                orientation,
                dist_exp,
                major_radius,
            } => {
                let (x, y, z) = (p.x, p.y, p.z);
                let len = (x * x + z * z).sqrt();
                if len == 0.0 {
                    return p;
                }
                let theta = 0.0 - angle_xz(x, z, len);
                let x = len - major_radius;
                let len = (x * x + y * y).sqrt();
                let mut phi = (-x / len).acos();
                if y > 0.0 {
                    phi = TWO_M_PI - phi;
                }
                let mut theta = theta / (-TWO_M_PI);
                phi /= TWO_M_PI;
                let f = dist_factor(len, *dist_exp);
                theta *= f;
                phi *= f;
                orient(DVec3::new(theta, phi, len), *orientation)
            }
            WarpOp::Planar {
                orientation,
                offset,
            } => orient(DVec3::new(p.x, p.y, *offset), *orientation),
        }
    }
}

/// Angle of `(x, z)` from the +x axis in 0 … 2π, as POV-Ray's mapping warps compute it.
fn angle_xz(x: f64, z: f64, len: f64) -> f64 {
    if z == 0.0 {
        if x > 0.0 { 0.0 } else { M_PI }
    } else {
        let t = (x / len).acos();
        if z < 0.0 { TWO_M_PI - t } else { t }
    }
}

/// `len^dist_exp` with POV-Ray's special cases (exponent 0: no scaling, 1: no `pow`).
fn dist_factor(len: f64, dist_exp: f64) -> f64 {
    if dist_exp == 1.0 {
        len
    } else if dist_exp != 0.0 {
        len.powf(dist_exp)
    } else {
        1.0
    }
}

/// POV-Ray's re-orientation of a mapped point `(x, y, z)` by a unit `orientation` vector.
fn orient(v: DVec3, o: DVec3) -> DVec3 {
    if o.x == 0.0 && o.y == 0.0 && o.z == 1.0 {
        return v;
    }
    let (x, y, z) = (v.x, v.y, v.z);
    DVec3::new(
        o.x * z + o.y * x + o.z * x,
        o.x * y + o.y * -z + o.z * y,
        o.x * -x + o.y * y + o.z * z,
    )
}

/// Run the point through a whole chain and clamp it the way POV-Ray does.
pub fn apply_chain(chain: &[WarpOp], p: DVec3) -> DVec3 {
    let mut tp = p;
    for w in chain {
        tp = w.apply(tp);
    }
    clamp_point(tp)
}

/// The clamp at the end of a warp chain ([`apply_chain`]), for code that runs a chain's links
/// itself.
#[inline]
pub fn clamp_point(tp: DVec3) -> DVec3 {
    tp.clamp(
        DVec3::splat(-COORDINATE_LIMIT),
        DVec3::splat(COORDINATE_LIMIT),
    )
}

impl WarpOp {
    /// The link for a pattern transform given by its inverse (parent → pattern) map.
    pub fn affine(inverse: DAffine3) -> WarpOp {
        let forward = inverse.matrix3.inverse();
        WarpOp::Affine {
            map: inverse,
            normal_in: forward.transpose(),
            normal_out: inverse.matrix3.transpose(),
        }
    }
}
