//! The stress suite behind `whitted stress`: numerical robustness figures and bad-input checks.

pub mod bad_input;
