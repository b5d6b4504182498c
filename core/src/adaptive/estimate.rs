//! The estimate: which surface a triangle (or a piece of one) needs to
//! stay within the budget, from the true lighting sampled at 13 points.
//!
//! The 13 points are the centroid, the three points with one barycentric
//! weight 1/2, the three at (2/3, 1/6, 1/6), and the six edge points at
//! 1/4 and 3/4. There the six-node quadric has closed forms in the nodes
//! with small integer weights, e.g. at `w = (1/2, 1/4, 1/4)`:
//! `I = (I01 + I20) / 2 + I12 / 4 - (I1 + I2) / 8`; Gouraud's value is the
//! weighted mean of the vertices.
//!
//! The decision, with `e_g` and `e_q` the largest sampled errors of Gouraud
//! and the quadric, `b` the budget and `a = (b - 1/2) / 2` the acceptance
//! ([`acceptance`]: the output's rounding takes 1/2 LSB of the budget, and
//! half of the rest is kept for what falls between the samples):
//! - Gouraud when `e_g <= a` (the curvature changes no output LSB that
//!   the budget cares about; cheapest per pixel and at setup);
//! - the quadric when `e_q <= a`;
//! - a split at the edge midpoints when neither holds, the piece covers at
//!   least [`SPLIT_MIN_PX`] pixels and the depth allows it: four children
//!   whose corners are lit already;
//! - per-pixel Phong otherwise (a highlight or a terminator that no
//!   quadric follows on a piece too small to be worth splitting).
//!
//! A piece smaller than [`ESTIMATE_MIN_PX`] pixels is not sampled: its
//! per-pixel Phong costs fewer lightings than the 13 samples would. It
//! takes Gouraud when the fit's own numbers prove the quadric within
//! `a` of the plane everywhere (`|Q - G| = |2 sum M_ij w_i w_j| <=
//! 2 max |M_ij| / 3` with `M_ij = 2 I_ij - I_i - I_j`, the midpoint
//! deviations of [`crate::quadric`]) and Phong otherwise.
//!
//! The margin leaves room for what the samples cannot see; the estimate
//! is a heuristic, not a bound, and the report and the stress tests
//! measure how well it holds.

use super::choice::Choice;
use crate::intensity::Intensity;

/// What the estimate decided for a triangle or a piece of one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decision {
    /// One surface suffices.
    Surface(Choice),
    /// None does, and the piece is large: split it at the edge midpoints.
    Split,
}

/// Pieces below this many pixels are not sampled: 13 sampled lightings
/// and a six-node fit cost about what per-pixel Phong spends on this many
/// pixels (on the host, about 100 instructions per Phong pixel; the
/// sweep is in `docs/measurements.md`).
pub const ESTIMATE_MIN_PX: i64 = 24;

/// Pieces below this many pixels go to Phong rather than split: a split
/// lights no new node (they are samples already) but samples four
/// children once per frame (4 x 13 lightings) and sets up four surfaces
/// in every strip it touches. Measured (`docs/measurements.md`,
/// "Adaptive shading"): 512
/// splits where it pays on the host's 16-row strips and leaves the M0's
/// 2-row strips, where it does not, unsplit.
pub const SPLIT_MIN_PX: i64 = 512;

/// Barycentric sample points, in 1/12 (so every weight is a whole number):
/// the centroid, the three points with one weight 1/2, the three at
/// (2/3, 1/6, 1/6), the six edge points at 1/4 and 3/4.
pub const SAMPLES: [[i64; 3]; 13] = [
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

/// The sample weights' denominator.
pub const SAMPLE_DENOMINATOR: i64 = 12;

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

/// What a piece offers the choice.
#[derive(Clone, Copy, Debug)]
pub struct Candidate {
    /// Its vertex intensities.
    pub vertex: [Intensity; 3],
    /// Its edge midpoint intensities (edges 01, 12, 20).
    pub midpoint: [Intensity; 3],
    /// Its area in whole pixels (rounded down).
    pub area_px: i64,
    /// Whether a split is still allowed (the depth bound).
    pub may_split: bool,
}

/// The fit's own bound on how far the quadric strays from the plane
/// through the vertices: `2 max |M_ij| / 3`, raw Q16.16, rounded up.
fn curvature_bound(c: &Candidate) -> i64 {
    let m = (0..3)
        .map(|k| {
            let (a, b) = (c.vertex[k].to_bits(), c.vertex[(k + 1) % 3].to_bits());
            (2 * i64::from(c.midpoint[k].to_bits()) - i64::from(a) - i64::from(b)).abs()
        })
        .max()
        .unwrap_or(0);
    (2 * m + 2) / 3
}

/// The largest sampled error a surface may show, raw Q16.16: half of
/// what the budget leaves after the output's own rounding (1/2 LSB), the
/// other half kept for what falls between the samples.
#[must_use]
pub const fn acceptance(budget: Intensity) -> i64 {
    let rest = budget.to_bits() as i64 - (1 << 15);
    if rest > 0 {
        rest / 2
    } else {
        0
    }
}

/// The decision and the lightings it sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Estimate {
    /// What the piece gets.
    pub decision: Decision,
    /// The true lighting at each of the sample points (zero where a small
    /// piece was not sampled). The six edge points at 1/4 and 3/4 and the
    /// three points with one weight 1/2 are exactly the edge midpoints of
    /// the four children of a split, so a split lights nothing new.
    pub samples: [Intensity; 13],
}

/// Chooses the surface of a piece for the error `budget`; `truth(w)` is
/// the true lighting at the piece's barycentric `w / 12`.
#[must_use]
#[inline(never)]
pub fn choose(c: &Candidate, budget: Intensity, truth: impl Fn([i64; 3]) -> Intensity) -> Estimate {
    let accept = acceptance(budget);
    let mut samples = [Intensity::ZERO; 13];
    if c.area_px < ESTIMATE_MIN_PX {
        let choice = if curvature_bound(c) <= accept {
            Choice::Gouraud
        } else {
            Choice::Phong
        };
        return Estimate {
            decision: Decision::Surface(choice),
            samples,
        };
    }
    let (mut e_g, mut e_q) = (0i64, 0i64);
    for (w, slot) in SAMPLES.into_iter().zip(&mut samples) {
        *slot = truth(w);
        let t = i64::from(slot.to_bits());
        e_g = e_g.max((t - linear_at(&c.vertex, w)).abs());
        e_q = e_q.max((t - quadric_at(&c.vertex, &c.midpoint, w)).abs());
    }
    let decision = if e_g <= accept {
        Decision::Surface(Choice::Gouraud)
    } else if e_q <= accept {
        Decision::Surface(Choice::Quadric)
    } else if c.may_split && c.area_px >= SPLIT_MIN_PX {
        Decision::Split
    } else {
        Decision::Surface(Choice::Phong)
    };
    Estimate { decision, samples }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::adaptive::split::blend;
    use crate::light::{Lighting, Material, ReflectionModel};
    use crate::vector::{Vec3q, VEC_ONE};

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

    #[test]
    fn the_curvature_bound_holds_at_every_sample() {
        let l = |x: i16| Intensity::from_lsb(x);
        let c = Candidate {
            vertex: [l(8), l(16), l(32)],
            midpoint: [l(40), l(14), l(24)],
            area_px: 100,
            may_split: false,
        };
        let bound = curvature_bound(&c);
        for w in SAMPLES {
            let gap = (quadric_at(&c.vertex, &c.midpoint, w) - linear_at(&c.vertex, w)).abs();
            assert!(gap <= bound, "{w:?}: {gap} > {bound}");
        }
        // The centroid of equal deviations reaches the bound.
        let even = Candidate {
            midpoint: [l(20), l(20), l(20)],
            vertex: [l(10); 3],
            ..c
        };
        let centre = quadric_at(&even.vertex, &even.midpoint, [4, 4, 4])
            - linear_at(&even.vertex, [4, 4, 4]);
        assert!((curvature_bound(&even) - centre).abs() <= 1);
    }

    #[test]
    fn a_highlight_splits_when_large_and_goes_to_phong_when_small() {
        let lighting = Lighting::new(
            Vec3q([0, 0, VEC_ONE]),
            ReflectionModel::Blinn,
            Material::new(0.1, 0.5, 0.5, 100.0, [255; 3]).unwrap(),
        )
        .unwrap();
        // Normals tilted away from the light: the highlight sits in the
        // middle, where no vertex or midpoint sees it.
        let t = VEC_ONE / 3;
        let n = [[t, 0, VEC_ONE], [-t, t, VEC_ONE], [-t, -t, VEC_ONE]]
            .map(|c| Vec3q(c).normalised().unwrap());
        let lit = |w: [i64; 3], s: u32| lighting.intensity(blend(&n, w, s));
        let c = Candidate {
            vertex: [0, 1, 2].map(|k| lit([0, 1, 2].map(|j| i64::from(j == k)), 0)),
            midpoint: [[1, 1, 0], [0, 1, 1], [1, 0, 1]].map(|w| lit(w, 1)),
            area_px: 10_000,
            may_split: true,
        };
        let truth = |w| lit(w, 4);
        let budget = Intensity::from_lsb(1);
        let chosen = |c: &Candidate, b| choose(c, b, truth).decision;
        assert_eq!(chosen(&c, budget), Decision::Split);
        let deep = Candidate {
            may_split: false,
            ..c
        };
        let phong = Decision::Surface(Choice::Phong);
        assert_eq!(chosen(&deep, budget), phong);
        let small = Candidate { area_px: 20, ..c };
        assert_eq!(chosen(&small, budget), phong);
        // A generous budget takes the quadric or the plane.
        assert_ne!(chosen(&c, Intensity::from_lsb(1000)), Decision::Split);
    }
}
