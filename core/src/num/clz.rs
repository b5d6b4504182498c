//! Leading zeros without a library call on cores that have no `clz`
//! instruction (ARMv6-M): two compares and shifts and a 256-entry table,
//! inline, where the generic routine costs a call and tens of
//! instructions. Elsewhere the instruction itself.

/// Leading zeros of each 8-bit value.
#[cfg(any(thumb_v6m, test))]
const BYTE: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut i = 0;
    while i < 256 {
        t[i] = (i as u8).leading_zeros() as u8;
        i += 1;
    }
    t
};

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
        by_bytes(x)
    }
    #[cfg(not(thumb_v6m))]
    {
        x.leading_zeros()
    }
}

/// Leading zeros by halving: 16 and 8 bits, then the table.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn by_bytes(x: u32) -> u32 {
    let (mut x, mut n) = (x, 0);
    if x >> 16 == 0 {
        n += 16;
        x <<= 16;
    }
    if x >> 24 == 0 {
        n += 8;
        x <<= 8;
    }
    n + u32::from(BYTE[(x >> 24) as usize])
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
                assert_eq!(by_bytes(x), x.leading_zeros(), "{x:#x}");
            }
        }
        assert_eq!(by_bytes(0), 32);
        for k in 0..64 {
            let x = 1u64 << k;
            assert_eq!(leading_zeros_u64(x), x.leading_zeros());
            assert_eq!(leading_zeros_u64(x | 1), (x | 1).leading_zeros());
        }
    }
}
