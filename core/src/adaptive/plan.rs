//! A whole triangle's plan, kept in 16 bits across strips: its surface,
//! or a split and, for each of its four children, a surface or one more
//! split (whose own children are chosen again where they are drawn).

use super::choice::Choice;

/// What a child of a split gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Child {
    /// One surface.
    Surface(Choice),
    /// A split of its own (the deepest level: its children get surfaces).
    Split,
}

/// A whole triangle's decision: one surface, or a split and what each
/// child gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plan {
    /// The whole triangle gets one surface.
    Whole(Choice),
    /// Split at the edge midpoints; child `i` (in the order of
    /// [`super::split::Piece::split`]) gets `i`.
    Split([Child; 4]),
}

/// The children's codes.
const CHILD: [Child; 4] = [
    Child::Surface(Choice::Gouraud),
    Child::Surface(Choice::Quadric),
    Child::Surface(Choice::Phong),
    Child::Split,
];

const fn choice_code(c: Choice) -> u16 {
    match c {
        Choice::Gouraud => 0,
        Choice::Quadric => 1,
        Choice::Phong => 2,
    }
}

const fn child_code(c: Child) -> u16 {
    match c {
        Child::Surface(s) => choice_code(s),
        Child::Split => 3,
    }
}

/// The plan of a triangle not planned yet.
pub const UNDECIDED: u16 = 0;

impl Plan {
    /// 16 bits: [`UNDECIDED`] is 0; `1 + c` the whole gets surface `c`
    /// (Gouraud, quadric, Phong); `4 + sum c_i 4^i` a split whose child `i`
    /// gets code `c_i` (a surface, or 3 for a split), at most 259.
    #[must_use]
    pub fn encode(self) -> u16 {
        match self {
            Plan::Whole(c) => 1 + choice_code(c),
            Plan::Split(c) => 4 + c.iter().rev().fold(0, |acc, &x| 4 * acc + child_code(x)),
        }
    }

    /// The plan of a code; `None` for [`UNDECIDED`] and for codes no plan
    /// encodes to.
    #[must_use]
    pub fn decode(code: u16) -> Option<Plan> {
        match code {
            1..=3 => match CHILD[usize::from(code - 1)] {
                Child::Surface(c) => Some(Plan::Whole(c)),
                Child::Split => None,
            },
            4..=259 => {
                let mut rest = code - 4;
                Some(Plan::Split([0; 4].map(|_| {
                    let c = CHILD[usize::from(rest % 4)];
                    rest /= 4;
                    c
                })))
            }
            _ => None,
        }
    }

    /// The most surfaces any plan draws: four children, each split again.
    pub const MOST_SURFACES: usize = 16;

    /// How many surfaces the plan draws at most.
    #[must_use]
    pub fn surfaces(self) -> usize {
        match self {
            Plan::Whole(_) => 1,
            Plan::Split(c) => c
                .iter()
                .map(|k| match k {
                    Child::Surface(_) => 1,
                    Child::Split => 4,
                })
                .sum(),
        }
    }
}

#[cfg(test)]
mod tests {

    use super::*;

    #[test]
    fn no_plan_draws_more_than_the_most_surfaces() {
        let most = (0..=u16::MAX)
            .filter_map(Plan::decode)
            .map(Plan::surfaces)
            .max();
        assert_eq!(most, Some(Plan::MOST_SURFACES));
    }

    #[test]
    fn every_plan_survives_its_code() {
        assert_eq!(Plan::decode(UNDECIDED), None);
        for c in [Choice::Gouraud, Choice::Quadric, Choice::Phong] {
            let p = Plan::Whole(c);
            assert_eq!(Plan::decode(p.encode()), Some(p));
        }
        for code in 0..256u16 {
            let kids = [0, 1, 2, 3].map(|i| CHILD[usize::from(code >> (2 * i) & 3)]);
            let p = Plan::Split(kids);
            assert_eq!(Plan::decode(p.encode()), Some(p), "{kids:?}");
        }
        assert_eq!(Plan::Split([Child::Split; 4]).encode(), 259);
        assert_eq!(Plan::Split([Child::Split; 4]).surfaces(), 16);
        assert_eq!(Plan::decode(260), None);
    }
}
