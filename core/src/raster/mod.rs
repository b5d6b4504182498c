//! Triangle setup and scanline spans: pixel-centre sampling, the top-left
//! fill rule, clipping to the target by construction.
//!
//! Vertices are snapped to 1/256 pixel ([`SubpixelPoint`](crate::point::SubpixelPoint)). For each edge
//! `a -> b`, wound so that the interior is positive,
//! `E(p) = dx (py - ay) - dy (px - ax)`; a pixel centre is covered when
//! `E > 0` for all three edges, or `E = 0` on a top edge (`dy = 0, dx > 0`:
//! horizontal, interior below, y down) or a left edge (`dy < 0`). Two
//! triangles sharing an edge see it with opposite directions, so exactly
//! one of them owns a centre on it: no gap, no pixel twice.
//!
//! A row's span is solved per edge in closed form (`E` is linear in the
//! column), in `i64`: coordinates within the guard band of ±32767 px need
//! 50 bits. The span is then cut to the target, so a triangle far outside
//! costs nothing per pixel and nothing is ever written outside.

use crate::point::{Grid, GridTriangle};

/// Largest target side accepted, in pixels (the span guard's domain).
pub const MAX_TARGET: u32 = 8192;

/// Which triangles to drop by winding.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Cull {
    /// Draw both windings.
    None,
    /// Drop triangles that appear clockwise on screen: the back faces of a
    /// mesh whose front faces are counter-clockwise (the OpenGL
    /// convention). In y-down coordinates those have a positive area.
    Back,
}

/// Why a triangle produces no spans.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reject {
    /// Collinear or repeated vertices.
    ZeroArea,
    /// Culled as a back face.
    BackFacing,
    /// No pixel centre of the target lies in its bounding box.
    Outside,
}

#[derive(Clone, Copy, Debug)]
struct Edge {
    /// `E(px) >= 0` is `k - step * px >= 0` along a row; `k` holds the row
    /// part and the top-left bias.
    dx: i64,
    dy: i64,
    ax: i64,
    ay: i64,
    bias: i64,
}

/// A triangle ready to give its spans.
#[derive(Clone, Copy, Debug)]
pub struct Setup {
    edges: [Edge; 3],
    /// The grid of the corners.
    grid: Grid,
    /// First and last candidate column, inside the target.
    pub x_first: i32,
    /// Last candidate column.
    pub x_last: i32,
    /// First candidate row, inside the target.
    pub y_first: i32,
    /// Last candidate row.
    pub y_last: i32,
    /// Twice the signed area in grid units squared (negative for a
    /// triangle that appears counter-clockwise on screen).
    pub area2: i64,
}

/// Floor division by a positive divisor.
fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

/// First and last pixel whose centre lies in `[lo, hi]` units of `grid`:
/// a ceiling and a floor division by one pixel, `2^bits` units, so
/// arithmetic shifts.
fn centre_range(lo: i32, hi: i32, grid: Grid) -> (i64, i64) {
    let (bits, half) = (grid.bits(), grid.one() / 2);
    let first = -((half - i64::from(lo)) >> bits);
    let last = (i64::from(hi) - half) >> bits;
    (first, last)
}

impl Setup {
    /// Sets up `tri` for a `width x height` target. The coverage is the
    /// same function of the true positions on every [`Grid`]: a triangle
    /// moved to a finer grid covers what it covered before, and pieces
    /// whose corners are exact edge midpoints cover exactly what the whole
    /// did (see [`crate::adaptive`]).
    ///
    /// # Errors
    /// [`Reject`] says why the triangle has no pixels.
    pub fn new(tri: &GridTriangle, width: u32, height: u32, cull: Cull) -> Result<Setup, Reject> {
        let (v, grid) = (&tri.corners, tri.grid);
        let p = v.map(|p| (i64::from(p.x), i64::from(p.y)));
        let area2 = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0);
        if area2 == 0 {
            return Err(Reject::ZeroArea);
        }
        if cull == Cull::Back && area2 > 0 {
            return Err(Reject::BackFacing);
        }
        let (xs, ys) = (v.map(|p| p.x), v.map(|p| p.y));
        let (x_first, x_last) = centre_range(min3(xs), max3(xs), grid);
        let (y_first, y_last) = centre_range(min3(ys), max3(ys), grid);
        let w = i64::from(width.min(MAX_TARGET));
        let h = i64::from(height.min(MAX_TARGET));
        let (x_first, x_last) = (x_first.max(0), x_last.min(w - 1));
        let (y_first, y_last) = (y_first.max(0), y_last.min(h - 1));
        if x_first > x_last || y_first > y_last {
            return Err(Reject::Outside);
        }
        let sign = area2.signum();
        let edges = [0, 1, 2].map(|k| {
            let (a, b) = (p[k], p[(k + 1) % 3]);
            let (dx, dy) = (sign * (b.0 - a.0), sign * (b.1 - a.1));
            let top_left = (dy == 0 && dx > 0) || dy < 0;
            Edge {
                dx,
                dy,
                ax: a.0,
                ay: a.1,
                bias: if top_left { 0 } else { -1 },
            }
        });
        Ok(Setup {
            edges,
            grid,
            x_first: x_first as i32,
            x_last: x_last as i32,
            y_first: y_first as i32,
            y_last: y_last as i32,
            area2,
        })
    }

    /// The covered columns `first..=last` of row `py`, or `None`.
    #[must_use]
    pub fn row_span(&self, py: i32) -> Option<(i32, i32)> {
        if py < self.y_first || py > self.y_last {
            return None;
        }
        let one = self.grid.one();
        let yc = i64::from(py) * one + one / 2;
        let (mut lo, mut hi) = (i64::from(self.x_first), i64::from(self.x_last));
        for e in &self.edges {
            // E(px) = k - dy * 256 * px, k = dx (yc - ay) - dy (128 - ax) + bias.
            let k = e.dx * (yc - e.ay) - e.dy * (one / 2 - e.ax) + e.bias;
            let step = e.dy << self.grid.bits();
            match step.signum() {
                0 if k < 0 => return None,
                0 => {}
                1 => hi = hi.min(floor_div(k, step)),
                _ => lo = lo.max(-floor_div(k, -step)),
            }
            if lo > hi {
                return None;
            }
        }
        Some((lo as i32, hi as i32))
    }
}

fn min3(a: [i32; 3]) -> i32 {
    a[0].min(a[1]).min(a[2])
}

fn max3(a: [i32; 3]) -> i32 {
    a[0].max(a[1]).max(a[2])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::{SubpixelPoint, SUBPIXEL_ONE};

    fn px(x: i32, y: i32) -> SubpixelPoint {
        SubpixelPoint::new(x * SUBPIXEL_ONE, y * SUBPIXEL_ONE)
    }

    fn setup(v: [SubpixelPoint; 3], w: u32, h: u32, cull: Cull) -> Result<Setup, Reject> {
        Setup::new(&GridTriangle::new(v), w, h, cull)
    }

    fn pattern(v: [SubpixelPoint; 3], w: u32, h: u32) -> [[u8; 8]; 8] {
        let mut out = [[b'.'; 8]; 8];
        if let Ok(s) = setup(v, w, h, Cull::None) {
            for y in 0..h as i32 {
                if let Some((a, b)) = s.row_span(y) {
                    for x in a..=b {
                        out[y as usize][x as usize] = b'#';
                    }
                }
            }
        }
        out
    }

    #[test]
    fn a_right_triangle_follows_the_top_left_rule() {
        // Centres on the hypotenuse x + y = 4 (a right edge) stay out; centres
        // on the top edge y = 0 do not exist (centres are at .5).
        let p = pattern([px(0, 0), px(4, 0), px(0, 4)], 8, 8);
        let want = [*b"###.....", *b"##......", *b"#.......", *b"........"];
        assert_eq!(&p[..4], &want);
    }

    #[test]
    fn both_windings_cover_the_same_pixels() {
        let a = pattern([px(1, 1), px(7, 2), px(3, 7)], 8, 8);
        let b = pattern([px(1, 1), px(3, 7), px(7, 2)], 8, 8);
        assert_eq!(a, b);
    }

    #[test]
    fn back_faces_are_culled_on_request() {
        // As seen on screen (y down): right, then down-left, is clockwise.
        let cw = [px(0, 0), px(4, 0), px(0, 4)];
        let ccw = [px(0, 0), px(0, 4), px(4, 0)];
        assert!(setup(ccw, 8, 8, Cull::Back).is_ok());
        assert_eq!(setup(cw, 8, 8, Cull::Back).err(), Some(Reject::BackFacing));
    }

    #[test]
    fn far_outside_and_degenerate_triangles_are_rejected() {
        let big = 30000;
        assert_eq!(
            setup(
                [px(big, big), px(big + 5, big), px(big, big + 5)],
                64,
                64,
                Cull::None
            )
            .err(),
            Some(Reject::Outside)
        );
        assert_eq!(
            setup([px(1, 1), px(2, 2), px(3, 3)], 64, 64, Cull::None).err(),
            Some(Reject::ZeroArea)
        );
    }
}
