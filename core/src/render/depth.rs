//! The depth test of one span: the smaller key wins (or, for a map that
//! draws over a layer, the equal key).
//!
//! A key is the pixel's depth (Q15.15 cut to 16 bits) above the
//! triangle's number: of two triangles at the same depth the lower number
//! wins, whatever order they are drawn in, so the picture does not depend
//! on the strip height or on the active list.

use super::colour::LayerColours;
use crate::intensity::Intensity;

/// One span's layers: each drawn layer's intensities from column `x0` on
/// (layer `k` in `rows[k]`), and which layers are drawn.
pub(super) struct SpanLayers<'r, const L: usize> {
    /// Layer `k`'s intensities, one per pixel of the span (a layer not
    /// drawn may hold any values of that length: they are not read).
    pub(super) rows: [&'r [Intensity]; L],
    /// Bit `k`: layer `k` is drawn.
    pub(super) drawn: u32,
}

/// Writes the pixels of one span that are nearer than what the strip
/// holds (for a map that draws over, those at the strip's own key):
/// column `x0 + j` gets the map's colour of the layers' `j`th
/// intensities; depth starts at `depth0` and steps by `depth_step` per
/// column (Q15.15).
#[inline]
pub(super) fn write_span<M: LayerColours<L>, const L: usize>(
    key: (u16, u32, u32),
    layers: &SpanLayers<'_, L>,
    depths: (i32, i32),
    palette: &M,
    colour: &mut [M::Colour],
    depth: &mut [u32],
) {
    // Every layer (or the only one) in line, with the layers a constant
    // the map's colour folds; the first alone, or any other set, out of
    // line, so that the loop of every layer stays small.
    let all = (1u32 << L) - 1;
    if L == 1 || layers.drawn == all {
        write_layers(key, layers, all, depths, palette, colour, depth);
    } else if layers.drawn == 1 {
        write_part::<M, L, true>(key, layers, depths, palette, colour, depth);
    } else {
        write_part::<M, L, false>(key, layers, depths, palette, colour, depth);
    }
}

/// [`write_span`] of one layer's span whose intensities are a line:
/// `first` at column `x0`, `step` more per column (wrapping), the same
/// colours and keys with no row of intensities in between.
#[inline]
pub(super) fn write_line<M: LayerColours<L>, const L: usize>(
    (triangle, x0, y): (u16, u32, u32),
    (first, step): (Intensity, i32),
    (depth0, depth_step): (i32, i32),
    palette: &M,
    colour: &mut [M::Colour],
    depth: &mut [u32],
) {
    let id = u32::from(triangle);
    let n = colour.len().min(depth.len());
    let (colour, depth) = (&mut colour[..n], &mut depth[..n]);
    let (mut z, mut i) = (depth0, first.to_bits());
    let mut j = 0;
    while j < n {
        let key = key(z, id);
        if key < depth[j] {
            depth[j] = key;
            let layers = core::array::from_fn(|k| match k {
                0 => Intensity::from_bits(i),
                _ => Intensity::ZERO,
            });
            colour[j] = palette.pixel(&layers, 1, id, x0.wrapping_add(j as u32), y);
        }
        z = z.wrapping_add(depth_step);
        i = i.wrapping_add(step);
        j += 1;
    }
}

/// [`write_span`] of the first layer alone (`FIRST`, a constant the loop
/// folds), or of the layers in `layers.drawn`, any set.
#[inline(never)]
fn write_part<M: LayerColours<L>, const L: usize, const FIRST: bool>(
    key: (u16, u32, u32),
    layers: &SpanLayers<'_, L>,
    depths: (i32, i32),
    palette: &M,
    colour: &mut [M::Colour],
    depth: &mut [u32],
) {
    let drawn = if FIRST { 1 } else { layers.drawn };
    write_layers(key, layers, drawn, depths, palette, colour, depth);
}

/// [`write_span`] of the layers in `drawn`.
#[inline(always)]
fn write_layers<M: LayerColours<L>, const L: usize>(
    (triangle, x0, y): (u16, u32, u32),
    layers: &SpanLayers<'_, L>,
    drawn: u32,
    (depth0, depth_step): (i32, i32),
    palette: &M,
    colour: &mut [M::Colour],
    depth: &mut [u32],
) {
    let mut z = depth0;
    let id = u32::from(triangle);
    let n = colour.len().min(depth.len());
    let mut k = 0;
    while k < L {
        if layers.rows[k].len() < n {
            return;
        }
        k += 1;
    }
    // Every slice exactly `n` long and indexed below `n`: no bounds
    // checks in the loops.
    let (colour, depth) = (&mut colour[..n], &mut depth[..n]);
    let rows = layers.rows.map(|r| &r[..n]);
    // The first layer's row walked with the pixels, the others indexed.
    let at = |j: usize, first: Intensity| {
        core::array::from_fn(|k| match (k, drawn & (1 << k)) {
            (_, 0) => Intensity::ZERO,
            (0, _) => first,
            _ => rows[k][j],
        })
    };
    let pixels = colour
        .iter_mut()
        .zip(depth.iter_mut())
        .zip(rows[0])
        .enumerate();
    if palette.is_overlay() {
        for (j, ((c, d), &first)) in pixels {
            if key(z, id) == *d {
                let x = x0.wrapping_add(j as u32);
                *c = palette.pixel_over(*c, &at(j, first), id, x, y);
            }
            z = z.wrapping_add(depth_step);
        }
    } else {
        for (j, ((c, d), &first)) in pixels {
            let key = key(z, id);
            if key < *d {
                *d = key;
                let x = x0.wrapping_add(j as u32);
                *c = palette.pixel(&at(j, first), drawn, id, x, y);
            }
            z = z.wrapping_add(depth_step);
        }
    }
}

/// The depth key of triangle `id` at depth `z`: inside the triangle the
/// depth stays in 0..2^30 but for the plane's rounding (a little below 0
/// at the nearest corner), so it is clamped here, pixel by pixel, and put
/// 15 bits above the 16 of the triangle.
#[inline(always)]
fn key(z: i32, id: u32) -> u32 {
    ((z >> 15).clamp(0, 0xfffe) as u32) << 16 | id
}
