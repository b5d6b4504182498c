//! Renders a scene with the core, the way a display would get it, and the
//! probe render the metrics use: the same `FrameRenderer`, with a colour
//! map that keeps the raw Q16.16 intensity and the triangle of each pixel.

use crate::scenes::Scene;
use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::DrawTarget;
use quadshade::camera::Camera;
use quadshade::display::embedded_graphics::draw_frame;
use quadshade::error::{Error, RenderError};
use quadshade::frame::{EdgeCache, Frame, FrameStorage, VertexNode};
use quadshade::intensity::Intensity;
use quadshade::light::Material;
use quadshade::mode::ShadingMode;
use quadshade::raster::Cull;
use quadshade::render::{
    render_frames_onto, ActiveSlot, ColourMap, FrameRenderer, RenderStats, RenderStorage,
    StripBuffers, Style, TwoLayers,
};

/// One probed pixel: the raw intensity and the triangle, or nothing.
pub type Probe = Option<(Intensity, u32)>;

/// The probe colour map.
#[derive(Debug, Clone, Copy)]
pub struct ProbeMap;

impl ColourMap for ProbeMap {
    type Colour = Probe;
    fn colour(&self, i: Intensity, triangle: u32, _x: u32, _y: u32) -> Probe {
        Some((i, triangle))
    }
    fn background(&self) -> Probe {
        None
    }
}

/// The per-frame storage a host render needs.
#[derive(Debug)]
pub struct HostStorage {
    /// Vertex nodes.
    pub vertices: Vec<VertexNode>,
    /// Midpoint intensities.
    pub midpoints: Vec<Intensity>,
}

impl HostStorage {
    /// The core's view of it for a frame of `scene`, with its edge map.
    pub fn frame_storage<'a>(&'a mut self, scene: &'a Scene) -> FrameStorage<'a, 'a> {
        FrameStorage {
            vertices: &mut self.vertices,
            edges: Some(EdgeCache {
                map: &scene.mesh.edge_map,
                midpoints: &mut self.midpoints,
            }),
        }
    }

    /// Storage for the scene's mesh.
    #[must_use]
    pub fn for_scene(scene: &Scene) -> HostStorage {
        HostStorage {
            vertices: vec![VertexNode::default(); scene.mesh.positions.len()],
            midpoints: vec![Intensity::ZERO; scene.mesh.edges],
        }
    }
}

/// Active list slots the host renders with: enough that no triangle is
/// set up twice on the built-in scenes (the list's use is measured).
pub const HOST_ACTIVE: usize = 512;

/// The render storage of a host render of up to `L` layers: bins, row
/// heads, the active list and adaptive plans.
#[derive(Debug)]
pub struct RenderBuffers<const L: usize = 1> {
    bins: Vec<u16>,
    heads: Vec<u16>,
    active: Vec<ActiveSlot<L>>,
    plans: Vec<u16>,
}

impl<const L: usize> RenderBuffers<L> {
    /// Buffers for `triangles` on a target `height` rows high, with
    /// `active` slots.
    #[must_use]
    pub fn new(triangles: usize, height: u32, active: usize) -> RenderBuffers<L> {
        RenderBuffers {
            bins: vec![0; triangles],
            heads: vec![0; height as usize],
            active: vec![ActiveSlot::EMPTY; active],
            plans: vec![0; triangles],
        }
    }

    /// Buffers for `frame`, with [`HOST_ACTIVE`] slots.
    #[must_use]
    pub fn for_frame(frame: &Frame<'_, '_>) -> RenderBuffers<L> {
        RenderBuffers::new(frame.mesh().triangles().len(), frame.height(), HOST_ACTIVE)
    }

    /// The core's view of them.
    pub fn storage(&mut self) -> RenderStorage<'_, L> {
        RenderStorage {
            bins: &mut self.bins,
            heads: &mut self.heads,
            active: &mut self.active,
            plans: Some(&mut self.plans),
        }
    }
}

/// Prepares the scene's frame (every vertex projected).
///
/// # Errors
/// What the core refuses.
pub fn prepare<'s>(
    scene: &'s Scene,
    camera: &Camera,
    storage: &'s mut HostStorage,
) -> Result<Frame<'s, 's>, Error> {
    Ok(Frame::prepare(
        scene.mesh.core()?,
        camera,
        scene.light,
        scene.model,
        scene.material(),
        storage.frame_storage(scene),
    )?)
}

/// Renders a prepared frame `strip_rows` rows at a time with `active`
/// active-list slots, handing each finished strip (row-major, full
/// width) to `sink`.
pub fn render_strips_with<M: ColourMap>(
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    map: &M,
    (strip_rows, active): (u32, usize),
    mut sink: impl FnMut(&[M::Colour]),
) -> RenderStats {
    let (w, h) = (frame.width(), frame.height());
    let rows = strip_rows.clamp(1, h.max(1));
    let mut colour = vec![map.background(); (w * rows) as usize];
    let mut depth = vec![0u32; (w * rows) as usize];
    let mut row = vec![Intensity::ZERO; w as usize];
    let mut buffers = RenderBuffers::<1>::new(frame.mesh().triangles().len(), h, active);
    let style = Style {
        mode,
        cull: Cull::Back,
        palette: map,
    };
    let mut renderer = FrameRenderer::new(frame, style, buffers.storage(), ())
        .expect("storage sized for the frame");
    let mut buf = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        rows: &mut row,
    };
    while let Some(strip) = renderer.next_strip(&mut buf) {
        sink(&buf.colour[..(w * strip.rows) as usize]);
    }
    renderer.stats()
}

/// Draws a prepared frame into `target` as firmware does through
/// embedded-graphics ([`draw_frame`]: the material's colour scaled by
/// intensity over `background`), `strip_rows` rows a strip, with buffers
/// sized for the frame.
///
/// # Errors
/// What [`draw_frame`] returns.
pub fn draw_onto<D>(
    target: &mut D,
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    strip_rows: u32,
    background: D::Color,
) -> Result<RenderStats, RenderError<D::Error>>
where
    D: DrawTarget,
    D::Color: From<Rgb888>,
{
    let w = frame.width();
    let n = (w * strip_rows) as usize;
    let (mut colour, mut depth) = (vec![background; n], vec![0u32; n]);
    let mut row = vec![Intensity::ZERO; w as usize];
    let buffers = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        rows: &mut row,
    };
    let mut render = RenderBuffers::for_frame(frame);
    let storage = render.storage();
    draw_frame(
        target,
        frame,
        mode,
        Cull::Back,
        buffers,
        storage,
        background,
    )
}

/// [`render_strips_with`] with [`HOST_ACTIVE`] slots.
pub fn render_strips<M: ColourMap>(
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    map: &M,
    strip_rows: u32,
    sink: impl FnMut(&[M::Colour]),
) -> RenderStats {
    render_strips_with(frame, mode, map, (strip_rows, HOST_ACTIVE), sink)
}

/// Renders a prepared frame into a full-frame buffer of `M::Colour`,
/// `strip_rows` rows at a time.
pub fn render_frame<M: ColourMap>(
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    map: &M,
    strip_rows: u32,
) -> (Vec<M::Colour>, RenderStats) {
    let mut out = Vec::with_capacity((frame.width() * frame.height()) as usize);
    let stats = render_strips(frame, mode, map, strip_rows, |s| out.extend_from_slice(s));
    (out, stats)
}

/// How the two layers of white highlights are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layering {
    /// In one pass, the specular layer over the diffuse one
    /// ([`quadshade::render::FrameRenderer::with_layer`]), as the firmware
    /// draws them.
    OnePass,
    /// As two frames, one after the other: the reference the one pass
    /// keeps the bits of in fixed surfaces.
    TwoFrames,
}

/// The hash of `scene` drawn with white highlights in two layers
/// ([`quadshade::display::highlight`]), strip by strip, into Rgb565, as
/// `layering` says.
///
/// # Panics
/// Never for a built-in scene (its storage is sized from it).
#[must_use]
pub fn layered_hash(
    scene: &Scene,
    camera: &Camera,
    mode: ShadingMode,
    rows: u32,
    layering: Layering,
) -> u32 {
    use embedded_graphics::pixelcolor::Rgb565;
    use embedded_graphics::prelude::*;
    use embedded_graphics::primitives::Rectangle;
    use quadshade::display::hash::HashTarget;
    use quadshade::display::highlight::LayerMap;
    use quadshade::light::Layer;
    let mesh = scene.mesh.core().expect("a built-in mesh is valid");
    let material = scene.material();
    let layers: Vec<(Layer, Material)> = Layer::of(material).collect();
    assert_eq!(layers.len(), 2, "a shiny coloured material");
    let (mut a, mut b) = (HostStorage::for_scene(scene), HostStorage::for_scene(scene));
    let mut diffuse = Frame::prepare(
        mesh,
        camera,
        scene.light,
        scene.model,
        layers[0].1,
        a.frame_storage(scene),
    )
    .expect("a built-in scene prepares");
    let mut specular =
        Frame::layer_of(&diffuse, layers[1].1, b.frame_storage(scene)).expect("room for the layer");
    let (colours, white) = (
        LayerMap::of(Layer::Diffuse, scene.colour, Rgb565::BLACK),
        LayerMap::of(Layer::Specular, scene.colour, Rgb565::BLACK),
    );
    let (w, h) = (camera.width(), camera.height());
    let n = (w * rows.max(1)) as usize;
    let (mut colour, mut depth) = (vec![Rgb565::BLACK; n], vec![0u32; n]);
    let mut rows = vec![Intensity::ZERO; 2 * w as usize];
    let strip = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        rows: &mut rows,
    };
    let mut target = HashTarget::new(w, h);
    let mut sink = |s: quadshade::render::Strip, px: &[Rgb565]| {
        let area = Rectangle::new(Point::new(0, s.y0 as i32), Size::new(w, s.rows));
        target.fill_contiguous(&area, px.iter().copied())
    };
    fn style<P>(mode: ShadingMode, palette: &P) -> Style<'_, P> {
        Style {
            mode,
            cull: Cull::Back,
            palette,
        }
    }
    match layering {
        Layering::OnePass => {
            let both = TwoLayers {
                first: &colours,
                second: Some(&white),
            };
            let mut buffers = RenderBuffers::<2>::for_frame(&diffuse);
            let one = FrameRenderer::new(&mut diffuse, style(mode, &both), buffers.storage(), ())
                .expect("storage fits")
                .with_layer::<()>(&mut specular)
                .expect("storage fits");
            let mut renderers = [one];
            render_frames_onto(&mut renderers, strip, Rgb565::BLACK, &mut sink)
        }
        Layering::TwoFrames => {
            let (mut buffers_d, mut buffers_s) = (
                RenderBuffers::<1>::for_frame(&diffuse),
                RenderBuffers::<1>::for_frame(&specular),
            );
            let first =
                FrameRenderer::new(&mut diffuse, style(mode, &colours), buffers_d.storage(), ())
                    .expect("storage fits");
            let second =
                FrameRenderer::new(&mut specular, style(mode, &white), buffers_s.storage(), ())
                    .expect("storage fits");
            let mut renderers = [first, second];
            render_frames_onto(&mut renderers, strip, Rgb565::BLACK, &mut sink)
        }
    }
    .expect("infallible target");
    target.hash
}
