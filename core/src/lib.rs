//! # quadshade
//!
//! Near-Phong smooth shading at near-Gouraud cost, for microcontroller
//! displays. The method (Romanyuk, Dudnyk, Ozerchuk 2021; `docs/method.md`):
//!
//! 1. light each triangle at six nodes, its vertices and edge midpoints
//!    ([`light`], [`scene::Frame`]);
//! 2. fit the second-order surface `I = Ax^2 + By^2 + Cxy + Dx + Ey + F`
//!    through them ([`Quadric::fit`]), in integers;
//! 3. fill each scanline by the paper's multiplication-free recurrences
//!    ([`fill_span`], [`SpanMethod`]) in Q16.16 ([`Intensity`]), bit-exact.
//!
//! Data flows one way, each arrow one function:
//!
//! [`scene::Frame::prepare`] (projected, lit nodes) ->
//! [`render::FrameRenderer::next_strip`] (per strip, every triangle:
//! [`shade::ShadedTriangle::new`] with the mode's surface, or
//! [`adaptive::shade_triangle`] choosing one per triangle or piece) ->
//! [`shade::ShadedTriangle::shade_row`] (per row seeds, span fill) ->
//! the depth-tested strip ->
//! `display::embedded_graphics::draw_frame` (one `fill_contiguous` per
//! strip into the `DrawTarget`).
//!
//! Lower modules never import higher ones: numbers ([`intensity`],
//! [`vector`], [`point`]) <- [`quadric`], [`span`], [`raster`], [`light`]
//! <- [`shade`] <- [`adaptive`] <- [`render`] <- [`display`].
//!
//! `#![no_std]`, no allocation, no float in the fit, the lighting or any
//! span filler (f32 only for the camera, per vertex).
#![no_std]
#![deny(missing_docs)]
#![deny(unsafe_code)]
#![deny(missing_debug_implementations)]
#![deny(rustdoc::broken_intra_doc_links)]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod adaptive;
pub mod alu;
pub mod camera;
pub mod display;
pub mod intensity;
pub mod light;
pub mod mode;
pub mod num;
pub mod point;
pub mod quadric;
pub mod raster;
pub mod render;
pub mod scene;
pub mod shade;
pub mod span;
pub mod vector;

#[cfg(feature = "op-count")]
pub use alu::Counting;
pub use alu::{Alu, OpCounts, Wrapping};
pub use intensity::Intensity;
pub use mode::{ShadingMode, Surface};
pub use point::{Grid, GridTriangle, SubpixelPoint};
pub use quadric::{FitError, Nodes, Quadric, WideQuadric};
pub use span::{fill_span, CheckedQuadric, SpanError, SpanMethod, SpanPath};

/// Everything a firmware needs to draw a mesh.
pub mod prelude {
    pub use crate::camera::Camera;
    #[cfg(feature = "embedded-graphics")]
    pub use crate::display::dither::DitheredRgb565;
    #[cfg(feature = "embedded-graphics")]
    pub use crate::display::embedded_graphics::{draw_frame, draw_frame_mapped};
    pub use crate::display::Palette;
    pub use crate::intensity::Intensity;
    pub use crate::light::{Lighting, Material, ReflectionModel};
    pub use crate::mode::ShadingMode;
    pub use crate::raster::Cull;
    pub use crate::render::{
        ColourMap, FrameRenderer, RenderError, RenderStats, RenderStorage, StripBuffers, Style,
    };
    pub use crate::scene::{build_edge_map, EdgeCache, Frame, FrameStorage, Mesh, VertexNode};
    pub use crate::span::SpanMethod;
}
