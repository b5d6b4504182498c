//! The Q16.16 intensity type.
//!
//! # Format
//!
//! | property  | value                                                      |
//! |-----------|------------------------------------------------------------|
//! | storage   | `I16F16` from the `fixed` crate (an `i32` underneath)      |
//! | unit      | one LSB of the 8-bit output: 0 is black, 255 is full light |
//! | fraction  | 16 bits, step 2^-16 LSB                                    |
//! | range     | -32768 ..= 32767.99998 LSB                                 |
//! | rounding  | to 8 bits: round half up, then clamp to 0..=255            |
//!
//! # Why the unit is one output LSB
//!
//! docs/method.md section 5: an intensity held in [0, 1] would leave only 8
//! fraction bits below the output's LSB, so a recurrence that loses 2^-16 per
//! step reaches half an LSB after about 2^7 steps of a quadratic. Held in LSB
//! units the same 32 bits leave 16 fraction bits below the LSB, and the 16
//! integer bits still give 128x headroom above 255 for the overshoot of a
//! second-order surface and for intermediate sums.
//!
//! # Overflow policy
//!
//! The span fillers work on the raw bits with wrapping two's-complement
//! adds and left shifts. Those are exact modulo 2^32, so a result whose true
//! value is in range is bit-exact whatever its intermediates did; the span
//! guard (see [`crate::span`]) proves, per span, that every value and every
//! right-shifted quantity is in range before a wrapping path runs.

use fixed::types::I16F16;

/// Fraction bits of [`Intensity`].
pub const FRAC_BITS: u32 = 16;

/// One output LSB in raw units of [`Intensity`].
pub const ONE_LSB: i32 = 1 << FRAC_BITS;

/// A light intensity in units of one 8-bit output LSB, Q16.16.
///
/// ```
/// use quadshade::intensity::Intensity;
/// let i = Intensity::from_lsb(200);
/// assert_eq!(i.to_u8(), 200);
/// assert_eq!(Intensity::from_bits(-5).to_u8(), 0);
/// assert_eq!(Intensity::from_bits((300 << 16) + 7).to_u8(), 255);
/// // Half an LSB rounds up.
/// assert_eq!(Intensity::from_bits((10 << 16) + (1 << 15)).to_u8(), 11);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(transparent)]
pub struct Intensity(pub I16F16);

impl Intensity {
    /// Zero light.
    pub const ZERO: Intensity = Intensity(I16F16::ZERO);
    /// Full light, 255 LSB.
    pub const FULL: Intensity = Intensity(I16F16::from_bits(255 << FRAC_BITS));

    /// From raw Q16.16 bits.
    #[must_use]
    #[inline(always)]
    pub const fn from_bits(bits: i32) -> Self {
        Intensity(I16F16::from_bits(bits))
    }

    /// The raw Q16.16 bits.
    #[must_use]
    #[inline(always)]
    pub const fn to_bits(self) -> i32 {
        self.0.to_bits()
    }

    /// A whole number of LSB.
    ///
    /// # Overflow
    /// `lsb` outside -32768..=32767 wraps; it is meant for constants.
    #[must_use]
    pub const fn from_lsb(lsb: i16) -> Self {
        Intensity::from_bits((lsb as i32) << FRAC_BITS)
    }

    /// The 8-bit output value: round half up, clamp to 0..=255.
    #[must_use]
    #[inline(always)]
    pub const fn to_u8(self) -> u8 {
        let rounded = (self.to_bits() >> 15).saturating_add(1) >> 1;
        // Clamped as an `i32`, then cut once: one saturating instruction
        // where the core has one (`usat` on ARMv7-M), wherever it is inlined.
        let clamped = if rounded < 0 {
            0
        } else if rounded > 255 {
            255
        } else {
            rounded
        };
        clamped as u8
    }

    /// Saturating conversion from a wider raw value with 16 fraction bits.
    #[must_use]
    #[inline]
    pub const fn saturating_from_i64(bits: i64) -> Self {
        if bits > i32::MAX as i64 {
            Intensity::from_bits(i32::MAX)
        } else if bits < i32::MIN as i64 {
            Intensity::from_bits(i32::MIN)
        } else {
            Intensity::from_bits(bits as i32)
        }
    }
}
