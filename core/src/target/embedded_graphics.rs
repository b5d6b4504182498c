//! The embedded-graphics adapter: a frame drawn into any [`DrawTarget`]
//! whose colour converts from [`Rgb888`] (`Rgb565`, `Rgb888`, `Gray8`,
//! ...), one `fill_contiguous` per strip, never a per-pixel `draw_iter`.
//!
//! ```
//! use embedded_graphics::{mock_display::MockDisplay, pixelcolor::Rgb565, prelude::*};
//! use quadshade::prelude::*;
//!
//! // One triangle facing the camera.
//! let positions = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
//! let normals = [[0.0, 0.0, 1.0]; 3];
//! let triangles = [[0u16, 1, 2]];
//! let mesh = Mesh::new(&positions, &normals, &triangles).unwrap();
//! let camera = Camera::look_at([0.0, 0.0, 3.0], [0.0; 3], [0.0, 1.0, 0.0], 1.0, 0.1, 10.0, 16, 16);
//! let material = Material::new(0.1, 0.7, 0.2, 20.0, [255, 200, 80]).unwrap();
//!
//! // Caller storage: one node per vertex, a strip of 16 x 4 pixels.
//! let mut vertices = [VertexNode::default(); 3];
//! let storage = FrameStorage { vertices: &mut vertices, midpoints: &mut [], choices: &mut [] };
//! let frame = Frame::prepare(mesh, None, &camera, [0.3, 0.5, 1.0], ReflectionModel::Blinn, material, storage).unwrap();
//! let (mut colour, mut depth, mut row) = ([Rgb565::BLACK; 64], [0u16; 64], [Intensity::ZERO; 16]);
//! let buffers = StripBuffers { colour: &mut colour, depth: &mut depth, row: &mut row };
//!
//! let mut display = MockDisplay::<Rgb565>::new();
//! let mut screen = display.cropped(&embedded_graphics::primitives::Rectangle::new(Point::zero(), Size::new(16, 16)));
//! let stats = draw_frame(&mut screen, &frame, ShadingMode::Quadric(SpanMethod::ForwardDifference), Cull::Back, buffers, Rgb565::BLACK).unwrap();
//! assert!(stats.pixels > 0);
//! ```

use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;

use super::strip::{
    render_strip, ColourMap, Palette, RenderError, RenderStats, StripBuffers, Style,
};
use crate::raster::Cull;
use crate::scene::Frame;
use crate::shade::ShadingMode;

/// The palette of a material colour scaled by every 8-bit intensity,
/// rounded, converted to `C`.
#[must_use]
pub fn palette<C: PixelColor + From<Rgb888>>(colour: [u8; 3], background: C) -> Palette<C> {
    let scale = |c: u8, i: usize| ((u32::from(c) * i as u32 + 127) / 255) as u8;
    Palette {
        colours: core::array::from_fn(|i| {
            C::from(Rgb888::new(
                scale(colour[0], i),
                scale(colour[1], i),
                scale(colour[2], i),
            ))
        }),
        background,
    }
}

/// Draws `frame` into `target`, strip by strip, with the strip height the
/// buffers allow, colours from the material colour scaled by intensity.
///
/// # Errors
/// [`RenderError::BuffersTooSmall`] when the buffers hold no full row;
/// [`RenderError::Display`] passes the target's error through.
pub fn draw_frame<D>(
    target: &mut D,
    frame: &Frame<'_, '_>,
    mode: ShadingMode,
    cull: Cull,
    buffers: StripBuffers<'_, D::Color>,
    background: D::Color,
) -> Result<RenderStats, RenderError<D::Error>>
where
    D: DrawTarget,
    D::Color: From<Rgb888>,
{
    let palette = palette(frame.lighting().material().colour, background);
    let style = Style {
        mode,
        cull,
        palette: &palette,
    };
    draw_frame_mapped(target, frame, &style, buffers)
}

/// Draws `frame` with any colour map, for example
/// [`crate::target::dither::DitheredRgb565`].
///
/// # Errors
/// As [`draw_frame`].
pub fn draw_frame_mapped<D, M>(
    target: &mut D,
    frame: &Frame<'_, '_>,
    style: &Style<'_, M>,
    mut buffers: StripBuffers<'_, D::Color>,
) -> Result<RenderStats, RenderError<D::Error>>
where
    D: DrawTarget,
    M: ColourMap<Colour = D::Color>,
{
    let rows = buffers.rows(frame.width());
    if rows == 0 {
        return Err(RenderError::BuffersTooSmall);
    }
    let mut stats = RenderStats::default();
    let mut y0 = 0;
    while y0 < frame.height() {
        let h = rows.min(frame.height() - y0);
        render_strip(frame, style, y0, h, &mut buffers, &mut stats);
        let area = Rectangle::new(Point::new(0, y0 as i32), Size::new(frame.width(), h));
        let n = (frame.width() * h) as usize;
        target
            .fill_contiguous(&area, buffers.colour[..n].iter().copied())
            .map_err(RenderError::Display)?;
        y0 += h;
    }
    Ok(stats)
}
