//! Lowered patterns: a pattern function, its placement and value modifiers (semantics reference §4.2).
//!
//! New patterns are added as variants of [`PatternFn`] with their evaluation in [`PatternFn::eval`].

use glam::{DAffine3, DVec3};

/// Wave forms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Wave {
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    Poly(f64),
}

/// The pattern functions the renderer evaluates.
#[derive(Debug, Clone, PartialEq)]
pub enum PatternFn {
    /// 3-D checker: 0 or 1.
    Checker,
    /// `gradient V` with `V` normalized.
    Gradient(DVec3),
    /// `onion`.
    Onion,
    /// `spherical`.
    Spherical,
    /// `leopard`.
    Leopard,
    /// `radial`.
    Radial,
    /// A pattern that cannot be evaluated yet (lowering has warned): constant 0.
    Constant(f64),
}

impl PatternFn {
    /// Whether the value is a blend-list index (no frequency, phase or wave).
    pub fn is_discrete(&self) -> bool {
        matches!(self, PatternFn::Checker)
    }

    /// The raw value at a point in pattern space.
    pub fn eval(&self, p: DVec3) -> f64 {
        match self {
            PatternFn::Checker => {
                const E: f64 = 1e-10;
                let k = (p.x + E).floor() + (p.y + E).floor() + (p.z + E).floor();
                if k.rem_euclid(2.0) == 0.0 { 0.0 } else { 1.0 }
            }
            PatternFn::Gradient(v) => {
                let x = p.dot(*v);
                if x > 1.0 { x % 1.0 } else { x }
            }
            PatternFn::Onion => p.length().fract(),
            PatternFn::Spherical => (1.0 - p.length()).clamp(0.0, 1.0),
            PatternFn::Leopard => {
                let s = (p.x.sin() + p.y.sin() + p.z.sin()) / 3.0;
                s * s
            }
            PatternFn::Radial => {
                let v = 0.25 + (p.x.atan2(p.z) + std::f64::consts::PI) / std::f64::consts::TAU;
                v.fract()
            }
            PatternFn::Constant(v) => *v,
        }
    }
}

/// A placed pattern with its value modifiers.
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern {
    pub func: PatternFn,
    /// Render space → pattern space (`None`: identity).
    pub pattern_from_render: Option<DAffine3>,
    pub frequency: f64,
    pub phase: f64,
    pub wave: Wave,
}

impl Pattern {
    /// A pattern with default modifiers.
    pub fn new(func: PatternFn) -> Pattern {
        Pattern {
            func,
            pattern_from_render: None,
            frequency: 1.0,
            phase: 0.0,
            wave: Wave::Ramp,
        }
    }

    /// The value at a render-space point, after frequency, phase and wave.
    pub fn value(&self, p: DVec3) -> f64 {
        let q = match &self.pattern_from_render {
            Some(m) => m.transform_point3(p),
            None => p,
        };
        let v = self.func.eval(q);
        if self.func.is_discrete() {
            return v;
        }
        apply_wave(v, self.frequency, self.phase, self.wave)
    }
}

/// Frequency/phase wrap and the wave form (§4.2).
pub fn apply_wave(v: f64, frequency: f64, phase: f64, wave: Wave) -> f64 {
    let mut v = v;
    if frequency != 0.0 {
        v = (v * frequency + phase) % 1.00001;
    }
    if v < 0.0 {
        v -= v.floor();
    }
    match wave {
        Wave::Ramp => v,
        Wave::Triangle => {
            let f = v - v.floor();
            if f < 0.5 { 2.0 * f } else { 2.0 * (1.0 - f) }
        }
        Wave::Sine => {
            let f = ((v - v.floor()) * 50000.0).round() / 50000.0;
            (1.0 + (std::f64::consts::TAU * f).sin()) * 0.5
        }
        Wave::Scallop => {
            let f = ((v - v.floor()) * 50000.0).round() / 50000.0;
            (std::f64::consts::PI * f).sin().abs()
        }
        Wave::Cubic => v * v * (3.0 - 2.0 * v),
        Wave::Poly(e) => v.powf(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checker_cells_are_half_open() {
        let c = PatternFn::Checker;
        // §4.3: on z = 0, (0.25, 0.25) is the first colour, (−0.25, 0.25) the second.
        assert_eq!(c.eval(DVec3::new(0.25, 0.25, 0.0)), 0.0);
        assert_eq!(c.eval(DVec3::new(-0.25, 0.25, 0.0)), 1.0);
        // A point exactly on x = 1 belongs to the cell above: [1, 2).
        assert_eq!(c.eval(DVec3::new(1.0, 0.5, 0.5)), 1.0);
        assert_eq!(c.eval(DVec3::new(1.0 - 1e-9, 0.5, 0.5)), 0.0);
        assert_eq!(c.eval(DVec3::new(-1.0, 0.0, 0.0)), 1.0);
        assert_eq!(c.eval(DVec3::new(-1.0, -1.0, 0.0)), 0.0);
    }

    #[test]
    fn gradient_wraps_negative_values() {
        // §4.2 ✔: gradient x at x = −1.75, −1.25 → 0.25, 0.75.
        let p = Pattern::new(PatternFn::Gradient(DVec3::X));
        assert!((p.value(DVec3::new(-1.75, 0.0, 0.0)) - 0.25).abs() < 1e-4);
        assert!((p.value(DVec3::new(-1.25, 0.0, 0.0)) - 0.75).abs() < 1e-4);
    }
}
