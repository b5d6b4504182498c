//! Edge walkers: each edge's bound on the columns of a row, stepped from
//! row to row by adds and one compare (see [`super`]).

use core::ops::{Add, Div, Mul, Neg, Shl, Sub};

/// The integer an edge is walked in: `i32` for narrow triangles, `i64`
/// for the rest. Every operation is exact under the bounds of
/// [`super`]'s module docs.
pub(super) trait Lane:
    Copy
    + Ord
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Shl<u32, Output = Self>
{
    /// `x` in the lane (exact for the values the setup passes).
    fn from_i64(x: i64) -> Self;
    /// The lane value as a column bound, cut to `i32`.
    fn to_column(self) -> i32;
    /// `(floor(k / s), k - s floor(k / s))` for `s > 0`: one truncating
    /// division and a correction.
    #[inline(always)]
    fn floor_div_rem(self, s: Self) -> (Self, Self) {
        let q = self / s;
        let r = self - q * s;
        if r < Self::from_i64(0) {
            (q - Self::from_i64(1), r + s)
        } else {
            (q, r)
        }
    }
}

impl Lane for i32 {
    #[inline(always)]
    fn from_i64(x: i64) -> i32 {
        x as i32
    }
    #[inline(always)]
    fn to_column(self) -> i32 {
        self
    }
    /// With ARMv6-M's short path for small quotients.
    #[inline(always)]
    fn floor_div_rem(self, s: i32) -> (i32, i32) {
        crate::num::floor_div_rem(self, s)
    }
}

impl Lane for i64 {
    #[inline(always)]
    fn from_i64(x: i64) -> i64 {
        x
    }
    #[inline(always)]
    fn to_column(self) -> i32 {
        self.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
    }
}

/// Which side of a row an edge bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Side {
    /// `step > 0`: columns up to `q`.
    Right,
    /// `step < 0`: columns from `-q`.
    Left,
    /// `step = 0`: the whole row when `k >= 0`, else none.
    Horizontal,
}

/// One narrow edge at one row: `k = q size + r`, `0 <= r < size`, with
/// `size = |step|` (1 for a horizontal edge, whose `q` is `k`), and the
/// steps of `q` and `r` per row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct NarrowEdge {
    size: i32,
    dq: i32,
    dr: i32,
    q: i32,
    r: i32,
}

/// An edge of `line` at local row `v`, narrow: the only divisions of its
/// walk, two 32-bit ones.
fn narrow_at(line: super::Line<i32>, v: i32) -> (NarrowEdge, Side) {
    let k = line.k0 + line.dk * v;
    let side = match line.step {
        0 => Side::Horizontal,
        s if s > 0 => Side::Right,
        _ => Side::Left,
    };
    let size = line.step.abs().max(1);
    let (dq, dr) = line.dk.floor_div_rem(size);
    let (q, r) = k.floor_div_rem(size);
    (NarrowEdge { size, dq, dr, q, r }, side)
}

/// The three edges in the lane their setup chose: narrow edges step `q`
/// and `r` without a division; wide ones step `k` in `i64` and divide
/// once per row (triangles over 112 px, whose rows are long).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Lanes {
    Narrow([NarrowEdge; 3], [Side; 3]),
    Wide([super::Line<i64>; 3]),
}

impl Lanes {
    /// The lanes of `lines` at local row `v`.
    pub(super) fn narrow(lines: &[super::Line<i32>; 3], v: i32) -> Lanes {
        let [(a, sa), (b, sb), (c, sc)] = lines.map(|l| narrow_at(l, v));
        Lanes::Narrow([a, b, c], [sa, sb, sc])
    }

    /// The lanes of `lines` at local row `v`: `k` moved to the row.
    pub(super) fn wide(lines: &[super::Line<i64>; 3], v: i32) -> Lanes {
        Lanes::Wide(lines.map(|l| super::Line {
            k0: l.k0 + l.dk * i64::from(v),
            ..l
        }))
    }
}

/// A triangle's edges at one row, stepped row by row: everything a row's
/// span needs, without the setup.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Walker {
    lanes: Lanes,
    row: i32,
    /// Last local candidate column.
    width: i32,
    x_first: i32,
    y_last: i32,
}

/// Narrows `(lo, hi)` by one edge's bound on the row; `None` when the row
/// is empty.
#[inline(always)]
fn bound(side: Side, q: i32, (lo, hi): (i32, i32)) -> Option<(i32, i32)> {
    match side {
        Side::Right => Some((lo, hi.min(q))),
        Side::Left => Some((lo.max(q.saturating_neg()), hi)),
        Side::Horizontal if q < 0 => None,
        Side::Horizontal => Some((lo, hi)),
    }
}

impl Walker {
    pub(super) const fn new(
        lanes: Lanes,
        row: i32,
        (x_first, x_last): (i32, i32),
        y_last: i32,
    ) -> Walker {
        Walker {
            lanes,
            row,
            width: x_last - x_first,
            x_first,
            y_last,
        }
    }

    /// The row the walker is at.
    #[must_use]
    pub const fn row(&self) -> i32 {
        self.row
    }

    /// The triangle's last candidate row.
    #[must_use]
    pub const fn y_last(&self) -> i32 {
        self.y_last
    }

    /// Whether the walker has passed the triangle's last row.
    #[must_use]
    pub const fn is_done(&self) -> bool {
        self.row > self.y_last
    }

    /// The covered columns `first..=last` of the current row, or `None`.
    /// Always inline: a call would cost a row as much as its edges do.
    #[must_use]
    #[inline(always)]
    pub fn span(&self) -> Option<(i32, i32)> {
        if self.is_done() {
            return None;
        }
        let mut range = (0, self.width);
        match &self.lanes {
            Lanes::Narrow(e, side) => {
                for k in 0..3 {
                    range = bound(side[k], e[k].q, range)?;
                }
            }
            Lanes::Wide(lines) => {
                for l in lines {
                    let side = match l.step {
                        0 => Side::Horizontal,
                        s if s > 0 => Side::Right,
                        _ => Side::Left,
                    };
                    let q = l.k0.floor_div_rem(l.step.abs().max(1)).0;
                    range = bound(side, q.to_column(), range)?;
                }
            }
        }
        (range.0 <= range.1).then_some((range.0 + self.x_first, range.1 + self.x_first))
    }

    /// Moves to the next row: adds and a compare per edge.
    #[inline]
    pub fn advance(&mut self) {
        self.row += 1;
        match &mut self.lanes {
            Lanes::Narrow(edges, _) => {
                for e in edges {
                    e.q += e.dq;
                    e.r += e.dr;
                    if e.r >= e.size {
                        e.r -= e.size;
                        e.q += 1;
                    }
                }
            }
            Lanes::Wide(lines) => {
                for l in lines {
                    l.k0 += l.dk;
                }
            }
        }
    }
}
