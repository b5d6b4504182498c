//! Edge functions of a triangle in local pixel coordinates, exact in
//! `i128`, and the rounded division that turns a numerator over twice the
//! area into a coefficient.

use crate::point::GridTriangle;

/// An affine function `a u + b v + c` with exact integer coefficients.
#[derive(Clone, Copy)]
pub(crate) struct Affine {
    pub(crate) a: i128,
    pub(crate) b: i128,
    pub(crate) c: i128,
}

/// The three edge functions of a triangle in local pixel coordinates, and
/// their sum `S`, in units of the triangle's grid.
pub(crate) fn edge_functions(tri: &GridTriangle, origin: (i32, i32)) -> ([Affine; 3], i128) {
    let v = &tri.corners;
    // One pixel is 2^bits grid units: shifts, not multiplies.
    let bits = tri.grid.bits();
    let half = 1i128 << (bits - 1);
    let sx = (i128::from(origin.0) << bits) + half;
    let sy = (i128::from(origin.1) << bits) + half;
    let mut e = [Affine { a: 0, b: 0, c: 0 }; 3];
    for (i, ei) in e.iter_mut().enumerate() {
        let pj = v[(i + 1) % 3];
        let pk = v[(i + 2) % 3];
        let (dx, dy) = (i128::from(pk.x - pj.x), i128::from(pk.y - pj.y));
        // e_i(p) = (pk - pj) x (p - pj), one pixel step is 2^bits units.
        *ei = Affine {
            a: -dy << bits,
            b: dx << bits,
            c: dx * (sy - i128::from(pj.y)) - dy * (sx - i128::from(pj.x)),
        };
    }
    let s = e[0].c + e[1].c + e[2].c;
    (e, s)
}

/// `round(num / den)` half up, `den > 0`, as Q16.16 raw bits if it fits.
///
/// One division: in `i64` when both operands fit (much cheaper than an
/// `i128` division on 32-bit cores), else in `i128`; the remainder comes
/// from a multiply. Same result either way.
pub(crate) fn rounded_quotient(num: i128, den: i128) -> Option<i32> {
    let q = match (i64::try_from(num), i64::try_from(den)) {
        (Ok(n), Ok(d)) => i128::from(n.div_euclid(d)),
        _ => num.div_euclid(den),
    };
    let r = num - q * den;
    let q = if r >= den - r { q + 1 } else { q };
    i32::try_from(q).ok()
}
