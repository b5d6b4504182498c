//! The paper's per-pixel recurrences (3), (5), (7), (8), optimised (8), the
//! classic forward difference, and the direct forms (2) and (9) run along a
//! span.
//!
//! Each filler writes `out.len()` intensities of the row `v`, starting at
//! the local column `u0`. Seeding follows the paper: the first pixel by
//! formula (9), the second by (3), the third by (5). Operations are written
//! exactly as the formula reads (the paper's own counting), so the counts of
//! [`crate::alu::Counting`] can be set beside the paper's Table 1; where an
//! obvious saving exists (hoisting `A + Cy + D` out of (3)), the classic
//! forward difference is the method that takes it.

use crate::alu::Alu;
use crate::intensity::Intensity;
use crate::quadric::{direct, horner, Quadric};

/// Formula (3): `I(x+1) = I(x) + 2Ax + A + Cy + D`, with `cv = C v`.
///
/// 1 multiply, 1 shift, 4 adds.
#[inline(always)]
pub fn step_first<A: Alu>(alu: &mut A, q: &Quadric, i: i32, x: i32, cv: i32) -> i32 {
    let ax = alu.mul(q.a, x);
    let two_ax = alu.shl(ax, 1);
    let s = alu.add(i, two_ax);
    let s = alu.add(s, q.a);
    let s = alu.add(s, cv);
    alu.add(s, q.d)
}

/// Formula (5): `I(x+2) = 2 I(x+1) - I(x) + 2A`.
///
/// 2 shifts, 2 adds.
#[inline(always)]
pub fn step_second<A: Alu>(alu: &mut A, q: &Quadric, i0: i32, i1: i32) -> i32 {
    let two_i1 = alu.shl(i1, 1);
    let two_a = alu.shl(q.a, 1);
    let s = alu.sub(two_i1, i0);
    alu.add(s, two_a)
}

/// Formula (7): `I(x+3) = I(x+2) + I(x+1) - I(x) + 4A`.
///
/// 1 shift (by 2), 3 adds.
#[inline(always)]
pub fn step_third<A: Alu>(alu: &mut A, q: &Quadric, i0: i32, i1: i32, i2: i32) -> i32 {
    let four_a = alu.shl(q.a, 2);
    let s = alu.add(i2, i1);
    let s = alu.sub(s, i0);
    alu.add(s, four_a)
}

/// Formula (8): `I(x+3) = 3 I(x+2) - 3 I(x+1) + I(x)`.
///
/// 2 multiplies, 2 adds.
#[inline(always)]
pub fn step_cubic<A: Alu>(alu: &mut A, i0: i32, i1: i32, i2: i32) -> i32 {
    let t2 = alu.mul(3, i2);
    let t1 = alu.mul(3, i1);
    let s = alu.sub(t2, t1);
    alu.add(s, i0)
}

/// Optimised (8): `I(x+3) = 2I(x+2) + I(x+2) - 2I(x+1) - I(x+1) + I(x)`.
///
/// 2 shifts, 4 adds.
#[inline(always)]
pub fn step_cubic_shift<A: Alu>(alu: &mut A, i0: i32, i1: i32, i2: i32) -> i32 {
    let t2 = alu.shl(i2, 1);
    let s = alu.add(t2, i2);
    let t1 = alu.shl(i1, 1);
    let s = alu.sub(s, t1);
    let s = alu.sub(s, i1);
    alu.add(s, i0)
}

/// Every pixel by formula (2).
pub fn fill_direct<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    for (u, slot) in (u0..).zip(out.iter_mut()) {
        *slot = Intensity::from_bits(direct(alu, q, u, v));
    }
}

/// Every pixel by formula (9), `C v` once per row.
pub fn fill_horner<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    let cv = alu.mul(q.c, v);
    for (u, slot) in (u0..).zip(out.iter_mut()) {
        *slot = Intensity::from_bits(horner(alu, q, u, v, cv));
    }
}

/// First pixel by (9), the rest by (3).
pub fn fill_first_difference<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) {
    let cv = alu.mul(q.c, v);
    let mut i = horner(alu, q, u0, v, cv);
    let mut x = u0;
    if let Some((first, rest)) = out.split_first_mut() {
        *first = Intensity::from_bits(i);
        for slot in rest {
            i = step_first(alu, q, i, x, cv);
            *slot = Intensity::from_bits(i);
            x += 1;
        }
    }
}

/// Writes the paper's seeds (first pixel (9), second (3), third (5)) into
/// up to `want` leading slots and returns them.
fn seeds<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
    want: usize,
) -> [i32; 3] {
    let cv = alu.mul(q.c, v);
    let mut s = [0i32; 3];
    s[0] = horner(alu, q, u0, v, cv);
    if want > 1 && out.len() > 1 {
        s[1] = step_first(alu, q, s[0], u0, cv);
    }
    if want > 2 && out.len() > 2 {
        s[2] = step_second(alu, q, s[0], s[1]);
    }
    for (slot, &value) in out.iter_mut().zip(&s).take(want) {
        *slot = Intensity::from_bits(value);
    }
    s
}

/// Seeds by (9) and (3), the rest by (5).
pub fn fill_second_difference<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) {
    let [i0, i1, _] = seeds(alu, q, u0, v, out, 2);
    if let Some(rest) = out.get_mut(2..) {
        second_difference_pixels(alu, q, i0, i1, rest);
    }
}

/// The per-pixel loop of (5), after its seeds. Not inlined, so that the
/// no-multiply audit can find it in the object code.
#[inline(never)]
pub fn second_difference_pixels<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    mut i0: i32,
    mut i1: i32,
    out: &mut [Intensity],
) {
    for slot in out.iter_mut() {
        let i2 = step_second(alu, q, i0, i1);
        *slot = Intensity::from_bits(i2);
        (i0, i1) = (i1, i2);
    }
}

/// The per-pixel loop shared by (7), (8) and optimised (8): a third-order
/// step from three seeds.
#[inline(always)]
fn third_order_pixels<A: Alu>(
    alu: &mut A,
    [mut i0, mut i1, mut i2]: [i32; 3],
    out: &mut [Intensity],
    step: impl Fn(&mut A, i32, i32, i32) -> i32,
) {
    for slot in out.iter_mut() {
        let i3 = step(alu, i0, i1, i2);
        *slot = Intensity::from_bits(i3);
        (i0, i1, i2) = (i1, i2, i3);
    }
}

/// The per-pixel loop of (7). Not inlined (see the audit).
#[inline(never)]
pub fn third_difference_pixels<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    seeds: [i32; 3],
    out: &mut [Intensity],
) {
    third_order_pixels(alu, seeds, out, |alu, i0, i1, i2| {
        step_third(alu, q, i0, i1, i2)
    });
}

/// The per-pixel loop of (8).
#[inline(never)]
pub fn cubic_pixels<A: Alu>(alu: &mut A, seeds: [i32; 3], out: &mut [Intensity]) {
    third_order_pixels(alu, seeds, out, step_cubic);
}

/// The per-pixel loop of optimised (8). Not inlined (see the audit).
#[inline(never)]
pub fn cubic_shift_pixels<A: Alu>(alu: &mut A, seeds: [i32; 3], out: &mut [Intensity]) {
    third_order_pixels(alu, seeds, out, step_cubic_shift);
}

/// Seeds by (9), (3), (5), the rest by (7).
pub fn fill_third_difference<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) {
    let s = seeds(alu, q, u0, v, out, 3);
    if let Some(rest) = out.get_mut(3..) {
        third_difference_pixels(alu, q, s, rest);
    }
}

/// Seeds by (9), (3), (5), the rest by (8).
pub fn fill_cubic<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    let s = seeds(alu, q, u0, v, out, 3);
    if let Some(rest) = out.get_mut(3..) {
        cubic_pixels(alu, s, rest);
    }
}

/// Seeds by (9), (3), (5), the rest by optimised (8).
pub fn fill_cubic_shift<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    let s = seeds(alu, q, u0, v, out, 3);
    if let Some(rest) = out.get_mut(3..) {
        cubic_shift_pixels(alu, s, rest);
    }
}

/// The first difference at column `u` of row `v`:
/// `d(u) = I(u+1) - I(u) = 2Au + A + Cv + D`, the step of formula (3).
///
/// 1 multiply, 1 shift, 3 adds.
#[inline(always)]
pub fn first_difference<A: Alu>(alu: &mut A, q: &Quadric, u: i32, cv: i32) -> i32 {
    let au = alu.mul(q.a, u);
    let two_au = alu.shl(au, 1);
    let s = alu.add(two_au, q.a);
    let s = alu.add(s, cv);
    alu.add(s, q.d)
}

/// Classic forward differencing (Bishop and Weimer): seed by (9) and the
/// first difference, then `I += d; d += 2A`, 2 adds per pixel.
pub fn fill_forward_difference<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) {
    let cv = alu.mul(q.c, v);
    let i = horner(alu, q, u0, v, cv);
    let d = first_difference(alu, q, u0, cv);
    let two_a = alu.shl(q.a, 1);
    if let Some((first, rest)) = out.split_first_mut() {
        *first = Intensity::from_bits(i);
        forward_difference_pixels(alu, i, d, two_a, rest);
    }
}

/// The per-pixel loop of the forward difference. Not inlined (see the
/// audit).
#[inline(never)]
pub fn forward_difference_pixels<A: Alu>(
    alu: &mut A,
    mut i: i32,
    mut d: i32,
    two_a: i32,
    out: &mut [Intensity],
) {
    for slot in out.iter_mut() {
        i = alu.add(i, d);
        d = alu.add(d, two_a);
        *slot = Intensity::from_bits(i);
    }
}

/// Linear interpolation (Gouraud): `I += D`, 1 add per pixel; `q` must be
/// linear (`a = b = c = 0`).
pub fn fill_linear<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    let (first_value, step) = linear_start(alu, q, u0, v);
    if let Some((first, rest)) = out.split_first_mut() {
        *first = first_value;
        linear_pixels(alu, first_value.to_bits(), step, rest);
    }
}

/// A linear surface's value at `(u0, v)` by formula (9), and its step per
/// pixel: where [`fill_linear`]'s recurrence starts.
#[inline(always)]
pub fn linear_start<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32) -> (Intensity, i32) {
    debug_assert!(q.is_linear());
    let cv = alu.mul(q.c, v);
    (Intensity::from_bits(horner(alu, q, u0, v, cv)), q.d)
}

/// The per-pixel loop of linear interpolation. Not inlined (see the
/// audit).
#[inline(never)]
pub fn linear_pixels<A: Alu>(alu: &mut A, mut i: i32, d: i32, out: &mut [Intensity]) {
    for slot in out.iter_mut() {
        i = alu.add(i, d);
        *slot = Intensity::from_bits(i);
    }
}
