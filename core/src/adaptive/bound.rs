//! A proven bound on how far Gouraud's plane and the six-node quadric
//! stray from per-pixel Phong over a triangle or a piece of one, from the
//! corner normals, the light and the material alone: no lighting.
//!
//! # Derivation (docs/method.md section 10)
//!
//! Over the piece, per-pixel Phong shades `F(w) = I(N(w))`, `N = m / |m|`,
//! `m(w) = sum w_k p_k` the corner normals `p_k` (unit at a whole
//! triangle's corners, blends of them at a piece's, `|p_k| <= 1`)
//! interpolated with the screen barycentric weights `w`, and `I` formula
//! (1). Gouraud is the P1 interpolant of `F` at the corners, the quadric
//! its P2 interpolant at the corners and edge midpoints (their nodes are
//! exactly `F` there).
//!
//! 1. **Where the light changes side.** `N.L` has the sign of `m.L`,
//!    linear in `w`: lit everywhere when every `p_k.L > 0`, nowhere when
//!    every `p_k.L <= 0` (then `F = ka`, which both surfaces reproduce),
//!    and a terminator otherwise: no bound, the estimate samples.
//! 2. **Along a segment.** From any point `x` of the piece to any node
//!    `a`, `m(t) = m(x) + t v`, `t` in `[0, 1]`, `|v| <= L = (|a - x|_1 / 2) d`
//!    with `d` the diameter of the corners' triangle (a difference of two
//!    convex combinations), and `mu^2 <= |m|^2 <= 1` with
//!    `mu^2 = min_k |p_k|^2 - d^2 / 3` (from `|m|^2 = sum w_k |p_k|^2 -
//!    sum_{j<k} w_j w_k |p_j - p_k|^2`; pieces with `mu^2 < 1/4` get no
//!    bound). `N(t)` runs along a great circle at angular speed
//!    `theta' = |m(x) x v| / q`, `q = |m|^2`, whose derivative `q' = 2 m.v`
//!    is small: `|m(x).v| <= (delta + L^2) / 2` with `delta = 1 - mu^2`
//!    (the law of cosines), so `|q'| <= e = delta + 3 d^2`. With
//!    `u = 1 / mu^2`: `|theta'| <= L u`, `|theta''| <= L e u^2`,
//!    `|theta'''| <= 2 L^3 u^2 + 2 L e^2 u^3`.
//! 3. **The terms as functions of the angle.** On that circle a cosine
//!    `N.X` is `A cos(theta - theta_0)`, `A <= 1`. Lit everywhere,
//!    `F = ka + kd c_L + ks max(0, c_H)^n` (Blinn); both interpolants are
//!    linear, so the terms' errors add. The specular term's `k`-th
//!    derivative in the angle is at most `G_k = ks D_k`, `D_k` the
//!    largest `k`-th derivative of `cos^n`: `D_1 < 0.6671 sqrt(n)`,
//!    `D_2 = n`, `D_3 <= 1.40 n^(3/2)` (for `n >= 3`, see
//!    `peak_derivatives`; else the exact 1, 1, 1 of `cos` and 1, 2, 4 of
//!    `cos^2`), or, where the piece stays below
//!    `c_max = min(1, max_k p_k.H / mu)` with `|sin| <= s_max` (1, or
//!    `sqrt(1 - c_min^2)` where every `p_k.H >= c_min > 0`), the smaller
//!    `n c^(n - 1) s`, `n (n - 1) c^(n - 2) s^2 + n c^n` and
//!    `n (n - 1) (n - 2) c^(n - 3) s^3 + n (3 n - 2) c^(n - 1) s` at
//!    `c = c_max`, `s = s_max`. The third derivative needs the
//!    second Lipschitz: `n >= 3`, or `c_H > 0` over the piece (every
//!    `p_k.H > 0`); otherwise no bound.
//! 4. **The chain rule** in `t` then bounds each segment's derivatives:
//!    the second by `u^2 (L^2 G_2 + L e G_1)`, the third by
//!    `u^3 (L^3 (G_3 + 2 G_1) + 3 L^2 e G_2 + 2 L e^2 G_1)`.
//! 5. **Interpolation** (Ciarlet and Wagschal): the interpolants
//!    reproduce the Taylor polynomial of `F` at `x`, so `F(x) - P F(x) =
//!    -sum_a l_a(x) R_a` with `R_a` the Taylor remainder at node `a`, at
//!    most half the second (P1) or a sixth of the third derivative (P2)
//!    on its segment. With `J_j = max_x sum_k x_k (1 - x_k)^j` and
//!    `K_j = max_x sum_a |l_a(x)| (|a - x|_1 / 2)^j` (the constants `J`
//!    and `K` below), Gouraud is within `u^2 (J_2 d^2 G_2 + J_1 d e G_1) / 2`
//!    and the quadric within
//!    `u^3 (K_3 d^3 (G_3 + 2 G_1) + 3 K_2 d^2 e G_2 + 2 K_1 d e^2 G_1) / 6`:
//!    the plane's error of second order in the spread, the quadric's of
//!    third.
//! 6. **The diffuse term exactly.** `kd c_L = kd a / |m|` with `a = m.L`
//!    linear, and `1 / |m| = (1 - r)^(-1/2)`, `r = 1 - |m|^2` in
//!    `[0, delta]`. Gouraud: both `a / |m|` and its P1 interpolant lie in
//!    `[a, a / mu]`, so the plane is within `kd a_max (1 / mu - 1)`. The
//!    quadric: `(1 - r)^(-1/2) = 1 + r / 2 + s`, `0 <= s <= (3/8) r^2
//!    (1 - r)^(-5/2)`. P2 reproduces `a` and the quadratic part of `a r`;
//!    the cubic part, `a sum_{i<j} w_i w_j D_ij` (`D_ij = |p_i - p_j|^2`),
//!    leaves exactly `beta w_0 w_1 w_2 + sum gamma_ij w_i w_j (w_i - w_j)`
//!    with `beta = sum D_ij (a_k - (a_i + a_j) / 2)` (`k` opposite edge
//!    `ij`) and `gamma_ij = D_ij (a_i - a_j) / 2`, at most `|beta| / 27 +
//!    (sqrt(3) / 18) sum |gamma_ij|` over the triangle; `a s` adds at most
//!    `(1 + 5/3) a_max (3/8) delta^2 u^(5/2) <= a_max delta^2 u^3`.
//! 7. **A child**, one of the four pieces of a split at the edge
//!    midpoints: its corners are blends too, its diameter is `d / 2`,
//!    and `mu^2`, `delta`, `u`, `a_max` and the `G_k` of the piece hold
//!    over it (it lies inside the piece); `e` becomes `delta + 3 (d /
//!    2)^2`, and its `beta` and `gamma` are an eighth of the piece's (its
//!    edges' `D_ij` a quarter, the differences of the linear `a` along
//!    them a half). Sections 5 and 6 with these bound the quadric through
//!    each child's own six nodes: `children`, what can lie between samples
//!    taken there (`super::estimate`).
//!
//! **Arithmetic.** The dot products and distances are exact integers
//! (Q8.56), and so are the differences that could cancel (`delta`,
//! `1 / mu - 1`, `beta` within a stated slack); the rest is products and
//! sums of positive terms in [`Upper`], integers with a 16-bit mantissa
//! that round every result up, so each bound is at least the formula's
//! exact value. No float anywhere: the same bits on every target, and no
//! soft float on cores without an FPU. A final `2^-10` and 16 raw steps
//! more cover the inputs' own rounding (unit normals in Q4.28, the
//! measured constants `K`).
//!
//! [`regularity_within`] stops once a surface's partial sum passes the
//! decision's allowance: the same decisions, less work where no surface
//! is proven (most of a highlight's small triangles).
//! `tests/adaptive_bound.rs` checks the bound against dense sampling of
//! the true lighting; the Phong reflection model gets no bound (its `R.V`
//! is not a cosine of `N`).

use super::upper::Upper;
use crate::intensity::Intensity;
use crate::light::{LightTerm, Lighting, ReflectionModel, MAX_SHININESS};
use crate::num::{mul_full, mul_full_u};
use crate::vector::{rsqrt_q30, Vec3q, VEC_FRAC, VEC_ONE};

/// Upper bounds on the surfaces' distance from per-pixel Phong over a
/// piece, raw Q16.16 (2^-16 LSB), before any quantisation of their
/// coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ErrorBound {
    /// Gouraud's plane through the corners.
    pub gouraud: i64,
    /// The six-node quadric.
    pub quadric: i64,
    /// The quadric of each of the piece's four children (a split at its
    /// edge midpoints), through that child's own six nodes: what can lie
    /// between samples taken at those nodes (section 7 of the module docs).
    pub children: i64,
}

impl ErrorBound {
    /// No error: one normal over the piece, or no light on it.
    pub const ZERO: ErrorBound = ErrorBound {
        gouraud: 0,
        quadric: 0,
        children: 0,
    };
}

/// The exact dot product, Q8.56.
fn dot56(a: Vec3q, b: Vec3q) -> i64 {
    (0..3).map(|k| mul_full(a.0[k], b.0[k])).sum()
}

/// `|a - b|^2`, exact, Q8.56 (components under 2^29 apart).
fn distance2(a: Vec3q, b: Vec3q) -> i64 {
    (0..3)
        .map(|k| {
            let d = a.0[k] - b.0[k];
            mul_full(d, d)
        })
        .sum()
}

/// What the lighting over a piece is, as far as its corners tell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regularity {
    /// The bound of the module docs holds.
    Bounded(ErrorBound),
    /// Smooth (no terminator, no highlight edge), but no bound is derived
    /// here: the Phong reflection model, or normals spread too far.
    Smooth,
    /// A terminator inside, or the edge of a highlight on an exponent
    /// under 3: the lighting has a kink there that no sample is sure to
    /// see.
    Kinked,
}

/// The bound of the module docs, where it holds.
#[must_use]
pub fn bound(p: &[Vec3q; 3], lighting: &Lighting) -> Option<ErrorBound> {
    match regularity(p, lighting) {
        Regularity::Bounded(b) => Some(b),
        _ => None,
    }
}

/// How regular the lighting is over the piece with corner normals `p`,
/// and its bound where one holds: with several lights, kinked where one
/// is, else smooth where one is, else the sum of their bounds (the
/// surfaces are linear in the nodes, so their errors add).
#[must_use]
pub fn regularity(p: &[Vec3q; 3], lighting: &Lighting) -> Regularity {
    regularity_within(p, lighting, Within::EVERYTHING)
}

/// How far [`regularity_within`] computes: a bound past its allowance
/// may be any bound above it, computed only until a part of its sum
/// passes the allowance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Within {
    /// The allowance of the surfaces, Gouraud's plane and the quadric.
    pub surfaces: i64,
    /// The allowance of [`ErrorBound::children`]: negative where the
    /// children's bound is not asked for (a piece too small to sample).
    pub children: i64,
}

impl Within {
    /// Every bound in full.
    pub const EVERYTHING: Within = Within {
        surfaces: i64::MAX,
        children: i64::MAX,
    };
}

/// [`regularity`] for a decision against the allowances of `within`:
/// against them the same decisions, for less work where no surface is
/// proven (and no child, where that is asked).
#[must_use]
pub fn regularity_within(p: &[Vec3q; 3], lighting: &Lighting, within: Within) -> Regularity {
    let mut sum = ErrorBound::ZERO;
    let mut smooth = false;
    for term in lighting.terms() {
        match regularity_of(p, term, lighting, within) {
            Regularity::Kinked => return Regularity::Kinked,
            Regularity::Smooth => smooth = true,
            Regularity::Bounded(b) => {
                sum.gouraud = sum.gouraud.saturating_add(b.gouraud);
                sum.quadric = sum.quadric.saturating_add(b.quadric);
                sum.children = sum.children.saturating_add(b.children);
            }
        }
    }
    if smooth {
        Regularity::Smooth
    } else {
        Regularity::Bounded(sum)
    }
}

/// The regularity of one light's term, its bounds computed only until
/// each passes its allowance.
fn regularity_of(
    p: &[Vec3q; 3],
    term: &LightTerm,
    lighting: &Lighting,
    within: Within,
) -> Regularity {
    let (light, half) = (term.light, term.half);
    let m = lighting.material();
    let (kd, ks) = (term.kd, term.ks);
    // 1. The sign of N.L over the piece.
    let a = p.map(|v| dot56(v, light));
    if a.iter().all(|&x| x <= 0) {
        return Regularity::Bounded(ErrorBound::ZERO);
    }
    if a.iter().any(|&x| x <= 0) {
        return Regularity::Kinked;
    }
    if lighting.model() != ReflectionModel::Blinn {
        // R.V may cross zero anywhere: smooth only for exponents from 3.
        return if m.shininess() >= 3 || ks == 0 {
            Regularity::Smooth
        } else {
            Regularity::Kinked
        };
    }
    // 2. The spread and the shortest normal, exactly.
    let d = [(0, 1), (1, 2), (2, 0)].map(|(j, k)| distance2(p[j], p[k]));
    let shortest = p.map(|v| dot56(v, v)).into_iter().min().unwrap_or(0);
    let mu2 = shortest - (d.into_iter().max().unwrap_or(0) + 2) / 3;
    if mu2 < 1 << 54 {
        return Regularity::Smooth;
    }
    let d2_max = d.into_iter().max().unwrap_or(0);
    if d2_max == 0 {
        // One normal over the whole piece: both surfaces are exact.
        return Regularity::Bounded(ErrorBound::ZERO);
    }
    // The squared diameter of the corners' triangle, and the diameter.
    let l2 = Upper::q56(d2_max);
    let l = l2.sqrt();
    // 1 / mu, Q30 rounded up (mu^2 in [1/4, 1]).
    let inv_mu_q30 = i64::from(rsqrt_q30((mu2 >> 26) as u32)) + 1;
    let inv_mu = Upper::scaled(inv_mu_q30 as u64, 30);
    let u = inv_mu.times(inv_mu);
    let delta = Upper::q56((1 << 56) - mu2);
    let e = delta.plus(Upper::int(3).times(l2));
    // 3. The specular term's G_k = ks D_k.
    let n = u32::from(m.shininess());
    let b = p.map(|v| dot56(v, half));
    let b_max = b.into_iter().max().unwrap_or(0);
    let g = if b_max <= 0 || ks <= 0 {
        [Upper::ZERO; 3]
    } else {
        if n < 3 && b.iter().any(|&x| x <= 0) {
            return Regularity::Kinked;
        }
        // c_max = min(1, b_max / mu), Q28 rounded up.
        let b_q28 = ((b_max + (1 << VEC_FRAC) - 1) >> VEC_FRAC) as u32;
        let c_max = ((mul_full_u(b_q28, inv_mu_q30 as u32) >> 30) + 1).min(VEC_ONE as u64) as i32;
        // Where every corner faces H, c_H >= min_k p_k.H on the piece, so
        // |sin| <= sqrt(1 - c_min^2) there.
        let b_min = b.into_iter().min().unwrap_or(0);
        let (s2_max, s_max) = if b_min > 0 {
            let c_min = (b_min >> VEC_FRAC) as i32;
            let s2 = Upper::q56((1 << 56) - mul_full(c_min, c_min));
            (s2, s2.sqrt())
        } else {
            (Upper::ONE, Upper::ONE)
        };
        let c = Upper::scaled(c_max as u64, VEC_FRAC as i32);
        let (peak, below) = (
            peak_derivatives(n),
            below_derivatives(n, c, (s_max, s2_max)),
        );
        let ks = Upper::scaled(ks as u64, 28);
        [0, 1, 2].map(|k| ks.times(peak[k].min(below[k])))
    };
    // In raw Q16.16 intensity (1.0 is 255 LSB), with the margin.
    let raw = |x: Upper| x.times(RAW_MARGIN).ceil_times_pow2(16).saturating_add(16);
    // 4.-5. The specular term by the chain rule, node by node, and 6. the
    // diffuse term exactly: Gouraud's plane.
    let u2 = u.times(u);
    let plane_s = u2.times(
        HALF_J[1]
            .times(l2)
            .times(g[1])
            .plus(HALF_J[0].times(l).times(e).times(g[0])),
    );
    let kd = Upper::scaled(kd.max(0) as u64, 28);
    let a_max = Upper::q56(a.into_iter().max().unwrap_or(0));
    let plane = raw(plane_s.plus(diffuse_plane(kd, a_max, inv_mu_q30)));
    // The quadric's leading term, and its children's (half the diameter:
    // an eighth): with the plane, past the allowance, no surface is
    // proven, and the rest is left (the full sums are larger).
    let u3 = SIXTH.times(u2).times(u);
    let third = K3
        .times(l2)
        .times(l)
        .times(g[2].plus(Upper::int(2).times(g[0])));
    let third_children = third.times(EIGHTH);
    let leading = raw(u3.times(third));
    let leading_children = raw(u3.times(third_children));
    if plane > within.surfaces && leading > within.surfaces && leading_children > within.children {
        return Regularity::Bounded(ErrorBound {
            gouraud: plane,
            quadric: leading,
            children: leading_children,
        });
    }
    let [quadric_d, children_d] = diffuse_quadric(d, a, (kd, a_max), (delta, u));
    // 7. A child: the diameter halved, its `e` from the same `delta`.
    let (l2_c, l_c) = (QUARTER.times(l2), HALF.times(l));
    let e_c = delta.plus(THREE_QUARTERS.times(l2));
    let quadric_s = quadric_specular(third, (l2, l, e), &g);
    let children_s = quadric_specular(third_children, (l2_c, l_c, e_c), &g);
    Regularity::Bounded(ErrorBound {
        gouraud: plane,
        quadric: raw(u3.times(quadric_s).plus(quadric_d)),
        children: raw(u3.times(children_s).plus(children_d)),
    })
}

/// The specular term's quadric bound of section 5 before its `u^3 / 6`:
/// the leading `third` (`K_3 d^3 (G_3 + 2 G_1)`) and then `3 K_2 d^2 e G_2`
/// and `2 K_1 d e^2 G_1`, from `d^2`, `d` and `e` (a piece's, or a
/// child's).
fn quadric_specular(third: Upper, (l2, l, e): (Upper, Upper, Upper), g: &[Upper; 3]) -> Upper {
    let second = THREE_K2.times(l2).times(e).times(g[1]);
    let first = TWO_K1.times(l).times(e).times(e).times(g[0]);
    third.plus(second).plus(first)
}

/// A child's scale factors: its diameter is half the piece's.
const HALF: Upper = Upper::ratio(1, 2);

/// Likewise.
const QUARTER: Upper = Upper::ratio(1, 4);

/// Likewise, `3 (d / 2)^2` of a child's `e` in units of `d^2`.
const THREE_QUARTERS: Upper = Upper::ratio(3, 4);

/// Likewise.
const EIGHTH: Upper = Upper::ratio(1, 8);

/// A bound's margin, `1 + 2^-10`, and the scale from intensity to raw
/// (1.0 is 255 LSB of 2^16 raw steps, the `2^16` applied apart).
const RAW_MARGIN: Upper = Upper::ratio(1025 * 255, 1024);

/// One sixth.
const SIXTH: Upper = Upper::ratio(1, 6);

/// Half of `J_j = max_x sum_k x_k (1 - x_k)^j` over the triangle, `j = 1,
/// 2`: the P1 weights times the powers of the distance to each corner (in
/// units of the diameter), `2/3` and `4/9`, halved (the remainder's `1/2`),
/// rounded up.
const HALF_J: [Upper; 2] = [Upper::ratio(1, 3), Upper::ratio(2, 9)];

/// `K_3`, of `K_j = max_x sum_a |l_a(x)| (|a - x|_1 / 2)^j`, `j = 1, 2, 3`,
/// over the triangle, `l_a` the six P2 basis functions: measured on a
/// grid of 45,451 points (`2/3`, `0.327 16`, `0.203 56`) and rounded up
/// (`0.6667`, `0.3272`, `0.2036`).
const K3: Upper = Upper::ratio(2036, 10_000);

/// `2 K_1`, its factor of the chain rule with it.
const TWO_K1: Upper = Upper::ratio(4, 3);

/// `3 K_2`, likewise.
const THREE_K2: Upper = Upper::ratio(3 * 3272, 10_000);

/// The diffuse term's bound for Gouraud, section 6 of the module docs:
/// `kd a_max (1 / mu - 1)`, from `1 / mu` (Q30, rounded up).
fn diffuse_plane(kd: Upper, a_max: Upper, inv_mu_q30: i64) -> Upper {
    kd.times(a_max)
        .times(Upper::scaled((inv_mu_q30 - (1 << 30)).max(0) as u64, 30))
}

/// The diffuse term's bound for the quadric, section 6 of the module
/// docs: `kd ((|beta| / 27 + sqrt(3) / 18 sum |gamma|) / 2 + a_max
/// delta^2 u^3)`, from the edges' `D_ij` (Q56, edges 01, 12, 20), the
/// corners' `a_k = p_k.L` (Q56, all positive),
/// `delta` and `u = 1 / mu^2`; then a child's (section 7), whose `beta`
/// and `gamma` are an eighth of the piece's.
fn diffuse_quadric(
    d: [i64; 3],
    a: [i64; 3],
    (kd, a_max): (Upper, Upper),
    (delta, u): (Upper, Upper),
) -> [Upper; 2] {
    // Edge (i, j) and the corner k opposite it. beta's signed sum from
    // Q28 factors (each truncated by less than 2^-28, so each product is
    // within 2^-25 + 2^-56 of the exact one: the slack added), the
    // gammas' positive terms rounded up.
    let (mut beta, mut gammas) = (0i64, Upper::ZERO);
    for (dij, (i, j, k)) in d.into_iter().zip([(0, 1, 2), (1, 2, 0), (2, 0, 1)]) {
        let twice_centre = 2 * a[k] - a[i] - a[j];
        beta += mul_full((dij >> 28) as i32, (twice_centre >> 28) as i32);
        gammas = gammas.plus(Upper::q56(dij).times(Upper::q56((a[i] - a[j]).abs())));
    }
    let beta = Upper::q56(beta.unsigned_abs() as i64 + 3 * ((1 << 31) + 1));
    // beta and gamma carry a half each; then the cubic's own half.
    let cubic = BETA_WEIGHT.times(beta).plus(GAMMA_WEIGHT.times(gammas));
    let rest = a_max.times(delta).times(delta).times(u.times(u).times(u));
    [
        kd.times(cubic.plus(rest)),
        kd.times(EIGHTH.times(cubic).plus(rest)),
    ]
}

/// `|beta|`'s weight in the cubic: a half, `1/27` and a half.
const BETA_WEIGHT: Upper = Upper::ratio(1, 4 * 27);

/// `sum |gamma|`'s weight in the cubic: a half, `sqrt(3) / 18` and a half.
const GAMMA_WEIGHT: Upper = Upper::ratio(1_732_051, 4 * 18_000_000);

/// The largest first three derivatives of `cos^n` anywhere, `n >= 3`:
/// `D_1 = sqrt(n) ((n - 1) / n)^((n - 1) / 2) < 0.6671 sqrt(n)` (at
/// `tan^2 = 1 / (n - 1)`; the factor falls with `n` from its `2/3` at
/// `n = 3` towards `e^(-1/2)`), `D_2 = n` (at the peak) and `D_3 <= 1.40
/// n^(3/2)`: sampled over `n` from 3 to 10,000 its ratio rises from 1.372
/// towards the Gaussian limit `max |x^3 - 3x| e^(-x^2/2) = 1.3806`
/// (`max_derivatives_hold` samples it); those of `cos` and `cos^2`
/// exactly.
fn peak_derivatives(n: u32) -> [Upper; 3] {
    let int = |x: u32| Upper::int(u64::from(x));
    match n {
        0 => [Upper::ZERO; 3],
        1 => [Upper::ONE; 3],
        2 => [int(1), int(2), int(4)],
        _ => {
            let root = int(n).sqrt();
            [
                D1_OVER_ROOT_N.times(root),
                int(n),
                D3_OVER_N_ROOT_N.times(int(n)).times(root),
            ]
        }
    }
}

/// `D_1 / sqrt(n)` at most, for `n >= 3`: `2/3` and a little.
const D1_OVER_ROOT_N: Upper = Upper::ratio(6671, 10_000);

/// `D_3 / n^(3/2)` at most, for `n >= 3`.
const D3_OVER_N_ROOT_N: Upper = Upper::ratio(140, 100);

// n (3n - 2) and n (n - 1) in `u32` for every shininess.
const _: () = assert!(3 * (MAX_SHININESS as u64) * (MAX_SHININESS as u64) < 1 << 32);

/// The first three derivatives of `cos^n` where it stays below `c` and
/// `|sin|` below `s` (`s2` its square): `n c^(n-1) s`, `n (n-1) c^(n-2)
/// s^2 + n c^n` and `n (n-1) (n-2) c^(n-3) s^3 + n (3n - 2) c^(n-1) s`.
fn below_derivatives(n: u32, c: Upper, (s, s2): (Upper, Upper)) -> [Upper; 3] {
    // c^(n-k) for k = 3, 2, 1, 0 (a falling factorial of zero takes the
    // powers of negative exponent, so they may be anything).
    let p3 = c.pow(n.saturating_sub(3));
    let p2 = if n >= 3 {
        p3.times(c)
    } else {
        c.pow(n.saturating_sub(2))
    };
    let p1 = if n >= 2 {
        p2.times(c)
    } else {
        c.pow(n.saturating_sub(1))
    };
    let p0 = if n >= 1 { p1.times(c) } else { Upper::ONE };
    // n up to 10,000: n (n - 1) and n (3n - 2) fit `u32` (no 64-bit
    // multiply, a library call on ARMv6-M); the third factor is a product.
    let int = |x: u32| Upper::int(u64::from(x));
    let n2 = n * n.saturating_sub(1);
    [
        int(n).times(p1).times(s),
        int(n2).times(p2).times(s2).plus(int(n).times(p0)),
        int(n2)
            .times(int(n.saturating_sub(2)))
            .times(p3)
            .times(s2)
            .times(s)
            .plus(int(n * (3 * n).saturating_sub(2)).times(p1).times(s)),
    ]
}

/// The bound's allowance of `budget`: what remains after the output's
/// rounding (1/2 LSB), the node lightings' arithmetic (`5/3` of
/// `lighting_error`, [`Lighting::arithmetic_error`], through the P2
/// interpolant, taken as `27/16`, and never less than 1/64 LSB) and the coefficients'
/// quantisation over a piece `w x h` pixels from its corner 0
/// (`span::bounds`), raw.
#[must_use]
pub fn allowance(budget: Intensity, (w, h): (i64, i64), lighting_error: i32) -> i64 {
    // Past 2^15 px the quantisation alone is over 2^29 raw, more than
    // any budget: clamped there, the products fit `u32` (no 64-bit
    // multiply, a library call on ARMv6-M) and the allowance stays
    // negative.
    let side = |x: i64| x.unsigned_abs().min(1 << 15) as u32;
    let (w, h) = (side(w), side(h));
    let quantisation = (w * w + h * h + w * h + 2 * w + 2 * h).div_ceil(2) + 1;
    // 27/16 >= 5/3 in `u32` (no division, a library call on ARMv6-M):
    // the error is at most 0.15 LSB a light, under 2^15 raw.
    let error = lighting_error.clamp(0, 1 << 20) as u32;
    let nodes = i64::from(((27 * error + 15) >> 4).max(1 << 10));
    i64::from(budget.to_bits()) - (1 << 15) - nodes - i64::from(quantisation)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest `|d^k/dt^k cos^n t|`, `k = 1, 2, 3`, sampled at 20,001
    /// angles from the peak to where `cos^n` has fallen to nothing, and
    /// what lies between two samples.
    fn sampled_peaks(n: u32) -> [f64; 3] {
        let nf = f64::from(n);
        let top = (10.0 / nf.sqrt()).min(core::f64::consts::FRAC_PI_2);
        let steps = 20_000;
        let mut d = [0.0f64; 3];
        for i in 0..=steps {
            let t = top * f64::from(i) / f64::from(steps);
            let (s, c) = t.sin_cos();
            let p = |k: f64| c.powf(nf - k);
            let d1 = nf * p(1.0) * s;
            let d2 = nf * (nf - 1.0) * p(2.0) * s * s - nf * p(0.0);
            let d3 = -nf * (nf - 1.0) * (nf - 2.0) * p(3.0) * s * s * s
                + nf * (3.0 * nf - 2.0) * p(1.0) * s;
            for (m, v) in d.iter_mut().zip([d1, d2, d3]) {
                *m = m.max(v.abs());
            }
        }
        // Half a step times a bound on the next derivative: D_2 = n and
        // D_4 under 3 n^2. D_2 itself is n exactly, at the peak, a sample
        // (elsewhere its positive lobe stays under 2 (n - 1) ((n - 2) /
        // n)^((n - 2) / 2) < n): sampled alone.
        let half_step = top / f64::from(steps) / 2.0;
        let next = [nf, 0.0, 3.0 * nf * nf];
        [0, 1, 2].map(|k| d[k] + half_step * next[k])
    }

    #[test]
    fn max_derivatives_hold() {
        let ns = (3..200)
            .chain((200..2000).step_by(37))
            .chain((2000..=10_000).step_by(500));
        for n in ns {
            let bound = peak_derivatives(n).map(Upper::to_f64);
            let peaks = sampled_peaks(n);
            for k in 0..3 {
                assert!(
                    peaks[k] <= bound[k],
                    "n {n}, D_{}: {} > {}",
                    k + 1,
                    peaks[k],
                    bound[k]
                );
            }
            // Tight: the sampled maxima are within 12 % of the bound.
            assert!(peaks[0] * 1.12 > bound[0], "n {n}: D_1 loose");
            assert!(peaks[2] * 1.04 > bound[2], "n {n}: D_3 loose");
        }
    }
}
