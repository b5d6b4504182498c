//! A triangle's rows in one strip: shaded in each layer, depth-tested,
//! coloured.

use super::depth::{self, SpanLayers};
use super::storage::StripBuffers;
use super::{LayerColours, RenderStats};
use crate::light::Lighting;
use crate::shade::{LayerRows, ShadedTriangle};
use crate::span::SpanPath;

/// What a triangle's rows in one strip shaded, counted in registers and
/// added to the render's counts once.
#[derive(Clone, Copy, Default)]
struct RowCounts {
    spans: u32,
    pixels: u32,
    guarded: u32,
}

impl RowCounts {
    /// `spans` spans of `pixels` pixels, `guarded` of them guarded.
    #[inline(always)]
    fn add(&mut self, spans: u32, pixels: u32, guarded: u32) {
        self.spans += spans;
        self.pixels += pixels;
        self.guarded += guarded;
    }

    /// Adds these counts to `stats`.
    #[inline(always)]
    fn add_to(self, stats: &mut RenderStats) {
        stats.spans += self.spans;
        stats.pixels += u64::from(self.pixels);
        stats.guarded_spans += self.guarded;
    }
}

/// The rows of a strip a triangle is drawn in: the first and the last,
/// and the target's width.
#[derive(Clone, Copy)]
pub(super) struct StripRows {
    pub(super) top: i32,
    pub(super) bottom: i32,
    pub(super) width: usize,
}

/// Shades the rows of `shaded`, each layer `k` lit by `lightings[k]`, from
/// its current one to the strip's last, depth-tested into the strip; true
/// when the triangle is finished.
#[inline]
pub(super) fn draw_rows<M: LayerColours<L>, const L: usize>(
    shaded: (&mut ShadedTriangle<L>, u16),
    lightings: &[&Lighting; L],
    palette: &M,
    strip: StripRows,
    buf: &mut StripBuffers<'_, M::Colour>,
    stats: &mut RenderStats,
) -> bool {
    if L == 1 && shaded.0.is_line() && !palette.is_overlay() {
        draw_line_rows(shaded, palette, strip, buf, stats)
    } else {
        draw_layer_rows(shaded, lightings, palette, strip, buf, stats)
    }
}

/// [`draw_rows`] of any triangle: each layer's row shaded into the strip's
/// rows of intensities, then depth-tested. Out of line on ARMv6-M, as is
/// [`draw_line_rows`], so that the stack holds the frame of one of them
/// (the micro:bit's stack budget, `docs/design.md`).
#[cfg_attr(thumb_v6m, inline(never))]
fn draw_layer_rows<M: LayerColours<L>, const L: usize>(
    (shaded, triangle): (&mut ShadedTriangle<L>, u16),
    lightings: &[&Lighting; L],
    palette: &M,
    strip: StripRows,
    buf: &mut StripBuffers<'_, M::Colour>,
    stats: &mut RenderStats,
) -> bool {
    let StripRows { top, bottom, width } = strip;
    let last = shaded.last_row().min(bottom);
    let mut counts = RowCounts::default();
    let (rows, colour, depth) = (&mut *buf.rows, &mut *buf.colour, &mut *buf.depth);
    while shaded.row() <= last {
        let py = shaded.row();
        // One layer: its row alone, as the layers' loop would shade it.
        let shaded_row = match L {
            1 => shaded.shade_row(lightings[0], rows).map(|row| {
                let guarded = u32::from(row.path == SpanPath::Guarded);
                let count = 1;
                (
                    row,
                    LayerRows {
                        drawn: 1,
                        count,
                        guarded,
                    },
                )
            }),
            _ => shaded.shade_layers(lightings, rows, width),
        };
        if let Some((row, layers)) = shaded_row {
            let n = layers.count;
            counts.add(n, n * row.len as u32, layers.guarded);
            let base = (py - top) as usize * width + row.x as usize;
            let key = (triangle, row.x as u32, py as u32);
            let depths = (row.depth, row.depth_step);
            // A layer not drawn reads as the first's row: its values are
            // not used, and the buffers may hold no row of it. Layer `k`
            // from `k * width` on, stepped by adds.
            let drawn = layers.drawn;
            let mut start = 0;
            let span = SpanLayers {
                rows: core::array::from_fn(|k| {
                    let at = start;
                    start += width;
                    match drawn & (1 << k) {
                        0 => &rows[..row.len],
                        _ => &rows[at..at + row.len],
                    }
                }),
                drawn,
            };
            let colour = &mut colour[base..base + row.len];
            let depth = &mut depth[base..base + row.len];
            depth::write_span(key, &span, depths, palette, colour, depth);
        }
        shaded.advance();
    }
    counts.add_to(stats);
    shaded.is_done()
}

/// [`draw_rows`] of a triangle of one layer whose rows are lines
/// ([`ShadedTriangle::is_line`]): each pixel's intensity by an add as its
/// colour is written, no row of intensities in between.
#[cfg_attr(thumb_v6m, inline(never))]
fn draw_line_rows<M: LayerColours<L>, const L: usize>(
    (shaded, triangle): (&mut ShadedTriangle<L>, u16),
    palette: &M,
    strip: StripRows,
    buf: &mut StripBuffers<'_, M::Colour>,
    stats: &mut RenderStats,
) -> bool {
    let StripRows { top, bottom, width } = strip;
    let last = shaded.last_row().min(bottom);
    let mut counts = RowCounts::default();
    while shaded.row() <= last {
        let py = shaded.row();
        if let Some((row, first, step)) = shaded.line_row() {
            // A line is never guarded.
            counts.add(1, row.len as u32, 0);
            let base = (py - top) as usize * width + row.x as usize;
            let key = (triangle, row.x as u32, py as u32);
            let depths = (row.depth, row.depth_step);
            let colour = &mut buf.colour[base..base + row.len];
            let depth = &mut buf.depth[base..base + row.len];
            depth::write_line(key, (first, step), depths, palette, colour, depth);
        }
        shaded.advance();
    }
    counts.add_to(stats);
    shaded.is_done()
}
