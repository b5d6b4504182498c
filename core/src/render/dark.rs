//! The proof that a triangle of an additive layer shows 0 at every pixel,
//! so it is not drawn.

use crate::frame::Frame;
use crate::intensity::Intensity;
use crate::mode::{ShadingMode, Surface, SurfaceRule};

/// Whether every triangle in `mode` needs its edge midpoints lit
/// (adaptive shading lights them when a decision or a surface asks).
pub(super) fn needs_midpoints(mode: ShadingMode) -> bool {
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
/// light that is 0 over all its normals ([`Lighting::is_dark_across`]), or
/// on a triangle under [`DARK_EXTENT_PX`] a highlight at most
/// [`DARK_NODE`] over all its normals ([`Lighting::is_faint_across`]): per
/// pixel (Phong), at the nodes and so over any surface through them
/// (adaptive shading's pieces).
pub(super) fn is_dark(frame: &Frame<'_, '_>, t: usize, mode: ShadingMode) -> bool {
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
    lighting.is_dark_across(&nodes.normal)
        || by_nodes.unwrap_or_else(|| small && lighting.is_faint_across(&nodes.normal, DARK_NODE))
}
