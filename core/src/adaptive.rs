//! Adaptive shading: per triangle, the cheapest surface that stays within
//! an error budget of per-pixel Phong, judged from what the setup already
//! has plus four extra lightings.
//!
//! The estimate samples the true lighting (normal interpolated like Phong,
//! normalised, formula (1)) at four interior points: the centroid and the
//! three points where one barycentric weight is 1/2 and the others 1/4.
//! There the six-node quadric has closed forms in the nodes that need only
//! adds and shifts, e.g. at `w = (1/2, 1/4, 1/4)`:
//! `I = (I01 + I20) / 2 + I12 / 4 - (I1 + I2) / 8`; the centroid gives
//! `I = 4 (I01 + I12 + I20) / 9 - (I0 + I1 + I2) / 9`.
//! Gouraud's value there is the weighted mean of the vertices.
//!
//! The choice, with `e_g` and `e_q` the largest sampled errors of Gouraud
//! and the quadric and `b` the budget:
//! - Gouraud when `e_g <= b / 2` (the curvature changes no output LSB that
//!   the budget cares about; cheapest per pixel and at setup);
//! - the quadric when `e_q <= b / 2`;
//! - per-pixel Phong otherwise (a highlight or a terminator that no
//!   quadric follows). Subdividing at the edge midpoints is the better
//!   middle step and is not built yet.
//!
//! The half budget leaves room for what four samples cannot see; it is a
//! heuristic, not a bound, and the report measures how well it holds.

use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::scene::TriangleNodes;
use crate::vector::Vec3q;

/// What the estimate chose for a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Choice {
    /// Linear interpolation suffices.
    Gouraud,
    /// The six-node quadric suffices.
    Quadric,
    /// Neither: per-pixel Phong.
    Phong,
}

/// Barycentric sample points, in 1/12 (so every weight is a whole number):
/// the centroid, the three points with one weight 1/2, the three near the
/// vertices (2/3, 1/6, 1/6), and the six edge points at 1/4 and 3/4.
const SAMPLES: [[i64; 3]; 13] = [
    [4, 4, 4],
    [6, 3, 3],
    [3, 6, 3],
    [3, 3, 6],
    [8, 2, 2],
    [2, 8, 2],
    [2, 2, 8],
    [9, 3, 0],
    [3, 9, 0],
    [0, 9, 3],
    [0, 3, 9],
    [3, 0, 9],
    [9, 0, 3],
];

/// The quadric (P2) value at barycentric `w / 12` from the six nodes, raw
/// Q16.16: `sum I_i w_i (2 w_i - 1) + 4 sum I_ij w_i w_j`, exact in `i64`
/// and divided once (by 144), rounded down.
fn quadric_at(v: &[Intensity; 3], m: &[Intensity; 3], w: [i64; 3]) -> i64 {
    let i = |x: Intensity| i64::from(x.to_bits());
    let mut num = 0i64;
    for k in 0..3 {
        num += i(v[k]) * w[k] * (2 * w[k] - 12);
        num += 4 * i(m[k]) * w[k] * w[(k + 1) % 3];
    }
    num.div_euclid(144)
}

/// Gouraud's value at barycentric `w / 12`.
fn linear_at(v: &[Intensity; 3], w: [i64; 3]) -> i64 {
    (0..3)
        .map(|k| i64::from(v[k].to_bits()) * w[k])
        .sum::<i64>()
        .div_euclid(12)
}

/// The true lighting at barycentric `w / 12`: the normal interpolated,
/// normalised and lit.
fn phong_at(n: &[Vec3q; 3], lighting: &Lighting, w: [i64; 3]) -> i64 {
    let c = |axis: usize| ((0..3).map(|k| i64::from(n[k].0[axis]) * w[k]).sum::<i64>() / 12) as i32;
    let normal = Vec3q([c(0), c(1), c(2)])
        .normalised()
        .unwrap_or(Vec3q::ZERO);
    i64::from(lighting.intensity(normal).to_bits())
}

/// Chooses the surface of a triangle for the error `budget`.
#[must_use]
pub fn choose(
    nodes: &TriangleNodes,
    midpoints: &[Intensity; 3],
    lighting: &Lighting,
    budget: Intensity,
) -> Choice {
    let half = i64::from(budget.to_bits()) / 2;
    let (mut e_g, mut e_q) = (0i64, 0i64);
    for w in SAMPLES {
        let truth = phong_at(&nodes.normal, lighting, w);
        e_g = e_g.max((truth - linear_at(&nodes.vertex, w)).abs());
        e_q = e_q.max((truth - quadric_at(&nodes.vertex, midpoints, w)).abs());
    }
    if e_g <= half {
        Choice::Gouraud
    } else if e_q <= half {
        Choice::Quadric
    } else {
        Choice::Phong
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_closed_forms_match_the_formula() {
        let l = |x: i16| Intensity::from_lsb(x);
        let (v, m) = ([l(8), l(16), l(32)], [l(40), l(64), l(24)]);
        // w = (1/2, 1/4, 1/4): (I01 + I20)/2 + I12/4 - (I1 + I2)/8.
        let want = ((40 + 24) * 8 + 64 * 4 - (16 + 32) * 2) << 16 >> 4;
        assert_eq!(quadric_at(&v, &m, [6, 3, 3]), i64::from(want));
        // Centroid: 4 (I01 + I12 + I20)/9 - (I0 + I1 + I2)/9.
        let want = ((4 * (40 + 64 + 24) - (8 + 16 + 32)) << 16) / 9;
        assert_eq!(quadric_at(&v, &m, [4, 4, 4]), i64::from(want));
        assert_eq!(linear_at(&v, [4, 4, 4]), i64::from((56 << 16) / 3));
    }
}
