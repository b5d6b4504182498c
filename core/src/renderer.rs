//! The renderer: draws an [`Object`] into an embedded-graphics
//! [`DrawTarget`] of exactly `W x H` pixels, in strips of `ROWS` rows, with
//! an active list of `ACTIVE` triangles. It owns every buffer:
//!
//! | what | per | bytes |
//! |---|---|---:|
//! | strip colour `C` and depth key (`u32`) | pixel of a strip (`W ROWS`) | `size_of::<C>() + 4` (6 for Rgb565) |
//! | two rows of intensities (a layer and the one over it) | column (`W`) | 8 |
//! | first triangle of each row's bin | row (`H`), per frame (`OBJECTS`) | 2 |
//! | active triangle of two layers ([`ActiveSlot`]) | `ACTIVE` | `size_of::<ActiveSlot<2>>()` |
//!
//! [`Renderer::BYTES`] is the exact total. The depth key holds 16 bits of
//! depth, affine in `1 / w` over the object's own range of depths
//! ([`Renderer::draw`]) or the range around every object
//! ([`Renderer::draw_scene`]), and the triangle's index. The colour is
//! Rgb565, Bgr565, Rgb888 or Bgr888 (what white highlights can add to);
//! [`crate::display::embedded_graphics::draw_frame`] draws into any other. A 240 x 240 Rgb565 renderer in 16-row strips
//! with 64 active triangles takes 40 KiB; `ACTIVE` can be as small
//! as 0 (each strip then sets its triangles up again, the same picture).
//!
//! An object drawn with white highlights is drawn in one pass: each
//! triangle is set up once, with a surface for each layer (a renderer of
//! two layers, [`crate::render::FrameRenderer::with_layer`]). In a fixed
//! surface the bits are those of the two layers drawn one after the
//! other; adaptive shading decides once for both layers
//! ([`crate::adaptive::TriangleLayers`]).
//!
//! [`Renderer::new`] is a `const fn`, so firmware can keep the renderer
//! in a `static` rather than on the stack. A program that names only the
//! colour and the size, `Renderer<Rgb565, 320, 240>`, gets
//! [`DEFAULT_ROWS`], [`DEFAULT_ACTIVE`] and [`DEFAULT_OBJECTS`]; a zero
//! width, height, strip height or frame count does not compile.
//!
//! ```
//! use embedded_graphics::{mock_display::MockDisplay, pixelcolor::Rgb565, prelude::*};
//! use quadshade::prelude::*;
//!
//! let positions = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
//! let material = Material::builder().colour([255, 200, 80]).build()?;
//! let mut object = Object::<3, 1, 3>::new(&positions, &[[0.0, 0.0, 1.0]; 3], &[[0, 1, 2]], material)?;
//! let camera = Camera::builder().eye([0.0, 0.0, 3.0]).viewport(16, 16).build()?;
//! let light = Light::directional([0.3, 0.5, 1.0]);
//!
//! let mut renderer = Renderer::<Rgb565, 16, 16, 4, 2>::new(Rgb565::BLACK);
//! let mut display = MockDisplay::<Rgb565>::new();
//! let mut screen = display.cropped(&embedded_graphics::primitives::Rectangle::new(Point::zero(), Size::new(16, 16)));
//! let stats = renderer.draw(&mut screen, &camera, &light, &mut object)?;
//! assert_eq!(stats.setups, 1);
//! // A target of another size is refused.
//! let mut other = MockDisplay::<Rgb565>::new();
//! assert!(matches!(renderer.draw(&mut other, &camera, &light, &mut object), Err(Error::TargetSize { .. })));
//! # Ok::<(), Error>(())
//! ```

use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;

use crate::camera::Camera;
use crate::display::embedded_graphics::draw_frames_onto;
use crate::display::highlight::{Channels, LayerMap};
use crate::error::{Error, Storage, StorageTooSmall};
use crate::frame::{screen_lighting_tinted, ObjectView};
use crate::intensity::Intensity;
use crate::light::Lit;
use crate::mode::ShadingMode;
use crate::object::{Object, PreparedObject, SceneObject};
use crate::placement::Placement;
use crate::projection::DepthRange;
use crate::raster::Cull;
use crate::render::{
    ActiveSlot, FrameRenderer, Phase, PhaseClock, RenderStats, RenderStorage, StripBuffers, Style,
    TwoLayers, DEPTH_CLEAR,
};
use heapless::Vec;

/// The strip height a [`Renderer`] takes when its type names none: 16
/// rows.
pub const DEFAULT_ROWS: usize = 16;

/// The active list a [`Renderer`] takes when its type names none: 32
/// triangles.
pub const DEFAULT_ACTIVE: usize = 32;

/// The frames of one draw a [`Renderer`] holds when its type names none:
/// 4 (four objects, or two drawn with white highlights), `2 H` bytes each.
pub const DEFAULT_OBJECTS: usize = 4;

/// Draws objects into a `W x H` target of colour `C`, `ROWS` rows at a
/// time, keeping up to `ACTIVE` triangles set up from strip to strip, up
/// to `OBJECTS` frames at once: one per object, two for an object drawn
/// with white highlights.
#[derive(Clone, Debug)]
pub struct Renderer<
    C,
    const W: usize,
    const H: usize,
    const ROWS: usize = DEFAULT_ROWS,
    const ACTIVE: usize = DEFAULT_ACTIVE,
    const OBJECTS: usize = DEFAULT_OBJECTS,
> {
    colour: [[C; W]; ROWS],
    depth: [[u32; W]; ROWS],
    rows: [[Intensity; W]; 2],
    heads: [[u16; H]; OBJECTS],
    active: [ActiveSlot<2>; ACTIVE],
    background: C,
    mode: ShadingMode,
    cull: Cull,
}

impl<
        C,
        const W: usize,
        const H: usize,
        const ROWS: usize,
        const ACTIVE: usize,
        const OBJECTS: usize,
    > Renderer<C, W, H, ROWS, ACTIVE, OBJECTS>
where
    C: Channels + From<Rgb888>,
{
    /// The exact size of a renderer, in bytes.
    pub const BYTES: usize = core::mem::size_of::<Self>();

    /// A renderer that clears to `background`, shades [`ShadingMode::ADAPTIVE`]
    /// and culls back faces. A zero width, height or strip height does
    /// not compile:
    ///
    /// ```compile_fail,E0080
    /// use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
    /// let empty = quadshade::renderer::Renderer::<Rgb565, 0, 240>::new(Rgb565::BLACK);
    /// ```
    ///
    /// ```compile_fail,E0080
    /// use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
    /// let no_strip = quadshade::renderer::Renderer::<Rgb565, 320, 240, 0>::new(Rgb565::BLACK);
    /// ```
    #[must_use]
    pub const fn new(background: C) -> Self {
        const {
            assert!(
                W >= 1 && W <= 32767 && H >= 1 && H <= 32767,
                "Renderer<C, W, H>: W and H from 1 to 32767 pixels"
            );
            assert!(ROWS >= 1, "Renderer: ROWS (the strip height) at least 1");
            assert!(
                OBJECTS >= 1,
                "Renderer: OBJECTS (frames of one draw) at least 1"
            );
        };
        Renderer {
            colour: [[background; W]; ROWS],
            depth: [[DEPTH_CLEAR; W]; ROWS],
            rows: [[Intensity::ZERO; W]; 2],
            heads: [[0; H]; OBJECTS],
            active: [ActiveSlot::EMPTY; ACTIVE],
            background,
            mode: ShadingMode::ADAPTIVE,
            cull: Cull::Back,
        }
    }

    /// Shades with `mode` from the next frame on.
    pub fn set_mode(&mut self, mode: ShadingMode) -> &mut Self {
        self.mode = mode;
        self
    }

    /// Culls with `cull` from the next frame on.
    pub fn set_cull(&mut self, cull: Cull) -> &mut Self {
        self.cull = cull;
        self
    }

    /// The shading mode.
    #[must_use]
    pub const fn mode(&self) -> ShadingMode {
        self.mode
    }

    /// Draws one frame of `object`, seen by `camera` under `lit` (one
    /// [`crate::light::Light`], or [`crate::light::Lights`]: up to
    /// [`crate::light::MAX_LIGHTS`] directional lights of one colour, at
    /// any levels, under an ambient of any colour), into `target`, strip
    /// by strip from the top, one `fill_contiguous` each. Coloured lights
    /// are lit at their levels and drawn through the colour maps
    /// ([`LayerMap::tinted`]): the intensities per pixel are those of grey
    /// lights.
    ///
    /// # Errors
    /// [`Error::TargetSize`] when the target's bounding box or the
    /// camera's viewport is not `W x H` at the origin; the object's
    /// [`Error::Light`] (a light
    /// [`crate::light::Lighting::of_lit_tinted`] refuses: zero, too many,
    /// of a second colour, a level outside [0, 1]); [`Error::Storage`]
    /// naming the const generic that is too small; [`Error::Display`]
    /// passes the target's error through.
    pub fn draw<D, const V: usize, const T: usize, const E: usize, const LAYERS: usize>(
        &mut self,
        target: &mut D,
        camera: &Camera,
        lit: &(impl Lit + ?Sized),
        object: &mut Object<V, T, E, LAYERS>,
    ) -> Result<RenderStats, Error<D::Error>>
    where
        D: DrawTarget<Color = C>,
    {
        self.draw_objects(target, camera, lit, &mut [object], None, ())
    }

    /// Draws one frame of several objects, each with its own mesh,
    /// placement and material, through one depth test per strip: their
    /// depth keys share the range that holds every object's bounding
    /// sphere. The active list is shared out evenly.
    ///
    /// ```
    /// use embedded_graphics::{mock_display::MockDisplay, pixelcolor::Rgb565, prelude::*};
    /// use quadshade::prelude::*;
    ///
    /// let square = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]];
    /// let quad = [[0u16, 1, 2], [0, 2, 3]];
    /// let red = Material::builder().colour([255, 0, 0]).build()?;
    /// let blue = Material::builder().colour([0, 0, 255]).build()?;
    /// let mut near = Object::<4, 2, 5>::new(&square, &[[0.0, 0.0, 1.0]; 4], &quad, red)?;
    /// let mut far = Object::<4, 2, 5>::new(&square, &[[0.0, 0.0, 1.0]; 4], &quad, blue)?;
    /// near.placement = Placement::IDENTITY.scaled(0.5).translated([0.0, 0.0, 0.5]);
    /// let camera = Camera::builder().eye([0.0, 0.0, 4.0]).viewport(16, 16).build()?;
    /// let light = Light::directional([0.0, 0.0, 1.0]);
    ///
    /// let mut renderer = Renderer::<Rgb565, 16, 16, 4, 4, 2>::new(Rgb565::BLACK);
    /// let mut display = MockDisplay::<Rgb565>::new();
    /// let mut screen = display.cropped(&embedded_graphics::primitives::Rectangle::new(Point::zero(), Size::new(16, 16)));
    /// // The objects, of any sizes, as a slice: no annotation needed.
    /// renderer.draw_scene(&mut screen, &camera, &light, &mut [&mut far, &mut near])?;
    /// // The small red square in front covers the centre; blue shows around it.
    /// let centre = display.get_pixel(Point::new(8, 8)).unwrap();
    /// let edge = display.get_pixel(Point::new(8, 3)).unwrap();
    /// assert!(centre.r() > 0 && centre.b() == 0);
    /// assert!(edge.b() > 0 && edge.r() == 0);
    /// # Ok::<(), Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`Renderer::draw`]; [`Error::Storage`] for more than `OBJECTS`
    /// frames.
    pub fn draw_scene<D>(
        &mut self,
        target: &mut D,
        camera: &Camera,
        lit: &(impl Lit + ?Sized),
        objects: &mut [&mut dyn SceneObject],
    ) -> Result<RenderStats, Error<D::Error>>
    where
        D: DrawTarget<Color = C>,
    {
        self.draw_scene_clocked(target, camera, lit, objects, ())
    }

    /// Draws one frame of several objects as [`Renderer::draw_scene`]
    /// does, telling `clock` each phase as it starts (every object's
    /// frame holds a copy: a `&RefCell` of one clock, say).
    ///
    /// # Errors
    /// As [`Renderer::draw_scene`].
    pub fn draw_scene_clocked<D, K>(
        &mut self,
        target: &mut D,
        camera: &Camera,
        lit: &(impl Lit + ?Sized),
        objects: &mut [&mut dyn SceneObject],
        clock: K,
    ) -> Result<RenderStats, Error<D::Error>>
    where
        D: DrawTarget<Color = C>,
        K: PhaseClock + Clone,
    {
        let depth = DepthRange::around(camera, objects.iter().map(|o| o.reach()));
        self.draw_objects(target, camera, lit, objects, depth, clock)
    }

    /// Draws `objects` with their depth keys over `depth` (each its own
    /// when `None`), every layer a frame of its own.
    fn draw_objects<D, K>(
        &mut self,
        target: &mut D,
        camera: &Camera,
        lit: &(impl Lit + ?Sized),
        objects: &mut [&mut dyn SceneObject],
        depth: Option<DepthRange>,
        mut clock: K,
    ) -> Result<RenderStats, Error<D::Error>>
    where
        D: DrawTarget<Color = C>,
        K: PhaseClock + Clone,
    {
        clock.enter(Phase::Projection);
        check_size::<D, W, H>(target, camera)?;
        let view = ObjectView {
            camera,
            placement: Placement::IDENTITY,
            depth,
        };
        // An object's second layer is drawn over its first in the same
        // pass.
        let frames = StorageTooSmall {
            storage: Storage::Frames,
            needs: OBJECTS + 1,
            has: OBJECTS,
        };
        let mut maps: Vec<LayerMap<C>, OBJECTS> = Vec::new();
        let mut prepared: Vec<(PreparedObject<'_>, bool), OBJECTS> = Vec::new();
        for object in objects.iter_mut() {
            let material = object.material();
            let (lighting, tint) = screen_lighting_tinted(camera, lit, material)?;
            for (k, (layer, p)) in object
                .prepare_layers(&view, &lighting)?
                .into_iter()
                .enumerate()
            {
                let map = match &tint {
                    None => LayerMap::of(layer, material.colour, self.background),
                    Some(t) => LayerMap::tinted(layer, &material, t, self.background),
                };
                maps.push(map).map_err(|_| frames)?;
                prepared.push((p, k > 0)).map_err(|_| frames)?;
            }
        }
        // One pass per object: its first layer's map, and its second's.
        let mut pairs: Vec<TwoLayers<'_, LayerMap<C>>, OBJECTS> = Vec::new();
        for (k, map) in maps.iter().enumerate() {
            if !prepared[k].1 {
                let second = prepared.get(k + 1).filter(|(_, over)| *over);
                let second = second.map(|_| &maps[k + 1]);
                let _ = pairs.push(TwoLayers { first: map, second });
            }
        }
        let per = ACTIVE / pairs.len().max(1);
        let style = |palette| Style {
            mode: self.mode,
            cull: self.cull,
            palette,
        };
        let mut rest: &mut [ActiveSlot<2>] = &mut self.active;
        let mut heads = self.heads.iter_mut();
        let mut renderers: Vec<FrameRenderer<'_, '_, '_, _, K, 2>, OBJECTS> = Vec::new();
        let mut layers = prepared.iter_mut().peekable();
        let mut pair = pairs.iter();
        while let (Some((p, _)), Some(map)) = (layers.next(), pair.next()) {
            let (active, more) = core::mem::take(&mut rest).split_at_mut(per);
            rest = more;
            let storage = RenderStorage {
                bins: &mut *p.bins,
                heads: heads.next().ok_or(frames)?,
                active,
                plans: Some(&mut *p.plans),
            };
            let mut r = FrameRenderer::new(&mut p.frame, style(map), storage, clock.clone())?;
            if let Some((o, _)) = layers.next_if(|(_, over)| *over) {
                r = r.with_layer(&mut o.frame)?;
            }
            let _ = renderers.push(r);
        }
        let buffers = StripBuffers {
            colour: self.colour.as_flattened_mut(),
            depth: self.depth.as_flattened_mut(),
            rows: self.rows.as_flattened_mut(),
        };
        Ok(draw_frames_onto(
            target,
            &mut renderers,
            buffers,
            self.background,
        )?)
    }
}

/// Refuses a target or a viewport that is not `W x H` at the origin.
fn check_size<D: DrawTarget, const W: usize, const H: usize>(
    target: &D,
    camera: &Camera,
) -> Result<(), Error<D::Error>> {
    let expected = (W as u32, H as u32);
    let area = target.bounding_box();
    if area.top_left != Point::zero() || (area.size.width, area.size.height) != expected {
        return Err(Error::TargetSize {
            expected,
            found: (area.size.width, area.size.height),
        });
    }
    if (camera.width(), camera.height()) != expected {
        return Err(Error::TargetSize {
            expected,
            found: (camera.width(), camera.height()),
        });
    }
    Ok(())
}
