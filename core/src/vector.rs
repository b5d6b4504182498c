//! Q4.28 fixed-point 3-vectors for normals and light directions.
//!
//! | property | value                                                   |
//! |----------|---------------------------------------------------------|
//! | storage  | `i32` per component                                     |
//! | fraction | 28 bits, step 3.7e-9                                    |
//! | range    | -8 ..< 8 (a sum of two unit normals, 2, fits)           |
//!
//! Normalising uses an exact integer square root (floor) of the `u64`
//! squared length and one `i64` division for the reciprocal, so a unit
//! vector is within about 2^-27 of the f64 one per component. Products are
//! widened to 64 bits.

/// Fraction bits of [`Vec3q`] components.
pub const VEC_FRAC: u32 = 28;

/// 1.0 in Q4.28.
pub const VEC_ONE: i32 = 1 << VEC_FRAC;

/// A 3-vector, Q4.28 per component.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Vec3q(pub [i32; 3]);

/// `floor(sqrt(x))`, exact, bit by bit (32 iterations, no multiply).
///
/// ```
/// use quadshade::vector::isqrt;
/// assert_eq!(isqrt(0), 0);
/// assert_eq!(isqrt(15), 3);
/// assert_eq!(isqrt(16), 4);
/// assert_eq!(isqrt(u64::MAX), u32::MAX as u64);
/// ```
#[must_use]
pub const fn isqrt(x: u64) -> u64 {
    let mut rem = x;
    let mut root = 0u64;
    let mut bit = 1u64 << 62;
    while bit > x {
        bit >>= 2;
    }
    while bit != 0 {
        if rem >= root + bit {
            rem -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    root
}

impl Vec3q {
    /// The zero vector.
    pub const ZERO: Vec3q = Vec3q([0; 3]);

    /// From f32 components; `None` for NaN, infinity or `|c| >= 8`.
    #[must_use]
    pub fn from_f32(v: [f32; 3]) -> Option<Vec3q> {
        let mut out = [0i32; 3];
        for (o, c) in out.iter_mut().zip(v) {
            if c.is_nan() || c.abs() >= 8.0 {
                return None;
            }
            *o = libm::roundf(c * VEC_ONE as f32) as i32;
        }
        Some(Vec3q(out))
    }

    /// `a . b` in Q4.28 (saturating: two unit vectors give at most 1).
    #[must_use]
    #[inline]
    pub fn dot(self, b: Vec3q) -> i32 {
        let s: i64 = (0..3)
            .map(|k| i64::from(self.0[k]) * i64::from(b.0[k]))
            .sum();
        (s >> VEC_FRAC).clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
    }

    /// Component-wise sum, saturating.
    #[must_use]
    pub fn saturating_add(self, b: Vec3q) -> Vec3q {
        Vec3q([0, 1, 2].map(|k| self.0[k].saturating_add(b.0[k])))
    }

    /// The unit vector of `self`; `None` for the zero vector.
    ///
    /// ```
    /// use quadshade::vector::{Vec3q, VEC_ONE};
    /// let n = Vec3q([3 * VEC_ONE / 2, 0, 2 * VEC_ONE]).normalised().unwrap();
    /// assert!((n.0[0] - VEC_ONE * 3 / 5).abs() <= 2);
    /// assert!((n.0[2] - VEC_ONE * 4 / 5).abs() <= 2);
    /// assert_eq!(Vec3q::ZERO.normalised(), None);
    /// ```
    #[must_use]
    pub fn normalised(self) -> Option<Vec3q> {
        let max = self.0.iter().map(|c| c.unsigned_abs()).max().unwrap_or(0);
        if max == 0 {
            return None;
        }
        // Scale so the largest component is in [2^29, 2^30): the direction
        // is unchanged, the square root keeps 29+ bits, nothing overflows.
        let lz = max.leading_zeros();
        let c = self.0.map(|c| {
            let c = i64::from(c);
            if lz >= 2 {
                c << (lz - 2)
            } else {
                c >> (2 - lz)
            }
        });
        let sq: u64 = c.iter().map(|&x| (x * x) as u64).sum();
        let len = isqrt(sq) as i64; // in [2^29, 2^30 sqrt 3)
                                    // n_k = c_k / len in Q4.28 = c_k * r >> 30 with r = 2^58 / len.
        let r = (1i64 << 58) / len;
        Some(Vec3q(c.map(|x| {
            let v = (x * r + (1 << 29)) >> 30;
            v.clamp(-i64::from(VEC_ONE), i64::from(VEC_ONE)) as i32
        })))
    }
}
