//! Integrators: how a pixel's colour is computed from rays. The whole-ray algorithm of POV-Ray 3.7 is
//! [`trace::Tracer`].

pub mod area;
pub mod trace;
