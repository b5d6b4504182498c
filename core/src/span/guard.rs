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
/// `first..=last`. Every value is exact in `i64` (coefficients in `i32`,
/// coordinates within [`COORD_LIMIT`]: each term under 2^60).
pub(super) fn parabola_in_range(q: &Quadric, first: i32, last: i32, v: i32) -> bool {
    let vertex = (q.a != 0).then(|| {
        let slope = i64::from(q.c) * i64::from(v) + i64::from(q.d);
        let u = (-slope).div_euclid(2 * i64::from(q.a));
        (u, u + 1)
    });
    parabola_within(|u| q.value_i64(u, v), vertex, (first, last), SAFE_LIMIT)
}

/// True when `|value(u)| < limit` for every integer `u` in `first..=last`,
/// `value` being a parabola along a row: its ends and the columns
/// `vertex.0 ..= vertex.1` around its vertex, where its extreme lies
/// (`None` for a line), are all that need checking.
pub(crate) fn parabola_within(
    value: impl Fn(i32) -> i64,
    vertex: Option<(i64, i64)>,
    (first, last): (i32, i32),
    limit: i64,
) -> bool {
    let ok = |u: i32| value(u).abs() < limit;
    if !ok(first) || !ok(last) {
        return false;
    }
    let Some((lo, hi)) = vertex else {
        return true;
    };
    let (first, last) = (i64::from(first), i64::from(last));
    (lo.clamp(first, last)..=hi.clamp(first, last)).all(|u| ok(u as i32))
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
