//! Subdivision at the edge midpoints: adaptive shading's step between the
//! quadric and per-pixel Phong.
//!
//! A triangle whose quadric misses the budget is cut into four at its
//! edge midpoints: three corner children and the middle one, all wound
//! like the parent. The midpoints are already lit (they are the parent's
//! nodes), so each child has its three corners for free; its own three
//! edge midpoints are points the parent's estimate sampled already (the
//! edge points at 1/4 and 3/4 and the points with one weight 1/2), so a
//! sampled split lights nothing new. Each child is then chosen for
//! (Gouraud, quadric, Phong, or one more split: [`MAX_LEVEL`] is two deep)
//! and the first level's plan is kept in the plan storage across strips.
//! No heap.
//!
//! Coverage does not change. Each split doubles the sub-pixel grid (level
//! `L` is in `1 / (256 * 2^L)` px), so every midpoint is exact. The top-left
//! rule is the open-triangle test at the point moved by an infinitesimal
//! `(e, e^2)`, and the children's interiors tile the parent's, so a pixel
//! centre is covered by exactly one child when the parent covers it and by
//! none otherwise; an outer child edge is half of the parent's, with the
//! same direction and so the same ownership. Neighbours see the same edge
//! they always saw: no crack, no pixel twice. Their intensities along it
//! may differ (each side is within the budget of Phong, so by at most
//! twice the budget): a T-junction in the shading, not in the coverage.
//!
//! Normals at the new nodes are blended from the whole triangle's vertex
//! normals with the node's exact barycentric weights, as per-pixel Phong
//! interpolates them, so a piece's samples see the same truth as its parent.

use super::bound::{allowance, regularity_within, Regularity, Within};
use super::estimate::{
    children_allowance, sample_slack, Candidate, Samples, DECIDE_MIN_PX, SAMPLES,
    SAMPLE_DENOMINATOR,
};
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::num::{cross, mul_32x16};
use crate::point::{Grid, GridTriangle, SubpixelPoint};
use crate::shade::Corners;
use crate::vector::Vec3q;

/// Deepest split the adaptive mode makes: two, so a triangle is drawn
/// with at most 16 surfaces. [`Piece::split`] itself works down to the
/// finest [`Grid`].
pub const MAX_LEVEL: u32 = 2;

const _: () = assert!(MAX_LEVEL <= Grid::MAX_EXTRA_BITS);

/// The normal interpolated like Phong, before normalising:
/// `sum w_k n_k / 2^shift` for weights summing to at most `2^shift`.
/// Linear in the weights, so pieces of a triangle interpolate exactly
/// the whole's normal field. Shifts, no division; the weights, at most
/// `2^(MAX_LEVEL + 4)`, are 16-bit factors (no 64-bit multiply, a
/// library call on ARMv6-M).
#[must_use]
pub fn mix(n: &[Vec3q; 3], w: [i64; 3], shift: u32) -> Vec3q {
    debug_assert!(w.iter().all(|&x| i16::try_from(x).is_ok()));
    let w = w.map(|x| x as i16);
    let c = |axis: usize| {
        let sum: i64 = (0..3).map(|k| mul_32x16(n[k].0[axis], w[k])).sum();
        (sum >> shift) as i32
    };
    Vec3q([c(0), c(1), c(2)])
}

/// The unit normal of [`mix`] (any positive weight sum: the length is
/// normalised away).
#[must_use]
pub fn blend(n: &[Vec3q; 3], w: [i64; 3], shift: u32) -> Vec3q {
    mix(n, w, shift).normalised().unwrap_or(Vec3q::ZERO)
}

/// The children as corners of the six nodes (vertices 0, 1, 2, then the
/// midpoints of edges 01, 12, 20): three corners, then the middle.
const CHILDREN: [[usize; 3]; 4] = [[0, 3, 5], [3, 1, 4], [5, 4, 2], [3, 4, 5]];

/// The nodes' ends: vertex `k` is `(k, k)`, midpoint `01` is `(0, 1)`.
const ENDS: [[usize; 2]; 6] = [[0, 0], [1, 1], [2, 2], [0, 1], [1, 2], [2, 0]];

/// The six nodes in the piece's own barycentric weights, in 1/12 (the
/// unit of [`SAMPLES`]).
pub(crate) const OWN: [[i64; 3]; 6] = [
    [12, 0, 0],
    [0, 12, 0],
    [0, 0, 12],
    [6, 6, 0],
    [0, 6, 6],
    [6, 0, 6],
];

/// A triangle or a piece of one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Piece {
    /// Corners; the grid's extra bits count the splits so far (the level).
    pub position: GridTriangle,
    /// Each corner's barycentric weights in the whole triangle, in units of
    /// `2^-level` (each row sums to `2^level`, at most 2^[`Grid::MAX_EXTRA_BITS`]).
    pub weight: [[u8; 3]; 3],
    /// Corner intensities.
    pub vertex: [Intensity; 3],
    /// Edge midpoint intensities (edges 01, 12, 20).
    pub midpoint: [Intensity; 3],
}

impl Piece {
    /// The whole triangle as the root piece.
    #[must_use]
    pub fn whole(c: &Corners, midpoint: [Intensity; 3]) -> Piece {
        Piece {
            position: c.position,
            weight: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            vertex: c.vertex,
            midpoint,
        }
    }

    /// Splits so far.
    #[must_use]
    pub const fn level(&self) -> u32 {
        self.position.grid.extra_bits()
    }

    /// The piece's area in whole pixels, rounded down.
    #[must_use]
    pub fn area_px(&self) -> i64 {
        let p = self.position.corners;
        // Corners in the guard band (2^15 px in at most 10 fraction bits):
        // their differences fit `i32`.
        let area2 = cross(
            p[1].x - p[0].x,
            p[2].y - p[0].y,
            p[1].y - p[0].y,
            p[2].x - p[0].x,
        );
        area2.abs() >> (2 * self.position.grid.bits() + 1)
    }

    /// The pixel rows the piece can reach (a superset).
    #[must_use]
    pub fn rows(&self) -> (i32, i32) {
        let bits = self.position.grid.bits();
        let half = 1 << (bits - 1);
        let ys = self.position.corners.map(|p| p.y);
        (
            (ys[0].min(ys[1]).min(ys[2]) - half) >> bits,
            (ys[0].max(ys[1]).max(ys[2]) + half) >> bits,
        )
    }

    /// The bounding box's width and height in pixels, rounded up.
    #[must_use]
    pub fn extent_px(&self) -> (i64, i64) {
        let bits = self.position.grid.bits();
        let c = &self.position.corners;
        let span = |a: [i32; 3]| {
            let (lo, hi) = (a[0].min(a[1]).min(a[2]), a[0].max(a[1]).max(a[2]));
            ((i64::from(hi) - i64::from(lo)) >> bits) + 1
        };
        (span(c.map(|p| p.x)), span(c.map(|p| p.y)))
    }

    /// What the choice needs to know: the proven bound from the piece's
    /// normals (the whole triangle's `n` blended to its corners), the
    /// budget's allowance over its size, its area, whether it may split.
    pub(crate) fn candidate(
        &self,
        n: &[Vec3q; 3],
        lighting: &Lighting,
        budget: Intensity,
        may_split: bool,
    ) -> Candidate {
        let error = lighting.arithmetic_error();
        let allowance = allowance(budget, self.extent_px(), error);
        let area_px = self.area_px();
        let splits_left = if may_split {
            MAX_LEVEL.saturating_sub(self.level())
        } else {
            0
        };
        Candidate {
            vertex: self.vertex,
            // Without an allowance, or too small for a decision to pay,
            // nothing but Phong is chosen: no bound.
            regularity: if allowance > 0 && area_px >= DECIDE_MIN_PX {
                let within = Within {
                    surfaces: allowance,
                    children: children_allowance(allowance, area_px, splits_left),
                };
                regularity_within(&self.normals(n), lighting, within)
            } else {
                Regularity::Smooth
            },
            allowance,
            area_px,
            splits_left,
            slack: sample_slack(error),
        }
    }

    /// The corners' normals interpolated from the whole triangle's, not
    /// normalised: planes through them are the whole's normal planes, so a
    /// Phong piece shades exactly like per-pixel Phong on the whole.
    #[must_use]
    pub fn normals(&self, n: &[Vec3q; 3]) -> [Vec3q; 3] {
        self.weight.map(|w| mix(n, w.map(i64::from), self.level()))
    }

    /// The true lighting at the piece's barycentric `w / 12`.
    #[must_use]
    pub fn truth(&self, n: &[Vec3q; 3], lighting: &Lighting, w: [i64; 3]) -> Intensity {
        let top = [0, 1, 2].map(|k| {
            (0..3)
                .map(|v| w[v] * i64::from(self.weight[v][k]))
                .sum::<i64>()
        });
        // Weights sum to 12 * 2^level < 2^(level + 4).
        debug_assert_eq!(top.iter().sum::<i64>(), SAMPLE_DENOMINATOR << self.level());
        lighting.intensity(blend(n, top, self.level() + 4))
    }

    /// The four children, or `None` on the finest grid. Their new edge
    /// midpoints are nine of the estimate's `samples` (see
    /// [`super::estimate::Estimate`]); `None` lights them instead (twelve
    /// lightings, the inner three twice).
    #[must_use]
    pub fn split(
        &self,
        n: &[Vec3q; 3],
        lighting: &Lighting,
        samples: Option<&Samples>,
    ) -> Option<[Piece; 4]> {
        let mut kids = self.split_corners()?;
        for (c, kid) in kids.iter_mut().enumerate() {
            kid.midpoint = self.child_midpoints(c, n, lighting, samples);
        }
        Some(kids)
    }

    /// The four children with their corners only, or `None` on the
    /// finest grid: their midpoints are zero until
    /// [`Piece::child_midpoints`] fills them (only a quadric child needs
    /// them).
    #[must_use]
    pub fn split_corners(&self) -> Option<[Piece; 4]> {
        let grid = self.position.grid.finer()?;
        let node = |k: usize| {
            let [a, b] = ENDS[k];
            let (pa, pb) = (self.position.corners[a], self.position.corners[b]);
            // Both rows sum to 2^level < 2^MAX_EXTRA_BITS: no overflow.
            let w = [0, 1, 2].map(|j| self.weight[a][j] + self.weight[b][j]);
            let i = if a == b {
                self.vertex[a]
            } else {
                self.midpoint[a]
            };
            (SubpixelPoint::new(pa.x + pb.x, pa.y + pb.y), w, i)
        };
        let nodes = [0, 1, 2, 3, 4, 5].map(node);
        Some(CHILDREN.map(|c| Piece {
            position: GridTriangle {
                corners: c.map(|k| nodes[k].0),
                grid,
            },
            weight: c.map(|k| nodes[k].1),
            vertex: c.map(|k| nodes[k].2),
            midpoint: [Intensity::ZERO; 3],
        }))
    }

    /// The piece's corners for a surface: positions, the whole triangle's
    /// normals `n` interpolated to them, intensities.
    #[must_use]
    pub fn corners(&self, n: &[Vec3q; 3]) -> Corners {
        Corners {
            position: self.position,
            normal: self.normals(n),
            vertex: self.vertex,
        }
    }

    /// The edge midpoints of child `c` (0..4, as [`Piece::split`] orders
    /// them): samples of the estimate when given, else three lightings
    /// with the same bits.
    #[must_use]
    #[inline(never)]
    pub fn child_midpoints(
        &self,
        c: usize,
        n: &[Vec3q; 3],
        lighting: &Lighting,
        samples: Option<&Samples>,
    ) -> [Intensity; 3] {
        let corners = CHILDREN[c % 4];
        [0, 1, 2].map(|e| {
            let (a, b) = (corners[e], corners[(e + 1) % 3]);
            // The midpoint of nodes a and b, in the piece's own weights.
            let w = [0, 1, 2].map(|j| (OWN[a][j] + OWN[b][j]) / 2);
            match (samples, SAMPLES.iter().position(|s| *s == w)) {
                (Some(s), Some(i)) => s[i],
                _ => self.truth(n, lighting, w),
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::adaptive::bound::ErrorBound;
    use crate::adaptive::estimate::choose;
    use crate::point::SUBPIXEL_ONE;
    use crate::raster::{Cull, Setup};

    fn piece(p: [(i32, i32); 3]) -> Piece {
        Piece {
            position: GridTriangle::new(p.map(|(x, y)| SubpixelPoint::new(x, y))),
            weight: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            vertex: [Intensity::ZERO; 3],
            midpoint: [Intensity::ZERO; 3],
        }
    }

    /// How many of `pieces` cover each pixel of a 48 x 48 target.
    fn coverage(pieces: &[Piece]) -> [[u8; 48]; 48] {
        let mut n = [[0u8; 48]; 48];
        for p in pieces {
            let Ok(s) = Setup::new(&p.position, 48, 48, Cull::None) else {
                continue;
            };
            for y in 0..48 {
                if let Some((a, b)) = s.row_span(y) {
                    for x in a..=b {
                        n[y as usize][x as usize] += 1;
                    }
                }
            }
        }
        n
    }

    #[test]
    fn children_cover_exactly_the_parent_at_every_level() {
        let lighting = Lighting::new(
            Vec3q([0, 0, 1 << 28]),
            crate::light::ReflectionModel::Blinn,
            crate::light::Material::new(0.1, 0.5, 0.4, 20.0, [255; 3]).unwrap(),
        )
        .unwrap();
        let n = [Vec3q([0, 0, 1 << 28]); 3];
        let mut seed = 0x9e37_79b9u32;
        let mut next = |m: i32| (crate::num::xorshift::xorshift32(&mut seed) % m as u32) as i32;
        let mut tested = 0;
        for _ in 0..300 {
            // Corners anywhere on the 1/256 grid, some exactly on pixel
            // centres and on the row and column lines of the grid.
            let mut c = || {
                let v = next(44 * SUBPIXEL_ONE) + 2 * SUBPIXEL_ONE;
                if next(4) == 0 {
                    v & !(SUBPIXEL_ONE - 1) | (SUBPIXEL_ONE / 2)
                } else {
                    v
                }
            };
            let top = piece([(c(), c()), (c(), c()), (c(), c())]);
            if top.area_px() == 0 {
                continue;
            }
            let whole = coverage(&[top]);
            let mut level = [top; 64];
            let mut count = 1;
            for _ in 0..Grid::MAX_EXTRA_BITS {
                let mut next_level = [top; 64];
                let mut k = 0;
                for p in &level[..count] {
                    for child in p.split(&n, &lighting, None).unwrap() {
                        next_level[k] = child;
                        k += 1;
                    }
                }
                level = next_level;
                count = k;
                assert_eq!(coverage(&level[..count]), whole, "{top:?}");
            }
            tested += 1;
        }
        assert!(tested > 250);
    }

    #[test]
    fn a_child_inherits_the_parent_nodes_and_lights_the_new_ones() {
        let lighting = Lighting::new(
            Vec3q([0, 1 << 27, 1 << 28]),
            crate::light::ReflectionModel::Blinn,
            crate::light::Material::new(0.1, 0.5, 0.4, 20.0, [255; 3]).unwrap(),
        )
        .unwrap();
        let n = [
            Vec3q([1 << 27, 0, 1 << 28]),
            Vec3q([0, 1 << 27, 1 << 28]),
            Vec3q([0, 0, 1 << 28]),
        ]
        .map(|v| v.normalised().unwrap());
        let mut top = piece([(0, 0), (4096, 0), (0, 4096)]);
        top.vertex = n.map(|v| lighting.intensity(v));
        top.midpoint = [0, 1, 2].map(|k| lighting.midpoint_intensity(n[k], n[(k + 1) % 3]));
        let kids = top.split(&n, &lighting, None).unwrap();
        // Corner child 0 keeps vertex 0 and the midpoints of 01 and 20.
        assert_eq!(
            kids[0].vertex,
            [top.vertex[0], top.midpoint[0], top.midpoint[2]]
        );
        assert_eq!(kids[0].position.corners[1], SubpixelPoint::new(4096, 0));
        assert_eq!(kids[3].weight, [[1, 1, 0], [0, 1, 1], [1, 0, 1]]);
        // Its midpoint on edge 01 is the quarter point of the parent's edge.
        assert_eq!(kids[0].midpoint[0], top.truth(&n, &lighting, [9, 3, 0]));
        // The estimate's samples are those midpoints: splitting with them
        // lights nothing and gives the same children.
        let candidate = Candidate {
            area_px: 128,
            // Bounded, but by nothing the samples can meet: they are
            // taken, and none proves a surface.
            regularity: Regularity::Bounded(ErrorBound {
                gouraud: i64::MAX,
                quadric: i64::MAX,
                children: 0,
            }),
            allowance: 1,
            ..top.candidate(&n, &lighting, Intensity::ZERO, true)
        };
        let estimate = choose(&candidate, || top.midpoint, |w| top.truth(&n, &lighting, w));
        assert_eq!(
            top.split(&n, &lighting, Some(&estimate.samples)),
            Some(kids)
        );
        // The middle child shares its edge midpoints with the corners.
        assert_eq!(kids[3].midpoint[2], kids[0].midpoint[1]);
        assert_eq!(kids[3].midpoint[0], kids[1].midpoint[2]);
        assert_eq!(kids[3].midpoint[1], kids[2].midpoint[0]);
        assert_eq!(top.area_px(), 128);
        assert_eq!(kids.map(|k| k.area_px()), [32; 4]);
    }
}
