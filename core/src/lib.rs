//! # quadshade
//!
//! Near-Phong smooth shading at near-Gouraud cost, for microcontroller
//! displays. The method (Romanyuk, Dudnyk, Ozerchuk 2021; `METHOD.md`):
//!
//! 1. light each triangle at six nodes, its vertices and edge midpoints
//!    ([`light`], [`scene::Frame`]);
//! 2. fit the second-order surface `I = Ax^2 + By^2 + Cxy + Dx + Ey + F`
//!    through them ([`Quadric::fit`]), in integers;
//! 3. fill each scanline by the paper's multiplication-free recurrences
//!    ([`fill_span`], [`SpanMethod`]) in Q16.16 ([`Intensity`]), bit-exact.
//!
//! Data flows one way: [`scene::Frame::prepare`] (lit nodes) ->
//! [`shade::ShadedTriangle::new`] (per triangle fit) ->
//! [`shade::ShadedTriangle::shade_row`] (per row seeds, span fill) ->
//! [`target::strip::render_strip`] (depth-tested strip) ->
//! `target::embedded_graphics::draw_frame` (the `DrawTarget`).
//!
//! `#![no_std]`, no allocation, no float in the fit, the lighting or any
//! span filler (f32 only for the camera, per vertex).
#![no_std]
#![deny(missing_docs)]
#![deny(unsafe_code)]
#![deny(missing_debug_implementations)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod adaptive;
pub mod alu;
pub mod camera;
pub mod intensity;
pub mod light;
pub mod point;
pub mod quadric;
pub mod raster;
pub mod scene;
pub mod shade;
pub mod span;
pub mod subdivide;
pub mod target;
pub mod vector;

#[cfg(feature = "op-count")]
pub use alu::Counting;
pub use alu::{Alu, OpCounts, Wrapping};
pub use intensity::Intensity;
pub use point::SubpixelPoint;
pub use quadric::{FitError, Nodes, Quadric, WideQuadric};
pub use span::{fill_span, CheckedQuadric, SpanError, SpanMethod, SpanPath};

/// Everything a firmware needs to draw a mesh.
pub mod prelude {
    pub use crate::camera::Camera;
    pub use crate::intensity::Intensity;
    pub use crate::light::{Lighting, Material, ReflectionModel};
    pub use crate::raster::Cull;
    pub use crate::scene::{build_edge_map, Frame, FrameStorage, Mesh, VertexNode};
    pub use crate::shade::ShadingMode;
    pub use crate::span::SpanMethod;
    #[cfg(feature = "embedded-graphics")]
    pub use crate::target::dither::DitheredRgb565;
    #[cfg(feature = "embedded-graphics")]
    pub use crate::target::embedded_graphics::{draw_frame, draw_frame_mapped};
    pub use crate::target::strip::{
        render_strip, ColourMap, Palette, RenderError, RenderStats, StripBuffers, Style,
    };
}
