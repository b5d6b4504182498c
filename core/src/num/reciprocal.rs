//! `1 / x` without a divide: a table seed and two Newton steps in 32-bit
//! operands, for the one reciprocal per triangle that the fits divide by.

use super::product::mul_full_u;

/// `1 / x` as `mantissa / 2^shift`, `mantissa` in `[2^31, 2^32)`.
///
/// Relative error under `2^-30` (tested against exact division).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reciprocal {
    /// The normalised mantissa.
    pub mantissa: u32,
    /// The power of two it is divided by, `32..=63`.
    pub shift: u32,
}

/// Seeds: `round(2^63 / ((128 + i + 1/2) 2^24))` for the 128 buckets of a
/// normalised `x` (its seven bits below the leading one): within `2^-8`.
const SEED: [u32; 128] = {
    let mut t = [0u32; 128];
    let mut i = 0;
    while i < 128 {
        let mid = (2 * (128 + i as u64) + 1) << 23;
        t[i] = (((1u64 << 63) + mid / 2) / mid) as u32;
        i += 1;
    }
    t
};

/// One Newton step `m + m (2^63 - x m) / 2^63` for `x` in `[2^31, 2^32)`:
/// squares the relative error (plus one ulp of truncation).
#[inline(always)]
fn newton(x: u32, m: u64) -> u64 {
    // x m is within 2^-8 of 2^63: the wrapped difference is the signed error.
    let m32 = m.min(u64::from(u32::MAX)) as u32;
    let e = (1u64 << 63).wrapping_sub(mul_full_u(x, m32)) as i64;
    let e = e >> 25;
    let c = mul_full_u(m32, e.unsigned_abs() as u32) >> 38;
    if e < 0 {
        m - c
    } else {
        m + c
    }
}

/// The reciprocal of `x`, or `None` for 0.
///
/// ```
/// use quadshade::num::reciprocal;
/// let r = reciprocal(3).unwrap();
/// // 1000 / 3 by a multiply and a shift:
/// assert_eq!((1000 * u64::from(r.mantissa)) >> r.shift, 333);
/// ```
#[must_use]
pub fn reciprocal(x: u32) -> Option<Reciprocal> {
    if x == 0 {
        return None;
    }
    let lz = super::leading_zeros(x);
    let xn = x << lz;
    let m = u64::from(SEED[((xn >> 24) & 0x7f) as usize]);
    let m = newton(xn, newton(xn, m));
    // 1/x = 2^lz / xn = 2^lz m / 2^63; m reaches 2^32 only for xn = 2^31.
    Some(if m >> 32 != 0 {
        Reciprocal {
            mantissa: 1 << 31,
            shift: 62 - lz,
        }
    } else {
        Reciprocal {
            mantissa: m as u32,
            shift: 63 - lz,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reciprocal_is_within_2_pow_minus_30() {
        let mut x = 1u32;
        while x < u32::MAX - 3 {
            let r = reciprocal(x).unwrap();
            assert!((1u32 << 31..=u32::MAX).contains(&r.mantissa));
            let got = f64::from(r.mantissa) / 2f64.powi(r.shift as i32);
            let exact = 1.0 / f64::from(x);
            assert!(
                ((got - exact) / exact).abs() < 2f64.powi(-30),
                "x {x}: {got} vs {exact}"
            );
            x = x.saturating_add(1 + x / 997);
        }
        assert_eq!(reciprocal(0), None);
        for k in 0..32 {
            let r = reciprocal(1 << k).unwrap();
            let got = f64::from(r.mantissa) / 2f64.powi(r.shift as i32);
            assert!(
                (got * f64::from(1u32 << k) - 1.0).abs() < 2f64.powi(-30),
                "2^{k}"
            );
        }
    }
}
