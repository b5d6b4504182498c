//! `a * b` for 32-bit operands, exact in 64 bits.

/// `a * b`, exact: the full 64-bit product of two `u32`.
///
/// ```
/// use quadshade::num::mul_full_u;
/// assert_eq!(mul_full_u(u32::MAX, u32::MAX), u64::from(u32::MAX) * u64::from(u32::MAX));
/// ```
#[must_use]
#[inline(always)]
pub fn mul_full_u(a: u32, b: u32) -> u64 {
    #[cfg(thumb_v6m)]
    {
        halves_u(a, b)
    }
    #[cfg(not(thumb_v6m))]
    {
        u64::from(a) * u64::from(b)
    }
}

/// `a * b`, exact: the full 64-bit product of two `i32`.
///
/// ```
/// use quadshade::num::mul_full;
/// assert_eq!(mul_full(i32::MIN, i32::MIN), 1 << 62);
/// assert_eq!(mul_full(-3, 1 << 30), -3 << 30);
/// ```
#[must_use]
#[inline(always)]
pub fn mul_full(a: i32, b: i32) -> i64 {
    #[cfg(thumb_v6m)]
    {
        let p = halves_u(a.unsigned_abs(), b.unsigned_abs()) as i64;
        // |a b| <= 2^62, so the magnitude and its negation fit.
        if (a ^ b) < 0 {
            -p
        } else {
            p
        }
    }
    #[cfg(not(thumb_v6m))]
    {
        i64::from(a) * i64::from(b)
    }
}

/// `a * b`, exact, for a 16-bit second factor: two 32-bit products on
/// ARMv6-M (the high and the low half of `a` times `b`).
///
/// ```
/// use quadshade::num::mul_32x16;
/// assert_eq!(mul_32x16(i32::MIN, i16::MIN), 1 << 46);
/// ```
#[must_use]
#[inline(always)]
pub fn mul_32x16(a: i32, b: i16) -> i64 {
    #[cfg(thumb_v6m)]
    {
        // a = high 2^16 + low, low in [0, 2^16): both products fit i32.
        let (high, low) = (a >> 16, a & 0xffff);
        (i64::from(high * i32::from(b)) << 16) + i64::from(low * i32::from(b))
    }
    #[cfg(not(thumb_v6m))]
    {
        i64::from(a) * i64::from(b)
    }
}

/// `a b - c d`, exact: a 2D cross product (twice a triangle's signed
/// area). On ARMv6-M, factors that all fit `i16` take two 32-bit
/// multiplies (each product under 2^30, their difference under 2^31);
/// elsewhere, or for larger factors, two full products.
///
/// ```
/// use quadshade::num::cross;
/// assert_eq!(cross(3, 4, 2, 5), 2);
/// assert_eq!(cross(1 << 27, 1 << 27, -(1 << 27), 1 << 27), 1 << 55);
/// ```
#[must_use]
#[inline(always)]
pub fn cross(a: i32, b: i32, c: i32, d: i32) -> i64 {
    #[cfg(thumb_v6m)]
    {
        cross_of_shorts(a, b, c, d).unwrap_or_else(|| mul_full(a, b) - mul_full(c, d))
    }
    #[cfg(not(thumb_v6m))]
    {
        mul_full(a, b) - mul_full(c, d)
    }
}

/// `a b - c d` in `i32` when every factor fits `i16`.
#[inline(always)]
#[cfg(any(thumb_v6m, test))]
fn cross_of_shorts(a: i32, b: i32, c: i32, d: i32) -> Option<i64> {
    let short = |x: i32| x.wrapping_add(1 << 15) as u32 >> 16 == 0;
    (short(a) && short(b) && short(c) && short(d)).then(|| i64::from(a * b - c * d))
}

/// The product from four 16 x 16 -> 32-bit multiplies (single `muls` each
/// on ARMv6-M) and 64-bit adds.
#[inline(always)]
#[cfg_attr(not(any(thumb_v6m, test)), allow(dead_code))]
fn halves_u(a: u32, b: u32) -> u64 {
    let (al, ah) = (a & 0xffff, a >> 16);
    let (bl, bh) = (b & 0xffff, b >> 16);
    let low = u64::from(al * bl);
    let high = u64::from(ah * bh) << 32;
    // ah bl + al bh < 2^33: summed in 64 bits.
    let middle = (u64::from(ah * bl) + u64::from(al * bh)) << 16;
    low + middle + high
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cross_product_is_exact_for_short_and_long_factors() {
        let edges = [
            0,
            1,
            -1,
            0x7fff,
            -0x8000,
            0x8000,
            -0x8001,
            1 << 27,
            -(1 << 27),
        ];
        for &a in &edges {
            for &b in &edges {
                for &c in &edges {
                    for &d in &edges {
                        let exact = i64::from(a) * i64::from(b) - i64::from(c) * i64::from(d);
                        assert_eq!(cross(a, b, c, d), exact, "{a} {b} {c} {d}");
                        let shorts = [a, b, c, d].iter().all(|x| i16::try_from(*x).is_ok());
                        let by_shorts = cross_of_shorts(a, b, c, d);
                        assert_eq!(by_shorts, shorts.then_some(exact), "{a} {b} {c} {d}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_halves_give_the_full_product() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || crate::num::xorshift::xorshift64(&mut seed) as u32;
        let edges = [0, 1, 0xffff, 0x1_0000, 0x7fff_ffff, 0x8000_0000, u32::MAX];
        for &a in &edges {
            for &b in &edges {
                assert_eq!(halves_u(a, b), u64::from(a) * u64::from(b));
            }
        }
        for _ in 0..100_000 {
            let (a, b) = (next(), next());
            assert_eq!(halves_u(a, b), u64::from(a) * u64::from(b));
            let (sa, sb) = (a as i32, b as i32);
            assert_eq!(mul_full(sa, sb), i64::from(sa) * i64::from(sb));
            let hb = sb as i16;
            let (high, low) = (sa >> 16, sa & 0xffff);
            let halves = (i64::from(high * i32::from(hb)) << 16) + i64::from(low * i32::from(hb));
            assert_eq!(halves, i64::from(sa) * i64::from(hb));
        }
    }
}
