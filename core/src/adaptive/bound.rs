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
//!    largest `k`-th derivative of `cos^n`: `D_1 <= sqrt(n)`, `D_2 <= n`,
//!    `D_3 <= (3^(3/2) + 3) n^(3/2)` (from `max cos^a sin^b <=
//!    (b / (a + b))^(b / 2)`; for `n >= 3`, else the exact 1, 1, 1 of
//!    `cos` and 1, 2, 4 of `cos^2`), or, where the piece stays below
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
//!
//! **Arithmetic.** The dot products and distances are exact integers
//! (Q8.56), and so are the differences that could cancel (`delta`,
//! `1 / mu - 1`); the rest is `f32` multiplication and addition of
//! positive terms (and `libm::sqrtf`), each within `2^-24` of its value:
//! IEEE operations without fused multiply-adds, so the same bits on every
//! target. A final `2^-10` and 16 raw steps more cover the roundings.
//! `tests/adaptive_bound.rs` checks the bound against dense sampling of
//! the true lighting; the Phong reflection model gets no bound (its `R.V`
//! is not a cosine of `N`).

use crate::intensity::Intensity;
use crate::light::{power, LightTerm, Lighting, ReflectionModel};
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

/// A Q8.56 value as `f32`.
fn q56(x: i64) -> f32 {
    x as f32 * (1.0 / (1u64 << 56) as f32)
}

/// A Q4.28 value as `f32`.
fn q28(x: i32) -> f32 {
    x as f32 * (1.0 / (1u32 << 28) as f32)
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
    let mut sum = ErrorBound {
        gouraud: 0,
        quadric: 0,
    };
    let mut smooth = false;
    for term in lighting.terms() {
        match regularity_of(p, term, lighting) {
            Regularity::Kinked => return Regularity::Kinked,
            Regularity::Smooth => smooth = true,
            Regularity::Bounded(b) => {
                sum.gouraud = sum.gouraud.saturating_add(b.gouraud);
                sum.quadric = sum.quadric.saturating_add(b.quadric);
            }
        }
    }
    if smooth {
        Regularity::Smooth
    } else {
        Regularity::Bounded(sum)
    }
}

/// The regularity of one light's term.
fn regularity_of(p: &[Vec3q; 3], term: &LightTerm, lighting: &Lighting) -> Regularity {
    let (light, half) = (term.light, term.half);
    let m = lighting.material();
    let (kd, ks) = (term.kd, term.ks);
    // 1. The sign of N.L over the piece.
    let a = p.map(|v| dot56(v, light));
    if a.iter().all(|&x| x <= 0) {
        return Regularity::Bounded(ErrorBound {
            gouraud: 0,
            quadric: 0,
        });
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
        return Regularity::Bounded(ErrorBound {
            gouraud: 0,
            quadric: 0,
        });
    }
    // The diameter of the corners' triangle.
    let diameter = libm::sqrtf(q56(d2_max));
    // 1 / mu, Q30 rounded up (mu^2 in [1/4, 1]).
    let inv_mu_q30 = i64::from(rsqrt_q30((mu2 >> 26) as u32)) + 1;
    let inv_mu = inv_mu_q30 as f32 * (1.0 / (1u32 << 30) as f32);
    let u = inv_mu * inv_mu;
    let delta = q56((1 << 56) - mu2);
    let e = delta + 3.0 * diameter * diameter;
    // 3. The specular term's G_k = ks D_k.
    let n = u32::from(m.shininess());
    let b = p.map(|v| dot56(v, half));
    let b_max = b.into_iter().max().unwrap_or(0);
    let g = if b_max <= 0 || ks == 0 {
        [0.0; 3]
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
        let s_max = if b_min > 0 {
            let c_min = b_min >> VEC_FRAC;
            libm::sqrtf(q56((1 << 56) - c_min * c_min))
        } else {
            1.0
        };
        let (peak, below) = (peak_derivatives(n), below_derivatives(n, c_max, s_max));
        let ks = q28(ks);
        [0, 1, 2].map(|k| ks * peak[k].min(below[k]))
    };
    // 4.-5. The specular term by the chain rule, node by node.
    let (l, l2) = (diameter, diameter * diameter);
    let plane_s = 0.5 * u * u * (J[1] * l2 * g[1] + J[0] * l * e * g[0]);
    let quadric_s = u * u * u / 6.0
        * (K[2] * l2 * l * (g[2] + 2.0 * g[0])
            + 3.0 * K[1] * l2 * e * g[1]
            + 2.0 * K[0] * l * e * e * g[0]);
    // 6. The diffuse term exactly.
    let (plane_d, quadric_d) = diffuse(p, a, q28(kd), (inv_mu_q30, delta, u));
    // In raw Q16.16 intensity (1.0 is 255 LSB), with the margin.
    let raw = |x: f32| {
        let y = x * (1.0 + 1.0 / 1024.0) * (255u32 << 16) as f32;
        if y.is_finite() && y < 9.0e18 {
            y as i64 + 16
        } else {
            i64::MAX
        }
    };
    Regularity::Bounded(ErrorBound {
        gouraud: raw(plane_s + plane_d),
        quadric: raw(quadric_s + quadric_d),
    })
}

/// `max_x sum_k x_k (1 - x_k)^j` over the triangle, `j = 1, 2`: the P1
/// weights times the powers of the distance to each corner (in units of
/// the diameter), rounded up.
const J: [f32; 2] = [0.666_667, 0.444_445];

/// `max_x sum_a |l_a(x)| (|a - x|_1 / 2)^j`, `j = 1, 2, 3`, over the
/// triangle, `l_a` the six P2 basis functions: measured on a grid of
/// 45,451 points (`2/3`, `0.327 16`, `0.203 56`) and rounded up.
const K: [f32; 3] = [0.666_667, 0.3272, 0.2036];

/// The diffuse term's bounds, section 6 of the module docs: Gouraud's
/// `kd a_max (1 / mu - 1)` and the quadric's `kd ((|beta| / 27 + sqrt(3) /
/// 18 sum |gamma|) / 2 + a_max delta^2 u^3)`, from the corners' `a_k =
/// p_k.L` (Q56, all positive), `1 / mu` (Q30, rounded up), `delta` and
/// `u = 1 / mu^2`.
fn diffuse(
    p: &[Vec3q; 3],
    a: [i64; 3],
    kd: f32,
    (inv_mu_q30, delta, u): (i64, f32, f32),
) -> (f32, f32) {
    let a_max = q56(a.into_iter().max().unwrap_or(0));
    let plane = kd * a_max * ((inv_mu_q30 - (1 << 30)) as f32 * (1.0 / (1u32 << 30) as f32));
    // Edge (i, j) and the corner k opposite it; the differences of the
    // a's exactly, in Q57.
    let mut beta = 0.0f32;
    let mut gammas = 0.0f32;
    for (i, j, k) in [(0, 1, 2), (1, 2, 0), (2, 0, 1)] {
        let dij = q56(distance2(p[i], p[j]));
        let twice_centre = 2 * a[k] - a[i] - a[j];
        beta += dij * q56(twice_centre) * 0.5;
        gammas += dij * q56((a[i] - a[j]).abs()) * 0.5;
    }
    let cubic = (beta.abs() / 27.0 + gammas * (1.732_051 / 18.0)) * 0.5;
    let quadric = kd * (cubic + a_max * delta * delta * u * u * u);
    (plane, quadric)
}

/// `ceil(sqrt(n))` for `n` up to [`crate::light::MAX_SHININESS`].
fn sqrt_up(n: u32) -> u32 {
    let mut r = 0u32;
    while r * r < n {
        r += 1;
    }
    r
}

/// The largest first three derivatives of `cos^n` anywhere: `sqrt(n)`,
/// `n`, `(3^(3/2) + 3) n^(3/2) < 8.2 n^(3/2)`; those of `cos` and `cos^2`
/// exactly.
fn peak_derivatives(n: u32) -> [f32; 3] {
    match n {
        0 => [0.0; 3],
        1 => [1.0; 3],
        2 => [1.0, 2.0, 4.0],
        _ => {
            let root = sqrt_up(n) as f32;
            let n = n as f32;
            [root, n, 8.2 * n * root]
        }
    }
}

/// The first three derivatives of `cos^n` where it stays below `c` (Q28)
/// and `|sin|` below `s`: `n c^(n-1) s`, `n (n-1) c^(n-2) s^2 + n c^n` and
/// `n (n-1) (n-2) c^(n-3) s^3 + n (3n - 2) c^(n-1) s`, each power rounded
/// up.
fn below_derivatives(n: u32, c: i32, s: f32) -> [f32; 3] {
    // power() truncates at most 2 log2(n) + 2 < 32 times by 2^-28.
    let c_pow = |k: u32| {
        if n < k {
            0.0
        } else {
            q28(power(c, (n - k) as u16).saturating_add(32))
        }
    };
    let n_f = n as f32;
    let falling = |k: u32| (0..k).map(|j| n.saturating_sub(j) as f32).product::<f32>();
    [
        falling(1) * c_pow(1) * s,
        falling(2) * c_pow(2) * s * s + n_f * c_pow(0),
        falling(3) * c_pow(3) * s * s * s + n_f * (3.0 * n_f - 2.0).max(0.0) * c_pow(1) * s,
    ]
}

/// The bound's allowance of `budget`: what remains after the output's
/// rounding (1/2 LSB), the node lightings' arithmetic (1/64 LSB, through
/// the P2 interpolant) and the coefficients' quantisation over a piece
/// `w x h` pixels from its corner 0 (`span::bounds`), raw.
#[must_use]
pub fn allowance(budget: Intensity, (w, h): (i64, i64)) -> i64 {
    let (w, h) = (w.abs(), h.abs());
    let quantisation = (w * w + h * h + w * h + 2 * w + 2 * h + 1) / 2 + 1;
    i64::from(budget.to_bits()) - (1 << 15) - (1 << 10) - quantisation
}
