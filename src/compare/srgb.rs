//! The sRGB transfer curve (IEC 61966-2-1), as POV-Ray writes it with the default `File_Gamma`.

/// sRGB-encoded value in [0,1] → linear light. Values outside [0,1] are clamped first.
pub fn decode(encoded: f32) -> f32 {
    let c = encoded.clamp(0.0, 1.0);
    if c < 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light → sRGB-encoded value in [0,1]. Values outside [0,1] are clamped first (NaN → 0).
pub fn encode(linear: f32) -> f32 {
    let c = if linear.is_nan() {
        0.0
    } else {
        linear.clamp(0.0, 1.0)
    };
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_povray_8bit_values() {
        // Measured POV-Ray outputs for linear inputs (semantics reference §2.2).
        let cases = [
            (0.01, 25),
            (0.05, 63),
            (0.1, 89),
            (0.2, 124),
            (0.3, 149),
            (0.5, 188),
            (0.7, 218),
            (0.8, 231),
            (0.9, 243),
        ];
        for (linear, byte) in cases {
            let v = (encode(linear) * 255.0 + 0.5).floor() as u32;
            assert_eq!(v, byte, "linear {linear}");
        }
    }

    #[test]
    fn round_trip_and_monotonic() {
        let mut previous = -1.0;
        for i in 0..=1000 {
            let x = i as f32 / 1000.0;
            let e = encode(x);
            assert!(e > previous || x == 0.0, "not increasing at {x}");
            previous = e;
            assert!((decode(e) - x).abs() < 1e-5, "round trip at {x}");
        }
        assert_eq!(encode(0.0), 0.0);
        assert!((encode(1.0) - 1.0).abs() < 1e-6);
        assert_eq!(encode(f32::NAN), 0.0);
        assert_eq!(encode(2.0), encode(1.0));
    }

    #[test]
    fn curve_is_continuous_at_the_knee() {
        let below = encode(0.003_130_8);
        let above = encode(0.003_130_9);
        assert!((above - below).abs() < 1e-5);
        assert!((decode(0.040_449) - decode(0.040_45)).abs() < 1e-5);
    }
}
