//! The affine interpolant through three vertex values (Gouraud, depth,
//! per-pixel normal components): `P(u, v) = D u + E v + F`, the linear
//! Lagrange element `P = sum_i P_i e_i / S` with the same edge functions as
//! the six-node fit.

use super::edge::{edge_functions, rounded_quotient};
use super::surface::FitError;
use crate::point::GridTriangle;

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
    /// Fits the plane through `values` at the three corners of `tri`,
    /// rounding each coefficient half up.
    ///
    /// # Errors
    /// [`FitError::ZeroArea`], or [`FitError::OutOfRange`] when a coefficient
    /// leaves `i32`.
    pub fn fit(
        tri: &GridTriangle,
        origin: (i32, i32),
        values: [i32; 3],
    ) -> Result<Plane, FitError> {
        let (e, s) = edge_functions(tri, origin);
        if s == 0 {
            return Err(FitError::ZeroArea);
        }
        let sign = s.signum();
        let mut num = [0i128; 3];
        for (k, ek) in e.iter().enumerate() {
            let p = i128::from(values[k]) * sign;
            num[0] += ek.a * p;
            num[1] += ek.b * p;
            num[2] += ek.c * p;
        }
        let coef = |n: i128| rounded_quotient(n, s.abs()).ok_or(FitError::OutOfRange);
        Ok(Plane {
            d: coef(num[0])?,
            e: coef(num[1])?,
            f: coef(num[2])?,
        })
    }

    /// The exact value at `(u, v)`, in `i64`.
    #[must_use]
    #[inline]
    pub fn value_i64(&self, u: i32, v: i32) -> i64 {
        i64::from(self.d) * i64::from(u) + i64::from(self.e) * i64::from(v) + i64::from(self.f)
    }
}
