//! The frame loop: a frame drawn a band of rows at a time, so a display
//! needs only a caller-sized colour and depth buffer, never a full frame.
//!
//! A 240 x 240 Rgb565 frame in strips of 240 x 16 needs 240 * 16 * (2 + 2)
//! bytes of colour and depth plus 240 * 4 bytes of row intensities: 16 KiB.
//! A [`FrameRenderer`] draws the strips of one frame top to bottom. Each
//! strip walks every triangle; setup is repeated for a triangle that
//! spans several strips (the lit nodes are not: they are per frame, and
//! adaptive plans are kept per triangle in [`RenderStorage::plans`]). The
//! bits do not depend on the strip height: every row is shaded from its
//! own exact seed.

mod colour;
mod depth;

pub use colour::ColourMap;

use crate::adaptive::{self, Choice, Window};
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::mode::{ShadingMode, SurfaceRule};
use crate::raster::{Cull, Reject};
use crate::scene::{Frame, TriangleNodes};
use crate::shade::{Fallback, ShadedTriangle};
use crate::span::SpanPath;

/// The caller's buffers for one strip.
#[derive(Debug)]
pub struct StripBuffers<'b, C> {
    /// `width * rows` colours, row-major.
    pub colour: &'b mut [C],
    /// `width * rows` depths (0 nearest).
    pub depth: &'b mut [u16],
    /// `width` intensities: one row of a triangle.
    pub row: &'b mut [Intensity],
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
}

/// The caller's storage for one frame's render.
#[derive(Debug, Default)]
pub struct RenderStorage<'r> {
    /// One byte per triangle: adaptive shading keeps each triangle's plan
    /// here, so a triangle that spans several strips is estimated once per
    /// frame. `None` estimates it again in every strip it touches (the
    /// same picture, more work).
    pub plans: Option<&'r mut [u8]>,
}

/// The surfaces adaptive shading chose, every strip counted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AdaptiveCounts {
    /// Surfaces drawn by Gouraud.
    pub gouraud: u32,
    /// Surfaces drawn by the quadric.
    pub quadric: u32,
    /// Surfaces drawn by per-pixel Phong.
    pub phong: u32,
    /// Triangles split at their edge midpoints.
    pub splits: u32,
}

impl AdaptiveCounts {
    fn count(&mut self, choice: Choice) {
        match choice {
            Choice::Gouraud => self.gouraud += 1,
            Choice::Quadric => self.quadric += 1,
            Choice::Phong => self.phong += 1,
        }
    }
}

/// What a render did, for reports and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    /// Triangle setups that produced a surface (a triangle in k strips
    /// counts k times; each piece of a split triangle counts).
    pub setups: u32,
    /// Triangles dropped: invalid vertex, zero area, back face, outside.
    pub rejected: u32,
    /// Setups whose surface fell back (quadric to Gouraud or flat).
    pub fallbacks: u32,
    /// Spans that took the guarded path.
    pub guarded_spans: u32,
    /// Spans shaded.
    pub spans: u32,
    /// Pixels shaded (before the depth test).
    pub pixels: u64,
    /// Adaptive mode: what it chose.
    pub adaptive: AdaptiveCounts,
}

/// Why a frame could not be drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderError<E> {
    /// The strip buffers hold no full row of the target.
    BuffersTooSmall,
    /// [`RenderStorage::plans`] is shorter than the mesh's triangles.
    StorageTooSmall,
    /// The display refused a write.
    Display(E),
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
pub struct FrameRenderer<'f, 'm, 's, 'p, 'r, M> {
    frame: &'f Frame<'m, 's>,
    style: Style<'p, M>,
    plans: Option<&'r mut [u8]>,
    next_row: u32,
    stats: RenderStats,
}

impl<'f, 'm, 's, 'p, 'r, M: ColourMap> FrameRenderer<'f, 'm, 's, 'p, 'r, M> {
    /// A render of `frame` in `style`; the plans in `storage` are cleared.
    ///
    /// # Errors
    /// [`RenderError::StorageTooSmall`] when the plans are too short.
    pub fn new<E>(
        frame: &'f Frame<'m, 's>,
        style: Style<'p, M>,
        storage: RenderStorage<'r>,
    ) -> Result<Self, RenderError<E>> {
        let triangles = frame.mesh().triangles().len();
        let plans = match storage.plans {
            Some(p) if p.len() < triangles => return Err(RenderError::StorageTooSmall),
            Some(p) => {
                let p = &mut p[..triangles];
                p.fill(adaptive::plan::UNDECIDED);
                Some(p)
            }
            None => None,
        };
        Ok(FrameRenderer {
            frame,
            style,
            plans,
            next_row: 0,
            stats: RenderStats::default(),
        })
    }

    /// What the render did so far.
    #[must_use]
    pub const fn stats(&self) -> RenderStats {
        self.stats
    }

    /// Draws the next strip of as many rows as `buf` holds into `buf`
    /// (cleared first); `None` when the frame is done or `buf` holds no
    /// row. The intensity-to-colour table keeps the per-pixel work of the
    /// quadric path free of multiplies for any colour type.
    pub fn next_strip(&mut self, buf: &mut StripBuffers<'_, M::Colour>) -> Option<Strip> {
        let frame = self.frame;
        let y0 = self.next_row;
        let rows = buf
            .rows(frame.width())
            .min(frame.height().saturating_sub(y0));
        if rows == 0 {
            return None;
        }
        self.next_row += rows;
        let width = frame.width() as usize;
        let pixels = width * rows as usize;
        let (mode, cull, palette) = (self.style.mode, self.style.cull, self.style.palette);
        buf.colour[..pixels].fill(palette.background());
        buf.depth[..pixels].fill(u16::MAX);
        let (top, bottom) = (y0 as i32, (y0 + rows) as i32 - 1);
        let mut rejected = 0;
        let mut adaptive_counts = AdaptiveCounts::default();
        let stats = &mut self.stats;
        for t in 0..frame.mesh().triangles().len() {
            let Some(nodes) = frame.triangle(t) else {
                rejected += 1;
                continue;
            };
            // Cheap row test before any setup: which rows can the vertices reach?
            let ys = nodes.position.map(|p| p.y);
            let y_min = (ys[0].min(ys[1]).min(ys[2]) - 128) >> 8;
            let y_max = (ys[0].max(ys[1]).max(ys[2]) + 128) >> 8;
            if y_max < top || y_min > bottom {
                continue;
            }
            let mut draw = |shaded: &ShadedTriangle| {
                stats.setups += 1;
                if shaded.fallback != Fallback::None {
                    stats.fallbacks += 1;
                }
                let first = shaded.raster.y_first.max(top);
                let last = shaded.raster.y_last.min(bottom);
                for py in first..=last {
                    let Some(row) = shaded.shade_row(py, frame.lighting(), buf.row) else {
                        continue;
                    };
                    stats.spans += 1;
                    stats.pixels += row.len as u64;
                    if row.path == SpanPath::Guarded {
                        stats.guarded_spans += 1;
                    }
                    let base = (py - top) as usize * width + row.x as usize;
                    depth::write_span(
                        (t as u32, row.x as u32, py as u32),
                        &buf.row[..row.len],
                        (row.depth, row.depth_step),
                        palette,
                        &mut buf.colour[base..base + row.len],
                        &mut buf.depth[base..base + row.len],
                    );
                }
            };
            let window = Window {
                size: (frame.width(), frame.height()),
                cull,
                rows: (top, bottom),
            };
            let drawn = shade_triangle(
                &nodes,
                || frame.midpoints(t, &nodes),
                frame.lighting(),
                mode,
                window,
                self.plans.as_deref_mut().and_then(|p| p.get_mut(t)),
                &mut |shaded, choice| {
                    if let Some(c) = choice {
                        adaptive_counts.count(c);
                    }
                    draw(shaded);
                },
            );
            match drawn {
                Ok(split) => adaptive_counts.splits += u32::from(split),
                Err(_) => rejected += 1,
            }
        }
        let stats = &mut self.stats;
        stats.rejected += rejected;
        stats.adaptive.gouraud += adaptive_counts.gouraud;
        stats.adaptive.quadric += adaptive_counts.quadric;
        stats.adaptive.phong += adaptive_counts.phong;
        stats.adaptive.splits += adaptive_counts.splits;
        Some(Strip { y0, rows })
    }
}

/// Shades one triangle in `mode`, handing every surface it is drawn with
/// (and, in adaptive shading, its choice) to `draw`: the whole triangle,
/// or the pieces adaptive shading split it into. `midpoints` is asked
/// only where a surface needs them; `kept` is the triangle's plan byte
/// (adaptive shading only). Returns whether the triangle was split.
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
pub fn shade_triangle(
    nodes: &TriangleNodes,
    midpoints: impl FnOnce() -> [Intensity; 3],
    lighting: &Lighting,
    mode: ShadingMode,
    window: Window,
    kept: Option<&mut u8>,
    draw: &mut dyn FnMut(&ShadedTriangle, Option<Choice>),
) -> Result<bool, Reject> {
    match mode.rule() {
        SurfaceRule::Fixed(surface) => {
            let shaded = ShadedTriangle::new(
                nodes,
                midpoints,
                lighting,
                surface,
                window.size,
                window.cull,
            )?;
            draw(&shaded, None);
            Ok(false)
        }
        SurfaceRule::Adaptive { budget } => adaptive::shade_triangle(
            nodes,
            midpoints(),
            lighting,
            budget,
            window,
            kept,
            &mut |shaded, choice| draw(shaded, Some(choice)),
        ),
    }
}
