//! The span guard: a span runs on wrapping `i32` only where its values are
//! proven in range; anywhere else formula (2) runs in `i64`, saturated.

use super::method::SpanMethod;
use super::segment::MAX_K;
use crate::intensity::Intensity;
use crate::quadric::Quadric;

/// Bound on the magnitude of every value a fast span path may hold, raw.
pub const SAFE_LIMIT: i64 = 1 << 30;

/// Bound on `|u|` and `|v|` (local coordinates) that the guard handles.
pub const COORD_LIMIT: i32 = 1 << 14;

/// Which path a span took.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpanPath {
    /// The method itself.
    Fast,
    /// The guard failed: formula (2) in `i64`, saturated.
    Guarded,
}

/// Why a span cannot be filled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpanError {
    /// A column or row outside `±COORD_LIMIT` (or `k > MAX_K`).
    OutOfDomain,
}

/// True when `|I(u, v)| < SAFE_LIMIT` for every integer `u` in
/// `first..=last`.
pub(super) fn parabola_in_range(q: &Quadric, first: i32, last: i32, v: i32) -> bool {
    let slope = i128::from(q.c) * i128::from(v) + i128::from(q.d);
    parabola_within(
        |u| i128::from(q.value_i64(u, v)),
        i128::from(q.a),
        slope,
        (first, last),
        i128::from(SAFE_LIMIT),
    )
}

/// True when `|value(u)| < limit` for every integer `u` in `first..=last`,
/// `value` being the parabola `a u^2 + slope u + ...` along a row: its
/// ends and the columns beside its vertex `u* = -slope / (2 a)`, where
/// its extreme lies, are all that need checking.
pub(crate) fn parabola_within(
    value: impl Fn(i32) -> i128,
    a: i128,
    slope: i128,
    (first, last): (i32, i32),
    limit: i128,
) -> bool {
    let ok = |u: i32| value(u).abs() < limit;
    if !ok(first) || !ok(last) {
        return false;
    }
    if a == 0 {
        return true;
    }
    let vertex = (-slope).div_euclid(2 * a);
    let (lo, hi) = (i128::from(first), i128::from(last));
    [vertex, vertex + 1]
        .iter()
        .all(|&u| ok(u.clamp(lo, hi) as i32))
}

/// The safe path: formula (2) in `i64`, saturated to Q16.16.
pub(super) fn fill_saturated(q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    for (u, slot) in (u0..).zip(out.iter_mut()) {
        *slot = Intensity::saturating_from_i64(q.value_i64(u, v));
    }
}

pub(crate) fn check_domain(
    method: SpanMethod,
    u0: i32,
    v: i32,
    n: usize,
) -> Result<i32, SpanError> {
    let reach = n + method.overhang(n);
    let in_domain = |x: i32| (-COORD_LIMIT..=COORD_LIMIT).contains(&x);
    let k_ok = method.segment_exponent().is_none_or(|k| k <= MAX_K);
    let last = i32::try_from(reach)
        .ok()
        .and_then(|r| u0.checked_add(r.max(1) - 1))
        .filter(|&l| in_domain(l) && in_domain(u0) && in_domain(v) && k_ok);
    last.ok_or(SpanError::OutOfDomain)
}
