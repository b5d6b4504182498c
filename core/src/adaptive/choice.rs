//! What adaptive shading gives a triangle or a piece of one.

use crate::mode::Surface;
use crate::span::SpanMethod;

/// The surface adaptive shading gives a triangle or a piece of one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Choice {
    /// Linear interpolation suffices.
    Gouraud,
    /// The six-node quadric suffices (filled by forward differences).
    Quadric,
    /// Neither: per-pixel Phong, always within budget.
    Phong,
}

impl Choice {
    /// The surface drawn for this choice.
    #[must_use]
    pub const fn surface(self) -> Surface {
        match self {
            Choice::Gouraud => Surface::Gouraud,
            Choice::Quadric => Surface::Quadric(SpanMethod::ForwardDifference),
            Choice::Phong => Surface::Phong,
        }
    }
}
