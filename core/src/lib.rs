//! # quadshade
//!
//! Near-Phong smooth shading at near-Gouraud cost, for microcontroller
//! displays. The method (Romanyuk, Dudnyk, Ozerchuk 2021; `METHOD.md`):
//!
//! 1. light each triangle at six nodes, its vertices and edge midpoints;
//! 2. fit the second-order surface `I = Ax^2 + By^2 + Cxy + Dx + Ey + F`
//!    through them ([`Quadric::fit`]), in integers;
//! 3. fill each scanline by the paper's multiplication-free recurrences
//!    ([`fill_span`], [`SpanMethod`]) in Q16.16 ([`Intensity`]), bit-exact.
//!
//! `#![no_std]`, no allocation, no float in the fit or in any span filler.
#![no_std]
#![deny(missing_docs)]
#![deny(unsafe_code)]
#![deny(missing_debug_implementations)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod alu;
pub mod intensity;
pub mod point;
pub mod quadric;
pub mod span;

#[cfg(feature = "op-count")]
pub use alu::Counting;
pub use alu::{Alu, OpCounts, Wrapping};
pub use intensity::Intensity;
pub use point::SubpixelPoint;
pub use quadric::{FitError, Nodes, Quadric};
pub use span::{fill_span, CheckedQuadric, SpanError, SpanMethod, SpanPath};
