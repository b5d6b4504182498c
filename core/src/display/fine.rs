//! White highlights rounded once: `col_c D + S` from both intensities at a
//! quarter of an LSB, for displays of 8 bits per channel.
//!
//! Two layers through 8-bit tables ([`super::palette`], then
//! [`super::highlight::highlight`] over it) round three times: `D` to an
//! 8-bit index, `col_c D` to the channel, `S` to an 8-bit index. That is
//! up to `col_c / 2 + 1/2 + 1/2` LSB before any error of the surfaces. A
//! layer drawn over another in the same pass ([`crate::render::TwoLayers`])
//! has both intensities at each pixel, so [`FineHighlight`] indexes two
//! tables of [`FINE_STEPS`] entries by each (a quarter of an LSB apart,
//! `1/8` LSB of rounding each), adds them in 8.8 fixed point and rounds
//! once: at most `(col_c + 1) / 8 + 1/2 + 2^-8` LSB. Still no multiply per
//! pixel: two loads and an add per channel. The tables take 12 KiB, so
//! they suit 24-bit displays, where the difference shows; at Rgb565 the
//! channel's own step (8 or 4 LSB) hides it.

use super::highlight::Channels;
use crate::intensity::{Intensity, FRAC_BITS};
use crate::render::ColourMap;

/// Table entries per layer: intensities 0 to 255.75 LSB in quarters.
pub const FINE_STEPS: usize = 1024;

/// Fraction bits of an intensity below the table's quarter-LSB index.
const INDEX_SHIFT: u32 = FRAC_BITS - 2;

/// The two tables of white highlights on one material colour: per
/// quarter-LSB step, the diffuse layer tinted by the colour and the white
/// specular layer, each channel in its own units, 8.8 fixed point.
#[derive(Clone, Debug)]
pub struct FineTables<C> {
    diffuse: [[u16; 3]; FINE_STEPS],
    specular: [[u16; 3]; FINE_STEPS],
    background: C,
}

impl<C: Channels> FineTables<C> {
    /// The tables of material colour `colour`, on `background`.
    ///
    /// ```
    /// use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
    /// use quadshade::display::fine::{FineDiffuse, FineHighlight, FineTables};
    /// use quadshade::intensity::Intensity;
    /// use quadshade::render::ColourMap;
    /// let tables = FineTables::new([200, 40, 20], Rgb888::BLACK);
    /// let (diffuse, white) = (FineDiffuse(&tables), FineHighlight(&tables));
    /// // D = 100.4 and S = 30.4 LSB: 200/255 * 100.4 + 30.4 = 109.1 in red,
    /// // rounded once (8-bit tables would give 78 + 30 = 108).
    /// let (d, s) = (Intensity::from_bits(6_579_814), Intensity::from_bits(1_992_294));
    /// let c = white.combine(&diffuse, d, s, 0, 0, 0);
    /// assert_eq!(c.r(), 109);
    /// ```
    #[must_use]
    pub fn new(colour: [u8; 3], background: C) -> FineTables<C> {
        // 255 * 257 = 65535: the same fractions.
        FineTables::of_fractions(colour.map(|c| u16::from(c) * 257), background)
    }

    /// The tables of a material colour given to 16 bits per channel
    /// (65535 is 1): the colour multiplies `D` before the one rounding, so
    /// its own 8-bit rounding (up to `D / 2` LSB) need not be paid.
    #[must_use]
    pub fn of_fractions(colour: [u16; 3], background: C) -> FineTables<C> {
        let max = [C::MAX_R, C::MAX_G, C::MAX_B].map(u64::from);
        // Step k is k / 4 LSB, 8.8: max_c col_c (k / 4) / 255 * 256.
        let entry = |k: usize, c: usize, tint: u64| {
            let (num, den) = (max[c] * tint * k as u64 * 64, 65_535 * 255);
            ((num + den / 2) / den) as u16
        };
        FineTables {
            diffuse: core::array::from_fn(|k| {
                core::array::from_fn(|c| entry(k, c, u64::from(colour[c])))
            }),
            specular: core::array::from_fn(|k| core::array::from_fn(|c| entry(k, c, 65_535))),
            background,
        }
    }

    /// The colour of 8.8 channel values, rounded once and saturated.
    fn colour_of(v: [u32; 3]) -> C {
        let max = [C::MAX_R, C::MAX_G, C::MAX_B];
        C::from_channels([0, 1, 2].map(|c| ((v[c] + 128) >> 8).min(u32::from(max[c])) as u8))
    }
}

/// The quarter-LSB step of `i`, rounded, clamped to the tables.
#[inline(always)]
fn step(i: Intensity) -> usize {
    let q = (i.to_bits().max(0) as u32 + (1 << (INDEX_SHIFT - 1))) >> INDEX_SHIFT;
    (q as usize).min(FINE_STEPS - 1)
}

/// The diffuse layer's map: the material colour times `D`, replacing what
/// is below.
#[derive(Clone, Copy, Debug)]
pub struct FineDiffuse<'t, C>(pub &'t FineTables<C>);

impl<C: Channels> ColourMap for FineDiffuse<'_, C> {
    type Colour = C;

    #[inline(always)]
    fn colour(&self, i: Intensity, _triangle: u32, _x: u32, _y: u32) -> C {
        FineTables::colour_of(self.0.diffuse[step(i)].map(u32::from))
    }

    fn background(&self) -> C {
        self.0.background
    }
}

/// The specular layer's map: white `S` over the diffuse layer of the same
/// tables, the two added before they round ([`ColourMap::combine`]);
/// drawn as a frame of its own, `S` rounded and added to the pixel below.
/// The layer below must be the [`FineDiffuse`] of the same tables.
#[derive(Clone, Copy, Debug)]
pub struct FineHighlight<'t, C>(pub &'t FineTables<C>);

impl<C: Channels> ColourMap for FineHighlight<'_, C> {
    type Colour = C;

    /// Not [`ColourMap::keeps_below_at_zero`]: a quarter of an LSB can
    /// tip the rounding, so every triangle is drawn.
    fn draws_over(&self) -> bool {
        true
    }

    fn colour(&self, i: Intensity, _triangle: u32, _x: u32, _y: u32) -> C {
        FineTables::colour_of(self.0.specular[step(i)].map(u32::from))
    }

    fn background(&self) -> C {
        self.0.background
    }

    fn over(&self, below: C, i: Intensity, triangle: u32, x: u32, y: u32) -> C {
        let add = self.colour(i, triangle, x, y);
        let sum = |b: u8, a: u8, m: u8| b.saturating_add(a).min(m);
        C::from_channels([
            sum(below.r(), add.r(), C::MAX_R),
            sum(below.g(), add.g(), C::MAX_G),
            sum(below.b(), add.b(), C::MAX_B),
        ])
    }

    #[inline(always)]
    fn combine<B: ColourMap<Colour = C>>(
        &self,
        _below: &B,
        i_below: Intensity,
        i: Intensity,
        _triangle: u32,
        _x: u32,
        _y: u32,
    ) -> C {
        let (d, s) = (&self.0.diffuse[step(i_below)], &self.0.specular[step(i)]);
        FineTables::colour_of([0, 1, 2].map(|c| u32::from(d[c]) + u32::from(s[c])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use embedded_graphics::pixelcolor::{Rgb888, RgbColor};

    /// One rounding: within `(col + 1) / 8 + 1/2 + 2^-8` LSB of
    /// `255 (col D + S)` in every channel, over a grid of intensities and
    /// colours.
    #[test]
    fn white_highlights_round_once() {
        let mut worst = 0.0f64;
        for colour in [[255, 0, 128], [217, 31, 26], [1, 254, 77]] {
            let tables = FineTables::new(colour, Rgb888::BLACK);
            let (diffuse, white) = (FineDiffuse(&tables), FineHighlight(&tables));
            for d in (0..256 * 64).step_by(37) {
                for s in (0..200 * 64).step_by(131) {
                    let (di, si) = (Intensity::from_bits(d << 10), Intensity::from_bits(s << 10));
                    let c = white.combine(&diffuse, di, si, 0, 0, 0);
                    let got = [c.r(), c.g(), c.b()];
                    for k in 0..3 {
                        let col = f64::from(colour[k]) / 255.0;
                        let exact = (col * f64::from(d) / 64.0 + f64::from(s) / 64.0).min(255.0);
                        let err = (f64::from(got[k]) - exact).abs();
                        assert!(
                            err <= (col + 1.0) / 8.0 + 0.5 + 1.0 / 256.0,
                            "{colour:?} {d} {s}: {err}"
                        );
                        worst = worst.max(err);
                    }
                }
            }
        }
        assert!(worst > 0.6, "the grid reaches the bound's region: {worst}");
    }
}
