//! A triangle's rows in one strip: shaded, depth-tested, coloured.

use super::depth;
use super::storage::StripBuffers;
use super::{ColourMap, RenderStats};
use crate::light::Lighting;
use crate::shade::{OverSurface, ShadedTriangle};
use crate::span::SpanPath;

/// The layer drawn over a triangle in the same pass: its surface, its
/// lighting and its map.
pub(super) struct Over<'a, O> {
    pub(super) surface: &'a OverSurface,
    pub(super) lighting: &'a Lighting,
    pub(super) palette: &'a O,
}

/// Shades the rows of `shaded` (and of the layer `over` it, if any) from
/// its current one to the strip's last, depth-tested into the strip; true
/// when the triangle is finished.
pub(super) fn draw_rows<M: ColourMap, O: ColourMap<Colour = M::Colour>>(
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
