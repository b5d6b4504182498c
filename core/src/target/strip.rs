//! Strip rendering: a frame drawn a band of rows at a time, so a display
//! needs only a caller-sized colour and depth buffer, never a full frame.
//!
//! A 240 x 240 Rgb565 frame in strips of 240 x 16 needs 240 * 16 * (2 + 2)
//! bytes of colour and depth plus 240 * 4 bytes of row intensities: 16 KiB.
//! Each strip walks every triangle; setup is repeated for a triangle that
//! spans several strips (the lit nodes are not: they are per frame). The
//! bits do not depend on the strip height: every row is shaded from its
//! own exact seed.

use crate::adaptive::Choice;
use crate::intensity::Intensity;
use crate::raster::Cull;
use crate::scene::Frame;
use crate::shade::{Fallback, ShadedTriangle, ShadingMode};
use crate::span::SpanPath;
use crate::subdivide::shade_triangle;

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
    /// Adaptive mode: setups that chose Gouraud, the quadric, Phong, and
    /// the splits (indexed by [`Choice`]).
    pub adaptive: [u32; 4],
}

/// Why a frame could not be drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderError<E> {
    /// The strip buffers hold no full row of the target.
    BuffersTooSmall,
    /// The display refused a write.
    Display(E),
}

/// Turns a shaded pixel into what the strip stores.
///
/// [`Palette`] is the one for displays; the host harness maps to raw
/// intensities and triangle numbers to measure errors through this same
/// render path.
pub trait ColourMap {
    /// What a strip pixel holds.
    type Colour: Copy;
    /// The stored value of pixel `(x, y)` of triangle `triangle` with
    /// intensity `i`.
    fn colour(&self, i: Intensity, triangle: u32, x: u32, y: u32) -> Self::Colour;
    /// The value where no triangle covers a pixel.
    fn background(&self) -> Self::Colour;
}

/// The colour of every 8-bit intensity, and the background.
#[derive(Clone, Debug)]
pub struct Palette<C> {
    /// `colours[i]` for intensity `i`.
    pub colours: [C; 256],
    /// Colour where no triangle covers a pixel.
    pub background: C,
}

impl<C: Copy> ColourMap for Palette<C> {
    type Colour = C;
    #[inline(always)]
    fn colour(&self, i: Intensity, _triangle: u32, _x: u32, _y: u32) -> C {
        self.colours[usize::from(i.to_u8())]
    }
    fn background(&self) -> C {
        self.background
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

/// Renders rows `y0 .. y0 + rows` of `frame` into the strip buffers, which
/// are cleared first. The intensity-to-colour table keeps the per-pixel
/// work of the quadric path free of multiplies for any colour type.
pub fn render_strip<M: ColourMap>(
    frame: &Frame<'_, '_>,
    style: &Style<'_, M>,
    y0: u32,
    rows: u32,
    buf: &mut StripBuffers<'_, M::Colour>,
    stats: &mut RenderStats,
) {
    let width = frame.width() as usize;
    let rows = rows
        .min(buf.rows(frame.width()))
        .min(frame.height().saturating_sub(y0));
    let pixels = width * rows as usize;
    let (mode, cull, palette) = (style.mode, style.cull, style.palette);
    buf.colour[..pixels].fill(palette.background());
    buf.depth[..pixels].fill(u16::MAX);
    let (top, bottom) = (y0 as i32, (y0 + rows) as i32 - 1);
    let kept = match mode {
        ShadingMode::Adaptive { budget } => frame.choices(budget),
        _ => None,
    };
    for t in 0..frame.mesh().triangles().len() {
        let Some(nodes) = frame.triangle(t) else {
            stats.rejected += 1;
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
            if let Some(choice) = shaded.choice {
                stats.adaptive[choice as usize] += 1;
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
                let colour = &mut buf.colour[base..base + row.len];
                let depth = &mut buf.depth[base..base + row.len];
                write_span(
                    (t as u32, row.x as u32, py as u32),
                    &buf.row[..row.len],
                    row.depth,
                    row.depth_step,
                    palette,
                    colour,
                    depth,
                );
            }
        };
        match shade_triangle(
            &nodes,
            || frame.midpoints(t, &nodes),
            frame.lighting(),
            mode,
            (frame.width(), frame.height()),
            cull,
            (top, bottom),
            kept.and_then(|k| k.get(t)),
            &mut draw,
        ) {
            Ok(splits) => stats.adaptive[Choice::Split as usize] += splits,
            Err(_) => stats.rejected += 1,
        }
    }
}

/// The depth-tested write of one span: nearer (strictly) wins.
#[inline]
fn write_span<M: ColourMap>(
    (triangle, x0, y): (u32, u32, u32),
    intensity: &[Intensity],
    depth0: i32,
    depth_step: i32,
    palette: &M,
    colour: &mut [M::Colour],
    depth: &mut [u16],
) {
    let mut z = depth0;
    for (x, ((i, c), d)) in (x0..).zip(intensity.iter().zip(colour).zip(depth)) {
        let zq = (z >> 16).clamp(0, i32::from(u16::MAX - 1)) as u16;
        if zq < *d {
            *d = zq;
            *c = palette.colour(*i, triangle, x, y);
        }
        z = z.wrapping_add(depth_step);
    }
}
