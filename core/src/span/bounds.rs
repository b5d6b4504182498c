//! Worst-case arithmetic error of every span method, and the segment
//! exponent a budget allows.
//!
//! Two parts add up, each in raw Q16.16 units (2^-16 LSB):
//!
//! 1. **The method against formula (2) on the quantised coefficients.**
//!    Every exact method ((2), (9), (3), (5), (7), (8), optimised (8),
//!    forward difference, bisection-K, segments-0) is bit-exact: 0, by the
//!    wrapping argument of [`crate::intensity`] and the span guard.
//!    `segments-K` draws on a piece of `h = 2^j <= 2^k` pixels the chord
//!    of the parabola `A u^2 + ...` through the piece's exact end points;
//!    a chord of a parabola is off by `|A| t (h - t) <= |A| h^2 / 4` at
//!    `t` pixels into the piece, and the DDA's floor adds less than 1:
//!    at most `|A| 2^(2k-2) + 1`.
//! 2. **The quantised coefficients against the real ones.** Each is
//!    rounded half up, so off by at most half an ulp: `(u, v)` pixels
//!    from the point they were rounded at, the surface is off by at most
//!    `(u^2 + v^2 + |u v| + |u| + |v| + 1) / 2` raw (docs/method.md
//!    section 5: 0.5 LSB at 256 px, 128 LSB at 4096 px). That point is the
//!    local origin for block-float fits, and corner 0 for the exact fits
//!    of triangles under 128 px, which add half a raw step per origin term
//!    of `D`, `E` and `F` ([`crate::quadric`]'s fit). Re-seeding cannot
//!    remove this part; only wider coefficients can ([`super::wide`]).
//!
//! `tests/span_bounds.rs` checks part 1 on random quadrics and spans to
//! 4096 px; `tests/fit_reference.rs` checks part 2 against f64.

use super::method::{SpanMethod, AUTO_SEGMENT_BUDGET};
use super::segment::MAX_K;
use super::wide::WIDE_BOUND;

/// Largest error of `method` against formula (2) on the same quantised
/// coefficients, raw, for a surface with `u^2` coefficient `a` (raw).
#[must_use]
pub fn method_bound(method: SpanMethod, a: i32) -> i64 {
    match method {
        SpanMethod::Segments { k } if k > 0 => {
            (i64::from(a).abs() << (2 * u32::from(k))).div_euclid(4) + 1
        }
        SpanMethod::SegmentsAuto => {
            let k = segment_exponent_for(a, AUTO_SEGMENT_BUDGET);
            method_bound(SpanMethod::Segments { k: k as u8 }, a)
        }
        // Against its own wide surface (see `wide`); on a Q16.16 surface
        // its seeds are exact and so are its bits.
        SpanMethod::Wide => WIDE_BOUND,
        _ => 0,
    }
}

/// Largest error of the quantised coefficients at local `(u, v)`, in
/// units of half a raw step (2^-17 LSB).
#[must_use]
pub fn quantisation_bound(u: i32, v: i32) -> i64 {
    let (u, v) = (i64::from(u).abs(), i64::from(v).abs());
    u * u + v * v + u * v + u + v + 1
}

/// The longest segment exponent whose linear inside keeps `segments-K`
/// within `budget` raw of the exact quadric for a surface with `u^2`
/// coefficient `a`: the largest `k <= MAX_K` with `|a| 2^(2k-2) + 1 <=
/// budget`, or 0 (segments of one pixel, exact) when none is.
///
/// ```
/// use quadshade::span::bounds::segment_exponent_for;
/// // 1/16 LSB = 4096 raw. A = 1 raw: 2^(2k-2) + 1 <= 4096 up to k = 6.
/// assert_eq!(segment_exponent_for(1, 4096), 6);
/// assert_eq!(segment_exponent_for(0, 4096), 12);
/// assert_eq!(segment_exponent_for(1 << 20, 4096), 0);
/// ```
#[must_use]
pub fn segment_exponent_for(a: i32, budget: i64) -> u32 {
    (1..=MAX_K as u8)
        .rev()
        .find(|&k| method_bound(SpanMethod::Segments { k }, a) <= budget)
        .map_or(0, u32::from)
}
