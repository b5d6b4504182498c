//! # quadshade-harness
//!
//! The host side of quadshade: f64 references, scenes, accuracy and speed
//! reports, charts and the command line. Everything measured here runs the
//! core's own code; the references are written once, in f64, here.

pub mod animate;
pub mod baseline;
pub mod bound_tightness;
pub mod charts;
pub mod firmware_check;
pub mod fixed_hash;
pub mod framebuffer;
pub mod hostile_input;
pub mod images;
pub mod mesh;
pub mod metrics;
pub mod modes;
pub mod obj;
pub mod ops;
pub mod ownership;
pub mod peer_euc;
pub mod picture;
pub mod reference;
pub mod render;
pub mod report;
pub mod scene_file;
pub mod scene_report;
pub mod scenes;
pub mod stability;
pub mod stress;
pub mod tri_render;
pub mod trifile;
pub mod xorshift;
