//! The span methods: which recurrence fills a span, and their names.

use super::segment::MAX_K;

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
    /// ([`segment_exponent_for`](super::bounds::segment_exponent_for)) so that the linear inside stays
    /// within [`AUTO_SEGMENT_BUDGET`] (1/16 LSB) of the exact quadric: the
    /// longest segments the budget allows.
    SegmentsAuto,
    /// 2^k-pixel segments by the jump formula, recursive midpoints inside.
    Bisection {
        /// Segment exponent, `0..=MAX_K`.
        k: u8,
    },
    /// Wide segment end points ([`wide`](super::wide)): the surface in 40 fraction
    /// bits, segment starts stepped exactly in `i64`, the forward
    /// difference in Q16.16 inside; within 1/16 LSB of the exact surface
    /// on spans of any length. A renderer fits its surface wide; given a
    /// Q16.16 [`Quadric`](crate::quadric::Quadric) it gives formula (2)'s bits.
    Wide,
}

/// The error budget of [`SpanMethod::SegmentsAuto`], raw: 1/16 LSB.
pub const AUTO_SEGMENT_BUDGET: i64 = 1 << 12;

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
    /// use quadshade::span::SpanMethod;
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
