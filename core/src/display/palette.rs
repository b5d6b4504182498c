//! The colour of every 8-bit intensity: a table, so the per-pixel path
//! needs no multiply for any colour type.

use crate::intensity::Intensity;
use crate::render::ColourMap;

/// The colour of every 8-bit intensity, and the background.
#[derive(Clone, Debug)]
pub struct Palette<C> {
    /// `colours[i]` for intensity `i`.
    pub colours: [C; 256],
    /// Colour where no triangle covers a pixel.
    pub background: C,
}

impl<C: Copy> ColourMap for Palette<C> {
    type Colour = C;
    #[inline(always)]
    fn colour(&self, i: Intensity, _triangle: u32, _x: u32, _y: u32) -> C {
        self.colours[usize::from(i.to_u8())]
    }
    fn background(&self) -> C {
        self.background
    }
}

/// The palette of a material colour scaled by every 8-bit intensity,
/// rounded, converted to `C`.
#[cfg(feature = "embedded-graphics")]
#[must_use]
pub fn palette<C>(colour: [u8; 3], background: C) -> Palette<C>
where
    C: embedded_graphics::pixelcolor::PixelColor + From<embedded_graphics::pixelcolor::Rgb888>,
{
    lit_palette([0; 3], colour, background)
}

/// The palette of `base + tint i / 255` for every 8-bit intensity `i`,
/// each channel rounded and saturated: a constant light (a coloured
/// ambient, say) under a tinted one.
#[cfg(feature = "embedded-graphics")]
#[must_use]
pub fn lit_palette<C>(base: [u8; 3], tint: [u8; 3], background: C) -> Palette<C>
where
    C: embedded_graphics::pixelcolor::PixelColor + From<embedded_graphics::pixelcolor::Rgb888>,
{
    use embedded_graphics::pixelcolor::Rgb888;
    let scale = |k: usize, i: usize| {
        let lit = (u32::from(tint[k]) * i as u32 + 127) / 255;
        (u32::from(base[k]) + lit).min(255) as u8
    };
    Palette {
        colours: core::array::from_fn(|i| {
            C::from(Rgb888::new(scale(0, i), scale(1, i), scale(2, i)))
        }),
        background,
    }
}
