//! The surface types: the six coefficients of formula (2) in Q16.16 and
//! in 40 fraction bits, the six node values they are fitted to, and why a
//! fit fails.

use crate::intensity::Intensity;

/// Why a triangle has no quadric.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitError {
    /// The three vertices are collinear (or repeated): no surface exists.
    ZeroArea,
    /// A coefficient does not fit Q16.16 (a sliver or sub-pixel triangle
    /// with steep lighting) or a node value at the fit's limit.
    OutOfRange,
}

/// The six coefficients of formula (2), each Q16.16 in LSB per pixel^p.
///
/// `a` is in LSB/px^2 and so on; `f` is the intensity at the centre of the
/// origin pixel. All are raw bits of [`fixed::types::I16F16`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Quadric {
    /// Coefficient of u^2.
    pub a: i32,
    /// Coefficient of v^2.
    pub b: i32,
    /// Coefficient of u v.
    pub c: i32,
    /// Coefficient of u.
    pub d: i32,
    /// Coefficient of v.
    pub e: i32,
    /// Constant term.
    pub f: i32,
}

/// The six node intensities of one triangle: vertices 0, 1, 2, then the
/// midpoints of edges 01, 12 and 20.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Nodes {
    /// Intensities at vertices 0, 1, 2.
    pub vertex: [Intensity; 3],
    /// Intensities at the midpoints of edges 01, 12, 20.
    pub midpoint: [Intensity; 3],
}

/// Fraction bits of a [`WideQuadric`]'s coefficients below one LSB: 24
/// more than Q16.16.
pub const WIDE_FRAC: u32 = 40;

/// The extra fraction bits of [`WideQuadric`] over [`Quadric`].
pub const WIDE_EXTRA: u32 = WIDE_FRAC - 16;

/// The six coefficients of formula (2) with [`WIDE_FRAC`] fraction bits,
/// for the long-span method [`crate::span::wide`]: rounded to 2^-41 LSB,
/// their quantisation costs under 2^-11 LSB anywhere within +-16384 px
/// of the origin, where Q16.16 coefficients cost up to 2^12.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct WideQuadric {
    /// Coefficient of u^2.
    pub a: i64,
    /// Coefficient of v^2.
    pub b: i64,
    /// Coefficient of u v.
    pub c: i64,
    /// Coefficient of u.
    pub d: i64,
    /// Coefficient of v.
    pub e: i64,
    /// Constant term.
    pub f: i64,
}

impl WideQuadric {
    /// The same surface as `q`, exactly (its coefficients shifted up).
    #[must_use]
    pub fn from_quadric(q: &Quadric) -> WideQuadric {
        let w = |c: i32| i64::from(c) << WIDE_EXTRA;
        WideQuadric {
            a: w(q.a),
            b: w(q.b),
            c: w(q.c),
            d: w(q.d),
            e: w(q.e),
            f: w(q.f),
        }
    }

    /// Formula (2) at `(u, v)`, [`WIDE_FRAC`] fraction bits, in wrapping
    /// `i64`: exact whenever the true value fits `i64` (the arithmetic is
    /// exact modulo 2^64), which the wide span guard proves before using it.
    #[must_use]
    pub fn value_wrapping(&self, u: i32, v: i32) -> i64 {
        let (u, v) = (i64::from(u), i64::from(v));
        self.a
            .wrapping_mul(u * u)
            .wrapping_add(self.b.wrapping_mul(v * v))
            .wrapping_add(self.c.wrapping_mul(u * v))
            .wrapping_add(self.d.wrapping_mul(u))
            .wrapping_add(self.e.wrapping_mul(v))
            .wrapping_add(self.f)
    }

    /// Formula (2) at `(u, v)` rounded half up to Q16.16 raw bits, exact
    /// for `|u|, |v| <= 2^14`: each coefficient is split into its Q16.16
    /// part and its [`WIDE_EXTRA`] lower bits, and the two sums (the lower
    /// one under 2^55) are combined without leaving `i64`. `None` when the
    /// value leaves `i64` (checked, never wrapped).
    #[must_use]
    pub fn value_rounded(&self, u: i32, v: i32) -> Option<i64> {
        let (u, v) = (i64::from(u), i64::from(v));
        let mono = [u * u, v * v, u * v, u, v, 1];
        let coef = [self.a, self.b, self.c, self.d, self.e, self.f];
        let low_mask = (1i64 << WIDE_EXTRA) - 1;
        let (mut high, mut low) = (0i64, 0i64);
        for (c, m) in coef.iter().zip(mono) {
            high = high.checked_add((c >> WIDE_EXTRA).checked_mul(m)?)?;
            low += (c & low_mask) * m;
        }
        high.checked_add((low + (1 << (WIDE_EXTRA - 1))) >> WIDE_EXTRA)
    }
}

impl Quadric {
    /// A constant surface (flat shading).
    #[must_use]
    pub const fn constant(i: Intensity) -> Quadric {
        Quadric {
            a: 0,
            b: 0,
            c: 0,
            d: 0,
            e: 0,
            f: i.to_bits(),
        }
    }

    /// Exact value of formula (2) at `(u, v)` from the quantised
    /// coefficients, raw Q16.16 in `i64`.
    ///
    /// Exact (no rounding, no overflow) for `|u|, |v| <= 2^14`.
    #[must_use]
    #[inline]
    pub fn value_i64(&self, u: i32, v: i32) -> i64 {
        debug_assert!(u.unsigned_abs() <= 1 << 14 && v.unsigned_abs() <= 1 << 14);
        let (u, v) = (i64::from(u), i64::from(v));
        i64::from(self.a) * u * u
            + i64::from(self.b) * v * v
            + i64::from(self.c) * u * v
            + i64::from(self.d) * u
            + i64::from(self.e) * v
            + i64::from(self.f)
    }

    /// True when the curvature terms are all zero (a plane).
    #[must_use]
    pub const fn is_linear(&self) -> bool {
        self.a == 0 && self.b == 0 && self.c == 0
    }
}
