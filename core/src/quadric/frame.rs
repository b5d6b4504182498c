//! A triangle's geometry for fitting surfaces over it, and the one
//! reciprocal every surface of the triangle divides by
//! (docs/method.md section 7).
//!
//! A surface is fitted in the frame of corner 0: with `e1`, `e2` the edges
//! from corner 0 to corners 1 and 2 and `det = e1 x e2` twice the signed
//! area (grid units), a point `p0 + s e1 + t e2` has
//! `s = (dx e2y - dy e2x) / det` and `t = (dy e1x - dx e1y) / det`. Every
//! coefficient of a plane or a quadric is then an integer numerator over
//! `det` or `det^2`, times a power of two. The numerators are exact (in
//! `i64` for a triangle under 128 px, in 30-bit block floating point
//! above), and `1 / |det|` is computed once, by [`crate::num::reciprocal`],
//! so a coefficient costs a multiply and a shift, not a division.
//!
//! Each coefficient in corner 0's frame is then within `2^-28` of its own
//! magnitude plus half an ulp of the exact one (normalising the numerator,
//! the reciprocal and one or two products, each within `2^-30`).
//! [`FitFrame::divide`] gives such a coefficient as an integer;
//! [`FitFrame::over_det`] in block floating point. Moving a surface to the
//! local origin pixel is done in [`super::fit`] and [`super::plane`].

use super::surface::FitError;
use crate::num::{
    cross, leading_zeros_u64, mul_full_u, reciprocal, shl_u64, shr_u64, top32, top32_u, Scaled,
};
use crate::point::GridTriangle;

/// Largest edge or corner offset, in grid units, for which every fit
/// numerator is exact in `i64` (products of three factors under 2^31,
/// 2^15 and 2^15).
pub const EXACT_EXTENT: i32 = 1 << 15;

/// A triangle's geometry relative to its corner 0, and `1 / det`.
#[derive(Clone, Copy, Debug)]
pub struct FitFrame {
    /// Corner 1 minus corner 0, grid units.
    pub(super) e1: [i32; 2],
    /// Corner 2 minus corner 0, grid units.
    pub(super) e2: [i32; 2],
    /// Corner 0 minus the centre of the origin pixel, grid units.
    pub(super) p0: [i32; 2],
    /// Grid units per pixel, as a power of two.
    pub(super) bits: u32,
    /// `1 / det`, signed, in block floating point.
    pub(super) inverse: Scaled,
    /// `1 / |det| = inverse_mantissa 2^-inverse_shift`, mantissa in
    /// `[2^31, 2^32)`.
    inverse_mantissa: u32,
    /// See `inverse_mantissa`.
    inverse_shift: i32,
    /// `det < 0`.
    negative: bool,
    /// Every edge and corner offset under [`EXACT_EXTENT`].
    pub(super) exact: bool,
    /// The origin pixel.
    origin: (i32, i32),
}

impl FitFrame {
    /// The frame of `tri` with coefficients local to pixel `origin`.
    ///
    /// # Errors
    /// [`FitError::ZeroArea`] for collinear corners; [`FitError::OutOfRange`]
    /// for corners whose offsets leave `i32`.
    pub fn new(tri: &GridTriangle, origin: (i32, i32)) -> Result<FitFrame, FitError> {
        let bits = tri.grid.bits();
        let c = &tri.corners;
        let edge = |a: i32, b: i32| b.checked_sub(a).ok_or(FitError::OutOfRange);
        let e1 = [edge(c[0].x, c[1].x)?, edge(c[0].y, c[1].y)?];
        let e2 = [edge(c[0].x, c[2].x)?, edge(c[0].y, c[2].y)?];
        // o 2^bits fits i32 exactly when o lies within i32's range shifted
        // down (a compare, where `checked_mul` is a 64-bit multiply on
        // ARMv6-M).
        let centre = |o: i32| {
            (i32::MIN >> bits..=i32::MAX >> bits)
                .contains(&o)
                .then_some(o << bits)
                .and_then(|x| x.checked_add(1 << (bits - 1)))
                .ok_or(FitError::OutOfRange)
        };
        let p0 = [
            edge(centre(origin.0)?, c[0].x)?,
            edge(centre(origin.1)?, c[0].y)?,
        ];
        let det = cross(e1[0], e2[1], e1[1], e2[0]);
        if det == 0 {
            return Err(FitError::ZeroArea);
        }
        // |det| < 2^63: its top 32 bits, truncated, then their reciprocal.
        let magnitude = det.unsigned_abs();
        let lz = leading_zeros_u64(magnitude);
        let top = (shl_u64(magnitude, lz) >> 32) as u32;
        let r = reciprocal(top).ok_or(FitError::ZeroArea)?;
        // 1/|det| = 1 / (top 2^(32 - lz)) = mantissa 2^-(shift + 32 - lz).
        let inverse_shift = r.shift as i32 + 32 - lz as i32;
        let m = (r.mantissa >> 1) as i32;
        let inverse = Scaled {
            mantissa: if det < 0 { -m } else { m },
            exponent: 1 - inverse_shift,
        };
        let exact = [e1[0], e1[1], e2[0], e2[1], p0[0], p0[1]]
            .iter()
            .all(|v| v.unsigned_abs() < EXACT_EXTENT as u32);
        Ok(FitFrame {
            e1,
            e2,
            p0,
            bits,
            inverse,
            inverse_mantissa: r.mantissa,
            inverse_shift,
            negative: det < 0,
            exact,
            origin,
        })
    }

    /// The pixel the coefficients are local to.
    #[must_use]
    pub const fn origin(&self) -> (i32, i32) {
        self.origin
    }

    /// `round(n 2^k / det^power)`, `power` 1 or 2, half away from zero:
    /// `n`'s top 32 bits times the reciprocal's mantissa (once more for
    /// `det^2`), one shift. `None` when it leaves `i32`.
    pub(super) fn divide(&self, n: i64, k: i32, power: u32) -> Option<i32> {
        let (nm, ne) = top32(n);
        let mut p = mul_full_u(nm, self.inverse_mantissa);
        let mut e = ne + k - self.inverse_shift;
        if power == 2 {
            let (pm, pe) = top32_u(p);
            p = mul_full_u(pm, self.inverse_mantissa);
            e += pe - self.inverse_shift;
        }
        let magnitude = round_to_i32(p, e)?;
        let negative = (n < 0) != (self.negative && power == 1);
        Some(if negative { -magnitude } else { magnitude })
    }

    /// `n 2^k / det^power`, `power` 1 or 2, in block floating point.
    pub(super) fn over_det(&self, n: Scaled, k: i32, power: u32) -> Scaled {
        let once = (n * self.inverse).times_pow2(k);
        if power == 2 {
            once * self.inverse
        } else {
            once
        }
    }
}

/// `round(p 2^e)` half up, as a non-negative `i32`; `None` when it does
/// not fit.
#[inline]
fn round_to_i32(p: u64, e: i32) -> Option<i32> {
    let m = if e >= 0 {
        // p 2^e < 2^31.
        if e > 31 || shr_u64(p, (31 - e) as u32) != 0 {
            return None;
        }
        (p as u32) << e
    } else if e >= -64 {
        // Half up: keep one bit more, add it, drop it.
        let twice = shr_u64(p, (-e) as u32 - 1);
        let m = (twice >> 1) + (twice & 1);
        u32::try_from(m).ok()?
    } else {
        0
    };
    i32::try_from(m).ok()
}
