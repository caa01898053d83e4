//! Colours as POV-Ray has them: five components, red, green, blue, filter and transmit.

use std::ops::{Add, Div, Mul, Sub};

/// A POV-Ray colour `<r, g, b, filter, transmit>`. Components are the raw scene numbers (no gamma).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Color {
    pub r: f64,
    pub g: f64,
    pub b: f64,
    pub f: f64,
    pub t: f64,
}

impl Color {
    /// Black, opaque.
    pub const BLACK: Color = Color {
        r: 0.0,
        g: 0.0,
        b: 0.0,
        f: 0.0,
        t: 0.0,
    };
    /// White, opaque.
    pub const WHITE: Color = Color {
        r: 1.0,
        g: 1.0,
        b: 1.0,
        f: 0.0,
        t: 0.0,
    };

    /// An opaque colour.
    pub const fn rgb(r: f64, g: f64, b: f64) -> Color {
        Color {
            r,
            g,
            b,
            f: 0.0,
            t: 0.0,
        }
    }

    /// All five components.
    pub const fn rgbft(r: f64, g: f64, b: f64, f: f64, t: f64) -> Color {
        Color { r, g, b, f, t }
    }

    /// A float promoted to a colour the way POV-Ray promotes it in colour expressions: all five components.
    pub const fn splat5(v: f64) -> Color {
        Color {
            r: v,
            g: v,
            b: v,
            f: v,
            t: v,
        }
    }

    /// The components as an array `[r, g, b, f, t]`.
    pub fn to_array(self) -> [f64; 5] {
        [self.r, self.g, self.b, self.f, self.t]
    }

    /// From `[r, g, b, f, t]`.
    pub fn from_array(a: [f64; 5]) -> Color {
        Color {
            r: a[0],
            g: a[1],
            b: a[2],
            f: a[3],
            t: a[4],
        }
    }

    /// The rgb part.
    pub fn rgb_vec(self) -> glam::DVec3 {
        glam::DVec3::new(self.r, self.g, self.b)
    }

    /// What a shadow ray's light is multiplied by where it crosses a surface of this colour
    /// (`rgb * filter + transmit`): one expression for the filtered-shadow walk and the
    /// constant filters lowering records for it, so both give the same bits.
    #[inline]
    pub fn shadow_filter(self) -> glam::DVec3 {
        self.rgb_vec() * self.f + glam::DVec3::splat(self.t)
    }

    /// POV-Ray's own luminance (`0.297 r + 0.589 g + 0.114 b`), used wherever it reduces a colour to one number.
    pub fn gray(self) -> f64 {
        gray(self.rgb_vec())
    }

    /// Component-wise linear interpolation (colour maps blend all five components).
    pub fn lerp(self, other: Color, s: f64) -> Color {
        self + (other - self) * s
    }
}

/// POV-Ray's luminance weights applied to an rgb vector.
pub fn gray(c: glam::DVec3) -> f64 {
    0.297 * c.x + 0.589 * c.y + 0.114 * c.z
}

impl Add for Color {
    type Output = Color;
    fn add(self, o: Color) -> Color {
        Color::from_array(std::array::from_fn(|i| {
            self.to_array()[i] + o.to_array()[i]
        }))
    }
}

impl Sub for Color {
    type Output = Color;
    fn sub(self, o: Color) -> Color {
        Color::from_array(std::array::from_fn(|i| {
            self.to_array()[i] - o.to_array()[i]
        }))
    }
}

impl Mul<f64> for Color {
    type Output = Color;
    fn mul(self, s: f64) -> Color {
        Color::from_array(self.to_array().map(|c| c * s))
    }
}

impl Mul for Color {
    type Output = Color;
    fn mul(self, o: Color) -> Color {
        Color::from_array(std::array::from_fn(|i| {
            self.to_array()[i] * o.to_array()[i]
        }))
    }
}

impl Div<f64> for Color {
    type Output = Color;
    fn div(self, s: f64) -> Color {
        Color::from_array(self.to_array().map(|c| c / s))
    }
}
