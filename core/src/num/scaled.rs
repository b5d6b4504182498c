//! Block floating point: `mantissa 2^exponent` with a 31-bit mantissa, for
//! the few fit numerators too large for `i64` (triangles wider than 128
//! px). Every operation keeps 30 bits of relative precision and is made of
//! integer operations only, so its bits are the same on every target.

use super::product::mul_full;
use core::ops::{Add, Mul, Neg, Sub};

/// `mantissa * 2^exponent`; the mantissa is 0 or has its magnitude in
/// `[2^30, 2^31)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scaled {
    /// The signed mantissa.
    pub mantissa: i32,
    /// The power of two it is multiplied by.
    pub exponent: i32,
}

impl Scaled {
    /// Zero.
    pub const ZERO: Scaled = Scaled {
        mantissa: 0,
        exponent: 0,
    };

    /// `x` exactly when it has at most 31 significant bits, else rounded
    /// towards zero (relative error under `2^-30`).
    #[must_use]
    pub fn from_i64(x: i64) -> Scaled {
        if x == 0 {
            return Scaled::ZERO;
        }
        // Magnitude in [2^30, 2^31): 33 leading zeros in 64 bits. The
        // magnitude is truncated, so both signs round towards zero.
        let mag = x.unsigned_abs();
        let shift = 33 - super::leading_zeros_u64(mag) as i32;
        let m = if shift >= 0 {
            super::shr_u64(mag, shift as u32)
        } else {
            super::shl_u64(mag, (-shift) as u32)
        } as i32;
        Scaled {
            mantissa: if x < 0 { -m } else { m },
            exponent: shift,
        }
    }

    /// `x` exactly.
    #[must_use]
    pub fn from_i32(x: i32) -> Scaled {
        Scaled::from_i64(i64::from(x))
    }

    /// `self * 2^k`, exact.
    #[must_use]
    pub const fn times_pow2(self, k: i32) -> Scaled {
        Scaled {
            mantissa: self.mantissa,
            exponent: self.exponent + k,
        }
    }

    /// `round(self * 2^k)` (half away from zero) as `i64`, or `None` when
    /// it does not fit.
    #[must_use]
    pub fn to_i64(self, k: i32) -> Option<i64> {
        let e = self.exponent + k;
        let m = i64::from(self.mantissa);
        if m == 0 {
            return Some(0);
        }
        if e >= 0 {
            // |m| < 2^31: fits while e <= 32.
            return (e <= 32).then(|| super::shl_u64(m as u64, e as u32) as i64);
        }
        let s = -e;
        if s > 40 {
            return Some(0);
        }
        let half = super::shl_u64(1, (s - 1) as u32) as i64;
        let mag = super::shr_i64(m.abs() + half, s as u32);
        Some(if m < 0 { -mag } else { mag })
    }
}

/// `a * b`, relative error under `2^-30`.
impl Mul for Scaled {
    type Output = Scaled;
    fn mul(self, b: Scaled) -> Scaled {
        let p = Scaled::from_i64(mul_full(self.mantissa, b.mantissa));
        Scaled {
            mantissa: p.mantissa,
            exponent: p.exponent + self.exponent + b.exponent,
        }
    }
}

/// `-a`, exact (the mantissa never is `i32::MIN`).
impl Neg for Scaled {
    type Output = Scaled;
    fn neg(self) -> Scaled {
        Scaled {
            mantissa: -self.mantissa,
            exponent: self.exponent,
        }
    }
}

/// `a + b`: error under `2^-30 (|a| + |b|)`.
impl Add for Scaled {
    type Output = Scaled;
    fn add(self, b: Scaled) -> Scaled {
        if self.mantissa == 0 {
            return b;
        }
        if b.mantissa == 0 {
            return self;
        }
        let (hi, lo) = if self.exponent >= b.exponent {
            (self, b)
        } else {
            (b, self)
        };
        // Both mantissas widened by 31 bits, the smaller aligned to the
        // larger: the sum keeps every bit the result can hold.
        let gap = hi.exponent - lo.exponent;
        let wide_lo = if gap >= 62 {
            0
        } else {
            super::shr_i64(i64::from(lo.mantissa) << 31, gap as u32)
        };
        let sum = Scaled::from_i64((i64::from(hi.mantissa) << 31) + wide_lo);
        Scaled {
            mantissa: sum.mantissa,
            exponent: sum.exponent + hi.exponent - 31,
        }
    }
}

/// `a - b`.
impl Sub for Scaled {
    type Output = Scaled;
    fn sub(self, b: Scaled) -> Scaled {
        self + -b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(x: Scaled) -> f64 {
        f64::from(x.mantissa) * 2f64.powi(x.exponent)
    }

    #[test]
    fn operations_keep_30_bits() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            let s = crate::num::xorshift::xorshift64(&mut seed);
            s as i64 >> (s % 40)
        };
        for _ in 0..20_000 {
            let (a, b) = (next(), next());
            let (sa, sb) = (Scaled::from_i64(a), Scaled::from_i64(b));
            // Operands rounded once each, the result once more: 3 2^-30 < 2^-28.
            let rel =
                |got: f64, exact: f64, scale: f64| (got - exact).abs() <= scale * 2f64.powi(-28);
            assert!(rel(f(sa), a as f64, (a as f64).abs()));
            assert!(rel(
                f(sa * sb),
                a as f64 * b as f64,
                (a as f64 * b as f64).abs()
            ));
            // Each operand was rounded once already: 2^-29 of their sum.
            let big = (a as f64).abs() + (b as f64).abs();
            assert!(rel(f(sa + sb), a as f64 + b as f64, big));
            assert!(rel(f(sa - sb), a as f64 - b as f64, big));
            if let Some(x) = sa.to_i64(-3) {
                assert!((x as f64 - f(sa) / 8.0).abs() <= 0.5);
            }
        }
        assert_eq!(Scaled::from_i32(-5).to_i64(0), Some(-5));
        assert_eq!(Scaled::from_i32(3).to_i64(-1), Some(2));
        assert_eq!(Scaled::from_i32(-3).to_i64(-1), Some(-2));
    }
}
