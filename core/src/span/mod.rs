//! Span filling: one scanline run of a triangle, by any method of the paper.
//!
//! [`fill_span`] writes `out.len()` intensities of row `v` from column `u0`
//! (local coordinates of the [`Quadric`]) with a [`SpanMethod`]. Every
//! method works on raw Q16.16 bits with wrapping adds and shifts through an
//! [`Alu`]; the exact methods ((3), (5), (7), (8), optimised (8), forward
//! difference, bisection) give exactly the bits of formula (2) evaluated
//! on the quantised coefficients, `Segments` differs by its linear
//! interpolation only.
//!
//! # The guard
//!
//! Wrapping arithmetic is exact modulo 2^32, so the only way to go wrong is
//! a true value outside `i32`, or a right shift of a sum that wrapped.
//! Before a span runs, the guard checks that the parabola `I(u)` stays
//! within `±2^30` raw (±16384 LSB) over every column the method touches,
//! including the end point of the last segment, one pixel past the span
//! (the extremum of a parabola over an interval is at an end or at its
//! vertex: three exact `i64` evaluations). A span that fails takes the
//! safe path: formula (2) in `i64`, saturated per pixel. Nothing wraps
//! silently. [`CheckedQuadric`] hoists that check to once per triangle.

pub mod bounds;
mod recurrence;
mod segment;
pub mod wide;

pub use recurrence::{
    first_difference, step_cubic, step_cubic_shift, step_first, step_second, step_third,
};
pub use segment::{Jump, MAX_K};

use crate::alu::{Alu, Wrapping};
use crate::intensity::Intensity;
use crate::quadric::{Quadric, WideQuadric};

/// Bound on the magnitude of every value a fast span path may hold, raw.
pub const SAFE_LIMIT: i64 = 1 << 30;

/// Bound on `|u|` and `|v|` (local coordinates) that the guard handles.
pub const COORD_LIMIT: i32 = 1 << 14;

/// How a span is filled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SpanMethod {
    /// Every pixel by formula (2): 8 multiplies.
    Direct,
    /// Every pixel by the Horner form (9).
    Horner,
    /// Formula (3): one multiply per pixel.
    FirstDifference,
    /// Formula (5): second difference, adds and shifts.
    SecondDifference,
    /// Formula (7): third-order recurrence with `4A`, adds and shifts.
    ThirdDifference,
    /// Formula (8): `3 I(x+2) - 3 I(x+1) + I(x)`, two multiplies per pixel.
    Cubic,
    /// Optimised (8): the factor 3 by shift and add.
    CubicShift,
    /// Classic forward differencing: `I += d; d += 2A`.
    ForwardDifference,
    /// 2^k-pixel segments by the jump formula, linear inside.
    Segments {
        /// Segment exponent, `0..=MAX_K`.
        k: u8,
    },
    /// Segments whose exponent each span picks from the bound
    /// ([`bounds::segment_exponent_for`]) so that the linear inside stays
    /// within [`AUTO_SEGMENT_BUDGET`] (1/16 LSB) of the exact quadric: the
    /// longest segments the budget allows.
    SegmentsAuto,
    /// 2^k-pixel segments by the jump formula, recursive midpoints inside.
    Bisection {
        /// Segment exponent, `0..=MAX_K`.
        k: u8,
    },
    /// Wide segment end points ([`wide`]): the surface in 40 fraction
    /// bits, segment starts stepped exactly in `i128`, the forward
    /// difference in Q16.16 inside; within 1/16 LSB of the exact surface
    /// on spans of any length. A renderer fits its surface wide; given a
    /// Q16.16 [`Quadric`] it gives formula (2)'s bits.
    Wide,
}

/// The error budget of [`SpanMethod::SegmentsAuto`], raw: 1/16 LSB.
pub const AUTO_SEGMENT_BUDGET: i64 = 1 << 12;

/// Which path a span took.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpanPath {
    /// The method itself.
    Fast,
    /// The guard failed: formula (2) in `i64`, saturated.
    Guarded,
}

/// Why a span cannot be filled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpanError {
    /// A column or row outside `±COORD_LIMIT` (or `k > MAX_K`).
    OutOfDomain,
}

impl SpanMethod {
    /// The methods without a parameter: the paper's order, then ours.
    pub const FIXED: [SpanMethod; 10] = [
        SpanMethod::Direct,
        SpanMethod::Horner,
        SpanMethod::FirstDifference,
        SpanMethod::SecondDifference,
        SpanMethod::ThirdDifference,
        SpanMethod::Cubic,
        SpanMethod::CubicShift,
        SpanMethod::ForwardDifference,
        SpanMethod::SegmentsAuto,
        SpanMethod::Wide,
    ];

    /// True for the methods that give exactly the bits of formula (2) on
    /// the Q16.16 fit. ([`SpanMethod::Wide`] renders a wider fit: other
    /// bits, closer to the exact surface.)
    #[must_use]
    pub const fn is_exact(self) -> bool {
        // Segments of one pixel have no inside to interpolate.
        !matches!(self, SpanMethod::Segments { k } if k > 0)
            && !matches!(self, SpanMethod::SegmentsAuto | SpanMethod::Wide)
    }

    /// True for the methods with no multiply in their per-pixel loop.
    #[must_use]
    pub const fn is_multiplication_free(self) -> bool {
        !matches!(
            self,
            SpanMethod::Direct
                | SpanMethod::Horner
                | SpanMethod::FirstDifference
                | SpanMethod::Cubic
        )
    }

    /// The paper's formula number, where the method is one of its formulas.
    #[must_use]
    pub const fn formula(self) -> Option<&'static str> {
        match self {
            SpanMethod::Direct => Some("(2)"),
            SpanMethod::Horner => Some("(9)"),
            SpanMethod::FirstDifference => Some("(3)"),
            SpanMethod::SecondDifference => Some("(5)"),
            SpanMethod::ThirdDifference => Some("(7)"),
            SpanMethod::Cubic => Some("(8)"),
            SpanMethod::CubicShift => Some("opt. (8)"),
            _ => None,
        }
    }

    /// The segment exponent, for the segment methods.
    #[must_use]
    pub const fn segment_exponent(self) -> Option<u32> {
        match self {
            SpanMethod::Segments { k } | SpanMethod::Bisection { k } => Some(k as u32),
            SpanMethod::SegmentsAuto => Some(MAX_K),
            _ => None,
        }
    }

    /// The columns past the span's last pixel that the method evaluates:
    /// the segment methods end their last segment one pixel past the span.
    #[must_use]
    pub const fn overhang(self, n: usize) -> usize {
        match self.segment_exponent() {
            Some(_) if n > 0 => 1,
            _ => 0,
        }
    }

    /// Writes the name used on the command line (`segments-4` and so on).
    ///
    /// ```
    /// use quadshade::SpanMethod;
    /// let mut name = heapless::String::<16>::new();
    /// SpanMethod::Bisection { k: 3 }.write_name(&mut name).unwrap();
    /// assert_eq!(name, "bisection-3");
    /// assert_eq!(SpanMethod::parse("bisection-3"), Some(SpanMethod::Bisection { k: 3 }));
    /// assert_eq!(SpanMethod::parse("segments-13"), None);
    /// ```
    pub fn write_name(self, w: &mut impl core::fmt::Write) -> core::fmt::Result {
        match self {
            SpanMethod::Segments { k } => write!(w, "segments-{k}"),
            SpanMethod::Bisection { k } => write!(w, "bisection-{k}"),
            fixed => w.write_str(fixed.fixed_name().unwrap_or("")),
        }
    }

    const fn fixed_name(self) -> Option<&'static str> {
        Some(match self {
            SpanMethod::Direct => "direct",
            SpanMethod::Horner => "horner",
            SpanMethod::FirstDifference => "first-diff",
            SpanMethod::SecondDifference => "second-diff",
            SpanMethod::ThirdDifference => "third-diff",
            SpanMethod::Cubic => "cubic",
            SpanMethod::CubicShift => "cubic-shift",
            SpanMethod::ForwardDifference => "forward-diff",
            SpanMethod::SegmentsAuto => "segments-auto",
            SpanMethod::Wide => "wide",
            _ => return None,
        })
    }

    /// Parses a command-line name; `None` if unknown or `k > MAX_K`.
    #[must_use]
    pub fn parse(name: &str) -> Option<SpanMethod> {
        if let Some(m) = SpanMethod::FIXED
            .iter()
            .find(|m| m.fixed_name() == Some(name))
        {
            return Some(*m);
        }
        let (kind, k) = name.rsplit_once('-')?;
        let k: u8 = k.parse().ok()?;
        if u32::from(k) > MAX_K {
            return None;
        }
        match kind {
            "segments" => Some(SpanMethod::Segments { k }),
            "bisection" => Some(SpanMethod::Bisection { k }),
            _ => None,
        }
    }
}

impl core::fmt::Display for SpanMethod {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        self.write_name(f)
    }
}

/// True when `|I(u, v)| < SAFE_LIMIT` for every integer `u` in
/// `first..=last`.
fn parabola_in_range(q: &Quadric, first: i32, last: i32, v: i32) -> bool {
    let slope = i128::from(q.c) * i128::from(v) + i128::from(q.d);
    parabola_within(
        |u| i128::from(q.value_i64(u, v)),
        i128::from(q.a),
        slope,
        (first, last),
        i128::from(SAFE_LIMIT),
    )
}

/// True when `|value(u)| < limit` for every integer `u` in `first..=last`,
/// `value` being the parabola `a u^2 + slope u + ...` along a row: its
/// ends and the columns beside its vertex `u* = -slope / (2 a)`, where
/// its extreme lies, are all that need checking.
pub(crate) fn parabola_within(
    value: impl Fn(i32) -> i128,
    a: i128,
    slope: i128,
    (first, last): (i32, i32),
    limit: i128,
) -> bool {
    let ok = |u: i32| value(u).abs() < limit;
    if !ok(first) || !ok(last) {
        return false;
    }
    if a == 0 {
        return true;
    }
    let vertex = (-slope).div_euclid(2 * a);
    let (lo, hi) = (i128::from(first), i128::from(last));
    [vertex, vertex + 1]
        .iter()
        .all(|&u| ok(u.clamp(lo, hi) as i32))
}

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

/// The safe path: formula (2) in `i64`, saturated to Q16.16.
fn fill_saturated(q: &Quadric, u0: i32, v: i32, out: &mut [Intensity]) {
    for (u, slot) in (u0..).zip(out.iter_mut()) {
        *slot = Intensity::saturating_from_i64(q.value_i64(u, v));
    }
}

pub(crate) fn check_domain(
    method: SpanMethod,
    u0: i32,
    v: i32,
    n: usize,
) -> Result<i32, SpanError> {
    let reach = n + method.overhang(n);
    let in_domain = |x: i32| (-COORD_LIMIT..=COORD_LIMIT).contains(&x);
    let k_ok = method.segment_exponent().is_none_or(|k| k <= MAX_K);
    let last = i32::try_from(reach)
        .ok()
        .and_then(|r| u0.checked_add(r.max(1) - 1))
        .filter(|&l| in_domain(l) && in_domain(u0) && in_domain(v) && k_ok);
    last.ok_or(SpanError::OutOfDomain)
}

/// Fills one span with `method`, guarded (see the module docs).
///
/// # Errors
/// [`SpanError::OutOfDomain`] when a column the method touches or the row
/// is outside `±COORD_LIMIT`; nothing is written then.
///
/// ```
/// use quadshade::{fill_span, Intensity, Quadric, SpanMethod, SpanPath};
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
    /// are outside `0..=COORD_LIMIT`.
    #[must_use]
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
