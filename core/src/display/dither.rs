//! Ordered (Bayer 4x4) dithering for Rgb565, so smooth shading does not
//! band on 5- and 6-bit channels.
//!
//! Per intensity the table holds each channel of the scaled material colour
//! in units of 1/16 of the channel's step; a pixel adds its Bayer threshold
//! (0..15) and shifts right by 4. Over a 4x4 block the mean output equals
//! the exact channel value (`floor((16m + r + b) / 16)` averages to
//! `m + r/16` over `b = 0..15`). Adds and shifts only, no multiply.

use crate::intensity::Intensity;
use crate::render::ColourMap;
use embedded_graphics::pixelcolor::Rgb565;

const BAYER: [[u16; 4]; 4] = [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]];

/// A dithering colour map to Rgb565.
#[derive(Clone, Debug)]
pub struct DitheredRgb565 {
    /// Per intensity: R, G, B in 1/16 steps of 5, 6, 5 bits.
    table: [[u16; 3]; 256],
    background: Rgb565,
}

impl DitheredRgb565 {
    /// The map for material colour `colour` (8 bits per channel).
    #[must_use]
    pub fn new(colour: [u8; 3], background: Rgb565) -> Self {
        let max = [31u32, 63, 31];
        let table = core::array::from_fn(|i| {
            core::array::from_fn(|k| {
                // colour * i / 255 in channel steps, times 16, rounded.
                let num = u32::from(colour[k]) * i as u32 * max[k] * 16;
                ((num + 255 * 255 / 2) / (255 * 255)) as u16
            })
        });
        DitheredRgb565 { table, background }
    }
}

impl ColourMap for DitheredRgb565 {
    type Colour = Rgb565;
    #[inline]
    fn colour(&self, i: Intensity, _triangle: u32, x: u32, y: u32) -> Rgb565 {
        let t = &self.table[usize::from(i.to_u8())];
        let b = BAYER[(y & 3) as usize][(x & 3) as usize];
        let ch = |k: usize, max: u16| ((t[k] + b) >> 4).min(max) as u8;
        Rgb565::new(ch(0, 31), ch(1, 63), ch(2, 31))
    }
    fn background(&self) -> Rgb565 {
        self.background
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use embedded_graphics::pixelcolor::RgbColor;

    #[test]
    fn a_4x4_block_averages_to_the_exact_channel_value() {
        let map = DitheredRgb565::new([255, 255, 255], Rgb565::BLACK);
        for level in [37u8, 100, 201] {
            let i = Intensity::from_lsb(i16::from(level));
            let mut sum = 0u32;
            for y in 0..4 {
                for x in 0..4 {
                    sum += u32::from(map.colour(i, 0, x, y).r());
                }
            }
            let exact = f64::from(level) / 255.0 * 31.0;
            assert!(
                (f64::from(sum) / 16.0 - exact).abs() <= 1.0 / 32.0 + 1e-9,
                "{level}"
            );
        }
        assert_eq!(map.colour(Intensity::FULL, 0, 3, 3), Rgb565::WHITE);
    }
}
