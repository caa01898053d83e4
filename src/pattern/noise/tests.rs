//! The table-driven [`noise`] and [`dnoise`] against POV-Ray's formulation (per-component reads
//! of the interleaved `RTable`), bit for bit.

use glam::DVec3;
use proptest::prelude::*;

use super::*;

/// POV-Ray's interleaved `RTable`: value `v_i` at `2i`, `v_i / 2` at `2i + 1`.
fn rtable() -> [f64; 534] {
    let mut r = [0.0; 534];
    for (i, v) in RTABLE_VALUES.iter().enumerate() {
        r[2 * i] = *v;
        r[2 * i + 1] = *v * 0.5;
    }
    r
}

/// The corner setup written out as in POV-Ray: masked 12-bit cells, their successors, weights.
struct Lattice {
    h: [usize; 4],
    iz: usize,
    x: [f64; 2],
    y: [f64; 2],
    z: [f64; 2],
    s: [f64; 2],
    t: [f64; 2],
    sz: f64,
    tz: f64,
}

fn setup(p: DVec3) -> Lattice {
    let hash = &tables().hash;
    let (ix, x_ix) = lattice(p.x);
    let (iy, y_iy) = lattice(p.y);
    let (iz, z_iz) = lattice(p.z);
    let (sx, sy, sz) = (scurve(x_ix), scurve(y_iy), scurve(z_iz));
    let h2 = |a: usize, b: usize| hash[hash[a] as usize ^ b] as usize;
    Lattice {
        // ixiy, jxiy, ixjy, jxjy
        h: [
            h2(ix, iy),
            h2(ix + 1, iy),
            h2(ix, iy + 1),
            h2(ix + 1, iy + 1),
        ],
        iz,
        x: [x_ix, x_ix - 1.0],
        y: [y_iy, y_iy - 1.0],
        z: [z_iz, z_iz - 1.0],
        s: [sx, sy],
        t: [1.0 - sx, 1.0 - sy],
        sz,
        tz: 1.0 - sz,
    }
}

fn incrsum(r: &[f64; 534], m: usize, s: f64, x: f64, y: f64, z: f64) -> f64 {
    s * (r[m + 1] + r[m + 2] * x + r[m + 4] * y + r[m + 6] * z)
}

fn rindex(a: usize, b: usize) -> usize {
    ((tables().hash[a ^ b] & 0xFF) as usize) * 2
}

/// POV-Ray's `Noise` as it reads the table (generator 1 or 2).
fn noise_reference(p: DVec3, generator: u32) -> f64 {
    let r = rtable();
    let l = setup(p);
    let [ixiy, jxiy, ixjy, jxjy] = l.h;
    let (iz, [x_ix, x_jx], [y_iy, y_jy], [z_iz, z_jz]) = (l.iz, l.x, l.y, l.z);
    let ([sx, sy], [tx, ty], sz, tz) = (l.s, l.t, l.sz, l.tz);
    let (txty, sxty, txsy, sxsy) = (tx * ty, sx * ty, tx * sy, sx * sy);
    let mut sum = incrsum(&r, rindex(ixiy, iz), txty * tz, x_ix, y_iy, z_iz);
    sum += incrsum(&r, rindex(jxiy, iz), sxty * tz, x_jx, y_iy, z_iz);
    sum += incrsum(&r, rindex(ixjy, iz), txsy * tz, x_ix, y_jy, z_iz);
    sum += incrsum(&r, rindex(jxjy, iz), sxsy * tz, x_jx, y_jy, z_iz);
    sum += incrsum(&r, rindex(ixiy, iz + 1), txty * sz, x_ix, y_iy, z_jz);
    sum += incrsum(&r, rindex(jxiy, iz + 1), sxty * sz, x_jx, y_iy, z_jz);
    sum += incrsum(&r, rindex(ixjy, iz + 1), txsy * sz, x_ix, y_jy, z_jz);
    sum += incrsum(&r, rindex(jxjy, iz + 1), sxsy * sz, x_jx, y_jy, z_jz);
    if generator == 2 {
        sum += 1.05242;
        sum *= 0.48985582;
    } else {
        sum += 0.5;
    }
    sum.clamp(0.0, 1.0)
}

/// POV-Ray's `DNoise` as it reads the table: each component from entries 8 further on.
fn dnoise_reference(p: DVec3) -> DVec3 {
    let r = rtable();
    let l = setup(p);
    let [ixiy, jxiy, ixjy, jxjy] = l.h;
    let (iz, [x_ix, x_jx], [y_iy, y_jy], [z_iz, z_jz]) = (l.iz, l.x, l.y, l.z);
    let ([sx, sy], [tx, ty], sz, tz) = (l.s, l.t, l.sz, l.tz);
    let (txty, sxty, txsy, sxsy) = (tx * ty, sx * ty, tx * sy, sx * sy);
    let corners = [
        (ixiy, iz, txty * tz, x_ix, y_iy, z_iz),
        (jxiy, iz, sxty * tz, x_jx, y_iy, z_iz),
        (jxjy, iz, sxsy * tz, x_jx, y_jy, z_iz),
        (ixjy, iz, txsy * tz, x_ix, y_jy, z_iz),
        (ixjy, iz + 1, txsy * sz, x_ix, y_jy, z_jz),
        (jxjy, iz + 1, sxsy * sz, x_jx, y_jy, z_jz),
        (jxiy, iz + 1, sxty * sz, x_jx, y_iy, z_jz),
        (ixiy, iz + 1, txty * sz, x_ix, y_iy, z_jz),
    ];
    let mut out = [0.0f64; 3];
    for (k, &(h, z, s, x, y, zz)) in corners.iter().enumerate() {
        let m = rindex(h, z);
        for (c, o) in out.iter_mut().enumerate() {
            let v = incrsum(&r, m + 8 * c, s, x, y, zz);
            if k == 0 {
                *o = v;
            } else {
                *o += v;
            }
        }
    }
    DVec3::from_array(out)
}

fn same_bits(a: DVec3, b: DVec3) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Coordinates of every scale the patterns meet: cell corners and their neighbours (where the
/// offsets are 0 or 1 and a sign can flip), ordinary points, large and tiny values.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        -50.0..50.0f64,
        (-2000i32..2000).prop_map(f64::from),
        (-2000i32..2000, -3i64..=3).prop_map(|(i, d)| {
            let x = f64::from(i);
            f64::from_bits((x.to_bits() as i64 + d) as u64)
        }),
        -1.0e9..1.0e9f64,
        -1.0e-12..1.0e-12f64,
        Just(0.0),
        Just(-0.0),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn noise_is_povrays_bit_for_bit(x in coordinate(), y in coordinate(), z in coordinate()) {
        let p = DVec3::new(x, y, z);
        for generator in [1, 2] {
            let (a, b) = (noise(p, generator), noise_reference(p, generator));
            prop_assert_eq!(a.to_bits(), b.to_bits(), "{:?} generator {}", p, generator);
        }
    }

    #[test]
    fn dnoise_is_povrays_bit_for_bit(x in coordinate(), y in coordinate(), z in coordinate()) {
        let p = DVec3::new(x, y, z);
        let (a, b) = (dnoise(p), dnoise_reference(p));
        prop_assert!(same_bits(a, b), "{:?}: {:?} against {:?}", p, a, b);
        let lanes = dnoise_lanes(p);
        prop_assert!(same_bits(lanes, b), "{:?}: portable {:?} against {:?}", p, lanes, b);
    }
}

#[test]
fn a_zero_corner_sum_keeps_its_sign() {
    // The vector noise starts its sums from the first corner's terms: at a lattice point only that
    // corner has weight, and its offsets are zero, so the result is its constant terms exactly.
    let p = DVec3::new(3.0, -7.0, 11.0);
    assert!(same_bits(dnoise(p), dnoise_reference(p)));
}
