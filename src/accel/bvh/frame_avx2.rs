//! [`BoxRay::in_frame`] with the three axes in AVX2 lanes: the same roundings and tests, so the
//! same [`FrameRay`] bit for bit.
//!
//! What we measured (callgrind, the `spheres_10k` bench scene at 1024x768, one thread): the
//! scalar form (six directed f32 roundings with their branches, the per-axis `fast` test and the
//! struct) cost about 110 instructions a ray, camera and shadow rays alike; that is about 5% of
//! the whole process for a scene whose rays make only four node tests.

use std::arch::x86_64::*;

use super::{BoxRay, FAST_INV_MAX, FAST_INV_MIN, FAST_ORIGIN_MAX, Frame, FrameRay};

/// [`BoxRay::in_frame`] in AVX2.
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn in_frame(ray: &BoxRay, frame: &Frame) -> FrameRay {
    let [ox, oy, oz] = ray.org;
    let [cx, cy, cz] = frame.centre;
    let [ix, iy, iz] = ray.inv;
    let neg = ray.neg;
    let mut org = [0.0f64; 4];
    let mut near = [0.0f32; 4];
    let mut far = [0.0f32; 4];
    let mut inv32 = [0.0f32; 4];
    let fast;
    // SAFETY: the caller guarantees AVX2; the stores write four lanes into four-lane arrays.
    unsafe {
        let o = _mm256_sub_pd(
            _mm256_setr_pd(ox, oy, oz, 0.0),
            _mm256_setr_pd(cx, cy, cz, 0.0),
        );
        let inv = _mm256_setr_pd(ix, iy, iz, 0.0);
        let abs = _mm256_castsi256_pd(_mm256_set1_epi64x(i64::MAX));
        let (ao, ai) = (_mm256_and_pd(o, abs), _mm256_and_pd(inv, abs));
        // |o| ≤ 10³⁰ and (|inv| = ∞ or 10⁻³⁰ ≤ |inv| ≤ 10³⁰); ordered, so NaN fails as in scalar.
        let ok = _mm256_and_pd(
            _mm256_cmp_pd::<_CMP_LE_OQ>(ao, _mm256_set1_pd(FAST_ORIGIN_MAX)),
            _mm256_or_pd(
                _mm256_cmp_pd::<_CMP_EQ_OQ>(ai, _mm256_set1_pd(f64::INFINITY)),
                _mm256_and_pd(
                    _mm256_cmp_pd::<_CMP_GE_OQ>(ai, _mm256_set1_pd(FAST_INV_MIN)),
                    _mm256_cmp_pd::<_CMP_LE_OQ>(ai, _mm256_set1_pd(FAST_INV_MAX)),
                ),
            ),
        );
        fast = _mm256_movemask_pd(ok) & 7 == 7;

        // `f32_up` and `f32_down` per lane: the nearest f32, stepped one f32 away from the f64
        // where it lies on the wrong side (from ±0 to the smallest subnormal of that side).
        let r = _mm256_cvtpd_ps(o);
        let back = _mm256_cvtps_pd(r);
        let pick = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
        let narrow = |m: __m256d| {
            _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(m), pick))
        };
        let below = narrow(_mm256_cmp_pd::<_CMP_LT_OQ>(back, o));
        let above = narrow(_mm256_cmp_pd::<_CMP_GT_OQ>(back, o));
        let b = _mm_castps_si128(r);
        // +1 on the bits of a positive f32, −1 on a negative one: one step away from zero.
        let step = _mm_or_si128(_mm_srai_epi32::<31>(b), _mm_set1_epi32(1));
        let zero = _mm_castps_si128(_mm_cmpeq_ps(r, _mm_setzero_ps()));
        let succ = _mm_blendv_epi8(_mm_add_epi32(b, step), _mm_set1_epi32(1), zero);
        let pred = _mm_blendv_epi8(
            _mm_sub_epi32(b, step),
            _mm_set1_epi32(0x8000_0001u32 as i32),
            zero,
        );
        let up = _mm_blendv_epi8(b, succ, below);
        let down = _mm_blendv_epi8(b, pred, above);
        let negative = _mm_setr_epi32(
            -i32::from(neg[0]),
            -i32::from(neg[1]),
            -i32::from(neg[2]),
            0,
        );
        _mm256_storeu_pd(org.as_mut_ptr(), o);
        _mm_storeu_ps(
            near.as_mut_ptr(),
            _mm_castsi128_ps(_mm_blendv_epi8(up, down, negative)),
        );
        _mm_storeu_ps(
            far.as_mut_ptr(),
            _mm_castsi128_ps(_mm_blendv_epi8(down, up, negative)),
        );
        _mm_storeu_ps(inv32.as_mut_ptr(), _mm256_cvtpd_ps(inv));
    }
    let plane = |axis: usize, n: bool| 2 * axis + n as usize;
    FrameRay {
        org: [org[0], org[1], org[2]],
        inv: ray.inv,
        o_near: [near[0], near[1], near[2]],
        o_far: [far[0], far[1], far[2]],
        inv32: [inv32[0], inv32[1], inv32[2]],
        near_plane: [plane(0, neg[0]), plane(1, neg[1]), plane(2, neg[2])],
        far_plane: [plane(0, !neg[0]), plane(1, !neg[1]), plane(2, !neg[2])],
        fast,
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;
    use proptest::prelude::*;

    use super::super::{BoxRay, Frame, FrameRay, Ray};

    fn bits(f: &FrameRay) -> Vec<u64> {
        let mut v: Vec<u64> = f.org.iter().chain(&f.inv).map(|x| x.to_bits()).collect();
        for a in [&f.o_near, &f.o_far, &f.inv32] {
            v.extend(a.iter().map(|x| u64::from(x.to_bits())));
        }
        v.extend(f.near_plane.iter().chain(&f.far_plane).map(|&p| p as u64));
        v.push(u64::from(f.fast));
        v
    }

    /// Coordinates where the roundings differ: exact f32 values and their f64 neighbours, signed
    /// zeros, subnormals, values beyond the f32 range and beyond the `fast` limits, NaN, ∞.
    fn coordinate() -> impl Strategy<Value = f64> {
        prop_oneof![
            -1.0e3..1.0e3f64,
            any::<f32>().prop_map(f64::from),
            (any::<f32>(), -2i64..=2).prop_map(|(x, d)| {
                f64::from_bits((f64::from(x).to_bits() as i64).wrapping_add(d) as u64)
            }),
            any::<f64>(),
            prop::sample::select(vec![
                0.0,
                -0.0,
                1.0e-45,
                -1.0e-45,
                1.0e-320,
                f64::from(f32::MAX) * 1.0000001,
                -f64::from(f32::MAX) * 1.0000001,
                1.0e30,
                1.0000001e30,
                1.0e-30,
                0.9999999e-30,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
            ]),
        ]
    }

    fn vector() -> impl Strategy<Value = DVec3> {
        (coordinate(), coordinate(), coordinate()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        #[test]
        fn avx2_frame_ray_is_the_scalar_one(
            origin in vector(),
            dir in vector(),
            centre in vector(),
        ) {
            if !std::arch::is_x86_feature_detected!("avx2") {
                eprintln!("skipped: the CPU has no AVX2");
                return Ok(());
            }
            let ray = BoxRay::new(&Ray::new(origin, dir));
            let frame = Frame { centre: centre.to_array(), pad: 0.0 };
            // SAFETY: the CPU has AVX2.
            let simd = unsafe { super::in_frame(&ray, &frame) };
            let scalar = ray.in_frame_scalar(&frame);
            prop_assert_eq!(bits(&simd), bits(&scalar), "{:?} {:?} {:?}", origin, dir, centre);
        }
    }
}
