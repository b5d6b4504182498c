//! The depth test of one span: the smaller key wins (or, for a map that
//! draws over a layer, the equal key).
//!
//! A key is the pixel's depth (Q15.15 cut to 16 bits) above the
//! triangle's number: of two triangles at the same depth the lower number
//! wins, whatever order they are drawn in, so the picture does not depend
//! on the strip height or on the active list.

use super::colour::ColourMap;
use crate::intensity::Intensity;

/// Writes the pixels of one span that are nearer than what the strip
/// holds: `intensity[j]` is column `x0 + j`, depth starts at `depth0` and
/// steps by `depth_step` per column (Q15.15).
#[inline]
pub(super) fn write_span<M: ColourMap>(
    (triangle, x0, y): (u16, u32, u32),
    intensity: &[Intensity],
    (depth0, depth_step): (i32, i32),
    palette: &M,
    colour: &mut [M::Colour],
    depth: &mut [u32],
) {
    let mut z = depth0;
    let id = u32::from(triangle);
    let pixels = (x0..).zip(intensity.iter().zip(colour).zip(depth));
    if palette.draws_over() {
        for (x, ((i, c), d)) in pixels {
            if key(z, id) == *d {
                *c = palette.over(*c, *i, id, x, y);
            }
            z = z.wrapping_add(depth_step);
        }
    } else {
        for (x, ((i, c), d)) in pixels {
            let key = key(z, id);
            if key < *d {
                *d = key;
                *c = palette.colour(*i, id, x, y);
            }
            z = z.wrapping_add(depth_step);
        }
    }
}

/// Writes the pixels of one span that are nearer than what the strip
/// holds, as [`write_span`] does, with a second layer drawn over each:
/// `over_palette`'s [`ColourMap::combine`] of `intensity.1[j]` over
/// `palette`'s `intensity.0[j]`.
#[inline]
pub(super) fn write_span_over<M: ColourMap, O: ColourMap<Colour = M::Colour>>(
    (triangle, x0, y): (u16, u32, u32),
    intensity: (&[Intensity], &[Intensity]),
    (depth0, depth_step): (i32, i32),
    (palette, over_palette): (&M, &O),
    colour: &mut [M::Colour],
    depth: &mut [u32],
) {
    let mut z = depth0;
    let id = u32::from(triangle);
    let layers = intensity.0.iter().zip(intensity.1);
    for (x, ((i, c), d)) in (x0..).zip(layers.zip(colour).zip(depth)) {
        let key = key(z, id);
        if key < *d {
            *d = key;
            *c = over_palette.combine(palette, *i.0, *i.1, id, x, y);
        }
        z = z.wrapping_add(depth_step);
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
