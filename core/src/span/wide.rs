//! Long spans within 1/16 LSB: wide segment end points, Q16.16 inside.
//!
//! Q16.16 coefficients carry up to half a raw step (2^-17 LSB) of rounding
//! each, and formula (2) multiplies that by `u^2`: the arithmetic error of
//! every Q16.16 method grows to tens of LSB at 4096 px (docs/method.md section
//! 5; the report's "Stability"). [`SpanMethod::Wide`] keeps the surface
//! in a [`WideQuadric`] (40 fraction bits, fitted by
//! [`Quadric::fit_wide`](crate::Quadric::fit_wide)) and walks the
//! span in segments of `h = 2^k` pixels:
//!
//! - at the span start the value `I` and the first difference
//!   `d = A (2u + 1) + C v + D` are evaluated exactly in `i128` (once per
//!   span, with multiplies, like every method's seed);
//! - from one segment start to the next both are stepped exactly by the
//!   jump `I(u + h) = I(u) + h d(u) + A h (h - 1)`, `d(u + h) = d(u) + 2 A h`:
//!   shifts and `i128` adds, no multiply;
//! - inside a segment the forward difference `I += d; d += 2A` runs in
//!   Q16.16 (the audited per-pixel loop) from seeds rounded to the nearest
//!   raw step.
//!
//! Error at pixel `j` of a segment against the wide surface: the three
//! rounded seeds give at most `(1 + j + j (j - 1) / 2) / 2` raw
//! ([`inner_bound`]); the wide coefficients' own rounding adds
//! [`quantisation_bound`](super::bounds::quantisation_bound) / 2^25 raw (at most 25 raw anywhere within
//! +-16384 px). [`WIDE_K`] is the longest segment that keeps the sum
//! within [`AUTO_SEGMENT_BUDGET`], 1/16 LSB: `k = 7`, 4065 + 25 raw.

use super::guard::{check_domain, parabola_within, SpanError, SpanPath, COORD_LIMIT, SAFE_LIMIT};
use super::method::{SpanMethod, AUTO_SEGMENT_BUDGET};
use super::recurrence::forward_difference_pixels;
use super::segment::MAX_K;
use crate::alu::{Alu, Wrapping};
use crate::intensity::Intensity;
use crate::quadric::{WideQuadric, WIDE_EXTRA};

/// Largest error of the rounded seeds inside a segment of `2^k` pixels,
/// raw: `ceil((1 + j + j (j - 1) / 2) / 2)` at `j = 2^k - 1`.
#[must_use]
pub const fn inner_bound(k: u32) -> i64 {
    let j = (1i64 << k) - 1;
    (1 + j + j * (j - 1) / 2 + 1) / 2
}

/// Largest error of the wide coefficients' rounding anywhere within
/// `+-COORD_LIMIT` of the origin, raw (rounded up).
#[must_use]
pub const fn wide_quantisation_bound() -> i64 {
    let c = COORD_LIMIT as i64;
    // quantisation_bound counts half raw steps; wide steps are 2^-24 raw.
    (3 * c * c + 2 * c + 1 + (1 << (WIDE_EXTRA + 1)) - 1) >> (WIDE_EXTRA + 1)
}

/// The longest segment exponent whose bound keeps within 1/16 LSB.
pub const WIDE_K: u32 = {
    let mut k = MAX_K;
    while k > 0 && inner_bound(k) + wide_quantisation_bound() > AUTO_SEGMENT_BUDGET {
        k -= 1;
    }
    k
};

/// The bound of [`SpanMethod::Wide`] against the exact surface, raw.
pub const WIDE_BOUND: i64 = inner_bound(WIDE_K) + wide_quantisation_bound();

const _: () = assert!(WIDE_BOUND <= AUTO_SEGMENT_BUDGET);

/// A wide value rounded to the nearest raw step (half up).
fn round(x: i128) -> i128 {
    (x + (1 << (WIDE_EXTRA - 1))) >> WIDE_EXTRA
}

/// Runs the method with the given arithmetic, no guard: the values must
/// stay in Q16.16 over the span (see [`fill_wide`]).
#[inline(always)]
pub fn run_wide<A: Alu>(alu: &mut A, q: &WideQuadric, u0: i32, v: i32, out: &mut [Intensity]) {
    let a = i128::from(q.a);
    let mut i = q.value(u0, v);
    let mut d = a * i128::from(2 * u0 + 1) + i128::from(q.c) * i128::from(v) + i128::from(q.d);
    let two_a = round(2 * a) as i32;
    let jump_i = (a << (2 * WIDE_K)) - (a << WIDE_K);
    let jump_d = a << (WIDE_K + 1);
    for segment in out.chunks_mut(1 << WIDE_K) {
        if let Some((first, rest)) = segment.split_first_mut() {
            let iq = round(i) as i32;
            *first = Intensity::from_bits(iq);
            forward_difference_pixels(alu, iq, round(d) as i32, two_a, rest);
        }
        i += (d << WIDE_K) + jump_i;
        d += jump_d;
    }
}

/// True when the exact surface stays within `SAFE_LIMIT` less the bound
/// at every integer `u` in `first..=last` of row `v`.
fn in_range(q: &WideQuadric, first: i32, last: i32, v: i32) -> bool {
    let slope = i128::from(q.c) * i128::from(v) + i128::from(q.d);
    parabola_within(
        |u| q.value(u, v),
        i128::from(q.a),
        slope,
        (first, last),
        i128::from(SAFE_LIMIT - WIDE_BOUND) << WIDE_EXTRA,
    )
}

/// Fills one span of a wide surface, guarded: a span whose values could
/// leave Q16.16 takes formula (2) in `i128`, rounded and saturated.
///
/// # Errors
/// [`SpanError::OutOfDomain`] when a column or the row is outside
/// `+-COORD_LIMIT`; nothing is written then.
///
/// ```
/// use quadshade::quadric::WideQuadric;
/// use quadshade::span::wide::fill_wide;
/// use quadshade::Intensity;
/// // I = u^2 / 2^20 LSB: a Q16.16 coefficient would round it to 0; here it
/// // is 16 LSB at u = 4096.
/// let q = WideQuadric { a: 1 << 20, ..WideQuadric::default() };
/// let mut out = vec![Intensity::ZERO; 4097];
/// fill_wide(&q, 0, 0, &mut out).unwrap();
/// assert_eq!(out[4096].to_bits(), 16 << 16);
/// ```
pub fn fill_wide(
    q: &WideQuadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) -> Result<SpanPath, SpanError> {
    let last = check_domain(SpanMethod::Wide, u0, v, out.len())?;
    if out.is_empty() {
        return Ok(SpanPath::Fast);
    }
    if in_range(q, u0, last, v) {
        run_wide(&mut Wrapping, q, u0, v, out);
        Ok(SpanPath::Fast)
    } else {
        for (u, slot) in (u0..).zip(out.iter_mut()) {
            let raw = round(q.value(u, v)).clamp(i128::from(i64::MIN), i128::from(i64::MAX));
            *slot = Intensity::saturating_from_i64(raw as i64);
        }
        Ok(SpanPath::Guarded)
    }
}

#[cfg(test)]
mod tests {
    use super::super::bounds::quantisation_bound;
    use super::*;

    #[test]
    fn the_bounds_are_the_documented_numbers() {
        assert_eq!(WIDE_K, 7);
        assert_eq!(inner_bound(7), 4065);
        assert_eq!(wide_quantisation_bound(), 25);
        assert_eq!(inner_bound(0), 1);
        // The general per-pixel bound agrees at the domain's corner.
        let c = COORD_LIMIT;
        assert!(quantisation_bound(c, c) <= wide_quantisation_bound() << (WIDE_EXTRA + 1));
    }

    #[test]
    fn promoted_q16_coefficients_give_the_exact_bits() {
        let q = crate::Quadric {
            a: -3,
            b: 5,
            c: 7,
            d: 1 << 12,
            e: -(1 << 10),
            f: 100 << 16,
        };
        let w = WideQuadric::from_quadric(&q);
        let mut out = [Intensity::ZERO; 700];
        assert_eq!(fill_wide(&w, 5, 9, &mut out), Ok(SpanPath::Fast));
        for (j, i) in out.iter().enumerate() {
            assert_eq!(i64::from(i.to_bits()), q.value_i64(5 + j as i32, 9));
        }
    }
}
