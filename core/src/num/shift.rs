//! 64-bit shifts by a variable amount, from the 32-bit halves on ARMv6-M,
//! where the compiler calls a library routine for each (`__aeabi_llsr`,
//! `__aeabi_llsl`, `__aeabi_lasr`); elsewhere the operator. The same
//! value either way.

/// `x >> s` for `s < 64`.
///
/// ```
/// use quadshade::num::shr_u64;
/// assert_eq!(shr_u64(0x1234_5678_9abc_def0, 4), 0x0123_4567_89ab_cdef);
/// assert_eq!(shr_u64(u64::MAX, 63), 1);
/// ```
#[must_use]
#[inline(always)]
pub fn shr_u64(x: u64, s: u32) -> u64 {
    debug_assert!(s < 64);
    #[cfg(thumb_v6m)]
    {
        shr_u64_halves(x, s)
    }
    #[cfg(not(thumb_v6m))]
    {
        x >> s
    }
}

/// `x << s` for `s < 64` (the bits shifted out are lost).
///
/// ```
/// use quadshade::num::shl_u64;
/// assert_eq!(shl_u64(0x0123_4567_89ab_cdef, 4), 0x1234_5678_9abc_def0);
/// assert_eq!(shl_u64(1, 63), 1 << 63);
/// ```
#[must_use]
#[inline(always)]
pub fn shl_u64(x: u64, s: u32) -> u64 {
    debug_assert!(s < 64);
    #[cfg(thumb_v6m)]
    {
        shl_u64_halves(x, s)
    }
    #[cfg(not(thumb_v6m))]
    {
        x << s
    }
}

/// `x >> s` for `s < 64`, arithmetic (rounds towards minus infinity).
///
/// ```
/// use quadshade::num::shr_i64;
/// assert_eq!(shr_i64(-(1 << 40) - 1, 40), -2);
/// assert_eq!(shr_i64(i64::MIN, 63), -1);
/// ```
#[must_use]
#[inline(always)]
pub fn shr_i64(x: i64, s: u32) -> i64 {
    debug_assert!(s < 64);
    #[cfg(thumb_v6m)]
    {
        shr_i64_halves(x, s)
    }
    #[cfg(not(thumb_v6m))]
    {
        x >> s
    }
}

/// [`shr_u64`] from the halves: the low half takes the high half's
/// bits shifted out.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn shr_u64_halves(x: u64, s: u32) -> u64 {
    let (high, low) = ((x >> 32) as u32, x as u32);
    match s {
        0 => x,
        1..=31 => (u64::from(high >> s) << 32) | u64::from((low >> s) | (high << (32 - s))),
        _ => u64::from(high >> (s - 32)),
    }
}

/// [`shl_u64`] from the halves.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn shl_u64_halves(x: u64, s: u32) -> u64 {
    let (high, low) = ((x >> 32) as u32, x as u32);
    match s {
        0 => x,
        1..=31 => (u64::from((high << s) | (low >> (32 - s))) << 32) | u64::from(low << s),
        _ => u64::from(low << (s - 32)) << 32,
    }
}

/// [`shr_i64`] from the halves: the high half shifted arithmetically.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn shr_i64_halves(x: i64, s: u32) -> i64 {
    let (high, low) = ((x >> 32) as i32, x as u32);
    match s {
        0 => x,
        1..=31 => {
            (i64::from(high >> s) << 32) | i64::from((low >> s) | ((high as u32) << (32 - s)))
        }
        _ => i64::from(high >> (s - 32)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_halves_give_the_operators_values() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for k in 0..20_000 {
            let x = crate::num::xorshift::xorshift64(&mut seed);
            let x = if k % 3 == 0 { x >> (k % 64) } else { x };
            for s in 0..64 {
                assert_eq!(shr_u64_halves(x, s), x >> s, "{x:#x} >> {s}");
                assert_eq!(shl_u64_halves(x, s), x << s, "{x:#x} << {s}");
                assert_eq!(
                    shr_i64_halves(x as i64, s),
                    (x as i64) >> s,
                    "{x:#x} >> {s}"
                );
            }
        }
    }
}
