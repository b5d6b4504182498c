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
//!    shared node once ([`crate::frame::Frame`]).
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

mod admit;
mod colour;
mod dark;
mod depth;
mod phase;
mod rows;
mod stats;
mod storage;

pub use admit::shade_triangle;
pub use colour::{ColourMap, LayerColours, TwoLayers};
pub use dark::{DARK_EXTENT_PX, DARK_NODE};
pub use phase::{Phase, PhaseClock};
pub use stats::RenderStats;
pub use storage::{ActiveSlot, RenderStorage, StripBuffers, Style, DEPTH_CLEAR};

use crate::adaptive::{self, AdaptiveCounts};
use crate::error::{RenderError, Storage, StorageTooSmall};
use crate::frame::Frame;
use crate::light::Lighting;
use dark::{is_dark, needs_midpoints};
use rows::{draw_rows, StripRows};
use storage::NONE;

/// Rows `y0 .. y0 + rows` of a frame, as [`FrameRenderer::next_strip`]
/// drew them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Strip {
    /// First row.
    pub y0: u32,
    /// Rows drawn; the strip buffers hold `width * rows` pixels of them.
    pub rows: u32,
}

/// One frame's render, strip by strip from the top, of up to `L` layers
/// (intensities per pixel) in one pass: the first layer's frame and the
/// layers of it ([`FrameRenderer::with_layer`]), each triangle set up
/// once with a surface per layer, its pixels coloured by a
/// [`LayerColours`] of `L` intensities. Everything it borrows (the frames,
/// the colour map, the render storage) is borrowed for `'a`; `'m` and
/// `'s` are the frames' own (their mesh and node storage).
#[derive(Debug)]
pub struct FrameRenderer<'a, 'm, 's, M, K, const L: usize = 1> {
    frames: heapless::Vec<&'a mut Frame<'m, 's>, L>,
    style: Style<'a, M>,
    bins: &'a mut [u16],
    heads: &'a mut [u16],
    active: &'a mut [ActiveSlot<L>],
    active_len: usize,
    plans: Option<&'a mut [u16]>,
    next_row: u32,
    stats: RenderStats,
    /// Adaptive shading's decisions, kept apart from `stats` (which the
    /// surfaces are counted into as a triangle is placed) and added to
    /// them by [`FrameRenderer::stats`].
    decisions: AdaptiveCounts,
    clock: K,
}

/// Renders several frames (the objects of one scene, prepared with one
/// shared depth range) strip by strip through one depth test: each strip
/// is cleared to `background`, every frame draws its rows onto it, and
/// `sink` gets the strip's `width * rows` pixels (clearing and the sink
/// counted as [`Phase::Output`] on the first frame's clock).
///
/// # Errors
/// [`RenderError::Storage`] when the buffers hold no full row of every
/// layer;
/// [`RenderError::MixedSizes`] when the frames differ in size;
/// [`RenderError::Display`] passes the sink's error through.
pub fn render_frames_onto<M, K, E, const L: usize>(
    renderers: &mut [FrameRenderer<'_, '_, '_, M, K, L>],
    mut buffers: StripBuffers<'_, M::Colour>,
    background: M::Colour,
    mut sink: impl FnMut(Strip, &[M::Colour]) -> Result<(), E>,
) -> Result<RenderStats, RenderError<E>>
where
    M: LayerColours<L>,
    K: PhaseClock,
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
    let layers = renderers.iter().map(|r| r.frames.len()).max().unwrap_or(1);
    let strip_rows = buffers.rows_for(width, layers);
    if strip_rows == 0 {
        return Err(buffers.too_small(width, layers).into());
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

impl<'a, 'm, 's, M: LayerColours<L>, K: PhaseClock, const L: usize>
    FrameRenderer<'a, 'm, 's, M, K, L>
{
    /// A render of `frame` in `style`: culls and bins every triangle and
    /// lights what the survivors need. `clock` is told each phase as it
    /// starts (`()` when nobody is counting).
    ///
    /// # Errors
    /// [`StorageTooSmall`] when the bins, the row heads or the plans are
    /// shorter than the mesh and the target need.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn new(
        frame: &'a mut Frame<'m, 's>,
        style: Style<'a, M>,
        storage: RenderStorage<'a, L>,
        mut clock: K,
    ) -> Result<Self, StorageTooSmall> {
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
        // Backwards, so that every bin lists its triangles in order.
        for t in (0..triangles).rev() {
            match frame.cull(t, style.cull) {
                Ok(b) => {
                    let row = b.y_first as usize;
                    bins[t] = heads[row];
                    heads[row] = t as u16;
                }
                Err(why) => stats.count_rejected(why),
            }
        }

        clock.enter(Phase::Lighting);
        let midpoints = needs_midpoints(style.mode);
        let skip_dark = style.palette.skips_dark_triangles();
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
        let mut frames = heapless::Vec::new();
        // `L` is at least 1: a frame of none cannot be named.
        let _ = frames.push(frame);
        Ok(FrameRenderer {
            frames,
            style,
            bins,
            heads,
            active_len: 0,
            active: storage.active,
            plans,
            next_row: 0,
            stats,
            decisions: AdaptiveCounts::default(),
            clock,
        })
    }

    /// Draws `layer` in the same pass as the layers so far: the same mesh
    /// seen the same way ([`Frame::layer_of`]), lit its own way, its
    /// intensities the next of each pixel's. Lights the nodes its
    /// triangles need and counts, in [`RenderStats::dark`], those it would
    /// draw as 0 at every pixel where the map skips them
    /// ([`LayerColours::skips_dark_layer`]: they get no surface of it).
    /// Adaptive shading then decides once for all layers, on the first
    /// layer's lighting with every later layer's specular term.
    ///
    /// # Errors
    /// [`RenderError::MixedSizes`] when the layer's mesh or target differs
    /// in size; [`RenderError::Storage`] when the render already draws `L`
    /// layers. Its strips then need a row of intensities per layer.
    pub fn with_layer<E>(mut self, layer: &'a mut Frame<'m, 's>) -> Result<Self, RenderError<E>> {
        let frame = &*self.frames[0];
        if layer.mesh().triangles().len() != frame.mesh().triangles().len()
            || (layer.width(), layer.height()) != (frame.width(), frame.height())
        {
            return Err(RenderError::MixedSizes);
        }
        let k = self.frames.len();
        StorageTooSmall::check(Storage::Layers, k + 1, L)?;
        self.clock.enter(Phase::Lighting);
        layer.begin_render();
        let skip_dark = self.style.palette.skips_dark_layer(k);
        let midpoints = needs_midpoints(self.style.mode);
        for &head in self.heads.iter() {
            let mut t = head;
            while t != NONE {
                layer.light_vertices_as(usize::from(t), self.frames[0]);
                if midpoints {
                    layer.light_midpoints(usize::from(t));
                }
                if skip_dark && is_dark(layer, usize::from(t), self.style.mode) {
                    self.stats.dark += 1;
                }
                t = self.bins[usize::from(t)];
            }
        }
        let _ = self.frames.push(layer);
        Ok(self)
    }
}

impl<'m, 's, M: LayerColours<L>, K: PhaseClock, const L: usize> FrameRenderer<'_, 'm, 's, M, K, L> {
    /// What the render did so far.
    #[must_use]
    pub fn stats(&self) -> RenderStats {
        let mut stats = self.stats;
        stats.adaptive += self.decisions;
        stats
    }

    /// The phase clock, to count the output of each strip.
    pub fn clock(&mut self) -> &mut K {
        &mut self.clock
    }

    /// The first layer's frame.
    #[must_use]
    pub fn frame(&self) -> &Frame<'m, 's> {
        self.frames[0]
    }

    /// How many layers the render draws, 1 to `L`.
    #[must_use]
    pub fn layers(&self) -> usize {
        self.frames.len()
    }

    /// Draws the next strip of as many rows as `buf` holds into `buf`
    /// (cleared first); `None` when the frame is done or `buf` holds no
    /// row. The intensity-to-colour table keeps the per-pixel work of the
    /// quadric path free of multiplies for any colour type.
    pub fn next_strip(&mut self, buf: &mut StripBuffers<'_, M::Colour>) -> Option<Strip> {
        let (width, height) = (self.frame().width(), self.frame().height());
        let rows = buf
            .rows_for(width, self.frames.len())
            .min(height.saturating_sub(self.next_row));
        let pixels = width as usize * rows as usize;
        self.clock.enter(Phase::Output);
        buf.colour[..pixels].fill(self.style.palette.uncovered());
        buf.depth[..pixels].fill(DEPTH_CLEAR);
        self.next_strip_onto(buf)
    }

    /// Draws the next strip as [`FrameRenderer::next_strip`] does, onto
    /// what `buf` holds, without clearing it: several frames (objects)
    /// drawn onto one strip share its depth test.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn next_strip_onto(&mut self, buf: &mut StripBuffers<'_, M::Colour>) -> Option<Strip> {
        let (width, height) = (self.frame().width(), self.frame().height());
        let y0 = self.next_row;
        let rows = buf
            .rows_for(width, self.frames.len())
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
        let frames = &self.frames;
        let lightings: [&Lighting; L] =
            core::array::from_fn(|k| frames.get(k).unwrap_or(&frames[0]).lighting());
        let strip = StripRows {
            top,
            bottom,
            width: width as usize,
        };
        let mut k = 0;
        while k < self.active_len {
            let Some(a) = &mut self.active[k].0 else {
                k += 1;
                continue;
            };
            let shaded = (&mut a.shaded, a.triangle);
            let palette = self.style.palette;
            let done = draw_rows(shaded, &lightings, palette, strip, buf, &mut self.stats);
            if done {
                // Order does not matter: depth ties go by triangle. The
                // last active triangle moves into the hole; slots from
                // `active_len` on are never read.
                self.active_len -= 1;
                if k < self.active_len {
                    self.active[k] = self.active[self.active_len];
                }
            } else {
                k += 1;
            }
        }
        Some(Strip { y0, rows })
    }
}
