//! A 64-bit magnitude cut to its top 32 bits and a power of two, the
//! first step of every block-floating-point product (the projection's
//! divisions by `W`, the fits' divisions by the determinant), in 32-bit
//! operations: on ARMv6-M a 64-bit shift by a variable amount is a
//! library call.

use super::leading_zeros;

/// `x` as a 32-bit mantissa and its power of two, `x ~ m 2^e`, truncated
/// (relative error under 2^-31); `x` itself when it fits 32 bits.
///
/// ```
/// use quadshade::num::top32_u;
/// assert_eq!(top32_u(5), (5, 0));
/// assert_eq!(top32_u(u64::MAX), (u32::MAX, 32));
/// assert_eq!(top32_u(3 << 40), (3 << 30, 10));
/// ```
#[must_use]
#[inline(always)]
pub fn top32_u(x: u64) -> (u32, i32) {
    let (high, low) = ((x >> 32) as u32, x as u32);
    if high == 0 {
        return (low, 0);
    }
    // x >> (32 - lz) from the halves: the high half moved up by lz, the
    // low half's top lz bits below it.
    let lz = leading_zeros(high);
    let mantissa = match lz {
        0 => high,
        _ => (high << lz) | (low >> (32 - lz)),
    };
    (mantissa, 32 - lz as i32)
}

/// `|x|` as [`top32_u`] gives it.
///
/// ```
/// use quadshade::num::top32;
/// assert_eq!(top32(-(3 << 40)), (3 << 30, 10));
/// ```
#[must_use]
#[inline(always)]
pub fn top32(x: i64) -> (u32, i32) {
    top32_u(x.unsigned_abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition: `x >> (32 - lz)` for a 64-bit `x` over 32 bits.
    fn by_u64_shift(x: u64) -> (u32, i32) {
        let lz = x.leading_zeros() as i32;
        if lz >= 32 {
            (x as u32, 0)
        } else {
            ((x >> (32 - lz)) as u32, 32 - lz)
        }
    }

    #[test]
    fn the_halves_give_the_shifted_top_bits() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for k in 0..64 {
            for x in [1u64 << k, (1u64 << k) | 1, (2u64 << k).wrapping_sub(1)] {
                assert_eq!(top32_u(x), by_u64_shift(x), "{x:#x}");
            }
        }
        for _ in 0..10_000 {
            let x = crate::num::xorshift::xorshift64(&mut seed);
            let x = x >> (x % 64);
            assert_eq!(top32_u(x), by_u64_shift(x), "{x:#x}");
        }
        assert_eq!(top32_u(0), (0, 0));
        assert_eq!(top32(i64::MIN), by_u64_shift(1 << 63));
    }
}
