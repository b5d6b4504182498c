//! A triangle's depth plane, shared by every piece of it.

use crate::frame::TriangleNodes;
use crate::point::GridTriangle;
use crate::quadric::{FitFrame, Plane};

/// A triangle's depth plane, local to its origin.
///
/// Ownership invariant: every piece of a split uses its whole triangle's
/// depth plane (and edges that tile the whole's), and a pixel's depth is
/// the plane's value at that pixel whatever column its span starts at
/// (the plane is not clamped at a span's first pixel). So each pixel gets
/// the same depth key, and the same owner, in every mode, at every strip
/// height and with any active list.
#[derive(Clone, Copy, Debug)]
pub struct DepthPlane {
    pub(super) plane: Plane,
    origin: (i32, i32),
}

impl DepthPlane {
    /// The depth plane of a whole triangle in its fit frame (local to the
    /// frame's origin); a triangle whose depth gradient leaves `i32` gets
    /// its nearest vertex depth.
    #[must_use]
    pub fn of(nodes: &TriangleNodes, frame: &FitFrame) -> DepthPlane {
        match Plane::fit_in(frame, nodes.depth) {
            Ok(plane) => DepthPlane {
                plane,
                origin: frame.origin(),
            },
            Err(_) => DepthPlane::nearest(nodes, frame.origin()),
        }
    }

    /// The depth plane of a whole triangle, local to `origin`.
    #[must_use]
    pub fn of_triangle(nodes: &TriangleNodes, origin: (i32, i32)) -> DepthPlane {
        match FitFrame::new(&GridTriangle::new(nodes.position), origin) {
            Ok(f) => DepthPlane::of(nodes, &f),
            Err(_) => DepthPlane::nearest(nodes, origin),
        }
    }

    /// The constant plane at a triangle's nearest vertex depth, for a
    /// triangle no plane can be fitted to.
    #[must_use]
    pub fn nearest(nodes: &TriangleNodes, origin: (i32, i32)) -> DepthPlane {
        DepthPlane {
            plane: Plane {
                d: 0,
                e: 0,
                f: nodes.depth[0].min(nodes.depth[1]).min(nodes.depth[2]),
            },
            origin,
        }
    }

    /// Depth at pixel `(x, y)` of the triangle, Q15.15: exact in wrapping
    /// `i32` (see [`Plane::value_wrapping`]).
    ///
    /// Never clamped here: a span steps on from this value, so a clamp at
    /// its first pixel would shift every later pixel by what it cut, and a
    /// piece of a split (whose spans start inside its whole's) would get
    /// other depths than the whole. Unclamped, every pixel's depth is the
    /// plane's value there whatever column its span starts at, so each
    /// pixel has the same depth key, and the same owner, in every mode;
    /// the key clamps per pixel.
    pub(super) fn at(&self, x: i32, y: i32) -> i32 {
        self.plane
            .value_wrapping(x - self.origin.0, y - self.origin.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pixels_depth_does_not_depend_on_where_its_span_starts() {
        // Depth 0 near the origin and a little below it on one side, as
        // rounding leaves it at a triangle's nearest corner.
        let depth = DepthPlane {
            plane: Plane {
                d: 65_011_712,
                e: 65_011_712,
                f: -3,
            },
            origin: (0, 0),
        };
        for y in -2..3 {
            for start in -3..3 {
                let mut z = depth.at(start, y);
                for x in start..start + 8 {
                    assert_eq!(z, depth.at(x, y), "span from {start} at ({x}, {y})");
                    z = z.wrapping_add(depth.plane.d);
                }
            }
        }
    }
}
