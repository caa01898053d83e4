//! Polynomial roots for ray–surface equations: a cancellation-free quadratic and a real-root
//! isolator for higher degrees (roots of the derivative split the interval into monotone pieces).

/// Real roots of `a t² + b t + c = 0` in ascending order (a linear equation when `a` is 0). A tiny
/// but non-zero `a` needs no special case: the cancellation-free form gives the near root `c/q` ≈
/// `−c/b` and a far one. (Comparing `a` with `|b| + |c|` mixed terms of different units and, at a
/// scale of 1e6, took steep rays past a cylinder for linear ones: false shadows.)
pub fn quadratic(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    if a == 0.0 {
        if b == 0.0 {
            return None;
        }
        let t = -c / b;
        return Some((t, t));
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let (r0, r1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    Some(if r0 <= r1 { (r0, r1) } else { (r1, r0) })
}

/// Evaluates a polynomial with coefficients highest degree first.
pub fn eval(coeffs: &[f64], x: f64) -> f64 {
    coeffs.iter().fold(0.0, |acc, &c| acc * x + c)
}

fn derivative(coeffs: &[f64]) -> Vec<f64> {
    let n = coeffs.len() - 1;
    coeffs[..n]
        .iter()
        .enumerate()
        .map(|(i, &c)| c * (n - i) as f64)
        .collect()
}

/// All real roots in `[lo, hi]`, ascending (coefficients highest degree first). Simple roots are found
/// to full precision; a double root that only touches zero may be missed (a grazing hit): see
/// [`roots_in_touching`].
pub fn roots_in(coeffs: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    roots_in_touching(coeffs, None, lo, hi)
}

/// [`roots_in`], also counting touching (double) roots: a critical point where the polynomial does
/// not change sign but its value is within its own rounding error of zero. `magnitudes[i]` bounds
/// the size of the terms coefficient `i` was computed from (a coefficient that came out small by
/// cancellation still carries the rounding of its big terms); `None` counts no touching roots.
pub fn roots_in_touching(coeffs: &[f64], magnitudes: Option<&[f64]>, lo: f64, hi: f64) -> Vec<f64> {
    let mut c = coeffs;
    let mut m = magnitudes;
    while c.len() > 1 && c[0] == 0.0 {
        c = &c[1..];
        m = m.map(|m| &m[m.len().saturating_sub(c.len())..]);
    }
    match c.len() {
        0 | 1 => Vec::new(),
        2 => {
            let t = -c[1] / c[0];
            if t >= lo && t <= hi {
                vec![t]
            } else {
                Vec::new()
            }
        }
        3 => match quadratic(c[0], c[1], c[2]) {
            None => Vec::new(),
            Some((a, b)) => {
                let mut v = Vec::new();
                if a >= lo && a <= hi {
                    v.push(a);
                }
                if b >= lo && b <= hi && b != a {
                    v.push(b);
                }
                v
            }
        },
        _ => {
            let d = derivative(c);
            let mut points = vec![lo];
            points.extend(roots_in(&d, lo, hi));
            points.push(hi);
            let windows: Vec<Option<f64>> = points
                .windows(2)
                .map(|w| bracketed(c, &d, w[0], w[1]))
                .collect();
            let mut roots: Vec<f64> = Vec::new();
            for (i, found) in windows.iter().enumerate() {
                if let Some(r) = *found
                    && roots.last().is_none_or(|&l| r > l)
                {
                    roots.push(r);
                }
                // `points[i + 1]` is a critical point: a touching root when no sign change is on
                // either side and the value there is lost in rounding.
                let touching = i + 1 < windows.len()
                    && found.is_none()
                    && windows[i + 1].is_none()
                    && m.is_some_and(|m| {
                        let x = points[i + 1];
                        eval(c, x).abs() <= evaluation_bound(m, x)
                    });
                if touching && roots.last().is_none_or(|&l| points[i + 1] > l) {
                    roots.push(points[i + 1]);
                }
            }
            roots
        }
    }
}

/// A bound on the rounding error of a polynomial's value at `x` whose coefficients were computed
/// from terms of sizes `magnitudes` (a few roundings each) and which is evaluated by Horner's rule.
fn evaluation_bound(magnitudes: &[f64], x: f64) -> f64 {
    let n = magnitudes.len() as f64;
    let size = magnitudes
        .iter()
        .fold(0.0, |acc: f64, &m| acc * x.abs() + m.abs());
    8.0 * (n + 2.0) * f64::EPSILON * size
}

/// The root of `c` (derivative `d`) in `[a, b]`, where it is monotone, if its ends differ in sign
/// (safeguarded Newton/bisection from a false-position first guess).
pub(crate) fn bracketed(c: &[f64], d: &[f64], mut a: f64, mut b: f64) -> Option<f64> {
    let mut fa = eval(c, a);
    let fb = eval(c, b);
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if (fa > 0.0) == (fb > 0.0) {
        return None;
    }
    // The first guess by false position (inside the bracket, and far closer than its middle
    // when the bracket is long and the polynomial smooth over it).
    let mut x = a - fa * (b - a) / (fb - fa);
    if !(x > a && x < b) {
        x = 0.5 * (a + b);
    }
    for _ in 0..100 {
        let fx = eval(c, x);
        if fx == 0.0 {
            return Some(x);
        }
        if (fx > 0.0) == (fa > 0.0) {
            a = x;
            fa = fx;
        } else {
            b = x;
        }
        let dx = eval(d, x);
        let newton = x - fx / dx;
        let next = if dx != 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - x).abs() <= 1e-15 * x.abs().max(1.0) || b - a <= 1e-15 * a.abs().max(1.0) {
            return Some(next);
        }
        x = next;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_is_stable() {
        // (t − 1e-8)(t − 1e8): the small root must not be lost to cancellation.
        let (a, b) = quadratic(1.0, -(1e8 + 1e-8), 1.0).unwrap();
        assert!((a - 1e-8).abs() < 1e-20 && (b - 1e8).abs() < 1e-6);
    }

    #[test]
    fn quartic_roots() {
        // (t−1)(t−2)(t−3)(t−4) = t⁴ − 10t³ + 35t² − 50t + 24
        let r = roots_in(&[1.0, -10.0, 35.0, -50.0, 24.0], 0.0, 10.0);
        assert_eq!(r.len(), 4);
        for (x, e) in r.iter().zip([1.0, 2.0, 3.0, 4.0]) {
            assert!((x - e).abs() < 1e-12, "{x}");
        }
        assert_eq!(
            roots_in(&[1.0, 0.0, 0.0, 0.0, 1.0], -10.0, 10.0),
            Vec::<f64>::new()
        );
    }
}
