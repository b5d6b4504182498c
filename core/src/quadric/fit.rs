//! The six-node fit (docs/method.md section 2): exact `i128` numerators
//! of `A..F` over `S^2`, one rounded division per coefficient.

use super::edge::{edge_functions, rounded_quotient, Affine};
use super::plane::Plane;
use super::surface::{FitError, Nodes, Quadric, WideQuadric, WIDE_EXTRA};
use crate::intensity::Intensity;
use crate::point::GridTriangle;

/// The six coefficients [uu, vv, uv, u, v, 1] of a polynomial of degree 2.
type Poly = [i128; 6];

/// `i128` multiply-add, checked or not: the unchecked form is used only
/// when a magnitude bound has proved that nothing can overflow.
trait Arith128: Copy {
    fn mul(a: i128, b: i128) -> Option<i128>;
    fn add(a: i128, b: i128) -> Option<i128>;
}

#[derive(Clone, Copy)]
struct Checked;
#[derive(Clone, Copy)]
struct Proven;

impl Arith128 for Checked {
    #[inline(always)]
    fn mul(a: i128, b: i128) -> Option<i128> {
        a.checked_mul(b)
    }
    #[inline(always)]
    fn add(a: i128, b: i128) -> Option<i128> {
        a.checked_add(b)
    }
}

impl Arith128 for Proven {
    #[inline(always)]
    fn mul(a: i128, b: i128) -> Option<i128> {
        Some(a.wrapping_mul(b))
    }
    #[inline(always)]
    fn add(a: i128, b: i128) -> Option<i128> {
        Some(a.wrapping_add(b))
    }
}

/// `p += k * e_i * e_j`.
#[inline(always)]
fn add_product<W: Arith128>(p: &mut Poly, k: i128, x: Affine, y: Affine) -> Option<()> {
    let terms = [
        W::mul(x.a, y.a)?,
        W::mul(x.b, y.b)?,
        W::add(W::mul(x.a, y.b)?, W::mul(x.b, y.a)?)?,
        W::add(W::mul(x.a, y.c)?, W::mul(x.c, y.a)?)?,
        W::add(W::mul(x.b, y.c)?, W::mul(x.c, y.b)?)?,
        W::mul(x.c, y.c)?,
    ];
    for (acc, t) in p.iter_mut().zip(terms) {
        *acc = W::add(*acc, W::mul(t, k)?)?;
    }
    Some(())
}

/// `p += k * e` (the linear part of a polynomial).
#[inline(always)]
fn add_affine<W: Arith128>(p: &mut Poly, k: i128, x: Affine) -> Option<()> {
    p[3] = W::add(p[3], W::mul(x.a, k)?)?;
    p[4] = W::add(p[4], W::mul(x.b, k)?)?;
    p[5] = W::add(p[5], W::mul(x.c, k)?)?;
    Some(())
}

/// Bits of `|x|` (0 for 0).
fn bits(x: i128) -> u32 {
    128 - x.unsigned_abs().leading_zeros()
}

/// The doubled midpoint deviations `M_ij = 2 I_ij - I_i - I_j` (edges 01,
/// 12, 20), exact: how far each midpoint is from the straight line.
fn deviations(nodes: &Nodes) -> [i128; 3] {
    [0, 1, 2].map(|i| {
        let (a, b) = (
            nodes.vertex[i].to_bits(),
            nodes.vertex[(i + 1) % 3].to_bits(),
        );
        2 * i128::from(nodes.midpoint[i].to_bits()) - i128::from(a) - i128::from(b)
    })
}

/// True when [`six_node_numerators`] cannot overflow `i128`: a quadratic
/// term is at most `2 |M| |e|^2 * 2` (3 per coefficient), a linear one
/// `|S| |I| |e|` (3 per coefficient).
fn numerators_fit(e: &[Affine; 3], s: i128, nodes: &Nodes) -> bool {
    let edge = e
        .iter()
        .map(|x| bits(x.a).max(bits(x.b)).max(bits(x.c)))
        .max()
        .unwrap_or(0);
    let value = nodes
        .vertex
        .iter()
        .map(|i| bits(i128::from(i.to_bits())))
        .chain(deviations(nodes).iter().map(|&m| bits(m)))
        .max()
        .unwrap_or(0);
    2 * edge.max(bits(s)) + value + 5 < 127
}

/// The numerators of A..F: `sum_i I_i (2 e_i^2 - S e_i) + 4 sum I_ij e_i e_j`,
/// computed as the equal `S sum_i I_i e_i + 2 sum_{i<j} M_ij e_i e_j` with
/// the midpoint deviations `M_ij = 2 I_ij - I_i - I_j` (expand
/// `sum_{j != i} e_j = S - e_i` to see it): the same integers with three
/// products of edge functions instead of six.
fn six_node_numerators<W: Arith128>(e: &[Affine; 3], s: i128, nodes: &Nodes) -> Option<Poly> {
    let mut p: Poly = [0; 6];
    let m = deviations(nodes);
    for i in 0..3 {
        let ii = i128::from(nodes.vertex[i].to_bits());
        add_affine::<W>(&mut p, W::mul(s, ii)?, e[i])?;
        add_product::<W>(&mut p, 2 * m[i], e[i], e[(i + 1) % 3])?;
    }
    Some(p)
}

/// `round(num 2^shift / den)` half up, `den > 0`, if it fits `i64`.
fn rounded_quotient_wide(num: i128, den: i128, shift: u32) -> Option<i64> {
    let num = num.checked_mul(1 << shift)?;
    let q = num.div_euclid(den);
    let r = num - q * den;
    let q = if r >= den - r { q + 1 } else { q };
    i64::try_from(q).ok()
}

/// The exact numerators of A..F and their common denominator `S^2`.
fn numerators(
    tri: &GridTriangle,
    origin: (i32, i32),
    nodes: &Nodes,
) -> Result<(Poly, i128), FitError> {
    let (e, s) = edge_functions(tri, origin);
    if s == 0 {
        return Err(FitError::ZeroArea);
    }
    let p = if numerators_fit(&e, s, nodes) {
        six_node_numerators::<Proven>(&e, s, nodes)
    } else {
        six_node_numerators::<Checked>(&e, s, nodes)
    }
    .ok_or(FitError::OutOfRange)?;
    let den = s.checked_mul(s).ok_or(FitError::OutOfRange)?;
    Ok((p, den))
}

fn coefficients(p: &Poly, den: i128) -> Result<Quadric, FitError> {
    let mut c = [0i32; 6];
    for (out, &num) in c.iter_mut().zip(p) {
        *out = rounded_quotient(num, den).ok_or(FitError::OutOfRange)?;
    }
    Ok(Quadric {
        a: c[0],
        b: c[1],
        c: c[2],
        d: c[3],
        e: c[4],
        f: c[5],
    })
}

impl Quadric {
    /// Fits the six-node surface like [`Quadric::fit`], with [`WIDE_FRAC`](super::WIDE_FRAC)
    /// fraction bits per coefficient (the same exact numerators, divided
    /// once each).
    ///
    /// # Errors
    /// As [`Quadric::fit`]; [`FitError::OutOfRange`] when a coefficient
    /// leaves `i64`.
    pub fn fit_wide(
        tri: &GridTriangle,
        origin: (i32, i32),
        nodes: &Nodes,
    ) -> Result<WideQuadric, FitError> {
        let (p, den) = numerators(tri, origin, nodes)?;
        let c = |k: usize| rounded_quotient_wide(p[k], den, WIDE_EXTRA).ok_or(FitError::OutOfRange);
        Ok(WideQuadric {
            a: c(0)?,
            b: c(1)?,
            c: c(2)?,
            d: c(3)?,
            e: c(4)?,
            f: c(5)?,
        })
    }

    /// Fits the surface through the six nodes of a triangle (docs/method.md
    /// section 2), in pixel coordinates local to `origin`.
    ///
    /// Integer arithmetic only. Works for either winding and on any
    /// [`Grid`](crate::point::Grid).
    ///
    /// # Errors
    /// [`FitError::ZeroArea`] for collinear vertices,
    /// [`FitError::OutOfRange`] when a coefficient leaves Q16.16.
    ///
    /// ```
    /// use quadshade::{GridTriangle, Intensity, Nodes, Quadric, SubpixelPoint};
    /// let tri = GridTriangle::new([SubpixelPoint::new(0, 0), SubpixelPoint::new(4096, 0), SubpixelPoint::new(0, 4096)]);
    /// let flat = Intensity::from_lsb(100);
    /// let q = Quadric::fit(&tri, (0, 0), &Nodes { vertex: [flat; 3], midpoint: [flat; 3] }).unwrap();
    /// assert_eq!((q.a, q.b, q.c, q.d, q.e, q.f), (0, 0, 0, 0, 0, 100 << 16));
    /// ```
    pub fn fit(tri: &GridTriangle, origin: (i32, i32), nodes: &Nodes) -> Result<Quadric, FitError> {
        let (p, den) = numerators(tri, origin, nodes)?;
        coefficients(&p, den)
    }

    /// Fits the plane through the three vertex intensities (Gouraud's linear
    /// interpolation), `I = sum_i I_i e_i / S`; `a = b = c = 0`.
    ///
    /// # Errors
    /// As [`Quadric::fit`].
    pub fn fit_linear(
        tri: &GridTriangle,
        origin: (i32, i32),
        vertex: &[Intensity; 3],
    ) -> Result<Quadric, FitError> {
        let p = Plane::fit(tri, origin, vertex.map(Intensity::to_bits))?;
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

    #[test]
    fn the_proven_path_equals_the_checked_path() {
        use crate::point::SubpixelPoint;
        let p = |x, y| SubpixelPoint::new(x, y);
        let i = |x: i16| Intensity::from_lsb(x);
        let nodes = Nodes {
            vertex: [i(10), i(250), i(90)],
            midpoint: [i(120), i(180), i(60)],
        };
        for t in [
            [p(100, 40), p(9000, 700), p(3000, 8000)],
            [p(-800_000, 5), p(1_000_000, 700_000), p(3, -900_000)],
            [p(0, 0), p(256, 1), p(3, 255)],
        ] {
            let (e, s) = edge_functions(&GridTriangle::new(t), (7, 3));
            assert!(numerators_fit(&e, s, &nodes));
            assert_eq!(
                six_node_numerators::<Proven>(&e, s, &nodes),
                six_node_numerators::<Checked>(&e, s, &nodes)
            );
        }
        // Coordinates at the guard band with node values at the ends of
        // Q16.16 make the bound fail: the checked path, and a clear error.
        let big = 32767 * 256;
        let t = GridTriangle::new([p(-big, -big), p(big, -big), p(0, big)]);
        let (e, s) = edge_functions(&t, (0, 0));
        let extreme = Nodes {
            vertex: [Intensity::from_bits(i32::MIN); 3],
            midpoint: [Intensity::from_bits(i32::MAX); 3],
        };
        assert!(!numerators_fit(&e, s, &extreme));
        assert_eq!(
            Quadric::fit(&t, (0, 0), &extreme),
            Err(FitError::OutOfRange)
        );
    }
}
