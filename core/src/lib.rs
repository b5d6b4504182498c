//! # quadshade
//!
//! Near-Phong smooth shading at near-Gouraud cost, for microcontroller
//! displays. The method (Romanyuk, Dudnyk, Ozerchuk 2021; `docs/method.md`):
//!
//! 1. light each triangle at six nodes, its vertices and edge midpoints
//!    ([`light`], [`frame::Frame`]);
//! 2. fit the second-order surface `I = Ax^2 + By^2 + Cxy + Dx + Ey + F`
//!    through them ([`quadric::Quadric::fit`]), in integers;
//! 3. fill each scanline by the paper's multiplication-free recurrences
//!    ([`span::fill_span`], [`span::SpanMethod`]) in Q16.16
//!    ([`intensity::Intensity`]), bit-exact.
//!
//! Data flows one way, each arrow one function. What
//! `renderer::Renderer::draw` runs for an [`object::Object`]:
//!
//! [`object::Object::new`] (once per mesh: [`mesh::pack_positions`],
//! [`mesh::pack_normals`], [`mesh::build_edge_map`]) ->
//! [`frame::screen_lighting`] (once per frame: the lights turned into the
//! screen frame) -> [`object::SceneObject::prepare_layers`] (every vertex
//! projected in fixed point, [`frame::Frame::prepare_lit`]; a specular
//! layer copies that projection, [`frame::Frame::layer_of`]) ->
//! [`render::FrameRenderer::new`] (culling and binning by first row; the
//! nodes the survivors need lit once; [`render::FrameRenderer::with_layer`]
//! for the specular layer) -> `display::embedded_graphics::draw_frames_onto`
//! -> [`render::render_frames_onto`] (per strip, every frame through one
//! depth test: [`render::FrameRenderer::next_strip_onto`] sets triangles
//! up as they start, [`shade::ShadedTriangle::new`] with the mode's
//! surface or [`adaptive::shade_triangle`] choosing one per triangle or
//! piece, and shades every active triangle's rows, span fill and depth
//! test) -> one `fill_contiguous` per strip into the `DrawTarget`.
//!
//! [`parts`] has the same pieces for programs that bring their own
//! storage: [`frame::Frame::prepare`] in place of the object, and
//! `draw_frame` in place of the renderer.
//!
//! Lower modules never import higher ones (`tests/layering.rs` checks it),
//! lowest first: the numbers ([`num`], [`alu`], [`intensity`], [`vector`],
//! [`point`]), [`error`], the surface and the scanline ([`quadric`],
//! [`span`], [`raster`]), [`mode`], the mesh and the world ([`mesh`],
//! [`placement`], [`camera`], [`projection`], [`light`]), one frame's nodes
//! ([`frame`]), one triangle ([`shade`]), [`adaptive`], the strip loop
//! ([`render`]), [`display`], [`object`], `renderer`.
//!
//! `#![no_std]`, no allocation, no float per vertex, in the fit, the
//! lighting or any span filler (`f32` once per frame, for the camera), and
//! no `i128` anywhere.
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
pub mod error;
pub mod frame;
pub mod intensity;
pub mod light;
pub mod mesh;
pub mod mode;
pub mod num;
pub mod object;
pub mod placement;
pub mod point;
pub mod projection;
pub mod quadric;
pub mod raster;
pub mod render;
#[cfg(feature = "embedded-graphics")]
pub mod renderer;
pub mod shade;
pub mod span;
pub mod vector;

/// What a program needs to draw an object,
/// `Renderer::new(..).draw(&mut display, &camera, &light, &mut object)?`,
/// or several placed objects through one depth test,
/// `draw_scene(&mut display, &camera, &lights, &mut [&mut a, &mut b])?`.
pub mod prelude {
    pub use crate::camera::Camera;
    pub use crate::error::Error;
    pub use crate::light::{Light, Lights, Material, ReflectionModel};
    pub use crate::mode::ShadingMode;
    pub use crate::object::{Object, SceneObject};
    pub use crate::placement::Placement;
    pub use crate::raster::Cull;
    pub use crate::render::RenderStats;
    #[cfg(feature = "embedded-graphics")]
    pub use crate::renderer::Renderer;
    pub use crate::span::SpanMethod;
}

/// The crate's readme, whose example `cargo test` compiles and runs.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

/// The parts the [`prelude`]'s renderer is made of, with the caller's
/// storage: for firmware that keeps meshes and edge maps in flash, times
/// phases, maps colours its own way or draws strip by strip itself. Each
/// part has one path, in the module that holds it:
///
/// - the mesh, packed once: [`mesh::pack_positions`],
///   [`mesh::pack_normals`], [`mesh::build_edge_map`], [`mesh::Mesh`]
///   (with its [`mesh::Bounds`]);
/// - the view and the light: [`camera::Camera`], [`light::Material`],
///   [`light::ReflectionModel`], [`light::Lighting`];
/// - one frame's nodes in caller storage: [`frame::Frame`],
///   [`frame::FrameStorage`], [`frame::EdgeCache`], [`frame::VertexNode`];
/// - the strip loop: [`render::FrameRenderer`], [`render::StripBuffers`],
///   [`render::RenderStorage`], [`render::ActiveSlot`], [`render::Style`]
///   ([`mode::ShadingMode`], [`raster::Cull`], a colour map), its
///   [`render::RenderStats`], and [`render::Phase`] and
///   [`render::PhaseClock`] for timing;
/// - colours: [`render::ColourMap`] of one intensity ([`intensity::Intensity`]),
///   [`render::LayerColours`] of several, [`render::TwoLayers`] for white
///   highlights, [`display::Palette`] in flash;
/// - the display: `display::embedded_graphics::draw_frame`,
///   `draw_frame_mapped` and `draw_frames_onto` (feature
///   `embedded-graphics`), or [`render::render_frames_onto`] into any sink.
pub mod parts {}
