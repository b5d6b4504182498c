//! Filling a span: the guarded entry points and the per-triangle proof
//! that hoists the guard.

use super::bounds;
use super::guard::{check_domain, fill_saturated, parabola_in_range, SpanError, SpanPath};
use super::guard::{COORD_LIMIT, SAFE_LIMIT};
use super::method::{SpanMethod, AUTO_SEGMENT_BUDGET};
use super::recurrence;
use super::segment;
use super::segment::MAX_K;
use super::wide;
use crate::alu::{Alu, Wrapping};
use crate::intensity::Intensity;
use crate::quadric::{Quadric, WideQuadric};

/// Runs `method` with the given arithmetic, no guard.
#[inline(always)]
pub fn run_method<A: Alu>(
    alu: &mut A,
    q: &Quadric,
    method: SpanMethod,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) {
    match method {
        SpanMethod::Direct => recurrence::fill_direct(alu, q, u0, v, out),
        SpanMethod::Horner => recurrence::fill_horner(alu, q, u0, v, out),
        SpanMethod::FirstDifference => recurrence::fill_first_difference(alu, q, u0, v, out),
        SpanMethod::SecondDifference => recurrence::fill_second_difference(alu, q, u0, v, out),
        SpanMethod::ThirdDifference => recurrence::fill_third_difference(alu, q, u0, v, out),
        SpanMethod::Cubic => recurrence::fill_cubic(alu, q, u0, v, out),
        SpanMethod::CubicShift => recurrence::fill_cubic_shift(alu, q, u0, v, out),
        SpanMethod::ForwardDifference => recurrence::fill_forward_difference(alu, q, u0, v, out),
        SpanMethod::Segments { k } => segment::fill_segments(alu, q, u0, v, u32::from(k), out),
        SpanMethod::SegmentsAuto => {
            let k = bounds::segment_exponent_for(q.a, AUTO_SEGMENT_BUDGET);
            segment::fill_segments(alu, q, u0, v, k, out);
        }
        SpanMethod::Bisection { k } => segment::fill_bisection(alu, q, u0, v, u32::from(k), out),
        SpanMethod::Wide => wide::run_wide(alu, &WideQuadric::from_quadric(q), u0, v, out),
    }
}

/// Fills one span with `method`, guarded (see the module docs).
///
/// # Errors
/// [`SpanError::OutOfDomain`] when a column the method touches or the row
/// is outside `±COORD_LIMIT`; nothing is written then.
///
/// ```
/// use quadshade::intensity::Intensity;
/// use quadshade::quadric::Quadric;
/// use quadshade::span::{SpanMethod, SpanPath, fill_span};
/// // I = u^2 / 4 LSB along row 0.
/// let q = Quadric { a: 1 << 14, ..Quadric::default() };
/// let mut out = [Intensity::ZERO; 5];
/// let path = fill_span(&q, SpanMethod::SecondDifference, 0, 0, &mut out).unwrap();
/// assert_eq!(path, SpanPath::Fast);
/// let bits: Vec<i32> = out.iter().map(|i| i.to_bits()).collect();
/// assert_eq!(bits, [0, 1 << 14, 4 << 14, 9 << 14, 16 << 14]);
/// ```
pub fn fill_span(
    q: &Quadric,
    method: SpanMethod,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) -> Result<SpanPath, SpanError> {
    let last = check_domain(method, u0, v, out.len())?;
    if out.is_empty() {
        return Ok(SpanPath::Fast);
    }
    if parabola_in_range(q, u0, last, v) {
        run_method(&mut Wrapping, q, method, u0, v, out);
        Ok(SpanPath::Fast)
    } else {
        fill_saturated(q, u0, v, out);
        Ok(SpanPath::Guarded)
    }
}

/// Fills one span of a linear surface (Gouraud), guarded like
/// [`fill_span`].
///
/// # Errors
/// As [`fill_span`].
///
/// # Panics
/// In debug builds, when `q` is not linear.
pub fn fill_linear(
    q: &Quadric,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) -> Result<SpanPath, SpanError> {
    let last = check_domain(SpanMethod::Direct, u0, v, out.len())?;
    if out.is_empty() {
        return Ok(SpanPath::Fast);
    }
    if parabola_in_range(q, u0, last, v) {
        recurrence::fill_linear(&mut Wrapping, q, u0, v, out);
        Ok(SpanPath::Fast)
    } else {
        fill_saturated(q, u0, v, out);
        Ok(SpanPath::Guarded)
    }
}

/// A quadric proven in range over a whole rectangle `[0, w] x [0, h]` of
/// local coordinates, so its spans need no per-span guard.
#[derive(Clone, Copy, Debug)]
pub struct CheckedQuadric {
    quadric: Quadric,
    w: i32,
    h: i32,
}

impl CheckedQuadric {
    /// Checks `|A| w^2 + |B| h^2 + |C| w h + |D| w + |E| h + |F| < SAFE_LIMIT`,
    /// a bound on `|I|` over the rectangle. `None` if it fails or `w`, `h`
    /// are outside `0..=COORD_LIMIT`. Inlined, so that a plane's zero
    /// curvature terms cost no 64-bit multiply.
    #[must_use]
    #[inline(always)]
    pub fn new(quadric: Quadric, w: i32, h: i32) -> Option<Self> {
        if !(0..=COORD_LIMIT).contains(&w) || !(0..=COORD_LIMIT).contains(&h) {
            return None;
        }
        let abs = |c: i32| i64::from(c).abs();
        let (w64, h64) = (i64::from(w), i64::from(h));
        let bound = abs(quadric.a) * w64 * w64
            + abs(quadric.b) * h64 * h64
            + abs(quadric.c) * w64 * h64
            + abs(quadric.d) * w64
            + abs(quadric.e) * h64
            + abs(quadric.f);
        (bound < SAFE_LIMIT).then_some(CheckedQuadric { quadric, w, h })
    }

    /// The quadric.
    #[must_use]
    pub const fn quadric(&self) -> &Quadric {
        &self.quadric
    }

    /// Fills one span of a linear surface (Gouraud), unguarded inside the
    /// checked rectangle.
    ///
    /// # Errors
    /// As [`fill_span`].
    #[inline]
    pub fn fill_linear(
        &self,
        u0: i32,
        v: i32,
        out: &mut [Intensity],
    ) -> Result<SpanPath, SpanError> {
        if self.contains(SpanMethod::Direct, u0, v, out.len()) && self.quadric.is_linear() {
            recurrence::fill_linear(&mut Wrapping, &self.quadric, u0, v, out);
            Ok(SpanPath::Fast)
        } else {
            fill_linear(&self.quadric, u0, v, out)
        }
    }

    /// A linear surface's span of `n` pixels from `(u0, v)` as a line: the
    /// bits [`CheckedQuadric::fill_linear`] writes, without writing them,
    /// as the first pixel's value and the step per pixel (wrapping adds).
    /// The span must lie in the checked rectangle, as every span of the
    /// triangle it was checked over does, and the surface must be linear
    /// (both asserted in debug builds).
    #[must_use]
    #[inline]
    pub(crate) fn linear_span_within(&self, u0: i32, v: i32, n: usize) -> (Intensity, i32) {
        debug_assert!(self.contains(SpanMethod::Direct, u0, v, n) && self.quadric.is_linear());
        recurrence::linear_start(&mut Wrapping, &self.quadric, u0, v)
    }

    fn contains(&self, method: SpanMethod, u0: i32, v: i32, n: usize) -> bool {
        let reach = n + method.overhang(n);
        u0 >= 0
            && (0..=self.h).contains(&v)
            && i64::from(u0) + reach as i64 <= i64::from(self.w) + 1
            && method.segment_exponent().is_none_or(|k| k <= MAX_K)
    }

    /// Fills one span; the per-span guard runs only when the span (with its
    /// overhang) leaves the checked rectangle.
    ///
    /// # Errors
    /// As [`fill_span`].
    #[inline]
    pub fn fill(
        &self,
        method: SpanMethod,
        u0: i32,
        v: i32,
        out: &mut [Intensity],
    ) -> Result<SpanPath, SpanError> {
        if self.contains(method, u0, v, out.len()) {
            run_method(&mut Wrapping, &self.quadric, method, u0, v, out);
            Ok(SpanPath::Fast)
        } else {
            fill_span(&self.quadric, method, u0, v, out)
        }
    }
}
