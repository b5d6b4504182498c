//! Leading zeros without a library call on cores that have no `clz`
//! instruction (ARMv6-M): three compares and shifts and a 16-entry table,
//! inline, where the generic routine costs a call and tens of
//! instructions. Elsewhere the instruction itself.

/// Leading zeros of each 4-bit value.
#[cfg(any(thumb_v6m, test))]
const NIBBLE: [u8; 16] = [4, 3, 2, 2, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0];

/// `x.leading_zeros()`.
///
/// ```
/// use quadshade::num::leading_zeros;
/// assert_eq!(leading_zeros(0), 32);
/// assert_eq!(leading_zeros(1), 31);
/// assert_eq!(leading_zeros(u32::MAX), 0);
/// ```
#[must_use]
#[inline(always)]
pub fn leading_zeros(x: u32) -> u32 {
    #[cfg(thumb_v6m)]
    {
        by_nibbles(x)
    }
    #[cfg(not(thumb_v6m))]
    {
        x.leading_zeros()
    }
}

/// Leading zeros by halving: 16, 8 and 4 bits, then the table.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn by_nibbles(x: u32) -> u32 {
    let (mut x, mut n) = (x, 0);
    if x >> 16 == 0 {
        n += 16;
        x <<= 16;
    }
    if x >> 24 == 0 {
        n += 8;
        x <<= 8;
    }
    if x >> 28 == 0 {
        n += 4;
        x <<= 4;
    }
    n + u32::from(NIBBLE[(x >> 28) as usize])
}

/// `x.leading_zeros()` for 64 bits, from the two halves.
///
/// ```
/// use quadshade::num::leading_zeros_u64;
/// assert_eq!(leading_zeros_u64(0), 64);
/// assert_eq!(leading_zeros_u64(1 << 40), 23);
/// ```
#[must_use]
#[inline(always)]
pub fn leading_zeros_u64(x: u64) -> u32 {
    let high = (x >> 32) as u32;
    if high == 0 {
        32 + leading_zeros(x as u32)
    } else {
        leading_zeros(high)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bit_length_counts() {
        for k in 0..32 {
            for x in [1u32 << k, (1u32 << k) | 1, (2u32 << k).wrapping_sub(1)] {
                assert_eq!(leading_zeros(x), x.leading_zeros(), "{x:#x}");
                assert_eq!(by_nibbles(x), x.leading_zeros(), "{x:#x}");
            }
        }
        assert_eq!(by_nibbles(0), 32);
        for k in 0..64 {
            let x = 1u64 << k;
            assert_eq!(leading_zeros_u64(x), x.leading_zeros());
            assert_eq!(leading_zeros_u64(x | 1), (x | 1).leading_zeros());
        }
    }
}
