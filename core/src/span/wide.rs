//! Long spans within 1/16 LSB: wide segment end points, Q16.16 inside.
//!
//! Q16.16 coefficients carry up to half a raw step (2^-17 LSB) of rounding
//! each, and formula (2) multiplies that by `u^2`: the arithmetic error of
//! every Q16.16 method grows to tens of LSB at 4096 px (docs/method.md section
//! 5; the report's "Stability"). [`SpanMethod::Wide`] keeps the surface
//! in a [`WideQuadric`] (40 fraction bits, fitted by
//! [`Quadric::fit_wide`](crate::quadric::Quadric::fit_wide)) and walks the
//! span in segments of `h = 2^k` pixels:
//!
//! - at the span start the value `I` and the first difference
//!   `d = A (2u + 1) + C v + D` are evaluated exactly in wrapping `i64`
//!   (once per span, with multiplies, like every method's seed; exact
//!   because the guard has proved the true values fit);
//! - from one segment start to the next both are stepped exactly by the
//!   jump `I(u + h) = I(u) + h d(u) + A h (h - 1)`, `d(u + h) = d(u) + 2 A h`:
//!   shifts and wrapping `i64` adds, no multiply;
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
use crate::num::{reciprocal, Scaled};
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
fn round(x: i64) -> i64 {
    x.wrapping_add(1 << (WIDE_EXTRA - 1)) >> WIDE_EXTRA
}

/// Runs the method with the given arithmetic, no guard: the values must
/// stay in Q16.16 over the span (see [`fill_wide`]).
#[inline(always)]
pub fn run_wide<A: Alu>(alu: &mut A, q: &WideQuadric, u0: i32, v: i32, out: &mut [Intensity]) {
    // The guard has proved |I| < 2^54 over the span and one column past
    // it, so I and d = I(u + 1) - I(u) fit: wrapping arithmetic is exact.
    let a = q.a;
    let mut i = q.value_wrapping(u0, v);
    let mut d = a
        .wrapping_mul(i64::from(2 * u0 + 1))
        .wrapping_add(q.c.wrapping_mul(i64::from(v)))
        .wrapping_add(q.d);
    // 2A is unbounded on a one-pixel span, where it is never used; on a
    // longer one it is the proven values' second difference, and the
    // wrapping Q16.16 recurrence needs it only modulo 2^32.
    let two_a = round(a.wrapping_mul(2)) as i32;
    let jump_i = a
        .wrapping_shl(2 * WIDE_K)
        .wrapping_sub(a.wrapping_shl(WIDE_K));
    let jump_d = a.wrapping_shl(WIDE_K + 1);
    for segment in out.chunks_mut(1 << WIDE_K) {
        if let Some((first, rest)) = segment.split_first_mut() {
            let iq = round(i) as i32;
            *first = Intensity::from_bits(iq);
            forward_difference_pixels(alu, iq, round(d) as i32, two_a, rest);
        }
        i = i.wrapping_add(d.wrapping_shl(WIDE_K)).wrapping_add(jump_i);
        d = d.wrapping_add(jump_d);
    }
}

/// True when the exact surface stays within `SAFE_LIMIT` less the bound
/// (less one more raw step for the rounding of [`WideQuadric::value_rounded`])
/// at every integer `u` in `first..=last` of row `v`. The vertex of the
/// parabola, `-(C v + D) / (2 A)`, is found in block floating point; its
/// neighbours two columns either side are checked exactly.
fn in_range(q: &WideQuadric, first: i32, last: i32, v: i32) -> bool {
    let vertex = (q.a != 0).then(|| {
        let slope = Scaled::from_i64(q.c) * Scaled::from_i32(v) + Scaled::from_i64(q.d);
        let twice_a = Scaled::from_i64(q.a).times_pow2(1);
        let u = reciprocal(twice_a.mantissa.unsigned_abs())
            .and_then(|r| {
                let inverse = Scaled::from_i64(i64::from(r.mantissa >> 1))
                    .times_pow2(1 - r.shift as i32 - twice_a.exponent);
                let inverse = if twice_a.mantissa < 0 {
                    -inverse
                } else {
                    inverse
                };
                (-slope * inverse).to_i64(0)
            })
            .unwrap_or(i64::from(first));
        (u.saturating_sub(2), u.saturating_add(2))
    });
    parabola_within(
        |u| q.value_rounded(u, v).unwrap_or(i64::MAX),
        vertex,
        (first, last),
        SAFE_LIMIT - WIDE_BOUND - 1,
    )
}

/// Fills one span of a wide surface, guarded: a span whose values could
/// leave Q16.16 takes formula (2) exactly ([`WideQuadric::value_rounded`]),
/// rounded and saturated.
///
/// # Errors
/// [`SpanError::OutOfDomain`] when a column or the row is outside
/// `+-COORD_LIMIT`; nothing is written then.
///
/// ```
/// use quadshade::quadric::WideQuadric;
/// use quadshade::span::wide::fill_wide;
/// use quadshade::intensity::Intensity;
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
            *slot = Intensity::saturating_from_i64(q.value_rounded(u, v).unwrap_or_else(|| {
                // Beyond i64: only the sign matters once saturated.
                if surface_sign(q, u, v) < 0 {
                    i64::MIN
                } else {
                    i64::MAX
                }
            }));
        }
        Ok(SpanPath::Guarded)
    }
}

/// The sign of formula (2) at `(u, v)`, in block floating point: used
/// only where the value is too large for `i64` and is saturated.
fn surface_sign(q: &WideQuadric, u: i32, v: i32) -> i32 {
    let (su, sv) = (Scaled::from_i32(u), Scaled::from_i32(v));
    let s = |c: i64| Scaled::from_i64(c);
    let value =
        s(q.a) * su * su + s(q.b) * sv * sv + s(q.c) * su * sv + s(q.d) * su + s(q.e) * sv + s(q.f);
    value.mantissa.signum()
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
    fn a_one_pixel_span_takes_any_curvature() {
        // I(0) = I(1) = 100: the guard passes, and 2A (2^63) is never used.
        let w = WideQuadric {
            a: 1 << 62,
            b: 0,
            c: 0,
            d: -(1 << 62),
            e: 0,
            f: 100 << 40,
        };
        let mut out = [Intensity::ZERO; 1];
        assert!(fill_wide(&w, 0, 0, &mut out).is_ok());
        assert_eq!(out[0].to_bits(), 100 << 16);
    }

    #[test]
    fn promoted_q16_coefficients_give_the_exact_bits() {
        let q = crate::quadric::Quadric {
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
