//! Floor division of `i32` by a positive divisor, with the remainder: on
//! ARMv6-M, which has no divide instruction, a quotient under 8 in
//! magnitude (an edge's slope, or the column it crosses a row at, in a
//! small triangle) takes three compare-and-subtract steps instead of the
//! library's division. The same quotient and remainder either way.

/// `(floor(n / d), n - d floor(n / d))` for `d > 0`: the remainder is in
/// `0..d`.
///
/// ```
/// use quadshade::num::floor_div_rem;
/// assert_eq!(floor_div_rem(7, 2), (3, 1));
/// assert_eq!(floor_div_rem(-7, 2), (-4, 1));
/// assert_eq!(floor_div_rem(-8, 2), (-4, 0));
/// assert_eq!(floor_div_rem(i32::MIN, 1), (i32::MIN, 0));
/// ```
#[must_use]
#[inline(always)]
pub fn floor_div_rem(n: i32, d: i32) -> (i32, i32) {
    debug_assert!(d > 0);
    #[cfg(thumb_v6m)]
    {
        if let Some(qr) = short_quotient(n, d) {
            return qr;
        }
    }
    by_division(n, d)
}

/// One truncating division and a correction.
#[inline(always)]
fn by_division(n: i32, d: i32) -> (i32, i32) {
    let q = n / d;
    let r = n - q * d;
    if r < 0 {
        (q - 1, r + d)
    } else {
        (q, r)
    }
}

/// Quotient bits the short path finds. With four or more the M0's
/// bunny frame was 15 % dearer (measured), not cheaper.
#[cfg(any(thumb_v6m, test))]
const STEPS: u32 = 3;

/// [`floor_div_rem`] when `|n| < 2^STEPS d`, by restoring division of
/// `|n|` in `STEPS` steps (`2^(STEPS - 1) d` down to `d`); `None`
/// otherwise.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn short_quotient(n: i32, d: i32) -> Option<(i32, i32)> {
    let (m, d) = (n.unsigned_abs(), d as u32);
    // d 2^STEPS fits u32 for d < 2^(32 - STEPS); larger divisors take
    // the division.
    if d >= 1 << (32 - STEPS) || m >= d << STEPS {
        return None;
    }
    let (mut q, mut r) = (0u32, m);
    // Written out: a loop of these is not unrolled on ARMv6-M.
    let mut step = |k: u32| {
        if r >= d << k {
            r -= d << k;
            q |= 1 << k;
        }
    };
    step(2);
    step(1);
    step(0);
    let (q, r) = (q as i32, r as i32);
    Some(if n >= 0 || r == 0 {
        (if n >= 0 { q } else { -q }, r)
    } else {
        (-q - 1, d as i32 - r)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_short_path_equals_the_division() {
        let mut seed = 0x2545_f491u32;
        let mut next = || crate::num::xorshift::xorshift32(&mut seed);
        let divisors = [
            1,
            2,
            3,
            7,
            255,
            256,
            257,
            1 << 20,
            (1 << 29) - 1,
            1 << 29,
            i32::MAX,
        ];
        for &d in &divisors {
            for n in [
                0,
                1,
                -1,
                d - 1,
                1 - d,
                d,
                -d,
                d.wrapping_mul(255),
                d.wrapping_mul(-255),
                d.wrapping_mul(256),
                i32::MAX,
                i32::MIN,
            ] {
                if let Some(qr) = short_quotient(n, d) {
                    assert_eq!(qr, by_division(n, d), "{n} / {d}");
                }
            }
        }
        for _ in 0..200_000 {
            let d = (next() >> (next() % 32)).max(1) as i32 & i32::MAX;
            let d = d.max(1);
            let n = (next() as i32) >> (next() % 32);
            if let Some(qr) = short_quotient(n, d) {
                assert_eq!(qr, by_division(n, d), "{n} / {d}");
            }
            assert_eq!(floor_div_rem(n, d), by_division(n, d));
        }
        // Every quotient under 2^STEPS takes the short path.
        let top = (1 << STEPS) * 255;
        assert!(short_quotient(1 - top, 255).is_some());
        assert!(short_quotient(top, 255).is_none());
    }
}
