//! Triangle setup and scanline spans: pixel-centre sampling, the top-left
//! fill rule, clipping to the target by construction, and edge walkers
//! that step from row to row without a division.
//!
//! Vertices are snapped to a sub-pixel [`Grid`]. For each edge `a -> b`,
//! wound so that the interior is positive,
//! `E(p) = dx (py - ay) - dy (px - ax)`; a pixel centre is covered when
//! `E > 0` for all three edges, or `E = 0` on a top edge (`dy = 0, dx > 0`:
//! horizontal, interior below, y down) or a left edge (`dy < 0`). Two
//! triangles sharing an edge see it with opposite directions, so exactly
//! one of them owns a centre on it: no gap, no pixel twice.
//!
//! Along row `py`, `E = k(py) - step px` with `step = dy 2^bits`, so each
//! edge bounds the row's columns by `floor(k / step)` (from the right,
//! `step > 0`) or `ceil(k / step)` (from the left). Between rows `k` grows
//! by `dx 2^bits`: an [`EdgeWalker`] keeps `k = q |step| + r` with
//! `0 <= r < |step|` and steps `q` and `r` by the quotient and remainder
//! of that growth, computed once per triangle, so a row costs adds and one
//! compare per edge and is exactly the division it replaces. Everything is
//! `i64`: coordinates within the guard band of ±32767 px on the finest
//! grid need 27 bits, `k` 56. The span is cut to the target, so a triangle
//! far outside costs nothing per pixel and nothing is ever written outside.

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

/// One edge's constants: `E = k(py) - step px`.
#[derive(Clone, Copy, Debug)]
struct Edge {
    /// `dy 2^bits`: positive bounds a row from the right, negative from
    /// the left, zero is horizontal.
    step: i64,
    /// `k` at the setup's first candidate row.
    k_first: i64,
    /// `k`'s growth per row, `dx 2^bits`.
    dk: i64,
    /// `floor(dk / |step|)` and the remainder (0 for a horizontal edge).
    dq: i64,
    /// See `dq`.
    dr: i64,
}

/// A triangle ready to give its spans.
#[derive(Clone, Copy, Debug)]
pub struct Setup {
    edges: [Edge; 3],
    /// First candidate column, inside the target.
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

/// One edge at one row: `k = q |step| + r`, `0 <= r < |step|`; for a
/// horizontal edge `q` is `k` itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct EdgeState {
    q: i64,
    r: i64,
}

/// The three edges of a [`Setup`] at one row, stepped row by row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EdgeWalker {
    row: i32,
    state: [EdgeState; 3],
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

/// What culling leaves of a triangle: its signed doubled area and its
/// candidate pixels, cut to the target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bounds {
    /// Twice the signed area in grid units squared.
    pub area2: i64,
    /// First candidate column, inside the target.
    pub x_first: i32,
    /// Last candidate column.
    pub x_last: i32,
    /// First candidate row, inside the target.
    pub y_first: i32,
    /// Last candidate row.
    pub y_last: i32,
}

/// Culls `tri` for a `width x height` target: zero area, the back-face
/// test and the bounding box against the target, no edge set up.
///
/// # Errors
/// [`Reject`] says why the triangle has no pixels.
pub fn cull(tri: &GridTriangle, width: u32, height: u32, cull: Cull) -> Result<Bounds, Reject> {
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
    Ok(Bounds {
        area2,
        x_first: x_first as i32,
        x_last: x_last as i32,
        y_first: y_first as i32,
        y_last: y_last as i32,
    })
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
    pub fn new(
        tri: &GridTriangle,
        width: u32,
        height: u32,
        cull_mode: Cull,
    ) -> Result<Setup, Reject> {
        let Bounds {
            area2,
            x_first,
            x_last,
            y_first,
            y_last,
        } = cull(tri, width, height, cull_mode)?;
        let (v, grid) = (&tri.corners, tri.grid);
        let p = v.map(|p| (i64::from(p.x), i64::from(p.y)));
        let (x_first, x_last, y_first, y_last) = (
            i64::from(x_first),
            i64::from(x_last),
            i64::from(y_first),
            i64::from(y_last),
        );
        let (bits, half) = (grid.bits(), grid.one() / 2);
        let sign = area2.signum();
        let yc = (y_first << bits) + half;
        let edges = [0, 1, 2].map(|k| {
            let (a, b) = (p[k], p[(k + 1) % 3]);
            let (dx, dy) = (sign * (b.0 - a.0), sign * (b.1 - a.1));
            let top_left = (dy == 0 && dx > 0) || dy < 0;
            let bias = if top_left { 0 } else { -1 };
            let step = dy << bits;
            let dk = dx << bits;
            // E(px, py) = dx (yc - ay) - dy (px 2^bits + half - ax) + bias.
            let k_first = dx * (yc - a.1) - dy * (half - a.0) + bias;
            let (dq, dr) = if step == 0 {
                (0, 0)
            } else {
                let s = step.abs();
                (dk.div_euclid(s), dk.rem_euclid(s))
            };
            Edge {
                step,
                k_first,
                dk,
                dq,
                dr,
            }
        });
        Ok(Setup {
            edges,
            x_first: x_first as i32,
            x_last: x_last as i32,
            y_first: y_first as i32,
            y_last: y_last as i32,
            area2,
        })
    }

    /// The edge walker at row `py` (any row; exact, one division per edge).
    #[must_use]
    pub fn walker_at(&self, py: i32) -> EdgeWalker {
        let rows = i64::from(py) - i64::from(self.y_first);
        EdgeWalker {
            row: py,
            state: self.edges.map(|e| {
                let k = e.k_first + e.dk * rows;
                if e.step == 0 {
                    EdgeState { q: k, r: 0 }
                } else {
                    let s = e.step.abs();
                    EdgeState {
                        q: k.div_euclid(s),
                        r: k.rem_euclid(s),
                    }
                }
            }),
        }
    }

    /// The covered columns `first..=last` of the walker's row, or `None`.
    #[must_use]
    #[inline]
    pub fn span(&self, w: &EdgeWalker) -> Option<(i32, i32)> {
        if w.row < self.y_first || w.row > self.y_last {
            return None;
        }
        let (mut lo, mut hi) = (i64::from(self.x_first), i64::from(self.x_last));
        for (e, s) in self.edges.iter().zip(&w.state) {
            match e.step.signum() {
                0 if s.q < 0 => return None,
                0 => {}
                1 => hi = hi.min(s.q),
                _ => lo = lo.max(-s.q),
            }
        }
        (lo <= hi).then_some((lo as i32, hi as i32))
    }

    /// Moves the walker to the next row: adds and a compare per edge.
    #[inline]
    pub fn advance(&self, w: &mut EdgeWalker) {
        w.row += 1;
        for (e, s) in self.edges.iter().zip(&mut w.state) {
            if e.step == 0 {
                s.q += e.dk;
            } else {
                s.q += e.dq;
                s.r += e.dr;
                let size = e.step.abs();
                if s.r >= size {
                    s.r -= size;
                    s.q += 1;
                }
            }
        }
    }

    /// The covered columns `first..=last` of row `py`, or `None` (random
    /// access, through [`Setup::walker_at`]).
    #[must_use]
    pub fn row_span(&self, py: i32) -> Option<(i32, i32)> {
        self.span(&self.walker_at(py))
    }
}

impl EdgeWalker {
    /// The row the walker is at.
    #[must_use]
    pub const fn row(&self) -> i32 {
        self.row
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
    fn walking_row_by_row_equals_dividing_at_every_row() {
        let mut seed = 0x51f1_5eedu32;
        let mut next = |m: i32| {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed % m as u32) as i32 - m / 2
        };
        for _ in 0..2000 {
            let c = [0; 3]
                .map(|_| SubpixelPoint::new(next(80 * 256) + 32 * 256, next(80 * 256) + 32 * 256));
            let Ok(s) = setup(c, 64, 64, Cull::None) else {
                continue;
            };
            let start = s.y_first + next(4).abs();
            let mut w = s.walker_at(start);
            for py in start..=s.y_last {
                assert_eq!(w, s.walker_at(py), "{c:?} row {py}");
                assert_eq!(s.span(&w), s.row_span(py));
                s.advance(&mut w);
            }
        }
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
