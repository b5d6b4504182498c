//! Shared by the integration tests: the exact model the span methods are
//! checked against.

use quadshade::Quadric;

/// Formula (2) on the quantised coefficients, in `i128`: the definition
/// of "exact" for the span methods (a test oracle computed a different way
/// from the core's `value_i64`).
pub fn exact(q: &Quadric, u: i32, v: i32) -> i128 {
    let (u, v) = (i128::from(u), i128::from(v));
    i128::from(q.a) * u * u
        + i128::from(q.b) * v * v
        + i128::from(q.c) * u * v
        + i128::from(q.d) * u
        + i128::from(q.e) * v
        + i128::from(q.f)
}
