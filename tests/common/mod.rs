//! Shared by the integration tests: the exact model the span methods are
//! checked against.

use quadshade::quadric::Quadric;

/// Formula (2) on the quantised coefficients, in `i128`: the definition
/// of "exact" for the span methods (a test oracle computed a different way
/// from the core's `value_i64`).
pub fn exact(q: &Quadric, u: i32, v: i32) -> i128 {
    // Horner's order, not the core's term by term.
    let (u, v) = (i128::from(u), i128::from(v));
    let [a, b, c, d, e, f] = [q.a, q.b, q.c, q.d, q.e, q.f].map(i128::from);
    (a * u + c * v + d) * u + (b * v + e) * v + f
}
