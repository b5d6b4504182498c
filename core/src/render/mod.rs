//! The frame loop: one setup per triangle per frame, strip by strip, so a
//! display needs only a caller-sized colour and depth buffer.
//!
//! A [`FrameRenderer`] draws one frame in three steps:
//!
//! 1. **Culling and binning** (once per frame): every triangle is culled
//!    (invalid vertex, zero area, back face, outside the target) and the
//!    survivors are bucketed by their first row, a linked list per row in
//!    caller storage ([`RenderStorage::bins`], [`RenderStorage::heads`]).
//! 2. **Lighting** (once per frame): the vertices of the binned triangles,
//!    and the edge midpoints of those whose surface is a quadric, each
//!    shared node once ([`crate::scene::Frame`]).
//! 3. **Strips**, top to bottom ([`FrameRenderer::next_strip`]): the
//!    triangles whose first row falls in the strip are set up (raster,
//!    depth plane, surface) and join the active list
//!    ([`RenderStorage::active`]); every active triangle shades its rows in
//!    the strip, its edge walkers stepping from row to row, and leaves the
//!    list after its last row.
//!
//! A triangle that finds the active list full is set up for the strip
//! alone and binned again at the next strip's first row: the same
//! picture, one more setup, counted in [`RenderStats::resetups`]. Depth
//! ties go to the lower triangle number whatever the drawing order (the
//! depth buffer holds depth and triangle), and every row is shaded from
//! exact seeds, so the bits depend neither on the strip height nor on the
//! size of the active list.
//!
//! Memory, per frame: 2 bytes per triangle and per target row for the
//! bins, `size_of::<ActiveSlot>()` per active triangle, 1 byte per
//! triangle for adaptive plans; per strip row `width` colours and depths
//! (4 bytes each) and one row of intensities.

mod colour;
mod depth;
mod phase;

pub use colour::ColourMap;
pub use phase::{Phase, PhaseClock};

pub use crate::adaptive::AdaptiveCounts;
use crate::adaptive::{self, AdaptiveOver, Choice};
use crate::error::{RenderError, Storage, StorageTooSmall};
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::mode::{ShadingMode, Surface, SurfaceRule};
use crate::point::GridTriangle;
use crate::raster::{self, Cull, Reject};
use crate::scene::{Frame, MidpointLight, TriangleNodes};
use crate::shade::{Fallback, OverNodes, OverSurface, ShadedTriangle, Window};
use crate::span::SpanPath;

/// The end of a bin list.
const NONE: u16 = u16::MAX;

/// The depth key of a pixel no triangle covers.
pub const DEPTH_CLEAR: u32 = u32::MAX;

/// The caller's buffers for one strip.
#[derive(Debug)]
pub struct StripBuffers<'b, C> {
    /// `width * rows` colours, row-major.
    pub colour: &'b mut [C],
    /// `width * rows` depth keys: depth in the high half, the triangle in
    /// the low half; smaller is nearer.
    pub depth: &'b mut [u32],
    /// `width` intensities: one row of a triangle.
    pub row: &'b mut [Intensity],
    /// `width` intensities for a frame drawn with an [`OverLayer`] (one
    /// row of the layer over it), else empty.
    pub over_row: &'b mut [Intensity],
}

impl<C> StripBuffers<'_, C> {
    /// How many rows of `width` pixels these buffers hold.
    #[must_use]
    pub fn rows(&self, width: u32) -> u32 {
        let w = width.max(1) as usize;
        if self.row.len() < w {
            return 0;
        }
        (self.colour.len().min(self.depth.len()) / w) as u32
    }

    /// What these buffers lack for one row of `width` pixels.
    /// `over`: a frame drawn with an over layer, which needs its row too.
    pub(crate) fn too_small(&self, width: u32, over: bool) -> StorageTooSmall {
        let w = width.max(1) as usize;
        let has = self.row.len().min(self.colour.len()).min(self.depth.len());
        let has = match over {
            true => has.min(self.over_row.len()),
            false => has,
        };
        StorageTooSmall {
            storage: Storage::Strip,
            needs: w,
            has,
        }
    }

    /// How many rows of `width` pixels these buffers hold for a frame
    /// drawn with an over layer or without.
    fn rows_for(&self, width: u32, over: bool) -> u32 {
        if over && self.over_row.len() < width.max(1) as usize {
            return 0;
        }
        self.rows(width)
    }
}

/// A slot of the active list.
#[derive(Clone, Copy, Debug)]
pub struct ActiveSlot(Option<Active>);

impl ActiveSlot {
    /// An empty slot.
    pub const EMPTY: ActiveSlot = ActiveSlot(None);
}

/// A slot of an [`OverLayer`]'s surfaces: the layer's surface of the
/// active triangle in the same slot of the active list.
#[derive(Clone, Copy, Debug)]
pub struct OverSlot(Option<OverSurface>);

impl OverSlot {
    /// An empty slot.
    pub const EMPTY: OverSlot = OverSlot(None);
}

/// A second layer of the same triangles drawn in the same pass: the
/// specular layer of white highlights over the diffuse one. Every
/// triangle is set up once, raster, fit frame and depth shared, with a
/// surface for each layer; a pixel that passes the depth test takes the
/// first layer's colour with this layer's drawn over it
/// ([`ColourMap::combine`]). In a fixed surface the picture is the one
/// two frames drawn one after the other give, at about the cost of one
/// frame and a second surface; adaptive shading decides once for both
/// layers ([`AdaptiveOver`]).
#[derive(Debug)]
pub struct OverLayer<'f, 'm, 's, 'p, 'r, M> {
    /// The layer's frame: the same mesh seen the same way
    /// ([`Frame::layer_of`]), lit its own way. Its vertices take the
    /// normals the first frame lit.
    pub frame: &'f mut Frame<'m, 's>,
    /// The layer's map, drawn over the first's.
    pub palette: &'p M,
    /// One per slot of the active list.
    pub surfaces: &'r mut [OverSlot],
}

/// An active triangle: set up, at its current row.
#[derive(Clone, Copy, Debug)]
struct Active {
    shaded: ShadedTriangle,
    triangle: u16,
}

/// The caller's storage for one frame's render.
#[derive(Debug)]
pub struct RenderStorage<'r> {
    /// One per triangle: the next triangle of its bin.
    pub bins: &'r mut [u16],
    /// One per target row: the first triangle of the row's bin.
    pub heads: &'r mut [u16],
    /// The active list: triangles set up and not finished. Any length
    /// works, 0 included; too short costs setups, never a wrong picture.
    pub active: &'r mut [ActiveSlot],
    /// One per triangle: adaptive shading keeps each triangle's plan
    /// here, so a triangle set up again (a full active list) is not
    /// decided again. `None` decides it again (the same picture).
    pub plans: Option<&'r mut [u16]>,
}

/// What a render did, for reports and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    /// Surfaces set up (each piece of a split triangle counts, and so
    /// does every setup again of [`RenderStats::resetups`]).
    pub setups: u32,
    /// Setups repeated because the active list was full.
    pub resetups: u32,
    /// Triangles dropped, once per frame: invalid vertex, zero area, back
    /// face, outside.
    pub rejected: u32,
    /// Setups whose surface fell back (quadric to Gouraud or flat).
    pub fallbacks: u32,
    /// Spans that took the guarded path.
    pub guarded_spans: u32,
    /// Spans shaded.
    pub spans: u32,
    /// Pixels shaded (before the depth test).
    pub pixels: u64,
    /// Triangles of an additive layer not drawn because their light is 0
    /// at every pixel ([`ColourMap::keeps_below_at_zero`]), once per frame.
    pub dark: u32,
    /// Adaptive mode: what it chose.
    pub adaptive: AdaptiveCounts,
}

/// The counts of two renders (two objects of a frame) together.
impl core::ops::AddAssign for RenderStats {
    fn add_assign(&mut self, o: RenderStats) {
        self.setups += o.setups;
        self.resetups += o.resetups;
        self.rejected += o.rejected;
        self.fallbacks += o.fallbacks;
        self.guarded_spans += o.guarded_spans;
        self.spans += o.spans;
        self.pixels += o.pixels;
        self.dark += o.dark;
        self.adaptive += o.adaptive;
    }
}

impl RenderStats {
    /// Adds what `drawn` counted of the setups and spans (and adaptive
    /// shading's surfaces).
    fn absorb(&mut self, drawn: &RenderStats) {
        self.setups += drawn.setups;
        self.fallbacks += drawn.fallbacks;
        self.guarded_spans += drawn.guarded_spans;
        self.spans += drawn.spans;
        self.pixels += drawn.pixels;
        self.adaptive.gouraud += drawn.adaptive.gouraud;
        self.adaptive.quadric += drawn.adaptive.quadric;
        self.adaptive.phong += drawn.adaptive.phong;
    }
}

/// How a frame is drawn: the shading mode, culling, and the colours.
#[derive(Clone, Copy, Debug)]
pub struct Style<'p, M> {
    /// The shading mode.
    pub mode: ShadingMode,
    /// Back-face culling.
    pub cull: Cull,
    /// Intensity to colour.
    pub palette: &'p M,
}

/// Rows `y0 .. y0 + rows` of a frame, as [`FrameRenderer::next_strip`]
/// drew them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Strip {
    /// First row.
    pub y0: u32,
    /// Rows drawn; the strip buffers hold `width * rows` pixels of them.
    pub rows: u32,
}

/// One frame's render, strip by strip from the top.
#[derive(Debug)]
pub struct FrameRenderer<'f, 'm, 's, 'p, 'r, M, K, O = M> {
    frame: &'f mut Frame<'m, 's>,
    style: Style<'p, M>,
    bins: &'r mut [u16],
    heads: &'r mut [u16],
    active: &'r mut [ActiveSlot],
    active_len: usize,
    plans: Option<&'r mut [u16]>,
    next_row: u32,
    stats: RenderStats,
    clock: K,
    over: Option<OverLayer<'f, 'm, 's, 'p, 'r, O>>,
}

/// Renders several frames (the objects of one scene, prepared with one
/// shared depth range) strip by strip through one depth test: each strip
/// is cleared to `background`, every frame draws its rows onto it, and
/// `sink` gets the strip's `width * rows` pixels (clearing and the sink
/// counted as [`Phase::Output`] on the first frame's clock).
///
/// # Errors
/// [`RenderError::Storage`] when the buffers hold no full row;
/// [`RenderError::MixedSizes`] when the frames differ in size;
/// [`RenderError::Display`] passes the sink's error through.
pub fn render_frames_onto<M, K, O, E>(
    renderers: &mut [FrameRenderer<'_, '_, '_, '_, '_, M, K, O>],
    mut buffers: StripBuffers<'_, M::Colour>,
    background: M::Colour,
    mut sink: impl FnMut(Strip, &[M::Colour]) -> Result<(), E>,
) -> Result<RenderStats, RenderError<E>>
where
    M: ColourMap,
    K: PhaseClock,
    O: ColourMap<Colour = M::Colour>,
{
    let Some(first) = renderers.first() else {
        return Ok(RenderStats::default());
    };
    let (width, height) = (first.frame().width(), first.frame().height());
    if renderers
        .iter()
        .any(|r| (r.frame().width(), r.frame().height()) != (width, height))
    {
        return Err(RenderError::MixedSizes);
    }
    let over = renderers.iter().any(|r| r.over.is_some());
    let strip_rows = buffers.rows_for(width, over);
    if strip_rows == 0 {
        return Err(buffers.too_small(width, over).into());
    }
    let mut y0 = 0;
    while y0 < height {
        let rows = strip_rows.min(height - y0);
        let n = (width * rows) as usize;
        renderers[0].clock.enter(Phase::Output);
        buffers.colour[..n].fill(background);
        buffers.depth[..n].fill(DEPTH_CLEAR);
        for r in renderers.iter_mut() {
            r.next_strip_onto(&mut buffers);
        }
        renderers[0].clock.enter(Phase::Output);
        sink(Strip { y0, rows }, &buffers.colour[..n]).map_err(RenderError::Display)?;
        y0 += rows;
    }
    let mut stats = RenderStats::default();
    for r in renderers.iter() {
        stats += r.stats();
    }
    Ok(stats)
}

/// Whether every triangle in `mode` needs its edge midpoints lit
/// (adaptive shading lights them when a decision or a surface asks).
fn needs_midpoints(mode: ShadingMode) -> bool {
    matches!(mode.rule(), SurfaceRule::Fixed(Surface::Quadric(_)))
}

/// The largest node intensity of a dark triangle under a surface built
/// from its nodes: 1/8 LSB. Gouraud stays within its nodes; the quadric
/// through six nodes within 5/3 of the largest (the Lebesgue constant of
/// quadratic interpolation on a triangle), 0.21 LSB; the fallback is the
/// nodes' mean. Under [`DARK_EXTENT_PX`] the coefficients' rounding adds
/// under 0.1 LSB and a span's recurrence under 1/16: every pixel stays
/// below 1/2 LSB and rounds to 0.
pub const DARK_NODE: Intensity = Intensity::from_bits(1 << 13);

/// The widest and tallest triangle, in pixels, that [`DARK_NODE`] is
/// proven for.
pub const DARK_EXTENT_PX: i32 = 64;

/// Whether triangle `t` (its vertices lit, and its midpoints when `mode`
/// needs them) shows 0 at every pixel in `mode`: every node at most
/// [`DARK_NODE`] under a surface built from the nodes alone (Gouraud,
/// the quadric) on a triangle under [`DARK_EXTENT_PX`]; in any mode, a
/// light that is 0 over all its normals ([`Lighting::is_dark_over`]), or
/// on a triangle under [`DARK_EXTENT_PX`] a highlight at most
/// [`DARK_NODE`] over all its normals ([`Lighting::is_faint_over`]): per
/// pixel (Phong), at the nodes and so over any surface through them
/// (adaptive shading's pieces).
fn is_dark(frame: &Frame<'_, '_>, t: usize, mode: ShadingMode) -> bool {
    let Some(nodes) = frame.triangle(t) else {
        return false;
    };
    let p = &nodes.position;
    let extent = |c: fn(&crate::point::SubpixelPoint) -> i32| {
        let (lo, hi) = (
            c(&p[0]).min(c(&p[1])).min(c(&p[2])),
            c(&p[0]).max(c(&p[1])).max(c(&p[2])),
        );
        hi.saturating_sub(lo)
    };
    let limit = DARK_EXTENT_PX << crate::point::SUBPIXEL_BITS;
    let small = extent(|q| q.x) < limit && extent(|q| q.y) < limit;
    let faint = |i: &[Intensity]| i.iter().all(|&i| i <= DARK_NODE);
    let lighting = frame.lighting();
    // The nodes decide a node surface (the bound on the normals would
    // cost a lighting and find no more); the normals decide the others.
    let by_nodes = match mode.rule() {
        SurfaceRule::Fixed(Surface::Gouraud) => Some(small && faint(&nodes.vertex)),
        SurfaceRule::Fixed(Surface::Quadric(_)) => {
            Some(small && faint(&nodes.vertex) && faint(&frame.midpoints(t, &nodes)))
        }
        _ => None,
    };
    lighting.is_dark_over(&nodes.normal)
        || by_nodes.unwrap_or_else(|| small && lighting.is_faint_over(&nodes.normal, DARK_NODE))
}

impl<'f, 'm, 's, 'p, 'r, M: ColourMap, K: PhaseClock> FrameRenderer<'f, 'm, 's, 'p, 'r, M, K, M> {
    /// A render of `frame` in `style`: culls and bins every triangle and
    /// lights what the survivors need. `clock` is told each phase as it
    /// starts (`()` when nobody is counting).
    ///
    /// # Errors
    /// [`RenderError::Storage`] when the bins, the row heads or the
    /// plans are shorter than the mesh and the target need.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn new<E>(
        frame: &'f mut Frame<'m, 's>,
        style: Style<'p, M>,
        storage: RenderStorage<'r>,
        mut clock: K,
    ) -> Result<Self, RenderError<E>> {
        let triangles = frame.mesh().triangles().len();
        let height = frame.height() as usize;
        StorageTooSmall::check(Storage::Triangles, triangles, storage.bins.len())?;
        StorageTooSmall::check(Storage::Rows, height, storage.heads.len())?;
        if let Some(p) = &storage.plans {
            StorageTooSmall::check(Storage::Triangles, triangles, p.len())?;
        }
        let bins = &mut storage.bins[..triangles];
        let heads = &mut storage.heads[..height];
        let plans = storage.plans.map(|p| {
            let p = &mut p[..triangles];
            p.fill(adaptive::plan::UNDECIDED);
            p
        });
        clock.enter(Phase::Lighting);
        frame.begin_render();
        let mut stats = RenderStats::default();

        clock.enter(Phase::Setup);
        heads.fill(NONE);
        let (w, h) = (frame.width(), frame.height());
        // Backwards, so that every bin lists its triangles in order.
        for t in (0..triangles).rev() {
            let culled = frame
                .positions(t)
                .ok_or(Reject::Outside)
                .and_then(|p| raster::cull(&GridTriangle::new(p), w, h, style.cull));
            match culled {
                Ok(b) => {
                    let row = b.y_first as usize;
                    bins[t] = heads[row];
                    heads[row] = t as u16;
                }
                Err(_) => stats.rejected += 1,
            }
        }

        clock.enter(Phase::Lighting);
        let midpoints = needs_midpoints(style.mode);
        let skip_dark = style.palette.draws_over() && style.palette.keeps_below_at_zero();
        for head in heads.iter_mut() {
            // The last triangle kept in this bin, to unlink a dark one.
            let mut kept = NONE;
            let mut t = *head;
            while t != NONE {
                let next = bins[usize::from(t)];
                frame.light_vertices(usize::from(t));
                if midpoints {
                    frame.light_midpoints(usize::from(t));
                }
                if skip_dark && is_dark(frame, usize::from(t), style.mode) {
                    stats.dark += 1;
                    match kept {
                        NONE => *head = next,
                        k => bins[usize::from(k)] = next,
                    }
                } else {
                    kept = t;
                }
                t = next;
            }
        }
        Ok(FrameRenderer {
            frame,
            style,
            bins,
            heads,
            active_len: 0,
            active: storage.active,
            plans,
            next_row: 0,
            stats,
            clock,
            over: None,
        })
    }

    /// Draws `over` in the same pass, over this frame: lights the nodes
    /// its triangles need and counts, in [`RenderStats::dark`], those it
    /// would draw as 0 at every pixel (they get no surface). Adaptive
    /// shading then decides once for both layers, on the lighting of
    /// their materials together ([`AdaptiveOver`]).
    ///
    /// # Errors
    /// [`RenderError::MixedSizes`] when the layer's mesh or target differs
    /// in size; [`RenderError::Storage`] when its surfaces are
    /// fewer than the active list's slots. Its strips then need
    /// [`StripBuffers::over_row`].
    pub fn with_over<O, E>(
        mut self,
        over: OverLayer<'f, 'm, 's, 'p, 'r, O>,
    ) -> Result<FrameRenderer<'f, 'm, 's, 'p, 'r, M, K, O>, RenderError<E>>
    where
        O: ColourMap<Colour = M::Colour>,
    {
        let (frame, layer) = (&*self.frame, &*over.frame);
        if layer.mesh().triangles().len() != frame.mesh().triangles().len()
            || (layer.width(), layer.height()) != (frame.width(), frame.height())
        {
            return Err(RenderError::MixedSizes);
        }
        let surfaces = (self.active.len(), over.surfaces.len());
        StorageTooSmall::check(Storage::LayerSurfaces, surfaces.0, surfaces.1)?;
        self.clock.enter(Phase::Lighting);
        over.frame.begin_render();
        let skip_dark = over.palette.keeps_below_at_zero();
        let midpoints = needs_midpoints(self.style.mode);
        for &head in self.heads.iter() {
            let mut t = head;
            while t != NONE {
                over.frame.light_vertices_as(usize::from(t), self.frame);
                if midpoints {
                    over.frame.light_midpoints(usize::from(t));
                }
                if skip_dark && is_dark(over.frame, usize::from(t), self.style.mode) {
                    self.stats.dark += 1;
                }
                t = self.bins[usize::from(t)];
            }
        }
        let FrameRenderer {
            frame,
            style,
            bins,
            heads,
            active,
            active_len,
            plans,
            next_row,
            stats,
            clock,
            over: _,
        } = self;
        Ok(FrameRenderer {
            frame,
            style,
            bins,
            heads,
            active,
            active_len,
            plans,
            next_row,
            stats,
            clock,
            over: Some(over),
        })
    }
}

impl<'f, 'm, 's, 'p, 'r, M, K, O> FrameRenderer<'f, 'm, 's, 'p, 'r, M, K, O>
where
    M: ColourMap,
    K: PhaseClock,
    O: ColourMap<Colour = M::Colour>,
{
    /// What the render did so far.
    #[must_use]
    pub const fn stats(&self) -> RenderStats {
        self.stats
    }

    /// The phase clock, to count the output of each strip.
    pub fn clock(&mut self) -> &mut K {
        &mut self.clock
    }

    /// The frame being drawn.
    #[must_use]
    pub fn frame(&self) -> &Frame<'m, 's> {
        self.frame
    }

    /// Draws the next strip of as many rows as `buf` holds into `buf`
    /// (cleared first); `None` when the frame is done or `buf` holds no
    /// row. The intensity-to-colour table keeps the per-pixel work of the
    /// quadric path free of multiplies for any colour type.
    pub fn next_strip(&mut self, buf: &mut StripBuffers<'_, M::Colour>) -> Option<Strip> {
        let (width, height) = (self.frame.width(), self.frame.height());
        let rows = buf
            .rows_for(width, self.over.is_some())
            .min(height.saturating_sub(self.next_row));
        let pixels = width as usize * rows as usize;
        self.clock.enter(Phase::Output);
        buf.colour[..pixels].fill(self.style.palette.background());
        buf.depth[..pixels].fill(DEPTH_CLEAR);
        self.next_strip_onto(buf)
    }

    /// Draws the next strip as [`FrameRenderer::next_strip`] does, onto
    /// what `buf` holds, without clearing it: several frames (objects)
    /// drawn onto one strip share its depth test.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn next_strip_onto(&mut self, buf: &mut StripBuffers<'_, M::Colour>) -> Option<Strip> {
        let (width, height) = (self.frame.width(), self.frame.height());
        let y0 = self.next_row;
        let rows = buf
            .rows_for(width, self.over.is_some())
            .min(height.saturating_sub(y0));
        if rows == 0 {
            return None;
        }
        self.next_row += rows;
        let (top, bottom) = (y0 as i32, (y0 + rows) as i32 - 1);

        self.clock.enter(Phase::Setup);
        for row in top..=bottom {
            let mut t = core::mem::replace(&mut self.heads[row as usize], NONE);
            while t != NONE {
                let next = self.bins[usize::from(t)];
                self.admit(t, (top, bottom), buf);
                t = next;
            }
        }

        self.clock.enter(Phase::Spans);
        let mut k = 0;
        while k < self.active_len {
            let Some(a) = &mut self.active[k].0 else {
                k += 1;
                continue;
            };
            let over = self.over.as_mut().and_then(|o| {
                let s = o.surfaces[k].0.as_ref()?;
                Some(Over {
                    surface: s,
                    lighting: o.frame.lighting(),
                    palette: o.palette,
                })
            });
            let done = draw_rows(
                &mut a.shaded,
                a.triangle,
                (self.frame.lighting(), self.style.palette),
                over,
                (top, bottom),
                buf,
                &mut self.stats,
            );
            if done {
                // Order does not matter: depth ties go by triangle. The
                // last active triangle moves into the hole; slots from
                // `active_len` on are never read.
                self.active_len -= 1;
                if k < self.active_len {
                    self.active[k] = self.active[self.active_len];
                    if let Some(o) = &mut self.over {
                        o.surfaces[k] = o.surfaces[self.active_len];
                    }
                }
            } else {
                k += 1;
            }
        }
        Some(Strip { y0, rows })
    }

    /// Sets up triangle `t` (or its pieces) at the strip `rows`. A piece
    /// that ends in the strip is drawn at once; one that goes on joins the
    /// active list if the list has room for every piece the mode can make,
    /// else it is drawn for this strip alone and the triangle is binned
    /// again at the next strip's first row.
    ///
    /// Out of line on ARMv6-M, so its frame is not added to its caller's
    /// (the M0's 16 KiB count).
    #[cfg_attr(thumb_v6m, inline(never))]
    fn admit(&mut self, t: u16, rows: (i32, i32), buf: &mut StripBuffers<'_, M::Colour>) {
        let FrameRenderer {
            frame,
            style,
            bins,
            heads,
            active,
            active_len,
            plans,
            stats,
            clock,
            over,
            ..
        } = self;
        let Some(nodes) = frame.triangle(usize::from(t)) else {
            stats.rejected += 1;
            return;
        };
        let height = frame.height();
        let window = Window {
            size: (frame.width(), height),
            cull: style.cull,
            rows: (rows.0, i32::MAX),
        };
        let (lighting, mut mids) = frame.split_lighting();
        let free = active.len() - *active_len;
        // Whether this triangle's surfaces go to the active list: all of
        // them or none, decided at the first (which knows how many).
        let mut to_list = None;
        let mut again = 0;
        let mut adaptive = stats.adaptive;
        let mut drawn = RenderStats::default();
        let (over_frame, mut over_rest) = match over {
            Some(o) => (Some(&mut *o.frame), Some((&mut *o.surfaces, o.palette))),
            None => (None, None),
        };
        let skip_dark = over_rest
            .as_ref()
            .is_some_and(|(_, p)| p.keeps_below_at_zero());
        let mut place = |shaded: &mut ShadedTriangle,
                         over: Option<(&OverSurface, &Lighting)>,
                         choice: Option<Choice>,
                         total: usize| {
            drawn.setups += 1;
            if shaded.fallback != Fallback::None {
                drawn.fallbacks += 1;
            }
            if let Some(c) = choice {
                drawn.adaptive.count(c);
            }
            let list = *to_list.get_or_insert(free >= total);
            if list && shaded.last_row() > rows.1 {
                active[*active_len].0 = Some(Active {
                    shaded: *shaded,
                    triangle: t,
                });
                if let Some((surfaces, _)) = &mut over_rest {
                    surfaces[*active_len] = OverSlot(over.map(|(s, _)| *s));
                }
                *active_len += 1;
                return;
            }
            let layer = match (&over, &over_rest) {
                (Some((surface, lighting)), Some((_, palette))) => Some(Over {
                    surface,
                    lighting,
                    palette: *palette,
                }),
                _ => None,
            };
            clock.enter(Phase::Spans);
            draw_rows(
                shaded,
                t,
                (lighting, style.palette),
                layer,
                rows,
                buf,
                &mut drawn,
            );
            clock.enter(Phase::Setup);
            if !shaded.is_done() {
                again += 1;
            }
        };
        let t_index = usize::from(t);
        let plan = plans.as_deref_mut().and_then(|p| p.get_mut(t_index));
        let shaded = match over_frame {
            None => shade_triangle(
                &nodes,
                || mids.lit(t_index, &nodes),
                lighting,
                style.mode,
                window,
                (plan, &mut adaptive),
                &mut |shaded, choice, total| place(shaded, None, choice, total),
            ),
            Some(layer) => shade_with_over(
                (&nodes, &mut mids, lighting),
                (layer, t_index, skip_dark),
                style.mode,
                window,
                (plan, &mut adaptive),
                &mut place,
            ),
        };
        stats.adaptive = adaptive;
        stats.absorb(&drawn);
        if shaded.is_err() {
            stats.rejected += 1;
            return;
        }
        // No room: the rest from a new setup.
        let next = rows.1 + 1;
        if again > 0 && (next as u32) < height {
            stats.resetups += again;
            bins[usize::from(t)] = heads[next as usize];
            heads[next as usize] = t;
        }
    }
}

/// Sets up and draws one triangle in a fixed `surface`. Out of line on
/// ARMv6-M, so that adaptive shading's deeper frames do not sit on its
/// triangle (the M0's 16 KiB count).
#[cfg_attr(thumb_v6m, inline(never))]
fn shade_fixed(
    (nodes, midpoints, lighting): (&TriangleNodes, impl FnOnce() -> [Intensity; 3], &Lighting),
    surface: Surface,
    window: Window,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Option<Choice>, usize),
) -> Result<(), Reject> {
    // Borrowed in place: a triangle is too big to move for free.
    match &mut ShadedTriangle::with_over(nodes, midpoints, lighting, surface, window, ()) {
        Ok((shaded, ())) => draw(shaded, None, 1),
        Err(e) => return Err(*e),
    }
    Ok(())
}

/// What a setup hands each surface to: the surface, its over layer's
/// surface and lighting, adaptive shading's choice, and how many surfaces
/// the triangle has.
type Place<'p> =
    dyn FnMut(&mut ShadedTriangle, Option<(&OverSurface, &Lighting)>, Option<Choice>, usize) + 'p;

/// Shades triangle `t` (its `nodes`, the frame's midpoints and lighting)
/// with the over layer `layer` in the same pass, in `mode`: a dark layer
/// (`skip_dark`) gets no surface. Out of line, so that a frame without
/// an over layer does not hold its frame (the M0's 16 KiB count).
#[cfg_attr(thumb_v6m, inline(never))]
fn shade_with_over(
    (nodes, mids, lighting): (&TriangleNodes, &mut MidpointLight<'_>, &Lighting),
    (layer, t, skip_dark): (&mut Frame<'_, '_>, usize, bool),
    mode: ShadingMode,
    window: Window,
    (plan, counts): (Option<&mut u16>, &mut AdaptiveCounts),
    place: &mut Place<'_>,
) -> Result<(), Reject> {
    let layer_nodes = layer.triangle(t);
    // A dark layer is decided with, not drawn: the other keeps its bits.
    let drawn = !(skip_dark && is_dark(layer, t, mode));
    let (layer_lighting, mut layer_mids) = layer.split_lighting();
    match mode.rule() {
        SurfaceRule::Fixed(surface) => {
            let over_nodes = layer_nodes.filter(|_| drawn).map(|n| OverNodes {
                vertex: n.vertex,
                midpoints: move || layer_mids.lit(t, &n),
                lighting: layer_lighting,
            });
            let (mut shaded, over) = ShadedTriangle::with_over(
                nodes,
                || mids.lit(t, nodes),
                lighting,
                surface,
                window,
                over_nodes,
            )?;
            place(
                &mut shaded,
                over.as_ref().map(|o| (o, layer_lighting)),
                None,
                1,
            );
            Ok(())
        }
        SurfaceRule::Adaptive { budget } => {
            // Both layers' lighting together, for the decisions.
            let both = lighting
                .material()
                .with_specular_of(layer_lighting.material());
            let whole = lighting.with_material(both);
            let over = layer_nodes.map(|n| AdaptiveOver {
                vertex: n.vertex,
                midpoints: move || layer_mids.lit(t, &n),
                lighting: layer_lighting,
                whole: &whole,
                drawn,
            });
            adaptive::shade_triangle(
                nodes,
                || mids.lit(t, nodes),
                lighting,
                budget,
                window,
                plan,
                counts,
                over,
                &mut |shaded, over, choice, total| {
                    place(
                        shaded,
                        over.as_ref().map(|o| (o, layer_lighting)),
                        Some(choice),
                        total,
                    );
                },
            )
        }
    }
}

/// The layer drawn over a triangle in the same pass: its surface, its
/// lighting and its map.
struct Over<'a, O> {
    surface: &'a OverSurface,
    lighting: &'a Lighting,
    palette: &'a O,
}

/// Shades the rows of `shaded` (and of the layer `over` it, if any) from
/// its current one to the strip's last, depth-tested into the strip; true
/// when the triangle is finished.
fn draw_rows<M: ColourMap, O: ColourMap<Colour = M::Colour>>(
    shaded: &mut ShadedTriangle,
    triangle: u16,
    (lighting, palette): (&Lighting, &M),
    over: Option<Over<'_, O>>,
    (top, bottom): (i32, i32),
    buf: &mut StripBuffers<'_, M::Colour>,
    stats: &mut RenderStats,
) -> bool {
    let width = buf.row.len();
    let last = shaded.last_row().min(bottom);
    let (mut spans, mut pixels, mut guarded) = (0u32, 0u32, 0u32);
    while shaded.row() <= last {
        let py = shaded.row();
        let shaded_row = match &over {
            Some(o) => shaded.shade_rows(lighting, buf.row, (o.surface, o.lighting, buf.over_row)),
            None => shaded.shade_row(lighting, buf.row).map(|row| (row, None)),
        };
        if let Some((row, over_path)) = shaded_row {
            spans += 1;
            pixels += row.len as u32;
            guarded += u32::from(row.path == SpanPath::Guarded);
            let base = (py - top) as usize * width + row.x as usize;
            let key = (triangle, row.x as u32, py as u32);
            let depths = (row.depth, row.depth_step);
            let colour = &mut buf.colour[base..base + row.len];
            let depth = &mut buf.depth[base..base + row.len];
            match (over_path, &over) {
                (Some(path), Some(o)) => {
                    spans += 1;
                    pixels += row.len as u32;
                    guarded += u32::from(path == SpanPath::Guarded);
                    depth::write_span_over(
                        key,
                        (&buf.row[..row.len], &buf.over_row[..row.len]),
                        depths,
                        (palette, o.palette),
                        colour,
                        depth,
                    );
                }
                _ => depth::write_span(key, &buf.row[..row.len], depths, palette, colour, depth),
            }
        }
        shaded.advance();
    }
    stats.spans += spans;
    stats.pixels += u64::from(pixels);
    stats.guarded_spans += guarded;
    shaded.is_done()
}

/// Shades one triangle in `mode`, handing every surface it is drawn with
/// (and, in adaptive shading, its choice and how many surfaces the
/// triangle has) to `draw`: the whole triangle, or the pieces adaptive
/// shading split it into. `midpoints` is asked only where a surface or a
/// decision needs them; `kept` is the triangle's plan and `counts`
/// adaptive shading's tally (adaptive shading only).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
pub fn shade_triangle(
    nodes: &TriangleNodes,
    midpoints: impl FnOnce() -> [Intensity; 3],
    lighting: &Lighting,
    mode: ShadingMode,
    window: Window,
    (kept, counts): (Option<&mut u16>, &mut AdaptiveCounts),
    draw: &mut dyn FnMut(&mut ShadedTriangle, Option<Choice>, usize),
) -> Result<(), Reject> {
    match mode.rule() {
        SurfaceRule::Fixed(surface) => {
            shade_fixed((nodes, midpoints, lighting), surface, window, draw)
        }
        SurfaceRule::Adaptive { budget } => adaptive::shade_triangle(
            nodes,
            midpoints,
            lighting,
            budget,
            window,
            kept,
            counts,
            None::<AdaptiveOver<'_, fn() -> [Intensity; 3]>>,
            &mut |shaded, _, choice, total| draw(shaded, Some(choice), total),
        ),
    }
}
