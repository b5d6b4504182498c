//! # quadshade-harness
//!
//! The host side of quadshade: f64 references, scenes, accuracy and speed
//! reports, charts and the command line. Everything measured here runs the
//! core's own code; the references are written once, in f64, here.

pub mod ops;
pub mod reference;
