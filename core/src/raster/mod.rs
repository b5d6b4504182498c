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
//! Measured from the centre of the first candidate pixel, along local row
//! `v`, `E = k(v) - step u` with `step = dy 2^bits` and `u` the local
//! column, so each edge bounds the row's columns by `floor(k / step)` (from
//! the right, `step > 0`) or `ceil(k / step)` (from the left). Between rows
//! `k` grows by `dk = dx 2^bits`: a [`Walker`] keeps `k = q |step| + r`
//! with `0 <= r < |step|` and steps `q` and `r` by the quotient and
//! remainder of `dk`, computed once per triangle, so a row costs adds and
//! one compare per edge and is exactly the division it replaces.
//!
//! **Widths.** Where the triangle spans less than [`NARROW_EXTENT`] grid
//! units in x and in y (112 px on the base grid), every corner, and every
//! pixel centre of its candidate rectangle and of the row after it, lies
//! within 2^15 units of the first candidate centre, so every `dx`, `dy`
//! and offset is under 2^15 and every `E` under `2 (2^15)^2 = 2^31`: the
//! walk runs in `i32`, two 32-bit divisions per edge to set it up. Larger
//! triangles (corners within the guard band need 27 bits on the finest
//! grid, `k` up to 56) step `k` in `i64` and divide once per edge and row:
//! their rows are long, and their walkers stay as small as narrow ones.
//! The span is cut to the target, so a triangle far outside costs nothing
//! per pixel and nothing is ever written outside.

mod walker;

pub use walker::Walker;

use crate::num::cross;
use crate::point::{Grid, GridTriangle, GUARD_BAND_PX};
use walker::{Lane, Lanes};

/// Largest target side accepted, in pixels (the span guard's domain).
pub const MAX_TARGET: u32 = 8192;

/// A triangle whose corners span fewer grid units than this in x and in
/// y walks its edges in `i32`: with a pixel's reach of the finest grid
/// ([`Grid::MAX_EXTRA_BITS`]) added, still under 2^15 (see the module docs).
pub const NARROW_EXTENT: i32 = (1 << 15) - (1 << 12);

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
    /// A corner lies beyond the guard band ([`GUARD_BAND_PX`] pixels), or
    /// does not project at all (a NaN position, say).
    BeyondGuardBand,
    /// A corner lies beyond the camera's far plane.
    BeyondFar,
}

/// First and last pixel whose centre lies in `[lo, hi]` units of `grid`:
/// a ceiling and a floor division by one pixel, `2^bits` units, so
/// arithmetic shifts.
fn centre_range(lo: i32, hi: i32, grid: Grid) -> (i32, i32) {
    let (bits, half) = (grid.bits(), 1 << (grid.bits() - 1));
    let first = -((half - lo) >> bits);
    let last = (hi - half) >> bits;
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
/// Corners within the guard band ([`GUARD_BAND_PX`] on their grid, as
/// snapping and projection give) have differences in `i32` and products
/// in `i64`; a corner beyond it is refused.
///
/// # Errors
/// [`Reject`] says why the triangle has no pixels.
pub fn cull(tri: &GridTriangle, width: u32, height: u32, cull: Cull) -> Result<Bounds, Reject> {
    let (v, grid) = (&tri.corners, tri.grid);
    // |x| > band as an add and an unsigned compare: x + band leaves
    // [0, 2 band] (band < 2^27, so nothing wraps into it).
    let band = GUARD_BAND_PX << grid.bits();
    let beyond = |x: i32| x.wrapping_add(band) as u32 > 2 * band as u32;
    if v.iter().any(|p| beyond(p.x) || beyond(p.y)) {
        return Err(Reject::BeyondGuardBand);
    }
    cull_within_band(tri, width, height, cull)
}

/// [`cull`] of a triangle whose corners are known to lie within the guard
/// band: a frame's projected vertices, which the projection bounds
/// ([`crate::projection::Projection::vertex`]). Without the check the
/// binning of a frame's triangles inlines it: the M4F's bunny frame is
/// 5 % cheaper.
pub(crate) fn cull_within_band(
    tri: &GridTriangle,
    width: u32,
    height: u32,
    cull: Cull,
) -> Result<Bounds, Reject> {
    let (v, grid) = (&tri.corners, tri.grid);
    debug_assert!(v.iter().all(|p| {
        let band = GUARD_BAND_PX << grid.bits();
        p.x.unsigned_abs() <= band as u32 && p.y.unsigned_abs() <= band as u32
    }));
    // Within the band differences are under 2^27: exact in i32.
    let d = |a: i32, b: i32| b - a;
    let area2 = cross(
        d(v[0].x, v[1].x),
        d(v[0].y, v[2].y),
        d(v[0].y, v[1].y),
        d(v[0].x, v[2].x),
    );
    if area2 == 0 {
        return Err(Reject::ZeroArea);
    }
    if cull == Cull::Back && area2 > 0 {
        return Err(Reject::BackFacing);
    }
    let (xs, ys) = (v.map(|p| p.x), v.map(|p| p.y));
    let (x_first, x_last) = centre_range(min3(xs), max3(xs), grid);
    let (y_first, y_last) = centre_range(min3(ys), max3(ys), grid);
    let w = width.min(MAX_TARGET) as i32;
    let h = height.min(MAX_TARGET) as i32;
    let (x_first, x_last) = (x_first.max(0), x_last.min(w - 1));
    let (y_first, y_last) = (y_first.max(0), y_last.min(h - 1));
    if x_first > x_last || y_first > y_last {
        return Err(Reject::Outside);
    }
    Ok(Bounds {
        area2,
        x_first,
        x_last,
        y_first,
        y_last,
    })
}

/// One edge's constants in the lane type: `E = k(v) - step u` at local
/// row `v` and column `u`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Line<T> {
    /// `dy 2^bits`: positive bounds a row from the right, negative from
    /// the left, zero is horizontal.
    step: T,
    /// `k` at local row 0.
    k0: T,
    /// `k`'s growth per row, `dx 2^bits`.
    dk: T,
}

/// The three edges in the narrowest lane that holds them.
#[derive(Clone, Copy, Debug)]
enum Lines {
    Narrow([Line<i32>; 3]),
    Wide([Line<i64>; 3]),
}

/// The three edge lines of `tri`, wound so the interior is positive,
/// measured from the centre of pixel `(x0, y0)`, in lane `T`.
fn lines<T: Lane>(tri: &GridTriangle, sign: i64, (x0, y0): (i32, i32)) -> [Line<T>; 3] {
    let bits = tri.grid.bits();
    // Half a pixel in 32 bits (bits <= 11): no 64-bit shift by a variable.
    let half = T::from_i64(i64::from(1i32 << (bits - 1)));
    let origin = (
        (T::from_i64(i64::from(x0)) << bits) + half,
        (T::from_i64(i64::from(y0)) << bits) + half,
    );
    let p = tri.corners.map(|c| {
        (
            T::from_i64(i64::from(c.x)) - origin.0,
            T::from_i64(i64::from(c.y)) - origin.1,
        )
    });
    core::array::from_fn(|k| {
        let (a, b) = (p[k], p[(k + 1) % 3]);
        let (dx, dy) = if sign > 0 {
            (b.0 - a.0, b.1 - a.1)
        } else {
            (a.0 - b.0, a.1 - b.1)
        };
        let zero = T::from_i64(0);
        let top_left = (dy == zero && dx > zero) || dy < zero;
        let bias = T::from_i64(if top_left { 0 } else { -1 });
        // E(0, 0) = dx (0 - ay) - dy (0 - ax) + bias.
        Line {
            step: dy << bits,
            k0: dy * a.0 - dx * a.1 + bias,
            dk: dx << bits,
        }
    })
}

/// A triangle ready to give its spans.
#[derive(Clone, Copy, Debug)]
pub struct Setup {
    lines: Lines,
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
        match &cull(tri, width, height, cull_mode) {
            Ok(bounds) => Ok(Setup::of(tri, bounds)),
            Err(e) => Err(*e),
        }
    }

    /// Sets up `tri`, already culled to `bounds`.
    #[must_use]
    #[inline]
    pub fn of(tri: &GridTriangle, bounds: &Bounds) -> Setup {
        let c = &tri.corners;
        let extent = |a: [i32; 3]| max3(a).wrapping_sub(min3(a));
        let narrow =
            extent(c.map(|p| p.x)) < NARROW_EXTENT && extent(c.map(|p| p.y)) < NARROW_EXTENT;
        let (sign, origin) = (bounds.area2.signum(), (bounds.x_first, bounds.y_first));
        Setup {
            lines: if narrow {
                Lines::Narrow(lines(tri, sign, origin))
            } else {
                Lines::Wide(lines(tri, sign, origin))
            },
            x_first: bounds.x_first,
            x_last: bounds.x_last,
            y_first: bounds.y_first,
            y_last: bounds.y_last,
            area2: bounds.area2,
        }
    }

    /// Whether the edges walk in `i32` (see the module docs).
    #[must_use]
    pub const fn is_narrow(&self) -> bool {
        matches!(self.lines, Lines::Narrow(_))
    }

    /// The edge walker at row `py`, clamped to the candidate rows and one
    /// past them (exact; two 32-bit divisions per narrow edge).
    #[must_use]
    #[inline]
    pub fn walker_at(&self, py: i32) -> Walker {
        let py = py.clamp(self.y_first, self.y_last + 1);
        let v = py - self.y_first;
        let lanes = match &self.lines {
            Lines::Narrow(l) => Lanes::narrow(l, v),
            Lines::Wide(l) => Lanes::wide(l, v),
        };
        Walker::new(lanes, py, (self.x_first, self.x_last), self.y_last)
    }

    /// The covered columns `first..=last` of row `py`, or `None` (random
    /// access, through [`Setup::walker_at`]).
    #[must_use]
    pub fn row_span(&self, py: i32) -> Option<(i32, i32)> {
        if py < self.y_first || py > self.y_last {
            return None;
        }
        self.walker_at(py).span()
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
        let mut next =
            |m: i32| (crate::num::xorshift::xorshift32(&mut seed) % m as u32) as i32 - m / 2;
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
                assert_eq!(w.span(), s.row_span(py));
                w.advance();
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
