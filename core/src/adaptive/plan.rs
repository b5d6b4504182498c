//! A whole triangle's plan, kept in one byte across strips: its surface,
//! or a split and the surface of each of its four children.

use super::choice::Choice;

/// A whole triangle's decision: one surface, or a split and the surface
/// of each child.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plan {
    /// The whole triangle gets one surface.
    Whole(Choice),
    /// Split at the edge midpoints; child `i` (in the order of
    /// [`super::split::Piece::split`]) gets surface `i`.
    Split([Choice; 4]),
}

/// The surfaces a leaf can get, by their code.
const LEAF: [Choice; 3] = [Choice::Gouraud, Choice::Quadric, Choice::Phong];

const fn leaf_code(c: Choice) -> u8 {
    match c {
        Choice::Gouraud => 0,
        Choice::Quadric => 1,
        Choice::Phong => 2,
    }
}

/// The byte of a triangle whose plan is not made yet.
pub const UNDECIDED: u8 = 0;

impl Plan {
    /// One byte: [`UNDECIDED`] is 0; `1 + c` the whole gets `LEAF[c]`;
    /// `4 + sum c_i 3^i` a split whose child `i` gets `LEAF[c_i]` (at most
    /// 84).
    #[must_use]
    pub fn encode(self) -> u8 {
        match self {
            Plan::Whole(c) => 1 + leaf_code(c),
            Plan::Split(c) => 4 + c.iter().rev().fold(0, |acc, &x| 3 * acc + leaf_code(x)),
        }
    }

    /// The plan of a byte; `None` for [`UNDECIDED`] and for bytes no plan
    /// encodes to.
    #[must_use]
    pub fn decode(byte: u8) -> Option<Plan> {
        match byte {
            1..=3 => Some(Plan::Whole(LEAF[usize::from(byte - 1)])),
            4..=84 => {
                let mut code = byte - 4;
                Some(Plan::Split([0; 4].map(|_| {
                    let c = LEAF[usize::from(code % 3)];
                    code /= 3;
                    c
                })))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_plan_survives_its_byte() {
        assert_eq!(Plan::decode(UNDECIDED), None);
        for a in LEAF {
            assert_eq!(Plan::decode(Plan::Whole(a).encode()), Some(Plan::Whole(a)));
            for b in LEAF {
                for c in LEAF {
                    let p = Plan::Split([a, b, c, a]);
                    assert_eq!(Plan::decode(p.encode()), Some(p));
                    let p = Plan::Split([c, a, b, b]);
                    assert_eq!(Plan::decode(p.encode()), Some(p));
                }
            }
        }
        assert_eq!(Plan::Split([Choice::Phong; 4]).encode(), 84);
        assert_eq!(Plan::decode(85), None);
    }
}
