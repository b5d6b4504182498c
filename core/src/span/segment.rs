//! Digital segments of length 2^k: end points by the jump formula, inside
//! filled linearly (the paper's scheme) or by bisection.
//!
//! The jump formula (docs/method.md section 3),
//!
//! `I(x + 2^k) = I(x) + 2^(k+1) A x + 2^(2k) A + 2^k C y + 2^k D`,
//!
//! is split into a part that changes along the row, `2^(k+1) (A x)`, and a
//! constant `2^(2k) A + 2^k C y + 2^k D` computed once per span. `A x` is
//! kept up to date by adding `2^k A` per segment, so the span needs no
//! multiply at all after its seed (the paper multiplies `A x` once per
//! segment).
//!
//! Segments of 2^k are laid from the first pixel of the span; the rest of
//! the span, `r < 2^k` pixels, is cut into the binary pieces of `r`
//! (13 = 8 + 4 + 1), each a segment of its own exponent with its own jump
//! constants (3 shifts and 2 adds). So every end point lies within the
//! span or one pixel past its end: a chord never stretches beyond the
//! pixels it fills, and short spans are not interpolated over long
//! virtual segments.

use crate::alu::Alu;
use crate::intensity::Intensity;
use crate::quadric::{horner, Quadric};

/// Largest segment exponent: segments of up to 2^12 = 4096 pixels.
pub const MAX_K: u32 = 12;

/// The per-span constants of the jump formula for segments of 2^k pixels.
#[derive(Clone, Copy, Debug)]
pub struct Jump {
    k: u32,
    /// `2^k A`, the change of `A x` from one segment to the next.
    a_step: i32,
    /// `2^(2k) A + 2^k C y + 2^k D`.
    constant: i32,
}

impl Jump {
    /// The constants for row `v` (`cv = C v`). 3 shifts, 2 adds, plus one
    /// shift for `a_step`.
    #[inline(always)]
    pub fn new<A: Alu>(alu: &mut A, q: &Quadric, cv: i32, k: u32) -> Self {
        debug_assert!(k <= MAX_K);
        let a2k = alu.shl(q.a, 2 * k);
        let cvk = alu.shl(cv, k);
        let dk = alu.shl(q.d, k);
        let s = alu.add(a2k, cvk);
        Jump {
            k,
            a_step: alu.shl(q.a, k),
            constant: alu.add(s, dk),
        }
    }

    /// `I(x + 2^k)` from `I(x)` and `ax = A x`. 1 shift, 2 adds.
    #[inline(always)]
    pub fn next<A: Alu>(&self, alu: &mut A, i: i32, ax: i32) -> i32 {
        let t = alu.shl(ax, self.k + 1);
        let s = alu.add(i, t);
        alu.add(s, self.constant)
    }

    /// `A (x + 2^k)` from `A x`. 1 add.
    #[inline(always)]
    pub fn advance<A: Alu>(&self, alu: &mut A, ax: i32) -> i32 {
        alu.add(ax, self.a_step)
    }
}

/// Walks the segments of a span from the seeds `left = I(u0)` and
/// `ax = A u0`: calls `fill(alu, start, level, left, right)` for each, with
/// the end-point intensities of the segment `[start, start + 2^level)`:
/// full segments of 2^k, then the binary pieces of the remainder, longest
/// first. Adds and shifts only.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn walk_segments<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    cv: i32,
    k: u32,
    n: usize,
    mut left: i32,
    mut ax: i32,
    mut fill: impl FnMut(&mut A, usize, u32, i32, i32),
) {
    let mut start = 0;
    let mut level = k;
    let mut jump = Jump::new(alu, q, cv, level);
    loop {
        while n - start >= 1 << level {
            let right = jump.next(alu, left, ax);
            fill(alu, start, level, left, right);
            ax = jump.advance(alu, ax);
            left = right;
            start += 1 << level;
        }
        if start == n {
            return;
        }
        // The longest power of two that fits what is left.
        level = (usize::BITS - 1 - (n - start).leading_zeros()).min(level);
        jump = Jump::new(alu, q, cv, level);
    }
}

/// The seeds of a segment span: `C v`, `I(u0)` by (9), `A u0`.
#[inline(always)]
fn segment_seeds<A: Alu>(alu: &mut A, q: &Quadric, u0: i32, v: i32) -> (i32, i32, i32) {
    let cv = alu.mul(q.c, v);
    let left = horner(alu, q, u0, v, cv);
    let ax = alu.mul(q.a, u0);
    (cv, left, ax)
}

/// Segments of 2^k pixels, linear inside: `I_j = I_l + floor((I_r - I_l) j / 2^k)`
/// by an exact integer DDA (quotient and remainder, no multiply).
pub fn fill_segments<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    k: u32,
    out: &mut [Intensity],
) {
    let (cv, left, ax) = segment_seeds(alu, q, u0, v);
    segments_pixels(alu, q, cv, k, left, ax, out);
}

/// Everything of `segments-K` after its seeds: the jumps and the DDA. Not
/// inlined, so the no-multiply audit can find it in the object code.
#[inline(never)]
pub fn segments_pixels<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    cv: i32,
    k: u32,
    left: i32,
    ax: i32,
    out: &mut [Intensity],
) {
    let n = out.len();
    walk_segments(
        alu,
        q,
        cv,
        k,
        n,
        left,
        ax,
        |alu, start, level, left, right| {
            let len = 1i32 << level;
            let diff = alu.sub(right, left);
            let step = alu.shr(diff, level);
            let whole = alu.shl(step, level);
            let rem = alu.sub(diff, whole);
            let (mut value, mut err) = (left, 0);
            for slot in &mut out[start..start + len as usize] {
                *slot = Intensity::from_bits(value);
                value = alu.add(value, step);
                err = alu.add(err, rem);
                if alu.ge(err, len) {
                    value = alu.add(value, 1);
                    err = alu.sub(err, len);
                }
            }
        },
    );
}

/// Segments of 2^k pixels, filled by recursive midpoints, the general form
/// of (6): `I(m) = (I(l) + I(r)) / 2 - A (h/2)^2` for a segment of length
/// `h = 2^j`. `I(l) + I(r) = 2 I(m) + 2 A (h/2)^2` is always even, so the
/// halving is exact and the whole span is bit-exact.
pub fn fill_bisection<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    u0: i32,
    v: i32,
    k: u32,
    out: &mut [Intensity],
) {
    let (cv, left, ax) = segment_seeds(alu, q, u0, v);
    bisection_pixels(alu, q, cv, k, left, ax, out);
}

/// Everything of `bisection-K` after its seeds. Not inlined (see the
/// audit).
#[inline(never)]
pub fn bisection_pixels<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    cv: i32,
    k: u32,
    left: i32,
    ax: i32,
    out: &mut [Intensity],
) {
    let n = out.len();
    walk_segments(
        alu,
        q,
        cv,
        k,
        n,
        left,
        ax,
        |alu, start, level, left, right| {
            bisect(alu, q.a, out, start, left, right, level);
        },
    );
}

/// Writes `out[start .. start + 2^level)` of the segment from `left` (at
/// `start`) to `right` (at `start + 2^level`). Recursion depth is
/// `level <= MAX_K`.
fn bisect<A: Alu>(
    alu: &mut A,
    a: i32,
    out: &mut [Intensity],
    start: usize,
    left: i32,
    right: i32,
    level: u32,
) {
    if level == 0 {
        out[start] = Intensity::from_bits(left);
        return;
    }
    let sum = alu.add(left, right);
    let half_sum = alu.shr(sum, 1);
    let a_t2 = alu.shl(a, 2 * (level - 1));
    let mid = alu.sub(half_sum, a_t2);
    bisect(alu, a, out, start, left, mid, level - 1);
    bisect(
        alu,
        a,
        out,
        start + (1 << (level - 1)),
        mid,
        right,
        level - 1,
    );
}
