//! Q4.28 fixed-point 3-vectors for normals and light directions.
//!
//! | property | value                                                   |
//! |----------|---------------------------------------------------------|
//! | storage  | `i32` per component                                     |
//! | fraction | 28 bits, step 3.7e-9                                    |
//! | range    | -8 ..< 8 (a sum of two unit normals, 2, fits)           |
//!
//! Normalising scales the vector so its largest component has 30 bits,
//! then multiplies by a reciprocal square root from a table seed and three
//! Newton steps ([`rsqrt_q30`]): no square root loop and no division, and
//! a unit vector within 2^-27 of the f64 one per component. Products are
//! exact 32 x 32 -> 64-bit ([`crate::num::mul_full`]).

use crate::num::{mul_full, mul_full_u};

/// Fraction bits of [`Vec3q`] components.
pub const VEC_FRAC: u32 = 28;

/// 1.0 in Q4.28.
pub const VEC_ONE: i32 = 1 << VEC_FRAC;

/// A 3-vector, Q4.28 per component.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Vec3q(pub [i32; 3]);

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
        let s: i64 = (0..3).map(|k| mul_full(self.0[k], b.0[k])).sum();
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
        // is unchanged, 29+ bits are kept, nothing overflows below.
        let lz = crate::num::leading_zeros(max);
        // |c| < 2^30 after the shift: every component fits `i32`.
        let c = self.0.map(|c| {
            if lz >= 2 {
                c << (lz - 2)
            } else {
                c >> (2 - lz)
            }
        });
        // |c|^2 in [2^58, 3 2^60); as Q30 of x = |c|^2 / 2^60: [2^28, 3 2^30).
        let sq: u64 = c.iter().map(|&x| mul_full(x, x) as u64).sum();
        let y = rsqrt_q30((sq >> 30) as u32);
        // n_k = c_k / |c| = c_k y / 2^60; in Q4.28: c_k y / 2^32, rounded.
        Some(Vec3q(c.map(|x| {
            let m = mul_full_u(x.unsigned_abs(), y) as i64;
            let v = if x < 0 { -m } else { m };
            let v = (v + (1 << 31)) >> 32;
            v.clamp(-i64::from(VEC_ONE), i64::from(VEC_ONE)) as i32
        })))
    }
}

/// `1 / sqrt(x)` for `x` in Q30 in `[2^28, 3 2^30)` (0.25 to 3), as Q30:
/// a table seed at the middle of `x`'s bucket of 2^24 (relative error
/// under 1.6 %), then three Newton steps `y = y (3 - x y^2) / 2` on 32-bit
/// operands (each squares the relative error: 1e-13 after three). No
/// division, no float: the same bits on every target.
#[must_use]
pub fn rsqrt_q30(x: u32) -> u32 {
    debug_assert!((1 << 28..3 << 30).contains(&x));
    let index = ((x >> 24) as usize).clamp(16, 16 + RSQRT_SEED.len() - 1) - 16;
    // y stays in (0.57, 2] as Q30, so it fits `u32`, and y^2 >> 30 is at
    // most 2^32, which is then exactly 2^32.
    let mut y = RSQRT_SEED[index];
    for _ in 0..3 {
        let y2 = mul_full_u(y, y) >> 30;
        let xy2 = if y2 >> 32 == 0 {
            mul_full_u(x, y2 as u32)
        } else {
            u64::from(x) << 32
        } >> 30;
        // t = 3 - x y^2 is positive: the seed is within 1.6 %.
        let t = ((3u64 << 30) - xy2) as u32;
        y = (mul_full_u(y, t) >> 31) as u32;
    }
    y
}

/// `2^30 / sqrt((i + 16.5) 2^-6)` for `i` in 0..176: the reciprocal square
/// root at the middle of each bucket of [`rsqrt_q30`]'s input, Q30.
const RSQRT_SEED: [u32; 176] = [
    2114695713, 2053387115, 1997119227, 1945237133, 1897199172, 1852552937, 1810917218, 1771968208,
    1735428857, 1701060526, 1668656406, 1638036256, 1609042172, 1581535151, 1555392273, 1530504391,
    1506774204, 1484114654, 1462447584, 1441702596, 1421816090, 1402730445, 1384393311, 1366757007,
    1349778000, 1333416450, 1317635818, 1302402522, 1287685637, 1273456629, 1259689126, 1246358707,
    1233442724, 1220920139, 1208771378, 1196978204, 1185523604, 1174391680, 1163567563, 1153037323,
    1142787899, 1132807028, 1123083182, 1113605518, 1104363818, 1095348453, 1086550331, 1077960865,
    1069571937, 1061375863, 1053365364, 1045533543, 1037873853, 1030380081, 1023046322, 1015866961,
    1008836655, 1001950318, 995203101, 988590382, 982107753, 975751001, 969516107, 963399225,
    957396679, 951504951, 945720673, 940040618, 934461692, 928980931, 923595489, 918302635,
    913099745, 907984300, 902953878, 898006148, 893138870, 888349887, 883637122, 878998575,
    874432318, 869936492, 865509306, 861149030, 856853995, 852622592, 848453263, 844344506,
    840294869, 836302947, 832367382, 828486860, 824660110, 820885902, 817163045, 813490383,
    809866800, 806291212, 802762568, 799279851, 795842072, 792448274, 789097526, 785788926,
    782521599, 779294692, 776107379, 772958857, 769848346, 766775087, 763738342, 760737394,
    757771545, 754840116, 751942447, 749077893, 746245831, 743445649, 740676754, 737938568,
    735230528, 732552083, 729902700, 727281856, 724689043, 722123764, 719585535, 717073885,
    714588353, 712128489, 709693855, 707284021, 704898571, 702537095, 700199195, 697884480,
    695592571, 693323095, 691075688, 688849996, 686645670, 684462372, 682299768, 680157534,
    678035353, 675932912, 673849909, 671786046, 669741030, 667714578, 665706409, 663716251,
    661743836, 659788901, 657851191, 655930453, 654026442, 652138916, 650267639, 648412378,
    646572906, 644749001, 642940445, 641147024, 639368526, 637604748, 635855486, 634120543,
    632399724, 630692839, 628999701, 627320126, 625653934, 624000948, 622360996, 620733905,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rsqrt_is_within_2_pow_minus_28_over_its_whole_domain() {
        let mut x = 1u32 << 28;
        while x < 3 << 30 {
            let exact = f64::from(1u32 << 30) / (f64::from(x) / f64::from(1u32 << 30)).sqrt();
            let got = f64::from(rsqrt_q30(x));
            assert!(
                (got - exact).abs() / exact < 2f64.powi(-28),
                "x {x}: {got} vs {exact}"
            );
            x += 1 + x / 4099; // about 4000 points, every bucket many times
        }
    }
}
