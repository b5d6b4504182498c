//! Span filling: one scanline run of a triangle, by any method of the paper.
//!
//! [`fill_span`] writes `out.len()` intensities of row `v` from column `u0`
//! (local coordinates of the [`Quadric`](crate::quadric::Quadric)) with a [`SpanMethod`]. Every
//! method works on raw Q16.16 bits with wrapping adds and shifts through an
//! [`Alu`](crate::alu::Alu); the exact methods ((3), (5), (7), (8), optimised (8), forward
//! difference, bisection) give exactly the bits of formula (2) evaluated
//! on the quantised coefficients, `Segments` differs by its linear
//! interpolation only.
//!
//! # The guard
//!
//! Wrapping arithmetic is exact modulo 2^32, so the only way to go wrong is
//! a true value outside `i32`, or a right shift of a sum that wrapped.
//! Before a span runs, the guard checks that the parabola `I(u)` stays
//! within `±2^30` raw (±16384 LSB) over every column the method touches,
//! including the end point of the last segment, one pixel past the span
//! (the extremum of a parabola over an interval is at an end or at its
//! vertex: three exact `i64` evaluations). A span that fails takes the
//! safe path: formula (2) in `i64`, saturated per pixel. Nothing wraps
//! silently. [`CheckedQuadric`] hoists that check to once per triangle.

//!
//! | file | what |
//! |---|---|
//! | `method.rs` | [`SpanMethod`]: which recurrence, and its name |
//! | `recurrence.rs` | formulas (2), (3), (5), (7), (8), (9) and forward differences along a span |
//! | `segment.rs` | 2^k segments: the jump, linear and bisection insides |
//! | `wide.rs` | long spans within 1/16 LSB from 40-bit coefficients |
//! | `guard.rs` | the range proof and the saturated safe path |
//! | `fill.rs` | [`fill_span`], [`fill_linear`], [`CheckedQuadric`] |
//! | `bounds.rs` | every method's worst-case error |

pub mod bounds;
mod fill;
mod guard;
mod method;
mod recurrence;
mod segment;
pub mod wide;

pub use fill::{fill_linear, fill_span, run_method, CheckedQuadric};
pub use guard::{SpanError, SpanPath, COORD_LIMIT, SAFE_LIMIT};
pub use method::{SpanMethod, AUTO_SEGMENT_BUDGET};
pub use recurrence::{
    first_difference, step_cubic, step_cubic_shift, step_first, step_second, step_third,
};
pub use segment::{Jump, MAX_K};
