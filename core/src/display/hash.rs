//! A `DrawTarget` that hashes what it is given (FNV-1a, 32 bit, taking each
//! pixel's 16-bit raw storage as one unit, in drawing order), so a render
//! on an MCU and on the host can be compared bit for bit without a frame
//! buffer, at an exclusive-or and a multiply per pixel. A null target of
//! the same type ([`HashTarget::null`]) takes the strips and reads none
//! of their pixels: what a frame costs before any display.

use embedded_graphics::pixelcolor::{IntoStorage, Rgb565};
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;

/// FNV-1a offset basis.
const FNV_OFFSET: u32 = 0x811c_9dc5;
/// FNV-1a prime.
const FNV_PRIME: u32 = 0x0100_0193;

/// An Rgb565 target that hashes every pixel it receives; counts them and
/// the calls.
#[derive(Clone, Copy, Debug)]
pub struct HashTarget {
    size: Size,
    /// The hash so far.
    pub hash: u32,
    /// Pixels received.
    pub pixels: u32,
    /// `fill_contiguous` calls received.
    pub fills: u32,
    /// Whether the pixels are read and hashed (not for a null target).
    hashing: bool,
}

impl HashTarget {
    /// A target of `width x height`.
    #[must_use]
    pub const fn new(width: u32, height: u32) -> Self {
        HashTarget {
            size: Size::new(width, height),
            hash: FNV_OFFSET,
            pixels: 0,
            fills: 0,
            hashing: true,
        }
    }

    /// A null target of `width x height`: it counts the strips and their
    /// pixels and reads none of them; its hash stays the offset basis.
    #[must_use]
    pub const fn null(width: u32, height: u32) -> Self {
        HashTarget {
            hashing: false,
            ..HashTarget::new(width, height)
        }
    }

    #[inline(always)]
    fn add(&mut self, c: Rgb565) {
        self.hash = (self.hash ^ u32::from(c.into_storage())).wrapping_mul(FNV_PRIME);
        self.pixels += 1;
    }
}

impl OriginDimensions for HashTarget {
    fn size(&self) -> Size {
        self.size
    }
}

impl DrawTarget for HashTarget {
    type Color = Rgb565;
    type Error = core::convert::Infallible;

    fn draw_iter<I: IntoIterator<Item = Pixel<Self::Color>>>(
        &mut self,
        pixels: I,
    ) -> Result<(), Self::Error> {
        for Pixel(_, c) in pixels {
            if self.hashing {
                self.add(c);
            } else {
                self.pixels += 1;
            }
        }
        Ok(())
    }

    fn fill_contiguous<I: IntoIterator<Item = Self::Color>>(
        &mut self,
        area: &Rectangle,
        colors: I,
    ) -> Result<(), Self::Error> {
        self.fills += 1;
        if !self.hashing {
            self.pixels += area.size.width * area.size.height;
            return Ok(());
        }
        for c in colors {
            self.add(c);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use embedded_graphics::pixelcolor::RgbColor;

    #[test]
    fn fnv1a_of_known_pixels() {
        // FNV-1a of the one 16-bit unit 0xF800 (Rgb565::RED).
        let mut t = HashTarget::new(1, 1);
        t.fill_contiguous(
            &Rectangle::new(Point::zero(), Size::new(1, 1)),
            [Rgb565::RED],
        )
        .unwrap();
        let h = (FNV_OFFSET ^ 0xF800).wrapping_mul(FNV_PRIME);
        assert_eq!(t.hash, h);
        assert_eq!(h, 0x04b4_351f);
        assert_eq!((t.pixels, t.fills), (1, 1));
    }

    #[test]
    fn a_null_target_counts_and_reads_nothing() {
        let mut t = HashTarget::null(4, 2);
        let area = Rectangle::new(Point::zero(), Size::new(4, 2));
        // An iterator that would panic if a pixel were read.
        let colours = (0..8).map(|_| -> Rgb565 { unreachable!("a pixel was read") });
        t.fill_contiguous(&area, colours).unwrap();
        assert_eq!((t.hash, t.pixels, t.fills), (FNV_OFFSET, 8, 1));
    }
}
