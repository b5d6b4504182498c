//! The depth test of one span: nearer (strictly) wins.

use super::colour::ColourMap;
use crate::intensity::Intensity;

/// Writes the pixels of one span that are nearer than what the strip
/// holds: `intensity[j]` is column `x0 + j`, depth starts at `depth0` and
/// steps by `depth_step` per column (Q15.16), and is stored in 16 bits.
#[inline]
pub(super) fn write_span<M: ColourMap>(
    (triangle, x0, y): (u32, u32, u32),
    intensity: &[Intensity],
    (depth0, depth_step): (i32, i32),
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
