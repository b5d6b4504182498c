//! The embedded-graphics adapter: a frame drawn into any [`DrawTarget`]
//! whose colour converts from [`Rgb888`] (`Rgb565`, `Rgb888`, `Gray8`,
//! ...), one `fill_contiguous` per strip, never a per-pixel `draw_iter`.
//!
//! ```
//! use embedded_graphics::{mock_display::MockDisplay, pixelcolor::Rgb565, prelude::*};
//! use quadshade::camera::Camera;
//! use quadshade::display::dither::DitheredRgb565;
//! use quadshade::display::embedded_graphics::{draw_frame, draw_frame_mapped, draw_frames_onto};
//! use quadshade::frame::{Frame, FrameStorage, VertexNode};
//! use quadshade::intensity::Intensity;
//! use quadshade::light::{Material, ReflectionModel};
//! use quadshade::mesh::{Mesh, pack_normals, pack_positions};
//! use quadshade::mode::ShadingMode;
//! use quadshade::raster::Cull;
//! use quadshade::render::{ActiveSlot, ColourMap, FrameRenderer, LayerColours, PhaseClock, RenderStats, RenderStorage, StripBuffers, Style, render_frames_onto};
//! use quadshade::span::SpanMethod;
//!
//! // One triangle facing the camera, packed once.
//! let (mut positions, mut normals) = ([[0i16; 3]; 3], [[0i16; 3]; 3]);
//! let bounds = pack_positions(&[[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]], &mut positions).unwrap();
//! pack_normals(&[[0.0, 0.0, 1.0]; 3], &mut normals).unwrap();
//! let triangles = [[0u16, 1, 2]];
//! let mesh = Mesh::new(&positions, &normals, &triangles, bounds).unwrap();
//! let camera = Camera::builder().fov_y(1.0).depth_range(0.1, 10.0).viewport(16, 16).build().unwrap();
//! let material = Material::new(0.1, 0.7, 0.2, 20.0, [255, 200, 80]).unwrap();
//!
//! // Caller storage: one node per vertex, a strip of 16 x 4 pixels, the
//! // render's bins and active list.
//! let mut vertices = [VertexNode::default(); 3];
//! let storage = FrameStorage { vertices: &mut vertices, edges: None };
//! let mut frame = Frame::prepare(mesh, &camera, [0.3, 0.5, 1.0], ReflectionModel::Blinn, material, storage).unwrap();
//! let (mut colour, mut depth, mut row) = ([Rgb565::BLACK; 64], [0u32; 64], [Intensity::ZERO; 16]);
//! let buffers = StripBuffers { colour: &mut colour, depth: &mut depth, rows: &mut row };
//! let (mut bins, mut heads, mut active) = ([0u16; 1], [0u16; 16], [ActiveSlot::EMPTY; 2]);
//! let storage = RenderStorage { bins: &mut bins, heads: &mut heads, active: &mut active, plans: None };
//!
//! let mut display = MockDisplay::<Rgb565>::new();
//! let mut screen = display.cropped(&embedded_graphics::primitives::Rectangle::new(Point::zero(), Size::new(16, 16)));
//! let mode = ShadingMode::Quadric(SpanMethod::ForwardDifference);
//! let stats = draw_frame(&mut screen, &mut frame, mode, Cull::Back, buffers, storage, Rgb565::BLACK).unwrap();
//! assert!(stats.pixels > 0);
//! assert_eq!(stats.setups, 1);
//! ```

use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;

use super::palette::palette;
use crate::error::RenderError;
use crate::frame::Frame;
use crate::mode::ShadingMode;
use crate::raster::Cull;
use crate::render::{
    render_frames_onto, ColourMap, FrameRenderer, LayerColours, PhaseClock, RenderStats,
    RenderStorage, StripBuffers, Style,
};

/// Draws `frame` into `target`, strip by strip, with the strip height the
/// buffers allow, colours from the material colour scaled by intensity.
///
/// # Errors
/// [`RenderError::Storage`] when the buffers hold no full row or the
/// render storage is too short; [`RenderError::Display`] passes the
/// target's error through.
pub fn draw_frame<D>(
    target: &mut D,
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    cull: Cull,
    buffers: StripBuffers<'_, D::Color>,
    storage: RenderStorage<'_>,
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
    draw_frame_mapped(target, frame, style, buffers, storage, ())
}

/// Draws `frame` with any colour map, for example
/// [`crate::display::dither::DitheredRgb565`], telling `clock` each phase.
///
/// # Errors
/// As [`draw_frame`].
pub fn draw_frame_mapped<D, M, K>(
    target: &mut D,
    frame: &mut Frame<'_, '_>,
    style: Style<'_, M>,
    buffers: StripBuffers<'_, D::Color>,
    storage: RenderStorage<'_>,
    clock: K,
) -> Result<RenderStats, RenderError<D::Error>>
where
    D: DrawTarget,
    M: ColourMap<Colour = D::Color>,
    K: PhaseClock,
{
    if buffers.rows(frame.width()) == 0 {
        return Err(buffers.too_small(frame.width(), 1).into());
    }
    let background = style.palette.background();
    let renderer = FrameRenderer::new(frame, style, storage, clock)?;
    draw_frames_onto(target, &mut [renderer], buffers, background)
}

/// Draws several frames, the objects of one scene (each prepared with the
/// same camera and one shared [`crate::projection::DepthRange`]), into
/// `target`, strip by strip: each strip is cleared to `background` once,
/// every object draws its rows onto it through the one depth test, and the
/// strip goes out in one `fill_contiguous`. No frames (a scene of no
/// objects): the whole target is cleared to `background`.
///
/// # Errors
/// [`RenderError::Storage`] when the buffers hold no full row;
/// [`RenderError::MixedSizes`] when the frames differ in size;
/// [`RenderError::Display`] passes the target's error through.
pub fn draw_frames_onto<D, M, K, const L: usize>(
    target: &mut D,
    renderers: &mut [FrameRenderer<'_, '_, '_, M, K, L>],
    buffers: StripBuffers<'_, D::Color>,
    background: D::Color,
) -> Result<RenderStats, RenderError<D::Error>>
where
    D: DrawTarget,
    M: LayerColours<L, Colour = D::Color>,
    K: PhaseClock,
{
    let Some(width) = renderers.first().map(|r| r.frame().width()) else {
        // No frame: what is drawn is the background alone.
        let area = target.bounding_box();
        target
            .fill_solid(&area, background)
            .map_err(RenderError::Display)?;
        return Ok(RenderStats::default());
    };
    render_frames_onto(renderers, buffers, background, |strip, colours| {
        let area = Rectangle::new(Point::new(0, strip.y0 as i32), Size::new(width, strip.rows));
        target.fill_contiguous(&area, colours.iter().copied())
    })
}
