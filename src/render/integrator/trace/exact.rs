//! Cheaper forms of glam's vector tests with the same results, for the shading hot path.
//!
//! glam's `is_finite` and `try_normalize` test each component's exponent bits in a chain of
//! branches (about 40 instructions a hit in `Tracer::surface`, callgrind); these use two compares
//! or a sum of differences instead. Property tests compare them with glam's on special values.

use glam::DVec3;

/// `v.is_finite()`: `x − x` is zero for a finite `x` and NaN for an infinite or NaN one, and a
/// sum with a NaN term is NaN.
#[inline(always)]
// `v - v` is the test itself, not a slip.
#[allow(clippy::eq_op)]
pub(super) fn all_finite(v: DVec3) -> bool {
    let d = v - v;
    d.x + d.y + d.z == 0.0
}

/// `v.try_normalize()`: glam takes the reciprocal length and accepts it when it is finite and
/// positive, that is when `0 < rcp < ∞` (NaN fails both compares).
#[inline(always)]
pub(super) fn try_normalize(v: DVec3) -> Option<DVec3> {
    let rcp = v.length_recip();
    if rcp > 0.0 && rcp < f64::INFINITY {
        Some(v * rcp)
    } else {
        None
    }
}

/// `v.try_normalize().filter(|n| n.is_finite())`: a vector scaled by its finite reciprocal length
/// has components of magnitude about one at most, so the filter never rejects one.
#[inline(always)]
pub(super) fn try_normalize_finite(v: DVec3) -> Option<DVec3> {
    try_normalize(v)
}

#[cfg(test)]
mod tests {
    use glam::DVec3;
    use proptest::prelude::*;

    fn coordinate() -> impl Strategy<Value = f64> {
        prop_oneof![
            any::<f64>(),
            -1e3..1e3f64,
            prop::sample::select(vec![
                0.0,
                -0.0,
                1.0,
                f64::MIN_POSITIVE,
                5e-324,
                1e-160,
                1e-170,
                1e154,
                1e160,
                f64::MAX,
                -f64::MAX,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
            ]),
        ]
    }

    fn vector() -> impl Strategy<Value = DVec3> {
        (coordinate(), coordinate(), coordinate()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    fn bits(v: Option<DVec3>) -> Option<[u64; 3]> {
        v.map(|v| v.to_array().map(f64::to_bits))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        #[test]
        fn the_tests_are_glams(v in vector()) {
            prop_assert_eq!(super::all_finite(v), v.is_finite(), "{:?}", v);
            prop_assert_eq!(bits(super::try_normalize(v)), bits(v.try_normalize()), "{:?}", v);
            prop_assert_eq!(
                bits(super::try_normalize_finite(v)),
                bits(v.try_normalize().filter(|n| n.is_finite())),
                "{:?}",
                v
            );
        }
    }
}
