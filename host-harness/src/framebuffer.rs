//! An in-memory `DrawTarget` that records how it was drawn to.

use embedded_graphics::pixelcolor::PixelColor;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use std::convert::Infallible;

/// A whole frame in RAM (host only), counting the calls it receives.
#[derive(Debug, Clone)]
pub struct FrameBuffer<C> {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major pixels.
    pub pixels: Vec<C>,
    /// `fill_contiguous` calls received.
    pub contiguous_fills: usize,
    /// Pixels received through `draw_iter`.
    pub iter_pixels: usize,
}

impl<C: PixelColor> FrameBuffer<C> {
    /// A frame filled with `c`.
    #[must_use]
    pub fn new(width: u32, height: u32, c: C) -> Self {
        FrameBuffer {
            width,
            height,
            pixels: vec![c; (width * height) as usize],
            contiguous_fills: 0,
            iter_pixels: 0,
        }
    }
}

impl<C: PixelColor> OriginDimensions for FrameBuffer<C> {
    fn size(&self) -> Size {
        Size::new(self.width, self.height)
    }
}

impl<C: PixelColor> DrawTarget for FrameBuffer<C> {
    type Color = C;
    type Error = Infallible;

    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Infallible>
    where
        I: IntoIterator<Item = Pixel<C>>,
    {
        for Pixel(p, c) in pixels {
            self.iter_pixels += 1;
            if p.x >= 0 && p.y >= 0 && (p.x as u32) < self.width && (p.y as u32) < self.height {
                self.pixels[(p.y as u32 * self.width + p.x as u32) as usize] = c;
            }
        }
        Ok(())
    }

    fn fill_contiguous<I>(&mut self, area: &Rectangle, colors: I) -> Result<(), Infallible>
    where
        I: IntoIterator<Item = C>,
    {
        self.contiguous_fills += 1;
        let bounds = Rectangle::new(Point::zero(), self.size());
        for (p, c) in area.points().zip(colors) {
            if bounds.contains(p) {
                self.pixels[(p.y as u32 * self.width + p.x as u32) as usize] = c;
            }
        }
        Ok(())
    }
}
