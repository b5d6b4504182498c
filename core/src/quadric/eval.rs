//! Direct evaluation of the surface: formula (2) and its Horner form (9).
//!
//! Both run in wrapping `i32` on the raw bits through an [`Alu`]: with
//! whole-pixel `u, v` and Q16.16 coefficients every product is an exact
//! integer, so the result is exact (no rounding at all) whenever the true
//! value fits in `i32`, which the span guard checks. Wrapping
//! intermediates (`A u^2` may exceed `i32` where the sum does not) do not
//! matter: the arithmetic is exact modulo 2^32.

use super::surface::Quadric;
use crate::alu::Alu;

/// Formula (2): `A u^2 + B v^2 + C u v + D u + E v + F`.
///
/// 8 multiplies, 5 adds.
#[inline(always)]
pub fn direct<A: Alu>(alu: &mut A, q: &Quadric, u: i32, v: i32) -> i32 {
    let uu = alu.mul(u, u);
    let au2 = alu.mul(q.a, uu);
    let vv = alu.mul(v, v);
    let bv2 = alu.mul(q.b, vv);
    let uv = alu.mul(u, v);
    let cuv = alu.mul(q.c, uv);
    let du = alu.mul(q.d, u);
    let ev = alu.mul(q.e, v);
    let s = alu.add(au2, bv2);
    let s = alu.add(s, cuv);
    let s = alu.add(s, du);
    let s = alu.add(s, ev);
    alu.add(s, q.f)
}

/// Formula (9), Horner form: `u (A u + C v + D) + v (B v + E) + F`, with
/// `cv = C v` given (it is constant along a row).
///
/// 4 multiplies and 5 adds, plus the one multiply of `cv` per row.
#[inline(always)]
pub fn horner<A: Alu>(alu: &mut A, q: &Quadric, u: i32, v: i32, cv: i32) -> i32 {
    let au = alu.mul(q.a, u);
    let inner = alu.add(au, cv);
    let inner = alu.add(inner, q.d);
    let x_part = alu.mul(u, inner);
    let bv = alu.mul(q.b, v);
    let y_inner = alu.add(bv, q.e);
    let y_part = alu.mul(v, y_inner);
    let s = alu.add(x_part, y_part);
    alu.add(s, q.f)
}
