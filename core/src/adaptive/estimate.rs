//! The decision: which surface a triangle (or a piece of one) needs to
//! stay within the budget.
//!
//! A piece under [`DECIDE_MIN_PX`] pixels takes per-pixel Phong without a
//! decision: no decision there can pay for itself.
//!
//! Otherwise first the proven bound of [`super::bound`], from the corner normals
//! alone (no lighting): with `a` the [`allowance`](super::bound::allowance)
//! of the budget,
//! - Gouraud when the plane's bound is within `a`;
//! - the quadric when its bound is (at every size: a small curved
//!   triangle gets the paper's surface).
//!
//! Where the lighting has a kink the corners reveal (a terminator inside,
//! or a highlight's edge on an exponent under 3), or is smooth but
//! without a bound (the Phong reflection model, normals spread wide), no
//! sample is trusted: the piece splits when it covers at least
//! [`SPLIT_MIN_PX`] pixels, and takes Phong otherwise. Where the bound
//! holds but does not settle the piece, the true lighting is sampled at
//! nine points, the three with one weight 1/2 and the six edge points at
//! 1/4 and 3/4. There the six-node quadric has closed forms in the nodes with small
//! integer weights, e.g. at `w = (1/2, 1/4, 1/4)`: `I = (I01 + I20) / 2 +
//! I12 / 4 - (I1 + I2) / 8`; Gouraud's value is the weighted mean of the
//! vertices.
//!
//! **Samples with a proven margin.** The samples at one weight 1/2 and
//! the edge points, with the vertices and the edge midpoints, are the six
//! nodes of each of the piece's four children (a split at the edge
//! midpoints). On a child, a surface's error `E = F - S` (`F` the
//! lighting, `S` the plane or the quadric, both at most quadratic) is
//! its own six-node interpolant `P E` plus `E - P E = F - P F`: the
//! quadric's error over that child, which the bound gives
//! ([`super::bound::ErrorBound::children`]). `|P E|` is at most the
//! P2 Lebesgue constant `5/3` (at the centroid) times the largest `|E|`
//! at the nodes. So with `e` the largest sampled error (for the plane
//! also at the edge midpoints, where the quadric's is zero), each sample
//! within [`sample_slack`] of the exact lighting, and `a` the allowance, a
//! surface is proven when `5/3 (e + slack) + children <= a`: Gouraud
//! first, then the quadric; otherwise a split when the piece covers at
//! least [`SPLIT_MIN_PX`] pixels (its children's normals spread half as
//! much, so their bounds are a quarter and an eighth), per-pixel Phong
//! otherwise. Where `children` alone passes `a`, no sample can prove
//! anything: no sample is taken, and the piece splits only where a
//! descendant may still be proven (`children` within `8^(k - 1) a`, `k`
//! the splits still allowed below it). A piece under [`ESTIMATE_MIN_PX`]
//! pixels is not sampled (its per-pixel Phong costs fewer lightings
//! than the samples): Phong.
//!
//! The midpoints are asked for only when a sampled piece needs the
//! quadric's closed forms; the bound needs none.

use super::bound::Regularity;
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

/// Pieces below this many pixels take per-pixel Phong undecided: no bound
/// is computed. Deciding pays only where what it proves saves more than
/// the bound costs: `share proven x area x (phong - gouraud)` instructions
/// against the bound's. Measured (instructions; the bound without the
/// children's, which a piece too small to sample never computes, from the
/// firmware part `adaptive::bound::regularity`; the surfaces from the
/// spans phase per pixel of the bunny's Phong and Gouraud frames):
///
/// | core | the bound | Phong per px | Gouraud per px | break-even px, all proven |
/// |---|---:|---:|---:|---:|
/// | Cortex-M0 (ARMv6-M code) | 6,754 | 1,363 | 199 | 5.8 |
/// | Cortex-M4F | 3,327 | 447 | 145 | 11.0 |
///
/// and the share the bound proves by size (`quadshade-harness
/// bound-tightness --scene S --size 240x240`, triangles proven of those
/// visible, their mean size):
///
/// | pixels | icosphere-3 | torus | bunny |
/// |---|---:|---:|---:|
/// | 8 to 15 | 63 of 77, 11.4 px | 142 of 280, 10.1 px | 177 of 600, 10.9 px |
/// | 16 to 23 | 53 of 59, 19.7 px | 36 of 46, 19.3 px | 20 of 243, 18.7 px |
///
/// From 8 to 15 px the M4F loses on every scene (at best `0.82 x 11.4 x
/// 302 = 2,820` against 3,327) and M0 code gains on icosphere-3 alone
/// (10,900 against 6,754; the torus 5,960, the bunny 3,740); from 16 px
/// both gain wherever most triangles are proven. One threshold for every
/// core, so that every core draws the same bits.
pub const DECIDE_MIN_PX: i64 = 16;

/// Pieces below this many pixels are not sampled: nine sampled
/// lightings, the midpoints' three and the closed forms cost about what
/// per-pixel Phong spends on 12 to 16 pixels, and they may prove
/// nothing; sampling starts at about twice that.
pub const ESTIMATE_MIN_PX: i64 = 24;

/// Pieces below this many pixels go to Phong rather than split: a split
/// sets up four surfaces where one would do, about the cost of per-pixel
/// Phong over this many pixels.
pub const SPLIT_MIN_PX: i64 = 256;

/// Barycentric sample points, in 1/12 (so every weight is a whole number):
/// the three points with one weight 1/2 and the six edge points at 1/4
/// and 3/4. With the vertices and the edge midpoints they are the six
/// nodes of each of the piece's four children.
pub const SAMPLES: [[i64; 3]; SAMPLE_COUNT] = [
    [6, 3, 3],
    [3, 6, 3],
    [3, 3, 6],
    [9, 3, 0],
    [3, 9, 0],
    [0, 9, 3],
    [0, 3, 9],
    [3, 0, 9],
    [9, 0, 3],
];

/// How many samples a sampled piece takes.
pub const SAMPLE_COUNT: usize = 9;

/// The true lighting at each of the [`SAMPLES`].
pub type Samples = [Intensity; SAMPLE_COUNT];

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
    /// How regular its lighting is, and the proven bound where one holds.
    pub regularity: Regularity,
    /// What the budget leaves the surface over this piece, raw
    /// ([`super::bound::allowance`]).
    pub allowance: i64,
    /// Its area in whole pixels (rounded down).
    pub area_px: i64,
    /// How many levels of splits are still allowed below it (the depth
    /// bound): 0 when it may not split.
    pub splits_left: u32,
    /// How far a sampled error may be from the exact one, raw
    /// ([`sample_slack`]).
    pub slack: i64,
}

/// How a decision was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Basis {
    /// The proven bound (or a budget only Phong meets): no lighting.
    Bound,
    /// The samples.
    Samples,
    /// Too small to sample and not proven: Phong.
    Small,
    /// Too small for any decision to pay ([`DECIDE_MIN_PX`]): Phong, no
    /// bound computed.
    Undecided,
}

/// The decision and what it cost.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Estimate {
    /// What the piece gets.
    pub decision: Decision,
    /// How it was decided.
    pub basis: Basis,
    /// The true lighting at each of the sample points (zero unless
    /// sampled). The six edge points at 1/4 and 3/4 and the three points
    /// with one weight 1/2 are exactly the edge midpoints of the four
    /// children of a split, so a sampled split lights nothing new.
    pub samples: Samples,
    /// The midpoints, when the samples asked for them.
    pub midpoint: Option<[Intensity; 3]>,
}

impl Estimate {
    /// True lightings the decision made.
    #[must_use]
    pub const fn lightings(&self) -> u32 {
        match self.basis {
            Basis::Samples => SAMPLES.len() as u32,
            _ => 0,
        }
    }
}

/// Chooses the surface of a piece for its allowance; `midpoints` gives its
/// edge midpoint intensities (asked only when sampled) and `truth(w)` the
/// true lighting at its barycentric `w / 12`.
#[must_use]
#[inline(never)]
pub fn choose(
    c: &Candidate,
    midpoints: impl FnOnce() -> [Intensity; 3],
    truth: impl Fn([i64; 3]) -> Intensity,
) -> Estimate {
    let decided = |decision, basis| Estimate {
        decision,
        basis,
        samples: [Intensity::ZERO; SAMPLE_COUNT],
        midpoint: None,
    };
    let split_pays = c.splits_left > 0 && c.area_px >= SPLIT_MIN_PX;
    if c.allowance <= 0 {
        return decided(Decision::Surface(Choice::Phong), Basis::Bound);
    }
    if c.area_px < DECIDE_MIN_PX {
        return decided(Decision::Surface(Choice::Phong), Basis::Undecided);
    }
    let bound = match c.regularity {
        Regularity::Bounded(b) if b.gouraud <= c.allowance => {
            return decided(Decision::Surface(Choice::Gouraud), Basis::Bound);
        }
        Regularity::Bounded(b) if b.quadric <= c.allowance => {
            return decided(Decision::Surface(Choice::Quadric), Basis::Bound);
        }
        Regularity::Bounded(b) => Some(b),
        Regularity::Smooth => None,
        // A kink no sample is sure to see: split it off, or Phong.
        Regularity::Kinked if split_pays => return decided(Decision::Split, Basis::Bound),
        Regularity::Kinked => return decided(Decision::Surface(Choice::Phong), Basis::Bound),
    };
    if c.area_px < ESTIMATE_MIN_PX {
        return decided(Decision::Surface(Choice::Phong), Basis::Small);
    }
    // No bound between the samples, or one no sample can come under.
    let Some(b) = bound.filter(|b| b.children < c.allowance) else {
        return if split_pays && bound.is_none_or(|b| split_may_prove(b.children, c)) {
            decided(Decision::Split, Basis::Bound)
        } else {
            decided(Decision::Surface(Choice::Phong), Basis::Bound)
        };
    };
    let midpoint = midpoints();
    let mut samples = [Intensity::ZERO; SAMPLE_COUNT];
    let (mut e_g, mut e_q) = (0i64, 0i64);
    for (w, slot) in SAMPLES.into_iter().zip(&mut samples) {
        *slot = truth(w);
        let t = i64::from(slot.to_bits());
        e_g = e_g.max((t - linear_at(&c.vertex, w)).abs());
        e_q = e_q.max((t - quadric_at(&c.vertex, &midpoint, w)).abs());
    }
    // The plane's error at the edge midpoints, nodes of the children.
    for (k, m) in midpoint.iter().enumerate() {
        let mut w = [0; 3];
        (w[k], w[(k + 1) % 3]) = (6, 6);
        e_g = e_g.max((i64::from(m.to_bits()) - linear_at(&c.vertex, w)).abs());
    }
    let proven = |e: i64| 5 * (e + c.slack) <= 3 * (c.allowance - b.children);
    let decision = if proven(e_g) {
        Decision::Surface(Choice::Gouraud)
    } else if proven(e_q) {
        Decision::Surface(Choice::Quadric)
    } else if split_pays {
        Decision::Split
    } else {
        Decision::Surface(Choice::Phong)
    };
    Estimate {
        decision,
        basis: Basis::Samples,
        samples,
        midpoint: Some(midpoint),
    }
}

/// Whether splits may still bring a piece's descendants under its
/// allowance, from `children`, the quadric's bound over each of its
/// children with the piece's own maxima: each level down halves the
/// spread, so the leading term falls by 8 (a child's own bound, over its
/// own range of angles, may be smaller still). A split that no descendant
/// can use costs four set-ups and their bounds for Phong's picture.
/// Only the cost depends on it: a piece not split takes Phong.
fn split_may_prove(children: i64, c: &Candidate) -> bool {
    children <= split_allowance(c.allowance, c.splits_left)
}

/// What [`split_may_prove`] admits: the allowance times 8 for every level
/// of splits below the first.
fn split_allowance(allowance: i64, splits_left: u32) -> i64 {
    let levels_below = 3 * splits_left.saturating_sub(1).min(8);
    allowance.saturating_mul(1 << levels_below)
}

/// The largest value [`choose`] compares a piece's
/// [`children`](super::bound::ErrorBound::children) bound with, so the
/// bound need not be computed past it: negative where it is never read
/// (a piece too small to sample).
#[must_use]
pub fn children_allowance(allowance: i64, area_px: i64, splits_left: u32) -> i64 {
    if area_px < ESTIMATE_MIN_PX {
        -1
    } else if splits_left > 0 && area_px >= SPLIT_MIN_PX {
        split_allowance(allowance, splits_left)
    } else {
        allowance
    }
}

/// How far a sampled error at a node may be from the exact one, raw,
/// for a lighting within `lighting_error` of f64
/// ([`crate::light::Lighting::arithmetic_error`]): the sample's own
/// lighting, the nodes' through the closed forms (whose weights' magnitudes
/// sum to at most 3/2 at the samples), and the closed forms' rounding down
/// (one raw step); never less than two lightings of 1/64 LSB and a step.
#[must_use]
pub fn sample_slack(lighting_error: i32) -> i64 {
    // In `u32`, as the allowance's share (the error is under 2^15 raw).
    let e = lighting_error.clamp(0, 1 << 20) as u32;
    i64::from((((5 * e + 1) >> 1) + 1).max(2 * (1 << 10) + 1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::adaptive::split::blend;
    use crate::light::{Lighting, Material, ReflectionModel};
    use crate::vector::{Vec3q, VEC_ONE};

    /// The P2 Lebesgue constant the sampled acceptance uses: the sum of
    /// the six basis functions' magnitudes is at most 5/3 over the
    /// triangle (sampled on a grid of 1/120), and 5/3 at the centroid.
    #[test]
    fn the_p2_lebesgue_constant_is_five_thirds() {
        let steps = 120;
        let mut max = 0.0f64;
        for i in 0..=steps {
            for j in 0..=steps - i {
                let w = [i, j, steps - i - j].map(|x| f64::from(x) / f64::from(steps));
                let sum: f64 = (0..3)
                    .map(|k| (w[k] * (2.0 * w[k] - 1.0)).abs() + 4.0 * w[k] * w[(k + 1) % 3])
                    .sum();
                max = max.max(sum);
            }
        }
        assert!((max - 5.0 / 3.0).abs() < 1e-12, "{max}");
    }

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
    fn a_highlight_no_sample_can_prove_splits_when_large_and_takes_phong_when_small() {
        let lighting = Lighting::new(
            Vec3q([0, 0, VEC_ONE]),
            ReflectionModel::Blinn,
            Material::new(0.1, 0.5, 0.5, 100.0, [255; 3]).unwrap(),
        )
        .unwrap();
        // Normals tilted away from the light: the highlight sits in the
        // middle, where no vertex or midpoint sees it.
        let tilted = |t: i32| {
            [[t, 0, VEC_ONE], [-t, t, VEC_ONE], [-t, -t, VEC_ONE]]
                .map(|c| Vec3q(c).normalised().unwrap())
        };
        let n = tilted(VEC_ONE / 16);
        let lit = |w: [i64; 3], s: u32| lighting.intensity(blend(&n, w, s));
        let mids = || [[1, 1, 0], [0, 1, 1], [1, 0, 1]].map(|w| lit(w, 1));
        let regularity = crate::adaptive::bound::regularity(&n, &lighting);
        let c = Candidate {
            vertex: [0, 1, 2].map(|k| lit([0, 1, 2].map(|j| i64::from(j == k)), 0)),
            regularity,
            allowance: Intensity::from_lsb(1).to_bits().into(),
            area_px: 10_000,
            splits_left: 2,
            slack: sample_slack(lighting.arithmetic_error()),
        };
        let truth = |w| lit(w, 4);
        let chosen = |c: &Candidate| choose(c, mids, truth);
        let e = chosen(&c);
        assert_eq!(e.decision, Decision::Split);
        let deep = Candidate {
            splits_left: 0,
            ..c
        };
        let phong = Decision::Surface(Choice::Phong);
        assert_eq!(chosen(&deep).decision, phong);
        // What can lie between samples is itself over the allowance here:
        // decided without sampling.
        let Regularity::Bounded(b) = regularity else {
            panic!("lit everywhere: {regularity:?}")
        };
        assert!(b.children > c.allowance, "{b:?}");
        assert_eq!(chosen(&deep).basis, Basis::Bound);
        assert_eq!(chosen(&deep).lightings(), 0);
        let small = Candidate {
            area_px: 20,
            ..deep
        };
        assert_eq!(chosen(&small).decision, phong);
        assert_eq!(chosen(&small).basis, Basis::Small);
        // A generous allowance takes the quadric or the plane.
        let generous = Candidate {
            allowance: 1 << 30,
            ..c
        };
        assert_ne!(chosen(&generous).decision, Decision::Split);
        // No allowance: Phong, without sampling.
        let none = Candidate { allowance: 0, ..c };
        assert_eq!(chosen(&none).decision, phong);
        assert_eq!(chosen(&none).lightings(), 0);
        // Spread four times as far, not even the pieces of two splits
        // could be proven: Phong, not a split.
        let wide = tilted(VEC_ONE / 4);
        let c = Candidate {
            regularity: crate::adaptive::bound::regularity(&wide, &lighting),
            ..c
        };
        assert_eq!(choose(&c, mids, truth).decision, phong);
    }

    #[test]
    fn a_dull_smooth_triangle_is_proven_without_lighting() {
        let lighting = Lighting::new(
            Vec3q([VEC_ONE / 2, -VEC_ONE / 3, VEC_ONE]),
            ReflectionModel::Blinn,
            Material::new(0.1, 0.7, 0.2, 40.0, [255; 3]).unwrap(),
        )
        .unwrap();
        // Normals within a few degrees, facing away from the highlight.
        let s = VEC_ONE / 40;
        let n = [
            [-VEC_ONE / 2, s, VEC_ONE],
            [-VEC_ONE / 2 + s, 0, VEC_ONE],
            [-VEC_ONE / 2, -s, VEC_ONE],
        ]
        .map(|c| Vec3q(c).normalised().unwrap());
        let b = crate::adaptive::bound::bound(&n, &lighting).expect("lit everywhere, no highlight");
        let c = Candidate {
            vertex: n.map(|v| lighting.intensity(v)),
            regularity: Regularity::Bounded(b),
            allowance: crate::adaptive::bound::allowance(
                Intensity::from_lsb(1),
                (30, 30),
                lighting.arithmetic_error(),
            ),
            area_px: 400,
            splits_left: 2,
            slack: sample_slack(lighting.arithmetic_error()),
        };
        let e = choose(
            &c,
            || panic!("the bound needs no midpoint"),
            |_| panic!("nor any lighting"),
        );
        assert_eq!(e.basis, Basis::Bound);
        assert_ne!(e.decision, Decision::Surface(Choice::Phong));
    }
}
