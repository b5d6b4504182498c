//! The affine interpolant through three vertex values (Gouraud, depth,
//! per-pixel normal components): `P(u, v) = D u + E v + F`, the linear
//! element of the six-node fit's frame ([`FitFrame`]).
//!
//! With `dV1 = V1 - V0`, `dV2 = V2 - V0` the rates around corner 0 are
//! `D = (dV1 e2y - dV2 e1y) 2^g / det` and `E = (dV2 e1x - dV1 e2x) 2^g / det`,
//! numerators exact in `i64` for every triangle of the guard band (values
//! under 2^30, edges under 2^28: products under 2^59). `F` puts the plane
//! through `V0` at corner 0: `F = V0 - (D p0x + E p0y) / 2^g`, exact from
//! the rounded `D` and `E`, then rounded.

use super::frame::FitFrame;
use super::surface::FitError;
use crate::num::{mul_32x16, mul_full, shr_i64};
use crate::point::GridTriangle;

/// Largest value magnitude a plane fit accepts (exclusive).
pub const VALUE_LIMIT: i32 = 1 << 30;

/// `D u + E v + F` in local pixel coordinates; raw values in the unit and
/// fraction bits of the values it was fitted to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Plane {
    /// Change per column.
    pub d: i32,
    /// Change per row.
    pub e: i32,
    /// Value at the centre of the origin pixel.
    pub f: i32,
}

impl Plane {
    /// Fits the plane through `values` at the three corners of `tri`.
    ///
    /// # Errors
    /// [`FitError::ZeroArea`], or [`FitError::OutOfRange`] when a value
    /// reaches [`VALUE_LIMIT`] or a coefficient leaves `i32`.
    pub fn fit(
        tri: &GridTriangle,
        origin: (i32, i32),
        values: [i32; 3],
    ) -> Result<Plane, FitError> {
        Plane::fit_in(&FitFrame::new(tri, origin)?, values)
    }

    /// [`Plane::fit`] in a frame already made (shared with the triangle's
    /// other surfaces).
    ///
    /// # Errors
    /// As [`Plane::fit`].
    pub fn fit_in(f: &FitFrame, values: [i32; 3]) -> Result<Plane, FitError> {
        if values
            .iter()
            .any(|v| v.unsigned_abs() >= VALUE_LIMIT as u32)
        {
            return Err(FitError::OutOfRange);
        }
        let (dv1, dv2) = (values[1] - values[0], values[2] - values[0]);
        let ([e1x, e1y], [e2x, e2y]) = (f.e1, f.e2);
        let g = f.bits as i32;
        let rate = |n: i64| f.divide(n, g, 1).ok_or(FitError::OutOfRange);
        // Edges and offsets under 2^15 (the exact frame) are 16-bit
        // factors: two 32-bit products each on ARMv6-M instead of four
        // (elsewhere one instruction either way). The same products.
        let mul = |a: i32, b: i32| {
            if cfg!(thumb_v6m) && f.exact {
                mul_32x16(a, b as i16)
            } else {
                mul_full(a, b)
            }
        };
        let d = rate(mul(dv1, e2y) - mul(dv2, e1y))?;
        let e = rate(mul(dv2, e1x) - mul(dv1, e2x))?;
        // (D p0x + E p0y) / 2^g, rounded half up: under 2^60 before the shift.
        let shift = mul(d, f.p0[0]) + mul(e, f.p0[1]);
        let moved = shr_i64(shift + i64::from(1i32 << (g - 1)), g as u32);
        let f = i64::from(values[0]) - moved;
        Ok(Plane {
            d,
            e,
            f: i32::try_from(f).map_err(|_| FitError::OutOfRange)?,
        })
    }

    /// The value at `(u, v)` in wrapping `i32`: exact whenever the true
    /// value fits `i32`, as it does inside the triangle the plane was
    /// fitted to (a convex combination of values under [`VALUE_LIMIT`],
    /// plus the coefficients' rounding).
    #[must_use]
    #[inline]
    pub fn value_wrapping(&self, u: i32, v: i32) -> i32 {
        self.d
            .wrapping_mul(u)
            .wrapping_add(self.e.wrapping_mul(v))
            .wrapping_add(self.f)
    }

    /// The exact value at `(u, v)`, in `i64`.
    #[must_use]
    #[inline]
    pub fn value_i64(&self, u: i32, v: i32) -> i64 {
        i64::from(self.d) * i64::from(u) + i64::from(self.e) * i64::from(v) + i64::from(self.f)
    }
}
