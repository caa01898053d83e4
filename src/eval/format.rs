//! C-style number formatting and parsing as POV-Ray's string functions use them.

/// `printf("%<L>.<P>f", v)` as `str(v, L, P)` builds it: `L > 0` is a width, `L < 0` a zero-padded
/// width `|L|`, `L = 0` no width; `P < 0` leaves the precision at printf's default of 6. Rust's float
/// formatting is exact with ties to even, as glibc's printf is.
pub fn printf_f(v: f64, width: i32, precision: i32) -> String {
    let prec = if precision < 0 {
        6
    } else {
        precision.min(1000) as usize
    };
    if !v.is_finite() {
        // glibc prints the sign of a NaN too (`pow(-8, 1/3)` gives "-nan" in POV-Ray).
        let s = if v.is_nan() {
            if v.is_sign_negative() {
                "-nan".to_string()
            } else {
                "nan".to_string()
            }
        } else if v > 0.0 {
            "inf".to_string()
        } else {
            "-inf".to_string()
        };
        let w = width.unsigned_abs() as usize;
        return format!("{s:>w$}");
    }
    let w = width.unsigned_abs().min(1000) as usize;
    if width < 0 {
        format!("{v:0w$.prec$}")
    } else {
        format!("{v:w$.prec$}")
    }
}

/// C's `atof`: the longest numeric prefix after leading white space, 0 when there is none.
pub fn atof(s: &str) -> f64 {
    let t = s.trim_start();
    let b = t.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
    }
    if i == digits_start || (i == digits_start + 1 && b[digits_start] == b'.') {
        return 0.0;
    }
    let mut end = i;
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let exp_start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_start {
            end = j;
        }
    }
    t[..end].parse().unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printf_matches_povray_examples() {
        // Values from the semantics reference (verified with POV-Ray's str()).
        assert_eq!(printf_f(5.0, 3, 0), "  5");
        assert_eq!(printf_f(5.0, -3, 0), "005");
        assert_eq!(printf_f(1.5, 0, -1), "1.500000");
        assert_eq!(printf_f(2.5, 0, 0), "2");
        assert_eq!(printf_f(-1.5, 0, 0), "-2");
        assert_eq!(printf_f(-1.5, -8, 3), "-001.500");
    }

    #[test]
    fn atof_takes_the_numeric_prefix() {
        assert_eq!(atof("  12.5abc"), 12.5);
        assert_eq!(atof("-3e2"), -300.0);
        assert_eq!(atof("1e"), 1.0);
        assert_eq!(atof("abc"), 0.0);
        assert_eq!(atof("."), 0.0);
        assert_eq!(atof(".5"), 0.5);
    }
}
