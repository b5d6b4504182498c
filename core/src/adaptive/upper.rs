//! Non-negative numbers that only ever round up: the arithmetic of the
//! proven bound ([`super::bound`]).
//!
//! An [`Upper`] is `m 2^e` with a 16-bit mantissa `m` (its top bit set,
//! or the value zero), so a product is one 32-bit multiply (the
//! Cortex-M0's `muls`) and a sum a shift and an add. Every operation
//! rounds its result up, so a chain of them is never below the exact
//! value of the same formula, and above it by at most `2^-15` (relative)
//! per operation (`2^-7` for a square root, from a table). No float and no 64-bit multiply: the same bits on every
//! target, and no soft float where there is no FPU.
//!
//! ```
//! use quadshade::adaptive::upper::Upper;
//! let third = Upper::ratio(1, 3);
//! // Rounded up: three thirds are a little more than one.
//! let one = third.plus(third).plus(third);
//! assert!(Upper::int(1).le(one));
//! assert!(one.le(Upper::ratio(100_020, 100_000)));
//! let root = Upper::int(9).sqrt();
//! assert!(Upper::int(3).le(root) && root.le(Upper::ratio(3 * 129, 128)));
//! ```

use crate::num::{leading_zeros_u64, shl_u64, shr_u64};

/// The mantissa's width in bits.
const BITS: u32 = 16;

/// The smallest normalised mantissa.
const TOP: u32 = 1 << (BITS - 1);

/// A non-negative value `mantissa 2^exponent`, every operation on it
/// rounded up. The mantissa is 0 (the value zero, whatever the exponent)
/// or in `[2^15, 2^16)`, so the order of non-zero values is the order of
/// `(exponent, mantissa)`.
#[derive(Clone, Copy, Debug)]
pub struct Upper {
    mantissa: u32,
    exponent: i32,
}

impl Upper {
    /// Zero.
    pub const ZERO: Upper = Upper {
        mantissa: 0,
        exponent: 0,
    };

    /// One.
    pub const ONE: Upper = Upper {
        mantissa: TOP,
        exponent: 1 - BITS as i32,
    };

    /// `m 2^e` from a mantissa in `[2^15, 2^16]` (rounding up may have
    /// carried it to `2^16`).
    const fn carried(m: u32, e: i32) -> Upper {
        if m >> BITS != 0 {
            Upper {
                mantissa: m >> 1,
                exponent: e + 1,
            }
        } else {
            Upper {
                mantissa: m,
                exponent: e,
            }
        }
    }

    /// `x 2^-frac`, rounded up.
    #[must_use]
    pub fn scaled(x: u64, frac: i32) -> Upper {
        if x == 0 {
            return Upper::ZERO;
        }
        let bits = 64 - leading_zeros_u64(x);
        if bits <= BITS {
            let s = BITS - bits;
            return Upper {
                mantissa: (x as u32) << s,
                exponent: -frac - s as i32,
            };
        }
        let s = bits - BITS;
        let m = shr_u64(x, s) as u32;
        let lost = shl_u64(u64::from(m), s) != x;
        Upper::carried(m + u32::from(lost), s as i32 - frac)
    }

    /// A Q8.56 value, rounded up; a negative one is zero.
    #[must_use]
    pub fn q56(x: i64) -> Upper {
        Upper::scaled(x.max(0) as u64, 56)
    }

    /// A whole number.
    #[must_use]
    pub fn int(x: u64) -> Upper {
        Upper::scaled(x, 0)
    }

    /// `num / den`, rounded up (`den` not zero), for constants: evaluated
    /// at compile time where it is one.
    #[must_use]
    pub const fn ratio(num: u64, den: u64) -> Upper {
        assert!(den != 0);
        if num == 0 {
            return Upper::ZERO;
        }
        let (mut n, mut d, mut e) = (num as u128, den as u128, 0i32);
        while n < d << (BITS - 1) {
            n <<= 1;
            e -= 1;
        }
        while n >= d << BITS {
            d <<= 1;
            e += 1;
        }
        let q = n / d;
        let up = (q * d != n) as u128;
        Upper::carried((q + up) as u32, e)
    }

    /// The product, rounded up (by one unit of the last place, always).
    #[must_use]
    pub fn times(self, o: Upper) -> Upper {
        // Both in [2^15, 2^16): the product in [2^30, 2^32). A zero
        // mantissa gives a zero one (its exponent is then never read).
        let p = self.mantissa * o.mantissa;
        let s = if p >> 31 != 0 { BITS } else { BITS - 1 };
        let m = (p >> s) + u32::from(p != 0);
        Upper::carried(m, self.exponent + o.exponent + s as i32)
    }

    /// The sum, rounded up.
    #[must_use]
    pub fn plus(self, o: Upper) -> Upper {
        if o.mantissa == 0 {
            return self;
        }
        if self.mantissa == 0 {
            return o;
        }
        let (a, b) = if o.exponent <= self.exponent {
            (self, o)
        } else {
            (o, self)
        };
        let d = (a.exponent - b.exponent) as u32;
        let b_m = if d >= BITS {
            // b < 2^a.exponent: one unit of a's last place covers it.
            1
        } else {
            shr_up(b.mantissa, d)
        };
        let s = a.mantissa + b_m;
        if s >> BITS == 0 {
            Upper {
                mantissa: s,
                exponent: a.exponent,
            }
        } else {
            Upper::carried((s >> 1) + (s & 1), a.exponent + 1)
        }
    }

    /// `self^k`, rounded up: repeated squaring.
    #[must_use]
    pub fn pow(self, k: u32) -> Upper {
        let (mut acc, mut base, mut k) = (Upper::ONE, self, k);
        while k > 0 {
            if k & 1 == 1 {
                acc = acc.times(base);
            }
            k >>= 1;
            if k > 0 {
                base = base.times(base);
            }
        }
        acc
    }

    /// Whether `self <= o`.
    #[must_use]
    pub fn le(self, o: Upper) -> bool {
        if self.mantissa == 0 {
            return true;
        }
        if o.mantissa == 0 {
            return false;
        }
        (self.exponent, self.mantissa) <= (o.exponent, o.mantissa)
    }

    /// The smaller of the two.
    #[must_use]
    pub fn min(self, o: Upper) -> Upper {
        if self.le(o) {
            self
        } else {
            o
        }
    }

    /// The square root, rounded up (within `2^-7`, relative): a table of
    /// the roots of the top of each of 128 buckets of the mantissa, for
    /// even and odd exponents.
    #[must_use]
    pub fn sqrt(self) -> Upper {
        if self.mantissa == 0 {
            return Upper::ZERO;
        }
        // m 2^e with m in bucket i: m < (i + 1) 2^8 (i from 128 to 255),
        // so sqrt(m 2^e) < sqrt((i + 1) 2^24) 2^(e / 2 - 8) for e even and
        // sqrt((i + 1) 2^25) 2^((e - 1) / 2 - 8) for e odd.
        let bucket = ((self.mantissa >> 8) - 128) as usize;
        let odd = self.exponent & 1;
        let half = (self.exponent - odd) / 2;
        Upper::scaled(u64::from(ROOT_TABLE[odd as usize][bucket]), 8 - half)
    }

    /// The value times `2^k` rounded up to a whole number, saturating at
    /// `i64::MAX`.
    #[must_use]
    pub fn ceil_times_pow2(self, k: i32) -> i64 {
        if self.mantissa == 0 {
            return 0;
        }
        let e = self.exponent + k;
        if e >= 0 {
            if e >= 63 - BITS as i32 {
                return i64::MAX;
            }
            return i64::from(self.mantissa) << e;
        }
        let s = (-e) as u32;
        if s >= BITS {
            return 1;
        }
        i64::from(shr_up(self.mantissa, s))
    }
}

impl PartialEq for Upper {
    fn eq(&self, o: &Upper) -> bool {
        self.le(*o) && o.le(*self)
    }
}

impl Eq for Upper {}

#[cfg(test)]
impl Upper {
    /// The exact value, as f64 (every `Upper` is one).
    pub(crate) fn to_f64(self) -> f64 {
        f64::from(self.mantissa) * 2f64.powi(self.exponent)
    }
}

/// `x >> s` rounded up, `s < 32`.
fn shr_up(x: u32, s: u32) -> u32 {
    let q = x >> s;
    q + u32::from(q << s != x)
}

/// `ceil(sqrt((i + 129) 2^24))` and `ceil(sqrt((i + 129) 2^25))` for the
/// 128 buckets `i` of [`Upper::sqrt`].
const ROOT_TABLE: [[u32; 128]; 2] = {
    let mut t = [[0u32; 128]; 2];
    let mut i = 0;
    while i < 128 {
        t[0][i] = ceil_sqrt(((i as u64) + 129) << 24);
        t[1][i] = ceil_sqrt(((i as u64) + 129) << 25);
        i += 1;
    }
    t
};

/// `ceil(sqrt(n))`, for the table.
const fn ceil_sqrt(n: u64) -> u32 {
    let (mut lo, mut hi) = (0u64, 1u64 << 32);
    // The smallest r with r^2 >= n.
    while lo < hi {
        let mid = (lo + hi) / 2;
        if mid * mid >= n {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(x: Upper) -> f64 {
        x.to_f64()
    }

    fn seeded(seed: &mut u64) -> u64 {
        crate::num::xorshift::xorshift64(seed)
    }

    #[test]
    fn conversions_round_up_by_less_than_one_part_in_2_15() {
        let mut seed = 0x1234_5678_9abc_def0;
        for _ in 0..10_000 {
            let x = seeded(&mut seed) >> (seeded(&mut seed) % 64);
            let frac = (seeded(&mut seed) % 80) as i32 - 20;
            let exact = x as f64 * 2f64.powi(-frac);
            let up = value(Upper::scaled(x, frac));
            assert!(up >= exact, "{x} {frac}");
            assert!(up <= exact * (1.0 + 2f64.powi(-15)), "{x} {frac}");
        }
        assert_eq!(Upper::scaled(0, 5), Upper::ZERO);
        assert_eq!(Upper::int(1), Upper::ONE);
        assert_eq!(Upper::q56(-3), Upper::ZERO);
        assert_eq!(Upper::q56(1 << 56), Upper::ONE);
    }

    #[test]
    fn operations_round_up_by_less_than_one_part_in_2_15() {
        let mut seed = 0x0fed_cba9_8765_4321;
        let mut any = || {
            let x = seeded(&mut seed) >> (seeded(&mut seed) % 64);
            Upper::scaled(x, (seeded(&mut seed) % 100) as i32 - 30)
        };
        let slack = 1.0 + 2f64.powi(-15);
        for _ in 0..10_000 {
            let (a, b) = (any(), any());
            let (x, y) = (value(a), value(b));
            let p = value(a.times(b));
            assert!(p >= x * y && p <= x * y * slack, "{a:?} {b:?}");
            let s = value(a.plus(b));
            assert!(s >= x + y && s <= (x + y) * slack, "{a:?} {b:?}");
            let k = (a.mantissa ^ b.mantissa) % 9;
            let p = value(a.pow(k));
            // k - 1 products at most (none for k = 0 or 1), each rounded.
            let exact = x.powi(k as i32);
            let slack_k = (1.0 + 2f64.powi(-15)).powi(2 * k as i32);
            if exact > 1e-250 && exact < 1e250 {
                assert!(p >= exact && p <= exact * slack_k, "{a:?} {k}");
            }
            // The root is the top of the mantissa's bucket: within 2^-7.
            let r = value(a.sqrt());
            assert!(r * r >= x && r <= x.sqrt() * (1.0 + 2f64.powi(-7)), "{a:?}");
            assert_eq!(a.le(b), x <= y);
            assert_eq!(value(a.min(b)), x.min(y));
            let k = 20;
            let c = a.ceil_times_pow2(k);
            let want = (x * 2f64.powi(k)).ceil();
            if c == i64::MAX {
                assert!(want >= 2f64.powi(62), "{a:?}");
            } else {
                assert!(
                    c as f64 >= want && (c as f64) <= want * slack + 1.0,
                    "{a:?}"
                );
            }
        }
    }

    #[test]
    fn ratios_are_rounded_up() {
        for (n, d) in [
            (1, 3),
            (2, 3),
            (41, 5),
            (3272, 10_000),
            (1_732_051, 18_000_000),
        ] {
            let exact = n as f64 / d as f64;
            let up = value(Upper::ratio(n, d));
            assert!(up >= exact && up <= exact * (1.0 + 2f64.powi(-15)));
        }
        assert_eq!(Upper::ratio(1, 2).plus(Upper::ratio(1, 2)), Upper::ONE);
        assert_eq!(Upper::ratio(0, 7), Upper::ZERO);
    }

    #[test]
    fn square_roots_are_upper_bounds_within_2_7() {
        for x in [
            1u64,
            2,
            3,
            4,
            9,
            1 << 40,
            255 * 255,
            (255 * 255) << 33,
            u64::MAX,
        ] {
            let r = value(Upper::int(x).sqrt());
            let exact = (x as f64).sqrt();
            assert!(r >= exact && r <= exact * (1.0 + 2f64.powi(-7)), "{x}");
        }
        assert_eq!(Upper::ZERO.sqrt(), Upper::ZERO);
    }
}
