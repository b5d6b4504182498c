//! The six-node fit (docs/method.md section 2) in 32-bit operands.
//!
//! In corner 0's frame ([`FitFrame`]) the P2 element is
//!
//! `I = I0 + q_s s + q_t t + q_ss s^2 + q_tt t^2 + q_st s t`
//!
//! with `q_s = 4 I01 - 3 I0 - I1`, `q_t = 4 I20 - 3 I0 - I2`,
//! `q_ss = 2 I0 + 2 I1 - 4 I01`, `q_tt = 2 I0 + 2 I2 - 4 I20` and
//! `q_st = 4 I0 + 4 I12 - 4 I01 - 4 I20` (expand the Lagrange form with
//! `w = (1 - s - t, s, t)`). `s` and `t` are affine in the pixel
//! coordinates with rates `e2y / det`, `-e2x / det`, `-e1y / det`,
//! `e1x / det` per grid unit, so in pixels around corner 0
//!
//! - `A = (q_ss e2y^2 + q_tt e1y^2 - q_st e1y e2y) 2^2g / det^2`,
//! - `B = (q_ss e2x^2 + q_tt e1x^2 - q_st e1x e2x) 2^2g / det^2`,
//! - `C = (q_st (e1x e2y + e2x e1y) - 2 q_ss e2x e2y - 2 q_tt e1x e1y) 2^2g / det^2`,
//! - `D0 = (q_s e2y - q_t e1y) 2^g / det`, `E0 = (q_t e1x - q_s e2x) 2^g / det`,
//!
//! and `F0 = I0`. With node intensities under 2^26 raw (1024 LSB; lighting
//! gives at most 765) every `q` is under 2^30, and for edges under 2^15
//! grid units every numerator is an exact `i64` (under 2^62). Larger
//! triangles compute them in 30-bit block floating point.
//!
//! The local origin `(u, v) = 0` is a corner pixel of the triangle's
//! clipped bounding box, and corner 0 lies at `(up, vp) = p0 / 2^g` from
//! its centre: `D = D0 - 2 A up - C vp`, `E = E0 - 2 B vp - C up` and
//! `F = I0 + A up^2 + B vp^2 + C up vp - D0 up - E0 vp`.
//!
//! **Coefficient error.** Each of `A, B, C, D0, E0` is within `2^-28` of
//! its own magnitude of the exact value (the numerator's normalisation,
//! the reciprocal and the products, each within `2^-30`). Below 128 px
//! (every edge and corner 0's offset under [`EXACT_EXTENT`]) the
//! numerators are exact, the five are rounded to Q16.16 in corner 0's
//! frame and moved to the origin exactly, so only `D`, `E`, `F` round
//! again: the surface is the corner-frame one to half an ulp per
//! coefficient times its monomial from corner 0, plus half an ulp per
//! origin term of `D`, `E`, `F`. Above, numerators and the move are block
//! floating point, within `2^-28` of the sum of their terms, rounded once
//! at the origin. For surfaces under a few hundred LSB that is well under
//! one raw step more than the half-ulp quantisation `span::bounds`
//! assumes per coefficient: it holds with one ulp per coefficient, and the
//! wide coefficients of [`super::WideQuadric`] keep `2^-28` relative where
//! they were exact to `2^-41` LSB. `tests/fit_reference.rs` checks the
//! surface against f64 with exactly these bounds.

use super::frame::{FitFrame, EXACT_EXTENT};
use super::plane::Plane;
use super::surface::{FitError, Nodes, Quadric, WideQuadric, WIDE_EXTRA};
use crate::intensity::Intensity;
use crate::num::{mul_full, shl_u64, shr_i64, Scaled};
use crate::point::GridTriangle;

/// Largest node intensity a fit accepts, raw (exclusive): 1024 LSB.
pub const NODE_LIMIT: i32 = 1 << 26;

/// The arithmetic of the numerators: exact `i64`, or block floating point.
trait Numerator: Copy {
    /// `a b c`; in the exact arithmetic `|b|, |c| <` [`EXACT_EXTENT`].
    fn prod3(a: i32, b: i32, c: i32) -> Self;
    /// `a b`.
    fn prod(a: i32, b: i32) -> Self;
    /// `self + o`.
    fn plus(self, o: Self) -> Self;
    /// `self - o`.
    fn minus(self, o: Self) -> Self;
    /// As block floating point.
    fn scaled(self) -> Scaled;
}

impl Numerator for i64 {
    #[inline(always)]
    fn prod3(a: i32, b: i32, c: i32) -> i64 {
        debug_assert!(b.abs() < EXACT_EXTENT && c.abs() < EXACT_EXTENT);
        // |b c| < 2^30: one 32-bit product, then the exact wide one.
        mul_full(a, b * c)
    }
    #[inline(always)]
    fn prod(a: i32, b: i32) -> i64 {
        mul_full(a, b)
    }
    #[inline(always)]
    fn plus(self, o: i64) -> i64 {
        self + o
    }
    #[inline(always)]
    fn minus(self, o: i64) -> i64 {
        self - o
    }
    #[inline(always)]
    fn scaled(self) -> Scaled {
        Scaled::from_i64(self)
    }
}

impl Numerator for Scaled {
    fn prod3(a: i32, b: i32, c: i32) -> Scaled {
        Scaled::from_i32(a) * Scaled::from_i32(b) * Scaled::from_i32(c)
    }
    fn prod(a: i32, b: i32) -> Scaled {
        Scaled::from_i64(mul_full(a, b))
    }
    fn plus(self, o: Scaled) -> Scaled {
        self + o
    }
    fn minus(self, o: Scaled) -> Scaled {
        self - o
    }
    fn scaled(self) -> Scaled {
        self
    }
}

/// The P2 element's coefficients in `(s, t)`.
#[derive(Clone, Copy)]
struct Local {
    i0: i32,
    s: i32,
    t: i32,
    ss: i32,
    tt: i32,
    st: i32,
}

impl Local {
    fn of(nodes: &Nodes) -> Result<Local, FitError> {
        let [i0, i1, i2] = nodes.vertex.map(Intensity::to_bits);
        let [i01, i12, i20] = nodes.midpoint.map(Intensity::to_bits);
        if [i0, i1, i2, i01, i12, i20]
            .iter()
            .any(|i| i.unsigned_abs() >= NODE_LIMIT as u32)
        {
            return Err(FitError::OutOfRange);
        }
        // Each a sum of at most 16 node magnitudes: under 2^30.
        Ok(Local {
            i0,
            s: 4 * i01 - 3 * i0 - i1,
            t: 4 * i20 - 3 * i0 - i2,
            ss: 2 * i0 + 2 * i1 - 4 * i01,
            tt: 2 * i0 + 2 * i2 - 4 * i20,
            st: 4 * i0 + 4 * i12 - 4 * i01 - 4 * i20,
        })
    }
}

/// The numerators of `A, B, C, D0, E0` in corner 0's frame (the module
/// docs): `A = n_a 2^2g / det^2` and so on, `D0 = n_d 2^g / det`.
fn numerators<N: Numerator>(f: &FitFrame, q: &Local) -> [N; 5] {
    let ([e1x, e1y], [e2x, e2y]) = (f.e1, f.e2);
    let n_a = N::prod3(q.ss, e2y, e2y)
        .plus(N::prod3(q.tt, e1y, e1y))
        .minus(N::prod3(q.st, e1y, e2y));
    let n_b = N::prod3(q.ss, e2x, e2x)
        .plus(N::prod3(q.tt, e1x, e1x))
        .minus(N::prod3(q.st, e1x, e2x));
    let n_c = N::prod3(q.st, e1x, e2y)
        .plus(N::prod3(q.st, e2x, e1y))
        .minus(N::prod3(2 * q.ss, e2x, e2y))
        .minus(N::prod3(2 * q.tt, e1x, e1y));
    let n_d = N::prod(q.s, e2y).minus(N::prod(q.t, e1y));
    let n_e = N::prod(q.t, e1x).minus(N::prod(q.s, e2x));
    [n_a, n_b, n_c, n_d, n_e]
}

/// The powers of 2^g and of `det` each numerator is scaled by.
const SCALES: [(i32, u32); 5] = [(2, 2), (2, 2), (2, 2), (1, 1), (1, 1)];

/// `A, B, C, D0, E0` in corner 0's frame, raw units per pixel power.
fn corner_coefficients<N: Numerator>(f: &FitFrame, q: &Local) -> [Scaled; 5] {
    let g = f.bits as i32;
    let n = numerators::<N>(f, q);
    core::array::from_fn(|k| f.over_det(n[k].scaled(), SCALES[k].0 * g, SCALES[k].1))
}

/// The Q16.16 fit of a triangle under [`EXACT_EXTENT`]: the coefficients in
/// corner 0's frame from exact numerators and one division each by the
/// frame's reciprocal, rounded, then moved to the origin exactly (every
/// product under 2^62) and rounded once more. `None` when a coefficient
/// leaves Q16.16.
fn exact_fit(f: &FitFrame, q: &Local) -> Option<Quadric> {
    let g = f.bits as i32;
    let n = numerators::<i64>(f, q);
    let q32 = |v: Option<i64>| v.and_then(|v| i32::try_from(v).ok());
    let c: [Option<i32>; 5] =
        core::array::from_fn(|k| f.divide(n[k], SCALES[k].0 * g, SCALES[k].1));
    let [a, b, c, d0, e0] = [c[0]?, c[1]?, c[2]?, c[3]?, c[4]?];
    // Corner 0 lies at p0 / 2^g px from the origin; |p0| < 2^15.
    let [px, py] = f.p0;
    let round = |x: i64, s: i32| shr_i64(x + i64::from(1i32 << (s - 1)), s as u32);
    let d = i64::from(d0) - round(2 * mul_full(a, px) + mul_full(c, py), g);
    let e = i64::from(e0) - round(2 * mul_full(b, py) + mul_full(c, px), g);
    let quad = i64::prod3(a, px, px)
        .checked_add(i64::prod3(b, py, py))?
        .checked_add(i64::prod3(c, px, py))?;
    let lin = shl_u64((mul_full(d0, px) + mul_full(e0, py)) as u64, g as u32) as i64;
    let fc = i64::from(q.i0) + round(quad.checked_sub(lin)?, 2 * g);
    Some(Quadric {
        a,
        b,
        c,
        d: q32(Some(d))?,
        e: q32(Some(e))?,
        f: q32(Some(fc))?,
    })
}

/// The six coefficients local to the origin, block floating point.
fn origin_coefficients(f: &FitFrame, nodes: &Nodes) -> Result<[Scaled; 6], FitError> {
    let q = Local::of(nodes)?;
    let [a, b, c, d0, e0] = if f.exact {
        corner_coefficients::<i64>(f, &q)
    } else {
        corner_coefficients::<Scaled>(f, &q)
    };
    let g = f.bits as i32;
    let up = Scaled::from_i32(f.p0[0]).times_pow2(-g);
    let vp = Scaled::from_i32(f.p0[1]).times_pow2(-g);
    let d = d0 - (a * up).times_pow2(1) - c * vp;
    let e = e0 - (b * vp).times_pow2(1) - c * up;
    let fc = Scaled::from_i32(q.i0) + a * up * up + b * vp * vp + c * up * vp - d0 * up - e0 * vp;
    Ok([a, b, c, d, e, fc])
}

impl Quadric {
    /// Fits the surface through the six nodes of a triangle (docs/method.md
    /// section 2), in pixel coordinates local to `origin`.
    ///
    /// Integer arithmetic only. Works for either winding and on any
    /// [`Grid`](crate::point::Grid).
    ///
    /// # Errors
    /// [`FitError::ZeroArea`] for collinear vertices,
    /// [`FitError::OutOfRange`] when a node reaches [`NODE_LIMIT`] or a
    /// coefficient leaves Q16.16.
    ///
    /// ```
    /// use quadshade::intensity::Intensity;
    /// use quadshade::point::{GridTriangle, SubpixelPoint};
    /// use quadshade::quadric::{Nodes, Quadric};
    /// let tri = GridTriangle::new([SubpixelPoint::new(0, 0), SubpixelPoint::new(4096, 0), SubpixelPoint::new(0, 4096)]);
    /// let flat = Intensity::from_lsb(100);
    /// let q = Quadric::fit(&tri, (0, 0), &Nodes { vertex: [flat; 3], midpoint: [flat; 3] }).unwrap();
    /// assert_eq!((q.a, q.b, q.c, q.d, q.e, q.f), (0, 0, 0, 0, 0, 100 << 16));
    /// ```
    pub fn fit(tri: &GridTriangle, origin: (i32, i32), nodes: &Nodes) -> Result<Quadric, FitError> {
        Quadric::fit_in(&FitFrame::new(tri, origin)?, nodes)
    }

    /// [`Quadric::fit`] in a frame already made (shared with the
    /// triangle's other surfaces).
    ///
    /// Out of line on ARMv6-M: its frame is paid for only by the quadric
    /// surfaces.
    ///
    /// # Errors
    /// As [`Quadric::fit`].
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn fit_in(frame: &FitFrame, nodes: &Nodes) -> Result<Quadric, FitError> {
        if frame.exact {
            return exact_fit(frame, &Local::of(nodes)?).ok_or(FitError::OutOfRange);
        }
        let c = origin_coefficients(frame, nodes)?;
        let q16 = |x: Scaled| {
            x.to_i64(0)
                .and_then(|v| i32::try_from(v).ok())
                .ok_or(FitError::OutOfRange)
        };
        Ok(Quadric {
            a: q16(c[0])?,
            b: q16(c[1])?,
            c: q16(c[2])?,
            d: q16(c[3])?,
            e: q16(c[4])?,
            f: q16(c[5])?,
        })
    }

    /// Fits the six-node surface like [`Quadric::fit`], with
    /// [`WIDE_FRAC`](super::WIDE_FRAC) fraction bits per coefficient.
    ///
    /// # Errors
    /// As [`Quadric::fit`]; [`FitError::OutOfRange`] when a coefficient
    /// leaves `i64`.
    pub fn fit_wide(
        tri: &GridTriangle,
        origin: (i32, i32),
        nodes: &Nodes,
    ) -> Result<WideQuadric, FitError> {
        Quadric::fit_wide_in(&FitFrame::new(tri, origin)?, nodes)
    }

    /// [`Quadric::fit_wide`] in a frame already made.
    ///
    /// # Errors
    /// As [`Quadric::fit_wide`].
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn fit_wide_in(frame: &FitFrame, nodes: &Nodes) -> Result<WideQuadric, FitError> {
        let c = origin_coefficients(frame, nodes)?;
        let wide = |x: Scaled| x.to_i64(WIDE_EXTRA as i32).ok_or(FitError::OutOfRange);
        Ok(WideQuadric {
            a: wide(c[0])?,
            b: wide(c[1])?,
            c: wide(c[2])?,
            d: wide(c[3])?,
            e: wide(c[4])?,
            f: wide(c[5])?,
        })
    }

    /// Fits the plane through the three vertex intensities (Gouraud's linear
    /// interpolation); `a = b = c = 0`.
    ///
    /// # Errors
    /// As [`Quadric::fit`].
    pub fn fit_linear(
        tri: &GridTriangle,
        origin: (i32, i32),
        vertex: &[Intensity; 3],
    ) -> Result<Quadric, FitError> {
        Quadric::fit_linear_in(&FitFrame::new(tri, origin)?, vertex)
    }

    /// [`Quadric::fit_linear`] in a frame already made.
    ///
    /// # Errors
    /// As [`Quadric::fit`].
    pub fn fit_linear_in(frame: &FitFrame, vertex: &[Intensity; 3]) -> Result<Quadric, FitError> {
        let p = Plane::fit_in(frame, vertex.map(Intensity::to_bits))?;
        Ok(Quadric {
            d: p.d,
            e: p.e,
            f: p.f,
            ..Quadric::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::SubpixelPoint;

    /// The exact and the block-float numerators agree where both apply.
    #[test]
    fn both_arithmetics_give_the_same_coefficients() {
        let p = |x, y| SubpixelPoint::new(x, y);
        let i = |x: i16| Intensity::from_lsb(x);
        let nodes = Nodes {
            vertex: [i(10), i(250), i(90)],
            midpoint: [i(120), i(180), i(60)],
        };
        for t in [
            [p(100, 40), p(9000, 700), p(3000, 8000)],
            [p(0, 0), p(256, 1), p(3, 255)],
            [p(5000, 5000), p(5100, 30000), p(31000, 5200)],
        ] {
            let f = FitFrame::new(&GridTriangle::new(t), (0, 0)).unwrap();
            assert!(f.exact);
            let q = Local::of(&nodes).unwrap();
            let exact = corner_coefficients::<i64>(&f, &q);
            let float = corner_coefficients::<Scaled>(&f, &q);
            for (x, y) in exact.iter().zip(&float) {
                let (x, y) = (x.to_i64(16).unwrap(), y.to_i64(16).unwrap());
                assert!((x - y).abs() <= 1 + x.abs() / (1 << 26), "{x} vs {y}");
            }
        }
        // Nodes at the limit are refused, never wrapped.
        let big = Nodes {
            vertex: [Intensity::from_bits(NODE_LIMIT); 3],
            midpoint: [Intensity::ZERO; 3],
        };
        let t = GridTriangle::new([p(0, 0), p(4096, 0), p(0, 4096)]);
        assert_eq!(Quadric::fit(&t, (0, 0), &big), Err(FitError::OutOfRange));
    }
}
