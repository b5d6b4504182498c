//! Subdivision at the edge midpoints: adaptive shading's step between the
//! quadric and per-pixel Phong.
//!
//! A triangle whose quadric misses the budget is cut into four at its
//! edge midpoints: three corner children and the middle one, all wound
//! like the parent. The midpoints are already lit (they are the parent's
//! nodes), so each child has its three corners for free; its own three
//! edge midpoints are points the parent's estimate sampled already (the
//! edge points at 1/4 and 3/4 and the points with one weight 1/2), so a
//! split lights nothing new. Each child is then chosen for (Gouraud,
//! quadric or Phong; [`MAX_LEVEL`] is one split deep) and the whole plan
//! is kept in one byte per triangle across strips. No heap.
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

use crate::adaptive::{blend, choose, mix, Candidate, Choice, SAMPLES, SAMPLE_DENOMINATOR};
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::point::{SubpixelPoint, SUBPIXEL_BITS};
use crate::quadric::Plane;
use crate::raster::{Cull, Reject, Setup, MAX_FINE_BITS};
use crate::scene::TriangleNodes;
use crate::shade::{depth_plane, Corners, ShadedTriangle, ShadingMode};
use crate::vector::Vec3q;
use core::cell::Cell;

/// Deepest split the adaptive mode makes: one, so a triangle's whole plan
/// (its surface, or four children's) fits the byte that keeps it across
/// strips. [`Piece::split`] itself works to [`MAX_FINE_BITS`] levels.
pub const MAX_LEVEL: u32 = 1;

const _: () = assert!(MAX_LEVEL <= MAX_FINE_BITS);

/// The children as corners of the six nodes (vertices 0, 1, 2, then the
/// midpoints of edges 01, 12, 20): three corners, then the middle.
const CHILDREN: [[usize; 3]; 4] = [[0, 3, 5], [3, 1, 4], [5, 4, 2], [3, 4, 5]];

/// The nodes' ends: vertex `k` is `(k, k)`, midpoint `01` is `(0, 1)`.
const ENDS: [[usize; 2]; 6] = [[0, 0], [1, 1], [2, 2], [0, 1], [1, 2], [2, 0]];

/// The six nodes in the piece's own barycentric weights, in 1/12 (the
/// unit of [`SAMPLES`]).
const OWN: [[i64; 3]; 6] = [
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
    /// Corners in `1 / (256 * 2^level)` px.
    pub position: [SubpixelPoint; 3],
    /// Splits so far.
    pub level: u32,
    /// Each corner's barycentric weights in the whole triangle, in units of
    /// `2^-level` (each row sums to `2^level`, at most 2^[`MAX_LEVEL`]).
    pub weight: [[u8; 3]; 3],
    /// Corner intensities.
    pub vertex: [Intensity; 3],
    /// Edge midpoint intensities (edges 01, 12, 20).
    pub midpoint: [Intensity; 3],
}

impl Piece {
    /// The whole triangle as the root piece.
    pub(crate) fn whole(c: &Corners, midpoint: [Intensity; 3]) -> Piece {
        Piece {
            position: c.position,
            level: 0,
            weight: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            vertex: c.vertex,
            midpoint,
        }
    }

    /// The piece's area in whole pixels, rounded down.
    #[must_use]
    pub fn area_px(&self) -> i64 {
        let p = self.position.map(|p| (i64::from(p.x), i64::from(p.y)));
        let area2 = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0);
        area2.abs() >> (2 * (SUBPIXEL_BITS + self.level) + 1)
    }

    /// The pixel rows the piece can reach (a superset).
    #[must_use]
    pub fn rows(&self) -> (i32, i32) {
        let bits = SUBPIXEL_BITS + self.level;
        let half = 1 << (bits - 1);
        let ys = self.position.map(|p| p.y);
        (
            (ys[0].min(ys[1]).min(ys[2]) - half) >> bits,
            (ys[0].max(ys[1]).max(ys[2]) + half) >> bits,
        )
    }

    /// What the choice needs to know.
    pub(crate) fn candidate(&self, may_split: bool) -> Candidate {
        Candidate {
            vertex: self.vertex,
            midpoint: self.midpoint,
            area_px: self.area_px(),
            may_split: may_split && self.level < MAX_LEVEL,
        }
    }

    /// The corners' normals interpolated from the whole triangle's, not
    /// normalised: planes through them are the whole's normal planes, so a
    /// Phong piece shades exactly like per-pixel Phong on the whole.
    #[must_use]
    pub fn normals(&self, n: &[Vec3q; 3]) -> [Vec3q; 3] {
        self.weight.map(|w| mix(n, w.map(i64::from), self.level))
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
        debug_assert_eq!(top.iter().sum::<i64>(), SAMPLE_DENOMINATOR << self.level);
        lighting.intensity(blend(n, top, self.level + 4))
    }

    /// The four children. Their new edge midpoints are nine of the
    /// estimate's `samples` (see [`crate::adaptive::Estimate`]); `None`
    /// lights them instead (twelve lightings, the inner three twice).
    #[must_use]
    pub fn split(
        &self,
        n: &[Vec3q; 3],
        lighting: &Lighting,
        samples: Option<&[Intensity; 13]>,
    ) -> [Piece; 4] {
        let mut kids = self.split_corners();
        for (c, kid) in kids.iter_mut().enumerate() {
            kid.midpoint = self.child_midpoints(c, n, lighting, samples);
        }
        kids
    }

    /// The four children with their corners only: their midpoints are
    /// zero until [`Piece::child_midpoints`] fills them (only a quadric
    /// child needs them).
    #[must_use]
    pub fn split_corners(&self) -> [Piece; 4] {
        let node = |k: usize| {
            let [a, b] = ENDS[k];
            let (pa, pb) = (self.position[a], self.position[b]);
            // Both rows sum to 2^level < 2^MAX_FINE_BITS: no overflow.
            let w = [0, 1, 2].map(|j| self.weight[a][j] + self.weight[b][j]);
            let i = if a == b {
                self.vertex[a]
            } else {
                self.midpoint[a]
            };
            (SubpixelPoint::new(pa.x + pb.x, pa.y + pb.y), w, i)
        };
        let nodes = [0, 1, 2, 3, 4, 5].map(node);
        CHILDREN.map(|c| Piece {
            position: c.map(|k| nodes[k].0),
            level: self.level + 1,
            weight: c.map(|k| nodes[k].1),
            vertex: c.map(|k| nodes[k].2),
            midpoint: [Intensity::ZERO; 3],
        })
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
        samples: Option<&[Intensity; 13]>,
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

/// Shades one triangle in `mode`, handing every surface to `draw`: the
/// whole triangle in every mode but adaptive, which may hand four pieces
/// that together cover exactly the triangle's pixels. Only pieces that
/// reach rows `rows.0 ..= rows.1` are set up and handed; which surface a
/// piece gets does not depend on `rows`, so strips of any height give the
/// same bits. `kept` holds the triangle's adaptive plan across calls (0:
/// not made yet), so later strips skip the estimates. Returns the splits
/// made (0 or 1).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
#[allow(clippy::too_many_arguments)]
pub fn shade_triangle(
    nodes: &TriangleNodes,
    midpoints: impl FnOnce() -> [Intensity; 3],
    lighting: &Lighting,
    mode: ShadingMode,
    size: (u32, u32),
    cull: Cull,
    rows: (i32, i32),
    kept: Option<&Cell<u8>>,
    mut draw: impl FnMut(&ShadedTriangle),
) -> Result<u32, Reject> {
    let ShadingMode::Adaptive { budget } = mode else {
        draw(&ShadedTriangle::new(
            nodes, midpoints, lighting, mode, size, cull,
        )?);
        return Ok(0);
    };
    let window = Window { size, cull, rows };
    shade_adaptive(
        nodes,
        midpoints(),
        lighting,
        budget,
        window,
        kept,
        &mut draw,
    )
}

/// Where a triangle is drawn.
#[derive(Clone, Copy)]
struct Window {
    size: (u32, u32),
    cull: Cull,
    rows: (i32, i32),
}

/// A whole triangle's decision: one surface, or a split and the surface
/// of each child.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Plan {
    Whole(Choice),
    Split([Choice; 4]),
}

/// The surfaces a leaf can get, by their code.
const LEAF: [Choice; 3] = [Choice::Gouraud, Choice::Quadric, Choice::Phong];

fn leaf_code(c: Choice) -> u8 {
    match c {
        Choice::Gouraud => 0,
        Choice::Quadric => 1,
        Choice::Phong | Choice::Split => 2,
    }
}

impl Plan {
    /// One byte: 0 is "not decided"; `1 + c` the whole gets `LEAF[c]`;
    /// `4 + sum c_i 3^i` a split whose child `i` gets `LEAF[c_i]` (at most
    /// 84).
    fn encode(self) -> u8 {
        match self {
            Plan::Whole(c) => 1 + leaf_code(c),
            Plan::Split(c) => 4 + c.iter().rev().fold(0, |acc, &x| 3 * acc + leaf_code(x)),
        }
    }

    fn decode(byte: u8) -> Option<Plan> {
        match byte {
            0 => None,
            1..=3 => Some(Plan::Whole(LEAF[usize::from(byte - 1)])),
            4..=84 => {
                let mut code = byte - 4;
                Some(Plan::Split([0; 4].map(|_| {
                    let c = LEAF[usize::from(code % 3)];
                    code /= 3;
                    c
                })))
            }
            _ => None,
        }
    }
}

/// The adaptive path of [`shade_triangle`], out of line so that its
/// frame is paid for only here (the M0's 16 KiB count). The whole
/// triangle's plan is made once (and kept in `kept` when given); each
/// strip then sets up only the surfaces it needs.
#[inline(never)]
fn shade_adaptive(
    nodes: &TriangleNodes,
    midpoints: [Intensity; 3],
    lighting: &Lighting,
    budget: Intensity,
    Window { size, cull, rows }: Window,
    kept: Option<&Cell<u8>>,
    draw: &mut dyn FnMut(&ShadedTriangle),
) -> Result<u32, Reject> {
    // The whole triangle's setup decides culling and rejection, and its
    // depth plane serves every piece.
    let origin =
        Setup::new(&nodes.position, size.0, size.1, cull).map(|r| (r.x_first, r.y_first))?;
    let depth = (depth_plane(nodes, origin), origin);
    let normal = &nodes.normal;
    let root = Piece::whole(
        &Corners {
            position: nodes.position,
            fine: 0,
            normal: nodes.normal,
            vertex: nodes.vertex,
        },
        midpoints,
    );
    let choose_for =
        |p: &Piece| choose(&p.candidate(true), budget, |w| p.truth(normal, lighting, w));
    // A plan made now keeps the root's samples: its children's nodes.
    let mut children = None;
    let plan = match kept.and_then(|k| Plan::decode(k.get())) {
        Some(plan) => plan,
        None => {
            let estimate = choose_for(&root);
            let plan = match estimate.choice {
                Choice::Split => {
                    let kids = root.split(normal, lighting, Some(&estimate.samples));
                    children = Some(kids);
                    // Every child is chosen for now, so the plan is whole
                    // whichever strip asked first.
                    Plan::Split(kids.map(|k| choose_for(&k).choice))
                }
                c => Plan::Whole(c),
            };
            if let Some(k) = kept {
                k.set(plan.encode());
            }
            plan
        }
    };
    match plan {
        Plan::Whole(c) => {
            emit(&root, normal, c, depth, lighting, size, draw);
            Ok(0)
        }
        Plan::Split(choices) => {
            // A kept plan lights only what this strip's quadric children
            // need: three midpoints each.
            let fresh = children.is_some();
            let kids = children.unwrap_or_else(|| root.split_corners());
            for (i, (mut kid, c)) in kids.into_iter().zip(choices).enumerate() {
                let (lo, hi) = kid.rows();
                if hi < rows.0 || lo > rows.1 {
                    continue;
                }
                if !fresh && c == Choice::Quadric {
                    kid.midpoint = root.child_midpoints(i, normal, lighting, None);
                }
                emit(&kid, normal, c, depth, lighting, size, draw);
            }
            Ok(1)
        }
    }
}

/// Sets up one leaf and draws it, if it has pixels in the target. Out of
/// line, so the walk's frame does not hold a [`ShadedTriangle`] (the M0's
/// 16 KiB count).
#[inline(never)]
fn emit(
    piece: &Piece,
    normal: &[Vec3q; 3],
    choice: Choice,
    depth: (Plane, (i32, i32)),
    lighting: &Lighting,
    size: (u32, u32),
    draw: &mut dyn FnMut(&ShadedTriangle),
) {
    if let Ok(s) = ShadedTriangle::piece(piece, normal, choice, depth, lighting, size) {
        draw(&s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::SUBPIXEL_ONE;

    fn piece(p: [(i32, i32); 3]) -> Piece {
        Piece {
            position: p.map(|(x, y)| SubpixelPoint::new(x, y)),
            level: 0,
            weight: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            vertex: [Intensity::ZERO; 3],
            midpoint: [Intensity::ZERO; 3],
        }
    }

    /// How many of `pieces` cover each pixel of a 48 x 48 target.
    fn coverage(pieces: &[Piece]) -> [[u8; 48]; 48] {
        let mut n = [[0u8; 48]; 48];
        for p in pieces {
            let Ok(s) = Setup::new_fine(&p.position, p.level, 48, 48, Cull::None) else {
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
        let mut next = |m: i32| {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed % m as u32) as i32
        };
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
            for _ in 0..MAX_FINE_BITS {
                let mut next_level = [top; 64];
                let mut k = 0;
                for p in &level[..count] {
                    for child in p.split(&n, &lighting, None) {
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
    fn every_plan_survives_its_byte() {
        assert_eq!(Plan::decode(0), None);
        for a in LEAF {
            assert_eq!(Plan::decode(Plan::Whole(a).encode()), Some(Plan::Whole(a)));
            for b in LEAF {
                for c in LEAF {
                    let p = Plan::Split([a, b, c, a]);
                    assert_eq!(Plan::decode(p.encode()), Some(p));
                    let p = Plan::Split([c, a, b, b]);
                    assert_eq!(Plan::decode(p.encode()), Some(p));
                }
            }
        }
        assert_eq!(Plan::Split([Choice::Phong; 4]).encode(), 84);
        assert_eq!(Plan::decode(85), None);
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
        let kids = top.split(&n, &lighting, None);
        // Corner child 0 keeps vertex 0 and the midpoints of 01 and 20.
        assert_eq!(
            kids[0].vertex,
            [top.vertex[0], top.midpoint[0], top.midpoint[2]]
        );
        assert_eq!(kids[0].position[1], SubpixelPoint::new(4096, 0));
        assert_eq!(kids[3].weight, [[1, 1, 0], [0, 1, 1], [1, 0, 1]]);
        // Its midpoint on edge 01 is the quarter point of the parent's edge.
        assert_eq!(kids[0].midpoint[0], top.truth(&n, &lighting, [9, 3, 0]));
        // The estimate's samples are those midpoints: splitting with them
        // lights nothing and gives the same children.
        let candidate = Candidate {
            area_px: 128,
            ..top.candidate(true)
        };
        let estimate = choose(&candidate, Intensity::ZERO, |w| top.truth(&n, &lighting, w));
        assert_eq!(top.split(&n, &lighting, Some(&estimate.samples)), kids);
        // The middle child shares its edge midpoints with the corners.
        assert_eq!(kids[3].midpoint[2], kids[0].midpoint[1]);
        assert_eq!(kids[3].midpoint[0], kids[1].midpoint[2]);
        assert_eq!(kids[3].midpoint[1], kids[2].midpoint[0]);
        assert_eq!(top.area_px(), 128);
        assert_eq!(kids.map(|k| k.area_px()), [32; 4]);
    }
}
